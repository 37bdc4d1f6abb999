//! `isocaster pareto`: the trade-off front of two objectives (SPEC 9).

use std::path::Path;
use std::sync::atomic::Ordering;

use isocaster::error::Result;
use isocaster::format::with_unit;
use isocaster::optimize::{self, Job, Overrides, problem::JobMonitor};
use isocaster::{pareto, spec};

use super::args::ParetoArgs;
use super::{
    INTERRUPTED, claim_out, install_interrupt_handler, print_stdout, progress_bar, thread_pool,
    to_json, usage,
};

/// One point of `pareto --json`.
#[derive(serde::Serialize)]
struct ParetoPointJson {
    point: usize,
    file: Option<String>,
    a: f64,
    b: f64,
    variables: std::collections::BTreeMap<String, f64>,
    epsilon: Option<f64>,
    feasible: bool,
    dominated: bool,
}

/// `isocaster pareto`: the front, its files and the point files.
pub(crate) fn run(a: &ParetoArgs) -> Result<()> {
    let file = a.file.as_path();
    // The handler first: a signal from here on (before the output directory
    // is claimed, or after) stops the job cleanly, never kills it with its
    // lock in place; a signal while the problem is read is not forgotten.
    INTERRUPTED.store(false, Ordering::SeqCst);
    install_interrupt_handler()?;
    let pf = spec::read(file)?;
    let base = Job::prepare(&pf, file, &Overrides::default())?;
    let (ca, cb) = a.objectives;
    for c in [ca, cb] {
        if !pareto::available(&base, c) {
            return Err(usage(format!(
                "--objectives: `{}` needs both motors with a rating in {}",
                pareto::criterion_name(c),
                file.display()
            )));
        }
    }
    let (dir, owned) = claim_out(
        a.out.as_deref(),
        Path::new("results").join(&base.design.name),
    )?;
    let pool = thread_pool(a.job.threads)?;
    let bar = progress_bar(
        a.job.quiet,
        a.points as u64,
        "{spinner} [{elapsed_precise}] points {pos}/{len} {wide_msg}",
    );
    let run_job =
        |job: &Job, from: &[optimize::solvers::WarmStart]| -> Option<optimize::JobResult> {
            if INTERRUPTED.load(Ordering::SeqCst) {
                return None;
            }
            let monitor = JobMonitor::new();
            let res = std::thread::scope(|s| {
                let h = s.spawn(|| pool.install(|| pareto::solve(job, &monitor, from)));
                while !h.is_finished() {
                    std::thread::sleep(std::time::Duration::from_millis(40));
                    if INTERRUPTED.load(Ordering::SeqCst) {
                        monitor.interrupt.store(true, Ordering::SeqCst);
                    }
                    bar.set_message(format!(
                        "{} evaluations",
                        monitor.evaluations.load(Ordering::Relaxed)
                    ));
                }
                h.join()
            });
            res.ok()
        };
    let solving = if a.independent {
        pareto::Solving::Independent
    } else {
        pareto::Solving::Warm
    };
    let front = pareto::trace(&base, ca, cb, a.points, solving, run_job, |_| bar.inc(1));
    bar.finish_and_clear();
    isocaster::report::directory::write_pareto_dir(&owned, &pf, &base, &front, (ca, cb))?;
    let out_points: Vec<ParetoPointJson> = front
        .points
        .iter()
        .enumerate()
        .map(|(i, p)| ParetoPointJson {
            point: i,
            file: (!p.dominated).then(|| pareto::point_file(i)),
            a: p.a,
            b: p.b,
            variables: p
                .job
                .space
                .names()
                .into_iter()
                .zip(p.x.iter().copied())
                .collect(),
            epsilon: p.epsilon,
            feasible: p.feasible,
            dominated: p.dominated,
        })
        .collect();
    if a.json {
        print_stdout(&to_json(&serde_json::json!({
            "objectives": [pareto::criterion_name(ca), pareto::criterion_name(cb)],
            "interrupted": front.interrupted,
            "points": out_points,
        }))?)?;
    }
    for p in out_points.iter().filter(|p| p.dominated && !a.job.quiet) {
        eprintln!(
            "note: {} ({} {}, {} {}) is dominated: dropped",
            pareto::point_name(p.point),
            pareto::criterion_name(ca),
            with_unit(p.a.to_string(), pareto::criterion_unit(ca)),
            pareto::criterion_name(cb),
            with_unit(p.b.to_string(), pareto::criterion_unit(cb)),
        );
    }
    if !a.job.quiet {
        eprintln!(
            "{} points ({} kept) in {}",
            front.points.len(),
            front.kept().count(),
            dir.display()
        );
    }
    if front.interrupted {
        return Err(anyhow::anyhow!(
            "interrupted: the {} finished points are in {}",
            front.points.len(),
            dir.display()
        )
        .into());
    }
    Ok(())
}

//! `isocaster optimize`: runs the job with a progress bar, writes its
//! output directory ([`isocaster::report::directory::write_optimize_dir`])
//! and prints the summary.

use std::path::Path;
use std::sync::atomic::Ordering;

use isocaster::error::Result;
use isocaster::optimize::{self, Overrides, problem::JobMonitor};
use isocaster::report;
use isocaster::spec;

use super::args::OptimizeArgs;
use super::{
    INTERRUPTED, claim_out, install_interrupt_handler, print_stdout, progress_bar, thread_pool,
    to_json,
};

/// `isocaster optimize`: the job, its files in the output directory, the
/// summary on stderr.
pub(crate) fn run(a: &OptimizeArgs) -> Result<()> {
    let (file, out, quiet) = (a.file.as_path(), a.out.as_deref(), a.job.quiet);
    INTERRUPTED.store(false, Ordering::SeqCst);
    install_interrupt_handler()?;
    let pf = spec::read(file)?;
    let ov = Overrides {
        seed: a.seed,
        solver: a.solver,
    };
    let plan = optimize::choice::Plan::prepare(&pf, file, &ov)?;
    let job = &plan.entries[0].job;
    let (dir, owned) = claim_out(out, Path::new("results").join(&job.design.name))?;
    if !quiet {
        for n in &job.notes {
            eprintln!("note: {n}");
        }
    }
    let pool = thread_pool(a.job.threads)?;
    let monitor = JobMonitor::new();
    let bar = progress_bar(
        quiet,
        plan.total_starts() as u64,
        "{spinner} [{elapsed_precise}] starts {pos}/{len} {wide_msg}",
    );
    let res = std::thread::scope(|s| {
        let h = s.spawn(|| {
            pool.install(|| {
                let mut pr = if a.exhaustive {
                    optimize::choice::run_plan_exhaustive(&plan, &monitor)
                } else {
                    optimize::choice::run_plan(&plan, &monitor)
                };
                // Still under the progress loop, so that a signal stops them.
                optimize::tie_break::break_ties(&plan, &mut pr, &monitor);
                optimize::choice::find_undecided(&plan, &mut pr, &monitor);
                pr
            })
        });
        while !h.is_finished() {
            std::thread::sleep(std::time::Duration::from_millis(40));
            if INTERRUPTED.load(Ordering::SeqCst) {
                monitor.interrupt.store(true, Ordering::SeqCst);
            }
            let best = monitor.best();
            bar.set_position(monitor.starts_done.load(Ordering::Relaxed));
            bar.set_message(format!(
                "{} evaluations, best objective {}",
                monitor.evaluations.load(Ordering::Relaxed),
                if best.is_finite() {
                    format!("{best:.9}")
                } else {
                    "(none feasible yet)".into()
                }
            ));
        }
        h.join()
    });
    bar.finish_and_clear();
    // A panic of the job is reported by main, once, after unwinding.
    let plan_res = res.unwrap_or_else(|payload| std::panic::resume_unwind(payload));
    let (rf, e, res) = optimize::choice::result_file(&plan, &plan_res);
    report::directory::write_optimize_dir(&owned, &rf, &e, &plan, &plan_res)?;
    if a.json {
        print_stdout(&to_json(&rf)?)?;
    }
    if !quiet {
        eprint!("{}", report::summary::optimize_text(&rf, &e, res, &dir));
    }
    if plan_res.interrupted {
        let (n, done) = (plan.entries.len(), plan_res.finished());
        let what = if plan.is_choice() && done > 0 {
            format!("{done} of {n} motor combinations finished; the best of them")
        } else if plan.is_choice() {
            format!("none of the {n} motor combinations finished; the best design so far")
        } else {
            "the best design so far".to_string()
        };
        return Err(anyhow::anyhow!(
            "interrupted: {what} is in {}",
            dir.join("result.json").display()
        )
        .into());
    }
    if !e.feasible {
        return Err(anyhow::anyhow!(
            "no feasible design found; the least infeasible (tightest: {}) is in {}",
            e.tightest_constraint.as_deref().unwrap_or("?"),
            dir.join("result.json").display()
        )
        .into());
    }
    Ok(())
}

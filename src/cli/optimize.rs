//! `isocaster optimize`: runs the job and writes its output directory
//! (result, history, motor sheet, plots, report).

use std::path::Path;
use std::sync::atomic::Ordering;

use anyhow::Context;
use isocaster::error::Result;
use isocaster::evaluate;
use isocaster::io::{OutputDir, write_atomic};
use isocaster::optimize::{self, Overrides, problem::JobMonitor};
use isocaster::report;
use isocaster::spec::{self, ProblemFile};

use super::args::OptimizeArgs;
use super::{
    INTERRUPTED, claim_out, install_interrupt_handler, print_stdout, progress_bar, thread_pool,
    to_json,
};

/// `isocaster optimize`: the job, its files in the output directory, the
/// summary on stderr.
pub(crate) fn run(a: &OptimizeArgs) -> Result<()> {
    let (file, out, quiet) = (a.file.as_path(), a.out.as_deref(), a.quiet);
    INTERRUPTED.store(false, Ordering::SeqCst);
    install_interrupt_handler()?;
    let pf = spec::read(file)?;
    let ov = Overrides {
        seed: a.seed,
        solver: a.solver,
    };
    let plan = optimize::choice::Plan::prepare(&pf, file, &ov)?;
    let job = &plan.entries[0].2;
    let (dir, owned) = claim_out(out, Path::new("results").join(&job.design.name))?;
    if !quiet {
        for n in &job.notes {
            eprintln!("note: {n}");
        }
    }
    let pool = thread_pool(a.threads)?;
    let monitor = JobMonitor::new();
    let bar = progress_bar(
        quiet,
        plan.total_starts() as u64,
        "{spinner} [{elapsed_precise}] starts {pos}/{len} {wide_msg}",
    );
    let res = std::thread::scope(|s| {
        let h = s.spawn(|| pool.install(|| optimize::choice::run_plan(&plan, &monitor)));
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
    write_result_dir(&owned, &rf, &e, res)?;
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

/// `capability.svg` of a design with both motor ratings (SPEC 8): at the
/// steering sample of the worst `linear_min`, the reachable translational
/// accelerations with the `linear_min` and tip-over circles; `None` without
/// ratings.
fn capability_figure(d: &isocaster::design::Design) -> Result<Option<String>> {
    use isocaster::capability::{self, assess};
    let Some(s) = &d.sizing else { return Ok(None) };
    let Some(tr) = capability::Transmission::from_sizing(s) else {
        return Ok(None);
    };
    let mut ws = evaluate::Scratch::new(d.objective.samples);
    let Some(cap) = evaluate::capability_of(d, &mut ws) else {
        return Ok(None);
    };
    let k = cap.value.linear_min.sample;
    let model = d.inertia_model();
    let polygon = assess::section_of_model(&d.caster, &d.betas, &d.objective, &model, &tr, k);
    if polygon.len() < 3 {
        return Ok(None);
    }
    let tip = cap.tip_over.map(|_| ws.capability.tip_over()[k]);
    let svg =
        report::capability_plot::capability_svg(&report::capability_plot::CapabilityFigure {
            name: &d.name,
            sample_angle: d.objective.angle(k),
            steering: d.objective.steering.as_str(),
            polygon: &polygon,
            linear_min: cap.value.linear_min.value,
            tip_over: tip,
        })?;
    Ok(Some(svg))
}

/// Every file `optimize` can write into its output directory.
const OPTIMIZE_OUTPUTS: [&str; 10] = [
    "result.json",
    "capability.svg",
    "history.csv",
    "motors.md",
    "motors.csv",
    "cnpp.svg",
    "convergence.svg",
    "motor-drive.svg",
    "motor-steer.svg",
    "report.html",
];

/// Writes a job's files into `owned`, each atomically, and removes the
/// outputs of an earlier run that this one does not write (e.g. an old
/// `motors.md` beside a new result without sizing).
fn write_result_dir(
    owned: &OutputDir,
    rf: &ProblemFile,
    e: &evaluate::Evaluation,
    res: &isocaster::optimize::JobResult,
) -> Result<()> {
    let dir = owned.path();
    let mut written = vec!["result.json", "history.csv", "cnpp.svg"];
    write_atomic(&dir.join("result.json"), to_json(rf)?.as_bytes())?;
    let hist = isocaster::optimize::result::history_csv(res).context("cannot write history.csv")?;
    write_atomic(&dir.join("history.csv"), hist.as_bytes())?;
    let mut plots: Vec<(String, String)> = Vec::new();
    let mut motors_md = None;
    let d = rf
        .validate(&dir.join("result.json"))
        .map_err(|err| anyhow::anyhow!("internal: result does not validate: {err}"))?;
    if let Some(spec) = &d.sizing {
        let sc = evaluate::assess_once(&d);
        let sz = sc.sizing.expect("sizing present");
        let c = sc.constraints.motor_and_stability();
        let n = d.wheel_count();
        let md = isocaster::motors::markdown(&d.name, &d.caster, n, spec, &sz, &c);
        let md = match rf.result.as_ref().filter(|r| !r.candidates.is_empty()) {
            Some(r) => md + &report::summary::candidates_markdown(&r.candidates),
            None => md,
        };
        write_atomic(&dir.join("motors.md"), md.as_bytes())?;
        let csv = isocaster::motors::csv(&d.name, &d.caster, n, spec, &sz, &c)
            .context("cannot write motors.csv")?;
        write_atomic(&dir.join("motors.csv"), csv.as_bytes())?;
        written.extend(["motors.md", "motors.csv"]);
        // Catalogue motors (SPEC 10): the torque-speed line with the
        // operating points.
        for (which, m, ms) in [
            ("drive", &sz.drive, spec.drive.motor.as_ref()),
            ("steer", &sz.steer, spec.steer.motor.as_ref()),
        ] {
            if let Some(line) = &m.line {
                let part = ms.and_then(|x| x.name()).unwrap_or("catalogue motor");
                let svg =
                    report::motor_plot::motor_plot(&format!("{which} motor: {part}"), line, m)?;
                let file = if which == "drive" {
                    "motor-drive.svg"
                } else {
                    "motor-steer.svg"
                };
                write_atomic(&dir.join(file), svg.as_bytes())?;
                written.push(file);
                plots.push((
                    format!("{file}: {which} motor on its torque-speed line"),
                    svg,
                ));
            }
        }
        motors_md = Some(md);
    }
    let pts: Vec<(f64, f64)> = e
        .metrics
        .samples
        .iter()
        .map(|s| (s.angle_rad, s.kappa))
        .collect();
    let cnpp = report::plot::cnpp(
        &format!(
            "{}: condition number of Λ ({}, {} steering)",
            e.name,
            e.metrics.metric.as_str(),
            e.metrics.steering.as_str()
        ),
        &[(
            format!("best design, κ max {:.6}", e.metrics.kappa_max),
            pts,
        )],
        None,
        match e.metrics.steering {
            isocaster::objective::Steering::Heading => "heading a = β_i + φ_i [°]",
            isocaster::objective::Steering::Common => "common steering angle φ [°]",
        },
    )?;
    write_atomic(&dir.join("cnpp.svg"), cnpp.as_bytes())?;
    plots.insert(
        0,
        ("cnpp.svg: condition number polar plot".to_string(), cnpp),
    );
    if let Some(svg) = capability_figure(&d)? {
        write_atomic(&dir.join("capability.svg"), svg.as_bytes())?;
        written.push("capability.svg");
        plots.push((
            "capability.svg: reachable accelerations at the worst steering sample".to_string(),
            svg,
        ));
    }
    let series: Vec<report::plot::Series> = res
        .starts
        .iter()
        .map(|s| {
            let pts: Vec<(f64, f64)> = s
                .history
                .iter()
                .filter(|h| h.violation <= 0.0)
                .map(|h| (h.evaluations as f64, h.objective))
                .collect();
            (
                format!("start {}", s.start),
                report::plot::steps(&pts, s.evaluations as f64),
            )
        })
        .filter(|(_, p): &report::plot::Series| !p.is_empty())
        .collect();
    if !series.is_empty() {
        let conv = report::plot::lines(
            &format!("{}: best feasible objective per start", e.name),
            "evaluations of the start",
            "objective w_max κ_max + w_mean κ_mean",
            &series,
            &report::plot::LineOpts {
                log_x: true,
                markers: false,
                ..Default::default()
            },
        )?;
        write_atomic(&dir.join("convergence.svg"), conv.as_bytes())?;
        written.push("convergence.svg");
        plots.insert(
            1,
            (
                "convergence.svg: best feasible objective of each start".to_string(),
                conv,
            ),
        );
    }
    let html = report::html::report_html(rf, e, motors_md.as_deref(), &plots);
    write_atomic(&dir.join("report.html"), html.as_bytes())?;
    written.push("report.html");
    owned.remove_stale(&OPTIMIZE_OUTPUTS, &written);
    Ok(())
}

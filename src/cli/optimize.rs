//! `isocaster optimize`: runs the job and writes its output directory
//! (result, history, motor sheet, plots, report).

use std::path::Path;
use std::sync::atomic::Ordering;

use anyhow::Context;
use isocaster::error::Result;
use isocaster::evaluate;
use isocaster::export::{Base, Format};
use isocaster::io::{OutputDir, write_atomic};
use isocaster::optimize::{self, Overrides, problem::JobMonitor};
use isocaster::report;
use isocaster::report::html::Simulation;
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
    let job = &plan.entries[0].job;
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
        let h = s.spawn(|| {
            pool.install(|| {
                if a.exhaustive {
                    optimize::choice::run_plan_exhaustive(&plan, &monitor)
                } else {
                    optimize::choice::run_plan(&plan, &monitor)
                }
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
    write_result_dir(&owned, &rf, &e, &plan, &plan_res)?;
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

/// `capability.svg` of a design with both motor ratings (SPEC 8, 11.3): at
/// the steering sample of the worst `linear_min`, the reachable
/// translational accelerations with the `linear_min` circle, the tip-safe
/// polygon, the friction disc and `safe`; with load cases (SPEC 11.4) the
/// case with the smallest `safe`. `None` without ratings.
fn capability_figure(d: &isocaster::design::Design) -> Result<Option<String>> {
    use isocaster::capability::{self, assess, tipping};
    let Some(s) = &d.sizing else { return Ok(None) };
    let Some(tr) = capability::Transmission::from_sizing(s) else {
        return Ok(None);
    };
    // Each load case as a design of its own (the design itself without).
    let designs: Vec<(Option<&str>, isocaster::design::Design)> = if d.model.cases().is_empty() {
        vec![(None, d.clone())]
    } else {
        d.model
            .cases()
            .iter()
            .map(|c| (Some(c.name.as_str()), d.with_case(c)))
            .collect()
    };
    let mut ws = evaluate::Scratch::new(d.objective.samples);
    let mut pick: Option<(usize, f64)> = None;
    for (i, (_, e)) in designs.iter().enumerate() {
        if let Some(cap) = evaluate::capability_of(e, &mut ws) {
            if pick.is_none_or(|(_, v)| cap.safe < v) {
                pick = Some((i, cap.safe));
            }
        }
    }
    let Some((i, _)) = pick else { return Ok(None) };
    let (case, e) = &designs[i];
    let Some(cap) = evaluate::capability_of(e, &mut ws) else {
        return Ok(None);
    };
    let k = cap.value.linear_min.sample;
    let model = e.inertia_model();
    let polygon = assess::section_of_model(&e.caster, &e.betas, &e.objective, &model, &tr, k);
    if polygon.len() < 3 {
        return Ok(None);
    }
    let tip = cap.tip_over.map(|_| ws.capability.tip_over()[k]);
    let rest = assess::rest_of(&model, s.g);
    let tip_polygon: Option<Vec<[f64; 2]>> = rest.com_height.map(|z| {
        let a = e.objective.angle(k);
        let phis: Vec<f64> = e
            .betas
            .iter()
            .map(|&b| e.objective.steering_angle(a, b))
            .collect();
        let t = tipping::Tipping {
            com: rest.com,
            com_height: z,
            g: s.g,
        };
        tipping::tip_safe_polygon(&e.caster, &e.betas, &phis, &t)
    });
    let svg =
        report::capability_plot::capability_svg(&report::capability_plot::CapabilityFigure {
            name: &d.name,
            sample_angle: e.objective.angle(k),
            steering: e.objective.steering.as_str(),
            polygon: &polygon,
            linear_min: cap.value.linear_min.value,
            tip_over: tip,
            tip_polygon: tip_polygon.as_deref(),
            tip_over_worst: cap.tip_over.map(|t| (t.value, e.objective.angle(t.sample))),
            friction: Some(s.steer.friction_coefficient * s.g),
            safe: Some(cap.safe),
            case: *case,
        })?;
    Ok(Some(svg))
}

/// `base.svg` (SPEC 11.1): the base as built, at the objective's worst
/// steering sample `worst_deg`.
pub(crate) fn base_figure(d: &isocaster::design::Design, worst_deg: f64) -> Result<String> {
    let worst = worst_deg.to_radians();
    let phis: Vec<f64> = d
        .betas
        .iter()
        .map(|&b| d.objective.steering_angle(worst, b))
        .collect();
    let geo = d.geometry.as_ref();
    let housing = geo.map_or(0.0, |g| g.housing_radius);
    let sample = format!("worst sample a = {worst_deg:.1}°");
    let title = format!("{}: footprint", d.name);
    Ok(isocaster::plot::footprint_picture(
        &isocaster::plot::FootprintFigure {
            title: &title,
            caster: &d.caster,
            betas: &d.betas,
            phis: &phis,
            sample: &sample,
            swept_radius: isocaster::footprint::swept_radius(&d.caster, housing),
            clearance: geo.map_or(0.0, |g| g.clearance),
            outline: geo.and_then(|g| g.outline.as_ref()).map(|o| o.vertices()),
            com: d.model.physical().map_or([0.0, 0.0], |p| p.data.com),
        },
    )?)
}

/// A job's best feasible objective after `e` evaluations of each of its
/// starts (the starts side by side: at each start's feasible improvement,
/// the best over all starts so far), as steps up to the longest start.
fn best_so_far(res: &isocaster::optimize::JobResult) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = res
        .starts
        .iter()
        .flat_map(|s| &s.history)
        .filter(|h| h.violation <= 0.0 && h.objective.is_finite())
        .map(|h| (h.evaluations as f64, h.objective))
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut best: Vec<(f64, f64)> = Vec::with_capacity(pts.len());
    for (x, y) in pts {
        match best.last_mut() {
            Some(last) if y >= last.1 => {}
            Some(last) if x == last.0 => last.1 = y,
            _ => best.push((x, y)),
        }
    }
    let end = res.starts.iter().map(|s| s.evaluations).max().unwrap_or(0);
    isocaster::plot::steps(&best, end as f64)
}

/// How many of a motor choice's combinations `convergence.svg` draws in
/// colour, each in the legend (the chosen one and the next best); the
/// rest are grey, one legend entry.
const CONVERGENCE_COLOURED: usize = 5;

/// `convergence.svg` and its caption: the best feasible objective against
/// evaluations, per start for one job; for a motor choice, per
/// combination (each one's best over its starts, [`best_so_far`]), the
/// chosen one first and wide, the next best in colour, the rest grey. A
/// log objective axis when the values span a decade. `None` when nothing
/// feasible was found.
fn convergence_figure(
    e: &evaluate::Evaluation,
    plan: &optimize::choice::Plan,
    pr: &optimize::choice::PlanResult,
) -> Result<Option<(String, String)>> {
    let res = &pr.results[pr.best];
    let choice = plan.is_choice();
    let (series, looks, muted, title, x_label, caption) = if choice {
        // The finished combinations by rank, then the others.
        let order: Vec<usize> = pr
            .candidates
            .iter()
            .filter_map(|c| plan.entries.iter().position(|e| e.motors == c.motors))
            .collect();
        let series: Vec<isocaster::plot::Series> = order
            .iter()
            .enumerate()
            .map(|(k, &i)| {
                let label = format!(
                    "{}. {}{}",
                    k + 1,
                    plan.entries[i].motors.label(),
                    if i == pr.best { " (chosen)" } else { "" }
                );
                (label, best_so_far(&pr.results[i]))
            })
            .filter(|(_, p)| !p.is_empty())
            .collect();
        let n = series.len();
        let muted = (n > CONVERGENCE_COLOURED).then(|| {
            (
                CONVERGENCE_COLOURED,
                format!("{}.–{n}. (grey)", CONVERGENCE_COLOURED + 1),
            )
        });
        let looks = vec![isocaster::plot::Look {
            width: 4,
            ..Default::default()
        }];
        (
            series,
            looks,
            muted,
            format!("{}: best feasible objective per motor combination", e.name),
            "evaluations of each start",
            format!(
                "convergence.svg: best feasible objective of each of the {} motor combinations (over its starts), the chosen one wide",
                plan.entries.len()
            ),
        )
    } else {
        let series: Vec<isocaster::plot::Series> = res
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
                    isocaster::plot::steps(&pts, s.evaluations as f64),
                )
            })
            .filter(|(_, p): &isocaster::plot::Series| !p.is_empty())
            .collect();
        (
            series,
            Vec::new(),
            None,
            format!("{}: best feasible objective per start", e.name),
            "evaluations of the start",
            "convergence.svg: best feasible objective of each start".to_string(),
        )
    };
    if series.is_empty() {
        return Ok(None);
    }
    let ys: Vec<f64> = series
        .iter()
        .flat_map(|(_, p)| p.iter().map(|q| q.1))
        .collect();
    let unit = evaluate::objective_unit(e.metrics.metric);
    // A condition-number objective is at least w_max + w_mean (κ >= 1): a
    // log scale of its excess when that spans a decade and the values do not.
    let cfg = &plan.entries[pr.best].job.design.objective;
    let floor = (unit.is_empty()).then_some(cfg.w_max + cfg.w_mean);
    let positive = ys.iter().all(|&y| y > 0.0);
    let (log_y, y_floor) = match floor {
        _ if positive && isocaster::plot::front::spans_decade(&ys) => (true, None),
        Some(fl) if isocaster::plot::log_above(&ys, fl) => (true, Some(fl)),
        _ => (false, None),
    };
    let y_label = match unit {
        "" => "objective w_max κ_max + w_mean κ_mean".to_string(),
        unit => format!("objective w_max max + w_mean mean of 1 / capability [{unit}]"),
    };
    let y_label = match (log_y, y_floor) {
        (false, _) => y_label,
        (true, None) => format!("{y_label}, log scale"),
        (true, Some(fl)) => format!(
            "objective, log scale of (value − {})",
            isocaster::format::short(fl)
        ),
    };
    let svg = isocaster::plot::lines(
        &title,
        x_label,
        &y_label,
        &series,
        &isocaster::plot::LineOpts {
            log_x: true,
            log_y,
            y_floor,
            markers: false,
            looks,
            muted_from: muted,
            ..Default::default()
        },
    )?;
    Ok(Some((caption, svg)))
}

/// Every file `optimize` can write into its output directory.
const OPTIMIZE_OUTPUTS: [&str; 11] = [
    "result.json",
    "base.svg",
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
    plan: &optimize::choice::Plan,
    plan_res: &optimize::choice::PlanResult,
) -> Result<()> {
    let res = &plan_res.results[plan_res.best];
    let dir = owned.path();
    let mut written = vec!["result.json", "history.csv", "cnpp.svg"];
    write_atomic(&dir.join("result.json"), to_json(rf)?.as_bytes())?;
    let hist = isocaster::optimize::result::history_csv(res).context("cannot write history.csv")?;
    write_atomic(&dir.join("history.csv"), hist.as_bytes())?;
    let mut plots: Vec<(String, String)> = Vec::new();
    let mut motors_md = None;
    let mut checks = Vec::new();
    let d = rf
        .validate(&dir.join("result.json"))
        .map_err(|err| anyhow::anyhow!("internal: result does not validate: {err}"))?;
    if let Some(spec) = &d.sizing {
        let sc = evaluate::assess_once(&d);
        let sz = sc.sizing.expect("sizing present");
        let c = sc.constraints.motor_sheet();
        let n = d.wheel_count();
        let md = isocaster::motors::markdown(
            &d.name,
            &d.caster,
            n,
            spec,
            &sz,
            &c,
            &isocaster::motors::SheetLimits::of(&d),
        );
        checks = isocaster::motors::checks(&sz, &c, &isocaster::motors::SheetLimits::of(&d));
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
    // A constant curve says so in its legend entry (its worst angle is noise).
    let label = if e.metrics.constant {
        format!("κ constant = {:.6}", e.metrics.kappa_max)
    } else {
        format!("best design, κ max {:.6}", e.metrics.kappa_max)
    };
    let cnpp = isocaster::plot::cnpp(
        &format!(
            "{}: condition number of Λ ({}, {} steering)",
            e.name,
            e.metrics.metric.as_str(),
            e.metrics.steering.as_str(),
        ),
        &[(label, pts)],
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
    let base = base_figure(&d, e.metrics.worst_angle_deg)?;
    write_atomic(&dir.join("base.svg"), base.as_bytes())?;
    written.push("base.svg");
    if let Some(svg) = capability_figure(&d)? {
        write_atomic(&dir.join("capability.svg"), svg.as_bytes())?;
        written.push("capability.svg");
        plots.push((
            "capability.svg: reachable accelerations at the worst steering sample".to_string(),
            svg,
        ));
    }
    if let Some((caption, conv)) = convergence_figure(e, plan, plan_res)? {
        write_atomic(&dir.join("convergence.svg"), conv.as_bytes())?;
        written.push("convergence.svg");
        plots.insert(1, (caption, conv));
    }
    // The MuJoCo export beside every physical-model result (SPEC 12).
    let mut known: Vec<String> = OPTIMIZE_OUTPUTS.iter().map(|s| s.to_string()).collect();
    let mut exported: Vec<String> = vec![];
    let sim = if d.model.physical().is_some() {
        Some(match Base::of(&d, &dir.join("result.json")) {
            Ok(base) => {
                super::export::write_files(&base, Format::Mjcf, dir)?;
                exported = base.file_names(Format::Mjcf);
                known.extend(exported.iter().cloned());
                Simulation::Exported {
                    model: exported[0].clone(),
                    scene: dir.join("scene.xml").display().to_string(),
                }
            }
            Err(err) => Simulation::NotExported(format!("{}: {}", err.key, err.message)),
        })
    } else {
        known.push("scene.xml".into());
        None
    };
    let job = &plan.entries[plan_res.best].job;
    let (x, flat) = isocaster::optimize::result::result_x(job, res);
    let holds = isocaster::optimize::active::holds(job, &x, &flat);
    let html = report::html::report_html(
        rf,
        e,
        &report::html::Parts {
            motors_md: motors_md.as_deref(),
            checks: &checks,
            top_view: Some(&base),
            holds: &holds,
            plots: &plots,
            sim: sim.as_ref(),
        },
    );
    write_atomic(&dir.join("report.html"), html.as_bytes())?;
    written.push("report.html");
    written.extend(exported.iter().map(String::as_str));
    let known: Vec<&str> = known.iter().map(String::as_str).collect();
    owned.remove_stale(&known, &written);
    Ok(())
}

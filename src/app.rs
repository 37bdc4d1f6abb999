//! One function per command: files in, library calls, output out.

use std::path::Path;

use anyhow::Context;

use crate::cli::{Cli, Command, SheetFormat, TableFormat};
use crate::design::Design;
use crate::error::{InputError, Result};
use crate::evaluate;
use crate::io::{OutputDir, print_stdout, write_atomic};
use crate::report;
use crate::spec::{self, ProblemFile};

/// Runs a parsed command line.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Evaluate { file, json } => cmd_evaluate(&file, json),
        Command::Optimize {
            file,
            out,
            seed,
            solver,
            threads,
            quiet,
            json,
        } => cmd_optimize(
            &file,
            out.as_deref(),
            seed,
            solver.as_deref(),
            threads,
            quiet,
            json,
        ),
        Command::Motors {
            file,
            format,
            json,
            out,
            quiet,
        } => cmd_motors(
            &file,
            if json { SheetFormat::Json } else { format },
            out.as_deref(),
            quiet,
        ),
        Command::Compare {
            files,
            json,
            format,
        } => cmd_compare(&files, if json { TableFormat::Json } else { format }),
        Command::Sweep {
            file,
            x,
            y,
            metric,
            out,
            threads,
            quiet,
            json,
        } => cmd_sweep(&SweepArgs {
            file: &file,
            x: x.as_deref(),
            y: y.as_deref(),
            metric,
            out: out.as_deref(),
            threads: threads.as_deref(),
            quiet,
            json,
        }),
        Command::Simulate {
            file,
            twist,
            time,
            steps,
            initial_deg,
            out,
            json,
            quiet,
        } => cmd_simulate(&SimulateArgs {
            file: &file,
            twist: twist.as_deref(),
            time: time.as_deref(),
            steps: &steps,
            initial_deg: initial_deg.as_deref(),
            out: out.as_deref(),
            json,
            quiet,
        }),
        Command::Reproduce { out, quiet, json } => cmd_reproduce(&out, quiet, json),
        Command::Init {
            file,
            model,
            force,
            quiet,
        } => cmd_init(&file, model, force, quiet),
        Command::Pareto {
            file,
            objectives,
            points,
            out,
            threads,
            quiet,
            json,
        } => cmd_pareto(&ParetoArgs {
            file: &file,
            objectives: &objectives,
            points,
            out: out.as_deref(),
            threads,
            quiet,
            json,
        }),
    }
}

/// `isocaster init`: a complete problem file of the chosen model.
fn cmd_init(file: &Path, model: crate::cli::InitModel, force: bool, quiet: bool) -> Result<()> {
    use crate::design::ModelKind;
    if !force && file.exists() {
        return Err(usage(format!(
            "init: {} exists (use --force to overwrite it)",
            file.display()
        )));
    }
    let kind = match model {
        crate::cli::InitModel::Thesis => ModelKind::Thesis,
        crate::cli::InitModel::Physical => ModelKind::Physical,
    };
    // The name must be a plain name (it becomes a directory under results/).
    let name = file
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| crate::spec::is_plain_name(s))
        .unwrap_or("my-base");
    let text = crate::template::problem_text(kind, name);
    // The template must read back: a broken template is a bug, not bad input.
    crate::spec::parse(&text, file)
        .and_then(|pf| pf.validate_problem(file))
        .map_err(|e| anyhow::anyhow!("internal: the init template does not validate: {e}"))?;
    write_atomic(file, text.as_bytes())?;
    if !quiet {
        eprintln!(
            "wrote {} ({} model; every key is described in docs/FILES.md)",
            file.display(),
            kind.as_str()
        );
    }
    Ok(())
}

fn cmd_reproduce(out: &Path, quiet: bool, json: bool) -> Result<()> {
    let start = std::time::Instant::now();
    let progress = |line: &str| {
        if !quiet {
            eprintln!("{line}");
        }
    };
    let r = crate::reproduce::reproduce(out, &progress)?;
    if !quiet {
        let (agree, differ) = r.tally();
        eprintln!(
            "{} entries ({agree} agree, {differ} differ), {} files in {} ({:.2} s); see {}",
            r.entries.len(),
            r.files().len(),
            out.display(),
            start.elapsed().as_secs_f64(),
            r.readme.display()
        );
    }
    if json {
        print_stdout(&to_json(&r.entries)?)?;
    }
    Ok(())
}

/// Silences the default panic report (message and backtrace): the binary
/// reports a panic once, from the main thread, after the unwinding has
/// cleaned up (see `main.rs` and [`panic_message`]).
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|_| {}));
}

/// The message of a panic payload.
#[must_use]
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown".to_string())
}

fn load(file: &Path) -> Result<(ProblemFile, Design)> {
    Ok(spec::load(file)?)
}

fn to_json<T: serde::Serialize>(v: &T) -> Result<String> {
    let mut s = serde_json::to_string_pretty(v).context("cannot serialise to JSON")?;
    s.push('\n');
    Ok(s)
}

fn cmd_evaluate(file: &Path, json: bool) -> Result<()> {
    let (_, d) = load(file)?;
    let e = evaluate::evaluate(&d);
    if json {
        print_stdout(&to_json(&e)?)?;
    } else {
        let mut text = report::summary::evaluation_text(&e);
        text.push_str(&report::summary::assumptions_text(&d));
        print_stdout(&text)?;
    }
    Ok(())
}

fn cmd_compare(files: &[std::path::PathBuf], format: TableFormat) -> Result<()> {
    if files.is_empty() {
        return Err(crate::error::Error::Usage(
            "compare needs at least one file".into(),
        ));
    }
    let mut items = Vec::with_capacity(files.len());
    for f in files {
        let (_, d) = load(f)?;
        items.push((f.display().to_string(), evaluate::evaluate(&d)));
    }
    let ranked = crate::compare::rank(items);
    let text = match format {
        TableFormat::Text => crate::compare::text(&ranked),
        TableFormat::Md => crate::compare::markdown(&ranked),
        TableFormat::Csv => crate::compare::csv(&ranked).context("cannot write CSV")?,
        TableFormat::Json => to_json(&ranked)?,
    };
    Ok(print_stdout(&text)?)
}

fn cmd_motors(file: &Path, format: SheetFormat, out: Option<&Path>, quiet: bool) -> Result<()> {
    let (_, d) = load(file)?;
    let Some(spec) = &d.sizing else {
        return Err(InputError::new(
            file,
            "sizing",
            "missing: the motor sheet needs a `sizing` block",
        )
        .into());
    };
    let (sz, _margin, c) = evaluate::constraints_of(
        &d.caster,
        &d.betas,
        Some(spec),
        d.margin_min,
        d.physical.as_ref().map(|p| &p.data),
    );
    let sz = sz.expect("sizing present");
    let n = d.wheel_count();
    let text = match format {
        SheetFormat::Md => crate::motors::markdown(&d.name, &d.caster, n, spec, &sz, &c),
        SheetFormat::Csv => {
            crate::motors::csv(&d.name, &d.caster, n, spec, &sz, &c).context("cannot write CSV")?
        }
        SheetFormat::Json => to_json(&crate::motors::json(&d.name, &d.caster, n, spec, &sz, &c))?,
    };
    match out {
        Some(dir) => {
            let path = dir.join(match format {
                SheetFormat::Md => "motors.md",
                SheetFormat::Csv => "motors.csv",
                SheetFormat::Json => "motors.json",
            });
            write_atomic(&path, text.as_bytes())?;
            if !quiet {
                eprintln!("wrote {}", path.display());
            }
        }
        None => print_stdout(&text)?,
    }
    Ok(())
}

/// A progress bar on stderr, drawn only when stderr is a terminal and the
/// command is not `--quiet`.
fn progress_bar(quiet: bool, len: u64, template: &str) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if quiet || !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let b = indicatif::ProgressBar::new(len);
    b.set_style(
        indicatif::ProgressStyle::with_template(template)
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    b
}

/// Most worker threads of `--threads`.
pub const MAX_THREADS: usize = 1024;

/// A rayon pool of `threads` workers (default: all cores, or
/// `RAYON_NUM_THREADS`).
fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool> {
    Ok(rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .context("cannot start worker threads")?)
}

/// Set by the signal handler; polled by running jobs.
static INTERRUPTED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Catches SIGINT (Ctrl-C), SIGTERM (a scheduler, `kill`) and SIGHUP (a
/// closed terminal) alike: each sets [`INTERRUPTED`], which `optimize`,
/// `sweep` and `simulate` poll. A second signal does not kill the job
/// either; it finishes its cleanup and exits 1.
fn install_interrupt_handler() -> Result<()> {
    static ONCE: std::sync::OnceLock<Result<(), String>> = std::sync::OnceLock::new();
    ONCE.get_or_init(|| {
        ctrlc::set_handler(|| {
            INTERRUPTED.store(true, std::sync::atomic::Ordering::SeqCst);
        })
        .map_err(|e| e.to_string())
    })
    .clone()
    .map_err(|e| anyhow::anyhow!("cannot install the signal handler: {e}").into())
}

/// The error of a job stopped by a signal (exit 1).
fn interrupted_error(what: &str) -> crate::error::Error {
    anyhow::anyhow!("interrupted: {what}").into()
}

fn cmd_optimize(
    file: &Path,
    out: Option<&Path>,
    seed: Option<u64>,
    solver: Option<&str>,
    threads: Option<usize>,
    quiet: bool,
    json: bool,
) -> Result<()> {
    use crate::optimize::{self, Overrides, problem::Shared};
    use std::sync::atomic::Ordering;

    install_interrupt_handler()?;
    INTERRUPTED.store(false, Ordering::SeqCst);
    let pf = spec::read(file)?;
    let ov = Overrides {
        seed,
        solver: solver.and_then(crate::spec::SolverName::parse),
    };
    let plan = optimize::choice::Plan::prepare(&pf, file, &ov)?;
    let job = &plan.entries[0].2;
    if threads == Some(0) {
        return Err(crate::error::Error::Usage(
            "--threads must be at least 1".into(),
        ));
    }
    if let Some(t) = threads.filter(|&t| t > MAX_THREADS) {
        return Err(usage(format!("--threads: at most {MAX_THREADS} (got {t})")));
    }
    let dir = out
        .map(Path::to_path_buf)
        .unwrap_or_else(|| Path::new("results").join(&job.design.name));
    let owned = OutputDir::claim(
        &dir,
        if out.is_some() {
            "--out"
        } else {
            "output directory"
        },
    )?;
    if !quiet {
        for n in &job.notes {
            eprintln!("note: {n}");
        }
    }
    let pool = thread_pool(threads)?;
    let shared = Shared::new();
    let bar = progress_bar(
        quiet,
        plan.total_starts() as u64,
        "{spinner} [{elapsed_precise}] starts {pos}/{len} {wide_msg}",
    );
    let res = std::thread::scope(|s| {
        let h = s.spawn(|| pool.install(|| optimize::choice::run_plan(&plan, &shared)));
        while !h.is_finished() {
            std::thread::sleep(std::time::Duration::from_millis(40));
            if INTERRUPTED.load(Ordering::SeqCst) {
                shared.interrupt.store(true, Ordering::SeqCst);
            }
            let best = shared.best();
            bar.set_position(shared.starts_done.load(Ordering::Relaxed));
            bar.set_message(format!(
                "{} evaluations, best objective {}",
                shared.evaluations.load(Ordering::Relaxed),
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
    if json {
        print_stdout(&to_json(&rf)?)?;
    }
    if !quiet {
        eprint!("{}", report::summary::optimize_text(&rf, &e, res, &dir));
    }
    if res.interrupted {
        return Err(anyhow::anyhow!(
            "interrupted: the best design so far is in {}",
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

struct ParetoArgs<'a> {
    file: &'a Path,
    objectives: &'a str,
    points: usize,
    out: Option<&'a Path>,
    threads: Option<usize>,
    quiet: bool,
    json: bool,
}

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

fn cmd_pareto(a: &ParetoArgs) -> Result<()> {
    use crate::optimize::{self, Job, Overrides, problem::Shared};
    use crate::pareto;
    use std::sync::atomic::Ordering;

    let pf = spec::read(a.file)?;
    let base = Job::prepare(&pf, a.file, &Overrides::default())?;
    let (ca, cb) = pareto::parse_objectives(a.objectives).map_err(usage)?;
    for c in [ca, cb] {
        if !pareto::available(&base, c) {
            return Err(usage(format!(
                "--objectives: `{}` needs both motors with a rating in {}",
                pareto::criterion_name(c),
                a.file.display()
            )));
        }
    }
    if a.points < 2 {
        return Err(usage(format!(
            "--points must be at least 2 (got {})",
            a.points
        )));
    }
    if a.threads == Some(0) {
        return Err(usage("--threads must be at least 1"));
    }
    let dir = a
        .out
        .map(Path::to_path_buf)
        .unwrap_or_else(|| Path::new("results").join(&base.design.name));
    let pool = thread_pool(a.threads)?;
    install_interrupt_handler()?;
    INTERRUPTED.store(false, Ordering::SeqCst);
    let bar = progress_bar(
        a.quiet,
        a.points as u64,
        "{spinner} [{elapsed_precise}] points {pos}/{len} {wide_msg}",
    );
    let run_job = |job: &Job| -> Option<optimize::JobResult> {
        if INTERRUPTED.load(Ordering::SeqCst) {
            return None;
        }
        let shared = Shared::new();
        let res = std::thread::scope(|s| {
            let h = s.spawn(|| pool.install(|| optimize::run(job, &shared)));
            while !h.is_finished() {
                std::thread::sleep(std::time::Duration::from_millis(40));
                if INTERRUPTED.load(Ordering::SeqCst) {
                    shared.interrupt.store(true, Ordering::SeqCst);
                }
                bar.set_message(format!(
                    "{} evaluations",
                    shared.evaluations.load(Ordering::Relaxed)
                ));
            }
            h.join()
        });
        res.ok()
    };
    let front = pareto::trace(&base, ca, cb, a.points, run_job, |_| bar.inc(1));
    bar.finish_and_clear();
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let mut out_points = Vec::new();
    for (i, p) in front.points.iter().enumerate() {
        let name = format!("point-{i:02}.json");
        let file = if p.dominated {
            None
        } else {
            let (mut rf, _) = optimize::result::result_file(&pf, &p.job, &p.result);
            rf.name = Some(format!("{}-point-{i:02}", base.design.name));
            write_atomic(&dir.join(&name), to_json(&rf)?.as_bytes())?;
            Some(name)
        };
        out_points.push(ParetoPointJson {
            point: i,
            file,
            a: p.a,
            b: p.b,
            variables: p
                .job
                .model
                .space
                .names()
                .into_iter()
                .zip(p.x.iter().copied())
                .collect(),
            epsilon: p.epsilon,
            feasible: p.feasible,
            dominated: p.dominated,
        });
    }
    write_atomic(&dir.join("pareto.csv"), pareto::csv(&front).as_bytes())?;
    let title = format!(
        "{}: {} against {}",
        base.design.name,
        pareto::criterion_name(ca),
        pareto::criterion_name(cb)
    );
    write_atomic(
        &dir.join("pareto.svg"),
        pareto::svg(&front, &title).as_bytes(),
    )?;
    if a.json {
        print_stdout(&to_json(&serde_json::json!({
            "objectives": [pareto::criterion_name(ca), pareto::criterion_name(cb)],
            "interrupted": front.interrupted,
            "points": out_points,
        }))?)?;
    }
    for p in out_points.iter().filter(|p| p.dominated) {
        eprintln!(
            "note: point {:02} ({} {}, {} {}) is dominated: dropped",
            p.point,
            pareto::criterion_name(ca),
            p.a,
            pareto::criterion_name(cb),
            p.b
        );
    }
    if !a.quiet {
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

/// `capability.svg` of a design with both motor ratings (SPEC 8): at the
/// steering sample of the worst `linear_min`, the reachable translational
/// accelerations with the `linear_min` and tip-over circles; `None` without
/// ratings.
fn capability_figure(d: &crate::design::Design) -> Result<Option<String>> {
    use crate::capability::{self, assess};
    let Some(s) = &d.sizing else { return Ok(None) };
    let Some(tr) = capability::Transmission::from_sizing(s) else {
        return Ok(None);
    };
    let mut ws = capability::Workspace::new(d.objective.samples);
    let Some(cap) = evaluate::capability_of(d, &mut ws) else {
        return Ok(None);
    };
    let k = cap.value.linear_min.sample;
    let model = d.inertia_model();
    let polygon = assess::section_of_model(&d.caster, &d.betas, &d.objective, &model, &tr, k);
    if polygon.len() < 3 {
        return Ok(None);
    }
    let tip = cap.tip_over.map(|_| ws.tip_over()[k]);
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
    res: &crate::optimize::JobResult,
) -> Result<()> {
    let dir = owned.path();
    let mut written = vec!["result.json", "history.csv", "cnpp.svg"];
    write_atomic(&dir.join("result.json"), to_json(rf)?.as_bytes())?;
    let hist = crate::optimize::result::history_csv(res).context("cannot write history.csv")?;
    write_atomic(&dir.join("history.csv"), hist.as_bytes())?;
    let mut plots: Vec<(String, String)> = Vec::new();
    let mut motors_md = None;
    let d = rf
        .validate(&dir.join("result.json"))
        .map_err(|err| anyhow::anyhow!("internal: result does not validate: {err}"))?;
    if let Some(spec) = &d.sizing {
        let (sz, _m, c) = evaluate::constraints_of(
            &d.caster,
            &d.betas,
            Some(spec),
            d.margin_min,
            d.physical.as_ref().map(|p| &p.data),
        );
        let sz = sz.expect("sizing present");
        let n = d.wheel_count();
        let md = crate::motors::markdown(&d.name, &d.caster, n, spec, &sz, &c);
        let md = match rf.result.as_ref().filter(|r| !r.candidates.is_empty()) {
            Some(r) => md + &report::summary::candidates_markdown(&r.candidates),
            None => md,
        };
        write_atomic(&dir.join("motors.md"), md.as_bytes())?;
        let csv = crate::motors::csv(&d.name, &d.caster, n, spec, &sz, &c)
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
            crate::objective::Steering::Heading => "heading a = β_i + φ_i [°]",
            crate::objective::Steering::Common => "common steering angle φ [°]",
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

// --- sweep and simulate ----------------------------------------------------

/// Arguments of [`cmd_sweep`] as typed: they are parsed here, not by clap,
/// so that every mistake is one line naming the flag (exit 2).
struct SweepArgs<'a> {
    file: &'a Path,
    x: Option<&'a str>,
    y: Option<&'a str>,
    metric: crate::sweep::SweepMetric,
    out: Option<&'a Path>,
    threads: Option<&'a str>,
    quiet: bool,
    json: bool,
}

fn usage(msg: impl Into<String>) -> crate::error::Error {
    crate::error::Error::Usage(msg.into())
}

fn cmd_sweep(a: &SweepArgs) -> Result<()> {
    use crate::sweep::{self, Axis};

    let x = a.x.ok_or_else(|| {
        usage("sweep: --x NAME:MIN:MAX:STEPS is required (e.g. --x b:0.01:0.1:20)")
    })?;
    let x = Axis::parse("--x", x).map_err(usage)?;
    let y =
        a.y.map(|s| Axis::parse("--y", s))
            .transpose()
            .map_err(usage)?;
    if let Some(y) = &y {
        if y.index == x.index {
            return Err(usage(format!(
                "--y: parameter `{}` is already swept by --x (choose another one)",
                y.name
            )));
        }
    }
    let threads = match a.threads {
        None => None,
        Some(t) => match t.trim().parse::<usize>() {
            Ok(n) if (1..=MAX_THREADS).contains(&n) => Some(n),
            _ => {
                return Err(usage(format!(
                    "--threads: must be an integer from 1 to {MAX_THREADS} (got `{}`)",
                    crate::error::quote(t)
                )));
            }
        },
    };
    let total = x.steps * y.as_ref().map_or(1, |y| y.steps);
    if total > sweep::MAX_POINTS {
        return Err(usage(format!(
            "--y: the grid has {} x {} = {total} points, at most {} are allowed (fewer STEPS)",
            x.steps,
            y.as_ref().map_or(1, |y| y.steps),
            sweep::MAX_POINTS
        )));
    }
    install_interrupt_handler()?;
    INTERRUPTED.store(false, std::sync::atomic::Ordering::SeqCst);
    let (_, d) = load(a.file)?;
    if d.objective.metric.is_acceleration() {
        return Err(InputError::new(
            a.file,
            "objective.metric",
            format!(
                "sweep maps condition numbers; `{}` is not supported here yet (evaluate or optimize the design instead)",
                d.objective.metric.as_str()
            ),
        )
        .into());
    }
    for (flag, ax) in std::iter::once(("--x", &x)).chain(y.as_ref().map(|y| ("--y", y))) {
        ax.check_model(&d)
            .map_err(|m| usage(format!("{flag}: {m}")))?;
    }
    // Every grid point must lie in the model's domain: check the corners.
    for xv in [x.min, x.max] {
        for yv in y
            .as_ref()
            .map_or(vec![None], |y| vec![Some(y.min), Some(y.max)])
        {
            let mut c = d.caster;
            *c.get_mut(x.index) = xv;
            if let (Some(ya), Some(v)) = (&y, yv) {
                *c.get_mut(ya.index) = v;
            }
            let checked = if d.physical.is_some() {
                c.check_params(&crate::spec::PHYSICAL_PARAMS)
            } else {
                c.check()
            };
            if let Err((k, m)) = checked {
                let flag = match &y {
                    Some(ya) if ya.name == k => "--y",
                    _ => "--x",
                };
                return Err(usage(format!(
                    "{flag}: the grid reaches a design outside the model's domain ({k}: {m})"
                )));
            }
        }
    }
    let dir = a
        .out
        .map(Path::to_path_buf)
        .unwrap_or_else(|| Path::new("results").join(&d.name).join("sweep"));
    let _owned = OutputDir::claim(
        &dir,
        if a.out.is_some() {
            "--out"
        } else {
            "output directory"
        },
    )?;
    let bar = progress_bar(
        a.quiet,
        total as u64,
        "{spinner} [{elapsed_precise}] {bar:30} {pos}/{len} grid points, eta {eta}",
    );
    let pool = thread_pool(threads)?;
    let s = pool
        .install(|| sweep::run_until(&d, &x, y.as_ref(), a.metric, &|| bar.inc(1), &INTERRUPTED));
    bar.finish_and_clear();
    // A partial grid is discarded: the directory keeps what it had before.
    let Some(s) = s else {
        return Err(interrupted_error(&format!(
            "the sweep was stopped; nothing was written to {}",
            crate::error::quote_path(&dir)
        )));
    };
    let csv = sweep::csv(&s).context("cannot write sweep.csv")?;
    write_atomic(&dir.join("sweep.csv"), csv.as_bytes())?;
    let svg = sweep::svg(&s).context("cannot draw sweep.svg")?;
    write_atomic(&dir.join("sweep.svg"), svg.as_bytes())?;
    if a.json {
        print_stdout(&to_json(&s)?)?;
    }
    if !a.quiet {
        eprint!("{}", sweep::summary(&s));
        eprintln!(
            "wrote {} and {}",
            dir.join("sweep.csv").display(),
            dir.join("sweep.svg").display()
        );
    }
    Ok(())
}

/// Arguments of [`cmd_simulate`] as typed (parsed here, see [`SweepArgs`]).
struct SimulateArgs<'a> {
    file: &'a Path,
    twist: Option<&'a str>,
    time: Option<&'a str>,
    steps: &'a str,
    initial_deg: Option<&'a str>,
    out: Option<&'a Path>,
    json: bool,
    quiet: bool,
}

/// Most RK4 steps of `simulate` (the output holds every sample).
pub const MAX_SIM_STEPS: usize = 1_000_000;
/// Most wheel samples (`steps x wheels`) of `simulate`: simulation.csv stays
/// within ~100 MB.
pub const MAX_SIM_VALUES: usize = 1_000_000;

/// Parses a comma-separated list of finite numbers given to `flag`.
fn parse_numbers(flag: &str, s: &str) -> Result<Vec<f64>> {
    s.split(',')
        .map(|t| {
            let t = t.trim();
            let v: f64 = t.parse().map_err(|_| {
                usage(format!(
                    "{flag}: `{t}` in `{s}` is not a number (expected comma-separated numbers)"
                ))
            })?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(usage(format!("{flag}: `{t}` in `{s}` must be finite")))
            }
        })
        .collect()
}

/// The simulation as CSV: `time [s]`, then per wheel `i` (1-based)
/// `rho_dot_i [rad/s]`, `rho_i [rad]`, `phi_dot_i [rad/s]`, `phi_i [rad]`;
/// one row per sample. Numbers to 10 significant digits
/// ([`crate::report::format::csv_cell`], scientific for tiny magnitudes
/// such as `6.1e-17`).
fn simulation_csv(sim: &crate::simulate::Simulation) -> anyhow::Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["time".to_string()];
    for i in 1..=sim.wheels.len() {
        for c in ["rho_dot", "rho", "phi_dot", "phi"] {
            header.push(format!("{c}_{i}"));
        }
    }
    w.write_record(&header)?;
    let mut row = Vec::with_capacity(header.len());
    for (k, t) in sim.time.iter().enumerate() {
        row.clear();
        row.push(crate::report::format::csv_cell(*t));
        for s in &sim.wheels {
            for v in [s.rho_dot[k], s.rho[k], s.phi_dot[k], s.phi[k]] {
                row.push(crate::report::format::csv_cell(v));
            }
        }
        w.write_record(&row)?;
    }
    Ok(crate::io::finish_csv(w)?)
}

/// The largest steering rate the sizing's steering motor allows [rad/s]:
/// its maximum speed (a catalogue motor's free speed) over `G_steer`, with
/// where it comes from; `None` without sizing or steering motor rating.
fn steering_rate_limit(d: &Design) -> Option<(f64, String)> {
    let spec = d.sizing.as_ref()?;
    let (sz, _, _) = evaluate::constraints_of(
        &d.caster,
        &d.betas,
        Some(spec),
        d.margin_min,
        d.physical.as_ref().map(|p| &p.data),
    );
    let m = sz?.steer;
    let (rpm, src) = match (&m.line, &m.rating) {
        (Some(l), _) => (l.free_speed_rpm, "free speed"),
        (None, Some(r)) => (r.max_speed_rpm, "max_speed_rpm"),
        _ => return None,
    };
    let lim = rpm * std::f64::consts::TAU / 60.0 / m.gear_ratio;
    (lim.is_finite() && lim > 0.0).then(|| {
        (
            lim,
            format!(
                "steering motor {src} {} rpm / G_steer {}",
                crate::report::format::fixed_trimmed(rpm, 1),
                crate::report::format::fixed_trimmed(m.gear_ratio, 3)
            ),
        )
    })
}

fn cmd_simulate(a: &SimulateArgs) -> Result<()> {
    use crate::simulate::{self, SimulationSpec};
    use report::plot::{self, Panel};

    let twist_s = a
        .twist
        .ok_or_else(|| usage("simulate: --twist VX,VY,WZ is required (e.g. --twist 0.5,0,0)"))?;
    let tw = parse_numbers("--twist", twist_s)?;
    let [vx, vy, wz] = tw[..] else {
        return Err(usage(format!(
            "--twist: expected three numbers VX,VY,WZ (m/s, m/s, rad/s), got {} in `{twist_s}`",
            tw.len()
        )));
    };
    let time_s = a
        .time
        .ok_or_else(|| usage("simulate: --time T is required (seconds, e.g. --time 1)"))?;
    let duration = match time_s.trim().parse::<f64>() {
        Ok(t) if t.is_finite() && t > 0.0 => t,
        _ => {
            return Err(usage(format!(
                "--time: must be a finite number of seconds > 0 (got `{time_s}`)"
            )));
        }
    };
    install_interrupt_handler()?;
    INTERRUPTED.store(false, std::sync::atomic::Ordering::SeqCst);
    let steps = match a.steps.trim().parse::<usize>() {
        Ok(n) if (1..=MAX_SIM_STEPS).contains(&n) => n,
        _ => {
            return Err(usage(format!(
                "--steps: must be an integer between 1 and {MAX_SIM_STEPS} (got `{}`)",
                a.steps
            )));
        }
    };
    let (_, d) = load(a.file)?;
    let n = d.wheel_count();
    if steps.saturating_mul(n) > MAX_SIM_VALUES {
        return Err(usage(format!(
            "--steps: {steps} steps x {n} wheels exceeds {MAX_SIM_VALUES} wheel samples \
             (at most {} steps for {n} wheels)",
            MAX_SIM_VALUES / n
        )));
    }
    let min_steps = simulate::min_stable_steps(&d.caster, &[vx, vy, wz], duration);
    if (steps as f64) < min_steps {
        return Err(usage(format!(
            "--steps: {steps} RK4 steps are too few for a stable step: this twist and \
             --time need at least {min_steps} (step dt <= {} b / (|v| + h |w|))",
            simulate::STABLE_STEP
        )));
    }
    let initial_deg = match a.initial_deg {
        None => vec![0.0; n],
        Some(s) => {
            let v = parse_numbers("--initial-deg", s)?;
            if v.len() != n {
                return Err(usage(format!(
                    "--initial-deg: gives {} angles but {} has {n} wheels (one angle per wheel)",
                    v.len(),
                    a.file.display()
                )));
            }
            v
        }
    };
    let spec = SimulationSpec {
        twist: [vx, vy, wz],
        initial_phi: initial_deg.iter().map(|x| x.to_radians()).collect(),
        duration,
        steps,
    };
    let dir = a
        .out
        .map(Path::to_path_buf)
        .unwrap_or_else(|| Path::new("results").join(&d.name).join("simulation"));
    let _owned = OutputDir::claim(
        &dir,
        if a.out.is_some() {
            "--out"
        } else {
            "output directory"
        },
    )?;
    // An interrupted simulation is discarded: the directory keeps what it had.
    let sim = match simulate::simulate_until(&d.caster, &d.betas, &spec, &INTERRUPTED) {
        Ok(sim) => sim,
        Err(simulate::SimulateError::Interrupted) => {
            return Err(interrupted_error(&format!(
                "the simulation was stopped; nothing was written to {}",
                crate::error::quote_path(&dir)
            )));
        }
        Err(e) => return Err(usage(format!("simulate: {e}"))),
    };

    write_atomic(
        &dir.join("simulation.csv"),
        simulation_csv(&sim)
            .context("cannot write simulation.csv")?
            .as_bytes(),
    )?;

    // Plots: at most ~2000 points per series (the CSV has every sample).
    let len = sim.time.len();
    let stride = len.div_ceil(2000).max(1);
    let idx: Vec<usize> = (0..len)
        .step_by(stride)
        .chain((len > 0 && (len - 1) % stride != 0).then_some(len - 1))
        .collect();
    let fmt = |v: f64| crate::report::format::fixed_trimmed(v, 4);
    let series = |f: &dyn Fn(&simulate::WheelSeries, usize) -> f64| -> Vec<plot::Series> {
        sim.wheels
            .iter()
            .zip(&d.betas)
            .enumerate()
            .map(|(i, (w, b))| {
                (
                    format!("wheel {} (β = {}°)", i + 1, fmt(b.to_degrees())),
                    idx.iter().map(|&k| (sim.time[k], f(w, k))).collect(),
                )
            })
            .collect()
    };
    let t_label = "time t [s]".to_string();
    let panels = [
        Panel {
            title: "Drive rates".into(),
            x_label: t_label.clone(),
            y_label: "drive rate ρ̇ [rad/s]".into(),
            series: series(&|w, k| w.rho_dot[k]),
        },
        Panel {
            title: "Drive angles".into(),
            x_label: t_label.clone(),
            y_label: "drive angle ρ [rad]".into(),
            series: series(&|w, k| w.rho[k]),
        },
        Panel {
            title: "Steering rates".into(),
            x_label: t_label.clone(),
            y_label: "steering rate φ̇ [°/s]".into(),
            series: series(&|w, k| w.phi_dot[k].to_degrees()),
        },
        Panel {
            title: "Steering angles".into(),
            x_label: t_label,
            y_label: "steering angle φ [°]".into(),
            series: series(&|w, k| w.phi[k].to_degrees()),
        },
    ];
    // The steering-rate limit of the sizing: motor max speed / G_steer.
    let steer_limit = steering_rate_limit(&d);
    if let Some((lim, what)) = &steer_limit {
        let peak = sim
            .wheels
            .iter()
            .flat_map(|w| w.phi_dot.iter())
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        if peak > *lim {
            eprintln!(
                "warning: the commanded motion needs a steering rate of {} °/s, above the limit of {} °/s ({what})",
                fmt(peak.to_degrees()),
                fmt(lim.to_degrees())
            );
        }
    }
    let limits = [
        None,
        None,
        steer_limit.as_ref().map(|(l, _)| {
            (
                l.to_degrees(),
                format!("± steering-rate limit ({} °/s)", fmt(l.to_degrees())),
            )
        }),
        None,
    ];
    let twist_text = format!(
        "twist (ẋ, ẏ, θ̇) = ({} m/s, {} m/s, {} rad/s)",
        fmt(vx),
        fmt(vy),
        fmt(wz)
    );
    let svg = plot::panels_with_limits(
        &format!("{}: {twist_text}, T = {} s", d.name, fmt(duration)),
        &panels,
        &limits,
    )
    .context("cannot draw simulation.svg")?;
    write_atomic(&dir.join("simulation.svg"), svg.as_bytes())?;
    let finals = simulate::final_angles(&sim);
    let base = plot::base_picture(
        &format!(
            "{}: wheels at t = 0 and {} s, twist ({}, {}, {})",
            d.name,
            fmt(duration),
            fmt(vx),
            fmt(vy),
            fmt(wz)
        ),
        d.caster.h,
        d.caster.b,
        &d.betas,
        &[
            ("initial (t = 0)".to_string(), spec.initial_phi.clone()),
            (format!("final (t = {} s)", fmt(duration)), finals.clone()),
        ],
    )
    .context("cannot draw base.svg")?;
    write_atomic(&dir.join("base.svg"), base.as_bytes())?;

    #[derive(serde::Serialize)]
    struct WheelFinal {
        wheel: usize,
        beta_deg: f64,
        initial_deg: f64,
        final_deg: f64,
        final_rad: f64,
        final_rho_rad: f64,
    }
    #[derive(serde::Serialize)]
    struct SimulateReport<'a> {
        name: &'a str,
        twist: [f64; 3],
        duration: f64,
        steps: usize,
        wheels: Vec<WheelFinal>,
    }
    let wheels: Vec<WheelFinal> = (0..n)
        .map(|i| WheelFinal {
            wheel: i + 1,
            beta_deg: d.betas[i].to_degrees(),
            initial_deg: initial_deg[i],
            final_deg: finals[i].to_degrees(),
            final_rad: finals[i],
            final_rho_rad: sim.wheels[i].rho.last().copied().unwrap_or(f64::NAN),
        })
        .collect();
    if a.quiet {
        return Ok(());
    }
    if a.json {
        print_stdout(&to_json(&SimulateReport {
            name: &d.name,
            twist: spec.twist,
            duration,
            steps,
            wheels,
        })?)?;
    } else {
        let mut t = format!(
            "{}: {twist_text} for {} s ({steps} RK4 steps)\n",
            d.name,
            fmt(duration)
        );
        t.push_str("wheel  beta [deg]  initial [deg]  final [deg]  rolled rho [rad]\n");
        for w in &wheels {
            // Three decimals, without a sign on a value that rounds to zero.
            let f3 = |v: f64| {
                let s = format!("{v:.3}");
                match s.strip_prefix('-') {
                    Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
                    _ => s,
                }
            };
            t.push_str(&format!(
                "{:>5}  {:>10}  {:>13}  {:>11}  {:>16}\n",
                w.wheel,
                f3(w.beta_deg),
                f3(w.initial_deg),
                f3(w.final_deg),
                f3(w.final_rho_rad)
            ));
        }
        print_stdout(&t)?;
    }
    eprintln!(
        "wrote {}, simulation.svg and base.svg",
        dir.join("simulation.csv").display()
    );
    Ok(())
}

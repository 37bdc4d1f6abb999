//! One function per command: files in, library calls, output out.

use std::path::Path;

use anyhow::Context;

use crate::cli::{Cli, Command, SheetFormat, TableFormat};
use crate::error::{InputError, Result};
use crate::evaluate;
use crate::io::{print_stdout, write_atomic};
use crate::model::Design;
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
        Command::Motors { file, format, out } => cmd_motors(&file, format, out.as_deref()),
        Command::Compare {
            files,
            json,
            format,
        } => cmd_compare(&files, json, format),
    }
}

/// Turns a panic into one line on stderr and exit code 1 (no backtrace).
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let msg = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown".to_string());
        eprintln!("error: internal error: {msg} (please report this)");
        std::process::exit(1);
    }));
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
        print_stdout(&report::summary::evaluation_text(&e))?;
    }
    Ok(())
}

fn cmd_compare(files: &[std::path::PathBuf], json: bool, format: TableFormat) -> Result<()> {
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
    let text = if json {
        to_json(&ranked)?
    } else {
        match format {
            TableFormat::Text => crate::compare::text(&ranked),
            TableFormat::Md => crate::compare::markdown(&ranked),
            TableFormat::Csv => crate::compare::csv(&ranked).context("cannot write CSV")?,
        }
    };
    Ok(print_stdout(&text)?)
}

fn cmd_motors(file: &Path, format: SheetFormat, out: Option<&Path>) -> Result<()> {
    let (_, d) = load(file)?;
    let Some(spec) = &d.sizing else {
        return Err(InputError::new(
            file,
            "sizing",
            "missing: the motor sheet needs a `sizing` block",
        )
        .into());
    };
    let (sz, _margin, c) = evaluate::constraints_of(&d.caster, &d.betas, Some(spec), d.margin_min);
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
        Some(path) => {
            write_atomic(path, text.as_bytes())?;
            eprintln!("wrote {}", path.display());
        }
        None => print_stdout(&text)?,
    }
    Ok(())
}

/// Set by the Ctrl-C handler; polled by running jobs.
static INTERRUPTED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

fn install_interrupt_handler() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let _ = ctrlc::set_handler(|| {
            INTERRUPTED.store(true, std::sync::atomic::Ordering::SeqCst);
        });
    });
}

#[allow(clippy::too_many_arguments)]
fn cmd_optimize(
    file: &Path,
    out: Option<&Path>,
    seed: Option<u64>,
    solver: Option<&str>,
    threads: Option<usize>,
    quiet: bool,
    json: bool,
) -> Result<()> {
    use crate::optimize::{self, Job, Overrides, problem::Shared};
    use std::io::IsTerminal;
    use std::sync::atomic::Ordering;

    let pf = spec::read(file)?;
    let ov = Overrides {
        seed,
        solver: solver.and_then(crate::spec::SolverName::parse),
    };
    let job = Job::prepare(&pf, file, &ov)?;
    if threads == Some(0) {
        return Err(crate::error::Error::Usage(
            "--threads must be at least 1".into(),
        ));
    }
    let dir = out
        .map(Path::to_path_buf)
        .unwrap_or_else(|| Path::new("results").join(&job.design.name));
    if !quiet {
        for n in &job.notes {
            eprintln!("note: {n}");
        }
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .context("cannot start worker threads")?;
    install_interrupt_handler();
    INTERRUPTED.store(false, Ordering::SeqCst);
    let shared = Shared::new();
    let show = !quiet && std::io::stderr().is_terminal();
    let bar = if show {
        let b = indicatif::ProgressBar::new(job.settings.restarts as u64);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} [{elapsed_precise}] starts {pos}/{len} {wide_msg}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let res = std::thread::scope(|s| {
        let h = s.spawn(|| pool.install(|| optimize::run(&job, &shared)));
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
    let res = res.map_err(|_| anyhow::anyhow!("the optimisation job failed"))?;
    let (rf, e) = optimize::result::result_file(&pf, &job, &res);
    write_result_dir(&dir, &rf, &e, &res)?;
    if json {
        print_stdout(&to_json(&rf)?)?;
    }
    if !quiet {
        eprint!("{}", report::summary::optimize_text(&rf, &e, &res, &dir));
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

/// Writes a job's files into `dir`, each atomically.
fn write_result_dir(
    dir: &Path,
    rf: &ProblemFile,
    e: &evaluate::Evaluation,
    res: &crate::optimize::JobResult,
) -> Result<()> {
    write_atomic(&dir.join("result.json"), to_json(rf)?.as_bytes())?;
    let hist = crate::optimize::result::history_csv(res).context("cannot write history.csv")?;
    write_atomic(&dir.join("history.csv"), hist.as_bytes())?;
    let d = rf
        .validate(&dir.join("result.json"))
        .map_err(|err| anyhow::anyhow!("internal: result does not validate: {err}"))?;
    if let Some(spec) = &d.sizing {
        let (sz, _m, c) = evaluate::constraints_of(&d.caster, &d.betas, Some(spec), d.margin_min);
        let sz = sz.expect("sizing present");
        let n = d.wheel_count();
        let md = crate::motors::markdown(&d.name, &d.caster, n, spec, &sz, &c);
        write_atomic(&dir.join("motors.md"), md.as_bytes())?;
        let csv = crate::motors::csv(&d.name, &d.caster, n, spec, &sz, &c)
            .context("cannot write motors.csv")?;
        write_atomic(&dir.join("motors.csv"), csv.as_bytes())?;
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
    )?;
    write_atomic(&dir.join("cnpp.svg"), cnpp.as_bytes())?;
    let series: Vec<report::plot::Series> = res
        .starts
        .iter()
        .map(|s| {
            let pts = s
                .history
                .iter()
                .filter(|h| h.violation <= 0.0)
                .map(|h| (h.evaluations as f64, h.objective))
                .collect();
            (format!("start {}", s.start), pts)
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
    }
    Ok(())
}

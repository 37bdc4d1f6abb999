//! The output directories of the commands that write one (`optimize`,
//! `sweep`, `pareto`, `simulate`): each function writes a job's files into
//! its [`OutputDir`], every file atomically, removes the outputs of an
//! earlier run that this one does not write, and returns what it wrote.

use std::path::Path;

use anyhow::Context;

use crate::error::Result;
use crate::evaluate::Evaluation;
use crate::export::{Base, Format};
use crate::io::{OutputDir, json_text, write_atomic};
use crate::optimize::choice::{Plan, PlanResult};
use crate::spec::DesignFile;

use super::figures;
use super::html::{self, Simulation};

/// What a directory function wrote.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Written {
    /// The files written, in the order they were written.
    pub files: Vec<String>,
    /// Every file the command can write by name: those of an earlier run
    /// that are not in `files` were removed (regular files only; nothing
    /// else in the directory is touched).
    pub known: Vec<String>,
}

/// The files of one run, written one by one into a directory.
struct Files<'a> {
    dir: &'a Path,
    written: Vec<String>,
}

impl<'a> Files<'a> {
    fn new(dir: &'a Path) -> Self {
        Files {
            dir,
            written: Vec::new(),
        }
    }

    /// Writes `text` to the file `name` atomically.
    fn put(&mut self, name: &str, text: &str) -> Result<()> {
        write_atomic(&self.dir.join(name), text.as_bytes())?;
        self.written.push(name.to_string());
        Ok(())
    }

    /// Removes the files of `known` this run did not write.
    fn finish(self, owned: &OutputDir, known: Vec<String>) -> Written {
        let names: Vec<&str> = known.iter().map(String::as_str).collect();
        let written: Vec<&str> = self.written.iter().map(String::as_str).collect();
        owned.remove_stale(&names, &written);
        Written {
            files: self.written,
            known,
        }
    }
}

/// Every file `optimize` can write into its output directory, besides the
/// MuJoCo export of a physical-model result (`<name>.xml`, `scene.xml`).
pub const OPTIMIZE_OUTPUTS: [&str; 11] = [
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

/// Writes the output directory of an `optimize` job: `result.json` (`rf`),
/// `history.csv`, `cnpp.svg`, `base.svg`, with sizing the motor sheet
/// (`motors.md`, `motors.csv`) and the catalogue motors' torque-speed
/// plots, `capability.svg` with both motor ratings, `convergence.svg` when
/// anything feasible was found, the MuJoCo export of a physical-model
/// result, and `report.html` showing them. The outputs of an earlier run
/// that this one does not write go (e.g. an old `motors.md` beside a new
/// result without sizing).
///
/// # Errors
/// When a file cannot be written or drawn.
pub fn write_optimize_dir(
    owned: &OutputDir,
    rf: &DesignFile,
    e: &Evaluation,
    plan: &Plan,
    plan_res: &PlanResult,
) -> Result<Written> {
    let res = &plan_res.results[plan_res.best];
    let dir = owned.path();
    let mut files = Files::new(dir);
    files.put("result.json", &json_text(rf)?)?;
    let hist = crate::optimize::result::history_csv(res).context("cannot write history.csv")?;
    files.put("history.csv", &hist)?;
    let mut plots: Vec<(String, String)> = Vec::new();
    let mut motors_md = None;
    let mut checks = Vec::new();
    let d = rf
        .validate(&dir.join("result.json"))
        .map_err(|err| anyhow::anyhow!("internal: result does not validate: {err}"))?;
    if let Some(spec) = &d.sizing {
        let basis = crate::motors::SheetBasis::of(&d);
        let sheet = basis
            .as_ref()
            .and_then(|b| crate::motors::Sheet::of(&d, b))
            .context("internal: the result's sizing block gives no sizing")?;
        let sz = sheet.sizing;
        let md = crate::motors::markdown(&sheet);
        checks = sheet.checks();
        let md = match rf.result.as_ref().filter(|r| !r.candidates.is_empty()) {
            Some(r) => md + &super::summary::candidates_markdown(&r.candidates),
            None => md,
        };
        files.put("motors.md", &md)?;
        let csv = crate::motors::csv(&sheet).context("cannot write motors.csv")?;
        files.put("motors.csv", &csv)?;
        // Catalogue motors (SPEC 10): the torque-speed line with the
        // operating points.
        for (which, file, m, ms) in [
            (
                "drive",
                "motor-drive.svg",
                &sz.drive,
                spec.drive.motor.as_ref(),
            ),
            (
                "steer",
                "motor-steer.svg",
                &sz.steer,
                spec.steer.motor.as_ref(),
            ),
        ] {
            if let Some(line) = &m.line {
                let part = ms.and_then(|x| x.name()).unwrap_or("catalogue motor");
                let svg =
                    super::motor_plot::motor_plot(&format!("{which} motor: {part}"), line, m)?;
                files.put(file, &svg)?;
                plots.push((
                    format!("{file}: {which} motor on its torque-speed line"),
                    svg,
                ));
            }
        }
        motors_md = Some(md);
    }
    let cnpp = figures::cnpp_figure(e)?;
    files.put("cnpp.svg", &cnpp)?;
    plots.insert(
        0,
        ("cnpp.svg: condition number polar plot".to_string(), cnpp),
    );
    let base = figures::base_figure(&d, e.metrics.worst_angle_deg)?;
    files.put("base.svg", &base)?;
    if let Some(svg) = figures::capability_figure(&d)? {
        files.put("capability.svg", &svg)?;
        plots.push((
            "capability.svg: reachable accelerations at the worst steering sample".to_string(),
            svg,
        ));
    }
    if let Some((caption, conv)) = figures::convergence_figure(e, plan, plan_res)? {
        files.put("convergence.svg", &conv)?;
        plots.insert(1, (caption, conv));
    }
    // The MuJoCo export beside every physical-model result (SPEC 12).
    let mut known = names(&OPTIMIZE_OUTPUTS);
    let mut exported: Vec<String> = vec![];
    let sim = if d.model.physical().is_some() {
        Some(match Base::of(&d, &dir.join("result.json")) {
            Ok(base) => {
                exported = crate::export::write_files(&base, Format::Mjcf, dir)?;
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
    let (job, decided) = crate::optimize::choice::deciding(plan, plan_res);
    let (x, flat) = crate::optimize::result::result_x(job, decided);
    let holds = crate::optimize::active::holds(job, &x, &flat, &plan_res.undecided);
    let page = html::report_html(
        rf,
        e,
        &html::Parts {
            motors_md: motors_md.as_deref(),
            checks: &checks,
            top_view: Some(&base),
            holds: &holds,
            plots: &plots,
            sim: sim.as_ref(),
        },
    );
    files.put("report.html", &page)?;
    files.written.extend(exported);
    Ok(files.finish(owned, known))
}

/// Every file `sweep` writes.
pub const SWEEP_OUTPUTS: [&str; 2] = ["sweep.csv", "sweep.svg"];

/// Writes the output directory of a sweep: `sweep.csv` and `sweep.svg`
/// ([`super::sweep`]).
///
/// # Errors
/// When a file cannot be written or drawn.
pub fn write_sweep_dir(owned: &OutputDir, s: &crate::sweep::Sweep) -> Result<Written> {
    let mut files = Files::new(owned.path());
    let csv = super::sweep::csv(s).context("cannot write sweep.csv")?;
    files.put("sweep.csv", &csv)?;
    let svg = super::sweep::svg(s).context("cannot draw sweep.svg")?;
    files.put("sweep.svg", &svg)?;
    Ok(files.finish(owned, names(&SWEEP_OUTPUTS)))
}

/// Every file `simulate` writes.
pub const SIMULATE_OUTPUTS: [&str; 3] = ["simulation.csv", "simulation.svg", "base.svg"];

/// Writes the output directory of a simulation: `simulation.csv` (every
/// sample), `simulation.svg` and `base.svg` ([`super::simulation`]).
///
/// # Errors
/// When a file cannot be written or drawn.
pub fn write_simulation_dir(
    owned: &OutputDir,
    d: &crate::design::Design,
    spec: &crate::simulate::SimulationSpec,
    sim: &crate::simulate::Simulation,
    steer_limit: Option<&(f64, String)>,
) -> Result<Written> {
    let mut files = Files::new(owned.path());
    let csv = crate::simulate::csv(sim).context("cannot write simulation.csv")?;
    files.put("simulation.csv", &csv)?;
    files.put(
        "simulation.svg",
        &super::simulation::simulation_svg(d, spec, sim, steer_limit)?,
    )?;
    files.put(
        "base.svg",
        &super::simulation::simulation_base_svg(d, spec, sim)?,
    )?;
    Ok(files.finish(owned, names(&SIMULATE_OUTPUTS)))
}

/// Every file `pareto` writes by name, besides the point files
/// ([`crate::pareto::point_file`]).
pub const PARETO_OUTPUTS: [&str; 2] = ["pareto.csv", "pareto.svg"];

/// Writes the output directory of a traced front: a result file
/// ([`crate::pareto::point_file`]) for every point that is not dominated,
/// named `<design>-<point>`, then `pareto.csv` and `pareto.svg`
/// ([`super::pareto`]). The point files of an earlier run that this one
/// does not write go too (more points, other dominated ones).
///
/// # Errors
/// When a file cannot be written or drawn.
pub fn write_pareto_dir(
    owned: &OutputDir,
    pf: &DesignFile,
    base: &crate::optimize::Job,
    front: &crate::pareto::Front,
    objectives: (crate::pareto::Criterion, crate::pareto::Criterion),
) -> Result<Written> {
    use crate::pareto;
    let mut files = Files::new(owned.path());
    for (i, p) in front
        .points
        .iter()
        .enumerate()
        .filter(|(_, p)| !p.dominated)
    {
        let (mut rf, _) = crate::optimize::result::result_file(pf, &p.job, &p.result, None, &[]);
        rf.name = Some(format!("{}-{}", base.design.name, pareto::point_name(i)));
        files.put(&pareto::point_file(i), &json_text(&rf)?)?;
    }
    owned.remove_stale_matching(pareto::is_point_file, &files.written);
    files.put("pareto.csv", &super::pareto::csv(front))?;
    let (ca, cb) = objectives;
    let title = format!(
        "{}: {} against {}",
        base.design.name,
        pareto::criterion_name(ca),
        pareto::criterion_name(cb)
    );
    files.put("pareto.svg", &super::pareto::pareto_svg(front, &title)?)?;
    Ok(files.finish(owned, names(&PARETO_OUTPUTS)))
}

fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

//! The result of a job as a file (SPEC 6): the best design as a complete
//! design file plus the `result` block, and the convergence history.

use crate::evaluate::{self, Evaluation};
use crate::spec::{DesignFile, Placement, ResultBlock, StartSummary};

use super::tie_break::TieBreak;
use super::{Job, JobResult};

/// The search vector of the result's design and the flat variables
/// ([`super::active::flat_variables`]) of the best start: a flat
/// variable's value is the optimiser's accident, so the problem's own is
/// kept where it is feasible (issue 21 item 1). The objective does not
/// depend on it, and the design stays feasible.
#[must_use]
pub fn result_x(job: &Job, res: &JobResult) -> (Vec<f64>, Vec<super::active::Flat>) {
    let best = res.best();
    let flat = super::active::flat_variables(job, &best.x);
    let mut x = best.x.clone();
    for f in &flat {
        let v = job.x0[f.index];
        if (f.feasible[0]..=f.feasible[1]).contains(&v) {
            x[f.index] = v;
        }
    }
    (x, flat)
}

/// The result file: a design file of the best design (valid input to
/// `evaluate`, `compare` and `motors`) plus its `result` block, keeping the
/// problem's `variables` and `solver` so that it re-optimises; the
/// `undecided` variables ([`super::undecided::undecided`] of its design)
/// join `result.active` and the notes. With `tie` (`objective.tie_break`)
/// that decided, the design is the tie-break's, and its job explains it
/// (the active set, the flat and undecided variables); the starts are the
/// job's.
pub fn result_file(
    pf: &DesignFile,
    job: &Job,
    res: &JobResult,
    tie: Option<&TieBreak>,
    undecided: &[super::undecided::Undecided],
) -> (DesignFile, Evaluation) {
    // The job that decided the design: the tie-break's, when it ran.
    let (dj, dres) = tie
        .filter(|t| t.decided)
        .map_or((job, res), |t| (&t.job, &t.result));
    let (x, flat) = result_x(dj, dres);
    let d = job.design_at(&x);
    let e = evaluate::evaluate_design(&d);
    let mut out = pf.clone();
    out.name = Some(job.design.name.clone());
    out.design = d.caster;
    // The design's sizing: catalogue motors inline (SPEC 10), so that the
    // result evaluates without the catalogue file.
    out.sizing = d.sizing.clone();
    if job.space.placement {
        out.wheels.placement = Placement::AnglesDeg(d.angles_deg());
        let mut c = out.constraints.clone().unwrap_or_default();
        c.stability_margin_min = d.margin_min;
        out.constraints = Some(c);
    }
    // `variables` and `solver` stay (SPEC 6), so `optimize` of a result
    // re-optimises it, its design seeding the first start.
    let mut notes = job.notes.clone();
    if let Some(t) = tie {
        notes.push(t.note());
    }
    let names = job.space.names();
    for f in &flat {
        let (name, unit) = (
            &names[f.index],
            super::active::variable_unit(&names[f.index]),
        );
        let v = x[f.index];
        let kept = if v == job.x0[f.index] {
            "kept at the problem's value"
        } else {
            "the problem's value is infeasible: left at the optimiser's"
        };
        notes.push(format!(
            "{name} has no effect on the objective: any {name} in {} is as good; {kept} {}; fix it, or add what should decide it",
            f.range_text(unit),
            crate::format::with_unit(crate::error::compact(v), unit)
        ));
    }
    let (mut active, residual) = super::active::active_set(dj, &x, &flat);
    let tie_break = tie.map(|t| t.criterion);
    active.extend(undecided.iter().map(|u| u.entry(dj, &x, tie_break)));
    notes.extend(super::undecided::notes(undecided, dj, tie_break));
    if residual > 0.1 {
        notes.push(format!(
            "sensitivities are rough: the KKT conditions hold only to a relative residual of {residual:.2}"
        ));
    }
    if !res.feasible() {
        notes.push("no feasible design found: this is the least infeasible one".to_string());
    }
    for s in &res.starts {
        if let Some(e) = &s.solver_error {
            notes.push(format!("start {}: the solver stopped early: {e}", s.start));
        }
    }
    if res.interrupted {
        notes.push(format!(
            "interrupted: the best design found before the interrupt ({} of {} starts ran)",
            res.starts.len(),
            res.planned_starts
        ));
    }
    out.result = Some(ResultBlock {
        solver: job.settings.solver.as_str().to_string(),
        seed: job.settings.seed,
        evaluations: res.evaluations + tie.map_or(0, |t| t.result.evaluations),
        wall_time_s: res.wall_time_s + tie.map_or(0.0, |t| t.result.wall_time_s),
        winner_evaluations: None,
        winner_wall_time_s: None,
        interrupted: res.interrupted,
        feasible: e.feasible,
        threads: res.threads,
        notes,
        starts: res
            .starts
            .iter()
            .map(|s| StartSummary {
                start: s.start,
                seed: s.seed,
                evaluations: s.evaluations,
                objective: s.assessment.objective,
                max_violation: s.assessment.max_g.max(0.0),
                feasible: s.assessment.feasible(),
            })
            .collect(),
        active,
        evaluation: serde_json::to_value(&e).unwrap_or(serde_json::Value::Null),
        candidates: Vec::new(),
        tie_break: tie.map(TieBreak::summary),
    });
    (out, e)
}

/// `history.csv`: every improvement of every start's best, as
/// `start,evaluation,objective,violation,feasible`.
pub fn history_csv(res: &JobResult) -> Result<String, csv::Error> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(["start", "evaluation", "objective", "violation", "feasible"])?;
    for s in &res.starts {
        for h in &s.history {
            w.write_record([
                s.start.to_string(),
                h.evaluations.to_string(),
                crate::format::csv_cell(h.objective),
                crate::format::csv_cell(h.violation),
                (h.violation <= 0.0).to_string(),
            ])?;
        }
    }
    crate::io::finish_csv(w)
}

//! The motors as design variables (SPEC 10): `variables.drive_motor` and
//! `variables.steer_motor` list catalogue names (or `"all"`); every
//! combination is a job of its own over the continuous variables, the jobs
//! run in parallel, and the best feasible one is the result, with every
//! combination ranked in `result.candidates`.
//!
//! A combination is the problem file with `sizing.drive.motor` /
//! `sizing.steer.motor` set to that catalogue pick (the block's current
//! limits kept), validated like any problem, so each job sees exactly the
//! motor a user would get by writing its name into the file.

use std::path::Path;

use rayon::prelude::*;

use super::{Job, JobResult, Overrides, problem::JobMonitor};
use crate::catalogue::MotorSpec;
use crate::error::InputError;
pub use crate::spec::{CandidateSummary, Combination, MAX_COMBINATIONS};
use crate::spec::{MotorNames, ProblemFile, names_of};

/// The jobs of a problem: one per motor combination (a single one when no
/// motor is a variable).
#[derive(Clone, Debug)]
pub struct Plan {
    /// `(combination, its problem file, its job)`, in combination order
    /// (drive names outer, steering names inner, each in list order).
    pub entries: Vec<(Combination, ProblemFile, Job)>,
}

impl Plan {
    /// The jobs of problem `pf` (read from `file`).
    pub fn prepare(pf: &ProblemFile, file: &Path, ov: &Overrides) -> Result<Plan, InputError> {
        let vars = pf.variables.clone().unwrap_or_default();
        if vars.drive_motor.is_none() && vars.steer_motor.is_none() {
            return Ok(Plan {
                entries: vec![(
                    Combination::default(),
                    pf.clone(),
                    Job::prepare(pf, file, ov)?,
                )],
            });
        }
        let pick = |which: &str,
                    names: &Option<MotorNames>|
         -> Result<Vec<Option<MotorSpec>>, InputError> {
            match names {
                None => Ok(vec![None]),
                Some(n) => {
                    let (cat, lim, list) = names_of(pf, file, which, n)?;
                    Ok(list
                        .into_iter()
                        .map(|name| Some(MotorSpec::catalogue(cat.clone(), name, lim)))
                        .collect())
                }
            }
        };
        let drives = pick("drive", &vars.drive_motor)?;
        let steers = pick("steer", &vars.steer_motor)?;
        let mut entries = Vec::with_capacity(drives.len() * steers.len());
        for d in &drives {
            for s in &steers {
                let mut p = pf.clone();
                let sizing = p
                    .sizing
                    .as_mut()
                    .expect("checked: the motors come from the sizing block");
                if let Some(d) = d {
                    sizing.drive.motor = Some(d.clone());
                }
                if let Some(s) = s {
                    sizing.steer.motor = Some(s.clone());
                }
                let combo = Combination {
                    drive_motor: d.as_ref().and_then(|m| m.name().map(str::to_string)),
                    steer_motor: s.as_ref().and_then(|m| m.name().map(str::to_string)),
                };
                let job = Job::prepare(&p, file, ov)?;
                entries.push((combo, p, job));
            }
        }
        Ok(Plan { entries })
    }

    /// Whether the motors are variables (more than the problem's own job).
    #[must_use]
    pub fn is_choice(&self) -> bool {
        self.entries.len() > 1 || self.entries[0].0 != Combination::default()
    }

    /// Starts over all jobs (for progress).
    #[must_use]
    pub fn total_starts(&self) -> usize {
        self.entries.iter().map(|e| e.2.settings.restarts).sum()
    }
}

/// The outcome of every job of a plan.
#[derive(Clone, Debug)]
pub struct PlanResult {
    /// Index of the chosen entry.
    pub best: usize,
    pub results: Vec<JobResult>,
    pub candidates: Vec<CandidateSummary>,
}

/// Runs every job of `plan` in parallel (each job's starts in parallel
/// too) and chooses the best: feasible first, then the lower objective,
/// ties in combination order. Deterministic: each job is, and the choice
/// depends only on their results.
pub fn run_plan(plan: &Plan, shared: &JobMonitor) -> PlanResult {
    let results: Vec<JobResult> = plan
        .entries
        .par_iter()
        .map(|(_, _, job)| super::run(job, shared))
        .collect();
    let mut order: Vec<usize> = (0..results.len()).collect();
    order.sort_by(|&i, &j| {
        let (a, b) = (&results[i].best().assessment, &results[j].best().assessment);
        (!a.feasible())
            .cmp(&!b.feasible())
            .then(a.objective.total_cmp(&b.objective))
            .then(i.cmp(&j))
    });
    let candidates = order
        .iter()
        .enumerate()
        .map(|(rank, &i)| {
            let (combo, _, job) = &plan.entries[i];
            let best = results[i].best();
            let d = job.design_at(&best.x);
            let mut s = crate::evaluate::Scratch::new(d.objective.samples);
            let c = crate::evaluate::assess(&d, &job.goal, false, &mut s).constraints;
            let worst = c.worst();
            CandidateSummary {
                rank: rank + 1,
                motors: combo.clone(),
                objective: best.assessment.objective,
                feasible: best.assessment.feasible(),
                tightest_constraint: worst.map(|(k, _)| k.name().to_string()),
                tightest_value: worst.map(|(_, g)| g),
            }
        })
        .collect();
    PlanResult {
        best: order[0],
        results,
        candidates,
    }
}

/// The result file of a plan: the chosen job's (see
/// [`super::result::result_file`]), with `result.candidates` ranking every
/// combination. The motor variables are dropped from its `variables` (its
/// motors are written inline, with their datasheets, so it evaluates without
/// the catalogue); re-optimising it keeps the chosen motors.
pub fn result_file<'a>(
    plan: &Plan,
    pr: &'a PlanResult,
) -> (ProblemFile, crate::evaluate::Evaluation, &'a JobResult) {
    let (combo, pf, job) = &plan.entries[pr.best];
    let res = &pr.results[pr.best];
    let (mut rf, e) = super::result::result_file(pf, job, res);
    if plan.is_choice() {
        if let Some(v) = rf.variables.as_mut() {
            v.drive_motor = None;
            v.steer_motor = None;
        }
        if let Some(r) = rf.result.as_mut() {
            r.candidates = pr.candidates.clone();
            r.notes.push(format!(
                "motors chosen from {} combinations: {} (result.candidates ranks them all); re-optimising this result keeps these motors",
                plan.entries.len(),
                combo.label()
            ));
        }
    }
    (rf, e, res)
}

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
use std::time::Instant;

use rayon::prelude::*;

use super::{Job, JobResult, Overrides, problem::JobMonitor};
use crate::catalogue::MotorSpec;
use crate::error::InputError;
pub use crate::spec::{CandidateSummary, Combination, MAX_COMBINATIONS};
use crate::spec::{DesignFile, MotorNames, RunStatus, names_of};

/// The jobs of a problem: one per motor combination (a single one when no
/// motor is a variable).
#[derive(Clone, Debug)]
pub struct Plan {
    /// One per combination, in combination order (drive names outer,
    /// steering names inner, each in list order).
    pub entries: Vec<Entry>,
}

/// One motor combination of a [`Plan`]: the motors, the problem file with
/// them written in, and its job.
#[derive(Clone, Debug)]
pub struct Entry {
    pub motors: Combination,
    pub problem: DesignFile,
    pub job: Job,
}

impl Plan {
    /// The jobs of problem `pf` (read from `file`).
    pub fn prepare(pf: &DesignFile, file: &Path, ov: &Overrides) -> Result<Plan, InputError> {
        let vars = pf.variables.clone().unwrap_or_default();
        if vars.drive_motor.is_none() && vars.steer_motor.is_none() {
            return Ok(Plan {
                entries: vec![Entry {
                    motors: Combination::default(),
                    problem: pf.clone(),
                    job: Job::prepare(pf, file, ov)?,
                }],
            });
        }
        let pick = |which: &str,
                    names: &Option<MotorNames>|
         -> Result<Vec<Option<MotorSpec>>, InputError> {
            match names {
                None => Ok(vec![None]),
                Some(n) => {
                    let (cat, lim, list) = names_of(pf, file, which, n)?;
                    // Inline blocks from the catalogue read once here: the
                    // combinations' jobs read no file.
                    list.iter()
                        .map(|name| {
                            cat.motor_spec(name, lim).map(Some).map_err(|(k, m)| {
                                InputError::new(file, format!("sizing.{which}.motor.{k}"), m)
                            })
                        })
                        .collect()
                }
            }
        };
        let drives = pick("drive", &vars.drive_motor)?;
        let steers = pick("steer", &vars.steer_motor)?;
        let mut entries = Vec::with_capacity(drives.len() * steers.len());
        for d in &drives {
            for s in &steers {
                let mut p = pf.clone();
                if let Some(v) = p.variables.as_mut() {
                    // This combination's motors are fixed (inline below).
                    v.drive_motor = None;
                    v.steer_motor = None;
                }
                let sizing = p
                    .sizing
                    .as_mut()
                    .expect("checked: the motors come from the sizing block");
                // A candidate motor keeps the block's mount (SPEC 11.6).
                if let Some(d) = d {
                    let mount = sizing.drive.motor.as_ref().and_then(MotorSpec::mount);
                    sizing.drive.motor = Some(d.clone().with_mount(mount));
                }
                if let Some(s) = s {
                    let mount = sizing.steer.motor.as_ref().and_then(MotorSpec::mount);
                    sizing.steer.motor = Some(s.clone().with_mount(mount));
                }
                let combo = Combination {
                    drive_motor: d.as_ref().and_then(|m| m.name().map(str::to_string)),
                    steer_motor: s.as_ref().and_then(|m| m.name().map(str::to_string)),
                };
                let job = Job::prepare(&p, file, ov)?;
                entries.push(Entry {
                    motors: combo,
                    problem: p,
                    job,
                });
            }
        }
        Ok(Plan { entries })
    }

    /// Whether the motors are variables (more than the problem's own job).
    #[must_use]
    pub fn is_choice(&self) -> bool {
        self.entries.len() > 1 || self.entries[0].motors != Combination::default()
    }

    /// Starts over all jobs (for progress).
    #[must_use]
    pub fn total_starts(&self) -> usize {
        self.entries.iter().map(|e| e.job.settings.restarts).sum()
    }
}

/// The outcome of every job of a plan.
#[derive(Clone, Debug)]
pub struct PlanResult {
    /// Index of the chosen entry.
    pub best: usize,
    pub results: Vec<JobResult>,
    /// Every combination: the finished ones ranked, best first, then the
    /// others (interrupted, not run) in combination order.
    pub candidates: Vec<CandidateSummary>,
    /// Whether the job was interrupted (some combination may not have
    /// finished; only finished ones are ranked).
    pub interrupted: bool,
    /// Evaluations of every combination's job.
    pub evaluations: u64,
    /// Wall time of the whole plan.
    pub wall_time_s: f64,
    /// Per combination: the one whose optimal design it took, when the
    /// choice by bounds finished it with a dominating combination's design
    /// ([`super::bounded`]); `None` for one optimised itself.
    pub design_of: Vec<Option<usize>>,
    /// The variables the chosen design's optimum does not decide
    /// ([`find_undecided`]; empty until it runs).
    pub undecided: Vec<super::undecided::Undecided>,
    /// The second stage of `objective.tie_break`
    /// ([`super::tie_break::break_ties`]; `None` until it runs, or without
    /// one).
    pub tie_break: Option<super::tie_break::TieBreak>,
}

impl PlanResult {
    /// How many combinations finished.
    #[must_use]
    pub fn finished(&self) -> usize {
        self.candidates
            .iter()
            .filter(|c| c.status == RunStatus::Finished)
            .count()
    }

    /// How many combinations were skipped by their bounds.
    #[must_use]
    pub fn skipped(&self) -> usize {
        self.candidates
            .iter()
            .filter(|c| c.status == RunStatus::Skipped)
            .count()
    }
}

/// Runs the motor choice of `plan`: by bounds
/// ([`super::bounded::run_plan_bounded`]), which skips the combinations
/// that cannot beat the best finished one and picks what
/// [`run_plan_exhaustive`] picks; a single job (no motor choice) as it is.
pub fn run_plan(plan: &Plan, shared: &JobMonitor) -> PlanResult {
    if plan.is_choice() {
        super::bounded::run_plan_bounded(plan, shared)
    } else {
        run_plan_exhaustive(plan, shared)
    }
}

/// Runs every job of `plan` in parallel (each job's starts in parallel
/// too) and chooses the best of the finished ones
/// ([`crate::constraint::feasible_first`]), ties in combination order. Deterministic: each job is,
/// and the choice depends only on their results. Interrupted, it ranks only
/// the combinations whose every start ran to its end; the chosen one is the
/// best of them, or (none finished) the best so far of the interrupted ones,
/// or the first combination's own design.
pub fn run_plan_exhaustive(plan: &Plan, shared: &JobMonitor) -> PlanResult {
    let t0 = Instant::now();
    let results: Vec<JobResult> = plan
        .entries
        .par_iter()
        .map(|e| super::run(&e.job, shared))
        .collect();
    let status: Vec<RunStatus> = results.iter().map(|r| r.status).collect();
    let mut pr = rank(plan, results, &status, shared);
    pr.wall_time_s = t0.elapsed().as_secs_f64();
    pr
}

/// Probes the chosen design of a finished plan for the variables its
/// optimum does not decide ([`super::undecided::undecided`], at the
/// result's design: [`super::result::result_x`], by the job that decided
/// it: [`deciding`]) and keeps them in
/// `pr.undecided`, for the result file and the report. Nothing for an
/// interrupted plan (its design is a best so far), nor when `shared` is
/// interrupted during the probes (then `pr.interrupted` is set).
pub fn find_undecided(plan: &Plan, pr: &mut PlanResult, shared: &JobMonitor) {
    if pr.interrupted {
        return;
    }
    let (job, res) = deciding(plan, pr);
    let (x, flat) = super::result::result_x(job, res);
    pr.undecided = super::undecided::undecided(job, &x, &flat, shared);
    if shared.interrupted() {
        // The probes may not have finished: say so.
        pr.interrupted = true;
    }
}

/// The job that decided the chosen design, and its result: the
/// tie-break's ([`super::tie_break::break_ties`]) when it decided, else
/// the chosen combination's.
#[must_use]
pub fn deciding<'a>(plan: &'a Plan, pr: &'a PlanResult) -> (&'a Job, &'a JobResult) {
    match &pr.tie_break {
        Some(t) if t.decided => (&t.job, &t.result),
        _ => (&plan.entries[pr.best].job, &pr.results[pr.best]),
    }
}

/// Relative difference below which two feasible combinations' objectives
/// tie: rounding, and the optimiser's spread over runs that reach one
/// optimum (a few 1e-12 on the benchmarks of issue 23: two combinations
/// whose motors differ only in a rating the optimum does not reach), must
/// not decide the pick, so that the choice by bounds and the exhaustive one
/// pick the same; an order below the 1e-9 to which they must agree.
pub const TIE: f64 = 1e-10;

/// `ranked` (combination indices, best first) with the feasible ones that
/// tie with the best ([`TIE`]) in combination order.
fn ties_in_order(mut ranked: Vec<usize>, results: &[JobResult]) -> Vec<usize> {
    let Some(&top) = ranked.first() else {
        return ranked;
    };
    let a = results[top].best().assessment;
    if !a.feasible() {
        return ranked;
    }
    let tied = ranked
        .iter()
        .take_while(|&&i| {
            let b = results[i].best().assessment;
            b.feasible() && b.objective <= a.objective + TIE * a.objective.abs()
        })
        .count();
    ranked[..tied].sort_unstable();
    ranked
}

/// The plan's result from every combination's result and status: the
/// finished ones ranked ([`crate::constraint::feasible_first`], ties in
/// combination order; the feasible ones within [`TIE`] of the best in
/// combination order too), then the skipped ones in combination order, then
/// the others (interrupted, not run). The chosen one is the best finished,
/// or (none finished) the best so far of the interrupted ones, or the
/// first combination's own design. Wall time left 0 for the caller.
pub(crate) fn rank(
    plan: &Plan,
    results: Vec<JobResult>,
    status: &[RunStatus],
    shared: &JobMonitor,
) -> PlanResult {
    let better = |i: &usize, j: &usize| {
        let (a, b) = (
            &results[*i].best().assessment,
            &results[*j].best().assessment,
        );
        crate::constraint::feasible_first(a.rank_key(), b.rank_key()).then(i.cmp(j))
    };
    let of = |st: RunStatus| -> Vec<usize> {
        let mut v: Vec<usize> = (0..results.len()).filter(|&i| status[i] == st).collect();
        v.sort_by(better);
        v
    };
    let finished = ties_in_order(of(RunStatus::Finished), &results);
    let best = finished
        .first()
        .or(of(RunStatus::Interrupted).first())
        .copied()
        .unwrap_or(0);
    let mut candidates: Vec<CandidateSummary> = finished
        .iter()
        .enumerate()
        .map(|(rank, &i)| {
            let Entry {
                motors: combo, job, ..
            } = &plan.entries[i];
            let best = results[i].best();
            let d = job.design_at(&best.x);
            let mut s = crate::evaluate::Scratch::new(d.objective.samples);
            let c = crate::evaluate::assess(&d, &job.goal, false, &mut s).constraints;
            let worst = c.worst();
            CandidateSummary {
                rank: Some(rank + 1),
                motors: combo.clone(),
                status: RunStatus::Finished,
                objective: Some(best.assessment.objective),
                feasible: Some(best.assessment.feasible()),
                tightest_constraint: worst.map(|(k, _)| k.name().to_string()),
                tightest_value: worst.map(|(_, g)| g),
                bound: None,
                tie_break: None,
            }
        })
        .collect();
    for st in [
        RunStatus::Skipped,
        RunStatus::Interrupted,
        RunStatus::NotRun,
    ] {
        candidates.extend((0..results.len()).filter(|&i| status[i] == st).map(|i| {
            CandidateSummary {
                rank: None,
                motors: plan.entries[i].motors.clone(),
                status: st,
                objective: None,
                feasible: None,
                tightest_constraint: None,
                tightest_value: None,
                bound: None,
                tie_break: None,
            }
        }));
    }
    let unfinished = status
        .iter()
        .any(|s| matches!(s, RunStatus::Interrupted | RunStatus::NotRun));
    PlanResult {
        best,
        interrupted: shared.interrupted() || unfinished || results.iter().any(|r| r.interrupted),
        evaluations: results.iter().map(|r| r.evaluations).sum(),
        wall_time_s: 0.0,
        design_of: vec![None; results.len()],
        results,
        candidates,
        undecided: Vec::new(),
        tie_break: None,
    }
}

/// The result file of a plan: the chosen job's (see
/// [`super::result::result_file`]), with `result.candidates` listing every
/// combination (the finished ones ranked) and the whole plan's evaluations
/// and wall time (the chosen job's as `winner_evaluations` and
/// `winner_wall_time_s`). The motor variables are dropped from its
/// `variables` (its motors are written inline, with their datasheets, so it
/// evaluates without the catalogue); re-optimising it keeps the chosen
/// motors.
pub fn result_file<'a>(
    plan: &Plan,
    pr: &'a PlanResult,
) -> (DesignFile, crate::evaluate::Evaluation, &'a JobResult) {
    let Entry {
        motors: combo,
        problem: pf,
        job,
    } = &plan.entries[pr.best];
    let res = &pr.results[pr.best];
    let (mut rf, e) =
        super::result::result_file(pf, job, res, pr.tie_break.as_ref(), &pr.undecided);
    if pr.interrupted && !res.interrupted {
        if let Some(r) = rf.result.as_mut() {
            r.interrupted = true;
            r.notes.push(
                "interrupted after the job had finished: the tie-break or the probes for undecided variables did not finish; the design is the job's optimum".to_string(),
            );
        }
    }
    if plan.is_choice() {
        if let Some(v) = rf.variables.as_mut() {
            v.drive_motor = None;
            v.steer_motor = None;
        }
        if let Some(r) = rf.result.as_mut() {
            r.candidates = pr.candidates.clone();
            r.evaluations = pr.evaluations;
            r.wall_time_s = pr.wall_time_s;
            r.winner_evaluations = Some(res.evaluations);
            r.winner_wall_time_s = Some(res.wall_time_s);
            r.interrupted = pr.interrupted;
            let n = plan.entries.len();
            let finished = pr.finished();
            let skipped = pr.skipped();
            r.notes.push(if finished == n {
                format!(
                    "motors chosen from {n} combinations: {} (result.candidates ranks them all); re-optimising this result keeps these motors",
                    combo.label()
                )
            } else if finished + skipped == n {
                format!(
                    "motors chosen from {n} combinations: {} (result.candidates ranks the {finished} optimised; the other {skipped} are skipped: their bounds, the optimum of the combination without the capability constraints or of one whose motors are at least as strong, cannot beat it); re-optimising this result keeps these motors",
                    combo.label()
                )
            } else if finished > 0 {
                format!(
                    "interrupted: {finished} of {n} motor combinations finished; the best of them is {} (result.candidates ranks only the finished ones and lists the others as interrupted or not run)",
                    combo.label()
                )
            } else if res.status == RunStatus::Interrupted {
                format!(
                    "interrupted: none of the {n} motor combinations finished, so none is ranked; this is the best design so far, with {}",
                    combo.label()
                )
            } else {
                format!(
                    "interrupted: no motor combination began, so none is ranked; this is the problem's own design, with {}",
                    combo.label()
                )
            });
            if let Some(m) = pr.design_of[pr.best] {
                r.notes.push(format!(
                    "the design is the optimum found for {} (the same rotors, each motor at least as strong in every rating): it satisfies the constraints of {} too, so nothing with these motors does better; its starts are that combination's, re-assessed",
                    plan.entries[m].motors.label(),
                    combo.label()
                ));
            }
        }
    }
    (rf, e, res)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optimize::problem::Assessment;
    use crate::optimize::solvers::StartResult;

    fn result(objective: f64, feasible: bool) -> JobResult {
        let assessment = Assessment {
            objective,
            feasible,
            violation: if feasible { 0.0 } else { 0.5 },
            max_g: if feasible { -0.1 } else { 0.5 },
            cost: objective,
        };
        JobResult {
            best: 0,
            starts: vec![StartResult {
                start: 0,
                seed: 1,
                evaluations: 10,
                x: vec![0.5],
                assessment,
                history: Vec::new(),
                solver_error: None,
                cut_short: false,
                duals: None,
            }],
            planned_starts: 1,
            evaluations: 10,
            wall_time_s: 0.0,
            interrupted: false,
            status: RunStatus::Finished,
            threads: 1,
        }
    }

    /// Objectives within 1e-10 of the best tie and go in combination
    /// order; one 2e-10 above does not join them, nor an infeasible one.
    #[test]
    fn ties_with_the_best_go_in_combination_order() {
        let results = vec![
            result(1.0 + 2e-10, true),
            result(1.0 + 3e-16, true),
            result(1.0, true),
            result(0.5, false),
            result(1.0 + 4e-11, true),
        ];
        assert_eq!(
            ties_in_order(vec![2, 1, 4, 0, 3], &results),
            [1, 2, 4, 0, 3]
        );
        // No feasible best: the order stays.
        let results = vec![result(2.0, false), result(1.0, false)];
        assert_eq!(ties_in_order(vec![1, 0], &results), [1, 0]);
        assert!(ties_in_order(Vec::new(), &results).is_empty());
    }
}

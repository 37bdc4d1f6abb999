//! The motor choice by bounds (issue 23): every combination's relaxation
//! first, then the full job only of the combinations whose bound could beat
//! the best so far.
//!
//! The relaxation of a combination is its job without the constraints
//! that need the capability at every sample (`constraints.acceleration_min`,
//! `constraints.angular_acceleration_min`, ...: [`relaxation`]); its
//! objective and every other constraint (motor sizing, stability,
//! footprint) stay. Fewer constraints on the same objective over the same
//! box: its optimum is a lower bound of the combination's, and it costs a
//! fraction (no capability per candidate). Then, per combination:
//!
//! - the relaxed optimum satisfies the dropped constraints too: it is the
//!   combination's optimum (nothing feasible is better, since nothing
//!   relaxed-feasible is). The combination is finished, its starts
//!   re-assessed under every constraint; its `bound` equals its objective.
//! - no relaxed design is feasible: no design is; once some combination is
//!   feasible this one is skipped (`skipped`, `feasible: false`).
//! - otherwise its relaxed optimum is its bound. In the order of the
//!   bounds, a combination whose bound exceeds the best finished objective
//!   (by more than [`BOUND_MARGIN`] relative, far above the polish's
//!   accuracy) is skipped; any other runs its full job, its first start
//!   warm-started from its relaxed optimum.
//!
//! The pick is the exhaustive run's ([`super::choice::run_plan_exhaustive`]):
//! a skipped combination's optimum is at least its bound, above the chosen
//! one. When the objective itself needs the capability (an acceleration
//! metric) no relaxation is cheaper and every combination runs in full, as
//! exhaustively.

use std::cmp::Ordering;
use std::time::Instant;

use rayon::prelude::*;

use super::choice::{Plan, PlanResult};
use super::problem::{Assessment, Evaluator, JobMonitor};
use super::{Job, JobResult, RunStatus};

/// Relative margin by which a bound must exceed the best finished objective
/// for its combination to be skipped.
pub const BOUND_MARGIN: f64 = 1e-9;

/// The relaxation of `job`: the same objective over the same box without
/// the constraints that need the capability at every sample; `None` when
/// it would not be cheaper (nothing to drop, or the objective itself needs
/// the capability).
#[must_use]
pub fn relaxation(job: &Job) -> Option<Job> {
    if !job.goal.needs_capability(&job.design) {
        return None;
    }
    let mut r = job.clone();
    r.design.limits = crate::capability::assess::Limits::default();
    (!r.goal.needs_capability(&r.design)).then_some(r)
}

/// `res` (a run of `relaxed`'s relaxation) with every start's best
/// re-assessed under all of `job`'s constraints, and the best re-chosen.
fn reassessed(job: &Job, mut res: JobResult) -> JobResult {
    let monitor = JobMonitor::new();
    let ev = Evaluator::new(job, &monitor);
    for s in &mut res.starts {
        s.assessment = ev.assess(&s.x);
    }
    res.best = super::choose_best(&res.starts);
    res
}

/// What became of one combination, with the result it leaves (its job's;
/// a skipped one's relaxation; one never run, its own design evaluated).
enum Outcome {
    /// Its job did not begin (interrupted before).
    NotRun(JobResult),
    /// Interrupted while its relaxation or its job ran.
    Interrupted(JobResult),
    /// Finished: its full job, or its relaxation (whose optimum satisfied
    /// every constraint; `bound` is then its objective).
    Finished(JobResult, Option<f64>),
    /// Skipped: its bound (the relaxed optimum, infeasible when no relaxed
    /// design was) cannot beat the best finished combination.
    Skipped(Assessment, JobResult),
}

/// Runs `plan` by bounds (see the module): the same pick and ranking of
/// the finished combinations as [`super::choice::run_plan_exhaustive`],
/// the others listed as skipped with their bounds. Deterministic and
/// independent of the thread count. Interrupted, it ranks only the
/// finished combinations; a combination skipped before the interrupt stays
/// skipped (its bound exceeds a finished one's objective).
pub fn run_plan_bounded(plan: &Plan, shared: &JobMonitor) -> PlanResult {
    let t0 = Instant::now();
    let relaxed: Vec<Option<Job>> = plan.entries.iter().map(|e| relaxation(&e.2)).collect();
    if relaxed.iter().all(Option::is_none) {
        return super::choice::run_plan_exhaustive(plan, shared);
    }
    let n = plan.entries.len();
    let mut evaluations = 0;
    // 1. Every relaxation, in parallel.
    let bounds: Vec<Option<JobResult>> = relaxed
        .par_iter()
        .map(|r| r.as_ref().map(|j| super::run(j, shared)))
        .collect();
    let mut outcome: Vec<Option<Outcome>> = (0..n).map(|_| None).collect();
    let mut pending = Vec::new();
    for (i, b) in bounds.into_iter().enumerate() {
        let Some(r) = b else {
            pending.push((i, None));
            continue;
        };
        evaluations += r.evaluations;
        let full = reassessed(&plan.entries[i].2, r.clone());
        outcome[i] = match r.status {
            RunStatus::NotRun => Some(Outcome::NotRun(full)),
            RunStatus::Finished if full.starts[r.best].assessment.feasible() => {
                // The relaxed optimum satisfies every constraint.
                let bound = r.best().assessment.objective;
                Some(Outcome::Finished(full, Some(bound)))
            }
            RunStatus::Finished => {
                pending.push((i, Some(r)));
                None
            }
            _ => Some(Outcome::Interrupted(full)),
        };
    }
    // 2. The others in the order of their bounds (unbounded ones first).
    pending.sort_by(|a, b| {
        let key = |r: &Option<JobResult>| r.as_ref().map(|r| r.best().assessment.rank_key());
        match (key(&a.1), key(&b.1)) {
            (None, None) => Ordering::Equal,
            (None, Some(_)) => Ordering::Less,
            (Some(_), None) => Ordering::Greater,
            (Some(x), Some(y)) => crate::sizing::feasible_first(x, y),
        }
        .then(a.0.cmp(&b.0))
    });
    for (i, r) in pending {
        let incumbent = best_finished(&outcome);
        if let (Some(inc), Some(r)) = (incumbent, r.as_ref()) {
            let b = r.best().assessment;
            let beaten = !b.feasible()
                || b.objective > inc.objective + BOUND_MARGIN * inc.objective.abs();
            if inc.feasible() && beaten {
                outcome[i] = Some(Outcome::Skipped(b, r.clone()));
                continue;
            }
        }
        let mut job = plan.entries[i].2.clone();
        if let Some(r) = &r {
            job.x0.clone_from(&r.best().x);
        }
        let res = super::run(&job, shared);
        evaluations += res.evaluations;
        let bound = r.map(|r| r.best().assessment.objective);
        outcome[i] = Some(match res.status {
            RunStatus::Finished => Outcome::Finished(res, bound),
            RunStatus::NotRun => Outcome::NotRun(res),
            RunStatus::Interrupted | RunStatus::Skipped => Outcome::Interrupted(res),
        });
    }
    let outcome = outcome
        .into_iter()
        .map(|o| o.expect("every combination decided"))
        .collect();
    finish(plan, outcome, shared, evaluations, t0)
}

/// The best finished combination's assessment (feasibility rules).
fn best_finished(outcome: &[Option<Outcome>]) -> Option<Assessment> {
    outcome
        .iter()
        .filter_map(|o| match o {
            Some(Outcome::Finished(r, _)) => Some(r.best().assessment),
            _ => None,
        })
        .min_by(|a, b| crate::sizing::feasible_first(a.rank_key(), b.rank_key()))
}

/// The plan's result from every combination's outcome.
fn finish(
    plan: &Plan,
    outcome: Vec<Outcome>,
    shared: &JobMonitor,
    evaluations: u64,
    t0: Instant,
) -> PlanResult {
    let status: Vec<RunStatus> = outcome
        .iter()
        .map(|o| match o {
            Outcome::NotRun(_) => RunStatus::NotRun,
            Outcome::Interrupted(_) => RunStatus::Interrupted,
            Outcome::Finished(..) => RunStatus::Finished,
            Outcome::Skipped(..) => RunStatus::Skipped,
        })
        .collect();
    let bound: Vec<Option<f64>> = outcome
        .iter()
        .map(|o| match o {
            Outcome::Finished(_, b) => *b,
            Outcome::Skipped(a, _) => Some(a.objective),
            _ => None,
        })
        .collect();
    let skipped_feasible: Vec<Option<bool>> = outcome
        .iter()
        .map(|o| match o {
            Outcome::Skipped(a, _) if !a.feasible() => Some(false),
            _ => None,
        })
        .collect();
    let results: Vec<JobResult> = outcome
        .into_iter()
        .map(|o| match o {
            Outcome::Finished(r, _)
            | Outcome::Skipped(_, r)
            | Outcome::Interrupted(r)
            | Outcome::NotRun(r) => r,
        })
        .collect();
    let mut pr = super::choice::rank(plan, results, &status, shared);
    for c in &mut pr.candidates {
        let i = plan
            .entries
            .iter()
            .position(|e| e.0 == c.motors)
            .expect("a candidate of the plan");
        c.bound = bound[i];
        if c.status == RunStatus::Skipped {
            c.feasible = skipped_feasible[i];
        }
    }
    pr.evaluations = evaluations;
    pr.wall_time_s = t0.elapsed().as_secs_f64();
    pr
}

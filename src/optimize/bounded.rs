//! The motor choice by bounds (issue 23): every combination's relaxation
//! first, then the full job only of the combinations whose bound could beat
//! the best so far.
//!
//! The relaxation of a combination is its job without the constraints
//! that need the capability at every sample (`constraints.acceleration_min`,
//! `constraints.angular_acceleration_min`, `constraints.motors_cannot_tip`,
//! `constraints.motors_cannot_slip`: [`relaxation`]); its objective and
//! every other constraint (motor sizing, stability, `kappa_max`, footprint)
//! stay. Fewer constraints on the same objective over the same box: its
//! global optimum is a lower bound of the combination's, and it costs a
//! fraction (no capability per candidate).
//!
//! What is not proven: the relaxation is solved by the same global
//! optimiser as the job, so its "optimum" is the best design the starts
//! found. It is a lower bound of the combination's optimum only when those
//! starts found the relaxation's global optimum (to the polish's accuracy),
//! which the code does not check. The skips therefore keep margins
//! ([`SCREEN_MARGIN`], [`BOUND_MARGIN`]), and `optimize --exhaustive`
//! ([`super::choice::run_plan_exhaustive`]) is there to check a pick.
//!
//! 1. The screen: the first start of every relaxation, in parallel (a start
//!    depends only on its index and seed, so it is also the first start of
//!    the whole relaxation).
//! 2. In the order of the screens, with the best finished combination so
//!    far as the incumbent:
//!    - a feasible screen above the incumbent by more than [`SCREEN_MARGIN`]
//!      relative: skipped, its bound the screen's value;
//!    - otherwise the rest of its relaxation runs ([`super::run_continuing`]).
//!      Its optimum satisfies the dropped constraints too, or another
//!      start's design does within [`SOLVED_TOLERANCE`] of that optimum:
//!      that is the combination's optimum (nothing feasible is better,
//!      since nothing relaxed-feasible is), finished with its starts
//!      re-assessed under every constraint, its `bound` the relaxed optimum. No relaxed
//!      design feasible while the incumbent is: skipped (`feasible: false`).
//!      Its optimum above the incumbent by more than [`BOUND_MARGIN`]:
//!      skipped. Otherwise its full job runs, every start knowing the
//!      relaxed optimum as the problem's own design.
//!
//! When the objective itself needs the capability (an acceleration metric)
//! no relaxation is cheaper and every combination runs in full, as
//! exhaustively.

use std::cmp::Ordering;
use std::time::Instant;

use rayon::prelude::*;

use super::choice::{Plan, PlanResult};
use super::problem::{Assessment, Evaluator, JobMonitor};
use super::{Job, JobResult, RunStatus};

/// Relative margin by which a whole relaxation's optimum must exceed the
/// best finished objective for its combination to be skipped: far above
/// the spread of the starts that reach one optimum (about 1e-11 on the
/// benchmark of issue 23).
pub const BOUND_MARGIN: f64 = 1e-6;

/// How far [relative] above the relaxation's optimum a design satisfying
/// every constraint may be and still count as the combination's optimum:
/// an order below the 1e-9 to which the pick must equal the exhaustive one.
pub const SOLVED_TOLERANCE: f64 = 1e-10;

/// Relative margin by which the first start of a relaxation must exceed the
/// best finished objective for its combination to be skipped without the
/// rest of its relaxation: how far one start may miss the relaxation's
/// optimum before a better combination could be skipped.
pub const SCREEN_MARGIN: f64 = 5e-3;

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
    r.design.limits = crate::capability::assess::Limits {
        kappa_max: job.design.limits.kappa_max,
        ..Default::default()
    };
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
    // 1. The screen: the first start of every relaxation, in parallel.
    let screens: Vec<Option<JobResult>> = relaxed
        .par_iter()
        .map(|r| {
            r.as_ref().map(|j| {
                let mut first = j.clone();
                first.settings.restarts = 1;
                super::run(&first, shared)
            })
        })
        .collect();
    let mut outcome: Vec<Option<Outcome>> = (0..n).map(|_| None).collect();
    let mut pending = Vec::new();
    for (i, sc) in screens.into_iter().enumerate() {
        let Some(sc) = sc else {
            pending.push((i, None));
            continue;
        };
        evaluations += sc.evaluations;
        outcome[i] = match sc.status {
            RunStatus::Finished => {
                pending.push((i, Some(sc)));
                None
            }
            RunStatus::NotRun => Some(Outcome::NotRun(reassessed(&plan.entries[i].2, sc))),
            _ => Some(Outcome::Interrupted(reassessed(&plan.entries[i].2, sc))),
        };
    }
    // 2. The others in the order of their screens (unbounded ones first).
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
    for (i, sc) in pending {
        let job = &plan.entries[i].2;
        if let Some(sc) = &sc
            && beaten(
                &sc.best().assessment,
                best_finished(&outcome),
                SCREEN_MARGIN,
            )
        {
            let a = sc.best().assessment;
            outcome[i] = Some(Outcome::Skipped(a, reassessed(job, sc.clone())));
            continue;
        }
        // The whole relaxation: its other starts.
        let relaxed_run = sc.map(|sc| {
            let done = sc.evaluations;
            let r = super::run_continuing(
                relaxed[i].as_ref().expect("a screened relaxation"),
                shared,
                sc.starts,
            );
            evaluations += r.evaluations - done;
            r
        });
        if let Some(r) = &relaxed_run {
            let full = reassessed(job, r.clone());
            match r.status {
                RunStatus::Finished if solves(&r.best().assessment, &full.best().assessment) => {
                    // A start's design satisfies every constraint at the
                    // relaxed optimum.
                    let bound = r.best().assessment.objective;
                    outcome[i] = Some(Outcome::Finished(full, Some(bound)));
                    continue;
                }
                RunStatus::Finished => {
                    let b = r.best().assessment;
                    let inc = best_finished(&outcome);
                    let none_feasible = !b.feasible() && inc.is_some_and(|a| a.feasible());
                    if none_feasible || beaten(&b, inc, BOUND_MARGIN) {
                        outcome[i] = Some(Outcome::Skipped(b, full));
                        continue;
                    }
                }
                _ => {
                    outcome[i] = Some(Outcome::Interrupted(full));
                    continue;
                }
            }
        }
        let mut job = job.clone();
        if let Some(r) = &relaxed_run {
            job.x0.clone_from(&r.best().x);
        }
        let res = super::run(&job, shared);
        evaluations += res.evaluations;
        let bound = relaxed_run.map(|r| r.best().assessment.objective);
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

/// Whether `full`, the best start of a relaxation re-assessed under every
/// constraint, solves the combination: feasible, its objective at most
/// [`SOLVED_TOLERANCE`] relative above `relaxed`, the relaxation's best.
fn solves(relaxed: &Assessment, full: &Assessment) -> bool {
    full.feasible()
        && relaxed.feasible()
        && full.objective <= relaxed.objective + SOLVED_TOLERANCE * relaxed.objective.abs()
}

/// Whether the feasible relaxed value `bound` exceeds the feasible
/// incumbent `inc` by more than `margin` relative.
fn beaten(bound: &Assessment, inc: Option<Assessment>, margin: f64) -> bool {
    inc.is_some_and(|inc| {
        inc.feasible()
            && bound.feasible()
            && bound.objective > inc.objective + margin * inc.objective.abs()
    })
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

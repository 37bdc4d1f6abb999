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
//! # Dominance: most combinations decided by others
//!
//! A large catalogue lists one motor several times over (at several
//! voltages, with several continuous ratings). The combinations of a plan
//! differ only in their two motors, and a motor enters the job in two
//! ways (`sizing.rs`, `capability/mod.rs`, `physical.rs`):
//!
//! - its rotor inertia (the physical model's `Lambda`, so the objective,
//!   and the sizing's rotor acceleration torque);
//! - its ratings, read only by constraints: the torque checks
//!   `g = required / rated_torque - 1` and `g = required / peak_torque - 1`,
//!   the speed check under the line
//!   `g = n / (free_speed_rpm (1 - T / stall_torque)) - 1`
//!   (`g = n / max_speed_rpm - 1` for ratings), the same at the peak torque
//!   when accelerating, and the capability through the peak torques alone,
//!   each the length of one generator of the zonotope of reachable
//!   accelerations (`capability/mod.rs`).
//!
//! Motor `a` is at least as strong as `b` ([`at_least`]) when they have
//! the same rotor inertia and `a`'s rated torque, peak torque, free speed
//! and stall torque (or maximum speed, both ratings) are each at least
//! `b`'s. Combination `A` dominates `B` when each of its motors is at
//! least as strong as `B`'s. Then, at every design `x`:
//!
//! - the objective is the same function (same rotors, nothing else of the
//!   motor read): `f_A(x) = f_B(x)`, bit for bit;
//! - every constraint of `A` is at most `B`'s: a larger rating lowers
//!   `required / rating`; a line with a larger free speed and stall torque
//!   lies above the other at every torque (`free (1 - T / stall)` grows with
//!   both), so the speed check's `g` is lower (or `B`'s infinite); larger
//!   peak torques scale the generators up, `Z_B` is inside `Z_A`, and every
//!   reachable-acceleration value (a largest disc or segment inside `Z`) is at
//!   least `B`'s, so `g = acceleration_min / value - 1` is lower (the
//!   tip-over limit does not read the motors). Everything else is the same.
//!
//! So every design feasible for `B` is feasible for `A` (also without the
//! capability constraints: `relaxation(B)`'s feasible set lies in
//! `relaxation(A)`'s), hence `opt(A) <= opt(B)` and `opt(relax A) <= opt(relax
//! B)`: every lower bound of `A` is one of `B`. Two exceptions, where the
//! order is not used: when the objective reads a rating (an acceleration
//! metric, `motor_torque`, an acceleration epsilon-constraint:
//! [`motor_order`]: no dominance), and `motors_cannot_tip` /
//! `motors_cannot_slip`, which a larger peak torque makes harder (then the
//! peak torques must be equal). The capability is computed from pairs of
//! generators in floating point; its monotonicity holds to rounding
//! (1e-15 relative), far below every margin here.
//!
//! Dominance is a preorder; with equal figures the earlier combination
//! (combination order) counts as the stronger, which makes it a strict
//! order whose maximal elements lie above every combination
//! ([`dominators`]). The plan then runs in three steps:
//!
//! 1. The maximal combinations (none dominates them) as above: screens,
//!    relaxations, full jobs.
//! 2. Every other combination `B` from its maximal dominators' outcomes
//!    (in parallel, each independent of the others), `L` the largest of
//!    their bounds (a finished one's objective, a skipped one's bound):
//!    - a finished dominator `A`'s best design `x_A` satisfies `B`'s
//!      constraints: then `opt(B) >= opt(A) = f(x_A) >= opt(B)`, so `x_A`
//!      is `B`'s optimum: finished with `A`'s starts re-assessed under
//!      `B`'s constraints (its evaluations are those re-assessments), its
//!      bound `f(x_A)` (of several such `A`, equal but for the optimiser's
//!      spread, the least). Its objective equals `A`'s bit for bit, so the
//!      two tie and are ranked in combination order, as the exhaustive run
//!      ranks two combinations that reach one optimum;
//!    - a dominator skipped because no relaxed design was feasible: `B`
//!      has none either: skipped (`feasible: false`);
//!    - `L` above the incumbent (the best of step 1, which no dominated
//!      combination can beat) by more than [`BOUND_MARGIN`]: skipped, its
//!      bound `L`;
//!    - otherwise (a dominator near the pick whose design `B` cannot
//!      drive, or a dominator interrupted) it is left to step 3.
//! 3. The combinations step 2 left, as in step 1 (their screens, relaxations
//!    and full jobs), with step 1's incumbent.
//!
//! A bound inherited in step 2 is as good as the dominator's: proven given
//! the dominator's optimum (finished), or a screen's or relaxation's value
//! with the margins above (skipped). The exhaustive pick is the best
//! objective, ties within [`super::choice::TIE`] in combination order; every
//! combination that could tie the pick is finished (a skipped bound exceeds
//! the pick by a margin), and a combination finished in step 2 has its
//! dominator's objective exactly, where its own job would have reached it
//! to the optimiser's spread (a few 1e-12 on the benchmark, below `TIE`):
//! so the ranking of steps 1 to 3 makes the exhaustive pick.
//!
//! The comparison is exact: a figure below another's in its last bit (a
//! catalogue's rounding) breaks that dominance, and the weaker combination
//! is then decided by its own screen and relaxation: slower, as exact.
//!
//! When the objective itself needs the capability (an acceleration metric)
//! no relaxation is cheaper and no dominance holds: every combination runs
//! in full, as exhaustively. Without capability constraints (no relaxation)
//! but with dominance, steps 1 and 3 run the full jobs.

use std::cmp::Ordering;
use std::time::Instant;

use rayon::prelude::*;

use super::choice::{Plan, PlanResult};
use super::problem::{Assessment, Evaluator, JobMonitor};
use super::{Job, JobResult, RunStatus};
use crate::catalogue::ResolvedMotor;
use crate::evaluate::{Epsilon, SecondObjective};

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
    r.design.limits = crate::capability::assess::SampledLimits {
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

/// A combination decided by a dominator: its outcome and that dominator.
type Decided = Option<(Outcome, usize)>;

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
    let relaxed: Vec<Option<Job>> = plan.entries.iter().map(|e| relaxation(&e.job)).collect();
    let dominators = dominators(plan);
    if relaxed.iter().all(Option::is_none) && dominators.iter().all(Vec::is_empty) {
        return super::choice::run_plan_exhaustive(plan, shared);
    }
    let n = plan.entries.len();
    let mut evaluations = 0;
    let mut outcome: Vec<Option<Outcome>> = (0..n).map(|_| None).collect();
    // 1. The combinations no other dominates, by their relaxations.
    let maximal: Vec<usize> = (0..n).filter(|&i| dominators[i].is_empty()).collect();
    decide(
        plan,
        &relaxed,
        &maximal,
        &mut outcome,
        shared,
        &mut evaluations,
    );
    // 2. The dominated ones by their dominators' outcomes.
    let inc = best_finished(&outcome);
    let by_dominance: Vec<(usize, Decided, u64)> = (0..n)
        .into_par_iter()
        .filter(|&i| !dominators[i].is_empty())
        .map(|i| {
            let (o, e) = by_dominators(plan, i, &dominators[i], &outcome, inc);
            (i, o, e)
        })
        .collect();
    let mut left = Vec::new();
    let mut design_of = vec![None; n];
    for (i, o, e) in by_dominance {
        evaluations += e;
        if let Some((Outcome::Finished(..), m)) = &o {
            design_of[i] = Some(*m);
        }
        match o.map(|o| o.0) {
            Some(o) => outcome[i] = Some(o),
            None => left.push(i),
        }
    }
    // 3. The dominated ones their dominators did not decide, as in 1.
    decide(
        plan,
        &relaxed,
        &left,
        &mut outcome,
        shared,
        &mut evaluations,
    );
    let outcome = outcome
        .into_iter()
        .map(|o| o.expect("every combination decided"))
        .collect();
    let mut pr = finish(plan, outcome, shared, evaluations, t0);
    pr.design_of = design_of;
    pr
}

/// Decides the combinations `which` of `plan` by their relaxations (steps 1
/// and 2 of the module's first list), with the best finished combination of
/// `outcome` as the first incumbent; writes their outcomes into `outcome`.
fn decide(
    plan: &Plan,
    relaxed: &[Option<Job>],
    which: &[usize],
    outcome: &mut [Option<Outcome>],
    shared: &JobMonitor,
    evaluations: &mut u64,
) {
    // 1. The screen: the first start of every relaxation, in parallel.
    let screens: Vec<(usize, Option<JobResult>)> = which
        .par_iter()
        .map(|&i| {
            let sc = relaxed[i].as_ref().map(|j| {
                let mut first = j.clone();
                first.settings.restarts = 1;
                super::run(&first, shared)
            });
            (i, sc)
        })
        .collect();
    let mut pending = Vec::new();
    for (i, sc) in screens {
        let Some(sc) = sc else {
            pending.push((i, None));
            continue;
        };
        *evaluations += sc.evaluations;
        match sc.status {
            RunStatus::Finished => pending.push((i, Some(sc))),
            RunStatus::NotRun => {
                outcome[i] = Some(Outcome::NotRun(reassessed(&plan.entries[i].job, sc)));
            }
            _ => outcome[i] = Some(Outcome::Interrupted(reassessed(&plan.entries[i].job, sc))),
        }
    }
    // 2. The others in the order of their screens (unbounded ones first).
    pending.sort_by(|a, b| {
        let key = |r: &Option<JobResult>| r.as_ref().map(|r| r.best().assessment.rank_key());
        match (key(&a.1), key(&b.1)) {
            (None, None) => Ordering::Equal,
            (None, Some(_)) => Ordering::Less,
            (Some(_), None) => Ordering::Greater,
            (Some(x), Some(y)) => crate::constraint::feasible_first(x, y),
        }
        .then(a.0.cmp(&b.0))
    });
    for (i, sc) in pending {
        outcome[i] = Some(one(plan, relaxed, i, sc, outcome, shared, evaluations));
    }
}

/// The outcome of combination `i` whose relaxation's screen is `sc` (`None`:
/// no relaxation), given the outcomes so far.
fn one(
    plan: &Plan,
    relaxed: &[Option<Job>],
    i: usize,
    sc: Option<JobResult>,
    outcome: &[Option<Outcome>],
    shared: &JobMonitor,
    evaluations: &mut u64,
) -> Outcome {
    let job = &plan.entries[i].job;
    if let Some(sc) = &sc
        && beaten(&sc.best().assessment, best_finished(outcome), SCREEN_MARGIN)
    {
        return Outcome::Skipped(sc.best().assessment, reassessed(job, sc.clone()));
    }
    // The whole relaxation: its other starts.
    let relaxed_run = sc.map(|sc| {
        let done = sc.evaluations;
        let r = super::run_continuing(
            relaxed[i].as_ref().expect("a screened relaxation"),
            shared,
            sc.starts,
        );
        *evaluations += r.evaluations - done;
        r
    });
    if let Some(r) = &relaxed_run {
        let full = reassessed(job, r.clone());
        match r.status {
            RunStatus::Finished if solves(&r.best().assessment, &full.best().assessment) => {
                // A start's design satisfies every constraint at the
                // relaxed optimum.
                let bound = r.best().assessment.objective;
                return Outcome::Finished(full, Some(bound));
            }
            RunStatus::Finished => {
                let b = r.best().assessment;
                let inc = best_finished(outcome);
                let none_feasible = !b.feasible() && inc.is_some_and(|a| a.feasible());
                if none_feasible || beaten(&b, inc, BOUND_MARGIN) {
                    return Outcome::Skipped(b, full);
                }
            }
            _ => return Outcome::Interrupted(full),
        }
    }
    let mut job = job.clone();
    if let Some(r) = &relaxed_run {
        job.x0.clone_from(&r.best().x);
    }
    let res = super::run(&job, shared);
    *evaluations += res.evaluations;
    let bound = relaxed_run.map(|r| r.best().assessment.objective);
    match res.status {
        RunStatus::Finished => Outcome::Finished(res, bound),
        RunStatus::NotRun => Outcome::NotRun(res),
        RunStatus::Interrupted | RunStatus::Skipped => Outcome::Interrupted(res),
    }
}

/// Whether the motors of a choice like `job`'s can be ordered by
/// dominance (see the module): `Some(equal_peaks)` when neither the
/// objective nor the epsilon-constraint reads a motor rating, with
/// `equal_peaks` true when a larger peak torque is not at least as good
/// (`motors_cannot_tip`, `motors_cannot_slip`); `None` otherwise.
fn motor_order(job: &Job) -> Option<bool> {
    let rated_objective = job.design.objective.metric.is_acceleration()
        || job.goal.minimise_motor_torque
        || matches!(
            job.goal.epsilon,
            Some(Epsilon { objective: SecondObjective::Metric(m), .. }) if m.is_acceleration()
        );
    let limits = &job.design.limits;
    (!rated_objective).then_some(limits.motors_cannot_tip || limits.motors_cannot_slip)
}

/// Whether motor `a` is at least as strong as `b` in every figure a
/// constraint reads, with the same rotor (see the module): the same rotor
/// inertia; rated torque at least `b`'s; peak torque at least (with
/// `equal_peaks`, equal to) `b`'s; both with a line whose free speed and
/// stall torque are at least `b`'s, or both ratings whose maximum speed is.
/// No motor on either side counts as the same motor.
fn at_least(a: Option<ResolvedMotor>, b: Option<ResolvedMotor>, equal_peaks: bool) -> bool {
    let (a, b) = match (a, b) {
        (None, None) => return true,
        (Some(a), Some(b)) => (a, b),
        _ => return false,
    };
    let (ra, rb) = (a.rating, b.rating);
    let peak = if equal_peaks {
        ra.peak() == rb.peak()
    } else {
        ra.peak() >= rb.peak()
    };
    let speed = match (a.line, b.line) {
        (Some(la), Some(lb)) => {
            la.free_speed_rpm >= lb.free_speed_rpm && la.stall_torque >= lb.stall_torque
        }
        (None, None) => ra.max_speed_rpm >= rb.max_speed_rpm,
        _ => false,
    };
    ra.rotor() == rb.rotor() && ra.rated_torque >= rb.rated_torque && peak && speed
}

/// For every combination of `plan`, the maximal combinations that dominate
/// it (see the module); empty for a maximal one, and for all when the
/// motors cannot be ordered ([`motor_order`]).
pub fn dominators(plan: &Plan) -> Vec<Vec<usize>> {
    let n = plan.entries.len();
    let Some(equal_peaks) = motor_order(&plan.entries[0].job) else {
        return vec![Vec::new(); n];
    };
    let motors: Vec<Option<(Option<ResolvedMotor>, Option<ResolvedMotor>)>> = plan
        .entries
        .iter()
        .map(|e| {
            let s = e.job.design.sizing.as_ref()?;
            Some((s.drive.resolved_motor(), s.steer.resolved_motor()))
        })
        .collect();
    let dom = |a: usize, b: usize| match (motors[a], motors[b]) {
        (Some((da, sa)), Some((db, sb))) => {
            at_least(da, db, equal_peaks) && at_least(sa, sb, equal_peaks)
        }
        _ => false,
    };
    // `j` above `i`: dominates it, strictly or (equal figures) earlier.
    let above = |j: usize, i: usize| j != i && dom(j, i) && (j < i || !dom(i, j));
    let maximal: Vec<bool> = (0..n)
        .into_par_iter()
        .map(|i| !(0..n).any(|j| above(j, i)))
        .collect();
    (0..n)
        .into_par_iter()
        .map(|i| {
            if maximal[i] {
                Vec::new()
            } else {
                (0..n).filter(|&j| maximal[j] && dom(j, i)).collect()
            }
        })
        .collect()
}

/// The outcome of the dominated combination `c` from its dominators'
/// (`doms`) and the dominator whose result it re-assessed, with the
/// assessments it took; `None` when they do not decide it (step 2 of the
/// module's second list). `inc` is the best finished combination.
fn by_dominators(
    plan: &Plan,
    c: usize,
    doms: &[usize],
    outcome: &[Option<Outcome>],
    inc: Option<Assessment>,
) -> (Decided, u64) {
    let job = &plan.entries[c].job;
    let result_of = |m: usize| match &outcome[m] {
        Some(
            Outcome::Finished(r, _)
            | Outcome::Skipped(_, r)
            | Outcome::Interrupted(r)
            | Outcome::NotRun(r),
        ) => r,
        None => unreachable!("step 1 decides every maximal combination"),
    };
    let reassessed_from = |m: usize| {
        let r = result_of(m);
        let n = r.starts.len() as u64;
        let mut res = reassessed(job, r.clone());
        res.evaluations = n;
        (res, n)
    };
    // A finished dominator `A` whose best design satisfies `c`'s
    // constraints: `opt(c) >= opt(A) = f(x_A) >= opt(c)`. Of several (equal
    // but for the optimiser's spread), the least objective.
    let monitor = JobMonitor::new();
    let ev = Evaluator::new(job, &monitor);
    let mut tried = 0;
    let mut solved: Option<(f64, usize)> = None;
    for &m in doms {
        if let Some(Outcome::Finished(r, _)) = &outcome[m] {
            tried += 1;
            let own = r.best().assessment;
            if own.feasible()
                && solves(&own, &ev.assess(&r.best().x))
                && solved.is_none_or(|(f, _)| own.objective < f)
            {
                solved = Some((own.objective, m));
            }
        }
    }
    if let Some((f, m)) = solved {
        let (res, n) = reassessed_from(m);
        return (Some((Outcome::Finished(res, Some(f)), m)), tried + n);
    }
    // The largest of the dominators' bounds, every one decided.
    let mut bound: Option<(Assessment, usize)> = None;
    for &m in doms {
        let (a, skipped) = match &outcome[m] {
            Some(Outcome::Finished(r, _)) => (r.best().assessment, false),
            Some(Outcome::Skipped(a, _)) => (*a, true),
            _ => return (None, tried),
        };
        if !a.feasible() {
            if skipped {
                // No relaxed design of `m` was feasible: none of `c`'s is.
                let (res, n) = reassessed_from(m);
                return (Some((Outcome::Skipped(a, res), m)), tried + n);
            }
            // A finished infeasible best: nothing feasible to compare with.
            return (None, tried);
        }
        if bound.is_none_or(|(b, _)| a.objective > b.objective) {
            bound = Some((a, m));
        }
    }
    match bound {
        Some((lb, from)) if beaten(&lb, inc, BOUND_MARGIN) => {
            let (res, n) = reassessed_from(from);
            (Some((Outcome::Skipped(lb, res), from)), tried + n)
        }
        _ => (None, tried),
    }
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
        .min_by(|a, b| crate::constraint::feasible_first(a.rank_key(), b.rank_key()))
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
            .position(|e| e.motors == c.motors)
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

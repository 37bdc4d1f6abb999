//! The optimisation problem as argmin sees it: a cost of the parameter
//! vector, with the constraints folded in by feasibility rules.
//!
//! Each candidate is evaluated by [`crate::evaluate::assess`], the one
//! evaluation of every command. Deb's feasibility rules as one scalar: a
//! feasible design ([`crate::evaluate::Assessed::feasible`]) costs its
//! objective; an infeasible one costs [`INFEASIBLE`] plus its total
//! violation `sum max(0, g)`. Any feasible design beats any infeasible one,
//! and among infeasible designs the less violating wins, so a solver that
//! only compares costs (swarm, simplex, annealing) is driven into the
//! feasible set and then along its boundary.

use std::cell::{Cell, RefCell};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use argmin::core::{CostFunction, Error as ArgminError, Gradient};
use rand::Rng;
use rand_xoshiro::Xoshiro256PlusPlus;

use super::Job;
use crate::constraint::{CONSTRAINT_KINDS, Constraints, FEASIBILITY_TOL};
use crate::design::Design;
use crate::evaluate;
use crate::model::CasterParams;

/// Cost offset of every infeasible design.
pub const INFEASIBLE: f64 = 1e9;
/// Objective values are capped here so that costs stay finite.
pub const OBJECTIVE_CAP: f64 = 1e8;

pub use crate::evaluate::{Epsilon, Goal, SecondObjective, motor_torque_ratio};

/// What one evaluation found, as the solvers see it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Assessment {
    /// The objective, capped at [`OBJECTIVE_CAP`].
    pub objective: f64,
    /// [`evaluate::Assessed::feasible`]: the one feasibility rule.
    pub feasible: bool,
    /// `sum max(0, g)` over the constraints.
    pub violation: f64,
    /// Largest `g` (may be negative).
    pub max_g: f64,
    /// The feasibility-rules cost.
    pub cost: f64,
}

impl Assessment {
    /// `(feasible, objective, violation)`, the key of
    /// [`crate::constraint::feasible_first`].
    #[must_use]
    pub fn rank_key(&self) -> (bool, f64, f64) {
        (self.feasible, self.objective, self.violation)
    }

    /// Feasible ([`evaluate::Assessed::feasible`]).
    #[must_use]
    pub fn feasible(&self) -> bool {
        self.feasible
    }

    /// The feasibility-rules view of an evaluation: `violation` is
    /// `sum max(0, g - FEASIBILITY_TOL)`, a NaN `g` or a non-finite objective
    /// counting [`INFEASIBLE`]; the cost is the objective of a feasible
    /// design, `INFEASIBLE + violation` of any other.
    #[must_use]
    pub fn of(a: &evaluate::Assessed) -> Self {
        let c = &a.constraints;
        let clean = |g: f64| {
            if g.is_nan() {
                INFEASIBLE
            } else {
                g - FEASIBILITY_TOL
            }
        };
        let mut violation: f64 = c.iter().map(|(_, g)| clean(g).max(0.0)).sum();
        let max_g = c
            .iter()
            .map(|(_, g)| if g.is_nan() { INFEASIBLE } else { g })
            .fold(f64::NEG_INFINITY, f64::max);
        let v = a.objective.value;
        let objective = if v.is_finite() {
            v.min(OBJECTIVE_CAP)
        } else {
            violation += INFEASIBLE;
            OBJECTIVE_CAP
        };
        let feasible = a.feasible();
        let cost = if feasible {
            objective
        } else {
            INFEASIBLE + violation.min(INFEASIBLE)
        };
        Assessment {
            objective,
            feasible,
            violation,
            max_g,
            cost,
        }
    }
}

/// One improvement of a start's best: the evaluations of the start so far
/// and the new best's objective and constraint violation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HistoryPoint {
    pub evaluations: u64,
    pub objective: f64,
    pub violation: f64,
}

/// The monitor of a running job, shared by all its starts: counters for
/// the progress display (published by the [`super::progress::Progress`]
/// observers) and the interrupt flag that stops it.
/// Cheap to clone (one `Arc`); dereferences to its [`Counters`].
#[derive(Clone, Debug)]
pub struct JobMonitor(Arc<Counters>);

/// The counters of [`JobMonitor`].
#[derive(Debug, Default)]
pub struct Counters {
    pub evaluations: AtomicU64,
    /// Bits of the best feasible objective so far (`f64::to_bits`; positive
    /// floats order like their bits).
    pub best_bits: AtomicU64,
    pub starts_done: AtomicU64,
    pub interrupt: AtomicBool,
}

impl Default for JobMonitor {
    fn default() -> Self {
        JobMonitor::new()
    }
}

impl std::ops::Deref for JobMonitor {
    type Target = Counters;
    fn deref(&self) -> &Counters {
        &self.0
    }
}

impl JobMonitor {
    /// Fresh counters.
    #[must_use]
    pub fn new() -> Self {
        JobMonitor(Arc::new(Counters {
            best_bits: AtomicU64::new(f64::INFINITY.to_bits()),
            ..Default::default()
        }))
    }

    /// The counters, for an observer (which must own what it holds).
    #[must_use]
    pub fn counters(&self) -> Arc<Counters> {
        Arc::clone(&self.0)
    }
}

impl Counters {
    /// Best feasible objective of any start so far.
    #[must_use]
    pub fn best(&self) -> f64 {
        f64::from_bits(self.best_bits.load(Ordering::Relaxed))
    }

    /// Whether the job was asked to stop.
    #[must_use]
    pub fn interrupted(&self) -> bool {
        self.interrupt.load(Ordering::Relaxed)
    }
}

/// The per-start buffers of the evaluations: the candidate design (the
/// job's, with the free parameters and gear ratios written into it in
/// place) and the scratch space its evaluations write into.
pub struct Scratch {
    pub design: Design,
    pub eval: evaluate::Scratch,
    x: Vec<f64>,
}

impl Scratch {
    /// Buffers for the evaluations of `job`.
    #[must_use]
    pub fn new(job: &Job) -> Self {
        let mut design = job.design.clone();
        if let Some(s) = &mut design.sizing {
            job.space.single_stages(s);
        }
        Scratch {
            eval: evaluate::Scratch::new(design.objective.samples),
            design,
            x: vec![0.0; job.space.dim()],
        }
    }

    /// Writes the design that `x` describes into the buffers.
    pub fn decode(&mut self, job: &Job, x: &[f64]) {
        let d = &mut self.design;
        job.space.decode(x, &mut d.caster, &mut d.betas);
        if let Some(s) = &mut d.sizing {
            job.space.decode_ratios(x, s);
        }
    }

    /// Evaluates the candidate for `job` ([`evaluate::assess`]).
    pub fn assess(&mut self, job: &Job) -> (Assessment, Constraints) {
        let a = evaluate::assess(&self.design, &job.goal, false, &mut self.eval);
        (Assessment::of(&a), a.constraints)
    }
}

/// Best design of a start so far.
#[derive(Clone, Debug)]
pub struct Best {
    pub x: Vec<f64>,
    pub assessment: Assessment,
}

struct Tracker {
    evaluations: u64,
    best: Option<Best>,
    history: Vec<HistoryPoint>,
}

/// Evaluates candidate parameter vectors of one start and remembers the best
/// (so the best survives an interrupted solver). Not shared between threads.
pub struct Evaluator<'a> {
    pub job: &'a Job,
    shared: &'a JobMonitor,
    scratch: RefCell<Scratch>,
    tracker: RefCell<Tracker>,
    /// Evaluations of this start that observers have published.
    published: Arc<AtomicU64>,
    /// Whether the interrupt refused this start some work (an evaluation,
    /// an iteration): the start was cut short, its best is only a best so far.
    cut_short: Cell<bool>,
}

impl<'a> Evaluator<'a> {
    /// An evaluator for one start.
    #[must_use]
    pub fn new(job: &'a Job, shared: &'a JobMonitor) -> Self {
        Evaluator {
            job,
            shared,
            scratch: RefCell::new(Scratch::new(job)),
            tracker: RefCell::new(Tracker {
                evaluations: 0,
                best: None,
                history: Vec::new(),
            }),
            published: Arc::new(AtomicU64::new(0)),
            cut_short: Cell::new(false),
        }
    }

    /// A progress observer for an executor running on this evaluator;
    /// `cost_is_objective` when the executor's cost is [`Evaluator::cost`].
    #[must_use]
    pub fn observer(&self, cost_is_objective: bool) -> super::progress::Progress {
        super::progress::Progress::new(
            self.shared.counters(),
            Arc::clone(&self.published),
            cost_is_objective,
        )
    }

    /// Publishes what no observer saw (evaluations outside executors, such
    /// as the compass search) and the start's best feasible objective.
    pub fn publish_rest(&self) {
        let t = self.tracker.borrow();
        let seen = self.published.swap(t.evaluations, Ordering::Relaxed);
        self.shared
            .evaluations
            .fetch_add(t.evaluations.saturating_sub(seen), Ordering::Relaxed);
        if let Some(b) = t.best.as_ref().filter(|b| b.assessment.feasible()) {
            self.shared
                .best_bits
                .fetch_min(b.assessment.objective.to_bits(), Ordering::Relaxed);
        }
    }

    /// Assesses `x` without counting or tracking it.
    #[must_use]
    pub fn assess(&self, x: &[f64]) -> Assessment {
        self.assess_full(x).0
    }

    /// Assesses `x` and returns its constraint values too.
    #[must_use]
    pub fn assess_full(&self, x: &[f64]) -> (Assessment, Constraints) {
        let mut guard = self.scratch.borrow_mut();
        let s = &mut *guard;
        s.decode(self.job, x);
        s.assess(self.job)
    }

    /// Powell-Hestenes-Rockafellar augmented Lagrangian of `x` for the
    /// constraints `g <= 0` with multipliers `lambda` (indexed by
    /// [`ConstraintKind::index`]) and penalty `rho`:
    /// `f + sum (max(0, lambda + rho g)^2 - lambda^2) / (2 rho)`.
    /// Counts and tracks `x` by its feasibility-rules cost.
    pub fn augmented_lagrangian(
        &self,
        x: &[f64],
        lambda: &[f64; CONSTRAINT_KINDS],
        rho: f64,
    ) -> Result<f64, ArgminError> {
        if self.interrupted() {
            return Err(ArgminError::msg("interrupted"));
        }
        let (a, c) = self.assess_full(x);
        self.track(x, a);
        let mut v = a.objective;
        for (k, g) in c.iter() {
            let l = lambda[k.index()];
            let t = (l + rho * g).max(0.0);
            v += (t * t - l * l) / (2.0 * rho);
        }
        Ok(if v.is_finite() { v } else { INFEASIBLE })
    }

    /// The cost of `x` ([`Assessment::cost`]); counts the evaluation and
    /// tracks the best. Errors once the job is interrupted, which stops the
    /// argmin executor running this start.
    pub fn cost(&self, x: &[f64]) -> Result<f64, ArgminError> {
        if self.interrupted() {
            return Err(ArgminError::msg("interrupted"));
        }
        Ok(self.cost_unchecked(x))
    }

    /// [`Evaluator::cost`] without the interrupt check.
    pub fn cost_unchecked(&self, x: &[f64]) -> f64 {
        let a = self.assess(x);
        self.track(x, a);
        a.cost
    }

    fn track(&self, x: &[f64], a: Assessment) {
        let mut t = self.tracker.borrow_mut();
        t.evaluations += 1;
        let better = t.best.as_ref().is_none_or(|b| a.cost < b.assessment.cost);
        if better {
            t.best = Some(Best {
                x: x.to_vec(),
                assessment: a,
            });
            let evaluations = t.evaluations;
            t.history.push(HistoryPoint {
                evaluations,
                objective: a.objective,
                violation: a.violation,
            });
        }
    }

    /// The smooth surrogate of the cost used by gradient solvers: the worst
    /// case replaced by a log-sum-exp (temperature `1/beta`), constraints by
    /// a quadratic penalty. Tracks the true cost of `x` as a side effect.
    pub fn smooth_cost(&self, x: &[f64], beta: f64, penalty: f64) -> Result<f64, ArgminError> {
        if self.interrupted() {
            return Err(ArgminError::msg("interrupted"));
        }
        let mut guard = self.scratch.borrow_mut();
        let s = &mut *guard;
        s.decode(self.job, x);
        let (a, c) = s.assess(self.job);
        let k = s.eval.kappa.kappas();
        let kmax = k.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let lse = kmax + (k.iter().map(|&v| ((v - kmax) * beta).exp()).sum::<f64>()).ln() / beta;
        let mean = k.iter().sum::<f64>() / k.len() as f64;
        let cfg = &self.job.design.objective;
        let pen: f64 = c.iter().map(|(_, g)| g.max(0.0).powi(2)).sum();
        drop(guard);
        self.track(x, a);
        let v = cfg.w_max * lse + cfg.w_mean * mean + penalty * pen;
        Ok(if v.is_finite() {
            v.min(INFEASIBLE)
        } else {
            INFEASIBLE
        })
    }

    /// Evaluations made by this start.
    #[must_use]
    pub fn evaluations(&self) -> u64 {
        self.tracker.borrow().evaluations
    }

    /// The best design so far.
    #[must_use]
    pub fn best(&self) -> Option<Best> {
        self.tracker.borrow().best.clone()
    }

    /// The history of improvements.
    #[must_use]
    pub fn history(&self) -> Vec<HistoryPoint> {
        self.tracker.borrow().history.clone()
    }

    /// Whether the job was interrupted; asked by a solver deciding whether
    /// to go on, so a `true` marks the start as cut short.
    #[must_use]
    pub fn interrupted(&self) -> bool {
        let stop = self.shared.interrupted();
        if stop {
            self.cut_short.set(true);
        }
        stop
    }

    /// Whether the interrupt stopped this start before it ended on its own.
    #[must_use]
    pub fn cut_short(&self) -> bool {
        self.cut_short.get()
    }

    /// Marks the start as cut short (its result is not a finished start's).
    pub fn mark_cut_short(&self) {
        self.cut_short.set(true);
    }

    /// `x` from the unbounded coordinates `z` (scratch-buffered).
    fn with_z<T>(&self, z: &[f64], f: impl FnOnce(&[f64]) -> T) -> T {
        let mut x = std::mem::take(&mut self.scratch.borrow_mut().x);
        self.job.space.from_unbounded(z, &mut x);
        let out = f(&x);
        self.scratch.borrow_mut().x = x;
        out
    }
}

/// Objective, constraints and feasibility-rules cost of one design of
/// `job` (`caster` at `betas`, the job's own sizing), using `s` for the
/// evaluation.
pub fn assess_design(
    job: &Job,
    caster: &CasterParams,
    betas: &[f64],
    s: &mut evaluate::Scratch,
) -> Assessment {
    let mut d = job.design.clone();
    d.caster = *caster;
    d.betas.clear();
    d.betas.extend_from_slice(betas);
    Assessment::of(&evaluate::assess(&d, &job.goal, false, s))
}

/// argmin problem in the bounded coordinates `x` (for the swarm).
pub struct BoundedProblem<'e, 'a>(pub &'e Evaluator<'a>);

impl CostFunction for BoundedProblem<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, x: &Self::Param) -> Result<f64, ArgminError> {
        self.0.cost(x)
    }
}

/// argmin problem in the unbounded coordinates `z` of
/// [`SearchSpace::from_unbounded`]: the feasibility-rules cost, for the
/// simplex.
pub struct UnboundedProblem<'e, 'a> {
    pub eval: &'e Evaluator<'a>,
}

impl CostFunction for UnboundedProblem<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, z: &Self::Param) -> Result<f64, ArgminError> {
        self.eval.with_z(z, |x| self.eval.cost(x))
    }
}

/// [`UnboundedProblem`] with the random moves of simulated annealing.
pub struct AnnealingProblem<'e, 'a> {
    pub eval: &'e Evaluator<'a>,
    /// Random source of the moves.
    pub rng: RefCell<Xoshiro256PlusPlus>,
}

impl CostFunction for AnnealingProblem<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, z: &Self::Param) -> Result<f64, ArgminError> {
        self.eval.with_z(z, |x| self.eval.cost(x))
    }
}

impl argmin::solver::simulatedannealing::Anneal for AnnealingProblem<'_, '_> {
    type Param = Vec<f64>;
    type Output = Vec<f64>;
    type Float = f64;
    /// Moves one random coordinate by a uniform step of up to `extent / 10`
    /// radians of the bounded parameterisation (temperature-scaled).
    fn anneal(&self, z: &Vec<f64>, extent: f64) -> Result<Vec<f64>, ArgminError> {
        let mut rng = self.rng.borrow_mut();
        let mut out = z.clone();
        let i = rng.random_range(0..z.len());
        let step = (0.1 * extent).clamp(1e-6, 1.0);
        out[i] += rng.random_range(-step..step);
        Ok(out)
    }
}

/// The augmented Lagrangian in `z`, for the polish's inner Nelder-Mead solves.
pub struct LagrangianProblem<'e, 'a> {
    pub eval: &'e Evaluator<'a>,
    pub lambda: [f64; CONSTRAINT_KINDS],
    pub rho: f64,
}

impl CostFunction for LagrangianProblem<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, z: &Self::Param) -> Result<f64, ArgminError> {
        self.eval.with_z(z, |x| {
            self.eval.augmented_lagrangian(x, &self.lambda, self.rho)
        })
    }
}

/// The smooth surrogate of the cost ([`Evaluator::smooth_cost`]) in `z`,
/// for L-BFGS.
pub struct SmoothProblem<'e, 'a> {
    pub eval: &'e Evaluator<'a>,
    /// Log-sum-exp sharpness.
    pub sharpness: f64,
    /// Weight of the constraint penalty.
    pub penalty: f64,
}

impl CostFunction for SmoothProblem<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, z: &Self::Param) -> Result<f64, ArgminError> {
        self.eval.with_z(z, |x| {
            self.eval.smooth_cost(x, self.sharpness, self.penalty)
        })
    }
}

impl Gradient for SmoothProblem<'_, '_> {
    type Param = Vec<f64>;
    type Gradient = Vec<f64>;
    /// Central finite differences of the surrogate, step `1e-6` in `z`.
    fn gradient(&self, z: &Self::Param) -> Result<Vec<f64>, ArgminError> {
        let h = 1e-6;
        let mut g = vec![0.0; z.len()];
        let mut zp = z.clone();
        for i in 0..z.len() {
            zp[i] = z[i] + h;
            let fp = self.cost(&zp)?;
            zp[i] = z[i] - h;
            let fm = self.cost(&zp)?;
            zp[i] = z[i];
            g[i] = (fp - fm) / (2.0 * h);
        }
        Ok(g)
    }
}

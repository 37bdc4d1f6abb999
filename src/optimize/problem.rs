//! The optimisation problem as argmin sees it: a cost of the parameter
//! vector, with the constraints folded in by feasibility rules.
//!
//! Deb's feasibility rules as one scalar: a feasible design costs its
//! objective; an infeasible one costs [`INFEASIBLE`] plus its total
//! violation `sum max(0, g)`. Any feasible design beats any infeasible one,
//! and among infeasible designs the less violating wins, so a solver that
//! only compares costs (swarm, simplex, annealing) is driven into the
//! feasible set and then along its boundary.

use std::cell::RefCell;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use argmin::core::{CostFunction, Error as ArgminError, Gradient};
use rand::Rng;
use rand_xoshiro::Xoshiro256PlusPlus;

use super::space::SearchSpace;
use crate::capability::{self, Transmission, assess, assess::Limits};
use crate::design::inertia_model;
use crate::evaluate::sizing_and_constraints;
use crate::model::CasterParams;
use crate::objective::{self, InertiaModel, Metric, ObjectiveConfig, Workspace};
use crate::physical::Physical;
use crate::sizing::Sizing;
use crate::sizing::{CONSTRAINT_KINDS, ConstraintKind, Constraints, SizingSpec};

/// Cost offset of every infeasible design.
pub const INFEASIBLE: f64 = 1e9;
/// Objective values are capped here so that costs stay finite.
pub const OBJECTIVE_CAP: f64 = 1e8;

/// The constant data of a job's evaluations.
#[derive(Clone, Debug)]
pub struct JobModel {
    /// The caster parameters that the free parameters are written into.
    pub caster: CasterParams,
    /// Placement of the wheels (overwritten when it is free).
    pub betas: Vec<f64>,
    pub objective: ObjectiveConfig,
    pub sizing: Option<SizingSpec>,
    pub margin_min: Option<f64>,
    /// The physical model's data (SPEC 7), `None` for the thesis model.
    pub physical: Option<Physical>,
    /// The kinetic energy model of every evaluation (rebuilt per candidate
    /// when a gear ratio is free, since the rotors reflect through it).
    pub inertia: InertiaModel,
    pub space: SearchSpace,
    /// The capability constraints and `constraints.kappa_max` (SPEC 8).
    pub limits: Limits,
    /// The Pareto front's epsilon-constraint on a second objective (SPEC 9).
    pub epsilon: Option<Epsilon>,
    /// Minimise `motor_torque` (SPEC 9) instead of the objective metric
    /// (a Pareto front's end).
    pub minimise_motor_torque: bool,
}

/// A second objective bounded by `epsilon` (the Pareto front's
/// epsilon-constraint, SPEC 9): `g = value / epsilon - 1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Epsilon {
    pub objective: SecondObjective,
    pub epsilon: f64,
}

/// What a Pareto front's second objective is (SPEC 9).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SecondObjective {
    /// A metric of SPEC 2 or 8, weighted as the file's objective.
    Metric(Metric),
    /// The larger of the two motors' peak torque over its peak rating.
    MotorTorque,
}

impl JobModel {
    /// Whether an evaluation needs the capability at every sample.
    #[must_use]
    pub fn needs_capability(&self) -> bool {
        self.objective.metric.is_acceleration()
            || self.limits.need_capability()
            || matches!(
                self.epsilon,
                Some(Epsilon {
                    objective: SecondObjective::Metric(m),
                    ..
                }) if m.is_acceleration()
            )
    }
}

/// What one evaluation found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Assessment {
    pub objective: f64,
    /// `sum max(0, g)` over the constraints.
    pub violation: f64,
    /// Largest `g` (may be negative).
    pub max_g: f64,
    /// The feasibility-rules cost.
    pub cost: f64,
}

impl Assessment {
    /// Feasible: every `g <= 0`.
    #[must_use]
    pub fn feasible(&self) -> bool {
        self.violation <= 0.0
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

/// The per-start buffers of the evaluations: objective and capability
/// workspaces, and the candidate's design (its sizing too, whose free gear
/// ratios are overwritten in place).
pub struct Scratch {
    pub ws: Workspace,
    pub cap: capability::Workspace,
    pub caster: CasterParams,
    pub betas: Vec<f64>,
    pub sizing: Option<SizingSpec>,
    x: Vec<f64>,
}

impl Scratch {
    /// Buffers for the evaluations of `model`.
    #[must_use]
    pub fn new(model: &JobModel) -> Self {
        let mut sizing = model.sizing.clone();
        if let Some(s) = &mut sizing {
            model.space.single_stages(s);
        }
        Scratch {
            ws: Workspace::new(model.objective.samples),
            cap: capability::Workspace::new(model.objective.samples),
            caster: model.caster,
            betas: model.betas.clone(),
            sizing,
            x: vec![0.0; model.space.dim()],
        }
    }

    /// Writes the design that `x` describes into the buffers.
    pub fn decode(&mut self, model: &JobModel, x: &[f64]) {
        model.space.decode(x, &mut self.caster, &mut self.betas);
        if let Some(s) = &mut self.sizing {
            model.space.decode_ratios(x, s);
        }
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
    pub model: &'a JobModel,
    shared: &'a JobMonitor,
    scratch: RefCell<Scratch>,
    tracker: RefCell<Tracker>,
    /// Evaluations of this start that observers have published.
    published: Arc<AtomicU64>,
}

impl<'a> Evaluator<'a> {
    /// An evaluator for one start.
    #[must_use]
    pub fn new(model: &'a JobModel, shared: &'a JobMonitor) -> Self {
        Evaluator {
            model,
            shared,
            scratch: RefCell::new(Scratch::new(model)),
            tracker: RefCell::new(Tracker {
                evaluations: 0,
                best: None,
                history: Vec::new(),
            }),
            published: Arc::new(AtomicU64::new(0)),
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
        s.decode(self.model, x);
        assess_design_full(self.model, s)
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
        if self.shared.interrupted() {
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
        if self.shared.interrupted() {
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
        if self.shared.interrupted() {
            return Err(ArgminError::msg("interrupted"));
        }
        let mut guard = self.scratch.borrow_mut();
        let s = &mut *guard;
        s.decode(self.model, x);
        let (a, c) = assess_design_full(self.model, s);
        let k = s.ws.kappas();
        let kmax = k.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let lse = kmax + (k.iter().map(|&v| ((v - kmax) * beta).exp()).sum::<f64>()).ln() / beta;
        let mean = k.iter().sum::<f64>() / k.len() as f64;
        let cfg = &self.model.objective;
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

    /// Whether the job was interrupted.
    #[must_use]
    pub fn interrupted(&self) -> bool {
        self.shared.interrupted()
    }

    /// `x` from the unbounded coordinates `z` (scratch-buffered).
    fn with_z<T>(&self, z: &[f64], f: impl FnOnce(&[f64]) -> T) -> T {
        let mut x = std::mem::take(&mut self.scratch.borrow_mut().x);
        self.model.space.from_unbounded(z, &mut x);
        let out = f(&x);
        self.scratch.borrow_mut().x = x;
        out
    }
}

/// Objective, constraints and feasibility-rules cost of one design (`caster`
/// at `betas`, the job's own sizing), using `ws` for the objective.
pub fn assess_design(
    m: &JobModel,
    caster: &CasterParams,
    betas: &[f64],
    ws: &mut Workspace,
) -> Assessment {
    let mut s = Scratch::new(m);
    s.caster = *caster;
    s.betas.clear();
    s.betas.extend_from_slice(betas);
    std::mem::swap(&mut s.ws, ws);
    let a = assess_design_full(m, &mut s).0;
    std::mem::swap(&mut s.ws, ws);
    a
}

/// Objective, constraints and feasibility-rules cost of the design in the
/// buffers `s` (its placement, parameters and, with free gear ratios, its
/// sizing), with the constraint values. The capability (SPEC 8) is computed
/// only when the objective, a constraint or the epsilon-constraint needs it.
pub fn assess_design_full(m: &JobModel, s: &mut Scratch) -> (Assessment, Constraints) {
    let sizing = if m.space.has_ratios() {
        s.sizing.as_ref()
    } else {
        m.sizing.as_ref()
    };
    let rebuilt;
    let inertia = if m.space.has_ratios() {
        rebuilt = inertia_model(m.physical.as_ref(), sizing);
        &rebuilt
    } else {
        &m.inertia
    };
    let kv = objective::evaluate_model(&s.caster, &s.betas, &m.objective, inertia, &mut s.ws);
    let sc = sizing_and_constraints(
        &s.caster,
        &s.betas,
        sizing,
        m.margin_min,
        m.physical.as_ref(),
    );
    let (sz, mut c) = (sc.sizing, sc.constraints);
    let cap = if m.needs_capability() {
        sizing
            .and_then(|z| Some((z, Transmission::from_sizing(z)?)))
            .map(|(z, tr)| {
                let rest = assess::rest_of(inertia, z.g);
                assess::of_model(
                    &s.caster,
                    &s.betas,
                    &m.objective,
                    inertia,
                    &tr,
                    &rest,
                    z.steer.friction_coefficient,
                    &mut s.cap,
                )
            })
    } else {
        None
    };
    assess::constraints_into(&mut c, &m.limits, cap.as_ref(), kv.kappa_max);
    let mut v = cap
        .as_ref()
        .and_then(|_| assess::objective_of(&m.objective, &s.cap))
        .unwrap_or(kv);
    if let Some(e) = &m.epsilon {
        let b = match e.objective {
            SecondObjective::MotorTorque => sz.as_ref().map_or(f64::NAN, motor_torque_ratio),
            SecondObjective::Metric(metric) if metric == m.objective.metric => v.objective,
            SecondObjective::Metric(metric) => second_metric(m, metric, s, inertia, kv.objective),
        };
        let g = if b.is_nan() {
            f64::NAN
        } else {
            b / e.epsilon - 1.0
        };
        c.set(ConstraintKind::ParetoEpsilon, Some(g));
    }
    if m.minimise_motor_torque {
        v.objective = sz.as_ref().map_or(f64::NAN, motor_torque_ratio);
    }
    // A NaN constraint counts as violated by INFEASIBLE (`f64::max` would
    // drop it), and so does an objective that is not a finite number: such
    // a design is never feasible, however its constraints come out.
    let clean = |g: f64| if g.is_nan() { INFEASIBLE } else { g };
    let mut violation: f64 = c.iter().map(|(_, g)| clean(g).max(0.0)).sum();
    let max_g = c
        .iter()
        .map(|(_, g)| clean(g))
        .fold(f64::NEG_INFINITY, f64::max);
    let objective = if v.objective.is_finite() {
        v.objective.min(OBJECTIVE_CAP)
    } else {
        violation += INFEASIBLE;
        OBJECTIVE_CAP
    };
    let cost = if violation > 0.0 {
        INFEASIBLE + violation.min(INFEASIBLE)
    } else {
        objective
    };
    (
        Assessment {
            objective,
            violation,
            max_g,
            cost,
        },
        c,
    )
}

/// `motor_torque` of SPEC 9: the larger of the two motors' required peak
/// torque over its peak rating (NaN when a motor has no rating).
#[must_use]
pub fn motor_torque_ratio(sz: &Sizing) -> f64 {
    let one = |m: &crate::sizing::MotorSizing| {
        m.rating
            .as_ref()
            .map_or(f64::NAN, |r| m.motor_peak_torque / r.peak())
    };
    one(&sz.drive).max(one(&sz.steer))
}

/// The value of a second metric (the epsilon-constraint's) of the design in
/// `s`, weighted as the file's objective; `kappa_objective` is the
/// objective metric's kappa value (reused when the metric is a kappa one of
/// the same kind).
fn second_metric(
    m: &JobModel,
    metric: Metric,
    s: &mut Scratch,
    inertia: &InertiaModel,
    kappa_objective: f64,
) -> f64 {
    let cfg = ObjectiveConfig {
        metric,
        ..m.objective
    };
    if metric.is_acceleration() {
        // The capability is in `s.cap` (needs_capability said so).
        return assess::objective_of(&cfg, &s.cap).map_or(f64::NAN, |v| v.objective);
    }
    let same_kappa = matches!(
        (m.objective.metric, metric),
        (
            Metric::LinearAcceleration | Metric::AngularAcceleration,
            Metric::Translational
        )
    );
    if same_kappa {
        return kappa_objective;
    }
    objective::evaluate_model(&s.caster, &s.betas, &cfg, inertia, &mut s.ws).objective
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
/// [`SearchSpace::from_unbounded`] (for simplex, annealing and L-BFGS).
pub struct UnboundedProblem<'e, 'a> {
    pub eval: &'e Evaluator<'a>,
    /// Random source of the annealing moves.
    pub rng: RefCell<Xoshiro256PlusPlus>,
    /// Log-sum-exp sharpness and penalty weight of the smooth surrogate.
    pub smooth: (f64, f64),
}

impl CostFunction for UnboundedProblem<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, z: &Self::Param) -> Result<f64, ArgminError> {
        self.eval.with_z(z, |x| self.eval.cost(x))
    }
}

impl argmin::solver::simulatedannealing::Anneal for UnboundedProblem<'_, '_> {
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

/// All constraint kinds, for iterating multipliers.
pub const KINDS: [ConstraintKind; CONSTRAINT_KINDS] = ConstraintKind::ALL;

/// Cost of the smooth surrogate for L-BFGS, in `z`.
pub struct SmoothProblem<'e, 'a>(pub &'e UnboundedProblem<'e, 'a>);

impl CostFunction for SmoothProblem<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, z: &Self::Param) -> Result<f64, ArgminError> {
        let (beta, pen) = self.0.smooth;
        self.0
            .eval
            .with_z(z, |x| self.0.eval.smooth_cost(x, beta, pen))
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

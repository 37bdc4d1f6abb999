//! The one evaluation of a design: metrics (SPEC 2), sizing (SPEC 3),
//! stability (SPEC 4), capability (SPEC 8) and every constraint.
//!
//! [`assess`] evaluates a validated [`Design`] (the model, in Pinocchio's
//! Model/Data split) into a [`Scratch`] (the data it writes); the optimiser
//! (per candidate, with the job's [`Goal`]), sweep, pareto, compare and
//! evaluate all call it, so every constraint is computed in this one place
//! and every command agrees on feasibility ([`Assessed::feasible`]).
//! [`evaluate_design`] adds what `isocaster evaluate` reports besides.

use serde::Serialize;

use crate::capability::{self, assess, assess::DesignCapability};
use crate::design::Design;
use crate::design::{ModelKind, PhysicalModel};
use crate::model::CasterParams;
use crate::objective::{
    self, AccelerationMetric, InertiaModel, Metric, ObjectiveValue, Steering, Workspace,
};
use crate::opspace;
use crate::physical::Equivalent;

fn is_thesis(m: &ModelKind) -> bool {
    *m == ModelKind::Thesis
}
use crate::constraint::{ConstraintKind, ConstraintReport, Constraints};
use crate::footprint::Geometry;
use crate::sizing::{self, Sizing};
use crate::stability;

pub use crate::constraint::FEASIBILITY_TOL;

/// Relative spread of the condition number over the samples below which a
/// curve counts as constant ([`Metrics::constant`]): far above round-off
/// (about 1e-15), far below any difference a design change makes.
pub const CONSTANT_SPREAD: f64 = 1e-9;

/// One sample of the objective: steering sample angle and condition number.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Sample {
    pub angle_rad: f64,
    pub kappa: f64,
}

/// The objective's values over the samples (SPEC 2).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Metrics {
    pub metric: Metric,
    pub steering: Steering,
    pub kappa_max: f64,
    pub kappa_mean: f64,
    pub kappa_min: f64,
    pub objective: f64,
    /// Sample angle of the worst condition number [deg]; noise when
    /// `constant` (then every sample is the worst).
    pub worst_angle_deg: f64,
    /// The condition number is the same at every sample (its spread
    /// `kappa_max - kappa_min` is at most [`CONSTANT_SPREAD`] of
    /// `kappa_max`): "constant over heading", no worst angle. In the
    /// physical model every translational curve under the heading pattern
    /// is constant: `A_phys` does not depend on the steering angle, so the
    /// translational block of `Lambda_aug` at heading `a` is `R(-a) T R(-a)^T`
    /// with one `T` (tested in `tests/it/constant.rs`).
    pub constant: bool,
    /// Rotational kinetic energy of the base at the worst sample,
    /// `Lambda_w,aug` (thesis 4.20) [kg m^2]; in the physical model the yaw
    /// entry of `Lambda_aug` (the inertia a pure rotation about the base
    /// centre sees).
    pub lambda_w_aug: f64,
    pub samples: Vec<Sample>,
}

/// The unit of the objective of `metric` as summaries show it: empty for
/// the condition numbers (dimensionless), `s^2/m` and `s^2/rad` for the
/// acceleration metrics (`1 / linear_min`, `1 / angular_min`, SPEC 8).
#[must_use]
pub fn objective_unit(metric: Metric) -> &'static str {
    match metric {
        Metric::Condition(_) => "",
        Metric::Acceleration(AccelerationMetric::Linear) => "s^2/m",
        Metric::Acceleration(AccelerationMetric::Angular) => "s^2/rad",
    }
}

/// Wheel count and placement.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WheelsReport {
    pub count: usize,
    pub angles_deg: Vec<f64>,
}

/// One body's share of the base's kinetic energy (physical model), as
/// equivalent masses along and across one wheel at `phi = 0` and as yaw
/// inertia about the base centre ([`Equivalent`]). Per caster except the
/// chassis, which is the whole base's.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BodyReport {
    pub body: String,
    /// `true` for a per-caster body (counted `N` times in `Lambda_aug`).
    pub per_caster: bool,
    /// Equivalent mass along the rolling direction [kg].
    pub mass_along: f64,
    /// Equivalent mass across the wheel (the swivel direction) [kg].
    pub mass_across: f64,
    /// Yaw inertia about the base centre [kg m^2].
    pub yaw_inertia: f64,
}

/// What makes up `Lambda_aug` in the physical model.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PhysicalReport {
    pub bodies: Vec<BodyReport>,
}

impl PhysicalReport {
    /// The breakdown of design `d`'s kinetic energy by body.
    #[must_use]
    pub fn of(d: &Design, pm: &PhysicalModel) -> Self {
        let p = &d.caster;
        let ch = pm.data.lambda_chassis();
        let mut bodies = vec![BodyReport {
            body: "chassis".into(),
            per_caster: false,
            mass_along: ch.xx,
            mass_across: ch.yy,
            yaw_inertia: ch.zz,
        }];
        for share in pm.data.body_shares(&pm.rotor_names, p, &d.motor_rotors()) {
            let e = Equivalent::of(p, &share.a);
            bodies.push(BodyReport {
                body: share.name,
                per_caster: true,
                mass_along: e.mass_along,
                mass_across: e.mass_across,
                yaw_inertia: e.yaw_inertia,
            });
        }
        PhysicalReport { bodies }
    }
}

/// The acceleration capability of a design (SPEC 8), each the minimum over
/// the steering samples.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct AccelerationReport {
    /// Every planar acceleration of this magnitude is reachable [m/s^2].
    pub linear_min: f64,
    /// Every angular acceleration of this magnitude is reachable [rad/s^2].
    pub angular_min: f64,
    /// Reachable along the rolling direction (heading pattern; `null` for
    /// `common`) [m/s^2].
    pub linear_along: Option<f64>,
    /// The tip-over limit [m/s^2], when `physical.chassis.com_height` is known.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tip_over: Option<f64>,
    /// The largest centre-of-mass acceleration the motors can produce at
    /// rest [m/s^2] (SPEC 11.3).
    pub linear_max: f64,
    /// Above 1 the motors can tip the base over (SPEC 11.3), when
    /// `com_height` is known.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tip_ratio: Option<f64>,
    /// `linear_max / (mu g)`: above 1 the motors can spin the wheels (SPEC 11.3).
    pub slip_ratio: f64,
    /// `min(linear_min, tip_over, mu g)` [m/s^2]: the acceleration limit to
    /// set in the controller (SPEC 11.3).
    pub safe: f64,
}

impl AccelerationReport {
    /// The report of a capability evaluation.
    #[must_use]
    pub fn of(c: &DesignCapability) -> Self {
        AccelerationReport {
            linear_min: c.value.linear_min.value,
            angular_min: c.value.angular_min.value,
            linear_along: c.value.linear_along.map(|e| e.value),
            tip_over: c.tip_over.map(|e| e.value),
            linear_max: c.value.linear_max.map_or(f64::NAN, |e| e.value),
            tip_ratio: c.value.tip_ratio.map(|e| e.value),
            slip_ratio: c.slip_ratio.value,
            safe: c.safe,
        }
    }
}

/// One load case's evaluation in `evaluate --json`'s `cases` (SPEC 11.4).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CaseReport {
    pub name: String,
    pub metrics: Metrics,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub acceleration: Option<AccelerationReport>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sizing: Option<Sizing>,
    pub constraints: Vec<ConstraintReport>,
    pub feasible: bool,
}

/// The capability of design `d` (SPEC 8) when both motors have a rating,
/// per-sample values in `s.capability`: with load cases the worst over the
/// cases, and the per-sample values the last case's (as [`assess()`]); for
/// one case's values pass that case's design ([`Design::with_case`]).
#[must_use]
pub fn capability_of(d: &Design, s: &mut Scratch) -> Option<DesignCapability> {
    assess(d, &Goal::default(), true, s).capability
}

/// `Lambda_aug` [kg, kg m, kg m^2] in {B} at one steering configuration.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LambdaAt {
    /// Steering angles `phi_i` [rad], one per wheel.
    pub phi_rad: Vec<f64>,
    /// The 3x3 matrix, rows `(x, y, theta)`.
    pub matrix: [[f64; 3]; 3],
}

impl LambdaAt {
    /// `Lambda_aug` of design `d` at steering angles `phis` (one per wheel).
    #[must_use]
    pub fn of(d: &Design, phis: &[f64]) -> LambdaAt {
        let m = objective::lambda_aug_at(&d.caster, &d.betas, &d.inertia_model(), phis);
        LambdaAt {
            phi_rad: phis.to_vec(),
            matrix: std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)])),
        }
    }
}

/// `Lambda_aug` at the worst sample and at configurations asked for
/// (`evaluate --steering-deg`), for checks against simulators (SPEC 12).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LambdaReport {
    /// At the objective's worst sample.
    pub worst: LambdaAt,
    /// At each configuration asked for, in order (empty unless asked).
    pub at: Vec<LambdaAt>,
}

impl LambdaReport {
    /// `Lambda_aug` of design `d` at its worst sample (of evaluation `e`)
    /// and at each configuration of `at` (steering angles [rad], one per wheel).
    #[must_use]
    pub fn of(d: &Design, e: &Evaluation, at: &[Vec<f64>]) -> LambdaReport {
        let worst = e.metrics.worst_angle_deg.to_radians();
        let phis: Vec<f64> = d
            .betas
            .iter()
            .map(|&b| d.objective.steering_angle(worst, b))
            .collect();
        LambdaReport {
            worst: LambdaAt::of(d, &phis),
            at: at.iter().map(|phis| LambdaAt::of(d, phis)).collect(),
        }
    }
}

/// The footprint of a design (SPEC 11.1), when it has a `geometry` block.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FootprintReport {
    /// The radius `s` each caster sweeps about its steering axis [m].
    pub swept_radius: f64,
    /// `geometry.clearance` [m].
    pub clearance: f64,
    /// The smallest signed distance from a steering axis to the outline [m]
    /// (positive inside; the swept circle and the clearance fit when it is
    /// at least `swept_radius + clearance`); without an outline, absent.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub edge_distance_min: Option<f64>,
    /// The smallest distance between two steering axes [m] (the circles are
    /// clear when it is at least `2 swept_radius + clearance`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub axis_spacing_min: Option<f64>,
}

impl FootprintReport {
    /// The footprint of modules `p` at `betas` in `geo`.
    #[must_use]
    pub fn of(geo: &Geometry, p: &CasterParams, betas: &[f64]) -> Self {
        FootprintReport {
            swept_radius: geo.swept_radius(p),
            clearance: geo.clearance,
            edge_distance_min: geo.edge_distance_min(p, betas),
            axis_spacing_min: crate::footprint::axis_spacing_min(p.h, betas),
        }
    }
}

/// Everything `evaluate` reports about a design.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Evaluation {
    pub name: String,
    /// `physical` for the physical model (SPEC 7); absent for the thesis's.
    #[serde(skip_serializing_if = "is_thesis")]
    pub model: ModelKind,
    /// The physical model's breakdown of `Lambda_aug` by body.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub physical: Option<PhysicalReport>,
    pub wheels: WheelsReport,
    pub design: CasterParams,
    pub metrics: Metrics,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sizing: Option<Sizing>,
    pub stability_margin: f64,
    /// The footprint (SPEC 11.1), when the design has a `geometry` block.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub footprint: Option<FootprintReport>,
    /// The acceleration capability (SPEC 8), when both motors have a rating.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub acceleration: Option<AccelerationReport>,
    pub constraints: Vec<ConstraintReport>,
    /// The constraint with the largest `g`, when there is any.
    pub tightest_constraint: Option<String>,
    pub feasible: bool,
    /// With load cases (SPEC 11.4), each case evaluated whole.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cases: Option<Vec<CaseReport>>,
    /// `Lambda_aug` at the worst sample and at asked configurations:
    /// `evaluate --json` only (see [`LambdaReport::of`]), not in results.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lambda_aug: Option<LambdaReport>,
}

/// The scratch space an evaluation writes into (Pinocchio's `Data` beside
/// its `Model`, the validated [`Design`]): the per-sample condition numbers
/// and the per-sample capability. Built once per thread (an optimiser
/// start, a sweep worker); [`assess`] allocates nothing else.
pub struct Scratch {
    /// The condition numbers `kappa_k` of the last evaluation (SPEC 2).
    pub kappa: Workspace,
    /// The capability per sample of the last evaluation that computed it
    /// (SPEC 8).
    pub capability: capability::CapabilityWorkspace,
    points: Vec<[f64; 2]>,
    sorted: Vec<[f64; 2]>,
    hull: Vec<[f64; 2]>,
    axes: Vec<[f64; 2]>,
    trig: capability::tipping::ContactTrig,
}

impl Scratch {
    /// A scratch space for designs sampled `samples` times.
    #[must_use]
    pub fn new(samples: usize) -> Self {
        Scratch {
            kappa: Workspace::new(samples),
            capability: capability::CapabilityWorkspace::new(samples),
            points: Vec::with_capacity(8),
            sorted: Vec::with_capacity(8),
            hull: Vec::with_capacity(16),
            axes: Vec::with_capacity(8),
            trig: capability::tipping::ContactTrig::default(),
        }
    }
}

/// What an optimisation asks of a design beyond the design itself: a
/// Pareto front's epsilon-constraint on a second objective and, at one end
/// of the front, `motor_torque` as the objective (SPEC 9). The default asks
/// nothing more.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Goal {
    /// The epsilon-constraint `pareto_epsilon`.
    pub epsilon: Option<Epsilon>,
    /// The constraint `tie_break`: the problem's own objective held within
    /// its tolerance of the optimum while a second objective decides
    /// (`objective.tie_break`).
    pub tie: Option<Epsilon>,
    /// Minimise `motor_torque` (SPEC 9) instead of the objective metric.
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

impl SecondObjective {
    /// Every name [`SecondObjective::from_name`] reads, as a list for
    /// messages.
    pub const NAMES: &'static str =
        "translational, full, linear_acceleration, angular_acceleration, motor_torque";

    /// The objective named `name`: `translational`, `full`,
    /// `linear_acceleration`, `angular_acceleration` or `motor_torque`.
    #[must_use]
    pub fn from_name(name: &str) -> Option<SecondObjective> {
        match name {
            "motor_torque" => Some(SecondObjective::MotorTorque),
            _ => Metric::from_name(name).map(SecondObjective::Metric),
        }
    }

    /// Its name, as [`SecondObjective::from_name`] reads it.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            SecondObjective::Metric(m) => m.as_str(),
            SecondObjective::MotorTorque => "motor_torque",
        }
    }

    /// The unit of its values as summaries show them: that of the
    /// metric's objective ([`objective_unit`]); `motor_torque` is a ratio
    /// of torques (dimensionless).
    #[must_use]
    pub fn unit(self) -> &'static str {
        match self {
            SecondObjective::Metric(m) => objective_unit(m),
            SecondObjective::MotorTorque => "",
        }
    }

    /// Whether it needs both motors rated (the acceleration metrics and
    /// `motor_torque`).
    #[must_use]
    pub fn needs_ratings(self) -> bool {
        match self {
            SecondObjective::Metric(m) => m.is_acceleration(),
            SecondObjective::MotorTorque => true,
        }
    }
}

impl Goal {
    /// Whether evaluating `d` for this goal needs the capability at every
    /// sample: an acceleration metric, a capability constraint, or an
    /// acceleration metric as the epsilon-constraint's objective.
    #[must_use]
    pub fn needs_capability(&self, d: &Design) -> bool {
        let bounded = |e: Option<Epsilon>| {
            matches!(
                e,
                Some(Epsilon {
                    objective: SecondObjective::Metric(m),
                    ..
                }) if m.is_acceleration()
            )
        };
        d.objective.metric.is_acceleration()
            || d.limits.need_capability()
            || bounded(self.epsilon)
            || bounded(self.tie)
    }
}

/// The objective a job minimises, whatever it measures (a condition
/// number, an inverse acceleration, `motor_torque`): its value, in the
/// unit of [`objective_unit`], and the sample the metric is worst at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Minimised {
    pub value: f64,
    /// Index `k` of the metric's worst sample (for `motor_torque`, the
    /// metric's: the torque has no samples).
    pub worst_sample: usize,
}

impl From<ObjectiveValue> for Minimised {
    /// A condition-number objective.
    fn from(v: ObjectiveValue) -> Self {
        Minimised {
            value: v.objective,
            worst_sample: v.worst_sample,
        }
    }
}

impl From<assess::AccelerationObjective> for Minimised {
    fn from(v: assess::AccelerationObjective) -> Self {
        Minimised {
            value: v.objective,
            worst_sample: v.worst_sample,
        }
    }
}

/// What one evaluation of a design found: every value the commands report
/// or rank by, and every constraint's `g`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Assessed {
    /// The condition-number objective of the design's model (SPEC 2), for
    /// every metric; its `kappa_k` are in [`Scratch::kappa`].
    pub kappa: ObjectiveValue,
    /// The objective minimised: the metric's (SPEC 2, or SPEC 8's for an
    /// acceleration metric with a capability), or `motor_torque` when the
    /// goal says so.
    pub objective: Minimised,
    /// The motor sizing (SPEC 3), when there is a sizing block.
    pub sizing: Option<Sizing>,
    /// The support-polygon stability margin (SPEC 4) [m].
    pub stability_margin: f64,
    /// The capability (SPEC 8), when it was computed and both motors have a
    /// rating.
    pub capability: Option<DesignCapability>,
    /// Every constraint's `g` (SPEC 3, 4, 8, 9, 11), with load cases its
    /// largest over the cases (SPEC 11.4).
    pub constraints: Constraints,
    /// With load cases: the case of the largest objective (whose values
    /// `objective`, `kappa`, `sizing` and `stability_margin` are) and each
    /// constraint's deciding case, indices into `Design::cases`.
    pub deciding: Option<Deciding>,
}

/// Which load case decides what (SPEC 11.4), as indices into `Design::cases`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Deciding {
    /// The case with the largest objective.
    pub objective: usize,
    /// Per [`ConstraintKind::index`], the case with the largest `g`.
    pub constraints: [usize; crate::constraint::CONSTRAINT_KINDS],
}

impl Assessed {
    /// Feasible: every constraint [`constraint::satisfied`] and the objective a
    /// finite number (a design whose objective is not is never feasible).
    #[must_use]
    pub fn feasible(&self) -> bool {
        self.constraints.is_feasible() && self.objective.value.is_finite()
    }
}

/// Evaluates design `d` for `goal` into `s`: the one evaluation every
/// command uses (evaluate, optimize, sweep, compare, pareto). The capability
/// is computed when the goal needs it or `with_capability` asks for it (and
/// both motors have a rating). With load cases (SPEC 11.4) every case is
/// evaluated whole: the objective is the largest case objective, each
/// constraint's `g` its largest over the cases, each capability value its
/// worst ([`Assessed::deciding`] says which case); `s` then holds the last
/// case's per-sample values. Allocation free.
pub fn assess(d: &Design, goal: &Goal, with_capability: bool, s: &mut Scratch) -> Assessed {
    if d.model.cases().is_empty() {
        return assess_case(
            d,
            d.model.physical().map(|p| &p.data),
            goal,
            with_capability,
            s,
        );
    }
    let mut best: Option<Assessed> = None;
    let mut deciding = Deciding {
        objective: 0,
        constraints: [0; crate::constraint::CONSTRAINT_KINDS],
    };
    for (i, case) in d.model.cases().iter().enumerate() {
        let a = assess_case(d, Some(&case.physical), goal, with_capability, s);
        let Some(b) = best.as_mut() else {
            best = Some(a);
            continue;
        };
        let worse = |x: f64, y: f64| x.is_nan() || (!y.is_nan() && x > y);
        for (k, g) in a.constraints.iter() {
            if b.constraints.get(k).is_none_or(|h| worse(g, h)) {
                b.constraints.set(k, Some(g));
                deciding.constraints[k.index()] = i;
            }
        }
        b.capability = match (b.capability, a.capability) {
            (Some(x), Some(y)) => Some(x.worst(&y)),
            (x, y) => x.or(y),
        };
        if worse(a.objective.value, b.objective.value) {
            deciding.objective = i;
            b.kappa = a.kappa;
            b.objective = a.objective;
            b.sizing = a.sizing;
            b.stability_margin = a.stability_margin;
        }
    }
    best.map(|b| Assessed {
        deciding: Some(deciding),
        ..b
    })
    .expect("at least one load case")
}

/// [`assess`] of `d` with the physical model `physical` (a load case's, or
/// the design's own; `None` for the thesis's model).
fn assess_case(
    d: &Design,
    physical: Option<&crate::physical::Bodies>,
    goal: &Goal,
    with_capability: bool,
    s: &mut Scratch,
) -> Assessed {
    let inertia = crate::design::inertia_model(physical, d.sizing.as_ref());
    let kv = objective::evaluate_model(&d.caster, &d.betas, &d.objective, &inertia, &mut s.kappa);
    let sz = d
        .sizing
        .as_ref()
        .map(|spec| sizing::size_model(&d.caster, d.betas.len(), spec, physical));
    // In the physical model the margin is measured from the centre of mass
    // (issue 18), and the base must stand: the centre of mass inside the
    // contact hull at every sample (`upright`, always on).
    let com = physical.map_or([0.0, 0.0], |p| p.com);
    let margin = if com == [0.0, 0.0] {
        stability::stability_margin(&d.caster, &d.betas)
    } else {
        s.points.clear();
        for &beta in &d.betas {
            s.points
                .push(crate::model::steering_axis_position(d.caster.h, beta));
        }
        stability::convex_hull_into(&s.points, &mut s.sorted, &mut s.hull);
        (stability::signed_distance(&s.hull, com) - d.caster.b) / d.caster.h
    };
    let mut c = sizing::constraints(sz.as_ref(), margin, d.margin_min);
    if physical.is_some() {
        let plan = capability::SamplingPlan::of(&d.objective);
        let dist = capability::tipping::support_distance(
            &d.caster,
            &d.betas,
            &plan,
            com,
            &mut s.trig,
            &mut s.axes,
            &mut s.points,
            &mut s.sorted,
            &mut s.hull,
        );
        c.set(ConstraintKind::Upright, Some(-dist.value / d.caster.h));
    }
    // The footprint (SPEC 11.1), with an outline.
    if let Some(geo) = &d.geometry {
        c.set(
            ConstraintKind::CasterInside,
            geo.caster_inside(&d.caster, &d.betas),
        );
        c.set(
            ConstraintKind::CasterClearance,
            geo.caster_clearance(&d.caster, &d.betas),
        );
    }
    let cap = if with_capability || goal.needs_capability(d) {
        d.sizing.as_ref().and_then(|spec| {
            let tr = capability::Transmission::from_sizing(spec)?;
            let rest = assess::rest_of(&inertia, spec.g);
            Some(assess::of_model(
                &d.caster,
                &d.betas,
                &d.objective,
                &inertia,
                &tr,
                &rest,
                spec.steer.friction_coefficient,
                &mut s.capability,
            ))
        })
    } else {
        None
    };
    assess::constraints_into(&mut c, &d.limits, cap.as_ref(), kv.kappa_max);
    let mut v: Minimised = cap
        .as_ref()
        .and_then(|_| assess::objective_of(&d.objective, &s.capability))
        .map_or(kv.into(), Minimised::from);
    for (e, kind) in [
        (&goal.epsilon, ConstraintKind::ParetoEpsilon),
        (&goal.tie, ConstraintKind::TieBreak),
    ] {
        let Some(e) = e else { continue };
        let b = match e.objective {
            SecondObjective::MotorTorque => sz.as_ref().map_or(f64::NAN, motor_torque_ratio),
            SecondObjective::Metric(metric) if metric == d.objective.metric => v.value,
            SecondObjective::Metric(metric) => second_metric(d, metric, s, &inertia, kv.objective),
        };
        let g = if b.is_nan() {
            f64::NAN
        } else {
            b / e.epsilon - 1.0
        };
        c.set(kind, Some(g));
    }
    if goal.minimise_motor_torque {
        v.value = sz.as_ref().map_or(f64::NAN, motor_torque_ratio);
    }
    Assessed {
        kappa: kv,
        objective: v,
        sizing: sz,
        stability_margin: margin,
        capability: cap,
        constraints: c,
        deciding: None,
    }
}

/// [`assess`] of `d` as it is, capability included, in a scratch space of
/// its own (allocated): for a single design.
#[must_use]
pub fn assess_once(d: &Design) -> Assessed {
    assess(
        d,
        &Goal::default(),
        true,
        &mut Scratch::new(d.objective.samples),
    )
}

/// `motor_torque` of SPEC 9: the larger of the two motors' required peak
/// torque over its peak rating (NaN when a motor has no rating).
#[must_use]
pub fn motor_torque_ratio(sz: &Sizing) -> f64 {
    let one = |m: &sizing::MotorSizing| {
        m.rating
            .as_ref()
            .map_or(f64::NAN, |r| m.motor_peak_torque / r.peak())
    };
    one(&sz.drive).max(one(&sz.steer))
}

/// The value of a second metric (the epsilon-constraint's) of `d`,
/// weighted as the file's objective; `kappa_objective` is the objective
/// metric's kappa value (reused when the metric is a kappa one of the same
/// kind). Overwrites the `kappa_k` in `s` for another condition number.
fn second_metric(
    d: &Design,
    metric: Metric,
    s: &mut Scratch,
    inertia: &InertiaModel,
    kappa_objective: f64,
) -> f64 {
    let cfg = objective::ObjectiveConfig {
        metric,
        ..d.objective
    };
    if metric.is_acceleration() {
        // The capability is in `s.capability` (needs_capability said so).
        return assess::objective_of(&cfg, &s.capability).map_or(f64::NAN, |v| v.objective);
    }
    let same_kappa = d.objective.metric.is_acceleration() && metric == Metric::TRANSLATIONAL;
    if same_kappa {
        return kappa_objective;
    }
    objective::evaluate_model(&d.caster, &d.betas, &cfg, inertia, &mut s.kappa).objective
}

/// Evaluates a design completely: everything `isocaster evaluate` reports
/// (the hot-path objective alone is [`objective::evaluate`]). With load
/// cases (SPEC 11.4) every case is evaluated whole into `cases`; the
/// top-level metrics, sizing and margin are the case of the largest
/// objective's, each constraint the largest over the cases with its `case`,
/// each acceleration value its worst.
#[must_use]
pub fn evaluate_design(d: &Design) -> Evaluation {
    if d.model.cases().is_empty() {
        return evaluate_one(d);
    }
    let a = assess_once(d);
    let deciding = a.deciding.expect("load cases");
    let evals: Vec<(String, Evaluation)> = d
        .case_designs()
        .into_iter()
        .map(|(name, cd)| (name, evaluate_one(&cd)))
        .collect();
    let mut top = evals[deciding.objective].1.clone();
    top.constraints = a.constraints.report();
    for r in &mut top.constraints {
        if let Some(k) = ConstraintKind::from_name(&r.name) {
            r.case = Some(
                d.model.cases()[deciding.constraints[k.index()]]
                    .name
                    .clone(),
            );
        }
    }
    top.tightest_constraint = a.constraints.worst().map(|(k, _)| k.name().to_string());
    top.feasible = a.feasible();
    top.acceleration = a.capability.as_ref().map(AccelerationReport::of);
    top.cases = Some(
        evals
            .into_iter()
            .map(|(name, e)| CaseReport {
                name,
                metrics: e.metrics,
                acceleration: e.acceleration,
                sizing: e.sizing,
                constraints: e.constraints,
                feasible: e.feasible,
            })
            .collect(),
    );
    top
}

/// [`evaluate_design`] of a design without load cases.
fn evaluate_one(d: &Design) -> Evaluation {
    let mut s = Scratch::new(d.objective.samples);
    let a = assess(d, &Goal::default(), true, &mut s);
    // The kappa fields are the condition number's whatever the metric.
    let (v, minimised) = (a.kappa, a.objective);
    let ws = &s.kappa;
    let samples: Vec<Sample> = ws
        .kappas()
        .iter()
        .enumerate()
        .map(|(k, &kappa)| Sample {
            angle_rad: d.objective.angle(k),
            kappa,
        })
        .collect();
    let kappa_min = ws.kappas().iter().cloned().fold(f64::INFINITY, f64::min);
    let worst = d.objective.angle(minimised.worst_sample);
    let phis: Vec<f64> = d
        .betas
        .iter()
        .map(|&b| d.objective.steering_angle(worst, b))
        .collect();
    let model = d.inertia_model();
    let lambda_w_aug = match &model {
        InertiaModel::Thesis => opspace::lambda_w_aug(&d.caster, &phis),
        // The physical model: the yaw entry of Lambda_aug at the worst sample.
        InertiaModel::Physical { .. } => {
            objective::lambda_aug_model(&d.caster, &d.betas, &d.objective, &model, worst)[(2, 2)]
        }
    };
    let c = &a.constraints;
    Evaluation {
        name: d.name.clone(),
        model: d.model.kind(),
        physical: d.model.physical().map(|pm| PhysicalReport::of(d, pm)),
        wheels: WheelsReport {
            count: d.wheel_count(),
            angles_deg: d.angles_deg(),
        },
        design: d.caster,
        metrics: Metrics {
            metric: d.objective.metric,
            steering: d.objective.steering,
            kappa_max: v.kappa_max,
            kappa_mean: v.kappa_mean,
            kappa_min,
            objective: minimised.value,
            worst_angle_deg: worst.to_degrees(),
            constant: v.kappa_max - kappa_min <= CONSTANT_SPREAD * v.kappa_max.abs(),
            lambda_w_aug,
            samples,
        },
        sizing: a.sizing,
        stability_margin: a.stability_margin,
        footprint: d
            .geometry
            .as_ref()
            .map(|g| FootprintReport::of(g, &d.caster, &d.betas)),
        acceleration: a.capability.as_ref().map(AccelerationReport::of),
        constraints: c.report(),
        tightest_constraint: c.worst().map(|(k, _)| k.name().to_string()),
        feasible: a.feasible(),
        cases: None,
        lambda_aug: None,
    }
}

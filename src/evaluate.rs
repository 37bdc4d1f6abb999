//! The full evaluation of one design: metrics (SPEC 2), sizing (SPEC 3),
//! stability (SPEC 4) and constraints, as `isocaster evaluate` shows it.

use serde::Serialize;

use crate::capability::{self, assess, assess::DesignCapability};
use crate::design::Design;
use crate::design::{ModelKind, PhysicalModel};
use crate::model::CasterParams;
use crate::objective::{self, InertiaModel, Metric, ObjectiveValue, Steering, Workspace};
use crate::opspace;
use crate::physical::{Equivalent, Physical};

fn is_thesis(m: &ModelKind) -> bool {
    *m == ModelKind::Thesis
}
use crate::sizing::{self, ConstraintReport, Constraints, Sizing};
use crate::stability;

/// A constraint counts as satisfied when `g <= FEASIBILITY_TOL`.
pub const FEASIBILITY_TOL: f64 = 1e-9;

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
    /// Sample angle of the worst condition number [deg].
    pub worst_angle_deg: f64,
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
        Metric::Translational | Metric::Full => "",
        Metric::LinearAcceleration => "s^2/m",
        Metric::AngularAcceleration => "s^2/rad",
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
        for share in pm.data.body_shares(&pm.spec, p, &d.motor_rotors()) {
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
        }
    }
}

/// The capability of design `d` (SPEC 8) when both motors have a rating,
/// per-sample values in `ws`.
#[must_use]
pub fn capability_of(d: &Design, ws: &mut capability::Workspace) -> Option<DesignCapability> {
    let s = d.sizing.as_ref()?;
    let tr = capability::Transmission::from_sizing(s)?;
    let model = d.inertia_model();
    let rest = assess::rest_of(&model, s.g);
    Some(assess::of_model(
        &d.caster,
        &d.betas,
        &d.objective,
        &model,
        &tr,
        &rest,
        s.steer.friction_coefficient,
        ws,
    ))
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
    /// The acceleration capability (SPEC 8), when both motors have a rating.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub acceleration: Option<AccelerationReport>,
    pub constraints: Vec<ConstraintReport>,
    /// The constraint with the largest `g`, when there is any.
    pub tightest_constraint: Option<String>,
    pub feasible: bool,
}

/// The motor sizing, stability margin and the constraints they give of one
/// design: what the optimiser adds to every objective evaluation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SizingAndConstraints {
    /// The motor sizing (SPEC 3), when there is a sizing block.
    pub sizing: Option<Sizing>,
    /// The support-polygon stability margin (SPEC 4) [m].
    pub stability_margin: f64,
    /// The sizing and stability constraints `g` (no capability ones).
    pub constraints: Constraints,
}

/// The sizing, stability margin and constraints of the design with
/// `caster` and `betas`: cheap, allocation free.
#[must_use]
pub fn sizing_and_constraints(
    caster: &CasterParams,
    betas: &[f64],
    sizing_spec: Option<&sizing::SizingSpec>,
    margin_min: Option<f64>,
    physical: Option<&Physical>,
) -> SizingAndConstraints {
    let sz = sizing_spec.map(|s| sizing::size_model(caster, betas.len(), s, physical));
    let margin = stability::stability_margin(caster, betas);
    let c = sizing::constraints(sz.as_ref(), margin, margin_min);
    SizingAndConstraints {
        sizing: sz,
        stability_margin: margin,
        constraints: c,
    }
}

/// [`sizing_and_constraints`] of design `d` as it is.
#[must_use]
pub fn design_constraints(d: &Design) -> SizingAndConstraints {
    sizing_and_constraints(
        &d.caster,
        &d.betas,
        d.sizing.as_ref(),
        d.margin_min,
        d.physical.as_ref().map(|p| &p.data),
    )
}

/// Evaluates a design completely: everything `isocaster evaluate` reports
/// (the hot-path objective alone is [`objective::evaluate`]).
#[must_use]
pub fn evaluate_design(d: &Design) -> Evaluation {
    let mut ws = Workspace::new(d.objective.samples);
    let model = d.inertia_model();
    let kv: ObjectiveValue =
        objective::evaluate_model(&d.caster, &d.betas, &d.objective, &model, &mut ws);
    let mut cws = capability::Workspace::new(d.objective.samples);
    let cap = capability_of(d, &mut cws);
    // The acceleration metrics' objective (SPEC 8); kappa stays reported.
    let v = match cap
        .as_ref()
        .and_then(|_| assess::objective_of(&d.objective, &cws))
    {
        Some(a) => ObjectiveValue {
            kappa_max: kv.kappa_max,
            kappa_mean: kv.kappa_mean,
            objective: a.objective,
            worst_sample: a.worst_sample,
        },
        None => kv,
    };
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
    let worst = d.objective.angle(v.worst_sample);
    let phis: Vec<f64> = d
        .betas
        .iter()
        .map(|&b| d.objective.steering_angle(worst, b))
        .collect();
    let lambda_w_aug = match &model {
        InertiaModel::Thesis => opspace::lambda_w_aug(&d.caster, &phis),
        // The physical model: the yaw entry of Lambda_aug at the worst sample.
        InertiaModel::Physical { .. } => {
            objective::lambda_aug_model(&d.caster, &d.betas, &d.objective, &model, worst)[(2, 2)]
        }
    };
    let SizingAndConstraints {
        sizing: sz,
        stability_margin: margin,
        constraints: mut c,
    } = design_constraints(d);
    assess::constraints_into(&mut c, &d.limits, cap.as_ref(), kv.kappa_max);
    Evaluation {
        name: d.name.clone(),
        model: d.model(),
        physical: d.physical.as_ref().map(|pm| PhysicalReport::of(d, pm)),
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
            objective: v.objective,
            worst_angle_deg: worst.to_degrees(),
            lambda_w_aug,
            samples,
        },
        sizing: sz,
        stability_margin: margin,
        acceleration: cap.as_ref().map(AccelerationReport::of),
        constraints: c.report(FEASIBILITY_TOL),
        tightest_constraint: c.worst().map(|(k, _)| k.name().to_string()),
        // A design whose objective is not a finite number is never feasible.
        feasible: c.is_feasible(FEASIBILITY_TOL) && v.objective.is_finite(),
    }
}

//! The full evaluation of one design: metrics (SPEC 2), sizing (SPEC 3),
//! stability (SPEC 4) and constraints, as `isocaster evaluate` shows it.

use serde::Serialize;

use crate::model::{CasterParams, Design};
use crate::objective::{self, Metric, ObjectiveValue, Steering, Workspace};
use crate::opspace;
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
    /// `Lambda_w,aug` (thesis 4.20) [kg m^2].
    pub lambda_w_aug: f64,
    pub samples: Vec<Sample>,
}

/// Wheel count and placement.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WheelsReport {
    pub count: usize,
    pub angles_deg: Vec<f64>,
}

/// Everything `evaluate` reports about a design.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Evaluation {
    pub name: String,
    pub wheels: WheelsReport,
    pub design: CasterParams,
    pub metrics: Metrics,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sizing: Option<Sizing>,
    pub stability_margin: f64,
    pub constraints: Vec<ConstraintReport>,
    /// The constraint with the largest `g`, when there is any.
    pub tightest_constraint: Option<String>,
    pub feasible: bool,
}

/// The sizing and constraints of a design: cheap, allocation free.
#[must_use]
pub fn constraints_of(
    caster: &CasterParams,
    betas: &[f64],
    sizing_spec: Option<&sizing::SizingSpec>,
    margin_min: Option<f64>,
) -> (Option<Sizing>, f64, Constraints) {
    let sz = sizing_spec.map(|s| sizing::size(caster, betas.len(), s));
    let margin = stability::stability_margin(caster, betas);
    let c = sizing::constraints(sz.as_ref(), margin, margin_min);
    (sz, margin, c)
}

/// Evaluates a design completely.
#[must_use]
pub fn evaluate(d: &Design) -> Evaluation {
    let mut ws = Workspace::new(d.objective.samples);
    let v: ObjectiveValue = objective::evaluate(&d.caster, &d.betas, &d.objective, &mut ws);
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
    let lambda_w_aug = opspace::lambda_w_aug(&d.caster, &phis);
    let (sz, margin, c) = constraints_of(&d.caster, &d.betas, d.sizing.as_ref(), d.margin_min);
    Evaluation {
        name: d.name.clone(),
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
        constraints: c.report(FEASIBILITY_TOL),
        tightest_constraint: c.worst().map(|(k, _)| k.name().to_string()),
        feasible: c.is_feasible(FEASIBILITY_TOL),
    }
}

//! Candidate designs side by side (`isocaster compare`): evaluated, ranked
//! feasible first and then by objective, with differences from the best.

use serde::Serialize;

use crate::evaluate::Evaluation;
use crate::objective::Metric;

/// One candidate in a comparison.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Candidate {
    /// 1 for the best.
    pub rank: usize,
    pub file: String,
    pub name: String,
    /// `thesis` or `physical` (SPEC 7).
    pub model: String,
    /// The objective's metric (`translational`, `full`, `linear_acceleration`,
    /// `angular_acceleration`): objectives of different metrics are not
    /// comparable.
    pub metric: Metric,
    pub wheels: usize,
    pub angles_deg: Vec<f64>,
    pub b: f64,
    pub r: f64,
    pub h: f64,
    pub t: f64,
    pub w: f64,
    pub m1: f64,
    pub m2: f64,
    pub m3: f64,
    pub kappa_max: f64,
    pub kappa_mean: f64,
    pub objective: f64,
    /// `objective - best objective`; `None` when the best has another metric.
    pub objective_delta: Option<f64>,
    /// `100 (objective / best - 1)`; `None` when the best has another metric.
    pub objective_delta_pct: Option<f64>,
    pub drive_motor_torque: Option<f64>,
    pub drive_motor_peak_torque: Option<f64>,
    pub drive_motor_speed_rpm: Option<f64>,
    pub drive_motor_power: Option<f64>,
    pub steer_motor_torque: Option<f64>,
    pub steer_motor_peak_torque: Option<f64>,
    pub steer_motor_speed_rpm: Option<f64>,
    pub steer_motor_power: Option<f64>,
    pub stability_margin: f64,
    pub tightest_constraint: Option<String>,
    pub tightest_value: Option<f64>,
    pub feasible: bool,
}

/// Ranks evaluated candidates ([`crate::constraint::feasible_first`]: feasible
/// ones by objective, infeasible ones by total violation); ties keep the
/// order given.
#[must_use]
pub fn rank(items: Vec<(String, Evaluation)>) -> Vec<Candidate> {
    let mut order: Vec<usize> = (0..items.len()).collect();
    order.sort_by(|&i, &j| {
        let (a, b) = (&items[i].1, &items[j].1);
        crate::constraint::feasible_first(rank_key(a), rank_key(b)).then(i.cmp(&j))
    });
    let best = order
        .first()
        .map(|&i| (items[i].1.metrics.objective, items[i].1.metrics.metric));
    let delta = |e: &Evaluation| {
        best.filter(|&(_, m)| m == e.metrics.metric).map(|(b, _)| {
            (
                e.metrics.objective - b,
                100.0 * (e.metrics.objective / b - 1.0),
            )
        })
    };
    order
        .iter()
        .enumerate()
        .map(|(k, &i)| {
            let (file, e) = &items[i];
            let d = &e.design;
            let sz = e.sizing.as_ref();
            let tight = e.tightest_constraint.clone();
            let tight_v = tight
                .as_ref()
                .and_then(|n| e.constraints.iter().find(|c| &c.name == n))
                .map(|c| c.value);
            let d_best = delta(e);
            Candidate {
                rank: k + 1,
                file: file.clone(),
                name: e.name.clone(),
                model: e.model.as_str().to_string(),
                metric: e.metrics.metric,
                wheels: e.wheels.count,
                angles_deg: e.wheels.angles_deg.clone(),
                b: d.b,
                r: d.r,
                h: d.h,
                t: d.t,
                w: d.w,
                m1: d.m1,
                m2: d.m2,
                m3: d.m3,
                kappa_max: e.metrics.kappa_max,
                kappa_mean: e.metrics.kappa_mean,
                objective: e.metrics.objective,
                objective_delta: d_best.map(|d| d.0),
                objective_delta_pct: d_best.map(|d| d.1),
                drive_motor_torque: sz.map(|s| s.drive.motor_torque),
                drive_motor_peak_torque: sz.map(|s| s.drive.motor_peak_torque),
                drive_motor_speed_rpm: sz.map(|s| s.drive.motor_speed_rpm),
                drive_motor_power: sz.map(|s| s.drive.motor_power),
                steer_motor_torque: sz.map(|s| s.steer.motor_torque),
                steer_motor_peak_torque: sz.map(|s| s.steer.motor_peak_torque),
                steer_motor_speed_rpm: sz.map(|s| s.steer.motor_speed_rpm),
                steer_motor_power: sz.map(|s| s.steer.motor_power),
                stability_margin: e.stability_margin,
                tightest_constraint: tight,
                tightest_value: tight_v,
                feasible: e.feasible,
            }
        })
        .collect()
}

/// `(feasible, objective, violation)` of an evaluation, the key of
/// [`crate::constraint::feasible_first`].
fn rank_key(e: &Evaluation) -> (bool, f64, f64) {
    let violation = e
        .constraints
        .iter()
        .map(|c| crate::constraint::violation(c.value))
        .sum();
    (e.feasible, e.metrics.objective, violation)
}

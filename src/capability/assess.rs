//! The capability of a design as the tool uses it (SPEC 8): the values for
//! either model, the capability constraints and the acceleration objectives.
//!
//! [`of_model`] picks the model's `Lambda_aug` (the thesis's fast series, or
//! the physical model's, which claims [`ModelSymmetry::Rotation`] only when
//! its chassis centre of mass is at the base centre) and adds the tip-over
//! limit when the centre-of-mass height is known. [`SampledLimits`] holds the
//! capability constraints of a design; [`constraints_into`] writes their `g`
//! values, [`objective_of`] the acceleration metrics' objective.

use super::Transmission;
use super::design::{
    self, CapabilityValue, CapabilityWorkspace, Extreme, ModelSymmetry, SamplingPlan,
};
use super::rest::{self, AtRest};
use super::tipping::Tipping;
use crate::constraint::{ConstraintKind, Constraints};
use crate::model::CasterParams;
use crate::objective::{AccelerationMetric, InertiaModel, Metric, ObjectiveConfig};
use crate::physical;

/// The limits a design's per-sample values are held to: the capability
/// constraints (`constraints` block, SPEC 8, 11.3) and the
/// condition-number limit `constraints.kappa_max`, each checked against
/// its worst sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SampledLimits {
    /// `constraints.acceleration_min` [m/s^2]: `acceleration` and `tip_over`.
    pub acceleration_min: Option<f64>,
    /// `constraints.angular_acceleration_min` [rad/s^2].
    pub angular_acceleration_min: Option<f64>,
    /// `constraints.kappa_max`: `g = kappa_max / limit - 1`.
    pub kappa_max: Option<f64>,
    /// `constraints.motors_cannot_tip`: `motors_tip`, `g = tip_ratio - 1` (SPEC 11.3).
    pub motors_cannot_tip: bool,
    /// `constraints.motors_cannot_slip`: `motors_slip`, `g = slip_ratio - 1` (SPEC 11.3).
    pub motors_cannot_slip: bool,
}

impl SampledLimits {
    /// Whether a constraint needs the capability at every sample.
    #[must_use]
    pub fn need_capability(&self) -> bool {
        self.acceleration_min.is_some()
            || self.angular_acceleration_min.is_some()
            || self.motors_cannot_tip
            || self.motors_cannot_slip
    }
}

/// The capability of one design: the values of [`design::evaluate_with`]
/// with SPEC 11.3's (`linear_max`; with a known centre-of-mass height
/// `tip_over` and `tip_ratio`) and `slip_ratio`, `safe`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesignCapability {
    pub value: CapabilityValue,
    /// `acceleration.tip_over` [m/s^2] and its sample.
    pub tip_over: Option<Extreme>,
    /// `acceleration.slip_ratio = linear_max / (mu g)` (SPEC 11.3), its sample
    /// that of `linear_max`.
    pub slip_ratio: Extreme,
    /// `acceleration.safe = min(linear_min, tip_over, mu g)` [m/s^2] (SPEC 11.3).
    pub safe: f64,
}

impl DesignCapability {
    /// Each value's worst of the two (SPEC 11.4's top level over load
    /// cases): the smallest `linear_min`, `angular_min`, `linear_along`,
    /// `tip_over`, `safe`; the largest `linear_max`, `tip_ratio`,
    /// `slip_ratio`. A NaN is the worst.
    #[must_use]
    pub fn worst(&self, o: &DesignCapability) -> DesignCapability {
        fn lo(a: Extreme, b: Extreme) -> Extreme {
            if a.value.is_nan() || (!b.value.is_nan() && a.value <= b.value) {
                a
            } else {
                b
            }
        }
        fn hi(a: Extreme, b: Extreme) -> Extreme {
            if a.value.is_nan() || (!b.value.is_nan() && a.value >= b.value) {
                a
            } else {
                b
            }
        }
        let both =
            |x: Option<Extreme>, y: Option<Extreme>, f: fn(Extreme, Extreme) -> Extreme| match (
                x, y,
            ) {
                (Some(a), Some(b)) => Some(f(a, b)),
                (a, b) => a.or(b),
            };
        let (a, b) = (&self.value, &o.value);
        let value = CapabilityValue {
            linear_min: lo(a.linear_min, b.linear_min),
            angular_min: lo(a.angular_min, b.angular_min),
            linear_along: both(a.linear_along, b.linear_along, lo),
            linear_max: both(a.linear_max, b.linear_max, hi),
            tip_over: both(a.tip_over, b.tip_over, lo),
            tip_ratio: both(a.tip_ratio, b.tip_ratio, hi),
        };
        DesignCapability {
            value,
            tip_over: value.tip_over,
            slip_ratio: hi(self.slip_ratio, o.slip_ratio),
            safe: if self.safe.is_nan() || o.safe.is_nan() {
                f64::NAN
            } else {
                self.safe.min(o.safe)
            },
        }
    }
}

/// What tipping needs of a model (SPEC 8): the physical model's chassis
/// centre of mass and `com_height`, with gravity `g`; `None` for the
/// thesis's model, which has no centre-of-mass height.
#[must_use]
pub fn tipping_of(model: &InertiaModel, g: f64) -> Option<Tipping> {
    let r = rest_of(model, g);
    r.com_height.map(|z| Tipping {
        com: r.com,
        com_height: z,
        g,
    })
}

/// What SPEC 11.3 needs of a model: the centre of mass (the physical
/// chassis's with its payload, the base centre in the thesis's), its height
/// when known, and gravity `g`.
#[must_use]
pub fn rest_of(model: &InertiaModel, g: f64) -> AtRest {
    match model {
        InertiaModel::Thesis => AtRest {
            com: [0.0, 0.0],
            com_height: None,
            g,
        },
        InertiaModel::Physical { physical, .. } => AtRest {
            com: physical.com,
            com_height: physical.com_height,
            g,
        },
    }
}

/// The capability of the base of modules `p` at `betas` in `model` over the
/// samples of `cfg` (SPEC 8 and 11.3), per-sample values left in `ws`; `mu`
/// is the tyre-floor friction coefficient (`sizing.steer.friction_coefficient`).
///
/// # Panics
/// If `ws` was built for another `K`.
#[allow(clippy::too_many_arguments)]
pub fn of_model(
    p: &CasterParams,
    betas: &[f64],
    cfg: &ObjectiveConfig,
    model: &InertiaModel,
    tr: &Transmission,
    rest: &AtRest,
    mu: f64,
    ws: &mut CapabilityWorkspace,
) -> DesignCapability {
    let plan = SamplingPlan::of(cfg);
    let value = match model {
        InertiaModel::Thesis => design::evaluate_thesis(p, betas, &plan, tr, Some(rest), ws),
        InertiaModel::Physical {
            physical: phys,
            motors,
        } => {
            let symmetry = if phys.com == [0.0, 0.0] {
                ModelSymmetry::Rotation
            } else {
                ModelSymmetry::None
            };
            design::evaluate_with(p, betas, &plan, tr, symmetry, Some(rest), ws, |phis| {
                physical::lambda_aug(p, phys, motors, betas, phis)
            })
        }
    };
    let linear_max = value.linear_max.unwrap_or(Extreme {
        value: f64::NAN,
        sample: 0,
    });
    DesignCapability {
        value,
        tip_over: value.tip_over,
        slip_ratio: Extreme {
            value: rest::slip_ratio(linear_max.value, mu, rest.g),
            sample: linear_max.sample,
        },
        safe: rest::safe(
            value.linear_min.value,
            value.tip_over.map(|t| t.value),
            mu,
            rest.g,
        ),
    }
}

/// The section of the zonotope at `theta_ddot = 0` at sample `k` in `model`
/// ([`design::section_at`]) [m/s^2].
#[must_use]
pub fn section_of_model(
    p: &CasterParams,
    betas: &[f64],
    cfg: &ObjectiveConfig,
    model: &InertiaModel,
    tr: &Transmission,
    k: usize,
) -> Vec<[f64; 2]> {
    let plan = SamplingPlan::of(cfg);
    match model {
        InertiaModel::Thesis => design::section_at(p, betas, &plan, tr, k, |phis| {
            design::thesis_lambda_aug(p, betas, phis)
        }),
        InertiaModel::Physical {
            physical: phys,
            motors,
        } => design::section_at(p, betas, &plan, tr, k, |phis| {
            physical::lambda_aug(p, phys, motors, betas, phis)
        }),
    }
}

/// `a / b - 1`, the form of SPEC 3's constraints for a lower bound `a` on a
/// value `b` (infinite when `b <= 0`; NaN stays NaN).
#[inline]
fn lower_bound_g(min: f64, value: f64) -> f64 {
    if value.is_nan() {
        f64::NAN
    } else if value <= 0.0 {
        f64::INFINITY
    } else {
        min / value - 1.0
    }
}

/// Writes the capability constraints of `limits` into `c` (SPEC 8):
/// `acceleration` (`acceleration_min / linear_min - 1`), `tip_over`
/// (`acceleration_min / tip_over - 1`, when tipping is known) and
/// `angular_acceleration`, `motors_tip` (`tip_ratio - 1`) and `motors_slip`
/// (`slip_ratio - 1`, SPEC 11.3); `cap` is `None` when the design has no
/// transmission (then they are not set). Also `kappa_max` from the
/// objective's worst condition number `kappa_max`.
pub fn constraints_into(
    c: &mut Constraints,
    limits: &SampledLimits,
    cap: Option<&DesignCapability>,
    kappa_max: f64,
) {
    if let Some(cap) = cap {
        if let Some(amin) = limits.acceleration_min {
            c.set(
                ConstraintKind::Acceleration,
                Some(lower_bound_g(amin, cap.value.linear_min.value)),
            );
            if let Some(t) = &cap.tip_over {
                c.set(ConstraintKind::TipOver, Some(lower_bound_g(amin, t.value)));
            }
        }
        if let Some(wmin) = limits.angular_acceleration_min {
            c.set(
                ConstraintKind::AngularAcceleration,
                Some(lower_bound_g(wmin, cap.value.angular_min.value)),
            );
        }
    }
    if let Some(cap) = cap {
        if limits.motors_cannot_tip {
            let g = cap.value.tip_ratio.map_or(f64::NAN, |t| t.value - 1.0);
            c.set(ConstraintKind::MotorsTip, Some(g));
        }
        if limits.motors_cannot_slip {
            c.set(ConstraintKind::MotorsSlip, Some(cap.slip_ratio.value - 1.0));
        }
    }
    if let Some(kmax) = limits.kappa_max {
        let g = if kappa_max.is_nan() {
            f64::NAN
        } else {
            kappa_max / kmax - 1.0
        };
        c.set(ConstraintKind::KappaMax, Some(g));
    }
}

/// The objective of an acceleration metric (SPEC 8) and what it is made of.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AccelerationObjective {
    /// `max_k 1 / a_k` [s^2/m or s^2/rad] (infinite where `a_k` is not
    /// positive).
    pub inverse_max: f64,
    /// `mean_k 1 / a_k`.
    pub inverse_mean: f64,
    /// `w_max inverse_max + w_mean inverse_mean`.
    pub objective: f64,
    /// The sample of `inverse_max`: the worst.
    pub worst_sample: usize,
}

/// The objective of an acceleration metric (SPEC 8): per-sample value
/// `1 / linear_min` [s^2/m] or `1 / angular_min` [s^2/rad] from the last
/// capability evaluation in `ws`, weighted as `kappa` is
/// (`w_max max + w_mean mean`); the maximum's sample is the worst.
/// `None` for a condition-number metric. Allocation free.
#[must_use]
pub fn objective_of(
    cfg: &ObjectiveConfig,
    ws: &CapabilityWorkspace,
) -> Option<AccelerationObjective> {
    let values = match cfg.metric {
        Metric::Acceleration(AccelerationMetric::Linear) => ws.linear_min(),
        Metric::Acceleration(AccelerationMetric::Angular) => ws.angular_min(),
        Metric::Condition(_) => return None,
    };
    // Not positive (NaN included): infinite.
    let (max, mean, worst) = crate::objective::max_mean_worst(
        values
            .iter()
            .map(|&a| if a > 0.0 { 1.0 / a } else { f64::INFINITY }),
    );
    Some(AccelerationObjective {
        inverse_max: max,
        inverse_mean: mean,
        objective: cfg.w_max * max + cfg.w_mean * mean,
        worst_sample: worst,
    })
}

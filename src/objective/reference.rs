//! Textbook references of the objective for tests: `kappa` at one sample
//! and `Lambda_aug` of a design formed directly, sharing no fast path.

#[allow(clippy::wildcard_imports)]
use super::*;

/// Reference value of `kappa_k` for the sample angle `a`, from the textbook
/// formulas of [`crate::opspace`] (no tables, no shortcuts). Slow; for tests
/// and for single look-ups.
#[must_use]
pub fn kappa_reference(p: &CasterParams, betas: &[f64], cfg: &ObjectiveConfig, a: f64) -> f64 {
    kappa_reference_model(p, betas, cfg, &InertiaModel::Thesis, a)
}

/// `Lambda_aug` in {B} at the sample angle `a` in either model, from the
/// textbook formulas (thesis: [`opspace::lambda_aug`]; physical:
/// [`physical::lambda_aug`]).
#[must_use]
pub fn lambda_aug_model(
    p: &CasterParams,
    betas: &[f64],
    cfg: &ObjectiveConfig,
    model: &InertiaModel,
    a: f64,
) -> nalgebra::Matrix3<f64> {
    let phis: Vec<f64> = betas.iter().map(|&b| cfg.steering_angle(a, b)).collect();
    lambda_aug_at(p, betas, model, &phis)
}

/// `Lambda_aug` in {B} at steering angles `phis` (one per wheel) in either
/// model, from the textbook formulas.
#[must_use]
pub fn lambda_aug_at(
    p: &CasterParams,
    betas: &[f64],
    model: &InertiaModel,
    phis: &[f64],
) -> nalgebra::Matrix3<f64> {
    match model {
        InertiaModel::Thesis => opspace::lambda_aug(p, betas, phis),
        InertiaModel::Physical { physical, motors } => {
            physical::lambda_aug(p, physical, motors, betas, phis)
        }
    }
}

/// Reference value of `kappa_k` in either model (SPEC 2, SPEC 7).
#[must_use]
pub fn kappa_reference_model(
    p: &CasterParams,
    betas: &[f64],
    cfg: &ObjectiveConfig,
    model: &InertiaModel,
    a: f64,
) -> f64 {
    if let InertiaModel::Physical { .. } = model {
        let l = Sym3::from_matrix(&lambda_aug_model(p, betas, cfg, model, a));
        return match cfg.metric.condition() {
            ConditionMetric::Translational => Sym2 {
                xx: l.xx,
                xy: l.xy,
                yy: l.yy,
            }
            .kappa(),
            ConditionMetric::Full => l.scaled(cfg.characteristic_length.unwrap_or(p.h)).kappa(),
        };
    }
    let phis: Vec<f64> = betas.iter().map(|&b| cfg.steering_angle(a, b)).collect();
    match cfg.metric.condition() {
        ConditionMetric::Translational => {
            Sym2::from_matrix(&opspace::lambda_v_aug(p, betas, &phis)).kappa()
        }
        ConditionMetric::Full => Sym3::from_matrix(&opspace::lambda_aug(p, betas, &phis))
            .scaled(cfg.characteristic_length.unwrap_or(p.h))
            .kappa(),
    }
}

//! The fast path's error bound and the double-double refinement of the
//! samples it cannot vouch for (the objective's accuracy promise,
//! [`TOLERANCE`]).

#[allow(clippy::wildcard_imports)]
use super::*;

/// Bounds on the entries of `E_J^-1` (3.10) column by column: the `x` and
/// `y` columns' `max(1 / b, 1 / r)` [1/m] and the `z` column's
/// `max((b + h) / b, h / r)` (no unit). The `full` metric scales the `z`
/// row and column of `Lambda` by `1 / L`, so its cancellation term is
/// `|A| (k_xy + k_z / L)^2`: with one bound for all columns, a small
/// offset's `1 / b` would stand for the `z` column too.
pub(super) fn inverse_jacobian_column_bounds(p: &CasterParams) -> (f64, f64) {
    let xy = (1.0 / p.b).max(1.0 / p.r);
    let z = ((p.b + p.h) / p.b).max(p.h / p.r);
    (xy, z)
}

/// Flags the samples of `ws` that the fast path cannot vouch for, given
/// the absolute error bound `delta` of its matrices: a smallest eigenvalue
/// not above `2 delta / TOLERANCE` (then `kappa` may be off by more than
/// `TOLERANCE` relative), NaN, or a non-finite `kappa`. Whether any was.
pub(super) fn flag_unvouched(ws: &mut Workspace, delta: f64) -> bool {
    ws.error_bound = delta;
    let threshold = 2.0 * delta / TOLERANCE;
    let mut flagged = false;
    for q in 0..ws.angles.samples {
        let f = ws.lo[q].is_nan() || ws.lo[q] <= threshold || !ws.kappa[q].is_finite();
        ws.flag[q] = f;
        flagged |= f;
    }
    flagged
}

/// Relative accuracy that every `kappa_k` is computed to (the fast path's
/// error bound is held 10 times below the promised 1e-9).
pub const TOLERANCE: f64 = 1e-10;

/// Rounding error of the fast path's per-wheel matrices, in units of the
/// bound on their entries (`f64::EPSILON` times a safety factor of 2). Over
/// 3000 random designs across the domain the fast path's worst error at a
/// factor of 1 was 8.7e-12 relative (below `TOLERANCE`); the bound first
/// failed at a factor of 1e-3: a margin of about 1000
/// (`fast_path_agrees_with_double_double_across_the_domain`).
pub(super) const ROUNDING: f64 = 2.0 * f64::EPSILON;

/// The physical model's series ([`crate::physical::PhysicalSeries`]) carry
/// more rounding than the thesis's closed forms: each coefficient is an
/// 8-point DFT (weights up to 1/4) of entries bounded by the coefficients'
/// magnitude sum, and an entry sums five terms; 16 bounds both.
pub(super) const PHYSICAL_SERIES_ROUNDING: f64 = 16.0;

/// Recomputes in double-double ([`crate::exact`]) every sample that the
/// fast path flagged: those whose smallest eigenvalue is not above the
/// threshold that the error bound sets, or that came out non-finite. The
/// steering angles (as sines and cosines) are those of the fast path.
pub(super) fn refine(p: &CasterParams, cfg: &ObjectiveConfig, ws: &mut Workspace) {
    use crate::exact::ModuleConstantsDd;
    let module = ModuleConstantsDd::new(p);
    let l = cfg.characteristic_length.unwrap_or(p.h);
    refine_samples(cfg, ws, l, None, |s, c| module.lambda_e(s, c));
}

/// [`refine`] for the physical model (issue 18 item 7): `Lambda_aug =
/// Lambda_chassis + sum_i R_i Lambda^E_i R_i^T` in double-double, with
/// `A_phys` formed exactly ([`crate::physical::Bodies::joint_inertia_dd`]),
/// the translational metric read off the translational block (no Schur
/// complement, as the fast path).
pub(super) fn refine_physical(
    p: &CasterParams,
    physical: &crate::physical::Bodies,
    motors: &crate::physical::MotorRotors,
    cfg: &ObjectiveConfig,
    ws: &mut Workspace,
) {
    use crate::exact::{Dd, lambda_e_general};
    let a = physical.joint_inertia_dd(p, motors);
    let (b, r, h) = (Dd::from(p.b), Dd::from(p.r), Dd::from(p.h));
    let ch = physical.lambda_chassis();
    let chassis = [ch.xx, ch.xy, ch.xz, ch.yy, ch.yz, ch.zz].map(Dd::from);
    let l = cfg.characteristic_length.unwrap_or(p.h);
    refine_samples(cfg, ws, l, Some(chassis), |s, c| {
        lambda_e_general(&a, b, r, h, s, c)
    });
}

/// The double-double recomputation of the flagged samples of `ws` from
/// each caster's frame-{E} matrix `lambda_e(sin phi, cos phi)`. Without
/// `chassis` (the thesis model) the translational metric is the sum of
/// the casters' Schur complements (4.13); with it (the physical model), the
/// chassis matrix in {B} is added and the translational block read off.
pub(super) fn refine_samples(
    cfg: &ObjectiveConfig,
    ws: &mut Workspace,
    length: f64,
    chassis: Option<crate::exact::Sym3Dd>,
    lambda_e: impl Fn(f64, f64) -> crate::exact::Sym3Dd,
) {
    use crate::exact::{Dd, kappa2, kappa3, schur_xy};
    let k = ws.angles.samples;
    let il = Dd::from(1.0) / Dd::from(length);
    let schur = chassis.is_none() && cfg.metric.condition() == ConditionMetric::Translational;
    for q in 0..k {
        if !ws.flag[q] {
            continue;
        }
        let mut acc2 = [Dd::default(); 3];
        let mut acc3 = chassis.unwrap_or([Dd::default(); 6]);
        for w in &ws.wheels {
            let (s, c) = match w.shift {
                Some(m) => {
                    let j = (q + k - m) % k;
                    (ws.angles.sin_a[j], ws.angles.cos_a[j])
                }
                None => {
                    let (sa, ca) = (ws.angles.sin_a[q], ws.angles.cos_a[q]);
                    (sa * w.cb - ca * w.sb, ca * w.cb + sa * w.sb)
                }
            };
            let le = lambda_e(s, c);
            // The rotations by beta and 2 beta made orthogonal in
            // double-double: `f64` cosines and sines miss `c^2 + s^2 = 1`
            // by an ulp, which would scale a heavy rotor's share, and with
            // it the smallest eigenvalue, by that much.
            let unit = |c: f64, s: f64| {
                let (c, s) = (Dd::from(c), Dd::from(s));
                let n = (c * c + s * s).sqrt();
                (c / n, s / n)
            };
            let (c2, s2) = unit(w.c2, w.s2);
            if schur {
                let [m0, u, v] = schur_xy(&le);
                acc2[0] = acc2[0] + m0;
                acc2[1] = acc2[1] + u * c2 + v * s2;
                acc2[2] = acc2[2] + v * c2 - u * s2;
            } else {
                let (cb, sb) = unit(w.cb, w.sb);
                let r = crate::linalg::rotated_z(le, cb, sb, c2, s2);
                for (a, x) in acc3.iter_mut().zip(r) {
                    *a = *a + x;
                }
            }
        }
        ws.kappa[q] = match (cfg.metric.condition(), schur) {
            (ConditionMetric::Full, _) => {
                let [xx, xy, xz, yy, yz, zz] = acc3;
                kappa3(&[xx, xy, xz * il, yy, yz * il, zz * il * il])
            }
            (_, true) => kappa2(&acc2),
            (_, false) => {
                let [xx, xy, _, yy, _, _] = acc3;
                kappa2(&[(xx + yy) * 0.5, (xx - yy) * 0.5, xy])
            }
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The column bounds are the largest entries of the `x`, `y` columns
    /// (`1 / b`, `1 / r`) and of the `z` column (`(b + h) / b`, `h / r`) of
    /// `E_J^-1` (3.10) over every steering angle, attained (at `phi = 0`
    /// or `pi / 2`).
    #[test]
    fn inverse_jacobian_bounds_are_the_largest_entries() {
        let mut p = CasterParams::thesis();
        // The cases make each candidate the larger of its column's two.
        for &(b, r, h) in &[
            (0.02, 0.05, 0.325),
            (0.3, 0.04, 0.35),
            (2.5, 3.0, 7.0),
            (1.5, 0.2, 3.0),
        ] {
            (p.b, p.r, p.h) = (b, r, h);
            let (mut xy, mut z) = (0.0f64, 0.0f64);
            for i in 0..=720 {
                let phi = f64::from(i) * std::f64::consts::TAU / 720.0;
                let m = crate::kinematics::jacobian_b_inverse(&p, 0.0, phi).abs();
                xy = xy.max(m.column(0).max()).max(m.column(1).max());
                z = z.max(m.column(2).max());
            }
            let (bxy, bz) = inverse_jacobian_column_bounds(&p);
            assert!(
                (bxy - xy).abs() <= 1e-12 * xy,
                "b {b} r {r} h {h}: x, y {bxy} vs {xy}"
            );
            assert!(
                (bz - z).abs() <= 1e-12 * z,
                "b {b} r {r} h {h}: z {bz} vs {z}"
            );
        }
    }
}

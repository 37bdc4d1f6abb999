//! Wheel Jacobians of a powered caster module and of the base (SPEC 1,
//! thesis 3.1–3.2).
//!
//! Joint vector `q = (sigma, rho, phi)`: virtual twist at the floor contact,
//! wheel rolling angle, steering angle. Operational-space velocity
//! `X_dot = (x_dot, y_dot, theta_dot)` of the base centre. Lengths in metres,
//! angles in radians.

use std::ops::{Mul, Neg, Sub};

use nalgebra::{DMatrix, Matrix2, Matrix2x3, Matrix3, Matrix3x2, SymmetricEigen, Vector2};

use crate::model::CasterParams;

/// Wheel Jacobian in the instantaneous contact frame {O} (thesis 3.3), with
/// `r rho` held at the physical offset `b`:
///
/// ```text
/// [ -h s(sigma+phi) - b s(sigma)   r c(sigma)   -h s(sigma+phi) ]
/// [  h c(sigma+phi) + b c(sigma)   r s(sigma)    h c(sigma+phi) ]
/// [  1                             0             1              ]
/// ```
#[must_use]
pub fn jacobian_o(p: &CasterParams, sigma: f64, phi: f64) -> Matrix3<f64> {
    let (ss, cs) = sigma.sin_cos();
    let (ssp, csp) = (sigma + phi).sin_cos();
    Matrix3::new(
        -p.h * ssp - p.b * ss,
        p.r * cs,
        -p.h * ssp,
        p.h * csp + p.b * cs,
        p.r * ss,
        p.h * csp,
        1.0,
        0.0,
        1.0,
    )
}

/// Wheel Jacobian in the end-effector frame {E} (thesis 3.5), independent of
/// `sigma`:
///
/// ```text
/// [ b s_phi       r c_phi   0 ]
/// [ b c_phi + h  -r s_phi   h ]
/// [ 1             0         1 ]
/// ```
#[must_use]
pub fn jacobian_e(p: &CasterParams, phi: f64) -> Matrix3<f64> {
    let (s, c) = phi.sin_cos();
    Matrix3::new(
        p.b * s,
        p.r * c,
        0.0,
        p.b * c + p.h,
        -p.r * s,
        p.h,
        1.0,
        0.0,
        1.0,
    )
}

/// Rotation taking frame-{E} operational vectors of the wheel at `beta` into
/// frame {B}: `blockdiag(Rot(-beta), 1)` (thesis 3.8, SPEC 1).
#[must_use]
pub fn rotation_b_e(beta: f64) -> Matrix3<f64> {
    let (s, c) = beta.sin_cos();
    Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Jacobian of wheel `i` at placement `beta` in the common base frame {B}
/// (thesis 3.9), mapping `(sigma_dot, rho_dot, phi_dot)` to
/// `(x_dot, y_dot, theta_dot)`:
///
/// ```text
/// [ h s_beta + b s_(beta+phi)    r c_(beta+phi)    h s_beta ]
/// [ h c_beta + b c_(beta+phi)   -r s_(beta+phi)    h c_beta ]
/// [ 1                            0                 1        ]
/// ```
#[must_use]
pub fn jacobian_b(p: &CasterParams, beta: f64, phi: f64) -> Matrix3<f64> {
    let (sb, cb) = beta.sin_cos();
    let (sbp, cbp) = (beta + phi).sin_cos();
    Matrix3::new(
        p.h * sb + p.b * sbp,
        p.r * cbp,
        p.h * sb,
        p.h * cb + p.b * cbp,
        -p.r * sbp,
        p.h * cb,
        1.0,
        0.0,
        1.0,
    )
}

/// The rows `(sigma, rho, phi)` of the closed-form inverse `B_J^-1` of the
/// frame-{B} wheel Jacobian (thesis 3.10), from `(sd, cd)` the sine and
/// cosine of the wheel's direction `beta + phi` and `(s, c)` those of the
/// steering angle `phi`, with `one` the unit and `over_b`, `over_r` division
/// by `b` and by `r`:
///
/// ```text
/// sigma_dot = (sd, cd, -h c) / b . x_dot
/// rho_dot   = (cd, -sd, h s) / r . x_dot
/// phi_dot   = theta_dot - sigma_dot
/// ```
///
/// At `beta = 0`, `(sd, cd) = (s, c)`, they are the rows of the frame-{E}
/// inverse `E_J^-1`. The one definition of these rows (the independent
/// reference [`jacobian_b_inverse`] aside): the kinetic energy matrices
/// `E_J^-T A E_J^-1` and the capability's wheel generators (SPEC 8) use
/// it. Generic so that `f64` (which multiplies by precomputed reciprocals)
/// and the double-double fallback (`crate::exact`, which divides) form them
/// with the same operations.
#[must_use]
#[inline(always)]
pub fn b_inverse_rows<T>(
    (sd, cd): (T, T),
    (s, c): (T, T),
    h: T,
    one: T,
    over_b: impl Fn(T) -> T,
    over_r: impl Fn(T) -> T,
) -> [[T; 3]; 3]
where
    T: Copy + Neg<Output = T> + Sub<Output = T> + Mul<Output = T>,
{
    let sigma = [over_b(sd), over_b(cd), over_b(-(h * c))];
    let rho = [over_r(cd), -over_r(sd), over_r(h * s)];
    let phi = [-sigma[0], -sigma[1], one - sigma[2]];
    [sigma, rho, phi]
}

/// Closed-form inverse of the frame-{B} wheel Jacobian (thesis 3.10); exists
/// iff `r b != 0`:
///
/// ```text
/// 1/(r b) [  r s_(beta+phi)   r c_(beta+phi)   -r h c_phi        ]
///         [  b c_(beta+phi)  -b s_(beta+phi)    b h s_phi        ]
///         [ -r s_(beta+phi)  -r c_(beta+phi)    r (b + h c_phi)  ]
/// ```
#[must_use]
pub fn jacobian_b_inverse(p: &CasterParams, beta: f64, phi: f64) -> Matrix3<f64> {
    let (s, c) = phi.sin_cos();
    let (sbp, cbp) = (beta + phi).sin_cos();
    let k = 1.0 / (p.r * p.b);
    let (r, b, h) = (p.r, p.b, p.h);
    Matrix3::new(
        k * r * sbp,
        k * r * cbp,
        -k * r * h * c,
        k * b * cbp,
        -k * b * sbp,
        k * b * h * s,
        -k * r * sbp,
        -k * r * cbp,
        k * r * (b + h * c),
    )
}

/// Actuated inverse kinematics of one wheel (thesis 3.11): the rows `rho`
/// and `phi` of (3.10), `(rho_dot, phi_dot) = Jbar^-1 (x_dot, y_dot, theta_dot)`:
///
/// ```text
/// 1/(r b) [  b c_(beta+phi)   -b s_(beta+phi)    b h s_phi        ]
///         [ -r s_(beta+phi)   -r c_(beta+phi)    r (b + h c_phi)  ]
/// ```
#[must_use]
pub fn actuated_inverse(p: &CasterParams, beta: f64, phi: f64) -> Matrix2x3<f64> {
    let (s, c) = phi.sin_cos();
    let (sbp, cbp) = (beta + phi).sin_cos();
    actuated_inverse_sc(p, s, c, sbp, cbp)
}

/// [`actuated_inverse`] from precomputed `sin/cos` of `phi` and `beta + phi`.
#[must_use]
#[inline]
pub fn actuated_inverse_sc(p: &CasterParams, s: f64, c: f64, sbp: f64, cbp: f64) -> Matrix2x3<f64> {
    let (r, b, h) = (p.r, p.b, p.h);
    Matrix2x3::new(
        cbp / r,
        -sbp / r,
        h * s / r,
        -sbp / b,
        -cbp / b,
        (b + h * c) / b,
    )
}

/// Joint rates of one wheel for a body twist (thesis 3.12):
/// `(rho_dot, phi_dot) = Jbar^-1(beta, phi) X_dot`.
#[must_use]
pub fn joint_rates(p: &CasterParams, beta: f64, phi: f64, twist: &[f64; 3]) -> [f64; 2] {
    let j = actuated_inverse(p, beta, phi);
    let x = nalgebra::Vector3::new(twist[0], twist[1], twist[2]);
    let q = j * x;
    [q[0], q[1]]
}

/// Augmented actuated inverse Jacobian (thesis 3.13): the `N` matrices of
/// (3.11) stacked, `2N x 3`, rows `(rho_1, phi_1, rho_2, phi_2, ...)`.
///
/// # Panics
/// If `betas` and `phis` differ in length.
#[must_use]
pub fn augmented_inverse(p: &CasterParams, betas: &[f64], phis: &[f64]) -> DMatrix<f64> {
    assert_eq!(betas.len(), phis.len(), "one steering angle per wheel");
    let n = betas.len();
    let mut m = DMatrix::zeros(2 * n, 3);
    for (i, (&beta, &phi)) in betas.iter().zip(phis).enumerate() {
        let j = actuated_inverse(p, beta, phi);
        m.view_mut((2 * i, 0), (2, 3)).copy_from(&j);
    }
    m
}

/// Forward kinematics of the base by the left pseudo-inverse of (3.13)
/// (thesis 3.15): `J_LPI = (Jaug^-T Jaug^-1)^-1 Jaug^-T`, `3 x 2N`, mapping the
/// stacked actuated rates to `(x_dot, y_dot, theta_dot)`.
///
/// Computed from the thin QR factorisation `Jaug^-1 = Q R` as `R^-1 Q^T`,
/// which equals (3.15) but loses only `kappa` rather than `kappa^2` digits.
/// Returns `None` when `Jaug^-1` is rank deficient (`r b = 0`).
#[must_use]
pub fn left_pseudo_inverse(p: &CasterParams, betas: &[f64], phis: &[f64]) -> Option<DMatrix<f64>> {
    let jinv = augmented_inverse(p, betas, phis);
    let qr = jinv.qr();
    let rinv = qr.r().try_inverse()?;
    Some(rinv * qr.q().transpose())
}

/// Forward kinematics of a single wheel by the right pseudo-inverse of (3.11)
/// (thesis 3.17): `J_RPI = Jbar^-T (Jbar^-1 Jbar^-T)^-1`, `3 x 2`, mapping
/// `(rho_dot, phi_dot)` to `(x_dot, y_dot, theta_dot)`.
#[must_use]
pub fn right_pseudo_inverse(p: &CasterParams, beta: f64, phi: f64) -> Matrix3x2<f64> {
    let j = actuated_inverse(p, beta, phi);
    let jt = j.transpose();
    let g: Matrix2<f64> = j * jt;
    let gi = g
        .try_inverse()
        .expect("Jbar^-1 has full row rank whenever r b != 0");
    jt * gi
}

/// Condition number of a general matrix, `sigma_max / sigma_min` (thesis 3.18);
/// infinite for a rank-deficient matrix.
#[must_use]
pub fn condition_number(m: &DMatrix<f64>) -> f64 {
    // NaN for a matrix that is not finite (nalgebra's SVD would not converge).
    let Some(svd) = m
        .iter()
        .all(|v| v.is_finite())
        .then(|| nalgebra::linalg::SVD::try_new(m.clone(), false, false, f64::EPSILON, 10_000))
        .flatten()
    else {
        return f64::NAN;
    };
    let sv = svd.singular_values;
    let max = sv.iter().cloned().fold(0.0_f64, f64::max);
    let min = sv.iter().cloned().fold(f64::INFINITY, f64::min);
    if min <= 0.0 { f64::INFINITY } else { max / min }
}

/// A planar ellipse given by its principal directions (unit vectors) and
/// semi-axis lengths, major axis first.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Ellipse {
    /// Unit principal directions, `axes[0]` the major one.
    pub axes: [[f64; 2]; 2],
    /// Semi-axis lengths, `lengths[0] >= lengths[1]`.
    pub lengths: [f64; 2],
}

impl Ellipse {
    /// Ellipse whose semi-axes lie along the eigenvectors `v_i` of a symmetric
    /// positive semi-definite 2x2 matrix `m`, of length `f(lambda_i)`.
    #[must_use]
    pub fn from_symmetric(m: &Matrix2<f64>, f: impl Fn(f64) -> f64) -> Ellipse {
        // A matrix that is not finite has no axes (nalgebra's eigen solver
        // would iterate forever): NaN lengths.
        let eig = m
            .iter()
            .all(|v| v.is_finite())
            .then(|| SymmetricEigen::try_new(*m, f64::EPSILON, 10_000))
            .flatten();
        let Some(eig) = eig else {
            return Ellipse {
                axes: [[1.0, 0.0], [0.0, 1.0]],
                lengths: [f64::NAN; 2],
            };
        };
        let l0 = f(eig.eigenvalues[0]);
        let l1 = f(eig.eigenvalues[1]);
        let v0: Vector2<f64> = eig.eigenvectors.column(0).into();
        let v1: Vector2<f64> = eig.eigenvectors.column(1).into();
        let (a, b) = if l0 >= l1 {
            ((l0, v0), (l1, v1))
        } else {
            ((l1, v1), (l0, v0))
        };
        Ellipse {
            axes: [[a.1[0], a.1[1]], [b.1[0], b.1[1]]],
            lengths: [a.0, b.0],
        }
    }

    /// Ratio of the major to the minor semi-axis.
    #[must_use]
    pub fn aspect(&self) -> f64 {
        self.lengths[0] / self.lengths[1]
    }
}

/// Velocity manipulability ellipse of a single wheel (thesis 3.19–3.21):
/// the image of the unit circle of actuated rates `(rho_dot, phi_dot)` in the
/// translational velocity plane. Principal axes along the eigenvectors `v_i` of
/// `Jbar Jbar^T`, semi-axes `sqrt(lambda_i)`, with `Jbar` the translational rows
/// of the right pseudo-inverse (3.17).
#[must_use]
pub fn velocity_ellipse(p: &CasterParams, beta: f64, phi: f64) -> Ellipse {
    let j = right_pseudo_inverse(p, beta, phi);
    let jv: Matrix2<f64> = j.fixed_view::<2, 2>(0, 0).into();
    Ellipse::from_symmetric(&(jv * jv.transpose()), |l| l.max(0.0).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{CasterParams, contact_point, steering_axis_position};

    /// The rows of (3.10) at `beta = 0` invert the frame-{E} Jacobian and
    /// agree with the frame-{B} closed form [`jacobian_b_inverse`].
    #[test]
    fn b_inverse_rows_at_beta_0_invert_jacobian_e() {
        let mut p = CasterParams::thesis();
        for &(h, b, r) in &[(0.325, 0.02, 0.05), (0.4, 0.1, 0.08), (0.2, -0.05, 0.03)] {
            (p.h, p.b, p.r) = (h, b, r);
            for i in 0..24 {
                let phi = 0.29 * f64::from(i) - 3.1;
                let (s, c) = phi.sin_cos();
                let rows = b_inverse_rows((s, c), (s, c), h, 1.0, |x| x / b, |x| x / r);
                let m = Matrix3::from_fn(|i, j| rows[i][j]);
                let closed = jacobian_b_inverse(&p, 0.0, phi);
                assert!(
                    (m - closed).abs().max() < 1e-12 * closed.abs().max(),
                    "{m} vs {closed}"
                );
                let prod = m * jacobian_e(&p, phi);
                assert!((prod - Matrix3::identity()).abs().max() < 1e-12, "{prod}");
            }
        }
    }

    #[test]
    fn b_inverse_rows_invert_jacobian_b_at_every_placement() {
        let mut p = CasterParams::thesis();
        for &(h, b, r, beta) in &[
            (0.325, 0.02, 0.05, 0.7),
            (0.4, 0.1, 0.08, 2.3),
            (0.2, -0.05, 0.03, -1.9),
        ] {
            (p.h, p.b, p.r) = (h, b, r);
            for i in 0..24 {
                let phi = 0.29 * f64::from(i) - 3.1;
                let rows = b_inverse_rows(
                    (beta + phi).sin_cos(),
                    phi.sin_cos(),
                    h,
                    1.0,
                    |x| x * (1.0 / b),
                    |x| x * (1.0 / r),
                );
                let m = Matrix3::from_fn(|i, j| rows[i][j]);
                let closed = jacobian_b_inverse(&p, beta, phi);
                assert!(
                    (m - closed).abs().max() < 1e-12 * closed.abs().max(),
                    "{m} vs {closed}"
                );
                let prod = m * jacobian_b(&p, beta, phi);
                assert!((prod - Matrix3::identity()).abs().max() < 1e-12, "{prod}");
            }
        }
    }

    #[test]
    fn contact_point_matches_jacobian_columns() {
        let mut p = CasterParams::thesis();
        for &(h, b) in &[(0.325, 0.02), (0.4, 0.1), (0.2, -0.05)] {
            p.h = h;
            p.b = b;
            for i in 0..12 {
                for j in 0..12 {
                    let beta = 0.53 * i as f64 - 2.0;
                    let phi = 0.61 * j as f64 - 3.0;
                    let j_b = jacobian_b(&p, beta, phi);
                    let c = contact_point(h, b, beta, phi);
                    // sigma column: z x (o - c) = (c_y, -c_x).
                    assert!((j_b[(0, 0)] - c[1]).abs() < 1e-12);
                    assert!((j_b[(1, 0)] + c[0]).abs() < 1e-12);
                    // phi column: z x (o - p) for the steering axis p.
                    let s = steering_axis_position(h, beta);
                    assert!((j_b[(0, 2)] - s[1]).abs() < 1e-12);
                    assert!((j_b[(1, 2)] + s[0]).abs() < 1e-12);
                    // Link of length |b|; rolling (rho column) along it.
                    let link = [s[0] - c[0], s[1] - c[1]];
                    assert!((link[0].hypot(link[1]) - b.abs()).abs() < 1e-12);
                    let roll = [j_b[(0, 1)], j_b[(1, 1)]];
                    assert!((roll[0] * link[1] - roll[1] * link[0]).abs() < 1e-12);
                }
            }
        }
        // phi = 0: contact radially outward of the axis, wheel toward centre.
        let beta = 0.7;
        let c = contact_point(0.3, 0.05, beta, 0.0);
        let s = steering_axis_position(0.3, beta);
        assert!((c[0].hypot(c[1]) - 0.35).abs() < 1e-12);
        assert!((c[0] * s[1] - c[1] * s[0]).abs() < 1e-12);
    }
}

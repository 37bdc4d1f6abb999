//! Joint-space dynamics of one caster module (SPEC 1, thesis 4.1):
//! link inertias, the kinetic energy matrix `A(phi)` and the Coriolis /
//! centrifugal matrices `B(phi)`, `C(phi)`.
//!
//! Joint order `q = (sigma, rho, phi)`. `A` depends on `phi` alone.

use nalgebra::{Matrix2x3, Matrix3, Vector3};

use crate::model::CasterParams;

/// Moments of inertia about z of the three links at their centres of mass
/// [kg m^2] (thesis 4.10–4.12, all misprinted there as `I_zz1`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkInertias {
    /// Wheel as a disk of thickness `t`: `I1 = m1 (3 r^2 + t^2) / 12` (4.10).
    pub i1: f64,
    /// Wheel holder as a prism: `I2 = m2 (4 b^2 + r^2) / 12` (4.11).
    pub i2: f64,
    /// Base share as a prism: `I3 = m3 (4 h^2 + w^2) / 12` (4.12).
    pub i3: f64,
}

impl LinkInertias {
    /// Link inertias of the module `p` (4.10–4.12).
    #[must_use]
    pub fn of(p: &CasterParams) -> Self {
        LinkInertias {
            i1: p.m1 * (3.0 * p.r * p.r + p.t * p.t) / 12.0,
            i2: p.m2 * (4.0 * p.b * p.b + p.r * p.r) / 12.0,
            i3: p.m3 * (4.0 * p.h * p.h + p.w * p.w) / 12.0,
        }
    }

    /// The wheel's inertia about its axle as a uniform disk, `m1 r^2 / 2`:
    /// the default spin inertia (SPEC 7) and the one the thesis's sizing
    /// accelerates (A.5).
    #[must_use]
    pub fn wheel_spin(p: &CasterParams) -> f64 {
        0.5 * p.m1 * p.r * p.r
    }
}

/// The coefficients of `A(phi)` that do not depend on `phi`, so that
/// `A(phi)` costs a handful of multiplications (see [`InertiaCoeffs::at`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InertiaCoeffs {
    /// `A11` without the `cos phi` term.
    pub a11: f64,
    /// `m3 h b`: coefficient of `cos phi` in `A11` (half of it in `A13`).
    pub hb: f64,
    /// `A22 = r^2 (m2 + m3)`.
    pub a22: f64,
    /// `A33 = I3 + m3 h^2 / 4`; also `A13` without its `cos phi` term.
    pub a33: f64,
    /// `m3 r h / 2`: `A12 = A23 = -(m3 r h / 2) sin phi`.
    pub rh2: f64,
}

impl InertiaCoeffs {
    /// Coefficients of (4.2) for the module `p`.
    #[must_use]
    pub fn of(p: &CasterParams) -> Self {
        let li = LinkInertias::of(p);
        let a33 = li.i3 + p.m3 * p.h * p.h / 4.0;
        InertiaCoeffs {
            a11: li.i1 + li.i2 + a33 + p.m1 * p.r * p.r + (p.m2 + p.m3) * p.b * p.b,
            hb: p.m3 * p.h * p.b,
            a22: p.r * p.r * (p.m2 + p.m3),
            a33,
            rh2: p.m3 * p.r * p.h / 2.0,
        }
    }

    /// `A(phi)` from `s = sin phi`, `c = cos phi` (thesis 4.2).
    #[must_use]
    #[inline]
    pub fn at(&self, s: f64, c: f64) -> Matrix3<f64> {
        let a = self.rows(s, c);
        Matrix3::from_fn(|i, j| a[i][j])
    }

    /// [`InertiaCoeffs::at`] as rows, for the sample loops.
    #[must_use]
    #[inline(always)]
    pub fn rows(&self, s: f64, c: f64) -> [[f64; 3]; 3] {
        let a11 = self.a11 + self.hb * c;
        let a13 = self.a33 + 0.5 * self.hb * c;
        let a12 = -self.rh2 * s;
        [[a11, a12, a13], [a12, self.a22, a12], [a13, a12, self.a33]]
    }
}

/// Joint-space kinetic energy matrix `A(phi)` of one module (thesis 4.2),
/// symmetric positive definite, `[kg m^2]` in the `sigma`/`phi` entries and
/// `[kg m^2]` per `rad` of `rho` (the rolling joint enters as `r rho`):
///
/// ```text
/// A11 = I1 + I2 + I3 + m1 r^2 + (m2 + m3) b^2 + m3 h^2 / 4 + m3 h b c_phi
/// A22 = r^2 (m2 + m3)
/// A33 = I3 + m3 h^2 / 4
/// A12 = A23 = -m3 r h s_phi / 2
/// A13 = I3 + m3 h^2 / 4 + m3 h b c_phi / 2
/// ```
#[must_use]
pub fn joint_inertia(p: &CasterParams, phi: f64) -> Matrix3<f64> {
    let (s, c) = phi.sin_cos();
    InertiaCoeffs::of(p).at(s, c)
}

/// Coriolis matrix `B(phi)` (thesis 4.4), multiplying
/// `[q_dot q_dot] = (sigma_dot rho_dot, sigma_dot phi_dot, rho_dot phi_dot)`.
#[must_use]
pub fn coriolis(p: &CasterParams, phi: f64) -> Matrix3<f64> {
    let (s, c) = phi.sin_cos();
    let hb = p.m3 * p.h * p.b;
    let hr2 = 0.5 * p.m3 * p.h * p.r;
    Matrix3::new(
        0.0,
        -hb * s,
        -hr2 * c,
        0.0,
        -hr2 * c,
        0.0,
        hr2 * c,
        0.0,
        0.0,
    )
}

/// Centrifugal matrix `C(phi)` (thesis 4.5), multiplying
/// `[q_dot^2] = (sigma_dot^2, rho_dot^2, phi_dot^2)`.
#[must_use]
pub fn centrifugal(p: &CasterParams, phi: f64) -> Matrix3<f64> {
    let (s, c) = phi.sin_cos();
    let hb2 = 0.5 * p.m3 * p.h * p.b;
    let hr2 = 0.5 * p.m3 * p.h * p.r;
    Matrix3::new(0.0, 0.0, -hb2 * s, 0.0, 0.0, -hr2 * c, hb2 * s, 0.0, 0.0)
}

/// Coriolis and centrifugal joint torques (thesis 4.3):
/// `b(q, q_dot) = B(q) [q_dot q_dot] + C(q) [q_dot^2]`.
#[must_use]
pub fn bias_forces(p: &CasterParams, phi: f64, qdot: &Vector3<f64>) -> Vector3<f64> {
    let (sd, rd, pd) = (qdot[0], qdot[1], qdot[2]);
    let prod = Vector3::new(sd * rd, sd * pd, rd * pd);
    let sq = Vector3::new(sd * sd, rd * rd, pd * pd);
    coriolis(p, phi) * prod + centrifugal(p, phi) * sq
}

/// Linear centre-of-mass Jacobians of the three links in frame {O} (thesis
/// 4.1), with `r rho` held at `b` as in (3.3). Rows `x, y`; columns
/// `sigma, rho, phi`.
#[must_use]
pub fn com_jacobians(p: &CasterParams, sigma: f64, phi: f64) -> [Matrix2x3<f64>; 3] {
    let (ss, cs) = sigma.sin_cos();
    let (ssp, csp) = (sigma + phi).sin_cos();
    let (b, r, h) = (p.b, p.r, p.h);
    [
        Matrix2x3::new(-r * ss, 0.0, 0.0, r * cs, 0.0, 0.0),
        Matrix2x3::new(-b * ss, r * cs, 0.0, b * cs, r * ss, 0.0),
        Matrix2x3::new(
            -b * ss - 0.5 * h * ssp,
            r * cs,
            -0.5 * h * ssp,
            b * cs + 0.5 * h * csp,
            r * ss,
            0.5 * h * csp,
        ),
    ]
}

/// Angular Jacobians (about z) of the three links (thesis 4.1): links 1 and 2
/// turn with `sigma`, link 3 with `sigma + phi`.
pub const ANGULAR_JACOBIANS: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 1.0]];

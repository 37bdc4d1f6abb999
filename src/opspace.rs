//! Operational-space kinetic energy matrices of one wheel and of the base as
//! Khatib's augmented object (SPEC 2, thesis 4.2: 4.8–4.21).
//!
//! Frames: {E} is the end-effector frame of one module (thesis 3.5), {B} the
//! common base frame (3.9). The kinetic energy matrix of wheel `i` in {B} is
//! `Lambda_i = T_i Lambda^E(phi_i) T_i^T` with `T_i = blockdiag(Rot(-beta_i), 1)`,
//! so everything reduces to the frame-{E} matrix, a function of `phi` alone.

use nalgebra::{Matrix2, Matrix3};

use crate::dynamics::InertiaCoeffs;
use crate::kinematics::{self, Ellipse};
use crate::linalg::{Fourier3, Harmonics, Sym2, Sym3};
use crate::model::CasterParams;

/// Everything about one module that the frame-{E} kinetic energy matrix
/// needs and that does not depend on the steering angle.
#[derive(Clone, Copy, Debug)]
pub struct ModuleConstants {
    ic: InertiaCoeffs,
    h: f64,
    inv_b: f64,
    inv_r: f64,
}

impl ModuleConstants {
    /// Precomputes the constants of module `p`.
    #[must_use]
    pub fn new(p: &CasterParams) -> Self {
        ModuleConstants {
            ic: InertiaCoeffs::of(p),
            h: p.h,
            inv_b: 1.0 / p.b,
            inv_r: 1.0 / p.r,
        }
    }

    /// Frame-{E} operational-space kinetic energy matrix (thesis 4.8 with the
    /// Jacobian 3.5), from `s = sin phi`, `c = cos phi`:
    /// `Lambda^E = (E_J A^-1 E_J^T)^-1 = E_J^-T A E_J^-1`, with the closed-form
    /// inverse `E_J^-1` of (3.10) at `beta = 0`. No trigonometry, no inverse.
    #[must_use]
    #[inline(always)]
    pub fn lambda_e(&self, s: f64, c: f64) -> Sym3 {
        let a = self.ic.rows(s, c);
        lambda_e_general(&a, self.inv_b, self.inv_r, self.h, s, c)
    }

    /// Frame-{E} translational kinetic energy matrix `Lambda_v^E(phi)` (4.13).
    #[must_use]
    #[inline(always)]
    pub fn lambda_v_e(&self, s: f64, c: f64) -> Sym2 {
        self.lambda_e(s, c).schur_xy()
    }
}

/// Frame-{E} kinetic energy matrix of one caster whose joint-space inertia
/// at the steering angle `phi` is `a` (thesis 4.8 with the thesis's `A(phi)`
/// of 4.2; SPEC 7 with the physical model's constant `A_phys`):
/// `E_J^-T A E_J^-1`, from `s = sin phi`, `c = cos phi`, with the rows of
/// `E_J^-1` (3.10), [`kinematics::b_inverse_rows`] at `beta = 0`.
#[must_use]
#[inline(always)]
pub fn lambda_e_general(a: &[[f64; 3]; 3], inv_b: f64, inv_r: f64, h: f64, s: f64, c: f64) -> Sym3 {
    let [k1, k2, k3] =
        kinematics::b_inverse_rows((s, c), (s, c), h, 1.0, |x| x * inv_b, |x| x * inv_r);
    let mut ak = [[0.0; 3]; 3];
    for m in 0..3 {
        for (i, row) in a.iter().enumerate() {
            ak[i][m] = row[0] * k1[m] + row[1] * k2[m] + row[2] * k3[m];
        }
    }
    let e = |m: usize, n: usize| k1[m] * ak[0][n] + k2[m] * ak[1][n] + k3[m] * ak[2][n];
    Sym3 {
        xx: e(0, 0),
        xy: e(0, 1),
        xz: e(0, 2),
        yy: e(1, 1),
        yz: e(1, 2),
        zz: e(2, 2),
    }
}

/// `Lambda^E(phi)` as a trigonometric polynomial. Every entry of
/// `E_J^-T A E_J^-1` is a product of three factors of degree one in
/// `(cos phi, sin phi)`, so it has degree three; by the symmetry
/// `Lambda^E(-phi) = D1 Lambda^E(phi) D1`, `D1 = diag(-1, 1, 1)`, the entries
/// `xx, yy, zz, yz` are even (cosines only) and `xy, xz` odd (sines only).
/// The 22 coefficients are found exactly by an 8-point discrete Fourier
/// transform of [`ModuleConstants::lambda_e`] ([`Fourier3::interpolate`]);
/// evaluating the series costs 22
/// multiply-adds and no division.
#[derive(Clone, Copy, Debug, Default)]
pub struct LambdaSeries {
    /// Cosine coefficients `[c0, c1, c2, c3]` of `xx, yy, zz, yz`.
    even: [[f64; 4]; 4],
    /// Sine coefficients `[s1, s2, s3]` of `xy, xz`.
    odd: [[f64; 3]; 2],
}

impl LambdaSeries {
    /// The series of `Lambda^E` of the module behind `module`.
    #[must_use]
    pub fn new(module: &ModuleConstants) -> Self {
        let f = Fourier3::interpolate(|s, c| module.lambda_e(s, c));
        let even = |a: &[f64; 7]| [a[0], a[1], a[3], a[5]];
        let odd = |a: &[f64; 7]| [a[2], a[4], a[6]];
        LambdaSeries {
            even: [even(&f.xx), even(&f.yy), even(&f.zz), even(&f.yz)],
            odd: [odd(&f.xy), odd(&f.xz)],
        }
    }

    /// Bounds on `|xx|, |yy|, |zz|, |xz|, |yz|` of `Lambda^E(phi)` over every
    /// `phi`: the sums of the magnitudes of their coefficients. They set the
    /// scale of the rounding errors of [`LambdaSeries::at`] and of the Schur
    /// complement taken from it.
    #[must_use]
    pub fn entry_bounds(&self) -> [f64; 5] {
        let e = |i: usize| self.even[i].iter().map(|c| c.abs()).sum::<f64>();
        let o = |i: usize| self.odd[i].iter().map(|c| c.abs()).sum::<f64>();
        [e(0), e(1), e(2), o(1), e(3)]
    }

    /// The coefficients as a [`Fourier3`]: entry by entry, `[c0, c1, s1, c2,
    /// s2, c3, s3]` of `c0 + sum_n (c_n cos n phi + s_n sin n phi)`.
    #[must_use]
    pub fn fourier(&self) -> Fourier3 {
        let even = |i: usize| {
            let a = &self.even[i];
            [a[0], a[1], 0.0, a[2], 0.0, a[3], 0.0]
        };
        let odd = |i: usize| {
            let a = &self.odd[i];
            [0.0, 0.0, a[0], 0.0, a[1], 0.0, a[2]]
        };
        Fourier3 {
            xx: even(0),
            xy: odd(0),
            xz: odd(1),
            yy: even(1),
            yz: even(3),
            zz: even(2),
        }
    }

    /// `Lambda^E(phi)` from the harmonics of `phi`.
    #[must_use]
    #[inline(always)]
    pub fn at(&self, h: &Harmonics) -> Sym3 {
        let e = |i: usize| {
            let a = &self.even[i];
            a[0] + a[1] * h.c[0] + a[2] * h.c[1] + a[3] * h.c[2]
        };
        let o = |i: usize| {
            let a = &self.odd[i];
            a[0] * h.s[0] + a[1] * h.s[1] + a[2] * h.s[2]
        };
        Sym3 {
            xx: e(0),
            yy: e(1),
            zz: e(2),
            yz: e(3),
            xy: o(0),
            xz: o(1),
        }
    }
}

/// Operational-space kinetic energy matrix of wheel `i` in frame {B}
/// (thesis 4.8, with the frame-{B} Jacobian 3.9; SPEC errata):
/// `Lambda_i = (B_J_i A^-1 B_J_i^T)^-1`, 3x3, about the base centre.
#[must_use]
pub fn lambda(p: &CasterParams, beta: f64, phi: f64) -> Matrix3<f64> {
    let (s, c) = phi.sin_cos();
    let le = ModuleConstants::new(p).lambda_e(s, c).to_matrix();
    let t = kinematics::rotation_b_e(beta);
    t * le * t.transpose()
}

/// Translational kinetic energy matrix of wheel `i` in {B} (thesis 4.13):
/// `Lambda_v,i = (J_v A^-1 J_v^T)^-1`, `J_v` the top two rows of (3.9).
#[must_use]
pub fn lambda_v(p: &CasterParams, beta: f64, phi: f64) -> Matrix2<f64> {
    let l = Sym3::from_matrix(&lambda(p, beta, phi));
    l.schur_xy().to_matrix()
}

/// Rotational kinetic energy scalar of wheel `i` (thesis 4.14, 4.17):
/// `Lambda_w,i = (J_w A^-1 J_w^T)^-1` with `J_w = [1 0 1]`; independent of `beta`.
#[must_use]
pub fn lambda_w(p: &CasterParams, phi: f64) -> f64 {
    let (s, c) = phi.sin_cos();
    ModuleConstants::new(p).lambda_e(s, c).schur_z()
}

/// Augmented-object kinetic energy matrix of the base (thesis 4.9):
/// `Lambda_aug = sum_i Lambda_i(beta_i, phi_i)`.
#[must_use]
pub fn lambda_aug(p: &CasterParams, betas: &[f64], phis: &[f64]) -> Matrix3<f64> {
    wheel_sum(Matrix3::zeros(), betas, phis, |b, f| lambda(p, b, f))
}

/// `zero + sum_i f(beta_i, phi_i)`, summed in wheel order.
fn wheel_sum<T: std::ops::Add<Output = T>>(
    zero: T,
    betas: &[f64],
    phis: &[f64],
    f: impl Fn(f64, f64) -> T,
) -> T {
    betas
        .iter()
        .zip(phis)
        .map(|(&b, &phi)| f(b, phi))
        .fold(zero, |a, m| a + m)
}

/// Translational augmented matrix (thesis 4.19): `sum_i Lambda_v,i`.
#[must_use]
pub fn lambda_v_aug(p: &CasterParams, betas: &[f64], phis: &[f64]) -> Matrix2<f64> {
    wheel_sum(Matrix2::zeros(), betas, phis, |b, f| lambda_v(p, b, f))
}

/// Rotational augmented scalar (thesis 4.20): `sum_i Lambda_w,i`.
#[must_use]
pub fn lambda_w_aug(p: &CasterParams, phis: &[f64]) -> f64 {
    phis.iter().map(|&f| lambda_w(p, f)).sum()
}

/// Inertia ellipse of a translational kinetic energy matrix (thesis 4.21):
/// the curve `x^T Lambda x = 1`, principal directions along the eigenvectors
/// of `Lambda`, semi-axes `1/sqrt(lambda)` (major axis = smallest eigenvalue).
#[must_use]
pub fn inertia_ellipse(lambda: &Matrix2<f64>) -> Ellipse {
    Ellipse::from_symmetric(lambda, |l| 1.0 / l.sqrt())
}

//! Double-double arithmetic (about 106 bits) for the few evaluations whose
//! condition numbers the fast `f64` path cannot deliver to 1e-9 relative.
//!
//! For a small caster offset `b` (relative to `h`), the frame-{E} matrix
//! `Lambda^E = E_J^-T A E_J^-1` has entries of order `(h / b)^2` while the
//! translational matrix `Lambda_v` taken from it as a Schur complement is of
//! order `1 / b^2` in one direction only: the subtraction cancels about
//! `2 log10(h / b)` digits (at `b = 1e-8`, `h = 0.325`, kappa came out 14.408
//! instead of 13.638). Carried in double-double, the same formulas lose
//! those digits from 32 instead of 16. [`crate::objective::evaluate`] bounds
//! the error of its fast path per sample and recomputes only the samples
//! whose bound exceeds its tolerance here.

use std::ops::{Add, Div, Mul, Neg, Sub};

use crate::model::CasterParams;

/// An unevaluated sum `hi + lo` with `|lo| <= ulp(hi) / 2`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Dd {
    pub hi: f64,
    pub lo: f64,
}

#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

#[inline]
fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// Dekker's split of `a` into two halves of 26 bits (no fused multiply-add
/// needed, so the result is the same on every machine).
#[inline]
fn split(a: f64) -> (f64, f64) {
    let t = 134_217_729.0 * a; // 2^27 + 1
    let hi = t - (t - a);
    (hi, a - hi)
}

#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

impl Dd {
    /// The exact value of `x`.
    #[must_use]
    pub const fn from(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }

    /// Rounded to the nearest `f64`.
    #[must_use]
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    /// The square root (one Newton step on the `f64` root).
    #[must_use]
    pub fn sqrt(self) -> Dd {
        if self.hi <= 0.0 {
            return Dd::from(self.hi.sqrt());
        }
        let s = Dd::from(self.hi.sqrt());
        s + (self - s * s) / (s * 2.0)
    }
}

impl Add for Dd {
    type Output = Dd;
    #[inline]
    fn add(self, y: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, y.hi);
        let (t, f) = two_sum(self.lo, y.lo);
        let (s, e) = quick_two_sum(s, e + t);
        let (hi, lo) = quick_two_sum(s, e + f);
        Dd { hi, lo }
    }
}

impl Neg for Dd {
    type Output = Dd;
    #[inline]
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Sub for Dd {
    type Output = Dd;
    #[inline]
    fn sub(self, y: Dd) -> Dd {
        self + (-y)
    }
}

impl Mul for Dd {
    type Output = Dd;
    #[inline]
    fn mul(self, y: Dd) -> Dd {
        let (p, e) = two_prod(self.hi, y.hi);
        let (hi, lo) = quick_two_sum(p, e + (self.hi * y.lo + self.lo * y.hi));
        Dd { hi, lo }
    }
}

impl Mul<f64> for Dd {
    type Output = Dd;
    #[inline]
    fn mul(self, y: f64) -> Dd {
        self * Dd::from(y)
    }
}

impl Div for Dd {
    type Output = Dd;
    #[inline]
    fn div(self, y: Dd) -> Dd {
        let q1 = self.hi / y.hi;
        let r = self - y * q1;
        let q2 = r.hi / y.hi;
        let r = r - y * q2;
        let q3 = r.hi / y.hi;
        let (hi, lo) = quick_two_sum(q1, q2);
        Dd { hi, lo } + Dd::from(q3)
    }
}

/// A symmetric 3x3 matrix in double-double, upper triangle
/// `[xx, xy, xz, yy, yz, zz]`.
pub type Sym3Dd = [Dd; 6];

/// The joint-space inertia coefficients of [`crate::dynamics::InertiaCoeffs`]
/// in double-double: `(a11, hb, a22, a33, rh2)`.
#[derive(Clone, Copy, Debug)]
pub struct ModuleConstantsDd {
    a11: Dd,
    hb: Dd,
    a22: Dd,
    a33: Dd,
    rh2: Dd,
    b: Dd,
    r: Dd,
    h: Dd,
}

impl ModuleConstantsDd {
    /// The coefficients of (4.2) for the module `p` (the formulas of
    /// [`crate::dynamics::LinkInertias`]), from the exact parameters with
    /// double-double operations.
    #[must_use]
    pub fn new(p: &CasterParams) -> Self {
        let d = Dd::from;
        let twelfth = d(1.0) / d(12.0);
        let (b, r, h, t, w) = (d(p.b), d(p.r), d(p.h), d(p.t), d(p.w));
        let (m1, m2, m3) = (d(p.m1), d(p.m2), d(p.m3));
        let i1 = m1 * (r * r * 3.0 + t * t) * twelfth;
        let i2 = m2 * (b * b * 4.0 + r * r) * twelfth;
        let i3 = m3 * (h * h * 4.0 + w * w) * twelfth;
        let a33 = i3 + m3 * h * h * 0.25;
        ModuleConstantsDd {
            a11: i1 + i2 + a33 + m1 * r * r + (m2 + m3) * b * b,
            hb: m3 * h * b,
            a22: r * r * (m2 + m3),
            a33,
            rh2: m3 * r * h * 0.5,
            b,
            r,
            h,
        }
    }

    /// `Lambda^E(phi) = E_J^-T A E_J^-1` from `s = sin phi`, `c = cos phi`, as
    /// [`crate::opspace::ModuleConstants::lambda_e`] computes it.
    #[must_use]
    pub fn lambda_e(&self, s: f64, c: f64) -> Sym3Dd {
        let (sd, cd) = (Dd::from(s), Dd::from(c));
        let a11 = self.a11 + self.hb * cd;
        let a13 = self.a33 + self.hb * cd * 0.5;
        let a12 = -(self.rh2 * sd);
        let a = [[a11, a12, a13], [a12, self.a22, a12], [a13, a12, self.a33]];
        lambda_e_general(&a, self.b, self.r, self.h, s, c)
    }
}

/// `Lambda^E(phi) = E_J^-T A E_J^-1` of a caster with a general constant
/// joint-space inertia `a` (the physical model's `A_phys`, SPEC 7), from
/// `s = sin phi`, `c = cos phi`, with the rows of `E_J^-1` (3.10) of
/// [`crate::kinematics::b_inverse_rows`] at `beta = 0`, as
/// [`crate::opspace::lambda_e_general`] forms them, in double-double.
#[must_use]
pub fn lambda_e_general(a: &[[Dd; 3]; 3], b: Dd, r: Dd, h: Dd, s: f64, c: f64) -> Sym3Dd {
    let (s, c) = (Dd::from(s), Dd::from(c));
    let [k1, k2, k3] =
        crate::kinematics::b_inverse_rows((s, c), (s, c), h, Dd::from(1.0), |x| x / b, |x| x / r);
    let mut ak = [[Dd::default(); 3]; 3];
    for m in 0..3 {
        for (i, row) in a.iter().enumerate() {
            ak[i][m] = row[0] * k1[m] + row[1] * k2[m] + row[2] * k3[m];
        }
    }
    let e = |m: usize, n: usize| k1[m] * ak[0][n] + k2[m] * ak[1][n] + k3[m] * ak[2][n];
    [e(0, 0), e(0, 1), e(0, 2), e(1, 1), e(1, 2), e(2, 2)]
}

/// The Schur complement of `zz` (`Lambda_v` from `Lambda`) as
/// `(m0, u, v)`: `m0 I + [[u, v], [v, -u]]`.
#[must_use]
pub fn schur_xy(l: &Sym3Dd) -> [Dd; 3] {
    let [xx, xy, xz, yy, yz, zz] = *l;
    let sxx = xx - xz * xz / zz;
    let sxy = xy - xz * yz / zz;
    let syy = yy - yz * yz / zz;
    [(sxx + syy) * 0.5, (sxx - syy) * 0.5, sxy]
}

/// Condition number of `m0 I + [[u, v], [v, -u]]`: `lambda_max / lambda_min`
/// with `lambda_min = det / lambda_max`, so that nothing cancels in `f64`.
#[must_use]
pub fn kappa2(m: &[Dd; 3]) -> f64 {
    let [m0, u, v] = *m;
    let r2 = u * u + v * v;
    let hi = m0 + r2.sqrt();
    let det = m0 * m0 - r2;
    let lo = det / hi;
    crate::linalg::kappa_from(lo.to_f64(), hi.to_f64())
}

/// Condition number of a symmetric positive definite 3x3 matrix given in
/// double-double: `lambda_max(M) lambda_max(M^-1)`, each the largest
/// eigenvalue (accurate to rounding, for it is the largest) of an `f64`
/// rounding of `M` and of `M^-1` formed in double-double by the adjugate.
#[must_use]
pub fn kappa3(m: &Sym3Dd) -> f64 {
    use crate::linalg::{Sym3, cofactors};
    let (adj, det) = cofactors(*m);
    if det.hi.is_nan() || det.hi <= 0.0 || !det.hi.is_finite() {
        return f64::INFINITY;
    }
    let a = Sym3::from_array(m.map(Dd::to_f64));
    let inv = Sym3::from_array(adj.map(|x| (x / det).to_f64()));
    let hi = a.eigenvalues()[2];
    let inv_hi = inv.eigenvalues()[2];
    if hi > 0.0 && inv_hi > 0.0 && hi.is_finite() && inv_hi.is_finite() {
        hi * inv_hi
    } else {
        f64::INFINITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn double_double_carries_106_bits() {
        // (1 + 2^-60)^2 = 1 + 2^-59 + 2^-120: f64 loses 2^-59, Dd keeps it.
        let x = Dd::from(1.0) + Dd::from(2f64.powi(-60));
        let y = x * x - Dd::from(1.0);
        assert_eq!(y.to_f64(), 2f64.powi(-59));
        let third = Dd::from(1.0) / Dd::from(3.0);
        let back = third * 3.0 - Dd::from(1.0);
        assert!(back.to_f64().abs() < 1e-31, "{back:?}");
        let r = Dd::from(2.0).sqrt();
        assert!((r * r - Dd::from(2.0)).to_f64().abs() < 1e-31);
    }
}

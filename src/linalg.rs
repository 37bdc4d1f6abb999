//! Small fixed-size linear algebra of the models: symmetric 2x2 and 3x3
//! matrices ([`Sym2`], [`Sym3`]) with their closed-form eigenvalues,
//! inverses and rotations about `z`, the arrowhead form of a symmetric 3x3
//! matrix and Newton's method for its extreme eigenvalues ([`Arrowhead`]),
//! and symmetric 3x3 matrices whose entries are trigonometric polynomials
//! of degree three ([`Fourier3`], [`Harmonics`]).
//!
//! Nothing here knows a caster: the thesis's and SPEC's formulas that use
//! these types live in [`crate::opspace`], [`crate::physical`],
//! [`crate::objective`] and [`crate::capability`].

use std::ops::{Add, Mul, Sub};

use nalgebra::{Matrix2, Matrix3};

/// A symmetric 2x2 matrix `[[xx, xy], [xy, yy]]`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sym2 {
    pub xx: f64,
    pub xy: f64,
    pub yy: f64,
}

impl Sym2 {
    /// From a (symmetric) nalgebra matrix; the lower triangle is ignored.
    #[must_use]
    pub fn from_matrix(m: &Matrix2<f64>) -> Self {
        Sym2 {
            xx: m[(0, 0)],
            xy: m[(0, 1)],
            yy: m[(1, 1)],
        }
    }

    /// As an nalgebra matrix.
    #[must_use]
    pub fn to_matrix(&self) -> Matrix2<f64> {
        Matrix2::new(self.xx, self.xy, self.xy, self.yy)
    }

    /// Eigenvalues `(lambda_min, lambda_max)` in closed form: `m0 -+ |(u, v)|`
    /// with `m0 = tr/2`, `u = (xx - yy)/2`, `v = xy`.
    #[must_use]
    #[inline]
    pub fn eigenvalues(&self) -> (f64, f64) {
        let m0 = 0.5 * (self.xx + self.yy);
        let u = 0.5 * (self.xx - self.yy);
        let rad = (u * u + self.xy * self.xy).sqrt();
        (m0 - rad, m0 + rad)
    }

    /// Condition number `lambda_max / lambda_min` (thesis 2.1, 3.18) of a
    /// positive definite matrix; infinite when not positive definite.
    #[must_use]
    #[inline]
    pub fn kappa(&self) -> f64 {
        let (lo, hi) = self.eigenvalues();
        kappa_from(lo, hi)
    }

    /// `R(theta) M R(theta)^T` for the rotation by `theta`.
    #[must_use]
    pub fn rotated(&self, theta: f64) -> Sym2 {
        let (s, c) = theta.sin_cos();
        let r = Matrix2::new(c, -s, s, c);
        Sym2::from_matrix(&(r * self.to_matrix() * r.transpose()))
    }

    /// Sum of two matrices.
    #[must_use]
    pub fn add(&self, o: &Sym2) -> Sym2 {
        Sym2 {
            xx: self.xx + o.xx,
            xy: self.xy + o.xy,
            yy: self.yy + o.yy,
        }
    }

    /// Inverse (closed form).
    #[must_use]
    pub fn inverse(&self) -> Sym2 {
        let det = self.xx * self.yy - self.xy * self.xy;
        Sym2 {
            xx: self.yy / det,
            xy: -self.xy / det,
            yy: self.xx / det,
        }
    }
}

/// `hi / lo` for eigenvalues of a positive definite matrix, infinite otherwise.
/// Without a branch (the quotient is computed either way and selected), so
/// that the objective's sample loops that call it vectorise.
#[inline(always)]
#[must_use]
pub fn kappa_from(lo: f64, hi: f64) -> f64 {
    let ratio = hi / lo;
    if lo > 0.0 && lo.is_finite() && hi.is_finite() {
        ratio
    } else {
        f64::INFINITY
    }
}

/// A symmetric 3x3 matrix, upper triangle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sym3 {
    pub xx: f64,
    pub xy: f64,
    pub xz: f64,
    pub yy: f64,
    pub yz: f64,
    pub zz: f64,
}

impl Sym3 {
    /// From a (symmetric) matrix; the lower triangle is ignored.
    #[must_use]
    pub fn from_matrix(m: &Matrix3<f64>) -> Self {
        Sym3 {
            xx: m[(0, 0)],
            xy: m[(0, 1)],
            xz: m[(0, 2)],
            yy: m[(1, 1)],
            yz: m[(1, 2)],
            zz: m[(2, 2)],
        }
    }

    /// As an nalgebra matrix.
    #[must_use]
    pub fn to_matrix(&self) -> Matrix3<f64> {
        Matrix3::new(
            self.xx, self.xy, self.xz, self.xy, self.yy, self.yz, self.xz, self.yz, self.zz,
        )
    }

    /// The translational block reduced by the rotational coordinate (Schur
    /// complement of `zz`): the inverse of the top-left 2x2 block of `M^-1`.
    /// Applied to `Lambda` it gives `Lambda_v = (J_v A^-1 J_v^T)^-1` (4.13).
    #[must_use]
    #[inline]
    pub fn schur_xy(&self) -> Sym2 {
        let iz = 1.0 / self.zz;
        Sym2 {
            xx: self.xx - self.xz * self.xz * iz,
            xy: self.xy - self.xz * self.yz * iz,
            yy: self.yy - self.yz * self.yz * iz,
        }
    }

    /// The rotational entry reduced by the translational ones (Schur
    /// complement of the top-left block): the inverse of the `zz` entry of
    /// `M^-1`. Applied to `Lambda` it gives `Lambda_w = (J_w A^-1 J_w^T)^-1` (4.14).
    #[must_use]
    pub fn schur_z(&self) -> f64 {
        let t = Sym2 {
            xx: self.xx,
            xy: self.xy,
            yy: self.yy,
        }
        .inverse();
        self.zz
            - (self.xz * (t.xx * self.xz + t.xy * self.yz)
                + self.yz * (t.xy * self.xz + t.yy * self.yz))
    }

    /// `D M D` with `D = diag(1, 1, 1/l)`: makes forces and moments, linear
    /// and angular accelerations commensurate through a characteristic length.
    #[must_use]
    #[inline]
    pub fn scaled(&self, l: f64) -> Sym3 {
        let il = 1.0 / l;
        Sym3 {
            xz: self.xz * il,
            yz: self.yz * il,
            zz: self.zz * il * il,
            ..*self
        }
    }

    /// Eigenvalues, ascending, by cyclic Jacobi rotations: each rotation
    /// zeroes one off-diagonal entry exactly; sweeps stop when the
    /// off-diagonal part is below rounding relative to the diagonal (at most
    /// 10 sweeps, 3x3 needs 3 or 4). Accurate to a few ulps of the largest
    /// eigenvalue (for positive definite matrices, of each eigenvalue),
    /// allocation free and a fraction of the cost of a general solver.
    #[must_use]
    pub fn eigenvalues(&self) -> [f64; 3] {
        let mut a = [
            [self.xx, self.xy, self.xz],
            [self.xy, self.yy, self.yz],
            [self.xz, self.yz, self.zz],
        ];
        for _sweep in 0..10 {
            let off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
            let diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
            if off <= f64::EPSILON * f64::EPSILON * 1e-2 * diag || off == 0.0 {
                break;
            }
            for (p, q, r) in [(0, 1, 2), (0, 2, 1), (1, 2, 0)] {
                let apq = a[p][q];
                if apq == 0.0 {
                    continue;
                }
                let tau = (a[q][q] - a[p][p]) / (2.0 * apq);
                let t = tau.signum() / (tau.abs() + (1.0 + tau * tau).sqrt());
                let t = if tau == 0.0 { 1.0 } else { t };
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = t * c;
                a[p][p] -= t * apq;
                a[q][q] += t * apq;
                a[p][q] = 0.0;
                a[q][p] = 0.0;
                let (arp, arq) = (a[r][p], a[r][q]);
                a[r][p] = c * arp - s * arq;
                a[p][r] = a[r][p];
                a[r][q] = s * arp + c * arq;
                a[q][r] = a[r][q];
            }
        }
        let mut ev = [a[0][0], a[1][1], a[2][2]];
        ev.sort_by(f64::total_cmp);
        ev
    }

    /// The entries in the order `xx, xy, xz, yy, yz, zz`.
    #[must_use]
    #[inline(always)]
    pub fn to_array(&self) -> [f64; 6] {
        [self.xx, self.xy, self.xz, self.yy, self.yz, self.zz]
    }

    /// From the entries in the order of [`Sym3::to_array`].
    #[must_use]
    #[inline(always)]
    pub fn from_array([xx, xy, xz, yy, yz, zz]: [f64; 6]) -> Self {
        Sym3 {
            xx,
            xy,
            xz,
            yy,
            yz,
            zz,
        }
    }

    /// The inverse by the adjugate ([`cofactors`]); `None` unless the
    /// determinant is finite and `> 0` (for a symmetric matrix that is
    /// positive definite or has two negative eigenvalues: callers that need
    /// positive definiteness check it with [`Sym3::is_positive_definite`]).
    #[must_use]
    #[inline]
    pub fn inverse(&self) -> Option<Sym3> {
        let (c, det) = cofactors(self.to_array());
        if !(det > 0.0 && det.is_finite()) {
            return None;
        }
        let id = 1.0 / det;
        Some(Sym3::from_array(c.map(|x| x * id)))
    }

    /// Sylvester's criterion: every leading principal minor (`xx`, the
    /// top-left 2x2 determinant, the determinant) finite and `> 0`.
    #[must_use]
    #[inline]
    pub fn is_positive_definite(&self) -> bool {
        let (c, det) = cofactors(self.to_array());
        self.xx > 0.0 && c[5] > 0.0 && det > 0.0 && det.is_finite()
    }

    /// The product `M v`.
    #[must_use]
    #[inline(always)]
    pub fn mul_vec(&self, v: [f64; 3]) -> [f64; 3] {
        [
            self.xx * v[0] + self.xy * v[1] + self.xz * v[2],
            self.xy * v[0] + self.yy * v[1] + self.yz * v[2],
            self.xz * v[0] + self.yz * v[1] + self.zz * v[2],
        ]
    }

    /// `T M T^T` with `T = blockdiag(Rot(-beta), 1)` ([`rotated_z`]): a
    /// frame-{E} matrix of the wheel at `beta` seen in {B} (thesis 4.8,
    /// SPEC 1), from `cos beta`, `sin beta`, `cos 2 beta`, `sin 2 beta`.
    #[must_use]
    #[inline(always)]
    pub fn rotated(&self, cb: f64, sb: f64, c2: f64, s2: f64) -> Sym3 {
        Sym3::from_array(rotated_z(self.to_array(), cb, sb, c2, s2))
    }

    /// Condition number `lambda_max / lambda_min` (SPEC 2).
    #[must_use]
    pub fn kappa(&self) -> f64 {
        if !(self.xx.is_finite()
            && self.xy.is_finite()
            && self.xz.is_finite()
            && self.yy.is_finite()
            && self.yz.is_finite()
            && self.zz.is_finite())
        {
            return f64::INFINITY;
        }
        let ev = self.eigenvalues();
        kappa_from(ev[0], ev[2])
    }
}

/// The cofactors of a symmetric 3x3 matrix `[xx, xy, xz, yy, yz, zz]` in
/// the same order (the adjugate, which is symmetric too) and its
/// determinant `xx c_xx + xy c_xy + xz c_xz`, so that `M^-1 = adj / det`.
/// Generic so that the double-double fallback (`crate::exact`) forms them
/// with the same operations.
#[must_use]
#[inline(always)]
pub fn cofactors<T>([xx, xy, xz, yy, yz, zz]: [T; 6]) -> ([T; 6], T)
where
    T: Copy + Add<Output = T> + Sub<Output = T> + Mul<Output = T>,
{
    let c_xx = yy * zz - yz * yz;
    let c_xy = xz * yz - xy * zz;
    let c_xz = xy * yz - xz * yy;
    let c_yy = xx * zz - xz * xz;
    let c_yz = xy * xz - xx * yz;
    let c_zz = xx * yy - xy * xy;
    let det = xx * c_xx + xy * c_xy + xz * c_xz;
    ([c_xx, c_xy, c_xz, c_yy, c_yz, c_zz], det)
}

/// `T M T^T` with `T = blockdiag(Rot(-beta), 1)` for a symmetric 3x3
/// matrix `[xx, xy, xz, yy, yz, zz]`, from `cos beta`, `sin beta`,
/// `cos 2 beta`, `sin 2 beta`: with `m0 = (xx + yy) / 2`, `u = (xx - yy) / 2`,
/// the pair `(u, xy)` turns by `-2 beta`, `(xz, yz)` by `-beta`, and `m0`,
/// `zz` stay. Generic so that the double-double fallback turns its
/// matrices with the same operations.
#[must_use]
#[inline(always)]
pub fn rotated_z<T>([xx, xy, xz, yy, yz, zz]: [T; 6], cb: T, sb: T, c2: T, s2: T) -> [T; 6]
where
    T: Copy + Add<Output = T> + Sub<Output = T> + Mul<Output = T> + Mul<f64, Output = T>,
{
    let m0 = (xx + yy) * 0.5;
    let u = (xx - yy) * 0.5;
    let u2 = u * c2 + xy * s2;
    let v2 = xy * c2 - u * s2;
    [
        m0 + u2,
        v2,
        xz * cb + yz * sb,
        m0 - u2,
        yz * cb - xz * sb,
        zz,
    ]
}

/// `cos n phi`, `sin n phi` for `n = 1, 2, 3`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Harmonics {
    pub c: [f64; 3],
    pub s: [f64; 3],
}

impl Harmonics {
    /// From `cos phi`, `sin phi` by the multiple-angle formulas.
    #[must_use]
    #[inline(always)]
    pub fn from_cs(c: f64, s: f64) -> Self {
        let c2 = 2.0 * c * c - 1.0;
        let s2 = 2.0 * s * c;
        Harmonics {
            c: [c, c2, c2 * c - s2 * s],
            s: [s, s2, s2 * c + c2 * s],
        }
    }
}

/// Relative step below which [`Arrowhead::newton`] counts an iterate as
/// converged (`4 eps`).
pub const NEWTON_TOLERANCE: f64 = 4.0 * f64::EPSILON;

/// A symmetric 3x3 matrix turned into arrowhead form by the rotation about
/// `z` that diagonalises its top-left block: `[[d1, 0, q1], [0, d2, q2],
/// [q1, q2, z]]` with `d1,2 = m0 +- |(u, v)|` and `q = Rot(theta) (xz, yz)`,
/// carried as `p1 = q1^2`, `p2 = q2^2`. Same eigenvalues as the matrix.
///
/// Its extreme eigenvalues are the outer roots of the characteristic
/// function in product form, `g(x) = (d1 - x)(d2 - x)(z - x) - p1 (d2 - x) -
/// p2 (d1 - x)`: `g` is convex below `tr / 3` and concave above, so Newton's
/// method from a lower bound rises to `lambda_min` and from an upper bound
/// falls to `lambda_max` without overshooting ([`Arrowhead::bounds`],
/// [`Arrowhead::newton`]). Near either root the product form is computed to
/// `O(eps lambda_max)`, so the roots are as accurate as a backward-stable
/// solver's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arrowhead {
    pub d1: f64,
    pub d2: f64,
    pub z: f64,
    pub p1: f64,
    pub p2: f64,
}

impl Arrowhead {
    /// The arrowhead form of `m`.
    #[must_use]
    #[inline(always)]
    pub fn of(m: &Sym3) -> Self {
        let m0 = 0.5 * (m.xx + m.yy);
        let u = 0.5 * (m.xx - m.yy);
        let v = m.xy;
        let rho = (u * u + v * v).sqrt();
        // (cos 2 theta, sin 2 theta) of the eigenvector of d1, then the half
        // angle without cancellation.
        let (c2, s2) = if rho > 0.0 {
            (u / rho, v / rho)
        } else {
            (1.0, 0.0)
        };
        let ct_a = (0.5 * (1.0 + c2)).sqrt();
        let st_b = (0.5 * (1.0 - c2)).sqrt();
        let (ct, st) = if c2 >= 0.0 {
            (ct_a, s2 / (2.0 * ct_a))
        } else {
            (s2 / (2.0 * st_b), st_b)
        };
        let q1 = ct * m.xz + st * m.yz;
        let q2 = ct * m.yz - st * m.xz;
        Arrowhead {
            d1: m0 + rho,
            d2: m0 - rho,
            z: m.zz,
            p1: q1 * q1,
            p2: q2 * q2,
        }
    }

    /// A lower bound on `lambda_min` and an upper bound on `lambda_max`: the
    /// eigenvalues of `[[d2, |q|], [|q|, z]]` and `[[d1, |q|], [|q|, z]]`
    /// (replacing `d1` by `d2`, or `d2` by `d1`, bounds the matrix below or
    /// above in the Loewner order, and the bounding matrices have those
    /// eigenvalues and `d2` or `d1`); both exact when `d1 = d2`.
    #[must_use]
    #[inline(always)]
    pub fn bounds(&self) -> (f64, f64) {
        let qn2 = self.p1 + self.p2;
        let (hl, hh) = (0.5 * (self.d2 - self.z), 0.5 * (self.d1 - self.z));
        (
            0.5 * (self.d2 + self.z) - (hl * hl + qn2).sqrt(),
            0.5 * (self.d1 + self.z) + (hh * hh + qn2).sqrt(),
        )
    }

    /// `g(x)` and `g'(x)` in product form.
    #[inline(always)]
    fn g(&self, x: f64) -> (f64, f64) {
        let (ea, eb, ec) = (self.d1 - x, self.d2 - x, self.z - x);
        (
            ea * eb * ec - self.p1 * eb - self.p2 * ea,
            self.p1 + self.p2 - (eb * ec + ea * ec + ea * eb),
        )
    }

    /// One Newton step from `lo <= lambda_min` and `hi >= lambda_max`.
    /// Interlacing (`lambda_min <= min(d2, z)`, `lambda_max >= max(d1, z)`)
    /// and the direction of exact steps keep each iterate on its side: a step
    /// that rounding has spoilt (where `g'` is lost in rounding, two
    /// eigenvalues agree to about `eps lambda_max`, and the cap or floor is
    /// that close to the root) is cut there; `min`/`max` also drop a NaN.
    #[must_use]
    #[inline(always)]
    pub fn newton(&self, lo: f64, hi: f64) -> (f64, f64) {
        let step = |x: f64| {
            let (g, gp) = self.g(x);
            if g == 0.0 { 0.0 } else { g / gp }
        };
        let nl = (lo - step(lo)).min(self.d2.min(self.z)).max(lo);
        let nh = (hi - step(hi)).max(self.d1.max(self.z)).min(hi);
        (nl, nh)
    }

    /// `(lambda_min, lambda_max)` by [`Arrowhead::newton`] from
    /// [`Arrowhead::bounds`], or `None` when the iteration has not settled
    /// (to [`NEWTON_TOLERANCE`]) within `passes` steps or is not finite
    /// (a NaN entry gives `None`, never a number).
    #[must_use]
    pub fn extreme_eigenvalues(&self, passes: usize) -> Option<(f64, f64)> {
        let entries = [self.d1, self.d2, self.z, self.p1, self.p2];
        if !entries.iter().all(|x| x.is_finite()) {
            return None;
        }
        let (mut lo, mut hi) = self.bounds();
        for _ in 0..passes {
            let (nl, nh) = self.newton(lo, hi);
            let settled = (nl - lo).abs() <= NEWTON_TOLERANCE * lo.abs()
                && (hi - nh).abs() <= NEWTON_TOLERANCE * hi.abs();
            (lo, hi) = (nl, nh);
            if settled {
                return (lo.is_finite() && hi.is_finite()).then_some((lo, hi));
            }
        }
        None
    }
}

/// A symmetric 3x3 matrix whose entries are trigonometric polynomials of
/// degree three in an angle `x`: each entry is `[c0, c1, s1, c2, s2, c3, s3]`
/// of `c0 + sum_(n=1..3) (c_n cos n x + s_n sin n x)`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Fourier3 {
    pub xx: [f64; 7],
    pub xy: [f64; 7],
    pub xz: [f64; 7],
    pub yy: [f64; 7],
    pub yz: [f64; 7],
    pub zz: [f64; 7],
}

impl Fourier3 {
    /// The polynomial through the values `f(sin x_j, cos x_j)` at the eight
    /// angles `x_j = 2 pi j / 8`: the 8-point discrete Fourier transform
    /// `c0 = sum_j f_j / 8`, `c_n = sum_j f_j cos n x_j / 4`,
    /// `s_n = sum_j f_j sin n x_j / 4` (`n = 1, 2, 3`), summed in `j` order.
    /// Exact (to rounding) when every entry of `f` is a trigonometric
    /// polynomial of degree at most three, for then no harmonic aliases
    /// onto another.
    #[must_use]
    pub fn interpolate(f: impl Fn(f64, f64) -> Sym3) -> Fourier3 {
        let mut o = Fourier3::default();
        for j in 0..8 {
            let (s, c) = (std::f64::consts::TAU * j as f64 / 8.0).sin_cos();
            let h = Harmonics::from_cs(c, s);
            let m = f(s, c);
            let values = [m.xx, m.xy, m.xz, m.yy, m.yz, m.zz];
            for (a, v) in o.entries_mut().into_iter().zip(values) {
                a[0] += v / 8.0;
                for n in 0..3 {
                    a[1 + 2 * n] += v * h.c[n] / 4.0;
                    a[2 + 2 * n] += v * h.s[n] / 4.0;
                }
            }
        }
        o
    }

    /// The entries in the order `xx, xy, xz, yy, yz, zz`.
    #[must_use]
    pub fn entries(&self) -> [&[f64; 7]; 6] {
        [&self.xx, &self.xy, &self.xz, &self.yy, &self.yz, &self.zz]
    }

    /// The entries, mutable, in the order of [`Fourier3::entries`].
    pub fn entries_mut(&mut self) -> [&mut [f64; 7]; 6] {
        [
            &mut self.xx,
            &mut self.xy,
            &mut self.xz,
            &mut self.yy,
            &mut self.yz,
            &mut self.zz,
        ]
    }

    /// The matrix at the angle with harmonics `h`.
    #[must_use]
    #[inline(always)]
    pub fn at(&self, h: &Harmonics) -> Sym3 {
        Sym3 {
            xx: Fourier3::entry(&self.xx, h),
            xy: Fourier3::entry(&self.xy, h),
            xz: Fourier3::entry(&self.xz, h),
            yy: Fourier3::entry(&self.yy, h),
            yz: Fourier3::entry(&self.yz, h),
            zz: Fourier3::entry(&self.zz, h),
        }
    }

    /// One entry's polynomial `a` at the angle with harmonics `h`.
    #[must_use]
    #[inline(always)]
    pub fn entry(a: &[f64; 7], h: &Harmonics) -> f64 {
        a[0] + a[1] * h.c[0]
            + a[2] * h.s[0]
            + a[3] * h.c[1]
            + a[4] * h.s[1]
            + a[5] * h.c[2]
            + a[6] * h.s[2]
    }

    /// `M(x - beta)` as a polynomial in `x`, from `cos n beta`, `sin n beta`
    /// in `hb`: `cos n (x - beta) = cos nx cos n beta + sin nx sin n beta`,
    /// `sin n (x - beta) = sin nx cos n beta - cos nx sin n beta`.
    #[must_use]
    pub fn delayed(&self, hb: &Harmonics) -> Fourier3 {
        let d = |a: &[f64; 7]| {
            let mut o = [a[0], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
            for n in 0..3 {
                let (c, s) = (a[1 + 2 * n], a[2 + 2 * n]);
                let (cn, sn) = (hb.c[n], hb.s[n]);
                o[1 + 2 * n] = c * cn - s * sn;
                o[2 + 2 * n] = c * sn + s * cn;
            }
            o
        };
        Fourier3 {
            xx: d(&self.xx),
            xy: d(&self.xy),
            xz: d(&self.xz),
            yy: d(&self.yy),
            yz: d(&self.yz),
            zz: d(&self.zz),
        }
    }

    /// `T M T^T` with `T = blockdiag(Rot(-beta), 1)`: a frame-{E} matrix of
    /// the wheel at `beta` in {B}, from `cos beta`, `sin beta`, `cos 2 beta`,
    /// `sin 2 beta` (`(xx - yy) / 2, xy` turn by `-2 beta`, `(xz, yz)` by `-beta`).
    #[must_use]
    pub fn rotated(&self, cb: f64, sb: f64, c2: f64, s2: f64) -> Fourier3 {
        let mut o = Fourier3::default();
        for t in 0..7 {
            let m = [
                self.xx[t], self.xy[t], self.xz[t], self.yy[t], self.yz[t], self.zz[t],
            ];
            let r = rotated_z(m, cb, sb, c2, s2);
            for (a, x) in o.entries_mut().into_iter().zip(r) {
                a[t] = x;
            }
        }
        o
    }

    /// Adds `other` term by term.
    pub fn add(&mut self, other: &Fourier3) {
        for (a, b) in [
            (&mut self.xx, &other.xx),
            (&mut self.xy, &other.xy),
            (&mut self.xz, &other.xz),
            (&mut self.yy, &other.yy),
            (&mut self.yz, &other.yz),
            (&mut self.zz, &other.zz),
        ] {
            for (x, y) in a.iter_mut().zip(b) {
                *x += y;
            }
        }
    }

    /// Adds a constant matrix.
    pub fn add_constant(&mut self, m: &Sym3) {
        self.xx[0] += m.xx;
        self.xy[0] += m.xy;
        self.xz[0] += m.xz;
        self.yy[0] += m.yy;
        self.yz[0] += m.yz;
        self.zz[0] += m.zz;
    }

    /// `D M D` with `D = diag(1, 1, 1/l)` (see [`Sym3::scaled`]).
    #[must_use]
    pub fn scaled(&self, l: f64) -> Fourier3 {
        let il = 1.0 / l;
        let mut o = *self;
        for t in 0..7 {
            o.xz[t] *= il;
            o.yz[t] *= il;
            o.zz[t] *= il * il;
        }
        o
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Jacobi eigenvalues agree with nalgebra's symmetric eigensolver, also
    /// for nearly degenerate and badly scaled matrices.
    #[test]
    fn sym3_eigenvalues_match_nalgebra() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut rnd = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for case in 0..2000 {
            let scale = 10f64.powi((case % 9) as i32 - 4);
            let spread = [1.0, 1e-3, 1e-8, 0.0][case % 4];
            // Q diag(l) Q^T with l near-degenerate for some cases.
            let q = nalgebra::Rotation3::new(nalgebra::Vector3::new(
                rnd() * 3.0,
                rnd() * 3.0,
                rnd() * 3.0,
            ));
            let l = nalgebra::Vector3::new(1.0 + spread * rnd(), 1.0 + spread * rnd(), 2.0 + rnd())
                * scale;
            let m = q.matrix() * nalgebra::Matrix3::from_diagonal(&l) * q.matrix().transpose();
            let s = Sym3::from_matrix(&m);
            let ours = s.eigenvalues();
            let mut theirs: Vec<f64> = s
                .to_matrix()
                .symmetric_eigenvalues()
                .iter()
                .cloned()
                .collect();
            theirs.sort_by(f64::total_cmp);
            let big = theirs[2].abs();
            for k in 0..3 {
                assert!(
                    (ours[k] - theirs[k]).abs() <= 1e-13 * big,
                    "case {case}: {ours:?} vs {theirs:?}"
                );
            }
            let kappa = theirs[2] / theirs[0];
            assert!((s.kappa() - kappa).abs() <= 1e-12 * kappa, "case {case}");
        }
        assert_eq!(Sym3::default().eigenvalues(), [0.0; 3]);
        assert_eq!(
            Sym3 {
                xx: 2.0,
                yy: 2.0,
                zz: 2.0,
                ..Default::default()
            }
            .kappa(),
            1.0
        );
    }

    /// A reproducible stream of numbers in `[-1, 1)` (xorshift).
    fn stream(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        }
    }

    /// A random symmetric positive definite matrix with eigenvalues in
    /// `[0.5, 3.5]`.
    fn spd(rnd: &mut impl FnMut() -> f64) -> Matrix3<f64> {
        let q = nalgebra::Rotation3::new(nalgebra::Vector3::new(
            rnd() * 3.0,
            rnd() * 3.0,
            rnd() * 3.0,
        ));
        let l = nalgebra::Vector3::new(2.0 + 1.5 * rnd(), 2.0 + 1.5 * rnd(), 2.0 + 1.5 * rnd());
        q.matrix() * Matrix3::from_diagonal(&l) * q.matrix().transpose()
    }

    /// The cofactors are the adjugate (`adj M M = det M I`) and the
    /// determinant is nalgebra's; the inverse is nalgebra's and `None` where
    /// the determinant is not positive and finite.
    #[test]
    fn cofactors_and_inverse_match_nalgebra() {
        let mut rnd = stream(0x9e37_79b9_7f4a_7c15);
        for case in 0..500 {
            // Symmetric, not always definite: det of either sign.
            let g = Matrix3::from_fn(|_, _| rnd() * 2.0);
            let m = g + g.transpose();
            let s = Sym3::from_matrix(&m);
            let (adj, det) = cofactors(s.to_array());
            let adj = Sym3::from_array(adj).to_matrix();
            let scale = m.norm().powi(3);
            assert!(
                (det - m.determinant()).abs() <= 1e-13 * scale,
                "case {case}"
            );
            assert!(
                (adj * m - Matrix3::identity() * det).norm() <= 1e-13 * scale,
                "case {case}"
            );
            match s.inverse() {
                Some(inv) => {
                    assert!(det > 0.0, "case {case}");
                    let theirs = m.try_inverse().expect("invertible");
                    assert!(
                        (inv.to_matrix() * m - Matrix3::identity()).norm()
                            <= 1e-10 * theirs.norm() * m.norm(),
                        "case {case}"
                    );
                }
                None => assert!(det <= 0.0, "case {case}: det {det}"),
            }
            let p = spd(&mut rnd);
            let ours = Sym3::from_matrix(&p).inverse().expect("SPD").to_matrix();
            let theirs = p.try_inverse().expect("SPD");
            assert!(
                (ours - theirs).norm() <= 1e-14 * theirs.norm(),
                "case {case}"
            );
        }
        let m = Matrix3::new(4.0, 0.7, -0.3, 0.7, 3.0, 0.2, -0.3, 0.2, 0.9);
        let (adj, det) = cofactors(Sym3::from_matrix(&m).to_array());
        // By hand: det = 4 (2.7 - 0.04) - 0.7 (0.63 + 0.06) - 0.3 (0.14 + 0.9).
        assert!((det - 9.845).abs() <= 1e-13);
        assert!((adj[0] - 2.66).abs() <= 1e-14 && (adj[5] - 11.51).abs() <= 1e-14);
        assert!(Sym3::default().inverse().is_none());
        let two_negative = Sym3 {
            xx: -1.0,
            yy: -2.0,
            zz: 3.0,
            ..Sym3::default()
        };
        assert_eq!(two_negative.inverse().map(|i| i.yy), Some(-0.5));
        let nan = Sym3 {
            xy: f64::NAN,
            ..two_negative
        };
        assert!(nan.inverse().is_none());
    }

    /// Sylvester's criterion against the eigenvalues, and at its edges.
    #[test]
    fn positive_definite_by_sylvester() {
        let mut rnd = stream(0x2545_f491_4f6c_dd1d);
        for case in 0..500 {
            let g = Matrix3::from_fn(|_, _| rnd());
            let m = g + g.transpose() + Matrix3::identity() * (1.5 * rnd());
            let ev = m.symmetric_eigenvalues();
            let lo = ev.min();
            if lo.abs() > 1e-9 {
                assert_eq!(
                    Sym3::from_matrix(&m).is_positive_definite(),
                    lo > 0.0,
                    "case {case}: {ev:?}"
                );
            }
        }
        let d = |xx: f64, yy: f64, zz: f64| Sym3 {
            xx,
            yy,
            zz,
            ..Sym3::default()
        };
        assert!(d(1.0, 2.0, 3.0).is_positive_definite());
        assert!(!d(-1.0, -2.0, 3.0).is_positive_definite()); // det > 0, xx < 0
        assert!(!d(1.0, -2.0, -3.0).is_positive_definite()); // det > 0, 2x2 minor < 0
        assert!(!d(1.0, 2.0, 0.0).is_positive_definite()); // det = 0
        assert!(!d(1.0, 2.0, f64::INFINITY).is_positive_definite());
        assert!(!d(f64::NAN, 2.0, 3.0).is_positive_definite());
        // The leading 2x2 minor decides: xx yy - xy^2 = 0 here.
        let s = Sym3 {
            xy: 1.0,
            ..d(1.0, 1.0, 1.0)
        };
        assert!(!s.is_positive_definite());
        // Here the determinant is -(xz - yz)^2 < 0 but rounds to a positive
        // number; the 2x2 minor, exactly 0, still says no.
        let rounded = Sym3 {
            xy: 1.0,
            xz: 1.813_589_493_222_744_8,
            yz: 1.813_590_367_009_101,
            ..d(1.0, 1.0, 9_476_640_685_633_228.0)
        };
        assert!(cofactors(rounded.to_array()).1 > 0.0);
        assert!(rounded.inverse().is_some());
        assert!(!rounded.is_positive_definite());
    }

    /// `D M D` with `D = diag(1, 1, 1/l)`.
    #[test]
    fn scaled_divides_the_rotational_row_and_column() {
        let m = Sym3 {
            xx: 1.0,
            xy: 2.0,
            xz: 3.0,
            yy: 4.0,
            yz: 5.0,
            zz: 6.0,
        };
        let want = Sym3 {
            xz: 1.5,
            yz: 2.5,
            zz: 1.5,
            ..m
        };
        assert_eq!(m.scaled(2.0), want);
        let mut f = Fourier3::default();
        f.add_constant(&m);
        assert_eq!(f.scaled(2.0).entries().map(|a| a[0]), want.to_array());
    }

    /// `rotated` is `T M T^T` with `T = blockdiag(Rot(-beta), 1)`, the
    /// product `M v` nalgebra's, and `Fourier3::rotated` turns every
    /// coefficient the same way.
    #[test]
    fn rotation_about_z_is_the_congruence() {
        let mut rnd = stream(0x1234_5678_9abc_def1);
        for case in 0..500 {
            let m = spd(&mut rnd) + Matrix3::from_fn(|i, j| if i == j { 0.0 } else { rnd() });
            let m = (m + m.transpose()) * 0.5;
            let beta = rnd() * 4.0;
            let (sb, cb) = beta.sin_cos();
            let (s2, c2) = (2.0 * beta).sin_cos();
            let t = Matrix3::new(cb, sb, 0.0, -sb, cb, 0.0, 0.0, 0.0, 1.0);
            let theirs = t * m * t.transpose();
            let ours = Sym3::from_matrix(&m).rotated(cb, sb, c2, s2).to_matrix();
            assert!((ours - theirs).norm() <= 1e-14 * m.norm(), "case {case}");
            let v = [rnd(), rnd(), rnd()];
            let mv = m * nalgebra::Vector3::from(v);
            let ours = Sym3::from_matrix(&m).mul_vec(v);
            for k in 0..3 {
                assert!((ours[k] - mv[k]).abs() <= 1e-14 * m.norm(), "case {case}");
            }
        }
        // A quarter turn swaps xx and yy, flips xy, and turns (xz, yz).
        let m = Sym3 {
            xx: 1.0,
            xy: 0.25,
            xz: 0.5,
            yy: 3.0,
            yz: -2.0,
            zz: 7.0,
        };
        let r = m.rotated(0.0, 1.0, -1.0, 0.0);
        assert_eq!(
            r,
            Sym3 {
                xx: 3.0,
                xy: -0.25,
                xz: -2.0,
                yy: 1.0,
                yz: -0.5,
                zz: 7.0,
            }
        );
        let mut f = Fourier3::default();
        for (k, a) in f.entries_mut().into_iter().enumerate() {
            for (t, x) in a.iter_mut().enumerate() {
                *x = (k * 7 + t) as f64 - 20.0;
            }
        }
        let (sb, cb) = 0.7f64.sin_cos();
        let (s2, c2) = 1.4f64.sin_cos();
        let fr = f.rotated(cb, sb, c2, s2);
        for t in 0..7 {
            let col = |g: &Fourier3| Sym3::from_array(g.entries().map(|a| a[t]));
            assert_eq!(col(&fr), col(&f).rotated(cb, sb, c2, s2), "term {t}");
        }
    }

    /// The 8-point transform recovers every coefficient of a degree-3
    /// polynomial, and the series agrees with it at other angles.
    #[test]
    fn interpolate_recovers_degree_three_polynomials() {
        let mut rnd = stream(0x0ddb_1a5e_5bad_5eed);
        for case in 0..200 {
            let mut want = Fourier3::default();
            for a in want.entries_mut() {
                for x in a.iter_mut() {
                    *x = rnd() * 10.0;
                }
            }
            let got = Fourier3::interpolate(|s, c| want.at(&Harmonics::from_cs(c, s)));
            for (g, w) in got.entries().into_iter().zip(want.entries()) {
                for t in 0..7 {
                    assert!((g[t] - w[t]).abs() <= 1e-13, "case {case}: {g:?} vs {w:?}");
                }
            }
            let x = rnd() * 3.0;
            let h = Harmonics::from_cs(x.cos(), x.sin());
            let (a, b) = (got.at(&h).to_array(), want.at(&h).to_array());
            for k in 0..6 {
                assert!((a[k] - b[k]).abs() <= 1e-12, "case {case}");
            }
        }
        // One term each: the coefficient lands in its own slot.
        let got = Fourier3::interpolate(|s, c| {
            let h = Harmonics::from_cs(c, s);
            Sym3 {
                xx: 2.0,
                xy: 3.0 * h.s[2],
                xz: -h.c[1],
                yy: 0.5 * h.c[0],
                yz: 4.0 * h.s[0],
                zz: -1.5 * h.s[1],
            }
        });
        let expect = [
            [2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3.0],
            [0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0],
            [0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, -1.5, 0.0, 0.0],
        ];
        for (g, w) in got.entries().into_iter().zip(&expect) {
            for t in 0..7 {
                assert!((g[t] - w[t]).abs() <= 1e-15, "{g:?} vs {w:?}");
            }
        }
    }
}

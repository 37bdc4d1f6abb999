//! Acceleration capability and tipping of the base (SPEC 8), and the
//! inertia-matching fact of SPEC 9.
//!
//! At rest the base obeys `Lambda_aug x_ddot = F` (SPEC 8), with the wrench
//! at the base centre `F = sum_i (B_J_i^-1)^T (0, tau_rho,i, tau_phi,i)` and
//! the joint torques from the motor torques through the transmission,
//! `tau_rho = eta_d G_drive tau_d`, `tau_phi = eta_s G_steer tau_s + eta_d C tau_d`,
//! `|tau_d| <= T_d`, `|tau_s| <= T_s` (peak torques). The reachable
//! accelerations form the zonotope `Z = { sum_j lambda_j a_j : |lambda_j| <= 1 }`
//! with the `2N` generators (one per motor at its peak torque)
//!
//! ```text
//! drive motor of wheel i:  a = Lambda_aug^-1 (B_J_i^-1)^T (0, eta_d G_drive T_d, eta_d C T_d)
//! steer motor of wheel i:  a = Lambda_aug^-1 (B_J_i^-1)^T (0, 0, eta_s G_steer T_s)
//! ```
//!
//! Every pair of generators with `n = a_j x a_l != 0` gives the bound
//! `|n . x| <= d_jl = sum_m |n . a_m|`, and these are all the faces of `Z`.
//! Hence, at one steering sample (SPEC 8):
//!
//! - `linear_min` = `min_jl d_jl / |(n_x, n_y)|` [m/s^2], the radius of the
//!   largest disc of planar accelerations (`theta_ddot = 0`) inside `Z`;
//! - `angular_min` = `min_jl d_jl / |n_z|` [rad/s^2];
//! - `linear_along` = `min_jl d_jl / |n . (cos a_k, -sin a_k, 0)|` [m/s^2].
//!
//! Numerical facts the code relies on (see [`sample_from_generators`]):
//!
//! - For *any* `n != 0`, `max_{x in Z} n . x = sum_m |n . a_m|` (the support
//!   function of a zonotope), so every pair, facet or not, gives a valid
//!   outer bound: `d_jl / |(n_x, n_y)|` is never below the true radius. The
//!   minimum over a superset of the facet normals is therefore exact, and a
//!   normal polluted by rounding (a nearly parallel pair) can only raise its
//!   own value, never lower the minimum.
//! - A pair whose cross product is zero (parallel generators, or a zero
//!   generator) bounds nothing and is skipped; so is a pair with
//!   `|n| <= 1e-12 |a_j| |a_l|` (parallel to rounding): such a face is
//!   thinner than `1e-12` relative, and skipping it moves the result by as much.
//! - A face with `(n_x, n_y) = 0` is horizontal: it does not bound planar
//!   accelerations (`d / 0 = +inf`), likewise `n_z = 0` for `angular_min`
//!   and `n . u = 0` for `linear_along`.
//! - Generators that do not span `R^3` (every `d_jl`, a sum of triple
//!   products, below `1e-12 max |a|^3`) give 0 for all three values (SPEC 8).
//!
//! Layout: this file holds the transmission, the generators and the
//! per-sample values; `heading` the same values in `O(N^2)` at heading
//! samples (where all wheels roll the same way); [`design`] samples a design over the steering
//! patterns of SPEC 2 (with the symmetry shortcuts proved in its docs);
//! [`tipping`] the tip-over limit; [`rest`] what the motors can do to the
//! base at rest (SPEC 11.3: `linear_max`, `tip_ratio`, `slip_ratio`, `safe`); [`section`] the polygon of planar
//! accelerations for `capability.svg`; [`matching`] SPEC 9's one-axis
//! inertia matching.

pub mod assess;
pub mod design;
mod heading;
pub mod matching;
pub mod rest;
pub mod section;
pub mod tipping;

use nalgebra::{Matrix3, Vector3};

use crate::sizing::SizingSpec;

pub use design::{CapabilityValue, CapabilityWorkspace, Extreme, ModelSymmetry, SamplingPlan};
pub use rest::AtRest;
pub use section::section_polygon;
pub use tipping::{Tipping, contact_points};

/// Relative threshold below which two generators count as parallel:
/// `|a_j x a_l| <= PARALLEL_EPS |a_j| |a_l|`.
pub const PARALLEL_EPS: f64 = 1e-12;

/// Relative threshold below which the generators count as not spanning
/// `R^3`: every `d_jl = sum_m |det(a_j, a_l, a_m)| <= SPAN_EPS max_m |a_m|^3`.
pub const SPAN_EPS: f64 = 1e-12;

/// The transmission and motor limits of one caster (SPEC 8; every caster
/// of a base is identical).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transmission {
    /// Drive gear ratio `G_drive` (SPEC 3).
    pub drive_ratio: f64,
    /// Drive gear efficiency `eta_d` (SPEC 3).
    pub drive_efficiency: f64,
    /// Drive coupling `C` (SPEC 7): the drive motor also loads the steering
    /// joint with `eta_d C tau_d`.
    pub coupling: f64,
    /// Drive motor peak torque `T_d` [N m] (`drive.motor.peak_torque`).
    pub drive_peak_torque: f64,
    /// Steering gear ratio `G_steer` (SPEC 3).
    pub steer_ratio: f64,
    /// Steering gear efficiency `eta_s` (SPEC 3).
    pub steer_efficiency: f64,
    /// Steering motor peak torque `T_s` [N m] (`steer.motor.peak_torque`).
    pub steer_peak_torque: f64,
}

impl Transmission {
    /// The transmission of a validated `sizing` block (catalogue motors
    /// resolved, as in [`crate::design::Design::sizing`]), when both motors
    /// have a rating (SPEC 8: capability is reported only then); peak torques
    /// default to the rated torques (SPEC 3).
    #[must_use]
    pub fn from_sizing(s: &SizingSpec) -> Option<Transmission> {
        let (dm, sm) = (
            s.drive.resolved_motor()?.rating,
            s.steer.resolved_motor()?.rating,
        );
        Some(Transmission {
            drive_ratio: s.drive.gear_ratio(),
            drive_efficiency: s.drive.efficiency,
            coupling: s.drive.coupling,
            drive_peak_torque: dm.peak(),
            steer_ratio: s.steer.gear_ratio(),
            steer_efficiency: s.steer.efficiency,
            steer_peak_torque: sm.peak(),
        })
    }

    /// Joint torques `(tau_rho, tau_phi)` [N m] of the drive motor at its
    /// peak torque, `(eta_d G_drive T_d, eta_d C T_d)` (SPEC 8).
    #[must_use]
    #[inline]
    pub fn drive_joint_torques(&self) -> (f64, f64) {
        let t = self.drive_efficiency * self.drive_peak_torque;
        (t * self.drive_ratio, t * self.coupling)
    }

    /// Joint torque `tau_phi` [N m] of the steering motor at its peak
    /// torque, `eta_s G_steer T_s` (SPEC 8; `tau_rho = 0`).
    #[must_use]
    #[inline]
    pub fn steer_joint_torque(&self) -> f64 {
        self.steer_efficiency * self.steer_ratio * self.steer_peak_torque
    }

    /// The same transmission with both peak torques multiplied by `k`.
    #[must_use]
    pub fn with_torques_scaled(&self, k: f64) -> Transmission {
        Transmission {
            drive_peak_torque: self.drive_peak_torque * k,
            steer_peak_torque: self.steer_peak_torque * k,
            ..*self
        }
    }
}

/// The wrenches `(F_x, F_y, M_z)` [N, N, N m] at the base centre, in {B}, of
/// the drive and the steering motor of one wheel at their peak torques
/// (SPEC 8): `(B_J_i^-1)^T (0, tau_rho, tau_phi)`, i.e. `tau_rho` times the
/// `rho` row of `B_J_i^-1` plus `tau_phi` times its `phi` row.
///
/// `jinv` is `B_J_i^-1` with rows `(sigma_dot, rho_dot, phi_dot)`
/// ([`crate::kinematics::jacobian_b_inverse`]).
#[must_use]
pub fn wheel_wrenches(jinv: &Matrix3<f64>, tr: &Transmission) -> [Vector3<f64>; 2] {
    let rho = jinv.row(1).transpose();
    let phi = jinv.row(2).transpose();
    let (td_rho, td_phi) = tr.drive_joint_torques();
    [rho * td_rho + phi * td_phi, phi * tr.steer_joint_torque()]
}

/// The `2N` generators of the acceleration zonotope (SPEC 8), drive then
/// steer motor of each wheel in turn: `a = Lambda_aug^-1 (B_J_i^-1)^T (0, tau_rho, tau_phi)`
/// [m/s^2, m/s^2, rad/s^2] in {B}. `lambda_aug` is the base's kinetic energy
/// matrix about its centre in {B} (any model); `jinvs` the wheels'
/// `B_J_i^-1` at this sample. `None` when `lambda_aug` is singular.
#[must_use]
pub fn generators(
    lambda_aug: &Matrix3<f64>,
    jinvs: &[Matrix3<f64>],
    tr: &Transmission,
) -> Option<Vec<Vector3<f64>>> {
    let li = lambda_aug.try_inverse()?;
    Some(
        jinvs
            .iter()
            .flat_map(|j| wheel_wrenches(j, tr))
            .map(|w| li * w)
            .collect(),
    )
}

/// The capability at one steering sample (SPEC 8).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SampleCapability {
    /// Radius of the largest disc of planar accelerations (`theta_ddot = 0`)
    /// that the motors reach [m/s^2]: `min_jl d_jl / |(n_x, n_y)|`.
    pub linear_min: f64,
    /// Largest pure angular acceleration [rad/s^2]: `min_jl d_jl / |n_z|`.
    pub angular_min: f64,
    /// Largest acceleration along the given direction `u` (with
    /// `theta_ddot = 0`) [m/s^2]: `min_jl d_jl / |n . u|`; `None` without a direction.
    pub linear_along: Option<f64>,
}

/// A bound of SPEC 8 together with the face that attains it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Facet {
    /// The value `d_jl / |...|` (0 when the generators do not span `R^3`,
    /// `+inf` when no face bounds this direction).
    pub value: f64,
    /// Indices `(j, l)` of the generator pair, `None` when no face attains it.
    pub pair: Option<(usize, usize)>,
    /// The face normal `n = a_j x a_l` (zero when `pair` is `None`).
    pub normal: Vector3<f64>,
}

/// The three bounds of SPEC 8 with their minimising faces, from
/// [`facets`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Facets {
    /// `linear_min` and its face; the direction of the largest disc's
    /// contact point is `(n_x, n_y) / |(n_x, n_y)|`.
    pub linear: Facet,
    /// `angular_min` and its face.
    pub angular: Facet,
    /// `linear_along` and its face, when a direction was given.
    pub along: Option<Facet>,
}

/// Do the generators span `R^3`? Some pair not parallel to rounding
/// ([`PARALLEL_EPS`]) has `d_jl = sum_m |det(a_j, a_l, a_m)|` above
/// [`SPAN_EPS`] `max |a|^3`. The literal test, `O(G^3)`.
#[must_use]
pub fn spans(gens: &[Vector3<f64>]) -> bool {
    let amax = gens.iter().map(|a| a.norm()).fold(0.0, f64::max);
    let dmax = faces(gens).fold(0.0_f64, |m, f| m.max(f.3));
    dmax > SPAN_EPS * amax * amax * amax
}

/// The faces of the zonotope of `gens` (SPEC 8), pair by pair in the order
/// `(0, 1), (0, 2), ..., (1, 2), ...`: `(j, l, n, d_jl)` with
/// `n = a_j x a_l` and `d_jl = sum_m |n . a_m|`, for every pair whose `n`
/// is not parallel to rounding ([`PARALLEL_EPS`]).
pub fn faces(gens: &[Vector3<f64>]) -> impl Iterator<Item = (usize, usize, Vector3<f64>, f64)> {
    let g = gens.len();
    (0..g)
        .flat_map(move |j| (j + 1..g).map(move |l| (j, l)))
        .filter_map(move |(j, l)| {
            let n = gens[j].cross(&gens[l]);
            if n.norm() <= PARALLEL_EPS * gens[j].norm() * gens[l].norm() {
                return None;
            }
            let d: f64 = gens.iter().map(|a| n.dot(a).abs()).sum();
            Some((j, l, n, d))
        })
}

/// The bounds of SPEC 8 computed literally from the generators, with the
/// minimising faces (at a tie the first in pair order): for every pair `(j, l)` with `n = a_j x a_l` not
/// parallel to rounding ([`PARALLEL_EPS`]), `d_jl = sum_m |n . a_m|`, and the
/// minima of `d_jl / |(n_x, n_y)|`, `d_jl / |n_z|` and, with `direction = Some(u)`,
/// `d_jl / |n . (u_x, u_y, 0)|` (zero denominators skipped). Zero for all when
/// the generators do not span `R^3` ([`spans`]). `O(G^3)` with allocation-free
/// inner loops; the reference for [`sample_from_generators`] and the source
/// of the minimising directions.
#[must_use]
pub fn facets(gens: &[Vector3<f64>], direction: Option<[f64; 2]>) -> Facets {
    let none = |value| Facet {
        value,
        pair: None,
        normal: Vector3::zeros(),
    };
    if !spans(gens) {
        return Facets {
            linear: none(0.0),
            angular: none(0.0),
            along: direction.map(|_| none(0.0)),
        };
    }
    let mut linear = none(f64::INFINITY);
    let mut angular = none(f64::INFINITY);
    let mut along = direction.map(|_| none(f64::INFINITY));
    let consider = |f: &mut Facet, d: f64, den: f64, j: usize, l: usize, n: Vector3<f64>| {
        if den > 0.0 && d / den < f.value {
            *f = Facet {
                value: d / den,
                pair: Some((j, l)),
                normal: n,
            };
        }
    };
    for (j, l, n, d) in faces(gens) {
        consider(&mut linear, d, n.x.hypot(n.y), j, l, n);
        consider(&mut angular, d, n.z.abs(), j, l, n);
        if let (Some(f), Some(u)) = (along.as_mut(), direction) {
            consider(f, d, (n.x * u[0] + n.y * u[1]).abs(), j, l, n);
        }
    }
    Facets {
        linear,
        angular,
        along,
    }
}

/// Largest number of generators handled on the stack by
/// [`sample_from_generators`] (eight wheels); more go through the heap.
pub const MAX_STACK_GENERATORS: usize = 16;

/// The capability of SPEC 8 from the generators `gens` (see [`generators`]),
/// with `linear_along` along `direction` when given (a unit vector in the
/// plane, e.g. `(cos a_k, -sin a_k)` for heading sample `a_k`).
///
/// The fast form of [`facets`], same formulas and thresholds: the generators
/// are held as padded columns `x, y, z` so that `d_jl = sum_m |n . a_m|` is a
/// four-lane loop, and the minima `d / sqrt(q)` are compared as
/// `d^2 q' < d'^2 q`, without a division or square root in the loop.
/// `O(G^3 / 2)`; allocation free for up to [`MAX_STACK_GENERATORS`] generators.
/// A non-finite generator gives NaN for every value.
#[must_use]
pub fn sample_from_generators(gens: &[[f64; 3]], direction: Option<[f64; 2]>) -> SampleCapability {
    match gens.len() {
        0..=4 => padded::<4>(gens, direction),
        5..=8 => padded::<8>(gens, direction),
        9..=12 => padded::<12>(gens, direction),
        13..=16 => padded::<16>(gens, direction),
        g => {
            let l = g.div_ceil(4) * 4;
            let (mut x, mut y, mut z) = (vec![0.0; l], vec![0.0; l], vec![0.0; l]);
            for (i, a) in gens.iter().enumerate() {
                (x[i], y[i], z[i]) = (a[0], a[1], a[2]);
            }
            sample_loop(g, &x, &y, &z, direction)
        }
    }
}

/// The capability at one sample from `Lambda_aug` and the wheels'
/// `B_J_i^-1` (SPEC 8): [`generators`] then [`sample_from_generators`].
/// NaN for all values when `lambda_aug` is singular.
#[must_use]
pub fn sample(
    lambda_aug: &Matrix3<f64>,
    jinvs: &[Matrix3<f64>],
    tr: &Transmission,
    direction: Option<[f64; 2]>,
) -> SampleCapability {
    match generators(lambda_aug, jinvs, tr) {
        Some(gens) => {
            let g: Vec<[f64; 3]> = gens.iter().map(|a| [a.x, a.y, a.z]).collect();
            sample_from_generators(&g, direction)
        }
        None => SampleCapability {
            linear_min: f64::NAN,
            angular_min: f64::NAN,
            linear_along: direction.map(|_| f64::NAN),
        },
    }
}

/// Best `d / sqrt(q)` so far, kept as `(d, q)`; starts at `+inf` (`(1, 0)`).
#[derive(Clone, Copy)]
struct Best {
    d: f64,
    q: f64,
}

impl Best {
    const INF: Best = Best { d: 1.0, q: 0.0 };

    /// Takes `d / sqrt(q)` when it is smaller; `q = 0` (an unbounded
    /// direction, `d / 0 = +inf`) never is.
    #[inline(always)]
    fn offer(&mut self, d: f64, q: f64) {
        if d * d * self.q < self.d * self.d * q {
            self.d = d;
            self.q = q;
        }
    }

    #[inline]
    fn value(self) -> f64 {
        if self.q > 0.0 {
            self.d / self.q.sqrt()
        } else {
            f64::INFINITY
        }
    }
}

/// [`sample_loop`] on stack columns padded with zero generators to `L`, a
/// multiple of four (a zero generator adds nothing to any `d_jl`).
#[inline]
fn padded<const L: usize>(gens: &[[f64; 3]], direction: Option<[f64; 2]>) -> SampleCapability {
    let (mut x, mut y, mut z) = ([0.0; L], [0.0; L], [0.0; L]);
    for (i, a) in gens.iter().enumerate() {
        (x[i], y[i], z[i]) = (a[0], a[1], a[2]);
    }
    sample_loop(gens.len(), &x, &y, &z, direction)
}

/// The loop of [`sample_from_generators`]: `g` generators in the columns
/// `x, y, z` (length a multiple of four, zero past `g`).
#[inline(always)]
fn sample_loop(
    g: usize,
    x: &[f64],
    y: &[f64],
    z: &[f64],
    direction: Option<[f64; 2]>,
) -> SampleCapability {
    let zero = SampleCapability {
        linear_min: 0.0,
        angular_min: 0.0,
        linear_along: direction.map(|_| 0.0),
    };
    if g < 3 {
        return zero;
    }
    let norm2 = |i: usize| x[i] * x[i] + y[i] * y[i] + z[i] * z[i];
    let mut amax2 = 0.0_f64;
    for i in 0..g {
        amax2 = amax2.max(norm2(i));
    }
    if !amax2.is_finite() || (0..g).any(|i| norm2(i).is_nan()) {
        return SampleCapability {
            linear_min: f64::NAN,
            angular_min: f64::NAN,
            linear_along: direction.map(|_| f64::NAN),
        };
    }
    let u = direction.unwrap_or([0.0, 0.0]);
    let (mut lin, mut ang, mut alo) = (Best::INF, Best::INF, Best::INF);
    let mut dmax = 0.0_f64;
    let eps2 = PARALLEL_EPS * PARALLEL_EPS;
    for j in 0..g {
        let (xj, yj, zj) = (x[j], y[j], z[j]);
        let nj = eps2 * norm2(j);
        for l in j + 1..g {
            let (xl, yl, zl) = (x[l], y[l], z[l]);
            let n0 = yj * zl - zj * yl;
            let n1 = zj * xl - xj * zl;
            let n2 = xj * yl - yj * xl;
            if n0 * n0 + n1 * n1 + n2 * n2 <= nj * norm2(l) {
                continue;
            }
            let mut acc = [0.0; 4];
            for ((cx, cy), cz) in x
                .chunks_exact(4)
                .zip(y.chunks_exact(4))
                .zip(z.chunks_exact(4))
            {
                for i in 0..4 {
                    acc[i] += (n0 * cx[i] + n1 * cy[i] + n2 * cz[i]).abs();
                }
            }
            let d = (acc[0] + acc[1]) + (acc[2] + acc[3]);
            if d > dmax {
                dmax = d;
            }
            lin.offer(d, n0 * n0 + n1 * n1);
            ang.offer(d, n2 * n2);
            let nu = n0 * u[0] + n1 * u[1];
            alo.offer(d, nu * nu);
        }
    }
    if dmax <= SPAN_EPS * amax2 * amax2.sqrt() {
        return zero;
    }
    SampleCapability {
        linear_min: lin.value(),
        angular_min: ang.value(),
        linear_along: direction.map(|_| alo.value()),
    }
}

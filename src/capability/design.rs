//! The capability of a design over the steering samples of SPEC 2 (SPEC 8):
//! per-sample `linear_min`, `angular_min`, `linear_along` and their minima
//! with the worst sample.
//!
//! Sample `k` has the angle `a_k = 2 pi k / K` and the steering angles
//! `phi_i = a_k - beta_i` (`heading`) or `phi_i = a_k` (`common`); in the
//! heading pattern every wheel rolls along `u_k = (cos a_k, -sin a_k)`
//! (SPEC 1: `beta_i + phi_i = a_k`), the direction of `linear_along`
//! (`None` for `common`, SPEC 8).
//!
//! The kinetic energy matrix comes from the model: [`evaluate_with`] takes
//! any `Lambda_aug(phis)` (e.g. the physical model's), [`evaluate_thesis`]
//! uses the thesis's `sum_i Lambda_i` (SPEC 2) without trigonometry in the
//! loop. Both share one allocation-free loop ([`CapabilityWorkspace`]).
//!
//! # Symmetry shortcuts (heading pattern)
//!
//! Let `T = blockdiag(Rot(-delta), 1)` and `S = diag(1, -1, -1)` (the mirror
//! `y -> -y`, `theta -> -theta`).
//!
//! - **Rotation.** From (3.9), `B_J(beta + delta, phi) = T B_J(beta, phi)`, so
//!   the wheel wrenches turn by `T` and, when the model is equivariant
//!   (`Lambda_aug` of the turned base is `T Lambda_aug T^T`: the thesis's, a
//!   physical model with its centre of mass at the centre), so do the
//!   generators, `a' = T a`, and `Z' = T Z`. Rotation about `z` keeps
//!   `|(n_x, n_y)|`, `|n_z|` and turns `u_k` with the base. With polar
//!   wheels (`beta_i = beta_0 + 2 pi i / N`) the heading sample `a + 2 pi / N`
//!   is sample `a` turned by `2 pi / N`, so when `N` divides `K` every value
//!   has period `P = K / N` in `k`.
//! - **Mirror.** From (3.9), `S B_J(beta, phi) Q = B_J(-beta, -phi)` with
//!   `Q = diag(-1, 1, -1)` on `(sigma, rho, phi)`, so a joint torque
//!   `(0, tau_rho, tau_phi)` at `(-beta, -phi)` gives `S` times the wrench of
//!   `(0, tau_rho, -tau_phi)` at `(beta, phi)`. The steering generator only
//!   changes sign; the drive generator `(G, C)` becomes `(G, -C)`: the same
//!   zonotope only when the coupling `C = 0`. With `Lambda_aug(-beta, -phi) = S Lambda_aug S`
//!   (the thesis's `A(-phi) = Q A(phi) Q`), `Z' = S Z`, and `S` keeps all
//!   three values and maps `u_k` to `u_(-k)`. When the placement is its own
//!   mirror image (`{-beta_i} = {beta_i}`), sample `-a` is the mirror of
//!   sample `a`: the values satisfy `v(k) = v(K - k)`.
//!
//! Together (polar wheels with `beta_0 = 0`, `C = 0`): only `k = 0 ..= P/2`
//! is computed. The caller states which symmetry its model has
//! ([`ModelSymmetry`]); the geometric conditions (pattern, placement, `K`,
//! `C`) are checked here. The tests compare the shortcut with the full loop.

use std::f64::consts::TAU;

use nalgebra::Matrix3;

use super::heading::{self, Moments};
use super::rest::{self, AtRest};
use super::{MAX_STACK_GENERATORS, SampleCapability, Transmission, sample_from_generators};
use crate::kinematics;
use crate::linalg::{Harmonics, Sym3};
use crate::model::CasterParams;
use crate::objective::{ObjectiveConfig, SampleGrid, Steering, sample_angle};
use crate::opspace::{LambdaSeries, ModuleConstants};

/// Tolerance [rad] of the placement tests of the symmetry shortcuts.
const ANGLE_TOL: f64 = 1e-12;

/// Which steering samples are evaluated (SPEC 2): the pattern and `K`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SamplingPlan {
    /// `heading` or `common`.
    pub steering: Steering,
    /// Number of samples `K >= 1`.
    pub samples: usize,
}

impl SamplingPlan {
    /// The plan of an objective configuration (its pattern and `K`).
    #[must_use]
    pub fn of(cfg: &ObjectiveConfig) -> SamplingPlan {
        SamplingPlan {
            steering: cfg.steering,
            samples: cfg.samples,
        }
    }

    /// Sample angle `a_k = 2 pi k / K` [rad] (SPEC 2, [`sample_angle`]).
    #[must_use]
    pub fn angle(&self, k: usize) -> f64 {
        sample_angle(k, self.samples)
    }

    /// Steering angles `phi_i` of sample `k` (SPEC 2), one per `beta`.
    #[must_use]
    pub fn steering_angles(&self, betas: &[f64], k: usize) -> Vec<f64> {
        let a = self.angle(k);
        betas
            .iter()
            .map(|&b| match self.steering {
                Steering::Heading => a - b,
                Steering::Common => a,
            })
            .collect()
    }

    /// Direction of `linear_along` at sample `k`, `(cos a_k, -sin a_k)` in
    /// the heading pattern (SPEC 8), `None` for `common`.
    #[must_use]
    pub fn direction(&self, k: usize) -> Option<[f64; 2]> {
        match self.steering {
            Steering::Heading => {
                let (s, c) = self.angle(k).sin_cos();
                Some([c, -s])
            }
            Steering::Common => None,
        }
    }
}

/// The symmetries of a model's `Lambda_aug` (see the module doc): what the
/// caller of [`evaluate_with`] vouches for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ModelSymmetry {
    /// None assumed: every sample is computed.
    #[default]
    None,
    /// Turning the base by `T` turns `Lambda_aug` to `T Lambda_aug T^T`
    /// (centre of mass at the base centre).
    Rotation,
    /// Rotation, and `Lambda_aug(-beta, -phi) = S Lambda_aug(beta, phi) S`
    /// (the thesis's model; a physical model with its centre of mass at the
    /// centre and no rotor whose rate mixes `rho_dot` with `phi_dot` or
    /// `theta_dot`, since the mirror keeps `rho_dot` and reverses the others).
    RotationMirror,
}

/// The worst value over the samples, a minimum ([`Extreme::min_of`]) or a
/// maximum ([`Extreme::max_of`]), and where it is attained.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Extreme {
    /// The extreme value (NaN when some sample is NaN).
    pub value: f64,
    /// The first sample index `k` attaining it.
    pub sample: usize,
}

impl Extreme {
    /// Maximum of `values` and its first index; a NaN counts as the worst
    /// value (the `value` of SPEC 11.3's maxima).
    #[must_use]
    pub fn max_of(values: &[f64]) -> Extreme {
        Extreme::first_best(values, f64::NEG_INFINITY, |v, best| v > best)
    }

    /// Minimum of `values` and its first index; a NaN counts as the worst value.
    #[must_use]
    pub fn min_of(values: &[f64]) -> Extreme {
        Extreme::first_best(values, f64::INFINITY, |v, best| v < best)
    }

    /// The first value that `better` prefers to all before it (from `start`
    /// for an empty slice), or the first NaN.
    #[inline]
    fn first_best(values: &[f64], start: f64, better: impl Fn(f64, f64) -> bool) -> Extreme {
        let mut best = Extreme {
            value: start,
            sample: 0,
        };
        for (k, &v) in values.iter().enumerate() {
            if v.is_nan() {
                return Extreme {
                    value: v,
                    sample: k,
                };
            }
            if better(v, best.value) {
                best = Extreme {
                    value: v,
                    sample: k,
                };
            }
        }
        best
    }
}

/// The capability of a design (SPEC 8): each value's worst over the
/// samples (the minimum of an acceleration, the maximum of a ratio).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct CapabilityValue {
    /// `min_k linear_min` [m/s^2].
    pub linear_min: Extreme,
    /// `min_k angular_min` [rad/s^2].
    pub angular_min: Extreme,
    /// `min_k linear_along` [m/s^2] (heading pattern; `None` for `common`).
    pub linear_along: Option<Extreme>,
    /// `max_k linear_max` [m/s^2] (SPEC 11.3), when asked for ([`AtRest`]).
    pub linear_max: Option<Extreme>,
    /// `min_k a_tip` [m/s^2] (SPEC 8's `tip_over`), with a centre-of-mass height.
    pub tip_over: Option<Extreme>,
    /// `max_k tip_ratio` (SPEC 11.3), with a centre-of-mass height.
    pub tip_ratio: Option<Extreme>,
}

/// Sines and cosines of one wheel at one sample: `phi` and `beta + phi`.
#[derive(Clone, Copy, Debug, Default)]
struct WheelTrig {
    s: f64,
    c: f64,
    sbp: f64,
    cbp: f64,
}

/// Scratch space and per-sample results of [`evaluate_with`] and
/// [`evaluate_thesis`] for a fixed `K`. Build once per thread and reuse.
#[derive(Clone, Debug)]
pub struct CapabilityWorkspace {
    /// `K` and the grid's `sin a_k`, `cos a_k`.
    angles: SampleGrid,
    linear: Vec<f64>,
    angular: Vec<f64>,
    along: Vec<f64>,
    tip: Vec<f64>,
    linear_max: Vec<f64>,
    tip_ratio: Vec<f64>,
    has_along: bool,
    /// Heading samples of the last evaluation whose tipping values came
    /// from the contact hull, not from the steering axes' edge normals.
    tip_from_hull: usize,
    planar: Vec<[f64; 2]>,
    contacts: Vec<[f64; 2]>,
    sorted: Vec<[f64; 2]>,
    hull: Vec<[f64; 2]>,
    axis_hull: Vec<[f64; 2]>,
    axis_normals: Vec<([f64; 2], f64)>,
    phis: Vec<f64>,
    trig: Vec<WheelTrig>,
    gens: Vec<[f64; 3]>,
    moments: Vec<Moments>,
}

impl CapabilityWorkspace {
    /// A workspace for `samples` steering samples.
    ///
    /// # Panics
    /// If `samples == 0`.
    #[must_use]
    pub fn new(samples: usize) -> CapabilityWorkspace {
        let angles = SampleGrid::new(samples);
        let [linear, angular, along, tip, linear_max, tip_ratio] =
            std::array::from_fn(|_| vec![0.0; samples]);
        CapabilityWorkspace {
            angles,
            linear,
            angular,
            along,
            tip,
            linear_max,
            tip_ratio,
            has_along: false,
            tip_from_hull: 0,
            planar: Vec::with_capacity(MAX_STACK_GENERATORS),
            contacts: Vec::with_capacity(8),
            sorted: Vec::with_capacity(8),
            hull: Vec::with_capacity(16),
            axis_hull: Vec::with_capacity(16),
            axis_normals: Vec::with_capacity(16),
            phis: Vec::with_capacity(8),
            trig: Vec::with_capacity(8),
            gens: Vec::with_capacity(MAX_STACK_GENERATORS),
            moments: Vec::with_capacity(8),
        }
    }

    /// The number of samples `K`.
    #[must_use]
    pub fn samples(&self) -> usize {
        self.angles.samples
    }

    /// `linear_min` per sample [m/s^2] of the last evaluation.
    #[must_use]
    pub fn linear_min(&self) -> &[f64] {
        &self.linear
    }

    /// `angular_min` per sample [rad/s^2] of the last evaluation.
    #[must_use]
    pub fn angular_min(&self) -> &[f64] {
        &self.angular
    }

    /// `linear_along` per sample [m/s^2] of the last evaluation (heading only).
    #[must_use]
    pub fn linear_along(&self) -> Option<&[f64]> {
        self.has_along.then_some(&self.along[..])
    }

    /// The tip-over limit per sample [m/s^2] of the last
    /// [`super::tipping::evaluate`].
    #[must_use]
    pub fn tip_over(&self) -> &[f64] {
        &self.tip
    }

    pub(super) fn tip_mut(&mut self) -> &mut Vec<f64> {
        &mut self.tip
    }

    /// `linear_max` per sample [m/s^2] of the last evaluation with [`AtRest`]
    /// (SPEC 11.3).
    #[must_use]
    pub fn linear_max(&self) -> &[f64] {
        &self.linear_max
    }

    /// `tip_ratio` per sample of the last evaluation with [`AtRest`] and a
    /// centre-of-mass height (SPEC 11.3).
    #[must_use]
    pub fn tip_ratio(&self) -> &[f64] {
        &self.tip_ratio
    }

    /// Of the heading samples the last evaluation computed (the symmetry
    /// shortcuts skip some), how many took their tipping values from the
    /// contact hull rather than from the steering axes' hull moved by
    /// `-b u_k` (the shortcut; exact whenever the centre of mass is strictly
    /// inside): those with the centre of mass on or outside the hull, or
    /// `Lambda_aug` singular. A check that the shortcut is taken.
    #[must_use]
    pub fn tip_hull_samples(&self) -> usize {
        self.tip_from_hull
    }

    /// Fills `phis` and `trig` for sample `k` without trigonometric calls
    /// (angle addition from the tabulated `a_k` and the wheels' `beta`).
    fn set_sample(&mut self, betas: &[f64], beta_sc: &[(f64, f64)], steering: Steering, k: usize) {
        let (sa, ca) = (self.angles.sin_a[k], self.angles.cos_a[k]);
        let a = sample_angle(k, self.angles.samples);
        self.phis.clear();
        self.trig.clear();
        for (&beta, &(sb, cb)) in betas.iter().zip(beta_sc) {
            let t = match steering {
                // phi = a - beta, beta + phi = a.
                Steering::Heading => WheelTrig {
                    s: sa * cb - ca * sb,
                    c: ca * cb + sa * sb,
                    sbp: sa,
                    cbp: ca,
                },
                // phi = a, beta + phi = a + beta.
                Steering::Common => WheelTrig {
                    s: sa,
                    c: ca,
                    sbp: sa * cb + ca * sb,
                    cbp: ca * cb - sa * sb,
                },
            };
            self.phis.push(match steering {
                Steering::Heading => a - beta,
                Steering::Common => a,
            });
            self.trig.push(t);
        }
    }
}

/// Which samples need computing: `rep(k)` is the sample whose values sample
/// `k` shares (the module doc's symmetries), `k` itself when none applies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Reduction {
    period: usize,
    mirror: bool,
}

impl Reduction {
    fn rep(&self, k: usize) -> usize {
        let r = k % self.period;
        if self.mirror {
            r.min((self.period - r) % self.period)
        } else {
            r
        }
    }
}

/// Angle `x` reduced to `(-pi, pi]`.
fn wrap(x: f64) -> f64 {
    let y = x.rem_euclid(TAU);
    if y > std::f64::consts::PI { y - TAU } else { y }
}

/// Whether `betas` are `beta_0 + 2 pi i / N`, `i = 0 .. N-1`, in some
/// order (to [`ANGLE_TOL`]).
fn is_polar(betas: &[f64]) -> bool {
    let n = betas.len();
    let step = TAU / n as f64;
    let mut seen = vec![false; n];
    betas.iter().all(|&b| {
        let x = (b - betas[0]).rem_euclid(TAU) / step;
        let i = x.round();
        (x - i).abs() * step <= ANGLE_TOL && !std::mem::replace(&mut seen[(i as usize) % n], true)
    })
}

/// Whether `{-beta_i} = {beta_i}` modulo `2 pi` (to [`ANGLE_TOL`]).
fn is_mirror_symmetric(betas: &[f64]) -> bool {
    betas
        .iter()
        .all(|&b| betas.iter().any(|&c| wrap(b + c).abs() <= ANGLE_TOL))
}

fn reduction(
    betas: &[f64],
    plan: &SamplingPlan,
    tr: &Transmission,
    symmetry: ModelSymmetry,
) -> Reduction {
    let k = plan.samples;
    let none = Reduction {
        period: k,
        mirror: false,
    };
    if plan.steering != Steering::Heading || betas.is_empty() || symmetry == ModelSymmetry::None {
        return none;
    }
    let n = betas.len();
    let period = if k % n == 0 && is_polar(betas) {
        k / n
    } else {
        k
    };
    let mirror = symmetry == ModelSymmetry::RotationMirror
        && tr.coupling == 0.0
        && is_mirror_symmetric(betas);
    Reduction { period, mirror }
}

/// The capability of the base of modules `p` at `betas` over the samples of
/// `plan` (SPEC 8), with `Lambda_aug` from `lambda_aug(phis)` (about the base
/// centre, in {B}, for the steering angles `phis`, one per wheel): per-sample
/// values in `ws`, minima returned. `symmetry` is what the model guarantees
/// (module doc); the shortcuts it allows are applied only where the
/// placement, pattern, `K` and coupling permit. A sample whose `Lambda_aug`
/// is not positive definite gives NaN.
///
/// With `rest` also SPEC 11.3's `linear_max` and, with its centre-of-mass
/// height, SPEC 8's `tip_over` and SPEC 11.3's `tip_ratio` (see
/// [`super::rest`]); a centre of mass off the base centre disables the
/// symmetry shortcuts.
///
/// # Panics
/// If `ws` was built for another `K`.
#[allow(clippy::too_many_arguments)]
pub fn evaluate_with(
    p: &CasterParams,
    betas: &[f64],
    plan: &SamplingPlan,
    tr: &Transmission,
    symmetry: ModelSymmetry,
    rest: Option<&AtRest>,
    ws: &mut CapabilityWorkspace,
    mut lambda_aug: impl FnMut(&[f64]) -> Matrix3<f64>,
) -> CapabilityValue {
    let base = Base {
        p,
        betas,
        plan,
        tr,
        symmetry,
        rest,
    };
    run(&base, ws, |phis, _, _| Sym3::from_matrix(&lambda_aug(phis)))
}

/// [`evaluate_with`] for the thesis's model, `Lambda_aug = sum_i Lambda_i`
/// (SPEC 2, thesis 4.9), which has both symmetries: `Lambda_i` from the
/// frame-{E} closed form as its exact trigonometric series
/// ([`LambdaSeries`]) turned into {B}, with no trigonometric call in the loop.
/// `rest` as in [`evaluate_with`].
///
/// # Panics
/// If `ws` was built for another `K`.
pub fn evaluate_thesis(
    p: &CasterParams,
    betas: &[f64],
    plan: &SamplingPlan,
    tr: &Transmission,
    rest: Option<&AtRest>,
    ws: &mut CapabilityWorkspace,
) -> CapabilityValue {
    let series = LambdaSeries::new(&ModuleConstants::new(p));
    let base = Base {
        p,
        betas,
        plan,
        tr,
        symmetry: ModelSymmetry::RotationMirror,
        rest,
    };
    run(&base, ws, |_, trig, beta_sc| {
        thesis_sum(
            &series,
            trig.iter().zip(beta_sc).map(|(t, &bsc)| ((t.s, t.c), bsc)),
        )
    })
}

/// `Lambda_aug = sum_i R(beta_i) Lambda_i^E(phi_i) R(beta_i)^T` of the
/// thesis's series, from each wheel's `((sin, cos) of phi_i, (sin, cos) of
/// beta_i)`, summed in wheel order.
#[inline]
fn thesis_sum(
    series: &LambdaSeries,
    wheels: impl Iterator<Item = ((f64, f64), (f64, f64))>,
) -> Sym3 {
    let mut acc = Sym3::default();
    for ((s, c), (sb, cb)) in wheels {
        let (c2, s2) = (cb * cb - sb * sb, 2.0 * sb * cb);
        let l = series.at(&Harmonics::from_cs(c, s)).rotated(cb, sb, c2, s2);
        acc.xx += l.xx;
        acc.xy += l.xy;
        acc.xz += l.xz;
        acc.yy += l.yy;
        acc.yz += l.yz;
        acc.zz += l.zz;
    }
    acc
}

/// The thesis's `Lambda_aug` as [`evaluate_thesis`] computes it, for the
/// steering angles `phis` (tests compare it with [`crate::opspace::lambda_aug`]).
#[must_use]
pub fn thesis_lambda_aug(p: &CasterParams, betas: &[f64], phis: &[f64]) -> Matrix3<f64> {
    let series = LambdaSeries::new(&ModuleConstants::new(p));
    thesis_sum(
        &series,
        betas
            .iter()
            .zip(phis)
            .map(|(&b, &f)| (f.sin_cos(), b.sin_cos())),
    )
    .to_matrix()
}

/// The section of the zonotope at `theta_ddot = 0` at sample `k` of `plan`
/// (SPEC 8, for `capability.svg`), with `Lambda_aug` from `lambda_aug(phis)`
/// as in [`evaluate_with`]: the vertices of [`super::section_polygon`]
/// [m/s^2], counter-clockwise; empty when `Lambda_aug` is singular or the
/// motors do not span the accelerations.
#[must_use]
pub fn section_at(
    p: &CasterParams,
    betas: &[f64],
    plan: &SamplingPlan,
    tr: &Transmission,
    k: usize,
    lambda_aug: impl FnOnce(&[f64]) -> Matrix3<f64>,
) -> Vec<[f64; 2]> {
    let phis = plan.steering_angles(betas, k);
    let jinvs: Vec<Matrix3<f64>> = betas
        .iter()
        .zip(&phis)
        .map(|(&b, &f)| crate::kinematics::jacobian_b_inverse(p, b, f))
        .collect();
    super::generators(&lambda_aug(&phis), &jinvs, tr)
        .map(|g| super::section_polygon(&g))
        .unwrap_or_default()
}

/// NaN for every value: `Lambda_aug` was not positive definite.
fn nan_sample(dir: Option<[f64; 2]>) -> SampleCapability {
    SampleCapability {
        linear_min: f64::NAN,
        angular_min: f64::NAN,
        linear_along: dir.map(|_| f64::NAN),
    }
}

/// The generators `Lambda^-1 w` of the wheels at the sample in `trig`
/// (SPEC 8) into `gens`, `li` the inverse of `Lambda_aug`.
fn fill_generators(
    gens: &mut Vec<[f64; 3]>,
    trig: &[WheelTrig],
    li: &Sym3,
    p: &CasterParams,
    tr: &Transmission,
) {
    let (td_rho, td_phi) = tr.drive_joint_torques();
    let ts_phi = tr.steer_joint_torque();
    let (ir, ib) = (1.0 / p.r, 1.0 / p.b);
    gens.clear();
    for t in trig {
        // Rows rho and phi of B_J_i^-1 (thesis 3.10).
        let [_, rho, phi] = kinematics::b_inverse_rows(
            (t.sbp, t.cbp),
            (t.s, t.c),
            p.h,
            1.0,
            |x| x * ib,
            |x| x * ir,
        );
        let wd = [
            td_rho * rho[0] + td_phi * phi[0],
            td_rho * rho[1] + td_phi * phi[1],
            td_rho * rho[2] + td_phi * phi[2],
        ];
        let wsr = [ts_phi * phi[0], ts_phi * phi[1], ts_phi * phi[2]];
        gens.push(li.mul_vec(wd));
        gens.push(li.mul_vec(wsr));
    }
}

/// The centre-of-mass generators `P a_j` (SPEC 11.3) at a heading sample
/// into `planar`, in the factored form of [`heading`]: every drive wrench is
/// `(P_d, z_i)` and every steering wrench `(Q_s, z'_i)` with shared planar
/// parts, so with `R = P Lambda^-1` (2x3) each generator is
/// `R_xy P_d + R_z z_i` (two multiply-adds). `false` when `lam` is singular.
#[allow(clippy::too_many_arguments)]
fn heading_planar(
    planar: &mut Vec<[f64; 2]>,
    lam: &Sym3,
    moments: &[Moments],
    (c, s): (f64, f64),
    r: f64,
    b: f64,
    tr: &Transmission,
    com: [f64; 2],
) -> bool {
    planar.clear();
    let Some(li) = lam.inverse() else {
        return false;
    };
    let [cx, cy] = com;
    let r0 = [li.xx - cy * li.xz, li.xy - cy * li.yz, li.xz - cy * li.zz];
    let r1 = [li.xy + cx * li.xz, li.yy + cx * li.yz, li.yz + cx * li.zz];
    let (pd, qs) = heading::planar_parts((c, s), r, b, tr);
    let bd = [r0[0] * pd[0] + r0[1] * pd[1], r1[0] * pd[0] + r1[1] * pd[1]];
    let bs = [r0[0] * qs[0] + r0[1] * qs[1], r1[0] * qs[0] + r1[1] * qs[1]];
    let col = [r0[2], r1[2]];
    for m in moments {
        planar.push([bd[0] + m.drive * col[0], bd[1] + m.drive * col[1]]);
        planar.push([bs[0] + m.steer * col[0], bs[1] + m.steer * col[1]]);
    }
    true
}

/// SPEC 11.3's values at sample `k` (and SPEC 8's `a_tip`) into `ws`, from
/// the centre-of-mass generators in `ws.planar` (`have_gens` false:
/// `Lambda_aug` singular, NaN).
fn rest_sample(
    ws: &mut CapabilityWorkspace,
    k: usize,
    p: &CasterParams,
    beta_sc: &[(f64, f64)],
    rest: &AtRest,
    have_gens: bool,
    heading: bool,
) {
    ws.linear_max[k] = if have_gens {
        rest::zonogon_max_norm(&ws.planar)
    } else {
        f64::NAN
    };
    let Some(z) = rest.com_height else { return };
    // Contact points c_i = p_i - b (cos(beta + phi), -sin(beta + phi)) (SPEC 8).
    if heading {
        // Every wheel rolls along u_k: the contact hull is the steering axes'
        // hull moved by -b u_k, with the same edge normals m_e; the distances
        // move by m_e . (-b u_k).
        let (dx, dy) = (-p.b * ws.angles.cos_a[k], p.b * ws.angles.sin_a[k]);
        if ws.axis_normals.len() >= 3 && have_gens {
            let mut nearest = f64::INFINITY;
            let mut worst = 0.0_f64;
            for &(m, d0) in &ws.axis_normals {
                let d = d0 + m[0] * dx + m[1] * dy;
                nearest = nearest.min(d);
                let reach: f64 = ws
                    .planar
                    .iter()
                    .map(|v| (m[0] * v[0] + m[1] * v[1]).abs())
                    .sum();
                worst = worst.max(reach / d);
            }
            if nearest > 0.0 {
                ws.tip[k] = rest.g * nearest / z;
                ws.tip_ratio[k] = worst * z / rest.g;
                return;
            }
        }
        ws.tip_from_hull += 1;
        ws.hull.clear();
        for v in &ws.axis_hull {
            ws.hull.push([v[0] + dx, v[1] + dy]);
        }
    } else {
        ws.contacts.clear();
        for (t, &(sb, cb)) in ws.trig.iter().zip(beta_sc) {
            ws.contacts
                .push([-p.h * cb - p.b * t.cbp, p.h * sb + p.b * t.sbp]);
        }
        crate::stability::convex_hull_into(&ws.contacts, &mut ws.sorted, &mut ws.hull);
    }
    let (tip, ratio) = rest::tip_values(&ws.hull, &ws.planar, rest.com, z, rest.g);
    ws.tip[k] = tip;
    ws.tip_ratio[k] = if have_gens { ratio } else { f64::NAN };
}

/// What [`evaluate_with`] and [`evaluate_thesis`] evaluate: the base of
/// modules `p` at `betas`, the samples, the transmission, what the model
/// guarantees and the base at rest.
struct Base<'a> {
    p: &'a CasterParams,
    betas: &'a [f64],
    plan: &'a SamplingPlan,
    tr: &'a Transmission,
    symmetry: ModelSymmetry,
    rest: Option<&'a AtRest>,
}

/// The capability of `base` (SPEC 8) with `Lambda_aug` in {B} from
/// `lambda_of(phis, trig, beta_sc)`: the body of [`evaluate_with`] and
/// [`evaluate_thesis`].
fn run(
    base: &Base,
    ws: &mut CapabilityWorkspace,
    mut lambda_of: impl FnMut(&[f64], &[WheelTrig], &[(f64, f64)]) -> Sym3,
) -> CapabilityValue {
    let &Base {
        p,
        betas,
        plan,
        tr,
        symmetry,
        rest,
    } = base;
    assert_eq!(
        ws.angles.samples, plan.samples,
        "workspace built for another K"
    );
    let k_all = plan.samples;
    // An off-centre centre of mass turns and mirrors with nothing.
    let symmetry = match rest {
        Some(r) if r.com != [0.0, 0.0] => ModelSymmetry::None,
        _ => symmetry,
    };
    let red = reduction(betas, plan, tr, symmetry);
    let beta_sc: Vec<(f64, f64)> = betas.iter().map(|b| b.sin_cos()).collect();
    let (h, b) = (p.h, p.b);
    let heading = plan.steering == Steering::Heading;
    ws.has_along = heading;
    ws.tip_from_hull = 0;
    if heading && rest.is_some_and(|r| r.com_height.is_some()) {
        ws.contacts.clear();
        for &(sb, cb) in &beta_sc {
            ws.contacts.push([-h * cb, h * sb]);
        }
        crate::stability::convex_hull_into(&ws.contacts, &mut ws.sorted, &mut ws.axis_hull);
        ws.axis_normals.clear();
        let (hull, com) = (&ws.axis_hull, rest.map_or([0.0, 0.0], |r| r.com));
        if hull.len() >= 3 {
            for i in 0..hull.len() {
                let (a, b) = (hull[i], hull[(i + 1) % hull.len()]);
                let (tx, ty) = (b[0] - a[0], b[1] - a[1]);
                let len = (tx * tx + ty * ty).sqrt();
                let m = [ty / len, -tx / len];
                ws.axis_normals
                    .push((m, m[0] * (a[0] - com[0]) + m[1] * (a[1] - com[1])));
            }
        }
    }
    for k in 0..k_all {
        if red.rep(k) != k {
            continue;
        }
        ws.set_sample(betas, &beta_sc, plan.steering, k);
        let lam = lambda_of(&ws.phis, &ws.trig, &beta_sc);
        let dir = heading.then(|| [ws.angles.cos_a[k], -ws.angles.sin_a[k]]);
        let mut have_gens = false;
        let mut have_planar = false;
        let value = if heading {
            // O(N^2) in wrench space, no inverse (see `heading`).
            if !lam.is_positive_definite() {
                nan_sample(dir)
            } else {
                ws.moments.clear();
                for t in &ws.trig {
                    ws.moments.push(heading::moments(t.s, t.c, h, p.r, b, tr));
                }
                if let Some(rest) = rest {
                    have_planar = heading_planar(
                        &mut ws.planar,
                        &lam,
                        &ws.moments,
                        (ws.angles.cos_a[k], ws.angles.sin_a[k]),
                        p.r,
                        b,
                        tr,
                        rest.com,
                    );
                }
                heading::sample(
                    &lam,
                    &ws.moments,
                    (ws.angles.cos_a[k], ws.angles.sin_a[k]),
                    p.r,
                    b,
                    tr,
                )
            }
        } else {
            match lam.inverse() {
                Some(li) => {
                    fill_generators(&mut ws.gens, &ws.trig, &li, p, tr);
                    have_gens = true;
                    sample_from_generators(&ws.gens, dir)
                }
                None => nan_sample(dir),
            }
        };
        ws.linear[k] = value.linear_min;
        ws.angular[k] = value.angular_min;
        ws.along[k] = value.linear_along.unwrap_or(f64::NAN);
        if let Some(rest) = rest {
            if !heading {
                ws.planar.clear();
                for a in &ws.gens {
                    ws.planar.push(rest::com_acceleration(*a, rest.com));
                }
                have_planar = have_gens;
            }
            rest_sample(ws, k, p, &beta_sc, rest, have_planar, heading);
        }
    }
    for k in 0..k_all {
        let r = red.rep(k);
        if r != k {
            ws.linear[k] = ws.linear[r];
            ws.angular[k] = ws.angular[r];
            ws.along[k] = ws.along[r];
            ws.linear_max[k] = ws.linear_max[r];
            ws.tip[k] = ws.tip[r];
            ws.tip_ratio[k] = ws.tip_ratio[r];
        }
    }
    let tipping = rest.is_some_and(|r| r.com_height.is_some());
    CapabilityValue {
        linear_min: Extreme::min_of(&ws.linear),
        angular_min: Extreme::min_of(&ws.angular),
        linear_along: heading.then(|| Extreme::min_of(&ws.along)),
        linear_max: rest.map(|_| Extreme::max_of(&ws.linear_max)),
        tip_over: tipping.then(|| Extreme::min_of(&ws.tip)),
        tip_ratio: tipping.then(|| Extreme::max_of(&ws.tip_ratio)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polar_and_mirror_placement_tests() {
        let polar4 = crate::model::polar_angles(4);
        assert!(is_polar(&polar4));
        assert!(is_mirror_symmetric(&polar4));
        let shifted: Vec<f64> = polar4.iter().map(|b| b + 0.3).collect();
        assert!(is_polar(&shifted));
        assert!(!is_mirror_symmetric(&shifted));
        assert!(!is_polar(&[0.0, 1.0, 2.0]));
        assert!(!is_polar(&[0.0, 0.0, TAU / 3.0]));
        assert!(is_mirror_symmetric(&[0.0, 1.0, -1.0]));
        let r = Reduction {
            period: 90,
            mirror: true,
        };
        assert_eq!(r.rep(0), 0);
        assert_eq!(r.rep(45), 45);
        assert_eq!(r.rep(46), 44);
        assert_eq!(r.rep(90), 0);
        assert_eq!(r.rep(359), 1);
    }

    /// `is_polar`'s tolerance is on the angle (radians), not on the index
    /// `x = angle / step`: with four wheels (`step = pi/2`) a wheel moved
    /// by `0.5 ANGLE_TOL` is still polar, by `1.5 ANGLE_TOL` it is not.
    #[test]
    fn polar_tolerance_is_an_angle() {
        let moved = |d: f64| {
            let mut b: Vec<f64> = crate::model::polar_angles(4)
                .iter()
                .map(|b| b + 0.3)
                .collect();
            b[2] += d;
            b
        };
        assert!(is_polar(&moved(0.5 * ANGLE_TOL)));
        assert!(!is_polar(&moved(1.5 * ANGLE_TOL)));
        assert!(!is_polar(&moved(-1.5 * ANGLE_TOL)));
    }

    /// `wrap` maps to `(-pi, pi]`: `pi` stays, `-pi` becomes `pi`, angles
    /// above `pi` come down by `2 pi`, slightly negative ones stay negative.
    #[test]
    fn wrap_is_onto_minus_pi_exclusive_to_pi() {
        use std::f64::consts::PI;
        assert_eq!(wrap(PI), PI);
        assert_eq!(wrap(-PI), PI);
        assert_eq!(wrap(1.25), 1.25);
        assert!((wrap(4.0) - (4.0 - TAU)).abs() <= 1e-15);
        assert!((wrap(-4.0) - (TAU - 4.0)).abs() <= 1e-15);
        assert!((wrap(7.5) - (7.5 - TAU)).abs() <= 1e-15);
        let w = wrap(-1e-13);
        assert!(w < 0.0 && (w + 1e-13).abs() <= 1e-15, "{w}");
        // Mirror symmetry through a sum just below 2 pi.
        assert!(is_mirror_symmetric(&[2.5, TAU - 2.5 - 1e-14]));
        assert!(!is_mirror_symmetric(&[2.5, TAU - 2.5 - 1e-10]));
    }
}

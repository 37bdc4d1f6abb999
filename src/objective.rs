//! The design objective: the condition number of the base's kinetic energy
//! matrix sampled over steering angles (SPEC 2). This is the hot path of
//! every job.
//!
//! For sample `k` the steering angles are `phi_i = a_k - beta_i` (`heading`:
//! the base translates, every wheel rolls the same way) or `phi_i = a_k`
//! (`common`), with `a_k = 2 pi k / K`. The metric is `kappa(Lambda_v,aug)`
//! (`translational`) or `kappa(D Lambda_aug D)` (`full`), and the objective is
//! `f = w_max max_k kappa_k + w_mean mean_k kappa_k`.
//!
//! [`evaluate`] allocates nothing once its [`Workspace`] exists (the
//! workspace holds every column for its `K`; only a design with more than
//! 16 wheels grows the wheel list, once) and calls no trigonometric
//! function beyond two per wheel. The translational metric of the thesis
//! model (a Schur complement per wheel, rational in `phi`) tabulates the
//! frame-{E} matrix `Lambda^E(phi)` once per evaluation on the sample grid
//! (half of it, by the symmetry `Lambda^E(-phi) = D1 Lambda^E(phi) D1`);
//! every wheel on the grid reads it with an index shift, a wheel off the
//! grid is evaluated sample by sample, and one that mirrors another about a
//! grid angle reads that wheel's values backwards. The `full` metric and the
//! physical model's translational block are sums of `Lambda^E`, whose entries
//! are trigonometric polynomials of degree three: `lambda_aug_fourier`
//! sums them once per design, for any number and placement of wheels. A 2x2
//! symmetric matrix is carried as `m0 I + [[u, v], [v, -u]]`, so rotating it
//! by `theta` rotates `(u, v)` by `2 theta` and its condition number is
//! `(m0 + |(u, v)|) / (m0 - |(u, v)|)`; a 3x3 one's extreme eigenvalues come
//! from its [`Arrowhead`] form. The sample loops vectorise (structure of
//! arrays) and are also compiled for AVX2, chosen at run time with
//! bit-identical results.

use serde::{Deserialize, Serialize};

use crate::model::CasterParams;
use crate::opspace::{
    self, Arrowhead, Fourier3, Harmonics, LambdaSeries, Sym2, Sym3, WheelKernel, kappa_from,
};
use crate::physical::{self, MotorRotors, Physical, PhysicalKernel};

/// Which kinetic energy a design is evaluated with: the thesis's chain
/// (SPEC 1–2) or the physical model (SPEC 7) with its chassis, bodies and the
/// sizing block's motor rotors. `Copy`: the optimiser holds one per job.
// The physical variant carries its rotors inline (no heap in the hot path);
// a job builds one model and passes it by reference.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum InertiaModel {
    /// `Lambda_aug = sum_i Lambda_i` (4.9); `translational` is
    /// `kappa(Lambda_v,aug)` (4.19).
    #[default]
    Thesis,
    /// `Lambda_aug = Lambda_chassis + sum_i (B_J_i^-1)^T A_phys B_J_i^-1`;
    /// `translational` is `kappa` of its top-left 2x2 block (SPEC 7).
    Physical {
        physical: Physical,
        motors: MotorRotors,
    },
}

/// What the sample loops need of a model: the frame-{E} matrix of one
/// wheel, its translational part, and a constant added in {B}.
trait Kernel {
    /// Whether `Lambda^E(-phi) = D1 Lambda^E(phi) D1`, `D1 = diag(-1, 1, 1)`,
    /// so that half of the grid is enough.
    const MIRROR: bool;
    /// Whether the translational matrix is a Schur complement (the thesis's
    /// `Lambda_v`, rational in `phi`, sampled wheel by wheel) or a block of
    /// `Lambda^E` (a trigonometric polynomial, summed before sampling).
    const SCHUR: bool;
    /// The translational matrix in {E}: `Lambda_v^E` (the Schur complement,
    /// 4.13) for the thesis, the top-left block of `Lambda^E` for the
    /// physical model.
    fn xy(&self, h: &Harmonics) -> Sym2;
    /// [`Kernel::xy`] with the `zz` entry of `Lambda^E` (for the error bound
    /// of the Schur complement; infinite when there is none).
    fn xy_zz(&self, h: &Harmonics) -> (Sym2, f64);
    /// A matrix added to every sample's sum in {B} (the chassis).
    fn offset(&self) -> Option<Sym3>;
    /// `Lambda^E(phi)` as a trigonometric polynomial.
    fn fourier(&self) -> Fourier3;
}

impl Kernel for LambdaSeries {
    const MIRROR: bool = true;
    const SCHUR: bool = true;
    #[inline(always)]
    fn xy(&self, h: &Harmonics) -> Sym2 {
        LambdaSeries::at(self, h).schur_xy()
    }
    #[inline(always)]
    fn xy_zz(&self, h: &Harmonics) -> (Sym2, f64) {
        let l = LambdaSeries::at(self, h);
        (l.schur_xy(), l.zz)
    }
    #[inline(always)]
    fn offset(&self) -> Option<Sym3> {
        None
    }
    fn fourier(&self) -> Fourier3 {
        LambdaSeries::fourier(self)
    }
}

impl Kernel for PhysicalKernel {
    const MIRROR: bool = false;
    const SCHUR: bool = false;
    #[inline(always)]
    fn xy(&self, h: &Harmonics) -> Sym2 {
        let l = self.series.at(h);
        Sym2 {
            xx: l.xx,
            xy: l.xy,
            yy: l.yy,
        }
    }
    #[inline(always)]
    fn xy_zz(&self, h: &Harmonics) -> (Sym2, f64) {
        (self.xy(h), f64::INFINITY)
    }
    #[inline(always)]
    fn offset(&self) -> Option<Sym3> {
        Some(self.chassis)
    }
    fn fourier(&self) -> Fourier3 {
        self.series.fourier()
    }
}

/// Which kinetic energy matrix the condition number is taken of (SPEC 2),
/// or which acceleration capability is the objective (SPEC 8).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Metric {
    /// `kappa(Lambda_v,aug)`, the thesis's (4.19).
    #[default]
    Translational,
    /// `kappa(D Lambda_aug D)`, `D = diag(1, 1, 1/L)`.
    Full,
    /// Per sample `1 / linear_min` [s^2/m] (SPEC 8); needs both motor
    /// ratings. [`evaluate_model`] leaves the translational `kappa_k` for it;
    /// the objective comes from [`crate::capability::assess`].
    LinearAcceleration,
    /// Per sample `1 / angular_min` [s^2/rad] (SPEC 8), as
    /// [`Metric::LinearAcceleration`].
    AngularAcceleration,
}

impl Metric {
    /// The name as written in files.
    #[must_use]
    pub fn as_str(&self) -> &'static str {
        match self {
            Metric::Translational => "translational",
            Metric::Full => "full",
            Metric::LinearAcceleration => "linear_acceleration",
            Metric::AngularAcceleration => "angular_acceleration",
        }
    }

    /// Whether the metric is an acceleration capability (SPEC 8).
    #[must_use]
    pub fn is_acceleration(&self) -> bool {
        matches!(
            self,
            Metric::LinearAcceleration | Metric::AngularAcceleration
        )
    }
}

impl Steering {
    /// The name as written in files.
    #[must_use]
    pub fn as_str(&self) -> &'static str {
        match self {
            Steering::Heading => "heading",
            Steering::Common => "common",
        }
    }

    /// What the sample angle is, in prose: "heading" (where the base
    /// drives) or "steering angle" (the common angle of every wheel).
    #[must_use]
    pub fn noun(&self) -> &'static str {
        match self {
            Steering::Heading => "heading",
            Steering::Common => "steering angle",
        }
    }
}

/// How the steering angles follow the sample angle `a_k` (SPEC 2).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Steering {
    /// `phi_i = a_k - beta_i`: pure translation in direction `a_k`, every
    /// wheel rolling the same way (thesis Figs. 4.15–4.19).
    #[default]
    Heading,
    /// `phi_i = a_k` for every wheel (the Dynamically Isotropic Configuration theorem).
    Common,
}

/// The objective's settings, validated (see [`crate::spec`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjectiveConfig {
    pub metric: Metric,
    pub steering: Steering,
    /// Number of samples `K >= 1`.
    pub samples: usize,
    /// Weight of the worst case, `>= 0`.
    pub w_max: f64,
    /// Weight of the mean, `>= 0`.
    pub w_mean: f64,
    /// Characteristic length `L` of the `full` metric; `None` means `h`.
    pub characteristic_length: Option<f64>,
}

impl Default for ObjectiveConfig {
    fn default() -> Self {
        ObjectiveConfig {
            metric: Metric::default(),
            steering: Steering::default(),
            samples: 360,
            w_max: 0.5,
            w_mean: 0.5,
            characteristic_length: None,
        }
    }
}

impl ObjectiveConfig {
    /// Sample angle `a_k = 2 pi k / K` [rad].
    #[must_use]
    pub fn angle(&self, k: usize) -> f64 {
        std::f64::consts::TAU * k as f64 / self.samples as f64
    }

    /// Steering angle of the wheel at `beta` for sample angle `a` (SPEC 2).
    #[must_use]
    pub fn steering_angle(&self, a: f64, beta: f64) -> f64 {
        match self.steering {
            Steering::Heading => a - beta,
            Steering::Common => a,
        }
    }
}

/// The value of the objective for one design.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ObjectiveValue {
    /// `max_k kappa_k`.
    pub kappa_max: f64,
    /// `mean_k kappa_k`.
    pub kappa_mean: f64,
    /// `w_max kappa_max + w_mean kappa_mean`.
    pub objective: f64,
    /// Index `k` of the worst sample.
    pub worst_sample: usize,
}

#[derive(Clone, Copy, Debug, Default)]
struct WheelSlot {
    /// `cos 2 beta`, `sin 2 beta`, `cos beta`, `sin beta`.
    c2: f64,
    s2: f64,
    cb: f64,
    sb: f64,
    /// Grid shift `m` with `phi = a_(k - m)`, when the wheel is on the grid.
    shift: Option<usize>,
    /// `(i, m)` when the wheel is off the grid and mirrors wheel `i < self`
    /// about the grid angle `a_m`: `beta = a_m - beta_i` (to 1e-13 rad).
    mirror_of: Option<(usize, usize)>,
}

/// Scratch space of [`evaluate`] for a fixed number of samples: the sample
/// grid's sines and cosines, the tables of `Lambda^E` and the per-sample sums.
/// Build it once per thread and reuse it for every design.
#[derive(Clone, Debug)]
pub struct Workspace {
    samples: usize,
    cos_a: Vec<f64>,
    sin_a: Vec<f64>,
    /// `cos n a_k`, `sin n a_k` of the grid, `n = 1, 2, 3`.
    grid: HarmonicGrid,
    t_m0: Vec<f64>,
    t_u: Vec<f64>,
    t_v: Vec<f64>,
    /// `zz` of `Lambda^E` beside the table (or one wheel's samples).
    t_zz: Vec<f64>,

    acc_m0: Vec<f64>,
    acc_u: Vec<f64>,
    acc_v: Vec<f64>,
    /// The `full` metric's per-sample arrowhead and root iterates.
    arrow: Arrow,
    /// The steering pattern of the last [`Workspace::setup_wheels`].
    steering: Steering,
    kappa: Vec<f64>,
    /// Smallest eigenvalue of every sample (fast path).
    lo: Vec<f64>,
    /// Samples the fast path could not vouch for (see [`evaluate_model`]).
    flag: Vec<bool>,
    /// Samples of the last `full` evaluation whose Newton iteration did not
    /// settle and that were solved by Jacobi instead.
    jacobi: usize,
    /// One off-grid wheel's `(m0, u, v, zz)` at every sample.
    scratch: Columns,
    /// Whether the sample loops may use AVX2 (see [`Workspace::set_vector_extensions`]).
    vector_extensions: bool,
    wheels: Vec<WheelSlot>,
}

/// Per sample: the arrowhead `d1, d2, z, p1 = q1^2, p2 = q2^2` of the
/// `full` metric ([`full`]), the iterates for its smallest and largest
/// eigenvalue, and whether both have converged.
#[derive(Clone, Debug)]
struct Arrow {
    d1: Vec<f64>,
    d2: Vec<f64>,
    z: Vec<f64>,
    p1: Vec<f64>,
    p2: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    done: Vec<bool>,
    finite: Vec<bool>,
}

impl Arrow {
    fn new(k: usize) -> Self {
        let z = vec![0.0; k];
        Arrow {
            d1: z.clone(),
            d2: z.clone(),
            z: z.clone(),
            p1: z.clone(),
            p2: z.clone(),
            lo: z.clone(),
            hi: z,
            done: vec![false; k],
            finite: vec![false; k],
        }
    }
}

/// Four columns of `K` numbers.
#[derive(Clone, Debug)]
struct Columns {
    m0: Vec<f64>,
    u: Vec<f64>,
    v: Vec<f64>,
    zz: Vec<f64>,
}

impl Workspace {
    /// A workspace for `samples` steering samples (`K >= 1`).
    ///
    /// # Panics
    /// If `samples == 0`.
    #[must_use]
    pub fn new(samples: usize) -> Self {
        assert!(samples > 0, "at least one sample");
        let (sin_a, cos_a): (Vec<f64>, Vec<f64>) = (0..samples)
            .map(|k| (std::f64::consts::TAU * k as f64 / samples as f64).sin_cos())
            .unzip();
        Workspace {
            samples,
            grid: HarmonicGrid::of_grid(samples),
            cos_a,
            sin_a,
            t_m0: vec![0.0; samples],
            t_u: vec![0.0; samples],
            t_v: vec![0.0; samples],
            t_zz: vec![0.0; samples],

            acc_m0: vec![0.0; samples],
            acc_u: vec![0.0; samples],
            acc_v: vec![0.0; samples],
            arrow: Arrow::new(samples),
            steering: Steering::Heading,
            kappa: vec![0.0; samples],
            lo: vec![0.0; samples],
            flag: vec![false; samples],
            jacobi: 0,
            scratch: Columns {
                m0: vec![0.0; samples],
                u: vec![0.0; samples],
                v: vec![0.0; samples],
                zz: vec![0.0; samples],
            },
            vector_extensions: true,
            wheels: Vec::with_capacity(16),
        }
    }

    /// Whether the sample loops may use the CPU's AVX2 when it has it (the
    /// default) or must keep to baseline x86-64. The results are
    /// bit-identical either way; this is for tests and benchmarks.
    pub fn set_vector_extensions(&mut self, allowed: bool) {
        self.vector_extensions = allowed;
    }

    /// The number of samples `K`.
    #[must_use]
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// How many samples the last evaluation recomputed in double-double
    /// (0 for the designs of the shipped problems: their fast path vouches
    /// for every sample).
    #[must_use]
    pub fn refined(&self) -> usize {
        self.flag.iter().filter(|&&f| f).count()
    }

    /// Whether the last evaluation recomputed sample `q` in double-double.
    ///
    /// # Panics
    /// If `q >= K`.
    #[must_use]
    pub fn refined_at(&self, q: usize) -> bool {
        self.flag[q]
    }

    /// How many samples of the last evaluation of the `full` metric fell
    /// back from the arrowhead's Newton iteration to Jacobi (0 for ordinary
    /// designs: Newton settles from its bounds in a few passes).
    #[must_use]
    pub fn jacobi(&self) -> usize {
        self.jacobi
    }

    /// `kappa_k` of the last [`evaluate`], `k = 0 .. K-1`.
    #[must_use]
    pub fn kappas(&self) -> &[f64] {
        &self.kappa
    }

    fn setup_wheels(&mut self, betas: &[f64], steering: Steering) {
        let k = self.samples as f64;
        self.steering = steering;
        self.wheels.clear();
        for &beta in betas {
            let (s2, c2) = (2.0 * beta).sin_cos();
            let (sb, cb) = beta.sin_cos();
            let shift = match steering {
                Steering::Common => Some(0),
                Steering::Heading => {
                    let m = beta.rem_euclid(std::f64::consts::TAU) / std::f64::consts::TAU * k;
                    let mr = m.round();
                    if (m - mr).abs() < 1e-9 * k.max(1.0) {
                        Some((mr as usize) % self.samples)
                    } else {
                        None
                    }
                }
            };
            let mirror_of = match (steering, shift) {
                (Steering::Heading, None) => {
                    self.wheels
                        .iter()
                        .zip(betas)
                        .enumerate()
                        .find_map(|(i, (wi, &bi))| {
                            if wi.shift.is_some() || wi.mirror_of.is_some() {
                                return None;
                            }
                            let m = (bi + beta) / std::f64::consts::TAU * k;
                            let mr = m.round();
                            let err = (m - mr) * std::f64::consts::TAU / k;
                            (err.abs() < 1e-13)
                                .then(|| (i, (mr as i64).rem_euclid(self.samples as i64) as usize))
                        })
                }
                _ => None,
            };
            self.wheels.push(WheelSlot {
                c2,
                s2,
                cb,
                sb,
                shift,
                mirror_of,
            });
        }
    }
}

/// Evaluates the objective of the base with identical modules `p` placed at
/// `betas` in the thesis model (SPEC 2), leaving `kappa_k` in `ws`
/// ([`Workspace::kappas`]).
///
/// # Panics
/// If `ws` was built for another number of samples than `cfg.samples`.
pub fn evaluate(
    p: &CasterParams,
    betas: &[f64],
    cfg: &ObjectiveConfig,
    ws: &mut Workspace,
) -> ObjectiveValue {
    evaluate_model(p, betas, cfg, &InertiaModel::Thesis, ws)
}

/// Evaluates the objective in either model (SPEC 2, SPEC 7), leaving
/// `kappa_k` in `ws`.
///
/// # Panics
/// If `ws` was built for another number of samples than `cfg.samples`.
pub fn evaluate_model(
    p: &CasterParams,
    betas: &[f64],
    cfg: &ObjectiveConfig,
    model: &InertiaModel,
    ws: &mut Workspace,
) -> ObjectiveValue {
    assert_eq!(ws.samples, cfg.samples, "workspace built for another K");
    ws.setup_wheels(betas, cfg.steering);
    ws.jacobi = 0;
    let length = cfg.characteristic_length.unwrap_or(p.h);
    match model {
        InertiaModel::Thesis => {
            let series = LambdaSeries::new(&WheelKernel::new(p));
            let zz_min = dispatch(&series, cfg.metric, ws, length);
            // Absolute error bound of the fast path's matrices (see
            // `ROUNDING`): a sample whose smallest eigenvalue is below
            // `threshold` may be off by more than `TOLERANCE` relative and
            // is recomputed in double-double.
            let [xx, yy, zz, xz, yz] = series.entry_bounds();
            let n = betas.len() as f64;
            // `Lambda^E = K^T A K` is formed from `A K`, whose terms cancel
            // when `A` is nearly singular (a heavy base share far out): its
            // rounding is of the order of `|A| |K|^2`, `K = E_J^-1` (entries
            // up to `(b + h) / b`, `h / r`, `1 / b`, `1 / r`).
            let ic = crate::dynamics::InertiaCoeffs::of(p);
            let a_norm = ic.a11 + ic.hb + ic.a22 + 2.0 * ic.a33 + 2.0 * ic.rh2;
            let k_max = inverse_jacobian_bound(p);
            let ak = a_norm * k_max * k_max;
            let delta = match cfg.metric {
                Metric::Translational
                | Metric::LinearAcceleration
                | Metric::AngularAcceleration => {
                    // The Schur complement `xx - xz^2 / zz` also carries the
                    // errors of `xz^2 / zz`, amplified where `zz` is small.
                    let schur = (xz * xz + yz * yz) / zz_min * (1.0 + zz / zz_min);
                    ROUNDING * n * (xx + yy + schur + ak)
                }
                Metric::Full => {
                    let il = 1.0 / length;
                    ROUNDING
                        * n
                        * (xx + yy + zz * il * il + 2.0 * (xz + yz) * il + ak * (1.0 + il).powi(2))
                }
            };
            if flag_unvouched(ws, delta) {
                refine(p, cfg, ws);
            }
        }
        InertiaModel::Physical { physical, motors } => {
            // No Schur complement: the translational block is read directly.
            // `A_phys` once: for the kernel and for the error bound.
            let a = physical.joint_inertia(p, motors);
            let kernel = crate::physical::PhysicalKernel::new(p, &a, physical.lambda_chassis());
            dispatch(&kernel, cfg.metric, ws, length);
            // Absolute error bound of the fast path's matrices, as in the
            // thesis branch: the series' entries (each bounded by the sum
            // of its coefficients' magnitudes, 8-point DFT and evaluation
            // carrying PHYSICAL_SERIES_ROUNDING of it), the cancellation
            // inside `E_J^-T A E_J^-1` (`|A| |E_J^-1|^2`: a heavy rotor
            // reflected through a small offset), and the chassis.
            let [xx, xy, xz, yy, yz, zz] = kernel.series.entry_bounds();
            let ch = kernel.chassis;
            let a_norm: f64 = a.iter().flatten().map(|v| v.abs()).sum();
            let k_max = inverse_jacobian_bound(p);
            let ak = a_norm * k_max * k_max;
            let n = betas.len() as f64;
            let sr = PHYSICAL_SERIES_ROUNDING;
            let delta = match cfg.metric {
                Metric::Translational
                | Metric::LinearAcceleration
                | Metric::AngularAcceleration => {
                    ROUNDING * (n * (sr * (xx + yy + 2.0 * xy) + ak) + ch.xx.abs() + ch.yy.abs())
                }
                Metric::Full => {
                    let il = 1.0 / length;
                    let series = xx + yy + 2.0 * xy + zz * il * il + 2.0 * (xz + yz) * il;
                    let chassis = ch.xx.abs()
                        + ch.yy.abs()
                        + (ch.zz.abs() * il + 2.0 * (ch.xz.abs() + ch.yz.abs())) * il;
                    ROUNDING * (n * (sr * series + ak * (1.0 + il).powi(2)) + chassis)
                }
            };
            if flag_unvouched(ws, delta) {
                refine_physical(p, physical, motors, cfg, ws);
            }
        }
    }
    summarize(cfg, &ws.kappa)
}

/// A bound on the entries of `E_J^-1` (3.10): `(b + h) / b`, `h / r`,
/// `1 / b`, `1 / r`, the scale of the cancellation in `E_J^-T A E_J^-1`.
fn inverse_jacobian_bound(p: &CasterParams) -> f64 {
    ((p.b + p.h) / p.b)
        .max(p.h / p.r)
        .max(1.0 / p.b)
        .max(1.0 / p.r)
}

/// Flags the samples of `ws` that the fast path cannot vouch for, given
/// the absolute error bound `delta` of its matrices: a smallest eigenvalue
/// not above `2 delta / TOLERANCE` (then `kappa` may be off by more than
/// `TOLERANCE` relative), NaN, or a non-finite `kappa`. Whether any was.
fn flag_unvouched(ws: &mut Workspace, delta: f64) -> bool {
    let threshold = 2.0 * delta / TOLERANCE;
    let mut flagged = false;
    for q in 0..ws.samples {
        let f = ws.lo[q].is_nan() || ws.lo[q] <= threshold || !ws.kappa[q].is_finite();
        ws.flag[q] = f;
        flagged |= f;
    }
    flagged
}

/// Runs the fast path ([`run`]) compiled for AVX2 when the CPU has it and
/// the workspace allows it, for the baseline x86-64 (SSE2) otherwise. The
/// two give bit-identical results: the loops neither fuse multiply-adds nor
/// reorder sums, so only the width of the vector registers differs.
fn dispatch<K: Kernel>(kernel: &K, metric: Metric, ws: &mut Workspace, length: f64) -> f64 {
    #[cfg(target_arch = "x86_64")]
    {
        if ws.vector_extensions && std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2, checked just above.
            return unsafe { run_avx2(kernel, metric, ws, length) };
        }
    }
    run(kernel, metric, ws, length)
}

/// [`run`] compiled with AVX2 (every loop below it is inlined into it).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn run_avx2<K: Kernel>(kernel: &K, metric: Metric, ws: &mut Workspace, length: f64) -> f64 {
    run(kernel, metric, ws, length)
}

/// Runs the fast path; returns the smallest `zz` of `Lambda^E` met by the
/// translational metric (infinite otherwise).
#[inline(always)]
fn run<K: Kernel>(kernel: &K, metric: Metric, ws: &mut Workspace, length: f64) -> f64 {
    match metric {
        Metric::Translational | Metric::LinearAcceleration | Metric::AngularAcceleration => {
            translational(kernel, ws)
        }
        Metric::Full => {
            full(kernel, ws, length);
            f64::INFINITY
        }
    }
}

/// [`evaluate`] with every sample computed in double-double (the path that
/// `evaluate` takes for the samples its fast path cannot vouch for): a
/// reference for tests, some 100 times slower.
///
/// # Panics
/// As [`evaluate`].
pub fn evaluate_exact(
    p: &CasterParams,
    betas: &[f64],
    cfg: &ObjectiveConfig,
    ws: &mut Workspace,
) -> ObjectiveValue {
    assert_eq!(ws.samples, cfg.samples, "workspace built for another K");
    ws.setup_wheels(betas, cfg.steering);
    ws.jacobi = 0;
    ws.flag.fill(true);
    refine(p, cfg, ws);
    summarize(cfg, &ws.kappa)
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
const ROUNDING: f64 = 2.0 * f64::EPSILON;

/// The physical model's series ([`crate::physical::PhysicalSeries`]) carry
/// more rounding than the thesis's closed forms: each coefficient is an
/// 8-point DFT (weights up to 1/4) of entries bounded by the coefficients'
/// magnitude sum, and an entry sums five terms; 16 bounds both.
const PHYSICAL_SERIES_ROUNDING: f64 = 16.0;

/// Recomputes in double-double ([`crate::exact`]) every sample that the
/// fast path flagged: those whose smallest eigenvalue is not above the
/// threshold that the error bound sets, or that came out non-finite. The
/// steering angles (as sines and cosines) are those of the fast path.
fn refine(p: &CasterParams, cfg: &ObjectiveConfig, ws: &mut Workspace) {
    use crate::exact::KernelDd;
    let kernel = KernelDd::new(p);
    let l = cfg.characteristic_length.unwrap_or(p.h);
    refine_samples(cfg, ws, l, None, |s, c| kernel.lambda_e(s, c));
}

/// [`refine`] for the physical model (issue 18 item 7): `Lambda_aug =
/// Lambda_chassis + sum_i R_i Lambda^E_i R_i^T` in double-double, with
/// `A_phys` formed exactly ([`crate::physical::Physical::joint_inertia_dd`]),
/// the translational metric read off the translational block (no Schur
/// complement, as the fast path).
fn refine_physical(
    p: &CasterParams,
    physical: &crate::physical::Physical,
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
fn refine_samples(
    cfg: &ObjectiveConfig,
    ws: &mut Workspace,
    length: f64,
    chassis: Option<crate::exact::Sym3Dd>,
    lambda_e: impl Fn(f64, f64) -> crate::exact::Sym3Dd,
) {
    use crate::exact::{Dd, kappa2, kappa3, schur_xy};
    let k = ws.samples;
    let il = Dd::from(1.0) / Dd::from(length);
    let schur = chassis.is_none() && !matches!(cfg.metric, Metric::Full);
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
                    (ws.sin_a[j], ws.cos_a[j])
                }
                None => {
                    let (sa, ca) = (ws.sin_a[q], ws.cos_a[q]);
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
                let [xx, xy, xz, yy, yz, zz] = le;
                let m0 = (xx + yy) * 0.5;
                let u = (xx - yy) * 0.5;
                let u2 = u * c2 + xy * s2;
                let v2 = xy * c2 - u * s2;
                let r = [
                    m0 + u2,
                    v2,
                    xz * cb + yz * sb,
                    m0 - u2,
                    yz * cb - xz * sb,
                    zz,
                ];
                for (a, x) in acc3.iter_mut().zip(r) {
                    *a = *a + x;
                }
            }
        }
        ws.kappa[q] = match (cfg.metric, schur) {
            (Metric::Full, _) => {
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

fn summarize(cfg: &ObjectiveConfig, kappa: &[f64]) -> ObjectiveValue {
    let mut max = f64::NEG_INFINITY;
    let mut worst = 0;
    let mut sum = 0.0;
    for (k, &x) in kappa.iter().enumerate() {
        // NaN counts as the worst possible value.
        let x = if x.is_nan() { f64::INFINITY } else { x };
        if x > max {
            max = x;
            worst = k;
        }
        sum += x;
    }
    let mean = sum / kappa.len() as f64;
    ObjectiveValue {
        kappa_max: max,
        kappa_mean: mean,
        objective: cfg.w_max * max + cfg.w_mean * mean,
        worst_sample: worst,
    }
}

/// `cos n x_k`, `sin n x_k` (`n = 1, 2, 3`) of a set of angles, as a
/// structure of arrays so that the sample loops vectorise.
#[derive(Clone, Debug)]
struct HarmonicGrid {
    c1: Vec<f64>,
    c2: Vec<f64>,
    c3: Vec<f64>,
    s1: Vec<f64>,
    s2: Vec<f64>,
    s3: Vec<f64>,
}

impl HarmonicGrid {
    fn zeros(k: usize) -> Self {
        let z = vec![0.0; k];
        HarmonicGrid {
            c1: z.clone(),
            c2: z.clone(),
            c3: z.clone(),
            s1: z.clone(),
            s2: z.clone(),
            s3: z,
        }
    }

    /// The sample grid `a_k = 2 pi k / K`, every harmonic from its own
    /// `sin_cos` (the most accurate table).
    fn of_grid(k: usize) -> Self {
        let mut g = HarmonicGrid::zeros(k);
        for j in 0..k {
            let a = std::f64::consts::TAU * j as f64 / k as f64;
            (g.s1[j], g.c1[j]) = a.sin_cos();
            (g.s2[j], g.c2[j]) = (2.0 * a).sin_cos();
            (g.s3[j], g.c3[j]) = (3.0 * a).sin_cos();
        }
        g
    }

    /// The harmonics of sample `j`.
    #[inline(always)]
    fn at(&self, j: usize) -> Harmonics {
        Harmonics {
            c: [self.c1[j], self.c2[j], self.c3[j]],
            s: [self.s1[j], self.s2[j], self.s3[j]],
        }
    }
}

/// The translational `Lambda^E` as `(m0, u, v)` and its `zz` entry at the
/// first `n` angles of `h`, into `m0, u, v, zz`. One straight loop: it
/// vectorises.
#[inline(always)]
fn tabulate_xy<K: Kernel>(series: &K, h: &HarmonicGrid, n: usize, out: [&mut [f64]; 4]) {
    let [m0, u, v, zz] = out;
    let (m0, u, v, zz) = (&mut m0[..n], &mut u[..n], &mut v[..n], &mut zz[..n]);
    let (c1, c2, c3) = (&h.c1[..n], &h.c2[..n], &h.c3[..n]);
    let (s1, s2, s3) = (&h.s1[..n], &h.s2[..n], &h.s3[..n]);
    for j in 0..n {
        let hj = Harmonics {
            c: [c1[j], c2[j], c3[j]],
            s: [s1[j], s2[j], s3[j]],
        };
        [m0[j], u[j], v[j], zz[j]] = muv_zz(series, &hj);
    }
}

/// The translational `Lambda^E` at the angle with harmonics `h` as
/// `[m0, u, v]` (`m0 I + [[u, v], [v, -u]]`), and its `zz` entry.
#[inline(always)]
fn muv_zz<K: Kernel>(series: &K, h: &Harmonics) -> [f64; 4] {
    let (l, zz) = series.xy_zz(h);
    [0.5 * (l.xx + l.yy), 0.5 * (l.xx - l.yy), l.xy, zz]
}

/// The smallest entry of `x` (NaN entries are skipped; infinite for none),
/// lane by lane so that it vectorises.
#[inline(always)]
fn min_of(x: &[f64]) -> f64 {
    let mut lanes = [f64::INFINITY; 4];
    let mut chunks = x.chunks_exact(4);
    for c in &mut chunks {
        for (l, &v) in lanes.iter_mut().zip(c) {
            *l = if v < *l { v } else { *l };
        }
    }
    let mut m = lanes[0].min(lanes[1]).min(lanes[2].min(lanes[3]));
    for &v in chunks.remainder() {
        m = m.min(v);
    }
    m
}

/// Tabulates the translational `Lambda^E(a_j)` as `(m0, u, v)` on the whole
/// grid; for a mirror-symmetric kernel it computes `j = 0 ..= K/2` and
/// mirrors the rest (`v -> -v` under `phi -> -phi`).
#[inline(always)]
fn tabulate_translational<K: Kernel>(series: &K, ws: &mut Workspace) -> f64 {
    let k = ws.samples;
    let half = k / 2;
    let last = if K::MIRROR { half.min(k - 1) } else { k - 1 };
    tabulate_xy(
        series,
        &ws.grid,
        last + 1,
        [&mut ws.t_m0, &mut ws.t_u, &mut ws.t_v, &mut ws.t_zz],
    );
    let zz_min = min_of(&ws.t_zz[..=last]);
    if K::MIRROR {
        for j in half + 1..k {
            ws.t_m0[j] = ws.t_m0[k - j];
            ws.t_u[j] = ws.t_u[k - j];
            ws.t_v[j] = -ws.t_v[k - j];
        }
    }
    zz_min
}

/// The translational metric of a model whose translational matrix is a
/// block of `Lambda_aug`: the block's polynomial in the sample angle
/// ([`lambda_aug_fourier`]) evaluated at every sample.
#[inline(always)]
fn translational_block<K: Kernel>(series: &K, ws: &mut Workspace) {
    let k = ws.samples;
    let total = lambda_aug_fourier(series, ws);
    let g = &ws.grid;
    let (c1, c2, c3) = (&g.c1[..k], &g.c2[..k], &g.c3[..k]);
    let (s1, s2, s3) = (&g.s1[..k], &g.s2[..k], &g.s3[..k]);
    let (lo_out, kappa) = (&mut ws.lo[..k], &mut ws.kappa[..k]);
    for q in 0..k {
        let h = Harmonics {
            c: [c1[q], c2[q], c3[q]],
            s: [s1[q], s2[q], s3[q]],
        };
        let (xx, xy, yy) = (
            Fourier3::entry(&total.xx, &h),
            Fourier3::entry(&total.xy, &h),
            Fourier3::entry(&total.yy, &h),
        );
        let m0 = 0.5 * (xx + yy);
        let u = 0.5 * (xx - yy);
        let rad = (u * u + xy * xy).sqrt();
        let (lo, hi) = (m0 - rad, m0 + rad);
        lo_out[q] = lo;
        kappa[q] = kappa_from(lo, hi);
    }
}

#[inline(always)]
fn translational<K: Kernel>(series: &K, ws: &mut Workspace) -> f64 {
    if !K::SCHUR {
        translational_block(series, ws);
        return f64::INFINITY;
    }
    let k = ws.samples;
    let mut zz_min = f64::INFINITY;
    if ws.wheels.iter().any(|w| w.shift.is_some()) {
        zz_min = tabulate_translational(series, ws);
    }
    ws.acc_m0.fill(0.0);
    ws.acc_u.fill(0.0);
    ws.acc_v.fill(0.0);
    for w in &ws.wheels {
        // Rotation by -beta turns (u, v) by -2 beta.
        let (c2, s2) = (w.c2, w.s2);
        if let Some(m) = w.shift {
            // Sample q reads table entry (q - m) mod K: two contiguous runs.
            let (lo, hi) = (k - m, m);
            accumulate(
                &mut ws.acc_m0[..hi],
                &mut ws.acc_u[..hi],
                &mut ws.acc_v[..hi],
                &ws.t_m0[lo..],
                &ws.t_u[lo..],
                &ws.t_v[lo..],
                c2,
                s2,
            );
            accumulate(
                &mut ws.acc_m0[hi..],
                &mut ws.acc_u[hi..],
                &mut ws.acc_v[hi..],
                &ws.t_m0[..lo],
                &ws.t_u[..lo],
                &ws.t_v[..lo],
                c2,
                s2,
            );
        }
    }
    // Off the grid: phi = a_q - beta by angle addition, evaluated sample by
    // sample. A wheel whose placement mirrors an evaluated one's about a grid
    // angle reads the evaluated wheel's values backwards instead.
    for i in 0..ws.wheels.len() {
        let w = ws.wheels[i];
        if w.shift.is_some() || w.mirror_of.is_some() {
            continue;
        }
        let s = &mut ws.scratch;
        let zz = off_grid_wheel(
            series,
            (&ws.cos_a, &ws.sin_a),
            &w,
            [&mut s.m0, &mut s.u, &mut s.v, &mut s.zz],
            [&mut ws.acc_m0, &mut ws.acc_u, &mut ws.acc_v],
        );
        zz_min = zz_min.min(zz);
        if K::MIRROR {
            for j in i + 1..ws.wheels.len() {
                let wj = ws.wheels[j];
                if let Some((_, m)) = wj.mirror_of.filter(|&(of, _)| of == i) {
                    accumulate_mirrored(
                        &ws.scratch,
                        m,
                        &wj,
                        &mut ws.acc_m0,
                        &mut ws.acc_u,
                        &mut ws.acc_v,
                    );
                }
            }
        }
    }
    let (om, ou, ov) = match series.offset() {
        Some(o) => (0.5 * (o.xx + o.yy), 0.5 * (o.xx - o.yy), o.xy),
        None => (0.0, 0.0, 0.0),
    };
    let (am, au, av) = (&ws.acc_m0[..k], &ws.acc_u[..k], &ws.acc_v[..k]);
    let (lo_out, kappa) = (&mut ws.lo[..k], &mut ws.kappa[..k]);
    for q in 0..k {
        // sqrt of the sum of squares, not hypot: no overflow is possible here
        // and libm's hypot costs as much as the rest of the loop.
        let (u, v) = (au[q] + ou, av[q] + ov);
        let m0 = am[q] + om;
        let rad = (u * u + v * v).sqrt();
        let (lo, hi) = (m0 - rad, m0 + rad);
        lo_out[q] = lo;
        kappa[q] = kappa_from(lo, hi);
    }
    zz_min
}

#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn accumulate(
    am: &mut [f64],
    au: &mut [f64],
    av: &mut [f64],
    tm: &[f64],
    tu: &[f64],
    tv: &[f64],
    c2: f64,
    s2: f64,
) {
    let n = am.len();
    let (au, av, tm, tu, tv) = (&mut au[..n], &mut av[..n], &tm[..n], &tu[..n], &tv[..n]);
    for q in 0..n {
        am[q] += tm[q];
        au[q] += tu[q] * c2 + tv[q] * s2;
        av[q] += tv[q] * c2 - tu[q] * s2;
    }
}

/// One wheel off the grid: `Lambda_v^E(a_q - beta)` as `(m0, u, v)` and
/// its `zz` at every sample into `cols`, and rotated into {B} onto `acc`.
/// Returns the smallest `zz`. One straight loop: it vectorises.
#[inline(always)]
fn off_grid_wheel<K: Kernel>(
    series: &K,
    (ca, sa): (&[f64], &[f64]),
    w: &WheelSlot,
    cols: [&mut [f64]; 4],
    acc: [&mut [f64]; 3],
) -> f64 {
    let k = ca.len();
    let sa = &sa[..k];
    let [tm, tu, tv, tz] = cols;
    let (tm, tu, tv, tz) = (&mut tm[..k], &mut tu[..k], &mut tv[..k], &mut tz[..k]);
    let [am, au, av] = acc;
    let (am, au, av) = (&mut am[..k], &mut au[..k], &mut av[..k]);
    let (cb, sb, c2, s2) = (w.cb, w.sb, w.c2, w.s2);
    for q in 0..k {
        let c = ca[q] * cb + sa[q] * sb;
        let s = sa[q] * cb - ca[q] * sb;
        let [m0, u, v, zz] = muv_zz(series, &Harmonics::from_cs(c, s));
        tm[q] = m0;
        tu[q] = u;
        tv[q] = v;
        tz[q] = zz;
        am[q] += m0;
        au[q] += u * c2 + v * s2;
        av[q] += v * c2 - u * s2;
    }
    min_of(tz)
}

/// Adds the wheel `w` that mirrors an evaluated off-grid wheel about the
/// grid angle `a_m` (`beta_w = a_m - beta`): its `phi` at sample `q` is minus
/// the evaluated wheel's at sample `m - q`, and `Lambda^E(-phi) = D1
/// Lambda^E(phi) D1` turns `(m0, u, v)` into `(m0, u, -v)`.
#[inline(always)]
fn accumulate_mirrored(
    cols: &Columns,
    m: usize,
    w: &WheelSlot,
    am: &mut [f64],
    au: &mut [f64],
    av: &mut [f64],
) {
    let k = am.len();
    let (c2, s2) = (w.c2, w.s2);
    // q = 0 ..= m reads m ..= 0; q = m + 1 .. K reads K - 1 ..= m + 1.
    add_reversed(
        (&mut am[..=m], &mut au[..=m], &mut av[..=m]),
        (&cols.m0[..=m], &cols.u[..=m], &cols.v[..=m]),
        c2,
        s2,
    );
    add_reversed(
        (&mut am[m + 1..], &mut au[m + 1..], &mut av[m + 1..]),
        (&cols.m0[m + 1..k], &cols.u[m + 1..k], &cols.v[m + 1..k]),
        c2,
        s2,
    );
}

/// `acc[q] += Rot(2 beta) (m0, u, -v)[n - 1 - q]`: a table read backwards and
/// mirrored (see [`accumulate_mirrored`]).
#[inline(always)]
fn add_reversed(
    (am, au, av): (&mut [f64], &mut [f64], &mut [f64]),
    (tm, tu, tv): (&[f64], &[f64], &[f64]),
    c2: f64,
    s2: f64,
) {
    let n = am.len();
    let (au, av, tm, tu, tv) = (&mut au[..n], &mut av[..n], &tm[..n], &tu[..n], &tv[..n]);
    for q in 0..n {
        let j = n - 1 - q;
        let (u, v) = (tu[j], -tv[j]);
        am[q] += tm[j];
        au[q] += u * c2 + v * s2;
        av[q] += v * c2 - u * s2;
    }
}

/// `Lambda_aug` (with the model's constant part) as a trigonometric
/// polynomial in the sample angle `a`: every wheel's frame-{E} series
/// delayed by its placement (`heading`, `phi = a - beta`) or not (`common`),
/// rotated into {B} and summed (4.9). Degree three whatever the number and
/// the placement of the wheels, so a sample costs the same for any design.
fn lambda_aug_fourier<K: Kernel>(series: &K, ws: &Workspace) -> Fourier3 {
    let f = series.fourier();
    let mut total = Fourier3::default();
    for w in &ws.wheels {
        let f = match ws.steering {
            Steering::Heading => f.delayed(&Harmonics::from_cs(w.cb, w.sb)),
            Steering::Common => f,
        };
        total.add(&f.rotated(w.cb, w.sb, w.c2, w.s2));
    }
    if let Some(o) = series.offset() {
        total.add_constant(&o);
    }
    total
}

/// The `full` metric, `kappa(D Lambda_aug D)` at every sample.
///
/// Per sample the matrix is reduced to an [`Arrowhead`], whose extreme
/// eigenvalues are found by Newton's method from its bounds; the samples run
/// through each Newton pass side by side (the loops vectorise). Samples that
/// have not converged after [`NEWTON_PASSES`] passes, or are not finite, fall
/// back to Jacobi ([`Sym3::eigenvalues`]).
#[inline(always)]
fn full<K: Kernel>(series: &K, ws: &mut Workspace, length: f64) {
    let k = ws.samples;
    let total = lambda_aug_fourier(series, ws).scaled(length);
    let g = &ws.grid;
    let (c1, c2h, c3) = (&g.c1[..k], &g.c2[..k], &g.c3[..k]);
    let (s1, s2h, s3) = (&g.s1[..k], &g.s2[..k], &g.s3[..k]);
    let a = &mut ws.arrow;
    let (d1o, d2o, zo) = (&mut a.d1[..k], &mut a.d2[..k], &mut a.z[..k]);
    let (p1o, p2o) = (&mut a.p1[..k], &mut a.p2[..k]);
    let (xlo, xhi, fo) = (&mut a.lo[..k], &mut a.hi[..k], &mut a.finite[..k]);
    for q in 0..k {
        let h = Harmonics {
            c: [c1[q], c2h[q], c3[q]],
            s: [s1[q], s2h[q], s3[q]],
        };
        let m = total.at(&h);
        let w = Arrowhead::of(&m);
        // A sample with a non-finite entry never counts as settled: the
        // caps of the Newton step would turn its NaN into a number.
        fo[q] = m.xx.is_finite()
            && m.xy.is_finite()
            && m.xz.is_finite()
            && m.yy.is_finite()
            && m.yz.is_finite()
            && m.zz.is_finite();
        d1o[q] = w.d1;
        d2o[q] = w.d2;
        zo[q] = w.z;
        p1o[q] = w.p1;
        p2o[q] = w.p2;
        (xlo[q], xhi[q]) = w.bounds();
    }
    let mut open = k;
    for _ in 0..NEWTON_PASSES {
        if open == 0 {
            break;
        }
        open = newton_pass(&mut ws.arrow, k);
    }
    let a = &ws.arrow;
    for q in 0..k {
        let (lo, hi) = (a.lo[q], a.hi[q]);
        ws.lo[q] = lo;
        ws.kappa[q] = kappa_from(lo, hi);
    }
    if open > 0 {
        for q in 0..k {
            if a.done[q] {
                continue;
            }
            ws.jacobi += 1;
            let m = total.at(&ws.grid.at(q));
            let finite = [m.xx, m.xy, m.xz, m.yy, m.yz, m.zz]
                .iter()
                .all(|x| x.is_finite());
            let (lo, kappa) = if finite {
                let ev = m.eigenvalues();
                (ev[0], kappa_from(ev[0], ev[2]))
            } else {
                (f64::NAN, f64::INFINITY)
            };
            ws.kappa[q] = kappa;
            ws.lo[q] = lo;
        }
    }
}

/// Most Newton passes of [`full`] before the samples still moving fall back
/// to Jacobi. From its bounds a sample typically converges in three to five.
const NEWTON_PASSES: usize = 12;

/// One Newton step ([`Arrowhead::newton`]) on both extreme eigenvalues of
/// every sample; returns how many samples are still moving (a step above
/// [`opspace::NEWTON_TOLERANCE`] relative).
#[inline(always)]
fn newton_pass(a: &mut Arrow, k: usize) -> usize {
    let (d1, d2, z) = (&a.d1[..k], &a.d2[..k], &a.z[..k]);
    let (p1, p2) = (&a.p1[..k], &a.p2[..k]);
    let (xlo, xhi, done) = (&mut a.lo[..k], &mut a.hi[..k], &mut a.done[..k]);
    let finite = &a.finite[..k];
    let tol = opspace::NEWTON_TOLERANCE;
    let mut open = 0usize;
    for q in 0..k {
        let w = Arrowhead {
            d1: d1[q],
            d2: d2[q],
            z: z[q],
            p1: p1[q],
            p2: p2[q],
        };
        let (l, h) = (xlo[q], xhi[q]);
        let (nl, nh) = w.newton(l, h);
        xlo[q] = nl;
        xhi[q] = nh;
        let ok = finite[q] && (nl - l).abs() <= tol * l.abs() && (h - nh).abs() <= tol * h.abs();
        done[q] = ok;
        open += usize::from(!ok);
    }
    open
}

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
        return match cfg.metric {
            Metric::Translational | Metric::LinearAcceleration | Metric::AngularAcceleration => {
                Sym2 {
                    xx: l.xx,
                    xy: l.xy,
                    yy: l.yy,
                }
                .kappa()
            }
            Metric::Full => l.scaled(cfg.characteristic_length.unwrap_or(p.h)).kappa(),
        };
    }
    let phis: Vec<f64> = betas.iter().map(|&b| cfg.steering_angle(a, b)).collect();
    match cfg.metric {
        Metric::Translational | Metric::LinearAcceleration | Metric::AngularAcceleration => {
            opspace::Sym2::from_matrix(&opspace::lambda_v_aug(p, betas, &phis)).kappa()
        }
        Metric::Full => Sym3::from_matrix(&opspace::lambda_aug(p, betas, &phis))
            .scaled(cfg.characteristic_length.unwrap_or(p.h))
            .kappa(),
    }
}

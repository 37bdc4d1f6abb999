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

use crate::linalg::{self, Arrowhead, Fourier3, Harmonics, Sym2, Sym3, kappa_from};
use crate::model::CasterParams;
use crate::opspace::{self, LambdaSeries, ModuleConstants};
use crate::physical::{self, Bodies, MotorRotors, PhysicalLambda};

mod bound;
mod loops;
mod reference;

pub use bound::TOLERANCE;
use bound::{
    PHYSICAL_SERIES_ROUNDING, ROUNDING, flag_unvouched, inverse_jacobian_column_bounds, refine,
    refine_physical,
};
use loops::{HarmonicGrid, full, schur_translational, translational_block};
pub use reference::{kappa_reference, kappa_reference_model, lambda_aug_at, lambda_aug_model};

/// The kinetic energy the sample loops evaluate: the thesis's chain
/// (SPEC 1–2) or the physical model (SPEC 7) with its chassis, bodies and the
/// sizing block's motor rotors. Not a second choice of model: it is built
/// from a design's [`crate::design::Model`] (one load case's data) and its
/// current sizing by [`crate::design::inertia_model`], once per evaluation,
/// because the motors' reflected inertia moves with the gear ratios. `Copy`:
/// no heap in the hot path.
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
        physical: Bodies,
        motors: MotorRotors,
    },
}

/// What the sample loops need of a model: its frame-{E} matrix as a
/// trigonometric polynomial, a constant added in {B}, and its translational
/// metric.
trait LambdaSource {
    /// A matrix added to every sample's sum in {B} (the chassis); `None`
    /// for the thesis, whose Schur complement a constant in {B} would not
    /// commute with.
    fn offset(&self) -> Option<Sym3>;
    /// `Lambda^E(phi)` as a trigonometric polynomial.
    fn fourier(&self) -> Fourier3;
    /// The translational `kappa_k` (and each sample's smallest eigenvalue)
    /// into `ws`; returns the smallest `zz` of `Lambda^E` met (for the
    /// error bound of the Schur complement; infinite when there is none).
    fn translational(&self, ws: &mut Workspace) -> f64;
}

/// The thesis: the translational matrix is the Schur complement `Lambda_v`
/// (4.13), rational in `phi`, sampled wheel by wheel.
impl LambdaSource for LambdaSeries {
    #[inline(always)]
    fn offset(&self) -> Option<Sym3> {
        None
    }
    fn fourier(&self) -> Fourier3 {
        LambdaSeries::fourier(self)
    }
    #[inline(always)]
    fn translational(&self, ws: &mut Workspace) -> f64 {
        schur_translational(self, ws)
    }
}

/// The physical model: the translational matrix is the top-left block of
/// `Lambda_aug`, a trigonometric polynomial summed before sampling.
impl LambdaSource for PhysicalLambda {
    #[inline(always)]
    fn offset(&self) -> Option<Sym3> {
        Some(self.chassis)
    }
    fn fourier(&self) -> Fourier3 {
        self.series.fourier()
    }
    #[inline(always)]
    fn translational(&self, ws: &mut Workspace) -> f64 {
        translational_block(self, ws);
        f64::INFINITY
    }
}

/// The condition numbers the sample loops compute (SPEC 2): which kinetic
/// energy matrix `kappa` is taken of.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ConditionMetric {
    /// `kappa(Lambda_v,aug)`, the thesis's (4.19).
    #[default]
    Translational,
    /// `kappa(D Lambda_aug D)`, `D = diag(1, 1, 1/L)`.
    Full,
}

/// The acceleration capabilities an objective can be (SPEC 8): per sample
/// the inverse of the guaranteed acceleration, computed by
/// [`crate::capability::assess`] (needs both motor ratings).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AccelerationMetric {
    /// `1 / linear_min` [s^2/m].
    Linear,
    /// `1 / angular_min` [s^2/rad].
    Angular,
}

/// The objective's metric, `objective.metric` in files: a condition number
/// (SPEC 2) or an acceleration capability (SPEC 8).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Metric {
    /// A condition number of `Lambda`, computed by [`evaluate_model`].
    Condition(ConditionMetric),
    /// An acceleration capability; [`evaluate_model`] computes the
    /// translational `kappa_k` beside it ([`Metric::condition`]).
    Acceleration(AccelerationMetric),
}

impl Default for Metric {
    fn default() -> Self {
        Metric::TRANSLATIONAL
    }
}

impl Metric {
    /// `translational`: `kappa(Lambda_v,aug)` (4.19).
    pub const TRANSLATIONAL: Metric = Metric::Condition(ConditionMetric::Translational);
    /// `full`: `kappa(D Lambda_aug D)`.
    pub const FULL: Metric = Metric::Condition(ConditionMetric::Full);
    /// `linear_acceleration`: `1 / linear_min` [s^2/m].
    pub const LINEAR_ACCELERATION: Metric = Metric::Acceleration(AccelerationMetric::Linear);
    /// `angular_acceleration`: `1 / angular_min` [s^2/rad].
    pub const ANGULAR_ACCELERATION: Metric = Metric::Acceleration(AccelerationMetric::Angular);
    /// Every metric, in the order of the documentation.
    pub const ALL: [Metric; 4] = [
        Metric::TRANSLATIONAL,
        Metric::FULL,
        Metric::LINEAR_ACCELERATION,
        Metric::ANGULAR_ACCELERATION,
    ];

    /// The name as written in files.
    #[must_use]
    pub fn as_str(&self) -> &'static str {
        match self {
            Metric::Condition(ConditionMetric::Translational) => "translational",
            Metric::Condition(ConditionMetric::Full) => "full",
            Metric::Acceleration(AccelerationMetric::Linear) => "linear_acceleration",
            Metric::Acceleration(AccelerationMetric::Angular) => "angular_acceleration",
        }
    }

    /// The metric named `name` ([`Metric::as_str`]).
    #[must_use]
    pub fn from_name(name: &str) -> Option<Metric> {
        Metric::ALL.into_iter().find(|m| m.as_str() == name)
    }

    /// Whether the metric is an acceleration capability (SPEC 8).
    #[must_use]
    pub fn is_acceleration(&self) -> bool {
        matches!(self, Metric::Acceleration(_))
    }

    /// The condition number the sample loops compute for this metric: the
    /// metric itself, or the translational one beside an acceleration
    /// capability (reported, not minimised).
    #[must_use]
    pub fn condition(&self) -> ConditionMetric {
        match self {
            Metric::Condition(c) => *c,
            Metric::Acceleration(_) => ConditionMetric::Translational,
        }
    }
}

impl Serialize for Metric {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

impl<'de> Deserialize<'de> for Metric {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        const NAMES: &[&str] = &[
            "translational",
            "full",
            "linear_acceleration",
            "angular_acceleration",
        ];
        let name = <std::borrow::Cow<'de, str>>::deserialize(d)?;
        Metric::from_name(&name).ok_or_else(|| serde::de::Error::unknown_variant(&name, NAMES))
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

/// Sample angle `a_k = 2 pi k / K` [rad] of `K = samples` (SPEC 2).
#[must_use]
#[inline]
pub fn sample_angle(k: usize, samples: usize) -> f64 {
    std::f64::consts::TAU * k as f64 / samples as f64
}

/// The `K` sample angles `a_k = 2 pi k / K` ([`sample_angle`]) as the
/// sample loops read them: `K` and the columns `sin a_k`, `cos a_k`. One
/// grid serves the objective's [`Workspace`] and the capability's.
#[derive(Clone, Debug)]
pub(crate) struct SampleGrid {
    /// `K`.
    pub(crate) samples: usize,
    pub(crate) sin_a: Vec<f64>,
    pub(crate) cos_a: Vec<f64>,
}

impl SampleGrid {
    /// The grid of `samples` angles.
    ///
    /// # Panics
    /// If `samples == 0`.
    pub(crate) fn new(samples: usize) -> SampleGrid {
        assert!(samples > 0, "at least one sample");
        let (sin_a, cos_a) = (0..samples)
            .map(|k| sample_angle(k, samples).sin_cos())
            .unzip();
        SampleGrid {
            samples,
            sin_a,
            cos_a,
        }
    }
}

impl ObjectiveConfig {
    /// Sample angle `a_k = 2 pi k / K` [rad] ([`sample_angle`]).
    #[must_use]
    pub fn angle(&self, k: usize) -> f64 {
        sample_angle(k, self.samples)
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
    /// Grid shift `m` with `phi = a_(k - m)`, when the wheel is on the grid
    /// (`beta = a_m` to [`GRID_SNAP`]).
    shift: Option<usize>,
    /// `(i, m)` when the wheel is off the grid and mirrors wheel `i < self`
    /// about the grid angle `a_m`: `beta = a_m - beta_i` (to [`GRID_SNAP`]).
    mirror_of: Option<(usize, usize)>,
}

/// How close [rad] a wheel's `beta` must be to a grid angle `a_m` to read
/// the table of `Lambda^E` on the grid shifted by `m`, or `beta + beta_i`
/// to mirror wheel `i`'s values about `a_m`: the rounding of a placement
/// typed in degrees or computed as `2 pi i / N`, not more. The wheel is
/// then computed at `a_m`, and a steering angle off by `delta` moves
/// `kappa` by about `delta |d kappa / d phi|`: 6e-10 relative at `delta =
/// 6e-9` on the thesis base, beyond [`TOLERANCE`], and about 1e-14 at this.
const GRID_SNAP: f64 = 1e-13;

/// Scratch space of [`evaluate`] for a fixed number of samples: the sample
/// grid's sines and cosines, the tables of `Lambda^E` and the per-sample sums.
/// Build it once per thread and reuse it for every design.
#[derive(Clone, Debug)]
pub struct Workspace {
    /// `K` and the grid's `sin a_k`, `cos a_k`.
    angles: SampleGrid,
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
    /// The fast path's error bound of the last evaluation (see
    /// [`Workspace::error_bound`]).
    error_bound: f64,
    /// Samples of the last `full` evaluation whose Newton iteration did not
    /// settle and that were solved by Jacobi instead.
    jacobi: usize,
    /// One off-grid wheel's `(m0, u, v, zz)` at every sample.
    scratch: Columns,
    /// Whether the sample loops may use AVX2 (see [`Workspace::set_vector_extensions`]).
    vector_extensions: bool,
    /// Whether the last fast path ran the AVX2 build ([`Workspace::ran_avx2`]).
    ran_avx2: bool,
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
        let [d1, d2, z, p1, p2, lo, hi] = std::array::from_fn(|_| vec![0.0; k]);
        let [done, finite] = std::array::from_fn(|_| vec![false; k]);
        Arrow {
            d1,
            d2,
            z,
            p1,
            p2,
            lo,
            hi,
            done,
            finite,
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
        Workspace {
            angles: SampleGrid::new(samples),
            grid: HarmonicGrid::of_grid(samples),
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
            error_bound: f64::NAN,
            jacobi: 0,
            scratch: Columns {
                m0: vec![0.0; samples],
                u: vec![0.0; samples],
                v: vec![0.0; samples],
                zz: vec![0.0; samples],
            },
            vector_extensions: true,
            ran_avx2: false,
            wheels: Vec::with_capacity(16),
        }
    }

    /// Whether the sample loops may use the CPU's AVX2 when it has it (the
    /// default) or must keep to baseline x86-64. The results are
    /// bit-identical either way; this is for tests and benchmarks.
    pub fn set_vector_extensions(&mut self, allowed: bool) {
        self.vector_extensions = allowed;
    }

    /// Whether the last [`evaluate_model`] ran the AVX2 build of the sample
    /// loops (never after `set_vector_extensions(false)`): what lets the
    /// tests that compare the two builds know they did.
    #[must_use]
    pub fn ran_avx2(&self) -> bool {
        self.ran_avx2
    }

    /// The number of samples `K`.
    #[must_use]
    pub fn samples(&self) -> usize {
        self.angles.samples
    }

    /// How many samples the last evaluation recomputed in double-double
    /// (0 for the designs of the shipped problems: their fast path vouches
    /// for every sample).
    #[must_use]
    pub fn refined(&self) -> usize {
        self.flag.iter().filter(|&&f| f).count()
    }

    /// The absolute error bound of the fast path in the last
    /// [`evaluate_model`]: of every sample's matrix entries and so of its
    /// smallest eigenvalue, in the units of `Lambda_v` [kg] (under `full`,
    /// of `D Lambda_aug D`, also [kg]). A sample whose smallest eigenvalue
    /// is below `2 bound / TOLERANCE` was recomputed in double-double. NaN
    /// after [`evaluate_exact_model`], which computes every sample so.
    #[must_use]
    pub fn error_bound(&self) -> f64 {
        self.error_bound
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

    /// Readies the workspace for one evaluation of the wheels at `betas`
    /// under `cfg`: the wheel slots, no Jacobi fallback counted yet.
    ///
    /// # Panics
    /// If the workspace was built for another number of samples than `cfg.samples`.
    fn begin(&mut self, betas: &[f64], cfg: &ObjectiveConfig) {
        assert_eq!(
            self.angles.samples, cfg.samples,
            "workspace built for another K"
        );
        self.setup_wheels(betas, cfg.steering);
        self.jacobi = 0;
        self.error_bound = f64::NAN;
    }

    fn setup_wheels(&mut self, betas: &[f64], steering: Steering) {
        let k = self.angles.samples as f64;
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
                    if ((m - mr) * std::f64::consts::TAU / k).abs() < GRID_SNAP {
                        Some((mr as usize) % self.angles.samples)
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
                            (err.abs() < GRID_SNAP).then(|| {
                                (
                                    i,
                                    (mr as i64).rem_euclid(self.angles.samples as i64) as usize,
                                )
                            })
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
    ws.begin(betas, cfg);
    let length = cfg.characteristic_length.unwrap_or(p.h);
    match model {
        InertiaModel::Thesis => {
            let series = LambdaSeries::new(&ModuleConstants::new(p));
            let zz_min = dispatch(&series, cfg.metric.condition(), ws, length);
            // Absolute error bound of the fast path's matrices (see
            // `ROUNDING`): a sample whose smallest eigenvalue is below
            // `threshold` may be off by more than `TOLERANCE` relative and
            // is recomputed in double-double.
            let [xx, yy, zz, xz, yz] = series.entry_bounds();
            let n = betas.len() as f64;
            // `Lambda^E = K^T A K` is formed from `A K`, whose terms cancel
            // when `A` is nearly singular (a heavy base share far out): the
            // rounding of entry `(i, j)` is of the order of `|A| k_i k_j`,
            // `K = E_J^-1` with the column bounds `k_xy` [1/m] and `k_z`
            // (no unit), so every term is in kg. Under `full`, whose `z`
            // row and column are scaled by `1 / L`, that is
            // `|A| (k_xy + k_z / L)^2`; under `translational`, that of the
            // `x`, `y` block, `|A| k_xy^2` (the Schur complement's
            // amplification is carried by `schur`). Charging the block's
            // term with the lever `|xz| / zz` too, as for independent
            // errors, would refine every sample of a 1 cm offset, which
            // the fast path meets to 1e-12 without it (`fast_paths`).
            // `|A|` is the sum of the magnitudes of `A(phi)`'s nine entries
            // over every `phi`, as in the physical branch: (4.2) is `A0 +
            // Ac cos phi + As sin phi`, bounded by its coefficients' sums.
            let ic = crate::dynamics::InertiaCoeffs::of(p);
            let a_norm = ic.a11 + 2.0 * ic.hb + ic.a22 + 3.0 * ic.a33 + 4.0 * ic.rh2;
            let (k_xy, k_z) = inverse_jacobian_column_bounds(p);
            let delta = match cfg.metric.condition() {
                ConditionMetric::Translational => {
                    // The Schur complement `xx - xz^2 / zz` also carries the
                    // errors of `xz^2 / zz`, amplified where `zz` is small.
                    let schur = (xz * xz + yz * yz) / zz_min * (1.0 + zz / zz_min);
                    let ak = a_norm * k_xy * k_xy;
                    ROUNDING * n * (xx + yy + schur + ak)
                }
                ConditionMetric::Full => {
                    let il = 1.0 / length;
                    let ak_scaled = a_norm * (k_xy + k_z * il).powi(2);
                    ROUNDING * n * (xx + yy + zz * il * il + 2.0 * (xz + yz) * il + ak_scaled)
                }
            };
            if flag_unvouched(ws, delta) {
                refine(p, cfg, ws);
            }
        }
        InertiaModel::Physical { physical, motors } => {
            // No Schur complement: the translational block is read directly.
            // `A_phys` once: for the series and for the error bound.
            let a = physical.joint_inertia(p, motors);
            let lambda = crate::physical::PhysicalLambda::new(p, &a, physical.lambda_chassis());
            dispatch(&lambda, cfg.metric.condition(), ws, length);
            // Absolute error bound of the fast path's matrices, as in the
            // thesis branch: the series' entries (each bounded by the sum
            // of its coefficients' magnitudes, 8-point DFT and evaluation
            // carrying PHYSICAL_SERIES_ROUNDING of it), the cancellation
            // inside `E_J^-T A E_J^-1` (`|A| k_i k_j` by columns: a heavy rotor
            // reflected through a small offset), and the chassis.
            let [xx, xy, xz, yy, yz, zz] = lambda.series.entry_bounds();
            let ch = lambda.chassis;
            let a_norm: f64 = a.iter().flatten().map(|v| v.abs()).sum();
            let (k_xy, k_z) = inverse_jacobian_column_bounds(p);
            let n = betas.len() as f64;
            let sr = PHYSICAL_SERIES_ROUNDING;
            let delta = match cfg.metric.condition() {
                ConditionMetric::Translational => {
                    // The block's entries hold the `x` and `y` columns of
                    // `E_J^-1` only.
                    let ak = a_norm * k_xy * k_xy;
                    ROUNDING * (n * (sr * (xx + yy + 2.0 * xy) + ak) + ch.xx.abs() + ch.yy.abs())
                }
                ConditionMetric::Full => {
                    let il = 1.0 / length;
                    let series = xx + yy + 2.0 * xy + zz * il * il + 2.0 * (xz + yz) * il;
                    let chassis = ch.xx.abs()
                        + ch.yy.abs()
                        + (ch.zz.abs() * il + 2.0 * (ch.xz.abs() + ch.yz.abs())) * il;
                    let ak_scaled = a_norm * (k_xy + k_z * il).powi(2);
                    ROUNDING * (n * (sr * series + ak_scaled) + chassis)
                }
            };
            if flag_unvouched(ws, delta) {
                refine_physical(p, physical, motors, cfg, ws);
            }
        }
    }
    summarize(cfg, &ws.kappa)
}

/// Runs the fast path ([`run`]) compiled for AVX2 when the CPU has it and
/// the workspace allows it, for the baseline x86-64 (SSE2) otherwise. The
/// two give bit-identical results: the loops neither fuse multiply-adds nor
/// reorder sums, so only the width of the vector registers differs.
fn dispatch<K: LambdaSource>(
    source: &K,
    metric: ConditionMetric,
    ws: &mut Workspace,
    length: f64,
) -> f64 {
    #[cfg(target_arch = "x86_64")]
    {
        if ws.vector_extensions && std::arch::is_x86_feature_detected!("avx2") {
            ws.ran_avx2 = true;
            // SAFETY: the CPU has AVX2, checked just above.
            return unsafe { run_avx2(source, metric, ws, length) };
        }
    }
    ws.ran_avx2 = false;
    run(source, metric, ws, length)
}

/// [`run`] compiled with AVX2 (every loop below it is inlined into it).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn run_avx2<K: LambdaSource>(
    source: &K,
    metric: ConditionMetric,
    ws: &mut Workspace,
    length: f64,
) -> f64 {
    run(source, metric, ws, length)
}

/// Runs the fast path; returns the smallest `zz` of `Lambda^E` met by the
/// translational metric (infinite otherwise).
#[inline(always)]
fn run<K: LambdaSource>(
    source: &K,
    metric: ConditionMetric,
    ws: &mut Workspace,
    length: f64,
) -> f64 {
    match metric {
        ConditionMetric::Translational => source.translational(ws),
        ConditionMetric::Full => {
            full(source, ws, length);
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
    evaluate_exact_model(p, betas, cfg, &InertiaModel::Thesis, ws)
}

/// [`evaluate_model`] with every sample computed in double-double, in
/// either model: the reference for tests of the physical model's error
/// bound, as [`evaluate_exact`] is for the thesis's.
///
/// # Panics
/// As [`evaluate_model`].
pub fn evaluate_exact_model(
    p: &CasterParams,
    betas: &[f64],
    cfg: &ObjectiveConfig,
    model: &InertiaModel,
    ws: &mut Workspace,
) -> ObjectiveValue {
    ws.begin(betas, cfg);
    ws.flag.fill(true);
    match model {
        InertiaModel::Thesis => refine(p, cfg, ws),
        InertiaModel::Physical { physical, motors } => {
            refine_physical(p, physical, motors, cfg, ws);
        }
    }
    summarize(cfg, &ws.kappa)
}

fn summarize(cfg: &ObjectiveConfig, kappa: &[f64]) -> ObjectiveValue {
    let (max, mean, worst) = max_mean_worst(kappa.iter().copied());
    ObjectiveValue {
        kappa_max: max,
        kappa_mean: mean,
        objective: cfg.w_max * max + cfg.w_mean * mean,
        worst_sample: worst,
    }
}

/// `(max, mean, the first sample of the max)` of per-sample values, a NaN
/// counting as the worst possible value (`+inf`): the summary that both
/// objectives, `kappa`'s and an acceleration metric's
/// ([`crate::capability::assess::objective_of`]), weight.
#[inline]
pub fn max_mean_worst(values: impl ExactSizeIterator<Item = f64>) -> (f64, f64, usize) {
    let n = values.len();
    let mut max = f64::NEG_INFINITY;
    let mut worst = 0;
    let mut sum = 0.0;
    for (k, x) in values.enumerate() {
        let x = if x.is_nan() { f64::INFINITY } else { x };
        if x > max {
            max = x;
            worst = k;
        }
        sum += x;
    }
    (max, sum / n as f64, worst)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every metric's file name reads back as that metric, through
    /// `from_name` and through serde, and no other name does.
    #[test]
    fn metric_names_read_back() {
        for m in Metric::ALL {
            assert_eq!(Metric::from_name(m.as_str()), Some(m));
            let json = serde_json::to_string(&m).unwrap();
            assert_eq!(json, format!("\"{}\"", m.as_str()));
            assert_eq!(serde_json::from_str::<Metric>(&json).unwrap(), m);
        }
        let names: Vec<&str> = Metric::ALL.iter().map(Metric::as_str).collect();
        assert_eq!(
            names,
            [
                "translational",
                "full",
                "linear_acceleration",
                "angular_acceleration"
            ]
        );
        assert_eq!(Metric::from_name("Full"), None);
        assert!(serde_json::from_str::<Metric>("\"xyzzy\"").is_err());
    }

    /// The acceleration metrics are the two capabilities, and beside them
    /// the loops compute the translational `kappa`.
    #[test]
    fn acceleration_metrics_compute_the_translational_kappa() {
        for (m, acc) in Metric::ALL.into_iter().zip([false, false, true, true]) {
            assert_eq!(m.is_acceleration(), acc, "{m:?}");
        }
        assert_eq!(Metric::FULL.condition(), ConditionMetric::Full);
        assert_eq!(
            Metric::ANGULAR_ACCELERATION.condition(),
            ConditionMetric::Translational
        );
    }

    /// The steering patterns' names are serde's, and their nouns differ.
    #[test]
    fn steering_names_are_the_file_names() {
        for s in [Steering::Heading, Steering::Common] {
            let json = serde_json::to_string(&s).unwrap();
            assert_eq!(json, format!("\"{}\"", s.as_str()));
        }
        assert_eq!(Steering::Heading.noun(), "heading");
        assert_eq!(Steering::Common.noun(), "steering angle");
    }

    /// `samples` is the `K` the workspace was built for.
    #[test]
    fn workspace_knows_its_samples() {
        for k in [3, 37, 360] {
            assert_eq!(Workspace::new(k).samples(), k);
        }
    }

    /// A wheel's `(shift, mirror_of)`.
    type Slot = (Option<usize>, Option<(usize, usize)>);

    /// `(shift, mirror_of)` of every wheel of `betas` on `K` samples.
    fn slots(betas: &[f64], k: usize, steering: Steering) -> Vec<Slot> {
        let mut ws = Workspace::new(k);
        ws.setup_wheels(betas, steering);
        ws.wheels.iter().map(|w| (w.shift, w.mirror_of)).collect()
    }

    /// A wheel on the grid reads the table shifted by its own sample
    /// (`beta = a_m`, to 1e-13 rad), any turn of it included; one
    /// off the grid that mirrors an evaluated off-grid wheel about a grid
    /// angle (to 1e-13 rad) reads that wheel's values backwards, but never
    /// a wheel that is itself a mirror. Under `common` every wheel reads
    /// the table unshifted.
    #[test]
    fn wheels_are_sorted_onto_the_grid_and_their_mirrors() {
        let k = 360;
        let a = |m: f64| std::f64::consts::TAU * m / 360.0;
        let on = slots(
            &[a(0.0), a(37.0), a(180.0), a(-10.0), a(397.0)],
            k,
            Steering::Heading,
        );
        let shifts: Vec<_> = on.iter().map(|s| s.0).collect();
        assert_eq!(shifts, [Some(0), Some(37), Some(180), Some(350), Some(37)]);
        assert!(on.iter().all(|s| s.1.is_none()));
        // 1e-13 rad: 6e-14 rad off is on the grid, 1.5e-13 rad is not
        // (a sample is 0.0175 rad), on either side and a turn away; the
        // two off it mirror each other about a_74.
        let near = slots(
            &[
                a(37.0) + 6e-14,
                a(37.0) + 1.5e-13,
                a(37.0) - 6e-14,
                a(37.0) - 1.5e-13,
                a(397.0) - 6e-14,
            ],
            k,
            Steering::Heading,
        );
        assert_eq!(
            near,
            [
                (Some(37), None),
                (None, None),
                (Some(37), None),
                (None, Some((1, 74))),
                (Some(37), None)
            ]
        );
        let x = 0.1234;
        let off = slots(
            &[
                x,
                a(50.0) - x,
                a(20.0) + x,
                a(70.0) - x + 1e-14,
                a(90.0) - x + 1e-12,
            ],
            k,
            Steering::Heading,
        );
        assert_eq!(
            off,
            [
                (None, None),
                (None, Some((0, 50))),
                // a mirror of wheel 1 about a_70, which is a mirror itself
                (None, None),
                (None, Some((0, 70))),
                (None, None),
            ]
        );
        let common = slots(&[x, a(50.0) - x, a(37.0)], k, Steering::Common);
        assert_eq!(common, [(Some(0), None); 3]);
    }
}

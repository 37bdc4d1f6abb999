//! Parameter sweeps (`isocaster sweep`): a design's metrics on a one- or
//! two-dimensional grid of one or two design parameters (SPEC 1, 2, 3, 4).
//!
//! An axis is written `NAME:MIN:MAX:STEPS` ([`Axis::parse`]): `NAME` one of
//! `b, r, h, t, w, m1, m2, m3` ([`crate::model::PARAM_NAMES`]), `0 < MIN <
//! MAX` finite, `2 <= STEPS <= MAX_STEPS` values spaced linearly, both ends
//! included ([`Axis::values`]). Each grid point is the file's design with the
//! swept parameter(s) replaced and everything else (wheels, objective,
//! sizing, constraints) kept; it records:
//!
//! - `kappa_max`, `kappa_mean`, `objective`: the file's objective (SPEC 2),
//!   exactly as `isocaster evaluate` computes them;
//! - `kinematic`: the **kinematic condition number** of the base, the
//!   largest, over the objective's steering samples (same pattern and
//!   sample count as the objective, SPEC 2), of the condition number
//!   `sigma_max / sigma_min` (thesis 3.18) of the augmented actuated inverse
//!   Jacobian `Jaug^-1` (2N x 3, thesis 3.13). The left pseudo-inverse
//!   `J_LPI` (3.15) has the reciprocal singular values, hence the same
//!   condition number. It is computed from the eigenvalues of the 3x3 Gram
//!   matrix `Jaug^-T Jaug^-1 = sum_i Jbar_i^-T Jbar_i^-1` as
//!   `sqrt(lambda_max / lambda_min)` (allocation free; agrees with
//!   [`crate::kinematics::condition_number`] of
//!   [`crate::kinematics::augmented_inverse`] to about `1e-16 kappa^2`
//!   relative). Mixed units (rows `rho` scale with `1/r`, rows `phi` with
//!   `1/b`), as in the thesis;
//! - the stability margin (SPEC 4), feasibility and the tightest constraint
//!   over every constraint (SPEC 3, 4, 8: the motors, the stability margin,
//!   the capability and `kappa_max`; a design without any applicable
//!   constraint is feasible), all from [`crate::evaluate::assess`], the
//!   evaluation `evaluate` reports;
//! - `value`: the chosen [`SweepMetric`].
//!
//! The grid is evaluated in parallel with rayon, one
//! [`crate::evaluate::Scratch`] (and a copy of the design) per worker; every point is computed on
//! its own and the results are collected in grid order, so the output does
//! not depend on the number of threads. Grid order: for two axes, `x` is
//! the outer index and `y` the inner one (point `ix * ny + iy`).

use rayon::prelude::*;
use serde::Serialize;

use crate::design::Design;
use crate::evaluate::{self, Goal, Scratch};
use crate::kinematics::actuated_inverse;
use crate::model::{CasterParams, PARAM_NAMES};
use crate::objective::ObjectiveConfig;

/// Most values on one axis.
pub const MAX_STEPS: usize = 1000;
/// Most grid points of a sweep (`STEPS` of --x times `STEPS` of --y): keeps
/// sweep.csv within ~10 MB and the heatmap sweep.svg within ~6 MB.
pub const MAX_POINTS: usize = 40_000;

/// Which value the sweep plots and ranks by.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SweepMetric {
    /// Worst condition number of the objective's metric over the samples.
    KappaMax,
    /// Mean condition number over the samples.
    KappaMean,
    /// The file's objective, w_max kappa_max + w_mean kappa_mean.
    #[default]
    Objective,
    /// Kinematic condition number: max over the steering samples of
    /// kappa(Jaug^-1) (thesis 3.13, 3.18), equal to kappa(J_LPI).
    Kinematic,
}

impl SweepMetric {
    /// Every metric, in the order the command line lists them.
    pub const ALL: [SweepMetric; 4] = [
        SweepMetric::KappaMax,
        SweepMetric::KappaMean,
        SweepMetric::Objective,
        SweepMetric::Kinematic,
    ];

    /// The metric named `name` ([`SweepMetric::as_str`]).
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.as_str() == name)
    }

    /// One sentence saying what the metric is (the command line's help).
    #[must_use]
    pub fn description(self) -> &'static str {
        match self {
            SweepMetric::KappaMax => {
                "Worst condition number of the objective's metric over the samples"
            }
            SweepMetric::KappaMean => "Mean condition number over the samples",
            SweepMetric::Objective => "The file's objective, w_max kappa_max + w_mean kappa_mean",
            SweepMetric::Kinematic => {
                "Kinematic condition number: max over the steering samples of \
                 kappa(Jaug^-1) (thesis 3.13, 3.18), equal to kappa(J_LPI)"
            }
        }
    }

    /// The name as written on the command line and in files.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            SweepMetric::KappaMax => "kappa_max",
            SweepMetric::KappaMean => "kappa_mean",
            SweepMetric::Objective => "objective",
            SweepMetric::Kinematic => "kinematic",
        }
    }

    /// A readable label for plot axes and colour bars.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            SweepMetric::KappaMax => "κ max (worst condition number) [-]",
            SweepMetric::KappaMean => "κ mean (mean condition number) [-]",
            SweepMetric::Objective => "objective w_max κ_max + w_mean κ_mean [-]",
            SweepMetric::Kinematic => "kinematic condition number max κ(J_aug⁻¹) [-]",
        }
    }

    /// The metric's value at a grid point.
    #[must_use]
    pub fn of(self, p: &Point) -> f64 {
        match self {
            SweepMetric::KappaMax => p.kappa_max,
            SweepMetric::KappaMean => p.kappa_mean,
            SweepMetric::Objective => p.objective,
            SweepMetric::Kinematic => p.kinematic,
        }
    }
}

/// One swept parameter: `steps` values from `min` to `max`, both included.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Axis {
    /// Parameter key (SPEC 1).
    pub name: &'static str,
    /// Index into [`PARAM_NAMES`].
    #[serde(skip)]
    pub index: usize,
    pub min: f64,
    pub max: f64,
    pub steps: usize,
    /// `"m"` or `"kg"`.
    pub unit: &'static str,
}

/// Unit of a design parameter (SPEC 1), from [`crate::model::PARAMS`]:
/// masses in kg, lengths in m.
#[must_use]
pub fn unit_of(name: &str) -> &'static str {
    crate::model::param(name).map_or("m", |p| p.unit)
}

/// Meaning of a design parameter (SPEC 1), for axis labels, from
/// [`crate::model::PARAMS`].
#[must_use]
pub fn meaning_of(name: &str) -> &'static str {
    crate::model::param(name).map_or("", |p| p.meaning)
}

impl Axis {
    /// Checks that the swept parameter exists in the design's model: the
    /// physical model has no `w` or `m3` (its chassis replaces link 3).
    pub fn check_model(&self, d: &Design) -> Result<(), String> {
        if d.model.physical().is_some() && !crate::spec::PHYSICAL_VARIABLES.contains(&self.name) {
            return Err(format!(
                "`{}` is not a parameter of the physical model (one of {})",
                self.name,
                crate::spec::PHYSICAL_VARIABLES.join(", ")
            ));
        }
        Ok(())
    }

    /// Parses `NAME:MIN:MAX:STEPS`. The error is one line (e.g. `unknown
    /// parameter ...`) for the command line to put after the flag's name.
    ///
    /// # Errors
    /// On a malformed spec, an unknown parameter, a bound that is not a
    /// finite number > 0, `MIN >= MAX`, or `STEPS` not an integer in
    /// `2 ..= MAX_STEPS`.
    pub fn parse(spec: &str) -> Result<Axis, String> {
        let parts: Vec<&str> = spec.split(':').collect();
        let [name, min, max, steps] = parts[..] else {
            return Err(format!(
                "malformed axis `{spec}` (expected NAME:MIN:MAX:STEPS, e.g. b:0.01:0.1:20)"
            ));
        };
        let name = name.trim();
        let Some(index) = CasterParams::index_of(name) else {
            return Err(format!(
                "unknown parameter `{name}` (expected one of {})",
                PARAM_NAMES.join(", ")
            ));
        };
        let bound = |what: &str, s: &str| -> Result<f64, String> {
            let v: f64 = s
                .trim()
                .parse()
                .map_err(|_| format!("{what} `{}` of `{spec}` is not a number", s.trim()))?;
            if !v.is_finite() || v <= 0.0 {
                return Err(format!(
                    "{what} of `{spec}` must be a finite number > 0 (got {}): `{name}` is a {}",
                    crate::error::compact(v),
                    if unit_of(name) == "kg" {
                        "mass"
                    } else {
                        "length"
                    }
                ));
            }
            Ok(v)
        };
        let lo = bound("MIN", min)?;
        let hi = bound("MAX", max)?;
        if lo >= hi {
            return Err(format!(
                "MIN must be less than MAX in `{spec}` (got {} >= {})",
                crate::error::compact(lo),
                crate::error::compact(hi)
            ));
        }
        let n: usize = steps.trim().parse().map_err(|_| {
            format!(
                "STEPS `{}` of `{spec}` must be an integer >= 2",
                steps.trim()
            )
        })?;
        if !(2..=MAX_STEPS).contains(&n) {
            return Err(format!(
                "STEPS of `{spec}` must be between 2 and {MAX_STEPS} (got {n})"
            ));
        }
        Ok(Axis {
            name: PARAM_NAMES[index],
            index,
            min: lo,
            max: hi,
            steps: n,
            unit: unit_of(name),
        })
    }

    /// The `steps` values `min (1 - s) + max s`, `s = i / (steps - 1)`, each
    /// rounded to 15 significant digits (so that 0.01 .. 0.1 in 10 steps
    /// gives 0.03, not 0.030000000000000002; a change of at most 1e-15
    /// relative); both ends exactly `min` and `max`.
    #[must_use]
    pub fn values(&self) -> Vec<f64> {
        let last = self.steps - 1;
        let d = last as f64;
        (0..self.steps)
            .map(|i| match i {
                0 => self.min,
                i if i == last => self.max,
                _ => {
                    let s = i as f64 / d;
                    let v = self.min * (1.0 - s) + self.max * s;
                    format!("{v:.14e}").parse().unwrap_or(v)
                }
            })
            .collect()
    }

    /// Axis label with unit, e.g. `"b, caster offset [m]"`.
    #[must_use]
    pub fn label(&self) -> String {
        format!("{}, {} [{}]", self.name, meaning_of(self.name), self.unit)
    }
}

/// The metrics of one grid point.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Point {
    /// Value of the x parameter.
    pub x: f64,
    /// Value of the y parameter (two-axis sweeps).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub y: Option<f64>,
    /// The chosen [`SweepMetric`].
    pub value: f64,
    pub kappa_max: f64,
    pub kappa_mean: f64,
    pub objective: f64,
    /// Kinematic condition number (module docs).
    pub kinematic: f64,
    pub stability_margin: f64,
    /// Every applicable constraint satisfied (true when none applies).
    pub feasible: bool,
    /// The constraint with the largest `g`, when any applies.
    pub tightest_constraint: Option<String>,
}

/// A finished sweep.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Sweep {
    /// The design's name.
    pub name: String,
    pub metric: SweepMetric,
    pub x: Axis,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub y: Option<Axis>,
    /// True when any constraint applies to the design (motor ratings or a
    /// stability margin minimum): then `feasible` can be false.
    pub constrained: bool,
    /// Grid points, x outer, y inner.
    pub points: Vec<Point>,
    /// Index of the best point: the smallest `value` among the feasible
    /// points (among all when none is feasible), NaN last; ties to the first.
    /// `None` when the sweep has `no_effect`.
    pub best: Option<usize>,
    /// The swept parameters have no effect on the metric: it is the same
    /// (within [`NO_EFFECT_TOL`] relative) at every point that counts (the
    /// feasible ones when any is, else all; at least two), so no point is
    /// better than another except by feasibility (issue 21 item 1: `h`
    /// under the translational metric).
    pub no_effect: bool,
}

/// Relative spread of the metric over a sweep below which it has no effect
/// ([`Sweep::no_effect`]): ten digits, far above an evaluation's round-off.
pub const NO_EFFECT_TOL: f64 = 1e-10;

impl Sweep {
    /// Number of values on the y axis (1 for a one-axis sweep).
    #[must_use]
    pub fn ny(&self) -> usize {
        self.y.as_ref().map_or(1, |a| a.steps)
    }

    /// True when at least one point is feasible.
    #[must_use]
    pub fn any_feasible(&self) -> bool {
        self.points.iter().any(|p| p.feasible)
    }
}

/// Kinematic condition number of the base with modules `p` at `betas`
/// (module docs): `max_k kappa(Jaug^-1(phi(a_k)))` over the steering
/// samples of `cfg`. Infinite when `Jaug^-1` is rank deficient at a sample,
/// NaN counted as infinite.
#[must_use]
pub fn kinematic_condition(p: &CasterParams, betas: &[f64], cfg: &ObjectiveConfig) -> f64 {
    let mut worst: f64 = 0.0;
    for k in 0..cfg.samples {
        let a = cfg.angle(k);
        let mut g = nalgebra::Matrix3::<f64>::zeros();
        for &beta in betas {
            let j = actuated_inverse(p, beta, cfg.steering_angle(a, beta));
            g += j.transpose() * j;
        }
        let ev = crate::linalg::Sym3::from_matrix(&g).eigenvalues();
        let (lo, hi) = (ev[0], ev[2]);
        let kappa = if lo <= 0.0 || !lo.is_finite() || !hi.is_finite() {
            f64::INFINITY
        } else {
            (hi / lo).sqrt()
        };
        let kappa = if kappa.is_nan() { f64::INFINITY } else { kappa };
        worst = worst.max(kappa);
    }
    worst
}

/// Evaluates one design ([`evaluate::assess`], as `evaluate` does): the
/// record of a grid point at `(x, y)`.
fn point(d: &Design, metric: SweepMetric, x: f64, y: Option<f64>, s: &mut Scratch) -> Point {
    let a = evaluate::assess(d, &Goal::default(), false, s);
    let kinematic = kinematic_condition(&d.caster, &d.betas, &d.objective);
    let c = &a.constraints;
    let mut p = Point {
        x,
        y,
        value: f64::NAN,
        kappa_max: a.kappa.kappa_max,
        kappa_mean: a.kappa.kappa_mean,
        objective: a.objective.value,
        kinematic,
        stability_margin: a.stability_margin,
        feasible: a.feasible(),
        tightest_constraint: c.worst().map(|(k, _)| k.name().to_string()),
    };
    p.value = metric.of(&p);
    p
}

/// Runs a sweep of `d` over `x` (and `y`), in parallel on the current rayon
/// pool; `on_point` is called once per finished point (from any worker),
/// e.g. to advance a progress bar. Gives up as soon as `stop` is set (by a
/// signal handler): the workers finish the point they are on and start no
/// other; `None` then, since a partial grid is not a sweep.
///
/// # Panics
/// If `x` and `y` sweep the same parameter.
pub fn run_until(
    d: &Design,
    x: &Axis,
    y: Option<&Axis>,
    metric: SweepMetric,
    on_point: &(dyn Fn() + Sync),
    stop: &std::sync::atomic::AtomicBool,
) -> Option<Sweep> {
    if let Some(y) = y {
        assert_ne!(x.index, y.index, "x and y sweep the same parameter");
    }
    let xs = x.values();
    let ys = y.map(Axis::values);
    let ny = ys.as_ref().map_or(1, Vec::len);
    let total = xs.len() * ny;
    let samples = d.objective.samples;
    let points: Vec<Point> = (0..total)
        .into_par_iter()
        .map_init(
            || (d.clone(), Scratch::new(samples)),
            |(di, s), i| {
                if stop.load(std::sync::atomic::Ordering::Relaxed) {
                    return None;
                }
                let (ix, iy) = (i / ny, i % ny);
                di.caster = d.caster;
                *di.caster.get_mut(x.index) = xs[ix];
                let yv = match (y, &ys) {
                    (Some(ya), Some(ys)) => {
                        *di.caster.get_mut(ya.index) = ys[iy];
                        Some(ys[iy])
                    }
                    _ => None,
                };
                let p = point(di, metric, xs[ix], yv, s);
                on_point();
                Some(p)
            },
        )
        .collect::<Option<Vec<Point>>>()?;
    if stop.load(std::sync::atomic::Ordering::Relaxed) {
        return None;
    }
    let constrained = !evaluate::assess_once(d).constraints.is_empty();
    let no_effect = no_effect(&points);
    let best = if no_effect { None } else { best_index(&points) };
    Some(Sweep {
        name: d.name.clone(),
        metric,
        x: x.clone(),
        y: y.cloned(),
        constrained,
        points,
        best,
        no_effect,
    })
}

/// Whether `points` all tie ([`Sweep::no_effect`]).
fn no_effect(points: &[Point]) -> bool {
    let any_feasible = points.iter().any(|p| p.feasible);
    let counted: Vec<f64> = points
        .iter()
        .filter(|p| p.feasible || !any_feasible)
        .map(|p| p.value)
        .collect();
    let Some(&v0) = counted.first() else {
        return false;
    };
    counted.len() >= 2
        && counted
            .iter()
            .all(|v| v.is_finite() && (v - v0).abs() <= NO_EFFECT_TOL * v0.abs().max(1.0))
}

fn best_index(points: &[Point]) -> Option<usize> {
    let key = |p: &Point| {
        if p.value.is_nan() {
            f64::INFINITY
        } else {
            p.value
        }
    };
    let pick = |feasible_only: bool| {
        points
            .iter()
            .enumerate()
            .filter(|(_, p)| !feasible_only || p.feasible)
            .fold(None::<(usize, f64)>, |best, (i, p)| match best {
                Some((_, b)) if b <= key(p) => best,
                _ => Some((i, key(p))),
            })
            .map(|(i, _)| i)
    };
    pick(true).or_else(|| pick(false))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_and_values() {
        let a = Axis::parse("b:0.01:0.1:10").unwrap();
        assert_eq!((a.name, a.index, a.steps, a.unit), ("b", 0, 10, "m"));
        let v = a.values();
        assert_eq!(v.len(), 10);
        assert_eq!(v[0], 0.01);
        assert_eq!(v[9], 0.1);
        assert!((v[1] - 0.02).abs() < 1e-15);
        assert_eq!(Axis::parse("m3:10:50:2").unwrap().unit, "kg");
    }

    #[test]
    fn parse_errors_are_one_line_saying_what_is_wrong() {
        for (s, want) in [
            ("q:1:2:3", "unknown parameter `q`"),
            ("b:0.1:0.1:3", "MIN must be less than MAX"),
            ("b:0.2:0.1:3", "MIN must be less than MAX"),
            ("b:0.01:0.1:1", "between 2 and"),
            ("b:0.01:0.1:2.5", "must be an integer"),
            ("b:0.01:0.1", "malformed axis"),
            ("b:x:0.1:3", "is not a number"),
            ("b:-1:0.1:3", "finite number > 0"),
            ("b:0.01:inf:3", "finite number > 0"),
            ("b:0.01:NaN:3", "finite number > 0"),
        ] {
            let e = Axis::parse(s).unwrap_err();
            assert!(e.contains(want), "{s}: {e}");
            assert!(!e.contains('\n'), "{s}: {e}");
        }
    }

    #[test]
    fn kinematic_matches_svd_of_augmented_inverse() {
        let p = CasterParams::thesis();
        let betas = crate::model::polar_angles(4);
        for steering in [
            crate::objective::Steering::Heading,
            crate::objective::Steering::Common,
        ] {
            let cfg = ObjectiveConfig {
                samples: 36,
                steering,
                ..Default::default()
            };
            let mut want: f64 = 0.0;
            for k in 0..cfg.samples {
                let a = cfg.angle(k);
                let phis: Vec<f64> = betas.iter().map(|&b| cfg.steering_angle(a, b)).collect();
                let j = crate::kinematics::augmented_inverse(&p, &betas, &phis);
                want = want.max(crate::kinematics::condition_number(&j));
                let lpi = crate::kinematics::left_pseudo_inverse(&p, &betas, &phis).unwrap();
                let c = crate::kinematics::condition_number(&lpi);
                assert!((c / crate::kinematics::condition_number(&j) - 1.0).abs() < 1e-10);
            }
            let got = kinematic_condition(&p, &betas, &cfg);
            assert!((got / want - 1.0).abs() < 1e-10, "{got} vs {want}");
        }
    }
}

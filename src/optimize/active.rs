//! Why the optimum is where it is: the active set of a job's best design
//! and a Lagrange-multiplier estimate for each active constraint and each
//! variable at a bound (issue 12 item 3).
//!
//! At a local minimum `x*` of `f` subject to `g_j(x) <= 0` and
//! `lo <= x <= hi`, the KKT conditions read
//! `grad f + sum_j mu_j grad g_j + sum_i nu_i s_i e_i = 0` over the active
//! constraints `j` and the variables `i` at a bound (`s_i = +1` at the upper,
//! `-1` at the lower bound). The gradients are central finite differences
//! (relative step [`FD_STEP`] of each variable's range) and the multipliers
//! `(mu, nu)` the least-squares (minimum-norm) solution of that system. A
//! multiplier is the first-order improvement of the objective per unit of
//! relaxation: moving an upper bound up by `d` lowers the optimum by about
//! `nu d`; allowing `g_j <= e` lowers it by about `mu_j e`. For a motor
//! constraint `g = required / rating - 1`, `g <= e` is the same as a rating
//! larger by the factor `1 + e`; for the stability margin
//! `g = (m_min - m) / m_min`, it is `m_min` smaller by the factor `1 - e`.

use super::Job;
use super::problem::Scratch;
use crate::sizing::ConstraintKind;

/// A constraint counts as active when `g >= -ACTIVE_TOL` (`g` is relative).
pub const ACTIVE_TOL: f64 = 1e-6;
/// A variable is at a bound when within `BOUND_TOL` of its range from it.
pub const BOUND_TOL: f64 = 1e-6;
/// Finite-difference step, relative to each variable's range.
pub const FD_STEP: f64 = 1e-6;

pub use crate::spec::ActiveEntry;

/// The first-order picture at `x`: the active constraints and bounds, the
/// gradients of the objective and of each active constraint (central
/// differences), the multipliers and the KKT residual.
struct Kkt {
    names: Vec<String>,
    /// The variables' ranges `hi - lo`.
    range: Vec<f64>,
    /// The objective at `x`.
    f: f64,
    /// Active constraints `(kind, g)`.
    cons: Vec<(ConstraintKind, f64)>,
    /// Variables at a bound: (index, +1 upper / -1 lower).
    bounds: Vec<(usize, f64)>,
    /// `grad f`.
    gf: nalgebra::DVector<f64>,
    /// Columns: `grad g_j` of the active constraints, then `s_i e_i` of the
    /// bounds.
    a: nalgebra::DMatrix<f64>,
    /// The multipliers, one per column of `a` (NaN when not computable).
    lambda: nalgebra::DVector<f64>,
    /// `|grad f + A lambda| / |grad f|` (0 when `grad f = 0`).
    residual: f64,
}

fn kkt(job: &Job, x: &[f64], always_gradient: bool) -> Kkt {
    let space = &job.space;
    let names = space.names();
    let (lo, hi) = space.bounds();
    let np = space.params.len();
    let mut scratch = Scratch::new(job);
    let mut eval = |x: &[f64]| {
        scratch.decode(job, x);
        let (a, c) = scratch.assess(job);
        (a.objective, c)
    };
    let (f, c0) = eval(x);
    let cons: Vec<(ConstraintKind, f64)> = c0.iter().filter(|(_, g)| *g >= -ACTIVE_TOL).collect();
    // (index, +1 upper / -1 lower); angles have no bounds.
    let bounds: Vec<(usize, f64)> = (0..np)
        .filter_map(|i| {
            let w = hi[i] - lo[i];
            if hi[i] - x[i] <= BOUND_TOL * w {
                Some((i, 1.0))
            } else if x[i] - lo[i] <= BOUND_TOL * w {
                Some((i, -1.0))
            } else {
                None
            }
        })
        .collect();
    let n = x.len();
    let range: Vec<f64> = (0..n).map(|i| hi[i] - lo[i]).collect();
    let k = cons.len() + bounds.len();
    let mut gf = nalgebra::DVector::<f64>::zeros(n);
    let mut a = nalgebra::DMatrix::<f64>::zeros(n, k);
    if k == 0 && !always_gradient {
        return Kkt {
            names,
            range,
            f,
            cons,
            bounds,
            gf,
            a,
            lambda: nalgebra::DVector::zeros(0),
            residual: 0.0,
        };
    }
    let mut xp = x.to_vec();
    for i in 0..n {
        let h = FD_STEP * (hi[i] - lo[i]).max(x[i].abs()).max(1e-12);
        xp[i] = x[i] + h;
        let (fp, cp) = eval(&xp);
        xp[i] = x[i] - h;
        let (fm, cm) = eval(&xp);
        xp[i] = x[i];
        gf[i] = (fp - fm) / (2.0 * h);
        for (j, (kind, _)) in cons.iter().enumerate() {
            let gp = cp.get(*kind).unwrap_or(f64::NAN);
            let gm = cm.get(*kind).unwrap_or(f64::NAN);
            a[(i, j)] = (gp - gm) / (2.0 * h);
        }
    }
    for (j, &(i, s)) in bounds.iter().enumerate() {
        a[(i, cons.len() + j)] = s;
    }
    let rhs = -&gf;
    // A gradient the model could not evaluate (a neighbour outside what it
    // can compute) has no multipliers: NaN, never a panic or an endless SVD
    // (nalgebra's SVD neither converges nor sorts on non-finite entries).
    let finite = a.iter().chain(rhs.iter()).all(|v| v.is_finite());
    let lambda = if k == 0 {
        nalgebra::DVector::zeros(0)
    } else {
        finite
            .then(|| nalgebra::linalg::SVD::try_new(a.clone(), true, true, f64::EPSILON, 10_000))
            .flatten()
            .and_then(|svd| svd.solve(&rhs, 1e-12).ok())
            .unwrap_or_else(|| nalgebra::DVector::from_element(k, f64::NAN))
    };
    let resid = (&a * &lambda - &rhs).norm();
    let scale = gf.norm();
    let residual = if scale > 0.0 { resid / scale } else { 0.0 };
    Kkt {
        names,
        range,
        f,
        cons,
        bounds,
        gf,
        a,
        lambda,
        residual,
    }
}

/// What holds one free variable where it is at the optimum (report.html's
/// "what decides each variable").
#[derive(Clone, Debug, PartialEq)]
pub struct Hold {
    /// The variable ([`super::space::SearchSpace::names`]).
    pub name: String,
    /// Its value at the optimum, in [`variable_unit`].
    pub value: f64,
    /// What holds it: its bound (`"upper bound"`), the active constraints
    /// that balance the objective's pull along it (`"drive_speed"`), or
    /// nothing (an interior optimum: zero gradient).
    pub held_by: String,
    /// The numbers behind it, in words.
    pub why: String,
}

/// A share of the objective below which its change over a variable's whole
/// range counts as zero (a stationary objective).
pub const ZERO_GRADIENT: f64 = 1e-4;

/// What holds each free variable at `x` (from the active set, [`active_set`]'s
/// KKT system): a variable at a bound is held by it; otherwise by the active
/// constraints whose term `mu_j dg_j/dx_i` balances the objective's
/// gradient along it (those within a tenth of the largest); with none, it is
/// in the interior, where the objective's gradient is zero (its change over
/// the whole range under [`ZERO_GRADIENT`] of the objective) or, if not, the
/// search stopped short of a stationary point.
#[must_use]
pub fn holds(job: &Job, x: &[f64]) -> Vec<Hold> {
    let k = kkt(job, x, true);
    let nc = k.cons.len();
    (0..x.len())
        .map(|i| {
            let name = k.names[i].clone();
            let slope = k.gf[i] * k.range[i];
            if let Some(j) = k.bounds.iter().position(|&(b, _)| b == i) {
                let which = if k.bounds[j].1 > 0.0 { "upper" } else { "lower" };
                return Hold {
                    name,
                    value: x[i],
                    held_by: format!("its {which} bound"),
                    why: format!(
                        "the objective would improve beyond it (by about {} per {})",
                        crate::format::short(k.lambda[nc + j]),
                        match variable_unit(&k.names[i]) {
                            "" => "unit of ratio",
                            u => u,
                        }
                    ),
                };
            }
            let terms: Vec<(usize, f64)> = (0..nc)
                .map(|j| (j, (k.lambda[j] * k.a[(i, j)]).abs()))
                .filter(|(_, t)| t.is_finite())
                .collect();
            let top = terms.iter().map(|t| t.1).fold(0.0, f64::max);
            let tiny = ZERO_GRADIENT * k.f.abs().max(1e-12) / k.range[i].max(1e-300);
            let by: Vec<&str> = terms
                .iter()
                .filter(|(_, t)| *t > tiny && *t >= 0.1 * top)
                .map(|(j, _)| k.cons[*j].0.name())
                .collect();
            if !by.is_empty() {
                Hold {
                    name,
                    value: x[i],
                    held_by: by.join(", "),
                    why: "an active constraint: moving the variable either way would violate it or worsen the objective".to_string(),
                }
            } else if slope.abs() <= ZERO_GRADIENT * k.f.abs().max(1e-12) {
                Hold {
                    name,
                    value: x[i],
                    held_by: "nothing (interior)".to_string(),
                    why: format!(
                        "zero gradient: the objective is stationary in it (changes by {} over its whole range, to first order)",
                        crate::format::short(slope.abs())
                    ),
                }
            } else {
                Hold {
                    name,
                    value: x[i],
                    held_by: "nothing (interior)".to_string(),
                    why: format!(
                        "the objective still changes by {} over its range along it, to first order: the search stopped short of a stationary point",
                        crate::format::short(slope.abs())
                    ),
                }
            }
        })
        .collect()
}

/// The active set and its multipliers at `x`, plus the KKT residual
/// `|grad f + A lambda| / |grad f|` (0 when `grad f = 0`).
#[must_use]
pub fn active_set(job: &Job, x: &[f64]) -> (Vec<ActiveEntry>, f64) {
    let Kkt {
        names,
        cons,
        bounds,
        lambda,
        residual,
        ..
    } = kkt(job, x, false);
    if cons.is_empty() && bounds.is_empty() {
        return (Vec::new(), 0.0);
    }
    let k = cons.len() + bounds.len();
    let mut out = Vec::with_capacity(k);
    for (j, (kind, g)) in cons.iter().enumerate() {
        let explanation = match kind {
            ConstraintKind::StabilityMargin => {
                "g = (margin_min - margin) / margin_min; relaxing by e lowers margin_min by the factor 1 - e"
            }
            ConstraintKind::CasterInside => {
                "g = max_i (s + c - d_i) / (s + c); relaxing by e lets each swept circle (with its clearance) reach e (s + c) beyond the outline"
            }
            ConstraintKind::CasterClearance => {
                "g = max_{i<j} (2 s + c - |p_i - p_j|) / (2 s + c); relaxing by e lets neighbouring swept circles overlap by e (2 s + c)"
            }
            ConstraintKind::DrivePeakSpeed | ConstraintKind::SteerPeakSpeed => {
                "g = n / n_line(T_pk) - 1; relaxing by e is a torque-speed line whose speed at the peak torque is larger by the factor 1 + e"
            }
            _ => {
                "g = required / rating - 1; relaxing by e is a motor rating larger by the factor 1 + e"
            }
        };
        out.push(ActiveEntry {
            kind: "constraint".into(),
            name: kind.name().into(),
            value: *g,
            bound: None,
            sensitivity: lambda[j],
            unit: "per unit of g".into(),
            explanation: explanation.into(),
        });
    }
    for (j, &(i, s)) in bounds.iter().enumerate() {
        let name = &names[i];
        let unit = match variable_unit(name) {
            "" => "unit of ratio",
            u => u,
        };
        let (which, dir) = if s > 0.0 {
            ("upper", "raising")
        } else {
            ("lower", "lowering")
        };
        out.push(ActiveEntry {
            kind: "bound".into(),
            name: name.clone(),
            value: x[i],
            bound: Some(which.into()),
            sensitivity: lambda[cons.len() + j],
            unit: format!("per {unit}"),
            explanation: format!("at its {which} bound; {dir} the bound by d improves the objective by about sensitivity * d"),
        });
    }
    (out, residual)
}

/// The unit of the search variable `name` ([`super::space::SearchSpace::names`]):
/// `kg` for the masses, `m` for the lengths, `rad` for a placement angle
/// `beta_i`, empty for a gear ratio (dimensionless).
#[must_use]
pub fn variable_unit(name: &str) -> &'static str {
    match name {
        "m1" | "m2" | "m3" => "kg",
        n if n.starts_with("beta_") => "rad",
        n if n.ends_with("_ratio") => "",
        _ => "m",
    }
}

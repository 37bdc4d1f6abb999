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
//!
//! A variable that the objective does not depend on is *flat*
//! ([`flat_variables`]: issue 21 item 1): the optimiser's value of it is
//! arbitrary within the range where the design stays feasible, so the
//! result keeps the problem's own value there and the active set lists it
//! as `flat` (the translational metric does not depend on `h`, for one:
//! only the footprint, the stability margin or `upright` do).

use super::Job;
use super::problem::Scratch;
use crate::constraint::ConstraintKind;

/// A constraint counts as active when `g >= -ACTIVE_TOL` (`g` is relative).
pub const ACTIVE_TOL: f64 = 1e-6;
/// A variable is at a bound when within `BOUND_TOL` of its range from it.
pub const BOUND_TOL: f64 = 1e-6;
/// Finite-difference step, relative to each variable's range.
pub const FD_STEP: f64 = 1e-6;

pub use crate::spec::ActiveEntry;

/// Relative tolerance below which two values of the objective count as
/// the same in [`flat_variables`]: far above the round-off of an
/// evaluation (about 1e-15), far below any effect an optimiser could use.
pub const FLAT_TOL: f64 = 1e-10;

/// Fractions of a variable's range at which [`flat_variables`] probes the
/// objective (besides the value at `x`): both bounds and uneven interior
/// points, so that no symmetric dependence hides.
pub const FLAT_PROBES: [f64; 7] = [0.0, 0.137, 0.29, 0.5, 0.643, 0.781, 1.0];

/// Bisection steps that find each end of a flat variable's feasible range.
const RANGE_STEPS: usize = 48;

/// A variable the objective does not depend on ([`flat_variables`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flat {
    /// Its coordinate in `x`.
    pub index: usize,
    /// The range about its value at `x` over which the design stays
    /// feasible (moving it alone): every value in it is as good.
    pub feasible: [f64; 2],
}

impl Flat {
    /// The feasible range as text, `[lo, hi] unit` (no unit for a ratio).
    #[must_use]
    pub fn range_text(&self, unit: &str) -> String {
        crate::format::with_unit(
            format!(
                "[{}, {}]",
                crate::error::compact(self.feasible[0]),
                crate::error::compact(self.feasible[1])
            ),
            unit,
        )
    }
}

/// The variables of `job` that the objective does not depend on at `x`:
/// moving variable `i` alone to each of [`FLAT_PROBES`] across its range
/// leaves the objective within [`FLAT_TOL`] (relative) of its value at
/// `x`, and finite. The constraints may depend on it (the footprint and the
/// `upright` constraint depend on `h`, the translational metric does not):
/// then each is as good as any other where the design stays feasible, and
/// [`Flat::feasible`] is that range (found by bisection, the connected
/// part that holds `x`; the whole range when `x` is infeasible).
#[must_use]
pub fn flat_variables(job: &Job, x: &[f64]) -> Vec<Flat> {
    let (lo, hi) = job.space.bounds();
    let mut scratch = Scratch::new(job);
    let mut eval = |x: &[f64]| {
        scratch.decode(job, x);
        scratch.assess(job).0
    };
    let a0 = eval(x);
    let f0 = a0.objective;
    if !f0.is_finite() {
        return Vec::new();
    }
    let same = |f: f64| f.is_finite() && (f - f0).abs() <= FLAT_TOL * f0.abs().max(1.0);
    let mut xp = x.to_vec();
    let mut out = Vec::new();
    for i in 0..x.len() {
        let flat = FLAT_PROBES.iter().all(|&t| {
            xp[i] = lo[i] + t * (hi[i] - lo[i]);
            same(eval(&xp).objective)
        });
        if !flat {
            xp[i] = x[i];
            continue;
        }
        let mut end = |to: f64| {
            xp[i] = to;
            if !a0.feasible || eval(&xp).feasible {
                return to;
            }
            // x[i] is feasible, `to` is not: bisect between them.
            let (mut ok, mut bad) = (x[i], to);
            for _ in 0..RANGE_STEPS {
                let mid = 0.5 * (ok + bad);
                xp[i] = mid;
                if eval(&xp).feasible {
                    ok = mid;
                } else {
                    bad = mid;
                }
            }
            ok
        };
        let feasible = [end(lo[i]), end(hi[i])];
        xp[i] = x[i];
        out.push(Flat { index: i, feasible });
    }
    out
}

/// The first-order picture at `x`: the active constraints and bounds, the
/// gradients of the objective and of each active constraint (central
/// differences), the multipliers and the KKT residual. The variables in
/// `flat` have no bound entry; placement angles have no bounds.
struct Kkt {
    names: Vec<String>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// The objective at `x`.
    f: f64,
    /// Active constraints `(kind, g)`.
    cons: Vec<(ConstraintKind, f64)>,
    /// Variables at a bound: (index, +1 upper / -1 lower).
    bounds: Vec<(usize, f64)>,
    /// `grad f` (zeros when not computed).
    gf: nalgebra::DVector<f64>,
    /// Columns: `grad g_j` of the active constraints, then `s_i e_i` of the
    /// bounds.
    a: nalgebra::DMatrix<f64>,
    /// The multipliers, one per column of `a` (NaN when not computable).
    lambda: nalgebra::DVector<f64>,
    /// `|grad f + A lambda| / |grad f|` (0 when `grad f = 0`).
    residual: f64,
}

/// [`Kkt`] at `x`; without active constraints or bounds the gradients are
/// computed only when `always_gradient`.
fn kkt(job: &Job, x: &[f64], flat: &[Flat], always_gradient: bool) -> Kkt {
    let is_flat = |i: usize| flat.iter().any(|f| f.index == i);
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
    // (index, +1 upper / -1 lower): the parameters and the gear ratios;
    // placement angles (after the parameters) have no bounds.
    let angles = np..np + if space.placement { space.wheels - 1 } else { 0 };
    let bounds: Vec<(usize, f64)> = (0..x.len())
        .filter(|&i| !is_flat(i) && !angles.contains(&i))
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
    let k = cons.len() + bounds.len();
    let mut gf = nalgebra::DVector::<f64>::zeros(n);
    let mut a = nalgebra::DMatrix::<f64>::zeros(n, k);
    let mut xp = x.to_vec();
    let fd = k > 0 || always_gradient;
    for i in (0..n).filter(|_| fd) {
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
    let (lambda, residual) = if k == 0 {
        (nalgebra::DVector::zeros(0), 0.0)
    } else {
        let lambda = finite
            .then(|| nalgebra::linalg::SVD::try_new(a.clone(), true, true, f64::EPSILON, 10_000))
            .flatten()
            .and_then(|svd| svd.solve(&rhs, 1e-12).ok())
            .unwrap_or_else(|| nalgebra::DVector::from_element(k, f64::NAN));
        let resid = (&a * &lambda - &rhs).norm();
        let scale = gf.norm();
        (lambda, if scale > 0.0 { resid / scale } else { 0.0 })
    };
    Kkt {
        names,
        lo,
        hi,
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
/// "What holds each variable").
#[derive(Clone, Debug, PartialEq)]
pub struct Hold {
    /// The variable ([`super::space::SearchSpace::names`]).
    pub name: String,
    /// Its value at the optimum, in [`variable_unit`].
    pub value: f64,
    /// What holds it: its bound (`"its upper bound"`), the active
    /// constraints that balance the objective's pull along it
    /// (`"drive_speed"`), or nothing (interior, or flat).
    pub held_by: String,
    /// The numbers behind it, in words.
    pub why: String,
}

/// A share of the objective below which its change over a variable's whole
/// range counts as zero (a stationary objective) in [`holds`].
pub const ZERO_GRADIENT: f64 = 1e-4;

/// What holds each free variable at `x` (from the active set's KKT
/// system): a variable in `flat` ([`flat_variables`]) nothing, the
/// objective does not depend on it; one in `undecided`
/// ([`super::undecided::undecided`]) nothing, the optimum moves along it;
/// a variable at a bound its bound; else
/// the active constraints whose term `mu_j dg_j/dx_i` balances the
/// objective's gradient along it (those within a tenth of the largest);
/// with none it is in the interior, where the objective's gradient is zero
/// (its first-order change over the whole range under [`ZERO_GRADIENT`] of
/// the objective) or, if not, the search stopped short of a stationary
/// point.
#[must_use]
pub fn holds(
    job: &Job,
    x: &[f64],
    flat: &[Flat],
    undecided: &[super::undecided::Undecided],
) -> Vec<Hold> {
    let k = kkt(job, x, flat, true);
    let nc = k.cons.len();
    let small = ZERO_GRADIENT * k.f.abs().max(1e-12);
    (0..x.len())
        .map(|i| {
            let name = k.names[i].clone();
            let range = k.hi[i] - k.lo[i];
            let hold = |held_by: String, why: String| Hold {
                name: name.clone(),
                value: x[i],
                held_by,
                why,
            };
            if let Some(f) = flat.iter().find(|f| f.index == i) {
                return hold(
                    "nothing (flat)".into(),
                    format!(
                        "the objective does not depend on it: any value in {} is as good",
                        f.range_text(variable_unit(&k.names[i]))
                    ),
                );
            }
            if let Some(u) = undecided.iter().find(|u| u.index == i) {
                return hold(
                    "nothing (undecided)".into(),
                    format!(
                        "the optimum is not a point: {}, all reach the same objective",
                        u.describe(job)
                    ),
                );
            }
            if let Some(j) = k.bounds.iter().position(|&(b, _)| b == i) {
                let which = if k.bounds[j].1 > 0.0 { "upper" } else { "lower" };
                return hold(
                    format!("its {which} bound"),
                    format!(
                        "the objective would improve beyond it (by about {} per {})",
                        crate::format::short(k.lambda[nc + j]),
                        unit_of(&k.names[i])
                    ),
                );
            }
            let terms: Vec<(usize, f64)> = (0..nc)
                .map(|j| (j, (k.lambda[j] * k.a[(i, j)]).abs() * range))
                .filter(|(_, t)| t.is_finite())
                .collect();
            let top = terms.iter().map(|t| t.1).fold(0.0, f64::max);
            let by: Vec<&str> = terms
                .iter()
                .filter(|(_, t)| *t > small && *t >= 0.1 * top)
                .map(|(j, _)| k.cons[*j].0.name())
                .collect();
            let slope = (k.gf[i] * range).abs();
            if !by.is_empty() {
                hold(
                    by.join(", "),
                    "active: moving the variable either way violates it or worsens the objective".into(),
                )
            } else if slope <= small {
                hold(
                    "nothing (interior)".into(),
                    format!(
                        "zero gradient: the objective is stationary in it (to first order it changes by {} over the whole range)",
                        crate::format::short(slope)
                    ),
                )
            } else {
                hold(
                    "nothing (interior)".into(),
                    format!(
                        "to first order the objective still changes by {} over its range: the search stopped short of a stationary point",
                        crate::format::short(slope)
                    ),
                )
            }
        })
        .collect()
}

/// The active set and its multipliers at `x`, plus the KKT residual
/// `|grad f + A lambda| / |grad f|` (0 when `grad f = 0`); the variables
/// in `flat` ([`flat_variables`]) are listed as `flat` and take no part in
/// the KKT system (the objective's gradient along them is zero).
#[must_use]
pub fn active_set(job: &Job, x: &[f64], flat: &[Flat]) -> (Vec<ActiveEntry>, f64) {
    let Kkt {
        names,
        lo,
        hi,
        cons,
        bounds,
        lambda,
        residual,
        ..
    } = kkt(job, x, flat, false);
    let flat_entries = flat.iter().map(|f| {
        let name = &names[f.index];
        ActiveEntry {
            kind: "flat".into(),
            name: name.clone(),
            value: x[f.index],
            bound: None,
            sensitivity: 0.0,
            unit: format!("per {}", unit_of(name)),
            explanation: format!(
                "the objective does not depend on {name} (probed across its range): any {name} in {} is as good{}; fix it, or add what should decide it (the full metric, a stability margin)",
                f.range_text(variable_unit(name)),
                if f.feasible == [lo[f.index], hi[f.index]] {
                    " (its whole range)"
                } else {
                    " (beyond, a constraint fails)"
                }
            ),
        }
    });
    if cons.is_empty() && bounds.is_empty() {
        return (flat_entries.collect(), 0.0);
    }
    let k = cons.len() + bounds.len();
    let mut out = Vec::with_capacity(k);
    for (j, (kind, g)) in cons.iter().enumerate() {
        let explanation = explanation(*kind);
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
        let unit = unit_of(name);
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
    out.extend(flat_entries);
    (out, residual)
}

/// The unit of relaxation of variable `name`: its unit, or "unit of
/// ratio" for a gear ratio.
fn unit_of(name: &str) -> &'static str {
    match variable_unit(name) {
        "" => "unit of ratio",
        u => u,
    }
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

/// What relaxing constraint `kind` by `e` (`g <= e` instead of `g <= 0`)
/// means, in words, from the form of its `g`.
#[must_use]
pub fn explanation(kind: ConstraintKind) -> &'static str {
    use ConstraintKind as K;
    match kind {
        K::DriveTorque
        | K::DrivePeakTorque
        | K::DriveSpeed
        | K::SteerTorque
        | K::SteerPeakTorque
        | K::SteerSpeed => {
            "g = required / rating - 1; relaxing by e is a motor rating larger by the factor 1 + e"
        }
        K::DrivePeakSpeed | K::SteerPeakSpeed => {
            "g = n / n_line(T_pk) - 1; relaxing by e is a torque-speed line whose speed at the peak torque is larger by the factor 1 + e"
        }
        K::StabilityMargin => {
            "g = (margin_min - margin) / margin_min; relaxing by e lowers margin_min by the factor 1 - e"
        }
        K::CasterInside => {
            "g = max_i (s + c - d_i) / (s + c); relaxing by e lets each swept circle (with its clearance) reach e (s + c) beyond the outline"
        }
        K::CasterClearance => {
            "g = max_{i<j} (2 s + c - |p_i - p_j|) / (2 s + c); relaxing by e lets neighbouring swept circles overlap by e (2 s + c)"
        }
        K::Acceleration => {
            "g = acceleration_min / linear_min - 1; relaxing by e accepts an acceleration_min smaller by the factor 1 / (1 + e)"
        }
        K::TipOver => {
            "g = acceleration_min / tip_over - 1; relaxing by e accepts a base that tips at an acceleration smaller by the factor 1 / (1 + e) than acceleration_min"
        }
        K::AngularAcceleration => {
            "g = angular_acceleration_min / angular_min - 1; relaxing by e accepts an angular_acceleration_min smaller by the factor 1 / (1 + e)"
        }
        K::KappaMax => {
            "g = kappa_max / limit - 1; relaxing by e is a limit on kappa_max larger by the factor 1 + e"
        }
        K::MotorsTip => {
            "g = tip_ratio - 1; relaxing by e lets the motors reach (1 + e) times the acceleration that tips the base"
        }
        K::MotorsSlip => {
            "g = slip_ratio - 1; relaxing by e lets the motors reach (1 + e) times mu g, the acceleration at which the wheels slip"
        }
        K::Upright => {
            "g = -d_min / h; relaxing by e lets the centre of mass lie up to e h outside the contact hull"
        }
        K::ParetoEpsilon => {
            "g = B / epsilon - 1; relaxing by e moves this Pareto point's bound on the second objective up by the factor 1 + e"
        }
        K::TieBreak => {
            "g = f / (f* (1 + tie_tolerance)) - 1; relaxing by e accepts an objective larger by the factor 1 + e than the optimum's tolerance allows"
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each constraint's explanation names its own quantity: only the six
    /// motor ratings speak of "a motor rating" (the capability constraints
    /// used to get that text too).
    #[test]
    fn each_constraint_is_explained_in_its_own_terms() {
        for k in ConstraintKind::ALL {
            let e = explanation(k);
            let rating = e.contains("motor rating");
            let is_rating = matches!(
                k,
                ConstraintKind::DriveTorque
                    | ConstraintKind::DrivePeakTorque
                    | ConstraintKind::DriveSpeed
                    | ConstraintKind::SteerTorque
                    | ConstraintKind::SteerPeakTorque
                    | ConstraintKind::SteerSpeed
            );
            assert_eq!(rating, is_rating, "{}: {e}", k.name());
            assert!(e.starts_with("g = "), "{}: {e}", k.name());
        }
        assert!(explanation(ConstraintKind::Acceleration).contains("acceleration_min"));
        assert!(explanation(ConstraintKind::Upright).contains("contact hull"));
    }
}

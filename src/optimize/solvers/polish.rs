//! Local polish of a start's best onto its active constraints.

use argmin::core::observers::ObserverMode;
use argmin::core::{Error as ArgminError, Executor, State};
use argmin::solver::neldermead::NelderMead;

use crate::optimize::problem::{Evaluator, INFEASIBLE, LagrangianProblem};

/// The first simplex's edge of the polish after a global search.
pub const FROM_SEARCH: f64 = 0.1;

/// The augmented-Lagrangian state a polish ends with: one multiplier per
/// constraint kind and the penalty `rho`. A warm start that continues a
/// solved neighbour (the previous point of a Pareto front) begins from
/// its neighbour's, which are near its own, instead of from zero.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Duals {
    pub lambda: [f64; crate::constraint::CONSTRAINT_KINDS],
    pub rho: f64,
}

impl Default for Duals {
    /// No multipliers, `rho = 10`: the start of a polish after a search.
    fn default() -> Self {
        Duals {
            lambda: [0.0; crate::constraint::CONSTRAINT_KINDS],
            rho: 10.0,
        }
    }
}

/// Local polish of the start's best, in three steps:
///
/// 1. augmented-Lagrangian rounds, each an argmin Nelder-Mead solve of the
///    Powell-Hestenes-Rockafellar function with multiplier updates, which
///    follow curved constraint boundaries (e.g. the offset against `m3`
///    through the steering torque) instead of stalling at them;
/// 2. feasibility restoration: a slightly infeasible Lagrangian solution is
///    pulled back by bisection towards the best feasible design;
/// 3. compass search in the bounded coordinates, which lands exactly on
///    bounds and, by step halving, on any constraint boundary.
///
/// Every evaluation is tracked by its feasibility-rules cost, so the polish
/// never returns anything worse than what it started from.
///
/// The rounds begin from `duals` with a first simplex of edge `size` in
/// the bounded coordinates; each round halves it (down to `1e-4`), and the
/// rounds stop once the design is feasible and the simplex has shrunk a
/// hundredfold. A warm start passes its neighbour's duals and a smaller
/// simplex. Returns the duals of the last round.
///
/// # Errors
/// argmin's (an interrupt, a failed simplex); the polish stops there and
/// the best so far stands.
pub fn polish(ev: &Evaluator, size: f64, duals: Duals) -> Result<Duals, ArgminError> {
    let space = &ev.job.space;
    let widths = space.widths();
    let dim = space.dim();
    let Duals {
        mut lambda,
        mut rho,
    } = duals;
    let mut x = ev.best().expect("evaluated").x;
    let size0 = size;
    let mut size = size;
    let mut prev_violation = f64::INFINITY;
    for _outer in 0..12 {
        if ev.interrupted() {
            return Ok(Duals { lambda, rho });
        }
        let z0 = space.to_unbounded(&x);
        let lp = LagrangianProblem {
            eval: ev,
            lambda,
            rho,
        };
        let nm =
            NelderMead::new(super::nelder_mead::simplex(&z0, size)).with_sd_tolerance(1e-15)?;
        let res = Executor::new(super::Unfailing(lp), nm)
            .configure(|s| s.max_iters(200 * dim as u64 + 200).counting(true))
            .add_observer(ev.observer(false), ObserverMode::Always)
            .run()?;
        let Some(zb) = res.state().get_best_param() else {
            return Ok(Duals { lambda, rho });
        };
        space.from_unbounded(zb, &mut x);
        let (a, c) = ev.assess_full(&x);
        for (k, g) in c.iter() {
            let i = k.index();
            lambda[i] = (lambda[i] + rho * g).max(0.0);
        }
        if a.violation > 0.25 * prev_violation {
            rho = (rho * 10.0).min(1e9);
        }
        prev_violation = a.violation;
        size = (size * 0.5).max(1e-4);
        if a.violation < 1e-13
            && ev.best().is_some_and(|b| b.assessment.feasible())
            && size <= size0 / 100.0
        {
            break;
        }
    }
    restore(ev, &x);
    compass(ev, &widths, 1e-3);
    Ok(Duals { lambda, rho })
}

/// Bisection on the segment from the best feasible design to `x` for the
/// feasible point nearest `x` (tracked, so it becomes the best if it is).
fn restore(ev: &Evaluator, x: &[f64]) {
    let Some(best) = ev.best() else { return };
    if !best.assessment.feasible() || ev.assess(x).feasible() {
        let _ = ev.cost(x);
        return;
    }
    restore_from(ev, &best.x, x);
}

/// Bisection on the segment from the feasible `from` to the infeasible `x`
/// for the feasible point nearest `x`, every point tracked (a cost below
/// [`INFEASIBLE`] is a feasible design's, so one evaluation a step).
pub(super) fn restore_from(ev: &Evaluator, from: &[f64], x: &[f64]) {
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    let mut p = x.to_vec();
    for _ in 0..60 {
        let t = 0.5 * (lo + hi);
        for ((pi, bi), xi) in p.iter_mut().zip(from).zip(x) {
            *pi = bi + t * (xi - bi);
        }
        match ev.cost(&p) {
            Ok(c) if c < INFEASIBLE => lo = t,
            Ok(_) => hi = t,
            Err(_) => return,
        }
    }
}

/// Compass (coordinate pattern) search from the best point: steps of
/// `step * width` along every coordinate, doubling on success and halving on
/// failure down to `1e-13 * width`.
fn compass(ev: &Evaluator, widths: &[f64], step: f64) {
    let space = &ev.job.space;
    let best = ev.best().expect("evaluated");
    let mut x = best.x.clone();
    let mut fx = best.assessment.cost;
    let mut steps: Vec<f64> = widths.iter().map(|w| w * step).collect();
    let mut trial = x.clone();
    for _ in 0..4000 {
        if ev.interrupted() {
            return;
        }
        let mut improved = false;
        for i in 0..x.len() {
            for dir in [1.0, -1.0] {
                trial.copy_from_slice(&x);
                trial[i] += dir * steps[i];
                space.clamp(&mut trial);
                if trial[i] == x[i] {
                    continue;
                }
                let Ok(f) = ev.cost(&trial) else { return };
                if f < fx {
                    fx = f;
                    x.copy_from_slice(&trial);
                    steps[i] *= 2.0;
                    improved = true;
                    break;
                }
            }
        }
        if !improved {
            let mut all_small = true;
            for (s, w) in steps.iter_mut().zip(widths) {
                *s *= 0.5;
                if *s > 1e-13 * w {
                    all_small = false;
                }
            }
            if all_small {
                return;
            }
        }
    }
}

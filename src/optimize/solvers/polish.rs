//! Local polish of a start's best onto its active constraints.

use argmin::core::observers::ObserverMode;
use argmin::core::{Error as ArgminError, Executor, State};
use argmin::solver::neldermead::NelderMead;

use crate::optimize::problem::{Evaluator, INFEASIBLE, LagrangianProblem};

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
/// # Errors
/// argmin's (an interrupt, a failed simplex); the polish stops there and
/// the best so far stands.
pub fn polish(ev: &Evaluator) -> Result<(), ArgminError> {
    let space = &ev.job.space;
    let widths = space.widths();
    let dim = space.dim();
    let mut lambda = [0.0; crate::sizing::CONSTRAINT_KINDS];
    let mut rho = 10.0;
    let mut x = ev.best().expect("evaluated").x;
    let mut size = 0.1;
    let mut prev_violation = f64::INFINITY;
    for _outer in 0..12 {
        if ev.interrupted() {
            return Ok(());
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
            return Ok(());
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
        if a.violation < 1e-13 && ev.best().is_some_and(|b| b.assessment.feasible()) && size <= 1e-3
        {
            break;
        }
    }
    restore(ev, &x);
    compass(ev, &widths, 1e-3);
    Ok(())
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

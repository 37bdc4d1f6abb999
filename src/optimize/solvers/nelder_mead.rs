//! argmin's Nelder-Mead simplex on the bounded parameterisation.

use argmin::core::observers::ObserverMode;
use argmin::core::{Error as ArgminError, Executor};
use argmin::solver::neldermead::NelderMead;

use crate::optimize::problem::{Evaluator, UnboundedProblem};

/// The initial simplex around `z0`: `z0` and one vertex per coordinate,
/// `size` away from it, stepping away from the saturated ends of the sine
/// map.
#[must_use]
pub fn simplex(z0: &[f64], size: f64) -> Vec<Vec<f64>> {
    let mut simplex = vec![z0.to_vec()];
    for i in 0..z0.len() {
        let mut v = z0.to_vec();
        v[i] += if v[i] > 0.0 { -size } else { size };
        simplex.push(v);
    }
    simplex
}

/// argmin's Nelder-Mead in the unbounded coordinates from `z0`, with an
/// initial simplex of edge `size`; always with an iteration limit (it never
/// stops on an infinite cost without one).
///
/// # Errors
/// argmin's, e.g. when the job is interrupted.
pub fn run(ev: &Evaluator, z0: &[f64], size: f64, tol: f64, iters: u64) -> Result<(), ArgminError> {
    let up = UnboundedProblem { eval: ev };
    let nm = NelderMead::new(simplex(z0, size)).with_sd_tolerance(tol)?;
    Executor::new(super::Unfailing(up), nm)
        .configure(|s| s.max_iters(iters).counting(true))
        .add_observer(ev.observer(true), ObserverMode::Always)
        .run()
        .map(|_| ())
}

//! argmin's L-BFGS on the smooth surrogate of the cost, with a penalty
//! continuation.

use argmin::core::observers::ObserverMode;
use argmin::core::{Error as ArgminError, Executor, State};
use argmin::solver::linesearch::MoreThuenteLineSearch;
use argmin::solver::quasinewton::LBFGS;

use crate::optimize::Settings;
use crate::optimize::problem::{Evaluator, SmoothProblem};

/// Three L-BFGS solves from `z0` (unbounded coordinates), each from the
/// previous one's best, with a sharper log-sum-exp and a heavier penalty.
///
/// # Errors
/// The first of argmin's errors (a failed line search, an interrupt); the
/// continuation stops there.
pub fn run(ev: &Evaluator, settings: &Settings, z0: Vec<f64>) -> Result<(), ArgminError> {
    let mut z = z0;
    for (beta, pen) in [(50.0, 1e2), (200.0, 1e4), (1000.0, 1e6)] {
        if ev.interrupted() {
            break;
        }
        let sp = SmoothProblem {
            eval: ev,
            sharpness: beta,
            penalty: pen,
        };
        let solver =
            LBFGS::new(MoreThuenteLineSearch::new(), 7).with_tolerance_grad(settings.tolerance)?;
        let r = Executor::new(sp, solver)
            .configure(|s| {
                s.param(z.clone())
                    .max_iters(settings.iterations)
                    .counting(true)
            })
            .add_observer(ev.observer(false), ObserverMode::Always)
            .run()?;
        if let Some(p) = r.state().get_best_param() {
            z = p.clone();
        }
    }
    Ok(())
}

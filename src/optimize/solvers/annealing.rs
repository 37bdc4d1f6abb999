//! argmin's simulated annealing on the bounded parameterisation.

use std::cell::RefCell;

use argmin::core::observers::ObserverMode;
use argmin::core::{Error as ArgminError, Executor};
use argmin::solver::simulatedannealing::SimulatedAnnealing;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::optimize::Settings;
use crate::optimize::problem::{AnnealingProblem, Evaluator};

/// Anneals from `z0` (unbounded coordinates) at initial temperature
/// `settings.temperature`, moves drawn from `moves`, acceptance from
/// `accept`; stops after `settings.iterations` or a quarter of them
/// without a new best.
///
/// # Errors
/// argmin's, e.g. when the job is interrupted.
pub fn run(
    ev: &Evaluator,
    settings: &Settings,
    z0: Vec<f64>,
    moves: u64,
    accept: u64,
) -> Result<(), ArgminError> {
    let up = AnnealingProblem {
        eval: ev,
        rng: RefCell::new(Xoshiro256PlusPlus::seed_from_u64(moves)),
    };
    let sa = SimulatedAnnealing::new_with_rng(
        settings.temperature,
        Xoshiro256PlusPlus::seed_from_u64(accept),
    )?
    .with_stall_best(settings.iterations / 4 + 1);
    Executor::new(up, sa)
        .configure(|s| s.param(z0).max_iters(settings.iterations).counting(true))
        .add_observer(ev.observer(true), ObserverMode::Always)
        .run()
        .map(|_| ())
}

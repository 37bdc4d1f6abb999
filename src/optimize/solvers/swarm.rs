//! argmin's particle swarm over the box of the free parameters (the default
//! global search).

use argmin::core::observers::ObserverMode;
use argmin::core::{Error as ArgminError, Executor};
use argmin::solver::particleswarm::ParticleSwarm;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::optimize::Settings;
use crate::optimize::problem::{BoundedProblem, Evaluator};

/// Runs the swarm of `settings.population` particles in `[lo, hi]` for
/// `settings.iterations` iterations, its moves drawn from `rng`.
///
/// # Errors
/// argmin's, e.g. when the job is interrupted.
pub fn run(
    ev: &Evaluator,
    settings: &Settings,
    lo: Vec<f64>,
    hi: Vec<f64>,
    rng: Xoshiro256PlusPlus,
) -> Result<(), ArgminError> {
    let pso = ParticleSwarm::new((lo, hi), settings.population).with_rng_generator(rng);
    Executor::new(BoundedProblem(ev), pso)
        .configure(|s| s.max_iters(settings.iterations).counting(true))
        .add_observer(ev.observer(true), ObserverMode::Always)
        .run()
        .map(|_| ())
}

//! argmin's particle swarm over the box of the free parameters (the default
//! global search), stopped once it has settled.

use argmin::core::observers::ObserverMode;
use argmin::core::{
    Error as ArgminError, Executor, KV, PopulationState, Problem, Solver, TerminationReason,
    TerminationStatus,
};
use argmin::solver::particleswarm::{Particle, ParticleSwarm};
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::optimize::Settings;
use crate::optimize::problem::{BoundedProblem, Evaluator};

/// Relative improvement of the best cost that counts as progress.
pub const SETTLED: f64 = 1e-12;

/// [`ParticleSwarm`] with a termination rule (argmin's `Solver::terminate`):
/// the swarm stops when its best cost has not improved by more than
/// [`SETTLED`] relative in `patience` iterations (`solver.patience`; 0 runs
/// every iteration). The polish then takes the best to its active
/// constraints, so a settled swarm would only spend evaluations; every start
/// still runs. The rule looks at the start's own swarm only, so a job's
/// result does not depend on the number of threads.
struct Settling {
    swarm: ParticleSwarm<Vec<f64>, f64, Xoshiro256PlusPlus>,
    patience: u64,
    best: f64,
    since: u64,
}

type Swarm = PopulationState<Particle<Vec<f64>, f64>, f64>;

impl<'p> Solver<BoundedProblem<'p, '_>, Swarm> for Settling {
    fn name(&self) -> &str {
        "Particle Swarm Optimization (stops when settled)"
    }

    fn init(
        &mut self,
        problem: &mut Problem<BoundedProblem<'p, '_>>,
        state: Swarm,
    ) -> Result<(Swarm, Option<KV>), ArgminError> {
        self.swarm.init(problem, state)
    }

    fn next_iter(
        &mut self,
        problem: &mut Problem<BoundedProblem<'p, '_>>,
        state: Swarm,
    ) -> Result<(Swarm, Option<KV>), ArgminError> {
        let (state, kv) = self.swarm.next_iter(problem, state)?;
        let c = state.get_best_cost();
        if c < self.best - SETTLED * self.best.abs() {
            self.best = c;
            self.since = 0;
        } else {
            self.since += 1;
        }
        Ok((state, kv))
    }

    fn terminate(&mut self, _state: &Swarm) -> TerminationStatus {
        if self.patience > 0 && self.since >= self.patience {
            TerminationStatus::Terminated(TerminationReason::SolverConverged)
        } else {
            TerminationStatus::NotTerminated
        }
    }
}

/// Runs the swarm of `settings.population` particles in `[lo, hi]` for at
/// most `settings.iterations` iterations (fewer once it has settled, see
/// [`Settling`]), its moves drawn from `rng`.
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
    let pso = Settling {
        swarm: ParticleSwarm::new((lo, hi), settings.population).with_rng_generator(rng),
        patience: settings.patience,
        best: f64::INFINITY,
        since: 0,
    };
    Executor::new(BoundedProblem(ev), pso)
        .configure(|s| s.max_iters(settings.iterations).counting(true))
        .add_observer(ev.observer(true), ObserverMode::Always)
        .run()
        .map(|_| ())
}

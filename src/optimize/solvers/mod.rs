//! One start of a job: a global or local argmin solver, then a local polish
//! that drives the best design onto its active constraints.

mod annealing;
mod lbfgs;
mod nelder_mead;
mod polish;
mod swarm;

use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

use super::Settings;
use super::problem::{Evaluator, HistoryPoint};
use crate::spec::SolverName;
pub use polish::{Duals, FROM_SEARCH, polish};

/// A cost that never errors: argmin's Nelder-Mead unwraps the costs of its
/// initial simplex (`NelderMead::init`), so the evaluator's "interrupted"
/// error there would panic. Once the job is interrupted every cost is
/// infinite instead, which ends nothing early but costs nothing either (the
/// evaluator returns before any work); the start is marked cut short and
/// its best so far stands.
pub(crate) struct Unfailing<P>(pub P);

impl<P> argmin::core::CostFunction for Unfailing<P>
where
    P: argmin::core::CostFunction<Param = Vec<f64>, Output = f64>,
{
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, z: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        Ok(self.0.cost(z).unwrap_or(f64::INFINITY))
    }
}

/// The outcome of one start.
#[derive(Clone, Debug)]
pub struct StartResult {
    pub start: usize,
    pub seed: u64,
    pub evaluations: u64,
    pub x: Vec<f64>,
    pub assessment: super::problem::Assessment,
    pub history: Vec<HistoryPoint>,
    /// The error that stopped the start's solver or polish early, other
    /// than an interrupt (e.g. a failed line search); the best so far stands.
    pub solver_error: Option<String>,
    /// Whether the interrupt stopped the start before it ended on its own
    /// (its best is a best so far, not the start's answer).
    pub cut_short: bool,
    /// The duals the start's polish ended with (`None` without a polish):
    /// what a warm start from this start's design continues from.
    pub duals: Option<Duals>,
}

/// The seed of start `i` of a job seeded with `seed` (SplitMix64 of both).
#[must_use]
pub fn start_seed(seed: u64, i: usize) -> u64 {
    let mut z = seed ^ (i as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Runs start `i`: from `x0` (the problem's design, clamped) for start 0
/// and from a seeded random point otherwise. `None` when the job was
/// interrupted before the start made its first evaluation (a start that
/// never ran has no result).
pub fn run_start(ev: &Evaluator, settings: &Settings, i: usize, x0: &[f64]) -> Option<StartResult> {
    let seed = start_seed(settings.seed, i);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let space = &ev.job.space;
    let (lo, hi) = space.bounds();
    // Every start knows the problem's own design.
    if ev.cost(x0).is_err() {
        return None;
    }
    let start: Vec<f64> = if i == 0 {
        x0.to_vec()
    } else {
        lo.iter()
            .zip(&hi)
            .map(|(l, h)| rng.random_range(*l..*h))
            .collect()
    };
    if ev.cost(&start).is_err() {
        // Interrupted: the problem's own design stands.
        return Some(finish_start(ev, i, seed));
    }
    let outcome = match settings.solver {
        SolverName::ParticleSwarm => swarm::run(
            ev,
            settings,
            lo,
            hi,
            Xoshiro256PlusPlus::seed_from_u64(rng.random()),
        ),
        SolverName::NelderMead => nelder_mead::run(
            ev,
            &space.to_unbounded(&start),
            0.5,
            settings.tolerance,
            settings.iterations,
        ),
        SolverName::SimulatedAnnealing => {
            let moves = rng.random();
            let accept = rng.random();
            annealing::run(ev, settings, space.to_unbounded(&start), moves, accept)
        }
        SolverName::Lbfgs => lbfgs::run(ev, settings, space.to_unbounded(&start)),
    };
    // The polish starts from the best so far, whatever stopped the solver.
    let polished = if settings.polish {
        polish(ev, FROM_SEARCH, Duals::default()).map(Some)
    } else {
        Ok(None)
    };
    // An interrupt shows as an error of the executor: not the solver's.
    let duals = polished.as_ref().ok().copied().flatten();
    let solver_error = [outcome, polished.map(|_| ())]
        .into_iter()
        .find_map(Result::err)
        .filter(|_| !ev.cut_short())
        .map(|e| e.to_string());
    let mut r = finish_start(ev, i, seed);
    r.solver_error = solver_error;
    r.duals = duals;
    Some(r)
}

/// The first simplex's edge of a warm start's polish (see [`polish`]).
pub const WARM_SIMPLEX: f64 = 0.01;

/// Where a warm start begins: a solved neighbour's design and the duals its
/// polish ended with (default ones when it had none).
#[derive(Clone, Debug)]
pub struct WarmStart {
    pub x: Vec<f64>,
    pub duals: Duals,
}

impl WarmStart {
    /// The warm start from `s`, a finished start of a neighbouring job.
    #[must_use]
    pub fn from_start(s: &StartResult) -> WarmStart {
        // The multipliers carry over; the penalty starts afresh, since the
        // neighbour's may have grown large enough to make the first rounds
        // ill-conditioned.
        let lambda = s.duals.unwrap_or_default().lambda;
        WarmStart {
            x: s.x.clone(),
            duals: Duals {
                lambda,
                ..Duals::default()
            },
        }
    }
}

/// Runs warm start `i` of a job: the polish alone from `from` (a solved
/// neighbour's design and duals: a Pareto front's previous point, say),
/// with no global search. `None` when the job was interrupted before the
/// start made its first evaluation.
pub fn run_warm_start(
    ev: &Evaluator,
    settings: &Settings,
    i: usize,
    from: &WarmStart,
) -> Option<StartResult> {
    let seed = start_seed(settings.seed, i);
    if ev.cost(&from.x).is_err() {
        return None;
    }
    let polished = polish(ev, WARM_SIMPLEX, from.duals);
    let mut r = finish_start(ev, i, seed);
    r.duals = polished.as_ref().ok().copied();
    r.solver_error = polished
        .err()
        .filter(|_| !ev.cut_short())
        .map(|e| e.to_string());
    Some(r)
}

/// The result of start `i` (seeded `seed`) from what its evaluator tracked.
///
/// # Panics
/// If the evaluator made no evaluation.
#[must_use]
pub fn finish_start(ev: &Evaluator, i: usize, seed: u64) -> StartResult {
    ev.publish_rest();
    let best = ev.best().expect("at least one evaluation");
    StartResult {
        start: i,
        seed,
        evaluations: ev.evaluations(),
        x: best.x,
        assessment: best.assessment,
        history: ev.history(),
        solver_error: None,
        cut_short: ev.cut_short(),
        duals: None,
    }
}

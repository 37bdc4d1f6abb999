//! One start of a job: a global or local argmin solver, then a local polish
//! that drives the best design onto its active constraints.

use std::cell::RefCell;

use argmin::core::{Executor, State};
use argmin::solver::linesearch::MoreThuenteLineSearch;
use argmin::solver::neldermead::NelderMead;
use argmin::solver::particleswarm::ParticleSwarm;
use argmin::solver::quasinewton::LBFGS;
use argmin::solver::simulatedannealing::SimulatedAnnealing;
use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

use super::Settings;
use super::problem::{
    BoundedProblem, Evaluator, HistoryPoint, LagrangianProblem, SmoothProblem, UnboundedProblem,
};
use crate::sizing::CONSTRAINT_KINDS;
use crate::spec::SolverName;

/// The outcome of one start.
#[derive(Clone, Debug)]
pub struct StartResult {
    pub start: usize,
    pub seed: u64,
    pub evaluations: u64,
    pub x: Vec<f64>,
    pub assessment: super::problem::Assessment,
    pub history: Vec<HistoryPoint>,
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
/// and from a seeded random point otherwise.
pub fn run_start(ev: &Evaluator, settings: &Settings, i: usize, x0: &[f64]) -> StartResult {
    let seed = start_seed(settings.seed, i);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let space = &ev.model.space;
    let (lo, hi) = space.bounds();
    // Every start knows the problem's own design.
    let _ = ev.cost(x0);
    let start: Vec<f64> = if i == 0 {
        x0.to_vec()
    } else {
        lo.iter()
            .zip(&hi)
            .map(|(l, h)| rng.random_range(*l..*h))
            .collect()
    };
    let _ = ev.cost(&start);
    // Errors below come from an interrupt (the evaluator refuses to go on);
    // the evaluator has tracked the best design regardless.
    match settings.solver {
        SolverName::ParticleSwarm => {
            let pso = ParticleSwarm::new((lo.clone(), hi.clone()), settings.population)
                .with_rng_generator(Xoshiro256PlusPlus::seed_from_u64(rng.random()));
            let _ = Executor::new(BoundedProblem(ev), pso)
                .configure(|s| s.max_iters(settings.iterations))
                .run();
        }
        SolverName::NelderMead => {
            let z0 = space.to_unbounded(&start);
            let _ = nelder_mead(ev, &z0, 0.5, settings.tolerance, settings.iterations);
        }
        SolverName::SimulatedAnnealing => {
            let up = UnboundedProblem {
                eval: ev,
                rng: RefCell::new(Xoshiro256PlusPlus::seed_from_u64(rng.random())),
                smooth: (0.0, 0.0),
            };
            if let Ok(sa) = SimulatedAnnealing::new_with_rng(
                settings.temperature,
                Xoshiro256PlusPlus::seed_from_u64(rng.random()),
            ) {
                let sa = sa.with_stall_best(settings.iterations / 4 + 1);
                let _ = Executor::new(up, sa)
                    .configure(|s| {
                        s.param(space.to_unbounded(&start))
                            .max_iters(settings.iterations)
                    })
                    .run();
            }
        }
        SolverName::Lbfgs => {
            // Penalty continuation on the smooth surrogate.
            let mut z = space.to_unbounded(&start);
            for (beta, pen) in [(50.0, 1e2), (200.0, 1e4), (1000.0, 1e6)] {
                if ev.interrupted() {
                    break;
                }
                let up = UnboundedProblem {
                    eval: ev,
                    rng: RefCell::new(Xoshiro256PlusPlus::seed_from_u64(0)),
                    smooth: (beta, pen),
                };
                let sp = SmoothProblem(&up);
                let ls = MoreThuenteLineSearch::new();
                let Ok(solver) = LBFGS::new(ls, 7).with_tolerance_grad(settings.tolerance) else {
                    break;
                };
                let res = Executor::new(sp, solver)
                    .configure(|s| s.param(z.clone()).max_iters(settings.iterations))
                    .run();
                match res {
                    Ok(r) => {
                        if let Some(p) = r.state().get_best_param() {
                            z = p.clone();
                        }
                    }
                    Err(_) => break,
                }
            }
        }
    }
    if settings.polish {
        polish(ev);
    }
    let best = ev.best().expect("at least one evaluation");
    StartResult {
        start: i,
        seed,
        evaluations: ev.evaluations(),
        x: best.x,
        assessment: best.assessment,
        history: ev.history(),
    }
}

/// argmin's Nelder-Mead in the unbounded coordinates from `z0`, with an
/// initial simplex of edge `size`; always with an iteration limit (it never
/// stops on an infinite cost without one).
fn nelder_mead(ev: &Evaluator, z0: &[f64], size: f64, tol: f64, iters: u64) -> Result<(), ()> {
    let mut simplex = vec![z0.to_vec()];
    for i in 0..z0.len() {
        let mut v = z0.to_vec();
        // Step away from the saturated ends of the sine map.
        v[i] += if v[i] > 0.0 { -size } else { size };
        simplex.push(v);
    }
    let up = UnboundedProblem {
        eval: ev,
        rng: RefCell::new(Xoshiro256PlusPlus::seed_from_u64(0)),
        smooth: (0.0, 0.0),
    };
    let nm = NelderMead::new(simplex)
        .with_sd_tolerance(tol)
        .map_err(|_| ())?;
    Executor::new(up, nm)
        .configure(|s| s.max_iters(iters))
        .run()
        .map(|_| ())
        .map_err(|_| ())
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
pub fn polish(ev: &Evaluator) {
    let space = &ev.model.space;
    let widths = space.widths();
    let dim = space.dim();
    let mut lambda = [0.0; CONSTRAINT_KINDS];
    let mut rho = 10.0;
    let mut x = ev.best().expect("evaluated").x;
    let mut size = 0.1;
    let mut prev_violation = f64::INFINITY;
    for _outer in 0..12 {
        if ev.interrupted() {
            return;
        }
        let z0 = space.to_unbounded(&x);
        let lp = LagrangianProblem {
            eval: ev,
            lambda,
            rho,
        };
        let mut simplex = vec![z0.clone()];
        for i in 0..dim {
            let mut v = z0.clone();
            v[i] += if v[i] > 0.0 { -size } else { size };
            simplex.push(v);
        }
        let Ok(nm) = NelderMead::new(simplex).with_sd_tolerance(1e-15) else {
            return;
        };
        let Ok(res) = Executor::new(lp, nm)
            .configure(|s| s.max_iters(200 * dim as u64 + 200))
            .run()
        else {
            return;
        };
        let Some(zb) = res.state().get_best_param() else {
            return;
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
}

/// Bisection on the segment from the best feasible design to `x` for the
/// feasible point nearest `x` (tracked, so it becomes the best if it is).
fn restore(ev: &Evaluator, x: &[f64]) {
    let Some(best) = ev.best() else { return };
    if !best.assessment.feasible() || ev.assess(x).feasible() {
        let _ = ev.cost(x);
        return;
    }
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    let mut p = x.to_vec();
    for _ in 0..60 {
        let t = 0.5 * (lo + hi);
        for ((pi, bi), xi) in p.iter_mut().zip(&best.x).zip(x) {
            *pi = bi + t * (xi - bi);
        }
        match ev.cost(&p) {
            Ok(_) if ev.assess(&p).feasible() => lo = t,
            Ok(_) => hi = t,
            Err(_) => return,
        }
    }
}

/// Compass (coordinate pattern) search from the best point: steps of
/// `step * width` along every coordinate, doubling on success and halving on
/// failure down to `1e-13 * width`.
fn compass(ev: &Evaluator, widths: &[f64], step: f64) {
    let space = &ev.model.space;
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

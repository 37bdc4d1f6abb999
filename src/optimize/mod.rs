//! Optimisation jobs (`isocaster optimize`): argmin solvers over the free
//! design parameters, multi-start in parallel with rayon, constraints by
//! feasibility rules, and a local polish onto the active constraints.
//!
//! - [`space`]: free parameters, bounds, bounded parameterisation.
//! - [`problem`]: the cost argmin sees; the per-start evaluator.
//! - [`solvers`]: one start: swarm / simplex / annealing / L-BFGS (a file
//!   each), then polish.
//! - [`progress`]: the argmin observer that publishes a start's progress.
//! - [`result`]: the result file and the convergence history.
//! - [`active`]: the active set of the optimum and its sensitivities.
//! - [`undecided`]: the variables an optimum that is not a point leaves open.
//! - [`tie_break`]: the second objective that decides among them.
//!
//! A job is reproducible: the same problem and seed give the same result,
//! bit for bit, whatever the number of threads (every start is sequential
//! and seeded from the job seed; the best is chosen in start order).

pub mod active;
pub mod bounded;
pub mod choice;
pub mod problem;
pub mod progress;
pub mod result;
pub mod solvers;
pub mod space;
pub mod tie_break;
pub mod undecided;

use std::path::Path;
use std::sync::atomic::Ordering;
use std::time::Instant;

use rayon::prelude::*;

use crate::design::Design;
use crate::error::InputError;
use crate::evaluate::{Goal, SecondObjective};
pub use crate::spec::RunStatus;
use crate::spec::{DesignFile, SolverName};
use problem::{Evaluator, JobMonitor};
use solvers::StartResult;
use space::SearchSpace;

/// Default number of independent starts.
pub const DEFAULT_RESTARTS: usize = 4;
/// Swarm iterations without improvement before a start's swarm stops (`solver.patience`).
pub const DEFAULT_PATIENCE: u64 = 30;
/// Stability margin enforced when the placement is free and the problem
/// gives no `constraints.stability_margin_min`.
pub const DEFAULT_PLACEMENT_MARGIN: f64 = 0.1;

/// Solver settings with every default filled in.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    pub solver: SolverName,
    pub seed: u64,
    pub restarts: usize,
    pub iterations: u64,
    pub population: usize,
    /// Swarm iterations without improvement before it stops (0: never).
    pub patience: u64,
    pub tolerance: f64,
    pub temperature: f64,
    pub polish: bool,
}

/// Command-line overrides of the problem's `solver` block.
#[derive(Clone, Debug, Default)]
pub struct Overrides {
    pub seed: Option<u64>,
    pub solver: Option<SolverName>,
}

/// A validated job: the design whose free parameters it searches, the
/// search space, what it asks of a design beyond the design (a Pareto
/// front's), and the solver settings.
#[derive(Clone, Debug)]
pub struct Job {
    /// The problem's design; every candidate is it with the free parameters
    /// written in.
    pub design: Design,
    pub space: SearchSpace,
    pub goal: Goal,
    pub settings: Settings,
    /// `x` of the problem's own design (clamped into the bounds).
    pub x0: Vec<f64>,
    /// What the job changed about the problem (clamped values, defaults).
    pub notes: Vec<String>,
    /// `objective.tie_break` and its tolerance: the objective that decides
    /// among the designs tying with the optimum ([`tie_break`]).
    pub tie_break: Option<(SecondObjective, f64)>,
}

impl Job {
    /// Validates a problem file into a job.
    pub fn prepare(pf: &DesignFile, file: &Path, ov: &Overrides) -> Result<Job, InputError> {
        let mut design = pf.validate_problem(file)?;
        let vars = pf.variables.clone().unwrap_or_default();
        let space = SearchSpace::new(&vars, design.wheel_count());
        let s = pf.solver.clone().unwrap_or_default();
        let solver = ov.solver.unwrap_or(s.name);
        let dim = space.dim();
        let settings = Settings {
            solver,
            seed: ov.seed.unwrap_or(s.seed),
            restarts: s.restarts.unwrap_or(DEFAULT_RESTARTS),
            iterations: s.iterations.unwrap_or(match solver {
                SolverName::ParticleSwarm => 150,
                SolverName::NelderMead => 3000,
                SolverName::SimulatedAnnealing => 20_000,
                SolverName::Lbfgs => 100,
            }),
            population: s.population.unwrap_or((10 * dim).clamp(20, 60)),
            patience: s.patience.unwrap_or(DEFAULT_PATIENCE),
            tolerance: s.tolerance.unwrap_or(match solver {
                SolverName::Lbfgs => 1e-10,
                _ => 1e-12,
            }),
            temperature: s.temperature.unwrap_or(0.05),
            polish: s.polish.unwrap_or(true),
        };
        if solver == SolverName::Lbfgs && design.objective.metric.is_acceleration() {
            // Its smooth surrogate is built on the condition numbers.
            return Err(InputError::new(
                file,
                "solver.name",
                format!(
                    "lbfgs optimises the condition number's smooth surrogate and does not support the `{}` metric: use particle-swarm, nelder-mead or simulated-annealing",
                    design.objective.metric.as_str()
                ),
            ));
        }
        let mut notes = Vec::new();
        if vars.placement && design.margin_min.is_none() {
            design.margin_min = Some(DEFAULT_PLACEMENT_MARGIN);
            notes.push(format!(
                "placement is free: stability margin of at least {DEFAULT_PLACEMENT_MARGIN} enforced (constraints.stability_margin_min)"
            ));
        }
        let (x0, clamped) = space.encode(&design.caster, &design.betas, design.sizing.as_ref());
        for (name, was, now) in clamped {
            notes.push(format!(
                "design.{name} = {} lies outside its bounds: start clamped to {}",
                crate::error::compact(was),
                crate::error::compact(now)
            ));
        }
        // Validated with the file: a known name, not the metric.
        let tie_break = pf
            .objective
            .tie_break
            .as_deref()
            .and_then(SecondObjective::from_name)
            .map(|c| {
                (
                    c,
                    pf.objective
                        .tie_tolerance
                        .unwrap_or(crate::spec::DEFAULT_TIE_TOLERANCE),
                )
            });
        Ok(Job {
            design,
            space,
            goal: Goal::default(),
            settings,
            x0,
            notes,
            tie_break,
        })
    }

    /// The job that minimises `c` in place of the problem's objective
    /// (its weights and samples kept), asking the same of a design
    /// otherwise.
    #[must_use]
    pub fn minimising(&self, c: SecondObjective) -> Job {
        let mut job = self.clone();
        match c {
            SecondObjective::Metric(m) => {
                job.design.objective.metric = m;
                job.goal.minimise_motor_torque = false;
            }
            SecondObjective::MotorTorque => job.goal.minimise_motor_torque = true,
        }
        job
    }

    /// The design that `x` describes.
    #[must_use]
    pub fn design_at(&self, x: &[f64]) -> Design {
        let mut d = self.design.clone();
        self.space.decode(x, &mut d.caster, &mut d.betas);
        if let Some(s) = &mut d.sizing {
            self.space.single_stages(s);
            self.space.decode_ratios(x, s);
        }
        d
    }
}

/// The outcome of a job.
#[derive(Clone, Debug)]
pub struct JobResult {
    /// Index into `starts` of the best start.
    pub best: usize,
    /// The starts that ran, in start order (all of them unless interrupted).
    pub starts: Vec<StartResult>,
    /// The starts the job was asked for (`solver.restarts`).
    pub planned_starts: usize,
    pub evaluations: u64,
    pub wall_time_s: f64,
    pub interrupted: bool,
    /// How far the job got: every start to its end, or not.
    pub status: RunStatus,
    pub threads: usize,
}

impl JobResult {
    /// The best start.
    #[must_use]
    pub fn best(&self) -> &StartResult {
        &self.starts[self.best]
    }

    /// Whether the best design is feasible.
    #[must_use]
    pub fn feasible(&self) -> bool {
        self.best().assessment.feasible()
    }
}

/// Runs every start of `job` in parallel on the current rayon pool.
/// `shared` carries progress counters out and the interrupt flag in.
pub fn run(job: &Job, shared: &JobMonitor) -> JobResult {
    run_continuing(job, shared, Vec::new())
}

/// [`run`] of `job` whose first `done.len()` starts are `done` (the same
/// starts of a job that differs at most in `solver.restarts`, finished):
/// only the other starts run. A start depends only on the job's settings,
/// its index and seed, so the result is [`run`]'s.
pub fn run_continuing(job: &Job, shared: &JobMonitor, done: Vec<StartResult>) -> JobResult {
    let t0 = Instant::now();
    let first = done.len().min(job.settings.restarts);
    let ran: Vec<Option<StartResult>> = (first..job.settings.restarts)
        .into_par_iter()
        .map(|i| {
            let ev = Evaluator::new(job, shared);
            let r = solvers::run_start(&ev, &job.settings, i, &job.x0);
            shared.starts_done.fetch_add(1, Ordering::Relaxed);
            r
        })
        .collect();
    let mut starts: Vec<StartResult> = done.into_iter().take(first).collect();
    starts.extend(ran.into_iter().flatten());
    assemble(job, shared, starts, job.settings.restarts, t0)
}

/// `job` solved locally from `from` (warm starts, issue 23): start `i` is
/// the polish ([`solvers::polish`]) from `from[i]`'s design and duals,
/// with no global search, all in parallel. A Pareto front seeds each point from its
/// solved neighbours this way ([`crate::pareto::trace`]); the result is the
/// best local optimum reached, not a global search's, so the caller says
/// which designs seeded it.
pub fn run_warm(job: &Job, shared: &JobMonitor, from: &[solvers::WarmStart]) -> JobResult {
    let t0 = Instant::now();
    let ran: Vec<Option<StartResult>> = from
        .par_iter()
        .enumerate()
        .map(|(i, w)| {
            let ev = Evaluator::new(job, shared);
            let r = solvers::run_warm_start(&ev, &job.settings, i, w);
            shared.starts_done.fetch_add(1, Ordering::Relaxed);
            r
        })
        .collect();
    let starts = ran.into_iter().flatten().collect();
    assemble(job, shared, starts, from.len(), t0)
}

/// The job's result from the starts that ran, of `planned` (the best by
/// [`choose_best`]). Only the starts that ran count; interrupted before any
/// did, the job's answer is the problem's own design, evaluated (past the
/// interrupt).
fn assemble(
    job: &Job,
    shared: &JobMonitor,
    mut starts: Vec<StartResult>,
    planned: usize,
    t0: Instant,
) -> JobResult {
    let status = if starts.is_empty() {
        RunStatus::NotRun
    } else if starts.len() < planned || starts.iter().any(|s| s.cut_short) {
        RunStatus::Interrupted
    } else {
        RunStatus::Finished
    };
    if starts.is_empty() {
        let ev = Evaluator::new(job, shared);
        ev.mark_cut_short();
        ev.cost_unchecked(&job.x0);
        starts.push(solvers::finish_start(
            &ev,
            0,
            solvers::start_seed(job.settings.seed, 0),
        ));
    }
    let best = choose_best(&starts);
    JobResult {
        best,
        planned_starts: planned,
        evaluations: starts.iter().map(|s| s.evaluations).sum(),
        starts,
        wall_time_s: t0.elapsed().as_secs_f64(),
        interrupted: shared.interrupted() || status != RunStatus::Finished,
        status,
        threads: rayon::current_num_threads(),
    }
}

/// The best start by [`crate::constraint::feasible_first`]; ties go to the
/// earlier start.
pub(crate) fn choose_best(starts: &[StartResult]) -> usize {
    let mut best = 0;
    for (i, s) in starts.iter().enumerate() {
        let worse = crate::constraint::feasible_first(
            s.assessment.rank_key(),
            starts[best].assessment.rank_key(),
        );
        if worse == std::cmp::Ordering::Less {
            best = i;
        }
    }
    best
}

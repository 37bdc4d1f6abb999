//! Pareto fronts of two objectives by the epsilon-constraint method (SPEC 9).
//!
//! The two single-objective optima fix the ends of the front: `A*` (the
//! optimum of `A`, where `B` is largest, `B_hi`) and `B*` (the optimum of
//! `B`, where `B` is smallest, `B_lo`). Between them, for `j = 1 .. N-2`,
//! the point `j` minimises `A` subject to `B <= epsilon_j`, `epsilon_j =
//! B_hi + (B_lo - B_hi) j / (N - 1)`, with the full constrained solver: the
//! bound is the constraint `pareto_epsilon` (`g = B / epsilon - 1`) of the
//! same machinery, so the polish lands on it. `N` counts the ends. Every
//! job runs with the problem's seed, so the front is deterministic for a
//! seed and independent of the thread count.

use crate::objective::ObjectiveConfig;
use crate::optimize::problem::{Epsilon, Evaluator, JobMonitor, SecondObjective};
use crate::optimize::solvers::{Duals, WarmStart};
use crate::optimize::{Job, JobResult};

/// One objective of a front (SPEC 9): a metric, or `motor_torque`.
pub type Criterion = SecondObjective;

/// Default number of points of a front, the ends included.
pub const DEFAULT_POINTS: usize = 11;

/// The criterion named `name` ([`SecondObjective::from_name`]).
#[must_use]
pub fn criterion(name: &str) -> Option<Criterion> {
    SecondObjective::from_name(name)
}

/// The name of a criterion as [`criterion`] reads it.
#[must_use]
pub fn criterion_name(c: Criterion) -> &'static str {
    c.as_str()
}

/// The unit of criterion `c`'s values ([`SecondObjective::unit`]).
#[must_use]
pub fn criterion_unit(c: Criterion) -> &'static str {
    c.unit()
}

/// `A,B`, two objective names, parsed; `Err` says what is wrong.
pub fn parse_objectives(s: &str) -> Result<(Criterion, Criterion), String> {
    const KNOWN: &str = SecondObjective::NAMES;
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != 2 {
        return Err(format!("expected two names A,B (got `{s}`)"));
    }
    let mut out = Vec::new();
    for p in &parts {
        out.push(
            criterion(p)
                .ok_or_else(|| format!("unknown objective `{p}` (expected one of {KNOWN})"))?,
        );
    }
    if out[0] == out[1] {
        return Err(format!("A and B must differ (got `{s}`)"));
    }
    Ok((out[0], out[1]))
}

/// The job that minimises `a`, with `B <= epsilon` when `epsilon` is given
/// ([`Job::minimising`]).
#[must_use]
pub fn job_for(base: &Job, a: Criterion, epsilon: Option<Epsilon>) -> Job {
    let mut job = base.minimising(a);
    job.goal.epsilon = epsilon;
    job
}

/// The value of criterion `c` at `x` of `job`'s space (objective weights of
/// the problem).
#[must_use]
pub fn value_at(base: &Job, c: Criterion, x: &[f64]) -> f64 {
    let job = job_for(base, c, None);
    let shared = JobMonitor::new();
    let ev = Evaluator::new(&job, &shared);
    ev.assess(x).objective
}

/// Whether the metrics of criterion `c` can be computed for `job` (the
/// acceleration metrics and `motor_torque` need both motor ratings).
#[must_use]
pub fn available(job: &Job, c: Criterion) -> bool {
    !c.needs_ratings()
        || job
            .design
            .sizing
            .as_ref()
            .and_then(crate::capability::Transmission::from_sizing)
            .is_some()
}

/// One point of a front.
#[derive(Clone, Debug)]
pub struct Point {
    /// `epsilon` of an interior point; `None` at the ends.
    pub epsilon: Option<f64>,
    /// The job that found it (its result file is written from it).
    pub job: Job,
    pub result: JobResult,
    /// `x` of the best design.
    pub x: Vec<f64>,
    /// Values of `A` and `B`.
    pub a: f64,
    pub b: f64,
    /// Feasible under the problem's constraints and its epsilon.
    pub feasible: bool,
    /// Dominated by another point of the front (then dropped).
    pub dominated: bool,
}

/// Largest number of points of a front (`pareto --points`).
pub const MAX_POINTS: usize = 1000;

/// The file of point `i` (0-based): `point-NNN.json`, with as many digits
/// as the largest index [`MAX_POINTS`] allows, so the names sort.
#[must_use]
pub fn point_file(i: usize) -> String {
    format!("{}.json", point_name(i))
}

/// `point-NNN` (see [`point_file`]).
#[must_use]
pub fn point_name(i: usize) -> String {
    let width = (MAX_POINTS - 1).to_string().len();
    format!("point-{i:0width$}")
}

/// Whether `name` is a point file of some run (`point-<digits>.json`, of
/// any width: earlier versions wrote two digits).
#[must_use]
pub fn is_point_file(name: &str) -> bool {
    name.strip_prefix("point-")
        .and_then(|r| r.strip_suffix(".json"))
        .is_some_and(|d| !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()))
}

/// A traced front, in the order of increasing `epsilon` index (the `A`
/// optimum first, the `B` optimum last).
#[derive(Clone, Debug)]
pub struct Front {
    pub a: Criterion,
    pub b: Criterion,
    pub points: Vec<Point>,
    /// Whether the trace stopped early (Ctrl-C): the finished points stay.
    pub interrupted: bool,
}

impl Front {
    /// The non-dominated points.
    pub fn kept(&self) -> impl Iterator<Item = (usize, &Point)> {
        self.points.iter().enumerate().filter(|(_, p)| !p.dominated)
    }
}

/// `p` is dominated by `q`: no worse in both, better in one (relative
/// tolerance `1e-12` against round-off of equal values).
#[must_use]
pub fn dominates(q: (f64, f64), p: (f64, f64)) -> bool {
    let tol = |v: f64| 1e-12 * v.abs().max(1e-300);
    let le = |x: f64, y: f64| x <= y + tol(y);
    let lt = |x: f64, y: f64| x < y - tol(y);
    le(q.0, p.0) && le(q.1, p.1) && (lt(q.0, p.0) || lt(q.1, p.1))
}

/// Marks the dominated points (infeasible points are dominated by any
/// feasible one).
pub fn mark_dominated(points: &mut [Point]) {
    let vals: Vec<(f64, f64, bool)> = points.iter().map(|p| (p.a, p.b, p.feasible)).collect();
    for (i, p) in points.iter_mut().enumerate() {
        p.dominated = vals.iter().enumerate().any(|(j, q)| {
            j != i
                && ((q.2 && !vals[i].2)
                    || (q.2 == vals[i].2 && dominates((q.0, q.1), (vals[i].0, vals[i].1))))
        });
    }
}

/// How the interior points of a front are solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Solving {
    /// Each by the local polish alone from its neighbour's design
    /// ([`crate::optimize::run_warm`]), in two chains that run at once:
    /// from `A*` towards the middle, each point from the one before it and
    /// its multipliers, and from `B*` towards the middle, each point from
    /// the one after it (whose design satisfies the tighter epsilon, so
    /// the chain starts feasible). The default; measured on the benchmark
    /// front, every point equals its independent job's to 3e-11.
    Warm,
    /// Each by the problem's full multi-start job, independently of the
    /// others (`pareto --independent`): the check of a warm front.
    Independent,
}

/// Solves `job` as [`trace`] asks: by its full multi-start job when `from`
/// is empty, else locally from the warm starts `from` (the caller owns the
/// thread pool).
#[must_use]
pub fn solve(job: &Job, shared: &JobMonitor, from: &[WarmStart]) -> JobResult {
    if from.is_empty() {
        crate::optimize::run(job, shared)
    } else {
        crate::optimize::run_warm(job, shared, from)
    }
}

/// Traces the front of `a` against `b` with `n >= 2` points, the ends
/// included. `run(job, from)` runs one job as [`solve`] does (the caller
/// owns threads, progress and the interrupt: it returns `None` once
/// interrupted, and the finished points are kept): the ends by the full
/// job, the interior points as `solving` says (the two chains of
/// [`Solving::Warm`] call `run` from two threads at once). `done(j)` is
/// called after point `j`.
pub fn trace(
    base: &Job,
    a: Criterion,
    b: Criterion,
    n: usize,
    solving: Solving,
    run: impl Fn(&Job, &[WarmStart]) -> Option<JobResult> + Sync,
    done: impl Fn(usize) + Sync,
) -> Front {
    let n = n.max(2);
    let point = |job: Job, epsilon: Option<f64>, from: &[WarmStart]| -> Option<Point> {
        let res = run(&job, from).filter(|r| !r.interrupted)?;
        let x = res.best().x.clone();
        Some(Point {
            epsilon,
            a: value_at(base, a, &x),
            b: value_at(base, b, &x),
            feasible: res.feasible(),
            job,
            result: res,
            x,
            dominated: false,
        })
    };
    let finish = |mut points: Vec<Point>, interrupted: bool| {
        mark_dominated(&mut points);
        Front {
            a,
            b,
            points,
            interrupted,
        }
    };
    // The ends first: A* and B*.
    let Some(end_a) = point(job_for(base, a, None), None, &[]) else {
        return finish(Vec::new(), true);
    };
    done(0);
    let Some(end_b) = point(job_for(base, b, None), None, &[]) else {
        return finish(vec![end_a], true);
    };
    done(n - 1);
    let (b_hi, b_lo) = (end_a.b, end_b.b);
    let epsilon_job = |j: usize| {
        let eps = b_hi + (b_lo - b_hi) * j as f64 / (n - 1) as f64;
        let job = job_for(
            base,
            a,
            Some(Epsilon {
                objective: b,
                epsilon: eps,
            }),
        );
        (job, eps)
    };
    // One chain of warm-started points `js`, each from the point before it
    // in the chain (`first`, point `first_index`, for the first): the
    // points it finished, and whether it was interrupted.
    let chain = |js: Vec<usize>, first: &Point, first_index: usize| -> (Vec<Point>, bool) {
        let mut out: Vec<Point> = Vec::new();
        let mut from_index = first_index;
        for j in js {
            let (mut job, eps) = epsilon_job(j);
            let prev = out.last().unwrap_or(first);
            let mut warm = WarmStart::from_start(prev.result.best());
            if first_index == n - 1 {
                // B's chain polishes from zero multipliers: the end B's
                // belong to the other objective, and measured on the
                // benchmark front (`benches/job.rs pareto_060`) a
                // neighbour's, carried into a design that satisfies the
                // tighter bound, stalled the polish up to 2.5e-5 above the
                // point's optimum.
                warm.duals = Duals::default();
            }
            job.notes.push(format!(
                "solved locally from the design of {} (epsilon's neighbour), not by a global search: `pareto --independent` solves every point from scratch",
                point_name(from_index)
            ));
            match point(job, Some(eps), std::slice::from_ref(&warm)) {
                Some(p) => {
                    done(j);
                    out.push(p);
                    from_index = j;
                }
                None => return (out, true),
            }
        }
        (out, false)
    };
    let (interior, interrupted) = match solving {
        Solving::Independent => {
            let mut out = Vec::new();
            let mut interrupted = false;
            for j in 1..n - 1 {
                let (job, eps) = epsilon_job(j);
                match point(job, Some(eps), &[]) {
                    Some(p) => {
                        done(j);
                        out.push(p);
                    }
                    None => {
                        interrupted = true;
                        break;
                    }
                }
            }
            (out, interrupted)
        }
        Solving::Warm => {
            // A's chain takes the first half (the larger when odd).
            let mid = (n - 1) / 2 + 1;
            let ((from_a, stop_a), (mut from_b, stop_b)) = rayon::join(
                || chain((1..mid).collect(), &end_a, 0),
                || chain((mid..n - 1).rev().collect(), &end_b, n - 1),
            );
            from_b.reverse();
            let mut out = from_a;
            out.extend(from_b);
            (out, stop_a || stop_b)
        }
    };
    let mut points = Vec::with_capacity(n);
    points.push(end_a);
    points.extend(interior);
    points.push(end_b);
    if solving == Solving::Warm && !interrupted {
        // The repair pass: a point's design satisfies every looser bound,
        // so the optimum of `A` cannot fall as epsilon tightens. A warm
        // point above its tighter neighbour is a local optimum of a chain;
        // it is polished again from that neighbour's design, from the
        // tightest end up, so that a repair carries on to the next point.
        for j in (1..n - 1).rev() {
            let (here, tighter) = (&points[j], &points[j + 1]);
            if !tighter.feasible || (tighter.a >= here.a * (1.0 - 1e-12) && here.feasible) {
                continue;
            }
            let mut warm = WarmStart::from_start(tighter.result.best());
            if j + 1 == n - 1 {
                warm.duals = Duals::default();
            }
            let (mut job, eps) = epsilon_job(j);
            job.notes.push(format!(
                "solved locally from the design of {} (the tighter neighbour), whose {} was lower than that of this point's first local solve ({}): not by a global search, `pareto --independent` solves every point from scratch",
                point_name(j + 1),
                criterion_name(a),
                crate::error::compact(here.a)
            ));
            match point(job, Some(eps), std::slice::from_ref(&warm)) {
                Some(p) if p.feasible && (p.a < here.a || !here.feasible) => points[j] = p,
                Some(_) => {}
                None => return finish(points, true),
            }
        }
    }
    finish(points, interrupted)
}

/// The objective settings of criterion `c` under `cfg` (the weights stay).
#[must_use]
pub fn config_of(cfg: &ObjectiveConfig, c: Criterion) -> ObjectiveConfig {
    match c {
        SecondObjective::Metric(m) => ObjectiveConfig { metric: m, ..*cfg },
        SecondObjective::MotorTorque => *cfg,
    }
}

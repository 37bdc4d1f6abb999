//! Optima that are not points: the variables a job's optimum does not
//! decide.
//!
//! A flat variable ([`super::active::flat_variables`]) is one the
//! objective ignores. A variable can matter and still be undecided: when
//! the optimum is a curve or a surface of designs (the physical model
//! reaches `kappa = 1` along a curve of `(b, r)`, each wheel's rolling and
//! lateral inertia balanced), the optimiser's point on it is an accident
//! of its start, and so is each variable there. This module finds such
//! variables by their *profile* (as in profile likelihood): variable `i`
//! is fixed at a value `v` and the other variables re-optimised
//! (the constrained polish, warm from the optimum); `i` is undecided at
//! `v` when that reaches the optimum's objective again (within
//! [`UNDECIDED_TOL`], relative) with a feasible design. The probes go
//! [`PROBE`] of the range to each side, then double until the objective
//! rises or the bound is reached, and the edge is found by bisection
//! ([`EDGE_STEPS`]), each step warm from the last undecided design. A
//! decided variable costs two local solves; the placement angles are not
//! probed (they move together, and the isotropic placements are seeded by
//! every start).

use rayon::prelude::*;

use super::active::{ACTIVE_TOL, BOUND_TOL, Flat};
use super::problem::{Assessment, Evaluator, JobMonitor, SecondObjective};
use super::solvers::{Duals, WarmStart};
use super::{Job, run_warm};
use crate::constraint::ConstraintKind;

/// Relative rise of the objective below which a profile counts as the
/// optimum: above the local solver's spread at a kink (a few 1e-15 at
/// `kappa = 1`, measured), far below any effect a design decision rests on.
pub const UNDECIDED_TOL: f64 = 1e-9;

/// The first probe's distance from the optimum, as a fraction of the
/// variable's range.
pub const PROBE: f64 = 0.05;

/// Bisection steps that place each edge of an undecided range (to
/// `2^-5` of the last step).
pub const EDGE_STEPS: usize = 5;

/// A variable the optimum does not decide.
#[derive(Clone, Debug, PartialEq)]
pub struct Undecided {
    /// Its coordinate in `x`.
    pub index: usize,
    /// The values found to reach the optimum; the optimiser's value is
    /// inside.
    pub range: [f64; 2],
    /// The designs (whole search vectors) at the two ends of `range`: how
    /// the other variables follow it.
    pub ends: [Vec<f64>; 2],
    /// What ends the range on each side.
    pub limits: [Limit; 2],
}

/// What ends an undecided range on one side.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    /// The variable's bound.
    Bound,
    /// A constraint: just beyond, the best design with the variable there
    /// violates it, or is held on it at a higher objective.
    Constraint(ConstraintKind),
    /// Beyond it the objective rises, no constraint active.
    Objective,
}

impl Limit {
    /// In words, after the value it limits: `its bound`, `drive_speed
    /// beyond`, `the objective rising beyond`.
    fn text(self) -> String {
        match self {
            Limit::Bound => "its bound".into(),
            Limit::Constraint(k) => format!("{} beyond", k.name()),
            Limit::Objective => "the objective rising beyond".into(),
        }
    }
}

impl Undecided {
    /// The other variables that move along the range (by more than 1e-3
    /// of their range between its ends), with their values at the ends.
    #[must_use]
    pub fn followers(&self, job: &Job) -> Vec<(usize, [f64; 2])> {
        let (lo, hi) = job.space.bounds();
        (0..self.ends[0].len())
            .filter(|&j| j != self.index)
            .filter(|&j| (self.ends[1][j] - self.ends[0][j]).abs() > 1e-3 * (hi[j] - lo[j]))
            .map(|j| (j, [self.ends[0][j], self.ends[1][j]]))
            .collect()
    }

    /// In words: `b from 0.01844 m (drive_speed beyond) to 0.03222 m
    /// (steer_peak_torque beyond), with r from 0.0461 m to 0.0692 m`.
    #[must_use]
    pub fn describe(&self, job: &Job) -> String {
        let names = job.space.names();
        let value = |j: usize, v: f64| {
            crate::format::with_unit(
                crate::format::table(v, 4),
                super::active::variable_unit(&names[j]),
            )
        };
        let unit = super::active::variable_unit(&names[self.index]);
        let end = |k: usize| {
            format!(
                "{} ({})",
                crate::format::with_unit(crate::format::table(self.range[k], 4), unit),
                self.limits[k].text()
            )
        };
        let mut s = format!("{} from {} to {}", names[self.index], end(0), end(1));
        let followers = self.followers(job);
        if followers.is_empty() {
            s.push_str(", the others staying");
        } else {
            let parts: Vec<String> = followers
                .iter()
                .map(|&(j, [a, b])| format!("{} from {} to {}", names[j], value(j, a), value(j, b)))
                .collect();
            s.push_str(&format!(", with {}", parts.join(" and ")));
        }
        s
    }
}

/// The job with coordinate `i` fixed at `v` and the coordinates `held`
/// at their values in `from` (a whole search vector, which also gives the
/// others' start), the start of its search, and the coordinates of the
/// whole vector it searches, in its order; `None` when `i` cannot be fixed
/// alone (a placement angle; a held angle stays free).
fn fixed(
    job: &Job,
    i: usize,
    v: f64,
    held: &[usize],
    from: &[f64],
) -> Option<(Job, Vec<f64>, Vec<usize>)> {
    job.space.without(i)?;
    let mut x = from.to_vec();
    x[i] = v;
    let mut sub = job.clone();
    sub.design = job.design_at(&x);
    let mut gone: Vec<usize> = held.iter().copied().filter(|&j| j != i).collect();
    gone.push(i);
    gone.sort_unstable();
    let mut free: Vec<usize> = (0..x.len()).collect();
    for &j in gone.iter().rev() {
        if let Some(space) = sub.space.without(j) {
            sub.space = space;
            x.remove(j);
            free.remove(j);
        }
    }
    sub.notes.clear();
    sub.x0.clone_from(&x);
    Some((sub, x, free))
}

/// One point of a profile ([`profile`]).
struct Profiled {
    assessment: Assessment,
    /// The whole search vector.
    x: Vec<f64>,
    /// The tightest constraint and its `g`.
    tightest: Option<(ConstraintKind, f64)>,
}

/// The best design with coordinate `i` at `v`, warm from `from`: its
/// assessment, whole search vector and its tightest constraint with its
/// `g`; `None` when interrupted (or `i` cannot be fixed).
fn profile(
    job: &Job,
    i: usize,
    v: f64,
    held: &[usize],
    from: &[f64],
    shared: &JobMonitor,
) -> Option<Profiled> {
    let (sub, start, free) = fixed(job, i, v, held, from)?;
    let (a, y) = if sub.space.dim() == 0 {
        // Nothing else is free: the profile is the design itself.
        let ev = Evaluator::new(&sub, shared);
        (ev.assess(&start), start)
    } else {
        let res = run_warm(
            &sub,
            shared,
            &[WarmStart {
                x: start,
                duals: Duals::default(),
            }],
        );
        if res.interrupted {
            return None;
        }
        let best = res.best();
        (best.assessment, best.x.clone())
    };
    if shared.interrupted() {
        return None;
    }
    let (_, c) = Evaluator::new(&sub, shared).assess_full(&y);
    let tightest = c
        .iter()
        .filter(|(_, g)| !g.is_nan())
        .max_by(|p, q| p.1.total_cmp(&q.1));
    // Back to the whole search vector: the sub-job's coordinates where
    // they belong, the fixed ones from `from` (and `v`).
    let mut x = from.to_vec();
    x[i] = v;
    for (&j, yj) in free.iter().zip(y) {
        x[j] = yj;
    }
    Some(Profiled {
        assessment: a,
        x,
        tightest,
    })
}

/// The variables of `job` that its optimum `x` does not decide (see the
/// module docs), in `x` order; the `flat` ones are left out (they are
/// reported as flat). Empty when `x` is infeasible or its objective not
/// finite, or when the job is interrupted (`shared`) before the probes
/// end. Each variable's probes run in parallel on the current rayon pool;
/// the answer does not depend on the number of threads.
#[must_use]
pub fn undecided(job: &Job, x: &[f64], flat: &[Flat], shared: &JobMonitor) -> Vec<Undecided> {
    let a0 = Evaluator::new(job, shared).assess(x);
    let f0 = a0.objective;
    if !a0.feasible() || !f0.is_finite() {
        return Vec::new();
    }
    let (lo, hi) = job.space.bounds();
    let same = |a: &Assessment| a.feasible() && a.objective <= f0 + UNDECIDED_TOL * f0.abs();
    // The flat variables stay where they are: the objective does not
    // decide them, so re-optimised they would wander and seem to follow.
    let held: Vec<usize> = flat.iter().map(|f| f.index).collect();
    let found: Vec<Option<Option<Undecided>>> = (0..x.len())
        .into_par_iter()
        .map(|i| {
            if flat.iter().any(|f| f.index == i) || job.space.without(i).is_none() {
                return Some(None);
            }
            let w = hi[i] - lo[i];
            // Per side: the last undecided value and its design, and the
            // first value found decided with what decided it (`None`: the
            // bound was reached).
            type Side = ((f64, Vec<f64>), Option<(f64, Limit)>);
            let limit = |a: &Assessment, k: Option<(ConstraintKind, f64)>| match k {
                Some((k, g)) if !a.feasible() || g >= -ACTIVE_TOL => Limit::Constraint(k),
                _ => Limit::Objective,
            };
            let mut sides: Vec<Side> = Vec::with_capacity(2);
            for edge in [lo[i], hi[i]] {
                let room = (edge - x[i]).abs();
                let mut good = (x[i], x.to_vec());
                if room <= BOUND_TOL * w {
                    sides.push((good, None));
                    continue;
                }
                let dir = (edge - x[i]).signum();
                let mut step = PROBE * w;
                let bad = loop {
                    let v = x[i] + dir * step.min(room);
                    let p = profile(job, i, v, &held, &good.1, shared)?;
                    if !same(&p.assessment) {
                        break Some((v, limit(&p.assessment, p.tightest)));
                    }
                    good = (v, p.x);
                    if step >= room {
                        break None;
                    }
                    step *= 2.0;
                };
                sides.push((good, bad));
            }
            if sides.iter().all(|(g, _)| g.0 == x[i]) {
                // Decided on both sides at the first probe.
                return Some(None);
            }
            // Undecided: place each edge between its last undecided value
            // and its first decided one.
            let mut ends = Vec::with_capacity(2);
            for (mut good, bad) in sides {
                let mut why = Limit::Bound;
                if let Some((mut out, mut by)) = bad {
                    for _ in 0..EDGE_STEPS {
                        let v = 0.5 * (good.0 + out);
                        let p = profile(job, i, v, &held, &good.1, shared)?;
                        if same(&p.assessment) {
                            good = (v, p.x);
                        } else {
                            (out, by) = (v, limit(&p.assessment, p.tightest));
                        }
                    }
                    why = by;
                }
                ends.push((good, why));
            }
            let [((v0, x0), l0), ((v1, x1), l1)]: [((f64, Vec<f64>), Limit); 2] =
                ends.try_into().ok()?;
            Some(Some(Undecided {
                index: i,
                range: [v0, v1],
                ends: [x0, x1],
                limits: [l0, l1],
            }))
        })
        .collect();
    // A probe is `None` when the interrupt stopped it: then nothing (a
    // half-probed answer could be wrong); probes that all finished stand.
    if found.iter().any(Option::is_none) {
        return Vec::new();
    }
    found.into_iter().flatten().flatten().collect()
}

impl Undecided {
    /// Its `result.active` entry (kind `undecided`).
    #[must_use]
    pub fn entry(
        &self,
        job: &Job,
        x: &[f64],
        tie_break: Option<SecondObjective>,
    ) -> super::active::ActiveEntry {
        let name = job.space.names()[self.index].clone();
        let unit = super::active::variable_unit(&name);
        super::active::ActiveEntry {
            kind: "undecided".into(),
            value: x[self.index],
            bound: None,
            sensitivity: 0.0,
            unit: format!(
                "per {}",
                if unit.is_empty() {
                    "unit of ratio"
                } else {
                    unit
                }
            ),
            explanation: format!(
                "the optimum is not a point: {}, every design reaches the same objective (within {UNDECIDED_TOL:e}, the others re-optimised); the optimiser's {name} is one of them. {}",
                self.describe(job),
                remedy(&name, tie_break)
            ),
            name,
        }
    }
}

/// The result's notes on `undecided`: one per group of variables that
/// move together (a variable that follows one already noted is not noted
/// again).
#[must_use]
pub fn notes(
    undecided: &[Undecided],
    job: &Job,
    tie_break: Option<SecondObjective>,
) -> Vec<String> {
    let names = job.space.names();
    let mut noted: Vec<usize> = Vec::new();
    let mut out = Vec::new();
    for u in undecided {
        if noted.contains(&u.index) {
            continue;
        }
        let mut group = vec![u.index];
        group.extend(u.followers(job).into_iter().map(|(j, _)| j));
        noted.extend(&group);
        let who: Vec<&str> = group.iter().map(|&j| names[j].as_str()).collect();
        let name = &names[u.index];
        out.push(format!(
            "the optimum does not decide {}: {}, every design reaches the same objective. {}",
            who.join(" and "),
            u.describe(job),
            remedy(name, tie_break)
        ));
    }
    out
}

/// What to do about undecided variable `name`, knowing the job's
/// `objective.tie_break` (which then did not decide it).
fn remedy(name: &str, tie_break: Option<SecondObjective>) -> String {
    match tie_break {
        None => format!(
            "Fix {name}, or add what should decide it (a constraint, or a second objective: objective.tie_break)"
        ),
        Some(c) => format!(
            "objective.tie_break {} does not decide it either: fix {name}, or choose a tie-break that depends on it",
            c.as_str()
        ),
    }
}

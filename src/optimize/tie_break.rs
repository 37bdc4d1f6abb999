//! `objective.tie_break`: the second objective that decides among the
//! designs whose objective ties with the optimum.
//!
//! When the optimum is not a point ([`super::undecided`]), the
//! optimiser's design is one of many equally good ones. With
//! `objective.tie_break = B` the job goes on lexicographically: it
//! minimises `B` subject to the constraint `tie_break`,
//! `g = f / (f* (1 + tol)) - 1` (the problem's objective `f` within `tol`
//! of the optimum `f*`), besides every constraint of the problem. That
//! second stage is the constrained polish, warm from the design of every
//! start that reached the tie (each start ends somewhere on the set of
//! optima, so together they see more of it); the best of them by the
//! feasibility rules is the result. It is a local search along the set,
//! from the points the starts found.

use super::choice::{Plan, PlanResult};
use super::problem::{Epsilon, JobMonitor, SecondObjective};
use super::solvers::{Duals, WarmStart};
use super::{Job, JobResult, run_warm};

/// The second stage of a job with `objective.tie_break`.
#[derive(Clone, Debug)]
pub struct TieBreak {
    /// The objective that decided.
    pub criterion: SecondObjective,
    /// `objective.tie_tolerance`.
    pub tolerance: f64,
    /// The problem's optimum `f*`.
    pub optimum: f64,
    /// `criterion` at the optimiser's design, and at the tie-break's.
    pub before: f64,
    pub after: f64,
    /// Whether the tie-break's design is the result: it improves
    /// `criterion` by more than [`DECIDES`] (relative). Otherwise the
    /// optimum is a point to within the tolerance, or `criterion` does not
    /// depend on where on the set of optima the design is, and the
    /// optimiser's design (and its explanation) stands.
    pub decided: bool,
    /// The job of the second stage: `criterion` minimised with the
    /// constraint `tie_break`.
    pub job: Job,
    /// Its result: one warm start from each start's design that tied.
    pub result: JobResult,
}

/// Relative improvement of the tie-break objective above which the
/// tie-break's design replaces the optimiser's: far above what the
/// tolerance's slack buys at a point optimum (about `tol` times the ratio of
/// the two objectives' sensitivities), far below a choice along a set of
/// optima (measured: 38 % on the physical template, 0.91 to 0.57 of the
/// motors' peak torque).
pub const DECIDES: f64 = 1e-6;

/// The job that decides the ties of `job`'s optimum `optimum`.
#[must_use]
pub fn job_of(job: &Job, criterion: SecondObjective, tolerance: f64, optimum: f64) -> Job {
    let mut tb = job.minimising(criterion);
    tb.goal.tie = Some(Epsilon {
        objective: SecondObjective::Metric(job.design.objective.metric),
        epsilon: optimum * (1.0 + tolerance),
    });
    tb.tie_break = None;
    tb.notes.clear();
    tb
}

/// Runs the second stage of a finished plan whose job has
/// `objective.tie_break` and keeps it in `pr.tie_break`. Nothing when the
/// plan was interrupted or found nothing feasible, or when `shared` is
/// interrupted during the stage (the optimiser's design stands then).
pub fn break_ties(plan: &Plan, pr: &mut PlanResult, shared: &JobMonitor) {
    let job = &plan.entries[pr.best].job;
    let Some((criterion, tolerance)) = job.tie_break else {
        return;
    };
    let res = &pr.results[pr.best];
    if pr.interrupted || !res.feasible() {
        return;
    }
    let optimum = res.best().assessment.objective;
    let tb = job_of(job, criterion, tolerance, optimum);
    let tie = optimum * (1.0 + tolerance);
    let from: Vec<WarmStart> = res
        .starts
        .iter()
        .filter(|s| s.assessment.feasible() && s.assessment.objective <= tie)
        .map(|s| WarmStart {
            x: s.x.clone(),
            duals: Duals::default(),
        })
        .collect();
    let result = run_warm(&tb, shared, &from);
    if result.interrupted || shared.interrupted() || !result.feasible() {
        return;
    }
    let value = |x: &[f64]| {
        let ev = super::problem::Evaluator::new(&tb, shared);
        ev.assess(x).objective
    };
    let before = value(&res.best().x);
    let after = result.best().assessment.objective;
    pr.tie_break = Some(TieBreak {
        criterion,
        tolerance,
        optimum,
        before,
        after,
        decided: before - after > DECIDES * before.abs(),
        job: tb,
        result,
    });
}

impl TieBreak {
    /// `result.tie_break`.
    #[must_use]
    pub fn summary(&self) -> crate::spec::TieBreakSummary {
        crate::spec::TieBreakSummary {
            objective: self.criterion.as_str().into(),
            tolerance: self.tolerance,
            optimum: self.optimum,
            before: self.before,
            value: if self.decided {
                self.after
            } else {
                self.before
            },
            decided: self.decided,
            evaluations: self.result.evaluations,
        }
    }

    /// The result's note on it.
    #[must_use]
    pub fn note(&self) -> String {
        let unit = self.criterion.unit();
        if !self.decided {
            return format!(
                "objective.tie_break {}: the design stays the optimiser's: no design within {} (relative) of the optimum objective {} has a {} lower by more than {} (relative) than its {}",
                self.criterion.as_str(),
                crate::error::compact(self.tolerance),
                crate::format::table(self.optimum, 10),
                self.criterion.as_str(),
                crate::error::compact(DECIDES),
                crate::format::with_unit(crate::format::table(self.before, 6), unit),
            );
        }
        format!(
            "objective.tie_break {}: among the designs within {} (relative) of the optimum objective {}, this one has the least {}: {} (the optimiser's design: {})",
            self.criterion.as_str(),
            crate::error::compact(self.tolerance),
            crate::format::table(self.optimum, 10),
            self.criterion.as_str(),
            crate::format::with_unit(crate::format::table(self.after, 6), unit),
            crate::format::with_unit(crate::format::table(self.before, 6), unit),
        )
    }
}

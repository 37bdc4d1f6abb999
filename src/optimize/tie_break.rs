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

use rayon::prelude::*;

use super::choice::{Plan, PlanResult};
use super::problem::{Epsilon, JobMonitor, SecondObjective};
use super::solvers::{Duals, WarmStart};
use super::{Job, JobResult, run_warm};
use crate::spec::RunStatus;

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
    /// How many motor combinations tied and went through the tie-break
    /// (1 without motors as variables).
    pub among: usize,
}

/// Relative improvement of the tie-break objective above which the
/// tie-break's design replaces the optimiser's: far above what the
/// tolerance's slack buys at a point optimum (about `tol` times the ratio of
/// the two objectives' sensitivities), far below a choice along a set of
/// optima (measured: 38 % on the physical template, 0.91 to 0.57 of the
/// motors' peak torque).
pub const DECIDES: f64 = 1e-6;

/// Whether a tie-break that lowered its objective from `before` to `after`
/// decides the design: by more than [`DECIDES`] of `before` (NaN: no).
#[must_use]
pub fn decides(before: f64, after: f64) -> bool {
    before - after > DECIDES * before.abs()
}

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

/// The second stage for one job whose optimum is `res`'s best: `None`
/// when interrupted or when it found nothing feasible.
fn stage(
    job: &Job,
    res: &JobResult,
    criterion: SecondObjective,
    tolerance: f64,
    shared: &JobMonitor,
) -> Option<TieBreak> {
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
    // `result.interrupted` includes an interrupt of `shared` during the run.
    if result.interrupted || !result.feasible() {
        return None;
    }
    let before = super::problem::Evaluator::new(&tb, shared)
        .assess(&res.best().x)
        .objective;
    let after = result.best().assessment.objective;
    Some(TieBreak {
        criterion,
        tolerance,
        optimum,
        before,
        after,
        decided: decides(before, after),
        job: tb,
        result,
        among: 1,
    })
}

/// The order of the tied combinations by their tie-break `values` (given in
/// the ranking's order): repeatedly the least of those left, where values
/// within [`DECIDES`] (relative) tie and ties go in the given order, so
/// that the optimiser's spread does not pick motors; NaN is the worst. A
/// selection, not a sort: "within `DECIDES`" is not transitive.
#[must_use]
pub fn order_of(values: &[f64]) -> Vec<usize> {
    let same = |a: f64, b: f64| {
        if a.is_finite() && b.is_finite() {
            (a - b).abs() <= DECIDES * a.abs().max(b.abs())
        } else {
            a == b
        }
    };
    // NaN (not computable) counts as the worst.
    let key = |v: f64| if v.is_nan() { f64::INFINITY } else { v };
    let mut left: Vec<usize> = (0..values.len()).collect();
    let mut order = Vec::with_capacity(left.len());
    while !left.is_empty() {
        let mut at = 0;
        for (k, &j) in left.iter().enumerate() {
            let (v, best) = (key(values[j]), key(values[left[at]]));
            if v < best && !same(v, best) {
                at = k;
            }
        }
        order.push(left.remove(at));
    }
    order
}

/// Runs the second stage of a finished plan whose job has
/// `objective.tie_break` and keeps it in `pr.tie_break`. With motors as
/// variables, every finished feasible combination whose objective ties
/// with the chosen one's (within the tolerance) goes through it too, and
/// the one with the least tie-break objective is chosen (values within
/// [`DECIDES`] tie, and ties go in the ranking's order); `pr.best` and the
/// ranking of the tied combinations
/// in `pr.candidates` follow (each tied candidate gets its
/// `tie_break` value). Nothing when the plan was interrupted or found
/// nothing feasible; when `shared` is interrupted during the stage the
/// optimiser's design and choice stand and `pr.interrupted` is set.
pub fn break_ties(plan: &Plan, pr: &mut PlanResult, shared: &JobMonitor) {
    let Some((criterion, tolerance)) = plan.entries[pr.best].job.tie_break else {
        return;
    };
    if pr.interrupted || !pr.results[pr.best].feasible() {
        return;
    }
    let tie = pr.results[pr.best].best().assessment.objective * (1.0 + tolerance);
    // The tied combinations, a prefix of the ranking (`pr.best` first).
    let tied: Vec<(usize, usize)> = pr
        .candidates
        .iter()
        .enumerate()
        .take_while(|(_, c)| {
            c.status == RunStatus::Finished
                && c.feasible == Some(true)
                && c.objective.is_some_and(|f| f <= tie)
        })
        .filter_map(|(k, c)| {
            let i = plan.entries.iter().position(|e| e.motors == c.motors)?;
            Some((k, i))
        })
        .collect();
    let entries: Vec<usize> = if tied.is_empty() {
        vec![pr.best]
    } else {
        tied.iter().map(|&(_, i)| i).collect()
    };
    let stages: Vec<Option<TieBreak>> = entries
        .par_iter()
        .map(|&i| {
            stage(
                &plan.entries[i].job,
                &pr.results[i],
                criterion,
                tolerance,
                shared,
            )
        })
        .collect();
    // A stage is `None` when the interrupt stopped it: the plan's answer
    // is then the job's, marked interrupted.
    if stages.iter().any(Option::is_none) {
        pr.interrupted = true;
        return;
    }
    let mut stages: Vec<TieBreak> = stages.into_iter().flatten().collect();
    let values: Vec<f64> = stages.iter().map(TieBreak::value).collect();
    let order = order_of(&values);
    let pick = order[0];
    if !tied.is_empty() {
        // Re-rank the tied prefix in that order, each with its value.
        let old: Vec<_> = tied
            .iter()
            .map(|&(k, _)| pr.candidates[k].clone())
            .collect();
        for (rank, &o) in order.iter().enumerate() {
            let mut c = old[o].clone();
            c.rank = Some(rank + 1);
            c.tie_break = Some(stages[o].value());
            pr.candidates[tied[rank].0] = c;
        }
    }
    pr.best = entries[pick];
    let mut chosen = stages.swap_remove(pick);
    chosen.among = entries.len();
    pr.tie_break = Some(chosen);
}

impl TieBreak {
    /// The tie-break objective of the result's design: the tie-break's
    /// when it decided, else the optimiser's.
    #[must_use]
    pub fn value(&self) -> f64 {
        if self.decided {
            self.after
        } else {
            self.before
        }
    }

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
        let among = if self.among > 1 {
            format!(
                ". The motors too: of the {} motor combinations whose objective ties with the optimum, these have the least {} (result.candidates ranks the tied ones by it)",
                self.among,
                self.criterion.as_str()
            )
        } else {
            String::new()
        };
        if !self.decided {
            return format!(
                "objective.tie_break {}: the design stays the optimiser's: no design within {} (relative) of the optimum objective {} has a {} lower by more than {} (relative) than its {}",
                self.criterion.as_str(),
                crate::error::compact(self.tolerance),
                crate::format::table(self.optimum, 10),
                self.criterion.as_str(),
                crate::error::compact(DECIDES),
                crate::format::with_unit(crate::format::table(self.before, 6), unit),
            ) + &among;
        }
        format!(
            "objective.tie_break {}: among the designs within {} (relative) of the optimum objective {}, this one has the least {}: {} (the optimiser's design: {})",
            self.criterion.as_str(),
            crate::error::compact(self.tolerance),
            crate::format::table(self.optimum, 10),
            self.criterion.as_str(),
            crate::format::with_unit(crate::format::table(self.after, 6), unit),
            crate::format::with_unit(crate::format::table(self.before, 6), unit),
        ) + &among
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Values within 1e-6 (relative) of the least tie and keep the given
    /// order; a value lower by more goes first; NaN never wins.
    /// An improvement decides beyond 1e-6 of `before` (for any scale of
    /// `before`, and of either sign), not at or below it.
    #[test]
    fn an_improvement_decides_beyond_one_in_a_million() {
        for before in [0.9, 0.4, 37.0, -2.5] {
            let step = 1e-6 * f64::abs(before);
            assert!(decides(before, before - 1.01 * step), "{before}");
            assert!(!decides(before, before - 0.99 * step), "{before}");
            assert!(!decides(before, before), "{before}");
            assert!(!decides(before, before + step), "{before}");
        }
        // No improvement of a zero objective decides nothing.
        assert!(!decides(0.0, 0.0));
        assert!(!decides(0.5, f64::NAN));
        assert!(!decides(f64::NAN, 0.5));
    }

    #[test]
    fn tied_combinations_are_ordered_by_value_beyond_the_spread() {
        // 0.5 + 4e-7 ties with 0.5 (first given wins), 0.4 goes first.
        assert_eq!(order_of(&[0.5 + 4e-7, 0.5, 0.4]), [2, 0, 1]);
        // Lower by 2e-6 relative: decided.
        assert_eq!(order_of(&[0.5, 0.5 * (1.0 - 2e-6)]), [1, 0]);
        // Lower by 5e-7 relative: a tie, the given order stays.
        assert_eq!(order_of(&[0.5, 0.5 * (1.0 - 5e-7)]), [0, 1]);
        assert_eq!(order_of(&[f64::NAN, 0.3]), [1, 0]);
        assert_eq!(order_of(&[0.3, f64::NAN]), [0, 1]);
        assert!(order_of(&[]).is_empty());
        // A chain of near-ties: each step below 1e-6, the ends 1.6e-6 apart.
        let a = 0.6;
        let v = [a, a * (1.0 - 8e-7), a * (1.0 - 1.6e-6)];
        assert_eq!(order_of(&v), [2, 0, 1]);
    }
}

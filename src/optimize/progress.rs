//! Progress of a job as argmin observers see it: every iteration of every
//! executor publishes its function evaluations and, where its cost is the
//! feasibility-rules cost, its best feasible objective to the job's
//! [`JobMonitor`] counters (read by the progress bar). The counters are for
//! display only: nothing in the search reads them, so a job's result does
//! not depend on them (nor on the number of threads).

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use argmin::core::observers::Observe;
use argmin::core::{Error as ArgminError, KV, State};

use super::problem::{Counters, INFEASIBLE};

/// An observer of one executor run of one start.
pub struct Progress {
    counters: Arc<Counters>,
    /// Evaluations of the start published so far (shared by its observers).
    published: Arc<AtomicU64>,
    /// Function counts of this executor already published.
    seen: u64,
    /// Whether the executor's cost is the feasibility-rules cost (below
    /// [`INFEASIBLE`] exactly for feasible designs, then their objective).
    cost_is_objective: bool,
}

impl Progress {
    /// An observer publishing into `counters`, counting into `published`.
    #[must_use]
    pub fn new(
        counters: Arc<Counters>,
        published: Arc<AtomicU64>,
        cost_is_objective: bool,
    ) -> Self {
        Progress {
            counters,
            published,
            seen: 0,
            cost_is_objective,
        }
    }

    fn publish<I: State<Float = f64>>(&mut self, state: &I) {
        let total: u64 = state.get_func_counts().values().sum();
        let new = total.saturating_sub(self.seen);
        self.seen = total;
        self.counters.evaluations.fetch_add(new, Ordering::Relaxed);
        self.published.fetch_add(new, Ordering::Relaxed);
        let best = state.get_best_cost();
        if self.cost_is_objective && (0.0..INFEASIBLE).contains(&best) {
            self.counters
                .best_bits
                .fetch_min(best.to_bits(), Ordering::Relaxed);
        }
    }
}

impl<I: State<Float = f64>> Observe<I> for Progress {
    fn observe_iter(&mut self, state: &I, _kv: &KV) -> Result<(), ArgminError> {
        self.publish(state);
        Ok(())
    }

    fn observe_final(&mut self, state: &I) -> Result<(), ArgminError> {
        self.publish(state);
        Ok(())
    }
}

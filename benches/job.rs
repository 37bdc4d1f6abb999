//! Benchmarks of whole optimisation jobs. `cargo bench --bench job`.
//!
//! - `job_thesis_four_wheel` (criterion): the four-wheel thesis problem
//!   (`problems/thesis-four-wheel.json`, default settings) on one and on
//!   two threads.
//! - `motor_choice_060` (one timed run each, it takes minutes): the motor
//!   choice of `benches/data/motor-choice-060.json` (36 combinations, issue
//!   23) by bounds and exhaustively, on the default thread pool; checks that
//!   both pick the same motors with the same objective (1e-9 relative) and
//!   prints both wall times. `cargo bench --bench job -- motor_choice` runs
//!   only it.
//! - `pareto_060` (one timed run each): the 11-point front of translational
//!   isotropy against motor torque of `benches/data/pareto-060.json` (the
//!   same base with its own motors, issue 23 target 2), warm-started and
//!   with every point solved independently; checks that every point's
//!   objectives agree to 1e-9 relative and prints both wall times.
//!   `cargo bench --bench job -- pareto` runs only it.

use std::time::Instant;

use criterion::{Criterion, criterion_group};

use isocaster::optimize::choice::{Plan, run_plan, run_plan_exhaustive};
use isocaster::optimize::{self, Job, Overrides, problem::JobMonitor};

fn bench_job(c: &mut Criterion) {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/thesis-four-wheel.json");
    let pf = isocaster::spec::read(&path).expect("shipped problem");
    let job = Job::prepare(&pf, &path, &Overrides::default()).expect("valid problem");
    let mut g = c.benchmark_group("job_thesis_four_wheel");
    g.sample_size(10);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        g.bench_function(format!("threads_{threads}"), |b| {
            b.iter(|| pool.install(|| optimize::run(&job, &JobMonitor::new())))
        });
    }
    g.finish();
}

criterion_group!(benches, bench_job);

/// The motor choice of issue 23 by bounds and exhaustively: same pick and
/// objective (panics otherwise), both wall times printed.
fn motor_choice() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/data/motor-choice-060.json");
    let pf = isocaster::spec::read(&path).expect("benchmark problem");
    let plan = Plan::prepare(&pf, &path, &Overrides::default()).expect("valid problem");
    let t = Instant::now();
    let b = run_plan(&plan, &JobMonitor::new());
    let tb = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let e = run_plan_exhaustive(&plan, &JobMonitor::new());
    let te = t.elapsed().as_secs_f64();
    let (ob, oe) = (
        b.results[b.best].best().assessment.objective,
        e.results[e.best].best().assessment.objective,
    );
    let rel = (ob - oe).abs() / oe.abs();
    assert_eq!(
        plan.entries[b.best].0, plan.entries[e.best].0,
        "the bounded choice picked other motors than the exhaustive one"
    );
    assert!(rel <= 1e-9, "objective {ob} against the exhaustive {oe}");
    assert!(!b.interrupted && !e.interrupted);
    println!(
        "motor_choice_060: {} combinations on {} threads; bounded {tb:.2} s ({} finished, {} skipped, {} evaluations), exhaustive {te:.2} s ({} evaluations): {:.1}x; same pick {}, objective {ob:.12} (relative difference {rel:.1e}); target <= 10 s",
        plan.entries.len(),
        rayon::current_num_threads(),
        b.finished(),
        b.skipped(),
        b.evaluations,
        e.evaluations,
        te / tb,
        plan.entries[b.best].0.label(),
    );
}

/// The front of issue 23 target 2, warm and independent: every point's
/// objectives agree to 1e-9 (panics otherwise), both wall times printed.
fn pareto_060() {
    use isocaster::pareto::{self, Solving};
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/data/pareto-060.json");
    let pf = isocaster::spec::read(&path).expect("benchmark problem");
    let base = Job::prepare(&pf, &path, &Overrides::default()).expect("valid problem");
    let (a, b) = pareto::parse_objectives("translational,motor_torque").expect("two criteria");
    let front = |solving| {
        let t = Instant::now();
        let f = pareto::trace(
            &base,
            a,
            b,
            pareto::DEFAULT_POINTS,
            solving,
            |job, from| Some(pareto::solve(job, &JobMonitor::new(), from)),
            |_| {},
        );
        (f, t.elapsed().as_secs_f64())
    };
    let (warm, tw) = front(Solving::Warm);
    let (independent, ti) = front(Solving::Independent);
    let mut worst: f64 = 0.0;
    for (i, (p, q)) in warm.points.iter().zip(&independent.points).enumerate() {
        for (v, w) in [(p.a, q.a), (p.b, q.b)] {
            let rel = (v - w).abs() / w.abs();
            assert!(rel <= 1e-9, "point {i}: warm {v} against independent {w}");
            worst = worst.max(rel);
        }
        assert_eq!(p.feasible, q.feasible, "point {i}");
    }
    println!(
        "pareto_060: {} points on {} threads; warm {tw:.2} s ({} evaluations), independent {ti:.2} s ({} evaluations): {:.1}x; largest relative difference of an objective {worst:.1e}; target <= 5 s",
        warm.points.len(),
        rayon::current_num_threads(),
        warm.points
            .iter()
            .map(|p| p.result.evaluations)
            .sum::<u64>(),
        independent
            .points
            .iter()
            .map(|p| p.result.evaluations)
            .sum::<u64>(),
        ti / tw,
    );
}

fn main() {
    let filters: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    benches();
    if filters.is_empty()
        || filters
            .iter()
            .any(|f| "motor_choice_060".contains(f.as_str()))
    {
        motor_choice();
    }
    if filters.is_empty() || filters.iter().any(|f| "pareto_060".contains(f.as_str())) {
        pareto_060();
    }
    Criterion::default().configure_from_args().final_summary();
}

//! Benchmarks of whole optimisation jobs. `cargo bench --bench job`.
//!
//! - `job_thesis_four_wheel` (criterion): the four-wheel thesis problem
//!   (`problems/thesis-four-wheel.json`, default settings) on one and on
//!   two threads.
//! - `after_the_job` (criterion): the job alone and the job with what
//!   `optimize` does after it (the tie-break, the probes for undecided
//!   variables) on the physical `init` template with and without its
//!   tie-break and on the thesis four-wheel problem, on two threads.
//! - `motor_choice_060` (one timed run each, it takes minutes): the motor
//!   choice of `benches/data/motor-choice-060.json` (36 combinations, issue
//!   23) by bounds and exhaustively, on the default thread pool; checks that
//!   both pick the same motors with the same objective (1e-9 relative) and
//!   prints both wall times. `cargo bench --bench job -- motor_choice` runs
//!   only it.
//! - `motor_choice_2500` (one timed run, then checks that take minutes):
//!   the motor choice of `benches/data/motor-choice-2500.json` (both motors
//!   from the 50 of `benches/data/frc-motors-50.json`, 2500 combinations,
//!   issue 23 target 4) by bounds, timed. Its exhaustive run would take
//!   over an hour, so it is checked two ways: (a) on a sub-catalogue of 10
//!   of the 50 motors drawn at random (seeded; 100 combinations) the
//!   bounded and the exhaustive choice pick the same motors with the same
//!   objective (1e-9), every finished combination's objective equals the
//!   exhaustive one's (1e-9) and every skipped one's bound is at most its
//!   exhaustive objective and above the pick; (b) on the whole catalogue,
//!   the full independent job of every combination the bounded run
//!   finished, of every maximal one (no other dominates it: every
//!   combination's optimum is at least one of theirs) and of 24 skipped
//!   ones drawn at random checks the same: the pick's objective is the
//!   least of the maximal ones' (1e-9), so no combination beats it, and
//!   the exhaustive ranking of these (every combination that could tie the
//!   pick among them) picks the same motors.
//!   `cargo bench --bench job -- motor_choice_2500` runs only it.
//! - `pareto_060` (one timed run each): the 11-point front of translational
//!   isotropy against motor torque of `benches/data/pareto-060.json` (the
//!   same base with its own motors, issue 23 target 2), warm-started and
//!   with every point solved independently; checks that every point's
//!   objectives agree to 1e-9 relative and prints both wall times.
//!   `cargo bench --bench job -- pareto` runs only it.

use std::time::Instant;

use criterion::{Criterion, criterion_group};

use isocaster::optimize::choice::{Plan, PlanResult, run_plan, run_plan_exhaustive};
use isocaster::optimize::{self, Job, Overrides, problem::JobMonitor};
use isocaster::spec::{MotorNames, RunStatus};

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

/// What `optimize` does after the job, against the job: the tie-break and
/// the probes for undecided variables, on the physical `init` template
/// (an optimum along a curve, decided by `tie_break: motor_torque`; and
/// without the tie-break, b and r undecided) and on the thesis four-wheel
/// problem (a point optimum: two probes per variable), on two threads.
fn bench_after_job(c: &mut Criterion) {
    use isocaster::design::ModelKind;
    use isocaster::optimize::choice::find_undecided;
    use isocaster::optimize::tie_break::break_ties;
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let template = isocaster::template::problem_text(ModelKind::Physical, "template");
    let mut untied: serde_json::Value = serde_json::from_str(&template).unwrap();
    let o = untied["objective"].as_object_mut().unwrap();
    o.remove("tie_break");
    o.remove("tie_tolerance");
    let thesis = std::fs::read_to_string(dir.join("problems/thesis-four-wheel.json")).unwrap();
    let cases = [
        ("physical_tie_break", template.clone()),
        ("physical_undecided", untied.to_string()),
        ("thesis_point", thesis),
    ];
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let mut g = c.benchmark_group("after_the_job");
    g.sample_size(10);
    for (name, text) in cases {
        let path = dir.join("problems/bench.json");
        let pf = isocaster::spec::parse(&text, &path).expect("valid problem");
        let plan = Plan::prepare(&pf, &path, &Overrides::default()).expect("valid problem");
        g.bench_function(format!("{name}_job"), |b| {
            b.iter(|| pool.install(|| run_plan(&plan, &JobMonitor::new())))
        });
        g.bench_function(format!("{name}_job_and_after"), |b| {
            b.iter(|| {
                pool.install(|| {
                    let shared = JobMonitor::new();
                    let mut pr = run_plan(&plan, &shared);
                    break_ties(&plan, &mut pr, &shared);
                    find_undecided(&plan, &mut pr, &shared);
                    pr
                })
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench_job, bench_after_job);

/// The choice of `plan` by bounds and exhaustively, each with its wall
/// time [s].
fn both(plan: &Plan) -> (PlanResult, f64, PlanResult, f64) {
    let t = Instant::now();
    let b = run_plan(plan, &JobMonitor::new());
    let tb = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let e = run_plan_exhaustive(plan, &JobMonitor::new());
    let te = t.elapsed().as_secs_f64();
    (b, tb, e, te)
}

/// Panics unless the bounded choice `b` and the exhaustive `e` of `plan`
/// pick the same motors with the same objective (1e-9 relative), neither
/// interrupted; returns the objective and the relative difference.
fn same_pick(plan: &Plan, b: &PlanResult, e: &PlanResult) -> (f64, f64) {
    let (ob, oe) = (
        b.results[b.best].best().assessment.objective,
        e.results[e.best].best().assessment.objective,
    );
    let rel = (ob - oe).abs() / oe.abs();
    assert_eq!(
        plan.entries[b.best].motors, plan.entries[e.best].motors,
        "the bounded choice picked other motors than the exhaustive one"
    );
    assert!(rel <= 1e-9, "objective {ob} against the exhaustive {oe}");
    assert!(!b.interrupted && !e.interrupted);
    (ob, rel)
}

/// The motor choice of issue 23 by bounds and exhaustively: same pick and
/// objective (panics otherwise), both wall times printed.
fn motor_choice() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/data/motor-choice-060.json");
    let pf = isocaster::spec::read(&path).expect("benchmark problem");
    let plan = Plan::prepare(&pf, &path, &Overrides::default()).expect("valid problem");
    let (b, tb, e, te) = both(&plan);
    let (ob, rel) = same_pick(&plan, &b, &e);
    println!(
        "motor_choice_060: {} combinations on {} threads; bounded {tb:.2} s ({} finished, {} skipped, {} evaluations), exhaustive {te:.2} s ({} evaluations): {:.1}x; same pick {}, objective {ob:.12} (relative difference {rel:.1e}); target <= 10 s",
        plan.entries.len(),
        rayon::current_num_threads(),
        b.finished(),
        b.skipped(),
        b.evaluations,
        e.evaluations,
        te / tb,
        plan.entries[b.best].motors.label(),
    );
}

/// A pseudo-random index below `n` (a 64-bit LCG, seeded by `state`).
fn draw(state: &mut u64, n: usize) -> usize {
    *state = state
        .wrapping_mul(6_364_136_223_846_793_005)
        .wrapping_add(1_442_695_040_888_963_407);
    ((*state >> 33) % n as u64) as usize
}

/// `k` distinct indices below `n`, drawn with `seed`, in increasing order.
fn sample(seed: u64, n: usize, k: usize) -> Vec<usize> {
    let mut state = seed;
    let mut v: Vec<usize> = Vec::new();
    while v.len() < k.min(n) {
        let i = draw(&mut state, n);
        if !v.contains(&i) {
            v.push(i);
        }
    }
    v.sort_unstable();
    v
}

/// Checks the bounded result `b` of `plan` against the independent full
/// jobs `e` of the combinations `idx` of it (`e.results[k]` is
/// `idx[k]`'s): a finished combination's objective and feasibility equal
/// (1e-9 relative), a skipped one's bound at most its objective (1e-9) and,
/// when feasible, above the pick. Returns how many were compared.
fn check_combinations(plan: &Plan, b: &PlanResult, idx: &[usize], e: &PlanResult) -> usize {
    let pick = b.results[b.best].best().assessment.objective;
    for (k, &i) in idx.iter().enumerate() {
        let c = b
            .candidates
            .iter()
            .find(|c| c.motors == plan.entries[i].motors)
            .expect("every combination is a candidate");
        let y = e.results[k].best().assessment;
        assert_eq!(e.results[k].status, RunStatus::Finished);
        let label = plan.entries[i].motors.label();
        match c.status {
            RunStatus::Finished => {
                let x = c.objective.expect("a finished objective");
                assert!(
                    (x - y.objective).abs() <= 1e-9 * y.objective.abs(),
                    "{label}: bounded {x} against its full job's {}",
                    y.objective
                );
                assert_eq!(c.feasible, Some(y.feasible()), "{label}");
            }
            RunStatus::Skipped => {
                let bound = c.bound.expect("a skipped combination's bound");
                if c.feasible == Some(false) {
                    assert!(!y.feasible(), "{label} skipped as infeasible, yet feasible");
                } else {
                    assert!(
                        !y.feasible() || bound <= y.objective * (1.0 + 1e-9),
                        "{label}: bound {bound} above its optimum {}",
                        y.objective
                    );
                    assert!(bound > pick, "{label}: skipped at {bound}, pick {pick}");
                }
            }
            s => panic!("{label}: status {s:?}"),
        }
    }
    idx.len()
}

/// `plan` restricted to the combinations `idx`.
fn sub_plan(plan: &Plan, idx: &[usize]) -> Plan {
    Plan {
        entries: idx.iter().map(|&i| plan.entries[i].clone()).collect(),
    }
}

/// Issue 23 target 4: 2500 combinations by bounds, timed, and checked as
/// the module says (panics when a check fails).
fn motor_choice_2500() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("benches/data/motor-choice-2500.json");
    let pf = isocaster::spec::read(&path).expect("benchmark problem");
    let t = Instant::now();
    let plan = Plan::prepare(&pf, &path, &Overrides::default()).expect("valid problem");
    let tp = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let b = run_plan(&plan, &JobMonitor::new());
    let tb = t.elapsed().as_secs_f64();
    assert!(!b.interrupted);
    let pick = b.results[b.best].best().assessment.objective;
    let n = plan.entries.len();
    println!(
        "motor_choice_2500: {n} combinations on {} threads; bounded {tb:.2} s ({} finished, {} skipped, {} evaluations; plan prepared in {tp:.2} s), pick {}, objective {pick:.12}; target <= 60 s",
        rayon::current_num_threads(),
        b.finished(),
        b.skipped(),
        b.evaluations,
        plan.entries[b.best].motors.label(),
    );
    // (a) A sub-catalogue of 10 motors: bounded against exhaustive.
    let names: Vec<String> = {
        let all = isocaster::spec::Catalogue::load(&path.with_file_name("frc-motors-50.json"))
            .expect("the fixture catalogue");
        let all: Vec<String> = all.names().map(str::to_string).collect();
        sample(2500, all.len(), 10)
            .into_iter()
            .map(|i| all[i].clone())
            .collect()
    };
    let mut sub = pf.clone();
    let v = sub.variables.as_mut().expect("motor variables");
    v.drive_motor = Some(MotorNames::List(names.clone()));
    v.steer_motor = Some(MotorNames::List(names.clone()));
    let sp = Plan::prepare(&sub, &path, &Overrides::default()).expect("valid sub-problem");
    let (sb, tsb, se, tse) = both(&sp);
    let all: Vec<usize> = (0..sp.entries.len()).collect();
    check_combinations(&sp, &sb, &all, &se);
    let (ob, rel) = same_pick(&sp, &sb, &se);
    println!(
        "motor_choice_2500 (a): {} combinations of {names:?}: bounded {tsb:.2} s ({} finished, {} skipped), exhaustive {tse:.2} s: {:.1}x; same pick {}, objective {ob:.12} (relative difference {rel:.1e})",
        sp.entries.len(),
        sb.finished(),
        sb.skipped(),
        tse / tsb,
        sp.entries[sb.best].motors.label(),
    );
    // (b) The whole catalogue: the full jobs of the finished, the maximal
    // and 24 random skipped combinations.
    let doms = isocaster::optimize::bounded::dominators(&plan);
    let status = |i: usize| {
        b.candidates
            .iter()
            .find(|c| c.motors == plan.entries[i].motors)
            .map(|c| c.status)
    };
    let skipped: Vec<usize> = (0..n)
        .filter(|&i| status(i) == Some(RunStatus::Skipped))
        .collect();
    let mut idx: Vec<usize> = (0..n)
        .filter(|&i| doms[i].is_empty() || status(i) == Some(RunStatus::Finished))
        .collect();
    let maximal = idx.iter().filter(|&&i| doms[i].is_empty()).count();
    idx.extend(
        sample(23, skipped.len(), 24)
            .into_iter()
            .map(|k| skipped[k]),
    );
    idx.sort_unstable();
    idx.dedup();
    let t = Instant::now();
    let sp = sub_plan(&plan, &idx);
    let e = run_plan_exhaustive(&sp, &JobMonitor::new());
    let te = t.elapsed().as_secs_f64();
    check_combinations(&plan, &b, &idx, &e);
    let least = idx
        .iter()
        .enumerate()
        .filter(|&(_, &i)| doms[i].is_empty())
        .map(|(k, _)| e.results[k].best().assessment)
        .filter(|a| a.feasible())
        .map(|a| a.objective)
        .fold(f64::INFINITY, f64::min);
    assert!(
        (pick - least).abs() <= 1e-9 * least.abs(),
        "pick {pick} against the best maximal combination's {least}"
    );
    // Every combination that could tie the pick is among them (a skipped
    // one's bound exceeds the pick by a margin): their exhaustive ranking
    // picks what the exhaustive run of all 2500 would.
    assert_eq!(
        sp.entries[e.best].motors, plan.entries[b.best].motors,
        "the exhaustive ranking of the finished and maximal combinations picks other motors"
    );
    println!(
        "motor_choice_2500 (b): full jobs of {} combinations ({maximal} maximal, {} finished, 24 skipped drawn at random) in {te:.2} s agree; the best maximal one's objective {least:.12} (pick's relative difference {:.1e})",
        idx.len(),
        b.finished(),
        (pick - least).abs() / least.abs()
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
    if filters.is_empty()
        || filters
            .iter()
            .any(|f| "motor_choice_2500".contains(f.as_str()))
    {
        motor_choice_2500();
    }
    if filters.is_empty() || filters.iter().any(|f| "pareto_060".contains(f.as_str())) {
        pareto_060();
    }
    Criterion::default().configure_from_args().final_summary();
}

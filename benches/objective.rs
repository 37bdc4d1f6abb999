//! Criterion benchmarks of the objective, the hot path of every job.
//!
//! `cargo bench --bench objective`. The first benchmark is the issue's
//! reference case: N = 4 polar wheels, K = 360, heading, translational;
//! `n4_k360_capability` (SPEC 8) is measured against it.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

use isocaster::{CasterParams, Metric, ObjectiveConfig, Steering, Workspace, model, objective};

fn bench_objective(c: &mut Criterion) {
    let p = CasterParams::thesis();
    let cases: &[(&str, usize, Steering, Metric)] = &[
        (
            "n4_k360_heading_translational",
            4,
            Steering::Heading,
            Metric::TRANSLATIONAL,
        ),
        (
            "n3_k360_heading_translational",
            3,
            Steering::Heading,
            Metric::TRANSLATIONAL,
        ),
        (
            "n7_k360_heading_translational_offgrid",
            7,
            Steering::Heading,
            Metric::TRANSLATIONAL,
        ),
        (
            "n4_k360_common_translational",
            4,
            Steering::Common,
            Metric::TRANSLATIONAL,
        ),
        ("n4_k360_heading_full", 4, Steering::Heading, Metric::FULL),
    ];
    for &(name, n, steering, metric) in cases {
        let cfg = ObjectiveConfig {
            steering,
            metric,
            ..Default::default()
        };
        let betas = model::polar_angles(n);
        let mut ws = Workspace::new(cfg.samples);
        c.bench_function(name, |bch| {
            bch.iter(|| objective::evaluate(black_box(&p), black_box(&betas), &cfg, &mut ws))
        });
    }
}

/// The physical model (SPEC 7) in the reference setting: four polar
/// wheels, K = 360, heading, translational, with both motors' rotors (the
/// physical version of the thesis's four-wheel problem).
fn bench_physical(c: &mut Criterion) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("problems/thesis-four-wheel-physical.json");
    let (_, d) = isocaster::spec::load(&path).expect("shipped problem");
    assert_eq!(d.objective.samples, 360);
    let model = d.inertia_model();
    let mut ws = Workspace::new(d.objective.samples);
    c.bench_function("n4_k360_physical", |bch| {
        bch.iter(|| {
            objective::evaluate_model(
                black_box(&d.caster),
                black_box(&d.betas),
                &d.objective,
                &model,
                &mut ws,
            )
        })
    });
}

/// One candidate of an optimisation job as its solvers see it
/// (`Evaluator::assess`: decode, objective, sizing, stability, capability
/// when needed, every constraint, the feasibility-rules cost), at the
/// problem's own design: the thesis's four-wheel problem (no capability)
/// and the gear-ratio problem (capability constraints and `kappa_max`).
fn bench_candidate(c: &mut Criterion) {
    use isocaster::optimize::{Job, Overrides, problem::Evaluator, problem::JobMonitor};
    for (name, file) in [
        (
            "candidate_thesis_four_wheel",
            "problems/thesis-four-wheel.json",
        ),
        ("candidate_gear_ratio", "problems/gear-ratio.json"),
    ] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
        let pf = isocaster::spec::read(&path).expect("shipped problem");
        let job = Job::prepare(&pf, &path, &Overrides::default()).expect("valid problem");
        let shared = JobMonitor::new();
        let ev = Evaluator::new(&job, &shared);
        c.bench_function(name, |bch| bch.iter(|| ev.assess(black_box(&job.x0))));
    }
    // Load cases: `problems/mobile-manipulator.json` (three arm cases) and
    // the same job with one of them alone, the arm reaching forward (its
    // centre of mass off the base centre: no rotational symmetry, the
    // capability at every sample; the folded arm's is computed once and
    // rotated, which would make one case unfairly cheap). The target is 3
    // cases at most 3.5x one.
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/mobile-manipulator.json");
    let three = isocaster::spec::read(&path).expect("shipped problem");
    let mut one = three.clone();
    if let Some(cases) = &mut one.load_cases {
        cases.remove(0);
        cases.truncate(1);
    }
    for (name, pf) in [
        ("candidate_load_cases_3", three),
        ("candidate_load_cases_1", one),
    ] {
        let job = Job::prepare(&pf, &path, &Overrides::default()).expect("valid problem");
        let shared = JobMonitor::new();
        let ev = Evaluator::new(&job, &shared);
        c.bench_function(name, |bch| bch.iter(|| ev.assess(black_box(&job.x0))));
    }
}

/// SPEC 8 capability over K = 360 heading samples, four polar wheels, the
/// thesis's model and transmission: to be compared with
/// `n4_k360_heading_translational` of the same run.
fn bench_capability(c: &mut Criterion) {
    use isocaster::capability::{CapabilityWorkspace, SamplingPlan, Transmission, design};
    let p = CasterParams::thesis();
    let betas = model::polar_angles(4);
    let plan = SamplingPlan {
        steering: Steering::Heading,
        samples: 360,
    };
    let tr = Transmission {
        drive_ratio: 12.0,
        drive_efficiency: 1.0,
        coupling: 0.0,
        drive_peak_torque: 0.8,
        steer_ratio: 75.0,
        steer_efficiency: 1.0,
        steer_peak_torque: 0.2,
    };
    let mut ws = CapabilityWorkspace::new(360);
    // SPEC 11.3 included: linear_max, tip_over and tip_ratio at every sample.
    let rest = isocaster::capability::AtRest {
        com: [0.0, 0.0],
        com_height: Some(0.4),
        g: 9.81,
    };
    c.bench_function("n4_k360_capability", |bch| {
        bch.iter(|| {
            design::evaluate_thesis(
                black_box(&p),
                black_box(&betas),
                &plan,
                &tr,
                Some(&rest),
                &mut ws,
            )
        })
    });
    // SPEC 8's values alone (what `n4_k360_capability` measured before SPEC 11.3).
    c.bench_function("n4_k360_capability_spec8", |bch| {
        bch.iter(|| {
            design::evaluate_thesis(black_box(&p), black_box(&betas), &plan, &tr, None, &mut ws)
        })
    });
    let coupled = Transmission {
        coupling: 1.5,
        ..tr
    };
    c.bench_function("n4_k360_capability_coupled", |bch| {
        bch.iter(|| {
            design::evaluate_thesis(
                black_box(&p),
                black_box(&betas),
                &plan,
                &coupled,
                None,
                &mut ws,
            )
        })
    });
    c.bench_function("n7_k360_capability_offgrid", |bch| {
        let betas = model::polar_angles(7);
        bch.iter(|| {
            design::evaluate_thesis(black_box(&p), black_box(&betas), &plan, &tr, None, &mut ws)
        })
    });
}

criterion_group!(
    benches,
    bench_objective,
    bench_physical,
    bench_candidate,
    bench_capability
);
criterion_main!(benches);

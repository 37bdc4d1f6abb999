//! Free placement with 3 to 7 wheels (issue 23): the harmonics that the
//! isotropic placements cancel, the default job reaching the best known
//! optimum (tests/free_placement_optima.json) on several seeds, and the
//! swarm's stopping rule not deciding the answer.

use crate::common::*;

use std::f64::consts::PI;

use isocaster::optimize::space::isotropic_placements;
use isocaster::optimize::{self, Job, JobResult, Overrides, problem::JobMonitor};
use isocaster::spec;

/// `problems/free-placement.json` (placement, b, r, m3 free) with `wheels`
/// wheels, seeded `seed`, with `patience` when given.
fn family_job(wheels: usize, seed: u64, patience: Option<u64>) -> (Job, JobResult) {
    family_job_with(wheels, |s| {
        s.seed = seed;
        if patience.is_some() {
            s.patience = patience;
        }
    })
}

/// `problems/free-placement.json` with `wheels` wheels and its solver
/// settings edited by `edit` (a job's result does not depend on the
/// number of threads).
fn family_job_with(wheels: usize, edit: impl FnOnce(&mut spec::SolverSpec)) -> (Job, JobResult) {
    let path = root().join("problems/free-placement.json");
    let mut pf = spec::read(&path).unwrap();
    pf.wheels.count = wheels;
    edit(pf.solver.as_mut().unwrap());
    let job = Job::prepare(&pf, &path, &Overrides::default()).unwrap();
    let res = optimize::run(&job, &JobMonitor::new());
    (job, res)
}

/// The best known objective of the `wheels`-wheel problem.
fn best_known(wheels: usize) -> f64 {
    let text = std::fs::read_to_string(root().join("tests/free_placement_optima.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v[wheels.to_string()]["objective"].as_f64().unwrap()
}

/// The objective of `res`, checked feasible by a fresh evaluation of its
/// design, relative to the best known one (positive when above it).
fn gap(wheels: usize, job: &Job, res: &JobResult) -> f64 {
    let d = job.design_at(&res.best().x);
    let e = isocaster::evaluate::evaluate_design(&d);
    assert!(e.feasible, "{wheels} wheels: infeasible");
    for c in &e.constraints {
        assert!(c.value <= 1e-9, "{wheels} wheels: {} = {}", c.name, c.value);
    }
    let want = best_known(wheels);
    (res.best().assessment.objective - want) / want
}

/// `S_p = sum_i exp(j p beta_i)` as `(re, im)`.
fn harmonic(betas: &[f64], p: usize) -> (f64, f64) {
    betas.iter().fold((0.0, 0.0), |(re, im), b| {
        let a = p as f64 * b;
        (re + a.cos(), im + a.sin())
    })
}

fn modulus((re, im): (f64, f64)) -> f64 {
    re.hypot(im)
}

/// Polar placement cancels every harmonic that `n` does not divide; the
/// half-turned one of an even `n` every even harmonic below `2 n`, and on
/// the segment between them every even harmonic below `n`.
#[test]
fn isotropic_placements_cancel_the_low_harmonics() {
    for n in 3..=12 {
        let p = isotropic_placements(n);
        assert_eq!(p.len(), if n % 2 == 0 { 2 } else { 1 }, "{n} wheels");
        let polar = &p[0];
        assert_eq!(polar.len(), n);
        assert_eq!(polar[0], 0.0);
        for k in 1..=2 * n {
            let s = modulus(harmonic(polar, k));
            let want = if k % n == 0 { n as f64 } else { 0.0 };
            assert!((s - want).abs() < 1e-12, "{n} polar: |S_{k}| = {s}");
        }
        if n % 2 == 1 {
            continue;
        }
        let half = &p[1];
        assert_eq!(half.len(), n);
        assert_eq!(half[0], 0.0);
        for k in (2..2 * n).step_by(2) {
            let s = modulus(harmonic(half, k));
            assert!(s < 1e-12, "{n} half-turned: |S_{k}| = {s}");
        }
        // S_2n does not vanish: the doubled angles are n equally spaced.
        let s2n = modulus(harmonic(half, 2 * n));
        assert!((s2n - n as f64).abs() < 1e-12, "{n}: |S_2n| = {s2n}");
        // Its largest gap is three half spacings, polar's one spacing.
        let gap = isocaster::stability::largest_gap(half);
        assert!((gap - 3.0 * PI / n as f64).abs() < 1e-12, "{n}: gap {gap}");
        for t in [0.25, 0.5, 0.75] {
            let mid: Vec<f64> = polar
                .iter()
                .zip(half)
                .map(|(a, b)| a + t * (b - a))
                .collect();
            for k in (2..n).step_by(2) {
                let s = modulus(harmonic(&mid, k));
                assert!(s < 1e-12, "{n} at {t}: |S_{k}| = {s}");
            }
            // S_n = (n/2) (1 + exp(j n (pi + t pi / n))) along the segment.
            let sn = modulus(harmonic(&mid, n));
            let want = n as f64 * (0.5 * t * PI).cos().abs();
            assert!((sn - want).abs() < 1e-12, "{n} at {t}: |S_n| = {sn}");
        }
    }
    assert!(isotropic_placements(0).is_empty());
    assert_eq!(isotropic_placements(2), vec![vec![0.0, PI]]);
}

/// Why the half-turned placement is a seed: the translational metric in
/// the heading pattern sees the even harmonics only, since a wheel moved by
/// `pi` (to the other side of the centre) adds the same matrix at every
/// heading. The objective does not move; the stability margin does.
#[test]
fn a_wheel_moved_by_half_a_turn_leaves_the_translational_objective() {
    let path = root().join("problems/free-placement.json");
    let mut pf = spec::read(&path).unwrap();
    pf.wheels.count = 5;
    pf.variables = None;
    pf.solver = None;
    let angles = [0.0, 77.0, 131.0, 200.0, 290.0];
    let eval = |deg: &[f64]| {
        let mut pf = pf.clone();
        pf.wheels.placement = spec::Placement::AnglesDeg(deg.to_vec());
        let d = pf.validate(&path).unwrap();
        isocaster::evaluate::evaluate_design(&d)
    };
    let a = eval(&angles);
    for i in 0..angles.len() {
        let mut moved = angles;
        moved[i] += 180.0;
        let b = eval(&moved);
        let (fa, fb) = (a.metrics.objective, b.metrics.objective);
        assert!((fa - fb).abs() <= 1e-13 * fa, "wheel {i}: {fa} vs {fb}");
        assert!(
            (a.stability_margin - b.stability_margin).abs() > 0.1,
            "wheel {i}: the margin should move"
        );
    }
    // A quarter turn does move it.
    let mut moved = angles;
    moved[1] += 90.0;
    let c = eval(&moved);
    assert!((c.metrics.objective - a.metrics.objective).abs() > 1e-4);
}

/// The default job of every wheel count from 3 to 7 on each of `seeds`
/// reaches the best known optimum to 1e-9 relative.
fn default_reaches_the_best_known_optimum(seeds: &[u64]) {
    let mut failures = Vec::new();
    for wheels in 3..=7 {
        for &seed in seeds {
            let (job, res) = family_job(wheels, seed, None);
            let g = gap(wheels, &job, &res);
            println!("{wheels} wheels, seed {seed}: {g:e} from the best known");
            if g.abs() > 1e-9 {
                failures.push(format!("{wheels} wheels, seed {seed}: {g:e}"));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The default job reaches the best known optimum on several seeds (before
/// the isotropic seeds, five, six and seven wheels missed it on these by
/// up to 4.2e-5, 1.4e-5 and 1.8e-5 relative).
#[test]
fn free_placement_reaches_the_best_known_optimum_on_every_seed() {
    default_reaches_the_best_known_optimum(&[0, 1, 7]);
}

/// The swarm's stopping rule (`solver.patience`, default 30) does not
/// decide the answer: a settled stop and a swarm run to its last iteration
/// (`patience: 0`) reach the same best known optimum (1e-9), and the stop
/// still saves evaluations.
#[test]
fn the_stopping_rule_does_not_decide_the_free_placement_optimum() {
    let mut failures = Vec::new();
    for wheels in 3..=7 {
        let (job, settled) = family_job(wheels, 1, None);
        let (_, full) = family_job(wheels, 1, Some(0));
        for (what, res) in [("settled", &settled), ("patience 0", &full)] {
            let g = gap(wheels, &job, res);
            if g.abs() > 1e-9 {
                failures.push(format!(
                    "{wheels} wheels, {what}: {g:e} from the best known"
                ));
            }
        }
        assert!(
            settled.evaluations < full.evaluations,
            "{wheels} wheels: {} evaluations settled vs {} in full",
            settled.evaluations,
            full.evaluations
        );
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// More seeds than the default test's (the nine and two more).
/// Run with `cargo test --release --test it -- placement:: --ignored`.
#[test]
#[ignore]
fn free_placement_reaches_the_best_known_optimum_on_more_seeds() {
    default_reaches_the_best_known_optimum(&[2, 3, 4, 5, 6, 8, 11, 42]);
}

/// The long search behind tests/free_placement_optima.json: 48 starts of
/// 600 iterations, the swarm never stopped early. Prints each optimum; no
/// start may beat the fixture (it would be stale) and the best must match
/// it to 1e-9. Run with `--ignored` (minutes).
#[test]
#[ignore]
fn long_search_matches_the_free_placement_fixture() {
    let mut failures = Vec::new();
    for wheels in 3..=7 {
        let (job, res) = family_job_with(wheels, |s| {
            s.seed = 7;
            s.restarts = Some(48);
            s.iterations = Some(600);
            s.patience = Some(0);
        });
        let d = job.design_at(&res.best().x);
        let g = gap(wheels, &job, &res);
        println!(
            "{wheels} wheels: objective {:.13} ({g:e} from the fixture), b {}, r {}, m3 {}, angles {:?}",
            res.best().assessment.objective,
            d.caster.b,
            d.caster.r,
            d.caster.m3,
            d.angles_deg()
        );
        if g.abs() > 1e-9 || g < -1e-12 {
            failures.push(format!("{wheels} wheels: {g:e} from the fixture"));
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

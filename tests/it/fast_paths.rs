//! The objective's fast paths (issue 13) against the straightforward
//! reference: every `kappa_k` of `objective::evaluate_model` agrees with the
//! textbook `Lambda_aug` of `kappa_reference_model` to 1e-12 relative, for
//! random designs of both models, placements on and off the sample grid
//! (mirror pairs among them), both steering patterns and both metrics; the
//! AVX2 build and the baseline build give bit-identical results; and the
//! arrowhead eigenvalue solver of the `full` metric agrees with nalgebra's
//! on matrices built to be hard for it (clustered and repeated eigenvalues).

use std::f64::consts::TAU;

use isocaster::linalg::{Arrowhead, Sym3};
use isocaster::model::{CasterParams, polar_angles};
use isocaster::objective::{
    self, InertiaModel, Metric, ObjectiveConfig, Steering, Workspace, kappa_reference_model,
};
use isocaster::physical::MotorRotors;
use isocaster::spec::PhysicalSpec;
use nalgebra::{Matrix3, Rotation3, Vector3};
use proptest::prelude::*;

use crate::math::design;
use crate::physical::{Rng, random_caster, random_motors, random_physical, scaled_physical};

/// Where the wheels go.
#[derive(Clone, Copy, Debug)]
enum Placement {
    /// `2 pi i / N`: on the grid when `N` divides `K`, mirror pairs otherwise.
    Polar,
    /// Polar, turned by an angle off the grid.
    Turned,
    /// Anywhere.
    Random,
    /// On grid angles.
    OnGrid,
    /// Pairs `beta`, `a_m - beta` (mirror images about a grid angle) off the grid.
    Mirrored,
}

fn betas(kind: Placement, n: usize, k: usize, r: &[f64], m: &[usize]) -> Vec<f64> {
    let grid = |j: usize| TAU * (j % k) as f64 / k as f64;
    match kind {
        Placement::Polar => polar_angles(n),
        Placement::Turned => polar_angles(n).iter().map(|b| b + r[0]).collect(),
        Placement::Random => r[..n].to_vec(),
        Placement::OnGrid => m[..n].iter().map(|&j| grid(j)).collect(),
        Placement::Mirrored => (0..n)
            .map(|i| {
                let b = r[i / 2];
                if i % 2 == 0 { b } else { grid(m[i / 2]) - b }
            })
            .collect(),
    }
}

fn rel(a: f64, b: f64) -> f64 {
    if a == b { 0.0 } else { (a - b).abs() / b.abs() }
}

/// Whether the sample loops' AVX2 build can run here.
fn cpu_has_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Evaluates `model` at `betas`, checks every sample against the reference
/// to 1e-12 and the baseline (no AVX2) build bit for bit.
fn check(
    p: &CasterParams,
    betas: &[f64],
    cfg: &ObjectiveConfig,
    model: &InertiaModel,
) -> Result<(), TestCaseError> {
    let mut ws = Workspace::new(cfg.samples);
    let v = objective::evaluate_model(p, betas, cfg, model, &mut ws);
    let kap = ws.kappas().to_vec();
    let mut base = Workspace::new(cfg.samples);
    base.set_vector_extensions(false);
    let vb = objective::evaluate_model(p, betas, cfg, model, &mut base);
    // The two builds ran: AVX2 where the CPU has it, then the baseline.
    prop_assert_eq!(ws.ran_avx2(), cpu_has_avx2());
    prop_assert!(!base.ran_avx2());
    prop_assert_eq!(v, vb);
    prop_assert_eq!(base.kappas(), &kap[..]);
    // The error bound of `full` also carries `|A| (k_xy + k_z / L)^2`,
    // large against the matrix at the small-`b`, small-`r` corner of the
    // domain, where it refines well-conditioned samples too (by design):
    // `full` is held to the fast path by `ordinary_designs_stay_on_the_fast_path`.
    let ordinary = |kappa: f64| kappa < ORDINARY && cfg.metric == Metric::TRANSLATIONAL;
    for (q, &x) in kap.iter().enumerate() {
        let r = kappa_reference_model(p, betas, cfg, model, cfg.angle(q));
        prop_assert!(
            rel(x, r) <= 1e-12,
            "betas {betas:?} sample {q}: fast {x} vs reference {r} ({:e})",
            rel(x, r)
        );
        // An ordinary sample stays on the fast path: a broken table, series
        // or sample loop must fail here rather than hide behind the double-double
        // refinement, which would get it right slowly.
        if ordinary(r) {
            prop_assert!(
                !ws.refined_at(q),
                "betas {betas:?} sample {q} (kappa {r}) refined"
            );
            prop_assert!(!base.refined_at(q));
        }
    }
    Ok(())
}

/// A condition number below which a sample is ordinary: the fast path's
/// error bound vouches for it (it refines only where `kappa` nears
/// `TOLERANCE / f64::EPSILON`, some 1e5 and above).
const ORDINARY: f64 = 1e3;

fn config(metric: Metric, steering: Steering, k: usize, length: Option<f64>) -> ObjectiveConfig {
    ObjectiveConfig {
        metric,
        steering,
        samples: k,
        w_max: 0.3,
        w_mean: 0.7,
        characteristic_length: length,
    }
}

const PLACEMENTS: [Placement; 5] = [
    Placement::Polar,
    Placement::Turned,
    Placement::Random,
    Placement::OnGrid,
    Placement::Mirrored,
];

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// The thesis model over the ranges of Table 4.1.
    #[test]
    fn thesis_fast_paths_match_reference(
        p in design(),
        n in 2usize..=8,
        kind in prop::sample::select(PLACEMENTS.to_vec()),
        r in prop::collection::vec(0.0..TAU, 8),
        m in prop::collection::vec(0usize..360, 8),
        k in prop::sample::select(vec![1usize, 7, 36, 360]),
        steering in prop::sample::select(vec![Steering::Heading, Steering::Common]),
        metric in prop::sample::select(vec![Metric::TRANSLATIONAL, Metric::FULL]),
        length in prop::option::of(0.05..1.0f64),
    ) {
        let b = betas(kind, n, k, &r, &m);
        check(&p, &b, &config(metric, steering, k, length), &InertiaModel::Thesis)?;
    }

    /// The physical model with random chassis, fork, wheel and rotors.
    #[test]
    fn physical_fast_paths_match_reference(
        seed in 1u64..u64::MAX,
        n in 2usize..=8,
        kind in prop::sample::select(PLACEMENTS.to_vec()),
        r in prop::collection::vec(0.0..TAU, 8),
        m in prop::collection::vec(0usize..360, 8),
        k in prop::sample::select(vec![1usize, 7, 36, 360]),
        steering in prop::sample::select(vec![Steering::Heading, Steering::Common]),
        metric in prop::sample::select(vec![Metric::TRANSLATIONAL, Metric::FULL]),
        length in prop::option::of(0.05..1.0f64),
    ) {
        let mut rng = Rng(seed);
        let p = random_caster(&mut rng);
        let (_, physical) = random_physical(&mut rng);
        let motors = random_motors(&mut rng);
        let model = InertiaModel::Physical { physical, motors };
        let b = betas(kind, n, k, &r, &m);
        check(&p, &b, &config(metric, steering, k, length), &model)?;
    }

    /// The arrowhead solver against nalgebra on `Q diag(l) Q^T` with the
    /// eigenvalues clustered, repeated or spread over nine decades, and the
    /// eigenvectors anywhere (or on the axes).
    #[test]
    fn arrowhead_extremes_match_nalgebra(
        l0 in 1e-3..1e3f64,
        shape in 0usize..6,
        spread in prop::collection::vec(0.0..1.0f64, 3),
        axis in prop::collection::vec(-1.0..1.0f64, 3),
        angle in 0.0..TAU,
    ) {
        let l = match shape {
            0 => [l0, l0, l0],
            1 => [l0, l0, l0 * (1.0 + 10.0 * spread[0])],
            2 => [l0, l0 * (1.0 + 10.0 * spread[0]), l0 * (1.0 + 10.0 * spread[0])],
            3 => [l0, l0 * (1.0 + 1e-9 * spread[0]), l0 * (1.0 + 2e-9 * spread[1])],
            4 => [l0, l0 * 10f64.powf(9.0 * spread[0]), l0 * 10f64.powf(9.0 * spread[1])],
            _ => [l0 * (1.0 + spread[0]), l0 * (1.0 + spread[1]), l0 * (1.0 + spread[2])],
        };
        let dir = Vector3::new(axis[0], axis[1], axis[2]);
        let q = if dir.norm() > 1e-3 && shape != 5 {
            Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(dir), angle).into_inner()
        } else {
            Matrix3::identity()
        };
        let a = q * Matrix3::from_diagonal(&Vector3::from(l)) * q.transpose();
        let a = (a + a.transpose()) * 0.5;
        let want = a.symmetric_eigenvalues();
        let (wmin, wmax) = (want.min(), want.max());
        let (lo, hi) = Arrowhead::of(&Sym3::from_matrix(&a))
            .extreme_eigenvalues(200)
            .expect("settles");
        let scale = wmax.abs();
        prop_assert!((lo - wmin).abs() <= 1e-14 * scale, "min {lo} vs {wmin} of {l:?}");
        prop_assert!((hi - wmax).abs() <= 1e-14 * scale, "max {hi} vs {wmax} of {l:?}");
    }
}

/// Exact cases: a diagonal matrix, a translational block `m0 I` (the
/// `common` pattern's isotropy), and a hand-solved arrowhead.
#[test]
fn arrowhead_exact_cases() {
    let d = Sym3 {
        xx: 3.5,
        yy: 1.25,
        zz: 7.0,
        ..Sym3::default()
    };
    assert_eq!(Arrowhead::of(&d).extreme_eigenvalues(8), Some((1.25, 7.0)));
    // [[m0, 0, a], [0, m0, b], [a, b, z]]: m0 and the eigenvalues of
    // [[m0, |q|], [|q|, z]]; the bounds are exact, Newton does not move.
    let (m0, a, b, z) = (2.5, 0.3, 0.4, 1.75);
    let iso = Sym3 {
        xx: m0,
        yy: m0,
        xz: a,
        yz: b,
        zz: z,
        xy: 0.0,
    };
    let qn: f64 = (a * a + b * b).sqrt();
    let mid = 0.5 * (m0 + z);
    let half = ((0.5 * (m0 - z)).powi(2) + qn * qn).sqrt();
    let (lo, hi) = Arrowhead::of(&iso).extreme_eigenvalues(8).unwrap();
    assert!((lo - (mid - half)).abs() <= 4.0 * f64::EPSILON * hi);
    assert!((hi - (mid + half)).abs() <= 4.0 * f64::EPSILON * hi);
    let w = Arrowhead::of(&iso);
    assert_eq!((w.d1, w.d2), (m0, m0));
    assert_eq!(w.bounds(), (lo, hi));
    // Not finite: no answer (the objective then falls back to Jacobi).
    let nan = Sym3 { xx: f64::NAN, ..d };
    assert_eq!(Arrowhead::of(&nan).extreme_eigenvalues(8), None);
}

/// Mirror pairs are found only where they are exact: a pair mirrored about
/// a grid angle and the same pair moved off it by 1e-9 rad both agree with
/// the reference (the second is evaluated wheel by wheel).
#[test]
fn mirror_pairs_on_and_off() {
    let p = CasterParams::thesis();
    let k = 360;
    for shift in [0.0, 1e-9, 3e-7] {
        let b0 = 0.4321;
        let m = 97;
        let betas = [b0, TAU * m as f64 / k as f64 - b0 + shift, 2.0, 4.4];
        for metric in [Metric::TRANSLATIONAL, Metric::FULL] {
            check(
                &p,
                &betas,
                &config(metric, Steering::Heading, k, None),
                &InertiaModel::Thesis,
            )
            .unwrap();
        }
    }
}

/// Ordinary designs of both models (the middle of the domain, polar,
/// turned and random placements, both steering patterns and metrics) stay
/// on the fast path: no sample is recomputed in double-double, and the
/// Newton iteration of `full` falls back to Jacobi for at most 5 % of the
/// samples of an evaluation (those with nearly repeated eigenvalues, where
/// Newton converges slowly: 6 samples of the 800 evaluations). A broken table, series,
/// sample loop or Newton step then fails here instead of hiding behind the
/// exact fallbacks, which would get every value right, slowly.
#[test]
fn ordinary_designs_stay_on_the_fast_path() {
    let mut rng = Rng(0x5eed_f00d);
    let mut jacobi = 0;
    for case in 0..200 {
        let mut p = random_caster(&mut rng);
        p.b = rng.uniform(0.03, 0.09);
        p.m3 = rng.uniform(10.0, 50.0);
        let n = 3 + case % 4;
        let placement = [Placement::Polar, Placement::Turned, Placement::Random][case % 3];
        let r: Vec<f64> = (0..8).map(|_| rng.uniform(0.0, TAU)).collect();
        let model = if case % 2 == 0 {
            InertiaModel::Thesis
        } else {
            let (_, physical) = random_physical(&mut rng);
            InertiaModel::Physical {
                physical,
                motors: random_motors(&mut rng),
            }
        };
        let k = [36, 360][case / 2 % 2];
        let b = betas(placement, n, k, &r, &[]);
        for steering in [Steering::Heading, Steering::Common] {
            for metric in [Metric::TRANSLATIONAL, Metric::FULL] {
                let cfg = config(metric, steering, k, None);
                let mut ws = Workspace::new(k);
                objective::evaluate_model(&p, &b, &cfg, &model, &mut ws);
                let what = format!("case {case} {metric:?} {steering:?} {p:?} at {b:?}");
                assert_eq!(ws.refined(), 0, "{what}");
                assert!(20 * ws.jacobi() <= k, "{} Jacobi: {what}", ws.jacobi());
                jacobi += ws.jacobi();
                for (q, &x) in ws.kappas().iter().enumerate() {
                    let r = kappa_reference_model(&p, &b, &cfg, &model, cfg.angle(q));
                    assert!(rel(x, r) <= 1e-12, "sample {q}: {x} vs {r}, {what}");
                }
            }
        }
    }
    // Some do fall back (the fallback is exercised, and its values are
    // checked above with the rest), few.
    assert!(
        (1..=10).contains(&jacobi),
        "{jacobi} samples solved by Jacobi"
    );
}

/// A small, light base (a desk robot: 4 mm offset, 12 mm wheels, grams of
/// mass, so every eigenvalue of `Lambda_aug` is well under 1 kg) stays on
/// the fast path under both metrics: the error bound scales with the
/// matrices, not with an absolute floor, and under `full` the cancellation
/// term bounds each column of `E_J^-1` by its own entries (with one bound
/// for all, `1 / b` = 250 1/m stood for the dimensionless `z` column too,
/// and every sample of this base was recomputed in double-double).
#[test]
fn a_small_light_base_stays_on_the_fast_path() {
    let p = CasterParams {
        b: 0.004,
        r: 0.012,
        h: 0.06,
        t: 0.004,
        w: 0.008,
        m1: 0.011,
        m2: 0.007,
        m3: 0.09,
    };
    let model = InertiaModel::Thesis;
    for n in [3, 4, 5] {
        let b = isocaster::model::polar_angles(n);
        for steering in [Steering::Heading, Steering::Common] {
            for metric in [Metric::TRANSLATIONAL, Metric::FULL] {
                let cfg = config(metric, steering, 36, None);
                let mut ws = Workspace::new(36);
                objective::evaluate_model(&p, &b, &cfg, &model, &mut ws);
                let what = format!("{n} wheels {metric:?} {steering:?}");
                assert_eq!(ws.refined(), 0, "{what}");
                for (q, &x) in ws.kappas().iter().enumerate() {
                    let r = kappa_reference_model(&p, &b, &cfg, &model, cfg.angle(q));
                    assert!(rel(x, r) <= 1e-12, "sample {q}: {x} vs {r}, {what}");
                }
            }
        }
    }
}

/// The fast path's error bound (`Workspace::error_bound`) bounds entries of
/// `Lambda` [kg], so it has their units: with every mass and inertia times
/// 4 it is exactly 4 times as large (a power of two scales every rounding
/// exactly), in both models and under both metrics; with every length and
/// `L` times `s` (and so every inertia times `s^2`), the entries in kg are
/// unchanged and so is the bound, under either metric. `s = 8` puts `b + h`
/// above 1 m, where the `z` column of `E_J^-1` (no unit) outgrows the `x`,
/// `y` columns [1/m]: one bound for all columns (as the translational
/// metric had) changes with the unit of length there, 5.5 times here. The
/// fast path's values scale exactly too, so its accuracy, checked at
/// `s = 1`, is the same at every `s`. `N` wheels on the grid carry `N` times one wheel's
/// rounding (the thesis model, whose bound has no constant part). After
/// `evaluate_exact_model` there is none.
#[test]
fn the_error_bound_has_the_units_of_lambda() {
    let mut rng = Rng(0xb0_0d);
    let bound = |p: &CasterParams, b: &[f64], cfg: &ObjectiveConfig, model: &InertiaModel| {
        let mut ws = Workspace::new(cfg.samples);
        objective::evaluate_model(p, b, cfg, model, &mut ws);
        let e = ws.error_bound();
        objective::evaluate_exact_model(p, b, cfg, model, &mut ws);
        assert!(ws.error_bound().is_nan());
        e
    };
    // The physical model with its masses times `m` and lengths times `s`.
    let scaled = |spec: &PhysicalSpec, motors: &MotorRotors, m: f64, s: f64| {
        let mut motors = *motors;
        motors.drive_inertia *= m * s * s;
        motors.steer_inertia *= m * s * s;
        InertiaModel::Physical {
            physical: scaled_physical(spec, m, s).validate().expect("valid"),
            motors,
        }
    };
    for case in 0..12 {
        let mut p = random_caster(&mut rng);
        // A base share, so that no term of the bound is zero (a mutant
        // that drops a term keeps the units).
        p.m3 = rng.uniform(5.0, 40.0);
        let mut heavy = p;
        (heavy.m1, heavy.m2, heavy.m3) = (4.0 * p.m1, 4.0 * p.m2, 4.0 * p.m3);
        let (spec, physical) = random_physical(&mut rng);
        let motors = random_motors(&mut rng);
        let thesis = InertiaModel::Thesis;
        let phys = InertiaModel::Physical { physical, motors };
        let phys_heavy = scaled(&spec, &motors, 4.0, 1.0);
        let k = 36;
        let n = 3 + case % 3;
        let mut b = polar_angles(n);
        if case % 2 == 1 {
            b[1] += 0.2345; // off the grid
        }
        for metric in [Metric::TRANSLATIONAL, Metric::FULL] {
            for steering in [Steering::Heading, Steering::Common] {
                let cfg = config(metric, steering, k, Some(0.37));
                let what = format!("case {case} {metric:?} {steering:?}");
                let e = bound(&p, &b, &cfg, &thesis);
                assert!(e > 0.0 && e < 1e-8, "{e}: {what}");
                assert_eq!(bound(&heavy, &b, &cfg, &thesis), 4.0 * e, "{what}");
                let ep = bound(&p, &b, &cfg, &phys);
                assert!(ep > 0.0 && ep < 1e-8, "{ep}: {what}");
                assert_eq!(bound(&heavy, &b, &cfg, &phys_heavy), 4.0 * ep, "{what}");
                for s in [2.0, 8.0] {
                    let mut large = p;
                    (large.b, large.r, large.h, large.t, large.w) =
                        (s * p.b, s * p.r, s * p.h, s * p.t, s * p.w);
                    let cfg_s = config(metric, steering, k, Some(0.37 * s));
                    let what = format!("{what}, lengths x {s}");
                    assert_eq!(bound(&large, &b, &cfg_s, &thesis), e, "{what}");
                    let (mut w1, mut ws) = (Workspace::new(k), Workspace::new(k));
                    let v1 = objective::evaluate_model(&p, &b, &cfg, &thesis, &mut w1);
                    let vs = objective::evaluate_model(&large, &b, &cfg_s, &thesis, &mut ws);
                    assert_eq!(v1, vs, "{what}");
                    let phys_large = scaled(&spec, &motors, 1.0, s);
                    assert_eq!(bound(&large, &b, &cfg_s, &phys_large), ep, "{what}");
                }
                if case % 2 == 0 {
                    let twice: Vec<f64> = polar_angles(2 * n);
                    assert_eq!(bound(&p, &twice, &cfg, &thesis), 2.0 * e, "{what}");
                }
            }
        }
    }
}

/// `|A|` of the thesis chain: the sum over its nine entries of the largest
/// magnitude over every `phi`, from `A(phi) = A0 + Ac cos phi + As sin phi`
/// (4.2) read off `A` at `0`, `pi` and `pi / 2`.
fn thesis_inertia_norm(p: &CasterParams) -> f64 {
    let at = |phi: f64| isocaster::dynamics::joint_inertia(p, phi);
    let (a0, api, a90) = (
        at(0.0),
        at(std::f64::consts::PI),
        at(std::f64::consts::FRAC_PI_2),
    );
    let mean = (a0 + api) / 2.0;
    let cos = (a0 - api) / 2.0;
    let sin = a90 - mean;
    (mean.abs() + cos.abs() + sin.abs()).sum()
}

/// The fast path's error bound is the sum that `evaluate_model` writes out,
/// term by term, with every term non-zero and of a different size: the
/// thesis's `2 eps n (xx + yy + (xz^2 + yz^2) / zz_min (1 + zz / zz_min) +
/// |A| k_xy^2)` under `translational` and `2 eps n (xx + yy + zz / L^2 +
/// 2 (xz + yz) / L + |A| (k_xy + k_z / L)^2)` under `full`; the physical
/// model's with its series' entries times 16 and the chassis added once.
/// `zz_min` is the smallest `zz` of `Lambda^E` that the loops meet: the
/// grid's when a wheel reads the table (every wheel under `common`), each
/// other wheel's own samples. The units test above cannot see a term
/// subtracted or two multiplied where they should add; this one can. That
/// the bound holds is the business of the agreement tests.
#[test]
fn the_error_bound_is_the_sum_of_its_terms() {
    use isocaster::opspace::{LambdaSeries, ModuleConstants};
    use isocaster::physical::PhysicalLambda;
    let eps2 = 2.0 * f64::EPSILON;
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    let mut rng = Rng(0x7e_57_ab);
    let (k, length) = (36, 0.37);
    let il = 1.0 / length;
    for case in 0..8 {
        let mut p = random_caster(&mut rng);
        p.m3 = rng.uniform(5.0, 40.0);
        let (_, physical) = random_physical(&mut rng);
        let motors = random_motors(&mut rng);
        let n = 3 + case % 3;
        let mut b = polar_angles(n);
        match case % 4 {
            1 => b[1] += 0.2345,
            2 => b.iter_mut().for_each(|x| *x += 0.0123),
            3 => (b[1], b[2]) = (b[1] + 0.2345, b[2] + 0.61),
            _ => {}
        }
        let nf = n as f64;
        let k_xy = (1.0 / p.b).max(1.0 / p.r);
        let k_z = ((p.b + p.h) / p.b).max(p.h / p.r);
        let module = ModuleConstants::new(&p);
        let zz_at = |phi: f64| {
            let (s, c) = phi.sin_cos();
            module.lambda_e(s, c).zz
        };
        let grid = |q: usize| TAU * q as f64 / k as f64;
        let grid_min = (0..k).map(|q| zz_at(grid(q))).fold(f64::INFINITY, f64::min);
        let on_grid = |beta: f64| {
            let m = beta.rem_euclid(TAU) / TAU * k as f64;
            ((m - m.round()) * TAU / k as f64).abs() < 1e-13
        };
        let [xx, yy, zz, xz, yz] = LambdaSeries::new(&module).entry_bounds();
        let a_norm = thesis_inertia_norm(&p);
        let a_phys = physical.joint_inertia(&p, &motors);
        let lambda = PhysicalLambda::new(&p, &a_phys, physical.lambda_chassis());
        let [pxx, pxy, pxz, pyy, pyz, pzz] = lambda.series.entry_bounds();
        let ch = lambda.chassis;
        let ap_norm: f64 = a_phys.iter().flatten().map(|v| v.abs()).sum();
        let models = [
            InertiaModel::Thesis,
            InertiaModel::Physical { physical, motors },
        ];
        for steering in [Steering::Heading, Steering::Common] {
            let zz_min = match steering {
                Steering::Common => grid_min,
                Steering::Heading => {
                    let own = b
                        .iter()
                        .filter(|&&x| !on_grid(x))
                        .flat_map(|&beta| (0..k).map(move |q| grid(q) - beta));
                    let table = if b.iter().any(|&x| on_grid(x)) {
                        grid_min
                    } else {
                        f64::INFINITY
                    };
                    own.map(zz_at).fold(table, f64::min)
                }
            };
            assert!(zz_min < zz, "case {case}: zz_min {zz_min} vs bound {zz}");
            for metric in [Metric::TRANSLATIONAL, Metric::FULL] {
                let expected = match metric {
                    Metric::TRANSLATIONAL => [
                        eps2 * nf
                            * (xx
                                + yy
                                + (xz * xz + yz * yz) / zz_min * (1.0 + zz / zz_min)
                                + a_norm * k_xy * k_xy),
                        eps2 * (nf * (16.0 * (pxx + pyy + 2.0 * pxy) + ap_norm * k_xy * k_xy)
                            + ch.xx.abs()
                            + ch.yy.abs()),
                    ],
                    _ => [
                        eps2 * nf
                            * (xx
                                + yy
                                + zz * il * il
                                + 2.0 * (xz + yz) * il
                                + a_norm * (k_xy + k_z * il).powi(2)),
                        eps2 * (nf
                            * (16.0
                                * (pxx
                                    + pyy
                                    + 2.0 * pxy
                                    + pzz * il * il
                                    + 2.0 * (pxz + pyz) * il)
                                + ap_norm * (k_xy + k_z * il).powi(2))
                            + ch.xx.abs()
                            + ch.yy.abs()
                            + ch.zz.abs() * il * il
                            + 2.0 * (ch.xz.abs() + ch.yz.abs()) * il),
                    ],
                };
                let cfg = config(metric, steering, k, Some(length));
                for (model, want) in models.iter().zip(expected) {
                    let mut ws = Workspace::new(k);
                    objective::evaluate_model(&p, &b, &cfg, model, &mut ws);
                    let got = ws.error_bound();
                    assert!(
                        rel(got, want) < 1e-12,
                        "case {case} {metric:?} {steering:?} {model:?}: {got} vs {want}"
                    );
                }
            }
        }
    }
}

/// A wheel a little off a grid angle is computed where it is, not at the
/// grid angle: only the rounding of a placement (below 1e-13 rad) reads the
/// grid's table. Snapping within 1e-9 of a turn (6e-9 rad), as the loops
/// once did, was 5.8e-10 relative off the reference on the thesis base.
#[test]
fn a_wheel_near_the_grid_is_computed_where_it_is() {
    let mut rng = Rng(0x9e1d);
    let k = 360;
    let cfg = config(Metric::TRANSLATIONAL, Steering::Heading, k, None);
    let mut designs = vec![CasterParams::thesis()];
    designs.extend((0..3).map(|_| random_caster(&mut rng)));
    for p in &designs {
        for d in [-6e-9, -2e-10, 3e-12, 4e-11, 1e-9, 6e-9] {
            let mut b = polar_angles(4);
            b[0] += d;
            b[2] -= 0.5 * d;
            let mut ws = Workspace::new(k);
            objective::evaluate(p, &b, &cfg, &mut ws);
            assert_eq!(ws.refined(), 0, "{d:e}");
            for q in 0..k {
                let want = kappa_reference_model(p, &b, &cfg, &InertiaModel::Thesis, cfg.angle(q));
                let got = ws.kappas()[q];
                assert!(
                    (got - want).abs() <= 1e-12 * want,
                    "d {d:e} sample {q}: {got} vs {want}"
                );
            }
        }
    }
}

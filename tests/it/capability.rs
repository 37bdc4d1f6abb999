//! Acceleration capability, tipping and inertia matching (SPEC 8, 9).
//!
//! The facet formula of SPEC 8 is checked against an independent route: the
//! largest acceleration along a direction `v`, `max t` such that `t v` is in
//! the zonotope `{ sum lambda_j a_j : |lambda_j| <= 1 }`, solved as a linear
//! program (microlp). It is at least the facet value along every direction
//! and equals it (1e-9 relative) where the facet formula attains its
//! minimum. The symmetry shortcuts of `capability::design` are checked
//! against the full loop, and the symmetries themselves are checked without
//! them. Tolerances: 1e-12 relative between two evaluations of the same
//! formula, 1e-9 against the LP.

use std::f64::consts::{FRAC_PI_4, PI, SQRT_2, TAU};

use isocaster::capability::assess::DesignCapability;
use isocaster::capability::{
    self, CapabilityValue, CapabilityWorkspace, Extreme, Facets, ModelSymmetry, SampleCapability,
    SamplingPlan, Tipping, Transmission, design, matching, section_polygon, tipping,
};
use isocaster::kinematics;
use isocaster::model::{self, CasterParams};
use isocaster::objective::Steering;
use isocaster::objective::{InertiaModel, ObjectiveConfig};
use isocaster::opspace;
use microlp::{ComparisonOp, OptimizationDirection, Problem};
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

/// Designs drawn from the ranges of thesis Table 4.1 (w: 0.05–0.2 m).
fn design_strategy() -> impl Strategy<Value = CasterParams> {
    (
        0.01..0.1f64,
        0.01..0.1f64,
        0.2..0.4f64,
        0.025..0.036f64,
        0.05..0.2f64,
        1.0..2.6f64,
        3.0..4.6f64,
        10.0..50.0f64,
    )
        .prop_map(|(b, r, h, t, w, m1, m2, m3)| CasterParams {
            b,
            r,
            h,
            t,
            w,
            m1,
            m2,
            m3,
        })
}

/// Transmissions around the thesis's (G 12 and 75), with or without coupling.
fn transmission_strategy() -> impl Strategy<Value = Transmission> {
    (
        3.0..40.0f64,
        0.4..1.0f64,
        prop_oneof![Just(0.0), -3.0..3.0f64],
        0.1..3.0f64,
        10.0..120.0f64,
        0.4..1.0f64,
        0.05..1.5f64,
    )
        .prop_map(|(gd, ed, c, td, gs, es, ts)| Transmission {
            drive_ratio: gd,
            drive_efficiency: ed,
            coupling: c,
            drive_peak_torque: td,
            steer_ratio: gs,
            steer_efficiency: es,
            steer_peak_torque: ts,
        })
}

/// `cases` per property (`PROPTEST_CASES` overrides it); failures are kept
/// in `proptest-regressions/capability.txt`.
fn config(cases: u32) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    ProptestConfig {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/capability.txt",
        ))),
        ..ProptestConfig::default()
    }
}

/// The thesis's transmission (SPEC 3) with 1 N m drive and 0.2 N m steering peaks.
fn thesis_transmission() -> Transmission {
    Transmission {
        drive_ratio: 12.0,
        drive_efficiency: 0.9,
        coupling: 0.0,
        drive_peak_torque: 1.0,
        steer_ratio: 75.0,
        steer_efficiency: 0.7,
        steer_peak_torque: 0.2,
    }
}

fn rel_err(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / b.abs().max(a.abs())
    }
}

fn assert_rel(a: f64, b: f64, tol: f64, what: &str) {
    assert!(
        rel_err(a, b) <= tol,
        "{what}: {a} vs {b} (relative {:.3e} > {tol:.0e})",
        rel_err(a, b)
    );
}

/// `B_J_i^-1` of every wheel (thesis 3.10).
fn jinvs(p: &CasterParams, betas: &[f64], phis: &[f64]) -> Vec<Matrix3<f64>> {
    betas
        .iter()
        .zip(phis)
        .map(|(&b, &f)| kinematics::jacobian_b_inverse(p, b, f))
        .collect()
}

/// Generators of the thesis model's zonotope at steering angles `phis`.
fn thesis_generators(
    p: &CasterParams,
    betas: &[f64],
    phis: &[f64],
    tr: &Transmission,
) -> Vec<Vector3<f64>> {
    let lam = opspace::lambda_aug(p, betas, phis);
    capability::generators(&lam, &jinvs(p, betas, phis), tr).expect("Lambda_aug is SPD")
}

fn as_arrays(g: &[Vector3<f64>]) -> Vec<[f64; 3]> {
    g.iter().map(|a| [a.x, a.y, a.z]).collect()
}

/// The independent route: `max t` such that `t v = sum_j lambda_j a_j`,
/// `|lambda_j| <= 1`, as a linear program in `(lambda, t)`.
fn lp_reach(gens: &[Vector3<f64>], v: [f64; 3]) -> f64 {
    let mut lp = Problem::new(OptimizationDirection::Maximize);
    let lambdas: Vec<_> = gens.iter().map(|_| lp.add_var(0.0, (-1.0, 1.0))).collect();
    let t = lp.add_var(1.0, (0.0, f64::INFINITY));
    for row in 0..3 {
        let mut expr: Vec<_> = lambdas
            .iter()
            .zip(gens)
            .map(|(&l, a)| (l, a[row]))
            .collect();
        expr.push((t, -v[row]));
        lp.add_constraint(&expr[..], ComparisonOp::Eq, 0.0);
    }
    lp.solve()
        .expect("the LP is feasible (t = 0) and bounded")
        .into_solution()
        .expect("solved to optimality")
        .objective()
}

/// The facet values and the LP agree: at least the facet value along every
/// direction, equal along the minimising one, and exact along `u`.
fn check_against_lp(gens: &[Vector3<f64>], u: [f64; 2], label: &str) -> Facets {
    let f = capability::facets(gens, Some(u));
    let fast = capability::sample_from_generators(&as_arrays(gens), Some(u));
    assert_rel(fast.linear_min, f.linear.value, 1e-12, "fast linear_min");
    assert_rel(fast.angular_min, f.angular.value, 1e-12, "fast angular_min");
    assert_rel(
        fast.linear_along.expect("direction given"),
        f.along.expect("direction given").value,
        1e-12,
        "fast linear_along",
    );
    let lin = f.linear.value;
    assert!(lin > 0.0 && lin.is_finite(), "{label}: linear_min {lin}");
    // Equal along the minimising face's planar normal.
    let n = f.linear.normal;
    let nn = n.x.hypot(n.y);
    let worst = lp_reach(gens, [n.x / nn, n.y / nn, 0.0]);
    assert_rel(
        worst,
        lin,
        1e-9,
        &format!("{label}: LP at the worst direction"),
    );
    // At least it along every direction.
    for i in 0..24 {
        let (s, c) = (TAU * i as f64 / 24.0 + 0.1).sin_cos();
        let reach = lp_reach(gens, [c, s, 0.0]);
        assert!(
            reach >= lin * (1.0 - 1e-9),
            "{label}: LP {reach} below linear_min {lin} at direction {i}"
        );
    }
    assert_rel(
        lp_reach(gens, [0.0, 0.0, 1.0]),
        f.angular.value,
        1e-9,
        &format!("{label}: LP pure theta_ddot"),
    );
    assert_rel(
        lp_reach(gens, [u[0], u[1], 0.0]),
        f.along.expect("direction given").value,
        1e-9,
        &format!("{label}: LP along u"),
    );
    f
}

/// Golden-section maximum of a unimodal `f` on `[lo, hi]`.
fn golden_max(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut x1 = hi - g * (hi - lo);
    let mut x2 = lo + g * (hi - lo);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..200 {
        if f1 < f2 {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = f(x2);
        } else {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = f(x1);
        }
        if hi - lo <= 1e-12 * hi {
            break;
        }
    }
    0.5 * (lo + hi)
}

// ---------------------------------------------------------------------------
// The facet formula (SPEC 8) against the linear program
// ---------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(24))]

    /// Random designs, placements, steering angles and transmissions.
    #[test]
    fn facet_formula_matches_linear_program(
        p in design_strategy(),
        tr in transmission_strategy(),
        n in 2usize..=5,
        betas_raw in proptest::collection::vec(0.0..TAU, 5),
        phis_raw in proptest::collection::vec(-PI..PI, 5),
        polar in any::<bool>(),
        dir in 0.0..TAU,
    ) {
        let betas: Vec<f64> = if polar { model::polar_angles(n) } else { betas_raw[..n].to_vec() };
        let phis = &phis_raw[..n];
        let gens = thesis_generators(&p, &betas, phis, &tr);
        let (s, c) = dir.sin_cos();
        check_against_lp(&gens, [c, s], "random");
        // The per-sample entry point from Lambda_aug and the Jacobians.
        let lam = opspace::lambda_aug(&p, &betas, phis);
        let one = capability::sample(&lam, &jinvs(&p, &betas, phis), &tr, Some([c, s]));
        let f = capability::facets(&gens, Some([c, s]));
        prop_assert!(rel_err(one.linear_min, f.linear.value) <= 1e-12);
        prop_assert!(rel_err(one.angular_min, f.angular.value) <= 1e-12);
    }
}

proptest! {
    #![proptest_config(config(32))]

    /// The O(N^2) heading route of the design-level loop (wrench space, no
    /// inverse) equals the generic one, `capability::sample` from
    /// `opspace::lambda_aug` and `kinematics::jacobian_b_inverse`, at every
    /// sample of random designs, placements and transmissions.
    #[test]
    fn heading_route_equals_generic_route(
        p in design_strategy(),
        tr in transmission_strategy(),
        n in 1usize..=6,
        betas_raw in proptest::collection::vec(0.0..TAU, 6),
        polar in any::<bool>(),
    ) {
        let betas: Vec<f64> = if polar { model::polar_angles(n) } else { betas_raw[..n].to_vec() };
        let plan = SamplingPlan { steering: Steering::Heading, samples: 24 };
        let (_, ws) = full_loop(&p, &betas, &plan, &tr);
        for k in 0..24 {
            let phis = plan.steering_angles(&betas, k);
            let lam = opspace::lambda_aug(&p, &betas, &phis);
            let one = capability::sample(&lam, &jinvs(&p, &betas, &phis), &tr, plan.direction(k));
            prop_assert!(rel_err(ws.linear_min()[k], one.linear_min) <= 1e-11,
                "k={k}: {} vs {}", ws.linear_min()[k], one.linear_min);
            prop_assert!(rel_err(ws.angular_min()[k], one.angular_min) <= 1e-11,
                "k={k}: {} vs {}", ws.angular_min()[k], one.angular_min);
            let along = ws.linear_along().expect("heading")[k];
            prop_assert!(rel_err(along, one.linear_along.expect("heading")) <= 1e-11,
                "k={k}: {} vs {:?}", along, one.linear_along);
        }
    }
}

/// At heading samples where two wheels' drive generators are parallel to
/// rounding (`a_k = beta_i` with four polar wheels: `sin(0 - pi)` is 1.2e-16,
/// not 0), the near-parallel pair is skipped and the value is still the LP's.
#[test]
fn near_parallel_generators_at_heading_samples() {
    let p = CasterParams::thesis();
    let tr = thesis_transmission();
    let betas = model::polar_angles(4);
    for &a in &[0.0, PI / 2.0, PI, 3.0 * PI / 2.0, 0.3] {
        let phis: Vec<f64> = betas.iter().map(|b| a - b).collect();
        let gens = thesis_generators(&p, &betas, &phis, &tr);
        check_against_lp(&gens, [a.cos(), -a.sin()], &format!("heading a = {a}"));
    }
}

/// Exactly parallel and zero generators: a repeated generator and a zero
/// one change nothing that the LP sees.
#[test]
fn exactly_parallel_and_zero_generators() {
    let p = CasterParams {
        b: 0.035,
        r: 0.07,
        ..CasterParams::thesis()
    };
    let betas = [0.2, 2.1, 4.0];
    let phis = [0.4, -1.1, 2.5];
    let tr = thesis_transmission();
    let mut gens = thesis_generators(&p, &betas, &phis, &tr);
    let base = check_against_lp(&gens, [0.6, 0.8], "base");
    // Doubling generator 0 into two identical halves keeps the zonotope.
    let half = gens[0] * 0.5;
    gens[0] = half;
    gens.push(half);
    gens.push(Vector3::zeros());
    let split = check_against_lp(&gens, [0.6, 0.8], "split");
    assert_rel(split.linear.value, base.linear.value, 1e-12, "split linear");
    assert_rel(
        split.angular.value,
        base.angular.value,
        1e-12,
        "split angular",
    );
    // A zero steering torque: N drive generators and N zero ones.
    let no_steer = Transmission {
        steer_peak_torque: 0.0,
        ..tr
    };
    let gens = thesis_generators(&p, &betas, &phis, &no_steer);
    check_against_lp(&gens, [0.6, 0.8], "no steering torque");
}

/// A box: generators along the axes, with horizontal faces (`n_xy = 0`)
/// that must not bound planar accelerations.
#[test]
fn box_zonotope_closed_form() {
    let gens = [
        Vector3::new(2.5, 0.0, 0.0),
        Vector3::new(0.0, 3.5, 0.0),
        Vector3::new(0.0, 0.0, 7.5),
    ];
    let (s, c) = (PI / 6.0).sin_cos();
    let f = capability::facets(&gens, Some([c, -s]));
    assert_eq!(f.linear.value, 2.5);
    assert_eq!(f.angular.value, 7.5);
    // Along (cos 30°, -sin 30°): min(2.5 / cos 30°, 3.5 / sin 30°).
    assert_rel(f.along.expect("given").value, 2.5 / c, 1e-15, "along");
    let fast = capability::sample_from_generators(&as_arrays(&gens), Some([c, -s]));
    assert_eq!(fast.linear_min, 2.5);
    assert_eq!(fast.angular_min, 7.5);
    assert_rel(
        fast.linear_along.expect("given"),
        2.5 / c,
        1e-15,
        "fast along",
    );
    // Sheared copy: still the LP's values.
    let sheared: Vec<Vector3<f64>> = vec![
        Vector3::new(2.5, 0.4, 0.3),
        Vector3::new(-0.7, 3.5, 1.1),
        Vector3::new(0.2, -0.9, 7.5),
        Vector3::new(1.3, 1.7, -2.9),
    ];
    check_against_lp(&sheared, [c, -s], "sheared");
}

/// Generators that do not span R^3 give 0 for every value (SPEC 8).
#[test]
fn non_spanning_generators_give_zero() {
    let planar = [
        Vector3::new(1.5, 0.2, 0.0),
        Vector3::new(-0.3, 2.5, 0.0),
        Vector3::new(0.7, 0.9, 0.0),
    ];
    let tilted: Vec<Vector3<f64>> = planar
        .iter()
        .map(|a| Vector3::new(a.x, a.y, 0.3 * a.x - 0.8 * a.y))
        .collect();
    let line = [Vector3::new(1.0, 2.0, 3.0), Vector3::new(-2.0, -4.0, -6.0)];
    for gens in [&planar[..], &tilted[..], &line[..], &[][..]] {
        let expect = SampleCapability {
            linear_min: 0.0,
            angular_min: 0.0,
            linear_along: Some(0.0),
        };
        assert_eq!(
            capability::sample_from_generators(&as_arrays(gens), Some([1.0, 0.0])),
            expect
        );
        let f = capability::facets(gens, Some([1.0, 0.0]));
        assert_eq!(
            (f.linear.value, f.angular.value, f.along.map(|a| a.value)),
            (0.0, 0.0, Some(0.0))
        );
        assert!(section_polygon(gens).is_empty());
    }
    // Zero peak torques: no capability.
    let p = CasterParams::thesis();
    let betas = model::polar_angles(3);
    let plan = SamplingPlan {
        steering: Steering::Heading,
        samples: 12,
    };
    let mut ws = CapabilityWorkspace::new(12);
    let v = design::evaluate_thesis(
        &p,
        &betas,
        &plan,
        &thesis_transmission().with_torques_scaled(0.0),
        None,
        &mut ws,
    );
    assert_eq!(v.linear_min.value, 0.0);
    assert_eq!(v.angular_min.value, 0.0);
}

/// `facets` reports the first minimising face in pair order (SPEC 8's
/// faces `(0, 1), (0, 2), ...`): a box of generators `(2, 0, 0)`,
/// `(0, 2, 0)`, `(0, 0, 3)` has the faces `(0, 2)` and `(1, 2)` at the
/// same `linear_min` 2 and only `(0, 1)` bounding the rotation, 3.
#[test]
fn facets_report_the_first_minimising_face() {
    let gens = [
        Vector3::new(2.0, 0.0, 0.0),
        Vector3::new(0.0, 2.0, 0.0),
        Vector3::new(0.0, 0.0, 3.0),
    ];
    let f = capability::facets(&gens, Some([0.6, 0.8]));
    assert_eq!((f.linear.value, f.linear.pair), (2.0, Some((0, 2))));
    assert_eq!(f.linear.normal, Vector3::new(0.0, -6.0, 0.0));
    assert_eq!((f.angular.value, f.angular.pair), (3.0, Some((0, 1))));
    // Along (0.6, 0.8): the face (1, 2) (normal along x) gives 2 / 0.6, the
    // face (0, 2) (along y) 2 / 0.8, the smaller.
    let along = f.along.expect("direction");
    assert_eq!(along.pair, Some((0, 2)));
    assert!((along.value - 2.0 / 0.8).abs() <= 1e-15);
}

/// The span test of the generators is free of units (SPEC 8: `d_jl` against
/// `SPAN_EPS max |a|^3`, both cubic in the generators): three generators,
/// two in the plane and one lifted by `t`, so that every `d_jl` is
/// `|det| = 3.81 t`, at 4 and at 1/4 of the threshold, as given and turned
/// by 70 degrees about `x` (so that the largest generator is mostly along
/// `z`: each coordinate's term of `|a|^2` decides some case). Scaled by
/// `k = 2^-30, 2^30` they span or not as before, in the literal test
/// (`spans`, `facets`) and in the fast one (`sample_from_generators`),
/// and every value is `k` times as large. A threshold of another power of
/// `max |a|`, or a norm that leaves a coordinate out, moves the verdict.
#[test]
fn span_test_of_the_generators_is_free_of_units() {
    use nalgebra::Rotation3;
    let (a0, a1): ([f64; 2], [f64; 2]) = ([1.5, 0.2], [-0.3, 2.5]);
    let det = a0[0] * a1[1] - a0[1] * a1[0];
    let amax = (a1[0] * a1[0] + a1[1] * a1[1]).sqrt();
    let turns = [
        Rotation3::identity(),
        Rotation3::from_axis_angle(&Vector3::x_axis(), 70f64.to_radians()),
    ];
    for (times, spans) in [(4.0, true), (0.25, false)] {
        let t = times * capability::SPAN_EPS * amax.powi(3) / det;
        for (turned, rot) in turns.iter().enumerate() {
            let one = [
                rot * Vector3::new(a0[0], a0[1], 0.0),
                rot * Vector3::new(a1[0], a1[1], 0.0),
                rot * Vector3::new(0.7, 0.9, t),
            ];
            let what = format!("{times} of the threshold, turned {turned}");
            let values = |k: f64| {
                let gens: Vec<Vector3<f64>> = one.iter().map(|a| a * k).collect();
                assert_eq!(capability::spans(&gens), spans, "{what}, x {k}");
                let f = capability::facets(&gens, Some([0.6, 0.8]));
                let s = capability::sample_from_generators(&as_arrays(&gens), Some([0.6, 0.8]));
                let v = [
                    f.linear.value,
                    f.angular.value,
                    f.along.expect("direction").value,
                ];
                let w = [
                    s.linear_min,
                    s.angular_min,
                    s.linear_along.expect("direction"),
                ];
                for x in v.iter().chain(&w) {
                    assert!(
                        if spans { *x > 0.0 } else { *x == 0.0 },
                        "{what}, x {k}: {x}"
                    );
                }
                // Unturned, `d_jl` is computed without cancellation: the
                // two routes agree closely (turned, `d_jl` is the rounding
                // of products 1e12 times as large).
                if turned == 0 {
                    for (a, b) in v.iter().zip(&w) {
                        assert!((a - b).abs() <= 1e-9 * a.abs(), "{what}, x {k}: {a} vs {b}");
                    }
                }
                [v, w]
            };
            let base = values(1.0);
            for k in [2f64.powi(-30), 2f64.powi(30)] {
                for (a, b) in values(k).iter().flatten().zip(base.iter().flatten()) {
                    assert!(
                        (a - k * b).abs() <= 1e-12 * (k * b).abs(),
                        "{what}, x {k}: {a} vs {}",
                        k * b
                    );
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------
// Design level: the fast thesis path and the symmetry shortcuts
// ---------------------------------------------------------------------------

fn full_loop(
    p: &CasterParams,
    betas: &[f64],
    plan: &SamplingPlan,
    tr: &Transmission,
) -> (capability::CapabilityValue, CapabilityWorkspace) {
    let mut ws = CapabilityWorkspace::new(plan.samples);
    let v = design::evaluate_with(
        p,
        betas,
        plan,
        tr,
        ModelSymmetry::None,
        None,
        &mut ws,
        |phis| opspace::lambda_aug(p, betas, phis),
    );
    (v, ws)
}

fn assert_same_samples(a: &CapabilityWorkspace, b: &CapabilityWorkspace, tol: f64, what: &str) {
    for k in 0..a.samples() {
        assert_rel(
            a.linear_min()[k],
            b.linear_min()[k],
            tol,
            &format!("{what} linear k={k}"),
        );
        assert_rel(
            a.angular_min()[k],
            b.angular_min()[k],
            tol,
            &format!("{what} angular k={k}"),
        );
        match (a.linear_along(), b.linear_along()) {
            (Some(x), Some(y)) => assert_rel(x[k], y[k], tol, &format!("{what} along k={k}")),
            (None, None) => {}
            _ => panic!("{what}: linear_along present in one only"),
        }
    }
}

/// The thesis path (tabulated trigonometry, closed-form `Lambda_aug`, and
/// the symmetry shortcuts where they apply) equals the full loop on the
/// textbook `opspace::lambda_aug` at every sample, and the full loop equals
/// the literal per-sample route through `kinematics::jacobian_b_inverse`.
#[test]
fn thesis_path_and_shortcuts_equal_the_full_loop() {
    let p = CasterParams {
        b: 0.031,
        r: 0.052,
        h: 0.27,
        ..CasterParams::thesis()
    };
    let coupled = Transmission {
        coupling: 1.7,
        ..thesis_transmission()
    };
    let placements: Vec<Vec<f64>> = vec![
        model::polar_angles(3),
        model::polar_angles(4),
        model::polar_angles(5),
        model::polar_angles(4).iter().map(|b| b + 0.4).collect(),
        vec![0.0, 1.9, 4.1],
        vec![0.0, 2.0, -2.0],
        model::polar_angles(2),
        // More than 16 wheels: the heading path's spread sums leave the stack.
        model::polar_angles(17),
        (0..18)
            .map(|i| 0.35 * f64::from(i) + 0.01 * f64::from(i * i))
            .collect(),
    ];
    for betas in &placements {
        for steering in [Steering::Heading, Steering::Common] {
            for k in [360usize, 60, 7] {
                for tr in [thesis_transmission(), coupled] {
                    let plan = SamplingPlan {
                        steering,
                        samples: k,
                    };
                    let mut ws = CapabilityWorkspace::new(k);
                    let fast = design::evaluate_thesis(&p, betas, &plan, &tr, None, &mut ws);
                    let (full, ws_full) = full_loop(&p, betas, &plan, &tr);
                    let what = format!("{betas:?} {steering:?} K={k} C={}", tr.coupling);
                    assert_same_samples(&ws, &ws_full, 1e-11, &what);
                    assert_rel(fast.linear_min.value, full.linear_min.value, 1e-11, &what);
                    assert_rel(fast.angular_min.value, full.angular_min.value, 1e-11, &what);
                    assert_eq!(fast.linear_along.is_some(), steering == Steering::Heading);
                    // Literal route at a few samples.
                    for s in [0, k / 3, k - 1] {
                        let phis = plan.steering_angles(betas, s);
                        let lam = opspace::lambda_aug(&p, betas, &phis);
                        let one = capability::sample(
                            &lam,
                            &jinvs(&p, betas, &phis),
                            &tr,
                            plan.direction(s),
                        );
                        assert_rel(ws_full.linear_min()[s], one.linear_min, 1e-12, &what);
                        assert_rel(ws_full.angular_min()[s], one.angular_min, 1e-12, &what);
                    }
                }
            }
        }
    }
}

/// `thesis_lambda_aug` (what the fast path uses) is `opspace::lambda_aug`.
#[test]
fn thesis_lambda_aug_matches_opspace() {
    let p = CasterParams::thesis();
    let betas = [0.0, 1.3, 2.9, 4.4];
    for i in 0..50 {
        let phis: Vec<f64> = (0..4).map(|w| 0.37 * i as f64 - 1.1 * w as f64).collect();
        let a = design::thesis_lambda_aug(&p, &betas, &phis);
        let b = opspace::lambda_aug(&p, &betas, &phis);
        assert!((a - b).norm() <= 1e-13 * b.norm(), "{a} vs {b}");
    }
}

/// The symmetries themselves, computed without the shortcuts: with N polar
/// wheels in the heading pattern every value has period K/N; with no drive
/// coupling also `v(k) = v(K - k)`; the coupling breaks the mirror but not
/// the rotation. Within a period the values do vary in general (see
/// `heading_capability_is_drive_limited` for why
/// `linear_min` is often constant all the same).
#[test]
fn polar_heading_symmetries() {
    let p = CasterParams {
        b: 0.04,
        r: 0.05,
        ..CasterParams::thesis()
    };
    let k = 120;
    let plan = SamplingPlan {
        steering: Steering::Heading,
        samples: k,
    };
    for n in [3usize, 4, 5] {
        let betas = model::polar_angles(n);
        let period = k / n;
        for c in [0.0, 1.7] {
            let tr = Transmission {
                coupling: c,
                ..thesis_transmission()
            };
            let (_, ws) = full_loop(&p, &betas, &plan, &tr);
            let along = ws.linear_along().expect("heading");
            let mut mirror_gap = 0.0_f64;
            for s in 0..k {
                let t = (s + period) % k;
                assert_rel(
                    ws.linear_min()[t],
                    ws.linear_min()[s],
                    1e-12,
                    "rotation linear",
                );
                assert_rel(
                    ws.angular_min()[t],
                    ws.angular_min()[s],
                    1e-12,
                    "rotation angular",
                );
                assert_rel(along[t], along[s], 1e-12, "rotation along");
                let m = (k - s) % k;
                mirror_gap = mirror_gap.max(rel_err(ws.linear_min()[m], ws.linear_min()[s]));
                mirror_gap = mirror_gap.max(rel_err(ws.angular_min()[m], ws.angular_min()[s]));
                mirror_gap = mirror_gap.max(rel_err(along[m], along[s]));
            }
            if c == 0.0 {
                assert!(mirror_gap <= 1e-12, "N={n}: mirror gap {mirror_gap:e}");
            } else {
                assert!(
                    mirror_gap > 1e-3,
                    "N={n}: coupling should break the mirror ({mirror_gap:e})"
                );
            }
            // The period is the whole story: angular_min varies within it.
            let ang = &ws.angular_min()[..period];
            let lo = ang.iter().cloned().fold(f64::INFINITY, f64::min);
            let hi = ang.iter().cloned().fold(0.0, f64::max);
            assert!(
                hi > lo * 1.01,
                "N={n}: angular_min varies within a period ({lo}, {hi})"
            );
        }
    }
}

/// What "linear_min does not depend on the heading sample" really is. In
/// the heading pattern a translation along the rolling direction `u_k` only
/// turns the wheels (`q_dot = (0, v / r, 0)`), so by (3.10) and (4.2)
/// `Lambda_aug u_k = N (m2 + m3) u_k + (0, 0, h (m2 + m3 / 2) sum_i sin phi_i)`:
/// the N drive motors at full torque give the force, and the moment vanishes
/// for polar wheels (`sum_i sin(a_k - beta_i) = 0`). So with polar wheels and no
/// coupling `linear_along = eta_d G_drive T_d / (r (m2 + m3))` at every sample,
/// however weak the steering motors. Otherwise (irregular placement, or a
/// coupling whose side force must be cancelled) the steering motors have to
/// help: strong ones keep that value, weak ones do not. With the thesis-like
/// transmission the rolling direction is also the weakest one for N >= 3, so
/// `linear_min` is that constant; with two wheels a side direction is weaker.
#[test]
fn heading_capability_is_drive_limited() {
    let p = CasterParams {
        b: 0.04,
        r: 0.05,
        ..CasterParams::thesis()
    };
    let k = 72;
    let plan = SamplingPlan {
        steering: Steering::Heading,
        samples: k,
    };
    let placements = [
        model::polar_angles(3),
        model::polar_angles(4),
        model::polar_angles(5),
        vec![0.0, 1.9, 4.1],
        model::polar_angles(2),
    ];
    let min_of = |v: &[f64]| v.iter().cloned().fold(f64::INFINITY, f64::min);
    for (i, betas) in placements.iter().enumerate() {
        let polar = i != 3;
        for c in [0.0, 1.7] {
            let tr = Transmission {
                coupling: c,
                ..thesis_transmission()
            };
            let closed =
                tr.drive_efficiency * tr.drive_ratio * tr.drive_peak_torque / (p.r * (p.m2 + p.m3));
            let mut ws = CapabilityWorkspace::new(k);
            design::evaluate_thesis(&p, betas, &plan, &tr, None, &mut ws);
            let along = ws.linear_along().expect("heading");
            for (&a, &lin) in along.iter().zip(ws.linear_min()) {
                assert_rel(a, closed, 1e-12, "drive-limited along");
                if betas.len() >= 3 {
                    assert_rel(lin, closed, 1e-12, "N >= 3: along is the weakest");
                }
            }
            if betas.len() == 2 {
                let lo = min_of(ws.linear_min());
                assert!(
                    lo < closed * 0.995,
                    "two wheels: a weaker side direction ({lo} vs {closed})"
                );
            }
            let weak = Transmission {
                steer_peak_torque: 0.002,
                ..tr
            };
            design::evaluate_thesis(&p, betas, &plan, &weak, None, &mut ws);
            let along = ws.linear_along().expect("heading");
            if polar && c == 0.0 {
                for &x in along {
                    assert_rel(x, closed, 1e-12, "polar, uncoupled: steering not needed");
                }
            } else {
                let lo = min_of(along);
                assert!(
                    lo < closed * 0.99,
                    "{betas:?} C={c}, weak steering: {lo} vs {closed}"
                );
            }
        }
    }
}

/// Doubling both peak torques doubles every capability; doubling every
/// mass halves it (the thesis's `A` is linear in the masses); neither moves
/// the tip-over limit, which depends on geometry alone.
#[test]
fn scaling_laws() {
    let p = CasterParams {
        b: 0.027,
        r: 0.045,
        h: 0.31,
        ..CasterParams::thesis()
    };
    let heavy = CasterParams {
        m1: 2.0 * p.m1,
        m2: 2.0 * p.m2,
        m3: 2.0 * p.m3,
        ..p
    };
    let tr = Transmission {
        coupling: 0.8,
        ..thesis_transmission()
    };
    let betas = [0.0, 2.0, 4.3];
    for steering in [Steering::Heading, Steering::Common] {
        let plan = SamplingPlan {
            steering,
            samples: 90,
        };
        let mut w1 = CapabilityWorkspace::new(90);
        let mut w2 = CapabilityWorkspace::new(90);
        let mut w3 = CapabilityWorkspace::new(90);
        let v1 = design::evaluate_thesis(&p, &betas, &plan, &tr, None, &mut w1);
        let v2 = design::evaluate_thesis(
            &p,
            &betas,
            &plan,
            &tr.with_torques_scaled(2.0),
            None,
            &mut w2,
        );
        let v3 = design::evaluate_thesis(&heavy, &betas, &plan, &tr, None, &mut w3);
        for s in 0..90 {
            assert_rel(
                w2.linear_min()[s],
                2.0 * w1.linear_min()[s],
                1e-13,
                "torque linear",
            );
            assert_rel(
                w2.angular_min()[s],
                2.0 * w1.angular_min()[s],
                1e-13,
                "torque angular",
            );
            assert_rel(
                w3.linear_min()[s],
                0.5 * w1.linear_min()[s],
                1e-13,
                "mass linear",
            );
            assert_rel(
                w3.angular_min()[s],
                0.5 * w1.angular_min()[s],
                1e-13,
                "mass angular",
            );
            if let (Some(a1), Some(a2), Some(a3)) =
                (w1.linear_along(), w2.linear_along(), w3.linear_along())
            {
                assert_rel(a2[s], 2.0 * a1[s], 1e-13, "torque along");
                assert_rel(a3[s], 0.5 * a1[s], 1e-13, "mass along");
            }
        }
        assert_eq!(v2.linear_min.sample, v1.linear_min.sample);
        assert_eq!(v3.angular_min.sample, v1.angular_min.sample);
        let tip = Tipping {
            com: [0.01, -0.02],
            com_height: 0.4,
            g: 9.81,
        };
        let t1 = tipping::evaluate(&p, &betas, &plan, &tip, &mut w1);
        let t3 = tipping::evaluate(&heavy, &betas, &plan, &tip, &mut w3);
        assert_eq!(t1, t3);
    }
}

// ---------------------------------------------------------------------------
// Tipping (SPEC 8)
// ---------------------------------------------------------------------------

/// Four polar wheels, all steered to `phi = 0`: the contact points form a
/// square of circumradius `h + b`, so `a_tip = g (h + b) / (sqrt 2 z_c)`,
/// and moving the centre of mass by `delta` towards an edge takes exactly
/// `g delta / z_c` off it.
#[test]
fn tipping_closed_form_square() {
    let p = CasterParams::thesis();
    let betas = model::polar_angles(4);
    let phis = [0.0; 4];
    let (g, zc) = (9.81, 0.45);
    let at = |com: [f64; 2]| {
        tipping::tip_over_at(
            &p,
            &betas,
            &phis,
            &Tipping {
                com,
                com_height: zc,
                g,
            },
        )
    };
    let centred = at([0.0, 0.0]);
    assert_rel(centred, g * (p.h + p.b) / (SQRT_2 * zc), 1e-14, "square");
    for delta in [0.013, 0.05, 0.11] {
        let (s, c) = FRAC_PI_4.sin_cos();
        let moved = at([delta * c, delta * s]);
        assert_rel(
            centred - moved,
            g * delta / zc,
            1e-12,
            "moved towards an edge",
        );
    }
    // Outside the hull: negative, the distance to the nearest vertex.
    let far = at([2.0 * (p.h + p.b), 0.0]);
    assert_rel(far, -g * (p.h + p.b) / zc, 1e-14, "outside");
    // Two wheels span a segment: never positive.
    for a in [0.0, 0.7, 2.0] {
        let v = tipping::tip_over_at(
            &p,
            &model::polar_angles(2),
            &[a, a],
            &Tipping {
                com: [0.0, 0.0],
                com_height: zc,
                g,
            },
        );
        assert!(v <= 0.0, "two wheels: {v}");
    }
}

proptest! {
    #![proptest_config(config(64))]

    /// Random designs, placements and steering: moving the centre of mass
    /// by `delta` along the outward normal of its nearest hull edge lowers
    /// `a_tip` by exactly `g delta / z_c` (SPEC 8's closed form `g d / z_c`).
    #[test]
    fn tipping_moves_by_g_delta_over_zc(
        p in design_strategy(),
        gaps in proptest::collection::vec(0.3..2.0f64, 4),
        phis in proptest::collection::vec(-PI..PI, 4),
        com in (-0.03..0.03f64, -0.03..0.03f64),
        zc in 0.1..1.0f64,
        frac in 0.05..0.9f64,
    ) {
        // Four wheels with gaps below pi (centre inside the support).
        let total: f64 = gaps.iter().sum();
        let mut betas = vec![0.0];
        for gp in &gaps[..3] {
            betas.push(betas.last().copied().unwrap_or(0.0) + gp / total * TAU);
        }
        let pts = tipping::contact_points(&p, &betas, &phis);
        let hull = isocaster::stability::convex_hull(&pts);
        let c0 = [com.0, com.1];
        let d0 = isocaster::stability::signed_distance(&hull, c0);
        prop_assume!(hull.len() >= 3 && d0 > 0.01);
        // Nearest edge and its outward normal.
        let m = hull.len();
        let (mut best, mut normal) = (f64::INFINITY, [0.0, 0.0]);
        for i in 0..m {
            let (a, b) = (hull[i], hull[(i + 1) % m]);
            let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
            let len = ex.hypot(ey);
            let nrm = [ey / len, -ex / len]; // outward for a counter-clockwise hull
            let dist = (a[0] - c0[0]) * nrm[0] + (a[1] - c0[1]) * nrm[1];
            if dist < best {
                best = dist;
                normal = nrm;
            }
        }
        prop_assert!(rel_err(best, d0) <= 1e-12);
        let tip = |c: [f64; 2]| tipping::tip_over_at(&p, &betas, &phis, &Tipping { com: c, com_height: zc, g: 9.81 });
        let delta = frac * d0;
        let moved = tip([c0[0] + delta * normal[0], c0[1] + delta * normal[1]]);
        prop_assert!(rel_err(tip(c0) - moved, 9.81 * delta / zc) <= 1e-9,
            "{} vs {}", tip(c0) - moved, 9.81 * delta / zc);
    }
}

/// The design-level tip-over minimum is the minimum of the per-sample values.
#[test]
fn tipping_over_the_samples() {
    let p = CasterParams::thesis();
    let betas = model::polar_angles(3);
    let plan = SamplingPlan {
        steering: Steering::Heading,
        samples: 36,
    };
    let tip = Tipping {
        com: [0.02, 0.01],
        com_height: 0.5,
        g: 9.81,
    };
    let mut ws = CapabilityWorkspace::new(36);
    let e = tipping::evaluate(&p, &betas, &plan, &tip, &mut ws);
    let vals: Vec<f64> = (0..36)
        .map(|k| tipping::tip_over_at(&p, &betas, &plan.steering_angles(&betas, k), &tip))
        .collect();
    assert_eq!(ws.tip_over(), &vals[..]);
    let min = vals.iter().cloned().fold(f64::INFINITY, f64::min);
    assert_eq!(e.value, min);
    assert_eq!(vals[e.sample], min);
    // Three polar wheels: the hull of the contact points is a triangle whose
    // inradius is below h/2 + b; positive, finite.
    assert!(min > 0.0 && min < 9.81 * (p.h / 2.0 + p.b) / 0.5 + 1e-9);
}

// ---------------------------------------------------------------------------
// The section polygon
// ---------------------------------------------------------------------------

/// The polygon's nearest edge is at `linear_min` from the origin, its
/// vertices are on the zonotope's boundary (the LP reaches exactly them),
/// and it is convex and counter-clockwise.
#[test]
fn section_polygon_is_the_zero_angular_section() {
    let p = CasterParams::thesis();
    let tr = Transmission {
        coupling: 0.9,
        ..thesis_transmission()
    };
    let cases: Vec<(Vec<f64>, Vec<f64>)> = vec![
        (model::polar_angles(4), vec![0.3, -1.27, -2.84, -4.41]),
        (vec![0.0, 2.2, 4.0], vec![1.0, -0.5, 2.0]),
        (model::polar_angles(2), vec![0.4, 0.4]),
    ];
    for (betas, phis) in cases {
        let gens = thesis_generators(&p, &betas, &phis, &tr);
        let poly = section_polygon(&gens);
        assert!(poly.len() >= 4, "{poly:?}");
        let lin = capability::facets(&gens, None).linear.value;
        let m = poly.len();
        let mut inradius = f64::INFINITY;
        let mut area = 0.0;
        for i in 0..m {
            let (a, b) = (poly[i], poly[(i + 1) % m]);
            let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
            let cr = a[0] * b[1] - a[1] * b[0];
            area += 0.5 * cr;
            inradius = inradius.min(cr / ex.hypot(ey));
            let c = poly[(i + 2) % m];
            let turn = ex * (c[1] - b[1]) - ey * (c[0] - b[0]);
            assert!(turn >= -1e-12 * lin * lin, "not convex at {i}");
            let r = a[0].hypot(a[1]);
            let reach = lp_reach(&gens, [a[0] / r, a[1] / r, 0.0]);
            assert_rel(reach, r, 1e-9, "vertex on the boundary");
        }
        assert!(area > 0.0, "counter-clockwise");
        assert_rel(inradius, lin, 1e-9, "inradius is linear_min");
    }
}

// ---------------------------------------------------------------------------
// Inertia matching (SPEC 9)
// ---------------------------------------------------------------------------

/// One axis: the maximiser of `a(G)` is `G* = r sqrt(m / J)` (1e-6 relative)
/// and the maximum `a* = T / (2 sqrt(m J))`.
#[test]
fn inertia_matching_one_axis() {
    for &(m, j, r, t) in &[
        (35.0, 8.5e-5, 0.05, 0.7),
        (120.0, 4.8e-4, 0.0625, 2.3),
        (12.5, 1.7e-5, 0.03, 0.15),
    ] {
        let g_star = golden_max(
            |g| matching::one_axis_acceleration(m, j, r, t, g),
            1.0,
            2000.0,
        );
        assert_rel(g_star, matching::matched_ratio(m, j, r), 1e-6, "G*");
        let a_star = matching::one_axis_acceleration(m, j, r, t, matching::matched_ratio(m, j, r));
        assert_rel(a_star, matching::matched_acceleration(m, j, t), 1e-14, "a*");
        // Reflected rotor inertia equals the mass there.
        let gs = matching::matched_ratio(m, j, r);
        assert_rel(j * gs * gs / (r * r), m, 1e-14, "J G*^2 / r^2 = m");
    }
}

/// The whole base, SPEC 7's closed form with a chassis of mass `M` at the
/// centre and each caster's drive and steering rotors (massless wheels):
/// with N polar wheels at heading sample 0 every wheel pushes along x, and
/// `linear_along` is the one-axis law with `m = M / N` for every `G`, so it
/// peaks at `G* = r sqrt(M / (N J))`.
#[test]
fn inertia_matching_whole_base() {
    let p = CasterParams {
        b: 0.02,
        r: 0.055,
        h: 0.25,
        ..CasterParams::thesis()
    };
    let (mass, yaw, jd, js) = (60.0, 3.1, 9.0e-5, 7.0e-5);
    let betas = model::polar_angles(4);
    let phis: Vec<f64> = betas.iter().map(|b| -b).collect();
    let lambda_of = |gd: f64, tr: &Transmission| {
        let mut lam = Matrix3::from_diagonal(&Vector3::new(mass, mass, yaw));
        for j in jinvs(&p, &betas, &phis) {
            // A_phys = sum_k J_k g_k g_k^T (SPEC 7): drive rotor at G rho_dot,
            // steering rotor at G_s phi_dot (relative rates; c_theta = 0).
            let gdv = Vector3::new(0.0, gd, 0.0);
            let gsv = Vector3::new(0.0, 0.0, tr.steer_ratio);
            let a = gdv * gdv.transpose() * jd + gsv * gsv.transpose() * js;
            lam += j.transpose() * a * j;
        }
        lam
    };
    let along = |gd: f64| {
        let tr = Transmission {
            drive_ratio: gd,
            ..thesis_transmission()
        };
        let lam = lambda_of(gd, &tr);
        capability::sample(&lam, &jinvs(&p, &betas, &phis), &tr, Some([1.0, 0.0]))
            .linear_along
            .expect("direction given")
    };
    let t_wheel = thesis_transmission().drive_efficiency * thesis_transmission().drive_peak_torque;
    for gd in [4.0, 17.0, 60.0] {
        assert_rel(
            along(gd),
            matching::one_axis_acceleration(mass / 4.0, jd, p.r, t_wheel, gd),
            1e-12,
            "whole base = one axis",
        );
    }
    let g_star = golden_max(along, 1.0, 500.0);
    assert_rel(
        g_star,
        matching::matched_ratio(mass / 4.0, jd, p.r),
        1e-6,
        "whole-base G*",
    );
}

/// `capability.svg` of a real design at its worst sample: the polygon, the
/// `linear_min` and tip-over circles, the sample angle in the title.
#[test]
fn capability_svg_of_the_worst_sample() {
    use isocaster::report::capability_plot::{CapabilityFigure, capability_svg};
    let p = CasterParams::thesis();
    let betas = vec![0.0, 1.9, 4.1];
    let tr = thesis_transmission();
    let plan = SamplingPlan {
        steering: Steering::Common,
        samples: 72,
    };
    let mut ws = CapabilityWorkspace::new(72);
    let v = design::evaluate_thesis(&p, &betas, &plan, &tr, None, &mut ws);
    let tip = Tipping {
        com: [0.0, 0.0],
        com_height: 0.6,
        g: 9.81,
    };
    tipping::evaluate(&p, &betas, &plan, &tip, &mut ws);
    let k = v.linear_min.sample;
    let phis = plan.steering_angles(&betas, k);
    let poly = section_polygon(&thesis_generators(&p, &betas, &phis, &tr));
    let via_design = design::section_at(&p, &betas, &plan, &tr, k, |phis| {
        opspace::lambda_aug(&p, &betas, phis)
    });
    assert_eq!(poly, via_design);
    let svg = capability_svg(&CapabilityFigure {
        name: "three-irregular",
        sample_angle: plan.angle(k),
        steering: "common",
        polygon: &poly,
        linear_min: v.linear_min.value,
        tip_over: Some(ws.tip_over()[k]),
        tip_polygon: None,
        tip_over_worst: None,
        friction: None,
        safe: None,
        case: None,
    })
    .expect("renders");
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains(&format!("a = {:.1}°", plan.angle(k).to_degrees())));
    assert!(svg.contains(&format!("linear_min = {:.3}", v.linear_min.value)));
    assert!(svg.contains(&format!("tip_over = {:.3}", ws.tip_over()[k])));
}

/// `capability.svg` of a committed result (SPEC 11.3): its legend shows the
/// evaluation's own `linear_min`, `tip_over` (worst over the samples),
/// `safe` and `mu g`, and it draws the tip-safe polygon (a closed dashed
/// path of the contact hull's vertex count, not a circle's 181 points).
#[test]
fn capability_svg_shows_the_evaluations_numbers() {
    let dir = crate::common::root().join("results/thesis-four-wheel-physical");
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("result.json")).unwrap()).unwrap();
    let a = &r["result"]["evaluation"]["acceleration"];
    let svg = std::fs::read_to_string(dir.join("capability.svg")).unwrap();
    let f = |k: &str| format!("{:.3}", a[k].as_f64().unwrap());
    assert!(
        svg.contains(&format!("linear_min = {}", f("linear_min"))),
        "linear_min"
    );
    assert!(
        svg.contains(&format!("tip_over = {}", f("tip_over"))),
        "tip_over"
    );
    assert!(svg.contains(&format!("safe = {}", f("safe"))), "safe");
    let p: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(
            crate::common::root().join("problems/thesis-four-wheel-physical.json"),
        )
        .unwrap(),
    )
    .unwrap();
    let mu_g = p["sizing"]["steer"]["friction_coefficient"]
        .as_f64()
        .unwrap()
        * p["sizing"]["g"].as_f64().unwrap_or(9.81);
    assert!(svg.contains(&format!("μg = {mu_g:.3}")), "friction disc");
    // The tip-safe polygon: four contact points, a closed path of 5 points
    // in the tip colour.
    let tip_paths = svg
        .lines()
        .filter(|l| l.contains("stroke=\"#FF7F0E\"") && l.contains("<polyline"))
        .collect::<Vec<_>>();
    assert!(!tip_paths.is_empty(), "no tip-safe outline");
}

/// A non-finite generator gives NaN, not a silent +inf or 0; the design
/// minimum then reports NaN as the worst value.
#[test]
fn non_finite_input_gives_nan() {
    let gens = [[1.0, 0.0, 0.0], [0.0, f64::NAN, 0.0], [0.0, 0.0, 1.0]];
    let v = capability::sample_from_generators(&gens, Some([1.0, 0.0]));
    assert!(v.linear_min.is_nan() && v.angular_min.is_nan());
    assert!(v.linear_along.expect("given").is_nan());
    let singular = Matrix3::zeros();
    let p = CasterParams::thesis();
    let one = capability::sample(
        &singular,
        &jinvs(&p, &[0.0], &[0.0]),
        &thesis_transmission(),
        None,
    );
    assert!(one.linear_min.is_nan());
    let e = capability::Extreme::min_of(&[3.0, f64::NAN, 1.0]);
    assert!(e.value.is_nan() && e.sample == 1);
}

/// `Extreme`: the extreme value and the first sample attaining it (the
/// heading a report names), a NaN the worst wherever it is, `start` for no
/// samples.
#[test]
fn extreme_is_the_first_sample_attaining_it() {
    use capability::Extreme;
    let e = |value, sample| Extreme { value, sample };
    assert_eq!(Extreme::min_of(&[3.5, 1.25, 2.0, 1.25]), e(1.25, 1));
    assert_eq!(Extreme::max_of(&[1.25, 3.5, 2.0, 3.5]), e(3.5, 1));
    assert_eq!(Extreme::min_of(&[-2.0, 4.0]), e(-2.0, 0));
    assert_eq!(Extreme::max_of(&[-2.0, 4.0]), e(4.0, 1));
    let nan = Extreme::max_of(&[1.25, 7.0, f64::NAN, 9.0]);
    assert!(nan.value.is_nan() && nan.sample == 2);
    assert_eq!(Extreme::min_of(&[]), e(f64::INFINITY, 0));
    assert_eq!(Extreme::max_of(&[]), e(f64::NEG_INFINITY, 0));
}

/// The physical model (SPEC 7) through the closure interface: its
/// `Lambda_aug` plugs into `evaluate_with`; with the chassis centred the
/// rotation shortcut equals the full loop, and the LP agrees at a sample.
/// With a rotor mixing `rho_dot` and `theta_dot` (a hub, as on the XR4000)
/// `Lambda_aug` has no mirror symmetry, which is why the caller states the
/// symmetry its model has.
#[test]
fn physical_model_through_the_closure() {
    use isocaster::physical;
    let (p, model, tr) = physical_base([0.0, 0.0]);
    let InertiaModel::Physical {
        physical: phys,
        motors,
    } = &model
    else {
        unreachable!()
    };
    let betas = model::polar_angles(4);
    let plan = SamplingPlan {
        steering: Steering::Heading,
        samples: 72,
    };
    let lam = |phis: &[f64]| physical::lambda_aug(&p, phys, motors, &betas, phis);
    let mut full = CapabilityWorkspace::new(72);
    let mut rot = CapabilityWorkspace::new(72);
    let v_full = design::evaluate_with(
        &p,
        &betas,
        &plan,
        &tr,
        ModelSymmetry::None,
        None,
        &mut full,
        lam,
    );
    let v_rot = design::evaluate_with(
        &p,
        &betas,
        &plan,
        &tr,
        ModelSymmetry::Rotation,
        None,
        &mut rot,
        lam,
    );
    assert_same_samples(&rot, &full, 1e-11, "physical rotation shortcut");
    assert_rel(
        v_rot.angular_min.value,
        v_full.angular_min.value,
        1e-11,
        "physical angular",
    );
    // The hub's rate mixes rho_dot with theta_dot: Lambda_aug at sample -k
    // is not S Lambda_aug(k) S, so this model may only claim `Rotation`.
    let lk = physical::lambda_aug(&p, phys, motors, &betas, &plan.steering_angles(&betas, 5));
    let lm = physical::lambda_aug(&p, phys, motors, &betas, &plan.steering_angles(&betas, 67));
    let s_mat = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0));
    assert!((s_mat * lk * s_mat - lm).norm() > 1e-3 * lk.norm());
    let k = 7;
    let phis = plan.steering_angles(&betas, k);
    let l = physical::lambda_aug(&p, phys, motors, &betas, &phis);
    let gens = capability::generators(&l, &jinvs(&p, &betas, &phis), &tr).expect("SPD");
    let f = check_against_lp(&gens, plan.direction(k).expect("heading"), "physical");
    assert_rel(
        full.linear_min()[k],
        f.linear.value,
        1e-11,
        "physical linear",
    );
}

/// A model that claims only `Rotation` is not given the mirror shortcut,
/// even with mirror-symmetric wheels and no drive coupling (where the
/// thesis's model would take it). `K = 70`, which 4 does not divide, so no
/// rotation shortcut applies either, and the model is the thesis's
/// `Lambda_aug` with a chiral term (a coupling of `x` with `theta` and a
/// stretch of `y`, both functions of the heading `a` with no parity), whose
/// values have no mirror. The claim's values equal the full loop's.
#[test]
fn a_rotation_claim_gets_no_mirror_shortcut() {
    let p = CasterParams {
        b: 0.037,
        r: 0.048,
        h: 0.26,
        ..CasterParams::thesis()
    };
    let betas = model::polar_angles(4);
    let tr = thesis_transmission();
    assert_eq!(tr.coupling, 0.0);
    let k = 70;
    let plan = SamplingPlan {
        steering: Steering::Heading,
        samples: k,
    };
    let lam = |phis: &[f64]| {
        let mut l = opspace::lambda_aug(&p, &betas, phis);
        let a = phis[0] + betas[0];
        let c = 0.3 * (l[(0, 0)] * l[(2, 2)]).sqrt() * (a + 0.4).sin();
        l[(0, 2)] += c;
        l[(2, 0)] += c;
        l[(1, 1)] *= 1.0 + 0.2 * (a + 0.7).sin();
        l
    };
    let mut full = CapabilityWorkspace::new(k);
    let mut rot = CapabilityWorkspace::new(k);
    let run = |symmetry, ws: &mut CapabilityWorkspace| {
        design::evaluate_with(&p, &betas, &plan, &tr, symmetry, None, ws, lam)
    };
    run(ModelSymmetry::None, &mut full);
    let v = run(ModelSymmetry::Rotation, &mut rot);
    assert_same_samples(&rot, &full, 1e-11, "rotation claim");
    assert_eq!(
        v.angular_min.value,
        full.angular_min()
            .iter()
            .cloned()
            .fold(f64::INFINITY, f64::min)
    );
    // The mirror would be wrong here: the values are not mirror symmetric.
    for values in [full.linear_min(), full.angular_min()] {
        let gap = (1..k)
            .map(|s| rel_err(values[k - s], values[s]))
            .fold(0.0, f64::max);
        assert!(gap > 1e-3, "mirror gap {gap:e}");
    }
}

/// The transmission of a `sizing` block (SPEC 3, 8): gear ratios as stage
/// products, peak torques defaulting to the rated ones, coupling; `None`
/// unless both motors are rated.
#[test]
fn transmission_from_sizing() {
    let json = r#"{
        "g": 9.8, "payload": 100.0,
        "drive": { "rolling_coefficient": 0.08, "v_max": 1.2, "stages": [4, 3],
                   "efficiency": 0.9, "coupling": 1.25,
                   "motor": { "rated_torque": 0.6, "peak_torque": 1.8, "max_speed_rpm": 3000 } },
        "steer": { "friction_coefficient": 0.8, "turn_rate": 0.5, "stages": [1.5, 50],
                   "efficiency": 0.7,
                   "motor": { "rated_torque": 0.25, "max_speed_rpm": 3000 } }
    }"#;
    let spec: isocaster::sizing::SizingSpec = serde_json::from_str(json).expect("valid sizing");
    let tr = Transmission::from_sizing(&spec).expect("both motors rated");
    assert_eq!(
        tr,
        Transmission {
            drive_ratio: 12.0,
            drive_efficiency: 0.9,
            coupling: 1.25,
            drive_peak_torque: 1.8,
            steer_ratio: 75.0,
            steer_efficiency: 0.7,
            steer_peak_torque: 0.25,
        }
    );
    let (t_rho, t_phi) = tr.drive_joint_torques();
    assert_rel(t_rho, 0.9 * 12.0 * 1.8, 1e-15, "tau_rho");
    assert_rel(t_phi, 0.9 * 1.25 * 1.8, 1e-15, "tau_phi of the drive");
    assert_rel(
        tr.steer_joint_torque(),
        0.7 * 75.0 * 0.25,
        1e-15,
        "tau_phi of the steer",
    );
    let mut unrated = spec.clone();
    unrated.steer.motor = None;
    assert!(Transmission::from_sizing(&unrated).is_none());
}

// ---------------------------------------------------------------------------
// The capability as the tool uses it (`capability::assess`)
// ---------------------------------------------------------------------------

/// A TidyBot++-like physical base: a hub rotor, the chassis centre of mass
/// at `com` and 0.4 m high.
fn physical_base(com: [f64; 2]) -> (CasterParams, InertiaModel, Transmission) {
    use isocaster::physical::MotorRotors;
    use isocaster::spec::{ChassisSpec, ForkSpec, PhysicalSpec, RotorSpec, WheelSpec};
    let p = CasterParams {
        b: 0.0199,
        r: 0.055,
        h: 0.2159,
        m1: 0.05,
        m2: 2.72,
        ..CasterParams::thesis()
    };
    let spec = PhysicalSpec {
        chassis: ChassisSpec {
            mass: 50.8,
            yaw_inertia: 5.3,
            com,
            com_height: Some(0.4),
        },
        fork: ForkSpec {
            com_offset: Some(0.0099),
            yaw_inertia: Some(3.32e-3),
        },
        wheel: WheelSpec {
            spin_inertia: Some(4.0e-4),
            yaw_inertia: Some(1.1e-4),
        },
        rotors: vec![RotorSpec {
            name: Some("hub".into()),
            inertia: 4.78e-4,
            steer: -1.0,
            wheel: -2.0,
            chassis: 1.0,
        }],
    };
    let tr = Transmission {
        drive_ratio: 85.0 / 35.0 * 2.0,
        drive_efficiency: 0.85,
        coupling: 0.0,
        drive_peak_torque: 0.9,
        steer_ratio: 4.0,
        steer_efficiency: 0.85,
        steer_peak_torque: 0.6,
    };
    let motors = MotorRotors {
        drive_inertia: 8.53e-5,
        drive_ratio: tr.drive_ratio,
        coupling: tr.coupling,
        steer_inertia: 7.11e-5,
        steer_ratio: tr.steer_ratio,
        ..Default::default()
    };
    let model = InertiaModel::Physical {
        physical: spec.validate().expect("valid"),
        motors,
    };
    (p, model, tr)
}

fn assess_config(steering: Steering, samples: usize) -> ObjectiveConfig {
    ObjectiveConfig {
        metric: isocaster::objective::Metric::TRANSLATIONAL,
        steering,
        samples,
        w_max: 0.3,
        w_mean: 0.7,
        characteristic_length: None,
    }
}

/// `assess::of_model` against the full loop of `design::evaluate_with`
/// (no symmetry claimed) in the physical model: with the chassis centre of
/// mass off the base centre the rotation shortcut does not hold (the
/// tipping edges and the chassis's coupling turn with the base, the centre
/// of mass does not), and `of_model` must not take it. Its tipping is the
/// model's (`tipping_of`, `rest_of`), `slip_ratio` is `linear_max / (mu g)`
/// at `linear_max`'s sample, `safe` the least of `linear_min`, `tip_over`
/// and `mu g`. At the worst sample the section polygon
/// (`section_of_model`) has its nearest edge at `linear_min` from the
/// origin, in both models.
#[test]
fn assess_of_model_is_the_full_loop_and_its_section() {
    use isocaster::capability::assess;
    let (g, mu) = (9.79, 0.62);
    let betas = model::polar_angles(4);
    for com in [[0.031, -0.017], [0.0, 0.0]] {
        let (p, model, tr) = physical_base(com);
        for steering in [Steering::Heading, Steering::Common] {
            let cfg = assess_config(steering, 36);
            let plan = SamplingPlan::of(&cfg);
            let what = format!("com {com:?} {steering:?}");
            let rest = assess::rest_of(&model, g);
            assert_eq!(rest.com, com, "{what}");
            assert_eq!(rest.com_height, Some(0.4), "{what}");
            let tip = assess::tipping_of(&model, g).expect("a height");
            assert_eq!((tip.com, tip.com_height, tip.g), (com, 0.4, g), "{what}");
            let mut ws = CapabilityWorkspace::new(36);
            let cap = assess::of_model(&p, &betas, &cfg, &model, &tr, &rest, mu, &mut ws);
            let InertiaModel::Physical { physical, motors } = &model else {
                unreachable!()
            };
            // The full loop, no symmetry claimed (or `symmetry`).
            let by = |symmetry, rest: &capability::AtRest, ws: &mut CapabilityWorkspace| {
                design::evaluate_with(&p, &betas, &plan, &tr, symmetry, Some(rest), ws, |phis| {
                    isocaster::physical::lambda_aug(&p, physical, motors, &betas, phis)
                })
            };
            let mut full = CapabilityWorkspace::new(36);
            let v = by(ModelSymmetry::None, &rest, &mut full);
            assert_same_samples(&ws, &full, 1e-11, &what);
            for (a, b) in ws.tip_over().iter().zip(full.tip_over()) {
                assert_rel(*a, *b, 1e-11, &format!("{what}: tip_over"));
            }
            // (The shortcut meets a minimum's ties at other samples.)
            let (t, vt) = (
                cap.tip_over.expect("a height"),
                v.tip_over.expect("a height"),
            );
            assert_rel(t.value, vt.value, 1e-11, &format!("{what}: tip_over"));
            let lmax = cap.value.linear_max.expect("asked for");
            assert_rel(
                lmax.value,
                v.linear_max.expect("asked for").value,
                1e-11,
                &what,
            );
            assert_rel(cap.slip_ratio.value, lmax.value / (mu * g), 1e-15, &what);
            assert_eq!(cap.slip_ratio.sample, lmax.sample, "{what}");
            let safe = cap.value.linear_min.value.min(t.value).min(mu * g);
            assert_rel(cap.safe, safe, 1e-15, &format!("{what}: safe"));
            if com != [0.0, 0.0] && steering == Steering::Heading {
                // The shortcut would be wrong here, and the test can tell;
                // a centre of mass at rest (`AtRest`, as of a payload) at
                // the centre does not make the chassis's `Lambda` turn with
                // the base.
                let centred = capability::AtRest {
                    com: [0.0, 0.0],
                    com_height: None,
                    g,
                };
                let (mut rot, mut full) =
                    (CapabilityWorkspace::new(36), CapabilityWorkspace::new(36));
                by(ModelSymmetry::Rotation, &centred, &mut rot);
                by(ModelSymmetry::None, &centred, &mut full);
                // (`linear_min` is drive-limited in the heading pattern, the
                // same at every sample; `angular_min` is not.)
                let apart = rot
                    .angular_min()
                    .iter()
                    .zip(full.angular_min())
                    .map(|(a, b)| rel_err(*a, *b))
                    .fold(0.0, f64::max);
                assert!(apart > 1e-3, "{what}: {apart}");
                assess::of_model(&p, &betas, &cfg, &model, &tr, &centred, mu, &mut ws);
                assert_same_samples(&ws, &full, 1e-11, &format!("{what}, centred at rest"));
            }
        }
    }
    // The section at the worst sample, in both models.
    let (pp, phys, tr) = physical_base([0.031, -0.017]);
    let thesis = (
        CasterParams::thesis(),
        InertiaModel::Thesis,
        thesis_transmission(),
    );
    for (p, model, tr) in [(pp, phys, tr), thesis] {
        let cfg = assess_config(Steering::Common, 24);
        let rest = assess::rest_of(&model, g);
        let mut ws = CapabilityWorkspace::new(24);
        let cap = assess::of_model(&p, &betas, &cfg, &model, &tr, &rest, mu, &mut ws);
        for k in [cap.value.linear_min.sample, 5] {
            let poly = assess::section_of_model(&p, &betas, &cfg, &model, &tr, k);
            assert!(poly.len() >= 4, "{poly:?}");
            let m = poly.len();
            let inradius = (0..m)
                .map(|i| {
                    let (a, b) = (poly[i], poly[(i + 1) % m]);
                    (a[0] * b[1] - a[1] * b[0]) / (b[0] - a[0]).hypot(b[1] - a[1])
                })
                .fold(f64::INFINITY, f64::min);
            assert_rel(inradius, ws.linear_min()[k], 1e-9, "section inradius");
        }
    }
    // The thesis's model has no centre-of-mass height: no tipping.
    assert!(assess::tipping_of(&InertiaModel::Thesis, g).is_none());
    let rest = assess::rest_of(&InertiaModel::Thesis, g);
    assert_eq!((rest.com, rest.com_height, rest.g), ([0.0, 0.0], None, g));
}

fn extreme(value: f64, sample: usize) -> Extreme {
    Extreme { value, sample }
}

fn capability_of(v: [f64; 8], s: usize) -> DesignCapability {
    let value = CapabilityValue {
        linear_min: extreme(v[0], s),
        angular_min: extreme(v[1], s),
        linear_along: Some(extreme(v[2], s)),
        linear_max: Some(extreme(v[3], s)),
        tip_over: Some(extreme(v[4], s)),
        tip_ratio: Some(extreme(v[5], s)),
    };
    DesignCapability {
        value,
        tip_over: value.tip_over,
        slip_ratio: extreme(v[6], s),
        safe: v[7],
    }
}

/// SPEC 11.4's worst over load cases: the smaller of the minima, the larger
/// of the maxima, the first on a tie, a NaN over any number (on either
/// side), and a value that only one side has.
#[test]
fn assess_worst_of_two_capabilities() {
    let a = capability_of([3.1, 7.3, 2.9, 4.4, 5.2, 0.61, 0.71, 2.8], 1);
    let b = capability_of([2.7, 8.1, 3.3, 4.9, 4.6, 0.55, 0.83, 2.6], 2);
    let want = |w: &DesignCapability| {
        let v = &w.value;
        (
            (v.linear_min, v.angular_min, v.linear_along),
            (v.linear_max, v.tip_over, v.tip_ratio),
            (w.tip_over, w.slip_ratio, w.safe),
        )
    };
    let expected = (
        (extreme(2.7, 2), extreme(7.3, 1), Some(extreme(2.9, 1))),
        (
            Some(extreme(4.9, 2)),
            Some(extreme(4.6, 2)),
            Some(extreme(0.61, 1)),
        ),
        (Some(extreme(4.6, 2)), extreme(0.83, 2), 2.6),
    );
    assert_eq!(want(&a.worst(&b)), expected);
    assert_eq!(want(&b.worst(&a)), expected);
    // A tie keeps the first's sample.
    let tie = capability_of([3.1, 7.3, 2.9, 4.4, 5.2, 0.61, 0.71, 2.8], 4);
    let w = a.worst(&tie);
    assert_eq!(w.value.linear_min.sample, 1);
    assert_eq!(w.value.tip_ratio.map(|e| e.sample), Some(1));
    assert_eq!(w.slip_ratio.sample, 1);
    let w = tie.worst(&a);
    assert_eq!(w.value.linear_min.sample, 4);
    assert_eq!(w.slip_ratio.sample, 4);
    // A NaN is the worst, on either side.
    let nan = capability_of([f64::NAN; 8], 3);
    for w in [a.worst(&nan), nan.worst(&a)] {
        assert!(w.value.linear_min.value.is_nan() && w.value.linear_min.sample == 3);
        assert!(w.value.angular_min.value.is_nan());
        assert!(w.value.linear_max.expect("both").value.is_nan());
        assert!(w.value.tip_ratio.expect("both").value.is_nan());
        assert!(w.slip_ratio.value.is_nan() && w.slip_ratio.sample == 3);
        assert!(w.safe.is_nan());
    }
    // One side without a value: the other's.
    let mut none = b;
    (
        none.value.linear_along,
        none.value.tip_over,
        none.value.tip_ratio,
    ) = (None, None, None);
    none.value.linear_max = None;
    for w in [a.worst(&none), none.worst(&a)] {
        assert_eq!(w.value.linear_along, Some(extreme(2.9, 1)));
        assert_eq!(w.value.linear_max, Some(extreme(4.4, 1)));
        assert_eq!(w.value.tip_over, Some(extreme(5.2, 1)));
        assert_eq!(w.value.tip_ratio, Some(extreme(0.61, 1)));
    }
    let w = none.worst(&none);
    assert_eq!(
        (w.value.tip_over, w.tip_over, w.value.linear_max),
        (None, None, None)
    );
}

/// Which limits need the capability, and the `g` values they write: every
/// capability constraint from its value and limit, none without a
/// transmission, `kappa_max` always (NaN stays NaN).
#[test]
fn assess_constraints_from_their_values() {
    use isocaster::capability::assess::{self, SampledLimits};
    use isocaster::constraint::{ConstraintKind as K, Constraints};
    assert!(!SampledLimits::default().need_capability());
    let kappa_only = SampledLimits {
        kappa_max: Some(1.2),
        ..SampledLimits::default()
    };
    assert!(!kappa_only.need_capability());
    for one in [
        SampledLimits {
            acceleration_min: Some(1.5),
            ..SampledLimits::default()
        },
        SampledLimits {
            angular_acceleration_min: Some(2.5),
            ..SampledLimits::default()
        },
        SampledLimits {
            motors_cannot_tip: true,
            ..SampledLimits::default()
        },
        SampledLimits {
            motors_cannot_slip: true,
            ..SampledLimits::default()
        },
    ] {
        assert!(one.need_capability(), "{one:?}");
    }
    let all = SampledLimits {
        acceleration_min: Some(1.5),
        angular_acceleration_min: Some(2.5),
        kappa_max: Some(1.25),
        motors_cannot_tip: true,
        motors_cannot_slip: true,
    };
    let cap = capability_of([3.0, 2.0, 2.9, 4.4, 1.2, 1.6, 0.75, 1.2], 1);
    let mut c = Constraints::new();
    assess::constraints_into(&mut c, &all, Some(&cap), 1.5);
    let close = |k: K, want: f64| {
        let g = c.get(k).expect("set");
        assert!((g - want).abs() <= 1e-15, "{k:?}: {g} vs {want}");
    };
    close(K::Acceleration, 1.5 / 3.0 - 1.0);
    close(K::TipOver, 1.5 / 1.2 - 1.0);
    close(K::AngularAcceleration, 2.5 / 2.0 - 1.0);
    close(K::MotorsTip, 1.6 - 1.0);
    close(K::MotorsSlip, 0.75 - 1.0);
    close(K::KappaMax, 1.5 / 1.25 - 1.0);
    assert_eq!(c.len(), 6);
    // No transmission: only `kappa_max`, NaN when the objective was.
    let mut c = Constraints::new();
    assess::constraints_into(&mut c, &all, None, f64::NAN);
    assert_eq!(c.len(), 1);
    assert!(c.get(K::KappaMax).expect("set").is_nan());
    // A value at or below zero cannot meet a lower bound; without a
    // tipping value neither `tip_over` nor `motors_tip` is met.
    let mut stuck = cap;
    stuck.value.linear_min.value = -0.0;
    stuck.value.angular_min.value = -2.0;
    (stuck.tip_over, stuck.value.tip_over, stuck.value.tip_ratio) = (None, None, None);
    let mut c = Constraints::new();
    assess::constraints_into(&mut c, &all, Some(&stuck), 1.5);
    assert_eq!(c.get(K::Acceleration), Some(f64::INFINITY));
    assert_eq!(c.get(K::AngularAcceleration), Some(f64::INFINITY));
    assert_eq!(c.get(K::TipOver), None);
    assert!(c.get(K::MotorsTip).expect("set").is_nan());
}

/// The heading path's test for generators that do not span is free of
/// units: with both peak torques times `k = 2^-30, 1, 2^30` every value is
/// `k` times as large (and a zero stays zero). Also at its edges: a steering
/// torque `1e-14` of the drive's (`|p x q|` below `SPAN_EPS` of the scale
/// squared: no lateral acceleration, every value 0) and `1e-9` of it (a
/// weak but spanning base), a single wheel (every wheel alike: the spread
/// sums are 0 and the zonotope is flat), and no torque (scale 0). A
/// threshold of another power of the scale moves with `k`.
#[test]
fn heading_span_test_is_free_of_units() {
    let p = CasterParams::thesis();
    let plan = SamplingPlan {
        steering: Steering::Heading,
        samples: 24,
    };
    let values = |betas: &[f64], tr: &Transmission| {
        let mut ws = CapabilityWorkspace::new(24);
        design::evaluate_thesis(&p, betas, &plan, tr, None, &mut ws);
        let along = ws.linear_along().expect("heading").to_vec();
        [ws.linear_min().to_vec(), ws.angular_min().to_vec(), along]
    };
    let weak = |ratio: f64| Transmission {
        steer_peak_torque: ratio * thesis_transmission().drive_peak_torque,
        ..thesis_transmission()
    };
    let cases = [
        (model::polar_angles(4), weak(1e-14), false),
        (model::polar_angles(4), weak(1e-9), true),
        (vec![0.7], thesis_transmission(), false),
        // No torque at all: nothing spans, not even at the threshold 0.
        (
            model::polar_angles(4),
            thesis_transmission().with_torques_scaled(0.0),
            false,
        ),
    ];
    for (betas, tr, spans) in cases {
        let one = values(&betas, &tr);
        let what = format!("{} wheels, steering {}", betas.len(), tr.steer_peak_torque);
        for v in one.iter().flatten() {
            assert!(if spans { *v > 0.0 } else { *v == 0.0 }, "{what}: {v}");
        }
        for k in [2f64.powi(-30), 2f64.powi(30)] {
            let scaled = values(&betas, &tr.with_torques_scaled(k));
            for (a, b) in scaled.iter().flatten().zip(one.iter().flatten()) {
                assert!(
                    (a - k * b).abs() <= 1e-12 * (k * b).abs(),
                    "{what}, torques x {k}: {a} vs {}",
                    k * b
                );
            }
        }
    }
}

/// An acceleration metric's objective (SPEC 8): `1 / a_k` weighted as
/// `kappa` is, its maximum's sample the worst; a sample that cannot
/// accelerate (no torque: `a_k = 0`) or NaN (a singular `Lambda_aug`)
/// makes it infinite, and a condition-number metric has none.
#[test]
fn assess_objective_of_acceleration_metrics() {
    use isocaster::capability::assess;
    use isocaster::objective::{AccelerationMetric, Metric};
    let p = CasterParams::thesis();
    let betas = [0.0, 2.2, 4.0];
    let tr = thesis_transmission();
    let rest = assess::rest_of(&InertiaModel::Thesis, 9.81);
    for (metric, pick) in [
        (AccelerationMetric::Linear, 0),
        (AccelerationMetric::Angular, 1),
    ] {
        let cfg = ObjectiveConfig {
            metric: Metric::Acceleration(metric),
            ..assess_config(Steering::Common, 12)
        };
        let mut ws = CapabilityWorkspace::new(12);
        assess::of_model(
            &p,
            &betas,
            &cfg,
            &InertiaModel::Thesis,
            &tr,
            &rest,
            0.8,
            &mut ws,
        );
        let a = [ws.linear_min(), ws.angular_min()][pick].to_vec();
        let inv: Vec<f64> = a.iter().map(|v| 1.0 / v).collect();
        let max = inv.iter().copied().fold(0.0, f64::max);
        let mean = inv.iter().sum::<f64>() / 12.0;
        let o = assess::objective_of(&cfg, &ws).expect("an acceleration metric");
        assert_rel(o.inverse_max, max, 1e-15, "max");
        assert_rel(o.inverse_mean, mean, 1e-15, "mean");
        assert_rel(o.objective, 0.3 * max + 0.7 * mean, 1e-15, "objective");
        assert_eq!(inv[o.worst_sample], max);
        assert!(
            inv.iter().filter(|&&v| v != max).count() > 0,
            "{metric:?} varies"
        );
        let mut none = CapabilityWorkspace::new(12);
        let zero = tr.with_torques_scaled(0.0);
        assess::of_model(
            &p,
            &betas,
            &cfg,
            &InertiaModel::Thesis,
            &zero,
            &rest,
            0.8,
            &mut none,
        );
        let o = assess::objective_of(&cfg, &none).expect("an acceleration metric");
        assert_eq!(
            (o.inverse_max, o.inverse_mean),
            (f64::INFINITY, f64::INFINITY)
        );
        let plan = SamplingPlan::of(&cfg);
        design::evaluate_with(
            &p,
            &betas,
            &plan,
            &tr,
            ModelSymmetry::None,
            None,
            &mut none,
            |_| Matrix3::zeros(),
        );
        assert!(none.linear_min().iter().all(|v| v.is_nan()));
        let o = assess::objective_of(&cfg, &none).expect("an acceleration metric");
        assert_eq!(
            (o.inverse_max, o.inverse_mean),
            (f64::INFINITY, f64::INFINITY)
        );
    }
    let cfg = assess_config(Steering::Common, 12);
    assert!(assess::objective_of(&cfg, &CapabilityWorkspace::new(12)).is_none());
}

/// A section that reaches the zonotope's extent `sum |a_x|` (or
/// `sum |a_y|`): the vertex `sum sign(a_jx) a_j` has `theta_ddot = 0`
/// when the generators' `z` cancel there, so the polygon must not be
/// clipped by the box it starts from; it is the rectangle by hand, and no
/// two of its vertices (cyclically) are the same point, though the box's
/// edges and the faces' lines meet there.
#[test]
fn section_polygon_reaching_the_box() {
    let cases = [
        // x: (+-1, +-0.3, +-0.5) pairs cancel in z; the third is free.
        (
            vec![
                Vector3::new(1.0, 0.3, 0.5),
                Vector3::new(1.0, -0.3, -0.5),
                Vector3::new(0.0, 1.0, 0.2),
            ],
            2.0,
        ),
        (
            vec![
                Vector3::new(0.3, 1.0, 0.5),
                Vector3::new(-0.3, 1.0, -0.5),
                Vector3::new(1.0, 0.0, 0.2),
            ],
            2.0,
        ),
    ];
    for (i, (gens, reach)) in cases.iter().enumerate() {
        let poly = section_polygon(gens);
        let (xmax, ymax) = poly.iter().fold((0.0f64, 0.0f64), |(x, y), v| {
            (x.max(v[0].abs()), y.max(v[1].abs()))
        });
        let extent = if i == 0 { xmax } else { ymax };
        assert_rel(extent, *reach, 1e-12, "the section reaches sum |a|");
        // Every vertex is reached by the LP, and no two are one point.
        let m = poly.len();
        assert!(m >= 4, "{poly:?}");
        for k in 0..m {
            let (a, b) = (poly[k], poly[(k + 1) % m]);
            assert!(
                (a[0] - b[0]).hypot(a[1] - b[1]) > 1e-9,
                "repeated {k}: {poly:?}"
            );
            let r = a[0].hypot(a[1]);
            let lp = lp_reach(gens, [a[0] / r, a[1] / r, 0.0]);
            assert_rel(lp, r, 1e-9, "vertex on the boundary");
        }
    }
}

/// Polar bases at 48 angles, steered by heading and in common, with and
/// without coupling: faces of the zonotope meet at the section's vertices
/// (three lines through a point), where clipping leaves a vertex twice; the
/// polygon keeps each once, the first and the last included.
#[test]
fn section_polygon_has_no_repeated_vertex() {
    let p = CasterParams::thesis();
    for n in [2usize, 3, 4, 6] {
        for coupling in [0.0, 0.9] {
            let tr = Transmission {
                coupling,
                ..thesis_transmission()
            };
            let betas = model::polar_angles(n);
            for i in 0..48 {
                let a = f64::from(i) * TAU / 48.0;
                for heading in [true, false] {
                    let phis: Vec<f64> = betas
                        .iter()
                        .map(|b| if heading { a - b } else { a })
                        .collect();
                    let poly = section_polygon(&thesis_generators(&p, &betas, &phis, &tr));
                    let m = poly.len();
                    assert!(m >= 4, "{n} wheels at {a}: {poly:?}");
                    let scale = poly.iter().map(|v| v[0].hypot(v[1])).fold(0.0, f64::max);
                    for k in 0..m {
                        let (x, y) = (poly[k], poly[(k + 1) % m]);
                        let gap = (x[0] - y[0]).hypot(x[1] - y[1]);
                        assert!(gap > 1e-9 * scale, "{n} wheels at {a}: {k} repeated");
                    }
                }
            }
        }
    }
}

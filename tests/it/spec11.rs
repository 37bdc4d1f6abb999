//! SPEC 11.1, 11.2, 11.5: the footprint (swept circle, signed distance to
//! the outline, `caster_inside`, `caster_clearance`), the kinematic steering
//! rate and the peak torque at speed, each against an oracle written here
//! from SPEC's words that shares no code with the implementation: points
//! sampled on the wheel rectangle, dense sampling of the outline's boundary,
//! the caster's inverse kinematics (3.10) inverted numerically, and the
//! torque-speed line solved by bisection.

use std::f64::consts::{PI, TAU};

use isocaster::CasterParams;
use isocaster::catalogue::CurrentLimits;
use isocaster::constraint::ConstraintKind as K;
use isocaster::footprint::{Geometry, GeometrySpec, Outline, Polygon, swept_radius};
use isocaster::sizing::{self, SizingSpec, TurnRate, size};
use isocaster::spec::Catalogue;
use nalgebra::{Matrix3, Vector3};
use rand::{Rng, SeedableRng, rngs::StdRng};
use serde_json::{Value, json};

use crate::common::*;

#[track_caller]
fn rel(actual: f64, expected: f64, tol: f64) {
    let scale = expected.abs().max(1e-300);
    assert!(
        ((actual - expected) / scale).abs() <= tol,
        "got {actual}, expected {expected} (rel tol {tol})"
    );
}

/// `actual` agrees with a number SPEC prints with `decimals` decimals.
#[track_caller]
fn printed(actual: f64, shown: f64, decimals: i32) {
    assert!(
        (actual - shown).abs() <= 0.5 * 10f64.powi(-decimals) * (1.0 + 1e-9),
        "got {actual}, SPEC prints {shown}"
    );
}

fn caster(b: f64, r: f64, h: f64, t: f64) -> CasterParams {
    CasterParams {
        b,
        r,
        h,
        t,
        w: 0.1,
        m1: 1.3,
        m2: 2.7,
        m3: 21.0,
    }
}

/// Steering axis of wheel `beta` (SPEC 1: `p = h (-cos beta, sin beta)`).
fn axis(h: f64, beta: f64) -> [f64; 2] {
    [-h * beta.cos(), h * beta.sin()]
}

// ------------------------------------------------------------- 11.1 --

/// The swept radius against points sampled on the wheel's plan rectangle
/// (2r along the heading, t across, centred on the contact point that
/// trails the axis by b), at 720 steering angles, for random non-round
/// designs, at non-polar placements.
#[test]
fn swept_circle_against_the_sampled_wheel_rectangle() {
    let mut rng = StdRng::seed_from_u64(111);
    for _ in 0..40 {
        let p = caster(
            rng.random_range(0.011..0.09),
            rng.random_range(0.017..0.09),
            rng.random_range(0.2..0.4),
            rng.random_range(0.021..0.06),
        );
        let beta: f64 = rng.random_range(0.0..TAU);
        let pa = axis(p.h, beta);
        let mut far: f64 = 0.0;
        for k in 0..720 {
            let phi = TAU * k as f64 / 720.0 + 0.0123;
            // The heading of the fork: contact point trails the axis by b
            // (SPEC 8's contact point p - b (cos(beta+phi), -sin(beta+phi))).
            let u = [(beta + phi).cos(), -(beta + phi).sin()];
            let n = [-u[1], u[0]];
            let c = [pa[0] - p.b * u[0], pa[1] - p.b * u[1]];
            for i in 0..=20 {
                let a = -p.r + 2.0 * p.r * i as f64 / 20.0;
                for j in 0..=10 {
                    let w = -0.5 * p.t + p.t * j as f64 / 10.0;
                    let q = [c[0] + a * u[0] + w * n[0], c[1] + a * u[1] + w * n[1]];
                    far = far.max((q[0] - pa[0]).hypot(q[1] - pa[1]));
                }
            }
        }
        rel(swept_radius(&p, 0.0), far, 1e-12);
        // A housing larger than the wheel decides; a smaller one does not.
        rel(swept_radius(&p, 1.3 * far), 1.3 * far, 1e-15);
        rel(swept_radius(&p, 0.7 * far), far, 1e-12);
    }
}

/// Winding number of `poly` about `q` by summed angles (not the crossing
/// rule of the implementation).
fn winding(poly: &[[f64; 2]], q: [f64; 2]) -> f64 {
    let n = poly.len();
    let mut sum = 0.0;
    for i in 0..n {
        let a = [poly[i][0] - q[0], poly[i][1] - q[1]];
        let b = [poly[(i + 1) % n][0] - q[0], poly[(i + 1) % n][1] - q[1]];
        sum += (a[0] * b[1] - a[1] * b[0]).atan2(a[0] * b[0] + a[1] * b[1]);
    }
    sum / TAU
}

/// Distance from `q` to the boundary of `poly` by dense sampling: `per_edge`
/// points on each edge.
fn sampled_distance(poly: &[[f64; 2]], q: [f64; 2], per_edge: usize) -> f64 {
    let n = poly.len();
    let mut best = f64::INFINITY;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        for k in 0..=per_edge {
            let s = k as f64 / per_edge as f64;
            let x = a[0] + s * (b[0] - a[0]) - q[0];
            let y = a[1] + s * (b[1] - a[1]) - q[1];
            best = best.min(x.hypot(y));
        }
    }
    best
}

/// The same distance refined: on each edge the distance is convex in the
/// edge parameter, so a ternary search finds its minimum to rounding.
fn refined_distance(poly: &[[f64; 2]], q: [f64; 2]) -> f64 {
    let n = poly.len();
    let mut best = f64::INFINITY;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let f = |s: f64| (a[0] + s * (b[0] - a[0]) - q[0]).hypot(a[1] + s * (b[1] - a[1]) - q[1]);
        let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
        for _ in 0..200 {
            let m1 = lo + (hi - lo) / 3.0;
            let m2 = hi - (hi - lo) / 3.0;
            if f(m1) < f(m2) {
                hi = m2;
            } else {
                lo = m1;
            }
        }
        best = best.min(f(0.5 * (lo + hi))).min(f(0.0)).min(f(1.0));
    }
    best
}

fn oracle_signed(poly: &[[f64; 2]], q: [f64; 2]) -> f64 {
    let d = refined_distance(poly, q);
    if winding(poly, q).abs() > 0.5 { d } else { -d }
}

/// A random star-shaped (so simple) polygon about an off-centre point, with
/// radii that vary enough to make it non-convex.
fn star(rng: &mut StdRng, n: usize) -> Vec<[f64; 2]> {
    let centre = [rng.random_range(-0.05..0.05), rng.random_range(-0.05..0.05)];
    let mut angles: Vec<f64> = (0..n)
        .map(|k| (k as f64 + rng.random_range(0.1..0.9)) * TAU / n as f64)
        .collect();
    angles.sort_by(f64::total_cmp);
    let mut v: Vec<[f64; 2]> = angles
        .iter()
        .map(|&a| {
            let rho = rng.random_range(0.15..0.45);
            [centre[0] + rho * a.cos(), centre[1] + rho * a.sin()]
        })
        .collect();
    if rng.random_bool(0.5) {
        v.reverse(); // either orientation
    }
    v
}

/// The signed distance to random non-convex outlines, and to an L shape,
/// against dense sampling of the boundary (to the sampling's resolution)
/// and its refinement (to 1e-12), sign by the winding number.
#[test]
fn signed_distance_against_dense_boundary_sampling() {
    let mut rng = StdRng::seed_from_u64(1101);
    let l_shape = vec![
        [-0.3, -0.25],
        [0.35, -0.25],
        [0.35, 0.05],
        [0.02, 0.05],
        [0.02, 0.3],
        [-0.3, 0.3],
    ];
    let mut polys = vec![l_shape];
    for k in 0..12 {
        polys.push(star(&mut rng, 5 + 3 * k));
    }
    for v in &polys {
        let poly = Polygon::new(v.clone()).unwrap();
        // The stored polygon is counter-clockwise with the same area.
        let shoelace: f64 = (0..v.len())
            .map(|i| {
                let (a, b) = (v[i], v[(i + 1) % v.len()]);
                0.5 * (a[0] * b[1] - b[0] * a[1])
            })
            .sum();
        rel(poly.area(), shoelace.abs(), 1e-12);
        let mut inside = 0;
        for _ in 0..300 {
            let q = [rng.random_range(-0.5..0.5), rng.random_range(-0.5..0.5)];
            let got = poly.signed_distance(q);
            let want = oracle_signed(v, q);
            assert!(
                (got - want).abs() <= 1e-12,
                "q = {q:?}: got {got}, oracle {want}"
            );
            // Dense sampling, 4000 points per edge (edges < 1 m): spacing
            // under 2.5e-4 m, so the sampled distance is above the true
            // one by at most spacing^2 / (8 d) away from the boundary.
            if want.abs() > 1e-2 {
                let s = sampled_distance(v, q, 4000);
                assert!(
                    s >= got.abs() - 1e-15 && s - got.abs() <= 1e-6,
                    "sampled {s}, got {got}"
                );
            }
            if got > 0.0 {
                inside += 1;
            }
        }
        assert!(inside > 10, "the points test the inside too");
    }
}

/// SPEC 11.1's fact: four casters at 45, 135, 225, 315 deg in a 0.6 x 0.6
/// square, r 0.05, t 0.03, b 0.03: `s = 0.0813941` m, inside for
/// `h <= sqrt(2) (0.3 - s) = 0.309155`, clear of each other for
/// `h >= sqrt(2) s = 0.115109` (g crosses 0 exactly there).
#[test]
fn spec_fact_square_base() {
    let spec: GeometrySpec =
        serde_json::from_value(json!({"outline": {"rectangle": [0.6, 0.6]}})).unwrap();
    let geo = spec.validate().unwrap();
    let betas: Vec<f64> = [45.0_f64, 135.0, 225.0, 315.0]
        .iter()
        .map(|d| d.to_radians())
        .collect();
    let p = caster(0.03, 0.05, 0.2, 0.03);
    let s = geo.swept_radius(&p);
    printed(s, 0.081_394_1, 7);
    rel(s, (0.08_f64.powi(2) + 0.015_f64.powi(2)).sqrt(), 1e-15);
    let h_in = 2f64.sqrt() * (0.3 - s);
    let h_clear = 2f64.sqrt() * s;
    printed(h_in, 0.309_155, 6);
    printed(h_clear, 0.115_109, 6);
    let at = |h: f64| {
        let q = caster(0.03, 0.05, h, 0.03);
        (
            geo.caster_inside(&q, &betas).unwrap(),
            geo.caster_clearance(&q, &betas).unwrap(),
        )
    };
    let (gi, _) = at(h_in);
    assert!(gi.abs() < 1e-12, "inside on its bound: {gi}");
    let (_, gc) = at(h_clear);
    assert!(gc.abs() < 1e-12, "clear on its bound: {gc}");
    assert!(at(h_in * 1.001).0 > 0.0 && at(h_in * 0.999).0 < 0.0);
    assert!(at(h_clear * 0.999).1 > 0.0 && at(h_clear * 1.001).1 < 0.0);
    // In between, g by the closed form: d = 0.3 - h / sqrt(2).
    let h = 0.21;
    let (gi, gc) = at(h);
    rel(gi, (s - (0.3 - h / 2f64.sqrt())) / s, 1e-12);
    rel(gc, (2.0 * s - h * 2f64.sqrt()) / (2.0 * s), 1e-12);
}

/// `caster_inside` and `caster_clearance` against their definitions with
/// the oracle's distances, for random designs, placements, clearances and
/// housings in random outlines: agreement to 1e-9.
#[test]
fn footprint_constraints_against_the_oracle() {
    let mut rng = StdRng::seed_from_u64(11011);
    for trial in 0..60 {
        let v = star(&mut rng, 6 + trial % 9);
        let clearance = rng.random_range(0.0..0.02);
        let housing = if trial % 3 == 0 {
            rng.random_range(0.05..0.15)
        } else {
            0.0
        };
        let outline = if trial % 4 == 0 {
            Outline::Rectangle([rng.random_range(0.4..0.9), rng.random_range(0.3..0.8)])
        } else {
            Outline::Polygon(v.clone())
        };
        let geo: Geometry = GeometrySpec {
            outline: Some(outline.clone()),
            clearance,
            housing_radius: housing,
        }
        .validate()
        .unwrap();
        let verts = match &outline {
            Outline::Rectangle([l, w]) => vec![
                [-l / 2.0, -w / 2.0],
                [l / 2.0, -w / 2.0],
                [l / 2.0, w / 2.0],
                [-l / 2.0, w / 2.0],
            ],
            Outline::Polygon(v) => v.clone(),
        };
        let n = rng.random_range(2..7);
        let betas: Vec<f64> = (0..n).map(|_| rng.random_range(0.0..TAU)).collect();
        let p = caster(
            rng.random_range(0.01..0.05),
            rng.random_range(0.02..0.06),
            rng.random_range(0.05..0.3),
            rng.random_range(0.02..0.04),
        );
        let s = ((p.b + p.r).powi(2) + (p.t / 2.0).powi(2))
            .sqrt()
            .max(housing);
        let pts: Vec<[f64; 2]> = betas.iter().map(|&b| axis(p.h, b)).collect();
        let want_in = pts
            .iter()
            .map(|&q| (s + clearance - oracle_signed(&verts, q)) / (s + clearance))
            .fold(f64::NEG_INFINITY, f64::max);
        let mut want_clear = f64::NEG_INFINITY;
        for i in 0..n {
            for j in i + 1..n {
                let d = (pts[i][0] - pts[j][0]).hypot(pts[i][1] - pts[j][1]);
                want_clear = want_clear.max((2.0 * s + clearance - d) / (2.0 * s + clearance));
            }
        }
        let got_in = geo.caster_inside(&p, &betas).unwrap();
        let got_clear = geo.caster_clearance(&p, &betas).unwrap();
        assert!((got_in - want_in).abs() <= 1e-9, "{got_in} vs {want_in}");
        assert!(
            (got_clear - want_clear).abs() <= 1e-9,
            "{got_clear} vs {want_clear}"
        );
    }
    // Without an outline: neither constraint.
    let bare = GeometrySpec {
        outline: None,
        clearance: 0.01,
        housing_radius: 0.0,
    }
    .validate()
    .unwrap();
    let p = caster(0.02, 0.05, 0.3, 0.03);
    assert_eq!(bare.caster_inside(&p, &[0.0, 2.0]), None);
    assert_eq!(bare.caster_clearance(&p, &[0.0, 2.0]), None);
}

/// Bad polygons are refused with the vertex or the polygon named.
#[test]
fn polygon_validation() {
    let bad = |v: Vec<[f64; 2]>| Polygon::new(v).unwrap_err();
    assert!(bad(vec![[0.0, 0.0], [1.0, 0.0]]).1.contains("at least 3"));
    // A bow tie.
    let e = bad(vec![[0.0, 0.0], [0.3, 0.3], [0.3, 0.0], [0.0, 0.3]]);
    assert!(e.1.contains("self-intersecting"), "{e:?}");
    // A vertex touching another edge.
    let e = bad(vec![
        [0.0, 0.0],
        [0.4, 0.0],
        [0.4, 0.4],
        [0.2, 0.0],
        [0.0, 0.4],
    ]);
    assert!(e.1.contains("self-intersecting"), "{e:?}");
    // A spike folding back along its neighbour.
    let e = bad(vec![[0.0, 0.0], [0.4, 0.0], [0.2, 0.0], [0.1, 0.3]]);
    assert!(e.1.contains("self-intersecting"), "{e:?}");
    let e = bad(vec![[0.0, 0.0], [0.1, 0.1], [0.3, 0.3]]);
    assert!(e.1.contains("no area"), "{e:?}");
    let e = bad(vec![[0.0, 0.0], [0.3, 0.0], [0.3, 0.0], [0.0, 0.3]]);
    assert_eq!(e.0, Some(2));
    let e = bad(vec![[0.0, 0.0], [f64::NAN, 0.0], [0.0, 0.3]]);
    assert_eq!(e.0, Some(1));
    assert!(e.1.contains("finite"));
    // A collinear vertex on a straight edge is fine; so is either orientation.
    let ok = Polygon::new(vec![
        [0.0, 0.0],
        [0.2, 0.0],
        [0.4, 0.0],
        [0.4, 0.3],
        [0.0, 0.3],
    ])
    .unwrap();
    rel(ok.area(), 0.12, 1e-12);
    let cw = Polygon::new(vec![[0.0, 0.3], [0.4, 0.3], [0.4, 0.0], [0.0, 0.0]]).unwrap();
    rel(cw.area(), 0.12, 1e-12);
    assert!(cw.signed_distance([0.1, 0.1]) > 0.0);
}

// ------------------------------------------------------------- 11.2 --

/// `phi_dot` of a caster for a base twist, by (3.10): the inverse of the
/// wheel Jacobian in {B} (3.9) written from SPEC 1 and inverted by
/// nalgebra, its third row.
fn phi_dot_ik(p: &CasterParams, beta: f64, phi: f64, twist: [f64; 3]) -> f64 {
    let (sb, cb) = beta.sin_cos();
    let (sbp, cbp) = (beta + phi).sin_cos();
    let j = Matrix3::new(
        p.h * sb + p.b * sbp,
        p.r * cbp,
        p.h * sb,
        p.h * cb + p.b * cbp,
        -p.r * sbp,
        p.h * cb,
        1.0,
        0.0,
        1.0,
    );
    let q = j.try_inverse().unwrap() * Vector3::new(twist[0], twist[1], twist[2]);
    q[2]
}

/// The kinematic steering rate against the largest inverse-kinematics
/// steering rate over random twists (speed <= v_max, yaw <= yaw_rate_max)
/// and random steering orientations, at non-polar placements: never above
/// it, within 1e-3 of it, and the extreme twist found by hand attains it
/// to 1e-9.
#[test]
fn kinematic_steering_rate_against_inverse_kinematics() {
    let mut rng = StdRng::seed_from_u64(112);
    for trial in 0..6 {
        let p = caster(
            rng.random_range(0.012..0.06),
            rng.random_range(0.03..0.08),
            rng.random_range(0.15..0.4),
            0.03,
        );
        let v_max = rng.random_range(0.3..2.0);
        let yaw = if trial == 0 {
            0.0
        } else {
            rng.random_range(0.2..3.0)
        };
        let formula = sizing::kinematic_steering_rate(&p, v_max, yaw);
        rel(formula, (v_max + yaw * p.h) / p.b + yaw, 1e-15);
        let betas: Vec<f64> = (0..3).map(|_| rng.random_range(0.0..TAU)).collect();
        let mut best: f64 = 0.0;
        for _ in 0..60_000 {
            let beta = betas[rng.random_range(0..3)];
            let phi = rng.random_range(-PI..PI);
            let dir = rng.random_range(0.0..TAU);
            // Mostly on the boundary of the twist set (where the maximum is), some inside.
            let (v, w) = if rng.random_bool(0.8) {
                (v_max, if rng.random_bool(0.5) { yaw } else { -yaw })
            } else {
                (
                    v_max * rng.random_range(0.0..1.0_f64).sqrt(),
                    yaw * rng.random_range(-1.0..1.0),
                )
            };
            let twist = [v * dir.cos(), v * dir.sin(), w];
            best = best.max(phi_dot_ik(&p, beta, phi, twist).abs());
        }
        assert!(best <= formula * (1.0 + 1e-12), "{best} > {formula}");
        assert!(best >= formula * (1.0 - 1e-3), "{best} far below {formula}");
        // The extreme: phi = 0 and the axis's velocity along the wheel's
        // lateral direction (found by hand, not by the formula's code).
        for &beta in &betas {
            let (s, c) = beta.sin_cos();
            let twist = [-v_max * s, -v_max * c, yaw];
            let got = phi_dot_ik(&p, beta, 0.0, twist).abs();
            rel(got, formula, 1e-9);
        }
    }
}

fn appendix_a() -> (CasterParams, SizingSpec) {
    let path = root().join("problems/thesis-appendix-a.json");
    let v: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let p: CasterParams = serde_json::from_value(v["design"].clone()).unwrap();
    let s: SizingSpec = serde_json::from_value(v["sizing"].clone()).unwrap();
    (p, s)
}

/// SPEC 11.2's facts: the thesis's design (b 0.02, v_max 1.2) needs
/// 9.54930 rev/s, 42 972 rpm through its 75:1; a TidyBot++-class base
/// (b 0.014, v_max 0.5, 12.8:1) 5.68411 rev/s, 4 365 rpm. A number keeps
/// the thesis's constant (2 250 rpm).
#[test]
fn spec_facts_kinematic_turn_rate() {
    let (p, mut s) = appendix_a();
    assert_eq!(p.b, 0.02);
    let z = size(&p, 4, &s);
    rel(z.turn_rate, 0.5, 1e-15);
    rel(z.steer.motor_speed_rpm, 2250.0, 1e-12);
    s.steer.turn_rate = TurnRate::Kinematic;
    s.validate().unwrap();
    let z = size(&p, 4, &s);
    printed(z.turn_rate, 9.549_30, 5);
    rel(z.turn_rate, 1.2 / 0.02 / TAU, 1e-15);
    printed(z.steer.motor_speed_rpm, 42_972.0, 0);
    rel(
        z.steer.motor_speed_rpm,
        60.0 * 1.2 / 0.02 / TAU * 75.0,
        1e-12,
    );
    rel(z.steer.wheel_speed_rpm, 60.0 * 1.2 / 0.02 / TAU, 1e-12);

    let path = root().join("problems/tidybot-class.json");
    let (_, d) = isocaster::spec::load(&path).unwrap();
    let mut s = d.sizing.clone().unwrap();
    s.steer.turn_rate = TurnRate::Kinematic;
    let pm = d.model.physical().unwrap();
    let z = sizing::size_model(&d.caster, 4, &s, Some(&pm.data));
    assert_eq!(
        (d.caster.b, s.drive.v_max, s.steer.gear_ratio()),
        (0.014, 0.5, 12.8)
    );
    printed(z.turn_rate, 5.684_11, 5);
    printed(z.steer.motor_speed_rpm, 4_365.0, 0);
    // The coupled drive speed (SPEC 7) uses the same rate: driving at full
    // speed while steering at phi_dot_max.
    let phi_dot = 0.5 / 0.014;
    let want = 60.0 / TAU * (8.14 * 0.5 / d.caster.r + 3.571 * phi_dot);
    rel(z.drive.motor_speed_rpm, want, 1e-12);

    // With a yaw rate: (v + w h) / b + w, non-zero h off the thesis's.
    s.yaw_rate_max = 1.7;
    let z = sizing::size_model(&d.caster, 4, &s, Some(&pm.data));
    let phi_dot = (0.5 + 1.7 * 0.25516) / 0.014 + 1.7;
    rel(z.turn_rate, phi_dot / TAU, 1e-12);
    rel(z.steer.motor_speed_rpm, 60.0 * phi_dot / TAU * 12.8, 1e-12);
    rel(
        z.drive.motor_speed_rpm,
        60.0 / TAU * (8.14 * 0.5 / d.caster.r + 3.571 * phi_dot),
        1e-12,
    );
}

// ------------------------------------------------------------- 11.5 --

/// `drive_peak_speed` and `steer_peak_speed` against the torque-speed line
/// solved by bisection: the speed at which the line still gives the peak
/// torque, `g = n / n* - 1`, and `g <= 0` exactly when the line's torque at
/// the required speed covers the peak torque; for several gear ratios (both
/// signs of g) and both models.
#[test]
fn peak_at_speed_against_the_torque_speed_line() {
    let cat = Catalogue::load(&root().join("problems/catalogues/frc-motors.json")).unwrap();
    let (p, mut s) = appendix_a();
    s.drive.motor = Some(
        cat.motor_spec("NEO", CurrentLimits::new(Some(60.0), Some(30.0)))
            .unwrap(),
    );
    s.steer.motor = Some(
        cat.motor_spec("CIM", CurrentLimits::new(Some(60.0), Some(30.0)))
            .unwrap(),
    );
    s.drive.safety_factor = 1.0;
    s.drive.acceleration = 1.5;
    s.steer.angular_acceleration = 40.0;
    s.steer.turn_rate = TurnRate::Kinematic;
    let phys = isocaster::spec::load(&root().join("problems/tidybot-class.json"))
        .unwrap()
        .1;
    let mut signs = [0usize; 2];
    for physical in [None, phys.model.physical().map(|m| &m.data)] {
        for g_ratio in [3.0, 6.5, 12.0, 20.0, 40.0] {
            s.drive.stages = vec![g_ratio];
            s.steer.stages = vec![g_ratio * 4.0];
            let z = sizing::size_model(&p, 4, &s, physical);
            let c = sizing::constraints(Some(&z), 0.3, None);
            for (m, kind, line_of) in [
                (&z.drive, K::DrivePeakSpeed, s.drive.resolved_motor()),
                (&z.steer, K::SteerPeakSpeed, s.steer.resolved_motor()),
            ] {
                let l = line_of.unwrap().line.unwrap();
                let (free, stall) = (l.free_speed_rpm, l.stall_torque);
                let line = |n: f64| stall * (1.0 - n / free);
                let got = c.get(kind).unwrap();
                let t = m.motor_peak_torque;
                if t >= stall {
                    assert_eq!(got, f64::INFINITY);
                    continue;
                }
                // Bisection for n*: line(n*) = T_pk.
                let (mut lo, mut hi) = (0.0, free);
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if line(mid) > t { lo = mid } else { hi = mid }
                }
                let want = m.motor_speed_rpm / (0.5 * (lo + hi)) - 1.0;
                assert!(
                    (got - want).abs() <= 1e-9 * (1.0 + want.abs()),
                    "{got} vs {want}"
                );
                assert_eq!(got <= 0.0, line(m.motor_speed_rpm) >= t, "g = {got}");
                signs[usize::from(got <= 0.0)] += 1;
            }
        }
    }
    assert!(signs[0] > 0 && signs[1] > 0, "both signs tested: {signs:?}");

    // Without an acceleration (or with rated motors) there is no peak-at-speed check.
    s.drive.acceleration = 0.0;
    s.steer.angular_acceleration = 0.0;
    let z = size(&p, 4, &s);
    let c = sizing::constraints(Some(&z), 0.3, None);
    assert_eq!(c.get(K::DrivePeakSpeed), None);
    assert_eq!(c.get(K::SteerPeakSpeed), None);
    let (p, mut s) = appendix_a();
    s.drive.acceleration = 1.5;
    let z = size(&p, 4, &s);
    let c = sizing::constraints(Some(&z), 0.3, None);
    assert!(c.get(K::DriveTorque).is_some() && c.get(K::DrivePeakSpeed).is_none());
}

// ------------------------------------------------- through the binary --

fn evaluate_json(dir: &std::path::Path, name: &str, v: &Value) -> Value {
    let f = dir.join(format!("{name}.json"));
    std::fs::write(&f, v.to_string()).unwrap();
    let o = run(&["evaluate", f.to_str().unwrap(), "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    serde_json::from_slice(&o.stdout).unwrap()
}

fn constraint(e: &Value, name: &str) -> Option<f64> {
    e["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == name)
        .map(|c| c["value"].as_f64().unwrap())
}

/// `evaluate --json` of random designs in both models (off-centre,
/// non-polar placements, random non-convex outlines, clearances and
/// housings): `caster_inside`, `caster_clearance` and `footprint` against
/// the oracle to 1e-9.
#[test]
fn evaluate_reports_the_footprint_in_both_models() {
    let dir = tempfile::tempdir().unwrap();
    let mut rng = StdRng::seed_from_u64(11_0001);
    for base in ["thesis-appendix-a", "tidybot-class"] {
        let text = std::fs::read_to_string(root().join(format!("problems/{base}.json"))).unwrap();
        for k in 0..8 {
            let mut v: Value = serde_json::from_str(&text).unwrap();
            let n = rng.random_range(3..6);
            let mut angles: Vec<f64> = (0..n)
                .map(|i| 360.0 * i as f64 / n as f64 + rng.random_range(-20.0..20.0))
                .collect();
            angles[0] = 0.0;
            let p = caster(
                rng.random_range(0.012..0.04),
                rng.random_range(0.03..0.07),
                rng.random_range(0.18..0.3),
                rng.random_range(0.02..0.04),
            );
            for key in ["b", "r", "h", "t"] {
                v["design"][key] = json!(p.by_name(key).unwrap());
            }
            v["wheels"] = json!({"count": n, "placement": {"angles_deg": angles}});
            let poly = star(&mut rng, 7 + k);
            let clearance = rng.random_range(0.0..0.01);
            let housing = if k % 2 == 0 { 0.09 } else { 0.0 };
            v["geometry"] = json!({"outline": {"polygon": poly}, "clearance": clearance,
                                   "housing_radius": housing});
            let e = evaluate_json(dir.path(), &format!("{base}-{k}"), &v);
            let s = ((p.b + p.r).powi(2) + (p.t / 2.0).powi(2))
                .sqrt()
                .max(housing);
            let pts: Vec<[f64; 2]> = angles.iter().map(|a| axis(p.h, a.to_radians())).collect();
            let dmin = pts
                .iter()
                .map(|&q| oracle_signed(&poly, q))
                .fold(f64::INFINITY, f64::min);
            let mut spacing = f64::INFINITY;
            for i in 0..n {
                for j in 0..i {
                    spacing = spacing.min((pts[i][0] - pts[j][0]).hypot(pts[i][1] - pts[j][1]));
                }
            }
            let close = |a: f64, b: f64| assert!((a - b).abs() <= 1e-9, "{base} {k}: {a} vs {b}");
            close(
                constraint(&e, "caster_inside").unwrap(),
                (s + clearance - dmin) / (s + clearance),
            );
            close(
                constraint(&e, "caster_clearance").unwrap(),
                (2.0 * s + clearance - spacing) / (2.0 * s + clearance),
            );
            let f = &e["footprint"];
            close(f["swept_radius"].as_f64().unwrap(), s);
            close(f["edge_distance_min"].as_f64().unwrap(), dmin);
            close(f["axis_spacing_min"].as_f64().unwrap(), spacing);
            let feasible_fp = dmin >= s + clearance && spacing >= 2.0 * s + clearance;
            if !feasible_fp {
                assert_eq!(e["feasible"], false, "{base} {k}");
            }
        }
    }
}

/// The footprint in a job: with a 0.8 x 0.8 m outline the init template's
/// optimum has `caster_inside` active (g = 0), in `result.active` with a
/// sensitivity that a re-solve with the outline 1 mm larger confirms (the
/// nearest edge moves out by 1 mm, so g falls by 1 mm / (s + c)); base.svg
/// is written and shown in report.html; compare, sweep and pareto see it.
#[test]
fn caster_inside_binds_and_is_reported_everywhere() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("fit.json");
    let o = run(&["init", p.to_str().unwrap(), "-q"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
    assert_eq!(v["sizing"]["steer"]["turn_rate"], "kinematic");
    let solve = |v: &Value, tag: &str| -> Value {
        let f = dir.path().join(format!("{tag}.json"));
        std::fs::write(&f, v.to_string()).unwrap();
        let out = dir.path().join(tag);
        let o = run(&[
            "optimize",
            f.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "-q",
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        serde_json::from_str(&std::fs::read_to_string(out.join("result.json")).unwrap()).unwrap()
    };
    v["geometry"]["outline"] = json!({"rectangle": [0.8, 0.8]});
    let r = solve(&v, "tight");
    let e = &r["result"]["evaluation"];
    let g = constraint(e, "caster_inside").unwrap();
    assert!(g.abs() < 1e-9, "caster_inside g = {g}");
    let active = r["result"]["active"].as_array().unwrap();
    let entry = active
        .iter()
        .find(|a| a["name"] == "caster_inside")
        .expect("caster_inside is active");
    let mu = entry["sensitivity"].as_f64().unwrap();
    assert!(mu > 0.0, "{entry}");
    let s = e["footprint"]["swept_radius"].as_f64().unwrap();
    let c = e["footprint"]["clearance"].as_f64().unwrap();
    let f0 = e["metrics"]["objective"].as_f64().unwrap();
    let delta = 1e-3;
    v["geometry"]["outline"] = json!({"rectangle": [0.8 + 2.0 * delta, 0.8 + 2.0 * delta]});
    let f1 = solve(&v, "relaxed")["result"]["evaluation"]["metrics"]["objective"]
        .as_f64()
        .unwrap();
    let predicted = mu * delta / (s + c);
    let measured = f0 - f1;
    assert!(
        (measured - predicted).abs() <= 0.1 * predicted,
        "re-solve: {measured}, predicted {predicted}"
    );

    let out = dir.path().join("tight");
    let svg = std::fs::read_to_string(out.join("base.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("swept circle"));
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(html.contains("base.svg") && html.contains("caster_inside"));
    assert!(html.contains("swept circle, s = "));

    // compare: the template (outline too small for its r) is infeasible
    // with caster_inside its tightest constraint.
    let tight = dir.path().join("tight.json");
    let o = run(&[
        "compare",
        "--json",
        tight.to_str().unwrap(),
        out.join("result.json").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let cmp: Value = serde_json::from_slice(&o.stdout).unwrap();
    let start = cmp
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["file"].as_str().unwrap().ends_with("tight.json"))
        .unwrap();
    assert_eq!(start["tightest_constraint"], "caster_inside");
    assert_eq!(start["feasible"], false);

    // sweep: large wheels do not fit.
    let o = run(&[
        "sweep",
        tight.to_str().unwrap(),
        "--x",
        "r:0.03:0.1:8",
        "--json",
        "-o",
        dir.path().join("sweep").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let sw: Value = serde_json::from_slice(&o.stdout).unwrap();
    let last = sw["points"].as_array().unwrap().last().unwrap().clone();
    assert_eq!(last["tightest_constraint"], "caster_inside", "{last}");
    assert_eq!(last["feasible"], false);

    // pareto: every point respects the outline.
    let par = dir.path().join("par");
    let o = run(&[
        "pareto",
        tight.to_str().unwrap(),
        "--objectives",
        "translational,motor_torque",
        "--points",
        "3",
        "--out",
        par.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let mut points = 0;
    for entry in std::fs::read_dir(&par).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|x| x == "json") {
            let r: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
            let g = constraint(&r["result"]["evaluation"], "caster_inside").unwrap();
            assert!(g <= 1e-9, "{}: caster_inside {g}", path.display());
            points += 1;
        }
    }
    assert!(points >= 2);
}

/// The motor sheet says which steering rate it sized for and why: the
/// kinematic rate with its formula and numbers, or the given constant with
/// what a holonomic base would need.
#[test]
fn the_motor_sheet_says_which_steering_rate() {
    let o = run(&["motors", "problems/thesis-appendix-a.json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let md = stdout(&o);
    assert!(md.contains("sized for the given 0.5 rev/s"), "{md}");
    assert!(md.contains("9.5493 rev/s"), "{md}");
    assert!(md.contains("42972 rpm"), "{md}");
    let dir = tempfile::tempdir().unwrap();
    let mut v: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("problems/thesis-appendix-a.json")).unwrap(),
    )
    .unwrap();
    v["sizing"]["steer"]["turn_rate"] = json!("kinematic");
    v["sizing"]["yaw_rate_max"] = json!(0.8);
    let f = dir.path().join("k.json");
    std::fs::write(&f, v.to_string()).unwrap();
    let o = run(&["motors", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let md = stdout(&o);
    // (1.2 + 0.8 x 0.325) / 0.02 + 0.8 = 73.8 rad/s = 11.7456 rev/s.
    let rate = (1.2 + 0.8 * 0.325) / 0.02 + 0.8;
    assert!(md.contains("\"kinematic\""), "{md}");
    assert!(
        md.contains(&format!("= {} rad/s", isocaster::format::sheet(rate))),
        "{md}"
    );
    assert!(
        md.contains(&format!(
            "sized for {} rev/s",
            isocaster::format::sheet(rate / TAU)
        )),
        "{md}"
    );
    let e = evaluate_json(dir.path(), "k2", &v);
    rel(
        e["sizing"]["steer"]["motor_speed_rpm"].as_f64().unwrap(),
        60.0 * rate / TAU * 75.0,
        1e-12,
    );
}

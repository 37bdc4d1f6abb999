//! Constant curves (issue 21 item 2). In the physical model `A_phys` does
//! not depend on the steering angle, so under the heading pattern (every
//! wheel rolling along the heading `a`, `phi_i = a - beta_i`) the
//! translational block of `Lambda_aug` turns rigidly with the heading:
//! `T(a) = R(-a) T(0) R(-a)^T` (angles clockwise, as the thesis measures
//! them). Its eigenvalues, so its condition number,
//! are the same at every heading: the "worst angle" is noise, and the
//! results say "constant over heading" instead.

use crate::common::*;
use crate::physical::{Rng, random_caster, random_motors, random_physical};
use isocaster::physical;
use nalgebra::Matrix2;

#[test]
fn the_translational_block_turns_rigidly_with_the_heading() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for case in 0..60 {
        let p = random_caster(&mut rng);
        let (_, ph) = random_physical(&mut rng);
        let motors = random_motors(&mut rng);
        let n = 2 + case % 6;
        // Non-polar placements: random angles, unsorted.
        let betas: Vec<f64> = (0..n).map(|_| rng.uniform(-3.1, 3.1)).collect();
        let block = |a: f64| {
            let phis: Vec<f64> = betas.iter().map(|b| a - b).collect();
            let l = physical::lambda_aug(&p, &ph, &motors, &betas, &phis);
            Matrix2::new(l[(0, 0)], l[(0, 1)], l[(1, 0)], l[(1, 1)])
        };
        let t0 = block(0.0);
        for a in [0.37, 1.9, -2.6, 4.4] {
            // The thesis measures the heading clockwise (wheel i rolls along
            // (cos a, -sin a) in {B}, SPEC 1), so the block turns by -a.
            let (s, c) = f64::sin_cos(-a);
            let r = Matrix2::new(c, -s, s, c);
            let want = r * t0 * r.transpose();
            let got = block(a);
            let err = (got - want).abs().max() / want.abs().max();
            assert!(err <= 1e-12, "case {case}, a {a}: {err:e}");
        }
        // Not trivially isotropic: the block is not a multiple of I, so the
        // rotation is what keeps kappa constant.
        let aniso = (t0[(0, 0)] - t0[(1, 1)]).abs() + t0[(0, 1)].abs();
        assert!(aniso > 1e-6 * t0.abs().max(), "case {case}");
    }
}

#[test]
fn results_say_constant_over_heading_instead_of_a_worst_angle() {
    // The XR4000 (physical model, heading pattern): constant.
    let o = run(&[
        "evaluate",
        root().join("problems/xr4000.json").to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let e: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let m = &e["metrics"];
    assert_eq!(m["constant"], true, "{m}");
    let (max, min) = (
        m["kappa_max"].as_f64().unwrap(),
        m["kappa_min"].as_f64().unwrap(),
    );
    assert!(max - min <= 1e-12 * max, "{max} {min}");
    let o = run(&[
        "evaluate",
        root().join("problems/xr4000.json").to_str().unwrap(),
    ]);
    let text = stdout(&o);
    assert!(text.contains("(constant over heading)"), "{text}");
    assert!(!text.contains("(at "), "{text}");
    // The thesis model's curve varies (its link-3 terms depend on phi):
    // a worst angle, and `constant` false.
    let f = root().join("problems/thesis-four-wheel.json");
    let o = run(&["evaluate", f.to_str().unwrap(), "--json"]);
    let e: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(e["metrics"]["constant"], false);
    let o = run(&["evaluate", f.to_str().unwrap()]);
    assert!(stdout(&o).contains("(at 0 deg)"), "{}", stdout(&o));
}

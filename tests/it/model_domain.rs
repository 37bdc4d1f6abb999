//! What the physical model can evaluate (issue 18 items 4 and 7): a design
//! it cannot evaluate is infeasible, never an internal error or a hang, and
//! inputs beyond its domain are refused naming the key.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use serde_json::{Value, json};

use crate::common::{bin, stderr};

/// `problems/gear-ratio.json` (physical model, gear ratios free) edited by
/// `edit`, with a short solver run, written to `dir`.
fn gear_ratio(dir: &Path, edit: impl FnOnce(&mut Value)) -> PathBuf {
    let text =
        std::fs::read_to_string(crate::common::root().join("problems/gear-ratio.json")).unwrap();
    let mut pf: Value = serde_json::from_str(&text).unwrap();
    pf["solver"] = json!({"restarts": 1, "iterations": 5, "population": 8});
    edit(&mut pf);
    let path = dir.join("problem.json");
    std::fs::write(&path, serde_json::to_string_pretty(&pf).unwrap()).unwrap();
    path
}

fn run(args: &[&str]) -> (Option<i32>, String) {
    let o = bin().args(args).output().unwrap();
    (o.status.code(), stderr(&o))
}

fn refused(code: Option<i32>, err: &str, needles: &[&str]) {
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    for n in needles {
        assert!(err.contains(n), "no {n:?} in {err}");
    }
}

/// A centre of mass 30 m off the centre (inside the documented 100 m) with
/// `acceleration_min`: the constraints come out NaN around the optimum.
/// Before, the active-set SVD ran forever on them (or panicked "Singular
/// value was NaN"); now the job ends, infeasible, with no internal error.
#[test]
fn a_far_centre_of_mass_is_infeasible_not_an_internal_error() {
    let dir = tempfile::tempdir().unwrap();
    let p = gear_ratio(dir.path(), |pf| {
        pf["physical"]["chassis"]["com"] = json!([30, 0]);
    });
    let out = dir.path().join("out");
    let t0 = Instant::now();
    let (code, err) = run(&[
        "optimize",
        p.to_str().unwrap(),
        "-q",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(t0.elapsed() < Duration::from_secs(60));
    assert!(!err.contains("internal error"), "{err}");
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("no feasible design found"), "{err}");
    let r: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("result.json")).unwrap()).unwrap();
    assert_eq!(r["result"]["feasible"], json!(false));
}

/// Gear ratios whose every design reflects far more rotor inertia than the
/// model evaluates: refused before any work, naming the key and the limit.
/// Before: "internal error: Singular value was NaN".
#[test]
fn ratio_bounds_beyond_the_model_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let p = gear_ratio(dir.path(), |pf| {
        pf["variables"]["drive_ratio"] = json!([1e10, 2e10]);
    });
    let (code, err) = run(&["optimize", p.to_str().unwrap(), "-q", "-o", "/nonexistent"]);
    refused(
        code,
        &err,
        &[
            "problem.json: variables.drive_ratio: upper bound 2e10 is beyond what the physical model evaluates",
            "at most 100000 (the whole search box",
        ],
    );
    // At the limit it runs.
    let p = gear_ratio(dir.path(), |pf| {
        pf["variables"]["drive_ratio"] = json!([1e4, 1e5]);
    });
    let out = dir.path().join("out");
    let (code, err) = run(&[
        "optimize",
        p.to_str().unwrap(),
        "-q",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(code == Some(0) || code == Some(1), "{err}");
    assert!(!err.contains("internal error"), "{err}");
}

/// The motors' rotors have the limits of `physical.rotors`: rotor inertia
/// at most 1e6 kg m^2, gear ratio and coupling at most 1e5 in magnitude;
/// both sides of each limit.
#[test]
fn motor_rotors_beyond_the_model_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&str, Value, Value, &str); 3] = [
        (
            "/sizing/drive/motor/rotor_inertia",
            json!(1e6),
            json!(1e300),
            "sizing.drive.motor.rotor_inertia: 1e300 is beyond what the physical model evaluates: at most 1000000 kg m^2",
        ),
        (
            "/sizing/drive/coupling",
            json!(-1e5),
            json!(1e308),
            "sizing.drive.coupling: 1e308 is beyond what the physical model evaluates: at most 100000",
        ),
        (
            "/sizing/steer/stages",
            json!([1e5]),
            json!([1e3, 101]),
            "sizing.steer.stages: 101000 is beyond what the physical model evaluates: at most 100000",
        ),
    ];
    for (ptr, ok, bad, msg) in cases {
        for (v, accepted) in [(ok, true), (bad, false)] {
            let p = gear_ratio(dir.path(), |pf| {
                let mut at = &mut *pf;
                for k in ptr.split('/').skip(1) {
                    at = &mut at[k];
                }
                *at = v.clone();
                pf.as_object_mut().unwrap().remove("variables");
                pf.as_object_mut().unwrap().remove("solver");
            });
            let (code, err) = run(&["evaluate", p.to_str().unwrap()]);
            if accepted {
                assert_eq!(code, Some(0), "{ptr} = {v}: {err}");
            } else {
                refused(code, &err, &[msg]);
            }
        }
    }
}

/// A gear ratio's range wider than the solver searches is refused with the
/// limit (before: [1, 1e300] returned the seed ratio 12 and objective
/// 0.3069 as the optimum); the widest range allowed in the physical model,
/// [1, 1e5], finds a better ratio inside (about 16.4), as [1, 60] does.
#[test]
fn wide_ratio_bounds_are_refused_and_wide_allowed_ones_are_searched() {
    let dir = tempfile::tempdir().unwrap();
    for base in ["gear-ratio", "motor-limits"] {
        let text =
            std::fs::read_to_string(crate::common::root().join(format!("problems/{base}.json")))
                .unwrap();
        let mut pf: Value = serde_json::from_str(&text).unwrap();
        pf["variables"]["drive_ratio"] = json!([1, 1e300]);
        let p = dir.path().join(format!("{base}.json"));
        std::fs::write(&p, pf.to_string()).unwrap();
        let (code, err) = run(&["optimize", p.to_str().unwrap(), "-q", "-o", "/nonexistent"]);
        refused(
            code,
            &err,
            &[
                "variables.drive_ratio: bounds [1, 1e300] are wider than the solver can search: upper at most 1000000 x lower",
            ],
        );
    }
    let p = gear_ratio(dir.path(), |pf| {
        pf["variables"] = json!({"b": [0.01, 0.1], "drive_ratio": [1, 1e5]});
        pf["solver"] = json!({"restarts": 2, "seed": 1});
    });
    // The seed design's own objective, from `evaluate`.
    let o = bin()
        .args(["evaluate", p.to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    let seed: Value = serde_json::from_slice(&o.stdout).unwrap();
    let seed_objective = seed["metrics"]["objective"].as_f64().unwrap();
    let out = dir.path().join("out");
    let (code, err) = run(&[
        "optimize",
        p.to_str().unwrap(),
        "-q",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    let r: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("result.json")).unwrap()).unwrap();
    let g = r["sizing"]["drive"]["stages"][0].as_f64().unwrap();
    let best = r["result"]["evaluation"]["metrics"]["objective"]
        .as_f64()
        .unwrap();
    assert!(g > 12.5 && g < 1e5 * (1.0 - 1e-6), "ratio {g}");
    assert!(
        best < seed_objective * 0.9,
        "{best} vs the seed's {seed_objective}"
    );
}

/// The physical model's kappa near singular (issue 18 item 7): a heavy
/// rotor reflected through a small offset makes `Lambda_aug` nearly
/// singular; the fast path's error bound flags such samples and they are
/// recomputed in double-double. The reference shares no code with the
/// evaluation: under the heading pattern every caster points the way the
/// base moves, so in that frame the translational block is
/// `M I + n T_E` with `T_E` from the joint velocities of a pure
/// translation `(vx, vy)` at `phi = 0`, `q_dot = (vy / b, vx / r, -vy / b)`:
/// the fork and wheel give `diag(A_rr / r^2, A_ss / b^2)` and each rotor,
/// turning at `c_rho vx / r - c_phi vy / b`, its rank-one share; whatever
/// the placement, every heading gives the same kappa.
#[test]
fn a_nearly_singular_physical_base_is_computed_to_1e_9() {
    use isocaster::exact::Dd;
    let (b, r, h, t, m1, m2) = (0.023, 0.061, 0.27, 0.03, 1.3, 2.1);
    let (mass, e, fork_yaw, spin, wheel_yaw) = (37.0, 0.017, 0.0031, 0.0024, 0.0013);
    let dir = tempfile::tempdir().unwrap();
    // (rotors as (J, c_phi, c_rho), placement angles in degrees)
    type Rotors<'a> = &'a [(f64, f64, f64)];
    let cases: [(Rotors, [f64; 4]); 4] = [
        (&[(1e6, 1e4, 0.0)], [0.0, 90.0, 180.0, 270.0]),
        (&[(1e6, 1e4, 0.0)], [0.0, 97.3, 181.1, 265.9]),
        (
            &[(3.7e2, 2.3e3, 1.7e2), (5.1e-5, 12.8, 0.0)],
            [0.0, 90.0, 180.0, 270.0],
        ),
        // An ordinary base: the fast path alone, the same answer.
        (
            &[(5.8e-5, 12.8, 0.0), (5.8e-5, 0.0, 8.14)],
            [12.0, 101.0, 199.0, 288.0],
        ),
    ];
    for (rotors, angles) in cases {
        let rot: Vec<Value> = rotors
            .iter()
            .map(|&(j, s, w)| json!({"inertia": j, "steer": s, "wheel": w}))
            .collect();
        let pf = json!({
            "name": "heavy-rotor",
            "model": "physical",
            "wheels": {"count": 4, "placement": {"angles_deg": angles}},
            "design": {"b": b, "r": r, "h": h, "t": t, "m1": m1, "m2": m2},
            "physical": {
                "chassis": {"mass": mass, "yaw_inertia": 1.9},
                "fork": {"com_offset": e, "yaw_inertia": fork_yaw},
                "wheel": {"spin_inertia": spin, "yaw_inertia": wheel_yaw},
                "rotors": rot
            },
            "objective": {"metric": "translational", "steering": "heading", "samples": 36}
        });
        let path = dir.path().join("p.json");
        std::fs::write(&path, pf.to_string()).unwrap();
        let o = bin()
            .args(["evaluate", path.to_str().unwrap(), "--json"])
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let v: Value = serde_json::from_slice(&o.stdout).unwrap();
        let got = v["metrics"]["kappa_max"].as_f64().unwrap();
        let kmin = v["metrics"]["kappa_min"].as_f64().unwrap();
        // The reference, in double-double.
        let d = Dd::from;
        let (bd, rd) = (d(b), d(r));
        let a_ss = d(wheel_yaw) + d(fork_yaw) + d(m2) * d(e) * d(e);
        let a_rr = (d(m1) + d(m2)) * rd * rd + d(spin);
        let (mut txx, mut txy, mut tyy) = (a_rr / (rd * rd), d(0.0), a_ss / (bd * bd));
        for &(j, s, w) in rotors {
            // Rate per unit vx: c_rho / r; per unit vy: -c_phi / b.
            let (gx, gy) = (d(w) / rd, -(d(s) / bd));
            txx = txx + d(j) * gx * gx;
            txy = txy + d(j) * gx * gy;
            tyy = tyy + d(j) * gy * gy;
        }
        let n = d(4.0);
        let (txx, txy, tyy) = (d(mass) + n * txx, n * txy, d(mass) + n * tyy);
        let m0 = (txx + tyy) * 0.5;
        let u = (txx - tyy) * 0.5;
        let hi = m0 + (u * u + txy * txy).sqrt();
        let lo = (txx * tyy - txy * txy) / hi;
        let want = (hi / lo).to_f64();
        let rel = |x: f64| (x - want).abs() / want;
        assert!(
            rel(got) <= 1e-9 && rel(kmin) <= 1e-9,
            "{rotors:?} at {angles:?}: kappa max {got:e}, min {kmin:e}, reference {want:e}"
        );
    }
}

/// The physical model's parameter lists come from the one parameter table
/// (issue 19 item 5): it uses `b, r, h, t, m1, m2` (the free ones), checks
/// those and `w` (a default, so always a value), and neither list has `m3`;
/// the table's `models` column says the same.
#[test]
fn the_physical_parameter_lists_follow_the_parameter_table() {
    use isocaster::model::{PARAMS, PHYSICAL_PARAMS, PHYSICAL_VARIABLES};
    assert_eq!(PHYSICAL_VARIABLES, ["b", "r", "h", "t", "m1", "m2"]);
    assert_eq!(PHYSICAL_PARAMS, ["b", "r", "h", "t", "w", "m1", "m2"]);
    for p in &PARAMS {
        assert_eq!(
            PHYSICAL_VARIABLES.contains(&p.name),
            p.models.contains("physical"),
            "{}",
            p.name
        );
    }
}

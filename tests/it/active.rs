//! The active set of an optimum and its sensitivities (issue 12 item 3),
//! checked against re-solves with the bound or the limit moved.
//!
//! Tolerance: a multiplier predicts the first-order change of the optimum,
//! `delta f = sensitivity * d`, valid while the active set stays the same.
//! Bounds move by 1 % of the variable's range, constraints by `e = 1e-4`
//! (free-placement's stability margin hits `b`'s upper bound after 0.02 %
//! of `b`'s travel, so `e = 0.01` changes the active set there: predicted
//! 8.8e-5, re-solve 1.4e-5). The neglected second-order term is of
//! relative size `O(d)`: measured 0-1.5 % for every entry below. The
//! re-solve is exact to ~1e-10 (all starts agree to 10 digits) against
//! changes of 2e-7 .. 1e-4. The test asks for 10 %, which a wrong sign, a
//! missing factor (range, 100 %) or an unscaled gradient would all fail by
//! far.

use crate::common::*;

use isocaster::optimize::{self, Job, Overrides, active::ActiveEntry, problem::JobMonitor};
use isocaster::spec;
use serde_json::Value;

fn problem(name: &str) -> Value {
    let path = root().join(format!("problems/{name}.json"));
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Optimum objective and `result.active` of the problem `v`.
fn solve(v: &Value) -> (f64, Vec<ActiveEntry>) {
    let path = root().join("problems/relaxed.json");
    let pf = spec::parse(&serde_json::to_string(v).unwrap(), &path).unwrap();
    let job = Job::prepare(&pf, &path, &Overrides::default()).unwrap();
    let shared = JobMonitor::new();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let res = pool.install(|| optimize::run(&job, &shared));
    assert!(res.feasible());
    let (rf, _) = optimize::result::result_file(&pf, &job, &res, None, &[]);
    let r = rf.result.unwrap();
    (res.best().assessment.objective, r.active)
}

/// `v` with entry `a` relaxed; returns the relaxed problem and the size of
/// the relaxation in the entry's unit.
fn relax(v: &Value, a: &ActiveEntry) -> (Value, f64) {
    let mut v = v.clone();
    if a.kind == "bound" {
        let b = &mut v["variables"][&a.name];
        let (lo, hi) = (b[0].as_f64().unwrap(), b[1].as_f64().unwrap());
        let d = 0.01 * (hi - lo);
        match a.bound.as_deref() {
            Some("upper") => b[1] = (hi + d).into(),
            Some("lower") => b[0] = (lo - d).into(),
            other => panic!("bound {other:?}"),
        }
        (v, d)
    } else {
        let e = 1e-4;
        match a.name.as_str() {
            // g = speed / max_speed - 1 <= e  <=>  max speed (1 + e).
            "drive_speed" => {
                let m = &mut v["sizing"]["drive"]["motor"]["max_speed_rpm"];
                *m = (m.as_f64().unwrap() * (1.0 + e)).into();
            }
            // g = (m_min - m) / m_min <= e  <=>  m_min (1 - e).
            "stability_margin" => {
                let m = &mut v["constraints"]["stability_margin_min"];
                *m = (m.as_f64().unwrap() * (1.0 - e)).into();
            }
            other => panic!("no relaxation for {other}"),
        }
        (v, e)
    }
}

fn names(active: &[ActiveEntry]) -> Vec<String> {
    active
        .iter()
        .map(|a| match &a.bound {
            Some(b) => format!("{}:{b}", a.name),
            None => a.name.clone(),
        })
        .collect()
}

/// Every entry's sensitivity predicts the re-solved objective to 10 %
/// (flat variables have none: nothing to relax).
fn check_against_resolves(name: &str, v: &Value, f0: f64, active: &[ActiveEntry]) {
    for a in active.iter().filter(|a| a.kind != "flat") {
        let (relaxed, d) = relax(v, a);
        let (f1, _) = solve(&relaxed);
        let actual = f0 - f1;
        let predicted = a.sensitivity * d;
        eprintln!(
            "{name}: {} {}: predicted {predicted:.4e}, re-solve {actual:.4e} ({:+.2} %)",
            a.kind,
            a.name,
            100.0 * (predicted - actual) / actual
        );
        assert!(actual > 0.0, "{name} {}: relaxing did not improve", a.name);
        assert!(
            (predicted - actual).abs() <= 0.1 * actual.abs(),
            "{name} {}: predicted {predicted}, re-solve {actual}",
            a.name
        );
    }
}

#[test]
fn thesis_four_wheel_drive_speed_and_b_bound_with_checked_sensitivities() {
    let v = problem("thesis-four-wheel");
    let (f0, active) = solve(&v);
    let n = names(&active);
    assert!(n.contains(&"drive_speed".to_string()), "{n:?}");
    assert!(n.contains(&"b:upper".to_string()), "{n:?}");
    for a in &active {
        assert!(a.sensitivity > 0.0, "{a:?}");
        if a.kind == "constraint" {
            assert!(a.value.abs() < 1e-6, "{a:?}");
        }
    }
    check_against_resolves("thesis-four-wheel", &v, f0, &active);
}

#[test]
fn free_placement_drive_speed_and_stability_margin_both_active() {
    let v = problem("free-placement");
    let (f0, active) = solve(&v);
    let cons: Vec<&str> = active
        .iter()
        .filter(|a| a.kind == "constraint")
        .map(|a| a.name.as_str())
        .collect();
    assert_eq!(cons, ["drive_speed", "stability_margin"]);
    check_against_resolves("free-placement", &v, f0, &active);
}

#[test]
fn table_4_1_six_of_seven_variables_on_bounds() {
    let v = problem("table-4-1");
    let (f0, active) = solve(&v);
    let bounds = active.iter().filter(|a| a.kind == "bound").count();
    let free = v["variables"].as_object().unwrap().len();
    assert_eq!((bounds, free), (6, 7), "{:?}", names(&active));
    check_against_resolves("table-4-1", &v, f0, &active);
}

/// The summary and `result.json` carry the active set.
#[test]
fn optimize_writes_the_active_set() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let o = run(&[
        "optimize",
        root()
            .join("problems/thesis-four-wheel.json")
            .to_str()
            .unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("Why the optimum is here"), "{err}");
    assert!(
        err.contains("upper bound") && err.contains("drive_speed"),
        "{err}"
    );
    let r: Value = crate::schema::read_result(&out.join("result.json"));
    let active = r["result"]["active"].as_array().unwrap();
    assert!(
        active
            .iter()
            .any(|a| a["name"] == "b" && a["kind"] == "bound")
    );
    // The result (with its active set) still reads as a problem file.
    let o = run(&["evaluate", out.join("result.json").to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// A gear ratio at a bound is in the active set like any parameter, with a
/// sensitivity that predicts the re-solve (the ratios were left out before:
/// a steering ratio pinned at its bound was silent).
#[test]
fn a_gear_ratio_at_its_bound_is_active_with_a_checked_sensitivity() {
    let mut v = problem("gear-ratio");
    // The free optimum's drive ratio is 16.36 (where the drive speed
    // binds): a bound at 14 holds it below.
    v["variables"]["drive_ratio"] = serde_json::json!([1.0, 14.0]);
    let (f0, active) = solve(&v);
    let n = names(&active);
    assert!(n.contains(&"drive_ratio:upper".to_string()), "{n:?}");
    assert!(!n.contains(&"drive_speed".to_string()), "{n:?}");
    let a = active.iter().find(|a| a.name == "drive_ratio").unwrap();
    assert_eq!(a.unit, "per unit of ratio");
    assert!((a.value - 14.0).abs() < 1e-9 * 14.0, "{a:?}");
    check_against_resolves("gear-ratio", &v, f0, &active);
}

/// What holds each variable (report.html, issue 21 item 7) at the
/// gear-ratio optimum: `b` nothing (flat: the acceleration objective does
/// not depend on it, the result keeps the problem's 0.02 m), the drive
/// ratio the drive motor's speed limit (active, g = 0), the steering ratio
/// nothing (interior, zero gradient); in the order of the search space.
#[test]
fn holds_name_the_bound_the_constraint_or_a_zero_gradient() {
    let path = root().join("problems/gear-ratio.json");
    let pf = spec::read(&path).unwrap();
    let job = Job::prepare(&pf, &path, &Overrides::default()).unwrap();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let res = pool.install(|| optimize::run(&job, &JobMonitor::new()));
    let (x, flat) = optimize::result::result_x(&job, &res);
    let holds = optimize::active::holds(&job, &x, &flat, &[]);
    let names: Vec<&str> = holds.iter().map(|h| h.name.as_str()).collect();
    assert_eq!(names, ["b", "drive_ratio", "steer_ratio"]);
    assert_eq!(holds[0].held_by, "nothing (flat)", "{:?}", holds[0]);
    assert_eq!(holds[0].value, 0.02);
    assert!(holds[0].why.contains(" m is as good"), "{:?}", holds[0]);
    assert_eq!(holds[1].held_by, "drive_speed", "{:?}", holds[1]);
    assert!((holds[1].value - 16.3625).abs() < 1e-3, "{:?}", holds[1]);
    assert_eq!(holds[2].held_by, "nothing (interior)", "{:?}", holds[2]);
    assert!(holds[2].why.starts_with("zero gradient"), "{:?}", holds[2]);
    // A bound holds a variable: the drive ratio capped below its optimum.
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    v["variables"]["drive_ratio"][1] = serde_json::json!(14.0);
    let pf = spec::parse(&v.to_string(), &path).unwrap();
    let job = Job::prepare(&pf, &path, &Overrides::default()).unwrap();
    let res = pool.install(|| optimize::run(&job, &JobMonitor::new()));
    let (x, flat) = optimize::result::result_x(&job, &res);
    let holds = optimize::active::holds(&job, &x, &flat, &[]);
    assert_eq!(holds[1].held_by, "its upper bound", "{:?}", holds[1]);
    assert!(holds[1].why.contains("per unit of ratio"), "{:?}", holds[1]);
}

//! Flat directions (issue 21 item 1): a variable that neither the
//! objective nor any constraint depends on is reported as `flat`, keeps the
//! problem's value, and a sweep of it says "no effect" instead of naming a
//! best point.

use crate::common::{run, stderr, stdout};
use serde_json::Value;

/// A physical four-caster base with `b` and `h` free and nothing that
/// depends on `h`: its translational metric does not (every body's
/// translational kinetic energy is the same wherever its steering axis
/// sits), and there is no outline, sizing or stability margin. (In the
/// thesis model `h` is not flat: link 3, the rod of base, is `h` long.)
fn problem(h: f64, extra: &str) -> String {
    format!(
        r#"{{
  "name": "flat-h",
  "model": "physical",
  "wheels": {{ "count": 4, "placement": "polar" }},
  "design": {{ "b": 0.02, "r": 0.0625, "h": {h}, "t": 0.03, "m1": 1.3, "m2": 3.7 }},
  "physical": {{ "chassis": {{ "mass": 42.0, "yaw_inertia": 2.3, "com": [0.0, 0.0] }},
                "rotors": [{{ "name": "steering motor", "inertia": 3.1e-5, "steer": 17.0 }}] }},
  "objective": {{ "metric": "translational", "steering": "heading", "samples": 36 }},
  {extra}
  "variables": {{ "b": [0.01, 0.1], "h": [0.15, 0.45] }},
  "solver": {{ "name": "particle-swarm", "seed": 5, "restarts": 2, "iterations": 40 }}
}}"#
    )
}

fn optimize(text: &str) -> Value {
    let t = tempfile::tempdir().unwrap();
    let f = t.path().join("p.json");
    std::fs::write(&f, text).unwrap();
    let out = t.path().join("out");
    let o = run(&[
        "optimize",
        f.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let r: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("result.json")).unwrap()).unwrap();
    r
}

#[test]
fn a_variable_nothing_depends_on_is_flat_and_keeps_its_value() {
    let r = optimize(&problem(0.2837, ""));
    let active = r["result"]["active"].as_array().unwrap();
    let flat: Vec<&Value> = active.iter().filter(|a| a["kind"] == "flat").collect();
    assert_eq!(flat.len(), 1, "{active:?}");
    assert_eq!(flat[0]["name"], "h");
    assert_eq!(flat[0]["value"].as_f64(), Some(0.2837));
    assert_eq!(flat[0]["sensitivity"].as_f64(), Some(0.0));
    // The result keeps the problem's h, not the optimiser's.
    assert_eq!(r["design"]["h"].as_f64(), Some(0.2837));
    let notes = r["result"]["notes"].as_array().unwrap();
    assert!(
        notes
            .iter()
            .any(|n| n.as_str().unwrap().starts_with("h has no effect")),
        "{notes:?}"
    );
    // b is not flat: it moved from the problem's 0.02 and is not listed.
    assert!(!flat.iter().any(|a| a["name"] == "b"));
    assert_ne!(r["design"]["b"].as_f64(), Some(0.02));
}

#[test]
fn a_constraint_on_a_flat_variable_bounds_its_range() {
    // The stability margin depends on h, the objective does not: h stays
    // flat, and its feasible range starts where the margin binds. Four polar
    // casters: margin = (h / sqrt 2 - b) / h >= m_min, so h >= b / (1 / sqrt 2
    // - m_min), with b at its upper bound 0.1.
    let r = optimize(&problem(
        0.2837,
        r#""constraints": { "stability_margin_min": 0.05 },"#,
    ));
    assert_eq!(r["design"]["b"].as_f64(), Some(0.1));
    let active = r["result"]["active"].as_array().unwrap();
    let flat: Vec<&Value> = active.iter().filter(|a| a["kind"] == "flat").collect();
    assert_eq!(flat.len(), 1, "{active:?}");
    let note = r["result"]["notes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .find(|n| n.starts_with("h has no effect"))
        .unwrap()
        .to_string();
    let want = 0.1 / (std::f64::consts::FRAC_1_SQRT_2 - 0.05);
    let lo: f64 = note
        .split("any h in [")
        .nth(1)
        .and_then(|t| t.split(',').next())
        .unwrap()
        .parse()
        .unwrap();
    assert!((lo - want).abs() <= 1e-9 * want, "{lo} vs {want}: {note}");
    assert!(note.contains(", 0.45] m is as good"), "{note}");
    assert_eq!(r["design"]["h"].as_f64(), Some(0.2837));
}

#[test]
fn sweeping_a_flat_variable_says_no_effect() {
    let t = tempfile::tempdir().unwrap();
    let f = t.path().join("p.json");
    std::fs::write(&f, problem(0.2837, "")).unwrap();
    let sweep = |axis: &str| {
        let o = run(&[
            "sweep",
            f.to_str().unwrap(),
            "--x",
            axis,
            "-o",
            t.path().join(axis.replace(':', "_")).to_str().unwrap(),
            "--json",
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let j: Value = serde_json::from_str(&stdout(&o)).unwrap();
        (j, stderr(&o))
    };
    let (j, text) = sweep("h:0.15:0.45:13");
    assert_eq!(j["no_effect"], true, "{text}");
    assert!(j["best"].is_null());
    assert!(text.contains("no effect: objective is"), "{text}");
    assert!(text.contains("no point is the best"), "{text}");
    assert!(!text.contains("best ("), "{text}");
    let (j, text) = sweep("b:0.01:0.1:13");
    assert_eq!(j["no_effect"], false);
    assert!(j["best"].as_u64().is_some(), "{text}");
    assert!(text.contains("best feasible ("), "{text}");
}

/// A small effect is not flat: in the thesis model `h` moves the
/// translational objective a little (link 3, the rod of base, is `h`
/// long: about 1e-4 relative across [0.15, 0.45] m), far above the 1e-10
/// that counts as no effect.
#[test]
fn a_small_effect_is_not_flat() {
    let r = optimize(
        r#"{
  "name": "thesis-h",
  "wheels": { "count": 4, "placement": "polar" },
  "design": { "b": 0.02, "r": 0.0625, "h": 0.2837, "t": 0.03, "w": 0.1,
              "m1": 1.3, "m2": 3.7, "m3": 42.0 },
  "objective": { "metric": "translational", "steering": "heading", "samples": 36 },
  "variables": { "b": [0.01, 0.1], "h": [0.15, 0.45] },
  "solver": { "name": "particle-swarm", "seed": 5, "restarts": 2, "iterations": 40 }
}"#,
    );
    let active = r["result"]["active"].as_array().unwrap();
    assert!(!active.iter().any(|a| a["kind"] == "flat"), "{active:?}");
    assert_ne!(r["design"]["h"].as_f64(), Some(0.2837));
}

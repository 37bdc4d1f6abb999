//! The motors as design variables (SPEC 10): every combination optimised,
//! the best feasible chosen, all ranked; checked against independent jobs
//! with each motor written into the file by hand.

use crate::common::*;

use isocaster::optimize::choice::{Plan, run_plan};
use isocaster::optimize::{self, Job, Overrides, problem::JobMonitor};
use isocaster::spec;
use serde_json::{Value, json};

/// A small choice problem: the TidyBot-class base with two drive and two
/// steering candidates and two continuous variables.
fn problem() -> Value {
    let mut v: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("problems/tidybot-motor-choice.json")).unwrap(),
    )
    .unwrap();
    v["variables"]["drive_motor"] = json!(["NEO", "Kraken X60"]);
    v["variables"]["steer_motor"] = json!(["Falcon 500", "NEO Vortex"]);
    v["solver"] = json!({"name": "particle-swarm", "seed": 5, "restarts": 2, "iterations": 60});
    v
}

fn write(dir: &std::path::Path, name: &str, v: &Value) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, serde_json::to_string_pretty(v).unwrap()).unwrap();
    p
}

/// The plan's ranking equals independent jobs with each combination
/// written into the problem by hand (same seed), and the chosen one is the
/// best of them.
#[test]
fn choice_matches_brute_force_over_combinations() {
    // Files next to the shipped catalogue, so its relative path resolves.
    let dir = tempfile::tempdir_in(root().join("problems")).unwrap();
    let cat_rel = "../catalogues/frc-motors.json";
    let mut v = problem();
    v["sizing"]["drive"]["motor"]["catalogue"] = json!(cat_rel);
    v["sizing"]["steer"]["motor"]["catalogue"] = json!(cat_rel);
    let path = write(dir.path(), "choice.json", &v);
    let pf = spec::read(&path).unwrap();
    let plan = Plan::prepare(&pf, &path, &Overrides::default()).unwrap();
    assert_eq!(plan.entries.len(), 4);
    let pr = run_plan(&plan, &JobMonitor::new());
    let mut brute = Vec::new();
    for d in ["NEO", "Kraken X60"] {
        for s in ["Falcon 500", "NEO Vortex"] {
            let mut one = v.clone();
            one["variables"]
                .as_object_mut()
                .unwrap()
                .remove("drive_motor");
            one["variables"]
                .as_object_mut()
                .unwrap()
                .remove("steer_motor");
            one["sizing"]["drive"]["motor"]["name"] = json!(d);
            one["sizing"]["steer"]["motor"]["name"] = json!(s);
            let p = write(dir.path(), &format!("{d}-{s}.json"), &one);
            let pf1 = spec::read(&p).unwrap();
            let job = Job::prepare(&pf1, &p, &Overrides::default()).unwrap();
            let r = optimize::run(&job, &JobMonitor::new());
            brute.push((d, s, r.best().assessment.objective, r.feasible()));
        }
    }
    for c in &pr.candidates {
        let (_, _, obj, feas) = brute
            .iter()
            .find(|(d, s, _, _)| {
                c.motors.drive_motor.as_deref() == Some(*d)
                    && c.motors.steer_motor.as_deref() == Some(*s)
            })
            .expect("every combination ranked");
        assert_eq!(c.objective, Some(*obj), "{:?}", c.motors);
        assert_eq!(c.feasible, Some(*feas));
    }
    let best = brute
        .iter()
        .filter(|b| b.3)
        .min_by(|a, b| a.2.total_cmp(&b.2))
        .unwrap();
    let chosen = &plan.entries[pr.best].motors;
    assert_eq!(chosen.drive_motor.as_deref(), Some(best.0));
    assert_eq!(chosen.steer_motor.as_deref(), Some(best.1));
    assert_eq!(pr.candidates[0].rank, Some(1));
    assert!(
        pr.candidates
            .windows(2)
            .all(|w| !w[0].feasible.unwrap() <= !w[1].feasible.unwrap())
    );
    // The objectives differ between combinations (the motors' rotor
    // inertias and torques matter), so the test can tell them apart.
    assert!(brute.iter().any(|b| b.2 != brute[0].2));
}

/// The same choice for a seed on one thread and on two.
#[test]
fn choice_is_deterministic_and_thread_independent() {
    let dir = tempfile::tempdir_in(root().join("problems")).unwrap();
    let mut v = problem();
    v["sizing"]["drive"]["motor"]["catalogue"] = json!("../catalogues/frc-motors.json");
    v["sizing"]["steer"]["motor"]["catalogue"] = json!("../catalogues/frc-motors.json");
    let path = write(dir.path(), "choice.json", &v);
    let pf = spec::read(&path).unwrap();
    let plan = Plan::prepare(&pf, &path, &Overrides::default()).unwrap();
    let run_with = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| run_plan(&plan, &JobMonitor::new()))
    };
    let (a, b) = (run_with(1), run_with(2));
    assert_eq!(a.candidates, b.candidates);
    assert_eq!(a.best, b.best);
    for (x, y) in a.results.iter().zip(&b.results) {
        assert_eq!(x.best().x, y.best().x);
    }
}

/// The binary writes the ranking into result.json and motors.md, and the
/// result evaluates without the catalogue (its motors inline).
#[test]
fn optimize_writes_candidates_and_a_self_contained_result() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tempfile::tempdir_in(root().join("problems")).unwrap();
    let mut v = problem();
    v["sizing"]["drive"]["motor"]["catalogue"] = json!("../catalogues/frc-motors.json");
    v["sizing"]["steer"]["motor"]["catalogue"] = json!("../catalogues/frc-motors.json");
    let path = write(dir.path(), "choice.json", &v);
    let out = tmp.path().join("out");
    let o = run(&[
        "optimize",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let r: Value = crate::schema::read_result(&out.join("result.json"));
    let c = r["result"]["candidates"].as_array().unwrap();
    assert_eq!(c.len(), 4);
    assert_eq!(c[0]["rank"], 1);
    assert_eq!(r["sizing"]["drive"]["motor"]["name"], c[0]["drive_motor"]);
    assert!(r["sizing"]["drive"]["motor"]["datasheet"].is_object());
    assert!(r["variables"].get("drive_motor").is_none());
    let md = std::fs::read_to_string(out.join("motors.md")).unwrap();
    assert!(md.contains("## Motor combinations"), "{md}");
    // report.html lists the combinations once (issue 21 item 7).
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert_eq!(
        html.matches("<th>steer motor</th>").count(),
        1,
        "combinations twice"
    );
    // convergence.svg (issue 21 item 6): one best-so-far curve per
    // combination, each in the legend by rank, the chosen one wide.
    let conv = std::fs::read_to_string(out.join("convergence.svg")).unwrap();
    let texts = svg_texts(&conv);
    for (k, x) in c.iter().enumerate() {
        let label = format!(
            "{}. {} / {}{}",
            k + 1,
            x["drive_motor"].as_str().unwrap(),
            x["steer_motor"].as_str().unwrap(),
            if k == 0 { " (chosen)" } else { "" }
        );
        assert!(texts.contains(&label), "{label}: {texts:?}");
    }
    let curves: Vec<(String, String)> = conv
        .split("<polyline")
        .skip(1)
        .map(|p| {
            let attr = |k: &str| {
                let i = p.find(&format!("{k}=\"")).unwrap() + k.len() + 2;
                p[i..i + p[i..].find('"').unwrap()].to_string()
            };
            (attr("stroke"), attr("stroke-width"))
        })
        .filter(|(colour, _)| colour != "#3C3C3C") // the frame
        .collect();
    // Each curve and its legend glyph.
    assert_eq!(curves.len(), 2 * c.len(), "{curves:?}");
    let colours: std::collections::BTreeSet<&String> = curves.iter().map(|x| &x.0).collect();
    assert_eq!(colours.len(), c.len(), "{curves:?}");
    assert_eq!(
        curves.iter().filter(|x| x.1 == "4").count(),
        2,
        "{curves:?}"
    );
    // Moved away from every catalogue, it still evaluates and re-optimises.
    let moved = tmp.path().join("moved.json");
    std::fs::copy(out.join("result.json"), &moved).unwrap();
    let o = run(&["evaluate", moved.to_str().unwrap(), "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let e: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(
        e["metrics"]["objective"].as_f64(),
        r["result"]["evaluation"]["metrics"]["objective"].as_f64()
    );
    let o = run(&[
        "optimize",
        moved.to_str().unwrap(),
        "--out",
        tmp.path().join("re").to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

/// Bad motor lists exit 2 naming the key, before any work.
#[test]
fn bad_motor_lists_exit_2_naming_the_key() {
    let dir = tempfile::tempdir_in(root().join("problems")).unwrap();
    let base = {
        let mut v = problem();
        v["sizing"]["drive"]["motor"]["catalogue"] = json!("../catalogues/frc-motors.json");
        v["sizing"]["steer"]["motor"]["catalogue"] = json!("../catalogues/frc-motors.json");
        v
    };
    type Edit = Box<dyn Fn(&mut Value)>;
    let cases: Vec<(&str, Edit, &str)> = vec![
        (
            "unknown",
            Box::new(|v: &mut Value| v["variables"]["drive_motor"] = json!(["NEO", "Kraken X99"])),
            "variables.drive_motor[1]",
        ),
        (
            "twice",
            Box::new(|v: &mut Value| v["variables"]["steer_motor"] = json!(["NEO", "NEO"])),
            "variables.steer_motor[1]",
        ),
        (
            "word",
            Box::new(|v: &mut Value| v["variables"]["drive_motor"] = json!("every")),
            "variables.drive_motor",
        ),
        (
            "empty",
            Box::new(|v: &mut Value| v["variables"]["drive_motor"] = json!([])),
            "variables.drive_motor",
        ),
        (
            "ratings",
            Box::new(|v: &mut Value| {
                v["sizing"]["drive"]["motor"] = json!({"rated_torque": 0.2, "max_speed_rpm": 6000})
            }),
            "variables.drive_motor",
        ),
        (
            "limit",
            Box::new(|v: &mut Value| {
                // 200 A is within the Falcon 500's stall current (257 A), not the NEO's (181 A).
                v["variables"]["steer_motor"] = json!(["Falcon 500", "NEO"]);
                v["sizing"]["steer"]["motor"]["current_limit"] = json!(200)
            }),
            "sizing.steer.motor",
        ),
    ];
    for (name, edit, key) in cases {
        let mut v = base.clone();
        edit(&mut v);
        let p = write(dir.path(), &format!("{name}.json"), &v);
        let o = run(&[
            "optimize",
            p.to_str().unwrap(),
            "--out",
            dir.path().join("o").to_str().unwrap(),
            "--quiet",
        ]);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{name}: {e}");
        assert_eq!(e.trim_end().lines().count(), 1, "{name}: {e}");
        assert!(e.contains(key), "{name}: expected {key} in {e}");
        assert!(
            !dir.path().join("o").join("result.json").exists(),
            "{name}: work was done"
        );
    }
}

/// With the drive ratio free and the worst-direction acceleration as the
/// objective, the chosen motor and ratio agree with a brute-force scan over
/// the listed motors and a fine ratio grid (SPEC 9-10): the optimiser's
/// acceleration is at least the grid's best, and its ratio lies within a
/// grid step of the grid's best ratio for the same motor.
#[test]
fn motor_and_ratio_agree_with_a_brute_force_scan() {
    let dir = tempfile::tempdir_in(root().join("problems")).unwrap();
    let cat = "../catalogues/frc-motors.json";
    let names = ["NEO", "Falcon 500", "Kraken X60"];
    let mut v = problem();
    v["sizing"]["drive"]["motor"]["catalogue"] = json!(cat);
    v["sizing"]["steer"]["motor"]["catalogue"] = json!(cat);
    v["sizing"]["steer"]["motor"]["name"] = json!("Kraken X60");
    v["objective"]["metric"] = json!("linear_acceleration");
    v["objective"]["weights"] = json!({"max": 1.0, "mean": 0.0});
    v["objective"]["samples"] = json!(72);
    v["variables"] = json!({"drive_ratio": [3.0, 30.0], "drive_motor": names});
    v["solver"] = json!({"name": "particle-swarm", "seed": 9});
    let path = write(dir.path(), "ratio.json", &v);
    let out = dir.path().join("out");
    let o = run(&[
        "optimize",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let r: Value = crate::schema::read_result(&out.join("result.json"));
    let chosen = r["sizing"]["drive"]["motor"]["name"]
        .as_str()
        .unwrap()
        .to_string();
    let g_opt = r["sizing"]["drive"]["stages"][0].as_f64().unwrap();
    let a_opt = r["result"]["evaluation"]["acceleration"]["linear_min"]
        .as_f64()
        .unwrap();
    // The scan: every motor, 271 ratios from 3 to 30, each evaluated.
    let steps = 271;
    let mut best = (String::new(), 0.0, f64::NEG_INFINITY);
    let mut best_of_chosen = (0.0, f64::NEG_INFINITY);
    for name in names {
        for i in 0..steps {
            let g = 3.0 + 27.0 * i as f64 / (steps - 1) as f64;
            let mut one = v.clone();
            one.as_object_mut().unwrap().remove("variables");
            one.as_object_mut().unwrap().remove("solver");
            one["sizing"]["drive"]["motor"]["name"] = json!(name);
            one["sizing"]["drive"]["stages"] = json!([g]);
            let p = write(dir.path(), "one.json", &one);
            let (_, d) = spec::load(&p).unwrap();
            let e = isocaster::evaluate::evaluate_design(&d);
            if !e.feasible {
                continue;
            }
            let a = e.acceleration.as_ref().unwrap().linear_min;
            if a > best.2 {
                best = (name.to_string(), g, a);
            }
            if name == chosen && a > best_of_chosen.1 {
                best_of_chosen = (g, a);
            }
        }
    }
    assert_eq!(
        chosen, best.0,
        "optimiser chose {chosen}, the scan {}",
        best.0
    );
    assert!(
        a_opt >= best.2 * (1.0 - 1e-9),
        "optimiser {a_opt} < scan {}",
        best.2
    );
    assert!(
        (g_opt - best_of_chosen.0).abs() <= 27.0 / (steps - 1) as f64,
        "ratio {g_opt} vs scan {}",
        best_of_chosen.0
    );
}

/// L-BFGS's smooth surrogate is built on condition numbers: with an
/// acceleration metric it is refused (exit 2, `solver.name`), never run on
/// the wrong objective.
#[test]
fn lbfgs_refuses_acceleration_metrics() {
    let tmp = tempfile::tempdir().unwrap();
    let o = run(&[
        "optimize",
        "problems/gear-ratio.json",
        "--solver",
        "lbfgs",
        "--out",
        tmp.path().join("o").to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("solver.name"), "{}", stderr(&o));
    assert!(!tmp.path().join("o").join("result.json").exists());
}

/// `sweep` maps condition numbers: a file whose objective is an
/// acceleration metric is refused (exit 2, `objective.metric`) rather than
/// mapped with a column that would not be its objective.
#[test]
fn sweep_refuses_acceleration_metrics() {
    let tmp = tempfile::tempdir().unwrap();
    let o = run(&[
        "sweep",
        "problems/gear-ratio.json",
        "--x",
        "b:0.01:0.1:3",
        "--out",
        tmp.path().join("s").to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("objective.metric"), "{}", stderr(&o));
}

/// Issue 18 item 11: the limit is on motor combinations, 4096 (issue 23
/// target 4 asks for 50 x 50; drive
/// motors x steering motors, a fixed motor counting 1), as docs/FILES.md
/// says: 64 x 64 and one list of 4096 (the other motor fixed) are accepted,
/// 65 names too (the docs once said 64); 65 x 64 and 4097 names (a list or
/// "all" of a catalogue of 4097) are refused
/// with exit 2 naming the key and the limit.
#[test]
fn motor_combinations_are_limited_to_4096() {
    let dir = tempfile::tempdir().unwrap();
    let names = |n: usize| -> Vec<String> { (0..n).map(|i| format!("V{i:03}")).collect() };
    let solver = json!({"name": "particle-swarm", "seed": 1, "restarts": 1, "iterations": 5});
    let cases: [(&str, Value, Option<Value>, Option<&str>); 7] = [
        ("sq64", json!(names(64)), Some(json!(names(64))), None),
        ("all4096", json!("all"), None, None),
        ("list65", json!(names(65)), None, None),
        ("list4096", json!(names(4096)), None, None),
        (
            "r65x64",
            json!(names(65)),
            Some(json!(names(64))),
            Some("variables.steer_motor"),
        ),
        ("all4097", json!("all"), None, Some("variables.drive_motor")),
        (
            "list4097",
            json!(names(4097)),
            None,
            Some("variables.drive_motor"),
        ),
    ];
    for (name, drive, steer, refused) in cases {
        let n = if name.ends_with("4097") { 4097 } else { 4096 };
        let p = crate::interrupts::choice_problem(dir.path(), name, n, solver.clone(), |v| {
            v["variables"]["drive_motor"] = drive.clone();
            match &steer {
                Some(s) => v["variables"]["steer_motor"] = s.clone(),
                None => {
                    v["variables"]
                        .as_object_mut()
                        .unwrap()
                        .remove("steer_motor");
                }
            }
        });
        let o = bin().arg("evaluate").arg(&p).output().unwrap();
        let err = stderr(&o);
        match refused {
            None => assert_eq!(o.status.code(), Some(0), "{name}: {err}"),
            Some(key) => {
                assert_eq!(o.status.code(), Some(2), "{name}: {err}");
                assert_eq!(err.lines().count(), 1, "{err}");
                assert!(err.contains(&format!(": {key}: ")), "{name}: {err}");
                assert!(err.contains("at most 4096"), "{name}: {err}");
                let count = match name {
                    "all4097" => "4097 motors",
                    "r65x64" => "4160 motor combinations",
                    _ => "4096 motor names",
                };
                assert!(err.contains(count), "{name}: {err}");
            }
        }
    }
    let docs = std::fs::read_to_string(root().join("docs/FILES.md")).unwrap();
    assert!(!docs.contains("at most 64 distinct names"));
    assert!(docs.contains("number at most 4096"));
}

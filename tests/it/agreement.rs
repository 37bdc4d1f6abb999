//! One evaluation of a design (issue 19 items 1 and 7): for the same
//! designs, `evaluate --json`, `optimize` (its result: feasibility and the
//! active constraints its own evaluations found), `sweep`, `compare` and
//! `pareto` agree on `feasible` and on every constraint each reports, run
//! through the binary; and the one feasibility tolerance holds at its
//! boundary in every command and in the optimiser's assessment.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::common::{root, run, stderr};

/// `g` values must agree to this (absolute; every `g` here is O(1)).
const G_TOL: f64 = 1e-12;

fn ok(args: &[&str]) -> String {
    let o = run(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    String::from_utf8(o.stdout).unwrap()
}

fn json_file(p: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

/// `evaluate --json` of `file`: `feasible` and every constraint's `g`.
fn evaluate(file: &Path) -> (bool, BTreeMap<String, f64>) {
    let v: Value =
        serde_json::from_str(&ok(&["evaluate", file.to_str().unwrap(), "--json"])).unwrap();
    constraints_of(&v)
}

/// `feasible` and the constraint list of an evaluation (JSON).
fn constraints_of(v: &Value) -> (bool, BTreeMap<String, f64>) {
    let g = v["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            let value = c["value"].as_f64().unwrap_or(f64::NAN);
            // `satisfied` is the same rule as `feasible`.
            assert_eq!(c["satisfied"].as_bool().unwrap(), value <= 0.0, "{c}");
            (c["name"].as_str().unwrap().to_string(), value)
        })
        .collect();
    (v["feasible"].as_bool().unwrap(), g)
}

/// The tightest constraint of a list: largest `g`, the first of equals.
fn tightest(g: &BTreeMap<String, f64>, order: &[String]) -> Option<(String, f64)> {
    let mut best: Option<(String, f64)> = None;
    for name in order {
        let v = g[name];
        if best.as_ref().is_none_or(|(_, b)| v > *b) {
            best = Some((name.clone(), v));
        }
    }
    best
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= G_TOL
}

/// Two constraint lists agree: the same constraints, each `g` to [`G_TOL`].
fn same(a: &BTreeMap<String, f64>, b: &BTreeMap<String, f64>) -> bool {
    a.len() == b.len()
        && a.iter()
            .all(|(k, v)| b.get(k).is_some_and(|w| close(*v, *w)))
}

/// The design of `result` (a result or problem file) as a plain design
/// file in `dir`, with `edit` applied to its JSON.
fn design_file(dir: &Path, name: &str, src: &Path, edit: impl FnOnce(&mut Value)) -> PathBuf {
    let mut v = json_file(src);
    let o = v.as_object_mut().unwrap();
    for k in ["result", "variables", "solver"] {
        o.remove(k);
    }
    o.insert("name".into(), Value::String(name.into()));
    edit(&mut v);
    let p = dir.join(format!("{name}.json"));
    std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    p
}

/// `sweep` over `b` from the design's own `b` (grid point 0 is the design
/// itself): its `feasible` and `tightest_constraint` there.
fn sweep_first_point(dir: &Path, file: &Path) -> (bool, Option<String>) {
    let b = json_file(file)["design"]["b"].as_f64().unwrap();
    let out = dir.join(format!(
        "sweep-{}",
        file.file_stem().unwrap().to_str().unwrap()
    ));
    let axis = format!("b:{b}:{}:2", b * 1.01);
    ok(&[
        "sweep",
        file.to_str().unwrap(),
        "--x",
        &axis,
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| row[head.iter().position(|h| *h == name).unwrap()];
    // (sweep.csv writes 10 significant digits.)
    let b0: f64 = col("b").parse().unwrap();
    assert!((b0 - b).abs() <= 1e-9 * b, "grid point 0 is the design");
    let t = col("tightest_constraint");
    (
        col("feasible") == "true",
        (!t.is_empty()).then(|| t.to_string()),
    )
}

/// Checks that evaluate, sweep and compare agree on `file`; returns
/// evaluate's view. (`sweep` maps condition numbers: it refuses the
/// acceleration metrics, and is left out for them.)
fn check_design(dir: &Path, file: &Path) -> (bool, BTreeMap<String, f64>) {
    let (feasible, g) = evaluate(file);
    let what = file.display().to_string();
    // evaluate: feasible is every g <= 0.
    assert_eq!(feasible, g.values().all(|&v| v <= 0.0), "{what}: {g:?}");
    let v: Value =
        serde_json::from_str(&ok(&["evaluate", file.to_str().unwrap(), "--json"])).unwrap();
    let order: Vec<String> = v["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap().to_string())
        .collect();
    let tight = tightest(&g, &order);
    assert_eq!(
        v["tightest_constraint"].as_str(),
        tight.as_ref().map(|t| t.0.as_str()),
        "{what}"
    );
    // sweep at the design itself.
    let metric = v["metrics"]["metric"].as_str().unwrap();
    if !metric.ends_with("acceleration") {
        let (sf, st) = sweep_first_point(dir, file);
        assert_eq!(sf, feasible, "{what}: sweep's feasible");
        assert_eq!(st, tight.as_ref().map(|t| t.0.clone()), "{what}: sweep");
    }
    // compare of the design alone and beside a reference design.
    let other = root().join("problems/thesis-design.json");
    let c: Value = serde_json::from_str(&ok(&[
        "compare",
        file.to_str().unwrap(),
        other.to_str().unwrap(),
        "--json",
    ]))
    .unwrap();
    let me = c
        .as_array()
        .unwrap()
        .iter()
        .find(|x| {
            x["file"]
                .as_str()
                .unwrap()
                .ends_with(file.to_str().unwrap())
        })
        .unwrap_or_else(|| panic!("{what} in compare: {c}"));
    assert_eq!(
        me["feasible"].as_bool().unwrap(),
        feasible,
        "{what}: compare"
    );
    assert_eq!(
        me["tightest_constraint"].as_str(),
        tight.as_ref().map(|t| t.0.as_str()),
        "{what}: compare"
    );
    if let Some((_, tv)) = &tight {
        assert!(
            close(me["tightest_value"].as_f64().unwrap(), *tv),
            "{what}: compare's tightest value {} vs {tv}",
            me["tightest_value"]
        );
    }
    (feasible, g)
}

/// Optimises `problem` into `dir`; checks the result against evaluate,
/// sweep and compare of its design (result file and plain design file).
fn check_problem(dir: &Path, problem: &str) -> (bool, BTreeMap<String, f64>) {
    let out = dir.join(problem);
    ok(&[
        "optimize",
        &format!("problems/{problem}.json"),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let rf = out.join("result.json");
    let r = json_file(&rf);
    let (feasible, g) = check_design(dir, &rf);
    let plain = design_file(dir, &format!("{problem}-design"), &rf, |_| {});
    let (pf, pg) = check_design(dir, &plain);
    assert!(
        pf == feasible && same(&pg, &g),
        "{problem}: design file vs result"
    );
    // The optimiser's own view: feasibility and its active constraints.
    assert_eq!(
        r["result"]["feasible"].as_bool().unwrap(),
        feasible,
        "{problem}: optimize"
    );
    let (ef, eg) = constraints_of(&r["result"]["evaluation"]);
    assert!(
        ef == feasible && same(&eg, &g),
        "{problem}: the result's evaluation {eg:?} vs {g:?}"
    );
    let active = r["result"]["active"]
        .as_array()
        .map_or(&[][..], Vec::as_slice);
    for a in active {
        if a["kind"] == "constraint" {
            let name = a["name"].as_str().unwrap();
            let v = a["value"].as_f64().unwrap();
            assert!(
                close(v, g[name]),
                "{problem}: active {name} {v} vs {}",
                g[name]
            );
        }
    }
    (feasible, g)
}

/// The shipped problems through every command; with a tightened
/// `kappa_max` and `acceleration_min` (the physical gear-ratio problem) the
/// design is infeasible by constraints the sweep once left out.
#[test]
fn every_command_agrees_on_feasibility_and_constraints() {
    let t = tempfile::tempdir().unwrap();
    let dir = t.path();
    for problem in [
        "thesis-four-wheel",
        "motor-limits",
        "thesis-four-wheel-physical",
    ] {
        let (feasible, g) = check_problem(dir, problem);
        assert!(feasible, "{problem}: {g:?}");
    }
    let (feasible, g) = check_problem(dir, "gear-ratio");
    assert!(feasible, "{g:?}");
    for k in ["acceleration", "tip_over", "kappa_max", "stability_margin"] {
        assert!(g.contains_key(k), "gear-ratio has {k}: {g:?}");
    }
    // The same design with a condition-number objective (which sweep
    // maps), feasible; infeasible by kappa_max alone, then by acceleration.
    let rf = dir.join("gear-ratio/result.json");
    let translational = |v: &mut Value| {
        v["objective"]["metric"] = Value::from("translational");
    };
    let (f, g) = check_design(dir, &design_file(dir, "translational", &rf, translational));
    assert!(
        f && g.contains_key("acceleration") && g.contains_key("kappa_max"),
        "{g:?}"
    );
    let tight_kappa = design_file(dir, "tight-kappa", &rf, |v| {
        translational(v);
        v["constraints"]["kappa_max"] = Value::from(1.0);
    });
    let (f, g) = check_design(dir, &tight_kappa);
    assert!(!f && g["kappa_max"] > 0.0, "{g:?}");
    assert_eq!(
        g.iter().filter(|(_, v)| **v > 0.0).count(),
        1,
        "only kappa_max violated: {g:?}"
    );
    let tight_acc = design_file(dir, "tight-acceleration", &rf, |v| {
        translational(v);
        v["constraints"]["kappa_max"] = Value::from(100.0);
        v["constraints"]["acceleration_min"] = Value::from(50.0);
    });
    let (f, g) = check_design(dir, &tight_acc);
    assert!(
        !f && g["acceleration"] > 0.0 && g["kappa_max"] < 0.0,
        "{g:?}"
    );
}

/// `pareto`: every point's feasibility is its result file's, and every
/// constraint of the point as evaluate sees it agrees with the point's
/// evaluation and its active set (the epsilon-constraint is pareto's own).
#[test]
fn pareto_points_agree_with_evaluate() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("front");
    let front: Value = serde_json::from_str(&ok(&[
        "pareto",
        "problems/pareto-isotropy-torque.json",
        "--objectives=translational,motor_torque",
        "--points=4",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
        "--json",
    ]))
    .unwrap();
    let points = front["points"].as_array().unwrap();
    assert!(points.len() >= 3, "{front}");
    for p in points {
        let Some(file) = p["file"].as_str() else {
            continue;
        };
        let pf = out.join(file);
        let r = json_file(&pf);
        let (feasible, g) = evaluate(&pf);
        assert_eq!(
            p["feasible"].as_bool().unwrap(),
            r["result"]["feasible"].as_bool().unwrap()
        );
        let (ef, eg) = constraints_of(&r["result"]["evaluation"]);
        assert!(ef == feasible && same(&eg, &g), "{file}: {eg:?} vs {g:?}");
        let mut epsilon_ok = true;
        let active = r["result"]["active"]
            .as_array()
            .map_or(&[][..], Vec::as_slice);
        for a in active.iter().filter(|a| a["kind"] == "constraint") {
            let name = a["name"].as_str().unwrap();
            let v = a["value"].as_f64().unwrap();
            if name == "pareto_epsilon" {
                epsilon_ok = v <= 0.0;
            } else {
                assert!(close(v, g[name]), "{file}: {name} {v} vs {}", g[name]);
            }
        }
        // Pareto's feasibility: evaluate's and the epsilon-constraint's.
        assert_eq!(
            p["feasible"].as_bool().unwrap(),
            feasible && epsilon_ok,
            "{file}"
        );
    }
}

/// The one tolerance (`FEASIBILITY_TOL`): a stability margin minimum a hair
/// above the design's margin (`g` about +1e-12) is infeasible, a hair below
/// (`g` about -1e-12) feasible, to evaluate, sweep, compare and the
/// optimiser's assessment alike.
#[test]
fn the_feasibility_tolerance_is_one_rule_at_its_boundary() {
    use isocaster::optimize::{Job, Overrides, problem::assess_design};
    assert_eq!(isocaster::constraint::FEASIBILITY_TOL, 0.0);
    let t = tempfile::tempdir().unwrap();
    let dir = t.path();
    let src = root().join("problems/thesis-four-wheel.json");
    let margin = {
        let v: Value =
            serde_json::from_str(&ok(&["evaluate", src.to_str().unwrap(), "--json"])).unwrap();
        v["stability_margin"].as_f64().unwrap()
    };
    for (name, factor, want) in [("above", 1.0 + 4e-12, false), ("below", 1.0 - 4e-12, true)] {
        let min = margin * factor;
        let f = design_file(dir, name, &src, |v| {
            v["constraints"]["stability_margin_min"] = Value::from(min);
        });
        let (feasible, g) = check_design(dir, &f);
        let gs = g["stability_margin"];
        assert!(gs.abs() < 1e-11 && (gs > 0.0) != want, "{name}: g = {gs}");
        assert_eq!(feasible, want, "{name}: {g:?}");
        // The optimiser's assessment of the same design.
        let mut pf = json_file(&src);
        pf["constraints"]["stability_margin_min"] = Value::from(min);
        let pfile = dir.join(format!("{name}-problem.json"));
        std::fs::write(&pfile, pf.to_string()).unwrap();
        let problem = isocaster::spec::read(&pfile).unwrap();
        let job = Job::prepare(&problem, &pfile, &Overrides::default()).unwrap();
        let mut s = isocaster::evaluate::Scratch::new(job.design.objective.samples);
        let a = assess_design(&job, &job.design.caster, &job.design.betas, &mut s);
        assert_eq!(a.feasible(), want, "{name}: {a:?}");
        assert_eq!(a.max_g, gs, "{name}");
        assert_eq!(a.violation > 0.0, !want, "{name}: {a:?}");
    }
}

/// The one "feasible first" rule: infeasible designs rank by total
/// violation (here two copies of a design with the same objective, the
/// one with the tighter `kappa_max` limit violating more), whatever order
/// `compare` is given them in; and the rule itself on plain keys.
#[test]
fn infeasible_designs_rank_by_violation() {
    use isocaster::constraint::feasible_first;
    use std::cmp::Ordering::{Equal, Greater, Less};
    assert_eq!(feasible_first((true, 5.0, 0.0), (false, 1.0, 0.1)), Less);
    assert_eq!(feasible_first((true, 1.0, 0.0), (true, 2.0, 0.0)), Less);
    assert_eq!(
        feasible_first((false, 1.0, 0.3), (false, 2.0, 0.2)),
        Greater
    );
    assert_eq!(feasible_first((false, 1.0, 0.2), (false, 2.0, 0.2)), Equal);
    let t = tempfile::tempdir().unwrap();
    let dir = t.path();
    let src = root().join("problems/thesis-four-wheel.json");
    let limited = |name: &str, k: f64| {
        design_file(dir, name, &src, |v| {
            v["constraints"]["kappa_max"] = Value::from(k);
        })
    };
    let (more, less) = (limited("more", 0.5), limited("less", 1.0));
    let c: Value = serde_json::from_str(&ok(&[
        "compare",
        more.to_str().unwrap(),
        less.to_str().unwrap(),
        "--json",
    ]))
    .unwrap();
    let names: Vec<&str> = c
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["less", "more"], "{c}");
}

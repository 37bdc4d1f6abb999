//! The optimize output directory as a library function
//! ([`isocaster::report::directory::write_optimize_dir`]): it returns the
//! files it wrote, and a second run into the same directory removes the
//! outputs of the first that it no longer writes, and nothing else.

use std::collections::BTreeSet;
use std::path::Path;

use crate::common::*;

use isocaster::io::OutputDir;
use isocaster::optimize::choice::{Plan, result_file, run_plan};
use isocaster::optimize::{Overrides, problem::JobMonitor};
use isocaster::report::directory::{OPTIMIZE_OUTPUTS, Written, write_optimize_dir};
use isocaster::spec;
use serde_json::{Value, json};

/// `motor-limits` (sized, both motors rated) with a short swarm.
fn problem() -> Value {
    let mut v: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("problems/motor-limits.json")).unwrap(),
    )
    .unwrap();
    v["solver"] = json!({"name": "particle-swarm", "seed": 3, "restarts": 1, "iterations": 20});
    v
}

/// Optimises the problem `v` and writes its directory into `out`.
fn optimize_into(out: &Path, v: &Value) -> Written {
    let file = out.parent().unwrap().join("problem.json");
    std::fs::write(&file, serde_json::to_string_pretty(v).unwrap()).unwrap();
    let pf = spec::read(&file).unwrap();
    let plan = Plan::prepare(&pf, &file, &Overrides::default()).unwrap();
    let pr = run_plan(&plan, &JobMonitor::new());
    let (rf, e, _) = result_file(&plan, &pr);
    let owned = OutputDir::claim(out, "--out").unwrap();
    write_optimize_dir(&owned, &rf, &e, &plan, &pr).unwrap()
}

fn listing(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect()
}

fn set(names: &[&str]) -> BTreeSet<String> {
    names.iter().map(|s| s.to_string()).collect()
}

#[test]
fn optimize_directory_lists_its_files_and_removes_only_its_stale_ones() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let first = optimize_into(&out, &problem());
    // A sized design with both ratings: the motor sheet and the capability
    // figure; thesis model: no MuJoCo export.
    let sized = set(&[
        "result.json",
        "history.csv",
        "motors.md",
        "motors.csv",
        "cnpp.svg",
        "base.svg",
        "capability.svg",
        "convergence.svg",
        "report.html",
    ]);
    assert_eq!(first.files.iter().cloned().collect::<BTreeSet<_>>(), sized);
    assert_eq!(first.files.len(), sized.len(), "each file once");
    assert_eq!(first.files[0], "result.json");
    assert_eq!(first.files.last().unwrap(), "report.html");
    assert_eq!(
        listing(&out),
        sized,
        "the directory holds what was returned"
    );
    let mut known = set(&OPTIMIZE_OUTPUTS);
    known.insert("scene.xml".into());
    assert_eq!(first.known.iter().cloned().collect::<BTreeSet<_>>(), known);
    let result: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("result.json")).unwrap()).unwrap();
    assert_eq!(result["name"], "motor-limits");
    let md = std::fs::read_to_string(out.join("motors.md")).unwrap();
    assert!(md.contains("motor-limits"), "{md}");

    // A file of the user's, and one of a later version's outputs that this
    // one does not know.
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    std::fs::write(out.join("motors.json"), "{}").unwrap();
    // Without sizing: no motor sheet and no capability figure any more.
    let mut v = problem();
    v.as_object_mut().unwrap().remove("sizing");
    let second = optimize_into(&out, &v);
    let unsized_ = set(&[
        "result.json",
        "history.csv",
        "cnpp.svg",
        "base.svg",
        "convergence.svg",
        "report.html",
    ]);
    assert_eq!(
        second.files.iter().cloned().collect::<BTreeSet<_>>(),
        unsized_
    );
    let mut expected = unsized_.clone();
    expected.extend(["notes.txt".to_string(), "motors.json".to_string()]);
    assert_eq!(listing(&out), expected, "stale outputs gone, the rest kept");
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
}

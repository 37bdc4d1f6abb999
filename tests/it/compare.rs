//! `isocaster compare`: ranking, formats, bad input.

use crate::common::*;

fn objective(file: &str) -> f64 {
    let o = run(&["evaluate", file, "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    v["metrics"]["objective"].as_f64().unwrap()
}

#[test]
fn ranks_as_the_objectives_say() {
    let files = [
        "problems/thesis-design.json",
        "problems/thesis-five-wheel.json",
        "problems/thesis-three-wheel.json",
    ];
    let o = run(&[&["compare", "--json"][..], &files[..]].concat());
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: Vec<serde_json::Value> = serde_json::from_slice(&o.stdout).unwrap();
    let _: Vec<crate::schema::CompareRow> = crate::schema::parse("compare --json", &stdout(&o));
    assert_eq!(v.len(), 3);
    let mut want: Vec<(f64, &str)> = files.iter().map(|f| (objective(f), *f)).collect();
    want.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (i, (obj, file)) in want.iter().enumerate() {
        assert_eq!(v[i]["rank"], i + 1);
        assert_eq!(v[i]["file"], *file);
        assert_eq!(v[i]["objective"].as_f64().unwrap(), *obj);
        let delta = v[i]["objective_delta"].as_f64().unwrap();
        assert!((delta - (obj - want[0].0)).abs() < 1e-15);
    }
    // Thesis Fig. 4.15: five wheels beat three, three beat four.
    assert_eq!(v[0]["wheels"], 5);
    assert_eq!(v[2]["wheels"], 4);
}

/// `results/motor-limits/result.json` (the best objective of all) with a
/// steering motor that cannot turn it, written into `dir`: infeasible.
fn too_weak(dir: &std::path::Path) -> std::path::PathBuf {
    let mut d: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("results/motor-limits/result.json")).unwrap(),
    )
    .unwrap();
    d["name"] = "too-weak".into();
    d["sizing"]["steer"]["motor"]["rated_torque"] = 0.01.into();
    let bad = dir.join("too-weak.json");
    std::fs::write(&bad, serde_json::to_string(&d).unwrap()).unwrap();
    bad
}

#[test]
fn an_infeasible_design_ranks_after_every_feasible_one() {
    let dir = tempfile::tempdir().unwrap();
    let bad = too_weak(dir.path());
    let bad = bad.to_str().unwrap();
    let o = run(&[
        "compare",
        "--json",
        bad,
        "problems/thesis-appendix-a.json",
        "results/thesis-four-wheel/result.json",
    ]);
    assert_eq!(o.status.code(), Some(0));
    let v: Vec<serde_json::Value> = serde_json::from_slice(&o.stdout).unwrap();
    let _: Vec<crate::schema::CompareRow> = crate::schema::parse("compare --json", &stdout(&o));
    assert_eq!(v[2]["name"], "too-weak");
    assert_eq!(v[2]["feasible"], false);
    // Better objective than the feasible design ranked above it.
    assert!(v[2]["objective"].as_f64().unwrap() < v[1]["objective"].as_f64().unwrap());
    assert_eq!(v[2]["tightest_constraint"], "steer_torque");
    assert!(v[0]["feasible"].as_bool().unwrap() && v[1]["feasible"].as_bool().unwrap());
    // The text table shows it as not feasible, last.
    let t = run(&["compare", bad, "problems/thesis-appendix-a.json"]);
    let s = String::from_utf8_lossy(&t.stdout);
    let feas = s.lines().find(|l| l.starts_with("feasible")).unwrap();
    assert!(feas.trim_end().ends_with("NO"), "{feas}");
}

/// The expected rank of each file (1-based, in the order given), computed
/// from `evaluate --json` of each file alone: feasible before infeasible,
/// then the lower objective.
fn expected_ranks(files: &[&str]) -> Vec<usize> {
    let key: Vec<(bool, f64)> = files
        .iter()
        .map(|f| {
            let o = run(&["evaluate", f, "--json"]);
            let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
            (
                !v["feasible"].as_bool().unwrap(),
                v["metrics"]["objective"].as_f64().unwrap(),
            )
        })
        .collect();
    key.iter()
        .map(|k| 1 + key.iter().filter(|o| (o.0, o.1) < (k.0, k.1)).count())
        .collect()
}

/// CSV and Markdown rank the candidates by their objectives, given out of
/// order (the best last; first an infeasible copy of the best, whose
/// objective ties it): each file's rank is the one its own evaluation gives.
#[test]
fn csv_and_markdown_formats() {
    let dir = tempfile::tempdir().unwrap();
    let bad = too_weak(dir.path());
    let files = [
        bad.to_str().unwrap(),
        "problems/thesis-appendix-a.json",
        "problems/thesis-design.json",
        "results/motor-limits/result.json",
    ];
    let want = expected_ranks(&files);
    assert_eq!(
        want,
        [4, 3, 2, 1],
        "the order given is the reverse of the ranking"
    );
    let o = run(&[&["compare", "--format", "csv"][..], &files[..]].concat());
    assert_eq!(o.status.code(), Some(0));
    let mut r = csv::Reader::from_reader(&o.stdout[..]);
    let h = r.headers().unwrap().clone();
    for col in [
        "rank",
        "name",
        "kappa_max",
        "objective",
        "drive_motor_torque_nm",
        "feasible",
    ] {
        assert!(h.iter().any(|c| c == col), "{col}");
    }
    let at = |name: &str| h.iter().position(|c| c == name).unwrap();
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    assert_eq!(rows.len(), 4);
    for row in &rows {
        let file = &row[at("file")];
        let i = files.iter().position(|f| *f == file).unwrap();
        assert_eq!(row[at("rank")], want[i].to_string(), "{file}");
    }
    // The Markdown table: one column per candidate, the rank row under each
    // name as its evaluation says.
    let m = run(&[&["compare", "--format", "md"][..], &files[..]].concat());
    let s = String::from_utf8_lossy(&m.stdout);
    assert!(s.lines().next().unwrap().starts_with("| |"));
    assert!(s.lines().any(|l| l.starts_with("| objective |")));
    let cells = |prefix: &str| -> Vec<String> {
        s.lines()
            .find(|l| l.starts_with(prefix))
            .unwrap()
            .split('|')
            .map(|c| c.trim().to_string())
            .filter(|c| !c.is_empty())
            .skip(1)
            .collect()
    };
    let (ranks, shown) = (cells("| rank |"), cells("| file |"));
    assert_eq!(shown.len(), 4);
    for (rank, file) in ranks.iter().zip(&shown) {
        let i = files.iter().position(|f| f == file).unwrap();
        assert_eq!(*rank, want[i].to_string(), "{file}");
    }
}

#[test]
fn bad_input() {
    assert_eq!(run(&["compare"]).status.code(), Some(2));
    let o = run(&[
        "compare",
        "problems/thesis-design.json",
        "tests/bad_inputs/b_zero.json",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(e.lines().count(), 1);
    assert!(e.contains("tests/bad_inputs/b_zero.json: design.b"), "{e}");
}

/// Objectives of different metrics are not compared: the table says so and
/// shows each objective with its unit, and `--json` has no delta for them.
#[test]
fn candidates_of_another_metric_are_not_compared() {
    let files = [
        "problems/thesis-four-wheel.json",
        "problems/gear-ratio.json",
    ];
    let o = bin().arg("compare").args(files).output().unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let t = stdout(&o);
    let line = |k: &str| {
        t.lines()
            .find(|l| l.starts_with(k))
            .unwrap_or_else(|| panic!("no {k} row: {t}"))
            .to_string()
    };
    assert!(
        line("metric").contains("translational") && line("metric").contains("linear_acceleration")
    );
    assert!(line("objective").contains("s^2/m"), "{}", line("objective"));
    assert!(
        line("vs best").contains("other metric"),
        "{}",
        line("vs best")
    );
    let o = bin()
        .arg("compare")
        .args(files)
        .arg("--json")
        .output()
        .unwrap();
    let rows: Vec<crate::schema::CompareRow> = crate::schema::parse("compare --json", &stdout(&o));
    let other = rows
        .iter()
        .find(|r| r.metric == "linear_acceleration")
        .unwrap();
    let same = rows.iter().find(|r| r.metric == "translational").unwrap();
    // gear-ratio is infeasible as shipped (kappa_max), so it ranks second.
    assert_eq!(same.rank, 1);
    assert_eq!(same.objective_delta, Some(0.0));
    assert_eq!(
        (other.objective_delta, other.objective_delta_pct),
        (None, None)
    );
}

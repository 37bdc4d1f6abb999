//! One clear line for hostile or mistaken input (issue 18 items 9 and 10):
//! text from a file never reaches the terminal or motors.md raw, and each
//! message says what the file needs.

use std::path::{Path, PathBuf};

use serde_json::{Value, json};

use crate::common::{bin, stderr, stdout};

/// `problems/tidybot-class.json` edited by `edit`, written to `dir/name`.
fn tidybot(dir: &Path, name: &str, edit: impl FnOnce(&mut Value)) -> PathBuf {
    let text =
        std::fs::read_to_string(crate::common::root().join("problems/tidybot-class.json")).unwrap();
    let mut pf: Value = serde_json::from_str(&text).unwrap();
    let cat = crate::common::root().join("problems/catalogues/frc-motors.json");
    for which in ["drive", "steer"] {
        let m = &mut pf["sizing"][which]["motor"];
        if m.get("catalogue").is_some() {
            m["catalogue"] = json!(cat.to_str().unwrap());
        }
    }
    edit(&mut pf);
    let path = dir.join(name);
    std::fs::write(&path, serde_json::to_string_pretty(&pf).unwrap()).unwrap();
    path
}

/// A catalogue pick of motor `name` from `catalogue` at 10 A.
fn pick(catalogue: &str, name: &str) -> Value {
    json!({"catalogue": catalogue, "name": name, "current_limit": 10, "continuous_current": 10})
}

/// `isocaster ARGS`: exit 2 and exactly one line on stderr, `error: FILE: ...`
/// ending in `tail`.
fn one_line(args: &[&str], tail: &str) -> String {
    let o = bin().args(args).output().unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(
        err.trim_end().ends_with(tail),
        "{args:?}: want ...{tail:?}, got {err:?}"
    );
    err
}

fn evaluate_says(dir: &Path, edit: impl FnOnce(&mut Value), tail: &str) {
    let p = tidybot(dir, "p.json", edit);
    one_line(&["evaluate", p.to_str().unwrap()], tail);
}

#[test]
fn a_pair_with_three_numbers_says_two_are_expected() {
    let dir = tempfile::tempdir().unwrap();
    evaluate_says(
        dir.path(),
        |pf| pf["physical"]["chassis"]["com"] = json!([0, 0, 0]),
        "p.json: physical.chassis.com: expected an array of 2 numbers (got more elements)",
    );
    evaluate_says(
        dir.path(),
        |pf| pf["variables"] = json!({"drive_ratio": [1, 2, 3]}),
        "p.json: variables.drive_ratio: expected an array of 2 numbers (got more elements)",
    );
}

#[test]
fn a_null_name_says_a_string_is_expected() {
    let dir = tempfile::tempdir().unwrap();
    evaluate_says(
        dir.path(),
        |pf| pf["model"] = Value::Null,
        "p.json: model: invalid type: null, expected a string",
    );
}

#[test]
fn numbers_in_messages_are_compact() {
    let dir = tempfile::tempdir().unwrap();
    evaluate_says(
        dir.path(),
        |pf| pf["physical"]["chassis"]["mass"] = json!(-1e-300),
        "p.json: physical.chassis.mass: must be a finite mass [kg] > 0 and <= 1000000 (got -1e-300)",
    );
    evaluate_says(
        dir.path(),
        |pf| pf["physical"]["chassis"]["yaw_inertia"] = json!(1e308),
        "p.json: physical.chassis.yaw_inertia: must be a finite inertia [kg m^2] >= 0 and <= 1000000 (got 1e308)",
    );
}

/// A 2000-motor catalogue: an unknown name lists the five nearest names,
/// not all 2000 (case-insensitive edit distance 1 each; ties in file order).
#[test]
fn an_unknown_motor_lists_near_matches() {
    let dir = tempfile::tempdir().unwrap();
    let motors: Vec<Value> = (0..2000)
        .map(|i| {
            json!({"name": format!("Motor {i:04}"), "free_speed_rpm": 6000, "stall_torque": 7.09,
                   "stall_current": 366, "free_current": 2, "voltage": 12})
        })
        .collect();
    let cat = dir.path().join("big.json");
    std::fs::write(&cat, json!({ "motors": motors }).to_string()).unwrap();
    let p = tidybot(dir.path(), "p.json", |pf| {
        pf["sizing"]["drive"]["motor"] = pick(cat.to_str().unwrap(), "motor 123");
    });
    let err = one_line(
        &["evaluate", p.to_str().unwrap()],
        "the nearest of its 2000 names: \"Motor 0123\", \"Motor 1023\", \"Motor 1123\", \"Motor 1203\", \"Motor 1213\"",
    );
    assert!(
        err.contains("sizing.drive.motor.name: no motor \"motor 123\" in catalogue "),
        "{err}"
    );
    assert!(err.len() < 400, "{err}");
}

#[test]
fn init_names_the_target_and_refuses_what_the_docs_forbid() {
    let dir = tempfile::tempdir().unwrap();
    let run = |f: &str| {
        let o = bin()
            .args(["init", f])
            .current_dir(dir.path())
            .output()
            .unwrap();
        (o.status.code(), stderr(&o))
    };
    // An unwritable place: the message names the file asked for, not ours.
    // An unwritable place is the user's input (exit 2), in the OS's words
    // without its number.
    let (code, err) = run("/proc/nope.json");
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(
        err.trim_end(),
        "error: init: cannot write /proc/nope.json: No such file or directory"
    );
    let (code, err) = run("/nonexistent/dir/x.json");
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(
        err.trim_end(),
        "error: init: directory /nonexistent/dir does not exist (create it first)"
    );
    assert!(!Path::new("/nonexistent").exists());
    for bad in [".json", "a.b.json", "noext"] {
        let (code, err) = run(bad);
        assert_eq!(code, Some(2), "{bad}: {err}");
        assert!(
            err.starts_with(&format!(
                "error: init: {bad}: the file must be named NAME.json, NAME a plain name without dots"
            )),
            "{bad}: {err}"
        );
        assert!(!dir.path().join(bad).exists());
    }
    let (code, err) = run("fine-base.json");
    assert_eq!(code, Some(0), "{err}");
}

// ------------------------------------------------------------ item 9 --

/// A catalogue path with an escape in it is shown escaped.
#[test]
fn a_catalogue_path_with_an_escape_is_escaped() {
    let dir = tempfile::tempdir().unwrap();
    let p = tidybot(dir.path(), "p.json", |pf| {
        pf["sizing"]["drive"]["motor"] = pick("no\u{1b}[31mcat.json", "NEO");
    });
    let err = one_line(&["evaluate", p.to_str().unwrap()], "(os error 2)");
    assert!(!err.contains('\u{1b}'), "{err:?}");
    assert!(err.contains("no\\u{1b}[31mcat.json"), "{err}");
}

/// Rotor names with a newline and an escape: `evaluate` prints them
/// escaped, one table row each.
#[test]
fn rotor_names_are_printed_escaped() {
    let dir = tempfile::tempdir().unwrap();
    let p = tidybot(dir.path(), "p.json", |pf| {
        pf["physical"]["rotors"] =
            json!([{"name": "idler\nfake row\u{1b}[2J", "inertia": 1e-5, "wheel": 2}]);
    });
    let o = bin()
        .args(["evaluate", p.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(!out.contains('\u{1b}'), "{out:?}");
    let rows: Vec<&str> = out.lines().filter(|l| l.contains("idler")).collect();
    assert_eq!(rows.len(), 1, "{out}");
    assert!(
        rows[0].contains("idler\\nfake row\\u{1b}[2J"),
        "{}",
        rows[0]
    );
    assert!(!out.lines().any(|l| l.starts_with("fake row")), "{out}");
}

/// A catalogue motor named with HTML and Markdown reaches motors.md as
/// text: no tag, no broken table.
#[test]
fn motor_names_reach_motors_md_as_text() {
    let dir = tempfile::tempdir().unwrap();
    let name = "<img src=x onerror=alert(1)> | *bold* [link](http://x)";
    let cat = dir.path().join("cat.json");
    std::fs::write(
        &cat,
        json!({"motors": [{"name": name, "free_speed_rpm": 6000, "stall_torque": 7.09,
            "stall_current": 366, "free_current": 2, "voltage": 12, "rotor_inertia": 5.8e-5,
            "source": "<script>x</script>"}]})
        .to_string(),
    )
    .unwrap();
    let p = tidybot(dir.path(), "p.json", |pf| {
        pf["sizing"]["drive"]["motor"] = pick(cat.to_str().unwrap(), name);
    });
    let out = dir.path().join("sheet");
    let md = out.join("motors.md");
    let o = bin()
        .args([
            "motors",
            p.to_str().unwrap(),
            "--format",
            "md",
            "-q",
            "-o",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = std::fs::read_to_string(&md).unwrap();
    assert!(!text.contains("<img"), "{text}");
    assert!(!text.contains("<script"), "{text}");
    assert!(
        text.contains("&lt;img src=x onerror=alert(1)&gt; \\| \\*bold\\* \\[link\\](http://x)"),
        "{text}"
    );
    // Every row of the catalogue table has its 10 cells (11 unescaped bars).
    let row = text
        .lines()
        .find(|l| l.starts_with("| drive | &lt;img"))
        .unwrap();
    let bars = row.matches('|').count() - row.matches("\\|").count();
    assert_eq!(bars, 11, "{row}");
}

/// `objective.metric` keeps its four file names through the split into
/// condition-number and acceleration metrics (issue 19 item 3): each name
/// reads back to its metric and writes back to itself, only the acceleration
/// ones are acceleration metrics, the condition number the sample loops
/// compute is the metric's own or the translational one, and a wrong name is
/// one line naming the key and the names there are.
#[test]
fn metric_names_read_and_write_back_and_a_wrong_one_is_named() {
    use isocaster::objective::{ConditionMetric, Metric};
    let names = [
        ("translational", false, ConditionMetric::Translational),
        ("full", false, ConditionMetric::Full),
        ("linear_acceleration", true, ConditionMetric::Translational),
        ("angular_acceleration", true, ConditionMetric::Translational),
    ];
    for (name, acc, cond) in names {
        let m: Metric = serde_json::from_value(json!(name)).unwrap();
        assert_eq!(m.as_str(), name);
        assert_eq!(serde_json::to_value(m).unwrap(), json!(name));
        assert_eq!(m.is_acceleration(), acc, "{name}");
        assert_eq!(m.condition(), cond, "{name}");
    }
    assert_eq!(Metric::ALL.map(|m| m.as_str()), names.map(|n| n.0));
    let dir = tempfile::tempdir().unwrap();
    let f = tidybot(dir.path(), "metric.json", |v| {
        v["objective"]["metric"] = json!("lineal_acceleration");
    });
    let err = one_line(
        &["evaluate", f.to_str().unwrap()],
        "expected one of `translational`, `full`, `linear_acceleration`, `angular_acceleration`",
    );
    assert!(err.contains("objective.metric"), "{err}");
    assert!(err.contains("lineal_acceleration"), "{err}");
}

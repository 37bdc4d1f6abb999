//! Catalogue files get the guarantees of problem files (issue 18 item 3):
//! only regular files, at most 16 MiB, a byte order mark dropped, every
//! motor an object, at most 10 000 motors, loading linear in their number,
//! and the catalogue read once per job, not once per motor combination.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::{Value, json};

use crate::common::{bin, stderr};

/// `problems/catalogue-motors.json` with both motors picked from
/// `catalogue` (an absolute path) by `drive` and `steer`, written to `dir`.
fn problem(dir: &Path, catalogue: &Path, drive: &str, steer: &str) -> std::path::PathBuf {
    let text =
        std::fs::read_to_string(crate::common::root().join("problems/catalogue-motors.json"))
            .unwrap();
    let mut pf: Value = serde_json::from_str(&text).unwrap();
    for (which, name) in [("drive", drive), ("steer", steer)] {
        let m = &mut pf["sizing"][which]["motor"];
        m["catalogue"] = json!(catalogue.to_str().unwrap());
        m["name"] = json!(name);
        m["current_limit"] = json!(40);
        m["continuous_current"] = json!(20);
    }
    let path = dir.join("problem.json");
    std::fs::write(&path, serde_json::to_string_pretty(&pf).unwrap()).unwrap();
    path
}

/// A motor entry of a generated catalogue.
fn motor(name: &str) -> Value {
    json!({"name": name, "free_speed_rpm": 6000, "stall_torque": 7.09,
           "stall_current": 366, "free_current": 2, "voltage": 12,
           "rotor_inertia": 5.8e-5})
}

/// A catalogue of `n` motors `m00000`, `m00001`, ...
fn catalogue_text(n: usize) -> String {
    let motors: Vec<Value> = (0..n).map(|i| motor(&format!("m{i:05}"))).collect();
    serde_json::to_string(&json!({ "motors": motors })).unwrap()
}

/// `isocaster evaluate FILE`, killed after `limit` (a hang is a failure).
fn evaluate_within(file: &Path, limit: Duration) -> (Option<i32>, String) {
    let mut child = bin()
        .args(["evaluate", file.to_str().unwrap()])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
            return (status.code(), err);
        }
        if t0.elapsed() > limit {
            child.kill().unwrap();
            child.wait().unwrap();
            panic!("evaluate {} still running after {limit:?}", file.display());
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Exit 2 and one line holding every needle.
fn refused(code: Option<i32>, err: &str, needles: &[&str]) {
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    for n in needles {
        assert!(err.contains(n), "no {n:?} in {err}");
    }
}

#[test]
fn a_device_is_refused_without_reading_it() {
    let dir = tempfile::tempdir().unwrap();
    let p = problem(dir.path(), Path::new("/dev/zero"), "NEO", "NEO");
    let (code, err) = evaluate_within(&p, Duration::from_secs(10));
    refused(
        code,
        &err,
        &[
            "/dev/zero: cannot read catalogue: it is a device, not a regular file",
            "sizing.drive.motor.catalogue",
        ],
    );
}

#[test]
fn a_fifo_is_refused_without_waiting_for_a_writer() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("motors.json");
    let ok = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(ok.success());
    let p = problem(dir.path(), &fifo, "NEO", "NEO");
    let (code, err) = evaluate_within(&p, Duration::from_secs(10));
    refused(
        code,
        &err,
        &["motors.json: cannot read catalogue: it is a FIFO, not a regular file"],
    );
    // A problem file that is a FIFO is refused the same way.
    let (code, err) = evaluate_within(&fifo, Duration::from_secs(10));
    refused(code, &err, &["motors.json: cannot read: it is a FIFO"]);
}

#[test]
fn an_oversize_catalogue_is_refused_before_parsing() {
    let dir = tempfile::tempdir().unwrap();
    let cat = dir.path().join("huge.json");
    // 17 MiB of valid JSON: one motor and a long description.
    let text = format!(
        "{{\"description\": \"{}\", \"motors\": [{}]}}",
        "x".repeat(17 << 20),
        motor("NEO")
    );
    std::fs::write(&cat, text).unwrap();
    let p = problem(dir.path(), &cat, "NEO", "NEO");
    let (code, err) = evaluate_within(&p, Duration::from_secs(10));
    refused(code, &err, &["huge.json: too large (at most 16 MiB)"]);
}

#[test]
fn more_motors_than_the_limit_are_refused_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let cat = dir.path().join("many.json");
    std::fs::write(&cat, catalogue_text(10_001)).unwrap();
    let p = problem(dir.path(), &cat, "m00000", "m00001");
    let (code, err) = evaluate_within(&p, Duration::from_secs(10));
    refused(
        code,
        &err,
        &["many.json: motors: lists more than 10000 motors (at most 10000)"],
    );
    // The bare-list form too (no key: the list is the file).
    let list: Vec<Value> = (0..10_001).map(|i| motor(&format!("m{i:05}"))).collect();
    std::fs::write(&cat, serde_json::to_string(&list).unwrap()).unwrap();
    let (code, err) = evaluate_within(&p, Duration::from_secs(10));
    refused(
        code,
        &err,
        &["many.json: lists more than 10000 motors (at most 10000)"],
    );
}

#[test]
fn a_byte_order_mark_is_dropped_and_entries_must_be_objects() {
    let dir = tempfile::tempdir().unwrap();
    let cat = dir.path().join("bom.json");
    std::fs::write(
        &cat,
        format!(
            "\u{feff}{}",
            json!({"motors": [motor("NEO"), motor("Kraken")]})
        ),
    )
    .unwrap();
    let p = problem(dir.path(), &cat, "Kraken", "NEO");
    let (code, err) = evaluate_within(&p, Duration::from_secs(10));
    assert_eq!(code, Some(0), "{err}");
    // A motor written as an array (read by position before) is refused.
    std::fs::write(&cat, r#"{"motors": [["NEO", 5880, 3.28, 181, 1.3, 12]]}"#).unwrap();
    let p = problem(dir.path(), &cat, "NEO", "NEO");
    let (code, err) = evaluate_within(&p, Duration::from_secs(10));
    refused(
        code,
        &err,
        &["bom.json: motors[0]: invalid type: array, expected an object"],
    );
}

/// The largest catalogue allowed, used by a 256-combination motor choice:
/// the catalogue is read a few times per job (loading it is linear), not
/// twice per combination (each of 10 000 motors, quadratic duplicate and
/// name checks): before, this took minutes; now well under a second of
/// loading. The bound is generous against a loaded machine.
#[test]
fn a_catalogue_at_the_limit_loads_once_per_job_in_linear_time() {
    let dir = tempfile::tempdir().unwrap();
    let cat = dir.path().join("big.json");
    std::fs::write(&cat, catalogue_text(10_000)).unwrap();
    let p = problem(dir.path(), &cat, "m09999", "m09998");
    let mut pf: Value = serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
    let names: Vec<String> = (0..16).map(|i| format!("m{:05}", 9999 - 7 * i)).collect();
    pf["variables"]["drive_motor"] = json!(names);
    pf["variables"]["steer_motor"] = json!(names);
    pf["solver"] = json!({"name": "nelder-mead", "restarts": 1, "iterations": 1, "polish": false});
    std::fs::write(&p, serde_json::to_string(&pf).unwrap()).unwrap();
    let out = dir.path().join("out");
    let t0 = Instant::now();
    let o = bin()
        .args([
            "optimize",
            p.to_str().unwrap(),
            "-q",
            "-o",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    let took = t0.elapsed();
    assert!(
        o.status.success() || o.status.code() == Some(1),
        "{}",
        stderr(&o)
    );
    let result: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("result.json")).unwrap()).unwrap();
    assert_eq!(
        result["result"]["candidates"].as_array().unwrap().len(),
        256
    );
    assert!(took < Duration::from_secs(20), "took {took:?}");
}

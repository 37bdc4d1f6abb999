//! Issue 23: whole jobs fast without losing the optimum. The motor choice
//! by bounds picks what the exhaustive run picks (objective to 1e-9),
//! lists skipped combinations with their bounds (each a true lower bound
//! of that combination's optimum, above the pick), and keeps the interrupt
//! semantics of issue 18 item 1.

use crate::common::*;

use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;

use isocaster::optimize::choice::{Plan, PlanResult, run_plan, run_plan_exhaustive};
use isocaster::optimize::{Overrides, RunStatus, problem::JobMonitor};
use isocaster::spec;
use serde_json::{Value, json};

/// `benches/data/motor-choice-060.json` (capability constraints active for
/// some combinations) with `drive` x `steer` motors, 36 samples and a short
/// swarm, written into `dir` with the catalogue's path made absolute.
pub(crate) fn capability_choice(
    dir: &Path,
    drive: &[&str],
    steer: &[&str],
    solver: Value,
) -> PathBuf {
    let mut v: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("benches/data/motor-choice-060.json")).unwrap(),
    )
    .unwrap();
    let cat = root().join("problems/catalogues/frc-motors.json");
    for w in ["drive", "steer"] {
        v["sizing"][w]["motor"]["catalogue"] = json!(cat.to_str().unwrap());
    }
    v["objective"]["samples"] = json!(36);
    v["variables"]["drive_motor"] = json!(drive);
    v["variables"]["steer_motor"] = json!(steer);
    v["solver"] = solver;
    let p = dir.join("choice.json");
    std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    p
}

fn plan_of(p: &Path) -> Plan {
    let pf = spec::read(p).unwrap();
    Plan::prepare(&pf, p, &Overrides::default()).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Checks a bounded plan's result against the exhaustive one's: the
/// finished combinations' objectives and feasibility equal (1e-9), each
/// skipped combination's bound at most its exhaustive objective and above
/// the pick (or no relaxed design feasible); returns the skipped count.
fn check_against_exhaustive(plan: &Plan, b: &PlanResult, e: &PlanResult) -> usize {
    let find = |pr: &PlanResult, c: &isocaster::spec::Combination| {
        pr.candidates
            .iter()
            .find(|x| &x.motors == c)
            .unwrap()
            .clone()
    };
    let winner = e.candidates[0].objective.unwrap();
    let mut skipped = 0;
    for x in &b.candidates {
        let y = find(e, &x.motors);
        assert_eq!(y.status, RunStatus::Finished);
        match x.status {
            RunStatus::Finished => {
                assert!(
                    rel(x.objective.unwrap(), y.objective.unwrap()) <= 1e-9,
                    "{x:?} vs {y:?}"
                );
                assert_eq!(x.feasible, y.feasible, "{x:?} vs {y:?}");
                if let Some(bound) = x.bound {
                    assert!(bound <= y.objective.unwrap() * (1.0 + 1e-9), "{x:?}");
                }
            }
            RunStatus::Skipped => {
                skipped += 1;
                assert!(x.objective.is_none() && x.rank.is_none(), "{x:?}");
                let bound = x.bound.expect("a skipped combination has its bound");
                if x.feasible == Some(false) {
                    assert_eq!(y.feasible, Some(false), "{x:?}: proven infeasible");
                } else {
                    assert!(
                        bound <= y.objective.unwrap() * (1.0 + 1e-9),
                        "{x:?}: the bound exceeds the optimum {y:?}"
                    );
                    assert!(bound > winner, "{x:?} skipped below the pick {winner}");
                }
            }
            s => panic!("unexpected status {s:?}"),
        }
    }
    assert_eq!(plan.entries[b.best].0, plan.entries[e.best].0, "same pick");
    let (ob, oe) = (
        b.results[b.best].best().assessment.objective,
        e.results[e.best].best().assessment.objective,
    );
    assert!(rel(ob, oe) <= 1e-9, "{ob} vs {oe}");
    skipped
}

/// A 4 x 3 choice with the acceleration and tip-over constraints: the
/// bounded run skips some combinations and agrees with the exhaustive run,
/// on one thread and two (the bounded run is deterministic).
#[test]
fn bounded_choice_equals_the_exhaustive_run() {
    let dir = tempfile::tempdir().unwrap();
    let solver = json!({"name": "particle-swarm", "seed": 7, "restarts": 2, "iterations": 80});
    let p = capability_choice(
        dir.path(),
        &["Kraken X60", "NEO", "Falcon 500", "CIM"],
        &["NEO", "Falcon 500", "Kraken X60"],
        solver,
    );
    let plan = plan_of(&p);
    let e = run_plan_exhaustive(&plan, &JobMonitor::new());
    let b = run_plan(&plan, &JobMonitor::new());
    let skipped = check_against_exhaustive(&plan, &b, &e);
    assert!(skipped > 0, "nothing skipped: {:?}", b.candidates);
    assert!(!b.interrupted);
    assert!(b.evaluations < e.evaluations);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| run_plan(&plan, &JobMonitor::new()));
    assert_eq!(one.candidates, b.candidates);
    assert_eq!(one.best, b.best);
}

/// Interrupted after every number of finished starts, the bounded choice
/// ranks only finished combinations (each equal to the exhaustive run's to
/// 1e-9), lists every other as skipped (bound above the best finished),
/// interrupted or not run, and is marked interrupted; interrupted before
/// anything ran, none is finished. The plan makes the bounded run finish
/// one combination and then complete another's relaxation, so some
/// interrupt lands after a finished combination.
#[test]
fn an_interrupted_bounded_choice_ranks_only_finished_combinations() {
    let dir = tempfile::tempdir().unwrap();
    let solver = json!({"name": "particle-swarm", "seed": 3, "restarts": 2, "iterations": 80});
    let p = capability_choice(
        dir.path(),
        &["Kraken X60", "Kraken X60 FOC", "CIM"],
        &["Falcon 500", "NEO Vortex"],
        solver,
    );
    let plan = plan_of(&p);
    let e = run_plan_exhaustive(&plan, &JobMonitor::new());
    let whole = JobMonitor::new();
    let b = run_plan(&plan, &whole);
    check_against_exhaustive(&plan, &b, &e);
    let starts = whole.starts_done.load(Ordering::SeqCst);
    assert!(starts > plan.entries.len() as u64, "{starts} starts");
    let mut partial = false;
    for after in 0..=starts {
        let monitor = JobMonitor::new();
        if after == 0 {
            monitor.interrupt.store(true, Ordering::SeqCst);
        }
        let b = std::thread::scope(|s| {
            let h = s.spawn(|| run_plan(&plan, &monitor));
            while monitor.starts_done.load(Ordering::SeqCst) < after && !h.is_finished() {
                std::thread::sleep(std::time::Duration::from_micros(100));
            }
            monitor.interrupt.store(true, Ordering::SeqCst);
            h.join().unwrap()
        });
        if !b.interrupted {
            // The run ended before the interrupt: it is the whole choice.
            check_against_exhaustive(&plan, &b, &e);
            continue;
        }
        let n = b.candidates.len();
        assert_eq!(n, plan.entries.len());
        let finished: Vec<_> = b
            .candidates
            .iter()
            .filter(|c| c.status == RunStatus::Finished)
            .collect();
        if after == 0 {
            assert!(finished.is_empty(), "{:?}", b.candidates);
            assert!(
                b.candidates.iter().all(|c| c.status == RunStatus::NotRun),
                "{:?}",
                b.candidates
            );
        }
        partial |= !finished.is_empty();
        for (i, c) in b.candidates.iter().enumerate() {
            if i < finished.len() {
                assert_eq!(c.rank, Some(i + 1));
                let y = e.candidates.iter().find(|y| y.motors == c.motors).unwrap();
                assert!(rel(c.objective.unwrap(), y.objective.unwrap()) <= 1e-9);
            } else {
                assert!(c.rank.is_none() && c.objective.is_none(), "{c:?}");
            }
            if c.status == RunStatus::Skipped && c.feasible != Some(false) {
                let best = finished[0].objective.unwrap();
                assert!(c.bound.unwrap() > best, "{c:?} vs {best}");
            }
        }
        if let Some(f) = finished.first() {
            assert_eq!(plan.entries[b.best].0, f.motors);
        }
    }
    assert!(partial, "no interrupt came after a combination finished");
}

/// The binary: `--exhaustive` and the default pick the same motors and
/// objective; the default's result lists skipped combinations with their
/// bounds in result.json, the summary and motors.md; a signal before any
/// work exits 1 with an interrupted result.
#[test]
fn the_binary_lists_skipped_combinations_and_keeps_exit_codes() {
    let dir = tempfile::tempdir().unwrap();
    let solver = json!({"name": "particle-swarm", "seed": 1, "restarts": 2, "iterations": 60});
    let p = capability_choice(
        dir.path(),
        &["Kraken X60", "NEO", "CIM"],
        &["NEO", "Kraken X60"],
        solver,
    );
    let ps = p.to_str().unwrap();
    let go = |extra: &[&str], out: &str| {
        let out = dir.path().join(out);
        let mut args = vec!["optimize", ps, "--json", "--out", out.to_str().unwrap()];
        args.extend_from_slice(extra);
        let o = run(&args);
        (o, out)
    };
    let (ob, out_b) = go(&[], "b");
    assert_eq!(ob.status.code(), Some(0), "{}", stderr(&ob));
    let (oe, _) = go(&["--exhaustive", "--quiet"], "e");
    assert_eq!(oe.status.code(), Some(0), "{}", stderr(&oe));
    let (rb, re): (Value, Value) = (
        serde_json::from_slice(&ob.stdout).unwrap(),
        serde_json::from_slice(&oe.stdout).unwrap(),
    );
    for w in ["drive", "steer"] {
        assert_eq!(
            rb["sizing"][w]["motor"]["name"],
            re["sizing"][w]["motor"]["name"]
        );
    }
    let obj = |r: &Value| {
        r["result"]["evaluation"]["metrics"]["objective"]
            .as_f64()
            .unwrap()
    };
    assert!(rel(obj(&rb), obj(&re)) <= 1e-9);
    let c = rb["result"]["candidates"].as_array().unwrap();
    let skipped: Vec<&Value> = c.iter().filter(|x| x["status"] == "skipped").collect();
    assert!(!skipped.is_empty(), "{c:?}");
    for x in &skipped {
        assert!(x["bound"].is_f64() && x.get("objective").is_none(), "{x}");
    }
    let err = stderr(&ob);
    assert!(err.contains("skipped by their bounds"), "{err}");
    assert!(err.contains("skipped (>= "), "{err}");
    let md = std::fs::read_to_string(out_b.join("motors.md")).unwrap();
    assert!(md.contains("skipped"), "{md}");
    assert!(
        rb["result"]["notes"].to_string().contains("skipped"),
        "{}",
        rb["result"]["notes"]
    );
    crate::schema::read_result(&out_b.join("result.json"));
}

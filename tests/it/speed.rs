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
    assert_eq!(
        plan.entries[b.best].motors, plan.entries[e.best].motors,
        "same pick"
    );
    let (ob, oe) = (
        b.results[b.best].best().assessment.objective,
        e.results[e.best].best().assessment.objective,
    );
    assert!(rel(ob, oe) <= 1e-9, "{ob} vs {oe}");
    skipped
}

/// The bounded choice of `plan` on one thread equals `b` (its run on the
/// default pool): every candidate and the pick.
fn same_on_one_thread(plan: &Plan, b: &PlanResult) {
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| run_plan(plan, &JobMonitor::new()));
    assert_eq!(one.candidates, b.candidates);
    assert_eq!(one.best, b.best);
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
    same_on_one_thread(&plan, &b);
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
            assert_eq!(plan.entries[b.best].motors, f.motors);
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

/// Issue 23 target 4 in small: a catalogue with one motor at several
/// voltages and ratings (same rotor, one stronger than the other in every
/// figure) and a copy of one motor under another name. The dominated
/// combinations are decided by their dominators (finished with a
/// dominator's design and the very same objective, or skipped with the
/// dominator's bound), and the choice equals the exhaustive run's: same
/// motors (the copy, later in the list, ties with its original and is
/// ranked after it), every finished objective to 1e-9, every bound below
/// its combination's optimum.
#[test]
fn dominated_motors_are_decided_by_their_dominators() {
    let dir = tempfile::tempdir().unwrap();
    let fifty: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("benches/data/frc-motors-50.json")).unwrap(),
    )
    .unwrap();
    let pick = |name: &str| {
        fifty["motors"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| m["name"] == name)
            .unwrap()
            .clone()
    };
    let drive = [
        "Kraken X60 10 V 30 A",
        "Kraken X60 12 V 20 A",
        "Kraken X60 12 V 40 A",
        "CIM 12 V 30 A",
        "Kraken X60 FOC 12 V 40 A",
    ];
    let steer = [
        "NEO 8 V 30 A",
        "NEO 10 V 30 A",
        "NEO 12 V 30 A",
        "Falcon 500 12 V 30 A",
    ];
    let mut motors: Vec<Value> = drive.iter().chain(&steer).map(|n| pick(n)).collect();
    let mut copy = pick("Kraken X60 12 V 40 A");
    copy["name"] = json!("Kraken X60 12 V 40 A copy");
    motors.push(copy);
    std::fs::write(
        dir.path().join("cat.json"),
        serde_json::to_string(&json!({ "motors": motors })).unwrap(),
    )
    .unwrap();
    let solver = json!({"name": "particle-swarm", "seed": 5, "restarts": 2, "iterations": 80});
    let mut drive: Vec<&str> = drive.to_vec();
    drive.push("Kraken X60 12 V 40 A copy");
    let p = capability_choice(dir.path(), &drive, &steer, solver);
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
    for w in ["drive", "steer"] {
        let m = &mut v["sizing"][w]["motor"];
        m["catalogue"] = json!("cat.json");
        m["name"] = json!(if w == "drive" { drive[0] } else { steer[0] });
        m.as_object_mut().unwrap().remove("continuous_current");
    }
    std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    let plan = plan_of(&p);
    assert_eq!(plan.entries.len(), 24);
    let doms = isocaster::optimize::bounded::dominators(&plan);
    let label = |i: usize| plan.entries[i].motors.label();
    // Maximal: the 12 V 40 A Kraken, the CIM and the FOC Kraken with the
    // 12 V NEO and the Falcon; the copy is dominated by its original.
    let maximal: Vec<String> = (0..24).filter(|&i| doms[i].is_empty()).map(label).collect();
    assert_eq!(
        maximal,
        [
            "Kraken X60 12 V 40 A / NEO 12 V 30 A",
            "Kraken X60 12 V 40 A / Falcon 500 12 V 30 A",
            "CIM 12 V 30 A / NEO 12 V 30 A",
            "CIM 12 V 30 A / Falcon 500 12 V 30 A",
            "Kraken X60 FOC 12 V 40 A / NEO 12 V 30 A",
            "Kraken X60 FOC 12 V 40 A / Falcon 500 12 V 30 A",
        ]
    );
    let first = |d: &str, s: &str| (0..24).find(|&i| label(i) == format!("{d} / {s}")).unwrap();
    let copy = first("Kraken X60 12 V 40 A copy", "NEO 12 V 30 A");
    assert_eq!(doms[copy], [first("Kraken X60 12 V 40 A", "NEO 12 V 30 A")]);
    // The 10 V Kraken is below both 12 V 40 A Krakens (the FOC has the same
    // rotor, a larger stall torque and a free speed above the 10 V one's).
    let low = first("Kraken X60 10 V 30 A", "NEO 8 V 30 A");
    assert_eq!(doms[low].len(), 2, "{:?}", doms[low]);
    let e = run_plan_exhaustive(&plan, &JobMonitor::new());
    let b = run_plan(&plan, &JobMonitor::new());
    let skipped = check_against_exhaustive(&plan, &b, &e);
    assert!(!b.interrupted);
    assert!(
        b.evaluations * 3 < e.evaluations,
        "{} vs {}",
        b.evaluations,
        e.evaluations
    );
    let cand = |i: usize| {
        b.candidates
            .iter()
            .find(|c| c.motors == plan.entries[i].motors)
            .unwrap()
    };
    // Decided by dominance: a finished one at its dominator's objective,
    // bit for bit, and skipped ones with a bound.
    let tied = (0..24).filter(|&i| !doms[i].is_empty()).any(|i| {
        let c = cand(i);
        c.status == RunStatus::Finished && doms[i].iter().any(|&m| cand(m).objective == c.objective)
    });
    assert!(tied, "{:?}", b.candidates);
    let dominated_skips = (0..24)
        .filter(|&i| !doms[i].is_empty() && cand(i).status == RunStatus::Skipped)
        .inspect(|&i| assert!(cand(i).bound.is_some_and(f64::is_finite), "{:?}", cand(i)))
        .count();
    assert!(dominated_skips > 0 && skipped >= dominated_skips);
    // The copy ties with its original and comes after it.
    let (o, c) = (
        cand(first("Kraken X60 12 V 40 A", "NEO 12 V 30 A")),
        cand(copy),
    );
    assert_eq!(o.status, RunStatus::Finished);
    assert_eq!(c.status, RunStatus::Finished);
    assert_eq!(c.objective, o.objective);
    assert!(c.rank > o.rank, "{o:?} {c:?}");
    same_on_one_thread(&plan, &b);
}

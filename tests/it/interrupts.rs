//! Issue 18 items 1 and 2: a signal during a motor choice (or a Pareto
//! front) never yields a result called complete, an interrupted choice
//! ranks only the combinations that finished, and the summary's and
//! result's figures count the whole job.

use crate::common::*;

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::Duration;

use serde_json::{Value, json};

/// A catalogue of `n` variants of the Kraken X60 (torque, rotor inertia
/// and free speed scaled), so that every combination has its own optimum.
pub(crate) fn catalogue(dir: &Path, n: usize) {
    let c: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("problems/catalogues/frc-motors.json")).unwrap(),
    )
    .unwrap();
    let base = c["motors"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "Kraken X60")
        .unwrap()
        .clone();
    let motors: Vec<Value> = (0..n)
        .map(|i| {
            let f = 1.0 + 0.15 * i as f64;
            let mut m = base.clone();
            m["name"] = json!(format!("V{i:03}"));
            m["stall_torque"] = json!(base["stall_torque"].as_f64().unwrap() * f);
            m["rotor_inertia"] = json!(base["rotor_inertia"].as_f64().unwrap() * f);
            m["free_speed_rpm"] =
                json!((base["free_speed_rpm"].as_f64().unwrap() / (0.7 + 0.3 * f)).round());
            m
        })
        .collect();
    std::fs::write(
        dir.join("cat.json"),
        serde_json::to_string_pretty(&json!({ "motors": motors })).unwrap(),
    )
    .unwrap();
}

/// `problems/tidybot-motor-choice.json` choosing both motors among `n`
/// catalogue variants ("all"), `restarts` starts of `iterations` swarm
/// iterations each; `edit` changes it further.
pub(crate) fn choice_problem(
    dir: &Path,
    name: &str,
    n: usize,
    solver: Value,
    edit: impl FnOnce(&mut Value),
) -> PathBuf {
    catalogue(dir, n);
    let mut v: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("problems/tidybot-motor-choice.json")).unwrap(),
    )
    .unwrap();
    for w in ["drive", "steer"] {
        v["sizing"][w]["motor"]["catalogue"] = json!("cat.json");
        v["sizing"][w]["motor"]["name"] = json!("V000");
    }
    v["variables"]["drive_motor"] = json!("all");
    v["variables"]["steer_motor"] = json!("all");
    v["solver"] = solver;
    v["name"] = json!(name);
    edit(&mut v);
    let p = dir.join(format!("{name}.json"));
    std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    p
}

fn read_json(p: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

/// Waits until `path` exists (the job has installed its signal handler and
/// claimed its output directory) or `child` has ended.
fn wait_for(child: &mut Child, path: &Path) {
    while !path.exists() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the job ended before {} appeared",
            path.display()
        );
        std::thread::sleep(Duration::from_millis(2));
    }
}

fn signal(child: &Child, sig: &str) {
    let st = Command::new("kill")
        .args([&format!("-{sig}"), &child.id().to_string()])
        .status()
        .unwrap();
    assert!(st.success());
}

/// Starts `isocaster ARGS --out out`, sends `sig` `delay` after its lock
/// file appeared, and returns its output (and whether it was still running
/// when signalled).
fn interrupt(args: &[&str], out: &Path, sig: &str, delay: Duration) -> (Output, bool) {
    let mut child = bin()
        .args(args)
        .arg("--out")
        .arg(out)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    wait_for(&mut child, &out.join(".isocaster.lock"));
    std::thread::sleep(delay);
    let running = child.try_wait().unwrap().is_none();
    signal(&child, sig);
    (child.wait_with_output().unwrap(), running)
}

/// The objective of one combination optimised on its own: the problem with
/// the two motors written in by hand (no motor variables), the same seed.
fn single_combination(dir: &Path, problem: &Path, drive: &str, steer: &str) -> Value {
    let mut v = read_json(problem);
    let vars = v["variables"].as_object_mut().unwrap();
    vars.remove("drive_motor");
    vars.remove("steer_motor");
    v["sizing"]["drive"]["motor"]["name"] = json!(drive);
    v["sizing"]["steer"]["motor"]["name"] = json!(steer);
    let p = dir.join(format!("single-{drive}-{steer}.json"));
    std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    let out = dir.join(format!("single-{drive}-{steer}"));
    let o = bin()
        .args(["optimize", "--quiet", "--json"])
        .arg(&p)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    serde_json::from_slice(&o.stdout).unwrap()
}

/// Checks an interrupted choice's result: exit 1 and one line, marked
/// interrupted, the finished combinations ranked 1.. by their objective
/// (feasible first) and each equal to that combination optimised on its own,
/// the others unranked and without figures, the winner the best finished
/// one, and the summary saying how many finished. Returns how many did.
fn check_interrupted_choice(
    dir: &Path,
    problem: &Path,
    o: &Output,
    out: &Path,
    total: usize,
    sig: &str,
) -> usize {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(1), "SIG{sig}: {err}");
    assert_eq!(err.lines().count(), 1, "SIG{sig}: {err}");
    assert!(err.starts_with("error: interrupted: "), "SIG{sig}: {err}");
    assert!(!err.contains("internal error"), "SIG{sig}: {err}");
    let r = crate::schema::read_result(&out.join("result.json"));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v, r, "SIG{sig}: --json prints result.json");
    assert_eq!(r["result"]["interrupted"], true, "SIG{sig}");
    let c = r["result"]["candidates"].as_array().unwrap();
    assert_eq!(c.len(), total, "SIG{sig}: every combination listed");
    let finished: Vec<&Value> = c.iter().filter(|x| x["status"] == "finished").collect();
    let done = finished.len();
    assert!(done < total, "SIG{sig}: the job was cut short");
    // Finished first, ranked 1..done in order of (infeasible, objective).
    for (i, x) in c.iter().enumerate() {
        if i < done {
            assert_eq!(x["status"], "finished", "SIG{sig}: {x}");
            assert_eq!(x["rank"], json!(i + 1), "SIG{sig}: {x}");
            assert!(x["objective"].is_f64(), "SIG{sig}: {x}");
        } else {
            assert!(
                x["status"] == "interrupted" || x["status"] == "not_run",
                "SIG{sig}: {x}"
            );
            for k in ["rank", "objective", "feasible", "tightest_constraint"] {
                assert!(x.get(k).is_none(), "SIG{sig}: {k} of an unfinished {x}");
            }
        }
    }
    let key = |x: &Value| {
        (
            x["feasible"] != true,
            x["objective"].as_f64().unwrap_or(f64::NAN),
        )
    };
    assert!(
        finished.windows(2).all(|w| key(w[0]) <= key(w[1])),
        "SIG{sig}: ranked by objective: {finished:?}"
    );
    // A ranked combination is a finished one: its objective is that of the
    // combination optimised on its own, uninterrupted (checked for the best
    // and the last ranked).
    for x in [finished.first(), finished.last()].into_iter().flatten() {
        let (d, s) = (
            x["drive_motor"].as_str().unwrap(),
            x["steer_motor"].as_str().unwrap(),
        );
        let one = single_combination(dir, problem, d, s);
        assert_eq!(
            x["objective"], one["result"]["evaluation"]["metrics"]["objective"],
            "SIG{sig}: {d} / {s}"
        );
    }
    // The winner is the best finished combination (when one finished).
    let chosen = (
        r["sizing"]["drive"]["motor"]["name"].clone(),
        r["sizing"]["steer"]["motor"]["name"].clone(),
    );
    if let Some(best) = finished.first() {
        assert_eq!(
            chosen,
            (best["drive_motor"].clone(), best["steer_motor"].clone()),
            "SIG{sig}"
        );
        assert_eq!(
            r["result"]["evaluation"]["metrics"]["objective"], best["objective"],
            "SIG{sig}"
        );
    }
    let notes = r["result"]["notes"].to_string();
    assert!(
        notes.contains(&format!("{done} of {total} motor combinations finished"))
            || (done == 0 && notes.contains("none is ranked")),
        "SIG{sig}: {notes}"
    );
    if done > 0 {
        assert!(
            err.contains(&format!("{done} of {total} motor combinations finished")),
            "SIG{sig}: {err}"
        );
    }
    // The motor sheet and the report say it too.
    let md = std::fs::read_to_string(out.join("motors.md")).unwrap();
    assert!(md.contains("not run") || md.contains("interrupted"), "{md}");
    done
}

/// SIGINT, SIGTERM and SIGHUP during a 64-combination motor choice, as soon
/// as the job has started and at two later moments, on one thread and on
/// two: every run exits 1 marked interrupted and ranks only finished
/// combinations; over the later moments some run has some finished and
/// some not.
#[test]
fn signals_during_a_motor_choice_rank_only_finished_combinations() {
    let dir = tempfile::tempdir().unwrap();
    // Long enough (several seconds on an idle machine) that the last moment
    // below is well inside the job, not at its end.
    let solver = json!({"name": "particle-swarm", "seed": 2, "restarts": 2, "iterations": 240, "patience": 0});
    let p = choice_problem(dir.path(), "sigchoice", 8, solver, |_| {});
    let ps = p.to_str().unwrap();
    let mut mixed = false;
    let mut i = 0;
    for (sig, threads, delay_ms) in [
        ("INT", "1", 0),
        ("TERM", "2", 0),
        ("HUP", "1", 0),
        ("INT", "1", 400),
        ("TERM", "2", 400),
        ("HUP", "1", 900),
        ("INT", "2", 900),
    ] {
        i += 1;
        let out = dir.path().join(format!("out{i}"));
        let args = ["optimize", "--json", "--quiet", "--threads", threads, ps];
        let (o, running) = interrupt(&args, &out, sig, Duration::from_millis(delay_ms));
        assert!(running, "SIG{sig}: the job ended before the signal");
        let done = check_interrupted_choice(dir.path(), &p, &o, &out, 64, sig);
        mixed |= done > 0;
    }
    // On a loaded machine the later moments may still precede the first
    // finished combination: later ones then, while the job still runs.
    for delay_ms in [1500, 3000, 6000] {
        if mixed {
            break;
        }
        i += 1;
        let out = dir.path().join(format!("out{i}"));
        let args = ["optimize", "--json", "--quiet", "--threads", "1", ps];
        let (o, running) = interrupt(&args, &out, "INT", Duration::from_millis(delay_ms));
        if !running {
            break;
        }
        mixed |= check_interrupted_choice(dir.path(), &p, &o, &out, 64, "INT") > 0;
    }
    assert!(mixed, "no signal came after a combination finished");
}

/// The summary's and result's figures count the whole job: every
/// combination's evaluations and the wall time of all of them; the chosen
/// combination's are `winner_evaluations` and `winner_wall_time_s`, equal
/// to that combination optimised on its own.
#[test]
fn a_motor_choice_reports_the_whole_jobs_evaluations_and_time() {
    let dir = tempfile::tempdir().unwrap();
    let solver = json!({"name": "particle-swarm", "seed": 4, "restarts": 2, "iterations": 25});
    let p = choice_problem(dir.path(), "figures", 3, solver, |_| {});
    let out = dir.path().join("out");
    let t0 = std::time::Instant::now();
    let o = bin()
        .args(["optimize", "--threads", "1"])
        .arg(&p)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let elapsed = t0.elapsed().as_secs_f64();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let r = crate::schema::read_result(&out.join("result.json"));
    let res = &r["result"];
    assert_eq!(res["interrupted"], false);
    let c = res["candidates"].as_array().unwrap();
    assert_eq!(c.len(), 9);
    assert!(c.iter().all(|x| x["status"] == "finished"));
    // Each combination alone: its evaluations; together the whole job's.
    let mut sum = 0;
    let mut winner = None;
    for x in c {
        let (d, s) = (
            x["drive_motor"].as_str().unwrap(),
            x["steer_motor"].as_str().unwrap(),
        );
        let one = single_combination(dir.path(), &p, d, s);
        let n = one["result"]["evaluations"].as_u64().unwrap();
        assert!(n > 100);
        sum += n;
        if x["rank"] == 1 {
            winner = Some((n, one["result"]["wall_time_s"].as_f64().unwrap()));
        }
    }
    let (wn, _) = winner.unwrap();
    assert_eq!(res["evaluations"].as_u64().unwrap(), sum);
    assert_eq!(res["winner_evaluations"].as_u64().unwrap(), wn);
    assert!(wn < sum);
    let (wall, wwall) = (
        res["wall_time_s"].as_f64().unwrap(),
        res["winner_wall_time_s"].as_f64().unwrap(),
    );
    assert!(wwall > 0.0 && wwall < wall, "{wwall} {wall}");
    assert!(wall < elapsed, "{wall} {elapsed}");
    // The starts of the result are the winner's.
    let starts: u64 = res["starts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["evaluations"].as_u64().unwrap())
        .sum();
    assert_eq!(starts, wn);
    // The summary says the whole job's figures, then the winner's.
    let err = stderr(&o);
    assert!(
        err.contains(&format!(
            "figures: 9 motor combinations (9 finished), {sum} evaluations in {wall:.3} s on 1 thread"
        )),
        "{err}"
    );
    assert!(
        err.contains(&format!(
            "chosen combination: 2 starts, {wn} evaluations in {wwall:.3} s"
        )),
        "{err}"
    );
    // The report too.
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(
        html.contains(&format!("{sum} evaluations in {wall:.3} s")),
        "report.html"
    );
}

/// `pareto` stopped by a signal once some points have finished: exit 1,
/// `"interrupted": true`, only finished points written (each a complete,
/// uninterrupted result), none of a later point.
#[test]
fn signals_stop_pareto_keeping_only_finished_points() {
    let dir = tempfile::tempdir().unwrap();
    let mut seen_points = false;
    for (i, (sig, delay_ms)) in [("INT", 0), ("TERM", 700), ("HUP", 1400), ("INT", 2500)]
        .into_iter()
        .enumerate()
    {
        let out = dir.path().join(format!("front{i}"));
        let args = [
            "pareto",
            "problems/pareto-isotropy-torque.json",
            "--objectives",
            "translational,motor_torque",
            "--points",
            "400",
            "--threads",
            "1",
            "--json",
            "--quiet",
        ];
        let (o, running) = interrupt(&args, &out, sig, Duration::from_millis(delay_ms));
        assert!(running, "SIG{sig}: pareto ended before the signal");
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "SIG{sig}: {err}");
        assert_eq!(err.lines().count(), 1, "SIG{sig}: {err}");
        assert!(err.starts_with("error: interrupted: "), "SIG{sig}: {err}");
        let v: Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(v["interrupted"], true, "SIG{sig}");
        let points = v["points"].as_array().unwrap();
        assert!(points.len() < 400, "SIG{sig}");
        seen_points |= points.len() >= 2;
        let mut files: Vec<String> = std::fs::read_dir(&out)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.starts_with("point-"))
            .collect();
        files.sort();
        let listed: Vec<String> = points
            .iter()
            .filter_map(|p| p["file"].as_str().map(str::to_string))
            .collect();
        assert_eq!(files, listed, "SIG{sig}: the finished points, no more");
        for f in &files {
            let r = crate::schema::read_result(&out.join(f));
            assert_eq!(r["result"]["interrupted"], false, "SIG{sig}: {f}");
        }
        let csv = std::fs::read_to_string(out.join("pareto.csv")).unwrap();
        assert_eq!(csv.lines().count(), points.len() + 1, "SIG{sig}: {csv}");
        assert!(!out.join(".isocaster.lock").exists());
    }
    assert!(seen_points, "no signal came after two points had finished");
}

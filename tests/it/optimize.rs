//! Optimisation jobs: optimality against a long search, feasibility,
//! determinism across thread counts, interrupts, bad input.

use crate::common::*;

use std::path::{Path, PathBuf};
use std::process::Command;

use isocaster::optimize::{self, Job, Overrides, problem::JobMonitor};
use isocaster::spec;

/// The shipped optimisation problems (files with `variables`).
const PROBLEMS: [&str; 6] = [
    "thesis-four-wheel",
    "table-4-1",
    "three-wheel",
    "five-wheel",
    "free-placement",
    "motor-limits",
];

fn reference() -> serde_json::Value {
    serde_json::from_str(
        &std::fs::read_to_string(root().join("tests/reference_optima.json")).unwrap(),
    )
    .unwrap()
}

fn run_job(
    name: &str,
    restarts: Option<usize>,
    iterations: Option<u64>,
    threads: usize,
) -> (Job, optimize::JobResult) {
    let path = root().join(format!("problems/{name}.json"));
    let mut pf = spec::read(&path).unwrap();
    if let Some(s) = pf.solver.as_mut() {
        if restarts.is_some() {
            s.restarts = restarts;
        }
        if iterations.is_some() {
            s.iterations = iterations;
        }
    }
    let job = Job::prepare(&pf, &path, &Overrides::default()).unwrap();
    let shared = JobMonitor::new();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let res = pool.install(|| optimize::run(&job, &shared));
    (job, res)
}

/// Every constraint of the reported best design holds to 1e-9, checked by
/// a fresh evaluation of the design (not the optimiser's own bookkeeping).
fn assert_feasible(job: &Job, res: &optimize::JobResult) {
    let d = job.design_at(&res.best().x);
    let e = isocaster::evaluate::evaluate_design(&d);
    for c in &e.constraints {
        assert!(c.value <= 1e-9, "{}: {} = {}", d.name, c.name, c.value);
    }
    assert!(e.feasible);
}

/// The default job of every shipped problem reaches the best objective of
/// a much longer search (tests/reference_optima.json, from the ignored
/// `long_search_matches_reference`) within 1e-6 relative, feasibly.
#[test]
fn shipped_problems_reach_the_long_search_optimum() {
    let r = reference();
    for name in PROBLEMS {
        let (job, res) = run_job(name, None, None, 2);
        assert!(res.feasible(), "{name}: infeasible");
        assert_feasible(&job, &res);
        let best = res.best().assessment.objective;
        let want = r[name]["objective"].as_f64().unwrap();
        let rel = (best - want) / want;
        assert!(
            rel.abs() <= 1e-6,
            "{name}: {best} vs reference {want} (rel {rel:e})"
        );
    }
}

/// The long search behind tests/reference_optima.json: 48 starts with four
/// times the iterations. Run with `cargo test --release -- --ignored`.
#[test]
#[ignore]
fn long_search_matches_reference() {
    let r = reference();
    let mut failures = Vec::new();
    for name in PROBLEMS {
        let (job, res) = run_job(name, Some(48), Some(600), 2);
        assert_feasible(&job, &res);
        let best = res.best().assessment.objective;
        let d = job.design_at(&res.best().x);
        println!(
            "\"{name}\": {{ \"objective\": {best:.12}, \"b\": {}, \"r\": {}, \"m3\": {}, \"angles_deg\": {:?} }},",
            d.caster.b,
            d.caster.r,
            d.caster.m3,
            d.angles_deg()
        );
        let want = r[name]["objective"].as_f64().unwrap();
        if ((best - want) / want).abs() > 1e-6 {
            failures.push(format!("{name}: long {best} vs reference {want}"));
        }
        let spread = res
            .starts
            .iter()
            .filter(|s| s.assessment.feasible())
            .map(|s| s.assessment.objective)
            .fold(0.0_f64, |m, o| m.max((o - best) / best));
        println!("  {name}: worst start is {spread:e} above the best");
        // Independent of the optimiser: no point of a grid over the free
        // parameters (three at most) is feasible and better.
        if job.space.dim() <= 3 {
            let scan = grid_scan(&job, 41);
            println!("  {name}: grid scan best {scan}");
            if scan < best - 1e-9 {
                failures.push(format!("{name}: grid point {scan} beats {best}"));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// Best feasible objective on an `n`-point-per-axis grid of the box.
fn grid_scan(job: &Job, n: usize) -> f64 {
    use isocaster::optimize::problem::assess_design;
    let (lo, hi) = job.space.bounds();
    let dim = lo.len();
    let mut ws = isocaster::evaluate::Scratch::new(job.design.objective.samples);
    let mut best = f64::INFINITY;
    let mut idx = vec![0usize; dim];
    loop {
        let x: Vec<f64> = (0..dim)
            .map(|i| lo[i] + (hi[i] - lo[i]) * idx[i] as f64 / (n - 1) as f64)
            .collect();
        let d = job.design_at(&x);
        let a = assess_design(job, &d.caster, &d.betas, &mut ws);
        if a.feasible() {
            best = best.min(a.objective);
        }
        let mut i = 0;
        loop {
            if i == dim {
                return best;
            }
            idx[i] += 1;
            if idx[i] < n {
                break;
            }
            idx[i] = 0;
            i += 1;
        }
    }
}

#[test]
fn same_seed_same_result_whatever_the_threads() {
    for name in ["thesis-four-wheel", "free-placement"] {
        let (_, a) = run_job(name, Some(3), Some(40), 1);
        let (_, b) = run_job(name, Some(3), Some(40), 2);
        assert_eq!(a.best().x, b.best().x, "{name}: designs differ");
        assert_eq!(a.evaluations, b.evaluations, "{name}");
        for (sa, sb) in a.starts.iter().zip(&b.starts) {
            assert_eq!(sa.x, sb.x);
            assert_eq!(
                sa.assessment.objective.to_bits(),
                sb.assessment.objective.to_bits()
            );
        }
    }
}

fn read_json(p: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

#[test]
fn binary_runs_are_identical_with_one_and_two_threads() {
    let dir = tempfile::tempdir().unwrap();
    let mut designs = Vec::new();
    for t in ["1", "2"] {
        let out = dir.path().join(t);
        let o = bin()
            .args([
                "optimize",
                "problems/motor-limits.json",
                "--quiet",
                "--threads",
                t,
                "--out",
            ])
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let v = crate::schema::read_result(&out.join("result.json"));
        designs.push((
            v["design"].clone(),
            v["wheels"].clone(),
            v["result"]["evaluations"].clone(),
        ));
    }
    assert_eq!(designs[0], designs[1]);
}

#[test]
fn optimize_writes_a_complete_result_directory() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("res");
    let o = bin()
        .args([
            "optimize",
            "problems/thesis-four-wheel.json",
            "--quiet",
            "--json",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    for f in [
        "result.json",
        "history.csv",
        "motors.md",
        "motors.csv",
        "cnpp.svg",
        "convergence.svg",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let stray: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    assert!(stray.is_empty(), "{stray:?}");
    // --json prints the result file itself.
    let printed: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    crate::schema::result_file("optimize --json", &stdout(&o));
    let v = crate::schema::read_result(&out.join("result.json"));
    assert_eq!(printed, v);
    let r = &v["result"];
    assert_eq!(r["solver"], "particle-swarm");
    assert_eq!(r["seed"], 1);
    assert_eq!(r["interrupted"], false);
    assert_eq!(r["feasible"], true);
    assert!(r["evaluations"].as_u64().unwrap() > 1000);
    assert_eq!(r["starts"].as_array().unwrap().len(), 4);
    // SPEC 6: a result keeps the problem's variables and solver (it re-optimises).
    assert_eq!(v["variables"]["b"], serde_json::json!([0.01, 0.1]));
    assert_eq!(v["variables"]["m3"], serde_json::json!([10.0, 50.0]));
    assert_eq!(v["solver"]["name"], "particle-swarm");
    // The result is a valid input to evaluate and motors, and evaluates to
    // what the job reported.
    let res_path = out.join("result.json");
    let e = bin()
        .args(["evaluate", "--json"])
        .arg(&res_path)
        .output()
        .unwrap();
    assert_eq!(e.status.code(), Some(0), "{}", stderr(&e));
    let ev: serde_json::Value = serde_json::from_slice(&e.stdout).unwrap();
    let a = ev["metrics"]["objective"].as_f64().unwrap();
    let b = r["evaluation"]["metrics"]["objective"].as_f64().unwrap();
    assert!((a - b).abs() <= 1e-12 * b, "{a} vs {b}");
    assert_eq!(ev["feasible"], true);
    let m = bin()
        .args(["motors", "--format", "csv"])
        .arg(&res_path)
        .output()
        .unwrap();
    assert_eq!(m.status.code(), Some(0));
    // history.csv: header plus improvements, evaluations increasing per start.
    let hist = std::fs::read_to_string(out.join("history.csv")).unwrap();
    let mut rdr = csv::Reader::from_reader(hist.as_bytes());
    let headers = rdr.headers().unwrap().clone();
    assert_eq!(
        headers.iter().collect::<Vec<_>>(),
        ["start", "evaluation", "objective", "violation", "feasible"]
    );
    assert!(rdr.records().count() > 4);
}

#[test]
fn every_solver_finds_a_feasible_design() {
    let dir = tempfile::tempdir().unwrap();
    let best_pso = reference()["thesis-four-wheel"]["objective"]
        .as_f64()
        .unwrap();
    for s in [
        "particle-swarm",
        "nelder-mead",
        "simulated-annealing",
        "lbfgs",
    ] {
        let out = dir.path().join(s);
        let o = bin()
            .args([
                "optimize",
                "problems/thesis-four-wheel.json",
                "--quiet",
                "--solver",
                s,
                "--out",
            ])
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(0), "{s}: {}", stderr(&o));
        let v = crate::schema::read_result(&out.join("result.json"));
        assert_eq!(v["result"]["solver"], s);
        let obj = v["result"]["evaluation"]["metrics"]["objective"]
            .as_f64()
            .unwrap();
        assert!(
            (obj - best_pso) / best_pso < 1e-6,
            "{s}: {obj} vs {best_pso}"
        );
    }
}

fn write_problem(dir: &Path, name: &str, edit: impl FnOnce(&mut serde_json::Value)) -> PathBuf {
    let mut v = read_json(&root().join("problems/thesis-four-wheel.json"));
    edit(&mut v);
    let p = dir.join(format!("{name}.json"));
    std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    p
}

#[test]
fn bad_problems_exit_2_naming_the_key_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    type Edit = Box<dyn FnOnce(&mut serde_json::Value)>;
    let cases: Vec<(&str, &str, Edit)> = vec![
        (
            "unknown_variable",
            "variables.x",
            Box::new(|v| v["variables"]["x"] = serde_json::json!([0.1, 0.2])),
        ),
        (
            "inverted_bounds",
            "variables.b",
            Box::new(|v| v["variables"]["b"] = serde_json::json!([0.1, 0.01])),
        ),
        (
            "nonpositive_bound",
            "variables.r",
            Box::new(|v| v["variables"]["r"] = serde_json::json!([0.0, 0.1])),
        ),
        (
            "unknown_solver",
            "solver.name",
            Box::new(|v| v["solver"]["name"] = serde_json::json!("genetic")),
        ),
        (
            "unknown_setting",
            "solver.generations",
            Box::new(|v| v["solver"]["generations"] = serde_json::json!(5)),
        ),
        (
            "zero_restarts",
            "solver.restarts",
            Box::new(|v| v["solver"]["restarts"] = serde_json::json!(0)),
        ),
        (
            "zero_iterations",
            "solver.iterations",
            Box::new(|v| v["solver"]["iterations"] = serde_json::json!(0)),
        ),
        (
            "no_variables",
            "variables",
            Box::new(|v| {
                v.as_object_mut().unwrap().remove("variables");
            }),
        ),
        (
            "empty_variables",
            "variables",
            Box::new(|v| v["variables"] = serde_json::json!({})),
        ),
    ];
    for (name, key, edit) in cases {
        let p = write_problem(dir.path(), name, edit);
        let out = dir.path().join(format!("out-{name}"));
        let o = bin()
            .args(["optimize", "--quiet"])
            .arg(&p)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        assert_eq!(err.lines().count(), 1, "{name}: {err}");
        assert!(err.contains(&format!(": {key}: ")), "{name}: {err}");
        assert!(err.contains(p.to_str().unwrap()), "{name}: {err}");
        assert!(!out.exists(), "{name}: wrote output");
    }
    let o = bin()
        .args([
            "optimize",
            "problems/thesis-four-wheel.json",
            "--solver",
            "genetic",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn start_outside_bounds_is_clamped_and_said() {
    let dir = tempfile::tempdir().unwrap();
    let p = write_problem(dir.path(), "outside", |v| {
        v["design"]["b"] = serde_json::json!(0.5);
        v["solver"]["iterations"] = serde_json::json!(20);
    });
    let out = dir.path().join("out");
    let o = bin()
        .arg("optimize")
        .arg(&p)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("design.b = 0.5 lies outside its bounds"),
        "{}",
        stderr(&o)
    );
    let v = crate::schema::read_result(&out.join("result.json"));
    let notes = v["result"]["notes"].as_array().unwrap();
    assert!(
        notes
            .iter()
            .any(|n| n.as_str().unwrap().contains("clamped"))
    );
    assert!(v["design"]["b"].as_f64().unwrap() <= 0.1);
}

#[test]
fn impossible_constraints_exit_1_with_the_least_infeasible_design() {
    let dir = tempfile::tempdir().unwrap();
    let p = write_problem(dir.path(), "impossible", |v| {
        v["sizing"]["drive"]["motor"]["rated_torque"] = serde_json::json!(0.01);
        v["solver"]["iterations"] = serde_json::json!(30);
    });
    let out = dir.path().join("out");
    let o = bin()
        .args(["optimize", "--quiet"])
        .arg(&p)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("no feasible design"));
    let v = crate::schema::read_result(&out.join("result.json"));
    assert_eq!(v["result"]["feasible"], false);
    assert_eq!(v["result"]["evaluation"]["feasible"], false);
    // Least infeasible: the drive torque g is as small as the bounds allow
    // (smallest r = 0.01 m): g = 0.08*980*0.01/12*2/0.01 - 1.
    let g = v["result"]["evaluation"]["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "drive_torque")
        .unwrap()["value"]
        .as_f64()
        .unwrap();
    let speed_ok_r = 60.0 * 1.2 * 12.0 / (std::f64::consts::TAU * 3000.0);
    let g_min = 0.08 * 980.0 * speed_ok_r / 12.0 * 2.0 / 0.01 - 1.0;
    assert!(g > 0.0 && g <= g_min * (1.0 + 1e-6), "{g} vs {g_min}");
}

#[cfg(unix)]
#[test]
fn sigint_writes_the_best_design_so_far() {
    let dir = tempfile::tempdir().unwrap();
    let p = write_problem(dir.path(), "long", |v| {
        v["solver"]["iterations"] = serde_json::json!(100_000_000u64);
        v["solver"]["patience"] = serde_json::json!(0);
        v["solver"]["restarts"] = serde_json::json!(2);
    });
    let out = dir.path().join("out");
    let mut child = bin()
        .args(["optimize", "--quiet"])
        .arg(&p)
        .arg("--out")
        .arg(&out)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    assert!(
        child.try_wait().unwrap().is_none(),
        "job ended before the interrupt"
    );
    let st = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(st.success());
    let t0 = std::time::Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        assert!(t0.elapsed().as_secs() < 20, "job did not stop after SIGINT");
        std::thread::sleep(std::time::Duration::from_millis(50));
    };
    assert_eq!(status.code(), Some(1));
    let v = crate::schema::read_result(&out.join("result.json"));
    assert_eq!(v["result"]["interrupted"], true);
    assert!(v["result"]["evaluations"].as_u64().unwrap() > 1000);
    assert_eq!(v["result"]["feasible"], true);
    let names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        names
            .iter()
            .all(|n| !n.ends_with(".tmp") && !n.starts_with('.')),
        "{names:?}"
    );
    // A valid input to evaluate.
    let e = bin()
        .arg("evaluate")
        .arg(out.join("result.json"))
        .output()
        .unwrap();
    assert_eq!(e.status.code(), Some(0));
}

/// The swarm stops once settled (`solver.patience`, default 30): on shipped
/// problems whose starts all reach the same optimum it spends far fewer
/// evaluations than the full 150 iterations and lands on the same objective
/// (to 1e-10 relative) as with `patience: 0`, every start included.
#[test]
fn settled_swarms_stop_early_with_the_same_optimum() {
    for name in ["thesis-four-wheel", "table-4-1", "free-placement"] {
        let path = root().join(format!("problems/{name}.json"));
        let run = |patience: u64| {
            let mut pf = spec::read(&path).unwrap();
            pf.solver.as_mut().unwrap().patience = Some(patience);
            let job = Job::prepare(&pf, &path, &Overrides::default()).unwrap();
            optimize::run(&job, &JobMonitor::new())
        };
        let (full, settled) = (run(0), run(30));
        assert_eq!(
            full.starts.len(),
            settled.starts.len(),
            "{name}: every start runs"
        );
        assert!(
            (settled.evaluations as f64) < 0.8 * full.evaluations as f64,
            "{name}: {} evaluations settled vs {} in full",
            settled.evaluations,
            full.evaluations
        );
        let (a, b) = (
            full.best().assessment.objective,
            settled.best().assessment.objective,
        );
        assert!(
            (a - b).abs() <= 1e-10 * a,
            "{name}: objective {b} settled vs {a} in full"
        );
    }
}

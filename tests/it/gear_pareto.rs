//! SPEC 8-9 through the tool: `evaluate`'s acceleration block, the
//! capability constraints, the acceleration metrics, gear ratios as
//! variables and Pareto fronts.

use crate::common::*;

use std::path::{Path, PathBuf};

use isocaster::capability::{self, ModelSymmetry, SamplingPlan, tipping};
use isocaster::constraint::{CONSTRAINT_KINDS, ConstraintKind};
use isocaster::optimize::{self, Job, Overrides, problem::JobMonitor};
use isocaster::{evaluate, pareto, physical, spec};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

fn problem(name: &str) -> PathBuf {
    root().join(format!("problems/{name}.json"))
}

fn run_job(job: &Job) -> optimize::JobResult {
    let shared = JobMonitor::new();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    pool.install(|| optimize::run(job, &shared))
}

fn job_of(path: &Path, edit: impl FnOnce(&mut spec::DesignFile)) -> Job {
    let mut pf = spec::read(path).unwrap();
    edit(&mut pf);
    Job::prepare(&pf, path, &Overrides::default()).unwrap()
}

#[test]
fn constraint_kinds_follow_all() {
    assert_eq!(ConstraintKind::ALL.len(), CONSTRAINT_KINDS);
    for (i, k) in ConstraintKind::ALL.into_iter().enumerate() {
        assert_eq!(k.index(), i);
        assert_eq!(ConstraintKind::from_name(k.name()), Some(k));
    }
    for n in [
        "acceleration",
        "tip_over",
        "angular_acceleration",
        "kappa_max",
        "pareto_epsilon",
    ] {
        assert!(ConstraintKind::from_name(n).is_some(), "{n}");
    }
}

/// `evaluate`'s acceleration block equals an independent evaluation of SPEC 8
/// (the textbook `Lambda_aug`, no symmetry shortcut), and the constraints
/// follow `g = acceleration_min / value - 1`.
#[test]
fn evaluate_reports_capability_and_constraints() {
    let path = problem("gear-ratio");
    let d = spec::read(&path).unwrap().validate(&path).unwrap();
    let e = evaluate::evaluate_design(&d);
    let acc = e.acceleration.expect("both motors rated");
    let s = d.sizing.as_ref().unwrap();
    let tr = capability::Transmission::from_sizing(s).unwrap();
    let pm = d.model.physical().unwrap();
    let motors = d.motor_rotors();
    let plan = SamplingPlan::of(&d.objective);
    let mut ws = capability::CapabilityWorkspace::new(d.objective.samples);
    let v = capability::design::evaluate_with(
        &d.caster,
        &d.betas,
        &plan,
        &tr,
        ModelSymmetry::None,
        None,
        &mut ws,
        |phis| physical::lambda_aug(&d.caster, &pm.data, &motors, &d.betas, phis),
    );
    assert!(rel(acc.linear_min, v.linear_min.value) <= 1e-9);
    assert!(rel(acc.angular_min, v.angular_min.value) <= 1e-9);
    assert!(rel(acc.linear_along.unwrap(), v.linear_along.unwrap().value) <= 1e-9);
    let tip = tipping::Tipping {
        com: pm.data.com,
        com_height: pm.data.com_height.unwrap(),
        g: s.g,
    };
    let t = tipping::evaluate(&d.caster, &d.betas, &plan, &tip, &mut ws);
    assert!(rel(acc.tip_over.unwrap(), t.value) <= 1e-12);
    // The values are not trivial.
    assert!(
        acc.linear_min > 1.0 && acc.linear_min < 10.0,
        "{}",
        acc.linear_min
    );
    let g = |n: &str| e.constraints.iter().find(|c| c.name == n).unwrap().value;
    assert!(rel(g("acceleration"), 1.0 / acc.linear_min - 1.0) <= 1e-12);
    assert!(rel(g("tip_over"), 1.0 / acc.tip_over.unwrap() - 1.0) <= 1e-12);
    assert!(rel(g("kappa_max"), e.metrics.kappa_max / 1.5 - 1.0) <= 1e-12);
    // The objective is w_max max(1/a) + w_mean mean(1/a) over the samples.
    let inv: Vec<f64> = ws.linear_min().iter().map(|a| 1.0 / a).collect();
    let mx = inv.iter().cloned().fold(0.0, f64::max);
    let mean = inv.iter().sum::<f64>() / inv.len() as f64;
    assert!(rel(e.metrics.objective, 0.5 * mx + 0.5 * mean) <= 1e-9);
}

/// A thesis design without motor ratings has no acceleration block (its
/// committed results keep their shape); with `--json` the keys are SPEC's.
#[test]
fn acceleration_block_only_with_ratings() {
    let out = run(&["evaluate", "problems/thesis-design.json", "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v.get("acceleration").is_none());
    let out = run(&["evaluate", "problems/gear-ratio.json", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let a = v["acceleration"].as_object().unwrap();
    let mut keys: Vec<&str> = a.keys().map(String::as_str).collect();
    keys.sort_unstable();
    assert_eq!(
        keys,
        [
            "angular_min",
            "linear_along",
            "linear_max",
            "linear_min",
            "safe",
            "slip_ratio",
            "tip_over",
            "tip_ratio"
        ]
    );
}

/// The acceleration metrics need both motor ratings: exit 2 naming the key.
#[test]
fn acceleration_metric_needs_ratings() {
    let dir = std::env::temp_dir().join(format!("isocaster-gp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(problem("thesis-design")).unwrap()).unwrap();
    v["objective"]["metric"] = "linear_acceleration".into();
    let f = dir.join("bad.json");
    std::fs::write(&f, v.to_string()).unwrap();
    let out = run(&["evaluate", f.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("objective.metric"), "{err}");
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(problem("gear-ratio")).unwrap()).unwrap();
    v["variables"]["drive_ratio"] = serde_json::json!([0.5, 10]);
    std::fs::write(&f, v.to_string()).unwrap();
    let out = run(&["evaluate", f.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("variables.drive_ratio"));
}

/// `min_k linear_min` as a function of the drive ratio alone (the rest of
/// the gear-ratio design fixed): the independent reference of the test below.
fn linear_min_at(base: &isocaster::design::Design, g: f64) -> f64 {
    let mut d = base.clone();
    d.sizing.as_mut().unwrap().drive.stages = vec![g];
    let mut ws = evaluate::Scratch::new(d.objective.samples);
    evaluate::capability_of(&d, &mut ws)
        .unwrap()
        .value
        .linear_min
        .value
}

/// Inertia matching through the optimiser: with only the drive ratio free,
/// strong steering (the limit is along the wheels) and no speed or torque
/// limit, the optimiser's ratio maximises the worst-direction acceleration,
/// matching a golden-section search on `evaluate` to 1e-6, and it is an
/// interior optimum (reflected rotor inertia against the base's mass), not a
/// bound.
#[test]
fn drive_ratio_optimum_is_inertia_matched() {
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(problem("gear-ratio")).unwrap()).unwrap();
    v.as_object_mut().unwrap().remove("constraints");
    v["variables"] = serde_json::json!({ "drive_ratio": [1.0, 400.0] });
    v["sizing"]["drive"]["motor"]["max_speed_rpm"] = 1e9.into();
    v["sizing"]["steer"]["motor"]["rated_torque"] = 1000.0.into();
    v["objective"]["weights"] = serde_json::json!({ "max": 1.0, "mean": 0.0 });
    let dir = std::env::temp_dir().join(format!("isocaster-gm-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("matching.json");
    std::fs::write(&path, v.to_string()).unwrap();
    let job = job_of(&path, |_| {});
    let res = run_job(&job);
    let g_opt = res.best().x[0];
    let d = spec::read(&path).unwrap().validate(&path).unwrap();
    // Golden section on -linear_min(G).
    let (mut lo, mut hi) = (1.0f64, 400.0f64);
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..200 {
        let a = hi - phi * (hi - lo);
        let b = lo + phi * (hi - lo);
        if linear_min_at(&d, a) > linear_min_at(&d, b) {
            hi = b;
        } else {
            lo = a;
        }
    }
    let g_ref = 0.5 * (lo + hi);
    // SPEC 9's closed form with the base's mass per wheel along the rolling
    // direction (chassis, forks and wheels, the drive rotor excluded).
    let e = evaluate::evaluate_design(&d);
    let n = d.wheel_count() as f64;
    let total: f64 = e
        .physical
        .as_ref()
        .unwrap()
        .bodies
        .iter()
        .filter(|b| !b.body.contains("rotor"))
        .map(|b| {
            if b.per_caster {
                n * b.mass_along
            } else {
                b.mass_along
            }
        })
        .sum();
    let m = total / n;
    let j = 1.2e-4;
    let g_star = capability::matching::matched_ratio(m, j, d.caster.r);
    let a_star = capability::matching::matched_acceleration(m, j, 1.0);
    assert!(rel(g_opt, g_star) <= 1e-6, "optimiser {g_opt}, G* {g_star}");
    assert!(rel(linear_min_at(&d, g_opt), a_star) <= 1e-6, "a* {a_star}");
    assert!(
        g_ref > 5.0 && g_ref < 300.0,
        "interior optimum, got {g_ref}"
    );
    assert!(
        rel(g_opt, g_ref) <= 1e-6,
        "optimiser {g_opt}, reference {g_ref}"
    );
    let a_opt = 1.0 / res.best().assessment.objective;
    assert!(rel(a_opt, linear_min_at(&d, g_ref)) <= 1e-9);
    // The result writes the ratio back as one stage.
    let dd = job.design_at(&res.best().x);
    assert_eq!(dd.sizing.unwrap().drive.stages, vec![g_opt]);
}

/// The front of the shipped problem: its ends equal `optimize` of the two
/// single objectives with the same seed (1e-9), its points are mutually
/// non-dominated and feasible under `evaluate`, and each interior point's
/// `B` lies on its epsilon (or below).
#[test]
fn pareto_front_ends_and_points() {
    let path = problem("pareto-isotropy-torque");
    let base = job_of(&path, |_| {});
    let (a, b) = pareto::parse_objectives("translational,motor_torque").unwrap();
    let solve = |j: &Job, from: &[isocaster::optimize::solvers::WarmStart]| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap();
        Some(pool.install(|| pareto::solve(j, &JobMonitor::new(), from)))
    };
    let front = pareto::trace(&base, a, b, 6, pareto::Solving::Warm, solve, |_| {});
    assert!(!front.interrupted);
    assert_eq!(front.points.len(), 6);
    // Each warm-started interior point is its independent full job's
    // optimum (1e-9), and says how it was solved.
    for p in &front.points[1..5] {
        let independent = run_job(&p.job);
        assert!(
            rel(p.a, independent.best().assessment.objective) <= 1e-9,
            "warm {} against independent {}",
            p.a,
            independent.best().assessment.objective
        );
        assert_eq!(p.result.planned_starts, 1);
        assert!(p.job.notes.iter().any(|n| n.contains("solved locally")));
    }
    // End A: `optimize` of the file itself (its metric is translational).
    let ra = run_job(&base);
    assert!(rel(front.points[0].a, ra.best().assessment.objective) <= 1e-9);
    // End B: the motor-torque optimum.
    let jb = pareto::job_for(&base, b, None);
    let rb = run_job(&jb);
    assert!(rel(front.points[5].b, rb.best().assessment.objective) <= 1e-9);
    let kept: Vec<&pareto::Point> = front.kept().map(|(_, p)| p).collect();
    assert!(kept.len() >= 5, "{} kept", kept.len());
    for (i, p) in kept.iter().enumerate() {
        for (j, q) in kept.iter().enumerate() {
            if i != j {
                assert!(!pareto::dominates((q.a, q.b), (p.a, p.b)));
            }
        }
        let d = p.job.design_at(&p.x);
        let e = evaluate::evaluate_design(&d);
        assert!(e.feasible, "point {i}: {:?}", e.tightest_constraint);
        if let Some(eps) = p.epsilon {
            assert!(p.b <= eps * (1.0 + 1e-7), "B {} above epsilon {eps}", p.b);
        }
    }
    // The front is a real trade-off: A rises as B falls.
    assert!(front.points[5].b < 0.5 * front.points[0].b);
    assert!(front.points[5].a > front.points[0].a);
    // The point files validate as result files and re-evaluate.
    let csv = isocaster::report::pareto::csv(&front);
    assert_eq!(csv.lines().count(), 7);
    assert!(csv.starts_with("point,translational,motor_torque,b,steer_ratio,feasible"));
}

/// The command writes the files every other command accepts.
#[test]
fn pareto_command_writes_point_files() {
    let dir = std::env::temp_dir().join(format!("isocaster-pareto-{}", std::process::id()));
    let out = run(&[
        "pareto",
        "problems/pareto-isotropy-torque.json",
        "--objectives",
        "translational,motor_torque",
        "--points",
        "4",
        "--quiet",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for f in [
        "pareto.csv",
        "pareto.svg",
        "point-000.json",
        "point-003.json",
    ] {
        assert!(dir.join(f).exists(), "{f}");
    }
    let p = dir.join("point-001.json");
    for cmd in [vec!["evaluate"], vec!["motors"], vec!["compare"]] {
        let mut args = cmd.clone();
        args.push(p.to_str().unwrap());
        let o = run(&args);
        assert!(
            o.status.success(),
            "{cmd:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    let o = run(&[
        "pareto",
        "problems/pareto-isotropy-torque.json",
        "--objectives",
        "translational,bogus",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--objectives"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// The point files in `dir`, sorted.
fn point_files(dir: &std::path::Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("point-"))
        .collect();
    v.sort();
    v
}

/// Issue 18 item 6: a second `pareto` into the same directory (8 points,
/// then 3) leaves no point file of the first: the directory holds the
/// files its `--json` lists, named with three digits (the names sort up to
/// the 1000-point limit). Point files of an older version (two digits) go
/// too; other files stay.
#[test]
fn pareto_removes_the_point_files_of_an_earlier_run() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("front");
    let front = |n: &str| {
        let o = run(&[
            "pareto",
            "problems/pareto-isotropy-torque.json",
            "--objectives",
            "translational,motor_torque",
            "--points",
            n,
            "--quiet",
            "--json",
            "--out",
            dir.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let mut listed: Vec<String> = v["points"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|p| p["file"].as_str().map(str::to_string))
            .collect();
        listed.sort();
        listed
    };
    let first = front("8");
    assert!(first.len() >= 6, "{first:?}");
    assert_eq!(point_files(&dir), first);
    assert!(first.contains(&"point-007.json".to_string()) || first.len() < 8);
    std::fs::write(dir.join("point-05.json"), "{}").unwrap();
    std::fs::write(dir.join("point-notes.json"), "{}").unwrap();
    std::fs::write(dir.join("mine.txt"), "keep").unwrap();
    let second = front("3");
    assert!(!second.is_empty() && second.len() <= 3, "{second:?}");
    let mut expect = second.clone();
    expect.push("point-notes.json".to_string());
    expect.sort();
    assert_eq!(point_files(&dir), expect);
    assert!(dir.join("mine.txt").exists());
    let csv = std::fs::read_to_string(dir.join("pareto.csv")).unwrap();
    assert_eq!(csv.lines().count(), 4, "{csv}");
    for f in &second {
        let v = crate::schema::read_result(&dir.join(f));
        let stem = f.trim_end_matches(".json");
        assert_eq!(v["name"], format!("pareto-isotropy-torque-{stem}"));
    }
}

/// `--points` is at most 1000: more is a usage error (exit 2) that names
/// the flag and the limit, before any work; `--help` says the limit.
#[test]
fn pareto_points_are_limited() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("front");
    for n in ["1001", "1000000000", "1"] {
        let o = run(&[
            "pareto",
            "problems/pareto-isotropy-torque.json",
            "--objectives",
            "translational,motor_torque",
            "--points",
            n,
            "--out",
            out.to_str().unwrap(),
        ]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{n}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.contains("--points") && err.contains("2..=1000"),
            "{err}"
        );
        assert!(!out.exists(), "{n}: nothing written");
    }
    let help = stdout(&run(&["pareto", "--help"]));
    assert!(
        help.contains("Number of points, the two ends included (2 to 1000)"),
        "{help}"
    );
}

/// The repair pass of a warm front: a point whose local solve ends above
/// its tighter neighbour (here forced: point 2's first solve is a one-particle,
/// one-iteration job without a polish) is polished again from that
/// neighbour's design, and lands on its independent optimum (1e-9).
#[test]
fn a_warm_point_above_its_tighter_neighbour_is_repaired() {
    use std::sync::atomic::{AtomicBool, Ordering};
    let path = problem("pareto-isotropy-torque");
    let base = job_of(&path, |_| {});
    let (a, b) = pareto::parse_objectives("translational,motor_torque").unwrap();
    let sabotaged = AtomicBool::new(false);
    let solve = |j: &Job, from: &[optimize::solvers::WarmStart]| {
        let from_point_1 = j
            .notes
            .iter()
            .any(|n| n.contains("design of point-001 (epsilon"));
        if from_point_1 && !sabotaged.swap(true, Ordering::SeqCst) {
            let mut poor = j.clone();
            poor.settings.restarts = 1;
            poor.settings.iterations = 1;
            poor.settings.population = 2;
            poor.settings.polish = false;
            return Some(optimize::run(&poor, &JobMonitor::new()));
        }
        Some(pareto::solve(j, &JobMonitor::new(), from))
    };
    let front = pareto::trace(&base, a, b, 6, pareto::Solving::Warm, solve, |_| {});
    assert!(
        sabotaged.load(Ordering::SeqCst),
        "point 2 was solved from point 1"
    );
    let p = &front.points[2];
    assert!(
        p.job.notes.iter().any(|n| n.contains("tighter neighbour")),
        "{:?}",
        p.job.notes
    );
    let independent = run_job(&p.job);
    assert!(
        rel(p.a, independent.best().assessment.objective) <= 1e-9,
        "repaired {} against independent {}",
        p.a,
        independent.best().assessment.objective
    );
    for w in front.points[1..5].windows(2) {
        assert!(
            w[0].a <= w[1].a * (1.0 + 1e-12),
            "A falls as epsilon tightens"
        );
    }
}

/// A front is deterministic for a seed and independent of the thread count.
#[test]
fn pareto_front_is_thread_count_independent() {
    let path = problem("pareto-isotropy-torque");
    let base = job_of(&path, |_| {});
    let (a, b) = pareto::parse_objectives("translational,motor_torque").unwrap();
    let trace_with = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pareto::trace(
            &base,
            a,
            b,
            4,
            pareto::Solving::Warm,
            |j: &Job, from: &[isocaster::optimize::solvers::WarmStart]| {
                Some(pool.install(|| pareto::solve(j, &JobMonitor::new(), from)))
            },
            |_| {},
        )
    };
    let (f1, f2) = (trace_with(1), trace_with(2));
    assert_eq!(f1.points.len(), f2.points.len());
    for (p, q) in f1.points.iter().zip(&f2.points) {
        assert_eq!(p.x, q.x);
        assert_eq!((p.a, p.b), (q.a, q.b));
    }
}

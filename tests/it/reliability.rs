//! Issue 8: signals, hostile input, resource limits, numbers at the edge of
//! the model's domain and output safety. Most tests run the real binary.

use crate::common::*;

use isocaster::model::CasterParams;
use isocaster::objective::{self, Metric, ObjectiveConfig, Steering, Workspace};

/// kappa_k of the thesis design with offset `b`, 4 polar wheels, heading
/// steering, `samples` samples.
fn kappas(b: f64, samples: usize, metric: Metric) -> Vec<f64> {
    let p = CasterParams {
        b,
        ..CasterParams::thesis()
    };
    let betas = isocaster::model::polar_angles(4);
    let cfg = ObjectiveConfig {
        metric,
        steering: Steering::Heading,
        samples,
        ..ObjectiveConfig::default()
    };
    let mut ws = Workspace::new(samples);
    objective::evaluate(&p, &betas, &cfg, &mut ws);
    ws.kappas().to_vec()
}

/// Reference values from `tests/data/kappa_reference.py` (mpmath, 60
/// digits, straight from SPEC 2's `sum_i (J_v A^-1 J_v^T)^-1`): the thesis
/// design with `b` replaced, at heading angles 0, 10, 20, 30, 40 deg.
/// (The literals keep 20 of the reference's digits; `f64` reads 17.)
#[allow(clippy::excessive_precision)]
const REFERENCE: [(f64, [f64; 5]); 2] = [
    (
        1e-6,
        [
            66_831_684.462_859_450_994,
            13.638_121_186_869_909_163,
            3.825_792_167_696_620_251,
            1.969_546_772_183_215_508_2,
            1.291_261_509_402_491_087_5,
        ],
    ),
    (
        1e-8,
        [
            668_316_834_429.556_209_61,
            13.638_123_678_993_412_107,
            3.825_792_312_087_685_683_7,
            1.969_546_795_862_210_457,
            1.291_261_513_509_314_248_6,
        ],
    ),
];

/// At a tiny caster offset the Schur complement of the near-singular 3x3
/// `Lambda` used to cancel most digits (kappa(10 deg) = 14.408 at b = 1e-8,
/// true 13.638); every sample is now right to 1e-9 relative.
#[test]
fn kappa_at_tiny_offsets_matches_the_high_precision_reference() {
    for (b, want) in REFERENCE {
        let k = kappas(b, 36, Metric::TRANSLATIONAL);
        for (i, w) in want.iter().enumerate() {
            let got = k[i];
            assert!(
                ((got - w) / w).abs() < 1e-9,
                "b = {b}, {} deg: {got} vs {w}",
                10 * i
            );
        }
    }
}

/// The fast path and the double-double path agree to 1e-9 relative on
/// every sample of random designs across the whole domain (lengths 1e-6 to
/// 100 m, masses 1e-6 to 1e6 kg, length ratios up to 1e6, mass ratios up
/// to 1e9), for both metrics and
/// both steering modes, on and off the sample grid: where the fast path's
/// error bound does not vouch for a sample, `evaluate` recomputes it.
#[test]
fn fast_path_agrees_with_double_double_across_the_domain() {
    let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
    let mut rnd = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut cases = 0;
    let mut worst = 0.0_f64;
    while cases < 1000 {
        // Log-uniform within a window of `dec` decades placed in the range.
        let window = |lo: f64, hi: f64, r: &mut dyn FnMut() -> f64, dec: f64| {
            let base = lo.log10() + r() * (hi.log10() - lo.log10() - dec).max(0.0);
            move |r: &mut dyn FnMut() -> f64| 10f64.powf(base + dec * r())
        };
        let len = window(1e-6, 100.0, &mut rnd, 6.0);
        let mass = window(1e-6, 1e6, &mut rnd, 9.0);
        let p = CasterParams {
            b: len(&mut rnd),
            r: len(&mut rnd),
            h: len(&mut rnd),
            t: len(&mut rnd),
            w: len(&mut rnd),
            m1: mass(&mut rnd),
            m2: mass(&mut rnd),
            m3: mass(&mut rnd),
        };
        if p.check().is_err() {
            continue;
        }
        cases += 1;
        let n = 3 + cases % 4;
        let mut betas = isocaster::model::polar_angles(n);
        if cases % 3 == 0 {
            betas[1] += 0.1234; // off the grid
        }
        let cfg = ObjectiveConfig {
            metric: if cases % 2 == 0 {
                Metric::TRANSLATIONAL
            } else {
                Metric::FULL
            },
            steering: if cases % 5 == 0 {
                Steering::Common
            } else {
                Steering::Heading
            },
            samples: 48,
            ..ObjectiveConfig::default()
        };
        let mut ws = Workspace::new(48);
        objective::evaluate(&p, &betas, &cfg, &mut ws);
        let fast = ws.kappas().to_vec();
        objective::evaluate_exact(&p, &betas, &cfg, &mut ws);
        for (q, (a, e)) in fast.iter().zip(ws.kappas()).enumerate() {
            if e.is_finite() && *e < 1e12 {
                let rel = (a / e - 1.0).abs();
                worst = worst.max(rel);
                assert!(rel < 1e-9, "{p:?} {cfg:?} sample {q}: {a} vs {e}");
            }
        }
    }
    eprintln!("fast vs double-double: worst relative difference {worst:.1e}");
}

/// The physical model's fast path and its double-double path agree to 1e-9
/// relative on every sample, under both metrics and steering patterns, for
/// bases scaled from a desk robot to a large vehicle (lengths x 1e-2 to x 5,
/// masses x 1e-3 to x 1e2) with rotors from light to 1e8 times heavier
/// (a heavy rotor through a small offset is where the fast path's terms
/// cancel): the error bound sends every sample it cannot vouch for to
/// double-double.
#[test]
fn physical_fast_path_agrees_with_double_double_across_scales() {
    use crate::physical::{Rng, random_caster, random_motors, random_physical, scaled_physical};
    use isocaster::objective::InertiaModel;
    let mut rng = Rng(0x0dd_ba11);
    let (mut worst, mut refined, mut samples) = (0.0_f64, 0, 0);
    for case in 0..120 {
        let ls = 10f64.powf(rng.uniform(-2.0, 0.7));
        let ms = 10f64.powf(rng.uniform(-3.0, 2.0));
        let heavy = 10f64.powf(rng.uniform(0.0, 8.0));
        let mut p = random_caster(&mut rng);
        (p.b, p.r, p.h, p.t, p.w) = (p.b * ls, p.r * ls, p.h * ls, p.t * ls, p.w * ls);
        (p.m1, p.m2) = (p.m1 * ms, p.m2 * ms);
        let mut spec = scaled_physical(&random_physical(&mut rng).0, ms, ls);
        for r in &mut spec.rotors {
            r.inertia = (r.inertia * heavy).min(9e5);
        }
        if case % 2 == 0 {
            // One heavy rotor geared to the steering alone: the base gets
            // heavy across the wheels and nearly singular.
            spec.rotors.truncate(1);
            (
                spec.rotors[0].steer,
                spec.rotors[0].wheel,
                spec.rotors[0].chassis,
            ) = (3e3, 0.0, 0.0);
        }
        let physical = spec.validate().expect("valid");
        let mut motors = random_motors(&mut rng);
        motors.drive_inertia *= ms * ls * ls;
        motors.steer_inertia *= ms * ls * ls;
        let model = InertiaModel::Physical { physical, motors };
        let n = 3 + case % 4;
        let mut betas = isocaster::model::polar_angles(n);
        if case % 3 == 0 {
            betas[1] += 0.1234; // off the grid
        }
        for metric in [Metric::TRANSLATIONAL, Metric::FULL] {
            for steering in [Steering::Heading, Steering::Common] {
                let cfg = ObjectiveConfig {
                    metric,
                    steering,
                    samples: 36,
                    ..ObjectiveConfig::default()
                };
                let mut ws = Workspace::new(36);
                objective::evaluate_model(&p, &betas, &cfg, &model, &mut ws);
                (refined, samples) = (refined + ws.refined(), samples + 36);
                let flagged = (0..36).filter(|&q| ws.refined_at(q)).count();
                assert_eq!(flagged, ws.refined(), "case {case}: refined_at");
                let fast = ws.kappas().to_vec();
                objective::evaluate_exact_model(&p, &betas, &cfg, &model, &mut ws);
                for (q, (a, e)) in fast.iter().zip(ws.kappas()).enumerate() {
                    if e.is_finite() && *e < 1e12 {
                        let rel = (a / e - 1.0).abs();
                        worst = worst.max(rel);
                        assert!(
                            rel < 1e-9,
                            "case {case} {metric:?} {steering:?} sample {q}: {a} vs {e}"
                        );
                    }
                }
            }
        }
    }
    eprintln!(
        "physical fast vs double-double: worst relative difference {worst:.1e}, \
         {refined} of {samples} samples refined"
    );
    // The heavy rotors do leave the fast path (a quarter of the samples
    // here), the others stay on it.
    assert!(
        refined > 0 && 2 * refined < samples,
        "{refined} of {samples}"
    );
}

// --- the binary -----------------------------------------------------------

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

fn read_json(p: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

/// `problems/thesis-four-wheel.json` edited by `edit`, written into `dir`.
fn problem(dir: &Path, name: &str, edit: impl FnOnce(&mut serde_json::Value)) -> PathBuf {
    let mut v = read_json(&root().join("problems/thesis-four-wheel.json"));
    edit(&mut v);
    let p = dir.join(format!("{name}.json"));
    std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    p
}

/// Waits until `path` exists or `child` has ended (no time limit: the lock
/// file appears once the job has installed its signal handler and claimed
/// its output directory).
fn wait_for(child: &mut Child, path: &Path) {
    while !path.exists() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the job ended before {} appeared",
            path.display()
        );
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
}

fn signal(child: &Child, sig: &str) {
    let st = Command::new("kill")
        .args([&format!("-{sig}"), &child.id().to_string()])
        .status()
        .unwrap();
    assert!(st.success());
}

fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// SIGINT, SIGTERM and SIGHUP, each sent as soon as the job has started
/// and after its starts are under way, with more starts than threads (3
/// starts on 1 thread, so starts 1 and 2 have not begun): the job stops,
/// writes the best of the starts that ran (or the evaluated initial point),
/// marked interrupted, exits 1 and leaves no temporary or lock file.
#[test]
fn signals_stop_optimize_with_the_best_so_far() {
    let dir = tempfile::tempdir().unwrap();
    let p = problem(dir.path(), "long", |v| {
        v["solver"]["iterations"] = serde_json::json!(100_000_000u64);
        v["solver"]["patience"] = serde_json::json!(0);
        v["solver"]["restarts"] = serde_json::json!(3);
    });
    for (i, sig) in ["INT", "TERM", "HUP", "INT", "TERM", "HUP"]
        .iter()
        .enumerate()
    {
        let out = dir.path().join(format!("out{i}"));
        let mut child = bin()
            .args(["optimize", "--quiet", "--threads", "1"])
            .arg(&p)
            .arg("--out")
            .arg(&out)
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        wait_for(&mut child, &out.join(".isocaster.lock"));
        if i >= 3 {
            // Later: once start 0 has made progress.
            std::thread::sleep(std::time::Duration::from_millis(300));
        }
        signal(&child, sig);
        let o = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "SIG{sig}: {err}");
        assert!(err.contains("interrupted"), "SIG{sig}: {err}");
        assert!(!err.contains("internal error"), "SIG{sig}: {err}");
        assert_eq!(err.lines().count(), 1, "SIG{sig}: {err}");
        let v = crate::schema::read_result(&out.join("result.json"));
        assert_eq!(v["result"]["interrupted"], true, "SIG{sig}");
        let starts = v["result"]["starts"].as_array().unwrap();
        assert!(
            (1..3).contains(&starts.len()),
            "SIG{sig}: with 1 thread, start 2 never began: {starts:?}"
        );
        assert!(v["result"]["notes"].to_string().contains("of 3 starts ran"));
        let names = listing(&out);
        assert!(
            names
                .iter()
                .all(|n| !n.ends_with(".tmp") && !n.starts_with('.')),
            "SIG{sig}: {names:?}"
        );
        let e = bin()
            .arg("evaluate")
            .arg(out.join("result.json"))
            .output()
            .unwrap();
        assert_eq!(e.status.code(), Some(0), "SIG{sig}: {}", stderr(&e));
    }
}

/// `sweep` stops on a signal, writes nothing (a partial grid is not a
/// sweep) and exits 1.
#[test]
fn signals_stop_sweep_and_discard_the_partial_grid() {
    let dir = tempfile::tempdir().unwrap();
    let p = problem(dir.path(), "slow", |v| {
        v["objective"]["samples"] = serde_json::json!(3600);
    });
    for sig in ["INT", "TERM", "HUP"] {
        let out = dir.path().join(format!("sweep-{sig}"));
        let mut child = bin()
            .args([
                "sweep",
                "--quiet",
                "--threads",
                "1",
                "--x",
                "b:0.01:0.1:200",
            ])
            .args(["--y", "r:0.02:0.1:200"])
            .arg(&p)
            .arg("--out")
            .arg(&out)
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        wait_for(&mut child, &out.join(".isocaster.lock"));
        signal(&child, sig);
        let o = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "SIG{sig}: {err}");
        assert!(
            err.contains("interrupted") && err.contains("nothing was written"),
            "{err}"
        );
        assert_eq!(listing(&out), Vec::<String>::new(), "SIG{sig}");
    }
}

/// `simulate` likewise.
#[test]
fn signals_stop_simulate_and_discard_the_partial_run() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sim");
    let mut child = bin()
        .args([
            "simulate",
            "problems/thesis-design.json",
            "--twist",
            "0.5,0,1",
        ])
        .args(["--time", "1000", "--steps", "250000"])
        .arg("--out")
        .arg(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    wait_for(&mut child, &out.join(".isocaster.lock"));
    signal(&child, "TERM");
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("interrupted") && err.contains("nothing was written"),
        "{err}"
    );
    assert_eq!(listing(&out), Vec::<String>::new());
}

fn expect_bad(o: &std::process::Output, key: &str, words: &[&str]) {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains(key), "`{key}` not named: {err}");
    for w in words {
        assert!(err.contains(w), "`{w}` missing: {err}");
    }
    assert!(!err.contains("struct ") && !err.contains("usize"), "{err}");
}

/// Every size a file or flag controls has an upper bound, checked before
/// anything is allocated (exit 2 naming the key and the limit).
#[test]
fn every_user_controlled_size_is_bounded() {
    let dir = tempfile::tempdir().unwrap();
    let cases: Vec<(&str, serde_json::Value, &str, &str)> = vec![
        (
            "population",
            serde_json::json!(4_000_000_000u64),
            "solver.population",
            "at most 10000",
        ),
        (
            "restarts",
            serde_json::json!(u64::MAX),
            "solver.restarts",
            "at most 1000",
        ),
        (
            "restarts",
            serde_json::json!(1e12),
            "solver.restarts",
            "integer",
        ),
        (
            "iterations",
            serde_json::json!(u64::MAX),
            "solver.iterations",
            "at most 1000000000",
        ),
    ];
    for (key, value, name, words) in cases {
        let p = problem(dir.path(), key, |v| v["solver"][key] = value.clone());
        let out = dir.path().join(format!("never-{key}"));
        let o = bin()
            .arg("optimize")
            .arg(&p)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        expect_bad(&o, name, &[words]);
        assert!(!out.exists(), "{key}: wrote output");
    }
    // A sweep grid beyond 40000 points, simulate beyond 1e6 wheel samples.
    let o = run(&[
        "sweep",
        "problems/thesis-design.json",
        "--x",
        "b:0.01:0.1:1000",
        "--y",
        "r:0.02:0.1:1000",
    ]);
    expect_bad(&o, "--y", &["1000000 points", "at most 40000"]);
    let p = problem(dir.path(), "many", |v| {
        v["wheels"]["count"] = serde_json::json!(64)
    });
    let o = bin()
        .args([
            "simulate", "--twist", "0.1,0,0", "--time", "1", "--steps", "1000000",
        ])
        .arg(&p)
        .output()
        .unwrap();
    expect_bad(&o, "--steps", &["at most 15625 steps for 64 wheels"]);
    let o = run(&[
        "optimize",
        "problems/thesis-four-wheel.json",
        "--threads",
        "100000",
    ]);
    expect_bad(&o, "--threads", &["100000 is not in 1..=1024"]);
    let o = run(&[
        "sweep",
        "problems/thesis-design.json",
        "--x",
        "b:0.01:0.1:3",
        "--threads",
        "100000",
    ]);
    expect_bad(&o, "--threads", &["100000 is not in 1..=1024"]);
    // An input file over 16 MiB is refused before it is parsed.
    let big = dir.path().join("big.json");
    let mut text = String::from("{\"name\": \"big\", \"x\": \"");
    text.push_str(&"a".repeat(17 << 20));
    text.push_str("\"}");
    std::fs::write(&big, text).unwrap();
    let o = bin().arg("evaluate").arg(&big).output().unwrap();
    expect_bad(&o, "big.json", &["too large", "16 MiB"]);
}

/// Arrays for objects are refused everywhere, in words a user reads; a
/// UTF-8 byte order mark is accepted.
#[test]
fn structs_are_objects_with_named_keys_and_a_bom_is_fine() {
    let dir = tempfile::tempdir().unwrap();
    let p = problem(dir.path(), "arr", |v| {
        v["variables"] = serde_json::json!([[0.01, 0.1]]);
    });
    let o = bin().arg("optimize").arg(&p).output().unwrap();
    expect_bad(&o, "variables", &["expected an object"]);
    let p = problem(dir.path(), "arr2", |v| {
        v["solver"] = serde_json::json!(["nelder-mead", 3]);
    });
    let o = bin().arg("optimize").arg(&p).output().unwrap();
    expect_bad(&o, "solver", &["expected an object"]);
    let text = std::fs::read_to_string(root().join("problems/thesis-design.json")).unwrap();
    let bom = dir.path().join("bom.json");
    std::fs::write(&bom, format!("\u{feff}{text}")).unwrap();
    let o = bin().arg("evaluate").arg(&bom).output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

/// Bounds that reach outside the model's domain are refused (`b` in
/// [1e-10, 1e-9] used to optimise to a null objective, "feasible yes").
#[test]
fn optimize_bounds_outside_the_domain_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let p = problem(dir.path(), "tiny", |v| {
        v["variables"]["b"] = serde_json::json!([1e-10, 1e-9]);
    });
    let o = bin().arg("optimize").arg(&p).output().unwrap();
    expect_bad(&o, "variables.b", &["1e-10 m", "domain"]);
}

/// A design whose objective or constraints are not finite numbers is never
/// feasible, neither to `evaluate` nor to the optimiser's assessment.
#[test]
fn a_non_finite_objective_is_never_feasible() {
    use isocaster::optimize::{Job, Overrides, problem::assess_design};
    let pf = isocaster::spec::read(&root().join("problems/motor-limits.json")).unwrap();
    let job = Job::prepare(&pf, Path::new("motor-limits.json"), &Overrides::default()).unwrap();
    let mut ws = isocaster::evaluate::Scratch::new(job.design.objective.samples);
    let good = assess_design(&job, &job.design.caster, &job.design.betas, &mut ws);
    assert!(
        good.objective.is_finite() && good.violation < 1.0,
        "{good:?}"
    );
    for b in [f64::NAN, 1e-12, 0.0] {
        let caster = CasterParams {
            b,
            ..job.design.caster
        };
        let a = assess_design(&job, &caster, &job.design.betas, &mut ws);
        assert!(!a.feasible(), "b = {b}: {a:?}");
        if b == 0.0 || b.is_nan() {
            // No finite objective: violated by INFEASIBLE at least.
            assert!(
                a.violation >= isocaster::optimize::problem::INFEASIBLE,
                "b = {b}: {a:?}"
            );
        }
        let mut d = job.design.clone();
        d.caster = caster;
        assert!(
            !isocaster::evaluate::evaluate_design(&d).feasible,
            "b = {b}"
        );
    }
}

/// Output never replaces what is not a regular file: `motors --out DIR`
/// writes `DIR/motors.md` through a FIFO, writes the target of a symbolic
/// link (the link stays), and refuses a dangling link or a directory in its
/// place; the atomic writer leaves a device a device.
#[test]
fn output_never_replaces_what_is_not_a_regular_file() {
    use std::os::unix::fs::FileTypeExt;
    let design = "problems/thesis-four-wheel.json";
    let sheet = stdout(&run(&["motors", design]));
    let motors = |dir: &Path| {
        bin()
            .args(["motors", design, "--quiet", "--out"])
            .arg(dir)
            .output()
            .unwrap()
    };
    // A FIFO, read by a thread.
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("motors.md");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read_to_string(fifo).unwrap())
    };
    let o = motors(dir.path());
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(reader.join().unwrap(), sheet);
    assert!(
        std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo()
    );
    // /dev/null stays a device under the atomic writer.
    isocaster::io::write_atomic(Path::new("/dev/null"), b"sheet").unwrap();
    assert!(
        std::fs::metadata("/dev/null")
            .unwrap()
            .file_type()
            .is_char_device()
    );
    // A symbolic link: the target gets the sheet, the link stays a link.
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("target.md");
    std::fs::write(&target, "old").unwrap();
    let link = dir.path().join("motors.md");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let o = motors(dir.path());
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(std::fs::read_to_string(&target).unwrap(), sheet);
    // A dangling link and a directory in the sheet's place are refused.
    let dir = tempfile::tempdir().unwrap();
    std::os::unix::fs::symlink(dir.path().join("nowhere/x"), dir.path().join("motors.md")).unwrap();
    let o = motors(dir.path());
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("does not exist"), "{}", stderr(&o));
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("motors.md")).unwrap();
    let o = motors(dir.path());
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("is a directory"), "{}", stderr(&o));
    assert!(dir.path().join("motors.md").is_dir());
}

/// Output directories: a stem such as `..` cannot escape `results/`; a bad
/// directory is refused before the job runs (exit 2); a directory in use by
/// another job is refused; stale outputs of an earlier run are removed.
#[test]
fn output_directories_are_checked_owned_and_cleaned() {
    let dir = tempfile::tempdir().unwrap();
    // `...json` without a name: its stem `..` is not a plain name.
    let mut v = read_json(&root().join("problems/thesis-four-wheel.json"));
    v.as_object_mut().unwrap().remove("name");
    let dots = dir.path().join("...json");
    std::fs::write(&dots, v.to_string()).unwrap();
    for cmd in [vec!["optimize"], vec!["sweep", "--x", "b:0.01:0.1:3"]] {
        let o = bin()
            .args(&cmd)
            .arg(&dots)
            .current_dir(dir.path())
            .output()
            .unwrap();
        expect_bad(&o, "name", &["stem", "give a `name`"]);
    }
    assert_eq!(listing(dir.path()), vec!["...json".to_string()]);
    // A 300-byte name and a file in the way: exit 2 before any work.
    let p = problem(dir.path(), "quick", |v| {
        v["solver"]["iterations"] = serde_json::json!(2);
        v["solver"]["restarts"] = serde_json::json!(1);
        v["solver"]["polish"] = serde_json::json!(false);
    });
    let long = dir.path().join("x".repeat(300));
    let o = bin()
        .arg("optimize")
        .arg(&p)
        .arg("--out")
        .arg(&long)
        .output()
        .unwrap();
    expect_bad(&o, "--out", &["300 bytes", "at most 255"]);
    let file = dir.path().join("a-file");
    std::fs::write(&file, "x").unwrap();
    let o = bin()
        .arg("optimize")
        .arg(&p)
        .arg("--out")
        .arg(&file)
        .output()
        .unwrap();
    expect_bad(&o, "--out", &["not a directory"]);
    // Held by a running job (this test process stands in for it).
    let busy = dir.path().join("busy");
    std::fs::create_dir(&busy).unwrap();
    std::fs::write(
        busy.join(".isocaster.lock"),
        format!("{}\n", std::process::id()),
    )
    .unwrap();
    let o = bin()
        .arg("optimize")
        .arg(&p)
        .arg("--out")
        .arg(&busy)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("another isocaster job"),
        "{}",
        stderr(&o)
    );
    assert_eq!(listing(&busy), vec![".isocaster.lock".to_string()]);
    // A lock left by a job that died is taken over; an earlier run's
    // motors.md goes when this run has no sizing; other files stay.
    std::fs::write(busy.join(".isocaster.lock"), "4294967\n").unwrap();
    std::fs::write(busy.join("motors.md"), "stale").unwrap();
    std::fs::write(busy.join("motors.csv"), "stale").unwrap();
    std::fs::write(busy.join("notes.txt"), "mine").unwrap();
    let p = problem(dir.path(), "unsized", |v| {
        v.as_object_mut().unwrap().remove("sizing");
        v["solver"]["iterations"] = serde_json::json!(2);
        v["solver"]["restarts"] = serde_json::json!(1);
        v["solver"]["polish"] = serde_json::json!(false);
    });
    let o = bin()
        .arg("optimize")
        .arg(&p)
        .args(["--quiet", "--out"])
        .arg(&busy)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let names = listing(&busy);
    assert!(!names.contains(&"motors.md".to_string()), "{names:?}");
    assert!(!names.contains(&"motors.csv".to_string()), "{names:?}");
    assert!(names.contains(&"notes.txt".to_string()) && names.contains(&"result.json".to_string()));
    assert!(!names.contains(&".isocaster.lock".to_string()), "{names:?}");
}

/// Too few RK4 steps for the twist are refused with the minimum; enough
/// give the true final angle (wheel 2 turns to -90 deg under x_dot).
#[test]
fn simulate_refuses_an_unstable_step_and_names_the_minimum() {
    let dir = tempfile::tempdir().unwrap();
    let o = run(&[
        "simulate",
        "problems/thesis-design.json",
        "--twist",
        "0.5,0,0",
        "--time",
        "1",
        "--steps",
        "1",
    ]);
    expect_bad(&o, "--steps", &["at least 25"]);
    let o = bin()
        .args([
            "simulate",
            "problems/thesis-design.json",
            "--twist",
            "0.5,0,0",
            "--time",
            "1",
        ])
        .args(["--steps", "25", "--json", "--out"])
        .arg(dir.path().join("sim"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let f = v["wheels"][1]["final_deg"].as_f64().unwrap();
    assert!((f + 90.0).abs() < 0.5, "wheel 2 ends at {f} deg");
}

/// Messages: a file name with a newline is escaped (one line); no
/// arguments give a short usage line; tiny numbers print compactly.
#[test]
fn messages_stay_one_short_line() {
    let dir = tempfile::tempdir().unwrap();
    let odd = dir.path().join("a\nb.json");
    std::fs::write(&odd, "{").unwrap();
    let o = bin().arg("evaluate").arg(&odd).output().unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(err.lines().count(), 1, "{err:?}");
    assert!(err.contains("a\\nb.json"), "{err}");
    let o = bin().output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stderr(&o).lines().count(), 1, "{}", stderr(&o));
    // The usage line names every command that `--help` lists, in its order.
    let help = stdout(&run(&["--help"]));
    let commands: Vec<&str> = help
        .lines()
        .skip_while(|l| l.trim() != "Commands:")
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| l.split_whitespace().next())
        .filter(|n| *n != "help")
        .collect();
    assert!(commands.len() >= 9, "{help}");
    for c in ["optimize", "evaluate", "pareto", "init", "reproduce"] {
        assert!(commands.contains(&c), "{c}: {help}");
    }
    assert_eq!(
        stderr(&o).trim_end(),
        format!(
            "usage: isocaster <{}> [ARGS] (see `isocaster --help`)",
            commands.join("|")
        )
    );
    let o = run(&["evaluate", "tests/bad_inputs/b_tiny.json"]);
    let err = stderr(&o);
    assert!(err.contains("1e-300") && err.len() < 200, "{err}");
}

/// The designs of the shipped problems stay on the fast path (no sample is
/// recomputed in double-double), for both metrics: the hot path keeps its
/// speed.
#[test]
fn shipped_designs_take_the_fast_path() {
    for entry in std::fs::read_dir(root().join("problems")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "json") {
            continue;
        }
        let (pf, d) = isocaster::spec::load(&path).unwrap();
        if d.model.physical().is_some() {
            // The physical model has no Schur complement and no refinement.
            continue;
        }
        // The design and the two extreme corners of the search box.
        let vars = pf.variables.clone().unwrap_or_default();
        let corner = |end: usize| {
            let mut c = d.caster;
            for i in 0..8 {
                if let Some(b) = vars.bounds(i) {
                    *c.get_mut(i) = b[end];
                }
            }
            c
        };
        for caster in [d.caster, corner(0), corner(1)] {
            for metric in [Metric::TRANSLATIONAL, Metric::FULL] {
                let cfg = ObjectiveConfig {
                    metric,
                    ..d.objective
                };
                let mut ws = Workspace::new(cfg.samples);
                objective::evaluate(&caster, &d.betas, &cfg, &mut ws);
                assert_eq!(ws.refined(), 0, "{} {metric:?} {caster:?}", path.display());
            }
        }
    }
}

//! Runs the real `isocaster` binary: exit codes, stderr, JSON output.

use crate::common::*;
use crate::golden::appendix_a;
use crate::schema;

use std::path::Path;

/// Every file of the bad-input corpus exits 2 with exactly one line on
/// stderr that names the file and the offending key, and never panics.
#[test]
fn bad_inputs_exit_2_with_one_line_naming_file_and_key() {
    let expected: std::collections::BTreeMap<String, String> = serde_json::from_str(
        &std::fs::read_to_string(root().join("tests/bad_inputs.json")).unwrap(),
    )
    .unwrap();
    let dir = root().join("tests/bad_inputs");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            continue; // catalogues/: files the corpus's problems refer to
        }
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        let key = expected
            .get(&stem)
            .unwrap_or_else(|| panic!("no expectation for {stem} in tests/bad_inputs.json"));
        let rel = Path::new("tests/bad_inputs").join(path.file_name().unwrap());
        for cmd in ["evaluate", "motors"] {
            let o = run(&[cmd, rel.to_str().unwrap()]);
            let err = stderr(&o);
            assert_eq!(
                o.status.code(),
                Some(2),
                "{cmd} {stem}: exit {:?}, stderr {err}",
                o.status
            );
            assert_eq!(
                err.lines().count(),
                1,
                "{cmd} {stem}: not one line: {err:?}"
            );
            assert!(err.starts_with("error: "), "{stem}: {err}");
            assert!(
                err.contains(rel.to_str().unwrap()),
                "{stem}: file not named: {err}"
            );
            assert!(!err.contains("panicked"), "{stem}: {err}");
            if !key.is_empty() {
                assert!(
                    err.contains(&format!(": {key}: ")),
                    "{stem}: key `{key}` not named: {err}"
                );
            }
            assert!(o.stdout.is_empty(), "{stem}: wrote to stdout");
        }
        seen += 1;
    }
    assert_eq!(seen, expected.len(), "corpus and expectations differ");
}

#[test]
fn missing_file_exits_2() {
    let o = run(&["evaluate", "no/such/file.json"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no/such/file.json"));
}

/// Usage errors exit 2 with one line that names the offending argument.
#[test]
fn usage_errors_exit_2_with_one_line() {
    assert_eq!(run(&[]).status.code(), Some(2));
    for (args, needle) in [
        (&["frobnicate"][..], "frobnicate"),
        (&["evaluate"][..], "<FILE>"),
        (&["compare"][..], "<FILES>"),
        (
            &[
                "motors",
                "problems/thesis-appendix-a.json",
                "--format",
                "pdf",
            ][..],
            "'pdf'",
        ),
        (
            &[
                "optimize",
                "problems/thesis-four-wheel.json",
                "--solver",
                "genetic",
            ][..],
            "'genetic'",
        ),
        (
            &["evaluate", "--bogus", "problems/thesis-design.json"][..],
            "--bogus",
        ),
        (
            &[
                "optimize",
                "problems/thesis-four-wheel.json",
                "--seed",
                "-1",
            ][..],
            "-1",
        ),
    ] {
        expect_usage_error(args, &[needle]);
    }
}

/// `args` exit 2 with one line `error: ...` on stderr holding each of
/// `needles`, and nothing on stdout.
fn expect_usage_error(args: &[&str], needles: &[&str]) {
    let o = run(args);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
    assert_eq!(e.lines().count(), 1, "{args:?}: {e:?}");
    assert!(e.starts_with("error: "), "{args:?}: {e}");
    for n in needles {
        assert!(e.contains(n), "{args:?}: {n:?} missing: {e}");
    }
    assert!(o.stdout.is_empty(), "{args:?}");
}

/// Every flag value is parsed by clap before any file is read: a bad value
/// is one line naming the flag (even with a file that does not exist).
#[test]
fn bad_flag_values_are_usage_errors_naming_the_flag() {
    let f = "no/such/file.json";
    for (args, flag, words) in [
        (
            &["simulate", f, "--twist", "0.5,x,0", "--time", "1"][..],
            "--twist <VX,VY,WZ>",
            "`x` in `0.5,x,0` is not a number",
        ),
        (
            &["simulate", f, "--twist", "0.5,0", "--time", "1"][..],
            "--twist <VX,VY,WZ>",
            "expected three numbers",
        ),
        (
            &["simulate", f, "--twist", "0.5,0,inf", "--time", "1"][..],
            "--twist <VX,VY,WZ>",
            "must be finite",
        ),
        (
            &["simulate", f, "--twist", "0.5,0,0", "--time", "-1"][..],
            "--time <T>",
            "seconds > 0",
        ),
        (
            &[
                "simulate", f, "--twist", "0,0,1", "--time", "1", "--steps", "0",
            ][..],
            "--steps <N>",
            "0 is not in 1..=1000000",
        ),
        (
            &[
                "simulate", f, "--twist", "0,0,1", "--time", "1", "--steps", "2.5",
            ][..],
            "--steps <N>",
            "2.5",
        ),
        (
            &[
                "simulate",
                f,
                "--twist",
                "0,0,1",
                "--time",
                "1",
                "--initial-deg",
                "0,a",
            ][..],
            "--initial-deg <D1,D2,...>",
            "`a` in `0,a` is not a number",
        ),
        (&["simulate", f, "--time", "1"][..], "--twist", "required"),
        (
            &["simulate", f, "--twist", "0,0,1"][..],
            "--time",
            "required",
        ),
        (
            &["sweep", f, "--x", "b:0.01:0.1:3", "--threads", "0"][..],
            "--threads <N>",
            "0 is not in 1..=1024",
        ),
        (
            &["sweep", f, "--x", "b:0.01:0.1:3", "--threads", "two"][..],
            "--threads <N>",
            "two",
        ),
        (
            &["optimize", f, "--threads", "0"][..],
            "--threads <N>",
            "0 is not in 1..=1024",
        ),
        (
            &[
                "pareto",
                f,
                "--objectives",
                "translational,motor_torque",
                "--threads",
                "0",
            ][..],
            "--threads <N>",
            "0 is not in 1..=1024",
        ),
        (
            &[
                "pareto",
                f,
                "--objectives",
                "translational,motor_torque",
                "--points",
                "1",
            ][..],
            "--points <POINTS>",
            "1 is not in 2..",
        ),
        (
            &["sweep", f, "--x", "q:0.01:0.1:3"][..],
            "--x <NAME:MIN:MAX:STEPS>",
            "unknown parameter `q`",
        ),
        (
            &["sweep", f, "--x", "b:0.01:0.1:3", "--y", "r:0.1:0.01:3"][..],
            "--y <NAME:MIN:MAX:STEPS>",
            "MIN must be less than MAX",
        ),
        (
            &["pareto", f, "--objectives", "translational,speed"][..],
            "--objectives <A,B>",
            "unknown objective `speed`",
        ),
        (
            &["init", "x.json", "--model", "thesys"][..],
            "--model <MODEL>",
            "'thesys'",
        ),
    ] {
        expect_usage_error(args, &[flag, words]);
        assert!(
            !stderr(&run(args)).contains(f),
            "{args:?}: the file was read"
        );
    }
}

#[test]
fn motors_without_sizing_exits_2() {
    let o = run(&["motors", "problems/thesis-design.json"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("problems/thesis-design.json: sizing: missing"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn motors_formats_from_the_binary() {
    let md = run(&["motors", "problems/thesis-appendix-a.json"]);
    assert_eq!(md.status.code(), Some(0));
    let md = String::from_utf8_lossy(&md.stdout);
    assert!(
        md.lines().any(|l| l.starts_with("| drive |"))
            && md.lines().any(|l| l.starts_with("| steer |"))
    );
    let csv = run(&[
        "motors",
        "problems/thesis-appendix-a.json",
        "--format",
        "csv",
    ]);
    let mut r = csv::Reader::from_reader(&csv.stdout[..]);
    assert_eq!(r.records().count(), 2);
    let dir = tempfile::tempdir().unwrap();
    // --out is a directory: the sheet gets its own name inside it.
    let out = dir.path().join("sheets");
    let j = run(&[
        "motors",
        "problems/thesis-appendix-a.json",
        "--json",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(j.status.code(), Some(0));
    assert!(j.stdout.is_empty());
    assert!(stderr(&j).contains("motors.json"), "{}", stderr(&j));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("motors.json")).unwrap()).unwrap();
    assert_eq!(v["motors"].as_array().unwrap().len(), 2);
    // --quiet says nothing; --format csv writes motors.csv beside it.
    let q = run(&[
        "motors",
        "problems/thesis-appendix-a.json",
        "--format",
        "csv",
        "--out",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(q.status.code(), Some(0));
    assert!(q.stderr.is_empty(), "{}", stderr(&q));
    let mut r = csv::Reader::from_path(out.join("motors.csv")).unwrap();
    assert_eq!(r.records().count(), 2);
    // --json and --format json print the same.
    let a = run(&["motors", "problems/thesis-appendix-a.json", "--json"]);
    let b = run(&[
        "motors",
        "problems/thesis-appendix-a.json",
        "--format",
        "json",
    ]);
    assert_eq!(a.stdout, b.stdout);
    assert!(a.stdout.starts_with(b"{"));
}

#[test]
fn compare_json_flag_is_format_json() {
    let files = [
        "problems/thesis-design.json",
        "problems/thesis-four-wheel.json",
    ];
    let a = run(&[&["compare", "--json"][..], &files[..]].concat());
    let b = run(&[&["compare", "--format", "json"][..], &files[..]].concat());
    assert_eq!(a.status.code(), Some(0), "{}", stderr(&a));
    assert_eq!(a.stdout, b.stdout);
    let v: serde_json::Value = serde_json::from_slice(&a.stdout).unwrap();
    assert_eq!(v.as_array().unwrap().len(), 2);
}

#[test]
fn optimise_is_an_alias_and_threads_are_counted_in_the_singular() {
    let dir = tempfile::tempdir().unwrap();
    let o = run(&[
        "optimise",
        "problems/thesis-four-wheel.json",
        "-o",
        dir.path().to_str().unwrap(),
        "--threads",
        "1",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains(" on 1 thread"), "{e}");
    assert!(!e.contains("1 threads"), "{e}");
    assert!(dir.path().join("result.json").exists());
    let h = run(&["optimize", "--help"]);
    let h = String::from_utf8_lossy(&h.stdout);
    assert!(h.contains("RAYON_NUM_THREADS"), "{h}");
    assert!(h.contains("-o, --out") && h.contains("-q, --quiet"), "{h}");
}

/// The subcommands, in the order `--help` lists them.
const COMMANDS: [&str; 10] = [
    "optimize",
    "evaluate",
    "compare",
    "motors",
    "sweep",
    "simulate",
    "pareto",
    "reproduce",
    "init",
    "export",
];

/// What the help of every option that takes a value must mention: its unit,
/// or what the value is when it has none (a directory, a count, a choice).
/// An option missing here fails `help_explains_every_command`, so a new
/// option gets its help checked too.
const VALUE_HELP: &[(&str, &[&str])] = &[
    ("--out", &["directory"]),
    ("--seed", &["seed"]),
    ("--solver", &["possible values"]),
    ("--threads", &["worker threads", "RAYON_NUM_THREADS"]),
    ("--format", &["possible values"]),
    ("--metric", &["possible values"]),
    ("--x", &["[m]", "[kg]", "MIN", "MAX", "STEPS"]),
    ("--y", &["as --x"]),
    ("--twist", &["[m/s]", "[rad/s]"]),
    ("--time", &["[s]"]),
    ("--steps", &["number of"]),
    ("--initial-deg", &["[deg]"]),
    ("--objectives", &["translational", "motor_torque"]),
    ("--points", &["number of"]),
    ("--model", &["possible values"]),
    ("--case", &["load case"]),
    ("--steering-deg", &["[deg]", "one per wheel"]),
];

/// One option of a `--help` page: `(long name, value name or "", help)`.
fn options(help: &str) -> Vec<(String, String, String)> {
    let mut out: Vec<(String, String, String)> = Vec::new();
    let mut in_options = false;
    for line in help.lines() {
        if line.starts_with("Options:") {
            in_options = true;
            continue;
        }
        if !in_options {
            continue;
        }
        let t = line.trim_start();
        // Option lines are indented 2 ("-o, --out <DIR>") or 6 ("--json");
        // their help follows on the line or on deeper-indented lines.
        let indent = line.len() - t.len();
        let flag = (t.starts_with('-') && (2..=6).contains(&indent)).then_some(t);
        if let Some(rest) = flag {
            let long = rest.split_once("--").map_or("", |(_, l)| l);
            let (name, after) = long.split_once(' ').unwrap_or((long, ""));
            let after = after.trim_start();
            let (value, text) = match after.strip_prefix('<') {
                Some(v) => {
                    let (v, t) = v.split_once('>').unwrap();
                    (v.to_string(), t.trim().to_string())
                }
                None => (String::new(), after.trim().to_string()),
            };
            out.push((format!("--{name}"), value, text));
        } else if let Some(last) = out.last_mut() {
            last.2.push(' ');
            last.2.push_str(t);
        }
    }
    out
}

/// Every subcommand is listed in `--help` with its own one-line summary, and
/// its own help page: a description of its own, every option described,
/// every value's unit (or meaning) named, its input file's format, the
/// house flags (`-o, --out`, `-q, --quiet`, `--json` where it prints
/// results) and no pointer to SPEC.md, which users do not have.
#[test]
fn help_explains_every_command() {
    let o = run(&["--help"]);
    assert_eq!(o.status.code(), Some(0));
    let top = stdout(&o);
    // Users have docs/FILES.md, not SPEC.md.
    assert!(top.contains("docs/FILES.md"), "{top}");
    let listed: Vec<(String, String)> = top
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| {
            let (c, about) = l.trim().split_once(' ')?;
            Some((c.to_string(), about.trim().to_string()))
        })
        .filter(|(c, _)| c != "help")
        .collect();
    let names: Vec<&str> = listed.iter().map(|(c, _)| c.as_str()).collect();
    assert_eq!(names, COMMANDS, "--help lists {names:?}");
    let mut abouts = std::collections::BTreeSet::new();
    for (c, about) in &listed {
        assert!(about.len() > 10, "{c}: no summary in --help");
        assert!(abouts.insert(about.clone()), "{c}: summary shared: {about}");
    }
    for (c, about) in &listed {
        let o = run(&[c, "--help"]);
        assert_eq!(o.status.code(), Some(0), "{c} --help");
        let h = stdout(&o);
        assert!(
            !h.contains("SPEC"),
            "{c} --help points to SPEC, which users do not have"
        );
        // Its own description: the page starts with its summary, and no
        // other command's summary is on it.
        let first = h.lines().next().unwrap_or("").trim_end_matches('.');
        assert_eq!(
            first,
            about.trim_end_matches('.'),
            "{c}: page starts {first:?}"
        );
        for (other, a) in &listed {
            assert!(
                other == c || !h.contains(a.as_str()),
                "{c} --help has {other}'s summary"
            );
        }
        if let Some(args) = h.split("Arguments:").nth(1) {
            let args = args.split("Options:").next().unwrap();
            assert!(
                args.contains("JSON"),
                "{c}: file arguments name their format:\n{args}"
            );
        }
        let opts = options(&h);
        let has = |n: &str| opts.iter().any(|(o, _, _)| o == n);
        assert!(has("--help") && has("--version"), "{c}: {opts:?}");
        for (name, value, text) in &opts {
            assert!(text.len() > 5, "{c} {name}: no help text");
            if value.is_empty() {
                continue;
            }
            let (_, needles) = VALUE_HELP
                .iter()
                .find(|(n, _)| n == name)
                .unwrap_or_else(|| panic!("{c} {name} <{value}>: not in VALUE_HELP"));
            for n in *needles {
                assert!(
                    text.to_lowercase().contains(&n.to_lowercase()),
                    "{c} {name}: help does not mention {n:?}: {text}"
                );
            }
        }
        if has("--out") {
            assert!(h.contains("-o, --out"), "{c}: --out without -o");
        }
        if has("--quiet") {
            assert!(h.contains("-q, --quiet"), "{c}: --quiet without -q");
        }
        if *c != "init" {
            assert!(has("--json"), "{c} prints results but has no --json");
        }
    }
}

/// `evaluate FILE --json`, checked against the typed schema
/// ([`schema::Evaluation`], unknown keys denied), as a value.
fn evaluate_json(file: &str) -> serde_json::Value {
    let o = run(&["evaluate", file, "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let _: schema::Evaluation = schema::parse(file, &stdout(&o));
    serde_json::from_slice(&o.stdout).expect("stdout is one JSON object")
}

#[test]
fn evaluate_json_has_the_spec_keys() {
    let v = evaluate_json("problems/thesis-design.json");
    let m = &v["metrics"];
    let kmax = m["kappa_max"].as_f64().unwrap();
    let kmean = m["kappa_mean"].as_f64().unwrap();
    let obj = m["objective"].as_f64().unwrap();
    assert!((obj - 0.5 * kmax - 0.5 * kmean).abs() < 1e-12);
    let samples: Vec<schema::Sample> = schema::parse_value("samples", &m["samples"]);
    assert_eq!(samples.len(), 360);
    assert!((samples[90].angle_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    let max = samples.iter().map(|s| s.kappa).fold(0.0, f64::max);
    assert_eq!(max, kmax);
    // Four polar wheels, thesis design: worst at 0 deg (Fig. 4.15), least at 45.
    assert!((kmax - crate::golden::kappa::FIG_4_15_N4).abs() < crate::golden::kappa::TOL);
    assert!((samples[0].kappa - kmax).abs() < 1e-15);
    assert!(
        (samples[45].kappa - crate::golden::kappa::FIG_4_17_45).abs() < crate::golden::kappa::TOL
    );
    let margin = v["stability_margin"].as_f64().unwrap();
    assert!((margin - (0.325 / 2f64.sqrt() - 0.02) / 0.325).abs() < 1e-12);
    assert!(v["feasible"].as_bool().unwrap());
    assert!(v.get("sizing").is_none());
}

#[test]
fn evaluate_json_with_sizing() {
    let v = evaluate_json("problems/thesis-appendix-a.json");
    let d = &v["sizing"]["drive"];
    let s = &v["sizing"]["steer"];
    for k in [
        "wheel_torque",
        "motor_torque",
        "motor_peak_torque",
        "motor_speed_rpm",
        "gear_ratio",
        "motor_power",
    ] {
        assert!(d[k].is_number(), "sizing.drive.{k}");
        assert!(s[k].is_number(), "sizing.steer.{k}");
    }
    assert!((d["motor_torque"].as_f64().unwrap() - appendix_a::DRIVE_MOTOR_TORQUE).abs() < 1e-9);
    assert!((s["motor_speed_rpm"].as_f64().unwrap() - appendix_a::STEER_RPM).abs() < 1e-9);
    let cons = v["constraints"].as_array().unwrap();
    let names: Vec<&str> = cons.iter().map(|c| c["name"].as_str().unwrap()).collect();
    for n in ["drive_torque", "drive_speed", "steer_torque", "steer_speed"] {
        assert!(names.contains(&n), "{n} missing from {names:?}");
    }
    for c in cons {
        assert_eq!(
            c["satisfied"].as_bool().unwrap(),
            c["value"].as_f64().unwrap() <= 1e-9
        );
    }
    assert!(v["feasible"].is_boolean());
}

#[test]
fn evaluate_summary_is_readable() {
    let o = run(&["evaluate", "problems/thesis-appendix-a.json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let s = String::from_utf8_lossy(&o.stdout);
    for needle in [
        "kappa max",
        "kappa mean",
        "objective",
        "Motor sizing",
        "drive",
        "steer",
        "Stability margin",
        "Feasible",
    ] {
        assert!(s.contains(needle), "summary lacks {needle}:\n{s}");
    }
}

/// SPEC 11.4: in the physical model `sizing.payload` is a point mass at the
/// chassis's centre of mass and height, so moving it into `physical.chassis.mass`
/// changes neither the metric nor the capability (the payload shares the
/// chassis's centre of mass, so its yaw inertia term is 0).
#[test]
fn payload_is_a_body_in_the_metric() {
    let dir = tempfile::tempdir().unwrap();
    let mut p: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("problems/thesis-four-wheel-physical.json")).unwrap(),
    )
    .unwrap();
    let m_p = p["sizing"]["payload"].as_f64().unwrap();
    assert!(m_p > 1.0);
    let m = p["physical"]["chassis"]["mass"].as_f64().unwrap();
    p["physical"]["chassis"]["mass"] = (m + m_p).into();
    p["sizing"]["payload"] = 0.0.into();
    let f = dir.path().join("moved.json");
    std::fs::write(&f, serde_json::to_string(&p).unwrap()).unwrap();
    let a = evaluate_json("problems/thesis-four-wheel-physical.json");
    let b = evaluate_json(f.to_str().unwrap());
    for key in ["kappa_max", "kappa_mean", "objective"] {
        let (x, y) = (
            a["metrics"][key].as_f64().unwrap(),
            b["metrics"][key].as_f64().unwrap(),
        );
        assert!((x - y).abs() <= 1e-12 * y.abs(), "{key}: {x} vs {y}");
    }
    for key in ["linear_min", "angular_min", "tip_over", "linear_max"] {
        let (x, y) = (
            a["acceleration"][key].as_f64().unwrap(),
            b["acceleration"][key].as_f64().unwrap(),
        );
        assert!((x - y).abs() <= 1e-12 * y.abs(), "{key}: {x} vs {y}");
    }
}

/// Every shipped problem evaluates to its reference kappa_max: the golden
/// value of its design (`golden::kappa`), to the digits the reference has.
/// A problem added without an entry here fails.
#[test]
fn every_shipped_problem_evaluates() {
    use crate::golden::kappa as k;
    // (problem, kappa_max, absolute tolerance)
    let four = (k::THESIS_FOUR_WHEEL, 1e-12);
    let table: &[(&str, (f64, f64))] = &[
        ("catalogue-motors", four),
        ("five-wheel", (k::FIVE_WHEEL, 1e-12)),
        ("free-placement", four),
        ("gear-ratio", (k::THESIS_FOUR_WHEEL_PHYSICAL, 1e-8)),
        ("mobile-manipulator", (k::MOBILE_MANIPULATOR, 1e-8)),
        ("motor-limits", four),
        ("pareto-isotropy-torque", four),
        ("table-4-1", four),
        ("thesis-appendix-a", four),
        ("thesis-design", (k::FIG_4_15_N4, k::TOL)),
        ("thesis-five-wheel", (k::FIG_4_15_N5, k::TOL)),
        (
            "thesis-four-wheel-physical",
            (k::THESIS_FOUR_WHEEL_PHYSICAL, 1e-8),
        ),
        ("thesis-four-wheel", four),
        ("thesis-three-wheel", (k::FIG_4_15_N3, k::TOL)),
        ("three-wheel", (k::THREE_WHEEL, 1e-12)),
        ("tidybot-class", (k::TIDYBOT, 5e-6)),
        ("tidybot-motor-choice", (k::TIDYBOT, 5e-6)),
        ("xr4000-no-rotors", (k::XR4000_NO_ROTORS, 5e-5)),
        ("xr4000", (k::XR4000, 5e-5)),
    ];
    let mut shipped = Vec::new();
    for entry in std::fs::read_dir(root().join("problems")).unwrap() {
        let p = entry.unwrap().path();
        if p.extension().is_some_and(|e| e == "json") {
            shipped.push(p.file_stem().unwrap().to_string_lossy().into_owned());
        }
    }
    shipped.sort();
    let mut listed: Vec<String> = table.iter().map(|(n, _)| n.to_string()).collect();
    listed.sort();
    assert_eq!(shipped, listed, "every shipped problem has a reference");
    for (name, (want, tol)) in table {
        let v = evaluate_json(&format!("problems/{name}.json"));
        let got = v["metrics"]["kappa_max"].as_f64().unwrap();
        assert!(
            (got - want).abs() <= *tol,
            "{name}: kappa_max {got}, reference {want}"
        );
    }
}

/// A result re-optimises (SPEC 6): it keeps `variables` and `solver`, and
/// its design seeds the first start, so the objective is the same or better.
#[test]
fn result_reoptimises_to_same_or_better() {
    let tmp = tempfile::tempdir().unwrap();
    for problem in [
        "thesis-four-wheel",
        "thesis-four-wheel-physical",
        "free-placement",
    ] {
        let first = tmp.path().join(format!("{problem}-1"));
        let second = tmp.path().join(format!("{problem}-2"));
        let o = run(&[
            "optimize",
            &format!("problems/{problem}.json"),
            "--out",
            first.to_str().unwrap(),
            "--quiet",
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let result = first.join("result.json");
        let o = run(&[
            "optimize",
            result.to_str().unwrap(),
            "--out",
            second.to_str().unwrap(),
            "--quiet",
            "--seed",
            "7",
        ]);
        assert_eq!(o.status.code(), Some(0), "{problem}: {}", stderr(&o));
        let obj = |p: &Path| -> f64 {
            let v: serde_json::Value = crate::schema::read_result(&p.join("result.json"));
            v["result"]["evaluation"]["metrics"]["objective"]
                .as_f64()
                .unwrap()
        };
        let (a, b) = (obj(&first), obj(&second));
        assert!(
            b <= a * (1.0 + 1e-12),
            "{problem}: re-optimised {b} worse than {a}"
        );
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&result).unwrap()).unwrap();
        assert!(
            v["variables"].is_object() && v["solver"].is_object(),
            "{problem}"
        );
    }
}

#[test]
fn init_writes_problems_that_evaluate_and_optimise() {
    let dir = tempfile::tempdir().unwrap();
    for (model, physical) in [("thesis", false), ("physical", true)] {
        let file = dir.path().join(format!("base-{model}.json"));
        let f = file.to_str().unwrap();
        let o = run(&["init", f, "--model", model]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        assert!(stderr(&o).contains("docs/FILES.md"));
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
        assert_eq!(v["name"], format!("base-{model}"));
        assert_eq!(v["model"], model);
        assert!(v["description"].as_str().unwrap().contains("docs/FILES.md"));
        assert_eq!(v["physical"].is_object(), physical);
        assert_eq!(v["design"]["m3"].is_number(), !physical);

        let e = run(&["evaluate", f, "--json"]);
        assert_eq!(e.status.code(), Some(0), "{}", stderr(&e));
        let e: serde_json::Value = serde_json::from_slice(&e.stdout).unwrap();
        assert_eq!(e["feasible"], true, "{model}: {e}");
        // Sizing 6, stability, footprint 2; the physical model's `upright`.
        let n = if physical { 10 } else { 9 };
        assert_eq!(e["constraints"].as_array().unwrap().len(), n, "{model}");

        let out = dir.path().join(format!("out-{model}"));
        let o = run(&["optimize", f, "-o", out.to_str().unwrap(), "-q"]);
        assert_eq!(o.status.code(), Some(0), "{model}: {}", stderr(&o));
        let r: serde_json::Value = crate::schema::read_result(&out.join("result.json"));
        assert_eq!(r["result"]["feasible"], true);
        // The optimum is no worse than the template's own design.
        let best = r["result"]["evaluation"]["metrics"]["objective"]
            .as_f64()
            .unwrap();
        let start = e["metrics"]["objective"].as_f64().unwrap();
        assert!(best <= start + 1e-12, "{model}: {best} > {start}");
    }
}

#[test]
fn init_refuses_to_overwrite_without_force() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("mine.json");
    std::fs::write(&file, "{\"keep\": true}").unwrap();
    let f = file.to_str().unwrap();
    let o = run(&["init", f]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--force"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "{\"keep\": true}");
    let o = run(&["init", f, "--force", "--model", "physical", "-q"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(o.stderr.is_empty());
    assert!(
        std::fs::read_to_string(&file)
            .unwrap()
            .contains("\"physical\"")
    );
}

/// Significant digits of a CSV number cell (`0.0625` has 3, `1.5e-6` 2).
fn significant_digits(cell: &str) -> usize {
    let mantissa = cell.split(['e', 'E']).next().unwrap();
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    digits
        .trim_start_matches('0')
        .trim_end_matches('0')
        .len()
        .max(1)
}

#[test]
fn csv_cells_have_readable_digits_and_json_keeps_full_precision() {
    assert_eq!(significant_digits("0.0625"), 3);
    assert_eq!(significant_digits("3.375077995e-12"), 10);
    assert_eq!(significant_digits("119.99999999999999"), 17);
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let p = "problems/thesis-four-wheel.json";
    let o = run(&["optimize", p, "-o", d.to_str().unwrap(), "-q"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let sw = d.join("sweep");
    let o = run(&[
        "sweep",
        p,
        "--x",
        "b:0.01:0.1:7",
        "--y",
        "r:0.02:0.1:3",
        "-o",
        sw.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let sim = d.join("sim");
    let o = run(&[
        "simulate",
        p,
        "--twist",
        "0.5,0,0.3",
        "--time",
        "0.3",
        "--steps",
        "30",
        "-o",
        sim.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(o.stdout.is_empty(), "--quiet prints nothing");
    let cmp = run(&[
        "compare",
        "--format",
        "csv",
        p,
        "problems/thesis-design.json",
    ]);
    let cmp_path = d.join("compare.csv");
    std::fs::write(&cmp_path, &cmp.stdout).unwrap();
    let mut cells = 0;
    for f in [
        d.join("history.csv"),
        d.join("motors.csv"),
        sw.join("sweep.csv"),
        sim.join("simulation.csv"),
        cmp_path,
    ] {
        let mut r = csv::Reader::from_path(&f).unwrap();
        for rec in r.records() {
            for cell in rec.unwrap().iter() {
                for word in cell.split(' ') {
                    if word.parse::<f64>().is_ok_and(f64::is_finite) {
                        cells += 1;
                        assert!(
                            significant_digits(word) <= 10 && word.len() <= 16,
                            "{}: `{word}`",
                            f.display()
                        );
                    }
                }
            }
        }
    }
    assert!(cells > 200, "only {cells} numbers checked");
    // JSON keeps the full double.
    let r: serde_json::Value = crate::schema::read_result(&d.join("result.json"));
    let k = r["result"]["evaluation"]["metrics"]["kappa_max"]
        .as_f64()
        .unwrap();
    assert!(
        format!("{k}").len() > 12,
        "kappa_max {k} is not a full double"
    );
}

#[test]
fn evaluate_says_which_defaults_it_relies_on() {
    let o = run(&["evaluate", "problems/thesis-four-wheel.json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let s = String::from_utf8_lossy(&o.stdout);
    let (_, d) = s
        .split_once("Defaults this answer relies on")
        .expect("a defaults section");
    for want in [
        "sizing.drive.efficiency 1: lossless gears",
        "sizing.steer.safety_factor 1: no safety factor",
        "sizing.drive.motor.peak_torque not given: peak rating = rated torque",
        "sizing.drive.acceleration 0 m/s^2",
    ] {
        assert!(d.contains(want), "lacks {want}: {d}");
    }
    // Set in the file: not a default (safety factor 2, swivel distance, stability).
    assert!(!d.contains("sizing.drive.safety_factor"), "{d}");
    assert!(!d.contains("swivel_distance"), "{d}");
    assert!(!d.contains("stability"), "{d}");
    let o = run(&["evaluate", "problems/thesis-design.json"]);
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(
        s.contains("no stability constraint") && s.contains("no motor is sized"),
        "{s}"
    );
    // The physical model: rotor inertia 0 when a rating gives none.
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("p.json");
    let mut v: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("problems/thesis-four-wheel-physical.json")).unwrap(),
    )
    .unwrap();
    v["sizing"]["steer"]["motor"]
        .as_object_mut()
        .unwrap()
        .remove("rotor_inertia");
    std::fs::write(&f, v.to_string()).unwrap();
    let o = run(&["evaluate", f.to_str().unwrap()]);
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(
        s.contains("sizing.steer.motor.rotor_inertia not given: rotor inertia 0 kg m^2"),
        "{s}"
    );
    assert!(!s.contains("sizing.drive.motor.rotor_inertia"), "{s}");
}

#[test]
fn margin_and_g_are_one_convention() {
    let o = run(&["motors", "results/thesis-four-wheel/result.json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let md = String::from_utf8_lossy(&o.stdout);
    let o = run(&[
        "evaluate",
        "results/thesis-four-wheel/result.json",
        "--json",
    ]);
    let e: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let g = e["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "drive_torque")
        .unwrap()["value"]
        .as_f64()
        .unwrap();
    assert!(g < -0.1, "{g}");
    let drive = md.lines().find(|l| l.starts_with("| drive | ")).unwrap();
    assert!(
        drive.contains(&format!("{:+.1} %", -100.0 * g)),
        "{drive} vs g = {g}"
    );
    assert!(md.contains("Margin = 1 - required / rating"), "{md}");
}

/// `evaluate --quiet` prints the results only: the summary without the
/// notes on the defaults the answer relies on; `--json` is unchanged.
#[test]
fn evaluate_quiet_prints_only_the_results() {
    let f = "problems/motor-limits.json";
    let full = run(&["evaluate", f]);
    let quiet = run(&["evaluate", f, "-q"]);
    assert_eq!(full.status.code(), Some(0), "{}", stderr(&full));
    assert_eq!(quiet.status.code(), Some(0), "{}", stderr(&quiet));
    let (full, quiet_text) = (stdout(&full), stdout(&quiet));
    assert!(full.contains("\nDefaults this answer relies on"), "{full}");
    assert!(!quiet_text.contains("Defaults"), "{quiet_text}");
    assert!(!quiet_text.contains("  - "), "a note line: {quiet_text}");
    // The results themselves are all there, as without --quiet.
    assert!(full.starts_with(&quiet_text), "{quiet_text}");
    assert!(
        quiet_text.trim_end().ends_with("Feasible: NO"),
        "{quiet_text}"
    );
    assert!(quiet.stderr.is_empty());
    let json = run(&["evaluate", f, "--json", "--quiet"]);
    assert_eq!(json.stdout, run(&["evaluate", f, "--json"]).stdout);
    let v: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    assert!(v["metrics"]["objective"].as_f64().unwrap() > 1.0);
}

/// `compare --quiet` prints the ranking (table or JSON) and nothing else.
#[test]
fn compare_quiet_prints_only_the_results() {
    let files = ["problems/thesis-design.json", "problems/motor-limits.json"];
    for extra in [&[][..], &["--json"][..], &["--format", "csv"][..]] {
        let mut args = vec!["compare"];
        args.extend(files);
        args.extend(extra);
        let loud = run(&args);
        args.push("--quiet");
        let quiet = run(&args);
        assert_eq!(quiet.status.code(), Some(0), "{}", stderr(&quiet));
        assert!(quiet.stderr.is_empty(), "{args:?}: {}", stderr(&quiet));
        assert_eq!(quiet.stdout, loud.stdout, "{args:?}");
        assert!(!stdout(&quiet).contains("note"), "{args:?}");
    }
    let table = stdout(&run(&["compare", files[0], files[1], "-q"]));
    let rank = table.lines().find(|l| l.starts_with("rank ")).unwrap();
    assert_eq!(
        rank.split_whitespace().collect::<Vec<_>>(),
        ["rank", "1", "2"]
    );
}

/// The value and unit after `label` on a line of `text` that starts
/// (after indentation) with `label`: `("0.64557", "of h")`.
fn value_and_unit<'a>(text: &'a str, label: &str) -> (f64, &'a str) {
    let line = text
        .lines()
        .map(str::trim_start)
        .find(|l| l.starts_with(label))
        .unwrap_or_else(|| panic!("no line `{label}` in {text}"));
    let rest = line[label.len()..].trim();
    let (value, unit) = rest.split_once(' ').unwrap_or((rest, ""));
    let value: f64 = value
        .parse()
        .unwrap_or_else(|_| panic!("`{label}`: `{value}` is not a number: {line}"));
    (value, unit.trim())
}

/// Every dimensional value of the human-readable outputs shows its unit:
/// parsed back from evaluate, optimize, sweep, compare and motors.
#[test]
fn summaries_show_the_unit_of_every_dimensional_value() {
    let f = "problems/motor-limits.json";
    let e = stdout(&run(&["evaluate", f, "-q"]));
    let (margin, unit) = value_and_unit(&e, "Stability margin");
    assert!(margin > 0.0 && margin < 1.0);
    assert!(unit.starts_with("of h "), "{unit}");
    let (a, unit) = value_and_unit(&e, "linear_min");
    assert!(a > 0.0);
    assert_eq!(unit, "m/s^2");
    assert_eq!(value_and_unit(&e, "angular_min").1, "rad/s^2");
    assert_eq!(value_and_unit(&e, "linear_along").1, "m/s^2");
    assert_eq!(
        value_and_unit(&e, "objective").1,
        "",
        "kappa is dimensionless"
    );
    // The design line: every length in m, every mass in kg.
    let design = e.lines().nth(1).unwrap();
    let parts: Vec<&str> = design.split(", ").collect();
    assert_eq!(parts.len(), 8, "{design}");
    for p in parts {
        let w: Vec<&str> = p.split_whitespace().collect();
        let unit = if w[0].starts_with('m') { "kg" } else { "m" };
        assert_eq!(w.len(), 3, "{p}");
        assert!(w[1].parse::<f64>().is_ok() && w[2] == unit, "{p}");
    }
    let header = e
        .lines()
        .find(|l| l.trim_start().starts_with("motor "))
        .unwrap();
    for col in [
        "force N",
        "wheel torque N m",
        "motor torque N m",
        "peak N m",
        "speed rpm",
        "power W",
    ] {
        assert!(header.contains(col), "{col}: {header}");
    }
    // An acceleration metric's objective is 1 / linear_min [s^2/m].
    let g = stdout(&run(&["evaluate", "problems/gear-ratio.json", "-q"]));
    let (obj, unit) = value_and_unit(&g, "objective");
    assert_eq!(unit, "s^2/m");
    let (lin, _) = value_and_unit(&g, "linear_min");
    assert!(obj >= 1.0 / lin - 1e-9, "objective {obj}, linear_min {lin}");

    // optimize's summary: every design parameter with its unit, the margin.
    let dir = tempfile::tempdir().unwrap();
    let o = bin()
        .args(["optimize", f, "--out"])
        .arg(dir.path().join("o"))
        .output()
        .unwrap();
    let s = stderr(&o);
    let best = &s[s.find("Best design").expect("summary")..];
    for (p, u) in [
        ("b ", "m"),
        ("r ", "m"),
        ("h ", "m"),
        ("t ", "m"),
        ("w ", "m"),
    ]
    .into_iter()
    .chain([("m1 ", "kg"), ("m2 ", "kg"), ("m3 ", "kg")])
    {
        let (v, unit) = value_and_unit(best, p);
        assert!(v > 0.0 && unit == u, "{p}: {v} {unit}");
    }
    let (m, unit) = value_and_unit(best, "stability margin");
    assert!(m > 0.0 && unit == "of h", "{m} {unit}");
    let angles = best
        .lines()
        .find(|l| l.trim_start().starts_with("angles"))
        .unwrap();
    assert!(angles.ends_with("0, 90, 180, 270 deg"), "{angles}");
    // The active set: a variable at a bound with its unit.
    let t = dir.path().join("t");
    let o = bin()
        .args(["optimize", "problems/thesis-four-wheel.json", "--out"])
        .arg(&t)
        .output()
        .unwrap();
    let s = stderr(&o);
    let b_row = s
        .lines()
        .map(str::trim_start)
        .find(|l| l.starts_with("upper bound ") && l.split_whitespace().nth(2) == Some("b"))
        .unwrap_or_else(|| panic!("b is not at its upper bound: {s}"));
    let w: Vec<&str> = b_row.split_whitespace().collect();
    assert_eq!(
        (w[3], w[4], &w[6..]),
        ("0.1", "m", &["per", "m"][..]),
        "{b_row}"
    );

    // sweep's summary of the best point.
    let o = bin()
        .args(["sweep", f, "--x", "b:0.01:0.03:3", "--out"])
        .arg(dir.path().join("s"))
        .output()
        .unwrap();
    let s = stderr(&o);
    let best = s
        .lines()
        .find(|l| l.starts_with("best"))
        .expect("best point");
    let after = &best[best.find("stability margin ").unwrap() + 17..];
    let (v, unit) = after.split_once(' ').unwrap();
    assert!(v.parse::<f64>().unwrap() > 0.0, "{best}");
    assert!(unit.starts_with("of h"), "{best}");
    assert!(best.contains(": b = 0.0"), "{best}");
    let at = best
        .split(": b = ")
        .nth(1)
        .unwrap()
        .split(':')
        .next()
        .unwrap();
    assert!(
        at.ends_with(" m") && at[..at.len() - 2].parse::<f64>().is_ok(),
        "{best}"
    );

    // compare: every row label of a dimensional quantity names its unit.
    let c = stdout(&run(&["compare", "problems/thesis-design.json", f]));
    let labels: Vec<String> = c
        .lines()
        .filter(|l| !l.starts_with('-'))
        .map(|l| l.split("  ").next().unwrap().trim().to_string())
        .collect();
    for want in [
        "b m",
        "r m",
        "h m",
        "t m",
        "w m",
        "m1 kg",
        "m2 kg",
        "m3 kg",
        "angles deg",
        "drive torque N m",
        "drive peak N m",
        "drive speed rpm",
        "drive power W",
        "steer torque N m",
        "steer peak N m",
        "steer speed rpm",
        "steer power W",
        "stability margin (of h)",
    ] {
        assert!(labels.iter().any(|l| l == want), "{want} not in {labels:?}");
    }

    // motors: the sizing inputs with units (turn rate in rev/s).
    let m = stdout(&run(&["motors", "problems/thesis-appendix-a.json"]));
    let steer = m.lines().find(|l| l.starts_with("- steer:")).unwrap();
    assert!(steer.contains("turn rate 0.5 rev/s"), "{steer}");
    assert!(steer.contains("swivel distance 0.019 m"), "{steer}");
    assert!(steer.contains("angular acceleration 0 rad/s^2"), "{steer}");
    let drive = m.lines().find(|l| l.starts_with("- drive:")).unwrap();
    assert!(
        drive.contains("v_max = 1.2 m/s") && drive.contains("acceleration 0 m/s^2"),
        "{drive}"
    );
}

/// A free gear ratio is one fractional stage: the motor sheet shows it with
/// readable digits (Markdown: the sheet's 5, CSV: at most 10), as every
/// other number.
#[test]
fn fractional_gear_stages_have_readable_digits() {
    let r = "results/gear-ratio/result.json";
    let md = run(&["motors", r, "--format", "md"]);
    assert_eq!(md.status.code(), Some(0), "{}", stderr(&md));
    let md = stdout(&md);
    let row = md
        .lines()
        .find(|l| l.starts_with("| gear stages |"))
        .expect("a gear stages row");
    let cells: Vec<&str> = row
        .split('|')
        .map(str::trim)
        .filter(|c| !c.is_empty())
        .collect();
    assert_eq!(cells.len(), 3, "{row}");
    for c in &cells[1..] {
        let x: f64 = c.parse().unwrap_or_else(|_| panic!("`{c}` in {row}"));
        assert!(x.fract() != 0.0, "the optimised ratio is fractional: {row}");
        assert!(significant_digits(c) <= 5, "{row}");
    }
    let csv = run(&["motors", r, "--format", "csv"]);
    let text = stdout(&csv);
    let mut rd = csv::Reader::from_reader(text.as_bytes());
    let col = rd
        .headers()
        .unwrap()
        .iter()
        .position(|h| h == "gear_stages")
        .unwrap();
    for rec in rd.records() {
        let cell = rec.unwrap()[col].to_string();
        assert!(significant_digits(&cell) <= 10, "`{cell}`");
    }
}

/// `init` leaves out the keys whose defaults follow the design (issue 21):
/// with `b` changed, the physical template's fork and wheel follow it, as
/// the same file with those values written out for the new `b` does, and
/// unlike the values the template used to freeze for b = 0.02.
#[test]
fn init_templates_let_the_fork_and_wheel_follow_the_design() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("follow.json");
    let o = run(&["init", file.to_str().unwrap(), "--model", "physical", "-q"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    let (b, r, t, m1, m2) = (0.047, 0.0625, 0.03, 1.0, 3.0);
    v["design"]["b"] = b.into();
    v["objective"]["metric"] = "full".into();
    let kappa = |v: &serde_json::Value, tag: &str| {
        let f = dir.path().join(format!("{tag}.json"));
        std::fs::write(&f, v.to_string()).unwrap();
        let o = run(&["evaluate", f.to_str().unwrap(), "--json"]);
        assert_eq!(o.status.code(), Some(0), "{tag}: {}", stderr(&o));
        let e: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        (
            e["metrics"]["kappa_max"].as_f64().unwrap(),
            e["sizing"]["steer"]["motor_torque"]
                .as_f64()
                .unwrap_or(f64::NAN),
        )
    };
    let follows = kappa(&v, "follows");
    let written = |e: f64, i_f: f64, i_s: f64, i_w: f64, swivel: f64| {
        let mut w = v.clone();
        w["physical"]["fork"] = serde_json::json!({ "com_offset": e, "yaw_inertia": i_f });
        w["physical"]["wheel"] = serde_json::json!({ "spin_inertia": i_s, "yaw_inertia": i_w });
        w["sizing"]["steer"]["swivel_distance"] = swivel.into();
        w
    };
    let i2 = |b: f64| m2 * (4.0 * b * b + r * r) / 12.0;
    let (i_s, i_w) = (m1 * r * r / 2.0, m1 * (3.0 * r * r + t * t) / 12.0);
    let explicit = kappa(&written(b, i2(b), i_s, i_w, b), "explicit");
    assert!(
        (follows.0 - explicit.0).abs() <= 1e-12 * explicit.0,
        "{follows:?} vs {explicit:?}"
    );
    assert!(
        (follows.1 - explicit.1).abs() <= 1e-12 * explicit.1.abs(),
        "{follows:?} vs {explicit:?}"
    );
    // The values the template used to write (frozen at b = 0.02, swivel 0.019).
    let frozen = kappa(&written(0.02, i2(0.02), i_s, i_w, 0.019), "frozen");
    assert!(
        (follows.0 - frozen.0).abs() > 1e-6 * frozen.0,
        "{follows:?} vs {frozen:?}"
    );
}

/// Every way `init` can fail to write its target exits 2 with one line
/// that names the target (not the temporary file beside it) and why
/// (issue 18 item 10): a directory where nothing can be created (`/proc`),
/// a directory, a FIFO, a dangling link at the target, a missing directory.
#[test]
fn init_failures_name_the_target_and_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir(d.join("taken.json")).unwrap();
    let fifo = d.join("pipe.json");
    assert!(
        std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    std::os::unix::fs::symlink(d.join("gone/x.json"), d.join("dangling.json")).unwrap();
    let cases: [(std::path::PathBuf, &str); 5] = [
        ("/proc/nope.json".into(), "cannot write /proc/nope.json: "),
        (d.join("taken.json"), "is a directory"),
        (fifo.clone(), "is not a regular file"),
        (d.join("dangling.json"), "is a symbolic link to nothing"),
        (d.join("missing/x.json"), "does not exist (create it first)"),
    ];
    for (target, want) in cases {
        let t = target.to_str().unwrap();
        let o = run(&["init", t, "--force"]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{t}: {err}");
        assert_eq!(err.lines().count(), 1, "{t}: {err}");
        assert!(err.contains(want), "{t}: {err}");
        // Not the temporary file beside it (`.NAME.PID.tmp`), no OS number.
        assert!(
            !err.contains(".tmp ") && !err.ends_with(".tmp\n"),
            "{t}: {err}"
        );
        assert!(!err.contains("os error"), "{t}: {err}");
        if !t.starts_with("/proc") {
            let shown = if want.starts_with("does not") {
                d.join("missing")
            } else {
                target.clone()
            };
            assert!(err.contains(shown.to_str().unwrap()), "{t}: {err}");
        }
    }
    // Nothing was created or replaced.
    assert!(d.join("taken.json").is_dir());
    assert!(!d.join("missing").exists() && !d.join("gone").exists());
    use std::os::unix::fs::FileTypeExt;
    assert!(std::fs::metadata(&fifo).unwrap().file_type().is_fifo());
}

/// The limits in `--help` are the ones the checks enforce (issue 19 item 5:
/// written from the constants, not typed again).
#[test]
fn help_limits_are_the_enforced_constants() {
    use isocaster::model::{LENGTH_RANGE, MASS_RANGE};
    use isocaster::spec::{MAX_POPULATION, MAX_RESTARTS, MAX_SAMPLES, MAX_WHEELS};
    let top = crate::common::stdout(&crate::common::run(&["--help"]));
    for want in [
        format!("2-{MAX_WHEELS} wheels"),
        format!("up to {MAX_SAMPLES} samples"),
        format!("{MAX_RESTARTS} restarts"),
        format!("{MAX_POPULATION} particles"),
        format!("files up to {} MiB", isocaster::input::MAX_FILE_BYTES >> 20),
        format!("lengths in [{:e}, {}] m", LENGTH_RANGE[0], LENGTH_RANGE[1]),
        format!("masses in [{:e}, {:e}] kg", MASS_RANGE[0], MASS_RANGE[1]),
        "1e9 iterations".to_string(),
    ] {
        assert!(top.contains(&want), "--help lacks {want:?}:\n{top}");
    }
    let opt = crate::common::stdout(&crate::common::run(&["optimize", "--help"]));
    for want in [
        format!("solver.restarts <= {MAX_RESTARTS}"),
        format!("solver.population <= {MAX_POPULATION}"),
        "solver.iterations <= 1e9".to_string(),
    ] {
        assert!(
            opt.contains(&want),
            "optimize --help lacks {want:?}:\n{opt}"
        );
    }
}

//! The JSON that the commands print or write, as test-side types with
//! unknown keys denied, so that a key added, renamed or dropped without the
//! tests (and docs/FILES.md) noticing fails here. `parse` reads through
//! `serde_path_to_error`, so a failure names the key.
//!
//! Covered: `evaluate --json` (and a result's `result.evaluation`),
//! `compare --json`, `motors --json`, `sweep --json`, `simulate --json`,
//! `reproduce --json`, `pareto --json` and `result.json` (its problem part
//! and `result` block through the library's strict `DesignFile`, its
//! evaluation through [`Evaluation`]).

#![allow(dead_code)] // fields are read by some tests only; all are checked by serde

use serde::Deserialize;
use serde::de::DeserializeOwned;

/// `text` as a `T`, naming the offending key on failure.
#[track_caller]
pub fn parse<T: DeserializeOwned>(what: &str, text: &str) -> T {
    let de = &mut serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize(de).unwrap_or_else(|e| panic!("{what}: {e}"))
}

/// [`parse`] of a value already read.
#[track_caller]
pub fn parse_value<T: DeserializeOwned>(what: &str, v: &serde_json::Value) -> T {
    parse(what, &v.to_string())
}

// ------------------------------------------------------------- evaluate --

/// `isocaster evaluate --json`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Evaluation {
    pub name: String,
    /// `"physical"`; absent for the thesis's model.
    pub model: Option<String>,
    pub physical: Option<PhysicalBodies>,
    pub wheels: Wheels,
    pub design: Design,
    pub metrics: Metrics,
    pub sizing: Option<Sizing>,
    pub stability_margin: f64,
    pub footprint: Option<Footprint>,
    pub acceleration: Option<Acceleration>,
    pub constraints: Vec<Constraint>,
    pub tightest_constraint: Option<String>,
    pub feasible: bool,
    pub cases: Option<Vec<Case>>,
    /// `evaluate --json` only (not in results): `Lambda_aug` at the worst
    /// sample and at `--steering-deg` configurations.
    pub lambda_aug: Option<LambdaReport>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LambdaReport {
    pub worst: LambdaAt,
    pub at: Vec<LambdaAt>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LambdaAt {
    pub phi_rad: Vec<f64>,
    pub matrix: [[f64; 3]; 3],
}

/// `footprint` (SPEC 11.1), with a `geometry` block.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Footprint {
    pub swept_radius: f64,
    pub clearance: f64,
    pub edge_distance_min: Option<f64>,
    pub axis_spacing_min: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhysicalBodies {
    pub bodies: Vec<Body>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    pub body: String,
    pub per_caster: bool,
    pub mass_along: f64,
    pub mass_across: f64,
    pub yaw_inertia: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wheels {
    pub count: usize,
    pub angles_deg: Vec<f64>,
}

/// The design parameters [m, kg]; `m3` only in the thesis's model.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Design {
    pub b: f64,
    pub r: f64,
    pub h: f64,
    pub t: f64,
    pub w: f64,
    pub m1: f64,
    pub m2: f64,
    pub m3: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Metrics {
    pub metric: String,
    pub steering: String,
    pub kappa_max: f64,
    pub kappa_mean: f64,
    pub kappa_min: f64,
    pub objective: f64,
    pub worst_angle_deg: f64,
    pub constant: bool,
    pub lambda_w_aug: f64,
    pub samples: Vec<Sample>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sample {
    pub angle_rad: f64,
    pub kappa: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sizing {
    pub total_mass: f64,
    pub load_mass: f64,
    pub weight: f64,
    pub drive: MotorSizing,
    pub steer: MotorSizing,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorSizing {
    pub force: f64,
    pub wheel_torque: f64,
    pub acceleration_torque: f64,
    pub inertia: f64,
    pub gear_ratio: f64,
    pub efficiency: f64,
    pub safety_factor: f64,
    pub motor_torque_before_safety: f64,
    pub motor_torque: f64,
    pub motor_peak_torque: f64,
    pub wheel_speed_rpm: f64,
    pub motor_speed_rpm: f64,
    pub motor_power: f64,
    pub motor_peak_power: f64,
    pub rating: Option<Rating>,
    /// Physical model: the rotor's inertia reflected to the wheel.
    pub reflected_inertia: Option<f64>,
    /// Physical model: the torque that accelerates the rotor.
    pub rotor_torque: Option<f64>,
    /// Catalogue motor: its torque-speed line.
    pub line: Option<SpeedLine>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rating {
    pub rated_torque: f64,
    pub peak_torque: Option<f64>,
    pub max_speed_rpm: f64,
    pub rotor_inertia: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedLine {
    pub free_speed_rpm: f64,
    pub stall_torque: f64,
    pub stall_current: f64,
    pub free_current: f64,
    pub voltage: f64,
    pub torque_constant: f64,
    pub current_limit: Option<f64>,
    pub continuous_current: Option<f64>,
    pub rotor_inertia_given: bool,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Acceleration {
    pub linear_min: f64,
    pub angular_min: f64,
    pub linear_along: f64,
    pub tip_over: Option<f64>,
    pub linear_max: f64,
    pub tip_ratio: Option<f64>,
    pub slip_ratio: f64,
    pub safe: f64,
}

/// One entry of `evaluate --json`'s `cases` (SPEC 11.4).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    pub name: String,
    pub metrics: Metrics,
    pub acceleration: Option<Acceleration>,
    pub sizing: Option<Sizing>,
    pub constraints: Vec<Constraint>,
    pub feasible: bool,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Constraint {
    pub name: String,
    pub value: f64,
    pub satisfied: bool,
    /// The deciding load case (SPEC 11.4).
    pub case: Option<String>,
}

// -------------------------------------------------------------- compare --

/// One row of `isocaster compare --json` (a list in rank order).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CompareRow {
    pub rank: usize,
    pub file: String,
    pub name: String,
    pub model: String,
    pub metric: String,
    pub wheels: usize,
    pub angles_deg: Vec<f64>,
    pub b: f64,
    pub r: f64,
    pub h: f64,
    pub t: f64,
    pub w: f64,
    pub m1: f64,
    pub m2: f64,
    pub m3: Option<f64>,
    pub kappa_max: f64,
    pub kappa_mean: f64,
    pub objective: f64,
    pub objective_delta: Option<f64>,
    pub objective_delta_pct: Option<f64>,
    pub drive_motor_torque: Option<f64>,
    pub drive_motor_peak_torque: Option<f64>,
    pub drive_motor_speed_rpm: Option<f64>,
    pub drive_motor_power: Option<f64>,
    pub steer_motor_torque: Option<f64>,
    pub steer_motor_peak_torque: Option<f64>,
    pub steer_motor_speed_rpm: Option<f64>,
    pub steer_motor_power: Option<f64>,
    pub stability_margin: f64,
    pub tightest_constraint: Option<String>,
    pub tightest_value: Option<f64>,
    pub feasible: bool,
}

// --------------------------------------------------------------- motors --

/// `isocaster motors --json`: the motor sheet.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorSheet {
    pub name: String,
    pub wheels: usize,
    pub design: Design,
    /// The file's sizing block, as the library reads it (strict).
    pub sizing: isocaster::sizing::SizingSpec,
    pub load: Load,
    pub motors: Vec<MotorRow>,
    pub constraints: Vec<Constraint>,
    pub checks: Vec<Check>,
    pub feasible: bool,
}

/// One line of the sheet's constraint table (`motors::Check`).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Check {
    pub name: String,
    pub what: String,
    pub value: f64,
    pub limit: Option<f64>,
    pub g: f64,
    pub margin_pct: f64,
    pub status: String,
    /// With load cases, the case that decides it.
    #[serde(default)]
    pub case: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Load {
    pub load_sharing: String,
    pub total_mass_kg: f64,
    pub load_per_wheel_kg: f64,
    pub weight_n: f64,
    /// The payload the motor rows are sized for [kg].
    pub payload_kg: f64,
    /// With load cases, the case the motor rows are sized for.
    pub load_case: Option<String>,
}

/// One motor of the sheet; the same columns as `motors.csv`
/// (`motors::CSV_COLUMNS`, catalogue columns when a catalogue motor).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorRow {
    pub motor: String,
    pub load_per_wheel_kg: f64,
    pub weight_n: f64,
    pub force_n: f64,
    pub wheel_torque_nm: f64,
    pub gear_stages: Vec<f64>,
    pub gear_ratio: f64,
    pub efficiency: f64,
    pub safety_factor: f64,
    pub motor_torque_before_safety_nm: f64,
    pub motor_torque_nm: f64,
    pub acceleration_torque_nm: f64,
    pub rotor_torque_nm: Option<f64>,
    pub reflected_inertia_kgm2: Option<f64>,
    pub motor_peak_torque_nm: f64,
    pub motor_speed_rpm: f64,
    pub motor_power_w: f64,
    pub motor_peak_power_w: f64,
    pub rated_torque_nm: Option<f64>,
    pub peak_torque_nm: Option<f64>,
    pub max_speed_rpm: Option<f64>,
    pub torque_margin_pct: Option<f64>,
    pub peak_torque_margin_pct: Option<f64>,
    pub speed_margin_pct: Option<f64>,
    pub pass: String,
    /// A catalogue motor: its columns (`motors::CATALOGUE_COLUMNS`).
    pub catalogue: Option<CatalogueColumns>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CatalogueColumns {
    pub part: String,
    pub source: String,
    pub voltage_v: f64,
    pub free_speed_rpm: f64,
    pub stall_torque_nm: f64,
    pub torque_constant_nm_per_a: f64,
    pub current_limit_a: Option<f64>,
    pub continuous_current_a: Option<f64>,
    pub current_limit_torque_nm: Option<f64>,
    pub current_limit_margin_pct: Option<f64>,
    pub continuous_point_current_a: f64,
    pub peak_point_current_a: f64,
    pub line_speed_rpm: f64,
    pub line_speed_margin_pct: f64,
    pub rotor_inertia_kgm2: Option<f64>,
    pub rotor_inertia_given: bool,
    pub reflected_inertia_kgm2: Option<f64>,
}

// ---------------------------------------------------------------- sweep --

/// `isocaster sweep --json`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sweep {
    pub name: String,
    pub metric: String,
    pub x: SweepAxis,
    pub y: Option<SweepAxis>,
    pub constrained: bool,
    pub points: Vec<SweepPoint>,
    /// Index of the best point.
    pub best: Option<usize>,
    pub no_effect: bool,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepAxis {
    pub name: String,
    pub min: f64,
    pub max: f64,
    pub steps: usize,
    pub unit: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepPoint {
    pub x: f64,
    pub y: Option<f64>,
    pub value: f64,
    pub kappa_max: f64,
    pub kappa_mean: f64,
    pub objective: f64,
    pub kinematic: f64,
    pub stability_margin: f64,
    pub feasible: bool,
    pub tightest_constraint: Option<String>,
}

// ------------------------------------------------------------- simulate --

/// `isocaster simulate --json`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Simulation {
    pub name: String,
    pub twist: [f64; 3],
    pub duration: f64,
    pub steps: usize,
    pub wheels: Vec<SimWheel>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimWheel {
    pub wheel: usize,
    pub beta_deg: f64,
    pub initial_deg: f64,
    pub final_deg: f64,
    pub final_rad: f64,
    pub final_rho_rad: f64,
}

// ------------------------------------------------------------ reproduce --

/// One entry of `isocaster reproduce --json`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReproduceEntry {
    pub id: String,
    pub title: String,
    pub files: Vec<String>,
    pub claim: String,
    pub computed: String,
    pub verdict: String,
    pub why: String,
    pub numbers: Vec<(String, f64)>,
    pub extra: String,
}

// ---------------------------------------------------------- result.json --

/// `result.json` of `optimize` (and the point files of `pareto`): the
/// problem part and the `result` block read by the library's strict
/// `DesignFile`, the evaluation inside as an [`Evaluation`].
#[track_caller]
pub fn result_file(what: &str, text: &str) -> (isocaster::spec::DesignFile, Evaluation) {
    let file: isocaster::spec::DesignFile = parse(what, text);
    let result = file
        .result
        .as_ref()
        .unwrap_or_else(|| panic!("{what}: no result block"));
    let ev = parse_value(&format!("{what}: result.evaluation"), &result.evaluation);
    (file, ev)
}

// --------------------------------------------------------------- pareto --

/// `isocaster pareto --json`: the front.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Front {
    pub objectives: [String; 2],
    pub interrupted: bool,
    pub points: Vec<FrontPoint>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrontPoint {
    pub point: usize,
    /// Objective A and B.
    pub a: f64,
    pub b: f64,
    /// The bound on B of this point; `None` at the two ends.
    pub epsilon: Option<f64>,
    pub feasible: bool,
    pub dominated: bool,
    pub file: String,
    pub variables: std::collections::BTreeMap<String, f64>,
}

// ---------------------------------------------------------------- tests --

use crate::common::*;

fn json_of(args: &[&str]) -> String {
    let o = run(args);
    assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
    stdout(&o)
}

fn shipped(dir: &str) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(root().join(dir))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .map(|p| {
            p.strip_prefix(root())
                .unwrap()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    v.sort();
    v
}

/// `evaluate --json` of every shipped problem, and `motors --json` of every
/// one with a sizing block, read strictly.
#[test]
fn evaluate_and_motors_json_of_every_shipped_problem() {
    for p in shipped("problems") {
        let ev: Evaluation = parse(&p, &json_of(&["evaluate", &p, "--json"]));
        assert!(!ev.metrics.samples.is_empty(), "{p}");
        assert_eq!(ev.wheels.angles_deg.len(), ev.wheels.count, "{p}");
        assert_eq!(ev.model.is_some(), ev.physical.is_some(), "{p}");
        if ev.sizing.is_some() {
            let m: MotorSheet = parse(&p, &json_of(&["motors", &p, "--json"]));
            assert_eq!(m.motors.len(), 2, "{p}");
            assert_eq!(m.wheels, ev.wheels.count, "{p}");
        }
    }
}

/// `motors --json`'s `checks` are the Markdown sheet's constraint table:
/// the base's capability (the acceleration the motors reach, tipping) with
/// the motors' ratings, each value the one the evaluation measured, each
/// `g` the constraint's and each margin `-100 g`.
#[test]
fn motors_json_checks_carry_the_capability_margins() {
    let file = root().join("results/gear-ratio/result.json");
    let file = file.to_str().unwrap();
    let m: MotorSheet = parse(file, &json_of(&["motors", file, "--json"]));
    let md = json_of(&["motors", file]);
    let result: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(file).unwrap()).unwrap();
    let acc = &result["result"]["evaluation"]["acceleration"];
    let names: Vec<&str> = m.checks.iter().map(|c| c.name.as_str()).collect();
    assert!(
        names.contains(&"acceleration") && names.contains(&"tip_over"),
        "{names:?}"
    );
    for c in &m.checks {
        let g = m
            .constraints
            .iter()
            .find(|k| k.name == c.name)
            .unwrap()
            .value;
        assert_eq!(c.g, g, "{}", c.name);
        // serde_json reads floats to within an ulp, not always exactly.
        let pct = -100.0 * c.g;
        assert!((c.margin_pct - pct).abs() <= 1e-14 * pct.abs(), "{c:?}");
        assert_eq!(
            c.status,
            if c.margin_pct < 10.0 { "tight" } else { "ok" },
            "{}",
            c.name
        );
        let row = md
            .lines()
            .find(|l| l.starts_with(&format!("| {} | {} |", c.name, c.what)))
            .unwrap_or_else(|| panic!("{} not in the Markdown table:\n{md}", c.name));
        assert!(
            row.contains(&format!("{:+.1} %", c.margin_pct)),
            "{row} vs {c:?}"
        );
        let measured = match c.name.as_str() {
            "acceleration" => Some(acc["linear_min"].as_f64().unwrap()),
            "tip_over" => Some(acc["tip_over"].as_f64().unwrap()),
            _ => None,
        };
        if let Some(v) = measured {
            assert_eq!(c.limit, Some(1.0), "{}", c.name);
            assert!(
                (c.value - v).abs() <= 1e-12 * v,
                "{}: {} vs {v}",
                c.name,
                c.value
            );
        }
    }
}

/// With load cases the motor sheet sizes the motors for the heaviest case,
/// not the case that decides the objective (SPEC 11.4): its motor rows are
/// the largest requirements over the cases that `evaluate --json` reports,
/// its payload is that case's, and each check names the case that
/// `evaluate` says decides it, with that case's `g`.
#[test]
fn motor_sheet_with_load_cases_sizes_for_the_heaviest_case() {
    let src = root().join("results/mobile-manipulator/result.json");
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(src).unwrap()).unwrap();
    // The light case decides the objective (under `full` a payload far
    // out raises the rotational inertia, so it is not the heaviest one
    // that decides); the heavy one sits at the centre.
    v["load_cases"] = serde_json::json!([
        { "name": "reaching | out", "payload": 9.5, "com": [0.5, 0.05], "com_height": 0.8, "yaw_inertia": 4.0 },
        { "name": "heavy", "payload": 18.5, "com": [0.02, 0.0], "com_height": 0.45 },
        { "name": "empty", "payload": 0.0 }
    ]);
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("cases.json");
    std::fs::write(&file, v.to_string()).unwrap();
    let file = file.to_str().unwrap();
    let m: MotorSheet = parse(file, &json_of(&["motors", file, "--json"]));
    let e: serde_json::Value =
        serde_json::from_str(&json_of(&["evaluate", file, "--json"])).unwrap();
    let cases = e["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 3);
    assert_eq!(m.load.load_case.as_deref(), Some("heavy"));
    assert_eq!(m.load.payload_kg, 18.5);
    let heavy = &cases[1]["sizing"];
    assert_eq!(m.load.total_mass_kg, heavy["total_mass"].as_f64().unwrap());
    for (row, key) in m.motors.iter().zip(["drive", "steer"]) {
        assert_eq!(row.motor, key);
        for (col, field) in [
            (row.motor_torque_nm, "motor_torque"),
            (row.motor_peak_torque_nm, "motor_peak_torque"),
            (row.motor_power_w, "motor_power"),
        ] {
            let worst = cases
                .iter()
                .map(|c| c["sizing"][key][field].as_f64().unwrap())
                .fold(f64::NEG_INFINITY, f64::max);
            assert_eq!(col, worst, "{key}.{field}");
        }
    }
    // The objective is decided elsewhere: the top-level sizing of
    // `evaluate` is not the heaviest case's.
    assert_ne!(e["sizing"]["total_mass"], heavy["total_mass"]);
    let top = e["constraints"].as_array().unwrap();
    assert!(!m.checks.is_empty());
    let mut deciders = std::collections::BTreeSet::new();
    for c in &m.checks {
        let t = top.iter().find(|t| t["name"] == c.name.as_str()).unwrap();
        assert_eq!(c.case.as_deref(), t["case"].as_str(), "{}", c.name);
        assert_eq!(c.g, t["value"].as_f64().unwrap(), "{}", c.name);
        deciders.insert(c.case.clone().unwrap());
    }
    assert!(deciders.len() >= 2, "{deciders:?}");
    let md = json_of(&["motors", file]);
    assert!(
        md.contains("Sized for load case \"heavy\", the heaviest of the 3 cases (payload 18.5 kg)"),
        "{md}"
    );
    assert!(md.contains("payload 18.5 kg; load sharing"), "{md}");
    // A case name with a table's `|` stays in its cell.
    assert!(md.contains("| reaching \\| out |"), "{md}");
}

/// Every committed `result.json` and Pareto point file, read strictly.
#[test]
fn committed_result_files_parse_strictly() {
    let mut n = 0;
    for dir in std::fs::read_dir(root().join("results")).unwrap() {
        let dir = dir.unwrap().path();
        if !dir.is_dir() {
            continue;
        }
        for e in std::fs::read_dir(&dir).unwrap() {
            let f = e.unwrap().path();
            let name = f.file_name().unwrap().to_string_lossy().into_owned();
            if name == "result.json" || (name.starts_with("point-") && name.ends_with(".json")) {
                let text = std::fs::read_to_string(&f).unwrap();
                let (file, ev) = result_file(&f.display().to_string(), &text);
                assert_eq!(file.design.b, ev.design.b, "{}", f.display());
                n += 1;
            }
        }
    }
    assert!(n >= 10, "{n} result files");
}

/// `compare`, `sweep` (one and two axes), `simulate`, `pareto`,
/// `reproduce` and `optimize --json`, read strictly.
#[test]
fn every_other_json_output_parses_strictly() {
    let t = tempfile::tempdir().unwrap();
    let out = |s: &str| t.path().join(s).to_string_lossy().into_owned();
    let rows: Vec<CompareRow> = parse(
        "compare",
        &json_of(&[
            "compare",
            "problems/thesis-design.json",
            "problems/thesis-appendix-a.json",
            "problems/xr4000.json",
            "problems/catalogue-motors.json",
            "--json",
        ]),
    );
    assert_eq!(
        rows.iter().map(|r| r.rank).collect::<Vec<_>>(),
        [1, 2, 3, 4]
    );
    let sw: Sweep = parse(
        "sweep",
        &json_of(&[
            "sweep",
            "problems/thesis-four-wheel.json",
            "--x",
            "b:0.01:0.1:3",
            "-q",
            "-o",
            &out("s1"),
            "--json",
        ]),
    );
    assert_eq!((sw.points.len(), sw.x.unit.as_str()), (3, "m"));
    let sw: Sweep = parse(
        "sweep 2d",
        &json_of(&[
            "sweep",
            "problems/thesis-four-wheel.json",
            "--x",
            "b:0.01:0.1:3",
            "--y",
            "m3:10:50:2",
            "-q",
            "-o",
            &out("s2"),
            "--json",
        ]),
    );
    assert_eq!(sw.points.len(), 6);
    assert!(sw.y.is_some() && sw.points.iter().all(|p| p.y.is_some()));
    let sim: Simulation = parse(
        "simulate",
        &json_of(&[
            "simulate",
            "problems/thesis-design.json",
            "--twist",
            "0.5,0,0",
            "--time",
            "0.1",
            "-o",
            &out("sim"),
            "--json",
        ]),
    );
    assert_eq!(sim.wheels.len(), 4);
    let front: Front = parse(
        "pareto",
        &json_of(&[
            "pareto",
            "problems/pareto-isotropy-torque.json",
            "--objectives",
            "translational,motor_torque",
            "--points",
            "3",
            "-q",
            "-o",
            &out("par"),
            "--json",
        ]),
    );
    assert_eq!(front.points.len(), 3);
    let entries: Vec<ReproduceEntry> = parse(
        "reproduce",
        &json_of(&["reproduce", "-q", "-o", &out("rep"), "--json"]),
    );
    assert!(entries.len() > 20);
    let text = json_of(&[
        "optimize",
        "problems/thesis-four-wheel.json",
        "-q",
        "--threads",
        "1",
        "-o",
        &out("opt"),
        "--json",
    ]);
    let (_, ev) = result_file("optimize --json", &text);
    assert!(ev.feasible);
    let written = std::fs::read_to_string(t.path().join("opt/result.json")).unwrap();
    result_file("result.json", &written);
}

/// A `result.json` (or Pareto point file) checked by [`result_file`], as a
/// value for the tests that look at single keys.
#[track_caller]
pub fn read_result(p: &std::path::Path) -> serde_json::Value {
    let text = std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    result_file(&p.display().to_string(), &text);
    serde_json::from_str(&text).unwrap()
}

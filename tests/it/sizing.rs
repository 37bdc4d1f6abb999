//! Motor sizing (SPEC 3), constraints, the stability margin (SPEC 4) and the
//! motor specification sheets.

use std::f64::consts::{PI, TAU};

use isocaster::CasterParams;
use isocaster::constraint::{ConstraintKind, Constraints};
use isocaster::model::polar_angles;
use isocaster::motors;
use isocaster::sizing::{self, LoadSharing, MotorRating, SizingSpec, size};
use isocaster::stability::{
    convex_hull, largest_gap, signed_distance, stability_margin, stability_margin_reference,
};
use proptest::prelude::*;
use serde_json::{Value, json};

use crate::golden::appendix_a as A;

fn problem() -> Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/problems/thesis-appendix-a.json"
    );
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// The thesis's design and sizing inputs (problems/thesis-appendix-a.json).
fn thesis() -> (CasterParams, SizingSpec) {
    let v = problem();
    let p: CasterParams = serde_json::from_value(v["design"].clone()).unwrap();
    let s: SizingSpec = serde_json::from_value(v["sizing"].clone()).unwrap();
    s.validate().unwrap();
    p.check().unwrap();
    (p, s)
}

#[track_caller]
fn rel(actual: f64, expected: f64, tol: f64) {
    let scale = expected.abs().max(1e-300);
    assert!(
        ((actual - expected) / scale).abs() <= tol,
        "got {actual}, expected {expected} (rel tol {tol})"
    );
}

fn power(t: f64, rpm: f64) -> f64 {
    t * rpm * TAU / 60.0
}

// ---------------------------------------------------------------- sizing --

#[test]
fn thesis_appendix_a_numbers() {
    let (p, s) = thesis();
    let z = size(&p, 4, &s);
    rel(z.load_mass, 100.0, 1e-12);
    rel(z.weight, A::WEIGHT, 1e-12);

    let d = &z.drive;
    rel(d.force, A::F_ROLL, 1e-12);
    rel(d.wheel_torque, A::T_ROLL, 1e-12);
    rel(d.gear_ratio, A::DRIVE_RATIO, 1e-12);
    rel(
        d.motor_torque_before_safety,
        A::DRIVE_MOTOR_TORQUE_BEFORE_SAFETY,
        1e-12,
    );
    rel(d.motor_torque, A::DRIVE_MOTOR_TORQUE, 1e-12);
    rel(d.motor_peak_torque, d.motor_torque, 1e-12); // no acceleration
    rel(d.acceleration_torque, 0.0, 0.0);
    rel(d.motor_speed_rpm, 60.0 * 1.2 / (TAU * 0.0625) * 12.0, 1e-12);
    rel(d.motor_speed_rpm, A::DRIVE_RPM, 0.05 / A::DRIVE_RPM);
    rel(
        d.motor_power,
        power(d.motor_torque, d.motor_speed_rpm),
        1e-12,
    );

    let st = &z.steer;
    rel(st.force, A::F_STEER, 1e-12);
    rel(st.wheel_torque, A::T_STEER, 1e-12);
    rel(st.gear_ratio, A::STEER_RATIO, 1e-12);
    rel(st.motor_torque, A::STEER_MOTOR_TORQUE, 1e-12);
    rel(st.motor_torque_before_safety, st.motor_torque, 1e-12); // SF 1
    rel(st.motor_speed_rpm, A::STEER_RPM, 1e-12);
    rel(st.motor_power, power(st.motor_torque, A::STEER_RPM), 1e-12);
    rel(st.motor_peak_power, st.motor_power, 1e-12);
}

#[test]
fn equal_sharing_with_link_masses() {
    let (p, mut s) = thesis();
    s.load_sharing = LoadSharing::Equal;
    s.include_link_masses = true;
    s.g = 9.81;
    s.steer.swivel_distance = None; // defaults to b = 0.02
    let z = size(&p, 4, &s);
    // m_total = 100 + 4 (1 + 3 + 50) = 316 kg, 79 kg per wheel.
    rel(z.total_mass, 316.0, 1e-12);
    rel(z.load_mass, 79.0, 1e-12);
    rel(z.weight, 774.99, 1e-12);
    rel(z.drive.force, 61.9992, 1e-12);
    rel(z.drive.wheel_torque, 3.87495, 1e-12);
    rel(z.drive.motor_torque, 0.645_825, 1e-12);
    rel(z.steer.force, 619.992, 1e-12);
    rel(z.steer.wheel_torque, 12.39984, 1e-12);
    rel(z.steer.motor_torque, 0.165_331_2, 1e-12);

    // Without link masses, equal: 25 kg per wheel (the thesis's prose).
    s.include_link_masses = false;
    let z = size(&p, 4, &s);
    rel(z.load_mass, 25.0, 1e-12);
    // Single with link masses: the whole 316 kg.
    s.include_link_masses = true;
    s.load_sharing = LoadSharing::Single;
    rel(size(&p, 4, &s).load_mass, 316.0, 1e-12);
}

#[test]
fn defaults_of_the_sizing_block() {
    let s: SizingSpec = serde_json::from_value(json!({
        "payload": 100.0,
        "drive": { "rolling_coefficient": 0.08, "v_max": 1.2, "stages": [4, 3] },
        "steer": { "friction_coefficient": 0.8, "turn_rate": 0.5, "stages": [1.5, 50] }
    }))
    .unwrap();
    assert_eq!(s.g, 9.81);
    assert_eq!(s.load_sharing, LoadSharing::Equal);
    assert!(s.include_link_masses);
    assert_eq!(s.drive.efficiency, 1.0);
    assert_eq!(s.drive.safety_factor, 1.0);
    assert_eq!(s.drive.acceleration, 0.0);
    assert_eq!(s.steer.efficiency, 1.0);
    assert_eq!(s.steer.safety_factor, 1.0);
    assert_eq!(s.steer.angular_acceleration, 0.0);
    assert_eq!(s.steer.swivel_distance, None);
    assert!(s.drive.motor.is_none() && s.steer.motor.is_none());
    s.validate().unwrap();
    let (p, _) = thesis();
    let z = size(&p, 4, &s);
    rel(z.steer.wheel_torque, z.steer.force * p.b, 1e-12);
    let c = sizing::constraints(Some(&z), 0.5, None);
    assert!(c.is_empty());
    assert!(c.is_feasible());
    assert_eq!(c.max_violation(), 0.0);
    assert!(c.worst().is_none());
}

#[test]
fn round_trip_and_unknown_keys() {
    let v = problem()["sizing"].clone();
    let s: SizingSpec = serde_json::from_value(v).unwrap();
    let back: SizingSpec = serde_json::from_str(&serde_json::to_string(&s).unwrap()).unwrap();
    assert_eq!(s, back);

    let mut minimal: SizingSpec = serde_json::from_value(json!({
        "payload": 1.0,
        "drive": { "rolling_coefficient": 0.08, "v_max": 1.2, "stages": [4] },
        "steer": { "friction_coefficient": 0.8, "turn_rate": 0.5, "stages": [50],
                   "angular_acceleration": 2.0,
                   "motor": { "rated_torque": 1.0, "max_speed_rpm": 3000 } }
    }))
    .unwrap();
    let text = serde_json::to_string(&minimal).unwrap();
    assert!(
        !text.contains("swivel_distance") && !text.contains("peak_torque"),
        "{text}"
    );
    assert!(!text.contains("\"acceleration\""), "{text}");
    assert_eq!(minimal, serde_json::from_str::<SizingSpec>(&text).unwrap());
    minimal.steer.swivel_distance = Some(0.019);
    let text = serde_json::to_string(&minimal).unwrap();
    assert_eq!(minimal, serde_json::from_str::<SizingSpec>(&text).unwrap());

    for bad in [
        json!({"payload": 1, "typo": 1, "drive": {"rolling_coefficient": 0.1, "v_max": 1, "stages": [1]},
               "steer": {"friction_coefficient": 0.8, "turn_rate": 0.5, "stages": [1]}}),
        json!({"payload": 1, "drive": {"rolling_coefficient": 0.1, "v_max": 1, "stages": [1], "eficiency": 1},
               "steer": {"friction_coefficient": 0.8, "turn_rate": 0.5, "stages": [1]}}),
        json!({"payload": 1, "drive": {"rolling_coefficient": 0.1, "v_max": 1, "stages": [1]},
               "steer": {"friction_coefficient": 0.8, "turn_rate": 0.5, "stages": [1],
                         "motor": {"rated_torque": 1, "max_speed_rpm": 1, "stall": 2}}}),
        json!({"payload": 1, "load_sharing": "half", "drive": {"rolling_coefficient": 0.1, "v_max": 1, "stages": [1]},
               "steer": {"friction_coefficient": 0.8, "turn_rate": 0.5, "stages": [1]}}),
        // A required key missing (`payload` is optional here: with
        // `load_cases` it must be absent; its absence otherwise is a
        // validation error, tests/bad_inputs/payload_missing.json).
        json!({"payload": 1, "drive": {"rolling_coefficient": 0.1, "v_max": 1},
               "steer": {"friction_coefficient": 0.8, "turn_rate": 0.5, "stages": [1]}}),
    ] {
        assert!(
            serde_json::from_value::<SizingSpec>(bad.clone()).is_err(),
            "{bad}"
        );
    }
}

#[test]
fn efficiency_below_one() {
    let (p, mut s) = thesis();
    s.drive.efficiency = 0.8;
    s.steer.efficiency = 0.5;
    let z = size(&p, 4, &s);
    rel(
        z.drive.motor_torque_before_safety,
        A::T_ROLL / (A::DRIVE_RATIO * 0.8),
        1e-12,
    );
    rel(
        z.drive.motor_torque,
        A::T_ROLL / (A::DRIVE_RATIO * 0.8) * 2.0,
        1e-12,
    );
    rel(z.drive.motor_torque, 1.020_833_333_333, 1e-11);
    rel(
        z.steer.motor_torque,
        A::T_STEER / (A::STEER_RATIO * 0.5),
        1e-12,
    );
    // Speed does not depend on efficiency.
    rel(
        z.drive.motor_speed_rpm,
        60.0 * 1.2 / (TAU * 0.0625) * 12.0,
        1e-12,
    );
    rel(
        z.drive.motor_power,
        power(z.drive.motor_torque, z.drive.motor_speed_rpm),
        1e-12,
    );
}

#[test]
fn acceleration_terms() {
    let (p, mut s) = thesis();
    s.drive.acceleration = 0.5;
    s.steer.angular_acceleration = 10.0;
    let z = size(&p, 4, &s);

    // Drive: m_load a r = 100 0.5 0.0625 = 3.125; I_spin = m1 r^2 / 2 =
    // 0.001953125, I_spin a / r = 0.015625; T_acc = 3.140625.
    let d = &z.drive;
    rel(d.inertia, 0.001_953_125, 1e-12);
    rel(d.acceleration_torque, 3.140_625, 1e-12);
    rel(
        d.motor_peak_torque,
        (A::T_ROLL + 3.140_625) / A::DRIVE_RATIO * 2.0,
        1e-12,
    );
    rel(d.motor_peak_torque, 1.340_104_166_666_7, 1e-12);
    rel(d.motor_torque, A::DRIVE_MOTOR_TORQUE, 1e-12); // continuous unchanged
    rel(
        d.motor_peak_power,
        power(d.motor_peak_torque, d.motor_speed_rpm),
        1e-12,
    );

    // Steer: I1 = m1 (3 r^2 + t^2) / 12 = 0.0010515625, m1 b^2 = 0.0004,
    // I2 = m2 (4 b^2 + r^2) / 12 = 0.0013765625; J = 0.002828125.
    let st = &z.steer;
    rel(st.inertia, 0.002_828_125, 1e-12);
    rel(st.acceleration_torque, 0.028_281_25, 1e-12);
    rel(
        st.motor_peak_torque,
        (A::T_STEER + 0.028_281_25) / A::STEER_RATIO,
        1e-12,
    );
    rel(st.motor_peak_torque, 0.198_990_416_666_7, 1e-12);
    rel(st.motor_torque, A::STEER_MOTOR_TORQUE, 1e-12);

    // With equal sharing the accelerated mass is the wheel's share.
    s.load_sharing = LoadSharing::Equal;
    let z = size(&p, 4, &s);
    rel(
        z.drive.acceleration_torque,
        25.0 * 0.5 * 0.0625 + 0.015_625,
        1e-12,
    );
}

#[test]
fn sizing_scales_with_wheel_count_only_when_equal() {
    let (p, mut s) = thesis();
    let a = size(&p, 3, &s);
    let b = size(&p, 6, &s);
    assert_eq!(a, b); // single, no link masses: N is irrelevant
    s.load_sharing = LoadSharing::Equal;
    rel(size(&p, 3, &s).load_mass, 100.0 / 3.0, 1e-12);
    rel(size(&p, 0, &s).load_mass, 100.0, 1e-12); // 0 treated as 1
}

// ----------------------------------------------------------- constraints --

#[test]
fn constraint_values_thesis() {
    let (p, s) = thesis();
    let z = size(&p, 4, &s);
    let margin = stability_margin(&p, &polar_angles(4));
    let c = sizing::constraints(Some(&z), margin, Some(0.25));
    assert_eq!(c.len(), 7);
    let n_drive = 60.0 * 1.2 / (TAU * 0.0625) * 12.0;
    rel(
        c.get(ConstraintKind::DriveTorque).unwrap(),
        A::DRIVE_MOTOR_TORQUE / 1.27 - 1.0,
        1e-12,
    );
    rel(
        c.get(ConstraintKind::DrivePeakTorque).unwrap(),
        A::DRIVE_MOTOR_TORQUE / 3.82 - 1.0,
        1e-12,
    );
    rel(
        c.get(ConstraintKind::DriveSpeed).unwrap(),
        n_drive / 3000.0 - 1.0,
        1e-12,
    );
    rel(
        c.get(ConstraintKind::SteerTorque).unwrap(),
        A::STEER_MOTOR_TORQUE / 1.27 - 1.0,
        1e-12,
    );
    rel(
        c.get(ConstraintKind::SteerPeakTorque).unwrap(),
        A::STEER_MOTOR_TORQUE / 3.82 - 1.0,
        1e-12,
    );
    rel(
        c.get(ConstraintKind::SteerSpeed).unwrap(),
        A::STEER_RPM / 3000.0 - 1.0,
        1e-12,
    );
    let m = 1.0 / 2f64.sqrt() - 0.02 / 0.325;
    rel(margin, m, 1e-12);
    rel(
        c.get(ConstraintKind::StabilityMargin).unwrap(),
        (0.25 - m) / 0.25,
        1e-12,
    );
    assert!(c.is_feasible());
    assert_eq!(c.max_violation(), 0.0);
    // The tightest: steer speed -0.25 vs drive speed -0.2666 vs drive torque -0.357.
    let (k, g) = c.worst().unwrap();
    assert_eq!(k, ConstraintKind::SteerSpeed);
    rel(g, -0.25, 1e-12);

    let names: Vec<&str> = c.iter().map(|(k, _)| k.name()).collect();
    assert_eq!(
        names,
        [
            "drive_torque",
            "drive_peak_torque",
            "drive_speed",
            "steer_torque",
            "steer_peak_torque",
            "steer_speed",
            "stability_margin"
        ]
    );
    for k in ConstraintKind::ALL {
        assert_eq!(ConstraintKind::from_name(k.name()), Some(k));
    }
    let report = c.report();
    assert_eq!(report.len(), 7);
    assert!(report.iter().all(|r| r.satisfied));
    let v = serde_json::to_value(&report).unwrap();
    assert_eq!(v[0]["name"], "drive_torque");
    assert!(v[0]["value"].is_f64());
    assert_eq!(v[0]["satisfied"], true);
}

#[test]
fn constraint_violations() {
    let (p, mut s) = thesis();
    s.drive.motor = Some(
        MotorRating {
            rated_torque: 0.5,
            peak_torque: None,
            max_speed_rpm: 2000.0,
            rotor_inertia: None,
        }
        .into(),
    );
    s.steer.motor = None;
    let z = size(&p, 4, &s);
    let c = sizing::constraints(Some(&z), 0.1, Some(0.2));
    assert_eq!(c.len(), 4);
    assert!(c.get(ConstraintKind::SteerTorque).is_none());
    let g_t = 0.816_666_666_666_7 / 0.5 - 1.0;
    rel(c.get(ConstraintKind::DriveTorque).unwrap(), g_t, 1e-12);
    // Peak rating defaults to the rated torque.
    rel(c.get(ConstraintKind::DrivePeakTorque).unwrap(), g_t, 1e-12);
    rel(c.get(ConstraintKind::StabilityMargin).unwrap(), 0.5, 1e-12);
    assert!(!c.is_feasible());
    rel(c.max_violation(), g_t, 1e-12);
    let (k, g) = c.worst().unwrap();
    assert_eq!(k, ConstraintKind::DriveTorque); // first of two equal
    rel(g, g_t, 1e-12);
    let report = c.report();
    let speed = report.iter().find(|r| r.name == "drive_speed").unwrap();
    assert!(!speed.satisfied);
    rel(
        speed.value,
        (60.0 * 1.2 / (TAU * 0.0625) * 12.0) / 2000.0 - 1.0,
        1e-12,
    );

    // The one tolerance (FEASIBILITY_TOL = 0): just above violates.
    let mut c = Constraints::new();
    c.set(ConstraintKind::SteerSpeed, Some(1e-10));
    assert!(!c.is_feasible());
    c.set(ConstraintKind::SteerSpeed, Some(-1e-10));
    assert!(c.is_feasible());
    // NaN counts as violated.
    c.set(ConstraintKind::DriveSpeed, Some(f64::NAN));
    assert!(!c.is_feasible());
    assert_eq!(c.max_violation(), f64::INFINITY);
    assert_eq!(c.worst().unwrap().0, ConstraintKind::DriveSpeed);
    c.set(ConstraintKind::DriveSpeed, None);
    assert!(c.is_feasible());
}

#[test]
fn stability_constraint_without_sizing() {
    let c = sizing::constraints(None, 0.3, None);
    assert!(c.is_empty());
    let c = sizing::constraints(None, 0.3, Some(0.25));
    assert_eq!(c.len(), 1);
    rel(c.get(ConstraintKind::StabilityMargin).unwrap(), -0.2, 1e-12);
    // margin_min <= 0 (rejected by file validation) does not divide by zero
    // and keeps the sign meaning "margin below the minimum".
    let g0 = sizing::constraints(None, 0.3, Some(0.0)).get(ConstraintKind::StabilityMargin);
    assert_eq!(g0, Some(-0.3));
    let gneg = sizing::constraints(None, -0.3, Some(-0.1))
        .get(ConstraintKind::StabilityMargin)
        .unwrap();
    assert!(gneg.is_finite() && gneg > 0.0);
}

// ------------------------------------------------------------ validation --

fn thesis_json() -> Value {
    problem()["sizing"].clone()
}

#[track_caller]
fn invalid(edit: impl FnOnce(&mut Value), key: &str) {
    let mut v = thesis_json();
    edit(&mut v);
    let s: SizingSpec = serde_json::from_value(v).unwrap();
    let (k, msg) = s.validate().expect_err("should be rejected");
    assert_eq!(k, key, "message: {msg}");
    assert!(!msg.is_empty());
}

#[test]
fn validation_names_the_key() {
    invalid(|v| v["g"] = json!(0.0), "sizing.g");
    invalid(|v| v["payload"] = json!(-1.0), "sizing.payload");
    invalid(
        |v| v["drive"]["rolling_coefficient"] = json!(0.0),
        "sizing.drive.rolling_coefficient",
    );
    invalid(
        |v| v["drive"]["rolling_coefficient"] = json!(-0.1),
        "sizing.drive.rolling_coefficient",
    );
    invalid(
        |v| v["steer"]["friction_coefficient"] = json!(-0.8),
        "sizing.steer.friction_coefficient",
    );
    invalid(|v| v["drive"]["v_max"] = json!(0.0), "sizing.drive.v_max");
    invalid(
        |v| v["steer"]["turn_rate"] = json!(0.0),
        "sizing.steer.turn_rate",
    );
    invalid(
        |v| v["drive"]["efficiency"] = json!(0.0),
        "sizing.drive.efficiency",
    );
    invalid(
        |v| v["drive"]["efficiency"] = json!(1.2),
        "sizing.drive.efficiency",
    );
    invalid(
        |v| v["steer"]["efficiency"] = json!(-0.5),
        "sizing.steer.efficiency",
    );
    invalid(
        |v| v["drive"]["safety_factor"] = json!(0.0),
        "sizing.drive.safety_factor",
    );
    invalid(|v| v["drive"]["stages"] = json!([]), "sizing.drive.stages");
    invalid(
        |v| v["steer"]["stages"] = json!([1.5, -50]),
        "sizing.steer.stages[1]",
    );
    invalid(
        |v| v["drive"]["stages"] = json!([0, 3]),
        "sizing.drive.stages[0]",
    );
    invalid(
        |v| v["drive"]["acceleration"] = json!(-1.0),
        "sizing.drive.acceleration",
    );
    invalid(
        |v| v["steer"]["angular_acceleration"] = json!(-1.0),
        "sizing.steer.angular_acceleration",
    );
    invalid(
        |v| v["steer"]["swivel_distance"] = json!(0.0),
        "sizing.steer.swivel_distance",
    );
    invalid(
        |v| v["drive"]["motor"]["rated_torque"] = json!(0.0),
        "sizing.drive.motor.rated_torque",
    );
    invalid(
        |v| v["steer"]["motor"]["max_speed_rpm"] = json!(0),
        "sizing.steer.motor.max_speed_rpm",
    );
    invalid(
        |v| v["steer"]["motor"]["peak_torque"] = json!(1.0),
        "sizing.steer.motor.peak_torque",
    );
    invalid(
        |v| v["drive"]["motor"]["peak_torque"] = json!(-1.0),
        "sizing.drive.motor.peak_torque",
    );

    // Accepted edge values.
    let mut v = thesis_json();
    v["payload"] = json!(0.0);
    v["drive"]["efficiency"] = json!(1.0);
    v["drive"]["safety_factor"] = json!(0.9);
    v["steer"]["motor"]["peak_torque"] = json!(1.27);
    serde_json::from_value::<SizingSpec>(v)
        .unwrap()
        .validate()
        .unwrap();

    // Non-finite values (not expressible in JSON, possible from code).
    let (_, mut s) = thesis();
    s.drive.stages[1] = f64::NAN;
    assert_eq!(s.validate().unwrap_err().0, "sizing.drive.stages[1]");
    let (_, mut s) = thesis();
    s.g = f64::INFINITY;
    assert_eq!(s.validate().unwrap_err().0, "sizing.g");
    let (_, mut s) = thesis();
    s.steer.stages = vec![1e200, 1e200];
    assert_eq!(s.validate().unwrap_err().0, "sizing.steer.stages");
}

// ------------------------------------------------------------- stability --

fn module(b: f64, h: f64) -> CasterParams {
    CasterParams {
        b,
        h,
        ..CasterParams::thesis()
    }
}

#[test]
fn polar_margins() {
    let p = module(0.02, 0.325);
    let (b, h) = (p.b, p.h);
    let cases = [
        (2, -b / h),
        (3, (h / 2.0 - b) / h),
        (4, (h / 2f64.sqrt() - b) / h),
        (6, ((PI / 6.0).cos() * h - b) / h),
        (1, (-h - b) / h),
    ];
    for (n, expected) in cases {
        let betas = polar_angles(n);
        let m = stability_margin(&p, &betas);
        assert!((m - expected).abs() < 1e-12, "N = {n}: {m} vs {expected}");
        let r = stability_margin_reference(&p, &betas);
        assert!(
            (r - expected).abs() < 1e-12,
            "reference N = {n}: {r} vs {expected}"
        );
    }
    assert_eq!(stability_margin(&p, &[]), f64::NEG_INFINITY);
}

#[test]
fn one_sided_and_degenerate_placements() {
    let p = module(0.02, 0.325);
    // All wheels within a half circle: the centre is outside.
    let one_side = [0.0, 0.5, 1.0, 2.0];
    let m = stability_margin(&p, &one_side);
    assert!(m < -p.b / p.h, "{m}");
    // Largest gap 2 pi - 2 = 4.283 rad: margin cos(2.1416) - b/h.
    assert!((m - ((TAU - 2.0) / 2.0).cos() + p.b / p.h).abs() < 1e-12);
    assert!((stability_margin_reference(&p, &one_side) - m).abs() < 1e-12);

    // Two wheels 90 degrees apart: a segment at distance h cos(3 pi / 4)... negative.
    let m = stability_margin(&p, &[0.0, PI / 2.0]);
    assert!((m - ((1.5 * PI) / 2.0).cos() + p.b / p.h).abs() < 1e-12);

    // Coincident angles count once; angles are taken modulo 2 pi.
    let four = polar_angles(4);
    let dup = [0.0, 0.0, PI / 2.0, PI, PI, 1.5 * PI, TAU];
    assert!((stability_margin(&p, &dup) - stability_margin(&p, &four)).abs() < 1e-12);
    let shifted = [-PI / 2.0, 5.0 * PI, 2.5 * PI, 0.0];
    assert!((stability_margin(&p, &shifted) - stability_margin(&p, &four)).abs() < 1e-12);
    // All wheels at one angle: a point at distance h.
    let m = stability_margin(&p, &[1.0, 1.0, 1.0]);
    assert!((m - (-1.0 - p.b / p.h)).abs() < 1e-12);
    assert!((stability_margin_reference(&p, &[1.0, 1.0, 1.0]) - m).abs() < 1e-12);
    assert_eq!(largest_gap(&[2.0]), TAU);
    assert_eq!(largest_gap(&[]), 0.0);
}

#[test]
fn reference_hull_on_known_shapes() {
    let square = [
        [1.0, 1.0],
        [-1.0, 1.0],
        [-1.0, -1.0],
        [1.0, -1.0],
        [0.0, 0.0],
        [0.5, 1.0],
    ];
    let hull = convex_hull(&square);
    assert_eq!(hull.len(), 4);
    assert!((signed_distance(&hull, [0.0, 0.0]) - 1.0).abs() < 1e-15);
    assert!((signed_distance(&hull, [0.5, 0.0]) - 0.5).abs() < 1e-15);
    assert!((signed_distance(&hull, [3.0, 0.0]) + 2.0).abs() < 1e-15);
    assert!((signed_distance(&hull, [4.0, 5.0]) + 5.0).abs() < 1e-15);
    let seg = convex_hull(&[[1.0, 0.0], [1.0, 2.0]]);
    assert!((signed_distance(&seg, [0.0, 1.0]) + 1.0).abs() < 1e-15);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn formula_matches_hull_random(
        betas in prop::collection::vec(0.0..TAU, 1..9),
        b in 0.0..0.1f64,
        h in 0.2..0.4f64,
    ) {
        let p = module(b, h);
        let m = stability_margin(&p, &betas);
        let r = stability_margin_reference(&p, &betas);
        prop_assert!((m - r).abs() < 1e-9, "formula {} reference {} betas {:?}", m, r, betas);
        prop_assert!(m <= 1.0 - b / h + 1e-12);
    }

    #[test]
    fn formula_matches_hull_on_a_grid(
        ks in prop::collection::vec(0u32..12, 1..9),
        b in 0.0..0.1f64,
    ) {
        // Grid angles: coincident wheels and diametrically opposite pairs.
        let betas: Vec<f64> = ks.iter().map(|&k| TAU * f64::from(k) / 12.0).collect();
        let p = module(b, 0.3);
        let m = stability_margin(&p, &betas);
        let r = stability_margin_reference(&p, &betas);
        prop_assert!((m - r).abs() < 1e-9, "formula {} reference {} betas {:?}", m, r, betas);
    }

    #[test]
    fn power_is_torque_times_speed(v in 0.1..3.0f64, payload in 0.0..500.0f64, a in 0.0..3.0f64) {
        let (p, mut s) = thesis();
        s.drive.v_max = v;
        s.payload = Some(payload);
        s.drive.acceleration = a;
        let z = size(&p, 4, &s);
        for m in [&z.drive, &z.steer] {
            prop_assert!((m.motor_power - power(m.motor_torque, m.motor_speed_rpm)).abs()
                <= 1e-12 * m.motor_power.abs().max(1.0));
            prop_assert!((m.motor_peak_power - power(m.motor_peak_torque, m.motor_speed_rpm)).abs()
                <= 1e-12 * m.motor_peak_power.abs().max(1.0));
            prop_assert!(m.motor_peak_torque >= m.motor_torque);
        }
    }
}

// ----------------------------------------------------------- motor sheet --

/// The motor sheet of a four-wheel base named `name`.
fn sheet<'a>(
    name: &'a str,
    p: &'a CasterParams,
    s: &'a SizingSpec,
    z: &'a sizing::Sizing,
    c: &'a Constraints,
) -> motors::Sheet<'a> {
    motors::Sheet {
        name,
        caster: p,
        wheels: 4,
        spec: s,
        sizing: z,
        constraints: c,
        limits: motors::SheetLimits {
            margin_min: Some(0.25),
            ..Default::default()
        },
        payload: s.payload.unwrap_or(0.0),
        cases: None,
    }
}

fn sheet_inputs() -> (CasterParams, SizingSpec, sizing::Sizing, Constraints) {
    let (p, s) = thesis();
    let z = size(&p, 4, &s);
    let c = sizing::constraints(Some(&z), stability_margin(&p, &polar_angles(4)), Some(0.25));
    (p, s, z, c)
}

#[test]
fn csv_sheet() {
    let (p, s, z, c) = sheet_inputs();
    let text = motors::csv(&sheet("thesis-appendix-a", &p, &s, &z, &c)).unwrap();
    let mut rd = csv::Reader::from_reader(text.as_bytes());
    let headers: Vec<String> = rd.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(headers, motors::CSV_COLUMNS);
    let col = |name: &str| headers.iter().position(|h| h == name).unwrap();
    let rows: Vec<csv::StringRecord> = rd.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 2);
    assert_eq!(&rows[0][col("motor")], "drive");
    assert_eq!(&rows[1][col("motor")], "steer");
    let f = |r: &csv::StringRecord, name: &str| r[col(name)].parse::<f64>().unwrap();
    // CSV cells carry 10 significant digits.
    rel(f(&rows[0], "motor_torque_nm"), A::DRIVE_MOTOR_TORQUE, 1e-9);
    rel(f(&rows[0], "gear_ratio"), 12.0, 1e-9);
    assert_eq!(&rows[0][col("gear_stages")], "4x3");
    assert_eq!(&rows[1][col("gear_stages")], "1.5x50");
    rel(f(&rows[1], "motor_speed_rpm"), A::STEER_RPM, 1e-9);
    rel(f(&rows[1], "wheel_torque_nm"), A::T_STEER, 1e-9);
    rel(f(&rows[0], "load_per_wheel_kg"), 100.0, 1e-9);
    rel(
        f(&rows[0], "torque_margin_pct"),
        (1.0 - A::DRIVE_MOTOR_TORQUE / 1.27) * 100.0,
        1e-9,
    );
    rel(
        f(&rows[1], "speed_margin_pct"),
        (1.0 - A::STEER_RPM / 3000.0) * 100.0,
        1e-9,
    );
    assert_eq!(&rows[0][col("pass")], "pass");
    assert_eq!(&rows[1][col("pass")], "pass");

    // No rating: rating columns empty, pass "n/a"; a failing rating: "fail".
    let (p, mut s, _, _) = sheet_inputs();
    s.drive.motor = None;
    s.steer.motor = Some(
        MotorRating {
            rated_torque: 0.1,
            peak_torque: None,
            max_speed_rpm: 3000.0,
            rotor_inertia: None,
        }
        .into(),
    );
    let z = size(&p, 4, &s);
    let c = sizing::constraints(Some(&z), 0.5, None);
    let text = motors::csv(&sheet("x", &p, &s, &z, &c)).unwrap();
    let mut rd = csv::Reader::from_reader(text.as_bytes());
    let rows: Vec<csv::StringRecord> = rd.records().map(Result::unwrap).collect();
    assert_eq!(&rows[0][col("rated_torque_nm")], "");
    assert_eq!(&rows[0][col("torque_margin_pct")], "");
    assert_eq!(&rows[0][col("pass")], "n/a");
    assert_eq!(&rows[1][col("pass")], "fail");
    assert!(rows[1][col("torque_margin_pct")].parse::<f64>().unwrap() < 0.0);
}

#[test]
fn json_sheet() {
    let (p, s, z, c) = sheet_inputs();
    let v = motors::json(&sheet("thesis-appendix-a", &p, &s, &z, &c));
    let v: Value = serde_json::from_str(&serde_json::to_string(&v).unwrap()).unwrap();
    assert_eq!(v["name"], "thesis-appendix-a");
    assert_eq!(v["wheels"], 4);
    assert_eq!(v["design"]["r"], 0.0625);
    // The sizing inputs are the file's block and parse back.
    let back: SizingSpec = serde_json::from_value(v["sizing"].clone()).unwrap();
    assert_eq!(back, s);
    let m = v["motors"].as_array().unwrap();
    assert_eq!(m.len(), 2);
    assert_eq!(m[0]["motor"], "drive");
    assert_eq!(m[1]["motor"], "steer");
    for key in motors::CSV_COLUMNS {
        assert!(m[0].get(key).is_some(), "missing {key}");
    }
    rel(
        m[0]["motor_torque_nm"].as_f64().unwrap(),
        A::DRIVE_MOTOR_TORQUE,
        1e-12,
    );
    rel(
        m[1]["motor_torque_nm"].as_f64().unwrap(),
        A::STEER_MOTOR_TORQUE,
        1e-12,
    );
    assert_eq!(m[1]["gear_stages"], json!([1.5, 50.0]));
    assert_eq!(m[0]["pass"], "pass");
    assert_eq!(v["feasible"], true);
    assert_eq!(v["constraints"].as_array().unwrap().len(), 7);
    rel(v["load"]["weight_n"].as_f64().unwrap(), 980.0, 1e-12);

    let (p, mut s, _, _) = sheet_inputs();
    s.steer.motor = None;
    let z = size(&p, 4, &s);
    let c = sizing::constraints(Some(&z), 0.5, None);
    let v = motors::json(&sheet("x", &p, &s, &z, &c));
    assert!(v["motors"][1]["rated_torque_nm"].is_null());
    assert_eq!(v["motors"][1]["pass"], "n/a");
}

#[test]
fn markdown_sheet() {
    let (p, s, z, c) = sheet_inputs();
    let md = motors::markdown(&sheet("thesis-appendix-a", &p, &s, &z, &c));
    assert!(md.starts_with("# Motor specification: thesis-appendix-a"));
    let drive: Vec<&str> = md.lines().filter(|l| l.starts_with("| drive |")).collect();
    let steer: Vec<&str> = md.lines().filter(|l| l.starts_with("| steer |")).collect();
    assert_eq!(drive.len(), 1, "{md}");
    assert_eq!(steer.len(), 1, "{md}");
    assert!(
        drive[0].contains("0.81667") && drive[0].contains("2200.2"),
        "{}",
        drive[0]
    );
    assert!(drive[0].trim_end().ends_with("| pass |"), "{}", drive[0]);
    assert!(
        steer[0].contains("0.19861") && steer[0].contains("2250"),
        "{}",
        steer[0]
    );
    // Every table line of a table has the same number of cells as its header.
    let mut cells = None;
    for l in md.lines() {
        if l.starts_with('|') {
            let n = l.matches('|').count();
            match cells {
                None => cells = Some(n),
                Some(c) => assert_eq!(c, n, "{l}"),
            }
        } else {
            cells = None;
        }
    }
    assert!(md.contains("4x3") && md.contains("1.5x50"));
    assert!(md.contains("stability_margin"));
    assert!(md.contains("0.019 m"));
}

/// The cells of every body row of the Markdown table under the heading
/// `## {section}` of `md`, by the first cell.
fn md_table(md: &str, section: &str) -> Vec<Vec<String>> {
    let head = format!("## {section}\n");
    let start = md
        .find(&head)
        .unwrap_or_else(|| panic!("no {section}: {md}"));
    let body = &md[start + head.len()..];
    let body = &body[..body.find("\n## ").unwrap_or(body.len())];
    body.lines()
        .filter(|l| l.starts_with('|'))
        .skip(2) // header, alignment
        .map(|l| {
            l.trim_matches('|')
                .split(" | ")
                .map(|c| c.trim().to_string())
                .collect()
        })
        .collect()
}

/// `motors.md` of a shipped problem lists every constraint that involves a
/// motor (issue 21 item 5: `acceleration` and `tip_over` too, as `evaluate`
/// shows them) with its value, its limit and its margin `-100 g`; the value
/// is the one evaluate measured, and every margin under 10 % is flagged in
/// bold and named under the summary.
#[test]
fn motor_sheet_lists_every_motor_constraint_with_value_limit_and_margin() {
    use crate::common::*;
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let problem = root().join("problems/gear-ratio.json");
    let o = run(&[
        "optimize",
        problem.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let md = std::fs::read_to_string(out.join("motors.md")).unwrap();
    let o = run(&[
        "evaluate",
        out.join("result.json").to_str().unwrap(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let ev: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let rows = md_table(&md, "Constraints");
    let row = |name: &str| rows.iter().find(|r| r[0] == name);
    let num = |s: &str| -> f64 { s.trim_end_matches(" %").parse().unwrap() };
    let mut listed = 0;
    for c in ev["constraints"].as_array().unwrap() {
        let name = c["name"].as_str().unwrap();
        let kind = ConstraintKind::from_name(name).unwrap();
        let Some(r) = row(name) else {
            assert!(
                !kind.on_motor_sheet(),
                "{name} missing from motors.md:\n{md}"
            );
            continue;
        };
        assert!(kind.on_motor_sheet(), "{name} is not a motor constraint");
        assert_eq!(r.len(), 7, "{r:?}");
        listed += 1;
        let g = c["value"].as_f64().unwrap();
        assert!(
            (num(&r[4]) - g).abs() <= 1e-4 * g.abs().max(1e-3),
            "{name}: {r:?} vs g {g}"
        );
        let margin = num(&r[5]);
        assert!(
            (margin + 100.0 * g).abs() <= 0.051,
            "{name}: margin {margin} vs g {g}"
        );
        if margin < 10.0 {
            assert!(r[6].starts_with("**tight: "), "{name} not flagged: {r:?}");
            assert!(
                md.contains(&format!("{name} ({})", r[5])),
                "{name} not under the summary"
            );
        } else {
            assert!(r[6].is_empty(), "{name} flagged at {margin} %: {r:?}");
        }
    }
    // drive_torque..steer_speed, stability_margin, acceleration, tip_over.
    assert_eq!(listed, 9, "{md}");
    assert!(row("kappa_max").is_none() && row("upright").is_none());
    // Value and limit: an upper bound (g = value / limit - 1) ...
    let drive = row("drive_torque").unwrap();
    let g = num(&drive[4]);
    assert!(
        (num(&drive[2]) / num(&drive[3]) - 1.0 - g).abs() < 1e-4,
        "{drive:?}"
    );
    // ... and a lower bound: the accelerations evaluate reports, against
    // the problem's acceleration_min of 1 m/s^2.
    let acc = &ev["acceleration"];
    for (name, key) in [("acceleration", "linear_min"), ("tip_over", "tip_over")] {
        let r = row(name).unwrap();
        let v = acc[key].as_f64().unwrap();
        assert!(
            (num(&r[2]) - v).abs() <= 1e-4 * v,
            "{name}: {r:?} vs {key} {v}"
        );
        assert_eq!(num(&r[3]), 1.0, "{r:?}");
        assert!(v > 2.0, "{name} {v}: not a trivial margin");
    }
    // The optimum runs the drive motor at its speed limit: 0 % margin,
    // flagged in the constraint table, the summary table and under it.
    let speed = row("drive_speed").unwrap();
    assert_eq!(speed[6], "**tight: +0.0 % margin**", "{speed:?}");
    let summary = md_table(&md, "Summary");
    let drive = summary.iter().find(|r| r[0] == "drive").unwrap();
    assert_eq!(drive[12], "+0.0 % **tight**", "{drive:?}");
    assert!(
        md.contains("**Under 10 % margin: drive_speed (+0.0 %).**"),
        "{md}"
    );
}

/// A check's status follows its margin: below 0 (or NaN) it fails, under
/// 10 % it is tight, and the JSON entry carries the same words.
#[test]
fn check_status_follows_the_margin() {
    let check = |g: f64| motors::Check {
        name: "drive_torque",
        what: "continuous drive motor torque [N m] <= rated torque",
        value: 0.37 * (1.0 + g),
        limit: 0.37,
        g,
        case: None,
    };
    for (g, status) in [
        (0.031, "fails"),
        (f64::NAN, "fails"),
        (-0.0999, "tight"),
        (-0.1001, "ok"),
        (-0.62, "ok"),
    ] {
        let c = check(g);
        assert_eq!(c.status(), status, "g = {g}");
        let v = c.to_json();
        assert_eq!(v["status"], status, "g = {g}");
        assert_eq!(v["limit"], 0.37);
        if g.is_finite() {
            assert_eq!(v["margin_pct"].as_f64(), Some(-100.0 * g));
        } else {
            assert!(v["margin_pct"].is_null());
        }
        assert_eq!(c.flag().is_empty(), status == "ok", "g = {g}: {}", c.flag());
    }
}

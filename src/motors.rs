//! The motor specification sheet (`isocaster motors`, SPEC 3 and 6): for each
//! motor of one wheel (drive, steering) the load per wheel, the force and the
//! wheel-side torques, the gear stages and total ratio, efficiency, safety
//! factor, the required continuous and peak motor torque, speed and power,
//! the motor's rating, the margins in percent and pass/fail; plus the design
//! parameters and the sizing inputs it came from.
//!
//! Three renderings of the same content: [`markdown`] for people, [`csv`]
//! for spreadsheets (one row per motor, columns [`CSV_COLUMNS`]) and
//! [`json`] for tools (each motor an object with the same keys as the CSV
//! columns).
//!
//! Conventions:
//! - margin in percent = `(rating / required - 1) * 100` for the continuous
//!   torque (vs `rated_torque`), the peak torque (vs `peak_torque`, default
//!   `rated_torque`) and the speed (vs `max_speed_rpm`); positive means
//!   headroom. It is empty (CSV) / `null` (JSON) / `—` (Markdown) when the
//!   motor has no rating or the requirement is zero (infinite margin).
//! - `pass` is `"pass"` when every constraint of the motor is met (`g <= 0`,
//!   taken from the [`Constraints`] given, or from the rating when those hold
//!   none for the motor), `"fail"` otherwise, and `"n/a"` when the motor has
//!   no rating. Rating columns are then empty / `null`.
//! - `gear_stages` is written `4x3` in CSV and Markdown, an array in JSON.
//! - CSV and JSON numbers are written in full precision (shortest
//!   round-trip form); Markdown rounds to 5 significant digits.

use std::fmt::Write as _;

use serde_json::{Value, json};

use crate::model::CasterParams;
use crate::report::format;
use crate::sizing::{ConstraintKind, Constraints, MotorSizing, Sizing, SizingSpec};

/// Column names of the CSV sheet, in order; also the keys of each motor in
/// the JSON sheet.
pub const CSV_COLUMNS: [&str; 23] = [
    "motor",
    "load_per_wheel_kg",
    "weight_n",
    "force_n",
    "wheel_torque_nm",
    "acceleration_torque_nm",
    "gear_stages",
    "gear_ratio",
    "efficiency",
    "safety_factor",
    "motor_torque_before_safety_nm",
    "motor_torque_nm",
    "motor_peak_torque_nm",
    "motor_speed_rpm",
    "motor_power_w",
    "motor_peak_power_w",
    "rated_torque_nm",
    "peak_torque_nm",
    "max_speed_rpm",
    "torque_margin_pct",
    "peak_torque_margin_pct",
    "speed_margin_pct",
    "pass",
];

/// One motor's line of the sheet.
struct Row<'a> {
    motor: &'static str,
    load_mass: f64,
    weight: f64,
    stages: &'a [f64],
    m: &'a MotorSizing,
    rated: Option<f64>,
    peak: Option<f64>,
    max_speed: Option<f64>,
    torque_margin: Option<f64>,
    peak_margin: Option<f64>,
    speed_margin: Option<f64>,
    pass: &'static str,
}

/// Margin in percent, `(rating / required - 1) * 100`; `None` when infinite
/// or undefined.
fn margin_pct(rating: Option<f64>, required: f64) -> Option<f64> {
    let pct = (rating? / required - 1.0) * 100.0;
    pct.is_finite().then_some(pct)
}

fn rows<'a>(spec: &'a SizingSpec, sizing: &'a Sizing, c: &Constraints) -> [Row<'a>; 2] {
    use ConstraintKind as K;
    let row = |motor, stages, m: &'a MotorSizing, kinds: [K; 3]| {
        let r = m.rating;
        let pass = match &r {
            None => "n/a",
            Some(r) => {
                let gs: Vec<f64> = kinds.iter().filter_map(|&k| c.get(k)).collect();
                let ok = if gs.is_empty() {
                    m.motor_torque <= r.rated_torque
                        && m.motor_peak_torque <= r.peak()
                        && m.motor_speed_rpm <= r.max_speed_rpm
                } else {
                    gs.iter().all(|&g| g <= 0.0)
                };
                if ok { "pass" } else { "fail" }
            }
        };
        let rated = r.map(|r| r.rated_torque);
        let peak = r.map(|r| r.peak());
        let max_speed = r.map(|r| r.max_speed_rpm);
        Row {
            motor,
            load_mass: sizing.load_mass,
            weight: sizing.weight,
            stages,
            m,
            rated,
            peak,
            max_speed,
            torque_margin: margin_pct(rated, m.motor_torque),
            peak_margin: margin_pct(peak, m.motor_peak_torque),
            speed_margin: margin_pct(max_speed, m.motor_speed_rpm),
            pass,
        }
    };
    [
        row(
            "drive",
            &spec.drive.stages[..],
            &sizing.drive,
            [K::DriveTorque, K::DrivePeakTorque, K::DriveSpeed],
        ),
        row(
            "steer",
            &spec.steer.stages[..],
            &sizing.steer,
            [K::SteerTorque, K::SteerPeakTorque, K::SteerSpeed],
        ),
    ]
}

fn stages_text(stages: &[f64]) -> String {
    stages
        .iter()
        .map(|s| s.to_string())
        .collect::<Vec<_>>()
        .join("x")
}

fn opt_text(v: Option<f64>) -> String {
    v.map(|x| x.to_string()).unwrap_or_default()
}

/// The CSV sheet: a header of [`CSV_COLUMNS`] and one row per motor
/// (`drive`, `steer`). The design parameters and sizing inputs are in the
/// Markdown and JSON sheets; CSV keeps one table shape.
pub fn csv(
    name: &str,
    p: &CasterParams,
    n_wheels: usize,
    spec: &SizingSpec,
    sizing: &Sizing,
    constraints: &Constraints,
) -> Result<String, csv::Error> {
    let _ = (name, p, n_wheels);
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(CSV_COLUMNS)?;
    for r in rows(spec, sizing, constraints) {
        let m = r.m;
        let fields: [String; 23] = [
            r.motor.to_string(),
            r.load_mass.to_string(),
            r.weight.to_string(),
            m.force.to_string(),
            m.wheel_torque.to_string(),
            m.acceleration_torque.to_string(),
            stages_text(r.stages),
            m.gear_ratio.to_string(),
            m.efficiency.to_string(),
            m.safety_factor.to_string(),
            m.motor_torque_before_safety.to_string(),
            m.motor_torque.to_string(),
            m.motor_peak_torque.to_string(),
            m.motor_speed_rpm.to_string(),
            m.motor_power.to_string(),
            m.motor_peak_power.to_string(),
            opt_text(r.rated),
            opt_text(r.peak),
            opt_text(r.max_speed),
            opt_text(r.torque_margin),
            opt_text(r.peak_margin),
            opt_text(r.speed_margin),
            r.pass.to_string(),
        ];
        w.write_record(&fields)?;
    }
    crate::io::finish_csv(w)
}

fn num(x: f64) -> Value {
    // serde_json turns non-finite numbers into null.
    json!(x)
}

/// The JSON sheet:
///
/// ```text
/// { "name", "wheels": N, "design": {b, r, h, t, w, m1, m2, m3},
///   "sizing": <the sizing block as in files>,
///   "load": {"total_mass_kg", "load_per_wheel_kg", "weight_n", "load_sharing"},
///   "motors": [ {<CSV_COLUMNS keys>, "gear_stages": [..]}, .. ],
///   "constraints": [ {"name", "value", "satisfied"} ], "feasible": bool }
/// ```
#[must_use]
pub fn json(
    name: &str,
    p: &CasterParams,
    n_wheels: usize,
    spec: &SizingSpec,
    sizing: &Sizing,
    constraints: &Constraints,
) -> Value {
    let motors: Vec<Value> = rows(spec, sizing, constraints)
        .iter()
        .map(|r| {
            let m = r.m;
            json!({
                "motor": r.motor,
                "load_per_wheel_kg": num(r.load_mass),
                "weight_n": num(r.weight),
                "force_n": num(m.force),
                "wheel_torque_nm": num(m.wheel_torque),
                "acceleration_torque_nm": num(m.acceleration_torque),
                "gear_stages": r.stages,
                "gear_ratio": num(m.gear_ratio),
                "efficiency": num(m.efficiency),
                "safety_factor": num(m.safety_factor),
                "motor_torque_before_safety_nm": num(m.motor_torque_before_safety),
                "motor_torque_nm": num(m.motor_torque),
                "motor_peak_torque_nm": num(m.motor_peak_torque),
                "motor_speed_rpm": num(m.motor_speed_rpm),
                "motor_power_w": num(m.motor_power),
                "motor_peak_power_w": num(m.motor_peak_power),
                "rated_torque_nm": r.rated,
                "peak_torque_nm": r.peak,
                "max_speed_rpm": r.max_speed,
                "torque_margin_pct": r.torque_margin,
                "peak_torque_margin_pct": r.peak_margin,
                "speed_margin_pct": r.speed_margin,
                "pass": r.pass,
                "rotor_torque_nm": num(m.rotor_torque),
                "reflected_inertia_kgm2": num(m.reflected_inertia),
            })
        })
        .collect();
    json!({
        "name": name,
        "wheels": n_wheels,
        "design": p,
        "sizing": spec,
        "load": {
            "total_mass_kg": num(sizing.total_mass),
            "load_per_wheel_kg": num(sizing.load_mass),
            "weight_n": num(sizing.weight),
            "load_sharing": spec.load_sharing.as_str(),
        },
        "motors": motors,
        "constraints": constraints.report(0.0),
        "feasible": constraints.is_feasible(0.0),
    })
}

fn fmt_opt(v: Option<f64>) -> String {
    v.map(format::sheet).unwrap_or_else(|| "—".into())
}

fn fmt_pct(v: Option<f64>) -> String {
    v.map(|x| format!("{:+.1} %", x))
        .unwrap_or_else(|| "—".into())
}

/// The Markdown sheet: design parameters, sizing inputs, a summary table
/// with one row per motor (`| drive | ...` and `| steer | ...`), the
/// derivation of each requirement, and the constraints.
#[must_use]
pub fn markdown(
    name: &str,
    p: &CasterParams,
    n_wheels: usize,
    spec: &SizingSpec,
    sizing: &Sizing,
    constraints: &Constraints,
) -> String {
    let rs = rows(spec, sizing, constraints);
    let mut o = String::new();
    // Writing to a String cannot fail.
    let _ = writeln!(o, "# Motor specification: {name}\n");
    let _ = writeln!(
        o,
        "Per wheel of a base of {n_wheels} powered caster module{} (SPEC 3, thesis Appendix A).\n",
        if n_wheels == 1 { "" } else { "s" }
    );

    let _ = writeln!(o, "## Summary\n");
    let _ = writeln!(
        o,
        "| motor | load per wheel [kg] | gear ratio | motor torque [N m] | peak torque [N m] | speed [rpm] | power [W] | rated torque [N m] | peak rating [N m] | max speed [rpm] | torque margin | peak margin | speed margin | result |"
    );
    let _ = writeln!(
        o,
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"
    );
    for r in &rs {
        let m = r.m;
        let _ = writeln!(
            o,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            r.motor,
            format::sheet(r.load_mass),
            format::sheet(m.gear_ratio),
            format::sheet(m.motor_torque),
            format::sheet(m.motor_peak_torque),
            format::sheet(m.motor_speed_rpm),
            format::sheet(m.motor_power),
            fmt_opt(r.rated),
            fmt_opt(r.peak),
            fmt_opt(r.max_speed),
            fmt_pct(r.torque_margin),
            fmt_pct(r.peak_margin),
            fmt_pct(r.speed_margin),
            r.pass,
        );
    }

    let [d, s] = &rs;
    let line = |o: &mut String, q: &str, a: String, b: String| {
        let _ = writeln!(o, "| {q} | {a} | {b} |");
    };
    let _ = writeln!(o, "\n## Derivation\n");
    let _ = writeln!(o, "| quantity | drive | steer |");
    let _ = writeln!(o, "|---|---:|---:|");
    line(
        &mut o,
        "load per wheel W [N]",
        format::sheet(sizing.weight),
        format::sheet(sizing.weight),
    );
    line(
        &mut o,
        "force: F_roll = C_r W, F_steer = mu W [N]",
        format::sheet(d.m.force),
        format::sheet(s.m.force),
    );
    line(
        &mut o,
        "wheel torque: T_roll = F r, T_steer = F d_swivel [N m]",
        format::sheet(d.m.wheel_torque),
        format::sheet(s.m.wheel_torque),
    );
    line(
        &mut o,
        "acceleration torque (wheel side) [N m]",
        format::sheet(d.m.acceleration_torque),
        format::sheet(s.m.acceleration_torque),
    );
    line(
        &mut o,
        "inertia: I_spin, J_steer [kg m^2]",
        format::sheet(d.m.inertia),
        format::sheet(s.m.inertia),
    );
    line(
        &mut o,
        "gear stages",
        stages_text(d.stages),
        stages_text(s.stages),
    );
    line(
        &mut o,
        "gear ratio G",
        format::sheet(d.m.gear_ratio),
        format::sheet(s.m.gear_ratio),
    );
    line(
        &mut o,
        "efficiency eta",
        format::sheet(d.m.efficiency),
        format::sheet(s.m.efficiency),
    );
    line(
        &mut o,
        "safety factor SF",
        format::sheet(d.m.safety_factor),
        format::sheet(s.m.safety_factor),
    );
    line(
        &mut o,
        "motor torque before SF, T / (G eta) [N m]",
        format::sheet(d.m.motor_torque_before_safety),
        format::sheet(s.m.motor_torque_before_safety),
    );
    line(
        &mut o,
        "continuous motor torque [N m]",
        format::sheet(d.m.motor_torque),
        format::sheet(s.m.motor_torque),
    );
    line(
        &mut o,
        "peak motor torque [N m]",
        format::sheet(d.m.motor_peak_torque),
        format::sheet(s.m.motor_peak_torque),
    );
    if d.m.reflected_inertia > 0.0 || s.m.reflected_inertia > 0.0 {
        // Physical model (SPEC 7): the motors' own rotors.
        line(
            &mut o,
            "rotor inertia J [kg m^2]",
            format::sheet(spec.drive.motor.map_or(0.0, |m| m.rotor())),
            format::sheet(spec.steer.motor.map_or(0.0, |m| m.rotor())),
        );
        line(
            &mut o,
            "reflected rotor inertia J G^2 (wheel side) [kg m^2]",
            format::sheet(d.m.reflected_inertia),
            format::sheet(s.m.reflected_inertia),
        );
        line(
            &mut o,
            "rotor acceleration torque J G a / r, J G alpha (motor side, in the peak) [N m]",
            format::sheet(d.m.rotor_torque),
            format::sheet(s.m.rotor_torque),
        );
    }
    line(
        &mut o,
        "wheel speed [rpm]",
        format::sheet(d.m.wheel_speed_rpm),
        format::sheet(s.m.wheel_speed_rpm),
    );
    line(
        &mut o,
        "motor speed [rpm]",
        format::sheet(d.m.motor_speed_rpm),
        format::sheet(s.m.motor_speed_rpm),
    );
    line(
        &mut o,
        "continuous power [W]",
        format::sheet(d.m.motor_power),
        format::sheet(s.m.motor_power),
    );
    line(
        &mut o,
        "peak power [W]",
        format::sheet(d.m.motor_peak_power),
        format::sheet(s.m.motor_peak_power),
    );
    if spec.drive.coupling != 0.0 {
        let _ = writeln!(
            o,
            "\nThe drive passes through the steering axis (coupling C = {}): steering back-drives the wheel train, so the drive motor turns at G_drive v_max / r + |C| 2 pi n_turn at worst (driving at full speed while steering at the full turn rate): {} rpm instead of {} rpm.",
            format::sheet(spec.drive.coupling),
            format::sheet(d.m.motor_speed_rpm),
            format::sheet(d.m.wheel_speed_rpm * d.m.gear_ratio),
        );
    }

    let _ = writeln!(o, "\n## Design parameters\n");
    let _ = writeln!(
        o,
        "| b [m] | r [m] | h [m] | t [m] | w [m] | m1 [kg] | m2 [kg] | m3 [kg] | wheels |"
    );
    let _ = writeln!(o, "|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    let _ = writeln!(
        o,
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
        format::sheet(p.b),
        format::sheet(p.r),
        format::sheet(p.h),
        format::sheet(p.t),
        format::sheet(p.w),
        format::sheet(p.m1),
        format::sheet(p.m2),
        format::sheet(p.m3),
        n_wheels
    );

    let _ = writeln!(o, "\n## Sizing inputs\n");
    let _ = writeln!(
        o,
        "- g = {} m/s^2; payload {} kg; load sharing `{}`; link masses {}",
        format::sheet(spec.g),
        format::sheet(spec.payload),
        spec.load_sharing.as_str(),
        if spec.include_link_masses {
            "included"
        } else {
            "excluded"
        }
    );
    let _ = writeln!(
        o,
        "- total mass {} kg, {} kg on this wheel",
        format::sheet(sizing.total_mass),
        format::sheet(sizing.load_mass)
    );
    let _ = writeln!(
        o,
        "- drive: C_r = {}, v_max = {} m/s, acceleration {} m/s^2",
        format::sheet(spec.drive.rolling_coefficient),
        format::sheet(spec.drive.v_max),
        format::sheet(spec.drive.acceleration)
    );
    let swivel = match spec.steer.swivel_distance {
        Some(ds) => format!("{} m", format::sheet(ds)),
        None => format!("{} m (= b)", format::sheet(p.b)),
    };
    let _ = writeln!(
        o,
        "- steer: mu = {}, swivel distance {swivel}, turn rate {} rev/s, angular acceleration {} rad/s^2",
        format::sheet(spec.steer.friction_coefficient),
        format::sheet(spec.steer.turn_rate),
        format::sheet(spec.steer.angular_acceleration)
    );

    let _ = writeln!(o, "\n## Constraints\n");
    if constraints.is_empty() {
        let _ = writeln!(
            o,
            "No constraint applies (no motor rating, no stability minimum)."
        );
    } else {
        let _ = writeln!(o, "| constraint | g (met when <= 0) | satisfied |");
        let _ = writeln!(o, "|---|---:|---|");
        for (k, g) in constraints.iter() {
            let _ = writeln!(
                o,
                "| {} | {} | {} |",
                k.name(),
                format::sheet(g),
                if g <= 0.0 { "yes" } else { "no" }
            );
        }
        let _ = writeln!(
            o,
            "\nFeasible: {}.",
            if constraints.is_feasible(0.0) {
                "yes"
            } else {
                "no"
            }
        );
    }
    o
}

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
//! - margin in percent = `(1 - required / rating) * 100`, the share of the
//!   rating left unused, for the continuous torque (vs `rated_torque`), the
//!   peak torque (vs `peak_torque`, default `rated_torque`) and the speed
//!   (vs `max_speed_rpm`): exactly `-100 g` of the matching constraint
//!   `g = required / rating - 1`, so one number is shown two ways and a
//!   negative margin fails. It is empty (CSV) / `null` (JSON) / `—`
//!   (Markdown) when the motor has no rating.
//!   For a catalogue motor the speed rating is the speed on its line at the
//!   continuous torque, `free_speed_rpm (1 - T / stall_torque)` (SPEC 10).
//! - `pass` is `"pass"` when every constraint of the motor is met (`g <= 0`,
//!   taken from the [`Constraints`] given, or from the rating when those hold
//!   none for the motor), `"fail"` otherwise, and `"n/a"` when the motor has
//!   no rating. Rating columns are then empty / `null`.
//! - `gear_stages` is written `4x3` in CSV and Markdown, an array in JSON.
//! - JSON numbers are written in full precision (shortest round-trip
//!   form); CSV rounds to 10 significant digits
//!   ([`crate::report::format::csv_cell`]), Markdown to 5.
//!
//! A catalogue motor (SPEC 10) adds its part: the part name and source, the
//! operating points on its torque-speed line (continuous: the required
//! torque at the required speed; peak: the required peak torque at rest),
//! the current at each, the margins to the line and to the current limit,
//! the rotor inertia (0 when the datasheet has none, said so) and the
//! reflected inertia `J G^2`. Markdown gets a "Catalogue motors" section,
//! CSV the columns [`CATALOGUE_COLUMNS`] after the others (only when either
//! motor is a catalogue motor; empty for the other), JSON a `catalogue`
//! object with those keys in the motor's entry. Without a catalogue motor
//! the sheets are exactly as before.

use std::fmt::Write as _;

use serde_json::{Value, json};

use crate::catalogue::{LinePoints, MotorLine, MotorSpec};
use crate::model::CasterParams;
use crate::report::format;
use crate::sizing::{
    ConstraintKind, Constraints, MotorSizing, Sizing, SizingSpec, TurnRate, kinematic_steering_rate,
};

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

/// Columns of a catalogue motor (SPEC 10), after [`CSV_COLUMNS`] in the CSV
/// sheet when either motor is one; the keys of the motor's `catalogue`
/// object in the JSON sheet. Its `reflected_inertia_kgm2` is `J G^2` of the
/// datasheet's rotor inertia whichever the model (the motor's own
/// `reflected_inertia_kgm2` is what the physical model uses, 0 in the
/// thesis model).
pub const CATALOGUE_COLUMNS: [&str; 17] = [
    "part",
    "source",
    "voltage_v",
    "torque_constant_nm_per_a",
    "stall_torque_nm",
    "free_speed_rpm",
    "current_limit_a",
    "continuous_current_a",
    "continuous_point_current_a",
    "line_speed_rpm",
    "line_speed_margin_pct",
    "peak_point_current_a",
    "current_limit_torque_nm",
    "current_limit_margin_pct",
    "rotor_inertia_kgm2",
    "rotor_inertia_given",
    "reflected_inertia_kgm2",
];

/// A catalogue motor's part of the sheet.
struct CatalogueRow<'a> {
    motor: &'static str,
    part: &'a str,
    source: Option<&'a str>,
    line: MotorLine,
    points: LinePoints,
    /// Rotor inertia `J` [kg m^2] (0 when the datasheet has none).
    rotor: f64,
    /// Reflected rotor inertia `J G^2` [kg m^2].
    reflected: f64,
}

fn catalogue_row<'a>(
    motor: &'static str,
    spec: Option<&'a MotorSpec>,
    m: &MotorSizing,
) -> Option<CatalogueRow<'a>> {
    let line = m.line?;
    let spec = spec?;
    let rotor = m.rating.map_or(0.0, |r| r.rotor());
    Some(CatalogueRow {
        motor,
        part: spec.name().unwrap_or(""),
        source: spec.datasheet().and_then(|d| d.source.as_deref()),
        line,
        points: line.points(m.motor_torque, m.motor_peak_torque, m.motor_speed_rpm),
        rotor,
        reflected: rotor * m.gear_ratio * m.gear_ratio,
    })
}

fn catalogue_rows<'a>(spec: &'a SizingSpec, sizing: &Sizing) -> [Option<CatalogueRow<'a>>; 2] {
    [
        catalogue_row("drive", spec.drive.motor.as_ref(), &sizing.drive),
        catalogue_row("steer", spec.steer.motor.as_ref(), &sizing.steer),
    ]
}

impl CatalogueRow<'_> {
    /// The values of [`CATALOGUE_COLUMNS`], as JSON.
    fn values(&self) -> [Value; 17] {
        let p = &self.points;
        [
            json!(self.part),
            json!(self.source),
            num(self.line.voltage),
            num(self.line.torque_constant),
            num(self.line.stall_torque),
            num(self.line.free_speed_rpm),
            num(self.line.current_limit),
            json!(self.line.continuous_current),
            num(p.continuous_current),
            num(p.line_speed_rpm),
            json!(p.line_speed_margin_pct),
            num(p.peak_current),
            num(p.current_limit_torque),
            json!(p.current_limit_margin_pct),
            num(self.rotor),
            json!(self.line.rotor_inertia_given),
            num(self.reflected),
        ]
    }
}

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

/// The sentence that says how margins and constraint values relate, on the
/// motor sheet and in `evaluate`'s summary.
pub const MARGIN_CONVENTION: &str = "Margin = 1 - required / rating, the share of the rating left unused; it is -g of the constraint g = required / rating - 1 (a torque margin of +40.1 % is g = -0.401), and a negative margin (g > 0) fails.";

/// A margin under this share [%] is flagged on the sheet as tight.
pub const TIGHT_MARGIN_PCT: f64 = 10.0;

/// The limits of the constraints a motor sheet lists beyond the motors'
/// ratings: from the design file's `constraints` block.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SheetLimits {
    /// `constraints.acceleration_min` [m/s^2] (`acceleration`, `tip_over`).
    pub acceleration_min: Option<f64>,
    /// `constraints.angular_acceleration_min` [rad/s^2].
    pub angular_acceleration_min: Option<f64>,
    /// `constraints.stability_margin_min` [of h].
    pub margin_min: Option<f64>,
}

impl SheetLimits {
    /// The limits of design `d`.
    #[must_use]
    pub fn of(d: &crate::design::Design) -> Self {
        SheetLimits {
            acceleration_min: d.limits.acceleration_min,
            angular_acceleration_min: d.limits.angular_acceleration_min,
            margin_min: d.margin_min,
        }
    }
}

/// One line of the sheet's constraint table: what is bounded, its value,
/// its limit and the margin.
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    /// The constraint's name (`drive_torque`, `tip_over`, ...).
    pub name: &'static str,
    /// What is bounded and how, with its unit, e.g. `"continuous drive
    /// motor torque [N m] <= rated torque"`.
    pub what: &'static str,
    /// The value the constraint measured.
    pub value: f64,
    /// Its limit (NaN when unknown).
    pub limit: f64,
    /// The constraint value `g` (met when `<= 0`).
    pub g: f64,
}

impl Check {
    /// Margin in percent, `-100 g`: for an upper bound `1 - value / limit`,
    /// for a lower bound `1 - limit / value`, for the stability margin
    /// `(margin - margin_min) / margin_min`.
    #[must_use]
    pub fn margin_pct(&self) -> f64 {
        -100.0 * self.g
    }

    /// `**fails: -3.0 % margin**` below 0, `**tight: 3.0 % margin**`
    /// below [`TIGHT_MARGIN_PCT`], empty otherwise.
    #[must_use]
    pub fn flag(&self) -> String {
        margin_flag(self.margin_pct())
    }
}

/// The flag of a margin of `pct` percent (see [`Check::flag`]).
fn margin_flag(pct: f64) -> String {
    if pct.is_nan() || pct < 0.0 {
        format!("**fails: {} margin**", fmt_pct(Some(pct)))
    } else if pct < TIGHT_MARGIN_PCT {
        format!("**tight: {} margin**", fmt_pct(Some(pct)))
    } else {
        String::new()
    }
}

/// The motors' own constraints: (kind, steering motor?, which rating of
/// [`checks`]' (0 rated torque, 1 peak, 2 speed limit at the continuous
/// torque, 3 line speed at the peak torque), what is bounded).
const MOTOR_CHECKS: [(ConstraintKind, bool, u8, &str); 8] = [
    (
        ConstraintKind::DriveTorque,
        false,
        0,
        "continuous drive motor torque [N m] <= rated torque",
    ),
    (
        ConstraintKind::DrivePeakTorque,
        false,
        1,
        "peak drive motor torque [N m] <= peak rating",
    ),
    (
        ConstraintKind::DriveSpeed,
        false,
        2,
        "drive motor speed [rpm] <= speed limit at the continuous torque",
    ),
    (
        ConstraintKind::DrivePeakSpeed,
        false,
        3,
        "drive motor speed [rpm] <= line speed at the peak torque",
    ),
    (
        ConstraintKind::SteerTorque,
        true,
        0,
        "continuous steering motor torque [N m] <= rated torque",
    ),
    (
        ConstraintKind::SteerPeakTorque,
        true,
        1,
        "peak steering motor torque [N m] <= peak rating",
    ),
    (
        ConstraintKind::SteerSpeed,
        true,
        2,
        "steering motor speed [rpm] <= speed limit at the continuous torque",
    ),
    (
        ConstraintKind::SteerPeakSpeed,
        true,
        3,
        "steering motor speed [rpm] <= line speed at the peak torque",
    ),
];

/// The checks of the motor sheet: every constraint in `c` that involves a
/// motor ([`ConstraintKind::on_motor_sheet`]) with its value and limit.
/// The value is the one the constraint measured, recovered from `g` and
/// the limit (`g = value / limit - 1` for an upper bound, `limit / value -
/// 1` for a lower one), so that value, limit and margin agree with `g`
/// whichever load case decided it.
#[must_use]
pub fn checks(sizing: &Sizing, c: &Constraints, limits: &SheetLimits) -> Vec<Check> {
    use ConstraintKind as K;
    let upper = |limit: f64, g: f64| limit * (1.0 + g);
    let lower = |limit: f64, g: f64| limit / (1.0 + g);
    let rating = |m: &MotorSizing, which: u8| -> f64 {
        let Some(r) = m.rating else { return f64::NAN };
        match (which, m.line) {
            (0, _) => r.rated_torque,
            (1, _) => r.peak(),
            (2, Some(l)) => l.speed_at_torque(m.motor_torque),
            (2, None) => r.max_speed_rpm,
            (_, Some(l)) => l.speed_at_torque(m.motor_peak_torque),
            (_, None) => f64::NAN,
        }
    };
    c.iter()
        .filter_map(|(k, g)| {
            if let Some(&(_, steer, which, what)) = MOTOR_CHECKS.iter().find(|c| c.0 == k) {
                let l = rating(if steer { &sizing.steer } else { &sizing.drive }, which);
                return Some(Check {
                    name: k.name(),
                    what,
                    value: upper(l, g),
                    limit: l,
                    g,
                });
            }
            let (what, limit, value) = match k {
                K::StabilityMargin => {
                    let l = limits.margin_min.unwrap_or(f64::NAN);
                    let scale = if l == 0.0 { 1.0 } else { l.abs() };
                    ("stability margin [of h] >= stability_margin_min", l, l - g * scale)
                }
                K::Acceleration => {
                    let l = limits.acceleration_min.unwrap_or(f64::NAN);
                    ("acceleration the motors reach in every direction, linear_min [m/s^2] >= acceleration_min", l, lower(l, g))
                }
                K::TipOver => {
                    let l = limits.acceleration_min.unwrap_or(f64::NAN);
                    ("acceleration that tips the base, tip_over [m/s^2] >= acceleration_min", l, lower(l, g))
                }
                K::AngularAcceleration => {
                    let l = limits.angular_acceleration_min.unwrap_or(f64::NAN);
                    ("angular acceleration the motors reach, angular_min [rad/s^2] >= angular_acceleration_min", l, lower(l, g))
                }
                K::MotorsTip => (
                    "tip_ratio: peak-torque acceleration over the tip-over limit <= 1 (motors_cannot_tip)",
                    1.0,
                    upper(1.0, g),
                ),
                K::MotorsSlip => (
                    "slip_ratio: peak-torque acceleration over mu g <= 1 (motors_cannot_slip)",
                    1.0,
                    upper(1.0, g),
                ),
                _ => return None,
            };
            Some(Check {
                name: k.name(),
                what,
                value,
                limit,
                g,
            })
        })
        .collect()
}

/// Margin in percent, `(1 - required / rating) * 100` (`-100 g`); `None`
/// without a rating or when undefined.
fn margin_pct(rating: Option<f64>, required: f64) -> Option<f64> {
    let pct = (1.0 - required / rating?) * 100.0;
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
        // A catalogue motor's speed limit is the line at the continuous torque (SPEC 10).
        let max_speed = match m.line {
            Some(l) if r.is_some() => Some(l.speed_at_torque(m.motor_torque)),
            _ => r.map(|r| r.max_speed_rpm),
        };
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

/// The stages as `4x3`, each with `fmt` (readable digits: a free ratio is
/// a single fractional stage).
fn stages_text(stages: &[f64], fmt: fn(f64) -> String) -> String {
    stages.iter().map(|&s| fmt(s)).collect::<Vec<_>>().join("x")
}

fn opt_text(v: Option<f64>) -> String {
    v.map(format::csv_cell).unwrap_or_default()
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
    let cat = catalogue_rows(spec, sizing);
    let with_catalogue = cat.iter().any(Option::is_some);
    let mut w = csv::Writer::from_writer(Vec::new());
    if with_catalogue {
        w.write_record(CSV_COLUMNS.iter().chain(CATALOGUE_COLUMNS.iter()))?;
    } else {
        w.write_record(CSV_COLUMNS)?;
    }
    for (r, c) in rows(spec, sizing, constraints).iter().zip(&cat) {
        let m = r.m;
        let fields: [String; 23] = [
            r.motor.to_string(),
            format::csv_cell(r.load_mass),
            format::csv_cell(r.weight),
            format::csv_cell(m.force),
            format::csv_cell(m.wheel_torque),
            format::csv_cell(m.acceleration_torque),
            stages_text(r.stages, format::csv_cell),
            format::csv_cell(m.gear_ratio),
            format::csv_cell(m.efficiency),
            format::csv_cell(m.safety_factor),
            format::csv_cell(m.motor_torque_before_safety),
            format::csv_cell(m.motor_torque),
            format::csv_cell(m.motor_peak_torque),
            format::csv_cell(m.motor_speed_rpm),
            format::csv_cell(m.motor_power),
            format::csv_cell(m.motor_peak_power),
            opt_text(r.rated),
            opt_text(r.peak),
            opt_text(r.max_speed),
            opt_text(r.torque_margin),
            opt_text(r.peak_margin),
            opt_text(r.speed_margin),
            r.pass.to_string(),
        ];
        if with_catalogue {
            let extra: Vec<String> = match c {
                Some(c) => c.values().iter().map(csv_field).collect(),
                None => vec![String::new(); CATALOGUE_COLUMNS.len()],
            };
            w.write_record(fields.iter().chain(extra.iter()))?;
        } else {
            w.write_record(&fields)?;
        }
    }
    crate::io::finish_csv(w)
}

/// A JSON value as a CSV field: strings bare, null empty.
fn csv_field(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        Value::String(s) => s.clone(),
        Value::Number(n) => n.as_f64().map_or_else(|| n.to_string(), format::csv_cell),
        other => other.to_string(),
    }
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
///   "motors": [ {<CSV_COLUMNS keys>, "gear_stages": [..],
///                "catalogue": {<CATALOGUE_COLUMNS keys>} (catalogue motors only)}, .. ],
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
    let cat = catalogue_rows(spec, sizing);
    let motors: Vec<Value> = rows(spec, sizing, constraints)
        .iter()
        .zip(&cat)
        .map(|(r, c)| {
            let m = r.m;
            let mut v = json!({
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
            });
            if let Some(c) = c {
                let obj: serde_json::Map<String, Value> = CATALOGUE_COLUMNS
                    .iter()
                    .map(|k| k.to_string())
                    .zip(c.values())
                    .collect();
                v["catalogue"] = Value::Object(obj);
            }
            v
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
        "constraints": constraints.report(),
        "feasible": constraints.is_feasible(),
    })
}

fn fmt_opt(v: Option<f64>) -> String {
    v.map(format::sheet).unwrap_or_else(|| "—".into())
}

/// [`fmt_pct`] with the flag of a margin under [`TIGHT_MARGIN_PCT`]
/// (`+0.0 % **tight**`).
fn flagged_pct(v: Option<f64>) -> String {
    match v {
        Some(x) if x.is_nan() || x < 0.0 => format!("{} **fails**", fmt_pct(v)),
        Some(x) if x < TIGHT_MARGIN_PCT => format!("{} **tight**", fmt_pct(v)),
        _ => fmt_pct(v),
    }
}

fn fmt_pct(v: Option<f64>) -> String {
    v.map(|x| format!("{:+.1} %", x))
        .unwrap_or_else(|| "—".into())
}

/// The "Catalogue motors" section of the Markdown sheet (nothing without a
/// catalogue motor).
fn catalogue_markdown(o: &mut String, cat: &[Option<CatalogueRow<'_>>; 2]) {
    let rows: Vec<&CatalogueRow<'_>> = cat.iter().flatten().collect();
    if rows.is_empty() {
        return;
    }
    let _ = writeln!(o, "\n## Catalogue motors\n");
    let _ = writeln!(
        o,
        "| motor | part | voltage [V] | k_t [N m/A] | stall torque [N m] | free speed [rpm] | current limit [A] | continuous current [A] | rotor inertia J [kg m^2] | reflected J G^2 [kg m^2] |"
    );
    let _ = writeln!(o, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    for c in &rows {
        let l = &c.line;
        let _ = writeln!(
            o,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            c.motor,
            format::markdown_text(c.part),
            format::sheet(l.voltage),
            format::sheet(l.torque_constant),
            format::sheet(l.stall_torque),
            format::sheet(l.free_speed_rpm),
            format::sheet(l.current_limit),
            fmt_opt(l.continuous_current),
            if l.rotor_inertia_given {
                format::sheet(c.rotor)
            } else {
                "0 (not in the datasheet)".to_string()
            },
            format::sheet(c.reflected),
        );
    }
    let _ = writeln!(
        o,
        "\nOperating points on the torque-speed line `n = free_speed (1 - T / stall_torque)`, current `I = free_current + T / k_t`; the peak point is at rest, where the peak torque is rated.\n"
    );
    let _ = writeln!(
        o,
        "| operating point | torque [N m] | speed [rpm] | current [A] | line speed at this torque [rpm] | margin to the line | torque at the current limit [N m] | margin to the current limit |"
    );
    let _ = writeln!(o, "|---|---:|---:|---:|---:|---:|---:|---:|");
    for c in &rows {
        let p = &c.points;
        let _ = writeln!(
            o,
            "| {} continuous | {} | {} | {} | {} | {} | — | — |",
            c.motor,
            format::sheet(p.continuous_torque),
            format::sheet(p.continuous_speed_rpm),
            format::sheet(p.continuous_current),
            format::sheet(p.line_speed_rpm),
            fmt_pct(p.line_speed_margin_pct),
        );
        let _ = writeln!(
            o,
            "| {} peak | {} | 0 | {} | {} | — | {} | {} |",
            c.motor,
            format::sheet(p.peak_torque),
            format::sheet(p.peak_current),
            format::sheet(c.line.speed_at_torque(p.peak_torque)),
            format::sheet(p.current_limit_torque),
            fmt_pct(p.current_limit_margin_pct),
        );
    }
    let _ = writeln!(o);
    for c in &rows {
        if let Some(src) = c.source {
            let _ = writeln!(
                o,
                "- {} ({}): {}",
                format::markdown_text(c.part),
                c.motor,
                format::markdown_text(src)
            );
        }
        if !c.line.rotor_inertia_given {
            let _ = writeln!(
                o,
                "- {} ({}): the datasheet gives no rotor inertia; taken as 0 (add `rotor_inertia` to the catalogue for the physical model and the acceleration torque)",
                format::markdown_text(c.part),
                c.motor
            );
        }
    }
}

/// Which steering rate the sheet sized the steering motor for, and why
/// (SPEC 11.2): the kinematic rate `phi_dot_max = (v_max + yaw_rate_max h)
/// / b + yaw_rate_max` with its numbers, or the given constant beside the
/// rate a holonomic base would need at `v_max`.
fn steering_rate_note(p: &CasterParams, spec: &SizingSpec, sizing: &Sizing) -> String {
    let tau = std::f64::consts::TAU;
    let v = spec.drive.v_max;
    let w = spec.yaw_rate_max;
    let g_steer = sizing.steer.gear_ratio;
    let need = kinematic_steering_rate(p, v, w);
    match spec.steer.turn_rate {
        TurnRate::Kinematic => format!(
            "Steering rate: sized for {} rev/s (`\"turn_rate\": \"kinematic\"`), the fastest steering relative to the chassis that a holonomic base needs to take any twist at once whatever way its casters point: phi_dot_max = (v_max + yaw_rate_max h) / b + yaw_rate_max = ({} m/s + {} rad/s x {} m) / {} m + {} rad/s = {} rad/s. Through G_steer = {} the steering motor turns at {} rpm.",
            format::sheet(sizing.turn_rate),
            format::sheet(v),
            format::sheet(w),
            format::sheet(p.h),
            format::sheet(p.b),
            format::sheet(w),
            format::sheet(need),
            format::sheet(g_steer),
            format::sheet(sizing.steer.motor_speed_rpm),
        ),
        TurnRate::Given(n) => format!(
            "Steering rate: sized for the given {} rev/s (`sizing.steer.turn_rate`, the thesis's constant). A holonomic base taking any twist at once at v_max = {} m/s needs up to phi_dot_max / (2 pi) = v_max / (2 pi b) = {} rev/s ({} times as fast), at which the steering motor would turn at {} rpm; `\"turn_rate\": \"kinematic\"` sizes for that rate.",
            format::sheet(n),
            format::sheet(v),
            format::sheet(need / tau),
            format::sheet(need / tau / n),
            format::sheet(60.0 * need / tau * g_steer),
        ),
    }
}

/// The Markdown sheet: design parameters, sizing inputs, a summary table
/// with one row per motor (`| drive | ...` and `| steer | ...`), the
/// derivation of each requirement, and the constraints: every one that
/// involves a motor ([`checks`], with `limits` for those beyond the
/// ratings) with its value, limit and margin, a margin under
/// [`TIGHT_MARGIN_PCT`] flagged in bold, and the tight ones named again
/// under the summary.
#[must_use]
pub fn markdown(
    name: &str,
    p: &CasterParams,
    n_wheels: usize,
    spec: &SizingSpec,
    sizing: &Sizing,
    constraints: &Constraints,
    limits: &SheetLimits,
) -> String {
    let rs = rows(spec, sizing, constraints);
    let checks = checks(sizing, constraints, limits);
    let mut o = String::new();
    // Writing to a String cannot fail.
    let _ = writeln!(o, "# Motor specification: {name}\n");
    let _ = writeln!(
        o,
        "Per wheel of a base of {n_wheels} powered caster module{} (thesis Appendix A).\n",
        if n_wheels == 1 { "" } else { "s" }
    );

    let _ = writeln!(o, "## Summary\n");
    let _ = writeln!(o, "{MARGIN_CONVENTION}\n");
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
            flagged_pct(r.torque_margin),
            flagged_pct(r.peak_margin),
            flagged_pct(r.speed_margin),
            r.pass,
        );
    }
    let tight: Vec<String> = checks
        .iter()
        .filter(|c| !c.flag().is_empty())
        .map(|c| format!("{} ({})", c.name, fmt_pct(Some(c.margin_pct()))))
        .collect();
    if !tight.is_empty() {
        let _ = writeln!(
            o,
            "\n**Under {} % margin: {}.** Nothing is left there for what the model leaves out (friction, voltage sag, wear, a heavier payload); the Constraints table has each value and limit.",
            TIGHT_MARGIN_PCT,
            tight.join(", ")
        );
    }

    catalogue_markdown(&mut o, &catalogue_rows(spec, sizing));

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
        stages_text(d.stages, format::sheet),
        stages_text(s.stages, format::sheet),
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
            format::sheet(
                spec.drive
                    .resolved_motor()
                    .map_or(0.0, |m| m.rating.rotor()),
            ),
            format::sheet(
                spec.steer
                    .resolved_motor()
                    .map_or(0.0, |m| m.rating.rotor()),
            ),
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

    let _ = writeln!(o, "\n{}", steering_rate_note(p, spec, sizing));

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
        format::sheet(spec.payload.unwrap_or(0.0)),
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
        "- steer: mu = {}, swivel distance {swivel}, turn rate {} rev/s{}, angular acceleration {} rad/s^2",
        format::sheet(spec.steer.friction_coefficient),
        format::sheet(sizing.turn_rate),
        match spec.steer.turn_rate {
            TurnRate::Kinematic => " (\"kinematic\")",
            TurnRate::Given(_) => "",
        },
        format::sheet(spec.steer.angular_acceleration)
    );

    let _ = writeln!(o, "\n## Constraints\n");
    if checks.is_empty() {
        let _ = writeln!(
            o,
            "No constraint applies (no motor rating, no stability minimum, no acceleration minimum)."
        );
    } else {
        let _ = writeln!(
            o,
            "Every constraint that involves a motor. Margin = -g: for an upper bound 1 - value / limit, for a lower bound (an acceleration the base must reach) 1 - limit / value, for the stability margin (margin - margin_min) / margin_min; under {TIGHT_MARGIN_PCT} % it is flagged, below 0 the constraint fails.\n"
        );
        let _ = writeln!(
            o,
            "| constraint | what is bounded | value | limit | g (met when <= 0) | margin | note |"
        );
        let _ = writeln!(o, "|---|---|---:|---:|---:|---:|---|");
        for c in &checks {
            let _ = writeln!(
                o,
                "| {} | {} | {} | {} | {} | {} | {} |",
                c.name,
                c.what,
                format::sheet(c.value),
                format::sheet(c.limit),
                format::sheet(c.g),
                fmt_pct(Some(c.margin_pct())),
                c.flag(),
            );
        }
        let _ = writeln!(
            o,
            "\nFeasible: {}.",
            if constraints.is_feasible() {
                "yes"
            } else {
                "no"
            }
        );
    }
    o
}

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
//!   ([`crate::format::csv_cell`]), Markdown to 5.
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
use crate::constraint::{ConstraintKind, Constraints};
use crate::format;
use crate::model::CasterParams;
use crate::sizing::{MotorSizing, Sizing, SizingSpec, TurnRate, kinematic_steering_rate};

mod markdown;

pub use markdown::markdown;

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
    /// With load cases, the case that decides it (the largest `g`).
    pub case: Option<String>,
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

    /// `"fails"` below 0 (or NaN), `"tight"` below [`TIGHT_MARGIN_PCT`],
    /// `"ok"` otherwise: the words of [`Check::flag`].
    #[must_use]
    pub fn status(&self) -> &'static str {
        margin_status(self.margin_pct())
    }

    /// The check as a `checks` entry of the JSON sheet ([`json`]).
    #[must_use]
    pub fn to_json(&self) -> Value {
        let mut v = json!({
            "name": self.name,
            "what": self.what,
            "value": num(self.value),
            "limit": num(self.limit),
            "g": num(self.g),
            "margin_pct": num(self.margin_pct()),
            "status": self.status(),
        });
        if let Some(case) = &self.case {
            v["case"] = json!(case);
        }
        v
    }
}

/// The flag of a margin of `pct` percent (see [`Check::flag`]): empty at
/// 10 % and more.
#[must_use]
pub fn margin_flag(pct: f64) -> String {
    match margin_status(pct) {
        "ok" => String::new(),
        status => format!("**{status}: {} margin**", fmt_pct(Some(pct))),
    }
}

/// `"fails"` below 0 (or NaN), `"tight"` below [`TIGHT_MARGIN_PCT`],
/// `"ok"` otherwise.
fn margin_status(pct: f64) -> &'static str {
    if pct.is_nan() || pct < 0.0 {
        "fails"
    } else if pct < TIGHT_MARGIN_PCT {
        "tight"
    } else {
        "ok"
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
                    case: None,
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
                case: None,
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

/// What every rendering of the motor sheet ([`markdown`], [`csv`],
/// [`json`]) is made of: the design's name, parameters and wheel count,
/// its sizing block, the sizing computed from it, the constraints and the
/// limits of those beyond the motors' ratings.
#[derive(Clone, Copy, Debug)]
pub struct Sheet<'a> {
    pub name: &'a str,
    pub caster: &'a CasterParams,
    pub wheels: usize,
    pub spec: &'a SizingSpec,
    pub sizing: &'a Sizing,
    pub constraints: &'a Constraints,
    pub limits: SheetLimits,
    /// The payload [kg] the motor rows are sized for ([`SheetBasis::payload`]).
    pub payload: f64,
    /// With load cases, which case is which ([`SheetBasis::cases`]).
    pub cases: Option<&'a SheetCases>,
}

impl<'a> Sheet<'a> {
    /// The sheet of design `d` from what [`SheetBasis::of`] computed for
    /// it; `None` when `d` has no sizing block.
    #[must_use]
    pub fn of(d: &'a crate::design::Design, basis: &'a SheetBasis) -> Option<Self> {
        Some(Sheet {
            name: &d.name,
            caster: &d.caster,
            wheels: d.wheel_count(),
            spec: d.sizing.as_ref()?,
            sizing: &basis.sizing,
            constraints: &basis.constraints,
            limits: SheetLimits::of(d),
            payload: basis.payload,
            cases: basis.cases.as_ref(),
        })
    }

    /// The sheet's constraint table ([`checks`]), each check with its
    /// deciding load case when the design has load cases.
    #[must_use]
    pub fn checks(&self) -> Vec<Check> {
        let mut checks = checks(self.sizing, self.constraints, &self.limits);
        for c in &mut checks {
            c.case = self.deciding_case(c.name);
        }
        checks
    }

    /// The constraints as `evaluate --json` lists them, each with its
    /// deciding case when the design has load cases.
    #[must_use]
    pub fn constraint_report(&self) -> Vec<crate::constraint::ConstraintReport> {
        let mut report = self.constraints.report();
        for r in &mut report {
            r.case = self.deciding_case(&r.name);
        }
        report
    }

    /// With load cases, the case that decides the constraint named `name`.
    fn deciding_case(&self, name: &str) -> Option<String> {
        let cases = self.cases?;
        ConstraintKind::from_name(name).map(|k| cases.deciding[k.index()].clone())
    }
}

/// What a motor sheet is computed from (SPEC 3, 11.4): the sizing the
/// motor rows show, the constraints on the sheet
/// ([`Constraints::motor_sheet`]) and, with load cases, which case each
/// comes from.
///
/// With load cases every constraint is its largest `g` over the cases, as
/// in `evaluate`, and the motor rows are sized for the heaviest case
/// (largest total mass; the first of equals): every motor requirement of
/// SPEC 3 (force, wheel and acceleration torques, and so the motor torques,
/// power and the speed limit on a motor's line at that torque) grows with
/// the mass carried and none falls, so the heaviest case asks the most of
/// each motor, whatever case decides the objective.
#[derive(Clone, Debug, PartialEq)]
pub struct SheetBasis {
    /// The sizing of the motor rows.
    pub sizing: Sizing,
    /// The constraints on the sheet.
    pub constraints: Constraints,
    /// The payload [kg] the rows are sized for: `sizing.payload`, or the
    /// heaviest case's.
    pub payload: f64,
    /// With load cases, which case is which.
    pub cases: Option<SheetCases>,
}

/// The load cases behind a sheet ([`SheetBasis`]).
#[derive(Clone, Debug, PartialEq)]
pub struct SheetCases {
    /// The case the motor rows are sized for (the heaviest).
    pub sized_for: String,
    /// How many cases the design has.
    pub count: usize,
    /// Per [`ConstraintKind::index`], the name of the case with the
    /// largest `g`.
    pub deciding: Vec<String>,
}

impl SheetBasis {
    /// The basis of design `d`'s sheet; `None` without a sizing block.
    #[must_use]
    pub fn of(d: &crate::design::Design) -> Option<Self> {
        let spec = d.sizing.as_ref()?;
        let a = crate::evaluate::assess_once(d);
        let constraints = a.constraints.motor_sheet();
        let (Some(deciding), false) = (a.deciding, d.model.cases().is_empty()) else {
            let payload = d
                .model
                .physical()
                .map_or(spec.payload.unwrap_or(0.0), |pm| pm.data.payload);
            return Some(SheetBasis {
                sizing: a.sizing?,
                constraints,
                payload,
                cases: None,
            });
        };
        let cases = d.model.cases();
        let mut heaviest: Option<(usize, Sizing)> = None;
        for (i, c) in cases.iter().enumerate() {
            let sz = crate::evaluate::assess_once(&d.with_case(c)).sizing?;
            if heaviest.is_none_or(|(_, h)| sz.total_mass > h.total_mass) {
                heaviest = Some((i, sz));
            }
        }
        let (i, sizing) = heaviest?;
        Some(SheetBasis {
            sizing,
            constraints,
            payload: cases[i].physical.payload,
            cases: Some(SheetCases {
                sized_for: cases[i].name.clone(),
                count: cases.len(),
                deciding: deciding
                    .constraints
                    .iter()
                    .map(|&j| cases[j].name.clone())
                    .collect(),
            }),
        })
    }
}

/// The CSV sheet: a header of [`CSV_COLUMNS`] and one row per motor
/// (`drive`, `steer`), with each motor's own margins. The design parameters,
/// sizing inputs and the constraints of the base as a whole (the
/// acceleration the motors reach, tipping, the stability margin) are in the
/// Markdown and JSON sheets ([`markdown`], [`json`]); CSV keeps one table
/// shape.
pub fn csv(sheet: &Sheet<'_>) -> Result<String, csv::Error> {
    let (spec, sizing, constraints) = (sheet.spec, sheet.sizing, sheet.constraints);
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
///   "constraints": [ {"name", "value", "satisfied"} ],
///   "checks": [ {"name", "what", "value", "limit", "g", "margin_pct", "status"} ],
///   "feasible": bool }
/// ```
///
/// `constraints` holds each constraint's `g` (met when `<= 0`); `checks` is
/// the Markdown sheet's constraint table: every constraint that involves a
/// motor, the motors' ratings and the base's capability alike, with the
/// value it measured, its limit (null when unknown), `g`, the margin `-100 g`
/// [%] and `status` `"ok"`, `"tight"` (margin under [`TIGHT_MARGIN_PCT`])
/// or `"fails"`.
#[must_use]
pub fn json(sheet: &Sheet<'_>) -> Value {
    let (name, p, n_wheels) = (sheet.name, sheet.caster, sheet.wheels);
    let (spec, sizing, constraints) = (sheet.spec, sheet.sizing, sheet.constraints);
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
            "payload_kg": num(sheet.payload),
            "load_case": sheet.cases.map(|c| c.sized_for.as_str()),
        },
        "motors": motors,
        "constraints": sheet.constraint_report(),
        "checks": sheet.checks().iter().map(Check::to_json).collect::<Vec<_>>(),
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

//! The `sizing` block's file form (SPEC 3, 6, 10, 11.2): the serde of its
//! hand-read parts (`steer.turn_rate`, the motor blocks) and the range
//! checks of every key. The block's types are plain data in
//! [`crate::sizing`] and [`crate::catalogue`], where the physics uses them;
//! their derived serde (key names, defaults, `deny_unknown_fields`) sits on
//! the types. A catalogue pick is read from its file and made inline by
//! [`super::resolve_pick`].

use serde::de;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::catalogue::{CurrentLimits, Datasheet, MotorChoice, MotorRating, MotorSpec, Mount};
use crate::error::{KeyError, check_positive};
use crate::sizing::{SizingSpec, TurnRate};

// ------------------------------------------------------------ turn rate --
const TURN_RATE_EXPECTED: &str = "a number [rev/s] > 0 or \"kinematic\"";

impl Serialize for TurnRate {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            TurnRate::Given(x) => s.serialize_f64(*x),
            TurnRate::Kinematic => s.serialize_str("kinematic"),
        }
    }
}

impl<'de> Deserialize<'de> for TurnRate {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = TurnRate;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(TURN_RATE_EXPECTED)
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<TurnRate, E> {
                Ok(TurnRate::Given(v))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<TurnRate, E> {
                Ok(TurnRate::Given(v as f64))
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<TurnRate, E> {
                Ok(TurnRate::Given(v as f64))
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<TurnRate, E> {
                if v == "kinematic" {
                    Ok(TurnRate::Kinematic)
                } else {
                    Err(E::custom(format!(
                        "expected {TURN_RATE_EXPECTED} (got \"{}\")",
                        crate::error::quote(v)
                    )))
                }
            }
        }
        d.deserialize_any(V)
    }
}

// --------------------------------------------------------- range checks --

fn err(key: &str, message: String) -> Result<(), KeyError> {
    Err((format!("sizing.{key}"), message))
}

/// [`crate::error::check_value`] of `sizing.{key}`.
fn bounded(key: &str, v: f64, holds: bool, rule: &str) -> Result<(), KeyError> {
    crate::error::check_value(&format!("sizing.{key}"), v, holds, rule)
}

fn finite(key: &str, v: f64) -> Result<(), KeyError> {
    bounded(key, v, true, "finite")
}

fn positive(key: &str, v: f64) -> Result<(), KeyError> {
    bounded(key, v, v > 0.0, "> 0")
}

fn non_negative(key: &str, v: f64) -> Result<(), KeyError> {
    bounded(key, v, v >= 0.0, ">= 0")
}

fn efficiency(key: &str, v: f64) -> Result<(), KeyError> {
    bounded(key, v, v > 0.0 && v <= 1.0, "in (0, 1]")
}

fn stages(key: &str, s: &[f64]) -> Result<(), KeyError> {
    if s.is_empty() {
        return err(
            key,
            "must list at least one gear stage ratio (use [1] for a direct drive)".into(),
        );
    }
    for (i, &v) in s.iter().enumerate() {
        positive(&format!("{key}[{i}]"), v)?;
    }
    Ok(())
}

fn rating(key: &str, m: &MotorRating) -> Result<(), KeyError> {
    positive(&format!("{key}.rated_torque"), m.rated_torque)?;
    if let Some(pk) = m.peak_torque {
        positive(&format!("{key}.peak_torque"), pk)?;
        if pk < m.rated_torque {
            return err(
                &format!("{key}.peak_torque"),
                format!("must be >= rated_torque (got {pk} < {})", m.rated_torque),
            );
        }
    }
    positive(&format!("{key}.max_speed_rpm"), m.max_speed_rpm)?;
    if let Some(j) = m.rotor_inertia {
        non_negative(&format!("{key}.rotor_inertia"), j)?;
    }
    Ok(())
}

fn motor_block(key: &str, m: &MotorSpec) -> Result<(), KeyError> {
    match m.choice() {
        MotorChoice::Rating(r) => rating(key, r),
        _ => m.validate_block(&format!("sizing.{key}")),
    }
}

impl SizingSpec {
    /// Checks every value of the block; on failure returns the key path from
    /// the file root (`sizing.drive.stages[1]`) and what is wrong with it.
    ///
    /// Rules: every number finite; `g > 0`; `payload >= 0` (an empty base
    /// is allowed); `rolling_coefficient`, `friction_coefficient`, `v_max`,
    /// `turn_rate` > 0; `efficiency` in (0, 1]; `safety_factor > 0` (a
    /// factor below 1, a derating, is accepted); at least one gear stage and
    /// every stage > 0; `acceleration`, `angular_acceleration` >= 0;
    /// `swivel_distance` > 0 when given; motor `rated_torque`,
    /// `peak_torque`, `max_speed_rpm` > 0 and `peak_torque >= rated_torque`;
    /// a catalogue or datasheet motor as [`MotorSpec::validate_block`] says
    /// (the catalogue itself is read by [`crate::spec::resolve_sizing`]).
    pub fn validate(&self) -> Result<(), (String, String)> {
        positive("g", self.g)?;
        if let Some(m) = self.payload {
            non_negative("payload", m)?;
        }

        let d = &self.drive;
        positive("drive.rolling_coefficient", d.rolling_coefficient)?;
        positive("drive.v_max", d.v_max)?;
        stages("drive.stages", &d.stages)?;
        efficiency("drive.efficiency", d.efficiency)?;
        positive("drive.safety_factor", d.safety_factor)?;
        non_negative("drive.acceleration", d.acceleration)?;
        finite("drive.coupling", d.coupling)?;
        if let Some(m) = &d.motor {
            motor_block("drive.motor", m)?;
        }

        let s = &self.steer;
        positive("steer.friction_coefficient", s.friction_coefficient)?;
        if let Some(ds) = s.swivel_distance {
            positive("steer.swivel_distance", ds)?;
        }
        if let TurnRate::Given(n) = s.turn_rate {
            positive("steer.turn_rate", n)?;
        }
        non_negative("yaw_rate_max", self.yaw_rate_max)?;
        if self.yaw_rate_max > 0.0 && s.turn_rate != TurnRate::Kinematic {
            return err(
                "yaw_rate_max",
                "is used only with \"turn_rate\": \"kinematic\" (sizing.steer.turn_rate is a number)"
                    .into(),
            );
        }
        stages("steer.stages", &s.stages)?;
        efficiency("steer.efficiency", s.efficiency)?;
        positive("steer.safety_factor", s.safety_factor)?;
        non_negative("steer.angular_acceleration", s.angular_acceleration)?;
        if let Some(m) = &s.motor {
            motor_block("steer.motor", m)?;
        }

        // Products of valid stages can still overflow.
        positive("drive.stages", d.gear_ratio())?;
        positive("steer.stages", s.gear_ratio())?;
        Ok(())
    }
}

// ---------------------------------------------------------- motor block --

impl MotorSpec {
    /// Checks what can be checked without reading a catalogue; keys start
    /// with `key` (`sizing.drive.motor`). Ratings are checked by
    /// [`SizingSpec::validate`]; an inline datasheet by
    /// [`Datasheet::validate`] and [`CurrentLimits::validate`]; a catalogue
    /// pick's path and numbers for being non-empty and finite.
    pub fn validate_block(&self, key: &str) -> Result<(), KeyError> {
        match self.choice() {
            MotorChoice::Rating(_) => Ok(()),
            MotorChoice::Datasheet {
                name,
                datasheet,
                limits,
            } => {
                if name.trim().is_empty() {
                    return Err((format!("{key}.name"), "must not be empty".into()));
                }
                datasheet.validate(&format!("{key}.datasheet"))?;
                limits.validate(datasheet, name, key)
            }
            MotorChoice::Catalogue {
                catalogue,
                name,
                limits,
            } => {
                if catalogue.trim().is_empty() {
                    return Err((
                        format!("{key}.catalogue"),
                        "must name a catalogue file".into(),
                    ));
                }
                if name.trim().is_empty() {
                    return Err((format!("{key}.name"), "must not be empty".into()));
                }
                if let Some(i) = limits.current_limit {
                    check_positive(&format!("{key}.current_limit"), i)?;
                }
                if let Some(i) = limits.continuous_current {
                    check_positive(&format!("{key}.continuous_current"), i)?;
                }
                Ok(())
            }
        }
    }
}

/// Every key a motor block may hold, of any form; the form is told by the
/// keys present.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MotorBlock {
    rated_torque: Option<f64>,
    peak_torque: Option<f64>,
    max_speed_rpm: Option<f64>,
    rotor_inertia: Option<f64>,
    catalogue: Option<String>,
    name: Option<String>,
    datasheet: Option<Datasheet>,
    current_limit: Option<f64>,
    continuous_current: Option<f64>,
    mount: Option<Mount>,
}

impl<'de> Deserialize<'de> for MotorSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let b = MotorBlock::deserialize(d)?;
        let mount = b.mount;
        Self::from_block(b).map(|m| m.with_mount(mount))
    }
}

impl MotorSpec {
    fn from_block<E: de::Error>(b: MotorBlock) -> Result<Self, E> {
        let catalogue_form = b.catalogue.is_some()
            || b.datasheet.is_some()
            || b.name.is_some()
            || b.current_limit.is_some()
            || b.continuous_current.is_some();
        if !catalogue_form {
            let rating = MotorRating {
                rated_torque: b
                    .rated_torque
                    .ok_or_else(|| E::missing_field("rated_torque"))?,
                peak_torque: b.peak_torque,
                max_speed_rpm: b
                    .max_speed_rpm
                    .ok_or_else(|| E::missing_field("max_speed_rpm"))?,
                rotor_inertia: b.rotor_inertia,
            };
            return Ok(rating.into());
        }
        for (k, given) in [
            ("rated_torque", b.rated_torque.is_some()),
            ("peak_torque", b.peak_torque.is_some()),
            ("max_speed_rpm", b.max_speed_rpm.is_some()),
            ("rotor_inertia", b.rotor_inertia.is_some()),
        ] {
            if given {
                return Err(E::custom(format!(
                    "`{k}` is a rating key: a catalogue or datasheet motor takes its ratings \
                     from the datasheet (give either ratings, or `name` with `catalogue` or `datasheet`)"
                )));
            }
        }
        let name = b.name.ok_or_else(|| E::missing_field("name"))?;
        let limits = CurrentLimits::new(b.current_limit, b.continuous_current);
        match (b.catalogue, b.datasheet) {
            (Some(c), None) => Ok(MotorSpec::catalogue(c, name, limits)),
            (None, Some(ds)) => Ok(MotorSpec::inline(name, ds, limits)),
            (Some(_), Some(_)) => Err(E::custom(
                "give either `catalogue` (a catalogue file) or `datasheet` (inline), not both",
            )),
            (None, None) => Err(E::custom(
                "a named motor needs `catalogue` (a catalogue file) or `datasheet` (inline figures)",
            )),
        }
    }
}

impl Serialize for MotorSpec {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        #[derive(Serialize)]
        struct RatingOut<'a> {
            #[serde(flatten)]
            rating: &'a MotorRating,
            #[serde(skip_serializing_if = "Option::is_none")]
            mount: Option<Mount>,
        }
        let (head, name, limits) = match self.choice() {
            MotorChoice::Rating(r) => {
                return RatingOut {
                    rating: r,
                    mount: self.mount(),
                }
                .serialize(s);
            }
            MotorChoice::Catalogue {
                catalogue,
                name,
                limits,
            } => (Some(catalogue), name, limits),
            MotorChoice::Datasheet { name, limits, .. } => (None, name, limits),
        };
        let mut m = s.serialize_map(None)?;
        if let Some(c) = head {
            m.serialize_entry("catalogue", c)?;
        }
        m.serialize_entry("name", name)?;
        if let MotorChoice::Datasheet { datasheet, .. } = self.choice() {
            m.serialize_entry("datasheet", datasheet)?;
        }
        if let Some(i) = limits.current_limit {
            m.serialize_entry("current_limit", &i)?;
        }
        if let Some(i) = limits.continuous_current {
            m.serialize_entry("continuous_current", &i)?;
        }
        if let Some(mount) = self.mount() {
            m.serialize_entry("mount", &mount)?;
        }
        m.end()
    }
}

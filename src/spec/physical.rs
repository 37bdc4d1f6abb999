//! The `physical` block of the file schema (SPEC 7) and its range checks,
//! which turn what the file says into the bodies of [`crate::physical`]
//! ([`PhysicalSpec::validate`]). The limits of the physical model's values
//! are here too: `load_cases` (SPEC 11.4) and the sizing block's motors
//! ([`check_motor_rotors`]) are held to them.

use serde::{Deserialize, Serialize};

use crate::error::KeyError;
use crate::physical::{Bodies, Body, CasterLinks, MAX_ROTORS, MotorRotors, Rotor};

/// `physical.chassis`: everything that moves with the base frame {B}.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChassisSpec {
    /// Mass `M` [kg] (frame, payload, steering housings), required.
    pub mass: f64,
    /// Yaw inertia `I_c` about its own centre of mass [kg m^2], required.
    pub yaw_inertia: f64,
    /// Centre of mass `c = (c_x, c_y)` in {B} [m] (default `[0, 0]`).
    #[serde(default)]
    pub com: [f64; 2],
    /// Height `z_c` of the centre of mass above the floor [m]; needed by the
    /// tip-over check (SPEC 8), no default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub com_height: Option<f64>,
}

/// `physical.fork`: link 2, whose heading is the wheel's heading.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForkSpec {
    /// Distance `e` of its centre of mass from the wheel axle along the
    /// rolling direction towards the steering axis [m] (default `b`: on the
    /// steering axis, as the thesis has it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub com_offset: Option<f64>,
    /// Yaw inertia `I_f` about its centre of mass [kg m^2] (default the
    /// thesis's `I2 = m2 (4 b^2 + r^2) / 12`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw_inertia: Option<f64>,
}

/// `physical.wheel`: link 1, mass `m1` at the axle.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelSpec {
    /// Spin inertia `I_s` about the axle [kg m^2] (default `m1 r^2 / 2`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spin_inertia: Option<f64>,
    /// Yaw inertia `I_w` about a vertical axis through the axle [kg m^2]
    /// (default the thesis's `I1 = m1 (3 r^2 + t^2) / 12`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw_inertia: Option<f64>,
}

/// One entry of `physical.rotors`: a rotating element of every caster with
/// inertia `J` about its own axis and absolute rate
/// `omega = steer phi_dot + wheel rho_dot + chassis theta_dot`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorSpec {
    /// A label for tables (default `rotor N`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Inertia `J_k` about its own axis [kg m^2].
    pub inertia: f64,
    /// `c_phi`: rate per unit steering rate (relative to the chassis).
    #[serde(default, skip_serializing_if = "crate::strict::is_zero")]
    pub steer: f64,
    /// `c_rho`: rate per unit wheel rate (relative to the fork).
    #[serde(default, skip_serializing_if = "crate::strict::is_zero")]
    pub wheel: f64,
    /// `c_theta`: rate per unit chassis yaw rate.
    #[serde(default, skip_serializing_if = "crate::strict::is_zero")]
    pub chassis: f64,
}

/// The `physical` block (SPEC 7).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhysicalSpec {
    pub chassis: ChassisSpec,
    #[serde(default)]
    pub fork: ForkSpec,
    #[serde(default)]
    pub wheel: WheelSpec,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub rotors: Vec<RotorSpec>,
}

/// Largest length accepted anywhere in the model [m].
pub const MAX_LENGTH: f64 = 100.0;
/// Largest mass accepted [kg].
pub const MAX_MASS: f64 = 1e6;
/// Largest inertia accepted [kg m^2].
pub const MAX_INERTIA: f64 = 1e6;
/// Largest rate coefficient of a rotor accepted (a gear ratio).
pub const MAX_COEFFICIENT: f64 = 1e5;

/// The range of one kind of value of the physical model: finite, above `lo`
/// (or at least `lo` unless `lo_strict`) and at most `hi`; `what` names the
/// kind and its unit in messages.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ValueRange {
    pub lo: f64,
    pub lo_strict: bool,
    pub hi: f64,
    pub what: &'static str,
}

impl ValueRange {
    /// A body's mass: `(0, MAX_MASS]`.
    pub const MASS: ValueRange = ValueRange::above(0.0, MAX_MASS, "mass [kg]");
    /// A payload's mass, which may be nothing: `[0, MAX_MASS]`.
    pub const PAYLOAD: ValueRange = ValueRange::at_least(0.0, MAX_MASS, "mass [kg]");
    /// An inertia: `[0, MAX_INERTIA]`.
    pub const INERTIA: ValueRange = ValueRange::at_least(0.0, MAX_INERTIA, "inertia [kg m^2]");
    /// A height above the floor: `(0, MAX_LENGTH]`.
    pub const HEIGHT: ValueRange = ValueRange::above(0.0, MAX_LENGTH, "length [m]");
    /// A coordinate or an offset: `[-MAX_LENGTH, MAX_LENGTH]`.
    pub const COORDINATE: ValueRange = ValueRange::at_least(-MAX_LENGTH, MAX_LENGTH, "length [m]");
    /// A rotor's rate coefficient: `[-MAX_COEFFICIENT, MAX_COEFFICIENT]`.
    pub const COEFFICIENT: ValueRange =
        ValueRange::at_least(-MAX_COEFFICIENT, MAX_COEFFICIENT, "rate coefficient");

    /// `(lo, hi]`.
    #[must_use]
    pub const fn above(lo: f64, hi: f64, what: &'static str) -> Self {
        ValueRange {
            lo,
            lo_strict: true,
            hi,
            what,
        }
    }

    /// `[lo, hi]`.
    #[must_use]
    pub const fn at_least(lo: f64, hi: f64, what: &'static str) -> Self {
        ValueRange {
            lo,
            lo_strict: false,
            hi,
            what,
        }
    }

    /// What is wrong with `v`; `None` when it is in range.
    #[must_use]
    pub fn message(&self, v: f64) -> Option<String> {
        let (lo, hi) = (self.lo, self.hi);
        let ok = v.is_finite() && (if self.lo_strict { v > lo } else { v >= lo }) && v <= hi;
        let rel = if self.lo_strict { ">" } else { ">=" };
        (!ok).then(|| {
            format!(
                "must be a finite {} {rel} {} and <= {} (got {})",
                self.what,
                crate::error::compact(lo),
                crate::error::compact(hi),
                crate::error::compact(v)
            )
        })
    }

    /// Checks `v`, the value of `key`.
    pub fn check(&self, key: &str, v: f64) -> Result<(), KeyError> {
        self.message(v)
            .map_or(Ok(()), |m| Err((key.to_string(), m)))
    }
}

/// Checks a centre of mass `(c_x, c_y)` in {B}: each coordinate a finite
/// length of at most [`MAX_LENGTH`] in magnitude. On failure the index of
/// the coordinate and what is wrong.
pub fn check_com(com: &[f64; 2]) -> Result<(), (usize, String)> {
    for (i, &x) in com.iter().enumerate() {
        if let Some(m) = ValueRange::COORDINATE.message(x) {
            return Err((i, m));
        }
    }
    Ok(())
}

impl PhysicalSpec {
    /// Checks every value and builds the bodies ([`Bodies::new`]); on
    /// failure returns the key path from the file root and what is wrong.
    /// The ranges are [`ValueRange`]'s: masses `> 0`, inertias `>= 0`,
    /// lengths and rotor coefficients finite and bounded.
    pub fn validate(&self) -> Result<Bodies, KeyError> {
        let c = &self.chassis;
        let check =
            |key: &str, v: f64, range: ValueRange| range.check(&format!("physical.{key}"), v);
        check("chassis.mass", c.mass, ValueRange::MASS)?;
        check("chassis.yaw_inertia", c.yaw_inertia, ValueRange::INERTIA)?;
        check_com(&c.com).map_err(|(i, m)| (format!("physical.chassis.com[{i}]"), m))?;
        let (f, w) = (&self.fork, &self.wheel);
        for (key, v, range) in [
            ("chassis.com_height", c.com_height, ValueRange::HEIGHT),
            ("fork.com_offset", f.com_offset, ValueRange::COORDINATE),
            ("fork.yaw_inertia", f.yaw_inertia, ValueRange::INERTIA),
            ("wheel.spin_inertia", w.spin_inertia, ValueRange::INERTIA),
            ("wheel.yaw_inertia", w.yaw_inertia, ValueRange::INERTIA),
        ] {
            if let Some(v) = v {
                check(key, v, range)?;
            }
        }
        let too_many = || {
            (
                "physical.rotors".to_string(),
                format!(
                    "at most {MAX_ROTORS} rotating elements (got {})",
                    self.rotors.len()
                ),
            )
        };
        if self.rotors.len() > MAX_ROTORS {
            return Err(too_many());
        }
        let mut rotors = Vec::with_capacity(self.rotors.len());
        for (i, r) in self.rotors.iter().enumerate() {
            for (field, v, range) in [
                ("inertia", r.inertia, ValueRange::INERTIA),
                ("steer", r.steer, ValueRange::COEFFICIENT),
                ("wheel", r.wheel, ValueRange::COEFFICIENT),
                ("chassis", r.chassis, ValueRange::COEFFICIENT),
            ] {
                check(&format!("rotors[{i}].{field}"), v, range)?;
            }
            rotors.push(Rotor {
                inertia: r.inertia,
                steer: r.steer,
                wheel: r.wheel,
                chassis: r.chassis,
            });
        }
        let chassis = Body {
            mass: c.mass,
            com: c.com,
            com_height: c.com_height,
            yaw_inertia: c.yaw_inertia,
        };
        let links = CasterLinks {
            fork_offset: f.com_offset,
            fork_yaw: f.yaw_inertia,
            wheel_spin: w.spin_inertia,
            wheel_yaw: w.yaw_inertia,
        };
        Bodies::new(&chassis, links, &rotors).ok_or_else(too_many)
    }

    /// The label of rotor `i` in tables.
    #[must_use]
    pub fn rotor_name(&self, i: usize) -> String {
        self.rotors
            .get(i)
            .and_then(|r| r.name.clone())
            .unwrap_or_else(|| format!("rotor {}", i + 1))
    }

    /// The labels of every rotor in tables, in file order ([`PhysicalSpec::rotor_name`]).
    #[must_use]
    pub fn rotor_names(&self) -> Vec<String> {
        (0..self.rotors.len()).map(|i| self.rotor_name(i)).collect()
    }
}

/// Checks the motors of the sizing block as rotating elements of the
/// physical model (SPEC 7), with the limits of `physical.rotors`: each rotor
/// inertia at most [`MAX_INERTIA`], each gear ratio and the coupling at most
/// [`MAX_COEFFICIENT`] in magnitude. Keys from the file root
/// (`sizing.drive.stages`, `sizing.drive.coupling`,
/// `sizing.drive.motor.rotor_inertia`).
pub fn check_motor_rotors(m: &MotorRotors) -> Result<(), KeyError> {
    let c = crate::error::compact;
    for (key, v, max, what) in [
        (
            "sizing.drive.motor.rotor_inertia",
            m.drive_inertia,
            MAX_INERTIA,
            "kg m^2",
        ),
        (
            "sizing.steer.motor.rotor_inertia",
            m.steer_inertia,
            MAX_INERTIA,
            "kg m^2",
        ),
        (
            "sizing.drive.stages",
            m.drive_ratio,
            MAX_COEFFICIENT,
            "(the total drive ratio)",
        ),
        (
            "sizing.steer.stages",
            m.steer_ratio,
            MAX_COEFFICIENT,
            "(the total steering ratio)",
        ),
        (
            "sizing.drive.coupling",
            m.coupling,
            MAX_COEFFICIENT,
            "(a rate coefficient)",
        ),
    ] {
        if v.is_nan() || v.abs() > max {
            return Err((
                key.to_string(),
                format!(
                    "{} is beyond what the physical model evaluates: at most {} {what} in magnitude",
                    c(v),
                    c(max)
                ),
            ));
        }
    }
    Ok(())
}

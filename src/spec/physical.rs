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

/// What is wrong with a value `v` of the physical model that must be finite,
/// above `lo` (or at least `lo` unless `lo_strict`) and at most `hi`; `what`
/// names its kind and unit. `None` when it is in range.
#[must_use]
pub fn range_message(v: f64, lo: f64, lo_strict: bool, hi: f64, what: &str) -> Option<String> {
    let ok = v.is_finite() && (if lo_strict { v > lo } else { v >= lo }) && v <= hi;
    let rel = if lo_strict { ">" } else { ">=" };
    (!ok).then(|| {
        format!(
            "must be a finite {what} {rel} {} and <= {} (got {})",
            crate::error::compact(lo),
            crate::error::compact(hi),
            crate::error::compact(v)
        )
    })
}

/// Checks a centre of mass `(c_x, c_y)` in {B}: each coordinate a finite
/// length of at most [`MAX_LENGTH`] in magnitude. On failure the index of
/// the coordinate and what is wrong.
pub fn check_com(com: &[f64; 2]) -> Result<(), (usize, String)> {
    for (i, &x) in com.iter().enumerate() {
        if let Some(m) = range_message(x, -MAX_LENGTH, false, MAX_LENGTH, "length [m]") {
            return Err((i, m));
        }
    }
    Ok(())
}

fn bounded(
    key: &str,
    v: f64,
    lo: f64,
    lo_strict: bool,
    hi: f64,
    what: &str,
) -> Result<(), KeyError> {
    range_message(v, lo, lo_strict, hi, what)
        .map_or(Ok(()), |m| Err((format!("physical.{key}"), m)))
}

impl PhysicalSpec {
    /// Checks every value and builds the bodies ([`Bodies::new`]); on
    /// failure returns the key path from the file root and what is wrong. Masses must be `> 0`, inertias `>= 0`, lengths
    /// finite and at most [`MAX_LENGTH`], rotor coefficients finite.
    pub fn validate(&self) -> Result<Bodies, KeyError> {
        let c = &self.chassis;
        bounded("chassis.mass", c.mass, 0.0, true, MAX_MASS, "mass [kg]")?;
        bounded(
            "chassis.yaw_inertia",
            c.yaw_inertia,
            0.0,
            false,
            MAX_INERTIA,
            "inertia [kg m^2]",
        )?;
        check_com(&c.com).map_err(|(i, m)| (format!("physical.chassis.com[{i}]"), m))?;
        if let Some(z) = c.com_height {
            bounded("chassis.com_height", z, 0.0, true, MAX_LENGTH, "length [m]")?;
        }
        if let Some(e) = self.fork.com_offset {
            bounded(
                "fork.com_offset",
                e,
                -MAX_LENGTH,
                false,
                MAX_LENGTH,
                "length [m]",
            )?;
        }
        if let Some(j) = self.fork.yaw_inertia {
            bounded(
                "fork.yaw_inertia",
                j,
                0.0,
                false,
                MAX_INERTIA,
                "inertia [kg m^2]",
            )?;
        }
        if let Some(j) = self.wheel.spin_inertia {
            bounded(
                "wheel.spin_inertia",
                j,
                0.0,
                false,
                MAX_INERTIA,
                "inertia [kg m^2]",
            )?;
        }
        if let Some(j) = self.wheel.yaw_inertia {
            bounded(
                "wheel.yaw_inertia",
                j,
                0.0,
                false,
                MAX_INERTIA,
                "inertia [kg m^2]",
            )?;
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
            let k = |f: &str| format!("rotors[{i}].{f}");
            bounded(
                &k("inertia"),
                r.inertia,
                0.0,
                false,
                MAX_INERTIA,
                "inertia [kg m^2]",
            )?;
            for (f, v) in [
                ("steer", r.steer),
                ("wheel", r.wheel),
                ("chassis", r.chassis),
            ] {
                bounded(
                    &k(f),
                    v,
                    -MAX_COEFFICIENT,
                    false,
                    MAX_COEFFICIENT,
                    "rate coefficient",
                )?;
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
            fork_offset: self.fork.com_offset,
            fork_yaw: self.fork.yaw_inertia,
            wheel_spin: self.wheel.spin_inertia,
            wheel_yaw: self.wheel.yaw_inertia,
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

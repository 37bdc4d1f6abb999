//! The problem files that `isocaster init` writes, and the parameter table
//! of the file reference (`docs/FILES.md`, checked by a test).
//!
//! The templates hold every key of a model
//! with its default (or, where a key has none, a typical value), and a
//! `description` saying what to edit. Each key is described in
//! `docs/FILES.md`; both templates evaluate and optimise as they are.

use crate::design::ModelKind;
use crate::objective::ObjectiveConfig;

/// The name the templates carry; [`problem_text`] replaces it.
const NAME: &str = "my-base";

/// The thesis-model template: the thesis's four-wheel base (Table 4.1,
/// Appendix A) with b, r and m3 free.
const THESIS: &str = r#"{
  "name": "my-base",
  "description": "Written by `isocaster init` (thesis model): the thesis's four-wheel base with its Appendix A drive in a 1.0 x 1.0 m outline (geometry); every key is described in docs/FILES.md. Edit design (lengths in m; m1, m2, m3 in kg; m3 is the share of the base carried by EACH module, so 4 wheels x 50 kg = a 200 kg platform), geometry (your chassis outline), sizing (your payload, speed, gears and motors), constraints and the bounds under variables, then run `isocaster evaluate` and `isocaster optimize` on this file. The steering is sized for the rate a holonomic base needs (turn_rate \"kinematic\": (v_max + yaw_rate_max h) / b + yaw_rate_max, 9.5 rev/s at b = 0.02 m and 1.2 m/s, where the thesis assumed 0.5 rev/s), hence a 10:1 steering gear and a faster steering motor than the thesis's. Where several designs reach the optimum, objective.tie_break chooses the one whose motors are least loaded (motor_torque: peak torque over rating). Keys that are left out follow the design, also while b or h are optimised: sizing.steer.swivel_distance = b and objective.characteristic_length = h. Keys at their default may be deleted.",
  "model": "thesis",
@DESIGN@,
    "m3": 50.0
  },
@COMMON@
      "motor": {
        "rated_torque": 1.0,
        "peak_torque": 1.0,
        "max_speed_rpm": 3000
      }
    },
@STEER@
      }
    }
  },
  "constraints": {
    "stability_margin_min": 0.25,
    "motors_cannot_slip": false
  },
  "variables": {
    "b": [0.01, 0.1],
    "r": [0.03, 0.1],
    "m3": [10, 50],
    "placement": false
  },
@SOLVER@
}
"#;

/// The physical-model template: the same base with a 200 kg chassis,
/// rotor inertias and one extra rotating element.
const PHYSICAL: &str = r#"{
  "name": "my-base",
  "description": "Written by `isocaster init` (physical model): a four-wheel base whose chassis (physical.chassis: frame, payload, housings) is one 200 kg body, with realistic motor rotor inertias, in a 1.0 x 1.0 m outline (geometry); the steering is sized for the rate a holonomic base needs (turn_rate \"kinematic\": (v_max + yaw_rate_max h) / b + yaw_rate_max, 9.5 rev/s at b = 0.02 m and 1.2 m/s); every key is described in docs/FILES.md. Edit design (lengths in m; m1, m2 in kg per module), physical (masses in kg, inertias in kg m^2, lengths in m), geometry (your chassis outline), sizing (your payload, speed, gears and motors), constraints and the bounds under variables, then run `isocaster evaluate` and `isocaster optimize` on this file. This model reaches kappa = 1 along a curve of (b, r), so many designs are optimal: objective.tie_break chooses the one whose motors are least loaded (motor_torque: peak torque over rating). Keys that are left out follow the design, also while b, r or h are optimised: physical.fork.com_offset = b (the fork's centre of mass on the steering axis), physical.fork.yaw_inertia = m2 (4 b^2 + r^2) / 12, physical.wheel.spin_inertia = m1 r^2 / 2, physical.wheel.yaw_inertia = m1 (3 r^2 + t^2) / 12, sizing.steer.swivel_distance = b and objective.characteristic_length = h. Write a value only where your hardware fixes it. Keys at their default may be deleted.",
  "model": "physical",
@DESIGN@
  },
  "physical": {
    "chassis": {
      "mass": 200.0,
      "yaw_inertia": 12.5,
      "com": [0.0, 0.0],
      "com_height": 0.3
    },
    "rotors": [
      {
        "name": "drive idler",
        "inertia": 1e-6,
        "steer": 0.0,
        "wheel": 4.0,
        "chassis": 0.0
      }
    ]
  },
@COMMON@
      "coupling": 0.0,
      "motor": {
        "rated_torque": 1.0,
        "peak_torque": 1.0,
        "max_speed_rpm": 3000,
        "rotor_inertia": 0.00012
      }
    },
@STEER@,
        "rotor_inertia": 1.8e-5
      }
    }
  },
  "constraints": {
    "stability_margin_min": 0.25,
    "motors_cannot_tip": false,
    "motors_cannot_slip": false
  },
  "variables": {
    "b": [0.01, 0.1],
    "r": [0.03, 0.1],
    "placement": false
  },
@SOLVER@
}
"#;

/// The blocks both templates share, at their `@DESIGN@` (the wheels and
/// the design up to `m2`), `@COMMON@` (geometry,
/// objective, the sizing up to the drive's motor), `@STEER@` (the steering
/// up to its motor's speed) and `@SOLVER@`.
const DESIGN: &str = r#"  "wheels": {
    "count": 4,
    "placement": "polar"
  },
  "design": {
    "b": 0.02,
    "r": 0.0625,
    "h": 0.325,
    "t": 0.03,
    "w": 0.1,
    "m1": 1.0,
    "m2": 3.0"#;
const COMMON: &str = r#"  "geometry": {
    "outline": {
      "rectangle": [1.0, 1.0]
    },
    "clearance": 0.005,
    "housing_radius": 0.0
  },
  "objective": {
    "metric": "@METRIC@",
    "steering": "@STEERING@",
    "samples": @SAMPLES@,
    "weights": {
      "max": @W_MAX@,
      "mean": @W_MEAN@
    },
    "tie_break": "motor_torque",
    "tie_tolerance": @TIE_TOLERANCE@
  },
  "sizing": {
    "g": 9.81,
    "payload": 100.0,
    "load_sharing": "equal",
    "include_link_masses": true,
    "yaw_rate_max": 0.0,
    "drive": {
      "rolling_coefficient": 0.08,
      "v_max": 1.2,
      "stages": [4, 3],
      "efficiency": 1.0,
      "safety_factor": 2.0,
      "acceleration": 0.0,"#;
const STEER: &str = r#"    "steer": {
      "friction_coefficient": 0.8,
      "turn_rate": "kinematic",
      "stages": [10],
      "efficiency": 1.0,
      "safety_factor": 1.0,
      "angular_acceleration": 0.0,
      "motor": {
        "rated_torque": 2.0,
        "peak_torque": 2.0,
        "max_speed_rpm": 8000"#;
const SOLVER: &str = r#"  "solver": {
    "name": "particle-swarm",
    "seed": 0,
    "restarts": 4,
    "iterations": 150,
    "population": 30,
    "patience": 30,
    "tolerance": 1e-12,
    "temperature": 0.05,
    "polish": true
  }"#;

/// The text of the template of `model`, named `name` (a plain name, as
/// `name` of a problem file must be).
#[must_use]
pub fn problem_text(model: ModelKind, name: &str) -> String {
    let text = match model {
        ModelKind::Thesis => THESIS,
        ModelKind::Physical => PHYSICAL,
    }
    .replace("@DESIGN@", DESIGN)
    .replace("@COMMON@", COMMON)
    .replace("@STEER@", STEER)
    .replace("@SOLVER@", SOLVER);
    let quoted = serde_json::to_string(name).unwrap_or_else(|_| format!("\"{NAME}\""));
    // The objective's defaults have one source, `ObjectiveConfig::default`.
    let o = ObjectiveConfig::default();
    let number = |v: f64| serde_json::to_string(&v).unwrap_or_else(|_| v.to_string());
    let text = text
        .replace("@METRIC@", o.metric.as_str())
        .replace("@STEERING@", o.steering.as_str())
        .replace("@SAMPLES@", &o.samples.to_string())
        .replace("@W_MAX@", &number(o.w_max))
        .replace("@W_MEAN@", &number(o.w_mean))
        .replace(
            "@TIE_TOLERANCE@",
            &number(crate::spec::DEFAULT_TIE_TOLERANCE),
        );
    text.replacen(
        &format!("\"name\": \"{NAME}\""),
        &format!("\"name\": {quoted}"),
        1,
    )
}

/// The design-parameter table of `docs/FILES.md`, one Markdown row per
/// entry of [`crate::model::PARAMS`] after a header.
#[must_use]
pub fn params_markdown() -> String {
    let mut s = String::from(
        "| key | unit | meaning | default | valid range | models |\n|---|---|---|---|---|---|\n",
    );
    for p in &crate::model::PARAMS {
        let default = p.default.map_or("required".to_string(), |d| format!("{d}"));
        s.push_str(&format!(
            "| `design.{}` | {} | {} | {} | {} | {} |\n",
            p.name, p.unit, p.description, default, p.range, p.models
        ));
    }
    s
}

//! Motors (SPEC 3, SPEC 10): ratings, datasheet figures on the DC-motor
//! line, and the ratings that sizing (SPEC 3), the physical model (SPEC 7)
//! and the capability (SPEC 8) use. Catalogue files (their format, reading
//! them, looking a motor up) are the file layer's: `crate::spec::Catalogue`.
//!
//! # The motor block
//!
//! `sizing.drive.motor` and `sizing.steer.motor` ([`MotorSpec`]) take one of
//! three forms:
//!
//! - ratings (SPEC 3): `{"rated_torque", "peak_torque", "max_speed_rpm", "rotor_inertia"}`;
//! - a catalogue pick: `{"catalogue": "catalogues/frc-motors.json", "name": "Kraken X60",
//!   "current_limit": 40, "continuous_current": 20}`, the path relative to
//!   the problem file;
//! - an inline datasheet: `{"name": "Kraken X60", "datasheet": {<the catalogue
//!   keys but name>}, "current_limit": 40, "continuous_current": 20}`, which
//!   is what results write so that they evaluate without the catalogue.
//!
//! `current_limit` [A] defaults to the stall current and must lie in
//! `(free_current, stall_current]`; `continuous_current` [A] must lie in
//! `(free_current, current_limit]` and is required unless the datasheet
//! gives `continuous_torque`.
//!
//! # The DC-motor line and the derived ratings (SPEC 10)
//!
//! At the datasheet voltage ([`MotorLine`]):
//!
//! ```text
//! k_t          = stall_torque / (stall_current - free_current)        [N m / A]
//! torque at n  = stall_torque (1 - n / free_speed_rpm)                [N m]
//! speed at T   = free_speed_rpm (1 - T / stall_torque)                [rpm]
//! current at T = free_current + T / k_t                               [A]
//! peak_torque  = min(stall_torque, k_t (current_limit - free_current))
//! rated_torque = continuous_torque, or k_t (continuous_current - free_current)
//! speed check  g = n / (free_speed_rpm (1 - T / stall_torque)) - 1   (infinite when T >= stall_torque)
//! ```
//!
//! `rotor_inertia` comes from the datasheet, 0 when it gives none (the motor
//! sheet says so).
//!
//! # Cost
//!
//! A motor block is resolved once, at validation ([`crate::spec::resolve_sizing`], called
//! by `DesignFile::validate`), into a [`ResolvedMotor`]: a small `Copy`
//! value of ratings and line, so that [`crate::sizing::size`] and
//! [`crate::sizing::constraints`] do no I/O and no allocation. A resolved
//! catalogue pick becomes the inline form, so that the design's sizing block
//! is self-contained. To try another motor (one candidate of a motor choice),
//! swap the block: `crate::spec::Catalogue::motor_spec` gives the resolved inline block.

use serde::{Deserialize, Serialize};

use crate::error::{check_finite, check_non_negative, check_positive, compact};

mod motor_block;

pub use motor_block::{MotorChoice, MotorSpec, Mount};

/// A motor's rating (SPEC 3): the ratings form of the `motor` block of
/// `sizing.drive` or `sizing.steer` ([`MotorSpec`]), and the ratings a
/// catalogue motor resolves to (SPEC 10, [`ResolvedMotor`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorRating {
    /// Rated (continuous) torque [N m].
    pub rated_torque: f64,
    /// Peak torque [N m]; `None` means `rated_torque`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub peak_torque: Option<f64>,
    /// Maximum speed [rpm].
    pub max_speed_rpm: f64,
    /// Rotor inertia about the motor shaft [kg m^2] (SPEC 7; default 0). Used
    /// by the physical model and by the acceleration torque of its sizing.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotor_inertia: Option<f64>,
}

impl MotorRating {
    /// The peak torque, defaulting to the rated torque [N m].
    #[must_use]
    #[inline]
    pub fn peak(&self) -> f64 {
        self.peak_torque.unwrap_or(self.rated_torque)
    }

    /// The rotor inertia, defaulting to 0 [kg m^2].
    #[must_use]
    #[inline]
    pub fn rotor(&self) -> f64 {
        self.rotor_inertia.unwrap_or(0.0)
    }
}

/// A key path and what is wrong with it.
pub use crate::error::KeyError;

// ------------------------------------------------------------ datasheets --

/// A motor's datasheet at its nominal voltage (SPEC 10): the catalogue keys
/// without `name`, as the inline `datasheet` block holds them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Datasheet {
    /// No-load speed [rpm].
    pub free_speed_rpm: f64,
    /// Torque at stall [N m].
    pub stall_torque: f64,
    /// Current at stall [A].
    pub stall_current: f64,
    /// Current at no load [A].
    pub free_current: f64,
    /// The voltage all the figures are stated at [V].
    pub voltage: f64,
    /// Rotor inertia about the shaft [kg m^2]; `None`: not published (taken as 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotor_inertia: Option<f64>,
    /// Continuous (thermal) torque rating [N m], when the datasheet gives one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub continuous_torque: Option<f64>,
    /// Motor mass [kg].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// Where the numbers come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
}

impl Datasheet {
    /// Checks the figures; keys are `prefix.free_speed_rpm` and so on.
    ///
    /// Rules: every number finite; `free_speed_rpm`, `stall_torque`,
    /// `stall_current`, `voltage` > 0; `free_current` >= 0 and below
    /// `stall_current` (else `k_t` is not defined); `rotor_inertia` >= 0;
    /// `continuous_torque` > 0 and below `stall_torque`; `mass` > 0.
    pub fn validate(&self, prefix: &str) -> Result<(), KeyError> {
        let k = |name: &str| {
            if prefix.is_empty() {
                name.to_string()
            } else {
                format!("{prefix}.{name}")
            }
        };
        check_positive(&k("free_speed_rpm"), self.free_speed_rpm)?;
        check_positive(&k("stall_torque"), self.stall_torque)?;
        check_positive(&k("stall_current"), self.stall_current)?;
        check_non_negative(&k("free_current"), self.free_current)?;
        if self.free_current >= self.stall_current {
            return Err((
                k("free_current"),
                format!(
                    "must be below stall_current (got {} A >= {} A)",
                    compact(self.free_current),
                    compact(self.stall_current)
                ),
            ));
        }
        check_positive(&k("voltage"), self.voltage)?;
        if let Some(j) = self.rotor_inertia {
            check_non_negative(&k("rotor_inertia"), j)?;
        }
        if let Some(t) = self.continuous_torque {
            check_positive(&k("continuous_torque"), t)?;
            if t >= self.stall_torque {
                return Err((
                    k("continuous_torque"),
                    format!(
                        "must be below stall_torque (got {} N m >= {} N m)",
                        compact(t),
                        compact(self.stall_torque)
                    ),
                ));
            }
        }
        if let Some(m) = self.mass {
            check_positive(&k("mass"), m)?;
        }
        Ok(())
    }

    /// Torque constant `k_t = stall_torque / (stall_current - free_current)` [N m / A] (SPEC 10).
    #[must_use]
    #[inline]
    pub fn torque_constant(&self) -> f64 {
        self.stall_torque / (self.stall_current - self.free_current)
    }
}

// ------------------------------------------------------ the DC-motor line --

/// The current settings of a catalogue motor: `current_limit` (default the
/// stall current) and `continuous_current` [A].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CurrentLimits {
    pub current_limit: Option<f64>,
    pub continuous_current: Option<f64>,
}

impl CurrentLimits {
    /// `current_limit` and `continuous_current` as given.
    #[must_use]
    pub fn new(current_limit: Option<f64>, continuous_current: Option<f64>) -> Self {
        CurrentLimits {
            current_limit,
            continuous_current,
        }
    }

    /// Checks the settings against the datasheet `ds`; keys are
    /// `prefix.current_limit` / `prefix.continuous_current`.
    ///
    /// Rules: `current_limit` in `(free_current, stall_current]`;
    /// `continuous_current` in `(free_current, current_limit]`, required when
    /// the datasheet has no `continuous_torque`.
    pub fn validate(&self, ds: &Datasheet, name: &str, prefix: &str) -> Result<(), KeyError> {
        let k = |name: &str| {
            if prefix.is_empty() {
                name.to_string()
            } else {
                format!("{prefix}.{name}")
            }
        };
        let limit = self.current_limit.unwrap_or(ds.stall_current);
        if let Some(i) = self.current_limit {
            let key = k("current_limit");
            check_finite(&key, i)?;
            if i <= ds.free_current || i > ds.stall_current {
                return Err((
                    key,
                    format!(
                        "must lie above the free current and at most the stall current of {name}, \
                         ({} A, {} A] (got {} A)",
                        compact(ds.free_current),
                        compact(ds.stall_current),
                        compact(i)
                    ),
                ));
            }
        }
        let key = k("continuous_current");
        match self.continuous_current {
            Some(i) => {
                check_finite(&key, i)?;
                if i <= ds.free_current || i > limit {
                    return Err((
                        key,
                        format!(
                            "must lie above the free current of {name} and at most the current \
                             limit, ({} A, {} A] (got {} A)",
                            compact(ds.free_current),
                            compact(limit),
                            compact(i)
                        ),
                    ));
                }
            }
            None if ds.continuous_torque.is_none() => {
                return Err((
                    key,
                    format!(
                        "missing: required because the datasheet of {name} gives no \
                         continuous_torque (rated torque = k_t (continuous_current - free_current))"
                    ),
                ));
            }
            None => {}
        }
        Ok(())
    }
}

/// A catalogue motor's torque-speed line at its datasheet voltage and its
/// current settings (SPEC 10). Speeds in rpm, torques in N m, currents in A.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct MotorLine {
    pub free_speed_rpm: f64,
    pub stall_torque: f64,
    pub stall_current: f64,
    pub free_current: f64,
    /// The datasheet voltage [V].
    pub voltage: f64,
    /// `k_t = stall_torque / (stall_current - free_current)` [N m / A].
    pub torque_constant: f64,
    /// The current limit in effect (the stall current when not given) [A].
    pub current_limit: f64,
    /// The continuous current setting, when given [A].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub continuous_current: Option<f64>,
    /// True when the datasheet gives `rotor_inertia`; false: taken as 0.
    pub rotor_inertia_given: bool,
}

impl MotorLine {
    /// The line of datasheet `ds` with the current settings `lim`. Assumes
    /// validated inputs.
    #[must_use]
    pub fn new(ds: &Datasheet, lim: CurrentLimits) -> Self {
        MotorLine {
            free_speed_rpm: ds.free_speed_rpm,
            stall_torque: ds.stall_torque,
            stall_current: ds.stall_current,
            free_current: ds.free_current,
            voltage: ds.voltage,
            torque_constant: ds.torque_constant(),
            current_limit: lim.current_limit.unwrap_or(ds.stall_current),
            continuous_current: lim.continuous_current,
            rotor_inertia_given: ds.rotor_inertia.is_some(),
        }
    }

    /// Most torque at speed `n`: `stall_torque (1 - n / free_speed_rpm)` [N m].
    #[must_use]
    #[inline]
    pub fn torque_at_speed(&self, speed_rpm: f64) -> f64 {
        self.stall_torque * (1.0 - speed_rpm / self.free_speed_rpm)
    }

    /// Most speed at torque `T`: `free_speed_rpm (1 - T / stall_torque)` [rpm]
    /// (negative beyond the stall torque).
    #[must_use]
    #[inline]
    pub fn speed_at_torque(&self, torque: f64) -> f64 {
        self.free_speed_rpm * (1.0 - torque / self.stall_torque)
    }

    /// Current at torque `T`: `free_current + T / k_t` [A].
    #[must_use]
    #[inline]
    pub fn current_at_torque(&self, torque: f64) -> f64 {
        self.free_current + torque / self.torque_constant
    }

    /// Torque at current `I`: `k_t (I - free_current)` [N m].
    #[must_use]
    #[inline]
    pub fn torque_at_current(&self, current: f64) -> f64 {
        self.torque_constant * (current - self.free_current)
    }

    /// The peak torque: `min(stall_torque, k_t (current_limit - free_current))` [N m].
    #[must_use]
    #[inline]
    pub fn peak_torque(&self) -> f64 {
        self.stall_torque
            .min(self.torque_at_current(self.current_limit))
    }

    /// The speed check under the line (SPEC 10): `g = n / (free_speed_rpm
    /// (1 - T / stall_torque)) - 1` for the required speed `n` at the
    /// continuous torque `T`; infinite when `T >= stall_torque`. Feasible
    /// when `g <= 0`.
    #[must_use]
    #[inline]
    pub fn speed_constraint(&self, speed_rpm: f64, torque: f64) -> f64 {
        if torque >= self.stall_torque {
            f64::INFINITY
        } else {
            speed_rpm / self.speed_at_torque(torque) - 1.0
        }
    }
}

/// A motor block resolved for sizing: the ratings sections 3, 7 and 8 use
/// and, for a catalogue motor, its line. `Copy`, so the hot path reads it
/// for free.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ResolvedMotor {
    /// The ratings. For a catalogue motor (SPEC 10): `peak_torque =
    /// min(stall_torque, k_t (current_limit - free_current))`, `rated_torque
    /// = continuous_torque` or `k_t (continuous_current - free_current)`
    /// (capped at the peak torque: the current limit caps every torque),
    /// `max_speed_rpm = free_speed_rpm`, `rotor_inertia` from the datasheet.
    pub rating: MotorRating,
    /// The torque-speed line of a catalogue motor; `None` for ratings.
    pub line: Option<MotorLine>,
}

impl ResolvedMotor {
    /// The ratings of a datasheet with its current settings (SPEC 10).
    /// Assumes validated inputs ([`Datasheet::validate`], [`CurrentLimits::validate`]).
    #[must_use]
    pub fn from_datasheet(ds: &Datasheet, lim: CurrentLimits) -> Self {
        let line = MotorLine::new(ds, lim);
        let peak = line.peak_torque();
        let rated = match (ds.continuous_torque, lim.continuous_current) {
            (Some(t), _) => t,
            (None, Some(i)) => line.torque_at_current(i),
            // Invalid (validation refuses it): no continuous rating at all.
            (None, None) => f64::NAN,
        };
        ResolvedMotor {
            rating: MotorRating {
                rated_torque: rated.min(peak),
                peak_torque: Some(peak),
                max_speed_rpm: ds.free_speed_rpm,
                rotor_inertia: ds.rotor_inertia,
            },
            line: Some(line),
        }
    }
}

impl From<MotorRating> for ResolvedMotor {
    fn from(rating: MotorRating) -> Self {
        ResolvedMotor { rating, line: None }
    }
}

// ------------------------------------------------------- the motor block --

/// A catalogue motor's operating points on its line, for the motor sheet and
/// plot (SPEC 10): the continuous point (the required continuous torque at
/// the required speed) and the peak point (the required peak torque at rest,
/// where SPEC 8 rates the peak torque). Torques in N m, speeds in rpm,
/// currents in A, margins in percent (positive: headroom; `None` when
/// infinite or undefined).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LinePoints {
    /// Required continuous torque `T` [N m].
    pub continuous_torque: f64,
    /// Required speed `n` [rpm].
    pub continuous_speed_rpm: f64,
    /// Current at `T`: `free_current + T / k_t` [A].
    pub continuous_current: f64,
    /// Speed on the line at `T`: `free_speed_rpm (1 - T / stall_torque)` [rpm].
    pub line_speed_rpm: f64,
    /// Margin to the line, `(1 - n / line_speed) 100` [%] (= -100 g).
    pub line_speed_margin_pct: Option<f64>,
    /// Required peak torque `T_pk` (at rest) [N m].
    pub peak_torque: f64,
    /// Current at `T_pk` [A].
    pub peak_current: f64,
    /// The torque at the current limit, `min(stall_torque, k_t (current_limit - free_current))` [N m].
    pub current_limit_torque: f64,
    /// Margin to the current limit, `(1 - I(T_pk) / current_limit) 100` [%].
    pub current_limit_margin_pct: Option<f64>,
}

fn pct(ratio: f64) -> Option<f64> {
    // The motor sheet's one convention: the share of the limit left unused,
    // `1 - required / limit` (= -g of the matching constraint).
    let p = (1.0 - 1.0 / ratio) * 100.0;
    p.is_finite().then_some(p)
}

impl MotorLine {
    /// The operating points of a motor that must give `torque` continuously
    /// at `speed_rpm` and `peak_torque` at rest ([`LinePoints`]).
    #[must_use]
    pub fn points(&self, torque: f64, peak_torque: f64, speed_rpm: f64) -> LinePoints {
        let line_speed = self.speed_at_torque(torque);
        let peak_current = self.current_at_torque(peak_torque);
        LinePoints {
            continuous_torque: torque,
            continuous_speed_rpm: speed_rpm,
            continuous_current: self.current_at_torque(torque),
            line_speed_rpm: line_speed,
            line_speed_margin_pct: pct(line_speed / speed_rpm),
            peak_torque,
            peak_current,
            current_limit_torque: self.peak_torque(),
            current_limit_margin_pct: pct(self.current_limit / peak_current),
        }
    }
}

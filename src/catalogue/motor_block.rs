//! The motor block of a sizing side (SPEC 3, SPEC 10): ratings or a
//! catalogue motor, and its mount. How it reads, writes and is checked is
//! the file schema's (`spec/sizing.rs`); a catalogue pick is read from its
//! file and made inline by `crate::spec::resolve_pick`.

#[allow(clippy::wildcard_imports)]
use super::*;

/// What a motor block says (SPEC 3, SPEC 10).
#[derive(Clone, Debug, PartialEq)]
pub enum MotorChoice {
    /// Ratings (SPEC 3).
    Rating(MotorRating),
    /// A motor of a catalogue file, the path as written (relative to the
    /// problem file).
    Catalogue {
        catalogue: String,
        name: String,
        limits: CurrentLimits,
    },
    /// A motor with its datasheet inline.
    Datasheet {
        name: String,
        datasheet: Datasheet,
        limits: CurrentLimits,
    },
}

/// The `motor` block of `sizing.drive` / `sizing.steer`: ratings, a
/// catalogue pick or an inline datasheet (see the module docs), and its
/// resolution into a [`ResolvedMotor`]. Ratings and inline datasheets are
/// resolved when read; a catalogue pick when [`crate::spec::resolve_sizing`] reads the
/// catalogue (until then [`MotorSpec::resolved`] is `None` and sizing sees
/// no motor).
///
/// Ratings serialise exactly as [`MotorRating`] does, with `mount` when given.
#[derive(Clone, Debug, PartialEq)]
pub struct MotorSpec {
    choice: MotorChoice,
    resolved: Option<ResolvedMotor>,
    mount: Option<Mount>,
}

/// Where a motor sits (`drive.motor.mount`, `steer.motor.mount`, SPEC 11.6):
/// its rotor turns at its rate relative to the mount plus the mount's own
/// rotation about the rotor's axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mount {
    /// On the chassis, axis vertical: the rotor also turns with the chassis's yaw (`c_theta = 1`).
    Chassis,
    /// On the fork, axis horizontal: no yaw term (`c_theta = 0`).
    Fork,
}

impl Mount {
    /// The rotor's rate coefficient `c_theta` on the chassis yaw rate (SPEC 11.6).
    #[must_use]
    pub fn c_theta(self) -> f64 {
        match self {
            Mount::Chassis => 1.0,
            Mount::Fork => 0.0,
        }
    }

    /// The key as written in files.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Mount::Chassis => "chassis",
            Mount::Fork => "fork",
        }
    }
}

impl From<MotorRating> for MotorSpec {
    fn from(r: MotorRating) -> Self {
        MotorSpec {
            choice: MotorChoice::Rating(r),
            resolved: Some(r.into()),
            mount: None,
        }
    }
}

impl MotorSpec {
    /// An inline datasheet block, resolved (no validation).
    #[must_use]
    pub fn inline(name: String, datasheet: Datasheet, limits: CurrentLimits) -> Self {
        let resolved = Some(ResolvedMotor::from_datasheet(&datasheet, limits));
        MotorSpec {
            choice: MotorChoice::Datasheet {
                name,
                datasheet,
                limits,
            },
            resolved,
            mount: None,
        }
    }

    /// A catalogue pick, not yet resolved.
    #[must_use]
    pub fn catalogue(catalogue: String, name: String, limits: CurrentLimits) -> Self {
        MotorSpec {
            choice: MotorChoice::Catalogue {
                catalogue,
                name,
                limits,
            },
            resolved: None,
            mount: None,
        }
    }

    /// `mount` as written (`None`: the default of SPEC 11.6 applies).
    #[must_use]
    pub fn mount(&self) -> Option<Mount> {
        self.mount
    }

    /// This block with `mount` set.
    #[must_use]
    pub fn with_mount(mut self, mount: Option<Mount>) -> Self {
        self.mount = mount;
        self
    }

    /// What the block says.
    #[must_use]
    pub fn choice(&self) -> &MotorChoice {
        &self.choice
    }

    /// The ratings and line, once resolved.
    #[must_use]
    #[inline]
    pub fn resolved(&self) -> Option<ResolvedMotor> {
        self.resolved
    }

    /// The ratings (SPEC 3, or derived per SPEC 10), once resolved.
    #[must_use]
    #[inline]
    pub fn rating(&self) -> Option<MotorRating> {
        self.resolved.map(|r| r.rating)
    }

    /// The part name of a catalogue or datasheet motor.
    #[must_use]
    pub fn name(&self) -> Option<&str> {
        match &self.choice {
            MotorChoice::Rating(_) => None,
            MotorChoice::Catalogue { name, .. } | MotorChoice::Datasheet { name, .. } => Some(name),
        }
    }

    /// The datasheet of an inline (or resolved catalogue) motor.
    #[must_use]
    pub fn datasheet(&self) -> Option<&Datasheet> {
        match &self.choice {
            MotorChoice::Datasheet { datasheet, .. } => Some(datasheet),
            _ => None,
        }
    }
}

// ------------------------------------------------- operating points (sheet) --

//! The motor block of a sizing side (SPEC 3, SPEC 10): ratings or a
//! catalogue motor, its mount, and how it reads and writes. A catalogue
//! pick is read from its file and made inline by `crate::spec::resolve_pick`.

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

    /// Checks what can be checked without reading a catalogue; keys start
    /// with `key` (`sizing.drive.motor`). Ratings are checked by
    /// [`SizingSpec::validate`]; an inline datasheet by
    /// [`Datasheet::validate`] and [`CurrentLimits::validate`]; a catalogue
    /// pick's path and numbers for being non-empty and finite.
    pub fn validate_block(&self, key: &str) -> Result<(), KeyError> {
        match &self.choice {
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
pub(super) struct MotorBlock {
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
        let (head, name, limits) = match &self.choice {
            MotorChoice::Rating(r) => {
                return RatingOut {
                    rating: r,
                    mount: self.mount,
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
        if let MotorChoice::Datasheet { datasheet, .. } = &self.choice {
            m.serialize_entry("datasheet", datasheet)?;
        }
        if let Some(i) = limits.current_limit {
            m.serialize_entry("current_limit", &i)?;
        }
        if let Some(i) = limits.continuous_current {
            m.serialize_entry("continuous_current", &i)?;
        }
        if let Some(mount) = self.mount {
            m.serialize_entry("mount", &mount)?;
        }
        m.end()
    }
}

// ------------------------------------------------- operating points (sheet) --

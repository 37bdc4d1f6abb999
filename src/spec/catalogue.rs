//! Catalogue files (SPEC 10): their schema, reading them and looking a motor
//! up in one. The motors' figures, the DC-motor line and the ratings are
//! [`crate::catalogue`]'s; a catalogue pick of a motor block becomes that
//! module's inline form here ([`resolve_pick`]).
//!
//! # The catalogue file
//!
//! A JSON object with an optional free-text `description` and a list of
//! `motors`, each as its datasheet states it at a nominal voltage:
//!
//! ```json
//! { "description": "FRC motors at 12 V",
//!   "motors": [
//!     { "name": "Kraken X60", "free_speed_rpm": 6000, "stall_torque": 7.09,
//!       "stall_current": 366, "free_current": 2, "voltage": 12,
//!       "rotor_inertia": 5.8e-5, "continuous_torque": 1.5, "mass": 0.54,
//!       "source": "WCP Kraken X60 spec sheet" } ] }
//! ```
//!
//! A bare list of motors (`[{...}, ...]`) is accepted too. Required per motor:
//! `name` (unique, non-empty), `free_speed_rpm` [rpm], `stall_torque` [N m],
//! `stall_current` [A], `free_current` [A], `voltage` [V]; optional
//! `rotor_inertia` [kg m^2], `continuous_torque` [N m], `mass` [kg] and
//! `source` (where the numbers come from). Unknown keys are errors. Every
//! number is finite; `free_speed_rpm`, `stall_torque`, `stall_current`,
//! `voltage`, `mass` and `continuous_torque` are > 0, `free_current` and
//! `rotor_inertia` >= 0; `free_current < stall_current` and
//! `continuous_torque < stall_torque`.

use std::collections::HashMap;
use std::fmt;
use std::path::{Path, PathBuf};

use serde::de::{self, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};

use crate::catalogue::{CurrentLimits, Datasheet, MotorChoice, MotorSpec, ResolvedMotor};
use crate::error::{InputError, KeyError, quote_path};

/// One motor of a catalogue: its name and datasheet. In the file the
/// datasheet keys sit beside `name`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "EntryFile", into = "EntryFile")]
pub struct CatalogueMotor {
    pub name: String,
    pub datasheet: Datasheet,
}

/// The file form of a [`CatalogueMotor`]: name and datasheet keys flat.
#[derive(Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct EntryFile {
    name: String,
    free_speed_rpm: f64,
    stall_torque: f64,
    stall_current: f64,
    free_current: f64,
    voltage: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    rotor_inertia: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    continuous_torque: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    mass: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    source: Option<String>,
}

impl From<EntryFile> for CatalogueMotor {
    fn from(e: EntryFile) -> Self {
        CatalogueMotor {
            name: e.name,
            datasheet: Datasheet {
                free_speed_rpm: e.free_speed_rpm,
                stall_torque: e.stall_torque,
                stall_current: e.stall_current,
                free_current: e.free_current,
                voltage: e.voltage,
                rotor_inertia: e.rotor_inertia,
                continuous_torque: e.continuous_torque,
                mass: e.mass,
                source: e.source,
            },
        }
    }
}

impl From<CatalogueMotor> for EntryFile {
    fn from(m: CatalogueMotor) -> Self {
        let d = m.datasheet;
        EntryFile {
            name: m.name,
            free_speed_rpm: d.free_speed_rpm,
            stall_torque: d.stall_torque,
            stall_current: d.stall_current,
            free_current: d.free_current,
            voltage: d.voltage,
            rotor_inertia: d.rotor_inertia,
            continuous_torque: d.continuous_torque,
            mass: d.mass,
            source: d.source,
        }
    }
}

/// Most names an unknown motor name's message lists (the nearest ones).
pub const NEAR_MATCHES: usize = 5;

/// A motor name in a message: quoted, control characters escaped
/// ([`crate::format::printable`]).
fn quote_name(name: &str) -> String {
    format!("\"{}\"", crate::format::printable(name))
}

/// Most motors one catalogue file may list: far more than any vendor's
/// range, and it bounds what loading a catalogue costs (a catalogue is
/// read a few times per job, each read linear in its size).
pub const MAX_MOTORS: usize = 10_000;

/// A catalogue file (SPEC 10): the motors and where they were read from.
#[derive(Clone, Debug, PartialEq)]
pub struct Catalogue {
    /// The file it was read from (as the error messages name it).
    pub file: PathBuf,
    /// Free text: what the catalogue holds and where it comes from.
    pub description: Option<String>,
    pub motors: Vec<CatalogueMotor>,
    /// Index of each name in `motors`.
    index: HashMap<String, usize>,
}

/// The file's object form.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CatalogueObject {
    #[serde(default)]
    description: Option<String>,
    #[serde(deserialize_with = "bounded_motors")]
    motors: Vec<CatalogueMotor>,
}

/// The motors of a list, refused past [`MAX_MOTORS`] (before reading
/// further).
fn collect_motors<'de, A: SeqAccess<'de>>(mut seq: A) -> Result<Vec<CatalogueMotor>, A::Error> {
    let mut motors = Vec::new();
    while let Some(m) = seq.next_element()? {
        if motors.len() == MAX_MOTORS {
            return Err(de::Error::custom(format!(
                "lists more than {MAX_MOTORS} motors (at most {MAX_MOTORS})"
            )));
        }
        motors.push(m);
    }
    Ok(motors)
}

/// `motors` of the object form: a list of at most [`MAX_MOTORS`].
fn bounded_motors<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<CatalogueMotor>, D::Error> {
    struct V;
    impl<'de> Visitor<'de> for V {
        type Value = Vec<CatalogueMotor>;
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            f.write_str("a list of motors")
        }
        fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Self::Value, A::Error> {
            collect_motors(seq)
        }
    }
    d.deserialize_seq(V)
}

/// Either form of the file: an object or a bare list of motors.
struct CatalogueFile {
    description: Option<String>,
    motors: Vec<CatalogueMotor>,
    /// Key of the motor list: `motors` (object) or empty (list).
    list_key: &'static str,
}

impl<'de> Deserialize<'de> for CatalogueFile {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = CatalogueFile;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str(
                    "an object {\"description\": ..., \"motors\": [...]} or a list of motors",
                )
            }
            fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<CatalogueFile, A::Error> {
                Ok(CatalogueFile {
                    description: None,
                    motors: collect_motors(seq)?,
                    list_key: "",
                })
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<CatalogueFile, A::Error> {
                let o = CatalogueObject::deserialize(de::value::MapAccessDeserializer::new(map))?;
                Ok(CatalogueFile {
                    description: o.description,
                    motors: o.motors,
                    list_key: "motors",
                })
            }
        }
        d.deserialize_any(V)
    }
}

impl Catalogue {
    /// Parses and validates the text of a catalogue file as problem files
    /// are parsed ([`crate::input::parse_json`]: byte order mark dropped,
    /// every motor an object, one-line errors naming `file` and the key,
    /// `motors[2].stall_current`). Linear in the number of motors.
    ///
    /// Beyond [`Datasheet::validate`] for every motor: names non-empty and
    /// unique (exact match), at least one and at most [`MAX_MOTORS`] motors.
    pub fn parse(text: &str, file: &Path) -> Result<Catalogue, InputError> {
        let cf: CatalogueFile = crate::input::parse_json(text, file)?;
        if cf.motors.is_empty() {
            return Err(InputError::new(
                file,
                cf.list_key,
                "lists no motor (need at least one)",
            ));
        }
        let mut index = HashMap::with_capacity(cf.motors.len());
        for (i, m) in cf.motors.iter().enumerate() {
            let at = format!("{}[{i}]", cf.list_key);
            if m.name.trim().is_empty() {
                return Err(InputError::new(
                    file,
                    format!("{at}.name"),
                    "must not be empty",
                ));
            }
            if let Some(j) = index.insert(m.name.clone(), i) {
                return Err(InputError::new(
                    file,
                    format!("{at}.name"),
                    format!(
                        "duplicate motor name {} (also {}[{j}]); names must be unique",
                        quote_name(&m.name),
                        cf.list_key
                    ),
                ));
            }
            m.datasheet
                .validate(&at)
                .map_err(|(k, msg)| InputError::new(file, k, msg))?;
        }
        Ok(Catalogue {
            file: file.to_path_buf(),
            description: cf.description,
            motors: cf.motors,
            index,
        })
    }

    /// Reads, parses and validates a catalogue file: a regular file of at
    /// most [`crate::input::MAX_FILE_BYTES`] ([`crate::input::read_text`]),
    /// then [`Catalogue::parse`].
    pub fn load(file: &Path) -> Result<Catalogue, InputError> {
        let text = crate::input::read_text(file, "catalogue")?;
        Catalogue::parse(&text, file)
    }

    /// The motor called `name` (exact match).
    #[must_use]
    pub fn get(&self, name: &str) -> Option<&CatalogueMotor> {
        self.index.get(name).map(|&i| &self.motors[i])
    }

    /// What an unknown `name` may have meant: the catalogue's names when it
    /// has at most [`NEAR_MATCHES`], else the [`NEAR_MATCHES`] nearest by
    /// edit distance (case-insensitive Levenshtein), in that order.
    fn near_matches(&self, name: &str) -> String {
        let list = |v: Vec<&str>| {
            v.iter()
                .map(|n| quote_name(n))
                .collect::<Vec<_>>()
                .join(", ")
        };
        if self.motors.len() <= NEAR_MATCHES {
            return format!("it lists {}", list(self.names().collect()));
        }
        let want = name.to_lowercase();
        let mut scored: Vec<(usize, usize, &str)> = self
            .names()
            .enumerate()
            .map(|(i, n)| (strsim::levenshtein(&want, &n.to_lowercase()), i, n))
            .collect();
        scored.sort_unstable();
        let near: Vec<&str> = scored.iter().take(NEAR_MATCHES).map(|s| s.2).collect();
        format!(
            "the nearest of its {} names: {}",
            self.motors.len(),
            list(near)
        )
    }

    /// The names of the motors, in file order.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.motors.iter().map(|m| m.name.as_str())
    }

    /// The motor `name` with the current settings `lim`, checked
    /// ([`CurrentLimits::validate`]). Errors: `(key, message)` with `key` one
    /// of `name`, `current_limit`, `continuous_current`; an unknown name
    /// lists the catalogue's names.
    fn pick(&self, name: &str, lim: CurrentLimits) -> Result<&CatalogueMotor, KeyError> {
        let m = self.get(name).ok_or_else(|| {
            (
                "name".to_string(),
                format!(
                    "no motor {} in catalogue {}; {}",
                    quote_name(name),
                    quote_path(&self.file),
                    self.near_matches(name)
                ),
            )
        })?;
        lim.validate(&m.datasheet, &m.name, "")?;
        Ok(m)
    }

    /// The motor `name` with the current settings `lim`, as an inline,
    /// resolved motor block (the form results write): swap it into
    /// `sizing.drive.motor` or `sizing.steer.motor` to try that motor.
    /// Errors as [`Catalogue::resolve`].
    pub fn motor_spec(&self, name: &str, lim: CurrentLimits) -> Result<MotorSpec, KeyError> {
        let m = self.pick(name, lim)?;
        Ok(MotorSpec::inline(m.name.clone(), m.datasheet.clone(), lim))
    }

    /// The ratings and line of motor `name` with `current_limit` (default
    /// the stall current) and `continuous_current` (SPEC 10; see
    /// [`ResolvedMotor::from_datasheet`]). Errors: `(key, message)` with
    /// `key` one of `name` (an unknown name; the message lists the
    /// catalogue's names), `current_limit`, `continuous_current` (outside
    /// the ranges of [`CurrentLimits::validate`]).
    pub fn resolve(
        &self,
        name: &str,
        current_limit: Option<f64>,
        continuous_current: Option<f64>,
    ) -> Result<ResolvedMotor, KeyError> {
        let lim = CurrentLimits::new(current_limit, continuous_current);
        let m = self.pick(name, lim)?;
        Ok(ResolvedMotor::from_datasheet(&m.datasheet, lim))
    }
}

/// Motor block `block` with a catalogue pick read from its catalogue (the path
/// relative to the directory of `file`, the problem file) and made
/// inline; other forms unchanged. Errors name the problem file and
/// `key.catalogue` / `key.name` / `key.current_limit` /
/// `key.continuous_current`, or the catalogue file and its key.
pub fn resolve_pick(block: &MotorSpec, file: &Path, key: &str) -> Result<MotorSpec, InputError> {
    let MotorChoice::Catalogue {
        catalogue,
        name,
        limits,
    } = block.choice()
    else {
        return Ok(block.clone());
    };
    let dir = file.parent().unwrap_or(Path::new(""));
    let path = dir.join(catalogue);
    if let Err(e) = std::fs::metadata(&path) {
        return Err(InputError::new(
            file,
            format!("{key}.catalogue"),
            format!("cannot read catalogue {}: {e}", quote_path(&path)),
        ));
    }
    let cat = Catalogue::load(&path).map_err(|e| InputError {
        message: format!(
            "{} (the catalogue of {}, {key}.catalogue)",
            e.message,
            quote_path(file)
        ),
        ..e
    })?;
    cat.motor_spec(name, *limits)
        .map(|m| m.with_mount(block.mount()))
        .map_err(|(k, m)| InputError::new(file, format!("{key}.{k}"), m))
}

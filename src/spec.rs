//! The one JSON schema of problem, design and result files (SPEC 6), and
//! its validation into a [`Design`] with errors that name the key.
//!
//! Unknown keys are errors at every level (a typo must not pass silently).
//! Serde alone does not say where a type error is; [`parse`] runs it through
//! `serde_path_to_error` so every message carries its dotted key path.

use std::fmt;
use std::path::Path;

use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::catalogue::MotorChoice;
use crate::design::{Design, ModelKind, PhysicalModel};
use crate::error::{InputError, compact};
use crate::model::{CasterParams, PARAM_NAMES, polar_angles};
use crate::objective::{Metric, ObjectiveConfig, Steering};
use crate::physical::PhysicalSpec;
use crate::sizing::SizingSpec;

/// Largest wheel count accepted.
pub const MAX_WHEELS: usize = 64;
/// Largest number of steering samples accepted.
pub const MAX_SAMPLES: usize = 100_000;

/// A problem, design or result file (SPEC 6). A design file is a problem
/// file without `variables` and `solver`; a result file is a design file
/// plus a `result` block.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProblemFile {
    /// Name of the design; defaults to the file's stem.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Free text: where the numbers come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// `"thesis"` (default) or `"physical"` (SPEC 7).
    #[serde(default, skip_serializing_if = "is_thesis")]
    pub model: ModelKind,
    pub wheels: WheelsSpec,
    pub design: CasterParams,
    /// The physical model's bodies (SPEC 7); only with `"model": "physical"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub physical: Option<PhysicalSpec>,
    #[serde(default)]
    pub objective: ObjectiveSpec,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sizing: Option<SizingSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub constraints: Option<ConstraintsSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub variables: Option<VariablesSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub solver: Option<SolverSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub result: Option<ResultBlock>,
}

fn is_thesis(m: &ModelKind) -> bool {
    *m == ModelKind::Thesis
}

/// Longest `description` accepted [characters].
pub const MAX_DESCRIPTION: usize = 10_000;

/// The design parameters that the physical model uses (`m3` is the
/// thesis's base share, replaced by `physical.chassis`).
pub const PHYSICAL_PARAMS: [&str; 7] = ["b", "r", "h", "t", "w", "m1", "m2"];

/// The design parameters that can be free in the physical model (`w` is
/// only the thesis's link-3 width).
pub const PHYSICAL_VARIABLES: [&str; 6] = ["b", "r", "h", "t", "m1", "m2"];

/// `wheels`: how many identical modules and where.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelsSpec {
    pub count: usize,
    #[serde(default)]
    pub placement: Placement,
}

/// `wheels.placement`: `"polar"` (`beta_i = 2 pi i / N`) or
/// `{"angles_deg": [...]}` (one angle per wheel, degrees).
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Placement {
    #[default]
    Polar,
    AnglesDeg(Vec<f64>),
}

impl Serialize for Placement {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        match self {
            Placement::Polar => s.serialize_str("polar"),
            Placement::AnglesDeg(a) => {
                let mut m = s.serialize_map(Some(1))?;
                m.serialize_entry("angles_deg", a)?;
                m.end()
            }
        }
    }
}

impl<'de> Deserialize<'de> for Placement {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        const EXPECTED: &str = "\"polar\" or {\"angles_deg\": [...]}";
        impl<'de> Visitor<'de> for V {
            type Value = Placement;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str(EXPECTED)
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Placement, E> {
                if v == "polar" {
                    Ok(Placement::Polar)
                } else {
                    Err(E::custom(format!(
                        "unknown placement `{v}`, expected {EXPECTED}"
                    )))
                }
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Placement, A::Error> {
                let mut angles: Option<Vec<f64>> = None;
                while let Some(key) = map.next_key::<String>()? {
                    if key == "angles_deg" {
                        if angles.is_some() {
                            return Err(de::Error::duplicate_field("angles_deg"));
                        }
                        angles = Some(map.next_value()?);
                    } else {
                        return Err(de::Error::unknown_field(&key, &["angles_deg"]));
                    }
                }
                angles
                    .map(Placement::AnglesDeg)
                    .ok_or_else(|| de::Error::missing_field("angles_deg"))
            }
        }
        d.deserialize_any(V)
    }
}

/// `objective` (SPEC 2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectiveSpec {
    #[serde(default = "default_metric")]
    pub metric: Metric,
    #[serde(default = "default_steering")]
    pub steering: Steering,
    #[serde(default = "default_samples")]
    pub samples: usize,
    #[serde(default)]
    pub weights: Weights,
    /// `L` of the `full` metric [m]; defaults to `h`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub characteristic_length: Option<f64>,
}

// The objective's defaults have one source: `ObjectiveConfig::default`.
fn default_metric() -> Metric {
    ObjectiveConfig::default().metric
}

fn default_steering() -> Steering {
    ObjectiveConfig::default().steering
}

fn default_samples() -> usize {
    ObjectiveConfig::default().samples
}

fn default_w_max() -> f64 {
    ObjectiveConfig::default().w_max
}

fn default_w_mean() -> f64 {
    ObjectiveConfig::default().w_mean
}

impl Default for ObjectiveSpec {
    fn default() -> Self {
        let o = ObjectiveConfig::default();
        ObjectiveSpec {
            metric: o.metric,
            steering: o.steering,
            samples: o.samples,
            weights: Weights::default(),
            characteristic_length: o.characteristic_length,
        }
    }
}

/// `objective.weights`: `f = max * kappa_max + mean * kappa_mean`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Weights {
    #[serde(default = "default_w_max")]
    pub max: f64,
    #[serde(default = "default_w_mean")]
    pub mean: f64,
}

impl Default for Weights {
    fn default() -> Self {
        Weights {
            max: default_w_max(),
            mean: default_w_mean(),
        }
    }
}

/// `constraints`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstraintsSpec {
    /// Smallest acceptable stability margin (SPEC 4), in `(0, 1)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stability_margin_min: Option<f64>,
    /// Smallest acceptable `linear_min` and `tip_over` [m/s^2] (SPEC 8).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acceleration_min: Option<f64>,
    /// Smallest acceptable `angular_min` [rad/s^2] (SPEC 8).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angular_acceleration_min: Option<f64>,
    /// Largest acceptable `kappa_max` of the objective's condition number.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kappa_max: Option<f64>,
}

/// `variables`: the free design parameters with their bounds `[lo, hi]`,
/// and whether the wheel placement is free.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VariablesSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub b: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub r: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub h: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub t: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub w: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub m1: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub m2: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub m3: Option<[f64; 2]>,
    /// Frees `beta_2 .. beta_N` in `[0, 2 pi)` (`beta_1 = 0` held).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub placement: bool,
    /// The drive motor chosen from its catalogue (SPEC 10): names, or `"all"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drive_motor: Option<MotorNames>,
    /// The steering motor chosen from its catalogue (SPEC 10).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steer_motor: Option<MotorNames>,
    /// Frees the drive gear ratio in `[lo, hi]`, `lo >= 1` (SPEC 9); written
    /// back as one stage.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drive_ratio: Option<[f64; 2]>,
    /// Frees the steering gear ratio in `[lo, hi]`, `lo >= 1` (SPEC 9).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steer_ratio: Option<[f64; 2]>,
}

/// Largest number of motor names a `variables.*_motor` list may hold.
pub const MAX_MOTOR_CHOICES: usize = 64;

/// `variables.drive_motor` / `steer_motor`: a list of catalogue names or
/// `"all"` (every motor of the catalogue).
#[derive(Clone, Debug, PartialEq)]
pub enum MotorNames {
    All,
    List(Vec<String>),
}

impl Serialize for MotorNames {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            MotorNames::All => s.serialize_str("all"),
            MotorNames::List(v) => v.serialize(s),
        }
    }
}

impl<'de> Deserialize<'de> for MotorNames {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        const EXPECTED: &str = "a list of catalogue motor names or \"all\"";
        impl<'de> Visitor<'de> for V {
            type Value = MotorNames;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str(EXPECTED)
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<MotorNames, E> {
                if v == "all" {
                    Ok(MotorNames::All)
                } else {
                    Err(E::custom(format!("expected {EXPECTED} (got \"{v}\")")))
                }
            }
            fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<MotorNames, A::Error> {
                let mut v = Vec::new();
                while let Some(name) = seq.next_element::<String>()? {
                    if v.len() >= MAX_MOTOR_CHOICES {
                        return Err(de::Error::custom(format!(
                            "at most {MAX_MOTOR_CHOICES} motor names"
                        )));
                    }
                    v.push(name);
                }
                Ok(MotorNames::List(v))
            }
        }
        d.deserialize_any(V)
    }
}

impl VariablesSpec {
    /// Bounds of the parameter with index `i` of [`PARAM_NAMES`], if free.
    #[must_use]
    pub fn bounds(&self, i: usize) -> Option<[f64; 2]> {
        [
            self.b, self.r, self.h, self.t, self.w, self.m1, self.m2, self.m3,
        ][i]
    }
}

/// `solver.name`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SolverName {
    /// Global search by argmin's particle swarm (the default).
    #[default]
    ParticleSwarm,
    /// argmin's Nelder-Mead simplex on a bounded parameterisation.
    NelderMead,
    /// argmin's simulated annealing on a bounded parameterisation.
    SimulatedAnnealing,
    /// argmin's L-BFGS on a smooth surrogate with finite-difference gradients.
    Lbfgs,
}

impl SolverName {
    /// Every solver, in the order of the file reference.
    pub const ALL: [SolverName; 4] = [
        SolverName::ParticleSwarm,
        SolverName::NelderMead,
        SolverName::SimulatedAnnealing,
        SolverName::Lbfgs,
    ];

    /// The name as written in files and on the command line.
    #[must_use]
    pub fn as_str(&self) -> &'static str {
        match self {
            SolverName::ParticleSwarm => "particle-swarm",
            SolverName::NelderMead => "nelder-mead",
            SolverName::SimulatedAnnealing => "simulated-annealing",
            SolverName::Lbfgs => "lbfgs",
        }
    }

    /// Parses a solver name.
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|n| n.as_str() == s)
    }
}

/// `solver`: which argmin solver and its settings (all optional).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverSpec {
    #[serde(default)]
    pub name: SolverName,
    /// Seed of the whole job; every start derives its own from it.
    #[serde(default)]
    pub seed: u64,
    /// Independent starts, run in parallel (default 4).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub restarts: Option<usize>,
    /// Iteration limit of each start's global phase.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iterations: Option<u64>,
    /// Particles of the swarm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub population: Option<usize>,
    /// Swarm iterations without improvement before the swarm stops (0: run
    /// every iteration).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub patience: Option<u64>,
    /// Convergence tolerance (simplex standard deviation, gradient norm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    /// Initial temperature of simulated annealing.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub temperature: Option<f64>,
    /// Polish the best design of every start with a local constrained search.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polish: Option<bool>,
}

/// The block that only result files carry (SPEC 6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResultBlock {
    pub solver: String,
    pub seed: u64,
    pub evaluations: u64,
    pub wall_time_s: f64,
    pub interrupted: bool,
    pub feasible: bool,
    #[serde(default)]
    pub threads: usize,
    #[serde(default)]
    pub notes: Vec<String>,
    #[serde(default)]
    pub starts: Vec<StartSummary>,
    /// The active constraints and the variables at a bound, with their
    /// sensitivities (multiplier estimates).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub active: Vec<ActiveEntry>,
    /// The evaluation of the best design, as `evaluate --json` prints it.
    pub evaluation: serde_json::Value,
    /// With motors as variables (SPEC 10): every combination, ranked.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub candidates: Vec<CandidateSummary>,
}

/// One start of a multi-start job.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StartSummary {
    pub start: usize,
    pub seed: u64,
    pub evaluations: u64,
    pub objective: f64,
    pub max_violation: f64,
    pub feasible: bool,
}

/// Parses the text of a problem, design or result file. Errors name the
/// key path (`design.b`, `wheels.placement.angles_deg[2]`, ...).
pub fn parse(text: &str, file: &Path) -> Result<ProblemFile, InputError> {
    // A UTF-8 byte order mark (some Windows editors write one) is not JSON.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut de = serde_json::Deserializer::from_str(text);
    // Structs only from objects, at every level (see `strict`).
    let parsed: Result<ProblemFile, _> =
        serde_path_to_error::deserialize(crate::strict::Strict(&mut de));
    let pf = match parsed {
        Ok(pf) => pf,
        Err(e) => {
            let path = e.path().to_string();
            let inner = e.into_inner();
            return Err(json_error(file, &path, &inner));
        }
    };
    // Trailing characters are caught by `end`.
    de.end().map_err(|e| json_error(file, "", &e))?;
    Ok(pf)
}

fn json_error(file: &Path, path: &str, e: &serde_json::Error) -> InputError {
    use serde_json::error::Category;
    let mut key = if path == "." {
        String::new()
    } else {
        path.to_string()
    };
    let msg = crate::strict::humanize(&e.to_string());
    // Drop serde_json's " at line L column C" suffix for data errors: the key says where.
    let bare = match msg.rfind(" at line ") {
        Some(i) => msg[..i].to_string(),
        None => msg.clone(),
    };
    match e.classify() {
        Category::Syntax | Category::Eof | Category::Io => InputError::new(
            file,
            key,
            format!(
                "malformed JSON at line {}, column {}: {}",
                e.line(),
                e.column(),
                bare
            ),
        ),
        Category::Data => {
            // "missing field `b`" names the key one level down.
            if let Some(rest) = bare.strip_prefix("missing field `") {
                if let Some(name) = rest.strip_suffix('`') {
                    key = if key.is_empty() {
                        name.to_string()
                    } else {
                        format!("{key}.{name}")
                    };
                    return InputError::new(file, key, "missing (required)");
                }
            }
            if bare.starts_with("unknown field `") {
                // The path already ends in the unknown key.
                return InputError::new(file, key, format!("unknown key ({bare})"));
            }
            InputError::new(file, key, bare)
        }
    }
}

/// Largest input file accepted [bytes]: no design, problem or result file
/// comes near it, and it bounds what reading a file can allocate.
pub const MAX_FILE_BYTES: u64 = 16 << 20;

/// Reads and parses a file (at most [`MAX_FILE_BYTES`]).
pub fn read(path: &Path) -> Result<ProblemFile, InputError> {
    use std::io::Read;
    let cannot = |e: std::io::Error| InputError::new(path, "", format!("cannot read: {e}"));
    let f = std::fs::File::open(path).map_err(cannot)?;
    if f.metadata().is_ok_and(|m| m.is_dir()) {
        return Err(InputError::new(path, "", "cannot read: it is a directory"));
    }
    let mut bytes = Vec::new();
    f.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(InputError::new(
            path,
            "",
            format!("too large (at most {} MiB)", MAX_FILE_BYTES >> 20),
        ));
    }
    let text = String::from_utf8(bytes).map_err(|e| {
        InputError::new(
            path,
            "",
            format!(
                "not UTF-8 text (invalid byte at offset {})",
                e.utf8_error().valid_up_to()
            ),
        )
    })?;
    parse(&text, path)
}

/// Reads, parses and validates a file.
pub fn load(path: &Path) -> Result<(ProblemFile, Design), InputError> {
    let pf = read(path)?;
    let d = pf.validate(path)?;
    Ok((pf, d))
}

/// Longest `name` [bytes] (it names a directory, with room for suffixes).
pub const MAX_NAME_BYTES: usize = 200;

/// Whether `name` can name a directory under `results/`: not empty, not
/// `.`, `..` or only dots, no path separator or control character, at most
/// [`MAX_NAME_BYTES`].
#[must_use]
pub fn is_plain_name(name: &str) -> bool {
    !name.trim().is_empty()
        && !name.chars().all(|c| c == '.')
        && name.len() <= MAX_NAME_BYTES
        && !name
            .chars()
            .any(|c| c == '/' || c == '\\' || c.is_control())
}

/// Most independent starts of a job (`solver.restarts`).
pub const MAX_RESTARTS: usize = 1000;
/// Most iterations of a start's global phase (`solver.iterations`).
pub const MAX_ITERATIONS: u64 = 1_000_000_000;
/// Most particles of the swarm (`solver.population`).
pub const MAX_POPULATION: usize = 10_000;

fn check_positive(file: &Path, key: &str, v: f64) -> Result<(), InputError> {
    if !v.is_finite() {
        Err(InputError::new(
            file,
            key,
            format!("must be a finite number (got {})", compact(v)),
        ))
    } else if v <= 0.0 {
        Err(InputError::new(
            file,
            key,
            format!("must be > 0 (got {})", compact(v)),
        ))
    } else {
        Ok(())
    }
}

impl ProblemFile {
    /// The design's name: `name`, or the file's stem.
    #[must_use]
    pub fn name_or_stem(&self, file: &Path) -> String {
        self.name.clone().unwrap_or_else(|| {
            file.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "design".to_string())
        })
    }

    /// Validates everything a design needs (not `variables`/`solver`, see
    /// [`ProblemFile::validate_problem`]).
    pub fn validate(&self, file: &Path) -> Result<Design, InputError> {
        // The name becomes a directory under results/: keep it one plain path
        // component, whether it is given or taken from the file's stem.
        let name = self.name_or_stem(file);
        if !is_plain_name(&name) {
            let msg = if self.name.is_some() {
                format!(
                    "must be a plain name of at most {MAX_NAME_BYTES} bytes without path \
                     separators (got {name:?})"
                )
            } else {
                format!(
                    "missing, and the file's stem {name:?} is not a plain name (it would \
                     name the output directory): give a `name`"
                )
            };
            return Err(InputError::new(file, "name", msg));
        }
        let n = self.wheels.count;
        if n < 2 {
            return Err(InputError::new(
                file,
                "wheels.count",
                format!("a base needs at least 2 wheels (got {n})"),
            ));
        }
        if n > MAX_WHEELS {
            return Err(InputError::new(
                file,
                "wheels.count",
                format!("at most {MAX_WHEELS} wheels are supported (got {n})"),
            ));
        }
        let betas = match &self.wheels.placement {
            Placement::Polar => polar_angles(n),
            Placement::AnglesDeg(a) => {
                if a.len() != n {
                    return Err(InputError::new(
                        file,
                        "wheels.placement.angles_deg",
                        format!("has {} angles but wheels.count is {n}", a.len()),
                    ));
                }
                for (i, &x) in a.iter().enumerate() {
                    if !x.is_finite() {
                        return Err(InputError::new(
                            file,
                            format!("wheels.placement.angles_deg[{i}]"),
                            format!("must be a finite number (got {})", compact(x)),
                        ));
                    }
                }
                let betas: Vec<f64> = a.iter().map(|d| d.to_radians()).collect();
                for i in 0..n {
                    for j in 0..i {
                        let d = (betas[i] - betas[j]).rem_euclid(std::f64::consts::TAU);
                        if d < 1e-9 || std::f64::consts::TAU - d < 1e-9 {
                            return Err(InputError::new(
                                file,
                                format!("wheels.placement.angles_deg[{i}]"),
                                format!(
                                    "wheel {} coincides with wheel {} ({} deg)",
                                    i + 1,
                                    j + 1,
                                    a[i]
                                ),
                            ));
                        }
                    }
                }
                betas
            }
        };
        if let Some(d) = &self.description {
            if d.chars().count() > MAX_DESCRIPTION {
                return Err(InputError::new(
                    file,
                    "description",
                    format!("at most {MAX_DESCRIPTION} characters"),
                ));
            }
        }
        let physical = self.validate_model(file)?;
        self.validate_search(file)?;
        let o = &self.objective;
        if o.samples == 0 {
            return Err(InputError::new(
                file,
                "objective.samples",
                "must be at least 1 (got 0)",
            ));
        }
        if o.samples > MAX_SAMPLES {
            return Err(InputError::new(
                file,
                "objective.samples",
                format!("at most {MAX_SAMPLES} (got {})", o.samples),
            ));
        }
        for (k, v) in [
            ("objective.weights.max", o.weights.max),
            ("objective.weights.mean", o.weights.mean),
        ] {
            if !v.is_finite() || v < 0.0 {
                return Err(InputError::new(
                    file,
                    k,
                    format!("must be a finite number >= 0 (got {})", compact(v)),
                ));
            }
        }
        if o.weights.max == 0.0 && o.weights.mean == 0.0 {
            return Err(InputError::new(
                file,
                "objective.weights",
                "max and mean cannot both be 0",
            ));
        }
        if let Some(l) = o.characteristic_length {
            check_positive(file, "objective.characteristic_length", l)?;
        }
        // Catalogue motors are read here, relative to the file (SPEC 10).
        let sizing = match &self.sizing {
            Some(s) => {
                s.validate().map_err(|(k, m)| InputError::new(file, k, m))?;
                Some(resolve_sizing(s, file)?)
            }
            None => None,
        };
        let margin_min = self
            .constraints
            .as_ref()
            .and_then(|c| c.stability_margin_min);
        if let Some(m) = margin_min {
            if !m.is_finite() || m <= 0.0 || m >= 1.0 {
                return Err(InputError::new(
                    file,
                    "constraints.stability_margin_min",
                    format!("must be in (0, 1) (got {})", compact(m)),
                ));
            }
        }
        let limits = self.capability_limits(file, &o.metric, sizing.as_ref())?;
        let design = Design {
            name,
            caster: self.design,
            betas,
            objective: ObjectiveConfig {
                metric: o.metric,
                steering: o.steering,
                samples: o.samples,
                w_max: o.weights.max,
                w_mean: o.weights.mean,
                characteristic_length: o.characteristic_length,
            },
            sizing,
            margin_min,
            limits,
            physical,
        };
        if let Some(r) = &self.result {
            check_evaluation(file, &r.evaluation, &design)?;
        }
        Ok(design)
    }

    /// The capability constraints (SPEC 8) and `constraints.kappa_max`,
    /// checked: positive, and the capability ones (and the acceleration
    /// metrics) need both motors rated.
    fn capability_limits(
        &self,
        file: &Path,
        metric: &Metric,
        sizing: Option<&SizingSpec>,
    ) -> Result<crate::capability::assess::Limits, InputError> {
        let c = self.constraints.clone().unwrap_or_default();
        let rated = sizing
            .and_then(crate::capability::Transmission::from_sizing)
            .is_some();
        const NEED: &str =
            "needs both motors with a rating (sizing.drive.motor and sizing.steer.motor)";
        if metric.is_acceleration() && !rated {
            return Err(InputError::new(
                file,
                "objective.metric",
                format!("`{}` {NEED}", metric.as_str()),
            ));
        }
        for (key, v, capability) in [
            ("constraints.acceleration_min", c.acceleration_min, true),
            (
                "constraints.angular_acceleration_min",
                c.angular_acceleration_min,
                true,
            ),
            ("constraints.kappa_max", c.kappa_max, false),
        ] {
            if let Some(v) = v {
                check_positive(file, key, v)?;
                if capability && !rated {
                    return Err(InputError::new(file, key, NEED));
                }
            }
        }
        Ok(crate::capability::assess::Limits {
            acceleration_min: c.acceleration_min,
            angular_acceleration_min: c.angular_acceleration_min,
            kappa_max: c.kappa_max,
        })
    }

    /// Checks the design parameters and the `model`/`physical` keys
    /// (SPEC 7): the thesis model needs `m3` and takes no physical-only key;
    /// the physical model needs a `physical` block and takes no `m3`.
    fn validate_model(&self, file: &Path) -> Result<Option<PhysicalModel>, InputError> {
        let key_err = |(k, m): (&str, String)| InputError::new(file, format!("design.{k}"), m);
        match self.model {
            ModelKind::Thesis => {
                if self.physical.is_some() {
                    return Err(InputError::new(
                        file,
                        "physical",
                        "only for \"model\": \"physical\" (this design uses the thesis model)",
                    ));
                }
                if self.design.m3 == 0.0 {
                    return Err(InputError::new(
                        file,
                        "design.m3",
                        "missing (required by the thesis model: the base share carried by each module [kg])",
                    ));
                }
                self.design.check().map_err(key_err)?;
                if let Some(s) = &self.sizing {
                    for (name, m) in [("drive", &s.drive.motor), ("steer", &s.steer.motor)] {
                        // A catalogue motor's datasheet inertia is simply unused here.
                        let given = m.as_ref().is_some_and(|m| {
                            matches!(m.choice(), MotorChoice::Rating(r) if r.rotor_inertia.is_some())
                        });
                        if given {
                            return Err(InputError::new(
                                file,
                                format!("sizing.{name}.motor.rotor_inertia"),
                                "only for \"model\": \"physical\" (the thesis model has no rotor inertia)",
                            ));
                        }
                    }
                    if s.drive.coupling != 0.0 {
                        return Err(InputError::new(
                            file,
                            "sizing.drive.coupling",
                            "only for \"model\": \"physical\"",
                        ));
                    }
                }
                Ok(None)
            }
            ModelKind::Physical => {
                let Some(spec) = &self.physical else {
                    return Err(InputError::new(
                        file,
                        "physical",
                        "missing (required by \"model\": \"physical\": at least physical.chassis.mass and yaw_inertia)",
                    ));
                };
                if self.design.m3 != 0.0 {
                    return Err(InputError::new(
                        file,
                        "design.m3",
                        "not used by the physical model (the base is physical.chassis): remove it",
                    ));
                }
                self.design
                    .check_params(&PHYSICAL_PARAMS)
                    .map_err(key_err)?;
                let data = spec
                    .validate()
                    .map_err(|(k, m)| InputError::new(file, k, m))?;
                Ok(Some(PhysicalModel {
                    spec: spec.clone(),
                    data,
                }))
            }
        }
    }

    /// Validates `variables` and `solver` on top of [`ProblemFile::validate`].
    pub fn validate_problem(&self, file: &Path) -> Result<Design, InputError> {
        let d = self.validate(file)?;
        if self.variables.is_none() {
            return Err(InputError::new(
                file,
                "variables",
                "missing: a problem needs at least one free variable to optimise",
            ));
        }
        Ok(d)
    }

    /// Checks `variables` and `solver` where the file has them (every
    /// command reads them, so a bad problem is refused by all).
    fn validate_search(&self, file: &Path) -> Result<(), InputError> {
        if let Some(vars) = &self.variables {
            self.validate_variables(file, vars)?;
        }
        self.validate_solver(file)
    }

    fn validate_variables(&self, file: &Path, vars: &VariablesSpec) -> Result<(), InputError> {
        validate_choices(self, file, vars)?;
        let mut any = vars.placement;
        for (name, b) in [
            ("drive_ratio", vars.drive_ratio),
            ("steer_ratio", vars.steer_ratio),
        ] {
            let Some([lo, hi]) = b else { continue };
            any = true;
            let key = format!("variables.{name}");
            if self.sizing.is_none() {
                return Err(InputError::new(
                    file,
                    key,
                    "a gear ratio needs a `sizing` block",
                ));
            }
            if !lo.is_finite() || !hi.is_finite() || lo < 1.0 || lo >= hi {
                return Err(InputError::new(
                    file,
                    key,
                    format!("bounds must be finite with 1 <= lower < upper (got [{lo}, {hi}])"),
                ));
            }
        }
        for (i, name) in PARAM_NAMES.iter().enumerate() {
            if let Some([lo, hi]) = vars.bounds(i) {
                any = true;
                let key = format!("variables.{name}");
                if self.model == ModelKind::Physical && !PHYSICAL_VARIABLES.contains(name) {
                    return Err(InputError::new(
                        file,
                        key,
                        "not a variable of the physical model (the base is physical.chassis)",
                    ));
                }
                if !lo.is_finite() || !hi.is_finite() {
                    return Err(InputError::new(
                        file,
                        key,
                        format!(
                            "bounds must be finite (got [{}, {}])",
                            compact(lo),
                            compact(hi)
                        ),
                    ));
                }
                if lo <= 0.0 {
                    return Err(InputError::new(
                        file,
                        key,
                        format!(
                            "lower bound must be > 0, a length or mass cannot be {}",
                            compact(lo)
                        ),
                    ));
                }
                if lo >= hi {
                    return Err(InputError::new(
                        file,
                        key,
                        format!(
                            "bounds are inverted or empty: [{}, {}] (need lower < upper)",
                            compact(lo),
                            compact(hi)
                        ),
                    ));
                }
            }
        }
        if !any {
            return Err(InputError::new(
                file,
                "variables",
                "no free variable: name at least one parameter or \"placement\": true (a motor choice is optimised over continuous variables, so it needs one too)",
            ));
        }
        // Every design of the search box must lie in the model's domain.
        let lo: [f64; 8] =
            std::array::from_fn(|i| vars.bounds(i).map_or(self.design.get(i), |b| b[0]));
        let hi: [f64; 8] =
            std::array::from_fn(|i| vars.bounds(i).map_or(self.design.get(i), |b| b[1]));
        let names: &[&'static str] = if self.model == ModelKind::Physical {
            &PHYSICAL_PARAMS
        } else {
            &PARAM_NAMES
        };
        if let Err((k, m)) = crate::model::check_domain_of(names, &lo, &hi) {
            let key = if vars
                .bounds(CasterParams::index_of(k).unwrap_or(0))
                .is_some()
            {
                format!("variables.{k}")
            } else {
                format!("design.{k}")
            };
            return Err(InputError::new(
                file,
                key,
                format!("the bounds reach a design outside the model's domain ({m})"),
            ));
        }
        Ok(())
    }

    fn validate_solver(&self, file: &Path) -> Result<(), InputError> {
        if let Some(s) = &self.solver {
            let limits = [
                (
                    "solver.restarts",
                    s.restarts.map(|v| v as u64),
                    1,
                    MAX_RESTARTS as u64,
                ),
                ("solver.iterations", s.iterations, 1, MAX_ITERATIONS),
                ("solver.patience", s.patience, 0, MAX_ITERATIONS),
                (
                    "solver.population",
                    s.population.map(|v| v as u64),
                    2,
                    MAX_POPULATION as u64,
                ),
            ];
            for (key, v, min, max) in limits {
                if let Some(v) = v {
                    if v < min {
                        return Err(InputError::new(
                            file,
                            key,
                            format!("must be at least {min} (got {v})"),
                        ));
                    }
                    if v > max {
                        return Err(InputError::new(
                            file,
                            key,
                            format!("must be at most {max} (got {v})"),
                        ));
                    }
                }
            }
            if let Some(t) = s.tolerance {
                check_positive(file, "solver.tolerance", t)?;
            }
            if let Some(t) = s.temperature {
                check_positive(file, "solver.temperature", t)?;
            }
        }
        Ok(())
    }
}

/// The sizing block with every catalogue pick read and made inline
/// ([`crate::catalogue::MotorSpec::resolve`]), for the validated design: `file` is the problem
/// file (catalogue paths are relative to its directory). Assumes
/// [`SizingSpec::validate`] passed.
pub fn resolve_sizing(spec: &SizingSpec, file: &Path) -> Result<SizingSpec, InputError> {
    let mut out = spec.clone();
    if let Some(m) = &spec.drive.motor {
        out.drive.motor = Some(m.resolve(file, "sizing.drive.motor")?);
    }
    if let Some(m) = &spec.steer.motor {
        out.steer.motor = Some(m.resolve(file, "sizing.steer.motor")?);
    }
    Ok(out)
}

/// Checks `result.evaluation` against the evaluation of the file's own
/// design: no key the evaluation does not have (keys it has may be missing,
/// from results of an earlier version), each with a value of the same kind
/// (object, array, string, boolean; a number or `null`, which is how JSON
/// writes a non-finite number), every element of an array shaped like the
/// first one computed. Values are not compared: a result file whose design
/// was edited by hand still reads.
fn check_evaluation(
    file: &Path,
    got: &serde_json::Value,
    design: &Design,
) -> Result<(), InputError> {
    let want = serde_json::to_value(crate::evaluate::evaluate_design(design)).unwrap_or_default();
    shape_matches(got, &want, "result.evaluation")
        .map_err(|(key, msg)| InputError::new(file, key, msg))
}

fn kind(v: &serde_json::Value) -> &'static str {
    use serde_json::Value;
    match v {
        Value::Null | Value::Number(_) => "a number",
        Value::Bool(_) => "a boolean",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

fn shape_matches(
    got: &serde_json::Value,
    want: &serde_json::Value,
    key: &str,
) -> Result<(), (String, String)> {
    use serde_json::Value;
    match (got, want) {
        (Value::Object(g), Value::Object(w)) => {
            for k in g.keys() {
                if !w.contains_key(k) {
                    return Err((format!("{key}.{k}"), "unknown key".into()));
                }
            }
            // A key the current version adds (say `acceleration`) may be
            // missing from a result written by an earlier one: it is
            // recomputed on every read, so only what is there is checked.
            for (k, wv) in w {
                if let Some(gv) = g.get(k) {
                    shape_matches(gv, wv, &format!("{key}.{k}"))?;
                }
            }
            Ok(())
        }
        (Value::Array(g), Value::Array(w)) => {
            if let Some(w0) = w.first() {
                for (i, gv) in g.iter().enumerate() {
                    shape_matches(gv, w0, &format!("{key}[{i}]"))?;
                }
            }
            Ok(())
        }
        // `tightest_constraint` is a string or null.
        (Value::Null, Value::String(_)) | (Value::String(_), Value::Null) => Ok(()),
        (g, w) if kind(g) == kind(w) => Ok(()),
        (g, w) => Err((
            key.to_string(),
            format!("expected {}, got {}", kind(w), kind(g)),
        )),
    }
}

// ------------------------------------------------ result and motor-choice records --

/// One entry of `result.active`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActiveEntry {
    /// `"constraint"` or `"bound"`.
    pub kind: String,
    /// The constraint (`drive_speed`) or the variable (`b`).
    pub name: String,
    /// `g` of the constraint, or the variable's value (its unit).
    pub value: f64,
    /// Which bound (`"upper"`, `"lower"`); absent for constraints.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bound: Option<String>,
    /// The multiplier: decrease of the objective per unit of relaxation.
    pub sensitivity: f64,
    /// The unit of relaxation, e.g. `"per m"` or `"per unit of g"`.
    pub unit: String,
    /// What relaxing means, in words.
    pub explanation: String,
}

/// One combination of motors: the part names (`None` where that motor is
/// not a variable).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Combination {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drive_motor: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steer_motor: Option<String>,
}

/// Largest number of motor combinations one problem may ask for.
pub const MAX_COMBINATIONS: usize = 256;

impl Combination {
    /// `drive / steer` for tables.
    #[must_use]
    pub fn label(&self) -> String {
        format!(
            "{} / {}",
            self.drive_motor.as_deref().unwrap_or("(fixed)"),
            self.steer_motor.as_deref().unwrap_or("(fixed)")
        )
    }
}

/// One line of `result.candidates`: a combination, its best objective,
/// feasibility and tightest constraint; ranked feasible first, then by
/// objective (ties in combination order).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CandidateSummary {
    pub rank: usize,
    #[serde(flatten)]
    pub motors: Combination,
    pub objective: f64,
    pub feasible: bool,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tightest_constraint: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tightest_value: Option<f64>,
}

/// The catalogue a motor block picks from, and the names a list means.
pub(crate) fn names_of(
    pf: &ProblemFile,
    file: &Path,
    which: &str,
    names: &MotorNames,
) -> Result<(String, crate::catalogue::CurrentLimits, Vec<String>), InputError> {
    let key = format!("variables.{which}_motor");
    let block = pf.sizing.as_ref().and_then(|s| match which {
        "drive" => s.drive.motor.as_ref(),
        _ => s.steer.motor.as_ref(),
    });
    let Some(MotorChoice::Catalogue {
        catalogue, limits, ..
    }) = block.map(crate::catalogue::MotorSpec::choice)
    else {
        return Err(InputError::new(
            file,
            key,
            format!(
                "needs sizing.{which}.motor to pick from a catalogue ({{\"catalogue\": ..., \"name\": ..., \"current_limit\": ...}}): the names are looked up there"
            ),
        ));
    };
    let path = file.parent().unwrap_or(Path::new("")).join(catalogue);
    let cat = crate::catalogue::Catalogue::load(&path)?;
    let list: Vec<String> = match names {
        MotorNames::All => cat.names().map(str::to_string).collect(),
        MotorNames::List(v) => v.clone(),
    };
    if list.is_empty() {
        return Err(InputError::new(file, key, "lists no motor"));
    }
    for (i, n) in list.iter().enumerate() {
        if list[..i].contains(n) {
            return Err(InputError::new(
                file,
                format!("{key}[{i}]"),
                format!("`{n}` is listed twice"),
            ));
        }
        // Resolving checks the name and the block's current limits for this motor.
        if let Err((k, m)) = cat.motor_spec(n, *limits) {
            let k = if k == "name" {
                format!("{key}[{i}]")
            } else {
                format!("sizing.{which}.motor.{k} (with {key}[{i}] = {n:?})")
            };
            return Err(InputError::new(file, k, m));
        }
    }
    Ok((catalogue.clone(), *limits, list))
}

/// Checks `variables.drive_motor` / `steer_motor` (called by file
/// validation, so a bad list is refused before any work).
pub fn validate_choices(
    pf: &ProblemFile,
    file: &Path,
    vars: &VariablesSpec,
) -> Result<(), InputError> {
    let mut count = 1usize;
    for (which, names) in [("drive", &vars.drive_motor), ("steer", &vars.steer_motor)] {
        if let Some(names) = names {
            count = count.saturating_mul(names_of(pf, file, which, names)?.2.len());
        }
    }
    if count > MAX_COMBINATIONS {
        return Err(InputError::new(
            file,
            "variables",
            format!("{count} motor combinations: at most {MAX_COMBINATIONS}"),
        ));
    }
    Ok(())
}

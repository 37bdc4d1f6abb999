//! The one JSON schema of problem, design and result files (SPEC 6), and
//! its validation into a [`Design`] with errors that name the key.
//!
//! Unknown keys are errors at every level (a typo must not pass silently).
//! Serde alone does not say where a type error is; [`parse`] runs it through
//! `serde_path_to_error` so every message carries its dotted key path.
//! The schema's types are here, the `physical` block's with its range
//! checks in `physical.rs`; [`DesignFile::validate_problem`] and the checks
//! behind it are in `validate/`. Catalogue files (SPEC 10), which motor
//! blocks name, are read and looked up in `catalogue.rs` ([`Catalogue`]).

use std::fmt;
use std::path::Path;

use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::catalogue::MotorChoice;
use crate::design::{Design, LoadCase, Model, ModelKind, PhysicalModel};
use crate::error::{InputError, compact};
use crate::footprint::GeometrySpec;
use crate::model::{CasterParams, PARAM_NAMES, polar_angles};
use crate::objective::{Metric, ObjectiveConfig, Steering};
use crate::sizing::SizingSpec;

/// Largest wheel count accepted.
pub const MAX_WHEELS: usize = 64;
/// Largest number of steering samples accepted.
pub const MAX_SAMPLES: usize = 100_000;

/// Every isocaster file (SPEC 6): a design file, which a problem file is
/// with `variables` and `solver`, and a result file with a `result` block.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignFile {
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
    /// The chassis outline and the casters' housings (SPEC 11.1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub geometry: Option<GeometrySpec>,
    #[serde(default)]
    pub objective: ObjectiveSpec,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sizing: Option<SizingSpec>,
    /// Payloads that change, each a body combined with the chassis
    /// (SPEC 11.4; physical model only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub load_cases: Option<Vec<LoadCaseSpec>>,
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

pub use crate::model::{PHYSICAL_PARAMS, PHYSICAL_VARIABLES};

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
    /// The second objective that decides among the designs whose objective
    /// ties with the optimum (`optimize`): a name of
    /// [`crate::evaluate::SecondObjective::from_name`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tie_break: Option<String>,
    /// How far above the optimum (relative) still ties for `tie_break`;
    /// default [`DEFAULT_TIE_TOLERANCE`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tie_tolerance: Option<f64>,
}

/// The default of `objective.tie_tolerance`: the spread of a local solve at
/// a kink of the objective, with room (see
/// [`crate::optimize::undecided::UNDECIDED_TOL`]).
pub const DEFAULT_TIE_TOLERANCE: f64 = 1e-9;

/// The range of `objective.tie_tolerance`.
pub const TIE_TOLERANCE_RANGE: [f64; 2] = [1e-12, 0.5];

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
            tie_break: None,
            tie_tolerance: None,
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

/// Most entries of `load_cases` (SPEC 11.4).
pub const MAX_LOAD_CASES: usize = 64;
/// Longest load-case name [characters].
pub const MAX_CASE_NAME: usize = 64;

/// One entry of `load_cases` (SPEC 11.4): a payload body carried by the
/// chassis.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadCaseSpec {
    /// A unique plain name (no control characters), shown in reports.
    pub name: String,
    /// Payload mass `m_p` [kg], `>= 0`.
    pub payload: f64,
    /// Its centre of mass in {B} [m] (default the chassis's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub com: Option<[f64; 2]>,
    /// Its height above the floor [m] (default the chassis's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub com_height: Option<f64>,
    /// Its yaw inertia about its own centre of mass [kg m^2] (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw_inertia: Option<f64>,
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
    /// `motors_tip`: the motors must not be able to tip the base
    /// (`tip_ratio <= 1`, SPEC 11.3).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub motors_cannot_tip: bool,
    /// `motors_slip`: the motors must not be able to spin the wheels
    /// (`slip_ratio <= 1`, SPEC 11.3).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub motors_cannot_slip: bool,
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

/// Largest number of motor names a `variables.*_motor` list may hold (as
/// many as the combinations may number, the other motor fixed), checked
/// while the list is read.
pub const MAX_MOTOR_CHOICES: usize = MAX_COMBINATIONS;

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
                            "at most {MAX_MOTOR_CHOICES} motor names (at most {MAX_COMBINATIONS} motor combinations in all)"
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
    /// Objective evaluations of the whole job (every motor combination).
    pub evaluations: u64,
    /// Wall time of the whole job (every motor combination).
    pub wall_time_s: f64,
    /// With motors as variables: the evaluations of the chosen
    /// combination's job alone.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub winner_evaluations: Option<u64>,
    /// With motors as variables: the wall time of the chosen combination's
    /// job alone.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub winner_wall_time_s: Option<f64>,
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
    /// With `objective.tie_break`: what the second stage decided.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tie_break: Option<TieBreakSummary>,
}

/// `result.tie_break`: the second objective that decided among the designs
/// tying with the optimum.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TieBreakSummary {
    /// Its name (`objective.tie_break`).
    pub objective: String,
    /// `objective.tie_tolerance`.
    pub tolerance: f64,
    /// The optimum of the problem's objective, `f*`.
    pub optimum: f64,
    /// The tie-break objective at the optimiser's design.
    pub before: f64,
    /// The tie-break objective at the result's design.
    pub value: f64,
    /// Whether the tie-break chose the design (it improved on the
    /// optimiser's by more than 1e-6, relative); if not, the optimiser's
    /// design stands.
    pub decided: bool,
    /// Evaluations of the second stage.
    pub evaluations: u64,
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

/// Parses the text of a problem, design or result file
/// ([`crate::input::parse_json`]). Errors name the key path (`design.b`,
/// `wheels.placement.angles_deg[2]`, ...).
pub fn parse(text: &str, file: &Path) -> Result<DesignFile, InputError> {
    crate::input::parse_json(text, file)
}

pub use crate::input::MAX_FILE_BYTES;

/// Reads and parses a file ([`crate::input::read_text`]: a regular file
/// of at most [`MAX_FILE_BYTES`]).
pub fn read(path: &Path) -> Result<DesignFile, InputError> {
    parse(&crate::input::read_text(path, "")?, path)
}

/// Reads, parses and validates a file.
pub fn load(path: &Path) -> Result<(DesignFile, Design), InputError> {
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

/// Widest range of a free gear ratio (`variables.drive_ratio`,
/// `variables.steer_ratio`): upper at most this times lower.
pub const MAX_RATIO_SPAN: f64 = 1e6;

/// Most independent starts of a job (`solver.restarts`).
pub const MAX_RESTARTS: usize = 1000;
/// Most iterations of a start's global phase (`solver.iterations`).
pub const MAX_ITERATIONS: u64 = 1_000_000_000;
/// Most particles of the swarm (`solver.population`).
pub const MAX_POPULATION: usize = 10_000;

// ------------------------------------------------ result and motor-choice records --

/// One entry of `result.active`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActiveEntry {
    /// `"constraint"`, `"bound"` (a variable at a bound) or `"flat"` (a
    /// variable nothing depends on, kept at the problem's value).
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

/// How far a job (or a motor combination's job) got before it ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RunStatus {
    /// Every planned start ran to its end: the job's answer.
    Finished,
    /// Interrupted after some starts began: its best is a best so far.
    Interrupted,
    /// Interrupted before any start began: only the problem's own design
    /// was evaluated.
    NotRun,
    /// A motor combination whose bound (its optimum without the
    /// capability constraints) exceeds the chosen combination's objective:
    /// it cannot be the best, and its full job did not run.
    Skipped,
}

/// Largest number of motor combinations one problem may ask for.
pub const MAX_COMBINATIONS: usize = 4096;

impl Combination {
    /// `drive / steer` for tables.
    #[must_use]
    pub fn label(&self) -> String {
        format!(
            "{} / {}",
            crate::format::printable(self.drive_motor.as_deref().unwrap_or("(fixed)")),
            crate::format::printable(self.steer_motor.as_deref().unwrap_or("(fixed)"))
        )
    }
}

/// One line of `result.candidates`: a combination, how far its job got,
/// and for a finished one its rank, best objective, feasibility and
/// tightest constraint. Only finished combinations are ranked (feasible
/// first, then by objective, ties in combination order); an interrupted
/// choice lists the others after them, unranked and without figures.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CandidateSummary {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rank: Option<usize>,
    #[serde(flatten)]
    pub motors: Combination,
    #[serde(default = "finished")]
    pub status: RunStatus,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub objective: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub feasible: Option<bool>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tightest_constraint: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tightest_value: Option<f64>,
    /// The combination's bound: the optimum of its relaxation (without
    /// the capability constraints), a lower bound of its objective; equal
    /// to `objective` when the relaxed optimum satisfied every constraint.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bound: Option<f64>,
    /// With `objective.tie_break`, for a combination that tied with the
    /// chosen one: its tie-break objective (the tied ones are ranked by
    /// it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tie_break: Option<f64>,
}

/// The status of a candidate written before statuses existed.
fn finished() -> RunStatus {
    RunStatus::Finished
}

mod catalogue;
mod physical;
mod sizing;
mod validate;
pub use catalogue::{Catalogue, CatalogueMotor, MAX_MOTORS, NEAR_MATCHES, resolve_pick};
pub use physical::{
    ChassisSpec, ForkSpec, MAX_COEFFICIENT, MAX_INERTIA, MAX_LENGTH, MAX_MASS, PhysicalSpec,
    RotorSpec, ValueRange, WheelSpec, check_com, check_motor_rotors,
};
pub(crate) use validate::names_of;
pub use validate::{resolve_sizing, validate_choices};

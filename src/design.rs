//! The validated design aggregate: everything needed to evaluate a base,
//! built from a design, problem or result file by
//! [`crate::spec::DesignFile::validate`].
//!
//! It sits above the model data ([`crate::model`], [`crate::physical`]), the
//! objective and the sizing, and combines them; nothing below imports it.

use crate::footprint::Geometry;
use crate::model::CasterParams;
use crate::objective::{InertiaModel, ObjectiveConfig};
use crate::physical::{Bodies, MotorRotors};
use crate::sizing::SizingSpec;

/// Which kinetic energy the design is evaluated with (`model`, SPEC 7).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ModelKind {
    /// The thesis's chain (SPEC 1–2), the default.
    #[default]
    Thesis,
    /// Chassis, forks, travelling wheels and rotors (SPEC 7).
    Physical,
}

impl ModelKind {
    /// Every model.
    pub const ALL: [ModelKind; 2] = [ModelKind::Thesis, ModelKind::Physical];

    /// Parses a model name as written in files.
    #[must_use]
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.as_str() == s)
    }

    /// The name as written in files.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            ModelKind::Thesis => "thesis",
            ModelKind::Physical => "physical",
        }
    }
}

/// The kinetic energy a design is evaluated with, and its data: the one
/// place that says which model a design uses (`model`, SPEC 1–2 and 7).
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Model {
    /// The thesis's chain (SPEC 1–2): each module carries a share `m3` of
    /// the base.
    #[default]
    Thesis,
    /// Chassis, forks, travelling wheels and rotors (SPEC 7), with the load
    /// cases (SPEC 11.4).
    Physical(Box<PhysicalModel>),
}

impl Model {
    /// The model's name as written in files.
    #[must_use]
    pub fn kind(&self) -> ModelKind {
        match self {
            Model::Thesis => ModelKind::Thesis,
            Model::Physical(_) => ModelKind::Physical,
        }
    }

    /// The physical model's data; `None` for the thesis's.
    #[must_use]
    pub fn physical(&self) -> Option<&PhysicalModel> {
        match self {
            Model::Thesis => None,
            Model::Physical(pm) => Some(pm),
        }
    }

    /// [`Model::physical`], mutable.
    pub fn physical_mut(&mut self) -> Option<&mut PhysicalModel> {
        match self {
            Model::Thesis => None,
            Model::Physical(pm) => Some(pm),
        }
    }

    /// The load cases (SPEC 11.4); empty for the thesis's model and without
    /// `load_cases`.
    #[must_use]
    pub fn cases(&self) -> &[LoadCase] {
        self.physical().map_or(&[], |pm| &pm.cases)
    }
}

/// A validated design.
#[derive(Clone, Debug, PartialEq)]
pub struct Design {
    /// The design's name (the file's `name`, or its stem).
    pub name: String,
    /// Parameters shared by every module.
    pub caster: CasterParams,
    /// Placement angles `beta_i` [rad], one per wheel.
    pub betas: Vec<f64>,
    /// How the objective is sampled and weighted.
    pub objective: ObjectiveConfig,
    /// Motor sizing inputs, when the file has a `sizing` block.
    pub sizing: Option<SizingSpec>,
    /// `constraints.stability_margin_min`.
    pub margin_min: Option<f64>,
    /// The capability constraints and `constraints.kappa_max` (SPEC 8).
    pub limits: crate::capability::assess::SampledLimits,
    /// Which kinetic energy, with its data.
    pub model: Model,
    /// The footprint: outline, clearance, housing radius (SPEC 11.1).
    pub geometry: Option<Geometry>,
}

/// One load case (SPEC 11.4): its name and the physical model with its
/// payload body combined into the chassis.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadCase {
    pub name: String,
    pub physical: Bodies,
}

/// The physical model (SPEC 7): the bodies of the `physical` block, its
/// payload combined into the chassis (SPEC 11.4; with load cases, the first
/// case's), the rotors' names for reports, and the load cases.
#[derive(Clone, Debug, PartialEq)]
pub struct PhysicalModel {
    /// The label of each entry of `physical.rotors` in tables (its `name`,
    /// or `rotor N`), in file order.
    pub rotor_names: Vec<String>,
    pub data: Bodies,
    /// The load cases, each with its payload combined; empty without
    /// `load_cases`.
    pub cases: Vec<LoadCase>,
}

impl Design {
    /// The design of each load case (SPEC 11.4), evaluated whole: the same
    /// design with that case's physical model and no cases; empty without
    /// load cases.
    #[must_use]
    pub fn case_designs(&self) -> Vec<(String, Design)> {
        self.model
            .cases()
            .iter()
            .map(|c| (c.name.clone(), self.with_case(c)))
            .collect()
    }

    /// The design with load case `c`'s physical model and no cases.
    #[must_use]
    pub fn with_case(&self, c: &LoadCase) -> Design {
        let mut d = self.clone();
        if let Some(pm) = d.model.physical_mut() {
            pm.data = c.physical;
            pm.cases.clear();
        }
        d
    }

    /// Number of wheels `N`.
    #[must_use]
    pub fn wheel_count(&self) -> usize {
        self.betas.len()
    }

    /// Placement angles in degrees.
    #[must_use]
    pub fn angles_deg(&self) -> Vec<f64> {
        self.betas.iter().map(|b| b.to_degrees()).collect()
    }

    /// The motors of the sizing block as rotating elements (SPEC 7); zero
    /// without sizing.
    #[must_use]
    pub fn motor_rotors(&self) -> MotorRotors {
        self.sizing
            .as_ref()
            .map(SizingSpec::motor_rotors)
            .unwrap_or_default()
    }

    /// The kinetic energy model the objective evaluates.
    #[must_use]
    pub fn inertia_model(&self) -> InertiaModel {
        inertia_model(self.model.physical().map(|p| &p.data), self.sizing.as_ref())
    }
}

/// The kinetic energy model of a design with physical data `physical`
/// (`None`: the thesis's) and sizing block `sizing`.
#[must_use]
pub fn inertia_model(physical: Option<&Bodies>, sizing: Option<&SizingSpec>) -> InertiaModel {
    match physical {
        None => InertiaModel::Thesis,
        Some(p) => InertiaModel::Physical {
            physical: *p,
            motors: sizing.map(SizingSpec::motor_rotors).unwrap_or_default(),
        },
    }
}

//! # isocaster
//!
//! Design optimiser for omnidirectional mobile bases driven by powered
//! caster wheels, after Maung Than Zaw, "Kinematic and Dynamic Analysis of
//! Mobile Robot" (NUS, 2003). The contract is `SPEC.md`; each module names
//! the SPEC section and thesis equations it implements.
//!
//! - [`model`]: the constant design data (module parameters, wheel placement).
//! - [`kinematics`]: wheel Jacobians and their inverses (thesis 3.1–3.2).
//! - [`dynamics`]: link inertias, `A(phi)`, `B`, `C` (thesis 4.1).
//! - [`opspace`]: `Lambda_i`, the augmented object, ellipses (thesis 4.2).
//! - [`objective`]: the sampled condition number objective (the hot path).

pub mod dynamics;
pub mod kinematics;
pub mod model;
pub mod objective;
pub mod opspace;

pub use model::CasterParams;
pub use objective::{Metric, ObjectiveConfig, ObjectiveValue, Steering, Workspace};

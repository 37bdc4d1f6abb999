//! # isocaster
//!
//! Design optimiser for omnidirectional mobile bases driven by powered
//! caster wheels, after Maung Than Zaw, "Kinematic and Dynamic Analysis of
//! Mobile Robot" (NUS, 2003). The contract is `SPEC.md`; each module names
//! the SPEC section and thesis equations it implements.
//!
//! - [`model`]: the constant design data (module parameters, wheel placement).
//! - [`physical`]: the physical model's bodies and rotors (SPEC 7).
//! - [`design`]: the validated design aggregate (model data, objective, sizing).
//! - [`kinematics`]: wheel Jacobians and their inverses (thesis 3.1–3.2).
//! - [`dynamics`]: link inertias, `A(phi)`, `B`, `C` (thesis 4.1).
//! - [`linalg`]: small symmetric matrices, arrowhead eigenvalues, trigonometric series.
//! - [`opspace`]: `Lambda_i`, the augmented object, ellipses (thesis 4.2).
//! - [`capability`]: the acceleration zonotope, tipping, inertia matching (SPEC 8, 9).
//! - [`objective`]: the sampled condition number objective (the hot path).
//! - [`optimize`]: optimisation jobs with argmin, multi-start, polish.
//! - [`simulate`]: the kinematic simulation under a constant twist (SPEC 5, thesis 3.4).
//! - [`sweep`]: parameter sweeps over a grid of one or two design parameters.
//! - [`sizing`]: motor sizing (SPEC 3, thesis Appendix A) and the constraints.
//! - [`catalogue`]: catalogue motors on the DC-motor line and their ratings (SPEC 10).
//! - [`stability`]: the support-polygon stability margin (SPEC 4).
//! - [`footprint`]: the chassis outline and the casters' swept circles (SPEC 11.1).
//! - [`motors`]: the motor specification sheet (Markdown, CSV, JSON).
//! - [`spec`]: the JSON file schema and its validation (SPEC 6).
//! - [`evaluate`]: the full evaluation of a design (`isocaster evaluate`).
//! - [`compare`]: candidates side by side, ranked (`isocaster compare`).
//! - [`report`]: tables, summaries, exports and plots.
//! - [`reproduce`]: the thesis's figures and tables recomputed, with verdicts (`isocaster reproduce`).
//! - [`template`]: the problem files `isocaster init` writes.
//! - [`error`], [`input`], [`io`]: errors with exit codes; reading input files; atomic file output.
//!
//! The command line (clap, printing, exit codes) is the binary's (`src/main.rs`,
//! `src/cli/`); this library parses no arguments and prints nothing.

// Units are written in brackets (`[m]`, `[N m]`, `[rad/s]`) throughout the
// docs, as engineers write them; they are not intra-doc links.
#![allow(rustdoc::broken_intra_doc_links)]

pub mod capability;
pub mod catalogue;
pub mod compare;
pub mod constraint;
pub mod design;
pub mod dynamics;
pub mod error;
pub mod evaluate;
pub mod exact;
pub mod export;
pub mod footprint;
pub mod format;
pub mod input;
pub mod io;
pub mod kinematics;
pub mod linalg;
pub mod model;
pub mod motors;
pub mod objective;
pub mod opspace;
pub mod optimize;
pub mod pareto;
pub mod physical;
pub mod plot;
pub mod report;
pub mod reproduce;
pub mod simulate;
pub mod sizing;
pub mod spec;
pub mod stability;
pub mod strict;
pub mod sweep;
pub mod template;

pub use design::Design;
pub use model::CasterParams;
pub use objective::{Metric, ObjectiveConfig, ObjectiveValue, Steering, Workspace};

//! Output for people and machines: tables, summaries, file exports, plots.

pub mod capability_plot;
pub mod compare;
pub mod directory;
pub mod figures;
pub mod html;
pub mod motor_plot;
pub mod pareto;
pub mod simulation;
pub mod summary;
pub mod sweep;
pub mod table;

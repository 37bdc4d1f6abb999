//! Output for people and machines: tables, summaries, file exports, plots.

pub mod capability_plot;
pub use crate::format;
pub mod html;
pub mod motor_plot;
pub mod pareto_plot;
pub mod plot;
pub mod summary;
pub mod table;

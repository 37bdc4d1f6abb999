//! Output for people and machines: tables, summaries, file exports, plots.

pub mod summary;
pub mod table;

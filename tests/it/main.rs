//! The one integration-test binary (issue 9 item 6): a module per area, so
//! the tests link once. Shared helpers are in [`common`], the golden numbers
//! in [`golden`]; data files stay in `tests/` (`tests/bad_inputs/`,
//! `tests/fixtures/`, `tests/data/`).

mod common;
mod golden;
mod schema;

mod active;
mod agreement;
mod capability;
mod catalogue;
mod catalogue_files;
mod cli;
mod compare;
mod constant;
mod export;
mod fast_paths;
mod files_reference;
mod flat;
mod gear_pareto;
mod interrupts;
mod layers;
mod math;
mod messages;
mod model_domain;
mod motor_choice;
mod optimize;
mod physical;
mod placement;
mod plots_front;
mod plots_ux;
mod reliability;
mod report_directory;
mod report_html;
mod reproduce;
mod rest;
mod simulate;
mod sizing;
mod spec11;
mod speed;
mod sweep_simulate;
mod undecided;

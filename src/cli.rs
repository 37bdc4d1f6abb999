//! Command-line definitions (clap). No logic here: see [`crate::app`].

use std::path::PathBuf;

use clap::{Parser, Subcommand, ValueEnum};

/// Design omnidirectional mobile bases driven by powered caster wheels.
///
/// isocaster evaluates and optimises the dynamic isotropy of a base (the
/// condition number of its operational-space kinetic energy matrix over
/// steering angles), sizes its drive and steering motors, and exports motor
/// specifications. Files are JSON (see SPEC.md); every command takes a
/// design, problem or result file.
#[derive(Debug, Parser)]
#[command(name = "isocaster", version, propagate_version = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// Output format of a comparison.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum TableFormat {
    /// Aligned text, for the terminal.
    Text,
    /// Markdown.
    Md,
    /// CSV, one row per candidate.
    Csv,
}

/// Output format of the motor specification sheet.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SheetFormat {
    /// Markdown, for people.
    Md,
    /// CSV, one row per motor, for spreadsheets.
    Csv,
    /// JSON, for tools.
    Json,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Optimise a problem: find the best feasible design within its bounds.
    ///
    /// Runs `solver.restarts` independent starts in parallel (seeded from the
    /// job seed, so the same problem and seed give the same result whatever
    /// the number of threads), polishes each best onto its active
    /// constraints, and writes DIR/result.json (the best design as a design
    /// file plus a `result` block), history.csv, motors.md, motors.csv,
    /// cnpp.svg and convergence.svg. Ctrl-C stops the job and writes the best
    /// design found so far, marked `interrupted`. Exit 0 when a feasible
    /// design was found, 1 when none was (the least infeasible is written) or
    /// the job was interrupted, 2 on bad input.
    Optimize {
        /// Problem file (JSON) with `variables` (and optionally `solver`).
        file: PathBuf,
        /// Output directory [default: results/<problem name>/].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Job seed (overrides solver.seed).
        #[arg(long)]
        seed: Option<u64>,
        /// Solver (overrides solver.name).
        #[arg(long, value_parser = ["particle-swarm", "nelder-mead", "simulated-annealing", "lbfgs"])]
        solver: Option<String>,
        /// Worker threads [default: all cores].
        #[arg(long)]
        threads: Option<usize>,
        /// No progress bar and no summary on stderr.
        #[arg(long)]
        quiet: bool,
        /// Also print the result file to stdout.
        #[arg(long)]
        json: bool,
    },
    /// Evaluate a design: condition numbers over steering angles, motor
    /// sizing, stability margin and constraints.
    ///
    /// Prints a readable summary; with --json, one JSON object with
    /// metrics.kappa_max, metrics.kappa_mean, metrics.objective,
    /// metrics.samples, sizing, stability_margin, constraints and feasible.
    /// Exit 0 whether or not the design is feasible; 2 on bad input.
    Evaluate {
        /// Design, problem or result file (JSON).
        file: PathBuf,
        /// Print one JSON object instead of the summary.
        #[arg(long)]
        json: bool,
    },
    /// Compare candidate designs side by side, ranked.
    ///
    /// Evaluates each design, problem or result file and shows the design
    /// parameters, wheels, kappa max and mean, objective, motor torques,
    /// speeds and powers, stability margin, the tightest constraint and
    /// feasibility; feasible designs rank first, then by objective, with the
    /// difference from the best.
    Compare {
        /// Two or more files (one is allowed).
        #[arg(required = true, num_args = 1..)]
        files: Vec<PathBuf>,
        /// Print JSON (a list in rank order) instead of a table.
        #[arg(long)]
        json: bool,
        /// Table format.
        #[arg(long, value_enum, default_value_t = TableFormat::Text)]
        format: TableFormat,
    },
    /// Print or write the motor specification sheet of a design.
    ///
    /// For the drive and the steering motor: load per wheel, forces, wheel
    /// torques, gear stages and ratio, efficiency, safety factor, required
    /// continuous and peak torque, speed and power, the rating, the margin
    /// and pass/fail. The file must have a `sizing` block.
    Motors {
        /// Design, problem or result file (JSON) with a `sizing` block.
        file: PathBuf,
        /// Sheet format.
        #[arg(long, value_enum, default_value_t = SheetFormat::Md)]
        format: SheetFormat,
        /// Write the sheet to this file (atomically) instead of stdout.
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

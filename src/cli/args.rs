//! Command-line definitions (clap): every flag, its help text and the
//! value parser that turns it into a typed value (a bad value is a usage
//! error, exit 2). The commands are run by [`super::run`].

// Doc comments here are clap's --help text, where `<name>` is a placeholder.
#![allow(rustdoc::invalid_html_tags)]

use std::path::PathBuf;

use clap::builder::{PossibleValue, PossibleValuesParser, RangedU64ValueParser, TypedValueParser};
use clap::{Args, Parser, Subcommand, ValueEnum};
use isocaster::design::ModelKind;
use isocaster::pareto::{self, Criterion};
use isocaster::spec::SolverName;
use isocaster::sweep::{Axis, SweepMetric};

/// Design omnidirectional mobile bases driven by powered caster wheels.
#[derive(Debug, Parser)]
#[command(name = "isocaster", version, propagate_version = true, long_about = cli_long_about())]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// A limit as the help writes it: `1e9`, `1e-6`, `100`.
fn compact(v: f64) -> String {
    if v != 0.0 && !(1e-3..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// `isocaster --help`: the limits come from the constants that enforce
/// them, so the text cannot drift from the checks.
fn cli_long_about() -> String {
    use isocaster::model::{LENGTH_RANGE, MASS_RANGE, MAX_MASS_RATIO, MAX_RATIO};
    use isocaster::spec::{MAX_ITERATIONS, MAX_POPULATION, MAX_RESTARTS, MAX_SAMPLES, MAX_WHEELS};
    format!(
        "Design omnidirectional mobile bases driven by powered caster wheels.\n\n\
         isocaster evaluates and optimises the dynamic isotropy of a base (the \
         condition number of its operational-space kinetic energy matrix over \
         steering angles), sizes its drive and steering motors, and exports motor \
         specifications. Files are JSON, every key described in docs/FILES.md; \
         `isocaster init FILE` writes a complete problem file to start from. Every \
         command but `init` and `reproduce` takes a design, problem or result file.\n\n\
         Limits: files up to {} MiB, 2-{MAX_WHEELS} wheels, up to {MAX_SAMPLES} samples, \
         {MAX_RESTARTS} restarts, {} iterations, {MAX_POPULATION} particles; lengths in \
         [{}, {}] m, masses in [{}, {}] kg, ratios of lengths up to {}, of masses {}. \
         SIGINT, SIGTERM and SIGHUP stop `optimize` (best design so far written; a \
         motor choice ranks only the combinations that finished), `pareto` (finished \
         points written), `sweep` and `simulate` (partial output discarded); each \
         exits 1.",
        isocaster::input::MAX_FILE_BYTES >> 20,
        compact(MAX_ITERATIONS as f64),
        compact(LENGTH_RANGE[0]),
        compact(LENGTH_RANGE[1]),
        compact(MASS_RANGE[0]),
        compact(MASS_RANGE[1]),
        compact(MAX_RATIO),
        compact(MAX_MASS_RATIO),
    )
}

/// `isocaster optimize --help`, its limits from the constants that enforce
/// them.
fn optimize_long_about() -> String {
    use isocaster::spec::{MAX_ITERATIONS, MAX_POPULATION, MAX_RESTARTS};
    format!(
        "Optimise a problem: find the best feasible design within its bounds \
         (`optimise` is accepted too).\n\n\
         Runs `solver.restarts` independent starts in parallel (seeded from the job \
         seed, so the same problem and seed give the same result whatever the number \
         of threads) and polishes each best onto its active constraints. Then it \
         explains the optimum: the active constraints and bounds with their \
         sensitivities, and the variables it does not decide (fixed a little \
         either way with the others re-optimised, the objective does not rise: \
         the optimum is a curve of designs); `objective.tie_break` (a second \
         objective, e.g. motor_torque) chooses among such designs. It writes \
         DIR/result.json (the best design as a design file plus a `result` block), \
         report.html (all of it on one page), history.csv, motors.md, motors.csv, \
         cnpp.svg, convergence.svg, base.svg, capability.svg (both motors rated), \
         the catalogue motors' torque-speed plots and, in the physical model, the \
         MuJoCo export (and removes those of an earlier run that this one does not \
         write). Ctrl-C, \
         SIGTERM or SIGHUP stops the job and writes the best design of the starts \
         that ran, marked `interrupted`. Limits: solver.restarts <= {MAX_RESTARTS}, \
         solver.iterations <= {}, solver.population <= {MAX_POPULATION}. Exit 0 when \
         a feasible design was found, 1 when none was (the least infeasible is \
         written) or the job was interrupted, 2 on bad input.",
        compact(MAX_ITERATIONS as f64),
    )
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
    /// JSON, a list in rank order (as `--json`).
    Json,
}

/// Output format of the motor specification sheet.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SheetFormat {
    /// Markdown, for people.
    Md,
    /// CSV, one row per motor with its margins, for spreadsheets (the base's
    /// constraints, such as the acceleration and tipping, are in md and json).
    Csv,
    /// JSON, for tools: everything, with the constraint table as `checks`.
    Json,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Optimise a problem: find the best feasible design within its bounds
    /// (`optimise` is accepted too).
    #[command(alias = "optimise", long_about = optimize_long_about())]
    Optimize(OptimizeArgs),
    /// Evaluate a design: condition numbers over steering angles, motor
    /// sizing, stability margin and constraints.
    ///
    /// Prints a readable summary; with --json, one JSON object with
    /// metrics.kappa_max, metrics.kappa_mean, metrics.objective,
    /// metrics.samples, sizing, stability_margin, constraints and feasible.
    /// Exit 0 whether or not the design is feasible; 2 on bad input.
    Evaluate(EvaluateArgs),
    /// Compare candidate designs side by side, ranked.
    ///
    /// Evaluates each design, problem or result file and shows the design
    /// parameters, wheels, kappa max and mean, objective, motor torques,
    /// speeds and powers, stability margin, the tightest constraint and
    /// feasibility; feasible designs rank first, then by objective, with the
    /// difference from the best.
    Compare(CompareArgs),
    /// Print or write the motor specification sheet of a design.
    ///
    /// For the drive and the steering motor: load per wheel, forces, wheel
    /// torques, gear stages and ratio, efficiency, safety factor, required
    /// continuous and peak torque, speed and power, the rating, the margin
    /// and pass/fail. The file must have a `sizing` block.
    ///
    /// Prints the sheet on stdout; with --out DIR, writes it (atomically) to
    /// DIR/motors.md, DIR/motors.csv or DIR/motors.json instead.
    Motors(MotorsArgs),
    /// Sweep one or two design parameters over a grid and map the metrics.
    ///
    /// Each grid point is the file's design with the swept parameter(s)
    /// replaced (wheels, objective, sizing and constraints kept). Per point:
    /// kappa_max, kappa_mean and the objective (as `evaluate`), the
    /// kinematic condition number, the stability margin, feasibility and the
    /// tightest constraint. The kinematic condition number is the largest,
    /// over the objective's steering samples, of the condition number
    /// sigma_max / sigma_min of the augmented actuated inverse Jacobian
    /// Jaug^-1 (thesis 3.13, 3.18), which equals that of the forward
    /// kinematics J_LPI (3.15).
    ///
    /// Writes DIR/sweep.csv (a header, then one row per grid point, x outer
    /// and y inner: x, [y], metric_<metric>, kappa_max, kappa_mean,
    /// objective, kinematic, stability_margin, feasible,
    /// tightest_constraint) and DIR/sweep.svg (a line plot for one axis, a
    /// heatmap with the infeasible cells hatched for two). Grid points are
    /// evaluated in parallel; the output does not depend on the number of
    /// threads. Prints the best grid point on stderr. At most 40000 grid
    /// points. A signal (Ctrl-C, SIGTERM, SIGHUP) stops the sweep, writes
    /// nothing and exits 1. Exit 2 on bad input.
    ///
    /// Example: isocaster sweep problems/thesis-four-wheel.json --x
    /// b:0.01:0.1:19 --y r:0.02:0.1:17 --metric kappa_max
    Sweep(SweepArgs),
    /// Simulate the base under a constant body twist (thesis 3.4).
    ///
    /// Integrates every wheel's steering angle phi and rolling angle rho
    /// under the actuated inverse kinematics (thesis 3.11-3.12) with RK4 at
    /// a fixed step, from the given initial steering angles (rho starts at
    /// 0). Writes DIR/simulation.csv (columns time [s], then per wheel i:
    /// rho_dot_i [rad/s], rho_i [rad], phi_dot_i [rad/s], phi_i [rad]; one
    /// row per sample, steps + 1 rows), DIR/simulation.svg (drive rates,
    /// drive angles, steering rates, steering angles against time, as the
    /// thesis's Figs. 3.11, 3.13, 3.15) and DIR/base.svg (the base from
    /// above with the initial and final steering angles, Figs. 3.12, 3.14,
    /// 3.16). Prints the final steering angles per wheel. A signal (Ctrl-C,
    /// SIGTERM, SIGHUP) stops the run, writes nothing and exits 1. Exit 2
    /// on bad input.
    ///
    /// Example: isocaster simulate problems/thesis-design.json --twist
    /// 0.5,0,0 --time 0.6
    Simulate(SimulateArgs),
    /// Trace the trade-off front of two objectives (epsilon-constraint).
    ///
    /// Epsilon-constraint: the two single-objective optima are the ends;
    /// between them the points minimise A subject to B <= epsilon for
    /// evenly spaced epsilon (constraint `pareto_epsilon`), each polished
    /// from its solved neighbour's design (see --independent). Writes
    /// DIR/pareto.csv, DIR/pareto.svg and each point as a result file
    /// DIR/point-NNN.json; dominated points are dropped and reported, and
    /// the point files of an earlier run removed. Ctrl-C keeps the finished
    /// points.
    Pareto(ParetoArgs),
    /// Recompute the thesis's figures and tables and compare them with its
    /// claims.
    ///
    /// Writes, for every analysis of thesis chapters 3-4 and Appendix A, an
    /// SVG plot and the CSV data behind it into DIR, and DIR/README.md with
    /// one entry per figure or table: the thesis's claim, what isocaster
    /// computes, and a verdict (agree / differ, with the reason). Needs no
    /// input file. Prints one line per analysis on stderr and the tally at
    /// the end.
    Reproduce(ReproduceArgs),
    /// Write a complete problem file to start from.
    ///
    /// Every key of the chosen model with its default (or a typical value)
    /// filled in, and a `description` saying what to edit; it evaluates and
    /// optimises as it is. Every key is described in docs/FILES.md. Refuses
    /// to overwrite an existing file (exit 2) unless --force.
    Init(InitArgs),
    /// Export the designed base to a simulator: MJCF (MuJoCo) or URDF (ROS).
    ///
    /// Writes the physical model's bodies (chassis on a free joint; per
    /// caster a fork on its steering hinge, a wheel on its axle hinge with a
    /// contact site, and a body per rotor tied to the joints by a fixed
    /// tendon and a tendon equality), actuators with the motors' peak
    /// torques [N m] as control ranges and the gear transmission.
    /// MJCF: DIR/<name>.xml and DIR/scene.xml (a floor with the tyre-floor
    /// friction, the base resting on its wheels); open it with
    /// `python -m mujoco.viewer --mjcf=DIR/scene.xml`. URDF: DIR/<name>.urdf,
    /// without rotor inertia and the drive's coupling (URDF has neither).
    /// SI units, z up. A thesis-model file, or a rotor that turns at neither
    /// 0 nor 1 times the chassis's yaw rate, exits 2.
    Export(ExportArgs),
}

/// The options of the jobs that run on worker threads with a progress bar
/// (`optimize`, `sweep`, `pareto`).
#[derive(Debug, Args)]
pub struct JobOptions {
    /// Worker threads [default: all cores, or RAYON_NUM_THREADS].
    #[arg(long, value_name = "N", value_parser = threads_parser())]
    pub threads: Option<usize>,
    /// No progress bar and no summary on stderr.
    #[arg(short, long)]
    pub quiet: bool,
}

/// The arguments of `isocaster optimize`.
#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// Problem file (JSON) with `variables` (and optionally `solver`).
    pub file: PathBuf,
    /// Output directory [default: results/<problem name>/].
    #[arg(short, long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Job seed (overrides solver.seed).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Solver (overrides solver.name).
    #[arg(long, value_parser = solver_parser())]
    pub solver: Option<SolverName>,
    #[command(flatten)]
    pub job: JobOptions,
    /// Also print the result file to stdout.
    #[arg(long)]
    pub json: bool,
    /// With motors as variables: optimise every combination in full instead
    /// of skipping those whose bound (the optimum without the capability
    /// constraints) cannot beat the best (same pick, slower; for checks).
    #[arg(long)]
    pub exhaustive: bool,
}

/// The arguments of `isocaster evaluate`.
#[derive(Debug, Args)]
pub struct EvaluateArgs {
    /// Design, problem or result file (JSON).
    pub file: PathBuf,
    /// Print one JSON object instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// Print only the results: no notes on the defaults the answer relies on.
    #[arg(short, long)]
    pub quiet: bool,
    /// Steering angles [deg], one per wheel, comma-separated, at which
    /// --json also gives Lambda_aug (`lambda_aug.at`); repeatable.
    #[arg(long = "steering-deg", value_name = "DEG,DEG,...", action = clap::ArgAction::Append, allow_hyphen_values = true)]
    pub steering_deg: Vec<String>,
}

/// The arguments of `isocaster compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// Design, problem or result files (JSON), one or more (two or more to compare).
    #[arg(required = true, num_args = 1..)]
    pub files: Vec<PathBuf>,
    /// Print JSON (a list in rank order) instead of a table: the same
    /// as `--format json`.
    #[arg(long)]
    pub json: bool,
    /// Table format.
    #[arg(long, value_enum, default_value_t = TableFormat::Text)]
    pub format: TableFormat,
    /// Print only the results (the table or JSON); compare prints nothing
    /// else today, the flag is accepted like the other commands'.
    #[arg(short, long)]
    pub quiet: bool,
}

/// The arguments of `isocaster motors`.
#[derive(Debug, Args)]
pub struct MotorsArgs {
    /// Design, problem or result file (JSON) with a `sizing` block.
    pub file: PathBuf,
    /// Sheet format.
    #[arg(long, value_enum, default_value_t = SheetFormat::Md)]
    pub format: SheetFormat,
    /// Print the sheet as JSON: the same as `--format json`.
    #[arg(long)]
    pub json: bool,
    /// Output directory: write DIR/motors.<md|csv|json> instead of
    /// printing the sheet.
    #[arg(short, long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// With --out: do not say on stderr which file was written.
    #[arg(short, long)]
    pub quiet: bool,
}

/// The arguments of `isocaster sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Design, problem or result file (JSON).
    pub file: PathBuf,
    /// First axis (required): NAME:MIN:MAX:STEPS, NAME a design
    /// parameter (b, r, h, t, w [m]; m1, m2, m3 [kg]; see docs/FILES.md),
    /// 0 < MIN < MAX, STEPS >= 2 values spaced linearly, both ends
    /// included.
    #[arg(long, value_name = "NAME:MIN:MAX:STEPS", value_parser = Axis::parse)]
    pub x: Axis,
    /// Second axis, as --x (another parameter): a two-dimensional grid.
    #[arg(long, value_name = "NAME:MIN:MAX:STEPS", value_parser = Axis::parse)]
    pub y: Option<Axis>,
    /// Value plotted and ranked by (the best point is its minimum).
    #[arg(long, value_parser = sweep_metric_parser(), default_value = "objective")]
    pub metric: SweepMetric,
    /// Output directory [default: results/<name>/sweep/].
    #[arg(short, long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub job: JobOptions,
    /// Also print the sweep (axes, points, best) as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// The arguments of `isocaster simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Design, problem or result file (JSON).
    pub file: PathBuf,
    /// Body twist of the base centre in frame {B} (required): x_dot
    /// [m/s], y_dot [m/s], theta_dot [rad/s], comma separated (e.g.
    /// 0.5,0,0 or 0,0,1).
    #[arg(
        long,
        value_name = "VX,VY,WZ",
        allow_hyphen_values = true,
        value_parser = twist
    )]
    pub twist: [f64; 3],
    /// Simulated time T [s], > 0 (required).
    #[arg(
        long,
        value_name = "T",
        allow_hyphen_values = true,
        value_parser = duration
    )]
    pub time: f64,
    /// Number of RK4 steps; the CSV has steps + 1 rows. At least the
    /// stable minimum dt (|v| + h |w|) / b <= 1 (the error message gives
    /// it), at most 1000000 and steps x wheels <= 1000000.
    #[arg(
        long,
        value_name = "N",
        default_value = "2000",
        allow_hyphen_values = true,
        value_parser = RangedU64ValueParser::<usize>::new().range(1..=MAX_SIM_STEPS as u64)
    )]
    pub steps: usize,
    /// Initial steering angles [deg], one per wheel, comma separated
    /// [default: all 0, every wheel pointing at the base centre].
    #[arg(
        long,
        value_name = "D1,D2,...",
        allow_hyphen_values = true,
        value_parser = numbers
    )]
    pub initial_deg: Option<Numbers>,
    /// Output directory [default: results/<name>/simulation/].
    #[arg(short, long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print the final angles as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Print nothing (the files are still written).
    #[arg(short, long)]
    pub quiet: bool,
}

/// The arguments of `isocaster pareto`.
#[derive(Debug, Args)]
pub struct ParetoArgs {
    /// Problem file (JSON) with `variables`.
    pub file: PathBuf,
    /// The two objectives A,B: translational, full,
    /// linear_acceleration, angular_acceleration, motor_torque.
    #[arg(long, value_name = "A,B", value_parser = pareto::parse_objectives)]
    pub objectives: (Criterion, Criterion),
    /// Number of points, the two ends included (2 to 1000).
    #[arg(long, default_value_t = 11, value_parser = RangedU64ValueParser::<usize>::new().range(2..=pareto::MAX_POINTS as u64))]
    pub points: usize,
    /// Solve every interior point by the problem's full multi-start job,
    /// from scratch. By default the two ends get the full job and each
    /// interior point is polished locally from its solved neighbour's
    /// design (two chains, from the A end and from the B end, run at
    /// once), about four times faster; this option checks such a front.
    #[arg(long)]
    pub independent: bool,
    /// Output directory [default: results/<problem name>/].
    #[arg(short, long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub job: JobOptions,
    /// Print the front (points with both objectives, variables,
    /// feasibility, dominated) as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// The arguments of `isocaster reproduce`.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// Output directory.
    #[arg(short, long, value_name = "DIR", default_value = "results/thesis")]
    pub out: PathBuf,
    /// No progress lines and no summary on stderr.
    #[arg(short, long)]
    pub quiet: bool,
    /// Print the entries (id, title, files, claim, computed, verdict,
    /// why, numbers) as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// The simulator format of `isocaster export`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ExportFormat {
    /// MuJoCo's MJCF: <name>.xml and scene.xml.
    Mjcf,
    /// URDF: <name>.urdf (no rotors, no coupled joints).
    Urdf,
}

/// The arguments of `isocaster export`.
#[derive(Debug, Args)]
pub struct ExportArgs {
    /// Design, problem or result file (JSON) in the physical model.
    pub file: PathBuf,
    /// Simulator format.
    #[arg(long, value_enum, default_value_t = ExportFormat::Mjcf)]
    pub format: ExportFormat,
    /// Output directory (default results/<name>/).
    #[arg(short = 'o', long = "out", value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// The load case to export (`load_cases[].name`; default the first).
    #[arg(long, value_name = "NAME")]
    pub case: Option<String>,
    /// Print one JSON object (the files written, counts, the format's
    /// limits) instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// Print nothing but errors.
    #[arg(short, long)]
    pub quiet: bool,
}

/// The arguments of `isocaster init`.
#[derive(Debug, Args)]
pub struct InitArgs {
    /// The problem file to write (JSON).
    pub file: PathBuf,
    /// Dynamic model of the file: the thesis's or the physical one.
    #[arg(long, value_parser = model_parser(), default_value = "thesis")]
    pub model: ModelKind,
    /// Overwrite FILE if it exists.
    #[arg(long)]
    pub force: bool,
    /// Do not say on stderr which file was written.
    #[arg(short, long)]
    pub quiet: bool,
}

/// The values of `sweep --metric`: the names of [`SweepMetric`]
/// with their descriptions, and the spelling with hyphens (`kappa-max`) as
/// an alias.
fn sweep_metric_parser() -> impl TypedValueParser<Value = SweepMetric> {
    let values = SweepMetric::ALL.map(|m| {
        let v = PossibleValue::new(m.as_str()).help(m.description());
        match m {
            SweepMetric::KappaMax => v.alias("kappa-max"),
            SweepMetric::KappaMean => v.alias("kappa-mean"),
            SweepMetric::Objective | SweepMetric::Kinematic => v,
        }
    });
    PossibleValuesParser::new(values).map(|name| {
        let name = name.replace('-', "_");
        SweepMetric::from_name(&name).expect("a listed metric")
    })
}

/// Most worker threads of `--threads`.
pub const MAX_THREADS: usize = 1024;

/// Most RK4 steps of `simulate` (the output holds every sample).
pub const MAX_SIM_STEPS: usize = 1_000_000;

/// `--threads`: an integer from 1 to [`MAX_THREADS`].
fn threads_parser() -> RangedU64ValueParser<usize> {
    RangedU64ValueParser::<usize>::new().range(1..=MAX_THREADS as u64)
}

/// The values of `--solver`: every [`SolverName`], spelt as in files.
fn solver_parser() -> impl TypedValueParser<Value = SolverName> {
    PossibleValuesParser::new(SolverName::ALL.map(|n| PossibleValue::new(n.as_str())))
        .map(|name| SolverName::parse(&name).expect("a listed solver"))
}

/// The values of `init --model`: every [`ModelKind`], spelt as in files.
fn model_parser() -> impl TypedValueParser<Value = ModelKind> {
    PossibleValuesParser::new(ModelKind::ALL.map(|m| {
        PossibleValue::new(m.as_str()).help(match m {
            ModelKind::Thesis => "The thesis's model: each module carries a share m3 of the base",
            ModelKind::Physical => "The physical model (a chassis body, rotor inertias)",
        })
    }))
    .map(|name| ModelKind::parse(&name).expect("a listed model"))
}

/// A comma-separated list of finite numbers (`--initial-deg`).
#[derive(Clone, Debug, PartialEq)]
pub struct Numbers(pub Vec<f64>);

/// Parses a comma-separated list of finite numbers.
fn numbers(s: &str) -> Result<Numbers, String> {
    s.split(',')
        .map(|t| {
            let t = t.trim();
            let v: f64 = t.parse().map_err(|_| {
                format!("`{t}` in `{s}` is not a number (expected comma-separated numbers)")
            })?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(format!("`{t}` in `{s}` must be finite"))
            }
        })
        .collect::<Result<_, _>>()
        .map(Numbers)
}

/// `--twist VX,VY,WZ`: three finite numbers.
fn twist(s: &str) -> Result<[f64; 3], String> {
    let v = numbers(s)?.0;
    v[..].try_into().map_err(|_| {
        format!(
            "expected three numbers VX,VY,WZ (m/s, m/s, rad/s), got {} in `{s}`",
            v.len()
        )
    })
}

/// `--time T`: a finite number of seconds > 0.
fn duration(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(t) if t.is_finite() && t > 0.0 => Ok(t),
        _ => Err(format!(
            "must be a finite number of seconds > 0 (got `{s}`)"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn clap_definition_is_consistent() {
        Cli::command().debug_assert();
    }

    /// The solver names `--solver` accepts are exactly those `solver.name`
    /// accepts in a file (serde lists every variant in its error).
    #[test]
    fn solver_names_of_the_cli_and_the_file_format_agree() {
        let cli = Cli::command();
        let opt = cli.find_subcommand("optimize").unwrap();
        let arg = opt
            .get_arguments()
            .find(|a| a.get_id() == "solver")
            .unwrap();
        let on_cli: Vec<String> = arg
            .get_possible_values()
            .iter()
            .map(|v| v.get_name().to_string())
            .collect();
        let err = serde_json::from_str::<SolverName>("\"no-such-solver\"")
            .unwrap_err()
            .to_string();
        let in_files: Vec<String> = err
            .split('`')
            .skip(3)
            .step_by(2)
            .map(str::to_string)
            .collect();
        assert!(!in_files.is_empty(), "{err}");
        let mut a = on_cli.clone();
        let mut b = in_files.clone();
        a.sort();
        b.sort();
        assert_eq!(a, b, "--solver {on_cli:?} vs solver.name {in_files:?}");
        for name in &on_cli {
            let parsed = Cli::try_parse_from(["isocaster", "optimize", "p.json", "--solver", name])
                .expect(name);
            let Command::Optimize(o) = parsed.command else {
                panic!()
            };
            let from_file: SolverName = serde_json::from_str(&format!("\"{name}\"")).unwrap();
            assert_eq!(o.solver, Some(from_file), "{name}");
        }
    }
}

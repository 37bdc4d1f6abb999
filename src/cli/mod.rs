//! The command runners: one module per command (or a few small ones
//! together), each turning its parsed arguments into library calls and the
//! results into printed output and files.

pub mod args;
mod export;
mod files;
mod optimize;
mod pareto;
mod simulate;
mod sweep;

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::Context;
use isocaster::design::Design;
use isocaster::error::Result;
use isocaster::io::OutputDir;
use isocaster::spec::{self, DesignFile};

use args::{Cli, Command};

/// Runs a parsed command line.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Optimize(a) => optimize::run(&a),
        Command::Evaluate(a) => files::evaluate(&a),
        Command::Compare(a) => files::compare(&a),
        Command::Motors(a) => files::motors(&a),
        Command::Sweep(a) => sweep::run(&a),
        Command::Simulate(a) => simulate::run(&a),
        Command::Pareto(a) => pareto::run(&a),
        Command::Reproduce(a) => files::reproduce(&a),
        Command::Init(a) => files::init(&a),
        Command::Export(a) => export::run(&a),
    }
}

/// Prints to stdout, treating a closed pipe (`isocaster ... | head`) as the
/// end of output rather than an error.
pub(crate) fn print_stdout(s: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(s.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(anyhow::Error::from(e)
            .context("cannot write to stdout")
            .into()),
    }
}

/// Claims the output directory: `--out` when given, else `default`
/// (errors name `--out` or "output directory" accordingly). The directory
/// is the job's while the [`OutputDir`] lives.
pub(crate) fn claim_out(out: Option<&Path>, default: PathBuf) -> Result<(PathBuf, OutputDir)> {
    let dir = out.map_or(default, Path::to_path_buf);
    let what = if out.is_some() {
        "--out"
    } else {
        "output directory"
    };
    let owned = OutputDir::claim(&dir, what)?;
    Ok((dir, owned))
}

/// Reads and validates a design, problem or result file.
pub(crate) fn load(file: &Path) -> Result<(DesignFile, Design)> {
    Ok(spec::load(file)?)
}

pub(crate) fn to_json<T: serde::Serialize>(v: &T) -> Result<String> {
    Ok(isocaster::io::json_text(v)?)
}

/// A progress bar on stderr, drawn only when stderr is a terminal and the
/// command is not `--quiet`.
pub(crate) fn progress_bar(quiet: bool, len: u64, template: &str) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if quiet || !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let b = indicatif::ProgressBar::new(len);
    b.set_style(
        indicatif::ProgressStyle::with_template(template)
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    b
}

/// A rayon pool of `threads` workers (default: all cores, or
/// `RAYON_NUM_THREADS`).
pub(crate) fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool> {
    Ok(rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .context("cannot start worker threads")?)
}

/// Set by the signal handler; polled by running jobs.
pub(crate) static INTERRUPTED: std::sync::atomic::AtomicBool =
    std::sync::atomic::AtomicBool::new(false);

/// Catches SIGINT (Ctrl-C), SIGTERM (a scheduler, `kill`) and SIGHUP (a
/// closed terminal) alike: each sets [`INTERRUPTED`], which `optimize`,
/// `sweep` and `simulate` poll. A second signal does not kill the job
/// either; it finishes its cleanup and exits 1.
pub(crate) fn install_interrupt_handler() -> Result<()> {
    static ONCE: std::sync::OnceLock<Result<(), String>> = std::sync::OnceLock::new();
    ONCE.get_or_init(|| {
        ctrlc::set_handler(|| {
            INTERRUPTED.store(true, std::sync::atomic::Ordering::SeqCst);
        })
        .map_err(|e| e.to_string())
    })
    .clone()
    .map_err(|e| anyhow::anyhow!("cannot install the signal handler: {e}").into())
}

/// The error of a job stopped by a signal (exit 1).
pub(crate) fn interrupted_error(what: &str) -> isocaster::error::Error {
    anyhow::anyhow!("interrupted: {what}").into()
}

pub(crate) fn usage(msg: impl Into<String>) -> isocaster::error::Error {
    isocaster::error::Error::Usage(msg.into())
}

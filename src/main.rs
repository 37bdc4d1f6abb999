//! The `isocaster` binary: parse the command line, run, report one line on
//! error, exit 0 / 1 / 2 (SPEC 6).

use clap::Parser;

fn main() -> std::process::ExitCode {
    isocaster::app::install_panic_hook();
    let cli = isocaster::cli::Cli::parse();
    match isocaster::app::run(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::from(e.exit_code() as u8)
        }
    }
}

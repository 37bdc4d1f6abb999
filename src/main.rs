//! The `isocaster` binary: parse the command line, run, report one line on
//! error, exit 0 / 1 / 2 (SPEC 6).

use std::process::ExitCode;

use clap::Parser;
use clap::error::ErrorKind;

/// What `isocaster` without arguments prints (on stderr, exit 2).
const USAGE: &str = "usage: isocaster <optimize|evaluate|compare|motors|sweep|simulate|reproduce> [ARGS] (see `isocaster --help`)";

fn main() -> ExitCode {
    isocaster::app::install_panic_hook();
    if std::env::args_os().len() <= 1 {
        eprintln!("{USAGE}");
        return ExitCode::from(2);
    }
    let cli = match isocaster::cli::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return usage_error(&e),
    };
    // A panic anywhere (a worker thread's is carried here by rayon or by the
    // job thread's join) unwinds, running every cleanup on the way (temporary
    // files, the output directory's lock), and is reported here, once.
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| isocaster::app::run(cli))) {
        Ok(Ok(())) => ExitCode::SUCCESS,
        Ok(Err(e)) => {
            eprintln!("error: {}", one_line(&e.to_string()));
            ExitCode::from(e.exit_code() as u8)
        }
        Err(payload) => {
            eprintln!(
                "error: internal error: {} (please report this)",
                one_line(&isocaster::app::panic_message(payload.as_ref()))
            );
            ExitCode::from(1)
        }
    }
}

/// Escapes line breaks, so that an error is always one line.
fn one_line(s: &str) -> String {
    s.replace('\r', "\\r").replace('\n', "\\n")
}

/// Help and version go out as clap writes them; a usage error becomes one
/// line (clap's first line, which names the offending argument) and exit 2.
fn usage_error(e: &clap::Error) -> ExitCode {
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            let _ = e.print();
            ExitCode::SUCCESS
        }
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            ExitCode::from(2)
        }
        _ => {
            // clap's first paragraph, folded into one line.
            let text = e.render().to_string();
            let para: Vec<&str> = text
                .lines()
                .skip_while(|l| l.trim().is_empty())
                .take_while(|l| !l.trim().is_empty())
                .map(str::trim)
                .collect();
            let msg = para.join(" ");
            let msg = msg.strip_prefix("error: ").unwrap_or(&msg);
            eprintln!("error: {} (see `isocaster --help`)", one_line(msg));
            ExitCode::from(2)
        }
    }
}

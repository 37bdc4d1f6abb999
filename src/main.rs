//! The `isocaster` binary: parse the command line, run, report one line on
//! error, exit 0 / 1 / 2 (SPEC 6, [`isocaster::error::ExitCode`]).

mod cli;

use std::process::ExitCode;

use clap::Parser;
use clap::error::ErrorKind;
use isocaster::error::ExitCode as Exit;

/// What `isocaster` without arguments prints (on stderr, exit 2): one
/// line naming every command of the command line (from clap's list, so a
/// new command appears in it).
fn usage_line() -> String {
    use clap::CommandFactory;
    let names: Vec<String> = cli::args::Cli::command()
        .get_subcommands()
        .map(|c| c.get_name().to_string())
        .filter(|n| n != "help")
        .collect();
    format!(
        "usage: isocaster <{}> [ARGS] (see `isocaster --help`)",
        names.join("|")
    )
}

fn main() -> ExitCode {
    install_panic_hook();
    if std::env::args_os().len() <= 1 {
        eprintln!("{}", usage_line());
        return Exit::BadInput.into();
    }
    let args = match cli::args::Cli::try_parse() {
        Ok(args) => args,
        Err(e) => return usage_error(&e).into(),
    };
    // A panic anywhere (a worker thread's is carried here by rayon or by the
    // job thread's join) unwinds, running every cleanup on the way (temporary
    // files, the output directory's lock), and is reported here, once.
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| cli::run(args))) {
        Ok(Ok(())) => Exit::Success.into(),
        Ok(Err(e)) => {
            eprintln!("error: {}", one_line(&e.to_string()));
            e.exit_code().into()
        }
        Err(payload) => {
            eprintln!(
                "error: internal error: {} (please report this)",
                one_line(&panic_message(payload.as_ref()))
            );
            Exit::Failure.into()
        }
    }
}

/// Silences the default panic report (message and backtrace): the binary
/// reports a panic once, from the main thread, after the unwinding has
/// cleaned up (see [`panic_message`]).
fn install_panic_hook() {
    std::panic::set_hook(Box::new(|_| {}));
}

/// The message of a panic payload.
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown".to_string())
}

/// Escapes line breaks, so that an error is always one line.
fn one_line(s: &str) -> String {
    s.replace('\r', "\\r").replace('\n', "\\n")
}

/// Help and version go out as clap writes them; a usage error becomes one
/// line (clap's first line, which names the offending argument) and exit 2.
fn usage_error(e: &clap::Error) -> Exit {
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            let _ = e.print();
            Exit::Success
        }
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            Exit::BadInput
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
            Exit::BadInput
        }
    }
}

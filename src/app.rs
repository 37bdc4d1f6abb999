//! One function per command: files in, library calls, output out.

use std::path::Path;

use anyhow::Context;

use crate::cli::{Cli, Command, SheetFormat};
use crate::error::{InputError, Result};
use crate::evaluate;
use crate::io::{print_stdout, write_atomic};
use crate::model::Design;
use crate::report;
use crate::spec::{self, ProblemFile};

/// Runs a parsed command line.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Evaluate { file, json } => cmd_evaluate(&file, json),
        Command::Motors { file, format, out } => cmd_motors(&file, format, out.as_deref()),
    }
}

/// Turns a panic into one line on stderr and exit code 1 (no backtrace).
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let msg = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown".to_string());
        eprintln!("error: internal error: {msg} (please report this)");
        std::process::exit(1);
    }));
}

fn load(file: &Path) -> Result<(ProblemFile, Design)> {
    Ok(spec::load(file)?)
}

fn to_json<T: serde::Serialize>(v: &T) -> Result<String> {
    let mut s = serde_json::to_string_pretty(v).context("cannot serialise to JSON")?;
    s.push('\n');
    Ok(s)
}

fn cmd_evaluate(file: &Path, json: bool) -> Result<()> {
    let (_, d) = load(file)?;
    let e = evaluate::evaluate(&d);
    if json {
        print_stdout(&to_json(&e)?)?;
    } else {
        print_stdout(&report::summary::evaluation_text(&e))?;
    }
    Ok(())
}

fn cmd_motors(file: &Path, format: SheetFormat, out: Option<&Path>) -> Result<()> {
    let (_, d) = load(file)?;
    let Some(spec) = &d.sizing else {
        return Err(InputError::new(file, "sizing", "missing: the motor sheet needs a `sizing` block").into());
    };
    let (sz, _margin, c) = evaluate::constraints_of(&d.caster, &d.betas, Some(spec), d.margin_min);
    let sz = sz.expect("sizing present");
    let n = d.wheel_count();
    let text = match format {
        SheetFormat::Md => crate::motors::markdown(&d.name, &d.caster, n, spec, &sz, &c),
        SheetFormat::Csv => crate::motors::csv(&d.name, &d.caster, n, spec, &sz, &c)
            .context("cannot write CSV")?,
        SheetFormat::Json => to_json(&crate::motors::json(&d.name, &d.caster, n, spec, &sz, &c))?,
    };
    match out {
        Some(path) => {
            write_atomic(path, text.as_bytes())?;
            eprintln!("wrote {}", path.display());
        }
        None => print_stdout(&text)?,
    }
    Ok(())
}

//! The commands that read files and print: `evaluate`, `compare`, `motors`,
//! and the two that need no input, `init` and `reproduce`.

use anyhow::Context;
use isocaster::error::{InputError, Result, quote_path};
use isocaster::evaluate;
use isocaster::io::write_atomic;
use isocaster::report::summary;

use super::args::{
    CompareArgs, EvaluateArgs, InitArgs, MotorsArgs, ReproduceArgs, SheetFormat, TableFormat,
};
use super::{load, print_stdout, to_json, usage};

/// `isocaster init`: a complete problem file of the chosen model.
pub(crate) fn init(a: &InitArgs) -> Result<()> {
    let file = &a.file;
    if !a.force && file.exists() {
        return Err(usage(format!(
            "init: {} exists (use --force to overwrite it)",
            quote_path(file)
        )));
    }
    // The design is named after the file (docs/FILES.md, `name`): NAME.json
    // with NAME a plain name without dots (it becomes results/NAME/).
    let stem = file
        .file_name()
        .and_then(|s| s.to_str())
        .and_then(|s| s.strip_suffix(".json"));
    let Some(name) = stem.filter(|s| !s.contains('.') && isocaster::spec::is_plain_name(s)) else {
        return Err(usage(format!(
            "init: {}: the file must be named NAME.json, NAME a plain name without dots \
             (not empty, no '.', '/', '\\' or control character; it names the design and \
             its results/NAME/ directory)",
            quote_path(file)
        )));
    };
    // The directory must exist: init writes one file, it creates no directory.
    let dir = file
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    if !dir.is_dir() {
        return Err(usage(format!(
            "init: directory {} does not exist (create it first)",
            quote_path(dir)
        )));
    }
    let text = isocaster::template::problem_text(a.model, name);
    // The template must read back: a broken template is a bug, not bad input.
    isocaster::spec::parse(&text, file)
        .and_then(|pf| pf.validate_problem(file))
        .map_err(|e| anyhow::anyhow!("internal: the init template does not validate: {e}"))?;
    // The target is a regular file or nothing: init replaces no directory,
    // device, FIFO or socket and follows no dangling link. Every failure to
    // write it is about the path asked for (exit 2, naming it).
    if std::fs::symlink_metadata(file).is_ok() {
        let what = match std::fs::metadata(file) {
            Err(_) => Some("a symbolic link to nothing"),
            Ok(t) if t.is_dir() => Some("a directory"),
            Ok(t) if !t.is_file() => Some("not a regular file (a device, FIFO or socket)"),
            Ok(_) => None,
        };
        if let Some(what) = what {
            return Err(usage(format!("init: {} is {what}", quote_path(file))));
        }
    }
    write_atomic(file, text.as_bytes()).map_err(|e| {
        if e.chain().count() == 1 {
            // write_atomic's own refusal, which names the file.
            return usage(format!("init: {e}"));
        }
        let cause = e.root_cause().to_string();
        // The OS's words without its number: "Permission denied".
        let cause = cause.split(" (os error").next().unwrap_or(&cause);
        usage(format!("init: cannot write {}: {cause}", quote_path(file)))
    })?;
    if !a.quiet {
        eprintln!(
            "wrote {} ({} model; every key is described in docs/FILES.md)",
            quote_path(file),
            a.model.as_str()
        );
    }
    Ok(())
}

/// `isocaster reproduce`: the thesis's figures and tables with verdicts.
pub(crate) fn reproduce(a: &ReproduceArgs) -> Result<()> {
    let start = std::time::Instant::now();
    let progress = |line: &str| {
        if !a.quiet {
            eprintln!("{line}");
        }
    };
    let r = isocaster::reproduce::reproduce(&a.out, &progress)?;
    if !a.quiet {
        let (agree, differ) = r.tally();
        eprintln!(
            "{} entries ({agree} agree, {differ} differ), {} files in {} ({:.2} s); see {}",
            r.entries.len(),
            r.files().len(),
            a.out.display(),
            start.elapsed().as_secs_f64(),
            r.readme.display()
        );
    }
    if a.json {
        print_stdout(&to_json(&r.entries)?)?;
    }
    Ok(())
}

/// `isocaster evaluate`: the evaluation as text (with the defaults it
/// relies on, unless `--quiet`) or JSON.
pub(crate) fn evaluate(a: &EvaluateArgs) -> Result<()> {
    let (_, d) = load(&a.file)?;
    let configs = a
        .steering_deg
        .iter()
        .map(|s| steering_config(s, d.wheel_count()))
        .collect::<Result<Vec<_>>>()?;
    let mut e = evaluate::evaluate_design(&d);
    if a.json {
        e.lambda_aug = Some(evaluate::LambdaReport::of(&d, &e, &configs));
        print_stdout(&to_json(&e)?)?;
    } else {
        let mut text = summary::evaluation_text(&e);
        if !a.quiet {
            text.push_str(&summary::assumptions_text(&d));
        }
        print_stdout(&text)?;
    }
    Ok(())
}

/// One `--steering-deg` value: `n` comma-separated finite angles [deg], in radians.
fn steering_config(s: &str, n: usize) -> Result<Vec<f64>> {
    let phis: Vec<f64> = s
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite() && v.abs() <= 1e6)
        })
        .collect::<Option<Vec<f64>>>()
        .ok_or_else(|| {
            usage(format!(
                "--steering-deg {s:?}: give {n} finite angles in degrees, comma-separated"
            ))
        })?;
    if phis.len() != n {
        return Err(usage(format!(
            "--steering-deg {s:?}: {} angles for {n} wheels (one per wheel)",
            phis.len()
        )));
    }
    Ok(phis.into_iter().map(f64::to_radians).collect())
}

/// `isocaster compare`: the candidates ranked, in the chosen format.
pub(crate) fn compare(a: &CompareArgs) -> Result<()> {
    let format = if a.json { TableFormat::Json } else { a.format };
    let mut items = Vec::with_capacity(a.files.len());
    for f in &a.files {
        let (_, d) = load(f)?;
        items.push((f.display().to_string(), evaluate::evaluate_design(&d)));
    }
    let ranked = isocaster::compare::rank(items);
    let text = match format {
        TableFormat::Text => isocaster::report::compare::text(&ranked),
        TableFormat::Md => isocaster::report::compare::markdown(&ranked),
        TableFormat::Csv => isocaster::report::compare::csv(&ranked).context("cannot write CSV")?,
        TableFormat::Json => to_json(&ranked)?,
    };
    print_stdout(&text)
}

/// `isocaster motors`: the motor sheet, printed or written to `--out`.
pub(crate) fn motors(a: &MotorsArgs) -> Result<()> {
    let format = if a.json { SheetFormat::Json } else { a.format };
    let (_, d) = load(&a.file)?;
    if d.sizing.is_none() {
        return Err(InputError::new(
            &a.file,
            "sizing",
            "missing: the motor sheet needs a `sizing` block",
        )
        .into());
    };
    let basis = isocaster::motors::SheetBasis::of(&d);
    let sheet = basis
        .as_ref()
        .and_then(|b| isocaster::motors::Sheet::of(&d, b))
        .context("internal: the sizing block gives no sizing")?;
    let text = match format {
        SheetFormat::Md => isocaster::motors::markdown(&sheet),
        SheetFormat::Csv => isocaster::motors::csv(&sheet).context("cannot write CSV")?,
        SheetFormat::Json => to_json(&isocaster::motors::json(&sheet))?,
    };
    match &a.out {
        Some(dir) => {
            let path = dir.join(match format {
                SheetFormat::Md => "motors.md",
                SheetFormat::Csv => "motors.csv",
                SheetFormat::Json => "motors.json",
            });
            write_atomic(&path, text.as_bytes())?;
            if !a.quiet {
                eprintln!("wrote {}", path.display());
            }
        }
        None => print_stdout(&text)?,
    }
    Ok(())
}

//! `isocaster sweep`: one or two design parameters over a grid.

use std::path::Path;

use isocaster::error::{InputError, Result};
use isocaster::sweep;

use super::args::SweepArgs;
use super::{
    INTERRUPTED, claim_out, install_interrupt_handler, interrupted_error, load, print_stdout,
    progress_bar, thread_pool, to_json, usage,
};

/// `isocaster sweep`: the grid, sweep.csv and sweep.svg, the best point.
pub(crate) fn run(a: &SweepArgs) -> Result<()> {
    let file = a.file.as_path();
    let (x, y) = (a.x.clone(), a.y.clone());
    if let Some(y) = &y {
        if y.index == x.index {
            return Err(usage(format!(
                "--y: parameter `{}` is already swept by --x (choose another one)",
                y.name
            )));
        }
    }
    let total = x.steps * y.as_ref().map_or(1, |y| y.steps);
    if total > sweep::MAX_POINTS {
        return Err(usage(format!(
            "--y: the grid has {} x {} = {total} points, at most {} are allowed (fewer STEPS)",
            x.steps,
            y.as_ref().map_or(1, |y| y.steps),
            sweep::MAX_POINTS
        )));
    }
    INTERRUPTED.store(false, std::sync::atomic::Ordering::SeqCst);
    install_interrupt_handler()?;
    let (_, d) = load(file)?;
    if d.objective.metric.is_acceleration() {
        return Err(InputError::new(
            file,
            "objective.metric",
            format!(
                "sweep maps condition numbers; `{}` is not supported here yet (evaluate or optimize the design instead)",
                d.objective.metric.as_str()
            ),
        )
        .into());
    }
    for (flag, ax) in std::iter::once(("--x", &x)).chain(y.as_ref().map(|y| ("--y", y))) {
        ax.check_model(&d)
            .map_err(|m| usage(format!("{flag}: {m}")))?;
    }
    // Every grid point must lie in the model's domain: check the corners.
    for xv in [x.min, x.max] {
        for yv in y
            .as_ref()
            .map_or(vec![None], |y| vec![Some(y.min), Some(y.max)])
        {
            let mut c = d.caster;
            *c.get_mut(x.index) = xv;
            if let (Some(ya), Some(v)) = (&y, yv) {
                *c.get_mut(ya.index) = v;
            }
            let checked = if d.model.physical().is_some() {
                c.check_params(&isocaster::spec::PHYSICAL_PARAMS)
            } else {
                c.check()
            };
            if let Err((k, m)) = checked {
                let flag = match &y {
                    Some(ya) if ya.name == k => "--y",
                    _ => "--x",
                };
                return Err(usage(format!(
                    "{flag}: the grid reaches a design outside the model's domain ({k}: {m})"
                )));
            }
        }
    }
    let default = Path::new("results").join(&d.name).join("sweep");
    let (dir, owned) = claim_out(a.out.as_deref(), default)?;
    let bar = progress_bar(
        a.job.quiet,
        total as u64,
        "{spinner} [{elapsed_precise}] {bar:30} {pos}/{len} grid points, eta {eta}",
    );
    let pool = thread_pool(a.job.threads)?;
    let s = pool
        .install(|| sweep::run_until(&d, &x, y.as_ref(), a.metric, &|| bar.inc(1), &INTERRUPTED));
    bar.finish_and_clear();
    // A partial grid is discarded: the directory keeps what it had before.
    let Some(s) = s else {
        return Err(interrupted_error(&format!(
            "the sweep was stopped; nothing was written to {}",
            isocaster::error::quote_path(&dir)
        )));
    };
    isocaster::report::directory::write_sweep_dir(&owned, &s)?;
    if a.json {
        print_stdout(&to_json(&s)?)?;
    }
    if !a.job.quiet {
        eprint!("{}", isocaster::report::sweep::summary(&s));
        eprintln!(
            "wrote {} and {}",
            dir.join("sweep.csv").display(),
            dir.join("sweep.svg").display()
        );
    }
    Ok(())
}

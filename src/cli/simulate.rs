//! `isocaster simulate`: the kinematic simulation under a constant twist
//! (thesis 3.4) and its plots.

use std::path::Path;

use isocaster::error::Result;
use isocaster::report;
use isocaster::simulate::{self, SimulationSpec};

use super::args::{Numbers, SimulateArgs};
use super::{
    INTERRUPTED, claim_out, install_interrupt_handler, interrupted_error, load, print_stdout,
    to_json, usage,
};

/// Most wheel samples (`steps x wheels`) of `simulate`: simulation.csv stays
/// within ~100 MB.
pub const MAX_SIM_VALUES: usize = 1_000_000;

/// `isocaster simulate`: the run, simulation.csv, simulation.svg and
/// base.svg, the final angles.
pub(crate) fn run(a: &SimulateArgs) -> Result<()> {
    let file = a.file.as_path();
    let [vx, vy, wz] = a.twist;
    let (duration, steps) = (a.time, a.steps);
    INTERRUPTED.store(false, std::sync::atomic::Ordering::SeqCst);
    install_interrupt_handler()?;
    let (_, d) = load(file)?;
    let n = d.wheel_count();
    if steps.saturating_mul(n) > MAX_SIM_VALUES {
        return Err(usage(format!(
            "--steps: {steps} steps x {n} wheels exceeds {MAX_SIM_VALUES} wheel samples \
             (at most {} steps for {n} wheels)",
            MAX_SIM_VALUES / n
        )));
    }
    let min_steps = simulate::min_stable_steps(&d.caster, &[vx, vy, wz], duration);
    if (steps as f64) < min_steps {
        return Err(usage(format!(
            "--steps: {steps} RK4 steps are too few for a stable step: this twist and \
             --time need at least {min_steps} (step dt <= {} b / (|v| + h |w|))",
            simulate::STABLE_STEP
        )));
    }
    let initial_deg = match &a.initial_deg {
        None => vec![0.0; n],
        Some(Numbers(v)) => {
            if v.len() != n {
                return Err(usage(format!(
                    "--initial-deg: gives {} angles but {} has {n} wheels (one angle per wheel)",
                    v.len(),
                    file.display()
                )));
            }
            v.clone()
        }
    };
    let spec = SimulationSpec {
        twist: [vx, vy, wz],
        initial_phi: initial_deg.iter().map(|x| x.to_radians()).collect(),
        duration,
        steps,
    };
    let default = Path::new("results").join(&d.name).join("simulation");
    let (dir, owned) = claim_out(a.out.as_deref(), default)?;
    // An interrupted simulation is discarded: the directory keeps what it had.
    let sim = match simulate::simulate_until(&d.caster, &d.betas, &spec, &INTERRUPTED) {
        Ok(sim) => sim,
        Err(simulate::SimulateError::Interrupted) => {
            return Err(interrupted_error(&format!(
                "the simulation was stopped; nothing was written to {}",
                isocaster::error::quote_path(&dir)
            )));
        }
        Err(e) => return Err(usage(format!("simulate: {e}"))),
    };

    // The steering-rate limit of the sizing: motor max speed / G_steer.
    let steer_limit = simulate::steering_rate_limit(&d);
    if let Some((lim, what)) = &steer_limit {
        let peak = simulate::peak_steering_rate(&sim);
        if peak > *lim {
            let fmt = |v: f64| isocaster::format::fixed_trimmed(v, 4);
            eprintln!(
                "warning: the commanded motion needs a steering rate of {} °/s, above the limit of {} °/s ({what})",
                fmt(peak.to_degrees()),
                fmt(lim.to_degrees())
            );
        }
    }
    report::directory::write_simulation_dir(&owned, &d, &spec, &sim, steer_limit.as_ref())?;
    if a.quiet {
        return Ok(());
    }
    let r = report::simulation::SimulationReport::of(&d, &spec, &initial_deg, &sim);
    if a.json {
        print_stdout(&to_json(&r)?)?;
    } else {
        print_stdout(&r.text())?;
    }
    eprintln!(
        "wrote {}, simulation.svg and base.svg",
        dir.join("simulation.csv").display()
    );
    Ok(())
}

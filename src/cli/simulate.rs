//! `isocaster simulate`: the kinematic simulation under a constant twist
//! (thesis 3.4) and its plots.

use std::path::Path;

use anyhow::Context;
use isocaster::design::Design;
use isocaster::error::Result;
use isocaster::evaluate;
use isocaster::io::write_atomic;
use isocaster::plot::{self, Panel};
use isocaster::simulate::{self, SimulationSpec};

use super::args::{Numbers, SimulateArgs};
use super::{
    INTERRUPTED, claim_out, install_interrupt_handler, interrupted_error, load, print_stdout,
    to_json, usage,
};

/// Most wheel samples (`steps x wheels`) of `simulate`: simulation.csv stays
/// within ~100 MB.
pub const MAX_SIM_VALUES: usize = 1_000_000;

/// The largest steering rate the sizing's steering motor allows [rad/s]:
/// its maximum speed (a catalogue motor's free speed) over `G_steer`, with
/// where it comes from; `None` without sizing or steering motor rating.
fn steering_rate_limit(d: &Design) -> Option<(f64, String)> {
    let m = evaluate::assess_once(d).sizing?.steer;
    let (rpm, src) = match (&m.line, &m.rating) {
        (Some(l), _) => (l.free_speed_rpm, "free speed"),
        (None, Some(r)) => (r.max_speed_rpm, "max_speed_rpm"),
        _ => return None,
    };
    let lim = rpm * std::f64::consts::TAU / 60.0 / m.gear_ratio;
    (lim.is_finite() && lim > 0.0).then(|| {
        (
            lim,
            format!(
                "steering motor {src} {} rpm / G_steer {}",
                isocaster::format::fixed_trimmed(rpm, 1),
                isocaster::format::fixed_trimmed(m.gear_ratio, 3)
            ),
        )
    })
}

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
    let (dir, _owned) = claim_out(a.out.as_deref(), default)?;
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

    write_atomic(
        &dir.join("simulation.csv"),
        simulate::csv(&sim)
            .context("cannot write simulation.csv")?
            .as_bytes(),
    )?;

    // Plots: at most ~2000 points per series (the CSV has every sample).
    let len = sim.time.len();
    let stride = len.div_ceil(2000).max(1);
    let idx: Vec<usize> = (0..len)
        .step_by(stride)
        .chain((len > 0 && (len - 1) % stride != 0).then_some(len - 1))
        .collect();
    let fmt = |v: f64| isocaster::format::fixed_trimmed(v, 4);
    let series = |f: &dyn Fn(&simulate::WheelSeries, usize) -> f64| -> Vec<plot::Series> {
        sim.wheels
            .iter()
            .zip(&d.betas)
            .enumerate()
            .map(|(i, (w, b))| {
                (
                    format!("wheel {} (β = {}°)", i + 1, fmt(b.to_degrees())),
                    idx.iter().map(|&k| (sim.time[k], f(w, k))).collect(),
                )
            })
            .collect()
    };
    let t_label = "time t [s]".to_string();
    let panels = [
        Panel {
            title: "Drive rates".into(),
            x_label: t_label.clone(),
            y_label: "drive rate ρ̇ [rad/s]".into(),
            series: series(&|w, k| w.rho_dot[k]),
        },
        Panel {
            title: "Drive angles".into(),
            x_label: t_label.clone(),
            y_label: "drive angle ρ [rad]".into(),
            series: series(&|w, k| w.rho[k]),
        },
        Panel {
            title: "Steering rates".into(),
            x_label: t_label.clone(),
            y_label: "steering rate φ̇ [°/s]".into(),
            series: series(&|w, k| w.phi_dot[k].to_degrees()),
        },
        Panel {
            title: "Steering angles".into(),
            x_label: t_label,
            y_label: "steering angle φ [°]".into(),
            series: series(&|w, k| w.phi[k].to_degrees()),
        },
    ];
    // The steering-rate limit of the sizing: motor max speed / G_steer.
    let steer_limit = steering_rate_limit(&d);
    if let Some((lim, what)) = &steer_limit {
        let peak = sim
            .wheels
            .iter()
            .flat_map(|w| w.phi_dot.iter())
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        if peak > *lim {
            eprintln!(
                "warning: the commanded motion needs a steering rate of {} °/s, above the limit of {} °/s ({what})",
                fmt(peak.to_degrees()),
                fmt(lim.to_degrees())
            );
        }
    }
    let limits = [
        None,
        None,
        steer_limit.as_ref().map(|(l, _)| {
            (
                l.to_degrees(),
                format!("± steering-rate limit ({} °/s)", fmt(l.to_degrees())),
            )
        }),
        None,
    ];
    let twist_text = format!(
        "twist (ẋ, ẏ, θ̇) = ({} m/s, {} m/s, {} rad/s)",
        fmt(vx),
        fmt(vy),
        fmt(wz)
    );
    let svg = plot::panels_with_limits(
        &format!("{}: {twist_text}, T = {} s", d.name, fmt(duration)),
        &panels,
        &limits,
    )
    .context("cannot draw simulation.svg")?;
    write_atomic(&dir.join("simulation.svg"), svg.as_bytes())?;
    let finals = simulate::final_angles(&sim);
    let base = plot::base_picture(
        &format!(
            "{}: wheels at t = 0 and {} s, twist ({}, {}, {})",
            d.name,
            fmt(duration),
            fmt(vx),
            fmt(vy),
            fmt(wz)
        ),
        d.caster.h,
        d.caster.b,
        &d.betas,
        &[
            ("initial (t = 0)".to_string(), spec.initial_phi.clone()),
            (format!("final (t = {} s)", fmt(duration)), finals.clone()),
        ],
    )
    .context("cannot draw base.svg")?;
    write_atomic(&dir.join("base.svg"), base.as_bytes())?;

    #[derive(serde::Serialize)]
    struct WheelFinal {
        wheel: usize,
        beta_deg: f64,
        initial_deg: f64,
        final_deg: f64,
        final_rad: f64,
        final_rho_rad: f64,
    }
    #[derive(serde::Serialize)]
    struct SimulateReport<'a> {
        name: &'a str,
        twist: [f64; 3],
        duration: f64,
        steps: usize,
        wheels: Vec<WheelFinal>,
    }
    let wheels: Vec<WheelFinal> = (0..n)
        .map(|i| WheelFinal {
            wheel: i + 1,
            beta_deg: d.betas[i].to_degrees(),
            initial_deg: initial_deg[i],
            final_deg: finals[i].to_degrees(),
            final_rad: finals[i],
            final_rho_rad: sim.wheels[i].rho.last().copied().unwrap_or(f64::NAN),
        })
        .collect();
    if a.quiet {
        return Ok(());
    }
    if a.json {
        print_stdout(&to_json(&SimulateReport {
            name: &d.name,
            twist: spec.twist,
            duration,
            steps,
            wheels,
        })?)?;
    } else {
        let mut t = format!(
            "{}: {twist_text} for {} s ({steps} RK4 steps)\n",
            d.name,
            fmt(duration)
        );
        t.push_str("wheel  beta [deg]  initial [deg]  final [deg]  rolled rho [rad]\n");
        for w in &wheels {
            // Three decimals, without a sign on a value that rounds to zero.
            let f3 = |v: f64| {
                let s = format!("{v:.3}");
                match s.strip_prefix('-') {
                    Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
                    _ => s,
                }
            };
            t.push_str(&format!(
                "{:>5}  {:>10}  {:>13}  {:>11}  {:>16}\n",
                w.wheel,
                f3(w.beta_deg),
                f3(w.initial_deg),
                f3(w.final_deg),
                f3(w.final_rho_rad)
            ));
        }
        print_stdout(&t)?;
    }
    eprintln!(
        "wrote {}, simulation.svg and base.svg",
        dir.join("simulation.csv").display()
    );
    Ok(())
}

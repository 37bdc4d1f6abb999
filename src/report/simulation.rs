//! A kinematic simulation (`isocaster simulate`, thesis 3.4) for people and
//! machines: `simulation.svg` (drive and steering rates and angles of every
//! wheel over time), `base.svg` (the wheels at the start and the end), and
//! the final angles as text or JSON.

use anyhow::{Context, Result};

use crate::design::Design;
use crate::format::fixed_trimmed;
use crate::plot::{self, Panel};
use crate::simulate::{Simulation, SimulationSpec, WheelSeries};

/// Most points a series of `simulation.svg` draws (the CSV has every
/// sample).
const MAX_PLOT_POINTS: usize = 2000;

/// A number of the figures' titles and labels: at most four decimals.
fn fmt(v: f64) -> String {
    fixed_trimmed(v, 4)
}

/// The twist as the figures' titles write it.
fn twist_text(twist: [f64; 3]) -> String {
    let [vx, vy, wz] = twist;
    format!(
        "twist (ẋ, ẏ, θ̇) = ({} m/s, {} m/s, {} rad/s)",
        fmt(vx),
        fmt(vy),
        fmt(wz)
    )
}

/// `simulation.svg`: four panels (drive rates, drive angles, steering
/// rates, steering angles), one series per wheel, at most
/// [`MAX_PLOT_POINTS`] points each (every sample up to that, else evenly
/// spaced ones and the last). `steer_limit` (rad/s, with where it comes
/// from) draws the steering-rate limit as a `±` band.
///
/// # Errors
/// When the figure cannot be drawn.
pub fn simulation_svg(
    d: &Design,
    spec: &SimulationSpec,
    sim: &Simulation,
    steer_limit: Option<&(f64, String)>,
) -> Result<String> {
    let len = sim.time.len();
    let stride = len.div_ceil(MAX_PLOT_POINTS).max(1);
    let idx: Vec<usize> = (0..len)
        .step_by(stride)
        .chain((len > 0 && (len - 1) % stride != 0).then_some(len - 1))
        .collect();
    let series = |f: &dyn Fn(&WheelSeries, usize) -> f64| -> Vec<plot::Series> {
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
    let panel = |title: &str, y_label: &str, f: &dyn Fn(&WheelSeries, usize) -> f64| Panel {
        title: title.into(),
        x_label: "time t [s]".into(),
        y_label: y_label.into(),
        series: series(f),
    };
    let panels = [
        panel("Drive rates", "drive rate ρ̇ [rad/s]", &|w, k| {
            w.rho_dot[k]
        }),
        panel("Drive angles", "drive angle ρ [rad]", &|w, k| w.rho[k]),
        panel("Steering rates", "steering rate φ̇ [°/s]", &|w, k| {
            w.phi_dot[k].to_degrees()
        }),
        panel("Steering angles", "steering angle φ [°]", &|w, k| {
            w.phi[k].to_degrees()
        }),
    ];
    let limits = [
        None,
        None,
        steer_limit.map(|(l, _)| {
            (
                l.to_degrees(),
                format!("± steering-rate limit ({} °/s)", fmt(l.to_degrees())),
            )
        }),
        None,
    ];
    plot::panels_with_limits(
        &format!(
            "{}: {}, T = {} s",
            d.name,
            twist_text(spec.twist),
            fmt(spec.duration)
        ),
        &panels,
        &limits,
    )
    .context("cannot draw simulation.svg")
}

/// `base.svg` of a simulation: the wheels at `t = 0` and at the end.
///
/// # Errors
/// When the figure cannot be drawn.
pub fn simulation_base_svg(d: &Design, spec: &SimulationSpec, sim: &Simulation) -> Result<String> {
    let [vx, vy, wz] = spec.twist;
    let duration = fmt(spec.duration);
    plot::base_picture(
        &format!(
            "{}: wheels at t = 0 and {duration} s, twist ({}, {}, {})",
            d.name,
            fmt(vx),
            fmt(vy),
            fmt(wz)
        ),
        d.caster.h,
        d.caster.b,
        &d.betas,
        &[
            ("initial (t = 0)".to_string(), spec.initial_phi.clone()),
            (
                format!("final (t = {duration} s)"),
                crate::simulate::final_angles(sim),
            ),
        ],
    )
    .context("cannot draw base.svg")
}

/// One wheel at the end of a simulation.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct WheelFinal {
    /// 1-based.
    pub wheel: usize,
    pub beta_deg: f64,
    pub initial_deg: f64,
    pub final_deg: f64,
    pub final_rad: f64,
    /// The angle the wheel rolled through [rad].
    pub final_rho_rad: f64,
}

/// What `simulate` prints: the run and every wheel's final angles
/// (`--json`, or [`SimulationReport::text`]).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SimulationReport<'a> {
    pub name: &'a str,
    pub twist: [f64; 3],
    pub duration: f64,
    pub steps: usize,
    pub wheels: Vec<WheelFinal>,
}

impl<'a> SimulationReport<'a> {
    /// The report of `sim`, run on `d` from `spec`, whose initial angles
    /// were given as `initial_deg` [deg].
    #[must_use]
    pub fn of(d: &'a Design, spec: &SimulationSpec, initial_deg: &[f64], sim: &Simulation) -> Self {
        let finals = crate::simulate::final_angles(sim);
        let wheels = (0..d.wheel_count())
            .map(|i| WheelFinal {
                wheel: i + 1,
                beta_deg: d.betas[i].to_degrees(),
                initial_deg: initial_deg[i],
                final_deg: finals[i].to_degrees(),
                final_rad: finals[i],
                final_rho_rad: sim.wheels[i].rho.last().copied().unwrap_or(f64::NAN),
            })
            .collect();
        SimulationReport {
            name: &d.name,
            twist: spec.twist,
            duration: spec.duration,
            steps: spec.steps,
            wheels,
        }
    }

    /// A line for the run, then a table of the wheels (three decimals).
    #[must_use]
    pub fn text(&self) -> String {
        let mut t = format!(
            "{}: {} for {} s ({} RK4 steps)\n",
            self.name,
            twist_text(self.twist),
            fmt(self.duration),
            self.steps
        );
        t.push_str("wheel  beta [deg]  initial [deg]  final [deg]  rolled rho [rad]\n");
        // Three decimals, without a sign on a value that rounds to zero.
        let f3 = |v: f64| {
            let s = format!("{v:.3}");
            match s.strip_prefix('-') {
                Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
                _ => s,
            }
        };
        for w in &self.wheels {
            t.push_str(&format!(
                "{:>5}  {:>10}  {:>13}  {:>11}  {:>16}\n",
                w.wheel,
                f3(w.beta_deg),
                f3(w.initial_deg),
                f3(w.final_deg),
                f3(w.final_rho_rad)
            ));
        }
        t
    }
}

//! Kinematic simulation of a base under a constant body twist (SPEC 5,
//! thesis 3.4, Figs. 3.11–3.16).
//!
//! A constant twist `X_dot = (x_dot, y_dot, theta_dot)` of the base centre,
//! expressed in the base frame {B}, is applied from given initial steering
//! angles. Each wheel's actuated rates follow the actuated inverse kinematics
//! (thesis 3.11–3.12):
//!
//! ```text
//! (rho_dot_i, phi_dot_i) = Jbar_i^-1(beta_i, phi_i) X_dot
//! rho_dot_i = ( c_(beta+phi) x_dot - s_(beta+phi) y_dot + h s_phi theta_dot ) / r
//! phi_dot_i = (-s_(beta+phi) x_dot - c_(beta+phi) y_dot + (b + h c_phi) theta_dot ) / b
//! ```
//!
//! and the state `(phi_i, rho_i)` of every wheel is integrated with the
//! classical fourth-order Runge–Kutta method at a fixed step, from
//! `rho_i(0) = 0`. The rates depend on the wheel's own steering angle only
//! (not on `rho` nor on the other wheels), so RK4 on the joint state of all
//! wheels is, operation for operation, RK4 on each wheel separately; the
//! implementation loops over wheels, then steps.
//!
//! Trigonometry: `sin/cos(beta_i)` are computed once per wheel, and each RK4
//! stage calls one `sin_cos(phi)`; `sin/cos(beta + phi)` follow by the
//! addition formulas. (A side effect worth knowing: the rounding of
//! `sin(pi)` to `1.22e-16` is what lifts wheel 3 off its unstable equilibrium
//! under a pure `x_dot`; see SPEC 5.) The rates recorded at each sample are the
//! first RK4 stage of the step that leaves it, so they cost nothing extra.
//!
//! Angles are not wrapped: `phi` is the continuous integral of `phi_dot`.

use serde::Serialize;

use crate::kinematics::actuated_inverse_sc;
use crate::model::CasterParams;

/// Input of [`simulate`]: the applied twist, the initial steering angles and
/// the time grid.
#[derive(Clone, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct SimulationSpec {
    /// Constant body twist of the base centre in frame {B}:
    /// `(x_dot [m/s], y_dot [m/s], theta_dot [rad/s])`.
    pub twist: [f64; 3],
    /// Initial steering angle `phi_i(0)` of every wheel [rad], one per
    /// placement angle, in the same order.
    pub initial_phi: Vec<f64>,
    /// Simulated time `T` [s], finite and `> 0`.
    pub duration: f64,
    /// Number of RK4 steps (`>= 1`); the step is `dt = T / steps` and the
    /// output has `steps + 1` samples at `t_n = n T / steps`.
    pub steps: usize,
}

/// Time series of one wheel, one entry per sample of [`Simulation::time`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WheelSeries {
    /// Rolling rate `rho_dot` [rad/s] (wheel spin; ground speed `r rho_dot`
    /// [m/s]) at each sample's state, by (3.12).
    pub rho_dot: Vec<f64>,
    /// Rolling angle `rho` [rad], integrated from `rho(0) = 0`.
    pub rho: Vec<f64>,
    /// Steering rate `phi_dot` [rad/s] at each sample's state, by (3.12).
    pub phi_dot: Vec<f64>,
    /// Steering angle `phi` [rad] (SPEC 1 convention, unwrapped).
    pub phi: Vec<f64>,
}

/// Output of [`simulate`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Simulation {
    /// Sample times [s], `t_n = n T / steps`, `n = 0 .. steps` (so
    /// `steps + 1` samples, `time[0] = 0`, last exactly `T`).
    pub time: Vec<f64>,
    /// One series per wheel, in the order of the placement angles.
    pub wheels: Vec<WheelSeries>,
}

/// Invalid input to [`simulate`].
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SimulateError {
    /// `initial_phi` does not give one angle per wheel.
    #[error("initial_phi has {got} angles but the base has {expected} wheels")]
    WheelCountMismatch {
        /// Number of wheels (placement angles).
        expected: usize,
        /// Length of `initial_phi`.
        got: usize,
    },
    /// `steps == 0`.
    #[error("steps must be at least 1")]
    ZeroSteps,
    /// The duration is not a finite number `> 0` [s].
    #[error("duration must be a finite number > 0 s (got {0})")]
    InvalidDuration(f64),
    /// A twist component is NaN or infinite.
    #[error("twist component {index} must be finite (got {value})")]
    NonFiniteTwist {
        /// 0 = x_dot, 1 = y_dot, 2 = theta_dot.
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// A placement angle or initial steering angle is NaN or infinite.
    #[error("{what}[{index}] must be finite (got {value})")]
    NonFiniteAngle {
        /// `"betas"` or `"initial_phi"`.
        what: &'static str,
        /// Wheel index.
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// The simulation was stopped (by a signal) before its end.
    #[error("interrupted")]
    Interrupted,
    /// A design parameter is not finite and positive (the actuated inverse
    /// (3.11) needs `r b != 0`).
    #[error("design parameter `{key}` {message}")]
    InvalidParams {
        /// Parameter key (SPEC 1).
        key: &'static str,
        /// What is wrong with it.
        message: String,
    },
}

/// Rates `(rho_dot, phi_dot)` of a wheel with `sin/cos(beta) = (sb, cb)` at
/// steering angle `phi` (thesis 3.12): one `sin_cos` call.
#[inline(always)]
fn rates(p: &CasterParams, sb: f64, cb: f64, twist: &[f64; 3], phi: f64) -> (f64, f64) {
    let (s, c) = phi.sin_cos();
    let sbp = sb * c + cb * s;
    let cbp = cb * c - sb * s;
    let j = actuated_inverse_sc(p, s, c, sbp, cbp);
    let [x, y, w] = *twist;
    (
        j[(0, 0)] * x + j[(0, 1)] * y + j[(0, 2)] * w,
        j[(1, 0)] * x + j[(1, 1)] * y + j[(1, 2)] * w,
    )
}

/// Kinematic simulation of SPEC 5 (thesis 3.4): applies the constant body
/// twist `spec.twist` to the base whose wheels are placed at `betas` [rad]
/// (SPEC 1 convention) and integrates every wheel's `(phi_i, rho_i)` under
/// (3.12) with fixed-step classical RK4, `spec.steps` steps over
/// `spec.duration` seconds, from `phi_i(0) = spec.initial_phi[i]` and
/// `rho_i(0) = 0`.
///
/// The only allocations are the output vectors, reserved up front.
///
/// # Errors
/// [`SimulateError`] when `initial_phi.len() != betas.len()`, `steps == 0`,
/// the duration is not finite and positive, the twist or an angle is not
/// finite, or a design parameter is not finite and positive.
pub fn simulate(
    p: &CasterParams,
    betas: &[f64],
    spec: &SimulationSpec,
) -> Result<Simulation, SimulateError> {
    simulate_until(p, betas, spec, &std::sync::atomic::AtomicBool::new(false))
}

/// [`simulate`] that gives up, with [`SimulateError::Interrupted`], soon
/// after `stop` is set (by a signal handler; polled every 4096 steps).
///
/// # Errors
/// As [`simulate`], and [`SimulateError::Interrupted`].
pub fn simulate_until(
    p: &CasterParams,
    betas: &[f64],
    spec: &SimulationSpec,
    stop: &std::sync::atomic::AtomicBool,
) -> Result<Simulation, SimulateError> {
    if spec.initial_phi.len() != betas.len() {
        return Err(SimulateError::WheelCountMismatch {
            expected: betas.len(),
            got: spec.initial_phi.len(),
        });
    }
    if spec.steps == 0 {
        return Err(SimulateError::ZeroSteps);
    }
    if !(spec.duration.is_finite() && spec.duration > 0.0) {
        return Err(SimulateError::InvalidDuration(spec.duration));
    }
    if let Some((index, &value)) = spec.twist.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(SimulateError::NonFiniteTwist { index, value });
    }
    for (what, list) in [("betas", betas), ("initial_phi", &spec.initial_phi[..])] {
        if let Some((index, &value)) = list.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(SimulateError::NonFiniteAngle { what, index, value });
        }
    }
    p.check()
        .map_err(|(key, message)| SimulateError::InvalidParams { key, message })?;

    let n = spec.steps;
    let dt = spec.duration / n as f64;
    let half = 0.5 * dt;
    let sixth = dt / 6.0;
    let tw = &spec.twist;

    let mut time = Vec::with_capacity(n + 1);
    time.extend((0..=n).map(|k| spec.duration * (k as f64 / n as f64)));

    let mut wheels = Vec::with_capacity(betas.len());
    for (&beta, &phi0) in betas.iter().zip(&spec.initial_phi) {
        let (sb, cb) = beta.sin_cos();
        let mut series = WheelSeries {
            rho_dot: Vec::with_capacity(n + 1),
            rho: Vec::with_capacity(n + 1),
            phi_dot: Vec::with_capacity(n + 1),
            phi: Vec::with_capacity(n + 1),
        };
        let mut phi = phi0;
        let mut rho = 0.0;
        // k1 of the coming step = the rates at the current sample.
        let mut k1 = rates(p, sb, cb, tw, phi);
        for step in 0..n {
            if step % 4096 == 0 && stop.load(std::sync::atomic::Ordering::Relaxed) {
                return Err(SimulateError::Interrupted);
            }
            series.phi.push(phi);
            series.rho.push(rho);
            series.rho_dot.push(k1.0);
            series.phi_dot.push(k1.1);
            let k2 = rates(p, sb, cb, tw, phi + half * k1.1);
            let k3 = rates(p, sb, cb, tw, phi + half * k2.1);
            let k4 = rates(p, sb, cb, tw, phi + dt * k3.1);
            phi += sixth * (k1.1 + 2.0 * (k2.1 + k3.1) + k4.1);
            rho += sixth * (k1.0 + 2.0 * (k2.0 + k3.0) + k4.0);
            k1 = rates(p, sb, cb, tw, phi);
        }
        series.phi.push(phi);
        series.rho.push(rho);
        series.rho_dot.push(k1.0);
        series.phi_dot.push(k1.1);
        wheels.push(series);
    }
    Ok(Simulation { time, wheels })
}

/// Bound on the RK4 step for a twist: `dt * L <= STABLE_STEP`, where
/// `L = (|(x_dot, y_dot)| + h |theta_dot|) / b` bounds `|d phi_dot / d phi|`
/// (3.12), the stiffness of the steering dynamics. RK4 is stable for
/// `|dt lambda|` up to about 2.8; the bound keeps a margin below it.
pub const STABLE_STEP: f64 = 1.0;

/// The fewest steps over `duration` for which the fixed RK4 step stays
/// within [`STABLE_STEP`] (at least 1). Far past it (e.g. `v dt / b = 25`)
/// RK4 is unstable and the angles it gives are meaningless (wheel 2 ended
/// at -1422 deg instead of -90 deg).
#[must_use]
pub fn min_stable_steps(p: &CasterParams, twist: &[f64; 3], duration: f64) -> f64 {
    let l = (twist[0].hypot(twist[1]) + p.h * twist[2].abs()) / p.b;
    (duration * l / STABLE_STEP).ceil().max(1.0)
}

/// The largest steering rate the sizing's steering motor allows [rad/s]:
/// its maximum speed (a catalogue motor's free speed) over `G_steer`, with
/// where it comes from; `None` without sizing or steering motor rating.
#[must_use]
pub fn steering_rate_limit(d: &crate::design::Design) -> Option<(f64, String)> {
    let m = crate::evaluate::assess_once(d).sizing?.steer;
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
                crate::format::fixed_trimmed(rpm, 1),
                crate::format::fixed_trimmed(m.gear_ratio, 3)
            ),
        )
    })
}

/// The largest steering rate `|phi_dot|` of any wheel at any sample
/// [rad/s] (0 without samples).
#[must_use]
pub fn peak_steering_rate(sim: &Simulation) -> f64 {
    sim.wheels
        .iter()
        .flat_map(|w| w.phi_dot.iter())
        .fold(0.0_f64, |m, v| m.max(v.abs()))
}

/// Steering angles `phi_i(T)` [rad] at the last sample, one per wheel
/// (unwrapped, as integrated).
#[must_use]
pub fn final_angles(sim: &Simulation) -> Vec<f64> {
    sim.wheels
        .iter()
        .map(|w| w.phi.last().copied().unwrap_or(f64::NAN))
        .collect()
}

/// Settling time [s] of wheel `wheel`'s steering angle: the earliest sample
/// time from which `|phi(t) - target| <= tol` [rad] holds at every later
/// sample. `None` when the last sample is outside the band or the wheel
/// index is out of range.
#[must_use]
pub fn settle_time(sim: &Simulation, wheel: usize, target: f64, tol: f64) -> Option<f64> {
    let phi = &sim.wheels.get(wheel)?.phi;
    let outside = phi.iter().rposition(|&x| {
        let e = (x - target).abs();
        e.is_nan() || e > tol
    });
    match outside {
        None => sim.time.first().copied(),
        Some(i) if i + 1 < phi.len() => sim.time.get(i + 1).copied(),
        Some(_) => None,
    }
}

/// The simulation as CSV: `time [s]`, then per wheel `i` (1-based)
/// `rho_dot_i [rad/s]`, `rho_i [rad]`, `phi_dot_i [rad/s]`, `phi_i [rad]`;
/// one row per sample. Numbers to 10 significant digits
/// ([`crate::format::csv_cell`], scientific for tiny magnitudes
/// such as `6.1e-17`).
///
/// # Errors
/// When the CSV writer fails (it writes into memory).
pub fn csv(sim: &Simulation) -> anyhow::Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["time".to_string()];
    for i in 1..=sim.wheels.len() {
        for c in ["rho_dot", "rho", "phi_dot", "phi"] {
            header.push(format!("{c}_{i}"));
        }
    }
    w.write_record(&header)?;
    let mut row = Vec::with_capacity(header.len());
    for (k, t) in sim.time.iter().enumerate() {
        row.clear();
        row.push(crate::format::csv_cell(*t));
        for s in &sim.wheels {
            for v in [s.rho_dot[k], s.rho[k], s.phi_dot[k], s.phi[k]] {
                row.push(crate::format::csv_cell(v));
            }
        }
        w.write_record(&row)?;
    }
    Ok(crate::io::finish_csv(w)?)
}

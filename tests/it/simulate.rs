//! Tests of the SPEC 5 kinematic simulation (thesis 3.4, Figs. 3.11–3.16).
//!
//! Wheels are numbered 1..4 as in the thesis, i.e. index 0..3 here, placed at
//! `beta = 0, pi/2, pi, 3pi/2` (`model::polar_angles(4)`).

use std::f64::consts::{FRAC_PI_2, PI};

use isocaster::kinematics;
use isocaster::model::{self, CasterParams};
use isocaster::simulate::{
    SimulateError, Simulation, SimulationSpec, final_angles, settle_time, simulate,
};

use crate::golden::spec5;

const V: f64 = 0.5; // m/s
const OMEGA: f64 = 1.0; // rad/s

fn thesis() -> CasterParams {
    CasterParams::thesis()
}

fn four() -> Vec<f64> {
    model::polar_angles(4)
}

fn run(twist: [f64; 3], phi0: Vec<f64>, duration: f64, steps: usize) -> Simulation {
    let spec = SimulationSpec {
        twist,
        initial_phi: phi0,
        duration,
        steps,
    };
    simulate(&thesis(), &four(), &spec).expect("valid simulation")
}

/// The final angles `fin` of wheels 1..4 within [`spec5::TOL`] of `want`.
#[track_caller]
fn assert_final(fin: &[f64], want: [f64; 4]) {
    assert_eq!(fin.len(), 4);
    for (i, (f, w)) in fin.iter().zip(want).enumerate() {
        assert!((f - w).abs() < spec5::TOL, "wheel {}: {f} vs {w}", i + 1);
    }
}

/// Gudermannian `gd(x) = atan(sinh x)`.
fn gd(x: f64) -> f64 {
    x.sinh().atan()
}

#[test]
fn output_shape_and_time_grid() {
    let sim = run([V, 0.0, 0.0], vec![0.0; 4], 0.3, 7);
    assert_eq!(sim.time.len(), 8);
    assert_eq!(sim.time[0], 0.0);
    assert_eq!(*sim.time.last().unwrap(), 0.3);
    for w in 1..8 {
        assert!((sim.time[w] - sim.time[w - 1] - 0.3 / 7.0).abs() < 1e-15);
    }
    assert_eq!(sim.wheels.len(), 4);
    for w in &sim.wheels {
        assert_eq!(w.phi.len(), 8);
        assert_eq!(w.rho.len(), 8);
        assert_eq!(w.phi_dot.len(), 8);
        assert_eq!(w.rho_dot.len(), 8);
        assert_eq!(w.phi[0], 0.0);
        assert_eq!(w.rho[0], 0.0);
    }
    assert_eq!(final_angles(&sim).len(), 4);
    // Serializable (the CLI writes it as JSON).
    let json = serde_json::to_string(&sim).unwrap();
    assert!(json.contains("\"rho_dot\""));
}

/// SPEC 5 / thesis Fig. 3.11–3.12: pure `x_dot = v > 0` from all `phi = 0`.
#[test]
fn pure_x_velocity_matches_spec5() {
    let p = thesis();
    let t_end = 15.0 * p.b / V;
    let sim = run([V, 0.0, 0.0], vec![0.0; 4], t_end, 3000);
    let fin = final_angles(&sim);
    eprintln!("x_dot: final phi at t = 15 b/v = {t_end} s: {fin:?}");

    // Wheels 1 and 3 stay at 0, wheels 2 and 4 reach -pi/2 and +pi/2.
    assert_final(&fin, spec5::X_FINAL);
    // Wheel 1 is exactly at rest (stable equilibrium, exact arithmetic).
    assert!(sim.wheels[0].phi.iter().all(|&x| x == 0.0));
    eprintln!(
        "x_dot: errors |phi2 + pi/2| = {:.3e}, |phi4 - pi/2| = {:.3e}, |phi3| = {:.3e}",
        (fin[1] + FRAC_PI_2).abs(),
        (fin[3] - FRAC_PI_2).abs(),
        fin[2].abs()
    );

    // Thesis: the steering rate of wheel 2 is negative, of wheel 4 positive.
    let n = sim.time.len();
    for k in 0..n - 1 {
        assert!(sim.wheels[1].phi_dot[k] < 0.0);
        assert!(sim.wheels[3].phi_dot[k] > 0.0);
    }
    assert!((sim.wheels[1].phi_dot[0] + V / p.b).abs() < 1e-12);
    assert!((sim.wheels[3].phi_dot[0] - V / p.b).abs() < 1e-12);

    // Driving rates: wheel 3 drives backwards ("negative velocity") at -v/r,
    // the others forwards (up to the rounding of cos(pi/2) at t = 0).
    for k in 0..n {
        assert!((sim.wheels[2].rho_dot[k] + V / p.r).abs() < 1e-9);
        assert!((sim.wheels[0].rho_dot[k] - V / p.r).abs() < 1e-12);
        assert!(sim.wheels[1].rho_dot[k] > -1e-12);
        assert!(sim.wheels[3].rho_dot[k] > -1e-12);
    }
    for w in [1, 3] {
        assert!((sim.wheels[w].rho_dot[n - 1] - V / p.r).abs() < 1e-9);
    }

    // Closed form: wheels 2/4 follow phi = -/+ gd(v t / b) and
    // rho = (b / r) ln cosh(v t / b).
    for k in (0..n).step_by(100) {
        let tau = V * sim.time[k] / p.b;
        assert!((sim.wheels[1].phi[k] + gd(tau)).abs() < 1e-10);
        assert!((sim.wheels[3].phi[k] - gd(tau)).abs() < 1e-10);
        let rho = p.b / p.r * tau.cosh().ln();
        assert!((sim.wheels[1].rho[k] - rho).abs() < 1e-9);
        assert!((sim.wheels[3].rho[k] - rho).abs() < 1e-9);
    }

    // Settling into the 1e-3 band: gd(tau) = pi/2 - 2 atan(e^-tau), so tau = ln(2000) ~ 7.6.
    let ts = settle_time(&sim, 1, -FRAC_PI_2, 1e-3).unwrap();
    let tau_s = ts * V / p.b;
    eprintln!("x_dot: wheel 2 enters the 1e-3 band at t = {ts:.4} s = {tau_s:.3} b/v");
    assert!((tau_s - (2.0f64 / 1e-3).ln()).abs() < 0.02);
    assert_eq!(settle_time(&sim, 3, FRAC_PI_2, 1e-3), Some(ts));
}

/// Pure `theta_dot > 0`: every wheel goes to `arccos(-b/h)` (thesis Fig. 3.15
/// reads "pi/2"; with b = 0.02, h = 0.325 the true rest angle is 1.6324 rad).
#[test]
fn pure_rotation_goes_to_arccos_minus_b_over_h() {
    let p = thesis();
    let target = spec5::rotation_rest(p.b, p.h);
    // Linearised about the rest angle, phi_dot = -(omega sqrt(h^2 - b^2) / b) (phi - phi*):
    // time constant b / (omega sqrt(h^2 - b^2)) ~ b / (h omega) = 0.0615 s.
    let tc = p.b / (OMEGA * (p.h * p.h - p.b * p.b).sqrt());
    let t_end = 15.0 * p.b / (p.h * OMEGA);
    let sim = run([0.0, 0.0, OMEGA], vec![0.0; 4], t_end, 3000);
    let fin = final_angles(&sim);
    eprintln!(
        "theta_dot: target arccos(-b/h) = {target:.6} (pi/2 = {FRAC_PI_2:.6}); time constant {tc:.5} s; final at {t_end:.4} s: {fin:?}"
    );
    for (i, &f) in fin.iter().enumerate() {
        assert!((f - target).abs() < spec5::TOL, "wheel {}: {f}", i + 1);
        // All wheels move identically (the rates do not depend on beta).
        assert!((f - fin[0]).abs() < 1e-12);
        // Same driving rate for all, h sin(phi*) omega / r.
        let rd = sim.wheels[i].rho_dot.last().unwrap();
        assert!((rd - p.h * target.sin() * OMEGA / p.r).abs() < 1e-6);
        // Steering rate positive (counter-clockwise) throughout the approach.
        assert!(
            sim.wheels[i].phi_dot[..sim.time.len() - 1]
                .iter()
                .all(|&x| x > 0.0)
        );
    }
    eprintln!("theta_dot: error {:.3e}", (fin[0] - target).abs());
    // The rest angle is not pi/2: the difference is ~ b/h, well above the tolerance.
    assert!((fin[0] - FRAC_PI_2).abs() > 0.05);
    // The approach is exponential with the time constant above: the error
    // after the transient decays by e per tc.
    let ts = settle_time(&sim, 0, target, 1e-3).unwrap();
    eprintln!(
        "theta_dot: enters the 1e-3 band at t = {ts:.4} s = {:.2} b/(h omega)",
        ts * p.h * OMEGA / p.b
    );
    let err = |t: f64| {
        let k = sim.time.iter().position(|&x| x >= t).unwrap();
        (sim.wheels[0].phi[k] - target).abs()
    };
    let rate = (err(6.0 * tc) / err(8.0 * tc)).ln() / 2.0;
    eprintln!("theta_dot: measured decay rate {rate:.4} per time constant");
    assert!((rate - 1.0).abs() < 0.01);
}

/// Wheel 3 under pure `x_dot`: `phi_dot = v sin(phi) / b` (exactly, for
/// beta = pi): phi = 0 is unstable, phi = +-pi stable.
#[test]
fn wheel3_unstable_equilibrium() {
    let p = thesis();
    let tb = p.b / V; // the time unit b / v

    // A small perturbation grows like exp(v t / b); the exact solution is
    // tan(phi/2) = tan(phi0/2) exp(v t / b).
    for &d in &[1e-6, -1e-6] {
        let sim = run([V, 0.0, 0.0], vec![0.0, 0.0, d, 0.0], 5.0 * tb, 2000);
        let w = &sim.wheels[2];
        let n = sim.time.len();
        for k in (0..n).step_by(50) {
            let tau = sim.time[k] / tb;
            let exact = 2.0 * ((d / 2.0).tan() * tau.exp()).atan();
            assert!(
                (w.phi[k] - exact).abs() < 1e-6 * exact.abs(),
                "k {k}: {} vs {exact}",
                w.phi[k]
            );
        }
        let rate = (w.phi[n - 1] / w.phi[n / 5]).ln() / (sim.time[n - 1] - sim.time[n / 5]) * tb;
        eprintln!(
            "wheel 3, phi0 = {d:e}: phi(5 b/v) = {:e} (x{:.3}), growth rate {rate:.6} v/b",
            w.phi[n - 1],
            w.phi[n - 1] / d
        );
        assert!((rate - 1.0).abs() < 1e-3);
        assert!((w.phi[n - 1] / d - 5f64.exp()).abs() < 1e-3 * 5f64.exp());
    }

    // Over a long run it swings round: a +1e-6 kick goes to +pi, -1e-6 to -pi.
    for &d in &[1e-6, -1e-6] {
        let sim = run([V, 0.0, 0.0], vec![0.0, 0.0, d, 0.0], 30.0 * tb, 6000);
        let f = final_angles(&sim)[2];
        eprintln!("wheel 3, phi0 = {d:e}: phi(30 b/v) = {f:.9}");
        assert!((f - d.signum() * PI).abs() < 1e-3);
    }

    // From exactly 0 (SPEC 5): the only perturbation is the rounding of
    // sin(beta_3) = sin(pi_f64) = eps = 1.22e-16; it grows like exp(v t / b)
    // and wheel 3 swings round to -pi (the sign of -eps), crossing -pi/2 at
    // v t / b = ln(2 / eps) ~ 37.3.
    let eps = PI.sin();
    let sim = run([V, 0.0, 0.0], vec![0.0; 4], 60.0 * tb, 12000);
    let w = &sim.wheels[2];
    let k15 = sim.time.iter().position(|&t| t >= 15.0 * tb).unwrap();
    let kx = w.phi.iter().position(|&x| x < -FRAC_PI_2).unwrap();
    let tau_x = sim.time[kx] / tb;
    let f = final_angles(&sim);
    eprintln!(
        "wheel 3 from 0: phi(15 b/v) = {:e}, crosses -pi/2 at {tau_x:.3} b/v (predicted ln(2/eps) = {:.3}), phi(60 b/v) = {:.9}; others {:?}",
        w.phi[k15],
        (2.0 / eps).ln(),
        f[2],
        f
    );
    assert!(w.phi[k15].abs() < 1e-8);
    assert!((tau_x - (2.0 / eps).ln()).abs() < 0.05);
    assert!((f[2] + PI).abs() < 1e-3);
    // Once round, it rolls forwards.
    assert!((w.rho_dot.last().unwrap() - V / p.r).abs() < 1e-6);
    // The other wheels stay where they settled.
    assert_eq!(f[0], 0.0);
    assert!((f[1] + FRAC_PI_2).abs() < 1e-9);
    assert!((f[3] - FRAC_PI_2).abs() < 1e-9);
}

/// Thesis Fig. 3.13–3.14: pure `y_dot = v > 0` from all `phi = 0`. The roles
/// rotate by one wheel: wheel 2 drives backwards and stays (unstable), wheel 4
/// stays (stable), wheel 1 turns to -pi/2 (negative steering rate) and wheel 3
/// to +pi/2 (positive).
#[test]
fn pure_y_velocity_matches_thesis_fig_3_13() {
    let p = thesis();
    let t_end = 15.0 * p.b / V;
    let sim = run([0.0, V, 0.0], vec![0.0; 4], t_end, 3000);
    let fin = final_angles(&sim);
    eprintln!("y_dot: final phi at 15 b/v: {fin:?}");
    assert_final(&fin, spec5::Y_FINAL);
    let n = sim.time.len();
    for k in 0..n - 1 {
        assert!(sim.wheels[0].phi_dot[k] < 0.0);
        assert!(sim.wheels[2].phi_dot[k] > 0.0);
    }
    for k in 0..n {
        assert!(
            (sim.wheels[1].rho_dot[k] + V / p.r).abs() < 1e-9,
            "wheel 2 drives backwards"
        );
        for w in [0, 2, 3] {
            assert!(sim.wheels[w].rho_dot[k] > -1e-12);
        }
    }
    assert!(sim.wheels[3].phi.iter().all(|&x| x.abs() < 1e-15));
}

fn max_state_error(a: &Simulation, b: &Simulation) -> f64 {
    let mut e: f64 = 0.0;
    for (wa, wb) in a.wheels.iter().zip(&b.wheels) {
        e = e.max((wa.phi.last().unwrap() - wb.phi.last().unwrap()).abs());
        e = e.max((wa.rho.last().unwrap() - wb.rho.last().unwrap()).abs());
    }
    e
}

/// Classical RK4 is fourth order: halving the step divides the error by ~16.
#[test]
fn rk4_fourth_order_convergence() {
    let p = thesis();
    let tb = p.b / V;
    let betas = four();
    let phi0 = vec![0.3, -1.0, 2.0, 0.7];
    let twist = [V, -0.3, 0.8];
    let t_end = 4.0 * tb;
    let mk = |steps| {
        let spec = SimulationSpec {
            twist,
            initial_phi: phi0.clone(),
            duration: t_end,
            steps,
        };
        simulate(&p, &betas, &spec).unwrap()
    };
    let reference = mk(1 << 15);
    let steps = [16usize, 32, 64, 128, 256];
    let errs: Vec<f64> = steps
        .iter()
        .map(|&s| max_state_error(&mk(s), &reference))
        .collect();
    let ratios: Vec<f64> = errs.windows(2).map(|w| w[0] / w[1]).collect();
    let es: Vec<String> = errs.iter().map(|e| format!("{e:.3e}")).collect();
    eprintln!("RK4 (mixed twist): steps {steps:?} errors {es:?} ratios {ratios:.2?}");
    for &r in &ratios[1..] {
        assert!((13.0..19.0).contains(&r), "ratio {r}");
    }

    // Against the closed form (x_dot, wheel 2: phi = -gd(v t / b)).
    let exact = -gd(t_end / tb);
    let mut e_prev = f64::NAN;
    let mut closed = Vec::new();
    for &s in &[16usize, 32, 64, 128] {
        let sim = run([V, 0.0, 0.0], vec![0.0; 4], t_end, s);
        let e = (sim.wheels[1].phi.last().unwrap() - exact).abs();
        if e_prev.is_finite() {
            closed.push(e_prev / e);
        }
        e_prev = e;
    }
    eprintln!("RK4 (closed form, wheel 2): ratios {closed:.2?}");
    for &r in &closed[1..] {
        assert!((13.0..19.0).contains(&r), "ratio {r}");
    }
}

/// At every sample the recorded rates are (3.12) at the recorded state; rho
/// is the integral of rho_dot; the left pseudo-inverse (3.15) of the stacked
/// rates returns the applied twist.
#[test]
fn consistency_with_kinematics() {
    let p = CasterParams {
        b: 0.035,
        r: 0.05,
        h: 0.28,
        ..CasterParams::thesis()
    };
    let betas = vec![0.0, 1.9, 3.3, 4.4, 5.5];
    let twist = [0.4, -0.25, 0.9];
    let tb = p.b / 0.5;
    for &steps in &[2000usize, 4000] {
        let spec = SimulationSpec {
            twist,
            initial_phi: vec![0.1, -2.0, 1.0, 3.0, -0.5],
            duration: 10.0 * tb,
            steps,
        };
        let sim = simulate(&p, &betas, &spec).unwrap();
        let n = sim.time.len();
        let mut worst_rate: f64 = 0.0;
        let mut worst_twist: f64 = 0.0;
        let mut worst_trap: f64 = 0.0;
        for k in 0..n {
            let phis: Vec<f64> = sim.wheels.iter().map(|w| w.phi[k]).collect();
            let mut stacked = nalgebra::DVector::zeros(2 * betas.len());
            for (i, (w, &beta)) in sim.wheels.iter().zip(&betas).enumerate() {
                let q = kinematics::joint_rates(&p, beta, w.phi[k], &twist);
                let scale = 1.0 + q[0].abs().max(q[1].abs());
                worst_rate = worst_rate.max((w.rho_dot[k] - q[0]).abs() / scale);
                worst_rate = worst_rate.max((w.phi_dot[k] - q[1]).abs() / scale);
                stacked[2 * i] = w.rho_dot[k];
                stacked[2 * i + 1] = w.phi_dot[k];
            }
            let lpi = kinematics::left_pseudo_inverse(&p, &betas, &phis).unwrap();
            let x = lpi * stacked;
            for j in 0..3 {
                worst_twist = worst_twist.max((x[j] - twist[j]).abs());
            }
        }
        // Trapezoid integral of the sampled rates vs the integrated state.
        for w in &sim.wheels {
            let mut acc = 0.0;
            for k in 1..n {
                let dt = sim.time[k] - sim.time[k - 1];
                acc += 0.5 * dt * (w.rho_dot[k] + w.rho_dot[k - 1]);
                worst_trap = worst_trap.max((acc - w.rho[k]).abs());
            }
            // The same for phi.
            let mut acc = w.phi[0];
            for k in 1..n {
                let dt = sim.time[k] - sim.time[k - 1];
                acc += 0.5 * dt * (w.phi_dot[k] + w.phi_dot[k - 1]);
                worst_trap = worst_trap.max((acc - w.phi[k]).abs());
            }
        }
        eprintln!(
            "consistency, {steps} steps: rates vs (3.12) {worst_rate:.2e} (relative), LPI twist error {worst_twist:.2e}, trapezoid vs state {worst_trap:.2e} rad"
        );
        assert!(worst_rate < 1e-13);
        assert!(worst_twist < 1e-9);
        // Trapezoid error is O(dt^2): a few 1e-6 rad at 2000 steps.
        assert!(worst_trap < 2e-5 * (2000.0 / steps as f64).powi(2));
    }
}

#[test]
fn errors() {
    let p = thesis();
    let b = four();
    let ok = SimulationSpec {
        twist: [V, 0.0, 0.0],
        initial_phi: vec![0.0; 4],
        duration: 1.0,
        steps: 10,
    };
    assert!(simulate(&p, &b, &ok).is_ok());

    let e = simulate(
        &p,
        &b,
        &SimulationSpec {
            initial_phi: vec![0.0; 3],
            ..ok.clone()
        },
    )
    .unwrap_err();
    assert_eq!(
        e,
        SimulateError::WheelCountMismatch {
            expected: 4,
            got: 3
        }
    );
    assert!(e.to_string().contains("initial_phi"));

    let e = simulate(
        &p,
        &b,
        &SimulationSpec {
            steps: 0,
            ..ok.clone()
        },
    )
    .unwrap_err();
    assert_eq!(e, SimulateError::ZeroSteps);

    for d in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = simulate(
            &p,
            &b,
            &SimulationSpec {
                duration: d,
                ..ok.clone()
            },
        )
        .unwrap_err();
        assert!(matches!(e, SimulateError::InvalidDuration(_)), "{d}: {e:?}");
        assert!(e.to_string().contains("duration"));
    }

    let e = simulate(
        &p,
        &b,
        &SimulationSpec {
            twist: [0.0, f64::NAN, 0.0],
            ..ok.clone()
        },
    )
    .unwrap_err();
    assert!(matches!(e, SimulateError::NonFiniteTwist { index: 1, .. }));

    let e = simulate(
        &p,
        &b,
        &SimulationSpec {
            initial_phi: vec![0.0, 0.0, f64::INFINITY, 0.0],
            ..ok.clone()
        },
    )
    .unwrap_err();
    assert!(matches!(
        e,
        SimulateError::NonFiniteAngle {
            what: "initial_phi",
            index: 2,
            ..
        }
    ));

    let bad = CasterParams { b: 0.0, ..p };
    let e = simulate(&bad, &b, &ok).unwrap_err();
    assert!(matches!(e, SimulateError::InvalidParams { key: "b", .. }));
}

//! The physical model (SPEC 7) against references that do not share its
//! closed form: kinetic energy summed body by body from finite differences
//! of each body's pose, the thesis's `sum Lambda_i` (reduction fact),
//! Holmberg's XR4000 numbers, and the fast objective against the textbook
//! `Lambda_aug`.

use crate::common;
use crate::golden::kappa;

use isocaster::dynamics::{self, LinkInertias};
use isocaster::kinematics;
use isocaster::model::{CasterParams, polar_angles};
use isocaster::objective::{
    self, InertiaModel, Metric, ObjectiveConfig, Steering, Workspace, kappa_reference_model,
};
use isocaster::opspace;
use isocaster::physical::{self, Bodies, CasterLinks, Equivalent, MotorRotors, Rotor};
use isocaster::sizing;
use isocaster::spec::{ChassisSpec, ForkSpec, PhysicalSpec, RotorSpec, WheelSpec};
use nalgebra::{Matrix3, Vector3};

/// A small deterministic generator (xorshift64*), uniform in `[lo, hi)`.
pub(crate) struct Rng(pub(crate) u64);

impl Rng {
    pub(crate) fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        let u = (self.0 >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}

pub(crate) fn random_caster(rng: &mut Rng) -> CasterParams {
    CasterParams {
        b: rng.uniform(0.012, 0.09),
        r: rng.uniform(0.02, 0.09),
        h: rng.uniform(0.18, 0.42),
        t: rng.uniform(0.02, 0.04),
        w: 0.1,
        m1: rng.uniform(0.3, 2.6),
        m2: rng.uniform(0.7, 4.6),
        m3: 0.0,
    }
}

/// A random physical model: off-centre chassis, fork centre of mass off the
/// steering axis, explicit inertias, three rotors with mixed coefficients.
pub(crate) fn random_physical(rng: &mut Rng) -> (PhysicalSpec, Bodies) {
    let spec = PhysicalSpec {
        chassis: ChassisSpec {
            mass: rng.uniform(20.0, 90.0),
            yaw_inertia: rng.uniform(0.7, 6.0),
            com: [rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05)],
            com_height: Some(rng.uniform(0.2, 0.6)),
        },
        fork: ForkSpec {
            com_offset: Some(rng.uniform(-0.01, 0.05)),
            yaw_inertia: Some(rng.uniform(1e-3, 6e-3)),
        },
        wheel: WheelSpec {
            spin_inertia: Some(rng.uniform(2e-4, 3e-3)),
            yaw_inertia: Some(rng.uniform(1e-4, 2e-3)),
        },
        rotors: (0..3)
            .map(|_| RotorSpec {
                name: None,
                inertia: rng.uniform(1e-5, 5e-4),
                steer: rng.uniform(-5.0, 5.0),
                wheel: rng.uniform(-6.0, 6.0),
                chassis: rng.uniform(-1.3, 1.3),
            })
            .collect(),
    };
    let ph = spec.validate().expect("valid");
    (spec, ph)
}

/// `spec` with every mass times `mass` and every length times `length`
/// (every inertia times `mass length^2`; the rotors' gear coefficients have
/// no unit).
pub(crate) fn scaled_physical(spec: &PhysicalSpec, mass: f64, length: f64) -> PhysicalSpec {
    let mut spec = spec.clone();
    let j = mass * length * length;
    spec.chassis.mass *= mass;
    spec.chassis.yaw_inertia *= j;
    spec.chassis.com = spec.chassis.com.map(|c| c * length);
    spec.chassis.com_height = spec.chassis.com_height.map(|z| z * length);
    spec.fork.com_offset = spec.fork.com_offset.map(|e| e * length);
    for v in [
        &mut spec.fork.yaw_inertia,
        &mut spec.wheel.spin_inertia,
        &mut spec.wheel.yaw_inertia,
    ] {
        *v = v.map(|v| v * j);
    }
    for r in &mut spec.rotors {
        r.inertia *= j;
    }
    spec
}

pub(crate) fn random_motors(rng: &mut Rng) -> MotorRotors {
    MotorRotors {
        drive_inertia: rng.uniform(1e-5, 9e-5),
        drive_ratio: rng.uniform(3.0, 20.0),
        coupling: rng.uniform(-4.0, 4.0),
        steer_inertia: rng.uniform(1e-5, 9e-5),
        steer_ratio: rng.uniform(5.0, 60.0),
        drive_chassis: f64::from(rng.uniform(0.0, 1.0) < 0.5),
        steer_chassis: f64::from(rng.uniform(0.0, 1.0) < 0.5),
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

fn max_rel(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    (a - b).abs().max() / b.abs().max()
}

/// Rotation by `t` as a 2x2 acting on `(x, y)`.
fn rot(t: f64, v: [f64; 2]) -> [f64; 2] {
    let (s, c) = t.sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}

/// The whole machine's configuration: base pose in the world and, per
/// caster, the steering angle `phi` and the wheel angle `rho`.
#[derive(Clone)]
struct Config {
    x: f64,
    y: f64,
    theta: f64,
    phi: Vec<f64>,
    rho: Vec<f64>,
}

/// Poses of every body in the world, from the geometry alone: the steering
/// axis `p_i` fixed in the chassis, the contact point (the axle, in plan)
/// `b` from it in the direction `-(cos(beta+phi), -sin(beta+phi))` of {B},
/// the fork's centre of mass `e` from the axle towards the steering axis.
/// Returns (chassis com, chassis heading, per caster: fork com, axle, fork
/// heading, wheel spin angle, rotor angles).
struct Poses {
    chassis: [f64; 2],
    theta: f64,
    fork: Vec<[f64; 2]>,
    axle: Vec<[f64; 2]>,
    heading: Vec<f64>,
    spin: Vec<f64>,
    rotor: Vec<Vec<f64>>,
}

fn poses(
    p: &CasterParams,
    betas: &[f64],
    e: f64,
    com: [f64; 2],
    rotors: &[Rotor],
    q: &Config,
) -> Poses {
    let world = |v: [f64; 2]| {
        let w = rot(q.theta, v);
        [q.x + w[0], q.y + w[1]]
    };
    let mut out = Poses {
        chassis: world(com),
        theta: q.theta,
        fork: vec![],
        axle: vec![],
        heading: vec![],
        spin: vec![],
        rotor: vec![],
    };
    for (i, &beta) in betas.iter().enumerate() {
        let phi = q.phi[i];
        let axis = isocaster::model::steering_axis_position(p.h, beta);
        let u = [(beta + phi).cos(), -(beta + phi).sin()]; // contact -> axis
        let axle = [axis[0] - p.b * u[0], axis[1] - p.b * u[1]];
        let fork = [axle[0] + e * u[0], axle[1] + e * u[1]];
        out.axle.push(world(axle));
        out.fork.push(world(fork));
        out.heading
            .push(q.theta + std::f64::consts::PI - (beta + phi));
        out.spin.push(q.rho[i]);
        out.rotor.push(
            rotors
                .iter()
                .map(|r| r.steer * phi + r.wheel * q.rho[i] + r.chassis * q.theta)
                .collect(),
        );
    }
    out
}

/// Kinetic energy of the base moving with body twist `xd` at steering
/// angles `phis`, summed body by body; every velocity and rate from central
/// differences of [`poses`] along the motion (joint rates from 3.10).
#[allow(clippy::too_many_arguments)]
#[allow(clippy::needless_range_loop)] // wheel i indexes six parallel arrays
fn energy_by_bodies(
    p: &CasterParams,
    betas: &[f64],
    phis: &[f64],
    ph: &Bodies,
    motors: &MotorRotors,
    xd: [f64; 3],
    theta0: f64,
) -> f64 {
    let ci = ph.caster(p);
    let mut rotors: Vec<Rotor> = ph.rotors().to_vec();
    rotors.push(motors.drive());
    rotors.push(motors.steer());
    let q0 = Config {
        x: 0.37,
        y: -0.21,
        theta: theta0,
        phi: phis.to_vec(),
        rho: vec![0.4; betas.len()],
    };
    // Configuration rates: world velocity of the base origin, joint rates.
    let v = rot(theta0, [xd[0], xd[1]]);
    let mut phid = vec![];
    let mut rhod = vec![];
    for (&beta, &phi) in betas.iter().zip(phis) {
        let j = kinematics::jacobian_b_inverse(p, beta, phi) * Vector3::new(xd[0], xd[1], xd[2]);
        rhod.push(j[1]);
        phid.push(j[2]);
    }
    let eps = 1e-6;
    let at = |t: f64| Config {
        x: q0.x + t * v[0],
        y: q0.y + t * v[1],
        theta: q0.theta + t * xd[2],
        phi: q0.phi.iter().zip(&phid).map(|(a, b)| a + t * b).collect(),
        rho: q0.rho.iter().zip(&rhod).map(|(a, b)| a + t * b).collect(),
    };
    let (pp, pm) = (
        poses(p, betas, ci.e, ph.com, &rotors, &at(eps)),
        poses(p, betas, ci.e, ph.com, &rotors, &at(-eps)),
    );
    let d2 = |a: [f64; 2], b: [f64; 2]| {
        let vx = (a[0] - b[0]) / (2.0 * eps);
        let vy = (a[1] - b[1]) / (2.0 * eps);
        vx * vx + vy * vy
    };
    let d1 = |a: f64, b: f64| {
        let w = (a - b) / (2.0 * eps);
        w * w
    };
    let mut t =
        0.5 * ph.mass * d2(pp.chassis, pm.chassis) + 0.5 * ph.yaw_inertia * d1(pp.theta, pm.theta);
    #[allow(clippy::needless_range_loop)] // i indexes the poses' several per-caster arrays
    for i in 0..betas.len() {
        t += 0.5 * p.m2 * d2(pp.fork[i], pm.fork[i]);
        t += 0.5 * ci.fork_yaw * d1(pp.heading[i], pm.heading[i]);
        t += 0.5 * p.m1 * d2(pp.axle[i], pm.axle[i]);
        t += 0.5 * ci.wheel_yaw * d1(pp.heading[i], pm.heading[i]);
        t += 0.5 * ci.wheel_spin * d1(pp.spin[i], pm.spin[i]);
        for (k, r) in rotors.iter().enumerate() {
            t += 0.5 * r.inertia * d1(pp.rotor[i][k], pm.rotor[i][k]);
        }
        // The wheel rolls without slipping: the axle moves along the
        // rolling direction at r rho_dot, with no side slip.
        let ax = [
            (pp.axle[i][0] - pm.axle[i][0]) / (2.0 * eps),
            (pp.axle[i][1] - pm.axle[i][1]) / (2.0 * eps),
        ];
        let hd = 0.5 * (pp.heading[i] + pm.heading[i]) - std::f64::consts::PI; // contact -> axis, world
        let side = ax[0] * hd.sin() - ax[1] * hd.cos();
        assert!(
            side.abs() < 1e-7 * (1.0 + rhod[i].abs()),
            "side slip {side}"
        );
        let speed = (ax[0] * ax[0] + ax[1] * ax[1]).sqrt();
        assert!(
            (speed - (p.r * rhod[i]).abs()).abs() < 1e-7 * (1e-3 + (p.r * rhod[i]).abs()),
            "axle speed {speed} vs r rho_dot {}",
            p.r * rhod[i]
        );
    }
    t
}

/// `1/2 x_dot^T Lambda_aug x_dot` equals the kinetic energy summed body by
/// body (chassis, forks, wheels, every rotor and both motor rotors) for
/// random designs, steering angles, placements and twists.
#[test]
fn lambda_aug_is_the_kinetic_energy_body_by_body() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for case in 0..60 {
        let p = random_caster(&mut rng);
        let (_, ph) = random_physical(&mut rng);
        let motors = random_motors(&mut rng);
        let n = 3 + case % 3;
        let betas: Vec<f64> = (0..n)
            .map(|i| std::f64::consts::TAU * i as f64 / n as f64 + rng.uniform(-0.3, 0.3))
            .collect();
        let phis: Vec<f64> = (0..n).map(|_| rng.uniform(-3.1, 3.1)).collect();
        let l = physical::lambda_aug(&p, &ph, &motors, &betas, &phis);
        for _ in 0..3 {
            let xd = [
                rng.uniform(-1.2, 1.2),
                rng.uniform(-1.2, 1.2),
                rng.uniform(-2.0, 2.0),
            ];
            let x = Vector3::new(xd[0], xd[1], xd[2]);
            let closed = 0.5 * (x.transpose() * l * x)[0];
            let bodies =
                energy_by_bodies(&p, &betas, &phis, &ph, &motors, xd, rng.uniform(-3.0, 3.0));
            assert!(
                rel(closed, bodies) < 1e-8,
                "case {case}: closed form {closed} vs bodies {bodies}"
            );
        }
    }
}

/// SPEC 7's reduction fact: with a massless wheel, the fork on the steering
/// axis with `I_f = I2`, and the thesis's N link-3 rods as the chassis,
/// `Lambda_aug` is the thesis's `sum_i Lambda_i`.
#[test]
fn thesis_is_the_physical_model_of_a_massless_wheel() {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    for case in 0..200 {
        let mut p = random_caster(&mut rng);
        p.m1 = 0.0;
        p.m3 = rng.uniform(10.0, 50.0);
        p.w = rng.uniform(0.05, 0.15);
        let n = 2 + case % 5;
        let betas: Vec<f64> = if case % 2 == 0 {
            polar_angles(n)
        } else {
            (0..n)
                .map(|i| i as f64 * 1.1 + rng.uniform(0.0, 0.5))
                .collect()
        };
        let phis: Vec<f64> = (0..n).map(|_| rng.uniform(-3.1, 3.1)).collect();
        let ph = Bodies::thesis_equivalent(&p, &betas);
        let ours = physical::lambda_aug(&p, &ph, &MotorRotors::default(), &betas, &phis);
        let thesis = opspace::lambda_aug(&p, &betas, &phis);
        assert!(
            max_rel(&ours, &thesis) < 1e-11,
            "case {case}: {ours} vs {thesis}"
        );
    }
}

/// One rotor with rate coefficients `c` adds exactly `J g g^T`,
/// `g = (c_theta, c_rho, c_phi + c_theta)`, to `A_phys`.
#[test]
fn one_rotor_adds_j_g_gt() {
    let mut rng = Rng(77);
    let p = random_caster(&mut rng);
    let (spec, _) = random_physical(&mut rng);
    let mut without = spec.clone();
    without.rotors.clear();
    let mut with = without.clone();
    let (j, cs, cr, ct) = (3.7e-4, 2.3, -1.9, 0.6);
    with.rotors.push(RotorSpec {
        name: Some("idler".into()),
        inertia: j,
        steer: cs,
        wheel: cr,
        chassis: ct,
    });
    let m = MotorRotors::default();
    let a0 = without.validate().unwrap().joint_inertia(&p, &m);
    let a1 = with.validate().unwrap().joint_inertia(&p, &m);
    let g = [ct, cr, cs + ct];
    for i in 0..3 {
        for k in 0..3 {
            let d = a1[i][k] - a0[i][k];
            assert!(
                (d - j * g[i] * g[k]).abs() < 1e-15 * a1[0][0],
                "({i},{k}): {d}"
            );
        }
    }
    // The sizing block's motors are rotors too: G_drive rho_dot + C phi_dot
    // (on the fork) and G_steer phi_dot + theta_dot (on the chassis, SPEC
    // 11.6), theta_dot = sigma_dot + phi_dot.
    let motors = MotorRotors {
        drive_inertia: 5.8e-5,
        drive_ratio: 8.14,
        coupling: -3.571,
        steer_inertia: 4.1e-5,
        steer_ratio: 12.8,
        drive_chassis: 0.0,
        steer_chassis: 1.0,
    };
    let a2 = without.validate().unwrap().joint_inertia(&p, &motors);
    let gd = [0.0, 8.14, -3.571];
    let gs = [1.0, 0.0, 13.8];
    for i in 0..3 {
        for k in 0..3 {
            let want = 5.8e-5 * gd[i] * gd[k] + 4.1e-5 * gs[i] * gs[k];
            assert!((a2[i][k] - a0[i][k] - want).abs() < 1e-15, "({i},{k})");
        }
    }
}

/// `A_phys` of the links: `diag(I_w + I_f + m2 e^2, (m1 + m2) r^2 + I_s, 0)`,
/// and SPEC 7's defaults `e = b`, `I_f = I2`, `I_w = I1`, `I_s = m1 r^2 / 2`.
#[test]
fn link_inertia_and_defaults() {
    let p = CasterParams {
        b: 0.037,
        r: 0.051,
        h: 0.26,
        t: 0.027,
        w: 0.1,
        m1: 1.3,
        m2: 2.2,
        m3: 0.0,
    };
    let spec = PhysicalSpec {
        chassis: ChassisSpec {
            mass: 34.0,
            yaw_inertia: 1.6,
            com: [0.0, 0.0],
            com_height: None,
        },
        fork: ForkSpec::default(),
        wheel: WheelSpec::default(),
        rotors: vec![],
    };
    let ph = spec.validate().unwrap();
    let li = LinkInertias::of(&p);
    let a = ph.joint_inertia(&p, &MotorRotors::default());
    let want00 = li.i1 + li.i2 + 2.2 * 0.037 * 0.037;
    let want11 = (1.3 + 2.2) * 0.051 * 0.051 + 0.5 * 1.3 * 0.051 * 0.051;
    assert!(rel(a[0][0], want00) < 1e-15);
    assert!(rel(a[1][1], want11) < 1e-15);
    for (i, j) in [(0, 1), (0, 2), (1, 2), (2, 2)] {
        assert_eq!(a[i][j], 0.0);
    }
    // The chassis matrix of an off-centre chassis.
    let mut off = spec.clone();
    off.chassis.com = [0.031, -0.017];
    let l = off.validate().unwrap().lambda_chassis();
    assert_eq!((l.xx, l.yy, l.xy), (34.0, 34.0, 0.0));
    assert!(rel(l.xz, 34.0 * 0.017) < 1e-15);
    assert!(rel(l.yz, 34.0 * 0.031) < 1e-15);
    assert!(rel(l.zz, 1.6 + 34.0 * (0.031f64.powi(2) + 0.017f64.powi(2))) < 1e-15);
}

fn xr4000() -> (isocaster::Design, isocaster::Design) {
    let (_, with) = isocaster::spec::load(&common::root().join("problems/xr4000.json")).unwrap();
    let (_, without) =
        isocaster::spec::load(&common::root().join("problems/xr4000-no-rotors.json")).unwrap();
    (with, without)
}

/// Holmberg's Nomad XR4000 (SPEC 7): translational kappa_max 1.6553 with the
/// rotors and 1.3990 without them (four polar casters, heading, K = 72), and
/// the steering side of one caster weighing 14.5 kg across the wheel.
#[test]
fn xr4000_numbers() {
    let (with, without) = xr4000();
    let ev = isocaster::evaluate::evaluate_design(&with);
    let ev0 = isocaster::evaluate::evaluate_design(&without);
    assert_eq!(
        format!("{:.4}", ev.metrics.kappa_max),
        format!("{:.4}", kappa::XR4000)
    );
    assert_eq!(
        format!("{:.4}", ev0.metrics.kappa_max),
        format!("{:.4}", kappa::XR4000_NO_ROTORS)
    );
    // Across the wheel, everything but the wheel (whose mass is in the fork).
    let across: f64 = ev
        .physical
        .as_ref()
        .unwrap()
        .bodies
        .iter()
        .filter(|b| b.per_caster && b.body != "wheel")
        .map(|b| b.mass_across)
        .sum();
    assert_eq!(format!("{across:.1}"), "14.5");
    // Holmberg's A(0, 0) with his own rate model: the fork, the wheel's yaw
    // (0) and J c_theta^2 for every rotor.
    let p = &with.caster;
    let ph = &with.model.physical().unwrap().data;
    let a = ph.joint_inertia(p, &MotorRotors::default());
    let want = 3.32e-3 + 2.72 * 0.0099 * 0.0099 + 4.78e-4 + 1.74e-5 + 7.11e-5 + 8.53e-5;
    assert!(rel(a[0][0], want) < 1e-14, "{} vs {want}", a[0][0]);
}

/// The fast objective (series, tables, index shifts) agrees with the
/// textbook `Lambda_aug` at every sample: both metrics, both patterns, on
/// and off the grid.
#[test]
fn physical_objective_matches_reference() {
    let mut rng = Rng(4242);
    for case in 0..48 {
        let p = random_caster(&mut rng);
        let (_, ph) = random_physical(&mut rng);
        let motors = random_motors(&mut rng);
        let model = InertiaModel::Physical {
            physical: ph,
            motors,
        };
        let n = 3 + case % 4;
        let betas = if case % 3 == 0 {
            (0..n)
                .map(|i| i as f64 * 1.3 + rng.uniform(0.0, 0.2))
                .collect()
        } else {
            polar_angles(n)
        };
        let cfg = ObjectiveConfig {
            metric: if case % 2 == 0 {
                Metric::TRANSLATIONAL
            } else {
                Metric::FULL
            },
            steering: if case % 4 < 2 {
                Steering::Heading
            } else {
                Steering::Common
            },
            samples: [36, 72, 90, 360][case % 4],
            w_max: 0.3,
            w_mean: 0.7,
            characteristic_length: if case % 5 == 0 { Some(0.27) } else { None },
        };
        let mut ws = Workspace::new(cfg.samples);
        let v = objective::evaluate_model(&p, &betas, &cfg, &model, &mut ws);
        let mut max = 0.0f64;
        let mut sum = 0.0;
        for (k, &kappa) in ws.kappas().iter().enumerate() {
            let r = kappa_reference_model(&p, &betas, &cfg, &model, cfg.angle(k));
            assert!(
                rel(kappa, r) < 1e-10,
                "case {case} sample {k}: {kappa} vs {r}"
            );
            max = max.max(r);
            sum += r;
        }
        let want = 0.3 * max + 0.7 * sum / cfg.samples as f64;
        assert!(rel(v.objective, want) < 1e-10, "case {case}");
    }
}

/// The translational metric of the physical model is the top-left block of
/// `Lambda_aug` (what a pure translation sees), not a Schur complement.
#[test]
fn physical_translational_is_the_block() {
    let mut rng = Rng(5);
    let p = random_caster(&mut rng);
    let (_, ph) = random_physical(&mut rng);
    let motors = random_motors(&mut rng);
    let betas = polar_angles(4);
    let cfg = ObjectiveConfig {
        samples: 8,
        ..Default::default()
    };
    let model = InertiaModel::Physical {
        physical: ph,
        motors,
    };
    let a = cfg.angle(3);
    let l = objective::lambda_aug_model(&p, &betas, &cfg, &model, a);
    let block = l.fixed_view::<2, 2>(0, 0).into_owned();
    let ev = block.symmetric_eigenvalues();
    let want = ev.max() / ev.min();
    let got = kappa_reference_model(&p, &betas, &cfg, &model, a);
    assert!(rel(got, want) < 1e-12);
    // ... which differs from the Schur complement here (a chassis off centre).
    let schur = isocaster::linalg::Sym3::from_matrix(&l).schur_xy().kappa();
    assert!(rel(schur, want) > 1e-6);
}

/// The equivalent masses of the breakdown are the quadratic forms of the
/// columns of `E_J^-1` at `phi = 0` (SPEC 7's `J G^2 / b^2` across the
/// wheel for a steering rotor).
#[test]
fn equivalent_masses() {
    let p = CasterParams {
        b: 0.014,
        r: 0.0508,
        h: 0.2552,
        t: 0.03,
        w: 0.1,
        m1: 0.4,
        m2: 1.2,
        m3: 0.0,
    };
    let steer = MotorRotors {
        steer_inertia: 5.8e-5,
        steer_ratio: 12.8,
        ..Default::default()
    }
    .steer()
    .joint_inertia();
    let e = Equivalent::of(&p, &steer);
    assert!(rel(e.mass_across, 5.8e-5 * 12.8 * 12.8 / (0.014 * 0.014)) < 1e-14);
    assert_eq!(e.mass_along, 0.0);
    // TidyBot++-class: about 48.5 kg per caster across the wheel.
    assert!((e.mass_across - 48.5).abs() < 0.1, "{}", e.mass_across);
    let drive = MotorRotors {
        drive_inertia: 5.8e-5,
        drive_ratio: 8.14,
        ..Default::default()
    }
    .drive()
    .joint_inertia();
    let d = Equivalent::of(&p, &drive);
    assert!(rel(d.mass_along, 5.8e-5 * 8.14 * 8.14 / (0.0508 * 0.0508)) < 1e-14);
    // Against the whole: one caster's frame-{E} matrix at phi = 0.
    let a = [
        [0.011, 0.0021, -0.0013],
        [0.0021, 0.017, 0.0009],
        [-0.0013, 0.0009, 0.0052],
    ];
    let le = opspace::lambda_e_general(&a, 1.0 / p.b, 1.0 / p.r, p.h, 0.0, 1.0);
    let q = Equivalent::of(&p, &a);
    assert!(rel(q.mass_along, le.xx) < 1e-13);
    assert!(rel(q.mass_across, le.yy) < 1e-13);
    assert!(rel(q.yaw_inertia, le.zz) < 1e-13);
}

/// Physical sizing (SPEC 7): `m_total` with the chassis, the rotors'
/// acceleration torques before the safety factor, `J_steer` with the fork
/// offset, the coupled drive speed.
#[test]
fn physical_sizing() {
    let path = common::root().join("problems/tidybot-class.json");
    let (_, d) = isocaster::spec::load(&path).unwrap();
    let s = d.sizing.as_ref().unwrap();
    let pm = d.model.physical().unwrap();
    let p = &d.caster;
    let z = sizing::size_model(p, 4, s, Some(&pm.data));
    let n = 4.0;
    // The payload is a body (SPEC 11.4): combined into the chassis for
    // Lambda_aug and tipping, counted once in m_total with the chassis's own mass.
    let payload = s.payload.unwrap();
    assert_eq!(pm.data.payload, payload);
    assert!(rel(pm.data.mass, pm.data.chassis_mass + payload) < 1e-15);
    let m_total = payload + pm.data.chassis_mass + n * (p.m1 + p.m2);
    assert!(rel(z.total_mass, m_total) < 1e-15);
    let m_load = m_total / n;
    let ci = pm.data.caster(p);
    let gd = s.drive.gear_ratio();
    let a = s.drive.acceleration;
    let jd = s.drive.resolved_motor().unwrap().rating.rotor();
    let eta = s.drive.efficiency;
    let sf = s.drive.safety_factor;
    let t_roll = s.drive.rolling_coefficient * s.g * m_load * p.r;
    let t_acc = m_load * a * p.r + ci.wheel_spin * a / p.r;
    let want_peak = ((t_roll + t_acc) / (gd * eta) + jd * gd * a / p.r) * sf;
    assert!(rel(z.drive.motor_peak_torque, want_peak) < 1e-13);
    assert!(rel(z.drive.reflected_inertia, jd * gd * gd) < 1e-15);
    let c = s.drive.coupling;
    let sizing::TurnRate::Given(n_turn) = s.steer.turn_rate else {
        panic!("tidybot-class.json gives its turn rate as a number")
    };
    let want_rpm = 60.0 / std::f64::consts::TAU
        * (gd * s.drive.v_max / p.r + c.abs() * std::f64::consts::TAU * n_turn);
    assert!(rel(z.drive.motor_speed_rpm, want_rpm) < 1e-13);
    // Steering: J_steer = I_w + m1 b^2 + I_f + m2 (b - e)^2, plus J_s G alpha.
    let gs = s.steer.gear_ratio();
    let js = s.steer.resolved_motor().unwrap().rating.rotor();
    let j_steer = ci.wheel_yaw + p.m1 * p.b * p.b + ci.fork_yaw + p.m2 * (p.b - ci.e).powi(2);
    assert!(rel(z.steer.inertia, j_steer) < 1e-14);
    let alpha = s.steer.angular_acceleration;
    let t_steer =
        s.steer.friction_coefficient * s.g * m_load * s.steer.swivel_distance.unwrap_or(p.b);
    let want_steer = ((t_steer + j_steer * alpha) / (gs * s.steer.efficiency) + js * gs * alpha)
        * s.steer.safety_factor;
    assert!(rel(z.steer.motor_peak_torque, want_steer) < 1e-13);
    // The thesis model ignores all of it.
    let thesis = sizing::size(p, 4, s);
    assert!(thesis.drive.motor_peak_torque < z.drive.motor_peak_torque);
    assert_eq!(thesis.drive.reflected_inertia, 0.0);
}

/// `A` of the thesis chain is untouched by the new module (a guard on the
/// reduction test's reference).
#[test]
fn thesis_joint_inertia_unchanged() {
    let p = CasterParams::thesis();
    let a = dynamics::joint_inertia(&p, 0.7);
    let li = LinkInertias::of(&p);
    let want22 = p.r * p.r * (p.m2 + p.m3);
    assert!(rel(a[(1, 1)], want22) < 1e-15);
    assert!(rel(a[(2, 2)], li.i3 + p.m3 * p.h * p.h / 4.0) < 1e-15);
}

/// `sweep` of a physical design refuses the thesis-only parameters (exit 2,
/// naming the flag) and sweeps the others.
#[test]
fn sweep_axes_follow_the_model() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("s");
    for (axis, code) in [
        ("m3:10:50:3", 2),
        ("w:0.05:0.15:3", 2),
        ("b:0.03:0.09:3", 0),
    ] {
        let o = common::run(&[
            "sweep",
            "problems/thesis-four-wheel-physical.json",
            "--x",
            axis,
            "--out",
            out.to_str().unwrap(),
            "--quiet",
        ]);
        let e = common::stderr(&o);
        assert_eq!(o.status.code(), Some(code), "{axis}: {e}");
        if code == 2 {
            assert!(
                e.contains("--x") && e.contains("not a parameter of the physical model"),
                "{e}"
            );
        }
    }
    assert!(out.join("sweep.csv").is_file());
}

/// SPEC 11.6: where the motors sit. A rotor on the chassis (vertical axis)
/// turns at its rate relative to the chassis plus the chassis's yaw rate; on
/// the fork it does not. Defaults: steering on the chassis; drive on the
/// chassis when `drive.coupling != 0`, on the fork otherwise. The reference
/// is the kinetic energy body by body with the motors' rotor angles written
/// out here (`G_s phi + theta`, `G_d rho + C phi (+ theta)`), not through
/// `MotorRotors`; the translational block does not change with the mounts.
#[test]
fn motor_mounts_add_the_chassis_yaw_rate() {
    let path = common::root().join("problems/tidybot-class.json");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut rng = Rng(0x51a7_e11e_0c0f_fee5);
    let mut translational = vec![];
    for (drive_mount, steer_mount, coupling, want_cd, want_cs) in [
        (None, None, -3.571, 1.0, 1.0),
        (None, None, 0.0, 0.0, 1.0),
        (Some("fork"), Some("fork"), -3.571, 0.0, 0.0),
        (Some("chassis"), Some("fork"), 0.0, 1.0, 0.0),
        (Some("chassis"), Some("chassis"), 2.2, 1.0, 1.0),
    ] {
        let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let s = &mut v["sizing"];
        s["drive"]["coupling"] = coupling.into();
        if let Some(m) = drive_mount {
            s["drive"]["motor"]["mount"] = m.into();
        }
        if let Some(m) = steer_mount {
            s["steer"]["motor"]["mount"] = m.into();
        }
        let pf = isocaster::spec::parse(&v.to_string(), &path).unwrap();
        let d = pf.validate(&path).unwrap();
        let sz = d.sizing.as_ref().unwrap();
        let (gd, gs) = (sz.drive.gear_ratio(), sz.steer.gear_ratio());
        let jd = sz.drive.resolved_motor().unwrap().rating.rotor();
        let js = sz.steer.resolved_motor().unwrap().rating.rotor();
        let motors = d.motor_rotors();
        assert_eq!(
            (motors.drive_chassis, motors.steer_chassis),
            (want_cd, want_cs)
        );
        let pm = &d.model.physical().unwrap().data;
        // The same machine with the motors as hand-written rotors.
        let hand = [
            Rotor {
                inertia: jd,
                steer: coupling,
                wheel: gd,
                chassis: want_cd,
            },
            Rotor {
                inertia: js,
                steer: gs,
                wheel: 0.0,
                chassis: want_cs,
            },
        ];
        let ph = Bodies::new(&pm.body(), CasterLinks::default(), &hand).unwrap();
        for _ in 0..4 {
            let phis: Vec<f64> = (0..4).map(|_| rng.uniform(-3.1, 3.1)).collect();
            let l = physical::lambda_aug(&d.caster, pm, &motors, &d.betas, &phis);
            let xd = [
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-2.5, 2.5),
            ];
            let x = Vector3::new(xd[0], xd[1], xd[2]);
            let closed = 0.5 * (x.transpose() * l * x)[0];
            let bodies = energy_by_bodies(
                &d.caster,
                &d.betas,
                &phis,
                &ph,
                &MotorRotors::default(),
                xd,
                rng.uniform(-3.0, 3.0),
            );
            assert!(
                rel(closed, bodies) < 1e-8,
                "mounts {drive_mount:?}/{steer_mount:?}: {closed} vs {bodies}"
            );
        }
        if coupling == -3.571 {
            let phis = [0.31, -1.7, 2.4, 0.9];
            let l = physical::lambda_aug(&d.caster, pm, &motors, &d.betas, &phis);
            translational.push(l);
        }
    }
    // The translational block is the same whatever the mounts (theta_dot = 0);
    // the yaw row is not.
    let (chassis, fork) = (&translational[0], &translational[1]);
    let block = |m: &Matrix3<f64>| m.fixed_view::<2, 2>(0, 0).into_owned();
    let d = (block(chassis) - block(fork)).abs().max() / block(fork).abs().max();
    assert!(d < 1e-13, "translational block moved by {d}");
    assert!(rel(chassis[(2, 2)], fork[(2, 2)]) > 1e-4);
}

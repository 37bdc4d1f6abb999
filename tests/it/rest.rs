//! SPEC 11.3 (what the motors can do to the base at rest) and SPEC 11.4 (the
//! payload as a body) against references that share no code with the
//! implementation: `Lambda_aug` assembled body by body from point
//! velocities (chassis, payload, forks, wheels, rotors) with nalgebra's
//! inverses of (3.9), every corner combination `lambda_j = +-1` of the peak
//! torques pushed through it, and the zero-moment point of each corner
//! against a contact hull found by brute force.

use std::f64::consts::TAU;

use isocaster::capability::design::{self, CapabilityWorkspace, ModelSymmetry, SamplingPlan};
use isocaster::capability::{AtRest, Transmission, rest};
use isocaster::model::CasterParams;
use isocaster::objective::Steering;
use isocaster::physical::{self, Bodies, Body, MotorRotors, Rotor};
use nalgebra::{Matrix3, RowVector3, Vector3};

use crate::physical::{Rng, random_caster, random_motors, random_physical};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// (3.9) as the thesis prints it, for wheel `beta` at steering angle `phi`.
fn bj(p: &CasterParams, beta: f64, phi: f64) -> Matrix3<f64> {
    let (sb, cb) = beta.sin_cos();
    let (sbp, cbp) = (beta + phi).sin_cos();
    Matrix3::new(
        p.h * sb + p.b * sbp,
        p.r * cbp,
        p.h * sb,
        p.h * cb + p.b * cbp,
        -p.r * sbp,
        p.h * cb,
        1.0,
        0.0,
        1.0,
    )
}

/// Velocity rows (2x3, twist -> velocity) of a point `q` fixed in the chassis.
fn chassis_point(q: [f64; 2]) -> [RowVector3<f64>; 2] {
    [
        RowVector3::new(1.0, 0.0, -q[1]),
        RowVector3::new(0.0, 1.0, q[0]),
    ]
}

/// What the oracle knows of a physical base: the chassis and a payload as
/// two separate bodies, the caster's inertial data and every rotor.
struct Oracle {
    chassis: Body,
    payload: Body,
    e: f64,
    fork_yaw: f64,
    wheel_yaw: f64,
    wheel_spin: f64,
    rotors: Vec<Rotor>,
}

impl Oracle {
    fn of(p: &CasterParams, raw: &Bodies, payload: Body, motors: &MotorRotors) -> Oracle {
        let ci = raw.caster(p);
        let mut rotors = raw.rotors().to_vec();
        rotors.push(motors.drive());
        rotors.push(motors.steer());
        Oracle {
            chassis: raw.body(),
            payload,
            e: ci.e,
            fork_yaw: ci.fork_yaw,
            wheel_yaw: ci.wheel_yaw,
            wheel_spin: ci.wheel_spin,
            rotors,
        }
    }

    /// `Lambda_aug` from `T = sum 1/2 m |v|^2 + 1/2 I w^2` body by body.
    fn lambda(&self, p: &CasterParams, betas: &[f64], phis: &[f64]) -> Matrix3<f64> {
        let yaw = RowVector3::new(0.0, 0.0, 1.0);
        let mut l = Matrix3::zeros();
        let mut point = |m: f64, rows: &[RowVector3<f64>; 2]| {
            for r in rows {
                l += m * r.transpose() * r;
            }
        };
        for body in [&self.chassis, &self.payload] {
            point(body.mass, &chassis_point(body.com));
        }
        let mut l =
            l + (self.chassis.yaw_inertia + self.payload.yaw_inertia) * yaw.transpose() * yaw;
        for (&beta, &phi) in betas.iter().zip(phis) {
            let k = bj(p, beta, phi).try_inverse().expect("b r != 0");
            let (sig, rho, phid) = (
                k.row(0).into_owned(),
                k.row(1).into_owned(),
                k.row(2).into_owned(),
            );
            let axis = [-p.h * beta.cos(), p.h * beta.sin()];
            let u = [(beta + phi).cos(), -(beta + phi).sin()];
            let axle = [axis[0] - p.b * u[0], axis[1] - p.b * u[1]];
            let fork = [axle[0] + self.e * u[0], axle[1] + self.e * u[1]];
            // A point q on the fork: v = v_axis + sigma_dot x (q - axis).
            let on_fork = |q: [f64; 2]| {
                let base = chassis_point(axis);
                let d = [q[0] - axis[0], q[1] - axis[1]];
                [base[0] - d[1] * sig, base[1] + d[0] * sig]
            };
            for (m, rows) in [(p.m2, on_fork(fork)), (p.m1, on_fork(axle))] {
                for r in &rows {
                    l += m * r.transpose() * r;
                }
            }
            l += (self.fork_yaw + self.wheel_yaw) * sig.transpose() * sig;
            l += self.wheel_spin * rho.transpose() * rho;
            for r in &self.rotors {
                let g = r.steer * phid + r.wheel * rho + r.chassis * yaw;
                l += r.inertia * g.transpose() * g;
            }
        }
        l
    }

    fn com(&self) -> [f64; 2] {
        let m = self.chassis.mass + self.payload.mass;
        [
            (self.chassis.mass * self.chassis.com[0] + self.payload.mass * self.payload.com[0]) / m,
            (self.chassis.mass * self.chassis.com[1] + self.payload.mass * self.payload.com[1]) / m,
        ]
    }

    fn com_height(&self) -> f64 {
        let m = self.chassis.mass + self.payload.mass;
        (self.chassis.mass * self.chassis.com_height.unwrap()
            + self.payload.mass * self.payload.com_height.unwrap())
            / m
    }
}

/// The motors' accelerations at their peak torques (SPEC 8's generators)
/// from virtual work, `F = (B_J^-1)^T tau`, and `nalgebra`'s inverse of `Lambda`.
fn generators(
    p: &CasterParams,
    betas: &[f64],
    phis: &[f64],
    lam: &Matrix3<f64>,
    tr: &Transmission,
) -> Vec<Vector3<f64>> {
    let li = lam.try_inverse().expect("spd");
    let mut out = vec![];
    for (&beta, &phi) in betas.iter().zip(phis) {
        let kt = bj(p, beta, phi).try_inverse().unwrap().transpose();
        let td = tr.drive_peak_torque * tr.drive_efficiency;
        let drive = Vector3::new(0.0, td * tr.drive_ratio, td * tr.coupling);
        let steer = Vector3::new(
            0.0,
            0.0,
            tr.steer_peak_torque * tr.steer_efficiency * tr.steer_ratio,
        );
        out.push(li * kt * drive);
        out.push(li * kt * steer);
    }
    out
}

/// Every corner `sum_j lambda_j a_j`, `lambda_j = +-1`.
fn corners(gens: &[Vector3<f64>]) -> Vec<Vector3<f64>> {
    (0..1u32 << gens.len())
        .map(|mask| {
            gens.iter()
                .enumerate()
                .map(|(j, a)| if mask >> j & 1 == 1 { *a } else { -*a })
                .sum()
        })
        .collect()
}

/// Edges `(i, j)` of the convex hull of `pts`, counter-clockwise, found by
/// brute force: every other point strictly to the left of `i -> j`.
fn hull_edges(pts: &[[f64; 2]]) -> Vec<([f64; 2], [f64; 2])> {
    let mut out = vec![];
    for (i, a) in pts.iter().enumerate() {
        for (j, b) in pts.iter().enumerate() {
            if i == j {
                continue;
            }
            let left = pts.iter().enumerate().all(|(k, c)| {
                k == i
                    || k == j
                    || (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) > 0.0
            });
            if left {
                out.push((*a, *b));
            }
        }
    }
    out
}

/// Contact points `p_i - b (cos(beta_i + phi_i), -sin(beta_i + phi_i))`
/// written out from SPEC 8 (not the library's).
fn contact_points(p: &CasterParams, betas: &[f64], phis: &[f64]) -> Vec<[f64; 2]> {
    betas
        .iter()
        .zip(phis)
        .map(|(&b, &f)| {
            [
                -p.h * b.cos() - p.b * (b + f).cos(),
                p.h * b.sin() + p.b * (b + f).sin(),
            ]
        })
        .collect()
}

/// A transmission without drive coupling (the mirror shortcut applies).
fn uncoupled_transmission() -> Transmission {
    Transmission {
        drive_ratio: 14.0,
        drive_efficiency: 0.85,
        coupling: 0.0,
        drive_peak_torque: 0.9,
        steer_ratio: 60.0,
        steer_efficiency: 0.7,
        steer_peak_torque: 0.3,
    }
}

/// Distance from `q` to the segment from `a` to `b`.
fn segment_distance(q: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
    let t = (((q[0] - a[0]) * ex + (q[1] - a[1]) * ey) / (ex * ex + ey * ey)).clamp(0.0, 1.0);
    (a[0] + t * ex - q[0]).hypot(a[1] + t * ey - q[1])
}

/// The oracle's values at one configuration: `(linear_max, tip_over, tip_ratio)`;
/// with the centre of mass on or outside the hull `tip_over` is `g/z` times
/// minus the distance to the hull (the nearest of its edges as segments) and
/// `tip_ratio` infinite.
/// The zero-moment point of corner `a` at scale `t` is `c - t (z/g) P a`; it
/// leaves the hull across edge `e` at `t_e = d_e / (-(m_e . P a) z / g)`, so the
/// corner's ratio is `1 / min_e t_e`; checked by stepping the point across.
fn oracle(
    corners: &[Vector3<f64>],
    contacts: &[[f64; 2]],
    c: [f64; 2],
    z: f64,
    g: f64,
) -> (f64, f64, f64) {
    let pa = |a: &Vector3<f64>| [a.x - c[1] * a.z, a.y + c[0] * a.z];
    let linear_max = corners
        .iter()
        .map(|a| {
            let v = pa(a);
            v[0].hypot(v[1])
        })
        .fold(0.0, f64::max);
    let edges = hull_edges(contacts);
    assert!(edges.len() >= 3, "a hull with an inside");
    let normal = |(a, b): ([f64; 2], [f64; 2])| {
        let (tx, ty) = (b[0] - a[0], b[1] - a[1]);
        let l = tx.hypot(ty);
        let m = [ty / l, -tx / l];
        (m, m[0] * (a[0] - c[0]) + m[1] * (a[1] - c[1]))
    };
    let inside = |q: [f64; 2]| {
        edges
            .iter()
            .all(|&(a, b)| (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]) >= 0.0)
    };
    let d_min = edges
        .iter()
        .map(|&e| normal(e).1)
        .fold(f64::INFINITY, f64::min);
    if d_min <= 0.0 {
        // Outside: it tips at rest; the ratio is infinite.
        let dist = edges
            .iter()
            .map(|&(a, b)| segment_distance(c, a, b))
            .fold(f64::INFINITY, f64::min);
        return (linear_max, -g * dist / z, f64::INFINITY);
    }
    let mut tip_ratio = 0.0_f64;
    for a in corners {
        let s = pa(a).map(|v| v * z / g);
        let ratio = edges
            .iter()
            .map(|&e| {
                let (m, d) = normal(e);
                -(m[0] * s[0] + m[1] * s[1]) / d
            })
            .fold(0.0, f64::max);
        if ratio > 0.0 {
            // The zero-moment point is inside just before 1/ratio, outside just after.
            let q = |t: f64| [c[0] - t * s[0], c[1] - t * s[1]];
            assert!(inside(q((1.0 - 1e-9) / ratio)) && !inside(q((1.0 + 1e-9) / ratio)));
        }
        tip_ratio = tip_ratio.max(ratio);
    }
    (linear_max, g * d_min / z, tip_ratio)
}

fn random_transmission(rng: &mut Rng) -> Transmission {
    Transmission {
        drive_ratio: rng.uniform(4.0, 30.0),
        drive_efficiency: rng.uniform(0.6, 0.97),
        coupling: rng.uniform(-3.0, 3.0),
        drive_peak_torque: rng.uniform(0.3, 3.0),
        steer_ratio: rng.uniform(8.0, 80.0),
        steer_efficiency: rng.uniform(0.5, 0.95),
        steer_peak_torque: rng.uniform(0.1, 2.0),
    }
}

/// `linear_max`, `tip_over` and `tip_ratio` at every sample of random
/// physical designs (off-centre chassis and payload, non-polar placements,
/// rotors, coupled drives, both patterns) against the corner oracle.
#[test]
fn linear_max_and_tip_ratio_against_corners_and_zmp() {
    let mut rng = Rng(0x51ab_77c3_0d2e_9f41);
    let (mut inside, mut outside, mut heading_outside) = (0, 0, 0);
    for case in 0..24 {
        let p = random_caster(&mut rng);
        let (_, raw) = random_physical(&mut rng);
        let motors = random_motors(&mut rng);
        let tr = random_transmission(&mut rng);
        let n = 3 + case % 3;
        let betas: Vec<f64> = (0..n)
            .map(|i| TAU * i as f64 / n as f64 + rng.uniform(-0.25, 0.25))
            .collect();
        let mut payload = Body {
            mass: rng.uniform(2.0, 30.0),
            com: [rng.uniform(-0.06, 0.06), rng.uniform(-0.06, 0.06)],
            com_height: Some(rng.uniform(0.3, 0.9)),
            yaw_inertia: rng.uniform(0.0, 0.6),
        };
        if case % 4 == 0 {
            // A heavy payload near the edge of the hull (heading pattern):
            // the centre of mass leaves the hull at some samples.
            let t = rng.uniform(0.0, TAU);
            let rad = rng.uniform(0.8, 1.05) * p.h * (std::f64::consts::PI / n as f64).cos();
            payload.mass = rng.uniform(150.0, 250.0);
            payload.com = [rad * t.cos(), rad * t.sin()];
        }
        let bodies = Oracle::of(&p, &raw, payload, &motors);
        let ph = raw.with_payload(&payload);
        let steering = if case % 2 == 0 {
            Steering::Heading
        } else {
            Steering::Common
        };
        let plan = SamplingPlan {
            steering,
            samples: 7,
        };
        let g = 9.81;
        let at_rest = AtRest {
            com: ph.com,
            com_height: ph.com_height,
            g,
        };
        let mut ws = CapabilityWorkspace::new(plan.samples);
        let v = design::evaluate_with(
            &p,
            &betas,
            &plan,
            &tr,
            ModelSymmetry::None,
            Some(&at_rest),
            &mut ws,
            |phis| physical::lambda_aug(&p, &ph, &motors, &betas, phis),
        );
        let (c, z) = (bodies.com(), bodies.com_height());
        assert!(rel(ph.com[0], c[0]) < 1e-12 && rel(ph.com[1], c[1]) < 1e-12);
        assert!(rel(ph.com_height.unwrap(), z) < 1e-13);
        let mut worst = (0.0_f64, f64::INFINITY, 0.0_f64);
        let mut outside_here = 0;
        for k in 0..plan.samples {
            let phis = plan.steering_angles(&betas, k);
            let lam = bodies.lambda(&p, &betas, &phis);
            let gens = generators(&p, &betas, &phis, &lam, &tr);
            let contacts = contact_points(&p, &betas, &phis);
            let (lmax, tip, ratio) = oracle(&corners(&gens), &contacts, c, z, g);
            let what = format!("case {case} sample {k}");
            assert!(
                rel(ws.linear_max()[k], lmax) < 1e-9,
                "{what}: linear_max {} vs {lmax}",
                ws.linear_max()[k]
            );
            if ratio == f64::INFINITY {
                outside += 1;
                outside_here += 1;
                assert!(
                    ws.tip_over()[k] <= 0.0 && rel(ws.tip_over()[k], tip) < 1e-9,
                    "{what}: outside, tip_over {} vs {tip}",
                    ws.tip_over()[k]
                );
                assert_eq!(ws.tip_ratio()[k], f64::INFINITY, "{what}");
                worst = (
                    worst.0.max(lmax),
                    worst.1.min(ws.tip_over()[k]),
                    f64::INFINITY,
                );
                continue;
            }
            inside += 1;
            assert!(
                rel(ws.tip_over()[k], tip) < 1e-9,
                "{what}: tip_over {} vs {tip}",
                ws.tip_over()[k]
            );
            assert!(
                rel(ws.tip_ratio()[k], ratio) < 1e-9,
                "{what}: tip_ratio {} vs {ratio}",
                ws.tip_ratio()[k]
            );
            worst = (worst.0.max(lmax), worst.1.min(tip), worst.2.max(ratio));
        }
        // The heading shortcut (the axes' hull moved by -b u_k) is taken at
        // every sample with the centre of mass inside, and only there: a
        // broken shortcut must not hide behind the exact hull.
        let from_hull = if steering == Steering::Heading {
            heading_outside += outside_here;
            outside_here
        } else {
            0
        };
        assert_eq!(ws.tip_hull_samples(), from_hull, "case {case}");
        assert!(rel(v.linear_max.unwrap().value, worst.0) < 1e-9);
        assert!(rel(v.tip_over.unwrap().value, worst.1) < 1e-9);
        let r = v.tip_ratio.unwrap().value;
        assert!(r == worst.2 || rel(r, worst.2) < 1e-9);
        // Not trivial: the motors reach a few m/s^2 and the ratios are O(1).
        assert!(worst.0 > 0.05 && worst.2 > 1e-3, "case {case}: {worst:?}");
    }
    assert!(
        inside > 100 && heading_outside > 0,
        "{inside} samples inside, {outside} outside ({heading_outside} heading)"
    );
}

/// Where the heading shortcut does not apply it is not taken: two wheels
/// span only a segment (no edge normals; `tip_over` is minus `g/z` times
/// the distance to the segment, `tip_ratio` infinite) and a singular
/// `Lambda_aug` has no generators (`tip_ratio` NaN, `tip_over` still the
/// geometry's); every sample then comes from the contact hull.
#[test]
fn heading_shortcut_needs_an_inside_and_generators() {
    let p = CasterParams {
        b: 0.033,
        r: 0.061,
        h: 0.29,
        ..CasterParams::thesis()
    };
    let tr = uncoupled_transmission();
    let k = 12;
    let plan = SamplingPlan {
        steering: Steering::Heading,
        samples: k,
    };
    let (com, z, g) = ([0.012, 0.021], 0.45, 9.79);
    let at_rest = AtRest {
        com,
        com_height: Some(z),
        g,
    };
    // Evaluated with no symmetry shortcut, at rest at `com`.
    let run = |betas: &[f64], lambda_aug: &dyn Fn(&[f64]) -> Matrix3<f64>| {
        let mut ws = CapabilityWorkspace::new(k);
        design::evaluate_with(
            &p,
            betas,
            &plan,
            &tr,
            ModelSymmetry::None,
            Some(&at_rest),
            &mut ws,
            lambda_aug,
        );
        ws
    };
    // Two wheels: a segment.
    let two = [0.0, 3.0];
    let ws = run(&two, &|phis| isocaster::opspace::lambda_aug(&p, &two, phis));
    assert_eq!(ws.tip_hull_samples(), k, "two wheels");
    for s in 0..k {
        let phis = plan.steering_angles(&two, s);
        let c = contact_points(&p, &two, &phis);
        let dist = segment_distance(com, c[0], c[1]);
        assert!(dist > 1e-3);
        assert!(
            rel(ws.tip_over()[s], -g * dist / z) < 1e-12,
            "sample {s}: {} vs {}",
            ws.tip_over()[s],
            -g * dist / z
        );
        assert_eq!(ws.tip_ratio()[s], f64::INFINITY, "sample {s}");
        assert!(ws.linear_max()[s] > 0.1, "sample {s}");
    }
    // A singular Lambda_aug: no generators, no tip_ratio.
    let four = isocaster::model::polar_angles(4);
    let sing = run(&four, &|_| {
        Matrix3::from_diagonal(&Vector3::new(40.0, 40.0, 0.0))
    });
    let full = run(&four, &|phis| {
        isocaster::opspace::lambda_aug(&p, &four, phis)
    });
    assert_eq!(sing.tip_hull_samples(), k, "singular");
    assert_eq!(full.tip_hull_samples(), 0, "regular");
    for s in 0..k {
        assert!(
            sing.tip_ratio()[s].is_nan(),
            "sample {s}: {}",
            sing.tip_ratio()[s]
        );
        assert!(full.tip_ratio()[s] > 0.0 && full.tip_ratio()[s].is_finite());
        assert!(full.tip_over()[s] > 0.0);
        assert!(
            rel(sing.tip_over()[s], full.tip_over()[s]) < 1e-12,
            "sample {s}"
        );
    }
}

/// The thesis's model with its symmetry shortcuts (four polar wheels, mirror
/// and rotation) gives the same per-sample `linear_max` and `tip_ratio` as
/// the oracle with the thesis's `Lambda_aug`, and a centre of mass off the
/// centre turns the shortcuts off.
#[test]
fn thesis_shortcuts_keep_the_rest_values() {
    let p = CasterParams {
        b: 0.027,
        r: 0.058,
        h: 0.31,
        t: 0.03,
        w: 0.1,
        m1: 1.3,
        m2: 3.4,
        m3: 37.0,
    };
    let betas = isocaster::model::polar_angles(4);
    let tr = uncoupled_transmission();
    let plan = SamplingPlan {
        steering: Steering::Heading,
        samples: 24,
    };
    for com in [[0.0, 0.0], [0.043, -0.021]] {
        let at_rest = AtRest {
            com,
            com_height: Some(0.47),
            g: 9.79,
        };
        let mut ws = CapabilityWorkspace::new(24);
        design::evaluate_thesis(&p, &betas, &plan, &tr, Some(&at_rest), &mut ws);
        for k in 0..24 {
            let phis = plan.steering_angles(&betas, k);
            let lam = isocaster::opspace::lambda_aug(&p, &betas, &phis);
            let gens = generators(&p, &betas, &phis, &lam, &tr);
            let contacts = contact_points(&p, &betas, &phis);
            let (lmax, tip, ratio) = oracle(&corners(&gens), &contacts, com, 0.47, 9.79);
            assert!(rel(ws.linear_max()[k], lmax) < 1e-9, "{com:?} {k}");
            assert!(rel(ws.tip_over()[k], tip) < 1e-9, "{com:?} {k}");
            assert!(rel(ws.tip_ratio()[k], ratio) < 1e-9, "{com:?} {k}");
        }
        assert_eq!(ws.tip_hull_samples(), 0, "{com:?}: the shortcut");
    }
}

/// `zonogon_max_norm` against every corner, with parallel, opposite and zero
/// generators among random ones.
#[test]
fn zonogon_max_norm_against_corners() {
    let mut rng = Rng(0x0123_4567_89ab_cdef);
    for case in 0..200 {
        let n = 1 + case % 9;
        let mut g: Vec<[f64; 2]> = (0..n)
            .map(|_| [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)])
            .collect();
        if case % 3 == 0 {
            let k = rng.uniform(-2.5, 2.5);
            g.push([k * g[0][0], k * g[0][1]]);
        }
        if case % 5 == 0 {
            g.push([0.0, 0.0]);
        }
        let brute = (0..1u32 << g.len())
            .map(|mask| {
                let mut v = [0.0, 0.0];
                for (j, a) in g.iter().enumerate() {
                    let s = if mask >> j & 1 == 1 { 1.0 } else { -1.0 };
                    v[0] += s * a[0];
                    v[1] += s * a[1];
                }
                v[0].hypot(v[1])
            })
            .fold(0.0, f64::max);
        assert!(
            rel(rest::zonogon_max_norm(&g), brute) < 1e-12,
            "case {case}"
        );
    }
    assert_eq!(rest::zonogon_max_norm(&[]), 0.0);
    assert_eq!(rest::zonogon_max_norm(&[[0.0, 0.0]]), 0.0);
    assert!(rest::zonogon_max_norm(&[[f64::NAN, 1.0]]).is_nan());
    // One segment: the sum of the lengths along it.
    assert!(rel(rest::zonogon_max_norm(&[[0.3, 0.4], [-0.6, -0.8]]), 1.5) < 1e-15);
}

/// `zonogon_max_norm` against an independent route for any number of
/// generators: every vertex of the zonogon is `sum_j sign(g_j . u) g_j` for
/// a direction `u` between two consecutive normals of the generators, so
/// the largest `|v|` over those `2 G` directions is the answer (`O(G^2)`, no
/// sorting). Beyond 32 generators (off the stack), with generators on
/// both sides of the `x` axis, where turning them into the upper half-plane
/// must put `(1, 0)` and `(-1, 0)` on one side, and with zero generators.
#[test]
fn zonogon_max_norm_of_many_generators() {
    let by_directions = |g: &[[f64; 2]]| {
        let mut normals: Vec<f64> = g
            .iter()
            .filter(|a| a[0] != 0.0 || a[1] != 0.0)
            .flat_map(|a| {
                let t = a[1].atan2(a[0]) + std::f64::consts::FRAC_PI_2;
                [t, t + std::f64::consts::PI]
            })
            .map(|t| t.rem_euclid(std::f64::consts::TAU))
            .collect();
        normals.sort_by(f64::total_cmp);
        let m = normals.len();
        (0..m)
            .map(|i| {
                let next = if i + 1 < m {
                    normals[i + 1]
                } else {
                    normals[0] + std::f64::consts::TAU
                };
                let t = 0.5 * (normals[i] + next);
                let u = [t.cos(), t.sin()];
                let mut v = [0.0, 0.0];
                for a in g {
                    let s = (a[0] * u[0] + a[1] * u[1]).signum();
                    v[0] += s * a[0];
                    v[1] += s * a[1];
                }
                v[0].hypot(v[1])
            })
            .fold(0.0, f64::max)
    };
    let mut rng = Rng(0x2a_7e57);
    for n in [5, 31, 32, 33, 40, 70] {
        let mut g: Vec<[f64; 2]> = (0..n)
            .map(|_| [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)])
            .collect();
        if n % 2 == 1 {
            // Zero generators among the others.
            g[1] = [0.0, 0.0];
            g[n / 2] = [-0.0, 0.0];
        }
        let (got, want) = (rest::zonogon_max_norm(&g), by_directions(&g));
        assert!(rel(got, want) < 1e-12, "{n} generators: {got} vs {want}");
    }
    // On the `x` axis, both ways, with others above and below it; zero
    // generators before others (a zero one compares equal to every other
    // by cross products, and stopped the sort there: 4.95 for 8.33).
    for g in [
        vec![
            [-1.9, 0.0],
            [2.3, 0.0],
            [-0.2, 1.2],
            [-1.7, 1.5],
            [2.4, 1.2],
        ],
        vec![[-2.0, 0.0], [0.0, 0.0], [2.5, 0.7], [0.5, -1.2]],
        vec![
            [2.4, -0.0],
            [-2.1, 1.5],
            [0.0, 0.0],
            [-2.0, 0.0],
            [-1.1, 1.9],
            [-0.0, 0.0],
        ],
        vec![[1.3, 0.0], [-2.1, 0.0], [0.5, 1.7]],
        vec![[-2.1, 0.0], [0.7, -1.1], [1.3, 0.0], [0.4, 0.9]],
        vec![
            [2.0, 0.0],
            [-0.3, 0.0],
            [0.0, 0.0],
            [-1.2, 0.8],
            [0.6, -0.2],
        ],
    ] {
        let (got, want) = (rest::zonogon_max_norm(&g), by_directions(&g));
        assert!(rel(got, want) < 1e-12, "{g:?}: {got} vs {want}");
    }
}

/// `tip_values` by hand on a 0.6 m x 0.4 m contact rectangle: `a_tip = g
/// min_e d_e / z_c` and `tip_ratio = max_e sum_j |m_e . g_j| z_c / (g d_e)`
/// (here the right edge's, 2.0 / 0.15, over the bottom's 1.9 / 0.15); with
/// the centre of mass outside (0.2 m beyond the right edge) or a hull with
/// no inside (a segment), `a_tip = g d / z_c` with the signed distance
/// `d < 0` and an infinite ratio; a NaN generator makes the ratio NaN.
#[test]
fn tip_values_by_hand() {
    let (z_c, g) = (0.45, 9.79);
    let hull = [[-0.3, -0.2], [0.3, -0.2], [0.3, 0.2], [-0.3, 0.2]];
    let gens = [[1.2, 0.4], [-0.3, 0.9], [0.5, -0.6]];
    let (a_tip, ratio) = rest::tip_values(&hull, &gens, [0.15, -0.05], z_c, g);
    assert!(rel(a_tip, g * 0.15 / z_c) < 1e-14, "{a_tip}");
    assert!(rel(ratio, 2.0 / 0.15 * z_c / g) < 1e-14, "{ratio}");
    let (a_tip, ratio) = rest::tip_values(&hull, &gens, [0.5, 0.0], z_c, g);
    assert!(rel(a_tip, -g * 0.2 / z_c) < 1e-14, "{a_tip}");
    assert_eq!(ratio, f64::INFINITY);
    let segment = [[-0.3, 0.0], [0.3, 0.0]];
    let (a_tip, ratio) = rest::tip_values(&segment, &gens, [0.1, 0.1], z_c, g);
    assert!(rel(a_tip, -g * 0.1 / z_c) < 1e-14, "{a_tip}");
    assert_eq!(ratio, f64::INFINITY);
    let nan = [[1.2, 0.4], [f64::NAN, 0.9]];
    let (a_tip, ratio) = rest::tip_values(&hull, &nan, [0.15, -0.05], z_c, g);
    assert!(rel(a_tip, g * 0.15 / z_c) < 1e-14 && ratio.is_nan());
}

/// `slip_ratio` and `safe` as SPEC 11.3 defines them.
#[test]
fn slip_ratio_and_safe() {
    assert!(rel(rest::slip_ratio(7.3, 0.62, 9.81), 7.3 / (0.62 * 9.81)) < 1e-15);
    assert_eq!(rest::safe(2.4, Some(3.1), 0.7, 9.8), 2.4);
    assert!(rel(rest::safe(8.0, Some(9.0), 0.61, 9.8), 0.61 * 9.8) < 1e-15);
    assert_eq!(rest::safe(5.5, Some(4.25), 0.9, 9.8), 4.25);
    assert_eq!(rest::safe(5.5, None, 0.9, 9.8), 5.5);
    assert!(rest::safe(f64::NAN, None, 0.9, 9.8).is_nan());
}

/// SPEC 11.4's combined body: its kinetic energy is the two bodies' summed,
/// for random twists; its height is the mass-weighted mean.
#[test]
fn combined_body_is_the_two_bodies() {
    let mut rng = Rng(0x7777_1234_5555_9999);
    for _ in 0..100 {
        let a = Body {
            mass: rng.uniform(10.0, 80.0),
            com: [rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)],
            com_height: Some(rng.uniform(0.1, 0.5)),
            yaw_inertia: rng.uniform(0.3, 5.0),
        };
        let b = Body {
            mass: rng.uniform(0.5, 30.0),
            com: [rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4)],
            com_height: Some(rng.uniform(0.2, 1.2)),
            yaw_inertia: rng.uniform(0.0, 1.0),
        };
        let c = a.combine(&b);
        let energy = |body: &Body, x: [f64; 3]| {
            let v = [x[0] - x[2] * body.com[1], x[1] + x[2] * body.com[0]];
            0.5 * body.mass * (v[0] * v[0] + v[1] * v[1]) + 0.5 * body.yaw_inertia * x[2] * x[2]
        };
        for _ in 0..4 {
            let x = [
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-2.0, 2.0),
            ];
            assert!(rel(energy(&c, x), energy(&a, x) + energy(&b, x)) < 1e-12);
        }
        // The moment about the floor is kept.
        let zc = c.com_height.unwrap();
        assert!(
            rel(
                c.mass * zc,
                a.mass * a.com_height.unwrap() + b.mass * b.com_height.unwrap()
            ) < 1e-13
        );
    }
}

/// A load case's `Lambda_aug` (the payload combined into the chassis) equals
/// the kinetic energy of the two bodies summed, with the casters, for random
/// designs and twists.
#[test]
fn load_case_lambda_is_the_two_bodies_energy() {
    let mut rng = Rng(0x2468_ace0_1357_9bdf);
    for case in 0..40 {
        let p = random_caster(&mut rng);
        let (_, raw) = random_physical(&mut rng);
        let motors = random_motors(&mut rng);
        let n = 3 + case % 3;
        let betas: Vec<f64> = (0..n)
            .map(|i| TAU * i as f64 / n as f64 + rng.uniform(-0.3, 0.3))
            .collect();
        let phis: Vec<f64> = (0..n).map(|_| rng.uniform(-3.0, 3.0)).collect();
        let payload = Body {
            mass: rng.uniform(1.0, 25.0),
            com: [rng.uniform(-0.35, 0.35), rng.uniform(-0.15, 0.15)],
            com_height: Some(rng.uniform(0.4, 0.9)),
            yaw_inertia: rng.uniform(0.0, 0.5),
        };
        let ph = raw.with_payload(&payload);
        let closed = physical::lambda_aug(&p, &ph, &motors, &betas, &phis);
        let bodies = Oracle::of(&p, &raw, payload, &motors).lambda(&p, &betas, &phis);
        let err = (closed - bodies).abs().max() / bodies.abs().max();
        assert!(err < 1e-11, "case {case}: {err}");
        // The payload adds m_p I to the translational block, wherever it sits.
        let without = physical::lambda_aug(&p, &raw, &motors, &betas, &phis);
        let d = closed - without;
        assert!(rel(d[(0, 0)], payload.mass) < 1e-11 && rel(d[(1, 1)], payload.mass) < 1e-11);
        assert!(d[(0, 1)].abs() < 1e-9 * payload.mass);
        // Sizing counts it once, beside the chassis's own mass.
        assert_eq!(ph.payload, payload.mass);
        assert_eq!(ph.chassis_mass, raw.mass);
    }
}

/// The tip-safe polygon drawn in `capability.svg` (SPEC 11.3) against brute
/// force: contact points typed in from SPEC 1 (`p_i - b (cos(beta_i +
/// phi_i), -sin(beta_i + phi_i))`), the hull by [`hull_edges`]; an
/// acceleration on the polygon's boundary puts the zero-moment point
/// `c - (z/g) a` on the hull's boundary, 0.98 of it inside, 1.02 of it
/// outside (off-centre centre of mass, random non-polar placements).
#[test]
fn tip_safe_polygon_is_where_the_zmp_stays_in_the_hull() {
    use isocaster::capability::tipping::{Tipping, tip_safe_polygon};
    let mut rng = Rng(0x3141_5926_5358_9793);
    for _ in 0..60 {
        let p = random_caster(&mut rng);
        let n = 3 + (rng.uniform(0.0, 4.0) as usize).min(3);
        let betas: Vec<f64> = (0..n)
            .map(|i| TAU * i as f64 / n as f64 + rng.uniform(-0.3, 0.3))
            .collect();
        let phis: Vec<f64> = (0..n).map(|_| rng.uniform(0.0, TAU)).collect();
        let contacts = contact_points(&p, &betas, &phis);
        let edges = hull_edges(&contacts);
        // Signed distance to the hull: the smallest over its edges (inside > 0).
        let inside = |q: [f64; 2]| {
            edges
                .iter()
                .map(|(a, b)| {
                    let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
                    (ex * (q[1] - a[1]) - ey * (q[0] - a[0])) / ex.hypot(ey)
                })
                .fold(f64::INFINITY, f64::min)
        };
        let com = [rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05)];
        if inside(com) <= 1e-3 {
            continue;
        }
        let tip = Tipping {
            com,
            com_height: rng.uniform(0.15, 0.9),
            g: 9.81,
        };
        let poly = tip_safe_polygon(&p, &betas, &phis, &tip);
        assert_eq!(poly.len(), edges.len(), "one vertex per hull vertex");
        let zmp = |a: [f64; 2], s: f64| {
            let k = tip.com_height / tip.g * s;
            [com[0] - k * a[0], com[1] - k * a[1]]
        };
        for (i, v) in poly.iter().enumerate() {
            let w = poly[(i + 1) % poly.len()];
            for t in [0.0, 0.37, 0.81] {
                let a = [v[0] + t * (w[0] - v[0]), v[1] + t * (w[1] - v[1])];
                assert!(inside(zmp(a, 1.0)).abs() < 1e-12, "on the boundary");
                assert!(inside(zmp(a, 0.98)) > 0.0, "inside");
                assert!(inside(zmp(a, 1.02)) < 0.0, "outside");
            }
        }
    }
}

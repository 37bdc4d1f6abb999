//! SPEC 8 at a heading sample in `O(N^2)`, for any model's `Lambda_aug`.
//!
//! In the heading pattern every wheel has `beta_i + phi_i = a_k`, so by
//! (3.10) the `rho` and `phi` rows of every `B_J_i^-1` share their planar
//! parts, `(c, -s) / r` and `(-s, -c) / b` with `(c, s) = (cos a_k, sin a_k)`,
//! and differ only in their moment parts `h sin(phi_i) / r` and
//! `(b + h cos phi_i) / b`. The wrenches of the motors (SPEC 8) are then
//!
//! ```text
//! drive of wheel i:  w_i  = (P, z_i),   P = tau_rho (c, -s) / r + tau_phi,d (-s, -c) / b,
//!                                       z_i = tau_rho h sin(phi_i) / r + tau_phi,d (b + h cos phi_i) / b
//! steer of wheel i:  w'_i = (Q, z'_i),  Q = tau_phi,s (-s, -c) / b,
//!                                       z'_i = tau_phi,s (b + h cos phi_i) / b
//! ```
//!
//! with `[P, Q] = P_x Q_y - P_y Q_x = -tau_rho tau_phi,s / (r b)`.
//!
//! Work in wrench space: with `a = Lambda^-1 w`, the identity
//! `(M u) x (M v) = det(M) M^-T (u x v)` gives `a_j x a_l = det(Lambda^-1) Lambda (w_j x w_l)`
//! and `(a_j x a_l) . a_m = det(Lambda^-1) (w_j x w_l) . w_m`, so SPEC 8's ratios are
//! `d_jl / |(n_x, n_y)| = D_jl / |(Lambda m_jl)_xy|` with `m_jl = w_j x w_l`,
//! `D_jl = sum_m |m_jl . w_m|` (likewise `|(Lambda m)_z|` and `|u . Lambda m|`):
//! no inverse is needed. The pairs fall into three kinds:
//!
//! - two drives: `m = (z_l - z_j) (P_y, -P_x, 0)`, `D = |z_l - z_j| N |[P, Q]|`: every
//!   such pair has the normal `Lambda (P_y, -P_x, 0)` and the value
//!   `N |[P, Q]| / |(Lambda (P_y, -P_x, 0))_xy|`;
//! - two steers likewise, with `(-Q_y, Q_x, 0)`;
//! - drive `j`, steer `l`: `m = z'_l (P_y, -P_x, 0) + z_j (-Q_y, Q_x, 0) + [P, Q] e_z`
//!   and `D = |[P, Q]| (S_j + S'_l)`, `S_j = sum_m |z_m - z_j|`, `S'_l = sum_m |z'_m - z'_l|`.
//!
//! So `2 + N^2` candidate normals replace the `N (2N - 1)` pairs and the
//! `O(N^3)` sums. The two family values are taken even when every pair of a
//! family is parallel (all `z_i` equal): any normal's support bound is a
//! valid upper bound (see [`super`]), so the minimum stays exact. The
//! wrenches span `R^3` iff `[P, Q] != 0` and some `z_i` or `z'_i` differ.

use super::{SPAN_EPS, SampleCapability, Transmission};
use crate::linalg::Sym3;

/// Best `D / sqrt(q)` so far as `(D, q)`, from `+inf`.
#[derive(Clone, Copy)]
struct Best {
    d: f64,
    q: f64,
}

impl Best {
    #[inline(always)]
    fn offer(&mut self, d: f64, q: f64) {
        if d * d * self.q < self.d * self.d * q {
            self.d = d;
            self.q = q;
        }
    }

    fn value(self) -> f64 {
        if self.q > 0.0 {
            self.d / self.q.sqrt()
        } else {
            f64::INFINITY
        }
    }
}

/// The per-wheel moment parts at one heading sample, from `sin phi_i`,
/// `cos phi_i`: `z_i` (drive) and `z'_i` (steer) of the module doc.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Moments {
    pub drive: f64,
    pub steer: f64,
}

/// The moments `(z_i, z'_i)` of a wheel with `sin phi = s`, `cos phi = c`.
#[inline(always)]
pub(super) fn moments(s: f64, c: f64, h: f64, r: f64, b: f64, tr: &Transmission) -> Moments {
    let (t_rho, t_phi) = tr.drive_joint_torques();
    let t_s = tr.steer_joint_torque();
    let phi_row = (b + h * c) / b;
    Moments {
        drive: t_rho * h * s / r + t_phi * phi_row,
        steer: t_s * phi_row,
    }
}

/// The shared planar parts `(P, Q)` of the drive and steering wrenches at
/// the heading sample `(cos a, sin a) = (c, s)` (module doc):
/// `P = tau_rho (c, -s) / r + tau_phi,d (-s, -c) / b`, `Q = tau_phi,s (-s, -c) / b`.
#[inline(always)]
pub(super) fn planar_parts(
    (c, s): (f64, f64),
    r: f64,
    b: f64,
    tr: &Transmission,
) -> ([f64; 2], [f64; 2]) {
    let (t_rho, t_phi) = tr.drive_joint_torques();
    let t_s = tr.steer_joint_torque();
    (
        [
            t_rho * c / r - t_phi * s / b,
            -t_rho * s / r - t_phi * c / b,
        ],
        [-t_s * s / b, -t_s * c / b],
    )
}

/// SPEC 8's three values at the heading sample `a` with `(cos a, sin a) = (c, s)`,
/// for the kinetic energy matrix `lambda` (positive definite, not checked)
/// and the wheels' [`Moments`]; `linear_along` is along `(c, -s)`.
pub(super) fn sample(
    lambda: &Sym3,
    wheels: &[Moments],
    (c, s): (f64, f64),
    r: f64,
    b: f64,
    tr: &Transmission,
) -> SampleCapability {
    let n = wheels.len();
    let zero = SampleCapability {
        linear_min: 0.0,
        angular_min: 0.0,
        linear_along: Some(0.0),
    };
    let (p, q) = planar_parts((c, s), r, b, tr);
    let pq = p[0] * q[1] - p[1] * q[0];
    // Spread sums S_j, S'_l and the scale of the wrenches.
    let mut scale = p[0].abs().max(p[1].abs()).max(q[0].abs()).max(q[1].abs());
    let mut spread = 0.0_f64;
    for w in wheels {
        scale = scale.max(w.drive.abs()).max(w.steer.abs());
    }
    // S_j then S'_l, on the stack for up to 16 wheels.
    let mut stack = [0.0; 32];
    let mut heap = Vec::new();
    let sums: &mut [f64] = if n <= 16 {
        &mut stack[..2 * n]
    } else {
        heap.resize(2 * n, 0.0);
        &mut heap
    };
    for (j, wj) in wheels.iter().enumerate() {
        let (mut d, mut t) = (0.0, 0.0);
        for m in wheels {
            d += (m.drive - wj.drive).abs();
            t += (m.steer - wj.steer).abs();
        }
        sums[j] = d;
        sums[n + j] = t;
        spread = spread.max(d).max(t);
    }
    let (s_drive, s_steer) = sums.split_at(n);
    if !(pq.abs() > SPAN_EPS * scale * scale && spread > SPAN_EPS * scale) {
        return zero;
    }
    let apq = pq.abs();
    let u = [c, -s];
    let (mut lin, mut ang, mut alo) = (
        Best { d: 1.0, q: 0.0 },
        Best { d: 1.0, q: 0.0 },
        Best { d: 1.0, q: 0.0 },
    );
    let mut offer = |d: f64, v: [f64; 3]| {
        lin.offer(d, v[0] * v[0] + v[1] * v[1]);
        ang.offer(d, v[2] * v[2]);
        let nu = v[0] * u[0] + v[1] * u[1];
        alo.offer(d, nu * nu);
    };
    let a_vec = lambda.mul_vec([p[1], -p[0], 0.0]);
    let b_vec = lambda.mul_vec([-q[1], q[0], 0.0]);
    let c_vec = lambda.mul_vec([0.0, 0.0, pq]);
    let nn = n as f64 * apq;
    offer(nn, a_vec);
    offer(nn, b_vec);
    for (j, wj) in wheels.iter().enumerate() {
        let base = [
            wj.drive * b_vec[0] + c_vec[0],
            wj.drive * b_vec[1] + c_vec[1],
            wj.drive * b_vec[2] + c_vec[2],
        ];
        for (l, wl) in wheels.iter().enumerate() {
            let z = wl.steer;
            let v = [
                z * a_vec[0] + base[0],
                z * a_vec[1] + base[1],
                z * a_vec[2] + base[2],
            ];
            offer(apq * (s_drive[j] + s_steer[l]), v);
        }
    }
    SampleCapability {
        linear_min: lin.value(),
        angular_min: ang.value(),
        linear_along: Some(alo.value()),
    }
}

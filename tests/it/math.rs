//! Mathematical checks of the model (SPEC 1 and 2, thesis chapters 3–4).
//!
//! Every closed form of the library is compared with an independent route:
//! a numeric inverse (nalgebra), central finite differences of the positions
//! the Jacobians differentiate, the Christoffel symbols of `A`, the literal
//! `(J A^-1 J^T)^-1` of the operational-space matrices, and the Lemmas and
//! Theorem of thesis 4.2. Tolerances: 1e-12 relative for closed form vs
//! numeric, 1e-9 for the theorems, ~1e-8 absolute for central differences.
//!
//! Frames (thesis 3.1): {O} sits at the floor contact and stays parallel to
//! the world; the module's end-effector frame {E} is turned by `sigma + phi`
//! from {O}, so `E_R_O = Rot(-(sigma + phi))`; the base frame {B} is related to
//! {E} of wheel `i` by `B_R_E = Rot(-beta_i)`. Hence
//! `B_R_O = Rot(-(beta + sigma + phi))` and every operational quantity in {B}
//! is the frame-{O} one rotated by that angle on the `x, y` rows.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};

use isocaster::dynamics::{self, ANGULAR_JACOBIANS, LinkInertias};
use isocaster::kinematics;
use isocaster::linalg::Sym2;
use isocaster::model::{self, CasterParams};
use isocaster::objective::{self, Metric, ObjectiveConfig, Steering, Workspace};
use isocaster::opspace;
use nalgebra::{
    DMatrix, Matrix2, Matrix2x3, Matrix3, RowVector3, SymmetricEigen, Vector2, Vector3,
};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

use crate::golden::kappa;

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

/// Designs drawn from the ranges of thesis Table 4.1 (w: 0.05–0.2 m).
pub(crate) fn design() -> impl Strategy<Value = CasterParams> {
    (
        0.01..0.1f64,
        0.01..0.1f64,
        0.2..0.4f64,
        0.025..0.036f64,
        0.05..0.2f64,
        1.0..2.6f64,
        3.0..4.6f64,
        10.0..50.0f64,
    )
        .prop_map(|(b, r, h, t, w, m1, m2, m3)| CasterParams {
            b,
            r,
            h,
            t,
            w,
            m1,
            m2,
            m3,
        })
}

fn angle() -> impl Strategy<Value = f64> {
    -TAU..TAU
}

/// `cases` per property (`PROPTEST_CASES` overrides it, for stress runs);
/// failures are persisted under `proptest-regressions/`.
fn config(cases: u32) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    ProptestConfig {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/math.txt",
        ))),
        ..ProptestConfig::default()
    }
}

/// `||a - b||_F / ||b||_F` over the column-major entries.
fn rel(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let num: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum();
    let den: f64 = b.iter().map(|y| y * y).sum();
    (num / den).sqrt()
}

fn rel_scalar(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The plane rotation by `theta`, `[[c, -s], [s, c]]`.
fn rot2(theta: f64) -> Matrix2<f64> {
    let (s, c) = theta.sin_cos();
    Matrix2::new(c, -s, s, c)
}

/// `blockdiag(Rot(theta), 1)`.
fn rot3(theta: f64) -> Matrix3<f64> {
    let (s, c) = theta.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Sorted eigenvalues of a symmetric matrix (nalgebra's iterative solver).
fn eig2(m: &Matrix2<f64>) -> [f64; 2] {
    let e = SymmetricEigen::new(*m).eigenvalues;
    let (a, b) = (e[0], e[1]);
    if a <= b { [a, b] } else { [b, a] }
}

fn eig3(m: &Matrix3<f64>) -> [f64; 3] {
    let mut e: Vec<f64> = SymmetricEigen::new(*m)
        .eigenvalues
        .iter()
        .copied()
        .collect();
    e.sort_by(f64::total_cmp);
    [e[0], e[1], e[2]]
}

fn kappa2(m: &Matrix2<f64>) -> f64 {
    let e = eig2(m);
    e[1] / e[0]
}

fn kappa3(m: &Matrix3<f64>) -> f64 {
    let e = eig3(m);
    e[2] / e[0]
}

/// Thesis (3.1) with the rolling travel `d` free, plus the orientation:
/// `(d c_s + h c_(s+p), d s_s + h s_(s+p), s + p)`.
fn end_effector(p: &CasterParams, sigma: f64, d: f64, phi: f64) -> Vector3<f64> {
    Vector3::new(
        d * sigma.cos() + p.h * (sigma + phi).cos(),
        d * sigma.sin() + p.h * (sigma + phi).sin(),
        sigma + phi,
    )
}

/// Centres of mass of the three links (thesis 4.1), `d = r rho`.
fn com_positions(p: &CasterParams, sigma: f64, d: f64, phi: f64) -> [Vector2<f64>; 3] {
    let u = Vector2::new(sigma.cos(), sigma.sin());
    let v = Vector2::new((sigma + phi).cos(), (sigma + phi).sin());
    [p.r * u, d * u, d * u + 0.5 * p.h * v]
}

/// Central difference step for positions (values O(0.1–1)).
const FD_STEP: f64 = 1e-6;
/// Absolute tolerance of a central difference of such positions: truncation
/// `e^2 f''' / 6 ~ 1e-13`, rounding `eps |f| / e ~ 1e-10`.
const FD_TOL: f64 = 1e-8;

/// Jacobian of `f(sigma, d, phi)` by central differences, in the thesis's
/// convention: the `sigma` and `phi` columns with `d` held at `b`, the `rho`
/// column as `d/d rho` of `f(sigma, r rho, phi)`.
fn fd_jacobian<const R: usize>(
    p: &CasterParams,
    sigma: f64,
    phi: f64,
    f: impl Fn(f64, f64, f64) -> [f64; R],
) -> [[f64; 3]; R] {
    let e = FD_STEP;
    let rho0 = p.b / p.r;
    let diff = |plus: [f64; R], minus: [f64; R]| {
        let mut out = [0.0; R];
        for i in 0..R {
            out[i] = (plus[i] - minus[i]) / (2.0 * e);
        }
        out
    };
    let c_sigma = diff(f(sigma + e, p.b, phi), f(sigma - e, p.b, phi));
    let c_rho = diff(
        f(sigma, p.r * (rho0 + e), phi),
        f(sigma, p.r * (rho0 - e), phi),
    );
    let c_phi = diff(f(sigma, p.b, phi + e), f(sigma, p.b, phi - e));
    let mut j = [[0.0; 3]; R];
    for i in 0..R {
        j[i] = [c_sigma[i], c_rho[i], c_phi[i]];
    }
    j
}

/// `(M^-1)` by nalgebra's LU, panicking on singularity.
fn inv3(m: &Matrix3<f64>) -> Matrix3<f64> {
    m.try_inverse().expect("invertible")
}

/// The literal operational-space matrix (thesis 4.8): `(J A^-1 J^T)^-1`.
fn lambda_literal(j: &Matrix3<f64>, a: &Matrix3<f64>) -> Matrix3<f64> {
    inv3(&(j * inv3(a) * j.transpose()))
}

/// The literal translational matrix (4.13) from the 3x3 Jacobian's top rows.
fn lambda_v_literal(j: &Matrix3<f64>, a: &Matrix3<f64>) -> Matrix2<f64> {
    let jv: Matrix2x3<f64> = j.fixed_view::<2, 3>(0, 0).into_owned();
    (jv * inv3(a) * jv.transpose())
        .try_inverse()
        .expect("invertible")
}

/// Christoffel symbols of the first kind of `A(phi)` (thesis 4.3),
/// `gamma[i][j][k] = b_{i,jk} = (dA_ij/dq_k + dA_ik/dq_j - dA_jk/dq_i) / 2`,
/// with `dA/dq` by central differences (`A` depends on `q_3 = phi` alone).
fn christoffel_fd(p: &CasterParams, phi: f64) -> [[[f64; 3]; 3]; 3] {
    let e = 1e-5;
    let da_dphi =
        (dynamics::joint_inertia(p, phi + e) - dynamics::joint_inertia(p, phi - e)) / (2.0 * e);
    let da = |i: usize, j: usize, k: usize| if k == 2 { da_dphi[(i, j)] } else { 0.0 };
    let mut g = [[[0.0; 3]; 3]; 3];
    for (i, gi) in g.iter_mut().enumerate() {
        for (j, gij) in gi.iter_mut().enumerate() {
            for (k, gijk) in gij.iter_mut().enumerate() {
                *gijk = 0.5 * (da(i, j, k) + da(i, k, j) - da(j, k, i));
            }
        }
    }
    g
}

/// The independent (literal nalgebra) value of the sampled metric.
fn kappa_literal(p: &CasterParams, betas: &[f64], cfg: &ObjectiveConfig, a: f64) -> f64 {
    let mut lv = Matrix2::zeros();
    let mut l3 = Matrix3::zeros();
    for &beta in betas {
        let phi = match cfg.steering {
            Steering::Heading => a - beta,
            Steering::Common => a,
        };
        let j = kinematics::jacobian_b(p, beta, phi);
        let am = dynamics::joint_inertia(p, phi);
        lv += lambda_v_literal(&j, &am);
        l3 += lambda_literal(&j, &am);
    }
    match cfg.metric {
        Metric::TRANSLATIONAL => kappa2(&lv),
        Metric::FULL => {
            let l = cfg.characteristic_length.unwrap_or(p.h);
            let d = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 1.0 / l));
            kappa3(&(d * l3 * d))
        }
        Metric::LINEAR_ACCELERATION | Metric::ANGULAR_ACCELERATION => {
            unreachable!("not a condition-number metric")
        }
    }
}

fn cfg_of(metric: Metric, steering: Steering, samples: usize) -> ObjectiveConfig {
    ObjectiveConfig {
        metric,
        steering,
        samples,
        ..ObjectiveConfig::default()
    }
}

fn kappas_of(p: &CasterParams, betas: &[f64], cfg: &ObjectiveConfig) -> Vec<f64> {
    let mut ws = Workspace::new(cfg.samples);
    objective::evaluate(p, betas, cfg, &mut ws);
    ws.kappas().to_vec()
}

// ---------------------------------------------------------------------------
// Kinematics (thesis 3.1–3.2)
// ---------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(256))]

    /// (3.10) and (3.11) against nalgebra's inverse of (3.9).
    #[test]
    fn inverse_jacobian_matches_numeric_inverse(p in design(), beta in angle(), phi in angle()) {
        let j = kinematics::jacobian_b(&p, beta, phi);
        let numeric = inv3(&j);
        let closed = kinematics::jacobian_b_inverse(&p, beta, phi);
        let e = rel(closed.as_slice(), numeric.as_slice());
        prop_assert!(e <= 1e-12, "(3.10) vs numeric inverse: rel err {e:e}");
        let e = rel((closed * j).as_slice(), Matrix3::<f64>::identity().as_slice());
        prop_assert!(e <= 1e-12, "(3.10) * (3.9) != I: {e:e}");

        let bar = kinematics::actuated_inverse(&p, beta, phi);
        let rows: Matrix2x3<f64> = numeric.fixed_view::<2, 3>(1, 0).into_owned();
        let e = rel(bar.as_slice(), rows.as_slice());
        prop_assert!(e <= 1e-12, "(3.11) vs rows rho, phi of the numeric inverse: {e:e}");

        // (3.12): the joint rates of a twist.
        let twist = [0.3, -0.7, 1.1];
        let q = kinematics::joint_rates(&p, beta, phi, &twist);
        let expect = rows * Vector3::from(twist);
        prop_assert!(rel(&q, expect.as_slice()) <= 1e-12);
    }

    /// (3.15): `J_LPI Jaug^-1 = I` for N = 2..6 arbitrary placements and
    /// steering angles. `J_LPI` is formed from the normal equations, so its
    /// error grows with `kappa(Jaug^-1)^2` (observed <= 0.6 kappa^2 eps).
    #[test]
    fn left_pseudo_inverse_is_a_left_inverse(
        p in design(),
        angles in prop::collection::vec((0.0..TAU, angle()), 2..=6),
        twist in prop::array::uniform3(-2.0..2.0f64),
    ) {
        let (betas, phis): (Vec<f64>, Vec<f64>) = angles.into_iter().unzip();
        let aug = kinematics::augmented_inverse(&p, &betas, &phis);
        prop_assert_eq!(aug.shape(), (2 * betas.len(), 3));
        for (i, (&b, &f)) in betas.iter().zip(&phis).enumerate() {
            let bar = kinematics::actuated_inverse(&p, b, f);
            let block = aug.view((2 * i, 0), (2, 3)).clone_owned();
            prop_assert_eq!(block.as_slice(), bar.as_slice());
        }
        let lpi = kinematics::left_pseudo_inverse(&p, &betas, &phis).expect("full rank");
        prop_assert_eq!(lpi.shape(), (3, 2 * betas.len()));
        let cond = kinematics::condition_number(&aug);
        let tol = (4.0 * cond * cond * f64::EPSILON).max(1e-12);
        let e = (&lpi * &aug - DMatrix::<f64>::identity(3, 3)).norm();
        prop_assert!(e <= tol, "J_LPI Jaug^-1 - I = {e:e} (cond {cond:e}, tol {tol:e})");
        // Forward kinematics recovers the twist from the wheels' joint rates (3.14, 3.16).
        let x = nalgebra::DVector::from_column_slice(&twist);
        let back = &lpi * (&aug * &x);
        prop_assert!((back - &x).norm() <= tol * (1.0 + x.norm()));
    }

    /// (3.17): `Jbar^-1 J_RPI = I` (2x2), and `J_RPI` is the Moore–Penrose
    /// pseudo-inverse: `J_RPI Jbar^-1` is a symmetric projector and the columns
    /// of `J_RPI` lie in the row space of `Jbar^-1` (orthogonal to its null
    /// vector). (nalgebra's SVD pseudo-inverse is not used as the reference:
    /// it is off by up to 4e-9 relative in small entries, e.g. b 0.01,
    /// r 0.0505, h 0.2, phi ~ 2 pi, where the normal-equation form is exact to 1e-16.)
    #[test]
    fn right_pseudo_inverse_is_a_right_inverse(p in design(), beta in angle(), phi in angle()) {
        let bar = kinematics::actuated_inverse(&p, beta, phi);
        let rpi = kinematics::right_pseudo_inverse(&p, beta, phi);
        let e = rel((bar * rpi).as_slice(), Matrix2::<f64>::identity().as_slice());
        prop_assert!(e <= 1e-12, "Jbar^-1 J_RPI - I: {e:e}");
        let proj = rpi * bar;
        let e = rel(proj.as_slice(), proj.transpose().as_slice());
        prop_assert!(e <= 1e-12, "J_RPI Jbar^-1 not symmetric: {e:e}");
        let e = rel((proj * proj).as_slice(), proj.as_slice());
        prop_assert!(e <= 1e-12, "J_RPI Jbar^-1 not idempotent: {e:e}");
        let r0: Vector3<f64> = bar.row(0).transpose();
        let r1: Vector3<f64> = bar.row(1).transpose();
        let null = r0.cross(&r1).normalize();
        let leak = (null.transpose() * rpi).amax() / rpi.amax();
        prop_assert!(leak <= 1e-12, "J_RPI leaves the row space: {leak:e}");
    }

    /// (3.3): every column of `O_J` is the central difference of (3.1) and of
    /// `theta = sigma + phi`, with `d` held at `b` for the sigma and phi
    /// columns and `d = r rho` for the rho column.
    #[test]
    fn jacobian_o_matches_finite_differences(p in design(), sigma in angle(), phi in angle()) {
        let fd = fd_jacobian(&p, sigma, phi, |s, d, f| {
            let x = end_effector(&p, s, d, f);
            [x[0], x[1], x[2]]
        });
        let j = kinematics::jacobian_o(&p, sigma, phi);
        for (i, row) in fd.iter().enumerate() {
            for (k, &v) in row.iter().enumerate() {
                prop_assert!((j[(i, k)] - v).abs() <= FD_TOL,
                    "O_J[{i}][{k}] = {} vs FD {v}", j[(i, k)]);
            }
        }
    }

    /// (3.4)–(3.5): `E_J = E_R_O O_J` with `E_R_O = blockdiag(Rot(-(sigma+phi)), 1)`,
    /// for any sigma (so `E_J` is sigma-free).
    #[test]
    fn jacobian_e_is_rotated_jacobian_o(p in design(), sigma in angle(), phi in angle()) {
        let o = kinematics::jacobian_o(&p, sigma, phi);
        let e_j = kinematics::jacobian_e(&p, phi);
        let rotated = rot3(-(sigma + phi)) * o;
        let e = rel(rotated.as_slice(), e_j.as_slice());
        prop_assert!(e <= 1e-12, "E_R_O O_J vs E_J: {e:e}");
    }

    /// (3.8)–(3.9): `B_J = B_R_E E_J` with `B_R_E = blockdiag(Rot(-beta), 1)`,
    /// hence `B_J = blockdiag(Rot(-(beta+sigma+phi)), 1) O_J`; and the steering
    /// axis `p = h (-c_beta, s_beta)` (SPEC 1) is the point the base turns
    /// about when only phi moves.
    #[test]
    fn jacobian_b_is_rotated_jacobian_e(p in design(), beta in angle(), sigma in angle(), phi in angle()) {
        let t = kinematics::rotation_b_e(beta);
        let e = rel(t.as_slice(), rot3(-beta).as_slice());
        prop_assert!(e <= 1e-15, "rotation_b_e is not Rot(-beta): {e:e}");
        let b_j = kinematics::jacobian_b(&p, beta, phi);
        let e = rel((t * kinematics::jacobian_e(&p, phi)).as_slice(), b_j.as_slice());
        prop_assert!(e <= 1e-12, "B_R_E E_J vs B_J: {e:e}");
        let from_o = rot3(-(beta + sigma + phi)) * kinematics::jacobian_o(&p, sigma, phi);
        let e = rel(from_o.as_slice(), b_j.as_slice());
        prop_assert!(e <= 1e-12, "B_R_O O_J vs B_J: {e:e}");
        // phi_dot = 1 spins the base about the steering axis p: v(0) = z x (0 - p).
        let axis = model::steering_axis_position(p.h, beta);
        prop_assert!((b_j[(0, 2)] - axis[1]).abs() <= 1e-15);
        prop_assert!((b_j[(1, 2)] + axis[0]).abs() <= 1e-15);
    }

    /// (3.19)–(3.21): the velocity ellipse's semi-axes are the square roots of
    /// the eigenvalues of `Jv Jv^T` (`Jv` the translational rows of J_RPI, built
    /// here literally), along its eigenvectors; they are the singular values of `Jv`.
    #[test]
    fn velocity_ellipse_is_eigen_decomposition(p in design(), beta in angle(), phi in angle()) {
        let bar = kinematics::actuated_inverse(&p, beta, phi);
        let rpi = bar.transpose() * (bar * bar.transpose()).try_inverse().expect("rank 2");
        let jv: Matrix2<f64> = rpi.fixed_view::<2, 2>(0, 0).into_owned();
        let m = jv * jv.transpose();
        let ev = eig2(&m);
        let ell = kinematics::velocity_ellipse(&p, beta, phi);
        prop_assert!(ell.lengths[0] >= ell.lengths[1]);
        prop_assert!(rel_scalar(ell.lengths[0], ev[1].sqrt()) <= 1e-12);
        prop_assert!(rel_scalar(ell.lengths[1], ev[0].sqrt()) <= 1e-12);
        let sv = jv.singular_values();
        prop_assert!(rel_scalar(ell.lengths[0], sv.max()) <= 1e-12);
        prop_assert!(rel_scalar(ell.lengths[1], sv.min()) <= 1e-12);
        for (axis, len) in ell.axes.iter().zip(ell.lengths) {
            let v = Vector2::new(axis[0], axis[1]);
            prop_assert!((v.norm() - 1.0).abs() <= 1e-12);
            prop_assert!((m * v - len * len * v).norm() <= 1e-12 * m.norm());
        }
        let (a0, a1) = (ell.axes[0], ell.axes[1]);
        prop_assert!((a0[0] * a1[0] + a0[1] * a1[1]).abs() <= 1e-12);
    }
}

// ---------------------------------------------------------------------------
// Dynamics (thesis 4.1)
// ---------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(256))]

    /// (4.2): `A = sum m_i Jv_i^T Jv_i + Jw_i^T I_i Jw_i` from the COM and
    /// angular Jacobians and the link inertias (4.10–4.12); sigma-free,
    /// symmetric positive definite, and equal to the SPEC's entries.
    #[test]
    fn joint_inertia_is_sum_over_links(p in design(), sigma in angle(), phi in angle()) {
        let li = LinkInertias::of(&p);
        prop_assert!(rel_scalar(li.i1, p.m1 * (3.0 * p.r * p.r + p.t * p.t) / 12.0) <= 1e-15);
        prop_assert!(rel_scalar(li.i2, p.m2 * (4.0 * p.b * p.b + p.r * p.r) / 12.0) <= 1e-15);
        prop_assert!(rel_scalar(li.i3, p.m3 * (4.0 * p.h * p.h + p.w * p.w) / 12.0) <= 1e-15);

        let jv = dynamics::com_jacobians(&p, sigma, phi);
        let masses = [p.m1, p.m2, p.m3];
        let inertias = [li.i1, li.i2, li.i3];
        let mut built = Matrix3::zeros();
        for i in 0..3 {
            let jw = RowVector3::from(ANGULAR_JACOBIANS[i]);
            built += masses[i] * jv[i].transpose() * jv[i] + inertias[i] * jw.transpose() * jw;
        }
        let a = dynamics::joint_inertia(&p, phi);
        let e = rel(a.as_slice(), built.as_slice());
        prop_assert!(e <= 1e-12, "A(phi) vs sum over links at sigma {sigma}: {e:e}");

        // The SPEC's entries, literally.
        let (s, c) = phi.sin_cos();
        let (b, r, h, m1, m2, m3) = (p.b, p.r, p.h, p.m1, p.m2, p.m3);
        let a11 = li.i1 + li.i2 + li.i3 + m1 * r * r + (m2 + m3) * b * b + m3 * h * h / 4.0 + m3 * h * b * c;
        let a22 = r * r * (m2 + m3);
        let a33 = li.i3 + m3 * h * h / 4.0;
        let a12 = -m3 * r * h * s / 2.0;
        let a13 = li.i3 + m3 * h * h / 4.0 + m3 * h * b * c / 2.0;
        let spec = Matrix3::new(a11, a12, a13, a12, a22, a12, a13, a12, a33);
        prop_assert!(rel(a.as_slice(), spec.as_slice()) <= 1e-14);

        prop_assert_eq!(a, a.transpose());
        prop_assert!(a.cholesky().is_some(), "A not positive definite");
        prop_assert!(eig3(&a)[0] > 0.0);
    }

    /// (4.1): the COM Jacobians are the central differences of the COM
    /// positions (d held at b for sigma and phi, d = r rho for rho).
    #[test]
    fn com_jacobians_match_finite_differences(p in design(), sigma in angle(), phi in angle()) {
        let jv = dynamics::com_jacobians(&p, sigma, phi);
        for (link, j) in jv.iter().enumerate() {
            let fd = fd_jacobian(&p, sigma, phi, |s, d, f| {
                let c = com_positions(&p, s, d, f)[link];
                [c[0], c[1]]
            });
            for (i, row) in fd.iter().enumerate() {
                for (k, &v) in row.iter().enumerate() {
                    prop_assert!((j[(i, k)] - v).abs() <= FD_TOL,
                        "Jv{}[{i}][{k}] = {} vs FD {v}", link + 1, j[(i, k)]);
                }
            }
        }
    }

    /// (4.3)–(4.5): B and C are the Christoffel symbols of A (by central
    /// differences): `B[i][(j,k)] = 2 b_{i,jk}` for the pairs (sr, sp, rp),
    /// `C[i][j] = b_{i,jj}`; `bias_forces = sum_jk b_{i,jk} qd_j qd_k`, and equals
    /// the Lagrangian `dA/dt qd - (1/2) d/dq (qd^T A qd)` at zero acceleration.
    #[test]
    fn coriolis_and_centrifugal_are_christoffel_symbols(
        p in design(),
        phi in angle(),
        qd in prop::array::uniform3(-3.0..3.0f64),
    ) {
        let g = christoffel_fd(&p, phi);
        let tol = 1e-7 * p.m3 * p.h * (p.b + p.r);
        let bm = dynamics::coriolis(&p, phi);
        let cm = dynamics::centrifugal(&p, phi);
        let pairs = [(0, 1), (0, 2), (1, 2)];
        for i in 0..3 {
            for (col, &(j, k)) in pairs.iter().enumerate() {
                prop_assert!((bm[(i, col)] - 2.0 * g[i][j][k]).abs() <= tol,
                    "B[{i}][{col}] = {} vs 2 b_({i},{j}{k}) = {}", bm[(i, col)], 2.0 * g[i][j][k]);
            }
            for j in 0..3 {
                prop_assert!((cm[(i, j)] - g[i][j][j]).abs() <= tol,
                    "C[{i}][{j}] = {} vs b_({i},{j}{j}) = {}", cm[(i, j)], g[i][j][j]);
            }
        }
        let qd = Vector3::from(qd);
        let bias = dynamics::bias_forces(&p, phi, &qd);
        let mut direct = Vector3::zeros();
        for i in 0..3 {
            for j in 0..3 {
                for k in 0..3 {
                    direct[i] += g[i][j][k] * qd[j] * qd[k];
                }
            }
        }
        let scale = tol * qd.norm_squared().max(1.0);
        prop_assert!((bias - direct).amax() <= scale, "b(q, qd) {bias} vs Christoffel {direct}");
        // Lagrange: d/dt(A qd) - dT/dq with qdd = 0.
        let e = 1e-5;
        let da = (dynamics::joint_inertia(&p, phi + e) - dynamics::joint_inertia(&p, phi - e)) / (2.0 * e);
        let lagrange = da * qd * qd[2] - Vector3::new(0.0, 0.0, 0.5 * (qd.transpose() * da * qd)[0]);
        prop_assert!((bias - lagrange).amax() <= scale, "b(q, qd) {bias} vs Lagrange {lagrange}");
    }
}

// ---------------------------------------------------------------------------
// Operational space (thesis 4.8–4.21)
// ---------------------------------------------------------------------------

/// Thesis (4.17), the printed closed form of `Lambda_w` (the leading 1/4
/// multiplies the whole quotient).
fn lambda_w_thesis(p: &CasterParams, phi: f64) -> f64 {
    let li = LinkInertias::of(p);
    let (i1, i2, i3) = (li.i1, li.i2, li.i3);
    let (m1, m2, m3, b, r, h) = (p.m1, p.m2, p.m3, p.b, p.r, p.h);
    let c = phi.cos();
    let k = i1 + i2 + m1 * r * r;
    let num = k * m3 * m3 * h * h * c * c
        + (m2 * m2 * m3 + m2 * m3 * m3) * b * b * h * h
        + 8.0 * m2 * b * b * m3 * i3
        + k * m2 * m3 * h * h
        + 4.0 * m1 * r * r * (m2 + m3) * i3
        + 4.0 * (i1 * m3 + i2 * m2) * i3
        + 4.0 * (i2 * m3 + i1 * m2) * i3
        + 4.0 * (m3 * m3 + m2 * m2) * b * b * i3;
    let den = (m2 + m3) * ((m2 + m3) * b * b + m1 * r * r + i2 + i1);
    0.25 * num / den
}

proptest! {
    #![proptest_config(config(256))]

    /// (4.8) in {B} against the literal `(B_J A^-1 B_J^T)^-1`, and against the
    /// frame-{O} matrix `Lambda_O = (O_J A^-1 O_J^T)^-1` of (3.3) rotated into
    /// {B}: `Lambda_B = T Lambda_O T^T`, `T = blockdiag(Rot(-(beta+sigma+phi)), 1)`
    /// (also `Lambda_E = Lambda_B(beta = 0)` with `T = Rot(-(sigma+phi))`).
    /// Eigenvalues and kappa do not depend on sigma or beta.
    #[test]
    fn lambda_is_frame_consistent(p in design(), beta in angle(), sigma in angle(), phi in angle()) {
        let a = dynamics::joint_inertia(&p, phi);
        let lb = opspace::lambda(&p, beta, phi);
        let lit = lambda_literal(&kinematics::jacobian_b(&p, beta, phi), &a);
        let e = rel(lb.as_slice(), lit.as_slice());
        prop_assert!(e <= 1e-12, "lambda vs literal (B_J A^-1 B_J^T)^-1: {e:e}");
        prop_assert!(rel(lb.as_slice(), lb.transpose().as_slice()) <= 1e-15);

        let lo = lambda_literal(&kinematics::jacobian_o(&p, sigma, phi), &a);
        let t = rot3(-(beta + sigma + phi));
        let e = rel((t * lo * t.transpose()).as_slice(), lb.as_slice());
        prop_assert!(e <= 1e-12, "T Lambda_O T^T vs Lambda_B: {e:e}");
        let te = rot3(-(sigma + phi));
        let le = opspace::lambda(&p, 0.0, phi);
        let e = rel((te * lo * te.transpose()).as_slice(), le.as_slice());
        prop_assert!(e <= 1e-12, "E_R_O Lambda_O O_R_E vs Lambda_E: {e:e}");
        prop_assert!((lo[(2, 2)] - lb[(2, 2)]).abs() <= 1e-12 * lb.norm());

        let (eo, eb) = (eig3(&lo), eig3(&lb));
        for k in 0..3 {
            prop_assert!((eo[k] - eb[k]).abs() <= 1e-12 * eb[2], "eigenvalue {k}: {} vs {}", eo[k], eb[k]);
        }
        prop_assert!(rel_scalar(kappa3(&lo), kappa3(&lb)) <= 1e-10);

        // The translational block likewise, with Rot(-(beta+sigma+phi)).
        let lvo = lambda_v_literal(&kinematics::jacobian_o(&p, sigma, phi), &a);
        let lvb = opspace::lambda_v(&p, beta, phi);
        let r = rot2(-(beta + sigma + phi));
        let e = rel((r * lvo * r.transpose()).as_slice(), lvb.as_slice());
        prop_assert!(e <= 1e-12, "Rot Lambda_v,O Rot^T vs Lambda_v,B: {e:e}");
        let (eo, eb) = (eig2(&lvo), eig2(&lvb));
        prop_assert!((eo[0] - eb[0]).abs() <= 1e-12 * eb[1]);
        prop_assert!((eo[1] - eb[1]).abs() <= 1e-12 * eb[1]);
        prop_assert!(rel_scalar(kappa2(&lvo), Sym2::from_matrix(&lvb).kappa()) <= 1e-11);
    }

    /// (4.13), (4.14), (4.17): `lambda_v = (Jv A^-1 Jv^T)^-1`,
    /// `lambda_w = (Jw A^-1 Jw^T)^-1` with `Jw = [1 0 1]` (beta-free), the
    /// thesis's printed closed form of `Lambda_w`, and the augmented sums (4.9, 4.19, 4.20).
    #[test]
    fn lambda_v_and_lambda_w_are_literal(
        p in design(),
        angles in prop::collection::vec((angle(), angle()), 1..=5),
    ) {
        let (beta, phi) = angles[0];
        let a = dynamics::joint_inertia(&p, phi);
        let j = kinematics::jacobian_b(&p, beta, phi);
        let lv = opspace::lambda_v(&p, beta, phi);
        let e = rel(lv.as_slice(), lambda_v_literal(&j, &a).as_slice());
        prop_assert!(e <= 1e-12, "lambda_v vs literal: {e:e}");
        let jw = RowVector3::new(1.0, 0.0, 1.0);
        prop_assert_eq!(RowVector3::from(j.row(2)), jw);
        let lw_lit = 1.0 / (jw * inv3(&a) * jw.transpose())[0];
        let lw = opspace::lambda_w(&p, phi);
        prop_assert!(rel_scalar(lw, lw_lit) <= 1e-12, "lambda_w {lw} vs literal {lw_lit}");
        prop_assert!(rel_scalar(lw, lambda_w_thesis(&p, phi)) <= 1e-12,
            "lambda_w {lw} vs thesis (4.17) {}", lambda_w_thesis(&p, phi));

        let (betas, phis): (Vec<f64>, Vec<f64>) = angles.iter().copied().unzip();
        let mut l3 = Matrix3::zeros();
        let mut l2 = Matrix2::zeros();
        let mut lw_sum = 0.0;
        for (&b, &f) in betas.iter().zip(&phis) {
            let jb = kinematics::jacobian_b(&p, b, f);
            let af = dynamics::joint_inertia(&p, f);
            l3 += lambda_literal(&jb, &af);
            l2 += lambda_v_literal(&jb, &af);
            lw_sum += 1.0 / (jw * inv3(&af) * jw.transpose())[0];
        }
        prop_assert!(rel(opspace::lambda_aug(&p, &betas, &phis).as_slice(), l3.as_slice()) <= 1e-12);
        prop_assert!(rel(opspace::lambda_v_aug(&p, &betas, &phis).as_slice(), l2.as_slice()) <= 1e-12);
        prop_assert!(rel_scalar(opspace::lambda_w_aug(&p, &phis), lw_sum) <= 1e-12);
    }

    /// (4.21): the inertia ellipse's axes are the eigenvectors of Lambda_v,
    /// of length `1/sqrt(lambda)`, major axis first (smallest eigenvalue).
    #[test]
    fn inertia_ellipse_is_eigen_decomposition(
        p in design(),
        angles in prop::collection::vec((angle(), angle()), 1..=4),
    ) {
        let (betas, phis): (Vec<f64>, Vec<f64>) = angles.into_iter().unzip();
        let l = opspace::lambda_v_aug(&p, &betas, &phis);
        let ell = opspace::inertia_ellipse(&l);
        let ev = eig2(&l);
        prop_assert!(ell.lengths[0] >= ell.lengths[1]);
        prop_assert!(rel_scalar(ell.lengths[0], 1.0 / ev[0].sqrt()) <= 1e-12);
        prop_assert!(rel_scalar(ell.lengths[1], 1.0 / ev[1].sqrt()) <= 1e-12);
        prop_assert!(rel_scalar(ell.aspect(), kappa2(&l).sqrt()) <= 1e-11);
        for (axis, len) in ell.axes.iter().zip(ell.lengths) {
            let v = Vector2::new(axis[0], axis[1]);
            prop_assert!((v.norm() - 1.0).abs() <= 1e-12);
            prop_assert!((l * v - v / (len * len)).norm() <= 1e-12 * l.norm());
            // On the ellipse x^T Lambda x = 1.
            let x = len * v;
            prop_assert!(((x.transpose() * l * x)[0] - 1.0).abs() <= 1e-12);
        }
    }

    /// Symmetries of the single wheel (what the thesis's "0–90 equals 90–180"
    /// rests on): `Lambda^E(phi + pi) = Lambda^E(phi)` and
    /// `Lambda^E(-phi) = D1 Lambda^E(phi) D1`, `D1 = diag(-1, 1, 1)`; hence
    /// `kappa(Lambda_v)(phi) = kappa(-phi) = kappa(pi - phi) = kappa(phi + pi)`.
    #[test]
    fn single_wheel_symmetries(p in design(), phi in angle()) {
        let l = opspace::lambda(&p, 0.0, phi);
        let lpi = opspace::lambda(&p, 0.0, phi + PI);
        let e = rel(lpi.as_slice(), l.as_slice());
        prop_assert!(e <= 1e-12, "Lambda^E(phi+pi) vs Lambda^E(phi): {e:e}");
        let d1 = Matrix3::from_diagonal(&Vector3::new(-1.0, 1.0, 1.0));
        let lm = opspace::lambda(&p, 0.0, -phi);
        let e = rel(lm.as_slice(), (d1 * l * d1).as_slice());
        prop_assert!(e <= 1e-12, "Lambda^E(-phi) vs D1 Lambda^E(phi) D1: {e:e}");
        let k = |f: f64| Sym2::from_matrix(&opspace::lambda_v(&p, 0.0, f)).kappa();
        let k0 = k(phi);
        prop_assert!(k0 > 1.0);
        for other in [-phi, PI - phi, phi + PI] {
            prop_assert!(rel_scalar(k(other), k0) <= 1e-11, "kappa({other}) = {} vs kappa({phi}) = {k0}", k(other));
        }
    }
}

// ---------------------------------------------------------------------------
// Lemmas 1–2 (thesis 4.22–4.26)
// ---------------------------------------------------------------------------

#[test]
fn lemma_examples() {
    let a = Sym2 {
        xx: 5.44,
        xy: 1.92,
        yy: 6.56,
    };
    let close = |(lo, hi): (f64, f64), (elo, ehi): (f64, f64)| {
        assert!(
            (lo - elo).abs() <= 1e-12 * ehi && (hi - ehi).abs() <= 1e-12 * ehi,
            "eigenvalues ({lo}, {hi}), expected ({elo}, {ehi})"
        );
    };
    close(a.eigenvalues(), (4.0, 8.0));
    close(a.add(&a.rotated(0.0)).eigenvalues(), (8.0, 16.0));
    close(a.add(&a.rotated(PI)).eigenvalues(), (8.0, 16.0));
    close(a.add(&a.rotated(FRAC_PI_2)).eigenvalues(), (12.0, 12.0));
    // The thesis's three-fold example uses 0, 2pi/3, -2pi/3.
    let three = a.add(&a.rotated(TAU / 3.0)).add(&a.rotated(-TAU / 3.0));
    close(three.eigenvalues(), (18.0, 18.0));
    for n in 3..=8 {
        let sum = (1..n).fold(a, |s, i| s.add(&a.rotated(TAU * i as f64 / n as f64)));
        let e = 6.0 * n as f64;
        close(sum.eigenvalues(), (e, e));
    }
    // kappa and rotated() agree with nalgebra.
    assert!((a.kappa() - 2.0).abs() <= 1e-12);
    let m = a.to_matrix();
    for theta in [0.3, -1.2, 2.5] {
        let r = rot2(theta);
        let lit = r * m * r.transpose();
        assert!(rel(a.rotated(theta).to_matrix().as_slice(), lit.as_slice()) <= 1e-15);
    }
}

fn sym2() -> impl Strategy<Value = Sym2> {
    (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(xx, xy, yy)| Sym2 { xx, xy, yy })
}

proptest! {
    #![proptest_config(config(256))]

    /// Lemma 1: (4.22) for any symmetric A and B = R A R^T, for k = min and
    /// max; (4.23)–(4.24) at 0 and pi; (4.25) at +-pi/2. The closed-form
    /// eigenvalues of Sym2 agree with nalgebra's.
    #[test]
    fn lemma_1(a in sym2(), theta in angle()) {
        let scale = 1e-12 * (a.xx.abs() + a.yy.abs() + a.xy.abs() + 1.0);
        let (alo, ahi) = a.eigenvalues();
        let ne = eig2(&a.to_matrix());
        prop_assert!((alo - ne[0]).abs() <= scale && (ahi - ne[1]).abs() <= scale);
        let b = a.rotated(theta);
        let (blo, bhi) = b.eigenvalues();
        let (slo, shi) = a.add(&b).eigenvalues();
        for (ak, sk) in [(alo, slo), (ahi, shi)] {
            prop_assert!(ak + blo <= sk + scale, "lower bound: {ak} + {blo} > {sk}");
            prop_assert!(sk <= ak + bhi + scale, "upper bound: {sk} > {ak} + {bhi}");
        }
        for t in [0.0, PI, -PI] {
            let (lo, hi) = a.add(&a.rotated(t)).eigenvalues();
            prop_assert!((lo - 2.0 * alo).abs() <= 2.0 * scale && (hi - 2.0 * ahi).abs() <= 2.0 * scale);
        }
        for t in [FRAC_PI_2, -FRAC_PI_2] {
            let (lo, hi) = a.add(&a.rotated(t)).eigenvalues();
            let tr = alo + ahi;
            prop_assert!((lo - tr).abs() <= 2.0 * scale && (hi - tr).abs() <= 2.0 * scale);
        }
    }

    /// Lemma 2 (4.26): the polar sum of N >= 3 rotated copies (any common
    /// offset) has the double eigenvalue (N/2)(lambda_max + lambda_min).
    #[test]
    fn lemma_2(a in sym2(), n in 3usize..=12, offset in angle()) {
        let sum = (0..n).fold(Sym2::default(), |s, i| s.add(&a.rotated(offset + TAU * i as f64 / n as f64)));
        let (lo, hi) = sum.eigenvalues();
        let (alo, ahi) = a.eigenvalues();
        let expect = 0.5 * n as f64 * (alo + ahi);
        let tol = 1e-12 * n as f64 * (a.xx.abs() + a.yy.abs() + a.xy.abs() + 1.0);
        prop_assert!((lo - expect).abs() <= tol && (hi - expect).abs() <= tol,
            "({lo}, {hi}) vs {expect}");
    }
}

// ---------------------------------------------------------------------------
// The Dynamically Isotropic Configuration theorem
// ---------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(128))]

    /// N = 3..12 in polar symmetry (any common rotation), common steering,
    /// translational metric: kappa_k = 1 at every sample; likewise two wheels
    /// 90 degrees apart.
    #[test]
    fn dynamically_isotropic_configuration(
        p in design(),
        n in 3usize..=12,
        offset in 0.0..TAU,
        k in prop::sample::select(vec![1usize, 7, 36, 360]),
    ) {
        let cfg = cfg_of(Metric::TRANSLATIONAL, Steering::Common, k);
        for betas in [
            model::polar_angles(n),
            model::polar_angles(n).iter().map(|b| b + offset).collect(),
            vec![0.0, FRAC_PI_2],
            vec![offset, offset + FRAC_PI_2],
        ] {
            let kap = kappas_of(&p, &betas, &cfg);
            for (q, &x) in kap.iter().enumerate() {
                prop_assert!((x - 1.0).abs() <= 1e-9, "betas {betas:?}: kappa_{q} = {x}");
            }
        }
    }
}

/// Two wheels 180 degrees apart are not isotropic: `Lambda = 2 Lambda^E(a)`
/// (Lemma 1, 4.23–4.24), so kappa_k is the single wheel's; nor is the `full`
/// metric isotropic for two wheels at 90 degrees or three in polar symmetry
/// (the theorem is about 2x2 matrices).
#[test]
fn non_isotropic_configurations() {
    let p = CasterParams::thesis();
    let k = 360;
    let cfg = cfg_of(Metric::TRANSLATIONAL, Steering::Common, k);
    let kap = kappas_of(&p, &[0.0, PI], &cfg);
    let max = kap.iter().copied().fold(0.0, f64::max);
    assert!(max > 1.0 + 1e-3, "two wheels at 180 deg: kappa_max {max}");
    for (q, &x) in kap.iter().enumerate() {
        let single = Sym2::from_matrix(&opspace::lambda_v(&p, 0.0, cfg.angle(q))).kappa();
        assert!(
            rel_scalar(x, single) <= 1e-12,
            "sample {q}: {x} vs single wheel {single}"
        );
    }
    let full = cfg_of(Metric::FULL, Steering::Common, k);
    for betas in [vec![0.0, FRAC_PI_2], model::polar_angles(3)] {
        let kap = kappas_of(&p, &betas, &full);
        let max = kap.iter().copied().fold(0.0, f64::max);
        let min = kap.iter().copied().fold(f64::INFINITY, f64::min);
        assert!(
            min > 1.0 + 1e-3,
            "full metric, betas {betas:?}: kappa_min {min}"
        );
        assert!(max > 1.5, "full metric, betas {betas:?}: kappa_max {max}");
    }
}

// ---------------------------------------------------------------------------
// The fast objective
// ---------------------------------------------------------------------------

#[derive(Clone, Copy, Debug)]
enum Placement {
    Polar,
    PolarRotated,
    Random,
    RandomOnGrid,
}

fn placement_betas(kind: Placement, n: usize, k: usize, r: &[f64], grid: &[usize]) -> Vec<f64> {
    match kind {
        Placement::Polar => model::polar_angles(n),
        Placement::PolarRotated => model::polar_angles(n).iter().map(|b| b + r[0]).collect(),
        Placement::Random => r[..n].to_vec(),
        Placement::RandomOnGrid => grid[..n]
            .iter()
            .map(|&m| TAU * (m % k) as f64 / k as f64)
            .collect(),
    }
}

proptest! {
    #![proptest_config(config(192))]

    /// `evaluate` agrees with `kappa_reference` (and with an independent
    /// literal nalgebra computation) at every sample to 1e-10, for N = 2..8,
    /// polar / rotated polar / random / on-grid placements, both steering
    /// patterns, both metrics, K in {1, 7, 36, 360}; a workspace reused after
    /// another design and configuration gives the same result.
    #[test]
    fn fast_objective_matches_reference(
        p in design(),
        n in 2usize..=8,
        kind in prop::sample::select(vec![Placement::Polar, Placement::PolarRotated, Placement::Random, Placement::RandomOnGrid]),
        randoms in prop::collection::vec(0.0..TAU, 8),
        grid in prop::collection::vec(0usize..360, 8),
        k in prop::sample::select(vec![1usize, 7, 36, 360]),
        steering in prop::sample::select(vec![Steering::Heading, Steering::Common]),
        metric in prop::sample::select(vec![Metric::TRANSLATIONAL, Metric::FULL]),
        length in prop::option::of(0.05..1.0f64),
        w_max in 0.0..2.0f64,
        w_mean in 0.0..2.0f64,
    ) {
        let betas = placement_betas(kind, n, k, &randoms, &grid);
        let cfg = ObjectiveConfig {
            metric,
            steering,
            samples: k,
            w_max,
            w_mean,
            characteristic_length: length,
        };
        let mut ws = Workspace::new(k);
        // Dirty the workspace with another design and the other settings first.
        let decoy = ObjectiveConfig {
            metric: if metric == Metric::FULL { Metric::TRANSLATIONAL } else { Metric::FULL },
            steering: if steering == Steering::Heading { Steering::Common } else { Steering::Heading },
            ..cfg
        };
        objective::evaluate(&CasterParams::thesis(), &model::polar_angles(3), &decoy, &mut ws);
        let v = objective::evaluate(&p, &betas, &cfg, &mut ws);
        let kap = ws.kappas().to_vec();
        prop_assert_eq!(kap.len(), k);
        let mut fresh = Workspace::new(k);
        let v2 = objective::evaluate(&p, &betas, &cfg, &mut fresh);
        prop_assert_eq!(v, v2);
        prop_assert_eq!(fresh.kappas(), &kap[..]);
        for (q, &x) in kap.iter().enumerate() {
            let a = cfg.angle(q);
            prop_assert!((a - TAU * q as f64 / k as f64).abs() <= 1e-15);
            let r = objective::kappa_reference(&p, &betas, &cfg, a);
            prop_assert!(rel_scalar(x, r) <= 1e-12, "{kind:?} betas {betas:?} sample {q}: fast {x} vs reference {r}");
            let lit = kappa_literal(&p, &betas, &cfg, a);
            prop_assert!(rel_scalar(r, lit) <= 1e-10, "sample {q}: reference {r} vs literal {lit}");
            prop_assert!(x >= 1.0 - 1e-12);
        }
        // The summary (SPEC 2): f = w_max max + w_mean mean, worst sample.
        let max = kap.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mean = kap.iter().sum::<f64>() / k as f64;
        prop_assert_eq!(v.kappa_max, max);
        prop_assert!(rel_scalar(v.kappa_mean, mean) <= 1e-14);
        prop_assert!(rel_scalar(v.objective, w_max * max + w_mean * mean) <= 1e-14 || v.objective == 0.0);
        prop_assert!(v.worst_sample < k);
        prop_assert_eq!(kap[v.worst_sample], max);
    }
}

#[test]
fn objective_summary_default_weights() {
    let p = CasterParams::thesis();
    let cfg = ObjectiveConfig::default();
    assert_eq!((cfg.w_max, cfg.w_mean, cfg.samples), (0.5, 0.5, 360));
    assert_eq!(
        (cfg.metric, cfg.steering),
        (Metric::TRANSLATIONAL, Steering::Heading)
    );
    let mut ws = Workspace::new(360);
    let v = objective::evaluate(&p, &model::polar_angles(4), &cfg, &mut ws);
    let kap = ws.kappas();
    let max = kap.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mean = kap.iter().sum::<f64>() / 360.0;
    assert_eq!(v.kappa_max, max);
    assert!(rel_scalar(v.objective, 0.5 * max + 0.5 * mean) <= 1e-15);
    assert_eq!(kap[v.worst_sample], max);
    // Four wheels: worst at heading 0 (the first of the ties 0, 90, 180, 270 deg).
    assert_eq!(v.worst_sample, 0);
}

// ---------------------------------------------------------------------------
// The thesis's figures 4.15–4.17 for its design
// ---------------------------------------------------------------------------

/// Fig. 4.15 (heading pattern, translational metric, K = 360, thesis design):
/// four wheels are the worst of N = 3..7; six equal three at every sample;
/// odd beats the next even count. (The thesis's "five is better than six and
/// seven" is only half true: seven is slightly better than five.)
#[test]
#[allow(clippy::needless_range_loop)]
fn thesis_fig_4_15_number_of_wheels() {
    let p = CasterParams::thesis();
    let cfg = ObjectiveConfig::default();
    let kap: Vec<Vec<f64>> = (0..=8)
        .map(|n| kappas_of(&p, &model::polar_angles(n.max(1)), &cfg))
        .collect();
    let kmax = |n: usize| kap[n].iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let kmin = |n: usize| kap[n].iter().copied().fold(f64::INFINITY, f64::min);
    for n in [3, 5, 6, 7] {
        assert!(
            kmax(4) > kmax(n) + 0.05,
            "N=4 max {} vs N={n} max {}",
            kmax(4),
            kmax(n)
        );
    }
    for q in 0..360 {
        assert!(
            rel_scalar(kap[6][q], kap[3][q]) <= 1e-12,
            "sample {q}: N=6 {} vs N=3 {}",
            kap[6][q],
            kap[3][q]
        );
        // Two polar wheels (0, pi) in the heading pattern are the single wheel.
        assert!(rel_scalar(kap[2][q], kap[1][q]) <= 1e-12);
    }
    assert!(kmax(3) < kmax(4) && kmax(5) < kmax(6) && kmax(7) < kmax(8));
    assert!(kmax(5) < kmax(6));
    assert!(kmax(7) < kmax(5), "N=7 {} vs N=5 {}", kmax(7), kmax(5));
    assert!(
        kmax(7) - kmin(7) < kmax(5) - kmin(5),
        "N=7 varies less than N=5"
    );
    // Values for the record (thesis design, r = 0.06 m).
    assert!(
        (kmax(4) - kappa::FIG_4_15_N4).abs() < kappa::TOL,
        "{}",
        kmax(4)
    );
    assert!(
        (kmax(3) - kappa::FIG_4_15_N3).abs() < kappa::TOL,
        "{}",
        kmax(3)
    );
    assert!(
        (kmax(5) - kappa::FIG_4_15_N5).abs() < kappa::TOL,
        "{}",
        kmax(5)
    );
}

/// Fig. 4.17: the thesis says four wheels reach kappa = 1 at +-45 and
/// +-135 degrees. That is NOT so for its design: the four wheels' matrix at
/// heading 45 degrees is `2 [[t, 2 xy], [2 xy, t]]` with `[[xx, xy], [xy, yy]]
/// = Lambda_v^E(45 deg)`, `t = xx + yy`, so kappa = (t + 2|xy|)/(t - 2|xy|),
/// which is 1 only if Lambda_v^E(45 deg) is diagonal; here kappa(45) = 1.0389.
/// What holds: 45, 135, 225, 315 degrees are the minima of the curve, and
/// 0, 90, 180, 270 degrees its maxima.
#[test]
fn thesis_fig_4_17_four_wheels() {
    let p = CasterParams::thesis();
    let kap = kappas_of(&p, &model::polar_angles(4), &ObjectiveConfig::default());
    let lv = opspace::lambda_v(&p, 0.0, FRAC_PI_4);
    let t = lv[(0, 0)] + lv[(1, 1)];
    let xy = lv[(0, 1)].abs();
    let closed = (t + 2.0 * xy) / (t - 2.0 * xy);
    let min = kap.iter().copied().fold(f64::INFINITY, f64::min);
    let max = kap.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    for q in [45, 135, 225, 315] {
        assert!(
            rel_scalar(kap[q], closed) <= 1e-12,
            "sample {q}: {} vs closed form {closed}",
            kap[q]
        );
        assert!(
            rel_scalar(kap[q], min) <= 1e-12,
            "sample {q} is not the minimum"
        );
        assert!(kap[q] > 1.03, "kappa at {q} deg is {} (thesis: 1)", kap[q]);
        assert!((kap[q] - kappa::FIG_4_17_45).abs() < kappa::TOL);
    }
    for q in [0, 90, 180, 270] {
        assert!(
            rel_scalar(kap[q], max) <= 1e-12,
            "sample {q} is not the maximum"
        );
    }
}

/// Fig. 4.3 text: single-wheel kappa(Lambda_v) from 0 to 90 degrees mirrors
/// 90 to 180 degrees, `kappa(phi) = kappa(pi - phi)`; it holds (see
/// `single_wheel_symmetries`), here on the thesis design and through the
/// objective with N = 1.
#[test]
fn thesis_single_wheel_mirror_about_90_degrees() {
    let p = CasterParams::thesis();
    let kap = kappas_of(
        &p,
        &[0.0],
        &cfg_of(Metric::TRANSLATIONAL, Steering::Common, 360),
    );
    for q in 0..360 {
        let mirror = (540 - q) % 360; // pi - phi
        assert!(
            rel_scalar(kap[q], kap[mirror]) <= 1e-12,
            "kappa({q}) {} vs kappa({mirror}) {}",
            kap[q],
            kap[mirror]
        );
        assert!(rel_scalar(kap[q], kap[(360 - q) % 360]) <= 1e-12);
        let single = Sym2::from_matrix(&opspace::lambda_v(&p, 0.0, TAU * q as f64 / 360.0)).kappa();
        assert!(rel_scalar(kap[q], single) <= 1e-12);
    }
    // Not constant: smallest at 0 deg, largest at 90 deg.
    assert!((kap[0] - kappa::FIG_4_3_PHI0).abs() < kappa::TOL);
    assert!((kap[90] - kappa::FIG_4_3_PHI90).abs() < kappa::TOL);
}

/// Thesis-like casters with masses and lengths away from 0 and 1, each
/// with a base share that makes `Lambda^E` anisotropic.
fn series_casters() -> Vec<CasterParams> {
    let mut out = Vec::new();
    for &(b, r, h, m3) in &[
        (0.02, 0.05, 0.325, 36.0),
        (0.11, 0.083, 0.41, 7.3),
        (-0.047, 0.031, 0.23, 18.5),
    ] {
        let mut p = CasterParams::thesis();
        (p.b, p.r, p.h, p.m3) = (b, r, h, m3);
        out.push(p);
    }
    out
}

/// `LambdaSeries::at` is `Lambda^E(phi)` (thesis 4.8) at every angle, not
/// only on the 8 interpolation points, and its `fourier` form sums to the
/// same matrix.
#[test]
fn lambda_series_is_lambda_e_at_every_angle() {
    for p in series_casters() {
        let module = opspace::ModuleConstants::new(&p);
        let series = opspace::LambdaSeries::new(&module);
        let f = series.fourier();
        for i in 0..37 {
            let phi = 0.173 * f64::from(i) - 3.05;
            let (s, c) = phi.sin_cos();
            let direct = module.lambda_e(s, c);
            let at = series.at(&isocaster::linalg::Harmonics::from_cs(c, s));
            let sum = |a: &[f64; 7]| {
                a[0] + (1..=3)
                    .map(|n| {
                        let x = f64::from(n as u8) * phi;
                        a[2 * n - 1] * x.cos() + a[2 * n] * x.sin()
                    })
                    .sum::<f64>()
            };
            let scale = direct.xx.abs() + direct.yy.abs() + direct.zz.abs();
            for (name, d, a, fs) in [
                ("xx", direct.xx, at.xx, sum(&f.xx)),
                ("xy", direct.xy, at.xy, sum(&f.xy)),
                ("xz", direct.xz, at.xz, sum(&f.xz)),
                ("yy", direct.yy, at.yy, sum(&f.yy)),
                ("yz", direct.yz, at.yz, sum(&f.yz)),
                ("zz", direct.zz, at.zz, sum(&f.zz)),
            ] {
                assert!(
                    (a - d).abs() <= 1e-12 * scale,
                    "{name} at {phi}: {a} vs {d}"
                );
                assert!(
                    (fs - d).abs() <= 1e-12 * scale,
                    "{name} at {phi}: {fs} vs {d}"
                );
            }
        }
    }
}

/// `LambdaSeries::entry_bounds` is, entry by entry, the sum of the
/// magnitudes of the series' coefficients, so it bounds `|Lambda^E(phi)|`
/// at every angle.
#[test]
fn lambda_series_entry_bounds_are_the_coefficient_sums() {
    for p in series_casters() {
        let module = opspace::ModuleConstants::new(&p);
        let series = opspace::LambdaSeries::new(&module);
        let f = series.fourier();
        let abs_sum = |a: &[f64; 7]| a.iter().map(|c| c.abs()).sum::<f64>();
        let want = [
            abs_sum(&f.xx),
            abs_sum(&f.yy),
            abs_sum(&f.zz),
            abs_sum(&f.xz),
            abs_sum(&f.yz),
        ];
        let got = series.entry_bounds();
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() <= 1e-14 * w, "{got:?} vs {want:?}");
        }
        let mut seen = [0.0f64; 5];
        for i in 0..720 {
            let (s, c) = (f64::from(i) * TAU / 720.0).sin_cos();
            let l = module.lambda_e(s, c);
            for (m, v) in seen.iter_mut().zip([l.xx, l.yy, l.zz, l.xz, l.yz]) {
                *m = m.max(v.abs());
            }
        }
        for (k, (g, s)) in got.iter().zip(&seen).enumerate() {
            assert!(
                *s <= g * (1.0 + 1e-12),
                "entry {k}: max {s} over the bound {g}"
            );
        }
        // Not a trivial bound: the base share makes xx and yy exceed 1.
        assert!(seen[0] > 1.5 && seen[1] > 1.5, "{seen:?}");
    }
}

/// `ModuleConstants::lambda_v_e` is the translational block of thesis 4.13:
/// the inverse of the upper-left 2x2 block of `(Lambda^E)^-1`.
#[test]
fn lambda_v_e_is_the_inverse_of_the_translational_block_of_the_inverse() {
    for p in series_casters() {
        let module = opspace::ModuleConstants::new(&p);
        for i in 0..24 {
            let phi = 0.27 * f64::from(i) - 3.0;
            let (s, c) = phi.sin_cos();
            let l = module.lambda_e(s, c);
            let m = Matrix3::new(l.xx, l.xy, l.xz, l.xy, l.yy, l.yz, l.xz, l.yz, l.zz);
            let inv = m.try_inverse().unwrap();
            let block = Matrix2::new(inv[(0, 0)], inv[(0, 1)], inv[(1, 0)], inv[(1, 1)])
                .try_inverse()
                .unwrap();
            let v = module.lambda_v_e(s, c);
            let scale = block.abs().max();
            for (got, want) in [
                (v.xx, block[(0, 0)]),
                (v.xy, block[(0, 1)]),
                (v.yy, block[(1, 1)]),
            ] {
                assert!(
                    (got - want).abs() <= 1e-11 * scale,
                    "{phi}: {got} vs {want}"
                );
            }
        }
    }
}

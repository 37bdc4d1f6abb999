//! The physical model of a base (SPEC 7, `"model": "physical"`): the
//! chassis as one rigid body, and per caster the fork, the wheel that
//! travels with the base and spins, and rotating elements (motor rotors,
//! gears, hubs) whose rates are fixed linear combinations of the joint rates.
//!
//! The thesis's chain (SPEC 1–2) has no rotor or gear inertia and a wheel
//! whose mass does not travel. Here the kinetic energy of every body defines
//! `Lambda_aug` through `T = 1/2 x_dot^T Lambda_aug x_dot`, with the joint
//! rates of each caster from (3.10). In closed form (SPEC 7), in joint order
//! `(sigma, rho, phi)`:
//!
//! ```text
//! A_phys = diag(I_w + I_f + m2 e^2, (m1 + m2) r^2 + I_s, 0) + sum_k J_k g_k g_k^T,
//!          g_k = (c_theta, c_rho, c_phi + c_theta)
//! Lambda_chassis = [[M, 0, -M c_y], [0, M, M c_x], [-M c_y, M c_x, I_c + M |c|^2]]
//! Lambda_aug = Lambda_chassis + sum_i (B_J_i^-1)^T A_phys (B_J_i^-1)
//! ```
//!
//! `A_phys` does not depend on the steering angle, so the frame-{E} matrix
//! `E_J^-T A_phys E_J^-1` is a trigonometric polynomial of degree two in
//! `phi` ([`PhysicalSeries`]); unlike the thesis's it has no parity symmetry
//! in general (a rotor driven by both the wheel and the steering, such as a
//! coupled drive motor, couples `rho` with `phi`).
//!
//! Layering: this module sits beside [`crate::dynamics`]; it knows the caster
//! parameters and the kinematics, not the file schema nor the sizing block.
//! `crate::spec` checks the `physical` block and builds a [`Bodies`] from
//! plain values ([`Bodies::new`]); the two motors of the sizing block enter
//! as a [`MotorRotors`] value that [`crate::sizing`] builds.

use nalgebra::Matrix3;
use serde::Serialize;

use crate::dynamics::LinkInertias;
use crate::kinematics;
use crate::linalg::{Fourier3, Harmonics, Sym3};
use crate::model::CasterParams;
use crate::opspace;

/// Most rotating elements a [`Bodies`] holds (the entries of `physical.rotors`).
pub const MAX_ROTORS: usize = 16;

/// A rotating element: inertia `J` and the rate coefficients
/// `(c_phi, c_rho, c_theta)` = `(steer, wheel, chassis)` (SPEC 7).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rotor {
    pub inertia: f64,
    pub steer: f64,
    pub wheel: f64,
    pub chassis: f64,
}

impl Rotor {
    /// The rate vector in joint space `(sigma, rho, phi)`:
    /// `g = (c_theta, c_rho, c_phi + c_theta)`, since `theta_dot = sigma_dot + phi_dot`.
    #[must_use]
    #[inline]
    pub fn g(&self) -> [f64; 3] {
        [self.chassis, self.wheel, self.steer + self.chassis]
    }

    /// `J g g^T`, this element's share of `A_phys` (SPEC 7).
    #[must_use]
    pub fn joint_inertia(&self) -> [[f64; 3]; 3] {
        let g = self.g();
        let mut a = [[0.0; 3]; 3];
        for (i, row) in a.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = self.inertia * g[i] * g[j];
            }
        }
        a
    }
}

/// The motors of the sizing block as rotating elements (SPEC 7, 11.6): the
/// drive rotor turns at `G_drive rho_dot + C phi_dot + c_theta,d theta_dot`,
/// the steering rotor at `G_steer phi_dot + c_theta,s theta_dot`, with
/// `c_theta` 1 for a motor on the chassis (vertical axis) and 0 for one on
/// the fork. All zero when the file has no sizing or no rotor inertias.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotorRotors {
    /// `drive.motor.rotor_inertia` [kg m^2].
    pub drive_inertia: f64,
    /// `G_drive`.
    pub drive_ratio: f64,
    /// `drive.coupling` `C`.
    pub coupling: f64,
    /// `steer.motor.rotor_inertia` [kg m^2].
    pub steer_inertia: f64,
    /// `G_steer`.
    pub steer_ratio: f64,
    /// `c_theta` of the drive rotor: 1 on the chassis, 0 on the fork (SPEC 11.6).
    pub drive_chassis: f64,
    /// `c_theta` of the steering rotor: 1 on the chassis, 0 on the fork (SPEC 11.6).
    pub steer_chassis: f64,
}

impl MotorRotors {
    /// The drive motor's rotor as a [`Rotor`].
    #[must_use]
    pub fn drive(&self) -> Rotor {
        Rotor {
            inertia: self.drive_inertia,
            steer: self.coupling,
            wheel: self.drive_ratio,
            chassis: self.drive_chassis,
        }
    }

    /// The steering motor's rotor as a [`Rotor`].
    #[must_use]
    pub fn steer(&self) -> Rotor {
        Rotor {
            inertia: self.steer_inertia,
            steer: self.steer_ratio,
            wheel: 0.0,
            chassis: self.steer_chassis,
        }
    }
}

/// A rigid body that moves with the base frame {B} (SPEC 11.4): the chassis,
/// a payload, or both combined.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// Mass [kg].
    pub mass: f64,
    /// Centre of mass in {B} [m].
    pub com: [f64; 2],
    /// Height of the centre of mass above the floor [m], when known.
    pub com_height: Option<f64>,
    /// Yaw inertia about its own centre of mass [kg m^2].
    pub yaw_inertia: f64,
}

impl Body {
    /// The two bodies as one (SPEC 11.4): `M' = M + m_p`,
    /// `c' = (M c + m_p c_p) / M'`, `z' = (M z_c + m_p z_p) / M'`,
    /// `I' = I_c + M |c - c'|^2 + I_p + m_p |c_p - c'|^2`. The height is
    /// known when both are (or when one body is massless and the other's is).
    #[must_use]
    pub fn combine(&self, p: &Body) -> Body {
        let m = self.mass + p.mass;
        if m <= 0.0 {
            return *self;
        }
        let (wa, wb) = (self.mass / m, p.mass / m);
        let com = [
            wa * self.com[0] + wb * p.com[0],
            wa * self.com[1] + wb * p.com[1],
        ];
        let com_height = match (self.com_height, p.com_height) {
            (Some(a), Some(b)) => Some(wa * a + wb * b),
            (Some(a), None) if p.mass == 0.0 => Some(a),
            (None, Some(b)) if self.mass == 0.0 => Some(b),
            _ => None,
        };
        let d2 = |q: [f64; 2]| (q[0] - com[0]).powi(2) + (q[1] - com[1]).powi(2);
        Body {
            mass: m,
            com,
            com_height,
            yaw_inertia: self.yaw_inertia
                + self.mass * d2(self.com)
                + p.yaw_inertia
                + p.mass * d2(p.com),
        }
    }
}

/// The fork's and the wheel's inertial data as given (SPEC 7); `None`: the
/// default, resolved per design ([`Bodies::caster`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CasterLinks {
    /// Fork centre-of-mass offset `e` from the axle [m] (default `b`).
    pub fork_offset: Option<f64>,
    /// Fork yaw inertia `I_f` [kg m^2] (default `I2`).
    pub fork_yaw: Option<f64>,
    /// Wheel spin inertia `I_s` [kg m^2] (default `m1 r^2 / 2`).
    pub wheel_spin: Option<f64>,
    /// Wheel yaw inertia `I_w` [kg m^2] (default `I1`).
    pub wheel_yaw: Option<f64>,
}

/// The bodies of the physical model, built from validated values (the
/// `physical` block is checked by `crate::spec::PhysicalSpec::validate`):
/// the chassis with its payload, the fork, the wheel and the rotors. `Copy`
/// and allocation free so that the optimiser can evaluate it millions of
/// times. Defaults that depend on the design parameters (`e = b`,
/// `I_f = I2`, ...) are resolved per design.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bodies {
    /// Chassis mass `M` [kg].
    pub mass: f64,
    /// Chassis yaw inertia `I_c` about its centre of mass [kg m^2].
    pub yaw_inertia: f64,
    /// Chassis centre of mass `c` in {B} [m].
    pub com: [f64; 2],
    /// Height of the chassis centre of mass `z_c` [m].
    pub com_height: Option<f64>,
    /// The chassis's own mass without any payload [kg] (`physical.chassis.mass`).
    pub chassis_mass: f64,
    /// The payload carried as a body (SPEC 11.4) and already combined into
    /// `mass`, `com`, `com_height` and `yaw_inertia` [kg].
    pub payload: f64,
    links: CasterLinks,
    rotors: [Rotor; MAX_ROTORS],
    n_rotors: usize,
}

/// The inertial data of one caster with every default resolved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CasterInertia {
    /// Fork centre-of-mass offset `e` from the axle [m].
    pub e: f64,
    /// Fork yaw inertia `I_f` [kg m^2].
    pub fork_yaw: f64,
    /// Wheel yaw inertia `I_w` [kg m^2].
    pub wheel_yaw: f64,
    /// Wheel spin inertia `I_s` [kg m^2].
    pub wheel_spin: f64,
}

/// One body's share of a caster's `A_phys`, for reports.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyShare {
    /// `fork`, `wheel`, `drive motor rotor`, `steer motor rotor` or a rotor's name.
    pub name: String,
    /// Its joint-space inertia, `(sigma, rho, phi)`.
    pub a: [[f64; 3]; 3],
}

impl Bodies {
    /// The bodies of a chassis, its casters' links and the rotors of each
    /// caster, from validated values (no range checks); `None` with more
    /// than [`MAX_ROTORS`] rotors. No payload yet ([`Bodies::with_payload`]).
    #[must_use]
    pub fn new(chassis: &Body, links: CasterLinks, rotors: &[Rotor]) -> Option<Bodies> {
        let mut b = Bodies::without_rotors(chassis, links);
        b.rotors.get_mut(..rotors.len())?.copy_from_slice(rotors);
        b.n_rotors = rotors.len();
        Some(b)
    }

    fn without_rotors(chassis: &Body, links: CasterLinks) -> Bodies {
        Bodies {
            mass: chassis.mass,
            yaw_inertia: chassis.yaw_inertia,
            com: chassis.com,
            com_height: chassis.com_height,
            chassis_mass: chassis.mass,
            payload: 0.0,
            links,
            rotors: [Rotor::default(); MAX_ROTORS],
            n_rotors: 0,
        }
    }

    /// The chassis (with any payload combined so far) as a [`Body`].
    #[must_use]
    pub fn body(&self) -> Body {
        Body {
            mass: self.mass,
            com: self.com,
            com_height: self.com_height,
            yaw_inertia: self.yaw_inertia,
        }
    }

    /// The model with the payload body `p` combined into the chassis
    /// (SPEC 11.4, [`Body::combine`]): `Lambda_aug`, tipping and sizing then
    /// carry it. Sizing's `m_total` counts `payload` and the chassis's own
    /// mass apart (SPEC 7).
    #[must_use]
    pub fn with_payload(&self, p: &Body) -> Bodies {
        let c = self.body().combine(p);
        Bodies {
            mass: c.mass,
            com: c.com,
            com_height: c.com_height,
            yaw_inertia: c.yaw_inertia,
            payload: self.payload + p.mass,
            ..*self
        }
    }

    /// The entries of `physical.rotors`.
    #[must_use]
    pub fn rotors(&self) -> &[Rotor] {
        &self.rotors[..self.n_rotors]
    }

    /// The per-caster inertial data of design `p`, defaults resolved:
    /// `e = b`, `I_f = I2`, `I_w = I1`, `I_s = m1 r^2 / 2` (SPEC 7).
    #[must_use]
    pub fn caster(&self, p: &CasterParams) -> CasterInertia {
        let li = LinkInertias::of(p);
        let l = &self.links;
        CasterInertia {
            e: l.fork_offset.unwrap_or(p.b),
            fork_yaw: l.fork_yaw.unwrap_or(li.i2),
            wheel_yaw: l.wheel_yaw.unwrap_or(li.i1),
            wheel_spin: l.wheel_spin.unwrap_or(LinkInertias::wheel_spin(p)),
        }
    }

    /// The fork's and the wheel's shares of `A_phys`:
    /// `diag(I_f + m2 e^2, m2 r^2, 0)` and `diag(I_w, m1 r^2 + I_s, 0)`.
    #[must_use]
    pub fn link_shares(&self, p: &CasterParams) -> ([[f64; 3]; 3], [[f64; 3]; 3]) {
        let ci = self.caster(p);
        let mut fork = [[0.0; 3]; 3];
        fork[0][0] = ci.fork_yaw + p.m2 * ci.e * ci.e;
        fork[1][1] = p.m2 * p.r * p.r;
        let mut wheel = [[0.0; 3]; 3];
        wheel[0][0] = ci.wheel_yaw;
        wheel[1][1] = p.m1 * p.r * p.r + ci.wheel_spin;
        (fork, wheel)
    }

    /// Joint-space kinetic energy matrix of one caster (SPEC 7):
    /// `A_phys = diag(I_w + I_f + m2 e^2, (m1 + m2) r^2 + I_s, 0) + sum_k J_k g_k g_k^T`,
    /// the sum over `physical.rotors` and the two motors of `motors`.
    #[must_use]
    pub fn joint_inertia(&self, p: &CasterParams, motors: &MotorRotors) -> [[f64; 3]; 3] {
        let (fork, wheel) = self.link_shares(p);
        let mut a = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] = fork[i][j] + wheel[i][j];
            }
        }
        let extra = [motors.drive(), motors.steer()];
        for r in self.rotors().iter().chain(&extra) {
            let g = r.g();
            for i in 0..3 {
                for j in 0..3 {
                    a[i][j] += r.inertia * g[i] * g[j];
                }
            }
        }
        a
    }

    /// [`Bodies::joint_inertia`] in double-double: the fork and wheel
    /// shares from their `f64` values, every rotor's `J g g^T` formed
    /// exactly from its `f64` inputs (a heavy rotor's rank-one share stays
    /// rank one, which is what the smallest eigenvalue of `Lambda_aug`
    /// depends on).
    #[must_use]
    pub fn joint_inertia_dd(
        &self,
        p: &CasterParams,
        motors: &MotorRotors,
    ) -> [[crate::exact::Dd; 3]; 3] {
        use crate::exact::Dd;
        let (fork, wheel) = self.link_shares(p);
        let mut a = [[Dd::default(); 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] = Dd::from(fork[i][j]) + Dd::from(wheel[i][j]);
            }
        }
        let extra = [motors.drive(), motors.steer()];
        for r in self.rotors().iter().chain(&extra) {
            let g = [
                Dd::from(r.chassis),
                Dd::from(r.wheel),
                Dd::from(r.steer) + Dd::from(r.chassis),
            ];
            let j = Dd::from(r.inertia);
            for i in 0..3 {
                for k in 0..3 {
                    a[i][k] = a[i][k] + j * g[i] * g[k];
                }
            }
        }
        a
    }

    /// Every body's share of `A_phys`, in the order fork, wheel,
    /// `physical.rotors`, drive motor rotor, steering motor rotor (the motors
    /// only when their inertia is not zero), `rotor_names` naming the rotors
    /// (one each, in order). Their sum is [`Bodies::joint_inertia`].
    #[must_use]
    pub fn body_shares(
        &self,
        rotor_names: &[String],
        p: &CasterParams,
        motors: &MotorRotors,
    ) -> Vec<BodyShare> {
        debug_assert_eq!(rotor_names.len(), self.n_rotors, "one name per rotor");
        let (fork, wheel) = self.link_shares(p);
        let mut out = vec![
            BodyShare {
                name: "fork".into(),
                a: fork,
            },
            BodyShare {
                name: "wheel".into(),
                a: wheel,
            },
        ];
        for (r, name) in self.rotors().iter().zip(rotor_names) {
            out.push(BodyShare {
                name: name.clone(),
                a: r.joint_inertia(),
            });
        }
        if motors.drive_inertia > 0.0 {
            out.push(BodyShare {
                name: "drive motor rotor".into(),
                a: motors.drive().joint_inertia(),
            });
        }
        if motors.steer_inertia > 0.0 {
            out.push(BodyShare {
                name: "steer motor rotor".into(),
                a: motors.steer().joint_inertia(),
            });
        }
        out
    }

    /// The chassis's kinetic energy matrix about the base centre in {B}
    /// (SPEC 7): `[[M, 0, -M c_y], [0, M, M c_x], [-M c_y, M c_x, I_c + M |c|^2]]`.
    #[must_use]
    pub fn lambda_chassis(&self) -> Sym3 {
        let m = self.mass;
        let [cx, cy] = self.com;
        Sym3 {
            xx: m,
            xy: 0.0,
            xz: -m * cy,
            yy: m,
            yz: m * cx,
            zz: self.yaw_inertia + m * (cx * cx + cy * cy),
        }
    }

    /// The thesis's N link-3 rods of design `p` at `betas` as one chassis
    /// (SPEC 7's reduction fact): `M = N m3`, centre of mass at the mean of
    /// `p_i / 2`, yaw inertia `sum (I3 + m3 |p_i / 2|^2) - M |c|^2`; the fork
    /// on the steering axis with `I_f = I2`; no rotors; wheel inertias 0.
    #[must_use]
    pub fn thesis_equivalent(p: &CasterParams, betas: &[f64]) -> Bodies {
        let n = betas.len() as f64;
        let li = LinkInertias::of(p);
        let mut c = [0.0, 0.0];
        let mut about_origin = 0.0;
        for &beta in betas {
            let q = crate::model::steering_axis_position(p.h, beta);
            let half = [0.5 * q[0], 0.5 * q[1]];
            c[0] += half[0] / n;
            c[1] += half[1] / n;
            about_origin += li.i3 + p.m3 * (half[0] * half[0] + half[1] * half[1]);
        }
        let mass = n * p.m3;
        let chassis = Body {
            mass,
            com: c,
            com_height: None,
            yaw_inertia: about_origin - mass * (c[0] * c[0] + c[1] * c[1]),
        };
        let links = CasterLinks {
            fork_offset: Some(p.b),
            fork_yaw: Some(li.i2),
            wheel_spin: Some(0.0),
            wheel_yaw: Some(0.0),
        };
        Bodies::without_rotors(&chassis, links)
    }

    /// The `Lambda` the objective samples of design `p` with the sizing block's motors.
    #[must_use]
    pub fn lambda(&self, p: &CasterParams, motors: &MotorRotors) -> PhysicalLambda {
        PhysicalLambda::new(p, &self.joint_inertia(p, motors), self.lambda_chassis())
    }
}

// ---------------------------------------------------------------------------
// Operational space.

/// `E_J^-T A_phys E_J^-1` as a trigonometric polynomial of degree two in
/// `phi` (each entry is a quadratic form in the rows of `E_J^-1`, which are
/// of degree one): coefficients `[c0, c1, s1, c2, s2]` of the entries
/// `xx, xy, xz, yy, yz, zz`, found exactly by an 8-point discrete Fourier
/// transform ([`Fourier3::interpolate`]; its third harmonic, rounding
/// alone, is dropped). Evaluating it costs 24
/// multiply-adds.
#[derive(Clone, Copy, Debug, Default)]
pub struct PhysicalSeries {
    coef: [[f64; 5]; 6],
}

impl PhysicalSeries {
    /// The series of the caster with joint-space inertia `a`.
    #[must_use]
    pub fn new(a: &[[f64; 3]; 3], inv_b: f64, inv_r: f64, h: f64) -> Self {
        let f = Fourier3::interpolate(|s, c| opspace::lambda_e_general(a, inv_b, inv_r, h, s, c));
        PhysicalSeries {
            coef: f.entries().map(|e| [e[0], e[1], e[2], e[3], e[4]]),
        }
    }

    /// A bound on each entry's magnitude at every angle, `[xx, xy, xz, yy,
    /// yz, zz]`: the sum of its coefficients' magnitudes (for the error
    /// bound of the fast path, `objective::evaluate_model`).
    #[must_use]
    pub fn entry_bounds(&self) -> [f64; 6] {
        self.coef.map(|c| c.iter().map(|v| v.abs()).sum())
    }

    /// The coefficients as a [`Fourier3`] (no third harmonic).
    #[must_use]
    pub fn fourier(&self) -> Fourier3 {
        let f = |i: usize| {
            let a = &self.coef[i];
            [a[0], a[1], a[2], a[3], a[4], 0.0, 0.0]
        };
        Fourier3 {
            xx: f(0),
            xy: f(1),
            xz: f(2),
            yy: f(3),
            yz: f(4),
            zz: f(5),
        }
    }

    /// The frame-{E} matrix at the angle whose harmonics are `h`.
    #[must_use]
    #[inline(always)]
    pub fn at(&self, h: &Harmonics) -> Sym3 {
        let e = |i: usize| {
            let a = &self.coef[i];
            a[0] + a[1] * h.c[0] + a[2] * h.s[0] + a[3] * h.c[1] + a[4] * h.s[1]
        };
        Sym3 {
            xx: e(0),
            xy: e(1),
            xz: e(2),
            yy: e(3),
            yz: e(4),
            zz: e(5),
        }
    }
}

/// What the objective needs of a physical design: the frame-{E} series of
/// one caster and the chassis matrix in {B}.
#[derive(Clone, Copy, Debug, Default)]
pub struct PhysicalLambda {
    pub series: PhysicalSeries,
    pub chassis: Sym3,
}

impl PhysicalLambda {
    /// The `Lambda` of design `p` with joint-space inertia `a` and chassis matrix `chassis`.
    #[must_use]
    pub fn new(p: &CasterParams, a: &[[f64; 3]; 3], chassis: Sym3) -> Self {
        PhysicalLambda {
            series: PhysicalSeries::new(a, 1.0 / p.b, 1.0 / p.r, p.h),
            chassis,
        }
    }
}

fn to_matrix(a: &[[f64; 3]; 3]) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| a[i][j])
}

/// `Lambda_aug` of a physical design in {B} from the textbook formula, no
/// series and no shortcuts (SPEC 7): `Lambda_chassis + sum_i (B_J_i^-1)^T
/// A_phys (B_J_i^-1)`, with `B_J_i^-1` from (3.10). For tests, reports and
/// single look-ups.
#[must_use]
pub fn lambda_aug(
    p: &CasterParams,
    phys: &Bodies,
    motors: &MotorRotors,
    betas: &[f64],
    phis: &[f64],
) -> Matrix3<f64> {
    let a = to_matrix(&phys.joint_inertia(p, motors));
    let mut l = phys.lambda_chassis().to_matrix();
    for (&beta, &phi) in betas.iter().zip(phis) {
        let ji = kinematics::jacobian_b_inverse(p, beta, phi);
        l += ji.transpose() * a * ji;
    }
    l
}

/// One body's contribution to `Lambda_aug` seen from a caster at `phi = 0`,
/// as equivalent quantities a designer can compare: the mass felt along the
/// wheel (rolling direction, `x` of {E}), across it (`y` of {E}, the
/// direction that swings the caster), and the yaw inertia about the base
/// centre. From the columns of `E_J^-1` at `phi = 0`: along
/// `(0, 1/r, 0)`, across `(1/b, 0, -1/b)`, yaw `(-h/b, 0, 1 + h/b)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Equivalent {
    /// `A_rho,rho / r^2` [kg].
    pub mass_along: f64,
    /// `(A_ss - 2 A_sp + A_pp) / b^2` [kg].
    pub mass_across: f64,
    /// `k^T A k`, `k = (-h/b, 0, 1 + h/b)` [kg m^2].
    pub yaw_inertia: f64,
}

impl Equivalent {
    /// The equivalent quantities of a joint-space share `a` of design `p`.
    #[must_use]
    pub fn of(p: &CasterParams, a: &[[f64; 3]; 3]) -> Self {
        let quad = |k: [f64; 3]| {
            let mut s = 0.0;
            for i in 0..3 {
                for j in 0..3 {
                    s += k[i] * a[i][j] * k[j];
                }
            }
            s
        };
        Equivalent {
            mass_along: quad([0.0, 1.0 / p.r, 0.0]),
            mass_across: quad([1.0 / p.b, 0.0, -1.0 / p.b]),
            yaw_inertia: quad([-p.h / p.b, 0.0, 1.0 + p.h / p.b]),
        }
    }
}

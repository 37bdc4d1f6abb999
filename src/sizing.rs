//! Motor sizing (SPEC 3, thesis Appendix A) and the design constraints built
//! on it (SPEC 3 and 4).
//!
//! - [`SizingSpec`] is the `sizing` block of a problem, design or result file
//!   (serde, `deny_unknown_fields`), checked by [`SizingSpec::validate`];
//!   its hand-written serde and its checks are the file schema's
//!   (`spec/sizing.rs`), this module holds the data and the physics.
//! - [`size`] computes the drive and steering motor requirements of one wheel
//!   (A.1–A.8 plus the acceleration extension of SPEC 3). It is allocation
//!   free and costs a few dozen flops, so it can run on every optimiser
//!   candidate.
//! - [`constraints`] turns a [`Sizing`] and a stability margin into the
//!   constraint values `g` (feasible when `g <= 0`) held in a [`Constraints`],
//!   a fixed-size `Copy` value.
//!
//! Units are SI throughout, except motor and wheel speeds in rpm (keys ending
//! `_rpm`) and the steering turn rate `turn_rate` in rev/s, as in the thesis.

use serde::{Deserialize, Serialize};

use crate::catalogue::{MotorLine, MotorSpec, Mount, ResolvedMotor};
use crate::constraint::{ConstraintKind, Constraints};
use crate::dynamics::LinkInertias;
use crate::model::CasterParams;
use crate::physical::{Bodies, MotorRotors};

/// Default gravitational acceleration [m/s^2] (the thesis uses 9.8).
pub const DEFAULT_G: f64 = 9.81;

fn default_g() -> f64 {
    DEFAULT_G
}
fn default_one() -> f64 {
    1.0
}
fn default_true() -> bool {
    true
}
/// How the load is shared among the wheels (SPEC 3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LoadSharing {
    /// The whole mass on one wheel: the thesis's conservative convention
    /// (Appendix A states 25 kg per wheel but computes with 100 kg).
    Single,
    /// The mass divided equally among the `N` wheels.
    #[default]
    Equal,
}

impl LoadSharing {
    /// The key as written in files: `"single"` or `"equal"`.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            LoadSharing::Single => "single",
            LoadSharing::Equal => "equal",
        }
    }
}

pub use crate::catalogue::MotorRating;

/// The drive (rolling) motor's inputs, `sizing.drive` (SPEC 3, A.1, A.2, A.5, A.6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DriveSpec {
    /// Rolling resistance coefficient `C_r` (thesis 0.08).
    pub rolling_coefficient: f64,
    /// Maximum base speed `v_max` [m/s] (thesis 1.2).
    pub v_max: f64,
    /// Gear stage ratios, motor to wheel (thesis `[4, 3]`, total 12).
    pub stages: Vec<f64>,
    /// Gear train efficiency `eta` in (0, 1] (default 1, the thesis's).
    #[serde(default = "default_one")]
    pub efficiency: f64,
    /// Safety factor on the motor torque (thesis 2; default 1).
    #[serde(default = "default_one")]
    pub safety_factor: f64,
    /// Linear acceleration `a` [m/s^2] that sets the peak torque (default 0).
    #[serde(default, skip_serializing_if = "crate::strict::is_zero")]
    pub acceleration: f64,
    /// Coupling `C` of the drive motor to the steering rate (SPEC 7): the
    /// drive rotor turns at `G_drive rho_dot + C phi_dot`. Non-zero when the
    /// drive passes through the steering axis (default 0).
    #[serde(default, skip_serializing_if = "crate::strict::is_zero")]
    pub coupling: f64,
    /// The motor: ratings or a catalogue motor (SPEC 10); `None`: no drive constraints.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub motor: Option<MotorSpec>,
}

/// The steering motor's inputs, `sizing.steer` (SPEC 3, A.3, A.4, A.7, A.8).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SteerSpec {
    /// Friction coefficient `mu` between tyre and floor (thesis 0.8).
    pub friction_coefficient: f64,
    /// Swivel distance `d_swivel` [m]; `None` means the caster offset `b`
    /// (the thesis uses 0.019 m with b = 0.02 m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub swivel_distance: Option<f64>,
    /// Steering rate `n_turn`: a number [rev/s] (thesis 0.5) or
    /// `"kinematic"`, the rate a holonomic base needs (SPEC 11.2).
    pub turn_rate: TurnRate,
    /// Gear stage ratios, motor to steering axis (thesis `[1.5, 50]`, total 75).
    pub stages: Vec<f64>,
    /// Gear train efficiency `eta` in (0, 1] (default 1, the thesis's).
    #[serde(default = "default_one")]
    pub efficiency: f64,
    /// Safety factor on the motor torque (default 1, the thesis's).
    #[serde(default = "default_one")]
    pub safety_factor: f64,
    /// Angular acceleration `alpha` about the steering axis [rad/s^2] that
    /// sets the peak torque (default 0).
    #[serde(default, skip_serializing_if = "crate::strict::is_zero")]
    pub angular_acceleration: f64,
    /// The motor: ratings or a catalogue motor (SPEC 10); `None`: no steering constraints.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub motor: Option<MotorSpec>,
}

/// `sizing.steer.turn_rate` (SPEC 3, 11.2): the steering rate the motor is
/// sized for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TurnRate {
    /// A constant `n_turn` [rev/s] (the thesis's 0.5).
    Given(f64),
    /// `"kinematic"`: `n_turn = phi_dot_max / (2 pi)` with
    /// [`kinematic_steering_rate`] (SPEC 11.2).
    Kinematic,
}

/// The largest steering rate relative to the chassis that a holonomic base
/// needs (SPEC 11.2): a caster whose steering axis moves at `u` steers at
/// `sigma_dot = (u . n) / b` ((3.10)), so over every orientation and every
/// twist with speed `<= v_max` and yaw rate `<= yaw_rate_max`
/// `phi_dot_max = (v_max + yaw_rate_max h) / b + yaw_rate_max` [rad/s],
/// `h` the largest `|p_i|` (every module's `h`).
#[must_use]
#[inline]
pub fn kinematic_steering_rate(p: &CasterParams, v_max: f64, yaw_rate_max: f64) -> f64 {
    (v_max + yaw_rate_max * p.h) / p.b + yaw_rate_max
}

/// The `sizing` block (SPEC 3, SPEC 6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SizingSpec {
    /// Gravitational acceleration [m/s^2] (default 9.81; thesis 9.8).
    #[serde(default = "default_g")]
    pub g: f64,
    /// Payload carried by the base [kg] (thesis 100); required but with
    /// `load_cases` (SPEC 11.4), where it must be absent. In the physical
    /// model a point mass at the chassis's centre of mass and height.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub payload: Option<f64>,
    /// `single` (whole mass on one wheel) or `equal` (default).
    #[serde(default)]
    pub load_sharing: LoadSharing,
    /// Add the link masses `N (m1 + m2 + m3)` to the payload (default true).
    #[serde(default = "default_true")]
    pub include_link_masses: bool,
    /// The largest yaw rate of the base [rad/s] that `"turn_rate":
    /// "kinematic"` sizes the steering for (SPEC 11.2; default 0).
    #[serde(default, skip_serializing_if = "crate::strict::is_zero")]
    pub yaw_rate_max: f64,
    pub drive: DriveSpec,
    pub steer: SteerSpec,
}

/// Product of gear stage ratios (1 for no stage).
#[inline]
fn product(stages: &[f64]) -> f64 {
    stages.iter().product()
}

/// The gear ratio and the motor of a drive or steering spec: both hold
/// `stages` and `motor` alike.
macro_rules! gear_and_motor {
    ($($spec:ty, $ratio:literal);*) => {$(
        impl $spec {
            #[doc = concat!("Total ", $ratio, ", the product of the stages.")]
            #[must_use]
            #[inline]
            pub fn gear_ratio(&self) -> f64 {
                product(&self.stages)
            }

            /// The motor's ratings and line, when it has a resolved motor (SPEC 3, 10).
            #[must_use]
            #[inline]
            pub fn resolved_motor(&self) -> Option<ResolvedMotor> {
                self.motor.as_ref().and_then(MotorSpec::resolved)
            }
        }
    )*};
}

gear_and_motor!(
    DriveSpec, "drive gear ratio `G_drive`";
    SteerSpec, "steering gear ratio `G_steer`"
);

impl SizingSpec {
    /// The steering rate `n_turn` [rev/s] that modules `p` are sized for
    /// (SPEC 3, A.8; 11.2): the given constant, or with `"kinematic"`
    /// [`kinematic_steering_rate`] `/ (2 pi)` at `drive.v_max` and
    /// `yaw_rate_max`.
    #[must_use]
    #[inline]
    pub fn turn_rate(&self, p: &CasterParams) -> f64 {
        match self.steer.turn_rate {
            TurnRate::Given(n) => n,
            TurnRate::Kinematic => {
                kinematic_steering_rate(p, self.drive.v_max, self.yaw_rate_max)
                    / std::f64::consts::TAU
            }
        }
    }

    /// Where the drive motor sits (SPEC 11.6): `drive.motor.mount`, default
    /// the chassis when `drive.coupling` is non-zero (the drive passes
    /// through the steering axis) and the fork otherwise.
    #[must_use]
    pub fn drive_mount(&self) -> Mount {
        let given = self.drive.motor.as_ref().and_then(MotorSpec::mount);
        given.unwrap_or(if self.drive.coupling != 0.0 {
            Mount::Chassis
        } else {
            Mount::Fork
        })
    }

    /// Where the steering motor sits (SPEC 11.6): `steer.motor.mount`, default the chassis.
    #[must_use]
    pub fn steer_mount(&self) -> Mount {
        let given = self.steer.motor.as_ref().and_then(MotorSpec::mount);
        given.unwrap_or(Mount::Chassis)
    }

    /// The two motors as rotating elements of the physical model (SPEC 7,
    /// 11.6): rotor inertias, gear ratios, the drive's coupling to the
    /// steering and the mounts' yaw terms.
    #[must_use]
    pub fn motor_rotors(&self) -> MotorRotors {
        MotorRotors {
            drive_chassis: self.drive_mount().c_theta(),
            steer_chassis: self.steer_mount().c_theta(),
            drive_inertia: self
                .drive
                .resolved_motor()
                .map_or(0.0, |m| m.rating.rotor()),
            drive_ratio: self.drive.gear_ratio(),
            coupling: self.drive.coupling,
            steer_inertia: self
                .steer
                .resolved_motor()
                .map_or(0.0, |m| m.rating.rotor()),
            steer_ratio: self.steer.gear_ratio(),
        }
    }
}

/// The requirements on one motor of one wheel (SPEC 3). Torques are in N m,
/// speeds in rpm, powers in W; "wheel side" means after the gear train.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct MotorSizing {
    /// Resisting force: `F_roll = C_r W` (A.1) or `F_steer = mu W` (A.3) [N].
    pub force: f64,
    /// Wheel-side load torque: `T_roll = F_roll r` (A.2) or
    /// `T_steer = F_steer d_swivel` (A.4) [N m].
    pub wheel_torque: f64,
    /// Wheel-side acceleration torque [N m]: `m_load a r + I_spin a / r`
    /// (drive) or `J_steer alpha` (steer); 0 by default.
    pub acceleration_torque: f64,
    /// The inertia the acceleration acts on [kg m^2]: `I_spin = m1 r^2 / 2`
    /// (drive; the load mass enters separately) or
    /// `J_steer = I1 + m1 b^2 + I2` (steer).
    pub inertia: f64,
    /// Total gear ratio `G`, product of the stages.
    pub gear_ratio: f64,
    /// Gear train efficiency `eta`.
    pub efficiency: f64,
    /// Safety factor `SF`.
    pub safety_factor: f64,
    /// Continuous motor torque before the safety factor, `T / (G eta)` [N m].
    pub motor_torque_before_safety: f64,
    /// Required continuous motor torque `T / (G eta) SF` (A.5, A.7) [N m].
    pub motor_torque: f64,
    /// Required peak motor torque `(T + T_acc) / (G eta) SF` [N m].
    pub motor_peak_torque: f64,
    /// Wheel-side speed [rpm]: `60 v_max / (2 pi r)` or `60 n_turn`.
    pub wheel_speed_rpm: f64,
    /// Required motor speed (A.6, A.8) [rpm].
    pub motor_speed_rpm: f64,
    /// Continuous mechanical power `motor_torque n 2 pi / 60` [W].
    pub motor_power: f64,
    /// Peak mechanical power `motor_peak_torque n 2 pi / 60` [W].
    pub motor_peak_power: f64,
    /// The motor's rating, when the file gives one (derived for a catalogue
    /// motor, SPEC 10).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rating: Option<MotorRating>,
    /// Motor-side torque that accelerates the motor's own rotor [N m]
    /// (physical model: `J_d G_drive a / r` or `J_s G_steer alpha`, SPEC 7),
    /// included in the peak torque before the safety factor; 0 otherwise.
    #[serde(skip_serializing_if = "crate::strict::is_zero")]
    pub rotor_torque: f64,
    /// The rotor inertia reflected to the wheel side, `J G^2` [kg m^2]
    /// (physical model; 0 otherwise).
    #[serde(skip_serializing_if = "crate::strict::is_zero")]
    pub reflected_inertia: f64,
    /// The torque-speed line of a catalogue motor (SPEC 10): the speed
    /// constraint is then the line check.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub line: Option<MotorLine>,
    /// Whether the sizing asks for an acceleration (`drive.acceleration` or
    /// `steer.angular_acceleration` > 0), so that the peak torque must be
    /// available at speed (SPEC 11.5).
    #[serde(skip)]
    pub accelerating: bool,
}

/// Motor sizing of one wheel of a base (SPEC 3).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Sizing {
    /// `m_total = payload + N (m1 + m2 + m3)`, in the physical model
    /// `payload + M + N (m1 + m2)` (link masses only when
    /// `include_link_masses`) [kg].
    pub total_mass: f64,
    /// Mass carried by the wheel, `m_total` (`single`) or `m_total / N`
    /// (`equal`) [kg].
    pub load_mass: f64,
    /// Load on the wheel `W = g m_load` [N].
    pub weight: f64,
    /// The steering rate `n_turn` sized for [rev/s] (SPEC 3 A.8, 11.2);
    /// files show it as `steer.wheel_speed_rpm` (`60 n_turn`).
    #[serde(skip)]
    pub turn_rate: f64,
    pub drive: MotorSizing,
    pub steer: MotorSizing,
}

const RPM_TO_RAD_S: f64 = std::f64::consts::TAU / 60.0;

/// Motor sizing of one wheel of a base of `n_wheels` modules `p` (SPEC 3,
/// thesis A.1–A.8 and the acceleration extension) in the thesis model. The
/// inputs are assumed valid ([`SizingSpec::validate`], [`CasterParams::check`]);
/// `n_wheels = 0` is treated as 1. Allocation free.
#[must_use]
pub fn size(p: &CasterParams, n_wheels: usize, s: &SizingSpec) -> Sizing {
    size_model(p, n_wheels, s, None)
}

/// Motor sizing in either model: `physical` `None` is the thesis's (SPEC 3),
/// otherwise SPEC 7's: `m_total = payload + M + N (m1 + m2)`, `I_spin` the
/// wheel's spin inertia, `J_steer = I_w + m1 b^2 + I_f + m2 (b - e)^2`, the
/// rotors' acceleration torques `J_d G_drive a / r` and `J_s G_steer alpha`
/// added to the motor torque before the safety factor, and with a coupling
/// `C` the drive motor's worst speed
/// `60 / (2 pi) (G_drive v_max / r + |C| 2 pi n_turn)` [rpm]. Allocation free.
#[must_use]
pub fn size_model(
    p: &CasterParams,
    n_wheels: usize,
    s: &SizingSpec,
    physical: Option<&Bodies>,
) -> Sizing {
    let n = n_wheels.max(1) as f64;
    // The physical model carries its payload as a body (SPEC 11.4), combined
    // into the chassis at validation: `physical.payload` is the one to count.
    let (payload, links) = match physical {
        None => (s.payload.unwrap_or(0.0), n * (p.m1 + p.m2 + p.m3)),
        Some(ph) => (ph.payload, ph.chassis_mass + n * (p.m1 + p.m2)),
    };
    let total_mass = payload + if s.include_link_masses { links } else { 0.0 };
    let load_mass = match s.load_sharing {
        LoadSharing::Single => total_mass,
        LoadSharing::Equal => total_mass / n,
    };
    let weight = s.g * load_mass;
    let caster = physical.map(|ph| ph.caster(p));
    let rotors = s.motor_rotors();
    let n_turn = s.turn_rate(p);

    // Drive (rolling) motor: A.1, A.2, A.5, A.6.
    let d = &s.drive;
    let g_drive = d.gear_ratio();
    let f_roll = d.rolling_coefficient * weight;
    let t_roll = f_roll * p.r;
    let i_spin = caster.map_or(crate::dynamics::LinkInertias::wheel_spin(p), |c| {
        c.wheel_spin
    });
    let t_acc = load_mass * d.acceleration * p.r + i_spin * d.acceleration / p.r;
    let wheel_rpm = 60.0 * d.v_max / (std::f64::consts::TAU * p.r);
    let mut drive = motor(
        f_roll,
        t_roll,
        t_acc,
        i_spin,
        g_drive,
        d.efficiency,
        d.safety_factor,
        wheel_rpm,
        d.resolved_motor(),
    );

    // Steering motor: A.3, A.4, A.7, A.8.
    let st = &s.steer;
    let g_steer = st.gear_ratio();
    let f_steer = st.friction_coefficient * weight;
    let t_steer = f_steer * st.swivel_distance.unwrap_or(p.b);
    let j_steer = match caster {
        None => {
            let li = LinkInertias::of(p);
            li.i1 + p.m1 * p.b * p.b + li.i2
        }
        Some(c) => {
            let off = p.b - c.e;
            c.wheel_yaw + p.m1 * p.b * p.b + c.fork_yaw + p.m2 * off * off
        }
    };
    let mut steer = motor(
        f_steer,
        t_steer,
        j_steer * st.angular_acceleration,
        j_steer,
        g_steer,
        st.efficiency,
        st.safety_factor,
        60.0 * n_turn,
        st.resolved_motor(),
    );

    drive.accelerating = d.acceleration > 0.0;
    steer.accelerating = st.angular_acceleration > 0.0;

    if physical.is_some() {
        // Rotor inertias (SPEC 7): motor-side torques, before the safety factor.
        let add_rotor = |m: &mut MotorSizing, j: f64, motor_accel: f64| {
            m.rotor_torque = j * motor_accel;
            m.reflected_inertia = j * m.gear_ratio * m.gear_ratio;
            m.motor_peak_torque += m.rotor_torque * m.safety_factor;
            m.motor_peak_power = m.motor_peak_torque * m.motor_speed_rpm * RPM_TO_RAD_S;
        };
        add_rotor(
            &mut drive,
            rotors.drive_inertia,
            g_drive * d.acceleration / p.r,
        );
        add_rotor(
            &mut steer,
            rotors.steer_inertia,
            g_steer * st.angular_acceleration,
        );
        if d.coupling != 0.0 {
            // Driving at full speed while steering at the full turn rate.
            drive.motor_speed_rpm = 60.0 / std::f64::consts::TAU
                * (g_drive * d.v_max / p.r + d.coupling.abs() * std::f64::consts::TAU * n_turn);
            let omega = drive.motor_speed_rpm * RPM_TO_RAD_S;
            drive.motor_power = drive.motor_torque * omega;
            drive.motor_peak_power = drive.motor_peak_torque * omega;
        }
    }

    Sizing {
        total_mass,
        load_mass,
        weight,
        turn_rate: n_turn,
        drive,
        steer,
    }
}

#[allow(clippy::too_many_arguments)]
#[inline]
fn motor(
    force: f64,
    wheel_torque: f64,
    acceleration_torque: f64,
    inertia: f64,
    gear_ratio: f64,
    efficiency: f64,
    safety_factor: f64,
    wheel_speed_rpm: f64,
    motor: Option<ResolvedMotor>,
) -> MotorSizing {
    let ge = gear_ratio * efficiency;
    let before = wheel_torque / ge;
    let motor_torque = before * safety_factor;
    let motor_peak_torque = (wheel_torque + acceleration_torque) / ge * safety_factor;
    let motor_speed_rpm = wheel_speed_rpm * gear_ratio;
    let omega = motor_speed_rpm * RPM_TO_RAD_S;
    MotorSizing {
        force,
        wheel_torque,
        acceleration_torque,
        inertia,
        gear_ratio,
        efficiency,
        safety_factor,
        motor_torque_before_safety: before,
        motor_torque,
        motor_peak_torque,
        wheel_speed_rpm,
        motor_speed_rpm,
        motor_power: motor_torque * omega,
        motor_peak_power: motor_peak_torque * omega,
        rating: motor.map(|m| m.rating),
        line: motor.and_then(|m| m.line),
        rotor_torque: 0.0,
        reflected_inertia: 0.0,
        accelerating: false,
    }
}

/// The constraint values of a design (SPEC 3): for each motor with a rating,
/// `g = required / rating - 1` for the continuous torque (vs `rated_torque`),
/// the peak torque (vs `peak_torque`, default `rated_torque`) and the speed
/// (vs `max_speed_rpm`, or for a catalogue motor the line check of SPEC 10,
/// [`MotorLine::speed_constraint`] at the continuous torque); for a
/// catalogue motor sized for an acceleration, the peak torque at speed
/// (SPEC 11.5: `drive_peak_speed`, `steer_peak_speed`,
/// `g = n / (free_speed_rpm (1 - T_pk / stall_torque)) - 1`, infinite when
/// `T_pk >= stall_torque`); and, when
/// `margin_min` is given, the stability
/// constraint `g = (margin_min - margin) / margin_min` (SPEC 4).
///
/// `margin_min` should be > 0 (file validation rejects anything else);
/// for `margin_min <= 0` the divisor is `|margin_min|` (1 when zero), so the
/// sign of `g` still says whether `margin >= margin_min`. Allocation free.
#[must_use]
pub fn constraints(sizing: Option<&Sizing>, margin: f64, margin_min: Option<f64>) -> Constraints {
    use ConstraintKind as K;
    let mut c = Constraints::default();
    if let Some(s) = sizing {
        let mut motor = |m: &MotorSizing, [torque, peak, speed, peak_speed]: [K; 4]| {
            if let Some(r) = &m.rating {
                c.set(torque, Some(m.motor_torque / r.rated_torque - 1.0));
                c.set(peak, Some(m.motor_peak_torque / r.peak() - 1.0));
                let g_speed = match &m.line {
                    Some(l) => l.speed_constraint(m.motor_speed_rpm, m.motor_torque),
                    None => m.motor_speed_rpm / r.max_speed_rpm - 1.0,
                };
                c.set(speed, Some(g_speed));
            }
            if let (Some(l), true) = (&m.line, m.accelerating) {
                c.set(
                    peak_speed,
                    Some(l.speed_constraint(m.motor_speed_rpm, m.motor_peak_torque)),
                );
            }
        };
        motor(
            &s.drive,
            [
                K::DriveTorque,
                K::DrivePeakTorque,
                K::DriveSpeed,
                K::DrivePeakSpeed,
            ],
        );
        motor(
            &s.steer,
            [
                K::SteerTorque,
                K::SteerPeakTorque,
                K::SteerSpeed,
                K::SteerPeakSpeed,
            ],
        );
    }
    if let Some(mmin) = margin_min {
        let scale = if mmin == 0.0 { 1.0 } else { mmin.abs() };
        c.set(K::StabilityMargin, Some((mmin - margin) / scale));
    }
    c
}

//! The golden numbers of the tests, each written once, with where it comes
//! from. A test compares with these names, never with a literal of its own,
//! so that a corrected reference changes in one place.
//!
//! The best objectives of the shipped problems are data, not code:
//! `tests/reference_optima.json` (read by `optimize.rs`).

/// Motor sizing of the thesis (Appendix A, SPEC 3) for its design and inputs
/// (`problems/thesis-appendix-a.json`: g = 9.8, payload 100 kg on one wheel,
/// C_r = 0.08, r = 0.0625 m, drive stages 4 x 3, SF_drive = 2, v_max =
/// 1.2 m/s; mu = 0.8, d_swivel = 0.019 m, steering stages 1.5 x 50,
/// n_turn = 0.5 rev/s). Where SPEC 3 prints a rounded value the constant is
/// the exact one it rounds, and the comment gives the printed value.
pub mod appendix_a {
    /// Load on the wheel, `W = g m_load` [N].
    pub const WEIGHT: f64 = 980.0;
    /// Rolling resistance `F_roll = C_r W` [N] (A.1).
    pub const F_ROLL: f64 = 78.4;
    /// Wheel torque `T_roll = F_roll r` [N m] (A.2).
    pub const T_ROLL: f64 = 4.9;
    /// Drive gear ratio, the product of the stages 4 x 3.
    pub const DRIVE_RATIO: f64 = 12.0;
    /// Drive motor torque before the safety factor [N m] (A.5); SPEC 3: 0.40833.
    pub const DRIVE_MOTOR_TORQUE_BEFORE_SAFETY: f64 = T_ROLL / DRIVE_RATIO;
    /// Drive motor torque with SF_drive = 2 [N m] (A.5); SPEC 3: 0.81667.
    pub const DRIVE_MOTOR_TORQUE: f64 = T_ROLL / DRIVE_RATIO * 2.0;
    /// Drive motor speed `60 v_max / (2 pi r) G` [rpm] (A.6), as SPEC 3
    /// prints it (the thesis rounds to 2200); good to 0.05 rpm.
    pub const DRIVE_RPM: f64 = 2200.2;
    /// Swivel friction `F_steer = mu W` [N] (A.3).
    pub const F_STEER: f64 = 784.0;
    /// Steering torque `T_steer = F_steer d_swivel` [N m] (A.4).
    pub const T_STEER: f64 = 14.896;
    /// Steering gear ratio, the product of the stages 1.5 x 50.
    pub const STEER_RATIO: f64 = 75.0;
    /// Steering motor torque [N m] (A.7); SPEC 3: 0.19861.
    pub const STEER_MOTOR_TORQUE: f64 = T_STEER / STEER_RATIO;
    /// Steering motor speed `60 n_turn G` [rpm] (A.8).
    pub const STEER_RPM: f64 = 2250.0;
}

/// Condition numbers of the thesis's design (`CasterParams::thesis()`,
/// r = 0.06 m, heading pattern, translational metric, K = 360) behind its
/// figures (thesis 4.3–4.5), to 10 digits. The Fig. 4.15 and 4.17 values
/// and those of the shipped thesis-model problems agree with
/// `tests/data/kappa_reference.py` (mpmath, 60 digits, straight from SPEC
/// 2's definitions; the maximum over integer-degree headings); the single
/// wheel's of Fig. 4.3 are recorded from isocaster. `math.rs` checks the figures' structure by
/// independent routes (closed forms, symmetries), `reproduce.rs` that
/// `isocaster reproduce` reports the same numbers.
pub mod kappa {
    /// Fig. 4.3: one wheel, kappa(Lambda_v) at phi = 0 (its minimum).
    pub const FIG_4_3_PHI0: f64 = 1.820_002_800;
    /// Fig. 4.3: one wheel, kappa(Lambda_v) at phi = 90 deg (its maximum).
    pub const FIG_4_3_PHI90: f64 = 2.340_328_494;
    /// Fig. 4.15: kappa_max of three polar wheels.
    pub const FIG_4_15_N3: f64 = 1.114_442_295;
    /// Fig. 4.15: kappa_max of four polar wheels (the worst of N = 3..7).
    pub const FIG_4_15_N4: f64 = 1.181_710_311;
    /// Fig. 4.15: kappa_max of five polar wheels.
    pub const FIG_4_15_N5: f64 = 1.107_858_042;
    /// Fig. 4.17: four wheels at heading 45 deg (the thesis says 1; the
    /// closed form `(t + 2|xy|) / (t - 2|xy|)` of `math.rs` gives this).
    pub const FIG_4_17_45: f64 = 1.038_881_823;
    /// Absolute tolerance for the 10-digit values above.
    pub const TOL: f64 = 1e-8;

    /// kappa_max of the design of `problems/thesis-four-wheel.json` (the
    /// thesis's with r = 0.0625 m; four polar wheels, heading 0), from
    /// `tests/data/kappa_reference.py`: 1.1958564829686672612.
    pub const THESIS_FOUR_WHEEL: f64 = 1.195_856_482_968_667;
    /// kappa_max of `problems/three-wheel.json` (that design, three polar
    /// wheels), from `tests/data/kappa_reference.py`: 1.123265865391894636.
    pub const THREE_WHEEL: f64 = 1.123_265_865_391_895;
    /// kappa_max of `problems/five-wheel.json`, from
    /// `tests/data/kappa_reference.py`: 1.1156856213806417723.
    pub const FIVE_WHEEL: f64 = 1.115_685_621_380_642;
    /// kappa_max of the same design in the physical model with realistic
    /// rotors and its 100 kg payload a body (SPEC 11.4)
    /// (`problems/thesis-four-wheel-physical.json`), recorded from
    /// isocaster; `physical.rs` checks the model body by body and
    /// `cli::payload_is_a_body_in_the_metric` that the payload counts as
    /// chassis mass would.
    pub const THESIS_FOUR_WHEEL_PHYSICAL: f64 = 4.017_880_442;

    /// Holmberg's Nomad XR4000 (SPEC 7, README), translational kappa_max
    /// with its rotors (`problems/xr4000.json`), to the 4 decimals quoted.
    pub const XR4000: f64 = 1.6553;
    /// The same without rotors and gears (`problems/xr4000-no-rotors.json`).
    pub const XR4000_NO_ROTORS: f64 = 1.3990;
    /// A TidyBot++-class base (`problems/tidybot-class.json`, README), its
    /// 10 kg payload a body: SPEC 11.3's fact, to the 6 digits quoted.
    pub const TIDYBOT: f64 = 4.87147;
    /// `problems/mobile-manipulator.json`'s own (starting) design: the
    /// worst `full`-metric kappa_max over its three arm load cases. A
    /// regression value (no outside source has this base), first computed
    /// when the problem was added.
    pub const MOBILE_MANIPULATOR: f64 = 2.613_812_229;
}

/// The kinematic simulation of SPEC 5 (thesis 3.4, Figs. 3.11–3.16): four
/// polar wheels (beta = 0, pi/2, pi, 3 pi/2) of the thesis design, all
/// starting at phi = 0.
pub mod spec5 {
    use std::f64::consts::FRAC_PI_2;

    /// Caster offset b [m] and steering-axis distance h [m] of the thesis
    /// design (`problems/thesis-design.json`).
    pub const B: f64 = 0.02;
    /// See [`B`].
    pub const H: f64 = 0.325;
    /// Final steering angles [rad] of wheels 1..4 under `x_dot = v > 0`
    /// (Figs. 3.11–3.12): 1 and 3 stay, 2 and 4 go to -pi/2 and +pi/2.
    pub const X_FINAL: [f64; 4] = [0.0, -FRAC_PI_2, 0.0, FRAC_PI_2];
    /// The same under `y_dot = v > 0` (Figs. 3.13–3.14): the roles rotate
    /// by one wheel.
    pub const Y_FINAL: [f64; 4] = [-FRAC_PI_2, 0.0, FRAC_PI_2, 0.0];
    /// Within this many radians of the final angles by `t = 15 b / v`.
    pub const TOL: f64 = 1e-3;

    /// The rest angle of every wheel under `theta_dot > 0`, `arccos(-b/h)`
    /// [rad] (Figs. 3.15–3.16; the thesis reads "pi/2"), for offset `b` and
    /// distance `h`.
    pub fn rotation_rest(b: f64, h: f64) -> f64 {
        (-b / h).acos()
    }

    /// [`rotation_rest`] of the thesis design, 1.6324 rad.
    pub fn thesis_rotation_rest() -> f64 {
        rotation_rest(B, H)
    }
}

//! The constraints of a design, every kind in one place (SPEC 3, 4, 8,
//! 9.2, 11): their names, values `g` (satisfied when `g <= 0`), the one
//! feasibility rule and the one "feasible first" ranking. A bottom-layer
//! module: the sizing, the capability, the footprint and the jobs write
//! their values into [`Constraints`]; nothing here computes one.

use serde::{Deserialize, Serialize};

/// The constraints of a design (SPEC 3 and 4), in the order of [`ConstraintKind::ALL`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ConstraintKind {
    DriveTorque,
    DrivePeakTorque,
    DriveSpeed,
    /// The drive's peak torque still available at its speed (SPEC 11.5).
    DrivePeakSpeed,
    SteerTorque,
    SteerPeakTorque,
    SteerSpeed,
    /// The steering's peak torque still available at its speed (SPEC 11.5).
    SteerPeakSpeed,
    StabilityMargin,
    /// Every swept circle, and the clearance, inside the outline (SPEC 11.1).
    CasterInside,
    /// The swept circles clear of each other (SPEC 11.1).
    CasterClearance,
    /// `g = acceleration_min / linear_min - 1` (SPEC 8).
    Acceleration,
    /// `g = acceleration_min / tip_over - 1` (SPEC 8, with `com_height`).
    TipOver,
    /// `g = angular_acceleration_min / angular_min - 1` (SPEC 8).
    AngularAcceleration,
    /// `g = kappa_max / constraints.kappa_max - 1`.
    KappaMax,
    /// `g = tip_ratio - 1` (SPEC 11.3, `constraints.motors_cannot_tip`).
    MotorsTip,
    /// `g = slip_ratio - 1` (SPEC 11.3, `constraints.motors_cannot_slip`).
    MotorsSlip,
    /// The centre of mass inside the contact hull at every sample, at rest
    /// (issue 18; physical model, always on): `g = -d_min / h`.
    Upright,
    /// The epsilon-constraint of a Pareto front, `g = B / epsilon - 1` (SPEC 9).
    ParetoEpsilon,
    /// The objective held at its optimum while `objective.tie_break`
    /// decides among the designs that reach it: `g = f / (f* (1 + tol)) - 1`.
    TieBreak,
}

/// Number of constraint kinds (the length of [`ConstraintKind::ALL`]).
pub const CONSTRAINT_KINDS: usize = 20;

impl ConstraintKind {
    /// Every kind, in report order.
    pub const ALL: [ConstraintKind; CONSTRAINT_KINDS] = [
        ConstraintKind::DriveTorque,
        ConstraintKind::DrivePeakTorque,
        ConstraintKind::DriveSpeed,
        ConstraintKind::DrivePeakSpeed,
        ConstraintKind::SteerTorque,
        ConstraintKind::SteerPeakTorque,
        ConstraintKind::SteerSpeed,
        ConstraintKind::SteerPeakSpeed,
        ConstraintKind::StabilityMargin,
        ConstraintKind::CasterInside,
        ConstraintKind::CasterClearance,
        ConstraintKind::Acceleration,
        ConstraintKind::TipOver,
        ConstraintKind::AngularAcceleration,
        ConstraintKind::KappaMax,
        ConstraintKind::MotorsTip,
        ConstraintKind::MotorsSlip,
        ConstraintKind::Upright,
        ConstraintKind::ParetoEpsilon,
        ConstraintKind::TieBreak,
    ];

    /// The name used in reports and files (SPEC 3): `drive_torque`, ...
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            ConstraintKind::DriveTorque => "drive_torque",
            ConstraintKind::DrivePeakTorque => "drive_peak_torque",
            ConstraintKind::DriveSpeed => "drive_speed",
            ConstraintKind::SteerTorque => "steer_torque",
            ConstraintKind::SteerPeakTorque => "steer_peak_torque",
            ConstraintKind::DrivePeakSpeed => "drive_peak_speed",
            ConstraintKind::SteerSpeed => "steer_speed",
            ConstraintKind::SteerPeakSpeed => "steer_peak_speed",
            ConstraintKind::StabilityMargin => "stability_margin",
            ConstraintKind::CasterInside => "caster_inside",
            ConstraintKind::CasterClearance => "caster_clearance",
            ConstraintKind::Acceleration => "acceleration",
            ConstraintKind::TipOver => "tip_over",
            ConstraintKind::AngularAcceleration => "angular_acceleration",
            ConstraintKind::KappaMax => "kappa_max",
            ConstraintKind::MotorsTip => "motors_tip",
            ConstraintKind::MotorsSlip => "motors_slip",
            ConstraintKind::Upright => "upright",
            ConstraintKind::ParetoEpsilon => "pareto_epsilon",
            ConstraintKind::TieBreak => "tie_break",
        }
    }

    /// Position in [`ConstraintKind::ALL`].
    #[must_use]
    #[inline]
    pub fn index(self) -> usize {
        self as usize
    }

    /// A constraint that involves a motor, or the stability margin (SPEC 3,
    /// 4, 8, 11.3): what a motor sheet lists. The motors' torques and
    /// speeds, the peak torque at speed, and what the motors must reach or
    /// must not do: `acceleration`, `tip_over`, `angular_acceleration`,
    /// `motors_tip`, `motors_slip`.
    #[must_use]
    pub fn on_motor_sheet(self) -> bool {
        use ConstraintKind as K;
        matches!(
            self,
            K::DriveTorque
                | K::DrivePeakTorque
                | K::DriveSpeed
                | K::DrivePeakSpeed
                | K::SteerTorque
                | K::SteerPeakTorque
                | K::SteerSpeed
                | K::SteerPeakSpeed
                | K::StabilityMargin
                | K::Acceleration
                | K::TipOver
                | K::AngularAcceleration
                | K::MotorsTip
                | K::MotorsSlip
        )
    }

    /// The kind of a name from [`ConstraintKind::name`].
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }
}

/// The constraint values `g` of a design (feasible when `g <= 0`), one slot
/// per [`ConstraintKind`], empty when that constraint does not apply.
/// `Copy` and allocation free. A NaN value counts as infinitely violated.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Constraints {
    values: [Option<f64>; CONSTRAINT_KINDS],
}

/// One line of a constraint report (`evaluate --json`'s `constraints` list).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstraintReport {
    pub name: String,
    /// The constraint value `g` (feasible when `g <= 0`).
    pub value: f64,
    pub satisfied: bool,
    /// With load cases (SPEC 11.4): the case whose `g` this is (the largest).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub case: Option<String>,
}

/// How far `g` violates its constraint: `max(0, g)`, infinite for NaN.
#[must_use]
#[inline]
pub fn violation(g: f64) -> f64 {
    if g.is_nan() {
        f64::INFINITY
    } else {
        g.max(0.0)
    }
}

/// A constraint is satisfied when `g <= FEASIBILITY_TOL` (and not NaN): the
/// one feasibility rule of every command. It is zero, the optimiser's rule
/// (whose polish lands on `g <= 0` exactly), so that no command reports a
/// design feasible that another rejects, and no reported design exceeds a
/// rating by a rounding slack.
pub const FEASIBILITY_TOL: f64 = 0.0;

/// `g` satisfies its constraint (false for NaN).
#[must_use]
#[inline]
pub fn satisfied(g: f64) -> bool {
    g <= FEASIBILITY_TOL // false for NaN
}

impl Constraints {
    /// No constraint.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// The value of `kind`, if it applies.
    #[must_use]
    #[inline]
    pub fn get(&self, kind: ConstraintKind) -> Option<f64> {
        self.values[kind.index()]
    }

    /// Sets (or with `None` clears) the value of `kind`.
    #[inline]
    pub fn set(&mut self, kind: ConstraintKind, g: Option<f64>) {
        self.values[kind.index()] = g;
    }

    /// The constraints that apply, as `(kind, g)`, in report order.
    pub fn iter(&self) -> impl Iterator<Item = (ConstraintKind, f64)> + '_ {
        ConstraintKind::ALL
            .into_iter()
            .filter_map(|k| self.get(k).map(|g| (k, g)))
    }

    /// The constraints a motor sheet shows
    /// ([`ConstraintKind::on_motor_sheet`]) alone.
    #[must_use]
    pub fn motor_sheet(&self) -> Constraints {
        let mut c = *self;
        for k in ConstraintKind::ALL {
            if !k.on_motor_sheet() {
                c.set(k, None);
            }
        }
        c
    }

    /// Number of constraints that apply.
    #[must_use]
    pub fn len(&self) -> usize {
        self.values.iter().filter(|v| v.is_some()).count()
    }

    /// True when no constraint applies.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// `max(0, g)` over the constraints that apply; 0 when none does,
    /// infinity when a value is NaN.
    #[must_use]
    pub fn max_violation(&self) -> f64 {
        self.iter().fold(0.0, |acc, (_, g)| acc.max(violation(g)))
    }

    /// The tightest constraint (largest `g`, NaN first), if any applies.
    #[must_use]
    pub fn worst(&self) -> Option<(ConstraintKind, f64)> {
        let key = |g: f64| if g.is_nan() { f64::INFINITY } else { g };
        self.iter().fold(None, |best, (k, g)| match best {
            Some((_, bg)) if key(bg) >= key(g) => best,
            _ => Some((k, g)),
        })
    }

    /// True when every applicable constraint is [`satisfied`].
    #[must_use]
    pub fn is_feasible(&self) -> bool {
        self.iter().all(|(_, g)| satisfied(g))
    }

    /// The applicable constraints as report lines ([`satisfied`]).
    #[must_use]
    pub fn report(&self) -> Vec<ConstraintReport> {
        self.iter()
            .map(|(k, g)| ConstraintReport {
                name: k.name().to_string(),
                value: g,
                satisfied: satisfied(g),
                case: None,
            })
            .collect()
    }
}

/// The one "feasible first" ranking of every command (optimize's starts,
/// a motor choice's combinations, compare's candidates): feasible designs
/// before infeasible ones; feasible ones by objective, infeasible ones by
/// total violation (`sum max(0, g)`), lower first (`f64::total_cmp`, so a
/// NaN positive value last). Each argument is `(feasible, objective,
/// violation)`; equal keys compare equal (the caller keeps its order).
#[must_use]
pub fn feasible_first(a: (bool, f64, f64), b: (bool, f64, f64)) -> std::cmp::Ordering {
    (!a.0).cmp(&!b.0).then_with(|| {
        if a.0 {
            a.1.total_cmp(&b.1)
        } else {
            a.2.total_cmp(&b.2)
        }
    })
}

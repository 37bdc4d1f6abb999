//! The constant design data of a base: one caster module's parameters
//! (SPEC 1, thesis Table 4.1) and the placement of the wheels.
//!
//! This is the bottom layer: it imports nothing of the crate but the number
//! formatting of its messages ([`crate::error::compact`]). The validated
//! design aggregate that combines these data with the objective, sizing and
//! model settings is [`crate::design::Design`].

use serde::{Deserialize, Serialize};

use crate::error::compact;

/// Default width `w` of link 3 [m]; the thesis never gives it (SPEC errata).
pub const DEFAULT_W: f64 = 0.1;

fn default_w() -> f64 {
    DEFAULT_W
}

/// Design parameters of one powered caster module (SPEC 1). SI units.
///
/// Every wheel of a base shares these parameters ("identical wheels").
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CasterParams {
    /// Caster offset, steering axis to wheel axle [m].
    pub b: f64,
    /// Wheel radius [m].
    pub r: f64,
    /// Distance from the steering axis to the base centre ("radius of base") [m].
    pub h: f64,
    /// Wheel thickness [m].
    pub t: f64,
    /// Width of link 3 [m] (thesis silent; default 0.1 m).
    #[serde(default = "default_w")]
    pub w: f64,
    /// Link 1 (wheel) mass [kg].
    pub m1: f64,
    /// Link 2 (wheel holder) mass [kg].
    pub m2: f64,
    /// Link 3 (the share of the base carried by this module) mass [kg].
    /// Thesis model only: the physical model's chassis replaces it, and a
    /// physical design omits it (read as 0).
    #[serde(default, skip_serializing_if = "crate::strict::is_zero")]
    pub m3: f64,
}

/// One design parameter of [`CasterParams`]: the single table that
/// validation, summaries, `compare`, `sweep` axes and the file reference
/// (`docs/FILES.md`) read (SPEC 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Param {
    /// Key in `design` and `variables` (`b`, `m1`, ...).
    pub name: &'static str,
    /// Unit: `m` or `kg`.
    pub unit: &'static str,
    /// What it is, in a few words (axis labels).
    pub meaning: &'static str,
    /// A sentence for the file reference.
    pub description: &'static str,
    /// Default when the key is omitted, if it has one.
    pub default: Option<f64>,
    /// Valid values, as the reference states them.
    pub range: &'static str,
    /// Models that use it: `thesis, physical` or `thesis`.
    pub models: &'static str,
    /// `true` when the physical model uses it.
    pub physical: bool,
}

/// The design parameters, in the order of [`CasterParams::get`].
pub const PARAMS: [Param; 8] = [
    Param {
        name: "b",
        unit: "m",
        meaning: "caster offset",
        description: "caster offset: horizontal distance from the steering axis to the wheel axle",
        default: None,
        range: "finite, > 0",
        models: "thesis, physical",
        physical: true,
    },
    Param {
        name: "r",
        unit: "m",
        meaning: "wheel radius",
        description: "wheel radius",
        default: None,
        range: "finite, > 0",
        models: "thesis, physical",
        physical: true,
    },
    Param {
        name: "h",
        unit: "m",
        meaning: "base radius",
        description: "distance from the base centre to each steering axis (radius of the base)",
        default: None,
        range: "finite, > 0",
        models: "thesis, physical",
        physical: true,
    },
    Param {
        name: "t",
        unit: "m",
        meaning: "wheel thickness",
        description: "wheel thickness (tyre width), enters the wheel's yaw inertia",
        default: None,
        range: "finite, > 0",
        models: "thesis, physical",
        physical: true,
    },
    Param {
        name: "w",
        unit: "m",
        meaning: "width of link 3",
        description: "width of link 3, the rod of base carried by one module (thesis model; the thesis never gives it)",
        default: Some(DEFAULT_W),
        range: "finite, > 0",
        models: "thesis",
        physical: false,
    },
    Param {
        name: "m1",
        unit: "kg",
        meaning: "wheel mass",
        description: "mass of link 1, the wheel, per module",
        default: None,
        range: "finite, > 0",
        models: "thesis, physical",
        physical: true,
    },
    Param {
        name: "m2",
        unit: "kg",
        meaning: "wheel holder mass",
        description: "mass of link 2, the wheel holder (fork), per module",
        default: None,
        range: "finite, > 0",
        models: "thesis, physical",
        physical: true,
    },
    Param {
        name: "m3",
        unit: "kg",
        meaning: "base share mass",
        description: "mass of link 3, the share of the base carried by ONE module: a 4-wheel base with m3 = 50 kg has a 200 kg platform (thesis model only; the physical model uses physical.chassis and refuses m3)",
        default: None,
        range: "finite, > 0; required by the thesis model",
        models: "thesis",
        physical: false,
    },
];

/// Names of the design parameters, in the order of [`CasterParams::get`]
/// (the `name` column of [`PARAMS`]).
pub const PARAM_NAMES: [&str; 8] = {
    let mut n = [""; 8];
    let mut i = 0;
    while i < PARAMS.len() {
        n[i] = PARAMS[i].name;
        i += 1;
    }
    n
};

/// Which parameters of [`PARAMS`] the physical model takes.
#[derive(Clone, Copy)]
enum InPhysical {
    /// The ones it uses ([`Param::physical`]).
    Used,
    /// The ones it checks: those it uses, and those with a default, which
    /// always hold a value (`w`, unused there but checked); `m3` is refused
    /// instead.
    Checked,
}

const fn takes(p: &Param, which: InPhysical) -> bool {
    match which {
        InPhysical::Used => p.physical,
        InPhysical::Checked => p.physical || p.default.is_some(),
    }
}

/// How many rows of [`PARAMS`] `which` takes.
const fn count_params(which: InPhysical) -> usize {
    let (mut i, mut n) = (0, 0);
    while i < PARAMS.len() {
        if takes(&PARAMS[i], which) {
            n += 1;
        }
        i += 1;
    }
    n
}

/// The names of the rows of [`PARAMS`] that `which` takes, in order.
const fn names_in_physical<const N: usize>(which: InPhysical) -> [&'static str; N] {
    let mut out = [""; N];
    let (mut i, mut n) = (0, 0);
    while i < PARAMS.len() {
        if takes(&PARAMS[i], which) {
            out[n] = PARAMS[i].name;
            n += 1;
        }
        i += 1;
    }
    out
}

/// The design parameters the physical model uses, the ones that can be free
/// there (the rows of [`PARAMS`] with [`Param::physical`]).
pub const PHYSICAL_VARIABLES: [&str; count_params(InPhysical::Used)] =
    names_in_physical(InPhysical::Used);

/// The design parameters the physical model checks: the ones it uses and
/// `w`, which has a default (so always a value) though only the thesis's
/// model uses it.
pub const PHYSICAL_PARAMS: [&str; count_params(InPhysical::Checked)] =
    names_in_physical(InPhysical::Checked);

/// The row of [`PARAMS`] named `name`.
#[must_use]
pub fn param(name: &str) -> Option<&'static Param> {
    PARAMS.iter().find(|p| p.name == name)
}

impl CasterParams {
    /// The thesis's design (Figs. 4.12–4.19): b 0.02, r 0.06, h 0.325 m,
    /// t 0.03 m, w 0.1 m, m 1 / 3 / 50 kg.
    #[must_use]
    pub fn thesis() -> Self {
        CasterParams {
            b: 0.02,
            r: 0.06,
            h: 0.325,
            t: 0.03,
            w: DEFAULT_W,
            m1: 1.0,
            m2: 3.0,
            m3: 50.0,
        }
    }

    /// Parameter by index into [`PARAM_NAMES`].
    #[must_use]
    pub fn get(&self, index: usize) -> f64 {
        match index {
            0 => self.b,
            1 => self.r,
            2 => self.h,
            3 => self.t,
            4 => self.w,
            5 => self.m1,
            6 => self.m2,
            7 => self.m3,
            _ => panic!("parameter index {index} out of range"),
        }
    }

    /// Mutable parameter by index into [`PARAM_NAMES`].
    pub fn get_mut(&mut self, index: usize) -> &mut f64 {
        match index {
            0 => &mut self.b,
            1 => &mut self.r,
            2 => &mut self.h,
            3 => &mut self.t,
            4 => &mut self.w,
            5 => &mut self.m1,
            6 => &mut self.m2,
            7 => &mut self.m3,
            _ => panic!("parameter index {index} out of range"),
        }
    }

    /// Index of a parameter name in [`PARAM_NAMES`].
    #[must_use]
    pub fn index_of(name: &str) -> Option<usize> {
        PARAM_NAMES.iter().position(|n| *n == name)
    }

    /// Parameter by name.
    #[must_use]
    pub fn by_name(&self, name: &str) -> Option<f64> {
        Self::index_of(name).map(|i| self.get(i))
    }

    /// Checks that every parameter is finite, strictly positive and inside
    /// the model's domain ([`check_domain`]); returns the first offending key.
    pub fn check(&self) -> Result<(), (&'static str, String)> {
        self.check_params(&PARAM_NAMES)
    }

    /// Checks the named parameters as [`CasterParams::check`] does.
    pub fn check_params(&self, names: &[&'static str]) -> Result<(), (&'static str, String)> {
        for &name in names {
            let Some(i) = Self::index_of(name) else {
                continue;
            };
            let v = self.get(i);
            if !v.is_finite() {
                return Err((
                    name,
                    format!("must be a finite number (got {})", compact(v)),
                ));
            }
            if v <= 0.0 {
                return Err((name, format!("must be > 0 (got {})", compact(v))));
            }
        }
        let v: [f64; 8] = std::array::from_fn(|i| self.get(i));
        check_domain_of(names, &v, &v)
    }
}

/// Shortest and longest length of the model's domain [m].
pub const LENGTH_RANGE: [f64; 2] = [1e-6, 100.0];
/// Lightest and heaviest mass of the model's domain [kg].
pub const MASS_RANGE: [f64; 2] = [1e-6, 1e6];
/// Largest ratio of two lengths (so `b / h >= 1e-6`), and of two masses, of
/// the model's domain.
pub const MAX_RATIO: f64 = 1e6;
/// Largest ratio of two masses of the model's domain (a nearly massless
/// wheel, as in `problems/xr4000.json`, is allowed).
pub const MAX_MASS_RATIO: f64 = 1e9;

/// Checks the domain in which the model is meaningful and its condition
/// numbers are computed to 1e-9 relative: every length (b, r, h, t, w) in
/// [`LENGTH_RANGE`], every mass (m1, m2, m3) in [`MASS_RANGE`], the longest
/// length at most [`MAX_RATIO`] times the shortest, the heaviest mass at
/// most [`MAX_MASS_RATIO`] times the lightest. `lo` and `hi` bound each
/// parameter (equal for one design; a search box for a problem).
pub fn check_domain(lo: &[f64; 8], hi: &[f64; 8]) -> Result<(), (&'static str, String)> {
    check_domain_of(&PARAM_NAMES, lo, hi)
}

/// [`check_domain`] of the parameters `names` only (the physical model
/// has no `w`, `m3`).
pub fn check_domain_of(
    names: &[&'static str],
    lo: &[f64; 8],
    hi: &[f64; 8],
) -> Result<(), (&'static str, String)> {
    for (group, range, unit, ratio) in [
        (0..5, LENGTH_RANGE, "m", MAX_RATIO),
        (5..8, MASS_RANGE, "kg", MAX_MASS_RATIO),
    ] {
        let group: Vec<usize> = group.filter(|&i| names.contains(&PARAM_NAMES[i])).collect();
        if group.is_empty() {
            continue;
        }
        for &i in &group {
            let name = PARAM_NAMES[i];
            if lo[i] < range[0] || hi[i] > range[1] {
                let v = if lo[i] < range[0] { lo[i] } else { hi[i] };
                return Err((
                    name,
                    format!(
                        "{} {unit} is outside the model's domain [{}, {}] {unit}",
                        compact(v),
                        compact(range[0]),
                        compact(range[1])
                    ),
                ));
            }
        }
        let (imax, max) = group
            .iter()
            .map(|&i| (i, hi[i]))
            .fold((0, f64::NEG_INFINITY), |a, b| if b.1 > a.1 { b } else { a });
        for &i in &group {
            if lo[i] * ratio < max {
                return Err((
                    PARAM_NAMES[i],
                    format!(
                        "{} {unit} is less than {} of {} = {} {unit}: outside the model's domain \
                         (ratios of lengths at most {}, of masses at most {})",
                        compact(lo[i]),
                        compact(1.0 / ratio),
                        PARAM_NAMES[imax],
                        compact(max),
                        compact(MAX_RATIO),
                        compact(MAX_MASS_RATIO)
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// Wheel placement angles `beta_i` for `n` wheels in polar symmetry,
/// `beta_i = 2 pi i / n`, i = 0 .. n-1 (SPEC 6).
#[must_use]
pub fn polar_angles(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| std::f64::consts::TAU * i as f64 / n as f64)
        .collect()
}

/// Position of the steering axis of a wheel placed at `beta` in frame {B}:
/// `p = h (-cos beta, sin beta)` (SPEC 1, from `B_R_E = Rot(-beta)`).
#[must_use]
pub fn steering_axis_position(h: f64, beta: f64) -> [f64; 2] {
    [-h * beta.cos(), h * beta.sin()]
}

/// Position of the floor contact point of a wheel with steering axis at
/// placement `beta` and steering angle `phi`, in frame {B}:
///
/// ```text
/// c = ( -h cos(beta) - b cos(beta + phi),  h sin(beta) + b sin(beta + phi) )
///   = p + b (-cos(beta + phi), sin(beta + phi)),   p = h (-cos beta, sin beta)
/// ```
///
/// Derivation: the `sigma` column of the wheel Jacobian (3.9), `jacobian_b`, is
/// the velocity of the base centre `o` when the base twists at unit rate
/// about the contact point, `z × (o - c) = (c_y, -c_x)`; equating it with
/// `(h s_beta + b s_(beta+phi), h c_beta + b c_(beta+phi))` gives `c`. The
/// same reading of the `phi` column, `(h s_beta, h c_beta)`, gives the
/// steering axis [`steering_axis_position`]. At `phi = 0`
/// the contact point trails the steering axis radially outward by `b`,
/// so the wheel plane (rolling direction `(c_(beta+phi), -s_(beta+phi))`,
/// the `rho` column) points at the base centre (thesis Fig. 3.12). The link
/// from the contact point to the steering axis, `(cos(beta+phi),
/// -sin(beta+phi))`, is the direction "axis → centre" rotated by `-phi`.
#[must_use]
pub fn contact_point(h: f64, b: f64, beta: f64, phi: f64) -> [f64; 2] {
    let p = steering_axis_position(h, beta);
    let (s, c) = (beta + phi).sin_cos();
    [p[0] - b * c, p[1] + b * s]
}

//! The search space of a problem: which design parameters are free, their
//! bounds, and the free wheel angles (SPEC 6 `variables`).

use std::f64::consts::TAU;

use crate::model::{CasterParams, PARAM_NAMES};
use crate::sizing::SizingSpec;
use crate::spec::VariablesSpec;

/// A free design parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FreeParam {
    /// Index into [`PARAM_NAMES`].
    pub index: usize,
    pub lo: f64,
    pub hi: f64,
}

/// Maps a parameter vector `x` to a design and back. `x` holds the free
/// parameters in the order of [`PARAM_NAMES`], then (with free placement) the
/// angles `beta_2 .. beta_N` in `[0, 2 pi)` (`beta_1 = 0` held fixed), then
/// the free gear ratios (`drive_ratio`, `steer_ratio`, SPEC 9).
#[derive(Clone, Debug, PartialEq)]
pub struct SearchSpace {
    pub params: Vec<FreeParam>,
    /// Number of wheels.
    pub wheels: usize,
    /// Whether `beta_2 .. beta_N` are free.
    pub placement: bool,
    /// Bounds of the drive gear ratio, when it is free (SPEC 9).
    pub drive_ratio: Option<[f64; 2]>,
    /// Bounds of the steering gear ratio, when it is free (SPEC 9).
    pub steer_ratio: Option<[f64; 2]>,
}

impl SearchSpace {
    /// The space described by `variables` for `wheels` wheels.
    #[must_use]
    pub fn new(vars: &VariablesSpec, wheels: usize) -> Self {
        let params = (0..PARAM_NAMES.len())
            .filter_map(|i| {
                vars.bounds(i)
                    .map(|[lo, hi]| FreeParam { index: i, lo, hi })
            })
            .collect();
        SearchSpace {
            params,
            wheels,
            placement: vars.placement,
            drive_ratio: vars.drive_ratio,
            steer_ratio: vars.steer_ratio,
        }
    }

    /// Number of free angles.
    fn angles(&self) -> usize {
        if self.placement { self.wheels - 1 } else { 0 }
    }

    /// The free ratios in `x` order, as `(is_drive, [lo, hi])`.
    fn ratios(&self) -> impl Iterator<Item = (bool, [f64; 2])> + '_ {
        [(true, self.drive_ratio), (false, self.steer_ratio)]
            .into_iter()
            .filter_map(|(d, b)| b.map(|b| (d, b)))
    }

    /// Whether a gear ratio is free.
    #[must_use]
    pub fn has_ratios(&self) -> bool {
        self.drive_ratio.is_some() || self.steer_ratio.is_some()
    }

    /// Dimension of `x`.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.params.len() + self.angles() + self.ratios().count()
    }

    /// Writes the gear ratios of `x` into `sizing` as single stages (SPEC 9):
    /// allocation free once each free ratio's `stages` has one entry (as
    /// [`SearchSpace::single_stages`] leaves it).
    pub fn decode_ratios(&self, x: &[f64], sizing: &mut SizingSpec) {
        let start = self.params.len() + self.angles();
        for ((drive, _), &g) in self.ratios().zip(&x[start..]) {
            let stages = if drive {
                &mut sizing.drive.stages
            } else {
                &mut sizing.steer.stages
            };
            if stages.len() == 1 {
                stages[0] = g;
            } else {
                *stages = vec![g];
            }
        }
    }

    /// Replaces the stages of each free ratio by their product, one stage.
    pub fn single_stages(&self, sizing: &mut SizingSpec) {
        if self.drive_ratio.is_some() {
            sizing.drive.stages = vec![sizing.drive.gear_ratio()];
        }
        if self.steer_ratio.is_some() {
            sizing.steer.stages = vec![sizing.steer.gear_ratio()];
        }
    }

    /// The free ratios of `sizing`, in `x` order (unclamped).
    fn ratio_values(&self, sizing: Option<&SizingSpec>) -> Vec<(String, f64, [f64; 2])> {
        self.ratios()
            .map(|(drive, b)| {
                let (name, v) = match (drive, sizing) {
                    (true, Some(s)) => ("drive_ratio", s.drive.gear_ratio()),
                    (false, Some(s)) => ("steer_ratio", s.steer.gear_ratio()),
                    (true, None) => ("drive_ratio", b[0]),
                    (false, None) => ("steer_ratio", b[0]),
                };
                (name.to_string(), v, b)
            })
            .collect()
    }

    /// Lower and upper bounds of `x`.
    #[must_use]
    pub fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        let mut lo: Vec<f64> = self.params.iter().map(|p| p.lo).collect();
        let mut hi: Vec<f64> = self.params.iter().map(|p| p.hi).collect();
        if self.placement {
            lo.extend(std::iter::repeat_n(0.0, self.wheels - 1));
            hi.extend(std::iter::repeat_n(TAU, self.wheels - 1));
        }
        for (_, [l, h]) in self.ratios() {
            lo.push(l);
            hi.push(h);
        }
        (lo, hi)
    }

    /// Names of the coordinates of `x` (`b`, `r`, ..., `beta_2`, ...).
    #[must_use]
    pub fn names(&self) -> Vec<String> {
        let mut n: Vec<String> = self
            .params
            .iter()
            .map(|p| PARAM_NAMES[p.index].to_string())
            .collect();
        if self.placement {
            n.extend((2..=self.wheels).map(|i| format!("beta_{i}")));
        }
        for (drive, _) in self.ratios() {
            n.push(if drive { "drive_ratio" } else { "steer_ratio" }.to_string());
        }
        n
    }

    /// Writes the design that `x` describes into `caster` and `betas`
    /// (allocation free when `betas` already has `N` entries).
    pub fn decode(&self, x: &[f64], caster: &mut CasterParams, betas: &mut [f64]) {
        for (p, &v) in self.params.iter().zip(x) {
            *caster.get_mut(p.index) = v;
        }
        if self.placement {
            betas[0] = 0.0;
            for (b, &v) in betas[1..].iter_mut().zip(&x[self.params.len()..]) {
                *b = v.rem_euclid(TAU);
            }
        }
    }

    /// `x` of a design (its gear ratios from `sizing`), clamped into the
    /// bounds; also returns the names of the parameters that had to be
    /// clamped, with their original values.
    #[must_use]
    pub fn encode(
        &self,
        caster: &CasterParams,
        betas: &[f64],
        sizing: Option<&SizingSpec>,
    ) -> (Vec<f64>, Vec<(String, f64, f64)>) {
        let mut clamped = Vec::new();
        let mut x = Vec::with_capacity(self.dim());
        for p in &self.params {
            let v = caster.get(p.index);
            let c = v.clamp(p.lo, p.hi);
            if c != v {
                clamped.push((PARAM_NAMES[p.index].to_string(), v, c));
            }
            x.push(c);
        }
        if self.placement {
            let b0 = betas[0];
            x.extend(betas[1..].iter().map(|b| (b - b0).rem_euclid(TAU)));
        }
        for (name, v, [lo, hi]) in self.ratio_values(sizing) {
            let c = v.clamp(lo, hi);
            if c != v {
                clamped.push((name, v, c));
            }
            x.push(c);
        }
        (x, clamped)
    }

    /// Clamps `x` into the bounds (angles wrap).
    pub fn clamp(&self, x: &mut [f64]) {
        for (p, v) in self.params.iter().zip(x.iter_mut()) {
            *v = v.clamp(p.lo, p.hi);
        }
        let np = self.params.len();
        let na = self.angles();
        for v in &mut x[np..np + na] {
            *v = v.rem_euclid(TAU);
        }
        for ((_, [lo, hi]), v) in self.ratios().zip(&mut x[np + na..]) {
            *v = v.clamp(lo, hi);
        }
    }

    /// Bounded parameterisation for the solvers that take no bounds:
    /// `x = lo + (hi - lo) (1 + sin z) / 2` for parameters, `x = z` for
    /// angles (periodic). Every `z` maps into the box.
    pub fn from_unbounded(&self, z: &[f64], x: &mut [f64]) {
        for (i, p) in self.params.iter().enumerate() {
            x[i] = p.lo + (p.hi - p.lo) * 0.5 * (1.0 + z[i].sin());
        }
        let np = self.params.len();
        let na = self.angles();
        for i in np..np + na {
            x[i] = z[i].rem_euclid(TAU);
        }
        for (j, (_, [lo, hi])) in self.ratios().enumerate() {
            let i = np + na + j;
            x[i] = lo + (hi - lo) * 0.5 * (1.0 + z[i].sin());
        }
    }

    /// An inverse of [`SearchSpace::from_unbounded`].
    #[must_use]
    pub fn to_unbounded(&self, x: &[f64]) -> Vec<f64> {
        let mut z = x.to_vec();
        for (i, p) in self.params.iter().enumerate() {
            let u = (2.0 * (x[i] - p.lo) / (p.hi - p.lo) - 1.0).clamp(-1.0, 1.0);
            z[i] = u.asin();
        }
        let start = self.params.len() + self.angles();
        for (j, (_, [lo, hi])) in self.ratios().enumerate() {
            let i = start + j;
            let u = (2.0 * (x[i] - lo) / (hi - lo) - 1.0).clamp(-1.0, 1.0);
            z[i] = u.asin();
        }
        z
    }

    /// The space with coordinate `i` of `x` fixed (no longer searched):
    /// `None` for a placement angle (the angles are free together) or an
    /// index beyond [`SearchSpace::dim`].
    #[must_use]
    pub fn without(&self, i: usize) -> Option<SearchSpace> {
        let np = self.params.len();
        let start = np + self.angles();
        let mut s = self.clone();
        if i < np {
            s.params.remove(i);
        } else if i >= start && i < self.dim() {
            let (drive, _) = self.ratios().nth(i - start)?;
            if drive {
                s.drive_ratio = None;
            } else {
                s.steer_ratio = None;
            }
        } else {
            return None;
        }
        Some(s)
    }

    /// Width of each coordinate's range.
    #[must_use]
    pub fn widths(&self) -> Vec<f64> {
        let (lo, hi) = self.bounds();
        lo.iter().zip(&hi).map(|(l, h)| h - l).collect()
    }
}

/// Placements of `n` wheels (`beta_1 = 0` first) that cancel the low
/// harmonics `S_p = sum_i exp(j p beta_i)` of the wheel angles. At heading
/// `a` wheel `i` adds its own-frame matrix at `phi = a - beta_i`, turned by
/// `-beta_i` (SPEC 1 and 2). As Fourier series in `a`, the `k`-th term of
/// the sum's isotropic part (half its trace) carries `conj(S_k)`, that of
/// its anisotropic part (traceless, turned at twice the angle)
/// `conj(S_(k+2))`: the placement acts only through the `S_p`, and a term
/// whose `S_p` vanishes adds nothing at any heading. The wheels' own
/// anisotropy (`k = -2`, `S_0 = n`) stays whatever the placement; the
/// free-placement optimum lies on or next to the placements that cancel the
/// low `S_p`, in a valley that is flat to first order (the high harmonics
/// weigh little).
///
/// 1. Polar, `beta_i = 2 pi (i - 1) / n`: `S_p = 0` for every `p` that `n`
///    does not divide.
/// 2. For even `n`: polar with its second half (wheels `n/2 + 1 .. n`, the
///    first half turned by `pi`) turned on by `t = pi / n`, half the
///    spacing. Then `S_p = (1 + exp(j p (pi + t))) A_p`, `A_p` the first
///    half's sum, which vanishes for every even `p` below `n` whatever `t`,
///    and at `t = pi / n` also for `p = n`: every even harmonic below `2 n`
///    vanishes (the doubled angles `2 beta_i` are equally spaced), where
///    polar leaves `S_n = n`. The translational metric in the heading
///    pattern sees the even harmonics only (a wheel moved by `pi`, to the
///    other side of the centre, adds the same matrix), so for it this
///    placement is the more isotropic; its largest gap is wider (`3 pi / n`
///    against `2 pi / n`), so a stability margin may forbid it. The segment
///    from polar to it (`t` from 0 to `pi / n`) stays in the valley, and
///    where the margin cuts the segment is where it cuts the valley.
///
/// Seeds for the search, not answers: each is tried at the start's best
/// design and the search goes on from the better.
#[must_use]
pub fn isotropic_placements(n: usize) -> Vec<Vec<f64>> {
    let polar: Vec<f64> = (0..n).map(|i| TAU * i as f64 / n as f64).collect();
    let mut out = Vec::new();
    if n >= 4 && n % 2 == 0 {
        let turn = 0.5 * TAU / n as f64;
        let half = polar
            .iter()
            .enumerate()
            .map(|(i, b)| if 2 * i >= n { b + turn } else { *b })
            .collect();
        out.push(polar);
        out.push(half);
    } else if n > 0 {
        out.push(polar);
    }
    out
}

impl SearchSpace {
    /// `x` with its free angles set to `betas[1..]` relative to `betas[0]`
    /// (unchanged without free placement).
    #[must_use]
    pub fn with_placement(&self, x: &[f64], betas: &[f64]) -> Vec<f64> {
        let mut y = x.to_vec();
        if self.placement {
            let np = self.params.len();
            for (v, b) in y[np..np + self.angles()].iter_mut().zip(&betas[1..]) {
                *v = (b - betas[0]).rem_euclid(TAU);
            }
        }
        y
    }
}

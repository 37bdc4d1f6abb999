//! The search space of a problem: which design parameters are free, their
//! bounds, and the free wheel angles (SPEC 6 `variables`).

use std::f64::consts::TAU;

use crate::model::{CasterParams, PARAM_NAMES};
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
/// angles `beta_2 .. beta_N` in `[0, 2 pi)` (`beta_1 = 0` held fixed).
#[derive(Clone, Debug, PartialEq)]
pub struct SearchSpace {
    pub params: Vec<FreeParam>,
    /// Number of wheels.
    pub wheels: usize,
    /// Whether `beta_2 .. beta_N` are free.
    pub placement: bool,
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
        }
    }

    /// Dimension of `x`.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.params.len() + if self.placement { self.wheels - 1 } else { 0 }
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

    /// `x` of a design, clamped into the bounds; also returns the names of
    /// the parameters that had to be clamped, with their original values.
    #[must_use]
    pub fn encode(
        &self,
        caster: &CasterParams,
        betas: &[f64],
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
        (x, clamped)
    }

    /// Clamps `x` into the bounds (angles wrap).
    pub fn clamp(&self, x: &mut [f64]) {
        for (p, v) in self.params.iter().zip(x.iter_mut()) {
            *v = v.clamp(p.lo, p.hi);
        }
        if self.placement {
            for v in &mut x[self.params.len()..] {
                *v = v.rem_euclid(TAU);
            }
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
        for i in np..z.len() {
            x[i] = z[i].rem_euclid(TAU);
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
        z
    }

    /// Width of each coordinate's range.
    #[must_use]
    pub fn widths(&self) -> Vec<f64> {
        let (lo, hi) = self.bounds();
        lo.iter().zip(&hi).map(|(l, h)| h - l).collect()
    }
}

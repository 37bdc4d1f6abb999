//! Axes in plotting space: tick positions and labels (linear and log10),
//! the plotters coordinate that uses them, ranges and bounding boxes.

use super::*;

/// One axis in plotting space (log10 of the value on a log axis).
#[derive(Clone, Debug)]
pub(super) struct Axis {
    pub(super) lo: f64,
    pub(super) hi: f64,
    /// Labelled tick positions.
    pub(super) major: Vec<f64>,
    /// Light grid positions.
    pub(super) minor: Vec<f64>,
    pub(super) log: bool,
    /// Linear tick spacing (1 on log axes).
    pub(super) step: f64,
    pub(super) decimals: usize,
    pub(super) sci: bool,
    /// On a log axis, the value at its `-inf`: the axis is log10 of
    /// `value - offset` (0 for an ordinary log axis; 1 for a condition
    /// number, so that κ 1.02 and 1.5 are told apart), labelled with the
    /// value.
    pub(super) offset: f64,
}

impl Axis {
    /// Linear axis exactly over `[lo, hi]` with about `target` ticks.
    pub(super) fn exact(lo: f64, hi: f64, target: usize) -> Axis {
        let (lo, hi) = sane_range(lo, hi);
        let step = nice_step((hi - lo) / target.max(1) as f64);
        let major = multiples(lo, hi, step);
        let minor = multiples(lo, hi, step / 2.0)
            .into_iter()
            .filter(|v| !major.iter().any(|m| (m - v).abs() < step * 1e-6))
            .collect();
        let mag = lo.abs().max(hi.abs());
        let sci = !(1e-3..1e6).contains(&mag);
        let decimals = (-step.log10().floor()).max(0.0) as usize;
        Axis {
            lo,
            hi,
            major,
            minor,
            log: false,
            step,
            decimals,
            sci,
            offset: 0.0,
        }
    }

    /// Linear axis from 0 (or `lo`) to `hi` (used for polar rings).
    pub(super) fn linear(lo: f64, hi: f64, target: usize) -> Axis {
        Axis::exact(lo, hi, target)
    }

    /// Logarithmic axis over `[lo, hi]` given as log10 values.
    pub(super) fn log10(lo: f64, hi: f64) -> Axis {
        let (lo, hi) = sane_range(lo, hi);
        let span = hi - lo;
        let mut major = Vec::new();
        let mut minor = Vec::new();
        if span >= 1.0 - 1e-9 {
            let stride = ((span / 7.0).ceil() as i64).max(1);
            let (e0, e1) = (lo.ceil() as i64, hi.floor() as i64);
            for e in e0..=e1 {
                if e.rem_euclid(stride) == 0 {
                    major.push(e as f64);
                } else {
                    minor.push(e as f64);
                }
            }
            if stride == 1 && span <= 12.0 {
                for e in (lo.floor() as i64)..=(hi.ceil() as i64) {
                    for m in 2..=9 {
                        let v = e as f64 + f64::from(m).log10();
                        if v >= lo && v <= hi {
                            minor.push(v);
                        }
                    }
                }
            }
            if major.len() < 4 {
                // Under about three decades: label 1-2-5 too.
                major = mantissa_ticks(lo, hi, &[1, 2, 5]);
                minor = mantissa_ticks(lo, hi, &[3, 4, 6, 7, 8, 9]);
            }
            if major.len() < 4 {
                // About one decade: 3 as well, so that at least four are labelled.
                major = mantissa_ticks(lo, hi, &[1, 2, 3, 5]);
                minor = mantissa_ticks(lo, hi, &[4, 6, 7, 8, 9]);
            }
        } else {
            major = mantissa_ticks(lo, hi, &[1, 2, 5]);
            if major.len() < 3 {
                major = mantissa_ticks(lo, hi, &[1, 2, 3, 4, 5, 6, 7, 8, 9]);
            }
            if major.len() < 2 {
                let lin = Axis::exact(10f64.powf(lo), 10f64.powf(hi), 5);
                major = lin
                    .major
                    .iter()
                    .filter(|v| **v > 0.0)
                    .map(|v| v.log10())
                    .collect();
            }
        }
        Axis {
            lo,
            hi,
            major,
            minor,
            log: true,
            step: 1.0,
            decimals: 0,
            sci: false,
            offset: 0.0,
        }
    }

    /// Logarithmic axis of `value - offset` over `[lo, hi]` (log10 of the
    /// excess), labelled with the value ([`Axis::offset`]).
    pub(super) fn log10_above(lo: f64, hi: f64, offset: f64) -> Axis {
        Axis {
            offset,
            ..Axis::log10(lo, hi)
        }
    }

    pub(super) fn coord(&self) -> Axis1 {
        TickedCoord {
            inner: (self.lo..self.hi).into(),
            major: self.major.clone(),
            minor: self.minor.clone(),
        }
    }

    /// Tick label of plotting-space value `v`.
    pub(super) fn fmt(&self, v: f64) -> String {
        if self.log && self.offset != 0.0 {
            // The value with the decimals its excess needs (1.005, 1.02, 3).
            let excess = format::short(10f64.powf(v));
            let decimals = excess.split('.').nth(1).map_or(0, str::len);
            return format!("{:.*}", decimals, 10f64.powf(v) + self.offset);
        }
        if self.log {
            return format::short(10f64.powf(v));
        }
        let v = if v.abs() < self.step * 1e-6 { 0.0 } else { v };
        if v == 0.0 && self.sci {
            "0".to_string()
        } else if self.sci {
            let digits = (v.abs().log10().floor() - self.step.log10().floor()).max(0.0) as usize;
            format::trim_exponent(&format!("{:.*e}", digits, v))
        } else {
            format!("{:.*}", self.decimals, v)
        }
    }
}

/// A linear plotters coordinate with given tick (bold grid) and light grid
/// positions.
#[derive(Clone)]
pub(super) struct TickedCoord {
    pub(super) inner: RangedCoordf64,
    pub(super) major: Vec<f64>,
    pub(super) minor: Vec<f64>,
}

impl Ranged for TickedCoord {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.minor.clone()
        } else {
            self.major.clone()
        }
    }

    fn range(&self) -> Range<f64> {
        self.inner.range()
    }
}

/// The 1-2-5 spacing nearest to `raw` (geometrically).
pub(super) fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let e = raw.log10().floor();
    let base = 10f64.powf(e);
    let f = raw / base;
    let n = if f < 2f64.sqrt() {
        1.0
    } else if f < 10f64.sqrt() {
        2.0
    } else if f < 50f64.sqrt() {
        5.0
    } else {
        10.0
    };
    n * base
}

/// Multiples of `step` within `[lo, hi]`.
pub(super) fn multiples(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let k0 = (lo / step - 1e-9).ceil() as i64;
    let k1 = (hi / step + 1e-9).floor() as i64;
    if k1 - k0 > 1000 {
        return Vec::new();
    }
    (k0..=k1).map(|k| k as f64 * step).collect()
}

/// log10 of `m 10^e` within `[lo, hi]` (log10 values) for the mantissas.
pub(super) fn mantissa_ticks(lo: f64, hi: f64, ms: &[u32]) -> Vec<f64> {
    let mut out = Vec::new();
    for e in (lo.floor() as i64 - 1)..=(hi.ceil() as i64) {
        for &m in ms {
            let v = e as f64 + f64::from(m).log10();
            if v >= lo - 1e-9 && v <= hi + 1e-9 {
                out.push(v);
            }
        }
    }
    out
}

/// A non-degenerate finite range containing `[lo, hi]`.
pub(super) fn sane_range(lo: f64, hi: f64) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) || lo > hi {
        return (0.0, 1.0);
    }
    let scale = lo.abs().max(hi.abs());
    if hi - lo <= 1e-12 * scale.max(1e-300) {
        let d = if scale == 0.0 { 1.0 } else { 0.1 * scale };
        (lo - d, hi + d)
    } else {
        (lo, hi)
    }
}

/// Whether an axis over `v` is drawn as log10 of `v - floor`: every value
/// above the floor by at least 1e-4 of it, and the excesses spanning a
/// decade or more (condition numbers of 1.02 and 1.5 against one of 6).
#[must_use]
pub fn log_above(v: &[f64], floor: f64) -> bool {
    let ex: Vec<f64> = v
        .iter()
        .filter(|x| x.is_finite())
        .map(|x| x - floor)
        .collect();
    let lo = ex.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = ex.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    floor > 0.0 && lo >= 1e-4 * floor && hi / lo >= 10.0
}

/// [`transform`] of `v - offset`.
pub(super) fn transform_above(v: f64, log: bool, offset: f64) -> Option<f64> {
    transform(v - offset, log)
}

pub(super) fn transform(v: f64, log: bool) -> Option<f64> {
    if log {
        (v > 0.0 && v.is_finite()).then(|| v.log10())
    } else {
        v.is_finite().then_some(v)
    }
}

/// Splits a sequence of optional points into runs of valid ones.
pub(super) fn split_finite(pts: impl Iterator<Item = Option<(f64, f64)>>) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for p in pts {
        match p {
            Some(p) if p.0.is_finite() && p.1.is_finite() => {
                out.last_mut().expect("non-empty").push(p)
            }
            _ => {
                if !out.last().expect("non-empty").is_empty() {
                    out.push(Vec::new());
                }
            }
        }
    }
    out.retain(|s| !s.is_empty());
    out
}

/// Whether sampled angles go (nearly) all the way round.
pub(super) fn covers_full_circle(angles: &[f64]) -> bool {
    if angles.len() < 3 {
        return false;
    }
    let (lo, hi) = min_max(angles);
    let span = hi - lo;
    let step = span / (angles.len() - 1) as f64;
    span + 1.5 * step >= std::f64::consts::TAU - 1e-9
}

pub(super) fn min_max(v: &[f64]) -> (f64, f64) {
    v.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        })
}

/// Bounding box of finite points.
#[derive(Clone, Copy, Debug)]
pub(super) struct BBox {
    pub(super) x0: f64,
    pub(super) x1: f64,
    pub(super) y0: f64,
    pub(super) y1: f64,
}

impl BBox {
    pub(super) fn new() -> Self {
        BBox {
            x0: f64::INFINITY,
            x1: f64::NEG_INFINITY,
            y0: f64::INFINITY,
            y1: f64::NEG_INFINITY,
        }
    }
    pub(super) fn add(&mut self, (x, y): (f64, f64)) {
        if x.is_finite() && y.is_finite() {
            self.x0 = self.x0.min(x);
            self.x1 = self.x1.max(x);
            self.y0 = self.y0.min(y);
            self.y1 = self.y1.max(y);
        }
    }
    pub(super) fn is_empty(&self) -> bool {
        self.x0 > self.x1
    }
}

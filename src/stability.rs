//! Stability margin of the base (SPEC 4).
//!
//! The steering axes `p_i = h (-cos beta_i, sin beta_i)` (SPEC 1) span the
//! support polygon. The margin is the signed distance from the base centre to
//! the boundary of their convex hull (positive inside, negative outside,
//! where it is the distance to the nearest point of the hull), minus the
//! caster offset `b` (the contact point swings by `b` around its axis),
//! divided by `h`.
//!
//! Every axis lies on the circle of radius `h` about the centre, so every
//! distinct axis is a hull vertex and the vertices come in angular order.
//! The edge across the angular gap `Delta` between two consecutive wheels is
//! a chord at distance `h cos(Delta / 2)` from the centre, and the
//! perpendicular from the centre meets it at its midpoint. Hence, with
//! `Delta_max` the largest gap:
//!
//! - `Delta_max < pi`: the centre is inside and the nearest edge is the one
//!   across the largest gap, at `h cos(Delta_max / 2) > 0`;
//! - `Delta_max > pi`: every wheel lies on an arc shorter than a half circle,
//!   the centre is outside, and the nearest hull point is the midpoint of the
//!   chord across the largest gap, at distance `-h cos(Delta_max / 2)`;
//! - `Delta_max = pi`: the centre lies on that chord (two polar wheels).
//!
//! So `margin = cos(Delta_max / 2) - b / h` ([`stability_margin`]).
//! Degenerate cases follow the same formula: one wheel, or all wheels at the
//! same angle, is a single point at distance `h` (gap `2 pi`): margin
//! `-1 - b/h`. Coincident angles count once. With no wheel the margin is
//! `-inf`.
//!
//! [`stability_margin_reference`] computes the same thing the long way
//! (convex hull of arbitrary points and signed distance) and validates the
//! formula in the tests.

use std::f64::consts::TAU;

use crate::model::{CasterParams, steering_axis_position};

/// The margin's unit as summaries show it: a length in units of `h`
/// (dimensionless; `0.4 of h` is `0.4 h` metres from the edge).
pub const MARGIN_UNIT: &str = "of h";

/// Largest angular gap between consecutive placement angles, in `(0, 2 pi]`
/// (`2 pi` for a single distinct angle; 0 for no angle). Angles are taken
/// modulo `2 pi`; exact duplicates count once. `O(N^2)`, allocation free.
#[must_use]
pub fn largest_gap(betas: &[f64]) -> f64 {
    let mut gap_max = 0.0_f64;
    for (i, &bi) in betas.iter().enumerate() {
        // Counter-clockwise distance to the next distinct angle.
        let mut next = TAU;
        for (j, &bj) in betas.iter().enumerate() {
            if i == j {
                continue;
            }
            let d = (bj - bi).rem_euclid(TAU);
            if d > 0.0 && d < next {
                next = d;
            }
        }
        gap_max = gap_max.max(next);
    }
    gap_max
}

/// Stability margin of a base of modules `p` placed at `betas` (SPEC 4):
/// `cos(Delta_max / 2) - b / h`, `Delta_max` the largest angular gap between
/// consecutive wheels (see the module doc). Dimensionless (a fraction of
/// `h`): three polar wheels give `1/2 - b/h`, four `1/sqrt 2 - b/h`, two
/// `-b/h`, one `-1 - b/h`; `-inf` for no wheel. Allocation free.
#[must_use]
pub fn stability_margin(p: &CasterParams, betas: &[f64]) -> f64 {
    if betas.is_empty() {
        return f64::NEG_INFINITY;
    }
    (0.5 * largest_gap(betas)).cos() - p.b / p.h
}

/// The stability margin computed the long way, for checking
/// [`stability_margin`]: convex hull of the steering axes, signed distance
/// of the centre to it, minus `b`, over `h`.
#[must_use]
pub fn stability_margin_reference(p: &CasterParams, betas: &[f64]) -> f64 {
    if betas.is_empty() {
        return f64::NEG_INFINITY;
    }
    let points: Vec<[f64; 2]> = betas
        .iter()
        .map(|&beta| steering_axis_position(p.h, beta))
        .collect();
    let hull = convex_hull(&points);
    (signed_distance(&hull, [0.0, 0.0]) - p.b) / p.h
}

/// The stability margin measured from the centre of mass `com` in {B}
/// instead of the base centre (SPEC 4 in the physical model, issue 18):
/// `(d - b) / h`, `d` the signed distance from `com` to the hull of the
/// steering axes. Equals [`stability_margin`] (its fast form, used then)
/// when `com` is the base centre.
#[must_use]
pub fn stability_margin_from(p: &CasterParams, betas: &[f64], com: [f64; 2]) -> f64 {
    if com == [0.0, 0.0] || betas.is_empty() {
        return stability_margin(p, betas);
    }
    let points: Vec<[f64; 2]> = betas
        .iter()
        .map(|&beta| steering_axis_position(p.h, beta))
        .collect();
    (signed_distance(&convex_hull(&points), com) - p.b) / p.h
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Convex hull of `points` by Andrew's monotone chain: the vertices in
/// counter-clockwise order, without collinear points or duplicates (one
/// point, or two for a segment, in degenerate cases).
#[must_use]
pub fn convex_hull(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let (mut sorted, mut hull) = (Vec::new(), Vec::new());
    convex_hull_into(points, &mut sorted, &mut hull);
    hull
}

/// [`convex_hull`] into `hull`, with `sorted` as scratch: allocation free
/// once both buffers have grown to `2 points.len()`.
pub fn convex_hull_into(points: &[[f64; 2]], sorted: &mut Vec<[f64; 2]>, hull: &mut Vec<[f64; 2]>) {
    sorted.clear();
    sorted.extend_from_slice(points);
    sorted.sort_unstable_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    sorted.dedup();
    hull.clear();
    if sorted.len() < 3 {
        hull.extend_from_slice(sorted);
        return;
    }
    for &pt in sorted.iter() {
        while hull.len() >= 2 && cross(hull[hull.len() - 2], hull[hull.len() - 1], pt) <= 0.0 {
            hull.pop();
        }
        hull.push(pt);
    }
    let lower = hull.len() + 1;
    for &pt in sorted.iter().rev().skip(1) {
        while hull.len() >= lower && cross(hull[hull.len() - 2], hull[hull.len() - 1], pt) <= 0.0 {
            hull.pop();
        }
        hull.push(pt);
    }
    hull.pop();
}

/// Distance from `q` to the closed segment `a b` [m] (a point when `a = b`).
#[must_use]
pub fn dist_to_segment(q: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let e = offset_to_segment(q, a, b);
    e[0].hypot(e[1])
}

/// The offset from `q` to the nearest point of the closed segment `a b`.
fn offset_to_segment(q: [f64; 2], a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    [a[0] + t * dx - q[0], a[1] + t * dy - q[1]]
}

/// Signed distance from `q` to the boundary of the convex polygon `hull`
/// (counter-clockwise, as from [`convex_hull`]): positive inside (distance
/// to the nearest edge), negative outside (distance to the nearest point of
/// the polygon). A segment or a point has no inside. `-inf` for an empty hull.
#[must_use]
pub fn signed_distance(hull: &[[f64; 2]], q: [f64; 2]) -> f64 {
    match hull.len() {
        0 => f64::NEG_INFINITY,
        1 => -(hull[0][0] - q[0]).hypot(hull[0][1] - q[1]),
        _ => {
            let n = hull.len();
            let edges = || (0..n).map(|i| (hull[i], hull[(i + 1) % n]));
            // The nearest edge by squared distance, one `hypot` for it.
            let mut nearest = (f64::INFINITY, None);
            for (a, b) in edges() {
                let e = offset_to_segment(q, a, b);
                let d2 = e[0] * e[0] + e[1] * e[1];
                if d2 < nearest.0 || (nearest.1.is_none() && !d2.is_nan()) {
                    nearest = (d2, Some(e));
                }
            }
            let nearest = nearest.1.map_or(f64::INFINITY, |e| e[0].hypot(e[1]));
            let inside = n >= 3 && edges().all(|(a, b)| cross(a, b, q) >= 0.0);
            if inside { nearest } else { -nearest }
        }
    }
}

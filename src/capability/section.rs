//! The section of the acceleration zonotope at zero angular acceleration
//! (SPEC 8): the polygon of planar accelerations `(x_ddot, y_ddot)` that the
//! motors reach while `theta_ddot = 0`, drawn in `capability.svg`.
//!
//! The zonotope is `Z = { x : |n_jl . x| <= d_jl }` over its faces (SPEC 8), so
//! its section is the intersection of the half-planes
//! `|n_x x + n_y y| <= d` of every face. It is found by clipping a box that
//! contains it (`|x| <= sum |a_x|`, `|y| <= sum |a_y|`) by each half-plane in
//! turn (Sutherland–Hodgman on a convex polygon). The distance from the
//! origin to its nearest edge is `linear_min`.

use nalgebra::Vector3;

use super::{faces, spans};

/// Vertices `(x_ddot, y_ddot)` [m/s^2] of the section of `Z` at
/// `theta_ddot = 0`, counter-clockwise, without repeated points; empty when
/// the generators `gens` ([`super::generators`]) do not span `R^3`.
#[must_use]
pub fn section_polygon(gens: &[Vector3<f64>]) -> Vec<[f64; 2]> {
    if !spans(gens) {
        return Vec::new();
    }
    let bx: f64 = gens.iter().map(|a| a.x.abs()).sum::<f64>() * 1.01;
    let by: f64 = gens.iter().map(|a| a.y.abs()).sum::<f64>() * 1.01;
    let mut poly = vec![[-bx, -by], [bx, -by], [bx, by], [-bx, by]];
    let mut next = Vec::with_capacity(2 * gens.len() * gens.len());
    for (_, _, n, d) in faces(gens) {
        for sign in [1.0, -1.0] {
            clip(&poly, [sign * n.x, sign * n.y], d, &mut next);
            std::mem::swap(&mut poly, &mut next);
        }
    }
    let scale = bx.max(by);
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(poly.len());
    for v in poly {
        let close = |w: &[f64; 2]| (w[0] - v[0]).hypot(w[1] - v[1]) <= 1e-12 * scale;
        if !out.last().is_some_and(close) {
            out.push(v);
        }
    }
    if out.len() > 1
        && (out[0][0] - out[out.len() - 1][0]).hypot(out[0][1] - out[out.len() - 1][1])
            <= 1e-12 * scale
    {
        out.pop();
    }
    out
}

/// Keeps the part of the convex polygon `poly` where `c . x <= d`.
fn clip(poly: &[[f64; 2]], c: [f64; 2], d: f64, out: &mut Vec<[f64; 2]>) {
    out.clear();
    let f = |v: &[f64; 2]| c[0] * v[0] + c[1] * v[1] - d;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (fa, fb) = (f(&a), f(&b));
        if fa <= 0.0 {
            out.push(a);
        }
        if (fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0) {
            let t = fa / (fa - fb);
            out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
        }
    }
}

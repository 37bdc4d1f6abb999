//! What the motors can do to the base at rest (SPEC 11.3).
//!
//! The centre of mass `c` (the chassis's, with its payload, in the physical
//! model; the base centre in the thesis's) accelerates at `P a` with
//! `P = [[1, 0, -c_y], [0, 1, c_x]]` when the base, at rest, accelerates at
//! `a = (x_ddot, y_ddot, theta_ddot)`. So the centre-of-mass accelerations
//! that the motors can produce form the zonogon
//! `Z_c = { sum_j lambda_j P a_j : |lambda_j| <= 1 }` of SPEC 8's generators
//! `a_j` (any combination of peak torques, spinning or not). Per sample:
//!
//! - `linear_max` = `max |v|` over `Z_c` ([`zonogon_max_norm`]), attained at a
//!   vertex;
//! - `tip_ratio` = `max_e sum_j |m_e . P a_j| z_c / (g d_e)` over the edges
//!   `e` of the contact hull (outward unit normal `m_e`, distance `d_e` from
//!   `c` to the edge's line; infinite when some `d_e <= 0` or the hull has no
//!   inside) ([`tip_values`]): above 1 the motors can tip the base over;
//! - `slip_ratio = linear_max / (mu g)` ([`slip_ratio`]): above 1 they can
//!   spin the wheels;
//! - `safe = min(linear_min, tip_over, mu g)` ([`safe`]): the acceleration
//!   limit a controller can set for every direction.

/// What SPEC 11.3 needs beyond the generators: the centre of mass, its
/// height when known, and gravity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AtRest {
    /// Centre of mass `c` in {B} [m].
    pub com: [f64; 2],
    /// Its height `z_c` above the floor [m], when known (tipping needs it).
    pub com_height: Option<f64>,
    /// Gravitational acceleration `g` [m/s^2].
    pub g: f64,
}

/// `P a = (a_x - c_y a_z, a_y + c_x a_z)`: the acceleration of the centre of
/// mass `c` of a base at rest accelerating at `a` (SPEC 11.3).
#[must_use]
#[inline(always)]
pub fn com_acceleration(a: [f64; 3], c: [f64; 2]) -> [f64; 2] {
    [a[0] - c[1] * a[2], a[1] + c[0] * a[2]]
}

/// The largest `|v|` over the zonogon `{ sum_j lambda_j g_j : |lambda_j| <= 1 }`
/// of the planar generators `g` (SPEC 11.3's `linear_max`).
///
/// A zonogon's boundary, counter-clockwise, has the edges `2 g_(1), ..,
/// 2 g_(G), -2 g_(1), .., -2 g_(G)` with the generators turned into the upper
/// half-plane and sorted by angle, so half of its vertices are
/// `-S + 2 (g_(1) + .. + g_(k))`, `k = 0 .. G` (`S` their sum) and the others
/// their negatives: the largest `|v|` is the largest of these. `O(G log G)`
/// with no trigonometry (angles compared by cross products), allocation free
/// up to 32 generators. Zero generators are left out. 0 without a non-zero
/// generator; NaN when a generator is not finite.
#[must_use]
pub fn zonogon_max_norm(g: &[[f64; 2]]) -> f64 {
    if g.iter().flatten().any(|v| !v.is_finite()) {
        return f64::NAN;
    }
    let mut stack = [[0.0; 2]; 32];
    let mut heap = Vec::new();
    let buf: &mut [[f64; 2]] = if g.len() <= stack.len() {
        &mut stack[..g.len()]
    } else {
        heap.resize(g.len(), [0.0; 2]);
        &mut heap
    };
    let mut sum = [0.0, 0.0];
    let mut len = 0;
    // A zero generator adds nothing, and it would compare equal to every
    // other in the sort below (its cross products are 0), which stops an
    // insertion sort from moving a generator past it: it is left out.
    for v in g.iter().filter(|v| v[0] != 0.0 || v[1] != 0.0) {
        // Into the upper half-plane: angle in [0, pi).
        let o = if v[1] < 0.0 || (v[1] == 0.0 && v[0] < 0.0) {
            [-v[0], -v[1]]
        } else {
            *v
        };
        buf[len] = o;
        len += 1;
        sum[0] += o[0];
        sum[1] += o[1];
    }
    let buf = &mut buf[..len];
    // Insertion sort by angle: a before b when a x b > 0 (a strict weak
    // order of non-zero vectors in a half-plane; parallel ones compare equal).
    for i in 1..buf.len() {
        let x = buf[i];
        let mut j = i;
        while j > 0 && buf[j - 1][0] * x[1] - buf[j - 1][1] * x[0] < 0.0 {
            buf[j] = buf[j - 1];
            j -= 1;
        }
        buf[j] = x;
    }
    // The walk from `-S` ends at `S`, of the same norm.
    let mut v = [-sum[0], -sum[1]];
    let mut best = v[0] * v[0] + v[1] * v[1];
    for a in buf.iter() {
        v[0] += 2.0 * a[0];
        v[1] += 2.0 * a[1];
        best = best.max(v[0] * v[0] + v[1] * v[1]);
    }
    best.sqrt()
}

/// SPEC 8's `a_tip` and SPEC 11.3's `tip_ratio` at one sample, from the
/// contact hull `hull` (counter-clockwise, as from
/// [`crate::stability::convex_hull`]), the centre-of-mass generators
/// `gens` (`P a_j`), the centre of mass `c`, its height `z_c` and gravity `g`.
///
/// `a_tip = g d / z_c` with `d` the signed distance from `c` to the hull
/// ([`crate::stability::signed_distance`]); `tip_ratio` is, over the edges,
/// the largest `sum_j |m_e . g_j| z_c / (g d_e)`, `m_e` the edge's outward
/// unit normal and `d_e = m_e . (v_e - c)` the distance from `c` to its line.
/// `tip_ratio` is infinite when some `d_e <= 0` (the centre of mass on or
/// outside an edge's line) or the hull has fewer than three vertices (no
/// inside), NaN when a generator is NaN.
#[must_use]
pub fn tip_values(
    hull: &[[f64; 2]],
    gens: &[[f64; 2]],
    c: [f64; 2],
    z_c: f64,
    g: f64,
) -> (f64, f64) {
    let outside = || {
        (
            g * crate::stability::signed_distance(hull, c) / z_c,
            f64::INFINITY,
        )
    };
    if hull.len() < 3 {
        return outside();
    }
    let mut worst = 0.0_f64;
    let mut nearest = f64::INFINITY;
    for i in 0..hull.len() {
        let (a, b) = (hull[i], hull[(i + 1) % hull.len()]);
        let (tx, ty) = (b[0] - a[0], b[1] - a[1]);
        let len = (tx * tx + ty * ty).sqrt();
        let m = [ty / len, -tx / len];
        let d = m[0] * (a[0] - c[0]) + m[1] * (a[1] - c[1]);
        if d.is_nan() || d <= 0.0 {
            return outside();
        }
        let reach: f64 = gens.iter().map(|v| (m[0] * v[0] + m[1] * v[1]).abs()).sum();
        worst = worst.max(reach / d);
        nearest = nearest.min(d);
    }
    let ratio = if gens.iter().flatten().any(|v| v.is_nan()) {
        f64::NAN
    } else {
        worst * z_c / g
    };
    // Inside a convex polygon the nearest boundary point lies on the nearest
    // edge's line: `d = min_e d_e`.
    (g * nearest / z_c, ratio)
}

/// `slip_ratio = linear_max / (mu g)` (SPEC 11.3): the whole weight shares
/// the friction `mu` (no load transfer between wheels).
#[must_use]
pub fn slip_ratio(linear_max: f64, mu: f64, g: f64) -> f64 {
    linear_max / (mu * g)
}

/// `safe = min(linear_min, tip_over, mu g)` [m/s^2] (SPEC 11.3; without a
/// centre-of-mass height `min(linear_min, mu g)`): an acceleration limit for
/// every direction that the motors can produce and that neither tips nor
/// slips the base. NaN when an input is NaN.
#[must_use]
pub fn safe(linear_min: f64, tip_over: Option<f64>, mu: f64, g: f64) -> f64 {
    let vals = [linear_min, tip_over.unwrap_or(f64::INFINITY), mu * g];
    if vals.iter().any(|v| v.is_nan()) {
        return f64::NAN;
    }
    vals.into_iter().fold(f64::INFINITY, f64::min)
}

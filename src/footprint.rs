//! The footprint of a base (SPEC 11.1): the chassis outline, the circle
//! each caster sweeps about its steering axis, and the constraints that
//! every swept circle lies inside the outline (`caster_inside`) and clear of
//! the others (`caster_clearance`).
//!
//! - [`GeometrySpec`] is the top-level `geometry` block of a file (serde,
//!   `deny_unknown_fields`), checked into a [`Geometry`] by
//!   [`GeometrySpec::validate`].
//! - [`Polygon`] is a validated simple polygon (at least 3 vertices, at most
//!   [`MAX_OUTLINE_VERTICES`], finite, no self-intersection, non-degenerate
//!   area), stored counter-clockwise, with its signed distance
//!   [`Polygon::signed_distance`] (positive inside).
//! - [`swept_radius`] is `s = max(sqrt((b + r)^2 + (t/2)^2), housing_radius)`;
//!   [`Geometry::caster_inside`] and [`Geometry::caster_clearance`] are the
//!   two constraint values `g` (feasible when `g <= 0`). Both are allocation
//!   free: `O(N V)` and `O(N^2)` for `N` casters and `V` outline vertices.
//!
//! Lengths in metres, in the base frame {B}.

use std::fmt;

use serde::de::{self, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::error::compact;
use crate::model::{CasterParams, steering_axis_position};
use crate::stability::dist_to_segment;

/// Most vertices an outline polygon may have (the simplicity check is
/// quadratic in them).
pub const MAX_OUTLINE_VERTICES: usize = 1024;

/// Largest coordinate or rectangle side accepted [m]: a base is not a
/// kilometre wide, and the bound keeps every product finite.
pub const MAX_COORDINATE: f64 = 1000.0;

/// `geometry.outline` as written: `{"rectangle": [length_x, width_y]}`
/// (centred on the base centre, sides along the axes of {B}) or
/// `{"polygon": [[x, y], ...]}` (a simple polygon in {B}, either
/// orientation).
#[derive(Clone, Debug, PartialEq)]
pub enum Outline {
    Rectangle([f64; 2]),
    Polygon(Vec<[f64; 2]>),
}

const OUTLINE_EXPECTED: &str =
    "{\"rectangle\": [length_x, width_y]} or {\"polygon\": [[x, y], ...]}";

impl Serialize for Outline {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(1))?;
        match self {
            Outline::Rectangle(lw) => m.serialize_entry("rectangle", lw)?,
            Outline::Polygon(v) => m.serialize_entry("polygon", v)?,
        }
        m.end()
    }
}

/// One vertex `[x, y]`, with a message that says so when it is not.
struct Vertex([f64; 2]);

impl<'de> Deserialize<'de> for Vertex {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Vertex;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a vertex [x, y] of two numbers")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vertex, A::Error> {
                let mut xy = [0.0; 2];
                for (i, v) in xy.iter_mut().enumerate() {
                    *v = seq.next_element()?.ok_or_else(|| {
                        de::Error::custom(format!("a vertex is [x, y], two numbers (got {i})"))
                    })?;
                }
                if seq.next_element::<de::IgnoredAny>()?.is_some() {
                    return Err(de::Error::custom(
                        "a vertex is [x, y], two numbers (got more)",
                    ));
                }
                Ok(Vertex(xy))
            }
        }
        d.deserialize_seq(V)
    }
}

/// A list of vertices read with a bound on its length, so that a hostile
/// file cannot make the reader allocate what it asks for.
struct Vertices(Vec<[f64; 2]>);

impl<'de> Deserialize<'de> for Vertices {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Vertices;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a list of [x, y] vertices")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vertices, A::Error> {
                let mut v = Vec::new();
                while let Some(Vertex(p)) = seq.next_element::<Vertex>()? {
                    if v.len() >= MAX_OUTLINE_VERTICES {
                        return Err(de::Error::custom(format!(
                            "at most {MAX_OUTLINE_VERTICES} vertices"
                        )));
                    }
                    v.push(p);
                }
                Ok(Vertices(v))
            }
        }
        d.deserialize_seq(V)
    }
}

impl<'de> Deserialize<'de> for Outline {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Outline;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str(OUTLINE_EXPECTED)
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Outline, A::Error> {
                let mut out: Option<Outline> = None;
                while let Some(key) = map.next_key::<String>()? {
                    let next = match key.as_str() {
                        "rectangle" => Outline::Rectangle(map.next_value()?),
                        "polygon" => Outline::Polygon(map.next_value::<Vertices>()?.0),
                        _ => return Err(de::Error::unknown_field(&key, &["rectangle", "polygon"])),
                    };
                    if out.is_some() {
                        return Err(de::Error::custom(format!(
                            "give one of {OUTLINE_EXPECTED}, not both"
                        )));
                    }
                    out = Some(next);
                }
                out.ok_or_else(|| {
                    de::Error::custom(format!("expected {OUTLINE_EXPECTED} (got an empty object)"))
                })
            }
        }
        d.deserialize_map(V)
    }
}

/// The top-level `geometry` block (SPEC 11.1).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeometrySpec {
    /// The chassis outline; without it there is no footprint constraint.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outline: Option<Outline>,
    /// The gap `c` kept between a swept circle and the outline, and between
    /// two swept circles [m] (default 0).
    #[serde(default, skip_serializing_if = "crate::strict::is_zero")]
    pub clearance: f64,
    /// Smallest radius swept about a steering axis [m]: the housing or
    /// fork, when it reaches beyond the wheel (default 0).
    #[serde(default, skip_serializing_if = "crate::strict::is_zero")]
    pub housing_radius: f64,
}

/// A validated simple polygon, vertices counter-clockwise.
#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    vertices: Vec<[f64; 2]>,
}

#[inline]
fn cross3(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Whether `q`, known collinear with segment `a b`, lies on it.
#[inline]
fn on_segment(a: [f64; 2], b: [f64; 2], q: [f64; 2]) -> bool {
    q[0] >= a[0].min(b[0])
        && q[0] <= a[0].max(b[0])
        && q[1] >= a[1].min(b[1])
        && q[1] <= a[1].max(b[1])
}

/// Whether the closed segments `a b` and `c d` share a point.
fn segments_meet(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let d1 = cross3(c, d, a);
    let d2 = cross3(c, d, b);
    let d3 = cross3(a, b, c);
    let d4 = cross3(a, b, d);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on_segment(c, d, a))
        || (d2 == 0.0 && on_segment(c, d, b))
        || (d3 == 0.0 && on_segment(a, b, c))
        || (d4 == 0.0 && on_segment(a, b, d))
}

/// Twice the signed area (shoelace), positive counter-clockwise.
fn twice_area(v: &[[f64; 2]]) -> f64 {
    let n = v.len();
    (0..n)
        .map(|i| {
            let (a, b) = (v[i], v[(i + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum()
}

impl Polygon {
    /// Validates `vertices` as a simple polygon (SPEC 11.1): at least 3 and
    /// at most [`MAX_OUTLINE_VERTICES`] vertices, every coordinate finite
    /// and within [`MAX_COORDINATE`], no two consecutive vertices equal, no
    /// two edges meeting except neighbours at their shared vertex (and
    /// those not folding back), and a non-degenerate area. On failure the
    /// error names the vertex index (`Some(i)`) or the whole polygon.
    pub fn new(mut vertices: Vec<[f64; 2]>) -> Result<Self, (Option<usize>, String)> {
        let n = vertices.len();
        if n < 3 {
            return Err((
                None,
                format!("a polygon needs at least 3 vertices (got {n})"),
            ));
        }
        if n > MAX_OUTLINE_VERTICES {
            return Err((None, format!("at most {MAX_OUTLINE_VERTICES} vertices")));
        }
        for (i, p) in vertices.iter().enumerate() {
            for &x in p {
                if !x.is_finite() || x.abs() > MAX_COORDINATE {
                    return Err((
                        Some(i),
                        format!(
                            "coordinates must be finite numbers within +-{MAX_COORDINATE} m (got {})",
                            compact(x)
                        ),
                    ));
                }
            }
        }
        for i in 0..n {
            if vertices[i] == vertices[(i + 1) % n] {
                return Err((
                    Some((i + 1) % n),
                    format!("repeats vertex {i} (an edge of zero length)"),
                ));
            }
        }
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in &vertices {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let diag2 = (hi[0] - lo[0]).powi(2) + (hi[1] - lo[1]).powi(2);
        let no_area = || (None, "has no area (its vertices are collinear)".to_string());
        // All on one line: say so before the edges' overlaps would.
        let far = (1..n)
            .max_by(|&i, &j| {
                let d = |k: usize| {
                    (vertices[k][0] - vertices[0][0]).hypot(vertices[k][1] - vertices[0][1])
                };
                d(i).total_cmp(&d(j))
            })
            .unwrap_or(1);
        if vertices
            .iter()
            .all(|&q| cross3(vertices[0], vertices[far], q).abs() <= 1e-12 * diag2)
        {
            return Err(no_area());
        }
        for i in 0..n {
            let (a, b) = (vertices[i], vertices[(i + 1) % n]);
            for j in i + 1..n {
                let (c, d) = (vertices[j], vertices[(j + 1) % n]);
                let adjacent = j == i + 1 || (i == 0 && j == n - 1);
                let meet = if adjacent {
                    // Neighbours share one vertex; they may not overlap
                    // (fold back along each other).
                    let (s, e, f) = if j == i + 1 { (b, a, d) } else { (a, b, c) };
                    cross3(s, e, f) == 0.0
                        && (e[0] - s[0]) * (f[0] - s[0]) + (e[1] - s[1]) * (f[1] - s[1]) > 0.0
                } else {
                    segments_meet(a, b, c, d)
                };
                if meet {
                    return Err((
                        None,
                        format!(
                            "is self-intersecting: edge {i}-{} meets edge {j}-{} (a simple polygon is needed)",
                            (i + 1) % n,
                            (j + 1) % n
                        ),
                    ));
                }
            }
        }
        let area2 = twice_area(&vertices);
        if area2.abs() <= 1e-9 * diag2 {
            return Err((
                None,
                "has next to no area (a sliver): give the outline's real shape".to_string(),
            ));
        }
        if area2 < 0.0 {
            vertices.reverse();
        }
        Ok(Polygon { vertices })
    }

    /// The rectangle `length_x` by `width_y` centred on the origin, sides
    /// along the axes; each side finite in `(0, MAX_COORDINATE]`.
    pub fn rectangle(length_x: f64, width_y: f64) -> Result<Self, String> {
        for (what, v) in [("length_x", length_x), ("width_y", width_y)] {
            if !v.is_finite() || v <= 0.0 || v > MAX_COORDINATE {
                return Err(format!(
                    "{what} must be a finite number in (0, {MAX_COORDINATE}] m (got {})",
                    compact(v)
                ));
            }
        }
        let (x, y) = (0.5 * length_x, 0.5 * width_y);
        Ok(Polygon {
            vertices: vec![[-x, -y], [x, -y], [x, y], [-x, y]],
        })
    }

    /// The vertices, counter-clockwise.
    #[must_use]
    pub fn vertices(&self) -> &[[f64; 2]] {
        &self.vertices
    }

    /// The enclosed area [m^2].
    #[must_use]
    pub fn area(&self) -> f64 {
        0.5 * twice_area(&self.vertices)
    }

    /// Whether `q` is inside (even-odd rule; a point on the boundary may
    /// count either way, its distance is 0).
    #[must_use]
    pub fn contains(&self, q: [f64; 2]) -> bool {
        let v = &self.vertices;
        let n = v.len();
        let mut inside = false;
        for i in 0..n {
            let (a, b) = (v[i], v[(i + 1) % n]);
            if (a[1] > q[1]) != (b[1] > q[1]) {
                let x = a[0] + (q[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if q[0] < x {
                    inside = !inside;
                }
            }
        }
        inside
    }

    /// Signed distance from `q` to the boundary [m]: positive inside,
    /// negative outside (SPEC 11.1's `d_i`). Allocation free.
    #[must_use]
    pub fn signed_distance(&self, q: [f64; 2]) -> f64 {
        let v = &self.vertices;
        let n = v.len();
        let d = (0..n)
            .map(|i| dist_to_segment(q, v[i], v[(i + 1) % n]))
            .fold(f64::INFINITY, f64::min);
        if self.contains(q) { d } else { -d }
    }
}

/// The validated `geometry` block.
#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    /// The outline, when given.
    pub outline: Option<Polygon>,
    /// `clearance` `c` [m].
    pub clearance: f64,
    /// `housing_radius` [m].
    pub housing_radius: f64,
}

/// The radius each caster sweeps about its steering axis (SPEC 11.1): the
/// wheel's plan rectangle (`2 r` along the heading, `t` across, centred on
/// the contact point that trails the axis by `b`) reaches
/// `sqrt((b + r)^2 + (t/2)^2)`, and the housing `housing_radius`:
/// `s = max(sqrt((b + r)^2 + (t/2)^2), housing_radius)` [m].
#[must_use]
#[inline]
pub fn swept_radius(p: &CasterParams, housing_radius: f64) -> f64 {
    (p.b + p.r).hypot(0.5 * p.t).max(housing_radius)
}

impl GeometrySpec {
    /// Checks the block; on failure the key path from the file root
    /// (`geometry.outline.polygon[2]`) and what is wrong with it.
    /// `clearance` and `housing_radius` finite and `>= 0`; the outline as
    /// [`Polygon::new`] and [`Polygon::rectangle`] say.
    pub fn validate(&self) -> Result<Geometry, (String, String)> {
        for (key, v) in [
            ("clearance", self.clearance),
            ("housing_radius", self.housing_radius),
        ] {
            if !v.is_finite() || !(0.0..=MAX_COORDINATE).contains(&v) {
                return Err((
                    format!("geometry.{key}"),
                    format!(
                        "must be a finite number in [0, {MAX_COORDINATE}] m (got {})",
                        compact(v)
                    ),
                ));
            }
        }
        let outline = match &self.outline {
            None => None,
            Some(Outline::Rectangle([l, w])) => Some(
                Polygon::rectangle(*l, *w)
                    .map_err(|m| ("geometry.outline.rectangle".to_string(), m))?,
            ),
            Some(Outline::Polygon(v)) => Some(Polygon::new(v.clone()).map_err(|(i, m)| {
                let key = match i {
                    Some(i) => format!("geometry.outline.polygon[{i}]"),
                    None => "geometry.outline.polygon".to_string(),
                };
                (key, m)
            })?),
        };
        Ok(Geometry {
            outline,
            clearance: self.clearance,
            housing_radius: self.housing_radius,
        })
    }
}

impl Geometry {
    /// The swept radius `s` of modules `p` ([`swept_radius`]) [m].
    #[must_use]
    #[inline]
    pub fn swept_radius(&self, p: &CasterParams) -> f64 {
        swept_radius(p, self.housing_radius)
    }

    /// The smallest signed distance `min_i d_i` from a steering axis to the
    /// outline [m] (positive inside); `None` without an outline.
    #[must_use]
    pub fn edge_distance_min(&self, p: &CasterParams, betas: &[f64]) -> Option<f64> {
        let outline = self.outline.as_ref()?;
        Some(
            betas
                .iter()
                .map(|&b| outline.signed_distance(steering_axis_position(p.h, b)))
                .fold(f64::INFINITY, nan_min),
        )
    }

    /// `caster_inside` (SPEC 11.1): `g = max_i (s + c - d_i) / (s + c)`
    /// with `d_i` the signed distance from steering axis `p_i` to the
    /// outline, that is `(s + c - min_i d_i) / (s + c)`; `None` without an
    /// outline. Allocation free.
    #[must_use]
    pub fn caster_inside(&self, p: &CasterParams, betas: &[f64]) -> Option<f64> {
        let sc = self.swept_radius(p) + self.clearance;
        self.edge_distance_min(p, betas).map(|d| (sc - d) / sc)
    }

    /// `caster_clearance` (SPEC 11.1, `N >= 2`):
    /// `g = max_{i<j} (2 s + c - |p_i - p_j|) / (2 s + c)`, that is with the
    /// smallest spacing [`axis_spacing_min`]; `None` without an outline or
    /// with fewer than 2 casters. Allocation free.
    #[must_use]
    pub fn caster_clearance(&self, p: &CasterParams, betas: &[f64]) -> Option<f64> {
        self.outline.as_ref()?;
        let gap = 2.0 * self.swept_radius(p) + self.clearance;
        axis_spacing_min(p.h, betas).map(|d| (gap - d) / gap)
    }
}

/// The smallest distance between two steering axes `|p_i - p_j|` [m];
/// `None` for fewer than 2. Allocation free.
#[must_use]
pub fn axis_spacing_min(h: f64, betas: &[f64]) -> Option<f64> {
    if betas.len() < 2 {
        return None;
    }
    let mut d = f64::INFINITY;
    for (i, &bi) in betas.iter().enumerate() {
        let pi = steering_axis_position(h, bi);
        for &bj in &betas[..i] {
            let pj = steering_axis_position(h, bj);
            d = nan_min(d, (pi[0] - pj[0]).hypot(pi[1] - pj[1]));
        }
    }
    Some(d)
}

/// `min` that keeps a NaN (a NaN constraint must not vanish in a minimum).
#[inline]
fn nan_min(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.min(b)
    }
}

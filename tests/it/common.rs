//! What the binary-running test files share: the crate root and the real
//! `isocaster` executable run from it.

use std::path::PathBuf;
use std::process::{Command, Output};

/// The crate root (where `problems/` and `results/` are).
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The `isocaster` binary, to be run from the crate root.
pub fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_isocaster"));
    c.current_dir(root());
    c
}

/// Runs `isocaster ARGS` from the crate root.
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("run isocaster")
}

/// [`run`] with extra environment variables.
pub fn run_env(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut c = bin();
    c.args(args);
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("run isocaster")
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The contents of every `<text>` element of an SVG, trimmed, in order.
pub fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect()
}

/// One element of an SVG as plotters writes it: its attributes, and its
/// position among the SVG's elements (document order, so drawing order).
#[derive(Debug)]
pub struct SvgElement {
    pub order: usize,
    pub attrs: std::collections::BTreeMap<String, String>,
}

impl SvgElement {
    /// Attribute `name` ("" when absent).
    pub fn attr(&self, name: &str) -> &str {
        self.attrs.get(name).map_or("", String::as_str)
    }

    /// The `points` of a polyline or polygon, in pixels.
    pub fn points(&self) -> Vec<(f64, f64)> {
        self.attr("points")
            .split_whitespace()
            .filter_map(|p| {
                let (x, y) = p.split_once(',')?;
                Some((x.parse().ok()?, y.parse().ok()?))
            })
            .collect()
    }
}

/// Every `<tag ...>` element of `svg` with its attributes (`name="value"`).
pub fn svg_elements(svg: &str, tag: &str) -> Vec<SvgElement> {
    svg.split('<')
        .enumerate()
        .filter_map(|(order, e)| {
            let rest = e.strip_prefix(tag)?.strip_prefix(' ')?;
            let rest = &rest[..rest.find('>').unwrap_or(rest.len())];
            let mut attrs = std::collections::BTreeMap::new();
            for part in rest.split('"').collect::<Vec<_>>().chunks(2) {
                if let [k, v] = part {
                    let k = k.trim().trim_end_matches('=');
                    attrs.insert(k.to_string(), v.to_string());
                }
            }
            Some(SvgElement { order, attrs })
        })
        .collect()
}

/// One plot of an SVG figure (a panel): its numeric tick labels as
/// `(pixel, value)` pairs, x from the centred labels under the axis and y
/// from the right-aligned labels left of it, and its data series (the
/// polylines of at least 3 points) in drawing order, in pixels.
#[derive(Debug)]
pub struct Plot {
    pub x_ticks: Vec<(f64, f64)>,
    pub y_ticks: Vec<(f64, f64)>,
    pub series: Vec<Vec<(f64, f64)>>,
}

/// The value at `pixel` of an axis whose ticks are `ticks`: the least
/// squares line through them, which must hold every tick to a pixel (the
/// axis is linear and its labels are where they say).
pub fn axis_value(ticks: &[(f64, f64)], pixel: f64) -> f64 {
    assert!(ticks.len() >= 2, "an axis needs two ticks: {ticks:?}");
    let n = ticks.len() as f64;
    let (mv, mp) = (
        ticks.iter().map(|t| t.1).sum::<f64>() / n,
        ticks.iter().map(|t| t.0).sum::<f64>() / n,
    );
    let slope = ticks.iter().map(|t| (t.1 - mv) * (t.0 - mp)).sum::<f64>()
        / ticks.iter().map(|t| (t.1 - mv).powi(2)).sum::<f64>();
    for t in ticks {
        assert!(
            (mp + slope * (t.1 - mv) - t.0).abs() <= 1.0,
            "tick {t:?} off the axis line: {ticks:?}"
        );
    }
    mv + (pixel - mp) / slope
}

/// The value of one pixel on an axis (its resolution).
pub fn axis_per_pixel(ticks: &[(f64, f64)]) -> f64 {
    (axis_value(ticks, 1.0) - axis_value(ticks, 0.0)).abs()
}

/// The plots of `svg` that start at the `<text>` elements `titles` (each
/// plot's elements run from its title to the next title).
pub fn svg_plots(svg: &str, titles: &[&str]) -> Vec<Plot> {
    let texts: Vec<(SvgElement, String)> = svg_elements(svg, "text")
        .into_iter()
        .zip(svg_texts(svg))
        .collect();
    let starts: Vec<usize> = titles
        .iter()
        .map(|t| {
            texts
                .iter()
                .find(|(_, s)| s == t)
                .unwrap_or_else(|| panic!("no title {t:?}"))
                .0
                .order
        })
        .collect();
    let lines = svg_elements(svg, "polyline");
    starts
        .iter()
        .enumerate()
        .map(|(k, &from)| {
            let to = starts.get(k + 1).copied().unwrap_or(usize::MAX);
            let inside = |o: usize| (from..to).contains(&o);
            let ticks = |anchor: &str, coord: &str| -> Vec<(f64, f64)> {
                texts
                    .iter()
                    .filter(|(e, _)| inside(e.order) && e.attr("text-anchor") == anchor)
                    .filter_map(|(e, s)| Some((e.attr(coord).parse().ok()?, s.parse().ok()?)))
                    .collect()
            };
            Plot {
                x_ticks: ticks("middle", "x"),
                y_ticks: ticks("end", "y"),
                series: lines
                    .iter()
                    .filter(|l| inside(l.order))
                    .map(SvgElement::points)
                    .filter(|p| p.len() >= 3)
                    .collect(),
            }
        })
        .collect()
}

/// Checks that `series` (pixels) of `plot` draws the data `(x, y)`
/// (sorted by x): every point, read against the plot's own tick labels,
/// lies on the data within 1.5 pixels, allowing for the half pixel of
/// rounding in x (the data's range over that window).
pub fn assert_draws(plot: &Plot, series: &[(f64, f64)], data: &[(f64, f64)], what: &str) {
    let (dx, dy) = (axis_per_pixel(&plot.x_ticks), axis_per_pixel(&plot.y_ticks));
    let at = |x: f64| -> f64 {
        let i = data.partition_point(|p| p.0 < x).clamp(1, data.len() - 1);
        let (a, b) = (data[i - 1], data[i]);
        let s = ((x - a.0) / (b.0 - a.0)).clamp(0.0, 1.0);
        a.1 + s * (b.1 - a.1)
    };
    for &(px, py) in series {
        let (x, y) = (axis_value(&plot.x_ticks, px), axis_value(&plot.y_ticks, py));
        let window: Vec<f64> = (0..=10)
            .map(|j| at(x - dx + 0.2 * dx * j as f64))
            .chain(data.iter().filter(|p| (p.0 - x).abs() <= dx).map(|p| p.1))
            .collect();
        let lo = window.iter().copied().fold(f64::INFINITY, f64::min) - 1.5 * dy;
        let hi = window.iter().copied().fold(f64::NEG_INFINITY, f64::max) + 1.5 * dy;
        assert!(
            (lo..=hi).contains(&y),
            "{what}: pixel ({px}, {py}) reads ({x}, {y}), the data there is in [{lo}, {hi}]"
        );
    }
    // The ends of the curve are the data's.
    let (first, last) = (series[0], series[series.len() - 1]);
    assert!(
        (axis_value(&plot.x_ticks, first.0) - data[0].0).abs() <= 1.5 * dx,
        "{what}"
    );
    assert!(
        (axis_value(&plot.x_ticks, last.0) - data[data.len() - 1].0).abs() <= 1.5 * dx,
        "{what}"
    );
}

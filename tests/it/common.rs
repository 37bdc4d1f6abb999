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

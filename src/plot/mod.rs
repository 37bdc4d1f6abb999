//! SVG plots for reports (thesis chapters 3–4 figures), drawn with `plotters`.
//!
//! Every function renders one figure into an SVG document held in a `String`
//! (callers write it out atomically with [`crate::io`]). The figures follow
//! one house style: white background, a title, labelled axes with units in
//! the caller's labels, light grid, a fixed colour palette (red is kept for
//! reference lines such as the isotropy circle `κ = 1`), and a legend when
//! there is more than one entry. Legends never cover data: they are placed in
//! the emptiest corner of the plot, the y range is stretched to make room,
//! or they go into a column beside the plot.
//!
//! Non-finite values (NaN, ±inf) are skipped: a line is broken where they
//! occur; on logarithmic axes, non-positive values are skipped likewise. A
//! plot without any finite data still renders (empty axes marked "no data").
//!
//! Text: the crate uses plotters without its font rasteriser (no `ttf`), so
//! text is written as SVG `<text>` elements in the generic `sans-serif`
//! family and drawn by whatever renders the SVG; layout uses an estimate of
//! the text width. Greek letters (κ, φ, β) and `°` are plain UTF-8 and
//! render in any common sans-serif font.
//!
//! Layout, by concern: `polar` ([`cnpp`]), `lines` ([`lines()`],
//! [`panels`]), `heatmap` ([`heatmap()`]), `geometry` ([`ellipses`],
//! [`base_picture`]); below them the primitives they share: `chart`
//! (canvas, fonts, frames), `axis` (ticks and their labels), `legend`,
//! `style` (palette, markers, the [`Look`] of curves that coincide). Numbers in labels come from
//! [`crate::format`].

use std::ops::Range;

use anyhow::{Result, bail, ensure};
use plotters::coord::Shift;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::FontTransform;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::format;
use crate::kinematics::Ellipse;

/// Default size of a single figure, in pixels.
pub const DEFAULT_SIZE: (u32, u32) = (800, 600);

/// Series colours, in order (Tableau 10 without its red, which is kept for
/// reference lines).
const PALETTE: [RGBColor; 9] = [
    RGBColor(31, 119, 180),  // blue
    RGBColor(255, 127, 14),  // orange
    RGBColor(44, 160, 44),   // green
    RGBColor(148, 103, 189), // purple
    RGBColor(140, 86, 75),   // brown
    RGBColor(227, 119, 194), // pink
    RGBColor(127, 127, 127), // grey
    RGBColor(188, 189, 34),  // olive
    RGBColor(23, 190, 207),  // cyan
];
/// The first three series colours, by name, for figures drawn outside
/// this module in the house style ([`crate::report`]).
pub const BLUE: RGBColor = PALETTE[0];
pub const ORANGE: RGBColor = PALETTE[1];
pub const GREEN: RGBColor = PALETTE[2];
/// Reference lines: isotropy circle, `hline`.
pub const REF_RED: RGBColor = RGBColor(214, 39, 40);
pub const AXIS_GREY: RGBColor = RGBColor(60, 60, 60);
pub const GRID_BOLD: RGBColor = RGBColor(215, 215, 215);
pub const GRID_LIGHT: RGBColor = RGBColor(238, 238, 238);
const TEXT_GREY: RGBColor = RGBColor(90, 90, 90);
/// Curves in the background ([`LineOpts::muted_from`]).
const MUTED_GREY: RGBColor = RGBColor(175, 175, 175);
const MASK_FILL: RGBColor = RGBColor(185, 185, 185);
const MASK_HATCH: RGBColor = RGBColor(110, 110, 110);
/// The font of every figure's text.
pub const FONT_FAMILY: &str = "sans-serif";
/// Estimated advance of one character, in units of the font size.
const CHAR_W: f64 = 0.6;
/// Most legend rows shown; the rest are summarised in one row.
const LEGEND_MAX_ROWS: usize = 14;

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
type Axis1 = TickedCoord;
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<Axis1, Axis1>>;

/// A labelled data series: `(label, points)`.
pub type Series = (String, Vec<(f64, f64)>);

mod axis;
mod chart;
pub mod front;
pub mod geometry;
pub mod heatmap;
mod legend;
pub mod lines;
pub mod polar;
mod style;
#[cfg(test)]
mod tests;

use axis::*;
use chart::*;
use legend::*;
use style::*;

pub use axis::log_above;
pub use front::{Front, FrontPoint, front};
pub use geometry::{FootprintFigure, base_picture, ellipses, footprint_picture};
pub use heatmap::{Heatmap, heatmap};
pub use lines::{LineOpts, Panel, lines, panels, panels_with_limits, steps};
pub use polar::{cnpp, cnpp_with_looks};
pub use style::Look;

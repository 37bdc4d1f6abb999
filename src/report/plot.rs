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

use std::ops::Range;

use anyhow::{Result, bail, ensure};
use plotters::coord::Shift;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::FontTransform;
use plotters::style::text_anchor::{HPos, Pos, VPos};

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
/// Reference lines: isotropy circle, `hline`.
const REF_RED: RGBColor = RGBColor(214, 39, 40);
const AXIS_GREY: RGBColor = RGBColor(60, 60, 60);
const GRID_BOLD: RGBColor = RGBColor(215, 215, 215);
const GRID_LIGHT: RGBColor = RGBColor(238, 238, 238);
const TEXT_GREY: RGBColor = RGBColor(90, 90, 90);
const MASK_FILL: RGBColor = RGBColor(185, 185, 185);
const MASK_HATCH: RGBColor = RGBColor(110, 110, 110);
const FONT_FAMILY: &str = "sans-serif";
/// Estimated advance of one character, in units of the font size.
const CHAR_W: f64 = 0.6;
/// Most legend rows shown; the rest are summarised in one row.
const LEGEND_MAX_ROWS: usize = 14;

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
type Axis1 = TickedCoord;
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<Axis1, Axis1>>;

/// A labelled data series: `(label, points)`.
pub type Series = (String, Vec<(f64, f64)>);

// ---------------------------------------------------------------------------
// Public API
// ---------------------------------------------------------------------------

/// Options of [`lines`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LineOpts {
    /// Logarithmic x axis (non-positive x values are skipped).
    pub log_x: bool,
    /// Logarithmic y axis (non-positive y values are skipped).
    pub log_y: bool,
    /// Draw a marker at every data point (a different shape per series).
    pub markers: bool,
    /// Horizontal reference line `(y, label)`, dashed red across the plot,
    /// e.g. `(1.0, "isotropy (κ = 1)")`.
    pub hline: Option<(f64, String)>,
}

/// One panel of [`panels`]: a line plot with its own title and axes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Panel {
    /// Panel title, e.g. "Drive rates".
    pub title: String,
    /// x axis label with unit, e.g. `"time t [s]"`.
    pub x_label: String,
    /// y axis label with unit, e.g. `"drive rate ρ̇ [rad/s]"`.
    pub y_label: String,
    /// `(label, points)` per series, e.g. one per wheel.
    pub series: Vec<Series>,
}

/// Options of [`heatmap_with`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HeatmapOpts {
    /// Logarithmic colour scale (non-positive cells are left blank), for
    /// values spanning decades such as condition numbers near singularity.
    pub log_z: bool,
    /// Fixed colour range `(min, max)`; values outside are drawn with the
    /// end colours. Default: the range of the finite, feasible cells.
    pub z_range: Option<(f64, f64)>,
}

/// Condition number polar plot (CNPP, thesis Figs. 3.9, 4.21): each series
/// `(label, points)` with points `(angle [rad], κ)` is drawn as a polar
/// curve `x = κ cos(angle)`, `y = κ sin(angle)` with equal aspect ratio; the
/// curve is closed when its samples go round the full circle.
///
/// Drawn with it: the isotropy circle `κ = 1` in red, polar grid rings with
/// their κ values, spokes every 30° labelled in degrees, and the legend in
/// a column to the right. With `clip = Some(c)`, κ above `c` (and +inf) is
/// drawn at `c` and a dashed grey ring marks `c` ("singular region (clipped
/// at c)"). The radial range covers 1, the largest κ and the clip ring.
/// NaN and, without a clip, infinite values break the curve.
///
/// `angle_label` names the polar angle in the legend, e.g. `"steering
/// angle φ [°]"` or `"joint angle θ2 [°]"`.
///
/// # Errors
/// If `clip` is not a finite number > 0, or drawing fails.
pub fn cnpp(
    title: &str,
    series: &[Series],
    clip: Option<f64>,
    angle_label: &str,
) -> Result<String> {
    if let Some(c) = clip {
        ensure!(
            c.is_finite() && c > 0.0,
            "cnpp: clip must be finite and > 0, got {c}"
        );
    }
    // Polar samples -> Cartesian polylines.
    let mut curves: Vec<Vec<Vec<(f64, f64)>>> = Vec::with_capacity(series.len());
    let mut r_max: f64 = 1.0;
    for (_, pts) in series {
        let mut segs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        let mut angles = Vec::new();
        for &(a, k) in pts {
            let k = match clip {
                Some(_) if k.is_nan() => None,
                Some(c) if k > c => Some(c),
                _ if k.is_finite() => Some(k),
                _ => None,
            };
            match k {
                Some(k) if a.is_finite() && k >= 0.0 => {
                    r_max = r_max.max(k);
                    angles.push(a);
                    segs.last_mut()
                        .expect("non-empty")
                        .push((k * a.cos(), k * a.sin()));
                }
                _ => {
                    if !segs.last().expect("non-empty").is_empty() {
                        segs.push(Vec::new());
                    }
                }
            }
        }
        segs.retain(|s| !s.is_empty());
        if segs.len() == 1 && covers_full_circle(&angles) {
            let first = segs[0][0];
            segs[0].push(first);
        }
        curves.push(segs);
    }
    if let Some(c) = clip {
        // Keep the dashed clip ring inside the outer grid ring.
        r_max = r_max.max(c * 1.000_001);
    }
    let rings = Axis::linear(0.0, r_max, 5);
    let step = rings.step;
    let r_outer = (r_max / step - 1e-9).ceil() * step;
    let lim = r_outer * 1.2;

    let (w, h) = (900u32, 660u32);
    render((w, h), |root| {
        let body = draw_title(root, title, 20.0)?;
        let (bw, bh) = body.dim_in_pixel();
        let side = bh.min(bw.saturating_sub(280));
        let (square, _) = body.split_horizontally(side);
        let lim_axis = Axis::exact(-lim, lim, 4);
        let mut chart = ChartBuilder::on(&square)
            .margin(8)
            .build_cartesian_2d(lim_axis.coord(), lim_axis.coord())?;
        let area = chart.plotting_area().clone();

        // Grid: rings and spokes.
        let circle = |r: f64| -> Vec<(f64, f64)> {
            (0..=360)
                .map(|i| {
                    let t = f64::from(i).to_radians();
                    (r * t.cos(), r * t.sin())
                })
                .collect()
        };
        let mut ring = step;
        while ring <= r_outer * (1.0 + 1e-9) {
            let outer = (ring - r_outer).abs() < 1e-9 * r_outer;
            let style = if outer {
                AXIS_GREY.stroke_width(1)
            } else {
                GRID_BOLD.stroke_width(1)
            };
            area.draw(&PathElement::new(circle(ring), style))?;
            ring += step;
        }
        for k in 0..12 {
            let t = f64::from(k * 30).to_radians();
            area.draw(&PathElement::new(
                vec![(0.0, 0.0), (r_outer * t.cos(), r_outer * t.sin())],
                GRID_BOLD.stroke_width(1),
            ))?;
            let rl = r_outer * 1.1;
            area.draw(&Text::new(
                format!("{}°", k * 30),
                (rl * t.cos(), rl * t.sin()),
                font(13.0)
                    .color(&AXIS_GREY)
                    .pos(Pos::new(HPos::Center, VPos::Center)),
            ))?;
        }
        // Ring labels along the 15° ray, nudged off the ring.
        let lab_t = 15f64.to_radians();
        let mut ring = step;
        while ring <= r_outer * (1.0 + 1e-9) {
            area.draw(&Text::new(
                rings.fmt(ring),
                (ring * lab_t.cos(), ring * lab_t.sin()),
                font(12.0)
                    .color(&TEXT_GREY)
                    .pos(Pos::new(HPos::Left, VPos::Bottom)),
            ))?;
            ring += step;
        }

        let mut entries = Vec::new();
        // Clip ring and isotropy circle under the data.
        if let Some(c) = clip {
            chart.draw_series(DashedLineSeries::new(
                circle(c),
                8,
                5,
                RGBColor(120, 120, 120).stroke_width(2),
            ))?;
        }
        chart.draw_series(LineSeries::new(circle(1.0), REF_RED.stroke_width(2)))?;
        for (i, segs) in curves.iter().enumerate() {
            let style = series_style(i);
            for seg in segs {
                draw_polyline(&mut chart, seg, &style)?;
            }
            entries.push(LegendEntry::line(&series[i].0, style));
        }
        entries.push(LegendEntry::line(
            "isotropy (κ = 1)",
            LineStyle {
                color: REF_RED,
                width: 2,
                dashed: false,
                marker: None,
            },
        ));
        if let Some(c) = clip {
            entries.push(LegendEntry::line(
                &format!("singular region (clipped at {})", fmt_short(c)),
                LineStyle {
                    color: RGBColor(120, 120, 120),
                    width: 2,
                    dashed: true,
                    marker: None,
                },
            ));
        }
        if curves.iter().all(Vec::is_empty) {
            area.draw(&Text::new(
                "no data",
                (0.0, r_outer * 0.5),
                font(16.0)
                    .color(&TEXT_GREY)
                    .pos(Pos::new(HPos::Center, VPos::Center)),
            ))?;
        }
        entries.push(LegendEntry::note(""));
        entries.push(LegendEntry::note("radius: condition number κ [-]"));
        entries.push(LegendEntry::note(&format!("angle: {angle_label}")));
        let (ox, oy) = body.get_base_pixel();
        draw_legend(
            root,
            (ox + side as i32 + 10, oy + 20),
            &entries,
            13.0,
            false,
        )?;
        Ok(())
    })
}

/// Line plot of one or more series `(label, points (x, y))`: convergence
/// histories, parameter sweeps, κ against a steering angle. See
/// [`LineOpts`] for log axes, markers and a horizontal reference line.
///
/// # Errors
/// If drawing fails.
pub fn lines(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    opts: &LineOpts,
) -> Result<String> {
    render(DEFAULT_SIZE, |root| {
        let body = draw_title(root, title, 20.0)?;
        draw_line_chart(root, &body, x_label, y_label, series, opts, &Fonts::MAIN)
    })
}

/// Several line plots on one figure, two per row (the thesis's four
/// simulation panels: drive rates, drive angles, steering rates, steering
/// angles, in a 2x2 grid). A single panel fills the figure.
///
/// # Errors
/// If `panels` is empty, or drawing fails.
pub fn panels(title: &str, panels: &[Panel]) -> Result<String> {
    ensure!(!panels.is_empty(), "panels: nothing to draw");
    let n = panels.len();
    let cols = if n == 1 { 1 } else { 2 };
    let rows = n.div_ceil(cols);
    let w = if cols == 1 { 800 } else { 1100 };
    let h = 50 + 380 * rows as u32;
    render((w, h), |root| {
        let body = draw_title(root, title, 20.0)?;
        let cells = body.split_evenly((rows, cols));
        for (p, cell) in panels.iter().zip(&cells) {
            let cell = cell.margin(4, 6, 6, 6);
            let inner = draw_title(&cell, &p.title, 15.0)?;
            draw_line_chart(
                root,
                &inner,
                &p.x_label,
                &p.y_label,
                &p.series,
                &LineOpts::default(),
                &Fonts::PANEL,
            )?;
        }
        Ok(())
    })
}

/// Heatmap of `z[iy][ix]` over the grid `xs` × `ys` (cell centres, e.g. a
/// sweep of `b` and `r`), coloured by the perceptual Viridis colour map with
/// a colour bar labelled `z_label`. Cells with `mask[iy][ix] == true` are
/// infeasible: drawn grey and hatched, with a legend entry "infeasible",
/// and left out of the colour range. Non-finite cells are left blank
/// ("no data"). Linear colour scale; see [`heatmap_with`] for a log scale.
///
/// # Errors
/// If the grid is empty, `z` or `mask` do not have the shape
/// `ys.len()` × `xs.len()`, a coordinate is not finite, or drawing fails.
#[allow(clippy::too_many_arguments)]
pub fn heatmap(
    title: &str,
    x_label: &str,
    y_label: &str,
    xs: &[f64],
    ys: &[f64],
    z: &[Vec<f64>],
    z_label: &str,
    mask: Option<&[Vec<bool>]>,
) -> Result<String> {
    heatmap_with(
        title,
        x_label,
        y_label,
        xs,
        ys,
        z,
        z_label,
        mask,
        &HeatmapOpts::default(),
    )
}

/// [`heatmap`] with options: a logarithmic colour scale, a fixed colour
/// range.
///
/// # Errors
/// As [`heatmap`]; also if `opts.z_range` is not an increasing finite pair
/// (positive with `log_z`).
#[allow(clippy::too_many_arguments)]
pub fn heatmap_with(
    title: &str,
    x_label: &str,
    y_label: &str,
    xs: &[f64],
    ys: &[f64],
    z: &[Vec<f64>],
    z_label: &str,
    mask: Option<&[Vec<bool>]>,
    opts: &HeatmapOpts,
) -> Result<String> {
    ensure!(!xs.is_empty() && !ys.is_empty(), "heatmap: empty grid");
    ensure!(
        xs.iter().chain(ys).all(|v| v.is_finite()),
        "heatmap: grid coordinates must be finite"
    );
    ensure!(
        z.len() == ys.len() && z.iter().all(|row| row.len() == xs.len()),
        "heatmap: z must have {} rows of {} values",
        ys.len(),
        xs.len()
    );
    if let Some(m) = mask {
        ensure!(
            m.len() == ys.len() && m.iter().all(|row| row.len() == xs.len()),
            "heatmap: mask must have {} rows of {} values",
            ys.len(),
            xs.len()
        );
    }
    let masked = |iy: usize, ix: usize| mask.is_some_and(|m| m[iy][ix]);
    // Colour values (log10 with log_z).
    let cval = |v: f64| -> Option<f64> {
        if opts.log_z {
            (v > 0.0 && v.is_finite()).then(|| v.log10())
        } else {
            v.is_finite().then_some(v)
        }
    };
    let (zlo, zhi) = match opts.z_range {
        Some((a, b)) => {
            let (a, b) = (cval(a), cval(b));
            match (a, b) {
                (Some(a), Some(b)) if a < b => (a, b),
                _ => bail!(
                    "heatmap: z_range must be an increasing finite (positive with log_z) pair"
                ),
            }
        }
        None => {
            let mut lo = f64::INFINITY;
            let mut hi = f64::NEG_INFINITY;
            for pass in 0..2 {
                for (iy, row) in z.iter().enumerate() {
                    for (ix, &v) in row.iter().enumerate() {
                        if pass == 1 || !masked(iy, ix) {
                            if let Some(c) = cval(v) {
                                lo = lo.min(c);
                                hi = hi.max(c);
                            }
                        }
                    }
                }
                if lo <= hi {
                    break;
                }
            }
            sane_range(lo, hi)
        }
    };
    let z_axis = if opts.log_z {
        Axis::log10(zlo, zhi)
    } else {
        Axis::exact(zlo, zhi, 6)
    };
    let xe = cell_edges(xs);
    let ye = cell_edges(ys);
    let (xmin, xmax) = min_max(&xe);
    let (ymin, ymax) = min_max(&ye);
    let xa = Axis::exact(xmin, xmax, 7);
    let ya = Axis::exact(ymin, ymax, 7);
    let any_mask = (0..ys.len()).any(|iy| (0..xs.len()).any(|ix| masked(iy, ix)));
    let any_blank = z.iter().enumerate().any(|(iy, row)| {
        row.iter()
            .enumerate()
            .any(|(ix, &v)| !masked(iy, ix) && cval(v).is_none())
    });

    render((860, 620), |root| {
        let body = draw_title(root, title, 20.0)?;
        let (bw, _) = body.dim_in_pixel();
        let (main, _) = body.split_horizontally(bw.saturating_sub(190));
        let fonts = Fonts::MAIN;
        let mut chart = build_chart(&main, &xa, &ya, &fonts, 0)?;
        let area = chart.plotting_area().clone();
        for (iy, row) in z.iter().enumerate() {
            for (ix, &v) in row.iter().enumerate() {
                let (x0, x1) = (xe[ix], xe[ix + 1]);
                let (y0, y1) = (ye[iy], ye[iy + 1]);
                if masked(iy, ix) {
                    area.draw(&Rectangle::new([(x0, y0), (x1, y1)], MASK_FILL.filled()))?;
                    area.draw(&PathElement::new(
                        vec![(x0, y0), (x1, y1)],
                        MASK_HATCH.stroke_width(1),
                    ))?;
                } else if let Some(c) = cval(v) {
                    let t = ((c - zlo) / (zhi - zlo)).clamp(0.0, 1.0);
                    area.draw(&Rectangle::new([(x0, y0), (x1, y1)], viridis(t).filled()))?;
                }
            }
        }
        draw_mesh(&mut chart, &xa, &ya, x_label, y_label, &fonts, false)?;

        // Colour bar to the right of the plot, same height.
        let (px, py) = chart.plotting_area().get_pixel_range();
        let mut entries = Vec::new();
        if any_mask {
            entries.push(LegendEntry::patch("infeasible", MASK_FILL, true));
        }
        if any_blank {
            entries.push(LegendEntry::patch("no data", WHITE, false));
        }
        let legend_h = if entries.is_empty() {
            0
        } else {
            legend_size(&entries, 13.0, false).1 + 16
        };
        let bar_x = px.end + 22;
        let bar = (bar_x, py.start, bar_x + 22, py.end - legend_h);
        draw_colour_bar(root, bar, &z_axis, z_label)?;
        if !entries.is_empty() {
            draw_legend(
                root,
                (bar_x - 4, py.end - legend_h + 16),
                &entries,
                13.0,
                false,
            )?;
        }
        Ok(())
    })
}

/// Ellipses `(label, centre, ellipse)` (inertia or velocity ellipses, thesis
/// Figs. 3.10, 4.13), each drawn as a closed polyline of 180 points
/// `centre + l0 cos t a0 + l1 sin t a1` with its principal axes (major
/// solid, minor dashed), in equal aspect ratio. Non-finite ellipses are
/// skipped.
///
/// # Errors
/// If drawing fails.
pub fn ellipses(
    title: &str,
    items: &[(String, [f64; 2], Ellipse)],
    x_label: &str,
    y_label: &str,
) -> Result<String> {
    let ok = |c: &[f64; 2], e: &Ellipse| {
        c.iter()
            .chain(e.lengths.iter())
            .chain(e.axes.iter().flatten())
            .all(|v| v.is_finite())
    };
    let outline = |c: &[f64; 2], e: &Ellipse| -> Vec<(f64, f64)> {
        let [l0, l1] = e.lengths;
        let [a0, a1] = e.axes;
        (0..=180)
            .map(|i| {
                let t = std::f64::consts::TAU * f64::from(i % 180) / 180.0;
                let (s, co) = t.sin_cos();
                (
                    c[0] + l0 * co * a0[0] + l1 * s * a1[0],
                    c[1] + l0 * co * a0[1] + l1 * s * a1[1],
                )
            })
            .collect()
    };
    let mut bbox = BBox::new();
    for (_, c, e) in items {
        if ok(c, e) {
            outline(c, e).iter().for_each(|&p| bbox.add(p));
        }
    }
    let entries: Vec<LegendEntry> = if items.len() > 1 {
        items
            .iter()
            .enumerate()
            .map(|(i, (l, _, _))| LegendEntry::line(l, series_style(i)))
            .collect()
    } else {
        Vec::new()
    };
    render(DEFAULT_SIZE, |root| {
        let body = draw_title(root, title, 20.0)?;
        let mut chart = equal_aspect_chart(root, &body, bbox, x_label, y_label, &entries)?;
        for (i, (_, c, e)) in items.iter().enumerate() {
            if !ok(c, e) {
                continue;
            }
            let style = series_style(i);
            draw_polyline(&mut chart, &outline(c, e), &style)?;
            let thin = style.color.stroke_width(1);
            let seg = |k: usize| {
                let (l, a) = (e.lengths[k], e.axes[k]);
                vec![
                    (c[0] - l * a[0], c[1] - l * a[1]),
                    (c[0] + l * a[0], c[1] + l * a[1]),
                ]
            };
            chart.draw_series(LineSeries::new(seg(0), thin))?;
            chart.draw_series(DashedLineSeries::new(seg(1), 5, 4, thin))?;
            chart.draw_series(std::iter::once(Circle::new(
                (c[0], c[1]),
                3,
                style.color.filled(),
            )))?;
        }
        if bbox.is_empty() {
            no_data(&chart)?;
        }
        Ok(())
    })
}

/// Position of the floor contact point of a wheel with steering axis at
/// placement `beta` and steering angle `phi`, in frame {B}:
///
/// ```text
/// c = ( -h cos(beta) - b cos(beta + phi),  h sin(beta) + b sin(beta + phi) )
///   = p + b (-cos(beta + phi), sin(beta + phi)),   p = h (-cos beta, sin beta)
/// ```
///
/// Derivation: the `sigma` column of [`crate::kinematics::jacobian_b`] is
/// the velocity of the base centre `o` when the base twists at unit rate
/// about the contact point, `z × (o - c) = (c_y, -c_x)`; equating it with
/// `(h s_beta + b s_(beta+phi), h c_beta + b c_(beta+phi))` gives `c`. The
/// same reading of the `phi` column, `(h s_beta, h c_beta)`, gives the
/// steering axis [`crate::model::steering_axis_position`]. At `phi = 0`
/// the contact point trails the steering axis radially outward by `b`,
/// so the wheel plane (rolling direction `(c_(beta+phi), -s_(beta+phi))`,
/// the `rho` column) points at the base centre (thesis Fig. 3.12). The link
/// from the contact point to the steering axis, `(cos(beta+phi),
/// -sin(beta+phi))`, is the direction "axis → centre" rotated by `-phi`.
#[must_use]
pub fn contact_point(h: f64, b: f64, beta: f64, phi: f64) -> [f64; 2] {
    let p = crate::model::steering_axis_position(h, beta);
    let (s, c) = (beta + phi).sin_cos();
    [p[0] - b * c, p[1] + b * s]
}

/// Top view of the base: the base circle of radius `h`, the steering axes
/// at [`crate::model::steering_axis_position`], the frame {B} axes, and for
/// each set `(label, phis)` of steering angles (e.g. "initial", "final")
/// every wheel as a thick segment along its rolling direction centred at
/// its contact point ([`contact_point`]), joined to its steering axis by the
/// caster link of length `b`. Wheels are numbered 1..N. Equal aspect ratio;
/// lengths in metres. The drawn wheel length (0.3 h) is schematic.
///
/// # Errors
/// If `h` is not finite and > 0, `b` not finite, a set has a different
/// number of angles than `betas`, or drawing fails.
pub fn base_picture(
    title: &str,
    h: f64,
    b: f64,
    betas: &[f64],
    phi_sets: &[(String, Vec<f64>)],
) -> Result<String> {
    ensure!(
        h.is_finite() && h > 0.0,
        "base_picture: h must be finite and > 0, got {h}"
    );
    ensure!(b.is_finite(), "base_picture: b must be finite, got {b}");
    for (label, phis) in phi_sets {
        ensure!(
            phis.len() == betas.len(),
            "base_picture: set {label:?} has {} steering angles for {} wheels",
            phis.len(),
            betas.len()
        );
    }
    let half = 0.15 * h;
    let reach = h + b.abs() + half;
    let lab_r = reach + 0.1 * h;
    let mut bbox = BBox::new();
    bbox.add((-lab_r - 0.06 * h, -lab_r - 0.06 * h));
    bbox.add((lab_r + 0.06 * h, lab_r + 0.06 * h));

    let mut entries = vec![
        LegendEntry::line(
            &format!("base, radius h = {} m", fmt_short(h)),
            LineStyle {
                color: RGBColor(100, 100, 100),
                width: 2,
                dashed: false,
                marker: None,
            },
        ),
        LegendEntry::line(
            "steering axis",
            LineStyle {
                color: BLACK,
                width: 0,
                dashed: false,
                marker: Some(Marker::Ring),
            },
        ),
    ];
    for (k, (label, _)) in phi_sets.iter().enumerate() {
        entries.push(LegendEntry::line(
            &format!("wheels: {label}"),
            LineStyle {
                color: PALETTE[k % PALETTE.len()],
                width: wheel_width(k),
                dashed: false,
                marker: None,
            },
        ));
    }
    entries.push(LegendEntry::note(""));
    entries.push(LegendEntry::note(&format!(
        "caster offset b = {} m",
        fmt_short(b)
    )));
    entries.push(LegendEntry::note("φ = 0: wheel points at centre"));

    render(DEFAULT_SIZE, |root| {
        let body = draw_title(root, title, 20.0)?;
        let mut chart = equal_aspect_chart(root, &body, bbox, "x_B [m]", "y_B [m]", &entries)?;
        let base = (0..=360)
            .map(|i| {
                let t = f64::from(i).to_radians();
                (h * t.cos(), h * t.sin())
            })
            .collect::<Vec<_>>();
        chart.draw_series(LineSeries::new(
            base,
            RGBColor(100, 100, 100).stroke_width(2),
        ))?;
        // Frame {B} at the centre.
        let ax = 0.25 * h;
        for (dir, name) in [((1.0, 0.0), "x_B"), ((0.0, 1.0), "y_B")] {
            draw_arrow(&mut chart, (0.0, 0.0), (ax * dir.0, ax * dir.1), AXIS_GREY)?;
            chart.plotting_area().draw(&Text::new(
                name,
                (
                    ax * dir.0 * 1.15 + 0.02 * h * dir.1,
                    ax * dir.1 * 1.15 + 0.02 * h,
                ),
                font(13.0)
                    .color(&AXIS_GREY)
                    .pos(Pos::new(HPos::Center, VPos::Bottom)),
            ))?;
        }
        chart.draw_series(std::iter::once(Circle::new(
            (0.0, 0.0),
            3,
            AXIS_GREY.filled(),
        )))?;

        for (k, (_, phis)) in phi_sets.iter().enumerate() {
            let color = PALETTE[k % PALETTE.len()];
            for (&beta, &phi) in betas.iter().zip(phis) {
                if !(beta.is_finite() && phi.is_finite()) {
                    continue;
                }
                let p = crate::model::steering_axis_position(h, beta);
                let c = contact_point(h, b, beta, phi);
                // Rolling direction (along the link).
                let (s, co) = (beta + phi).sin_cos();
                let u = (co, -s);
                chart.draw_series(LineSeries::new(
                    vec![
                        (c[0] - half * u.0, c[1] - half * u.1),
                        (c[0] + half * u.0, c[1] + half * u.1),
                    ],
                    color.mix(0.85).stroke_width(wheel_width(k)),
                ))?;
                chart.draw_series(LineSeries::new(
                    vec![(p[0], p[1]), (c[0], c[1])],
                    BLACK.stroke_width(1),
                ))?;
            }
        }
        for (i, &beta) in betas.iter().enumerate() {
            if !beta.is_finite() {
                continue;
            }
            let p = crate::model::steering_axis_position(h, beta);
            chart.draw_series(std::iter::once(Circle::new(
                (p[0], p[1]),
                4,
                BLACK.stroke_width(2),
            )))?;
            let d = (p[0] / h, p[1] / h);
            chart.plotting_area().draw(&Text::new(
                format!("{}", i + 1),
                (lab_r * d.0, lab_r * d.1),
                font(15.0).pos(Pos::new(HPos::Center, VPos::Center)),
            ))?;
        }
        Ok(())
    })
}

// ---------------------------------------------------------------------------
// Rendering helpers
// ---------------------------------------------------------------------------

/// Renders a figure of `size` pixels into an SVG string.
fn render(size: (u32, u32), f: impl FnOnce(&Area<'_>) -> Result<()>) -> Result<String> {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, size).into_drawing_area();
        root.fill(&WHITE)?;
        f(&root)?;
        root.present()?;
    }
    Ok(buf)
}

/// Font sizes of one figure [px as rendered].
struct Fonts {
    label: f64,
    desc: f64,
    legend: f64,
}

impl Fonts {
    const MAIN: Fonts = Fonts {
        label: 13.0,
        desc: 15.0,
        legend: 13.0,
    };
    const PANEL: Fonts = Fonts {
        label: 12.0,
        desc: 13.0,
        legend: 12.0,
    };
}

/// A text style rendering at `px` pixels (plotters' SVG backend writes
/// `font-size = size / 1.24`).
fn font(px: f64) -> TextStyle<'static> {
    TextStyle::from((FONT_FAMILY, px * 1.24).into_font()).color(&BLACK)
}

/// Estimated rendered width of `s` at `px` [px].
fn text_width(s: &str, px: f64) -> i32 {
    (s.chars().count() as f64 * px * CHAR_W).ceil() as i32
}

/// Draws `title` centred at the top of `area` and returns the area below.
fn draw_title<'a>(area: &Area<'a>, title: &str, px: f64) -> Result<Area<'a>> {
    let (w, _) = area.dim_in_pixel();
    let th = (px * 1.9).round() as i32;
    let (top, rest) = area.split_vertically(th);
    top.draw(&Text::new(
        title.to_string(),
        ((w / 2) as i32, th / 2 + 2),
        TextStyle::from((FONT_FAMILY, px * 1.24, FontStyle::Bold).into_font())
            .color(&BLACK)
            .pos(Pos::new(HPos::Center, VPos::Center)),
    ))?;
    Ok(rest)
}

/// Builds a Cartesian chart over the axes on `area`, leaving `right` extra
/// pixels free on the right.
fn build_chart<'a, 'b>(
    area: &'a Area<'b>,
    xa: &Axis,
    ya: &Axis,
    fonts: &Fonts,
    right: i32,
) -> Result<Chart<'a, 'b>> {
    let ylab_w = ya
        .major
        .iter()
        .map(|&v| text_width(&ya.fmt(v), fonts.label))
        .max()
        .unwrap_or(20);
    let chart = ChartBuilder::on(area)
        .margin_top(8)
        .margin_left(8)
        .margin_bottom(6)
        .margin_right(16 + right)
        .x_label_area_size((fonts.label * 2.2 + fonts.desc * 1.6).round() as i32)
        .y_label_area_size(ylab_w + (fonts.desc * 2.2).round() as i32 + 8)
        .build_cartesian_2d(xa.coord(), ya.coord())?;
    Ok(chart)
}

/// Grid, ticks, axis labels, and a frame round the plot.
fn draw_mesh(
    chart: &mut Chart<'_, '_>,
    xa: &Axis,
    ya: &Axis,
    x_label: &str,
    y_label: &str,
    fonts: &Fonts,
    grid: bool,
) -> Result<()> {
    let xf = |v: &f64| xa.fmt(*v);
    let yf = |v: &f64| ya.fmt(*v);
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(x_label)
        .y_desc(y_label)
        .label_style(font(fonts.label))
        .axis_desc_style(font(fonts.desc))
        .bold_line_style(GRID_BOLD.stroke_width(1))
        .light_line_style(GRID_LIGHT.stroke_width(1))
        .axis_style(AXIS_GREY.stroke_width(1))
        .x_label_formatter(&xf)
        .y_label_formatter(&yf);
    if !grid {
        mesh.disable_mesh();
    }
    mesh.draw()?;
    chart.plotting_area().draw(&Rectangle::new(
        [(xa.lo, ya.lo), (xa.hi, ya.hi)],
        AXIS_GREY.stroke_width(1),
    ))?;
    Ok(())
}

/// Draws "no data" in the middle of the plot.
fn no_data(chart: &Chart<'_, '_>) -> Result<()> {
    let (xr, yr) = (chart.x_range(), chart.y_range());
    chart.plotting_area().draw(&Text::new(
        "no data",
        ((xr.start + xr.end) / 2.0, (yr.start + yr.end) / 2.0),
        font(16.0)
            .color(&TEXT_GREY)
            .pos(Pos::new(HPos::Center, VPos::Center)),
    ))?;
    Ok(())
}

/// The body of [`lines`] and one panel of [`panels`].
fn draw_line_chart(
    root: &Area<'_>,
    area: &Area<'_>,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    opts: &LineOpts,
    fonts: &Fonts,
) -> Result<()> {
    // Transform to plotting space (log10 on log axes), breaking lines at
    // skipped values.
    let tx = |v: f64| transform(v, opts.log_x);
    let ty = |v: f64| transform(v, opts.log_y);
    let segs: Vec<Vec<Vec<(f64, f64)>>> = series
        .iter()
        .map(|(_, pts)| split_finite(pts.iter().map(|&(x, y)| tx(x).zip(ty(y)))))
        .collect();
    let hline = opts
        .hline
        .as_ref()
        .and_then(|(y, l)| ty(*y).map(|y| (y, l.as_str())));
    let mut bbox = BBox::new();
    segs.iter().flatten().flatten().for_each(|&p| bbox.add(p));
    let empty = bbox.is_empty();
    let (xlo, xhi) = if empty {
        (0.0, 1.0)
    } else {
        sane_range(bbox.x0, bbox.x1)
    };
    let (mut ylo, mut yhi) = if empty {
        (0.0, 1.0)
    } else {
        (bbox.y0, bbox.y1)
    };
    if let Some((y, _)) = hline {
        ylo = ylo.min(y);
        yhi = yhi.max(y);
    }
    let (ylo, yhi) = sane_range(ylo, yhi);
    let xpad = if opts.markers {
        0.02 * (xhi - xlo)
    } else {
        0.0
    };
    let ypad = 0.05 * (yhi - ylo);
    let make_x = |lo: f64, hi: f64| {
        if opts.log_x {
            Axis::log10(lo, hi)
        } else {
            Axis::exact(lo, hi, 7)
        }
    };
    let make_y = |lo: f64, hi: f64| {
        if opts.log_y {
            Axis::log10(lo, hi)
        } else {
            Axis::exact(lo, hi, 7)
        }
    };
    let xa = make_x(xlo - xpad, xhi + xpad);
    let mut ya = make_y(ylo - ypad, yhi + ypad);

    // Legend entries.
    let mut entries: Vec<LegendEntry> = series
        .iter()
        .enumerate()
        .map(|(i, (l, _))| {
            let mut st = series_style(i);
            if opts.markers {
                st.marker = Some(MARKERS[i % MARKERS.len()]);
            }
            LegendEntry::line(l, st)
        })
        .collect();
    if let Some((_, l)) = hline {
        entries.push(LegendEntry::line(
            l,
            LineStyle {
                color: REF_RED,
                width: 2,
                dashed: true,
                marker: None,
            },
        ));
    }
    let show_legend = entries.len() > 1;
    let entries = if show_legend {
        cap_legend(entries)
    } else {
        Vec::new()
    };
    let lsize = legend_size(&entries, fonts.legend, false);
    let rsize = legend_size(&entries, fonts.legend, true);
    // Many entries: legend in a column to the right of the plot.
    let outside = show_legend && entries.len() > 6;
    let right = if outside { lsize.0 + 12 } else { 0 };

    let mut chart = build_chart(area, &xa, &ya, fonts, right)?;
    // (top-left corner, one row?)
    let mut legend_at = None;
    if show_legend && !outside {
        let pts = pixel_samples(&chart, &segs, hline, &xa);
        let plot = chart.plotting_area().get_pixel_range();
        let pw = plot.0.end - plot.0.start;
        let row_fits = rsize.0 <= pw - 20;
        let (at, hits) = place_legend(&plot, lsize, &pts, false);
        let (at_r, hits_r) = if row_fits {
            place_legend(&plot, rsize, &pts, false)
        } else {
            (at, usize::MAX)
        };
        if hits == 0 {
            legend_at = Some((at, false));
        } else if hits_r == 0 {
            legend_at = Some((at_r, true));
        } else {
            // Stretch the y range upwards to free a band for the legend
            // (one row when it fits).
            let size = if row_fits { rsize } else { lsize };
            let ph = f64::from(plot.1.end - plot.1.start);
            let f = (f64::from(size.1) + 24.0) / ph;
            if f < 0.6 {
                let top = yhi + ypad * 0.5;
                let lo = ylo - ypad;
                let hi = lo + (top - lo) / (1.0 - f);
                ya = make_y(lo, hi);
                chart = build_chart(area, &xa, &ya, fonts, right)?;
                let pts = pixel_samples(&chart, &segs, hline, &xa);
                let plot = chart.plotting_area().get_pixel_range();
                legend_at = Some((place_legend(&plot, size, &pts, true).0, row_fits));
            } else {
                legend_at = Some((at, false));
            }
        }
    }
    draw_mesh(&mut chart, &xa, &ya, x_label, y_label, fonts, true)?;
    if let Some((y, _)) = hline {
        chart.draw_series(DashedLineSeries::new(
            vec![(xa.lo, y), (xa.hi, y)],
            8,
            5,
            REF_RED.stroke_width(2),
        ))?;
    }
    for (i, ss) in segs.iter().enumerate() {
        let style = series_style(i);
        for seg in ss {
            draw_polyline(&mut chart, seg, &style)?;
            if opts.markers {
                let m = MARKERS[i % MARKERS.len()];
                let verts = m.vertices(4);
                chart.draw_series(seg.iter().map(|&p| {
                    EmptyElement::at(p) + Polygon::new(verts.clone(), style.color.filled())
                }))?;
            }
        }
    }
    if empty {
        no_data(&chart)?;
    }
    if outside {
        let (px, py) = chart.plotting_area().get_pixel_range();
        draw_legend(root, (px.end + 14, py.start), &entries, fonts.legend, false)?;
    } else if let Some((at, one_row)) = legend_at {
        draw_legend(root, at, &entries, fonts.legend, one_row)?;
    }
    Ok(())
}

/// Equal-aspect chart covering `bbox` (padded), with a legend column on
/// the right when there are entries. Draws the mesh and the legend.
fn equal_aspect_chart<'a, 'b>(
    root: &Area<'b>,
    area: &'a Area<'b>,
    bbox: BBox,
    x_label: &str,
    y_label: &str,
    entries: &[LegendEntry],
) -> Result<Chart<'a, 'b>> {
    let fonts = Fonts::MAIN;
    let (mut x0, mut x1, mut y0, mut y1) = if bbox.is_empty() {
        (-1.0, 1.0, -1.0, 1.0)
    } else {
        let (x0, x1) = sane_range(bbox.x0, bbox.x1);
        let (y0, y1) = sane_range(bbox.y0, bbox.y1);
        let pad = 0.05 * (x1 - x0).max(y1 - y0);
        (x0 - pad, x1 + pad, y0 - pad, y1 + pad)
    };
    let right = if entries.is_empty() {
        0
    } else {
        legend_size(entries, fonts.legend, false).0 + 16
    };
    // First pass to learn the plot's pixel size; ticks of the final ranges
    // are similar in width.
    let probe_x = Axis::exact(x0, x1, 7);
    let probe_y = Axis::exact(y0.min(x0), y1.max(x1), 7);
    let probe = build_chart(area, &probe_x, &probe_y, &fonts, right)?;
    let (pw, ph) = probe.plotting_area().dim_in_pixel();
    drop(probe);
    let (pw, ph) = (f64::from(pw.max(1)), f64::from(ph.max(1)));
    let scale = ((x1 - x0) / pw).max((y1 - y0) / ph);
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    x0 = cx - scale * pw / 2.0;
    x1 = cx + scale * pw / 2.0;
    y0 = cy - scale * ph / 2.0;
    y1 = cy + scale * ph / 2.0;
    let xa = Axis::exact(x0, x1, 8);
    let ya = Axis::exact(y0, y1, 8);
    let mut chart = build_chart(area, &xa, &ya, &fonts, right)?;
    draw_mesh(&mut chart, &xa, &ya, x_label, y_label, &fonts, true)?;
    if !entries.is_empty() {
        let (px, py) = chart.plotting_area().get_pixel_range();
        draw_legend(root, (px.end + 16, py.start), entries, fonts.legend, false)?;
    }
    Ok(chart)
}

/// Draws a polyline (solid or dashed) in data coordinates.
fn draw_polyline(chart: &mut Chart<'_, '_>, pts: &[(f64, f64)], st: &LineStyle) -> Result<()> {
    let style = st.color.stroke_width(st.width);
    if pts.len() == 1 {
        chart.draw_series(std::iter::once(Circle::new(pts[0], 2, st.color.filled())))?;
    } else if st.dashed {
        chart.draw_series(DashedLineSeries::new(pts.iter().copied(), 8, 5, style))?;
    } else {
        chart.draw_series(LineSeries::new(pts.iter().copied(), style))?;
    }
    Ok(())
}

/// An arrow from `a` to `b` in data coordinates, with a pixel-sized head.
fn draw_arrow(
    chart: &mut Chart<'_, '_>,
    a: (f64, f64),
    b: (f64, f64),
    color: RGBColor,
) -> Result<()> {
    chart.draw_series(LineSeries::new(vec![a, b], color.stroke_width(2)))?;
    let (pa, pb) = (chart.backend_coord(&a), chart.backend_coord(&b));
    let (dx, dy) = (f64::from(pb.0 - pa.0), f64::from(pb.1 - pa.1));
    let n = dx.hypot(dy);
    if n > 0.0 {
        let (ux, uy) = (dx / n, dy / n);
        let p = |along: f64, side: f64| {
            (
                (-along * ux - side * uy).round() as i32,
                (-along * uy + side * ux).round() as i32,
            )
        };
        chart.plotting_area().draw(
            &(EmptyElement::at(b)
                + Polygon::new(vec![(0, 0), p(10.0, 4.0), p(10.0, -4.0)], color.filled())),
        )?;
    }
    Ok(())
}

/// Colour bar in pixel box `(x0, y0, x1, y1)` with ticks on the right and
/// the rotated label beyond them.
fn draw_colour_bar(
    root: &Area<'_>,
    (x0, y0, x1, y1): (i32, i32, i32, i32),
    z: &Axis,
    label: &str,
) -> Result<()> {
    let hgt = (y1 - y0).max(1);
    for py in y0..y1 {
        let t = f64::from(y1 - 1 - py) / f64::from(hgt - 1).max(1.0);
        root.draw(&Rectangle::new(
            [(x0, py), (x1, py + 1)],
            viridis(t).filled(),
        ))?;
    }
    root.draw(&Rectangle::new(
        [(x0, y0), (x1, y1)],
        AXIS_GREY.stroke_width(1),
    ))?;
    let ypix = |v: f64| y1 - ((v - z.lo) / (z.hi - z.lo) * f64::from(hgt)).round() as i32;
    let mut widest = 0;
    for &v in &z.major {
        let py = ypix(v);
        root.draw(&PathElement::new(
            vec![(x1, py), (x1 + 5, py)],
            AXIS_GREY.stroke_width(1),
        ))?;
        let s = z.fmt(v);
        widest = widest.max(text_width(&s, 13.0));
        root.draw(&Text::new(
            s,
            (x1 + 8, py),
            font(13.0).pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
    }
    root.draw(&Text::new(
        label.to_string(),
        (x1 + 8 + widest + 14, (y0 + y1) / 2),
        font(15.0)
            .transform(FontTransform::Rotate270)
            .pos(Pos::new(HPos::Center, VPos::Center)),
    ))?;
    Ok(())
}

/// Viridis colour at `t` in [0, 1].
fn viridis(t: f64) -> RGBColor {
    ViridisRGB.get_color(t.clamp(0.0, 1.0) as f32)
}

// ---------------------------------------------------------------------------
// Styles and legends
// ---------------------------------------------------------------------------

/// Marker shapes, cycled per series.
#[derive(Clone, Copy, Debug)]
enum Marker {
    Circle,
    Square,
    Triangle,
    Diamond,
    TriangleDown,
    /// Hollow circle (legend of the steering axes).
    Ring,
}

const MARKERS: [Marker; 5] = [
    Marker::Circle,
    Marker::Square,
    Marker::Triangle,
    Marker::Diamond,
    Marker::TriangleDown,
];

impl Marker {
    /// Polygon vertices relative to the marker centre, radius `r` [px].
    fn vertices(self, r: i32) -> Vec<(i32, i32)> {
        match self {
            Marker::Circle | Marker::Ring => (0..12)
                .map(|k| {
                    let t = f64::from(k) * std::f64::consts::TAU / 12.0;
                    (
                        (f64::from(r) * t.cos()).round() as i32,
                        (f64::from(r) * t.sin()).round() as i32,
                    )
                })
                .collect(),
            Marker::Square => vec![(-r, -r), (r, -r), (r, r), (-r, r)],
            Marker::Triangle => vec![(0, -r - 1), (r + 1, r), (-r - 1, r)],
            Marker::TriangleDown => vec![(0, r + 1), (r + 1, -r), (-r - 1, -r)],
            Marker::Diamond => vec![(0, -r - 1), (r + 1, 0), (0, r + 1), (-r - 1, 0)],
        }
    }
}

/// How a series is stroked.
#[derive(Clone, Copy, Debug)]
struct LineStyle {
    color: RGBColor,
    width: u32,
    dashed: bool,
    marker: Option<Marker>,
}

/// Style of series `i`: palette colour; dashed on the second pass through
/// the palette.
fn series_style(i: usize) -> LineStyle {
    LineStyle {
        color: PALETTE[i % PALETTE.len()],
        width: 2,
        dashed: (i / PALETTE.len()) % 2 == 1,
        marker: None,
    }
}

/// Stroke width of the wheels of steering-angle set `k` (later sets
/// thinner, so coinciding sets stay visible).
fn wheel_width(k: usize) -> u32 {
    8u32.saturating_sub(3 * k as u32).max(2)
}

enum Glyph {
    Line(LineStyle),
    Patch { fill: RGBColor, hatch: bool },
    Note,
}

struct LegendEntry {
    label: String,
    glyph: Glyph,
}

impl LegendEntry {
    fn line(label: &str, st: LineStyle) -> Self {
        LegendEntry {
            label: clip_label(label),
            glyph: Glyph::Line(st),
        }
    }
    fn patch(label: &str, fill: RGBColor, hatch: bool) -> Self {
        LegendEntry {
            label: clip_label(label),
            glyph: Glyph::Patch { fill, hatch },
        }
    }
    fn note(label: &str) -> Self {
        LegendEntry {
            label: label.to_string(),
            glyph: Glyph::Note,
        }
    }
}

fn clip_label(s: &str) -> String {
    const MAX: usize = 40;
    if s.chars().count() > MAX {
        let mut t: String = s.chars().take(MAX - 1).collect();
        t.push('…');
        t
    } else {
        s.to_string()
    }
}

/// Keeps at most [`LEGEND_MAX_ROWS`] entries, summarising the rest.
fn cap_legend(mut entries: Vec<LegendEntry>) -> Vec<LegendEntry> {
    if entries.len() > LEGEND_MAX_ROWS {
        let more = entries.len() - (LEGEND_MAX_ROWS - 1);
        entries.truncate(LEGEND_MAX_ROWS - 1);
        entries.push(LegendEntry::note(&format!("… and {more} more")));
    }
    entries
}

const GLYPH_W: i32 = 28;

fn row_height(px: f64) -> i32 {
    (px * 1.55).round() as i32
}

/// Width of one legend entry (glyph and text) [px].
fn entry_width(e: &LegendEntry, px: f64) -> i32 {
    match e.glyph {
        Glyph::Note => text_width(&e.label, px),
        _ => GLYPH_W + 8 + text_width(&e.label, px),
    }
}

/// Gap between entries of a one-row legend [px].
const ROW_GAP: i32 = 18;

/// Legend box size [px]: one entry per row, or all in one row.
fn legend_size(entries: &[LegendEntry], px: f64, one_row: bool) -> (i32, i32) {
    if one_row {
        let w: i32 = entries.iter().map(|e| entry_width(e, px)).sum::<i32>()
            + ROW_GAP * (entries.len() as i32 - 1).max(0);
        (w + 16, row_height(px) + 10)
    } else {
        let w = entries
            .iter()
            .map(|e| entry_width(e, px))
            .max()
            .unwrap_or(0);
        (w + 16, row_height(px) * entries.len() as i32 + 10)
    }
}

/// Draws a legend box with top-left corner `at` (absolute pixels).
fn draw_legend(
    root: &Area<'_>,
    at: (i32, i32),
    entries: &[LegendEntry],
    px: f64,
    one_row: bool,
) -> Result<()> {
    if entries.is_empty() {
        return Ok(());
    }
    let (w, h) = legend_size(entries, px, one_row);
    let (x, y) = at;
    let framed = entries.iter().any(|e| !matches!(e.glyph, Glyph::Note));
    if framed {
        root.draw(&Rectangle::new(
            [(x, y), (x + w, y + h)],
            WHITE.mix(0.92).filled(),
        ))?;
        root.draw(&Rectangle::new(
            [(x, y), (x + w, y + h)],
            RGBColor(170, 170, 170).stroke_width(1),
        ))?;
    }
    let rh = row_height(px);
    let mut ex = x + 8;
    for (k, e) in entries.iter().enumerate() {
        let (gx, cy) = if one_row {
            let here = ex;
            ex += entry_width(e, px) + ROW_GAP;
            (here, y + 5 + rh / 2)
        } else {
            (x + 8, y + 5 + rh * k as i32 + rh / 2)
        };
        let tx = match &e.glyph {
            Glyph::Line(st) => {
                if st.width > 0 {
                    let style = st.color.stroke_width(st.width);
                    let pts = vec![(gx, cy), (gx + GLYPH_W, cy)];
                    if st.dashed {
                        root.draw(&DashedPathElement::new(pts, 7, 4, style))?;
                    } else {
                        root.draw(&PathElement::new(pts, style))?;
                    }
                }
                if let Some(m) = st.marker {
                    let c = (gx + GLYPH_W / 2, cy);
                    let verts: Vec<(i32, i32)> = m
                        .vertices(4)
                        .iter()
                        .map(|&(a, b)| (c.0 + a, c.1 + b))
                        .collect();
                    if matches!(m, Marker::Ring) {
                        root.draw(&Circle::new(c, 4, st.color.stroke_width(2)))?;
                    } else {
                        root.draw(&Polygon::new(verts, st.color.filled()))?;
                    }
                }
                gx + GLYPH_W + 8
            }
            Glyph::Patch { fill, hatch } => {
                let (a, b) = ((gx + 4, cy - 7), (gx + GLYPH_W - 4, cy + 7));
                root.draw(&Rectangle::new([a, b], fill.filled()))?;
                if *hatch {
                    root.draw(&PathElement::new(
                        vec![(a.0, b.1), (b.0, a.1)],
                        MASK_HATCH.stroke_width(1),
                    ))?;
                }
                root.draw(&Rectangle::new([a, b], AXIS_GREY.stroke_width(1)))?;
                gx + GLYPH_W + 8
            }
            Glyph::Note => gx,
        };
        let color = if matches!(e.glyph, Glyph::Note) {
            TEXT_GREY
        } else {
            BLACK
        };
        root.draw(&Text::new(
            e.label.clone(),
            (tx, cy),
            font(px)
                .color(&color)
                .pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
    }
    Ok(())
}

/// Pixel positions along all drawn lines (for legend placement).
fn pixel_samples(
    chart: &Chart<'_, '_>,
    segs: &[Vec<Vec<(f64, f64)>>],
    hline: Option<(f64, &str)>,
    xa: &Axis,
) -> Vec<(i32, i32)> {
    let mut out = Vec::new();
    let mut line = |pts: &[(f64, f64)]| {
        let px: Vec<(i32, i32)> = pts.iter().map(|p| chart.backend_coord(p)).collect();
        if let Some(&first) = px.first() {
            out.push(first);
        }
        for w in px.windows(2) {
            let (a, b) = (w[0], w[1]);
            let n = ((b.0 - a.0).abs().max((b.1 - a.1).abs()) / 3).clamp(1, 400);
            for k in 1..=n {
                out.push((a.0 + (b.0 - a.0) * k / n, a.1 + (b.1 - a.1) * k / n));
            }
        }
    };
    for seg in segs.iter().flatten() {
        line(seg);
    }
    if let Some((y, _)) = hline {
        line(&[(xa.lo, y), (xa.hi, y)]);
    }
    out
}

/// Top-left corner for a legend of `size` inside `plot` covering the fewest
/// of `pts`, and that count. `upper_only`: only the upper positions.
fn place_legend(
    plot: &(Range<i32>, Range<i32>),
    size: (i32, i32),
    pts: &[(i32, i32)],
    upper_only: bool,
) -> ((i32, i32), usize) {
    let (xr, yr) = plot;
    let inset = 10;
    let left = xr.start + inset;
    let right = xr.end - inset - size.0;
    let top = yr.start + inset;
    let bottom = yr.end - inset - size.1;
    let mid = xr.start + (xr.end - xr.start - size.0) / 2;
    let mut cands = vec![(right, top), (left, top), (mid, top)];
    if !upper_only {
        cands.extend([(right, bottom), (left, bottom)]);
    }
    let mut best = (cands[0], usize::MAX);
    for c in cands {
        let hits = pts
            .iter()
            .filter(|p| {
                p.0 >= c.0 - 4
                    && p.0 <= c.0 + size.0 + 4
                    && p.1 >= c.1 - 4
                    && p.1 <= c.1 + size.1 + 4
            })
            .count();
        if hits < best.1 {
            best = (c, hits);
        }
    }
    best
}

// ---------------------------------------------------------------------------
// Axes, ticks, numbers
// ---------------------------------------------------------------------------

/// One axis in plotting space (log10 of the value on a log axis).
#[derive(Clone, Debug)]
struct Axis {
    lo: f64,
    hi: f64,
    /// Labelled tick positions.
    major: Vec<f64>,
    /// Light grid positions.
    minor: Vec<f64>,
    log: bool,
    /// Linear tick spacing (1 on log axes).
    step: f64,
    decimals: usize,
    sci: bool,
}

impl Axis {
    /// Linear axis exactly over `[lo, hi]` with about `target` ticks.
    fn exact(lo: f64, hi: f64, target: usize) -> Axis {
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
        }
    }

    /// Linear axis from 0 (or `lo`) to `hi` (used for polar rings).
    fn linear(lo: f64, hi: f64, target: usize) -> Axis {
        Axis::exact(lo, hi, target)
    }

    /// Logarithmic axis over `[lo, hi]` given as log10 values.
    fn log10(lo: f64, hi: f64) -> Axis {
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
        }
    }

    fn coord(&self) -> Axis1 {
        TickedCoord {
            inner: (self.lo..self.hi).into(),
            major: self.major.clone(),
            minor: self.minor.clone(),
        }
    }

    /// Tick label of plotting-space value `v`.
    fn fmt(&self, v: f64) -> String {
        if self.log {
            return fmt_short(10f64.powf(v));
        }
        let v = if v.abs() < self.step * 1e-6 { 0.0 } else { v };
        if v == 0.0 && self.sci {
            "0".to_string()
        } else if self.sci {
            let digits = (v.abs().log10().floor() - self.step.log10().floor()).max(0.0) as usize;
            trim_sci(&format!("{:.*e}", digits, v))
        } else {
            format!("{:.*}", self.decimals, v)
        }
    }
}

/// A linear plotters coordinate with given tick (bold grid) and light grid
/// positions.
#[derive(Clone)]
struct TickedCoord {
    inner: RangedCoordf64,
    major: Vec<f64>,
    minor: Vec<f64>,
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
fn nice_step(raw: f64) -> f64 {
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
fn multiples(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let k0 = (lo / step - 1e-9).ceil() as i64;
    let k1 = (hi / step + 1e-9).floor() as i64;
    if k1 - k0 > 1000 {
        return Vec::new();
    }
    (k0..=k1).map(|k| k as f64 * step).collect()
}

/// log10 of `m 10^e` within `[lo, hi]` (log10 values) for the mantissas.
fn mantissa_ticks(lo: f64, hi: f64, ms: &[u32]) -> Vec<f64> {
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

/// A short label for a value: three significant digits, plain where it
/// reads well, else `1.5e-6`.
fn fmt_short(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let mag = v.abs().log10().floor();
    let r = {
        let q = 10f64.powf(mag - 2.0);
        (v / q).round() * q
    };
    if (-4.0..6.0).contains(&mag) {
        let decimals = (2.0 - mag).max(0.0) as usize;
        let s = format!("{r:.decimals$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        trim_sci(&format!("{r:.2e}"))
    }
}

/// `1.50e-6` -> `1.5e-6`, `2.00e3` -> `2e3`.
fn trim_sci(s: &str) -> String {
    match s.split_once('e') {
        Some((m, e)) if m.contains('.') => {
            format!("{}e{}", m.trim_end_matches('0').trim_end_matches('.'), e)
        }
        _ => s.to_string(),
    }
}

/// A non-degenerate finite range containing `[lo, hi]`.
fn sane_range(lo: f64, hi: f64) -> (f64, f64) {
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

fn transform(v: f64, log: bool) -> Option<f64> {
    if log {
        (v > 0.0 && v.is_finite()).then(|| v.log10())
    } else {
        v.is_finite().then_some(v)
    }
}

/// Splits a sequence of optional points into runs of valid ones.
fn split_finite(pts: impl Iterator<Item = Option<(f64, f64)>>) -> Vec<Vec<(f64, f64)>> {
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
fn covers_full_circle(angles: &[f64]) -> bool {
    if angles.len() < 3 {
        return false;
    }
    let (lo, hi) = min_max(angles);
    let span = hi - lo;
    let step = span / (angles.len() - 1) as f64;
    span + 1.5 * step >= std::f64::consts::TAU - 1e-9
}

/// Cell boundaries around the centres `c` (midpoints, extrapolated at the
/// ends).
fn cell_edges(c: &[f64]) -> Vec<f64> {
    if c.len() == 1 {
        let d = if c[0] == 0.0 { 0.5 } else { 0.05 * c[0].abs() };
        return vec![c[0] - d, c[0] + d];
    }
    let mut e = Vec::with_capacity(c.len() + 1);
    e.push(c[0] - (c[1] - c[0]) / 2.0);
    for w in c.windows(2) {
        e.push((w[0] + w[1]) / 2.0);
    }
    let n = c.len();
    e.push(c[n - 1] + (c[n - 1] - c[n - 2]) / 2.0);
    e
}

fn min_max(v: &[f64]) -> (f64, f64) {
    v.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        })
}

/// Bounding box of finite points.
#[derive(Clone, Copy, Debug)]
struct BBox {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
}

impl BBox {
    fn new() -> Self {
        BBox {
            x0: f64::INFINITY,
            x1: f64::NEG_INFINITY,
            y0: f64::INFINITY,
            y1: f64::NEG_INFINITY,
        }
    }
    fn add(&mut self, (x, y): (f64, f64)) {
        if x.is_finite() && y.is_finite() {
            self.x0 = self.x0.min(x);
            self.x1 = self.x1.max(x);
            self.y0 = self.y0.min(y);
            self.y1 = self.y1.max(y);
        }
    }
    fn is_empty(&self) -> bool {
        self.x0 > self.x1
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::jacobian_b;
    use crate::model::CasterParams;
    use std::f64::consts::PI;

    fn is_svg_with(s: &str, title: &str) -> bool {
        s.starts_with("<svg") && s.contains(title) && s.trim_end().ends_with("</svg>")
    }

    fn sample_kappa(n: usize) -> Vec<(f64, f64)> {
        (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                (a, 1.5 + 0.8 * (2.0 * a).cos())
            })
            .collect()
    }

    #[test]
    fn contact_point_matches_jacobian_columns() {
        let mut p = CasterParams::thesis();
        for &(h, b) in &[(0.325, 0.02), (0.4, 0.1), (0.2, -0.05)] {
            p.h = h;
            p.b = b;
            for i in 0..12 {
                for j in 0..12 {
                    let beta = 0.53 * i as f64 - 2.0;
                    let phi = 0.61 * j as f64 - 3.0;
                    let j_b = jacobian_b(&p, beta, phi);
                    let c = contact_point(h, b, beta, phi);
                    // sigma column: z x (o - c) = (c_y, -c_x).
                    assert!((j_b[(0, 0)] - c[1]).abs() < 1e-12);
                    assert!((j_b[(1, 0)] + c[0]).abs() < 1e-12);
                    // phi column: z x (o - p) for the steering axis p.
                    let s = crate::model::steering_axis_position(h, beta);
                    assert!((j_b[(0, 2)] - s[1]).abs() < 1e-12);
                    assert!((j_b[(1, 2)] + s[0]).abs() < 1e-12);
                    // Link of length |b|; rolling (rho column) along it.
                    let link = [s[0] - c[0], s[1] - c[1]];
                    assert!((link[0].hypot(link[1]) - b.abs()).abs() < 1e-12);
                    let roll = [j_b[(0, 1)], j_b[(1, 1)]];
                    assert!((roll[0] * link[1] - roll[1] * link[0]).abs() < 1e-12);
                }
            }
        }
        // phi = 0: contact radially outward of the axis, wheel toward centre.
        let beta = 0.7;
        let c = contact_point(0.3, 0.05, beta, 0.0);
        let s = crate::model::steering_axis_position(0.3, beta);
        assert!((c[0].hypot(c[1]) - 0.35).abs() < 1e-12);
        assert!((c[0] * s[1] - c[1] * s[0]).abs() < 1e-12);
    }

    #[test]
    fn ticks_and_numbers() {
        assert_eq!(nice_step(0.23), 0.2);
        assert_eq!(nice_step(0.4), 0.5);
        assert_eq!(nice_step(1.0), 1.0);
        assert_eq!(nice_step(1.7), 2.0);
        assert_eq!(nice_step(8.0), 10.0);
        let a = Axis::exact(0.0, 1.0, 5);
        let labels: Vec<String> = a.major.iter().map(|&v| a.fmt(v)).collect();
        assert_eq!(labels, ["0.0", "0.2", "0.4", "0.6", "0.8", "1.0"]);
        assert_eq!(fmt_short(0.02), "0.02");
        assert_eq!(fmt_short(10.0), "10");
        assert_eq!(fmt_short(1234.0), "1230");
        assert_eq!(fmt_short(2.5e-7), "2.5e-7");
        let l = Axis::log10(-3.0, 2.0);
        assert_eq!(l.major.len(), 6);
        assert_eq!(l.fmt(-3.0), "0.001");
        let l = Axis::log10(0.2, 0.8);
        assert!(l.major.len() >= 2);
    }

    #[test]
    fn every_plot_is_svg_with_its_title() {
        let s1 = ("wheel 1".to_string(), sample_kappa(72));
        let s2 = (
            "wheel 2".to_string(),
            sample_kappa(72)
                .into_iter()
                .map(|(a, k)| (a, k * 1.3))
                .collect(),
        );
        let svg = cnpp(
            "CNPP test",
            &[s1.clone(), s2.clone()],
            Some(3.0),
            "steering angle φ [°]",
        )
        .unwrap();
        assert!(is_svg_with(&svg, "CNPP test"));
        assert!(svg.contains("isotropy (κ = 1)"));
        assert!(svg.contains("singular region (clipped at 3)"));

        let opts = LineOpts {
            log_y: true,
            markers: true,
            hline: Some((1.0, "κ = 1".into())),
            ..LineOpts::default()
        };
        let svg = lines(
            "Lines test",
            "x [m]",
            "κ [-]",
            &[s1.clone(), s2.clone()],
            &opts,
        )
        .unwrap();
        assert!(is_svg_with(&svg, "Lines test"));
        assert!(svg.contains("x [m]") && svg.contains("κ [-]"));

        let p = Panel {
            title: "Drive rates".into(),
            x_label: "t [s]".into(),
            y_label: "ρ̇ [rad/s]".into(),
            series: vec![s1.clone()],
        };
        let svg = panels("Panels test", &[p.clone(), p.clone(), p.clone(), p]).unwrap();
        assert!(is_svg_with(&svg, "Panels test") && svg.contains("Drive rates"));

        let xs = [0.01, 0.02, 0.03];
        let ys = [0.05, 0.06];
        let z = vec![vec![1.0, 2.0, 3.0], vec![4.0, 5.0, 6.0]];
        let mask = vec![vec![false, true, false], vec![false, false, false]];
        let svg = heatmap(
            "Heatmap test",
            "b [m]",
            "r [m]",
            &xs,
            &ys,
            &z,
            "κ",
            Some(&mask),
        )
        .unwrap();
        assert!(is_svg_with(&svg, "Heatmap test") && svg.contains("infeasible"));

        let e = Ellipse {
            axes: [[1.0, 0.0], [0.0, 1.0]],
            lengths: [2.0, 1.0],
        };
        let svg = ellipses(
            "Ellipse test",
            &[("a".into(), [0.0, 0.0], e), ("b".into(), [1.0, 1.0], e)],
            "x [m]",
            "y [m]",
        )
        .unwrap();
        assert!(is_svg_with(&svg, "Ellipse test"));

        let svg = base_picture(
            "Base test",
            0.325,
            0.02,
            &[0.0, 2.0 * PI / 3.0, 4.0 * PI / 3.0],
            &[("initial".into(), vec![0.0; 3])],
        )
        .unwrap();
        assert!(is_svg_with(&svg, "Base test") && svg.contains("wheels: initial"));
    }

    #[test]
    fn non_finite_values_are_skipped() {
        let bad = vec![
            (0.0, f64::NAN),
            (0.5, 2.0),
            (1.0, f64::INFINITY),
            (1.5, 3.0),
            (f64::NAN, 1.0),
            (2.0, f64::NEG_INFINITY),
            (2.5, 0.0),
        ];
        let s = [
            ("bad".to_string(), bad.clone()),
            (
                "also".to_string(),
                bad.iter().map(|&(x, y)| (x, -y)).collect(),
            ),
        ];
        for clip in [None, Some(10.0)] {
            assert!(cnpp("nan cnpp", &s, clip, "φ").unwrap().starts_with("<svg"));
        }
        for log in [false, true] {
            let opts = LineOpts {
                log_x: log,
                log_y: log,
                markers: true,
                hline: Some((f64::NAN, "ref".into())),
            };
            assert!(
                lines("nan lines", "x", "y", &s, &opts)
                    .unwrap()
                    .starts_with("<svg")
            );
        }
        let p = Panel {
            title: "p".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            series: s.to_vec(),
        };
        assert!(panels("nan panels", &[p]).unwrap().starts_with("<svg"));
        let z = vec![vec![f64::NAN, 1.0], vec![f64::INFINITY, 2.0]];
        assert!(
            heatmap(
                "nan heat",
                "x",
                "y",
                &[0.0, 1.0],
                &[0.0, 1.0],
                &z,
                "z",
                None
            )
            .unwrap()
            .starts_with("<svg")
        );
        let z = vec![vec![f64::NAN, f64::NAN], vec![f64::NAN, f64::NAN]];
        assert!(
            heatmap(
                "all nan heat",
                "x",
                "y",
                &[0.0, 1.0],
                &[0.0, 1.0],
                &z,
                "z",
                None
            )
            .is_ok()
        );
        let opts = HeatmapOpts {
            log_z: true,
            z_range: None,
        };
        let z = vec![vec![-1.0, 0.0], vec![1.0, 1e6]];
        assert!(
            heatmap_with(
                "log heat",
                "x",
                "y",
                &[0.0, 1.0],
                &[0.0, 1.0],
                &z,
                "z",
                None,
                &opts
            )
            .is_ok()
        );
        let e = Ellipse {
            axes: [[f64::NAN, 0.0], [0.0, 1.0]],
            lengths: [1.0, f64::INFINITY],
        };
        assert!(
            ellipses("nan ellipse", &[("e".into(), [0.0, 0.0], e)], "x", "y")
                .unwrap()
                .starts_with("<svg")
        );
        assert!(
            base_picture(
                "nan base",
                0.3,
                0.02,
                &[0.0, f64::NAN],
                &[("s".into(), vec![f64::NAN, 1.0])]
            )
            .is_ok()
        );
    }

    #[test]
    fn empty_inputs_do_not_panic() {
        let empty: [Series; 0] = [];
        assert!(cnpp("e", &empty, None, "φ").is_ok());
        assert!(cnpp("e", &[("x".into(), vec![])], Some(10.0), "φ").is_ok());
        assert!(cnpp("e", &empty, Some(f64::NAN), "φ").is_err());
        assert!(lines("e", "x", "y", &empty, &LineOpts::default()).is_ok());
        assert!(
            lines(
                "e",
                "x",
                "y",
                &[("x".into(), vec![])],
                &LineOpts {
                    log_x: true,
                    ..LineOpts::default()
                }
            )
            .is_ok()
        );
        assert!(panels("e", &[]).is_err());
        assert!(panels("e", &[Panel::default()]).is_ok());
        assert!(heatmap("e", "x", "y", &[], &[], &[], "z", None).is_err());
        assert!(heatmap("e", "x", "y", &[1.0], &[1.0], &[vec![]], "z", None).is_err());
        assert!(ellipses("e", &[], "x", "y").is_ok());
        assert!(base_picture("e", 0.3, 0.02, &[], &[]).is_ok());
        assert!(base_picture("e", 0.3, 0.02, &[0.0], &[("s".into(), vec![])]).is_err());
        assert!(base_picture("e", 0.0, 0.02, &[0.0], &[]).is_err());
    }

    /// Writes one sample of every figure to `$TMPDIR/isocaster_plots/` for
    /// looking at: `cargo test --release --lib plot -- --ignored`.
    #[test]
    #[ignore = "writes sample figures to the temp directory"]
    fn write_samples() {
        let dir = std::env::temp_dir().join("isocaster_plots");
        std::fs::create_dir_all(&dir).unwrap();
        let put = |name: &str, s: String| std::fs::write(dir.join(name), s).unwrap();
        let p = CasterParams::thesis();
        // Synthetic condition numbers over the steering angle.
        let kappa = |amp: f64, lobes: f64, off: f64| -> Vec<(f64, f64)> {
            (0..=360)
                .map(|i| {
                    let phi = f64::from(i).to_radians();
                    (phi, 1.0 + off + amp * (0.5 + 0.5 * (lobes * phi).cos()))
                })
                .collect()
        };
        let s = vec![
            ("b = 0.02 m, r = 0.06 m".to_string(), kappa(1.5, 2.0, 0.3)),
            ("b = 0.05 m, r = 0.05 m".to_string(), kappa(0.8, 3.0, 0.1)),
            ("b = 0.1 m, r = 0.02 m".to_string(), kappa(0.2, 1.0, 0.02)),
        ];
        put(
            "cnpp.svg",
            cnpp(
                "Condition number polar plot, single wheel",
                &s,
                None,
                "steering angle φ [°]",
            )
            .unwrap(),
        );
        let sing: Vec<(f64, f64)> = (0..=360)
            .map(|i| {
                let a = f64::from(i).to_radians();
                (a, 1.2 + 0.3 * a.cos() + 2.0 / (a - PI).abs().max(1e-3))
            })
            .collect();
        put(
            "cnpp_clip.svg",
            cnpp(
                "CNPP with a singular region",
                &[("base, θ̇ weighted".into(), sing)],
                Some(10.0),
                "steering angle φ [°]",
            )
            .unwrap(),
        );
        put(
            "lines.svg",
            lines(
                "κ against steering angle",
                "steering angle φ [°]",
                "condition number κ [-]",
                &s.iter()
                    .map(|(l, v)| {
                        (
                            l.clone(),
                            v.iter().map(|&(a, k)| (a.to_degrees(), k)).collect(),
                        )
                    })
                    .collect::<Vec<_>>(),
                &LineOpts {
                    hline: Some((1.0, "isotropy (κ = 1)".into())),
                    ..LineOpts::default()
                },
            )
            .unwrap(),
        );
        let conv: Vec<Series> = (0..5)
            .map(|k| {
                let pts = (1..=40)
                    .map(|i| {
                        let e = f64::from(i) * 25.0;
                        (
                            e,
                            1.0 + 10.0
                                * f64::from(k + 1)
                                * (-(e / (100.0 + 60.0 * f64::from(k)))).exp(),
                        )
                    })
                    .collect();
                (format!("start {}", k + 1), pts)
            })
            .collect();
        put(
            "convergence.svg",
            lines(
                "Convergence of the multi-start search",
                "objective evaluations [-]",
                "best objective [-]",
                &conv,
                &LineOpts {
                    log_y: true,
                    markers: true,
                    ..LineOpts::default()
                },
            )
            .unwrap(),
        );
        let many: Vec<Series> = (0..20)
            .map(|k| {
                (
                    format!("start {}", k + 1),
                    (1..=30)
                        .map(|i| (f64::from(i) * 10.0, 1.0 + f64::from(k) / f64::from(i)))
                        .collect(),
                )
            })
            .collect();
        put(
            "many.svg",
            lines(
                "Twenty starts",
                "evaluations [-]",
                "best objective [-]",
                &many,
                &LineOpts {
                    log_x: true,
                    ..LineOpts::default()
                },
            )
            .unwrap(),
        );
        let t: Vec<f64> = (0..=200).map(|i| f64::from(i) * 0.05).collect();
        let wheel = |f: &dyn Fn(f64, f64) -> f64| -> Vec<Series> {
            (0..3)
                .map(|w| {
                    let ph = f64::from(w) * 2.0 * PI / 3.0;
                    (
                        format!("wheel {}", w + 1),
                        t.iter().map(|&x| (x, f(x, ph))).collect(),
                    )
                })
                .collect()
        };
        let pan = vec![
            Panel {
                title: "Drive rates".into(),
                x_label: "time t [s]".into(),
                y_label: "ρ̇ [rad/s]".into(),
                series: wheel(&|x, ph| 5.0 * (x + ph).sin()),
            },
            Panel {
                title: "Drive angles".into(),
                x_label: "time t [s]".into(),
                y_label: "ρ [rad]".into(),
                series: wheel(&|x, ph| 5.0 * (1.0 - (x + ph).cos())),
            },
            Panel {
                title: "Steering rates".into(),
                x_label: "time t [s]".into(),
                y_label: "φ̇ [rad/s]".into(),
                series: wheel(&|x, ph| (-x).exp() * (3.0 * x + ph).cos()),
            },
            Panel {
                title: "Steering angles".into(),
                x_label: "time t [s]".into(),
                y_label: "φ [rad]".into(),
                series: wheel(&|x, ph| ph + 0.5 * (1.0 - (-x).exp())),
            },
        ];
        put(
            "panels.svg",
            panels("Simulation: constant twist (0.2 m/s, 0, 0.5 rad/s)", &pan).unwrap(),
        );
        let bs: Vec<f64> = (0..30).map(|i| 0.005 + 0.005 * f64::from(i)).collect();
        let rs: Vec<f64> = (0..25).map(|i| 0.02 + 0.004 * f64::from(i)).collect();
        let z: Vec<Vec<f64>> = rs
            .iter()
            .map(|&r| {
                bs.iter()
                    .map(|&b| 1.0 + ((b - r) / 0.05).powi(2) + 0.1 / b)
                    .collect()
            })
            .collect();
        let mask: Vec<Vec<bool>> = rs
            .iter()
            .map(|&r| bs.iter().map(|&b| b + r > 0.19).collect())
            .collect();
        put(
            "heatmap.svg",
            heatmap(
                "Objective over caster offset and wheel radius",
                "caster offset b [m]",
                "wheel radius r [m]",
                &bs,
                &rs,
                &z,
                "mean condition number κ [-]",
                Some(&mask),
            )
            .unwrap(),
        );
        put(
            "heatmap_log.svg",
            heatmap_with(
                "Log colour scale",
                "b [m]",
                "r [m]",
                &bs,
                &rs,
                &z.iter()
                    .map(|r| r.iter().map(|v| v.powi(3)).collect())
                    .collect::<Vec<_>>(),
                "κ³ [-]",
                None,
                &HeatmapOpts {
                    log_z: true,
                    z_range: None,
                },
            )
            .unwrap(),
        );
        let items: Vec<(String, [f64; 2], Ellipse)> = (0..3)
            .map(|k| {
                let phi = f64::from(k) * 0.8;
                (
                    format!("φ = {:.1} rad", phi),
                    [0.0, 0.0],
                    crate::kinematics::velocity_ellipse(&p, 0.0, phi),
                )
            })
            .collect();
        put(
            "ellipses.svg",
            ellipses(
                "Velocity ellipses of one wheel",
                &items,
                "ẋ [m/s]",
                "ẏ [m/s]",
            )
            .unwrap(),
        );
        // Edge cases: no data, large and tiny numbers, a constant series.
        put(
            "edge_empty.svg",
            lines(
                "No data at all",
                "x [-]",
                "y [-]",
                &[],
                &LineOpts::default(),
            )
            .unwrap(),
        );
        let big: Vec<(f64, f64)> = (0..50)
            .map(|i| (1e-5 * f64::from(i), 2e7 + 1e6 * f64::from(i).sqrt()))
            .collect();
        put(
            "edge_sci.svg",
            lines(
                "Large and tiny numbers",
                "time [s]",
                "torque [N m]",
                &[("big".into(), big)],
                &LineOpts::default(),
            )
            .unwrap(),
        );
        let flat = vec![
            ("flat".to_string(), vec![(0.0, 2.0), (1.0, 2.0), (2.0, 2.0)]),
            ("point".to_string(), vec![(1.5, 2.0)]),
        ];
        put(
            "edge_const.svg",
            lines(
                "Constant series",
                "x [-]",
                "y [-]",
                &flat,
                &LineOpts {
                    markers: true,
                    ..LineOpts::default()
                },
            )
            .unwrap(),
        );
        let betas: Vec<f64> = (0..3).map(|i| f64::from(i) * 2.0 * PI / 3.0).collect();
        put(
            "base.svg",
            base_picture(
                "Base, three wheels",
                0.325,
                0.05,
                &betas,
                &[
                    ("initial".into(), vec![0.0; 3]),
                    ("final".into(), vec![0.6, -1.2, 2.0]),
                ],
            )
            .unwrap(),
        );
    }
}

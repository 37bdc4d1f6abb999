//! Line plots: one chart ([`lines`]) or a grid of panels ([`panels`]).

use super::*;

/// Options of [`lines`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LineOpts {
    /// Logarithmic x axis (non-positive x values are skipped).
    pub log_x: bool,
    /// Logarithmic y axis (non-positive y values are skipped).
    pub log_y: bool,
    /// With `log_y`: the axis is log10 of `y - y_floor`, labelled with `y`
    /// (values at or below the floor are skipped), for values with a known
    /// lower limit such as a condition number's 1 ([`super::log_above`]).
    pub y_floor: Option<f64>,
    /// Draw a marker at every data point (a different shape per series).
    pub markers: bool,
    /// Horizontal reference line `(y, label)`, dashed red across the plot,
    /// e.g. `(1.0, "isotropy (κ = 1)")`.
    pub hline: Option<(f64, String)>,
    /// Draw `hline` at `-y` too (a `±` limit such as a steering-rate limit).
    pub hline_mirror: bool,
    /// A [`Look`] per series (by index; missing ones drawn as usual), for
    /// curves that coincide.
    pub looks: Vec<Look>,
    /// `(n, label)`: the series from index `n` on are drawn thin and grey
    /// beneath the others, with one legend entry `label` for all of them
    /// (many curves of which the first `n` matter: a motor choice's
    /// combinations, the chosen one first). The coloured ones are then
    /// drawn in reverse order, the first on top.
    pub muted_from: Option<(usize, String)>,
}

/// A staircase through `pts` (a best-so-far history `(x, y)`, x
/// increasing): each value holds until the next point, and the last until
/// `x_end` (when beyond the last x). Drawn with [`lines`], this is a
/// convergence plot as steps.
#[must_use]
pub fn steps(pts: &[(f64, f64)], x_end: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(2 * pts.len() + 1);
    for (i, &(x, y)) in pts.iter().enumerate() {
        if i > 0 {
            out.push((x, pts[i - 1].1));
        }
        out.push((x, y));
    }
    if let Some(&(x, y)) = pts.last() {
        if x_end > x {
            out.push((x_end, y));
        }
    }
    out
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
    panels_with_limits(title, panels, &[])
}

/// [`panels`] with a `±` limit line `(y, label)` per panel (`limits[i]` for
/// panel `i`, missing entries and `None` without), dashed red at `y` and
/// `-y`, e.g. the steering-rate limit of the motors.
///
/// # Errors
/// If `panels` is empty, or drawing fails.
pub fn panels_with_limits(
    title: &str,
    panels: &[Panel],
    limits: &[Option<(f64, String)>],
) -> Result<String> {
    ensure!(!panels.is_empty(), "panels: nothing to draw");
    let n = panels.len();
    let cols = if n == 1 { 1 } else { 2 };
    let rows = n.div_ceil(cols);
    let w = if cols == 1 { 800 } else { 1100 };
    let h = 50 + 380 * rows as u32;
    render((w, h), |root| {
        let body = draw_title(root, title, 20.0)?;
        let cells = body.split_evenly((rows, cols));
        for (i, (p, cell)) in panels.iter().zip(&cells).enumerate() {
            let opts = LineOpts {
                hline: limits.get(i).cloned().flatten(),
                hline_mirror: true,
                ..LineOpts::default()
            };
            let cell = cell.margin(4, 6, 6, 6);
            let inner = draw_title(&cell, &p.title, 15.0)?;
            draw_line_chart(
                root,
                &inner,
                &p.x_label,
                &p.y_label,
                &p.series,
                &opts,
                &Fonts::PANEL,
            )?;
        }
        Ok(())
    })
}

/// How [`LineOpts::muted_from`]'s series are drawn.
const MUTED: LineStyle = LineStyle {
    color: MUTED_GREY,
    width: 1,
    dashed: false,
    marker: None,
};

/// The body of [`lines`] and one panel of [`panels`].
pub(super) fn draw_line_chart(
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
    let yoff = if opts.log_y {
        opts.y_floor.unwrap_or(0.0)
    } else {
        0.0
    };
    let ty = |v: f64| transform_above(v, opts.log_y, yoff);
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
        if opts.hline_mirror {
            ylo = ylo.min(-y);
            yhi = yhi.max(-y);
        }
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
            Axis::log10_above(lo, hi, yoff)
        } else {
            Axis::exact(lo, hi, 7)
        }
    };
    let xa = make_x(xlo - xpad, xhi + xpad);
    let mut ya = make_y(ylo - ypad, yhi + ypad);

    // Legend entries.
    let muted = |i: usize| opts.muted_from.as_ref().is_some_and(|(n, _)| i >= *n);
    let mut entries: Vec<LegendEntry> = series
        .iter()
        .enumerate()
        .filter(|(i, _)| !muted(*i))
        .map(|(i, (l, _))| {
            let mut st = look_of(&opts.looks, i).style(series_style(i), i);
            if opts.markers {
                st.marker = Some(MARKERS[i % MARKERS.len()]);
            }
            LegendEntry::line(l, st)
        })
        .collect();
    if let Some((n, l)) = &opts.muted_from {
        if series.len() > *n {
            entries.push(LegendEntry::line(l, MUTED));
        }
    }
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
        let ys: &[f64] = if opts.hline_mirror { &[y, -y] } else { &[y] };
        for &y in ys {
            chart.draw_series(DashedLineSeries::new(
                vec![(xa.lo, y), (xa.hi, y)],
                8,
                5,
                REF_RED.stroke_width(2),
            ))?;
        }
    }
    for ss in segs.iter().enumerate().filter(|(i, _)| muted(*i)) {
        for seg in ss.1 {
            draw_polyline(&mut chart, seg, &MUTED)?;
        }
    }
    // With muted series the first is the one that matters: drawn last, on top.
    let mut order: Vec<usize> = (0..segs.len()).filter(|&i| !muted(i)).collect();
    if opts.muted_from.is_some() {
        order.reverse();
    }
    for (i, ss) in order.into_iter().map(|i| (i, &segs[i])) {
        let look = look_of(&opts.looks, i);
        let style = look.style(series_style(i), i);
        for seg in ss {
            draw_with_look(&mut chart, seg, &style, &look)?;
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

//! Heatmaps over a grid of two parameters, with a Viridis colour bar.

use super::*;

/// A heatmap figure: `z[iy][ix]` over the grid `xs` × `ys` (cell centres,
/// e.g. a sweep of `b` and `r`). Fill what the figure needs and leave the
/// rest to [`Default`]:
///
/// ```
/// # use isocaster::plot::{Heatmap, heatmap};
/// let z = vec![vec![1.0, 2.0], vec![3.0, 4.0]];
/// let svg = heatmap(&Heatmap {
///     title: "κ over b and r",
///     x_label: "offset b [m]",
///     y_label: "wheel radius r [m]",
///     xs: &[0.01, 0.02],
///     ys: &[0.05, 0.06],
///     z: &z,
///     z_label: "κ [-]",
///     ..Heatmap::default()
/// })?;
/// # Ok::<(), anyhow::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Heatmap<'a> {
    /// Figure title.
    pub title: &'a str,
    /// x axis label with unit, e.g. `"offset b [m]"`.
    pub x_label: &'a str,
    /// y axis label with unit.
    pub y_label: &'a str,
    /// Cell centres along x (columns of `z`).
    pub xs: &'a [f64],
    /// Cell centres along y (rows of `z`).
    pub ys: &'a [f64],
    /// Values, `z[iy][ix]`.
    pub z: &'a [Vec<f64>],
    /// Label of the colour bar, with unit.
    pub z_label: &'a str,
    /// Infeasible cells, `mask[iy][ix] == true`: drawn grey and hatched,
    /// with a legend entry "infeasible", and left out of the colour range.
    pub mask: Option<&'a [Vec<bool>]>,
    /// Logarithmic colour scale (non-positive cells are left blank), for
    /// values spanning decades such as condition numbers near singularity.
    pub log_z: bool,
    /// Fixed colour range `(min, max)`; values outside are drawn with the
    /// end colours. Default: the range of the finite, feasible cells.
    pub z_range: Option<(f64, f64)>,
    /// The best cell `(iy, ix)`, outlined in red with a legend entry.
    pub best: Option<(usize, usize)>,
    /// Why each masked cell is infeasible (`labels[iy][ix]`, e.g. the
    /// tightest constraint): one hatch style per distinct label, each with
    /// its legend entry "infeasible: label".
    pub mask_labels: Option<&'a [Vec<String>]>,
}

/// Draws a [`Heatmap`], coloured by the perceptual Viridis colour map with
/// a colour bar labelled `z_label`. Non-finite cells are left blank
/// ("no data").
///
/// # Errors
/// If the grid is empty, `z` or `mask` do not have the shape
/// `ys.len()` × `xs.len()`, a coordinate is not finite, `z_range` is not an
/// increasing finite pair (positive with `log_z`), or drawing fails.
pub fn heatmap(spec: &Heatmap<'_>) -> Result<String> {
    let Heatmap {
        title,
        x_label,
        y_label,
        xs,
        ys,
        z,
        z_label,
        mask,
        log_z,
        z_range,
        best,
        mask_labels,
    } = *spec;
    ensure!(!xs.is_empty() && !ys.is_empty(), "heatmap: empty grid");
    ensure!(
        xs.iter().chain(ys).all(|v| v.is_finite()),
        "heatmap: grid coordinates must be finite"
    );
    grid_shape("z", z, ys.len(), xs.len())?;
    if let Some(m) = mask {
        grid_shape("mask", m, ys.len(), xs.len())?;
    }
    let masked = |iy: usize, ix: usize| mask.is_some_and(|m| m[iy][ix]);
    if let Some(l) = mask_labels {
        grid_shape("mask_labels", l, ys.len(), xs.len())?;
    }
    // Distinct failure labels of the masked cells, in first-seen order;
    // hatch style = position + 1.
    let mut kinds: Vec<&str> = Vec::new();
    for iy in 0..ys.len() {
        for ix in 0..xs.len() {
            if masked(iy, ix) {
                if let Some(l) = mask_labels {
                    let l = l[iy][ix].as_str();
                    if !kinds.contains(&l) {
                        kinds.push(l);
                    }
                }
            }
        }
    }
    let hatch_of = |iy: usize, ix: usize| -> u8 {
        mask_labels
            .and_then(|l| kinds.iter().position(|k| *k == l[iy][ix]))
            .map_or(1, |p| (p % 250) as u8 + 1)
    };
    // Colour values (log10 with log_z).
    let cval = |v: f64| -> Option<f64> {
        if log_z {
            (v > 0.0 && v.is_finite()).then(|| v.log10())
        } else {
            v.is_finite().then_some(v)
        }
    };
    let (zlo, zhi) = match z_range {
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
    let z_axis = if log_z {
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
        // Room for the longer legend labels of failures and the best cell.
        let right = if kinds.is_empty() && best.is_none() {
            190
        } else {
            250
        };
        let (main, _) = body.split_horizontally(bw.saturating_sub(right));
        let fonts = Fonts::MAIN;
        let mut chart = build_chart(&main, &xa, &ya, &fonts, 0)?;
        let area = chart.plotting_area().clone();
        for (iy, row) in z.iter().enumerate() {
            for (ix, &v) in row.iter().enumerate() {
                let (x0, x1) = (xe[ix], xe[ix + 1]);
                let (y0, y1) = (ye[iy], ye[iy + 1]);
                if masked(iy, ix) {
                    area.draw(&Rectangle::new([(x0, y0), (x1, y1)], MASK_FILL.filled()))?;
                    for seg in hatch_segments(hatch_of(iy, ix), (x0, y0), (x1, y1)) {
                        area.draw(&PathElement::new(seg.to_vec(), MASK_HATCH.stroke_width(1)))?;
                    }
                } else if let Some(c) = cval(v) {
                    let t = ((c - zlo) / (zhi - zlo)).clamp(0.0, 1.0);
                    area.draw(&Rectangle::new([(x0, y0), (x1, y1)], viridis(t).filled()))?;
                }
            }
        }
        if let Some((iy, ix)) = best.filter(|&(iy, ix)| iy < ys.len() && ix < xs.len()) {
            let cell = [(xe[ix], ye[iy]), (xe[ix + 1], ye[iy + 1])];
            area.draw(&Rectangle::new(cell, WHITE.stroke_width(5)))?;
            area.draw(&Rectangle::new(cell, REF_RED.stroke_width(3)))?;
        }
        draw_mesh(&mut chart, &xa, &ya, x_label, y_label, &fonts, false)?;

        // Colour bar to the right of the plot, same height.
        let (px, py) = chart.plotting_area().get_pixel_range();
        let mut entries = Vec::new();
        if any_mask && kinds.is_empty() {
            entries.push(LegendEntry::patch("infeasible", MASK_FILL, true));
        }
        for (k, l) in kinds.iter().enumerate() {
            entries.push(LegendEntry::patch_hatched(
                &format!("infeasible: {l}"),
                MASK_FILL,
                (k % 250) as u8 + 1,
            ));
        }
        if best.is_some() {
            entries.push(LegendEntry::line(
                "best",
                LineStyle {
                    color: REF_RED,
                    width: 3,
                    dashed: false,
                    marker: None,
                },
            ));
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

/// Colour bar in pixel box `(x0, y0, x1, y1)` with ticks on the right and
/// the rotated label beyond them.
pub(super) fn draw_colour_bar(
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
pub(super) fn viridis(t: f64) -> RGBColor {
    ViridisRGB.get_color(t.clamp(0.0, 1.0) as f32)
}

/// Cell boundaries around the centres `c` (midpoints, extrapolated at the
/// ends).
pub(super) fn cell_edges(c: &[f64]) -> Vec<f64> {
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

/// That the grid `what` has `rows` rows of `cols` values each.
fn grid_shape<T>(what: &str, grid: &[Vec<T>], rows: usize, cols: usize) -> Result<()> {
    ensure!(
        grid.len() == rows && grid.iter().all(|row| row.len() == cols),
        "heatmap: {what} must have {rows} rows of {cols} values"
    );
    Ok(())
}

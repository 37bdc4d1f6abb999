//! Legends: their entries, size, placement where they cover the fewest
//! data points, and drawing.

use super::*;

pub(super) enum Glyph {
    Line(LineStyle),
    /// `hatch`: 0 none, otherwise a [`hatch_segments`] style.
    Patch {
        fill: RGBColor,
        hatch: u8,
    },
    Note,
}

pub(super) struct LegendEntry {
    pub(super) label: String,
    pub(super) glyph: Glyph,
}

impl LegendEntry {
    pub(super) fn line(label: &str, st: LineStyle) -> Self {
        LegendEntry {
            label: clip_label(label),
            glyph: Glyph::Line(st),
        }
    }
    pub(super) fn patch(label: &str, fill: RGBColor, hatch: bool) -> Self {
        Self::patch_hatched(label, fill, u8::from(hatch))
    }
    pub(super) fn patch_hatched(label: &str, fill: RGBColor, hatch: u8) -> Self {
        LegendEntry {
            label: clip_label(label),
            glyph: Glyph::Patch { fill, hatch },
        }
    }
    pub(super) fn note(label: &str) -> Self {
        LegendEntry {
            label: label.to_string(),
            glyph: Glyph::Note,
        }
    }
}

pub(super) fn clip_label(s: &str) -> String {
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
pub(super) fn cap_legend(mut entries: Vec<LegendEntry>) -> Vec<LegendEntry> {
    if entries.len() > LEGEND_MAX_ROWS {
        let more = entries.len() - (LEGEND_MAX_ROWS - 1);
        entries.truncate(LEGEND_MAX_ROWS - 1);
        entries.push(LegendEntry::note(&format!("… and {more} more")));
    }
    entries
}

pub(super) const GLYPH_W: i32 = 28;

pub(super) fn row_height(px: f64) -> i32 {
    (px * 1.55).round() as i32
}

/// Width of one legend entry (glyph and text) [px].
pub(super) fn entry_width(e: &LegendEntry, px: f64) -> i32 {
    match e.glyph {
        Glyph::Note => text_width(&e.label, px),
        _ => GLYPH_W + 8 + text_width(&e.label, px),
    }
}

/// Gap between entries of a one-row legend [px].
pub(super) const ROW_GAP: i32 = 18;

/// Legend box size [px]: one entry per row, or all in one row.
pub(super) fn legend_size(entries: &[LegendEntry], px: f64, one_row: bool) -> (i32, i32) {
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
pub(super) fn draw_legend(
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
                for seg in hatch_segments(*hatch, (a.0, b.1), (b.0, a.1)) {
                    root.draw(&PathElement::new(seg.to_vec(), MASK_HATCH.stroke_width(1)))?;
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
pub(super) fn pixel_samples(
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
pub(super) fn place_legend(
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

/// The hatch lines of style `k` in the box from `lo` (left, bottom) to `hi`
/// (right, top): 0 none, 1 `/`, 2 `\\`, 3 `-`, 4 `|`, 5 `x`, then again
/// from 1. One style per failing constraint of a heatmap.
pub(super) fn hatch_segments<T>(k: u8, lo: (T, T), hi: (T, T)) -> Vec<[(T, T); 2]>
where
    T: Copy + std::ops::Add<Output = T> + std::ops::Div<Output = T> + From<u8>,
{
    let mid = |a: T, b: T| (a + b) / T::from(2);
    let (x0, y0) = lo;
    let (x1, y1) = hi;
    if k == 0 {
        return Vec::new();
    }
    match (k - 1) % 5 {
        0 => vec![[(x0, y0), (x1, y1)]],
        1 => vec![[(x0, y1), (x1, y0)]],
        2 => vec![[(x0, mid(y0, y1)), (x1, mid(y0, y1))]],
        3 => vec![[(mid(x0, x1), y0), (mid(x0, x1), y1)]],
        _ => vec![[(x0, y0), (x1, y1)], [(x0, y1), (x1, y0)]],
    }
}

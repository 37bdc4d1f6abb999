//! A two-objective front ([`front`]): the points in the plane of the two
//! objectives, the kept ones joined, dominated ones hollow, each numbered,
//! beside a table of every point's design values.

use super::*;

/// One point of a [`front`]: its two objective values, whether it is
/// dominated, and its design values (one per [`Front::columns`] entry).
#[derive(Clone, Debug, PartialEq)]
pub struct FrontPoint {
    pub a: f64,
    pub b: f64,
    pub dominated: bool,
    pub values: Vec<f64>,
}

/// What [`front`] draws.
#[derive(Clone, Debug, PartialEq)]
pub struct Front {
    pub title: String,
    /// Axis labels with units, e.g. `"translational κ (w_max max + w_mean mean)"`.
    pub a_label: String,
    pub b_label: String,
    /// Lower limit of each objective's values (1 for a condition number),
    /// below which the axis does not extend.
    pub a_floor: Option<f64>,
    pub b_floor: Option<f64>,
    /// Labels of the end points (`points[0]`, the last point).
    pub ends: (String, String),
    /// Names of the design values, with units, e.g. `"b [m]"`.
    pub columns: Vec<String>,
    pub points: Vec<FrontPoint>,
}

/// Whether an axis over the finite positive values `v` is drawn on a log
/// scale: they span at least a decade.
#[must_use]
pub fn spans_decade(v: &[f64]) -> bool {
    let lo = v
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold(f64::INFINITY, f64::min);
    let hi = v
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    lo > 0.0 && hi / lo >= 10.0
}

/// The front of a two-objective trade-off (a Pareto front, SPEC 9): a
/// scatter of the points with nice ticks, a log axis where an objective
/// spans a decade or more (so that one outlier does not squash the rest),
/// axes that stop at an objective's floor (`κ >= 1`), and beside it a table
/// with every design value of every point, its width fitted to its columns.
///
/// # Errors
/// If drawing fails.
pub fn front(f: &Front) -> Result<String> {
    let fonts = Fonts::MAIN;
    let table_px = 11.0;
    let (cells, notes) = table_cells(f);
    let ncols = cells.first().map_or(0, Vec::len);
    let widths: Vec<usize> = (0..ncols)
        .map(|c| {
            cells
                .iter()
                .map(|r| r[c].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    // Monospace advance is about 0.6 em.
    let char_px = table_px * 0.62;
    let col_x: Vec<i32> = widths
        .iter()
        .scan(0.0, |x, &w| {
            *x += (w as f64 + 2.0) * char_px;
            Some(x.round() as i32)
        })
        .collect();
    let notes_w = notes
        .iter()
        .map(|n| text_width(n, table_px))
        .max()
        .unwrap_or(0);
    let table_w = col_x.last().copied().unwrap_or(0).max(notes_w) + 24;
    let chart_w = 640;
    let width = (chart_w + table_w).max(800) as u32;
    let height = (90.0 + 16.0 * (cells.len() + notes.len()) as f64).max(600.0) as u32;
    let a: Vec<f64> = f.points.iter().map(|p| p.a).collect();
    let b: Vec<f64> = f.points.iter().map(|p| p.b).collect();
    // A log axis where the values span a decade, or where their excess
    // over the floor does (κ 1.02 ... 1.5: log of κ - 1).
    let scale = |v: &[f64], floor: Option<f64>| -> (bool, f64) {
        match floor {
            Some(fl) if !spans_decade(v) && log_above(v, fl) => (true, fl),
            _ => (spans_decade(v), 0.0),
        }
    };
    let ((log_x, off_x), (log_y, off_y)) = (scale(&a, f.a_floor), scale(&b, f.b_floor));
    render((width, height), |root| {
        let body = draw_title(root, &f.title, 18.0)?;
        let (left, right) = body.split_horizontally(chart_w);
        let left = left.shrink((0, 0), (chart_w as u32, 560.min(height - 40)));
        let xa = objective_axis(&a, log_x, off_x, f.a_floor);
        let ya = objective_axis(&b, log_y, off_y, f.b_floor);
        let mut chart = build_chart(&left, &xa, &ya, &fonts, 0)?;
        let x_label = format!("{}{}", f.a_label, log_note(log_x, off_x));
        let y_label = format!("{}{}", f.b_label, log_note(log_y, off_y));
        draw_mesh(&mut chart, &xa, &ya, &x_label, &y_label, &fonts, true)?;
        let at = |p: &FrontPoint| {
            transform_above(p.a, log_x, off_x).zip(transform_above(p.b, log_y, off_y))
        };
        let kept: Vec<(f64, f64)> = f
            .points
            .iter()
            .filter(|p| !p.dominated)
            .filter_map(at)
            .collect();
        let blue = PALETTE[0];
        chart.draw_series(LineSeries::new(kept, blue.stroke_width(2)))?;
        let last = f.points.len().saturating_sub(1);
        for (i, p) in f.points.iter().enumerate() {
            let Some(xy) = at(p) else { continue };
            let dot = if p.dominated {
                Circle::new(xy, 4, blue.stroke_width(2))
            } else {
                Circle::new(xy, 4, blue.filled())
            };
            chart.draw_series(std::iter::once(dot))?;
            let mut label = format!("{i:02}");
            if i == 0 {
                label = format!("{label} {}", f.ends.0);
            } else if i == last {
                label = format!("{label} {}", f.ends.1);
            }
            chart.draw_series(std::iter::once(
                EmptyElement::at(xy) + Text::new(label, (7, -12), font(11.0)),
            ))?;
        }
        let mono = |anchor: HPos| {
            TextStyle::from(("monospace", table_px * 1.24).into_font())
                .color(&BLACK)
                .pos(Pos::new(anchor, VPos::Top))
        };
        let (tx, ty) = (8, 10);
        for (k, row) in cells.iter().enumerate() {
            let y = ty + 16 * k as i32;
            for (c, cell) in row.iter().enumerate() {
                right.draw(&Text::new(
                    cell.clone(),
                    (tx + col_x[c], y),
                    mono(HPos::Right),
                ))?;
            }
        }
        for (k, n) in notes.iter().enumerate() {
            let y = ty + 16 * (cells.len() + 1 + k) as i32;
            right.draw(&Text::new(
                n.clone(),
                (tx, y),
                font(table_px).pos(Pos::new(HPos::Left, VPos::Top)),
            ))?;
        }
        Ok(())
    })
}

/// What an axis label adds for its scale: nothing (linear), ", log scale",
/// or ", log scale of (value - 1)" for a log axis above a floor of 1.
pub(super) fn log_note(log: bool, offset: f64) -> String {
    match (log, offset) {
        (false, _) => String::new(),
        (true, 0.0) => ", log scale".to_string(),
        (true, o) => format!(", log scale of (value − {})", format::short(o)),
    }
}

/// The axis of one objective: log10 (of the value less `offset`) when
/// `log`, else linear with nice ticks; padded by 6 % but never below
/// `floor`.
fn objective_axis(v: &[f64], log: bool, offset: f64, floor: Option<f64>) -> Axis {
    let t: Vec<f64> = v
        .iter()
        .filter_map(|&x| transform_above(x, log, offset))
        .collect();
    let lo = t.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = t.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let (lo, hi) = if lo.is_finite() {
        sane_range(lo, hi)
    } else {
        (0.0, 1.0)
    };
    let pad = 0.06 * (hi - lo);
    let mut l = lo - pad;
    if let Some(fl) = floor.and_then(|fl| transform_above(fl, log, offset)) {
        if lo >= fl {
            l = l.max(fl);
        }
    }
    if log {
        Axis::log10_above(l, hi + pad, offset)
    } else {
        Axis::exact(l, hi + pad, 6)
    }
}

/// The table beside the plot: a header row, then a row per point (a `*`
/// after the number of a dominated one), and the notes below it.
fn table_cells(f: &Front) -> (Vec<Vec<String>>, Vec<String>) {
    let mut head = vec!["pt".to_string(), "A".to_string(), "B".to_string()];
    head.extend(f.columns.iter().cloned());
    let mut rows = vec![head];
    for (i, p) in f.points.iter().enumerate() {
        let mut r = vec![
            format!("{i:02}{}", if p.dominated { "*" } else { " " }),
            format::table(p.a, 6),
            format::table(p.b, 6),
        ];
        r.extend(p.values.iter().map(|v| format::table(*v, 6)));
        rows.push(r);
    }
    let notes = vec![
        f.a_label.clone(),
        f.b_label.clone(),
        "* dominated (dropped); point-NNN.json holds each design".to_string(),
    ];
    (rows, notes)
}

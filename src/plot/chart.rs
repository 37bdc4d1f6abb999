//! The drawing primitives every figure shares: the SVG canvas, fonts,
//! titles, chart frames with their grid, polylines.

use super::*;

/// Renders a figure of `size` pixels into an SVG string.
pub(super) fn render(size: (u32, u32), f: impl FnOnce(&Area<'_>) -> Result<()>) -> Result<String> {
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
pub(super) struct Fonts {
    pub(super) label: f64,
    pub(super) desc: f64,
    pub(super) legend: f64,
}

impl Fonts {
    pub(super) const MAIN: Fonts = Fonts {
        label: 13.0,
        desc: 15.0,
        legend: 13.0,
    };
    pub(super) const PANEL: Fonts = Fonts {
        label: 12.0,
        desc: 13.0,
        legend: 12.0,
    };
}

/// A text style rendering at `px` pixels (plotters' SVG backend writes
/// `font-size = size / 1.24`).
pub(super) fn font(px: f64) -> TextStyle<'static> {
    TextStyle::from((FONT_FAMILY, px * 1.24).into_font()).color(&BLACK)
}

/// Estimated rendered width of `s` at `px` [px].
pub(super) fn text_width(s: &str, px: f64) -> i32 {
    (s.chars().count() as f64 * px * CHAR_W).ceil() as i32
}

/// Draws `title` centred at the top of `area` and returns the area below.
pub(super) fn draw_title<'a>(area: &Area<'a>, title: &str, px: f64) -> Result<Area<'a>> {
    let (w, _) = area.dim_in_pixel();
    let th = (px * 1.9).round() as i32;
    // A title wider than the figure is set smaller (bold is about 10 %
    // wider than the estimate), never below 11 px.
    let fits = f64::from(w.saturating_sub(24)) / (1.1 * f64::from(text_width(title, px).max(1)));
    let px = if fits < 1.0 {
        ((px * fits * 10.0).floor() / 10.0).max(11.0)
    } else {
        px
    };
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
pub(super) fn build_chart<'a, 'b>(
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
pub(super) fn draw_mesh(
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
pub(super) fn no_data(chart: &Chart<'_, '_>) -> Result<()> {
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

/// Draws a polyline (solid or dashed) in data coordinates.
pub(super) fn draw_polyline(
    chart: &mut Chart<'_, '_>,
    pts: &[(f64, f64)],
    st: &LineStyle,
) -> Result<()> {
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

/// Draws one segment of a series with its [`Look`] (`st` already carries
/// the look's width, from [`Look::style`]): the look's dash pattern, or
/// [`draw_polyline`]'s stroke, and a marker on every `look.marker_every`-th
/// point.
pub(super) fn draw_with_look(
    chart: &mut Chart<'_, '_>,
    pts: &[(f64, f64)],
    st: &LineStyle,
    look: &Look,
) -> Result<()> {
    match look.dash {
        Some((dash, gap)) if pts.len() > 1 => {
            let style = st.color.stroke_width(st.width);
            chart.draw_series(DashedLineSeries::new(pts.iter().copied(), dash, gap, style))?;
        }
        _ => draw_polyline(chart, pts, st)?,
    }
    if let (Some(m), n @ 1..) = (st.marker, look.marker_every) {
        let verts = m.vertices(4);
        chart.draw_series(
            pts.iter()
                .step_by(n)
                .map(|&p| EmptyElement::at(p) + Polygon::new(verts.clone(), st.color.filled())),
        )?;
    }
    Ok(())
}

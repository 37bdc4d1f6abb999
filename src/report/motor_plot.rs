//! The torque-speed plot of a catalogue motor (SPEC 10), drawn with
//! `plotters` in the house style of [`crate::plot`]: white
//! background, a title, labelled axes, a light grid, text as SVG `<text>` in
//! the generic `sans-serif` family.
//!
//! Drawn: the DC-motor line at the datasheet voltage `n = free_speed_rpm
//! (1 - T / stall_torque)`; the torque at the current limit
//! `min(stall_torque, k_t (current_limit - free_current))` (the peak
//! rating) and the continuous rating, as vertical lines; the region the
//! motor can hold, shaded (under the line, left of the current limit); and
//! the operating points: the continuous point (the required continuous
//! torque at the required speed) and the peak point (the required peak
//! torque at rest), with the acceleration path from rest up to the required
//! speed at the peak torque, dashed.

use anyhow::Result;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::catalogue::MotorLine;
use crate::plot::{
    AXIS_GREY, BLUE as LINE_BLUE, DEFAULT_SIZE as SIZE, FONT_FAMILY, GREEN as POINT_GREEN,
    GRID_BOLD, GRID_LIGHT, ORANGE as POINT_ORANGE, REF_RED as LIMIT_RED,
};
use crate::sizing::MotorSizing;

const RATING_GREY: RGBColor = RGBColor(127, 127, 127);
const REGION_FILL: RGBColor = RGBColor(222, 235, 247);

/// A text style rendering at `px` pixels (plotters' SVG backend writes
/// `font-size = size / 1.24`, as in [`crate::plot`]).
fn font(px: f64) -> TextStyle<'static> {
    TextStyle::from((FONT_FAMILY, px * 1.24).into_font()).color(&BLACK)
}

/// `x` to 4 significant digits, trailing zeros trimmed.
fn short(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return format!("{x}");
    }
    let mag = x.abs().log10().floor() as i32;
    let decimals = (3 - mag).clamp(0, 9) as usize;
    let s = format!("{x:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The torque-speed plot (SVG text) of motor `m` with line `line`, titled
/// `title` (e.g. `"drive motor: Kraken X60"`): x is the motor torque [N m],
/// y the motor speed [rpm]. The axes cover the line and every operating
/// point; non-finite requirements are left out.
///
/// # Errors
/// If drawing fails.
pub fn motor_plot(title: &str, line: &MotorLine, m: &MotorSizing) -> Result<String> {
    let t_lim = line.peak_torque();
    let t_rated = m.rating.map(|r| r.rated_torque);
    let pts = line.points(m.motor_torque, m.motor_peak_torque, m.motor_speed_rpm);
    let finite = |v: f64| v.is_finite().then_some(v);
    let t_c = finite(pts.continuous_torque);
    let n_c = finite(pts.continuous_speed_rpm);
    let t_pk = finite(pts.peak_torque);

    let x_hi = [Some(line.stall_torque), t_c, t_pk]
        .into_iter()
        .flatten()
        .fold(0.0_f64, f64::max)
        * 1.08;
    let y_hi = [Some(line.free_speed_rpm), n_c]
        .into_iter()
        .flatten()
        .fold(0.0_f64, f64::max)
        * 1.1;

    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, SIZE).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                title,
                TextStyle::from((FONT_FAMILY, 20.0 * 1.24, FontStyle::Bold).into_font()),
            )
            .margin(14)
            .x_label_area_size(52)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..x_hi, 0.0..y_hi)?;
        let xf = |v: &f64| short(*v);
        let yf = |v: &f64| format!("{v:.0}");
        chart
            .configure_mesh()
            .x_label_formatter(&xf)
            .y_label_formatter(&yf)
            .x_max_light_lines(2)
            .y_max_light_lines(2)
            .x_desc("motor torque T [N m]")
            .y_desc("motor speed n [rpm]")
            .label_style(font(13.0))
            .axis_desc_style(font(15.0))
            .bold_line_style(GRID_BOLD.stroke_width(1))
            .light_line_style(GRID_LIGHT.stroke_width(1))
            .axis_style(AXIS_GREY.stroke_width(1))
            .draw()?;

        // The region the motor holds: under the line, left of the current limit.
        let t_edge = t_lim.min(line.stall_torque);
        chart
            .draw_series(std::iter::once(Polygon::new(
                vec![
                    (0.0, 0.0),
                    (0.0, line.free_speed_rpm),
                    (t_edge, line.speed_at_torque(t_edge)),
                    (t_edge, 0.0),
                ],
                REGION_FILL.filled(),
            )))?
            .label("what the motor holds (under the line, within the current limit)")
            .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 18, y + 5)], REGION_FILL.filled()));

        chart
            .draw_series(LineSeries::new(
                [(0.0, line.free_speed_rpm), (line.stall_torque, 0.0)],
                LINE_BLUE.stroke_width(3),
            ))?
            .label(format!(
                "torque-speed line at {} V: {} rpm free, {} N m stall",
                short(line.voltage),
                short(line.free_speed_rpm),
                short(line.stall_torque)
            ))
            .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], LINE_BLUE.stroke_width(3)));

        chart
            .draw_series(DashedLineSeries::new(
                [(t_lim, 0.0), (t_lim, y_hi)],
                8,
                5,
                LIMIT_RED.stroke_width(2),
            ))?
            .label(format!(
                "current limit {} A: {} N m",
                short(line.current_limit),
                short(t_lim)
            ))
            .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], LIMIT_RED.stroke_width(2)));

        if let Some(tr) = t_rated.filter(|t| t.is_finite()) {
            let what = match line.continuous_current {
                Some(i) => format!("{} A", short(i)),
                None => "datasheet".to_string(),
            };
            chart
                .draw_series(DashedLineSeries::new(
                    [(tr, 0.0), (tr, y_hi)],
                    4,
                    4,
                    RATING_GREY.stroke_width(2),
                ))?
                .label(format!("continuous rating ({what}): {} N m", short(tr)))
                .legend(|(x, y)| {
                    PathElement::new([(x, y), (x + 18, y)], RATING_GREY.stroke_width(2))
                });
        }

        if let (Some(tp), Some(n)) = (t_pk, n_c) {
            chart.draw_series(DashedLineSeries::new(
                [(tp, 0.0), (tp, n)],
                6,
                4,
                POINT_GREEN.stroke_width(1),
            ))?;
        }
        if let Some(tp) = t_pk {
            chart
                .draw_series(std::iter::once(TriangleMarker::new(
                    (tp, 0.0),
                    9,
                    POINT_GREEN.filled(),
                )))?
                .label(format!(
                    "peak, at rest: {} N m, {} A (dashed: accelerating to speed)",
                    short(tp),
                    short(pts.peak_current)
                ))
                .legend(|(x, y)| TriangleMarker::new((x + 9, y), 6, POINT_GREEN.filled()));
        }
        if let (Some(tc), Some(n)) = (t_c, n_c) {
            chart
                .draw_series(std::iter::once(Circle::new(
                    (tc, n),
                    7,
                    POINT_ORANGE.filled(),
                )))?
                .label(format!(
                    "continuous: {} N m at {} rpm, {} A",
                    short(tc),
                    short(n),
                    short(pts.continuous_current)
                ))
                .legend(|(x, y)| Circle::new((x + 9, y), 5, POINT_ORANGE.filled()));
        }

        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font(font(12.0))
            .background_style(WHITE.mix(0.9))
            .border_style(AXIS_GREY.stroke_width(1))
            .margin(10)
            .draw()?;

        if !line.rotor_inertia_given {
            let (_, h) = root.dim_in_pixel();
            root.draw(&Text::new(
                "rotor inertia not in the datasheet: taken as 0",
                (14, h as i32 - 8),
                font(12.0)
                    .color(&RATING_GREY)
                    .pos(Pos::new(HPos::Left, VPos::Bottom)),
            ))?;
        }
        root.present()?;
    }
    Ok(buf)
}

//! `capability.svg` (SPEC 8, 11.3): at one steering sample, the planar
//! accelerations `(x_ddot, y_ddot)` that the motors reach with
//! `theta_ddot = 0` (the section of the acceleration zonotope, from
//! [`crate::capability::section_polygon`]), the `linear_min` circle (every
//! direction reachable up to it), when the centre-of-mass height is known
//! the tip-safe polygon `{a : c - (z_c / g) a in hull}` (the accelerations
//! that keep the zero-moment point inside the contact polygon), and the
//! friction disc `mu g`. Axes in m/s^2 with equal aspect; the legend sits in
//! a strip under the plot, so it never covers data, and its numbers are the
//! evaluation's (worst over the samples).
//!
//! House style of [`crate::plot`]: white background, bold title, light
//! grid, red for the reference circle, text as SVG `<text>` in `sans-serif`.

use anyhow::{Result, ensure};
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::plot::{
    AXIS_GREY, BLUE as ZONE_EDGE, FONT_FAMILY, GREEN as FRICTION_GREEN, ORANGE as TIP_ORANGE,
    REF_RED,
};

const ZONE_FILL: RGBColor = RGBColor(198, 219, 239);
const GRID: RGBColor = RGBColor(225, 225, 225);

/// What [`capability_svg`] draws.
#[derive(Clone, Debug, PartialEq)]
pub struct CapabilityFigure<'a> {
    /// The design's name, first part of the title.
    pub name: &'a str,
    /// The steering sample's angle `a_k` [rad], named in the title.
    pub sample_angle: f64,
    /// The steering pattern's name (`heading` or `common`), for the title.
    pub steering: &'a str,
    /// Vertices of the reachable set at `theta_ddot = 0` [m/s^2], counter-clockwise.
    pub polygon: &'a [[f64; 2]],
    /// `linear_min` at this sample [m/s^2].
    pub linear_min: f64,
    /// The tip-over limit `a_tip` at this sample [m/s^2], when known.
    pub tip_over: Option<f64>,
    /// The tip-safe polygon at this sample [m/s^2], when the centre-of-mass
    /// height is known: `(g / z_c) (c - p)` for each vertex `p` of the
    /// contact hull (SPEC 11.3).
    pub tip_polygon: Option<&'a [[f64; 2]]>,
    /// `acceleration.tip_over` [m/s^2] and its sample angle [rad]: the worst
    /// over the samples, as `evaluate` reports it.
    pub tip_over_worst: Option<(f64, f64)>,
    /// The friction disc's radius `mu g` [m/s^2], when known.
    pub friction: Option<f64>,
    /// `acceleration.safe` [m/s^2], the controller's limit, when known.
    pub safe: Option<f64>,
    /// The load case drawn (SPEC 11.4), named in the title.
    pub case: Option<&'a str>,
}

fn font(px: f64) -> TextStyle<'static> {
    TextStyle::from((FONT_FAMILY, px * 1.24).into_font()).color(&BLACK)
}

fn circle(r: f64) -> Vec<(f64, f64)> {
    (0..=180)
        .map(|i| {
            let (s, c) = (std::f64::consts::TAU * i as f64 / 180.0).sin_cos();
            (r * c, r * s)
        })
        .collect()
}

/// Renders `capability.svg` (see the module doc) as an SVG document.
///
/// # Errors
/// If the polygon has fewer than three vertices or a non-finite one,
/// `linear_min` is negative or not finite, or drawing fails.
pub fn capability_svg(fig: &CapabilityFigure<'_>) -> Result<String> {
    ensure!(
        fig.polygon.len() >= 3,
        "capability plot: the reachable set has {} vertices (the motors do not span the accelerations)",
        fig.polygon.len()
    );
    ensure!(
        fig.polygon.iter().flatten().all(|v| v.is_finite()),
        "capability plot: non-finite vertex"
    );
    ensure!(
        fig.linear_min.is_finite() && fig.linear_min >= 0.0,
        "capability plot: linear_min must be finite and >= 0, got {}",
        fig.linear_min
    );
    let reach = fig
        .polygon
        .iter()
        .map(|v| v[0].hypot(v[1]))
        .fold(fig.linear_min, f64::max);
    let tip = fig.tip_over.filter(|t| t.is_finite() && *t > 0.0);
    let tip_poly = fig
        .tip_polygon
        .filter(|p| p.len() >= 3 && p.iter().flatten().all(|v| v.is_finite()) && tip.is_some());
    let friction = fig.friction.filter(|f| f.is_finite() && *f > 0.0);
    let tip_reach = tip_poly.map_or(tip.unwrap_or(0.0), |p| {
        p.iter().map(|v| v[0].hypot(v[1])).fold(0.0, f64::max)
    });
    let lim = reach.max(tip_reach).max(friction.unwrap_or(0.0)).max(1e-9) * 1.12;

    let (w, h) = (760u32, 950u32);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE)?;
        let case = fig.case.map(|c| format!(" ({c})")).unwrap_or_default();
        // Two lines: the design (and load case) in bold, then what is drawn,
        // so that long names and case names fit the 760 px width.
        let what = format!(
            "accelerations at θ̈ = 0, {} sample a = {:.1}°",
            fig.steering,
            fig.sample_angle.to_degrees()
        );
        let (top, rest) = root.split_vertically(60);
        top.draw(&Text::new(
            format!("{}{case}", fig.name),
            ((w / 2) as i32, 20),
            TextStyle::from((FONT_FAMILY, 16.0 * 1.24, FontStyle::Bold).into_font())
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Center)),
        ))?;
        top.draw(&Text::new(
            what,
            ((w / 2) as i32, 45),
            TextStyle::from((FONT_FAMILY, 15.0).into_font())
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Center)),
        ))?;
        // A square plotting area: 720 wide less the y labels, as tall.
        let (chart_area, legend_area) = rest.split_vertically(720);
        let chart_on = |xl: f64, yl: f64| {
            ChartBuilder::on(&chart_area)
                .margin_left(10)
                .margin_right(30)
                .margin_top(10)
                .margin_bottom(10)
                .x_label_area_size(50)
                .y_label_area_size(70)
                .build_cartesian_2d(-xl..xl, -yl..yl)
        };
        let probe = chart_on(lim, lim)?;
        // Equal aspect: widen whichever range has more pixels per unit.
        let (pw, ph) = probe.plotting_area().dim_in_pixel();
        drop(probe);
        let (xl, yl) = if pw >= ph {
            (lim * pw as f64 / ph as f64, lim)
        } else {
            (lim, lim * ph as f64 / pw as f64)
        };
        let mut chart = chart_on(xl, yl)?;
        chart
            .configure_mesh()
            .light_line_style(GRID.mix(0.5))
            .bold_line_style(GRID)
            .axis_style(AXIS_GREY)
            .x_desc("ẍ [m/s²]")
            .y_desc("ÿ [m/s²]")
            .label_style(font(13.0))
            .axis_desc_style(font(15.0))
            .x_labels(9)
            .y_labels(9)
            .draw()?;
        // Axes through the origin.
        chart.draw_series([
            PathElement::new(vec![(-xl, 0.0), (xl, 0.0)], AXIS_GREY.mix(0.6)),
            PathElement::new(vec![(0.0, -yl), (0.0, yl)], AXIS_GREY.mix(0.6)),
        ])?;
        let pts: Vec<(f64, f64)> = fig.polygon.iter().map(|v| (v[0], v[1])).collect();
        chart.draw_series([Polygon::new(pts.clone(), ZONE_FILL.filled())])?;
        let mut closed = pts;
        closed.push(closed[0]);
        chart.draw_series([PathElement::new(closed, ZONE_EDGE.stroke_width(2))])?;
        chart.draw_series([PathElement::new(
            circle(fig.linear_min),
            REF_RED.stroke_width(2),
        )])?;
        if let Some(sf) = fig.safe.filter(|v| v.is_finite() && *v > 0.0) {
            chart.draw_series([PathElement::new(circle(sf), BLACK.stroke_width(1))])?;
        }
        if let Some(f) = friction {
            chart.draw_series([DashedPathElement::new(
                circle(f),
                3,
                4,
                FRICTION_GREEN.stroke_width(2),
            )])?;
        }
        match (tip_poly, tip) {
            (Some(poly), _) => {
                let mut closed: Vec<(f64, f64)> = poly.iter().map(|v| (v[0], v[1])).collect();
                closed.push(closed[0]);
                chart.draw_series([DashedPathElement::new(
                    closed,
                    8,
                    6,
                    TIP_ORANGE.stroke_width(2),
                )])?;
            }
            (None, Some(t)) => {
                chart.draw_series([DashedPathElement::new(
                    circle(t),
                    8,
                    6,
                    TIP_ORANGE.stroke_width(2),
                )])?;
            }
            (None, None) => {}
        }

        // Legend strip under the plot.
        let mut entries: Vec<(String, RGBColor, bool, bool)> = vec![
            (
                "reachable with θ̈ = 0 (motor peak torques)".to_string(),
                ZONE_EDGE,
                true,
                false,
            ),
            (
                format!("linear_min = {:.3} m/s² (every direction)", fig.linear_min),
                REF_RED,
                false,
                false,
            ),
        ];
        // The evaluation's tip_over (worst over the samples) beside this
        // sample's, when they differ as printed.
        let tip_label = |t: f64| match fig.tip_over_worst {
            Some((w, a)) if format!("{w:.3}") != format!("{t:.3}") => format!(
                "{t:.3} m/s² here; tip_over = {w:.3} at a = {:.1}°",
                a.to_degrees()
            ),
            _ => format!("tip_over = {t:.3} m/s²"),
        };
        match (fig.tip_over, tip) {
            (_, Some(t)) => entries.push((
                if tip_poly.is_some() {
                    format!("keeps the base upright ({})", tip_label(t))
                } else {
                    tip_label(t)
                },
                TIP_ORANGE,
                false,
                true,
            )),
            (Some(t), None) => entries.push((
                format!("tips over at rest (tip_over = {t:.3} m/s²)"),
                TIP_ORANGE,
                false,
                true,
            )),
            (None, None) => {}
        }
        if let Some(f) = friction {
            entries.push((
                format!("friction μg = {f:.3} m/s² (beyond it the wheels slip)"),
                FRICTION_GREEN,
                false,
                true,
            ));
        }
        if let Some(sf) = fig.safe.filter(|v| v.is_finite()) {
            entries.push((
                format!("safe = {sf:.3} m/s² (the controller's limit)"),
                BLACK,
                false,
                false,
            ));
        }
        for (i, (label, colour, filled, dashed)) in entries.into_iter().enumerate() {
            let y = 22 + 26 * i as i32;
            let x0 = 90;
            if filled {
                legend_area.draw(&Rectangle::new(
                    [(x0, y - 8), (x0 + 34, y + 8)],
                    ZONE_FILL.filled(),
                ))?;
                legend_area.draw(&Rectangle::new(
                    [(x0, y - 8), (x0 + 34, y + 8)],
                    colour.stroke_width(2),
                ))?;
            } else if dashed {
                legend_area.draw(&DashedPathElement::new(
                    vec![(x0, y), (x0 + 34, y)],
                    8,
                    5,
                    colour.stroke_width(2),
                ))?;
            } else {
                legend_area.draw(&PathElement::new(
                    vec![(x0, y), (x0 + 34, y)],
                    colour.stroke_width(2),
                ))?;
            }
            legend_area.draw(&Text::new(
                label,
                (x0 + 46, y),
                font(14.0).pos(Pos::new(HPos::Left, VPos::Center)),
            ))?;
        }
        root.present()?;
    }
    Ok(buf)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_and_rejects_degenerate_input() {
        let poly = [[2.0, 0.0], [0.0, 1.5], [-2.0, 0.0], [0.0, -1.5]];
        let fig = CapabilityFigure {
            name: "test",
            sample_angle: 0.5,
            steering: "heading",
            polygon: &poly,
            linear_min: 1.2,
            tip_over: Some(1.8),
            tip_polygon: None,
            tip_over_worst: Some((1.8, 0.5)),
            friction: None,
            safe: None,
            case: None,
        };
        let svg = capability_svg(&fig).expect("renders");
        assert!(svg.starts_with("<svg"));
        assert!(svg.contains("28.6°"), "title names the sample angle");
        assert!(svg.contains("linear_min = 1.200"));
        assert!(svg.contains("tip_over = 1.800"));
        let bad = CapabilityFigure {
            polygon: &poly[..2],
            ..fig.clone()
        };
        assert!(capability_svg(&bad).is_err());
        let nan = CapabilityFigure {
            linear_min: f64::NAN,
            ..fig
        };
        assert!(capability_svg(&nan).is_err());
    }
}

//! Condition number polar plots (CNPP, thesis Figs. 3.9, 3.10, 4.15-4.21).

use super::*;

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
/// When every κ lies in a narrow band far from 0 (the smallest of κ and 1
/// above half the largest, no clip), the radial axis is offset: the centre
/// is `κ = κ0` (a multiple of the ring step at least one step below
/// `min(1, κ)`), so that κ 1.004 and 1.016 are told apart, and the legend
/// says where the centre is.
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
    cnpp_with_looks(title, series, clip, angle_label, &[])
}

/// [`cnpp`] with a [`Look`] per series (by index; missing ones drawn as
/// usual), for curves that coincide (thesis Fig. 4.15: six wheels and
/// three).
///
/// # Errors
/// As [`cnpp`].
pub fn cnpp_with_looks(
    title: &str,
    series: &[Series],
    clip: Option<f64>,
    angle_label: &str,
    looks: &[Look],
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
    let mut r_min: f64 = 1.0;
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
                    r_min = r_min.min(k);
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
    // The radial offset (centre value) r0 and the plotted radius k - r0.
    let r0 = if clip.is_none() && r_min > 0.5 * r_max && r_max > r_min {
        let step = Axis::linear(r_min, r_max, 4).step;
        ((r_min / step + 1e-9).floor() - 1.0).max(0.0) * step
    } else {
        0.0
    };
    if r0 > 0.0 {
        for segs in &mut curves {
            for seg in segs.iter_mut() {
                for p in seg.iter_mut() {
                    let k = p.0.hypot(p.1);
                    let f = (k - r0) / k;
                    *p = (p.0 * f, p.1 * f);
                }
            }
        }
    }
    let rings = if r0 > 0.0 {
        Axis::linear(r0, r_max, 4)
    } else {
        Axis::linear(0.0, r_max, 5)
    };
    let step = rings.step;
    let r_outer = ((r_max - r0) / step - 1e-9).ceil() * step;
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
                rings.fmt(r0 + ring),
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
        chart.draw_series(LineSeries::new(circle(1.0 - r0), REF_RED.stroke_width(2)))?;
        for (i, segs) in curves.iter().enumerate() {
            let look = look_of(looks, i);
            let style = look.style(series_style(i), i);
            for seg in segs {
                draw_with_look(&mut chart, seg, &style, &look)?;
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
                &format!("singular region (clipped at {})", format::short(c)),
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
        if r0 > 0.0 {
            entries.push(LegendEntry::note(&format!(
                "centre at κ = {} (offset axis)",
                rings.fmt(r0)
            )));
        }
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

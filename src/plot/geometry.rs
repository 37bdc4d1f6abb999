//! Figures in equal aspect ratio: ellipses and the top view of the base.

use super::*;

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

/// Top view of the base: the base circle of radius `h`, the steering axes
/// at [`crate::model::steering_axis_position`], the frame {B} axes, and for
/// each set `(label, phis)` of steering angles (e.g. "initial", "final")
/// every wheel as a thick segment along its rolling direction centred at
/// its contact point ([`crate::model::contact_point`]), joined to its steering axis by the
/// caster link of length `b`. Wheels are numbered 1..N. Equal aspect ratio;
/// lengths in metres. The drawn wheel length (0.3 h) is schematic.
///
/// Also drawn (SPEC 4): the support polygon (convex hull of the steering
/// axes, dashed green), the contact points (filled dots), and the
/// stability margin as the dashed circle of radius `d - b` about the
/// centre (`d` the distance to the nearest polygon edge; the contact point
/// swings by `b`), with its value in the legend; and the angle conventions:
/// `β` from `-x_B` clockwise (a `β = 0` ray), `φ = 0` pointing at the centre.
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
            &format!("base, radius h = {} m", format::short(h)),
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
    let axes: Vec<[f64; 2]> = betas
        .iter()
        .filter(|b| b.is_finite())
        .map(|&beta| crate::model::steering_axis_position(h, beta))
        .collect();
    let hull = crate::stability::convex_hull(&axes);
    let d_edge = crate::stability::signed_distance(&hull, [0.0, 0.0]);
    let r_margin = d_edge - b;
    if hull.len() >= 3 {
        entries.push(LegendEntry::line(
            "support polygon (steering axes)",
            LineStyle {
                color: SUPPORT_GREEN,
                width: 2,
                dashed: true,
                marker: None,
            },
        ));
    }
    if !phi_sets.is_empty() {
        entries.push(LegendEntry::line(
            "contact points",
            LineStyle {
                color: BLACK,
                width: 0,
                dashed: false,
                marker: Some(Marker::Circle),
            },
        ));
    }
    if r_margin.is_finite() {
        entries.push(LegendEntry::line(
            &format!(
                "margin d − b = {} m ({} h)",
                format::short(r_margin),
                format::short(r_margin / h)
            ),
            LineStyle {
                color: REF_RED,
                width: 1,
                dashed: true,
                marker: None,
            },
        ));
    }
    entries.push(LegendEntry::note(""));
    entries.push(LegendEntry::note(&format!(
        "caster offset b = {} m",
        format::short(b)
    )));
    entries.push(LegendEntry::note("β_i: from −x_B, clockwise"));
    entries.push(LegendEntry::note("φ = 0: wheel points at centre"));
    entries.push(LegendEntry::note("φ > 0: link turned clockwise"));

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
        // Support polygon and the margin circle.
        draw_support(&mut chart, &hull)?;
        if r_margin.is_finite() && r_margin > 0.0 {
            let ring: Vec<(f64, f64)> = (0..=180)
                .map(|i| {
                    let t = f64::from(i * 2).to_radians();
                    (r_margin * t.cos(), r_margin * t.sin())
                })
                .collect();
            chart.draw_series(DashedLineSeries::new(ring, 4, 4, REF_RED.stroke_width(1)))?;
        }
        // The beta = 0 ray (towards -x_B).
        chart.draw_series(DashedLineSeries::new(
            vec![(0.0, 0.0), (-h, 0.0)],
            3,
            3,
            AXIS_GREY.stroke_width(1),
        ))?;
        chart.plotting_area().draw(&Text::new(
            "β = 0",
            (-0.55 * h, 0.02 * h),
            font(12.0)
                .color(&AXIS_GREY)
                .pos(Pos::new(HPos::Center, VPos::Bottom)),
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
                let c = crate::model::contact_point(h, b, beta, phi);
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
                chart.draw_series(std::iter::once(Circle::new(
                    (c[0], c[1]),
                    3,
                    color.filled(),
                )))?;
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

/// Equal-aspect chart covering `bbox` (padded), with a legend column on
/// the right when there are entries. Draws the mesh and the legend.
pub(super) fn equal_aspect_chart<'a, 'b>(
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

/// An arrow from `a` to `b` in data coordinates, with a pixel-sized head.
pub(super) fn draw_arrow(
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

/// What [`footprint_picture`] draws (`base.svg`, SPEC 11.1).
#[derive(Clone, Debug, PartialEq)]
pub struct FootprintFigure<'a> {
    pub title: &'a str,
    /// The modules' parameters (`b`, `r`, `t` and `h` are drawn true to scale).
    pub caster: &'a crate::model::CasterParams,
    /// Placement angles `beta_i` [rad].
    pub betas: &'a [f64],
    /// Steering angles `phi_i` at the drawn sample [rad] (the worst one).
    pub phis: &'a [f64],
    /// What the sample is, for the legend (`"worst sample a = 12.0°"`).
    pub sample: &'a str,
    /// The swept radius `s` [m] ([`crate::footprint::swept_radius`]).
    pub swept_radius: f64,
    /// `geometry.clearance` [m].
    pub clearance: f64,
    /// The outline's vertices in {B}, when there is one.
    pub outline: Option<&'a [[f64; 2]]>,
    /// The centre of mass in {B} [m] (the base centre in the thesis model).
    pub com: [f64; 2],
}

/// `base.svg` (SPEC 11.1): the top view of the base as built, true to
/// scale: the outline (filled grey), each steering axis (numbered ring)
/// with its swept circle of radius `s` (solid; red when it, with the
/// clearance, does not fit the outline or meets another), the clearance
/// ring `s + c` (dotted, when `c > 0`), the wheels at the drawn sample as
/// their `2 r` by `t` plan rectangles about their contact points, the
/// support polygon of the contact points at that sample (dashed green) and
/// the centre of mass (cross).
///
/// # Errors
/// If a length is not finite or `h`, `s` not > 0, `phis` and `betas`
/// differ in length, or drawing fails.
pub fn footprint_picture(fig: &FootprintFigure<'_>) -> Result<String> {
    let p = fig.caster;
    let s = fig.swept_radius;
    ensure!(
        p.h.is_finite() && p.h > 0.0 && s.is_finite() && s > 0.0,
        "base.svg: h and the swept radius must be finite and > 0 (got {}, {s})",
        p.h
    );
    ensure!(
        fig.clearance.is_finite() && fig.com.iter().all(|v| v.is_finite()),
        "base.svg: clearance and centre of mass must be finite"
    );
    ensure!(
        fig.phis.len() == fig.betas.len(),
        "base.svg: {} steering angles for {} wheels",
        fig.phis.len(),
        fig.betas.len()
    );
    let outline = fig.outline.filter(|v| v.len() >= 3);
    let axes: Vec<[f64; 2]> = fig
        .betas
        .iter()
        .map(|&beta| crate::model::steering_axis_position(p.h, beta))
        .collect();
    let contacts: Vec<[f64; 2]> = fig
        .betas
        .iter()
        .zip(fig.phis)
        .map(|(&beta, &phi)| crate::model::contact_point(p.h, p.b, beta, phi))
        .collect();
    let support = crate::stability::convex_hull(&contacts);
    // Which circles do not fit: outside the outline or meeting another.
    let poly = outline.and_then(|v| crate::footprint::Polygon::new(v.to_vec()).ok());
    let sc = s + fig.clearance.max(0.0);
    let bad: Vec<bool> = axes
        .iter()
        .enumerate()
        .map(|(i, a)| {
            let outside = poly.as_ref().is_some_and(|pl| pl.signed_distance(*a) < sc);
            let meets = poly.is_some()
                && axes.iter().enumerate().any(|(j, q)| {
                    j != i && (a[0] - q[0]).hypot(a[1] - q[1]) < 2.0 * s + fig.clearance
                });
            outside || meets
        })
        .collect();

    let mut bbox = BBox::new();
    for a in &axes {
        // Room for the circle and its number outside it.
        let out = a[0].hypot(a[1]) + 1.3 * sc;
        let dir = a[1].atan2(a[0]);
        bbox.add((out * dir.cos(), out * dir.sin()));
        bbox.add((a[0] - sc, a[1] - sc));
        bbox.add((a[0] + sc, a[1] + sc));
    }
    for v in outline.into_iter().flatten() {
        bbox.add((v[0], v[1]));
    }
    bbox.add((fig.com[0], fig.com[1]));
    bbox.add((0.0, 0.0));

    const OUTLINE_FILL: RGBColor = RGBColor(236, 236, 236);
    const OUTLINE_EDGE: RGBColor = RGBColor(70, 70, 70);
    const SWEPT_BLUE: RGBColor = RGBColor(31, 119, 180);
    const WHEEL_BROWN: RGBColor = RGBColor(140, 86, 75);
    let plain = |color: RGBColor, width: u32, dashed: bool| LineStyle {
        color,
        width,
        dashed,
        marker: None,
    };
    let point = |color: RGBColor, marker: Marker| LineStyle {
        color,
        width: 0,
        dashed: false,
        marker: Some(marker),
    };
    let mut entries = Vec::new();
    if outline.is_some() {
        entries.push(LegendEntry::patch(
            "outline (geometry.outline)",
            OUTLINE_FILL,
            false,
        ));
    }
    entries.push(LegendEntry::line(
        &format!("swept circle, s = {} m", format::short(s)),
        plain(SWEPT_BLUE, 2, false),
    ));
    if bad.iter().any(|&b| b) {
        entries.push(LegendEntry::line(
            "swept circle that does not fit",
            plain(REF_RED, 2, false),
        ));
    }
    if fig.clearance > 0.0 {
        entries.push(LegendEntry::line(
            &format!("clearance c = {} m", format::short(fig.clearance)),
            plain(SWEPT_BLUE, 1, true),
        ));
    }
    entries.push(LegendEntry::line(
        "steering axis",
        point(BLACK, Marker::Ring),
    ));
    entries.push(LegendEntry::line(
        &format!("wheels, {}", fig.sample),
        plain(WHEEL_BROWN, 2, false),
    ));
    if support.len() >= 3 {
        entries.push(LegendEntry::line(
            "support polygon (contact points)",
            plain(SUPPORT_GREEN, 2, true),
        ));
    }
    entries.push(LegendEntry::line(
        "centre of mass",
        point(REF_RED, Marker::Diamond),
    ));
    entries.push(LegendEntry::note(""));
    entries.push(LegendEntry::note(&format!(
        "b = {} m, r = {} m, t = {} m, h = {} m",
        format::short(p.b),
        format::short(p.r),
        format::short(p.t),
        format::short(p.h)
    )));

    let ring = |c: [f64; 2], r: f64| -> Vec<(f64, f64)> {
        (0..=180)
            .map(|i| {
                let t = f64::from(i * 2).to_radians();
                (c[0] + r * t.cos(), c[1] + r * t.sin())
            })
            .collect()
    };
    render((900, 640), |root| {
        let body = draw_title(root, fig.title, 20.0)?;
        let mut chart = equal_aspect_chart(root, &body, bbox, "x_B [m]", "y_B [m]", &entries)?;
        if let Some(v) = outline {
            let pts: Vec<(f64, f64)> = v.iter().map(|q| (q[0], q[1])).collect();
            chart.draw_series(std::iter::once(Polygon::new(
                pts.clone(),
                OUTLINE_FILL.filled(),
            )))?;
            let mut closed = pts;
            closed.push(closed[0]);
            chart.draw_series(LineSeries::new(closed, OUTLINE_EDGE.stroke_width(2)))?;
        }
        draw_support(&mut chart, &support)?;
        for (i, (&beta, &phi)) in fig.betas.iter().zip(fig.phis).enumerate() {
            let a = axes[i];
            let colour = if bad[i] { REF_RED } else { SWEPT_BLUE };
            chart.draw_series(LineSeries::new(ring(a, s), colour.stroke_width(2)))?;
            if fig.clearance > 0.0 {
                chart.draw_series(DashedLineSeries::new(
                    ring(a, sc),
                    3,
                    3,
                    colour.stroke_width(1),
                ))?;
            }
            // The wheel's plan rectangle about its contact point, and the link.
            let c = contacts[i];
            let (sn, cs) = (beta + phi).sin_cos();
            let u = (cs, -sn);
            let n = (-u.1, u.0);
            let corner = |al: f64, ac: f64| {
                (
                    c[0] + al * p.r * u.0 + ac * 0.5 * p.t * n.0,
                    c[1] + al * p.r * u.1 + ac * 0.5 * p.t * n.1,
                )
            };
            let rect = vec![
                corner(-1.0, -1.0),
                corner(1.0, -1.0),
                corner(1.0, 1.0),
                corner(-1.0, 1.0),
                corner(-1.0, -1.0),
            ];
            chart.draw_series(std::iter::once(Polygon::new(
                rect.clone(),
                WHEEL_BROWN.mix(0.35).filled(),
            )))?;
            chart.draw_series(LineSeries::new(rect, WHEEL_BROWN.stroke_width(2)))?;
            chart.draw_series(LineSeries::new(
                vec![(a[0], a[1]), (c[0], c[1])],
                BLACK.stroke_width(1),
            ))?;
            chart.draw_series(std::iter::once(Circle::new(
                (a[0], a[1]),
                4,
                BLACK.stroke_width(2),
            )))?;
            let r_lab = a[0].hypot(a[1]) + 1.3 * sc;
            let dir = if a[0].hypot(a[1]) > 0.0 {
                (a[0] / a[0].hypot(a[1]), a[1] / a[0].hypot(a[1]))
            } else {
                (0.0, 0.0)
            };
            chart.plotting_area().draw(&Text::new(
                format!("{}", i + 1),
                (r_lab * dir.0, r_lab * dir.1),
                font(14.0).pos(Pos::new(HPos::Center, VPos::Center)),
            ))?;
        }
        // The centre of mass.
        let m = (fig.com[0], fig.com[1]);
        chart.plotting_area().draw(
            &(EmptyElement::at(m) + Polygon::new(Marker::Diamond.vertices(5), REF_RED.filled())),
        )?;
        chart.draw_series(std::iter::once(Circle::new(
            (0.0, 0.0),
            2,
            AXIS_GREY.filled(),
        )))?;
        Ok(())
    })
}

/// The support polygon's colour (green, dashed).
const SUPPORT_GREEN: RGBColor = RGBColor(44, 160, 44);

/// A support polygon `hull` (3 or more vertices) as a closed dashed green line.
fn draw_support(chart: &mut Chart<'_, '_>, hull: &[[f64; 2]]) -> Result<()> {
    if hull.len() >= 3 {
        let mut poly: Vec<(f64, f64)> = hull.iter().map(|p| (p[0], p[1])).collect();
        poly.push(poly[0]);
        chart.draw_series(DashedLineSeries::new(
            poly,
            8,
            5,
            SUPPORT_GREEN.stroke_width(2),
        ))?;
    }
    Ok(())
}

//! Chapter 4, inertia ellipses and CNPPs of the augmented base:
//! Figs. 4.12-4.19.

use super::*;

pub(super) fn figs4_12_14(out: &Path) -> Result<Vec<Entry>> {
    let p = CasterParams::thesis();
    let ell_header = ellipse_columns("kappa");
    let mut entries = Vec::new();

    // Fig. 4.12: one wheel at several steering angles.
    {
        let mut files = Files::new(out);
        let degs = [0.0, 30.0, 60.0, 90.0, 120.0, 150.0];
        let mut items = Vec::new();
        let mut rows = Vec::new();
        for &d in &degs {
            let lv = opspace::lambda_v(&p, 0.0, f64::to_radians(d));
            let e = opspace::inertia_ellipse(&lv);
            let k = Sym2::from_matrix(&lv).kappa();
            rows.push(ellipse_row(&format!("phi {d} deg"), [0.0, 0.0], &e, &[k]));
            items.push((format!("φ = {d}°"), [0.0, 0.0], e, lv));
        }
        files.ellipses(
            "fig4_12",
            [
                "Fig. 4.12: inertia ellipses xᵀΛ_v x = 1 of one wheel",
                "x [kg^-1/2]",
                "y [kg^-1/2]",
            ],
            &items
                .iter()
                .map(|(l, c, e, _)| (l.clone(), *c, *e))
                .collect::<Vec<_>>(),
            &ell_header,
            &rows,
        )?;
        let asp: Vec<f64> = items.iter().map(|i| i.2.aspect()).collect();
        let (lo, hi) = range_of(asp.iter().copied());
        let l0 = items[0].3;
        let turn = max_of(items.iter().map(|i| 90.0 - major_deg(&i.2).abs()));
        let (major_lo, major_hi) = range_of(items.iter().map(|i| i.2.lengths[0]));
        entries.push(claims::FIG4_12.entry(
            files.take(),
            format!(
                "Λ_v at φ = 0 (frame {{B}} of a wheel at β = 0) = [[{xx}, {xy}], [{xy}, {yy}]] kg: \
                 Λ_xx {cmp} Λ_yy. Ellipse aspect (= √κ) from {lo} (φ = {dlo}°, κ {k0}) to {hi} \
                 (φ = {dhi}°, κ {k90}); the major axis (least inertia) stays along y, within \
                 {turn} at every angle.",
                turn = degrees(turn.to_radians()),
                xx = significant(l0[(0, 0)], 4),
                xy = significant(l0[(0, 1)].abs().max(0.0), 2),
                yy = significant(l0[(1, 1)], 4),
                cmp = if l0[(0, 0)] > l0[(1, 1)] { ">" } else { "<" },
                lo = significant(lo, 4),
                hi = significant(hi, 4),
                dlo = degs[asp.iter().position(|&v| v == lo).unwrap_or(0)],
                dhi = degs[asp.iter().position(|&v| v == hi).unwrap_or(0)],
                k0 = significant(lo * lo, 4),
                k90 = significant(hi * hi, 4),
            ),
            Verdict::Differ,
        )
        .with_why(format!(
                "Nearly, not exactly: the semi-axis along y is the same at every φ to \
                 {maj} %, but the one along x shrinks by {min} % from 0° to 90° (κ(Λ_v) 1.82 → \
                 2.34, Fig. 4.3), and the axes turn by up to {turn}. At φ = 0 the x inertia is \
                 indeed the larger, but a larger inertia means a smaller acceleration in that \
                 direction (the minor axis of xᵀΛx = 1), the opposite of the thesis's \
                 conclusion — as its own next paragraph says (\"larger inertia [...] hence \
                 harder to move\").",
                maj = significant(100.0 * (major_hi / major_lo - 1.0), 2),
                min = significant(
                    100.0 * (1.0 - items[3].2.lengths[1] / items[0].2.lengths[1]),
                    2
                ),
                turn = degrees(turn.to_radians()),
            ))
        .with_numbers(vec![
                ("aspect_phi0".into(), asp[0]),
                ("aspect_phi90".into(), asp[3]),
                ("lambda_xx_phi0".into(), l0[(0, 0)]),
                ("lambda_yy_phi0".into(), l0[(1, 1)]),
            ]));
    }

    // Fig. 4.13: four-wheel augmented ellipse in translation.
    {
        let mut files = Files::new(out);
        let betas = model::polar_angles(4);
        let mut items = Vec::new();
        let mut rows = Vec::new();
        let mut kap = Vec::new();
        let single = opspace::lambda_v(&p, 0.0, 0.0);
        let es = opspace::inertia_ellipse(&single);
        rows.push(ellipse_row(
            "single wheel phi 0",
            [0.0, 0.0],
            &es,
            &[Sym2::from_matrix(&single).kappa()],
        ));
        for d in [0.0, 22.5, 45.0] {
            let lv = opspace::lambda_v_aug(&p, &betas, &heading(&betas, f64::to_radians(d)));
            let e = opspace::inertia_ellipse(&lv);
            let k = Sym2::from_matrix(&lv).kappa();
            kap.push(k);
            rows.push(ellipse_row(
                &format!("four wheels heading {d} deg"),
                [0.0, 0.0],
                &e,
                &[k],
            ));
            items.push((format!("four wheels, heading {d}°"), [0.0, 0.0], e));
        }
        files.ellipses(
            "fig4_13",
            [
                "Fig. 4.13: inertia ellipses of Λ_v,aug, four polar wheels",
                "x [kg^-1/2]",
                "y [kg^-1/2]",
            ],
            &items,
            &ell_header,
            &rows,
        )?;
        entries.push(
            claims::FIG4_13
                .entry(
                    files.take(),
                    format!(
                        "Λ_v,aug of four polar wheels, heading steering: κ = {a} (heading 0°), {b} \
                 (22.5°), {c} (45°); the four-wheel ellipse is about half the single wheel's \
                 (four times the inertia) and nearly round.",
                        a = significant(kap[0], 5),
                        b = significant(kap[1], 5),
                        c = significant(kap[2], 5),
                    ),
                    Verdict::Agree,
                )
                .with_why("An illustration; the numbers are those of Fig. 4.17.")
                .with_numbers(vec![
                    ("kappa_heading0".into(), kap[0]),
                    ("kappa_heading45".into(), kap[2]),
                ]),
        );
    }

    // Fig. 4.14: the Dynamically Isotropic Configuration theorem.
    {
        let mut files = Files::new(out);
        let phi = 30f64.to_radians();
        let configs: [(&str, Vec<f64>); 4] = [
            ("(a) one wheel", vec![0.0]),
            ("(b) two wheels 180° apart", vec![0.0, PI]),
            ("(c) two wheels 90° apart", vec![0.0, FRAC_PI_2]),
            ("(d) three wheels, polar", model::polar_angles(3)),
        ];
        let mut mats = Vec::new();
        for (_, betas) in &configs {
            mats.push(opspace::lambda_v_aug(&p, betas, &vec![phi; betas.len()]));
        }
        let ells: Vec<Ellipse> = mats.iter().map(opspace::inertia_ellipse).collect();
        let step = 2.4 * max_of(ells.iter().map(|e| e.lengths[0]));
        let mut items = Vec::new();
        let mut rows = Vec::new();
        let mut kap = Vec::new();
        for (i, ((label, _), e)) in configs.iter().zip(&ells).enumerate() {
            // 2 x 2 layout: (a) (b) on top, (c) (d) below.
            let c = [step * (i % 2) as f64, -step * (i / 2) as f64];
            let k = Sym2::from_matrix(&mats[i]).kappa();
            kap.push(k);
            rows.push(ellipse_row(label, c, e, &[k]));
            items.push((format!("{label}: κ = {}", significant(k, 4)), c, *e));
        }
        files.ellipses(
            "fig4_14",
            [
                "Fig. 4.14: inertia ellipses, every wheel at φ = 30°",
                "x [kg^-1/2] (ellipses placed side by side)",
                "y [kg^-1/2]",
            ],
            &items,
            &ell_header,
            &rows,
        )?;
        let same_shape = (kap[1] / kap[0] - 1.0).abs() < 1e-12;
        let size_ratio = ells[0].lengths[0] / ells[1].lengths[0];
        let iso = (kap[2] - 1.0).abs() < 1e-9 && (kap[3] - 1.0).abs() < 1e-9;
        entries.push(claims::FIG4_14.entry(
            files.take(),
            format!(
                "φ = 30° for every wheel: κ = {a} (a), {b} (b), {c} (c), {d} (d); the 180° pair \
                 is the single wheel scaled by 1/{s} (= 1/√2).",
                a = significant(kap[0], 6),
                b = significant(kap[1], 6),
                c = significant(kap[2], 12),
                d = significant(kap[3], 12),
                s = significant(size_ratio, 6),
            ),
            Verdict::from_bool(same_shape && iso),
        )
        .with_why("The Theorem holds for the 2x2 translational matrices Λ_v (4.13) with common \
                  steering; the full 3x3 Λ is not isotropic there.")
        .with_numbers((0..4).map(|i| (format!("kappa_{}", ["a", "b", "c", "d"][i]), kap[i])).collect()));
    }
    Ok(entries)
}

pub(super) fn fig4_15(out: &Path) -> Result<Vec<Entry>> {
    let p = CasterParams::thesis();
    let mut files = Files::new(out);
    let ns: Vec<usize> = (2..=8).collect();
    let all: Vec<Vec<(f64, f64)>> = ns
        .iter()
        .map(|&n| heading_cnpp(&p, &model::polar_angles(n)))
        .collect();
    // Six wheels coincide with three (exactly) and seven with five (to
    // 6e-5, far below a pixel): the lower curve wide, the upper dashed (six)
    // or dotted (seven) with markers, and the legend says so.
    let label = |n: usize| match n {
        6 => "6 wheels (coincides with 3)".to_string(),
        7 => "7 wheels (coincides with 5)".to_string(),
        _ => format!("{n} wheels"),
    };
    let looks: Vec<Look> = (2..=7)
        .map(|n| match n {
            3 | 5 => Look {
                width: 6,
                ..Look::default()
            },
            6 => Look {
                dash: Some((10, 6)),
                marker_every: 20,
                ..Look::default()
            },
            7 => Look {
                dash: Some((3, 4)),
                marker_every: 20,
                ..Look::default()
            },
            _ => Look::default(),
        })
        .collect();
    let series: Vec<Series> = ns
        .iter()
        .zip(&all)
        .filter(|(n, _)| **n <= 7)
        .map(|(&n, s)| (label(n), s.clone()))
        .collect();
    files.svg(
        "fig4_15.svg",
        &plot::cnpp_with_looks(
            "Fig. 4.15: CNPP of κ(Λ_v,aug), 2–7 polar wheels (angle: heading)",
            &series,
            None,
            "heading a = β_i + φ_i [°]",
            &looks,
        )?,
    )?;
    // The polar plot starts at kappa = 0, which hides differences of a few
    // per cent: the same curves against the heading, from three wheels up.
    let three_to_seven: Vec<Series> = series
        .iter()
        .filter(|s| !s.0.starts_with('2'))
        .map(|(l, pts)| {
            (
                l.clone(),
                pts.iter().map(|&(a, k)| (a.to_degrees(), k)).collect(),
            )
        })
        .collect();
    let svg = plot::lines(
        "Fig. 4.15 (detail): 3–7 polar wheels against the heading",
        "heading a [°]",
        "κ(Λ_v,aug) [-]",
        &three_to_seven,
        &LineOpts {
            looks: looks[1..].to_vec(),
            ..LineOpts::default()
        },
    )?;
    files.svg("fig4_15_lines.svg", &svg)?;
    let names: Vec<String> = ns.iter().map(|n| format!("{n} wheels")).collect();
    files.csv(
        "fig4_15.csv",
        &["configuration", "heading_deg", "kappa_lambda_v_aug"],
        &polar_rows(&names, &all),
    )?;
    let kmax = |n: usize| series_max(&all[n - 2]);
    let kmin = |n: usize| series_min(&all[n - 2]);
    let same_6_3 = max_of(
        all[4]
            .iter()
            .zip(&all[1])
            .map(|(a, b)| (a.1 / b.1 - 1.0).abs()),
    );
    let four_worst = [3, 5, 6, 7].iter().all(|&n| kmax(4) > kmax(n));
    let odd_better = kmax(3) < kmax(4) && kmax(5) < kmax(6) && kmax(7) < kmax(8);
    let five_vs = kmax(5) < kmax(6) && kmax(5) < kmax(7);
    let stats = (2..=7)
        .map(|n| format!("{n} wheels: {}", cnpp_stats(&all[n - 2], 7)))
        .collect::<Vec<_>>()
        .join("; ");
    let mut numbers: Vec<(String, f64)> = Vec::new();
    for n in 2..=8 {
        numbers.push((format!("kappa_max_{n}"), kmax(n)));
        numbers.push((format!("kappa_min_{n}"), kmin(n)));
    }
    numbers.push(("six_vs_three".into(), same_6_3));
    let agree = four_worst && odd_better && same_6_3 < 1e-12 && five_vs;
    Ok(vec![claims::FIG4_15.entry(
        files.take(),
        format!(
            "Thesis design, 360 headings: {stats}. Six equals three at every heading (to {s}). \
             Eight wheels: max {k8}.",
            s = deviation(same_6_3),
            k8 = significant(kmax(8), 5),
        ),
        Verdict::from_bool(agree),
    )
    .with_why(format!(
            "Agree: six = three exactly; odd beats the next even count (3 < 4, 5 < 6, 7 < 8); \
             among N ≥ 3 four wheels are the worst (max {k4}). Differ: seven wheels (max {k7}, \
             spread {sp7}) are slightly better than five (max {k5}, spread {sp5}), not worse; \
             two polar wheels (the same curve as one wheel, max {k2}) are far worse than four, \
             so \"four is the worst\" holds only from three wheels up; and four wheels never \
             reach κ = 1 (min {kmin4}, Fig. 4.17).",
            k4 = significant(kmax(4), 5),
            k7 = significant(kmax(7), 6),
            k5 = significant(kmax(5), 6),
            sp7 = significant(kmax(7) - kmin(7), 3),
            sp5 = significant(kmax(5) - kmin(5), 3),
            k2 = significant(kmax(2), 4),
            kmin4 = significant(kmin(4), 5),
        ))
    .with_numbers(numbers)])
}

pub(super) fn figs4_16_17(out: &Path) -> Result<Vec<Entry>> {
    let p = CasterParams::thesis();
    let betas = model::polar_angles(4);
    let mut entries = Vec::new();
    // Fig. 4.16: the four wheels' ellipses and their sum, heading 0 (x).
    {
        let mut files = Files::new(out);
        let phis = heading(&betas, 0.0);
        let mats: Vec<Matrix2<f64>> = betas
            .iter()
            .zip(&phis)
            .map(|(&b, &f)| opspace::lambda_v(&p, b, f))
            .collect();
        let sum = mats.iter().fold(Matrix2::zeros(), |a, m| a + m);
        let ells: Vec<Ellipse> = mats.iter().map(opspace::inertia_ellipse).collect();
        let es = opspace::inertia_ellipse(&sum);
        let d = 2.6 * max_of(ells.iter().map(|e| e.lengths[0]));
        let mut items = Vec::new();
        let mut rows = Vec::new();
        for (i, e) in ells.iter().enumerate() {
            let pos = model::steering_axis_position(1.0, betas[i]);
            let c = [d * pos[0], d * pos[1]];
            let k = Sym2::from_matrix(&mats[i]).kappa();
            let label = format!(
                "wheel {} (β {}, φ {}): κ {}",
                i + 1,
                degrees(betas[i]),
                degrees(phis[i]),
                significant(k, 4)
            );
            rows.push(ellipse_row(&label, c, e, &[k]));
            items.push((label, c, *e));
        }
        let ks = Sym2::from_matrix(&sum).kappa();
        let label = format!("sum Λ_v,aug: κ {}", significant(ks, 5));
        rows.push(ellipse_row(&label, [0.0, 0.0], &es, &[ks]));
        items.push((label, [0.0, 0.0], es));
        files.ellipses(
            "fig4_16",
            [
                "Fig. 4.16: four wheels moving in x: each wheel and the sum",
                "x [kg^-1/2] (wheels placed schematically)",
                "y [kg^-1/2]",
            ],
            &items,
            &ellipse_columns("kappa"),
            &rows,
        )?;
        let k1 = Sym2::from_matrix(&mats[0]).kappa();
        let k3 = Sym2::from_matrix(&mats[2]).kappa();
        let k13 = Sym2::from_matrix(&(mats[0] + mats[2])).kappa();
        let k24 = Sym2::from_matrix(&(mats[1] + mats[3])).kappa();
        let diff13 = (mats[0] - mats[2]).norm() / mats[0].norm();
        entries.push(claims::FIG4_16.entry(
            files.take(),
            format!(
                "Heading 0° (x): wheels 1 and 3 (φ = 0° and −180°) have κ = {k1} and {k3} and \
                 their Λ_v differ by {d13} (relative); the pair sums to κ = {k13}; wheels 2 and \
                 4 (φ = −90°, −270°) sum to κ = {k24}; all four give κ = {ks}.",
                k1 = significant(k1, 6),
                k3 = significant(k3, 6),
                d13 = deviation(diff13),
                k13 = significant(k13, 6),
                k24 = significant(k24, 6),
                ks = significant(ks, 6),
            ),
            Verdict::from_bool((k13 / k1 - 1.0).abs() < 1e-9),
        )
        .with_numbers(vec![
                ("kappa_wheel1".into(), k1),
                ("kappa_pair13".into(), k13),
                ("kappa_sum".into(), ks),
            ]));
    }
    // Fig. 4.17: four-wheel CNPP.
    {
        let mut files = Files::new(out);
        let s = heading_cnpp(&p, &betas);
        cnpp_figure(
            &mut files,
            "fig4_17.svg",
            "Fig. 4.17: CNPP of four polar wheels, κ(Λ_v,aug), heading",
            &[("four wheels, thesis design".to_string(), s.clone())],
            None,
            "heading a = β_i + φ_i [°]",
        )?;
        files.csv(
            "fig4_17.csv",
            &["configuration", "heading_deg", "kappa_lambda_v_aug"],
            &polar_rows(&["four wheels".to_string()], std::slice::from_ref(&s)),
        )?;
        let at = |d: usize| s[d].1;
        let p_a = CasterParams { r: 0.0625, ..p };
        let k45_a = objective::kappa_reference(
            &p_a,
            &betas,
            &ObjectiveConfig::default(),
            45f64.to_radians(),
        );
        entries.push(claims::FIG4_17.entry(
            files.take(),
            format!(
                "κ = {k45} at 45°, 135°, 225°, 315° (the minima) and {k0} at 0°, 90°, 180°, 270° \
                 (the maxima); mean {mean}.",
                k45 = significant(at(45), 10),
                k0 = significant(at(0), 10),
                mean = significant(series_mean(&s), 5),
            ),
            Verdict::from_bool((at(45) - 1.0).abs() < claims::FIG4_17_ISOTROPY_TOLERANCE),
        )
        .with_why(format!(
                "At 45° the four wheels' sum is 2 [[t, 2xy], [2xy, t]] with [[xx, xy], [xy, yy]] \
                 = Λ_v^E(45°) and t = xx + yy, so κ = (t + 2|xy|)/(t − 2|xy|): 1 only if \
                 Λ_v^E(45°) is diagonal, which it is not for the thesis design (r 0.06 m; with \
                 Appendix A's r 0.0625 m, κ(45°) = {k45a}). The minima and maxima are where the \
                 thesis puts them.",
                k45a = significant(k45_a, 6),
            ))
        .with_numbers(vec![
                ("kappa_45".into(), at(45)),
                ("kappa_0".into(), at(0)),
                ("kappa_45_r0625".into(), k45_a),
            ]));
    }
    Ok(entries)
}

pub(super) fn figs4_18_19(out: &Path) -> Result<Vec<Entry>> {
    let p0 = CasterParams::thesis();
    let betas = model::polar_angles(4);
    let mut entries = Vec::new();
    let studies: [(&Claim, &str, &str, Vec<f64>); 2] = [
        (&claims::FIG4_18, "4.18", "b", vec![0.02, 0.04, 0.06]),
        (&claims::FIG4_19, "4.19", "m3", vec![10.0, 30.0, 50.0]),
    ];
    for (claim, fig, key, values) in studies {
        let mut files = Files::new(out);
        let curves: Vec<Vec<(f64, f64)>> = values
            .iter()
            .map(|&v| {
                let mut p = p0;
                *p.get_mut(CasterParams::index_of(key).expect("parameter")) = v;
                heading_cnpp(&p, &betas)
            })
            .collect();
        let unit = if key == "b" { "m" } else { "kg" };
        let labels: Vec<String> = values
            .iter()
            .map(|v| format!("{key} = {} {unit}", ten_digits(*v)))
            .collect();
        let series: Vec<Series> = labels.iter().cloned().zip(curves.iter().cloned()).collect();
        let stem = format!("fig{}", fig.replace('.', "_"));
        cnpp_figure(
            &mut files,
            &format!("{stem}.svg"),
            &format!("Fig. {fig}: effect of {key} on the CNPP of four polar wheels"),
            &series,
            None,
            "heading a = β_i + φ_i [°]",
        )?;
        files.csv(
            &format!("{stem}.csv"),
            &["configuration", "heading_deg", "kappa_lambda_v_aug"],
            &polar_rows(&labels, &curves),
        )?;
        let maxes: Vec<f64> = curves.iter().map(|c| series_max(c)).collect();
        let mins: Vec<f64> = curves.iter().map(|c| series_min(c)).collect();
        let stats = labels
            .iter()
            .zip(&curves)
            .map(|(l, c)| format!("{l}: {}", cnpp_stats(c, 5)))
            .collect::<Vec<_>>()
            .join("; ");
        let (verdict, why) = if key == "b" {
            let better = maxes[2] < maxes[1] && maxes[1] < maxes[0];
            (
                Verdict::from_bool(better),
                format!(
                    "Steering torque grows with b (A.4, T = μ W d_swivel, the swivel distance being about b): at b 0.06 m it is three times \
                     that at 0.02 m; κ_max falls from {a} to {c}.",
                    a = significant(maxes[0], 4),
                    c = significant(maxes[2], 4)
                ),
            )
        } else {
            let better = maxes[2] < maxes[1] && maxes[1] < maxes[0];
            (
                Verdict::from_bool(better && maxes[2] < claims::FIG4_19_NEAR_ISOTROPY_MAX),
                format!(
                    "Heavier is better (κ_max {a} → {c}), but \"achieve isotropy\" is loose: even \
                     at 50 kg κ stays between {m} and {c}.",
                    a = significant(maxes[0], 4),
                    c = significant(maxes[2], 4),
                    m = significant(mins[2], 4)
                ),
            )
        };
        let mut numbers = Vec::new();
        for (v, (mx, mn)) in values.iter().zip(maxes.iter().zip(&mins)) {
            numbers.push((format!("kappa_max_{key}_{}", ten_digits(*v)), *mx));
            numbers.push((format!("kappa_min_{key}_{}", ten_digits(*v)), *mn));
        }
        entries.push(
            claim
                .entry(
                    files.take(),
                    format!("Four polar wheels, otherwise the thesis design: {stats}."),
                    verdict,
                )
                .with_why(why)
                .with_numbers(numbers),
        );
    }
    Ok(entries)
}

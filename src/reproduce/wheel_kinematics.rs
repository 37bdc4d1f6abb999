//! Chapter 3, kinematics of one wheel and of the base: Figs. 3.3, 3.4, 3.6,
//! 3.7, 3.10.

use super::*;

pub(super) fn fig3_3(out: &Path) -> Result<Vec<Entry>> {
    let mut files = Files::new(out);
    let bj = steering_grids(kappa_bj, false);
    let rpi = steering_grids(kappa_rpi, false);
    let bj_mirror = steering_grids(kappa_bj, true);
    let (bj_lo, bj_hi) = grids_range(&bj);
    let (rpi_lo, rpi_hi) = grids_range(&rpi);
    angle_heatmaps(
        &mut files,
        &STEER_DEG,
        &bj,
        "κ(ᴮJ) (3.9) [-]",
        (bj_lo, bj_hi),
        |d| {
            (
                format!("Fig. 3.3: single wheel, κ of the Jacobian (3.9), φ = {d}°"),
                format!("fig3_3_phi{d}.svg"),
            )
        },
    )?;
    // The alternative reading, J_RPI: one panel (it varies little with φ).
    let svg = kappa_heatmap(
        "Fig. 3.3 (other reading): one wheel, κ of J_RPI (3.17), φ = 0°",
        &rpi[0],
        "κ(J_RPI) (3.17) [-]",
        (rpi_lo, rpi_hi),
    )?;
    files.svg("fig3_3_rpi_phi0.svg", &svg)?;
    let tags: Vec<String> = STEER_DEG.iter().map(|d| ten_digits(*d)).collect();
    let sets: Vec<Vec<&[Vec<f64>]>> = (0..4)
        .map(|i| vec![&bj[i][..], &bj_mirror[i][..], &rpi[i][..]])
        .collect();
    files.csv(
        "fig3_3.csv",
        &[
            "b_m",
            "r_m",
            "phi_deg",
            "kappa_jacobian_3_9",
            "kappa_jacobian_3_9_at_180_minus_phi",
            "kappa_rpi_3_17",
        ],
        &grid_rows(&tags, &sets),
    )?;

    // The thesis's regions: sensitive for r < 0.02 or b < 0.02.
    let g = offset_radius_grid();
    let i02 = grid_index(0.02);
    let mut good_max: f64 = 0.0;
    let mut edge_min = f64::INFINITY;
    let mut rpi_good_max: f64 = 0.0;
    let mut rpi_edge_min = f64::INFINITY;
    for (i, z) in bj.iter().enumerate() {
        for ir in 0..g.len() {
            for ib in 0..g.len() {
                if ir >= i02 && ib >= i02 {
                    good_max = good_max.max(z[ir][ib]);
                    rpi_good_max = rpi_good_max.max(rpi[i][ir][ib]);
                } else if ir == 0 || ib == 0 {
                    edge_min = edge_min.min(z[ir][ib]);
                    rpi_edge_min = rpi_edge_min.min(rpi[i][ir][ib]);
                }
            }
        }
    }
    // Steering-angle variation and the 0–90 / 90–180 mirror.
    let mut steer_var: f64 = 0.0;
    for ir in 0..g.len() {
        for ib in 0..g.len() {
            steer_var = steer_var.max(spread(bj.iter().map(|z| z[ir][ib])));
        }
    }
    let mirror = max_relative_deviation(&bj, &bj_mirror);
    let (ib, ir) = (grid_index(0.02), grid_index(0.06));
    let at = |zs: &[Grid], i: usize| zs[i][ir][ib];
    let computed = format!(
        "κ of (3.9) over the grid and φ ∈ {{0, 30, 60, 90}}°: {lo} to {hi}. \
         On the edges r = 0.01 m or b = 0.01 m it is at least {edge}; in the thesis's \
         \"good region\" b, r ≥ 0.02 m at most {good}: large only near the b and r axes. At the thesis design (b 0.02, r 0.06): {d0} (0°), {d30} (30°), \
         {d60} (60°), {d90} (90°); over the whole grid the four angles differ by at most \
         {var} %. κ(φ) vs κ(180° − φ): at most {mir} % apart. \
         The alternative, κ(J_RPI) of (3.17): {rlo} to {rhi}, ≈ max(r/b, b/r) ({r0} at the \
         thesis design, 0°): near 1 along r ≈ b, largest in the corners (b, r) = (0.01, 0.1) \
         and (0.1, 0.01), at most {rgood} in the good region and as low as {redge} on the edges.",
        lo = significant(bj_lo, 4),
        hi = significant(bj_hi, 4),
        edge = significant(edge_min, 4),
        good = significant(good_max, 4),
        d0 = significant(at(&bj, 0), 4),
        d30 = significant(at(&bj, 1), 4),
        d60 = significant(at(&bj, 2), 4),
        d90 = significant(at(&bj, 3), 4),
        var = significant(100.0 * steer_var, 2),
        mir = significant(100.0 * mirror, 2),
        rlo = significant(rpi_lo, 4),
        rhi = significant(rpi_hi, 4),
        r0 = significant(at(&rpi, 0), 4),
        rgood = significant(rpi_good_max, 3),
        redge = significant(rpi_edge_min, 3),
    );
    let agree = edge_min > good_max && steer_var < claims::FIG3_3_STEERING_VARIATION_MAX;
    Ok(vec![claims::FIG3_3.entry(
        files.take(),
        computed,
        Verdict::from_bool(agree),
    )
    .with_why(format!(
            "Which Jacobian: (3.15) is J_LPI, which does not exist for one wheel (its Gram \
             matrix is 3x3 of rank 2); the single-wheel forward kinematics is J_RPI (3.17), but \
             its κ ≈ max(r/b, b/r) is small for small b and small r together and large for \
             r = 0.1, b = 0.02 ({rgood}), which contradicts the prose. The 3x3 wheel Jacobian \
             (3.9) (= (3.5) up to a rotation) reproduces every sentence, so the plotted figure is \
             that one (J_RPI at φ = 0 is drawn too, `fig3_3_rpi_phi0.svg`; the CSV has both at every angle). \"Exactly the same\" between \
             0–90° and 90–180° holds only approximately ({mir} %): κ(−φ) = κ(φ) is exact, but \
             φ → 180° − φ turns b + h cos φ into b − h cos φ.",
            rgood = significant(rpi_good_max, 3),
            mir = significant(100.0 * mirror, 2),
        ))
    .with_numbers(vec![
            ("kappa_3_9_thesis_phi0".into(), at(&bj, 0)),
            ("kappa_3_9_thesis_phi90".into(), at(&bj, 3)),
            ("kappa_3_9_edge_min".into(), edge_min),
            ("kappa_3_9_good_max".into(), good_max),
            ("kappa_rpi_thesis_phi0".into(), at(&rpi, 0)),
            ("steering_variation".into(), steer_var),
            ("mirror_deviation".into(), mirror),
        ])])
}

pub(super) fn fig3_4(out: &Path) -> Result<Vec<Entry>> {
    let p0 = CasterParams::thesis();
    let mut files = Files::new(out);
    let variation = HSweep {
        stem: "fig3_4",
        title: "Fig. 3.4: effect of h on κ of the wheel Jacobian (3.9)",
        y_label: "κ(ᴮJ) (3.9) [-]",
        kappas: &[
            ("kappa_jacobian_3_9", kappa_bj),
            ("kappa_rpi_3_17", kappa_rpi),
        ],
    }
    .write(&mut files)?;
    let (var_bj, var_rpi) = (variation[0], variation[1]);
    let at = |h: f64| kappa_bj(&CasterParams { h, ..p0 }, 0.0);
    Ok(vec![claims::FIG3_4.entry(
        files.take(),
        format!(
            "At b 0.02, r 0.06 m, κ of (3.9) goes from {a} (h 0.2) to {b} (h 0.4) at φ = 0; \
             across h ∈ [0.2, 0.4] m it changes by at most {v} % at any of φ = 0, 30, 60, 90°. \
             κ(J_RPI) (3.17) changes by at most {vr} %.",
            a = significant(at(0.2), 4),
            b = significant(at(0.4), 4),
            v = significant(100.0 * var_bj, 2),
            vr = significant(100.0 * var_rpi, 2),
        ),
        Verdict::from_bool(var_bj < claims::H_VARIATION_MAX),
    )
    .with_numbers(vec![
            ("relative_variation_3_9".into(), var_bj),
            ("relative_variation_rpi".into(), var_rpi),
        ])])
}

pub(super) fn fig3_6(out: &Path) -> Result<Vec<Entry>> {
    let p0 = CasterParams::thesis();
    let mut files = Files::new(out);
    let g = offset_radius_grid();
    let mut series: Vec<Series> = Vec::new();
    let mut rows = Vec::new();
    let mut across_n: f64 = 0.0; // across N at equal (r, heading)
    let mut heading_var: f64 = 0.0; // across heading angles
    let heads: Vec<f64> = [0.0, 15.0, 30.0, 45.0, 60.0, 90.0]
        .iter()
        .map(|d: &f64| d.to_radians())
        .collect();
    let mut ref_vals: Vec<f64> = Vec::new();
    for (k, n) in [3usize, 4, 5].into_iter().enumerate() {
        let betas = model::polar_angles(n);
        let mut pts = Vec::new();
        for (ir, &r) in g.iter().enumerate() {
            let p = CasterParams { r, ..p0 };
            let vals: Vec<f64> = heads
                .iter()
                .map(|&a| kappa_lpi(&p, &betas, &heading(&betas, a)))
                .collect();
            heading_var = heading_var.max(spread(vals.iter().copied()));
            if k == 0 {
                ref_vals.push(vals[0]);
            } else {
                across_n = across_n.max((vals[0] / ref_vals[ir] - 1.0).abs());
            }
            pts.push((r, vals[0]));
            let mut row = vec![ten_digits(n as f64), ten_digits(r)];
            row.extend(vals.iter().map(|&v| ten_digits(v)));
            rows.push(row);
        }
        series.push((format!("{n} wheels"), pts));
    }
    let betas3 = model::polar_angles(3);
    let k_thesis = kappa_lpi(&p0, &betas3, &heading(&betas3, 0.0));
    let betas5 = model::polar_angles(5);
    let common = |d: f64| {
        let a = d.to_radians();
        (
            kappa_lpi(&p0, &betas3, &[a; 3]),
            kappa_lpi(&p0, &betas5, &[a; 5]),
        )
    };
    let (c3_0, c5_0) = common(0.0);
    let (c3_90, c5_90) = common(90.0);
    let svg = plot::lines(
        "Fig. 3.6: κ(J_LPI) (3.15), 3/4/5 polar wheels, b 0.02 m, any heading",
        "wheel radius r [m]",
        "κ(J_LPI) [-]",
        &series,
        &LineOpts {
            markers: true,
            ..LineOpts::default()
        },
    )?;
    files.svg("fig3_6.svg", &svg)?;
    files.csv(
        "fig3_6.csv",
        &[
            "wheels",
            "r_m",
            "kappa_heading_0deg",
            "kappa_heading_15deg",
            "kappa_heading_30deg",
            "kappa_heading_45deg",
            "kappa_heading_60deg",
            "kappa_heading_90deg",
        ],
        &rows,
    )?;
    Ok(vec![claims::FIG3_6.entry(
        files.take(),
        format!(
            "κ(J_LPI) of (3.15) (equal to κ of the stacked actuated inverse (3.13)) with heading \
             steering, b 0.02, h 0.325 m, r 0.01–0.1 m: three, four and five polar wheels differ \
             by at most {s} (relative) — they are identical — and κ does not depend on the \
             heading either (at most {hv} across 0–90°). At r 0.06 m κ = {k}. With common \
             steering (φ_i = a) κ does vary with a ({c0} at 0°, {c90} at 90° for three wheels), \
             but is again the same for five ({c50}, {c590}).",
            s = deviation(across_n),
            hv = deviation(heading_var),
            k = significant(k_thesis, 5),
            c0 = significant(c3_0, 5),
            c90 = significant(c3_90, 5),
            c50 = significant(c5_0, 5),
            c590 = significant(c5_90, 5),
        ),
        Verdict::from_bool(across_n < claims::FIG3_6_SPREAD_MAX),
    )
    .with_why("Exactly, not almost: for N ≥ 3 polar wheels (3.13) gives \
              Jaug^-T Jaug^-1 = N × (a matrix that only rotates with the heading), because \
              Σ cos(a − β_i) = Σ sin(a − β_i) = 0 and Σ cos²(a − β_i) = N/2, so κ is \
              independent of N and of the heading.")
    .with_numbers(vec![
            ("kappa_lpi_thesis".into(), k_thesis),
            ("spread_across_n".into(), across_n),
            ("heading_variation".into(), heading_var),
        ])])
}

pub(super) fn fig3_7(out: &Path) -> Result<Vec<Entry>> {
    let p = CasterParams::thesis();
    let mut files = Files::new(out);
    let degs = [0.0, 30.0, 60.0, 90.0, 120.0, 150.0];
    let mut items = Vec::new();
    let mut rows = Vec::new();
    let mut aspects = Vec::new();
    for &d in &degs {
        let e = kinematics::velocity_ellipse(&p, 0.0, f64::to_radians(d));
        aspects.push(e.aspect());
        rows.push(ellipse_row(&format!("phi {d} deg"), [0.0, 0.0], &e, &[d]));
        items.push((format!("φ = {d}°"), [0.0, 0.0], e));
    }
    files.ellipses(
        "fig3_7",
        [
            "Fig. 3.7: velocity ellipses (3.21) of one wheel, thesis design",
            "ẋ [m/s per unit (ρ̇, φ̇)]",
            "ẏ [m/s per unit (ρ̇, φ̇)]",
        ],
        &items,
        &ellipse_columns("phi_deg"),
        &rows,
    )?;
    let (lo, hi) = range_of(aspects.iter().copied());
    let e0 = &items[0].2;
    let e90 = &items[3].2;
    Ok(
        vec![claims::FIG3_7.entry(
        files.take(),
        format!(
            "Translational rows of J_RPI (3.17), unit ball of (ρ̇, φ̇): semi-axes {a0} × {b0} m/s \
             at φ = 0 (major along x, the rolling direction r ρ̇) and {a90} × {b90} at φ = 90°; \
             aspect ratio from {lo} to {hi} over φ = 0–150°, major axis turning with the wheel.",
            a0 = significant(e0.lengths[0], 4),
            b0 = significant(e0.lengths[1], 4),
            a90 = significant(e90.lengths[0], 4),
            b90 = significant(e90.lengths[1], 4),
            lo = significant(lo, 4),
            hi = significant(hi, 4),
        ),
        Verdict::from_bool(
            hi / lo < claims::FIG3_7_SHAPE_RATIO_MAX && lo > claims::FIG3_7_ASPECT_MIN,
        ),
    )
    .with_why(format!(
            "No isotropy: agree (aspect ≥ {lo}: the rolling rate moves the wheel by r ρ̇, the \
             steering rate by about b φ̇, and r/b = 3). \"Does not vary\": the shape changes by \
             {pct} % between 0° and 90°. The pseudo-inverse (3.17) shares each joint rate \
             between translation and the rotation θ̇ by an amount that depends on φ: the \
             semi-axes are r and b/(1 + (b + h)²) at φ = 0, r/(1 + h²) and b/(1 + b²) at \
             φ = 90°. Slight, as in Fig. 3.3, but not nil.",
            lo = significant(lo, 3),
            pct = significant(100.0 * (hi / lo - 1.0), 2),
        ))
    .with_numbers(vec![("aspect_min".into(), lo), ("aspect_max".into(), hi)])],
    )
}

pub(super) fn fig3_10(out: &Path) -> Result<Vec<Entry>> {
    let p = CasterParams::thesis();
    let mut files = Files::new(out);
    let angles = angles_deg(1.0);
    let single: Vec<(f64, f64)> = angles.iter().map(|&a| (a, kappa_rpi(&p, a))).collect();
    let mut series: Vec<Series> = vec![("single wheel, κ(J_RPI) (3.17)".into(), single)];
    for n in [3usize, 4] {
        let betas = model::polar_angles(n);
        series.push((
            format!("{n} wheels, κ(J_LPI) (3.15), heading"),
            angles
                .iter()
                .map(|&a| (a, kappa_lpi(&p, &betas, &heading(&betas, a))))
                .collect(),
        ));
    }
    cnpp_figure(
        &mut files,
        "fig3_10.svg",
        "Fig. 3.10: kinematic CNPP of 1, 3, 4 wheels (3 and 4 coincide)",
        &series,
        None,
        "steering angle φ [°]",
    )?;
    let names = vec![
        "1 wheel (J_RPI)".into(),
        "3 wheels (J_LPI)".into(),
        "4 wheels (J_LPI)".into(),
    ];
    let s: Vec<Vec<(f64, f64)>> = series.iter().map(|s| s.1.clone()).collect();
    files.csv(
        "fig3_10.csv",
        &["configuration", "angle_deg", "kappa"],
        &polar_rows(&names, &s),
    )?;
    let s1 = &series[0].1;
    let (lo1, hi1) = (series_min(s1), series_max(s1));
    let k3 = &series[1].1;
    let k4 = &series[2].1;
    let flat3 = spread(k3.iter().map(|p| p.1));
    let flat4 = spread(k4.iter().map(|p| p.1));
    Ok(vec![claims::FIG3_10.entry(
        files.take(),
        format!(
            "Single wheel (polar angle φ): κ(J_RPI) from {lo1} (φ = 90°) to {hi1} (φ = 0°). \
             Three and four polar wheels (polar angle: heading a, φ_i = a − β_i): κ(J_LPI) = {k} \
             at every heading (flat to {f3} and {f4}).",
            lo1 = significant(lo1, 4),
            hi1 = significant(hi1, 4),
            k = significant(series_mean(k3), 5),
            f3 = deviation(flat3),
            f4 = deviation(flat4),
        ),
        Verdict::from_bool(
            flat3 < claims::FIG3_10_FLAT_MAX
                && flat4 < claims::FIG3_10_FLAT_MAX
                && hi1 / lo1 < claims::FIG3_10_SINGLE_RATIO_MAX,
        ),
    )
    .with_why(format!(
            "\"Slightly better\" is about uniformity only: the multi-wheel κ = {k} is larger than \
             the single wheel's ({lo1}–{hi1}), but constant, as the thesis says.",
            k = significant(series_mean(k3), 4),
            lo1 = significant(lo1, 3),
            hi1 = significant(hi1, 3),
        ))
    .with_numbers(vec![
            ("single_min".into(), lo1),
            ("single_max".into(), hi1),
            ("three_wheels".into(), series_mean(k3)),
            ("four_wheels".into(), series_mean(k4)),
        ])])
}

//! Chapter 4, Lambda_v of one wheel and of the augmented base over b and r
//! and h: Figs. 4.3, 4.4, 4.6, 4.8, 4.10.

use super::*;

pub(super) fn fig4_3(out: &Path) -> Result<Vec<Entry>> {
    let mut files = Files::new(out);
    let zs = steering_grids(kappa_lv, false);
    let mirrors = steering_grids(kappa_lv, true);
    let (lo, hi) = grids_range(&zs);
    angle_heatmaps(&mut files, &STEER_DEG, &zs, "κ(Λ_v) [-]", (lo, hi), |d| {
        (
            format!("Fig. 4.3: single wheel, κ(Λ_v) (4.13), φ = {d}°"),
            format!("fig4_3_phi{d}.svg"),
        )
    })?;
    let tags: Vec<String> = STEER_DEG.iter().map(|d| ten_digits(*d)).collect();
    let sets: Vec<Vec<&[Vec<f64>]>> = (0..4).map(|i| vec![&zs[i][..], &mirrors[i][..]]).collect();
    files.csv(
        "fig4_3.csv",
        &[
            "b_m",
            "r_m",
            "phi_deg",
            "kappa_lambda_v",
            "kappa_lambda_v_at_180_minus_phi",
        ],
        &grid_rows(&tags, &sets),
    )?;
    let g = offset_radius_grid();
    let mirror = max_relative_deviation(&zs, &mirrors);
    // Sensitivity to b: the span of kappa over b <= 0.05 m and over
    // b >= 0.05 m, at r = 0.06 m.
    let ib05 = grid_index(0.05);
    let ir06 = grid_index(0.06);
    let span = |s: &[f64]| {
        let (lo, hi) = range_of(s.iter().copied());
        hi - lo
    };
    let spans: Vec<(f64, f64)> = zs
        .iter()
        .map(|z| (span(&z[ir06][..=ib05]), span(&z[ir06][ib05..])))
        .collect();
    // The offset a wheel needs: the smallest b whose kappa is within 5 % of
    // that at b = 0.1 m, per radius, at phi = 90 deg.
    let z90 = &zs[3];
    let b_needed = |r: f64| {
        let row = &z90[grid_index(r)];
        let target = claims::FIG4_3_OFFSET_WITHIN * row[row.len() - 1];
        g[row.iter().position(|&v| v <= target).unwrap_or(g.len() - 1)]
    };
    let needed = [b_needed(0.02), b_needed(0.06), b_needed(0.1)];
    let increasing = needed[0] < needed[1] && needed[1] < needed[2];
    let flat0 = {
        let (a, b) = min_max(&zs[0]);
        b / a - 1.0
    };
    let sensitive = spans[1..]
        .iter()
        .all(|(small, large)| small > &(claims::FIG4_3_SENSITIVITY_RATIO * large));
    let mins: Vec<String> = zs
        .iter()
        .zip(STEER_DEG)
        .map(|(z, d)| {
            let (v, b, r) = argmin(z);
            format!(
                "{} at {d}° (b {}, r {})",
                significant(v, 4),
                ten_digits(b),
                ten_digits(r)
            )
        })
        .collect();
    let thesis_vals: Vec<String> = zs
        .iter()
        .zip(STEER_DEG)
        .map(|(z, d)| format!("{} ({d}°)", significant(z[ir06][grid_index(0.02)], 4)))
        .collect();
    let spans_txt: Vec<String> = spans
        .iter()
        .zip(STEER_DEG)
        .map(|((s, l), d)| format!("{} vs {} ({d}°)", significant(*s, 3), significant(*l, 3)))
        .collect();
    let agree = lo > 1.0 && increasing && sensitive && mirror < 1e-9;
    Ok(vec![
        claims::FIG4_3
            .entry(
                files.take(),
                format!(
                    "κ(Λ_v) over the grid: {lo} to {hi}; smallest per angle: {mins}. At the thesis \
             design (b 0.02, r 0.06): {tv}. Span of κ over b ≤ 0.05 m vs over b ≥ 0.05 m at \
             r 0.06 m: {sp}. Offset needed to come within 5 % of κ at b 0.1 m (φ = 90°): \
             b = {b1} at r 0.02, {b2} at r 0.06, {b3} at r 0.1 m. At φ = 0 the whole grid stays \
             within {f0} % (κ {z0lo}–{z0hi}). κ(φ) = κ(180° − φ) to {mir}.",
                    z0lo = significant(min_max(&zs[0]).0, 3),
                    z0hi = significant(min_max(&zs[0]).1, 3),
                    lo = significant(lo, 4),
                    hi = significant(hi, 4),
                    mins = mins.join("; "),
                    tv = thesis_vals.join(", "),
                    sp = spans_txt.join(", "),
                    b1 = ten_digits(needed[0]),
                    b2 = ten_digits(needed[1]),
                    b3 = ten_digits(needed[2]),
                    f0 = significant(100.0 * flat0, 2),
                    mir = deviation(mirror),
                ),
                Verdict::from_bool(agree),
            )
            .with_why(format!(
                "Every claim holds at φ = 30°, 60° and 90°, and the mirror symmetry is exact. The \
             exception is \"in all cases\": at φ = 0 κ hardly depends on b or r at all (it \
             varies by {f0} % over the grid).",
                f0 = significant(100.0 * flat0, 2)
            ))
            .with_numbers(vec![
                ("kappa_min".into(), lo),
                ("kappa_thesis_phi0".into(), zs[0][ir06][grid_index(0.02)]),
                ("kappa_thesis_phi90".into(), zs[3][ir06][grid_index(0.02)]),
                ("mirror_deviation".into(), mirror),
            ]),
    ])
}

pub(super) fn fig4_4(out: &Path) -> Result<Vec<Entry>> {
    let p0 = CasterParams::thesis();
    let mut files = Files::new(out);
    let var = HSweep {
        stem: "fig4_4",
        title: "Fig. 4.4: effect of h on κ(Λ_v) of one wheel, thesis design",
        y_label: "κ(Λ_v) [-]",
        kappas: &[("kappa_lambda_v", kappa_lv)],
    }
    .write(&mut files)?[0];
    let at = |h: f64, d: f64| kappa_lv(&CasterParams { h, ..p0 }, f64::to_radians(d));
    Ok(vec![claims::FIG4_4.entry(
        files.take(),
        format!(
            "κ(Λ_v) at φ = 0: {a} (h 0.2), {b} (h 0.325), {c} (h 0.4); at φ = 90°: {d}, {e}, {f}. \
             Largest change across h ∈ [0.2, 0.4] m at any of the four angles: {v} %.",
            a = significant(at(0.2, 0.0), 4),
            b = significant(at(0.325, 0.0), 4),
            c = significant(at(0.4, 0.0), 4),
            d = significant(at(0.2, 90.0), 4),
            e = significant(at(0.325, 90.0), 4),
            f = significant(at(0.4, 90.0), 4),
            v = significant(100.0 * var, 2),
        ),
        Verdict::from_bool(var < claims::H_VARIATION_MAX),
    )
    .with_numbers(vec![("relative_variation".into(), var)])])
}

pub(super) fn figs4_6_8_10(out: &Path) -> Result<Vec<Entry>> {
    let p0 = CasterParams::thesis();
    let dirs = [0.0, 45.0, 90.0];
    let g = offset_radius_grid();
    let mut all: Vec<Vec<Vec<Vec<f64>>>> = Vec::new();
    for n in [3usize, 4, 5] {
        let betas = model::polar_angles(n);
        let zs: Vec<Vec<Vec<f64>>> = dirs
            .iter()
            .map(|d: &f64| {
                let phis = heading(&betas, d.to_radians());
                grid_map(|b, r| kappa_lv_aug(&with_offset_radius(&p0, b, r), &betas, &phis))
            })
            .collect();
        all.push(zs);
    }
    let (lo, hi) = grids_range(all.iter().flatten());
    // Spread across the three directions, per cell: mean and max of max/min - 1.
    let direction_spread = |zs: &[Grid]| {
        let mut mx: f64 = 0.0;
        let mut sum = 0.0;
        for ir in 0..g.len() {
            for ib in 0..g.len() {
                let s = spread(zs.iter().map(|z| z[ir][ib]));
                mx = mx.max(s);
                sum += s;
            }
        }
        (sum / (g.len() * g.len()) as f64, mx)
    };
    let spreads: Vec<(f64, f64)> = all.iter().map(|zs| direction_spread(zs)).collect();
    let least = spreads[2].0 < spreads[0].0 && spreads[2].0 < spreads[1].0;
    let mut entries = Vec::new();
    for (k, (n, fig, claim)) in [
        (3usize, "4.6", &claims::FIG4_6),
        (4, "4.8", &claims::FIG4_8),
        (5, "4.10", &claims::FIG4_10),
    ]
    .into_iter()
    .enumerate()
    {
        let mut files = Files::new(out);
        let zs = &all[k];
        for (i, d) in dirs.iter().enumerate() {
            // kappa is close to 1 over most of the grid: colour by kappa - 1 on a
            // log scale, which shows the structure (the CSV has kappa itself).
            let zm1: Vec<Vec<f64>> = zs[i]
                .iter()
                .map(|row| row.iter().map(|v| v - 1.0).collect())
                .collect();
            let svg = kappa_heatmap(
                &format!("Fig. {fig}: {n} polar wheels, κ(Λ_v,aug) (4.19), heading {d}°"),
                &zm1,
                "κ(Λ_v,aug) − 1 [-], log scale",
                (lo - 1.0, hi - 1.0),
            )?;
            files.svg(&format!("fig{}_dir{d}.svg", fig.replace('.', "_")), &svg)?;
        }
        let tags: Vec<String> = dirs.iter().map(|d| ten_digits(*d)).collect();
        let sets: Vec<Vec<&[Vec<f64>]>> = zs.iter().map(|z| vec![&z[..]]).collect();
        files.csv(
            &format!("fig{}.csv", fig.replace('.', "_")),
            &["b_m", "r_m", "heading_deg", "kappa_lambda_v_aug"],
            &grid_rows(&tags, &sets),
        )?;
        let mins: Vec<(f64, f64, f64)> = zs.iter().map(|z| argmin(z)).collect();
        // The large-wheel, small-offset corner (b 0.01, r 0.1) the thesis talks about.
        let (ic_r, ic_b) = (g.len() - 1, 0);
        let corner: Vec<f64> = zs.iter().map(|z| z[ic_r][ic_b]).collect();
        let best_dir = (0..3)
            .min_by(|&i, &j| corner[i].total_cmp(&corner[j]))
            .unwrap_or(0);
        let corner_txt = corner
            .iter()
            .zip(dirs)
            .map(|(v, d)| format!("{} ({d}°)", significant(*v, 4)))
            .collect::<Vec<_>>()
            .join(", ");
        let thesis_txt = zs
            .iter()
            .zip(dirs)
            .map(|(z, d)| {
                format!(
                    "{} ({d}°)",
                    significant(z[grid_index(0.06)][grid_index(0.02)], 4)
                )
            })
            .collect::<Vec<_>>()
            .join(", ");
        let (sm, sx) = spreads[k];
        let mut computed = format!(
            "κ is largest in the corner of large wheels and small offsets: at (b 0.01, r 0.1) \
             κ = {corner_txt}. Elsewhere it is close to 1: at the thesis design (b 0.02, r 0.06) \
             {thesis_txt}; the smallest, {mn} at (b {mb}, r {mr}), is the same in every \
             direction. Spread across the three directions (max/min − 1 per cell): mean {m} %, \
             largest {x} % (three wheels {m3} %, four {m4} %, five {m5} %).",
            mn = significant(mins[0].0, 4),
            mb = ten_digits(mins[0].1),
            mr = ten_digits(mins[0].2),
            m = significant(100.0 * sm, 3),
            x = significant(100.0 * sx, 3),
            m3 = significant(100.0 * spreads[0].0, 3),
            m4 = significant(100.0 * spreads[1].0, 3),
            m5 = significant(100.0 * spreads[2].0, 3),
        );
        let mut numbers = vec![
            ("spread_mean".into(), sm),
            ("spread_max".into(), sx),
            ("kappa_corner_dir0".into(), corner[0]),
            ("kappa_corner_dir45".into(), corner[1]),
            ("kappa_corner_dir90".into(), corner[2]),
        ];
        let (verdict, why): (Verdict, String) = match n {
            3 => (
                Verdict::from_bool(best_dir == 0),
                "Directions: 0° (x), 45° and 90° (y). For three polar wheels the heading \
                 pattern repeats every 120° and is mirror-symmetric, so 90° is the same as 30°."
                    .into(),
            ),
            4 => {
                let i09 = grid_index(0.09);
                let v09 = zs[1][i09][0];
                let same_0_90 = max_relative_deviation(&zs[0..1], &zs[2..3]);
                let _ = write!(
                    computed,
                    " At r 0.09 m and the smallest offset (0.01 m) in the π/4 direction κ = {v} \
                     (0° and 90°: {v0}). 0° and 90° agree everywhere to {s}.",
                    v = significant(v09, 4),
                    v0 = significant(zs[0][i09][0], 4),
                    s = deviation(same_0_90),
                );
                numbers.push(("kappa_b001_r009_dir45".into(), v09));
                (
                    Verdict::from_bool(
                        best_dir == 1
                            && (v09 - claims::FIG4_8_KAPPA_R009).abs() < claims::FIG4_8_READ_OFF,
                    ),
                    format!(
                        "The π/4 direction is by far the best for large wheels and small offsets, \
                         as claimed; its value at r 0.09 m is {v} rather than the 1.2 read off \
                         the thesis's plot. For four polar wheels 0° and 90° are the same \
                         direction by symmetry, so the \"two different directions\" are one.",
                        v = significant(v09, 3)
                    ),
                )
            }
            _ => (
                Verdict::from_bool(best_dir == 0 && least),
                "Spread = how much κ changes between the three directions, averaged over the \
                 grid: five wheels vary least, as claimed."
                    .into(),
            ),
        };
        entries.push(
            claim
                .entry(files.take(), computed, verdict)
                .with_why(why)
                .with_numbers(numbers),
        );
    }
    Ok(entries)
}

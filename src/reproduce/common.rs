//! What the analyses share: the files of an entry, the b-r grid of Table 4.1,
//! condition numbers of the library's matrices, series statistics, CSV rows.

use super::*;

/// Collects the files written for one entry.
pub(super) struct Files<'a> {
    pub(super) dir: &'a Path,
    pub(super) names: Vec<String>,
}

impl<'a> Files<'a> {
    pub(super) fn new(dir: &'a Path) -> Self {
        Files {
            dir,
            names: Vec::new(),
        }
    }

    pub(super) fn svg(&mut self, name: &str, svg: &str) -> Result<()> {
        ensure!(svg.starts_with("<svg"), "{name}: not an SVG document");
        write_atomic(&self.dir.join(name), svg.as_bytes())?;
        self.names.push(name.to_string());
        Ok(())
    }

    pub(super) fn csv(&mut self, name: &str, header: &[&str], rows: &[Vec<String>]) -> Result<()> {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(header)?;
        for row in rows {
            ensure!(row.len() == header.len(), "{name}: ragged row");
            w.write_record(row)?;
        }
        let text = crate::io::finish_csv(w)?;
        write_atomic(&self.dir.join(name), text.as_bytes())?;
        self.names.push(name.to_string());
        Ok(())
    }

    /// `<stem>.svg`, the ellipses `items` drawn by [`plot::ellipses`] with
    /// `labels` (title, x axis, y axis), and `<stem>.csv`, their `rows`
    /// under `header`.
    pub(super) fn ellipses(
        &mut self,
        stem: &str,
        labels: [&str; 3],
        items: &[(String, [f64; 2], crate::kinematics::Ellipse)],
        header: &[&str],
        rows: &[Vec<String>],
    ) -> Result<()> {
        let [title, x_label, y_label] = labels;
        let svg = plot::ellipses(title, items, x_label, y_label)?;
        self.svg(&format!("{stem}.svg"), &svg)?;
        self.csv(&format!("{stem}.csv"), header, rows)
    }

    pub(super) fn take(&mut self) -> Vec<String> {
        std::mem::take(&mut self.names)
    }
}

/// The `b` (or `r`) grid of Table 4.1: 0.01 to 0.1 m in steps of 0.005 m.
pub(super) fn offset_radius_grid() -> Vec<f64> {
    (0..=18).map(|k| (10.0 + 5.0 * k as f64) / 1000.0).collect()
}

/// `f(b, r)` over the grid, `z[ir][ib]` (rows: r, columns: b), in parallel.
pub(super) fn grid_map(f: impl Fn(f64, f64) -> f64 + Sync) -> Grid {
    let g = offset_radius_grid();
    g.par_iter()
        .map(|&r| g.iter().map(|&b| f(b, r)).collect())
        .collect()
}

/// `p` with offset `b` and wheel radius `r` [m]: one cell of the grid.
pub(super) fn with_offset_radius(p: &CasterParams, b: f64, r: f64) -> CasterParams {
    CasterParams { b, r, ..*p }
}

/// The smallest of `values` (`+inf` when there are none; NaN is skipped).
pub(super) fn min_of(values: impl IntoIterator<Item = f64>) -> f64 {
    values.into_iter().fold(f64::INFINITY, f64::min)
}

/// The largest of `values` (`-inf` when there are none; NaN is skipped).
pub(super) fn max_of(values: impl IntoIterator<Item = f64>) -> f64 {
    values.into_iter().fold(f64::NEG_INFINITY, f64::max)
}

/// `(smallest, largest)` of `values`, as [`min_of`] and [`max_of`].
pub(super) fn range_of(values: impl IntoIterator<Item = f64>) -> (f64, f64) {
    values
        .into_iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        })
}

/// Relative spread `max / min - 1` of `values`.
pub(super) fn spread(values: impl IntoIterator<Item = f64>) -> f64 {
    let (lo, hi) = range_of(values);
    hi / lo - 1.0
}

/// A grid `z[ir][ib]` over [`offset_radius_grid`] (rows: r, columns: b).
pub(super) type Grid = Vec<Vec<f64>>;

/// `(smallest, largest)` finite value of a grid `z[ir][ib]`.
pub(super) fn min_max(z: &[Vec<f64>]) -> (f64, f64) {
    range_of(z.iter().flatten().copied().filter(|v| v.is_finite()))
}

/// `(smallest, largest)` finite value over several grids.
pub(super) fn grids_range<'a>(zs: impl IntoIterator<Item = &'a Grid>) -> (f64, f64) {
    zs.into_iter()
        .map(|z| min_max(z))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (c, d)| {
            (a.min(c), b.max(d))
        })
}

/// Value and `(b, r)` of the smallest cell.
pub(super) fn argmin(z: &[Vec<f64>]) -> (f64, f64, f64) {
    let g = offset_radius_grid();
    let mut best = (f64::INFINITY, 0.0, 0.0);
    for (ir, row) in z.iter().enumerate() {
        for (ib, &v) in row.iter().enumerate() {
            if v < best.0 {
                best = (v, g[ib], g[ir]);
            }
        }
    }
    best
}

/// Index of a grid value.
pub(super) fn grid_index(v: f64) -> usize {
    offset_radius_grid()
        .iter()
        .position(|&g| (g - v).abs() < 1e-9)
        .expect("value on the grid")
}

/// The largest value of a series `(x, value)`.
pub(super) fn series_max(s: &[(f64, f64)]) -> f64 {
    max_of(s.iter().map(|p| p.1))
}

/// The smallest value of a series `(x, value)`.
pub(super) fn series_min(s: &[(f64, f64)]) -> f64 {
    min_of(s.iter().map(|p| p.1))
}

pub(super) fn series_mean(s: &[(f64, f64)]) -> f64 {
    s.iter().map(|p| p.1).sum::<f64>() / s.len() as f64
}

/// Angle (rad) of the largest (or smallest) value of a polar series.
pub(super) fn series_arg(s: &[(f64, f64)], largest: bool) -> f64 {
    let mut best = s[0];
    for &p in s {
        if (largest && p.1 > best.1) || (!largest && p.1 < best.1) {
            best = p;
        }
    }
    best.0
}

/// kappa of the 3x3 wheel Jacobian (3.9) (independent of `beta`; the same
/// singular values as (3.5)).
pub(super) fn kappa_bj(p: &CasterParams, phi: f64) -> f64 {
    let j = kinematics::jacobian_b(p, 0.0, phi);
    kinematics::condition_number(&DMatrix::from_column_slice(3, 3, j.as_slice()))
}

/// kappa of the single-wheel forward kinematics `J_RPI` (3.17), 3x2 (the
/// same as that of the actuated inverse (3.11)).
pub(super) fn kappa_rpi(p: &CasterParams, phi: f64) -> f64 {
    let j = kinematics::right_pseudo_inverse(p, 0.0, phi);
    kinematics::condition_number(&DMatrix::from_column_slice(3, 2, j.as_slice()))
}

/// kappa of the base's forward kinematics `J_LPI` (3.15).
pub(super) fn kappa_lpi(p: &CasterParams, betas: &[f64], phis: &[f64]) -> f64 {
    kinematics::left_pseudo_inverse(p, betas, phis)
        .map_or(f64::INFINITY, |j| kinematics::condition_number(&j))
}

pub(super) fn heading(betas: &[f64], a: f64) -> Vec<f64> {
    betas.iter().map(|b| a - b).collect()
}

/// kappa(Lambda_v) of one wheel at steering angle `phi` (4.13).
pub(super) fn kappa_lv(p: &CasterParams, phi: f64) -> f64 {
    Sym2::from_matrix(&opspace::lambda_v(p, 0.0, phi)).kappa()
}

/// kappa(Lambda_v,aug) (4.19).
pub(super) fn kappa_lv_aug(p: &CasterParams, betas: &[f64], phis: &[f64]) -> f64 {
    Sym2::from_matrix(&opspace::lambda_v_aug(p, betas, phis)).kappa()
}

/// `(angle, kappa_k)` of the default objective (translational, heading,
/// 360 samples) for wheels at `betas`.
pub(super) fn heading_cnpp(p: &CasterParams, betas: &[f64]) -> Vec<(f64, f64)> {
    let cfg = ObjectiveConfig::default();
    let mut ws = Workspace::new(cfg.samples);
    objective::evaluate(p, betas, &cfg, &mut ws);
    ws.kappas()
        .iter()
        .enumerate()
        .map(|(k, &v)| (cfg.angle(k), v))
        .collect()
}

pub(super) fn angles_deg(step: f64) -> Vec<f64> {
    let n = (360.0 / step).round() as usize;
    (0..n).map(|k| (k as f64 * step).to_radians()).collect()
}

/// `kappa(p, phi)` over the b-r grid (the thesis design otherwise) at each
/// steering angle of [`STEER_DEG`]; with `mirrored`, at 180° minus each.
pub(super) fn steering_grids(
    kappa: impl Fn(&CasterParams, f64) -> f64 + Sync,
    mirrored: bool,
) -> Vec<Grid> {
    let p0 = CasterParams::thesis();
    STEER_DEG
        .iter()
        .map(|d| {
            let phi = if mirrored {
                PI - d.to_radians()
            } else {
                d.to_radians()
            };
            grid_map(|b, r| kappa(&with_offset_radius(&p0, b, r), phi))
        })
        .collect()
}

/// The largest `|a / b - 1|` over corresponding cells of two sets of grids.
pub(super) fn max_relative_deviation(a: &[Grid], b: &[Grid]) -> f64 {
    max_of(a.iter().zip(b).flat_map(|(za, zb)| {
        za.iter()
            .flatten()
            .zip(zb.iter().flatten())
            .map(|(x, y)| (x / y - 1.0).abs())
    }))
}

/// A condition number of one wheel of a design at steering angle `phi`.
pub(super) type KappaOf = fn(&CasterParams, f64) -> f64;

/// An h-sweep figure (Figs. 3.4, 4.4): condition numbers over the base
/// radius h from 0.2 to 0.4 m in steps of 5 mm, one series per steering
/// angle of [`STEER_DEG`], the thesis design otherwise.
pub(super) struct HSweep<'a> {
    /// File stem: `<stem>.svg` (the first κ against h) and `<stem>.csv`.
    pub(super) stem: &'a str,
    /// Figure title.
    pub(super) title: &'a str,
    /// y axis label (the first κ).
    pub(super) y_label: &'a str,
    /// The condition numbers `κ(p, phi)`, each with its CSV column name
    /// (after `phi_deg`, `h_m`).
    pub(super) kappas: &'a [(&'a str, KappaOf)],
}

impl HSweep<'_> {
    /// The values of h [m].
    pub(super) fn radii() -> Vec<f64> {
        (0..=40)
            .map(|k| (200.0 + 5.0 * k as f64) / 1000.0)
            .collect()
    }

    /// Writes the figure and its CSV; returns, per κ, the largest relative
    /// variation `max / min - 1` across h at any of the angles.
    pub(super) fn write(&self, files: &mut Files<'_>) -> Result<Vec<f64>> {
        let p0 = CasterParams::thesis();
        let hs = Self::radii();
        let mut series: Vec<Series> = Vec::new();
        let mut rows = Vec::new();
        let mut variation = vec![0.0_f64; self.kappas.len()];
        for &d in &STEER_DEG {
            let phi = d.to_radians();
            let values: Vec<Vec<f64>> = hs
                .iter()
                .map(|&h| {
                    let p = CasterParams { h, ..p0 };
                    self.kappas.iter().map(|(_, k)| k(&p, phi)).collect()
                })
                .collect();
            for (&h, ks) in hs.iter().zip(&values) {
                let mut row = vec![ten_digits(d), ten_digits(h)];
                row.extend(ks.iter().map(|&k| ten_digits(k)));
                rows.push(row);
            }
            for (j, v) in variation.iter_mut().enumerate() {
                *v = v.max(spread(values.iter().map(|ks| ks[j])));
            }
            let pts = hs.iter().zip(&values).map(|(&h, ks)| (h, ks[0])).collect();
            series.push((format!("φ = {d}°"), pts));
        }
        let svg = plot::lines(
            self.title,
            "base radius h [m]",
            self.y_label,
            &series,
            &LineOpts {
                markers: true,
                ..LineOpts::default()
            },
        )?;
        files.svg(&format!("{}.svg", self.stem), &svg)?;
        let mut header = vec!["phi_deg", "h_m"];
        header.extend(self.kappas.iter().map(|(name, _)| *name));
        files.csv(&format!("{}.csv", self.stem), &header, &rows)?;
        Ok(variation)
    }
}

/// Writes the condition number polar plot of `series` (`(angle [rad], κ)`
/// per curve; polar angle named by `angle_label`, κ clipped at `clip` if
/// given) as the file `name`.
pub(super) fn cnpp_figure(
    files: &mut Files<'_>,
    name: &str,
    title: &str,
    series: &[Series],
    clip: Option<f64>,
    angle_label: &str,
) -> Result<()> {
    files.svg(name, &plot::cnpp(title, series, clip, angle_label)?)
}

/// One heatmap of κ per grid of `zs`, the grid `zs[i]` belonging to angle
/// `degs[i]`, all sharing the colour range `range`; `name(d)` gives the
/// figure's title and file name.
pub(super) fn angle_heatmaps(
    files: &mut Files<'_>,
    degs: &[f64],
    zs: &[Grid],
    z_label: &str,
    range: (f64, f64),
    name: impl Fn(f64) -> (String, String),
) -> Result<()> {
    for (z, &d) in zs.iter().zip(degs) {
        let (title, file) = name(d);
        files.svg(&file, &kappa_heatmap(&title, z, z_label, range)?)?;
    }
    Ok(())
}

pub(super) fn kappa_heatmap(
    title: &str,
    z: &[Vec<f64>],
    z_label: &str,
    range: (f64, f64),
) -> Result<String> {
    let g = offset_radius_grid();
    plot::heatmap(&Heatmap {
        title,
        x_label: "offset b [m]",
        y_label: "wheel radius r [m]",
        xs: &g,
        ys: &g,
        z,
        z_label,
        mask: None,
        log_z: true,
        z_range: Some(range),
        best: None,
        mask_labels: None,
    })
}

/// Long-format rows `b, r, <tag>, values...` of several grids.
pub(super) fn grid_rows(tags: &[String], grids: &[Vec<&[Vec<f64>]>]) -> Vec<Vec<String>> {
    let g = offset_radius_grid();
    let mut rows = Vec::new();
    for (tag, set) in tags.iter().zip(grids) {
        for (ir, &r) in g.iter().enumerate() {
            for (ib, &b) in g.iter().enumerate() {
                let mut row = vec![ten_digits(b), ten_digits(r), tag.clone()];
                row.extend(set.iter().map(|z| ten_digits(z[ir][ib])));
                rows.push(row);
            }
        }
    }
    rows
}

pub(super) fn polar_rows(names: &[String], series: &[Vec<(f64, f64)>]) -> Vec<Vec<String>> {
    let mut rows = Vec::new();
    for (name, s) in names.iter().zip(series) {
        for &(a, k) in s {
            rows.push(vec![
                name.clone(),
                ten_digits(a.to_degrees()),
                ten_digits(k),
            ]);
        }
    }
    rows
}

/// The columns of [`ellipse_row`]: label, centre, semi-axes, aspect ratio,
/// major-axis direction, then the `extra` column.
pub(super) fn ellipse_columns(extra: &str) -> [&str; 8] {
    [
        "label",
        "centre_x",
        "centre_y",
        "semi_major",
        "semi_minor",
        "aspect",
        "major_axis_deg",
        extra,
    ]
}

pub(super) fn ellipse_row(
    label: &str,
    centre: [f64; 2],
    e: &Ellipse,
    extra: &[f64],
) -> Vec<String> {
    let mut row = vec![
        label.to_string(),
        ten_digits(centre[0]),
        ten_digits(centre[1]),
        ten_digits(e.lengths[0]),
        ten_digits(e.lengths[1]),
        ten_digits(e.aspect()),
        ten_digits(e.axes[0][1].atan2(e.axes[0][0]).to_degrees()),
    ];
    row.extend(extra.iter().map(|&v| ten_digits(v)));
    row
}

/// Major-axis direction in degrees, folded into (-90, 90].
pub(super) fn major_deg(e: &Ellipse) -> f64 {
    let mut d = e.axes[0][1].atan2(e.axes[0][0]).to_degrees();
    while d <= -90.0 + 1e-9 {
        d += 180.0;
    }
    while d > 90.0 + 1e-9 {
        d -= 180.0;
    }
    if d.abs() < 1e-9 { 0.0 } else { d }
}

pub(super) const STEER_DEG: [f64; 4] = [0.0, 30.0, 60.0, 90.0];

pub(super) fn cnpp_stats(s: &[(f64, f64)], digits: usize) -> String {
    format!(
        "max {} at {}, min {} at {}, mean {}",
        significant(series_max(s), digits),
        degrees(series_arg(s, true)),
        significant(series_min(s), digits),
        degrees(series_arg(s, false)),
        significant(series_mean(s), digits)
    )
}

//! The thesis's figures and tables recomputed (`isocaster reproduce`).
//!
//! [`reproduce`] recomputes every analysis of thesis chapters 3 and 4 and
//! Appendix A that the library can express, writes each one as an SVG plot
//! plus the CSV data behind it into one directory, and writes a
//! `README.md` there with one entry per figure or table: the thesis's claim,
//! what isocaster computes (with numbers), a verdict (agree / differ) and,
//! where they differ, why. The same entries come back as a [`Report`], so
//! the command line and the tests can use them.
//!
//! Conventions (SPEC 1, 2): wheel `i` (numbered from 1) sits at
//! `beta_i = 2 pi (i - 1) / N`; "heading" steering is pure translation in
//! direction `a` with every wheel rolling the same way, `phi_i = a - beta_i`;
//! "common" steering is `phi_i = a` for every wheel. The design is
//! [`CasterParams::thesis`] (b 0.02, r 0.06, h 0.325, t 0.03, w 0.1 m,
//! m 1 / 3 / 50 kg) unless an entry says otherwise. Grids over `b` and `r`
//! cover Table 4.1's 0.01–0.1 m in steps of 0.005 m (19 x 19 cells).
//!
//! Which Jacobian the kinematic figures use (the thesis is ambiguous,
//! see the Fig. 3.3 entry): Figs. 3.3 and 3.4 take the 3x3 wheel Jacobian
//! (3.9) (the same singular values as (3.5)), which is what reproduces the
//! thesis's prose; the forward-kinematics pseudo-inverses (3.17) for one
//! wheel and (3.15) for several are given beside it in the CSV files and are
//! what Figs. 3.6, 3.7 and 3.10 use.
//!
//! The run is deterministic and takes well under a second of computing;
//! the grids are evaluated in parallel with rayon.

use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, ensure};
use nalgebra::{DMatrix, Matrix2};
use rayon::prelude::*;
use serde::Serialize;

use crate::io::write_atomic;
use crate::kinematics::{self, Ellipse};
use crate::model::{self, CasterParams};
use crate::objective::{self, ObjectiveConfig, Workspace};
use crate::opspace::{self, Sym2};
use crate::report::format::{degrees, deviation, significant, ten_digits};
use crate::report::plot::{self, Heatmap, LineOpts, Panel, Series};
use crate::simulate::{self, Simulation, SimulationSpec};
use crate::sizing;
use crate::spec;

/// Whether isocaster's numbers support the thesis's claim.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    /// The claim holds for the recomputed numbers.
    Agree,
    /// The claim does not hold (or holds only in part); [`Entry::why`] says why.
    Differ,
}

impl Verdict {
    /// `"agree"` or `"differ"`.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Verdict::Agree => "agree",
            Verdict::Differ => "differ",
        }
    }

    fn from_bool(ok: bool) -> Self {
        if ok { Verdict::Agree } else { Verdict::Differ }
    }
}

/// One figure or table of the thesis, recomputed.
#[derive(Clone, Debug, Serialize)]
pub struct Entry {
    /// The thesis's label: `"Fig. 3.3"`, `"Figs. 3.11–3.12"`, `"Table 4.1"`,
    /// `"Appendix A"`.
    pub id: String,
    /// What the figure shows.
    pub title: String,
    /// Files written for it, relative to the output directory (SVG first).
    pub files: Vec<String>,
    /// The thesis's claim, quoted or closely paraphrased.
    pub claim: String,
    /// What isocaster computes, with numbers (Markdown).
    pub computed: String,
    /// Agree or differ.
    pub verdict: Verdict,
    /// Why they differ, or a caveat (Markdown; may be empty).
    pub why: String,
    /// Key numbers by name, for tests and tools.
    pub numbers: Vec<(String, f64)>,
    /// Extra Markdown placed after the entry (tables).
    pub extra: String,
}

impl Entry {
    /// A key number by name.
    #[must_use]
    pub fn number(&self, name: &str) -> Option<f64> {
        self.numbers
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| *v)
    }
}

/// Everything [`reproduce`] wrote.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    /// The output directory.
    pub out: PathBuf,
    /// The README written there.
    pub readme: PathBuf,
    /// One entry per figure or table, in thesis order.
    pub entries: Vec<Entry>,
}

impl Report {
    /// The entry with this id (`"Fig. 4.15"`).
    #[must_use]
    pub fn entry(&self, id: &str) -> Option<&Entry> {
        self.entries.iter().find(|e| e.id == id)
    }

    /// Every file written, README first, relative to [`Report::out`].
    #[must_use]
    pub fn files(&self) -> Vec<String> {
        let mut v = vec!["README.md".to_string()];
        for e in &self.entries {
            v.extend(e.files.iter().cloned());
        }
        v
    }

    /// Number of entries that agree and that differ.
    #[must_use]
    pub fn tally(&self) -> (usize, usize) {
        let agree = self
            .entries
            .iter()
            .filter(|e| e.verdict == Verdict::Agree)
            .count();
        (agree, self.entries.len() - agree)
    }
}

/// Recomputes the thesis's figures and tables into `out` (created if
/// needed): for every analysis an SVG plot and the CSV data behind it, and
/// `out/README.md` with one entry per figure or table. `progress` is called
/// with a short line before each analysis.
///
/// # Errors
/// If a file cannot be written or a plot cannot be drawn.
pub fn reproduce(out: &Path, progress: &dyn Fn(&str)) -> Result<Report> {
    std::fs::create_dir_all(out)
        .with_context(|| format!("cannot create directory {}", out.display()))?;
    type Analysis = fn(&Path) -> Result<Vec<Entry>>;
    let steps: [(&str, Analysis); 17] = [
        (
            "Fig. 3.3: single-wheel kinematic condition number over b, r",
            fig3_3,
        ),
        ("Fig. 3.4: effect of the base radius h (kinematics)", fig3_4),
        ("Fig. 3.6: three, four and five wheels (kinematics)", fig3_6),
        ("Fig. 3.7: single-wheel velocity ellipses", fig3_7),
        ("Fig. 3.9: two-link manipulator kinematic CNPP", fig3_9),
        ("Fig. 3.10: kinematic CNPP of 1, 3, 4 wheels", fig3_10),
        ("Figs. 3.11-3.16: four-wheel simulations", figs3_11_16),
        ("Fig. 4.3: single-wheel kappa(Lambda_v) over b, r", fig4_3),
        ("Fig. 4.4: effect of the base radius h (dynamics)", fig4_4),
        (
            "Figs. 4.6, 4.8, 4.10: kappa(Lambda_v,aug) of 3, 4, 5 wheels",
            figs4_6_8_10,
        ),
        ("Figs. 4.12-4.14: inertia ellipses", figs4_12_14),
        ("Fig. 4.15: CNPP of two to seven wheels", fig4_15),
        ("Figs. 4.16, 4.17: four wheels", figs4_16_17),
        ("Figs. 4.18, 4.19: effect of b and m3", figs4_18_19),
        ("Fig. 4.21: two-link manipulator dynamic CNPP", fig4_21),
        ("Table 4.1: parameter ranges", table4_1),
        ("Appendix A: motor sizing", appendix_a),
    ];
    let mut entries = Vec::new();
    for (label, f) in steps {
        progress(label);
        entries.extend(f(out).with_context(|| format!("reproduce {label}"))?);
    }
    entries.sort_by_key(|e| order_key(&e.id));
    let readme = out.join("README.md");
    write_atomic(&readme, readme_text(&entries).as_bytes())?;
    Ok(Report {
        out: out.to_path_buf(),
        readme,
        entries,
    })
}

/// Sort key of an entry id: chapter and figure number; tables and the
/// appendix after the figures of their chapter.
fn order_key(id: &str) -> (u32, u32, u32) {
    let digits: String = id
        .chars()
        .skip_while(|c| !c.is_ascii_digit())
        .take_while(|c| c.is_ascii_digit() || *c == '.')
        .collect();
    let mut it = digits.split('.').filter_map(|s| s.parse::<u32>().ok());
    let ch = it.next().unwrap_or(99);
    let fig = it.next().unwrap_or(0);
    let kind = if id.starts_with("Table") { 1 } else { 0 };
    if id.starts_with("Appendix") {
        (100, 0, 0)
    } else {
        (ch, kind, fig)
    }
}

// ---------------------------------------------------------------------------
// Files, formatting
// ---------------------------------------------------------------------------

/// Collects the files written for one entry.
struct Files<'a> {
    dir: &'a Path,
    names: Vec<String>,
}

impl<'a> Files<'a> {
    fn new(dir: &'a Path) -> Self {
        Files {
            dir,
            names: Vec::new(),
        }
    }

    fn svg(&mut self, name: &str, svg: &str) -> Result<()> {
        ensure!(svg.starts_with("<svg"), "{name}: not an SVG document");
        write_atomic(&self.dir.join(name), svg.as_bytes())?;
        self.names.push(name.to_string());
        Ok(())
    }

    fn csv(&mut self, name: &str, header: &[&str], rows: &[Vec<String>]) -> Result<()> {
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

    fn take(&mut self) -> Vec<String> {
        std::mem::take(&mut self.names)
    }
}

/// The `b` (or `r`) grid of Table 4.1: 0.01 to 0.1 m in steps of 0.005 m.
fn br_grid() -> Vec<f64> {
    (0..=18).map(|k| (10.0 + 5.0 * k as f64) / 1000.0).collect()
}

/// `f(b, r)` over the grid, `z[ir][ib]` (rows: r, columns: b), in parallel.
fn grid_map(f: impl Fn(f64, f64) -> f64 + Sync) -> Vec<Vec<f64>> {
    let g = br_grid();
    g.par_iter()
        .map(|&r| g.iter().map(|&b| f(b, r)).collect())
        .collect()
}

fn with_br(p: &CasterParams, b: f64, r: f64) -> CasterParams {
    CasterParams { b, r, ..*p }
}

fn min_max(z: &[Vec<f64>]) -> (f64, f64) {
    z.iter()
        .flatten()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        })
}

/// Value and `(b, r)` of the smallest cell.
fn argmin(z: &[Vec<f64>]) -> (f64, f64, f64) {
    let g = br_grid();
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
fn gi(v: f64) -> usize {
    br_grid()
        .iter()
        .position(|&g| (g - v).abs() < 1e-9)
        .expect("value on the grid")
}

fn series_max(s: &[(f64, f64)]) -> f64 {
    s.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max)
}

fn series_min(s: &[(f64, f64)]) -> f64 {
    s.iter().map(|p| p.1).fold(f64::INFINITY, f64::min)
}

fn series_mean(s: &[(f64, f64)]) -> f64 {
    s.iter().map(|p| p.1).sum::<f64>() / s.len() as f64
}

/// Angle (rad) of the largest (or smallest) value of a polar series.
fn series_arg(s: &[(f64, f64)], largest: bool) -> f64 {
    let mut best = s[0];
    for &p in s {
        if (largest && p.1 > best.1) || (!largest && p.1 < best.1) {
            best = p;
        }
    }
    best.0
}

// ---------------------------------------------------------------------------
// Condition numbers
// ---------------------------------------------------------------------------

/// kappa of the 3x3 wheel Jacobian (3.9) (independent of `beta`; the same
/// singular values as (3.5)).
fn kappa_bj(p: &CasterParams, phi: f64) -> f64 {
    let j = kinematics::jacobian_b(p, 0.0, phi);
    kinematics::condition_number(&DMatrix::from_column_slice(3, 3, j.as_slice()))
}

/// kappa of the single-wheel forward kinematics `J_RPI` (3.17), 3x2 (the
/// same as that of the actuated inverse (3.11)).
fn kappa_rpi(p: &CasterParams, phi: f64) -> f64 {
    let j = kinematics::right_pseudo_inverse(p, 0.0, phi);
    kinematics::condition_number(&DMatrix::from_column_slice(3, 2, j.as_slice()))
}

/// kappa of the base's forward kinematics `J_LPI` (3.15).
fn kappa_lpi(p: &CasterParams, betas: &[f64], phis: &[f64]) -> f64 {
    kinematics::left_pseudo_inverse(p, betas, phis)
        .map_or(f64::INFINITY, |j| kinematics::condition_number(&j))
}

fn heading(betas: &[f64], a: f64) -> Vec<f64> {
    betas.iter().map(|b| a - b).collect()
}

/// kappa(Lambda_v) of one wheel at steering angle `phi` (4.13).
fn kappa_lv(p: &CasterParams, phi: f64) -> f64 {
    Sym2::from_matrix(&opspace::lambda_v(p, 0.0, phi)).kappa()
}

/// kappa(Lambda_v,aug) (4.19).
fn kappa_lv_aug(p: &CasterParams, betas: &[f64], phis: &[f64]) -> f64 {
    Sym2::from_matrix(&opspace::lambda_v_aug(p, betas, phis)).kappa()
}

/// `(angle, kappa_k)` of the default objective (translational, heading,
/// 360 samples) for wheels at `betas`.
fn heading_cnpp(p: &CasterParams, betas: &[f64]) -> Vec<(f64, f64)> {
    let cfg = ObjectiveConfig::default();
    let mut ws = Workspace::new(cfg.samples);
    objective::evaluate(p, betas, &cfg, &mut ws);
    ws.kappas()
        .iter()
        .enumerate()
        .map(|(k, &v)| (cfg.angle(k), v))
        .collect()
}

fn angles_deg(step: f64) -> Vec<f64> {
    let n = (360.0 / step).round() as usize;
    (0..n).map(|k| (k as f64 * step).to_radians()).collect()
}

// ---------------------------------------------------------------------------
// Plot helpers
// ---------------------------------------------------------------------------

fn kappa_heatmap(title: &str, z: &[Vec<f64>], z_label: &str, range: (f64, f64)) -> Result<String> {
    let g = br_grid();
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
    })
}

/// Long-format rows `b, r, <tag>, values...` of several grids.
fn grid_rows(tags: &[String], grids: &[Vec<&[Vec<f64>]>]) -> Vec<Vec<String>> {
    let g = br_grid();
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

fn polar_rows(names: &[String], series: &[Vec<(f64, f64)>]) -> Vec<Vec<String>> {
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

fn ellipse_row(label: &str, centre: [f64; 2], e: &Ellipse, extra: &[f64]) -> Vec<String> {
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
fn major_deg(e: &Ellipse) -> f64 {
    let mut d = e.axes[0][1].atan2(e.axes[0][0]).to_degrees();
    while d <= -90.0 + 1e-9 {
        d += 180.0;
    }
    while d > 90.0 + 1e-9 {
        d -= 180.0;
    }
    if d.abs() < 1e-9 { 0.0 } else { d }
}

// ---------------------------------------------------------------------------
// Chapter 3: kinematics
// ---------------------------------------------------------------------------

const STEER_DEG: [f64; 4] = [0.0, 30.0, 60.0, 90.0];

fn fig3_3(out: &Path) -> Result<Vec<Entry>> {
    let p0 = CasterParams::thesis();
    let mut files = Files::new(out);
    let mut bj = Vec::new();
    let mut rpi = Vec::new();
    let mut bj_mirror = Vec::new();
    for &d in &STEER_DEG {
        let phi = d.to_radians();
        bj.push(grid_map(|b, r| kappa_bj(&with_br(&p0, b, r), phi)));
        rpi.push(grid_map(|b, r| kappa_rpi(&with_br(&p0, b, r), phi)));
        bj_mirror.push(grid_map(|b, r| kappa_bj(&with_br(&p0, b, r), PI - phi)));
    }
    let range_of = |zs: &[Vec<Vec<f64>>]| {
        zs.iter()
            .map(|z| min_max(z))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (c, d)| {
                (a.min(c), b.max(d))
            })
    };
    let (bj_lo, bj_hi) = range_of(&bj);
    let (rpi_lo, rpi_hi) = range_of(&rpi);
    for (i, &d) in STEER_DEG.iter().enumerate() {
        let svg = kappa_heatmap(
            &format!("Fig. 3.3: single wheel, κ of the Jacobian (3.9), φ = {d}°"),
            &bj[i],
            "κ(ᴮJ) (3.9) [-]",
            (bj_lo, bj_hi),
        )?;
        files.svg(&format!("fig3_3_phi{d}.svg"), &svg)?;
    }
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
    let g = br_grid();
    let i02 = gi(0.02);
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
    let mut mirror: f64 = 0.0;
    for ir in 0..g.len() {
        for ib in 0..g.len() {
            let vals: Vec<f64> = bj.iter().map(|z| z[ir][ib]).collect();
            let lo = vals.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            steer_var = steer_var.max(hi / lo - 1.0);
            for i in 0..4 {
                mirror = mirror.max((bj[i][ir][ib] / bj_mirror[i][ir][ib] - 1.0).abs());
            }
        }
    }
    let (ib, ir) = (gi(0.02), gi(0.06));
    let at = |zs: &[Vec<Vec<f64>>], i: usize| zs[i][ir][ib];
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
    let agree = edge_min > good_max && steer_var < 0.15;
    Ok(vec![Entry {
        id: "Fig. 3.3".into(),
        title: "Condition number of the single wheel Jacobian over b and r at four steering angles"
            .into(),
        files: files.take(),
        claim: "\"the condition number of the single wheel Jacobian varies with design parameters \
                wheel radius and offset but varies slightly with steering angle. The pattern of \
                the plot of condition number between 0° and 90° is exactly the same as that of \
                between 90° and 180°. [...] sensitive only [in] two regions [...] small wheel \
                radius (less than 0.02m) and entire offset, and [...] small offset (less than \
                0.02m) and entire wheel radius. The good region [...] is b ≥ 0.02 (m) and r ≥ \
                0.02 (m).\" (the thesis names \"the Jacobian matrix in (3.15)\")"
            .into(),
        computed,
        verdict: Verdict::from_bool(agree),
        why: format!(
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
        ),
        numbers: vec![
            ("kappa_3_9_thesis_phi0".into(), at(&bj, 0)),
            ("kappa_3_9_thesis_phi90".into(), at(&bj, 3)),
            ("kappa_3_9_edge_min".into(), edge_min),
            ("kappa_3_9_good_max".into(), good_max),
            ("kappa_rpi_thesis_phi0".into(), at(&rpi, 0)),
            ("steering_variation".into(), steer_var),
            ("mirror_deviation".into(), mirror),
        ],
        extra: String::new(),
    }])
}

fn fig3_4(out: &Path) -> Result<Vec<Entry>> {
    let p0 = CasterParams::thesis();
    let hs: Vec<f64> = (0..=40)
        .map(|k| (200.0 + 5.0 * k as f64) / 1000.0)
        .collect();
    let mut files = Files::new(out);
    let mut series: Vec<Series> = Vec::new();
    let mut rows = Vec::new();
    let mut var_bj: f64 = 0.0;
    let mut var_rpi: f64 = 0.0;
    for &d in &STEER_DEG {
        let phi = d.to_radians();
        let mut pts = Vec::new();
        let mut rp = Vec::new();
        for &h in &hs {
            let p = CasterParams { h, ..p0 };
            let (kb, kr) = (kappa_bj(&p, phi), kappa_rpi(&p, phi));
            pts.push((h, kb));
            rp.push(kr);
            rows.push(vec![
                ten_digits(d),
                ten_digits(h),
                ten_digits(kb),
                ten_digits(kr),
            ]);
        }
        var_bj = var_bj.max(series_max(&pts) / series_min(&pts) - 1.0);
        let lo = rp.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = rp.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        var_rpi = var_rpi.max(hi / lo - 1.0);
        series.push((format!("φ = {d}°"), pts));
    }
    let at = |h: f64| kappa_bj(&CasterParams { h, ..p0 }, 0.0);
    let svg = plot::lines(
        "Fig. 3.4: effect of h on κ of the wheel Jacobian (3.9)",
        "base radius h [m]",
        "κ(ᴮJ) (3.9) [-]",
        &series,
        &LineOpts {
            markers: true,
            ..LineOpts::default()
        },
    )?;
    files.svg("fig3_4.svg", &svg)?;
    files.csv(
        "fig3_4.csv",
        &["phi_deg", "h_m", "kappa_jacobian_3_9", "kappa_rpi_3_17"],
        &rows,
    )?;
    Ok(vec![Entry {
        id: "Fig. 3.4".into(),
        title: "Effect of the base radius h (0.2–0.4 m) on the kinematic condition number".into(),
        files: files.take(),
        claim: "\"the condition number of the wheel Jacobian does not vary much when the radius \
                of the mobile robot varies.\""
            .into(),
        computed: format!(
            "At b 0.02, r 0.06 m, κ of (3.9) goes from {a} (h 0.2) to {b} (h 0.4) at φ = 0; \
             across h ∈ [0.2, 0.4] m it changes by at most {v} % at any of φ = 0, 30, 60, 90°. \
             κ(J_RPI) (3.17) changes by at most {vr} %.",
            a = significant(at(0.2), 4),
            b = significant(at(0.4), 4),
            v = significant(100.0 * var_bj, 2),
            vr = significant(100.0 * var_rpi, 2),
        ),
        verdict: Verdict::from_bool(var_bj < 0.25),
        why: String::new(),
        numbers: vec![
            ("relative_variation_3_9".into(), var_bj),
            ("relative_variation_rpi".into(), var_rpi),
        ],
        extra: String::new(),
    }])
}

fn fig3_6(out: &Path) -> Result<Vec<Entry>> {
    let p0 = CasterParams::thesis();
    let mut files = Files::new(out);
    let g = br_grid();
    let mut series: Vec<Series> = Vec::new();
    let mut rows = Vec::new();
    let mut spread: f64 = 0.0; // across N at equal (r, heading)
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
            let lo = vals.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            heading_var = heading_var.max(hi / lo - 1.0);
            if k == 0 {
                ref_vals.push(vals[0]);
            } else {
                spread = spread.max((vals[0] / ref_vals[ir] - 1.0).abs());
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
    Ok(vec![Entry {
        id: "Fig. 3.6".into(),
        title: "Kinematic condition number of three, four and five wheel configurations".into(),
        files: files.take(),
        claim: "\"the condition numbers of three different wheel configurations are almost the \
                same.\""
            .into(),
        computed: format!(
            "κ(J_LPI) of (3.15) (equal to κ of the stacked actuated inverse (3.13)) with heading \
             steering, b 0.02, h 0.325 m, r 0.01–0.1 m: three, four and five polar wheels differ \
             by at most {s} (relative) — they are identical — and κ does not depend on the \
             heading either (at most {hv} across 0–90°). At r 0.06 m κ = {k}. With common \
             steering (φ_i = a) κ does vary with a ({c0} at 0°, {c90} at 90° for three wheels), \
             but is again the same for five ({c50}, {c590}).",
            s = deviation(spread),
            hv = deviation(heading_var),
            k = significant(k_thesis, 5),
            c0 = significant(c3_0, 5),
            c90 = significant(c3_90, 5),
            c50 = significant(c5_0, 5),
            c590 = significant(c5_90, 5),
        ),
        verdict: Verdict::from_bool(spread < 1e-6),
        why: "Exactly, not almost: for N ≥ 3 polar wheels (3.13) gives \
              Jaug^-T Jaug^-1 = N × (a matrix that only rotates with the heading), because \
              Σ cos(a − β_i) = Σ sin(a − β_i) = 0 and Σ cos²(a − β_i) = N/2, so κ is \
              independent of N and of the heading."
            .into(),
        numbers: vec![
            ("kappa_lpi_thesis".into(), k_thesis),
            ("spread_across_n".into(), spread),
            ("heading_variation".into(), heading_var),
        ],
        extra: String::new(),
    }])
}

fn fig3_7(out: &Path) -> Result<Vec<Entry>> {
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
    let svg = plot::ellipses(
        "Fig. 3.7: velocity ellipses (3.21) of one wheel, thesis design",
        &items,
        "ẋ [m/s per unit (ρ̇, φ̇)]",
        "ẏ [m/s per unit (ρ̇, φ̇)]",
    )?;
    files.svg("fig3_7.svg", &svg)?;
    files.csv(
        "fig3_7.csv",
        &[
            "label",
            "centre_x",
            "centre_y",
            "semi_major",
            "semi_minor",
            "aspect",
            "major_axis_deg",
            "phi_deg",
        ],
        &rows,
    )?;
    let lo = aspects.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = aspects.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let e0 = &items[0].2;
    let e90 = &items[3].2;
    Ok(vec![Entry {
        id: "Fig. 3.7".into(),
        title: "Velocity ellipses of a single wheel at several steering angles".into(),
        files: files.take(),
        claim: "\"the velocity ellipsoid of single wheel does not vary with steering angles and \
                it has at all no isotropy configurations.\" (b 0.02, r 0.06, h 0.325 m)"
            .into(),
        computed: format!(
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
        verdict: Verdict::from_bool(hi / lo < 1.05 && lo > 1.05),
        why: format!(
            "No isotropy: agree (aspect ≥ {lo}: the rolling rate moves the wheel by r ρ̇, the \
             steering rate by about b φ̇, and r/b = 3). \"Does not vary\": the shape changes by \
             {pct} % between 0° and 90°. The pseudo-inverse (3.17) shares each joint rate \
             between translation and the rotation θ̇ by an amount that depends on φ: the \
             semi-axes are r and b/(1 + (b + h)²) at φ = 0, r/(1 + h²) and b/(1 + b²) at \
             φ = 90°. Slight, as in Fig. 3.3, but not nil.",
            lo = significant(lo, 3),
            pct = significant(100.0 * (hi / lo - 1.0), 2),
        ),
        numbers: vec![("aspect_min".into(), lo), ("aspect_max".into(), hi)],
        extra: String::new(),
    }])
}

/// Two-link manipulator Jacobian (3.22), `theta1 = 0`.
fn two_link_jv(l1: f64, l2: f64, t2: f64) -> Matrix2<f64> {
    let (s, c) = t2.sin_cos();
    Matrix2::new(-l2 * s, -l2 * s, l1 + l2 * c, l2 * c)
}

fn two_link_kappa(l1: f64, l2: f64, t2: f64) -> f64 {
    let j = two_link_jv(l1, l2, t2);
    Sym2::from_matrix(&(j * j.transpose())).kappa().sqrt()
}

/// Two-link arm of Figs. 3.9 and 4.21: link lengths, point masses at the
/// distal ends of the links, and inertias about z at the masses.
#[derive(Clone, Copy, Debug)]
struct TwoLink {
    l1: f64,
    l2: f64,
    m1: f64,
    m2: f64,
    i1: f64,
    i2: f64,
}

impl TwoLink {
    fn kappa_lambda_v(&self, t2: f64) -> f64 {
        let TwoLink {
            l1,
            l2,
            m1,
            m2,
            i1,
            i2,
        } = *self;
        let c = t2.cos();
        // (4.28)
        let a11 = m1 * l1 * l1 + i1 + m2 * l1 * l1 + 2.0 * m2 * l1 * l2 * c + m2 * l2 * l2 + i2;
        let a12 = m2 * l1 * l2 * c + m2 * l2 * l2 + i2;
        let a22 = m2 * l2 * l2 + i2;
        let a = Matrix2::new(a11, a12, a12, a22);
        let ai = a.try_inverse().unwrap_or(Matrix2::from_element(f64::NAN));
        let j = two_link_jv(l1, l2, t2);
        // kappa(Lambda_v) = kappa(Lambda_v^-1) = kappa(J A^-1 J^T) (4.30).
        Sym2::from_matrix(&(j * ai * j.transpose())).kappa()
    }
}

/// theta2 samples of the two-link CNPPs: half-degree offsets, so that the
/// singular 0° and 180° fall between samples (kappa there is infinite).
fn two_link_angles() -> Vec<f64> {
    (0..360).map(|k| (k as f64 + 0.5).to_radians()).collect()
}

fn fig3_9(out: &Path) -> Result<Vec<Entry>> {
    let mut files = Files::new(out);
    let t2s = two_link_angles();
    let arms = [(1.0, 1.0), (2f64.sqrt(), 1.0)];
    let series: Vec<Series> = arms
        .iter()
        .zip(["l1 = l2 = 1 m", "l1 = √2 m, l2 = 1 m"])
        .map(|(&(l1, l2), label)| {
            (
                label.to_string(),
                t2s.iter()
                    .map(|&t| (t, two_link_kappa(l1, l2, t)))
                    .collect(),
            )
        })
        .collect();
    let svg_a = plot::cnpp(
        "Fig. 3.9(a): CNPP of the two-link Jacobian (3.22), angle: θ2",
        &series,
        None,
        "joint angle θ2 [°]",
    )?;
    let svg_b = plot::cnpp(
        "Fig. 3.9(b): the same, κ clipped at 10, angle: θ2",
        &series,
        Some(10.0),
        "joint angle θ2 [°]",
    )?;
    files.svg("fig3_9a.svg", &svg_a)?;
    files.svg("fig3_9b.svg", &svg_b)?;
    let names: Vec<String> = arms
        .iter()
        .map(|&(l1, l2)| format!("l1={} l2={}", ten_digits(l1), ten_digits(l2)))
        .collect();
    let s: Vec<Vec<(f64, f64)>> = series.iter().map(|s| s.1.clone()).collect();
    files.csv(
        "fig3_9.csv",
        &["arm", "theta2_deg", "kappa_jv"],
        &polar_rows(&names, &s),
    )?;
    let k_eq90 = two_link_kappa(1.0, 1.0, FRAC_PI_2);
    let k_iso = two_link_kappa(2f64.sqrt(), 1.0, 135f64.to_radians());
    let k_near = two_link_kappa(1.0, 1.0, 0.5f64.to_radians());
    let k_sing = two_link_kappa(1.0, 1.0, 0.0);
    Ok(vec![Entry {
        id: "Fig. 3.9".into(),
        title: "CNPP of the two-link manipulator Jacobian (3.22), full and clipped at 10".into(),
        files: files.take(),
        claim: "\"the Jacobian matrix (3.22) is singular at 0° and 180° of second link \
                therefore the condition number is very large at these angles. [...] we limited \
                the condition number at singularity region to be of 10 in Figure (b) [...] the \
                outer circle represents the singularity while inner unit circle represents the \
                isotropy\""
            .into(),
        computed: format!(
            "θ1 = 0, θ2 sampled at 0.5°, 1.5°, … (0° and 180° themselves are singular: κ = {ks}). \
             l1 = l2 = 1 m (equal links): κ = {kn} at θ2 = 0.5°, smallest {k90} at \
             θ2 = ±90° — never isotropic. l1 = √2, l2 = 1 m (the classical isotropic arm): \
             κ = {ki} at θ2 = 135°, touching the unit circle.",
            ks = if k_sing.is_finite() {
                significant(k_sing, 3)
            } else {
                "∞".into()
            },
            kn = significant(k_near, 4),
            k90 = significant(k_eq90, 4),
            ki = significant(k_iso, 6),
        ),
        verdict: Verdict::from_bool(k_sing.is_infinite() && k_near > 100.0),
        why: "The thesis gives no link lengths; with l1 = l2 the arm is never isotropic, so the \
              second arm (l1 = √2 l2) is drawn to show the unit circle being reached."
            .into(),
        numbers: vec![
            ("kappa_l1_eq_l2_90deg".into(), k_eq90),
            ("kappa_isotropic_arm_135deg".into(), k_iso),
        ],
        extra: String::new(),
    }])
}

fn fig3_10(out: &Path) -> Result<Vec<Entry>> {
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
    let svg = plot::cnpp(
        "Fig. 3.10: kinematic CNPP of 1, 3, 4 wheels (3 and 4 coincide)",
        &series,
        None,
        "steering angle φ [°]",
    )?;
    files.svg("fig3_10.svg", &svg)?;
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
    let flat3 = series_max(k3) / series_min(k3) - 1.0;
    let flat4 = series_max(k4) / series_min(k4) - 1.0;
    Ok(vec![Entry {
        id: "Fig. 3.10".into(),
        title: "Kinematic CNPP of (a) one wheel, (b) three wheels, (c) four wheels".into(),
        files: files.take(),
        claim: "\"there is no isotropy condition or singular condition over the entire range of \
                steering angle. [...] apart from the single wheel, performance of the mobile \
                robot with three wheels or four wheel configurations are slightly better in the \
                sense that their condition numbers span equally over the entire range of \
                steering angle. In the case of single wheel, the condition numbers in x and y \
                are slightly different\""
            .into(),
        computed: format!(
            "Single wheel (polar angle φ): κ(J_RPI) from {lo1} (φ = 90°) to {hi1} (φ = 0°). \
             Three and four polar wheels (polar angle: heading a, φ_i = a − β_i): κ(J_LPI) = {k} \
             at every heading (flat to {f3} and {f4}).",
            lo1 = significant(lo1, 4),
            hi1 = significant(hi1, 4),
            k = significant(series_mean(k3), 5),
            f3 = deviation(flat3),
            f4 = deviation(flat4),
        ),
        verdict: Verdict::from_bool(flat3 < 1e-9 && flat4 < 1e-9 && hi1 / lo1 < 1.2),
        why: format!(
            "\"Slightly better\" is about uniformity only: the multi-wheel κ = {k} is larger than \
             the single wheel's ({lo1}–{hi1}), but constant, as the thesis says.",
            k = significant(series_mean(k3), 4),
            lo1 = significant(lo1, 3),
            hi1 = significant(hi1, 3),
        ),
        numbers: vec![
            ("single_min".into(), lo1),
            ("single_max".into(), hi1),
            ("three_wheels".into(), series_mean(k3)),
            ("four_wheels".into(), series_mean(k4)),
        ],
        extra: String::new(),
    }])
}

/// The four-wheel simulation of SPEC 5 under `twist` for `duration` s.
fn four_wheel_sim(p: &CasterParams, twist: [f64; 3], duration: f64) -> Result<Simulation> {
    let betas = model::polar_angles(4);
    let spec = SimulationSpec {
        twist,
        initial_phi: vec![0.0; 4],
        duration,
        steps: 1500,
    };
    Ok(simulate::simulate(p, &betas, &spec)?)
}

fn figs3_11_16(out: &Path) -> Result<Vec<Entry>> {
    let p = CasterParams::thesis();
    let v = 0.1;
    let omega = 0.3;
    let duration = 3.0; // = 15 b / v, SPEC 5's settling horizon
    let betas = model::polar_angles(4);
    let stop = (-p.b / p.h).acos();
    let cases = [
        (
            "3.11",
            "3.12",
            "x",
            [v, 0.0, 0.0],
            [0.0, -FRAC_PI_2, 0.0, FRAC_PI_2],
            "\"apart from the driving velocity of the third wheel, the velocities of the other \
             wheels are positive [...] the steering angle of third wheel remains at zero [...] \
             steering velocity of fourth wheel is being positive, the velocity of second wheel \
             is being negative [...] the steering angles of both wheels remain constant at −π/2 \
             and π/2 respectively\"",
        ),
        (
            "3.13",
            "3.14",
            "y",
            [0.0, v, 0.0],
            [-FRAC_PI_2, 0.0, FRAC_PI_2, 0.0],
            "\"apart from the driving velocity of the second wheel, the velocities of the other \
             wheels are positive [...] the steering angle of second wheel remains at zero [...] \
             steering velocity of third wheel is being positive, the velocity of first wheel is \
             being negative [...] remain constant at −π/2 and π/2 respectively\"",
        ),
        (
            "3.15",
            "3.16",
            "rotation",
            [0.0, 0.0, omega],
            [stop; 4],
            "\"driving velocities of all the wheels are the same [...] the steering angles of \
             all the wheels remain at π/2 after being applied the angular velocity\"",
        ),
    ];
    let mut entries = Vec::new();
    for (fa, fb, what, twist, expected, claim) in cases {
        let mut files = Files::new(out);
        let sim = four_wheel_sim(&p, twist, duration)?;
        let finals = simulate::final_angles(&sim);
        // Decimate to 0.01 s for the plots and the CSV.
        let every = 5;
        let idx: Vec<usize> = (0..sim.time.len()).step_by(every).collect();
        let wheel_series = |f: &dyn Fn(&simulate::WheelSeries) -> &Vec<f64>| -> Vec<Series> {
            sim.wheels
                .iter()
                .enumerate()
                .map(|(i, w)| {
                    (
                        format!("wheel {} (β = {})", i + 1, degrees(betas[i])),
                        idx.iter().map(|&k| (sim.time[k], f(w)[k])).collect(),
                    )
                })
                .collect()
        };
        let twist_txt = match what {
            "x" => format!("ẋ = {v} m/s"),
            "y" => format!("ẏ = {v} m/s"),
            _ => format!("θ̇ = {omega} rad/s"),
        };
        let panels = [
            Panel {
                title: "drive rates".into(),
                x_label: "time t [s]".into(),
                y_label: "ρ̇ [rad/s]".into(),
                series: wheel_series(&|w| &w.rho_dot),
            },
            Panel {
                title: "drive angles".into(),
                x_label: "time t [s]".into(),
                y_label: "ρ [rad]".into(),
                series: wheel_series(&|w| &w.rho),
            },
            Panel {
                title: "steering rates".into(),
                x_label: "time t [s]".into(),
                y_label: "φ̇ [rad/s]".into(),
                series: wheel_series(&|w| &w.phi_dot),
            },
            Panel {
                title: "steering angles".into(),
                x_label: "time t [s]".into(),
                y_label: "φ [rad]".into(),
                series: wheel_series(&|w| &w.phi),
            },
        ];
        let stem_a = format!("fig{}", fa.replace('.', "_"));
        let stem_b = format!("fig{}", fb.replace('.', "_"));
        let svg = plot::panels(
            &format!("Fig. {fa}: four polar wheels from φ = 0 under {twist_txt}, thesis design"),
            &panels,
        )?;
        files.svg(&format!("{stem_a}.svg"), &svg)?;
        let pic = plot::base_picture(
            &format!("Fig. {fb}: initial and final steering, {twist_txt}"),
            p.h,
            p.b,
            &betas,
            &[
                ("initial, φ = 0".to_string(), vec![0.0; 4]),
                (format!("final, t = {duration} s"), finals.clone()),
            ],
        )?;
        files.svg(&format!("{stem_b}.svg"), &pic)?;
        let mut header = vec!["t_s".to_string()];
        for i in 1..=4 {
            for q in ["rho_dot", "rho", "phi_dot", "phi"] {
                header.push(format!("wheel{i}_{q}"));
            }
        }
        let rows: Vec<Vec<String>> = idx
            .iter()
            .map(|&k| {
                let mut row = vec![ten_digits(sim.time[k])];
                for w in &sim.wheels {
                    row.extend([w.rho_dot[k], w.rho[k], w.phi_dot[k], w.phi[k]].map(ten_digits));
                }
                row
            })
            .collect();
        let hdr: Vec<&str> = header.iter().map(String::as_str).collect();
        files.csv(&format!("{stem_a}.csv"), &hdr, &rows)?;

        let err: f64 = finals
            .iter()
            .zip(&expected)
            .map(|(f, e)| (f - e).abs())
            .fold(0.0, f64::max);
        let settle: Vec<Option<f64>> = (0..4)
            .map(|i| simulate::settle_time(&sim, i, expected[i], 1e-3))
            .collect();
        let settle_max = settle
            .iter()
            .map(|s| s.unwrap_or(f64::INFINITY))
            .fold(0.0, f64::max);
        let rho_dot_final: Vec<f64> = sim
            .wheels
            .iter()
            .map(|w| *w.rho_dot.last().unwrap_or(&f64::NAN))
            .collect();
        let finals_txt = finals
            .iter()
            .enumerate()
            .map(|(i, f)| {
                format!(
                    "wheel {}: {} rad ({})",
                    i + 1,
                    significant(*f, 5),
                    degrees(*f)
                )
            })
            .collect::<Vec<_>>()
            .join(", ");
        let rates_txt = rho_dot_final
            .iter()
            .map(|r| significant(*r, 4))
            .collect::<Vec<_>>()
            .join(", ");
        let (computed, why, agree) = match what {
            "rotation" => (
                format!(
                    "{twist_txt} for {duration} s (RK4, 1500 steps): final angles {finals_txt}; \
                     every wheel settles at arccos(−b/h) = {s} rad ({sd}) within 1e-3 rad by \
                     t = {st} s, not at π/2 ({e} rad = {ed} away). Drive rates all {r0} rad/s \
                     (h θ̇ sin φ / r).",
                    s = significant(stop, 6),
                    sd = degrees(stop),
                    st = significant(settle_max, 3),
                    e = significant(stop - FRAC_PI_2, 4),
                    ed = degrees(stop - FRAC_PI_2),
                    r0 = significant(rho_dot_final[0], 4),
                ),
                format!(
                    "The steering rate (3.12) is φ̇ = (b + h cos φ) θ̇ / b, which vanishes at \
                     cos φ = −b/h, i.e. {sd} for the thesis design; π/2 is the limit b ≪ h. The \
                     thesis read its final angles off the plot (as it says), where 3.5° is hard \
                     to see. The drive rates are equal, as claimed.",
                    sd = degrees(stop),
                ),
                err < 1e-3 && (stop - FRAC_PI_2).abs() < 1e-6,
            ),
            _ => {
                let neg = if what == "x" { 2 } else { 1 };
                (
                    format!(
                        "{twist_txt} for {duration} s = 15 b/v (RK4, 1500 steps): final angles \
                         {finals_txt} (SPEC 5: {{0, −π/2, 0, π/2}} for ẋ, {{−π/2, 0, π/2, 0}} \
                         for ẏ); largest error {e} rad, every wheel within 1e-3 rad by \
                         t = {st} s = {stb} b/v. Final drive rates ρ̇ = {rates_txt} rad/s: \
                         wheel {w} drives backwards.",
                        e = deviation(err),
                        st = significant(settle_max, 3),
                        stb = significant(settle_max * v / p.b, 3),
                        w = neg + 1,
                    ),
                    format!(
                        "Wheel {w} stays at 0 on an unstable equilibrium (φ̇ = v sin φ / b): \
                         floating-point rounding grows at the rate v/b and would swing it to π \
                         over a longer run, as a real caster does (SPEC 5); the thesis's plot \
                         shows only the start.",
                        w = neg + 1
                    ),
                    err < 1e-3 && rho_dot_final[neg] < 0.0,
                )
            }
        };
        entries.push(Entry {
            id: format!("Figs. {fa}–{fb}"),
            title: format!(
                "Simulation of the four-wheel base under {twist_txt} from φ = 0: joint rates and \
                 angles, and the initial and final steering"
            ),
            files: files.take(),
            claim: claim.to_string(),
            computed,
            verdict: if what == "rotation" {
                Verdict::Differ
            } else {
                Verdict::from_bool(agree)
            },
            why,
            numbers: (0..4)
                .map(|i| (format!("final_phi_wheel{}", i + 1), finals[i]))
                .chain([("settle_time_s".to_string(), settle_max)])
                .collect(),
            extra: String::new(),
        });
    }
    Ok(entries)
}

// ---------------------------------------------------------------------------
// Chapter 4: dynamics
// ---------------------------------------------------------------------------

fn fig4_3(out: &Path) -> Result<Vec<Entry>> {
    let p0 = CasterParams::thesis();
    let mut files = Files::new(out);
    let mut zs = Vec::new();
    let mut mirrors = Vec::new();
    for &d in &STEER_DEG {
        let phi = d.to_radians();
        zs.push(grid_map(|b, r| kappa_lv(&with_br(&p0, b, r), phi)));
        mirrors.push(grid_map(|b, r| kappa_lv(&with_br(&p0, b, r), PI - phi)));
    }
    let (lo, hi) = zs
        .iter()
        .map(|z| min_max(z))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (c, d)| {
            (a.min(c), b.max(d))
        });
    for (i, &d) in STEER_DEG.iter().enumerate() {
        let svg = kappa_heatmap(
            &format!("Fig. 4.3: single wheel, κ(Λ_v) (4.13), φ = {d}°"),
            &zs[i],
            "κ(Λ_v) [-]",
            (lo, hi),
        )?;
        files.svg(&format!("fig4_3_phi{d}.svg"), &svg)?;
    }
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
    let g = br_grid();
    let mut mirror: f64 = 0.0;
    for i in 0..4 {
        for ir in 0..g.len() {
            for ib in 0..g.len() {
                mirror = mirror.max((zs[i][ir][ib] / mirrors[i][ir][ib] - 1.0).abs());
            }
        }
    }
    // Sensitivity to b: the span of kappa over b <= 0.05 m and over
    // b >= 0.05 m, at r = 0.06 m.
    let ib05 = gi(0.05);
    let ir06 = gi(0.06);
    let span = |s: &[f64]| {
        s.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            - s.iter().copied().fold(f64::INFINITY, f64::min)
    };
    let spans: Vec<(f64, f64)> = zs
        .iter()
        .map(|z| (span(&z[ir06][..=ib05]), span(&z[ir06][ib05..])))
        .collect();
    // The offset a wheel needs: the smallest b whose kappa is within 5 % of
    // that at b = 0.1 m, per radius, at phi = 90 deg.
    let z90 = &zs[3];
    let b_needed = |r: f64| {
        let row = &z90[gi(r)];
        let target = 1.05 * row[row.len() - 1];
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
        .all(|(small, large)| small > &(4.0 * large));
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
        .map(|(z, d)| format!("{} ({d}°)", significant(z[ir06][gi(0.02)], 4)))
        .collect();
    let spans_txt: Vec<String> = spans
        .iter()
        .zip(STEER_DEG)
        .map(|((s, l), d)| format!("{} vs {} ({d}°)", significant(*s, 3), significant(*l, 3)))
        .collect();
    let agree = lo > 1.0 && increasing && sensitive && mirror < 1e-9;
    Ok(vec![Entry {
        id: "Fig. 4.3".into(),
        title: "Condition number of the single-wheel translational kinetic energy matrix Λ_v over b and r at four steering angles".into(),
        files: files.take(),
        claim: "\"the condition number varies with offset, radius of the wheel and steering \
                angle. [...] In all cases, the condition number is sensitive to an offset value \
                less than 0.05m and all the condition numbers are more than 1 [...] it is not \
                possible to obtain the isotropy in the ranges of design parameters. [...] the \
                need for the larger offset when the larger wheel is employed. [...] the plot of \
                steering angle from 0° to 90° and from [90°] to 180° are the same\""
            .into(),
        computed: format!(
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
        verdict: Verdict::from_bool(agree),
        why: format!(
            "Every claim holds at φ = 30°, 60° and 90°, and the mirror symmetry is exact. The \
             exception is \"in all cases\": at φ = 0 κ hardly depends on b or r at all (it \
             varies by {f0} % over the grid).",
            f0 = significant(100.0 * flat0, 2)
        ),
        numbers: vec![
            ("kappa_min".into(), lo),
            ("kappa_thesis_phi0".into(), zs[0][ir06][gi(0.02)]),
            ("kappa_thesis_phi90".into(), zs[3][ir06][gi(0.02)]),
            ("mirror_deviation".into(), mirror),
        ],
        extra: String::new(),
    }])
}

fn fig4_4(out: &Path) -> Result<Vec<Entry>> {
    let p0 = CasterParams::thesis();
    let hs: Vec<f64> = (0..=40)
        .map(|k| (200.0 + 5.0 * k as f64) / 1000.0)
        .collect();
    let mut files = Files::new(out);
    let mut series: Vec<Series> = Vec::new();
    let mut rows = Vec::new();
    let mut var: f64 = 0.0;
    for &d in &STEER_DEG {
        let phi = d.to_radians();
        let pts: Vec<(f64, f64)> = hs
            .iter()
            .map(|&h| (h, kappa_lv(&CasterParams { h, ..p0 }, phi)))
            .collect();
        for &(h, k) in &pts {
            rows.push(vec![ten_digits(d), ten_digits(h), ten_digits(k)]);
        }
        var = var.max(series_max(&pts) / series_min(&pts) - 1.0);
        series.push((format!("φ = {d}°"), pts));
    }
    let svg = plot::lines(
        "Fig. 4.4: effect of h on κ(Λ_v) of one wheel, thesis design",
        "base radius h [m]",
        "κ(Λ_v) [-]",
        &series,
        &LineOpts {
            markers: true,
            ..LineOpts::default()
        },
    )?;
    files.svg("fig4_4.svg", &svg)?;
    files.csv("fig4_4.csv", &["phi_deg", "h_m", "kappa_lambda_v"], &rows)?;
    let at = |h: f64, d: f64| kappa_lv(&CasterParams { h, ..p0 }, f64::to_radians(d));
    Ok(vec![Entry {
        id: "Fig. 4.4".into(),
        title: "Effect of the base radius h on κ(Λ_v) of one wheel".into(),
        files: files.take(),
        claim: "\"the radius of the mobile base make not much effect on the condition number of \
                Λ_vi(q). We therefore chose [...] 0.325m\""
            .into(),
        computed: format!(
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
        verdict: Verdict::from_bool(var < 0.25),
        why: String::new(),
        numbers: vec![("relative_variation".into(), var)],
        extra: String::new(),
    }])
}

fn figs4_6_8_10(out: &Path) -> Result<Vec<Entry>> {
    let p0 = CasterParams::thesis();
    let dirs = [0.0, 45.0, 90.0];
    let g = br_grid();
    let mut all: Vec<Vec<Vec<Vec<f64>>>> = Vec::new();
    for n in [3usize, 4, 5] {
        let betas = model::polar_angles(n);
        let zs: Vec<Vec<Vec<f64>>> = dirs
            .iter()
            .map(|d: &f64| {
                let phis = heading(&betas, d.to_radians());
                grid_map(|b, r| kappa_lv_aug(&with_br(&p0, b, r), &betas, &phis))
            })
            .collect();
        all.push(zs);
    }
    let (lo, hi) = all
        .iter()
        .flatten()
        .map(|z| min_max(z))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (c, d)| {
            (a.min(c), b.max(d))
        });
    // Spread across the three directions, per cell: mean and max of max/min - 1.
    let spread = |zs: &[Vec<Vec<f64>>]| {
        let mut mx: f64 = 0.0;
        let mut sum = 0.0;
        for ir in 0..g.len() {
            for ib in 0..g.len() {
                let v: Vec<f64> = zs.iter().map(|z| z[ir][ib]).collect();
                let a = v.iter().copied().fold(f64::INFINITY, f64::min);
                let b = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                mx = mx.max(b / a - 1.0);
                sum += b / a - 1.0;
            }
        }
        (sum / (g.len() * g.len()) as f64, mx)
    };
    let spreads: Vec<(f64, f64)> = all.iter().map(|zs| spread(zs)).collect();
    let least = spreads[2].0 < spreads[0].0 && spreads[2].0 < spreads[1].0;
    let mut entries = Vec::new();
    for (k, (n, fig)) in [(3usize, "4.6"), (4, "4.8"), (5, "4.10")]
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
            .map(|(z, d)| format!("{} ({d}°)", significant(z[gi(0.06)][gi(0.02)], 4)))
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
        let (claim, verdict, why): (String, Verdict, String) = match n {
            3 => (
                "\"the condition number [...] of three wheels mobile robot is small for large \
                 wheel radius and small offset in x direction compare to those of two different \
                 directions. It seems that the condition number is very sensitive to the \
                 parameter variation but the variation of condition number is within the narrow \
                 range. In the case of two other directions, this number is sensitive to \
                 parameters within the range of offset value less than 0.04m and radius value \
                 greater than 0.05m.\""
                    .into(),
                Verdict::from_bool(best_dir == 0),
                "Directions: 0° (x), 45° and 90° (y). For three polar wheels the heading \
                 pattern repeats every 120° and is mirror-symmetric, so 90° is the same as 30°."
                    .into(),
            ),
            4 => {
                let i09 = gi(0.09);
                let v09 = zs[1][i09][0];
                let same_0_90 = zs[0]
                    .iter()
                    .flatten()
                    .zip(zs[2].iter().flatten())
                    .map(|(a, b)| (a / b - 1.0).abs())
                    .fold(0.0, f64::max);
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
                    "\"the condition number [...] of four wheels mobile robot is small for large \
                     wheel radius (i.e., 1.2 at r = 0.09m) and small offset in the direction of \
                     π/4 compare to those of two different directions. [...] In the case of two \
                     other directions, this number is sensitive to parameters within the range \
                     of offset value less than 0.04m and radius value greater than 0.06m.\""
                        .into(),
                    Verdict::from_bool(best_dir == 1 && (v09 - 1.2).abs() < 0.1),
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
                "\"five wheels [...] is small for large wheel radius and small offset in x \
                 direction compare to those of two different directions. [...] If compare to the \
                 plots of three wheels and four wheels, the variation of the condition number is \
                 not much in three different directions. Therefore, we can roughly conclude that \
                 five wheels configuration is the best of three\""
                    .into(),
                Verdict::from_bool(best_dir == 0 && least),
                "Spread = how much κ changes between the three directions, averaged over the \
                 grid: five wheels vary least, as claimed."
                    .into(),
            ),
        };
        entries.push(Entry {
            id: format!("Fig. {fig}"),
            title: format!(
                "Condition number of Λ_v,aug of {n} polar wheels over b and r in three directions"
            ),
            files: files.take(),
            claim,
            computed,
            verdict,
            why,
            numbers,
            extra: String::new(),
        });
    }
    Ok(entries)
}

fn figs4_12_14(out: &Path) -> Result<Vec<Entry>> {
    let p = CasterParams::thesis();
    let ell_header = [
        "label",
        "centre_x",
        "centre_y",
        "semi_major",
        "semi_minor",
        "aspect",
        "major_axis_deg",
        "kappa",
    ];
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
        let svg = plot::ellipses(
            "Fig. 4.12: inertia ellipses xᵀΛ_v x = 1 of one wheel",
            &items
                .iter()
                .map(|(l, c, e, _)| (l.clone(), *c, *e))
                .collect::<Vec<_>>(),
            "x [kg^-1/2]",
            "y [kg^-1/2]",
        )?;
        files.svg("fig4_12.svg", &svg)?;
        files.csv("fig4_12.csv", &ell_header, &rows)?;
        let asp: Vec<f64> = items.iter().map(|i| i.2.aspect()).collect();
        let (lo, hi) = (
            asp.iter().copied().fold(f64::INFINITY, f64::min),
            asp.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        );
        let l0 = items[0].3;
        let turn = items
            .iter()
            .map(|i| 90.0 - major_deg(&i.2).abs())
            .fold(0.0, f64::max);
        let major_lo = items
            .iter()
            .map(|i| i.2.lengths[0])
            .fold(f64::INFINITY, f64::min);
        let major_hi = items.iter().map(|i| i.2.lengths[0]).fold(0.0, f64::max);
        entries.push(Entry {
            id: "Fig. 4.12".into(),
            title: "Inertia ellipses of a single wheel at different steering angles".into(),
            files: files.take(),
            claim: "\"the inertia ellipsoid does not vary with the steering angle. In the case \
                    of the inertia ellipsoid at steering angle φ = 0, the inertia of the wheel in \
                    x direction is larger than that of y direction, higher acceleration can \
                    therefore be produced in this direction.\" (h 0.325, r 0.06, b 0.02 m, \
                    m 1/3/50 kg)"
                .into(),
            computed: format!(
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
            verdict: Verdict::Differ,
            why: format!(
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
            ),
            numbers: vec![
                ("aspect_phi0".into(), asp[0]),
                ("aspect_phi90".into(), asp[3]),
                ("lambda_xx_phi0".into(), l0[(0, 0)]),
                ("lambda_yy_phi0".into(), l0[(1, 1)]),
            ],
            extra: String::new(),
        });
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
        let svg = plot::ellipses(
            "Fig. 4.13: inertia ellipses of Λ_v,aug, four polar wheels",
            &items,
            "x [kg^-1/2]",
            "y [kg^-1/2]",
        )?;
        files.svg("fig4_13.svg", &svg)?;
        files.csv("fig4_13.csv", &ell_header, &rows)?;
        entries.push(Entry {
            id: "Fig. 4.13".into(),
            title: "Inertia ellipse for translational motion of the augmented four-wheel base"
                .into(),
            files: files.take(),
            claim: "\"The minor principal axis of ellipsoid shows the direction that reflects \
                    larger inertia in the motion, hence harder to move in those directions. An \
                    example [...] is shown in Figure 4.13 for translational motion for a mobile \
                    base comprised of four sets of wheel module\""
                .into(),
            computed: format!(
                "Λ_v,aug of four polar wheels, heading steering: κ = {a} (heading 0°), {b} \
                 (22.5°), {c} (45°); the four-wheel ellipse is about half the single wheel's \
                 (four times the inertia) and nearly round.",
                a = significant(kap[0], 5),
                b = significant(kap[1], 5),
                c = significant(kap[2], 5),
            ),
            verdict: Verdict::Agree,
            why: "An illustration; the numbers are those of Fig. 4.17.".into(),
            numbers: vec![
                ("kappa_heading0".into(), kap[0]),
                ("kappa_heading45".into(), kap[2]),
            ],
            extra: String::new(),
        });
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
        let step = 2.4 * ells.iter().map(|e| e.lengths[0]).fold(0.0, f64::max);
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
        let svg = plot::ellipses(
            "Fig. 4.14: inertia ellipses, every wheel at φ = 30°",
            &items,
            "x [kg^-1/2] (ellipses placed side by side)",
            "y [kg^-1/2]",
        )?;
        files.svg("fig4_14.svg", &svg)?;
        files.csv("fig4_14.csv", &ell_header, &rows)?;
        let same_shape = (kap[1] / kap[0] - 1.0).abs() < 1e-12;
        let size_ratio = ells[0].lengths[0] / ells[1].lengths[0];
        let iso = (kap[2] - 1.0).abs() < 1e-9 && (kap[3] - 1.0).abs() < 1e-9;
        entries.push(Entry {
            id: "Fig. 4.14".into(),
            title: "Inertia ellipses of (a) one wheel, (b) two wheels at 180°, (c) two wheels at 90°, (d) three polar wheels, equal steering angles".into(),
            files: files.take(),
            claim: "\"when two wheels are augmented in 180° the resultant ellipsoid is the same \
                    shape as single wheel only different in size [...] when two wheels are \
                    augmented in 90° or more than two wheels are augmented with polar symmetry \
                    the resultant ellipsoid becomes sphere.\" (all steering angles the same)"
                .into(),
            computed: format!(
                "φ = 30° for every wheel: κ = {a} (a), {b} (b), {c} (c), {d} (d); the 180° pair \
                 is the single wheel scaled by 1/{s} (= 1/√2).",
                a = significant(kap[0], 6),
                b = significant(kap[1], 6),
                c = significant(kap[2], 12),
                d = significant(kap[3], 12),
                s = significant(size_ratio, 6),
            ),
            verdict: Verdict::from_bool(same_shape && iso),
            why: "The Theorem holds for the 2x2 translational matrices Λ_v (4.13) with common \
                  steering; the full 3x3 Λ is not isotropic there (SPEC 2)."
                .into(),
            numbers: (0..4).map(|i| (format!("kappa_{}", ["a", "b", "c", "d"][i]), kap[i])).collect(),
            extra: String::new(),
        });
    }
    Ok(entries)
}

fn cnpp_stats(s: &[(f64, f64)], digits: usize) -> String {
    format!(
        "max {} at {}, min {} at {}, mean {}",
        significant(series_max(s), digits),
        degrees(series_arg(s, true)),
        significant(series_min(s), digits),
        degrees(series_arg(s, false)),
        significant(series_mean(s), digits)
    )
}

fn fig4_15(out: &Path) -> Result<Vec<Entry>> {
    let p = CasterParams::thesis();
    let mut files = Files::new(out);
    let ns: Vec<usize> = (2..=8).collect();
    let all: Vec<Vec<(f64, f64)>> = ns
        .iter()
        .map(|&n| heading_cnpp(&p, &model::polar_angles(n)))
        .collect();
    let series: Vec<Series> = ns
        .iter()
        .zip(&all)
        .filter(|(n, _)| **n <= 7)
        .map(|(n, s)| (format!("{n} wheels"), s.clone()))
        .collect();
    let svg = plot::cnpp(
        "Fig. 4.15: CNPP of κ(Λ_v,aug), 2–7 polar wheels (angle: heading)",
        &series,
        None,
        "heading a = β_i + φ_i [°]",
    )?;
    files.svg("fig4_15.svg", &svg)?;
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
        &LineOpts::default(),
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
    let same_6_3 = all[4]
        .iter()
        .zip(&all[1])
        .map(|(a, b)| (a.1 / b.1 - 1.0).abs())
        .fold(0.0, f64::max);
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
    Ok(vec![Entry {
        id: "Fig. 4.15".into(),
        title: "Effect of the number of identical polar wheels on κ(Λ_v,aug) as a function of the steering (heading) angle".into(),
        files: files.take(),
        claim: "\"From isotropy point of view, odd number wheel configurations are better than \
                even number configurations. As can be seen in the figure, the plot for six wheels \
                is same as three wheels, and five wheels configuration is better than six wheels \
                and seven wheels. Apart from the plot for the four wheels, the condition numbers \
                for the rest of the wheel configurations are more than 1 but they are uniform [...] \
                the worst case scenario is four wheels configuration.\""
            .into(),
        computed: format!(
            "Thesis design, 360 headings: {stats}. Six equals three at every heading (to {s}). \
             Eight wheels: max {k8}.",
            s = deviation(same_6_3),
            k8 = significant(kmax(8), 5),
        ),
        verdict: Verdict::from_bool(agree),
        why: format!(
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
        ),
        numbers,
        extra: String::new(),
    }])
}

fn figs4_16_17(out: &Path) -> Result<Vec<Entry>> {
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
        let d = 2.6 * ells.iter().map(|e| e.lengths[0]).fold(0.0, f64::max);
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
        let svg = plot::ellipses(
            "Fig. 4.16: four wheels moving in x: each wheel and the sum",
            &items,
            "x [kg^-1/2] (wheels placed schematically)",
            "y [kg^-1/2]",
        )?;
        files.svg("fig4_16.svg", &svg)?;
        files.csv(
            "fig4_16.csv",
            &[
                "label",
                "centre_x",
                "centre_y",
                "semi_major",
                "semi_minor",
                "aspect",
                "major_axis_deg",
                "kappa",
            ],
            &rows,
        )?;
        let k1 = Sym2::from_matrix(&mats[0]).kappa();
        let k3 = Sym2::from_matrix(&mats[2]).kappa();
        let k13 = Sym2::from_matrix(&(mats[0] + mats[2])).kappa();
        let k24 = Sym2::from_matrix(&(mats[1] + mats[3])).kappa();
        let diff13 = (mats[0] - mats[2]).norm() / mats[0].norm();
        entries.push(Entry {
            id: "Fig. 4.16".into(),
            title: "Augmentation of the inertia ellipses of the four-wheel base".into(),
            files: files.take(),
            claim: "\"when four wheels mobile robot moves in x-direction the shape of an \
                    ellipsoid of the wheel with steering angle 0° and the shape of an ellipsoid \
                    of the wheel with steering angle 180° are the same. When these same shape \
                    ellipsoids are added together the shape of resultant ellipsoid is same as two \
                    ellipsoids but different in size.\""
                .into(),
            computed: format!(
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
            verdict: Verdict::from_bool((k13 / k1 - 1.0).abs() < 1e-9),
            why: String::new(),
            numbers: vec![
                ("kappa_wheel1".into(), k1),
                ("kappa_pair13".into(), k13),
                ("kappa_sum".into(), ks),
            ],
            extra: String::new(),
        });
    }
    // Fig. 4.17: four-wheel CNPP.
    {
        let mut files = Files::new(out);
        let s = heading_cnpp(&p, &betas);
        let svg = plot::cnpp(
            "Fig. 4.17: CNPP of four polar wheels, κ(Λ_v,aug), heading",
            &[("four wheels, thesis design".to_string(), s.clone())],
            None,
            "heading a = β_i + φ_i [°]",
        )?;
        files.svg("fig4_17.svg", &svg)?;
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
        entries.push(Entry {
            id: "Fig. 4.17".into(),
            title: "CNPP of four wheels".into(),
            files: files.take(),
            claim: "\"the four wheel configuration achieves condition number of 1 only at ±45°, \
                    and ±135° therefore the inertias ellipsoid are in circle shapes. At 0°, 90°, \
                    180° and 270° the magnitudes of the condition numbers are more than \
                    isotropic number 1\""
                .into(),
            computed: format!(
                "κ = {k45} at 45°, 135°, 225°, 315° (the minima) and {k0} at 0°, 90°, 180°, 270° \
                 (the maxima); mean {mean}.",
                k45 = significant(at(45), 10),
                k0 = significant(at(0), 10),
                mean = significant(series_mean(&s), 5),
            ),
            verdict: Verdict::from_bool((at(45) - 1.0).abs() < 1e-3),
            why: format!(
                "At 45° the four wheels' sum is 2 [[t, 2xy], [2xy, t]] with [[xx, xy], [xy, yy]] \
                 = Λ_v^E(45°) and t = xx + yy, so κ = (t + 2|xy|)/(t − 2|xy|): 1 only if \
                 Λ_v^E(45°) is diagonal, which it is not for the thesis design (r 0.06 m; with \
                 Appendix A's r 0.0625 m, κ(45°) = {k45a}). The minima and maxima are where the \
                 thesis puts them.",
                k45a = significant(k45_a, 6),
            ),
            numbers: vec![
                ("kappa_45".into(), at(45)),
                ("kappa_0".into(), at(0)),
                ("kappa_45_r0625".into(), k45_a),
            ],
            extra: String::new(),
        });
    }
    Ok(entries)
}

fn figs4_18_19(out: &Path) -> Result<Vec<Entry>> {
    let p0 = CasterParams::thesis();
    let betas = model::polar_angles(4);
    let mut entries = Vec::new();
    let studies: [(&str, &str, Vec<f64>); 2] = [
        ("4.18", "b", vec![0.02, 0.04, 0.06]),
        ("4.19", "m3", vec![10.0, 30.0, 50.0]),
    ];
    for (fig, key, values) in studies {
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
        let svg = plot::cnpp(
            &format!("Fig. {fig}: effect of {key} on the CNPP of four polar wheels"),
            &series,
            None,
            "heading a = β_i + φ_i [°]",
        )?;
        files.svg(&format!("{stem}.svg"), &svg)?;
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
        let (claim, verdict, why) = if key == "b" {
            let better = maxes[2] < maxes[1] && maxes[1] < maxes[0];
            (
                "\"the length of offset b largely effects the isotropy of the mobile robot. In \
                 particular, offset b of 0.06m can grantee better performance than that of \
                 smaller one. However, [...] when offset is increased the require torque to drive \
                 the steering joint is also increase\"",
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
                "\"with heavier mass of the link three, we can achieve isotropy of the mobile \
                 robot. However, if the mass is heavy the require torque to drive this link will \
                 be higher\"",
                Verdict::from_bool(better && maxes[2] < 1.25),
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
        entries.push(Entry {
            id: format!("Fig. {fig}"),
            title: if key == "b" {
                "Effect of the offset b on the four-wheel base".into()
            } else {
                "Effect of the mass of link three m3 on the four-wheel base".into()
            },
            files: files.take(),
            claim: claim.into(),
            computed: format!("Four polar wheels, otherwise the thesis design: {stats}."),
            verdict,
            why,
            numbers,
            extra: String::new(),
        });
    }
    Ok(entries)
}

fn fig4_21(out: &Path) -> Result<Vec<Entry>> {
    let mut files = Files::new(out);
    let t2s = two_link_angles();
    let arms = [
        (
            "l1 = l2 = 1 m, m1 = m2 = 1 kg",
            TwoLink {
                l1: 1.0,
                l2: 1.0,
                m1: 1.0,
                m2: 1.0,
                i1: 1.0 / 12.0,
                i2: 1.0 / 12.0,
            },
        ),
        (
            "l1 = l2 = 1 m, m1 = 1, m2 = 13 kg",
            TwoLink {
                l1: 1.0,
                l2: 1.0,
                m1: 1.0,
                m2: 13.0,
                i1: 1.0 / 12.0,
                i2: 13.0 / 12.0,
            },
        ),
    ];
    let series: Vec<Series> = arms
        .iter()
        .map(|(l, a)| {
            (
                l.to_string(),
                t2s.iter().map(|&t| (t, a.kappa_lambda_v(t))).collect(),
            )
        })
        .collect();
    files.svg(
        "fig4_21a.svg",
        &plot::cnpp(
            "Fig. 4.21(a): CNPP of the two-link Λ_v (4.30), angle: θ2",
            &series,
            None,
            "joint angle θ2 [°]",
        )?,
    )?;
    files.svg(
        "fig4_21b.svg",
        &plot::cnpp(
            "Fig. 4.21(b): the same, κ clipped at 10, angle: θ2",
            &series,
            Some(10.0),
            "joint angle θ2 [°]",
        )?,
    )?;
    let names: Vec<String> = arms.iter().map(|(l, _)| l.to_string()).collect();
    let s: Vec<Vec<(f64, f64)>> = series.iter().map(|s| s.1.clone()).collect();
    files.csv(
        "fig4_21.csv",
        &["arm", "theta2_deg", "kappa_lambda_v"],
        &polar_rows(&names, &s),
    )?;
    let a0 = &arms[0].1;
    let k_sing = a0.kappa_lambda_v(0.0);
    let k_near = a0.kappa_lambda_v(0.5f64.to_radians());
    let s0 = &series[0].1;
    let s1 = &series[1].1;
    Ok(vec![Entry {
        id: "Fig. 4.21".into(),
        title: "CNPP of the two-link manipulator's translational kinetic energy matrix (4.28–4.30), full and clipped at 10".into(),
        files: files.take(),
        claim: "\"the inertia matrix is singular at 0° and at 180° of second link therefore the \
                condition number is very large at these angles. [...] the outer circle \
                represents the singularity while inner unit circle represents the isotropy\""
            .into(),
        computed: format!(
            "Point masses at the link tips (Craig's model, as 4.28 reads) with I_zz = m l²/12 \
             about them; θ1 = 0, θ2 at half-degree offsets. l1 = l2 = 1 m, m1 = m2 = 1 kg: \
             κ(Λ_v) = {ks} at θ2 = 0, {kn} at 0.5°, smallest {m0} at ±90° (it is \
             diag(m2 + I2/l2², m2 + m1 + I1/l1²) there). m2 = 13 kg instead, which makes those \
             equal: κ = {m1} at ±90° (sampled: {s1} at {a1}), infinite at 0° and 180°.",
            ks = if k_sing.is_finite() { significant(k_sing, 3) } else { "∞".into() },
            kn = significant(k_near, 4),
            m0 = significant(series_min(s0), 4),
            m1 = significant(arms[1].1.kappa_lambda_v(FRAC_PI_2), 12),
            s1 = significant(series_min(s1), 6),
            a1 = degrees(series_arg(s1, false)),
        ),
        verdict: Verdict::from_bool(k_near > 100.0),
        why: "The singularity is that of J_v (Λ_v = J_v^-T A J_v^-1 blows up), not of the joint \
              inertia A, which stays positive definite. The thesis gives no masses, lengths or \
              inertias; whether the unit circle is reached depends on them: not for equal \
              links and masses, exactly at ±90° for m2 = 13 m1."
            .into(),
        numbers: vec![
            ("kappa_min_arm1".into(), series_min(s0)),
            ("kappa_arm2_90deg".into(), arms[1].1.kappa_lambda_v(FRAC_PI_2)),
        ],
        extra: String::new(),
    }])
}

// ---------------------------------------------------------------------------
// Tables
// ---------------------------------------------------------------------------

fn table4_1(out: &Path) -> Result<Vec<Entry>> {
    let p = CasterParams::thesis();
    let mut files = Files::new(out);
    /// (name, key, thesis range, unit, isocaster default)
    type Row<'a> = (&'a str, &'a str, Option<(f64, f64)>, &'a str, f64);
    let rows_def: [Row; 8] = [
        ("Offset", "b", Some((0.01, 0.1)), "m", p.b),
        ("Radius of wheel", "r", Some((0.01, 0.1)), "m", p.r),
        ("Thickness of wheel", "t", Some((0.025, 0.036)), "m", p.t),
        ("Radius of base", "h", Some((0.2, 0.4)), "m", p.h),
        ("Mass of link 1", "m1", Some((1.0, 2.6)), "kg", p.m1),
        ("Mass of link 2", "m2", Some((3.0, 4.6)), "kg", p.m2),
        ("Mass of link 3", "m3", Some((10.0, 50.0)), "kg", p.m3),
        ("Width of link 3 (not in the thesis)", "w", None, "m", p.w),
    ];
    let mut md = String::from(
        "| Parameter | Key | Minimum | Maximum | Unit | isocaster default (`CasterParams::thesis()`) |\n\
         |---|---|---|---|---|---|\n",
    );
    let mut rows = Vec::new();
    let mut all_in = true;
    for (name, key, range, unit, def) in rows_def {
        let (lo, hi) = range.map_or(("—".to_string(), "—".to_string()), |(a, b)| {
            (ten_digits(a), ten_digits(b))
        });
        let inside = range.is_none_or(|(a, b)| def >= a && def <= b);
        all_in &= inside;
        let _ = writeln!(
            md,
            "| {name} | `{key}` | {lo} | {hi} | {unit} | {} |",
            ten_digits(def)
        );
        rows.push(vec![
            name.to_string(),
            key.to_string(),
            range.map_or(String::new(), |r| ten_digits(r.0)),
            range.map_or(String::new(), |r| ten_digits(r.1)),
            unit.to_string(),
            ten_digits(def),
            inside.to_string(),
        ]);
    }
    md.push_str(
        "\nGrids over b and r in this directory cover 0.01–0.1 m in steps of 0.005 m; h \
         sweeps cover 0.2–0.4 m in steps of 0.005 m.\n",
    );
    files.csv(
        "table4_1.csv",
        &[
            "parameter",
            "key",
            "min",
            "max",
            "unit",
            "isocaster_default",
            "default_in_range",
        ],
        &rows,
    )?;
    Ok(vec![Entry {
        id: "Table 4.1".into(),
        title: "The ranges of the parameters of interest".into(),
        files: files.take(),
        claim: "Ranges: b, r 0.01–0.1 m; t 0.025–0.036 m; h 0.2–0.4 m; m1 1–2.6 kg; m2 3–4.6 kg; \
                m3 10–50 kg. The figures use h 0.325 m, r 0.06 m, b 0.02 m, m 1/3/50 kg \
                (Fig. 4.12)."
            .into(),
        computed: "isocaster's `CasterParams::thesis()` is that design, with t 0.03 m (inside the \
                   range; the thesis never states t) and w 0.1 m (the thesis never gives the width \
                   of link 3, SPEC errata). The SPEC's Table 1 lists the same ranges."
            .into(),
        verdict: Verdict::from_bool(all_in),
        why: "The thesis's plots use r 0.06 m but Appendix A sizes the motors for r 0.0625 m \
              (a 125 mm wheel); isocaster's thesis design keeps 0.06 m, \
              `problems/thesis-appendix-a.json` 0.0625 m."
            .into(),
        numbers: vec![],
        extra: md,
    }])
}

fn appendix_a(out: &Path) -> Result<Vec<Entry>> {
    let file = Path::new("problems/thesis-appendix-a.json");
    let text = include_str!("../problems/thesis-appendix-a.json");
    let pf = spec::parse(text, file)?;
    let d = pf.validate(file)?;
    let s = d
        .sizing
        .as_ref()
        .context("thesis-appendix-a.json has no sizing block")?;
    let z = sizing::size(&d.caster, d.wheel_count(), s);
    let mut files = Files::new(out);
    // (key, quantity, equation, printed, computed, unit)
    let items: [(&str, &str, &str, f64, f64, &str); 9] = [
        (
            "F_rolling",
            "rolling resistance F_rolling",
            "A.1",
            78.4,
            z.drive.force,
            "N",
        ),
        (
            "T_rolling",
            "rolling torque T_rolling",
            "A.2",
            4.9,
            z.drive.wheel_torque,
            "N m",
        ),
        (
            "drive_motor_torque_before_safety",
            "drive motor torque, before safety factor",
            "A.5",
            0.4083,
            z.drive.motor_torque_before_safety,
            "N m",
        ),
        (
            "drive_motor_torque",
            "drive motor torque, safety factor 2",
            "A.5",
            0.8166,
            z.drive.motor_torque,
            "N m",
        ),
        (
            "drive_motor_rpm",
            "drive motor speed",
            "A.6",
            2200.0,
            z.drive.motor_speed_rpm,
            "rpm",
        ),
        (
            "F_steering",
            "friction force F_steering",
            "A.3",
            784.0,
            z.steer.force,
            "N",
        ),
        (
            "T_steering",
            "steering torque T_steering",
            "A.4",
            14.896,
            z.steer.wheel_torque,
            "N m",
        ),
        (
            "steer_motor_torque",
            "steering motor torque",
            "A.7",
            0.1986,
            z.steer.motor_torque,
            "N m",
        ),
        (
            "steer_motor_rpm",
            "steering motor speed",
            "A.8",
            2250.0,
            z.steer.motor_speed_rpm,
            "rpm",
        ),
    ];
    let mut rows = Vec::new();
    let mut md = String::from(
        "| Quantity | Eq. | Thesis (printed) | isocaster | Unit | Relative difference |\n\
         |---|---|---|---|---|---|\n",
    );
    let mut worst: f64 = 0.0;
    let mut numbers = Vec::new();
    for (key, name, eq, printed, computed, unit) in items {
        let rel = (computed - printed) / printed;
        worst = worst.max(rel.abs());
        let _ = writeln!(
            md,
            "| {name} | {eq} | {} | {} | {unit} | {} |",
            ten_digits(printed),
            significant(computed, 6),
            if rel == 0.0 {
                "0".to_string()
            } else {
                format!("{rel:.1e}")
            }
        );
        rows.push(vec![
            key.to_string(),
            name.to_string(),
            eq.to_string(),
            ten_digits(printed),
            ten_digits(computed),
            unit.to_string(),
            ten_digits(rel),
        ]);
        numbers.push((key.to_string(), computed));
    }
    files.csv(
        "appendix_a.csv",
        &[
            "key",
            "quantity",
            "equation",
            "thesis_printed",
            "isocaster",
            "unit",
            "relative_difference",
        ],
        &rows,
    )?;
    let gears = format!(
        "gear ratios {} (drive, 4 × 3) and {} (steering, 1.5 × 50)",
        ten_digits(z.drive.gear_ratio),
        ten_digits(z.steer.gear_ratio)
    );
    numbers.push(("worst_relative_difference".into(), worst));
    Ok(vec![Entry {
        id: "Appendix A".into(),
        title: "Motor sizing of the powered caster wheel (A.1–A.8)".into(),
        files: files.take(),
        claim: "F_rolling = 0.08 × 100 × 9.8 = 78.4 N; T_rolling = 78.4 × 0.0625 = 4.9 N m; \
                drive motor 4.9/12 = 0.4083 N m, \"multiplied with safety factor of 2 [...] \
                0.8166 N m\"; 60 (1.2/π × 0.125) × 12 = 2200 rpm; F_steering = 0.8 × 100 × 9.8 = \
                784 N; T_steering = 784 × 0.019 = 14.896 N m; steering motor 14.896/75 = \
                0.1986 N m; 60 (0.5 × 75) = 2250 rpm."
            .into(),
        computed: format!(
            "`sizing::size` on `problems/thesis-appendix-a.json` (g 9.8, payload 100 kg, \
             load on one wheel, link masses excluded, r 0.0625 m, swivel distance 0.019 m, \
             {gears}): see the table; the largest relative difference is {w:.1e}.",
            w = worst
        ),
        verdict: Verdict::from_bool(worst < 2e-4),
        why: "Agree to the thesis's printing: 2200.2 rpm is printed 2200, and 0.81667 N m is \
              printed 0.8166 (truncated, not rounded). Conventions the thesis leaves implicit \
              (SPEC errata): it states 25 kg per wheel but computes with the whole 100 kg \
              (`load_sharing: single`); the swivel distance 0.019 m is not the design offset \
              0.02 m; the wheel radius 0.0625 m is not the 0.06 m of the chapter 4 plots; the \
              steering motor gets no safety factor while the drive motor gets 2."
            .into(),
        numbers,
        extra: md,
    }])
}

// ---------------------------------------------------------------------------
// README
// ---------------------------------------------------------------------------

fn anchor(id: &str) -> String {
    id.chars()
        .filter_map(|c| {
            if c.is_alphanumeric() {
                Some(c.to_ascii_lowercase())
            } else if c == ' ' || c == '-' {
                Some('-')
            } else {
                None
            }
        })
        .collect()
}

fn readme_text(entries: &[Entry]) -> String {
    let mut s = String::new();
    let agree = entries
        .iter()
        .filter(|e| e.verdict == Verdict::Agree)
        .count();
    let _ = write!(
        s,
        "# The thesis's figures and tables, recomputed\n\n\
         Written by `isocaster reproduce` (`isocaster::reproduce::reproduce`) from the library \
         alone; every figure is an SVG with the CSV data behind it, in this directory. Source: \
         Maung Than Zaw, \"Kinematic and Dynamic Analysis of Mobile Robot\" (NUS, 2003), \
         chapters 3–4 and Appendix A; the thesis's figures are not in its text, so each one is \
         recomputed from its caption and prose and compared with what the prose claims.\n\n\
         **Conventions.** Design: the thesis's b 0.02, r 0.06, h 0.325, t 0.03 m, w 0.1 m, \
         m1/m2/m3 1/3/50 kg (`CasterParams::thesis()`) unless an entry says otherwise. Wheel i \
         (from 1) sits at β_i = 360° (i − 1)/N, its steering axis at h (−cos β_i, sin β_i); \
         φ = 0 points the wheel at the base centre. *Heading* steering (\"translational motion, \
         all wheels face the same direction\") is φ_i = a − β_i for heading a; *common* steering \
         is φ_i = a for every wheel. κ is λ_max/λ_min of a symmetric matrix or σ_max/σ_min of a \
         Jacobian. Grids over b and r: 0.01–0.1 m in 0.005 m steps; colour scales are \
         logarithmic and shared by the panels of one figure. Which Jacobian the kinematic \
         figures use is discussed under Fig. 3.3.\n\n\
         **Verdicts:** {agree} agree, {differ} differ (of {n}).\n\n\
         | Figure / table | What | Verdict |\n|---|---|---|\n",
        differ = entries.len() - agree,
        n = entries.len(),
    );
    for e in entries {
        let _ = writeln!(
            s,
            "| [{}](#{}) | {} | {} |",
            e.id,
            anchor(&e.id),
            e.title,
            e.verdict.as_str()
        );
    }
    for e in entries {
        let _ = write!(
            s,
            "\n## {}\n\n*{}*\n\n**Thesis:** {}\n\n**isocaster:** {}\n\n**Verdict: {}.**",
            e.id,
            e.title,
            e.claim,
            e.computed,
            e.verdict.as_str()
        );
        if !e.why.is_empty() {
            let _ = write!(s, " {}", e.why);
        }
        s.push_str("\n\n");
        if !e.extra.is_empty() {
            s.push_str(&e.extra);
            s.push('\n');
        }
        let links: Vec<String> = e.files.iter().map(|f| format!("[{f}]({f})")).collect();
        let _ = writeln!(s, "**Files:** {}", links.join(", "));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn order_and_anchor() {
        assert!(order_key("Fig. 3.3") < order_key("Fig. 3.10"));
        assert!(order_key("Fig. 4.21") < order_key("Appendix A"));
        assert!(order_key("Fig. 4.21") < order_key("Table 4.1"));
        assert!(order_key("Figs. 3.11–3.12") < order_key("Fig. 4.3"));
        assert_eq!(anchor("Figs. 3.11–3.12"), "figs-311312");
    }
}

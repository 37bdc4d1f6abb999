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
//!
//! Layout: `claims` holds what the thesis says (quotes, titles,
//! thresholds) apart from the analyses that test it: `wheel_kinematics`
//! (Figs. 3.3-3.10), `two_link` (3.9, 4.21), `simulation` (3.11-3.16),
//! `wheel_dynamics` (4.3-4.10), `augmented` (4.12-4.19), `tables` (Table
//! 4.1, Appendix A), on helpers in `common` (the b-r grid, h-sweeps, CNPP
//! and heatmap figures, the files of an entry). This file has the entry
//! types, the run and the README.

use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, ensure};
use nalgebra::{DMatrix, Matrix2};
use rayon::prelude::*;
use serde::Serialize;

use crate::format::{degrees, deviation, significant, ten_digits};
use crate::io::write_atomic;
use crate::kinematics::{self, Ellipse};
use crate::linalg::Sym2;
use crate::model::{self, CasterParams};
use crate::objective::{self, ObjectiveConfig, Workspace};
use crate::opspace;
use crate::plot::{self, Heatmap, LineOpts, Look, Panel, Series};
use crate::simulate::{self, Simulation, SimulationSpec};
use crate::sizing;
use crate::spec;

mod augmented;
mod claims;
mod common;
mod simulation;
mod tables;
mod two_link;
mod wheel_dynamics;
mod wheel_kinematics;

use augmented::*;
use claims::Claim;
use common::*;
use simulation::*;
use tables::*;
use two_link::*;
use wheel_dynamics::*;
use wheel_kinematics::*;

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
    /// The entry with `why` (a caveat, or why the numbers differ).
    #[must_use]
    pub(crate) fn with_why(mut self, why: impl Into<String>) -> Self {
        self.why = why.into();
        self
    }

    /// The entry with its key numbers.
    #[must_use]
    pub(crate) fn with_numbers(mut self, numbers: Vec<(String, f64)>) -> Self {
        self.numbers = numbers;
        self
    }

    /// The entry with Markdown placed after it (a table).
    #[must_use]
    pub(crate) fn with_extra(mut self, extra: String) -> Self {
        self.extra = extra;
        self
    }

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

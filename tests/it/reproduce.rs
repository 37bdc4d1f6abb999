//! `isocaster::reproduce`: the thesis's figures and tables recomputed.
//!
//! One run into `CARGO_TARGET_TMPDIR` is shared by the tests (it takes a
//! fraction of a second in release mode): every file the README links
//! exists, is non-empty and parses (CSV with the `csv` crate, SVG documents);
//! the README has an entry for every figure and table of the brief; and the
//! key numbers are the thesis checks of `tests/it/math.rs` and SPEC 3 and 5.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use isocaster::reproduce::{Report, Verdict, reproduce};

use crate::common::{SvgElement, stdout, svg_elements, svg_texts};
use crate::golden::{appendix_a, kappa, spec5};

fn run() -> &'static (PathBuf, Report) {
    static RUN: OnceLock<(PathBuf, Report)> = OnceLock::new();
    RUN.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("reproduce");
        let _ = std::fs::remove_dir_all(&dir);
        let report = reproduce(&dir, &|_| {}).expect("reproduce runs");
        (dir, report)
    })
}

fn readme(dir: &Path) -> String {
    std::fs::read_to_string(dir.join("README.md")).expect("README.md written")
}

/// Relative link targets `](target)` of a Markdown text, anchors left out.
fn links(md: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = md;
    while let Some(i) = rest.find("](") {
        rest = &rest[i + 2..];
        if let Some(j) = rest.find(')') {
            let target = &rest[..j];
            if !target.starts_with('#') && !target.contains("://") {
                out.push(target.to_string());
            }
            rest = &rest[j..];
        }
    }
    out
}

fn number(report: &Report, id: &str, key: &str) -> f64 {
    report
        .entry(id)
        .unwrap_or_else(|| panic!("no entry {id}"))
        .number(key)
        .unwrap_or_else(|| panic!("entry {id} has no number {key}"))
}

#[test]
fn every_linked_file_exists_and_parses() {
    let (dir, report) = run();
    let md = readme(dir);
    let linked = links(&md);
    assert!(linked.len() > 40, "only {} links", linked.len());
    for f in &linked {
        let path = dir.join(f);
        let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(!bytes.is_empty(), "{f} is empty");
        if f.ends_with(".svg") {
            let text = String::from_utf8(bytes).expect("SVG is UTF-8");
            assert!(text.starts_with("<svg"), "{f} does not start with <svg");
            assert!(text.trim_end().ends_with("</svg>"), "{f} is not closed");
        } else if f.ends_with(".csv") {
            let mut rdr = csv::Reader::from_path(&path).expect("CSV opens");
            let width = rdr.headers().expect("CSV header").len();
            assert!(width >= 2, "{f}: header too short");
            let mut rows = 0;
            for rec in rdr.records() {
                let rec = rec.unwrap_or_else(|e| panic!("{f}: {e}"));
                assert_eq!(rec.len(), width, "{f}: ragged row");
                rows += 1;
            }
            assert!(rows > 0, "{f} has no rows");
        } else {
            panic!("unexpected file type {f}");
        }
    }
    // The README links exactly the files written, and the report lists them.
    let linked: BTreeSet<String> = linked.into_iter().collect();
    let listed: BTreeSet<String> = report
        .files()
        .into_iter()
        .filter(|f| f != "README.md")
        .collect();
    assert_eq!(linked, listed, "README links vs Report::files");
    let on_disk: BTreeSet<String> = std::fs::read_dir(dir)
        .expect("output directory")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n != "README.md")
        .collect();
    assert_eq!(on_disk, listed, "files on disk vs Report::files");
    // Every figure has an SVG and its CSV.
    for e in &report.entries {
        assert!(
            e.files.iter().any(|f| f.ends_with(".csv")),
            "{}: no CSV",
            e.id
        );
        if e.id.starts_with("Fig") {
            assert!(
                e.files.iter().any(|f| f.ends_with(".svg")),
                "{}: no SVG",
                e.id
            );
        }
    }
}

#[test]
fn readme_has_an_entry_per_figure_and_table() {
    let (dir, report) = run();
    let md = readme(dir);
    let headings: Vec<&str> = md.lines().filter(|l| l.starts_with("## ")).collect();
    let has = |label: &str| {
        headings.iter().any(|h| {
            h.split(|c: char| !(c.is_ascii_digit() || c == '.'))
                .any(|tok| tok.trim_end_matches('.') == label)
        })
    };
    let figures = [
        "3.3", "3.4", "3.6", "3.7", "3.9", "3.10", "3.11", "3.12", "3.13", "3.14", "3.15", "3.16",
        "4.3", "4.4", "4.6", "4.8", "4.10", "4.12", "4.13", "4.14", "4.15", "4.16", "4.17", "4.18",
        "4.19", "4.21",
    ];
    for f in figures {
        assert!(has(f), "no README entry for Fig. {f}");
    }
    assert!(headings.iter().any(|h| h.contains("Table 4.1")));
    assert!(headings.iter().any(|h| h.contains("Appendix A")));
    assert_eq!(headings.len(), report.entries.len());
    for e in &report.entries {
        let section = md
            .split("\n## ")
            .find(|s| s.starts_with(&e.id))
            .unwrap_or_else(|| panic!("no section for {}", e.id));
        for part in ["**Thesis:**", "**isocaster:**", "**Verdict: ", "**Files:**"] {
            assert!(section.contains(part), "{}: missing {part}", e.id);
        }
        assert!(
            section.contains(&format!("**Verdict: {}.**", e.verdict.as_str())),
            "{}: verdict not in README",
            e.id
        );
        assert!(!e.claim.is_empty() && !e.computed.is_empty());
        if e.verdict == Verdict::Differ {
            assert!(!e.why.is_empty(), "{}: differs without a reason", e.id);
        }
    }
}

/// Fig. 4.15: six wheels coincide with three (exactly) and seven with five
/// (to 6e-5). In both figures the lower of each pair is drawn wide and
/// first, the upper on top of it dashed or dotted (two different dash
/// lengths) with markers, and the legend says which coincide.
#[test]
fn fig4_15_coinciding_curves_are_distinguishable() {
    let (dir, _) = run();
    for f in ["fig4_15.svg", "fig4_15_lines.svg"] {
        let svg = std::fs::read_to_string(dir.join(f)).unwrap();
        let texts = svg_texts(&svg);
        for t in [
            "3 wheels",
            "5 wheels",
            "6 wheels (coincides with 3)",
            "7 wheels (coincides with 5)",
        ] {
            assert!(texts.iter().any(|x| x == t), "{f}: legend lacks {t:?}");
        }
        let lines = svg_elements(&svg, "polyline");
        let colours = |pick: &dyn Fn(&SvgElement) -> bool| -> BTreeSet<String> {
            lines
                .iter()
                .filter(|e| pick(e))
                .map(|e| e.attr("stroke").to_string())
                .collect()
        };
        // The lower curves: one long wide polyline each (3 and 5 wheels).
        let wide = colours(&|e| e.attr("stroke-width") == "6" && e.points().len() >= 300);
        assert_eq!(wide.len(), 2, "{f}: wide curves {wide:?}");
        // The upper curves: dashes (short polylines), 40 or more each.
        let dashes = |c: &str| -> Vec<&SvgElement> {
            lines
                .iter()
                .filter(|e| e.attr("stroke") == c && (2..100).contains(&e.points().len()))
                .collect()
        };
        let dashed: Vec<String> = colours(&|e| e.attr("stroke-width") == "2")
            .into_iter()
            .filter(|c| dashes(c).len() >= 40)
            .collect();
        assert_eq!(dashed.len(), 2, "{f}: dashed curves {dashed:?}");
        assert!(dashed.iter().all(|c| !wide.contains(c)), "{f}");
        // Different dash lengths: the median dash of one is at least twice the other's.
        let median_dash = |c: &str| {
            let mut l: Vec<f64> = dashes(c)
                .iter()
                .map(|e| {
                    let p = e.points();
                    p.windows(2)
                        .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
                        .sum::<f64>()
                })
                .collect();
            l.sort_by(f64::total_cmp);
            l[l.len() / 2]
        };
        let (a, b) = (median_dash(&dashed[0]), median_dash(&dashed[1]));
        assert!(a.max(b) >= 2.0 * a.min(b), "{f}: dashes {a} and {b} px");
        // Markers on the upper curves (every 20th of 360 samples).
        let polygons = svg_elements(&svg, "polygon");
        for c in &dashed {
            let n = polygons.iter().filter(|p| p.attr("fill") == c).count();
            assert!(n >= 18, "{f}: {n} markers of {c}");
        }
        // Drawn after (on top of) the wide curves.
        let first = |cs: &dyn Fn(&str) -> bool| {
            lines
                .iter()
                .filter(|e| cs(e.attr("stroke")) && e.points().len() >= 2)
                .map(|e| e.order)
                .min()
                .unwrap()
        };
        let last_wide = lines
            .iter()
            .filter(|e| e.attr("stroke-width") == "6" && e.points().len() >= 300)
            .map(|e| e.order)
            .max()
            .unwrap();
        assert!(
            first(&|c| dashed.iter().any(|d| d == c)) > last_wide,
            "{f}: a dashed curve is drawn under a wide one"
        );
    }
}

#[test]
fn key_numbers() {
    let (_, r) = run();
    // Fig. 4.15: four wheels are the worst of N = 3..7; two polar wheels are
    // the single wheel; six equal three; seven beat five (thesis: the reverse).
    let kmax = |n: usize| number(r, "Fig. 4.15", &format!("kappa_max_{n}"));
    for n in [3, 5, 6, 7] {
        assert!(kmax(4) > kmax(n), "N=4 {} vs N={n} {}", kmax(4), kmax(n));
    }
    assert!((kmax(4) - kappa::FIG_4_15_N4).abs() < kappa::TOL);
    assert!(kmax(7) < kmax(5));
    assert!(kmax(2) > kmax(4));
    assert!(number(r, "Fig. 4.15", "six_vs_three") < 1e-12);
    assert_eq!(r.entry("Fig. 4.15").unwrap().verdict, Verdict::Differ);
    // Fig. 4.17: not isotropic at 45 degrees.
    assert!((number(r, "Fig. 4.17", "kappa_45") - kappa::FIG_4_17_45).abs() < kappa::TOL);
    assert_eq!(r.entry("Fig. 4.17").unwrap().verdict, Verdict::Differ);
    // Fig. 4.14: the Dynamically Isotropic Configuration theorem.
    let k = |c: &str| number(r, "Fig. 4.14", &format!("kappa_{c}"));
    assert!((k("a") - k("b")).abs() < 1e-12 && k("a") > 1.5);
    assert!((k("c") - 1.0).abs() < 1e-9 && (k("d") - 1.0).abs() < 1e-9);
    // Fig. 4.3: the single wheel is never isotropic; kappa(0) and kappa(90 deg).
    assert!(number(r, "Fig. 4.3", "kappa_min") > 1.0);
    assert!((number(r, "Fig. 4.3", "kappa_thesis_phi0") - kappa::FIG_4_3_PHI0).abs() < kappa::TOL);
    assert!(
        (number(r, "Fig. 4.3", "kappa_thesis_phi90") - kappa::FIG_4_3_PHI90).abs() < kappa::TOL
    );
    assert!(number(r, "Fig. 4.3", "mirror_deviation") < 1e-9);
    // Fig. 3.6: three, four and five wheels have the same kinematic kappa.
    assert!(number(r, "Fig. 3.6", "spread_across_n") < 1e-9);
    // Fig. 4.10: five wheels vary least between directions.
    let spread = |id: &str| number(r, id, "spread_mean");
    assert!(spread("Fig. 4.10") < spread("Fig. 4.6") && spread("Fig. 4.10") < spread("Fig. 4.8"));
    // SPEC 5: the simulations' final angles.
    let phi = |id: &str, w: usize| number(r, id, &format!("final_phi_wheel{w}"));
    let rot = "Figs. 3.15–3.16";
    let stop = spec5::thesis_rotation_rest();
    for (id, want) in [
        ("Figs. 3.11–3.12", spec5::X_FINAL),
        ("Figs. 3.13–3.14", spec5::Y_FINAL),
        (rot, [stop; 4]),
    ] {
        for (w, target) in (1..=4).zip(want) {
            assert!(
                (phi(id, w) - target).abs() < spec5::TOL,
                "{id} wheel {w}: {} vs {target}",
                phi(id, w)
            );
        }
    }
    assert_eq!(r.entry(rot).unwrap().verdict, Verdict::Differ);
    // Appendix A (SPEC 3).
    let a = |k: &str| number(r, "Appendix A", k);
    let close = |v: f64, want: f64, tol: f64| (v - want).abs() <= tol;
    assert!(close(a("F_rolling"), appendix_a::F_ROLL, 1e-9));
    assert!(close(a("T_rolling"), appendix_a::T_ROLL, 1e-9));
    assert!(close(
        a("drive_motor_torque_before_safety"),
        appendix_a::DRIVE_MOTOR_TORQUE_BEFORE_SAFETY,
        1e-9
    ));
    assert!(close(
        a("drive_motor_torque"),
        appendix_a::DRIVE_MOTOR_TORQUE,
        1e-9
    ));
    assert!(close(a("drive_motor_rpm"), appendix_a::DRIVE_RPM, 0.05));
    assert!(close(a("F_steering"), appendix_a::F_STEER, 1e-9));
    assert!(close(a("T_steering"), appendix_a::T_STEER, 1e-9));
    assert!(close(
        a("steer_motor_torque"),
        appendix_a::STEER_MOTOR_TORQUE,
        1e-9
    ));
    assert!(close(a("steer_motor_rpm"), appendix_a::STEER_RPM, 1e-9));
    assert_eq!(r.entry("Appendix A").unwrap().verdict, Verdict::Agree);
}

#[test]
fn deterministic_and_overwrites() {
    let (dir, _) = run();
    let tmp = tempfile::tempdir().expect("tempdir");
    let again = reproduce(tmp.path(), &|_| {}).expect("second run");
    assert_eq!(
        readme(dir),
        readme(tmp.path()),
        "README differs between runs"
    );
    // Running again into the same directory overwrites cleanly.
    let lines = std::cell::RefCell::new(Vec::new());
    let third =
        reproduce(tmp.path(), &|s| lines.borrow_mut().push(s.to_string())).expect("third run");
    assert_eq!(again.files(), third.files());
    assert!(
        lines.borrow().len() >= 10,
        "progress lines: {:?}",
        lines.borrow()
    );
    for f in again.files() {
        let a = std::fs::read(dir.join(&f)).expect("first");
        let b = std::fs::read(tmp.path().join(&f)).expect("second");
        assert_eq!(a, b, "{f} differs between runs");
    }
}

#[test]
fn cli_command_writes_the_same_entries() {
    let (_, report) = run();
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("thesis");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_isocaster"))
        .args(["reproduce", "--quiet", "--json", "--out"])
        .arg(&out)
        .output()
        .expect("isocaster runs");
    assert!(
        o.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(
        o.stderr.is_empty(),
        "--quiet printed {:?}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON on stdout");
    let _: Vec<crate::schema::ReproduceEntry> =
        crate::schema::parse("reproduce --json", &stdout(&o));
    let ids: Vec<&str> = v
        .as_array()
        .expect("a list of entries")
        .iter()
        .map(|e| e["id"].as_str().expect("id"))
        .collect();
    let want: Vec<&str> = report.entries.iter().map(|e| e.id.as_str()).collect();
    assert_eq!(ids, want);
    assert!(out.join("README.md").is_file());
}

//! `report.html` (issue 12 item 7) rendered in headless Chromium: the DOM
//! shows the numbers and the names, and the page is not blank.

use crate::common::*;

use std::path::{Path, PathBuf};
use std::process::Command;

fn chromium() -> Option<PathBuf> {
    for name in ["chromium", "chromium-browser", "google-chrome"] {
        if let Ok(o) = Command::new("sh")
            .args(["-c", &format!("command -v {name}")])
            .output()
        {
            let p = String::from_utf8_lossy(&o.stdout).trim().to_string();
            if o.status.success() && !p.is_empty() {
                return Some(PathBuf::from(p));
            }
        }
    }
    None
}

/// Runs headless Chromium on `page` with `args` (no network, own profile).
fn headless(chrome: &Path, page: &Path, args: &[&str]) -> std::process::Output {
    let profile = tempfile::tempdir().unwrap();
    Command::new(chrome)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
            "--hide-scrollbars",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .args(args)
        .arg(format!("file://{}", page.display()))
        .output()
        .unwrap()
}

/// Size of the PNG screenshot of `page` at 1366 x 2400 (a laptop's width).
fn screenshot_bytes(chrome: &Path, page: &Path, dir: &Path, name: &str) -> u64 {
    let png = dir.join(name);
    let o = headless(
        chrome,
        page,
        &[
            &format!("--screenshot={}", png.display()),
            "--window-size=1366,2400",
        ],
    );
    assert!(
        png.exists(),
        "no screenshot: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    bytes.len() as u64
}

/// The text of every element `sel` matches in `doc`, whitespace folded.
fn texts(doc: &scraper::Html, sel: &str) -> Vec<String> {
    let sel = scraper::Selector::parse(sel).unwrap();
    doc.select(&sel)
        .map(|e| {
            e.text()
                .collect::<String>()
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect()
}

/// The cells (`th` and `td`) of every table row of `doc`, whitespace folded.
fn row_cells(doc: &scraper::Html) -> Vec<Vec<String>> {
    let tr = scraper::Selector::parse("tr").unwrap();
    let cell = scraper::Selector::parse("th, td").unwrap();
    doc.select(&tr)
        .map(|r| {
            r.select(&cell)
                .map(|c| {
                    c.text()
                        .collect::<String>()
                        .split_whitespace()
                        .collect::<Vec<_>>()
                        .join(" ")
                })
                .collect()
        })
        .collect()
}

/// The DOM of a report (of result `r`) shows the objective and kappa max,
/// every constraint in a table cell, every active entry (a variable at a
/// bound with its value and unit in a cell), the motor sheet and the "why"
/// sections as headings, the motor names' column headers and the four
/// plots as inline SVG.
fn dom_checks(html: &str, r: &serde_json::Value) {
    let doc = scraper::Html::parse_document(html);
    let e = &r["result"]["evaluation"];
    let cells = texts(&doc, "td");
    let body = texts(&doc, "body").join(" ");
    for key in ["objective", "kappa_max"] {
        let v = e["metrics"][key].as_f64().unwrap();
        let s = isocaster::report::table::num(v, 10);
        assert!(cells.iter().any(|c| c.contains(&s)), "{key} {s} not shown");
    }
    let constraints = e["constraints"].as_array().unwrap();
    assert!(constraints.len() >= 4);
    for c in constraints {
        let name = c["name"].as_str().unwrap();
        assert!(cells.iter().any(|c| c == name), "{name} not shown");
    }
    let active = r["result"]["active"].as_array().unwrap();
    assert!(!active.is_empty());
    for a in active {
        let name = a["name"].as_str().unwrap();
        assert!(
            cells.iter().any(|c| c == name),
            "{name} not in the active table"
        );
        // A variable at a bound shows its value with its unit.
        if a["kind"] == "bound" {
            let unit = isocaster::optimize::active::variable_unit(name);
            let v = isocaster::report::table::num(a["value"].as_f64().unwrap(), 6);
            let shown = format!("{v} {unit}");
            assert!(cells.contains(&shown), "{name}: {shown} not shown");
        }
    }
    let headings = texts(&doc, "h2").join(" | ");
    assert!(
        headings.contains("Motor sheet") && headings.contains("Why the optimum is here"),
        "{headings}"
    );
    // Each fact once (issue 21 item 7): the wall time in one sentence, the
    // motor sheet without the sections the page shows elsewhere.
    let wall = format!("{:.3} s", r["result"]["wall_time_s"].as_f64().unwrap());
    assert_eq!(body.matches(&wall).count(), 1, "wall time {wall}");
    let h3 = texts(&doc, "h3");
    for once in ["Constraints", "Design parameters", "Motor combinations"] {
        assert!(!h3.iter().any(|h| h == once), "{once} twice: {h3:?}");
    }
    // The constraint table has value, limit and margin of a motor constraint.
    let rows = row_cells(&doc);
    let drive_row = rows
        .iter()
        .find(|t| t[0] == "drive_peak_torque" && t.len() == 7)
        .expect("drive_peak_torque row");
    assert!(
        drive_row[1].starts_with("peak drive motor torque [N m]"),
        "{drive_row:?}"
    );
    let g = drive_row[4].parse::<f64>().unwrap();
    assert_eq!(
        drive_row[5],
        format!("{:+.1} %", -100.0 * g),
        "{drive_row:?}"
    );
    // The top view: base.svg under the design.
    let top = scraper::Selector::parse("figure.top svg").unwrap();
    assert_eq!(doc.select(&top).count(), 1, "no top view");
    assert!(h3.iter().any(|h| h == "Top view"), "{h3:?}");
    // What holds each free variable: a row each, a bound's says so.
    let vars: Vec<&String> = r["variables"]
        .as_object()
        .unwrap()
        .keys()
        .filter(|k| !k.ends_with("_motor"))
        .collect();
    assert!(vars.len() >= 3, "{vars:?}");
    let holds: Vec<&Vec<String>> = rows
        .iter()
        .skip_while(|t| t[..] != ["variable", "value", "held by", "why"])
        .skip(1)
        .take(vars.len())
        .collect();
    assert_eq!(holds.len(), vars.len(), "{rows:?}");
    let mut shown: Vec<&String> = holds.iter().map(|r| &r[0]).collect();
    shown.sort();
    assert_eq!(shown, vars, "{holds:?}");
    for row in &holds {
        assert!(!row[2].is_empty() && !row[3].is_empty(), "{row:?}");
    }
    for a in active.iter().filter(|a| a["kind"] == "bound") {
        let name = a["name"].as_str().unwrap();
        let which = a["bound"].as_str().unwrap();
        let row = holds.iter().find(|r| r[0] == name).unwrap();
        assert_eq!(row[2], format!("its {which} bound"), "{row:?}");
    }
    let svg = scraper::Selector::parse("svg").unwrap();
    assert!(
        doc.select(&svg).count() >= 4,
        "cnpp, convergence, two motor plots"
    );
    assert!(body.contains("drive motor") && body.contains("steer motor"));
}

#[test]
fn report_html_renders_with_the_numbers_in_chromium() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let o = run(&[
        "optimize",
        root()
            .join("problems/catalogue-motors.json")
            .to_str()
            .unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let page = out.join("report.html");
    let html = std::fs::read_to_string(&page).unwrap();
    // Self-contained: nothing to fetch.
    for bad in ["http://", "https://", "<script", "<link", "src="] {
        let hits: Vec<&str> = html
            .match_indices(bad)
            .map(|(i, _)| &html[i.saturating_sub(40)..(i + 60).min(html.len())])
            .filter(|ctx| !ctx.contains("www.w3.org/2000/svg"))
            .collect();
        assert!(hits.is_empty(), "report.html refers outside: {hits:?}");
    }
    let r: serde_json::Value = crate::schema::read_result(&out.join("result.json"));

    // The DOM checks run on the DOM Chromium rendered; without Chromium on
    // the raw page as an HTML5 parser builds its DOM (the page has no
    // script, so the two agree), and CI, which installs Chromium
    // (.ci/run), fails without it.
    let chrome = chromium();
    let dom = match &chrome {
        Some(chrome) => {
            let o = headless(chrome, &page, &["--dump-dom"]);
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            String::from_utf8_lossy(&o.stdout).to_string()
        }
        None => {
            assert!(
                std::env::var_os("CI").is_none(),
                "CI is set but chromium is not installed: the report must be rendered there"
            );
            eprintln!("note: chromium not found: DOM checks on the raw report.html, no screenshot");
            html.clone()
        }
    };
    dom_checks(&dom, &r);
    // The checks can fail: a page without the constraints table fails them.
    let cut = html.replace("<td>drive_peak_torque</td>", "<td>?</td>");
    assert!(
        std::panic::catch_unwind(|| dom_checks(&cut, &r)).is_err(),
        "the DOM checks missed a constraint"
    );
    let Some(chrome) = chrome else { return };

    // Not blank: the screenshot of the report is far larger than the one of
    // an empty page of the same size (a uniform PNG compresses to nothing).
    let blank = dir.path().join("blank.html");
    std::fs::write(&blank, "<!DOCTYPE html><html><body></body></html>").unwrap();
    let empty = screenshot_bytes(&chrome, &blank, dir.path(), "blank.png");
    let full = screenshot_bytes(&chrome, &page, dir.path(), "report.png");
    assert!(full > 10 * empty, "report {full} B vs blank {empty} B");
}

/// User strings are escaped: a name with markup stays text.
#[test]
fn report_html_escapes_user_strings() {
    let dir = tempfile::tempdir().unwrap();
    let src = std::fs::read_to_string(root().join("problems/thesis-four-wheel.json")).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&src).unwrap();
    v["name"] = "x<b>bold&y".into();
    v["description"] = "<script>alert(1)</script>".into();
    let f = dir.path().join("p.json");
    std::fs::write(&f, v.to_string()).unwrap();
    let out = dir.path().join("r");
    let o = run(&[
        "optimize",
        f.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(!html.contains("<script>") && !html.contains("<b>bold"));
    // Also inside the inline SVG titles.
    assert!(!html.contains("x<b"), "unescaped name");
    assert!(html.contains("&lt;script&gt;alert(1)&lt;/script&gt;"));
    assert!(html.contains("x&lt;b&gt;bold&amp;y"));
}

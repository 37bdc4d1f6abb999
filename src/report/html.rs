//! `report.html`: one self-contained page per result (issue 12 item 7):
//! inline CSS and SVG, nothing loaded from the network. Every user string
//! (names, descriptions, notes) goes through [`escape`].

use std::fmt::Write;

use crate::evaluate::Evaluation;
use crate::spec::DesignFile;

use super::table::num;

/// `s` with `& < > " '` replaced by their HTML entities.
#[must_use]
pub fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            _ => o.push(c),
        }
    }
    o
}

const CSS: &str = "body{font-family:system-ui,-apple-system,'Segoe UI',sans-serif;max-width:1100px;margin:1.5em auto;padding:0 1em;color:#222;line-height:1.4}
h1{font-size:1.6em;margin-bottom:.2em}h2{font-size:1.25em;border-bottom:1px solid #ddd;padding-bottom:.2em;margin-top:1.6em}h3{font-size:1.05em}
table{border-collapse:collapse;margin:.5em 0 1em;font-size:.92em}th,td{border:1px solid #ccc;padding:.25em .6em}th{background:#f3f3f3;text-align:left}
td.n{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}.ok{color:#1a7f37;font-weight:600}.bad{color:#c62828;font-weight:600}
.desc{color:#555}.plots{display:flex;flex-wrap:wrap;gap:1em}figure{margin:0;flex:1 1 480px;max-width:100%}figure svg{width:100%;height:auto;border:1px solid #eee}
figcaption{font-size:.85em;color:#555}figure.top{max-width:640px}.wide{overflow-x:auto}.note{color:#8a5a00}";

fn row(s: &mut String, cells: &[String], numeric: &[bool]) {
    s.push_str("<tr>");
    for (i, c) in cells.iter().enumerate() {
        if numeric.get(i).copied().unwrap_or(false) {
            let _ = write!(s, "<td class=\"n\">{c}</td>");
        } else {
            let _ = write!(s, "<td>{c}</td>");
        }
    }
    s.push_str("</tr>\n");
}

fn head(s: &mut String, cols: &[&str]) {
    s.push_str("<table><tr>");
    for c in cols {
        let _ = write!(s, "<th>{}</th>", escape(c));
    }
    s.push_str("</tr>\n");
}

/// Inline Markdown text as HTML: escaped, backticks dropped, `**bold**`
/// as `<strong>`.
fn inline(t: &str) -> String {
    let e = escape(&t.replace('`', ""));
    let parts: Vec<&str> = e.split("**").collect();
    if parts.len() < 3 {
        return e;
    }
    let mut o = String::with_capacity(e.len() + 16);
    for (i, p) in parts.iter().enumerate() {
        if i % 2 == 1 && i + 1 < parts.len() {
            let _ = write!(o, "<strong>{p}</strong>");
        } else {
            if i % 2 == 1 {
                o.push_str("**");
            }
            o.push_str(p);
        }
    }
    o
}

/// `md` without its `## {name}` sections (each up to the next `## ` heading).
#[must_use]
pub fn without_sections(md: &str, names: &[&str]) -> String {
    let mut o = String::with_capacity(md.len());
    let mut skip = false;
    for line in md.split_inclusive('\n') {
        if let Some(h) = line.trim_end().strip_prefix("## ") {
            skip = names.contains(&h);
        }
        if !skip {
            o.push_str(line);
        }
    }
    o
}

/// Markdown (the subset `motors.md` uses: `#` headings, `|` tables, `-`
/// lists, paragraphs, `**bold**`) as HTML, every text escaped.
#[must_use]
pub fn markdown_to_html(md: &str) -> String {
    let mut s = String::new();
    let mut in_table = false;
    let mut in_list = false;
    let mut header = false;
    for line in md.lines() {
        let l = line.trim();
        if !l.starts_with('|') && in_table {
            s.push_str("</table></div>\n");
            in_table = false;
        }
        if !l.starts_with("- ") && in_list {
            s.push_str("</ul>\n");
            in_list = false;
        }
        if let Some(t) = l.strip_prefix('|') {
            let cells: Vec<&str> = t.trim_end_matches('|').split('|').map(str::trim).collect();
            if cells.iter().all(|c| c.chars().all(|ch| "-: ".contains(ch))) {
                continue; // the separator row
            }
            if !in_table {
                s.push_str("<div class=\"wide\"><table>");
                in_table = true;
                header = true;
            }
            s.push_str("<tr>");
            for c in cells {
                let tag = if header { "th" } else { "td" };
                let _ = write!(s, "<{tag}>{}</{tag}>", inline(c));
            }
            s.push_str("</tr>\n");
            header = false;
        } else if let Some(t) = l.strip_prefix("- ") {
            if !in_list {
                s.push_str("<ul>");
                in_list = true;
            }
            let _ = write!(s, "<li>{}</li>", inline(t));
        } else if let Some(t) = l.strip_prefix("## ") {
            let _ = writeln!(s, "<h3>{}</h3>", escape(t));
        } else if l.starts_with("# ") {
            // The page has its own headings.
        } else if !l.is_empty() {
            let _ = writeln!(s, "<p>{}</p>", inline(l));
        }
    }
    if in_table {
        s.push_str("</table></div>\n");
    }
    if in_list {
        s.push_str("</ul>\n");
    }
    s
}

/// An SVG document as an inline element (drops an XML declaration).
fn inline_svg(svg: &str) -> &str {
    match svg.find("<svg") {
        Some(i) => &svg[i..],
        None => "",
    }
}

/// The simulator export beside a physical-model result (SPEC 12).
#[derive(Clone, Debug, PartialEq)]
pub enum Simulation {
    /// Written: the base's MJCF file and the scene's path (as given to `optimize`).
    Exported { model: String, scene: String },
    /// Not written, and why.
    NotExported(String),
}

/// What [`report_html`] shows beside the result file and its evaluation.
#[derive(Clone, Copy, Debug, Default)]
pub struct Parts<'a> {
    /// The motor sheet (Markdown) when the design is sized. The page shows
    /// its Design parameters, Constraints and Motor combinations sections
    /// elsewhere, once: they are left out of it here.
    pub motors_md: Option<&'a str>,
    /// The motor sheet's checks ([`crate::motors::checks`]): the value,
    /// limit and margin of each constraint that involves a motor, in the
    /// page's constraint table.
    pub checks: &'a [crate::motors::Check],
    /// `base.svg`, shown under the design as its top view.
    pub top_view: Option<&'a str>,
    /// What holds each free variable at the optimum.
    pub holds: &'a [crate::optimize::active::Hold],
    /// `(caption, SVG text)` of the other plots, in display order.
    pub plots: &'a [(String, String)],
    /// The MuJoCo export beside a physical-model result.
    pub sim: Option<&'a Simulation>,
}

/// The sections of the motor sheet that the page shows elsewhere.
const SHOWN_ELSEWHERE: [&str; 3] = ["Design parameters", "Constraints", "Motor combinations"];

/// The page of a result: `rf` the result file, `e` its evaluation, and
/// the [`Parts`] around them. Each fact once: the motor combinations in
/// one table, the constraints in one (with value, limit and margin where
/// a motor is involved), the evaluations and wall time in one sentence.
#[must_use]
pub fn report_html(rf: &DesignFile, e: &Evaluation, parts: &Parts<'_>) -> String {
    let Parts {
        motors_md,
        checks,
        top_view,
        holds,
        plots,
        sim,
    } = *parts;
    let mut s = String::new();
    let name = escape(&e.name);
    let _ = write!(
        s,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
         <title>{name}: isocaster report</title><style>{CSS}</style></head><body>\n\
         <h1>{name}</h1>\n"
    );
    if let Some(d) = &rf.description {
        let _ = writeln!(s, "<p class=\"desc\">{}</p>", escape(d));
    }
    let r = rf.result.as_ref();
    if let Some(r) = r {
        let _ = writeln!(
            s,
            "<p>Optimised by {} (seed {}), {} evaluations in {:.3} s. Result: <span class=\"{}\">{}</span>.</p>",
            escape(&r.solver),
            r.seed,
            r.evaluations,
            r.wall_time_s,
            if e.feasible { "ok" } else { "bad" },
            if e.feasible {
                "feasible"
            } else {
                "NOT feasible"
            }
        );
    }

    s.push_str("<h2>Objective</h2>\n");
    head(&mut s, &["quantity", "value"]);
    let m = &e.metrics;
    let objective = match crate::evaluate::objective_unit(m.metric) {
        "" => "objective (w_max κ_max + w_mean κ_mean)".to_string(),
        unit => format!("objective (w_max max + w_mean mean of 1 / capability) [{unit}]"),
    };
    for (k, v) in [
        (objective.as_str(), m.objective),
        ("κ max (condition number, worst direction)", m.kappa_max),
        ("κ mean", m.kappa_mean),
        ("κ min", m.kappa_min),
    ] {
        row(&mut s, &[escape(k), num(v, 10)], &[false, true]);
    }
    if m.constant {
        row(
            &mut s,
            &[
                "worst angle".into(),
                format!("none: κ is constant over {}", m.steering.noun()),
            ],
            &[false, false],
        );
    } else {
        row(
            &mut s,
            &["worst angle [°]".into(), num(m.worst_angle_deg, 10)],
            &[false, true],
        );
    }
    row(
        &mut s,
        &[
            "metric, steering".into(),
            format!("{}, {}", m.metric.as_str(), m.steering.as_str()),
        ],
        &[false, false],
    );
    s.push_str("</table>\n");

    s.push_str("<h2>Design</h2>\n");
    head(&mut s, &["parameter", "value", "unit"]);
    for (k, v, u) in super::summary::design_params(e) {
        row(
            &mut s,
            &[k.into(), num(v, 8), u.into()],
            &[false, true, false],
        );
    }
    let angles: Vec<String> = e.wheels.angles_deg.iter().map(|a| num(*a, 6)).collect();
    row(
        &mut s,
        &[
            format!("wheel angles ({} wheels)", e.wheels.count),
            angles.join(", "),
            "°".into(),
        ],
        &[false, true, false],
    );
    row(
        &mut s,
        &[
            "stability margin".into(),
            num(e.stability_margin, 6),
            crate::stability::MARGIN_UNIT.into(),
        ],
        &[false, true, false],
    );
    s.push_str("</table>\n");
    if let Some(svg) = top_view {
        let _ = writeln!(
            s,
            "<h3>Top view</h3>\n<figure class=\"top\">{}<figcaption>base.svg: the base from above: outline, swept circles, wheels and support polygon at the worst sample, centre of mass</figcaption></figure>",
            inline_svg(svg)
        );
    }

    s.push_str("<h2>Constraints</h2>\n");
    if e.constraints.is_empty() {
        s.push_str("<p>No constraint applies.</p>\n");
    } else {
        s.push_str("<p>Margin = -g: for an upper bound 1 - value / limit, for a lower bound 1 - limit / value; under 10 % it is flagged.</p>\n");
        head(
            &mut s,
            &[
                "constraint",
                "what is bounded",
                "value",
                "limit",
                "g (met when ≤ 0)",
                "margin",
                "status",
            ],
        );
        for c in &e.constraints {
            let check = checks.iter().find(|k| k.name == c.name);
            let st = if !c.satisfied {
                "<span class=\"bad\">violated</span>".to_string()
            } else if let Some(f) = check
                .map(crate::motors::Check::flag)
                .or_else(|| {
                    footprint_check(&c.name).map(|_| crate::motors::margin_flag(-100.0 * c.value))
                })
                .filter(|f| !f.is_empty())
            {
                format!("<span class=\"ok\">met</span>, {}", inline(&f))
            } else {
                "<span class=\"ok\">met</span>".to_string()
            };
            let kappa_limit = rf.constraints.as_ref().and_then(|k| k.kappa_max);
            let (what, value, limit, margin) = match check
                .map(|k| (k.what, k.value, k.limit))
                .or_else(|| derived_check(&c.name, c.value, kappa_limit))
            {
                Some((what, value, limit)) => (
                    escape(what),
                    num(value, 6),
                    num(limit, 6),
                    format!("{:+.1} %", -100.0 * c.value),
                ),
                None => footprint_check(&c.name).map_or_else(Default::default, |what| {
                    (
                        escape(what),
                        String::new(),
                        String::new(),
                        format!("{:+.1} %", -100.0 * c.value),
                    )
                }),
            };
            row(
                &mut s,
                &[
                    escape(&c.name),
                    what,
                    value,
                    limit,
                    num(c.value, 6),
                    margin,
                    st,
                ],
                &[false, false, true, true, true, true, false],
            );
        }
        s.push_str("</table>\n");
    }

    if let Some(r) = r {
        s.push_str("<h2>Why the optimum is here: active set</h2>\n");
        if r.active.is_empty() {
            s.push_str("<p>No constraint is active and no variable is at a bound: the optimum is interior.</p>\n");
        } else {
            let of = match r.tie_break.as_ref().filter(|t| t.decided) {
                Some(t) => format!(
                    "of {} (the tie-break that chose this design among the optima: <code>objective.tie_break</code>)",
                    escape(&t.objective)
                ),
                None => "of the objective".to_string(),
            };
            let _ = writeln!(
                s,
                "<p>Sensitivity: the decrease {of} per unit of relaxation (a Lagrange-multiplier estimate from the KKT conditions).</p>"
            );
            head(
                &mut s,
                &["kind", "name", "value", "sensitivity", "unit", "meaning"],
            );
            for a in &r.active {
                let kind = match &a.bound {
                    Some(b) => format!("{} bound", escape(b)),
                    None => escape(&a.kind),
                };
                row(
                    &mut s,
                    &[
                        kind,
                        escape(&a.name),
                        if a.kind == "constraint" {
                            num(a.value, 6)
                        } else {
                            escape(&crate::format::with_unit(
                                num(a.value, 6),
                                crate::optimize::active::variable_unit(&a.name),
                            ))
                        },
                        num(a.sensitivity, 4),
                        escape(&a.unit),
                        escape(&a.explanation),
                    ],
                    &[false, false, true, true, false, false],
                );
            }
            s.push_str("</table>\n");
        }
        if !holds.is_empty() {
            s.push_str("<h3>What holds each variable</h3>\n");
            head(&mut s, &["variable", "value", "held by", "why"]);
            for h in holds {
                row(
                    &mut s,
                    &[
                        escape(&h.name),
                        escape(&crate::format::with_unit(
                            num(h.value, 6),
                            crate::optimize::active::variable_unit(&h.name),
                        )),
                        escape(&h.held_by),
                        escape(&h.why),
                    ],
                    &[false, true, false, false],
                );
            }
            s.push_str("</table>\n");
        }
        for n in &r.notes {
            let _ = writeln!(s, "<p class=\"note\">note: {}</p>", escape(n));
        }
    }

    if let Some(r) = r.filter(|r| !r.candidates.is_empty()) {
        s.push_str("<h2>Motor choice: every combination</h2>\n");
        head(&mut s, &super::summary::CANDIDATE_COLUMNS);
        for c in &r.candidates {
            let tight = match (&c.tightest_constraint, c.tightest_value) {
                (Some(n), Some(g)) => format!("{} (g = {})", escape(n), num(g, 3)),
                (Some(n), None) => escape(n),
                _ => String::new(),
            };
            row(
                &mut s,
                &[
                    super::summary::rank_cell(c),
                    escape(c.motors.drive_motor.as_deref().unwrap_or("-")),
                    escape(c.motors.steer_motor.as_deref().unwrap_or("-")),
                    c.objective.map_or_else(
                        || super::summary::status_cell(c),
                        |o| num(o, 10) + &escape(&super::summary::tie_break_cell(c)),
                    ),
                    super::summary::feasible_cell(c, "no"),
                    tight,
                ],
                &[true, false, false, true, false, false],
            );
        }
        s.push_str("</table>\n");
    }
    match sim {
        Some(Simulation::Exported { model, scene }) => {
            let _ = writeln!(
                s,
                "<h2>Simulate it in MuJoCo</h2>\n<p>This directory holds the base as MJCF, \
                 <code>{}</code>, and <code>scene.xml</code>, the base resting on a floor \
                 with the tyre-floor friction; its mass matrix is the physical model's. \
                 Open it (after <code>pip install mujoco</code>):</p>\n\
                 <pre>python -m mujoco.viewer --mjcf={}</pre>",
                escape(model),
                escape(scene)
            );
        }
        Some(Simulation::NotExported(why)) => {
            let _ = writeln!(
                s,
                "<h2>Simulate it in MuJoCo</h2>\n<p>Not exported: {}</p>",
                escape(why)
            );
        }
        None => {}
    }
    if let Some(md) = motors_md {
        s.push_str("<h2>Motor sheet</h2>\n");
        s.push_str(&markdown_to_html(&without_sections(md, &SHOWN_ELSEWHERE)));
    }

    if !plots.is_empty() {
        s.push_str("<h2>Plots</h2>\n<div class=\"plots\">\n");
        for (cap, svg) in plots {
            let _ = writeln!(
                s,
                "<figure>{}<figcaption>{}</figcaption></figure>",
                inline_svg(svg),
                escape(cap)
            );
        }
        s.push_str("</div>\n");
    }
    let _ = write!(
        s,
        "<p class=\"desc\">Written by isocaster {}.</p>\n</body></html>\n",
        env!("CARGO_PKG_VERSION")
    );
    s
}

/// What, value and limit of a constraint that the motor sheet leaves out,
/// recovered from its `g`: `kappa_max` (`g = kappa_max / limit - 1`,
/// `kappa_limit` the file's `constraints.kappa_max`) and `upright`
/// (`g = -d_min / h`, the value `d_min / h` against 0). `None` for the
/// others.
fn derived_check(name: &str, g: f64, kappa_limit: Option<f64>) -> Option<(&'static str, f64, f64)> {
    match name {
        "kappa_max" => kappa_limit.map(|l| {
            (
                "worst condition number over the samples <= constraints.kappa_max",
                l * (1.0 + g),
                l,
            )
        }),
        "upright" => Some((
            "distance of the centre of mass inside the contact hull at rest, worst sample [of h] >= 0",
            -g,
            0.0,
        )),
        _ => None,
    }
}

/// What the footprint constraints bound, for the constraint table (their
/// `g` is relative to the swept circle, so no one value and limit stand
/// for them; the margin is `-g`).
fn footprint_check(name: &str) -> Option<&'static str> {
    match name {
        "caster_inside" => Some(
            "every swept circle (radius s) with the clearance c inside the outline: (s + c - distance to the outline) / (s + c) <= 0, worst caster",
        ),
        "caster_clearance" => Some(
            "neighbouring swept circles clear of each other by c: (2 s + c - distance of the steering axes) / (2 s + c) <= 0, closest pair",
        ),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    /// The footprint rows say what they bound; other names get nothing.
    #[test]
    fn footprint_rows_say_what_they_bound() {
        assert!(
            super::footprint_check("caster_inside")
                .unwrap()
                .contains("outline")
        );
        assert!(
            super::footprint_check("caster_clearance")
                .unwrap()
                .contains("clear of each other")
        );
        assert!(super::footprint_check("upright").is_none());
    }

    /// `kappa_max` and `upright` rows get their value and limit back from
    /// `g` (limit 1.8 and g = -0.25: kappa 1.35; g = -0.0375: d_min = 0.0375 h).
    #[test]
    fn kappa_max_and_upright_rows_recover_value_and_limit() {
        let (_, v, l) = super::derived_check("kappa_max", -0.25, Some(1.8)).unwrap();
        assert!((v - 1.35).abs() < 1e-12 && l == 1.8, "{v} {l}");
        assert!(super::derived_check("kappa_max", -0.25, None).is_none());
        let (_, v, l) = super::derived_check("upright", -0.0375, None).unwrap();
        assert!((v - 0.0375).abs() < 1e-15 && l == 0.0, "{v} {l}");
        assert!(super::derived_check("caster_inside", -0.2, Some(1.8)).is_none());
    }

    use super::*;

    #[test]
    fn escapes_markup() {
        assert_eq!(
            escape("<a href=\"x\">&'"),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;"
        );
    }

    #[test]
    fn markdown_tables_become_html_tables() {
        let h = markdown_to_html("# T\n\n| a | b |\n|---|---:|\n| 1 | <2> |\n\n- x\n");
        assert_eq!(h.matches("<table>").count(), 1);
        assert!(h.contains("<th>a</th><th>b</th>"));
        assert!(h.contains("<td>&lt;2&gt;</td>"));
        assert!(h.contains("<li>x</li>"));
        assert!(!h.contains("---"));
    }
}

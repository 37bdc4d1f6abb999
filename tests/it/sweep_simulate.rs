//! Runs the real `isocaster` binary: `sweep` (grid, CSV, plots, agreement
//! with `evaluate`, thread independence, bad input) and `simulate` (SPEC 5
//! final angles, files, bad input).

use crate::common::*;
use crate::golden::spec5;

use std::path::{Path, PathBuf};
use std::process::Output;

use isocaster::kinematics::{augmented_inverse, condition_number};
use isocaster::model::{CasterParams, polar_angles};
use isocaster::objective::ObjectiveConfig;

fn ok(o: &Output) {
    assert_eq!(o.status.code(), Some(0), "stderr: {}", stderr(o));
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Header and rows of a CSV file, parsed with the `csv` crate.
fn read_csv(path: &Path) -> (Vec<String>, Vec<csv::StringRecord>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r.records().map(|x| x.unwrap()).collect();
    (header, rows)
}

fn col(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"))
}

fn num(row: &csv::StringRecord, i: usize) -> f64 {
    row[i]
        .parse()
        .unwrap_or_else(|_| panic!("not a number: {:?}", &row[i]))
}

const SWEEP_COLUMNS: [&str; 7] = [
    "kappa_max",
    "kappa_mean",
    "objective",
    "kinematic",
    "stability_margin",
    "feasible",
    "tightest_constraint",
];

#[test]
fn sweep_one_axis_writes_steps_rows_and_a_line_plot() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("s");
    let o = run(&[
        "sweep",
        "problems/thesis-four-wheel.json",
        "--x",
        "b:0.01:0.1:7",
        "--out",
        s(&out),
    ]);
    ok(&o);
    let (h, rows) = read_csv(&out.join("sweep.csv"));
    let mut want = vec!["b".to_string(), "metric_objective".to_string()];
    want.extend(SWEEP_COLUMNS.iter().map(|c| c.to_string()));
    assert_eq!(h, want);
    assert_eq!(rows.len(), 7);
    let text = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    assert_eq!(text.lines().count(), 8, "header + 7 rows");
    // Linearly spaced, both ends included; metric column = objective column.
    let xs: Vec<f64> = rows.iter().map(|r| num(r, 0)).collect();
    assert_eq!(xs[0], 0.01);
    assert_eq!(xs[6], 0.1);
    for (i, x) in xs.iter().enumerate() {
        assert!((x - (0.01 + 0.015 * i as f64)).abs() < 1e-15, "{xs:?}");
    }
    for r in &rows {
        assert_eq!(num(r, 1), num(r, col(&h, "objective")));
        assert!(num(r, col(&h, "kinematic")) >= 1.0);
        assert!(matches!(&r[col(&h, "feasible")], "true" | "false"));
    }
    let svg = std::fs::read_to_string(out.join("sweep.svg")).unwrap();
    assert!(svg.starts_with("<svg") || svg.contains("<svg"));
    assert!(svg.contains("caster offset [m]"), "axis label with unit");
    // The curve is the data: read against the plot's own tick labels, each
    // vertex is (b, objective) of its row; the highest vertex is the row of
    // the largest objective, the lowest the smallest, and as the objective
    // falls with b the curve descends (pixel y grows) left to right.
    let title = svg_texts(&svg)[0].clone();
    let plot = svg_plots(&svg, &[&title]).remove(0);
    assert_eq!(plot.series.len(), 1, "one curve: {:?}", plot.series);
    let curve = &plot.series[0];
    assert_eq!(curve.len(), 7);
    let data: Vec<(f64, f64)> = rows.iter().map(|r| (num(r, 0), num(r, 1))).collect();
    assert_draws(&plot, curve, &data, "sweep.svg");
    let arg = |v: &[f64], max: bool| {
        (0..v.len())
            .reduce(|a, b| if (v[b] > v[a]) == max { b } else { a })
            .unwrap()
    };
    let objs: Vec<f64> = data.iter().map(|d| d.1).collect();
    let ys: Vec<f64> = curve.iter().map(|p| p.1).collect();
    assert_eq!(
        arg(&ys, false),
        arg(&objs, true),
        "top of the curve = largest objective"
    );
    assert_eq!(
        arg(&ys, true),
        arg(&objs, false),
        "bottom = smallest objective"
    );
    assert!(objs.windows(2).all(|w| w[1] < w[0]));
    assert!(ys.windows(2).all(|w| w[1] >= w[0]), "{ys:?}");
    assert!(curve.windows(2).all(|w| w[1].0 > w[0].0));
    let err = stderr(&o);
    assert!(err.contains("best"), "summary on stderr: {err}");
}

#[test]
fn sweep_two_axes_writes_steps_squared_rows_and_a_heatmap() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("s");
    let o = run(&[
        "sweep",
        "problems/motor-limits.json",
        "--x",
        "b:0.01:0.1:5",
        "--y",
        "r:0.02:0.1:4",
        "--metric",
        "kappa_max",
        "--out",
        s(&out),
        "--quiet",
    ]);
    ok(&o);
    assert!(stderr(&o).is_empty(), "--quiet: {}", stderr(&o));
    let (h, rows) = read_csv(&out.join("sweep.csv"));
    assert_eq!(&h[..3], ["b", "r", "metric_kappa_max"]);
    assert_eq!(h.len(), 10);
    assert_eq!(rows.len(), 20);
    // x outer, y inner.
    for (i, r) in rows.iter().enumerate() {
        let (ix, iy) = (i / 4, i % 4);
        // CSV cells carry 10 significant digits.
        assert!((num(r, 0) - (0.01 + 0.0225 * ix as f64)).abs() < 1e-11);
        assert!((num(r, 1) - (0.02 + 0.08 / 3.0 * iy as f64)).abs() < 1e-11);
        assert_eq!(num(r, 2), num(r, col(&h, "kappa_max")));
    }
    // This problem has motor ratings: some points are infeasible and the
    // heatmap marks them.
    let feasible: Vec<&str> = rows.iter().map(|r| &r[col(&h, "feasible")]).collect();
    assert!(feasible.contains(&"false") && feasible.contains(&"true"));
    let svg = std::fs::read_to_string(out.join("sweep.svg")).unwrap();
    assert!(svg.contains("infeasible"), "mask legend");
    assert!(svg.contains("wheel radius [m]"), "y label with unit");
    assert!(svg.contains("κ max"), "colour bar label");
    assert!(
        svg.matches("<rect").count() >= 20,
        "one cell per grid point"
    );
    // One cell per grid point, where the axes' tick labels put (b, r); the
    // infeasible points share the mask's colour, which no feasible point has,
    // and the best feasible point is outlined.
    let title = svg_texts(&svg)[0].clone();
    let plot = svg_plots(&svg, &[&title]).remove(0);
    let rects = svg_elements(&svg, "rect");
    let frame = rects
        .iter()
        .find(|r| r.attr("fill") == "none" && r.attr("stroke") == "#3C3C3C")
        .expect("the plot's frame");
    let f = |e: &SvgElement, k: &str| e.attr(k).parse::<f64>().unwrap();
    let inside = |e: &SvgElement| {
        f(e, "x") >= f(frame, "x")
            && f(e, "y") >= f(frame, "y")
            && f(e, "x") + f(e, "width") <= f(frame, "x") + f(frame, "width") + 1.0
            && f(e, "y") + f(e, "height") <= f(frame, "y") + f(frame, "height") + 1.0
    };
    let cells: Vec<&SvgElement> = rects
        .iter()
        .filter(|r| r.attr("fill") != "none" && inside(r))
        .collect();
    assert_eq!(cells.len(), 20, "{cells:?}");
    let centre = |e: &SvgElement| {
        (
            axis_value(&plot.x_ticks, f(e, "x") + f(e, "width") / 2.0),
            axis_value(&plot.y_ticks, f(e, "y") + f(e, "height") / 2.0),
        )
    };
    let (db, dr) = (
        axis_per_pixel(&plot.x_ticks) * 2.0,
        axis_per_pixel(&plot.y_ticks) * 2.0,
    );
    let cell_of = |b: f64, r: f64| -> &SvgElement {
        let found: Vec<&SvgElement> = cells
            .iter()
            .copied()
            .filter(|c| {
                let (cb, cr) = centre(c);
                (cb - b).abs() <= db && (cr - r).abs() <= dr
            })
            .collect();
        assert_eq!(found.len(), 1, "cell of ({b}, {r})");
        found[0]
    };
    let mut mask = std::collections::BTreeSet::new();
    let mut shown = std::collections::BTreeSet::new();
    let mut best: Option<(f64, f64, f64)> = None;
    for row in &rows {
        let (b, r, k) = (num(row, 0), num(row, 1), num(row, 2));
        let fill = cell_of(b, r).attr("fill").to_string();
        if &row[col(&h, "feasible")] == "true" {
            shown.insert(fill);
            if best.is_none_or(|x| k < x.2) {
                best = Some((b, r, k));
            }
        } else {
            mask.insert(fill);
        }
    }
    assert_eq!(mask.len(), 1, "one mask colour: {mask:?}");
    assert!(mask.is_disjoint(&shown), "{mask:?} {shown:?}");
    let (bb, br, _) = best.unwrap();
    let c = cell_of(bb, br);
    assert!(
        svg_elements(&svg, "rect")
            .iter()
            .any(|o| o.attr("fill") == "none"
                && o.attr("x") == c.attr("x")
                && o.attr("y") == c.attr("y")
                && o.attr("width") == c.attr("width")),
        "the best point ({bb}, {br}) is outlined"
    );
}

/// Writes `file` with the design parameters `set` replaced, for `evaluate`.
fn modified(file: &str, set: &[(&str, f64)], dir: &Path, tag: &str) -> PathBuf {
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(root().join(file)).unwrap()).unwrap();
    for (k, x) in set {
        v["design"][*k] = serde_json::json!(x);
    }
    let p = dir.join(format!("{tag}.json"));
    std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    p
}

#[test]
fn sweep_values_agree_with_evaluate_at_three_grid_points() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("s");
    let file = "problems/thesis-four-wheel.json";
    ok(&run(&[
        "sweep",
        file,
        "--x",
        "b:0.012:0.09:6",
        "--y",
        "m3:10:50:5",
        "--out",
        s(&out),
        "--quiet",
    ]));
    let (h, rows) = read_csv(&out.join("sweep.csv"));
    assert_eq!(rows.len(), 30);
    for &i in &[0usize, 13, 29] {
        let r = &rows[i];
        let (b, m3) = (num(r, 0), num(r, 1));
        let p = modified(file, &[("b", b), ("m3", m3)], t.path(), &format!("p{i}"));
        let o = run(&["evaluate", s(&p), "--json"]);
        ok(&o);
        let e: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        let close = |name: &str, want: f64| {
            let got = num(r, col(&h, name));
            assert!(
                // The CSV's 10 digits of b and m3 move the point by 1e-10.
                (got - want).abs() <= 1e-8,
                "point {i} {name}: sweep {got} vs evaluate {want}"
            );
        };
        close("kappa_max", e["metrics"]["kappa_max"].as_f64().unwrap());
        close("kappa_mean", e["metrics"]["kappa_mean"].as_f64().unwrap());
        close("objective", e["metrics"]["objective"].as_f64().unwrap());
        close(
            "metric_objective",
            e["metrics"]["objective"].as_f64().unwrap(),
        );
        close("stability_margin", e["stability_margin"].as_f64().unwrap());
        assert_eq!(
            &r[col(&h, "feasible")],
            e["feasible"].as_bool().unwrap().to_string(),
            "point {i}"
        );
        assert_eq!(
            &r[col(&h, "tightest_constraint")],
            e["tightest_constraint"].as_str().unwrap_or(""),
            "point {i}"
        );
        // The kinematic condition number against the SVD of Jaug^-1.
        let caster = CasterParams {
            b,
            m3,
            ..CasterParams {
                r: 0.0625,
                ..CasterParams::thesis()
            }
        };
        let betas = polar_angles(4);
        let cfg = ObjectiveConfig::default();
        let want = (0..cfg.samples)
            .map(|k| {
                let a = cfg.angle(k);
                let phis: Vec<f64> = betas.iter().map(|&be| cfg.steering_angle(a, be)).collect();
                condition_number(&augmented_inverse(&caster, &betas, &phis))
            })
            .fold(0.0_f64, f64::max);
        let got = num(r, col(&h, "kinematic"));
        assert!(
            // 10 digits in the CSV, of the value and of the point.
            (got / want - 1.0).abs() < 1e-8,
            "point {i} kinematic: {got} vs {want}"
        );
    }
}

#[test]
fn sweep_is_independent_of_the_thread_count() {
    let t = tempfile::tempdir().unwrap();
    let mut outs = Vec::new();
    for (k, (env, threads)) in [
        (Some("1"), None),
        (Some("2"), None),
        (None, Some("1")),
        (None, Some("2")),
    ]
    .into_iter()
    .enumerate()
    {
        let out = t.path().join(format!("s{k}"));
        let mut args = vec![
            "sweep",
            "problems/motor-limits.json",
            "--x",
            "r:0.02:0.1:9",
            "--y",
            "h:0.2:0.4:7",
            "--metric",
            "kinematic",
            "--out",
            s(&out),
            "--quiet",
        ];
        if let Some(n) = threads {
            args.extend(["--threads", n]);
        }
        let envs: Vec<(&str, &str)> = env.map(|n| ("RAYON_NUM_THREADS", n)).into_iter().collect();
        ok(&run_env(&args, &envs));
        outs.push((
            std::fs::read(out.join("sweep.csv")).unwrap(),
            std::fs::read(out.join("sweep.svg")).unwrap(),
        ));
    }
    assert_eq!(outs[0].0.iter().filter(|&&c| c == b'\n').count(), 64);
    for o in &outs[1..] {
        assert!(o.0 == outs[0].0, "CSV differs between thread counts");
        assert!(o.1 == outs[0].1, "SVG differs between thread counts");
    }
}

#[test]
fn sweep_json_prints_the_grid() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("s");
    let o = run(&[
        "sweep",
        "problems/thesis-design.json",
        "--x",
        "h:0.2:0.4:5",
        "--metric",
        "kappa_mean",
        "--json",
        "--quiet",
        "--out",
        s(&out),
    ]);
    ok(&o);
    let j: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let _: crate::schema::Sweep = crate::schema::parse("sweep --json", &stdout(&o));
    assert_eq!(j["metric"], "kappa_mean");
    assert_eq!(j["x"]["name"], "h");
    assert_eq!(j["x"]["unit"], "m");
    assert_eq!(j["x"]["steps"], 5);
    assert_eq!(j["constrained"], false);
    let pts = j["points"].as_array().unwrap();
    assert_eq!(pts.len(), 5);
    let (h, rows) = read_csv(&out.join("sweep.csv"));
    // JSON keeps full precision, the CSV 10 significant digits.
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs();
    for (p, r) in pts.iter().zip(&rows) {
        assert!(same(p["x"].as_f64().unwrap(), num(r, 0)));
        assert!(same(
            p["value"].as_f64().unwrap(),
            num(r, col(&h, "kappa_mean"))
        ));
        assert_eq!(p["feasible"], true, "no constraints: feasible");
        assert!(p["tightest_constraint"].is_null());
    }
    // The best point is the smallest value.
    let best = j["best"].as_u64().unwrap() as usize;
    let v: Vec<f64> = pts.iter().map(|p| p["value"].as_f64().unwrap()).collect();
    assert!(v.iter().all(|&x| x >= v[best]));
}

#[test]
fn sweep_default_out_dir_is_results_name_sweep() {
    let t = tempfile::tempdir().unwrap();
    let file = root().join("problems/thesis-design.json");
    let o = bin()
        .args(["sweep", s(&file), "--x", "r:0.03:0.09:3", "--quiet"])
        .current_dir(t.path())
        .output()
        .unwrap();
    ok(&o);
    let dir = t.path().join("results/thesis-design/sweep");
    assert!(dir.join("sweep.csv").is_file());
    assert!(dir.join("sweep.svg").is_file());
}

fn bad(args: &[&str], want: &str) {
    let o = run(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: stderr {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: not one line: {err:?}");
    assert!(err.starts_with("error: "), "{args:?}: {err}");
    assert!(err.contains(want), "{args:?}: want {want:?} in {err}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
}

#[test]
fn sweep_bad_input_exits_2_with_one_line() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("never");
    let f = "problems/thesis-design.json";
    let o = s(&out);
    for (axis, want) in [
        (
            "q:0.01:0.1:5",
            "'--x <NAME:MIN:MAX:STEPS>': unknown parameter `q` (expected one of b, r, h",
        ),
        ("b:0.01:0.1:1", "'--x <NAME:MIN:MAX:STEPS>': STEPS"),
        ("b:0.01:0.1:0", "'--x <NAME:MIN:MAX:STEPS>': STEPS"),
        ("b:0.01:0.1:2.5", "'--x <NAME:MIN:MAX:STEPS>': STEPS"),
        (
            "b:0.1:0.1:5",
            "'--x <NAME:MIN:MAX:STEPS>': MIN must be less than MAX",
        ),
        (
            "b:0.1:0.01:5",
            "'--x <NAME:MIN:MAX:STEPS>': MIN must be less than MAX",
        ),
        ("b:0.01:0.1", "'--x <NAME:MIN:MAX:STEPS>': malformed axis"),
        ("b", "'--x <NAME:MIN:MAX:STEPS>': malformed axis"),
        (
            "b:0.01:0.1:5:7",
            "'--x <NAME:MIN:MAX:STEPS>': malformed axis",
        ),
        ("b:zero:0.1:5", "'--x <NAME:MIN:MAX:STEPS>': MIN"),
        ("b:0:0.1:5", "'--x <NAME:MIN:MAX:STEPS>': MIN"),
        ("m3:10:inf:5", "'--x <NAME:MIN:MAX:STEPS>': MAX"),
    ] {
        bad(&["sweep", f, "--x", axis, "--out", o], want);
    }
    bad(&["sweep", f, "--out", o], "--x");
    bad(
        &[
            "sweep",
            f,
            "--x",
            "b:0.01:0.1:3",
            "--y",
            "q:1:2:3",
            "--out",
            o,
        ],
        "'--y <NAME:MIN:MAX:STEPS>': unknown parameter `q`",
    );
    bad(
        &[
            "sweep",
            f,
            "--x",
            "b:0.01:0.1:3",
            "--y",
            "b:0.02:0.1:3",
            "--out",
            o,
        ],
        "--y: parameter `b` is already swept",
    );
    bad(
        &[
            "sweep",
            f,
            "--x",
            "b:0.01:0.1:3",
            "--threads",
            "0",
            "--out",
            o,
        ],
        "--threads",
    );
    bad(
        &[
            "sweep",
            "problems/nope.json",
            "--x",
            "b:0.01:0.1:3",
            "--out",
            o,
        ],
        "problems/nope.json",
    );
    assert!(!out.exists(), "nothing written on bad input");
}

// ---------------------------------------------------------------------------
// simulate
// ---------------------------------------------------------------------------

/// Final steering angles `phi_i(T)` from the CSV's last row, and the row count.
fn final_phis(csv: &Path, wheels: usize) -> (Vec<f64>, usize, Vec<String>) {
    let (h, rows) = read_csv(csv);
    let last = rows.last().unwrap();
    let phis = (1..=wheels)
        .map(|i| num(last, col(&h, &format!("phi_{i}"))))
        .collect();
    (phis, rows.len(), h)
}

#[test]
fn simulate_x_twist_ends_at_spec5_angles() {
    // SPEC 5: four polar wheels, x_dot = v from phi = 0: wheels 1, 3 stay at
    // 0, wheels 2, 4 go to -pi/2, +pi/2 within 1e-3 rad by t = 15 b / v.
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("sim");
    let (b, v) = (spec5::B, 0.5);
    let time = format!("{}", 15.0 * b / v);
    let o = run(&[
        "simulate",
        "problems/thesis-design.json",
        "--twist",
        "0.5,0,0",
        "--time",
        &time,
        "--out",
        s(&out),
    ]);
    ok(&o);
    let (phis, rows, h) = final_phis(&out.join("simulation.csv"), 4);
    assert_eq!(rows, 2001, "default 2000 steps: 2001 samples");
    let mut want = vec!["time".to_string()];
    for i in 1..=4 {
        for c in ["rho_dot", "rho", "phi_dot", "phi"] {
            want.push(format!("{c}_{i}"));
        }
    }
    assert_eq!(h, want);
    for (i, target) in spec5::X_FINAL.into_iter().enumerate() {
        assert!(
            (phis[i] - target).abs() < spec5::TOL,
            "wheel {}: phi {} vs {target}",
            i + 1,
            phis[i]
        );
    }
    // The last time is T; wheel 3 drives backwards (the thesis's "negative
    // velocity"), wheel 1 forwards.
    let (hh, all) = read_csv(&out.join("simulation.csv"));
    let last = all.last().unwrap();
    assert!((num(last, 0) - 0.6).abs() < 1e-15);
    assert!(num(last, col(&hh, "rho_dot_1")) > 0.0);
    assert!(num(last, col(&hh, "rho_dot_3")) < 0.0);
    for f in ["simulation.svg", "base.svg"] {
        let svg = std::fs::read_to_string(out.join(f)).unwrap();
        assert!(svg.contains("<svg"), "{f}");
    }
    let sim = std::fs::read_to_string(out.join("simulation.svg")).unwrap();
    for p in [
        "Drive rates",
        "Drive angles",
        "Steering rates",
        "Steering angles",
    ] {
        assert!(sim.contains(p), "panel {p}");
    }
    // Each panel draws its four wheels' columns of simulation.csv, in the
    // panel's units (steering in degrees), read against its tick labels;
    // wheel 2's steering angle ends at -90 degrees on the plot.
    let titles = [
        "Drive rates",
        "Drive angles",
        "Steering rates",
        "Steering angles",
    ];
    let plots = svg_plots(&sim, &titles);
    for (plot, (column, scale)) in plots.iter().zip([
        ("rho_dot", 1.0),
        ("rho", 1.0),
        ("phi_dot", 180.0 / std::f64::consts::PI),
        ("phi", 180.0 / std::f64::consts::PI),
    ]) {
        assert_eq!(plot.series.len(), 4, "{column}");
        for (i, curve) in plot.series.iter().enumerate() {
            let c = col(&hh, &format!("{column}_{}", i + 1));
            let data: Vec<(f64, f64)> =
                all.iter().map(|r| (num(r, 0), num(r, c) * scale)).collect();
            assert_draws(plot, curve, &data, &format!("{column}_{}", i + 1));
        }
    }
    let end = *plots[3].series[1].last().unwrap();
    let phi2 = axis_value(&plots[3].y_ticks, end.1);
    assert!(
        (phi2 + 90.0).abs() <= 1.5 * axis_per_pixel(&plots[3].y_ticks) + 0.1,
        "{phi2}"
    );
    let base = std::fs::read_to_string(out.join("base.svg")).unwrap();
    assert!(base.contains("initial") && base.contains("final"));
    // The table on stdout: one row per wheel with its final angle [deg].
    let text = stdout(&o);
    let finals: Vec<f64> = text
        .lines()
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            (f.len() == 5 && f[0].parse::<usize>().is_ok()).then(|| f[3].parse().unwrap())
        })
        .collect();
    assert_eq!(finals.len(), 4, "{text}");
    for (got, want) in finals.iter().zip(spec5::X_FINAL.map(f64::to_degrees)) {
        assert!((got - want).abs() < 0.06, "{text}");
    }
}

#[test]
fn simulate_rotation_takes_every_wheel_to_arccos_minus_b_over_h() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("sim");
    let o = run(&[
        "simulate",
        "problems/thesis-design.json",
        "--twist",
        "0,0,1",
        "--time",
        "3",
        "--steps",
        "3000",
        "--out",
        s(&out),
        "--json",
    ]);
    ok(&o);
    let want = spec5::thesis_rotation_rest();
    let (phis, rows, _) = final_phis(&out.join("simulation.csv"), 4);
    assert_eq!(rows, 3001);
    for (i, p) in phis.iter().enumerate() {
        assert!(
            (p - want).abs() < spec5::TOL,
            "wheel {}: {p} vs {want}",
            i + 1
        );
    }
    let j: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let _: crate::schema::Simulation = crate::schema::parse("simulate --json", &stdout(&o));
    let w = j["wheels"].as_array().unwrap();
    assert_eq!(w.len(), 4);
    for (k, x) in w.iter().enumerate() {
        assert_eq!(x["wheel"], k + 1);
        assert!((x["final_rad"].as_f64().unwrap() - phis[k]).abs() < 1e-9);
        assert!((x["final_deg"].as_f64().unwrap() - want.to_degrees()).abs() < 0.06);
    }
    assert_eq!(j["steps"], 3000);
}

#[test]
fn simulate_starts_from_the_initial_angles() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("sim");
    ok(&run(&[
        "simulate",
        "problems/thesis-three-wheel.json",
        "--twist",
        "-0.2,0.1,0.5",
        "--time",
        "0.5",
        "--steps",
        "10",
        "--initial-deg",
        "-30,0,45",
        "--out",
        s(&out),
        "--json",
    ]));
    let (h, rows) = read_csv(&out.join("simulation.csv"));
    assert_eq!(rows.len(), 11);
    assert_eq!(h.len(), 1 + 4 * 3);
    let first = &rows[0];
    for (i, d) in [-30.0_f64, 0.0, 45.0].into_iter().enumerate() {
        // 10 significant digits in the CSV.
        let phi = num(first, col(&h, &format!("phi_{}", i + 1)));
        assert!((phi - d.to_radians()).abs() <= 1e-10, "{phi}");
        assert_eq!(num(first, col(&h, &format!("rho_{}", i + 1))), 0.0);
    }
    assert_eq!(num(first, 0), 0.0);
}

#[test]
fn simulate_bad_input_exits_2_with_one_line() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("never");
    let o = s(&out);
    let f = "problems/thesis-design.json";
    for (args, want) in [
        (vec!["--time", "1"], "--twist"),
        (
            vec!["--twist", "1,0", "--time", "1"],
            "'--twist <VX,VY,WZ>': expected three numbers",
        ),
        (
            vec!["--twist", "1,0,0,0", "--time", "1"],
            "'--twist <VX,VY,WZ>': expected three numbers",
        ),
        (
            vec!["--twist", "1,x,0", "--time", "1"],
            "'--twist <VX,VY,WZ>': `x`",
        ),
        (
            vec!["--twist", "1,NaN,0", "--time", "1"],
            "'--twist <VX,VY,WZ>': `NaN`",
        ),
        (vec!["--twist", "1,0,0"], "--time"),
        (
            vec!["--twist", "1,0,0", "--time", "0"],
            "'--time <T>': must be",
        ),
        (
            vec!["--twist", "1,0,0", "--time", "-2"],
            "'--time <T>': must be",
        ),
        (
            vec!["--twist", "1,0,0", "--time", "inf"],
            "'--time <T>': must be",
        ),
        (
            vec!["--twist", "1,0,0", "--time", "abc"],
            "'--time <T>': must be",
        ),
        (
            vec!["--twist", "1,0,0", "--time", "1", "--steps", "0"],
            "--steps",
        ),
        (
            vec!["--twist", "1,0,0", "--time", "1", "--steps", "-3"],
            "--steps",
        ),
        (
            vec!["--twist", "1,0,0", "--time", "1", "--steps", "2.5"],
            "--steps",
        ),
        (
            vec!["--twist", "1,0,0", "--time", "1", "--initial-deg", "0,0,0"],
            "--initial-deg: gives 3 angles but problems/thesis-design.json has 4 wheels",
        ),
        (
            vec![
                "--twist",
                "1,0,0",
                "--time",
                "1",
                "--initial-deg",
                "0,0,zz,0",
            ],
            "'--initial-deg <D1,D2,...>': `zz`",
        ),
    ] {
        let mut a = vec!["simulate", f, "--out", o];
        a.extend(args);
        bad(&a, want);
    }
    bad(
        &[
            "simulate",
            "problems/nope.json",
            "--twist",
            "1,0,0",
            "--time",
            "1",
            "--out",
            o,
        ],
        "problems/nope.json",
    );
    assert!(!out.exists(), "nothing written on bad input");
}

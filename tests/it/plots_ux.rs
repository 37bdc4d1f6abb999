//! Plots an engineer trusts (issue 12 item 6), through the binary: the
//! steering-rate limit of `simulate`, the optimize plots.

use crate::common::*;

fn simulate(twist: &str, out: &std::path::Path) -> (String, String) {
    let o = run(&[
        "simulate",
        root()
            .join("problems/thesis-four-wheel.json")
            .to_str()
            .unwrap(),
        "--twist",
        twist,
        "--time",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    (
        stderr(&o),
        std::fs::read_to_string(out.join("simulation.svg")).unwrap(),
    )
}

/// thesis-four-wheel: 3000 rpm / G_steer 75 = 240 °/s. Driving sideways
/// from straight wheels needs ~2865 °/s (warned); creeping at 0.01 m/s
/// needs ~29 °/s (no warning). The limit is drawn either way.
#[test]
fn simulate_overlays_and_warns_about_the_steering_rate_limit() {
    let dir = tempfile::tempdir().unwrap();
    let (err, svg) = simulate("0,1,0", &dir.path().join("fast"));
    assert!(
        err.contains("warning: the commanded motion needs a steering rate of")
            && err.contains("above the limit of 240 °/s"),
        "{err}"
    );
    assert!(
        svg_texts(&svg)
            .iter()
            .any(|t| t == "± steering-rate limit (240 °/s)")
    );
    let (err, svg) = simulate("0.01,0,0", &dir.path().join("slow"));
    assert!(!err.contains("warning"), "{err}");
    assert!(
        svg_texts(&svg)
            .iter()
            .any(|t| t == "± steering-rate limit (240 °/s)")
    );
    // The steering-rate panel's y range reaches out to both limits (data: ±29 °/s).
    let ticks: Vec<f64> = svg_texts(&svg)
        .iter()
        .filter_map(|t| t.parse().ok())
        .collect();
    assert!(ticks.iter().any(|&v| v >= 200.0) && ticks.iter().any(|&v| v <= -200.0));
}

/// `optimize` of a catalogue-motor problem writes both motor plots, an
/// offset CNPP and a convergence staircase.
#[test]
fn optimize_writes_motor_plots_offset_cnpp_and_steps() {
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
    let drive = std::fs::read_to_string(out.join("motor-drive.svg")).unwrap();
    let steer = std::fs::read_to_string(out.join("motor-steer.svg")).unwrap();
    assert!(
        svg_texts(&drive)
            .iter()
            .any(|t| t.contains("drive motor: Kraken X60"))
    );
    assert!(
        svg_texts(&steer)
            .iter()
            .any(|t| t.contains("steer motor: NEO"))
    );
    let cnpp = std::fs::read_to_string(out.join("cnpp.svg")).unwrap();
    assert!(
        svg_texts(&cnpp)
            .iter()
            .any(|t| t.starts_with("centre at κ = "))
    );
    // Steps: every polyline of a start alternates horizontal and vertical
    // moves, so consecutive points share an x or a y pixel.
    let conv = std::fs::read_to_string(out.join("convergence.svg")).unwrap();
    let mut checked = 0;
    for pl in conv.split("<polyline").skip(1) {
        if !pl.contains("stroke-width=\"2\"") {
            continue;
        }
        let pts = &pl[pl.find("points=\"").unwrap() + 8..];
        let pts: Vec<(i64, i64)> = pts[..pts.find('"').unwrap()]
            .split_whitespace()
            .map(|p| {
                let (x, y) = p.split_once(',').unwrap();
                (x.parse().unwrap(), y.parse().unwrap())
            })
            .collect();
        if pts.len() < 3 {
            continue;
        }
        for w in pts.windows(2) {
            assert!(w[0].0 == w[1].0 || w[0].1 == w[1].1, "diagonal {w:?}");
        }
        checked += 1;
    }
    assert!(checked >= 1);
}

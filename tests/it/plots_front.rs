//! `pareto.svg` (issue 21 item 6): nice ticks, an axis that does not go
//! below a condition number's floor of 1, a log scale where an objective
//! spans a decade, a table with every design value of every point, units.

use crate::common::*;
use isocaster::plot::{Front, FrontPoint, front};

/// The numbers of the tick labels along one axis: the `<text>` elements
/// at the same x (y axis, `x_axis = false`) or the same y (x axis).
fn ticks(svg: &str, x_axis: bool) -> Vec<f64> {
    let texts = svg_texts(svg);
    let els = svg_elements(svg, "text");
    let mut by_pos: std::collections::BTreeMap<String, Vec<f64>> = Default::default();
    for (e, t) in els.iter().zip(&texts) {
        if let Ok(v) = t.parse::<f64>() {
            let key = if x_axis { e.attr("y") } else { e.attr("x") };
            by_pos.entry(key.to_string()).or_default().push(v);
        }
    }
    // The axis is the longest run of numeric labels sharing a coordinate
    // (the table's cells are in columns too, but sorted they are not evenly spaced).
    by_pos
        .into_values()
        .filter(|v| {
            v.len() >= 3 && {
                let d: Vec<f64> = v.windows(2).map(|w| w[1] - w[0]).collect();
                d.iter()
                    .all(|x| (x - d[0]).abs() <= 1e-9 * d[0].abs().max(1e-12))
                    || v.windows(2)
                        .all(|w| (w[1] / w[0] - v[1] / v[0]).abs() < 1e-9)
                    || (v.windows(2).all(|w| w[1] > w[0]) && v.iter().all(|&x| round_above_one(x)))
            }
        })
        .max_by_key(Vec::len)
        .unwrap_or_default()
}

/// `x = 1 + m 10^k` with `m` 1, 2 or 5: a tick of a log axis of κ - 1.
fn round_above_one(x: f64) -> bool {
    let e = x - 1.0;
    e > 0.0 && {
        let m = e / 10f64.powf(e.log10().floor());
        [1.0, 2.0, 5.0, 10.0].iter().any(|n| (m - n).abs() < 1e-6)
    }
}

fn sample(a: &[f64], b: &[f64]) -> Front {
    Front {
        title: "t".into(),
        a_label: "A: translational, κ objective".into(),
        b_label: "B: motor_torque, peak torque / rating".into(),
        a_floor: Some(1.0),
        b_floor: None,
        ends: ("a optimum".into(), "b optimum".into()),
        columns: vec!["b [m]".into(), "r [m]".into(), "steer_ratio".into()],
        points: a
            .iter()
            .zip(b)
            .enumerate()
            .map(|(i, (&a, &b))| FrontPoint {
                a,
                b,
                dominated: i == 2,
                values: vec![0.0137 * (i + 1) as f64, 0.0421, 93.7516 - i as f64],
            })
            .collect(),
    }
}

/// The shipped front's κ (1.0167 ... 1.5334): ten points within 0.05 of
/// each other and one at 1.53. Their excess over κ's floor of 1 spans a
/// decade, so the axis is a log scale of κ - 1 (issue 21 item 6: ten
/// points squashed against one outlier), its ticks round (1 + m 10^k, m 1,
/// 2 or 5) and labelled with κ, the ten points spread out.
#[test]
fn front_of_condition_numbers_near_one_uses_a_log_scale_of_the_excess() {
    let a = [
        1.01671, 1.01689, 1.01807, 1.01962, 1.02171, 1.02459, 1.02874, 1.03504, 1.04527, 1.06349,
        1.53339,
    ];
    let b: Vec<f64> = (0..11).map(|i| 0.84 - 0.06 * i as f64).collect();
    let svg = front(&sample(&a, &b)).unwrap();
    let texts = svg_texts(&svg);
    assert!(
        texts
            .iter()
            .any(|t| t.ends_with("log scale of (value − 1)")),
        "{texts:?}"
    );
    let xs = ticks(&svg, true);
    assert!(xs.len() >= 4, "{xs:?}");
    for x in &xs {
        assert!(round_above_one(*x), "{x} is not 1 + m 10^k: {xs:?}");
    }
    for t in ["1.02", "1.05", "1.1", "1.2", "1.5"] {
        assert!(texts.iter().any(|x| x == t), "tick {t}: {xs:?}");
    }
    let cx: Vec<f64> = svg_elements(&svg, "circle")
        .iter()
        .map(|c| c.attr("cx").parse().unwrap())
        .collect();
    let (spread, total) = (cx[9] - cx[0], cx[10] - cx[0]);
    // On a linear axis they would take 9 %.
    assert!(
        spread > 0.3 * total,
        "the ten points take {spread} of {total} px"
    );
}

#[test]
fn front_ticks_are_round_and_stop_at_the_floor() {
    // kappa 1 (to 1e-5) at one end: linear, stopping at 1.
    let a = [1.00001, 1.13504, 1.26349, 1.4, 1.53339];
    let b = [0.836252, 0.709835, 0.393792, 0.267375, 0.204167];
    let svg = front(&sample(&a, &b)).unwrap();
    assert!(!svg_texts(&svg).iter().any(|t| t.contains("log scale")));
    let xs = ticks(&svg, true);
    assert!(xs.len() >= 4, "{xs:?}");
    // Round numbers: each tick a multiple of the step, the step 1, 2 or 5 x 10^k.
    let step = xs[1] - xs[0];
    let m = step / 10f64.powf(step.log10().floor());
    assert!(
        [1.0, 2.0, 5.0].iter().any(|n| (m - n).abs() < 1e-9),
        "step {step}"
    );
    for x in &xs {
        assert!(
            ((x / step).round() - x / step).abs() < 1e-9,
            "{x} not on {step}"
        );
    }
    // κ >= 1: the axis (and its first tick) does not go below 1.
    assert!(xs[0] >= 1.0 - 1e-12, "{xs:?}");
    // Every point's design values are in the table, with the units in the header.
    let texts = svg_texts(&svg);
    for h in ["b [m]", "r [m]", "steer_ratio", "A", "B"] {
        assert!(texts.iter().any(|t| t == h), "header {h}: {texts:?}");
    }
    for v in ["93.7516", "89.7516", "0.0685", "0.0421"] {
        assert!(texts.iter().any(|t| t == v), "cell {v}");
    }
    // The dominated point is hollow, the others filled.
    let circles = svg_elements(&svg, "circle");
    assert_eq!(circles.len(), 5);
    let hollow = circles.iter().filter(|c| c.attr("fill") == "none").count();
    assert_eq!(
        hollow,
        1,
        "{:?}",
        circles.iter().map(|c| c.attr("fill")).collect::<Vec<_>>()
    );
}

#[test]
fn front_uses_a_log_axis_when_an_objective_spans_a_decade() {
    // Ten points from 1.2 to 4 and one at 60: on a linear axis the ten
    // would share 5 % of the width.
    let a: Vec<f64> = (0..10)
        .map(|i| 1.2 * (4.0f64 / 1.2).powf(i as f64 / 9.0))
        .chain([60.0])
        .collect();
    let b: Vec<f64> = (0..11).map(|i| 0.9 - 0.05 * i as f64).collect();
    let svg = front(&sample(&a, &b)).unwrap();
    let texts = svg_texts(&svg);
    assert!(texts.iter().any(|t| t.contains("log scale")), "{texts:?}");
    // Log ticks: round mantissas (1, 2, 5 x 10^k), increasing, over two decades.
    let labels: Vec<f64> = svg_texts(&svg)
        .iter()
        .filter_map(|t| t.parse().ok())
        .collect();
    for d in [1.0, 10.0] {
        assert!(labels.contains(&d), "{d}: {labels:?}");
    }
    // The first ten points are spread over a fair part of the width, not
    // squashed into a few pixels.
    let cx: Vec<f64> = svg_elements(&svg, "circle")
        .iter()
        .map(|c| c.attr("cx").parse().unwrap())
        .collect();
    let spread = cx[9] - cx[0];
    let total = cx[10] - cx[0];
    assert!(spread > 0.25 * total, "{spread} of {total}");
    // Without the outlier the values span less than a decade: no log
    // scale of the value (their excess over 1, 0.2 ... 3, does span one).
    let svg = front(&sample(&a[..10], &b[..10])).unwrap();
    let texts = svg_texts(&svg);
    assert!(
        !texts.iter().any(|t| t.ends_with(", log scale")),
        "{texts:?}"
    );
    assert!(
        texts
            .iter()
            .any(|t| t.ends_with("log scale of (value − 1)"))
    );
}

#[test]
fn pareto_svg_of_the_shipped_front_has_units_and_every_column() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("front");
    let o = run(&[
        "pareto",
        root()
            .join("problems/pareto-isotropy-torque.json")
            .to_str()
            .unwrap(),
        "--objectives",
        "translational,motor_torque",
        "--points",
        "4",
        "-o",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let svg = std::fs::read_to_string(out.join("pareto.svg")).unwrap();
    let texts = svg_texts(&svg);
    for h in ["b [m]", "steer_ratio"] {
        assert!(texts.iter().any(|t| t == h), "{h}: {texts:?}");
    }
    assert!(
        texts.iter().any(|t| t.contains("peak torque / rating")),
        "{texts:?}"
    );
    let xs = ticks(&svg, true);
    assert!(xs[0] >= 1.0, "{xs:?}");
}

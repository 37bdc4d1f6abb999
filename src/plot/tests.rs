use super::*;
use crate::model::CasterParams;
use std::f64::consts::PI;

fn is_svg_with(s: &str, title: &str) -> bool {
    s.starts_with("<svg") && s.contains(title) && s.trim_end().ends_with("</svg>")
}

/// A 2 x 2 heatmap of `z` titled `title`.
fn small_heatmap(title: &str, z: &[Vec<f64>], log_z: bool) -> String {
    heatmap(&Heatmap {
        title,
        x_label: "x",
        y_label: "y",
        xs: &[0.0, 1.0],
        ys: &[0.0, 1.0],
        z,
        z_label: "z",
        log_z,
        ..Heatmap::default()
    })
    .unwrap()
}

/// `svg` is a closed SVG document with no non-finite number written into
/// it (a NaN or inf that reached a coordinate).
fn assert_finite_svg(svg: &str) {
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    for bad in ["NaN", "inf"] {
        assert!(!svg.contains(bad), "{bad} in the SVG");
    }
}

/// `svg` is an empty plot: a closed SVG saying "no data".
fn assert_no_data(svg: &str) {
    assert_finite_svg(svg);
    assert!(
        svg_texts(svg).iter().any(|t| t == "no data"),
        "no 'no data'"
    );
}

fn sample_kappa(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            (a, 1.5 + 0.8 * (2.0 * a).cos())
        })
        .collect()
}

#[test]
fn ticks_and_numbers() {
    assert_eq!(nice_step(0.23), 0.2);
    assert_eq!(nice_step(0.4), 0.5);
    assert_eq!(nice_step(1.0), 1.0);
    assert_eq!(nice_step(1.7), 2.0);
    assert_eq!(nice_step(8.0), 10.0);
    let a = Axis::exact(0.0, 1.0, 5);
    let labels: Vec<String> = a.major.iter().map(|&v| a.fmt(v)).collect();
    assert_eq!(labels, ["0.0", "0.2", "0.4", "0.6", "0.8", "1.0"]);
    let l = Axis::log10(-3.0, 2.0);
    assert_eq!(l.major.len(), 6);
    assert_eq!(l.fmt(-3.0), "0.001");
    let l = Axis::log10(0.2, 0.8);
    assert!(l.major.len() >= 2);
}

#[test]
fn every_plot_is_svg_with_its_title() {
    let s1 = ("wheel 1".to_string(), sample_kappa(72));
    let s2 = (
        "wheel 2".to_string(),
        sample_kappa(72)
            .into_iter()
            .map(|(a, k)| (a, k * 1.3))
            .collect(),
    );
    let svg = cnpp(
        "CNPP test",
        &[s1.clone(), s2.clone()],
        Some(3.0),
        "steering angle φ [°]",
    )
    .unwrap();
    assert!(is_svg_with(&svg, "CNPP test"));
    assert!(svg.contains("isotropy (κ = 1)"));
    assert!(svg.contains("singular region (clipped at 3)"));

    let opts = LineOpts {
        log_y: true,
        markers: true,
        hline: Some((1.0, "κ = 1".into())),
        ..LineOpts::default()
    };
    let svg = lines(
        "Lines test",
        "x [m]",
        "κ [-]",
        &[s1.clone(), s2.clone()],
        &opts,
    )
    .unwrap();
    assert!(is_svg_with(&svg, "Lines test"));
    assert!(svg.contains("x [m]") && svg.contains("κ [-]"));

    let p = Panel {
        title: "Drive rates".into(),
        x_label: "t [s]".into(),
        y_label: "ρ̇ [rad/s]".into(),
        series: vec![s1.clone()],
    };
    let svg = panels("Panels test", &[p.clone(), p.clone(), p.clone(), p]).unwrap();
    assert!(is_svg_with(&svg, "Panels test") && svg.contains("Drive rates"));

    let xs = [0.01, 0.02, 0.03];
    let ys = [0.05, 0.06];
    let z = vec![vec![1.0, 2.0, 3.0], vec![4.0, 5.0, 6.0]];
    let mask = vec![vec![false, true, false], vec![false, false, false]];
    let svg = heatmap(&Heatmap {
        title: "Heatmap test",
        x_label: "b [m]",
        y_label: "r [m]",
        xs: &xs,
        ys: &ys,
        z: &z,
        z_label: "κ",
        mask: Some(&mask),
        ..Heatmap::default()
    })
    .unwrap();
    assert!(is_svg_with(&svg, "Heatmap test") && svg.contains("infeasible"));

    let e = Ellipse {
        axes: [[1.0, 0.0], [0.0, 1.0]],
        lengths: [2.0, 1.0],
    };
    let svg = ellipses(
        "Ellipse test",
        &[("a".into(), [0.0, 0.0], e), ("b".into(), [1.0, 1.0], e)],
        "x [m]",
        "y [m]",
    )
    .unwrap();
    assert!(is_svg_with(&svg, "Ellipse test"));

    let svg = base_picture(
        "Base test",
        0.325,
        0.02,
        &[0.0, 2.0 * PI / 3.0, 4.0 * PI / 3.0],
        &[("initial".into(), vec![0.0; 3])],
    )
    .unwrap();
    assert!(is_svg_with(&svg, "Base test") && svg.contains("wheels: initial"));
}

#[test]
fn non_finite_values_are_skipped() {
    let bad = vec![
        (0.0, f64::NAN),
        (0.5, 2.0),
        (1.0, f64::INFINITY),
        (1.5, 3.0),
        (f64::NAN, 1.0),
        (2.0, f64::NEG_INFINITY),
        (2.5, 0.0),
    ];
    let s = [
        ("bad".to_string(), bad.clone()),
        (
            "also".to_string(),
            bad.iter().map(|&(x, y)| (x, -y)).collect(),
        ),
    ];
    for clip in [None, Some(10.0)] {
        let svg = cnpp("nan cnpp", &s, clip, "φ").unwrap();
        assert_finite_svg(&svg);
        let t = svg_texts(&svg);
        assert!(t.iter().any(|x| x == "bad") && t.iter().any(|x| x == "also"));
    }
    for log in [false, true] {
        let opts = LineOpts {
            log_x: log,
            log_y: log,
            markers: true,
            hline: Some((f64::NAN, "ref".into())),
            ..LineOpts::default()
        };
        let svg = lines("nan lines", "x", "y", &s, &opts).unwrap();
        assert_finite_svg(&svg);
        let t = svg_texts(&svg);
        assert!(t.iter().any(|x| x == "bad") && t.iter().any(|x| x == "also"));
    }
    let p = Panel {
        title: "p".into(),
        x_label: "x".into(),
        y_label: "y".into(),
        series: s.to_vec(),
    };
    assert_finite_svg(&panels("nan panels", &[p]).unwrap());
    let z = vec![vec![f64::NAN, 1.0], vec![f64::INFINITY, 2.0]];
    assert!(is_svg_with(
        &small_heatmap("nan heat", &z, false),
        "nan heat"
    ));
    let z = vec![vec![f64::NAN, f64::NAN], vec![f64::NAN, f64::NAN]];
    let svg = small_heatmap("all nan heat", &z, false);
    assert!(is_svg_with(&svg, "all nan heat") && svg.contains("no data"));
    let z = vec![vec![-1.0, 0.0], vec![1.0, 1e6]];
    assert!(is_svg_with(
        &small_heatmap("log heat", &z, true),
        "log heat"
    ));
    let e = Ellipse {
        axes: [[f64::NAN, 0.0], [0.0, 1.0]],
        lengths: [1.0, f64::INFINITY],
    };
    assert_finite_svg(&ellipses("nan ellipse", &[("e".into(), [0.0, 0.0], e)], "x", "y").unwrap());
    assert_finite_svg(
        &base_picture(
            "nan base",
            0.3,
            0.02,
            &[0.0, f64::NAN],
            &[("s".into(), vec![f64::NAN, 1.0])],
        )
        .unwrap(),
    );
}

#[test]
fn empty_inputs_do_not_panic() {
    let empty: [Series; 0] = [];
    assert_no_data(&cnpp("e", &empty, None, "φ").unwrap());
    assert_no_data(&cnpp("e", &[("x".into(), vec![])], Some(10.0), "φ").unwrap());
    assert!(cnpp("e", &empty, Some(f64::NAN), "φ").is_err());
    assert_no_data(&lines("e", "x", "y", &empty, &LineOpts::default()).unwrap());
    assert_no_data(
        &lines(
            "e",
            "x",
            "y",
            &[("x".into(), vec![])],
            &LineOpts {
                log_x: true,
                ..LineOpts::default()
            },
        )
        .unwrap(),
    );
    assert!(panels("e", &[]).is_err());
    assert_no_data(&panels("e", &[Panel::default()]).unwrap());
    assert!(
        heatmap(&Heatmap {
            title: "e",
            x_label: "x",
            y_label: "y",
            xs: &[],
            ys: &[],
            z: &[],
            z_label: "z",
            ..Heatmap::default()
        })
        .is_err()
    );
    assert!(
        heatmap(&Heatmap {
            title: "e",
            x_label: "x",
            y_label: "y",
            xs: &[1.0],
            ys: &[1.0],
            z: &[vec![]],
            z_label: "z",
            ..Heatmap::default()
        })
        .is_err()
    );
    assert_finite_svg(&ellipses("e", &[], "x", "y").unwrap());
    assert_finite_svg(&base_picture("e", 0.3, 0.02, &[], &[]).unwrap());
    assert!(base_picture("e", 0.3, 0.02, &[0.0], &[("s".into(), vec![])]).is_err());
    assert!(base_picture("e", 0.0, 0.02, &[0.0], &[]).is_err());
}

/// Writes one sample of every figure to `$TMPDIR/isocaster_plots/` for
/// looking at: `cargo test --release --lib plot -- --ignored`.
#[test]
#[ignore = "writes sample figures to the temp directory"]
fn write_samples() {
    let dir = std::env::temp_dir().join("isocaster_plots");
    std::fs::create_dir_all(&dir).unwrap();
    let put = |name: &str, s: String| std::fs::write(dir.join(name), s).unwrap();
    let p = CasterParams::thesis();
    // Synthetic condition numbers over the steering angle.
    let kappa = |amp: f64, lobes: f64, off: f64| -> Vec<(f64, f64)> {
        (0..=360)
            .map(|i| {
                let phi = f64::from(i).to_radians();
                (phi, 1.0 + off + amp * (0.5 + 0.5 * (lobes * phi).cos()))
            })
            .collect()
    };
    let s = vec![
        ("b = 0.02 m, r = 0.06 m".to_string(), kappa(1.5, 2.0, 0.3)),
        ("b = 0.05 m, r = 0.05 m".to_string(), kappa(0.8, 3.0, 0.1)),
        ("b = 0.1 m, r = 0.02 m".to_string(), kappa(0.2, 1.0, 0.02)),
    ];
    put(
        "cnpp.svg",
        cnpp(
            "Condition number polar plot, single wheel",
            &s,
            None,
            "steering angle φ [°]",
        )
        .unwrap(),
    );
    let sing: Vec<(f64, f64)> = (0..=360)
        .map(|i| {
            let a = f64::from(i).to_radians();
            (a, 1.2 + 0.3 * a.cos() + 2.0 / (a - PI).abs().max(1e-3))
        })
        .collect();
    put(
        "cnpp_clip.svg",
        cnpp(
            "CNPP with a singular region",
            &[("base, θ̇ weighted".into(), sing)],
            Some(10.0),
            "steering angle φ [°]",
        )
        .unwrap(),
    );
    put(
        "lines.svg",
        lines(
            "κ against steering angle",
            "steering angle φ [°]",
            "condition number κ [-]",
            &s.iter()
                .map(|(l, v)| {
                    (
                        l.clone(),
                        v.iter().map(|&(a, k)| (a.to_degrees(), k)).collect(),
                    )
                })
                .collect::<Vec<_>>(),
            &LineOpts {
                hline: Some((1.0, "isotropy (κ = 1)".into())),
                ..LineOpts::default()
            },
        )
        .unwrap(),
    );
    let conv: Vec<Series> = (0..5)
        .map(|k| {
            let pts = (1..=40)
                .map(|i| {
                    let e = f64::from(i) * 25.0;
                    (
                        e,
                        1.0 + 10.0
                            * f64::from(k + 1)
                            * (-(e / (100.0 + 60.0 * f64::from(k)))).exp(),
                    )
                })
                .collect();
            (format!("start {}", k + 1), pts)
        })
        .collect();
    put(
        "convergence.svg",
        lines(
            "Convergence of the multi-start search",
            "objective evaluations [-]",
            "best objective [-]",
            &conv,
            &LineOpts {
                log_y: true,
                markers: true,
                ..LineOpts::default()
            },
        )
        .unwrap(),
    );
    let many: Vec<Series> = (0..20)
        .map(|k| {
            (
                format!("start {}", k + 1),
                (1..=30)
                    .map(|i| (f64::from(i) * 10.0, 1.0 + f64::from(k) / f64::from(i)))
                    .collect(),
            )
        })
        .collect();
    put(
        "many.svg",
        lines(
            "Twenty starts",
            "evaluations [-]",
            "best objective [-]",
            &many,
            &LineOpts {
                log_x: true,
                ..LineOpts::default()
            },
        )
        .unwrap(),
    );
    let t: Vec<f64> = (0..=200).map(|i| f64::from(i) * 0.05).collect();
    let wheel = |f: &dyn Fn(f64, f64) -> f64| -> Vec<Series> {
        (0..3)
            .map(|w| {
                let ph = f64::from(w) * 2.0 * PI / 3.0;
                (
                    format!("wheel {}", w + 1),
                    t.iter().map(|&x| (x, f(x, ph))).collect(),
                )
            })
            .collect()
    };
    let pan = vec![
        Panel {
            title: "Drive rates".into(),
            x_label: "time t [s]".into(),
            y_label: "ρ̇ [rad/s]".into(),
            series: wheel(&|x, ph| 5.0 * (x + ph).sin()),
        },
        Panel {
            title: "Drive angles".into(),
            x_label: "time t [s]".into(),
            y_label: "ρ [rad]".into(),
            series: wheel(&|x, ph| 5.0 * (1.0 - (x + ph).cos())),
        },
        Panel {
            title: "Steering rates".into(),
            x_label: "time t [s]".into(),
            y_label: "φ̇ [rad/s]".into(),
            series: wheel(&|x, ph| (-x).exp() * (3.0 * x + ph).cos()),
        },
        Panel {
            title: "Steering angles".into(),
            x_label: "time t [s]".into(),
            y_label: "φ [rad]".into(),
            series: wheel(&|x, ph| ph + 0.5 * (1.0 - (-x).exp())),
        },
    ];
    put(
        "panels.svg",
        panels("Simulation: constant twist (0.2 m/s, 0, 0.5 rad/s)", &pan).unwrap(),
    );
    let bs: Vec<f64> = (0..30).map(|i| 0.005 + 0.005 * f64::from(i)).collect();
    let rs: Vec<f64> = (0..25).map(|i| 0.02 + 0.004 * f64::from(i)).collect();
    let z: Vec<Vec<f64>> = rs
        .iter()
        .map(|&r| {
            bs.iter()
                .map(|&b| 1.0 + ((b - r) / 0.05).powi(2) + 0.1 / b)
                .collect()
        })
        .collect();
    let mask: Vec<Vec<bool>> = rs
        .iter()
        .map(|&r| bs.iter().map(|&b| b + r > 0.19).collect())
        .collect();
    put(
        "heatmap.svg",
        heatmap(&Heatmap {
            title: "Objective over caster offset and wheel radius",
            x_label: "caster offset b [m]",
            y_label: "wheel radius r [m]",
            xs: &bs,
            ys: &rs,
            z: &z,
            z_label: "mean condition number κ [-]",
            mask: Some(&mask),
            ..Heatmap::default()
        })
        .unwrap(),
    );
    let cubed: Vec<Vec<f64>> = z
        .iter()
        .map(|r| r.iter().map(|v| v.powi(3)).collect())
        .collect();
    put(
        "heatmap_log.svg",
        heatmap(&Heatmap {
            title: "Log colour scale",
            x_label: "b [m]",
            y_label: "r [m]",
            xs: &bs,
            ys: &rs,
            z: &cubed,
            z_label: "κ³ [-]",
            log_z: true,
            ..Heatmap::default()
        })
        .unwrap(),
    );
    let items: Vec<(String, [f64; 2], Ellipse)> = (0..3)
        .map(|k| {
            let phi = f64::from(k) * 0.8;
            (
                format!("φ = {:.1} rad", phi),
                [0.0, 0.0],
                crate::kinematics::velocity_ellipse(&p, 0.0, phi),
            )
        })
        .collect();
    put(
        "ellipses.svg",
        ellipses(
            "Velocity ellipses of one wheel",
            &items,
            "ẋ [m/s]",
            "ẏ [m/s]",
        )
        .unwrap(),
    );
    // Edge cases: no data, large and tiny numbers, a constant series.
    put(
        "edge_empty.svg",
        lines(
            "No data at all",
            "x [-]",
            "y [-]",
            &[],
            &LineOpts::default(),
        )
        .unwrap(),
    );
    let big: Vec<(f64, f64)> = (0..50)
        .map(|i| (1e-5 * f64::from(i), 2e7 + 1e6 * f64::from(i).sqrt()))
        .collect();
    put(
        "edge_sci.svg",
        lines(
            "Large and tiny numbers",
            "time [s]",
            "torque [N m]",
            &[("big".into(), big)],
            &LineOpts::default(),
        )
        .unwrap(),
    );
    let flat = vec![
        ("flat".to_string(), vec![(0.0, 2.0), (1.0, 2.0), (2.0, 2.0)]),
        ("point".to_string(), vec![(1.5, 2.0)]),
    ];
    put(
        "edge_const.svg",
        lines(
            "Constant series",
            "x [-]",
            "y [-]",
            &flat,
            &LineOpts {
                markers: true,
                ..LineOpts::default()
            },
        )
        .unwrap(),
    );
    let betas: Vec<f64> = (0..3).map(|i| f64::from(i) * 2.0 * PI / 3.0).collect();
    put(
        "base.svg",
        base_picture(
            "Base, three wheels",
            0.325,
            0.05,
            &betas,
            &[
                ("initial".into(), vec![0.0; 3]),
                ("final".into(), vec![0.6, -1.2, 2.0]),
            ],
        )
        .unwrap(),
    );
}

/// The contents of every `<text>` element of an SVG.
fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect()
}

/// Issue 12: κ 1.004 and 1.016 must not look the same. The radial axis is
/// offset around the data, the ring labels cover the data and 1, and the
/// legend says where the centre is; wide data keep the axis from 0.
#[test]
fn cnpp_scales_its_radial_axis_around_narrow_data() {
    let band = |k0: f64, k1: f64| -> Vec<(f64, f64)> {
        (0..72)
            .map(|i| {
                let a = std::f64::consts::TAU * f64::from(i) / 72.0;
                (a, k0 + (k1 - k0) * 0.5 * (1.0 + (4.0 * a).cos()))
            })
            .collect()
    };
    let svg = cnpp("narrow", &[("d".into(), band(1.004, 1.016))], None, "φ [°]").unwrap();
    let texts = svg_texts(&svg);
    assert!(
        texts
            .iter()
            .any(|t| t == "centre at κ = 0.995 (offset axis)"),
        "{texts:?}"
    );
    let rings: Vec<f64> = texts
        .iter()
        .filter(|t| !t.ends_with('°'))
        .filter_map(|t| t.parse::<f64>().ok())
        .collect();
    assert!(!rings.is_empty());
    let lo = rings.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = rings.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    assert!(lo > 0.99 && lo <= 1.0, "{rings:?}");
    assert!((1.016..1.03).contains(&hi), "{rings:?}");
    assert!(texts.iter().any(|t| t == "isotropy (κ = 1)"));

    let svg = cnpp("wide", &[("d".into(), sample_kappa(72))], None, "φ [°]").unwrap();
    let texts = svg_texts(&svg);
    assert!(!texts.iter().any(|t| t.starts_with("centre at")));
}

#[test]
fn steps_hold_each_value_until_the_next() {
    let s = steps(&[(1.0, 3.0), (4.0, 2.0), (10.0, 1.0)], 20.0);
    assert_eq!(
        s,
        [
            (1.0, 3.0),
            (4.0, 3.0),
            (4.0, 2.0),
            (10.0, 2.0),
            (10.0, 1.0),
            (20.0, 1.0)
        ]
    );
    assert!(steps(&[], 5.0).is_empty());
}

/// Issue 12: the best cell is marked and the hatching says which
/// constraint fails, with one legend entry per failing constraint.
#[test]
fn heatmap_marks_the_best_cell_and_names_failing_constraints() {
    let z = vec![vec![1.0, 2.0, 3.0], vec![4.0, 5.0, 6.0]];
    let mask = vec![vec![false, true, true], vec![true, false, false]];
    let labels: Vec<Vec<String>> = [["", "drive_speed", "steer_torque"], ["drive_speed", "", ""]]
        .iter()
        .map(|r| r.iter().map(|s| s.to_string()).collect())
        .collect();
    let svg = heatmap(&Heatmap {
        title: "h",
        x_label: "x",
        y_label: "y",
        xs: &[0.0, 1.0, 2.0],
        ys: &[0.0, 1.0],
        z: &z,
        z_label: "z",
        mask: Some(&mask),
        best: Some((1, 1)),
        mask_labels: Some(&labels),
        ..Heatmap::default()
    })
    .unwrap();
    let texts = svg_texts(&svg);
    for want in [
        "infeasible: drive_speed",
        "infeasible: steer_torque",
        "best",
    ] {
        assert!(texts.iter().any(|t| t == want), "{want}: {texts:?}");
    }
    assert!(!texts.iter().any(|t| t == "infeasible"));
    // Three infeasible cells + two legend patches, each with its rectangle
    // of MASK_FILL; the best cell's red outline.
    let red = format!("{:02X}{:02X}{:02X}", REF_RED.0, REF_RED.1, REF_RED.2);
    assert!(svg.contains(&format!("stroke=\"#{red}\" stroke-width=\"3\"")));
    let grey = format!("#{:02X}{:02X}{:02X}", MASK_FILL.0, MASK_FILL.1, MASK_FILL.2);
    assert_eq!(svg.matches(&format!("fill=\"{grey}\"")).count(), 3 + 2);
    // Bad labels shape is an error.
    let short = vec![vec![String::new()]];
    assert!(
        heatmap(&Heatmap {
            xs: &[0.0, 1.0, 2.0],
            ys: &[0.0, 1.0],
            z: &z,
            mask: Some(&mask),
            mask_labels: Some(&short),
            ..Heatmap::default()
        })
        .is_err()
    );
}

/// Issue 12: base.svg shows the support polygon, the contact points, the
/// margin (with its value) and the angle conventions.
#[test]
fn base_picture_shows_support_polygon_margin_and_conventions() {
    let betas: Vec<f64> = (0..4).map(|i| f64::from(i) * PI / 2.0).collect();
    let (h, b) = (0.3, 0.02);
    let svg = base_picture("base", h, b, &betas, &[("t = 0".into(), vec![0.0; 4])]).unwrap();
    let texts = svg_texts(&svg);
    let margin = h / 2f64.sqrt() - b;
    let want = format!(
        "margin d − b = {} m ({} h)",
        crate::format::short(margin),
        crate::format::short(margin / h)
    );
    for t in [
        "support polygon (steering axes)",
        "contact points",
        want.as_str(),
        "β = 0",
        "β_i: from −x_B, clockwise",
        "φ = 0: wheel points at centre",
    ] {
        assert!(texts.iter().any(|x| x == t), "{t}: {texts:?}");
    }
    assert!(want.contains("0.192 m"), "{want}");
    // One dot per contact point (radius 3, filled) plus the legend's.
    assert!(svg.matches("r=\"3\"").count() >= 4);
}

/// The polylines of `svg` as (stroke colour, stroke width).
fn strokes(svg: &str) -> Vec<(String, String)> {
    svg.split("<polyline")
        .skip(1)
        .map(|p| {
            let attr = |k: &str| {
                let i = p.find(&format!("{k}=\"")).expect(k) + k.len() + 2;
                p[i..i + p[i..].find('"').unwrap()].to_string()
            };
            (attr("stroke"), attr("stroke-width"))
        })
        .collect()
}

/// `muted_from`: a motor choice's 9 combinations, 3 in colour (the first
/// wide) and 6 grey beneath them with one legend entry: 3 + 1 legend
/// entries, 3 coloured curves (and their legend glyphs), 6 grey curves
/// plus the grey glyph; the first drawn last, on top.
#[test]
fn muted_series_are_grey_with_one_legend_entry() {
    let series: Vec<Series> = (0..9)
        .map(|k| {
            let y = 1.1 + 0.1 * k as f64;
            (
                format!("combination {k}"),
                vec![(1.0, 3.0), (10.0, y), (100.0, y)],
            )
        })
        .collect();
    let opts = LineOpts {
        log_x: true,
        looks: vec![Look {
            width: 4,
            ..Look::default()
        }],
        muted_from: Some((3, "4.–9. (grey)".into())),
        ..LineOpts::default()
    };
    let svg = lines("choice", "evaluations", "objective", &series, &opts).unwrap();
    let texts = svg_texts(&svg);
    for k in 0..3 {
        assert!(texts.contains(&format!("combination {k}")), "{texts:?}");
    }
    for k in 3..9 {
        assert!(
            !texts.contains(&format!("combination {k}")),
            "{k} in the legend"
        );
    }
    assert!(texts.iter().any(|t| t == "4.–9. (grey)"));
    let st = strokes(&svg);
    let grey = format!(
        "#{:02X}{:02X}{:02X}",
        MUTED_GREY.0, MUTED_GREY.1, MUTED_GREY.2
    );
    assert_eq!(st.iter().filter(|s| s.0 == grey).count(), 6 + 1, "{st:?}");
    let wide: Vec<&(String, String)> = st.iter().filter(|s| s.1 == "4").collect();
    assert_eq!(wide.len(), 2, "curve and legend glyph: {st:?}");
    // The wide one is the last curve drawn (before the legend's glyphs).
    let curves: Vec<&(String, String)> = st
        .iter()
        .filter(|s| {
            s.0 == grey
                || PALETTE
                    .iter()
                    .any(|p| s.0 == format!("#{:02X}{:02X}{:02X}", p.0, p.1, p.2))
        })
        .collect();
    assert_eq!(curves[6 + 2].1, "4", "{curves:?}");
}

/// A log axis of `value - 1` (condition numbers near 1): ticks at
/// `1 + m 10^k` labelled with the value, with the decimals the excess
/// needs.
#[test]
fn log_axis_above_a_floor_labels_the_value() {
    let a = Axis::log10_above((0.004f64).log10(), (0.6f64).log10(), 1.0);
    let labels: Vec<String> = a.major.iter().map(|&v| a.fmt(v)).collect();
    for t in ["1.005", "1.01", "1.02", "1.05", "1.1", "1.2", "1.5"] {
        assert!(labels.iter().any(|l| l == t), "{t}: {labels:?}");
    }
    assert!(log_above(&[1.0167, 1.02, 1.53], 1.0));
    assert!(!log_above(&[1.2, 1.5, 1.9], 1.0), "excess within a decade");
    assert!(!log_above(&[1.0 + 1e-9, 1.5], 1.0), "at the floor: linear");
}

/// A title wider than its figure is set smaller so that it fits.
#[test]
fn long_titles_are_set_smaller() {
    let pts = vec![(0.0, 1.0), (1.0, 2.0)];
    let short = lines(
        "short",
        "x",
        "y",
        &[("a".into(), pts.clone())],
        &LineOpts::default(),
    )
    .unwrap();
    let long_title = "a-rather-long-problem-name-physical: best feasible objective per motor combination, all of them";
    let long = lines(
        long_title,
        "x",
        "y",
        &[("a".into(), pts)],
        &LineOpts::default(),
    )
    .unwrap();
    let size = |svg: &str, t: &str| -> f64 {
        let i = svg.find(t).unwrap();
        let tag = &svg[svg[..i].rfind("<text").unwrap()..i];
        let j = tag.find("font-size=\"").unwrap() + 11;
        tag[j..j + tag[j..].find('"').unwrap()].parse().unwrap()
    };
    let (s, l) = (size(&short, "short"), size(&long, long_title));
    assert!(l < 0.8 * s, "{l} vs {s}");
    // Estimated bold width within the 800 px figure.
    assert!(long_title.chars().count() as f64 * 0.6 * 1.1 * l <= 800.0);
}

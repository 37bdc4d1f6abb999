//! Chapter 3, the four-wheel simulations: Figs. 3.11-3.16.

use super::*;

/// The four-wheel simulation of SPEC 5 under `twist` for `duration` s.
pub(super) fn four_wheel_sim(
    p: &CasterParams,
    twist: [f64; 3],
    duration: f64,
) -> Result<Simulation> {
    let betas = model::polar_angles(4);
    let spec = SimulationSpec {
        twist,
        initial_phi: vec![0.0; 4],
        duration,
        steps: 1500,
    };
    Ok(simulate::simulate(p, &betas, &spec)?)
}

pub(super) fn figs3_11_16(out: &Path) -> Result<Vec<Entry>> {
    let p = CasterParams::thesis();
    let v = 0.1;
    let omega = 0.3;
    let duration = 3.0; // = 15 b / v, SPEC 5's settling horizon
    let betas = model::polar_angles(4);
    let stop = (-p.b / p.h).acos();
    let cases = [
        (
            &claims::FIGS3_11_12,
            "3.11",
            "3.12",
            "x",
            [v, 0.0, 0.0],
            [0.0, -FRAC_PI_2, 0.0, FRAC_PI_2],
        ),
        (
            &claims::FIGS3_13_14,
            "3.13",
            "3.14",
            "y",
            [0.0, v, 0.0],
            [-FRAC_PI_2, 0.0, FRAC_PI_2, 0.0],
        ),
        (
            &claims::FIGS3_15_16,
            "3.15",
            "3.16",
            "rotation",
            [0.0, 0.0, omega],
            [stop; 4],
        ),
    ];
    let mut entries = Vec::new();
    for (claim, fa, fb, what, twist, expected) in cases {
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
        type Field = fn(&simulate::WheelSeries) -> &Vec<f64>;
        let quantities: [(&str, &str, Field); 4] = [
            ("drive rates", "ρ̇ [rad/s]", |w| &w.rho_dot),
            ("drive angles", "ρ [rad]", |w| &w.rho),
            ("steering rates", "φ̇ [rad/s]", |w| &w.phi_dot),
            ("steering angles", "φ [rad]", |w| &w.phi),
        ];
        let panels = quantities.map(|(title, y_label, field)| Panel {
            title: title.into(),
            x_label: "time t [s]".into(),
            y_label: y_label.into(),
            series: wheel_series(&field),
        });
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

        let err = max_of(finals.iter().zip(&expected).map(|(f, e)| (f - e).abs()));
        let settle: Vec<Option<f64>> = (0..4)
            .map(|i| simulate::settle_time(&sim, i, expected[i], claims::FINAL_ANGLE_TOLERANCE))
            .collect();
        let settle_max = max_of(settle.iter().map(|s| s.unwrap_or(f64::INFINITY)));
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
                err < claims::FINAL_ANGLE_TOLERANCE && (stop - FRAC_PI_2).abs() < 1e-6,
            ),
            _ => {
                let neg = if what == "x" { 2 } else { 1 };
                (
                    format!(
                        "{twist_txt} for {duration} s = 15 b/v (RK4, 1500 steps): final angles \
                         {finals_txt} (expected: {{0, −π/2, 0, π/2}} for ẋ, {{−π/2, 0, π/2, 0}} \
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
                         over a longer run, as a real caster does; the thesis's plot \
                         shows only the start.",
                        w = neg + 1
                    ),
                    err < claims::FINAL_ANGLE_TOLERANCE && rho_dot_final[neg] < 0.0,
                )
            }
        };
        let verdict = if what == "rotation" {
            Verdict::Differ
        } else {
            Verdict::from_bool(agree)
        };
        entries.push(
            claim
                .entry(files.take(), computed, verdict)
                .with_why(why)
                .with_numbers(
                    (0..4)
                        .map(|i| (format!("final_phi_wheel{}", i + 1), finals[i]))
                        .chain([("settle_time_s".to_string(), settle_max)])
                        .collect(),
                ),
        );
    }
    Ok(entries)
}

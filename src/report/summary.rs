//! The readable summary of an evaluation (`isocaster evaluate`).

use std::fmt::Write;

use super::table::{Table, num};
use crate::evaluate::Evaluation;

/// Multi-line human summary of an evaluation.
#[must_use]
pub fn evaluation_text(e: &Evaluation) -> String {
    let mut s = String::new();
    let d = &e.design;
    let angles: Vec<String> = e.wheels.angles_deg.iter().map(|a| num(*a, 4)).collect();
    let _ = writeln!(
        s,
        "{}: {} wheels at {} deg",
        e.name,
        e.wheels.count,
        angles.join(", ")
    );
    match &e.physical {
        None => {
            let _ = writeln!(
                s,
                "  b {} m, r {} m, h {} m, t {} m, w {} m, m1 {} kg, m2 {} kg, m3 {} kg",
                num(d.b, 4),
                num(d.r, 4),
                num(d.h, 4),
                num(d.t, 4),
                num(d.w, 4),
                num(d.m1, 4),
                num(d.m2, 4),
                num(d.m3, 4)
            );
        }
        Some(ph) => {
            let _ = writeln!(
                s,
                "  physical model: b {} m, r {} m, h {} m, t {} m, wheel m1 {} kg, fork m2 {} kg",
                num(d.b, 4),
                num(d.r, 4),
                num(d.h, 4),
                num(d.t, 4),
                num(d.m1, 4),
                num(d.m2, 4),
            );
            let _ = writeln!(
                s,
                "\nWhat the base's kinetic energy is made of (equivalent masses seen by one wheel at phi = 0)"
            );
            let mut t = Table::new([
                "body",
                "counted",
                "along wheel kg",
                "across wheel kg",
                "yaw about centre kg m^2",
            ]);
            let n = e.wheels.count;
            for b in &ph.bodies {
                t.row([
                    b.body.clone(),
                    if b.per_caster {
                        format!("x {n}")
                    } else {
                        "once".to_string()
                    },
                    num(b.mass_along, 4),
                    num(b.mass_across, 4),
                    num(b.yaw_inertia, 4),
                ]);
            }
            s.push_str(&t.render_indented(2));
        }
    }
    let m = &e.metrics;
    let _ = writeln!(
        s,
        "\nCondition number ({} metric, {} steering, {} samples)",
        m.metric.as_str(),
        m.steering.as_str(),
        m.samples.len()
    );
    let _ = writeln!(
        s,
        "  kappa max   {}  (at {} deg)",
        num(m.kappa_max, 6),
        num(m.worst_angle_deg, 4)
    );
    let _ = writeln!(s, "  kappa mean  {}", num(m.kappa_mean, 6));
    let _ = writeln!(s, "  kappa min   {}", num(m.kappa_min, 6));
    let _ = writeln!(s, "  objective   {}", num(m.objective, 6));
    if let Some(sz) = &e.sizing {
        let _ = writeln!(
            s,
            "\nMotor sizing (load per wheel {} kg, W = {} N)",
            num(sz.load_mass, 5),
            num(sz.weight, 5)
        );
        let mut t = Table::new([
            "motor",
            "force N",
            "wheel torque N m",
            "gear",
            "motor torque N m",
            "peak N m",
            "speed rpm",
            "power W",
        ]);
        for (label, ms) in [("drive", &sz.drive), ("steer", &sz.steer)] {
            t.row([
                label.to_string(),
                num(ms.force, 5),
                num(ms.wheel_torque, 5),
                num(ms.gear_ratio, 4),
                num(ms.motor_torque, 5),
                num(ms.motor_peak_torque, 5),
                num(ms.motor_speed_rpm, 5),
                num(ms.motor_power, 4),
            ]);
        }
        s.push_str(&t.render_indented(2));
    }
    let _ = writeln!(s, "\nStability margin  {}", num(e.stability_margin, 5));
    if let Some(a) = &e.acceleration {
        let _ = writeln!(
            s,
            "\nAcceleration capability (SPEC 8, minimum over the samples)"
        );
        let _ = writeln!(s, "  linear_min    {} m/s^2", num(a.linear_min, 5));
        let _ = writeln!(s, "  angular_min   {} rad/s^2", num(a.angular_min, 5));
        if let Some(v) = a.linear_along {
            let _ = writeln!(s, "  linear_along  {} m/s^2", num(v, 5));
        }
        if let Some(v) = a.tip_over {
            let _ = writeln!(s, "  tip_over      {} m/s^2", num(v, 5));
        }
    }
    if !e.constraints.is_empty() {
        let _ = writeln!(
            s,
            "\nConstraints (g = required / rating - 1, satisfied when g <= 0)"
        );
        let mut t = Table::new(["constraint", "g", "satisfied"]);
        for c in &e.constraints {
            t.row([
                c.name.clone(),
                num(c.value, 4),
                if c.satisfied { "yes" } else { "NO" }.to_string(),
            ]);
        }
        s.push_str(&t.render_indented(2));
    }
    let _ = writeln!(s, "\nFeasible: {}", if e.feasible { "yes" } else { "NO" });
    s
}

/// Summary of an optimisation job (printed on stderr).
#[must_use]
pub fn optimize_text(
    rf: &crate::spec::ProblemFile,
    e: &Evaluation,
    res: &crate::optimize::JobResult,
    dir: &std::path::Path,
) -> String {
    let mut s = String::new();
    let r = rf.result.as_ref();
    let _ = writeln!(
        s,
        "{}: {} starts, {} evaluations in {:.3} s on {} threads{}",
        e.name,
        res.starts.len(),
        res.evaluations,
        res.wall_time_s,
        res.threads,
        if res.interrupted {
            " (interrupted)"
        } else {
            ""
        }
    );
    let mut t = Table::new(["start", "evaluations", "objective", "feasible"]);
    for st in &res.starts {
        t.row([
            st.start.to_string(),
            st.evaluations.to_string(),
            num(st.assessment.objective, 10),
            if st.assessment.feasible() {
                "yes"
            } else {
                "no"
            }
            .to_string(),
        ]);
    }
    s.push_str(&t.render_indented(2));
    let _ = writeln!(s, "\nBest design (start {}):", res.best().start);
    let mut t = Table::new(["parameter", "value"]).align(1, super::table::Align::Left);
    let d = &e.design;
    for (k, v, u) in [
        ("b", d.b, "m"),
        ("r", d.r, "m"),
        ("h", d.h, "m"),
        ("t", d.t, "m"),
        ("w", d.w, "m"),
        ("m1", d.m1, "kg"),
        ("m2", d.m2, "kg"),
        ("m3", d.m3, "kg"),
    ] {
        // The physical model has no link 3 (its chassis replaces w and m3).
        if e.physical.is_some() && (k == "m3" || k == "w") {
            continue;
        }
        t.row([k.to_string(), format!("{} {u}", num(v, 8))]);
    }
    let angles: Vec<String> = e.wheels.angles_deg.iter().map(|a| num(*a, 6)).collect();
    t.row(["angles".to_string(), format!("{} deg", angles.join(", "))]);
    t.row(["kappa max".to_string(), num(e.metrics.kappa_max, 10)]);
    t.row(["kappa mean".to_string(), num(e.metrics.kappa_mean, 10)]);
    t.row(["objective".to_string(), num(e.metrics.objective, 10)]);
    t.row(["stability margin".to_string(), num(e.stability_margin, 6)]);
    if let Some(c) = &e.tightest_constraint {
        let g = e
            .constraints
            .iter()
            .find(|x| &x.name == c)
            .map(|x| x.value)
            .unwrap_or(f64::NAN);
        t.row([
            "tightest constraint".to_string(),
            format!("{c} (g = {})", num(g, 3)),
        ]);
    }
    t.row([
        "feasible".to_string(),
        if e.feasible { "yes" } else { "NO" }.to_string(),
    ]);
    s.push_str(&t.render_indented(2));
    if let Some(r) = r.filter(|r| !r.candidates.is_empty()) {
        s.push_str(&candidates_text(&r.candidates));
    }
    if let Some(r) = r {
        for n in &r.notes {
            let _ = writeln!(s, "note: {n}");
        }
    }
    let _ = writeln!(s, "wrote {}", dir.join("result.json").display());
    s
}

/// The ranking of motor combinations (SPEC 10), as a table.
#[must_use]
pub fn candidates_text(c: &[crate::optimize::choice::CandidateSummary]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "\nMotor combinations, best first (each optimised over the continuous variables):"
    );
    let mut t = Table::new([
        "rank",
        "drive motor",
        "steer motor",
        "objective",
        "feasible",
        "tightest constraint",
    ])
    .align(1, super::table::Align::Left)
    .align(2, super::table::Align::Left);
    for x in c {
        t.row([
            x.rank.to_string(),
            x.motors
                .drive_motor
                .clone()
                .unwrap_or_else(|| "(fixed)".into()),
            x.motors
                .steer_motor
                .clone()
                .unwrap_or_else(|| "(fixed)".into()),
            num(x.objective, 8),
            if x.feasible { "yes" } else { "NO" }.to_string(),
            match (&x.tightest_constraint, x.tightest_value) {
                (Some(n), Some(g)) => format!("{n} (g = {})", num(g, 3)),
                _ => "-".to_string(),
            },
        ]);
    }
    s.push_str(&t.render_indented(2));
    s
}

/// The ranking of motor combinations as a Markdown section.
#[must_use]
pub fn candidates_markdown(c: &[crate::optimize::choice::CandidateSummary]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "\n## Motor combinations\n");
    let _ = writeln!(
        s,
        "Every combination of the listed motors, each optimised over the continuous variables; best first (feasible before infeasible, then by objective).\n"
    );
    let _ = writeln!(
        s,
        "| rank | drive motor | steer motor | objective | feasible | tightest constraint (g) |"
    );
    let _ = writeln!(s, "|---:|---|---|---:|---|---|");
    for x in c {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} |",
            x.rank,
            x.motors.drive_motor.as_deref().unwrap_or("(fixed)"),
            x.motors.steer_motor.as_deref().unwrap_or("(fixed)"),
            num(x.objective, 8),
            if x.feasible { "yes" } else { "no" },
            match (&x.tightest_constraint, x.tightest_value) {
                (Some(n), Some(g)) => format!("{n} ({})", num(g, 3)),
                _ => "-".to_string(),
            }
        );
    }
    s
}

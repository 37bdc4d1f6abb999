//! A comparison for people and machines (`isocaster compare`): the
//! side-by-side table of ranked [`Candidate`]s ([`crate::compare::rank`])
//! as aligned text, Markdown or CSV.

use crate::compare::Candidate;
use crate::evaluate::objective_unit;
use crate::format::{csv_cell, with_unit};
use crate::report::table::{Table, num};

fn opt(v: Option<f64>, sig: usize) -> String {
    v.map(|x| num(x, sig)).unwrap_or_else(|| "-".to_string())
}

/// A quantity of a candidate that it may not have.
type OptionalValue = fn(&Candidate) -> Option<f64>;

/// The rows of the side-by-side table: `(quantity, value per candidate)`.
fn rows(c: &[Candidate]) -> Vec<(String, Vec<String>)> {
    let col = |f: &dyn Fn(&Candidate) -> String| c.iter().map(f).collect::<Vec<_>>();
    let mut r: Vec<(String, Vec<String>)> = vec![
        ("rank".into(), col(&|x| x.rank.to_string())),
        ("file".into(), col(&|x| x.file.clone())),
        ("model".into(), col(&|x| x.model.clone())),
        ("wheels".into(), col(&|x| x.wheels.to_string())),
        (
            "angles deg".into(),
            col(&|x| {
                x.angles_deg
                    .iter()
                    .map(|a| num(*a, 4))
                    .collect::<Vec<_>>()
                    .join(" ")
            }),
        ),
    ];
    let params: [fn(&Candidate) -> f64; 8] = [
        |x| x.b,
        |x| x.r,
        |x| x.h,
        |x| x.t,
        |x| x.w,
        |x| x.m1,
        |x| x.m2,
        |x| x.m3,
    ];
    for (p, f) in crate::model::PARAMS.iter().zip(params) {
        // The physical model has no link 3: its w and m3 mean nothing.
        let shown = |x: &Candidate| p.physical || x.model != "physical";
        r.push((
            format!("{} {}", p.name, p.unit),
            col(&|x| {
                if shown(x) {
                    num(f(x), 6)
                } else {
                    "-".to_string()
                }
            }),
        ));
    }
    r.push(("kappa max".into(), col(&|x| num(x.kappa_max, 7))));
    r.push(("kappa mean".into(), col(&|x| num(x.kappa_mean, 7))));
    r.push(("metric".into(), col(&|x| x.metric.as_str().to_string())));
    r.push((
        "objective".into(),
        col(&|x| with_unit(num(x.objective, 9), objective_unit(x.metric))),
    ));
    r.push((
        "vs best".into(),
        col(&|x| match (x.rank, x.objective_delta_pct) {
            (1, _) => "best".to_string(),
            (_, Some(p)) => format!("{p:+.4}%"),
            (_, None) => "other metric".to_string(),
        }),
    ));
    // The motors' requirements (`-` without sizing), with their digits.
    let motor: [(&str, OptionalValue, usize); 8] = [
        ("drive torque N m", |x| x.drive_motor_torque, 5),
        ("drive peak N m", |x| x.drive_motor_peak_torque, 5),
        ("drive speed rpm", |x| x.drive_motor_speed_rpm, 5),
        ("drive power W", |x| x.drive_motor_power, 4),
        ("steer torque N m", |x| x.steer_motor_torque, 5),
        ("steer peak N m", |x| x.steer_motor_peak_torque, 5),
        ("steer speed rpm", |x| x.steer_motor_speed_rpm, 5),
        ("steer power W", |x| x.steer_motor_power, 4),
    ];
    for (label, value, digits) in motor {
        r.push((label.into(), col(&|x| opt(value(x), digits))));
    }
    r.push((
        format!("stability margin ({})", crate::stability::MARGIN_UNIT),
        col(&|x| num(x.stability_margin, 5)),
    ));
    r.push((
        "tightest".into(),
        col(&|x| match (&x.tightest_constraint, x.tightest_value) {
            (Some(n), Some(v)) => format!("{n} ({})", num(v, 3)),
            _ => "-".to_string(),
        }),
    ));
    r.push((
        "feasible".into(),
        col(&|x| {
            if x.feasible {
                "yes".into()
            } else {
                "NO".into()
            }
        }),
    ));
    r
}

/// The terminal table: one column per candidate, best first.
#[must_use]
pub fn text(c: &[Candidate]) -> String {
    let mut header = vec!["".to_string()];
    header.extend(c.iter().map(|x| x.name.clone()));
    let mut t = Table::new(header);
    for (k, v) in rows(c) {
        let mut row = vec![k];
        row.extend(v);
        t.row(row);
    }
    t.render()
}

/// Markdown: the same table as [`text`].
#[must_use]
pub fn markdown(c: &[Candidate]) -> String {
    let mut s = String::from("| |");
    for x in c {
        s.push_str(&format!(" {} |", x.name));
    }
    s.push_str("\n|---|");
    for _ in c {
        s.push_str("---:|");
    }
    s.push('\n');
    for (k, v) in rows(c) {
        s.push_str(&format!("| {k} |"));
        for cell in v {
            s.push_str(&format!(" {} |", cell.replace('|', "\\|")));
        }
        s.push('\n');
    }
    s
}

/// CSV: one row per candidate in rank order, full precision; empty cells
/// for sizing values of designs without a `sizing` block.
pub fn csv(c: &[Candidate]) -> Result<String, csv::Error> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "rank",
        "file",
        "name",
        "metric",
        "wheels",
        "angles_deg",
        "b_m",
        "r_m",
        "h_m",
        "t_m",
        "w_m",
        "m1_kg",
        "m2_kg",
        "m3_kg",
        "kappa_max",
        "kappa_mean",
        "objective",
        "objective_delta",
        "objective_delta_pct",
        "drive_motor_torque_nm",
        "drive_motor_peak_torque_nm",
        "drive_motor_speed_rpm",
        "drive_motor_power_w",
        "steer_motor_torque_nm",
        "steer_motor_peak_torque_nm",
        "steer_motor_speed_rpm",
        "steer_motor_power_w",
        "stability_margin",
        "tightest_constraint",
        "tightest_value",
        "feasible",
    ])?;
    let o = |v: Option<f64>| v.map(csv_cell).unwrap_or_default();
    for x in c {
        w.write_record([
            x.rank.to_string(),
            x.file.clone(),
            x.name.clone(),
            x.metric.as_str().to_string(),
            x.wheels.to_string(),
            x.angles_deg
                .iter()
                .map(|a| csv_cell(*a))
                .collect::<Vec<_>>()
                .join(" "),
            csv_cell(x.b),
            csv_cell(x.r),
            csv_cell(x.h),
            csv_cell(x.t),
            csv_cell(x.w),
            csv_cell(x.m1),
            csv_cell(x.m2),
            csv_cell(x.m3),
            csv_cell(x.kappa_max),
            csv_cell(x.kappa_mean),
            csv_cell(x.objective),
            o(x.objective_delta),
            o(x.objective_delta_pct),
            o(x.drive_motor_torque),
            o(x.drive_motor_peak_torque),
            o(x.drive_motor_speed_rpm),
            o(x.drive_motor_power),
            o(x.steer_motor_torque),
            o(x.steer_motor_peak_torque),
            o(x.steer_motor_speed_rpm),
            o(x.steer_motor_power),
            csv_cell(x.stability_margin),
            x.tightest_constraint.clone().unwrap_or_default(),
            o(x.tightest_value),
            x.feasible.to_string(),
        ])?;
    }
    crate::io::finish_csv(w)
}

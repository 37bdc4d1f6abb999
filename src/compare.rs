//! Candidate designs side by side (`isocaster compare`): evaluated, ranked
//! feasible first and then by objective, with differences from the best.

use crate::report::format::csv_cell;
use serde::Serialize;

use crate::evaluate::{Evaluation, objective_unit};
use crate::format::with_unit;
use crate::objective::Metric;
use crate::report::table::{Table, num};

/// One candidate in a comparison.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Candidate {
    /// 1 for the best.
    pub rank: usize,
    pub file: String,
    pub name: String,
    /// `thesis` or `physical` (SPEC 7).
    pub model: String,
    /// The objective's metric (`translational`, `full`, `linear_acceleration`,
    /// `angular_acceleration`): objectives of different metrics are not
    /// comparable.
    pub metric: Metric,
    pub wheels: usize,
    pub angles_deg: Vec<f64>,
    pub b: f64,
    pub r: f64,
    pub h: f64,
    pub t: f64,
    pub w: f64,
    pub m1: f64,
    pub m2: f64,
    pub m3: f64,
    pub kappa_max: f64,
    pub kappa_mean: f64,
    pub objective: f64,
    /// `objective - best objective`; `None` when the best has another metric.
    pub objective_delta: Option<f64>,
    /// `100 (objective / best - 1)`; `None` when the best has another metric.
    pub objective_delta_pct: Option<f64>,
    pub drive_motor_torque: Option<f64>,
    pub drive_motor_peak_torque: Option<f64>,
    pub drive_motor_speed_rpm: Option<f64>,
    pub drive_motor_power: Option<f64>,
    pub steer_motor_torque: Option<f64>,
    pub steer_motor_peak_torque: Option<f64>,
    pub steer_motor_speed_rpm: Option<f64>,
    pub steer_motor_power: Option<f64>,
    pub stability_margin: f64,
    pub tightest_constraint: Option<String>,
    pub tightest_value: Option<f64>,
    pub feasible: bool,
}

/// Ranks evaluated candidates ([`crate::sizing::feasible_first`]: feasible
/// ones by objective, infeasible ones by total violation); ties keep the
/// order given.
#[must_use]
pub fn rank(items: Vec<(String, Evaluation)>) -> Vec<Candidate> {
    let mut order: Vec<usize> = (0..items.len()).collect();
    order.sort_by(|&i, &j| {
        let (a, b) = (&items[i].1, &items[j].1);
        crate::sizing::feasible_first(rank_key(a), rank_key(b)).then(i.cmp(&j))
    });
    let best = order
        .first()
        .map(|&i| (items[i].1.metrics.objective, items[i].1.metrics.metric));
    let delta = |e: &Evaluation| {
        best.filter(|&(_, m)| m == e.metrics.metric).map(|(b, _)| {
            (
                e.metrics.objective - b,
                100.0 * (e.metrics.objective / b - 1.0),
            )
        })
    };
    order
        .iter()
        .enumerate()
        .map(|(k, &i)| {
            let (file, e) = &items[i];
            let d = &e.design;
            let sz = e.sizing.as_ref();
            let tight = e.tightest_constraint.clone();
            let tight_v = tight
                .as_ref()
                .and_then(|n| e.constraints.iter().find(|c| &c.name == n))
                .map(|c| c.value);
            let d_best = delta(e);
            Candidate {
                rank: k + 1,
                file: file.clone(),
                name: e.name.clone(),
                model: e.model.as_str().to_string(),
                metric: e.metrics.metric,
                wheels: e.wheels.count,
                angles_deg: e.wheels.angles_deg.clone(),
                b: d.b,
                r: d.r,
                h: d.h,
                t: d.t,
                w: d.w,
                m1: d.m1,
                m2: d.m2,
                m3: d.m3,
                kappa_max: e.metrics.kappa_max,
                kappa_mean: e.metrics.kappa_mean,
                objective: e.metrics.objective,
                objective_delta: d_best.map(|d| d.0),
                objective_delta_pct: d_best.map(|d| d.1),
                drive_motor_torque: sz.map(|s| s.drive.motor_torque),
                drive_motor_peak_torque: sz.map(|s| s.drive.motor_peak_torque),
                drive_motor_speed_rpm: sz.map(|s| s.drive.motor_speed_rpm),
                drive_motor_power: sz.map(|s| s.drive.motor_power),
                steer_motor_torque: sz.map(|s| s.steer.motor_torque),
                steer_motor_peak_torque: sz.map(|s| s.steer.motor_peak_torque),
                steer_motor_speed_rpm: sz.map(|s| s.steer.motor_speed_rpm),
                steer_motor_power: sz.map(|s| s.steer.motor_power),
                stability_margin: e.stability_margin,
                tightest_constraint: tight,
                tightest_value: tight_v,
                feasible: e.feasible,
            }
        })
        .collect()
}

/// `(feasible, objective, violation)` of an evaluation, the key of
/// [`crate::sizing::feasible_first`].
fn rank_key(e: &Evaluation) -> (bool, f64, f64) {
    let violation = e
        .constraints
        .iter()
        .map(|c| crate::sizing::violation(c.value))
        .sum();
    (e.feasible, e.metrics.objective, violation)
}

fn opt(v: Option<f64>, sig: usize) -> String {
    v.map(|x| num(x, sig)).unwrap_or_else(|| "-".to_string())
}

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
    r.push((
        "drive torque N m".into(),
        col(&|x| opt(x.drive_motor_torque, 5)),
    ));
    r.push((
        "drive peak N m".into(),
        col(&|x| opt(x.drive_motor_peak_torque, 5)),
    ));
    r.push((
        "drive speed rpm".into(),
        col(&|x| opt(x.drive_motor_speed_rpm, 5)),
    ));
    r.push((
        "drive power W".into(),
        col(&|x| opt(x.drive_motor_power, 4)),
    ));
    r.push((
        "steer torque N m".into(),
        col(&|x| opt(x.steer_motor_torque, 5)),
    ));
    r.push((
        "steer peak N m".into(),
        col(&|x| opt(x.steer_motor_peak_torque, 5)),
    ));
    r.push((
        "steer speed rpm".into(),
        col(&|x| opt(x.steer_motor_speed_rpm, 5)),
    ));
    r.push((
        "steer power W".into(),
        col(&|x| opt(x.steer_motor_power, 4)),
    ));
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

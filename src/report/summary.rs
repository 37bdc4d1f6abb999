//! The readable summary of an evaluation (`isocaster evaluate`).

use std::fmt::Write;

use super::table::{Table, num};
use crate::evaluate::{Evaluation, objective_unit};
use crate::format::with_unit;
use crate::stability::MARGIN_UNIT;

/// The design parameters of an evaluation's model as `(name, value,
/// unit)`, in the order of [`crate::model::PARAMS`]: all of them for the
/// thesis model; for the physical model those it uses
/// ([`crate::model::Param::physical`]: not `w` and `m3`).
#[must_use]
pub fn design_params(e: &Evaluation) -> Vec<(&'static str, f64, &'static str)> {
    crate::model::PARAMS
        .iter()
        .enumerate()
        .filter(|(_, p)| e.physical.is_none() || p.physical)
        .map(|(i, p)| (p.name, e.design.get(i), p.unit))
        .collect()
}

/// Design parameters as `name value unit` (four significant digits),
/// comma-separated.
fn params_text(params: &[(&str, f64, &str)]) -> String {
    let items: Vec<String> = params
        .iter()
        .map(|(name, v, unit)| format!("{name} {} {unit}", num(*v, 4)))
        .collect();
    items.join(", ")
}

/// The columns of the ranking of motor combinations (text and report.html).
pub const CANDIDATE_COLUMNS: [&str; 6] = [
    "rank",
    "drive motor",
    "steer motor",
    "objective",
    "feasible",
    "tightest constraint",
];

/// Multi-line human summary of an evaluation.
#[must_use]
pub fn evaluation_text(e: &Evaluation) -> String {
    let mut s = String::new();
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
            let _ = writeln!(s, "  {}", params_text(&design_params(e)));
        }
        Some(ph) => {
            // The physical model's m1 and m2 are the wheel's and the fork's.
            let params: Vec<(&str, f64, &str)> = design_params(e)
                .into_iter()
                .map(|(k, v, u)| match k {
                    "m1" => ("wheel m1", v, u),
                    "m2" => ("fork m2", v, u),
                    _ => (k, v, u),
                })
                .collect();
            let _ = writeln!(s, "  physical model: {}", params_text(&params));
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
    let at = if m.constant {
        format!("constant over {}", m.steering.noun())
    } else {
        format!("at {} deg", num(m.worst_angle_deg, 4))
    };
    let _ = writeln!(s, "  kappa max   {}  ({at})", num(m.kappa_max, 6));
    let _ = writeln!(s, "  kappa mean  {}", num(m.kappa_mean, 6));
    let _ = writeln!(s, "  kappa min   {}", num(m.kappa_min, 6));
    let unit = objective_unit(m.metric);
    let _ = writeln!(s, "  objective   {}", with_unit(num(m.objective, 6), unit));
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
    let _ = writeln!(
        s,
        "\nStability margin  {} {MARGIN_UNIT} (the centre's distance to the support polygon's edge, minus b, over h)",
        num(e.stability_margin, 5)
    );
    if let Some(f) = &e.footprint {
        let _ = writeln!(
            s,
            "\nFootprint\n  swept radius s  {} m (each caster about its steering axis), clearance c {} m",
            num(f.swept_radius, 5),
            num(f.clearance, 5)
        );
        if let Some(d) = f.edge_distance_min {
            let _ = writeln!(
                s,
                "  nearest axis to the outline  {} m (fits when >= s + c = {} m)",
                num(d, 5),
                num(f.swept_radius + f.clearance, 5)
            );
        }
        if let Some(d) = f.axis_spacing_min {
            let _ = writeln!(
                s,
                "  closest two axes  {} m (clear when >= 2 s + c = {} m)",
                num(d, 5),
                num(2.0 * f.swept_radius + f.clearance, 5)
            );
        }
    }
    if let Some(a) = &e.acceleration {
        let _ = writeln!(s, "\nAcceleration capability (minimum over the samples)");
        let _ = writeln!(s, "  linear_min    {} m/s^2", num(a.linear_min, 5));
        let _ = writeln!(s, "  angular_min   {} rad/s^2", num(a.angular_min, 5));
        if let Some(v) = a.linear_along {
            let _ = writeln!(s, "  linear_along  {} m/s^2", num(v, 5));
        }
        if let Some(v) = a.tip_over {
            let _ = writeln!(s, "  tip_over      {} m/s^2", num(v, 5));
        }
        let _ = writeln!(
            s,
            "What the motors can do at rest (worst over the samples{})",
            if e.cases.is_some() {
                " and load cases"
            } else {
                ""
            }
        );
        let _ = writeln!(s, "  linear_max    {} m/s^2", num(a.linear_max, 5));
        if let Some(v) = a.tip_ratio {
            let _ = writeln!(s, "  tip_ratio     {}", num(v, 5));
        }
        let _ = writeln!(s, "  slip_ratio    {}", num(a.slip_ratio, 5));
        let _ = writeln!(s, "  safe          {} m/s^2", num(a.safe, 5));
        s.push_str(&rest_verdict(a));
    }
    if !e.constraints.is_empty() {
        let _ = writeln!(
            s,
            "\nConstraints (g = required / rating - 1, satisfied when g <= 0; the motor sheet's margin is -g)"
        );
        let cases = e.constraints.iter().any(|c| c.case.is_some());
        let mut t = if cases {
            Table::new(["constraint", "g", "satisfied", "deciding case"])
        } else {
            Table::new(["constraint", "g", "satisfied"])
        };
        for c in &e.constraints {
            let mut row = vec![
                c.name.clone(),
                num(c.value, 4),
                if c.satisfied { "yes" } else { "NO" }.to_string(),
            ];
            if cases {
                row.push(c.case.clone().unwrap_or_default());
            }
            t.row(row);
        }
        s.push_str(&t.render_indented(2));
    }
    let _ = writeln!(s, "\nFeasible: {}", if e.feasible { "yes" } else { "NO" });
    s
}

/// The plain words of SPEC 11.3: whether the motors can tip or slip the base
/// and the acceleration limit to set in the controller.
#[must_use]
pub fn rest_verdict(a: &crate::evaluate::AccelerationReport) -> String {
    let tip = a.tip_ratio.is_some_and(|r| r > 1.0 || r.is_nan());
    let slip = a.slip_ratio > 1.0 || a.slip_ratio.is_nan();
    let what = match (tip, slip) {
        (true, true) => "can tip the base over and spin its wheels",
        (true, false) => "can tip the base over",
        (false, true) => "can spin the wheels (slip)",
        (false, false) => "",
    };
    if what.is_empty() {
        let tipping = if a.tip_ratio.is_some() {
            "neither tip nor slip the base"
        } else {
            "not slip the base (tipping unknown: no com_height)"
        };
        format!(
            "  At their peak torques the motors {tipping}; every direction reaches {} m/s^2 (safe).\n",
            num(a.safe, 5)
        )
    } else {
        format!(
            "  WARNING: at their peak torques the motors {what}: limit the controller's acceleration to safe = {} m/s^2.\n",
            num(a.safe, 5)
        )
    }
}

/// Summary of an optimisation job (printed on stderr).
#[must_use]
pub fn optimize_text(
    rf: &crate::spec::DesignFile,
    e: &Evaluation,
    res: &crate::optimize::JobResult,
    dir: &std::path::Path,
) -> String {
    let mut s = String::new();
    let r = rf.result.as_ref();
    // The whole job's figures (every motor combination) are the result's.
    let (evaluations, wall, interrupted) = r
        .map_or((res.evaluations, res.wall_time_s, res.interrupted), |r| {
            (r.evaluations, r.wall_time_s, r.interrupted)
        });
    let threads = format!(
        "{} thread{}{}",
        res.threads,
        if res.threads == 1 { "" } else { "s" },
        if interrupted { " (interrupted)" } else { "" }
    );
    match r.filter(|r| !r.candidates.is_empty()) {
        Some(r) => {
            let finished = r
                .candidates
                .iter()
                .filter(|c| c.status == crate::spec::RunStatus::Finished)
                .count();
            let skipped = r
                .candidates
                .iter()
                .filter(|c| c.status == crate::spec::RunStatus::Skipped)
                .count();
            let skipped = if skipped > 0 {
                format!(", {skipped} skipped by their bounds")
            } else {
                String::new()
            };
            let _ = writeln!(
                s,
                "{}: {} motor combinations ({finished} finished{skipped}), {evaluations} evaluations in {wall:.3} s on {threads}",
                e.name,
                r.candidates.len(),
            );
            let _ = writeln!(
                s,
                "chosen combination: {} starts, {} evaluations in {:.3} s",
                res.starts.len(),
                r.winner_evaluations.unwrap_or(res.evaluations),
                r.winner_wall_time_s.unwrap_or(res.wall_time_s),
            );
        }
        None => {
            let _ = writeln!(
                s,
                "{}: {} starts, {evaluations} evaluations in {wall:.3} s on {threads}",
                e.name,
                res.starts.len(),
            );
        }
    }
    let mut t = Table::new(["start", "evaluations", "objective", "feasible"]);
    for st in &res.starts {
        t.row([
            st.start.to_string(),
            st.evaluations.to_string(),
            with_unit(
                num(st.assessment.objective, 10),
                objective_unit(e.metrics.metric),
            ),
            if st.assessment.feasible() {
                "yes"
            } else {
                "no"
            }
            .to_string(),
        ]);
    }
    s.push_str(&t.render_indented(2));
    match r.and_then(|r| r.tie_break.as_ref()).filter(|t| t.decided) {
        Some(t) => {
            let _ = writeln!(
                s,
                "\nBest design (the tie-break's: least {} among the optima):",
                t.objective
            );
        }
        None => {
            let _ = writeln!(s, "\nBest design (start {}):", res.best().start);
        }
    }
    let mut t = Table::new(["parameter", "value"]).align(1, super::table::Align::Left);
    let d = &e.design;
    for (i, p) in crate::model::PARAMS.iter().enumerate() {
        // The physical model has no link 3 (its chassis replaces w and m3).
        if e.physical.is_some() && !p.physical {
            continue;
        }
        t.row([
            p.name.to_string(),
            format!("{} {}", num(d.get(i), 8), p.unit),
        ]);
    }
    let angles: Vec<String> = e.wheels.angles_deg.iter().map(|a| num(*a, 6)).collect();
    t.row(["angles".to_string(), format!("{} deg", angles.join(", "))]);
    t.row(["kappa max".to_string(), num(e.metrics.kappa_max, 10)]);
    t.row(["kappa mean".to_string(), num(e.metrics.kappa_mean, 10)]);
    t.row([
        "objective".to_string(),
        with_unit(
            num(e.metrics.objective, 10),
            objective_unit(e.metrics.metric),
        ),
    ]);
    t.row([
        "stability margin".to_string(),
        format!("{} {MARGIN_UNIT}", num(e.stability_margin, 6)),
    ]);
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
        s.push_str(&candidates_text(
            &r.candidates,
            objective_unit(e.metrics.metric),
        ));
    }
    if let Some(r) = r.filter(|r| !r.active.is_empty()) {
        let what = match r.tie_break.as_ref().filter(|t| t.decided) {
            Some(t) => format!(
                "active set of the tie-break; sensitivity = decrease of {} per unit of relaxation",
                t.objective
            ),
            None => "active set; sensitivity = objective decrease per unit of relaxation".into(),
        };
        let _ = writeln!(s, "\nWhy the optimum is here ({what}):");
        let mut t = Table::new(["active", "name", "value", "sensitivity", "unit"])
            .align(4, super::table::Align::Left);
        for a in &r.active {
            t.row([
                match &a.bound {
                    Some(b) => format!("{} bound", b),
                    None => a.kind.clone(),
                },
                a.name.clone(),
                if a.kind == "constraint" {
                    num(a.value, 6)
                } else {
                    with_unit(
                        num(a.value, 6),
                        crate::optimize::active::variable_unit(&a.name),
                    )
                },
                num(a.sensitivity, 4),
                a.unit.clone(),
            ]);
        }
        s.push_str(&t.render_indented(2));
    }
    if let Some(r) = r {
        for n in &r.notes {
            let _ = writeln!(s, "note: {n}");
        }
    }
    let _ = writeln!(s, "wrote {}", dir.join("result.json").display());
    s
}

/// The ranking of motor combinations (SPEC 10), as a table; `unit` is the
/// objective's ([`objective_unit`]).
#[must_use]
pub fn candidates_text(c: &[crate::optimize::choice::CandidateSummary], unit: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "\nMotor combinations, best first (each optimised over the continuous variables; only finished ones are ranked; a skipped one's objective is at least its bound; ties with the best ranked by objective.tie_break when it is set):"
    );
    let mut t = Table::new(CANDIDATE_COLUMNS)
        .align(1, super::table::Align::Left)
        .align(2, super::table::Align::Left);
    for x in c {
        t.row([
            rank_cell(x),
            x.motors
                .drive_motor
                .clone()
                .unwrap_or_else(|| "(fixed)".into()),
            x.motors
                .steer_motor
                .clone()
                .unwrap_or_else(|| "(fixed)".into()),
            x.objective.map_or_else(
                || status_cell(x),
                |o| with_unit(num(o, 8), unit) + &tie_break_cell(x),
            ),
            feasible_cell(x, "NO"),
            match (&x.tightest_constraint, x.tightest_value) {
                (Some(n), Some(g)) => format!("{n} (g = {})", num(g, 3)),
                _ => "-".to_string(),
            },
        ]);
    }
    s.push_str(&t.render_indented(2));
    s
}

/// What follows the objective of a candidate that tied with the chosen
/// one under `objective.tie_break`: ` (tie-break 0.5196)`; empty for the
/// others.
#[must_use]
pub fn tie_break_cell(x: &crate::optimize::choice::CandidateSummary) -> String {
    x.tie_break
        .map_or_else(String::new, |t| format!(" (tie-break {})", num(t, 8)))
}

/// The rank of a candidate ("-" for one that did not finish).
#[must_use]
pub fn rank_cell(x: &crate::optimize::choice::CandidateSummary) -> String {
    x.rank.map_or_else(|| "-".to_string(), |r| r.to_string())
}

/// What stands for the objective of a combination that did not finish:
/// its status, and a skipped one's bound (its objective is at least that).
#[must_use]
pub fn status_cell(x: &crate::optimize::choice::CandidateSummary) -> String {
    match (x.status, x.bound) {
        (crate::spec::RunStatus::Skipped, Some(b)) if x.feasible == Some(false) => {
            format!("skipped (none feasible; bound {})", num(b, 8))
        }
        (crate::spec::RunStatus::Skipped, Some(b)) => format!("skipped (>= {})", num(b, 8)),
        (crate::spec::RunStatus::Skipped, None) => "skipped".to_string(),
        (crate::spec::RunStatus::Finished, _) => "-".to_string(),
        (crate::spec::RunStatus::Interrupted, _) => "interrupted".to_string(),
        (crate::spec::RunStatus::NotRun, _) => "not run".to_string(),
    }
}

/// Feasibility of a candidate: "yes", `no` or "-" (did not finish).
#[must_use]
pub fn feasible_cell(x: &crate::optimize::choice::CandidateSummary, no: &str) -> String {
    match x.feasible {
        Some(true) => "yes".to_string(),
        Some(false) => no.to_string(),
        None => "-".to_string(),
    }
}

/// The ranking of motor combinations as a Markdown section.
#[must_use]
pub fn candidates_markdown(c: &[crate::optimize::choice::CandidateSummary]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "\n## Motor combinations\n");
    let _ = writeln!(
        s,
        "Every combination of the listed motors, each optimised over the continuous variables; best first (feasible before infeasible, then by objective). An interrupted choice ranks only the combinations that finished.\n"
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
            rank_cell(x),
            x.motors.drive_motor.as_deref().unwrap_or("(fixed)"),
            x.motors.steer_motor.as_deref().unwrap_or("(fixed)"),
            x.objective.map_or_else(|| status_cell(x), |o| num(o, 8)),
            feasible_cell(x, "no"),
            match (&x.tightest_constraint, x.tightest_value) {
                (Some(n), Some(g)) => format!("{n} ({})", num(g, 3)),
                _ => "-".to_string(),
            }
        );
    }
    s
}

/// The defaults that a design relies on where they change the answer
/// (`isocaster evaluate` prints them after the summary): gear efficiency 1,
/// safety factor 1, no acceleration, peak = rated torque, rotor inertia 0
/// (physical model), swivel distance = `b`, no motor (no constraint), no
/// stability constraint. Values written in the file but equal to the
/// default are listed too: they are the same assumption. Empty when none
/// applies.
#[must_use]
pub fn assumptions_text(d: &crate::design::Design) -> String {
    use crate::catalogue::MotorChoice;
    let mut items: Vec<String> = Vec::new();
    match &d.sizing {
        None => items
            .push("no `sizing` block: no motor is sized and no motor constraint applies".into()),
        Some(sz) => {
            let physical = d.model.physical().is_some();
            let motors = [
                (
                    "drive",
                    sz.drive.efficiency,
                    sz.drive.safety_factor,
                    sz.drive.acceleration,
                    "sizing.drive.acceleration 0 m/s^2: the peak torque is the continuous one",
                    &sz.drive.motor,
                ),
                (
                    "steer",
                    sz.steer.efficiency,
                    sz.steer.safety_factor,
                    sz.steer.angular_acceleration,
                    "sizing.steer.angular_acceleration 0 rad/s^2: the peak torque is the continuous one",
                    &sz.steer.motor,
                ),
            ];
            for (name, eta, sf, acc, acc_text, motor) in motors {
                if eta == 1.0 {
                    items.push(format!("sizing.{name}.efficiency 1: lossless gears"));
                }
                if sf == 1.0 {
                    items.push(format!("sizing.{name}.safety_factor 1: no safety factor"));
                }
                if acc == 0.0 {
                    items.push(acc_text.to_string());
                }
                match motor.as_ref().map(|m| m.choice()) {
                    None => items.push(format!(
                        "no sizing.{name}.motor: no {name} motor constraint"
                    )),
                    Some(MotorChoice::Rating(r)) => {
                        if r.peak_torque.is_none() {
                            items.push(format!(
                                "sizing.{name}.motor.peak_torque not given: peak rating = rated torque"
                            ));
                        }
                        if physical && r.rotor_inertia.is_none() {
                            items.push(format!(
                                "sizing.{name}.motor.rotor_inertia not given: rotor inertia 0 kg m^2"
                            ));
                        }
                    }
                    Some(_) => {
                        let ds = motor.as_ref().and_then(|m| m.datasheet());
                        if physical && ds.is_some_and(|ds| ds.rotor_inertia.is_none()) {
                            items.push(format!(
                                "the {name} motor's datasheet gives no rotor_inertia: rotor inertia 0 kg m^2"
                            ));
                        }
                    }
                }
            }
            if sz.steer.swivel_distance.is_none() {
                items.push(format!(
                    "sizing.steer.swivel_distance not given: the caster offset b = {} m",
                    num(d.caster.b, 6)
                ));
            }
        }
    }
    if d.margin_min.is_none() {
        items.push("no constraints.stability_margin_min: no stability constraint".into());
    }
    if items.is_empty() {
        return String::new();
    }
    let mut s = String::from(
        "\nDefaults this answer relies on (set the keys if they do not hold; see docs/FILES.md)\n",
    );
    for i in items {
        let _ = writeln!(s, "  - {i}");
    }
    s
}

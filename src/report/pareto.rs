//! A traced front (SPEC 9) for people and machines: `pareto.csv`, and
//! `pareto.svg` drawn with the house plot style ([`crate::plot::front`]).

use anyhow::Result;

use crate::objective::Metric;
use crate::optimize::active::variable_unit;
use crate::optimize::problem::SecondObjective;
use crate::pareto::{Criterion, Front, criterion_name, criterion_unit};
use crate::plot;

/// The axis label of criterion `c`, with what it measures and its unit.
#[must_use]
pub fn criterion_label(c: Criterion) -> String {
    let what = match c {
        SecondObjective::Metric(Metric::Condition(_)) => "κ objective",
        SecondObjective::Metric(_) => "1 / capability",
        SecondObjective::MotorTorque => "peak torque / rating",
    };
    match criterion_unit(c) {
        "" => format!("{}, {what}", criterion_name(c)),
        unit => format!("{}, {what} [{unit}]", criterion_name(c)),
    }
}

/// The smallest value criterion `c` can take where one is known: a
/// condition number is at least 1.
fn floor(c: Criterion) -> Option<f64> {
    matches!(c, SecondObjective::Metric(Metric::Condition(_))).then_some(1.0)
}

/// `pareto.svg` of `front`, titled `title`.
///
/// # Errors
/// If drawing fails.
pub fn pareto_svg(front: &Front, title: &str) -> Result<String> {
    let columns = front.points.first().map_or_else(Vec::new, |p| {
        p.job
            .space
            .names()
            .into_iter()
            .map(|n| match variable_unit(&n) {
                "" => n,
                u => format!("{n} [{u}]"),
            })
            .collect()
    });
    plot::front(&plot::Front {
        title: title.to_string(),
        a_label: format!("A: {}", criterion_label(front.a)),
        b_label: format!("B: {}", criterion_label(front.b)),
        a_floor: floor(front.a),
        b_floor: floor(front.b),
        ends: (
            format!("{} optimum", criterion_name(front.a)),
            format!("{} optimum", criterion_name(front.b)),
        ),
        columns,
        points: front
            .points
            .iter()
            .map(|p| plot::FrontPoint {
                a: p.a,
                b: p.b,
                dominated: p.dominated,
                values: p.x.clone(),
            })
            .collect(),
    })
}

/// `pareto.csv`: one row per point (dominated ones too, marked), pymoo's
/// shape: `point, A, B, <variables>, feasible, dominated, epsilon` (the
/// ends have no epsilon).
#[must_use]
pub fn csv(front: &Front) -> String {
    let names = front
        .points
        .first()
        .map_or_else(Vec::new, |p| p.job.space.names());
    let mut s = format!(
        "point,{},{}",
        criterion_name(front.a),
        criterion_name(front.b)
    );
    for n in &names {
        s.push(',');
        s.push_str(n);
    }
    s.push_str(",feasible,dominated,epsilon\n");
    for (i, p) in front.points.iter().enumerate() {
        s.push_str(&format!("{i},{},{}", p.a, p.b));
        for v in &p.x {
            s.push_str(&format!(",{v}"));
        }
        s.push_str(&format!(
            ",{},{},{}\n",
            p.feasible,
            p.dominated,
            p.epsilon.map_or(String::new(), |e| e.to_string())
        ));
    }
    s
}

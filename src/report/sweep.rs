//! A sweep for people and machines (`isocaster sweep`): `sweep.csv`,
//! `sweep.svg` and the summary on stderr, of a [`Sweep`] that
//! [`crate::sweep`] computed.

use std::fmt::Write as _;

use crate::format::{self, csv_cell};
use crate::sweep::Sweep;

/// The sweep as CSV: a header, then one row per grid point in grid order.
/// Columns: the x parameter's name, the y parameter's name (two axes),
/// `metric_<name>` (the chosen metric), `kappa_max`, `kappa_mean`,
/// `objective`, `kinematic`, `stability_margin`, `feasible` (`true` /
/// `false`), `tightest_constraint` (empty when none applies). Numbers are
/// written with the shortest representation that reads back exactly
/// (scientific notation for very small or large magnitudes; `inf`, `NaN`).
///
/// # Errors
/// If the CSV writer fails.
pub fn csv(s: &Sweep) -> anyhow::Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header = vec![s.x.name.to_string()];
    if let Some(y) = &s.y {
        header.push(y.name.to_string());
    }
    header.push(format!("metric_{}", s.metric.as_str()));
    for h in [
        "kappa_max",
        "kappa_mean",
        "objective",
        "kinematic",
        "stability_margin",
        "feasible",
        "tightest_constraint",
    ] {
        header.push(h.to_string());
    }
    w.write_record(&header)?;
    for p in &s.points {
        let mut row = vec![csv_cell(p.x)];
        if let Some(y) = p.y {
            row.push(csv_cell(y));
        }
        for v in [
            p.value,
            p.kappa_max,
            p.kappa_mean,
            p.objective,
            p.kinematic,
            p.stability_margin,
        ] {
            row.push(csv_cell(v));
        }
        row.push(p.feasible.to_string());
        row.push(p.tightest_constraint.clone().unwrap_or_default());
        w.write_record(&row)?;
    }
    Ok(crate::io::finish_csv(w)?)
}

/// The sweep's figure: for one axis, the metric against the parameter
/// (markers at the grid points; infeasible points, when there are any, as
/// a second series "infeasible"); for two axes, a heatmap of the metric
/// with a colour bar and, when constraints apply, the infeasible cells
/// greyed and hatched. Logarithmic value scale when the finite values span
/// more than two decades.
///
/// # Errors
/// If drawing fails.
pub fn svg(s: &Sweep) -> anyhow::Result<String> {
    use crate::plot;
    let n = s.points.len();
    let n_feasible = s.points.iter().filter(|p| p.feasible).count();
    let title = format!(
        "{}: {} over {}{}{}",
        s.name,
        s.metric.as_str(),
        s.x.name,
        s.y.as_ref()
            .map(|y| format!(" and {}", y.name))
            .unwrap_or_default(),
        if s.constrained {
            format!(" ({n_feasible} of {n} feasible)")
        } else {
            String::new()
        }
    );
    let finite: Vec<f64> = s
        .points
        .iter()
        .map(|p| p.value)
        .filter(|v| v.is_finite() && *v > 0.0)
        .collect();
    let (lo, hi) = finite
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let log = finite.len() == s.points.len() && lo > 0.0 && hi / lo > 100.0;
    match &s.y {
        None => {
            let all: Vec<(f64, f64)> = s.points.iter().map(|p| (p.x, p.value)).collect();
            let main = if s.constrained && n_feasible == n {
                format!("{} (every point feasible)", s.metric.as_str())
            } else {
                s.metric.as_str().to_string()
            };
            let mut series = vec![(main, all)];
            if n_feasible < n {
                // Markers only: a NaN after every point breaks the line.
                let bad = s
                    .points
                    .iter()
                    .filter(|p| !p.feasible)
                    .flat_map(|p| [(p.x, p.value), (p.x, f64::NAN)])
                    .collect();
                series.push((format!("infeasible ({} of {n})", n - n_feasible), bad));
            }
            plot::lines(
                &title,
                &s.x.label(),
                s.metric.label(),
                &series,
                &plot::LineOpts {
                    log_y: log,
                    markers: true,
                    ..Default::default()
                },
            )
        }
        Some(y) => {
            let xs = s.x.values();
            let ys = y.values();
            let ny = ys.len();
            let z: Vec<Vec<f64>> = (0..ny)
                .map(|iy| {
                    (0..xs.len())
                        .map(|ix| s.points[ix * ny + iy].value)
                        .collect()
                })
                .collect();
            let mask: Vec<Vec<bool>> = (0..ny)
                .map(|iy| {
                    (0..xs.len())
                        .map(|ix| !s.points[ix * ny + iy].feasible)
                        .collect()
                })
                .collect();
            let labels: Vec<Vec<String>> = (0..ny)
                .map(|iy| {
                    (0..xs.len())
                        .map(|ix| {
                            s.points[ix * ny + iy]
                                .tightest_constraint
                                .clone()
                                .unwrap_or_default()
                        })
                        .collect()
                })
                .collect();
            let best = s.best.map(|i| (i % ny, i / ny));
            plot::heatmap(&plot::Heatmap {
                title: &title,
                x_label: &s.x.label(),
                y_label: &y.label(),
                xs: &xs,
                ys: &ys,
                z: &z,
                z_label: s.metric.label(),
                mask: s.constrained.then_some(&mask[..]),
                log_z: log,
                z_range: None,
                best,
                mask_labels: s.constrained.then_some(&labels[..]),
            })
        }
    }
}

/// A short summary of the sweep for people (stderr): grid size, the best
/// point and its metrics, how many points are feasible.
#[must_use]
pub fn summary(s: &Sweep) -> String {
    let mut out = String::new();
    let n = s.points.len();
    let dims = match &s.y {
        Some(y) => format!("{} x {} = {n} points", s.x.steps, y.steps),
        None => format!("{n} points"),
    };
    let _ = writeln!(
        out,
        "sweep of {}: {dims}, metric {}",
        s.name,
        s.metric.as_str()
    );
    if s.constrained {
        let f = s.points.iter().filter(|p| p.feasible).count();
        let _ = writeln!(out, "feasible: {f} of {n}");
    }
    if s.no_effect {
        let swept = match &s.y {
            Some(y) => format!("{} and {}", s.x.name, y.name),
            None => s.x.name.to_string(),
        };
        let feasible = s.points.iter().filter(|p| p.feasible).count();
        let p = s.points.iter().find(|p| p.feasible).unwrap_or(&s.points[0]);
        let (which, but) = if feasible > 0 && feasible < s.points.len() {
            ("feasible point", " except for feasibility")
        } else {
            ("point", "")
        };
        let _ = writeln!(
            out,
            "no effect: {} is {} at every {which} (to 1e-10): {swept} does not matter here{but}, so no point is the best",
            s.metric.as_str(),
            format::fixed_trimmed(p.value, 9),
        );
    }
    if let Some(i) = s.best {
        let p = &s.points[i];
        let mut at = format!(
            "{} = {} {}",
            s.x.name,
            format::fixed_trimmed(p.x, 6),
            s.x.unit
        );
        if let (Some(y), Some(yv)) = (&s.y, p.y) {
            let _ = write!(
                at,
                ", {} = {} {}",
                y.name,
                format::fixed_trimmed(yv, 6),
                y.unit
            );
        }
        let which = if s.constrained && !s.any_feasible() {
            "best (no point is feasible)"
        } else if s.constrained {
            "best feasible"
        } else {
            "best"
        };
        let _ = writeln!(
            out,
            "{which} ({}): {at}: kappa_max {}, kappa_mean {}, objective {}, kinematic {}, stability margin {} {}{}",
            s.metric.as_str(),
            format::fixed_trimmed(p.kappa_max, 6),
            format::fixed_trimmed(p.kappa_mean, 6),
            format::fixed_trimmed(p.objective, 6),
            format::fixed_trimmed(p.kinematic, 6),
            format::fixed_trimmed(p.stability_margin, 6),
            crate::stability::MARGIN_UNIT,
            p.tightest_constraint
                .as_deref()
                .map(|t| format!(", tightest {t}"))
                .unwrap_or_default()
        );
    }
    out
}

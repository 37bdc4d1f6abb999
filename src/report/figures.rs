//! The figures of an `optimize` output directory that are drawn from a
//! design or a job's history: `capability.svg`, `base.svg`, `cnpp.svg` and
//! `convergence.svg` ([`super::directory`] writes them).

use crate::design::Design;
use crate::error::Result;
use crate::evaluate;
use crate::optimize::{self, JobResult};
use crate::plot;

/// `capability.svg` of a design with both motor ratings (SPEC 8, 11.3): at
/// the steering sample of the worst `linear_min`, the reachable
/// translational accelerations with the `linear_min` circle, the tip-safe
/// polygon, the friction disc and `safe`; with load cases (SPEC 11.4) the
/// case with the smallest `safe`. `None` without ratings.
pub fn capability_figure(d: &Design) -> Result<Option<String>> {
    use crate::capability::{self, assess, tipping};
    let Some(s) = &d.sizing else { return Ok(None) };
    let Some(tr) = capability::Transmission::from_sizing(s) else {
        return Ok(None);
    };
    // Each load case as a design of its own (the design itself without).
    let designs: Vec<(Option<&str>, Design)> = if d.model.cases().is_empty() {
        vec![(None, d.clone())]
    } else {
        d.model
            .cases()
            .iter()
            .map(|c| (Some(c.name.as_str()), d.with_case(c)))
            .collect()
    };
    let mut ws = evaluate::Scratch::new(d.objective.samples);
    let mut pick: Option<(usize, f64)> = None;
    for (i, (_, e)) in designs.iter().enumerate() {
        if let Some(cap) = evaluate::capability_of(e, &mut ws) {
            if pick.is_none_or(|(_, v)| cap.safe < v) {
                pick = Some((i, cap.safe));
            }
        }
    }
    let Some((i, _)) = pick else { return Ok(None) };
    let (case, e) = &designs[i];
    let Some(cap) = evaluate::capability_of(e, &mut ws) else {
        return Ok(None);
    };
    let k = cap.value.linear_min.sample;
    let model = e.inertia_model();
    let polygon = assess::section_of_model(&e.caster, &e.betas, &e.objective, &model, &tr, k);
    if polygon.len() < 3 {
        return Ok(None);
    }
    let tip = cap.tip_over.map(|_| ws.capability.tip_over()[k]);
    let rest = assess::rest_of(&model, s.g);
    let tip_polygon: Option<Vec<[f64; 2]>> = rest.com_height.map(|z| {
        let a = e.objective.angle(k);
        let phis: Vec<f64> = e
            .betas
            .iter()
            .map(|&b| e.objective.steering_angle(a, b))
            .collect();
        let t = tipping::Tipping {
            com: rest.com,
            com_height: z,
            g: s.g,
        };
        tipping::tip_safe_polygon(&e.caster, &e.betas, &phis, &t)
    });
    let svg = super::capability_plot::capability_svg(&super::capability_plot::CapabilityFigure {
        name: &d.name,
        sample_angle: e.objective.angle(k),
        steering: e.objective.steering.as_str(),
        polygon: &polygon,
        linear_min: cap.value.linear_min.value,
        tip_over: tip,
        tip_polygon: tip_polygon.as_deref(),
        tip_over_worst: cap.tip_over.map(|t| (t.value, e.objective.angle(t.sample))),
        friction: Some(s.steer.friction_coefficient * s.g),
        safe: Some(cap.safe),
        case: *case,
    })?;
    Ok(Some(svg))
}

/// `base.svg` (SPEC 11.1): the base as built, at the objective's worst
/// steering sample `worst_deg`.
pub fn base_figure(d: &Design, worst_deg: f64) -> Result<String> {
    let worst = worst_deg.to_radians();
    let phis: Vec<f64> = d
        .betas
        .iter()
        .map(|&b| d.objective.steering_angle(worst, b))
        .collect();
    let geo = d.geometry.as_ref();
    let housing = geo.map_or(0.0, |g| g.housing_radius);
    let sample = format!("worst sample a = {worst_deg:.1}°");
    let title = format!("{}: footprint", d.name);
    Ok(plot::footprint_picture(&plot::FootprintFigure {
        title: &title,
        caster: &d.caster,
        betas: &d.betas,
        phis: &phis,
        sample: &sample,
        swept_radius: crate::footprint::swept_radius(&d.caster, housing),
        clearance: geo.map_or(0.0, |g| g.clearance),
        outline: geo.and_then(|g| g.outline.as_ref()).map(|o| o.vertices()),
        com: d.model.physical().map_or([0.0, 0.0], |p| p.data.com),
    })?)
}

/// A job's best feasible objective after `e` evaluations of each of its
/// starts (the starts side by side: at each start's feasible improvement,
/// the best over all starts so far), as steps up to the longest start.
fn best_so_far(res: &JobResult) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = res
        .starts
        .iter()
        .flat_map(|s| &s.history)
        .filter(|h| h.violation <= 0.0 && h.objective.is_finite())
        .map(|h| (h.evaluations as f64, h.objective))
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut best: Vec<(f64, f64)> = Vec::with_capacity(pts.len());
    for (x, y) in pts {
        match best.last_mut() {
            Some(last) if y >= last.1 => {}
            Some(last) if x == last.0 => last.1 = y,
            _ => best.push((x, y)),
        }
    }
    let end = res.starts.iter().map(|s| s.evaluations).max().unwrap_or(0);
    plot::steps(&best, end as f64)
}

/// How many of a motor choice's combinations `convergence.svg` draws in
/// colour, each in the legend (the chosen one and the next best); the
/// rest are grey, one legend entry.
const CONVERGENCE_COLOURED: usize = 5;

/// `convergence.svg` and its caption: the best feasible objective against
/// evaluations, per start for one job; for a motor choice, per
/// combination (each one's best over its starts, [`best_so_far`]), the
/// chosen one first and wide, the next best in colour, the rest grey. A
/// log objective axis when the values span a decade. `None` when nothing
/// feasible was found.
pub fn convergence_figure(
    e: &evaluate::Evaluation,
    plan: &optimize::choice::Plan,
    pr: &optimize::choice::PlanResult,
) -> Result<Option<(String, String)>> {
    let res = &pr.results[pr.best];
    let choice = plan.is_choice();
    let (series, looks, muted, title, x_label, caption) = if choice {
        // The finished combinations by rank, then the others.
        let order: Vec<usize> = pr
            .candidates
            .iter()
            .filter_map(|c| plan.entries.iter().position(|e| e.motors == c.motors))
            .collect();
        let series: Vec<plot::Series> = order
            .iter()
            .enumerate()
            .map(|(k, &i)| {
                let label = format!(
                    "{}. {}{}",
                    k + 1,
                    plan.entries[i].motors.label(),
                    if i == pr.best { " (chosen)" } else { "" }
                );
                (label, best_so_far(&pr.results[i]))
            })
            .filter(|(_, p)| !p.is_empty())
            .collect();
        let n = series.len();
        let muted = (n > CONVERGENCE_COLOURED).then(|| {
            (
                CONVERGENCE_COLOURED,
                format!("{}.–{n}. (grey)", CONVERGENCE_COLOURED + 1),
            )
        });
        let looks = vec![plot::Look {
            width: 4,
            ..Default::default()
        }];
        (
            series,
            looks,
            muted,
            format!("{}: best feasible objective per motor combination", e.name),
            "evaluations of each start",
            format!(
                "convergence.svg: best feasible objective of each of the {} motor combinations (over its starts), the chosen one wide",
                plan.entries.len()
            ),
        )
    } else {
        let series: Vec<plot::Series> = res
            .starts
            .iter()
            .map(|s| {
                let pts: Vec<(f64, f64)> = s
                    .history
                    .iter()
                    .filter(|h| h.violation <= 0.0)
                    .map(|h| (h.evaluations as f64, h.objective))
                    .collect();
                (
                    format!("start {}", s.start),
                    plot::steps(&pts, s.evaluations as f64),
                )
            })
            .filter(|(_, p): &plot::Series| !p.is_empty())
            .collect();
        (
            series,
            Vec::new(),
            None,
            format!("{}: best feasible objective per start", e.name),
            "evaluations of the start",
            "convergence.svg: best feasible objective of each start".to_string(),
        )
    };
    if series.is_empty() {
        return Ok(None);
    }
    let ys: Vec<f64> = series
        .iter()
        .flat_map(|(_, p)| p.iter().map(|q| q.1))
        .collect();
    let unit = evaluate::objective_unit(e.metrics.metric);
    // A condition-number objective is at least w_max + w_mean (κ >= 1): a
    // log scale of its excess when that spans a decade and the values do not.
    let cfg = &plan.entries[pr.best].job.design.objective;
    let floor = (unit.is_empty()).then_some(cfg.w_max + cfg.w_mean);
    let positive = ys.iter().all(|&y| y > 0.0);
    let (log_y, y_floor) = match floor {
        _ if positive && plot::front::spans_decade(&ys) => (true, None),
        Some(fl) if plot::log_above(&ys, fl) => (true, Some(fl)),
        _ => (false, None),
    };
    let y_label = match unit {
        "" => "objective w_max κ_max + w_mean κ_mean".to_string(),
        unit => format!("objective w_max max + w_mean mean of 1 / capability [{unit}]"),
    };
    let y_label = match (log_y, y_floor) {
        (false, _) => y_label,
        (true, None) => format!("{y_label}, log scale"),
        (true, Some(fl)) => format!(
            "objective, log scale of (value − {})",
            crate::format::short(fl)
        ),
    };
    let svg = plot::lines(
        &title,
        x_label,
        &y_label,
        &series,
        &plot::LineOpts {
            log_x: true,
            log_y,
            y_floor,
            markers: false,
            looks,
            muted_from: muted,
            ..Default::default()
        },
    )?;
    Ok(Some((caption, svg)))
}

/// `cnpp.svg`: the condition number of the best design over the steering
/// samples, as a polar plot (a constant curve says so in its legend entry:
/// its worst angle is noise).
pub fn cnpp_figure(e: &evaluate::Evaluation) -> Result<String> {
    let pts: Vec<(f64, f64)> = e
        .metrics
        .samples
        .iter()
        .map(|s| (s.angle_rad, s.kappa))
        .collect();
    let label = if e.metrics.constant {
        format!("κ constant = {:.6}", e.metrics.kappa_max)
    } else {
        format!("best design, κ max {:.6}", e.metrics.kappa_max)
    };
    Ok(plot::cnpp(
        &format!(
            "{}: condition number of Λ ({}, {} steering)",
            e.name,
            e.metrics.metric.as_str(),
            e.metrics.steering.as_str(),
        ),
        &[(label, pts)],
        None,
        match e.metrics.steering {
            crate::objective::Steering::Heading => "heading a = β_i + φ_i [°]",
            crate::objective::Steering::Common => "common steering angle φ [°]",
        },
    )?)
}

//! Pareto fronts of two objectives by the epsilon-constraint method (SPEC 9).
//!
//! The two single-objective optima fix the ends of the front: `A*` (the
//! optimum of `A`, where `B` is largest, `B_hi`) and `B*` (the optimum of
//! `B`, where `B` is smallest, `B_lo`). Between them, for `j = 1 .. N-2`,
//! the point `j` minimises `A` subject to `B <= epsilon_j`, `epsilon_j =
//! B_hi + (B_lo - B_hi) j / (N - 1)`, with the full constrained solver: the
//! bound is the constraint `pareto_epsilon` (`g = B / epsilon - 1`) of the
//! same machinery, so the polish lands on it. `N` counts the ends. Every
//! job runs with the problem's seed, so the front is deterministic for a
//! seed and independent of the thread count.

use crate::objective::{Metric, ObjectiveConfig};
use crate::optimize::problem::{Epsilon, Evaluator, JobMonitor, SecondObjective};
use crate::optimize::{Job, JobResult};

/// One objective of a front (SPEC 9): a metric, or `motor_torque`.
pub type Criterion = SecondObjective;

/// Default number of points of a front, the ends included.
pub const DEFAULT_POINTS: usize = 11;

/// The criterion named `name`: `translational`, `full`,
/// `linear_acceleration`, `angular_acceleration` or `motor_torque`.
#[must_use]
pub fn criterion(name: &str) -> Option<Criterion> {
    Some(match name {
        "translational" => SecondObjective::Metric(Metric::Translational),
        "full" => SecondObjective::Metric(Metric::Full),
        "linear_acceleration" => SecondObjective::Metric(Metric::LinearAcceleration),
        "angular_acceleration" => SecondObjective::Metric(Metric::AngularAcceleration),
        "motor_torque" => SecondObjective::MotorTorque,
        _ => return None,
    })
}

/// The name of a criterion as [`criterion`] reads it.
#[must_use]
pub fn criterion_name(c: Criterion) -> &'static str {
    match c {
        SecondObjective::Metric(m) => m.as_str(),
        SecondObjective::MotorTorque => "motor_torque",
    }
}

/// The unit of criterion `c`'s values as summaries show them: that of the
/// metric's objective ([`crate::evaluate::objective_unit`]); `motor_torque`
/// is a ratio of torques (dimensionless).
#[must_use]
pub fn criterion_unit(c: Criterion) -> &'static str {
    match c {
        SecondObjective::Metric(m) => crate::evaluate::objective_unit(m),
        SecondObjective::MotorTorque => "",
    }
}

/// `A,B`, two objective names, parsed; `Err` says what is wrong.
pub fn parse_objectives(s: &str) -> Result<(Criterion, Criterion), String> {
    const KNOWN: &str =
        "translational, full, linear_acceleration, angular_acceleration, motor_torque";
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != 2 {
        return Err(format!("expected two names A,B (got `{s}`)"));
    }
    let mut out = Vec::new();
    for p in &parts {
        out.push(
            criterion(p)
                .ok_or_else(|| format!("unknown objective `{p}` (expected one of {KNOWN})"))?,
        );
    }
    if out[0] == out[1] {
        return Err(format!("A and B must differ (got `{s}`)"));
    }
    Ok((out[0], out[1]))
}

/// The job that minimises `a`, with `B <= epsilon` when `epsilon` is given.
#[must_use]
pub fn job_for(base: &Job, a: Criterion, epsilon: Option<Epsilon>) -> Job {
    let mut job = base.clone();
    match a {
        SecondObjective::Metric(m) => {
            job.design.objective.metric = m;
            job.goal.minimise_motor_torque = false;
        }
        SecondObjective::MotorTorque => job.goal.minimise_motor_torque = true,
    }
    job.goal.epsilon = epsilon;
    job
}

/// The value of criterion `c` at `x` of `job`'s space (objective weights of
/// the problem).
#[must_use]
pub fn value_at(base: &Job, c: Criterion, x: &[f64]) -> f64 {
    let job = job_for(base, c, None);
    let shared = JobMonitor::new();
    let ev = Evaluator::new(&job, &shared);
    ev.assess(x).objective
}

/// Whether the metrics of criterion `c` can be computed for `job` (the
/// acceleration metrics and `motor_torque` need both motor ratings).
#[must_use]
pub fn available(job: &Job, c: Criterion) -> bool {
    let rated = job
        .design
        .sizing
        .as_ref()
        .and_then(crate::capability::Transmission::from_sizing)
        .is_some();
    match c {
        SecondObjective::Metric(m) if m.is_acceleration() => rated,
        SecondObjective::Metric(_) => true,
        SecondObjective::MotorTorque => rated,
    }
}

/// One point of a front.
#[derive(Clone, Debug)]
pub struct Point {
    /// `epsilon` of an interior point; `None` at the ends.
    pub epsilon: Option<f64>,
    /// The job that found it (its result file is written from it).
    pub job: Job,
    pub result: JobResult,
    /// `x` of the best design.
    pub x: Vec<f64>,
    /// Values of `A` and `B`.
    pub a: f64,
    pub b: f64,
    /// Feasible under the problem's constraints and its epsilon.
    pub feasible: bool,
    /// Dominated by another point of the front (then dropped).
    pub dominated: bool,
}

/// A traced front, in the order of increasing `epsilon` index (the `A`
/// optimum first, the `B` optimum last).
#[derive(Clone, Debug)]
pub struct Front {
    pub a: Criterion,
    pub b: Criterion,
    pub points: Vec<Point>,
    /// Whether the trace stopped early (Ctrl-C): the finished points stay.
    pub interrupted: bool,
}

impl Front {
    /// The non-dominated points.
    pub fn kept(&self) -> impl Iterator<Item = (usize, &Point)> {
        self.points.iter().enumerate().filter(|(_, p)| !p.dominated)
    }
}

/// `p` is dominated by `q`: no worse in both, better in one (relative
/// tolerance `1e-12` against round-off of equal values).
#[must_use]
pub fn dominates(q: (f64, f64), p: (f64, f64)) -> bool {
    let tol = |v: f64| 1e-12 * v.abs().max(1e-300);
    let le = |x: f64, y: f64| x <= y + tol(y);
    let lt = |x: f64, y: f64| x < y - tol(y);
    le(q.0, p.0) && le(q.1, p.1) && (lt(q.0, p.0) || lt(q.1, p.1))
}

/// Marks the dominated points (infeasible points are dominated by any
/// feasible one).
pub fn mark_dominated(points: &mut [Point]) {
    let vals: Vec<(f64, f64, bool)> = points.iter().map(|p| (p.a, p.b, p.feasible)).collect();
    for (i, p) in points.iter_mut().enumerate() {
        p.dominated = vals.iter().enumerate().any(|(j, q)| {
            j != i
                && ((q.2 && !vals[i].2)
                    || (q.2 == vals[i].2 && dominates((q.0, q.1), (vals[i].0, vals[i].1))))
        });
    }
}

/// Traces the front of `a` against `b` with `n >= 2` points, the ends
/// included. `run` runs one job (the caller owns threads, progress and the
/// interrupt: it returns `None` once interrupted, and the finished points
/// are kept); `done(i)` is called after each point.
pub fn trace(
    base: &Job,
    a: Criterion,
    b: Criterion,
    n: usize,
    mut run: impl FnMut(&Job) -> Option<JobResult>,
    mut done: impl FnMut(usize),
) -> Front {
    let n = n.max(2);
    let mut points = Vec::with_capacity(n);
    let mut interrupted = false;
    let finish = |job: Job, epsilon: Option<f64>, res: JobResult, points: &mut Vec<Point>| {
        let x = res.best().x.clone();
        let feasible = res.feasible();
        points.push(Point {
            epsilon,
            a: value_at(base, a, &x),
            b: value_at(base, b, &x),
            job,
            result: res,
            x,
            feasible,
            dominated: false,
        });
    };
    // The ends first: A* and B*.
    let ends = [job_for(base, a, None), job_for(base, b, None)];
    let mut end_points = Vec::new();
    for job in ends {
        match run(&job) {
            Some(res) if !res.interrupted => {
                finish(job, None, res, &mut end_points);
                done(end_points.len() - 1);
            }
            _ => {
                interrupted = true;
                break;
            }
        }
    }
    if end_points.len() == 2 {
        let end_b = end_points.pop().expect("two ends");
        points.push(end_points.pop().expect("two ends"));
        let (b_hi, b_lo) = (points[0].b, end_b.b);
        for j in 1..n - 1 {
            let eps = b_hi + (b_lo - b_hi) * j as f64 / (n - 1) as f64;
            let job = job_for(
                base,
                a,
                Some(Epsilon {
                    objective: b,
                    epsilon: eps,
                }),
            );
            match run(&job) {
                Some(res) if !res.interrupted => {
                    finish(job, Some(eps), res, &mut points);
                    done(points.len());
                }
                _ => {
                    interrupted = true;
                    break;
                }
            }
        }
        points.push(end_b);
    } else {
        points.extend(end_points);
    }
    mark_dominated(&mut points);
    Front {
        a,
        b,
        points,
        interrupted,
    }
}

/// The objective settings of criterion `c` under `cfg` (the weights stay).
#[must_use]
pub fn config_of(cfg: &ObjectiveConfig, c: Criterion) -> ObjectiveConfig {
    match c {
        SecondObjective::Metric(m) => ObjectiveConfig { metric: m, ..*cfg },
        SecondObjective::MotorTorque => *cfg,
    }
}

/// `pareto.csv`: one row per point (dominated ones too, marked), pymoo's
/// shape: `point, A, B, <variables>, feasible, dominated, epsilon, g_epsilon`.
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

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// `pareto.svg`: the front (kept points joined, dominated ones hollow), its
/// two ends labelled, and a table of each kept point's variables.
#[must_use]
pub fn svg(front: &Front, title: &str) -> String {
    let (w, h) = (900.0, 560.0);
    let (x0, y0, pw, ph) = (80.0, 50.0, 460.0, 440.0);
    let pts: Vec<(usize, &Point)> = front.points.iter().enumerate().collect();
    let fin = |v: f64| v.is_finite();
    let xs: Vec<f64> = pts.iter().map(|(_, p)| p.a).filter(|v| fin(*v)).collect();
    let ys: Vec<f64> = pts.iter().map(|(_, p)| p.b).filter(|v| fin(*v)).collect();
    let range = |v: &[f64]| {
        let lo = v.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        if !lo.is_finite() {
            (0.0, 1.0)
        } else if hi - lo <= 1e-12 * hi.abs().max(1.0) {
            (lo - 0.5 * lo.abs().max(1e-9), hi + 0.5 * hi.abs().max(1e-9))
        } else {
            let m = 0.06 * (hi - lo);
            (lo - m, hi + m)
        }
    };
    let (xl, xh) = range(&xs);
    let (yl, yh) = range(&ys);
    let px = |v: f64| x0 + (v - xl) / (xh - xl) * pw;
    let py = |v: f64| y0 + ph - (v - yl) / (yh - yl) * ph;
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"{}\" y=\"24\" font-size=\"15\">{}</text>\n",
        x0,
        esc(title)
    );
    s.push_str(&format!(
        "<rect x=\"{x0}\" y=\"{y0}\" width=\"{pw}\" height=\"{ph}\" fill=\"none\" stroke=\"#444\"/>\n"
    ));
    for t in 0..=4 {
        let f = t as f64 / 4.0;
        let (vx, vy) = (xl + f * (xh - xl), yl + f * (yh - yl));
        s.push_str(&format!(
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{}</text>\n<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>\n",
            px(vx), y0 + ph + 16.0, fmt(vx), x0 - 6.0, py(vy) + 4.0, fmt(vy)
        ));
    }
    s.push_str(&format!(
        "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{} (A, lower is better)</text>\n",
        x0 + pw / 2.0,
        y0 + ph + 36.0,
        criterion_name(front.a)
    ));
    s.push_str(&format!(
        "<text transform=\"translate({:.1},{:.1}) rotate(-90)\" text-anchor=\"middle\">{} (B, lower is better)</text>\n",
        18.0,
        y0 + ph / 2.0,
        criterion_name(front.b)
    ));
    let kept: Vec<String> = front
        .kept()
        .filter(|(_, p)| fin(p.a) && fin(p.b))
        .map(|(_, p)| format!("{:.2},{:.2}", px(p.a), py(p.b)))
        .collect();
    if kept.len() > 1 {
        s.push_str(&format!(
            "<polyline points=\"{}\" fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.5\"/>\n",
            kept.join(" ")
        ));
    }
    let last = front.points.len().saturating_sub(1);
    for (i, p) in &pts {
        if !(fin(p.a) && fin(p.b)) {
            continue;
        }
        let fill = if p.dominated { "white" } else { "#1f77b4" };
        s.push_str(&format!(
            "<circle cx=\"{:.2}\" cy=\"{:.2}\" r=\"4\" fill=\"{fill}\" stroke=\"#1f77b4\"/>\n<text x=\"{:.2}\" y=\"{:.2}\">{:02}</text>\n",
            px(p.a), py(p.b), px(p.a) + 6.0, py(p.b) - 6.0, i
        ));
        let end = if *i == 0 {
            Some(format!("{} optimum", criterion_name(front.a)))
        } else if *i == last {
            Some(format!("{} optimum", criterion_name(front.b)))
        } else {
            None
        };
        if let Some(label) = end {
            s.push_str(&format!(
                "<text x=\"{:.2}\" y=\"{:.2}\" font-weight=\"bold\">{}</text>\n",
                px(p.a) + 6.0,
                py(p.b) + 16.0,
                esc(&label)
            ));
        }
    }
    // The table of each point's design values.
    let names = front
        .points
        .first()
        .map_or_else(Vec::new, |p| p.job.space.names());
    let tx = x0 + pw + 30.0;
    let mut ty = y0 + 10.0;
    let mut head = format!("pt  {:>9} {:>9}", "A", "B");
    for n in &names {
        head.push_str(&format!(" {n:>9}"));
    }
    s.push_str(&format!(
        "<text x=\"{tx}\" y=\"{ty}\" font-family=\"monospace\" font-size=\"10\" xml:space=\"preserve\">{}</text>\n",
        esc(&head)
    ));
    for (i, p) in &pts {
        ty += 14.0;
        let mut row = format!(
            "{:02}{} {:>9} {:>9}",
            i,
            if p.dominated { "*" } else { " " },
            fmt(p.a),
            fmt(p.b)
        );
        for v in &p.x {
            row.push_str(&format!(" {:>9}", fmt(*v)));
        }
        s.push_str(&format!(
            "<text x=\"{tx}\" y=\"{ty}\" font-family=\"monospace\" font-size=\"10\" xml:space=\"preserve\">{}</text>\n",
            esc(&row)
        ));
    }
    ty += 18.0;
    s.push_str(&format!(
        "<text x=\"{tx}\" y=\"{ty}\" font-size=\"10\">* dominated (dropped); point-NN.json holds each design</text>\n"
    ));
    s.push_str("</svg>\n");
    s
}

/// Five significant digits.
fn fmt(v: f64) -> String {
    if !v.is_finite() {
        return v.to_string();
    }
    let s = format!("{v:.5}");
    if v.abs() >= 1e4 || (v != 0.0 && v.abs() < 1e-3) {
        format!("{v:.3e}")
    } else {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

//! Optima that are not points: the variables an optimum does not decide
//! (`optimize::undecided`) and `objective.tie_break`, which decides them.
//!
//! The base is `isocaster init --model physical`: four polar casters
//! under the heading pattern have a translational `Lambda_aug` that is a
//! multiple of the identity exactly when each wheel's rolling and lateral
//! inertia balance, one equation in `(b, r)`, so `kappa = 1` along a curve
//! and the optimiser's point on it is an accident. The references here do
//! not use the optimiser: designs are evaluated by `evaluate::assess_once`,
//! and the curve is found by a golden-section search of `r` at fixed `b`
//! (kappa is V-shaped in `r` about the curve).

use crate::common::*;

use isocaster::design::{Design, ModelKind};
use isocaster::evaluate::{self, SecondObjective};
use isocaster::optimize::choice::{Plan, PlanResult, find_undecided, run_plan};
use isocaster::optimize::problem::JobMonitor;
use isocaster::optimize::tie_break::break_ties;
use isocaster::optimize::undecided::{Limit, UNDECIDED_TOL};
use isocaster::optimize::{Job, Overrides};
use isocaster::{spec, template};
use serde_json::Value;

/// The physical template, `edit`ed.
fn physical(edit: impl FnOnce(&mut Value)) -> Value {
    let mut v: Value =
        serde_json::from_str(&template::problem_text(ModelKind::Physical, "base")).unwrap();
    edit(&mut v);
    v
}

fn without_tie_break(v: &mut Value) {
    let o = v["objective"].as_object_mut().unwrap();
    o.remove("tie_break");
    o.remove("tie_tolerance");
}

/// The plan of problem `v`, run on 2 threads (and its tie-break and
/// undecided probes, as `optimize` runs them).
fn solve(v: &Value) -> (Plan, PlanResult) {
    let path = root().join("problems/undecided.json");
    let pf = spec::parse(&serde_json::to_string(v).unwrap(), &path).unwrap();
    let plan = Plan::prepare(&pf, &path, &Overrides::default()).unwrap();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let shared = JobMonitor::new();
    let pr = pool.install(|| {
        let mut pr = run_plan(&plan, &shared);
        assert!(!pr.interrupted);
        break_ties(&plan, &mut pr, &shared);
        find_undecided(&plan, &mut pr, &shared);
        pr
    });
    (plan, pr)
}

fn job(plan: &Plan) -> &Job {
    &plan.entries[0].job
}

/// The design of `job` with `b` and `r` replaced.
fn with_br(job: &Job, b: f64, r: f64) -> Design {
    let mut d = job.design.clone();
    d.caster.b = b;
    d.caster.r = r;
    d
}

/// At fixed `b`: the `r` of least objective by golden section over the
/// bounds of `r` (the objective is V-shaped about the curve), and its
/// assessment.
fn valley_r(job: &Job, b: f64) -> (f64, evaluate::Assessed) {
    let f = |r: f64| evaluate::assess_once(&with_br(job, b, r)).objective.value;
    let (mut lo, mut hi) = (0.03, 0.1);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..80 {
        let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if f(x1) <= f(x2) {
            hi = x2;
        } else {
            lo = x1;
        }
    }
    let r = 0.5 * (lo + hi);
    (r, evaluate::assess_once(&with_br(job, b, r)))
}

/// Without a tie-break, `b` and `r` are undecided: each end of the ranges
/// found is a feasible design at the optimum's objective (evaluated apart
/// from the optimiser), the ranges hold the optimiser's values and span
/// more than a tenth of b's bounds, and beyond each end of b's range the
/// best feasible r of a golden-section search stays clearly above the
/// optimum (the curve leaves the feasible set there). `h` (flat under the
/// translational metric) is not free here; nothing else is undecided.
#[test]
fn an_isotropic_curve_leaves_b_and_r_undecided() {
    let v = physical(without_tie_break);
    let (plan, pr) = solve(&v);
    let job = job(&plan);
    let res = &pr.results[pr.best];
    let f0 = res.best().assessment.objective;
    assert!((f0 - 1.0).abs() < 1e-9, "isotropic: {f0}");
    let names = job.space.names();
    let found: Vec<&str> = pr
        .undecided
        .iter()
        .map(|u| names[u.index].as_str())
        .collect();
    assert_eq!(found, ["b", "r"]);
    let x = &res.best().x;
    for u in &pr.undecided {
        let i = u.index;
        assert!(
            u.range[0] <= x[i] && x[i] <= u.range[1],
            "{:?} holds {}",
            u.range,
            x[i]
        );
        for end in &u.ends {
            let d = job.design_at(end);
            let a = evaluate::assess_once(&d);
            assert!(a.feasible(), "end {end:?} is feasible");
            assert!(
                a.objective.value <= f0 * (1.0 + UNDECIDED_TOL),
                "end {end:?}: {} against {f0}",
                a.objective.value
            );
        }
        // The ends' values of the variable are the range's.
        assert_eq!([u.ends[0][i], u.ends[1][i]], u.range);
        // b and r follow each other.
        let followers: Vec<usize> = u.followers(job).iter().map(|f| f.0).collect();
        assert_eq!(followers, [1 - i]);
    }
    let b = &pr.undecided[0];
    assert!(
        b.range[1] - b.range[0] > 0.1 * (0.1 - 0.01),
        "{:?}",
        b.range
    );
    // What ends b's range is named: a constraint on each side here.
    for l in b.limits {
        assert!(matches!(l, Limit::Constraint(_)), "{:?}", b.limits);
    }
    // Beyond each end no feasible design reaches the optimum: the golden
    // section's r at b 2 % of b's bounds outside (projected onto the
    // feasible designs by clamping it into the feasible r nearest it on a
    // fine grid) stays above it by far more than the tolerance.
    for bb in [b.range[0] - 0.0018, b.range[1] + 0.0018] {
        let best_feasible = (0..=2000)
            .map(|k| 0.03 + 0.07 * k as f64 / 2000.0)
            .map(|r| evaluate::assess_once(&with_br(job, bb, r)))
            .filter(evaluate::Assessed::feasible)
            .map(|a| a.objective.value)
            .fold(f64::INFINITY, f64::min);
        assert!(
            best_feasible > f0 * (1.0 + 1e-6),
            "b = {bb}: {best_feasible}"
        );
    }
    // Inside, the curve is there: at b's midpoint the golden section
    // reaches the optimum with a feasible design.
    let (_, a) = valley_r(job, 0.5 * (b.range[0] + b.range[1]));
    assert!(a.feasible() && a.objective.value <= f0 * (1.0 + 1e-9));
    // The result says so: active entries of kind `undecided`, one note for
    // the pair.
    let (rf, _, _) = isocaster::optimize::choice::result_file(&plan, &pr);
    let r = rf.result.unwrap();
    let kinds: Vec<(&str, &str)> = r
        .active
        .iter()
        .map(|a| (a.kind.as_str(), a.name.as_str()))
        .collect();
    assert_eq!(kinds, [("undecided", "b"), ("undecided", "r")]);
    let notes: Vec<&String> = r
        .notes
        .iter()
        .filter(|n| n.contains("does not decide"))
        .collect();
    assert_eq!(notes.len(), 1, "{notes:?}");
    let fmt = |v: f64| isocaster::format::table(v, 4);
    let limit = |l: Limit| match l {
        Limit::Constraint(k) => format!("{} beyond", k.name()),
        other => panic!("{other:?}"),
    };
    let b_text = format!(
        "b from {} m ({}) to {} m ({}), with r from {} m to {} m",
        fmt(b.range[0]),
        limit(b.limits[0]),
        fmt(b.range[1]),
        limit(b.limits[1]),
        fmt(b.ends[0][1]),
        fmt(b.ends[1][1])
    );
    assert!(
        notes[0].starts_with(&format!("the optimum does not decide b and r: {b_text}, ")),
        "{}\n{b_text}",
        notes[0]
    );
    assert!(notes[0].contains("objective.tie_break"), "{}", notes[0]);
    // Each entry explains its own variable.
    assert!(
        r.active[0].explanation.contains(&b_text),
        "{}",
        r.active[0].explanation
    );
    assert!(
        r.active[1].explanation.contains("r from ")
            && r.active[1].explanation.contains("with b from"),
        "{}",
        r.active[1].explanation
    );
    assert_eq!(r.active[0].value, x[0]);
    assert_eq!(r.active[1].value, x[1]);
}

/// The optimum of plan result `pr`'s chosen job.
fn f0_tb(pr: &PlanResult) -> f64 {
    pr.results[pr.best].best().assessment.objective
}

/// The thesis's four-wheel optimum is a point (b and m3 at their bounds,
/// r on drive_speed): nothing is undecided, and a tie-break finds nothing
/// to decide and leaves the design as it was, bit for bit.
#[test]
fn a_point_optimum_leaves_nothing_undecided() {
    let text = std::fs::read_to_string(root().join("problems/thesis-four-wheel.json")).unwrap();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    let (plan, pr) = solve(&v);
    assert!(pr.undecided.is_empty(), "{:?}", pr.undecided);
    v["objective"]["tie_break"] = "motor_torque".into();
    let (plan_tb, pr_tb) = solve(&v);
    let tb = pr_tb.tie_break.as_ref().expect("the tie-break ran");
    assert!(!tb.decided);
    assert!(tb.before - tb.after <= 1e-6 * tb.before);
    assert!(pr_tb.undecided.is_empty());
    let (rf, _, _) = isocaster::optimize::choice::result_file(&plan, &pr);
    let (rf_tb, _, _) = isocaster::optimize::choice::result_file(&plan_tb, &pr_tb);
    assert_eq!(rf.design, rf_tb.design);
    let r = rf_tb.result.unwrap();
    let s = r.tie_break.clone().unwrap();
    assert!(!s.decided);
    assert_eq!(s.value, s.before);
    assert!(
        r.notes.iter().any(|n| n.starts_with(
            "objective.tie_break motor_torque: the design stays the optimiser's: no design within 1e-9 (relative)"
        )),
        "{:?}",
        r.notes
    );
    // A plan that was interrupted, or found nothing feasible, gets no
    // tie-break.
    let shared = JobMonitor::new();
    let mut interrupted = pr_tb.clone();
    interrupted.tie_break = None;
    interrupted.interrupted = true;
    break_ties(&plan_tb, &mut interrupted, &shared);
    assert!(interrupted.tie_break.is_none());
    v["constraints"]["stability_margin_min"] = 0.99.into();
    let (plan_bad, mut pr_bad) = solve(&v);
    assert!(!pr_bad.results[pr_bad.best].feasible());
    assert!(pr_bad.tie_break.is_none());
    break_ties(&plan_bad, &mut pr_bad, &shared);
    assert!(pr_bad.tie_break.is_none());
}

/// With `tie_break: motor_torque` the physical template's result is the
/// design of least motor load on the curve: at the optimum's objective
/// (within the tolerance), feasible, its motor_torque the one reported and
/// well below the optimiser's design's; and no design the golden section
/// finds on the curve (b on a grid over the undecided range, r where
/// kappa is least) has a lower motor_torque. Nothing is left undecided.
#[test]
fn tie_break_chooses_the_least_loaded_design_on_the_curve() {
    let (plan, pr) = solve(&physical(without_tie_break));
    let f0 = pr.results[pr.best].best().assessment.objective;
    let b_range = pr.undecided[0].range;
    let (plan_tb, pr_tb) = solve(&physical(|_| {}));
    let tb = pr_tb.tie_break.as_ref().expect("the tie-break ran");
    assert_eq!(tb.criterion, SecondObjective::MotorTorque);
    assert!(tb.decided);
    assert!(
        tb.after < 0.9 * tb.before,
        "{} against {}",
        tb.after,
        tb.before
    );
    assert!(pr_tb.undecided.is_empty(), "{:?}", pr_tb.undecided);
    let (rf, e, _) = isocaster::optimize::choice::result_file(&plan_tb, &pr_tb);
    assert!(e.feasible);
    assert!(e.metrics.objective <= f0 * (1.0 + 1e-9) * (1.0 + 1e-12));
    let torque = evaluate::motor_torque_ratio(e.sizing.as_ref().unwrap());
    assert!(
        (torque - tb.after).abs() <= 1e-12 * tb.after,
        "{torque} against {}",
        tb.after
    );
    let r = rf.result.unwrap();
    let s = r.tie_break.clone().unwrap();
    assert_eq!((s.objective.as_str(), s.value), ("motor_torque", tb.after));
    assert_eq!(
        (s.before, s.optimum, s.decided),
        (tb.before, f0_tb(&pr_tb), true)
    );
    let note = format!(
        "objective.tie_break motor_torque: among the designs within 1e-9 (relative) of the optimum objective {}, this one has the least motor_torque: {} (the optimiser's design: {})",
        isocaster::format::table(s.optimum, 10),
        isocaster::format::table(tb.after, 6),
        isocaster::format::table(tb.before, 6)
    );
    assert!(r.notes.contains(&note), "{:?}\n{note}", r.notes);
    // The evaluations of both stages count.
    assert_eq!(
        r.evaluations,
        pr_tb.results[pr_tb.best].evaluations + tb.result.evaluations
    );
    // The reference: the curve by golden section, b over its range.
    let job = job(&plan);
    let mut best = f64::INFINITY;
    for k in 0..=16 {
        let b = b_range[0] + (b_range[1] - b_range[0]) * f64::from(k) / 16.0;
        let (_, a) = valley_r(job, b);
        if a.feasible() && a.objective.value <= f0 * (1.0 + 1e-9) {
            best = best.min(evaluate::motor_torque_ratio(a.sizing.as_ref().unwrap()));
        }
    }
    assert!(best.is_finite());
    assert!(
        tb.after <= best * (1.0 + 1e-9),
        "{} against {best}",
        tb.after
    );
    // The grid's best is near: within its spacing's worth.
    assert!(best <= tb.after * 1.05, "{best} against {}", tb.after);
}

/// An interrupt stops the probes: nothing is reported undecided then (a
/// half-probed answer could be wrong), and the tie-break does not run.
#[test]
fn an_interrupt_leaves_nothing_half_probed() {
    let path = root().join("problems/undecided.json");
    let v = physical(|_| {});
    let pf = spec::parse(&serde_json::to_string(&v).unwrap(), &path).unwrap();
    let plan = Plan::prepare(&pf, &path, &Overrides::default()).unwrap();
    let shared = JobMonitor::new();
    let mut pr = run_plan(&plan, &shared);
    shared
        .interrupt
        .store(true, std::sync::atomic::Ordering::SeqCst);
    break_ties(&plan, &mut pr, &shared);
    assert!(pr.tie_break.is_none());
    // The answer is the job's, marked interrupted (exit 1), not complete.
    assert!(pr.interrupted);
    let (rf, _, _) = isocaster::optimize::choice::result_file(&plan, &pr);
    let r = rf.result.unwrap();
    assert!(r.interrupted);
    assert!(
        r.notes
            .iter()
            .any(|n| n.starts_with("interrupted after the job had finished"))
    );
    let job = job(&plan);
    let x = pr.results[0].best().x.clone();
    assert!(isocaster::optimize::undecided::undecided(job, &x, &[], &shared).is_empty());
}

/// Bad `objective.tie_break` and `objective.tie_tolerance` get one line
/// naming the file and the key, and exit 2, from every command that reads
/// the file.
#[test]
fn bad_tie_break_keys_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    type Edit = Box<dyn Fn(&mut Value)>;
    let cases: Vec<(&str, Edit, &str)> = vec![
        (
            "objective.tie_break",
            Box::new(|v| v["objective"]["tie_break"] = "cheapest".into()),
            "unknown objective",
        ),
        (
            "objective.tie_break",
            Box::new(|v| v["objective"]["tie_break"] = "translational".into()),
            "objective.metric itself",
        ),
        (
            "objective.tie_break",
            Box::new(|v| v["objective"]["tie_break"] = serde_json::json!(["motor_torque"])),
            "",
        ),
        (
            "objective.tie_tolerance",
            Box::new(|v| v["objective"]["tie_tolerance"] = 0.0.into()),
            "must be in [1e-12, 0.5]",
        ),
        (
            "objective.tie_tolerance",
            Box::new(|v| {
                v["objective"].as_object_mut().unwrap().remove("tie_break");
            }),
            "needs objective.tie_break",
        ),
        (
            "objective.tie_break",
            Box::new(|v| {
                v["sizing"]["drive"]
                    .as_object_mut()
                    .unwrap()
                    .remove("motor");
            }),
            "needs both motors rated",
        ),
    ];
    for (k, (key, edit, says)) in cases.iter().enumerate() {
        let v = physical(edit);
        let file = dir.path().join(format!("bad-{k}.json"));
        std::fs::write(&file, serde_json::to_string(&v).unwrap()).unwrap();
        let out = dir.path().join("out");
        for args in [
            vec!["evaluate", file.to_str().unwrap()],
            vec![
                "optimize",
                file.to_str().unwrap(),
                "-o",
                out.to_str().unwrap(),
            ],
        ] {
            let cmd = args[0];
            let o = run(&args);
            let err = stderr(&o);
            assert_eq!(o.status.code(), Some(2), "{cmd} case {k}: {err}");
            assert_eq!(err.trim().lines().count(), 1, "{cmd} case {k}: {err}");
            assert!(
                err.contains(key) && err.contains(says),
                "{cmd} case {k}: {err}"
            );
            assert!(err.contains(&format!("bad-{k}.json")), "{err}");
        }
    }
    assert!(!dir.path().join("out").exists(), "nothing written");
}

/// A tie-break that does not depend on where on the set of optima the
/// design is decides nothing: gear-ratio's acceleration optimum leaves the
/// steering ratio undecided over a range, and `motor_torque` (the larger
/// motor's load: the drive's here) does not depend on it. The design stays
/// the optimiser's, and the note says the tie-break does not decide it.
#[test]
fn a_tie_break_that_ignores_the_set_decides_nothing() {
    let text = std::fs::read_to_string(root().join("problems/gear-ratio.json")).unwrap();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    v["objective"]["tie_break"] = "motor_torque".into();
    let (plan, pr) = solve(&v);
    let tb = pr.tie_break.as_ref().expect("the tie-break ran");
    assert!(!tb.decided, "{} -> {}", tb.before, tb.after);
    let names = job(&plan).space.names();
    let found: Vec<&str> = pr
        .undecided
        .iter()
        .map(|u| names[u.index].as_str())
        .collect();
    assert_eq!(found, ["steer_ratio"]);
    // Nothing else moves along it: the flat b is held where it is, and
    // both ends are feasible designs at the optimum.
    let u = &pr.undecided[0];
    assert!(u.followers(job(&plan)).is_empty());
    let res = &pr.results[pr.best];
    let f0 = res.best().assessment.objective;
    let (x, _) = isocaster::optimize::result::result_x(job(&plan), res);
    for end in &u.ends {
        assert_eq!(end.len(), x.len());
        // b (coordinate 0, flat) exactly; the drive ratio, re-optimised,
        // to its polish's spread.
        assert_eq!(end[0], x[0], "{end:?} against {x:?}");
        for j in (1..x.len()).filter(|&j| j != u.index) {
            assert!(
                (end[j] - x[j]).abs() <= 1e-9 * x[j],
                "{j}: {end:?} against {x:?}"
            );
        }
        let a = evaluate::assess_once(&job(&plan).design_at(end));
        assert!(
            a.feasible() && a.objective.value <= f0 * (1.0 + UNDECIDED_TOL),
            "{end:?}"
        );
    }
    let (rf, _, _) = isocaster::optimize::choice::result_file(&plan, &pr);
    let notes = rf.result.unwrap().notes;
    assert!(
        notes.iter().any(|n| n
            .starts_with("the optimum does not decide steer_ratio: steer_ratio from ")
            && n.contains("the others staying")
            && n.contains("motor_torque does not decide it either")),
        "{notes:?}"
    );
}

/// With motors as variables, the combinations whose objective ties with
/// the chosen one go through the tie-break too, and the least loaded wins.
/// The thesis base with a steering motor far from its limits, at 2.2 m/s:
/// NEO, Kraken X60 and Kraken X60 FOC reach the same optimum (the thesis
/// model has no rotors, and their speed limits do not bind), CIM's speed
/// limit binds and its optimum is worse. Without a tie-break NEO (listed
/// first) is chosen; `motor_torque` is then the drive's peak torque over
/// its rating, least for the FOC. Each tied candidate's value is its
/// design's motor_torque, computed apart; CIM takes no part.
#[test]
fn tie_break_chooses_among_tied_motor_combinations() {
    let text = std::fs::read_to_string(root().join("problems/catalogue-motors.json")).unwrap();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    v["variables"]["drive_motor"] =
        serde_json::json!(["NEO", "CIM", "Kraken X60", "Kraken X60 FOC"]);
    v["sizing"]["drive"]["v_max"] = 2.2.into();
    v["sizing"]["steer"]["motor"] =
        serde_json::json!({"rated_torque": 50.0, "peak_torque": 50.0, "max_speed_rpm": 20000});
    let drive =
        |plan: &Plan, pr: &PlanResult| plan.entries[pr.best].motors.drive_motor.clone().unwrap();
    let (plan, pr) = solve(&v);
    assert_eq!(drive(&plan, &pr), "NEO");
    assert!(pr.tie_break.is_none());
    v["objective"]["tie_break"] = "motor_torque".into();
    let (plan, pr) = solve(&v);
    assert_eq!(drive(&plan, &pr), "Kraken X60 FOC");
    let tb = pr.tie_break.as_ref().unwrap();
    assert_eq!(tb.among, 3);
    let ranked: Vec<(Option<usize>, String, Option<f64>)> = pr
        .candidates
        .iter()
        .map(|c| (c.rank, c.motors.drive_motor.clone().unwrap(), c.tie_break))
        .collect();
    let names: Vec<&str> = ranked.iter().map(|r| r.1.as_str()).collect();
    assert_eq!(names, ["Kraken X60 FOC", "Kraken X60", "NEO", "CIM"]);
    assert_eq!(
        ranked.iter().map(|r| r.0).collect::<Vec<_>>(),
        [Some(1), Some(2), Some(3), Some(4)]
    );
    assert_eq!(ranked[3].2, None, "CIM does not tie");
    let f0 = f0_tb(&pr);
    let cim = pr.candidates[3].objective.unwrap();
    assert!(cim > f0 * (1.0 + 1e-6), "{cim} against {f0}");
    for w in ranked[..3].windows(2) {
        assert!(
            w[0].2.unwrap() < w[1].2.unwrap() * (1.0 - 1e-6),
            "{ranked:?}"
        );
    }
    for (_, name, value) in &ranked[..3] {
        let value = value.unwrap();
        let i = plan
            .entries
            .iter()
            .position(|e| e.motors.drive_motor.as_deref() == Some(name.as_str()))
            .unwrap();
        let job = &plan.entries[i].job;
        let a = evaluate::assess_once(&job.design_at(&pr.results[i].best().x));
        let torque = evaluate::motor_torque_ratio(a.sizing.as_ref().unwrap());
        assert!(
            (torque - value).abs() <= 1e-12 * value,
            "{name}: {torque} against {value}"
        );
    }
    let (rf, e, _) = isocaster::optimize::choice::result_file(&plan, &pr);
    assert!(e.feasible);
    let r = rf.result.unwrap();
    assert_eq!(r.candidates, pr.candidates);
    assert!(
        r.notes
            .iter()
            .any(|n| n.contains("The motors too: of the 3 motor combinations")),
        "{:?}",
        r.notes
    );
    assert!(
        r.notes
            .iter()
            .any(|n| n.contains("motors chosen from 4 combinations: Kraken X60 FOC / (fixed)")),
        "{:?}",
        r.notes
    );
}

/// Only the starts that reached the tie seed the tie-break: with a short
/// search and no polish the four starts end at different objectives, and
/// the tie-break runs one warm start per start within the tolerance of the
/// best (feasible), here fewer than four.
#[test]
fn only_the_starts_that_tie_seed_the_tie_break() {
    let v = physical(|v| {
        v["solver"]["iterations"] = 3.into();
        v["solver"]["patience"] = 0.into();
        v["solver"]["polish"] = false.into();
    });
    let (_, pr) = solve(&v);
    let res = &pr.results[pr.best];
    let f0 = res.best().assessment.objective;
    let tied = res
        .starts
        .iter()
        .filter(|s| s.assessment.feasible() && s.assessment.objective <= f0 * (1.0 + 1e-9))
        .count();
    assert!((1..4).contains(&tied), "{tied} of 4 starts tie");
    let tb = pr.tie_break.as_ref().expect("the tie-break ran");
    assert_eq!(tb.result.starts.len(), tied);
}

/// `followers`: a variable moves along the range when it changes by more
/// than 1e-3 of its range between the ends (r's range is 0.07 m: 7e-5 m).
#[test]
fn followers_are_the_variables_that_move_by_a_thousandth_of_their_range() {
    let path = root().join("problems/undecided.json");
    let v = physical(without_tie_break);
    let pf = spec::parse(&serde_json::to_string(&v).unwrap(), &path).unwrap();
    let plan = Plan::prepare(&pf, &path, &Overrides::default()).unwrap();
    let job = job(&plan);
    let u = |dr: f64| isocaster::optimize::undecided::Undecided {
        index: 0,
        range: [0.02, 0.03],
        ends: [vec![0.02, 0.05], vec![0.03, 0.05 + dr]],
        limits: [Limit::Bound, Limit::Objective],
    };
    assert_eq!(u(7.1e-5).followers(job), [(1, [0.05, 0.05 + 7.1e-5])]);
    assert!(u(6.9e-5).followers(job).is_empty());
    assert_eq!(u(-7.1e-5).followers(job).len(), 1);
    assert!(u(0.0).followers(job).is_empty());
    assert!(
        u(7.1e-5)
            .describe(job)
            .contains("with r from 0.05 m to 0.05007 m")
    );
    assert!(u(0.0).describe(job).ends_with(", the others staying"));
    assert!(
        u(0.0)
            .describe(job)
            .starts_with("b from 0.02 m (its bound) to 0.03 m (the objective rising beyond)")
    );
}

/// Without motors the curve runs on until r reaches its bound (the
/// objective rises beyond, no constraint active) and until the casters
/// leave the outline (`caster_inside`): each end of b's range names what
/// ends it. An infeasible design is not probed.
#[test]
fn each_end_of_a_range_names_what_ends_it() {
    let v = physical(|v| {
        without_tie_break(v);
        let s = v["sizing"].as_object_mut().unwrap();
        s["drive"].as_object_mut().unwrap().remove("motor");
        s["steer"].as_object_mut().unwrap().remove("motor");
    });
    let (plan, pr) = solve(&v);
    let b = &pr.undecided[0];
    assert_eq!(job(&plan).space.names()[b.index], "b");
    assert_eq!(
        b.limits,
        [
            Limit::Objective,
            Limit::Constraint(isocaster::constraint::ConstraintKind::CasterInside)
        ]
    );
    // At the lower end r is at its bound.
    assert!((b.ends[0][1] - 0.03).abs() < 1e-3, "{:?}", b.ends[0]);
    // An infeasible design has nothing undecided, even on the curve
    // (b = 0.086 m, r where kappa = 1: the swept circles leave the outline),
    // where feasible designs of the same objective lie near.
    let (r, a) = valley_r(job(&plan), 0.086);
    assert!(
        !a.feasible() && a.objective.value < 1.0 + 1e-9,
        "{}",
        a.objective.value
    );
    let x = [0.086, r];
    let shared = JobMonitor::new();
    assert!(isocaster::optimize::undecided::undecided(job(&plan), &x, &[], &shared).is_empty());
}

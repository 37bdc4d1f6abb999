//! Catalogue motors (SPEC 10): derived ratings against hand computations,
//! the speed line and the current limit as binding sizing constraints, the
//! file forms of the motor block, the motor sheet and plot, and the CLI's
//! validation errors.

use crate::common::*;
use crate::golden::appendix_a as A;

use std::path::Path;

use isocaster::catalogue::{CurrentLimits, Datasheet, MotorChoice, MotorSpec};
use isocaster::constraint::ConstraintKind as K;
use isocaster::report::motor_plot::motor_plot;
use isocaster::sizing::{self, MotorRating, SizingSpec, size};
use isocaster::spec::Catalogue;
use isocaster::spec::{self, DesignFile};
use isocaster::{CasterParams, motors};
use serde_json::{Value, json};

#[track_caller]
fn rel(actual: f64, expected: f64, tol: f64) {
    let scale = expected.abs().max(1e-300);
    assert!(
        ((actual - expected) / scale).abs() <= tol,
        "got {actual}, expected {expected} (rel tol {tol})"
    );
}

fn frc() -> Catalogue {
    Catalogue::load(&root().join("problems/catalogues/frc-motors.json")).unwrap()
}

/// The thesis's design and Appendix A sizing (problems/thesis-appendix-a.json).
fn thesis() -> (CasterParams, SizingSpec) {
    let path = root().join("problems/thesis-appendix-a.json");
    let v: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let p: CasterParams = serde_json::from_value(v["design"].clone()).unwrap();
    let s: SizingSpec = serde_json::from_value(v["sizing"].clone()).unwrap();
    (p, s)
}

// ------------------------------------------------------- derived ratings --

/// NEO at 12 V: 5880 rpm, 3.28 N m, 181 A stall, 1.3 A free; 40 A limit, 20 A continuous.
///
/// ```text
/// k_t   = 3.28 / (181 - 1.3)              = 3.28 / 179.7 = 0.0182526432943795 N m/A
/// peak  = min(3.28, k_t (40 - 1.3))       = 0.0182526 * 38.7 = 0.706377295492488 N m
/// rated = k_t (20 - 1.3)                  = 0.0182526 * 18.7 = 0.341324429604897 N m
/// I(0.5 N m) = 1.3 + 0.5 / k_t            = 1.3 + 27.3933 = 28.6932926829268 A
/// n(0.5 N m) = 5880 (1 - 0.5 / 3.28)      = 5880 * 0.847561 = 4983.65853658537 rpm
/// ```
#[test]
fn neo_ratings_by_hand() {
    let r = frc().resolve("NEO", Some(40.0), Some(20.0)).unwrap();
    let l = r.line.unwrap();
    rel(l.torque_constant, 0.018_252_643_294_379_5, 1e-14);
    rel(r.rating.peak(), 0.706_377_295_492_488, 1e-14);
    rel(r.rating.rated_torque, 0.341_324_429_604_897, 1e-14);
    rel(r.rating.max_speed_rpm, 5880.0, 1e-15);
    // The shipped catalogue's estimate (scaled from the Kraken X60).
    rel(r.rating.rotor(), 2.68e-5, 1e-15);
    assert!(l.rotor_inertia_given);
    // No rotor inertia in the datasheet: 0, and the line says so.
    let bare = Catalogue::load(&root().join("tests/fixtures/motors-datasheet-only.json"))
        .unwrap()
        .resolve("NEO", Some(40.0), Some(20.0))
        .unwrap();
    assert_eq!(bare.rating.rotor(), 0.0);
    assert!(!bare.line.unwrap().rotor_inertia_given);
    rel(l.current_at_torque(0.5), 28.693_292_682_926_8, 1e-14);
    rel(l.speed_at_torque(0.5), 4_983.658_536_585_37, 1e-14);
    rel(l.torque_at_speed(4_983.658_536_585_37), 0.5, 1e-12);
}

/// Kraken X60 at 12 V: 6000 rpm, 7.09 N m, 366 A stall, 2 A free; 80 A limit, 40 A continuous.
///
/// ```text
/// k_t   = 7.09 / (366 - 2)          = 7.09 / 364 = 0.0194780219780220 N m/A
/// peak  = min(7.09, k_t (80 - 2))   = 0.0194780 * 78 = 1.51928571428571 N m
/// rated = k_t (40 - 2)              = 0.0194780 * 38 = 0.740164835164835 N m
/// without a current limit: peak = min(7.09, k_t (366 - 2)) = 7.09 N m (stall)
/// rotor inertia 5.8e-5 kg m^2 from the catalogue
/// ```
#[test]
fn kraken_ratings_by_hand() {
    let cat = frc();
    let r = cat.resolve("Kraken X60", Some(80.0), Some(40.0)).unwrap();
    rel(
        r.line.unwrap().torque_constant,
        0.019_478_021_978_022_0,
        1e-14,
    );
    rel(r.rating.peak(), 1.519_285_714_285_71, 1e-14);
    rel(r.rating.rated_torque, 0.740_164_835_164_835, 1e-14);
    rel(r.rating.rotor(), 5.8e-5, 1e-15);
    assert!(r.line.unwrap().rotor_inertia_given);

    let r = cat.resolve("Kraken X60", None, Some(40.0)).unwrap();
    rel(r.rating.peak(), 7.09, 1e-15);
    rel(r.line.unwrap().current_limit, 366.0, 1e-15);
}

/// A datasheet with `continuous_torque`: the rated torque is that figure,
/// and `continuous_current` may be left out; the current limit caps it.
///
/// ```text
/// CIM-like: 5330 rpm, 2.41 N m, 131 A, 2.7 A; continuous_torque 0.45 N m
/// k_t = 2.41 / 128.3 = 0.0187840997661730; 30 A limit: peak = k_t 27.3 = 0.512805923616524 N m
/// 20 A limit: peak = k_t 17.3 = 0.324964925954793 N m < 0.45: rated capped at the peak
/// ```
#[test]
fn continuous_torque_from_the_datasheet() {
    let ds = Datasheet {
        free_speed_rpm: 5330.0,
        stall_torque: 2.41,
        stall_current: 131.0,
        free_current: 2.7,
        voltage: 12.0,
        rotor_inertia: Some(7.5e-5),
        continuous_torque: Some(0.45),
        mass: None,
        source: None,
    };
    ds.validate("x").unwrap();
    let lim = CurrentLimits::new(Some(30.0), None);
    lim.validate(&ds, "CIM", "x").unwrap();
    let m = MotorSpec::inline("CIM".into(), ds.clone(), lim);
    let r = m.resolved().unwrap();
    rel(r.rating.rated_torque, 0.45, 1e-15);
    rel(r.rating.peak(), 0.512_805_923_616_524, 1e-14);
    let r = MotorSpec::inline("CIM".into(), ds, CurrentLimits::new(Some(20.0), None))
        .resolved()
        .unwrap();
    rel(r.rating.peak(), 0.324_964_925_954_793, 1e-14);
    rel(r.rating.rated_torque, 0.324_964_925_954_793, 1e-14);
}

// ------------------------------------------------ binding sizing constraints --

/// The thesis's drive (T = 4.9 / 12 * 2 = 0.816667 N m continuous, G = 12,
/// r = 0.0625 m) on a Kraken X60 at 80 A / 60 A: the torque ratings hold
/// (rated k_t 58 = 1.12972527 N m, peak k_t 78 = 1.51928571 N m), and the
/// speed line binds.
///
/// ```text
/// line speed at T: 6000 (1 - 0.816667 / 7.09) = 5308.8857 rpm
/// v_max = 2.9 m/s: n = 60 * 2.9 / (2 pi 0.0625) * 12 = 5317.0483 rpm
/// g = 5317.0483 / 5308.8858 - 1 = 0.0015375 > 0, although n < 6000 (free speed)
/// v_max at the line: n = 5308.8858 rpm, v = n 2 pi 0.0625 / 720 = 2.8955480 m/s, g = 0
/// ```
#[test]
fn speed_line_binds() {
    let (p, mut s) = thesis();
    s.drive.motor = Some(
        frc()
            .motor_spec("Kraken X60", CurrentLimits::new(Some(80.0), Some(60.0)))
            .unwrap(),
    );
    s.steer.motor = None;
    s.drive.v_max = 2.9;
    let z = size(&p, 4, &s);
    let t = A::DRIVE_MOTOR_TORQUE;
    let n = 60.0 * 2.9 / (std::f64::consts::TAU * 0.0625) * 12.0;
    rel(z.drive.motor_torque, t, 1e-12);
    rel(z.drive.motor_speed_rpm, n, 1e-12);
    let line_speed = 6000.0 * (1.0 - t / 7.09);
    rel(line_speed, 5_308.885_754_583_92, 1e-12);
    let c = sizing::constraints(Some(&z), 0.5, None);
    let g = c.get(K::DriveSpeed).unwrap();
    rel(g, n / line_speed - 1.0, 1e-12);
    rel(g, 0.001_537_532_470_551, 1e-9);
    assert!(n < 6000.0, "the free-speed check alone would pass");
    // The torque ratings hold: the line is what binds.
    let kt = 7.09 / 364.0;
    rel(c.get(K::DriveTorque).unwrap(), t / (kt * 58.0) - 1.0, 1e-12);
    rel(
        c.get(K::DrivePeakTorque).unwrap(),
        t / (kt * 78.0) - 1.0,
        1e-12,
    );
    assert!(c.get(K::DriveTorque).unwrap() < -0.2);
    assert_eq!(c.worst().unwrap().0, K::DriveSpeed);
    assert!(!c.is_feasible());

    // On the line: g = 0 to rounding.
    s.drive.v_max = line_speed * std::f64::consts::TAU * 0.0625 / (60.0 * 12.0);
    rel(s.drive.v_max, 2.895_548_000_928_53, 1e-12);
    let z = size(&p, 4, &s);
    let g = sizing::constraints(Some(&z), 0.5, None)
        .get(K::DriveSpeed)
        .unwrap();
    assert!(g.abs() < 1e-12, "g = {g}");

    // At or beyond the stall torque the line gives no speed: g infinite.
    s.drive.safety_factor = 7.09 / A::DRIVE_MOTOR_TORQUE_BEFORE_SAFETY * 1.01;
    let z = size(&p, 4, &s);
    assert!(z.drive.motor_torque > 7.09);
    let c = sizing::constraints(Some(&z), 0.5, None);
    assert_eq!(c.get(K::DriveSpeed), Some(f64::INFINITY));
    assert!(!c.is_feasible());
}

/// The thesis's steering (T = 14.896 / 75 = 0.198613 N m, 2250 rpm) with an
/// angular acceleration of 500 rad/s^2 on a NEO: the peak torque `T_pk`
/// needs the current `I = 1.3 + T_pk / k_t`; a current limit of exactly
/// that current puts the peak constraint on its bound (g = 0), a limit 25 A
/// higher leaves `g = T_pk / (k_t (I + 25 - 1.3)) - 1`. Either limit's
/// torque is far below the stall torque (3.28 N m): the current limit binds.
#[test]
fn current_limit_binds() {
    let (p, mut s) = thesis();
    s.drive.motor = None;
    s.steer.angular_acceleration = 500.0;
    let cat = frc();
    let kt = 3.28 / 179.7;
    let t_pk = size(&p, 4, &s).steer.motor_peak_torque;
    let j_steer = size(&p, 4, &s).steer.inertia;
    rel(t_pk, (A::T_STEER + j_steer * 500.0) / A::STEER_RATIO, 1e-12);
    let i_pk = 1.3 + t_pk / kt;
    assert!(i_pk > 12.0 && i_pk < 30.0, "I(T_pk) = {i_pk}");

    s.steer.motor = Some(
        cat.motor_spec("NEO", CurrentLimits::new(Some(i_pk), Some(i_pk)))
            .unwrap(),
    );
    let z = size(&p, 4, &s);
    let r = z.steer.rating.unwrap();
    assert!(r.peak() < 0.2 * 3.28, "current, not stall, sets the peak");
    let c = sizing::constraints(Some(&z), 0.5, None);
    let g = c.get(K::SteerPeakTorque).unwrap();
    assert!(g.abs() < 1e-12, "g = {g}");
    assert!(c.get(K::SteerTorque).unwrap() < -0.05);
    assert!(c.get(K::SteerSpeed).unwrap() < -0.5);

    let lim = i_pk + 25.0;
    s.steer.motor = Some(
        cat.motor_spec("NEO", CurrentLimits::new(Some(lim), Some(i_pk)))
            .unwrap(),
    );
    let z = size(&p, 4, &s);
    let c = sizing::constraints(Some(&z), 0.5, None);
    rel(
        c.get(K::SteerPeakTorque).unwrap(),
        t_pk / (kt * (lim - 1.3)) - 1.0,
        1e-12,
    );
    // The line check at the continuous torque: 2250 / (5880 (1 - 0.198613 / 3.28)) - 1.
    rel(
        c.get(K::SteerSpeed).unwrap(),
        A::STEER_RPM / (5880.0 * (1.0 - A::STEER_MOTOR_TORQUE / 3.28)) - 1.0,
        1e-12,
    );
}

// ------------------------------------------------------------ file forms --

#[test]
fn ratings_serialise_as_before() {
    let r = MotorRating {
        rated_torque: 0.35,
        peak_torque: Some(1.2),
        max_speed_rpm: 4000.0,
        rotor_inertia: None,
    };
    let spec: MotorSpec = r.into();
    assert_eq!(
        serde_json::to_string(&spec).unwrap(),
        serde_json::to_string(&r).unwrap()
    );
    let back: MotorSpec = serde_json::from_str(
        r#"{"rated_torque": 0.35, "peak_torque": 1.2, "max_speed_rpm": 4000}"#,
    )
    .unwrap();
    assert_eq!(back, spec);
    // Every committed result parses and writes back to the same JSON.
    for entry in std::fs::read_dir(root().join("results")).unwrap() {
        let path = entry.unwrap().path().join("result.json");
        if !path.exists() {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let pf = spec::parse(&text, &path).unwrap();
        let raw: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(
            serde_json::to_value(&pf).unwrap(),
            raw,
            "{}",
            path.display()
        );
    }
}

#[test]
fn catalogue_file_forms() {
    let cat = frc();
    let names: Vec<&str> = cat.names().collect();
    assert_eq!(
        names,
        [
            "NEO",
            "Falcon 500",
            "Kraken X60",
            "Kraken X60 FOC",
            "NEO Vortex",
            "CIM"
        ]
    );
    assert!(cat.description.is_some());
    assert!(cat.motors.iter().all(|m| m.datasheet.source.is_some()));
    rel(
        cat.get("Kraken X60 FOC").unwrap().datasheet.stall_torque,
        9.37,
        1e-15,
    );
    // A bare list is a catalogue too.
    let list = json!([{"name": "M", "free_speed_rpm": 3000, "stall_torque": 2.5,
                       "stall_current": 80, "free_current": 1.5, "voltage": 24}]);
    let c = Catalogue::parse(&list.to_string(), Path::new("list.json")).unwrap();
    rel(
        c.get("M").unwrap().datasheet.torque_constant(),
        2.5 / 78.5,
        1e-15,
    );
    let e = Catalogue::parse(
        &json!([{"name": "M", "free_speed_rpm": 3000, "stall_torque": -2.5,
                 "stall_current": 80, "free_current": 1.5, "voltage": 24}])
        .to_string(),
        Path::new("list.json"),
    )
    .unwrap_err();
    assert_eq!(e.key, "[0].stall_torque");
    // An unknown name lists the nearest names of the catalogue, nearest
    // first (5 of its 6: the farthest, "CIM", is left out).
    let (key, msg) = cat
        .motor_spec("Kraken X44", CurrentLimits::new(Some(40.0), Some(20.0)))
        .unwrap_err();
    assert_eq!(key, "name");
    let nearest = msg.find("\"Kraken X60\"").expect(&msg);
    assert!(
        msg.find("\"Falcon 500\"").is_some_and(|i| i > nearest),
        "{msg}"
    );
    assert!(!msg.contains("\"CIM\""), "{msg}");
}

/// A catalogue pick is read at validation and becomes the inline form; a
/// file with that form evaluates without the catalogue, to the same numbers.
#[test]
fn resolved_designs_are_self_contained() {
    let file = root().join("problems/catalogue-motors.json");
    let (pf, d) = spec::load(&file).unwrap();
    let file_motor = pf.sizing.as_ref().unwrap().drive.motor.as_ref().unwrap();
    assert!(matches!(file_motor.choice(), MotorChoice::Catalogue { .. }));
    assert!(file_motor.resolved().is_none());
    let sz = d.sizing.as_ref().unwrap();
    let motor = sz.drive.motor.as_ref().unwrap();
    assert!(matches!(motor.choice(), MotorChoice::Datasheet { .. }));
    assert_eq!(motor.name(), Some("Kraken X60"));
    rel(motor.rating().unwrap().peak(), 7.09 / 364.0 * 78.0, 1e-14);

    let mut inline: DesignFile = pf.clone();
    inline.sizing = d.sizing.clone();
    let text = serde_json::to_string_pretty(&inline).unwrap();
    assert!(text.contains("\"datasheet\"") && !text.contains("\"catalogue\""));
    let dir = tempfile::tempdir().unwrap();
    let moved = dir.path().join("moved.json");
    std::fs::write(&moved, &text).unwrap();
    let (_, d2) = spec::load(&moved).unwrap();
    assert_eq!(d2.sizing, d.sizing);
    let a = isocaster::evaluate::evaluate_design(&d);
    let b = isocaster::evaluate::evaluate_design(&d2);
    assert_eq!(a.constraints, b.constraints);

    // The catalogue pick itself does not resolve from elsewhere.
    let stray = dir.path().join("stray.json");
    std::fs::write(&stray, serde_json::to_string(&pf).unwrap()).unwrap();
    let e = spec::load(&stray).unwrap_err();
    assert_eq!(e.key, "sizing.drive.motor.catalogue");
}

// ------------------------------------------------------- sheet and plot --

#[test]
fn motor_sheet_of_catalogue_motors() {
    let o = run(&["motors", "problems/catalogue-motors.json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let md = stdout(&o);
    assert!(md.contains("## Catalogue motors"), "{md}");
    assert!(md.contains("| drive | Kraken X60 |"), "{md}");
    assert!(md.contains("| steer | NEO |"), "{md}");
    assert!(md.contains("| drive continuous |") && md.contains("| steer peak |"));
    assert!(!md.contains("gives no rotor inertia"), "{md}");
    // A datasheet without a rotor inertia: the sheet says it is taken as 0.
    let mut v: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("problems/catalogue-motors.json")).unwrap(),
    )
    .unwrap();
    let fixture = root().join("tests/fixtures/motors-datasheet-only.json");
    for m in ["drive", "steer"] {
        v["sizing"][m]["motor"]["catalogue"] = json!(fixture.to_str().unwrap());
    }
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("bare.json");
    std::fs::write(&f, v.to_string()).unwrap();
    let o = run(&["motors", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("NEO (steer): the datasheet gives no rotor inertia; taken as 0"));
    // Every table line of a table has the same number of cells as its header.
    let mut cells = None;
    for l in md.lines() {
        if l.starts_with('|') {
            let n = l.matches('|').count();
            assert_eq!(*cells.get_or_insert(n), n, "{l}");
        } else {
            cells = None;
        }
    }

    let o = run(&[
        "motors",
        "problems/catalogue-motors.json",
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let d = &v["motors"][0];
    let c = &d["catalogue"];
    for key in motors::CATALOGUE_COLUMNS {
        assert!(c.get(key).is_some(), "missing {key}");
    }
    assert_eq!(c["part"], "Kraken X60");
    let kt = 7.09 / 364.0;
    rel(
        c["current_limit_torque_nm"].as_f64().unwrap(),
        kt * 78.0,
        1e-14,
    );
    let t = d["motor_torque_nm"].as_f64().unwrap();
    let t_pk = d["motor_peak_torque_nm"].as_f64().unwrap();
    let n = d["motor_speed_rpm"].as_f64().unwrap();
    rel(
        c["continuous_point_current_a"].as_f64().unwrap(),
        2.0 + t / kt,
        1e-14,
    );
    rel(
        c["peak_point_current_a"].as_f64().unwrap(),
        2.0 + t_pk / kt,
        1e-14,
    );
    let line = 6000.0 * (1.0 - t / 7.09);
    rel(c["line_speed_rpm"].as_f64().unwrap(), line, 1e-14);
    rel(
        c["line_speed_margin_pct"].as_f64().unwrap(),
        (1.0 - n / line) * 100.0,
        1e-12,
    );
    rel(
        c["current_limit_margin_pct"].as_f64().unwrap(),
        (1.0 - (2.0 + t_pk / kt) / 80.0) * 100.0,
        1e-12,
    );
    // Reflected inertia J G^2 = 5.8e-5 * 6.75^2.
    rel(
        c["reflected_inertia_kgm2"].as_f64().unwrap(),
        5.8e-5 * 6.75 * 6.75,
        1e-14,
    );
    assert_eq!(v["motors"][1]["catalogue"]["rotor_inertia_given"], true); // the NEO estimate

    let o = run(&[
        "motors",
        "problems/catalogue-motors.json",
        "--format",
        "csv",
    ]);
    let text = stdout(&o);
    let mut rd = csv::Reader::from_reader(text.as_bytes());
    let headers: Vec<String> = rd.headers().unwrap().iter().map(String::from).collect();
    let expected: Vec<&str> = motors::CSV_COLUMNS
        .iter()
        .chain(motors::CATALOGUE_COLUMNS.iter())
        .copied()
        .collect();
    assert_eq!(headers, expected);
    let rows: Vec<csv::StringRecord> = rd.records().map(Result::unwrap).collect();
    let col = |name: &str| headers.iter().position(|h| h == name).unwrap();
    assert_eq!(&rows[1][col("part")], "NEO");
    // The speed rating of a catalogue motor is the line at its torque.
    rel(rows[0][col("max_speed_rpm")].parse().unwrap(), line, 1e-9);
}

#[test]
fn torque_speed_plot() {
    let (p, d) = spec::load(&root().join("problems/catalogue-motors.json")).unwrap();
    let _ = p;
    let z = size(&d.caster, d.wheel_count(), d.sizing.as_ref().unwrap());
    for (which, m) in [("drive", &z.drive), ("steer", &z.steer)] {
        let svg = motor_plot(&format!("{which} motor"), m.line.as_ref().unwrap(), m).unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert!(svg.contains("torque-speed line at 12 V"), "{which}");
        assert!(svg.contains("current limit"), "{which}");
        assert!(svg.contains("continuous:") && svg.contains("peak, at rest"));
        // The shipped NEO carries an (estimated) rotor inertia.
        assert!(
            !svg.contains("rotor inertia not in the datasheet"),
            "{which}"
        );
        if let Some(dir) = std::env::var_os("ISOCASTER_PLOT_DIR") {
            std::fs::write(Path::new(&dir).join(format!("motor-{which}.svg")), &svg).unwrap();
        }
    }
}

// ------------------------------------------------------ validation (CLI) --

/// Each catalogue error exits 2 with one line naming the file and key (the
/// corpus, tests/bad_inputs, checks every case for that); here, what the
/// messages say beyond that.
#[test]
fn catalogue_error_messages() {
    let check = |file: &str, needles: &[&str]| {
        let o = run(&["evaluate", file]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{file}: {err}");
        assert_eq!(err.lines().count(), 1, "{file}: {err}");
        for n in needles {
            assert!(err.contains(n), "{file}: no {n:?} in {err}");
        }
    };
    check(
        "tests/bad_inputs/catalogue_unknown_motor.json",
        &[
            "sizing.drive.motor.name: ",
            "\"Kraken X70\"",
            "tests/bad_inputs/catalogues/good.json",
            "\"NEO\", \"Kraken X60\"",
        ],
    );
    // A bad catalogue names the catalogue, its key, and the problem's key.
    check(
        "tests/bad_inputs/catalogue_bad_entry.json",
        &[
            "tests/bad_inputs/catalogues/bad_entry.json: motors[1].free_current: ",
            "the catalogue of tests/bad_inputs/catalogue_bad_entry.json, sizing.drive.motor.catalogue",
        ],
    );
    check(
        "tests/bad_inputs/catalogue_malformed.json",
        &[
            "tests/bad_inputs/catalogues/malformed.json: malformed JSON at line 1",
            "sizing.drive.motor.catalogue",
        ],
    );
    check(
        "tests/bad_inputs/catalogue_missing_file.json",
        &[
            "sizing.steer.motor.catalogue: cannot read catalogue tests/bad_inputs/catalogues/no-such-file.json",
        ],
    );
    check(
        "tests/bad_inputs/catalogue_current_limit_above_stall.json",
        &["(2 A, 366 A]", "got 400 A"],
    );
    check(
        "tests/bad_inputs/catalogue_continuous_above_limit.json",
        &["(2 A, 80 A]", "got 90 A"],
    );
    check(
        "tests/bad_inputs/catalogue_duplicate_name.json",
        &["motors[2].name: duplicate motor name \"NEO\" (also motors[0])"],
    );
}

/// The catalogue's rotor inertia feeds the physical model (SPEC 7): the
/// TidyBot++-class base with Kraken X60s from the catalogue (absolute path)
/// has the same `Lambda` metrics as with ratings carrying the Kraken's
/// 5.8e-5 kg m^2, and differs from a catalogue motor without an inertia.
#[test]
fn catalogue_inertia_feeds_the_physical_model() {
    let path = root().join("problems/tidybot-class.json");
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let cat = root().join("problems/catalogues/frc-motors.json");
    let dir = tempfile::tempdir().unwrap();
    let eval = |v: &Value, name: &str| {
        let f = dir.path().join(name);
        std::fs::write(&f, v.to_string()).unwrap();
        let (_, d) = spec::load(&f).unwrap();
        isocaster::evaluate::evaluate_design(&d)
    };
    let with_ratings = eval(&v, "ratings.json");
    for (m, lim, cont) in [("drive", 60.0, 10.0), ("steer", 40.0, 40.0)] {
        v["sizing"][m]["motor"] = json!({"catalogue": cat.to_str().unwrap(), "name": "Kraken X60",
                                         "current_limit": lim, "continuous_current": cont});
    }
    let with_catalogue = eval(&v, "catalogue.json");
    assert_eq!(
        with_catalogue.metrics.kappa_max,
        with_ratings.metrics.kappa_max
    );
    assert_eq!(
        with_catalogue.metrics.kappa_mean,
        with_ratings.metrics.kappa_mean
    );
    // Kraken X60 at 40 A: peak k_t (40 - 2) = 7.09 / 364 * 38 = 0.740164835164835 N m.
    let sz = with_catalogue.sizing.unwrap();
    rel(
        sz.steer.rating.unwrap().peak(),
        0.740_164_835_164_835,
        1e-14,
    );
    rel(sz.drive.reflected_inertia, 5.8e-5 * 8.14 * 8.14, 1e-14);

    let bare = root().join("tests/fixtures/motors-datasheet-only.json");
    for m in ["drive", "steer"] {
        v["sizing"][m]["motor"]["name"] = json!("NEO");
        v["sizing"][m]["motor"]["catalogue"] = json!(bare.to_str().unwrap());
    }
    let without = eval(&v, "neo.json");
    assert!(without.metrics.kappa_max != with_ratings.metrics.kappa_max);
    assert_eq!(without.sizing.unwrap().drive.reflected_inertia, 0.0);
}

/// The optimiser lands on the binding constraints (g within 1e-9 of 0): the
/// drive's speed line at its peak torque (SPEC 11.5, `drive_peak_speed`:
/// with an acceleration the peak torque must still be there at top speed,
/// which is stricter than the line at the continuous torque; below the free
/// speed: the line, not the free speed, binds; the wheel radius is pushed
/// down until it does) and the steering
/// motor's current limit (30 A continuous and limit: the peak torque
/// `k_t (30 - 1.3) = 3.28 / 179.7 * 28.7 = 0.523850862548692 N m` binds,
/// far below the 3.28 N m stall). The result carries both motors inline
/// and evaluates on its own.
#[test]
fn optimiser_lands_on_the_line_and_the_current_limit() {
    let mut v: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("problems/catalogue-motors.json")).unwrap(),
    )
    .unwrap();
    let cat = root().join("problems/catalogues/frc-motors.json");
    v["name"] = json!("binding");
    v["variables"] = json!({"b": [0.01, 0.1], "r": [0.02, 0.1]});
    v["solver"] = json!({"name": "particle-swarm", "seed": 5, "restarts": 2, "iterations": 60});
    v["sizing"]["drive"]["v_max"] = json!(3.0);
    v["sizing"]["steer"]["angular_acceleration"] = json!(200.0);
    for m in ["drive", "steer"] {
        v["sizing"][m]["motor"]["catalogue"] = json!(cat.to_str().unwrap());
    }
    v["sizing"]["steer"]["motor"]["current_limit"] = json!(30.0);
    v["sizing"]["steer"]["motor"]["continuous_current"] = json!(30.0);
    let dir = tempfile::tempdir().unwrap();
    let problem = dir.path().join("binding.json");
    std::fs::write(&problem, v.to_string()).unwrap();
    let out = dir.path().join("out");
    let o = run(&[
        "optimize",
        problem.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = std::fs::read_to_string(out.join("result.json")).unwrap();
    assert!(
        !text.contains("\"catalogue\""),
        "result refers to the catalogue"
    );
    let r: Value = serde_json::from_str(&text).unwrap();
    let e = &r["result"]["evaluation"];
    let g = |name: &str| {
        e["constraints"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["name"] == name)
            .unwrap()["value"]
            .as_f64()
            .unwrap()
    };
    assert!(
        g("drive_peak_speed").abs() < 1e-9,
        "drive_peak_speed {}",
        g("drive_peak_speed")
    );
    assert!(g("drive_speed") < -0.01, "drive_speed {}", g("drive_speed"));
    assert!(
        g("steer_peak_torque").abs() < 1e-9,
        "steer_peak_torque {}",
        g("steer_peak_torque")
    );
    let d = &e["sizing"]["drive"];
    let n = d["motor_speed_rpm"].as_f64().unwrap();
    let t = d["motor_peak_torque"].as_f64().unwrap();
    // The free-speed check alone would leave 4 % and more.
    assert!(n / 6000.0 - 1.0 < -0.04, "n = {n}");
    rel(n, 6000.0 * (1.0 - t / 7.09), 1e-9);
    let s = &e["sizing"]["steer"];
    rel(
        s["rating"]["peak_torque"].as_f64().unwrap(),
        0.523_850_862_548_692,
        1e-13,
    );
    rel(
        s["motor_peak_torque"].as_f64().unwrap(),
        0.523_850_862_548_692,
        1e-9,
    );
    let md = std::fs::read_to_string(out.join("motors.md")).unwrap();
    assert!(md.contains("## Catalogue motors"));

    // The result evaluates without the catalogue, to the same constraints.
    let o = run(&[
        "evaluate",
        out.join("result.json").to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let again: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(again["constraints"], e["constraints"]);
}

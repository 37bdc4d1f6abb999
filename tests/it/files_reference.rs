//! docs/FILES.md, the file reference users have, against the schema: every
//! key that the file types serialise appears in it, the parameter table is
//! the library's, and its examples are valid problems. The key list comes
//! from the code: a maximal file is built with struct literals (so a new
//! field does not compile here until it is added) and serialised.

use crate::common;

use std::collections::BTreeSet;

use isocaster::catalogue::{CurrentLimits, Datasheet, MotorSpec};
use isocaster::design::ModelKind;
use isocaster::model::CasterParams;
use isocaster::optimize::choice::{CandidateSummary, Combination};
use isocaster::sizing::{DriveSpec, LoadSharing, MotorRating, SizingSpec, SteerSpec};
use isocaster::spec::{
    CatalogueMotor, ChassisSpec, ConstraintsSpec, DesignFile, ForkSpec, MotorNames, ObjectiveSpec,
    PhysicalSpec, Placement, ResultBlock, RotorSpec, SolverName, SolverSpec, StartSummary,
    VariablesSpec, Weights, WheelSpec, WheelsSpec,
};
use serde_json::Value;

fn reference() -> String {
    std::fs::read_to_string(common::root().join("docs/FILES.md")).expect("docs/FILES.md")
}

/// Every word written in backticks in the reference.
fn backticked(doc: &str) -> BTreeSet<String> {
    doc.split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

/// Dotted key paths of a JSON value: objects add `.key`, arrays `[]`;
/// `result.evaluation` is `evaluate --json`'s output and is not descended.
fn keys(v: &Value, prefix: &str, out: &mut BTreeSet<String>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                let p = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                out.insert(p.clone());
                if p != "result.evaluation" {
                    keys(x, &p, out);
                }
            }
        }
        Value::Array(a) => {
            for x in a {
                keys(x, &format!("{prefix}[]"), out);
            }
        }
        _ => {}
    }
}

/// The motor block's keys are documented once, as `motor.<key>`.
fn documented_as(key: &str) -> String {
    for m in ["sizing.drive.motor", "sizing.steer.motor"] {
        if let Some(rest) = key.strip_prefix(m) {
            if !rest.is_empty() {
                return format!("motor{rest}");
            }
        }
    }
    key.to_string()
}

fn datasheet() -> Datasheet {
    Datasheet {
        free_speed_rpm: 6000.0,
        stall_torque: 7.09,
        stall_current: 366.0,
        free_current: 2.0,
        voltage: 12.0,
        rotor_inertia: Some(5.8e-5),
        continuous_torque: Some(1.5),
        mass: Some(0.54),
        source: Some("sheet".into()),
    }
}

/// A file with every key of the schema set to a value that serialises.
fn maximal(drive_motor: MotorSpec, steer_motor: MotorSpec) -> DesignFile {
    DesignFile {
        name: Some("x".into()),
        description: Some("d".into()),
        model: ModelKind::Physical,
        wheels: WheelsSpec {
            count: 3,
            placement: Placement::AnglesDeg(vec![0.0, 120.0, 240.0]),
        },
        design: CasterParams {
            b: 0.02,
            r: 0.06,
            h: 0.3,
            t: 0.03,
            w: 0.1,
            m1: 1.0,
            m2: 3.0,
            m3: 50.0,
        },
        physical: Some(PhysicalSpec {
            chassis: ChassisSpec {
                mass: 100.0,
                yaw_inertia: 5.0,
                com: [0.0, 0.0],
                com_height: Some(0.3),
            },
            fork: ForkSpec {
                com_offset: Some(0.01),
                yaw_inertia: Some(0.001),
            },
            wheel: WheelSpec {
                spin_inertia: Some(0.001),
                yaw_inertia: Some(0.001),
            },
            rotors: vec![RotorSpec {
                name: Some("r".into()),
                inertia: 1e-5,
                steer: 1.0,
                wheel: 1.0,
                chassis: 1.0,
            }],
        }),
        geometry: Some(isocaster::footprint::GeometrySpec {
            outline: Some(isocaster::footprint::Outline::Rectangle([0.8, 0.7])),
            clearance: 0.005,
            housing_radius: 0.1,
        }),
        objective: ObjectiveSpec {
            metric: Default::default(),
            steering: Default::default(),
            samples: 36,
            weights: Weights {
                max: 0.5,
                mean: 0.5,
            },
            characteristic_length: Some(0.3),
            tie_break: Some("motor_torque".into()),
            tie_tolerance: Some(1e-6),
        },
        sizing: Some(SizingSpec {
            g: 9.81,
            payload: Some(100.0),
            load_sharing: LoadSharing::Equal,
            include_link_masses: true,
            yaw_rate_max: 0.5,
            drive: DriveSpec {
                rolling_coefficient: 0.08,
                v_max: 1.2,
                stages: vec![4.0, 3.0],
                efficiency: 0.9,
                safety_factor: 2.0,
                acceleration: 0.5,
                coupling: 1.0,
                motor: Some(drive_motor),
            },
            steer: SteerSpec {
                friction_coefficient: 0.8,
                swivel_distance: Some(0.019),
                turn_rate: isocaster::sizing::TurnRate::Kinematic,
                stages: vec![75.0],
                efficiency: 0.9,
                safety_factor: 1.0,
                angular_acceleration: 2.0,
                motor: Some(steer_motor),
            },
        }),
        constraints: Some(ConstraintsSpec {
            stability_margin_min: Some(0.25),
            acceleration_min: Some(1.5),
            angular_acceleration_min: Some(4.0),
            kappa_max: Some(1.2),
            motors_cannot_tip: false,
            motors_cannot_slip: true,
        }),
        load_cases: None,
        variables: Some(VariablesSpec {
            b: Some([0.01, 0.1]),
            r: Some([0.01, 0.1]),
            h: Some([0.1, 0.5]),
            t: Some([0.01, 0.1]),
            w: Some([0.01, 0.1]),
            m1: Some([0.5, 2.0]),
            m2: Some([1.0, 5.0]),
            m3: Some([10.0, 50.0]),
            placement: true,
            drive_ratio: Some([4.0, 20.0]),
            steer_ratio: Some([10.0, 80.0]),
            drive_motor: Some(MotorNames::All),
            steer_motor: Some(MotorNames::List(vec!["NEO".into()])),
        }),
        solver: Some(SolverSpec {
            name: SolverName::NelderMead,
            seed: 1,
            restarts: Some(2),
            iterations: Some(10),
            population: Some(20),
            patience: Some(25),
            tolerance: Some(1e-9),
            temperature: Some(0.1),
            polish: Some(true),
        }),
        result: Some(ResultBlock {
            solver: "nelder-mead".into(),
            seed: 1,
            evaluations: 10,
            wall_time_s: 0.1,
            winner_evaluations: Some(4),
            winner_wall_time_s: Some(0.05),
            interrupted: false,
            feasible: true,
            threads: 1,
            notes: vec!["n".into()],
            starts: vec![StartSummary {
                start: 0,
                seed: 1,
                evaluations: 10,
                objective: 1.1,
                max_violation: -0.1,
                feasible: true,
            }],
            evaluation: serde_json::json!({}),
            active: vec![isocaster::optimize::active::ActiveEntry {
                kind: "bound".into(),
                name: "b".into(),
                value: 0.1,
                bound: Some("upper".into()),
                sensitivity: 0.07,
                unit: "per m".into(),
                explanation: "e".into(),
            }],
            candidates: vec![CandidateSummary {
                rank: Some(1),
                motors: Combination {
                    drive_motor: Some("NEO".into()),
                    steer_motor: Some("NEO".into()),
                },
                status: isocaster::spec::RunStatus::Finished,
                objective: Some(1.1),
                feasible: Some(true),
                tightest_constraint: Some("drive_speed".into()),
                tightest_value: Some(-0.1),
                bound: Some(1.05),
                tie_break: Some(0.6),
            }],
            tie_break: Some(isocaster::spec::TieBreakSummary {
                objective: "motor_torque".into(),
                tolerance: 1e-9,
                optimum: 1.0,
                before: 0.9,
                value: 0.6,
                evaluations: 100,
                decided: true,
            }),
        }),
    }
}

/// Every key of every form of the schema, as the code serialises it.
fn schema_keys() -> BTreeSet<String> {
    let rating: MotorSpec = MotorRating {
        rated_torque: 1.0,
        peak_torque: Some(2.0),
        max_speed_rpm: 3000.0,
        rotor_inertia: Some(1e-4),
    }
    .into();
    let inline = MotorSpec::inline(
        "Kraken X60".into(),
        datasheet(),
        CurrentLimits::new(Some(80.0), Some(40.0)),
    );
    let catalogue: MotorSpec = serde_json::from_value(serde_json::json!({
        "catalogue": "catalogues/frc-motors.json",
        "name": "NEO",
        "current_limit": 40,
        "continuous_current": 30
    }))
    .expect("a catalogue pick");
    let mut out = BTreeSet::new();
    for (d, s) in [(rating.clone(), inline), (catalogue, rating)] {
        let v = serde_json::to_value(maximal(d, s)).unwrap();
        keys(&v, "", &mut out);
    }
    // Placement's other form.
    let mut polar = maximal(
        MotorRating {
            rated_torque: 1.0,
            peak_torque: None,
            max_speed_rpm: 1.0,
            rotor_inertia: None,
        }
        .into(),
        MotorRating {
            rated_torque: 1.0,
            peak_torque: None,
            max_speed_rpm: 1.0,
            rotor_inertia: None,
        }
        .into(),
    );
    polar.wheels.placement = Placement::Polar;
    // The outline's other form.
    polar.geometry = Some(isocaster::footprint::GeometrySpec {
        outline: Some(isocaster::footprint::Outline::Polygon(vec![
            [-0.4, -0.3],
            [0.4, -0.3],
            [0.0, 0.4],
        ])),
        ..Default::default()
    });
    keys(&serde_json::to_value(polar).unwrap(), "", &mut out);
    out
}

#[test]
fn every_schema_key_is_in_the_reference() {
    let doc = backticked(&reference());
    let all = schema_keys();
    // The derivation reached the leaves (a guard against an empty walk).
    for k in [
        "physical.rotors[].chassis",
        "sizing.steer.motor.datasheet.free_speed_rpm",
        "sizing.drive.motor.catalogue",
        "result.starts[].max_violation",
        "result.candidates[].steer_motor",
        "variables.drive_motor",
        "variables.placement",
        "wheels.placement.angles_deg",
        "geometry.outline.polygon",
        "geometry.housing_radius",
        "sizing.yaw_rate_max",
    ] {
        assert!(all.contains(k), "schema walk lacks {k}: {all:?}");
    }
    let missing: Vec<String> = all
        .iter()
        .map(|k| documented_as(k))
        .filter(|k| !doc.contains(k))
        .collect();
    assert!(
        missing.is_empty(),
        "docs/FILES.md does not describe {missing:?}"
    );
}

#[test]
fn every_catalogue_key_is_in_the_reference() {
    let doc = backticked(&reference());
    let m = CatalogueMotor {
        name: "m".into(),
        datasheet: datasheet(),
    };
    let v = serde_json::to_value(&m).unwrap();
    let mut missing = Vec::new();
    for k in v.as_object().unwrap().keys() {
        if !doc.contains(&format!("motors[].{k}")) {
            missing.push(k.clone());
        }
    }
    assert!(
        missing.is_empty(),
        "catalogue keys not described: {missing:?}"
    );
    assert!(doc.contains("description"));
}

#[test]
fn the_parameter_table_is_the_library_s() {
    let doc = reference();
    let table = isocaster::template::params_markdown();
    assert!(
        doc.contains(&table),
        "docs/FILES.md's parameter table differs from the library's; it is:\n{table}"
    );
    for p in &isocaster::model::PARAMS {
        assert!(
            doc.contains(&format!("`variables.{}`", p.name)),
            "{}",
            p.name
        );
    }
}

/// Keys whose defaults follow the design variables; `init` leaves them out.
const FOLLOW_THE_DESIGN: [&str; 8] = [
    "sizing.steer.swivel_distance",
    "objective.characteristic_length",
    "physical.fork.com_offset",
    "physical.fork.yaw_inertia",
    "physical.wheel.spin_inertia",
    "physical.wheel.yaw_inertia",
    "physical.fork",
    "physical.wheel",
];

#[test]
fn the_reference_examples_are_the_init_templates_and_valid_problems() {
    let doc = reference();
    let blocks: Vec<&str> = doc
        .split("```json\n")
        .skip(1)
        .map(|b| b.split("```").next().unwrap())
        .collect();
    let mut models = Vec::new();
    for kind in [ModelKind::Thesis, ModelKind::Physical] {
        let text = isocaster::template::problem_text(kind, "my-base");
        assert!(
            blocks.contains(&text.as_str()),
            "{} example differs from init",
            kind.as_str()
        );
        let file = common::root().join("problems/x.json");
        let pf = isocaster::spec::parse(&text, &file).unwrap();
        let d = pf.validate_problem(&file).unwrap();
        assert_eq!(d.model.physical().is_some(), kind == ModelKind::Physical);
        // The template sets every key the schema has for its model.
        let mut have = BTreeSet::new();
        keys(
            &serde_json::from_str::<Value>(&text).unwrap(),
            "",
            &mut have,
        );
        let description = serde_json::from_str::<Value>(&text).unwrap()["description"]
            .as_str()
            .unwrap()
            .to_string();
        for k in FOLLOW_THE_DESIGN {
            assert!(!have.contains(k), "init ({}) freezes {k}", kind.as_str());
            // Each left-out leaf key is named in the description with what it follows.
            let applies = kind == ModelKind::Physical || !k.starts_with("physical");
            if applies && k.matches('.').count() == 2 {
                assert!(
                    description.contains(&format!("{k} = ")),
                    "init ({}) does not say what {k} follows",
                    kind.as_str()
                );
            }
        }
        models.push((kind, have));
    }
    let all = schema_keys();
    let (_, thesis) = &models[0];
    let (_, physical) = &models[1];
    for k in &all {
        // Not in a problem: results, the other motor forms, the other placement.
        let elsewhere = k.starts_with("result")
            || k.contains("motor.catalogue")
            || k.contains("motor.datasheet")
            || k.contains("motor.name")
            || k.contains("current")
            || k.starts_with("wheels.placement.angles_deg")
            || k.starts_with("geometry.outline.polygon")
            || (k.starts_with("variables.") && k != "variables.placement")
            // Limits with no neutral value: writing one changes the problem
            // (they are in FILES.md, checked above).
            || k == "constraints.acceleration_min"
            || k == "constraints.angular_acceleration_min"
            || k == "constraints.kappa_max"
            // Load cases replace sizing.payload (SPEC 11.4): not beside it.
            || k.starts_with("load_cases")
            // Defaults that follow the design (b, r, h, m1, m2, t): writing a
            // number freezes them while b, r or h are optimised (issue 21).
            || FOLLOW_THE_DESIGN.contains(&k.as_str());
        if elsewhere {
            continue;
        }
        let thesis_only = k == "design.m3";
        let physical_only = k.starts_with("physical")
            || k == "constraints.motors_cannot_tip"
            || k.ends_with("rotor_inertia")
            || k == "sizing.drive.coupling";
        if !physical_only {
            assert!(thesis.contains(k), "init (thesis) lacks {k}");
        }
        if !thesis_only {
            assert!(physical.contains(k), "init (physical) lacks {k}");
        }
    }
}

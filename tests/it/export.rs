//! `isocaster export` (SPEC 12): the files read back with an XML parser
//! (names, counts, masses, inertias, ties and actuators against the
//! numbers of the input file, typed in here), hostile names escaped and
//! made safe, bad input exit 2, and `optimize` writing the MJCF beside a
//! physical-model result. The engines' own checks (MuJoCo, Pinocchio) are
//! tests/engines/check_exports.py, which CI runs after these.

use std::collections::BTreeMap;
use std::path::Path;

use crate::common::*;
use quick_xml::Reader;
use quick_xml::events::Event;
use serde_json::{Value, json};

/// One element of a parsed XML file: its tag, attributes and path of
/// ancestor tags' `name` attributes.
#[derive(Clone, Debug)]
struct El {
    tag: String,
    attrs: BTreeMap<String, String>,
    /// The `name` of the enclosing `body` or `link` elements, outermost first.
    bodies: Vec<String>,
    text: String,
}

impl El {
    fn get(&self, k: &str) -> &str {
        self.attrs
            .get(k)
            .unwrap_or_else(|| panic!("{} has no {k}: {:?}", self.tag, self.attrs))
    }
    fn nums(&self, k: &str) -> Vec<f64> {
        self.get(k)
            .split_whitespace()
            .map(|x| x.parse().unwrap())
            .collect()
    }
    fn name(&self) -> &str {
        self.get("name")
    }
}

/// Every element of `xml` in document order, plus the comments.
fn parse(xml: &str) -> (Vec<El>, Vec<String>) {
    let mut r = Reader::from_str(xml);
    let mut out: Vec<El> = vec![];
    let mut stack: Vec<(String, Option<String>, usize)> = vec![];
    let mut comments = vec![];
    loop {
        let ev = r.read_event().expect("well-formed XML");
        let (e, empty) = match &ev {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(_) => {
                stack.pop();
                continue;
            }
            Event::Text(t) => {
                if let Some((_, _, i)) = stack.last() {
                    out[*i].text.push_str(&t.decode().unwrap());
                }
                continue;
            }
            Event::Comment(c) => {
                comments.push(String::from_utf8(c.to_vec()).unwrap());
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let tag = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
        let mut attrs = BTreeMap::new();
        for a in e.attributes() {
            let a = a.unwrap();
            attrs.insert(
                String::from_utf8(a.key.as_ref().to_vec()).unwrap(),
                a.unescape_value().unwrap().into_owned(),
            );
        }
        let bodies = stack
            .iter()
            .filter(|(t, _, _)| t == "body")
            .filter_map(|(_, n, _)| n.clone())
            .collect();
        let name = attrs.get("name").cloned();
        out.push(El {
            tag: tag.clone(),
            attrs,
            bodies,
            text: String::new(),
        });
        if !empty {
            stack.push((tag, name, out.len() - 1));
        }
    }
    (out, comments)
}

fn all<'a>(els: &'a [El], tag: &str) -> Vec<&'a El> {
    els.iter().filter(|e| e.tag == tag).collect()
}

fn named<'a>(els: &'a [El], tag: &str, name: &str) -> &'a El {
    els.iter()
        .find(|e| e.tag == tag && e.attrs.get("name").map(String::as_str) == Some(name))
        .unwrap_or_else(|| panic!("no {tag} {name:?}"))
}

/// The `inertial` element directly inside body `body`.
fn inertial_of<'a>(els: &'a [El], body: &str) -> &'a El {
    els.iter()
        .find(|e| e.tag == "inertial" && e.bodies.last().map(String::as_str) == Some(body))
        .unwrap_or_else(|| panic!("body {body} has no inertial"))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1e-300)
}

fn export(args: &[&str]) -> std::process::Output {
    let mut v = vec!["export"];
    v.extend_from_slice(args);
    run(&v)
}

fn write_json(dir: &Path, name: &str, v: &Value) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, serde_json::to_string_pretty(v).unwrap()).unwrap();
    p
}

fn tidybot() -> Value {
    serde_json::from_str(
        &std::fs::read_to_string(root().join("problems/tidybot-class.json")).unwrap(),
    )
    .unwrap()
}

/// The TidyBot-class base as MJCF: every body, joint, tie and actuator of
/// SPEC 12 with the file's numbers (typed in here from
/// problems/tidybot-class.json).
#[test]
fn mjcf_of_tidybot_has_the_spec_structure() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("x");
    let o = export(&[
        root().join("problems/tidybot-class.json").to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(
        text.contains("python -m mujoco.viewer --mjcf=") && text.contains("scene.xml"),
        "{text}"
    );
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !n.starts_with('.'))
        .collect();
    names.sort();
    assert_eq!(names, ["scene.xml", "tidybot_class.xml"]);
    let (els, _) = parse(&std::fs::read_to_string(out.join("tidybot_class.xml")).unwrap());
    assert_eq!(all(&els, "mujoco")[0].get("model"), "tidybot-class");
    // Bodies: chassis, per caster fork, wheel, drive and steering rotors
    // (both motors have a rotor inertia; both on the chassis: the drive is
    // coupled, SPEC 11.6).
    let bodies: Vec<&str> = all(&els, "body").iter().map(|b| b.name()).collect();
    assert_eq!(bodies.len(), 1 + 4 * 4, "{bodies:?}");
    for i in 1..=4 {
        for b in ["fork", "wheel", "drive_rotor", "steer_rotor"] {
            assert!(bodies.contains(&format!("caster{i}_{b}").as_str()), "{b}");
        }
        for r in ["drive_rotor", "steer_rotor"] {
            let body = named(&els, "body", &format!("caster{i}_{r}"));
            assert_eq!(body.bodies, ["chassis"], "{r} is a child of the chassis");
            let j = named(&els, "joint", &format!("caster{i}_{r}"));
            assert_eq!(j.nums("axis"), [0.0, 0.0, 1.0]);
            let inn = inertial_of(&els, &format!("caster{i}_{r}"));
            let d = inn.nums("diaginertia");
            assert!(
                close(d[0], 5.8e-5) && close(d[2], 5.8e-5) && d[1] <= 1e-14,
                "{d:?}"
            );
            assert!(inn.nums("mass")[0] <= 1e-14);
        }
        let fork = named(&els, "body", &format!("caster{i}_fork"));
        assert_eq!(fork.bodies, ["chassis"]);
        let wheel = named(&els, "body", &format!("caster{i}_wheel"));
        assert_eq!(wheel.bodies, ["chassis", &format!("caster{i}_fork")]);
        assert_eq!(wheel.nums("pos"), [-0.014, 0.0, 0.0]);
        // The steering axis at p_i = h (-cos beta, sin beta), axle height r.
        let beta = [41.8228_f64, 138.1772, 221.8228, 318.1772][i - 1].to_radians();
        let p = fork.nums("pos");
        assert!(close(p[0], -0.25516 * beta.cos()) && close(p[1], 0.25516 * beta.sin()));
        assert!(close(p[2], 0.0508));
        let steer = named(&els, "joint", &format!("caster{i}_steer"));
        assert_eq!(steer.bodies.last().unwrap(), &format!("caster{i}_fork"));
        assert_eq!(steer.nums("axis"), [0.0, 0.0, -1.0]);
        // Fork: m2 at the steering axis (e = b by default), I_f = I2.
        let fi = inertial_of(&els, &format!("caster{i}_fork"));
        assert_eq!(fi.nums("mass"), [0.8]);
        assert!(fi.nums("pos").iter().all(|x| x.abs() < 1e-15));
        let i2 = 0.8 * (4.0 * 0.014 * 0.014 + 0.0508 * 0.0508) / 12.0;
        assert!(close(fi.nums("diaginertia")[2], i2));
        // Wheel: m1 at the axle, I_s = m1 r^2 / 2 about the axle (y),
        // I_w = I1 about the vertical, the third moment within the triangle.
        let wi = inertial_of(&els, &format!("caster{i}_wheel"));
        assert_eq!(wi.nums("mass"), [0.3]);
        let d = wi.nums("diaginertia");
        let (is, iw) = (
            0.3 * 0.0508 * 0.0508 / 2.0,
            0.3 * (3.0 * 0.0508 * 0.0508 + 0.03 * 0.03) / 12.0,
        );
        assert!(close(d[1], is) && close(d[2], iw), "{d:?}");
        assert!(d[0] >= (is - iw).abs() + 1e-14 && d[0] <= is + iw);
        let g = named(&els, "geom", &format!("caster{i}_wheel"));
        assert_eq!(g.get("type"), "cylinder");
        assert_eq!(g.nums("size"), [0.0508, 0.015]);
        assert_eq!(g.nums("friction")[0], 0.8);
        let site = named(&els, "site", &format!("caster{i}_contact"));
        assert_eq!(site.nums("pos"), [0.0, 0.0, -0.0508]);
        assert_eq!(site.bodies.last().unwrap(), &format!("caster{i}_wheel"));
    }
    // Chassis: M at (c_x, c_y, z_c), principal (I_c/2, I_c/2, I_c); M holds
    // the 10 kg payload, a body at the chassis's centre of mass (SPEC 11.4).
    assert_eq!(all(&els, "freejoint").len(), 1);
    assert_eq!(all(&els, "freejoint")[0].name(), "chassis");
    let ci = inertial_of(&els, "chassis");
    assert_eq!(ci.nums("mass"), [44.0]);
    assert_eq!(ci.nums("pos"), [0.0, 0.0, 0.2]);
    assert_eq!(ci.nums("diaginertia"), [0.76725, 0.76725, 1.5345]);
    // Ties: per caster and rotor a fixed tendon rotor - c_phi steer - c_rho
    // wheel, held by a tendon equality; the drive rotor (8.14 rho - 3.571 phi),
    // the steering rotor (12.8 phi).
    let fixed = all(&els, "fixed");
    assert_eq!(
        fixed.len(),
        4 * 3,
        "two ties and the drive's shaft per caster"
    );
    let eqs = all(&els, "tendon")
        .into_iter()
        .filter(|e| e.attrs.contains_key("tendon1"))
        .collect::<Vec<_>>();
    assert_eq!(eqs.len(), 8);
    let coefs = |tendon: &str| -> Vec<(String, f64)> {
        let mut inside = false;
        let mut v = vec![];
        for e in &els {
            if e.tag == "fixed" {
                inside = e.name() == tendon;
            } else if inside && e.tag == "joint" && e.attrs.contains_key("coef") {
                v.push((e.get("joint").to_string(), e.nums("coef")[0]));
            }
        }
        v
    };
    assert_eq!(
        coefs("caster2_drive_rotor"),
        [
            ("caster2_drive_rotor".to_string(), 1.0),
            ("caster2_steer".to_string(), 3.571),
            ("caster2_wheel".to_string(), -8.14),
        ]
    );
    assert_eq!(
        coefs("caster3_steer_rotor"),
        [
            ("caster3_steer_rotor".to_string(), 1.0),
            ("caster3_steer".to_string(), -12.8),
        ]
    );
    assert_eq!(
        coefs("caster1_drive"),
        [
            ("caster1_wheel".to_string(), 8.14),
            ("caster1_steer".to_string(), -3.571),
        ]
    );
    for e in &eqs {
        assert_eq!(e.get("tendon1"), e.name());
        assert_eq!(e.nums("polycoef"), [0.0; 5]);
    }
    // Actuators: control = motor torque within +- the peak torque; the
    // drive through its shaft tendon (efficiency 1), the steering on its
    // hinge with gear eta_s G_steer.
    let motors = all(&els, "motor");
    assert_eq!(motors.len(), 8);
    let d1 = named(&els, "motor", "caster1_drive");
    assert_eq!(d1.get("tendon"), "caster1_drive");
    assert_eq!(d1.nums("gear"), [1.0]);
    assert_eq!(d1.nums("ctrlrange"), [-0.19, 0.19]);
    let s4 = named(&els, "motor", "caster4_steer");
    assert_eq!(s4.get("joint"), "caster4_steer");
    assert_eq!(s4.nums("gear"), [12.8]);
    assert_eq!(s4.nums("ctrlrange"), [-0.78, 0.78]);
    // The scene: the floor with mu, including the base file.
    let (sc, comments) = parse(&std::fs::read_to_string(out.join("scene.xml")).unwrap());
    assert_eq!(all(&sc, "include")[0].get("file"), "tidybot_class.xml");
    let floor = named(&sc, "geom", "floor");
    assert_eq!(floor.get("type"), "plane");
    assert_eq!(floor.nums("friction")[0], 0.8);
    assert!(comments.iter().any(|c| c.contains("mujoco.viewer")));
}

/// The fork-mounted drive of an uncoupled base: its rotor is a child of
/// the fork with a horizontal hinge and no vertical moment, and the drive
/// actuator acts on the wheel hinge with gear eta_d G_drive.
#[test]
fn fork_mounted_drive_and_uncoupled_actuator() {
    let tmp = tempfile::tempdir().unwrap();
    let mut v = tidybot();
    v["sizing"]["drive"]["coupling"] = json!(0.0);
    v["sizing"]["drive"]["efficiency"] = json!(0.9);
    let f = write_json(tmp.path(), "fork.json", &v);
    let out = tmp.path().join("o");
    let o = export(&[f.to_str().unwrap(), "-o", out.to_str().unwrap(), "-q"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stdout(&o), "", "--quiet prints nothing");
    let (els, _) = parse(&std::fs::read_to_string(out.join("tidybot_class.xml")).unwrap());
    let r = named(&els, "body", "caster2_drive_rotor");
    assert_eq!(r.bodies, ["chassis", "caster2_fork"]);
    assert_eq!(
        named(&els, "joint", "caster2_drive_rotor").nums("axis"),
        [0.0, 1.0, 0.0]
    );
    let d = inertial_of(&els, "caster2_drive_rotor").nums("diaginertia");
    assert!(close(d[0], 5.8e-5) && close(d[1], 5.8e-5) && d[2] <= 1e-14);
    let m = named(&els, "motor", "caster2_drive");
    assert_eq!(m.get("joint"), "caster2_wheel");
    assert!(close(m.nums("gear")[0], 0.9 * 8.14));
    assert!(
        all(&els, "fixed")
            .iter()
            .all(|t| !t.name().ends_with("_drive"))
    );
}

/// Hostile names: the base's and the rotors' names are escaped in the XML
/// (read back exactly), made safe for names and files, and a clash gets a
/// numeric suffix; a rotor named like a motor rotor does not take its name.
#[test]
fn hostile_names_are_escaped_and_made_safe() {
    let tmp = tempfile::tempdir().unwrap();
    let mut v: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("problems/xr4000.json")).unwrap(),
    )
    .unwrap();
    let hostile = "Base <&\"'> ]]> x";
    v["name"] = json!(hostile);
    let r = v["physical"]["rotors"].as_array_mut().unwrap();
    r[0]["name"] = json!("Hub <&\"'>");
    r[1]["name"] = json!("hub______");
    r[2]["name"] = json!("Steer Rotor");
    r[3]["name"] = json!("");
    let f = write_json(tmp.path(), "h.json", &v);
    let out = tmp.path().join("o");
    let o = export(&[f.to_str().unwrap(), "-o", out.to_str().unwrap(), "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let s: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let hub = format!("hub{}", "_".repeat(6));
    let rotors = [
        hub.clone(),
        format!("{hub}_2"),
        "steer_rotor_2".into(),
        "rotor".into(),
    ];
    assert_eq!(s["rotors"], json!(rotors));
    let file = out.join(format!("base{}x.xml", "_".repeat(11)));
    assert_eq!(s["files"][0], json!(file.display().to_string()));
    let xml = std::fs::read_to_string(&file).unwrap();
    assert!(!xml.contains(hostile), "the raw name is escaped");
    let (els, _) = parse(&xml);
    assert_eq!(all(&els, "mujoco")[0].get("model"), hostile);
    for n in &rotors {
        named(&els, "body", &format!("caster3_{n}"));
        named(&els, "fixed", &format!("caster3_{n}"));
    }
    // Every name in the file is safe: [a-z0-9_].
    for e in &els {
        if e.tag != "mujoco" && e.attrs.contains_key("name") {
            assert!(
                e.name()
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_'),
                "{}",
                e.name()
            );
        }
    }
}

/// Bad input exits 2 with one line naming the file and the key: a
/// thesis-model file (pointing to `init --model physical`), a rotor that
/// turns at neither 0 nor 1 times the chassis yaw rate (naming the rotor),
/// `--case` on a file without load cases, a missing file.
#[test]
fn bad_input_exits_2() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("o");
    let o = export(&[
        root().join("problems/thesis-design.json").to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("model") && e.contains("init --model physical"),
        "{e}"
    );
    assert!(!out.exists(), "nothing written before the check");
    let mut v: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("problems/xr4000.json")).unwrap(),
    )
    .unwrap();
    v["physical"]["rotors"][1]["chassis"] = json!(0.5);
    let f = write_json(tmp.path(), "half.json", &v);
    let o = export(&[f.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("physical.rotors[1].chassis") && e.contains("\"intermediate gear\""),
        "{e}"
    );
    assert_eq!(e.trim().lines().count(), 1, "{e}");
    let o = export(&[
        root().join("problems/xr4000.json").to_str().unwrap(),
        "--case",
        "arm out",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no load cases"), "{}", stderr(&o));
    let o = export(&[tmp.path().join("none.json").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let o = run(&[
        "evaluate",
        root().join("problems/xr4000.json").to_str().unwrap(),
        "--json",
        "--steering-deg=10,20,30",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("3 angles for 4 wheels"),
        "{}",
        stderr(&o)
    );
}

/// URDF (SPEC 12): links chassis and per caster fork, wheel, massless
/// contact; continuous steer and wheel joints, a fixed contact joint; the
/// same inertials; a SimpleTransmission per motor with the gear ratio; its
/// limits in a comment and in the summary.
#[test]
fn urdf_structure_and_limits() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("u");
    let o = export(&[
        root().join("problems/tidybot-class.json").to_str().unwrap(),
        "--format",
        "urdf",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("no rotor inertia and no coupled joints"));
    let (els, comments) = parse(&std::fs::read_to_string(out.join("tidybot_class.urdf")).unwrap());
    assert!(
        comments
            .iter()
            .any(|c| c.contains("no rotor inertia and no coupled joints"))
    );
    let links: Vec<&str> = all(&els, "link").iter().map(|l| l.name()).collect();
    assert_eq!(links.len(), 1 + 3 * 4);
    let joints: Vec<&El> = all(&els, "joint")
        .into_iter()
        .filter(|j| j.attrs.contains_key("type"))
        .collect();
    assert_eq!(joints.len(), 3 * 4);
    for i in 1..=4 {
        let kinds: Vec<&str> = joints
            .iter()
            .filter(|j| j.name().starts_with(&format!("caster{i}_")))
            .map(|j| j.get("type"))
            .collect();
        assert_eq!(kinds, ["continuous", "continuous", "fixed"]);
    }
    let masses: Vec<f64> = all(&els, "mass")
        .iter()
        .map(|m| m.nums("value")[0])
        .collect();
    assert_eq!(masses.len(), 1 + 2 * 4, "the contact links are massless");
    assert!(close(masses.iter().sum::<f64>(), 44.0 + 4.0 * (0.8 + 0.3)));
    let izz: Vec<f64> = all(&els, "inertia")
        .iter()
        .map(|m| m.nums("izz")[0])
        .collect();
    assert_eq!(izz[0], 1.5345);
    let reductions: Vec<f64> = all(&els, "mechanical_reduction")
        .iter()
        .map(|m| m.text.trim().parse().unwrap())
        .collect();
    assert_eq!(reductions, [8.14, 12.8, 8.14, 12.8, 8.14, 12.8, 8.14, 12.8]);
    let plugins: Vec<&str> = all(&els, "plugin").iter().map(|p| p.text.trim()).collect();
    assert_eq!(
        plugins
            .iter()
            .filter(|p| **p == "transmission_interface/SimpleTransmission")
            .count(),
        8
    );
}

/// `optimize` writes the MJCF export beside a physical-model result, and
/// report.html says how to open it.
#[test]
fn optimize_writes_the_mjcf_beside_a_physical_result() {
    let tmp = tempfile::tempdir().unwrap();
    let mut v: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("problems/thesis-four-wheel-physical.json")).unwrap(),
    )
    .unwrap();
    v["solver"]["restarts"] = json!(1);
    v["solver"]["iterations"] = json!(10);
    let f = write_json(tmp.path(), "p.json", &v);
    let out = tmp.path().join("r");
    let o = run(&[
        "optimize",
        f.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert!(
        o.status.code() == Some(0) || o.status.code() == Some(1),
        "{}",
        stderr(&o)
    );
    let stem = "thesis_four_wheel_physical";
    let (els, _) = parse(&std::fs::read_to_string(out.join(format!("{stem}.xml"))).unwrap());
    assert_eq!(all(&els, "freejoint").len(), 1);
    let (sc, _) = parse(&std::fs::read_to_string(out.join("scene.xml")).unwrap());
    assert_eq!(all(&sc, "include")[0].get("file"), format!("{stem}.xml"));
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(
        html.contains("python -m mujoco.viewer --mjcf=") && html.contains("scene.xml"),
        "report.html says how to open it"
    );
}

/// `--case` picks a load case's combined body (SPEC 11.4, 12): the chassis
/// carries `M' = M + m_p` at `c' = (M c + m_p c_p) / M'`, height
/// `z' = (M z + m_p z_p) / M'`, yaw moment `I_c + M |c - c'|^2 + I_p +
/// m_p |c_p - c'|^2` (typed in here from the numbers below); without
/// `--case` the first case; an unknown name exits 2 listing the cases.
#[test]
fn case_picks_the_combined_body() {
    let tmp = tempfile::tempdir().unwrap();
    let mut v = tidybot();
    v["sizing"].as_object_mut().unwrap().remove("payload");
    v["load_cases"] = json!([
        { "name": "arm folded", "payload": 15.0, "com_height": 0.55, "yaw_inertia": 0.2 },
        { "name": "arm reaching", "payload": 15.0, "com": [0.35, -0.1], "com_height": 0.7 }
    ]);
    let f = write_json(tmp.path(), "arm.json", &v);
    let (m, i_c, z) = (34.0, 1.5345, 0.2);
    let m2 = m + 15.0;
    let chassis = |args: &[&str]| {
        let out = tmp.path().join("out");
        let mut a = vec![f.to_str().unwrap(), "-o", out.to_str().unwrap(), "-q"];
        a.extend_from_slice(args);
        let o = export(&a);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let xml = std::fs::read_to_string(out.join("tidybot_class.xml")).unwrap();
        let (els, _) = parse(&xml);
        let ci = inertial_of(&els, "chassis");
        (ci.nums("mass"), ci.nums("pos"), ci.nums("diaginertia"))
    };
    // Folded: on the chassis's vertical, higher.
    let z_f = (m * z + 15.0 * 0.55) / m2;
    let i_f = i_c + 0.2;
    for args in [&[][..], &["--case", "arm folded"][..]] {
        let (mass, pos, di) = chassis(args);
        assert!(close(mass[0], m2), "{mass:?}");
        assert!(
            pos[0].abs() < 1e-15 && pos[1].abs() < 1e-15 && close(pos[2], z_f),
            "{pos:?}"
        );
        assert!(close(di[2], i_f) && close(di[0], i_f / 2.0), "{di:?}");
    }
    // Reaching: off the centre.
    let c = [15.0 * 0.35 / m2, 15.0 * -0.1 / m2];
    let z_r = (m * z + 15.0 * 0.7) / m2;
    let d2 = |p: [f64; 2]| (p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2);
    let i_r = i_c + m * d2([0.0, 0.0]) + 15.0 * d2([0.35, -0.1]);
    let (mass, pos, di) = chassis(&["--case", "arm reaching"]);
    assert!(close(mass[0], m2));
    assert!(
        close(pos[0], c[0]) && close(pos[1], c[1]) && close(pos[2], z_r),
        "{pos:?}"
    );
    assert!(close(di[2], i_r), "{di:?} vs {i_r}");
    // An unknown name: one line naming the key and the cases.
    let o = export(&[
        f.to_str().unwrap(),
        "--case",
        "arm up",
        "-o",
        tmp.path().join("x").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("load_cases") && e.contains("\"arm reaching\""),
        "{e}"
    );
    assert_eq!(e.trim().lines().count(), 1, "{e}");
}

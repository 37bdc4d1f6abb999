//! Export of a designed base to simulators (SPEC 12): MJCF for MuJoCo (the
//! base and a scene with a floor) and URDF for ROS, whose dynamics are the
//! physical model's (SPEC 7, 11.6).
//!
//! [`Base::of`] resolves a validated physical-model [`Design`] into the
//! bodies, hinges, rotor ties and actuators a simulator needs (every default
//! resolved, names made safe); [`mjcf`], [`scene`] and [`urdf`] write them
//! with an XML writer (escaping and attribute order are the writer's).
//!
//! Frames: z up, the base centre at the origin on the floor. Wheel `i`'s
//! fork frame sits on its steering axis `p_i` at axle height `r`, its x axis
//! along the rolling direction `(cos(beta + phi), -sin(beta + phi))` of {B};
//! the steering hinge turns about `-z`, so that its angle is SPEC 1's `phi`
//! (the fork's heading is `theta - phi` plus a constant). The wheel hinge
//! turns about the fork's `y` (the axle): a positive angle `rho` rolls the
//! wheel along its heading.

use std::io;
use std::path::Path;

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesText, Event};

use crate::design::Design;
use crate::error::InputError;
use crate::model;

mod urdf;

pub use urdf::urdf;

/// The padding of a zero mass or principal moment (SPEC 12): MuJoCo refuses
/// values below 1e-15.
pub const PAD: f64 = 1e-14;

fn pad(x: f64) -> f64 {
    x.max(PAD)
}

/// Which simulator format to write.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Format {
    /// MuJoCo: `<name>.xml` and `scene.xml`.
    #[default]
    Mjcf,
    /// ROS: `<name>.urdf`.
    Urdf,
}

/// A name from a file made safe for XML and for file names (SPEC 12):
/// lower-cased, every character outside `[a-z0-9_]` replaced by `_`; empty
/// becomes `fallback`.
#[must_use]
pub fn safe_name(s: &str, fallback: &str) -> String {
    let out: String = s
        .chars()
        .flat_map(char::to_lowercase)
        .map(|c| {
            if c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if out.is_empty() {
        fallback.to_string()
    } else {
        out
    }
}

/// `name`, or `name_2`, `name_3`, ... : the first not in `taken`.
fn unique(name: String, taken: &[String]) -> String {
    if !taken.contains(&name) {
        return name;
    }
    (2..)
        .map(|k| format!("{name}_{k}"))
        .find(|n| !taken.contains(n))
        .expect("a free suffix exists")
}

/// A rotating element of every caster as a body (SPEC 12): inertia `J > 0`
/// about its hinge, tied to the caster's joints by the fixed tendon
/// `rotor - c_phi steer - c_rho wheel` held at 0.
#[derive(Clone, Debug, PartialEq)]
pub struct RotorBody {
    /// Its name within a caster (`drive_rotor`, `steer_rotor` or the file's
    /// rotor name made safe); the body is `caster{i}_<name>`.
    pub name: String,
    /// The name as the file gives it, for messages.
    pub label: String,
    /// `J` [kg m^2].
    pub inertia: f64,
    /// `c_phi`.
    pub steer: f64,
    /// `c_rho`.
    pub wheel: f64,
    /// On the chassis (vertical axis, `c_theta = 1`) or on the fork
    /// (horizontal axis, `c_theta = 0`).
    pub on_chassis: bool,
}

/// A motor's actuator (SPEC 12): control = motor torque [N m] within
/// `+- peak`, generalized forces `(tau_rho, tau_phi) = efficiency (wheel, steer) u`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Actuator {
    /// Peak torque [N m] (the control range).
    pub peak: f64,
    /// Gear efficiency `eta`.
    pub efficiency: f64,
    /// Motor angle per wheel angle (`G_drive` for the drive, 0 for the steering).
    pub wheel: f64,
    /// Motor angle per steering angle (`C` for the drive, `G_steer` for the steering).
    pub steer: f64,
}

/// One caster's placement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    /// `beta_i` [rad].
    pub beta: f64,
    /// The steering axis `p_i` in {B} [m].
    pub axis: [f64; 2],
}

/// Everything the export writes, every default resolved (SPEC 12).
#[derive(Clone, Debug, PartialEq)]
pub struct Base {
    /// The design's name as the file gives it.
    pub name: String,
    /// The name made safe: the model's name and the files' stem.
    pub stem: String,
    /// Chassis mass `M` [kg].
    pub mass: f64,
    /// Chassis centre of mass `(c_x, c_y, z_c)` in {B} [m] (`z_c` default `r`).
    pub com: [f64; 3],
    /// Chassis yaw inertia `I_c` about its centre of mass [kg m^2].
    pub yaw_inertia: f64,
    /// Caster offset `b`, wheel radius `r`, wheel width `t` [m].
    pub b: f64,
    pub r: f64,
    pub t: f64,
    /// Wheel mass `m1` and fork mass `m2` [kg].
    pub m1: f64,
    pub m2: f64,
    /// Fork centre-of-mass offset `e` from the axle towards the steering axis [m].
    pub e: f64,
    /// Fork yaw inertia `I_f`, wheel yaw `I_w` and spin `I_s` inertias [kg m^2].
    pub fork_yaw: f64,
    pub wheel_yaw: f64,
    pub wheel_spin: f64,
    /// The casters in the file's wheel order.
    pub casters: Vec<Placement>,
    /// The rotating elements of every caster with `J > 0`: `physical.rotors`,
    /// then the drive and the steering motor's rotors.
    pub rotors: Vec<RotorBody>,
    /// The drive and steering actuators (a motor without a rating has none).
    pub drive: Option<Actuator>,
    pub steer: Option<Actuator>,
    /// Gear ratios `G_drive`, `G_steer` (URDF transmissions; 1 without sizing).
    pub drive_ratio: f64,
    pub steer_ratio: f64,
    /// Tyre-floor friction `mu` (`sizing.steer.friction_coefficient`, 1 without sizing).
    pub friction: f64,
    /// Gravity [m/s^2] (`sizing.g`, 9.81 without sizing).
    pub gravity: f64,
}

/// What every URDF export says of its limits (SPEC 12), in the file and in
/// the command's summary.
pub const URDF_LIMITS: &str = "URDF has no rotor inertia and no coupled joints: the motor rotors and \
     physical.rotors are left out, and so is the drive's coupling to the steering \
     (drive.coupling); the MJCF export has both.";

impl Base {
    /// The base of physical-model design `d` read from `file` (errors name
    /// it): a thesis-model design, or a rotor whose `c_theta` is not 0 or 1,
    /// is bad input.
    pub fn of(d: &Design, file: &Path) -> Result<Base, InputError> {
        let Some(pm) = d.model.physical() else {
            return Err(InputError::new(
                file,
                "model",
                "the thesis model cannot be exported: its wheel's mass does not travel with \
                 the base, which no rigid-body simulator can express; write the design in the \
                 physical model (`isocaster init --model physical` shows every key)",
            ));
        };
        let p = &d.caster;
        let ph = &pm.data;
        let ci = ph.caster(p);
        let mut rotors: Vec<RotorBody> = vec![];
        let reserved: Vec<String> = [
            "fork",
            "wheel",
            "steer",
            "drive",
            "contact",
            "drive_rotor",
            "steer_rotor",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        for (i, r) in ph.rotors().iter().enumerate() {
            let label = pm.rotor_names[i].clone();
            let on_chassis = if r.chassis == 1.0 {
                true
            } else if r.chassis == 0.0 {
                false
            } else {
                return Err(InputError::new(
                    file,
                    format!("physical.rotors[{i}].chassis"),
                    format!(
                        "rotor {label:?} turns at {} times the chassis's yaw rate: a rotor on the \
                         chassis (vertical axis) has 1, one on the fork (horizontal axis) 0, and \
                         no other can be mounted in a simulator",
                        r.chassis
                    ),
                ));
            };
            if r.inertia <= 0.0 {
                continue;
            }
            let mut taken = reserved.clone();
            taken.extend(rotors.iter().map(|r| r.name.clone()));
            rotors.push(RotorBody {
                name: unique(safe_name(&label, "rotor"), &taken),
                label,
                inertia: r.inertia,
                steer: r.steer,
                wheel: r.wheel,
                on_chassis,
            });
        }
        let motors = d.motor_rotors();
        for (name, rot) in [
            ("drive_rotor", motors.drive()),
            ("steer_rotor", motors.steer()),
        ] {
            if rot.inertia > 0.0 {
                rotors.push(RotorBody {
                    name: name.into(),
                    label: name.replace('_', " "),
                    inertia: rot.inertia,
                    steer: rot.steer,
                    wheel: rot.wheel,
                    on_chassis: rot.chassis == 1.0,
                });
            }
        }
        let (drive, steer, drive_ratio, steer_ratio, friction, gravity) = match &d.sizing {
            None => (None, None, 1.0, 1.0, 1.0, crate::sizing::DEFAULT_G),
            Some(s) => {
                let drive = s.drive.resolved_motor().map(|m| Actuator {
                    peak: m.rating.peak(),
                    efficiency: s.drive.efficiency,
                    wheel: s.drive.gear_ratio(),
                    steer: s.drive.coupling,
                });
                let steer = s.steer.resolved_motor().map(|m| Actuator {
                    peak: m.rating.peak(),
                    efficiency: s.steer.efficiency,
                    wheel: 0.0,
                    steer: s.steer.gear_ratio(),
                });
                (
                    drive,
                    steer,
                    s.drive.gear_ratio(),
                    s.steer.gear_ratio(),
                    s.steer.friction_coefficient,
                    s.g,
                )
            }
        };
        Ok(Base {
            name: d.name.clone(),
            stem: safe_name(&d.name, "base"),
            mass: ph.mass,
            com: [ph.com[0], ph.com[1], ph.com_height.unwrap_or(p.r)],
            yaw_inertia: ph.yaw_inertia,
            b: p.b,
            r: p.r,
            t: p.t,
            m1: p.m1,
            m2: p.m2,
            e: ci.e,
            fork_yaw: ci.fork_yaw,
            wheel_yaw: ci.wheel_yaw,
            wheel_spin: ci.wheel_spin,
            casters: d
                .betas
                .iter()
                .map(|&beta| Placement {
                    beta,
                    axis: model::steering_axis_position(p.h, beta),
                })
                .collect(),
            rotors,
            drive,
            steer,
            drive_ratio,
            steer_ratio,
            friction,
            gravity,
        })
    }

    /// The wheel's principal moments about (across, axle, vertical): `I_s`
    /// about the axle, `I_w` about the vertical, the third within
    /// `[|I_s - I_w| + 1e-14, I_s + I_w]` (MuJoCo's triangle inequality),
    /// `I_w` when it lies there (a wheel symmetric about its axle).
    #[must_use]
    pub fn wheel_moments(&self) -> [f64; 3] {
        let (s, w) = (pad(self.wheel_spin), pad(self.wheel_yaw));
        let third = w.clamp((s - w).abs() + PAD, s + w);
        [third, s, w]
    }

    /// The files this export writes for `format`, in order.
    #[must_use]
    pub fn file_names(&self, format: Format) -> Vec<String> {
        match format {
            Format::Mjcf => vec![format!("{}.xml", self.stem), "scene.xml".into()],
            Format::Urdf => vec![format!("{}.urdf", self.stem)],
        }
    }
}

/// A number as XML attribute text: the shortest decimal that reads back to
/// the same `f64`.
fn num(x: f64) -> String {
    // Debug is Rust's shortest round-trip form, with an exponent for tiny values.
    let s = format!("{x:?}");
    s.strip_suffix(".0").map_or(s.clone(), str::to_string)
}

fn nums(xs: &[f64]) -> String {
    xs.iter().map(|&x| num(x)).collect::<Vec<_>>().join(" ")
}

/// The quaternion `(w, x, y, z)` of a rotation by `a` about z.
fn yaw_quat(a: f64) -> [f64; 4] {
    let (s, c) = (0.5 * a).sin_cos();
    [c, 0.0, 0.0, s]
}

type W = Writer<Vec<u8>>;

fn new_writer() -> io::Result<W> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("utf-8"), None)))?;
    Ok(w)
}

fn comment(w: &mut W, text: &str) -> io::Result<()> {
    // Only this module's own fixed sentences go into comments (no `--`).
    debug_assert!(!text.contains("--"));
    w.write_event(Event::Comment(BytesText::from_escaped(format!(" {text} "))))
}

fn finish(w: W) -> String {
    let mut s = String::from_utf8(w.into_inner()).expect("the writer writes UTF-8");
    s.push('\n');
    s
}

/// The MJCF of the base (SPEC 12): `DIR/<stem>.xml`.
///
/// # Panics
/// Never: the writer writes to memory.
#[must_use]
pub fn mjcf(base: &Base) -> String {
    mjcf_inner(base).expect("writing to memory cannot fail")
}

fn mjcf_inner(b: &Base) -> io::Result<String> {
    let mut w = new_writer()?;
    w.create_element("mujoco")
        .with_attribute(("model", b.name.as_str()))
        .write_inner_content(|w| {
            comment(
                w,
                "Written by isocaster export: the physical model's bodies, hinges, \
                 rotor ties and actuators. Open scene.xml, which adds the floor.",
            )?;
            w.create_element("compiler")
                .with_attribute(("angle", "radian"))
                .with_attribute(("inertiafromgeom", "false"))
                .write_empty()?;
            w.create_element("option")
                .with_attribute(("gravity", nums(&[0.0, 0.0, -b.gravity]).as_str()))
                .write_empty()?;
            w.create_element("worldbody")
                .write_inner_content(|w| chassis_body(w, b))?;
            tendons(w, b)?;
            equalities(w, b)?;
            actuators(w, b)?;
            Ok(())
        })?;
    Ok(finish(w))
}

fn inertial(w: &mut W, pos: [f64; 3], mass: f64, diag: [f64; 3]) -> io::Result<()> {
    w.create_element("inertial")
        .with_attribute(("pos", nums(&pos).as_str()))
        .with_attribute(("mass", num(pad(mass)).as_str()))
        .with_attribute(("diaginertia", nums(&diag.map(pad)).as_str()))
        .write_empty()?;
    Ok(())
}

fn chassis_body(w: &mut W, b: &Base) -> io::Result<()> {
    w.create_element("body")
        .with_attribute(("name", "chassis"))
        .with_attribute(("pos", "0 0 0"))
        .write_inner_content(|w| {
            w.create_element("freejoint")
                .with_attribute(("name", "chassis"))
                .write_empty()?;
            let ic = b.yaw_inertia;
            inertial(w, b.com, b.mass, [0.5 * ic, 0.5 * ic, ic])?;
            // A visual marker at the centre of mass; it neither collides nor weighs.
            w.create_element("geom")
                .with_attribute(("name", "chassis_com"))
                .with_attribute(("type", "sphere"))
                .with_attribute(("size", num(0.5 * b.r).as_str()))
                .with_attribute(("pos", nums(&b.com).as_str()))
                .with_attribute(("contype", "0"))
                .with_attribute(("conaffinity", "0"))
                .with_attribute(("rgba", "0.3 0.4 0.8 0.6"))
                .write_empty()?;
            for (i, c) in b.casters.iter().enumerate() {
                caster_bodies(w, b, i + 1, c)?;
            }
            Ok(())
        })?;
    Ok(())
}

/// A rotor's principal moments about (x, y, z) of its body frame, whose
/// hinge is z on the chassis and y on the fork (SPEC 12): `J` about the
/// hinge, `J` about a horizontal axis across it, 0 (padded) about the third.
fn rotor_moments(r: &RotorBody) -> [f64; 3] {
    let j = r.inertia;
    if r.on_chassis {
        [j, 0.0, j]
    } else {
        [j, j, 0.0]
    }
}

fn rotor_body(w: &mut W, b: &Base, i: usize, r: &RotorBody, pos: [f64; 3]) -> io::Result<()> {
    let name = format!("caster{i}_{}", r.name);
    let axis = if r.on_chassis { "0 0 1" } else { "0 1 0" };
    w.create_element("body")
        .with_attribute(("name", name.as_str()))
        .with_attribute(("pos", nums(&pos).as_str()))
        .write_inner_content(|w| {
            w.create_element("joint")
                .with_attribute(("name", name.as_str()))
                .with_attribute(("type", "hinge"))
                .with_attribute(("axis", axis))
                .write_empty()?;
            inertial(w, [0.0; 3], 0.0, rotor_moments(r))?;
            let _ = b;
            Ok(())
        })?;
    Ok(())
}

fn caster_bodies(w: &mut W, b: &Base, i: usize, c: &Placement) -> io::Result<()> {
    // Chassis-mounted rotors sit on the steering axis above the fork.
    for r in b.rotors.iter().filter(|r| r.on_chassis) {
        rotor_body(w, b, i, r, [c.axis[0], c.axis[1], 2.0 * b.r])?;
    }
    let fork = format!("caster{i}_fork");
    w.create_element("body")
        .with_attribute(("name", fork.as_str()))
        .with_attribute(("pos", nums(&[c.axis[0], c.axis[1], b.r]).as_str()))
        .with_attribute(("quat", nums(&yaw_quat(-c.beta)).as_str()))
        .write_inner_content(|w| {
            w.create_element("joint")
                .with_attribute(("name", format!("caster{i}_steer").as_str()))
                .with_attribute(("type", "hinge"))
                .with_attribute(("axis", "0 0 -1"))
                .with_attribute(("damping", "0.01"))
                .write_empty()?;
            let f = b.fork_yaw;
            inertial(w, [-b.b + b.e, 0.0, 0.0], b.m2, [f, f, f])?;
            w.create_element("geom")
                .with_attribute(("name", format!("caster{i}_fork").as_str()))
                .with_attribute(("type", "capsule"))
                .with_attribute(("fromto", nums(&[0.0, 0.0, b.r, -b.b, 0.0, 0.0]).as_str()))
                .with_attribute(("size", num(0.1 * b.r).as_str()))
                .with_attribute(("contype", "0"))
                .with_attribute(("conaffinity", "0"))
                .with_attribute(("rgba", "0.5 0.5 0.5 1"))
                .write_empty()?;
            for r in b.rotors.iter().filter(|r| !r.on_chassis) {
                rotor_body(w, b, i, r, [0.0, 0.0, 0.5 * b.r])?;
            }
            wheel_body(w, b, i)
        })?;
    Ok(())
}

fn wheel_body(w: &mut W, b: &Base, i: usize) -> io::Result<()> {
    let wheel = format!("caster{i}_wheel");
    let friction = nums(&[b.friction, 0.005, 0.0001]);
    w.create_element("body")
        .with_attribute(("name", wheel.as_str()))
        .with_attribute(("pos", nums(&[-b.b, 0.0, 0.0]).as_str()))
        .write_inner_content(|w| {
            w.create_element("joint")
                .with_attribute(("name", wheel.as_str()))
                .with_attribute(("type", "hinge"))
                .with_attribute(("axis", "0 1 0"))
                .with_attribute(("damping", "0.01"))
                .write_empty()?;
            inertial(w, [0.0; 3], b.m1, b.wheel_moments())?;
            w.create_element("geom")
                .with_attribute(("name", wheel.as_str()))
                .with_attribute(("type", "cylinder"))
                .with_attribute(("size", nums(&[b.r, 0.5 * b.t]).as_str()))
                .with_attribute(("zaxis", "0 1 0"))
                .with_attribute(("friction", friction.as_str()))
                .with_attribute(("rgba", "0.15 0.15 0.15 1"))
                .write_empty()?;
            w.create_element("site")
                .with_attribute(("name", format!("caster{i}_contact").as_str()))
                .with_attribute(("pos", nums(&[0.0, 0.0, -b.r]).as_str()))
                .with_attribute(("size", num(0.1 * b.r).as_str()))
                .write_empty()?;
            Ok(())
        })?;
    Ok(())
}

fn joint_ref(w: &mut W, joint: &str, coef: f64) -> io::Result<()> {
    w.create_element("joint")
        .with_attribute(("joint", joint))
        .with_attribute(("coef", num(coef).as_str()))
        .write_empty()?;
    Ok(())
}

fn tendons(w: &mut W, b: &Base) -> io::Result<()> {
    let coupled = b.drive.filter(|d| d.steer != 0.0);
    if b.rotors.is_empty() && coupled.is_none() {
        return Ok(());
    }
    w.create_element("tendon").write_inner_content(|w| {
        for i in 1..=b.casters.len() {
            for r in &b.rotors {
                // rotor - c_phi steer - c_rho wheel, held at 0.
                let name = format!("caster{i}_{}", r.name);
                w.create_element("fixed")
                    .with_attribute(("name", name.as_str()))
                    .write_inner_content(|w| {
                        joint_ref(w, &name, 1.0)?;
                        if r.steer != 0.0 {
                            joint_ref(w, &format!("caster{i}_steer"), -r.steer)?;
                        }
                        if r.wheel != 0.0 {
                            joint_ref(w, &format!("caster{i}_wheel"), -r.wheel)?;
                        }
                        Ok(())
                    })?;
            }
            if let Some(d) = coupled {
                // The drive motor's shaft angle relative to its mount.
                w.create_element("fixed")
                    .with_attribute(("name", format!("caster{i}_drive").as_str()))
                    .write_inner_content(|w| {
                        joint_ref(w, &format!("caster{i}_wheel"), d.wheel)?;
                        joint_ref(w, &format!("caster{i}_steer"), d.steer)
                    })?;
            }
        }
        Ok(())
    })?;
    Ok(())
}

fn equalities(w: &mut W, b: &Base) -> io::Result<()> {
    if b.rotors.is_empty() {
        return Ok(());
    }
    w.create_element("equality").write_inner_content(|w| {
        for i in 1..=b.casters.len() {
            for r in &b.rotors {
                let name = format!("caster{i}_{}", r.name);
                w.create_element("tendon")
                    .with_attribute(("name", name.as_str()))
                    .with_attribute(("tendon1", name.as_str()))
                    .with_attribute(("polycoef", "0 0 0 0 0"))
                    .write_empty()?;
            }
        }
        Ok(())
    })?;
    Ok(())
}

fn actuators(w: &mut W, b: &Base) -> io::Result<()> {
    if b.drive.is_none() && b.steer.is_none() {
        return Ok(());
    }
    w.create_element("actuator").write_inner_content(|w| {
        for i in 1..=b.casters.len() {
            if let Some(d) = b.drive {
                let range = nums(&[-d.peak, d.peak]);
                let name = format!("caster{i}_drive");
                let el = w
                    .create_element("motor")
                    .with_attribute(("name", name.as_str()));
                let el = if d.steer != 0.0 {
                    el.with_attribute(("tendon", name.as_str()))
                        .with_attribute(("gear", num(d.efficiency).as_str()))
                } else {
                    el.with_attribute(("joint", format!("caster{i}_wheel").as_str()))
                        .with_attribute(("gear", num(d.efficiency * d.wheel).as_str()))
                };
                el.with_attribute(("ctrllimited", "true"))
                    .with_attribute(("ctrlrange", range.as_str()))
                    .write_empty()?;
            }
            if let Some(s) = b.steer {
                let range = nums(&[-s.peak, s.peak]);
                w.create_element("motor")
                    .with_attribute(("name", format!("caster{i}_steer").as_str()))
                    .with_attribute(("joint", format!("caster{i}_steer").as_str()))
                    .with_attribute(("gear", num(s.efficiency * s.steer).as_str()))
                    .with_attribute(("ctrllimited", "true"))
                    .with_attribute(("ctrlrange", range.as_str()))
                    .write_empty()?;
            }
        }
        Ok(())
    })?;
    Ok(())
}

/// `DIR/scene.xml` (SPEC 12): a floor plane with the tyre-floor friction
/// that includes the base file `DIR/<stem>.xml`, resting on its wheels.
#[must_use]
pub fn scene(b: &Base) -> String {
    scene_inner(b).expect("writing to memory cannot fail")
}

fn scene_inner(b: &Base) -> io::Result<String> {
    let mut w = new_writer()?;
    let file = format!("{}.xml", b.stem);
    let friction = nums(&[b.friction, 0.005, 0.0001]);
    w.create_element("mujoco")
        .with_attribute(("model", "scene"))
        .write_inner_content(|w| {
            comment(
                w,
                "The base on a floor whose friction is the tyre-floor coefficient mu. \
                 Open with: python -m mujoco.viewer with this file as its mjcf.",
            )?;
            w.create_element("include")
                .with_attribute(("file", file.as_str()))
                .write_empty()?;
            w.create_element("worldbody").write_inner_content(|w| {
                w.create_element("light")
                    .with_attribute(("pos", "0 0 3"))
                    .with_attribute(("dir", "0 0 -1"))
                    .write_empty()?;
                w.create_element("geom")
                    .with_attribute(("name", "floor"))
                    .with_attribute(("type", "plane"))
                    .with_attribute(("size", "0 0 0.05"))
                    .with_attribute(("friction", friction.as_str()))
                    .with_attribute(("rgba", "0.8 0.8 0.75 1"))
                    .write_empty()?;
                Ok(())
            })?;
            Ok(())
        })?;
    Ok(finish(w))
}

/// Writes the files of `base` in `format` into `dir`, each atomically
/// ([`crate::io::write_atomic`]), and returns their names
/// ([`Base::file_names`]).
///
/// # Errors
/// When a file cannot be written.
pub fn write_files(base: &Base, format: Format, dir: &Path) -> anyhow::Result<Vec<String>> {
    let texts = match format {
        Format::Mjcf => vec![mjcf(base), scene(base)],
        Format::Urdf => vec![urdf(base)],
    };
    let names = base.file_names(format);
    for (name, text) in names.iter().zip(texts) {
        crate::io::write_atomic(&dir.join(name), text.as_bytes())?;
    }
    Ok(names)
}

/// What an export wrote, for the command's summary and `--json`.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Summary {
    /// `mjcf` or `urdf`.
    pub format: &'static str,
    /// The files written, in order.
    pub files: Vec<String>,
    /// Number of casters.
    pub casters: usize,
    /// The rotor bodies of every caster (`caster{i}_<name>`; none in URDF).
    pub rotors: Vec<String>,
    /// The actuators (MJCF) or transmissions (URDF), in order.
    pub actuators: Vec<String>,
    /// Chassis mass `M` [kg].
    pub chassis_mass: f64,
    /// What the format cannot express (URDF), else `null`.
    pub limits: Option<&'static str>,
    /// How to open it (MJCF), else `null`.
    pub open_with: Option<String>,
}

impl Summary {
    /// The summary of `base` written as `format` into `dir`.
    #[must_use]
    pub fn of(b: &Base, format: Format, dir: &Path) -> Summary {
        let mut actuators = vec![];
        for i in 1..=b.casters.len() {
            if b.drive.is_some() {
                actuators.push(format!("caster{i}_drive"));
            }
            if b.steer.is_some() {
                actuators.push(format!("caster{i}_steer"));
            }
        }
        Summary {
            format: match format {
                Format::Mjcf => "mjcf",
                Format::Urdf => "urdf",
            },
            files: b
                .file_names(format)
                .iter()
                .map(|f| dir.join(f).display().to_string())
                .collect(),
            casters: b.casters.len(),
            rotors: match format {
                Format::Mjcf => b.rotors.iter().map(|r| r.name.clone()).collect(),
                Format::Urdf => vec![],
            },
            actuators,
            chassis_mass: b.mass,
            limits: (format == Format::Urdf).then_some(URDF_LIMITS),
            open_with: (format == Format::Mjcf).then(|| {
                format!(
                    "python -m mujoco.viewer --mjcf={}",
                    dir.join("scene.xml").display()
                )
            }),
        }
    }

    /// The summary as text.
    #[must_use]
    pub fn text(&self) -> String {
        let mut s = String::new();
        for f in &self.files {
            s.push_str(&format!("wrote {f}\n"));
        }
        let rotors = if self.rotors.is_empty() {
            "no rotor bodies".to_string()
        } else {
            format!("rotor bodies {} per caster", self.rotors.join(", "))
        };
        s.push_str(&format!(
            "{} casters, {rotors}, {} actuators; chassis {} kg\n",
            self.casters,
            self.actuators.len(),
            crate::format::short(self.chassis_mass),
        ));
        if let Some(o) = &self.open_with {
            s.push_str(&format!("open it: {o}\n"));
        }
        if let Some(l) = self.limits {
            s.push_str(l);
            s.push('\n');
        }
        s
    }
}

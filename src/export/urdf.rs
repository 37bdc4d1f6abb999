//! The URDF export (SPEC 12) and its ros2_control transmissions.

#[allow(clippy::wildcard_imports)]
use super::*;

/// The URDF of the base (SPEC 12): the same bodies and inertials, without
/// rotors or the drive's coupling ([`URDF_LIMITS`]), a massless contact
/// link per wheel, and a ros2_control transmission per motor.
#[must_use]
pub fn urdf(b: &Base) -> String {
    urdf_inner(b).expect("writing to memory cannot fail")
}

pub(super) fn urdf_inertial(w: &mut W, pos: [f64; 3], mass: f64, diag: [f64; 3]) -> io::Result<()> {
    w.create_element("inertial").write_inner_content(|w| {
        w.create_element("origin")
            .with_attribute(("xyz", nums(&pos).as_str()))
            .with_attribute(("rpy", "0 0 0"))
            .write_empty()?;
        w.create_element("mass")
            .with_attribute(("value", num(mass).as_str()))
            .write_empty()?;
        w.create_element("inertia")
            .with_attribute(("ixx", num(diag[0]).as_str()))
            .with_attribute(("ixy", "0"))
            .with_attribute(("ixz", "0"))
            .with_attribute(("iyy", num(diag[1]).as_str()))
            .with_attribute(("iyz", "0"))
            .with_attribute(("izz", num(diag[2]).as_str()))
            .write_empty()?;
        Ok(())
    })?;
    Ok(())
}

pub(super) fn urdf_joint(
    w: &mut W,
    name: &str,
    kind: &str,
    (parent, child): (&str, &str),
    xyz: [f64; 3],
    yaw: f64,
    axis: Option<&str>,
) -> io::Result<()> {
    w.create_element("joint")
        .with_attribute(("name", name))
        .with_attribute(("type", kind))
        .write_inner_content(|w| {
            w.create_element("parent")
                .with_attribute(("link", parent))
                .write_empty()?;
            w.create_element("child")
                .with_attribute(("link", child))
                .write_empty()?;
            w.create_element("origin")
                .with_attribute(("xyz", nums(&xyz).as_str()))
                .with_attribute(("rpy", nums(&[0.0, 0.0, yaw]).as_str()))
                .write_empty()?;
            if let Some(a) = axis {
                w.create_element("axis")
                    .with_attribute(("xyz", a))
                    .write_empty()?;
            }
            Ok(())
        })?;
    Ok(())
}

pub(super) fn urdf_inner(b: &Base) -> io::Result<String> {
    let mut w = new_writer()?;
    w.create_element("robot")
        .with_attribute(("name", b.name.as_str()))
        .write_inner_content(|w| {
            comment(
                w,
                "Written by isocaster export. z up, the base centre at the origin on \
                 the floor, steering and wheel angles 0 at this pose.",
            )?;
            comment(w, URDF_LIMITS)?;
            w.create_element("link")
                .with_attribute(("name", "chassis"))
                .write_inner_content(|w| {
                    let ic = b.yaw_inertia;
                    urdf_inertial(w, b.com, b.mass, [0.5 * ic, 0.5 * ic, ic])
                })?;
            for (k, c) in b.casters.iter().enumerate() {
                let i = k + 1;
                let fork = format!("caster{i}_fork");
                let wheel = format!("caster{i}_wheel");
                let contact = format!("caster{i}_contact");
                w.create_element("link")
                    .with_attribute(("name", fork.as_str()))
                    .write_inner_content(|w| {
                        let f = b.fork_yaw;
                        urdf_inertial(w, [-b.b + b.e, 0.0, 0.0], b.m2, [f, f, f])
                    })?;
                w.create_element("link")
                    .with_attribute(("name", wheel.as_str()))
                    .write_inner_content(|w| urdf_inertial(w, [0.0; 3], b.m1, b.wheel_moments()))?;
                w.create_element("link")
                    .with_attribute(("name", contact.as_str()))
                    .write_empty()?;
                urdf_joint(
                    w,
                    &format!("caster{i}_steer"),
                    "continuous",
                    ("chassis", &fork),
                    [c.axis[0], c.axis[1], b.r],
                    -c.beta,
                    Some("0 0 -1"),
                )?;
                urdf_joint(
                    w,
                    &wheel,
                    "continuous",
                    (&fork, &wheel),
                    [-b.b, 0.0, 0.0],
                    0.0,
                    Some("0 1 0"),
                )?;
                urdf_joint(
                    w,
                    &contact,
                    "fixed",
                    (&wheel, &contact),
                    [0.0, 0.0, -b.r],
                    0.0,
                    None,
                )?;
            }
            if b.drive.is_some() || b.steer.is_some() {
                ros2_control(w, b)?;
            }
            Ok(())
        })?;
    Ok(finish(w))
}

pub(super) fn ros2_control(w: &mut W, b: &Base) -> io::Result<()> {
    let mut motors: Vec<(String, String, f64)> = vec![];
    for i in 1..=b.casters.len() {
        if b.drive.is_some() {
            motors.push((
                format!("caster{i}_drive"),
                format!("caster{i}_wheel"),
                b.drive_ratio,
            ));
        }
        if b.steer.is_some() {
            motors.push((
                format!("caster{i}_steer"),
                format!("caster{i}_steer"),
                b.steer_ratio,
            ));
        }
    }
    w.create_element("ros2_control")
        .with_attribute(("name", b.stem.as_str()))
        .with_attribute(("type", "system"))
        .write_inner_content(|w| {
            w.create_element("hardware").write_inner_content(|w| {
                w.create_element("plugin")
                    .write_text_content(BytesText::new("mock_components/GenericSystem"))?;
                Ok(())
            })?;
            for (_, joint, _) in &motors {
                w.create_element("joint")
                    .with_attribute(("name", joint.as_str()))
                    .write_inner_content(|w| {
                        w.create_element("command_interface")
                            .with_attribute(("name", "effort"))
                            .write_empty()?;
                        for s in ["position", "velocity"] {
                            w.create_element("state_interface")
                                .with_attribute(("name", s))
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
            }
            for (motor, joint, ratio) in &motors {
                w.create_element("transmission")
                    .with_attribute(("name", motor.as_str()))
                    .write_inner_content(|w| {
                        w.create_element("plugin")
                            .write_text_content(BytesText::new(
                                "transmission_interface/SimpleTransmission",
                            ))?;
                        w.create_element("actuator")
                            .with_attribute(("name", format!("{motor}_motor").as_str()))
                            .with_attribute(("role", "actuator1"))
                            .write_empty()?;
                        w.create_element("joint")
                            .with_attribute(("name", joint.as_str()))
                            .with_attribute(("role", "joint1"))
                            .write_inner_content(|w| {
                                w.create_element("mechanical_reduction")
                                    .write_text_content(BytesText::new(&num(*ratio)))?;
                                Ok(())
                            })?;
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

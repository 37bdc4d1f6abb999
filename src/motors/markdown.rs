//! The motor sheet as Markdown (`motors.md`): the motors, every check
//! with its margin, the catalogue motors and the notes.

#[allow(clippy::wildcard_imports)]
use super::*;

/// One row of a Markdown table, `| a | b |`.
fn md_row(o: &mut String, cells: &[&dyn std::fmt::Display]) {
    o.push('|');
    for c in cells {
        let _ = write!(o, " {c} |");
    }
    o.push('\n');
}

/// The "Catalogue motors" section of the Markdown sheet (nothing without a
/// catalogue motor).
pub(super) fn catalogue_markdown(o: &mut String, cat: &[Option<CatalogueRow<'_>>; 2]) {
    let rows: Vec<&CatalogueRow<'_>> = cat.iter().flatten().collect();
    if rows.is_empty() {
        return;
    }
    let _ = writeln!(o, "\n## Catalogue motors\n");
    let _ = writeln!(
        o,
        "| motor | part | voltage [V] | k_t [N m/A] | stall torque [N m] | free speed [rpm] | current limit [A] | continuous current [A] | rotor inertia J [kg m^2] | reflected J G^2 [kg m^2] |"
    );
    let _ = writeln!(o, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    for c in &rows {
        let l = &c.line;
        md_row(
            o,
            &[
                &c.motor,
                &format::markdown_text(c.part),
                &format::sheet(l.voltage),
                &format::sheet(l.torque_constant),
                &format::sheet(l.stall_torque),
                &format::sheet(l.free_speed_rpm),
                &format::sheet(l.current_limit),
                &fmt_opt(l.continuous_current),
                &if l.rotor_inertia_given {
                    format::sheet(c.rotor)
                } else {
                    "0 (not in the datasheet)".to_string()
                },
                &format::sheet(c.reflected),
            ],
        );
    }
    let _ = writeln!(
        o,
        "\nOperating points on the torque-speed line `n = free_speed (1 - T / stall_torque)`, current `I = free_current + T / k_t`; the peak point is at rest, where the peak torque is rated.\n"
    );
    let _ = writeln!(
        o,
        "| operating point | torque [N m] | speed [rpm] | current [A] | line speed at this torque [rpm] | margin to the line | torque at the current limit [N m] | margin to the current limit |"
    );
    let _ = writeln!(o, "|---|---:|---:|---:|---:|---:|---:|---:|");
    for c in &rows {
        let p = &c.points;
        md_row(
            o,
            &[
                &format!("{} continuous", c.motor),
                &format::sheet(p.continuous_torque),
                &format::sheet(p.continuous_speed_rpm),
                &format::sheet(p.continuous_current),
                &format::sheet(p.line_speed_rpm),
                &fmt_pct(p.line_speed_margin_pct),
                &"—",
                &"—",
            ],
        );
        md_row(
            o,
            &[
                &format!("{} peak", c.motor),
                &format::sheet(p.peak_torque),
                &"0",
                &format::sheet(p.peak_current),
                &format::sheet(c.line.speed_at_torque(p.peak_torque)),
                &"—",
                &format::sheet(p.current_limit_torque),
                &fmt_pct(p.current_limit_margin_pct),
            ],
        );
    }
    let _ = writeln!(o);
    for c in &rows {
        if let Some(src) = c.source {
            let _ = writeln!(
                o,
                "- {} ({}): {}",
                format::markdown_text(c.part),
                c.motor,
                format::markdown_text(src)
            );
        }
        if !c.line.rotor_inertia_given {
            let _ = writeln!(
                o,
                "- {} ({}): the datasheet gives no rotor inertia; taken as 0 (add `rotor_inertia` to the catalogue for the physical model and the acceleration torque)",
                format::markdown_text(c.part),
                c.motor
            );
        }
    }
}

/// Which steering rate the sheet sized the steering motor for, and why
/// (SPEC 11.2): the kinematic rate `phi_dot_max = (v_max + yaw_rate_max h)
/// / b + yaw_rate_max` with its numbers, or the given constant beside the
/// rate a holonomic base would need at `v_max`.
pub(super) fn steering_rate_note(p: &CasterParams, spec: &SizingSpec, sizing: &Sizing) -> String {
    let tau = std::f64::consts::TAU;
    let v = spec.drive.v_max;
    let w = spec.yaw_rate_max;
    let g_steer = sizing.steer.gear_ratio;
    let need = kinematic_steering_rate(p, v, w);
    match spec.steer.turn_rate {
        TurnRate::Kinematic => format!(
            "Steering rate: sized for {} rev/s (`\"turn_rate\": \"kinematic\"`), the fastest steering relative to the chassis that a holonomic base needs to take any twist at once whatever way its casters point: phi_dot_max = (v_max + yaw_rate_max h) / b + yaw_rate_max = ({} m/s + {} rad/s x {} m) / {} m + {} rad/s = {} rad/s. Through G_steer = {} the steering motor turns at {} rpm.",
            format::sheet(sizing.turn_rate),
            format::sheet(v),
            format::sheet(w),
            format::sheet(p.h),
            format::sheet(p.b),
            format::sheet(w),
            format::sheet(need),
            format::sheet(g_steer),
            format::sheet(sizing.steer.motor_speed_rpm),
        ),
        TurnRate::Given(n) => format!(
            "Steering rate: sized for the given {} rev/s (`sizing.steer.turn_rate`, the thesis's constant). A holonomic base taking any twist at once at v_max = {} m/s needs up to phi_dot_max / (2 pi) = v_max / (2 pi b) = {} rev/s ({} times as fast), at which the steering motor would turn at {} rpm; `\"turn_rate\": \"kinematic\"` sizes for that rate.",
            format::sheet(n),
            format::sheet(v),
            format::sheet(need / tau),
            format::sheet(need / tau / n),
            format::sheet(60.0 * need / tau * g_steer),
        ),
    }
}

/// The Markdown sheet: design parameters, sizing inputs, a summary table
/// with one row per motor (`| drive | ...` and `| steer | ...`), the
/// derivation of each requirement, and the constraints: every one that
/// involves a motor ([`checks`], with the sheet's limits for those beyond the
/// ratings) with its value, limit and margin, a margin under
/// [`TIGHT_MARGIN_PCT`] flagged in bold, and the tight ones named again
/// under the summary.
#[must_use]
pub fn markdown(sheet: &Sheet<'_>) -> String {
    let (name, p, n_wheels) = (sheet.name, sheet.caster, sheet.wheels);
    let (spec, sizing, constraints) = (sheet.spec, sheet.sizing, sheet.constraints);
    let rs = rows(spec, sizing, constraints);
    let checks = sheet.checks();
    let mut o = String::new();
    // Writing to a String cannot fail.
    let _ = writeln!(o, "# Motor specification: {name}\n");
    let _ = writeln!(
        o,
        "Per wheel of a base of {n_wheels} powered caster module{} (thesis Appendix A).\n",
        if n_wheels == 1 { "" } else { "s" }
    );
    if let Some(c) = sheet.cases {
        let _ = writeln!(
            o,
            "Sized for load case \"{}\", the heaviest of the {} cases (payload {} kg): every motor requirement grows with the mass carried, so this case asks the most of each motor. The constraints are each the worst over the cases (see Constraints).\n",
            crate::format::markdown_text(&c.sized_for),
            c.count,
            format::sheet(sheet.payload)
        );
    }

    let _ = writeln!(o, "## Summary\n");
    let _ = writeln!(o, "{MARGIN_CONVENTION}\n");
    let _ = writeln!(
        o,
        "| motor | load per wheel [kg] | gear ratio | motor torque [N m] | peak torque [N m] | speed [rpm] | power [W] | rated torque [N m] | peak rating [N m] | max speed [rpm] | torque margin | peak margin | speed margin | result |"
    );
    let _ = writeln!(
        o,
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"
    );
    for r in &rs {
        let m = r.m;
        md_row(
            &mut o,
            &[
                &r.motor,
                &format::sheet(r.load_mass),
                &format::sheet(m.gear_ratio),
                &format::sheet(m.motor_torque),
                &format::sheet(m.motor_peak_torque),
                &format::sheet(m.motor_speed_rpm),
                &format::sheet(m.motor_power),
                &fmt_opt(r.rated),
                &fmt_opt(r.peak),
                &fmt_opt(r.max_speed),
                &flagged_pct(r.torque_margin),
                &flagged_pct(r.peak_margin),
                &flagged_pct(r.speed_margin),
                &r.pass,
            ],
        );
    }
    let tight: Vec<String> = checks
        .iter()
        .filter(|c| !c.flag().is_empty())
        .map(|c| format!("{} ({})", c.name, fmt_pct(Some(c.margin_pct()))))
        .collect();
    if !tight.is_empty() {
        let _ = writeln!(
            o,
            "\n**Under {} % margin: {}.** Nothing is left there for what the model leaves out (friction, voltage sag, wear, a heavier payload); the Constraints table has each value and limit.",
            TIGHT_MARGIN_PCT,
            tight.join(", ")
        );
    }

    catalogue_markdown(&mut o, &catalogue_rows(spec, sizing));

    let [d, s] = &rs;
    let line = |o: &mut String, q: &str, a: String, b: String| {
        let _ = writeln!(o, "| {q} | {a} | {b} |");
    };
    let _ = writeln!(o, "\n## Derivation\n");
    let _ = writeln!(o, "| quantity | drive | steer |");
    let _ = writeln!(o, "|---|---:|---:|");
    line(
        &mut o,
        "load per wheel W [N]",
        format::sheet(sizing.weight),
        format::sheet(sizing.weight),
    );
    line(
        &mut o,
        "force: F_roll = C_r W, F_steer = mu W [N]",
        format::sheet(d.m.force),
        format::sheet(s.m.force),
    );
    line(
        &mut o,
        "wheel torque: T_roll = F r, T_steer = F d_swivel [N m]",
        format::sheet(d.m.wheel_torque),
        format::sheet(s.m.wheel_torque),
    );
    line(
        &mut o,
        "acceleration torque (wheel side) [N m]",
        format::sheet(d.m.acceleration_torque),
        format::sheet(s.m.acceleration_torque),
    );
    line(
        &mut o,
        "inertia: I_spin, J_steer [kg m^2]",
        format::sheet(d.m.inertia),
        format::sheet(s.m.inertia),
    );
    line(
        &mut o,
        "gear stages",
        stages_text(d.stages, format::sheet),
        stages_text(s.stages, format::sheet),
    );
    line(
        &mut o,
        "gear ratio G",
        format::sheet(d.m.gear_ratio),
        format::sheet(s.m.gear_ratio),
    );
    line(
        &mut o,
        "efficiency eta",
        format::sheet(d.m.efficiency),
        format::sheet(s.m.efficiency),
    );
    line(
        &mut o,
        "safety factor SF",
        format::sheet(d.m.safety_factor),
        format::sheet(s.m.safety_factor),
    );
    line(
        &mut o,
        "motor torque before SF, T / (G eta) [N m]",
        format::sheet(d.m.motor_torque_before_safety),
        format::sheet(s.m.motor_torque_before_safety),
    );
    line(
        &mut o,
        "continuous motor torque [N m]",
        format::sheet(d.m.motor_torque),
        format::sheet(s.m.motor_torque),
    );
    line(
        &mut o,
        "peak motor torque [N m]",
        format::sheet(d.m.motor_peak_torque),
        format::sheet(s.m.motor_peak_torque),
    );
    if d.m.reflected_inertia > 0.0 || s.m.reflected_inertia > 0.0 {
        // Physical model (SPEC 7): the motors' own rotors.
        line(
            &mut o,
            "rotor inertia J [kg m^2]",
            format::sheet(
                spec.drive
                    .resolved_motor()
                    .map_or(0.0, |m| m.rating.rotor()),
            ),
            format::sheet(
                spec.steer
                    .resolved_motor()
                    .map_or(0.0, |m| m.rating.rotor()),
            ),
        );
        line(
            &mut o,
            "reflected rotor inertia J G^2 (wheel side) [kg m^2]",
            format::sheet(d.m.reflected_inertia),
            format::sheet(s.m.reflected_inertia),
        );
        line(
            &mut o,
            "rotor acceleration torque J G a / r, J G alpha (motor side, in the peak) [N m]",
            format::sheet(d.m.rotor_torque),
            format::sheet(s.m.rotor_torque),
        );
    }
    line(
        &mut o,
        "wheel speed [rpm]",
        format::sheet(d.m.wheel_speed_rpm),
        format::sheet(s.m.wheel_speed_rpm),
    );
    line(
        &mut o,
        "motor speed [rpm]",
        format::sheet(d.m.motor_speed_rpm),
        format::sheet(s.m.motor_speed_rpm),
    );
    line(
        &mut o,
        "continuous power [W]",
        format::sheet(d.m.motor_power),
        format::sheet(s.m.motor_power),
    );
    line(
        &mut o,
        "peak power [W]",
        format::sheet(d.m.motor_peak_power),
        format::sheet(s.m.motor_peak_power),
    );
    if spec.drive.coupling != 0.0 {
        let _ = writeln!(
            o,
            "\nThe drive passes through the steering axis (coupling C = {}): steering back-drives the wheel train, so the drive motor turns at G_drive v_max / r + |C| 2 pi n_turn at worst (driving at full speed while steering at the full turn rate): {} rpm instead of {} rpm.",
            format::sheet(spec.drive.coupling),
            format::sheet(d.m.motor_speed_rpm),
            format::sheet(d.m.wheel_speed_rpm * d.m.gear_ratio),
        );
    }

    let _ = writeln!(o, "\n{}", steering_rate_note(p, spec, sizing));

    let _ = writeln!(o, "\n## Design parameters\n");
    let _ = writeln!(
        o,
        "| b [m] | r [m] | h [m] | t [m] | w [m] | m1 [kg] | m2 [kg] | m3 [kg] | wheels |"
    );
    let _ = writeln!(o, "|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    let values: Vec<String> = (0..crate::model::PARAMS.len())
        .map(|i| format::sheet(p.get(i)))
        .collect();
    let mut cells: Vec<&dyn std::fmt::Display> =
        values.iter().map(|v| v as &dyn std::fmt::Display).collect();
    cells.push(&n_wheels);
    md_row(&mut o, &cells);

    let _ = writeln!(o, "\n## Sizing inputs\n");
    let _ = writeln!(
        o,
        "- g = {} m/s^2; payload {} kg; load sharing `{}`; link masses {}",
        format::sheet(spec.g),
        format::sheet(sheet.payload),
        spec.load_sharing.as_str(),
        if spec.include_link_masses {
            "included"
        } else {
            "excluded"
        }
    );
    let _ = writeln!(
        o,
        "- total mass {} kg, {} kg on this wheel",
        format::sheet(sizing.total_mass),
        format::sheet(sizing.load_mass)
    );
    let _ = writeln!(
        o,
        "- drive: C_r = {}, v_max = {} m/s, acceleration {} m/s^2",
        format::sheet(spec.drive.rolling_coefficient),
        format::sheet(spec.drive.v_max),
        format::sheet(spec.drive.acceleration)
    );
    let swivel = match spec.steer.swivel_distance {
        Some(ds) => format!("{} m", format::sheet(ds)),
        None => format!("{} m (= b)", format::sheet(p.b)),
    };
    let _ = writeln!(
        o,
        "- steer: mu = {}, swivel distance {swivel}, turn rate {} rev/s{}, angular acceleration {} rad/s^2",
        format::sheet(spec.steer.friction_coefficient),
        format::sheet(sizing.turn_rate),
        match spec.steer.turn_rate {
            TurnRate::Kinematic => " (\"kinematic\")",
            TurnRate::Given(_) => "",
        },
        format::sheet(spec.steer.angular_acceleration)
    );

    let _ = writeln!(o, "\n## Constraints\n");
    if checks.is_empty() {
        let _ = writeln!(
            o,
            "No constraint applies (no motor rating, no stability minimum, no acceleration minimum)."
        );
    } else {
        let _ = writeln!(
            o,
            "Every constraint that involves a motor. Margin = -g: for an upper bound 1 - value / limit, for a lower bound (an acceleration the base must reach) 1 - limit / value, for the stability margin (margin - margin_min) / margin_min; under {TIGHT_MARGIN_PCT} % it is flagged, below 0 the constraint fails.\n"
        );
        let with_cases = sheet.cases.is_some();
        if with_cases {
            let _ = writeln!(
                o,
                "With load cases each constraint is its largest g over the cases, and `case` names the case it comes from.\n"
            );
        }
        let _ = writeln!(
            o,
            "| constraint | what is bounded | value | limit | g (met when <= 0) | margin | note |{}",
            if with_cases { " case |" } else { "" }
        );
        let _ = writeln!(
            o,
            "|---|---|---:|---:|---:|---:|---|{}",
            if with_cases { "---|" } else { "" }
        );
        for c in &checks {
            let (value, limit, g, margin, flag) = (
                format::sheet(c.value),
                format::sheet(c.limit),
                format::sheet(c.g),
                fmt_pct(Some(c.margin_pct())),
                c.flag(),
            );
            let mut cells: Vec<&dyn std::fmt::Display> =
                vec![&c.name, &c.what, &value, &limit, &g, &margin, &flag];
            let case = c.case.as_deref().map(crate::format::markdown_text);
            if let Some(case) = &case {
                cells.push(case);
            }
            md_row(&mut o, &cells);
        }
        let _ = writeln!(
            o,
            "\nFeasible: {}.",
            if constraints.is_feasible() {
                "yes"
            } else {
                "no"
            }
        );
    }
    o
}

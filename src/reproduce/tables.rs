//! Table 4.1 (parameter ranges) and Appendix A (motor sizing).

use super::*;

pub(super) fn table4_1(out: &Path) -> Result<Vec<Entry>> {
    let p = CasterParams::thesis();
    let mut files = Files::new(out);
    /// (name, key, thesis range, unit, isocaster default)
    type Row<'a> = (&'a str, &'a str, Option<(f64, f64)>, &'a str, f64);
    let rows_def: [Row; 8] = [
        ("Offset", "b", Some((0.01, 0.1)), "m", p.b),
        ("Radius of wheel", "r", Some((0.01, 0.1)), "m", p.r),
        ("Thickness of wheel", "t", Some((0.025, 0.036)), "m", p.t),
        ("Radius of base", "h", Some((0.2, 0.4)), "m", p.h),
        ("Mass of link 1", "m1", Some((1.0, 2.6)), "kg", p.m1),
        ("Mass of link 2", "m2", Some((3.0, 4.6)), "kg", p.m2),
        ("Mass of link 3", "m3", Some((10.0, 50.0)), "kg", p.m3),
        ("Width of link 3 (not in the thesis)", "w", None, "m", p.w),
    ];
    let mut md = String::from(
        "| Parameter | Key | Minimum | Maximum | Unit | isocaster default (`CasterParams::thesis()`) |\n\
         |---|---|---|---|---|---|\n",
    );
    let mut rows = Vec::new();
    let mut all_in = true;
    for (name, key, range, unit, def) in rows_def {
        let (lo, hi) = range.map_or(("—".to_string(), "—".to_string()), |(a, b)| {
            (ten_digits(a), ten_digits(b))
        });
        let inside = range.is_none_or(|(a, b)| def >= a && def <= b);
        all_in &= inside;
        let _ = writeln!(
            md,
            "| {name} | `{key}` | {lo} | {hi} | {unit} | {} |",
            ten_digits(def)
        );
        rows.push(vec![
            name.to_string(),
            key.to_string(),
            range.map_or(String::new(), |r| ten_digits(r.0)),
            range.map_or(String::new(), |r| ten_digits(r.1)),
            unit.to_string(),
            ten_digits(def),
            inside.to_string(),
        ]);
    }
    md.push_str(
        "\nGrids over b and r in this directory cover 0.01–0.1 m in steps of 0.005 m; h \
         sweeps cover 0.2–0.4 m in steps of 0.005 m.\n",
    );
    files.csv(
        "table4_1.csv",
        &[
            "parameter",
            "key",
            "min",
            "max",
            "unit",
            "isocaster_default",
            "default_in_range",
        ],
        &rows,
    )?;
    Ok(vec![
        claims::TABLE4_1
            .entry(
                files.take(),
                "isocaster's `CasterParams::thesis()` is that design, with t 0.03 m (inside the \
                   range; the thesis never states t) and w 0.1 m (the thesis never gives the width \
                   of link 3)."
                    .into(),
                Verdict::from_bool(all_in),
            )
            .with_why(
                "The thesis's plots use r 0.06 m but Appendix A sizes the motors for r 0.0625 m \
              (a 125 mm wheel); isocaster's thesis design keeps 0.06 m, \
              `problems/thesis-appendix-a.json` 0.0625 m.",
            )
            .with_extra(md),
    ])
}

pub(super) fn appendix_a(out: &Path) -> Result<Vec<Entry>> {
    let file = Path::new("problems/thesis-appendix-a.json");
    let text = include_str!("../../problems/thesis-appendix-a.json");
    let pf = spec::parse(text, file)?;
    let d = pf.validate(file)?;
    let s = d
        .sizing
        .as_ref()
        .context("thesis-appendix-a.json has no sizing block")?;
    let z = sizing::size(&d.caster, d.wheel_count(), s);
    let mut files = Files::new(out);
    // (key, quantity, equation, printed, computed, unit)
    let items: [(&str, &str, &str, f64, f64, &str); 9] = [
        (
            "F_rolling",
            "rolling resistance F_rolling",
            "A.1",
            78.4,
            z.drive.force,
            "N",
        ),
        (
            "T_rolling",
            "rolling torque T_rolling",
            "A.2",
            4.9,
            z.drive.wheel_torque,
            "N m",
        ),
        (
            "drive_motor_torque_before_safety",
            "drive motor torque, before safety factor",
            "A.5",
            0.4083,
            z.drive.motor_torque_before_safety,
            "N m",
        ),
        (
            "drive_motor_torque",
            "drive motor torque, safety factor 2",
            "A.5",
            0.8166,
            z.drive.motor_torque,
            "N m",
        ),
        (
            "drive_motor_rpm",
            "drive motor speed",
            "A.6",
            2200.0,
            z.drive.motor_speed_rpm,
            "rpm",
        ),
        (
            "F_steering",
            "friction force F_steering",
            "A.3",
            784.0,
            z.steer.force,
            "N",
        ),
        (
            "T_steering",
            "steering torque T_steering",
            "A.4",
            14.896,
            z.steer.wheel_torque,
            "N m",
        ),
        (
            "steer_motor_torque",
            "steering motor torque",
            "A.7",
            0.1986,
            z.steer.motor_torque,
            "N m",
        ),
        (
            "steer_motor_rpm",
            "steering motor speed",
            "A.8",
            2250.0,
            z.steer.motor_speed_rpm,
            "rpm",
        ),
    ];
    let mut rows = Vec::new();
    let mut md = String::from(
        "| Quantity | Eq. | Thesis (printed) | isocaster | Unit | Relative difference |\n\
         |---|---|---|---|---|---|\n",
    );
    let mut worst: f64 = 0.0;
    let mut numbers = Vec::new();
    for (key, name, eq, printed, computed, unit) in items {
        let rel = (computed - printed) / printed;
        worst = worst.max(rel.abs());
        let _ = writeln!(
            md,
            "| {name} | {eq} | {} | {} | {unit} | {} |",
            ten_digits(printed),
            significant(computed, 6),
            if rel == 0.0 {
                "0".to_string()
            } else {
                format!("{rel:.1e}")
            }
        );
        rows.push(vec![
            key.to_string(),
            name.to_string(),
            eq.to_string(),
            ten_digits(printed),
            ten_digits(computed),
            unit.to_string(),
            ten_digits(rel),
        ]);
        numbers.push((key.to_string(), computed));
    }
    files.csv(
        "appendix_a.csv",
        &[
            "key",
            "quantity",
            "equation",
            "thesis_printed",
            "isocaster",
            "unit",
            "relative_difference",
        ],
        &rows,
    )?;
    let gears = format!(
        "gear ratios {} (drive, 4 × 3) and {} (steering, 1.5 × 50)",
        ten_digits(z.drive.gear_ratio),
        ten_digits(z.steer.gear_ratio)
    );
    numbers.push(("worst_relative_difference".into(), worst));
    Ok(vec![
        claims::APPENDIX_A
            .entry(
                files.take(),
                format!(
                    "`sizing::size` on `problems/thesis-appendix-a.json` (g 9.8, payload 100 kg, \
             load on one wheel, link masses excluded, r 0.0625 m, swivel distance 0.019 m, \
             {gears}): see the table; the largest relative difference is {w:.1e}.",
                    w = worst
                ),
                Verdict::from_bool(worst < claims::APPENDIX_A_RELATIVE_TOLERANCE),
            )
            .with_why(
                "Agree to the thesis's printing: 2200.2 rpm is printed 2200, and 0.81667 N m is \
              printed 0.8166 (truncated, not rounded). Conventions the thesis leaves implicit \
              (isocaster follows its numbers): it states 25 kg per wheel but computes with the whole 100 kg \
              (`load_sharing: single`); the swivel distance 0.019 m is not the design offset \
              0.02 m; the wheel radius 0.0625 m is not the 0.06 m of the chapter 4 plots; the \
              steering motor gets no safety factor while the drive motor gets 2.",
            )
            .with_numbers(numbers)
            .with_extra(md),
    ])
}

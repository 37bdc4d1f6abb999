//! What validation needs beside the problem file itself: the sizing with
//! its catalogue picks resolved, the shape checks of evaluation and design
//! files, and the motor choices.

#[allow(clippy::wildcard_imports)]
use super::*;

/// The sizing block with every catalogue pick read and made inline
/// ([`resolve_pick`]), for the validated design: `file` is the problem
/// file (catalogue paths are relative to its directory). Assumes
/// [`SizingSpec::validate`] passed.
pub fn resolve_sizing(spec: &SizingSpec, file: &Path) -> Result<SizingSpec, InputError> {
    let mut out = spec.clone();
    if let Some(m) = &spec.drive.motor {
        out.drive.motor = Some(resolve_pick(m, file, "sizing.drive.motor")?);
    }
    if let Some(m) = &spec.steer.motor {
        out.steer.motor = Some(resolve_pick(m, file, "sizing.steer.motor")?);
    }
    Ok(out)
}

/// Checks `result.evaluation` against the evaluation of the file's own
/// design: no key the evaluation does not have (keys it has may be missing,
/// from results of an earlier version), each with a value of the same kind
/// (object, array, string, boolean; a number or `null`, which is how JSON
/// writes a non-finite number), every element of an array shaped like the
/// first one computed. Values are not compared: a result file whose design
/// was edited by hand still reads.
pub(super) fn check_evaluation(
    file: &Path,
    got: &serde_json::Value,
    design: &Design,
) -> Result<(), InputError> {
    let want = serde_json::to_value(crate::evaluate::evaluate_design(design)).unwrap_or_default();
    shape_matches(got, &want, "result.evaluation")
        .map_err(|(key, msg)| InputError::new(file, key, msg))
}

pub(super) fn kind(v: &serde_json::Value) -> &'static str {
    use serde_json::Value;
    match v {
        Value::Null | Value::Number(_) => "a number",
        Value::Bool(_) => "a boolean",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

pub(super) fn shape_matches(
    got: &serde_json::Value,
    want: &serde_json::Value,
    key: &str,
) -> Result<(), (String, String)> {
    use serde_json::Value;
    match (got, want) {
        (Value::Object(g), Value::Object(w)) => {
            for k in g.keys() {
                if !w.contains_key(k) {
                    return Err((format!("{key}.{k}"), "unknown key".into()));
                }
            }
            // A key the current version adds (say `acceleration`) may be
            // missing from a result written by an earlier one: it is
            // recomputed on every read, so only what is there is checked.
            for (k, wv) in w {
                if let Some(gv) = g.get(k) {
                    shape_matches(gv, wv, &format!("{key}.{k}"))?;
                }
            }
            Ok(())
        }
        (Value::Array(g), Value::Array(w)) => {
            if let Some(w0) = w.first() {
                for (i, gv) in g.iter().enumerate() {
                    shape_matches(gv, w0, &format!("{key}[{i}]"))?;
                }
            }
            Ok(())
        }
        // `tightest_constraint` is a string or null.
        (Value::Null, Value::String(_)) | (Value::String(_), Value::Null) => Ok(()),
        (g, w) if kind(g) == kind(w) => Ok(()),
        (g, w) => Err((
            key.to_string(),
            format!("expected {}, got {}", kind(w), kind(g)),
        )),
    }
}

/// The catalogue a motor block picks from, and the names a list means.
pub(crate) fn names_of(
    pf: &DesignFile,
    file: &Path,
    which: &str,
    names: &MotorNames,
) -> Result<(Catalogue, crate::catalogue::CurrentLimits, Vec<String>), InputError> {
    let key = format!("variables.{which}_motor");
    let block = pf.sizing.as_ref().and_then(|s| match which {
        "drive" => s.drive.motor.as_ref(),
        _ => s.steer.motor.as_ref(),
    });
    let Some(MotorChoice::Catalogue {
        catalogue, limits, ..
    }) = block.map(crate::catalogue::MotorSpec::choice)
    else {
        return Err(InputError::new(
            file,
            key,
            format!(
                "needs sizing.{which}.motor to pick from a catalogue ({{\"catalogue\": ..., \"name\": ..., \"current_limit\": ...}}): the names are looked up there"
            ),
        ));
    };
    let path = file.parent().unwrap_or(Path::new("")).join(catalogue);
    let cat = Catalogue::load(&path)?;
    let list: Vec<String> = match names {
        MotorNames::All => cat.names().map(str::to_string).collect(),
        MotorNames::List(v) => v.clone(),
    };
    if list.is_empty() {
        return Err(InputError::new(file, key, "lists no motor"));
    }
    if list.len() > MAX_COMBINATIONS {
        // Refused before the names are checked (each against the others).
        return Err(InputError::new(
            file,
            key,
            format!(
                "{} motors: at most {MAX_COMBINATIONS} motor combinations in all (drive motors x steering motors)",
                list.len()
            ),
        ));
    }
    let mut seen = std::collections::HashSet::with_capacity(list.len());
    for (i, n) in list.iter().enumerate() {
        if !seen.insert(n.as_str()) {
            return Err(InputError::new(
                file,
                format!("{key}[{i}]"),
                format!("`{}` is listed twice", crate::format::printable(n)),
            ));
        }
        // Resolving checks the name and the block's current limits for this motor.
        if let Err((k, m)) = cat.motor_spec(n, *limits) {
            let k = if k == "name" {
                format!("{key}[{i}]")
            } else {
                format!("sizing.{which}.motor.{k} (with {key}[{i}] = {n:?})")
            };
            return Err(InputError::new(file, k, m));
        }
    }
    Ok((cat, *limits, list))
}

/// Checks `variables.drive_motor` / `steer_motor` (called by file
/// validation, so a bad list is refused before any work).
pub fn validate_choices(
    pf: &DesignFile,
    file: &Path,
    vars: &VariablesSpec,
) -> Result<(), InputError> {
    // The limit is on the combinations (SPEC 10): the product of the two
    // lists' lengths ("all": every motor of the catalogue), a fixed motor
    // counting 1.
    let mut counts = [1usize; 2];
    for (i, (which, names)) in [("drive", &vars.drive_motor), ("steer", &vars.steer_motor)]
        .into_iter()
        .enumerate()
    {
        if let Some(names) = names {
            counts[i] = names_of(pf, file, which, names)?.2.len();
        }
    }
    let count = counts[0].saturating_mul(counts[1]);
    if count > MAX_COMBINATIONS {
        return Err(InputError::new(
            file,
            "variables.steer_motor",
            format!(
                "{} steering motors with {} drive motors (variables.drive_motor) make {count} motor combinations: at most {MAX_COMBINATIONS}",
                counts[1], counts[0]
            ),
        ));
    }
    Ok(())
}

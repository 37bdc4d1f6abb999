//! The validation of a [`DesignFile`] into a [`Design`]: every key's
//! range, the keys each model rejects, the sizing's catalogue picks, and a
//! result file's evaluation block against the file's own design.

#[allow(clippy::wildcard_imports)]
use super::*;
use crate::evaluate::SecondObjective;

mod shape;

use shape::check_evaluation;
pub(crate) use shape::names_of;
pub use shape::{resolve_sizing, validate_choices};

fn check_positive(file: &Path, key: &str, v: f64) -> Result<(), InputError> {
    if !v.is_finite() {
        Err(InputError::new(
            file,
            key,
            format!("must be a finite number (got {})", compact(v)),
        ))
    } else if v <= 0.0 {
        Err(InputError::new(
            file,
            key,
            format!("must be > 0 (got {})", compact(v)),
        ))
    } else {
        Ok(())
    }
}

impl DesignFile {
    /// The design's name: `name`, or the file's stem.
    #[must_use]
    pub fn name_or_stem(&self, file: &Path) -> String {
        self.name.clone().unwrap_or_else(|| {
            file.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "design".to_string())
        })
    }

    /// Validates everything a design needs (not `variables`/`solver`, see
    /// [`DesignFile::validate_problem`]).
    pub fn validate(&self, file: &Path) -> Result<Design, InputError> {
        // The name becomes a directory under results/: keep it one plain path
        // component, whether it is given or taken from the file's stem.
        let name = self.name_or_stem(file);
        if !is_plain_name(&name) {
            let msg = if self.name.is_some() {
                format!(
                    "must be a plain name of at most {MAX_NAME_BYTES} bytes without path \
                     separators (got {name:?})"
                )
            } else {
                format!(
                    "missing, and the file's stem {name:?} is not a plain name (it would \
                     name the output directory): give a `name`"
                )
            };
            return Err(InputError::new(file, "name", msg));
        }
        let n = self.wheels.count;
        if n < 2 {
            return Err(InputError::new(
                file,
                "wheels.count",
                format!("a base needs at least 2 wheels (got {n})"),
            ));
        }
        if n > MAX_WHEELS {
            return Err(InputError::new(
                file,
                "wheels.count",
                format!("at most {MAX_WHEELS} wheels are supported (got {n})"),
            ));
        }
        let betas = match &self.wheels.placement {
            Placement::Polar => polar_angles(n),
            Placement::AnglesDeg(a) => {
                if a.len() != n {
                    return Err(InputError::new(
                        file,
                        "wheels.placement.angles_deg",
                        format!("has {} angles but wheels.count is {n}", a.len()),
                    ));
                }
                for (i, &x) in a.iter().enumerate() {
                    if !x.is_finite() {
                        return Err(InputError::new(
                            file,
                            format!("wheels.placement.angles_deg[{i}]"),
                            format!("must be a finite number (got {})", compact(x)),
                        ));
                    }
                }
                let betas: Vec<f64> = a.iter().map(|d| d.to_radians()).collect();
                for i in 0..n {
                    for j in 0..i {
                        let d = (betas[i] - betas[j]).rem_euclid(std::f64::consts::TAU);
                        if d < 1e-9 || std::f64::consts::TAU - d < 1e-9 {
                            return Err(InputError::new(
                                file,
                                format!("wheels.placement.angles_deg[{i}]"),
                                format!(
                                    "wheel {} coincides with wheel {} ({} deg)",
                                    i + 1,
                                    j + 1,
                                    a[i]
                                ),
                            ));
                        }
                    }
                }
                betas
            }
        };
        if let Some(d) = &self.description {
            if d.chars().count() > MAX_DESCRIPTION {
                return Err(InputError::new(
                    file,
                    "description",
                    format!("at most {MAX_DESCRIPTION} characters"),
                ));
            }
        }
        let physical = self.validate_model(file)?;
        self.validate_search(file)?;
        let o = &self.objective;
        if o.samples == 0 {
            return Err(InputError::new(
                file,
                "objective.samples",
                "must be at least 1 (got 0)",
            ));
        }
        if o.samples > MAX_SAMPLES {
            return Err(InputError::new(
                file,
                "objective.samples",
                format!("at most {MAX_SAMPLES} (got {})", o.samples),
            ));
        }
        for (k, v) in [
            ("objective.weights.max", o.weights.max),
            ("objective.weights.mean", o.weights.mean),
        ] {
            if !v.is_finite() || v < 0.0 {
                return Err(InputError::new(
                    file,
                    k,
                    format!("must be a finite number >= 0 (got {})", compact(v)),
                ));
            }
        }
        if o.weights.max == 0.0 && o.weights.mean == 0.0 {
            return Err(InputError::new(
                file,
                "objective.weights",
                "max and mean cannot both be 0",
            ));
        }
        if let Some(l) = o.characteristic_length {
            check_positive(file, "objective.characteristic_length", l)?;
        }
        // Catalogue motors are read here, relative to the file (SPEC 10).
        let sizing = match &self.sizing {
            Some(s) => {
                s.validate().map_err(|(k, m)| InputError::new(file, k, m))?;
                Some(resolve_sizing(s, file)?)
            }
            None => None,
        };
        if let (Some(_), Some(sz)) = (&physical, &sizing) {
            check_motor_rotors(&sz.motor_rotors()).map_err(|(k, m)| InputError::new(file, k, m))?;
        }
        let margin_min = self
            .constraints
            .as_ref()
            .and_then(|c| c.stability_margin_min);
        if let Some(m) = margin_min {
            if !m.is_finite() || m <= 0.0 || m >= 1.0 {
                return Err(InputError::new(
                    file,
                    "constraints.stability_margin_min",
                    format!("must be in (0, 1) (got {})", compact(m)),
                ));
            }
        }
        self.validate_tie_break(file, sizing.as_ref())?;
        let physical = self.validate_load_cases(file, physical, sizing.as_ref())?;
        let limits = self.capability_limits(file, &o.metric, sizing.as_ref(), physical.as_ref())?;
        let geometry = match &self.geometry {
            Some(g) => Some(g.validate().map_err(|(k, m)| InputError::new(file, k, m))?),
            None => None,
        };
        let design = Design {
            name,
            caster: self.design,
            betas,
            objective: ObjectiveConfig {
                metric: o.metric,
                steering: o.steering,
                samples: o.samples,
                w_max: o.weights.max,
                w_mean: o.weights.mean,
                characteristic_length: o.characteristic_length,
            },
            sizing,
            margin_min,
            limits,
            model: physical.map_or(Model::Thesis, |pm| Model::Physical(Box::new(pm))),
            geometry,
        };
        if let Some(r) = &self.result {
            check_evaluation(file, &r.evaluation, &design)?;
        }
        Ok(design)
    }

    /// `objective.tie_break` and `objective.tie_tolerance`: a known name
    /// other than the metric (the ones that read motor ratings need both),
    /// and a tolerance in [`super::TIE_TOLERANCE_RANGE`] that comes with a
    /// `tie_break`.
    fn validate_tie_break(
        &self,
        file: &Path,
        sizing: Option<&SizingSpec>,
    ) -> Result<(), InputError> {
        let o = &self.objective;
        if let Some(t) = o.tie_tolerance {
            let [lo, hi] = super::TIE_TOLERANCE_RANGE;
            if o.tie_break.is_none() {
                return Err(InputError::new(
                    file,
                    "objective.tie_tolerance",
                    "needs objective.tie_break (the objective that decides among the ties)",
                ));
            }
            if !(lo..=hi).contains(&t) {
                return Err(InputError::new(
                    file,
                    "objective.tie_tolerance",
                    format!(
                        "must be in [{}, {}] (got {})",
                        compact(lo),
                        compact(hi),
                        compact(t)
                    ),
                ));
            }
        }
        let Some(name) = &o.tie_break else {
            return Ok(());
        };
        let key = "objective.tie_break";
        let c = SecondObjective::from_name(name).ok_or_else(|| {
            InputError::new(
                file,
                key,
                format!(
                    "unknown objective {} (expected one of {})",
                    crate::error::quote(name),
                    SecondObjective::NAMES
                ),
            )
        })?;
        if c == SecondObjective::Metric(o.metric) {
            return Err(InputError::new(
                file,
                key,
                format!(
                    "is objective.metric itself ({name}): name another objective to decide among its ties"
                ),
            ));
        }
        let rated = sizing
            .and_then(crate::capability::Transmission::from_sizing)
            .is_some();
        if c.needs_ratings() && !rated {
            return Err(InputError::new(
                file,
                key,
                format!(
                    "{name} needs both motors rated (sizing.drive.motor and sizing.steer.motor)"
                ),
            ));
        }
        Ok(())
    }

    /// The capability constraints (SPEC 8) and `constraints.kappa_max`,
    /// checked: positive, and the capability ones (and the acceleration
    /// metrics) need both motors rated.
    fn capability_limits(
        &self,
        file: &Path,
        metric: &Metric,
        sizing: Option<&SizingSpec>,
        physical: Option<&PhysicalModel>,
    ) -> Result<crate::capability::assess::SampledLimits, InputError> {
        let c = self.constraints.clone().unwrap_or_default();
        let rated = sizing
            .and_then(crate::capability::Transmission::from_sizing)
            .is_some();
        const NEED: &str =
            "needs both motors with a rating (sizing.drive.motor and sizing.steer.motor)";
        if metric.is_acceleration() && !rated {
            return Err(InputError::new(
                file,
                "objective.metric",
                format!("`{}` {NEED}", metric.as_str()),
            ));
        }
        for (key, v, capability) in [
            ("constraints.acceleration_min", c.acceleration_min, true),
            (
                "constraints.angular_acceleration_min",
                c.angular_acceleration_min,
                true,
            ),
            ("constraints.kappa_max", c.kappa_max, false),
        ] {
            if let Some(v) = v {
                check_positive(file, key, v)?;
                if capability && !rated {
                    return Err(InputError::new(file, key, NEED));
                }
            }
        }
        for (key, on, tipping) in [
            ("constraints.motors_cannot_tip", c.motors_cannot_tip, true),
            (
                "constraints.motors_cannot_slip",
                c.motors_cannot_slip,
                false,
            ),
        ] {
            if !on {
                continue;
            }
            if !rated {
                return Err(InputError::new(file, key, NEED));
            }
            if tipping && physical.is_none_or(|p| p.data.com_height.is_none()) {
                return Err(InputError::new(
                    file,
                    key,
                    "needs the centre-of-mass height: \"model\": \"physical\" with physical.chassis.com_height",
                ));
            }
        }
        Ok(crate::capability::assess::SampledLimits {
            acceleration_min: c.acceleration_min,
            angular_acceleration_min: c.angular_acceleration_min,
            kappa_max: c.kappa_max,
            motors_cannot_tip: c.motors_cannot_tip,
            motors_cannot_slip: c.motors_cannot_slip,
        })
    }

    /// `sizing.payload` and `load_cases` (SPEC 11.4). Without load cases the
    /// payload is required with a `sizing` block and, in the physical model,
    /// becomes a point mass at the chassis's centre of mass and height. Load
    /// cases are for the physical model only, without `sizing.payload`; at
    /// most [`MAX_LOAD_CASES`], unique plain names, each value in range. Returns
    /// the physical model (the first case's data with load cases) holding
    /// its cases.
    fn validate_load_cases(
        &self,
        file: &Path,
        physical: Option<PhysicalModel>,
        sizing: Option<&SizingSpec>,
    ) -> Result<Option<PhysicalModel>, InputError> {
        use crate::physical::Body;
        let err = |k: String, m: String| InputError::new(file, k, m);
        let Some(specs) = &self.load_cases else {
            let payload = match sizing {
                Some(s) => match s.payload {
                    Some(m) => m,
                    None => {
                        return Err(err(
                            "sizing.payload".into(),
                            "missing (required without load_cases) [kg]".into(),
                        ));
                    }
                },
                None => 0.0,
            };
            let physical = physical.map(|mut pm| {
                let d = pm.data;
                pm.data = d.with_payload(&Body {
                    mass: payload,
                    com: d.com,
                    com_height: d.com_height,
                    yaw_inertia: 0.0,
                });
                pm
            });
            return Ok(physical);
        };
        let Some(pm) = physical else {
            return Err(err(
                "load_cases".into(),
                "only for \"model\": \"physical\" (the thesis model has no chassis to carry them)"
                    .into(),
            ));
        };
        if sizing.is_some_and(|s| s.payload.is_some()) {
            return Err(err(
                "sizing.payload".into(),
                "must be absent with load_cases (each case gives its payload)".into(),
            ));
        }
        if specs.is_empty() {
            return Err(err(
                "load_cases".into(),
                "needs at least one case (or remove the key)".into(),
            ));
        }
        if specs.len() > MAX_LOAD_CASES {
            return Err(err(
                "load_cases".into(),
                format!("at most {MAX_LOAD_CASES} cases (got {})", specs.len()),
            ));
        }
        let mut cases: Vec<LoadCase> = Vec::with_capacity(specs.len());
        let base = pm.data;
        for (i, c) in specs.iter().enumerate() {
            let key = |f: &str| format!("load_cases[{i}].{f}");
            let plain = !c.name.trim().is_empty()
                && c.name.chars().count() <= MAX_CASE_NAME
                && !c.name.chars().any(char::is_control);
            if !plain {
                return Err(err(
                    key("name"),
                    format!(
                        "must be a plain name of 1 to {MAX_CASE_NAME} characters without control characters (got {:?})",
                        c.name
                    ),
                ));
            }
            if let Some(j) = cases.iter().position(|d| d.name == c.name) {
                return Err(err(
                    key("name"),
                    format!("{:?} is also the name of load_cases[{j}]", c.name),
                ));
            }
            let range = |f: &str, v: f64, range: ValueRange| {
                range.check(&key(f), v).map_err(|(k, m)| err(k, m))
            };
            range("payload", c.payload, ValueRange::PAYLOAD)?;
            let com = c.com.unwrap_or(base.com);
            check_com(&com).map_err(|(j, m)| err(key(&format!("com[{j}]")), m))?;
            if let Some(z) = c.com_height {
                range("com_height", z, ValueRange::HEIGHT)?;
                if base.com_height.is_none() {
                    return Err(err(
                        key("com_height"),
                        "needs physical.chassis.com_height (the combined height weighs both)"
                            .into(),
                    ));
                }
            }
            let yaw = c.yaw_inertia.unwrap_or(0.0);
            range("yaw_inertia", yaw, ValueRange::INERTIA)?;
            cases.push(LoadCase {
                name: c.name.clone(),
                physical: base.with_payload(&Body {
                    mass: c.payload,
                    com,
                    com_height: c.com_height.or(base.com_height),
                    yaw_inertia: yaw,
                }),
            });
        }
        Ok(Some(PhysicalModel {
            rotor_names: pm.rotor_names,
            data: cases[0].physical,
            cases,
        }))
    }

    /// Checks the design parameters and the `model`/`physical` keys
    /// (SPEC 7): the thesis model needs `m3` and takes no physical-only key;
    /// the physical model needs a `physical` block and takes no `m3`.
    fn validate_model(&self, file: &Path) -> Result<Option<PhysicalModel>, InputError> {
        let key_err = |(k, m): (&str, String)| InputError::new(file, format!("design.{k}"), m);
        match self.model {
            ModelKind::Thesis => {
                if self.physical.is_some() {
                    return Err(InputError::new(
                        file,
                        "physical",
                        "only for \"model\": \"physical\" (this design uses the thesis model)",
                    ));
                }
                if self.design.m3 == 0.0 {
                    return Err(InputError::new(
                        file,
                        "design.m3",
                        "missing (required by the thesis model: the base share carried by each module [kg])",
                    ));
                }
                self.design.check().map_err(key_err)?;
                if let Some(s) = &self.sizing {
                    for (name, m) in [("drive", &s.drive.motor), ("steer", &s.steer.motor)] {
                        // A catalogue motor's datasheet inertia is simply unused here.
                        let given = m.as_ref().is_some_and(|m| {
                            matches!(m.choice(), MotorChoice::Rating(r) if r.rotor_inertia.is_some())
                        });
                        if given {
                            return Err(InputError::new(
                                file,
                                format!("sizing.{name}.motor.rotor_inertia"),
                                "only for \"model\": \"physical\" (the thesis model has no rotor inertia)",
                            ));
                        }
                    }
                    if s.drive.coupling != 0.0 {
                        return Err(InputError::new(
                            file,
                            "sizing.drive.coupling",
                            "only for \"model\": \"physical\"",
                        ));
                    }
                }
                Ok(None)
            }
            ModelKind::Physical => {
                let Some(spec) = &self.physical else {
                    return Err(InputError::new(
                        file,
                        "physical",
                        "missing (required by \"model\": \"physical\": at least physical.chassis.mass and yaw_inertia)",
                    ));
                };
                if self.design.m3 != 0.0 {
                    return Err(InputError::new(
                        file,
                        "design.m3",
                        "not used by the physical model (the base is physical.chassis): remove it",
                    ));
                }
                self.design
                    .check_params(&PHYSICAL_PARAMS)
                    .map_err(key_err)?;
                let data = spec
                    .validate()
                    .map_err(|(k, m)| InputError::new(file, k, m))?;
                Ok(Some(PhysicalModel {
                    rotor_names: spec.rotor_names(),
                    data,
                    cases: Vec::new(),
                }))
            }
        }
    }

    /// Validates `variables` and `solver` on top of [`DesignFile::validate`].
    pub fn validate_problem(&self, file: &Path) -> Result<Design, InputError> {
        let d = self.validate(file)?;
        if self.variables.is_none() {
            return Err(InputError::new(
                file,
                "variables",
                "missing: a problem needs at least one free variable to optimise",
            ));
        }
        Ok(d)
    }

    /// Checks `variables` and `solver` where the file has them (every
    /// command reads them, so a bad problem is refused by all).
    fn validate_search(&self, file: &Path) -> Result<(), InputError> {
        if let Some(vars) = &self.variables {
            self.validate_variables(file, vars)?;
        }
        self.validate_solver(file)
    }

    fn validate_variables(&self, file: &Path, vars: &VariablesSpec) -> Result<(), InputError> {
        validate_choices(self, file, vars)?;
        let mut any = vars.placement;
        for (name, b) in [
            ("drive_ratio", vars.drive_ratio),
            ("steer_ratio", vars.steer_ratio),
        ] {
            let Some([lo, hi]) = b else { continue };
            any = true;
            let key = format!("variables.{name}");
            if self.sizing.is_none() {
                return Err(InputError::new(
                    file,
                    key,
                    "a gear ratio needs a `sizing` block",
                ));
            }
            if !lo.is_finite() || !hi.is_finite() || lo < 1.0 || lo >= hi {
                return Err(InputError::new(
                    file,
                    key,
                    format!(
                        "bounds must be finite with 1 <= lower < upper (got [{}, {}])",
                        compact(lo),
                        compact(hi)
                    ),
                ));
            }
            if hi > MAX_RATIO_SPAN * lo {
                // The solver searches a ratio's range evenly: a range wider
                // than this leaves its low end (where the optimum usually
                // is) to a sliver of the search box.
                return Err(InputError::new(
                    file,
                    key,
                    format!(
                        "bounds [{}, {}] are wider than the solver can search: upper at most {} x lower",
                        compact(lo),
                        compact(hi),
                        compact(MAX_RATIO_SPAN)
                    ),
                ));
            }
            if self.model == ModelKind::Physical && hi > MAX_COEFFICIENT {
                // The rotor behind it is a rotating element of the model
                // (SPEC 7): its rate coefficient has the model's limit.
                return Err(InputError::new(
                    file,
                    key,
                    format!(
                        "upper bound {} is beyond what the physical model evaluates: a gear ratio is a rotor's rate coefficient, at most {} (the whole search box must lie inside)",
                        compact(hi),
                        compact(MAX_COEFFICIENT)
                    ),
                ));
            }
        }
        for (i, name) in PARAM_NAMES.iter().enumerate() {
            if let Some([lo, hi]) = vars.bounds(i) {
                any = true;
                let key = format!("variables.{name}");
                if self.model == ModelKind::Physical && !PHYSICAL_VARIABLES.contains(name) {
                    return Err(InputError::new(
                        file,
                        key,
                        "not a variable of the physical model (the base is physical.chassis)",
                    ));
                }
                if !lo.is_finite() || !hi.is_finite() {
                    return Err(InputError::new(
                        file,
                        key,
                        format!(
                            "bounds must be finite (got [{}, {}])",
                            compact(lo),
                            compact(hi)
                        ),
                    ));
                }
                if lo <= 0.0 {
                    return Err(InputError::new(
                        file,
                        key,
                        format!(
                            "lower bound must be > 0, a length or mass cannot be {}",
                            compact(lo)
                        ),
                    ));
                }
                if lo >= hi {
                    return Err(InputError::new(
                        file,
                        key,
                        format!(
                            "bounds are inverted or empty: [{}, {}] (need lower < upper)",
                            compact(lo),
                            compact(hi)
                        ),
                    ));
                }
            }
        }
        if !any {
            return Err(InputError::new(
                file,
                "variables",
                "no free variable: name at least one parameter or \"placement\": true (a motor choice is optimised over continuous variables, so it needs one too)",
            ));
        }
        // Every design of the search box must lie in the model's domain.
        let lo: [f64; 8] =
            std::array::from_fn(|i| vars.bounds(i).map_or(self.design.get(i), |b| b[0]));
        let hi: [f64; 8] =
            std::array::from_fn(|i| vars.bounds(i).map_or(self.design.get(i), |b| b[1]));
        let names: &[&'static str] = if self.model == ModelKind::Physical {
            &PHYSICAL_PARAMS
        } else {
            &PARAM_NAMES
        };
        if let Err((k, m)) = crate::model::check_domain_of(names, &lo, &hi) {
            let key = if vars
                .bounds(CasterParams::index_of(k).unwrap_or(0))
                .is_some()
            {
                format!("variables.{k}")
            } else {
                format!("design.{k}")
            };
            return Err(InputError::new(
                file,
                key,
                format!("the bounds reach a design outside the model's domain ({m})"),
            ));
        }
        Ok(())
    }

    fn validate_solver(&self, file: &Path) -> Result<(), InputError> {
        if let Some(s) = &self.solver {
            let limits = [
                (
                    "solver.restarts",
                    s.restarts.map(|v| v as u64),
                    1,
                    MAX_RESTARTS as u64,
                ),
                ("solver.iterations", s.iterations, 1, MAX_ITERATIONS),
                ("solver.patience", s.patience, 0, MAX_ITERATIONS),
                (
                    "solver.population",
                    s.population.map(|v| v as u64),
                    2,
                    MAX_POPULATION as u64,
                ),
            ];
            for (key, v, min, max) in limits {
                if let Some(v) = v {
                    if v < min {
                        return Err(InputError::new(
                            file,
                            key,
                            format!("must be at least {min} (got {v})"),
                        ));
                    }
                    if v > max {
                        return Err(InputError::new(
                            file,
                            key,
                            format!("must be at most {max} (got {v})"),
                        ));
                    }
                }
            }
            if let Some(t) = s.tolerance {
                check_positive(file, "solver.tolerance", t)?;
            }
            if let Some(t) = s.temperature {
                check_positive(file, "solver.temperature", t)?;
            }
        }
        Ok(())
    }
}

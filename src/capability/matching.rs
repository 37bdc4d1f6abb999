//! Inertia matching on one translation axis (SPEC 9's sanity fact).
//!
//! A rotor of inertia `J` behind a gear `G` drives a mass `m` through a
//! wheel of radius `r` with motor torque `T`: the wheel pushes with
//! `G T / r` and the rotor adds the reflected mass `J G^2 / r^2`, so
//!
//! ```text
//! a(G) = (G T / r) / (m + J G^2 / r^2).
//! ```
//!
//! `da/dG = 0` where `J G^2 / r^2 = m` (reflected rotor inertia equals the
//! load): `G* = r sqrt(m / J)`, and then `a* = T / (2 sqrt(m J))`.

/// Acceleration `a(G) = (G T / r) / (m + J G^2 / r^2)` [m/s^2] of a mass `m`
/// [kg] driven by torque `T` [N m] through gear `G` and a wheel of radius `r`
/// [m], the rotor of inertia `J` [kg m^2] included (SPEC 9).
#[must_use]
pub fn one_axis_acceleration(
    mass: f64,
    rotor_inertia: f64,
    radius: f64,
    torque: f64,
    ratio: f64,
) -> f64 {
    (ratio * torque / radius) / (mass + rotor_inertia * ratio * ratio / (radius * radius))
}

/// The inertia-matched gear ratio `G* = r sqrt(m / J)` (SPEC 9), the
/// maximiser of [`one_axis_acceleration`].
#[must_use]
pub fn matched_ratio(mass: f64, rotor_inertia: f64, radius: f64) -> f64 {
    radius * (mass / rotor_inertia).sqrt()
}

/// The acceleration at the matched ratio, `a* = T / (2 sqrt(m J))` [m/s^2] (SPEC 9).
#[must_use]
pub fn matched_acceleration(mass: f64, rotor_inertia: f64, torque: f64) -> f64 {
    torque / (2.0 * (mass * rotor_inertia).sqrt())
}

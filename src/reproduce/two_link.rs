//! The two-link manipulator the thesis uses to introduce the CNPP:
//! Figs. 3.9 (Jacobian) and 4.21 (kinetic energy matrix).

use super::*;

/// Two-link manipulator Jacobian (3.22), `theta1 = 0`.
pub(super) fn two_link_jv(l1: f64, l2: f64, t2: f64) -> Matrix2<f64> {
    let (s, c) = t2.sin_cos();
    Matrix2::new(-l2 * s, -l2 * s, l1 + l2 * c, l2 * c)
}

pub(super) fn two_link_kappa(l1: f64, l2: f64, t2: f64) -> f64 {
    let j = two_link_jv(l1, l2, t2);
    Sym2::from_matrix(&(j * j.transpose())).kappa().sqrt()
}

/// Two-link arm of Figs. 3.9 and 4.21: link lengths, point masses at the
/// distal ends of the links, and inertias about z at the masses.
#[derive(Clone, Copy, Debug)]
pub(super) struct TwoLink {
    pub(super) l1: f64,
    pub(super) l2: f64,
    pub(super) m1: f64,
    pub(super) m2: f64,
    pub(super) i1: f64,
    pub(super) i2: f64,
}

impl TwoLink {
    pub(super) fn kappa_lambda_v(&self, t2: f64) -> f64 {
        let TwoLink {
            l1,
            l2,
            m1,
            m2,
            i1,
            i2,
        } = *self;
        let c = t2.cos();
        // (4.28)
        let a11 = m1 * l1 * l1 + i1 + m2 * l1 * l1 + 2.0 * m2 * l1 * l2 * c + m2 * l2 * l2 + i2;
        let a12 = m2 * l1 * l2 * c + m2 * l2 * l2 + i2;
        let a22 = m2 * l2 * l2 + i2;
        let a = Matrix2::new(a11, a12, a12, a22);
        let ai = a.try_inverse().unwrap_or(Matrix2::from_element(f64::NAN));
        let j = two_link_jv(l1, l2, t2);
        // kappa(Lambda_v) = kappa(Lambda_v^-1) = kappa(J A^-1 J^T) (4.30).
        Sym2::from_matrix(&(j * ai * j.transpose())).kappa()
    }
}

/// theta2 samples of the two-link CNPPs: half-degree offsets, so that the
/// singular 0° and 180° fall between samples (kappa there is infinite).
pub(super) fn two_link_angles() -> Vec<f64> {
    (0..360).map(|k| (k as f64 + 0.5).to_radians()).collect()
}

/// The two-link CNPP of `series` over θ2 (Fig. `fig` of the thesis, of
/// `what`), in full (`fig<fig>a.svg`) and with κ clipped at 10
/// (`fig<fig>b.svg`), and its CSV `fig<fig>.csv` with columns `arm`,
/// `theta2_deg` and `kappa_column`, the curves named `names`.
fn full_and_clipped(
    files: &mut Files<'_>,
    fig: &str,
    what: &str,
    series: &[Series],
    names: &[String],
    kappa_column: &str,
) -> Result<()> {
    let stem = format!("fig{}", fig.replace('.', "_"));
    let angle = "joint angle θ2 [°]";
    cnpp_figure(
        files,
        &format!("{stem}a.svg"),
        &format!("Fig. {fig}(a): CNPP of {what}, angle: θ2"),
        series,
        None,
        angle,
    )?;
    cnpp_figure(
        files,
        &format!("{stem}b.svg"),
        &format!("Fig. {fig}(b): the same, κ clipped at 10, angle: θ2"),
        series,
        Some(10.0),
        angle,
    )?;
    let curves: Vec<Vec<(f64, f64)>> = series.iter().map(|s| s.1.clone()).collect();
    files.csv(
        &format!("{stem}.csv"),
        &["arm", "theta2_deg", kappa_column],
        &polar_rows(names, &curves),
    )
}

pub(super) fn fig3_9(out: &Path) -> Result<Vec<Entry>> {
    let mut files = Files::new(out);
    let t2s = two_link_angles();
    let arms = [(1.0, 1.0), (2f64.sqrt(), 1.0)];
    let series: Vec<Series> = arms
        .iter()
        .zip(["l1 = l2 = 1 m", "l1 = √2 m, l2 = 1 m"])
        .map(|(&(l1, l2), label)| {
            (
                label.to_string(),
                t2s.iter()
                    .map(|&t| (t, two_link_kappa(l1, l2, t)))
                    .collect(),
            )
        })
        .collect();
    let names: Vec<String> = arms
        .iter()
        .map(|&(l1, l2)| format!("l1={} l2={}", ten_digits(l1), ten_digits(l2)))
        .collect();
    full_and_clipped(
        &mut files,
        "3.9",
        "the two-link Jacobian (3.22)",
        &series,
        &names,
        "kappa_jv",
    )?;
    let k_eq90 = two_link_kappa(1.0, 1.0, FRAC_PI_2);
    let k_iso = two_link_kappa(2f64.sqrt(), 1.0, 135f64.to_radians());
    let k_near = two_link_kappa(1.0, 1.0, 0.5f64.to_radians());
    let k_sing = two_link_kappa(1.0, 1.0, 0.0);
    Ok(vec![claims::FIG3_9.entry(
        files.take(),
        format!(
            "θ1 = 0, θ2 sampled at 0.5°, 1.5°, … (0° and 180° themselves are singular: κ = {ks}). \
             l1 = l2 = 1 m (equal links): κ = {kn} at θ2 = 0.5°, smallest {k90} at \
             θ2 = ±90° — never isotropic. l1 = √2, l2 = 1 m (the classical isotropic arm): \
             κ = {ki} at θ2 = 135°, touching the unit circle.",
            ks = if k_sing.is_finite() {
                significant(k_sing, 3)
            } else {
                "∞".into()
            },
            kn = significant(k_near, 4),
            k90 = significant(k_eq90, 4),
            ki = significant(k_iso, 6),
        ),
        Verdict::from_bool(k_sing.is_infinite() && k_near > claims::SINGULAR_KAPPA_MIN),
    )
    .with_why("The thesis gives no link lengths; with l1 = l2 the arm is never isotropic, so the \
              second arm (l1 = √2 l2) is drawn to show the unit circle being reached.")
    .with_numbers(vec![
            ("kappa_l1_eq_l2_90deg".into(), k_eq90),
            ("kappa_isotropic_arm_135deg".into(), k_iso),
        ])])
}

pub(super) fn fig4_21(out: &Path) -> Result<Vec<Entry>> {
    let mut files = Files::new(out);
    let t2s = two_link_angles();
    let arms = [
        (
            "l1 = l2 = 1 m, m1 = m2 = 1 kg",
            TwoLink {
                l1: 1.0,
                l2: 1.0,
                m1: 1.0,
                m2: 1.0,
                i1: 1.0 / 12.0,
                i2: 1.0 / 12.0,
            },
        ),
        (
            "l1 = l2 = 1 m, m1 = 1, m2 = 13 kg",
            TwoLink {
                l1: 1.0,
                l2: 1.0,
                m1: 1.0,
                m2: 13.0,
                i1: 1.0 / 12.0,
                i2: 13.0 / 12.0,
            },
        ),
    ];
    let series: Vec<Series> = arms
        .iter()
        .map(|(l, a)| {
            (
                l.to_string(),
                t2s.iter().map(|&t| (t, a.kappa_lambda_v(t))).collect(),
            )
        })
        .collect();
    let names: Vec<String> = arms.iter().map(|(l, _)| l.to_string()).collect();
    full_and_clipped(
        &mut files,
        "4.21",
        "the two-link Λ_v (4.30)",
        &series,
        &names,
        "kappa_lambda_v",
    )?;
    let a0 = &arms[0].1;
    let k_sing = a0.kappa_lambda_v(0.0);
    let k_near = a0.kappa_lambda_v(0.5f64.to_radians());
    let s0 = &series[0].1;
    let s1 = &series[1].1;
    Ok(vec![claims::FIG4_21.entry(
        files.take(),
        format!(
            "Point masses at the link tips (Craig's model, as 4.28 reads) with I_zz = m l²/12 \
             about them; θ1 = 0, θ2 at half-degree offsets. l1 = l2 = 1 m, m1 = m2 = 1 kg: \
             κ(Λ_v) = {ks} at θ2 = 0, {kn} at 0.5°, smallest {m0} at ±90° (it is \
             diag(m2 + I2/l2², m2 + m1 + I1/l1²) there). m2 = 13 kg instead, which makes those \
             equal: κ = {m1} at ±90° (sampled: {s1} at {a1}), infinite at 0° and 180°.",
            ks = if k_sing.is_finite() { significant(k_sing, 3) } else { "∞".into() },
            kn = significant(k_near, 4),
            m0 = significant(series_min(s0), 4),
            m1 = significant(arms[1].1.kappa_lambda_v(FRAC_PI_2), 12),
            s1 = significant(series_min(s1), 6),
            a1 = degrees(series_arg(s1, false)),
        ),
        Verdict::from_bool(k_near > claims::SINGULAR_KAPPA_MIN),
    )
    .with_why("The singularity is that of J_v (Λ_v = J_v^-T A J_v^-1 blows up), not of the joint \
              inertia A, which stays positive definite. The thesis gives no masses, lengths or \
              inertias; whether the unit circle is reached depends on them: not for equal \
              links and masses, exactly at ±90° for m2 = 13 m1.")
    .with_numbers(vec![
            ("kappa_min_arm1".into(), series_min(s0)),
            ("kappa_arm2_90deg".into(), arms[1].1.kappa_lambda_v(FRAC_PI_2)),
        ])])
}

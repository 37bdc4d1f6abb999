//! The thesis's claims, as data: for every figure and table the id, the
//! title and the claim quoted from the thesis, and the thresholds by which
//! isocaster's numbers count as agreeing with it. The analyses compute; the
//! words they are judged against are here.

use super::{Entry, Verdict};

/// One figure or table of the thesis and what its text claims.
#[derive(Clone, Copy, Debug)]
pub(super) struct Claim {
    /// The thesis's label: `"Fig. 3.3"`, `"Figs. 3.11–3.12"`, `"Table 4.1"`.
    pub(super) id: &'static str,
    /// What the figure shows.
    pub(super) title: &'static str,
    /// The claim, quoted (with the thesis's spelling) or closely paraphrased.
    pub(super) quote: &'static str,
}

impl Claim {
    /// The entry of this claim: the files written, what isocaster computes
    /// and the verdict; no caveat, key numbers or extra Markdown yet (see
    /// [`Entry::with_why`], [`Entry::with_numbers`], [`Entry::with_extra`]).
    pub(super) fn entry(&self, files: Vec<String>, computed: String, verdict: Verdict) -> Entry {
        Entry {
            id: self.id.to_string(),
            title: self.title.to_string(),
            files,
            claim: self.quote.to_string(),
            computed,
            verdict,
            why: String::new(),
            numbers: Vec::new(),
            extra: String::new(),
        }
    }
}

pub(super) const FIG3_3: Claim = Claim {
    id: "Fig. 3.3",
    title: "Condition number of the single wheel Jacobian over b and r at four steering angles",
    quote: "\"the condition number of the single wheel Jacobian varies with design parameters \
                wheel radius and offset but varies slightly with steering angle. The pattern of \
                the plot of condition number between 0° and 90° is exactly the same as that of \
                between 90° and 180°. [...] sensitive only [in] two regions [...] small wheel \
                radius (less than 0.02m) and entire offset, and [...] small offset (less than \
                0.02m) and entire wheel radius. The good region [...] is b ≥ 0.02 (m) and r ≥ \
                0.02 (m).\" (the thesis names \"the Jacobian matrix in (3.15)\")",
};

pub(super) const FIG3_4: Claim = Claim {
    id: "Fig. 3.4",
    title: "Effect of the base radius h (0.2–0.4 m) on the kinematic condition number",
    quote: "\"the condition number of the wheel Jacobian does not vary much when the radius \
                of the mobile robot varies.\"",
};

pub(super) const FIG3_6: Claim = Claim {
    id: "Fig. 3.6",
    title: "Kinematic condition number of three, four and five wheel configurations",
    quote: "\"the condition numbers of three different wheel configurations are almost the \
                same.\"",
};

pub(super) const FIG3_7: Claim = Claim {
    id: "Fig. 3.7",
    title: "Velocity ellipses of a single wheel at several steering angles",
    quote: "\"the velocity ellipsoid of single wheel does not vary with steering angles and \
                it has at all no isotropy configurations.\" (b 0.02, r 0.06, h 0.325 m)",
};

pub(super) const FIG3_9: Claim = Claim {
    id: "Fig. 3.9",
    title: "CNPP of the two-link manipulator Jacobian (3.22), full and clipped at 10",
    quote: "\"the Jacobian matrix (3.22) is singular at 0° and 180° of second link \
                therefore the condition number is very large at these angles. [...] we limited \
                the condition number at singularity region to be of 10 in Figure (b) [...] the \
                outer circle represents the singularity while inner unit circle represents the \
                isotropy\"",
};

pub(super) const FIG3_10: Claim = Claim {
    id: "Fig. 3.10",
    title: "Kinematic CNPP of (a) one wheel, (b) three wheels, (c) four wheels",
    quote: "\"there is no isotropy condition or singular condition over the entire range of \
                steering angle. [...] apart from the single wheel, performance of the mobile \
                robot with three wheels or four wheel configurations are slightly better in the \
                sense that their condition numbers span equally over the entire range of \
                steering angle. In the case of single wheel, the condition numbers in x and y \
                are slightly different\"",
};

pub(super) const FIGS3_11_12: Claim = Claim {
    id: "Figs. 3.11–3.12",
    title: "Simulation of the four-wheel base under ẋ = 0.1 m/s from φ = 0: joint rates and \
            angles, and the initial and final steering",
    quote: "\"apart from the driving velocity of the third wheel, the velocities of the other \
             wheels are positive [...] the steering angle of third wheel remains at zero [...] \
             steering velocity of fourth wheel is being positive, the velocity of second wheel \
             is being negative [...] the steering angles of both wheels remain constant at −π/2 \
             and π/2 respectively\"",
};

pub(super) const FIGS3_13_14: Claim = Claim {
    id: "Figs. 3.13–3.14",
    title: "Simulation of the four-wheel base under ẏ = 0.1 m/s from φ = 0: joint rates and \
            angles, and the initial and final steering",
    quote: "\"apart from the driving velocity of the second wheel, the velocities of the other \
             wheels are positive [...] the steering angle of second wheel remains at zero [...] \
             steering velocity of third wheel is being positive, the velocity of first wheel is \
             being negative [...] remain constant at −π/2 and π/2 respectively\"",
};

pub(super) const FIGS3_15_16: Claim = Claim {
    id: "Figs. 3.15–3.16",
    title: "Simulation of the four-wheel base under θ̇ = 0.3 rad/s from φ = 0: joint rates and \
            angles, and the initial and final steering",
    quote: "\"driving velocities of all the wheels are the same [...] the steering angles of \
             all the wheels remain at π/2 after being applied the angular velocity\"",
};

pub(super) const FIG4_3: Claim = Claim {
    id: "Fig. 4.3",
    title: "Condition number of the single-wheel translational kinetic energy matrix Λ_v over b and r at four steering angles",
    quote: "\"the condition number varies with offset, radius of the wheel and steering \
                angle. [...] In all cases, the condition number is sensitive to an offset value \
                less than 0.05m and all the condition numbers are more than 1 [...] it is not \
                possible to obtain the isotropy in the ranges of design parameters. [...] the \
                need for the larger offset when the larger wheel is employed. [...] the plot of \
                steering angle from 0° to 90° and from [90°] to 180° are the same\"",
};

pub(super) const FIG4_4: Claim = Claim {
    id: "Fig. 4.4",
    title: "Effect of the base radius h on κ(Λ_v) of one wheel",
    quote: "\"the radius of the mobile base make not much effect on the condition number of \
                Λ_vi(q). We therefore chose [...] 0.325m\"",
};

pub(super) const FIG4_6: Claim = Claim {
    id: "Fig. 4.6",
    title: "Condition number of Λ_v,aug of 3 polar wheels over b and r in three directions",
    quote: "\"the condition number [...] of three wheels mobile robot is small for large \
                 wheel radius and small offset in x direction compare to those of two different \
                 directions. It seems that the condition number is very sensitive to the \
                 parameter variation but the variation of condition number is within the narrow \
                 range. In the case of two other directions, this number is sensitive to \
                 parameters within the range of offset value less than 0.04m and radius value \
                 greater than 0.05m.\"",
};

pub(super) const FIG4_8: Claim = Claim {
    id: "Fig. 4.8",
    title: "Condition number of Λ_v,aug of 4 polar wheels over b and r in three directions",
    quote: "\"the condition number [...] of four wheels mobile robot is small for large \
                     wheel radius (i.e., 1.2 at r = 0.09m) and small offset in the direction of \
                     π/4 compare to those of two different directions. [...] In the case of two \
                     other directions, this number is sensitive to parameters within the range \
                     of offset value less than 0.04m and radius value greater than 0.06m.\"",
};

pub(super) const FIG4_10: Claim = Claim {
    id: "Fig. 4.10",
    title: "Condition number of Λ_v,aug of 5 polar wheels over b and r in three directions",
    quote: "\"five wheels [...] is small for large wheel radius and small offset in x \
                 direction compare to those of two different directions. [...] If compare to the \
                 plots of three wheels and four wheels, the variation of the condition number is \
                 not much in three different directions. Therefore, we can roughly conclude that \
                 five wheels configuration is the best of three\"",
};

pub(super) const FIG4_12: Claim = Claim {
    id: "Fig. 4.12",
    title: "Inertia ellipses of a single wheel at different steering angles",
    quote: "\"the inertia ellipsoid does not vary with the steering angle. In the case \
                    of the inertia ellipsoid at steering angle φ = 0, the inertia of the wheel in \
                    x direction is larger than that of y direction, higher acceleration can \
                    therefore be produced in this direction.\" (h 0.325, r 0.06, b 0.02 m, \
                    m 1/3/50 kg)",
};

pub(super) const FIG4_13: Claim = Claim {
    id: "Fig. 4.13",
    title: "Inertia ellipse for translational motion of the augmented four-wheel base",
    quote: "\"The minor principal axis of ellipsoid shows the direction that reflects \
                    larger inertia in the motion, hence harder to move in those directions. An \
                    example [...] is shown in Figure 4.13 for translational motion for a mobile \
                    base comprised of four sets of wheel module\"",
};

pub(super) const FIG4_14: Claim = Claim {
    id: "Fig. 4.14",
    title: "Inertia ellipses of (a) one wheel, (b) two wheels at 180°, (c) two wheels at 90°, (d) three polar wheels, equal steering angles",
    quote: "\"when two wheels are augmented in 180° the resultant ellipsoid is the same \
                    shape as single wheel only different in size [...] when two wheels are \
                    augmented in 90° or more than two wheels are augmented with polar symmetry \
                    the resultant ellipsoid becomes sphere.\" (all steering angles the same)",
};

pub(super) const FIG4_15: Claim = Claim {
    id: "Fig. 4.15",
    title: "Effect of the number of identical polar wheels on κ(Λ_v,aug) as a function of the steering (heading) angle",
    quote: "\"From isotropy point of view, odd number wheel configurations are better than \
                even number configurations. As can be seen in the figure, the plot for six wheels \
                is same as three wheels, and five wheels configuration is better than six wheels \
                and seven wheels. Apart from the plot for the four wheels, the condition numbers \
                for the rest of the wheel configurations are more than 1 but they are uniform [...] \
                the worst case scenario is four wheels configuration.\"",
};

pub(super) const FIG4_16: Claim = Claim {
    id: "Fig. 4.16",
    title: "Augmentation of the inertia ellipses of the four-wheel base",
    quote: "\"when four wheels mobile robot moves in x-direction the shape of an \
                    ellipsoid of the wheel with steering angle 0° and the shape of an ellipsoid \
                    of the wheel with steering angle 180° are the same. When these same shape \
                    ellipsoids are added together the shape of resultant ellipsoid is same as two \
                    ellipsoids but different in size.\"",
};

pub(super) const FIG4_17: Claim = Claim {
    id: "Fig. 4.17",
    title: "CNPP of four wheels",
    quote: "\"the four wheel configuration achieves condition number of 1 only at ±45°, \
                    and ±135° therefore the inertias ellipsoid are in circle shapes. At 0°, 90°, \
                    180° and 270° the magnitudes of the condition numbers are more than \
                    isotropic number 1\"",
};

pub(super) const FIG4_18: Claim = Claim {
    id: "Fig. 4.18",
    title: "Effect of the offset b on the four-wheel base",
    quote: "\"the length of offset b largely effects the isotropy of the mobile robot. In \
                 particular, offset b of 0.06m can grantee better performance than that of \
                 smaller one. However, [...] when offset is increased the require torque to drive \
                 the steering joint is also increase\"",
};

pub(super) const FIG4_19: Claim = Claim {
    id: "Fig. 4.19",
    title: "Effect of the mass of link three m3 on the four-wheel base",
    quote: "\"with heavier mass of the link three, we can achieve isotropy of the mobile \
                 robot. However, if the mass is heavy the require torque to drive this link will \
                 be higher\"",
};

pub(super) const FIG4_21: Claim = Claim {
    id: "Fig. 4.21",
    title: "CNPP of the two-link manipulator's translational kinetic energy matrix (4.28–4.30), full and clipped at 10",
    quote: "\"the inertia matrix is singular at 0° and at 180° of second link therefore the \
                condition number is very large at these angles. [...] the outer circle \
                represents the singularity while inner unit circle represents the isotropy\"",
};

pub(super) const TABLE4_1: Claim = Claim {
    id: "Table 4.1",
    title: "The ranges of the parameters of interest",
    quote: "Ranges: b, r 0.01–0.1 m; t 0.025–0.036 m; h 0.2–0.4 m; m1 1–2.6 kg; m2 3–4.6 kg; \
                m3 10–50 kg. The figures use h 0.325 m, r 0.06 m, b 0.02 m, m 1/3/50 kg \
                (Fig. 4.12).",
};

pub(super) const APPENDIX_A: Claim = Claim {
    id: "Appendix A",
    title: "Motor sizing of the powered caster wheel (A.1–A.8)",
    quote: "F_rolling = 0.08 × 100 × 9.8 = 78.4 N; T_rolling = 78.4 × 0.0625 = 4.9 N m; \
                drive motor 4.9/12 = 0.4083 N m, \"multiplied with safety factor of 2 [...] \
                0.8166 N m\"; 60 (1.2/π × 0.125) × 12 = 2200 rpm; F_steering = 0.8 × 100 × 9.8 = \
                784 N; T_steering = 784 × 0.019 = 14.896 N m; steering motor 14.896/75 = \
                0.1986 N m; 60 (0.5 × 75) = 2250 rpm.",
};

// Thresholds: where the thesis's words become numbers. Tolerances that only
// absorb rounding in an exact identity stay beside their computation.

/// Fig. 3.3, "varies slightly with steering angle": κ of (3.9) changes by
/// less than 15 % between the four angles, in every cell.
pub(super) const FIG3_3_STEERING_VARIATION_MAX: f64 = 0.15;

/// Figs. 3.4 and 4.4, "does not vary much" / "make not much effect": κ
/// changes by less than 25 % across h = 0.2-0.4 m at every angle.
pub(super) const H_VARIATION_MAX: f64 = 0.25;

/// Fig. 3.6, "almost the same": three, four and five wheels within 1e-6
/// (relative) of each other.
pub(super) const FIG3_6_SPREAD_MAX: f64 = 1e-6;

/// Fig. 3.7, "does not vary with steering angles": the aspect ratio of the
/// velocity ellipse changes by less than 5 % over the angles.
pub(super) const FIG3_7_SHAPE_RATIO_MAX: f64 = 1.05;

/// Fig. 3.7, "no isotropy configurations": the aspect ratio stays above
/// 1.05 at every angle.
pub(super) const FIG3_7_ASPECT_MIN: f64 = 1.05;

/// Figs. 3.9 and 4.21, "very large at these angles": κ above 100 half a
/// degree from the singular θ2 = 0.
pub(super) const SINGULAR_KAPPA_MIN: f64 = 100.0;

/// Fig. 3.10, "span equally over the entire range": the multi-wheel κ is
/// flat to 1e-9 (relative).
pub(super) const FIG3_10_FLAT_MAX: f64 = 1e-9;

/// Fig. 3.10, "slightly different" in x and y for one wheel: its largest κ
/// less than 1.2 times its smallest.
pub(super) const FIG3_10_SINGLE_RATIO_MAX: f64 = 1.2;

/// Figs. 3.11-3.16, the angles the steering "remain[s]" at: every final
/// angle within 1e-3 rad of SPEC 5's, and the settling time is when a wheel
/// comes within this of it for good.
pub(super) const FINAL_ANGLE_TOLERANCE: f64 = 1e-3;

/// Fig. 4.3, "the need for the larger offset": the offset a wheel needs is
/// the smallest b whose κ is within 5 % of that at b = 0.1 m.
pub(super) const FIG4_3_OFFSET_WITHIN: f64 = 1.05;

/// Fig. 4.3, "sensitive to an offset value less than 0.05m": the span of κ
/// over b <= 0.05 m is more than four times that over b >= 0.05 m.
pub(super) const FIG4_3_SENSITIVITY_RATIO: f64 = 4.0;

/// Fig. 4.8, "1.2 at r = 0.09m": the value the thesis reads off its plot.
pub(super) const FIG4_8_KAPPA_R009: f64 = 1.2;

/// Fig. 4.8: how far from [`FIG4_8_KAPPA_R009`] still counts as the same
/// reading of a plot.
pub(super) const FIG4_8_READ_OFF: f64 = 0.1;

/// Fig. 4.17, "condition number of 1 only at ±45°": κ(45°) within 1e-3 of 1.
pub(super) const FIG4_17_ISOTROPY_TOLERANCE: f64 = 1e-3;

/// Fig. 4.19, "we can achieve isotropy": the heaviest m3 brings κ_max below
/// 1.25.
pub(super) const FIG4_19_NEAR_ISOTROPY_MAX: f64 = 1.25;

/// Appendix A: every quantity within 2e-4 (relative) of the printed value,
/// the precision to which the thesis prints them.
pub(super) const APPENDIX_A_RELATIVE_TOLERANCE: f64 = 2e-4;

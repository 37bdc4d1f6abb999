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

pub(super) const FIG3_9: Claim = Claim {
    id: "Fig. 3.9",
    title: "CNPP of the two-link manipulator Jacobian (3.22), full and clipped at 10",
    quote: "\"the Jacobian matrix (3.22) is singular at 0° and 180° of second link \
                therefore the condition number is very large at these angles. [...] we limited \
                the condition number at singularity region to be of 10 in Figure (b) [...] the \
                outer circle represents the singularity while inner unit circle represents the \
                isotropy\"",
};

pub(super) const FIG4_21: Claim = Claim {
    id: "Fig. 4.21",
    title: "CNPP of the two-link manipulator's translational kinetic energy matrix (4.28–4.30), full and clipped at 10",
    quote: "\"the inertia matrix is singular at 0° and at 180° of second link therefore the \
                condition number is very large at these angles. [...] the outer circle \
                represents the singularity while inner unit circle represents the isotropy\"",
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

//! Tip-over limit of the base (SPEC 8).
//!
//! The contact point of wheel `i` is `c_i = p_i - b (cos(beta_i + phi_i), -sin(beta_i + phi_i))`
//! with the steering axis `p_i = h (-cos beta_i, sin beta_i)` (SPEC 1). Under
//! a horizontal acceleration `a` the zero-moment point moves from the centre
//! of mass `c` to `c - (z_c / g) a`; the base does not tip while it stays in
//! the convex hull of the contact points. So at each sample the largest
//! acceleration in every direction is `a_tip = g d / z_c`, `d` the signed
//! distance from `c` to the nearest hull edge (SPEC 4's convention: negative
//! outside the hull; two wheels span only a segment, so `d <= 0`).

use super::design::{CapabilityWorkspace, Extreme, SamplingPlan};
use crate::model::{CasterParams, steering_axis_position};
use crate::stability::{convex_hull, signed_distance};

/// What tipping needs beyond the geometry (SPEC 8).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tipping {
    /// Centre of mass `c = (c_x, c_y)` in {B} [m]: the chassis's in the
    /// physical model, `(0, 0)` in the thesis's (SPEC 8).
    pub com: [f64; 2],
    /// Height `z_c` of the centre of mass above the floor [m]
    /// (`physical.chassis.com_height`).
    pub com_height: f64,
    /// Gravitational acceleration `g` [m/s^2].
    pub g: f64,
}

/// Floor contact points `c_i = p_i - b (cos(beta_i + phi_i), -sin(beta_i + phi_i))`
/// [m] in {B} (SPEC 8), one per wheel.
#[must_use]
pub fn contact_points(p: &CasterParams, betas: &[f64], phis: &[f64]) -> Vec<[f64; 2]> {
    betas
        .iter()
        .zip(phis)
        .map(|(&beta, &phi)| crate::model::contact_point(p.h, p.b, beta, phi))
        .collect()
}

/// The tip-safe polygon at one configuration (SPEC 11.3): the centre-of-mass
/// accelerations `a` [m/s^2] whose zero-moment point `c - (z_c / g) a` stays
/// in the hull of the [`contact_points`], i.e. the vertices
/// `(g / z_c) (c - p)` for each hull vertex `p` (the hull reflected through
/// `c` and scaled), counter-clockwise as the hull is.
#[must_use]
pub fn tip_safe_polygon(
    p: &CasterParams,
    betas: &[f64],
    phis: &[f64],
    tip: &Tipping,
) -> Vec<[f64; 2]> {
    let s = tip.g / tip.com_height;
    convex_hull(&contact_points(p, betas, phis))
        .iter()
        .map(|v| [s * (tip.com[0] - v[0]), s * (tip.com[1] - v[1])])
        .collect()
}

/// The tip-over acceleration at one configuration, `a_tip = g d / z_c`
/// [m/s^2] (SPEC 8), `d` the signed distance from the centre of mass to the
/// hull of the [`contact_points`] ([`crate::stability::signed_distance`]).
#[must_use]
pub fn tip_over_at(p: &CasterParams, betas: &[f64], phis: &[f64], tip: &Tipping) -> f64 {
    let hull = convex_hull(&contact_points(p, betas, phis));
    tip.g * signed_distance(&hull, tip.com) / tip.com_height
}

/// `a_tip` at every sample of `plan` (left in [`CapabilityWorkspace::tip_over`]) and
/// its minimum, `acceleration.tip_over` (SPEC 8).
///
/// # Panics
/// If `ws` was built for another `K`.
pub fn evaluate(
    p: &CasterParams,
    betas: &[f64],
    plan: &SamplingPlan,
    tip: &Tipping,
    ws: &mut CapabilityWorkspace,
) -> Extreme {
    assert_eq!(ws.samples(), plan.samples, "workspace built for another K");
    let out = ws.tip_mut();
    for (k, v) in out.iter_mut().enumerate() {
        *v = tip_over_at(p, betas, &plan.steering_angles(betas, k), tip);
    }
    Extreme::min_of(out)
}

/// The `sin_cos` of `beta_i + phi_i` at every sample of a sampling plan,
/// kept while the betas and the plan stay the same (a fixed placement: the
/// same table for every design of a job).
#[derive(Clone, Debug, Default)]
pub struct ContactTrig {
    betas: Vec<f64>,
    plan: Option<(usize, crate::objective::Steering)>,
    /// `(sin, cos)` of sample `k`, wheel `i` at `k * betas.len() + i`.
    table: Vec<(f64, f64)>,
    /// The smallest sample of the last [`support_distance`], computed first
    /// by the next.
    last_sample: usize,
    /// How many samples the last [`support_distance`] computed.
    computed: usize,
}

impl ContactTrig {
    /// The table of `betas` under `plan`, recomputed only when either changed.
    fn of(&mut self, betas: &[f64], plan: &SamplingPlan) -> &[(f64, f64)] {
        let key = Some((plan.samples, plan.steering));
        if self.betas != betas || self.plan != key {
            self.betas.clear();
            self.betas.extend_from_slice(betas);
            self.plan = key;
            self.table.clear();
            for k in 0..plan.samples {
                let a = plan.angle(k);
                for &beta in betas {
                    let phi = match plan.steering {
                        crate::objective::Steering::Heading => a - beta,
                        crate::objective::Steering::Common => a,
                    };
                    self.table.push((beta + phi).sin_cos());
                }
            }
        }
        &self.table
    }

    /// How many samples the last [`support_distance`] computed (the rest it
    /// skipped by the bound): a check that the skipping works.
    #[must_use]
    pub fn samples_computed(&self) -> usize {
        self.computed
    }
}

/// The smallest signed distance [m] over the samples of `plan` from the
/// centre of mass `com` to the contact hull (SPEC 8; negative outside), with
/// its sample: the `upright` check (issue 18). `axes`, `contacts`, `sorted`
/// and `hull` are scratch buffers (allocation free once grown); `trig`
/// keeps the contact directions while the betas and the plan stay.
#[allow(clippy::too_many_arguments)]
pub fn support_distance(
    p: &CasterParams,
    betas: &[f64],
    plan: &SamplingPlan,
    com: [f64; 2],
    trig: &mut ContactTrig,
    axes: &mut Vec<[f64; 2]>,
    contacts: &mut Vec<[f64; 2]>,
    sorted: &mut Vec<[f64; 2]>,
    hull: &mut Vec<[f64; 2]>,
) -> Extreme {
    axes.clear();
    axes.extend(betas.iter().map(|&beta| steering_axis_position(p.h, beta)));
    let n = betas.len();
    let samples = plan.samples;
    let first = trig.last_sample.min(samples.saturating_sub(1));
    let table = trig.of(betas, plan);
    let at = |k: usize, contacts: &mut Vec<[f64; 2]>, sorted: &mut _, hull: &mut _| {
        contacts.clear();
        for (q, &(s, c)) in axes.iter().zip(&table[k * n..(k + 1) * n]) {
            contacts.push([q[0] - p.b * c, q[1] + p.b * s]);
        }
        crate::stability::convex_hull_into(contacts, sorted, hull);
        signed_distance(hull, com)
    };
    // Between samples every contact moves along its circle of radius b by
    // at most b times the angle between them, and the signed distance by no
    // more: a sample whose bound from the last computed one exceeds the
    // best so far is not the smallest and is not computed. The last call's
    // smallest sample is computed first, so the best starts near the end.
    let step = p.b * std::f64::consts::TAU / samples as f64;
    let mut best = Extreme {
        value: f64::INFINITY,
        sample: 0,
    };
    let mut anchor = None;
    let mut computed = 0;
    if samples > 0 {
        computed += 1;
        let d = at(first, contacts, sorted, hull);
        if !d.is_nan() {
            best = Extreme {
                value: d,
                sample: first,
            };
            anchor = Some((first, d));
        }
    }
    for k in 0..samples {
        if let Some((j, dj)) = anchor {
            let apart = k.abs_diff(j).min(samples - k.abs_diff(j)) as f64;
            let margin = 1e-9 * (dj.abs() + p.b + p.h);
            if k == first || dj - step * apart - margin > best.value {
                continue;
            }
        }
        computed += 1;
        let d = at(k, contacts, sorted, hull);
        if d.is_nan() || d < best.value || (d == best.value && k < best.sample) {
            best = Extreme {
                value: d,
                sample: k,
            };
            if d.is_nan() {
                break;
            }
        }
        if anchor.is_some() {
            anchor = Some((k, d));
        }
    }
    trig.last_sample = best.sample;
    trig.computed = computed;
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objective::Steering;

    /// Every sample's signed distance, the smallest and its first sample:
    /// what [`support_distance`] skips samples to find.
    fn every_sample(
        p: &CasterParams,
        betas: &[f64],
        plan: &SamplingPlan,
        com: [f64; 2],
    ) -> Extreme {
        let mut best = Extreme {
            value: f64::INFINITY,
            sample: 0,
        };
        for k in 0..plan.samples {
            let phis = plan.steering_angles(betas, k);
            let d = signed_distance(&convex_hull(&contact_points(p, betas, &phis)), com);
            if d < best.value {
                best = Extreme {
                    value: d,
                    sample: k,
                };
            }
        }
        best
    }

    fn search(
        p: &CasterParams,
        betas: &[f64],
        plan: &SamplingPlan,
        com: [f64; 2],
        trig: &mut ContactTrig,
    ) -> Extreme {
        let (mut axes, mut contacts, mut sorted, mut hull) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        support_distance(
            p,
            betas,
            plan,
            com,
            trig,
            &mut axes,
            &mut contacts,
            &mut sorted,
            &mut hull,
        )
    }

    /// Four wheels near the polar placement, the centre of mass off the centre.
    fn four_wheels_off_centre() -> (CasterParams, [f64; 4], [f64; 2]) {
        let p = CasterParams {
            b: 0.035,
            h: 0.31,
            ..CasterParams::thesis()
        };
        (p, [0.05, 1.62, 3.1, 4.75], [0.021, -0.012])
    }

    /// The contact table follows the betas and the plan: a change of either
    /// alone (same plan, other betas; same betas, other pattern; other `K`)
    /// gives what every sample gives.
    #[test]
    fn contact_table_follows_betas_and_plan() {
        let p = CasterParams {
            b: 0.041,
            h: 0.27,
            ..CasterParams::thesis()
        };
        let a = [0.1, 1.9, 3.3, 4.6];
        let b = [0.3, 1.4, 2.9, 5.1];
        let plan = |steering, samples| SamplingPlan { steering, samples };
        let (h36, c36, c20) = (
            plan(Steering::Heading, 36),
            plan(Steering::Common, 36),
            plan(Steering::Common, 20),
        );
        let com = [0.013, -0.022];
        let mut trig = ContactTrig::default();
        for (betas, plan) in [(&a, h36), (&b, h36), (&b, c36), (&b, c20), (&a, c20)] {
            let got = search(&p, betas, &plan, com, &mut trig);
            let want = every_sample(&p, betas, &plan, com);
            assert_eq!(
                got.value.to_bits(),
                want.value.to_bits(),
                "{betas:?} {plan:?}"
            );
            assert_eq!(got.sample, want.sample, "{betas:?} {plan:?}");
        }
    }

    /// At a tie the first sample wins, whichever the search computed first:
    /// with `b = 0` every sample has the same contacts (the steering axes),
    /// and a search that starts at the last call's smallest sample still
    /// reports sample 0.
    #[test]
    fn ties_report_the_first_sample() {
        let (mut p, betas, com) = four_wheels_off_centre();
        let plan = SamplingPlan {
            steering: Steering::Common,
            samples: 36,
        };
        let mut trig = ContactTrig::default();
        let before = search(&p, &betas, &plan, com, &mut trig);
        assert!(before.sample > 0, "{before:?}");
        p.b = 0.0;
        let tie = search(&p, &betas, &plan, com, &mut trig);
        assert_eq!(tie, every_sample(&p, &betas, &plan, com));
        assert_eq!(tie.sample, 0);
        assert_eq!(trig.samples_computed(), 36);
    }

    /// The bound skips most samples: at `K = 360` a base searched again
    /// (as a job does near its optimum) computes only the samples near its
    /// smallest.
    #[test]
    fn support_distance_skips_most_samples() {
        let (p, betas, com) = four_wheels_off_centre();
        for steering in [Steering::Heading, Steering::Common] {
            let plan = SamplingPlan {
                steering,
                samples: 360,
            };
            let mut trig = ContactTrig::default();
            let first = search(&p, &betas, &plan, com, &mut trig);
            let cold = trig.samples_computed();
            let again = search(&p, &betas, &plan, com, &mut trig);
            let warm = trig.samples_computed();
            assert_eq!(first, again);
            assert_eq!(first, every_sample(&p, &betas, &plan, com));
            assert!(
                cold <= 360 && warm < 60,
                "{steering:?}: {cold} then {warm} of 360"
            );
        }
    }

    /// On 400 seeded bases (2 to 7 wheels, both steering patterns, centres
    /// of mass inside and outside, one scratch space carried from design to
    /// design as in a job) the skipping search finds the same value and
    /// sample as every sample does, bit for bit.
    #[test]
    fn support_distance_equals_every_sample() {
        let mut z = 0x2545_f491_4f6c_dd1d_u64;
        let mut u = move || {
            z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut x = z;
            x = (x ^ (x >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            x = (x ^ (x >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            ((x ^ (x >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut trig = ContactTrig::default();
        let (mut axes, mut contacts, mut sorted, mut hull) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for case in 0..400 {
            let n = 2 + case % 6;
            let mut p = CasterParams::thesis();
            p.b = 0.005 + 0.1 * u();
            p.h = 0.1 + 0.4 * u();
            // Repeat a base now and then, as a job does near its optimum.
            let betas: Vec<f64> = (0..n)
                .map(|i| {
                    let even = std::f64::consts::TAU * i as f64 / n as f64;
                    if case % 3 == 0 {
                        even
                    } else {
                        even + 0.6 * (u() - 0.5)
                    }
                })
                .collect();
            let steering = if case % 2 == 0 {
                Steering::Heading
            } else {
                Steering::Common
            };
            let plan = SamplingPlan {
                steering,
                samples: [1, 7, 36, 360][case % 4],
            };
            let com = [0.3 * (u() - 0.5) * p.h, 0.3 * (u() - 0.5) * p.h];
            let com = if case % 5 == 0 { [1.5 * p.h, 0.0] } else { com };
            let want = every_sample(&p, &betas, &plan, com);
            let got = support_distance(
                &p,
                &betas,
                &plan,
                com,
                &mut trig,
                &mut axes,
                &mut contacts,
                &mut sorted,
                &mut hull,
            );
            assert_eq!(
                got.value.to_bits(),
                want.value.to_bits(),
                "case {case}: {got:?} vs {want:?}"
            );
            assert_eq!(got.sample, want.sample, "case {case}");
        }
    }
}

//! The sample loops of the objective: the tabulated translational metric
//! of the thesis model, the Fourier sums of `Lambda_aug` for the `full`
//! metric and the physical model, and the arrowhead eigenvalues with
//! Newton's method.

#[allow(clippy::wildcard_imports)]
use super::*;

/// `cos n x_k`, `sin n x_k` (`n = 1, 2, 3`) of a set of angles, as a
/// structure of arrays so that the sample loops vectorise.
#[derive(Clone, Debug)]
pub(super) struct HarmonicGrid {
    c1: Vec<f64>,
    c2: Vec<f64>,
    c3: Vec<f64>,
    s1: Vec<f64>,
    s2: Vec<f64>,
    s3: Vec<f64>,
}

impl HarmonicGrid {
    fn zeros(k: usize) -> Self {
        let [c1, c2, c3, s1, s2, s3] = std::array::from_fn(|_| vec![0.0; k]);
        HarmonicGrid {
            c1,
            c2,
            c3,
            s1,
            s2,
            s3,
        }
    }

    /// The sample grid `a_k = 2 pi k / K`, every harmonic from its own
    /// `sin_cos` (the most accurate table).
    pub(super) fn of_grid(k: usize) -> Self {
        let mut g = HarmonicGrid::zeros(k);
        for j in 0..k {
            let a = sample_angle(j, k);
            (g.s1[j], g.c1[j]) = a.sin_cos();
            (g.s2[j], g.c2[j]) = (2.0 * a).sin_cos();
            (g.s3[j], g.c3[j]) = (3.0 * a).sin_cos();
        }
        g
    }

    /// The harmonics of sample `j`.
    #[inline(always)]
    fn at(&self, j: usize) -> Harmonics {
        Harmonics {
            c: [self.c1[j], self.c2[j], self.c3[j]],
            s: [self.s1[j], self.s2[j], self.s3[j]],
        }
    }
}

/// The translational `Lambda^E` as `(m0, u, v)` and its `zz` entry at the
/// first `n` angles of `h`, into `m0, u, v, zz`. One straight loop: it
/// vectorises.
#[inline(always)]
pub(super) fn tabulate_xy(series: &LambdaSeries, h: &HarmonicGrid, n: usize, out: [&mut [f64]; 4]) {
    let [m0, u, v, zz] = out;
    let (m0, u, v, zz) = (&mut m0[..n], &mut u[..n], &mut v[..n], &mut zz[..n]);
    let (c1, c2, c3) = (&h.c1[..n], &h.c2[..n], &h.c3[..n]);
    let (s1, s2, s3) = (&h.s1[..n], &h.s2[..n], &h.s3[..n]);
    for j in 0..n {
        let hj = Harmonics {
            c: [c1[j], c2[j], c3[j]],
            s: [s1[j], s2[j], s3[j]],
        };
        [m0[j], u[j], v[j], zz[j]] = muv_zz(series, &hj);
    }
}

/// The translational `Lambda^E` at the angle with harmonics `h` as
/// `[m0, u, v]` (`m0 I + [[u, v], [v, -u]]`), and its `zz` entry.
#[inline(always)]
pub(super) fn muv_zz(series: &LambdaSeries, h: &Harmonics) -> [f64; 4] {
    let l = series.at(h);
    let xy = l.schur_xy();
    [0.5 * (xy.xx + xy.yy), 0.5 * (xy.xx - xy.yy), xy.xy, l.zz]
}

/// The smallest entry of `x` (NaN entries are skipped; infinite for none),
/// lane by lane so that it vectorises.
#[inline(always)]
pub(super) fn min_of(x: &[f64]) -> f64 {
    let mut lanes = [f64::INFINITY; 4];
    let mut chunks = x.chunks_exact(4);
    for c in &mut chunks {
        for (l, &v) in lanes.iter_mut().zip(c) {
            *l = if v < *l { v } else { *l };
        }
    }
    let mut m = lanes[0].min(lanes[1]).min(lanes[2].min(lanes[3]));
    for &v in chunks.remainder() {
        m = m.min(v);
    }
    m
}

/// Tabulates the thesis's translational `Lambda_v^E(a_j)` as `(m0, u, v)`
/// on the whole grid: it computes `j = 0 ..= K/2` and mirrors the rest
/// (`Lambda^E(-phi) = D1 Lambda^E(phi) D1`, `D1 = diag(-1, 1, 1)`: `v -> -v`).
/// Returns the smallest `zz` of the computed half.
#[inline(always)]
pub(super) fn tabulate_translational(series: &LambdaSeries, ws: &mut Workspace) -> f64 {
    let k = ws.angles.samples;
    let half = k / 2;
    tabulate_xy(
        series,
        &ws.grid,
        half + 1,
        [&mut ws.t_m0, &mut ws.t_u, &mut ws.t_v, &mut ws.t_zz],
    );
    let zz_min = min_of(&ws.t_zz[..=half]);
    for j in half + 1..k {
        ws.t_m0[j] = ws.t_m0[k - j];
        ws.t_u[j] = ws.t_u[k - j];
        ws.t_v[j] = -ws.t_v[k - j];
    }
    zz_min
}

/// The translational metric of a model whose translational matrix is a
/// block of `Lambda_aug`: the block's polynomial in the sample angle
/// ([`lambda_aug_fourier`]) evaluated at every sample.
#[inline(always)]
pub(super) fn translational_block<K: LambdaSource>(series: &K, ws: &mut Workspace) {
    let k = ws.angles.samples;
    let total = lambda_aug_fourier(series, ws);
    let g = &ws.grid;
    let (c1, c2, c3) = (&g.c1[..k], &g.c2[..k], &g.c3[..k]);
    let (s1, s2, s3) = (&g.s1[..k], &g.s2[..k], &g.s3[..k]);
    let (lo_out, kappa) = (&mut ws.lo[..k], &mut ws.kappa[..k]);
    for q in 0..k {
        let h = Harmonics {
            c: [c1[q], c2[q], c3[q]],
            s: [s1[q], s2[q], s3[q]],
        };
        let (xx, xy, yy) = (
            Fourier3::entry(&total.xx, &h),
            Fourier3::entry(&total.xy, &h),
            Fourier3::entry(&total.yy, &h),
        );
        let m0 = 0.5 * (xx + yy);
        let u = 0.5 * (xx - yy);
        let rad = (u * u + xy * xy).sqrt();
        let (lo, hi) = (m0 - rad, m0 + rad);
        lo_out[q] = lo;
        kappa[q] = kappa_from(lo, hi);
    }
}

/// The thesis's translational metric, `kappa(Lambda_v,aug)` (4.19), at
/// every sample: wheels on the grid read the mirrored table shifted, wheels
/// off it are evaluated sample by sample (or read a mirror wheel's values
/// backwards). Returns the smallest `zz` of `Lambda^E` met.
#[inline(always)]
pub(super) fn schur_translational(series: &LambdaSeries, ws: &mut Workspace) -> f64 {
    let k = ws.angles.samples;
    let mut zz_min = f64::INFINITY;
    if ws.wheels.iter().any(|w| w.shift.is_some()) {
        zz_min = tabulate_translational(series, ws);
    }
    ws.acc_m0.fill(0.0);
    ws.acc_u.fill(0.0);
    ws.acc_v.fill(0.0);
    for w in &ws.wheels {
        // Rotation by -beta turns (u, v) by -2 beta.
        let (c2, s2) = (w.c2, w.s2);
        if let Some(m) = w.shift {
            // Sample q reads table entry (q - m) mod K: two contiguous runs.
            let (lo, hi) = (k - m, m);
            accumulate(
                &mut ws.acc_m0[..hi],
                &mut ws.acc_u[..hi],
                &mut ws.acc_v[..hi],
                &ws.t_m0[lo..],
                &ws.t_u[lo..],
                &ws.t_v[lo..],
                c2,
                s2,
            );
            accumulate(
                &mut ws.acc_m0[hi..],
                &mut ws.acc_u[hi..],
                &mut ws.acc_v[hi..],
                &ws.t_m0[..lo],
                &ws.t_u[..lo],
                &ws.t_v[..lo],
                c2,
                s2,
            );
        }
    }
    // Off the grid: phi = a_q - beta by angle addition, evaluated sample by
    // sample. A wheel whose placement mirrors an evaluated one's about a grid
    // angle reads the evaluated wheel's values backwards instead.
    for i in 0..ws.wheels.len() {
        let w = ws.wheels[i];
        if w.shift.is_some() || w.mirror_of.is_some() {
            continue;
        }
        let s = &mut ws.scratch;
        let zz = off_grid_wheel(
            series,
            (&ws.angles.cos_a, &ws.angles.sin_a),
            &w,
            [&mut s.m0, &mut s.u, &mut s.v, &mut s.zz],
            [&mut ws.acc_m0, &mut ws.acc_u, &mut ws.acc_v],
        );
        zz_min = zz_min.min(zz);
        for j in i + 1..ws.wheels.len() {
            let wj = ws.wheels[j];
            if let Some((_, m)) = wj.mirror_of.filter(|&(of, _)| of == i) {
                accumulate_mirrored(
                    &ws.scratch,
                    m,
                    &wj,
                    &mut ws.acc_m0,
                    &mut ws.acc_u,
                    &mut ws.acc_v,
                );
            }
        }
    }
    let (am, au, av) = (&ws.acc_m0[..k], &ws.acc_u[..k], &ws.acc_v[..k]);
    let (lo_out, kappa) = (&mut ws.lo[..k], &mut ws.kappa[..k]);
    for q in 0..k {
        // sqrt of the sum of squares, not hypot: no overflow is possible here
        // and libm's hypot costs as much as the rest of the loop.
        let (u, v, m0) = (au[q], av[q], am[q]);
        let rad = (u * u + v * v).sqrt();
        let (lo, hi) = (m0 - rad, m0 + rad);
        lo_out[q] = lo;
        kappa[q] = kappa_from(lo, hi);
    }
    zz_min
}

#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn accumulate(
    am: &mut [f64],
    au: &mut [f64],
    av: &mut [f64],
    tm: &[f64],
    tu: &[f64],
    tv: &[f64],
    c2: f64,
    s2: f64,
) {
    let n = am.len();
    let (au, av, tm, tu, tv) = (&mut au[..n], &mut av[..n], &tm[..n], &tu[..n], &tv[..n]);
    for q in 0..n {
        am[q] += tm[q];
        au[q] += tu[q] * c2 + tv[q] * s2;
        av[q] += tv[q] * c2 - tu[q] * s2;
    }
}

/// One wheel off the grid: `Lambda_v^E(a_q - beta)` as `(m0, u, v)` and
/// its `zz` at every sample into `cols`, and rotated into {B} onto `acc`.
/// Returns the smallest `zz`. One straight loop: it vectorises.
#[inline(always)]
pub(super) fn off_grid_wheel(
    series: &LambdaSeries,
    (ca, sa): (&[f64], &[f64]),
    w: &WheelSlot,
    cols: [&mut [f64]; 4],
    acc: [&mut [f64]; 3],
) -> f64 {
    let k = ca.len();
    let sa = &sa[..k];
    let [tm, tu, tv, tz] = cols;
    let (tm, tu, tv, tz) = (&mut tm[..k], &mut tu[..k], &mut tv[..k], &mut tz[..k]);
    let [am, au, av] = acc;
    let (am, au, av) = (&mut am[..k], &mut au[..k], &mut av[..k]);
    let (cb, sb, c2, s2) = (w.cb, w.sb, w.c2, w.s2);
    for q in 0..k {
        let c = ca[q] * cb + sa[q] * sb;
        let s = sa[q] * cb - ca[q] * sb;
        let [m0, u, v, zz] = muv_zz(series, &Harmonics::from_cs(c, s));
        tm[q] = m0;
        tu[q] = u;
        tv[q] = v;
        tz[q] = zz;
        am[q] += m0;
        au[q] += u * c2 + v * s2;
        av[q] += v * c2 - u * s2;
    }
    min_of(tz)
}

/// Adds the wheel `w` that mirrors an evaluated off-grid wheel about the
/// grid angle `a_m` (`beta_w = a_m - beta`): its `phi` at sample `q` is minus
/// the evaluated wheel's at sample `m - q`, and `Lambda^E(-phi) = D1
/// Lambda^E(phi) D1` turns `(m0, u, v)` into `(m0, u, -v)`.
#[inline(always)]
pub(super) fn accumulate_mirrored(
    cols: &Columns,
    m: usize,
    w: &WheelSlot,
    am: &mut [f64],
    au: &mut [f64],
    av: &mut [f64],
) {
    let k = am.len();
    let (c2, s2) = (w.c2, w.s2);
    // q = 0 ..= m reads m ..= 0; q = m + 1 .. K reads K - 1 ..= m + 1.
    add_reversed(
        (&mut am[..=m], &mut au[..=m], &mut av[..=m]),
        (&cols.m0[..=m], &cols.u[..=m], &cols.v[..=m]),
        c2,
        s2,
    );
    add_reversed(
        (&mut am[m + 1..], &mut au[m + 1..], &mut av[m + 1..]),
        (&cols.m0[m + 1..k], &cols.u[m + 1..k], &cols.v[m + 1..k]),
        c2,
        s2,
    );
}

/// `acc[q] += Rot(2 beta) (m0, u, -v)[n - 1 - q]`: a table read backwards and
/// mirrored (see [`accumulate_mirrored`]).
#[inline(always)]
pub(super) fn add_reversed(
    (am, au, av): (&mut [f64], &mut [f64], &mut [f64]),
    (tm, tu, tv): (&[f64], &[f64], &[f64]),
    c2: f64,
    s2: f64,
) {
    let n = am.len();
    let (au, av, tm, tu, tv) = (&mut au[..n], &mut av[..n], &tm[..n], &tu[..n], &tv[..n]);
    for q in 0..n {
        let j = n - 1 - q;
        let (u, v) = (tu[j], -tv[j]);
        am[q] += tm[j];
        au[q] += u * c2 + v * s2;
        av[q] += v * c2 - u * s2;
    }
}

/// `Lambda_aug` (with the model's constant part) as a trigonometric
/// polynomial in the sample angle `a`: every wheel's frame-{E} series
/// delayed by its placement (`heading`, `phi = a - beta`) or not (`common`),
/// rotated into {B} and summed (4.9). Degree three whatever the number and
/// the placement of the wheels, so a sample costs the same for any design.
pub(super) fn lambda_aug_fourier<K: LambdaSource>(series: &K, ws: &Workspace) -> Fourier3 {
    let f = series.fourier();
    let mut total = Fourier3::default();
    for w in &ws.wheels {
        let f = match ws.steering {
            Steering::Heading => f.delayed(&Harmonics::from_cs(w.cb, w.sb)),
            Steering::Common => f,
        };
        total.add(&f.rotated(w.cb, w.sb, w.c2, w.s2));
    }
    if let Some(o) = series.offset() {
        total.add_constant(&o);
    }
    total
}

/// The `full` metric, `kappa(D Lambda_aug D)` at every sample.
///
/// Per sample the matrix is reduced to an [`Arrowhead`], whose extreme
/// eigenvalues are found by Newton's method from its bounds; the samples run
/// through each Newton pass side by side (the loops vectorise). Samples that
/// have not converged after [`NEWTON_PASSES`] passes, or are not finite, fall
/// back to Jacobi ([`Sym3::eigenvalues`]).
#[inline(always)]
pub(super) fn full<K: LambdaSource>(series: &K, ws: &mut Workspace, length: f64) {
    let k = ws.angles.samples;
    let total = lambda_aug_fourier(series, ws).scaled(length);
    let g = &ws.grid;
    let (c1, c2h, c3) = (&g.c1[..k], &g.c2[..k], &g.c3[..k]);
    let (s1, s2h, s3) = (&g.s1[..k], &g.s2[..k], &g.s3[..k]);
    let a = &mut ws.arrow;
    let (d1o, d2o, zo) = (&mut a.d1[..k], &mut a.d2[..k], &mut a.z[..k]);
    let (p1o, p2o) = (&mut a.p1[..k], &mut a.p2[..k]);
    let (xlo, xhi, fo) = (&mut a.lo[..k], &mut a.hi[..k], &mut a.finite[..k]);
    for q in 0..k {
        let h = Harmonics {
            c: [c1[q], c2h[q], c3[q]],
            s: [s1[q], s2h[q], s3[q]],
        };
        let m = total.at(&h);
        let w = Arrowhead::of(&m);
        // A sample with a non-finite entry never counts as settled: the
        // caps of the Newton step would turn its NaN into a number.
        fo[q] = m.xx.is_finite()
            && m.xy.is_finite()
            && m.xz.is_finite()
            && m.yy.is_finite()
            && m.yz.is_finite()
            && m.zz.is_finite();
        d1o[q] = w.d1;
        d2o[q] = w.d2;
        zo[q] = w.z;
        p1o[q] = w.p1;
        p2o[q] = w.p2;
        (xlo[q], xhi[q]) = w.bounds();
    }
    let mut open = k;
    for _ in 0..NEWTON_PASSES {
        if open == 0 {
            break;
        }
        open = newton_pass(&mut ws.arrow, k);
    }
    let a = &ws.arrow;
    // Over slices of one length, so that the loop has no bounds checks and
    // vectorises.
    let (lo_out, kappa_out) = (&mut ws.lo[..k], &mut ws.kappa[..k]);
    for (((lo_out, kappa_out), &lo), &hi) in lo_out
        .iter_mut()
        .zip(kappa_out.iter_mut())
        .zip(&a.lo[..k])
        .zip(&a.hi[..k])
    {
        *lo_out = lo;
        *kappa_out = kappa_from(lo, hi);
    }
    if open > 0 {
        for q in 0..k {
            if a.done[q] {
                continue;
            }
            ws.jacobi += 1;
            let m = total.at(&ws.grid.at(q));
            let finite = [m.xx, m.xy, m.xz, m.yy, m.yz, m.zz]
                .iter()
                .all(|x| x.is_finite());
            let (lo, kappa) = if finite {
                let ev = m.eigenvalues();
                (ev[0], kappa_from(ev[0], ev[2]))
            } else {
                (f64::NAN, f64::INFINITY)
            };
            ws.kappa[q] = kappa;
            ws.lo[q] = lo;
        }
    }
}

/// Most Newton passes of [`full`] before the samples still moving fall back
/// to Jacobi. From its bounds a sample typically converges in three to five.
pub(super) const NEWTON_PASSES: usize = 12;

/// One Newton step ([`Arrowhead::newton`]) on both extreme eigenvalues of
/// every sample; returns how many samples are still moving (a step above
/// [`linalg::NEWTON_TOLERANCE`] relative).
#[inline(always)]
pub(super) fn newton_pass(a: &mut Arrow, k: usize) -> usize {
    let (d1, d2, z) = (&a.d1[..k], &a.d2[..k], &a.z[..k]);
    let (p1, p2) = (&a.p1[..k], &a.p2[..k]);
    let (xlo, xhi, done) = (&mut a.lo[..k], &mut a.hi[..k], &mut a.done[..k]);
    let finite = &a.finite[..k];
    let tol = linalg::NEWTON_TOLERANCE;
    let mut open = 0usize;
    for q in 0..k {
        let w = Arrowhead {
            d1: d1[q],
            d2: d2[q],
            z: z[q],
            p1: p1[q],
            p2: p2[q],
        };
        let (l, h) = (xlo[q], xhi[q]);
        let (nl, nh) = w.newton(l, h);
        xlo[q] = nl;
        xhi[q] = nh;
        let ok = finite[q] && (nl - l).abs() <= tol * l.abs() && (h - nh).abs() <= tol * h.abs();
        done[q] = ok;
        open += usize::from(!ok);
    }
    open
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every harmonic of the grid is `sin_cos` of its own multiple of the
    /// sample angle, exactly (not a recurrence).
    #[test]
    fn harmonic_grid_entries_are_their_own_sin_cos() {
        for k in [1, 7, 36, 37] {
            let g = HarmonicGrid::of_grid(k);
            for j in 0..k {
                let a = sample_angle(j, k);
                let h = g.at(j);
                for n in 0..3 {
                    let (s, c) = (f64::from(n as u8 + 1) * a).sin_cos();
                    assert_eq!((h.s[n], h.c[n]), (s, c), "k {k} j {j} n {}", n + 1);
                }
            }
        }
    }

    /// `min_of` reads every lane and the remainder, and skips NaN.
    #[test]
    fn min_of_reads_every_lane_and_skips_nan() {
        let base = [3.5, 2.25, 7.0, 4.5, 8.0, 6.5, 9.0, 6.0, 2.75];
        for i in 0..base.len() {
            let mut x = base;
            x[i] = 1.125;
            assert_eq!(min_of(&x), 1.125, "smallest at {i}");
            x[(i + 3) % base.len()] = f64::NAN;
            assert_eq!(min_of(&x), 1.125, "smallest at {i}, a NaN beside");
        }
        assert_eq!(min_of(&base), 2.25);
        assert_eq!(min_of(&[f64::NAN; 6]), f64::INFINITY);
        assert_eq!(min_of(&[]), f64::INFINITY);
    }

    /// A thesis module whose numbers are not 0 or 1.
    fn series() -> LambdaSeries {
        let mut p = CasterParams::thesis();
        (p.b, p.r, p.m1, p.m2, p.m3) = (0.037, 0.061, 2.3, 1.7, 0.45);
        LambdaSeries::new(&ModuleConstants::new(&p))
    }

    /// The mirrored half of the table is the computed half reflected
    /// exactly (`m0`, `u` even, `v` odd in the angle), and the computed
    /// half is `muv_zz` at the grid's angles; `zz_min` is the smallest
    /// `zz` there.
    #[test]
    fn mirrored_table_reflects_the_computed_half_exactly() {
        let s = series();
        for k in [2, 36, 37, 72] {
            let mut ws = Workspace::new(k);
            let zz_min = tabulate_translational(&s, &mut ws);
            let mut smallest = f64::INFINITY;
            for j in 0..=k / 2 {
                let [m0, u, v, zz] = muv_zz(&s, &ws.grid.at(j));
                assert_eq!(
                    [ws.t_m0[j], ws.t_u[j], ws.t_v[j]],
                    [m0, u, v],
                    "k {k} j {j}"
                );
                smallest = smallest.min(zz);
            }
            assert_eq!(zz_min, smallest, "k {k}");
            for j in k / 2 + 1..k {
                assert_eq!(ws.t_m0[j], ws.t_m0[k - j], "k {k} j {j}");
                assert_eq!(ws.t_u[j], ws.t_u[k - j], "k {k} j {j}");
                assert_eq!(ws.t_v[j], -ws.t_v[k - j], "k {k} j {j}");
            }
        }
    }

    /// A physical base (made-up joint inertia and chassis) whose chassis
    /// `xx` is `chassis_xx`.
    fn physical(chassis_xx: f64) -> PhysicalLambda {
        let mut p = CasterParams::thesis();
        (p.b, p.r, p.h) = (0.043, 0.057, 0.31);
        let a = [[3.1, 0.27, -0.45], [0.27, 0.83, 0.12], [-0.45, 0.12, 1.9]];
        let chassis = Sym3 {
            xx: chassis_xx,
            xy: 0.6,
            xz: -1.3,
            yy: 39.5,
            yz: 0.9,
            zz: 5.7,
        };
        PhysicalLambda::new(&p, &a, chassis)
    }

    /// `full` at every sample is `kappa` of `D Lambda_aug D` from its
    /// eigenvalues (Newton settles: no Jacobi); a sample with one entry not
    /// finite never counts as settled and falls back to Jacobi, which calls
    /// it infinite.
    #[test]
    fn full_is_kappa_of_the_scaled_matrix_and_non_finite_falls_back() {
        let k = 37;
        let betas = [0.3, 2.1, 4.4];
        let length = 0.45;
        let mut ws = Workspace::new(k);
        ws.setup_wheels(&betas, Steering::Heading);
        let s = physical(41.0);
        full(&s, &mut ws, length);
        assert_eq!(ws.jacobi, 0);
        let total = lambda_aug_fourier(&s, &ws).scaled(length);
        for q in 0..k {
            let ev = total.at(&ws.grid.at(q)).eigenvalues();
            let kappa = ev[2] / ev[0];
            assert!((ws.kappa[q] / kappa - 1.0).abs() < 1e-12, "sample {q}");
            assert!((ws.lo[q] / ev[0] - 1.0).abs() < 1e-12, "sample {q}");
        }
        let mut ws = Workspace::new(k);
        ws.setup_wheels(&betas, Steering::Heading);
        full(&physical(f64::INFINITY), &mut ws, length);
        assert_eq!(ws.jacobi, k);
        assert!(ws.kappa.iter().all(|&x| x == f64::INFINITY));
        assert!(ws.lo.iter().all(|x| x.is_nan()));
    }
}

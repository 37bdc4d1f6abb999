#!/usr/bin/env python3
"""The objective (SPEC 2) written straight from its formulas in vectorised
NumPy: the yardstick that `benches/objective.rs` is measured against.

Every wheel and every sample at once: the frame-{B} Jacobian (3.9), the
joint-space inertia (4.2), `Lambda_v,i = (J_v A^-1 J_v^T)^-1` (4.13) or
`Lambda_i = (J A^-1 J^T)^-1` (4.8), summed over the wheels (4.9, 4.19), the
eigenvalues by `numpy.linalg.eigvalsh`, and
`f = 0.5 max_k kappa_k + 0.5 mean_k kappa_k`.

    python3 benches/numpy_reference.py            # prints JSON: times and values

Needs NumPy (`pip install numpy`). The design is `CasterParams::thesis()`
(b 0.02, r 0.06, h 0.325, t 0.03, w 0.1, m1 1, m2 3, m3 50), K = 360,
heading steering, polar wheels, as in the criterion benches of the same names.
"""

import json
import sys
import timeit

import numpy as np

B, R, H, T, W, M1, M2, M3 = 0.02, 0.06, 0.325, 0.03, 0.1, 1.0, 3.0, 50.0


def objective(n, k, metric, betas=None):
    """f of `n` polar wheels (or the wheels at `betas`), `k` samples."""
    beta = 2 * np.pi * np.arange(n) / n if betas is None else np.asarray(betas)
    a = 2 * np.pi * np.arange(k) / k
    phi = a[:, None] - beta[None, :]  # heading: phi_i = a_k - beta_i
    bb = np.broadcast_to(beta[None, :], phi.shape)
    sb, cb = np.sin(bb), np.cos(bb)
    sbp, cbp = np.sin(bb + phi), np.cos(bb + phi)
    sp, cp = np.sin(phi), np.cos(phi)
    one, zero = np.ones_like(phi), np.zeros_like(phi)
    # (3.9)
    jac = np.stack(
        [
            np.stack([H * sb + B * sbp, R * cbp, H * sb], -1),
            np.stack([H * cb + B * cbp, -R * sbp, H * cb], -1),
            np.stack([one, zero, one], -1),
        ],
        -2,
    )
    # (4.10)-(4.12), (4.2)
    i1 = M1 * (3 * R * R + T * T) / 12
    i2 = M2 * (4 * B * B + R * R) / 12
    i3 = M3 * (4 * H * H + W * W) / 12
    a11 = i1 + i2 + i3 + M1 * R * R + (M2 + M3) * B * B + M3 * H * H / 4 + M3 * H * B * cp
    a22 = R * R * (M2 + M3) * one
    a33 = (i3 + M3 * H * H / 4) * one
    a12 = -M3 * R * H * sp / 2
    a13 = i3 + M3 * H * H / 4 + M3 * H * B * cp / 2
    amat = np.stack(
        [
            np.stack([a11, a12, a13], -1),
            np.stack([a12, a22, a12], -1),
            np.stack([a13, a12, a33], -1),
        ],
        -2,
    )
    ainv = np.linalg.inv(amat)
    jj = jac[..., :2, :] if metric == "translational" else jac
    lam = np.linalg.inv(jj @ ainv @ np.swapaxes(jj, -1, -2))  # (4.13) / (4.8)
    aug = lam.sum(axis=1)  # (4.19) / (4.9)
    if metric == "full":
        d = np.diag([1.0, 1.0, 1.0 / H])
        aug = d @ aug @ d
    ev = np.linalg.eigvalsh(aug)
    kappa = ev[:, -1] / ev[:, 0]
    return 0.5 * kappa.max() + 0.5 * kappa.mean()


def best_time(f, repeat=7):
    """Best mean time of one call over `repeat` rounds, in seconds."""
    t = timeit.Timer(f)
    number, _ = t.autorange()
    return min(t.repeat(repeat=repeat, number=number)) / number


def main():
    off = [2 * np.pi * i / 7 for i in range(7)]
    cases = {
        "n4_k360_heading_translational": (4, "translational", None),
        "n7_k360_heading_translational_offgrid": (7, "translational", off),
        "n4_k360_heading_full": (4, "full", None),
    }
    out = {}
    for name, (n, metric, betas) in cases.items():
        value = objective(n, 360, metric, betas)
        secs = best_time(lambda: objective(n, 360, metric, betas))
        out[name] = {"objective": value, "seconds": secs}
    json.dump(out, sys.stdout, indent=2)
    print()


if __name__ == "__main__":
    main()

"""High-precision reference condition numbers for tests/it/reliability.rs.

kappa of Lambda_v,aug = sum_i (J_v,i A_i^-1 J_v,i^T)^-1 (SPEC 2, thesis 4.13,
4.19) for a base of 4 wheels in polar placement, heading steering, computed
straight from the definitions (frame-{B} Jacobian 3.9, A(phi) of 4.2, link
inertias 4.10-4.12) with mpmath at 60 significant digits: no Schur
complement, no series. Run: python3 tests/data/kappa_reference.py
"""
from mpmath import mp, mpf, matrix, cos, sin, pi, sqrt

mp.dps = 60


def kappa(b, r, h, t, w, m1, m2, m3, a_deg, n=4):
    b, r, h, t, w, m1, m2, m3 = map(mpf, (b, r, h, t, w, m1, m2, m3))
    i1 = m1 * (3 * r * r + t * t) / 12
    i2 = m2 * (4 * b * b + r * r) / 12
    i3 = m3 * (4 * h * h + w * w) / 12
    a = mpf(a_deg) * pi / 180
    acc = matrix(2, 2)
    for i in range(n):
        beta = 2 * pi * i / n
        phi = a - beta
        s, c = sin(phi), cos(phi)
        a33 = i3 + m3 * h * h / 4
        A = matrix([[i1 + i2 + a33 + m1 * r * r + (m2 + m3) * b * b + m3 * h * b * c,
                     -m3 * r * h * s / 2, a33 + m3 * h * b * c / 2],
                    [-m3 * r * h * s / 2, r * r * (m2 + m3), -m3 * r * h * s / 2],
                    [a33 + m3 * h * b * c / 2, -m3 * r * h * s / 2, a33]])
        sb, cb = sin(beta), cos(beta)
        sbp, cbp = sin(beta + phi), cos(beta + phi)
        Jv = matrix([[h * sb + b * sbp, r * cbp, h * sb],
                     [h * cb + b * cbp, -r * sbp, h * cb]])
        M = Jv * A ** -1 * Jv.T
        acc += M ** -1
    xx, xy, yy = acc[0, 0], acc[0, 1], acc[1, 1]
    m0, u = (xx + yy) / 2, (xx - yy) / 2
    rad = sqrt(u * u + xy * xy)
    return (m0 + rad) / (m0 - rad)


if __name__ == "__main__":
    thesis = dict(r=0.06, h=0.325, t=0.03, w=0.1, m1=1, m2=3, m3=50)
    for b in ("1e-8", "3.25e-7", "0.02"):
        for a in (10, 0):
            print(f"b={b} a={a} deg: {mp.nstr(kappa(mpf(b), a_deg=a, **thesis), 30)}")

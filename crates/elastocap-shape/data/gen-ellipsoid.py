#!/usr/bin/env python3
"""Reference values of the ellipsoid area, bending energy and Mooney-Rivlin/Gent energies.

Independent of the Rust code: mpmath at 50 digits, closed forms Eq. AEllipsoid and Eq. Fbend
evaluated with complex arithmetic (no hand-made continuation), and the area/bending integrals of
the Methods (area element and Helfrich integrand) by mpmath.quad as a second opinion.
Taylor coefficients about lambda = 1 by mpmath.taylor (high-precision numerical differentiation).

Run: .venv/bin/python crates/elastocap-shape/data/gen-ellipsoid.py > crates/elastocap-shape/data/ellipsoid-reference.json
"""
import json
import mpmath as mp

mp.mp.dps = 50

def area(L):
    L = mp.mpf(L)
    if L == 1:
        return 4 * mp.pi
    e = mp.sqrt(mp.mpc(1 - L ** -3))
    return mp.re(2 * mp.pi / L * (1 + L ** mp.mpf(1.5) / e * mp.asin(e)))

def bend(L):
    L = mp.mpf(L)
    if L == 1:
        return 8 * mp.pi
    s = mp.sqrt(mp.mpc(1 - L ** 3))
    return mp.re(2 * mp.pi / 3 * (2 / L ** 3 + 3 * L ** 3 * mp.atanh(s) / s + 7))

def area_quad(L):
    L = mp.mpf(L)
    q = lambda v: 1 / L ** 2 + L + (1 / L ** 2 - L) * mp.cos(2 * v)
    return 2 * mp.pi * mp.quad(lambda v: mp.sqrt(q(v)) * mp.sin(v) / mp.sqrt(2), [0, mp.pi / 2, mp.pi])

def bend_quad(L):
    L = mp.mpf(L)
    q = lambda v: 1 / L ** 2 + L + (1 / L ** 2 - L) * mp.cos(2 * v)
    f = lambda v: (3 + L ** 3 - (L ** 3 - 1) * mp.cos(2 * v)) ** 2 * mp.sin(v) / (2 * mp.sqrt(2) * L ** 2 * q(v) ** mp.mpf(2.5))
    return 4 * mp.pi * mp.quad(f, [0, mp.pi / 2, mp.pi])

def mr(L, alpha, kappa, gamma, lam0=1):
    L = mp.mpf(L)
    w = (1 - alpha) / 2 * (2 / L + L ** 2) + alpha / 2 * (1 / L ** 2 + 2 * L)
    S = lam0 * L
    return 4 * mp.pi / 3 * w + gamma * area(S) + kappa * bend(S)

def gent(L, beta, kappa, gamma, lam0=1):
    L = mp.mpf(L)
    x = 2 / L + L ** 2 - 3
    w = -mp.log(1 - beta * x) / (2 * beta) if beta != 0 else x / 2
    S = lam0 * L
    return 4 * mp.pi / 3 * w + gamma * area(S) + kappa * bend(S)

out = {"tolerance_note": "values exact to 40+ digits; compare at ~1e-13 relative", "geometry": [], "mooney_rivlin": [], "gent": [], "taylor": []}
for L in ["0.001", "0.01", "0.1", "0.5", "0.9", "0.999", "0.999999", "1", "1.000001", "1.001", "1.1", "2", "10", "100", "1000"]:
    a, b = area(L), bend(L)
    row = {"stretch": float(mp.mpf(L)), "area": float(a), "bending": float(b)}
    if mp.mpf("0.05") <= mp.mpf(L) <= 20:
        aq, bq = area_quad(L), bend_quad(L)
        assert abs(aq - a) < mp.mpf(10) ** -30 * a, (L, aq, a)
        assert abs(bq - b) < mp.mpf(10) ** -30 * b, (L, bq, b)
    out["geometry"].append(row)
for (L, al, ka, ga, l0) in [("0.3", 0.4, 0.3, -3.0, 1), ("1.7", 0.0, 0.0, -1.0, 1), ("2.5", 1.0, 0.1, -2.0, 1), ("0.8", 0.45, 0.3, -3.05, 1.2), ("1.3", 0.2, 0.5, -4.0, 0.7)]:
    out["mooney_rivlin"].append({"lambda": float(mp.mpf(L)), "alpha": al, "kappa_r": ka, "gamma_r": ga, "lambda0": l0, "energy": float(mr(L, al, ka, ga, l0))})
for (L, be, ka, ga, l0) in [("0.6", 0.5, 0.7, -5.0, 1), ("1.4", 0.2, 0.3, -2.0, 1), ("1.2", 2.0, 0.625, -5.0, 1.1)]:
    out["gent"].append({"lambda": float(mp.mpf(L)), "beta": be, "kappa_r": ka, "gamma_r": ga, "lambda0": l0, "energy": float(gent(L, be, ka, ga, l0))})
# Taylor coefficients in eps = lambda - 1 about lambda = 1, including lambda0 != 1 (the h term).
for (al, ka, ga, l0) in [(0.3, 0.2, -2.0, 1), (0.445714285714285714, 0.3, -3.05, 1.05), (0.1, 0.4, -1.0, 0.9)]:
    c = mp.taylor(lambda x: mr(x, al, ka, ga, l0), 1, 4)
    out["taylor"].append({"model": "mooney_rivlin", "alpha": al, "kappa_r": ka, "gamma_r": ga, "lambda0": l0, "coefficients": [float(v) for v in c]})
for (be, ka, ga, l0) in [(0.7, 0.625, -5.0, 1), (0.3, 0.2, -2.0, 1.1)]:
    c = mp.taylor(lambda x: gent(x, be, ka, ga, l0), 1, 4)
    out["taylor"].append({"model": "gent", "beta": be, "kappa_r": ka, "gamma_r": ga, "lambda0": l0, "coefficients": [float(v) for v in c]})
print(json.dumps(out, indent=1))

"""SciPy counterpart of the sphere bench: the Fig. 2b and Fig. 2c jobs.

Fig. 2b: thresholds of every l = 2..200 at 400 log-spaced kappa_R in [1e-4, 10] from the closed form
Gamma_c(l) = -2(2l^2+4l+3)/(l(l+2)(2l+1)) (NumPy, vectorised), argmax over l.
Fig. 2c: the s = 1 root of Eq. DispersionSphere AS PRINTED (scipy.special.spherical_jn/in) for three
gamma_R at kappa_R = 0.012 and l = 2..16, by scanning for the first sign change and scipy brentq;
unstable roots on the imaginary axis (F(i sigma)/i^(l+1) is real).

usage: python scipy_sphere.py
Prints JSON: {"fig2b_seconds", "fig2b_l": [...], "fig2c_seconds", "fig2c": [[gamma, l, re, im], ...]}.
"""
import json
import time

import numpy as np
from scipy.optimize import brentq
from scipy.special import spherical_in, spherical_jn

N, LMAX = 400, 200
KAPPA, FACTORS, LMAX_C = 0.012, [0.95, 1.0, 1.03], 16


def gamma_c(l):
    return -2.0 * (2 * l * l + 4 * l + 3) / (l * (l + 2) * (2 * l + 1))


def fig2b():
    k = 1e-4 * 1e5 ** ((np.arange(N) + 0.5) / N)
    l = np.arange(2, LMAX + 1, dtype=float)
    t = gamma_c(l)[None, :] - k[:, None] * (l * (l + 1))[None, :]
    i = np.argmax(t, axis=1)
    return (l[i].astype(int)).tolist(), t[np.arange(N), i]


def AB(l, G, w2):
    A = 2 + w2 - l**3 * G + 2 * l * (1 + G) - l**2 * (4 + G)
    B = w2 + l * (2 + G) * (2 - l - l**2)
    return A, B


def F_real(l, G, w):
    A, B = AB(l, G, w * w)
    return (w * A * spherical_jn(l, w) - 2 * B * spherical_jn(l + 1, w)) / w ** (l + 1)


def F_imag(l, G, s):
    A, B = AB(l, G, -s * s)
    return (s * A * spherical_in(l, s) - 2 * B * spherical_in(l + 1, s)) / s ** (l + 1)


def first_root(f, lo, hi, n):
    xs = np.linspace(lo, hi, n)
    v = f(xs)  # vectorised scan
    for a, b, fa, fb in zip(xs[:-1], xs[1:], v[:-1], v[1:]):
        if fa == 0:
            return a
        if np.sign(fa) != np.sign(fb):
            return brentq(lambda t: float(f(t)), a, b, xtol=1e-15, rtol=1e-15)
    return None


def fig2c():
    # threshold of the selected mode at KAPPA (closed form)
    ls = np.arange(2, LMAX + 1)
    t = np.array([gamma_c(l) - KAPPA * l * (l + 1) for l in ls])
    gc = t.max()
    out = []
    for f in FACTORS:
        g = gc * f
        for l in range(2, LMAX_C + 1):
            G = g + KAPPA * l * (l + 1)
            L = l * (l - 1) * (l + 2)
            s = first_root(lambda s: F_imag(l, G, s), 1e-6, 2 * np.sqrt(abs(G) * L) + 10, 400)
            if s is not None:
                out.append([g, l, 0.0, s])
                continue
            w = first_root(lambda w: F_real(l, G, w), 1e-6, 4 * l + 20, 2000)
            out.append([g, l, w if w is not None else float("nan"), 0.0])
    return out


def timed(f, reps):
    best = float("inf")
    for _ in range(reps):
        t0 = time.perf_counter()
        r = f()
        best = min(best, time.perf_counter() - t0)
    return r, best


(l2, _), t2b = timed(fig2b, 20)
c, t2c = timed(fig2c, 3)
print(json.dumps({"fig2b_seconds": t2b, "fig2b_l": l2, "fig2c_seconds": t2c, "fig2c": c}))

"""SciPy counterpart of the planar bench: the Fig. 2f curve set (5 values of kappa, N wavenumbers each)
from Eq. DispersionDimensionless solved for omega^2 by scipy.optimize.brentq on the relation as printed.

usage: python scipy_planar.py N
Prints JSON: {"seconds": per full curve set, "points": [[kappa, q, omega_re, omega_im], ...]}.
"""
import json
import sys
import time

import numpy as np
from scipy.optimize import brentq

KAPPAS = [0.1, 0.045, 1.0 / 27.0, 0.03, 0.02]
Q_MAX = 5.0


def F(w2, q, k):
    al = np.sqrt(q * q - w2)
    return w2 - 4 * q * q * al / (q + al) + q**3 - k * q**5


def curve_set(n):
    out = []
    for k in KAPPAS:
        for j in range(1, n + 1):
            q = Q_MAX * j / n
            hi = q * q * (1 - 1e-15)
            if F(hi, q, k) <= 0:  # leaky: no decaying root
                break
            lo = -q * q
            while F(lo, q, k) > 0:
                lo *= 4
            w2 = brentq(F, lo, hi, args=(q, k), xtol=1e-300, rtol=4 * np.finfo(float).eps)
            out.append([k, q, np.sqrt(max(w2, 0)), np.sqrt(max(-w2, 0))])
    return out


n = int(sys.argv[1]) if len(sys.argv) > 1 else 800
pts = curve_set(n)
reps, t0 = 0, time.perf_counter()
while time.perf_counter() - t0 < 1.0:
    curve_set(n)
    reps += 1
print(json.dumps({"seconds": (time.perf_counter() - t0) / reps, "points": pts}))

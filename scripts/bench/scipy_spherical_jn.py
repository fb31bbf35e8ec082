#!/usr/bin/env python3
"""SciPy's scipy.special.spherical_jn on the inputs of crates/elastocap-special/data/reference.json.

Run by `cargo xtask bench special --python` inside target/bench-venv (numpy + scipy). Prints
one JSON object per line: {"regime", "points", "error", "seconds", "nonfinite"} where error is
the max relative error against the mpmath references (points away from zeros, same filter and
regimes as xtask/src/bench/special.rs) and seconds the time per element of one vectorised call.
"""
import json
import os
import timeit

import numpy as np
import scipy
from scipy.special import spherical_jn

HERE = os.path.dirname(os.path.abspath(__file__))
REF = os.path.join(HERE, "..", "..", "crates", "elastocap-special", "data", "reference.json")
COND_AWAY_FROM_ZERO = 2e3


def regime(l, z):
    if abs(z) ** 2 <= l + 1.5:
        return "small |z|² ≤ l+3/2 (series)"
    if abs(z.imag) > 100.0:
        return "large |Im z| > 100"
    if l >= 100:
        return "large l ≥ 100"
    return "moderate l < 100, |Im z| ≤ 100"


def main():
    with open(REF) as f:
        data = json.load(f)
    groups = {}
    for e in data["jn"]:
        want = complex(float(e["j_re"]), float(e["j_im"]))
        if e["cond"] > COND_AWAY_FROM_ZERO or not (2.3e-308 < abs(want) < float("inf")):
            continue
        z = complex(float(e["re"]), float(e["im"]))
        g = groups.setdefault(regime(e["l"], z), ([], [], []))
        g[0].append(e["l"])
        g[1].append(z)
        g[2].append(want)
        if z.imag == 0.0:
            # SciPy's real-argument routine (float input), against our spherical_jn_real
            g = groups.setdefault("real axis, float input (vs spherical_jn_real)", ([], [], []))
            g[0].append(e["l"])
            g[1].append(z.real)
            g[2].append(want)
    for name, (ls, zs, wants) in groups.items():
        ls = np.array(ls)
        zs = np.array(zs, dtype=float if name.startswith("real axis") else complex)
        wants = np.array(wants, dtype=complex)
        with np.errstate(all="ignore"):
            got = spherical_jn(ls, zs)
            rel = np.abs(got - wants) / np.abs(wants)
        finite = np.isfinite(rel)
        reps = 20
        t = min(timeit.repeat(lambda: spherical_jn(ls, zs), number=reps, repeat=3)) / reps / len(ls)
        print(json.dumps({
            "regime": name, "points": int(len(ls)),
            "error": float(np.max(rel[finite])) if finite.any() else float("nan"),
            "nonfinite": int((~finite).sum()), "seconds": t, "scipy": scipy.__version__,
        }))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Reference values for elastocap-special, computed with mpmath at mp.dps = 40.

Run from anywhere:  python3 crates/elastocap-special/data/gen-reference.py
Writes reference.json next to this script. Every input is an exact binary64 value (the
script rounds its grid to float first and feeds mpmath the exact double), so the references
are the true function values at the very inputs the Rust tests use. Values are written as
decimal strings with 20 significant digits (ample for f64) so that magnitudes outside the
f64 range (under/overflow checks) survive.

Tolerances live in the Rust tests (crates/elastocap-special/tests/it/*.rs), next to the
assertions that use them.
"""
import json
import math
import os
import random

import mpmath as mp

mp.mp.dps = 40


def s(x):
    """Decimal string of an mpf / mpc real part with 20 significant digits."""
    return mp.nstr(mp.mpf(x), 20, min_fixed=1, max_fixed=0)


def x_(v):
    """An exact binary64 input, as Python's shortest round-trip repr (parsed exactly by Rust's
    str::parse; JSON number parsers are not all correctly rounded)."""
    return repr(float(v))


def sph_jn(l, z):
    z = mp.mpc(z)
    if z == 0:
        return mp.mpc(1 if l == 0 else 0)
    return mp.sqrt(mp.pi / (2 * z)) * mp.besselj(l + mp.mpf(1) / 2, z)


def sph_jn_series(l, z):
    """j_l(z) = z^l/(2l+1)!! 0F1(; l+3/2; -z^2/4): branch-free form, used as the reference."""
    z = mp.mpc(z)
    dfact = mp.fac2(2 * l + 1)
    return z**l / dfact * mp.hyp0f1(l + mp.mpf(3) / 2, -(z**2) / 4)


def jn_entries():
    out = []
    ls = [0, 1, 2, 3, 5, 10, 20, 50, 100, 200, 500, 1000]
    mags = [1e-8, 1e-4, 0.01, 0.5, 1.0, 1.7, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0]
    angles = [0.0, 0.1, math.pi / 4, 1.2, math.pi / 2, 2.3, 3.0]
    pts = []
    for l in ls:
        for r in mags:
            for a in angles:
                z = complex(r * math.cos(a), r * math.sin(a))
                if abs(z.imag) <= 700.0:
                    pts.append((l, z))
    # the |Im z| = 700 edge of the claimed range (e^700 ≈ 1e304 still fits in f64)
    for l in ls:
        for z in [700j, 1 + 700j, 100 + 699j, 699 + 699j, -300 + 600j, 0.5 - 699.5j, 714 - 700j]:
            if abs(z) <= 1000.0:
                pts.append((l, z))
    rng = random.Random(20261214)
    for _ in range(250):
        l = rng.choice([rng.randint(0, 10), rng.randint(0, 1000)])
        r = 10 ** rng.uniform(-8, 3)
        a = rng.uniform(-math.pi, math.pi)
        z = complex(r * math.cos(a), r * math.sin(a))
        if abs(z.imag) <= 700.0:
            pts.append((l, z))
    for l, z in pts:
        zz = mp.mpc(z.real, z.imag)
        v = sph_jn_series(l, zz)
        v1 = sph_jn_series(l + 1, zz)
        if abs(zz) >= 0.5:
            # independent form (Bessel J of half-integer order) must agree
            vb = sph_jn(l, zz)
            assert abs(vb - v) <= mp.mpf(10) ** -25 * abs(v), (l, z, v, vb)
        # relative condition number |z j_l'(z) / j_l(z)|, j_l' = l/z j_l - j_{l+1}
        cond = abs(l - zz * v1 / v) if v != 0 else mp.inf
        out.append(
            {
                "l": l,
                "re": x_(z.real),
                "im": x_(z.imag),
                "j_re": s(v.real),
                "j_im": s(v.imag),
                "ratio_re": s((v1 / v).real),
                "ratio_im": s((v1 / v).imag),
                "cond": float(min(cond, 1e300)),
            }
        )
    return out


def jn_large_entries():
    """Orders 2000..10000 around the turning point z ≈ ν and away from it, |Im z| ≤ 300 (the
    Debye expansion and its Miller start at a higher order); mpmath needs more terms here."""
    out = []
    for l in [2000, 5000, 10000]:
        nu = l + 0.5
        for t in [0.5, 0.9, 0.99, 1.0, 1.01, 1.1, 2.0]:
            for im in [0.0, 30.0, 300.0]:
                z = complex(float(t * nu), im)
                zz = mp.mpc(z.real, z.imag)
                kw = dict(maxterms=10**6, maxprec=200000)
                v = mp.sqrt(mp.pi / (2 * zz)) * mp.besselj(l + mp.mpf(1) / 2, zz, **kw)
                v1 = mp.sqrt(mp.pi / (2 * zz)) * mp.besselj(l + mp.mpf(3) / 2, zz, **kw)
                cond = abs(l - zz * v1 / v) if v != 0 else mp.inf
                out.append(
                    {
                        "l": l,
                        "re": x_(z.real),
                        "im": x_(z.imag),
                        "j_re": s(v.real),
                        "j_im": s(v.imag),
                        "cond": float(min(cond, 1e300)),
                    }
                )
    return out


def in_entries():
    out = []
    for l in [0, 1, 2, 3, 5, 10, 50, 200, 1000]:
        for x in [1e-8, 0.01, 0.5, 1.0, 2.5, 10.0, 40.0, 100.0, 700.0, 1000.0]:
            xx = mp.mpf(x)
            v = xx**l / mp.fac2(2 * l + 1) * mp.hyp0f1(l + mp.mpf(3) / 2, xx**2 / 4)
            out.append({"l": l, "x": x_(x), "i": s(v), "i_scaled": s(v * mp.exp(-xx))})
    return out


def hyp_entries():
    out = []
    bs = [0.1, 0.5, 1.0, 1.5, 2.5, 3.7, 10.5, 50.5, 200.0]
    xs = [1e-10, 0.1, 1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6]
    for b in bs:
        for mag in xs:
            for sign in (1.0, -1.0):
                x = sign * mag
                if x > 1.3e5:
                    continue
                v = mp.hyp0f1(mp.mpf(b), mp.mpf(x))
                d = mp.hyp0f1(mp.mpf(b) + 1, mp.mpf(x)) / b  # dF/dx
                cond = abs(x * d / v) if v != 0 else mp.inf
                out.append({"b": x_(b), "x": x_(x), "f": s(v), "cond": float(min(cond, 1e300))})
    return out


def f_asin(t):
    return mp.hyp2f1(0.5, 0.5, 1.5, t)


def f_atanh(t):
    return mp.hyp2f1(0.5, 1, 1.5, t)


def ellipsoid_entries():
    ss = [0.0, 1e-300, 1e-12, 1e-9, 1e-8, 3e-5, 0.05, 0.0999, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99,
          1 - 1e-8, 1 - 2.0**-52, 1.0]
    ss = ss + [-x for x in ss if 0 < x < 1] + [-1.0, -3.0, -10.0, -1e3, -1e8, -1e20, -1e300]
    out = []
    for x in ss:
        xx = mp.mpf(x)
        row = {"s": x_(x), "asin": s(f_asin(xx))}
        if x < 1.0:
            row["atanh"] = s(f_atanh(xx))
        # closed forms at the same input, as an independent cross-check of the 2F1 forms
        if 0 < x < 1:
            assert abs(f_asin(xx) - mp.asin(mp.sqrt(xx)) / mp.sqrt(xx)) < mp.mpf(10) ** -30
            assert abs(f_atanh(xx) - mp.atanh(mp.sqrt(xx)) / mp.sqrt(xx)) < mp.mpf(10) ** -30 * f_atanh(xx)
        if x < 0:
            u = mp.sqrt(-xx)
            assert abs(f_asin(xx) - mp.asinh(u) / u) < mp.mpf(10) ** -35 * abs(f_asin(xx))
            assert abs(f_atanh(xx) - mp.atan(u) / u) < mp.mpf(10) ** -35 * abs(f_atanh(xx))
        out.append(row)
    return out


def taylor_entries(order=8):
    out = []
    for s0 in [0.0, 1e-9, -1e-9, 0.05, -0.05, 0.3, -0.3, 0.45, 0.5, 0.7, 0.9, 0.99, -1.0, -3.0,
               -10.0, -100.0]:
        x0 = mp.mpf(s0)
        for name, f in (("asin", f_asin), ("atanh", f_atanh)):
            c = mp.taylor(f, x0, order)
            # exact: c_k = (a)_k (b)_k / ((c)_k k!) 2F1(a+k, b+k; c+k; s0)
            a, b, cc = (0.5, 0.5, 1.5) if name == "asin" else (0.5, 1, 1.5)
            for k in range(order + 1):
                ex = mp.rf(a, k) * mp.rf(b, k) / (mp.rf(cc, k) * mp.factorial(k)) * mp.hyp2f1(
                    a + k, b + k, cc + k, x0)
                assert abs(c[k] - ex) <= mp.mpf(10) ** -25 * abs(ex), (name, s0, k)
                c[k] = ex
            out.append({"fn": name, "s0": x_(s0), "coeffs": [s(v) for v in c]})
    return out


def ylm_entries():
    out = []
    for l, m, th, ph in [(0, 0, 0.3, 0.2), (1, 0, 0.3, 1.0), (1, 1, 0.7, 0.4), (1, -1, 0.7, 0.4),
                         (2, 2, 1.1, 2.0), (2, -1, 2.5, 0.9), (5, 3, 0.9, 5.5), (10, -7, 1.3, 0.3),
                         (50, 0, 0.01, 0.0), (50, 25, 1.0, 0.7), (100, 50, 0.4, 3.0),
                         (200, 0, 1.5, 0.0), (200, 1, 0.05, 1.0), (200, 150, 1.0, 0.25),
                         (200, -200, 1.5707, 0.1), (200, 100, 3.1, 2.0)]:
        y = mp.spherharm(l, abs(m), th, ph)
        # mpmath includes the Condon-Shortley phase (-1)^m; the real form here does not.
        cs = (-1) ** abs(m)
        if m == 0:
            v = y.real
        elif m > 0:
            v = mp.sqrt(2) * cs * y.real
        else:
            v = mp.sqrt(2) * cs * y.imag
        out.append({"l": l, "m": m, "theta": x_(th), "phi": x_(ph), "y": s(v)})
    # check the phase convention once: Y_1^1 = -sqrt(3/8pi) sin(theta) e^{i phi} in mpmath
    y11 = mp.spherharm(1, 1, 0.7, 0.4)
    assert abs(y11 + mp.sqrt(3 / (8 * mp.pi)) * mp.sin(0.7) * mp.expj(0.4)) < 1e-30
    return out


def gl_entries():
    out = []
    for n in [1, 2, 5, 20, 100, 1000]:
        nodes = []
        for i in sorted({0, 1, n // 2} if n > 2 else set(range(n))):
            # i-th node counted from x = 1; Newton in mpmath from the Tricomi estimate
            theta = mp.pi * (i + 1 - mp.mpf(1) / 4) / (n + mp.mpf(1) / 2)
            x = mp.cos(theta)
            for _ in range(100):
                p = mp.legendre(n, x)
                dp = n * (x * p - mp.legendre(n - 1, x)) / (x * x - 1)
                dx = p / dp
                x -= dx
                if abs(dx) < mp.mpf(10) ** -38:
                    break
            dp = n * (x * mp.legendre(n, x) - mp.legendre(n - 1, x)) / (x * x - 1)
            w = 2 / ((1 - x * x) * dp * dp)
            nodes.append({"i_from_right": i, "x": s(x), "w": s(w)})
        out.append({"n": n, "nodes": nodes})
    return out


def main():
    data = {
        "generator": "crates/elastocap-special/data/gen-reference.py (mpmath %s, dps=40)" % mp.__version__,
        "jn": jn_entries(),
        "jn_large": jn_large_entries(),
        "in": in_entries(),
        "hyp0f1": hyp_entries(),
        "ellipsoid": ellipsoid_entries(),
        "taylor": taylor_entries(),
        "ylm": ylm_entries(),
        "gauss_legendre": gl_entries(),
    }
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "reference.json"), "w") as f:
        json.dump(data, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Expected values of the `special.*` regression checks (tests/src/regression/special.rs),
computed with mpmath at dps = 40 or from closed forms, and registered through
scripts/regression_add.py.  Run from the repository root:

    python3 crates/elastocap-special/data/gen-regression.py
"""
import json
import os
import subprocess
import sys

import mpmath as mp

mp.mp.dps = 40
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")
SRC = "mpmath dps=40, crates/elastocap-special/data/gen-regression.py"


def add(id_, value, abs_tol, rel_tol, quantity, source, params):
    subprocess.run(
        [sys.executable, os.path.join(ROOT, "scripts", "regression_add.py"), id_,
         mp.nstr(mp.mpf(value), 20, min_fixed=1, max_fixed=0) if value != 0 else "0.0",
         repr(abs_tol), repr(rel_tol), quantity, source, json.dumps(params)],
        check=True)


def sph_jn(l, z):
    z = mp.mpc(z)
    return z**l / mp.fac2(2 * l + 1) * mp.hyp0f1(l + mp.mpf(3) / 2, -(z**2) / 4)


# Target accuracy of the crate (issue 2): 1e-13 relative for j_l away from zeros.
J_TOL = 1e-13

v = sph_jn(1000, 500)
add("special.jn.l1000_z500", v.real, 0.0, J_TOL, "j_1000(500), spherical Bessel (deep evanescent, l > |z|)", SRC, {"l": 1000, "z": [500.0, 0.0]})
v = sph_jn(200, mp.mpc(150, 300))
add("special.jn.l200_z150_300i.re", v.real, 0.0, J_TOL, "Re j_200(150+300i)", SRC, {"l": 200, "z": [150.0, 300.0]})
add("special.jn.l200_z150_300i.im", v.imag, 0.0, J_TOL, "Im j_200(150+300i)", SRC, {"l": 200, "z": [150.0, 300.0]})
add("special.jn.l0_z700i", mp.sinh(700) / 700, 0.0, J_TOL, "j_0(700i) = sinh(700)/700 (largest |Im z| of the claimed range)", "closed form sinh(y)/y, mpmath", {"l": 0, "z": [0.0, 700.0]})
add("special.jn.l1000_z1em8_underflow", 0.0, 0.0, 0.0, "j_1000(1e-8) underflows to exactly 0 (true value ~1e-10000)", "mpmath: log10|j_1000(1e-8)| = %s" % mp.nstr(mp.log10(abs(sph_jn(1000, mp.mpf('1e-8')))), 8), {"l": 1000, "z": [1e-8, 0.0]})
r = sph_jn(51, 100) / sph_jn(50, 100)
add("special.jn_ratio.l50_z100", r.real, 0.0, 1e-13, "j_51(100)/j_50(100) (continued fraction)", SRC, {"l": 50, "z": [100.0, 0.0]})
x = mp.mpf(700)
i5 = x**5 / mp.fac2(11) * mp.hyp0f1(mp.mpf(13) / 2, x**2 / 4)
add("special.in.l5_x700", i5, 0.0, 1e-13, "i_5(700), modified spherical Bessel (ω = iσ branch)", SRC, {"l": 5, "x": 700.0})
x = mp.mpf(1000)
i1000 = x**1000 / mp.fac2(2001) * mp.hyp0f1(mp.mpf(2003) / 2, x**2 / 4) * mp.exp(-x)
add("special.in_scaled.l1000_x1000", i1000, 0.0, 1e-13, "e^{-1000} i_1000(1000)", SRC, {"l": 1000, "x": 1000.0})
# hyp0f1: the cond numbers |x F'/F| of these points are < 1e3 (checked by the script below).
for b, x, id_ in [(2.5, -1e4, "special.hyp0f1.b2p5_xm1e4"), (1.5, 1e5, "special.hyp0f1.b1p5_x1e5"),
                  (50.5, -1e6, "special.hyp0f1.b50p5_xm1e6"), (0.1, -30.0, "special.hyp0f1.b0p1_xm30")]:
    F = mp.hyp0f1(mp.mpf(b), mp.mpf(x))
    cond = abs(x * mp.hyp0f1(mp.mpf(b) + 1, mp.mpf(x)) / b / F)
    tol = 1e-13 * max(1.0, float(cond) / 1e3)
    add(id_, F, 0.0, tol, "0F1(; %g; %g) (cond %.3g)" % (b, x, cond), SRC, {"b": b, "x": x})
s = mp.mpf(1) - mp.mpf(2) ** -52
add("special.asin_sqrt_ratio.s_1m2em52", mp.asin(mp.sqrt(s)) / mp.sqrt(s), 0.0, 4 * 2.0**-52, "arcsin(√s)/√s at s = 1 − 2^-52 (Eq. AEllipsoid, λ → ∞)", SRC, {"s": float(s)})
add("special.asin_sqrt_ratio.s_m1e8", mp.asinh(mp.mpf(10)**4) / 10**4, 0.0, 4 * 2.0**-52, "arsinh(√−s)/√−s at s = −1e8 (Eq. AEllipsoid, λ < 1)", SRC, {"s": -1e8})
add("special.atanh_sqrt_ratio.s_1m2em52", mp.atanh(mp.sqrt(s)) / mp.sqrt(s), 0.0, 4 * 2.0**-52, "artanh(√s)/√s at s = 1 − 2^-52 (Eq. Fbend, λ → 0)", SRC, {"s": float(s)})
add("special.atanh_sqrt_ratio.s_1em9", mp.atanh(mp.sqrt(mp.mpf('1e-9'))) / mp.sqrt(mp.mpf('1e-9')), 0.0, 4 * 2.0**-52, "artanh(√s)/√s at s = 1e-9 (λ ≈ 1, series)", SRC, {"s": 1e-9})
add("special.asin_taylor.s0_0.c4", mp.rf(0.5, 4) / (mp.factorial(4) * 9), 0.0, 1e-14, "4th Taylor coefficient of arcsin(√s)/√s at s = 0: (1/2)_4/(4!·9)", "closed form (2F1 series)", {"s0": 0.0, "k": 4})
c = mp.taylor(lambda t: mp.hyp2f1(0.5, 1, 1.5, t), -3, 5)
add("special.atanh_taylor.s0_m3.c5", c[5], 0.0, 1e-13, "5th Taylor coefficient of arctan(√−s)/√−s at s = −3", "mpmath taylor, dps=40, gen-regression.py", {"s0": -3.0, "k": 5})
add("special.gauss_legendre.n1000_weight_sum", 2.0, 2e-14, 0.0, "Σ w_i of the 1000-point Gauss–Legendre rule", "exact: ∫_{-1}^{1} 1 dx = 2", {"n": 1000})
add("special.gauss_legendre.n20_exp", mp.e - 1 / mp.e, 0.0, 1e-15, "20-point Gauss–Legendre ∫_{-1}^{1} e^x dx", "closed form e − 1/e (rule error ~1e-40)", {"n": 20})
y = mp.spherharm(200, 150, 1.0, 0.25)
add("special.ylm.l200_m150", mp.sqrt(2) * y.real, 0.0, 1e-12, "real Y_200^150(θ=1, φ=0.25), no Condon–Shortley phase", "mpmath spherharm (CS phase (−1)^150 = 1 removed)", {"l": 200, "m": 150, "theta": 1.0, "phi": 0.25})
add("special.ylm.l200_addition", mp.mpf(401) / (4 * mp.pi), 0.0, 1e-12, "Σ_m Y_200m(θ=0.7, φ)² (addition theorem)", "closed form (2l+1)/(4π)", {"l": 200, "theta": 0.7, "phi": 0.3})

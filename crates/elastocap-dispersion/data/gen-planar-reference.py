"""High-precision references for the planar half-space (mpmath, 40 digits).

Independent of the Rust code's method: everything here works on Eq. DispersionDimensionless as
printed (with alpha = sqrt(q^2 - omega^2)), solved for omega^2 by mpmath.findroot, and on derivatives
taken by mpmath.diff (numerical, at high precision) - not on the cubic in alpha/q and not by implicit
differentiation. Writes planar-reference.json (values as decimal strings, 30 significant digits).
Run: python3 gen-planar-reference.py
"""
import json
import mpmath as mp

mp.mp.dps = 40


def F(q, w2, k, s=-1):
    """Eq. DispersionDimensionless, sgn(gamma) = s."""
    al = mp.sqrt(q * q - w2)
    return w2 - 4 * q * q * al / (q + al) - s * q**3 - k * q**5


def omega2(q, k, s=-1, guess=None):
    """omega^2 of the decaying root (w2 < q^2), by the secant method from a Rayleigh-like guess."""
    if guess is None:
        guess = mp.mpf("0.9") * q * q * 0.5
    return mp.findroot(lambda w2: F(q, w2, k, s), guess, tol=mp.mpf(10) ** (-36))


def bisect(f, a, b, n=140):
    fa = f(a)
    for _ in range(n):
        c = (a + b) / 2
        fc = f(c)
        if (fc > 0) == (fa > 0):
            a, fa = c, fc
        else:
            b = c
    return (a + b) / 2


def omega2_bracket(q, k, s=-1):
    """Robust omega^2 by bisection on (w_lo, q^2): F(q^2^-) > 0 inside the non-leaky range."""
    hi = q * q * (1 - mp.mpf(10) ** (-30))
    lo = -q * q
    while F(q, lo, k, s) > 0:
        lo *= 4
    w = bisect(lambda w2: F(q, w2, k, s), lo, hi, n=60)
    return mp.findroot(lambda w2: F(q, w2, k, s), w, tol=mp.mpf(10) ** (-36))


def dw2dq(q, k):
    return mp.diff(lambda x: omega2_bracket(x, k), q)


out = {}

# 1. critical point: static root (w2 = 0) of Eq. DispersionDimensionless that is double in q
static = lambda q, k: F(q, 0, k)
qs, ks = mp.findroot([lambda q, k: static(q, k), lambda q, k: mp.diff(lambda x: static(x, k), q)], (2.9, 0.036))
out["q_star"] = qs
out["kappa_star"] = ks

# 2. Rayleigh speed ratio: root in (0,1) of x^3 - 8x^2 + 24x - 16 (x = xi^2, Landau & Lifshitz Sec. 24)
x = mp.findroot(lambda x: x**3 - 8 * x**2 + 24 * x - 16, 0.9)
out["rayleigh_xi"] = mp.sqrt(x)

# 3. negative group velocity: onset (kappa = 0) and tip (d omega^2/dq = d^2 omega^2/dq^2 = 0)
out["ngv_q_onset"] = mp.findroot(lambda q: dw2dq(q, 0), 1.38)
mp.mp.dps = 30  # nested numerical differentiation: 30 digits leave ~15 good ones
qt, kt = mp.findroot(
    [lambda q, k: dw2dq(q, k), lambda q, k: mp.diff(lambda x: dw2dq(x, k), q)], (mp.mpf("2.05"), mp.mpf("0.049"))
)
out["ngv_q_at_kappa_max"] = qt
out["ngv_kappa_max"] = kt
mp.mp.dps = 40

# 4. sample roots of Eq. DispersionDimensionless (active and passive)
out["omega_q1_k0.1"] = mp.sqrt(omega2_bracket(mp.mpf(1), mp.mpf("0.1")))
out["sigma_q2.5_k0.01"] = mp.sqrt(-omega2_bracket(mp.mpf("2.5"), mp.mpf("0.01")))
out["omega_passive_q0.5_k0.2"] = mp.sqrt(omega2_bracket(mp.mpf("0.5"), mp.mpf("0.2"), s=1))

# group velocities d omega/dq (numerical derivative of the root)
out["vg_q1_k0.1"] = mp.diff(lambda q: mp.sqrt(omega2_bracket(q, mp.mpf("0.1"))), 1)
out["vg_q2.2_k0.045"] = mp.diff(lambda q: mp.sqrt(omega2_bracket(q, mp.mpf("0.045"))), mp.mpf("2.2"))

# 5. leaky cutoff at kappa = 1 (active): phase speed = shear speed, F(q, q^2) = 0
out["cutoff_k1"] = mp.findroot(lambda q: F(q, q * q, 1), 1.3)

# 6. bulk dispersion: coefficient of gamma q^3 at large q: d(omega^2/q^2)/dp at p = 0, with p the surface
#    term of Eq. DispersionDimensionless divided by q^2 (q = 1, kappa = p + 1 with s = -1)
out["bulk_gamma_coefficient"] = mp.diff(lambda p: omega2_bracket(mp.mpf(1), p + 1), 0)

json.dump({k: mp.nstr(mp.re(v), 30) for k, v in out.items()}, open("planar-reference.json", "w"), indent=1)
for k, v in out.items():
    print(k, mp.nstr(mp.re(v), 25))

#!/usr/bin/env python3
"""Reference values of the regression checks added for the claims table (docs/results.md).

Independent of the Rust code: exact rationals (fractions) for the sphere's static thresholds and
mpmath (40 digits) for roots and logarithms. Run: python3 tests/data/gen-claims-reference.py

Sphere: the static threshold of mode l of Eq. DispersionSphere (derived by sympy in
crates/elastocap-dispersion/data/gen-sphere-reference.py and docs/paper-corrections.md) is
  gamma_c(l, kappa) = Gamma_c(l) - kappa l(l+1),  Gamma_c(l) = -2(2l^2+4l+3)/(l(l+2)(2l+1)).
The first unstable mode at kappa is the l with the largest gamma_c. As kappa -> 0 the sphere tends
to the half-space: |gamma_c| -> 3 kappa^(1/3) (Fig. 2d: gamma_R ~ kappa_R^(1/3), with the 3 of
|gamma*| = 3 (kappa mu^2)^(1/3)), l* |gamma_c| -> q* = 3 and l* kappa^(1/3) -> q* l_kappa = 1.
"""
from fractions import Fraction as F
import mpmath as mp

mp.mp.dps = 40


def gamma_c(l, kappa):
    return F(-2 * (2 * l * l + 4 * l + 3), l * (l + 2) * (2 * l + 1)) - kappa * l * (l + 1)


def sphere_planar_limit(kappa_float):
    kappa = F(kappa_float)  # the exact binary value of the double the Rust check uses
    guess = int(round(kappa_float ** (-1.0 / 3.0)))
    ls = range(max(2, guess // 2), 2 * guess + 10)
    l = max(ls, key=lambda l: gamma_c(l, kappa))
    g = -gamma_c(l, kappa)
    k = mp.mpf(kappa.numerator) / kappa.denominator
    gm = mp.mpf(g.numerator) / g.denominator
    return l, gm / mp.cbrt(k), l * gm, l * mp.cbrt(k)


l, a, b, c = sphere_planar_limit(2e-9)
print(f"kappa_R = 2e-9: l* = {l}")
print(f"sphere.planar_limit.gamma_over_kappa_cube_root = {mp.nstr(a, 20)}")
print(f"sphere.planar_limit.q_star = {mp.nstr(b, 20)}")
print(f"sphere.planar_limit.q_l_kappa = {mp.nstr(c, 20)}")

# Planar: q* l_kappa = q~* (kappa~*)^(1/3) with Eq. qkcrit (3, 1/27).
print(f"planar.q_star_l_kappa = {mp.nstr(3 * mp.cbrt(mp.mpf(1) / 27), 20)}")

# Methods, Numerical Methods: mu ~ k_m/a^3 and kappa = kappa_m/(2 sqrt 3).
print(f"springs.mu_estimate = {mp.nstr(mp.mpf('0.013') / mp.mpf('0.2') ** 3, 20)}")
print(f"springs.kappa_estimate = {mp.nstr(mp.mpf('2.5') / (2 * mp.sqrt(3)), 20)}")

# Cone (Methods, Feature sharpening), paper's energy: lambda(z) = [x + sqrt(1+x^2)]^(2/3),
# x = a/z, a = l_gamma/(4 theta). Secant log slopes over z in [1e-8, 1e-6] a near the tip.
def lam(x):
    return (x + mp.sqrt(1 + x * x)) ** (mp.mpf(2) / 3)


theta, lg = mp.mpf('0.1'), mp.mpf(1)
a = lg / (4 * theta)
z1, z2 = mp.mpf('1e-8') * a, mp.mpf('1e-6') * a
R = lambda z: theta * z / mp.sqrt(lam(a / z))
Z = lambda z: mp.quad(lambda t: lam(a / t), [0, z])
print(f"shape.cone.radius_exponent = {mp.nstr(mp.log(R(z2) / R(z1)) / mp.log(z2 / z1), 20)}")
print(f"shape.cone.height_exponent = {mp.nstr(mp.log(Z(z2) / Z(z1)) / mp.log(z2 / z1), 20)}")

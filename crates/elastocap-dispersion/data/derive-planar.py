"""Symbolic derivation of the planar half-space dispersion relations (sympy).

Checks, independently of the Rust code:
  1. the boundary-condition matrix of Eq. Compressible, from sigma_zz = gamma h'' - kappa h'''' and
     sigma_xz = 0 at z = 0 (the paper prints sigma_xx and d/dz; see docs/paper-corrections.md);
  2. its determinant in the limit M -> oo reduces to Eq. Dispersion (and the printed Eq. Incompressible
     does not);
  3. with omega^2 = q^2 - alpha^2 (units of Eq. nondim1) Eq. DispersionDimensionless becomes the cubic
     a^3 + a^2 + (3 + p) a + (p - 1) = 0, a = alpha/q, p = sgn(gamma) q + kappa q^3;
  4. the large-q asymptote of Eq. DispersionBulkDispersion: the coefficient of gamma q^3.
Run: python3 derive-planar.py   (prints each result; asserts the identities)
"""
import sympy as sp

x, z, t = sp.symbols("x z t", real=True)
q, w, mu, M, rho, gam, kap = sp.symbols("q omega mu M rho gamma kappa", positive=True)
aL, aT, AL, AT = sp.symbols("alpha_L alpha_T A_L A_T")

phase = sp.exp(sp.I * (q * x - w * t))
ux = (AL * q * sp.exp(aL * z) + AT * sp.I * aT * sp.exp(aT * z)) * phase
uz = (-AL * sp.I * aL * sp.exp(aL * z) + AT * q * sp.exp(aT * z)) * phase
lam = M - 2 * mu
div = sp.diff(ux, x) + sp.diff(uz, z)
szz = lam * div + 2 * mu * sp.diff(uz, z)
sxz = mu * (sp.diff(ux, z) + sp.diff(uz, x))
# bulk equations hold when alpha_T^2 = q^2 - rho w^2/mu, alpha_L^2 = q^2 - rho w^2/M
bulk_x = rho * sp.diff(ux, t, 2) - (sp.diff(lam * div + 2 * mu * sp.diff(ux, x), x) + sp.diff(sxz, z))
subsT = {aT: sp.sqrt(q**2 - rho * w**2 / mu), aL: sp.sqrt(q**2 - rho * w**2 / M)}
assert sp.simplify((bulk_x / phase).subs(subsT)) == 0

bc1 = (szz - (gam * sp.diff(uz, x, 2) - kap * sp.diff(uz, x, 4))).subs(z, 0) / phase
bc2 = sxz.subs(z, 0) / phase
Mat = sp.Matrix([[sp.expand(bc1).coeff(AL), sp.expand(bc1).coeff(AT)],
                 [sp.expand(bc2).coeff(AL), sp.expand(bc2).coeff(AT)]])
print("corrected Eq. Compressible matrix (rows: sigma_zz condition, sigma_xz condition / mu):")
Mat[1, :] = Mat[1, :] / mu
sp.pprint(sp.simplify(Mat))

# (1,1) entry with alpha_L^2 = q^2 - rho w^2/M: M(q^2 - alpha_L^2) -> rho w^2
e11 = sp.simplify(Mat[0, 0].subs(aL, sp.sqrt(q**2 - rho * w**2 / M)))
print("(1,1) entry with alpha_L eliminated:", sp.factor(e11))

D = sp.expand(Mat.det())
# normalise: alpha_T = q a, alpha_L = q sL, rho w^2 = mu q^2 (1 - a^2), M = m mu, gamma q^2 + kappa q^4 = mu q p
a, p, sL, m = sp.symbols("a p s_L m")
Dn = sp.expand(sp.simplify(D.subs({aT: q * a, aL: q * sL, M: m * mu}).subs(gam, mu * p / q - kap * q**2) / (mu * q**4)))
Dn = sp.expand(Dn.subs(w, sp.sqrt(mu * q**2 * (1 - a**2) / rho)))
target = (1 + a**2) ** 2 - 4 * a * sL - p * sL * (1 - a**2)
print("compressible determinant / (mu q^4) =", sp.factor(Dn))
# alpha_L^2 = q^2 - rho w^2/M  <=>  m s_L^2 = m - 1 + a^2
assert sp.expand((Dn - target).subs(sL, sp.sqrt(1 - (1 - a**2) / m))) == 0
print("  = (1 + a^2)^2 - 4 a s_L - p s_L (1 - a^2),  s_L^2 = 1 - (1 - a^2)/m")
cubic = a**3 + a**2 + (3 + p) * a + (p - 1)
# incompressible limit s_L -> 1: the determinant is (a - 1) times the cubic: a trivial static factor
assert sp.expand(target.subs(sL, 1) - (a - 1) * cubic) == 0
print("M -> oo: determinant = (a - 1)(a^3 + a^2 + (3 + p) a + p - 1)  [trivial factor a = 1, i.e. omega = 0]")

# the printed Eq. Incompressible ((1,1) without +rho w^2): its determinant is not (a - 1) * cubic
P = (gam + kap * q**2) * q**3
printed = sp.Matrix([[-sp.I * (2 * mu * q**2 + P), 2 * mu * q * aT + P], [2 * q**2, sp.I * (aT**2 + q**2)]])
Dp = sp.expand(sp.simplify(printed.det().subs(aT, q * a).subs(gam, mu * p / q - kap * q**2) / (mu * q**4)))
print("printed Eq. Incompressible det / (mu q^4) =", sp.factor(Dp), " (root a = (2-p)/(2+p): omega = 0 at p = 0, no Rayleigh wave)")
assert sp.expand(Dp + (a - 1) * cubic) != 0

# reduced compressible relation with the trivial factor w = omega^2/(c_T q)^2 divided out
W = sp.symbols("W")
aa, ss = sp.sqrt(1 - W), sp.sqrt(1 - W / m)
red = W - 4 + 4 * (1 + (1 - W) / m) / (1 + aa * ss) - p * ss
full = (2 - W) ** 2 - 4 * aa * ss - p * W * ss
for Wv, mv, pv in [(0.3, 5.0, -0.7), (-2.0, 1.7, -3.0), (0.9, 40.0, 0.2)]:
    lhs = full.subs({W: Wv, m: mv, p: pv})
    rhs = (Wv * red).subs({W: Wv, m: mv, p: pv})
    assert abs(sp.N(lhs - rhs)) < 1e-12
print("reduced: W - 4 + 4(1 + (1 - W)/m)/(1 + a s_L) - p s_L = 0;  at W = 0: p = -2(1 - 1/m)")

# cubic of point 3
rel = (1 - a**2) - 4 * a / (1 + a) - p  # Eq. DispersionDimensionless divided by q^2, omega^2 = q^2(1 - a^2)
cubic = sp.expand(sp.cancel(-rel * (1 + a)))
print("cubic:", cubic)
assert sp.expand(cubic - (a**3 + a**2 + (3 + p) * a + (p - 1))) == 0
e = sp.symbols("e")
print("in e = 1 - a:", sp.expand(cubic.subs(a, 1 - e)))

# Rayleigh: p = 0, xi^2 = 1 - a^2 is a root of the Rayleigh cubic xi^6 - 8 xi^4 + 24 xi^2 - 16
res = sp.resultant(cubic.subs(p, 0), W - (1 - a**2), a)
print("resultant in W = xi^2:", sp.factor(res))

# bulk dispersion asymptote: omega^2 = (q^2 + m q^4) (1 - a(p)^2), p = sgn q/(1 + m q^2)
aR = sp.nsolve(cubic.subs(p, 0), a, 0.3, prec=40)
da = -sp.diff(cubic, p) / sp.diff(cubic, a)
c1 = sp.N((-2 * a * da).subs({a: aR, p: 0}), 30)
print("xi =", sp.N(sp.sqrt(1 - aR**2), 30), " coefficient of gamma q^3 (paper: 1):", c1)
c1_exact = sp.simplify((2 * a * (a + 1) / (3 * a**2 + 2 * a + 3)))
print("closed form c1 = 2 a_R (1 + a_R)/(3 a_R^2 + 2 a_R + 3) =", sp.N(c1_exact.subs(a, aR), 30))

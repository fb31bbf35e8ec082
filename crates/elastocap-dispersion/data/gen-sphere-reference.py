"""Reference values for the spherical droplet (module `sphere`), independent of the Rust code.

Everything here starts from the equations AS PRINTED in the paper, evaluated with mpmath at 30
digits; none of the Rust reformulations (the 0F1 reduction, the explicit Gamma(omega^2) form, the
branch intervals) is used to find a root.

  1. Roots of Eq. DispersionSphere, F(l, Gamma, w) = 0 with Gamma = gamma_R + kappa_R l(l+1),
     j_l from mpmath's besselj (j_l(w) = sqrt(pi/2w) J_{l+1/2}(w)). Radial order s counts the roots
     in omega^2 from below: an unstable root w = i sigma (found on the imaginary axis, where
     F / i^(l+1) is real) comes first, then the real roots w > 0 in increasing order. Roots are
     bracketed by sign changes of F(w)/w^(l+1) on a fine grid and refined by bisection.
  2. Static thresholds and mode boundaries in closed form by sympy: the w -> 0 limit of
     F / w^(l+1) (series of the printed equation) is linear in Gamma; its zero is Gamma_c(l);
     the boundary between l and l+1 is where Gamma_c(l) - kappa l(l+1) = Gamma_c(l+1) - kappa (l+1)(l+2).
  3. The classical incompressible sphere: the l = 2 fundamental of the COMPRESSIBLE frequency
     equation of Sato & Usami (1962), Eq. 2.2 (the 2x2 determinant also used by Saviot's calculator),
     at c_L/c_T -> oo (Richardson in (c_T/c_L)^2), compared with the printed equation at Gamma = 0.
     Lamb (1882, Proc. Lond. Math. Soc. 13, 189) derived the incompressible case.

Run:  python3 gen-sphere-reference.py > sphere-reference.json
"""
import json
import sys

import mpmath as mp
import sympy as sp

mp.mp.dps = 30


def jl(l, w):
    return mp.sqrt(mp.pi / (2 * w)) * mp.besselj(l + mp.mpf(1) / 2, w)


def F(l, G, w):
    """Eq. DispersionSphere exactly as printed (w may be complex)."""
    return w * (2 + w**2 - l**3 * G + 2 * l * (1 + G) - l**2 * (4 + G)) * jl(l, w) - 2 * (
        w**2 + l * (2 + G) * (2 - l - l**2)
    ) * jl(l + 1, w)


def F_real(l, G, w):
    """F / w^(l+1), real and finite for w > 0 (mpmath has no underflow)."""
    return F(l, G, w) / w ** (l + 1)


def F_imag(l, G, sigma):
    """F(i sigma) / (i^(l+1) sigma^(l+1)), real for real sigma."""
    v = F(l, G, mp.mpc(0, sigma)) / (mp.mpc(0, 1) ** (l + 1) * sigma ** (l + 1))
    assert abs(v.imag) <= mp.mpf(10) ** (-20) * (1 + abs(v.real)), v
    return v.real


def bisect(f, a, b):
    fa = f(a)
    for _ in range(200):
        m = (a + b) / 2
        fm = f(m)
        if (fm < 0) == (fa < 0):
            a, fa = m, fm
        else:
            b = m
        if b - a < mp.mpf(10) ** (-28) * abs(m):
            break
    return (a + b) / 2


def roots_omega2(l, G, nmax, n=4000, step="0.02"):
    """The lowest nmax roots in omega^2 (unstable ones as -sigma^2); grid of n points in sigma and
    of `step` in w (coarser grids only for the large-l cases, whose only root sought is s = 1)."""
    out = []
    # unstable: scan sigma from 0 upward to beyond the Rayleigh-like value sqrt(|G| l(l-1)(l+2))+l
    L = l * (l - 1) * (l + 2)
    smax = mp.sqrt(abs(G) * L) * 2 + 4 * l + 10
    prev_s, prev_v = mp.mpf(10) ** -6, F_imag(l, G, mp.mpf(10) ** -6)
    for k in range(1, n + 1):
        s = smax * k / n
        v = F_imag(l, G, s)
        if (v < 0) != (prev_v < 0):
            r = bisect(lambda t: F_imag(l, G, t), prev_s, s)
            out.append(-(r**2))
        prev_s, prev_v = s, v
    out.sort()
    # stable: scan w > 0
    w = mp.mpf(10) ** -6
    v = F_real(l, G, w)
    step = mp.mpf(step)
    while len(out) < nmax:
        w2 = w + step
        v2 = F_real(l, G, w2)
        if (v2 < 0) != (v < 0):
            r = bisect(lambda t: F_real(l, G, t), w, w2)
            out.append(r**2)
        w, v = w2, v2
    return out[:nmax]


def fmt(x):
    return mp.nstr(x, 25)


# (l, gamma_R, kappa_R, number of radial orders to report)
CASES = [
    (2, "0", "0", 3),
    (3, "0", "0", 2),
    (4, "0", "0", 1),
    (2, "-0.5", "0.01", 2),
    (2, "-1.2", "0", 2),
    (3, "-0.7", "0.001", 1),
    (5, "2.0", "0.1", 2),
    (4, "-0.3", "0.05", 2),
    (10, "-0.3", "0.0001", 1),
    (10, "-0.1", "0.001", 1),
    (20, "0.1", "0", 3),
    (50, "-0.05", "0.000001", 1),
    (2, "-50", "0", 1),
    (6, "-0.40", "0.0002", 1),
]
# l = 1000: only s = 1, on coarser grids (one sign change, near w = 0 or on the imaginary axis)
CASES_LARGE = [
    (1000, "-0.003", "0"),
    (1000, "-0.0015", "0"),
    (1000, "-0.0025", "0.000000001"),
    (200, "-0.011", "0.0000001"),
]


def sato_usami(l, w, ratio):
    """Sato & Usami (1962) Eq. 2.2 determinant, w = omega R / c_T, ratio = c_L / c_T."""
    n = mp.mpf(l)
    y = w
    x = w / ratio
    J = lambda nu, z: mp.besselj(nu, z)
    a = (mp.mpf(1) / 2 - n * (n - 1) / y**2) * J(n + 0.5, x) - (2 * x / y**2) * J(n + 1.5, x)
    b = -2 * n * (n + 1) * (((n - 1) / y**2) * J(n + 0.5, x) - (x / y**2) * J(n + 1.5, x))
    c = ((n - 1) / y**2) * J(n + 0.5, y) - (1 / y) * J(n + 1.5, y)
    d = (2 / y) * J(n + 1.5, y) + ((2 * (n**2 - 1) / y**2) - 1) * J(n + 0.5, y)
    # normalise the longitudinal column by its small-x behaviour x^(n+1/2) so the limit is finite
    s = x ** (n + mp.mpf(1) / 2)
    return (a * d - b * c) / s


def lamb_incompressible(l, guess):
    vals = []
    hs = []
    for ratio in [mp.mpf(100), mp.mpf(200), mp.mpf(400)]:
        r = mp.findroot(lambda w: sato_usami(l, w, ratio), guess)
        vals.append(r)
        hs.append(1 / ratio**2)
    # Richardson in h = (c_T/c_L)^2 (the correction is analytic in 1/c_L^2)
    (h0, h1, h2), (v0, v1, v2) = hs, vals
    # quadratic through three points, value at h = 0
    lag = lambda h: (
        v0 * (h - h1) * (h - h2) / ((h0 - h1) * (h0 - h2))
        + v1 * (h - h0) * (h - h2) / ((h1 - h0) * (h1 - h2))
        + v2 * (h - h0) * (h - h1) / ((h2 - h0) * (h2 - h1))
    )
    return lag(0), vals


def closed_forms():
    l, G, w = sp.symbols("l Gamma omega")

    def jser(n, N=3):
        return sum(
            (-(w**2) / 2) ** k / (sp.factorial(k) * sp.prod([2 * n + 2 * i + 1 for i in range(1, k + 1)]))
            for k in range(N)
        )

    A = 2 + w**2 - l**3 * G + 2 * l * (1 + G) - l**2 * (4 + G)
    B = w**2 + l * (2 + G) * (2 - l - l**2)
    # F / (w^(l+1)/(2l+1)!!) as a series; j_{l+1} carries an extra 1/(2l+3)
    red = A * jser(l) - 2 * B * jser(l + 1) / (2 * l + 3)
    F0 = sp.factor(sp.simplify(red.subs(w, 0)))
    (Gc,) = sp.solve(F0, G)
    Gc = sp.factor(Gc)
    b = sp.factor(sp.simplify((Gc.subs(l, l + 1) - Gc) / (2 * (l + 1))))
    mono = sp.factor(sp.simplify(b - b.subs(l, l + 1)))
    return Gc, b, mono, l


def stress_match_sign():
    """Linearise Eq. ShapeEquation about the sphere with Eqs. Perturbation1-2 (sympy) and compare
    with Eq. SphericalStressMatch and Eq. SphericalGammaShift. Returns the psi coefficient."""
    R, kap, gam, c0, psi, lap, L2 = sp.symbols("R kappa gamma c_0 psi lap L2")
    eps = sp.symbols("epsilon")
    # psi is a Y_lm, so the surface Laplacian acts as -l(l+1)/R^2 =: -L2/R^2 on it
    lap_psi = -L2 / R**2 * psi
    dH = psi / R**2 + lap_psi / 2
    dK = -2 * psi / R**3 - lap_psi / R
    H = -1 / R + eps * dH
    K = 1 / R**2 + eps * dK
    lapH = eps * (-L2 / R**2) * dH  # nabla^2 of H = H0 + eps dH, H0 constant
    P = 2 * kap * (lapH + 2 * (H - c0) * (H**2 - K + c0 * H)) - 2 * gam * H
    dP = sp.simplify(sp.diff(P, eps).subs(eps, 0))
    # Eq. SphericalStressMatch: -sigma_nn = -2[(gamma + 2 kappa c0 (2/R + c0)) - kappa nabla^2] dH
    match = -2 * ((gam + 2 * kap * c0 * (2 / R + c0)) * dH - kap * (-L2 / R**2) * dH)
    assert sp.simplify(dP - match) == 0, "linearised shape equation != Eq. SphericalStressMatch"
    geff = gam + 2 * kap * c0 * (2 / R + c0) + kap * L2 / R**2
    printed = geff * (2 - L2) / R**2 * psi  # Eq. SphericalGammaShift as printed
    assert sp.simplify(dP + printed) == 0, "expected the printed Eq. SphericalGammaShift to be -dP"
    return str(sp.factor(dP / psi))


def compressible_threshold():
    """Beyond the paper: the compressible droplet's boundary determinant (columns: longitudinal
    potential j_l(w r/sqrt(m)), transverse j_l(w r); rows: sigma_rr = -Gamma (l-1)(l+2) u_r,
    sigma_rtheta = 0) in the 0F1 form, expanded at x = w^2 -> 0: the x^0 term vanishes
    identically (trivial factor), the x^1 term is linear in Gamma and gives Gamma_c(l, m)."""
    l, G, x, m = sp.symbols("l Gamma x m")

    def F(b, z, N=3):
        return sum((-z / 4) ** k / (sp.factorial(k) * sp.rf(b, k)) for k in range(N))

    L2, Lr = l * (l + 1), (l - 1) * (l + 2)
    h2, k2 = x / m, x
    Fa = F(l + sp.Rational(3, 2), h2)
    Fb = F(l + sp.Rational(5, 2), h2) * h2 / (2 * l + 3)
    Ga = F(l + sp.Rational(3, 2), k2)
    Gb = F(l + sp.Rational(5, 2), k2) * k2 / (2 * l + 3)
    fp, gp = l * Fa - Fb, l * Ga - Gb
    a11 = -x * Fa - 4 * fp + 2 * L2 * Fa + G * Lr * fp
    a12 = 2 * L2 * (gp - Ga) + G * Lr * L2 * Ga
    a21 = 2 * (fp - Fa)
    a22 = (2 * (l * l - 1) - k2) * Ga + 2 * Gb
    det = sp.expand(a11 * a22 - a12 * a21)
    assert sp.simplify(det.subs(x, 0)) == 0
    c1 = sp.diff(det, x).subs(x, 0)
    Gc = sp.factor(sp.solve(c1, G)[0])
    inc = -2 * (2 * l**2 + 4 * l + 3) / (l * (l + 2) * (2 * l + 1))
    assert sp.simplify(sp.limit(Gc, m, sp.oo) - inc) == 0
    return str(Gc), str(sp.factor(Gc.subs(l, 2))), str(Gc.subs({l: 2, m: sp.Rational(7, 2)}))


def main():
    Gc, b, mono, lsym = closed_forms()
    sign = stress_match_sign()
    out = {
        "generator": "crates/elastocap-dispersion/data/gen-sphere-reference.py (mpmath %s, %d digits)"
        % (mp.__version__, mp.mp.dps),
        "closed_forms": {
            "gamma_c": str(Gc),
            "boundary_kappa": str(b),
            "boundary_decrease": str(mono),
            "gamma_c_table": {str(k): [str(Gc.subs(lsym, k)), fmt(mp.mpf(sp.Rational(Gc.subs(lsym, k)).p) / sp.Rational(Gc.subs(lsym, k)).q)] for k in range(2, 11)},
            "boundary_table": {str(k): [str(b.subs(lsym, k)), fmt(mp.mpf(sp.Rational(b.subs(lsym, k)).p) / sp.Rational(b.subs(lsym, k)).q)] for k in range(2, 11)},
        },
        "roots": [],
        "stress_match": {
            "delta_P_over_psi": sign,
            "note": "linearised Eq. ShapeEquation equals Eq. SphericalStressMatch and equals MINUS the printed Eq. SphericalGammaShift",
        },
    }
    for l, g, k, ns in CASES:
        G = mp.mpf(g) + mp.mpf(k) * l * (l + 1)
        rs = roots_omega2(l, G, ns)
        for s, x in enumerate(rs, start=1):
            out["roots"].append(
                {"l": l, "gamma_r": float(mp.mpf(g)), "kappa_r": float(mp.mpf(k)), "s": s, "omega2": fmt(x)}
            )
        print("l=%d gamma=%s kappa=%s:" % (l, g, k), [mp.nstr(x, 12) for x in rs], file=sys.stderr)
    for l, g, k in CASES_LARGE:
        G = mp.mpf(g) + mp.mpf(k) * l * (l + 1)
        (x,) = roots_omega2(l, G, 1, n=400, step="0.5")
        out["roots"].append(
            {"l": l, "gamma_r": float(mp.mpf(g)), "kappa_r": float(mp.mpf(k)), "s": 1, "omega2": fmt(x)}
        )
        print("l=%d gamma=%s kappa=%s:" % (l, g, k), mp.nstr(x, 12), file=sys.stderr)
    lamb, seq = lamb_incompressible(2, 2.66)
    out["lamb_l2_incompressible"] = {
        "omega_R": fmt(lamb),
        "sato_usami_at_cL_over_cT_100_200_400": [fmt(v) for v in seq],
        "printed_equation_gamma0": fmt(mp.sqrt(roots_omega2(2, mp.mpf(0), 1)[0])),
    }
    # compressible free sphere (Gamma = 0) at c_L^2/c_T^2 = 3.5 (nu = 0.3) and 10: the lowest
    # Sato-Usami roots (guesses from a scan of the determinant on a 0.05 grid in w)
    comp = []
    for l, m, guess in [(2, "3.5", 2.646), (3, "3.5", 3.937), (2, "10", 2.661), (4, "10", 5.133)]:
        ratio = mp.sqrt(mp.mpf(m))
        r = mp.findroot(lambda w: sato_usami(l, w, ratio), guess)
        comp.append({"l": l, "m": m, "omega_R": fmt(r)})
        print("compressible l=%d m=%s: %s" % (l, m, mp.nstr(r, 15)), file=sys.stderr)
    out["compressible_free_sphere"] = comp
    gcm, gcm2, gcm2m = compressible_threshold()
    out["compressible_threshold"] = {"gamma_c_l_m": gcm, "l2": gcm2, "l2_m3.5": gcm2m}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()

"""High-precision group velocity of the Kelvin-Voigt half-space (mpmath, 40 digits).

Independent of the Rust method (Newton on the polynomial pair in (omega, a) plus implicit
differentiation): here the printed Eq. Dispersion with mu -> mu(omega) = mu - i nu omega, in the units
of Eq. nondim1,
    G(q, w) = w^2 - 4 mu(w) q^2 alpha / (q + alpha) - s q^3 - k q^5,  alpha = sqrt(q^2 - w^2/mu(w)),
(principal square root, Re alpha > 0: decaying) is solved for complex w by mpmath.findroot,
continued in nu from the elastic root, and d w / d q is taken by mpmath.diff (high-precision
finite differences of the root). Writes viscous-reference.json (decimal strings).
Run: python3 gen-viscous-group-velocity.py
"""
import json
import mpmath as mp

mp.mp.dps = 40
TOL = mp.mpf(10) ** (-36)


def G(q, w, k, nu, s):
    mu = 1 - 1j * nu * w
    al = mp.sqrt(q * q - w * w / mu)
    return w * w - 4 * mu * q * q * al / (q + al) - s * q**3 - k * q**5


def elastic(q, k, s):
    # real omega^2 of the decaying elastic root, bisection on (lo, q^2)
    f = lambda w2: w2 - 4 * q * q * mp.sqrt(q * q - w2) / (q + mp.sqrt(q * q - w2)) - s * q**3 - k * q**5
    lo, hi = -mp.mpf(1), q * q
    while f(lo) > 0:
        lo *= 4
    for _ in range(200):
        mid = (lo + hi) / 2
        if f(mid) > 0:
            hi = mid
        else:
            lo = mid
    w2 = (lo + hi) / 2
    return mp.sqrt(w2) if w2 >= 0 else 1j * mp.sqrt(-w2)


def root(q, k, nu, s):
    w = mp.mpc(elastic(q, k, s))
    for t in range(1, 41):
        w = mp.findroot(lambda x: G(q, x, k, nu * t / 40, s), w, tol=TOL)
    return w


CASES = [
    # (name, s, kappa, q, nu)
    ("active_k0.1_q1_nu0.2", -1, "0.1", "1", "0.2"),
    ("active_k0.045_q2.2_nu0.05", -1, "0.045", "2.2", "0.05"),
    ("active_unstable_k0.01_q2.5_nu0.3", -1, "0.01", "2.5", "0.3"),
    ("passive_k0_q0.5_nu0.5", 1, "0", "0.5", "0.5"),
]

out = {}
for name, s, k, q, nu in CASES:
    k, q, nu = mp.mpf(k), mp.mpf(q), mp.mpf(nu)
    w = root(q, k, nu, s)
    vg = mp.diff(lambda x: root(x, k, nu, s), q)
    out[name] = {
        "tension": "active" if s < 0 else "passive",
        "kappa": float(k), "q": float(q), "nu": float(nu),
        "omega_re": mp.nstr(w.real, 30), "omega_im": mp.nstr(w.imag, 30),
        "vg_re": mp.nstr(vg.real, 30), "vg_im": mp.nstr(vg.imag, 30),
    }
    print(name, mp.nstr(w, 20), mp.nstr(vg, 20))

with open("viscous-reference.json", "w") as fh:
    json.dump(out, fh, indent=1)
    fh.write("\n")

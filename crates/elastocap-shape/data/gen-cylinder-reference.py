#!/usr/bin/env python3
"""Reference values for the feature-sharpening module (elastocap_shape::cylinder).

Run:  python3 gen-cylinder-reference.py > cylinder-reference.json   (needs mpmath)

Everything is evaluated with mpmath at 60 significant digits, independently of the Rust code:

* stretch: lambda = [-x + sqrt(1 + x^2)]^(2/3) with x = g/4 (the paper's Eq. CylinderStretch,
  E_elastic = 2 pi mu rho^2 [(1/lambda - 1) + (lambda^2 - 1)/2]) and x = g/2 (the standard
  neo-Hookean cylinder, E_elastic = pi mu rho^2 (lambda^2 + 2/lambda - 3)/2), g = gamma/(mu rho).
  At 60 digits the cancellation in -x + sqrt(1+x^2) for x = 2.5e11 costs ~23 digits, leaving ~37.
* cone: the dimensionless deformed height Zhat(zeta) = Z/a = int_0^zeta Lambda(1/q) dq with
  Lambda(s) = (s + sqrt(1+s^2))^(2/3), zeta = z/a, a = c l_gamma/theta (c = 1/4 paper, 1/2 standard).
  Closed form (derived in crates/elastocap-shape/src/cylinder/cone.rs docs): with s = 1/zeta,
  w = s + sqrt(1+s^2), v0 = w^(1/3),
      Zhat = Lambda(s)/s + 4 * int_{v0}^inf v^4/(v^6-1) dv,
      int_{v0}^inf v^4/(v^6-1) dv = -Re sum_k (1/(6 w_k)) log(v0 - w_k),  w_k = exp(i pi k/3).
  The script checks the closed form against direct tanh-sinh quadrature of int_0^zeta Lambda(1/q) dq
  and aborts if they disagree.
* the local cusp exponent p(zeta) = d ln Z / d ln R of the cone profile, exact:
      p = Lambda(s) / (s Zhat (1 + s/(3 sqrt(1+s^2)))),   Rhat = R/(theta a) = 1/(s sqrt(Lambda)).
"""
import json
import sys

from mpmath import mp, mpf, sqrt, log, exp, pi, mpc, quad, inf, re, fabs

mp.dps = 60


def stretch(x):
    x = mpf(x)
    return (-x + sqrt(1 + x * x)) ** (mpf(2) / 3)


def lam_s(s):
    return (s + sqrt(1 + s * s)) ** (mpf(2) / 3)


def zhat_closed(zeta):
    zeta = mpf(zeta)
    s = 1 / zeta
    w = s + sqrt(1 + s * s)
    v0 = w ** (mpf(1) / 3)
    tail = mpf(0)
    for k in range(6):
        wk = exp(mpc(0, 1) * pi * k / 3)
        tail -= re(log(v0 - wk) / (6 * wk))
    return lam_s(s) / s + 4 * tail


def zhat_quad(zeta):
    zeta = mpf(zeta)
    # substitution q = zeta t^3 removes the q^(-2/3) tip singularity
    f = lambda t: 3 * zeta * t * t * lam_s(1 / (zeta * t ** 3)) if t > 0 else 3 * zeta ** (mpf(1) / 3) * 2 ** (mpf(2) / 3)
    pts = [0, 1] if zeta <= 1 else [0] + [(mpf(4) ** j / zeta) ** (mpf(1) / 3) for j in range(0, 40) if mpf(4) ** j < zeta] + [1]
    return quad(f, pts)


def local_exponent(zeta):
    s = 1 / mpf(zeta)
    return lam_s(s) / (s * zhat_closed(zeta) * (1 + s / (3 * sqrt(1 + s * s))))


def rhat(zeta):
    s = 1 / mpf(zeta)
    return 1 / (s * sqrt(lam_s(s)))


def main():
    gs = ["0"]
    for m in ["1e-12", "1e-8", "1e-4", "0.1", "1", "4", "10", "1e4", "1e8", "1e12"]:
        gs += [m, "-" + m]
    stretch_rows = []
    for g in gs:
        gm = mpf(g)
        stretch_rows.append({
            "g": g,
            "paper": mp.nstr(stretch(gm / 4), 25),
            "neo_hookean": mp.nstr(stretch(gm / 2), 25),
        })
    cone_rows = []
    for zeta in ["1e-9", "1e-6", "1e-3", "0.1", "0.5", "1", "2", "10", "100", "1e4", "1e6", "1e9", "1e12"]:
        zc = zhat_closed(zeta)
        zq = zhat_quad(zeta)
        if fabs(zc - zq) > mpf("1e-40") * fabs(zc):
            sys.exit(f"closed form and quadrature disagree at zeta={zeta}: {zc} vs {zq}")
        cone_rows.append({
            "zeta": zeta,
            "zhat": mp.nstr(zc, 25),
            "rhat": mp.nstr(rhat(zeta), 25),
            "local_exponent": mp.nstr(local_exponent(zeta), 25),
        })
    out = {
        "source": "crates/elastocap-shape/data/gen-cylinder-reference.py (mpmath, 60 digits)",
        "stretch": stretch_rows,
        "cone": cone_rows,
    }
    json.dump(out, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()

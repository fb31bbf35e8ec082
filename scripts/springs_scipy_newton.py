"""SciPy baseline of the springs bench: the ball-spring model of elastocap-springs written in
NumPy/SciPy the way a user would prototype it (vectorised energy, analytic gradient and analytic
sparse Hessian assembled as COO, Newton with scipy.sparse.linalg.splu on H + tau*I, Armijo
backtracking), relaxed along a continuation in lambda_m, warm-started from step to step.

The energy is the model's (crates/elastocap-springs/src/model.rs, terms/*.rs) under
SpringConstant::RestLengthSquared, SurfaceStiffness::PreStressedRestLength, SurfaceModel::
PreStressed, BendingReference::Flat:

* bulk springs (edges not on the surface): Mooney-Rivlin with alpha_m, rest length r0 (the
  undeformed length), k = k_m (r0/abar)^2, abar the mean undeformed length of all edges;
* surface springs: neo-Hookean (alpha = 0), rest length r0/lambda_m, k = k_m (r0/(lambda_m abar))^2;
  E = k/2 [(1-alpha)(2/l + l^2) + alpha(1/l^2 + 2 l)], l = r/rest;
* bending: kappa_m (1 - n1.n2) for every pair of outward-oriented surface triangles sharing an edge;
* volume: B_m (V - V0)^2 per tetrahedron, V signed.

The rigid modes are not fixed: each Newton system is H + tau I with tau = 1e-8 max|H_ii|, raised
tenfold until the direction is a descent direction.

usage: python springs_scipy_newton.py MESH OUT --k-m K --alpha-m A --kappa-m K --b-m B
           --lambda-m L1 L2 ... --tol TOL
MESH is a text file: "nv nt", nv lines "x y z", nt lines "i j k l" (0-based, positively oriented).
OUT receives the final positions (nv lines "x y z", shortest round-trip repr).
Prints JSON: setup and per-step seconds, iterations, final |g|_inf and energy, topology counts.
"""
import argparse
import json
import sys
import time

import numpy as np
import scipy
import scipy.sparse as sp
from scipy.sparse.linalg import splu

# (a, b) -> (c, d) with (a, b, c, d) an even permutation of (0, 1, 2, 3): d2V/dx_a dx_b = [x_c - x_d]x / 6.
EVEN = {
    (0, 1): (2, 3), (0, 2): (3, 1), (0, 3): (1, 2), (1, 2): (0, 3), (1, 3): (2, 0), (2, 3): (0, 1),
    (1, 0): (3, 2), (2, 0): (1, 3), (3, 0): (2, 1), (2, 1): (3, 0), (3, 1): (0, 2), (3, 2): (1, 0),
}


def read_mesh(path):
    with open(path) as f:
        nv, nt = (int(v) for v in f.readline().split())
    x = np.loadtxt(path, skiprows=1, max_rows=nv, dtype=float).reshape(nv, 3)
    t = np.loadtxt(path, skiprows=1 + nv, max_rows=nt, dtype=np.int64).reshape(nt, 4)
    return x, t


def skew(v):
    """[v]x for an (m, 3) array: (m, 3, 3)."""
    z = np.zeros(len(v))
    return np.stack(
        [
            np.stack([z, -v[:, 2], v[:, 1]], axis=1),
            np.stack([v[:, 2], z, -v[:, 0]], axis=1),
            np.stack([-v[:, 1], v[:, 0], z], axis=1),
        ],
        axis=1,
    )


def topology(x, t):
    """Edges, which of them lie on the surface, and the bending hinges [a, b, c, d]."""
    n = len(x)
    pairs = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
    edges = np.unique(np.sort(np.concatenate([t[:, [a, b]] for a, b in pairs]), axis=1), axis=0)
    faces = np.concatenate([t[:, [1, 2, 3]], t[:, [0, 2, 3]], t[:, [0, 1, 3]], t[:, [0, 1, 2]]])
    opposite = np.concatenate([t[:, 0], t[:, 1], t[:, 2], t[:, 3]])
    _, inv, cnt = np.unique(np.sort(faces, axis=1), axis=0, return_inverse=True, return_counts=True)
    surf = cnt[inv.reshape(-1)] == 1
    tri, opp = faces[surf].copy(), opposite[surf]
    a, b, c = x[tri[:, 0]], x[tri[:, 1]], x[tri[:, 2]]
    inward = np.einsum("ij,ij->i", np.cross(b - a, c - a), x[opp] - a) > 0
    tri[inward] = tri[inward][:, [0, 2, 1]]
    # Directed edges a -> b of the outward triangles with their third vertex; each undirected
    # surface edge appears once each way.
    de = np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])
    third = np.concatenate([tri[:, 2], tri[:, 0], tri[:, 1]])
    code = de[:, 0] * n + de[:, 1]
    order = np.argsort(code)
    rev = order[np.searchsorted(code[order], de[:, 1] * n + de[:, 0])]
    if not np.all(code[rev] == de[:, 1] * n + de[:, 0]):
        raise ValueError("the surface is not a closed oriented manifold")
    first = de[:, 0] < de[:, 1]
    hinges = np.column_stack([de[first, 0], de[first, 1], third[first], third[rev[first]]])
    surf_codes = np.sort(de[first], axis=1) @ np.array([n, 1])
    on_surface = np.isin(edges @ np.array([n, 1]), surf_codes)
    return edges, on_surface, tri, hinges


def scatter_index(v):
    """COO rows and columns of the local (m, K, K, 3, 3) Hessian blocks of elements v (m, K)."""
    m, k = v.shape
    dof = (3 * v[:, :, None] + np.arange(3)[None, None, :])  # (m, K, 3)
    rows = np.broadcast_to(dof[:, :, None, :, None], (m, k, k, 3, 3))
    cols = np.broadcast_to(dof[:, None, :, None, :], (m, k, k, 3, 3))
    return rows.ravel(), cols.ravel()


class Model:
    def __init__(self, x0, t, k_m, alpha_m, kappa_m, b_m):
        self.n = len(x0)
        self.k_m, self.alpha_m, self.kappa_m, self.b_m = k_m, alpha_m, kappa_m, b_m
        edges, on_surface, tri, hinges = topology(x0, t)
        r0 = np.linalg.norm(x0[edges[:, 1]] - x0[edges[:, 0]], axis=1)
        self.abar = r0.mean()
        self.eb, self.r0b = edges[~on_surface], r0[~on_surface]
        self.kb = k_m * (self.r0b / self.abar) ** 2
        self.es, self.r0s = edges[on_surface], r0[on_surface]
        self.hinges = hinges if kappa_m > 0 else hinges[:0]
        self.t = t
        self.v0 = self.volumes(x0)
        self.counts = {
            "vertices": int(self.n),
            "tets": len(t),
            "edges": len(edges),
            "surface_edges": int(on_surface.sum()),
            "surface_triangles": len(tri),
            "hinges": len(hinges),
        }
        self.groups = [self.eb, self.es, self.hinges, self.t]
        idx = [scatter_index(v) for v in self.groups]
        self.rows = np.concatenate([r for r, _ in idx])
        self.cols = np.concatenate([c for _, c in idx])
        self.set_lambda_m(1.0)

    def set_lambda_m(self, lm):
        self.rs = self.r0s / lm
        self.ks = self.k_m * (self.rs / self.abar) ** 2

    def volumes(self, x):
        a, b, c, d = (x[self.t[:, i]] for i in range(4))
        return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6.0

    @staticmethod
    def springs(x, e, k, r0, alpha, hess):
        d = x[e[:, 1]] - x[e[:, 0]]
        r = np.linalg.norm(d, axis=1)
        lam = r / r0
        il = 1.0 / lam
        il2 = il * il
        en = 0.5 * (2.0 * il + lam * lam)
        d1 = lam - il2
        d2 = 1.0 + 2.0 * il2 * il
        if alpha != 0.0:
            en = (1 - alpha) * en + alpha * 0.5 * (il2 + 2.0 * lam)
            d1 = (1 - alpha) * d1 + alpha * (1.0 - il2 * il)
            d2 = (1 - alpha) * d2 + alpha * 3.0 * il2 * il2
        er = k * d1 / r0
        u = d / r[:, None]
        g = np.stack([-er[:, None] * u, er[:, None] * u], axis=1)
        if not hess:
            return (k * en).sum(), g, None
        err = k * d2 / r0**2
        uu = u[:, :, None] * u[:, None, :]
        hb = err[:, None, None] * uu + (er / r)[:, None, None] * (np.eye(3) - uu)
        h = np.stack([np.stack([hb, -hb], axis=1), np.stack([-hb, hb], axis=1)], axis=1)
        return (k * en).sum(), g, h

    def bending(self, x, hess):
        kap = self.kappa_m
        v = self.hinges
        m = len(v)
        a, b, c, d = (x[v[:, i]] for i in range(4))
        m1 = np.cross(b - a, c - a)
        m2 = np.cross(a - b, d - b)
        l1 = np.linalg.norm(m1, axis=1)
        l2 = np.linalg.norm(m2, axis=1)
        n1, n2 = m1 / l1[:, None], m2 / l2[:, None]
        cth = np.einsum("ij,ij->i", n1, n2)
        g1 = -kap * (n2 - cth[:, None] * n1) / l1[:, None]
        g2 = -kap * (n1 - cth[:, None] * n2) / l2[:, None]
        z = np.zeros((m, 3, 3))
        # dm/dx of each vertex: jac[blk][vertex], (m, 3, 3) each.
        j1 = [skew(c - b), -skew(c - a), skew(b - a), z]
        j2 = [-skew(d - b), skew(d - a), z, skew(a - b)]
        jm = np.concatenate([np.concatenate(j1, axis=2), np.concatenate(j2, axis=2)], axis=1)
        gm = np.concatenate([g1, g2], axis=1)  # (m, 6)
        g = np.einsum("mk,mki->mi", gm, jm).reshape(m, 4, 3)
        energy = kap * (1.0 - cth).sum()
        if not hess:
            return energy, g, None
        eye = np.eye(3)
        o11 = n2[:, :, None] * n1[:, None, :] + n1[:, :, None] * n2[:, None, :]
        n1n1 = n1[:, :, None] * n1[:, None, :]
        n2n2 = n2[:, :, None] * n2[:, None, :]
        h11 = kap * (o11 + cth[:, None, None] * (eye - 3.0 * n1n1)) / (l1**2)[:, None, None]
        h22 = kap * (o11 + cth[:, None, None] * (eye - 3.0 * n2n2)) / (l2**2)[:, None, None]
        h12 = -kap * np.einsum("mik,mkj->mij", eye - n1n1, eye - n2n2) / (l1 * l2)[:, None, None]
        hm = np.concatenate(
            [np.concatenate([h11, h12], axis=2), np.concatenate([h12.transpose(0, 2, 1), h22], axis=2)],
            axis=1,
        )
        hl = np.einsum("mki,mkl,mlj->mij", jm, hm, jm).reshape(m, 4, 3, 4, 3).transpose(0, 1, 3, 2, 4)
        hl = np.ascontiguousarray(hl)
        # The cross products' second derivatives, g . ((B - O) x (C - O)) over (O, B, C).
        for o, bb, cc, gv in ((0, 1, 2, g1), (1, 0, 3, g2)):
            s = skew(gv)
            hl[:, bb, cc] -= s
            hl[:, cc, bb] += s
            hl[:, o, bb] -= s
            hl[:, bb, o] += s
            hl[:, o, cc] += s
            hl[:, cc, o] -= s
        return energy, g, hl

    def volume(self, x, hess):
        bm = self.b_m
        t = self.t
        p = [x[t[:, i]] for i in range(4)]
        a, b, c, d = p
        vol = np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6.0
        dv = vol - self.v0
        gb = np.cross(c - a, d - a) / 6.0
        gc = np.cross(d - a, b - a) / 6.0
        gd = np.cross(b - a, c - a) / 6.0
        gv = np.stack([-(gb + gc + gd), gb, gc, gd], axis=1)  # (m, 4, 3)
        g = 2.0 * bm * dv[:, None, None] * gv
        energy = bm * (dv * dv).sum()
        if not hess:
            return energy, g, None
        h = 2.0 * bm * gv[:, :, None, :, None] * gv[:, None, :, None, :]
        c2 = (2.0 * bm * dv / 6.0)[:, None, None]
        for (i, j), (k, l) in EVEN.items():
            h[:, i, j] += c2 * skew(p[k] - p[l])
        return energy, g, h

    def terms(self, x, hess):
        return [
            self.springs(x, self.eb, self.kb, self.r0b, self.alpha_m, hess),
            self.springs(x, self.es, self.ks, self.rs, 0.0, hess),
            self.bending(x, hess),
            self.volume(x, hess),
        ]

    def energy_gradient(self, xf):
        x = xf.reshape(-1, 3)
        energy = 0.0
        grad = np.zeros(3 * self.n)
        for (e, g, _), v in zip(self.terms(x, False), self.groups):
            energy += e
            dof = 3 * v[:, :, None] + np.arange(3)
            grad += np.bincount(dof.ravel(), weights=g.ravel(), minlength=3 * self.n)
        return energy, grad

    def energy(self, xf):
        x = xf.reshape(-1, 3)
        return sum(e for e, _, _ in self.terms(x, False))

    def hessian(self, xf):
        x = xf.reshape(-1, 3)
        vals = np.concatenate([h.ravel() for _, _, h in self.terms(x, True)])
        dim = 3 * self.n
        return sp.coo_matrix((vals, (self.rows, self.cols)), shape=(dim, dim)).tocsc()


def newton(model, x, tol, max_iter=200):
    """Newton with H + tau I (tau >= 1e-8 max|H_ii|, raised tenfold until descent), Armijo."""
    f, g = model.energy_gradient(x)
    it = 0
    stop = "gradient_tol"
    while np.abs(g).max() > tol:
        if it >= max_iter:
            stop = "max_iterations"
            break
        h = model.hessian(x)
        eye = sp.identity(h.shape[0], format="csc")
        tau = 1e-8 * np.abs(h.diagonal()).max()
        while True:
            d = -splu((h + tau * eye).tocsc()).solve(g)
            gd = g @ d
            if np.all(np.isfinite(d)) and gd < 0:
                break
            tau *= 10.0
        step = 1.0
        while True:
            xn = x + step * d
            fn, gn = model.energy_gradient(xn)
            if np.isfinite(fn) and fn <= f + 1e-4 * step * gd:
                break
            step *= 0.5
            if step < 1e-12:
                return x, f, g, it, "line_search_failed"
        x, f, g = xn, fn, gn
        it += 1
    return x, f, g, it, stop


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mesh")
    ap.add_argument("out")
    ap.add_argument("--k-m", type=float, required=True)
    ap.add_argument("--alpha-m", type=float, required=True)
    ap.add_argument("--kappa-m", type=float, required=True)
    ap.add_argument("--b-m", type=float, required=True)
    ap.add_argument("--lambda-m", type=float, nargs="+", required=True)
    ap.add_argument("--tol", type=float, required=True)
    args = ap.parse_args()
    x0, t = read_mesh(args.mesh)
    t0 = time.perf_counter()
    model = Model(x0, t, args.k_m, args.alpha_m, args.kappa_m, args.b_m)
    setup = time.perf_counter() - t0
    x = x0.ravel().copy()
    steps = []
    t_all = time.perf_counter()
    for lm in args.lambda_m:
        ts = time.perf_counter()
        model.set_lambda_m(lm)
        x, f, g, it, stop = newton(model, x, args.tol)
        steps.append(
            {
                "lambda_m": lm,
                "iterations": it,
                "gradient_inf": float(np.abs(g).max()),
                "energy": float(f),
                "stop": stop,
                "seconds": time.perf_counter() - ts,
            }
        )
    total = time.perf_counter() - t_all
    with open(args.out, "w") as fo:
        fo.writelines(f"{p[0]!r} {p[1]!r} {p[2]!r}\n" for p in x.reshape(-1, 3).tolist())
    json.dump(
        {
            "setup_seconds": setup,
            "total_seconds": total,
            "steps": steps,
            "counts": model.counts,
            "abar": model.abar,
            "numpy": np.__version__,
            "scipy": scipy.__version__,
        },
        sys.stdout,
    )


if __name__ == "__main__":
    main()

//! Objectives with exact gradients and Hessians for the solver tests.

use crate::{Objective, SparsePattern};

/// Value, first and second derivative of a one-variable term.
pub type Site = (f64, f64, f64);
/// Value, gradient (∂a, ∂b) and Hessian (∂aa, ∂ab, ∂bb) of a two-variable term.
pub type Bond = (f64, [f64; 2], [f64; 3]);

/// F(x) = constant + Σ_i site(i, x_i) + Σ_i bond(i, x_i, x_{i+1}): a chain with a tridiagonal
/// Hessian.
pub struct Chain<S, B> {
    pub n: usize,
    pub constant: f64,
    pub site: S,
    pub bond: B,
    pattern: SparsePattern,
}

impl<S, B> Chain<S, B>
where
    S: Fn(usize, f64) -> Site + Sync,
    B: Fn(usize, f64, f64) -> Bond + Sync,
{
    pub fn new(n: usize, constant: f64, site: S, bond: B) -> Self {
        let pattern = SparsePattern::from_entries(n, (1..n).map(|i| (i, i - 1)));
        Chain {
            n,
            constant,
            site,
            bond,
            pattern,
        }
    }
}

impl<S, B> Objective for Chain<S, B>
where
    S: Fn(usize, f64) -> Site + Sync,
    B: Fn(usize, f64, f64) -> Bond + Sync,
{
    fn dim(&self) -> usize {
        self.n
    }

    fn energy(&self, x: &[f64]) -> f64 {
        let mut f = self.constant;
        for i in 0..self.n {
            f += (self.site)(i, x[i]).0;
        }
        for i in 0..self.n.saturating_sub(1) {
            f += (self.bond)(i, x[i], x[i + 1]).0;
        }
        f
    }

    fn gradient(&self, x: &[f64], g: &mut [f64]) -> f64 {
        let mut f = self.constant;
        for i in 0..self.n {
            let (v, d1, _) = (self.site)(i, x[i]);
            f += v;
            g[i] = d1;
        }
        for i in 0..self.n.saturating_sub(1) {
            let (v, gb, _) = (self.bond)(i, x[i], x[i + 1]);
            f += v;
            g[i] += gb[0];
            g[i + 1] += gb[1];
        }
        f
    }

    fn hessian_pattern(&self) -> &SparsePattern {
        &self.pattern
    }

    fn hessian_values(&self, x: &[f64], values: &mut [f64]) {
        values.iter_mut().for_each(|v| *v = 0.0);
        let p = &self.pattern;
        for i in 0..self.n {
            let k = p.find(i, i).unwrap();
            values[k] += (self.site)(i, x[i]).2;
        }
        for i in 0..self.n.saturating_sub(1) {
            let (_, _, h) = (self.bond)(i, x[i], x[i + 1]);
            values[p.find(i, i).unwrap()] += h[0];
            values[p.find(i + 1, i).unwrap()] += h[1];
            values[p.find(i + 1, i + 1).unwrap()] += h[2];
        }
    }
}

/// No site term.
pub fn no_site(_: usize, _: f64) -> Site {
    (0.0, 0.0, 0.0)
}

/// The chained Rosenbrock function Σ 100 (x_{i+1} − x_i²)² + (1 − x_i)², minimum 0 at all ones.
pub fn rosenbrock(n: usize) -> impl Objective {
    Chain::new(n, 0.0, no_site, |_, a: f64, b: f64| {
        let u = b - a * a;
        (
            100.0 * u * u + (1.0 - a) * (1.0 - a),
            [-400.0 * a * u - 2.0 * (1.0 - a), 200.0 * u],
            [1200.0 * a * a - 400.0 * b + 2.0, -400.0 * a, 200.0],
        )
    })
}

/// ½ xᵀ(A − σI)x − 1ᵀx with A = tridiag(−1, 2, −1) of order n.
pub fn tridiagonal_quadratic(n: usize, sigma: f64) -> impl Objective {
    Chain::new(
        n,
        0.0,
        move |_, x: f64| {
            let c = 2.0 - sigma;
            (0.5 * c * x * x - x, c * x - 1.0, c)
        },
        |_, a: f64, b: f64| (-a * b, [-b, -a], [0.0, -1.0, 0.0]),
    )
}

/// A 3D grid (nx × ny × nz) with F = ½ Σ_edges (x_i − x_j)² + Σ_i (½ x_i² + ¼ x_i⁴ − b_i x_i),
/// b_i = scale (1 + (i mod 7) / 7): strictly convex, Hessian ≥ I.
pub struct Grid {
    pub scale: f64,
    edges: Vec<(usize, usize)>,
    pattern: SparsePattern,
}

impl Grid {
    pub fn new(dims: [usize; 3], scale: f64) -> Self {
        let [nx, ny, nz] = dims;
        let id = |i: usize, j: usize, k: usize| (k * ny + j) * nx + i;
        let mut edges = Vec::new();
        for k in 0..nz {
            for j in 0..ny {
                for i in 0..nx {
                    if i + 1 < nx {
                        edges.push((id(i, j, k), id(i + 1, j, k)));
                    }
                    if j + 1 < ny {
                        edges.push((id(i, j, k), id(i, j + 1, k)));
                    }
                    if k + 1 < nz {
                        edges.push((id(i, j, k), id(i, j, k + 1)));
                    }
                }
            }
        }
        let pattern = SparsePattern::from_entries(nx * ny * nz, edges.iter().copied());
        Grid {
            scale,
            edges,
            pattern,
        }
    }

    fn b(&self, i: usize) -> f64 {
        self.scale * (1.0 + (i % 7) as f64 / 7.0)
    }
}

impl Objective for Grid {
    fn dim(&self) -> usize {
        self.pattern.n
    }

    fn energy(&self, x: &[f64]) -> f64 {
        let mut f = 0.0;
        for &(i, j) in &self.edges {
            f += 0.5 * (x[i] - x[j]).powi(2);
        }
        for (i, &xi) in x.iter().enumerate() {
            f += 0.5 * xi * xi + 0.25 * xi.powi(4) - self.b(i) * xi;
        }
        f
    }

    fn gradient(&self, x: &[f64], g: &mut [f64]) -> f64 {
        for (i, &xi) in x.iter().enumerate() {
            g[i] = xi + xi.powi(3) - self.b(i);
        }
        for &(i, j) in &self.edges {
            g[i] += x[i] - x[j];
            g[j] += x[j] - x[i];
        }
        self.energy(x)
    }

    fn hessian_pattern(&self) -> &SparsePattern {
        &self.pattern
    }

    fn hessian_values(&self, x: &[f64], values: &mut [f64]) {
        values.iter_mut().for_each(|v| *v = 0.0);
        let p = &self.pattern;
        for (i, &xi) in x.iter().enumerate() {
            values[p.find(i, i).unwrap()] += 1.0 + 3.0 * xi * xi;
        }
        for &(i, j) in &self.edges {
            values[p.find(i, i).unwrap()] += 1.0;
            values[p.find(j, j).unwrap()] += 1.0;
            values[p.find(i, j).unwrap()] -= 1.0;
        }
    }
}

/// Max |x_i − y_i|.
pub fn max_diff(x: &[f64], y: &[f64]) -> f64 {
    x.iter()
        .zip(y)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
}

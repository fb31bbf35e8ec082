//! Gauss–Legendre nodes and weights on [−1, 1] (Newton iteration on the three-term recurrence).
//!
//! Private to the cone integrator: `elastocap-special` did not yet provide its rule when this was
//! written; replace with it once it exists.

/// An n-point Gauss–Legendre rule on [−1, 1], exact for polynomials of degree ≤ 2n − 1.
#[derive(Clone, Debug)]
pub(crate) struct GaussRule {
    pub(crate) nodes: Vec<f64>,
    pub(crate) weights: Vec<f64>,
}

impl GaussRule {
    /// The n-point rule, n ≥ 1.
    pub(crate) fn new(n: usize) -> Self {
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        let nf = n as f64;
        for i in 0..n.div_ceil(2) {
            // Tricomi's initial guess; Newton converges quadratically from it for every n.
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (nf + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (p, d) = legendre_and_derivative(n, x);
                dp = d;
                let dx = p / d;
                x -= dx;
                if dx.abs() <= 1e-16 * x.abs().max(1e-300) {
                    break;
                }
            }
            let (_, d) = legendre_and_derivative(n, x);
            if d.is_finite() {
                dp = d;
            }
            let w = 2.0 / ((1.0 - x * x) * dp * dp);
            nodes[i] = x;
            weights[i] = w;
            nodes[n - 1 - i] = -x;
            weights[n - 1 - i] = w;
        }
        if n % 2 == 1 {
            // The middle node is exactly 0.
            nodes[n / 2] = 0.0;
        }
        GaussRule { nodes, weights }
    }

    /// ∫_a^b f(x) dx by this rule.
    pub(crate) fn integrate(&self, a: f64, b: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
        let half = 0.5 * (b - a);
        let mid = 0.5 * (a + b);
        let mut s = 0.0;
        for (x, w) in self.nodes.iter().zip(&self.weights) {
            s += w * f(mid + half * x);
        }
        half * s
    }
}

/// P_n(x) and P_n'(x) by the three-term recurrence.
fn legendre_and_derivative(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let kf = k as f64;
        let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
        p0 = p1;
        p1 = p2;
    }
    let nf = n as f64;
    (p1, nf * (x * p1 - p0) / (x * x - 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_for_polynomials_up_to_degree_2n_minus_1() {
        for n in [1, 2, 3, 7, 20, 64] {
            let rule = GaussRule::new(n);
            for k in 0..2 * n {
                let got = rule.integrate(0.0, 1.0, |x| x.powi(k as i32));
                let exact = 1.0 / (k as f64 + 1.0);
                // Sum of n terms of size ≤ 1: rounding ~ n·ε.
                assert!(
                    (got - exact).abs() <= 4.0 * n as f64 * f64::EPSILON,
                    "n={n} k={k}: {got}"
                );
            }
        }
    }

    #[test]
    fn known_two_point_rule() {
        let r = GaussRule::new(2);
        // Nodes come in descending order; ±1/√3 to an ulp.
        assert!((r.nodes[0] - 1.0 / 3f64.sqrt()).abs() <= f64::EPSILON);
        assert!((r.nodes[1] + 1.0 / 3f64.sqrt()).abs() <= f64::EPSILON);
        assert!((r.weights[0] - 1.0).abs() < 1e-15);
    }
}

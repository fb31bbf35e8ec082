//! Gauss–Legendre quadrature.

use crate::Error;

/// Largest supported number of nodes (cost of construction grows like `n²`).
pub const GAUSS_LEGENDRE_MAX_N: usize = 20_000;

/// Gauss–Legendre rule with `n` nodes on `[−1, 1]`, exact for polynomials of degree `≤ 2n − 1`.
///
/// Nodes are the roots of `P_n`, found by Newton's method in the angle `θ` (`x = cos θ`) on
/// the three-term Legendre recurrence, started from Tricomi's asymptotic estimate; weights are
/// `w_i = 2 / ((1 − x_i²) P_n'(x_i)²)` with `1 − x_i² = sin² θ_i` (no cancellation near ±1).
/// The accuracy knob is `n`. Used to check the closed forms (Eq. AEllipsoid, Eq. Fbend) by quadrature.
///
/// ```
/// use elastocap_special::GaussLegendre;
/// let gl = GaussLegendre::new(5).unwrap();
/// // ∫_0^1 x^9 dx = 1/10 exactly (degree 9 = 2n − 1)
/// let v = gl.integrate(|x| x.powi(9), 0.0, 1.0);
/// assert!((v - 0.1).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct GaussLegendre {
    nodes: Vec<f64>,
    weights: Vec<f64>,
}

impl GaussLegendre {
    /// Builds the `n`-point rule, `1 ≤ n ≤ GAUSS_LEGENDRE_MAX_N`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for `n = 0` or `n > GAUSS_LEGENDRE_MAX_N`;
    /// [`Error::NotConverged`] if Newton fails (not observed for any supported `n`).
    pub fn new(n: usize) -> Result<Self, Error> {
        if n == 0 || n > GAUSS_LEGENDRE_MAX_N {
            return Err(Error::InvalidParameter {
                name: "n",
                value: n as f64,
                allowed: "1 ≤ n ≤ 20000",
            });
        }
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        let nf = n as f64;
        let half = n.div_ceil(2);
        for i in 0..half {
            // i-th root counted from x = 1 (θ small).
            let k = (i + 1) as f64;
            let mut theta = std::f64::consts::PI * (k - 0.25) / (nf + 0.5);
            // Tricomi correction
            let x0 = (1.0 - (nf - 1.0) / (8.0 * nf * nf * nf)) * theta.cos();
            theta = x0.clamp(-1.0, 1.0).acos();
            let mut converged = false;
            let mut last_step = f64::INFINITY;
            for _ in 0..100 {
                let (p, pm1) = legendre_pair(n, theta.cos());
                // dP_n/dθ = −sin θ P_n'(x) = n (x P_n − P_{n−1}) / sin θ
                let dth = nf * (theta.cos() * p - pm1) / theta.sin();
                let step = p / dth;
                theta -= step;

                if step.abs() <= 4.0 * f64::EPSILON * theta.abs().max(1e-300)
                    || step.abs() >= last_step
                {
                    converged = true;
                    break;
                }
                last_step = step.abs();
            }
            if !converged {
                return Err(Error::NotConverged {
                    iterations: 100,
                    residual: last_step,
                });
            }
            // Polish in double-double: the f64 recurrence loses ~1e-12 in P_{n−1} near ±1 (it is
            // small next to the O(1) P_k of low k), and the weight formula is sensitive to the
            // node's rounding (∝ n δθ). One double-double pass at x0 gives P_n, P_{n−1}, P_{n−2};
            // a Newton step δ = −P_n/P_n' moves to the root, and P_{n−1}, 1 − x² are carried to
            // x0 + δ to first order (δ ~ ulp, so δ² terms are far below 1e-30).
            let x0 = theta.cos();
            let (pn, pnm1, pnm2) = legendre_dd(n, x0);
            let omx2_0 = Dd::from(1.0).sub(Dd::prod(x0, x0));
            // P_n' = n (P_{n−1} − x P_n) / (1 − x²), P_{n−1}' = (n−1)(P_{n−2} − x P_{n−1}) / (1 − x²)
            let dpn = nf * pnm1.sub(pn.mul_f64(x0)).hi / omx2_0.hi;
            let delta = -(pn.hi + pn.lo) / dpn;
            let dpnm1 = (nf - 1.0) * (pnm2.hi - x0 * pnm1.hi) / omx2_0.hi;
            let pm1 = pnm1.hi + (pnm1.lo + delta * dpnm1);
            let omx2 = omx2_0.hi + (omx2_0.lo - 2.0 * x0 * delta);
            let x = Dd::two_sum(x0, delta).hi;
            // w = 2 (1 − x²) / (n P_{n−1}(x))², valid at a root of P_n.
            let w = 2.0 * omx2 / (nf * nf * pm1 * pm1);
            nodes[n - 1 - i] = x;
            weights[n - 1 - i] = w;
            nodes[i] = -x;
            weights[i] = w;
        }
        if n % 2 == 1 {
            nodes[n / 2] = 0.0;
        }
        Ok(Self { nodes, weights })
    }

    /// Nodes on `[−1, 1]`, ascending.
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// Weights (sum to 2).
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Always false (a rule has at least one node).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// `∫_a^b f(x) dx ≈ (b−a)/2 Σ w_i f((a+b)/2 + (b−a)/2 x_i)`.
    pub fn integrate(&self, mut f: impl FnMut(f64) -> f64, a: f64, b: f64) -> f64 {
        let h = 0.5 * (b - a);
        let c = 0.5 * (a + b);
        let mut s = 0.0;
        for (x, w) in self.nodes.iter().zip(&self.weights) {
            s += w * f(c + h * x);
        }
        h * s
    }
}

/// `(P_n(x), P_{n−1}(x))` by the three-term recurrence.
fn legendre_pair(n: usize, x: f64) -> (f64, f64) {
    if n == 0 {
        return (1.0, 0.0);
    }
    let mut p0 = 1.0;
    let mut p1 = x;
    for k in 2..=n {
        let kf = k as f64;
        let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
        p0 = p1;
        p1 = p2;
    }
    (p1, p0)
}

/// `(P_n(x), P_{n−1}(x), P_{n−2}(x))` by the three-term recurrence in double-double
/// arithmetic, for `n ≥ 2` and an exact double `x`.
fn legendre_dd(n: usize, x: f64) -> (Dd, Dd, Dd) {
    let mut pm = Dd::from(0.0);
    let mut p0 = Dd::from(1.0);
    let mut p1 = Dd::from(x);
    for k in 2..=n {
        let kf = k as f64;
        let p2 = p1
            .mul_f64(x)
            .mul_f64(2.0 * kf - 1.0)
            .sub(p0.mul_f64(kf - 1.0))
            .div_f64(kf);
        pm = p0;
        p0 = p1;
        p1 = p2;
    }
    (p1, p0, pm)
}

/// Minimal double-double number `hi + lo` (|lo| ≤ ulp(hi)/2).
#[derive(Clone, Copy)]
struct Dd {
    hi: f64,
    lo: f64,
}

impl Dd {
    fn from(x: f64) -> Self {
        Self { hi: x, lo: 0.0 }
    }
    fn two_sum(a: f64, b: f64) -> Self {
        let s = a + b;
        let bb = s - a;
        let e = (a - (s - bb)) + (b - bb);
        Self { hi: s, lo: e }
    }
    fn fast(hi: f64, lo: f64) -> Self {
        let s = hi + lo;
        Self {
            hi: s,
            lo: lo - (s - hi),
        }
    }
    fn prod(a: f64, b: f64) -> Self {
        let p = a * b;
        Self {
            hi: p,
            lo: a.mul_add(b, -p),
        }
    }
    fn mul_f64(self, b: f64) -> Self {
        let p = Self::prod(self.hi, b);
        Self::fast(p.hi, p.lo + self.lo * b)
    }
    fn sub(self, o: Self) -> Self {
        let s = Self::two_sum(self.hi, -o.hi);
        Self::fast(s.hi, s.lo + (self.lo - o.lo))
    }
    fn div_f64(self, b: f64) -> Self {
        let q = self.hi / b;
        let r = self.sub(Self::prod(q, b));
        Self::fast(q, (r.hi + r.lo) / b)
    }
}

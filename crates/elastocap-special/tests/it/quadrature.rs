//! Gauss–Legendre nodes and weights.

use crate::reference::{num, table};
use elastocap_special::{Error, GaussLegendre};

/// Weights sum to 2 up to accumulated rounding: n terms of relative error ≲ 2 ε each.
fn weight_sum_tol(n: usize) -> f64 {
    2.0 * f64::EPSILON * (n as f64).sqrt().max(4.0)
}

#[test]
fn nodes_and_weights_match_mpmath() {
    for e in table("gauss_legendre") {
        let n = e["n"].as_u64().unwrap() as usize;
        let gl = GaussLegendre::new(n).unwrap();
        for node in e["nodes"].as_array().unwrap() {
            let i = node["i_from_right"].as_u64().unwrap() as usize;
            let (x, w) = (num(&node["x"]).value, num(&node["w"]).value);
            let (gx, gw) = (gl.nodes()[n - 1 - i], gl.weights()[n - 1 - i]);
            // Nodes: absolute 2 ε (they lie in [−1, 1]); weights: relative 1e-13 (w ∝ 1/P_n'²
            // and P_n' from an n-step recurrence).
            assert!(
                (gx - x).abs() <= 2.0 * f64::EPSILON,
                "n={n} i={i}: {gx} vs {x}"
            );
            assert!((gw - w).abs() <= 1e-13 * w, "n={n} i={i}: {gw} vs {w}");
        }
    }
}

#[test]
fn weights_sum_to_two_and_nodes_symmetric() {
    for n in [1usize, 2, 3, 10, 99, 1000] {
        let gl = GaussLegendre::new(n).unwrap();
        let sum: f64 = gl.weights().iter().sum();
        assert!((sum - 2.0).abs() <= weight_sum_tol(n), "n={n}: sum {sum}");
        for i in 0..n {
            assert_eq!(gl.nodes()[i], -gl.nodes()[n - 1 - i]);
            if i + 1 < n {
                assert!(gl.nodes()[i] < gl.nodes()[i + 1]);
            }
        }
    }
}

#[test]
fn exact_for_degree_two_n_minus_one() {
    for n in [1usize, 2, 4, 7, 16, 40] {
        let gl = GaussLegendre::new(n).unwrap();
        let deg = 2 * n - 1;
        // ∫_{-1}^{1} x^k dx = 2/(k+1) for even k, 0 for odd k; and ∫_0^1 x^deg = 1/(deg+1).
        for k in 0..=deg {
            let want = if k % 2 == 0 {
                2.0 / (k as f64 + 1.0)
            } else {
                0.0
            };
            let got = gl.integrate(|x| x.powi(k as i32), -1.0, 1.0);
            assert!(
                (got - want).abs() <= 8.0 * f64::EPSILON,
                "n={n} k={k}: {got}"
            );
        }
        let got = gl.integrate(|x| x.powi(deg as i32), 0.0, 1.0);
        assert!((got - 1.0 / (deg as f64 + 1.0)).abs() <= 8.0 * f64::EPSILON);
    }
}

/// For `x^{2n}` the rule's error is exactly `2^{2n+1} (n!)^4 / ((2n+1) ((2n)!)^2)` (the
/// Gauss–Legendre remainder with `f^{(2n)}/(2n)! = 1`): the rule is exact to degree 2n−1 and no further.
#[test]
fn error_term_for_degree_two_n() {
    for n in 1usize..=7 {
        let gl = GaussLegendre::new(n).unwrap();
        let k = 2 * n;
        let got = 2.0 / (k as f64 + 1.0) - gl.integrate(|x| x.powi(k as i32), -1.0, 1.0);
        let fact = |m: usize| (1..=m).map(|i| i as f64).product::<f64>();
        let want = 2f64.powi(k as i32 + 1) * fact(n).powi(4) / ((k as f64 + 1.0) * fact(k).powi(2));
        // want ≥ 1.9e-4 for n ≤ 7, so 1e-10 relative is far above the rounding of the sum.
        assert!((got - want).abs() <= 1e-10 * want, "n={n}: {got} vs {want}");
    }
}

#[test]
fn bad_orders_are_errors() {
    assert!(matches!(
        GaussLegendre::new(0),
        Err(Error::InvalidParameter { name: "n", .. })
    ));
    assert!(GaussLegendre::new(elastocap_special::GAUSS_LEGENDRE_MAX_N + 1).is_err());
}

//! The extreme-case walk for elastocap-special: order 1000 at arguments from 1e-8
//! to 1e3 with imaginary parts up to 700 (where `|j_l|` reaches 1e300), each value checked by
//! an identity with another code path. Further extremes live beside their functions:
//! orders up to `u32::MAX` and `|z|` up to 1e200 in
//! `bessel::extreme_orders_and_arguments_are_finite_and_fast`, l = 2000..10000 against mpmath
//! in `bessel::spherical_jn_large_orders_match_mpmath`, NaN and infinities in `bessel` and
//! `batch`, the batch API's bad lengths and orders in `batch`.

use elastocap_special::{Complex64, spherical_in, spherical_jn, spherical_jn_orders};

const L: u32 = 1000;

/// 49 arguments from 1e-8 to 1e3, eight per decade, and the imaginary parts.
fn walk() -> impl Iterator<Item = Complex64> {
    (0..=88).step_by(2).flat_map(|k| {
        let x = 10f64.powf(-8.0 + f64::from(k) / 8.0);
        [0.0, 1.0, 10.0, 100.0, 300.0, 700.0]
            .into_iter()
            .map(move |y| Complex64::new(x, y))
    })
}

/// log10 of the leading term |z|^l/(2l+1)!! of j_l(z) for |z|² ≪ l.
fn log10_leading(l: u32, r: f64) -> f64 {
    f64::from(l) * r.log10() - (0..=l).map(|k| f64::from(2 * k + 1).log10()).sum::<f64>()
}

fn rel(a: Complex64, b: Complex64) -> f64 {
    (a - b).norm() / a.norm().max(b.norm())
}

/// Finite everywhere; the conjugate and parity symmetries hold bit for bit; the three-term
/// recurrence j_{l−1} + j_{l+1} = (2l+1)/z · j_l holds to 1e-12 wherever the values are
/// normal numbers; where the leading term is below the smallest subnormal the value is the
/// documented underflow (|j| < 1e-300).
#[test]
fn order_1000_from_1e_minus_8_to_1e3_with_large_imaginary_parts() {
    let t0 = std::time::Instant::now();
    let (mut checked, mut underflows, mut worst) = (0, 0, 0.0f64);
    for z in walk() {
        let [a, b, c] = [L - 1, L, L + 1].map(|l| spherical_jn(l, z));
        for v in [a, b, c] {
            assert!(v.re.is_finite() && v.im.is_finite(), "j({z}) = {v}");
        }
        assert_eq!(
            spherical_jn(L, z.conj()),
            b.conj(),
            "conjugate symmetry at {z}"
        );
        assert_eq!(spherical_jn(L, -z), b, "j_l(−z) = (−1)^l j_l(z) at {z}");
        if log10_leading(L - 1, z.norm()) < -330.0 {
            assert!(
                a.norm() < 1e-300 && b.norm() < 1e-300,
                "j({z}) = {b}: expected underflow"
            );
            underflows += 1;
            continue;
        }
        let normal = |v: Complex64| v.norm() > 1e-290 && v.norm() < 1e290;
        if normal(a) && normal(b) && normal(c) {
            let lhs = a + c;
            let rhs = b * f64::from(2 * L + 1) / z;
            let scale = a.norm().max(c.norm()).max(rhs.norm());
            let r = (lhs - rhs).norm() / scale;
            worst = worst.max(r);
            assert!(r < 1e-12, "recurrence at {z}: {r:e}");
            checked += 1;
        }
    }
    eprintln!("order 1000: {checked} recurrence checks (worst {worst:e}), {underflows} underflows");
    // Measured: 56 recurrence checks, 213 underflows (j_1000 is below 1e-290 unless |z| is
    // near or beyond the order, or the imaginary part is large).
    assert!(
        checked >= 50 && underflows >= 200,
        "{checked} checked, {underflows} underflows"
    );
    assert!(t0.elapsed().as_secs_f64() < 10.0, "took {:?}", t0.elapsed());
}

/// On the imaginary axis j_l(iy) = i^l i_l(y) (i^1000 = 1): the complex j against the real
/// modified function, two separate code paths, for y from 1e-8 to 700 (and every 25 from 100
/// to 700, where the values are normal numbers).
#[test]
fn order_1000_on_the_imaginary_axis_is_the_modified_function() {
    let mut checked = 0;
    let logs = (0..=86).map(|k| 10f64.powf(-8.0 + f64::from(k) / 8.0).min(700.0));
    for y in logs.chain((4..=28).map(|k| 25.0 * f64::from(k))) {
        let j = spherical_jn(L, Complex64::new(0.0, y));
        let i = spherical_in(L, y);
        assert!(
            j.im.abs() <= 1e-15 * j.re.abs() || j.re == 0.0,
            "j({y}i) = {j}"
        );
        if i > 1e-290 {
            assert!((j.re - i).abs() <= 1e-12 * i, "y = {y}: j = {j}, i = {i}");
            checked += 1;
        } else {
            assert!(j.re.abs() < 1e-280, "y = {y}: j = {j}, i = {i}");
        }
    }
    assert!(checked >= 15, "{checked}");
}

/// The batch API (a downward recurrence from a scalar top pair) agrees with the scalar
/// function at order 1000 over the walk, to 1e-12 where the values are normal numbers.
#[test]
fn order_1000_batch_and_scalar_agree() {
    let mut checked = 0;
    for z in walk() {
        let all = spherical_jn_orders(L, z).unwrap();
        let s = spherical_jn(L, z);
        let Some(&v) = all.last() else {
            panic!("no orders at {z}");
        };
        assert_eq!(all.len(), L as usize + 1);
        if s.norm() > 1e-290 && s.norm() < 1e290 {
            assert!(rel(v, s) < 1e-12, "{z}: batch {v}, scalar {s}");
            checked += 1;
        }
    }
    assert!(checked >= 40, "{checked}"); // the recurrence walk's normal values
}

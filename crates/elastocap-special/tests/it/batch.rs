//! The batch API (`spherical_jn_orders*`, `spherical_jn_real_orders*`, `*_slice`) against the
//! mpmath references and against the scalar functions.

use crate::reference::{LOG10_MIN_NORMAL, f, num, table};
use elastocap_special::{
    Complex64, Error, MAX_BATCH_ORDER, spherical_jn, spherical_jn_orders, spherical_jn_orders_into,
    spherical_jn_real, spherical_jn_real_orders, spherical_jn_real_orders_into,
    spherical_jn_real_slice, spherical_jn_slice,
};

/// Worst relative error allowed for an order reached by the backward recurrence from a top
/// pair 40 orders higher, at reference points away from zeros (the 2e-14 target of `spherical_jn`).
const TOL_BATCH: f64 = 2e-14;
/// Same "away from zeros" filter as the scalar tests.
const COND_AWAY_FROM_ZERO: f64 = 2e3;
/// Orders above the reference order in each batch (so that the reference order comes out of
/// the recurrence, not the scalar top pair).
const EXTRA: u32 = 40;

#[test]
fn orders_match_mpmath_through_the_recurrence() {
    let mut worst: f64 = 0.0;
    let mut n = 0;
    for e in table("jn") {
        let l = e["l"].as_u64().unwrap() as u32;
        let z = Complex64::new(f(&e["re"]), f(&e["im"]));
        let (re, im) = (num(&e["j_re"]), num(&e["j_im"]));
        let cond = f(&e["cond"]);
        if re.log10.max(im.log10) < LOG10_MIN_NORMAL + 30.0 || !re.value.is_finite() {
            continue;
        }
        let want = Complex64::new(re.value, im.value);
        let out = spherical_jn_orders(l + EXTRA, z).unwrap();
        let got = out[l as usize];
        let err = (got - want).norm() / want.norm();
        // Near zeros the error is relative to the local envelope, as for the scalar function.
        let tol = TOL_BATCH * (cond / COND_AWAY_FROM_ZERO).max(1.0) * 5.0;
        assert!(
            err <= tol,
            "j_{l}({z}) via orders up to {}: got {got}, want {want}, rel {err:e}",
            l + EXTRA
        );
        if cond <= COND_AWAY_FROM_ZERO {
            worst = worst.max(err);
            n += 1;
        }
    }
    eprintln!("spherical_jn_orders: worst rel err {worst:e} over {n} points away from zeros");
    assert!(n > 700, "too few points: {n}");
    assert!(worst <= TOL_BATCH, "worst {worst:e}");
}

#[test]
fn real_orders_match_mpmath_through_the_recurrence() {
    let mut worst: f64 = 0.0;
    for e in table("jn") {
        if f(&e["im"]) != 0.0 {
            continue;
        }
        let l = e["l"].as_u64().unwrap() as u32;
        let x = f(&e["re"]);
        let re = num(&e["j_re"]);
        if re.log10 < LOG10_MIN_NORMAL + 30.0 || f(&e["cond"]) > COND_AWAY_FROM_ZERO {
            continue;
        }
        let out = spherical_jn_real_orders(l + EXTRA, x).unwrap();
        worst = worst.max((out[l as usize] - re.value).abs() / re.value.abs());
    }
    eprintln!("spherical_jn_real_orders: worst rel err {worst:e}");
    assert!(worst <= TOL_BATCH, "worst {worst:e}");
}

/// Every order agrees with the scalar function within the local envelope
/// `|j_{l−1}| + |j_l| + |j_{l+1}|` (both are accurate relative to it; near a zero of `j_l`
/// neither is accurate relative to `|j_l|` alone).
#[test]
fn orders_agree_with_scalar_everywhere() {
    let zs = [
        Complex64::new(0.3, 0.1),
        Complex64::new(5.0, 0.0),
        Complex64::new(-17.0, 4.0),
        Complex64::new(0.0, 60.0),
        Complex64::new(150.0, -2.0),
        Complex64::new(-400.0, 300.0),
        Complex64::new(1000.0, 0.0),
        Complex64::new(20.0, 650.0),
    ];
    for z in zs {
        for lmax in [0u32, 1, 2, 7, 60, 300, 1200] {
            let out = spherical_jn_orders(lmax, z).unwrap();
            assert_eq!(out.len(), lmax as usize + 1);
            let s: Vec<Complex64> = (0..=lmax + 1).map(|l| spherical_jn(l, z)).collect();
            for l in 0..=lmax as usize {
                let env = s[l].norm() + s[l + 1].norm() + if l > 0 { s[l - 1].norm() } else { 0.0 };
                let d = (out[l] - s[l]).norm();
                assert!(
                    d <= 1e-13 * env || (env < 1e-290 && d < 1e-290),
                    "z={z} lmax={lmax} l={l}: batch {} scalar {}",
                    out[l],
                    s[l]
                );
            }
            let mut buf = vec![Complex64::new(9.0, 9.0); lmax as usize + 1];
            spherical_jn_orders_into(z, &mut buf);
            assert_eq!(buf, out);
        }
        // real axis
        if z.im == 0.0 {
            let out = spherical_jn_real_orders(700, z.re).unwrap();
            for (l, v) in out.iter().enumerate() {
                let s0 = spherical_jn_real(l as u32, z.re);
                let env = s0.abs()
                    + spherical_jn_real(l as u32 + 1, z.re).abs()
                    + if l > 0 {
                        spherical_jn_real(l as u32 - 1, z.re).abs()
                    } else {
                        0.0
                    };
                assert!(
                    (v - s0).abs() <= 1e-13 * env || env < 1e-290,
                    "x={} l={l}",
                    z.re
                );
            }
        }
    }
    // Underflowing top orders: the orders above the last normal one come from the scalar code.
    let z = Complex64::new(1.0, 0.5);
    let out = spherical_jn_orders(1000, z).unwrap();
    for (l, v) in out.iter().enumerate() {
        let s = spherical_jn(l as u32, z);
        let d = (v - s).norm();
        assert!(
            d <= 1e-13 * s.norm() || (s.norm() < 1e-280 && d <= 1e-13 * s.norm().max(1e-308)),
            "l={l}: {v} vs {s}"
        );
    }
    // Overflowing arguments: every order by the scalar code (inf where the true value is).
    let out = spherical_jn_orders(5, Complex64::new(0.0, 720.0)).unwrap();
    assert!(out[0].re.is_infinite());
    // Empty output is a no-op; NaN propagates.
    spherical_jn_orders_into(Complex64::new(1.0, 1.0), &mut []);
    let mut nan = [Complex64::new(0.0, 0.0); 4];
    spherical_jn_orders_into(Complex64::new(f64::NAN, 0.0), &mut nan);
    assert!(nan.iter().all(|v| v.re.is_nan()));
    let mut r = [0.0; 3];
    spherical_jn_real_orders_into(f64::NAN, &mut r);
    assert!(r.iter().all(|v| v.is_nan()));
}

#[test]
fn slices_are_the_scalar_function_elementwise() {
    let zs: Vec<Complex64> = (0..200)
        .map(|i| {
            Complex64::from_polar(
                10f64.powf(-3.0 + 6.0 * f64::from(i) / 200.0),
                0.37 * f64::from(i),
            )
        })
        .collect();
    for l in [0u32, 3, 40, 250] {
        let mut out = vec![Complex64::new(0.0, 0.0); zs.len()];
        spherical_jn_slice(l, &zs, &mut out).unwrap();
        for (o, z) in out.iter().zip(&zs) {
            assert_eq!(*o, spherical_jn(l, *z));
        }
        let xs: Vec<f64> = zs.iter().map(|z| z.re).collect();
        let mut outr = vec![0.0; xs.len()];
        spherical_jn_real_slice(l, &xs, &mut outr).unwrap();
        for (o, x) in outr.iter().zip(&xs) {
            assert_eq!(o.to_bits(), spherical_jn_real(l, *x).to_bits());
        }
    }
}

#[test]
fn batch_errors_are_typed() {
    let mut out = [Complex64::new(0.0, 0.0); 2];
    let e = spherical_jn_slice(1, &[Complex64::new(1.0, 0.0)], &mut out).unwrap_err();
    assert!(
        matches!(
            e,
            Error::InvalidParameter {
                name: "out.len()",
                ..
            }
        ),
        "{e}"
    );
    let mut outr = [0.0; 1];
    assert!(spherical_jn_real_slice(1, &[1.0, 2.0], &mut outr).is_err());
    let e = spherical_jn_orders(MAX_BATCH_ORDER + 1, Complex64::new(1.0, 0.0)).unwrap_err();
    assert!(e.to_string().contains("lmax"), "{e}");
    assert!(spherical_jn_real_orders(u32::MAX, 1.0).is_err());
}

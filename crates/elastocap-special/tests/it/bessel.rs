//! `spherical_jn`, `spherical_jn_real`, `spherical_jn_ratio`, `spherical_in` against mpmath.

use crate::reference::{LOG10_MIN_NORMAL, LOG10_MIN_SUBNORMAL, f, num, table};
use elastocap_special::{
    Complex64, spherical_in, spherical_in_scaled, spherical_jn, spherical_jn_ratio,
    spherical_jn_real,
};

/// The accuracy target for `spherical_jn` over `l ≤ 1000`, `1e-8 ≤ |z| ≤ 1e3`,
/// `|Im z| ≤ 700`, away from zeros.
const TOL_JN: f64 = 1e-13;
/// "Away from zeros": the relative condition number `|z j_l'/j_l|` of the reference point.
/// Away from zeros it is at most ~max(l, |z|) ≤ 1000 over the tested range; near a zero it
/// blows up and even an exact algorithm on a rounded input loses relative accuracy, so the
/// allowance grows in proportion beyond it.
const COND_AWAY_FROM_ZERO: f64 = 2e3;
/// Orders 2000–10000 (measured worst 4.3e-15; the Miller start recurs over ~50 ν^{1/3} orders
/// across the turning point, compensated from l = 1500 on).
const TOL_LARGE: f64 = 1e-14;
/// One subnormal ulp, the resolution of results in the gradual-underflow range.
const SUBNORMAL_ULP: f64 = f64::from_bits(1);

fn allowed(cond: f64) -> f64 {
    TOL_JN * (cond / COND_AWAY_FROM_ZERO).max(1.0)
}

fn check_complex(got: Complex64, re: f64, im: f64, log10: f64, tol: f64, what: &str) {
    let want = Complex64::new(re, im);
    assert!(
        got.re.is_finite() && got.im.is_finite(),
        "{what}: non-finite {got} (want {want})"
    );
    if log10 < LOG10_MIN_SUBNORMAL {
        assert!(
            got.norm() <= 2.0 * SUBNORMAL_ULP,
            "{what}: should underflow, got {got}"
        );
        return;
    }
    let err = (got - want).norm();
    let abs_floor = if log10 < LOG10_MIN_NORMAL {
        4.0 * SUBNORMAL_ULP
    } else {
        0.0
    };
    assert!(
        err <= tol * want.norm() + abs_floor,
        "{what}: got {got}, want {want}, rel err {:e} > {tol:e}",
        err / want.norm()
    );
}

#[test]
fn spherical_jn_matches_mpmath() {
    let mut worst: f64 = 0.0;
    let mut n = 0;
    for e in table("jn") {
        let l = e["l"].as_u64().unwrap() as u32;
        let z = Complex64::new(f(&e["re"]), f(&e["im"]));
        let (re, im) = (num(&e["j_re"]), num(&e["j_im"]));
        let log10 = re.log10.max(im.log10);
        let cond = f(&e["cond"]);
        let got = spherical_jn(l, z);
        let tol = allowed(cond);
        check_complex(got, re.value, im.value, log10, tol, &format!("j_{l}({z})"));
        if log10 > LOG10_MIN_NORMAL && cond <= COND_AWAY_FROM_ZERO {
            let want = Complex64::new(re.value, im.value);
            worst = worst.max((got - want).norm() / want.norm());
            n += 1;
        }
    }
    assert!(n > 800, "too few well-conditioned points: {n}");
    eprintln!("spherical_jn: worst rel err {worst:e} over {n} points away from zeros");
    assert!(worst <= WORST_AWAY, "worst {worst:e} > {WORST_AWAY:e}");
}

/// The accuracy target: worst relative error over the reference points away from
/// zeros (the bench's error column), in every regime of the bench.
const WORST_AWAY: f64 = 2e-14;

/// The bench's regimes (xtask/src/bench/special.rs, examples/vs_amos.rs).
fn regime(l: u32, z: Complex64) -> usize {
    if z.norm_sqr() <= f64::from(l) + 1.5 {
        0
    } else if z.im.abs() > 100.0 {
        3
    } else if l >= 100 {
        2
    } else {
        1
    }
}

#[test]
fn spherical_jn_worst_error_per_regime() {
    let mut worst = [0.0_f64; 4];
    let mut count = [0usize; 4];
    let mut worst_real: f64 = 0.0;
    for e in table("jn") {
        let l = e["l"].as_u64().unwrap() as u32;
        let z = Complex64::new(f(&e["re"]), f(&e["im"]));
        let (re, im) = (num(&e["j_re"]), num(&e["j_im"]));
        if re.log10.max(im.log10) <= LOG10_MIN_NORMAL || f(&e["cond"]) > COND_AWAY_FROM_ZERO {
            continue;
        }
        let want = Complex64::new(re.value, im.value);
        let r = regime(l, z);
        worst[r] = worst[r].max((spherical_jn(l, z) - want).norm() / want.norm());
        count[r] += 1;
        if z.im == 0.0 {
            worst_real =
                worst_real.max((spherical_jn_real(l, z.re) - re.value).abs() / re.value.abs());
        }
    }
    eprintln!(
        "worst per regime (series, moderate, large l, large Im): {worst:?} over {count:?}; real path {worst_real:e}"
    );
    for (w, c) in worst.iter().zip(count) {
        assert!(c >= 50, "{count:?}");
        assert!(*w <= WORST_AWAY, "{worst:?}");
    }
    assert!(worst_real <= WORST_AWAY, "{worst_real:e}");
}

#[test]
fn spherical_jn_real_matches_mpmath_on_real_axis() {
    for e in table("jn") {
        if f(&e["im"]) != 0.0 {
            continue;
        }
        let l = e["l"].as_u64().unwrap() as u32;
        let x = f(&e["re"]);
        let re = num(&e["j_re"]);
        let got = spherical_jn_real(l, x);
        let tol = allowed(f(&e["cond"]));
        check_complex(
            Complex64::new(got, 0.0),
            re.value,
            0.0,
            re.log10,
            tol,
            &format!("j_{l}({x}) real path"),
        );
    }
}

#[test]
fn spherical_jn_ratio_matches_mpmath() {
    for e in table("jn") {
        let l = e["l"].as_u64().unwrap() as u32;
        let z = Complex64::new(f(&e["re"]), f(&e["im"]));
        let (re, im) = (num(&e["ratio_re"]), num(&e["ratio_im"]));
        // The ratio's conditioning is that of j_l and j_{l+1} together; the ratio never under- or
        // overflows, so only the zero-proximity allowance applies.
        let got = spherical_jn_ratio(l, z);
        check_complex(
            got,
            re.value,
            im.value,
            re.log10.max(im.log10),
            allowed(f(&e["cond"])),
            &format!("j_{}/j_{l}({z})", l + 1),
        );
    }
}

/// `i_l` has no zeros and its series has positive terms: the only loss is the
/// condition number `~max(l, x)` of the exact-input evaluation.
const TOL_IN: f64 = 1e-13;

#[test]
fn spherical_in_matches_mpmath() {
    for e in table("in") {
        let l = e["l"].as_u64().unwrap() as u32;
        let x = f(&e["x"]);
        for (got, r, name) in [
            (spherical_in(l, x), num(&e["i"]), "i"),
            (spherical_in_scaled(l, x), num(&e["i_scaled"]), "i_scaled"),
        ] {
            if r.log10 > 308.25 {
                assert_eq!(got, f64::INFINITY, "{name}_{l}({x}) overflows");
                continue;
            }
            check_complex(
                Complex64::new(got, 0.0),
                r.value,
                0.0,
                r.log10,
                TOL_IN,
                &format!("{name}_{l}({x})"),
            );
            // parity
            let odd = if l % 2 == 1 { -1.0 } else { 1.0 };
            let neg = if name == "i" {
                spherical_in(l, -x)
            } else {
                spherical_in_scaled(l, -x)
            };
            assert_eq!(neg, odd * got);
        }
    }
}

#[test]
fn nan_in_nan_out_and_special_points() {
    let nan = Complex64::new(f64::NAN, 0.0);
    assert!(spherical_jn(3, nan).re.is_nan());
    assert!(spherical_jn_ratio(3, nan).re.is_nan());
    assert!(spherical_jn_real(3, f64::NAN).is_nan());
    assert!(spherical_in(3, f64::NAN).is_nan());
    assert!(spherical_in_scaled(3, f64::NAN).is_nan());
    assert_eq!(
        spherical_jn(0, Complex64::new(0.0, 0.0)),
        Complex64::new(1.0, 0.0)
    );
    assert_eq!(
        spherical_jn(7, Complex64::new(0.0, 0.0)),
        Complex64::new(0.0, 0.0)
    );
    assert_eq!(spherical_jn_real(0, 0.0), 1.0);
    assert_eq!(spherical_jn_real(4, f64::INFINITY), 0.0);
    assert_eq!(spherical_in(0, 0.0), 1.0);
    assert_eq!(spherical_in(2, 0.0), 0.0);
    // Overflow exactly where the true value leaves f64: j_0(iy) = sinh y / y ≈ 1.4e310 at y = 720.
    let big = spherical_jn(0, Complex64::new(0.0, 720.0));
    assert!(big.re.is_infinite() && big.im == 0.0, "{big}");
    // ... and finite just inside: j_0(700i) = sinh(700)/700 ≈ 7.3e301.
    let v = spherical_jn(0, Complex64::new(0.0, 700.0));
    let want = (700.0_f64.sinh()) / 700.0;
    assert!((v.re - want).abs() <= 1e-14 * want && v.im == 0.0, "{v}");
    // Huge l with tiny argument underflows to exactly zero rather than NaN.
    assert_eq!(
        spherical_jn(100_000, Complex64::new(1e-3, 1e-3)),
        Complex64::new(0.0, 0.0)
    );
    // The largest order: no overflow of 2l+1, and the certain underflow is detected early.
    assert_eq!(
        spherical_jn(u32::MAX, Complex64::new(1.0, 1.0)),
        Complex64::new(0.0, 0.0)
    );
    assert_eq!(spherical_jn_real(u32::MAX, 3.0), 0.0);
    assert_eq!(spherical_in(u32::MAX, 3.0), 0.0);
    // Huge |z| (beyond the fraction's range): still finite and close to the asymptote.
    let x = 1e12;
    let v = spherical_jn_real(3, x);
    let (sx, cx) = x.sin_cos();
    let closed = (15.0 / (x * x * x) - 6.0 / x) * sx / x - (15.0 / (x * x) - 1.0) * cx / x;
    assert!((v - closed).abs() < 1e-13 / x, "{v} {closed}");
    let vc = spherical_jn(3, Complex64::new(x, 0.0));
    assert!((vc.re - v).abs() < 1e-13 / x);
}

/// Orders 2000–10000 (turning point `z ≈ ν` and away from it, `|Im z| ≤ 300`): the Debye
/// expansion and its Miller start, against mpmath (table `jn_large`).
#[test]
fn spherical_jn_large_orders_match_mpmath() {
    let mut worst: f64 = 0.0;
    for e in table("jn_large") {
        let l = e["l"].as_u64().unwrap() as u32;
        let z = Complex64::new(f(&e["re"]), f(&e["im"]));
        let (re, im) = (num(&e["j_re"]), num(&e["j_im"]));
        let log10 = re.log10.max(im.log10);
        let cond = f(&e["cond"]);
        let tol = TOL_LARGE * (cond / COND_AWAY_FROM_ZERO).max(1.0);
        let got = spherical_jn(l, z);
        check_complex(got, re.value, im.value, log10, tol, &format!("j_{l}({z})"));
        if z.im == 0.0 {
            let r = spherical_jn_real(l, z.re);
            check_complex(
                Complex64::new(r, 0.0),
                re.value,
                0.0,
                re.log10,
                tol,
                &format!("j_{l}({}) real", z.re),
            );
        }
        if log10 > LOG10_MIN_NORMAL && cond <= COND_AWAY_FROM_ZERO {
            let want = Complex64::new(re.value, im.value);
            worst = worst.max((got - want).norm() / want.norm());
        }
    }
    eprintln!("spherical_jn, l = 2000..10000: worst rel err {worst:e}");
}

/// Extreme orders and arguments: finite (or the exact under/overflow) and quick — the regimes
/// that used to fall back to `O(l)` or `O(|z|)` loops (turning point at `l = 10⁹`, `|z| = 1e200`).
#[test]
fn extreme_orders_and_arguments_are_finite_and_fast() {
    let t0 = std::time::Instant::now();
    for &l in &[0u32, 2, 1000, 1_000_000, 1_000_000_000, u32::MAX] {
        for &r in &[1e-300, 0.5, 30.0, 1e6, 1e9, 1e15, 1e200] {
            for &a in &[0.0, 0.3, std::f64::consts::FRAC_PI_2, 2.5] {
                let z = Complex64::from_polar(r, a);
                let z = Complex64::new(z.re, z.im.clamp(-700.0, 700.0));
                let v = spherical_jn(l, z);
                assert!(v.re.is_finite() && v.im.is_finite(), "j_{l}({z}) = {v}");
                let w = spherical_jn_real(l, z.re);
                assert!(w.is_finite(), "j_{l}({}) = {w}", z.re);
            }
        }
    }
    // The Hankel leading term where it is exact: j_3(1e200) = sin(1e200 − 3π/2)/1e200.
    let x = 1e200_f64;
    let want = x.cos() / x;
    assert!((spherical_jn_real(3, x) - want).abs() <= 1e-16 * want.abs());
    assert!((spherical_jn(3, Complex64::new(x, 0.0)).re - want).abs() <= 1e-16 * want.abs());
    // j_l at the turning point of l = 10⁹: J_ν(ν) ≈ 0.4473 ν^{−1/3} (leading Airy term),
    // j = √(π/2z) J: 1.77e-8 within the O(ν^{−2/3}) correction.
    let v = spherical_jn_real(1_000_000_000, 1e9 + 0.5);
    let lead = (std::f64::consts::PI / 2e9).sqrt() * 0.447307 * 1e-3;
    assert!((v - lead).abs() <= 1e-4 * lead, "{v} vs {lead}");
    assert!(t0.elapsed().as_secs_f64() < 20.0, "took {:?}", t0.elapsed());
}

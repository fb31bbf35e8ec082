//! The extreme-case walk for elastocap-dispersion: every public entry point on
//! hostile arguments (NaN, ±∞, −1, ±0, the smallest subnormal, 1e-300, 1e300, `f64::MAX`;
//! orders 0 to `u32::MAX`) answers at once with a value that passes an independent check, or
//! with a typed error naming one of its own arguments (or the documented leaky cutoff).
//!
//! The physics extremes of docs/robustness.md are tested beside their functions:
//! κ̃ from 1e-8 to 1e4 — `planar::residual_small_over_the_whole_range` (the residual of
//! Eq. DispersionDimensionless < 1e-13 at 9 values of κ̃ × 40 wavenumbers, both signs of γ)
//! and `sphere::first_unstable_mode_is_the_brute_force_maximum_over_kappa_1e_8_to_1e4`;
//! ω near 0 — `sphere::omega_near_zero_keeps_relative_accuracy`; the planar double root at
//! the critical point — `planar::double_root_at_the_critical_point` (ω ∝ √ε as the two roots
//! merge); the leaky cutoff — `planar::leaky_cutoff_below_and_above`,
//! `planar_ext::compressible_cutoff_below_above_and_shear_line_approach`; l = 1000 —
//! `sphere::large_l_1000`; huge tensions — `sphere::extreme_tensions_are_errors_or_roots_never_nan`.

use elastocap_dispersion::Error;
use elastocap_dispersion::planar::{self, Params, Tension};
use elastocap_dispersion::sphere;
use num_complex::Complex64;

/// Found by this walk: at q̃ = 5e-324 every term of the residual underflows and the root's
/// reported residual was 0/0 = NaN; now 0 (the equation holds exactly).
#[test]
fn the_residual_at_the_smallest_wavenumber_is_zero_not_nan() {
    let r = Params::active(0.0).solve(5e-324).unwrap();
    assert_eq!((r.residual, r.omega2), (0.0, 0.0), "{r:?}");
    assert_eq!(planar::residual(Tension::Active, 0.0, 5e-324, 0.0), 0.0);
}

const VALUES: [f64; 14] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    -1.0,
    -0.0,
    0.0,
    5e-324,
    1e-300,
    1e-8,
    1.0 / 27.0,
    3.0,
    1e4,
    1e300,
    f64::MAX,
];

static OTHER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

const ORDERS: [u32; 7] = [0, 1, 2, 1000, 1_000_000, 1_000_001, u32::MAX];

/// The value, or `None` for a typed error naming one of `names` (or the leaky cutoff when
/// `leaky`); any other error fails.
fn value_or_named<T>(r: Result<T, Error>, names: &[&str], leaky: bool, what: &str) -> Option<T> {
    match r {
        Ok(v) => Some(v),
        Err(Error::InvalidParameter { name, .. }) => {
            assert!(
                names.contains(&name),
                "{what}: error names {name}, not one of {names:?}"
            );
            None
        }
        Err(Error::NoDecayingRoot { .. }) if leaky => None,
        // Any other error (a solver that did not converge, naming no argument) is counted: the
        // planar walk allows none (κ̃ = 1e300 gave 18 until the cutoff's Newton started at an
        // upper bound of the root).
        Err(e) => {
            OTHER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            eprintln!("{what}: {e}");
            None
        }
    }
}

/// The group velocity's small-q̃ limit is the Rayleigh speed ξ, down to the smallest subnormal
/// q̃ (it was 0/0 = NaN once ω̃² underflowed), and the critical point's double root is a typed
/// error, not NaN.
#[test]
fn group_velocity_keeps_the_rayleigh_limit_and_names_the_cusp() {
    let xi = Params::active(0.0).group_velocity(1e-9).unwrap().re;
    for q in [1e-100, 1e-200, 1e-300, 5e-324] {
        for k in [0.0, 1.0, 1e4] {
            let v = Params::active(k).group_velocity(q).unwrap();
            assert!(
                v.im == 0.0 && (v.re - xi).abs() < 1e-8,
                "q = {q}, κ = {k}: {v}"
            );
        }
    }
    let (qc, kc) = planar::critical_point();
    match Params::active(kc).group_velocity(qc) {
        Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, "q_gamma"),
        Ok(v) => assert!(v.re.is_finite() && v.im.is_finite(), "{v}"),
        Err(e) => panic!("{e}"),
    }
    // Either side of the cusp: v_g = ±c with the same |c|, and the complex step agrees.
    let h = 1e-4;
    let (lo, hi) = (
        Params::active(kc).group_velocity(qc - h).unwrap(),
        Params::active(kc).group_velocity(qc + h).unwrap(),
    );
    assert!(
        lo.re < 0.0 && hi.re > 0.0 && (lo.re + hi.re).abs() < 1e-3 * hi.re,
        "{lo} {hi}"
    );
}

fn finite(w: Complex64) -> bool {
    w.re.is_finite() && w.im.is_finite()
}

#[test]
fn planar_entry_points_on_hostile_arguments() {
    let t0 = std::time::Instant::now();
    let (mut roots, mut errors) = (0, 0);
    for &k in &VALUES {
        for &q in &VALUES {
            for tension in [Tension::Active, Tension::Passive] {
                let p = Params {
                    tension,
                    ..Params::active(k)
                };
                let what = format!("{tension:?} q = {q}, κ = {k}");
                let names = ["q_gamma", "kappa_gamma"];
                match value_or_named(p.solve(q), &names, true, &what) {
                    Some(r) => {
                        roots += 1;
                        assert!(finite(r.omega) && r.omega2.is_finite(), "{what}: {r:?}");
                        // The independent residual, where its own terms are finite.
                        let scale = k * q.powi(5) + q.powi(3);
                        if scale.is_finite() {
                            let res = planar::residual(tension, k, q, r.omega2);
                            assert!(res < 1e-12, "{what}: residual {res:e} ({r:?})");
                        }
                        // The group velocity: finite (the Rayleigh limit down to the smallest
                        // q̃), infinite only at a band edge (ω̃ = 0), never NaN; at the critical
                        // point's double root, a typed error naming q_gamma.
                        if let Some(v) = value_or_named(p.group_velocity(q), &names, true, &what) {
                            assert!(!v.re.is_nan() && !v.im.is_nan(), "{what}: v_g = {v}");
                            assert!(finite(v) || r.omega2 == 0.0, "{what}: v_g = {v}");
                        }
                    }
                    None => errors += 1,
                }
            }
            let what = format!("omega({q}, {k})");
            if let Some(w) = value_or_named(
                planar::omega(q, k),
                &["q_gamma", "kappa_gamma"],
                true,
                &what,
            ) {
                assert!(finite(w), "{what}: {w}");
            }
        }
        // The unstable band: 0 < q_a < q_b, and ω is imaginary (σ > 0) inside it.
        let what = format!("unstable_band({k})");
        if let Some(Some((a, b))) =
            value_or_named(planar::unstable_band(k), &["kappa_gamma"], false, &what)
        {
            // Without bending (κ̃ = 0) the band is unbounded above: (2, ∞).
            assert!(
                a > 0.0 && a < b && (b.is_finite() || k == 0.0),
                "{what}: ({a}, {b})"
            );
            let mid = if b.is_finite() {
                (a * b).sqrt()
            } else {
                2.0 * a
            };
            let w = planar::omega(mid, k).unwrap();
            assert!(w.re == 0.0 && w.im > 0.0, "{what}: ω({mid}) = {w}");
        }
    }
    let other = OTHER.load(std::sync::atomic::Ordering::Relaxed);
    eprintln!("planar: {roots} roots checked, {errors} errors ({other} not naming an argument)");
    assert_eq!(other, 0, "solver errors naming no argument");
    assert!(roots > 50 && errors > 50, "{roots} roots, {errors} errors");
    assert!(t0.elapsed().as_secs_f64() < 20.0, "took {:?}", t0.elapsed());
}

#[test]
fn sphere_entry_points_on_hostile_arguments() {
    let t0 = std::time::Instant::now();
    let mut checked = 0;
    for &l in &ORDERS {
        let gc = value_or_named(
            sphere::critical_tension(l),
            &["l"],
            false,
            &format!("Γ_c({l})"),
        );
        if let Some(g) = gc {
            assert!(g.is_finite() && g < 0.0, "Γ_c({l}) = {g}");
        }
        for &k in &VALUES {
            // Γ_c(l) − κ̃ l(l+1): the closed form of Eq. SphericalGammaShift2.
            let what = format!("threshold_gamma({l}, {k})");
            if let Some(t) = value_or_named(
                sphere::threshold_gamma(l, k),
                &["l", "kappa_r"],
                false,
                &what,
            ) {
                let (Some(g), lf) = (gc, f64::from(l)) else {
                    panic!("{what} = {t} where Γ_c is an error");
                };
                let want = g - k * lf * (lf + 1.0);
                assert!(
                    (t - want).abs() <= 1e-15 * want.abs() || t == want,
                    "{what} = {t}, closed form {want}"
                );
                checked += 1;
            }
            for &g in &VALUES {
                let what = format!("omega({l}, {g}, {k})");
                let names = ["l", "gamma_r", "kappa_r", "gamma_eff"];
                if let Some(w) = value_or_named(sphere::omega(l, g, k), &names, false, &what) {
                    assert!(finite(w), "{what}: {w}");
                    checked += 1;
                }
            }
        }
    }
    // The first unstable mode has the highest threshold among its neighbours.
    for &k in &VALUES {
        let what = format!("first_unstable_mode({k})");
        if let Some((l, g)) =
            value_or_named(sphere::first_unstable_mode(k), &["kappa_r"], false, &what)
        {
            assert_eq!(g, sphere::threshold_gamma(l, k).unwrap(), "{what}");
            for n in [l.saturating_sub(1).max(2), l + 1] {
                if let Ok(t) = sphere::threshold_gamma(n, k) {
                    assert!(t <= g, "{what}: l = {l} has {g}, l = {n} has {t}");
                }
            }
            checked += 1;
        }
    }
    eprintln!("sphere: {checked} values checked");
    assert!(checked > 100, "{checked}");
    assert!(t0.elapsed().as_secs_f64() < 20.0, "took {:?}", t0.elapsed());
}

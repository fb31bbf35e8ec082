//! A first use of `elastocap-dispersion`: when does an active solid go unstable?
//! The half-space (Eq. DispersionDimensionless) and the sphere (Eq. DispersionSphere).
//!
//! `cargo run --release -p elastocap-dispersion --example thresholds`
use elastocap_dispersion::{planar, sphere};

fn main() -> Result<(), elastocap_dispersion::Error> {
    // Half-space: the critical point where the band of unstable wavenumbers is born.
    let (q_star, kappa_star) = planar::critical_point();
    println!("planar critical point: q̃* = {q_star:.12}, κ̃* = {kappa_star:.12} (3 and 1/27)");
    for kappa in [0.02, 1.0 / 27.0, 0.05] {
        match planar::unstable_band(kappa)? {
            Some((a, b)) => println!("  κ̃_γ = {kappa:.4}: unstable for {a:.4} < q̃ < {b:.4}"),
            None => println!("  κ̃_γ = {kappa:.4}: stable at every wavenumber"),
        }
    }
    // A surface wave at q̃ = 1 (stable: real ω̃) and inside the band (imaginary: growth rate).
    println!("  ω̃(q̃ = 1, κ̃ = 0.1) = {}", planar::omega(1.0, 0.1)?);
    println!("  ω̃(q̃ = 3, κ̃ = 0.02) = {}", planar::omega(3.0, 0.02)?);

    // Sphere of radius R: the surface tension γ̃_R = γ/(μR) at which shape mode l goes unstable,
    // and the first mode to go for a given bending rigidity κ̃_R = κ/(μR³).
    for kappa_r in [0.001, 0.01, 0.1] {
        let (l, gamma) = sphere::first_unstable_mode(kappa_r)?;
        println!(
            "sphere κ̃_R = {kappa_r}: mode l = {l} first, at γ̃_R = {gamma:.6} (l = 2 at {:.6})",
            sphere::threshold_gamma(2, kappa_r)?
        );
    }
    Ok(())
}

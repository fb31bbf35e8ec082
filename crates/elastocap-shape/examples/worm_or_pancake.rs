//! A first use of `elastocap-shape`: the nonlinear ellipsoid theory. Which shape does an active
//! Mooney–Rivlin body take past the instability, and where is the critical point?
//!
//! `cargo run --release -p elastocap-shape --example worm_or_pancake`
use elastocap_shape::{MinimaOptions, MooneyRivlinEllipsoid, critical_point};

fn main() -> Result<(), elastocap_shape::Error> {
    let kappa_r = 0.3;
    // The critical point of Eq. Location: the activity and nonlinearity where the worm and
    // pancake branches meet the sphere.
    let (gamma_c, alpha_c) = critical_point(kappa_r)?;
    println!("κ̃_R = {kappa_r}: critical point at γ̃_R* = {gamma_c:.6}, α̃* = {alpha_c:.6}");
    // The local minima of F̃(λ) (λ > 1 a worm, λ < 1 a pancake) beyond it, on both sides of α̃*.
    for alpha in [0.0, alpha_c, 0.9] {
        let body = MooneyRivlinEllipsoid {
            alpha,
            kappa_r,
            gamma_r: gamma_c - 0.3,
            lambda0: 1.0,
        };
        body.validate()?;
        let report = body.minima(&MinimaOptions::default())?;
        print!("  α̃ = {alpha:.3}, γ̃_R = {:.3}:", body.gamma_r);
        for (i, m) in report.minima.iter().enumerate() {
            let mark = if report.global == Some(i) { "*" } else { "" };
            print!("  λ = {:.4} ({:?}){mark}", m.lambda, m.shape);
        }
        println!();
    }
    println!("  (* the global minimum)");
    Ok(())
}

//! A first use of `elastocap-special`: spherical Bessel functions at complex argument, checked
//! against their closed forms, and all orders at one point in one call.
//!
//! `cargo run --release -p elastocap-special --example spherical_bessel`
use elastocap_special::{Complex64, spherical_jn, spherical_jn_orders};

fn main() -> Result<(), elastocap_special::Error> {
    // The argument of the sphere's dispersion relation: q̃ R with a complex frequency.
    let z = Complex64::new(3.5, -1.2);
    // j₀(z) = sin z / z and j₁(z) = sin z / z² − cos z / z.
    let j0 = z.sin() / z;
    let j1 = z.sin() / (z * z) - z.cos() / z;
    println!(
        "j0({z}) = {:.15}   closed form {:.15}",
        spherical_jn(0, z),
        j0
    );
    println!(
        "j1({z}) = {:.15}   closed form {:.15}",
        spherical_jn(1, z),
        j1
    );
    // Every order 0..=l at one z, as the dispersion code needs them (one call, one recurrence).
    let all = spherical_jn_orders(10, z)?;
    for (l, v) in all.iter().enumerate().step_by(2) {
        println!("j{l}({z}) = {v:.6e}");
    }
    // Far beyond the documented orders the answer underflows gracefully, never NaN.
    println!(
        "j1000(5) = {:e}",
        spherical_jn(1000, Complex64::new(5.0, 0.0))
    );
    Ok(())
}

//! Regression checks of the shape area.
//!
//! Two owners share this file: `energy_checks` (ellipsoid energies, Taylor coefficients, critical
//! point, Gent) and `cylinder_checks` (feature sharpening, Fig. 1f).

use super::CheckFn;

/// The checks of this area, by id.
pub(super) fn checks() -> Vec<(&'static str, CheckFn)> {
    energy_checks().into_iter().chain(cylinder_checks()).collect()
}

/// Ellipsoid energies, Landau coefficients, critical point and Gent checks.
fn energy_checks() -> Vec<(&'static str, CheckFn)> {
    vec![]
}

/// Feature-sharpening checks (cylinder and cone).
fn cylinder_checks() -> Vec<(&'static str, CheckFn)> {
    vec![]
}

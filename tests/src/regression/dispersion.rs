//! Regression checks of the dispersion area: `planar.*` (planar half-space) and `sphere.*`
//! (spherical droplet), each owned by its own section below.

use super::CheckFn;

/// The checks of this area, by id.
pub(super) fn checks() -> Vec<(&'static str, CheckFn)> {
    let mut v = planar_checks();
    v.extend(sphere_checks());
    v
}

// ---------------------------------------------------------------------------------------------
// Planar half-space (`planar.*`)
// ---------------------------------------------------------------------------------------------

fn planar_checks() -> Vec<(&'static str, CheckFn)> {
    vec![]
}

// ---------------------------------------------------------------------------------------------
// Spherical droplet (`sphere.*`)
// ---------------------------------------------------------------------------------------------

fn sphere_checks() -> Vec<(&'static str, CheckFn)> {
    vec![]
}

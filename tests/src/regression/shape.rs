//! Regression checks of the shape area.

use super::CheckFn;

/// The checks of this area, by id.
pub(super) fn checks() -> Vec<(&'static str, CheckFn)> {
    vec![]
}

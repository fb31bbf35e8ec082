//! One step of the run as a row: the columns of `series.csv` and the fields of each entry of
//! `steps` in `series.json`, from one list so the two cannot drift apart.

use elastocap_springs::continuum::{gamma_r, paper_gamma};
use elastocap_springs::sweep::StepRecord;
use serde_json::Value;

use crate::output::json_num;

/// The columns of `series.csv`, in order (a contract: scripts read them by name; new columns
/// are only ever appended).
pub const COLUMNS: [&str; 28] = [
    "lambda_m",
    "converged",
    "gradient_inf",
    "iterations",
    "seconds",
    "axis_1",
    "axis_2",
    "axis_3",
    "shape",
    "gamma_r_paper",
    "gamma_r_stress",
    "energy",
    "volume_change",
    "branch",
    "substeps",
    "stop",
    "lowest_eigenvalue",
    "inverted_cells",
    "lambda",
    "snap_through",
    "e_bulk_springs",
    "e_surface_springs",
    "e_area_tension",
    "e_bending",
    "e_volume",
    "fit_rms",
    "fold_from",
    "fold_to",
];

/// The value in `shape` when the ellipsoid fit failed.
pub const FIT_FAILED: &str = "fit_failed";

/// One cell of a row.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    /// A number; `None` is a missing value (an empty CSV cell, JSON `null`).
    Num(Option<f64>),
    /// A count.
    Count(usize),
    /// A flag, `true` / `false`.
    Flag(bool),
    /// A name (shape, branch, stop reason).
    Name(&'static str),
}

impl Cell {
    /// The CSV text: numbers in Rust's shortest round-trip form, empty when missing.
    pub fn csv(&self) -> String {
        match self {
            Cell::Num(Some(x)) => x.to_string(),
            Cell::Num(None) => String::new(),
            Cell::Count(n) => n.to_string(),
            Cell::Flag(b) => b.to_string(),
            Cell::Name(s) => (*s).to_string(),
        }
    }

    /// The JSON value (`null` when missing or not finite).
    pub fn json(&self) -> Value {
        match self {
            Cell::Num(Some(x)) => json_num(*x),
            Cell::Num(None) => Value::Null,
            Cell::Count(n) => Value::from(*n),
            Cell::Flag(b) => Value::Bool(*b),
            Cell::Name(s) => Value::from(*s),
        }
    }
}

/// What turns a step into the continuum's numbers: k_m, the nominal edge a of
/// Eq. lambdamtogamma, μ and the radius R.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mapping {
    /// k_m.
    pub k_m: f64,
    /// Nominal edge a.
    pub edge: f64,
    /// μ of γ̃_R = γ/(μR).
    pub mu: f64,
    /// R.
    pub radius: f64,
}

impl Mapping {
    /// γ̃_R by Eq. lambdamtogamma as printed, with the sign of an active (dilational) surface:
    /// −|γ|/(μR), |γ| = (2√3/a²) k_m (1 + 2/λ_m³).
    pub fn gamma_r_paper(&self, lambda_m: f64) -> f64 {
        -gamma_r(
            paper_gamma(self.k_m, self.edge, lambda_m),
            self.mu,
            self.radius,
        )
    }
}

/// The cells of one step, in the order of [`COLUMNS`].
pub fn cells(rec: &StepRecord, map: &Mapping) -> Vec<Cell> {
    let fit = rec.fit.as_ref().ok();
    let axis = |k: usize| Cell::Num(fit.map(|f| f.semi_axes[k]));
    let e = &rec.energies;
    vec![
        Cell::Num(Some(rec.lambda_m)),
        Cell::Flag(rec.report.converged),
        Cell::Num(Some(rec.report.gradient_inf)),
        Cell::Count(rec.iterations),
        Cell::Num(Some(rec.seconds)),
        axis(0),
        axis(1),
        axis(2),
        Cell::Name(fit.map_or(FIT_FAILED, |f| f.shape.as_str())),
        Cell::Num(Some(map.gamma_r_paper(rec.lambda_m))),
        Cell::Num(Some(gamma_r(rec.gamma_stress, map.mu, map.radius))),
        Cell::Num(Some(e.total())),
        Cell::Num(Some(rec.volume_change)),
        Cell::Name(rec.branch.as_str()),
        Cell::Count(rec.substeps),
        Cell::Name(rec.report.stop.as_str()),
        Cell::Num(rec.report.lowest_eigenvalue),
        Cell::Count(rec.inverted_cells),
        Cell::Num(rec.fitted_lambda()),
        Cell::Flag(rec.snap_through),
        Cell::Num(Some(e.bulk_springs)),
        Cell::Num(Some(e.surface_springs)),
        Cell::Num(e.area_tension),
        Cell::Num(e.bending),
        Cell::Num(e.volume),
        Cell::Num(fit.map(|f| f.rms_residual)),
        Cell::Num(rec.fold.map(|f| f.0)),
        Cell::Num(rec.fold.map(|f| f.1)),
    ]
}

/// The CSV header line (with its newline).
pub fn csv_header() -> String {
    COLUMNS.join(",") + "\n"
}

/// One CSV line (with its newline).
pub fn csv_line(cells: &[Cell]) -> String {
    cells.iter().map(Cell::csv).collect::<Vec<_>>().join(",") + "\n"
}

/// One entry of `steps` in `series.json`: `index`, the columns, the VTU file (or `null`) and,
/// when the fit failed, why.
pub fn json_step(rec: &StepRecord, cells: &[Cell], vtu: Option<&str>) -> Value {
    let mut m = serde_json::Map::new();
    m.insert("index".into(), Value::from(rec.index));
    for (name, cell) in COLUMNS.iter().zip(cells) {
        m.insert((*name).into(), cell.json());
    }
    m.insert("vtu".into(), vtu.map_or(Value::Null, Value::from));
    m.insert(
        "fit_error".into(),
        rec.fit
            .as_ref()
            .err()
            .map_or(Value::Null, |e| Value::from(e.as_str())),
    );
    Value::Object(m)
}

/// Units and meaning of the columns, for `series.json` and `docs/scenes.md`.
pub fn units() -> Value {
    serde_json::json!({
        "lambda_m": "activity: extension of the surface springs in the undeformed mesh (1 passive)",
        "converged": "the relaxation reached solver.gradient_tol",
        "gradient_inf": "‖g‖∞ over the free dofs, energy per length unit",
        "iterations": "Newton steps over all sub-steps",
        "seconds": "wall time of the step",
        "axis_1": "smallest semi-axis of the ellipsoid fitted to the boundary vertices, length unit",
        "axis_2": "middle semi-axis, length unit",
        "axis_3": "largest semi-axis, length unit",
        "shape": "sphere, prolate (worm), oblate (pancake), triaxial, or fit_failed",
        "gamma_r_paper": "γ̃_R = −|γ|/(μR), |γ| by Eq. lambdamtogamma with the nominal edge a",
        "gamma_r_stress": "γ̃_R = γ/(μR), γ the surface stress of the model's own network",
        "energy": "total energy F of Eq. MicroscopicEnergy, energy unit of k_m",
        "volume_change": "ΣV/ΣV⁰ − 1",
        "branch": "forward (from → to) or back",
        "substeps": "relaxations taken to reach this grid point",
        "stop": "why the last relaxation stopped",
        "lowest_eigenvalue": "estimate of the lowest eigenvalue of the reduced Hessian",
        "inverted_cells": "cells with signed volume ≤ 0",
        "lambda": "fitted stretch λ: the odd semi-axis over (abc)^(1/3) (> 1 prolate, < 1 oblate); empty when triaxial or the fit failed",
        "snap_through": "the shape jumped within the smallest sub-step",
        "e_bulk_springs": "energy of the bulk springs",
        "e_surface_springs": "energy of the surface springs",
        "e_area_tension": "area-tension energy (surface_model area_tension only)",
        "e_bending": "bending energy (κ_m > 0 only)",
        "e_volume": "volume penalty (B_m > 0 only)",
        "fit_rms": "RMS radial residual of the ellipsoid fit, length unit",
        "fold_from": "snap-through steps: the last λ_m still on the old branch",
        "fold_to": "snap-through steps: the first λ_m on the new branch (the fold lies between)",
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_print_as_documented() {
        assert_eq!(Cell::Num(None).csv(), "");
        assert_eq!(Cell::Num(Some(0.1)).csv(), "0.1");
        assert_eq!(Cell::Flag(false).csv(), "false");
        assert_eq!(Cell::Num(Some(f64::NAN)).json(), Value::Null);
        assert_eq!(
            csv_line(&[Cell::Count(3), Cell::Name("sphere")]),
            "3,sphere\n"
        );
        assert!(csv_header().starts_with("lambda_m,converged,gradient_inf,"));
        let documented = units();
        for c in COLUMNS {
            assert!(documented.get(c).is_some(), "{c} has no unit");
        }
    }

    #[test]
    fn paper_mapping_is_negative_and_scaled() {
        let m = Mapping {
            k_m: 0.013,
            edge: 0.2,
            mu: 4.0,
            radius: 2.0,
        };
        let g = paper_gamma(0.013, 0.2, 0.5);
        assert_eq!(m.gamma_r_paper(0.5), -g / 8.0);
    }
}

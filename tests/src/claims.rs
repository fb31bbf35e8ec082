//! The table of the paper's quantitative claims: `tests/data/claims.json` joined with
//! `tests/data/regression.json`, rendered to `docs/results.md`.
//!
//! Each entry of `claims.json` ([`Claim`]) says what the paper claims, where, the value it prints,
//! and what guards our side of it: a regression id (our value is that check's expected value, so
//! the table cannot drift from the code) and/or a `cargo test` named `path::test_name`. "ours"
//! and "difference" are not stored: they come from the linked regression. A claim without a
//! regression may carry an `ours` string instead: a value quoted from its test or from
//! `docs/springs.md` (the note names the source), or the corrected formula of a claim found
//! wrong. An optional `paper_tol` widens the agreement test for values the paper prints rounded
//! ("≈ 0.72") or as a limit reached only asymptotically.
//!
//! [`validate`] checks every entry against the regression file, the scene list, the headings of
//! `docs/paper-corrections.md` and the test functions in the tree, and that each status agrees
//! with the numbers: a `reproduced` claim with a printed value lies within tolerance of it, a
//! `differs` or `wrong` one does not. [`render`] produces `docs/results.md` deterministically;
//! `cargo xtask claims` writes it and `tests/tests/claims.rs` fails when the committed file is
//! stale.

use crate::regression;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The scenes of `cargo xtask list` a claim may name.
pub const SCENES: &[&str] = &[
    "special-functions",
    "fig2b",
    "fig2c",
    "fig2d",
    "fig2e",
    "fig2f",
    "fig3a",
    "fig3b",
    "fig3c",
    "fig3f",
    "figS-varying-kappa",
    "figS-gent",
    "fig1f",
    "fig3d",
    "fig3e",
    "conventions",
    "universality",
    "cone-sharpening",
    "continuum-limit",
    "spectrum",
    "figS-mesh",
];

/// Places in the paper a claim's `where` may start with, in the order they appear in
/// `active-elastocapillarity.tex` (main text, figure captions where the figures stand, Methods,
/// Methods figures). The table is sorted by the longest of these that `where` starts with.
pub const LOCATIONS: &[&str] = &[
    "Abstract",
    "Introduction",
    "Introduction, Experimental Realizations",
    "Fig. 1",
    "Fig. 1a",
    "Fig. 1b",
    "Fig. 1c",
    "Fig. 1d",
    "Fig. 1e",
    "Fig. 1f",
    "Fig. 1g",
    "Results",
    "Results, Continuum Theory",
    "Fig. 2",
    "Fig. 2a",
    "Fig. 2b",
    "Fig. 2c",
    "Fig. 2d",
    "Fig. 2e",
    "Fig. 2f",
    "Eq. StressMatch",
    "Results, Tuneable Instabilities",
    "Fig. 3",
    "Fig. 3a",
    "Fig. 3b",
    "Fig. 3c",
    "Fig. 3d",
    "Fig. 3e",
    "Fig. 3f",
    "Results, Nonlinear Elasticity",
    "Eq. NonlinearFreeEnergy",
    "Eq. LandauFreeEnergy",
    "Discussion",
    "Methods, Feature sharpening",
    "Eq. CylinderStretch",
    "Eq. Zintermsofz",
    "Eq. rhointermsofz",
    "Eq. cusp",
    "Methods, Viscosity",
    "Methods, Bulk dispersion",
    "Eq. DispersionBulkDispersion",
    "Eq. DispersionBulkDispersionAsymptotic",
    "Methods, Droplet",
    "Eq. SphericalStressMatch",
    "Eq. SphericalGammaShift",
    "Eq. SphericalGammaShift2",
    "Eq. DispersionSphere",
    "Methods, Half space",
    "Eq. NoStressPlanar",
    "Eq. Compressible",
    "Eq. Incompressible",
    "Eq. Dispersion",
    "Eq. DispersionDimensionless",
    "Eq. zeros",
    "Eq. qkcrit",
    "Methods, Explicit vs external",
    "Eq. approach1",
    "Eq. approach2",
    "Methods, Nonlinear theory",
    "Eq. elastic1",
    "Eq. Fel",
    "Eq. AEllipsoid",
    "Eq. Fbend",
    "Eq. EllipsoidTaylor",
    "Eq. Location",
    "Eq. EllipsoidLandau",
    "Methods, Landau coefficients",
    "Methods, Gent",
    "Eq. Gent",
    "Eq. GentExpansion",
    "Methods, Microscopic Model",
    "Eq. MicroscopicEnergySpring",
    "Eq. DiscreteBending",
    "Eq. DimensionalAnalysis",
    "Eq. kappamtokappa",
    "Eq. lambdamtogamma",
    "Methods, Numerical Methods",
    "Fig. VaryingKappa",
    "Fig. PhasePlaneGent",
    "Fig. MicroscopicModel",
];

/// How a claim stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Status {
    /// A regression or test checks our value against the paper's within a stated tolerance.
    #[serde(rename = "reproduced")]
    Reproduced,
    /// We get another value and know why.
    #[serde(rename = "differs")]
    Differs,
    /// We showed the paper's formula or value is in error (entry in `docs/paper-corrections.md`).
    #[serde(rename = "wrong")]
    Wrong,
    /// Not reproduced yet; the note says why.
    #[serde(rename = "not reproduced")]
    NotReproduced,
    /// A schematic panel: nothing to compute.
    #[serde(rename = "schematic")]
    Schematic,
}

impl Status {
    /// Every status, in the order of the summary.
    pub const ALL: [Status; 5] = [
        Status::Reproduced,
        Status::Differs,
        Status::Wrong,
        Status::NotReproduced,
        Status::Schematic,
    ];

    /// The name used in `claims.json`.
    pub fn name(self) -> &'static str {
        match self {
            Status::Reproduced => "reproduced",
            Status::Differs => "differs",
            Status::Wrong => "wrong",
            Status::NotReproduced => "not reproduced",
            Status::Schematic => "schematic",
        }
    }
}

/// One entry of `tests/data/claims.json`.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Claim {
    /// Unique dotted id, e.g. `planar.kappa_star`.
    pub id: String,
    /// What is claimed, in our words.
    pub claim: String,
    /// Where the paper states it; starts with one of [`LOCATIONS`].
    #[serde(rename = "where")]
    pub where_: String,
    /// The paper's value as printed.
    pub paper: String,
    /// The paper's value as a number, where it prints one.
    pub paper_value: Option<f64>,
    /// The id in `tests/data/regression.json` whose expected value is ours.
    pub regression: Option<String>,
    /// `path::test_name` of a cargo test that guards the claim.
    pub test: Option<String>,
    /// How the claim stands.
    pub status: Status,
    /// Heading anchor in `docs/paper-corrections.md`.
    pub correction: Option<String>,
    /// The `cargo xtask reproduce` scene that shows it.
    pub scene: Option<String>,
    /// Short reason or context.
    pub note: String,
    /// Our value in words, for a claim without a regression: quoted from its test or from
    /// `docs/springs.md`, or the corrected formula (optional).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ours: Option<String>,
    /// How far ours may lie from `paper_value` and still agree, for values the paper prints
    /// rounded or as a scaling (optional; default: the regression's own tolerance).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub paper_tol: Option<f64>,
}

/// The workspace root (the tests crate sits one level below it).
pub fn workspace_root() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    dir.parent().map(Path::to_path_buf).unwrap_or(dir)
}

/// Path of the committed claims file.
pub fn data_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/claims.json")
}

/// Path of the generated table.
pub fn results_path() -> PathBuf {
    workspace_root().join("docs/results.md")
}

/// Path of the corrections the claims link to.
pub fn corrections_path() -> PathBuf {
    workspace_root().join("docs/paper-corrections.md")
}

/// Reads the committed claims.
pub fn load() -> Result<Vec<Claim>, String> {
    let path = data_path();
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// The GitHub anchor of a markdown heading: lower case, punctuation dropped, spaces to `-`.
pub fn anchor(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The anchors of every heading of a markdown text.
pub fn heading_anchors(markdown: &str) -> BTreeSet<String> {
    markdown
        .lines()
        .filter(|l| l.starts_with('#'))
        .map(|l| anchor(l.trim_start_matches('#')))
        .collect()
}

/// Index in [`LOCATIONS`] of the longest location `where_` starts with.
pub fn location_index(where_: &str) -> Option<usize> {
    LOCATIONS
        .iter()
        .enumerate()
        .filter(|(_, loc)| {
            where_.starts_with(**loc)
                && where_[loc.len()..]
                    .chars()
                    .next()
                    .is_none_or(|c| !c.is_alphanumeric())
        })
        .max_by_key(|(_, loc)| loc.len())
        .map(|(i, _)| i)
}

/// Whether `ours` agrees with `paper` within `tol`.
fn agrees(ours: f64, paper: f64, tol: f64) -> bool {
    ours.is_finite() && (ours - paper).abs() <= tol
}

/// The tolerance a claim's value is judged by: `paper_tol`, else the regression's own.
fn tolerance(c: &Claim, r: &regression::Entry) -> f64 {
    c.paper_tol.unwrap_or(r.abs_tol + r.rel_tol * r.value.abs())
}

/// Whether `file` (relative to the workspace root) defines `fn name`.
fn test_exists(root: &Path, spec: &str) -> Result<(), String> {
    let (file, name) = spec
        .rsplit_once("::")
        .ok_or_else(|| format!("test `{spec}` is not of the form path::test_name"))?;
    let text = std::fs::read_to_string(root.join(file))
        .map_err(|e| format!("test `{spec}`: cannot read {file}: {e}"))?;
    let needle = format!("fn {name}(");
    if text.contains(&needle) {
        Ok(())
    } else {
        Err(format!("test `{spec}`: no `fn {name}(` in {file}"))
    }
}

/// Checks every claim; returns one message per problem (empty when all is well).
pub fn validate(claims: &[Claim], entries: &[regression::Entry]) -> Vec<String> {
    let root = workspace_root();
    let anchors = match std::fs::read_to_string(corrections_path()) {
        Ok(t) => heading_anchors(&t),
        Err(e) => return vec![format!("{}: {e}", corrections_path().display())],
    };
    let by_id: BTreeMap<&str, &regression::Entry> =
        entries.iter().map(|e| (e.id.as_str(), e)).collect();
    let mut problems = Vec::new();
    let mut seen = BTreeSet::new();
    for c in claims {
        let mut bad = |msg: String| problems.push(format!("claim `{}`: {msg}", c.id));
        if !seen.insert(c.id.as_str()) {
            bad("id is not unique".into());
        }
        if c.id.is_empty()
            || !c.id.contains('.')
            || !c
                .id
                .chars()
                .all(|ch| ch.is_ascii_alphanumeric() || "._-".contains(ch))
        {
            bad("id must be dotted ASCII (letters, digits, `.`, `_`, `-`)".into());
        }
        for (field, text) in [("claim", &c.claim), ("paper", &c.paper), ("note", &c.note)] {
            if text.trim().is_empty() {
                bad(format!("`{field}` is empty"));
            }
        }
        if location_index(&c.where_).is_none() {
            bad(format!(
                "`where` = {:?} does not start with a known place of the paper (claims::LOCATIONS)",
                c.where_
            ));
        }
        if let Some(s) = c.scene.as_ref().filter(|s| !SCENES.contains(&s.as_str())) {
            bad(format!(
                "scene `{s}` is not a scene of `cargo xtask list` ({})",
                SCENES.join(", ")
            ));
        }
        if let Some(a) = c.correction.as_ref().filter(|a| !anchors.contains(*a)) {
            bad(format!(
                "correction `{a}` is not a heading anchor of docs/paper-corrections.md ({})",
                anchors.iter().cloned().collect::<Vec<_>>().join(", ")
            ));
        }
        if let Some(Err(e)) = c.test.as_ref().map(|t| test_exists(&root, t)) {
            bad(e);
        }
        let reg = match &c.regression {
            Some(id) => match by_id.get(id.as_str()) {
                Some(r) => Some(*r),
                None => {
                    bad(format!(
                        "regression `{id}` is not in tests/data/regression.json"
                    ));
                    None
                }
            },
            None => None,
        };
        if reg.is_some() && c.ours.is_some() {
            bad(
                "`ours` is for claims without a regression (ours is the regression's value)".into(),
            );
        }
        if c.paper_tol.is_some_and(|t| !(t.is_finite() && t >= 0.0)) {
            bad("`paper_tol` must be finite and ≥ 0".into());
        }
        if c.paper_tol.is_some() && (reg.is_none() || c.paper_value.is_none()) {
            bad("`paper_tol` needs both a regression and a paper_value".into());
        }
        match c.status {
            Status::Reproduced => {
                if reg.is_none() && c.test.is_none() {
                    bad("`reproduced` needs a regression or a test that checks it".into());
                }
            }
            Status::Wrong => {
                // The entry in docs/paper-corrections.md names the test (or derivation script)
                // that decides it.
                if c.correction.is_none() {
                    bad("`wrong` needs its entry in docs/paper-corrections.md".into());
                }
            }
            Status::Differs => {
                if reg.is_none() && c.test.is_none() && c.ours.is_none() {
                    bad("`differs` needs our value: a regression, a test or `ours`".into());
                }
            }
            Status::NotReproduced => {}
            Status::Schematic => {
                if reg.is_some() || c.paper_value.is_some() {
                    bad("a `schematic` claim has no value to check".into());
                }
            }
        }
        if let (Some(r), Some(p)) = (reg, c.paper_value) {
            let tol = tolerance(c, r);
            let ok = agrees(r.value, p, tol);
            match c.status {
                Status::Reproduced if !ok => bad(format!(
                    "marked reproduced but ours {} is {} from the paper's {p}, beyond the tolerance {tol:e}",
                    r.value,
                    r.value - p
                )),
                Status::Differs | Status::Wrong if ok => bad(format!(
                    "marked {} but ours {} agrees with the paper's {p} within {tol:e}",
                    c.status.name(),
                    r.value
                )),
                _ => {}
            }
        }
        if !c.paper_value.is_none_or(f64::is_finite) {
            bad("`paper_value` must be finite".into());
        }
    }
    problems
}

/// `v` to `n` significant digits, trailing zeros dropped; scientific outside [1e-4, 1e6).
pub fn sig(v: f64, n: usize) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if !v.is_finite() {
        return format!("{v}");
    }
    let a = v.abs();
    let s = if (1e-4..1e6).contains(&a) {
        let exp = a.log10().floor() as i64;
        let decimals = (n as i64 - 1 - exp).max(0) as usize;
        let s = format!("{v:.decimals$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        let s = format!("{:.*e}", n.saturating_sub(1), v);
        match s.split_once('e') {
            Some((m, e)) if m.contains('.') => {
                format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'))
            }
            _ => s,
        }
    };
    s.replace('-', "−")
}

fn cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

/// Renders `docs/results.md` from the two committed files.
///
/// # Errors
/// When a file cannot be read or a claim is invalid ([`validate`]).
pub fn render() -> Result<String, String> {
    let claims = load()?;
    let entries = regression::load()?;
    let problems = validate(&claims, &entries);
    if !problems.is_empty() {
        return Err(format!(
            "{} invalid claim(s) in {}:\n{}",
            problems.len(),
            data_path().display(),
            problems.join("\n")
        ));
    }
    Ok(render_table(&claims, &entries))
}

fn render_table(claims: &[Claim], entries: &[regression::Entry]) -> String {
    let by_id: BTreeMap<&str, &regression::Entry> =
        entries.iter().map(|e| (e.id.as_str(), e)).collect();
    let mut sorted: Vec<&Claim> = claims.iter().collect();
    // Stable: claims at the same place keep the order of claims.json.
    sorted.sort_by_key(|c| location_index(&c.where_).unwrap_or(usize::MAX));

    let mut out = String::new();
    out.push_str("# The paper's claims: what we reproduce\n\n");
    out.push_str(
        "<!-- Generated by `cargo xtask claims` from tests/data/claims.json and \
         tests/data/regression.json. Do not edit by hand. -->\n\n",
    );
    out.push_str(
        "Generated by `cargo xtask claims` from `tests/data/claims.json` (the claims) and \
         `tests/data/regression.json` (our values); do not edit by hand. \
         `cargo test -p elastocap-tests --test claims` fails when this file is stale or a claim \
         is invalid.\n\n",
    );
    out.push_str(
        "Every quantitative claim of *Active elastocapillarity in soft solids with negative \
         surface tension* (main text, captions and Methods), in the order of the paper. \
         **ours** is the expected value of the linked regression check in \
         `tests/data/regression.json`, which `cargo xtask regress` recomputes from the code and \
         requires within the tolerance shown after ± (omitted where below 1e-6 relative); rows \
         without a regression quote the test or `docs/springs.md` (as the note says) or, for \
         a formula found wrong, give the corrected one. \
         **difference** is ours − paper (relative in brackets). **reproduced**: a regression or test checks our value against the \
         paper's within a stated tolerance (for values the paper prints rounded or as a \
         scaling, the tolerance in the note); **differs**: we get another value and know why; \
         **wrong**: we showed the printed formula or value is in error \
         ([corrections](paper-corrections.md)); **not reproduced**: not computed yet, and why; \
         **schematic**: a drawing, nothing to compute.\n\n",
    );
    out.push_str("## Summary\n\n| status | claims |\n|---|---:|\n");
    for s in Status::ALL {
        let n = claims.iter().filter(|c| c.status == s).count();
        let _ = writeln!(out, "| {} | {n} |", s.name());
    }
    let _ = writeln!(out, "| **total** | **{}** |\n", claims.len());

    out.push_str("## Claims\n\n");
    out.push_str(
        "| # | claim | where | paper | ours | difference | guarded by | status | note |\n",
    );
    out.push_str("|---:|---|---|---|---|---|---|---|---|\n");
    for (i, c) in sorted.iter().enumerate() {
        let reg = c
            .regression
            .as_deref()
            .and_then(|id| by_id.get(id).copied());
        let ours = match (reg, &c.ours) {
            (Some(r), _) => {
                // Show the check's tolerance where it is not negligible (simulations, scalings).
                let tol = r.abs_tol + r.rel_tol * r.value.abs();
                if tol > 1e-6 * r.value.abs().max(1e-300) {
                    format!("{} ± {}", sig(r.value, 10), sig(tol, 2))
                } else {
                    sig(r.value, 10)
                }
            }
            (None, Some(s)) => cell(s),
            (None, None) => "—".into(),
        };
        let diff = match (reg, c.paper_value) {
            (Some(r), Some(p)) => {
                let d = r.value - p;
                if d == 0.0 {
                    "0".into()
                } else if p != 0.0 {
                    format!("{} ({} %)", sig(d, 3), sig(100.0 * d / p.abs(), 3))
                } else {
                    sig(d, 3)
                }
            }
            _ => "—".into(),
        };
        let mut guard = Vec::new();
        if let Some(r) = &c.regression {
            guard.push(format!("`{r}`"));
        }
        if let Some(t) = &c.test {
            guard.push(format!("`{t}`"));
        }
        if let Some(s) = &c.scene {
            guard.push(format!("scene `{s}`"));
        }
        let guard = if guard.is_empty() {
            "—".into()
        } else {
            guard.join("<br>")
        };
        let status = match &c.correction {
            Some(a) => format!(
                "**{}** ([correction](paper-corrections.md#{a}))",
                c.status.name()
            ),
            None => format!("**{}**", c.status.name()),
        };
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            i + 1,
            cell(&c.claim),
            cell(&c.where_),
            cell(&c.paper),
            ours,
            diff,
            guard,
            status,
            cell(&c.note)
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn anchors_follow_github() {
        assert_eq!(anchor(" Planar half-space"), "planar-half-space");
        assert_eq!(
            anchor("Cross-checks between sections"),
            "cross-checks-between-sections"
        );
        assert_eq!(anchor("Eq. (1): a, b"), "eq-1-a-b");
    }

    #[test]
    fn locations_take_the_longest_prefix() {
        let i = |s| location_index(s).map(|i| LOCATIONS[i]);
        assert_eq!(i("Eq. DispersionSphere"), Some("Eq. DispersionSphere"));
        assert_eq!(i("Eq. Dispersion; Methods"), Some("Eq. Dispersion"));
        assert_eq!(i("Fig. 2e caption"), Some("Fig. 2e"));
        assert_eq!(i("Fig. 2 caption"), Some("Fig. 2"));
        assert_eq!(i("Eq. Dispersionx"), None);
        assert_eq!(i("Somewhere"), None);
    }

    #[test]
    fn significant_digits() {
        assert_eq!(sig(3.0, 10), "3");
        assert_eq!(sig(0.04900348568877607, 6), "0.0490035");
        assert_eq!(sig(-0.95, 10), "−0.95");
        assert_eq!(sig(62996052.49474366, 4), "6.3e7");
        assert_eq!(sig(1.5874010519681994e-8, 3), "1.59e−8");
        assert_eq!(sig(0.0, 3), "0");
    }
}

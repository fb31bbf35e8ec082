//! Structural rules of the workspace, read from `cargo metadata`: library crates never pull in
//! plotting, CLI or progress-bar crates, and elastocap crates depend on each other one way only.

use anyhow::{Context, bail};
use serde_json::Value;
use std::process::Command;

/// Crates that belong in `xtask` only.
const APP_ONLY: &[&str] = &["plotters", "clap", "indicatif", "anyhow"];

/// For each library crate, the elastocap crates it may depend on (normal dependencies).
const ALLOWED: &[(&str, &[&str])] = &[
    ("elastocap-special", &[]),
    ("elastocap-dispersion", &["elastocap-special"]),
    ("elastocap-shape", &["elastocap-special"]),
    ("elastocap-mesh", &[]),
    (
        "elastocap-springs",
        &["elastocap-special", "elastocap-shape", "elastocap-mesh"],
    ),
];

/// Runs the checks; errors list every violation.
pub fn run() -> anyhow::Result<()> {
    let out = Command::new(env!("CARGO"))
        .args(["metadata", "--format-version", "1", "--no-deps"])
        .output()
        .context("cargo metadata")?;
    if !out.status.success() {
        bail!(
            "cargo metadata failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let meta: Value = serde_json::from_slice(&out.stdout)?;
    let violations = check(&meta);
    if violations.is_empty() {
        println!("tidy: ok");
        Ok(())
    } else {
        for v in &violations {
            eprintln!("tidy: {v}");
        }
        bail!("{} tidy violation(s)", violations.len())
    }
}

fn check(meta: &Value) -> Vec<String> {
    let mut v = Vec::new();
    let packages = meta["packages"].as_array().cloned().unwrap_or_default();
    for p in &packages {
        let name = p["name"].as_str().unwrap_or("");
        let manifest = p["manifest_path"].as_str().unwrap_or("");
        let is_lib = manifest.contains("/crates/");
        if is_lib && !name.starts_with("elastocap-") {
            v.push(format!(
                "{name}: crates under crates/ are named elastocap-<concept>"
            ));
        }
        if is_lib && !manifest.ends_with(&format!("/crates/{name}/Cargo.toml")) {
            v.push(format!(
                "{name}: the directory name must equal the package name"
            ));
        }
        for d in p["dependencies"].as_array().into_iter().flatten() {
            let dep = d["name"].as_str().unwrap_or("");
            let normal = d["kind"].is_null();
            if is_lib && normal && APP_ONLY.contains(&dep) {
                v.push(format!(
                    "{name} depends on {dep}, which belongs in xtask only"
                ));
            }
            if dep == "xtask" {
                v.push(format!(
                    "{name} depends on xtask; nothing sits on top of xtask"
                ));
            }
            if is_lib && normal && dep.starts_with("elastocap-") {
                match ALLOWED.iter().find(|(n, _)| *n == name) {
                    Some((_, ok)) if ok.contains(&dep) => {}
                    Some(_) => v.push(format!(
                        "{name} may not depend on {dep} (dependencies point one way)"
                    )),
                    None => v.push(format!("{name} is not listed in tidy's dependency rules")),
                }
            }
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_plotting_in_a_library_and_upward_edges() {
        let meta = serde_json::json!({"packages": [
            {"name": "elastocap-special", "manifest_path": "/w/crates/elastocap-special/Cargo.toml",
             "dependencies": [{"name": "plotters", "kind": null}, {"name": "elastocap-shape", "kind": null}]},
            {"name": "elastocap-shape", "manifest_path": "/w/crates/elastocap-shape/Cargo.toml",
             "dependencies": [{"name": "elastocap-special", "kind": null}, {"name": "proptest", "kind": "dev"}]}
        ]});
        let v = check(&meta);
        assert_eq!(v.len(), 2, "{v:?}");
        assert!(v[0].contains("plotters"));
        assert!(v[1].contains("may not depend"));
    }

    #[test]
    fn this_workspace_is_tidy() {
        run().expect("workspace rules hold");
    }
}

//! Structural rules of the workspace, read from `cargo metadata`.
//!
//! Crates under `crates/` have one of three roles:
//! - physics libraries (`elastocap-special`, `-dispersion`, `-shape`, `-mesh`, `-springs`, and any
//!   new `elastocap-<concept>`): never pull in plotting, CLI, progress-bar or `anyhow` crates,
//!   depend on each other one way only (`ALLOWED`), and never depend on `elastocap-plot`
//!   (not even as a dev- or build-dependency);
//! - the presentation crate `elastocap-plot`: may use plotters, plotters-backend and anyhow but
//!   not clap or indicatif, and depends on no elastocap crate;
//! - the program `elastocap` (`crates/elastocap`): an application like `xtask`, free to use
//!   every library, `elastocap-plot` and the application crates.
//!
//! Nothing depends on `xtask` or on the `elastocap` program.
//!
//! Source rules, over every Rust file of the workspace:
//! - file size ([`size`]): no file over 700 lines without a `//! Size: <reason>` line at its
//!   top (or, until its owner writes one, an entry in [`size::ALLOW`]);
//! - module cycles ([`modules`]): no two modules of a crate depend on each other, directly or
//!   through others.

pub mod modules;
pub mod size;

use anyhow::{Context, bail};
use serde_json::Value;
use std::process::Command;

/// Crates that belong in applications (`xtask`, the `elastocap` program) only.
const APP_ONLY: &[&str] = &[
    "plotters",
    "plotters-backend",
    "clap",
    "indicatif",
    "anyhow",
];

/// The presentation crate: pictures for the applications, never used by a physics library.
const PLOT: &str = "elastocap-plot";

/// Of [`APP_ONLY`], what the presentation crate [`PLOT`] may use.
const PLOT_MAY_USE: &[&str] = &["plotters", "plotters-backend", "anyhow"];

/// The program crate (`crates/elastocap`): an application nothing depends on.
const PROGRAM: &str = "elastocap";

/// For each physics library crate, the elastocap crates it may depend on (normal dependencies).
const ALLOWED: &[(&str, &[&str])] = &[
    ("elastocap-special", &[]),
    ("elastocap-dispersion", &["elastocap-special"]),
    ("elastocap-shape", &["elastocap-special"]),
    ("elastocap-mesh", &[]),
    (
        "elastocap-springs",
        &[
            "elastocap-special",
            "elastocap-dispersion",
            "elastocap-shape",
            "elastocap-mesh",
        ],
    ),
];

/// What a workspace package is, for the rules.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Role {
    /// A library under `crates/` other than [`PLOT`] and [`PROGRAM`].
    Physics,
    /// [`PLOT`] under `crates/`.
    Presentation,
    /// [`PROGRAM`] under `crates/`.
    Program,
    /// Outside `crates/`: `xtask`, `elastocap-tests`.
    Other,
}

fn role(name: &str, manifest: &str) -> Role {
    if !manifest.contains("/crates/") {
        Role::Other
    } else if name == PLOT {
        Role::Presentation
    } else if name == PROGRAM {
        Role::Program
    } else {
        Role::Physics
    }
}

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
    let mut violations = check(&meta);
    violations.extend(check_sources(&meta)?);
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

/// The source rules ([`size`], [`modules`]) on the workspace of `meta`.
fn check_sources(meta: &Value) -> anyhow::Result<Vec<String>> {
    let root = std::path::PathBuf::from(
        meta["workspace_root"]
            .as_str()
            .context("cargo metadata without workspace_root")?,
    );
    let rel = |p: &std::path::Path| {
        p.strip_prefix(&root)
            .unwrap_or(p)
            .to_string_lossy()
            .replace('\\', "/")
    };
    let mut files = Vec::new();
    for p in size::sources(&root) {
        let src = std::fs::read_to_string(&p).with_context(|| p.display().to_string())?;
        files.push((rel(&p), src));
    }
    let mut v = size::check(&files, size::ALLOW);
    let mut roots = std::collections::BTreeSet::new();
    let mut allowed_seen = std::collections::BTreeSet::new();
    for p in meta["packages"].as_array().into_iter().flatten() {
        let name = p["name"].as_str().unwrap_or("");
        for t in p["targets"].as_array().into_iter().flatten() {
            let (Some(src), Some(target)) = (t["src_path"].as_str(), t["name"].as_str()) else {
                continue;
            };
            if roots.insert(src.to_string()) {
                let kind = t["kind"][0].as_str().unwrap_or("target");
                let label = format!("{name} ({kind} {target})");
                for c in modules::cycles(&label, std::path::Path::new(src), &rel) {
                    let key = (name, c.parent.join("::"), c.members.join(", "));
                    match modules::ALLOW
                        .iter()
                        .position(|a| (a.0, a.1.to_string(), a.2.to_string()) == key)
                    {
                        Some(i) => {
                            allowed_seen.insert(i);
                        }
                        None => v.push(c.message),
                    }
                }
            }
        }
    }
    for (i, a) in modules::ALLOW.iter().enumerate() {
        if !allowed_seen.contains(&i) {
            v.push(format!(
                "{}: tidy's cycle allow-list names the cycle {} under `{}`, which is gone; \
                 remove the entry",
                a.0, a.2, a.1
            ));
        }
    }
    Ok(v)
}

fn check(meta: &Value) -> Vec<String> {
    let mut v = Vec::new();
    let packages = meta["packages"].as_array().cloned().unwrap_or_default();
    for p in &packages {
        let name = p["name"].as_str().unwrap_or("");
        let manifest = p["manifest_path"].as_str().unwrap_or("");
        let role = role(name, manifest);
        if role == Role::Physics && !name.starts_with("elastocap-") {
            v.push(format!(
                "{name}: crates under crates/ are named elastocap-<concept> (or are the program elastocap)"
            ));
        }
        if role != Role::Other && !manifest.ends_with(&format!("/crates/{name}/Cargo.toml")) {
            v.push(format!(
                "{name}: the directory name must equal the package name"
            ));
        }
        for d in p["dependencies"].as_array().into_iter().flatten() {
            let dep = d["name"].as_str().unwrap_or("");
            let normal = d["kind"].is_null();
            if dep == "xtask" {
                v.push(format!(
                    "{name} depends on xtask; nothing sits on top of xtask"
                ));
            }
            if dep == PROGRAM {
                v.push(format!(
                    "{name} depends on the program {PROGRAM}; nothing sits on top of it"
                ));
            }
            match role {
                Role::Physics => {
                    if dep == PLOT {
                        v.push(format!(
                            "{name} depends on {PLOT}; physics libraries never use the presentation crate"
                        ));
                        continue;
                    }
                    if normal && APP_ONLY.contains(&dep) {
                        v.push(format!(
                            "{name} depends on {dep}, which belongs in applications only"
                        ));
                    }
                    if normal && dep.starts_with("elastocap-") {
                        match ALLOWED.iter().find(|(n, _)| *n == name) {
                            Some((_, ok)) if ok.contains(&dep) => {}
                            Some(_) => v.push(format!(
                                "{name} may not depend on {dep} (dependencies point one way)"
                            )),
                            None => {
                                v.push(format!("{name} is not listed in tidy's dependency rules"))
                            }
                        }
                    }
                }
                Role::Presentation => {
                    if normal && APP_ONLY.contains(&dep) && !PLOT_MAY_USE.contains(&dep) {
                        v.push(format!(
                            "{name} depends on {dep}; the presentation crate uses only {PLOT_MAY_USE:?} of the application crates"
                        ));
                    }
                    if dep.starts_with("elastocap-") {
                        v.push(format!(
                            "{name} depends on {dep}; the presentation crate depends on no elastocap crate"
                        ));
                    }
                }
                Role::Program | Role::Other => {}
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

    /// A package under `crates/<name>/` (or at `manifest` if given) with `(dependency, kind)`s.
    fn pkg(name: &str, manifest: Option<&str>, deps: &[(&str, Option<&str>)]) -> Value {
        let manifest = manifest
            .map(str::to_string)
            .unwrap_or_else(|| format!("/w/crates/{name}/Cargo.toml"));
        let deps: Vec<Value> = deps
            .iter()
            .map(|(d, kind)| serde_json::json!({"name": d, "kind": kind}))
            .collect();
        serde_json::json!({"name": name, "manifest_path": manifest, "dependencies": deps})
    }

    fn check_packages(packages: Vec<Value>) -> Vec<String> {
        check(&serde_json::json!({ "packages": packages }))
    }

    #[test]
    fn plotters_backend_is_application_only_too() {
        let v = check_packages(vec![pkg(
            "elastocap-mesh",
            None,
            &[
                ("plotters-backend", None),
                ("plotters-backend", Some("dev")),
            ],
        )]);
        assert_eq!(v.len(), 1, "{v:?}");
        assert!(v[0].contains("plotters-backend, which belongs in applications only"));
    }

    #[test]
    fn no_physics_library_depends_on_the_plot_crate_in_any_role() {
        let v = check_packages(vec![
            pkg(
                "elastocap-special",
                None,
                &[("elastocap-plot", Some("dev"))],
            ),
            pkg("elastocap-springs", None, &[("elastocap-plot", None)]),
            pkg("elastocap-mesh", None, &[("elastocap-plot", Some("build"))]),
        ]);
        assert_eq!(v.len(), 3, "{v:?}");
        for (line, who) in v.iter().zip(["special", "springs", "mesh"]) {
            assert!(line.starts_with(&format!("elastocap-{who} depends on elastocap-plot")));
            assert!(line.contains("never use the presentation crate"), "{line}");
        }
    }

    #[test]
    fn the_plot_crate_may_use_plotters_and_anyhow_but_not_cli_crates() {
        let ok = check_packages(vec![pkg(
            "elastocap-plot",
            None,
            &[
                ("plotters", None),
                ("plotters-backend", None),
                ("anyhow", None),
                ("thiserror", None),
            ],
        )]);
        assert!(ok.is_empty(), "{ok:?}");
        let v = check_packages(vec![pkg(
            "elastocap-plot",
            None,
            &[("clap", None), ("indicatif", None), ("clap", Some("dev"))],
        )]);
        assert_eq!(v.len(), 2, "{v:?}");
        assert!(v[0].contains("depends on clap; the presentation crate uses only"));
        assert!(v[1].contains("depends on indicatif; the presentation crate uses only"));
    }

    #[test]
    fn the_plot_crate_depends_on_no_elastocap_crate() {
        let v = check_packages(vec![pkg(
            "elastocap-plot",
            None,
            &[("elastocap-special", None), ("elastocap-mesh", Some("dev"))],
        )]);
        assert_eq!(v.len(), 2, "{v:?}");
        assert!(v[0].contains("elastocap-special; the presentation crate depends on no elastocap"));
        assert!(v[1].contains("elastocap-mesh; the presentation crate depends on no elastocap"));
    }

    #[test]
    fn the_program_may_use_applications_crates_and_every_library() {
        let deps = [
            "clap",
            "indicatif",
            "anyhow",
            "plotters",
            "plotters-backend",
            "elastocap-special",
            "elastocap-dispersion",
            "elastocap-shape",
            "elastocap-mesh",
            "elastocap-springs",
            "elastocap-plot",
        ]
        .map(|d| (d, None));
        let v = check_packages(vec![pkg("elastocap", None, &deps)]);
        assert!(v.is_empty(), "{v:?}");
        // It still lives in a directory of its own name.
        let v = check_packages(vec![pkg(
            "elastocap",
            Some("/w/crates/elastocap-cli/Cargo.toml"),
            &[],
        )]);
        assert_eq!(v.len(), 1, "{v:?}");
        assert!(v[0].contains("directory name"));
    }

    #[test]
    fn nothing_depends_on_the_program() {
        let v = check_packages(vec![
            pkg("xtask", Some("/w/xtask/Cargo.toml"), &[("elastocap", None)]),
            pkg(
                "elastocap-tests",
                Some("/w/tests/Cargo.toml"),
                &[("elastocap", Some("dev"))],
            ),
            pkg("elastocap-plot", None, &[("elastocap", None)]),
            pkg("elastocap-special", None, &[("elastocap", Some("build"))]),
        ]);
        assert_eq!(v.len(), 4, "{v:?}");
        for line in &v {
            assert!(
                line.contains("depends on the program elastocap; nothing sits on top of it"),
                "{line}"
            );
        }
    }

    #[test]
    fn crates_under_crates_are_named_after_their_concept() {
        let v = check_packages(vec![pkg("springs", None, &[])]);
        assert_eq!(v.len(), 1, "{v:?}");
        assert!(v[0].contains("named elastocap-<concept>"));
    }

    #[test]
    fn this_workspace_is_tidy() {
        run().expect("workspace rules hold");
    }
}

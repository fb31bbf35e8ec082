//! `cargo xtask claims`: writes `docs/results.md`, the table of the paper's claims, from
//! `tests/data/claims.json` and `tests/data/regression.json` (`elastocap_tests::claims`).

use anyhow::{Context, bail};
use elastocap_tests::claims;

/// Validates the claims (also against the scene registry), renders the table and writes it.
pub fn run() -> anyhow::Result<()> {
    let all = claims::load().map_err(anyhow::Error::msg)?;
    let registered: Vec<&str> = crate::scenes::all().iter().map(|s| s.name).collect();
    let unknown: Vec<String> = all
        .iter()
        .filter_map(|c| c.scene.as_ref().map(|s| (c, s)))
        .filter(|(_, s)| !registered.contains(&s.as_str()))
        .map(|(c, s)| format!("claim `{}`: scene `{s}` is not registered", c.id))
        .collect();
    if !unknown.is_empty() {
        bail!(
            "{}\nregistered scenes: {}",
            unknown.join("\n"),
            registered.join(", ")
        );
    }
    let text = claims::render().map_err(anyhow::Error::msg)?;
    let path = claims::results_path();
    std::fs::write(&path, &text).with_context(|| format!("cannot write {}", path.display()))?;
    for s in claims::Status::ALL {
        let n = all.iter().filter(|c| c.status == s).count();
        println!("{:>16} {n}", s.name());
    }
    println!("wrote {} claims to {}", all.len(), path.display());
    Ok(())
}

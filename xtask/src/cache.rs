//! The cache of `cargo xtask reproduce`: a scene's outputs are reused when its key — a hash of
//! the scene's name, the `--quick` flag and the bytes of every input its output depends on
//! ([`crate::scenes::inputs`]) — matches the key recorded in its sidecar and every file the
//! sidecar lists still exists.

use std::path::{Path, PathBuf};

/// Folders inside an input folder that never change a scene's output.
const SKIPPED_DIRS: &[&str] = &["target", "tests", "examples", "benches", ".git"];

/// FNV-1a, 64 bit: stable across platforms and Rust versions (unlike `DefaultHasher`).
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
    fn bytes(&mut self, b: &[u8]) {
        for &x in b {
            self.0 ^= u64::from(x);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    /// A length-prefixed field, so that ("ab", "c") and ("a", "bc") hash differently.
    fn field(&mut self, b: &[u8]) {
        self.bytes(&(b.len() as u64).to_le_bytes());
        self.bytes(b);
    }
}

/// Every file under `path` (itself if a file), sorted, without the [`SKIPPED_DIRS`].
fn files_under(path: &Path, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    if path.is_file() {
        out.push(path.to_path_buf());
        return Ok(());
    }
    let mut entries: Vec<PathBuf> = std::fs::read_dir(path)?
        .map(|e| e.map(|e| e.path()))
        .collect::<Result<_, _>>()?;
    entries.sort();
    for e in entries {
        let name = e.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if e.is_dir() {
            if !SKIPPED_DIRS.contains(&name) {
                files_under(&e, out)?;
            }
        } else {
            out.push(e);
        }
    }
    Ok(())
}

/// The cache key of a scene run: 16 hex digits. An input that does not exist is an error (a
/// registry entry out of date), not silently skipped.
pub fn key(root: &Path, scene: &str, quick: bool, inputs: &[&str]) -> anyhow::Result<String> {
    let mut h = Fnv::new();
    h.field(scene.as_bytes());
    h.field(&[u8::from(quick)]);
    let mut inputs: Vec<&str> = inputs.to_vec();
    inputs.sort_unstable();
    inputs.dedup();
    for inp in inputs {
        let p = root.join(inp);
        anyhow::ensure!(
            p.exists(),
            "scene {scene}: input {inp} does not exist (update xtask/src/scenes/mod.rs)"
        );
        let mut files = Vec::new();
        files_under(&p, &mut files)?;
        for f in files {
            let rel = f.strip_prefix(root).unwrap_or(&f);
            h.field(rel.to_string_lossy().as_bytes());
            h.field(&std::fs::read(&f)?);
        }
    }
    Ok(format!("{:016x}", h.0))
}

/// A run whose outputs can be reused.
#[derive(Debug, Clone)]
pub struct Cached {
    /// Run time of the run that made them, seconds.
    pub seconds: f64,
    /// Commit that made them.
    pub commit: Option<String>,
    /// The files (sidecar included).
    pub files: Vec<PathBuf>,
}

/// The outputs of `scene` in `out` when its sidecar records `key` and all its files exist.
pub fn reusable(out: &Path, scene: &str, key: &str) -> Option<Cached> {
    let sidecar = out.join(format!("{scene}.json"));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&sidecar).ok()?).ok()?;
    if v["cache_key"].as_str() != Some(key) || v["scene"].as_str() != Some(scene) {
        return None;
    }
    let mut files = Vec::new();
    for f in v["files"].as_array()? {
        let p = out.join(f.as_str()?);
        if !p.is_file() {
            return None;
        }
        files.push(p);
    }
    files.push(sidecar);
    Some(Cached {
        seconds: v["runtime_seconds"].as_f64().unwrap_or(f64::NAN),
        commit: v["git_commit"].as_str().map(str::to_string),
        files,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_changes_with_every_input_byte_and_flag() {
        let dir = std::env::temp_dir().join(format!("xtask-cache-{}", std::process::id()));
        let sub = dir.join("crate/src");
        std::fs::create_dir_all(&sub).unwrap();
        std::fs::create_dir_all(dir.join("crate/tests")).unwrap();
        std::fs::write(sub.join("lib.rs"), "fn a() {}").unwrap();
        std::fs::write(dir.join("crate/tests/t.rs"), "x").unwrap();
        let k = |q| key(&dir, "s", q, &["crate"]).unwrap();
        let k0 = k(false);
        assert_eq!(k0, k(false), "deterministic");
        assert_ne!(k0, k(true), "quick is part of the key");
        assert_ne!(k0, key(&dir, "t", false, &["crate"]).unwrap(), "scene name");
        // A test file is not an input.
        std::fs::write(dir.join("crate/tests/t.rs"), "y").unwrap();
        assert_eq!(k0, k(false));
        std::fs::write(sub.join("lib.rs"), "fn b() {}").unwrap();
        assert_ne!(k0, k(false), "a source byte");
        assert!(key(&dir, "s", false, &["missing"]).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn reuse_needs_the_same_key_and_every_file() {
        let dir = std::env::temp_dir().join(format!("xtask-reuse-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("s.svg"), "<svg/>").unwrap();
        let side = serde_json::json!({"scene": "s", "cache_key": "abc", "files": ["s.svg"],
            "runtime_seconds": 2.5, "git_commit": "c0ffee"});
        std::fs::write(dir.join("s.json"), side.to_string()).unwrap();
        let c = reusable(&dir, "s", "abc").unwrap();
        assert_eq!(c.seconds, 2.5);
        assert_eq!(c.commit.as_deref(), Some("c0ffee"));
        assert_eq!(c.files.len(), 2);
        assert!(reusable(&dir, "s", "abd").is_none());
        assert!(reusable(&dir, "t", "abc").is_none());
        std::fs::remove_file(dir.join("s.svg")).unwrap();
        assert!(reusable(&dir, "s", "abc").is_none());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

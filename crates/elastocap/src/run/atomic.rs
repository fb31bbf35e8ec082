//! Writing output files so that none is ever half-written: each is written under a temporary
//! name in the same directory (`.NAME.tmp`) and renamed over the final name, which POSIX makes
//! atomic. A run killed at any moment leaves every file either as it was or complete; at worst
//! a stale `.NAME.tmp`, which the next run removes.
//!
//! The files are not `fsync`ed: this protects against a killed process (the case of a cluster
//! job hitting its time limit or a laptop's `kill`), not against losing power, where the
//! operating system may drop written data (syncing every file of every step would cost more
//! than the step on a small mesh).

use std::ffi::OsString;
use std::path::{Path, PathBuf};

use anyhow::Context as _;

/// `dir/.NAME.tmp` for `dir/NAME`.
pub fn tmp_path(path: &Path) -> PathBuf {
    let mut name = OsString::from(".");
    name.push(path.file_name().unwrap_or_default());
    name.push(".tmp");
    path.with_file_name(name)
}

/// Whether a file name is one of [`tmp_path`]'s.
pub fn is_tmp(name: &str) -> bool {
    name.starts_with('.') && name.ends_with(".tmp")
}

/// Writes `bytes` to `path` through [`tmp_path`] and a rename.
pub fn write(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    let tmp = tmp_path(path);
    std::fs::write(&tmp, bytes).with_context(|| format!("writing {}", tmp.display()))?;
    rename(&tmp, path)
}

/// Renames `from` over `to` (both in one directory).
pub fn rename(from: &Path, to: &Path) -> anyhow::Result<()> {
    std::fs::rename(from, to)
        .with_context(|| format!("renaming {} to {}", from.display(), to.display()))
}

/// Creates `dir` (and its parents) and checks that a file can be created in it, so that an
/// unwritable output directory is an error before any work starts.
pub fn ensure_writable_dir(dir: &Path) -> anyhow::Result<()> {
    let ctx = || {
        format!(
            "output directory {}: cannot be created or written",
            dir.display()
        )
    };
    if dir.exists() && !dir.is_dir() {
        anyhow::bail!(
            "output directory {}: exists and is not a directory",
            dir.display()
        );
    }
    std::fs::create_dir_all(dir).with_context(ctx)?;
    let probe = dir.join(format!(".elastocap-probe-{}.tmp", std::process::id()));
    std::fs::write(&probe, b"").with_context(ctx)?;
    std::fs::remove_file(&probe).with_context(ctx)?;
    Ok(())
}

/// FNV-1a, 64 bits: a checksum of saved states and a fingerprint of scenes and meshes (not
/// cryptographic: it detects corruption and change, not tampering).
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// [`fnv1a`] as 16 hex digits.
pub fn fnv1a_hex(bytes: &[u8]) -> String {
    format!("{:016x}", fnv1a(bytes))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn temporary_names_and_checksums() {
        let p = tmp_path(Path::new("out/series.csv"));
        assert_eq!(p, Path::new("out/.series.csv.tmp"));
        assert!(is_tmp(".series.csv.tmp") && !is_tmp("series.csv"));
        // FNV-1a test vectors.
        assert_eq!(fnv1a(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a(b"a"), 0xaf63_dc4c_8601_ec8c);
        let dir = std::env::temp_dir().join(format!("elastocap-atomic-{}", std::process::id()));
        ensure_writable_dir(&dir).unwrap();
        let f = dir.join("x.txt");
        write(&f, b"one").unwrap();
        write(&f, b"two").unwrap();
        assert_eq!(std::fs::read(&f).unwrap(), b"two");
        assert!(!tmp_path(&f).exists());
        assert!(
            ensure_writable_dir(&f).is_err(),
            "a file is not a directory"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

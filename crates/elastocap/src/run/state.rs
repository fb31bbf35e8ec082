//! What `--resume` needs, in `DIR/state/`: `run.json` (the scene as parsed, fingerprints of the
//! scene and the mesh, how many grid steps are finished and which file holds the state after
//! the last of them) and that file, `x_NNNN.bin`: the positions after step NNNN as raw
//! little-endian `f64` (bit for bit), checksummed in `run.json`.
//!
//! A step is committed when `run.json` is renamed into place, after the step's VTU, its state,
//! `series.csv` and `series.json`: a run killed before that repeats the step on resume, one
//! killed after it does not. Every file is written through [`super::atomic`].

use std::path::{Path, PathBuf};

use anyhow::Context as _;
use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::atomic;
use crate::error::SceneError;

/// The `format` of `run.json`.
pub const FORMAT: &str = "elastocap-run-state";
/// The version of that format.
pub const VERSION: u32 = 1;

/// `DIR/state/run.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunState {
    /// [`FORMAT`].
    pub format: String,
    /// [`VERSION`].
    pub version: u32,
    /// The program's version that started the run.
    pub program: String,
    /// The scene as parsed (defaults filled in): a resume against another is refused, naming
    /// the first field that differs.
    pub scene: Value,
    /// [`atomic::fnv1a_hex`] of the mesh's vertices and tetrahedra (a changed mesh file).
    pub mesh: String,
    /// Unknowns (3 × vertices).
    pub dofs: usize,
    /// Points of the λ_m grid.
    pub grid_points: usize,
    /// Grid steps finished (rows of `series.csv`).
    pub next: usize,
    /// The state after step `next − 1`, in `state/` (`None` before the first step).
    pub x: Option<String>,
    /// [`atomic::fnv1a_hex`] of that file.
    pub x_hash: Option<String>,
    /// The sub-step the sweep carried out of step `next − 1` (its `next_sub_step`), which the
    /// resumed sweep starts with (`None` before the first step).
    #[serde(default)]
    pub sub_step: Option<f64>,
    /// [`series_hash`] of `series.csv` as committed with step `next − 1` (absent in states
    /// written before it was kept): a resume refuses rows changed since.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub series_hash: Option<String>,
    /// [`steps_hash`] of the `steps` of `series.json` as committed with step `next − 1`
    /// (absent in states written before it was kept): a resume refuses steps changed since.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps_hash: Option<String>,
    /// The sweep ended and the final outputs are written.
    pub finished: bool,
}

/// [`atomic::fnv1a_hex`] of `series.csv` without its `seconds` column (the one column that
/// differs between two runs of a scene, so that `run.json` stays the same bit for bit).
pub fn series_hash(csv: &str) -> String {
    let col = csv
        .lines()
        .next()
        .and_then(|h| h.split(',').position(|c| c == "seconds"));
    let mut kept = String::with_capacity(csv.len());
    for line in csv.split_inclusive('\n') {
        for (i, cell) in line.split(',').enumerate() {
            if Some(i) != col {
                kept.push_str(cell);
                kept.push(',');
            }
        }
    }
    atomic::fnv1a_hex(kept.as_bytes())
}

/// [`atomic::fnv1a_hex`] of the steps of `series.json` as compact JSON, each without its
/// `seconds` (as [`series_hash`]). A step read back from the file hashes the same as the one
/// written: serde_json writes the shortest representation that reads back to the same number.
pub fn steps_hash(steps: &[serde_json::Value]) -> String {
    let kept: Vec<serde_json::Value> = steps
        .iter()
        .map(|s| {
            let mut s = s.clone();
            if let Some(o) = s.as_object_mut() {
                o.remove("seconds");
            }
            s
        })
        .collect();
    atomic::fnv1a_hex(serde_json::Value::Array(kept).to_string().as_bytes())
}

/// `DIR/state`.
pub fn dir(run_dir: &Path) -> PathBuf {
    run_dir.join("state")
}

/// `DIR/state/run.json`.
pub fn file(run_dir: &Path) -> PathBuf {
    dir(run_dir).join("run.json")
}

/// The name of the state file after grid step `index`.
pub fn x_name(index: usize) -> String {
    format!("x_{index:04}.bin")
}

/// x as raw little-endian bytes.
pub fn x_bytes(x: &[f64]) -> Vec<u8> {
    x.iter().flat_map(|v| v.to_le_bytes()).collect()
}

/// A run folder that `--resume` (or `merge`) refuses: the reason, for the user.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Refused(pub String);

impl std::fmt::Display for Refused {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Refused {}

/// Whether `dir` is missing or empty (nothing to resume: start afresh).
pub fn is_fresh(dir: &Path) -> anyhow::Result<bool> {
    if !dir.exists() {
        return Ok(true);
    }
    let mut it = std::fs::read_dir(dir).with_context(|| format!("reading {}", dir.display()))?;
    Ok(it.next().is_none())
}

/// Reads `DIR/state/run.json`: `Ok(None)` when `DIR` is missing or empty, a [`Refused`]
/// error when it holds something else or a corrupt state.
pub fn load(run_dir: &Path) -> anyhow::Result<Option<RunState>> {
    if is_fresh(run_dir)? {
        return Ok(None);
    }
    let path = file(run_dir);
    let refuse = |why: String| -> anyhow::Error {
        Refused(format!("cannot resume in {}: {why}", run_dir.display())).into()
    };
    if !path.is_file() {
        return Err(refuse(format!(
            "not an elastocap run folder (no {}); give an empty or new --out, or drop --resume",
            path.display()
        )));
    }
    let text = std::fs::read_to_string(&path)
        .map_err(|e| refuse(format!("{} unreadable: {e}", path.display())))?;
    let st: RunState = serde_json::from_str(&text)
        .map_err(|e| refuse(format!("{} is corrupt: {e}", path.display())))?;
    if st.format != FORMAT || st.version != VERSION {
        return Err(refuse(format!(
            "{} is not a run state of this program (format {:?} version {}, expected {FORMAT:?} \
             version {VERSION})",
            path.display(),
            st.format,
            st.version
        )));
    }
    // The state file is the one this program writes after step next − 1 (never a path that
    // leads out of state/), with its checksum.
    let expected = st.next.checked_sub(1).map(x_name);
    if st.next > st.grid_points || st.x != expected || st.x_hash.is_some() != st.x.is_some() {
        return Err(refuse(format!(
            "{} is corrupt: {} of {} steps finished, state file {:?} (expected {:?})",
            path.display(),
            st.next,
            st.grid_points,
            st.x,
            expected
        )));
    }
    Ok(Some(st))
}

/// Reads the state file named in `st`, checks its checksum and length.
pub fn load_x(run_dir: &Path, st: &RunState) -> anyhow::Result<Option<Vec<f64>>> {
    let (Some(name), Some(hash)) = (&st.x, &st.x_hash) else {
        return Ok(None);
    };
    let path = dir(run_dir).join(name);
    let refuse = |why: String| -> anyhow::Error {
        Refused(format!("cannot resume in {}: {why}", run_dir.display())).into()
    };
    // The size is checked before the file is read (a state file is never read whole unless it
    // holds exactly the unknowns run.json names).
    let unreadable = |e: std::io::Error| refuse(format!("{} unreadable: {e}", path.display()));
    let len = std::fs::metadata(&path).map_err(unreadable)?.len();
    let expected = (st.dofs as u64).checked_mul(8);
    if Some(len) != expected {
        return Err(refuse(format!(
            "{} is corrupt: {len} bytes, expected 8 per unknown ({} unknowns)",
            path.display(),
            st.dofs
        )));
    }
    let bytes = std::fs::read(&path).map_err(unreadable)?;
    if Some(bytes.len() as u64) != expected {
        return Err(refuse(format!(
            "{} changed while it was read",
            path.display()
        )));
    }
    if &atomic::fnv1a_hex(&bytes) != hash {
        return Err(refuse(format!(
            "{} is corrupt: its checksum does not match run.json",
            path.display()
        )));
    }
    let x: Vec<f64> = bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap_or([0; 8])))
        .collect();
    if x.iter().any(|v| !v.is_finite()) {
        return Err(refuse(format!(
            "{} is corrupt: a non-finite position",
            path.display()
        )));
    }
    Ok(Some(x))
}

/// The first place where two JSON values differ: its dotted path (`material.alpha_m`; the
/// whole document is `.`), the old and the new value as JSON text (`absent` when missing).
pub fn first_difference(old: &Value, new: &Value) -> Option<(String, String, String)> {
    fn walk(
        old: Option<&Value>,
        new: Option<&Value>,
        path: &str,
    ) -> Option<(String, String, String)> {
        let show = |v: Option<&Value>| v.map_or("absent".to_string(), Value::to_string);
        match (old, new) {
            (Some(Value::Object(a)), Some(Value::Object(b))) => {
                let mut keys: Vec<&String> = a.keys().chain(b.keys()).collect();
                keys.sort();
                keys.dedup();
                keys.into_iter().find_map(|k| {
                    let p = if path.is_empty() {
                        k.clone()
                    } else {
                        format!("{path}.{k}")
                    };
                    walk(a.get(k), b.get(k), &p)
                })
            }
            (a, b) if a == b => None,
            (a, b) => Some((
                if path.is_empty() {
                    ".".into()
                } else {
                    path.into()
                },
                show(a),
                show(b),
            )),
        }
    }
    walk(Some(old), Some(new), "")
}

/// Refuses a resume against a changed scene, naming the field.
pub fn check_same_scene(run_dir: &Path, old: &Value, new: &Value) -> anyhow::Result<()> {
    match first_difference(old, new) {
        None => Ok(()),
        Some((path, was, now)) => Err(SceneError::field(
            path,
            format!(
                "changed since the run in {} began (was {was}, now {now}); --resume needs the \
                 scene the run started with (restore it, or start afresh without --resume)",
                run_dir.display()
            ),
        )
        .into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn differences_are_named_by_path() {
        let a = json!({"material": {"k_m": 0.013, "alpha_m": 0.0}, "mesh": {"ball": {"seed": 1}}});
        let mut b = a.clone();
        assert_eq!(first_difference(&a, &b), None);
        b["material"]["alpha_m"] = json!(0.3);
        assert_eq!(
            first_difference(&a, &b),
            Some(("material.alpha_m".into(), "0.0".into(), "0.3".into()))
        );
        let mut c = a.clone();
        c["mesh"]["ball"]
            .as_object_mut()
            .unwrap()
            .insert("edge".into(), json!(0.5));
        assert_eq!(
            first_difference(&a, &c).unwrap().0,
            "mesh.ball.edge",
            "an added key"
        );
        assert_eq!(first_difference(&json!(1), &json!(2)).unwrap().0, ".");
    }

    #[test]
    fn x_round_trips_bit_for_bit() {
        let x = [0.1, -1.0 / 3.0, f64::MIN_POSITIVE, 1e300];
        let b = x_bytes(&x);
        let back: Vec<f64> = b
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect();
        assert!(back.iter().zip(&x).all(|(a, b)| a.to_bits() == b.to_bits()));
    }
}

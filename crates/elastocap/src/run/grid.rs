//! Parameter grids: a scene may give a list for any material or mesh parameter
//! ([`GRID_KEYS`]); the program expands the product into independent runs, each in its own
//! folder named by its parameters (`seed=2_alpha_m=0.3`: `key=value` of each list's last key,
//! joined by `_`), indexed in `runs.csv`, described in
//! `grid.json`. `--shard I/N` runs the runs whose index is I modulo N; `elastocap merge` joins
//! the shards' folders ([`super::merge`]).

use std::path::{Path, PathBuf};

use anyhow::Context as _;
use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::atomic;
use super::scene::Scene;
use super::state::Refused;
use crate::ArgError;
use crate::error::SceneError;

pub use super::scene::GRID_KEYS;

/// Grids of more runs than this ask for `--yes`.
pub const LIMIT: usize = 200;

/// No grid expands to more runs than this (with or without `--yes`).
pub const MAX_RUNS: usize = 1_000_000;

/// The `format` of `grid.json`.
pub const FORMAT: &str = "elastocap-grid";
/// The version of that format.
pub const VERSION: u32 = 1;

/// One list of the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Its key (one of [`GRID_KEYS`]).
    pub path: &'static str,
    /// Its values, in the scene's order.
    pub values: Vec<Value>,
}

/// One run of a grid.
#[derive(Clone, Debug)]
pub struct GridRun {
    /// Its index in the product (0-based, the first axis slowest).
    pub index: usize,
    /// The value of each axis.
    pub params: Vec<(&'static str, Value)>,
    /// The scene of this run (no lists).
    pub scene: Scene,
    /// Its folder, relative to the grid's directory.
    pub folder: String,
}

/// A scene expanded: its lists and its runs.
#[derive(Clone, Debug)]
pub struct Grid {
    /// The lists (empty for a plain scene: one run).
    pub axes: Vec<Axis>,
    /// The runs, in index order.
    pub runs: Vec<GridRun>,
    /// The scene as parsed with defaults filled in and the lists in place: what a resume or a
    /// merge compares.
    pub canonical: Value,
}

/// `I/N` of `--shard`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shard {
    /// I, 0 ≤ I < N.
    pub index: usize,
    /// N ≥ 1.
    pub count: usize,
}

impl Shard {
    /// Parses `I/N`; anything else (`3/2`, `0/0`, `x/4`) is an [`ArgError`] for `--shard`.
    pub fn parse(s: &str) -> Result<Shard, ArgError> {
        let bad = || {
            ArgError::new(
                "--shard",
                s,
                "I/N with integers 0 ≤ I < N (e.g. 0/4: the first of four parts)",
            )
        };
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let index: usize = i.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    /// Whether run `index` belongs to this shard (interleaved: I, I + N, I + 2N, ...).
    pub fn has(&self, index: usize) -> bool {
        index % self.count == self.index
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// `grid.json`: what a grid folder holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridFile {
    /// [`FORMAT`].
    pub format: String,
    /// [`VERSION`].
    pub version: u32,
    /// [`Grid::canonical`].
    pub scene: Value,
    /// The lists' keys.
    pub parameters: Vec<String>,
    /// Every run's folder, in index order (all of the grid, also in a shard).
    pub folders: Vec<String>,
    /// The shard this folder holds (`None`: the whole grid).
    pub shard: Option<Shard>,
}

impl GridFile {
    /// Reads `DIR/grid.json`: `Ok(None)` if there is none, [`Refused`] if it is not ours.
    pub fn load(dir: &Path) -> anyhow::Result<Option<GridFile>> {
        let path = dir.join("grid.json");
        if !path.exists() {
            return Ok(None);
        }
        let g: GridFile = std::fs::read_to_string(&path)
            .map_err(|e| e.to_string())
            .and_then(|t| serde_json::from_str(&t).map_err(|e| e.to_string()))
            .map_err(|e| Refused(format!("{} is corrupt: {e}", path.display())))?;
        if g.format != FORMAT || g.version != VERSION {
            return Err(Refused(format!(
                "{} is not a grid of this program (format {:?} version {})",
                path.display(),
                g.format,
                g.version
            ))
            .into());
        }
        g.check()
            .map_err(|why| Refused(format!("{} is corrupt: {why}", path.display())))?;
        Ok(Some(g))
    }

    /// What [`GridFile::load`] requires beyond the types: a shard `I/N` with 0 ≤ I < N, and
    /// run folders that are distinct plain names inside the grid folder (no separators, `.`
    /// or `..`; the empty name only for a grid of one run, which is the folder itself), so
    /// that `merge` never reads or replaces anything outside the folders it is given.
    pub fn check(&self) -> Result<(), String> {
        if let Some(s) = self.shard
            && (s.count == 0 || s.index >= s.count)
        {
            return Err(format!("shard {}/{}: needs 0 ≤ I < N", s.index, s.count));
        }
        let mut seen = std::collections::BTreeSet::new();
        for f in &self.folders {
            let plain = !f.is_empty()
                && f != "."
                && f != ".."
                && !f.contains(['/', '\\', '\0'])
                && !atomic::is_tmp(f);
            if !(plain || (f.is_empty() && self.folders.len() == 1)) {
                return Err(format!(
                    "run folder {f:?}: a run folder is a plain name inside the grid folder"
                ));
            }
            if !seen.insert(f.as_str()) {
                return Err(format!("run folder {f:?} is listed twice"));
            }
        }
        Ok(())
    }

    /// Writes `DIR/grid.json` atomically.
    pub fn write(&self, dir: &Path) -> anyhow::Result<()> {
        let text = serde_json::to_string_pretty(self)? + "\n";
        atomic::write(&dir.join("grid.json"), text.as_bytes())
    }

    /// The run indices this folder is meant to hold.
    pub fn indices(&self) -> Vec<usize> {
        (0..self.folders.len())
            .filter(|&i| self.shard.is_none_or(|s| s.has(i)))
            .collect()
    }
}

/// A parameter value as it appears in folder names and `runs.csv`: integers as integers,
/// other numbers in Rust's shortest round-trip form (`0.3`, `50000`).
pub fn show(v: &Value) -> String {
    match v {
        Value::Number(n) => n
            .as_u64()
            .map(|u| u.to_string())
            .or_else(|| n.as_i64().map(|i| i.to_string()))
            .or_else(|| n.as_f64().map(|f| f.to_string()))
            .unwrap_or_else(|| n.to_string()),
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

fn pointer(path: &str) -> String {
    format!("/{}", path.replace('.', "/"))
}

fn leaf(path: &str) -> &str {
    path.rsplit('.').next().unwrap_or(path)
}

/// Refuses a grid larger than [`LIMIT`] without `--yes`.
pub fn check_limit(runs: usize, yes: bool) -> anyhow::Result<()> {
    if runs > LIMIT && !yes {
        return Err(SceneError::file(format!(
            "the lists expand to {runs} runs, more than {LIMIT}: pass --yes to run them all (or \
             shorten the lists)"
        ))
        .into());
    }
    Ok(())
}

/// Parses a scene that may hold lists and expands it. A scene without lists is one run with
/// an empty folder name (the single-run layout).
pub fn parse(text: &str) -> anyhow::Result<Grid> {
    parse_checked(text, true)
}

/// [`parse`], refusing a grid of more than [`LIMIT`] runs unless `yes` (the program's `--yes`)
/// as soon as the lists are read — before any run's scene is built, so a mistyped list of 10⁵
/// values is refused in milliseconds, not after building every run.
pub fn parse_checked(text: &str, yes: bool) -> anyhow::Result<Grid> {
    let Ok(mut value) = serde_json::from_str::<Value>(text) else {
        // Not JSON: the scene parser says where.
        Scene::parse(text)?;
        anyhow::bail!(SceneError::file("not a valid JSON scene"));
    };
    let mut axes = Vec::new();
    for path in GRID_KEYS {
        let Some(slot) = value.pointer_mut(&pointer(path)) else {
            continue;
        };
        let Value::Array(list) = slot else {
            continue;
        };
        if list.is_empty() {
            return Err(SceneError::field(path, "an empty list: give at least one value").into());
        }
        if let Some(v) = list.iter().find(|v| v.is_array() || v.is_object()) {
            return Err(
                SceneError::field(path, format!("a list of single values, not of {v}")).into(),
            );
        }
        // A set, not a scan of the values seen: a list of 10⁵ values is checked in milliseconds.
        let mut seen = std::collections::BTreeSet::new();
        for v in list.iter() {
            let s = show(v);
            if seen.contains(&s) {
                return Err(SceneError::field(
                    path,
                    format!("the list names {s} twice: each value once"),
                )
                .into());
            }
            seen.insert(s);
        }
        let values = list.clone();
        *slot = values[0].clone();
        axes.push(Axis { path, values });
    }
    // The first run's scene also reports every error that is not about the lists: from the
    // file as written when there are none (positions in the file), else from the first run's
    // values (whose positions would not be the file's: left out).
    let first = if axes.is_empty() {
        Scene::parse(text)?
    } else {
        Scene::parse(&value.to_string()).map_err(without_position)?
    };
    let mut canonical = serde_json::to_value(&first)?;
    for a in &axes {
        if let Some(slot) = canonical.pointer_mut(&pointer(a.path)) {
            *slot = Value::Array(a.values.clone());
        }
    }
    // Counted in u128 (eight lists of 300 values overflow a usize), checked before any run is
    // built.
    let total = axes
        .iter()
        .map(|a| a.values.len() as u128)
        .product::<u128>();
    let total = match usize::try_from(total) {
        Ok(n) if n <= MAX_RUNS => n,
        _ => {
            return Err(SceneError::file(format!(
                "the lists expand to {total} runs; at most {MAX_RUNS} in one grid"
            ))
            .into());
        }
    };
    check_limit(total, yes)?;
    let mut runs = Vec::with_capacity(total);
    for index in 0..total {
        let mut rest = index;
        let mut params = vec![(GRID_KEYS[0], Value::Null); axes.len()];
        for (k, a) in axes.iter().enumerate().rev() {
            params[k] = (a.path, a.values[rest % a.values.len()].clone());
            rest /= a.values.len();
        }
        let mut v = value.clone();
        for (path, val) in &params {
            if let Some(slot) = v.pointer_mut(&pointer(path)) {
                *slot = val.clone();
            }
        }
        let folder = params
            .iter()
            .map(|(p, val)| format!("{}={}", leaf(p), show(val)))
            .collect::<Vec<_>>()
            .join("_");
        let scene = if index == 0 {
            first.clone()
        } else {
            Scene::parse(&v.to_string())
                .map_err(without_position)
                .with_context(|| format!("grid run {folder}"))?
        };
        runs.push(GridRun {
            index,
            params,
            scene,
            folder,
        });
    }
    Ok(Grid {
        axes,
        runs,
        canonical,
    })
}

/// A scene error of a re-serialised scene without serde's " at line L column C".
fn without_position(e: anyhow::Error) -> anyhow::Error {
    match e.downcast::<SceneError>() {
        Ok(mut se) => {
            if let Some(k) = se.what.rfind(" at line ") {
                se.what.truncate(k);
            }
            se.into()
        }
        Err(e) => e,
    }
}

/// The header of `runs.csv`.
pub fn runs_header(axes: &[&str]) -> String {
    let mut cols = vec!["run".to_string(), "folder".to_string()];
    cols.extend(axes.iter().map(|s| s.to_string()));
    cols.extend(["finished", "converged", "steps"].map(String::from));
    cols.join(",") + "\n"
}

/// How a run of a grid stands, for `runs.csv`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct RunStatus {
    /// The run's sweep ended and its outputs are complete.
    pub finished: bool,
    /// Every written step converged (false also when none is written).
    pub converged: bool,
    /// Steps written.
    pub steps: usize,
}

impl RunStatus {
    /// Reads a run folder's status from its `state/run.json` and `series.json` (default when
    /// missing).
    pub fn read(dir: &Path) -> RunStatus {
        let st = super::state::load(dir).ok().flatten();
        let steps: Vec<Value> = std::fs::read_to_string(dir.join("series.json"))
            .ok()
            .and_then(|t| serde_json::from_str::<Value>(&t).ok())
            .and_then(|v| v["steps"].as_array().cloned())
            .unwrap_or_default();
        let next = st.as_ref().map_or(0, |s| s.next).min(steps.len());
        RunStatus {
            finished: st.as_ref().is_some_and(|s| s.finished),
            converged: next > 0
                && steps[..next]
                    .iter()
                    .all(|s| s["converged"] == Value::Bool(true)),
            steps: next,
        }
    }
}

/// One row of `runs.csv`.
pub fn runs_row(run: &GridRun, status: &RunStatus) -> String {
    let mut cells = vec![run.index.to_string(), run.folder.clone()];
    cells.extend(run.params.iter().map(|(_, v)| show(v)));
    cells.extend([
        status.finished.to_string(),
        status.converged.to_string(),
        status.steps.to_string(),
    ]);
    cells.join(",") + "\n"
}

/// The keys of the lists.
pub fn axis_paths(grid: &Grid) -> Vec<&'static str> {
    grid.axes.iter().map(|a| a.path).collect()
}

/// Writes `DIR/runs.csv` for `runs` (atomically).
pub fn write_runs_csv(dir: &Path, grid: &Grid, rows: &[(usize, RunStatus)]) -> anyhow::Result<()> {
    let mut text = runs_header(&axis_paths(grid));
    for (i, st) in rows {
        text.push_str(&runs_row(&grid.runs[*i], st));
    }
    atomic::write(&dir.join("runs.csv"), text.as_bytes())
}

/// Prepares a grid's directory for a run of `shard`: checks or writes `grid.json`; without
/// `resume`, removes the folders and index an earlier grid left there. Refuses a foreign
/// folder, another shard and (naming the field) a changed scene when resuming.
pub fn prepare(dir: &Path, grid: &Grid, shard: Option<Shard>, resume: bool) -> anyhow::Result<()> {
    let file = GridFile {
        format: FORMAT.into(),
        version: VERSION,
        scene: grid.canonical.clone(),
        parameters: axis_paths(grid).iter().map(|s| s.to_string()).collect(),
        folders: grid.runs.iter().map(|r| r.folder.clone()).collect(),
        shard,
    };
    match GridFile::load(dir)? {
        Some(old) if resume => {
            super::state::check_same_scene(dir, &old.scene, &file.scene)?;
            if old.shard != shard {
                let name =
                    |s: Option<Shard>| s.map_or("the whole grid".into(), |s| format!("shard {s}"));
                return Err(Refused(format!(
                    "cannot resume in {}: it holds {}, this is {}",
                    dir.display(),
                    name(old.shard),
                    name(shard)
                ))
                .into());
            }
        }
        Some(old) => {
            for f in &old.folders {
                let p = dir.join(f);
                if !f.is_empty() && !f.contains('/') && p.is_dir() {
                    std::fs::remove_dir_all(&p)
                        .with_context(|| format!("removing {}", p.display()))?;
                }
            }
            let _ = std::fs::remove_file(dir.join("runs.csv"));
        }
        None if resume && !super::state::is_fresh(dir)? => {
            return Err(Refused(format!(
                "cannot resume in {}: not an elastocap grid folder (no grid.json); give an empty \
                 or new --out, or drop --resume",
                dir.display()
            ))
            .into());
        }
        None => {}
    }
    file.write(dir)
}

/// `DIR/<folder>` of a run.
pub fn run_dir(dir: &Path, run: &GridRun) -> PathBuf {
    dir.join(&run.folder)
}

#[cfg(test)]
mod tests {
    use super::*;

    const GRID: &str = r#"{
  "mesh": {"ball": {"radius": 1, "edge": 0.5, "seed": [1, 2]}},
  "material": {"k_m": 0.013, "alpha_m": [0, 0.3, 0.4], "kappa_m": 2.5, "b_m": 5e4},
  "activity": {"lambda_m": {"from": 1, "to": 0.8, "step": 0.1}}
}"#;

    /// The fuzzer's case: lists of 1565 seeds and 145 α_m (226,925 runs) took 32 s to expand
    /// before the `--yes` check; now they are refused from the list lengths alone, and with
    /// `yes` (or through `parse`) the same grid still expands.
    #[test]
    fn a_grid_over_the_limit_is_refused_before_it_is_expanded() {
        let seeds: Vec<String> = (1..=1565).map(|k| k.to_string()).collect();
        let alphas: Vec<String> = (0..145).map(|k| format!("{}", k as f64 / 200.0)).collect();
        let big = GRID
            .replace("[1, 2]", &format!("[{}]", seeds.join(", ")))
            .replace("[0, 0.3, 0.4]", &format!("[{}]", alphas.join(", ")));
        let e = format!("{:#}", parse_checked(&big, false).unwrap_err());
        assert!(e.contains("226925 runs") && e.contains("--yes"), "{e}");
        // Just over the limit, and with yes.
        let seeds: Vec<String> = (1..=67).map(|k| k.to_string()).collect();
        let over = GRID.replace("[1, 2]", &format!("[{}]", seeds.join(", ")));
        assert!(parse_checked(&over, false).is_err(), "201 runs");
        assert_eq!(parse_checked(&over, true).unwrap().runs.len(), 201);
        assert_eq!(parse(&over).unwrap().runs.len(), 201);
        assert_eq!(parse_checked(GRID, false).unwrap().runs.len(), 6);
    }

    #[test]
    fn lists_expand_into_a_product_named_by_parameters() {
        let g = parse(GRID).unwrap();
        assert_eq!(g.runs.len(), 6);
        let names: Vec<&str> = g.runs.iter().map(|r| r.folder.as_str()).collect();
        assert_eq!(
            names,
            [
                "seed=1_alpha_m=0",
                "seed=1_alpha_m=0.3",
                "seed=1_alpha_m=0.4",
                "seed=2_alpha_m=0",
                "seed=2_alpha_m=0.3",
                "seed=2_alpha_m=0.4"
            ]
        );
        assert_eq!(g.runs[4].scene.material.alpha_m, 0.3);
        assert_eq!(g.runs[4].scene.mesh.ball.as_ref().unwrap().seed, 2);
        assert_eq!(
            g.canonical["material"]["alpha_m"],
            serde_json::json!([0, 0.3, 0.4])
        );
        assert_eq!(g.canonical["material"]["b_m"], serde_json::json!(50000.0));
        assert_eq!(
            runs_header(&axis_paths(&g)),
            "run,folder,mesh.ball.seed,material.alpha_m,finished,converged,steps\n"
        );
        // No lists: one run, the single-run layout.
        let one = parse(&GRID.replace("[1, 2]", "1").replace("[0, 0.3, 0.4]", "0")).unwrap();
        assert_eq!(one.runs.len(), 1);
        assert_eq!(one.runs[0].folder, "");
        assert!(one.axes.is_empty());
    }

    #[test]
    fn bad_lists_and_shards_are_named() {
        let err = |t: String| {
            parse(&t)
                .unwrap_err()
                .downcast_ref::<SceneError>()
                .cloned()
                .unwrap()
        };
        let e = err(GRID.replace("[1, 2]", "[]"));
        assert_eq!(e.field.as_deref(), Some("mesh.ball.seed"));
        let e = err(GRID.replace("[1, 2]", "[1, 1]"));
        assert!(e.what.contains("twice"), "{e}");
        let e = err(GRID.replace("\"step\": 0.1", "\"step\": [0.1, 0.2]"));
        assert_eq!(e.field.as_deref(), Some("activity.lambda_m.step"));
        assert!(e.what.contains("material.alpha_m"), "{e}");
        let e = err(GRID.replace("[0, 0.3, 0.4]", "[0, \"x\"]"));
        assert!(e.to_string().contains("material.alpha_m"), "{e}");
        for bad in ["3/2", "0/0", "x/4", "1", "-1/4", "1/x"] {
            let e = Shard::parse(bad).unwrap_err();
            assert_eq!((e.flag.as_str(), e.value.as_str()), ("--shard", bad));
        }
        let s = Shard::parse("1/3").unwrap();
        assert_eq!((0..7).filter(|&i| s.has(i)).collect::<Vec<_>>(), [1, 4]);
    }
}

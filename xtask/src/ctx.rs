//! The context a scene runs in: where it writes, what it records in its sidecar JSON, and how it
//! reports progress.

use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use serde_json::{Map, Value};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What a scene may use and must fill in.
pub struct Ctx {
    /// The scene's name (the file stem of everything it writes).
    pub name: &'static str,
    /// The paper figure it reproduces.
    pub figure: &'static str,
    /// Coarse settings that still exercise every code path.
    pub quick: bool,
    /// Output directory.
    pub out_dir: PathBuf,
    params: Map<String, Value>,
    data: Map<String, Value>,
    seed: Option<u64>,
    files: Vec<PathBuf>,
    started: Instant,
    show_progress: bool,
    cache_key: Option<String>,
}

impl Ctx {
    /// A fresh context for one scene.
    pub fn new(
        name: &'static str,
        figure: &'static str,
        quick: bool,
        out_dir: &Path,
        show_progress: bool,
    ) -> Self {
        Ctx {
            name,
            figure,
            quick,
            out_dir: out_dir.to_path_buf(),
            params: Map::new(),
            data: Map::new(),
            seed: None,
            files: Vec::new(),
            started: Instant::now(),
            show_progress,
            cache_key: None,
        }
    }

    /// Records a parameter of the run (appears under `params` in the sidecar).
    pub fn param(&mut self, key: &str, value: impl Serialize) {
        self.params.insert(key.to_string(), to_value(value));
    }

    /// Records plotted data (appears under `data` in the sidecar).
    pub fn data(&mut self, key: &str, value: impl Serialize) {
        self.data.insert(key.to_string(), to_value(value));
    }

    /// Records the random seed the scene used.
    pub fn seed(&mut self, seed: u64) {
        self.seed = Some(seed);
    }

    /// `DIR/<scene><suffix>.<ext>`; `suffix` is "" for the main picture, e.g. "-inset" otherwise.
    pub fn path(&self, suffix: &str, ext: &str) -> PathBuf {
        self.out_dir
            .join(format!("{}{}.{}", self.name, suffix, ext))
    }

    /// Notes a file the scene wrote (listed in the sidecar and the summary).
    pub fn wrote(&mut self, path: PathBuf) {
        self.files.push(path);
    }

    /// A progress bar of `len` steps (hidden when output is not a terminal or with `--no-progress`).
    pub fn progress(&self, len: u64, what: &str) -> ProgressBar {
        if !self.show_progress {
            return ProgressBar::hidden();
        }
        let pb = ProgressBar::new(len);
        // The template is a constant; were it ever rejected the bar keeps indicatif's default style.
        if let Ok(style) = ProgressStyle::with_template(
            "  {prefix:>12} {msg:<24} [{bar:30}] {pos}/{len} {elapsed}/{eta}",
        ) {
            pb.set_style(style.progress_chars("=> "));
        }
        pb.set_prefix(self.name);
        pb.set_message(what.to_string());
        pb
    }

    /// Records the cache key of this run (written to the sidecar; see [`crate::cache`]).
    pub fn set_cache_key(&mut self, key: String) {
        self.cache_key = Some(key);
    }

    /// Files written so far.
    pub fn files(&self) -> &[PathBuf] {
        &self.files
    }

    /// Writes `DIR/<scene>.json`: data, parameters, seed, git commit and dirty flag, run time.
    pub fn finish(&mut self) -> anyhow::Result<f64> {
        let seconds = self.started.elapsed().as_secs_f64();
        let (commit, dirty) = git_state();
        let path = self.path("", "json");
        let mut files: Vec<String> = self
            .files
            .iter()
            .filter_map(|p| p.file_name().map(|f| f.to_string_lossy().into_owned()))
            .collect();
        files.sort();
        let sidecar = serde_json::json!({
            "scene": self.name,
            "figure": self.figure,
            "quick": self.quick,
            "params": self.params,
            "seed": self.seed,
            "git_commit": commit,
            "git_dirty": dirty,
            "runtime_seconds": seconds,
            "cache_key": self.cache_key,
            "files": files,
            "data": self.data,
        });
        std::fs::write(&path, serde_json::to_string_pretty(&sidecar)? + "\n")?;
        self.files.push(path);
        Ok(seconds)
    }
}

fn to_value(value: impl Serialize) -> Value {
    serde_json::to_value(value).unwrap_or_else(|e| Value::String(format!("<unserialisable: {e}>")))
}

/// The current commit and whether the tree has uncommitted changes (`None` outside git).
pub fn git_state() -> (Option<String>, Option<bool>) {
    let run = |args: &[&str]| {
        std::process::Command::new("git")
            .args(args)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    let commit = run(&["rev-parse", "HEAD"]);
    let dirty = run(&["status", "--porcelain", "--untracked-files=no"]).map(|s| !s.is_empty());
    (commit, dirty)
}

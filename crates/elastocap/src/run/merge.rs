//! `elastocap merge --out DIR SHARD_DIR...`: joins the folders of a grid's shards into one
//! grid folder, the same as one unsharded run would have written (timing columns aside).
//! Refuses foreign or corrupt folders, shards of different scenes, overlaps (a run in two
//! shards) and gaps (a run in no shard, or not finished).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::Context as _;
use clap::Args;
use serde_json::json;

use super::grid::{self, GridFile, RunStatus};
use super::state::{self, Refused};
use super::{atomic, is_step_file};
use crate::Output;
use crate::command::{Global, Run};

/// Arguments of `elastocap merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The merged grid folder (new, empty, or an earlier merge of the same scene)
    #[arg(long)]
    pub out: PathBuf,
    /// The shards' folders (`elastocap run ... --shard I/N --out SHARD_DIR`)
    #[arg(required = true)]
    pub shards: Vec<PathBuf>,
}

/// Copies a run folder (its files and `state/`), each file through a temporary name.
fn copy_dir(from: &Path, to: &Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(to).with_context(|| format!("creating {}", to.display()))?;
    for entry in std::fs::read_dir(from).with_context(|| format!("reading {}", from.display()))? {
        let entry = entry?;
        let name = entry.file_name();
        if atomic::is_tmp(&name.to_string_lossy()) {
            continue;
        }
        let (src, dst) = (entry.path(), to.join(&name));
        if entry.file_type()?.is_dir() {
            copy_dir(&src, &dst)?;
        } else {
            let tmp = atomic::tmp_path(&dst);
            std::fs::copy(&src, &tmp)
                .with_context(|| format!("copying {} to {}", src.display(), tmp.display()))?;
            atomic::rename(&tmp, &dst)?;
        }
    }
    Ok(())
}

impl Run for MergeArgs {
    fn run(&self, _global: &Global) -> anyhow::Result<Output> {
        let t0 = std::time::Instant::now();
        let mut shards: Vec<(PathBuf, GridFile)> = Vec::new();
        for d in &self.shards {
            let g = GridFile::load(d)?.ok_or_else(|| {
                Refused(format!(
                    "{} is not a grid folder of elastocap (no grid.json): give the --out \
                     folders of `elastocap run SCENE --shard I/N`",
                    d.display()
                ))
            })?;
            shards.push((d.clone(), g));
        }
        let (first_dir, first) = &shards[0];
        for (d, g) in &shards[1..] {
            if let Some((path, was, now)) = state::first_difference(&first.scene, &g.scene) {
                return Err(Refused(format!(
                    "{} and {} are shards of different scenes: {path} is {was} in one and {now} \
                     in the other",
                    first_dir.display(),
                    d.display()
                ))
                .into());
            }
            if g.folders != first.folders {
                return Err(Refused(format!(
                    "{} and {} list different runs",
                    first_dir.display(),
                    d.display()
                ))
                .into());
            }
        }
        // The output: new, empty, or a merged grid of the same scene.
        let out = &self.out;
        if let Some(old) = GridFile::load(out)? {
            if old.shard.is_some() || state::first_difference(&old.scene, &first.scene).is_some() {
                return Err(Refused(format!(
                    "--out {} holds another grid (or a shard); merge into a new folder",
                    out.display()
                ))
                .into());
            }
        } else if !state::is_fresh(out)? {
            return Err(Refused(format!(
                "--out {} is not empty and not a merged grid; merge into a new folder",
                out.display()
            ))
            .into());
        }
        // Every run in exactly one shard, and finished there.
        let n = first.folders.len();
        let mut owner: Vec<Option<usize>> = vec![None; n];
        for (k, (d, g)) in shards.iter().enumerate() {
            for i in g.indices() {
                if let Some(j) = owner[i] {
                    return Err(Refused(format!(
                        "overlap: run {i} ({}) is in both {} and {}",
                        first.folders[i],
                        shards[j].0.display(),
                        d.display()
                    ))
                    .into());
                }
                owner[i] = Some(k);
            }
        }
        let missing: Vec<usize> = (0..n).filter(|&i| owner[i].is_none()).collect();
        if !missing.is_empty() {
            let count = shards
                .iter()
                .find_map(|(_, g)| g.shard.map(|s| s.count))
                .unwrap_or(1);
            let absent: Vec<String> = (0..count)
                .filter(|&i| {
                    !shards
                        .iter()
                        .any(|(_, g)| g.shard.is_some_and(|s| s.index == i))
                })
                .map(|i| format!("{i}/{count}"))
                .collect();
            return Err(Refused(format!(
                "gap: {} of {n} runs are in no shard given (runs {:?}; shards {} missing)",
                missing.len(),
                missing,
                absent.join(", ")
            ))
            .into());
        }
        let mut status = Vec::with_capacity(n);
        for i in 0..n {
            let (d, _) = &shards[owner[i].unwrap_or(0)];
            let rdir = d.join(&first.folders[i]);
            let st = RunStatus::read(&rdir);
            // A finished run's series.json holds every committed step; fewer (missing,
            // truncated, corrupt) would be merged as a run with no steps.
            let committed = state::load(&rdir).ok().flatten().map_or(0, |s| s.next);
            if st.finished && st.steps != committed {
                return Err(Refused(format!(
                    "run {i} ({}) in {}: series.json is missing or corrupt ({} of {committed} \
                     steps readable)",
                    first.folders[i],
                    d.display(),
                    st.steps
                ))
                .into());
            }
            if !st.finished {
                return Err(Refused(format!(
                    "gap: run {i} ({}) in {} has not finished ({} steps written); resume it with \
                     `elastocap run SCENE --out {} --shard I/N --resume`",
                    first.folders[i],
                    d.display(),
                    st.steps,
                    d.display()
                ))
                .into());
            }
            status.push((i, st));
        }
        atomic::ensure_writable_dir(out)?;
        let mut files = 0usize;
        for (i, folder) in first.folders.iter().enumerate() {
            let (d, _) = &shards[owner[i].unwrap_or(0)];
            let dst = out.join(folder);
            if dst.is_dir() {
                std::fs::remove_dir_all(&dst)
                    .with_context(|| format!("removing {}", dst.display()))?;
            }
            copy_dir(&d.join(folder), &dst)?;
            files += std::fs::read_dir(&dst)
                .map(|r| {
                    r.filter_map(Result::ok)
                        .filter(|e| is_step_file(&e.file_name().to_string_lossy()))
                        .count()
                })
                .unwrap_or(0);
        }
        let merged = GridFile {
            shard: None,
            ..first.clone()
        };
        let header = grid::runs_header(
            &merged
                .parameters
                .iter()
                .map(String::as_str)
                .collect::<Vec<_>>(),
        );
        let mut csv = header.clone();
        for (d, _) in &shards {
            let text = std::fs::read_to_string(d.join("runs.csv"))
                .map_err(|e| Refused(format!("{}: runs.csv unreadable: {e}", d.display())))?;
            if !text.starts_with(&header) {
                return Err(Refused(format!(
                    "{}: runs.csv does not have this grid's header",
                    d.display()
                ))
                .into());
            }
        }
        for (i, st) in &status {
            // The row from the run's own files (the shard's runs.csv could be behind).
            let mut cells = vec![i.to_string(), first.folders[*i].clone()];
            let (d, _) = &shards[owner[*i].unwrap_or(0)];
            let text = std::fs::read_to_string(d.join("runs.csv")).unwrap_or_default();
            // A complete row (newline-terminated, every column) whose parameters spell the
            // run's folder name: a truncated or altered runs.csv is refused, not copied.
            let columns = header.trim_end().split(',').count();
            let row = text
                .split_inclusive('\n')
                .skip(1)
                .filter_map(|l| l.strip_suffix('\n'))
                .find(|l| l.split(',').next() == Some(&i.to_string()))
                .filter(|l| l.split(',').count() == columns)
                .ok_or_else(|| {
                    Refused(format!(
                        "{}: runs.csv has no complete row for run {i}",
                        d.display()
                    ))
                })?;
            let params: Vec<&str> = row
                .split(',')
                .skip(2)
                .take(merged.parameters.len())
                .collect();
            let spelled = merged
                .parameters
                .iter()
                .zip(&params)
                .map(|(p, v)| format!("{}={v}", p.rsplit('.').next().unwrap_or(p)))
                .collect::<Vec<_>>()
                .join("_");
            if spelled != first.folders[*i] {
                return Err(Refused(format!(
                    "{}: runs.csv's row for run {i} names {spelled:?}, its folder is {:?}",
                    d.display(),
                    first.folders[*i]
                ))
                .into());
            }
            cells.extend(params.iter().map(|s| s.to_string()));
            cells.extend([
                st.finished.to_string(),
                st.converged.to_string(),
                st.steps.to_string(),
            ]);
            csv.push_str(&(cells.join(",") + "\n"));
        }
        atomic::write(&out.join("runs.csv"), csv.as_bytes())?;
        merged.write(out)?;
        let seconds = t0.elapsed().as_secs_f64();
        let converged = status.iter().filter(|s| s.1.converged).count();
        let mut t = String::new();
        let _ = writeln!(t, "elastocap merge");
        let _ = writeln!(
            t,
            "  runs          {n} from {} shards ({converged} all converged)",
            shards.len()
        );
        let _ = writeln!(
            t,
            "  wrote         {}: runs.csv, grid.json, {n} run folders ({files} step_*.vtu)",
            out.display()
        );
        let _ = writeln!(t, "  wall time     {seconds:.2} s");
        let json = json!({
            "command": "merge",
            "out": out.display().to_string(),
            "runs": n,
            "shards": self.shards.iter().map(|p| p.display().to_string()).collect::<Vec<_>>(),
            "converged": converged,
            "wall_seconds": seconds,
            "units": {"wall_seconds": "seconds"},
        });
        Ok(Output::new(t, json))
    }
}

//! `elastocap slurm SCENE.json --out DIR [--partition P] [--time T] [--submit]`: a Slurm job
//! array that runs a grid's shards, and a merge job that waits for it.
//!
//! Writes `DIR/slurm/array.sbatch` (`--array=0-(N-1)`; task I runs
//! `elastocap run SCENE --out DIR/shards/shard-I --shard I/N --resume`, so a task that hits its
//! time limit or is preempted continues where it stopped when the array is submitted again)
//! and `DIR/slurm/merge.sbatch` (`elastocap merge --out DIR/merged DIR/shards/shard-*`). With
//! `--submit` it submits both, the merge with `--dependency=afterok:<array job>`. A scene
//! without lists is one run: one task writing `DIR/run`, no merge job.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::Context as _;
use clap::Args;
use serde_json::json;

use super::{atomic, load_scene};
use crate::command::{Global, Run};
use crate::{ArgError, Output};

/// Arguments of `elastocap slurm`.
#[derive(Debug, Args)]
pub struct SlurmArgs {
    /// The scene (usually a grid: lists for material or mesh parameters)
    pub scene: PathBuf,
    /// The folder for the scripts, the logs, the shards and the merged grid
    #[arg(long)]
    pub out: PathBuf,
    /// Slurm partition (`#SBATCH --partition`) [default: the cluster's]
    #[arg(long)]
    pub partition: Option<String>,
    /// Time limit of each task (`#SBATCH --time`, e.g. 30 or 2:00:00) [default: the
    /// partition's]
    #[arg(long)]
    pub time: Option<String>,
    /// Array tasks N (each runs every N-th run of the grid) [default: one per run]
    #[arg(long)]
    pub tasks: Option<usize>,
    /// CPUs of each task (`#SBATCH --cpus-per-task`; the solver uses that many threads)
    #[arg(long, default_value_t = 1)]
    pub cpus_per_task: usize,
    /// Submit the array and the merge job with sbatch (else only write the scripts)
    #[arg(long)]
    pub submit: bool,
    /// Allow a grid of more than the limit of runs
    #[arg(long)]
    pub yes: bool,
}

/// `s` in single quotes for a POSIX shell.
pub fn sh_quote(s: &str) -> String {
    format!("'{}'", s.replace('\'', r"'\''"))
}

fn absolute(p: &Path) -> anyhow::Result<PathBuf> {
    if p.is_absolute() {
        return Ok(p.to_path_buf());
    }
    Ok(std::env::current_dir()
        .context("the working directory")?
        .join(p))
}

/// A value for an `#SBATCH` line: one line, not empty, no shell metacharacters.
fn sbatch_value(flag: &str, v: &str) -> anyhow::Result<String> {
    let ok = !v.is_empty()
        && v.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_:.,+".contains(c));
    if ok {
        Ok(v.to_string())
    } else {
        Err(ArgError::new(
            flag,
            v,
            "a Slurm value of letters, digits and - _ : . , + (e.g. --time 30 or 2:00:00)",
        )
        .into())
    }
}

/// The job id in `sbatch --parsable`'s output (`123` or `123;cluster`).
fn job_id(stdout: &str) -> Option<String> {
    let id = stdout.trim().split(';').next()?.trim();
    (!id.is_empty() && id.bytes().all(|b| b.is_ascii_digit())).then(|| id.to_string())
}

/// Runs `sbatch --parsable ARGS...` and returns the job id.
fn sbatch(args: &[&str]) -> anyhow::Result<String> {
    let out = Command::new("sbatch")
        .arg("--parsable")
        .args(args)
        .output()
        .map_err(|e| {
            anyhow::anyhow!(
                "cannot run sbatch ({e}): is this a Slurm login node? Without --submit the \
                 scripts are written and can be submitted by hand"
            )
        })?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    if !out.status.success() {
        anyhow::bail!(
            "sbatch {} failed: {}",
            args.join(" "),
            String::from_utf8_lossy(&out.stderr).trim()
        );
    }
    job_id(&stdout).ok_or_else(|| anyhow::anyhow!("sbatch printed no job id: {stdout:?}"))
}

impl Run for SlurmArgs {
    fn run(&self, _global: &Global) -> anyhow::Result<Output> {
        let scene_path = self.scene.display().to_string();
        let loaded =
            load_scene(&self.scene, self.yes).with_context(|| format!("scene {scene_path}"))?;
        let runs = loaded.grid.runs.len();
        let grid = !loaded.grid.axes.is_empty();
        let n = match self.tasks {
            Some(0) => return Err(ArgError::new("--tasks", "0", "at least 1 task").into()),
            Some(t) if t > runs => {
                return Err(ArgError::new(
                    "--tasks",
                    t.to_string(),
                    format!("at most the scene's {runs} runs"),
                )
                .into());
            }
            Some(t) => t,
            None => runs,
        };
        if self.cpus_per_task == 0 {
            return Err(ArgError::new("--cpus-per-task", "0", "at least 1").into());
        }
        let mut directives = Vec::new();
        if let Some(p) = &self.partition {
            directives.push(format!(
                "#SBATCH --partition={}",
                sbatch_value("--partition", p)?
            ));
        }
        if let Some(t) = &self.time {
            directives.push(format!("#SBATCH --time={}", sbatch_value("--time", t)?));
        }
        let out = absolute(&self.out)?;
        atomic::ensure_writable_dir(&out)?;
        let sdir = out.join("slurm");
        let logs = sdir.join("logs");
        std::fs::create_dir_all(&logs).with_context(|| format!("creating {}", logs.display()))?;
        let bin = std::env::current_exe().context("locating the elastocap binary")?;
        let scene = absolute(&self.scene)?;
        let stem = self
            .scene
            .file_stem()
            .map_or_else(|| "scene".into(), |s| s.to_string_lossy().into_owned());
        let name = sbatch_value("job name", &stem).unwrap_or_else(|_| "scene".into());
        let q = |p: &Path| sh_quote(&p.display().to_string());
        let yes = if self.yes { " --yes" } else { "" };

        let mut array = String::new();
        let _ = writeln!(array, "#!/bin/bash");
        let _ = writeln!(
            array,
            "# Written by `elastocap slurm {scene_path}`: {runs} runs in {n} array tasks."
        );
        let _ = writeln!(
            array,
            "# Resubmitting it (sbatch {}) continues unfinished tasks (--resume).",
            q(&sdir.join("array.sbatch"))
        );
        let _ = writeln!(array, "#SBATCH --job-name=elastocap-{name}");
        let _ = writeln!(array, "#SBATCH --array=0-{}", n - 1);
        let _ = writeln!(array, "#SBATCH --ntasks=1");
        let _ = writeln!(array, "#SBATCH --cpus-per-task={}", self.cpus_per_task);
        let _ = writeln!(
            array,
            "#SBATCH --output={}",
            logs.join("run-%A_%a.out").display()
        );
        for d in &directives {
            let _ = writeln!(array, "{d}");
        }
        let _ = writeln!(array, "set -euo pipefail");
        let _ = writeln!(
            array,
            "export RAYON_NUM_THREADS=\"${{SLURM_CPUS_PER_TASK:-1}}\""
        );
        let run_dir = out.join("run");
        let shards = out.join("shards");
        if grid {
            let _ = writeln!(
                array,
                "exec {} run {} --out {}/shard-\"$SLURM_ARRAY_TASK_ID\" --shard \"$SLURM_ARRAY_TASK_ID/{n}\" --resume --no-progress{yes}",
                q(&bin),
                q(&scene),
                q(&shards)
            );
        } else {
            let _ = writeln!(
                array,
                "exec {} run {} --out {} --resume --no-progress",
                q(&bin),
                q(&scene),
                q(&run_dir)
            );
        }
        let array_path = sdir.join("array.sbatch");
        atomic::write(&array_path, array.as_bytes())?;
        let merged = out.join("merged");
        let merge_path = sdir.join("merge.sbatch");
        if grid {
            let mut merge = String::new();
            let _ = writeln!(merge, "#!/bin/bash");
            let _ = writeln!(
                merge,
                "# Written by `elastocap slurm {scene_path}`: joins the {n} shards once the array is done."
            );
            let _ = writeln!(merge, "#SBATCH --job-name=elastocap-{name}-merge");
            let _ = writeln!(merge, "#SBATCH --ntasks=1");
            let _ = writeln!(
                merge,
                "#SBATCH --output={}",
                logs.join("merge-%j.out").display()
            );
            for d in &directives {
                let _ = writeln!(merge, "{d}");
            }
            let _ = writeln!(merge, "set -euo pipefail");
            let shard_list: Vec<String> = (0..n)
                .map(|i| q(&shards.join(format!("shard-{i}"))))
                .collect();
            let _ = writeln!(
                merge,
                "exec {} merge --out {} {}",
                q(&bin),
                q(&merged),
                shard_list.join(" ")
            );
            atomic::write(&merge_path, merge.as_bytes())?;
        }
        let (array_job, merge_job) = if self.submit {
            let a = sbatch(&[&array_path.display().to_string()])?;
            let m = if grid {
                Some(sbatch(&[
                    &format!("--dependency=afterok:{a}"),
                    &merge_path.display().to_string(),
                ])?)
            } else {
                None
            };
            (Some(a), m)
        } else {
            (None, None)
        };

        let result = if grid { &merged } else { &run_dir };
        let mut t = String::new();
        let _ = writeln!(t, "elastocap slurm {scene_path}");
        let _ = writeln!(
            t,
            "  runs          {runs} in {n} array tasks ({} CPU each)",
            self.cpus_per_task
        );
        let _ = writeln!(t, "  array         {}", array_path.display());
        if grid {
            let _ = writeln!(
                t,
                "  merge         {} (after the array succeeds)",
                merge_path.display()
            );
        }
        let _ = writeln!(t, "  logs          {}", logs.display());
        let _ = writeln!(t, "  result        {}", result.display());
        match (&array_job, &merge_job) {
            (Some(a), Some(m)) => {
                let _ = writeln!(
                    t,
                    "  submitted     array job {a}, merge job {m} (afterok:{a})"
                );
            }
            (Some(a), None) => {
                let _ = writeln!(t, "  submitted     job {a}");
            }
            _ => {
                let _ = writeln!(
                    t,
                    "  submit with   jid=$(sbatch --parsable {}){}",
                    q(&array_path),
                    if grid {
                        format!(" && sbatch --dependency=afterok:$jid {}", q(&merge_path))
                    } else {
                        String::new()
                    }
                );
            }
        }
        let json = json!({
            "command": "slurm",
            "scene": scene_path,
            "runs": runs,
            "tasks": n,
            "array_script": array_path.display().to_string(),
            "merge_script": grid.then(|| merge_path.display().to_string()),
            "logs": logs.display().to_string(),
            "result": result.display().to_string(),
            "array_job": array_job,
            "merge_job": merge_job,
        });
        Ok(Output::new(t, json))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoting_and_job_ids() {
        assert_eq!(sh_quote("a b"), "'a b'");
        assert_eq!(sh_quote("it's"), r"'it'\''s'");
        assert_eq!(job_id("123\n").as_deref(), Some("123"));
        assert_eq!(job_id("45;cluster\n").as_deref(), Some("45"));
        assert_eq!(job_id("Submitted batch job 7"), None);
        assert!(sbatch_value("--time", "2:00:00").is_ok());
        assert!(sbatch_value("--time", "1\n#SBATCH --x").is_err());
        assert!(sbatch_value("--partition", "").is_err());
    }
}

//! Sweeps at scale, against the real binary: kill-and-resume (SIGKILL at varied moments, then
//! `--resume`, compared with an uninterrupted run), refused resumes, parameter grids, shards
//! and `merge`, and the Slurm array on a real single-node cluster.
//!
//! Size: one integration binary on purpose — the tests share the scratch folders, the child
//! process helpers and the comparison of run folders, and each test starts the real program.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;

const BIN: &str = env!("CARGO_BIN_EXE_elastocap");

/// Exit status, stdout, stderr of `elastocap args...`.
fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(BIN)
        .args(args)
        .output()
        .expect("the binary runs");
    let code = out.status.code().expect("exited, not killed by a signal");
    let stdout = String::from_utf8(out.stdout).expect("stdout is UTF-8");
    let stderr = String::from_utf8(out.stderr).expect("stderr is UTF-8");
    assert!(
        !stderr.contains("panicked") && !stderr.contains("internal error"),
        "elastocap {args:?} panicked: {stderr}"
    );
    (code, stdout, stderr)
}

fn ok(args: &[&str]) -> String {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "elastocap {args:?}: {err}");
    out
}

/// A unique scratch directory under the system's temp dir, removed on drop.
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Self {
        let dir = std::env::temp_dir().join(format!(
            "elastocap-sweeps-test-{}-{name}",
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("temp dir");
        Scratch(dir)
    }
    fn path(&self, rel: &str) -> PathBuf {
        self.0.join(rel)
    }
    fn s(&self, rel: &str) -> String {
        self.path(rel).display().to_string()
    }
    fn write(&self, rel: &str, text: &str) -> String {
        let p = self.path(rel);
        std::fs::write(&p, text).unwrap();
        p.display().to_string()
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The kill test's scene: a ball of ≈ 160 vertices at α_m = 0.4, λ_m from 1 to 0.5 and back
/// (41 steps, about a second in the test build).
const KILL_SCENE: &str = r#"{
  "mesh": {"ball": {"radius": 1, "edge": 0.35, "seed": 1}},
  "material": {"k_m": 0.013, "alpha_m": 0.4, "kappa_m": 2.5, "b_m": 5e4},
  "activity": {"lambda_m": {"from": 1, "to": 0.5, "step": 0.025}, "back": true},
  "conventions": {"spring_constant": "rest_length_squared"}
}"#;

/// `series.csv` with the `seconds` column removed (wall time is the one thing that differs).
fn csv_without_seconds(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let k = header.iter().position(|h| *h == "seconds").unwrap();
    text.lines()
        .map(|l| {
            let mut c: Vec<&str> = l.split(',').collect();
            assert_eq!(c.len(), header.len(), "a short row: {l}");
            c.remove(k);
            c.join(",") + "\n"
        })
        .collect()
}

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// `series.json`'s steps without their `seconds`.
fn steps_without_seconds(path: &Path) -> Vec<Value> {
    let v = read_json(path);
    let mut steps = v["steps"].as_array().unwrap().clone();
    for s in &mut steps {
        s.as_object_mut().unwrap().remove("seconds");
    }
    steps
}

/// Every file in `dir` is complete: `series.csv` ends its last row, `series.json` and
/// `state/run.json` parse, every `step_*.vtu` reads back as a mesh. A run killed before it
/// created `dir` has written nothing, so nothing half.
fn assert_nothing_half_written(dir: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        assert!(!dir.exists(), "{} unreadable", dir.display());
        return;
    };
    for entry in entries {
        let p = entry.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if name == "series.csv" {
            let t = std::fs::read_to_string(&p).unwrap();
            assert!(t.ends_with('\n'), "series.csv ends mid-row");
        } else if name == "series.json" {
            read_json(&p);
        } else if name.ends_with(".vtu") {
            elastocap_mesh::TetMesh::read_vtu(&p)
                .unwrap_or_else(|e| panic!("{name} half-written: {e}"));
        }
    }
    let st = dir.join("state/run.json");
    if st.exists() {
        read_json(&st);
    }
}

/// A small deterministic generator for the kill moments (xorshift64*), seeded from the clock
/// unless ELASTOCAP_KILL_SEED is set; the seed is printed so that a failure can be replayed.
struct Rng(u64);

impl Rng {
    fn new() -> Self {
        let seed = std::env::var("ELASTOCAP_KILL_SEED")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| {
                std::time::SystemTime::now()
                    .duration_since(std::time::UNIX_EPOCH)
                    .map_or(1, |d| d.as_nanos() as u64)
                    | 1
            });
        eprintln!("kill moments: ELASTOCAP_KILL_SEED={seed}");
        Rng(seed)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) % n.max(1)
    }
}

/// Rows of `dir/series.csv` (0 while it does not exist).
fn rows(dir: &Path) -> usize {
    std::fs::read_to_string(dir.join("series.csv"))
        .map_or(0, |t| t.lines().count().saturating_sub(1))
}

fn spawn(args: &[&str]) -> Child {
    Command::new(BIN)
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("the binary starts")
}

#[test]
fn a_run_killed_at_random_moments_and_resumed_equals_an_uninterrupted_run() {
    let s = Scratch::new("kill");
    let scene = s.write("kill.json", KILL_SCENE);
    let full = s.s("full");
    let t0 = Instant::now();
    ok(&["run", &scene, "--out", &full, "--no-progress"]);
    let uninterrupted = t0.elapsed();
    let grid_points = rows(&s.path("full"));
    assert_eq!(grid_points, 41);

    let part = s.path("part");
    let part_s = s.s("part");
    let args = ["run", &scene, "--out", &part_s, "--no-progress", "--resume"];
    let mut rng = Rng::new();
    // Kill points: right at the start (before the first step is written), then while the run
    // is at a random row, after a random extra delay up to a typical step's time, so that the
    // kill lands anywhere in a step: during the relaxation or while its files are written.
    let mut mid_run_kills = 0;
    let mut resumed_from = Vec::new();
    let per_step = uninterrupted.as_micros() as u64 / grid_points as u64;
    for kill in 0..6 {
        let before = rows(&part);
        let mut child = spawn(&args);
        if kill == 0 {
            std::thread::sleep(Duration::from_millis(rng.below(30)));
        } else {
            let target = (before + 1 + rng.below(8) as usize).min(grid_points - 1);
            let deadline = Instant::now() + Duration::from_secs(60);
            while rows(&part) < target && Instant::now() < deadline {
                if child.try_wait().unwrap().is_some() {
                    break;
                }
                std::thread::sleep(Duration::from_micros(200));
            }
            std::thread::sleep(Duration::from_micros(rng.below(per_step)));
        }
        let running = child.try_wait().unwrap().is_none();
        child.kill().unwrap(); // SIGKILL
        child.wait().unwrap();
        if running {
            mid_run_kills += 1;
        }
        assert_nothing_half_written(&part);
        resumed_from.push(rows(&part));
    }
    eprintln!("killed with {resumed_from:?} rows written");
    assert!(
        mid_run_kills >= 5,
        "only {mid_run_kills} kills landed during the run"
    );
    let out = ok(&args);
    assert!(
        resumed_from.last() == Some(&grid_points) || out.contains("resumed at step"),
        "{out}"
    );

    assert_eq!(
        csv_without_seconds(&part.join("series.csv")),
        csv_without_seconds(&s.path("full/series.csv")),
        "series.csv after kills and resumes differs from the uninterrupted run's"
    );
    let (a, b) = (
        steps_without_seconds(&part.join("series.json")),
        steps_without_seconds(&s.path("full/series.json")),
    );
    assert_eq!(a.len(), b.len());
    if let Some((x, y)) = a.iter().zip(&b).find(|(x, y)| x != y) {
        panic!("series.json differs at step {}:\n{x}\n{y}", x["index"]);
    }
    let v = read_json(&part.join("series.json"));
    assert_eq!(v["finished"], Value::Bool(true));
    // The VTU snapshots are the positions: byte for byte the same.
    for k in [0, 17, 20, 40] {
        let name = format!("step_{k:04}.vtu");
        assert_eq!(
            std::fs::read(part.join(&name)).unwrap(),
            std::fs::read(s.path("full").join(&name)).unwrap(),
            "{name}"
        );
    }
    let back = std::fs::read_to_string(part.join("series.csv")).unwrap();
    assert_eq!(back.matches(",back,").count(), 20, "the back branch");
    // Hysteresis: no snap-through on this sweep, so the way back retraces the way down: the
    // same energy at each λ_m on both legs (to the solver's tolerance).
    let header: Vec<&str> = back.lines().next().unwrap().split(',').collect();
    let col = |n: &str| header.iter().position(|h| *h == n).unwrap();
    let rows: Vec<Vec<&str>> = back
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert!(rows.iter().all(|r| r[col("snap_through")] == "false"));
    for k in 0..20 {
        let (down, up) = (&rows[k], &rows[40 - k]);
        assert_eq!(down[0], up[0], "λ_m of rows {k} and {}", 40 - k);
        let (ed, eu): (f64, f64) = (
            down[col("energy")].parse().unwrap(),
            up[col("energy")].parse().unwrap(),
        );
        assert!(
            (ed - eu).abs() < 1e-9 * ed.abs(),
            "λ_m = {}: {ed} down, {eu} up",
            down[0]
        );
    }
    // A finished run resumed again does nothing and changes nothing.
    let before = std::fs::read(part.join("series.csv")).unwrap();
    let out = ok(&args);
    assert!(out.contains("nothing left to do"), "{out}");
    assert_eq!(std::fs::read(part.join("series.csv")).unwrap(), before);
}

#[test]
fn resume_refuses_a_changed_scene_a_foreign_folder_and_a_corrupt_state() {
    let s = Scratch::new("refuse");
    let quick = r#"{
  "mesh": {"ball": {"radius": 1, "edge": 0.5, "seed": 1}},
  "material": {"k_m": 0.013, "alpha_m": 0, "kappa_m": 2.5, "b_m": 5e4},
  "activity": {"lambda_m": {"from": 1, "to": 0.8, "step": 0.1}},
  "outputs": {"png": false}
}"#;
    let scene = s.write("q.json", quick);
    let out = s.s("out");
    ok(&["run", &scene, "--out", &out, "--no-progress"]);
    // A changed material parameter is named, with both values.
    let changed = s.write(
        "q2.json",
        &quick.replace("\"alpha_m\": 0,", "\"alpha_m\": 0.3,"),
    );
    let (code, _, err) = run(&["run", &changed, "--out", &out, "--resume"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("material.alpha_m") && err.contains("was 0.0, now 0.3"),
        "{err}"
    );
    // A default made explicit is the same scene.
    let same = s.write(
        "q3.json",
        &quick.replace(
            "\"png\": false}",
            "\"png\": false, \"vtu\": true}, \"solver\": {\"gradient_tol\": 1e-8}",
        ),
    );
    ok(&["run", &same, "--out", &out, "--resume"]);
    // A mesh parameter, and a changed sweep.
    let changed = s.write("q4.json", &quick.replace("\"edge\": 0.5", "\"edge\": 0.55"));
    let (code, _, err) = run(&["run", &changed, "--out", &out, "--resume"]);
    assert!(code == 2 && err.contains("mesh.ball.edge"), "{err}");
    let changed = s.write("q5.json", &quick.replace("\"to\": 0.8", "\"to\": 0.7"));
    let (code, _, err) = run(&["run", &changed, "--out", &out, "--resume"]);
    assert!(code == 2 && err.contains("activity.lambda_m.to"), "{err}");
    // A foreign folder.
    std::fs::create_dir_all(s.path("foreign")).unwrap();
    s.write("foreign/notes.txt", "mine");
    let (code, _, err) = run(&["run", &scene, "--out", &s.s("foreign"), "--resume"]);
    assert!(
        code == 2 && err.contains("not an elastocap run folder"),
        "{err}"
    );
    assert!(s.path("foreign/notes.txt").exists());
    // A corrupt state: the saved positions truncated, or run.json garbled.
    let st: Value = read_json(&s.path("out/state/run.json"));
    let x = s.path("out/state").join(st["x"].as_str().unwrap());
    let bytes = std::fs::read(&x).unwrap();
    std::fs::write(&x, &bytes[..bytes.len() - 8]).unwrap();
    // Only a not-finished run reads its state.
    let text = std::fs::read_to_string(s.path("out/state/run.json")).unwrap();
    std::fs::write(
        s.path("out/state/run.json"),
        text.replace("\"finished\": true", "\"finished\": false"),
    )
    .unwrap();
    let (code, _, err) = run(&["run", &scene, "--out", &out, "--resume"]);
    assert!(
        code == 2 && err.contains("corrupt") && err.contains("bytes"),
        "{err}"
    );
    std::fs::write(s.path("out/state/run.json"), "{\"format\": ").unwrap();
    let (code, _, err) = run(&["run", &scene, "--out", &out, "--resume"]);
    assert!(code == 2 && err.contains("corrupt"), "{err}");
    // Without --resume the run starts afresh and replaces it.
    ok(&["run", &scene, "--out", &out, "--no-progress"]);
    // An unwritable --out is an error before any work: a path below a file.
    let (code, _, err) = run(&["run", &scene, "--out", &s.s("q.json/sub")]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("output directory"), "{err}");
}

/// A 2 × 3 grid of tiny runs (ball edge 0.5, 3 steps each).
const GRID_SCENE: &str = r#"{
  "mesh": {"ball": {"radius": 1, "edge": 0.5, "seed": [1, 2]}},
  "material": {"k_m": 0.013, "alpha_m": [0, 0.3, 0.4], "kappa_m": 2.5, "b_m": 5e4},
  "activity": {"lambda_m": {"from": 1, "to": 0.8, "step": 0.1}},
  "outputs": {"png": false}
}"#;

const GRID_FOLDERS: [&str; 6] = [
    "seed=1_alpha_m=0",
    "seed=1_alpha_m=0.3",
    "seed=1_alpha_m=0.4",
    "seed=2_alpha_m=0",
    "seed=2_alpha_m=0.3",
    "seed=2_alpha_m=0.4",
];

/// Two grid folders hold the same files: `runs.csv`, `grid.json`, and in every run folder the
/// same `series.csv` and `series.json` steps (timing aside), VTU files and saved state.
fn assert_same_grid(a: &Path, b: &Path) {
    for f in ["runs.csv", "grid.json"] {
        assert_eq!(
            std::fs::read_to_string(a.join(f)).unwrap(),
            std::fs::read_to_string(b.join(f)).unwrap(),
            "{f}"
        );
    }
    for folder in GRID_FOLDERS {
        let (ra, rb) = (a.join(folder), b.join(folder));
        assert_eq!(
            csv_without_seconds(&ra.join("series.csv")),
            csv_without_seconds(&rb.join("series.csv")),
            "{folder}/series.csv"
        );
        assert_eq!(
            steps_without_seconds(&ra.join("series.json")),
            steps_without_seconds(&rb.join("series.json")),
            "{folder}/series.json"
        );
        let mut names: Vec<String> = std::fs::read_dir(&ra)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(
            names,
            [
                "series.csv",
                "series.json",
                "state",
                "step_0000.vtu",
                "step_0001.vtu",
                "step_0002.vtu"
            ]
        );
        for f in ["step_0000.vtu", "step_0002.vtu", "state/run.json"] {
            assert_eq!(
                std::fs::read(ra.join(f)).unwrap(),
                std::fs::read(rb.join(f)).unwrap(),
                "{folder}/{f}"
            );
        }
    }
}

#[test]
fn shards_merged_equal_one_unsharded_run_and_bad_merges_are_refused() {
    let s = Scratch::new("grid");
    let scene = s.write("grid.json", GRID_SCENE);
    // Unsharded, two runs at a time.
    let out = ok(&["run", &scene, "--out", &s.s("all"), "--jobs", "2"]);
    assert!(out.contains("6 of 6, 6 finished"), "{out}");
    let runs = std::fs::read_to_string(s.path("all/runs.csv")).unwrap();
    let lines: Vec<&str> = runs.lines().collect();
    assert_eq!(
        lines[0],
        "run,folder,mesh.ball.seed,material.alpha_m,finished,converged,steps"
    );
    assert_eq!(lines.len(), 7);
    assert_eq!(lines[5], "4,seed=2_alpha_m=0.3,2,0.3,true,true,3");
    // Each run is the run of its own scene: the folder of run 4 equals a plain run of
    // seed 2, α_m = 0.3.
    let single = s.write(
        "single.json",
        &GRID_SCENE
            .replace("[1, 2]", "2")
            .replace("[0, 0.3, 0.4]", "0.3"),
    );
    ok(&["run", &single, "--out", &s.s("single")]);
    assert_eq!(
        csv_without_seconds(&s.path("single/series.csv")),
        csv_without_seconds(&s.path("all/seed=2_alpha_m=0.3/series.csv"))
    );
    // Three uneven shards (2 runs each, interleaved), one at a time, merged.
    let shard_dirs: Vec<String> = (0..3).map(|i| s.s(&format!("shard{i}"))).collect();
    for (i, d) in shard_dirs.iter().enumerate() {
        let spec = format!("{i}/3");
        let out = ok(&["run", &scene, "--out", d, "--shard", &spec]);
        assert!(out.contains(&format!("2 of 6 (shard {i}/3)")), "{out}");
    }
    assert!(s.path("shard1/seed=1_alpha_m=0.3").is_dir());
    assert!(!s.path("shard1/seed=1_alpha_m=0").exists());
    let merged = s.s("merged");
    let mut args = vec!["merge", "--out", &merged];
    args.extend(shard_dirs.iter().map(String::as_str));
    let out = ok(&args);
    assert!(out.contains("6 from 3 shards"), "{out}");
    assert_same_grid(&s.path("all"), &s.path("merged"));
    // Merging again into the merged folder is allowed (same scene), into another is not.
    ok(&args);
    let refused = |args: &[&str], what: &str| {
        let (code, _, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(what), "{args:?}: {err}");
    };
    let m2 = s.s("m2");
    // A gap: shard 2 missing.
    refused(
        &["merge", "--out", &m2, &shard_dirs[0], &shard_dirs[1]],
        "shards 2/3 missing",
    );
    // An overlap.
    refused(
        &[
            "merge",
            "--out",
            &m2,
            &shard_dirs[0],
            &shard_dirs[1],
            &shard_dirs[2],
            &shard_dirs[1],
        ],
        "overlap",
    );
    // A foreign folder.
    refused(
        &["merge", "--out", &m2, &shard_dirs[0], &s.s("single")],
        "not a grid folder",
    );
    // A shard of another scene.
    let other = s.write(
        "other.json",
        &GRID_SCENE.replace("\"b_m\": 5e4", "\"b_m\": 6e4"),
    );
    let o2 = s.s("other2");
    ok(&["run", &other, "--out", &o2, "--shard", "2/3"]);
    refused(
        &["merge", "--out", &m2, &shard_dirs[0], &shard_dirs[1], &o2],
        "material.b_m",
    );
    // An unfinished run: its state says so.
    let st = s.path("shard2/seed=1_alpha_m=0.4/state/run.json");
    let text = std::fs::read_to_string(&st).unwrap();
    std::fs::write(
        &st,
        text.replace("\"finished\": true", "\"finished\": false"),
    )
    .unwrap();
    refused(&args_with(&m2, &shard_dirs), "has not finished");
    // A non-empty foreign --out.
    refused(&args_with(&s.s("shard0"), &shard_dirs), "another grid");
    // Resuming a shard against a changed list names the list.
    let changed = s.write(
        "changed.json",
        &GRID_SCENE.replace("[0, 0.3, 0.4]", "[0, 0.3, 0.5]"),
    );
    let (code, _, err) = run(&[
        "run",
        &changed,
        "--out",
        &shard_dirs[0],
        "--shard",
        "0/3",
        "--resume",
    ]);
    assert!(code == 2 && err.contains("material.alpha_m"), "{err}");
    let (code, _, err) = run(&[
        "run",
        &scene,
        "--out",
        &shard_dirs[0],
        "--shard",
        "1/3",
        "--resume",
    ]);
    assert!(code == 2 && err.contains("shard 0/3"), "{err}");
    // ... and resuming it as it was finishes the run left unfinished above.
    ok(&[
        "run",
        &scene,
        "--out",
        &shard_dirs[2],
        "--shard",
        "2/3",
        "--resume",
    ]);
}

fn args_with<'a>(out: &'a str, dirs: &'a [String]) -> Vec<&'a str> {
    let mut v = vec!["merge", "--out", out];
    v.extend(dirs.iter().map(String::as_str));
    v
}

#[test]
fn bad_grid_arguments_are_usage_errors_naming_them() {
    let s = Scratch::new("badgrid");
    let scene = s.write("grid.json", GRID_SCENE);
    let out = s.s("out");
    for bad in ["3/2", "0/0", "x/4"] {
        let (code, _, err) = run(&["run", &scene, "--out", &out, "--shard", bad]);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains(&format!("'{bad}' for '--shard'")), "{err}");
    }
    let (code, _, err) = run(&["run", &scene, "--out", &out, "--shard", "0/7"]);
    assert!(code == 2 && err.contains("6 runs"), "{err}");
    let (code, _, err) = run(&["run", &scene, "--out", &out, "--jobs", "0"]);
    assert!(code == 2 && err.contains("--jobs"), "{err}");
    // 201 seeds: more than the limit without --yes; nothing is written.
    let seeds: Vec<String> = (1..=201).map(|k| k.to_string()).collect();
    let big = s.write(
        "big.json",
        &GRID_SCENE
            .replace("[1, 2]", &format!("[{}]", seeds.join(", ")))
            .replace("[0, 0.3, 0.4]", "0"),
    );
    let (code, _, err) = run(&["run", &big, "--out", &s.s("big")]);
    assert!(
        code == 2 && err.contains("201 runs") && err.contains("--yes"),
        "{err}"
    );
    assert!(!s.path("big").exists());
    // One value out of range names its run and the field, before any run starts.
    let bad = s.write("bad.json", &GRID_SCENE.replace("[0, 0.3, 0.4]", "[0, 1.5]"));
    let (code, _, err) = run(&["run", &bad, "--out", &s.s("bad")]);
    assert!(
        code == 2 && err.contains("material.alpha_m") && err.contains("alpha_m=1.5"),
        "{err}"
    );
    assert!(!s.path("bad").exists());
    // Lists elsewhere are refused, naming where lists are allowed.
    let bad = s.write(
        "bad2.json",
        &GRID_SCENE.replace("\"to\": 0.8", "\"to\": [0.8, 0.7]"),
    );
    let (code, _, err) = run(&["run", &bad, "--out", &s.s("bad")]);
    assert!(
        code == 2 && err.contains("activity.lambda_m.to") && err.contains("material.kappa_m"),
        "{err}"
    );
    let (code, _, err) = run(&["merge", "--out", &s.s("m")]);
    assert_eq!(code, 2, "{err}");
}

/// Whether the Slurm test must run: ELASTOCAP_REQUIRE_SLURM=1 (set by `.ci/run`, which
/// installs the packages) makes every missing piece a failure.
fn slurm_required() -> bool {
    std::env::var("ELASTOCAP_REQUIRE_SLURM").is_ok_and(|v| v == "1")
}

/// Why this machine cannot start the test cluster, if it cannot.
fn slurm_missing() -> Option<String> {
    let uid = Command::new("id").arg("-u").output().ok()?;
    if String::from_utf8_lossy(&uid.stdout).trim() != "0" {
        return Some("not root (slurmd and munged need root)".into());
    }
    for b in [
        "munged",
        "slurmctld",
        "slurmd",
        "sbatch",
        "squeue",
        "scontrol",
    ] {
        let found = Command::new("sh")
            .args([
                "-c",
                &format!("PATH=\"$PATH:/usr/sbin:/sbin\"; command -v {b}"),
            ])
            .output()
            .is_ok_and(|o| o.status.success());
        if !found {
            return Some(format!(
                "{b} not found (scripts/slurm-test-cluster.sh install: apt-get install slurm-wlm munge)"
            ));
        }
    }
    None
}

/// One test cluster per machine at a time (the daemons use fixed ports): a lock directory
/// holding the owner's pid, taken over when that process is gone.
struct ClusterLock(PathBuf);

impl ClusterLock {
    fn take() -> ClusterLock {
        let dir = std::env::temp_dir().join("elastocap-slurm-test.lock");
        let deadline = Instant::now() + Duration::from_secs(600);
        loop {
            if std::fs::create_dir(&dir).is_ok() {
                std::fs::write(dir.join("pid"), std::process::id().to_string()).unwrap();
                return ClusterLock(dir);
            }
            let owner = std::fs::read_to_string(dir.join("pid")).unwrap_or_default();
            let alive =
                !owner.trim().is_empty() && Path::new(&format!("/proc/{}", owner.trim())).exists();
            if !alive {
                let _ = std::fs::remove_dir_all(&dir);
                continue;
            }
            assert!(
                Instant::now() < deadline,
                "the Slurm test cluster stayed locked by pid {owner}"
            );
            std::thread::sleep(Duration::from_millis(500));
        }
    }
}

impl Drop for ClusterLock {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The cluster started by scripts/slurm-test-cluster.sh, stopped on drop (also on a panic).
struct Cluster {
    dir: PathBuf,
    conf: String,
    _lock: ClusterLock,
}

fn cluster_script() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scripts/slurm-test-cluster.sh")
}

impl Cluster {
    fn start(dir: PathBuf) -> Cluster {
        let lock = ClusterLock::take();
        let out = Command::new(cluster_script())
            .arg("start")
            .arg(&dir)
            .output()
            .expect("the cluster script runs");
        assert!(
            out.status.success(),
            "starting the Slurm test cluster failed: {}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        Cluster {
            conf: dir.join("slurm.conf").display().to_string(),
            dir,
            _lock: lock,
        }
    }

    fn cmd(&self, program: &str) -> Command {
        let mut c = Command::new(program);
        c.env("SLURM_CONF", &self.conf);
        c
    }

    /// `scontrol show job ID`'s `JobState`s (one per array task).
    fn states(&self, job: &str) -> Vec<String> {
        let out = self
            .cmd("scontrol")
            .args(["show", "job", job])
            .output()
            .unwrap();
        String::from_utf8_lossy(&out.stdout)
            .split_whitespace()
            .filter_map(|w| w.strip_prefix("JobState="))
            .map(String::from)
            .collect()
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        let _ = Command::new(cluster_script())
            .arg("stop")
            .arg(&self.dir)
            .status();
    }
}

#[test]
fn a_grid_as_a_slurm_array_on_a_real_cluster_merges_to_the_unsharded_run() {
    if let Some(why) = slurm_missing() {
        assert!(
            !slurm_required(),
            "ELASTOCAP_REQUIRE_SLURM=1 but the Slurm test cannot run: {why}"
        );
        eprintln!(
            "NOT RUN: the Slurm test needs a local single-node cluster: {why}. `.ci/run` installs \
             it and sets ELASTOCAP_REQUIRE_SLURM=1, which turns this into a failure."
        );
        return;
    }
    let t0 = Instant::now();
    let s = Scratch::new("slurm");
    let scene = s.write("grid.json", GRID_SCENE);
    let cluster = Cluster::start(s.path("cluster"));
    let started = t0.elapsed();
    // Three array tasks for six runs, and the dependent merge.
    let out = cluster
        .cmd(BIN)
        .args([
            "--json",
            "slurm",
            &scene,
            "--out",
            &s.s("slurm"),
            "--tasks",
            "3",
            "--time",
            "5",
            "--submit",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let array = v["array_job"].as_str().unwrap().to_string();
    let merge = v["merge_job"].as_str().unwrap().to_string();
    let script = std::fs::read_to_string(s.path("slurm/slurm/array.sbatch")).unwrap();
    assert!(script.contains("#SBATCH --array=0-2"), "{script}");
    assert!(
        script.contains("--shard \"$SLURM_ARRAY_TASK_ID/3\" --resume"),
        "{script}"
    );
    // Wait for the merge job (it starts only after every array task succeeded).
    let deadline = Instant::now() + Duration::from_secs(180);
    loop {
        let st = cluster.states(&merge);
        if st.iter().any(|s| s == "COMPLETED") {
            break;
        }
        assert!(
            !st.iter()
                .any(|s| ["FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL"].contains(&s.as_str())),
            "merge job {merge}: {st:?}; array {array}: {:?}; logs: {}",
            cluster.states(&array),
            logs(&s.path("slurm/slurm/logs"))
        );
        assert!(
            Instant::now() < deadline,
            "the Slurm jobs did not finish in 180 s: array {:?}, merge {st:?}; logs: {}",
            cluster.states(&array),
            logs(&s.path("slurm/slurm/logs"))
        );
        std::thread::sleep(Duration::from_millis(300));
    }
    let array_states = cluster.states(&array);
    assert_eq!(array_states.len(), 3, "{array_states:?}");
    assert!(
        array_states.iter().all(|s| s == "COMPLETED"),
        "{array_states:?}"
    );
    let submitted = t0.elapsed();
    // The merged grid equals one unsharded run on this machine.
    ok(&["run", &scene, "--out", &s.s("local")]);
    assert_same_grid(&s.path("local"), &s.path("slurm/merged"));
    drop(cluster);
    eprintln!(
        "slurm test: cluster up in {:.1} s, array + merge done {:.1} s after that",
        started.as_secs_f64(),
        (submitted - started).as_secs_f64()
    );
}

fn logs(dir: &Path) -> String {
    let mut out = String::new();
    for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        out += &format!(
            "\n--- {}\n{}",
            e.path().display(),
            std::fs::read_to_string(e.path()).unwrap_or_default()
        );
    }
    out
}

#[test]
fn a_run_with_outputs_movie_writes_a_paraview_collection_frames_and_a_gif() {
    let s = Scratch::new("movie");
    let scene = s.write(
        "movie.json",
        r#"{
  "mesh": {"ball": {"radius": 1, "edge": 0.5, "seed": 1}},
  "material": {"k_m": 0.013, "alpha_m": 0.4, "kappa_m": 2.5, "b_m": 5e4},
  "activity": {"lambda_m": {"from": 1, "to": 0.8, "step": 0.1}, "back": true},
  "outputs": {"png": false, "movie": true}
}"#,
    );
    let dir = s.path("out");
    ok(&["run", &scene, "--out", &s.s("out")]);
    // series.pvd: one DataSet per step, timestep = index, lambda_m and branch as in series.csv.
    let pvd = std::fs::read_to_string(dir.join("series.pvd")).unwrap();
    assert!(
        pvd.starts_with("<?xml") && pvd.contains("type=\"Collection\""),
        "{pvd}"
    );
    let csv = std::fs::read_to_string(dir.join("series.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 5);
    let sets: Vec<&str> = pvd.lines().filter(|l| l.contains("<DataSet")).collect();
    assert_eq!(sets.len(), 5);
    let attr = |l: &str, k: &str| -> String {
        let start = l.find(&format!(" {k}=\"")).unwrap() + k.len() + 3;
        l[start..].split('"').next().unwrap().to_string()
    };
    for (k, (set, row)) in sets.iter().zip(&rows).enumerate() {
        assert_eq!(attr(set, "timestep"), k.to_string());
        assert_eq!(attr(set, "lambda_m"), row[0]);
        assert_eq!(attr(set, "branch"), row[13]);
        let f = attr(set, "file");
        elastocap_mesh::TetMesh::read_vtu(dir.join(&f)).unwrap();
    }
    assert_eq!(attr(sets[3], "branch"), "back");
    // The GIF: five frames of the fixed size, looping.
    let file = std::fs::File::open(dir.join("movie.gif")).unwrap();
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut dec = opts.read_info(file).unwrap();
    assert_eq!((dec.width(), dec.height()), (400, 400));
    let mut frames = 0;
    while let Some(f) = dec.read_next_frame().unwrap() {
        assert_eq!((f.width, f.height), (400, 400));
        frames += 1;
    }
    assert_eq!(frames, 5);
    // Frame 0, the nearly passive ball, seen by an orthographic camera: its silhouette is a
    // disc, π/4 of its bounding box, as tall as it is wide.
    let dec = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(dir.join("frame_0000.png")).unwrap(),
    ));
    let mut reader = dec.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (400, 400));
    let (mut area, mut xs, mut ys) = (0usize, (400, 0), (400, 0));
    // Between the title (top 28 px) and the colour bar's caption (bottom 56 px).
    for y in 28..344usize {
        for x in 0..400usize {
            let p = &buf[3 * (400 * y + x)..3 * (400 * y + x) + 3];
            if p != [255, 255, 255] {
                area += 1;
                xs = (xs.0.min(x), xs.1.max(x));
                ys = (ys.0.min(y), ys.1.max(y));
            }
        }
    }
    let (w, h) = ((xs.1 - xs.0 + 1) as f64, (ys.1 - ys.0 + 1) as f64);
    assert!((w / h - 1.0).abs() < 0.06, "silhouette {w} × {h}");
    let disc = std::f64::consts::PI / 4.0 * w * h;
    assert!(
        (area as f64 / disc - 1.0).abs() < 0.06,
        "area {area} against a disc's {disc}"
    );
    // The frames differ: the shape and its colours change along the sweep.
    assert_ne!(
        std::fs::read(dir.join("frame_0000.png")).unwrap(),
        std::fs::read(dir.join("frame_0002.png")).unwrap()
    );
    // The movie needs the VTU files.
    let bad = s.write(
        "bad.json",
        &std::fs::read_to_string(s.path("movie.json"))
            .unwrap()
            .replace("\"png\": false", "\"png\": false, \"vtu\": false"),
    );
    let (code, _, err) = run(&["run", &bad, "--out", &s.s("bad")]);
    assert!(code == 2 && err.contains("outputs.movie"), "{err}");
}

#[test]
fn the_program_sweeps_exactly_as_the_library_does() {
    // What the bench compares against: the library's sweep of the same mesh and options gives
    // the program's numbers bit for bit (energies, iterations), so the machinery changes nothing.
    use elastocap_springs::sweep::{SweepOptions, sweep};
    use elastocap_springs::{Conventions, Material, Model, SpringConstant};
    let s = Scratch::new("library");
    let scene = s.write("k.json", KILL_SCENE);
    ok(&["run", &scene, "--out", &s.s("out")]);
    let mesh = elastocap_mesh::ball(1.0, 0.35, 1).unwrap();
    let conv = Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    };
    let mut model = Model::new(&mesh, Material::paper(0.4), conv, 1.0).unwrap();
    let mut x = model.rest_positions().to_vec();
    let opts = SweepOptions {
        from: 1.0,
        to: 0.5,
        step: 0.025,
        min_step: 0.025 / 16.0,
        back: true,
        ..Default::default()
    };
    let recs = sweep(&mut model, &mut x, &opts, |_, _| Ok(())).unwrap();
    let csv = std::fs::read_to_string(s.path("out/series.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |n: &str| header.iter().position(|h| *h == n).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), recs.len());
    for (r, rec) in rows.iter().zip(&recs) {
        assert_eq!(r[col("energy")], rec.energies.total().to_string());
        assert_eq!(r[col("iterations")], rec.iterations.to_string());
        assert_eq!(r[col("gradient_inf")], rec.report.gradient_inf.to_string());
    }
}

#[test]
fn a_grid_killed_while_two_runs_are_in_flight_resumes_to_the_uninterrupted_grid() {
    let s = Scratch::new("gridkill");
    let scene = s.write(
        "g.json",
        &KILL_SCENE
            .replace("\"alpha_m\": 0.4", "\"alpha_m\": [0.3, 0.4]")
            .replace(", \"back\": true", ""),
    );
    ok(&["run", &scene, "--out", &s.s("all")]);
    let part = s.s("part");
    let args = ["run", &scene, "--out", &part, "--jobs", "2", "--resume"];
    let mut rng = Rng::new();
    let first = s.path("part/alpha_m=0.3");
    let mut mid_run_kills = 0;
    for _ in 0..2 {
        let mut child = spawn(&args);
        let target = rows(&first) + 2 + rng.below(6) as usize;
        let deadline = Instant::now() + Duration::from_secs(60);
        while rows(&first) < target.min(19) && Instant::now() < deadline {
            if child.try_wait().unwrap().is_some() {
                break;
            }
            std::thread::sleep(Duration::from_micros(300));
        }
        if child.try_wait().unwrap().is_none() {
            mid_run_kills += 1;
        }
        child.kill().unwrap();
        child.wait().unwrap();
        assert_nothing_half_written(&first);
    }
    assert_eq!(mid_run_kills, 2);
    let runs = std::fs::read_to_string(s.path("part/runs.csv")).unwrap();
    assert!(
        runs.contains(",false,"),
        "killed runs are not finished: {runs}"
    );
    ok(&args);
    for f in ["runs.csv", "grid.json"] {
        assert_eq!(
            std::fs::read_to_string(s.path("all").join(f)).unwrap(),
            std::fs::read_to_string(s.path("part").join(f)).unwrap(),
            "{f}"
        );
    }
    for run in ["alpha_m=0.3", "alpha_m=0.4"] {
        assert_eq!(
            csv_without_seconds(&s.path("all").join(run).join("series.csv")),
            csv_without_seconds(&s.path("part").join(run).join("series.csv")),
            "{run}"
        );
    }
}

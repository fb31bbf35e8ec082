//! Sweeps at scale, against the real binary: kill-and-resume (SIGKILL at varied moments, then
//! `--resume`, compared with an uninterrupted run), refused resumes, parameter grids, shards
//! and `merge`, and the Slurm array on a real single-node cluster.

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
/// `state/run.json` parse, every `step_*.vtu` reads back as a mesh.
fn assert_nothing_half_written(dir: &Path) {
    for entry in std::fs::read_dir(dir).unwrap() {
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

//! Fuzzing what users feed the program (a proptest harness on the stable toolchain): the scene
//! parser and the checks `elastocap run` makes before any mesh is built, on mutations of a
//! valid scene (a value of the wrong type, a key removed or added, hostile numbers, deep
//! nesting, long and many lists) and on arbitrary bytes; and the readers of the program's own
//! folders — `--resume` (`state/run.json`, the state file, `series.csv`, `series.json`) and
//! `merge` (`grid.json`, `runs.csv`, each run's state) — on corrupted and truncated copies of
//! real folders.
//!
//! Each input gives a result or a typed error; never a panic (proptest fails a case that
//! panics), never a case slower than [`SLOW`]. A scene with one mutated key that is refused
//! names that key. A corrupted folder that is accepted gives the same `series.csv` (timing
//! aside) and the same merged `runs.csv` as the intact one, and merge writes nothing outside
//! `--out`. `PROPTEST_CASES=N cargo test -p elastocap --test fuzz` runs a longer pass.
//!
//! Size: the scene fuzzer and the folder fuzzer share the scratch, timing and hostile-value
//! helpers and the fixed regressions of each bug found; to split into tests/fuzz/ by reader.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use clap::Parser as _;
use elastocap::cli::Cli;
use elastocap::run::{grid, scene::Scene};
use proptest::prelude::*;
use serde_json::{Value, json};

/// No case may take longer (the slowest seen is far below; a hang would be far above).
const SLOW: Duration = Duration::from_secs(20);

static CASE: AtomicUsize = AtomicUsize::new(0);

fn scratch(what: &str) -> PathBuf {
    let k = CASE.fetch_add(1, Ordering::Relaxed);
    let d = std::env::temp_dir().join(format!("elastocap-fuzz-{}-{what}-{k}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// A valid scene with every section (a ball of edge 0.6, two λ_m steps: well under a second).
fn seed_scene() -> Value {
    json!({
        "mesh": {"ball": {"radius": 1, "edge": 0.6, "seed": 3}},
        "material": {"k_m": 0.013, "alpha_m": 0.4, "kappa_m": 2.5, "b_m": 5e4},
        "activity": {"lambda_m": {"from": 1, "to": 0.9, "step": 0.1}, "min_step": 0.01,
                     "jump_refinements": 2},
        "solver": {"gradient_tol": 1e-6, "max_iterations": 50},
        "continuum": {"mu": 4, "edge": 0.6},
        "outputs": {"vtu": false}
    })
}

/// The dotted paths of every value in `v` (objects and leaves).
fn paths(v: &Value, prefix: &str, out: &mut Vec<String>) {
    if let Value::Object(m) = v {
        for (k, child) in m {
            let p = if prefix.is_empty() {
                k.clone()
            } else {
                format!("{prefix}.{k}")
            };
            out.push(p.clone());
            paths(child, &p, out);
        }
    }
}

/// The seed as the parser fills it in (every key with its default), so that every key the
/// scene knows is mutated.
fn full_scene() -> &'static (Value, Vec<String>) {
    static FULL: OnceLock<(Value, Vec<String>)> = OnceLock::new();
    FULL.get_or_init(|| {
        let s = Scene::parse(&seed_scene().to_string()).unwrap();
        let mut v = serde_json::to_value(&s).unwrap();
        // The canonical form drops unset options; put back the seed's.
        v["activity"]["min_step"] = json!(0.01);
        v["activity"]["jump_refinements"] = json!(2);
        v["continuum"]["edge"] = json!(0.6);
        let mut p = Vec::new();
        paths(&v, "", &mut p);
        (v, p)
    })
}

fn hostile() -> Vec<Value> {
    vec![
        json!("x"),
        json!(""),
        json!(-1),
        json!(0),
        json!(-0.0),
        json!(1e308),
        json!(-1e308),
        json!(5e-324),
        json!(1.5),
        json!(0.3),
        json!(u64::MAX),
        json!(i64::MIN),
        json!(true),
        json!(null),
        json!({}),
        json!({"bogus": 1}),
        json!([]),
        json!([1, 2]),
        json!(1e-300),
        json!(1_000_000_000u64),
        json!("a".repeat(100_000)),
    ]
}

/// One edit of a JSON document.
#[derive(Debug, Clone)]
enum Mutation {
    /// The value at path `path` (an index into the document's paths) becomes hostile value
    /// `value`.
    Set { path: usize, value: usize },
    /// The key is removed.
    Remove { path: usize },
    /// An unknown key `bogus` is added next to it.
    Add { path: usize },
    /// The value is wrapped in `depth` objects `{"a": ...}`.
    Nest { path: usize, depth: usize },
    /// The value becomes a list of `n` distinct numbers near it.
    List { path: usize, n: usize },
    /// The text is cut after this fraction of its bytes.
    Truncate { at: f64 },
}

fn mutation(n_paths: usize) -> impl Strategy<Value = Mutation> {
    let n_hostile = hostile().len();
    prop_oneof![
        4 => (0..n_paths, 0..n_hostile).prop_map(|(path, value)| Mutation::Set { path, value }),
        1 => (0..n_paths).prop_map(|path| Mutation::Remove { path }),
        1 => (0..n_paths).prop_map(|path| Mutation::Add { path }),
        1 => (0..n_paths, 1usize..400).prop_map(|(path, depth)| Mutation::Nest { path, depth }),
        1 => (0..n_paths, 1usize..3000).prop_map(|(path, n)| Mutation::List { path, n }),
        1 => (0.0..1.0f64).prop_map(|at| Mutation::Truncate { at }),
    ]
}

fn split(path: &str) -> (Vec<&str>, &str) {
    let mut parts: Vec<&str> = path.split('.').collect();
    let leaf = parts.pop().unwrap();
    (parts, leaf)
}

fn parent_mut<'a>(v: &'a mut Value, parents: &[&str]) -> &'a mut serde_json::Map<String, Value> {
    let mut cur = v;
    for p in parents {
        cur = cur.get_mut(*p).unwrap();
    }
    cur.as_object_mut().unwrap()
}

/// Applies `m` to the document `v` with paths `all`; returns the text and the key the edit
/// is about (`None` for truncation).
fn apply(v: &Value, all: &[String], m: &Mutation) -> (String, Option<String>) {
    let mut v = v.clone();
    let key = |i: usize| all[i % all.len()].clone();
    match *m {
        Mutation::Set { path, value } => {
            let p = key(path);
            let (parents, leaf) = split(&p);
            parent_mut(&mut v, &parents).insert(leaf.into(), hostile()[value].clone());
            (v.to_string(), Some(p))
        }
        Mutation::Remove { path } => {
            let p = key(path);
            let (parents, leaf) = split(&p);
            parent_mut(&mut v, &parents).remove(leaf);
            (v.to_string(), Some(p))
        }
        Mutation::Add { path } => {
            let p = key(path);
            let (parents, _) = split(&p);
            parent_mut(&mut v, &parents).insert("bogus".into(), json!(1));
            (v.to_string(), Some("bogus".into()))
        }
        Mutation::Nest { path, depth } => {
            let p = key(path);
            let (parents, leaf) = split(&p);
            let map = parent_mut(&mut v, &parents);
            let inner = map.get(leaf).cloned().unwrap_or(Value::Null).to_string();
            let text = format!("{}{inner}{}", r#"{"a":"#.repeat(depth), "}".repeat(depth));
            map.insert(leaf.into(), json!("@NEST@"));
            (v.to_string().replace(r#""@NEST@""#, &text), Some(p))
        }
        Mutation::List { path, n } => {
            let p = key(path);
            let (parents, leaf) = split(&p);
            let map = parent_mut(&mut v, &parents);
            let base = map.get(leaf).and_then(Value::as_f64).unwrap_or(1.0);
            let list: Vec<Value> = (0..n)
                .map(|k| json!(base * (1.0 + 1e-9 * k as f64)))
                .collect();
            map.insert(leaf.into(), Value::Array(list));
            (v.to_string(), Some(p))
        }
        Mutation::Truncate { at } => {
            let s = v.to_string();
            let mut cut = (at * s.len() as f64) as usize;
            while !s.is_char_boundary(cut) {
                cut -= 1;
            }
            (s[..cut].to_string(), None)
        }
    }
}

/// What `elastocap run SCENE` checks before building a mesh: the grid expanded, every run's
/// scene checked (for the first 50 runs; the others are the same checks on other values).
fn check_scene(text: &str, dir: &Path) -> Result<usize, String> {
    let g = grid::parse(text).map_err(|e| format!("{e:#}"))?;
    for run in g.runs.iter().take(50) {
        run.scene.check(dir).map_err(|e| format!("{e:#}"))?;
    }
    Ok(g.runs.len())
}

/// The key an error about `path` must name: the leaf (`k_m` of `material.k_m`).
fn named(err: &str, path: &str) -> bool {
    let (_, leaf) = split(path);
    err.contains(leaf)
}

fn timed<T>(what: &str, f: impl FnOnce() -> T) -> T {
    let t = Instant::now();
    let r = f();
    assert!(t.elapsed() < SLOW, "{what} took {:?}", t.elapsed());
    r
}

#[test]
fn the_seed_scene_is_valid() {
    let (v, all) = full_scene();
    let dir = scratch("seed");
    assert_eq!(check_scene(&v.to_string(), &dir), Ok(1));
    // Every key of the scene is mutated: the sections and their keys (docs/scenes.md).
    for k in [
        "mesh.ball.seed",
        "material.b_m",
        "activity.lambda_m.step",
        "solver.max_iterations",
        "conventions.bending_reference",
        "continuum.mu",
        "outputs.movie",
    ] {
        assert!(all.iter().any(|p| p == k), "{k} missing from {all:?}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(400), ..ProptestConfig::default() })]

    /// One edit: accepted, or refused naming the key edited (deep nesting beyond serde_json's
    /// recursion limit is refused as such; a truncated file as not valid JSON).
    #[test]
    fn one_edit_of_a_scene_is_accepted_or_named(m in mutation(full_scene().1.len())) {
        let (v, all) = full_scene();
        let (text, key) = apply(v, all, &m);
        let dir = scratch("scene");
        let r = timed("the scene check", || check_scene(&text, &dir));
        if let Err(e) = &r {
            prop_assert!(!e.contains("panicked"), "{e}");
            match (&m, key) {
                (Mutation::Nest { depth, .. }, Some(k)) if *depth > 100 => prop_assert!(
                    e.contains("recursion limit") || named(e, &k),
                    "{m:?}: {e}"
                ),
                (_, Some(k)) => prop_assert!(named(e, &k), "{m:?} at {k}: {e}"),
                (_, None) => prop_assert!(e.contains("not a valid JSON scene"), "{m:?}: {e}"),
            }
        }
        std::fs::remove_dir_all(&dir).ok();
    }

    /// Several edits at once, and any bytes at all: a result or an error, never a panic.
    #[test]
    fn many_edits_and_arbitrary_bytes_never_panic(
        // Lists left out here: two lists of 1565 and 145 values (227k runs) took 32 s to expand
        // in this pass (now refused before the expansion, grid.rs
        // `a_grid_over_the_limit_is_refused_before_it_is_expanded`, but the harness's parse
        // has no --yes check); one list is the single-edit harness's.
        ms in prop::collection::vec(
            mutation(full_scene().1.len()).prop_filter("no lists", |m| !matches!(m, Mutation::List { .. })),
            1..6,
        ),
        bytes in prop::collection::vec(any::<u8>(), 0..400),
    ) {
        let (v0, _) = full_scene();
        let mut v = v0.clone();
        for m in &ms {
            let mut all = Vec::new();
            paths(&v, "", &mut all);
            if all.is_empty() {
                break;
            }
            let (text, _) = apply(&v, &all, m);
            match serde_json::from_str::<Value>(&text) {
                Ok(next) if next.is_object() => v = next,
                _ => break,
            }
        }
        let dir = scratch("edits");
        timed("the scene check", || check_scene(&v.to_string(), &dir)).ok();
        let text = String::from_utf8_lossy(&bytes);
        timed("the scene check", || check_scene(&text, &dir)).ok();
        std::fs::remove_dir_all(&dir).ok();
    }
}

/// Found while writing the harness (reading grid.rs): eight lists of 300 values overflowed the
/// run count (a panic in debug builds, a wrapped count in release); now an error before any
/// run is built.
#[test]
fn lists_whose_product_overflows_are_refused() {
    let mut v = seed_scene();
    v["mesh"]["ball"]["vertices"] = json!(1);
    for k in grid::GRID_KEYS {
        let (parents, leaf) = split(k);
        let map = parent_mut(&mut v, &parents);
        let integer = map.get(leaf).is_some_and(Value::is_u64);
        let list = (0..300u64)
            .map(|i| {
                if integer {
                    json!(i + 1)
                } else {
                    json!(1.0 + 1e-6 * i as f64)
                }
            })
            .collect();
        map.insert(leaf.into(), Value::Array(list));
    }
    let t = Instant::now();
    let e = grid::parse(&v.to_string()).unwrap_err().to_string();
    assert!(e.contains("runs; at most 1000000"), "{e}");
    assert!(t.elapsed() < Duration::from_secs(5), "{:?}", t.elapsed());
}

/// Found while writing the harness: duplicates were looked for by scanning the values seen (10⁵ values:
/// 5·10⁹ comparisons); now a set. A list of 10⁵ distinct values is refused (over the run limit
/// it is not, so it is expanded: this checks the duplicate search and the expansion together).
#[test]
fn a_long_list_is_checked_promptly() {
    let mut v = seed_scene();
    let n = 100_000;
    v["material"]["k_m"] = Value::Array((0..n).map(|k| json!(0.01 + 1e-9 * k as f64)).collect());
    let mut dup = v.clone();
    dup["material"]["k_m"][n - 1] = json!(0.01);
    let t = Instant::now();
    let e = grid::parse(&dup.to_string()).unwrap_err().to_string();
    assert!(e.contains("material.k_m") && e.contains("twice"), "{e}");
    assert!(t.elapsed() < Duration::from_secs(5), "{:?}", t.elapsed());
}

/// Nesting far beyond serde_json's recursion limit (128) is refused as such, at once.
#[test]
fn deep_nesting_is_refused() {
    for depth in [200, 100_000] {
        let text = format!("{}1{}", r#"{"mesh":"#.repeat(depth), "}".repeat(depth));
        let e = format!("{:#}", grid::parse(&text).unwrap_err());
        assert!(e.contains("recursion limit"), "{e}");
    }
}

/// A ball of 10⁹ vertices (or an edge that asks for as many) is refused before any mesh is
/// built, naming the key and the limit.
#[test]
fn a_billion_vertices_is_refused_naming_the_key() {
    let dir = scratch("big");
    let mut v = seed_scene();
    v["mesh"]["ball"] = json!({"radius": 1, "vertices": 1_000_000_000u64});
    let e = check_scene(&v.to_string(), &dir).unwrap_err();
    assert!(
        e.contains("mesh.ball.vertices") && e.contains("5000000"),
        "{e}"
    );
}

// ---- The program's own folders --------------------------------------------------------------

/// Runs `elastocap args...` in this process (no panic hook: a panic fails the test).
fn program(args: &[&str]) -> Result<(), String> {
    let mut all = vec!["elastocap"];
    all.extend_from_slice(args);
    let cli = Cli::try_parse_from(all).map_err(|e| e.to_string())?;
    cli.command
        .run(&cli.global)
        .map(|_| ())
        .map_err(|e| format!("{e:#}"))
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let dst = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &dst);
        } else {
            std::fs::copy(e.path(), dst).unwrap();
        }
    }
}

/// Every file under `dir`, relative to it, sorted.
fn files(dir: &Path) -> Vec<PathBuf> {
    fn walk(root: &Path, d: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(root, &p, out);
            } else {
                out.push(p.strip_prefix(root).unwrap().to_path_buf());
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

/// `series.csv` without the `seconds` column (the only one that differs between two runs).
fn series_without_time(dir: &Path) -> String {
    let text = std::fs::read_to_string(dir.join("series.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == "seconds").unwrap();
    text.lines()
        .map(|l| {
            l.split(',')
                .enumerate()
                .filter(|(i, _)| *i != col)
                .map(|(_, c)| c)
                .collect::<Vec<_>>()
                .join(",")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The intact folders the corruptions start from: one finished run, and a two-run grid
/// (`material.k_m` listed) run as shards 0/2 and 1/2 plus their merge.
struct Folders {
    root: PathBuf,
    scene: PathBuf,
    run: PathBuf,
    grid_scene: PathBuf,
    shards: [PathBuf; 2],
    merged_runs_csv: String,
}

fn folders() -> &'static Folders {
    static F: OnceLock<Folders> = OnceLock::new();
    F.get_or_init(|| {
        let root = scratch("folders");
        let scene = root.join("scene.json");
        std::fs::write(&scene, seed_scene().to_string()).unwrap();
        let run = root.join("run");
        program(&[
            "run",
            scene.to_str().unwrap(),
            "--out",
            run.to_str().unwrap(),
        ])
        .unwrap();
        let mut g = seed_scene();
        g["material"]["k_m"] = json!([0.013, 0.02]);
        let grid_scene = root.join("grid.json");
        std::fs::write(&grid_scene, g.to_string()).unwrap();
        let shards = [root.join("shard0"), root.join("shard1")];
        for (i, d) in shards.iter().enumerate() {
            let s = format!("{i}/2");
            program(&[
                "run",
                grid_scene.to_str().unwrap(),
                "--out",
                d.to_str().unwrap(),
                "--shard",
                &s,
            ])
            .unwrap();
        }
        let merged = root.join("merged");
        program(&[
            "merge",
            "--out",
            merged.to_str().unwrap(),
            shards[0].to_str().unwrap(),
            shards[1].to_str().unwrap(),
        ])
        .unwrap();
        let merged_runs_csv = std::fs::read_to_string(merged.join("runs.csv")).unwrap();
        Folders {
            root,
            scene,
            run,
            grid_scene,
            shards,
            merged_runs_csv,
        }
    })
}

/// One corruption of one file.
#[derive(Debug, Clone)]
enum Corruption {
    /// A JSON file's value at one of its paths becomes a hostile value.
    Json { path: usize, value: usize },
    /// The file is cut after this fraction of its bytes.
    Truncate { at: f64 },
    /// One byte is overwritten.
    Byte { at: f64, byte: u8 },
    /// The file is removed.
    Remove,
    /// Bytes are appended.
    Append { n: usize },
}

fn corruption() -> impl Strategy<Value = Corruption> {
    let n_hostile = hostile().len() + folder_tokens().len();
    prop_oneof![
        4 => (0usize..1000, 0..n_hostile).prop_map(|(path, value)| Corruption::Json { path, value }),
        2 => (0.0..1.0f64).prop_map(|at| Corruption::Truncate { at }),
        2 => (0.0..1.0f64, any::<u8>()).prop_map(|(at, byte)| Corruption::Byte { at, byte }),
        1 => Just(Corruption::Remove),
        1 => (1usize..64).prop_map(|n| Corruption::Append { n }),
    ]
}

/// Values aimed at the folder formats: other state-file names, folder names leading out of the
/// grid, shards with N = 0.
fn folder_tokens() -> Vec<Value> {
    vec![
        json!("x_0000.bin"),
        json!("../../scene.json"),
        json!("/"),
        json!(".."),
        json!("."),
        json!({"index": 0, "count": 0}),
        json!({"index": 3, "count": 2}),
        json!(["k_m=0.013", "k_m=0.013"]),
        json!(["../run", "k_m=0.02"]),
        json!(["", "k_m=0.02"]),
        json!(usize::MAX),
        json!(2_305_843_009_213_693_952u64),
    ]
}

/// Applies `c` to the file `path` (whose paths, for JSON, are listed in document order).
fn corrupt(path: &Path, c: &Corruption) {
    let Ok(bytes) = std::fs::read(path) else {
        return;
    };
    let out: Option<Vec<u8>> = match *c {
        Corruption::Json { path: i, value } => {
            let Ok(mut v) = serde_json::from_slice::<Value>(&bytes) else {
                return;
            };
            let mut all = Vec::new();
            paths(&v, "", &mut all);
            if all.is_empty() {
                return;
            }
            let p = all[i % all.len()].clone();
            let tokens: Vec<Value> = hostile().into_iter().chain(folder_tokens()).collect();
            let (parents, leaf) = split(&p);
            parent_mut(&mut v, &parents).insert(leaf.into(), tokens[value].clone());
            Some(serde_json::to_vec(&v).unwrap())
        }
        Corruption::Truncate { at } => Some(bytes[..(at * bytes.len() as f64) as usize].to_vec()),
        Corruption::Byte { at, byte } => {
            let mut b = bytes;
            if !b.is_empty() {
                let k = ((at * b.len() as f64) as usize).min(b.len() - 1);
                b[k] = byte;
            }
            Some(b)
        }
        Corruption::Remove => None,
        Corruption::Append { n } => {
            let mut b = bytes;
            b.extend(std::iter::repeat_n(b'7', n));
            Some(b)
        }
    };
    match out {
        Some(b) => std::fs::write(path, b).unwrap(),
        None => std::fs::remove_file(path).unwrap(),
    }
}

/// The files of a finished run that `--resume` reads.
const RUN_FILES: [&str; 4] = [
    "state/run.json",
    "state/x_0001.bin",
    "series.csv",
    "series.json",
];

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(48), ..ProptestConfig::default() })]

    /// `--resume` on a corrupted copy of a finished run: refused with a reason, or accepted with
    /// the same series as the intact run.
    #[test]
    fn resume_of_a_corrupted_run_is_refused_or_correct(
        file in 0..RUN_FILES.len(),
        cs in prop::collection::vec(corruption(), 1..3),
    ) {
        let f = folders();
        let dir = scratch("resume");
        let run = dir.join("run");
        copy_dir(&f.run, &run);
        for c in &cs {
            corrupt(&run.join(RUN_FILES[file]), c);
        }
        let r = timed("resume", || program(&[
            "run", f.scene.to_str().unwrap(), "--out", run.to_str().unwrap(), "--resume",
        ]));
        match r {
            Ok(()) => prop_assert_eq!(series_without_time(&run), series_without_time(&f.run)),
            Err(e) => prop_assert!(e.contains("cannot resume") || e.contains(RUN_FILES[file].rsplit('/').next().unwrap()) || e.contains("scene"), "{}", e),
        }
        std::fs::remove_dir_all(&dir).ok();
    }

    /// `merge` of a corrupted copy of two shards: refused, or the same runs.csv as the intact
    /// merge; nothing is written or removed outside `--out` and the shards.
    #[test]
    fn merge_of_corrupted_shards_is_refused_or_correct(
        shard in 0usize..2,
        file in 0usize..4,
        cs in prop::collection::vec(corruption(), 1..3),
    ) {
        let f = folders();
        let dir = scratch("merge");
        let shards = [dir.join("shard0"), dir.join("shard1")];
        for (s, d) in f.shards.iter().zip(&shards) {
            copy_dir(s, d);
        }
        let run = if shard == 0 { "k_m=0.013" } else { "k_m=0.02" };
        let target = match file {
            0 => shards[shard].join("grid.json"),
            1 => shards[shard].join("runs.csv"),
            2 => shards[shard].join(run).join("state/run.json"),
            _ => shards[shard].join(run).join("series.json"),
        };
        for c in &cs {
            corrupt(&target, c);
        }
        let before_root = files(&f.root);
        let out = dir.join("out");
        let r = timed("merge", || program(&[
            "merge", "--out", out.to_str().unwrap(),
            shards[0].to_str().unwrap(), shards[1].to_str().unwrap(),
        ]));
        prop_assert_eq!(files(&f.root), before_root);
        let mut outside: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
        outside.sort();
        prop_assert!(outside.iter().all(|n| n == "shard0" || n == "shard1" || n == "out"), "{:?}", outside);
        if r.is_ok() {
            prop_assert_eq!(std::fs::read_to_string(out.join("runs.csv")).unwrap(), f.merged_runs_csv.clone());
        }
        std::fs::remove_dir_all(&dir).ok();
    }
}

/// Found while writing the harness (reading merge.rs): a grid.json with shard N = 0 divided by
/// zero in merge (a panic);
/// now refused when grid.json is read.
#[test]
fn a_shard_of_zero_parts_is_refused() {
    let f = folders();
    let dir = scratch("shard0");
    let shards = [dir.join("shard0"), dir.join("shard1")];
    for (s, d) in f.shards.iter().zip(&shards) {
        copy_dir(s, d);
    }
    let g = shards[0].join("grid.json");
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&g).unwrap()).unwrap();
    v["shard"] = json!({"index": 0, "count": 0});
    std::fs::write(&g, v.to_string()).unwrap();
    let e = program(&[
        "merge",
        "--out",
        dir.join("out").to_str().unwrap(),
        shards[0].to_str().unwrap(),
        shards[1].to_str().unwrap(),
    ])
    .unwrap_err();
    assert!(
        e.contains("grid.json is corrupt") && e.contains("0/0"),
        "{e}"
    );
}

/// Found by reading merge: run folders named in grid.json were joined to the shard and to
/// `--out` unchecked, and an existing destination was removed (`/`, `..` or `../x` lead
/// outside); now grid.json must name plain, distinct folders.
#[test]
fn run_folders_leading_outside_are_refused() {
    let f = folders();
    for bad in ["..", "/", "../victim", "", "k_m=0.02"] {
        let dir = scratch("outside");
        let victim = dir.join("victim");
        std::fs::create_dir_all(&victim).unwrap();
        std::fs::write(victim.join("keep"), "keep").unwrap();
        let shards = [dir.join("s0"), dir.join("s1")];
        for (s, d) in f.shards.iter().zip(&shards) {
            copy_dir(s, d);
        }
        for d in &shards {
            let g = d.join("grid.json");
            let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&g).unwrap()).unwrap();
            v["folders"][0] = json!(bad);
            std::fs::write(&g, v.to_string()).unwrap();
        }
        let out = dir.join("out");
        let e = program(&[
            "merge",
            "--out",
            out.to_str().unwrap(),
            shards[0].to_str().unwrap(),
            shards[1].to_str().unwrap(),
        ])
        .unwrap_err();
        assert!(
            e.contains("grid.json is corrupt") && e.contains("run folder"),
            "{bad}: {e}"
        );
        assert_eq!(
            std::fs::read_to_string(victim.join("keep")).unwrap(),
            "keep"
        );
        let _ = &f.grid_scene;
    }
}

/// Found by reading resume: run.json's state-file name was joined to `state/` unchecked (any
/// file could be read as the state); now it must be the name this program writes for the last
/// finished step.
#[test]
fn a_state_file_outside_state_is_refused() {
    let f = folders();
    let dir = scratch("statefile");
    let run = dir.join("run");
    copy_dir(&f.run, &run);
    let p = run.join("state/run.json");
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
    v["x"] = json!("../series.csv");
    std::fs::write(&p, v.to_string()).unwrap();
    let e = program(&[
        "run",
        f.scene.to_str().unwrap(),
        "--out",
        run.to_str().unwrap(),
        "--resume",
    ])
    .unwrap_err();
    assert!(e.contains("is corrupt") && e.contains("x_0001.bin"), "{e}");
}

/// Found by the harness: a number where a convention's name is expected
/// (`"bending_reference": -1`) was reported as "not a valid JSON scene: expected value", naming
/// no key (serde_json's enum error is a syntax error); now the key is named.
#[test]
fn a_number_for_a_name_names_the_key() {
    let mut v = seed_scene();
    v["conventions"] = json!({"bending_reference": -1});
    let e = format!("{:#}", grid::parse(&v.to_string()).unwrap_err());
    assert!(
        e.contains("conventions.bending_reference") && e.contains("wrong type"),
        "{e}"
    );
}

/// Found by the harness: a finished run whose `series.csv` had bytes appended was resumed
/// ("nothing left to do") with the junk left in place; now the rows read back are written
/// clean. A byte changed inside a committed row is refused (checksum in `state/run.json`).
#[test]
fn a_damaged_series_csv_is_cleaned_or_refused() {
    let f = folders();
    let dir = scratch("csv");
    let run = dir.join("run");
    copy_dir(&f.run, &run);
    let csv = run.join("series.csv");
    let mut text = std::fs::read_to_string(&csv).unwrap();
    text.push('7');
    std::fs::write(&csv, &text).unwrap();
    let scene = f.scene.to_str().unwrap();
    program(&["run", scene, "--out", run.to_str().unwrap(), "--resume"]).unwrap();
    assert_eq!(series_without_time(&run), series_without_time(&f.run));
    let mut text = std::fs::read_to_string(&csv).unwrap();
    let k = text.rfind("true").unwrap();
    text.replace_range(k..k + 4, "fals");
    std::fs::write(&csv, &text).unwrap();
    let e = program(&["run", scene, "--out", run.to_str().unwrap(), "--resume"]).unwrap_err();
    assert!(e.contains("series.csv is corrupt"), "{e}");
}

/// Left open by an earlier pass, now closed: a changed value inside a committed step of
/// `series.json` was carried over by a resume (only `series.csv` was checksummed). Now the
/// steps are checksummed too (`state/run.json`, `steps_hash`, without the `seconds`): the
/// intact copy resumes, the changed one is refused.
#[test]
fn a_changed_step_in_series_json_is_refused_on_resume() {
    let f = folders();
    let dir = scratch("json-step");
    let run = dir.join("run");
    copy_dir(&f.run, &run);
    let scene = f.scene.to_str().unwrap();
    program(&["run", scene, "--out", run.to_str().unwrap(), "--resume"]).unwrap();
    let json = run.join("series.json");
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    // A timing change alone is not a change of the results.
    v["steps"][0]["seconds"] = serde_json::json!(123.0);
    std::fs::write(&json, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    program(&["run", scene, "--out", run.to_str().unwrap(), "--resume"]).unwrap();
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    v["steps"][0]["energy"] = serde_json::json!(1.5);
    std::fs::write(&json, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    let e = program(&["run", scene, "--out", run.to_str().unwrap(), "--resume"]).unwrap_err();
    assert!(e.contains("series.json is corrupt"), "{e}");
}

/// Found by the harness: merge took a finished run whose `series.json` was empty as a run of
/// no steps (runs.csv: converged false, 0 steps); now refused.
#[test]
fn a_finished_run_without_its_series_is_not_merged() {
    let f = folders();
    let dir = scratch("nojson");
    let shards = [dir.join("shard0"), dir.join("shard1")];
    for (s, d) in f.shards.iter().zip(&shards) {
        copy_dir(s, d);
    }
    std::fs::write(shards[0].join("k_m=0.013/series.json"), "").unwrap();
    let e = program(&[
        "merge",
        "--out",
        dir.join("out").to_str().unwrap(),
        shards[0].to_str().unwrap(),
        shards[1].to_str().unwrap(),
    ])
    .unwrap_err();
    assert!(e.contains("series.json is missing or corrupt"), "{e}");
}

/// Found by the long pass (2000 cases): merge copied parameters from a truncated runs.csv row
/// (a cut number); now a row must be complete and spell its run's folder name.
#[test]
fn a_truncated_runs_csv_is_not_merged() {
    let f = folders();
    let dir = scratch("runscsv");
    let shards = [dir.join("shard0"), dir.join("shard1")];
    for (s, d) in f.shards.iter().zip(&shards) {
        copy_dir(s, d);
    }
    let p = shards[0].join("runs.csv");
    let text = std::fs::read_to_string(&p).unwrap();
    let row = text.lines().nth(1).unwrap();
    let cut = text.find(row).unwrap() + row.find("0.013").unwrap() + 4;
    std::fs::write(&p, &text[..cut]).unwrap();
    let e = program(&[
        "merge",
        "--out",
        dir.join("out").to_str().unwrap(),
        shards[0].to_str().unwrap(),
        shards[1].to_str().unwrap(),
    ])
    .unwrap_err();
    assert!(e.contains("runs.csv has no complete row for run 0"), "{e}");
}

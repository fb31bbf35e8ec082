//! `elastocap measure`: the real binary on a small scene (two 60-vertex balls, a few seconds),
//! its JSON and files read back and checked against closed forms, and bad scenes rejected with
//! exit status 2 and the field named.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

use std::path::{Path, PathBuf};
use std::process::Command;

use elastocap_springs::continuum::{lattice_kappa, paper_gamma, paper_kappa};
use serde_json::Value;

/// Exit status, stdout, stderr of `elastocap args...` run in `cwd`.
fn run_in(cwd: &Path, args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_elastocap"))
        .args(args)
        .current_dir(cwd)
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

/// A unique scratch directory under the system's temp dir, removed on drop.
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Self {
        let dir = std::env::temp_dir().join(format!(
            "elastocap-measure-test-{}-{name}",
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("temp dir");
        Scratch(dir)
    }
    fn write(&self, rel: &str, text: &str) -> PathBuf {
        let p = self.0.join(rel);
        std::fs::write(&p, text).unwrap();
        p
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

const SCENE: &str = r#"{
    "mesh": {"ball": {"radius": 1, "edge": 0.55, "seed": 1}},
    "material": {"k_m": 0.013, "alpha_m": 0.4, "kappa_m": 2.5, "b_m": 5e4},
    "conventions": {"spring_constant": "rest_length_squared"},
    "continuum": {"edge": 0.2},
    "activity": {"lambda_m": {"from": 1, "to": 0.8, "step": 0.1}},
    "measure": {"seeds": [1, 2], "lambda_m": [1.0, 0.45], "radii": [1, 2, 4],
                "axes": 3, "stretches": [0.8, 0.9, 1.1, 1.3]}
}"#;

fn rows_by_symbol(v: &Value) -> std::collections::BTreeMap<String, Vec<Value>> {
    let mut m = std::collections::BTreeMap::<String, Vec<Value>>::new();
    for r in v["rows"].as_array().expect("rows") {
        m.entry(r["symbol"].as_str().expect("symbol").to_string())
            .or_default()
            .push(r.clone());
    }
    m
}

#[test]
fn measure_prints_the_moduli_beside_the_papers_estimates_and_writes_its_files() {
    let s = Scratch::new("quick");
    s.write("scene.json", SCENE);
    let (code, stdout, stderr) = run_in(&s.0, &["--json", "measure", "scene.json", "--out", "o"]);
    assert_eq!(code, 0, "{stderr}");
    let v: Value = serde_json::from_str(&stdout).expect("one JSON object");
    assert_eq!(v["command"], "measure");
    assert_eq!(v["converged"], true);
    assert_eq!(v["seeds"], serde_json::json!([1, 2]));
    let rows = rows_by_symbol(&v);
    for sym in [
        "μ",
        "μ_shear",
        "B",
        "γ",
        "K_s",
        "κ",
        "κ_G",
        "2κ+κ_G",
        "α̃",
        "E_bend(rest)",
    ] {
        assert!(rows.contains_key(sym), "no row {sym}: {:?}", rows.keys());
    }
    // Two seeds: two values and an error bar that is their spread.
    let mu = &rows["μ"][0];
    let vals: Vec<f64> = mu["values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(vals.len(), 2);
    let mean = 0.5 * (vals[0] + vals[1]);
    assert!((mu["value"].as_f64().unwrap() - mean).abs() < 1e-12 * mean);
    let sd = (vals[0] - vals[1]).abs() / 2f64.sqrt();
    assert!((mu["error"].as_f64().unwrap() - sd).abs() < 1e-12 * mean.max(sd));
    assert_eq!(mu["paper"].as_f64().unwrap(), 0.013 / 0.2f64.powi(3));
    // γ: zero for the unstressed network, dilational at λ_m = 0.45; the paper's column is the
    // printed Eq. lambdamtogamma, with its sign.
    let g = &rows["γ"];
    assert!(g[0]["value"].as_f64().unwrap().abs() < 1e-12);
    assert!(g[1]["value"].as_f64().unwrap() < 0.0);
    let printed = paper_gamma(0.013, 0.2, 0.45);
    assert!((g[1]["paper"].as_f64().unwrap() + printed).abs() < 1e-12 * printed);
    // κ: the paper's and the lattice's columns are the closed forms; the disordered caps lie
    // above the lattice value.
    let k = &rows["κ"][0];
    assert_eq!(k["paper"].as_f64().unwrap(), paper_kappa(2.5));
    assert_eq!(k["lattice"].as_f64().unwrap(), lattice_kappa(2.5));
    assert!(k["value"].as_f64().unwrap() > lattice_kappa(2.5));
    assert!(rows["κ_G"][0]["value"].as_f64().unwrap() < 0.0);
    // α̃: the paper's estimate is α_m.
    assert_eq!(rows["α̃"][0]["paper"].as_f64().unwrap(), 0.4);
    // The files: the same JSON, and a CSV with one row per quantity.
    let file: Value =
        serde_json::from_str(&std::fs::read_to_string(s.0.join("o/measure.json")).unwrap())
            .unwrap();
    assert_eq!(file["rows"], v["rows"]);
    let csv = std::fs::read_to_string(s.0.join("o/measure.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("symbol,quantity,value,error,n,paper,lattice,equation")
    );
    assert_eq!(lines.count(), v["rows"].as_array().unwrap().len());
    // Text: a table with the header.
    let (code, text, _) = run_in(&s.0, &["measure", "scene.json"]);
    assert_eq!(code, 0);
    assert!(
        text.contains("measured ± sd") && text.contains("kappamtokappa"),
        "{text}"
    );
}

#[test]
fn bad_measure_scenes_exit_with_status_2_naming_the_field() {
    let s = Scratch::new("bad");
    let cases: [(&str, String, &str); 7] = [
        (
            "unknown key",
            SCENE.replace("\"axes\": 3", "\"axis\": 3"),
            "measure.axis",
        ),
        (
            "strain out of range",
            SCENE.replace("\"seeds\": [1, 2]", "\"strains\": [0.5]"),
            "measure.strains",
        ),
        (
            "one radius",
            SCENE.replace("[1, 2, 4]", "[2, 2]"),
            "measure.radii",
        ),
        (
            "stretch at 1",
            SCENE.replace("[0.8, 0.9, 1.1, 1.3]", "[0.8, 1.0]"),
            "measure.stretches",
        ),
        (
            "seed twice",
            SCENE.replace("[1, 2]", "[1, 1]"),
            "measure.seeds",
        ),
        (
            "list outside measure",
            SCENE.replace("\"seed\": 1", "\"seed\": [1, 2]"),
            "mesh.ball.seed",
        ),
        (
            "bad material",
            SCENE.replace("\"k_m\": 0.013", "\"k_m\": -1"),
            "material.k_m",
        ),
    ];
    for (what, text, field) in cases {
        s.write("bad.json", &text);
        let (code, _, stderr) = run_in(&s.0, &["measure", "bad.json"]);
        assert_eq!(code, 2, "{what}: {stderr}");
        assert!(stderr.contains(field), "{what}: {stderr}");
    }
    let (code, _, stderr) = run_in(&s.0, &["measure", "missing.json"]);
    assert_eq!(code, 2, "{stderr}");
}

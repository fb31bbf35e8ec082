//! Runs the real `elastocap` binary and checks what it prints against the libraries.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

use std::path::PathBuf;
use std::process::Command;

use serde_json::Value;

/// Exit status, stdout, stderr of `elastocap args...`.
fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_elastocap"))
        .args(args)
        .output()
        .expect("the binary runs");
    let code = out.status.code().expect("exited, not killed by a signal");
    let stdout = String::from_utf8(out.stdout).expect("stdout is UTF-8");
    let stderr = String::from_utf8(out.stderr).expect("stderr is UTF-8");
    assert!(
        !stderr.contains("panicked"),
        "elastocap {args:?} panicked: {stderr}"
    );
    (code, stdout, stderr)
}

/// The JSON object printed by `elastocap --json args...` (which must succeed).
fn json(args: &[&str]) -> Value {
    let mut all = vec!["--json"];
    all.extend_from_slice(args);
    let (code, stdout, stderr) = run(&all);
    assert_eq!(code, 0, "elastocap {all:?} failed: {stderr}");
    let v: Value = serde_json::from_str(&stdout).expect("stdout is one JSON object");
    assert!(v.is_object(), "{v}");
    assert!(v["units"].is_object(), "no units in {v}");
    v
}

fn f(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number in {v}"))
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1.0)
}

/// A usage error (status 2) whose one-line message names the flag and the value.
fn rejects(args: &[&str], flag: &str, value: &str) {
    let (code, stdout, stderr) = run(args);
    assert_eq!(
        code, 2,
        "elastocap {args:?}: status {code}, stderr {stderr}"
    );
    assert!(stdout.is_empty(), "{stdout}");
    assert!(stderr.starts_with("error: "), "{stderr}");
    assert_eq!(
        stderr.trim_end().lines().count(),
        1,
        "not one line: {stderr}"
    );
    assert!(
        stderr.contains(&format!("'{flag}'")) && stderr.contains(&format!("'{value}'")),
        "elastocap {args:?} does not name {flag} = {value}: {stderr}"
    );
    assert!(stderr.contains("allowed"), "{stderr}");
}

/// A unique scratch directory under the system's temp dir, removed on drop.
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Self {
        let dir =
            std::env::temp_dir().join(format!("elastocap-cli-test-{}-{name}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        Scratch(dir)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Γ_c(l) = −2(2l²+4l+3)/(l(l+2)(2l+1)), the closed form of the dispersion crate's docs.
fn gamma_c(l: u32) -> f64 {
    let l = f64::from(l);
    -2.0 * (2.0 * l * l + 4.0 * l + 3.0) / (l * (l + 2.0) * (2.0 * l + 1.0))
}

#[test]
fn sphere_threshold_l2() {
    let v = json(&["sphere", "threshold", "--l", "2", "--kappa-r", "0.1"]);
    assert_eq!(v["command"], "sphere threshold");
    assert_eq!(v["l"], 2);
    assert_eq!(f(&v, "kappa_r"), 0.1);
    // Γ_c(2) = −19/20; γ̃_R = Γ_c − κ̃_R l(l+1) = −0.95 − 0.6 = −1.55.
    assert!(close(gamma_c(2), -19.0 / 20.0, 1e-15));
    assert!(close(f(&v, "critical_tension"), gamma_c(2), 1e-14), "{v}");
    assert!(close(f(&v, "gamma_r_threshold"), -1.55, 1e-14), "{v}");
    let lib = elastocap_dispersion::sphere::threshold_gamma(2, 0.1).unwrap();
    assert!(close(f(&v, "gamma_r_threshold"), lib, 1e-15));
    // κ̃_R = 0.1 ≥ b_2 = 3/56: l = 2 goes first.
    assert_eq!(v["first_unstable_l"], 2);

    let (code, text, _) = run(&["sphere", "threshold", "--l", "2", "--kappa-r", "0.1"]);
    assert_eq!(code, 0);
    assert!(text.contains("-1.55 ") && text.contains("-0.95 "), "{text}");
    assert!(text.contains("γ̃_R") && text.contains("κ̃_R"), "{text}");
}

#[test]
fn sphere_threshold_closed_form_other_modes() {
    for (l, kappa) in [(3u32, 0.0), (7, 0.002), (40, 1e-5)] {
        let (ls, ks) = (l.to_string(), kappa.to_string());
        let v = json(&["sphere", "threshold", "--l", &ls, "--kappa-r", &ks]);
        let expect = gamma_c(l) - kappa * f64::from(l * (l + 1));
        assert!(close(f(&v, "critical_tension"), gamma_c(l), 1e-13), "{v}");
        assert!(close(f(&v, "gamma_r_threshold"), expect, 1e-13), "{v}");
    }
    // κ̃_R = 0: no mode goes first.
    let v = json(&["sphere", "threshold", "--l", "3", "--kappa-r", "0"]);
    assert!(v["first_unstable_l"].is_null(), "{v}");
}

#[test]
fn sphere_mode_matches_library() {
    let v = json(&["sphere", "mode", "--kappa-r", "0.01"]);
    let (l, g) = elastocap_dispersion::sphere::first_unstable_mode(0.01).unwrap();
    assert_eq!(v["command"], "sphere mode");
    assert_eq!(v["l"].as_u64(), Some(u64::from(l)));
    assert!(close(f(&v, "gamma_r_threshold"), g, 1e-15), "{v}");
    // and the closed form at that l
    let lf = f64::from(l);
    assert!(close(g, gamma_c(l) - 0.01 * lf * (lf + 1.0), 1e-14));
    let range = v["kappa_r_range"].as_array().unwrap();
    let (lo, hi) = (range[0].as_f64().unwrap(), range[1].as_f64().unwrap());
    assert!(lo <= 0.01 && 0.01 < hi, "{v}");
    // l maximises the threshold among its neighbours
    for other in [l - 1, l + 1] {
        let t = elastocap_dispersion::sphere::threshold_gamma(other, 0.01).unwrap();
        assert!(t < g, "l = {other} beats l = {l}");
    }
    // l = 2 has no upper end: null in JSON
    let v = json(&["sphere", "mode", "--kappa-r", "1"]);
    assert_eq!(v["l"], 2);
    assert!(v["kappa_r_range"][1].is_null(), "{v}");
    assert!(close(f(&v, "gamma_r_threshold"), -0.95 - 6.0, 1e-15));
}

#[test]
fn planar_omega_stable_and_unstable() {
    let v = json(&["planar", "omega", "--q", "1", "--kappa", "0.1"]);
    let w = elastocap_dispersion::planar::omega(1.0, 0.1).unwrap();
    assert_eq!(v["command"], "planar omega");
    assert_eq!(v["tension"], "active");
    assert_eq!(v["stability"], "stable");
    assert_eq!(f(&v, "omega_im"), 0.0);
    assert!(f(&v, "omega_re") > 0.0);
    assert!(close(f(&v, "omega_re"), w.re, 1e-15), "{v} vs {w}");
    assert_eq!(w.im, 0.0);
    assert!(close(f(&v, "omega2"), w.re * w.re, 1e-14));
    // κ̃_γ = 0.1 > 1/27: no unstable band
    assert!(v["unstable_band"].is_null(), "{v}");
    let (code, text, _) = run(&["planar", "omega", "--q", "1", "--kappa", "0.1"]);
    assert_eq!(code, 0);
    assert!(text.contains("stable"), "{text}");

    // q̃ = 3, κ̃ = 0: p = −3 < −2, unstable, ω̃ = iσ.
    let v = json(&["planar", "omega", "--q", "3", "--kappa", "0"]);
    let w = elastocap_dispersion::planar::omega(3.0, 0.0).unwrap();
    assert_eq!(v["stability"], "unstable");
    assert!(w.im > 0.0 && w.re == 0.0);
    assert!(close(f(&v, "growth_rate"), w.im, 1e-15), "{v}");
    assert!(f(&v, "omega2") < 0.0);
    // the band (2, ∞) at κ̃ = 0
    assert!(
        close(v["unstable_band"][0].as_f64().unwrap(), 2.0, 1e-12),
        "{v}"
    );
    assert!(v["unstable_band"][1].is_null());

    // the passive solid at κ̃ = 0 has the cutoff q̃_c = 1: q̃ = 0.5 is a stable wave
    let v = json(&["planar", "omega", "--q", "0.5", "--kappa", "0", "--passive"]);
    assert_eq!(v["tension"], "passive");
    assert_eq!(v["stability"], "stable");
}

#[test]
fn shape_minima_match_library() {
    let v = json(&[
        "shape",
        "minima",
        "--alpha",
        "0.4",
        "--kappa-r",
        "0.3",
        "--gamma-r",
        "-3.2",
    ]);
    let body = elastocap_shape::MooneyRivlinEllipsoid {
        alpha: 0.4,
        kappa_r: 0.3,
        gamma_r: -3.2,
        lambda0: 1.0,
    };
    let lib = body
        .minima(&elastocap_shape::MinimaOptions::default())
        .unwrap();
    assert_eq!(v["command"], "shape minima");
    let minima = v["minima"].as_array().unwrap();
    assert!(!lib.minima.is_empty());
    assert_eq!(minima.len(), lib.minima.len(), "{v}");
    for (m, l) in minima.iter().zip(&lib.minima) {
        assert!(close(f(m, "lambda"), l.lambda, 1e-15), "{m}");
        assert!(close(f(m, "energy"), l.energy, 1e-15), "{m}");
        assert!(f(m, "curvature") > 0.0);
        let shape = match l.shape {
            elastocap_shape::Shape::Pancake => "pancake",
            elastocap_shape::Shape::Sphere => "sphere",
            elastocap_shape::Shape::Worm => "worm",
        };
        assert_eq!(m["shape"], shape);
    }
    assert_eq!(v["global"].as_u64(), lib.global.map(|g| g as u64));
    let g = lib.global.unwrap();
    assert_eq!(minima[g]["global"], true);
    assert_eq!(
        minima.iter().filter(|m| m["global"] == true).count(),
        1,
        "{v}"
    );
    assert_eq!(v["runaway_low"], lib.runaway_low);
    assert_eq!(v["runaway_high"], lib.runaway_high);

    let (code, text, _) = run(&[
        "shape",
        "minima",
        "--alpha",
        "0.4",
        "--kappa-r",
        "0.3",
        "--gamma-r",
        "-3.2",
    ]);
    assert_eq!(code, 0);
    assert_eq!(text.matches("(global)").count(), 1, "{text}");
}

#[test]
fn shape_minima_passive_is_the_sphere() {
    let v = json(&[
        "shape",
        "minima",
        "--alpha",
        "0.3",
        "--kappa-r",
        "0",
        "--gamma-r",
        "0",
    ]);
    let minima = v["minima"].as_array().unwrap();
    assert_eq!(minima.len(), 1, "{v}");
    assert_eq!(minima[0]["shape"], "sphere");
    assert!(close(f(&minima[0], "lambda"), 1.0, 1e-12));
}

#[test]
fn mesh_ball_round_trips() {
    let dir = Scratch::new("ball");
    let path = dir.0.join("ball.vtu");
    let p = path.to_str().unwrap();
    let v = json(&["mesh", "ball", "--edge", "0.4", "--seed", "3", "--out", p]);
    assert_eq!(v["command"], "mesh ball");
    let back = elastocap_mesh::TetMesh::read_vtu(&path).unwrap();
    assert_eq!(v["vertices"].as_u64(), Some(back.vertices.len() as u64));
    assert_eq!(v["tets"].as_u64(), Some(back.tets.len() as u64));
    // the same mesh as the library builds
    let lib = elastocap_mesh::ball(1.0, 0.4, 3).unwrap();
    assert_eq!(back, lib);
    assert!(close(f(&v, "volume"), lib.volume(), 1e-12));
    let q = lib.quality();
    assert!(close(f(&v, "min_dihedral_deg"), q.min_dihedral_deg, 1e-12));
    assert!(close(f(&v, "max_dihedral_deg"), q.max_dihedral_deg, 1e-12));
    let mean = f(&v, "mean_edge");
    assert!((0.35..0.45).contains(&mean), "{v}");
    assert!(f(&v, "volume") < f(&v, "exact_volume"));

    // text: the counts and the path
    let (code, text, _) = run(&["mesh", "ball", "--edge", "0.4", "--seed", "3", "--out", p]);
    assert_eq!(code, 0);
    assert!(
        text.contains(&format!("vertices    {}", lib.vertices.len())),
        "{text}"
    );
    assert!(text.contains(p), "{text}");
}

#[test]
fn mesh_ball_by_vertex_count() {
    let dir = Scratch::new("vertices");
    let path = dir.0.join("ball.vtu");
    let p = path.to_str().unwrap();
    let v = json(&["mesh", "ball", "--vertices", "300", "--out", p]);
    let solid = elastocap_mesh::Solid::Ball { radius: 1.0 };
    let edge = elastocap_mesh::edge_for_vertices(&solid, 300).unwrap();
    assert!(close(f(&v, "edge"), edge, 1e-15), "{v}");
    assert_eq!(v["vertices_requested"], 300);
    let n = v["vertices"].as_u64().unwrap() as f64;
    // within −4 % … +7 % of the request (edge_for_vertices' accuracy), with margin
    assert!((270.0..340.0).contains(&n), "{v}");
    let back = elastocap_mesh::TetMesh::read_vtu(&path).unwrap();
    assert_eq!(back.vertices.len() as f64, n);
}

#[test]
fn bad_values_are_usage_errors_naming_the_flag() {
    rejects(
        &["sphere", "threshold", "--l", "0", "--kappa-r", "0.1"],
        "--l",
        "0",
    );
    rejects(
        &["sphere", "threshold", "--l", "1", "--kappa-r", "0.1"],
        "--l",
        "1",
    );
    rejects(
        &["sphere", "threshold", "--l", "2", "--kappa-r", "-1"],
        "--kappa-r",
        "-1",
    );
    rejects(&["sphere", "mode", "--kappa-r", "0"], "--kappa-r", "0");
    rejects(&["sphere", "mode", "--kappa-r", "nan"], "--kappa-r", "NaN");
    rejects(
        &["planar", "omega", "--q", "nan", "--kappa", "0.1"],
        "--q",
        "NaN",
    );
    rejects(
        &["planar", "omega", "--q", "-1", "--kappa", "0.1"],
        "--q",
        "-1",
    );
    rejects(
        &["planar", "omega", "--q", "1", "--kappa", "-0.5"],
        "--kappa",
        "-0.5",
    );
    rejects(
        &[
            "shape",
            "minima",
            "--alpha",
            "2",
            "--kappa-r",
            "0",
            "--gamma-r",
            "-1",
        ],
        "--alpha",
        "2",
    );
    rejects(
        &[
            "shape",
            "minima",
            "--alpha",
            "0.4",
            "--kappa-r",
            "-0.3",
            "--gamma-r",
            "-1",
        ],
        "--kappa-r",
        "-0.3",
    );
    rejects(
        &[
            "shape",
            "minima",
            "--alpha",
            "0.4",
            "--kappa-r",
            "0.3",
            "--gamma-r",
            "inf",
        ],
        "--gamma-r",
        "inf",
    );
    let dir = Scratch::new("bad");
    let p = dir.0.join("never.vtu");
    let p = p.to_str().unwrap();
    rejects(&["mesh", "ball", "--edge", "0", "--out", p], "--edge", "0");
    rejects(
        &["mesh", "ball", "--edge", "1.5", "--out", p],
        "--edge",
        "1.5",
    );
    rejects(
        &[
            "mesh", "ball", "--edge", "0.2", "--radius", "-1", "--out", p,
        ],
        "--radius",
        "-1",
    );
    rejects(
        &["mesh", "ball", "--vertices", "3", "--out", p],
        "--vertices",
        "3",
    );
    rejects(
        &["mesh", "ball", "--vertices", "100000000", "--out", p],
        "--vertices",
        "100000000",
    );
    assert!(!std::path::Path::new(p).exists());
}

#[test]
fn clap_usage_errors_have_status_2() {
    for args in [
        &["frobnicate"][..],
        &["sphere"],
        &["sphere", "threshold", "--kappa-r", "0.1"],
        &["sphere", "threshold", "--l", "two", "--kappa-r", "0.1"],
        &["sphere", "threshold", "--l", "-2", "--kappa-r", "0.1"],
        &["mesh", "ball", "--out", "x.vtu"],
        &[
            "mesh",
            "ball",
            "--edge",
            "0.2",
            "--vertices",
            "100",
            "--out",
            "x.vtu",
        ],
        &["planar", "omega", "--q", "1"],
        &[],
    ] {
        let (code, stdout, stderr) = run(args);
        assert_eq!(code, 2, "elastocap {args:?}: {stdout} {stderr}");
        assert!(
            stderr.contains("error") || stderr.contains("Usage"),
            "{stderr}"
        );
    }
    let (_, _, stderr) = run(&["frobnicate"]);
    assert!(stderr.contains("frobnicate"), "{stderr}");
    let (_, _, stderr) = run(&["sphere", "threshold", "--l", "two", "--kappa-r", "0.1"]);
    assert!(stderr.contains("--l"), "{stderr}");
}

#[test]
fn runtime_errors_have_status_1() {
    // beyond the leaky cutoff: no decaying root (active, κ̃ = 1: q̃_c = 1.3247...)
    let (code, stdout, stderr) = run(&["planar", "omega", "--q", "5", "--kappa", "1"]);
    assert_eq!(code, 1, "{stderr}");
    assert!(stdout.is_empty());
    assert!(
        stderr.starts_with("error: ") && stderr.contains("cutoff"),
        "{stderr}"
    );
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    // a directory that does not exist
    let dir = Scratch::new("missing");
    let p = dir.0.join("no/such/dir/ball.vtu");
    let (code, _, stderr) = run(&[
        "mesh",
        "ball",
        "--edge",
        "0.5",
        "--out",
        p.to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{stderr}");
    assert!(stderr.starts_with("error: writing the mesh to"), "{stderr}");
}

#[test]
fn help_and_version() {
    let (code, help, _) = run(&["--help"]);
    assert_eq!(code, 0);
    for sub in ["sphere", "planar", "shape", "mesh"] {
        assert!(
            help.lines().any(|l| l.trim_start().starts_with(sub)),
            "{sub} missing from {help}"
        );
    }
    assert!(help.contains("--json"), "{help}");
    let (code, help, _) = run(&["sphere", "--help"]);
    assert_eq!(code, 0);
    assert!(
        help.contains("threshold") && help.contains("mode"),
        "{help}"
    );
    let (code, version, _) = run(&["--version"]);
    assert_eq!(code, 0);
    assert_eq!(
        version.trim(),
        format!("elastocap {}", env!("CARGO_PKG_VERSION"))
    );
}

#[test]
fn json_flag_anywhere() {
    let a = json(&["sphere", "mode", "--kappa-r", "0.01"]);
    let (code, stdout, _) = run(&["sphere", "mode", "--kappa-r", "0.01", "--json"]);
    assert_eq!(code, 0);
    let b: Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(a, b);
}

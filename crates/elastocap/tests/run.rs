//! `elastocap run`: the real binary on small scenes (ball edge 0.5–0.6, 2–3 λ_m steps, well
//! under a second each), its outputs read back, and bad scenes rejected with the field named.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

use std::path::{Path, PathBuf};
use std::process::Command;

use elastocap_mesh::TetMesh;
use elastocap_springs::continuum::paper_gamma;
use serde_json::Value;

/// The columns every `series.csv` starts with, in this order: the fixed columns downstream scripts
/// read (typed out here, not taken from the crate, so that changing it fails this test).
const CONTRACT: [&str; 26] = [
    "lambda_m",
    "converged",
    "gradient_inf",
    "iterations",
    "seconds",
    "axis_1",
    "axis_2",
    "axis_3",
    "shape",
    "gamma_r_paper",
    "gamma_r_stress",
    "energy",
    "volume_change",
    "branch",
    "substeps",
    "stop",
    "lowest_eigenvalue",
    "inverted_cells",
    "lambda",
    "snap_through",
    "e_bulk_springs",
    "e_surface_springs",
    "e_area_tension",
    "e_bending",
    "e_volume",
    "fit_rms",
];

const SHAPES: [&str; 5] = ["sphere", "prolate", "oblate", "triaxial", "fit_failed"];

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
        let dir =
            std::env::temp_dir().join(format!("elastocap-run-test-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("temp dir");
        Scratch(dir)
    }
    fn path(&self, rel: &str) -> PathBuf {
        self.0.join(rel)
    }
    fn write(&self, rel: &str, text: &str) -> PathBuf {
        let p = self.path(rel);
        if let Some(d) = p.parent() {
            std::fs::create_dir_all(d).unwrap();
        }
        std::fs::write(&p, text).unwrap();
        p
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn repo_file(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
}

/// A small scene: ball of edge `edge`, λ_m from 1 to `to` in steps of 0.1, `extra` spliced in
/// as more top-level keys.
fn small_scene(edge: f64, to: f64, extra: &str) -> String {
    format!(
        r#"{{
  "mesh": {{"ball": {{"radius": 1, "edge": {edge}, "seed": 2}}}},
  "material": {{"k_m": 0.013, "alpha_m": 0.3, "kappa_m": 2.5, "b_m": 5e4}},
  "activity": {{"lambda_m": {{"from": 1, "to": {to}, "step": 0.1}}}}{extra}
}}"#
    )
}

/// `series.csv` as a header and rows of cells.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.ends_with('\n'), "last row not finished");
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (header, rows)
}

fn col(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

fn num(cell: &str) -> f64 {
    cell.parse()
        .unwrap_or_else(|_| panic!("'{cell}' is not a number"))
}

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn quick_scene_writes_every_output() {
    let s = Scratch::new("quick");
    let scene = repo_file("scenes/quick.json");
    let out = s.path("out");
    let (code, stdout, stderr) = run_in(
        &s.0,
        &[
            "--json",
            "run",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--no-progress",
        ],
    );
    assert_eq!(code, 0, "{stderr}");
    // stderr: one summary line, no progress bar (not a terminal).
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    let summary: Value = serde_json::from_str(&stdout).expect("one JSON object");
    assert_eq!(summary["command"], "run");
    assert_eq!(summary["steps"], 3);
    assert_eq!(summary["converged"], 3);

    // The shipped quick scene: ball R = 1, edge 0.5, seed 1; λ_m 1, 0.9, 0.8; default μ = 4.
    let rest = elastocap_mesh::ball(1.0, 0.5, 1).unwrap();
    let (header, rows) = read_csv(&out.join("series.csv"));
    assert!(header.len() >= CONTRACT.len());
    assert_eq!(&header[..CONTRACT.len()], CONTRACT, "columns out of order");
    assert_eq!(rows.len(), 3, "one row per grid point");
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), header.len(), "row {k}: {row:?}");
        let lambda_m = num(&row[0]);
        assert!(
            (lambda_m - (1.0 - 0.1 * k as f64)).abs() < 1e-12,
            "{lambda_m}"
        );
        assert_eq!(row[col(&header, "converged")], "true");
        assert!(num(&row[col(&header, "gradient_inf")]) <= 1e-8);
        assert!(row[col(&header, "iterations")].parse::<usize>().is_ok());
        let axes: Vec<f64> = (1..=3)
            .map(|i| num(&row[col(&header, &format!("axis_{i}"))]))
            .collect();
        assert!(axes[0] <= axes[1] && axes[1] <= axes[2], "{axes:?}");
        // A coarse ball stays near the unit sphere at this weak activity.
        assert!(axes.iter().all(|a| (a - 1.0).abs() < 0.1), "{axes:?}");
        let shape = row[col(&header, "shape")].as_str();
        assert!(SHAPES.contains(&shape), "{shape}");
        let expect = -paper_gamma(0.013, 0.5, lambda_m) / (4.0 * 1.0);
        let got = num(&row[col(&header, "gamma_r_paper")]);
        assert!(
            (got - expect).abs() <= 1e-14 * expect.abs(),
            "{got} vs {expect}"
        );
        for name in [
            "energy",
            "volume_change",
            "seconds",
            "gamma_r_stress",
            "fit_rms",
        ] {
            assert!(num(&row[col(&header, name)]).is_finite(), "{name}");
        }
        // No area-tension term under the default (pre-stressed) surface model: an empty cell.
        assert_eq!(row[col(&header, "e_area_tension")], "");
        assert_eq!(row[col(&header, "branch")], "forward");
        assert_eq!(row[col(&header, "stop")], "gradient_tol");

        // The snapshot: same mesh, deformed.
        let vtu = out.join(format!("step_{k:04}.vtu"));
        let m = TetMesh::read_vtu(&vtu).unwrap();
        assert_eq!(m.vertices.len(), rest.vertices.len());
        assert_eq!(m.tets, rest.tets);
        let moved = m
            .vertices
            .iter()
            .zip(&rest.vertices)
            .flat_map(|(p, q)| (0..3).map(move |i| (p[i] - q[i]).abs()))
            .fold(0.0, f64::max);
        assert!(moved > 1e-6, "step {k} is the undeformed mesh");
        let text = std::fs::read_to_string(&vtu).unwrap();
        for name in ["energy", "volume_ratio", "boundary", "displacement"] {
            assert!(text.contains(&format!("Name=\"{name}\"")), "{name} missing");
        }
    }
    assert!(!out.join("step_0003.vtu").exists());

    let json = read_json(&out.join("series.json"));
    assert_eq!(json["finished"], true);
    assert_eq!(json["all_converged"], true);
    assert_eq!(json["mesh"]["vertices"], rest.vertices.len());
    assert_eq!(json["mesh"]["tets"], rest.tets.len());
    assert!(json["mesh"]["boundary_vertices"].as_u64().unwrap() > 0);
    assert!(json["mesh"]["edge_mean"].as_f64().unwrap() > 0.0);
    assert_eq!(json["scene"]["material"]["k_m"], 0.013);
    let terms = json["terms"].as_array().unwrap();
    assert!(terms.contains(&Value::from("bending")) && terms.contains(&Value::from("volume")));
    let steps = json["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 3);
    for (step, row) in steps.iter().zip(&rows) {
        assert_eq!(step["lambda_m"].as_f64().unwrap(), num(&row[0]));
        assert_eq!(step["shape"].as_str().unwrap(), row[col(&header, "shape")]);
        assert!(step["e_area_tension"].is_null());
    }
    assert_eq!(steps[1]["vtu"], "step_0001.vtu");

    let png = std::fs::read(out.join("series.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let svg = std::fs::read_to_string(out.join("series.svg")).unwrap();
    assert!(
        svg.contains("lambdamtogamma"),
        "axis label missing from the SVG"
    );
}

#[test]
fn default_out_dir_switches_and_stale_files() {
    let s = Scratch::new("switches");
    s.write(
        "scenes/small.json",
        &small_scene(0.6, 0.9, r#", "outputs": {"vtu": false, "png": false}"#),
    );
    // Left over from an earlier, longer run: replaced.
    s.write("out/small/step_0007.vtu", "stale");
    s.write("out/small/series.png", "stale");
    s.write("out/small/notes.txt", "mine");
    let (code, stdout, stderr) = run_in(&s.0, &["run", "scenes/small.json"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        stdout.contains("steps") && stdout.contains("2 converged"),
        "{stdout}"
    );
    let out = s.path("out/small");
    let (_, rows) = read_csv(&out.join("series.csv"));
    assert_eq!(rows.len(), 2);
    assert!(out.join("series.json").exists());
    for gone in ["step_0007.vtu", "step_0000.vtu", "series.png", "series.svg"] {
        assert!(!out.join(gone).exists(), "{gone}");
    }
    assert!(
        out.join("notes.txt").exists(),
        "a file that is not ours was removed"
    );
}

#[test]
fn mesh_file_relative_to_the_scene() {
    let s = Scratch::new("file");
    let mesh = elastocap_mesh::ball(1.0, 0.6, 3).unwrap();
    std::fs::create_dir_all(s.path("scenes/meshes")).unwrap();
    mesh.write_vtu(s.path("scenes/meshes/ball.vtu")).unwrap();
    let scene = small_scene(0.6, 0.9, "").replace(
        r#""ball": {"radius": 1, "edge": 0.6, "seed": 2}"#,
        r#""file": "meshes/ball.vtu""#,
    );
    s.write("scenes/file.json", &scene);
    let (code, _, stderr) = run_in(&s.0, &["run", "scenes/file.json", "--out", "o"]);
    assert_eq!(code, 0, "{stderr}");
    let json = read_json(&s.path("o/series.json"));
    assert_eq!(json["mesh"]["vertices"], mesh.vertices.len());
    // a defaults to the mesh's mean edge; R to the boundary's mean distance from its centroid
    // (the boundary vertices lie on the unit sphere, their centroid near the origin).
    let a = json["resolved"]["edge_nominal"].as_f64().unwrap();
    assert_eq!(a, json["mesh"]["edge_mean"].as_f64().unwrap());
    let r = json["resolved"]["radius"].as_f64().unwrap();
    assert!((r - 1.0).abs() < 1e-2, "{r}");
    let (header, rows) = read_csv(&s.path("o/series.csv"));
    for row in &rows {
        let lm = num(&row[0]);
        let expect = -paper_gamma(0.013, a, lm) / (4.0 * r);
        let got = num(&row[col(&header, "gamma_r_paper")]);
        assert!(
            (got - expect).abs() <= 1e-14 * expect.abs(),
            "{got} vs {expect}"
        );
    }
}

/// A bad scene: status 2, one line on stderr naming each of `needles`, nothing written.
fn rejects(name: &str, scene: &str, needles: &[&str]) {
    rejects_after(name, scene, needles, false);
}

/// [`rejects`]; `checked_by_mesher`: the value is one only the mesher checks, after the output
/// directory was set up (so that directory may exist).
fn rejects_after(name: &str, scene: &str, needles: &[&str], checked_by_mesher: bool) {
    let s = Scratch::new(name);
    s.write("bad.json", scene);
    let (code, stdout, stderr) = run_in(&s.0, &["run", "bad.json", "--out", "o"]);
    assert_eq!(code, 2, "{name}: status {code}, {stderr}");
    assert!(stdout.is_empty(), "{stdout}");
    assert!(stderr.starts_with("error: "), "{stderr}");
    assert_eq!(
        stderr.trim_end().lines().count(),
        1,
        "not one line: {stderr}"
    );
    for n in needles {
        assert!(stderr.contains(n), "{name}: '{n}' not in: {stderr}");
    }
    if !checked_by_mesher {
        assert!(
            !s.path("o").exists(),
            "{name}: outputs started for a bad scene"
        );
    }
}

#[test]
fn bad_scenes_name_the_field() {
    let good = small_scene(0.6, 0.9, "");
    rejects(
        "unknown-field",
        &good.replace("\"k_m\"", "\"k_mm\""),
        &["material.k_mm", "unknown field", "line 3 column"],
    );
    rejects(
        "negative-k",
        &good.replace("\"k_m\": 0.013", "\"k_m\": -1"),
        &["'material.k_m'", "'-1'", "allowed"],
    );
    rejects(
        "zero-step",
        &good.replace("\"step\": 0.1", "\"step\": 0"),
        &["'activity.lambda_m.step'", "'0'", "allowed"],
    );
    rejects(
        "missing-mesh",
        &good.replace(
            r#""ball": {"radius": 1, "edge": 0.6, "seed": 2}"#,
            r#""file": "meshes/no-such-mesh.msh""#,
        ),
        &["mesh.file", "meshes/no-such-mesh.msh"],
    );
    rejects(
        "malformed",
        &good.replace("\"alpha_m\": 0.3,", "\"alpha_m\": 0.3"),
        &["line 3 column", "JSON", "expected `,` or `}`"],
    );
    rejects(
        "edge-and-vertices",
        &good.replace("\"edge\": 0.6", "\"edge\": 0.6, \"vertices\": 200"),
        &["mesh.ball", "exactly one of"],
    );
    rejects(
        "bad-convention",
        &good.replace(
            "\"material\"",
            r#""conventions": {"spring_constant": "linear"}, "material""#,
        ),
        &[
            "conventions.spring_constant",
            "linear",
            "rest_length_squared",
        ],
    );
    rejects_after(
        "edge-too-large",
        &good.replace("\"edge\": 0.6", "\"edge\": 2"),
        &["'mesh.ball.edge'", "'2'"],
        true,
    );
    rejects(
        "wrong-type",
        &good.replace("\"seed\": 2", "\"seed\": \"two\""),
        &["mesh.ball.seed", "line 2 column"],
    );
    rejects(
        "missing-material",
        &good.replace(
            r#""material": {"k_m": 0.013, "alpha_m": 0.3, "kappa_m": 2.5, "b_m": 5e4},"#,
            "",
        ),
        &["missing field `material`"],
    );
    rejects("not-a-scene", "[1, 2]", &["JSON"]);
}

#[test]
fn missing_scene_and_unwritable_out_dir() {
    let s = Scratch::new("io");
    let (code, _, stderr) = run_in(&s.0, &["run", "nowhere.json"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("nowhere.json"), "{stderr}");

    // The output directory would sit under a regular file: an I/O error before any work.
    s.write("scene.json", &small_scene(0.6, 0.9, ""));
    s.write("file", "");
    let (code, stdout, stderr) = run_in(&s.0, &["run", "scene.json", "--out", "file/out"]);
    assert_eq!(code, 1, "{stderr}");
    assert!(stdout.is_empty());
    assert!(
        stderr.starts_with("error: output directory file/out"),
        "{stderr}"
    );
}

/// The JSON a Python `script` prints about the file `path` (its `sys.argv[1]`); a failed
/// script fails the test with its stderr.
fn python_json(script: &str, path: &Path) -> Value {
    let out = Command::new("python3")
        .args(["-c", script, path.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "python3 failed on {}: {}",
        path.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// meshio (the reader ParaView users and the paper's SciPy pipeline share) reads a step VTU:
/// same point and cell counts, and its `energy` cell array sums to the step's total energy
/// (the per-cell shares add up to F).
#[test]
fn meshio_reads_the_step_vtu() {
    let have = Command::new("python3")
        .args(["-c", "import meshio"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    assert!(
        have,
        "python3 with meshio is needed for this test: pip install meshio"
    );
    let s = Scratch::new("meshio");
    s.write("scene.json", &small_scene(0.6, 0.9, ""));
    let (code, _, stderr) = run_in(&s.0, &["run", "scene.json", "--out", "o"]);
    assert_eq!(code, 0, "{stderr}");
    let vtu = s.path("o/step_0001.vtu");
    let script = "import json, sys, meshio\n\
                  m = meshio.read(sys.argv[1])\n\
                  e = m.cell_data['energy'][0]\n\
                  print(json.dumps({'points': len(m.points), 'cells': len(m.cells[0].data),\n\
                  'type': m.cells[0].type, 'energy': [float(v) for v in e]}))\n";
    let got = python_json(script, &vtu);
    let ours = TetMesh::read_vtu(&vtu).unwrap();
    assert_eq!(got["points"], ours.vertices.len());
    assert_eq!(got["cells"], ours.tets.len());
    assert_eq!(got["type"], "tetra");
    let energy: Vec<f64> = got["energy"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(energy.len(), ours.tets.len());
    let (header, rows) = read_csv(&s.path("o/series.csv"));
    let total = num(&rows[1][col(&header, "energy")]);
    let sum: f64 = energy.iter().sum();
    // Round-trip text, summed in another order: a few ε per cell.
    assert!(
        (sum - total).abs() <= 1e-12 * total.abs(),
        "{sum} vs {total}"
    );
}

/// A step whose relaxed state has inverted cells still gets its VTU (written on the rest
/// mesh's topology): meshio reads it, and the cells whose `volume_ratio` is ≤ 0 are exactly as
/// many as the step's `inverted_cells` in series.csv. Without a volume penalty (b_m = 0) the
/// 53-vertex ball inverts cells from λ_m = 0.7 on.
#[test]
fn steps_with_inverted_cells_get_their_vtu() {
    let s = Scratch::new("inverted-vtu");
    s.write(
        "scene.json",
        r#"{
  "mesh": {"ball": {"radius": 1, "edge": 0.6, "seed": 2}},
  "material": {"k_m": 0.013, "alpha_m": 0.0, "kappa_m": 0, "b_m": 0},
  "activity": {"lambda_m": {"from": 1, "to": 0.5, "step": 0.1}}
}"#,
    );
    let (code, _, stderr) = run_in(&s.0, &["run", "scene.json", "--out", "o"]);
    assert_eq!(code, 0, "{stderr}");
    let (header, rows) = read_csv(&s.path("o/series.csv"));
    let inv = col(&header, "inverted_cells");
    let with_inverted: Vec<usize> = (0..rows.len())
        .filter(|&i| num(&rows[i][inv]) > 0.0)
        .collect();
    assert!(!with_inverted.is_empty(), "the scene must invert cells");
    let script = "import json, sys, meshio\n\
                  m = meshio.read(sys.argv[1])\n\
                  v = m.cell_data['volume_ratio'][0]\n\
                  print(json.dumps({'cells': len(m.cells[0].data), 'nonpositive': int((v <= 0).sum())}))\n";
    for (i, row) in rows.iter().enumerate() {
        let vtu = s.path(&format!("o/step_{i:04}.vtu"));
        assert!(vtu.exists(), "step {i} has no VTU");
        let got = python_json(script, &vtu);
        assert_eq!(got["cells"], 159);
        assert_eq!(
            got["nonpositive"].as_f64().unwrap(),
            num(&row[inv]),
            "step {i}"
        );
    }
}

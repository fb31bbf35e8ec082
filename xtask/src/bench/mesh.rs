//! Error-vs-runtime benchmarks of the mesh area: the ball mesher at edge a = 0.3, 0.2, 0.1, 0.05
//! (the accuracy knob is the mesh spacing a; the error is the relative volume deficit against
//! 4πR³/3, which scales as 3a²/(8R²)), with quality figures in the note; the Delaunay
//! tetrahedralisation alone on the same points; the frustum of Fig. 1f at a = 0.2, 0.1; and
//! with `--python` gmsh (scripts/bench/gmsh_ball.py) on the same ball and sizes, its meshes read
//! back with `TetMesh::read_msh` so both get identical quality measures. gmsh's size and our a are not the
//! same length (at 0.2 gmsh's mean edge is 1.24 × its size, ours 1.02 a, so gmsh has 35 % fewer
//! vertices); for a fair comparison gmsh also runs at the size matched to our vertex count at
//! a = 0.2 and 0.1, s = a·(N_gmsh(a)/N_ours(a))^{1/3} (one rescaling; the note gives both counts).

use super::{BenchOpts, Row, time_per_call};
use elastocap_mesh::{MeshOptions, Solid, TetMesh, delaunay, mesh_solid_with};
use std::time::Instant;

fn row(method: &str, a: f64, error: f64, kind: &str, s: f64, note: String) -> Row {
    Row::new("mesh", method, "edge a", a, error, kind, s, note)
}

const VOLUME_ERROR: &str = "1 − V_mesh/(4π/3), unit ball";

/// Quality figures of a mesh, the same for ours and gmsh's.
fn describe(m: &TetMesh, a: f64) -> anyhow::Result<String> {
    let topo = m.topology()?;
    let q = m.quality();
    let e = m.edge_stats(&topo.edges);
    let h = &q.radius_ratio_histogram;
    let below_half: usize = h[..5].iter().sum();
    Ok(format!(
        "V={} T={} χ={}; edge/a {:.3}±{:.3}; dihedral min {:.1}° max {:.1}°; radius ratio min {:.3} mean {:.3}, <0.5: {:.2} %; slivers (<10°) {}; anisotropy {:.4}",
        m.vertices.len(),
        m.tets.len(),
        topo.surface_euler_characteristic(),
        e.mean / a,
        e.std / a,
        q.min_dihedral_deg,
        q.max_dihedral_deg,
        q.min_radius_ratio,
        q.mean_radius_ratio,
        100.0 * below_half as f64 / m.tets.len() as f64,
        q.slivers,
        e.anisotropy(),
    ))
}

pub(super) fn run(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let sizes: &[f64] = if opts.quick {
        &[0.3, 0.2]
    } else {
        &[0.3, 0.2, 0.1, 0.05]
    };
    let exact = 4.0 / 3.0 * std::f64::consts::PI;
    let ball = Solid::Ball { radius: 1.0 };
    let mut rows = Vec::new();
    let mut counts = Vec::new();
    for &a in sizes {
        // Large meshes take seconds: time one run; small ones by time_per_call.
        let t0 = Instant::now();
        let (m, rep) = mesh_solid_with(&ball, a, 1, &MeshOptions::default())?;
        let once = t0.elapsed().as_secs_f64();
        let seconds = if once < 0.5 {
            time_per_call(if opts.quick { 0.5 } else { 2.0 }, || {
                mesh_solid_with(&ball, a, 1, &MeshOptions::default())
            })
        } else {
            once
        };
        counts.push((a, m.vertices.len()));
        let err = 1.0 - m.volume() / exact;
        let note = format!(
            "{}; slivers before removal {} ({} rounds); estimate 3a²/8 = {:.2e}",
            describe(&m, a)?,
            rep.slivers_before,
            rep.sliver_rounds,
            3.0 * a * a / 8.0
        );
        rows.push(row(
            "elastocap ball mesher (Poisson disk + ODT + sliver perturbation)",
            a,
            err,
            VOLUME_ERROR,
            seconds,
            note,
        ));
        let pts = m.vertices.clone();
        let td = if once < 0.5 {
            time_per_call(if opts.quick { 0.3 } else { 1.0 }, || delaunay(&pts))
        } else {
            let t = Instant::now();
            let _ = delaunay(&pts)?;
            t.elapsed().as_secs_f64()
        };
        rows.push(row(
            "elastocap Delaunay (Bowyer–Watson, exact predicates) on the final points",
            a,
            err,
            VOLUME_ERROR,
            td,
            format!(
                "{} points, {:.2} µs per point",
                pts.len(),
                1e6 * td / pts.len() as f64
            ),
        ));
    }
    // The feature-sharpening body of Fig. 1f: a frustum, whose rims and disks were where
    // slivers survived; the error is its volume deficit (polygonal rims, faceted sides).
    let frustum = Solid::TruncatedCone {
        half_height: 1.0,
        bottom_radius: 0.8,
        top_radius: 0.3,
    };
    let frustum_sizes: &[f64] = if opts.quick { &[0.2] } else { &[0.2, 0.1] };
    for &a in frustum_sizes {
        let (m, rep) = mesh_solid_with(&frustum, a, 1, &MeshOptions::default())?;
        let seconds = time_per_call(if opts.quick { 0.5 } else { 1.0 }, || {
            mesh_solid_with(&frustum, a, 1, &MeshOptions::default())
        });
        rows.push(row(
            "elastocap frustum mesher (h = 1, radii 0.8 and 0.3; Fig. 1f body)",
            a,
            1.0 - m.volume() / frustum.volume(),
            "1 − V_mesh/V_frustum",
            seconds,
            format!(
                "{}; slivers before removal {}, polish moves {}",
                describe(&m, a)?,
                rep.slivers_before,
                rep.polish_moves
            ),
        ));
    }
    if opts.python {
        match gmsh(sizes, &counts, &ball) {
            Ok(mut r) => rows.append(&mut r),
            Err(e) => rows.push(row(
                "gmsh 3-D Delaunay (Python gmsh)",
                f64::NAN,
                f64::NAN,
                "not run",
                f64::NAN,
                format!("gmsh comparison failed: {e}"),
            )),
        }
    }
    Ok(rows)
}

/// Our edges at which gmsh also runs at the size matched to our vertex count.
const MATCHED: [f64; 2] = [0.2, 0.1];

/// Runs scripts/bench/gmsh_ball.py in target/bench-venv (created on demand, `pip install gmsh
/// meshio`) at the sizes a, then at the sizes matched to our vertex counts `counts` (a, N) at
/// [`MATCHED`]; it also reads one of our VTU files with meshio.
fn gmsh(sizes: &[f64], counts: &[(f64, usize)], ball: &Solid) -> anyhow::Result<Vec<Row>> {
    let out_dir = super::python::root().join("target/bench-gmsh");
    std::fs::create_dir_all(&out_dir)?;
    let ours = mesh_solid_with(ball, 0.2, 1, &MeshOptions::default())?.0;
    let vtu = out_dir.join("elastocap_ball_a0.2.vtu");
    ours.write_vtu(&vtu)?;
    let mut args = vec![out_dir.display().to_string()];
    args.extend(sizes.iter().map(|a| a.to_string()));
    args.extend(["--meshio-check".to_string(), vtu.display().to_string()]);
    let t = Instant::now();
    let v = super::python::run_json(
        &[("gmsh", "gmsh"), ("meshio", "meshio")],
        "scripts/bench/gmsh_ball.py",
        &args,
    )?;
    let wall = t.elapsed().as_secs_f64();
    let exact = 4.0 / 3.0 * std::f64::consts::PI;
    let mut rows = Vec::new();
    let mi = &v["meshio"];
    let np = mi["points"].as_u64().unwrap_or(0) as f64;
    let nt = mi["tetra"].as_u64().unwrap_or(0) as f64;
    let mismatch = (np - ours.vertices.len() as f64).abs() + (nt - ours.tets.len() as f64).abs();
    rows.push(row(
        "meshio reads our VTU (write_vtu)",
        0.2,
        mismatch,
        "Δ points + Δ tetra (absolute) vs the mesh written",
        wall,
        format!(
            "meshio found {np} points, {nt} tetra, cell data {}, point data {}; seconds = whole Python run",
            mi["cell_data"], mi["point_data"]
        ),
    ));
    let runs = v["gmsh"].as_array().cloned().unwrap_or_default();
    // Matched sizes from the first run's counts: N ∝ s⁻³ in the bulk.
    let mut matched = Vec::new();
    for &(a, n_ours) in counts.iter().filter(|(a, _)| MATCHED.contains(a)) {
        let n_gmsh = runs
            .iter()
            .find(|r| r["a"].as_f64() == Some(a))
            .and_then(|r| r["nodes"].as_f64())
            .ok_or_else(|| anyhow::anyhow!("gmsh gave no mesh at size {a}"))?;
        matched.push((a, n_ours, a * (n_gmsh / n_ours as f64).cbrt()));
    }
    for r in &runs {
        let a = r["a"].as_f64().unwrap_or(f64::NAN);
        let seconds = r["seconds"].as_f64().unwrap_or(f64::NAN);
        let path = r["path"].as_str().unwrap_or_default().to_string();
        let m = TetMesh::read_msh(&path)?;
        rows.push(row(
            "gmsh 3-D Delaunay + optimisation (Python gmsh, OCC sphere, size a)",
            a,
            1.0 - m.volume() / exact,
            VOLUME_ERROR,
            seconds,
            format!("{}; read back with TetMesh::read_msh", describe(&m, a)?),
        ));
    }
    if matched.is_empty() {
        return Ok(rows);
    }
    let args: Vec<String> = std::iter::once(out_dir.display().to_string())
        .chain(matched.iter().map(|m| format!("{:.6}", m.2)))
        .collect();
    let v = super::python::run_json(
        &[("gmsh", "gmsh"), ("meshio", "meshio")],
        "scripts/bench/gmsh_ball.py",
        &args,
    )?;
    let runs = v.as_array().cloned().unwrap_or_default();
    for (&(a, n_ours, size), r) in matched.iter().zip(&runs) {
        let seconds = r["seconds"].as_f64().unwrap_or(f64::NAN);
        let path = r["path"].as_str().unwrap_or_default().to_string();
        let m = TetMesh::read_msh(&path)?;
        // Edge statistics in units of our a, so the edge columns compare at equal density.
        rows.push(row(
            "gmsh, size matched to our vertex count at edge a (Python gmsh, OCC sphere)",
            a,
            1.0 - m.volume() / exact,
            VOLUME_ERROR,
            seconds,
            format!(
                "gmsh size {size:.4} = a·(N_gmsh(a)/N_ours)^(1/3), N_ours = {n_ours}; {}",
                describe(&m, a)?
            ),
        ));
    }
    Ok(rows)
}

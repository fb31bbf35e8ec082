//! Scenes of the mesh area: the cut-through of the meshed ball of Fig. MicroscopicModel b
//! (surface springs blue, bulk springs orange), with the distributions of dihedral angles and
//! edge lengths of the same mesh.

use super::Scene;
use crate::ctx::Ctx;
use crate::plot::{self, Axis, Chart, Draw, FAMILY, Legend, Series, color, pe};
use elastocap_mesh::{TetMesh, Topology, ball, dihedral_angles};
use plotters::coord::Shift;
use plotters::prelude::*;

pub(super) fn scenes() -> Vec<Scene> {
    vec![Scene {
        name: "figS-mesh",
        figure: "Fig. MicroscopicModel b",
        about: "cut-through of the meshed ball (R = 1, a = 0.2): surface edges blue, bulk edges orange; dihedral-angle and edge-length histograms",
        run: fig_mesh,
    }]
}

/// Surface springs (blue) and bulk springs (orange), as in the paper's figure.
const BLUE: RGBColor = RGBColor(31, 119, 180);
const ORANGE: RGBColor = RGBColor(255, 127, 14);

/// The seed of the mesh in the figure.
const SEED: u64 = 2024;

fn fig_mesh(ctx: &mut Ctx) -> anyhow::Result<()> {
    let (radius, edge) = (1.0, 0.2);
    ctx.param("radius", radius);
    ctx.param("edge", edge);
    ctx.param(
        "cut",
        "cells with centroid z < 0, viewed from elevation 40°, azimuth 25°",
    );
    ctx.seed(SEED);
    let t0 = std::time::Instant::now();
    let mesh = ball(radius, edge, SEED)?;
    ctx.param("mesh_seconds", t0.elapsed().as_secs_f64());
    let topo = mesh.topology()?;
    let q = mesh.quality();
    let es = mesh.edge_stats(&topo.edges);
    ctx.data(
        "mesh",
        serde_json::json!({
            "vertices": mesh.vertices.len(),
            "tets": mesh.tets.len(),
            "boundary_vertices": topo.boundary_vertices.len(),
            "surface_edges": topo.edge_on_surface.iter().filter(|&&s| s).count(),
            "bulk_edges": topo.edge_on_surface.iter().filter(|&&s| !s).count(),
            "euler_characteristic": topo.surface_euler_characteristic(),
            "volume": mesh.volume(),
            "volume_exact": 4.0 / 3.0 * std::f64::consts::PI * radius.powi(3),
            "edge_mean": es.mean,
            "edge_std": es.std,
            "min_dihedral_deg": q.min_dihedral_deg,
            "max_dihedral_deg": q.max_dihedral_deg,
            "mean_radius_ratio": q.mean_radius_ratio,
            "slivers": q.slivers,
        }),
    );

    // Histogram of dihedral angles, 2° bins.
    let mut dih = vec![0usize; 90];
    for t in &mesh.tets {
        for d in dihedral_angles(t.map(|i| mesh.vertices[i])) {
            dih[((d.to_degrees() / 2.0) as usize).min(89)] += 1;
        }
    }
    let total: usize = dih.iter().sum();
    let dih_pts = step(&dih, 0.0, 2.0, total as f64 * 2.0);
    ctx.data(
        "dihedral_histogram_deg",
        serde_json::json!({"bin_width": 2.0, "counts": dih}),
    );

    // Edge lengths / a, surface and bulk, bins of 0.05.
    let (mut hs, mut hb) = (vec![0usize; 40], vec![0usize; 40]);
    for (e, &s) in topo.edges.iter().zip(&topo.edge_on_surface) {
        let (p, r) = (mesh.vertices[e[0]], mesh.vertices[e[1]]);
        let l =
            ((p[0] - r[0]).powi(2) + (p[1] - r[1]).powi(2) + (p[2] - r[2]).powi(2)).sqrt() / edge;
        let b = ((l / 0.05) as usize).min(39);
        if s { hs[b] += 1 } else { hb[b] += 1 }
    }
    let (ns, nb) = (
        hs.iter().sum::<usize>() as f64,
        hb.iter().sum::<usize>() as f64,
    );
    ctx.data(
        "edge_length_histogram",
        serde_json::json!({"unit": "a", "bin_width": 0.05, "surface": hs, "bulk": hb}),
    );

    let dihedral = Chart::new(
        "c  dihedral angles",
        Axis::lin("dihedral angle (°)").range(0.0, 180.0),
        Axis::lin("density (1/°)"),
    )
    .with(Series::line("all cells", dih_pts, color(2)))
    .with(Series::dashed(
        "regular tetrahedron 70.5°",
        vec![(70.53, 0.0), (70.53, 0.03)],
        color(7),
    ));
    let mut lengths = Chart::new(
        "d  edge lengths",
        Axis::lin("edge length / a").range(0.0, 2.0),
        Axis::lin("density"),
    )
    .with(Series::line(
        "surface",
        step(&hs, 0.0, 0.05, ns * 0.05),
        BLUE,
    ))
    .with(Series::line(
        "bulk",
        step(&hb, 0.0, 0.05, nb * 0.05),
        ORANGE,
    ));
    lengths.legend = Legend::UpperRight;
    let picture = Figure {
        mesh: &mesh,
        topo: &topo,
        charts: [dihedral, lengths],
        q_text: format!(
            "{} vertices, {} cells; min/max dihedral {:.1}°/{:.1}°; mean edge {:.3} ± {:.3}",
            mesh.vertices.len(),
            mesh.tets.len(),
            q.min_dihedral_deg,
            q.max_dihedral_deg,
            es.mean,
            es.std
        ),
    };
    plot::save_custom(ctx, "", (1400, 760), &picture)?;
    Ok(())
}

/// A normalised histogram as a step line.
fn step(counts: &[usize], x0: f64, w: f64, norm: f64) -> Vec<(f64, f64)> {
    let mut v = vec![(x0, 0.0)];
    for (i, &c) in counts.iter().enumerate() {
        let y = c as f64 / norm.max(1.0);
        v.push((x0 + i as f64 * w, y));
        v.push((x0 + (i + 1) as f64 * w, y));
    }
    v.push((x0 + counts.len() as f64 * w, 0.0));
    v
}

struct Figure<'a> {
    mesh: &'a TetMesh,
    topo: &'a Topology,
    charts: [Chart; 2],
    q_text: String,
}

impl Draw for Figure<'_> {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> plot::Result<()> {
        let (left, right) = area.split_horizontally(760);
        draw_cut(&left, self.mesh, self.topo, &self.q_text)?;
        let cells = right.split_evenly((2, 1));
        for (c, cell) in self.charts.iter().zip(cells.iter()) {
            c.draw(cell)?;
        }
        Ok(())
    }
}

/// The boundary of the cells with centroid z < 0, drawn back to front with flat shading; each
/// visible face's edges coloured by whether they are springs of the surface or of the bulk.
fn draw_cut<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    m: &TetMesh,
    topo: &Topology,
    text: &str,
) -> plot::Result<()> {
    use std::collections::HashMap;
    let (w, h) = area.dim_in_pixel();
    area.draw(&Text::new(
        "b  cut-through of the meshed ball",
        (20, 12),
        (FAMILY, 22).into_font(),
    ))
    .map_err(pe)?;
    area.draw(&Text::new(
        text.to_string(),
        (20, h as i32 - 30),
        (FAMILY, 14).into_font(),
    ))
    .map_err(pe)?;
    // View: elevation 40°, azimuth 25°; orthographic.
    let (el, az) = (40f64.to_radians(), 25f64.to_radians());
    let view = [el.cos() * az.sin(), -el.cos() * az.cos(), el.sin()]; // towards the camera
    let right = [az.cos(), az.sin(), 0.0];
    let up = cross(view, right);
    let scale = 0.42 * w.min(h) as f64;
    let (cx, cy) = (w as f64 / 2.0, h as f64 / 2.0 + 10.0);
    let proj = |p: [f64; 3]| -> (i32, i32) {
        (
            (cx + scale * dot(p, right)) as i32,
            (cy - scale * dot(p, up)) as i32,
        )
    };
    let keep: Vec<bool> = m
        .tets
        .iter()
        .map(|t| t.iter().map(|&i| m.vertices[i][2]).sum::<f64>() < 0.0)
        .collect();
    let mut faces: HashMap<[usize; 3], (usize, [usize; 3])> = HashMap::new();
    const FACES: [[usize; 3]; 4] = [[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]];
    for (ti, t) in m.tets.iter().enumerate() {
        if !keep[ti] {
            continue;
        }
        for f in FACES {
            let o = f.map(|j| t[j]);
            let mut k = o;
            k.sort_unstable();
            if faces.remove(&k).is_none() {
                faces.insert(k, (ti, o));
            }
        }
    }
    let surface_edge = |a: usize, b: usize| {
        topo.edges
            .binary_search(&[a.min(b), a.max(b)])
            .map(|i| topo.edge_on_surface[i])
            .unwrap_or(false)
    };
    let mut vis: Vec<(f64, [usize; 3], f64)> = Vec::new();
    for (_, (_, o)) in faces {
        let [a, b, c] = o.map(|i| m.vertices[i]);
        let n = cross(sub(b, a), sub(c, a));
        let ln = dot(n, n).sqrt();
        let facing = dot(n, view) / ln;
        if facing <= 0.0 {
            continue;
        }
        let depth = dot(
            [
                (a[0] + b[0] + c[0]) / 3.0,
                (a[1] + b[1] + c[1]) / 3.0,
                (a[2] + b[2] + c[2]) / 3.0,
            ],
            view,
        );
        vis.push((depth, o, facing));
    }
    vis.sort_by(|x, y| x.0.total_cmp(&y.0));
    for (_, o, facing) in vis {
        let pts: Vec<(i32, i32)> = o.iter().map(|&i| proj(m.vertices[i])).collect();
        let g = (200.0 + 50.0 * facing) as u8;
        area.draw(&Polygon::new(pts.clone(), RGBColor(g, g, g).filled()))
            .map_err(pe)?;
        for k in 0..3 {
            let (a, b) = (o[k], o[(k + 1) % 3]);
            let col = if surface_edge(a, b) { BLUE } else { ORANGE };
            area.draw(&PathElement::new(
                vec![pts[k], pts[(k + 1) % 3]],
                col.stroke_width(1),
            ))
            .map_err(pe)?;
        }
    }
    // Legend.
    for (k, (name, col)) in [("surface springs", BLUE), ("bulk springs", ORANGE)]
        .iter()
        .enumerate()
    {
        let y = 50 + 22 * k as i32;
        area.draw(&PathElement::new(
            vec![(24, y), (54, y)],
            col.stroke_width(3),
        ))
        .map_err(pe)?;
        area.draw(&Text::new(
            name.to_string(),
            (62, y - 8),
            (FAMILY, 16).into_font(),
        ))
        .map_err(pe)?;
    }
    Ok(())
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

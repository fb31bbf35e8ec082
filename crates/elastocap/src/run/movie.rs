//! The relaxation as a movie (`outputs.movie`): the paper's Supplementary Movie, made from a run.
//!
//! - `series.pvd`: a ParaView collection of the step VTU files, rewritten (atomically) after
//!   each step. Each `DataSet` has `timestep` = the step's index (λ_m repeats on the way back,
//!   and ParaView plays timesteps in increasing order) and the attributes `lambda_m` and
//!   `branch` of the step.
//! - `frame_NNNN.png`: each step rendered once the sweep has ended, from its VTU file: the
//!   surface, coloured by the energy per vertex in excess of the passive ball's (each cell's
//!   energy shared equally by its four vertices, per unit of the vertices' share of the rest
//!   volume), Lambert-shaded, with a fixed orthographic camera (elevation 35°, azimuth 30°, the
//!   rest mesh's centroid in the middle, one scale for the whole movie: the largest extent of
//!   any frame) and one colour scale for the whole movie.
//! - `movie.gif`: the frames as an animated GIF (the `gif` crate: pure Rust, no system
//!   libraries; 256 colours per frame, 0.12 s per frame, looping).
//!
//! A scene that does not set `outputs.movie` pays nothing for it.

use std::path::Path;

use anyhow::Context as _;
use elastocap_mesh::TetMesh;
use elastocap_springs::Model;
use plotters::prelude::*;
use serde_json::Value;

use super::atomic;

/// Frame size in pixels.
pub const SIZE: (u32, u32) = (400, 400);
/// Per frame, in hundredths of a second.
const DELAY: u16 = 12;

/// One step of the movie.
#[derive(Clone, Debug, PartialEq)]
struct Entry {
    index: usize,
    lambda_m: f64,
    branch: String,
    vtu: Option<String>,
}

/// A step read back for rendering.
struct State {
    index: usize,
    lambda_m: f64,
    branch: String,
    verts: Vec<[f64; 3]>,
    values: Vec<f64>,
}

/// The movie of one run.
pub struct Movie {
    shadow: Model,
    tris: Vec<[usize; 3]>,
    /// Cells of the mesh (for the per-vertex energy).
    tets: Vec<[usize; 4]>,
    /// Rest energy per cell at λ_m = 1 and rest volume per vertex (a quarter of each cell's).
    base: Vec<f64>,
    vertex_volume: Vec<f64>,
    entries: Vec<Entry>,
    /// The frames written by [`Movie::finish`].
    frames: Vec<String>,
}

/// A fixed orthographic camera: view direction (towards the viewer), right and up.
struct Camera {
    view: [f64; 3],
    right: [f64; 3],
    up: [f64; 3],
    light: [f64; 3],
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
fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = dot(a, a).sqrt().max(1e-300);
    [a[0] / n, a[1] / n, a[2] / n]
}

fn camera() -> Camera {
    let (el, az) = (35f64.to_radians(), 30f64.to_radians());
    let view = [el.cos() * az.sin(), -el.cos() * az.cos(), el.sin()];
    let right = [az.cos(), az.sin(), 0.0];
    let up = cross(view, right);
    let l = [
        view[0] + 0.6 * up[0] - 0.4 * right[0],
        view[1] + 0.6 * up[1] - 0.4 * right[1],
        view[2] + 0.6 * up[2] - 0.4 * right[2],
    ];
    Camera {
        view,
        right,
        up,
        light: unit(l),
    }
}

impl Movie {
    /// A movie of `model` on `mesh`; `steps` are the steps already written (on resume).
    pub fn new(model: &Model, mesh: &TetMesh, steps: &[Value]) -> anyhow::Result<Movie> {
        let mut shadow = model.clone();
        shadow.set_lambda_m(1.0)?;
        let rest = shadow.rest_positions().to_vec();
        let base = shadow.cell_energies(&rest)?;
        let vols = shadow.cell_volumes(&rest)?;
        let mut vertex_volume = vec![0.0; mesh.vertices.len()];
        for (t, v) in mesh.tets.iter().zip(&vols) {
            for &i in t {
                vertex_volume[i] += v.abs() / 4.0;
            }
        }
        let entries = steps
            .iter()
            .map(|s| Entry {
                index: s["index"].as_u64().unwrap_or(0) as usize,
                lambda_m: s["lambda_m"].as_f64().unwrap_or(f64::NAN),
                branch: s["branch"].as_str().unwrap_or("forward").to_string(),
                vtu: s["vtu"].as_str().map(String::from),
            })
            .collect();
        Ok(Movie {
            tris: model.topology().surface_triangles.clone(),
            tets: mesh.tets.clone(),
            shadow,
            base,
            vertex_volume,
            entries,
            frames: Vec::new(),
        })
    }

    /// Records a finished step and rewrites `series.pvd`.
    pub fn step(
        &mut self,
        dir: &Path,
        index: usize,
        lambda_m: f64,
        branch: &str,
        vtu: Option<&str>,
    ) -> anyhow::Result<()> {
        self.entries.push(Entry {
            index,
            lambda_m,
            branch: branch.into(),
            vtu: vtu.map(String::from),
        });
        atomic::write(&dir.join("series.pvd"), self.pvd().as_bytes())
    }

    /// The text of `series.pvd`.
    fn pvd(&self) -> String {
        let mut s = String::from(
            "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" \
             byte_order=\"LittleEndian\">\n  <!-- elastocap run: one DataSet per λ_m step; \
             timestep = the step's index, lambda_m and branch its activity and leg -->\n  \
             <Collection>\n",
        );
        for e in &self.entries {
            if let Some(f) = &e.vtu {
                s += &format!(
                    "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{f}\" \
                     lambda_m=\"{}\" branch=\"{}\"/>\n",
                    e.index, e.lambda_m, e.branch
                );
            }
        }
        s + "  </Collection>\n</VTKFile>\n"
    }

    /// Per-vertex excess energy density at `x` (λ_m of the step).
    fn vertex_values(&mut self, lambda_m: f64, x: &[f64]) -> anyhow::Result<Vec<f64>> {
        self.shadow.set_lambda_m(lambda_m)?;
        let e = self.shadow.cell_energies(x)?;
        let mut v = vec![0.0; self.vertex_volume.len()];
        for ((t, ec), eb) in self.tets.iter().zip(&e).zip(&self.base) {
            for &i in t {
                v[i] += (ec - eb) / 4.0;
            }
        }
        for (vi, w) in v.iter_mut().zip(&self.vertex_volume) {
            *vi /= w.max(1e-300);
        }
        Ok(v)
    }

    /// Renders every step with a VTU into `frame_NNNN.png` and `movie.gif`.
    pub fn finish(&mut self, dir: &Path) -> anyhow::Result<()> {
        let cam = camera();
        let mut states: Vec<State> = Vec::new();
        for e in self.entries.clone() {
            let Some(f) = &e.vtu else { continue };
            let path = dir.join(f);
            let mesh = TetMesh::read_vtu(&path)
                .with_context(|| format!("reading {} for the movie", path.display()))?;
            let x: Vec<f64> = mesh.vertices.iter().flatten().copied().collect();
            let values = self.vertex_values(e.lambda_m, &x)?;
            states.push(State {
                index: e.index,
                lambda_m: e.lambda_m,
                branch: e.branch.clone(),
                verts: mesh.vertices,
                values,
            });
        }
        if states.is_empty() {
            return Ok(());
        }
        // One centre, scale and colour range for every frame.
        let rest = self.shadow.rest_positions();
        let n = rest.len() / 3;
        let mut c = [0.0; 3];
        for i in 0..n {
            for k in 0..3 {
                c[k] += rest[3 * i + k] / n as f64;
            }
        }
        let boundary: Vec<usize> = {
            let mut b: Vec<usize> = self.tris.iter().flatten().copied().collect();
            b.sort_unstable();
            b.dedup();
            b
        };
        let mut extent = 0.0f64;
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for State { verts, values, .. } in &states {
            for &i in &boundary {
                let d = sub(verts[i], c);
                extent = extent
                    .max(dot(d, cam.right).abs())
                    .max(dot(d, cam.up).abs());
                lo = lo.min(values[i]);
                hi = hi.max(values[i]);
            }
        }
        if hi.is_nan() || hi <= lo {
            hi = lo + 1.0;
        }
        let scale = 0.36 * f64::from(SIZE.0.min(SIZE.1)) / extent.max(1e-300);
        let gif_path = dir.join("movie.gif");
        let gif_tmp = atomic::tmp_path(&gif_path);
        let file = std::fs::File::create(&gif_tmp)
            .with_context(|| format!("writing {}", gif_tmp.display()))?;
        let mut enc = gif::Encoder::new(
            std::io::BufWriter::new(file),
            SIZE.0 as u16,
            SIZE.1 as u16,
            &[],
        )
        .context("starting movie.gif")?;
        enc.set_repeat(gif::Repeat::Infinite)
            .context("writing movie.gif")?;
        self.frames.clear();
        let total = states.len();
        for (k, st) in states.iter().enumerate() {
            let State {
                index,
                lambda_m,
                branch,
                verts,
                values,
            } = st;
            let mut rgb = self.render(&cam, c, scale, verts, values, (lo, hi));
            label(
                &mut rgb,
                &format!("λ_m = {lambda_m}   {branch}   step {}/{total}", k + 1),
                (lo, hi),
            )?;
            let name = format!("frame_{index:04}.png");
            write_png(&dir.join(&name), &rgb)?;
            self.frames.push(name);
            let mut frame = gif::Frame::from_rgb_speed(SIZE.0 as u16, SIZE.1 as u16, &rgb, 10);
            frame.delay = DELAY;
            enc.write_frame(&frame).context("writing movie.gif")?;
        }
        drop(enc);
        atomic::rename(&gif_tmp, &gif_path)
    }

    /// Renders one state: z-buffered triangles, colours interpolated between vertices.
    fn render(
        &self,
        cam: &Camera,
        centre: [f64; 3],
        scale: f64,
        verts: &[[f64; 3]],
        values: &[f64],
        (lo, hi): (f64, f64),
    ) -> Vec<u8> {
        let (w, h) = (SIZE.0 as usize, SIZE.1 as usize);
        let mut rgb = vec![255u8; 3 * w * h];
        let mut depth = vec![f64::NEG_INFINITY; w * h];
        let (cx, cy) = (w as f64 / 2.0, h as f64 / 2.0 - 10.0);
        let proj = |p: [f64; 3]| {
            let d = sub(p, centre);
            (
                cx + scale * dot(d, cam.right),
                cy - scale * dot(d, cam.up),
                dot(d, cam.view),
            )
        };
        for t in &self.tris {
            let [a, b, c] = t.map(|i| verts[i]);
            let mut nrm = unit(cross(sub(b, a), sub(c, a)));
            if dot(nrm, cam.view) < 0.0 {
                nrm = nrm.map(|v| -v);
            }
            let shade = 0.4 + 0.6 * dot(nrm, cam.light).max(0.0);
            let p = t.map(|i| proj(verts[i]));
            let val = t.map(|i| ((values[i] - lo) / (hi - lo)).clamp(0.0, 1.0));
            let area =
                (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
            if area.abs() < 1e-12 {
                continue;
            }
            let x0 = p
                .iter()
                .map(|q| q.0)
                .fold(f64::INFINITY, f64::min)
                .floor()
                .max(0.0) as usize;
            let x1 = (p
                .iter()
                .map(|q| q.0)
                .fold(f64::NEG_INFINITY, f64::max)
                .ceil() as usize)
                .min(w - 1);
            let y0 = p
                .iter()
                .map(|q| q.1)
                .fold(f64::INFINITY, f64::min)
                .floor()
                .max(0.0) as usize;
            let y1 = (p
                .iter()
                .map(|q| q.1)
                .fold(f64::NEG_INFINITY, f64::max)
                .ceil() as usize)
                .min(h - 1);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
                    let l1 = ((p[1].0 - px) * (p[2].1 - py) - (p[2].0 - px) * (p[1].1 - py)) / area;
                    let l2 = ((p[2].0 - px) * (p[0].1 - py) - (p[0].0 - px) * (p[2].1 - py)) / area;
                    let l3 = 1.0 - l1 - l2;
                    if l1 < -1e-9 || l2 < -1e-9 || l3 < -1e-9 {
                        continue;
                    }
                    let z = l1 * p[0].2 + l2 * p[1].2 + l3 * p[2].2;
                    let k = y * w + x;
                    if z <= depth[k] {
                        continue;
                    }
                    depth[k] = z;
                    let t = l1 * val[0] + l2 * val[1] + l3 * val[2];
                    let RGBColor(r, g, b) = elastocap_plot::viridis(t);
                    let s = |c: u8| (f64::from(c) * shade).round().clamp(0.0, 255.0) as u8;
                    rgb[3 * k..3 * k + 3].copy_from_slice(&[s(r), s(g), s(b)]);
                }
            }
        }
        // The colour bar along the bottom.
        for y in h - 34..h - 22 {
            for x in 20..w - 20 {
                let t = (x - 20) as f64 / (w - 41) as f64;
                let RGBColor(r, g, b) = elastocap_plot::viridis(t);
                rgb[3 * (y * w + x)..3 * (y * w + x) + 3].copy_from_slice(&[r, g, b]);
            }
        }
        rgb
    }

    /// The files written (`series.pvd`, and after [`Movie::finish`] the frames and the GIF).
    pub fn files(&self) -> Vec<String> {
        let mut f = vec!["series.pvd".to_string()];
        if !self.frames.is_empty() {
            f.extend(self.frames.iter().cloned());
            f.push("movie.gif".into());
        }
        f
    }
}

/// The title line and the colour bar's ends, drawn with the bundled font.
fn label(rgb: &mut [u8], title: &str, (lo, hi): (f64, f64)) -> anyhow::Result<()> {
    elastocap_plot::init_font();
    let root = BitMapBackend::with_buffer(rgb, SIZE).into_drawing_area();
    let font = (elastocap_plot::FAMILY, 15).into_font();
    let draw = |text: String, at: (i32, i32)| {
        root.draw(&Text::new(text, at, font.clone()))
            .map_err(|e| anyhow::anyhow!("drawing a movie frame: {e:?}"))
    };
    draw(title.to_string(), (12, 8))?;
    let (w, h) = (SIZE.0 as i32, SIZE.1 as i32);
    draw(
        "energy per volume above the passive ball".to_string(),
        (20, h - 54),
    )?;
    draw(format!("{lo:.3}"), (20, h - 20))?;
    draw(format!("{hi:.3}"), (w - 80, h - 20))?;
    root.present()
        .map_err(|e| anyhow::anyhow!("drawing a movie frame: {e:?}"))?;
    Ok(())
}

/// Writes an RGB image of [`SIZE`] as PNG through a temporary file.
fn write_png(path: &Path, rgb: &[u8]) -> anyhow::Result<()> {
    let mut bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut bytes, SIZE.0, SIZE.1);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc.write_header().context("encoding a frame")?;
        w.write_image_data(rgb).context("encoding a frame")?;
    }
    atomic::write(path, &bytes)
}

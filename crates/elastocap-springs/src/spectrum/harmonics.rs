//! Vector spherical harmonics on the boundary of the mesh: the weighted least-squares fit of a
//! surface displacement by the radial, spheroidal and toroidal families (module docs of
//! [`super`]).

use super::{axpy, dot};
use crate::model::Model;
use crate::{Error, Objective};
use elastocap_mesh::vec3::{cross, dot as dot3, norm, sub};
use elastocap_special::real_spherical_harmonic;
use nalgebra::{DMatrix, DVector};

/// The three families of vector spherical harmonics.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// Y_lm n: normal displacement.
    Radial,
    /// ∇_S Y_lm/√(l(l+1)): tangential, curl-free (with the radial part of the same l, the
    /// spheroidal mode shapes of Eq. DispersionSphere).
    Spheroidal,
    /// n × ∇_S Y_lm/√(l(l+1)): tangential, divergence-free (twist; no change of shape).
    Toroidal,
}

/// Share of a mode's fitted surface displacement in one polar number l.
#[derive(Clone, Debug, PartialEq)]
pub struct LShare {
    /// Polar number.
    pub l: u32,
    /// In the radial family.
    pub radial: f64,
    /// In the spheroidal tangential family.
    pub spheroidal: f64,
    /// In the toroidal family.
    pub toroidal: f64,
}

impl LShare {
    /// All three families.
    pub fn total(&self) -> f64 {
        self.radial + self.spheroidal + self.toroidal
    }
}

/// A surface displacement decomposed into vector spherical harmonics.
#[derive(Clone, Debug, PartialEq)]
pub struct Harmonics {
    /// The l with the largest share.
    pub dominant_l: u32,
    /// That share (of the weighted norm of the displacement).
    pub fraction: f64,
    /// Shares of every l = 0..=l_max.
    pub by_l: Vec<LShare>,
    /// Part of the weighted norm the fit up to l_max leaves (the rest, 1 − Σ shares − this,
    /// is the fit's cross terms between l, small where the vertices sample the sphere well).
    pub unresolved: f64,
}

/// The design of the weighted least-squares fit of surface displacements by vector spherical
/// harmonics on a set of boundary vertices (module docs).
#[derive(Clone, Debug)]
pub struct SurfaceBasis {
    /// Boundary vertex indices.
    vertices: Vec<usize>,
    /// √w of each boundary vertex.
    sqrt_w: Vec<f64>,
    /// Columns: (l, family, values at the 3M rows, already multiplied by √w).
    columns: Vec<(u32, Family, Vec<f64>)>,
    /// Cholesky factor of the Gram matrix of the columns.
    gram: nalgebra::Cholesky<f64, nalgebra::Dyn>,
    l_max: u32,
}

/// Largest l_max for `m` boundary vertices: (l_max + 1)² ≤ m/3 (a third of the radial
/// samples per radial harmonic), at most 8 and at least 1.
pub fn default_l_max(m: usize) -> u32 {
    let mut l = 1u32;
    while l < 8 && ((l + 2) * (l + 2)) as usize * 3 <= m {
        l += 1;
    }
    l
}

/// The boundary vertices of a state with their surface weights and directions.
pub(super) struct BoundaryWeights {
    /// Boundary vertex indices.
    pub vertices: Vec<usize>,
    /// Weight of every vertex (a third of its adjacent surface triangles' areas; 0 inside).
    pub w: Vec<f64>,
    /// Sum of the boundary weights (the surface area).
    pub total: f64,
    /// Unit direction of each boundary vertex from the weighted surface centroid.
    pub dirs: Vec<[f64; 3]>,
}

/// [`BoundaryWeights`] of `model`'s boundary at `x`. Errors: `x` of the wrong length or not
/// finite, a boundary vertex at the centroid ([`Error::InvalidInput`]).
pub(super) fn boundary_weights(model: &Model, x: &[f64]) -> Result<BoundaryWeights, Error> {
    if x.len() != model.dim() || !x.iter().all(|v| v.is_finite()) {
        return Err(Error::InvalidInput {
            what: format!(
                "positions must be {} finite values, got {}",
                model.dim(),
                x.len()
            ),
        });
    }
    let topo = model.topology();
    let p = |i: usize| [x[3 * i], x[3 * i + 1], x[3 * i + 2]];
    let mut w = vec![0.0; model.n_vertices()];
    for t in &topo.surface_triangles {
        let a = norm(cross(sub(p(t[1]), p(t[0])), sub(p(t[2]), p(t[0])))) / 6.0;
        for &v in t {
            w[v] += a;
        }
    }
    let vertices = topo.boundary_vertices.clone();
    let total: f64 = vertices.iter().map(|&v| w[v]).sum();
    let mut c = [0.0; 3];
    for &v in &vertices {
        for k in 0..3 {
            c[k] += w[v] * p(v)[k] / total;
        }
    }
    let mut dirs = Vec::with_capacity(vertices.len());
    for &v in &vertices {
        let d = sub(p(v), c);
        if norm(d).is_nan() || norm(d) <= 0.0 {
            return Err(Error::InvalidInput {
                what: format!("boundary vertex {v} sits at the surface centroid"),
            });
        }
        dirs.push(unit(d));
    }
    Ok(BoundaryWeights {
        vertices,
        w,
        total,
        dirs,
    })
}

pub(super) fn unit(a: [f64; 3]) -> [f64; 3] {
    let r = norm(a);
    [a[0] / r, a[1] / r, a[2] / r]
}

pub(super) fn ylm_at(l: u32, m: i32, n: [f64; 3]) -> f64 {
    let theta = n[2].clamp(-1.0, 1.0).acos();
    let phi = n[1].atan2(n[0]);
    real_spherical_harmonic(l, m, theta, phi)
}

/// Y_lm at the unit vector n and its surface gradient ∇_S Y_lm (central differences along two
/// tangent directions).
pub fn ylm_and_gradient(l: u32, m: i32, n: [f64; 3]) -> (f64, [f64; 3]) {
    let a = if n[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let an = dot3(a, n);
    let t1 = unit([a[0] - an * n[0], a[1] - an * n[1], a[2] - an * n[2]]);
    let t2 = cross(n, t1);
    let h = 1e-5f64;
    let arc = 2.0 * h.atan();
    let mut g = [0.0; 3];
    for t in [t1, t2] {
        let p = unit([n[0] + h * t[0], n[1] + h * t[1], n[2] + h * t[2]]);
        let q = unit([n[0] - h * t[0], n[1] - h * t[1], n[2] - h * t[2]]);
        let d = (ylm_at(l, m, p) - ylm_at(l, m, q)) / arc;
        for k in 0..3 {
            g[k] += d * t[k];
        }
    }
    (ylm_at(l, m, n), g)
}

impl SurfaceBasis {
    /// The basis on the boundary of `model` at positions `x`, up to `l_max` (None:
    /// [`default_l_max`] of the number of boundary vertices).
    ///
    /// Errors: `x` of the wrong length or not finite, a boundary vertex at the centroid,
    /// `l_max` above 20 ([`Error::InvalidInput`], [`Error::InvalidParameter`]), or a Gram
    /// matrix that is not positive definite (too few vertices for `l_max`; [`Error::Fit`]).
    pub fn new(model: &Model, x: &[f64], l_max: Option<u32>) -> Result<Self, Error> {
        let BoundaryWeights {
            vertices,
            w,
            total,
            dirs,
        } = boundary_weights(model, x)?;
        let l_max = l_max.unwrap_or_else(|| default_l_max(vertices.len()));
        if l_max > 20 {
            return Err(Error::InvalidParameter {
                name: "l_max",
                value: f64::from(l_max),
                allowed: "l_max <= 20",
            });
        }
        let sqrt_w: Vec<f64> = vertices.iter().map(|&v| (w[v] / total).sqrt()).collect();
        let rows = 3 * vertices.len();
        let mut columns = Vec::new();
        for l in 0..=l_max {
            for m in -(l as i32)..=(l as i32) {
                let mut rad = vec![0.0; rows];
                let mut sph = vec![0.0; rows];
                let mut tor = vec![0.0; rows];
                let s = if l > 0 {
                    1.0 / f64::from(l * (l + 1)).sqrt()
                } else {
                    0.0
                };
                for (i, n) in dirs.iter().enumerate() {
                    let (y, g) = ylm_and_gradient(l, m, *n);
                    let t = cross(*n, g);
                    for k in 0..3 {
                        rad[3 * i + k] = sqrt_w[i] * y * n[k];
                        sph[3 * i + k] = sqrt_w[i] * s * g[k];
                        tor[3 * i + k] = sqrt_w[i] * s * t[k];
                    }
                }
                columns.push((l, Family::Radial, rad));
                if l > 0 {
                    columns.push((l, Family::Spheroidal, sph));
                    columns.push((l, Family::Toroidal, tor));
                }
            }
        }
        let nc = columns.len();
        let mut g = DMatrix::<f64>::zeros(nc, nc);
        for i in 0..nc {
            for j in 0..=i {
                let a = dot(&columns[i].2, &columns[j].2);
                g[(i, j)] = a;
                g[(j, i)] = a;
            }
        }
        let gram = nalgebra::Cholesky::new(g).ok_or_else(|| Error::Fit {
            what: format!(
                "vector harmonics up to l = {l_max} are not independent on {} boundary vertices",
                vertices.len()
            ),
        })?;
        Ok(SurfaceBasis {
            vertices,
            sqrt_w,
            columns,
            gram,
            l_max,
        })
    }

    /// The largest polar number of the fit.
    pub fn l_max(&self) -> u32 {
        self.l_max
    }

    /// Decomposes the surface part of the full-length displacement `v` (3N values).
    ///
    /// Errors: `v` of the wrong length, not finite, or zero on the surface
    /// ([`Error::InvalidInput`]).
    pub fn project(&self, v: &[f64]) -> Result<Harmonics, Error> {
        let nv = self.vertices.iter().max().map_or(0, |&i| i + 1);
        if v.len() < 3 * nv || v.len() % 3 != 0 || !v.iter().all(|a| a.is_finite()) {
            return Err(Error::InvalidInput {
                what: format!(
                    "a displacement of finite values, three per vertex (got {})",
                    v.len()
                ),
            });
        }
        let mut b = Vec::with_capacity(3 * self.vertices.len());
        for (i, &vi) in self.vertices.iter().enumerate() {
            for k in 0..3 {
                b.push(self.sqrt_w[i] * v[3 * vi + k]);
            }
        }
        let total = dot(&b, &b);
        if total.is_nan() || total <= 0.0 {
            return Err(Error::InvalidInput {
                what: "the displacement vanishes on the surface".into(),
            });
        }
        let rhs = DVector::from_iterator(
            self.columns.len(),
            self.columns.iter().map(|c| dot(&c.2, &b)),
        );
        let coef = self.gram.solve(&rhs);
        let rows = b.len();
        let mut fit = vec![0.0; rows];
        let mut by_l: Vec<LShare> = (0..=self.l_max)
            .map(|l| LShare {
                l,
                radial: 0.0,
                spheroidal: 0.0,
                toroidal: 0.0,
            })
            .collect();
        // Share of each (l, family): the squared norm of its part of the fitted field.
        let mut part: Vec<Vec<f64>> = vec![vec![0.0; rows]; 3 * by_l.len()];
        for (j, (l, fam, col)) in self.columns.iter().enumerate() {
            let slot = 3 * (*l as usize)
                + match fam {
                    Family::Radial => 0,
                    Family::Spheroidal => 1,
                    Family::Toroidal => 2,
                };
            axpy(coef[j], col, &mut part[slot]);
            axpy(coef[j], col, &mut fit);
        }
        for (slot, pv) in part.iter().enumerate() {
            let e = dot(pv, pv) / total;
            let s = &mut by_l[slot / 3];
            match slot % 3 {
                0 => s.radial = e,
                1 => s.spheroidal = e,
                _ => s.toroidal = e,
            }
        }
        let resid: Vec<f64> = b.iter().zip(&fit).map(|(a, f)| a - f).collect();
        let unresolved = dot(&resid, &resid) / total;
        let (dominant_l, fraction) = by_l
            .iter()
            .map(|s| (s.l, s.total()))
            .fold((0, f64::NEG_INFINITY), |a, b| if b.1 > a.1 { b } else { a });
        Ok(Harmonics {
            dominant_l,
            fraction,
            by_l,
            unresolved,
        })
    }
}

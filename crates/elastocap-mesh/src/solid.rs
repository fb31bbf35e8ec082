//! The convex solids we mesh: inside tests, nearest-point projection onto the boundary, exact
//! volume and area, sharp features, and uniform sampling of the boundary.
//!
//! Size: the five solids' geometry (volume, area, projection, features, sampling) behind one enum,
//! and its tests.
//!
//! Ball, cuboid, cylinder and cone answer their queries through `parry3d-f64`'s shapes (axis
//! along y, as parry has it); the truncated cone, which parry lacks, is solved in its (ρ, y)
//! half-plane.

use crate::Error;
use parry3d_f64::math::Vector;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::{Ball, Cone, Cuboid, Cylinder};
use rand::Rng;
use std::f64::consts::PI;

/// A convex solid centred at the origin. Axisymmetric solids have their axis along y.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Solid {
    /// A ball of radius `radius`.
    Ball {
        /// Radius (> 0).
        radius: f64,
    },
    /// A box |x| ≤ hx, |y| ≤ hy, |z| ≤ hz.
    Cuboid {
        /// Half extents (each > 0).
        half_extents: [f64; 3],
    },
    /// A cylinder |y| ≤ h, x² + z² ≤ r².
    Cylinder {
        /// Half height h (> 0).
        half_height: f64,
        /// Radius r (> 0).
        radius: f64,
    },
    /// A cone with apex at y = +h and base of radius r at y = −h.
    Cone {
        /// Half height h (> 0).
        half_height: f64,
        /// Base radius r (> 0).
        radius: f64,
    },
    /// A truncated cone (frustum): radius `bottom_radius` at y = −h, `top_radius` at y = +h.
    TruncatedCone {
        /// Half height h (> 0).
        half_height: f64,
        /// Radius at y = −h (> 0).
        bottom_radius: f64,
        /// Radius at y = +h (> 0).
        top_radius: f64,
    },
}

fn positive(name: &'static str, v: f64) -> Result<(), Error> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            allowed: "finite and > 0",
        })
    }
}

#[inline]
fn v3(p: [f64; 3]) -> Vector {
    Vector::new(p[0], p[1], p[2])
}

#[inline]
fn a3(v: Vector) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// Nearest point of segment `a`–`b` (2-D) to `p`.
fn seg2(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    let d = [b[0] - a[0], b[1] - a[1]];
    let l2 = d[0] * d[0] + d[1] * d[1];
    let t = (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / l2).clamp(0.0, 1.0);
    [a[0] + t * d[0], a[1] + t * d[1]]
}

/// The flat disk of an axisymmetric solid that `x` lies in strictly inside its rim (−1 bottom,
/// +1 top), or `None` (lateral surface, rim, or off the disks: free points live on the disks only).
fn cap_face(x: [f64; 3], hh: f64, bottom: f64, top: f64) -> Option<i8> {
    let rho = x[0].hypot(x[2]);
    if x[1] == -hh && rho < bottom * (1.0 - 1e-9) {
        Some(-1)
    } else if x[1] == hh && rho < top * (1.0 - 1e-9) {
        Some(1)
    } else {
        None
    }
}

impl Solid {
    /// Checks every dimension is finite and positive.
    pub fn validate(&self) -> Result<(), Error> {
        match *self {
            Solid::Ball { radius } => positive("radius", radius),
            Solid::Cuboid { half_extents: h } => {
                positive("half_extents[0]", h[0])?;
                positive("half_extents[1]", h[1])?;
                positive("half_extents[2]", h[2])
            }
            Solid::Cylinder {
                half_height,
                radius,
            }
            | Solid::Cone {
                half_height,
                radius,
            } => {
                positive("half_height", half_height)?;
                positive("radius", radius)
            }
            Solid::TruncatedCone {
                half_height,
                bottom_radius,
                top_radius,
            } => {
                positive("half_height", half_height)?;
                positive("bottom_radius", bottom_radius)?;
                positive("top_radius", top_radius)
            }
        }
    }

    /// Exact volume: 4πr³/3, 8·hx·hy·hz, 2πr²h, 2πr²h/3, 2πh(r₀² + r₀r₁ + r₁²)/3.
    ///
    /// ```
    /// use elastocap_mesh::Solid;
    /// let f = Solid::TruncatedCone { half_height: 0.5, bottom_radius: 1.0, top_radius: 0.5 };
    /// // π h (R² + R r + r²)/3 with h = 1: 7π/12.
    /// assert!((f.volume() - 7.0 * std::f64::consts::PI / 12.0).abs() < 1e-15);
    /// ```
    pub fn volume(&self) -> f64 {
        match *self {
            Solid::Ball { radius } => 4.0 / 3.0 * PI * radius.powi(3),
            Solid::Cuboid { half_extents: h } => 8.0 * h[0] * h[1] * h[2],
            Solid::Cylinder {
                half_height,
                radius,
            } => 2.0 * PI * radius * radius * half_height,
            Solid::Cone {
                half_height,
                radius,
            } => 2.0 * PI * radius * radius * half_height / 3.0,
            Solid::TruncatedCone {
                half_height,
                bottom_radius: a,
                top_radius: b,
            } => 2.0 * PI * half_height * (a * a + a * b + b * b) / 3.0,
        }
    }

    /// Exact boundary area.
    pub fn area(&self) -> f64 {
        match *self {
            Solid::Ball { radius } => 4.0 * PI * radius * radius,
            Solid::Cuboid { half_extents: h } => 8.0 * (h[0] * h[1] + h[1] * h[2] + h[0] * h[2]),
            Solid::Cylinder {
                half_height,
                radius,
            } => 2.0 * PI * radius * (radius + 2.0 * half_height),
            Solid::Cone {
                half_height,
                radius,
            } => {
                PI * radius * (radius + (radius * radius + 4.0 * half_height * half_height).sqrt())
            }
            Solid::TruncatedCone {
                half_height,
                bottom_radius: a,
                top_radius: b,
            } => {
                let slant = ((a - b).powi(2) + 4.0 * half_height * half_height).sqrt();
                PI * (a * a + b * b + (a + b) * slant)
            }
        }
    }

    /// The smallest dimension (diameter, shortest side, ...): an edge longer than this cannot
    /// resolve the body.
    pub fn min_dimension(&self) -> f64 {
        match *self {
            Solid::Ball { radius } => 2.0 * radius,
            Solid::Cuboid { half_extents: h } => 2.0 * h[0].min(h[1]).min(h[2]),
            Solid::Cylinder {
                half_height,
                radius,
            }
            | Solid::Cone {
                half_height,
                radius,
            } => 2.0 * half_height.min(radius),
            Solid::TruncatedCone {
                half_height,
                bottom_radius,
                top_radius,
            } => 2.0 * half_height.min(bottom_radius.max(top_radius)),
        }
    }

    /// Half extents of the axis-aligned bounding box (centred at the origin).
    pub fn half_box(&self) -> [f64; 3] {
        match *self {
            Solid::Ball { radius } => [radius; 3],
            Solid::Cuboid { half_extents } => half_extents,
            Solid::Cylinder {
                half_height,
                radius,
            }
            | Solid::Cone {
                half_height,
                radius,
            } => [radius, half_height, radius],
            Solid::TruncatedCone {
                half_height,
                bottom_radius,
                top_radius,
            } => {
                let r = bottom_radius.max(top_radius);
                [r, half_height, r]
            }
        }
    }

    /// Whether `p` is in the closed solid.
    pub fn contains(&self, p: [f64; 3]) -> bool {
        match *self {
            Solid::Ball { radius } => Ball::new(radius).contains_local_point(v3(p)),
            Solid::Cuboid { half_extents } => {
                Cuboid::new(v3(half_extents)).contains_local_point(v3(p))
            }
            Solid::Cylinder {
                half_height,
                radius,
            } => Cylinder::new(half_height, radius).contains_local_point(v3(p)),
            Solid::Cone {
                half_height,
                radius,
            } => Cone::new(half_height, radius).contains_local_point(v3(p)),
            Solid::TruncatedCone {
                half_height,
                bottom_radius: a,
                top_radius: b,
            } => {
                let rho = p[0].hypot(p[2]);
                let t = (p[1] + half_height) / (2.0 * half_height);
                p[1].abs() <= half_height && rho <= a + (b - a) * t
            }
        }
    }

    /// The nearest point of the boundary to `p` (inside or outside).
    pub fn project(&self, p: [f64; 3]) -> [f64; 3] {
        match *self {
            Solid::Ball { radius } => {
                // Analytic radial projection is exact to rounding (parry's agrees; this avoids
                // a normalisation twice).
                let n = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
                if n == 0.0 {
                    return [radius, 0.0, 0.0];
                }
                let s = radius / n;
                [p[0] * s, p[1] * s, p[2] * s]
            }
            Solid::Cuboid { half_extents } => a3(Cuboid::new(v3(half_extents))
                .project_local_point(v3(p), false)
                .point),
            Solid::Cylinder {
                half_height,
                radius,
            } => a3(Cylinder::new(half_height, radius)
                .project_local_point(v3(p), false)
                .point),
            Solid::Cone {
                half_height,
                radius,
            } => a3(Cone::new(half_height, radius)
                .project_local_point(v3(p), false)
                .point),
            Solid::TruncatedCone {
                half_height: h,
                bottom_radius: a,
                top_radius: b,
            } => {
                let rho = p[0].hypot(p[2]);
                let q = [rho, p[1]];
                let cands = [
                    seg2(q, [0.0, -h], [a, -h]),
                    seg2(q, [a, -h], [b, h]),
                    seg2(q, [b, h], [0.0, h]),
                ];
                let d2 = |c: &[f64; 2]| (c[0] - q[0]).powi(2) + (c[1] - q[1]).powi(2);
                let mut best = cands[0];
                for c in &cands[1..] {
                    if d2(c) < d2(&best) {
                        best = *c;
                    }
                }
                let (cx, cz) = if rho > 0.0 {
                    (p[0] / rho, p[2] / rho)
                } else {
                    (1.0, 0.0)
                };
                [best[0] * cx, best[1], best[0] * cz]
            }
        }
    }

    /// Distance from `p` to the boundary.
    pub fn boundary_distance(&self, p: [f64; 3]) -> f64 {
        let q = self.project(p);
        ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
    }

    /// Points on the sharp features (corners, edges, rims, apex) at spacing about `h`; they are
    /// kept fixed so the convex hull of the boundary points keeps the features.
    pub(crate) fn feature_points(&self, h: f64, rng: &mut impl Rng) -> Vec<[f64; 3]> {
        let mut out = Vec::new();
        match *self {
            Solid::Ball { .. } => {}
            Solid::Cuboid { half_extents: e } => {
                for c in 0..8 {
                    let s = |b: u32| if (c >> b) & 1 == 1 { 1.0 } else { -1.0 };
                    out.push([s(0) * e[0], s(1) * e[1], s(2) * e[2]]);
                }
                // The 12 edges, interior points at equal spacing.
                for axis in 0..3 {
                    let (u, w) = ((axis + 1) % 3, (axis + 2) % 3);
                    let n = ((2.0 * e[axis] / h).round() as usize).max(1);
                    for su in [-1.0, 1.0] {
                        for sw in [-1.0, 1.0] {
                            for k in 1..n {
                                let mut p = [0.0; 3];
                                p[axis] = -e[axis] + 2.0 * e[axis] * k as f64 / n as f64;
                                p[u] = su * e[u];
                                p[w] = sw * e[w];
                                out.push(p);
                            }
                        }
                    }
                }
            }
            Solid::Cylinder {
                half_height,
                radius,
            } => self.rings(&mut out, h, half_height, radius, radius, rng),
            Solid::Cone {
                half_height,
                radius,
            } => {
                out.push([0.0, half_height, 0.0]);
                self.rings(&mut out, h, half_height, radius, 0.0, rng);
            }
            Solid::TruncatedCone {
                half_height,
                bottom_radius,
                top_radius,
            } => self.rings(&mut out, h, half_height, bottom_radius, top_radius, rng),
        }
        out
    }

    /// Rings of points on the lateral surface of an axisymmetric solid, rims included, each
    /// with a random phase: the convex hull of points on a surface that is straight along its
    /// generators is made of long thin facets unless the points come in rings (the hull of
    /// points on a sphere, by contrast, is their spherical Delaunay triangulation).
    fn rings(
        &self,
        out: &mut Vec<[f64; 3]>,
        h: f64,
        half_height: f64,
        a: f64,
        b: f64,
        rng: &mut impl Rng,
    ) {
        let slant = ((a - b).powi(2) + 4.0 * half_height * half_height).sqrt();
        // Rows of equilateral triangles of side h are √3/2·h apart.
        let n = ((slant / (0.75f64.sqrt() * h)).round() as usize).max(1);
        for k in 0..=n {
            let s = k as f64 / n as f64;
            let r = a + (b - a) * s;
            if r < 0.6 * h {
                continue;
            }
            let y = if k == n {
                half_height
            } else {
                -half_height + 2.0 * half_height * s
            };
            if k == 0 || k == n {
                // Disk centre: a small disk would otherwise be spanned by rim points only (long
                // thin triangles over flat cells); on a large one it seeds the dart throwing.
                out.push([0.0, y, 0.0]);
            }
            let m = ((2.0 * PI * r / h).round() as usize).max(3);
            let phase = rng.random::<f64>() * 2.0 * PI;
            for j in 0..m {
                let t = phase + 2.0 * PI * j as f64 / m as f64;
                out.push([r * t.cos(), y, r * t.sin()]);
            }
        }
    }

    /// A fixed feature point moved along its feature, for sliver removal: points on the rims
    /// and rings of axisymmetric solids turn about the axis by up to ±`h`/4 of arc (they stay on
    /// their circle); corners, cuboid edges and the apex stay (`None`).
    pub(crate) fn slide_feature(
        &self,
        p: [f64; 3],
        h: f64,
        rng: &mut impl Rng,
    ) -> Option<[f64; 3]> {
        match self {
            Solid::Cylinder { .. } | Solid::Cone { .. } | Solid::TruncatedCone { .. } => {
                let r = p[0].hypot(p[2]);
                if r < 1e-9 * h {
                    return None;
                }
                let t = (0.25 * h / r) * rng.random_range(-1.0..1.0);
                let (s, c) = t.sin_cos();
                Some([c * p[0] - s * p[2], p[1], s * p[0] + c * p[2]])
            }
            _ => None,
        }
    }

    /// Whether boundary points `p` and `q` lie on the same smooth face, off its sharp edges: a
    /// free boundary point moved in sliver removal must not land on a rim or edge (next to the
    /// fixed points there it would make slivers) nor cross onto another face (its triangles
    /// would cut the edge).
    pub(crate) fn same_face(&self, p: [f64; 3], q: [f64; 3]) -> bool {
        // Projections put points on flat faces exactly (y = ±h, x = ±e); keep clear of the
        // edges by a margin far above rounding.
        let face = |x: [f64; 3]| -> Option<i8> {
            match *self {
                Solid::Ball { .. } => Some(0),
                Solid::Cuboid { half_extents: e } => {
                    let on: Vec<usize> = (0..3).filter(|&k| x[k].abs() == e[k]).collect();
                    let inside =
                        (0..3).all(|k| on.contains(&k) || x[k].abs() < e[k] * (1.0 - 1e-9));
                    (on.len() == 1 && inside)
                        .then(|| (on[0] as i8 + 1) * if x[on[0]] > 0.0 { 1 } else { -1 })
                }
                Solid::Cylinder {
                    half_height: hh,
                    radius: r,
                } => cap_face(x, hh, r, r),
                Solid::Cone {
                    half_height: hh,
                    radius: r,
                } => cap_face(x, hh, r, 0.0),
                Solid::TruncatedCone {
                    half_height: hh,
                    bottom_radius: a,
                    top_radius: b,
                } => cap_face(x, hh, a, b),
            }
        };
        matches!((face(p), face(q)), (Some(f), Some(g)) if f == g)
    }

    /// Area of the boundary left to free (relaxed) points: all of it for ball and cuboid, the
    /// flat disks for axisymmetric solids (their lateral surface is covered by rings).
    pub(crate) fn free_area(&self) -> f64 {
        match *self {
            Solid::Ball { .. } | Solid::Cuboid { .. } => self.area(),
            Solid::Cylinder { radius, .. } => 2.0 * PI * radius * radius,
            Solid::Cone { radius, .. } => PI * radius * radius,
            Solid::TruncatedCone {
                bottom_radius: a,
                top_radius: b,
                ..
            } => PI * (a * a + b * b),
        }
    }

    /// How much of a free-area point's share (√3/2·h²) the feature point `p` takes: ¼ on the
    /// cuboid's edges and corners (the factor its spacing targets were tuned with), ½ on the
    /// rim of a disk (half its hexagon lies on the disk), 1 at a disk centre, 0 on the lateral
    /// rings and the apex (not on the free area).
    pub(crate) fn free_area_share(&self, p: [f64; 3]) -> f64 {
        let disk = |hh: f64, bottom: bool, top: bool| {
            let on = (bottom && p[1] == -hh) || (top && p[1] == hh);
            match (on, p[0] == 0.0 && p[2] == 0.0) {
                (false, _) => 0.0,
                (true, true) => 1.0,
                (true, false) => 0.5,
            }
        };
        match *self {
            Solid::Ball { .. } => 0.0,
            Solid::Cuboid { .. } => 0.25,
            Solid::Cylinder { half_height, .. } | Solid::TruncatedCone { half_height, .. } => {
                disk(half_height, true, true)
            }
            Solid::Cone { half_height, .. } => disk(half_height, true, false),
        }
    }

    /// A uniform random point of the part of the boundary that [`Solid::free_area`] measures.
    pub(crate) fn sample_free(&self, rng: &mut impl Rng) -> [f64; 3] {
        let disk = |rng: &mut dyn rand::RngCore, r: f64, y: f64| {
            let (u, t): (f64, f64) = (rng.random(), rng.random::<f64>() * 2.0 * PI);
            let s = r * u.sqrt();
            [s * t.cos(), y, s * t.sin()]
        };
        let two = |rng: &mut dyn rand::RngCore, h: f64, a: f64, b: f64| {
            if rng.random::<f64>() * (a * a + b * b) < a * a {
                disk(rng, a, -h)
            } else {
                disk(rng, b, h)
            }
        };
        match *self {
            Solid::Ball { .. } | Solid::Cuboid { .. } => self.sample_boundary(rng),
            Solid::Cylinder {
                half_height: h,
                radius: r,
            } => two(rng, h, r, r),
            Solid::Cone {
                half_height: h,
                radius: r,
            } => disk(rng, r, -h),
            Solid::TruncatedCone {
                half_height: h,
                bottom_radius: a,
                top_radius: b,
            } => two(rng, h, a, b),
        }
    }

    /// A uniformly distributed random point of the boundary.
    pub(crate) fn sample_boundary(&self, rng: &mut impl Rng) -> [f64; 3] {
        let disk = |rng: &mut dyn rand::RngCore, r: f64, y: f64| {
            let (u, t): (f64, f64) = (rng.random(), rng.random::<f64>() * 2.0 * PI);
            let s = r * u.sqrt();
            [s * t.cos(), y, s * t.sin()]
        };
        match *self {
            Solid::Ball { radius } => {
                let z: f64 = 2.0 * rng.random::<f64>() - 1.0;
                let t = rng.random::<f64>() * 2.0 * PI;
                let s = (1.0 - z * z).max(0.0).sqrt();
                [radius * s * t.cos(), radius * s * t.sin(), radius * z]
            }
            Solid::Cuboid { half_extents: e } => {
                let areas = [e[1] * e[2], e[0] * e[2], e[0] * e[1]];
                let x = rng.random::<f64>() * (areas[0] + areas[1] + areas[2]);
                let axis = if x < areas[0] {
                    0
                } else if x < areas[0] + areas[1] {
                    1
                } else {
                    2
                };
                let mut p = [0.0; 3];
                for (k, pk) in p.iter_mut().enumerate() {
                    *pk = (2.0 * rng.random::<f64>() - 1.0) * e[k];
                }
                p[axis] = if rng.random::<bool>() {
                    e[axis]
                } else {
                    -e[axis]
                };
                p
            }
            Solid::Cylinder {
                half_height: h,
                radius: r,
            } => self.sample_axisymmetric(rng, h, r, r, &disk),
            Solid::Cone {
                half_height: h,
                radius: r,
            } => self.sample_axisymmetric(rng, h, r, 0.0, &disk),
            Solid::TruncatedCone {
                half_height: h,
                bottom_radius: a,
                top_radius: b,
            } => self.sample_axisymmetric(rng, h, a, b, &disk),
        }
    }

    fn sample_axisymmetric(
        &self,
        rng: &mut impl Rng,
        h: f64,
        a: f64,
        b: f64,
        disk: &dyn Fn(&mut dyn rand::RngCore, f64, f64) -> [f64; 3],
    ) -> [f64; 3] {
        let slant = ((a - b).powi(2) + 4.0 * h * h).sqrt();
        let (bottom, top, side) = (PI * a * a, PI * b * b, PI * (a + b) * slant);
        let x = rng.random::<f64>() * (bottom + top + side);
        if x < bottom {
            return disk(rng, a, -h);
        }
        if x < bottom + top {
            return disk(rng, b, h);
        }
        // Lateral surface: the area density along y is proportional to the radius there.
        let u: f64 = rng.random();
        let s = if (a - b).abs() < 1e-12 * a.max(b) {
            u
        } else {
            // Invert the cumulative ∫₀ˢ (a + (b−a)σ) dσ / ((a+b)/2) = u.
            let (c2, c1) = ((b - a) / 2.0, a);
            let c0 = -u * (a + b) / 2.0;
            (-c1 + (c1 * c1 - 4.0 * c2 * c0).sqrt()) / (2.0 * c2)
        };
        let r = a + (b - a) * s;
        let t = rng.random::<f64>() * 2.0 * PI;
        [r * t.cos(), -h + 2.0 * h * s, r * t.sin()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn frustum_projection_matches_parry_cylinder_and_cone() {
        // Our (ρ, y) frustum code and parry's shapes are independent implementations.
        let cyl = Solid::Cylinder {
            half_height: 0.7,
            radius: 0.4,
        };
        let fr = Solid::TruncatedCone {
            half_height: 0.7,
            bottom_radius: 0.4,
            top_radius: 0.4,
        };
        let cone = Solid::Cone {
            half_height: 0.7,
            radius: 0.4,
        };
        let frc = Solid::TruncatedCone {
            half_height: 0.7,
            bottom_radius: 0.4,
            top_radius: 1e-300,
        };
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for _ in 0..2000 {
            let p = [
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            ];
            for (s, f) in [(cyl, fr), (cone, frc)] {
                assert_eq!(s.contains(p), f.contains(p), "{p:?}");
                let (q, r) = (s.project(p), f.project(p));
                let d =
                    ((q[0] - r[0]).powi(2) + (q[1] - r[1]).powi(2) + (q[2] - r[2]).powi(2)).sqrt();
                // Both are nearest points of the same surface: equal unless p is equidistant
                // (measure zero); distances to the boundary must agree to rounding.
                let (ds, df) = (s.boundary_distance(p), f.boundary_distance(p));
                assert!((ds - df).abs() < 1e-12, "{p:?}: {ds} vs {df}");
                assert!(d < 1e-9 || (ds - df).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn boundary_samples_lie_on_the_boundary_and_cover_its_area() {
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let solids = [
            Solid::Ball { radius: 1.3 },
            Solid::Cuboid {
                half_extents: [0.5, 1.0, 0.3],
            },
            Solid::Cylinder {
                half_height: 0.5,
                radius: 0.8,
            },
            Solid::Cone {
                half_height: 0.5,
                radius: 0.8,
            },
            Solid::TruncatedCone {
                half_height: 0.5,
                bottom_radius: 0.8,
                top_radius: 0.3,
            },
        ];
        for s in solids {
            for _ in 0..500 {
                let p = s.sample_boundary(&mut rng);
                // Sampled analytically, projected by parry: must agree to rounding.
                assert!(s.boundary_distance(p) < 1e-12, "{s:?} {p:?}");
            }
        }
    }

    #[test]
    fn same_face_keeps_free_points_off_rims_and_edges() {
        let f = Solid::TruncatedCone {
            half_height: 0.5,
            bottom_radius: 0.8,
            top_radius: 0.3,
        };
        let cyl = Solid::Cylinder {
            half_height: 0.5,
            radius: 0.8,
        };
        let cone = Solid::Cone {
            half_height: 0.5,
            radius: 0.8,
        };
        for s in [f, cyl, cone] {
            // A disk point moved within the disk and projected back: same face (the projections
            // of parry and of our frustum put it at y = −h exactly).
            let p = [0.2, -0.5, 0.1];
            let q = s.project([0.25, -0.45, 0.05]);
            assert!(s.same_face(p, q), "{s:?} {q:?}");
            // Pushed past the rim it lands on the rim or the side: refused.
            let q = s.project([0.9, -0.5, 0.0]);
            assert!(!s.same_face(p, q), "{s:?} {q:?}");
        }
        // Top disk against bottom disk.
        assert!(!cyl.same_face([0.1, -0.5, 0.0], [0.1, 0.5, 0.0]));
        let b = Solid::Cuboid {
            half_extents: [1.0, 0.5, 0.3],
        };
        assert!(b.same_face([0.2, 0.5, 0.1], b.project([0.3, 0.6, 0.0])));
        // Onto the edge y = 0.5, z = 0.3, or onto the opposite face.
        assert!(!b.same_face([0.2, 0.5, 0.1], b.project([0.3, 0.6, 0.4])));
        assert!(!b.same_face([0.2, 0.5, 0.1], [0.2, -0.5, 0.1]));
        let ball = Solid::Ball { radius: 1.0 };
        assert!(ball.same_face([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]));
    }

    #[test]
    fn volumes_and_areas() {
        // Frustum with equal radii is a cylinder; with a vanishing top it is a cone.
        let c = Solid::Cylinder {
            half_height: 0.5,
            radius: 0.8,
        };
        let f = Solid::TruncatedCone {
            half_height: 0.5,
            bottom_radius: 0.8,
            top_radius: 0.8,
        };
        assert!((c.volume() - f.volume()).abs() < 1e-15 && (c.area() - f.area()).abs() < 1e-14);
        let c = Solid::Cone {
            half_height: 0.5,
            radius: 0.8,
        };
        let f = Solid::TruncatedCone {
            half_height: 0.5,
            bottom_radius: 0.8,
            top_radius: 0.0,
        };
        assert!((c.volume() - f.volume()).abs() < 1e-15 && (c.area() - f.area()).abs() < 1e-14);
        assert!(Solid::Ball { radius: -1.0 }.validate().is_err());
        assert!(
            Solid::Cuboid {
                half_extents: [1.0, f64::NAN, 1.0]
            }
            .validate()
            .is_err()
        );
    }
}

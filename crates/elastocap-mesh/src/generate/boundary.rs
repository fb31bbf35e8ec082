//! Stage 1, boundary points: fixed points on sharp features (corners, edges, rims) and rings
//! on the lateral surfaces of axisymmetric solids, then dart throwing of uniform samples on the
//! rest and a few repulsion sweeps, each followed by projection back onto the true boundary.

use super::buckets::Grid;
use crate::Solid;
use crate::vec3::{dist2, norm, sub};
use rand_chacha::ChaCha8Rng;

/// The boundary points and what placing them did.
pub(super) struct Boundary {
    /// Fixed feature points first, then the relaxed free points.
    pub(super) points: Vec<[f64; 3]>,
    /// How many of `points` are fixed feature points.
    pub(super) fixed: usize,
    /// Free points dropped for sliding next to a feature point.
    pub(super) dropped: usize,
}

/// Boundary points: fixed feature points first, then relaxed free points.
pub(super) fn boundary_points(
    solid: &Solid,
    h: f64,
    sweeps: usize,
    rng: &mut ChaCha8Rng,
) -> Boundary {
    let mut pts = solid.feature_points(h, rng);
    let nf = pts.len();
    // Hexagonal packing at spacing h has √3/2·h² of area per point.
    let target = (solid.free_area() / (0.75f64.sqrt() * h * h)).round() as usize;
    // Feature points on the edge of the free area take part of it: a quarter each on the
    // cuboid's edges and corners, half on a rim, all of a disk centre.
    let taken: f64 = pts.iter().map(|&p| solid.free_area_share(p)).sum();
    let target = (target as f64 - taken).round().max(4.0) as usize;
    let half = solid.half_box();
    let r_min = 0.75 * h;
    let mut grid = Grid::new(half, h);
    for (i, &p) in pts.iter().enumerate() {
        grid.insert(i, p);
    }
    // Dart throwing: uniform samples kept when no kept point is nearer than r_min.
    let mut misses = 0;
    while pts.len() < nf + target && misses < 50 * target {
        let p = solid.sample_free(rng);
        let mut ok = true;
        grid.near(p, |j| ok &= dist2(p, pts[j]) >= r_min * r_min);
        if ok {
            grid.insert(pts.len(), p);
            pts.push(p);
            misses = 0;
        } else {
            misses += 1;
        }
    }
    // Repulsion within 1.2 h, then back onto the boundary.
    let cutoff = 1.2 * h;
    for _ in 0..sweeps {
        let mut grid = Grid::new(half, cutoff);
        for (i, &p) in pts.iter().enumerate() {
            grid.insert(i, p);
        }
        let mut moved = pts.clone();
        for i in nf..pts.len() {
            let p = pts[i];
            let mut f = [0.0; 3];
            grid.near(p, |j| {
                if j == i {
                    return;
                }
                let d = sub(p, pts[j]);
                let l = norm(d);
                if l < cutoff && l > 0.0 {
                    let s = (cutoff - l) / l;
                    for k in 0..3 {
                        f[k] += s * d[k];
                    }
                }
            });
            let q = [p[0] + 0.15 * f[0], p[1] + 0.15 * f[1], p[2] + 0.15 * f[2]];
            moved[i] = solid.project(q);
        }
        pts = moved;
    }
    // Free points that slid onto a feature next to a fixed point would make slivers.
    let mut grid = Grid::new(half, h);
    let mut kept = Vec::with_capacity(pts.len());
    for (i, &p) in pts.iter().enumerate() {
        let mut ok = true;
        grid.near(p, |j| ok &= dist2(p, kept[j]) >= (0.5 * h) * (0.5 * h));
        if ok || i < nf {
            grid.insert(kept.len(), p);
            kept.push(p);
        }
    }
    Boundary {
        dropped: pts.len() - kept.len(),
        points: kept,
        fixed: nf,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn boundary_points_lie_on_the_surface_at_the_hexagonal_density() {
        let h = 0.25;
        for solid in [
            Solid::Ball { radius: 1.0 },
            Solid::Cuboid {
                half_extents: [0.6, 0.4, 0.3],
            },
            Solid::Cylinder {
                half_height: 0.7,
                radius: 0.6,
            },
        ] {
            let mut rng = ChaCha8Rng::seed_from_u64(3);
            let b = boundary_points(&solid, h, 30, &mut rng);
            // A sphere has no sharp features; a box has corners and edges, a cylinder rims.
            assert_eq!(
                b.fixed == 0,
                matches!(solid, Solid::Ball { .. }),
                "{solid:?}"
            );
            let n = b.points.len() as f64;
            // Hexagonal packing: √3/2·h² of area per point, within 15 %.
            let hex = solid.area() / (0.75f64.sqrt() * h * h);
            assert!((n / hex - 1.0).abs() < 0.15, "{solid:?}: {n} vs {hex}");
            for (i, &p) in b.points.iter().enumerate() {
                assert!(solid.boundary_distance(p) < 1e-12, "{solid:?}");
                // Free points keep half a spacing from every point kept before them.
                if i >= b.fixed {
                    let nearest = b.points[..i]
                        .iter()
                        .map(|&q| dist2(p, q))
                        .fold(f64::INFINITY, f64::min);
                    assert!(nearest >= 0.25 * h * h, "{solid:?}: {nearest}");
                }
            }
        }
    }
}

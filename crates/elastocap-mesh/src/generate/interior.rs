//! Stage 2, interior points: Bridson's Poisson-disk sampling seeded from the boundary points,
//! keeping away from the boundary, then optimal-Delaunay-triangulation (ODT) smoothing: each
//! interior point moves to the volume-weighted mean of its cells' circumcentres,
//! re-triangulating after every sweep.

use super::buckets::Grid;
use super::{BOUNDARY_GAP, POISSON_RADIUS, VOLUME_PER_VERTEX};
use crate::delaunay::delaunay;
use crate::vec3::{cross, dist2, dot, norm, sub};
use crate::{Error, Solid};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Bridson's Poisson-disk sampling of the interior, seeded from the boundary points.
pub(super) fn interior_points(
    solid: &Solid,
    h: f64,
    pts: &mut Vec<[f64; 3]>,
    rng: &mut ChaCha8Rng,
) {
    let r = POISSON_RADIUS * h;
    let gap = BOUNDARY_GAP * h;
    let half = solid.half_box();
    let mut grid = Grid::new(half, r);
    for (i, &p) in pts.iter().enumerate() {
        grid.insert(i, p);
    }
    let target = (solid.volume() / (VOLUME_PER_VERTEX * h.powi(3))) as usize + 1;
    let mut active: Vec<usize> = (0..pts.len()).collect();
    // One seed deep inside in case the boundary's annuli miss the interior (small bodies).
    let centre = [0.0, 0.0, 0.0];
    if solid.contains(centre) && solid.boundary_distance(centre) >= gap {
        let mut ok = true;
        grid.near(centre, |j| ok &= dist2(centre, pts[j]) >= r * r);
        if ok {
            grid.insert(pts.len(), centre);
            active.push(pts.len());
            pts.push(centre);
        }
    }
    let start = pts.len();
    while let Some(k) = (!active.is_empty()).then(|| rng.random_range(0..active.len())) {
        let c = pts[active[k]];
        let mut found = false;
        for _ in 0..24 {
            // Uniform in the shell r..2r.
            let (u, z, t): (f64, f64, f64) = (
                rng.random(),
                rng.random_range(-1.0..1.0),
                rng.random_range(0.0..std::f64::consts::TAU),
            );
            let rad = r * (1.0 + 7.0 * u).cbrt();
            let s = (1.0 - z * z).sqrt();
            let q = [
                c[0] + rad * s * t.cos(),
                c[1] + rad * s * t.sin(),
                c[2] + rad * z,
            ];
            if !solid.contains(q) || solid.boundary_distance(q) < gap {
                continue;
            }
            let mut ok = true;
            grid.near(q, |j| ok &= dist2(q, pts[j]) >= r * r);
            if ok {
                grid.insert(pts.len(), q);
                active.push(pts.len());
                pts.push(q);
                found = true;
                break;
            }
        }
        if !found {
            active.swap_remove(k);
        }
        if pts.len() - start > 4 * target + 16 {
            break;
        }
    }
}

/// Whether an interior point may move to `p`: inside, and half the boundary gap away from the
/// boundary.
pub(super) fn movable(solid: &Solid, p: [f64; 3], h: f64) -> bool {
    solid.contains(p) && solid.boundary_distance(p) >= 0.5 * BOUNDARY_GAP * h
}

/// `sweeps` ODT sweeps over the interior points `pts[ns..]`; returns the moves made.
pub(super) fn smooth(
    solid: &Solid,
    h: f64,
    pts: &mut [[f64; 3]],
    ns: usize,
    sweeps: usize,
) -> Result<usize, Error> {
    let mut moves = 0;
    for _ in 0..sweeps {
        let tets = delaunay(pts)?;
        let mut acc = vec![[0.0f64; 4]; pts.len()];
        for t in &tets {
            let p = t.map(|i| pts[i]);
            let (c, v) = circumcentre_volume(p);
            for &i in t {
                if i >= ns {
                    for k in 0..3 {
                        acc[i][k] += v * c[k];
                    }
                    acc[i][3] += v;
                }
            }
        }
        for i in ns..pts.len() {
            if acc[i][3] <= 0.0 {
                continue;
            }
            let q = [
                acc[i][0] / acc[i][3],
                acc[i][1] / acc[i][3],
                acc[i][2] / acc[i][3],
            ];
            if norm(sub(q, pts[i])) < 0.5 * h && movable(solid, q, h) {
                pts[i] = q;
                moves += 1;
            }
        }
    }
    Ok(moves)
}

/// Centre of the circumsphere and volume of a tetrahedron.
fn circumcentre_volume(p: [[f64; 3]; 4]) -> ([f64; 3], f64) {
    let (a, b, c) = (sub(p[1], p[0]), sub(p[2], p[0]), sub(p[3], p[0]));
    let bc = cross(b, c);
    let six_v = dot(a, bc);
    let (ca, ab) = (cross(c, a), cross(a, b));
    let (la, lb, lc) = (dot(a, a), dot(b, b), dot(c, c));
    let mut o = [0.0; 3];
    for k in 0..3 {
        o[k] = p[0][k] + (la * bc[k] + lb * ca[k] + lc * ab[k]) / (2.0 * six_v);
    }
    (o, six_v / 6.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn interior_points_are_a_poisson_disk_sample_away_from_the_boundary() {
        let solid = Solid::Ball { radius: 1.0 };
        let h = 0.3;
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut pts = super::super::boundary::boundary_points(&solid, h, 10, &mut rng).points;
        let ns = pts.len();
        interior_points(&solid, h, &mut pts, &mut rng);
        let r2 = (POISSON_RADIUS * h).powi(2);
        for i in ns..pts.len() {
            assert!(solid.contains(pts[i]));
            assert!(solid.boundary_distance(pts[i]) >= BOUNDARY_GAP * h);
            for j in 0..i {
                assert!(dist2(pts[i], pts[j]) >= r2, "{i} {j}");
            }
        }
        // About one point per 0.65a³ of the inner ball of radius 1 − 0.32a, within 25 %.
        let inner = 4.0 / 3.0 * std::f64::consts::PI * (1.0 - 0.32 * h).powi(3);
        let want = inner / (VOLUME_PER_VERTEX * h.powi(3));
        let got = (pts.len() - ns) as f64;
        assert!((got / want - 1.0).abs() < 0.25, "{got} vs {want}");
        // Smoothing moves interior points only, and only to movable positions.
        let before = pts.clone();
        let moves = smooth(&solid, h, &mut pts, ns, 3).unwrap();
        assert!(moves > 0 && moves <= 3 * (pts.len() - ns));
        assert_eq!(pts[..ns], before[..ns]);
        for &p in &pts[ns..] {
            assert!(movable(&solid, p, h) || before.contains(&p));
        }
    }

    #[test]
    fn circumcentre_is_equidistant_and_volume_is_signed() {
        // The corner tetrahedron of the unit cube: circumcentre (½, ½, ½), volume 1/6.
        let p = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        let (c, v) = circumcentre_volume(p);
        assert_eq!(c, [0.5, 0.5, 0.5]);
        assert!((v - 1.0 / 6.0).abs() < 1e-16);
        let (_, v) = circumcentre_volume([p[1], p[0], p[2], p[3]]);
        assert!((v + 1.0 / 6.0).abs() < 1e-16);
    }
}

//! Stage 4, sliver removal: cells with a dihedral angle outside the targets of
//! [`MeshOptions`] get one vertex moved and the points re-triangulated, round after round,
//! keeping the best configuration seen; then a polish with the connectivity fixed.

use super::MeshOptions;
use super::interior::movable;
use super::triangulate::triangulate;
use crate::quality::{SLIVER_DIHEDRAL_DEG, dihedral_extremes};
use crate::vec3::{cross, norm, sub};
use crate::{Error, Solid};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// What sliver removal did, and the mesh it left.
pub(super) struct Slivers {
    /// The vertices (boundary ones first, as given).
    pub(super) points: Vec<[f64; 3]>,
    /// The cells.
    pub(super) tets: Vec<[usize; 4]>,
    /// Cells outside the dihedral targets before the first round.
    pub(super) before: usize,
    /// Re-triangulating rounds run.
    pub(super) rounds: usize,
    /// Flat boundary cells peeled in the configuration kept.
    pub(super) peeled: usize,
    /// Vertex moves of the polish.
    pub(super) polish_moves: usize,
    /// Cells still outside the targets.
    pub(super) off_target: usize,
}

/// Sliver removal on the Delaunay cells `tets` (with `peeled` flat cells already peeled) of
/// `pts`, whose first `ns` are boundary points and first `n_fixed` of those fixed feature
/// points.
pub(super) fn remove_slivers(
    solid: &Solid,
    mut pts: Vec<[f64; 3]>,
    (mut tets, mut peeled): (Vec<[usize; 4]>, usize),
    (ns, n_fixed): (usize, usize),
    h: f64,
    opts: &MeshOptions,
    rng: &mut ChaCha8Rng,
) -> Result<Slivers, Error> {
    let worst = |pts: &[[f64; 3]], tets: &[[usize; 4]]| {
        let mut w = vec![f64::INFINITY; pts.len()];
        let mut bad = Vec::new();
        let mut slivers = 0;
        for t in tets {
            let (lo, hi) = dihedral_extremes(t.map(|i| pts[i]));
            let d = (lo.to_degrees() / opts.target_min_dihedral_deg)
                .min((180.0 - hi.to_degrees()) / (180.0 - opts.target_max_dihedral_deg));
            for &i in t {
                w[i] = w[i].min(d);
            }
            if d < 1.0 {
                bad.push(*t);
            }
            if lo.to_degrees() < SLIVER_DIHEDRAL_DEG {
                slivers += 1;
            }
        }
        let score = w.iter().copied().fold(f64::INFINITY, f64::min);
        (w, bad, (slivers, score))
    };
    // Better configuration: fewer slivers, then a better worst cell.
    let better = |a: (usize, f64), b: (usize, f64)| a.0 < b.0 || (a.0 == b.0 && a.1 > b.1);
    let (mut w, mut bad, mut key) = worst(&pts, &tets);
    let slivers_before = bad.len();
    let mut best = (pts.clone(), tets.clone(), peeled, key, bad.len());
    let mut rounds = 0;
    // Stochastic search with one triangulation per round: one interior vertex of each cell
    // outside the targets gets a random displacement from its base position; a displacement
    // that made the worst cell around the vertex worse is dropped (and another tried) next
    // round. The best configuration seen is kept, since moves also change cells around.
    let mut base: Vec<Option<([f64; 3], f64)>> = vec![None; pts.len()];
    for _ in 0..opts.sliver_rounds {
        for i in 0..pts.len() {
            if let Some((b, wb)) = base[i] {
                if w[i] < wb {
                    pts[i] = b;
                }
                base[i] = None;
            }
        }
        // (vertex, unit normal of the opposite face pointing at it)
        let mut chosen: Vec<(usize, [f64; 3])> = bad
            .iter()
            .filter_map(|t| {
                // Interior vertices first; a cell of boundary points only moves a free one.
                let mut inner: Vec<usize> = (0..4).filter(|&k| t[k] >= ns).collect();
                if inner.is_empty() {
                    inner = (0..4).filter(|&k| t[k] >= n_fixed).collect();
                }
                if inner.is_empty() {
                    inner = (0..4).collect();
                }
                if inner.is_empty() {
                    return None;
                }
                let k = inner[rng.random_range(0..inner.len())];
                let f = crate::mesh::FACES[k].map(|j| pts[t[j]]);
                let n = cross(sub(f[1], f[0]), sub(f[2], f[0]));
                let l = norm(n);
                // Outward normal of face k points away from vertex k: flip it.
                Some((t[k], [-n[0] / l, -n[1] / l, -n[2] / l]))
            })
            .collect();
        chosen.sort_unstable_by_key(|c| c.0);
        chosen.dedup_by_key(|c| c.0);
        if chosen.is_empty() {
            break;
        }
        rounds += 1;
        for &(i, n) in &chosen {
            if i < n_fixed {
                if let Some(q) = solid.slide_feature(pts[i], h, rng) {
                    base[i] = Some((pts[i], w[i]));
                    pts[i] = q;
                }
                continue;
            }
            if i < ns {
                // A free boundary point slides along the boundary.
                for _ in 0..8 {
                    let d = [
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                    ];
                    let q = solid.project([
                        pts[i][0] + 0.25 * h * d[0],
                        pts[i][1] + 0.25 * h * d[1],
                        pts[i][2] + 0.25 * h * d[2],
                    ]);
                    if norm(sub(q, pts[i])) < 0.3 * h && solid.same_face(pts[i], q) {
                        base[i] = Some((pts[i], w[i]));
                        pts[i] = q;
                        break;
                    }
                }
                continue;
            }
            for attempt in 0..8 {
                // First lift the vertex off the opposite face (a flat cell gains height), then
                // fall back to random displacements.
                let d: [f64; 3] = if attempt == 0 {
                    let s = 0.1 + 0.1 * rng.random::<f64>();
                    [
                        s * n[0] + 0.05 * rng.random_range(-1.0..1.0),
                        s * n[1] + 0.05 * rng.random_range(-1.0..1.0),
                        s * n[2] + 0.05 * rng.random_range(-1.0..1.0),
                    ]
                } else {
                    [
                        0.2 * rng.random_range(-1.0..1.0),
                        0.2 * rng.random_range(-1.0..1.0),
                        0.2 * rng.random_range(-1.0..1.0),
                    ]
                };
                let q = [
                    pts[i][0] + h * d[0],
                    pts[i][1] + h * d[1],
                    pts[i][2] + h * d[2],
                ];
                if movable(solid, q, h) {
                    base[i] = Some((pts[i], w[i]));
                    pts[i] = q;
                    break;
                }
            }
        }
        (tets, peeled) = triangulate(&pts, ns)?;
        (w, bad, key) = worst(&pts, &tets);
        if better(key, best.3) {
            best = (pts.clone(), tets.clone(), peeled, key, bad.len());
        }
        if bad.is_empty() {
            break;
        }
    }
    let (mut pts, tets, peeled, _, _) = best;
    let polish_moves = polish(solid, &mut pts, &tets, (ns, n_fixed), h, opts, rng);
    let score = |t: &[usize; 4]| cell_score(t.map(|i| pts[i]), opts);
    let off_target = tets.iter().filter(|t| score(t) < 1.0).count();
    Ok(Slivers {
        points: pts,
        tets,
        before: slivers_before,
        rounds,
        peeled,
        polish_moves,
        off_target,
    })
}

/// How far a cell is inside the dihedral targets of `opts`: min(θ_min/target_min,
/// (180° − θ_max)/(180° − target_max)), ≥ 1 on target; −∞ for a cell that is not positively
/// oriented (exact sign).
fn cell_score(p: [[f64; 3]; 4], opts: &MeshOptions) -> f64 {
    if crate::predicates::orient(&p[0], &p[1], &p[2], &p[3]) <= 0.0 {
        return f64::NEG_INFINITY;
    }
    let (lo, hi) = dihedral_extremes(p);
    (lo.to_degrees() / opts.target_min_dihedral_deg)
        .min((180.0 - hi.to_degrees()) / (180.0 - opts.target_max_dihedral_deg))
}

/// Final sliver removal with the connectivity kept: every vertex of a cell outside the
/// dihedral targets tries a few positions (lifted off the opposite face of that cell, or at
/// random; free boundary points projected back onto their face, rim and ring points turned
/// about the axis on their circle; corners, apex and disk centres stay) and takes the one that
/// most improves the worst cell around it. Moves only ever raise the worst score of the cells
/// they touch and keep every cell positively oriented, so the mesh stays valid and the boundary
/// points stay on the true surface. Returns the number of moves.
///
/// The re-triangulating rounds before cannot finish this near the rims and disks of
/// axisymmetric solids: there the Delaunay connectivity of points on circles and planes is
/// degenerate, and each re-triangulation undoes part of what a move gained.
fn polish(
    solid: &Solid,
    pts: &mut [[f64; 3]],
    tets: &[[usize; 4]],
    (ns, n_fixed): (usize, usize),
    h: f64,
    opts: &MeshOptions,
    rng: &mut ChaCha8Rng,
) -> usize {
    let mut star: Vec<Vec<u32>> = vec![Vec::new(); pts.len()];
    for (ti, t) in tets.iter().enumerate() {
        for &i in t {
            star[i].push(ti as u32);
        }
    }
    let star_score = |pts: &[[f64; 3]], v: usize| {
        star[v]
            .iter()
            .map(|&ti| cell_score(tets[ti as usize].map(|i| pts[i]), opts))
            .fold(f64::INFINITY, f64::min)
    };
    let mut moves = 0;
    for _ in 0..opts.polish_passes {
        let mut bad: Vec<(f64, usize)> = tets
            .iter()
            .enumerate()
            .map(|(ti, t)| (cell_score(t.map(|i| pts[i]), opts), ti))
            .filter(|&(s, _)| s < 1.0)
            .collect();
        if bad.is_empty() {
            break;
        }
        bad.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut moved_any = false;
        for &(_, ti) in &bad {
            let t = tets[ti];
            for k in 0..4 {
                let v = t[k];
                if cell_score(t.map(|i| pts[i]), opts) >= 1.0 {
                    break;
                }
                let p0 = pts[v];
                let f = crate::mesh::FACES[k].map(|j| pts[t[j]]);
                let n = cross(sub(f[1], f[0]), sub(f[2], f[0]));
                let l = norm(n);
                // Outward normal of face k points away from vertex k: flip it.
                let lift = [-n[0] / l, -n[1] / l, -n[2] / l];
                let mut best = (star_score(pts, v), p0);
                for c in 0..12 {
                    let q = if v < n_fixed {
                        match solid.slide_feature(p0, h, rng) {
                            Some(q) => q,
                            None => break,
                        }
                    } else {
                        let s = 0.2 * h * 0.5f64.powi(c % 4);
                        let d: [f64; 3] = if c < 4 {
                            lift
                        } else {
                            let u = [0, 1, 2].map(|_| rng.random_range(-1.0..1.0));
                            let lu = norm(u).max(1e-3);
                            u.map(|x| x / lu)
                        };
                        let q = [0, 1, 2].map(|j| p0[j] + s * d[j]);
                        if v < ns {
                            let q = solid.project(q);
                            if !solid.same_face(p0, q) {
                                continue;
                            }
                            q
                        } else if solid.contains(q) {
                            q
                        } else {
                            continue;
                        }
                    };
                    pts[v] = q;
                    let s = star_score(pts, v);
                    if s > best.0 {
                        best = (s, q);
                    }
                }
                pts[v] = best.1;
                if best.1 != p0 {
                    moves += 1;
                    moved_any = true;
                }
            }
        }
        if !moved_any {
            break;
        }
    }
    moves
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cell_scores_measure_the_distance_to_the_targets() {
        let opts = MeshOptions::default();
        // The regular tetrahedron: every dihedral angle arccos(1/3) = 70.53°, score
        // min(70.53/15, 109.47/25) = 4.379.
        let s = 8f64.sqrt() / 3.0;
        let reg = [
            [0.0, 0.0, 1.0],
            [s, 0.0, -1.0 / 3.0],
            [-s / 2.0, -(2.0f64 / 3.0).sqrt(), -1.0 / 3.0],
            [-s / 2.0, (2.0f64 / 3.0).sqrt(), -1.0 / 3.0],
        ];
        let theta = (1.0f64 / 3.0).acos().to_degrees();
        let want = (theta / 15.0).min((180.0 - theta) / 25.0);
        assert!((cell_score(reg, &opts) - want).abs() < 1e-12);
        // Inverted: −∞; nearly flat: below 1.
        assert_eq!(
            cell_score([reg[1], reg[0], reg[2], reg[3]], &opts),
            f64::NEG_INFINITY
        );
        let flat = [reg[0], reg[1], reg[2], [0.0, 0.0, 0.95]];
        assert!(cell_score(flat, &opts) < 1.0);
    }
}

//! Bowyer–Watson Delaunay tetrahedralisation with exact predicates.
//!
//! Points are inserted in a spatially coherent (Morton) order into a huge enclosing tetrahedron;
//! each point is located by a stochastic visibility walk from the last created cell, and the
//! cavity of cells whose circumsphere contains it (with the symbolic tie-break of
//! [`crate::predicates`]) is re-triangulated as a star around it. The cells touching the four
//! enclosing vertices are dropped at the end, leaving the Delaunay tetrahedralisation of the
//! convex hull of the input.

use crate::Error;
use crate::predicates::{in_sphere_sos, orient};

const NONE: u32 = u32::MAX;

/// A face of the cavity's boundary: the cavity cell's vertices, the face (opposite `k`), the
/// cell outside and which of its faces it is. Copied out before cells are overwritten.
struct Face {
    v: [u32; 4],
    k: usize,
    outer: u32,
    outer_face: usize,
}

/// How far the enclosing vertices are, in bounding radii. Far enough that a hull face's
/// circumsphere through an enclosing vertex bulges inside the hull by at most ~r²/(2·FAR·R), far
/// below any point's depth below a hull face for meshes of spacing ≥ 1e-6·R. (At 1e4 the
/// degenerate-set proptest found a flat 4-point hull, depth 1e-5, whose one cell was lost; the
/// predicates are exact, so the larger distance costs no accuracy, and every generated mesh is
/// bit for bit the same, as `tests/it/pinned.rs` checks.)
const FAR: f64 = 1.0e6;

struct Tri {
    pts: Vec<[f64; 3]>,
    v: Vec<[u32; 4]>,
    n: Vec<[u32; 4]>,
    alive: Vec<bool>,
    /// `p + 1` when the cell was found not in conflict with point `p`: a cell next to several
    /// cavity cells is tested once.
    tested: Vec<u32>,
    free: Vec<u32>,
    rng: u64,
}

/// Unmatched faces of new cells around the inserted point, keyed by their edge on the cavity
/// boundary: a small open-addressing table, cleared by its list of used slots.
struct Links {
    slots: Vec<((u32, u32), u32, usize)>,
    used: Vec<usize>,
    open: usize,
}

impl Default for Links {
    fn default() -> Self {
        Links {
            slots: vec![((NONE, NONE), 0, 0); 1024],
            used: Vec::new(),
            open: 0,
        }
    }
}

impl Links {
    fn clear(&mut self) {
        for &u in &self.used {
            self.slots[u].0 = (NONE, NONE);
        }
        self.used.clear();
        self.open = 0;
    }

    /// Returns the cell waiting for `key` (removing it), or stores `(id, j)` under `key`.
    fn take_or_put(&mut self, key: (u32, u32), id: u32, j: usize) -> Option<(u32, usize)> {
        if 2 * (self.used.len() + 1) > self.slots.len() {
            // Rare huge cavity: grow and re-insert the open entries.
            let old: Vec<_> = self
                .used
                .iter()
                .map(|&u| self.slots[u])
                .filter(|s| s.0.0 != NONE)
                .collect();
            let n = 2 * self.slots.len();
            self.slots = vec![((NONE, NONE), 0, 0); n];
            self.used.clear();
            self.open = 0;
            for (k, i, jj) in old {
                self.take_or_put(k, i, jj);
            }
        }
        let mask = self.slots.len() - 1;
        let mut h = ((key.0 as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
            ^ (key.1 as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F)) as usize;
        loop {
            h &= mask;
            let s = self.slots[h];
            if s.0 == key {
                // Tombstone: keep the probe chain intact.
                self.slots[h].0 = (NONE, NONE - 1);
                self.open -= 1;
                return Some((s.1, s.2));
            }
            if s.0.0 == NONE && s.0.1 == NONE {
                self.slots[h] = (key, id, j);
                self.used.push(h);
                self.open += 1;
                return None;
            }
            h += 1;
        }
    }
}

/// The Delaunay tetrahedralisation of `points` (indices into `points`, positively oriented).
///
/// Unique even for co-spherical and coplanar points (symbolic perturbation ordered by the points'
/// lexicographic order), so it does not depend on the order of `points`.
///
/// Errors: fewer than 4 points, non-finite coordinates, duplicate points or all points coplanar.
///
/// ```
/// // The 8 corners of the unit cube (co-spherical) and its centre: the cells fill the cube.
/// let mut p: Vec<[f64; 3]> =
///     (0..8).map(|c| [(c & 1) as f64, ((c >> 1) & 1) as f64, ((c >> 2) & 1) as f64]).collect();
/// p.push([0.5, 0.5, 0.5]);
/// let tets = elastocap_mesh::delaunay(&p).unwrap();
/// let mesh = elastocap_mesh::TetMesh::new(p, tets).unwrap();
/// assert!((mesh.volume() - 1.0).abs() < 1e-15);
/// ```
pub fn delaunay(points: &[[f64; 3]]) -> Result<Vec<[usize; 4]>, Error> {
    delaunay_ordered(points, None)
}

/// [`delaunay`] with an explicit insertion order (tests: the result must not depend on it).
fn delaunay_ordered(
    points: &[[f64; 3]],
    order: Option<&[usize]>,
) -> Result<Vec<[usize; 4]>, Error> {
    let n = points.len();
    if n < 4 {
        return Err(Error::Degenerate {
            what: format!("{n} points cannot span a tetrahedron"),
        });
    }
    if let Some(i) = points.iter().position(|p| p.iter().any(|x| !x.is_finite())) {
        return Err(Error::Degenerate {
            what: format!("point {i} has a non-finite coordinate"),
        });
    }
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let centre = [
        0.5 * (lo[0] + hi[0]),
        0.5 * (lo[1] + hi[1]),
        0.5 * (lo[2] + hi[2]),
    ];
    let radius =
        0.5 * ((hi[0] - lo[0]).powi(2) + (hi[1] - lo[1]).powi(2) + (hi[2] - lo[2]).powi(2)).sqrt();
    let radius = radius.max(f64::MIN_POSITIVE);
    let l = FAR * radius;
    let mut pts = points.to_vec();
    // A regular-ish tetrahedron around the centre, right-handed.
    let sv = [[l, l, l], [l, -l, -l], [-l, l, -l], [-l, -l, l]];
    for s in sv {
        pts.push([centre[0] + s[0], centre[1] + s[1], centre[2] + s[2]]);
    }
    let mut first = [n as u32, n as u32 + 1, n as u32 + 2, n as u32 + 3];
    if orient(&pts[n], &pts[n + 1], &pts[n + 2], &pts[n + 3]) < 0.0 {
        first.swap(0, 1);
    }
    let mut t = Tri {
        pts,
        v: vec![first],
        n: vec![[NONE; 4]],
        alive: vec![true],
        tested: vec![0],
        free: Vec::new(),
        rng: 0x9E37_79B9_7F4A_7C15,
    };
    let order = match order {
        Some(o) => o.to_vec(),
        None => morton_order(points, lo, hi),
    };
    let mut last = 0u32;
    let mut cavity = Vec::new();
    let mut boundary: Vec<Face> = Vec::new();
    let mut links = Links::default();
    for &i in &order {
        last = t.insert(i as u32, last, &mut cavity, &mut boundary, &mut links)?;
    }
    let mut out = Vec::with_capacity(t.v.len() / 2);
    for (k, v) in t.v.iter().enumerate() {
        if t.alive[k] && v.iter().all(|&x| (x as usize) < n) {
            out.push([v[0] as usize, v[1] as usize, v[2] as usize, v[3] as usize]);
        }
    }
    if out.is_empty() {
        return Err(Error::Degenerate {
            what: "all points are coplanar".into(),
        });
    }
    Ok(out)
}

/// Points sorted along a Morton (Z-order) curve on a 2^10 grid, so consecutive insertions are
/// close and the walk is short.
fn morton_order(points: &[[f64; 3]], lo: [f64; 3], hi: [f64; 3]) -> Vec<usize> {
    let spread = |x: u64| {
        let mut x = x & 0x3ff;
        x = (x | (x << 16)) & 0x30000ff;
        x = (x | (x << 8)) & 0x300f00f;
        x = (x | (x << 4)) & 0x30c30c3;
        (x | (x << 2)) & 0x9249249
    };
    let key = |p: &[f64; 3]| {
        let mut k = 0u64;
        for d in 0..3 {
            let w = (hi[d] - lo[d]).max(f64::MIN_POSITIVE);
            let q = (((p[d] - lo[d]) / w) * 1023.0).clamp(0.0, 1023.0) as u64;
            k |= spread(q) << d;
        }
        k
    };
    let mut idx: Vec<usize> = (0..points.len()).collect();
    // Cached: the key is computed once per point, not once per comparison.
    idx.sort_by_cached_key(|&i| (key(&points[i]), i));
    idx
}

impl Tri {
    fn next_rand(&mut self) -> u64 {
        // xorshift64: only decides the walk's face order, never the result.
        self.rng ^= self.rng << 13;
        self.rng ^= self.rng >> 7;
        self.rng ^= self.rng << 17;
        self.rng
    }

    fn point(&self, i: u32) -> &[f64; 3] {
        &self.pts[i as usize]
    }

    /// Orientation of cell `c` with vertex `k` replaced by `p`.
    fn orient_replaced(&self, c: u32, k: usize, p: u32) -> f64 {
        let mut v = self.v[c as usize];
        v[k] = p;
        orient(
            self.point(v[0]),
            self.point(v[1]),
            self.point(v[2]),
            self.point(v[3]),
        )
    }

    fn locate(&mut self, p: u32, start: u32) -> Result<u32, Error> {
        let mut c = start;
        let limit = 10 * self.v.len() + 100;
        'walk: for _ in 0..limit {
            let off = (self.next_rand() % 4) as usize;
            for j in 0..4 {
                let k = (off + j) % 4;
                if self.orient_replaced(c, k, p) < 0.0 {
                    let nb = self.n[c as usize][k];
                    if nb == NONE {
                        return Err(Error::Degenerate {
                            what: "point outside the enclosing tetrahedron".into(),
                        });
                    }
                    c = nb;
                    continue 'walk;
                }
            }
            return Ok(c);
        }
        Err(Error::Degenerate {
            what: "point location walk did not terminate".into(),
        })
    }

    fn insert(
        &mut self,
        p: u32,
        start: u32,
        cavity: &mut Vec<u32>,
        boundary: &mut Vec<Face>,
        links: &mut Links,
    ) -> Result<u32, Error> {
        let c0 = self.locate(p, start)?;
        for &w in &self.v[c0 as usize] {
            if self.pts[w as usize] == self.pts[p as usize] {
                return Err(Error::Degenerate {
                    what: format!("points {w} and {p} coincide"),
                });
            }
        }
        cavity.clear();
        boundary.clear();
        cavity.push(c0);
        self.alive[c0 as usize] = false;
        let mut head = 0;
        while head < cavity.len() {
            let c = cavity[head];
            head += 1;
            for k in 0..4 {
                let nb = self.n[c as usize][k];
                if nb == NONE {
                    boundary.push(Face {
                        v: self.v[c as usize],
                        k,
                        outer: NONE,
                        outer_face: 0,
                    });
                    continue;
                }
                if !self.alive[nb as usize] {
                    continue;
                }
                let v = self.v[nb as usize];
                let vi = [v[0] as usize, v[1] as usize, v[2] as usize, v[3] as usize];
                if self.tested[nb as usize] != p + 1 && in_sphere_sos(&self.pts, vi, p as usize) {
                    self.alive[nb as usize] = false;
                    cavity.push(nb);
                } else {
                    self.tested[nb as usize] = p + 1;
                    let outer_face = (0..4).find(|&j| self.n[nb as usize][j] == c).unwrap_or(0);
                    boundary.push(Face {
                        v: self.v[c as usize],
                        k,
                        outer: nb,
                        outer_face,
                    });
                }
            }
        }
        // Star the cavity from p: one new cell per boundary face.
        links.clear();
        let mut reuse = std::mem::take(cavity);
        let mut created = NONE;
        for f in boundary.iter() {
            let (mut v, k, outer) = (f.v, f.k, f.outer);
            v[k] = p;
            let o = orient(
                self.point(v[0]),
                self.point(v[1]),
                self.point(v[2]),
                self.point(v[3]),
            );
            if o <= 0.0 {
                return Err(Error::Degenerate {
                    what: format!("cavity of point {p} is not star-shaped"),
                });
            }
            let id = if let Some(id) = reuse.pop() {
                id
            } else if let Some(id) = self.free.pop() {
                id
            } else {
                self.v.push([0; 4]);
                self.n.push([NONE; 4]);
                self.alive.push(false);
                self.tested.push(0);
                (self.v.len() - 1) as u32
            };
            self.v[id as usize] = v;
            self.n[id as usize] = [NONE; 4];
            self.n[id as usize][k] = outer;
            self.alive[id as usize] = true;
            if outer != NONE {
                self.n[outer as usize][f.outer_face] = id;
            }
            for j in 0..4 {
                if j == k {
                    continue;
                }
                // Face opposite v[j] holds p and the two face vertices other than v[j].
                let mut e = [0u32; 2];
                let mut m = 0;
                for (i, &w) in v.iter().enumerate() {
                    if i != j && i != k {
                        e[m] = w;
                        m += 1;
                    }
                }
                let key = (e[0].min(e[1]), e[0].max(e[1]));
                if let Some((other, oj)) = links.take_or_put(key, id, j) {
                    self.n[id as usize][j] = other;
                    self.n[other as usize][oj] = id;
                }
            }
            created = id;
        }
        if links.open != 0 {
            return Err(Error::Degenerate {
                what: format!("cavity of point {p} is not a ball"),
            });
        }
        self.free.append(&mut reuse);
        *cavity = reuse;
        Ok(created)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use std::collections::HashMap;

    fn vol6(p: &[[f64; 3]], t: &[usize; 4]) -> f64 {
        orient(&p[t[0]], &p[t[1]], &p[t[2]], &p[t[3]])
    }

    /// Checks a triangulation: positive cells, each interior face in two cells with opposite
    /// orientation, and the local Delaunay property (with the same tie-break).
    fn check(p: &[[f64; 3]], tets: &[[usize; 4]]) -> f64 {
        let mut faces: HashMap<[usize; 3], Vec<(usize, usize)>> = HashMap::new();
        let mut vol = 0.0;
        for (ti, t) in tets.iter().enumerate() {
            let v = vol6(p, t);
            assert!(v > 0.0, "cell {ti} has volume {v}");
            vol += v / 6.0;
            for k in 0..4 {
                let mut f = [t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4]];
                f.sort();
                faces.entry(f).or_default().push((ti, t[k]));
            }
        }
        for (f, cells) in &faces {
            assert!(cells.len() <= 2, "face {f:?} in {} cells", cells.len());
            if cells.len() == 2 {
                let (a, opp_b) = (cells[0].0, cells[1].1);
                assert!(
                    !in_sphere_sos(p, tets[a], opp_b),
                    "face {f:?} not locally Delaunay"
                );
            }
        }
        vol
    }

    /// The largest 6 × volume by which a point lies outside a boundary face of the cells (0 when
    /// every point is behind or on every boundary face: the union is the convex hull).
    fn hull_excursion(p: &[[f64; 3]], tets: &[[usize; 4]]) -> f64 {
        let mut faces: HashMap<[usize; 3], Vec<[usize; 3]>> = HashMap::new();
        for &[a, b, c, d] in tets {
            // The faces of a positive cell, each oriented so that the cell lies behind it.
            for f in [[b, c, d], [a, d, c], [a, b, d], [a, c, b]] {
                let mut k = f;
                k.sort();
                faces.entry(k).or_default().push(f);
            }
        }
        let mut worst = 0.0f64;
        for fs in faces.values().filter(|fs| fs.len() == 1) {
            let [a, b, c] = fs[0];
            for q in p {
                worst = worst.max(orient(&p[a], &p[b], &p[c], q));
            }
        }
        worst
    }

    #[test]
    fn random_points_fill_their_hull() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut p: Vec<[f64; 3]> = (0..400)
            .map(|_| [rng.random(), rng.random(), rng.random()])
            .collect();
        // Corners make the hull the unit cube, so the volume is known exactly.
        for c in 0..8 {
            p.push([(c & 1) as f64, ((c >> 1) & 1) as f64, ((c >> 2) & 1) as f64]);
        }
        let t = delaunay(&p).unwrap();
        let vol = check(&p, &t);
        // Sum of 2,000-odd cell volumes of O(1e-3) each: rounding ~1e-13.
        assert!((vol - 1.0).abs() < 1e-12, "volume {vol}");
    }

    #[test]
    fn lattice_points_are_degenerate_but_triangulated() {
        // A 5×5×5 grid: every cube's 8 corners are co-spherical and faces are coplanar.
        let mut p = Vec::new();
        for i in 0..5 {
            for j in 0..5 {
                for k in 0..5 {
                    p.push([i as f64, j as f64, k as f64]);
                }
            }
        }
        let t = delaunay(&p).unwrap();
        let vol = check(&p, &t);
        // 64 unit cubes of 5-6 cells, each volume a multiple of 1/6: rounding of the sum only.
        assert!((vol - 64.0).abs() < 1e-12, "{vol}");
        // Each unit cube is cut into 5 or 6 cells; a triangulation of the 4³ cubes has ≥ 5·64.
        assert!(t.len() >= 5 * 64);
        // The tie-break makes the triangulation unique: another insertion order gives the same
        // cells (a first-come tie-break would not, on this maximally co-spherical set).
        let canon = |t: &[[usize; 4]]| {
            let mut c: Vec<[usize; 4]> = t
                .iter()
                .map(|x| {
                    let mut y = *x;
                    y.sort();
                    y
                })
                .collect();
            c.sort();
            c
        };
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut order: Vec<usize> = (0..p.len()).collect();
        for i in (1..order.len()).rev() {
            order.swap(i, rng.random_range(0..=i));
        }
        let t2 = delaunay_ordered(&p, Some(&order)).unwrap();
        check(&p, &t2);
        assert_eq!(canon(&t), canon(&t2));
    }

    #[test]
    fn cospherical_points_on_a_sphere() {
        // The cube corners (±1,±1,±1) are exactly co-spherical (eight on one sphere) and lie
        // exactly on the faces of the octahedron |x|+|y|+|z| = 3 (coplanar with its vertices);
        // the octahedron vertices and the centre add a second shell.
        let mut p = vec![[0.0, 0.0, 0.0]];
        for s in [-1.0, 1.0] {
            p.push([s * 3.0, 0.0, 0.0]);
            p.push([0.0, s * 3.0, 0.0]);
            p.push([0.0, 0.0, s * 3.0]);
            p.push([s, 0.0, 0.0]);
            p.push([0.0, s, 0.0]);
            p.push([0.0, 0.0, s]);
        }
        for c in 0..8 {
            let s = |b: i32| if (c >> b) & 1 == 1 { 1.0 } else { -1.0 };
            p.push([s(0), s(1), s(2)]);
        }
        let t = delaunay(&p).unwrap();
        let vol = check(&p, &t);
        // The hull is the octahedron of radius 3: volume 4·3³/3 = 36.
        assert!((vol - 36.0).abs() < 1e-12, "{vol}");
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig { cases: 48, ..Default::default() })]
        /// Mixed degenerate sets (lattice subsets: co-spherical and coplanar; points rounded onto
        /// a sphere; random points): the cells are positive, locally Delaunay, and fill the
        /// convex hull computed independently by parry.
        #[test]
        fn fills_the_convex_hull_of_degenerate_sets(
            mask in proptest::collection::vec(proptest::bool::ANY, 64),
            sphere in proptest::collection::vec((-1.0f64..1.0, 0.0f64..std::f64::consts::TAU), 0..40),
            seed in 0u64..1000,
        ) {
            let mut p: Vec<[f64; 3]> = Vec::new();
            for (k, &m) in mask.iter().enumerate() {
                if m {
                    p.push([(k % 4) as f64, ((k / 4) % 4) as f64, (k / 16) as f64]);
                }
            }
            for &(z, t) in &sphere {
                let s = (1.0 - z * z).sqrt();
                p.push([1.5 + 2.0 * s * t.cos(), 1.5 + 2.0 * s * t.sin(), 1.5 + 2.0 * z]);
            }
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            for _ in 0..(seed % 20) {
                p.push([rng.random_range(0.0..3.0), rng.random_range(0.0..3.0), rng.random_range(0.0..3.0)]);
            }
            let v: Vec<parry3d_f64::math::Vector> = p.iter().map(|q| parry3d_f64::math::Vector::new(q[0], q[1], q[2])).collect();
            let Ok((hv, hi)) = parry3d_f64::transformation::try_convex_hull(&v) else {
                return Ok(());
            };
            let hull: f64 = hi
                .iter()
                .map(|f| {
                    let [a, b, c] = f.map(|i| hv[i as usize]);
                    a.dot(b.cross(c)) / 6.0
                })
                .sum::<f64>()
                .abs();
            // Coplanar or nearly flat hulls are outside the documented range: a point less
            // than ~1e-6 of the set's size below a hull face can fall outside the enclosing
            // tetrahedron's reach (see FAR).
            let ext = (0..3)
                .map(|k| {
                    let (lo, hi) = p.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), q| (a.min(q[k]), b.max(q[k])));
                    hi - lo
                })
                .fold(0.0, f64::max);
            if hull < 1e-9 * ext.powi(3) {
                return Ok(());
            }
            let t = delaunay(&p).unwrap();
            let vol = check(&p, &t);
            // The union of the cells is the convex hull: every point lies behind (or on) every
            // boundary face, so the boundary is convex and encloses the set.
            let outside = hull_excursion(&p, &t);
            proptest::prop_assert!(outside <= 1e-12 * ext.powi(3), "a point {} outside a boundary face", outside);
            // parry's hull is the second, independent reference where it is itself a convex
            // hull: on some lattice sets with coplanar points it is not (a face with points on
            // both sides), and its volume is then wrong, not ours.
            let hp: Vec<[f64; 3]> = hv.iter().map(|a| [a.x, a.y, a.z]).collect();
            let parry_convex = hi.iter().all(|f| {
                let [a, b, c] = f.map(|i| hp[i as usize]);
                let (lo, up) = p.iter().fold((0.0f64, 0.0f64), |(lo, up), q| {
                    let o = orient(&a, &b, &c, q);
                    (lo.min(o), up.max(o))
                });
                lo.abs().min(up.abs()) <= 1e-9 * ext.powi(3)
            });
            if parry_convex {
                // Two sums of O(100) terms of O(1): rounding ~1e-14.
                proptest::prop_assert!((vol - hull).abs() < 1e-11 * hull.max(1.0), "{} vs {}", vol, hull);
            }
        }
    }

    #[test]
    fn bad_input() {
        assert!(delaunay(&[[0.0; 3]; 3]).is_err());
        let p = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
        ];
        assert!(matches!(delaunay(&p), Err(Error::Degenerate { .. })));
        let p = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 0.0, 0.0],
        ];
        assert!(delaunay(&p).is_err());
        let p = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, f64::NAN],
        ];
        assert!(delaunay(&p).is_err());
    }
}

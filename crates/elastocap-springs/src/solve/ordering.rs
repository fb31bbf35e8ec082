//! Fill-reducing ordering by nested dissection for the Newton factorisation.
//!
//! The Hessian of a meshed solid is the graph of a 3-D mesh, for which nested dissection
//! (George 1973; Lipton, Rose and Tarjan 1979) gives asymptotically less fill and far fewer
//! factorisation flops than minimum degree: a separator of a 3-D mesh of n nodes has about
//! n^{2/3} nodes, so the dense blocks at the top of the elimination tree are as small as they
//! can be. This module orders by recursive level-structure bisection: the unknowns are first
//! merged into groups with the same closed neighbourhood (the three coordinates of a vertex),
//! then each part is split by the smallest level set of a breadth-first search from a
//! pseudo-peripheral group, taken near the weighted median; the two sides come first, the
//! separator last. Small parts are left in breadth-first order (their factor is dense).
//!
//! The ordering is a pure function of the pattern (no randomness), so a run is reproducible.

use crate::hessian::SparsePattern;
use std::collections::HashMap;

/// Parts with at most this many unknowns are not split further.
const LEAF_DOFS: usize = 48;

/// Fraction of the part's weight on each side of the median within which the smallest level
/// is chosen as separator.
const SEPARATOR_WINDOW: f64 = 0.25;

/// A fill-reducing permutation of the symmetric matrix with lower-triangle pattern `p`:
/// `perm[k]` is the original index of the k-th unknown in elimination order.
pub(crate) fn nested_dissection(p: &SparsePattern) -> Vec<usize> {
    let n = p.n;
    // Symmetric adjacency (without the diagonal).
    let mut deg = vec![0usize; n];
    for j in 0..n {
        for &i in &p.row_idx[p.col_ptr[j]..p.col_ptr[j + 1]] {
            if i != j {
                deg[i] += 1;
                deg[j] += 1;
            }
        }
    }
    let mut start = vec![0usize; n + 1];
    for i in 0..n {
        start[i + 1] = start[i] + deg[i];
    }
    let mut fill = start.clone();
    let mut adj = vec![0usize; start[n]];
    for j in 0..n {
        for &i in &p.row_idx[p.col_ptr[j]..p.col_ptr[j + 1]] {
            if i != j {
                adj[fill[i]] = j;
                fill[i] += 1;
                adj[fill[j]] = i;
                fill[j] += 1;
            }
        }
    }
    // Groups of unknowns with the same closed neighbourhood.
    let mut group_of = vec![usize::MAX; n];
    let mut members: Vec<Vec<usize>> = Vec::new();
    let mut seen: HashMap<Vec<usize>, usize> = HashMap::new();
    for i in 0..n {
        let mut nb: Vec<usize> = adj[start[i]..start[i + 1]].to_vec();
        nb.push(i);
        nb.sort_unstable();
        nb.dedup();
        let g = *seen.entry(nb).or_insert_with(|| {
            members.push(Vec::new());
            members.len() - 1
        });
        group_of[i] = g;
        members[g].push(i);
    }
    let m = members.len();
    let weight: Vec<usize> = members.iter().map(Vec::len).collect();
    let mut gadj: Vec<Vec<usize>> = vec![Vec::new(); m];
    for i in 0..n {
        let gi = group_of[i];
        for &j in &adj[start[i]..start[i + 1]] {
            let gj = group_of[j];
            if gj != gi {
                gadj[gi].push(gj);
            }
        }
    }
    for a in &mut gadj {
        a.sort_unstable();
        a.dedup();
    }
    let graph = Graph { adj: gadj, weight };
    let mut order = Vec::with_capacity(m);
    let mut state = Scratch {
        part: vec![usize::MAX; m],
        level: vec![usize::MAX; m],
        next_id: 0,
    };
    let all: Vec<usize> = (0..m).collect();
    for comp in graph.components(&all, &mut state) {
        graph.dissect(comp, &mut state, &mut order);
    }
    order
        .into_iter()
        .flat_map(|g| members[g].iter().copied())
        .collect()
}

struct Graph {
    adj: Vec<Vec<usize>>,
    weight: Vec<usize>,
}

/// Marks reused across the recursion: `part[v]` is the id of the part `v` currently belongs
/// to; `level[v]` its breadth-first level in the last search of that part.
struct Scratch {
    part: Vec<usize>,
    level: Vec<usize>,
    next_id: usize,
}

impl Scratch {
    fn mark(&mut self, nodes: &[usize]) -> usize {
        let id = self.next_id;
        self.next_id += 1;
        for &v in nodes {
            self.part[v] = id;
        }
        id
    }
}

impl Graph {
    /// Breadth-first levels of `nodes` (all marked `id`) from `root`: the visiting order and
    /// the start of each level in it.
    fn bfs(&self, root: usize, id: usize, s: &mut Scratch) -> (Vec<usize>, Vec<usize>) {
        let mut order = vec![root];
        let mut starts = vec![0];
        s.level[root] = 0;
        let mut head = 0;
        let mut depth = 0;
        while head < order.len() {
            let v = order[head];
            if s.level[v] > depth {
                depth = s.level[v];
                starts.push(head);
            }
            head += 1;
            for &u in &self.adj[v] {
                if s.part[u] == id && s.level[u] == usize::MAX {
                    s.level[u] = s.level[v] + 1;
                    order.push(u);
                }
            }
        }
        starts.push(order.len());
        for &v in &order {
            s.level[v] = usize::MAX;
        }
        (order, starts)
    }

    /// Connected components of `nodes`.
    fn components(&self, nodes: &[usize], s: &mut Scratch) -> Vec<Vec<usize>> {
        let id = s.mark(nodes);
        let mut out = Vec::new();
        for &v in nodes {
            if s.part[v] == id {
                let (order, _) = self.bfs(v, id, s);
                let cid = s.mark(&order);
                debug_assert!(cid > id);
                out.push(order);
            }
        }
        out
    }

    /// Appends an elimination order of the connected part `nodes` to `out`.
    fn dissect(&self, nodes: Vec<usize>, s: &mut Scratch, out: &mut Vec<usize>) {
        let total: usize = nodes.iter().map(|&v| self.weight[v]).sum();
        let id = s.mark(&nodes);
        // Pseudo-peripheral root: repeat the search from the last node reached while the
        // depth grows.
        let (mut order, mut starts) = self.bfs(nodes[0], id, s);
        for _ in 0..4 {
            let far = order[order.len() - 1];
            let (o, st) = self.bfs(far, id, s);
            if st.len() <= starts.len() {
                break;
            }
            order = o;
            starts = st;
        }
        let levels = starts.len() - 1;
        if total <= LEAF_DOFS || levels < 3 {
            out.extend(order.iter().rev());
            return;
        }
        // Level l separates levels < l from levels > l, and only its nodes with a neighbour in
        // level l + 1 are needed for that: the others join the first side. The separator is
        // the smallest such set within the window around the weighted median (never the first
        // or last level, so both sides are non-empty).
        for (l, w) in starts.windows(2).enumerate() {
            for &v in &order[w[0]..w[1]] {
                s.level[v] = l;
            }
        }
        let mut best: Option<(usize, usize, Vec<usize>, Vec<usize>)> = None;
        let mut before = 0usize;
        for l in 0..levels {
            let nodes_l = &order[starts[l]..starts[l + 1]];
            let lw: usize = nodes_l.iter().map(|&v| self.weight[v]).sum();
            let lo = before as f64 / total as f64;
            let hi = (before + lw) as f64 / total as f64;
            if l > 0
                && l + 1 < levels
                && hi >= 0.5 - SEPARATOR_WINDOW
                && lo <= 0.5 + SEPARATOR_WINDOW
            {
                let (sep, rest): (Vec<usize>, Vec<usize>) = nodes_l.iter().partition(|&&v| {
                    self.adj[v]
                        .iter()
                        .any(|&u| s.part[u] == id && s.level[u] == l + 1)
                });
                let sw: usize = sep.iter().map(|&v| self.weight[v]).sum();
                if best.as_ref().is_none_or(|b| sw < b.1) {
                    best = Some((l, sw, sep, rest));
                }
            }
            before += lw;
        }
        for &v in &order {
            s.level[v] = usize::MAX;
        }
        let Some((sep, _, separator, rest)) = best else {
            out.extend(order.iter().rev());
            return;
        };
        let mut a = order[..starts[sep]].to_vec();
        a.extend(rest);
        let b = order[starts[sep + 1]..].to_vec();
        for side in [a, b] {
            for comp in self.components(&side, s) {
                self.dissect(comp, s, out);
            }
        }
        out.extend(separator);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The pattern of the 3-D grid Laplacian on an nx × ny × nz grid, `dofs` unknowns per node.
    fn grid(nx: usize, ny: usize, nz: usize, dofs: usize) -> SparsePattern {
        let id = |i: usize, j: usize, k: usize| (i * ny + j) * nz + k;
        let mut e = Vec::new();
        for i in 0..nx {
            for j in 0..ny {
                for k in 0..nz {
                    let a = id(i, j, k);
                    let mut nb = vec![a];
                    if i + 1 < nx {
                        nb.push(id(i + 1, j, k));
                    }
                    if j + 1 < ny {
                        nb.push(id(i, j + 1, k));
                    }
                    if k + 1 < nz {
                        nb.push(id(i, j, k + 1));
                    }
                    for b in nb {
                        for da in 0..dofs {
                            for db in 0..dofs {
                                e.push((a * dofs + da, b * dofs + db));
                            }
                        }
                    }
                }
            }
        }
        SparsePattern::from_entries(nx * ny * nz * dofs, e)
    }

    #[test]
    fn ordering_is_a_permutation_that_keeps_groups_together() {
        let p = grid(7, 6, 5, 3);
        let perm = nested_dissection(&p);
        let mut sorted = perm.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..p.n).collect::<Vec<_>>());
        // The three unknowns of a node are consecutive.
        for c in perm.chunks(3) {
            assert_eq!(c[0] / 3, c[1] / 3);
            assert_eq!(c[0] / 3, c[2] / 3);
        }
    }

    #[test]
    fn disconnected_and_trivial_patterns_are_ordered() {
        let p = SparsePattern::from_entries(5, [(1, 0), (3, 4)]);
        let mut perm = nested_dissection(&p);
        perm.sort_unstable();
        assert_eq!(perm, vec![0, 1, 2, 3, 4]);
        let empty = SparsePattern::from_entries(0, []);
        assert!(nested_dissection(&empty).is_empty());
    }
}

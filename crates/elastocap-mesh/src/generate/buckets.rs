//! A uniform grid of buckets for the neighbour queries of point sampling.

/// A uniform grid of buckets (linked lists) for neighbour queries within `cell`.
pub(super) struct Grid {
    lo: [f64; 3],
    cell: f64,
    dims: [usize; 3],
    head: Vec<u32>,
    next: Vec<u32>,
}

impl Grid {
    pub(super) fn new(half: [f64; 3], cell: f64) -> Self {
        let lo = [-half[0] - cell, -half[1] - cell, -half[2] - cell];
        let dims = [0, 1, 2].map(|k| ((2.0 * half[k] + 2.0 * cell) / cell).ceil() as usize + 1);
        Grid {
            lo,
            cell,
            dims,
            head: vec![u32::MAX; dims[0] * dims[1] * dims[2]],
            next: Vec::new(),
        }
    }
    fn coord(&self, p: [f64; 3]) -> [usize; 3] {
        [0, 1, 2].map(|k| {
            (((p[k] - self.lo[k]) / self.cell).floor().max(0.0) as usize).min(self.dims[k] - 1)
        })
    }
    pub(super) fn insert(&mut self, i: usize, p: [f64; 3]) {
        let c = self.coord(p);
        let id = (c[2] * self.dims[1] + c[1]) * self.dims[0] + c[0];
        if self.next.len() <= i {
            self.next.resize(i + 1, u32::MAX);
        }
        self.next[i] = self.head[id];
        self.head[id] = i as u32;
    }
    /// Calls `f` on every stored index in the 27 cells around `p`.
    pub(super) fn near(&self, p: [f64; 3], mut f: impl FnMut(usize)) {
        let c = self.coord(p);
        for z in c[2].saturating_sub(1)..=(c[2] + 1).min(self.dims[2] - 1) {
            for y in c[1].saturating_sub(1)..=(c[1] + 1).min(self.dims[1] - 1) {
                for x in c[0].saturating_sub(1)..=(c[0] + 1).min(self.dims[0] - 1) {
                    let mut j = self.head[(z * self.dims[1] + y) * self.dims[0] + x];
                    while j != u32::MAX {
                        f(j as usize);
                        j = self.next[j as usize];
                    }
                }
            }
        }
    }
}

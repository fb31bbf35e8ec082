//! Sparse symmetric matrices in the form the solvers take, and the objective they minimise.

use crate::Error;

/// The lower triangle (diagonal included) of a symmetric n × n sparse matrix in compressed
/// sparse column form: the rows of column `j` are `row_idx[col_ptr[j]..col_ptr[j + 1]]`, strictly
/// increasing, each ≥ j.
#[derive(Clone, Debug, PartialEq)]
pub struct SparsePattern {
    /// Matrix order.
    pub n: usize,
    /// Column pointers, length n + 1, non-decreasing, `col_ptr[0] = 0`.
    pub col_ptr: Vec<usize>,
    /// Row indices, sorted within each column, all ≥ their column.
    pub row_idx: Vec<usize>,
}

impl SparsePattern {
    /// The pattern with the given (row, col) entries, symmetrised into the lower triangle,
    /// duplicates merged, the full diagonal always present.
    pub fn from_entries(n: usize, entries: impl IntoIterator<Item = (usize, usize)>) -> Self {
        let mut cols: Vec<Vec<usize>> = (0..n).map(|j| vec![j]).collect();
        for (r, c) in entries {
            let (r, c) = if r >= c { (r, c) } else { (c, r) };
            if r < n {
                cols[c].push(r);
            }
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0);
        for mut c in cols {
            c.sort_unstable();
            c.dedup();
            row_idx.extend_from_slice(&c);
            col_ptr.push(row_idx.len());
        }
        SparsePattern {
            n,
            col_ptr,
            row_idx,
        }
    }

    /// Number of stored entries (lower triangle).
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Position of entry (row, col) of the lower triangle in the values array, if stored
    /// (the pair is swapped when row < col).
    pub fn find(&self, row: usize, col: usize) -> Option<usize> {
        let (r, c) = if row >= col { (row, col) } else { (col, row) };
        if c >= self.n {
            return None;
        }
        let s = &self.row_idx[self.col_ptr[c]..self.col_ptr[c + 1]];
        s.binary_search(&r).ok().map(|k| self.col_ptr[c] + k)
    }

    /// Checks the invariants stated on the type.
    pub fn validate(&self) -> Result<(), Error> {
        let bad = |what: &str| Err(Error::InvalidInput { what: what.into() });
        if self.col_ptr.len() != self.n + 1 || self.col_ptr[0] != 0 {
            return bad("col_ptr must have n + 1 entries starting at 0");
        }
        if self.col_ptr[self.n] != self.row_idx.len() {
            return bad("col_ptr[n] must equal the number of row indices");
        }
        for j in 0..self.n {
            let (a, b) = (self.col_ptr[j], self.col_ptr[j + 1]);
            if a > b {
                return bad("col_ptr must be non-decreasing");
            }
            let s = &self.row_idx[a..b];
            if s.iter().any(|&r| r < j || r >= self.n) || s.windows(2).any(|w| w[0] >= w[1]) {
                return bad("row indices must be strictly increasing, in the lower triangle");
            }
        }
        Ok(())
    }

    /// y = A x for the symmetric matrix with these `values` (both triangles applied).
    pub fn mul_vec(&self, values: &[f64], x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        for j in 0..self.n {
            for k in self.col_ptr[j]..self.col_ptr[j + 1] {
                let i = self.row_idx[k];
                let a = values[k];
                y[i] += a * x[j];
                if i != j {
                    y[j] += a * x[i];
                }
            }
        }
    }
}

/// A smooth objective with an analytic gradient and a sparse analytic Hessian of fixed pattern.
pub trait Objective: Sync {
    /// Number of unknowns.
    fn dim(&self) -> usize;
    /// The energy at `x` (length [`Objective::dim`]).
    fn energy(&self, x: &[f64]) -> f64;
    /// Writes the gradient at `x` into `g` (overwriting it) and returns the energy.
    fn gradient(&self, x: &[f64], g: &mut [f64]) -> f64;
    /// The Hessian's fixed sparsity pattern (lower triangle).
    fn hessian_pattern(&self) -> &SparsePattern;
    /// Writes the Hessian's values at `x`, in the order of [`Objective::hessian_pattern`],
    /// into `values` (overwriting them).
    fn hessian_values(&self, x: &[f64], values: &mut [f64]);
    /// Number of inverted elements (signed volume ≤ 0) at `x`; 0 for an objective without
    /// elements (the default). A solver asked to keep orientation
    /// ([`NewtonOptions::keep_orientation`](crate::solve::NewtonOptions::keep_orientation))
    /// rejects every trial point with more of them than its start.
    fn inverted_count(&self, _x: &[f64]) -> usize {
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pattern_symmetrises_merges_and_finds() {
        let p = SparsePattern::from_entries(4, [(0, 1), (1, 0), (3, 1), (2, 2)]);
        p.validate().unwrap();
        assert_eq!(p.col_ptr, vec![0, 2, 4, 5, 6]);
        assert_eq!(p.row_idx, vec![0, 1, 1, 3, 2, 3]);
        assert_eq!(p.find(1, 3), Some(3));
        assert_eq!(p.find(3, 1), Some(3));
        assert_eq!(p.find(2, 0), None);
        // [[2,1,0,0],[1,3,0,4],[0,0,5,0],[0,4,0,6]] · [1,1,1,1]
        let v = [2.0, 1.0, 3.0, 4.0, 5.0, 6.0];
        let mut y = [0.0; 4];
        p.mul_vec(&v, &[1.0; 4], &mut y);
        assert_eq!(y, [3.0, 8.0, 5.0, 10.0]);
    }

    #[test]
    fn invalid_patterns_are_rejected() {
        let mut p = SparsePattern::from_entries(3, [(2, 0)]);
        p.row_idx[0] = 2; // column 0 now holds rows 2, 2
        assert!(p.validate().is_err());
        let q = SparsePattern {
            n: 2,
            col_ptr: vec![0, 1],
            row_idx: vec![0],
        };
        assert!(q.validate().is_err());
    }
}

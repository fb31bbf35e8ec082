//! The energy terms of Eq. MicroscopicEnergy, each with its energy, analytic gradient and
//! analytic Hessian per element (a spring, a pair of surface triangles, a tetrahedron).
//!
//! An element sees K vertices; its local gradient is K vectors of 3 and its local Hessian K × K
//! blocks of 3 × 3. [`crate::Model`] sums the elements and scatters them into the global sparse
//! matrix.

pub(crate) mod bending;
pub(crate) mod hd;
pub(crate) mod spring;
pub(crate) mod volume;

/// 3 × 3 block.
pub(crate) type M3 = [[f64; 3]; 3];

/// One element's energy, gradient and Hessian.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Local<const K: usize> {
    pub energy: f64,
    pub grad: [[f64; 3]; K],
    pub hess: [[M3; K]; K],
}

impl<const K: usize> Local<K> {
    pub(crate) fn zero() -> Self {
        Local {
            energy: 0.0,
            grad: [[0.0; 3]; K],
            hess: [[[[0.0; 3]; 3]; K]; K],
        }
    }
}

// The workspace's one home for these: same formulas, same order, so bit-identical results.
pub(crate) use elastocap_mesh::vec3::{cross, dot, norm, sub};

/// The matrix [a]ₓ with [a]ₓ b = a × b.
#[inline]
pub(crate) fn skew(a: [f64; 3]) -> M3 {
    [[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]]
}

#[cfg(test)]
pub(crate) mod testutil {
    //! Central-difference checks of an element's gradient and Hessian.
    use super::Local;

    /// Max relative mismatch between the analytic gradient/Hessian of `f` at `p` and central
    /// differences of its energy/gradient with step h.
    pub fn fd_mismatch<const K: usize>(
        f: impl Fn(&[[f64; 3]; K]) -> Local<K>,
        p: [[f64; 3]; K],
        h: f64,
    ) -> (f64, f64) {
        let l = f(&p);
        let scale_g = l
            .grad
            .iter()
            .flatten()
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(1e-300);
        let scale_h = l
            .hess
            .iter()
            .flatten()
            .flatten()
            .flatten()
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(1e-300);
        let (mut eg, mut eh) = (0.0f64, 0.0f64);
        for a in 0..K {
            for i in 0..3 {
                let mut pp = p;
                pp[a][i] += h;
                let mut pm = p;
                pm[a][i] -= h;
                let (lp, lm) = (f(&pp), f(&pm));
                let g = (lp.energy - lm.energy) / (2.0 * h);
                eg = eg.max((g - l.grad[a][i]).abs() / scale_g);
                for b in 0..K {
                    for j in 0..3 {
                        let hd = (lp.grad[b][j] - lm.grad[b][j]) / (2.0 * h);
                        eh = eh.max((hd - l.hess[b][a][j][i]).abs() / scale_h);
                    }
                }
            }
        }
        (eg, eh)
    }

    /// Max asymmetry of a local Hessian, relative to its largest entry.
    pub fn asymmetry<const K: usize>(l: &Local<K>) -> f64 {
        let mut m = 0.0f64;
        let mut s = 1e-300f64;
        for a in 0..K {
            for b in 0..K {
                for i in 0..3 {
                    for j in 0..3 {
                        m = m.max((l.hess[a][b][i][j] - l.hess[b][a][j][i]).abs());
                        s = s.max(l.hess[a][b][i][j].abs());
                    }
                }
            }
        }
        m / s
    }
}

//! Safeguarded sparse Newton minimisation (modified Cholesky with an added multiple of the
//! identity, round-off-aware backtracking line search).
//!
//! Size: the Newton solver with its shift control, line search, factorisation and Lanczos estimate
//! share private state; about half the file is their tests.
//!
//! See the [module docs](super) for the method and the accuracy knob.

use std::fmt;
use std::time::Instant;

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LltRef, SymbolicCholesky, SymmetricOrdering,
    factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};
use nalgebra::{DMatrix, SymmetricEigen};

use super::common::{
    ARMIJO_C1, SolveReport, StopReason, all_finite, check_fixed, check_tol_iter, check_x, dot,
    energy_noise, free_dofs, gather, norm_inf, norm2,
};
use crate::{Error, Objective, SparsePattern};

/// Relative size of the smallest non-zero shift: τ_min = 1e-8 · max|H_ii|.
const SHIFT_MIN_REL: f64 = 1e-8;
/// Factor by which the shift grows after a failed factorisation.
const SHIFT_GROWTH: f64 = 10.0;
/// Factorisation attempts per Hessian before giving up (τ then exceeds 10⁴⁰ max|H_ii|, far past
/// the Gershgorin bound that guarantees positive definiteness).
const MAX_FACTOR_ATTEMPTS: usize = 60;
/// Trial points per line search.
const MAX_BACKTRACK: usize = 40;
/// Line searches per Newton iteration (each retry with a larger shift, i.e. a shorter, more
/// gradient-like direction).
const LINE_SEARCH_RETRIES: usize = 3;
/// Lanczos steps of the lowest-eigenvalue estimate.
const LANCZOS_STEPS: usize = 30;
/// A step with a reused factorisation must bring ‖g‖∞ down to this fraction of its value
/// before the step, else the solver returns to full Newton steps ([`Newton::set_reuse_factor`]):
/// a slower contraction costs more gradient evaluations and solves than a fresh factorisation.
pub const REUSE_CONTRACTION: f64 = 0.25;

/// Options of [`Newton`].
#[derive(Debug, Clone, PartialEq)]
pub struct NewtonOptions {
    /// Stop when ‖g‖∞ over the free dofs is at or below this (default 1e-8). This is the
    /// accuracy knob: the solver keeps iterating until it is met, the iteration budget runs out
    /// or no acceptable step exists.
    pub gradient_tol: f64,
    /// Maximum number of Newton steps (default 200).
    pub max_iterations: usize,
    /// Dofs held at their initial value: removed from the linear systems, never moved, and left
    /// out of ‖g‖∞. Use them for gauge fixing of rigid modes or for pinned boundaries.
    pub fixed: Vec<usize>,
    /// Estimate the lowest eigenvalue of the reduced Hessian at the final point (default
    /// `true`); see [`SolveReport::lowest_eigenvalue`] and [`Newton`]. Costs one extra Hessian
    /// evaluation, one or more factorisations and up to 30 triangular solves.
    pub lowest_eigenvalue: bool,
    /// Most bytes the Cholesky factor and its workspace may take: [`Newton::new`] computes the
    /// factor's size from the symbolic analysis and refuses a larger one with
    /// [`Error::TooLarge`] before any numeric storage is allocated. `None` (the default): the
    /// memory the system reports available (`MemAvailable` of `/proc/meminfo` on Linux; no
    /// limit where it cannot be read).
    pub max_factor_bytes: Option<u64>,
    /// Fill-reducing ordering of the sparse Cholesky factorisation (default
    /// [`FactorOrdering::Auto`]). It changes the cost of each factorisation, not its result
    /// beyond round-off.
    pub ordering: FactorOrdering,
    /// Reject every trial point of the line search at which more elements are inverted
    /// ([`Objective::inverted_count`]) than at the start of the relaxation (default `false`).
    /// The volume penalty of Eq. VolumeConstraint is finite and far from convex for an inverted
    /// tetrahedron, so a relaxation that crosses into inversion can land where no shift makes
    /// the Hessian factorisable; with this set it stays on the side it started on and, if the
    /// minimum lies beyond, stops unconverged there instead. The rejected trials are counted in
    /// [`SolveReport::orientation_rejections`]. Relaxations that never try to invert a cell are
    /// unchanged.
    pub keep_orientation: bool,
}

/// Fill-reducing ordering of [`Newton`]'s sparse Cholesky factorisation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FactorOrdering {
    /// Nested dissection from [`NESTED_DISSECTION_MIN_DOFS`] free unknowns up, approximate
    /// minimum degree below (the faster of the two at each size measured).
    #[default]
    Auto,
    /// faer's approximate minimum degree (AMD).
    MinimumDegree,
    /// Nested dissection by recursive level-structure bisection of the Hessian's graph.
    NestedDissection,
}

/// Free unknowns from which [`FactorOrdering::Auto`] orders by nested dissection. On balls at
/// the paper's parameters (one Newton relaxation from rest, 2 cores): at 4,500 unknowns AMD was
/// faster (0.73 s against 0.88 s), at 7,000–7,500 the two were even (1.04 s and 1.03 s in
/// `cargo xtask bench springs`), at 22,600 nested dissection took 13.4 s against AMD's 14.5 s
/// in the bench (factor 23.6M against 27.1M entries) and 13.0–14.6 s against 20.0–23.6 s on
/// another mesh of that size (`probe_timing 7500`: 25.9M against 28.3M).
pub const NESTED_DISSECTION_MIN_DOFS: usize = 10_000;

impl FactorOrdering {
    /// Whether an order-`n` matrix is ordered by nested dissection.
    fn nested(self, n: usize) -> bool {
        match self {
            FactorOrdering::Auto => n >= NESTED_DISSECTION_MIN_DOFS,
            FactorOrdering::MinimumDegree => false,
            FactorOrdering::NestedDissection => true,
        }
    }
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions {
            gradient_tol: 1e-8,
            max_iterations: 200,
            fixed: Vec::new(),
            lowest_eigenvalue: true,
            max_factor_bytes: None,
            ordering: FactorOrdering::Auto,
            keep_orientation: false,
        }
    }
}

impl NewtonOptions {
    /// Checks the options for an objective with `dim` unknowns: `gradient_tol` finite and > 0,
    /// `max_iterations` ≥ 1, every fixed dof < `dim` and listed once.
    pub fn validate(&self, dim: usize) -> Result<(), Error> {
        check_tol_iter(self.gradient_tol, self.max_iterations)?;
        check_fixed(&self.fixed, dim)
    }
}

/// The Hessian restricted to the free dofs: a lower-triangle CSC pattern plus, for each of its
/// entries, the position of the same entry in the full pattern's values.
#[derive(Debug, Clone)]
struct Reduced {
    /// The reduced pattern (order = number of free dofs).
    pattern: SparsePattern,
    /// `map[k]` = index into the full values of reduced entry `k`.
    map: Vec<usize>,
    /// Position of the diagonal entry of each reduced column.
    diag: Vec<usize>,
}

impl Reduced {
    /// Drops the rows and columns of the fixed dofs. `full` must be valid and store its whole
    /// diagonal; `free` increasing.
    fn new(full: &SparsePattern, free: &[usize]) -> Self {
        let mut red_of = vec![usize::MAX; full.n];
        for (k, &i) in free.iter().enumerate() {
            red_of[i] = k;
        }
        let mut col_ptr = Vec::with_capacity(free.len() + 1);
        let mut row_idx = Vec::new();
        let mut map = Vec::new();
        let mut diag = Vec::with_capacity(free.len());
        col_ptr.push(0);
        for (jr, &j) in free.iter().enumerate() {
            for kk in full.col_ptr[j]..full.col_ptr[j + 1] {
                let r = red_of[full.row_idx[kk]];
                if r != usize::MAX {
                    if r == jr {
                        diag.push(row_idx.len());
                    }
                    row_idx.push(r);
                    map.push(kk);
                }
            }
            col_ptr.push(row_idx.len());
        }
        Reduced {
            pattern: SparsePattern {
                n: free.len(),
                col_ptr,
                row_idx,
            },
            map,
            diag,
        }
    }
}

/// Unknowns from which the numeric factorisation runs on rayon's pool (`parallel` feature).
/// Below it the supernodes are too small for the threads to pay: on the paper's ball (1992
/// unknowns) two threads were slower than one; at 9186 and 18456 unknowns they were 1.2–1.25×
/// faster. faer's parallel LLᵀ splits the dense block updates over output blocks, so the factor
/// is bitwise the same for every thread count (checked at 18456 unknowns).
#[cfg(feature = "parallel")]
const PARALLEL_FACTOR_MIN_DOFS: usize = 4000;

/// Parallelism of the numeric factorisation of an order-`n` matrix.
fn factor_par(n: usize) -> Par {
    #[cfg(feature = "parallel")]
    {
        if n >= PARALLEL_FACTOR_MIN_DOFS {
            return Par::rayon(0);
        }
    }
    let _ = n;
    Par::Seq
}

/// The sparse factorisation machinery: faer's symbolic Cholesky (fill-reducing ordering, AMD
/// or nested dissection, and elimination tree, computed once) plus the numeric factor and
/// workspace it fills.
struct Factor {
    symbolic: SymbolicCholesky<usize>,
    l_values: Vec<f64>,
    mem: MemBuffer,
}

/// `MemAvailable` of `/proc/meminfo`, in bytes (Linux; `None` elsewhere or when unreadable).
fn available_memory() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    kib.checked_mul(1024)
}

impl Factor {
    fn new(
        p: &SparsePattern,
        max_bytes: Option<u64>,
        ordering: FactorOrdering,
    ) -> Result<Self, Error> {
        let la = |what: String| Error::LinearAlgebra { what };
        // The reduced pattern is a valid sorted lower-triangle CSC matrix by construction, so
        // `new_checked` cannot panic.
        let sym_ref = SymbolicSparseColMatRef::new_checked(p.n, p.n, &p.col_ptr, None, &p.row_idx);
        let (fwd, inv);
        let ord = if ordering.nested(p.n) {
            fwd = super::ordering::nested_dissection(p);
            let mut inv_ = vec![usize::MAX; p.n];
            for (k, &i) in fwd.iter().enumerate() {
                if let Some(slot) = inv_.get_mut(i) {
                    *slot = k;
                }
            }
            // A permutation by construction; checked so that `new_checked` cannot panic.
            if fwd.len() != p.n || inv_.contains(&usize::MAX) {
                return Err(la("nested dissection did not return a permutation".into()));
            }
            inv = inv_;
            SymmetricOrdering::Custom(PermRef::new_checked(&fwd, &inv, p.n))
        } else {
            SymmetricOrdering::Amd
        };
        let symbolic = factorize_symbolic_cholesky(
            sym_ref,
            Side::Lower,
            ord,
            CholeskySymbolicParams::default(),
        )
        .map_err(|e| la(format!("symbolic Cholesky analysis: {e:?}")))?;
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_llt_scratch::<f64>(factor_par(p.n), Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
        ]);
        // Checked before anything numeric is allocated: with overcommit a too-large
        // reservation succeeds and the process is killed later, when the pages are touched.
        let bytes = (symbolic.len_val() as u64)
            .saturating_mul(std::mem::size_of::<f64>() as u64)
            .saturating_add(req.size_bytes() as u64);
        if let Some(limit) = max_bytes.or_else(available_memory)
            && bytes > limit
        {
            return Err(Error::TooLarge {
                what: format!(
                    "the Cholesky factor of {} unknowns ({} entries, with its workspace)",
                    p.n,
                    symbolic.len_val()
                ),
                bytes,
                limit,
            });
        }
        let mem = MemBuffer::try_new(req)
            .map_err(|_| la("out of memory for the factorisation workspace".into()))?;
        let mut l_values = Vec::new();
        l_values
            .try_reserve_exact(symbolic.len_val())
            .map_err(|_| la("out of memory for the Cholesky factor".into()))?;
        l_values.resize(symbolic.len_val(), 0.0);
        Ok(Factor {
            symbolic,
            l_values,
            mem,
        })
    }

    /// Numeric LLᵀ of the matrix with pattern `p` and lower-triangle `values`; `false` on a
    /// non-positive pivot (the matrix is not numerically positive definite).
    fn factorize(&mut self, p: &SparsePattern, values: &[f64]) -> bool {
        let sym_ref = SymbolicSparseColMatRef::new_checked(p.n, p.n, &p.col_ptr, None, &p.row_idx);
        let a = SparseColMatRef::new(sym_ref, values);
        self.symbolic
            .factorize_numeric_llt(
                &mut self.l_values,
                a,
                Side::Lower,
                LltRegularization::default(),
                factor_par(p.n),
                MemStack::new(&mut self.mem),
                Default::default(),
            )
            .is_ok()
    }

    /// rhs ← A⁻¹ rhs with the last successful factorisation.
    fn solve(&mut self, rhs: &mut [f64]) {
        let n = rhs.len();
        LltRef::new(&self.symbolic, &self.l_values).solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(rhs, n, 1),
            Par::Seq,
            MemStack::new(&mut self.mem),
        );
    }
}

/// Scale information of a reduced Hessian, for choosing shifts.
#[derive(Debug, Clone, Copy)]
struct ShiftScale {
    /// max |H_ii| (1 if the diagonal vanishes).
    scale: f64,
    /// Smallest useful shift, [`SHIFT_MIN_REL`] · scale.
    tau_min: f64,
    /// Smallest shift that can possibly succeed: H + τI needs a positive diagonal, so
    /// τ > −min H_ii; we start at −min H_ii + 1e-3 · scale when the diagonal is not positive.
    tau_first: f64,
}

/// A sparse Newton minimiser bound to one Hessian pattern and one set of fixed dofs.
///
/// [`Newton::new`] drops the fixed dofs' rows and columns from the objective's Hessian pattern
/// and runs faer's symbolic Cholesky analysis (fill-reducing ordering by
/// [`NewtonOptions::ordering`], elimination tree,
/// simplicial or supernodal structure) once; [`Newton::minimize`] reuses it for every numeric
/// factorisation, across calls — warm-started minimisations along a continuation cost only
/// numeric work.
///
/// # The lowest eigenvalue
///
/// With [`NewtonOptions::lowest_eigenvalue`], the Hessian is re-evaluated at the final point and
/// factorised as H + τI: τ = 0 whenever H is numerically positive definite, otherwise the first
/// shift that succeeds, starting from the last Newton step's shift and growing tenfold. Thirty (at most) Lanczos steps on (H + τI)⁻¹ — Krylov-accelerated inverse
/// iteration — give a Ritz vector y for the eigenvalue of H nearest −τ, i.e. the lowest one, and
/// the report holds its Rayleigh quotient yᵀHy / yᵀy with the un-shifted H. When τ = 0 this
/// converges to λ_min (to ~1e-12 relative for a separated eigenvalue). When the final Hessian is
/// indefinite (τ > 0), y is a direction of negative curvature and the value is a negative upper
/// bound on λ_min that is exact once the Lanczos iteration has converged. `None` only when the
/// option is off, there are no free dofs, or the final Hessian is not finite.
///
/// The spectrum is that of the **reduced** Hessian (free dofs only). It differs from the
/// non-rigid part of the full Hessian's spectrum, but for an energy invariant under rigid
/// motions, fixing six dofs that remove the rigid modes is an exact gauge fixing: the reduced
/// Hessian is positive definite iff the full one is positive semi-definite with exactly the
/// rigid null space, so the sign of the estimate is a valid stability test.
pub struct Newton {
    opts: NewtonOptions,
    /// The full pattern, to check that `minimize` is handed the same Hessian structure.
    pattern: SparsePattern,
    free: Vec<usize>,
    reduced: Reduced,
    /// `None` only when every dof is fixed.
    factor: Option<Factor>,
    /// Shift τ of the factorisation held in `factor`; `None` when the last attempt failed (the
    /// factor then holds no usable matrix) or before the first.
    factor_shift: Option<f64>,
    h_full: Vec<f64>,
    /// Reduced Hessian values (un-shifted).
    h_red: Vec<f64>,
    /// Shifted values handed to the factorisation.
    h_fac: Vec<f64>,
    g_full: Vec<f64>,
    g_trial_full: Vec<f64>,
    x_trial: Vec<f64>,
    /// Gradient over the free dofs.
    g: Vec<f64>,
    g_trial: Vec<f64>,
    /// Newton direction over the free dofs.
    d: Vec<f64>,
    /// Accept steps by the gradient-norm test when energy differences are round-off. Off only
    /// in tests that show pure Armijo fails.
    roundoff_acceptance: bool,
    /// Most steps per [`Newton::minimize`] taken with the factorisation already held (see
    /// [`Newton::set_reuse_factor`]); 0: every step factorises a fresh Hessian.
    reuse_steps: usize,
    /// Inverted elements at the start of the current [`Newton::minimize`], the most a trial
    /// point may have under [`NewtonOptions::keep_orientation`].
    inverted_start: usize,
    /// Trial points rejected for inverting elements in the current [`Newton::minimize`].
    orientation_rejections: usize,
}

impl fmt::Debug for Newton {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Newton")
            .field("opts", &self.opts)
            .field("dim", &self.pattern.n)
            .field("free", &self.free.len())
            .field("reduced_nnz", &self.reduced.pattern.nnz())
            .field("factor_nnz", &self.factor_nnz())
            .finish()
    }
}

/// Outcome of one line search.
enum Step {
    /// Accepted; the new energy.
    Accepted(f64),
    /// No acceptable point along the direction.
    Failed,
}

impl Newton {
    /// Validates `opts` against `obj`, builds the reduced Hessian pattern (fixed dofs removed)
    /// and computes its symbolic Cholesky factorisation.
    ///
    /// Errors: invalid options ([`Error::InvalidParameter`], [`Error::InvalidInput`]); an
    /// invalid Hessian pattern, one of the wrong order, or one missing a diagonal entry
    /// ([`Error::InvalidInput`]); the symbolic analysis or its memory failing
    /// ([`Error::LinearAlgebra`]).
    pub fn new(obj: &impl Objective, opts: NewtonOptions) -> Result<Self, Error> {
        let dim = obj.dim();
        opts.validate(dim)?;
        let pattern = obj.hessian_pattern();
        pattern.validate()?;
        if pattern.n != dim {
            return Err(Error::InvalidInput {
                what: format!(
                    "Hessian pattern has order {}, objective has {dim} unknowns",
                    pattern.n
                ),
            });
        }
        if let Some(j) = (0..dim).find(|&j| pattern.find(j, j).is_none()) {
            return Err(Error::InvalidInput {
                what: format!("Hessian pattern lacks diagonal entry ({j}, {j})"),
            });
        }
        let free = free_dofs(&opts.fixed, dim);
        let reduced = Reduced::new(pattern, &free);
        let n = free.len();
        let factor = if n > 0 {
            Some(Factor::new(
                &reduced.pattern,
                opts.max_factor_bytes,
                opts.ordering,
            )?)
        } else {
            None
        };
        let nnz_red = reduced.pattern.nnz();
        Ok(Newton {
            opts,
            pattern: pattern.clone(),
            free,
            reduced,
            factor,
            factor_shift: None,
            h_full: vec![0.0; pattern.nnz()],
            h_red: vec![0.0; nnz_red],
            h_fac: vec![0.0; nnz_red],
            g_full: vec![0.0; dim],
            g_trial_full: vec![0.0; dim],
            x_trial: vec![0.0; dim],
            g: vec![0.0; n],
            g_trial: vec![0.0; n],
            d: vec![0.0; n],
            roundoff_acceptance: true,
            reuse_steps: 0,
            inverted_start: 0,
            orientation_rejections: 0,
        })
    }

    /// Lets [`Newton::minimize`] begin with up to `steps` steps that reuse the factorisation
    /// already held (from the last Newton step, [`Newton::factorize_at`] or
    /// [`Newton::lowest_eigenvalue_at`] at a nearby point) instead of a fresh Hessian and
    /// factorisation: the chord method, `d = −(H₀ + τ₀I)⁻¹g` with the held matrix, each step
    /// accepted by the same line search. A held factor is positive definite, so `d` is a
    /// descent direction; near the point it was made at, the steps contract the gradient
    /// linearly at the rate `‖I − (H₀ + τ₀I)⁻¹H‖`. As soon as a step does not reduce ‖g‖∞ by
    /// at least [`REUSE_CONTRACTION`], or its line search fails, the solver goes on with full
    /// Newton steps from there, so the result meets the same tolerance as without reuse (not
    /// bit for bit the same point). Continuation ([`crate::sweep`]) uses this: the factor made
    /// at the last accepted state for its branch tangent then also serves the next step's
    /// first iterations. Default 0 (off).
    pub fn set_reuse_factor(&mut self, steps: usize) {
        self.reuse_steps = steps;
    }

    /// The options this solver was built with.
    pub fn options(&self) -> &NewtonOptions {
        &self.opts
    }

    /// The free (not fixed) dofs, increasing: the unknowns of the reduced system.
    pub fn free_dofs(&self) -> &[usize] {
        &self.free
    }

    /// Number of stored entries of the Cholesky factor (fill included); 0 without free dofs.
    pub fn factor_nnz(&self) -> usize {
        self.factor.as_ref().map_or(0, |f| f.symbolic.len_val())
    }

    /// Minimises `obj` from `x` (overwritten with the last accepted iterate; fixed dofs are
    /// never changed).
    ///
    /// Each iteration evaluates the Hessian and factorises H + τI on the free dofs. The shift
    /// starts at a tenth of the previous iteration's τ (at 0 if that is below
    /// τ_min = 1e-8 max|H_ii|); after a non-positive pivot it jumps to τ_first (τ_min if the
    /// diagonal is positive, else 1e-3 max|H_ii| − min H_ii, as no shift ≤ −min H_ii can
    /// succeed) and then grows tenfold until the factorisation succeeds. The Newton direction
    /// is then searched by backtracking with the round-off-aware acceptance of the
    /// [module docs](super); if no step is accepted, the direction is recomputed with a 100×
    /// larger shift (at least 1e-4 max|H_ii|), up to three times, before stopping with
    /// [`StopReason::LineSearchFailed`]. With [`Newton::set_reuse_factor`] the iterations begin
    /// with chord steps on the factorisation already held, counted in
    /// [`SolveReport::reused_factor_steps`] (and in `iterations`).
    ///
    /// `obj` must have the dimension and Hessian pattern the solver was built with. Errors only
    /// for invalid input (wrong length, non-finite `x`, another pattern) or when no shift up to
    /// 10⁴⁰ max|H_ii| can be factorised ([`Error::LinearAlgebra`]). Not converging is reported
    /// in the [`SolveReport`], never as an error.
    pub fn minimize(&mut self, obj: &impl Objective, x: &mut [f64]) -> Result<SolveReport, Error> {
        let t0 = Instant::now();
        let dim = self.pattern.n;
        if obj.dim() != dim {
            return Err(Error::InvalidInput {
                what: format!(
                    "objective has {} unknowns, solver was built for {dim}",
                    obj.dim()
                ),
            });
        }
        let p = obj.hessian_pattern();
        if p.n != dim || p.col_ptr != self.pattern.col_ptr || p.row_idx != self.pattern.row_idx {
            return Err(Error::InvalidInput {
                what: "objective's Hessian pattern differs from the one the solver was built for"
                    .into(),
            });
        }
        check_x(x, dim)?;

        let mut rep = SolveReport {
            converged: false,
            stop: StopReason::MaxIterations,
            iterations: 0,
            gradient_inf: f64::NAN,
            energy: f64::NAN,
            factorizations: 0,
            max_shift: 0.0,
            final_shift: 0.0,
            lowest_eigenvalue: None,
            reused_factor_steps: 0,
            orientation_rejections: 0,
            seconds: 0.0,
        };
        self.orientation_rejections = 0;
        self.inverted_start = if self.opts.keep_orientation {
            obj.inverted_count(x)
        } else {
            0
        };
        let mut f = obj.gradient(x, &mut self.g_full);
        gather(&self.g_full, &self.free, &mut self.g);
        let mut ginf = norm_inf(&self.g);
        let mut tau_prev = 0.0f64;
        let mut hold = 0u32;
        if f.is_finite() && ginf.is_finite() {
            (f, ginf) = self.reuse_factor_steps(obj, x, f, ginf, &mut rep);
        }
        let stop = if !f.is_finite() || !ginf.is_finite() {
            StopReason::NonFinite
        } else {
            loop {
                if ginf <= self.opts.gradient_tol {
                    break StopReason::GradientTolerance;
                }
                if rep.iterations >= self.opts.max_iterations {
                    break StopReason::MaxIterations;
                }
                if !self.eval_hessian(obj, x) {
                    break StopReason::NonFinite;
                }
                let sc = self.shift_scale();
                // Lower the shift tenfold per iteration, except for two iterations after a
                // lowering failed (each failure costs a factorisation).
                let mut tau_try = if hold > 0 {
                    tau_prev
                } else if tau_prev / 10.0 >= sc.tau_min {
                    tau_prev / 10.0
                } else {
                    0.0
                };
                let lowering = tau_try < tau_prev;
                hold = hold.saturating_sub(1);
                let mut accepted = None;
                for attempt in 0..=LINE_SEARCH_RETRIES {
                    let before = rep.factorizations;
                    let tau =
                        self.factorize_shifted(tau_try, sc, tau_prev, &mut rep.factorizations)?;
                    if attempt == 0 && lowering && rep.factorizations - before > 1 {
                        hold = 2;
                    }
                    let Some(factor) = self.factor.as_mut() else {
                        // No free dofs: ginf = 0 and we stopped above.
                        break;
                    };
                    for (d, g) in self.d.iter_mut().zip(&self.g) {
                        *d = -g;
                    }
                    factor.solve(&mut self.d);
                    let gd = dot(&self.g, &self.d);
                    tau_try = (tau * 100.0).max(1e-4 * sc.scale);
                    if !all_finite(&self.d) || gd.is_nan() || gd >= 0.0 {
                        continue;
                    }
                    // dᵀ(H + τI)d = −gᵀd, so the model curvature dᵀHd comes for free.
                    let dhd = -gd - tau * dot(&self.d, &self.d);
                    if let Step::Accepted(f_new) = self.line_search(obj, x, f, gd, dhd) {
                        accepted = Some((f_new, tau));
                        break;
                    }
                }
                let Some((f_new, tau)) = accepted else {
                    break StopReason::LineSearchFailed;
                };
                f = f_new;
                tau_prev = tau;
                rep.max_shift = rep.max_shift.max(tau);
                rep.final_shift = tau;
                rep.iterations += 1;
                ginf = norm_inf(&self.g);
            }
        };
        rep.stop = stop;
        rep.converged = stop == StopReason::GradientTolerance;
        rep.energy = f;
        rep.gradient_inf = ginf;
        if self.opts.lowest_eigenvalue && stop != StopReason::NonFinite {
            rep.lowest_eigenvalue =
                self.lowest_eigenvalue(obj, x, tau_prev, &mut rep.factorizations);
        }
        rep.seconds = t0.elapsed().as_secs_f64();
        rep.orientation_rejections = self.orientation_rejections;
        Ok(rep)
    }

    /// The chord steps of [`Newton::set_reuse_factor`]: from `x` (energy `f`, ‖g‖∞ `ginf`,
    /// `self.g` current), steps with the factorisation held, while they contract ‖g‖∞ by
    /// [`REUSE_CONTRACTION`]; returns the new energy and ‖g‖∞ (`x`, `self.g` updated).
    fn reuse_factor_steps(
        &mut self,
        obj: &impl Objective,
        x: &mut [f64],
        mut f: f64,
        mut ginf: f64,
        rep: &mut SolveReport,
    ) -> (f64, f64) {
        let Some(tau) = self.factor_shift else {
            return (f, ginf);
        };
        for _ in 0..self.reuse_steps {
            if ginf <= self.opts.gradient_tol || rep.iterations >= self.opts.max_iterations {
                break;
            }
            let Some(factor) = self.factor.as_mut() else {
                break;
            };
            for (d, g) in self.d.iter_mut().zip(&self.g) {
                *d = -g;
            }
            factor.solve(&mut self.d);
            let gd = dot(&self.g, &self.d);
            if !all_finite(&self.d) || gd.is_nan() || gd >= 0.0 {
                break;
            }
            // The held matrix's curvature along d, the line search's model.
            let dhd = -gd - tau * dot(&self.d, &self.d);
            let Step::Accepted(f_new) = self.line_search(obj, x, f, gd, dhd) else {
                break;
            };
            f = f_new;
            let g_new = norm_inf(&self.g);
            rep.iterations += 1;
            rep.reused_factor_steps += 1;
            let contracted = g_new <= REUSE_CONTRACTION * ginf;
            ginf = g_new;
            if !contracted {
                break;
            }
        }
        (f, ginf)
    }

    /// Fills `h_red` with the reduced Hessian at `x`; `false` if it is not finite.
    fn eval_hessian(&mut self, obj: &impl Objective, x: &[f64]) -> bool {
        obj.hessian_values(x, &mut self.h_full);
        for (h, &k) in self.h_red.iter_mut().zip(&self.reduced.map) {
            *h = self.h_full[k];
        }
        all_finite(&self.h_red)
    }

    fn shift_scale(&self) -> ShiftScale {
        let mut max_abs = 0.0f64;
        let mut min_diag = f64::INFINITY;
        for &k in &self.reduced.diag {
            max_abs = max_abs.max(self.h_red[k].abs());
            min_diag = min_diag.min(self.h_red[k]);
        }
        let scale = if max_abs > 0.0 { max_abs } else { 1.0 };
        let tau_min = SHIFT_MIN_REL * scale;
        let tau_first = if min_diag <= 0.0 {
            -min_diag + 1e-3 * scale
        } else {
            tau_min
        };
        ShiftScale {
            scale,
            tau_min,
            tau_first,
        }
    }

    /// Factorises H + τI (H = `h_red`) for τ = `tau_start` and, on failure, larger shifts;
    /// returns the τ that succeeded. Shifts that cannot succeed (τ ≤ −min H_ii) are skipped.
    ///
    /// After a failure at τ = 0 the next shift is max(τ_first, `hint`) (`hint` = a shift known
    /// to have worked nearby, or 0), then it grows by [`SHIFT_GROWTH`].
    fn factorize_shifted(
        &mut self,
        tau_start: f64,
        sc: ShiftScale,
        hint: f64,
        count: &mut usize,
    ) -> Result<f64, Error> {
        let Some(factor) = self.factor.as_mut() else {
            return Ok(0.0);
        };
        let mut tau = tau_start;
        if tau > 0.0 && tau < sc.tau_first {
            tau = sc.tau_first;
        }
        for _ in 0..MAX_FACTOR_ATTEMPTS {
            self.h_fac.copy_from_slice(&self.h_red);
            for &k in &self.reduced.diag {
                self.h_fac[k] += tau;
            }
            *count += 1;
            if factor.factorize(&self.reduced.pattern, &self.h_fac) {
                self.factor_shift = Some(tau);
                return Ok(tau);
            }
            self.factor_shift = None;
            tau = if tau == 0.0 {
                sc.tau_first.max(hint)
            } else {
                (tau * SHIFT_GROWTH).max(sc.tau_first)
            };
        }
        Err(Error::LinearAlgebra {
            what: format!(
                "H + τI not positive definite even for τ = {tau:e} (max |H_ii| = {:e})",
                sc.scale
            ),
        })
    }

    /// Backtracking along `d` from `x` (energy `f`, slope `gd` = gᵀd < 0, model curvature
    /// `dhd` = dᵀHd). On acceptance `x`, `g` (and `g_full`) hold the new point.
    fn line_search(
        &mut self,
        obj: &impl Objective,
        x: &mut [f64],
        f: f64,
        gd: f64,
        dhd: f64,
    ) -> Step {
        let gnorm = norm2(&self.g);
        let dinf = norm_inf(&self.d);
        let xinf = norm_inf(x).max(1.0);
        let mut alpha = 1.0f64;
        for _ in 0..MAX_BACKTRACK {
            if alpha * dinf <= f64::EPSILON * xinf {
                break; // the step no longer changes x
            }
            self.x_trial.copy_from_slice(x);
            for (&i, &d) in self.free.iter().zip(&self.d) {
                self.x_trial[i] += alpha * d;
            }
            if self.opts.keep_orientation && obj.inverted_count(&self.x_trial) > self.inverted_start
            {
                self.orientation_rejections += 1;
                alpha *= 0.5;
                continue;
            }
            let ft = obj.gradient(&self.x_trial, &mut self.g_trial_full);
            gather(&self.g_trial_full, &self.free, &mut self.g_trial);
            if !(ft.is_finite() && all_finite(&self.g_trial)) {
                alpha *= 0.1;
                continue;
            }
            let df = ft - f;
            let noise = energy_noise(f, ft);
            let armijo = df <= ARMIJO_C1 * alpha * gd;
            let accept = armijo || {
                let pred = alpha * gd + 0.5 * alpha * alpha * dhd;
                // Energy change below what F resolves (or, for the full step, a predicted
                // change below it and an observed one not far above): judge by ‖g‖₂.
                self.roundoff_acceptance
                    && (df.abs() <= noise
                        || (alpha == 1.0 && pred.abs() <= noise && df <= 1e3 * noise))
                    && norm2(&self.g_trial) < gnorm
            };
            if accept {
                x.copy_from_slice(&self.x_trial);
                std::mem::swap(&mut self.g, &mut self.g_trial);
                std::mem::swap(&mut self.g_full, &mut self.g_trial_full);
                return Step::Accepted(ft);
            }
            alpha = if df > noise {
                // Minimiser of the quadratic through f, gd and ft, safeguarded.
                let aq = -gd * alpha * alpha / (2.0 * (df - gd * alpha));
                aq.clamp(0.1 * alpha, 0.5 * alpha)
            } else {
                0.5 * alpha
            };
        }
        Step::Failed
    }

    /// Factorises the reduced Hessian at `x` — unshifted when it is positive definite, else
    /// with the first shift τ that succeeds (from τ_first upwards, as in [`Newton::minimize`])
    /// — and returns that shift (0 without free dofs). The factor stays for
    /// [`Newton::solve_factored`] and [`Newton::lowest_eigenvalue_at`] until the next
    /// `minimize` or `factorize_at`.
    ///
    /// Errors: `x` of the wrong length or not finite, a Hessian that is not finite
    /// ([`Error::InvalidInput`]), or no shift that can be factorised ([`Error::LinearAlgebra`]).
    pub fn factorize_at(&mut self, obj: &impl Objective, x: &[f64]) -> Result<f64, Error> {
        check_x(x, self.pattern.n)?;
        if self.free.is_empty() {
            return Ok(0.0);
        }
        if !self.eval_hessian(obj, x) {
            self.factor_shift = None;
            return Err(Error::InvalidInput {
                what: "the Hessian at x is not finite".into(),
            });
        }
        let sc = self.shift_scale();
        let mut count = 0;
        self.factorize_shifted(0.0, sc, 0.0, &mut count)
    }

    /// The lowest eigenvalue of the reduced Hessian at `x` (the estimate described on
    /// [`Newton`]), for a point reached some other way than by [`Newton::minimize`] with the
    /// option on — a continuation asks for it only at the states it accepts. Leaves the
    /// factorisation of [`Newton::factorize_at`] behind. `None` without free dofs or when the
    /// iteration breaks down.
    ///
    /// Errors: as [`Newton::factorize_at`].
    pub fn lowest_eigenvalue_at(
        &mut self,
        obj: &impl Objective,
        x: &[f64],
    ) -> Result<Option<f64>, Error> {
        self.factorize_at(obj, x)?;
        Ok(self.lanczos_lowest())
    }

    /// Factorises H + `shift`·I on the free dofs at `x` for exactly this shift (no search):
    /// `Ok(true)` when it is numerically positive definite, `Ok(false)` (and no factorisation
    /// held) when a pivot is not positive. For shift-invert iterations
    /// ([`crate::spectrum`]), which then solve with [`Newton::solve_shifted`].
    ///
    /// Errors: as [`Newton::factorize_at`], and a shift that is not finite
    /// ([`Error::InvalidParameter`]).
    pub fn factorize_shifted_at(
        &mut self,
        obj: &impl Objective,
        x: &[f64],
        shift: f64,
    ) -> Result<bool, Error> {
        if !shift.is_finite() {
            return Err(Error::InvalidParameter {
                name: "shift",
                value: shift,
                allowed: "a finite number",
            });
        }
        check_x(x, self.pattern.n)?;
        if self.free.is_empty() {
            return Ok(true);
        }
        if !self.eval_hessian(obj, x) {
            self.factor_shift = None;
            return Err(Error::InvalidInput {
                what: "the Hessian at x is not finite".into(),
            });
        }
        let Some(factor) = self.factor.as_mut() else {
            return Ok(true);
        };
        self.h_fac.copy_from_slice(&self.h_red);
        for &k in &self.reduced.diag {
            self.h_fac[k] += shift;
        }
        let ok = factor.factorize(&self.reduced.pattern, &self.h_fac);
        self.factor_shift = ok.then_some(shift);
        Ok(ok)
    }

    /// Solves (H + τI) y = `rhs` on the free dofs with the factorisation the solver holds,
    /// whatever its shift τ ([`Newton::factor_shift`]): `rhs` (full length) is overwritten with
    /// y, zero on the fixed dofs. Returns `false`, leaving `rhs` unchanged, without a
    /// factorisation or when `rhs` has the wrong length.
    pub fn solve_shifted(&mut self, rhs: &mut [f64]) -> bool {
        if rhs.len() != self.pattern.n || self.factor_shift.is_none() {
            return false;
        }
        let Some(factor) = self.factor.as_mut() else {
            rhs.fill(0.0);
            return true;
        };
        let mut y: Vec<f64> = self.free.iter().map(|&i| rhs[i]).collect();
        factor.solve(&mut y);
        rhs.fill(0.0);
        for (&i, v) in self.free.iter().zip(y) {
            rhs[i] = v;
        }
        true
    }

    /// Shift τ of the factorisation the solver holds now (0 = the Hessian itself, positive
    /// definite); `None` before the first or after a failed one.
    pub fn factor_shift(&self) -> Option<f64> {
        if self.free.is_empty() {
            return Some(0.0);
        }
        self.factor_shift
    }

    /// Solves H y = `rhs` on the free dofs with the factorisation left by the last
    /// factorisation (a Newton step or [`Newton::factorize_at`]), provided it was not shifted:
    /// `rhs` (full length) is overwritten with y, zero on the fixed dofs. Returns `false`, leaving
    /// `rhs` unchanged, when there is no unshifted factorisation (the Hessian there was not
    /// positive definite) or `rhs` has the wrong length.
    pub fn solve_factored(&mut self, rhs: &mut [f64]) -> bool {
        self.factor_shift == Some(0.0) && self.solve_shifted(rhs)
    }

    /// The lowest-eigenvalue estimate described on [`Newton`].
    fn lowest_eigenvalue(
        &mut self,
        obj: &impl Objective,
        x: &[f64],
        hint: f64,
        count: &mut usize,
    ) -> Option<f64> {
        let n = self.free.len();
        if n == 0 || !self.eval_hessian(obj, x) {
            return None;
        }
        let sc = self.shift_scale();
        self.factorize_shifted(0.0, sc, hint, count).ok()?;
        self.lanczos_lowest()
    }

    /// Lanczos on the inverse of the factorised H + τI (`h_red` holding H): the Rayleigh
    /// quotient with H of the Ritz vector for the eigenvalue nearest −τ.
    fn lanczos_lowest(&mut self) -> Option<f64> {
        let n = self.free.len();
        if n == 0 || self.factor_shift.is_none() {
            return None;
        }
        let factor = self.factor.as_mut()?;
        let m = LANCZOS_STEPS.min(n);
        // Deterministic, structure-free start vector (splitmix64 hash of the index).
        let mut v0: Vec<f64> = (0..n as u64)
            .map(|i| {
                let mut z = i.wrapping_add(0x9E37_79B9_7F4A_7C15);
                z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
                z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
                z ^= z >> 31;
                (z >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            })
            .collect();
        let nv = norm2(&v0);
        if nv.is_nan() || nv <= 0.0 {
            return None;
        }
        v0.iter_mut().for_each(|a| *a /= nv);
        let mut basis: Vec<Vec<f64>> = vec![v0];
        let mut alphas: Vec<f64> = Vec::with_capacity(m);
        let mut betas: Vec<f64> = Vec::with_capacity(m);
        let mut ritz: Option<DVecRitz> = None;
        let mut theta_prev = f64::NAN;
        for j in 0..m {
            let mut w = basis[j].clone();
            factor.solve(&mut w);
            if !all_finite(&w) {
                break;
            }
            let a = dot(&w, &basis[j]);
            // Full re-orthogonalisation (twice is enough), which also removes the three-term
            // recurrence's α v_j and β v_{j−1}.
            for _ in 0..2 {
                for v in &basis {
                    let c = dot(&w, v);
                    w.iter_mut().zip(v).for_each(|(wi, vi)| *wi -= c * vi);
                }
            }
            alphas.push(a);
            let b = norm2(&w);
            let r = tridiag_top(&alphas, &betas)?;
            let theta = r.theta;
            let resid = b * r.s.last().copied().unwrap_or(0.0).abs();
            ritz = Some(r);
            let breakdown = b.is_nan() || b <= 1e-14 * theta.abs();
            // The Ritz value converges quadratically in the residual; a change below 1e-9 of
            // it between two steps leaves it (and so the eigenvalue 1/θ − τ) far more accurate
            // than the stability test needs.
            let settled = (theta - theta_prev).abs() <= 1e-9 * theta.abs();
            theta_prev = theta;
            if breakdown || settled || resid <= 1e-13 * theta.abs() || j + 1 == m {
                break;
            }
            w.iter_mut().for_each(|wi| *wi /= b);
            betas.push(b);
            basis.push(w);
        }
        let r = ritz?;
        let mut y = vec![0.0; n];
        for (v, &s) in basis.iter().zip(&r.s) {
            y.iter_mut().zip(v).for_each(|(yi, vi)| *yi += s * vi);
        }
        let yy = dot(&y, &y);
        if yy.is_nan() || yy <= 0.0 {
            return None;
        }
        let mut hy = vec![0.0; n];
        self.reduced.pattern.mul_vec(&self.h_red, &y, &mut hy);
        let lambda = dot(&y, &hy) / yy;
        lambda.is_finite().then_some(lambda)
    }
}

/// The largest Ritz value of a Lanczos tridiagonal matrix and its eigenvector.
struct DVecRitz {
    theta: f64,
    s: Vec<f64>,
}

/// Largest eigenpair of the symmetric tridiagonal matrix with diagonal `alphas` and
/// off-diagonal `betas` (`betas.len() + 1 == alphas.len()`).
fn tridiag_top(alphas: &[f64], betas: &[f64]) -> Option<DVecRitz> {
    let k = alphas.len();
    let t = DMatrix::from_fn(k, k, |i, j| {
        if i == j {
            alphas[i]
        } else if i == j + 1 {
            betas[j]
        } else if j == i + 1 {
            betas[i]
        } else {
            0.0
        }
    });
    let eig = SymmetricEigen::try_new(t, f64::EPSILON, 10_000)?;
    let (imax, &theta) = eig
        .eigenvalues
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))?;
    let s = eig.eigenvectors.column(imax).iter().copied().collect();
    Some(DVecRitz { theta, s })
}

#[cfg(test)]
mod tests {
    use super::super::test_objectives::{
        Chain, Grid, max_diff, no_site, rosenbrock, tridiagonal_quadratic,
    };
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn opts(tol: f64) -> NewtonOptions {
        NewtonOptions {
            gradient_tol: tol,
            ..Default::default()
        }
    }

    fn solve(obj: &impl Objective, o: NewtonOptions, x: &mut [f64]) -> SolveReport {
        let mut newton = Newton::new(obj, o).unwrap();
        newton.minimize(obj, x).unwrap()
    }

    /// Sites F = Σ (x_i + 1)², minimum at x = −1, with every x_i ≤ 0 counted as an inverted
    /// element: the plain solver steps straight to the minimum; told to keep orientation, it
    /// rejects each trial that crosses zero (one step length for all sites), never leaves
    /// x > 0, and stops unconverged against the boundary (the minimum is on the other side),
    /// with the rejections counted. A start that already has
    /// "inverted" sites may keep them: only new ones are refused.
    #[test]
    fn keep_orientation_refuses_trial_points_that_invert_elements() {
        struct Sided<O>(O);
        impl<O: Objective> Objective for Sided<O> {
            fn dim(&self) -> usize {
                self.0.dim()
            }
            fn energy(&self, x: &[f64]) -> f64 {
                self.0.energy(x)
            }
            fn gradient(&self, x: &[f64], g: &mut [f64]) -> f64 {
                self.0.gradient(x, g)
            }
            fn hessian_pattern(&self) -> &SparsePattern {
                self.0.hessian_pattern()
            }
            fn hessian_values(&self, x: &[f64], values: &mut [f64]) {
                self.0.hessian_values(x, values)
            }
            fn inverted_count(&self, x: &[f64]) -> usize {
                x.iter().filter(|&&v| v <= 0.0).count()
            }
        }
        let obj = Sided(Chain::new(
            3,
            0.0,
            |_, x: f64| ((x + 1.0) * (x + 1.0), 2.0 * (x + 1.0), 2.0),
            |_, _, _| (0.0, [0.0; 2], [0.0; 3]),
        ));
        let keep = NewtonOptions {
            keep_orientation: true,
            max_iterations: 30,
            ..opts(1e-10)
        };
        let mut x = vec![1.0, 2.0, 0.5];
        let plain = solve(&obj, opts(1e-10), &mut x);
        assert!(
            plain.converged && plain.orientation_rejections == 0,
            "{plain:?}"
        );
        assert!(x.iter().all(|&v| (v + 1.0).abs() < 1e-12), "{x:?}");
        let mut x = vec![1.0, 2.0, 0.5];
        let rep = solve(&obj, keep.clone(), &mut x);
        assert!(!rep.converged && rep.orientation_rejections > 0, "{rep:?}");
        // Stopped against the boundary: every site still positive, the one that got there
        // first (its step is the shortest) at zero's doorstep.
        assert!(x.iter().all(|&v| v > 0.0) && x[2] < 1e-6, "{x:?}");
        // One site starts on the far side: it may stay there (and reach its minimum); the
        // others may not cross.
        let mut x = vec![-0.5, 2.0, 0.5];
        let rep = solve(&obj, keep, &mut x);
        assert!(!rep.converged && rep.orientation_rejections > 0, "{rep:?}");
        assert!(x[1] > 0.0 && x[2] > 0.0 && x[0] <= 0.0, "{x:?}");
    }

    /// A factor over its memory budget is a typed error from `Newton::new`, stating the bytes
    /// it needs (the factor's entries × 8 plus the workspace), before any numeric storage; at
    /// exactly that budget it is built.
    #[test]
    fn a_factor_over_its_memory_budget_is_refused_before_allocation() {
        let obj = rosenbrock(200);
        let o = |b| NewtonOptions {
            max_factor_bytes: Some(b),
            ..opts(1e-10)
        };
        let need = match Newton::new(&obj, o(1000)) {
            Err(Error::TooLarge { bytes, limit, what }) => {
                assert_eq!(limit, 1000);
                assert!(what.contains("200 unknowns"), "{what}");
                bytes
            }
            other => panic!("{other:?}"),
        };
        let nt = Newton::new(&obj, o(need)).unwrap();
        assert!(need >= 8 * nt.factor_nnz() as u64 && nt.factor_nnz() >= 200);
        assert!(matches!(
            Newton::new(&obj, o(need - 1)),
            Err(Error::TooLarge { .. })
        ));
        // The default budget (the memory the system reports available) admits it.
        assert!(Newton::new(&obj, opts(1e-10)).is_ok());
        assert!(available_memory().is_none_or(|m| m > need));
    }

    #[test]
    fn chained_rosenbrock_to_all_ones() {
        let n = 30;
        let obj = rosenbrock(n);
        let mut x = vec![0.0; n];
        let rep = solve(&obj, opts(1e-10), &mut x);
        eprintln!("rosenbrock: {rep:?}");
        assert!(rep.converged, "{rep:?}");
        assert_eq!(rep.stop, StopReason::GradientTolerance);
        assert!(rep.gradient_inf <= 1e-10);
        assert!(max_diff(&x, &vec![1.0; n]) <= 1e-8, "{x:?}");
        assert!(rep.energy <= 1e-20);
        let lam = rep.lowest_eigenvalue.unwrap();
        assert!(lam > 0.0, "minimum must be stable: {lam}");
    }

    /// Reusing the factor held at the minimum: from a nearby start the chord steps alone reach
    /// the tolerance (no new factorisation) and land on the same minimum as full Newton; from a
    /// far start with a factor made far away, the solver falls back to Newton steps and still
    /// converges to the same point.
    #[test]
    fn reused_factor_steps_converge_to_the_newton_minimum() {
        let n = 30;
        let obj = rosenbrock(n);
        let o = NewtonOptions {
            lowest_eigenvalue: false,
            ..opts(1e-10)
        };
        let ones = vec![1.0; n];
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let near: Vec<f64> = ones
            .iter()
            .map(|v| v + 1e-3 * rng.random_range(-1.0..1.0))
            .collect();

        // Near: the factor of H(x*) serves every step.
        let mut newton = Newton::new(&obj, o.clone()).unwrap();
        newton.set_reuse_factor(8);
        assert_eq!(newton.factorize_at(&obj, &ones).unwrap(), 0.0);
        let mut x = near.clone();
        let rep = newton.minimize(&obj, &mut x).unwrap();
        assert!(rep.converged, "{rep:?}");
        assert_eq!(rep.factorizations, 0, "{rep:?}");
        assert!(rep.reused_factor_steps >= 1 && rep.reused_factor_steps == rep.iterations);
        assert!(max_diff(&x, &ones) <= 1e-8, "{x:?}");
        // Without reuse: the same minimum, with factorisations.
        let mut plain = Newton::new(&obj, o.clone()).unwrap();
        let mut y = near.clone();
        let rp = plain.minimize(&obj, &mut y).unwrap();
        assert!(rp.converged && rp.factorizations >= 1 && rp.reused_factor_steps == 0);
        assert!(max_diff(&x, &y) <= 1e-8);

        // Far: a factor made at another point contracts too slowly and Newton takes over.
        let mut newton = Newton::new(&obj, o).unwrap();
        newton.set_reuse_factor(8);
        let far = vec![-0.5; n];
        newton.factorize_at(&obj, &far).unwrap();
        let mut z = vec![0.0; n];
        let rep = newton.minimize(&obj, &mut z).unwrap();
        assert!(rep.converged, "{rep:?}");
        assert!(rep.factorizations >= 1, "{rep:?}");
        assert!(rep.reused_factor_steps < rep.iterations, "{rep:?}");
        assert!(max_diff(&z, &ones) <= 1e-8, "{z:?}");
    }

    /// Translation-invariant chain of nonlinear 1D springs of rest length 0.7.
    fn springs(n: usize) -> impl Objective {
        Chain::new(n, 0.0, no_site, |_, a: f64, b: f64| {
            let e = b - a - 0.7;
            let g = e + e * e * e;
            let h = 1.0 + 3.0 * e * e;
            (0.5 * e * e + 0.25 * e.powi(4), [-g, g], [h, -h, h])
        })
    }

    #[test]
    fn zero_mode_is_gauge_fixed_by_one_dof() {
        let n = 40;
        let obj = springs(n);
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let x0: Vec<f64> = (0..n)
            .map(|i| 0.3 + 0.5 * i as f64 + rng.random_range(-0.2..0.2))
            .collect();
        let mut x = x0.clone();
        let o = NewtonOptions {
            fixed: vec![0],
            ..opts(1e-10)
        };
        let rep = solve(&obj, o, &mut x);
        eprintln!("springs fixed: {rep:?}");
        assert!(rep.converged, "{rep:?}");
        assert_eq!(x[0], x0[0], "fixed dof moved");
        let exact: Vec<f64> = (0..n).map(|i| x0[0] + 0.7 * i as f64).collect();
        assert!(max_diff(&x, &exact) <= 1e-10);
        // Reduced Hessian = path Laplacian with node 0 removed: diag (2, …, 2, 1), off −1.
        let lam = rep.lowest_eigenvalue.unwrap();
        let exact_lam = 2.0 - 2.0 * (std::f64::consts::PI / (2 * n - 1) as f64).cos();
        assert!((lam - exact_lam).abs() <= 1e-10, "{lam} vs {exact_lam}");

        // Without the gauge fixing the Hessian is singular; the shifted factorisation copes
        // and the zero mode shows up as λ_min ≈ 0.
        let mut y = x0.clone();
        let rep = solve(&obj, opts(1e-10), &mut y);
        eprintln!("springs free: {rep:?}");
        assert!(rep.converged, "{rep:?}");
        for i in 1..n {
            assert!((y[i] - y[i - 1] - 0.7).abs() <= 1e-10);
        }
        assert!(rep.lowest_eigenvalue.unwrap().abs() <= 1e-8);
    }

    /// Σ (x_i² − 1)² + ½ Σ (x_i² − x_{i+1}²)²: minima at every x ∈ {±1}ⁿ, Hessian −4I at 0.
    fn double_well(n: usize) -> impl Objective {
        Chain::new(
            n,
            0.0,
            |_, x: f64| {
                let u = x * x - 1.0;
                (u * u, 4.0 * x * u, 12.0 * x * x - 4.0)
            },
            |_, a: f64, b: f64| {
                let beta = 0.5;
                let u = a * a - b * b;
                (
                    beta * u * u,
                    [4.0 * beta * a * u, -4.0 * beta * b * u],
                    [
                        beta * (8.0 * a * a + 4.0 * u),
                        -8.0 * beta * a * b,
                        beta * (8.0 * b * b - 4.0 * u),
                    ],
                )
            },
        )
    }

    #[test]
    fn indefinite_start_reaches_a_minimum_monotonically() {
        let n = 50;
        let obj = double_well(n);
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let x0: Vec<f64> = (0..n).map(|_| 1e-3 * rng.random_range(-1.0..1.0)).collect();

        // Plain Newton goes uphill here: d = −H⁻¹g has gᵀd > 0.
        let mut g = vec![0.0; n];
        let f0 = obj.gradient(&x0, &mut g);
        let p = obj.hessian_pattern().clone();
        let mut hv = vec![0.0; p.nnz()];
        obj.hessian_values(&x0, &mut hv);
        let h = DMatrix::from_fn(n, n, |i, j| p.find(i, j).map_or(0.0, |k| hv[k]));
        let d = h
            .lu()
            .solve(&-nalgebra::DVector::from_column_slice(&g))
            .unwrap();
        let gd: f64 = g.iter().zip(d.iter()).map(|(a, b)| a * b).sum();
        assert!(
            gd > 0.0,
            "plain Newton direction should be uphill, gᵀd = {gd}"
        );

        let mut x = x0.clone();
        let rep = solve(&obj, opts(1e-10), &mut x);
        eprintln!("double well: {rep:?}");
        assert!(rep.converged, "{rep:?}");
        assert!(rep.max_shift > 1.0);
        // The shift decays (tenfold per iteration, held for two iterations after a lowering
        // that failed) once the Hessian is positive definite.
        assert!(rep.final_shift < 1e-6 * rep.max_shift, "{rep:?}");
        for &xi in &x {
            assert!((xi.abs() - 1.0).abs() <= 1e-8, "{xi}");
        }
        assert!(rep.lowest_eigenvalue.unwrap() > 1.0);

        // Energy after k iterations (the solver is deterministic): non-increasing, up to the
        // round-off band of the gradient-norm acceptance.
        let mut energies = vec![f0];
        for k in 1..=rep.iterations {
            let mut xk = x0.clone();
            let o = NewtonOptions {
                max_iterations: k,
                lowest_eigenvalue: false,
                ..opts(1e-10)
            };
            let r = solve(&obj, o, &mut xk);
            assert_eq!(r.iterations, k);
            energies.push(r.energy);
        }
        eprintln!("double well energies: {energies:?}");
        for w in energies.windows(2) {
            assert!(w[1] <= w[0] + energy_noise(w[0], w[1]), "{energies:?}");
        }
        assert!(energies[0] - energies[energies.len() - 1] > 1.0);
    }

    #[test]
    fn stiff_curvatures_from_1e_minus_3_to_1e7() {
        let n = 41;
        let obj = Chain::new(
            n,
            0.0,
            move |i, x: f64| {
                let c = 10f64.powf(-3.0 + 10.0 * i as f64 / (n - 1) as f64);
                let e = x - 1.0 - 0.01 * i as f64;
                (
                    c * (0.5 * e * e + 0.25 * e.powi(4)),
                    c * (e + e.powi(3)),
                    c * (1.0 + 3.0 * e * e),
                )
            },
            |_, a: f64, b: f64| {
                let k = 1e-3;
                (
                    0.5 * k * (b - a).powi(2),
                    [k * (a - b), k * (b - a)],
                    [k, -k, k],
                )
            },
        );
        let mut x = vec![0.0; n];
        let rep = solve(&obj, opts(1e-8), &mut x);
        eprintln!("stiff: {rep:?}");
        assert!(rep.converged, "{rep:?}");
        assert!(rep.gradient_inf <= 1e-8);
        let lam = rep.lowest_eigenvalue.unwrap();
        assert!(lam > 0.0 && lam < 2e-3, "{lam}");
    }

    /// F = 20 + Σ c (½ e² + ¼ e⁴), e = x − 1, c = 1e4: near the minimum the energy change of a
    /// step is far below one ulp of 20.
    fn offset_quadratic(n: usize) -> impl Objective {
        Chain::new(
            n,
            20.0,
            |_, x: f64| {
                let c = 1e4;
                let e = x - 1.0;
                (
                    c * (0.5 * e * e + 0.25 * e.powi(4)),
                    c * (e + e.powi(3)),
                    c * (1.0 + 3.0 * e * e),
                )
            },
            |_, _, _| (0.0, [0.0; 2], [0.0; 3]),
        )
    }

    #[test]
    fn roundoff_regime_needs_the_gradient_norm_test() {
        let n = 5;
        let obj = offset_quadratic(n);
        // Warm start 1e-10 off the minimum: ‖g‖∞ = 1e-6 > tol, while F − 20 = 5e-17 is below
        // one ulp of 20 (3.6e-15), so F(x) == F(x + d) == 20 exactly.
        let x0: Vec<f64> = (0..n)
            .map(|i| 1.0 + 1e-10 * (1.0 + i as f64 / n as f64))
            .collect();
        assert_eq!(obj.energy(&x0), obj.energy(&vec![1.0; n]));

        let o = NewtonOptions {
            lowest_eigenvalue: false,
            ..opts(1e-8)
        };
        let mut armijo_only = Newton::new(&obj, o.clone()).unwrap();
        armijo_only.roundoff_acceptance = false;
        let mut x = x0.clone();
        let rep = armijo_only.minimize(&obj, &mut x).unwrap();
        eprintln!("armijo only: {rep:?}");
        assert!(!rep.converged);
        assert_eq!(rep.stop, StopReason::LineSearchFailed);
        assert!(rep.gradient_inf > 1e-8);
        assert_eq!(x, x0, "no step may be accepted");

        let mut x = x0.clone();
        let rep = solve(&obj, o.clone(), &mut x);
        eprintln!("full method: {rep:?}");
        assert!(rep.converged, "{rep:?}");
        assert!(rep.gradient_inf <= 1e-8);
        assert!(max_diff(&x, &vec![1.0; n]) <= 1e-12);

        // From far away the full method also gets there.
        let mut x: Vec<f64> = (0..n).map(|i| 1.5 - 0.2 * i as f64).collect();
        let rep = solve(&obj, o, &mut x);
        eprintln!("full method, cold: {rep:?}");
        assert!(rep.converged, "{rep:?}");
    }

    #[test]
    fn lowest_eigenvalue_of_the_tridiagonal_laplacian() {
        let n = 100;
        let pi = std::f64::consts::PI;
        let lam = |k: usize| 2.0 - 2.0 * (k as f64 * pi / (n + 1) as f64).cos();
        let obj = tridiagonal_quadratic(n, 0.0);
        let mut x = vec![0.0; n];
        let rep = solve(&obj, opts(1e-10), &mut x);
        eprintln!("tridiagonal: {rep:?}");
        assert!(rep.converged);
        let est = rep.lowest_eigenvalue.unwrap();
        eprintln!(
            "λ_min est {est:e} exact {:e} diff {:e}",
            lam(1),
            est - lam(1)
        );
        assert!((est - lam(1)).abs() <= 1e-8);

        // Shifted between λ1 and λ2: indefinite and unbounded below. Newton must still step
        // (downhill, with τ > 0) and the estimate is the negative λ1 − σ.
        let sigma = 0.5 * (lam(1) + lam(2));
        let obj = tridiagonal_quadratic(n, sigma);
        let mut x = vec![0.0; n];
        let o = NewtonOptions {
            max_iterations: 2,
            ..opts(1e-10)
        };
        let rep = solve(&obj, o, &mut x);
        eprintln!("shifted tridiagonal: {rep:?}");
        assert!(!rep.converged);
        assert_eq!(rep.stop, StopReason::MaxIterations);
        assert_eq!(rep.iterations, 2);
        assert!(rep.max_shift > 0.0);
        assert!(rep.energy < -1.0);
        let est = rep.lowest_eigenvalue.unwrap();
        eprintln!("indefinite λ_min est {est:e} exact {:e}", lam(1) - sigma);
        assert!((est - (lam(1) - sigma)).abs() <= 1e-8);
    }

    #[test]
    fn factorize_at_solves_with_the_hessian_and_reports_its_shift() {
        let n = 40;
        let pi = std::f64::consts::PI;
        let lam = |k: usize| 2.0 - 2.0 * (k as f64 * pi / (n + 1) as f64).cos();
        let obj = tridiagonal_quadratic(n, 0.0);
        let mut newton = Newton::new(&obj, opts(1e-10)).unwrap();
        let x = vec![0.3; n];
        let b0: Vec<f64> = (0..n).map(|i| (0.7 * i as f64).sin()).collect();
        // Nothing factorised yet: no solve.
        let mut b = b0.clone();
        assert!(!newton.solve_factored(&mut b));
        assert_eq!(b, b0);
        assert!(newton.factor_shift().is_none());
        assert_eq!(newton.factorize_at(&obj, &x).unwrap(), 0.0);
        assert_eq!(newton.factor_shift(), Some(0.0));
        assert!(newton.solve_factored(&mut b));
        // A y = b0 with A = tridiag(−1, 2, −1).
        for i in 0..n {
            let left = if i > 0 { b[i - 1] } else { 0.0 };
            let right = if i + 1 < n { b[i + 1] } else { 0.0 };
            let r = 2.0 * b[i] - left - right - b0[i];
            assert!(r.abs() <= 1e-12, "residual {r} at {i}");
        }
        let est = newton.lowest_eigenvalue_at(&obj, &x).unwrap().unwrap();
        assert!((est - lam(1)).abs() <= 1e-8, "{est} vs {}", lam(1));
        // Shifted between λ1 and λ2: factorised only with τ > 0, so no solve with H.
        let sigma = 0.5 * (lam(1) + lam(2));
        let obj = tridiagonal_quadratic(n, sigma);
        let mut newton = Newton::new(&obj, opts(1e-10)).unwrap();
        let tau = newton.factorize_at(&obj, &x).unwrap();
        assert!(tau > 0.0);
        let mut b = b0.clone();
        assert!(!newton.solve_factored(&mut b));
        assert_eq!(b, b0);
        let est = newton.lowest_eigenvalue_at(&obj, &x).unwrap().unwrap();
        assert!((est - (lam(1) - sigma)).abs() <= 1e-8, "{est}");
        // Bad input is an error, not a panic.
        assert!(newton.factorize_at(&obj, &[f64::NAN; 40]).is_err());
        assert!(newton.factorize_at(&obj, &[0.0; 3]).is_err());
    }

    #[test]
    fn factorize_shifted_at_solves_with_the_shifted_hessian() {
        let n = 30;
        let pi = std::f64::consts::PI;
        let lam1 = 2.0 - 2.0 * (pi / (n + 1) as f64).cos();
        let obj = tridiagonal_quadratic(n, 0.0);
        let mut newton = Newton::new(&obj, opts(1e-10)).unwrap();
        let x = vec![0.1; n];
        let b0: Vec<f64> = (0..n).map(|i| (0.3 * i as f64).cos()).collect();
        let mut b = b0.clone();
        assert!(!newton.solve_shifted(&mut b), "nothing factorised yet");
        // H + 0.5 I = tridiag(−1, 2.5, −1): positive definite.
        assert!(newton.factorize_shifted_at(&obj, &x, 0.5).unwrap());
        assert_eq!(newton.factor_shift(), Some(0.5));
        assert!(newton.solve_shifted(&mut b));
        for i in 0..n {
            let left = if i > 0 { b[i - 1] } else { 0.0 };
            let right = if i + 1 < n { b[i + 1] } else { 0.0 };
            let r = 2.5 * b[i] - left - right - b0[i];
            assert!(r.abs() <= 1e-12, "residual {r} at {i}");
        }
        // Below −λ_min the shifted matrix is indefinite: no factorisation is held.
        assert!(!newton.factorize_shifted_at(&obj, &x, -1.5 * lam1).unwrap());
        assert_eq!(newton.factor_shift(), None);
        let mut b = b0.clone();
        assert!(!newton.solve_shifted(&mut b));
        assert_eq!(b, b0);
        assert!(newton.factorize_shifted_at(&obj, &x, f64::NAN).is_err());
        assert!(newton.factorize_shifted_at(&obj, &[0.0; 2], 0.0).is_err());
    }

    #[test]
    fn max_iterations_is_reported_not_an_error() {
        let obj = rosenbrock(10);
        let mut x = vec![-1.2; 10];
        let o = NewtonOptions {
            max_iterations: 2,
            ..Default::default()
        };
        let rep = solve(&obj, o, &mut x);
        assert!(!rep.converged);
        assert_eq!(rep.stop, StopReason::MaxIterations);
        assert_eq!(rep.iterations, 2);
        assert!(rep.gradient_inf > 1e-8);
        assert_eq!(rep.stop.as_str(), "max_iterations");
        assert_eq!(rep.stop.to_string(), "max_iterations");
    }

    /// Σ (x_i − ln x_i): undefined for x ≤ 0, minimum at 1.
    fn barrier(n: usize) -> impl Objective {
        Chain::new(
            n,
            0.0,
            |_, x: f64| (x - x.ln(), 1.0 - 1.0 / x, 1.0 / (x * x)),
            |_, _, _| (0.0, [0.0; 2], [0.0; 3]),
        )
    }

    #[test]
    fn non_finite_trials_are_backtracked_and_non_finite_starts_reported() {
        let obj = barrier(3);
        // The full Newton step from x = 5 lands at x = −15: NaN energy, so it backtracks.
        let mut x = vec![5.0, 3.0, 0.5];
        let rep = solve(&obj, opts(1e-12), &mut x);
        assert!(rep.converged, "{rep:?}");
        assert!(max_diff(&x, &[1.0; 3]) <= 1e-12);

        let mut x = vec![-1.0, 1.0, 1.0];
        let rep = solve(&obj, opts(1e-12), &mut x);
        assert!(!rep.converged);
        assert_eq!(rep.stop, StopReason::NonFinite);
        assert_eq!(rep.iterations, 0);
        assert_eq!(rep.stop.as_str(), "non_finite");
    }

    #[test]
    fn invalid_options_and_input_are_typed_errors() {
        let obj = rosenbrock(4);
        let bad = |o: NewtonOptions| Newton::new(&obj, o).unwrap_err();
        assert!(matches!(
            bad(opts(0.0)),
            Error::InvalidParameter {
                name: "gradient_tol",
                ..
            }
        ));
        assert!(matches!(
            bad(opts(f64::NAN)),
            Error::InvalidParameter {
                name: "gradient_tol",
                ..
            }
        ));
        assert!(matches!(
            bad(opts(f64::INFINITY)),
            Error::InvalidParameter { .. }
        ));
        assert!(matches!(
            bad(NewtonOptions {
                max_iterations: 0,
                ..Default::default()
            }),
            Error::InvalidParameter {
                name: "max_iterations",
                ..
            }
        ));
        assert!(matches!(
            bad(NewtonOptions {
                fixed: vec![4],
                ..Default::default()
            }),
            Error::InvalidInput { .. }
        ));
        assert!(matches!(
            bad(NewtonOptions {
                fixed: vec![1, 1],
                ..Default::default()
            }),
            Error::InvalidInput { .. }
        ));
        let mut newton = Newton::new(&obj, NewtonOptions::default()).unwrap();
        let mut short = vec![0.0; 3];
        assert!(matches!(
            newton.minimize(&obj, &mut short),
            Err(Error::InvalidInput { .. })
        ));
        let mut nan = vec![0.0, f64::NAN, 0.0, 0.0];
        assert!(matches!(
            newton.minimize(&obj, &mut nan),
            Err(Error::InvalidInput { .. })
        ));
        // Another pattern than the solver was built for.
        let other = rosenbrock(5);
        let mut x = vec![0.0; 5];
        assert!(matches!(
            newton.minimize(&other, &mut x),
            Err(Error::InvalidInput { .. })
        ));
    }

    #[test]
    fn solver_can_move_between_threads() {
        fn send<T: Send>() {}
        send::<Newton>();
    }

    #[test]
    fn all_dofs_fixed_is_trivially_converged() {
        let obj = rosenbrock(3);
        let o = NewtonOptions {
            fixed: vec![0, 1, 2],
            ..Default::default()
        };
        let mut x = vec![0.5; 3];
        let rep = solve(&obj, o, &mut x);
        assert!(rep.converged);
        assert_eq!(rep.iterations, 0);
        assert_eq!(rep.gradient_inf, 0.0);
        assert_eq!(rep.lowest_eigenvalue, None);
        assert_eq!(x, vec![0.5; 3]);
    }

    #[test]
    fn large_grid_reuses_the_symbolic_factorisation() {
        // 31³ = 29 791 unknowns, 7-point 3D Laplacian + quartic.
        let obj = Grid::new([31, 31, 31], 1.0);
        let n = obj.dim();
        let mut newton = Newton::new(&obj, NewtonOptions::default()).unwrap();
        eprintln!("grid: n = {n}, factor nnz = {}", newton.factor_nnz());
        let mut x = vec![0.0; n];
        let rep = newton.minimize(&obj, &mut x).unwrap();
        eprintln!("grid: {rep:?}");
        assert!(rep.converged, "{rep:?}");
        // Convex: every step a pure Newton step, one factorisation each, plus one for λ_min.
        assert_eq!(rep.max_shift, 0.0);
        assert_eq!(rep.factorizations, rep.iterations + 1);
        assert!(rep.lowest_eigenvalue.unwrap() >= 1.0 - 1e-9);

        // Continuation step: same pattern, new load, warm start, same solver.
        let obj2 = Grid::new([31, 31, 31], 1.1);
        let rep2 = newton.minimize(&obj2, &mut x).unwrap();
        eprintln!("grid, continued: {rep2:?}");
        assert!(rep2.converged, "{rep2:?}");
        assert_eq!(rep2.factorizations, rep2.iterations + 1);
        assert!(rep2.iterations <= rep.iterations);
    }

    #[test]
    fn nested_dissection_factors_a_3d_grid_with_less_fill_and_the_same_minimum() {
        let nnz = |o: FactorOrdering, obj: &Grid| {
            Newton::new(
                obj,
                NewtonOptions {
                    ordering: o,
                    ..Default::default()
                },
            )
            .unwrap()
            .factor_nnz()
        };
        // 24³ unknowns: nested dissection's separators beat minimum degree's fill.
        let big = Grid::new([24, 24, 24], 1.0);
        let (amd, nd) = (
            nnz(FactorOrdering::MinimumDegree, &big),
            nnz(FactorOrdering::NestedDissection, &big),
        );
        eprintln!("24³ grid: factor nnz AMD {amd}, nested dissection {nd}");
        assert!(nd < amd, "AMD {amd}, ND {nd}");
        assert_eq!(nnz(FactorOrdering::Auto, &big), nd);
        // The ordering changes the cost, not the minimum.
        let obj = Grid::new([9, 8, 7], 1.3);
        let solve = |o| {
            let mut newton = Newton::new(
                &obj,
                NewtonOptions {
                    ordering: o,
                    ..opts(1e-12)
                },
            )
            .unwrap();
            let mut x = vec![0.0; obj.dim()];
            let rep = newton.minimize(&obj, &mut x).unwrap();
            assert!(rep.converged, "{o:?}: {rep:?}");
            x
        };
        let a = solve(FactorOrdering::MinimumDegree);
        let b = solve(FactorOrdering::NestedDissection);
        assert!(max_diff(&a, &b) <= 1e-12, "{}", max_diff(&a, &b));
        assert!(a.iter().any(|v| v.abs() > 1e-3));
    }
}

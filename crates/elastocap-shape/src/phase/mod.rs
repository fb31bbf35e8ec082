//! Phase diagrams in a plane (p, $\tilde\gamma_R$), and their transition lines as curves.
//!
//! `p` is any parameter of the body, set by a closure `make(p) -> Ellipsoid` ($\tilde\alpha$,
//! $\tilde\kappa_R$, $\lambda_0$, $\beta$, ...). The energy is linear in $\tilde\gamma_R$,
//! $\tilde F = P(\lambda) + \tilde\gamma_R S(\lambda)$, which every routine here uses:
//!
//! - [`phase_grid`]: the global minimum's shape on a grid; the derivatives of $P$ and $S$ at the
//!   search nodes are computed once per column and reused for every $\tilde\gamma_R$ (rayon over
//!   columns).
//! - First-order lines (two minima of equal energy): at fixed p, Newton in $\tilde\gamma_R$ on
//!   $\Delta = \tilde F(\lambda_a) - \tilde F(\lambda_b)$ with the exact slope
//!   $\partial_{\tilde\gamma}\Delta = S(\lambda_a) - S(\lambda_b)$ (envelope theorem), re-minimising
//!   $\lambda_a$, $\lambda_b$ at each step.
//! - Spinodals ($\tilde F' = \tilde F'' = 0$): eliminating $\tilde\gamma_R = -P'/S'$ leaves one
//!   equation $\psi(\lambda) = P''S' - P'S'' = 0$, solved by Newton with the exact $\psi'$.
//! - The sphere's own stability limit ($\lambda_0 = 1$): $A_2 = 0$, i.e.
//!   $\tilde\gamma_R = -P_2/S_2$, exact at each p.
//!
//! Lines are traced by continuation from seeds found on a coarse grid: steps in p with a
//! secant predictor while the line is shallow, steps in $\tilde\gamma_R$ (solving for p by the
//! secant method) where it is steep, adaptive step length. They end where the two minima merge
//! (the critical point), where a third minimum becomes lower (a triple point), or at the edge;
//! each line says why it ended at each of its two ends ([`LineEnd`]).
//! Next to the critical point ($\lambda_0 = 1$) the full-energy correctors lose the band (it
//! narrows like $\Delta p^2$); lines ending there are continued on the regularised Landau-series
//! systems (sphere coexistence $G = G' = 0$, folds $H = H' = 0$, the pancake–worm pair in the
//! order parameter $q = d^2$) to within [`NEAR_CRITICAL_GAP`] of the window, and end at the
//! critical point itself.
//!
//! One file per job:
//! - `line`: what a line is (kinds, points, end reasons), the window and the tracer's settings;
//! - `grid`: grid classification ([`phase_grid`], [`minima_along_gamma`]);
//! - `corrector`: the full-energy correctors at a point ([`first_order_point`], spinodals) and
//!   the seeds;
//! - `continuation`: tracing one line through a seed both ways;
//! - `assemble`: seeding, tracing and joining every line of a window ([`transition_lines`]);
//! - `closing`: the lines next to the critical point, and closing them at it.

mod assemble;
mod closing;
mod continuation;
mod corrector;
mod grid;
mod line;

pub use assemble::transition_lines;
pub use closing::NEAR_CRITICAL_GAP;
pub use corrector::first_order_point;
pub use grid::{Phase, PhaseGrid, minima_along_gamma, phase_grid};
pub use line::{LineEnd, LineKind, LinePoint, TraceOptions, TransitionLine, Window};

//! What a transition line is: its kind, its points, why it ends, the plot window it lives in
//! and the tracer's settings.

use crate::minimize::MinimaOptions;
use crate::{Error, Shape};

/// What a transition line separates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineKind {
    /// Two minima of equal, globally lowest energy (`low` at the smaller λ).
    FirstOrder {
        /// Shape of the minimum at smaller λ.
        low: Shape,
        /// Shape of the minimum at larger λ.
        high: Shape,
    },
    /// A minimum of this shape merges with a maximum and disappears.
    Spinodal {
        /// The shape of the vanishing minimum.
        lost: Shape,
    },
    /// The sphere's linear stability limit $A_2 = 0$ ($\lambda_0 = 1$ only).
    SphereStability,
}

/// One point on a transition line.
#[derive(Clone, Debug, PartialEq)]
pub struct LinePoint {
    /// Parameter p.
    pub x: f64,
    /// $\tilde\gamma_R$ on the line.
    pub gamma_r: f64,
    /// The stretches involved (two for first-order lines, one for spinodals).
    pub lambdas: Vec<f64>,
}

/// Why a transition line ends where it does (at one of its two ends).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum LineEnd {
    /// The line left the window: its end point is the first one outside it.
    LeftWindow,
    /// The line reached an edge of the window in p (its end point lies on it).
    WindowEdge,
    /// The corrector failed, or jumped to another branch, at every step length down to
    /// [`TraceOptions::min_step`]: the two minima merge (a critical or end point the full
    /// energy cannot resolve), one of them disappears, or a third minimum becomes lower (a
    /// triple point).
    Stalled,
    /// [`TraceOptions::max_points`] points were reached.
    MaxPoints,
    /// The line was continued to the critical point and ends on it (that end point has
    /// `lambdas == [1.0]`).
    CriticalPoint,
    /// A line traced on the near-critical series alone stops where the series stops being
    /// exact (its order parameter, |ε| or |s| + d, passes 0.2), where its
    /// solution changes kind or branch, or where the series solve fails.
    SeriesLimit,
    /// The seed the line was traced from (one way only: a line traced on the series away from
    /// the critical point, not closed at it).
    Seed,
}

impl LineEnd {
    /// A short machine-readable label: `"left_window"`, `"window_edge"`, `"stalled"`,
    /// `"max_points"`, `"critical_point"`, `"series_limit"` or `"seed"`.
    pub fn as_str(self) -> &'static str {
        match self {
            LineEnd::LeftWindow => "left_window",
            LineEnd::WindowEdge => "window_edge",
            LineEnd::Stalled => "stalled",
            LineEnd::MaxPoints => "max_points",
            LineEnd::CriticalPoint => "critical_point",
            LineEnd::SeriesLimit => "series_limit",
            LineEnd::Seed => "seed",
        }
    }
}

impl std::fmt::Display for LineEnd {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A transition line: ordered points along the curve.
#[derive(Clone, Debug, PartialEq)]
pub struct TransitionLine {
    /// What it separates.
    pub kind: LineKind,
    /// Points, ordered along the line.
    pub points: Vec<LinePoint>,
    /// Why the line ends at its first point (`ends[0]`) and at its last point (`ends[1]`).
    pub ends: [LineEnd; 2],
}

impl TransitionLine {
    /// The same line traversed the other way (points and ends reversed).
    pub(crate) fn reversed(mut self) -> Self {
        self.points.reverse();
        self.ends.reverse();
        self
    }
}

/// Settings of the line tracer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceOptions {
    /// Largest step along the line, as a fraction of the plot window's extent (the knob that
    /// sets how finely the curve is resolved).
    pub max_step: f64,
    /// Smallest step before a line is declared ended (fraction of the window).
    pub min_step: f64,
    /// Relative tolerance of the corrector in $\tilde\gamma_R$ (and in p when solving for p).
    pub tol: f64,
    /// Cap on points per line.
    pub max_points: usize,
    /// Seed grid: columns × rows of the coarse phase grid.
    pub seeds: (usize, usize),
    /// Minimiser settings (for seeds and the triple-point check).
    pub minima: MinimaOptions,
}

impl Default for TraceOptions {
    fn default() -> Self {
        TraceOptions {
            max_step: 0.01,
            min_step: 1e-6,
            tol: 1e-13,
            max_points: 4000,
            seeds: (12, 60),
            minima: MinimaOptions::default(),
        }
    }
}

/// Smallest [`TraceOptions::max_step`] accepted: the sphere's stability line is sampled at
/// `1/max_step` points, a million at most.
pub(crate) const MIN_MAX_STEP: f64 = 1e-6;

impl TraceOptions {
    /// Checks the settings: `1e-6 ≤ max_step ≤ 1`, `0 < min_step ≤ max_step`, `0 < tol < 1`,
    /// `max_points ≥ 2`, at least 1 × 2 seeds, and valid [`MinimaOptions`]. NaN is never
    /// allowed.
    ///
    /// ```
    /// use elastocap_shape::{Error, TraceOptions};
    /// assert!(TraceOptions::default().validate().is_ok());
    /// let bad = TraceOptions { max_step: 0.0, ..Default::default() };
    /// assert!(matches!(bad.validate(), Err(Error::InvalidParameter { name: "max_step", .. })));
    /// ```
    pub fn validate(&self) -> Result<(), Error> {
        let bad = |name, value, allowed| {
            Err(Error::InvalidParameter {
                name,
                value,
                allowed,
            })
        };
        if !(self.max_step >= MIN_MAX_STEP && self.max_step <= 1.0) {
            return bad(
                "max_step",
                self.max_step,
                "1e-6 <= max_step <= 1 (a fraction of the window)",
            );
        }
        if !(self.min_step > 0.0 && self.min_step <= self.max_step) {
            return bad("min_step", self.min_step, "0 < min_step <= max_step");
        }
        if !(self.tol > 0.0 && self.tol < 1.0) {
            return bad("tol", self.tol, "0 < tol < 1");
        }
        if self.max_points < 2 {
            return bad("max_points", self.max_points as f64, "max_points >= 2");
        }
        if self.seeds.0 < 1 {
            return bad("seeds", self.seeds.0 as f64, "at least 1 seed column");
        }
        if self.seeds.1 < 2 {
            return bad("seeds", self.seeds.1 as f64, "at least 2 seed rows");
        }
        self.minima.validate()
    }
}

/// The plot window: p in `x`, $\tilde\gamma_R$ in `gamma`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Window {
    /// Range of p.
    pub x: (f64, f64),
    /// Range of $\tilde\gamma_R$ (either order).
    pub gamma: (f64, f64),
}

impl Window {
    pub(crate) fn gamma_lo(&self) -> f64 {
        self.gamma.0.min(self.gamma.1)
    }
    pub(crate) fn gamma_hi(&self) -> f64 {
        self.gamma.0.max(self.gamma.1)
    }
    /// The p range, ascending.
    pub(crate) fn x_range(&self) -> (f64, f64) {
        (self.x.0.min(self.x.1), self.x.0.max(self.x.1))
    }
    /// The extents `(|Δp|, |Δγ̃|)`: the units of window-normalised distances.
    pub(crate) fn spans(&self) -> (f64, f64) {
        (
            (self.x.1 - self.x.0).abs(),
            (self.gamma.1 - self.gamma.0).abs(),
        )
    }
    pub(crate) fn contains(&self, x: f64, g: f64) -> bool {
        let (xl, xh) = self.x_range();
        x >= xl && x <= xh && g >= self.gamma_lo() && g <= self.gamma_hi()
    }
    /// Invalid windows: a bound not finite, or either range empty.
    pub(crate) fn validate(&self) -> Result<(), Error> {
        let ok = |a: f64, b: f64| a.is_finite() && b.is_finite() && a != b;
        if !ok(self.x.0, self.x.1) {
            return Err(Error::InvalidParameter {
                name: "window.x",
                value: self.x.1 - self.x.0,
                allowed: "two finite, different bounds",
            });
        }
        if !ok(self.gamma.0, self.gamma.1) {
            return Err(Error::InvalidParameter {
                name: "window.gamma",
                value: self.gamma.1 - self.gamma.0,
                allowed: "two finite, different bounds",
            });
        }
        Ok(())
    }
}

/// Shape class of a stretch.
pub(crate) fn shape_of(lambda0: f64, l: f64, tol: f64) -> Shape {
    let s = lambda0 * l;
    if (s - 1.0).abs() <= tol {
        Shape::Sphere
    } else if s > 1.0 {
        Shape::Worm
    } else {
        Shape::Pancake
    }
}

/// Whether (x, g) lies within 1e-3 (window units) of a line of `kind`.
pub(crate) fn near_existing(
    lines: &[TransitionLine],
    kind: LineKind,
    x: f64,
    g: f64,
    win: &Window,
) -> bool {
    let (xs, gs) = win.spans();
    lines.iter().filter(|l| l.kind == kind).any(|l| {
        l.points.windows(2).any(|w| {
            // Distance from (x, g) to the segment, in window units.
            let (ax, ag) = (w[0].x / xs, w[0].gamma_r / gs);
            let (bx, bg) = (w[1].x / xs, w[1].gamma_r / gs);
            let (px, pg) = (x / xs, g / gs);
            let (dx, dg) = (bx - ax, bg - ag);
            let len2 = dx * dx + dg * dg;
            let t = if len2 > 0.0 {
                (((px - ax) * dx + (pg - ag) * dg) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            ((ax + t * dx - px).powi(2) + (ag + t * dg - pg).powi(2)).sqrt() < 1e-3
        })
    })
}

/// Whether one end of `l` lies within `tol` (window units) of `p`.
pub(crate) fn ends_near(l: &TransitionLine, p: &LinePoint, win: &Window, tol: f64) -> bool {
    let (xs, gs) = win.spans();
    let d = |q: &LinePoint| ((q.x - p.x) / xs).hypot((q.gamma_r - p.gamma_r) / gs);
    match (l.points.first(), l.points.last()) {
        (Some(a), Some(b)) => d(a).min(d(b)) < tol,
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_zero_negative_or_nan_step_is_a_typed_error() {
        for max_step in [0.0, -0.01, f64::NAN, 1e-7, 1.5, f64::INFINITY] {
            let o = TraceOptions {
                max_step,
                ..Default::default()
            };
            match o.validate() {
                Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, "max_step"),
                other => panic!("max_step = {max_step}: {other:?}"),
            }
        }
        let cases: [(TraceOptions, &str); 6] = [
            (
                TraceOptions {
                    min_step: 0.02,
                    ..Default::default()
                },
                "min_step",
            ),
            (
                TraceOptions {
                    tol: 0.0,
                    ..Default::default()
                },
                "tol",
            ),
            (
                TraceOptions {
                    max_points: 1,
                    ..Default::default()
                },
                "max_points",
            ),
            (
                TraceOptions {
                    seeds: (0, 60),
                    ..Default::default()
                },
                "seeds",
            ),
            (
                TraceOptions {
                    seeds: (12, 1),
                    ..Default::default()
                },
                "seeds",
            ),
            (
                TraceOptions {
                    minima: MinimaOptions {
                        grid: 2,
                        ..Default::default()
                    },
                    ..Default::default()
                },
                "grid",
            ),
        ];
        for (o, want) in cases {
            match o.validate() {
                Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, want),
                other => panic!("{want}: {other:?}"),
            }
        }
        // The settings the scenes and benches use are valid.
        for max_step in [0.002, 0.005, 0.03, 0.05] {
            let o = TraceOptions {
                max_step,
                ..Default::default()
            };
            assert!(o.validate().is_ok());
        }
    }

    #[test]
    fn windows_in_either_order() {
        let w = Window {
            x: (1.0, 0.0),
            gamma: (-2.0, -6.0),
        };
        assert_eq!((w.gamma_lo(), w.gamma_hi()), (-6.0, -2.0));
        assert_eq!(w.x_range(), (0.0, 1.0));
        assert_eq!(w.spans(), (1.0, 4.0));
        assert!(w.contains(0.0, -6.0) && w.contains(1.0, -2.0) && w.contains(0.5, -4.0));
        assert!(!w.contains(-1e-12, -4.0) && !w.contains(0.5, -1.9));
        assert!(w.validate().is_ok());
        let flat = Window { x: (0.5, 0.5), ..w };
        assert!(matches!(
            flat.validate(),
            Err(Error::InvalidParameter {
                name: "window.x",
                ..
            })
        ));
    }

    #[test]
    fn shapes_by_the_current_stretch() {
        // λ₀λ decides, not λ: a stretch 1/λ₀ is the sphere.
        assert_eq!(shape_of(2.0, 0.5, 1e-8), Shape::Sphere);
        assert_eq!(shape_of(2.0, 0.5 + 1e-9, 1e-8), Shape::Sphere);
        assert_eq!(shape_of(2.0, 0.6, 1e-8), Shape::Worm);
        assert_eq!(shape_of(1.0, 0.9, 1e-8), Shape::Pancake);
    }

    #[test]
    fn a_reversed_line_swaps_its_ends() {
        let p = |x: f64| LinePoint {
            x,
            gamma_r: -x,
            lambdas: vec![1.0],
        };
        let l = TransitionLine {
            kind: LineKind::SphereStability,
            points: vec![p(0.0), p(1.0)],
            ends: [LineEnd::Stalled, LineEnd::WindowEdge],
        };
        let r = l.clone().reversed();
        assert_eq!(r.points[0], l.points[1]);
        assert_eq!(r.ends, [LineEnd::WindowEdge, LineEnd::Stalled]);
        assert_eq!(r.reversed(), l);
        assert_eq!(LineEnd::CriticalPoint.to_string(), "critical_point");
    }

    #[test]
    fn distances_to_lines_are_in_window_units() {
        // A segment from (0, 0) to (1, −4) in a window 1 × 4 is the diagonal in normalised
        // coordinates; the point (0.5, −2 + 4√2·d) is d window units from it.
        let win = Window {
            x: (0.0, 1.0),
            gamma: (0.0, -4.0),
        };
        let p = |x: f64, g: f64| LinePoint {
            x,
            gamma_r: g,
            lambdas: vec![0.9, 1.1],
        };
        let kind = LineKind::FirstOrder {
            low: Shape::Pancake,
            high: Shape::Worm,
        };
        let line = TransitionLine {
            kind,
            points: vec![p(0.0, 0.0), p(1.0, -4.0)],
            ends: [LineEnd::WindowEdge, LineEnd::WindowEdge],
        };
        let lines = [line];
        let off = |d: f64| -2.0 + 4.0 * d * 2f64.sqrt();
        assert!(near_existing(&lines, kind, 0.5, off(0.99e-3), &win));
        assert!(!near_existing(&lines, kind, 0.5, off(1.01e-3), &win));
        // Only lines of the same kind count.
        assert!(!near_existing(
            &lines,
            LineKind::SphereStability,
            0.5,
            -2.0,
            &win
        ));
        // Beyond the segment's end the distance is to the end point.
        assert!(!near_existing(&lines, kind, 1.002, -4.0, &win));
        assert!(ends_near(
            &lines[0],
            &p(1.0, -4.0 + 0.04 * 0.99),
            &win,
            0.01
        ));
        assert!(!ends_near(&lines[0], &p(0.5, -2.0), &win, 0.01));
    }
}

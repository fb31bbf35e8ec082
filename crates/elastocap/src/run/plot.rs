//! `series.svg` / `series.png`: the fitted stretch λ against |γ̃_R| (the paper's mapping,
//! Eq. lambdamtogamma), as in Fig. Nonlineartheory e.

use std::path::{Path, PathBuf};

use elastocap_plot::{Axis, Chart, Legend, PANEL_SIZE, Series, color, save_custom_to, save_to};

use crate::output::num;

/// One plotted step.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// |γ̃_R| by the paper's mapping.
    pub gamma_abs: f64,
    /// The fitted λ (`None`: triaxial or no fit; not plotted).
    pub lambda: Option<f64>,
    /// The shape class name.
    pub shape: &'static str,
    /// The fitted semi-axes a ≤ b ≤ c (`None`: no fit).
    pub axes: Option<[f64; 3]>,
    /// Converged without inverted cells: a result.
    pub ok: bool,
}

/// Shape classes with a λ, their legend entries and colours.
const SHAPES: [(&str, &str, usize); 3] = [
    ("sphere", "sphere", 0),
    ("prolate", "prolate (worm)", 1),
    ("oblate", "oblate (pancake)", 2),
];

/// The chart: a thin grey line through the steps with a λ in sweep order, a red ring around
/// every step that is not a result (not converged, or inverted cells), and the points coloured
/// by shape. A triaxial shape has no λ; it is drawn as two points, its longest and shortest
/// semi-axis over (abc)^(1/3). Steps without a fit are not drawn. The legend goes to the upper
/// corner the path leaves free.
pub fn chart(title: &str, mu: f64, points: &[Point]) -> Chart {
    let x_label = format!("|γ̃_R| (Eq. lambdamtogamma, μ = {})", num(mu));
    let mut chart = Chart::new(title, Axis::lin(&x_label), Axis::lin("λ"));
    let path: Vec<(f64, f64)> = points
        .iter()
        .filter_map(|p| p.lambda.map(|l| (p.gamma_abs, l)))
        .collect();
    let mut line = Series::line("path", path, color(7)).unlabelled();
    line.width = 1;
    chart = chart.with(line);
    let triaxial = |p: &Point| -> Vec<(f64, f64)> {
        match (p.shape, p.axes) {
            ("triaxial", Some([a, b, c])) => {
                let r = (a * b * c).cbrt();
                vec![(p.gamma_abs, a / r), (p.gamma_abs, c / r)]
            }
            _ => Vec::new(),
        }
    };
    let bad: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| !p.ok)
        .flat_map(|p| {
            let mut v = triaxial(p);
            v.extend(p.lambda.map(|l| (p.gamma_abs, l)));
            v
        })
        .collect();
    if !bad.is_empty() {
        let mut ring = Series::points("not converged or inverted (ring)", bad, color(3));
        ring.width = 7;
        chart = chart.with(ring);
    }
    for (shape, label, c) in SHAPES {
        let pts: Vec<(f64, f64)> = points
            .iter()
            .filter(|p| p.shape == shape)
            .filter_map(|p| p.lambda.map(|l| (p.gamma_abs, l)))
            .collect();
        if !pts.is_empty() {
            let mut s = Series::points(label, pts, color(c));
            s.width = 4;
            chart = chart.with(s);
        }
    }
    let tri: Vec<(f64, f64)> = points.iter().flat_map(triaxial).collect();
    if !tri.is_empty() {
        let mut s = Series::points("triaxial: a and c over (abc)^1/3", tri, color(4));
        s.width = 4;
        chart = chart.with(s);
    }
    chart.legend = emptiest_corner(&chart.series);
    chart
}

/// The corner of the plot holding no points (upper ones first), for the legend; beside the plot
/// ([`Legend::Outside`]) when every corner holds some, so the key never covers data.
fn emptiest_corner(series: &[Series]) -> Legend {
    let pts: Vec<(f64, f64)> = series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    let range = |f: fn(&(f64, f64)) -> f64| {
        let lo = pts.iter().map(f).fold(f64::INFINITY, f64::min);
        let hi = pts.iter().map(f).fold(f64::NEG_INFINITY, f64::max);
        (lo, (hi - lo).max(f64::MIN_POSITIVE))
    };
    let ((x0, dx), (y0, dy)) = (range(|p| p.0), range(|p| p.1));
    // The legend box covers about 45 % of the width and 30 % of the height of a panel.
    let count = |right: bool, top: bool| {
        pts.iter()
            .filter(|p| {
                let (u, v) = ((p.0 - x0) / dx, (p.1 - y0) / dy);
                (if right { u > 0.5 } else { u < 0.5 }) && (if top { v > 0.65 } else { v < 0.35 })
            })
            .count()
    };
    [
        (Legend::UpperRight, count(true, true)),
        (Legend::UpperLeft, count(false, true)),
        (Legend::LowerRight, count(true, false)),
        (Legend::LowerLeft, count(false, false)),
    ]
    .into_iter()
    .find(|c| c.1 == 0)
    .map_or(Legend::Outside, |c| c.0)
}

/// Writes `<base>.svg` and `<base>.png` and returns their paths.
pub fn write(
    base: &Path,
    title: &str,
    mu: f64,
    points: &[Point],
) -> Result<Vec<PathBuf>, elastocap_plot::Error> {
    let c = chart(title, mu, points);
    if c.legend == Legend::Outside {
        // A key beside the plot gets room of its own, so the panel keeps its usual width.
        let size = (PANEL_SIZE.0 + 260, PANEL_SIZE.1);
        return save_custom_to(base, size, &c);
    }
    save_to(base, 1, 1, &[c])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(g: f64, lambda: Option<f64>, shape: &'static str, ok: bool) -> Point {
        Point {
            gamma_abs: g,
            lambda,
            shape,
            axes: None,
            ok,
        }
    }

    #[test]
    fn series_by_shape_and_legend_out_of_the_way() {
        // Pancakes falling from λ = 1: the upper right is free.
        let pts: Vec<Point> = (0..10)
            .map(|k| point(k as f64, Some(1.0 - 0.05 * k as f64), "oblate", k != 9))
            .collect();
        let c = chart("t", 4.0, &pts);
        let labels: Vec<_> = c.series.iter().filter_map(|s| s.label.clone()).collect();
        assert_eq!(
            labels,
            ["not converged or inverted (ring)", "oblate (pancake)"]
        );
        assert_eq!(c.legend, Legend::UpperRight);
        assert!(c.x.label.contains("μ = 4"));
        // Worms rising: the upper left is free.
        let pts: Vec<Point> = (0..10)
            .map(|k| point(k as f64, Some(1.0 + 0.05 * k as f64), "prolate", true))
            .collect();
        assert_eq!(chart("t", 4.0, &pts).legend, Legend::UpperLeft);
        // Points in all four corners: the key goes beside the plot.
        let pts: Vec<Point> = [(0.0, 0.5), (0.0, 2.0), (9.0, 0.5), (9.0, 2.0), (4.5, 1.2)]
            .iter()
            .map(|&(g, l)| point(g, Some(l), "prolate", true))
            .collect();
        assert_eq!(chart("t", 4.0, &pts).legend, Legend::Outside);
        // A triaxial step is drawn by its extreme axes; a failed fit not at all.
        let mut t = point(5.0, None, "triaxial", true);
        t.axes = Some([0.5, 1.0, 2.0]);
        let c = chart("t", 4.0, &[t, point(6.0, None, "fit_failed", false)]);
        let tri = c.series.iter().find(|s| {
            s.label
                .as_deref()
                .is_some_and(|l| l.starts_with("triaxial"))
        });
        assert_eq!(tri.unwrap().points, [(5.0, 0.5), (5.0, 2.0)]);
        assert!(c.series.iter().all(|s| s.points.iter().all(|p| p.0 != 6.0)));
    }
}

//! The panels a picture is made of: axes, series, cell maps, labels, legends, and grids of
//! panels. [`Chart`] and [`Grid`] implement [`Draw`].

use crate::{Draw, FAMILY, Result, init_font, pe};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One axis.
#[derive(Clone, Debug, Default)]
pub struct Axis {
    /// Label, in the paper's notation (Unicode: `|γ̃_R|`, `κ̃_R`, `q̃_γ`).
    pub label: String,
    /// Logarithmic axis (data ≤ 0 is dropped).
    pub log: bool,
    /// Fixed range in data units; `None` fits the data with a 5 % margin.
    pub range: Option<(f64, f64)>,
}

impl Axis {
    /// A linear axis with a label.
    pub fn lin(label: &str) -> Self {
        Axis {
            label: label.into(),
            log: false,
            range: None,
        }
    }
    /// A log axis with a label.
    pub fn log(label: &str) -> Self {
        Axis {
            label: label.into(),
            log: true,
            range: None,
        }
    }
    /// The same axis with a fixed range (data units).
    pub fn range(mut self, lo: f64, hi: f64) -> Self {
        self.range = Some((lo, hi));
        self
    }
    fn map(&self, v: f64) -> Option<f64> {
        if self.log {
            (v > 0.0 && v.is_finite()).then(|| v.log10())
        } else {
            v.is_finite().then_some(v)
        }
    }
}

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Style {
    /// Solid line.
    Line,
    /// Dashed line.
    Dashed,
    /// Filled circles.
    Points,
    /// Solid line with circles at the data.
    LinePoints,
}

/// A data series.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend entry; `None` keeps it out of the legend.
    pub label: Option<String>,
    /// Points in data units; a NaN breaks a line into segments.
    pub points: Vec<(f64, f64)>,
    /// Colour.
    pub color: RGBColor,
    /// How it is drawn.
    pub style: Style,
    /// Line width or point radius in pixels.
    pub width: u32,
}

impl Series {
    /// A solid line.
    pub fn line(label: &str, points: Vec<(f64, f64)>, color: RGBColor) -> Self {
        Series {
            label: Some(label.into()),
            points,
            color,
            style: Style::Line,
            width: 2,
        }
    }
    /// A dashed line.
    pub fn dashed(label: &str, points: Vec<(f64, f64)>, color: RGBColor) -> Self {
        Series {
            label: Some(label.into()),
            points,
            color,
            style: Style::Dashed,
            width: 2,
        }
    }
    /// Points.
    pub fn points(label: &str, points: Vec<(f64, f64)>, color: RGBColor) -> Self {
        Series {
            label: Some(label.into()),
            points,
            color,
            style: Style::Points,
            width: 3,
        }
    }
    /// The same series without a legend entry.
    pub fn unlabelled(mut self) -> Self {
        self.label = None;
        self
    }
}

/// A map of cells over a rectangle, for phase diagrams and accuracy maps.
#[derive(Clone, Debug)]
pub struct CellMap {
    /// x range covered (data units; log-spaced cells when the x axis is log).
    pub x: (f64, f64),
    /// y range covered.
    pub y: (f64, f64),
    /// Number of cells along x.
    pub nx: usize,
    /// Number of cells along y.
    pub ny: usize,
    /// Colour of each cell, row-major from the bottom: index `iy * nx + ix`. `None` leaves it blank.
    pub colors: Vec<Option<RGBColor>>,
    /// Legend entries for the colours (phase names, l values, ...).
    pub legend: Vec<(String, RGBColor)>,
}

/// A text label at a point in data units.
#[derive(Clone, Debug)]
pub struct Label {
    /// Position (data units).
    pub at: (f64, f64),
    /// Text.
    pub text: String,
    /// Colour.
    pub color: RGBColor,
}

/// Where the legend goes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Legend {
    /// No legend.
    None,
    /// Upper right.
    UpperRight,
    /// Upper left.
    UpperLeft,
    /// Lower right.
    LowerRight,
    /// Lower left.
    LowerLeft,
    /// To the right of the plot, outside the axes (for plots with no free corner).
    Outside,
}

/// One panel.
#[derive(Clone, Debug)]
pub struct Chart {
    /// Panel title (e.g. `b  κ̃_R × |γ̃_R|`).
    pub title: String,
    /// x axis.
    pub x: Axis,
    /// y axis.
    pub y: Axis,
    /// Series, drawn in order after the cell map.
    pub series: Vec<Series>,
    /// Optional cell map, drawn first.
    pub cells: Option<CellMap>,
    /// Text labels, drawn last.
    pub labels: Vec<Label>,
    /// Legend position.
    pub legend: Legend,
}

impl Chart {
    /// An empty chart with a title and axes.
    pub fn new(title: &str, x: Axis, y: Axis) -> Self {
        Chart {
            title: title.into(),
            x,
            y,
            series: Vec::new(),
            cells: None,
            labels: Vec::new(),
            legend: Legend::UpperRight,
        }
    }
    /// Adds a series.
    pub fn with(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }
    /// Adds a text label.
    pub fn label(mut self, at: (f64, f64), text: &str, color: RGBColor) -> Self {
        self.labels.push(Label {
            at,
            text: text.into(),
            color,
        });
        self
    }

    fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        let fit = |axis: &Axis, vals: &mut dyn Iterator<Item = f64>| -> (f64, f64) {
            if let Some((lo, hi)) = axis.range {
                let (a, b) = (axis.map(lo).unwrap_or(0.0), axis.map(hi).unwrap_or(1.0));
                return if a < b { (a, b) } else { (a - 0.5, a + 0.5) };
            }
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for v in vals.filter_map(|v| axis.map(v)) {
                lo = lo.min(v);
                hi = hi.max(v);
            }
            if !lo.is_finite() {
                return (0.0, 1.0);
            }
            if hi - lo < 1e-12 * (1.0 + lo.abs()) {
                return (lo - 0.5, hi + 0.5);
            }
            let m = 0.05 * (hi - lo);
            (lo - m, hi + m)
        };
        let cells_x = self.cells.iter().flat_map(|c| [c.x.0, c.x.1]);
        let cells_y = self.cells.iter().flat_map(|c| [c.y.0, c.y.1]);
        let xs = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.0))
            .chain(cells_x);
        let ys = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .chain(cells_y);
        (
            fit(&self.x, &mut xs.collect::<Vec<_>>().into_iter()),
            fit(&self.y, &mut ys.collect::<Vec<_>>().into_iter()),
        )
    }
}

/// The label of a tick at `v` on an axis spanning `span` (in axis units: decades on a log axis).
/// A linear tick within 10⁻⁹ of the span of zero is zero: the tick generator's rounding leaves
/// values like −1.1e-16 where the axis crosses 0.
fn tick_label(log: bool, v: f64, span: f64) -> String {
    if log {
        let r = v.round();
        if (v - r).abs() < 1e-9 {
            if r == 0.0 {
                "1".into()
            } else if r == 1.0 {
                "10".into()
            } else {
                format!("1e{}", r as i64)
            }
        } else {
            // Off-decade ticks: two significant digits, whatever the decade.
            let x = 10f64.powf(v);
            if (0.01..1e4).contains(&x) {
                let s = format!("{x:.2}");
                s.trim_end_matches('0').trim_end_matches('.').to_string()
            } else {
                format!("{x:.1e}")
            }
        }
    } else {
        let a = v.abs();
        if a <= 1e-9 * span.abs() {
            "0".into()
        } else if a != 0.0 && !(1e-3..1e4).contains(&a) {
            format!("{v:.1e}")
        } else {
            let s = format!("{v:.4}");
            let s = s.trim_end_matches('0').trim_end_matches('.');
            if s == "-0" { "0".into() } else { s.to_string() }
        }
    }
}

impl Draw for Chart {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        init_font();
        let ((x0, x1), (y0, y1)) = self.ranges();
        let has_legend = self.series.iter().any(|s| s.label.is_some())
            || self.cells.as_ref().is_some_and(|c| !c.legend.is_empty());
        let outside = has_legend && self.legend == Legend::Outside;
        let (plot_area, key_area) = if outside {
            let w = area.dim_in_pixel().0;
            let key_w = (f64::from(w) * 0.3).clamp(150.0, 260.0) as u32;
            let (a, b) = area.split_horizontally(w.saturating_sub(key_w));
            (a, Some(b))
        } else {
            (area.clone(), None)
        };
        let mut chart = ChartBuilder::on(&plot_area)
            .caption(&self.title, (FAMILY, 20))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(pe)?;
        let (xlog, ylog) = (self.x.log, self.y.log);
        let (xs, ys) = (x1 - x0, y1 - y0);
        let xf = move |v: &f64| tick_label(xlog, *v, xs);
        let yf = move |v: &f64| tick_label(ylog, *v, ys);
        chart
            .configure_mesh()
            .x_desc(self.x.label.as_str())
            .y_desc(self.y.label.as_str())
            .axis_desc_style((FAMILY, 17))
            .label_style((FAMILY, 13))
            .x_label_formatter(&xf)
            .y_label_formatter(&yf)
            .light_line_style(RGBColor(235, 235, 235))
            .bold_line_style(RGBColor(215, 215, 215))
            .draw()
            .map_err(pe)?;

        if let Some(c) = &self.cells {
            let (cx0, cx1) = (
                self.x.map(c.x.0).unwrap_or(x0),
                self.x.map(c.x.1).unwrap_or(x1),
            );
            let (cy0, cy1) = (
                self.y.map(c.y.0).unwrap_or(y0),
                self.y.map(c.y.1).unwrap_or(y1),
            );
            let (dx, dy) = ((cx1 - cx0) / c.nx as f64, (cy1 - cy0) / c.ny as f64);
            let rects = (0..c.ny)
                .flat_map(|iy| (0..c.nx).map(move |ix| (ix, iy)))
                .filter_map(|(ix, iy)| {
                    let col = c.colors.get(iy * c.nx + ix).copied().flatten()?;
                    let (a, b) = (cx0 + ix as f64 * dx, cy0 + iy as f64 * dy);
                    Some(Rectangle::new([(a, b), (a + dx, b + dy)], col.filled()))
                });
            chart.draw_series(rects).map_err(pe)?;
            for (name, col) in &c.legend {
                let col = *col;
                chart
                    .draw_series(std::iter::empty::<Circle<(f64, f64), u32>>())
                    .map_err(pe)?
                    .label(name.as_str())
                    .legend(move |(x, y)| {
                        Rectangle::new([(x, y - 6), (x + 14, y + 6)], col.filled())
                    });
            }
        }

        for s in &self.series {
            let mapped: Vec<Option<(f64, f64)>> = s
                .points
                .iter()
                .map(|&(x, y)| Some((self.x.map(x)?, self.y.map(y)?)))
                .collect();
            // Split at unmappable points so NaN or non-positive log data break the line.
            let segments: Vec<Vec<(f64, f64)>> = mapped
                .split(|p| p.is_none())
                .filter(|seg| !seg.is_empty())
                .map(|seg| seg.iter().flatten().copied().collect())
                .collect();
            let color = s.color;
            let width = s.width;
            let mut first = true;
            for seg in segments {
                let anno = match s.style {
                    Style::Line => chart
                        .draw_series(LineSeries::new(seg, color.stroke_width(width)))
                        .map_err(pe)?,
                    Style::Dashed => chart
                        .draw_series(DashedLineSeries::new(seg, 8, 5, color.stroke_width(width)))
                        .map_err(pe)?,
                    Style::Points => chart
                        .draw_series(
                            seg.into_iter()
                                .map(|p| Circle::new(p, width, color.filled())),
                        )
                        .map_err(pe)?,
                    Style::LinePoints => {
                        chart
                            .draw_series(
                                seg.iter()
                                    .map(|&p| Circle::new(p, width + 1, color.filled())),
                            )
                            .map_err(pe)?;
                        chart
                            .draw_series(LineSeries::new(seg, color.stroke_width(width)))
                            .map_err(pe)?
                    }
                };
                if first {
                    if let Some(label) = &s.label {
                        let style = s.style;
                        anno.label(label.as_str()).legend(
                            move |(x, y)| -> DynElement<'static, _, _> {
                                match style {
                                    Style::Points => {
                                        Circle::new((x + 10, y), 4, color.filled()).into_dyn()
                                    }
                                    _ => PathElement::new(
                                        vec![(x, y), (x + 20, y)],
                                        color.stroke_width(3),
                                    )
                                    .into_dyn(),
                                }
                            },
                        );
                    }
                    first = false;
                }
            }
        }

        for l in &self.labels {
            if let (Some(x), Some(y)) = (self.x.map(l.at.0), self.y.map(l.at.1)) {
                chart
                    .draw_series(std::iter::once(Text::new(
                        l.text.clone(),
                        (x, y),
                        (FAMILY, 15).into_font().color(&l.color),
                    )))
                    .map_err(pe)?;
            }
        }

        if let Some(key) = key_area {
            self.draw_outside_legend(&key)?;
        } else if has_legend && self.legend != Legend::None {
            let pos = match self.legend {
                Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
                Legend::LowerRight => SeriesLabelPosition::LowerRight,
                Legend::LowerLeft => SeriesLabelPosition::LowerLeft,
                _ => SeriesLabelPosition::UpperRight,
            };
            chart
                .configure_series_labels()
                .position(pos)
                .label_font((FAMILY, 14))
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK.mix(0.4))
                .draw()
                .map_err(pe)?;
        }
        Ok(())
    }
}

impl Chart {
    /// The legend of [`Legend::Outside`]: cell-map entries (squares), then labelled series
    /// (their line, dashes or dot), top-aligned with the plot, in the area right of it.
    fn draw_outside_legend<DB: DrawingBackend>(&self, key: &DrawingArea<DB, Shift>) -> Result<()> {
        let font = (FAMILY, 14).into_font().color(&BLACK);
        let mut y = 52;
        let row = 21;
        if let Some(c) = &self.cells {
            for (name, col) in &c.legend {
                key.draw(&Rectangle::new([(6, y - 6), (22, y + 6)], col.filled()))
                    .map_err(pe)?;
                key.draw(&Text::new(name.clone(), (30, y - 8), font.clone()))
                    .map_err(pe)?;
                y += row;
            }
        }
        for s in &self.series {
            let Some(label) = &s.label else { continue };
            let c = s.color;
            match s.style {
                Style::Points => {
                    key.draw(&Circle::new((14, y), 4, c.filled())).map_err(pe)?;
                }
                Style::Dashed => {
                    for x in [4, 14] {
                        key.draw(&PathElement::new(
                            vec![(x, y), (x + 7, y)],
                            c.stroke_width(3),
                        ))
                        .map_err(pe)?;
                    }
                }
                _ => {
                    key.draw(&PathElement::new(vec![(4, y), (24, y)], c.stroke_width(3)))
                        .map_err(pe)?;
                }
            }
            key.draw(&Text::new(label.clone(), (30, y - 8), font.clone()))
                .map_err(pe)?;
            y += row;
        }
        Ok(())
    }
}

/// A grid of charts drawn as one picture.
pub struct Grid<'a> {
    /// Rows.
    pub rows: usize,
    /// Columns.
    pub cols: usize,
    /// Panels, row-major; fewer than `rows * cols` leaves the rest blank.
    pub charts: &'a [Chart],
}

impl Draw for Grid<'_> {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let cells = area.split_evenly((self.rows.max(1), self.cols.max(1)));
        for (chart, cell) in self.charts.iter().zip(cells.iter()) {
            chart.draw(cell)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{color, viridis};

    #[test]
    fn log_ticks_are_powers_of_ten() {
        assert_eq!(tick_label(true, -4.0, 5.0), "1e-4");
        assert_eq!(tick_label(true, 0.0, 5.0), "1");
        assert_eq!(tick_label(false, 0.25, 1.0), "0.25");
        assert_eq!(tick_label(false, 3.0, 1.0), "3");
        // Off-decade ticks keep their significant digits in every decade.
        assert_eq!(tick_label(true, -3.5, 5.0), "3.2e-4");
        assert_eq!(tick_label(true, 0.5, 5.0), "3.16");
    }

    #[test]
    fn a_rounded_zero_tick_reads_0_but_small_axes_keep_their_values() {
        // The tick generator's 0 on an axis from −0.5 to 0.5 (seen in the springs bench).
        assert_eq!(tick_label(false, -1.1e-16, 1.0), "0");
        assert_eq!(tick_label(false, 1e-17, 1.0), "0");
        // On an axis of span 1e-12, 1e-13 is a real tick.
        assert_eq!(tick_label(false, 1e-13, 1e-12), "1.0e-13");
        assert_eq!(tick_label(false, -2e-4, 1e-3), "-2.0e-4");
    }

    #[test]
    fn every_chart_feature_draws_to_svg() {
        let cells = CellMap {
            x: (1e-4, 10.0),
            y: (0.0, 2.0),
            nx: 3,
            ny: 2,
            colors: vec![
                Some(color(0)),
                None,
                Some(color(1)),
                Some(viridis(0.5)),
                None,
                None,
            ],
            legend: vec![("l = 2".into(), color(0))],
        };
        let mut chart = Chart::new(
            "title κ̃_R",
            Axis::log("κ̃_R"),
            Axis::lin("|γ̃_R|").range(0.0, 2.0),
        )
        .with(Series::line(
            "solid",
            vec![(1e-3, 0.5), (f64::NAN, 0.7), (1.0, 1.5), (2.0, 1.0)],
            color(2),
        ))
        .with(Series::dashed(
            "dashed",
            vec![(1e-3, 1.0), (1.0, 0.2)],
            color(3),
        ))
        .with(Series::points("points", vec![(0.1, 0.1), (-1.0, 0.3)], color(4)).unlabelled())
        .label((0.01, 1.8), "marker", BLACK);
        chart.cells = Some(cells);
        chart.legend = Legend::LowerLeft;
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (560, 420)).into_drawing_area();
            root.fill(&WHITE).unwrap();
            Grid {
                rows: 1,
                cols: 1,
                charts: std::slice::from_ref(&chart),
            }
            .draw(&root)
            .unwrap();
            root.present().unwrap();
        }
        for text in ["title", "solid", "dashed", "l = 2", "marker", "1e-2"] {
            assert!(svg.contains(text), "SVG lacks {text}");
        }
        assert!(
            !svg.contains(">points<"),
            "unlabelled series must stay out of the legend"
        );
    }
}

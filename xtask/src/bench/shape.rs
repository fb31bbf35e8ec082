//! Error-vs-runtime benchmarks of the shape area: the all-minima search (Newton tolerance, grid
//! size), the transition-line tracer (step length, corrector tolerance), the 400 × 400 phase
//! diagram. Feature sharpening has its own module, `shape_cylinder.rs`.

use super::{BenchOpts, Row, time_per_call};
use elastocap_shape::{
    Ellipsoid, LineKind, MinimaOptions, MooneyRivlin, Shape, TraceOptions, Window, critical_point,
    first_order_point, phase_grid, transition_lines,
};
use std::time::Instant;

/// A row of the shape area (also the cylinder and cone benchmarks').
pub(super) fn row(
    method: &str,
    knob: &str,
    kv: f64,
    error: f64,
    kind: &str,
    s: f64,
    note: &str,
) -> Row {
    Row::new("shape", method, knob, kv, error, kind, s, note)
}

fn mr(kappa_r: f64) -> impl Fn(f64) -> Ellipsoid<MooneyRivlin> + Sync + Copy {
    move |alpha| Ellipsoid {
        material: MooneyRivlin { alpha },
        kappa_r,
        gamma_r: 0.0,
        lambda0: 1.0,
    }
}

/// Bodies with one, two (near the critical point, energies 1e-5 apart) and three minima.
fn cases() -> anyhow::Result<Vec<Ellipsoid<MooneyRivlin>>> {
    let (gs, as_) = critical_point(0.3)?;
    let mut v = Vec::new();
    for (alpha, gamma) in [
        (as_, gs - 0.01),
        (as_, gs - 1e-4),
        (0.2, -3.04),
        (0.8, -3.03),
        (0.6, -4.5),
        (0.3, -2.0),
    ] {
        let mut e = mr(0.3)(alpha);
        e.gamma_r = gamma;
        v.push(e);
    }
    Ok(v)
}

fn minimiser_rows(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let budget = if opts.quick { 0.05 } else { 0.5 };
    let cases = cases()?;
    let reference: Vec<Vec<f64>> = cases
        .iter()
        .map(|e| {
            let o = MinimaOptions {
                tol: 1e-15,
                grid: 1600,
                ..Default::default()
            };
            e.minima(&o)
                .map(|r| r.minima.iter().map(|m| m.lambda).collect())
        })
        .collect::<Result<_, _>>()?;
    let err_of = |o: &MinimaOptions| -> anyhow::Result<f64> {
        let mut worst: f64 = 0.0;
        for (e, r) in cases.iter().zip(&reference) {
            let got: Vec<f64> = e.minima(o)?.minima.iter().map(|m| m.lambda).collect();
            if got.len() != r.len() {
                return Ok(f64::INFINITY);
            }
            for (a, b) in got.iter().zip(r) {
                worst = worst.max((a - b).abs());
            }
        }
        Ok(worst)
    };
    let time_of = |o: &MinimaOptions| {
        time_per_call(budget, || {
            cases
                .iter()
                .map(|e| e.minima(o).map(|r| r.minima.len()).unwrap_or(0))
                .sum::<usize>()
        }) / cases.len() as f64
    };
    let mut rows = Vec::new();
    for tol in [1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14] {
        let o = MinimaOptions {
            tol,
            ..Default::default()
        };
        rows.push(row(
            "all local minima (grid + F'''/F'' refinement + safeguarded Newton)",
            "tol",
            tol,
            err_of(&o)?,
            "max abs(λ − λ_ref) over 6 bodies (ref: tol 1e-15, grid 1600); ∞ if a minimum is missed",
            time_of(&o),
            "grid 400, λ ∈ [0.02, 50]; per body",
        ));
    }
    for grid in [20, 50, 100, 200, 400, 800] {
        let o = MinimaOptions {
            grid,
            ..Default::default()
        };
        rows.push(row(
            "all local minima (grid + F'''/F'' refinement + safeguarded Newton)",
            "grid",
            grid as f64,
            err_of(&o)?,
            "max abs(λ − λ_ref) over 6 bodies; ∞ if a minimum is missed",
            time_of(&o),
            "tol 1e-14; per body",
        ));
    }
    Ok(rows)
}

/// γ̃ on the worm–pancake line at `alpha`, solved directly to rounding.
fn exact_line_gamma(alpha: f64, guess: (f64, f64, f64)) -> Option<f64> {
    first_order_point(&mr(0.3)(alpha), guess.0, guess.1, guess.2, 1e-15).map(|p| p.0)
}

fn tracer_rows(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let win = Window {
        x: (0.0, 1.0),
        gamma: (-2.5, -5.0),
    };
    let base = TraceOptions {
        seeds: (8, 40),
        ..Default::default()
    };
    let wp = LineKind::FirstOrder {
        low: Shape::Pancake,
        high: Shape::Worm,
    };
    let probe: Vec<f64> = (0..9).map(|i| 0.47 + 0.01 * i as f64).collect();
    let mut rows = Vec::new();
    let steps: &[f64] = if opts.quick {
        &[0.05, 0.01]
    } else {
        &[0.05, 0.02, 0.01, 0.005, 0.002]
    };
    for &max_step in steps {
        let o = TraceOptions { max_step, ..base };
        let t0 = Instant::now();
        let lines = transition_lines(mr(0.3), &win, &o)?;
        let secs = t0.elapsed().as_secs_f64();
        let line = lines
            .iter()
            .find(|l| l.kind == wp)
            .ok_or_else(|| anyhow::anyhow!("no worm–pancake line"))?;
        // Interpolation error of the traced polyline against direct solves at probe α̃.
        let mut worst: f64 = 0.0;
        for &a in &probe {
            let Some(w) = line
                .points
                .windows(2)
                .find(|w| (w[0].x - a) * (w[1].x - a) <= 0.0 && w[0].x != w[1].x)
            else {
                continue;
            };
            let t = (a - w[0].x) / (w[1].x - w[0].x);
            let g = w[0].gamma_r + t * (w[1].gamma_r - w[0].gamma_r);
            let guess = (g, w[0].lambdas[0], w[0].lambdas[1]);
            if let Some(ge) = exact_line_gamma(a, guess) {
                worst = worst.max((g - ge).abs());
            }
        }
        rows.push(row(
            "transition lines (continuation)",
            "max_step",
            max_step,
            worst,
            "max abs(γ̃(α̃) − γ̃_exact) of the linearly interpolated worm–pancake line, α̃ ∈ [0.47, 0.55]",
            secs,
            "all lines of Fig. 3b (κ̃_R = 0.3), seeds 8 × 40, per run",
        ));
    }
    for tol in [1e-4, 1e-6, 1e-8, 1e-10, 1e-13] {
        let o = TraceOptions { tol, ..base };
        let t0 = Instant::now();
        let lines = transition_lines(mr(0.3), &win, &o)?;
        let secs = t0.elapsed().as_secs_f64();
        let line = lines
            .iter()
            .find(|l| l.kind == wp)
            .ok_or_else(|| anyhow::anyhow!("no worm–pancake line"))?;
        // Corrector error at the line's own points.
        let mut worst: f64 = 0.0;
        for p in line
            .points
            .iter()
            .filter(|p| p.lambdas.len() == 2)
            .step_by(7)
        {
            if let Some(ge) = exact_line_gamma(p.x, (p.gamma_r, p.lambdas[0], p.lambdas[1])) {
                worst = worst.max((p.gamma_r - ge).abs());
            }
        }
        rows.push(row(
            "transition lines (continuation)",
            "tol",
            tol,
            worst,
            "max abs(γ̃ − γ̃_exact) at the traced points of the worm–pancake line",
            secs,
            "max_step 0.01, per run",
        ));
    }
    Ok(rows)
}

fn grid_rows(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let n = if opts.quick { 100 } else { 400 };
    let xs: Vec<f64> = (0..n).map(|i| (i as f64 + 0.5) / n as f64).collect();
    let gs: Vec<f64> = (0..n)
        .map(|i| -(2.5 + 2.5 * (i as f64 + 0.5) / n as f64))
        .collect();
    let fine = phase_grid(
        mr(0.3),
        &xs,
        &gs,
        &MinimaOptions {
            grid: 1600,
            ..Default::default()
        },
    )?;
    let mut rows = Vec::new();
    for grid in [100, 400] {
        let o = MinimaOptions {
            grid,
            ..Default::default()
        };
        let t0 = Instant::now();
        let g = phase_grid(mr(0.3), &xs, &gs, &o)?;
        let secs = t0.elapsed().as_secs_f64();
        let differ = g
            .phases
            .iter()
            .zip(&fine.phases)
            .filter(|(a, b)| a != b)
            .count();
        rows.push(row(
            &format!(
                "phase diagram {n} × {n} (rayon, {} threads)",
                rayon::current_num_threads()
            ),
            "grid",
            grid as f64,
            differ as f64 / g.phases.len() as f64,
            "fraction of cells whose global phase differs from a grid-1600 run",
            secs,
            "Fig. 3b window α̃ ∈ [0, 1], γ̃_R ∈ [−5, −2.5], κ̃_R = 0.3; per diagram",
        ));
    }
    Ok(rows)
}

/// Near the critical point: how close the traced lines come (series continuation), and the
/// critical end point of λ₀ ≠ 1.
fn critical_rows(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let budget = if opts.quick { 0.05 } else { 0.5 };
    let (gs, as_) = critical_point(0.3)?;
    let win = Window {
        x: (0.0, 1.0),
        gamma: (-2.5, -5.0),
    };
    let mut rows = Vec::new();
    for max_step in [0.05, 0.01] {
        let o = TraceOptions {
            max_step,
            seeds: (8, 40),
            ..Default::default()
        };
        let t0 = Instant::now();
        let lines = transition_lines(mr(0.3), &win, &o)?;
        let secs = t0.elapsed().as_secs_f64();
        // The solved point nearest to the critical point on each line (the critical point
        // itself, lambdas = [1.0], excluded); the worst line counts.
        let mut worst: f64 = 0.0;
        for l in lines.iter().filter(|l| l.kind != LineKind::SphereStability) {
            let d = l
                .points
                .iter()
                .filter(|p| p.lambdas != [1.0])
                .map(|p| (p.x - as_).abs().hypot((p.gamma_r - gs) / 2.5))
                .fold(f64::INFINITY, f64::min);
            worst = worst.max(d);
        }
        rows.push(row(
            "transition lines to the critical point (Landau-series continuation)",
            "max_step",
            max_step,
            worst,
            "max over lines of the window distance from the critical point to the nearest solved point",
            secs,
            "all lines of Fig. 3b (κ̃_R = 0.3), seeds 8 × 40, per run; series order 24",
        ));
    }
    for tol in [1e-8, 1e-13] {
        let make = |a| Ellipsoid {
            lambda0: 1.00001,
            ..mr(0.3)(a)
        };
        let c = elastocap_shape::critical_end_point_along(make, 0.0, 1.0, tol)?;
        let mut e = make(c.parameter);
        e.gamma_r = c.gamma_r;
        let d = e.derivatives(c.lambda);
        let err = d[1].abs().max(d[2].abs()).max(d[3].abs());
        let secs = time_per_call(budget, || {
            std::hint::black_box(elastocap_shape::critical_end_point_along(
                make, 0.0, 1.0, tol,
            ))
        });
        rows.push(row(
            "critical end point, λ₀ ≠ 1 (Newton in (λ, α̃), continued in λ₀)",
            "tol",
            tol,
            err,
            "max(|F̃'|, |F̃''|, |F̃'''|) at the end point",
            secs,
            "Mooney–Rivlin κ̃_R = 0.3, λ₀ = 1.00001, per call",
        ));
    }
    Ok(rows)
}

pub(super) fn run(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let mut rows = minimiser_rows(opts)?;
    rows.extend(tracer_rows(opts)?);
    rows.extend(critical_rows(opts)?);
    rows.extend(grid_rows(opts)?);
    Ok(rows)
}

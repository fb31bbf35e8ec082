//! Diagnostic probe: one spacing of the continuum-limit study (the `continuum-limit` scene's
//! runs at an edge the scene does not run by default), each sweep step printed as it finishes
//! and each seed's transition when its run ends.
//! `cargo run --release -p elastocap-springs --example probe_limit -- EDGE [SEED ...] [--max-iterations N] [--to LAMBDA_M] [--step STEP] [--keep-orientation]`
//!
//! `--max-iterations` caps each relaxation's Newton iterations (the study's default is 200): on
//! a fine mesh a relaxation that does not converge past the transition costs that many
//! factorisations, three times per step (the step is halved twice) and for two steps, before
//! the run stops marked.
//!
//! `--to` moves the end of the λ_m grid (the study's is 0.3): under the study's scaling the
//! network's surface stress at a given λ_m shrinks in proportion to the edge, so below a = 0.1
//! the grid must reach lower λ_m for the same |γ̃_R|.
//!
//! `--step` sets the grid step (the study's is 0.025; the smallest sub-step stays a quarter of
//! it): a finer grid narrows the bracket of a transition whose relaxations past it fail.
//!
//! `--keep-orientation` makes every relaxation reject trial points that invert a cell
//! (`NewtonOptions::keep_orientation`).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure
use elastocap_springs::transition::{LimitOptions, continuum_limit_with};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let mut max_iterations = None;
    if let Some(i) = args.iter().position(|a| a == "--max-iterations") {
        let n: usize = args
            .get(i + 1)
            .ok_or("--max-iterations needs a number")?
            .parse()?;
        max_iterations = Some(n);
        args.drain(i..=i + 1);
    }
    let mut to = None;
    if let Some(i) = args.iter().position(|a| a == "--to") {
        let v: f64 = args.get(i + 1).ok_or("--to needs a number")?.parse()?;
        to = Some(v);
        args.drain(i..=i + 1);
    }
    let mut step = None;
    if let Some(i) = args.iter().position(|a| a == "--step") {
        let v: f64 = args.get(i + 1).ok_or("--step needs a number")?.parse()?;
        step = Some(v);
        args.drain(i..=i + 1);
    }
    let keep_orientation = args.iter().any(|a| a == "--keep-orientation");
    args.retain(|a| a != "--keep-orientation");
    let edge: f64 = args.first().map(|s| s.parse()).transpose()?.unwrap_or(0.3);
    let seeds: Vec<u64> = args[1.min(args.len())..]
        .iter()
        .map(|s| s.parse())
        .collect::<Result<_, _>>()?;
    let mut lo = LimitOptions::paper(vec![edge])?;
    if !seeds.is_empty() {
        lo.seeds = seeds;
    }
    if let Some(n) = max_iterations {
        lo.sweep.newton.max_iterations = n;
    }
    if let Some(v) = to {
        lo.sweep.to = v;
    }
    lo.sweep.newton.keep_orientation = keep_orientation;
    if let Some(v) = step {
        lo.sweep.step = v;
        lo.sweep.min_step = v / 4.0;
    }
    let t0 = std::time::Instant::now();
    let limit = continuum_limit_with(
        &lo,
        |e, seed, s| {
            println!(
                "[{:6.0} s] edge {e} seed {seed}: λm {:.4} |γ̃_R| {:.4} strain {:+.4} eig {:?} conv {} inv {}",
                t0.elapsed().as_secs_f64(),
                s.lambda_m,
                s.gamma_r_abs,
                s.signed_strain,
                s.lowest_eigenvalue,
                s.converged,
                s.inverted_cells
            );
        },
        |r| {
            let t = &r.run;
            println!(
                "edge {} seed {}: {} vertices, mean edge {:.4}, μ {:.4}, transition {:?} at |γ̃_R| {:?}, \
                 {:?}, snap {}, unconverged stop {}, {} steps, {:.0} s",
                r.edge,
                r.seed,
                t.vertices,
                t.edge_mean,
                r.mu,
                t.transition,
                t.transition_gamma_r_abs,
                t.selected,
                t.snap_through,
                t.stopped_unconverged,
                t.steps.len(),
                t.seconds
            );
        },
    )?;
    println!(
        "μ mean {:.4}; total {:.0} s",
        limit.mu_mean,
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}

//! Diagnostic probe: one spacing of the continuum-limit study (the `continuum-limit` scene's
//! runs at an edge the scene does not run by default), each seed's sweep to the first
//! transition printed as it finishes.
//! `cargo run --release -p elastocap-springs --example probe_limit -- EDGE [SEED ...]`
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure
use elastocap_springs::transition::{LimitOptions, continuum_limit};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let edge: f64 = args.get(1).map(|s| s.parse()).transpose()?.unwrap_or(0.3);
    let seeds: Vec<u64> = args[2.min(args.len())..]
        .iter()
        .map(|s| s.parse())
        .collect::<Result<_, _>>()?;
    let mut lo = LimitOptions::paper(vec![edge])?;
    if !seeds.is_empty() {
        lo.seeds = seeds;
    }
    let t0 = std::time::Instant::now();
    let limit = continuum_limit(&lo, |r| {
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
        for s in &t.steps {
            println!(
                "  λm {:.4} |γ̃_R| {:.4} strain {:+.4} eig {:?} conv {} inv {}",
                s.lambda_m,
                s.gamma_r_abs,
                s.signed_strain,
                s.lowest_eigenvalue,
                s.converged,
                s.inverted_cells
            );
        }
    })?;
    println!(
        "μ mean {:.4}; total {:.0} s",
        limit.mu_mean,
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}

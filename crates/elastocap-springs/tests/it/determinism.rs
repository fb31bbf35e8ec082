//! The same mesh and scene give the same result bit for bit whatever the thread count: the
//! assembly sums fixed chunks in a fixed order, and faer's parallel factorisation (used from
//! 4,000 unknowns) splits its block updates over output blocks only. Checked on a ball large
//! enough for both to run in parallel (≈ 1,400 vertices, 4,200 unknowns), through a short sweep,
//! in rayon pools of 1, 2 and 8 threads.

use elastocap_springs::sweep::{SweepOptions, sweep};
use elastocap_springs::{Conventions, Material, Model, Objective, SpringConstant};

/// Final coordinates and per-step report numbers, as bit patterns.
type Bits = (Vec<u64>, Vec<u64>);

fn run() -> Bits {
    let mesh = elastocap_mesh::ball(1.0, 0.17, 5).unwrap();
    let c = Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    };
    let mut model = Model::new(&mesh, Material::paper(0.4), c, 1.0).unwrap();
    assert!(
        model.dim() > 4000,
        "{} unknowns: too few for the parallel factorisation",
        model.dim()
    );
    let mut x = model.rest_positions().to_vec();
    let opts = SweepOptions {
        to: 0.9,
        step: 0.05,
        ..Default::default()
    };
    let recs = sweep(&mut model, &mut x, &opts, |_, _| Ok(())).unwrap();
    let mut numbers: Vec<u64> = Vec::new();
    for r in &recs {
        assert!(r.report.converged);
        numbers.push(r.report.energy.to_bits());
        numbers.push(r.report.gradient_inf.to_bits());
        numbers.push(r.report.lowest_eigenvalue.unwrap_or(f64::NAN).to_bits());
        numbers.push(r.iterations as u64);
    }
    (x.iter().map(|v| v.to_bits()).collect(), numbers)
}

#[test]
fn a_sweep_is_bitwise_the_same_on_1_2_and_8_threads() {
    let results: Vec<(usize, Bits)> = [1usize, 2, 8]
        .iter()
        .map(|&t| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .unwrap();
            (t, pool.install(run))
        })
        .collect();
    let (_, first) = &results[0];
    for (t, r) in &results[1..] {
        assert_eq!(
            r.1, first.1,
            "step reports differ between 1 and {t} threads"
        );
        let differing = r.0.iter().zip(&first.0).filter(|(a, b)| a != b).count();
        assert_eq!(
            differing, 0,
            "{differing} coordinates differ between 1 and {t} threads"
        );
    }
}

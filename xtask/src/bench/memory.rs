//! Peak resident memory of the mesher and the simulator (the resource limits of docs/robustness.md): the ball
//! mesher at edge a = 0.1 and 0.05, and the simulator on those meshes — at a = 0.1 its setup
//! (model, symbolic Cholesky factorisation, the factor's storage) and one relaxation (λ_m 1.0 →
//! 0.95, Newton to ‖g‖∞ ≤ 1e-8); at a = 0.05 its setup only (one relaxation there takes minutes:
//! see the springs rows). `--quick`: a = 0.3 and 0.2. Peak RSS is VmHWM of this process, reset
//! before each row (`/proc/self/clear_refs`); the note gives the RSS before the row too, so the
//! row's own share is the difference. The row's `error` is the mesh's volume deficit for the
//! mesher and the final ‖g‖∞ for the relaxation (NaN for setup only); its time is the row's wall
//! time. Run alone with `cargo xtask bench memory`.

use std::time::Instant;

use super::springs::{load, mesh_at, model, reset_peak, vm_kib};
use super::{BenchOpts, Row};
use elastocap_springs::Objective as _;
use elastocap_springs::solve::{Newton, NewtonOptions};

fn row(method: &str, a: f64, error: f64, kind: &str, s: f64, note: String) -> Row {
    Row::new("memory", method, "edge a", a, error, kind, s, note)
}

/// (peak MiB since the reset, RSS MiB before, whether the reset worked).
struct Peak {
    before: u64,
    reset: bool,
}

impl Peak {
    fn start() -> Peak {
        let reset = reset_peak();
        Peak {
            before: vm_kib("VmRSS:").unwrap_or(0) / 1024,
            reset,
        }
    }
    fn note(&self) -> String {
        let hwm = vm_kib("VmHWM:").unwrap_or(0) / 1024;
        format!(
            "peak RSS {hwm} MiB (VmHWM{}; {} MiB before the row)",
            if self.reset {
                " reset before the row"
            } else {
                " since start: reset unavailable"
            },
            self.before
        )
    }
}

pub(super) fn run(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let sizes: &[f64] = if opts.quick {
        &[0.3, 0.2]
    } else {
        &[0.1, 0.05]
    };
    let exact = 4.0 / 3.0 * std::f64::consts::PI;
    let mut rows = Vec::new();
    for &a in sizes {
        eprintln!("  memory: mesher at a = {a}");
        let peak = Peak::start();
        let t0 = Instant::now();
        let (edge, mesh) = mesh_at(a)?;
        let s = t0.elapsed().as_secs_f64();
        rows.push(row(
            "peak memory: elastocap ball mesher (radius 1, seed 1)",
            edge,
            1.0 - mesh.volume() / exact,
            "1 − V_mesh/(4π/3), unit ball",
            s,
            format!(
                "{}; {} vertices, {} tets; load average {}",
                peak.note(),
                mesh.vertices.len(),
                mesh.tets.len(),
                load()
            ),
        ));

        eprintln!("  memory: simulator at a = {a}");
        let relax = a >= 0.1;
        let peak = Peak::start();
        let t0 = Instant::now();
        let mut m = model(&mesh)?;
        let fixed = m.gauge_dofs(m.rest_positions())?;
        let mut newton = Newton::new(
            &m,
            NewtonOptions {
                gradient_tol: 1e-8,
                fixed,
                ..Default::default()
            },
        )?;
        let nnz = newton.factor_nnz();
        let (error, what) = if relax {
            m.set_lambda_m(0.95)?;
            let mut x = m.rest_positions().to_vec();
            let rep = newton.minimize(&m, &mut x)?;
            (
                rep.gradient_inf,
                format!(
                    "setup and one relaxation (λ_m 1.0 → 0.95 from rest, {} Newton iterations, \
                     converged {})",
                    rep.iterations, rep.converged
                ),
            )
        } else {
            (
                f64::NAN,
                "setup only (model, symbolic Cholesky, factor storage)".into(),
            )
        };
        let s = t0.elapsed().as_secs_f64();
        rows.push(row(
            "peak memory: elastocap simulator, Newton (the paper's material, k ∝ r₀²)",
            edge,
            error,
            "final ‖g‖∞ (NaN: setup only)",
            s,
            format!(
                "{what}; {} dofs, Cholesky factor {nnz} entries ({} MiB of values); {}; load \
                 average {}",
                m.dim(),
                nnz * 8 / (1 << 20),
                peak.note(),
                load()
            ),
        ));
    }
    Ok(rows)
}

//! Cells outside the dihedral targets (15°, 155°) of cylinder, cone and frustum meshes, with
//! where their vertices sit (RIM, disk centre CEN, disk "cap", lateral "side", interior "in"):
//! `cargo run --release --example probe_slivers -- 0.15`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure
use elastocap_mesh::{MeshOptions, SLIVER_DIHEDRAL_DEG, Solid, dihedral_angles, mesh_solid_with};

fn class(s: &Solid, p: [f64; 3]) -> &'static str {
    let (h, r0, r1) = match *s {
        Solid::Cylinder {
            half_height,
            radius,
        } => (half_height, radius, radius),
        Solid::Cone {
            half_height,
            radius,
        } => (half_height, radius, 0.0),
        Solid::TruncatedCone {
            half_height,
            bottom_radius,
            top_radius,
        } => (half_height, bottom_radius, top_radius),
        _ => return "?",
    };
    let rho = p[0].hypot(p[2]);
    let t = (p[1] + h) / (2.0 * h);
    let rr = r0 + (r1 - r0) * t;
    let cap = (p[1].abs() - h).abs() < 1e-12;
    let side = (rho - rr).abs() < 1e-9;
    match (cap, side) {
        (true, true) => "RIM",
        (true, false) if rho < 1e-12 => "CEN",
        (true, false) => "cap",
        (false, true) => "side",
        _ => "in",
    }
}

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let a = args.first().copied().unwrap_or(0.15);
    let solids = [
        Solid::Cylinder {
            half_height: 0.8,
            radius: 0.5,
        },
        Solid::Cone {
            half_height: 0.8,
            radius: 0.6,
        },
        Solid::TruncatedCone {
            half_height: 1.0,
            bottom_radius: 0.8,
            top_radius: 0.3,
        },
        Solid::Cylinder {
            half_height: 0.7,
            radius: 0.6,
        },
        Solid::Cone {
            half_height: 0.7,
            radius: 0.7,
        },
        Solid::TruncatedCone {
            half_height: 0.8,
            bottom_radius: 0.8,
            top_radius: 0.4,
        },
    ];
    for s in solids {
        for seed in 1..=4u64 {
            let t0 = std::time::Instant::now();
            let (m, r) = mesh_solid_with(&s, a, seed, &MeshOptions::default()).unwrap();
            let dt = t0.elapsed().as_secs_f64();
            let q = m.quality();
            println!(
                "{s:?} seed {seed}: V={} T={} dih=[{:.1},{:.1}] slivers {}->{} off {} peeled {} rounds {} {:.2}s vol {:.2e}",
                m.vertices.len(),
                m.tets.len(),
                q.min_dihedral_deg,
                q.max_dihedral_deg,
                r.slivers_before,
                r.slivers_after,
                r.off_target_after,
                r.peeled,
                r.sliver_rounds,
                dt,
                1.0 - m.volume() / s.volume()
            );
            for t in &m.tets {
                let p = t.map(|i| m.vertices[i]);
                let d = dihedral_angles(p).map(f64::to_degrees);
                let lo = d.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = d.iter().copied().fold(0.0, f64::max);
                if lo < 15.0 || hi > 155.0 {
                    let c: Vec<String> = p
                        .iter()
                        .map(|&x| {
                            format!("{}(y={:.2},ρ={:.2})", class(&s, x), x[1], x[0].hypot(x[2]))
                        })
                        .collect();
                    println!(
                        "   {} lo {lo:.1} hi {hi:.1}: {}",
                        if lo < SLIVER_DIHEDRAL_DEG {
                            "SLIVER"
                        } else {
                            "off"
                        },
                        c.join(" ")
                    );
                }
            }
        }
    }
}

//! `elastocap mesh`: disordered tetrahedral meshes for the spring model (Methods, "Microscopic
//! Model"), through [`elastocap_mesh`].
//!
//! Lengths are in the unit of `--radius` (the paper's ball has R = 1, typical edge a = 0.2).
//! The file is ASCII VTU (ParaView, meshio), whatever the name's extension, with the point data
//! `boundary` and the cell data `surface` and `radius_ratio`.

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::Context as _;
use clap::{Args, Subcommand};
use elastocap_mesh::{Solid, ball, edge_for_vertices};
use serde_json::json;

use crate::Output;
use crate::command::{Global, Run};
use crate::error::{Flag, flags};
use crate::output::{json_num, num};

/// Arguments of `elastocap mesh`.
#[derive(Debug, Args)]
pub struct MeshArgs {
    /// The `mesh` subcommand.
    #[command(subcommand)]
    pub command: MeshCommand,
}

/// The `mesh` subcommands.
#[derive(Debug, Subcommand)]
pub enum MeshCommand {
    /// A disordered tetrahedral mesh of a ball, written as VTU, with its size and quality
    Ball(BallArgs),
}

impl Run for MeshArgs {
    fn run(&self, global: &Global) -> anyhow::Result<Output> {
        match &self.command {
            MeshCommand::Ball(a) => a.run(global),
        }
    }
}

/// Arguments of `elastocap mesh ball`.
#[derive(Debug, Args)]
pub struct BallArgs {
    /// Mean edge length a (the paper uses a = 0.2 at R = 1); at most the radius
    #[arg(
        long,
        allow_negative_numbers = true,
        required_unless_present = "vertices",
        conflicts_with = "vertices"
    )]
    pub edge: Option<f64>,
    /// Choose the edge for about this many vertices instead of giving --edge
    #[arg(long)]
    pub vertices: Option<usize>,
    /// Radius R of the ball
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub radius: f64,
    /// Seed of the random point placement (same seed, same mesh)
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output file (ASCII VTU)
    #[arg(long)]
    pub out: PathBuf,
}

impl Run for BallArgs {
    fn run(&self, _global: &Global) -> anyhow::Result<Output> {
        let radius = self.radius;
        let solid = Solid::Ball { radius };
        let vertices_asked = self.vertices.unwrap_or(0);
        let edge_given = self.edge.unwrap_or(f64::NAN);
        let table: [Flag; 3] = [
            ("radius", "--radius", &radius),
            ("edge", "--edge", &edge_given),
            ("vertices", "--vertices", &vertices_asked),
        ];
        let edge = match (self.edge, self.vertices) {
            (Some(edge), _) => edge,
            (None, Some(n)) => edge_for_vertices(&solid, n).map_err(|e| flags(e, &table))?,
            // clap requires one of the two; keep a message rather than a panic regardless.
            (None, None) => anyhow::bail!("give --edge or --vertices"),
        };
        let mesh = ball(radius, edge, self.seed).map_err(|e| flags(e, &table))?;
        let topo = mesh.topology()?;
        let edges = mesh.edge_stats(&topo.edges);
        let quality = mesh.quality();
        let volume = mesh.volume();
        let exact = 4.0 / 3.0 * PI * radius.powi(3);
        mesh.write_vtu(&self.out)
            .with_context(|| format!("writing the mesh to {}", self.out.display()))?;

        let path = self.out.display().to_string();
        let mut text = String::new();
        let _ = writeln!(
            text,
            "ball of radius R = {}, edge a = {}{}, seed {}",
            num(radius),
            num(edge),
            match self.vertices {
                Some(n) => format!(" (chosen for about {n} vertices)"),
                None => String::new(),
            },
            self.seed
        );
        let _ = writeln!(text, "  wrote {path}");
        let _ = writeln!(
            text,
            "  vertices    {} ({} on the surface)",
            mesh.vertices.len(),
            topo.boundary_vertices.len()
        );
        let _ = writeln!(text, "  tetrahedra  {}", mesh.tets.len());
        let _ = writeln!(
            text,
            "  edges       {}, length mean {} (σ {}, min {}, max {})",
            edges.count,
            num(edges.mean),
            num(edges.std),
            num(edges.min),
            num(edges.max)
        );
        let _ = writeln!(
            text,
            "  dihedral    min {:.2}°, max {:.2}° ({} slivers below 10°)",
            quality.min_dihedral_deg, quality.max_dihedral_deg, quality.slivers
        );
        let _ = writeln!(
            text,
            "  volume      {} (4πR³/3 = {}, {:.2} % short: flat boundary faces)",
            num(volume),
            num(exact),
            100.0 * (1.0 - volume / exact)
        );

        let json = json!({
            "command": "mesh ball",
            "out": path,
            "radius": json_num(radius),
            "edge": json_num(edge),
            "vertices_requested": self.vertices,
            "seed": self.seed,
            "vertices": mesh.vertices.len(),
            "boundary_vertices": topo.boundary_vertices.len(),
            "tets": mesh.tets.len(),
            "edges": edges.count,
            "mean_edge": json_num(edges.mean),
            "edge_std": json_num(edges.std),
            "min_edge": json_num(edges.min),
            "max_edge": json_num(edges.max),
            "min_dihedral_deg": json_num(quality.min_dihedral_deg),
            "max_dihedral_deg": json_num(quality.max_dihedral_deg),
            "slivers": quality.slivers,
            "volume": json_num(volume),
            "exact_volume": json_num(exact),
            "units": {
                "radius": "length unit of the mesh (the paper's R = 1)",
                "edge": "target mean edge a, same length unit",
                "mean_edge": "same length unit",
                "edge_std": "same length unit",
                "min_edge": "same length unit",
                "max_edge": "same length unit",
                "min_dihedral_deg": "degrees",
                "max_dihedral_deg": "degrees",
                "slivers": "tetrahedra with a dihedral angle below 10°",
                "volume": "cube of the length unit",
                "exact_volume": "4πR³/3, cube of the length unit",
            },
        });
        Ok(Output::new(text, json))
    }
}

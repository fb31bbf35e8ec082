//! `elastocap planar`: surface waves of the planar half-space (Methods, "Waves and instabilities
//! in an active elastocapillary half space"), through [`elastocap_dispersion::planar`].
//!
//! Units of Eq. nondim1: lengths in $l_\gamma = |\gamma|/\mu$, times in
//! $\tau_\gamma = l_\gamma\sqrt{\rho/\mu}$, so $\tilde q_\gamma = q\,l_\gamma$,
//! $\tilde\omega_\gamma = \omega\tau_\gamma$, $\tilde\kappa_\gamma = \kappa\mu^2/|\gamma|^3$.

use std::fmt::Write as _;

use clap::{Args, Subcommand};
use elastocap_dispersion::planar::{self, Params, Tension};
use serde_json::json;

use crate::Output;
use crate::command::{Global, Run};
use crate::error::{Flag, flags};
use crate::output::{json_num, num};

/// Arguments of `elastocap planar`.
#[derive(Debug, Args)]
pub struct PlanarArgs {
    /// The `planar` subcommand.
    #[command(subcommand)]
    pub command: PlanarCommand,
}

/// The `planar` subcommands.
#[derive(Debug, Subcommand)]
pub enum PlanarCommand {
    /// Surface-wave frequency ω̃_γ at wavenumber q̃_γ and bending modulus κ̃_γ (Eq. DispersionDimensionless)
    Omega(OmegaArgs),
}

impl Run for PlanarArgs {
    fn run(&self, global: &Global) -> anyhow::Result<Output> {
        match &self.command {
            PlanarCommand::Omega(a) => a.run(global),
        }
    }
}

/// Arguments of `elastocap planar omega`.
#[derive(Debug, Args)]
pub struct OmegaArgs {
    /// Wavenumber q̃_γ = q|γ|/μ > 0
    #[arg(long, allow_negative_numbers = true)]
    pub q: f64,
    /// Bending modulus κ̃_γ = κμ²/|γ|³ ≥ 0
    #[arg(long, allow_negative_numbers = true)]
    pub kappa: f64,
    /// Positive surface tension (sgn γ = +1) instead of the active half-space (sgn γ = −1)
    #[arg(long)]
    pub passive: bool,
}

impl Run for OmegaArgs {
    fn run(&self, _global: &Global) -> anyhow::Result<Output> {
        let (q, kappa) = (self.q, self.kappa);
        let table: [Flag; 2] = [("q_gamma", "--q", &q), ("kappa_gamma", "--kappa", &kappa)];
        let params = if self.passive {
            Params::passive(kappa)
        } else {
            Params::active(kappa)
        };
        let root = params.solve(q).map_err(|e| flags(e, &table))?;
        let band = match params.tension {
            Tension::Active => planar::unstable_band(kappa).map_err(|e| flags(e, &table))?,
            Tension::Passive => None,
        };
        let (tension, sign) = match params.tension {
            Tension::Active => ("active", "sgn γ = −1"),
            Tension::Passive => ("passive", "sgn γ = +1"),
        };
        let stability = if root.omega2 > 0.0 {
            "stable"
        } else if root.omega2 < 0.0 {
            "unstable"
        } else {
            "marginal"
        };
        let growth_rate = if root.omega2 < 0.0 {
            root.omega.im
        } else {
            0.0
        };

        let mut text = String::new();
        let _ = writeln!(
            text,
            "{tension} half-space ({sign}), q̃_γ = {}, κ̃_γ = {}",
            num(q),
            num(kappa)
        );
        match stability {
            "stable" => {
                let _ = writeln!(
                    text,
                    "  ω̃_γ   = {:<16} real: stable, a propagating surface wave",
                    num(root.omega.re)
                );
            }
            "unstable" => {
                let _ = writeln!(
                    text,
                    "  ω̃_γ   = {:<16} imaginary: unstable, grows at rate σ̃ = {}",
                    format!("{}i", num(root.omega.im)),
                    num(growth_rate)
                );
            }
            _ => {
                let _ = writeln!(text, "  ω̃_γ   = {:<16} marginal (static threshold)", 0);
            }
        }
        let _ = writeln!(text, "  ω̃_γ²  = {}", num(root.omega2));
        let _ = writeln!(
            text,
            "  α̃     = {:<16} inverse penetration depth √(q̃² − ω̃²)",
            num(root.alpha)
        );
        if let Tension::Active = params.tension {
            match band {
                Some((q1, q2)) => {
                    let _ = writeln!(
                        text,
                        "  unstable band at this κ̃_γ: {} < q̃_γ < {}",
                        num(q1),
                        num(q2)
                    );
                }
                None => {
                    let _ = writeln!(
                        text,
                        "  no unstable band at this κ̃_γ (κ̃_γ ≥ κ̃* = 1/27: every wavenumber is stable)"
                    );
                }
            }
        }
        let _ = writeln!(
            text,
            "units: q̃_γ = q l_γ, ω̃_γ = ω τ_γ, κ̃_γ = κμ²/|γ|³; l_γ = |γ|/μ, τ_γ = l_γ √(ρ/μ)"
        );

        let json = json!({
            "command": "planar omega",
            "tension": tension,
            "q": json_num(q),
            "kappa": json_num(kappa),
            "omega_re": json_num(root.omega.re),
            "omega_im": json_num(root.omega.im),
            "omega2": json_num(root.omega2),
            "stability": stability,
            "growth_rate": json_num(growth_rate),
            "alpha": json_num(root.alpha),
            "unstable_band": band.map(|(a, b)| [json_num(a), json_num(b)]),
            "units": {
                "q": "q̃_γ = q l_γ, l_γ = |γ|/μ",
                "kappa": "κ̃_γ = κμ²/|γ|³",
                "omega_re": "Re ω̃_γ, ω̃_γ = ω τ_γ, τ_γ = l_γ √(ρ/μ)",
                "omega_im": "Im ω̃_γ (σ̃ > 0 when unstable)",
                "omega2": "ω̃_γ² (negative when unstable)",
                "growth_rate": "σ̃ = Im ω̃_γ when unstable, else 0; units 1/τ_γ",
                "alpha": "α̃ = √(q̃_γ² − ω̃_γ²), inverse penetration depth in units 1/l_γ",
                "unstable_band": "[q̃₁, q̃₂] where ω̃_γ² < 0 (active only; null: none; q̃₂ null: no upper end at κ̃_γ = 0)",
            },
        });
        Ok(Output::new(text, json))
    }
}

//! `elastocap sphere`: linear instability of the spherical droplet (Methods, "Linear instability
//! and shape change in an active elastocapillary droplet"), through
//! [`elastocap_dispersion::sphere`].
//!
//! R units: $\tilde\gamma_R = \gamma/(\mu R)$ (negative: active), $\tilde\kappa_R =
//! \kappa/(\mu R^3)$. Mode $l$ is marginal when the effective tension
//! $\Gamma = \tilde\gamma_R + \tilde\kappa_R\,l(l+1)$ equals
//! $\Gamma_c(l) = -2(2l^2+4l+3)/(l(l+2)(2l+1))$ and grows for $\Gamma < \Gamma_c(l)$.

use std::fmt::Write as _;

use clap::{Args, Subcommand};
use elastocap_dispersion::sphere;
use serde_json::json;

use crate::Output;
use crate::command::{Global, Run};
use crate::error::{Flag, flags};
use crate::output::{json_num, num};

/// Units and notation of the JSON fields shared by the `sphere` subcommands.
fn units() -> serde_json::Value {
    json!({
        "l": "polar number of the spheroidal mode (s = 1 branch), dimensionless",
        "kappa_r": "κ̃_R = κ/(μR³)",
        "gamma_r_threshold": "γ̃_R = γ/(μR); mode l grows for γ̃_R below it",
        "critical_tension": "Γ_c(l), the effective tension Γ = γ̃_R + κ̃_R l(l+1) at which mode l is marginal (units of γ̃_R)",
    })
}

/// Arguments of `elastocap sphere`.
#[derive(Debug, Args)]
pub struct SphereArgs {
    /// The `sphere` subcommand.
    #[command(subcommand)]
    pub command: SphereCommand,
}

/// The `sphere` subcommands.
#[derive(Debug, Subcommand)]
pub enum SphereCommand {
    /// γ̃_R at which mode l goes unstable for bending modulus κ̃_R
    Threshold(ThresholdArgs),
    /// The first mode l to go unstable as activity grows at bending modulus κ̃_R, and its γ̃_R
    Mode(ModeArgs),
}

impl Run for SphereArgs {
    fn run(&self, global: &Global) -> anyhow::Result<Output> {
        match &self.command {
            SphereCommand::Threshold(a) => a.run(global),
            SphereCommand::Mode(a) => a.run(global),
        }
    }
}

/// Arguments of `elastocap sphere threshold`.
#[derive(Debug, Args)]
pub struct ThresholdArgs {
    /// Polar number l of the mode (2 ≤ l ≤ 10⁶)
    #[arg(long)]
    pub l: u32,
    /// Bending modulus κ̃_R = κ/(μR³) ≥ 0
    #[arg(long, allow_negative_numbers = true)]
    pub kappa_r: f64,
}

impl Run for ThresholdArgs {
    fn run(&self, _global: &Global) -> anyhow::Result<Output> {
        let (l, kappa_r) = (self.l, self.kappa_r);
        let table: [Flag; 2] = [("l", "--l", &l), ("kappa_r", "--kappa-r", &kappa_r)];
        let gamma_c = sphere::critical_tension(l).map_err(|e| flags(e, &table))?;
        let threshold = sphere::threshold_gamma(l, kappa_r).map_err(|e| flags(e, &table))?;
        // Which mode goes first at this κ̃_R (none at κ̃_R = 0: the thresholds approach 0).
        let first = if kappa_r >= sphere::MIN_KAPPA_R {
            Some(sphere::first_unstable_mode(kappa_r).map_err(|e| flags(e, &table))?)
        } else {
            None
        };

        let mut text = String::new();
        let _ = writeln!(text, "droplet, mode l = {l}, κ̃_R = {}", num(kappa_r));
        let _ = writeln!(
            text,
            "  Γ_c(l)  = {:<16} critical effective tension Γ = γ̃_R + κ̃_R l(l+1)",
            num(gamma_c)
        );
        let _ = writeln!(
            text,
            "  γ̃_R,c  = {:<16} threshold: mode l = {l} grows for γ̃_R < {}",
            num(threshold),
            num(threshold)
        );
        match first {
            Some((lf, _)) if lf == l => {
                let _ = writeln!(
                    text,
                    "  l = {l} is the first mode to go unstable at this κ̃_R"
                );
            }
            Some((lf, gf)) => {
                let _ = writeln!(
                    text,
                    "  the first mode to go unstable at this κ̃_R is l = {lf}, at γ̃_R = {}",
                    num(gf)
                );
            }
            None => {
                let _ = writeln!(
                    text,
                    "  no mode is first at κ̃_R = 0: the thresholds rise towards 0 as l → ∞"
                );
            }
        }
        let _ = writeln!(
            text,
            "units: γ̃_R = γ/(μR), κ̃_R = κ/(μR³), R the droplet radius"
        );

        let json = json!({
            "command": "sphere threshold",
            "l": l,
            "kappa_r": json_num(kappa_r),
            "critical_tension": json_num(gamma_c),
            "gamma_r_threshold": json_num(threshold),
            "first_unstable_l": first.map(|(l, _)| l),
            "first_unstable_gamma_r": first.map(|(_, g)| json_num(g)),
            "units": units(),
        });
        Ok(Output::new(text, json))
    }
}

/// Arguments of `elastocap sphere mode`.
#[derive(Debug, Args)]
pub struct ModeArgs {
    /// Bending modulus κ̃_R = κ/(μR³), at least 1e-18
    #[arg(long, allow_negative_numbers = true)]
    pub kappa_r: f64,
}

impl Run for ModeArgs {
    fn run(&self, _global: &Global) -> anyhow::Result<Output> {
        let kappa_r = self.kappa_r;
        let table: [Flag; 1] = [("kappa_r", "--kappa-r", &kappa_r)];
        let (l, threshold) = sphere::first_unstable_mode(kappa_r).map_err(|e| flags(e, &table))?;
        let gamma_c = sphere::critical_tension(l)?;
        // l is selected on b_l ≤ κ̃_R < b_{l−1} (l = 2 for κ̃_R ≥ b_2).
        let lo = sphere::mode_boundary(l)?;
        let hi = if l > 2 {
            sphere::mode_boundary(l - 1)?
        } else {
            f64::INFINITY
        };

        let mut text = String::new();
        let _ = writeln!(text, "droplet, κ̃_R = {}", num(kappa_r));
        let _ = writeln!(
            text,
            "  first unstable mode l = {l} (selected for {} ≤ κ̃_R < {})",
            num(lo),
            num(hi)
        );
        let _ = writeln!(
            text,
            "  γ̃_R,c  = {:<16} threshold: l = {l} grows first, for γ̃_R < {}",
            num(threshold),
            num(threshold)
        );
        let _ = writeln!(
            text,
            "  Γ_c(l)  = {:<16} critical effective tension Γ = γ̃_R + κ̃_R l(l+1)",
            num(gamma_c)
        );
        let _ = writeln!(
            text,
            "units: γ̃_R = γ/(μR), κ̃_R = κ/(μR³), R the droplet radius"
        );

        let mut units = units();
        if let Some(map) = units.as_object_mut() {
            map.insert(
                "kappa_r_range".into(),
                json!("[b_l, b_{l−1}) of κ̃_R where l goes first; null: no upper end (l = 2)"),
            );
        }
        let json = json!({
            "command": "sphere mode",
            "kappa_r": json_num(kappa_r),
            "l": l,
            "gamma_r_threshold": json_num(threshold),
            "critical_tension": json_num(gamma_c),
            "kappa_r_range": [json_num(lo), json_num(hi)],
            "units": units,
        });
        Ok(Output::new(text, json))
    }
}

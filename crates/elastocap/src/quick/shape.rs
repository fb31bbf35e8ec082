//! `elastocap shape`: nonlinear shapes of the active ellipsoid (Results, "Nonlinear Elasticity
//! and Universality"; Methods, "Nonlinear theory"), through [`elastocap_shape`].
//!
//! The Mooney–Rivlin body of Eq. NonlinearFreeEnergy, stretched uniaxially by $\lambda$, has
//! energy $\tilde F(\lambda) = F/(\mu R^3)$; its local minima on $[0.02, 50]$ are the stable
//! shapes, classified by the current stretch $\Lambda = \lambda_0\lambda$: worm (prolate,
//! $\Lambda > 1$), pancake (oblate, $\Lambda < 1$) or sphere.

use std::fmt::Write as _;

use clap::{Args, Subcommand};
use elastocap_shape::{MinimaOptions, MooneyRivlinEllipsoid, Shape};
use serde_json::json;

use crate::Output;
use crate::command::{Global, Run};
use crate::error::{Flag, flags};
use crate::output::{json_num, num, pad};

/// Arguments of `elastocap shape`.
#[derive(Debug, Args)]
pub struct ShapeArgs {
    /// The `shape` subcommand.
    #[command(subcommand)]
    pub command: ShapeCommand,
}

/// The `shape` subcommands.
#[derive(Debug, Subcommand)]
pub enum ShapeCommand {
    /// Every local minimum λ of the Mooney–Rivlin ellipsoid's energy F̃(λ), its shape, and the global one
    Minima(MinimaArgs),
}

impl Run for ShapeArgs {
    fn run(&self, global: &Global) -> anyhow::Result<Output> {
        match &self.command {
            ShapeCommand::Minima(a) => a.run(global),
        }
    }
}

/// Arguments of `elastocap shape minima`.
#[derive(Debug, Args)]
pub struct MinimaArgs {
    /// Material nonlinearity α̃ = α/μ of the Mooney–Rivlin solid, 0 ≤ α̃ ≤ 1
    #[arg(long, allow_negative_numbers = true)]
    pub alpha: f64,
    /// Bending modulus κ̃_R = κ/(μR³) ≥ 0
    #[arg(long, allow_negative_numbers = true)]
    pub kappa_r: f64,
    /// Surface tension γ̃_R = γ/(μR) (negative: active)
    #[arg(long, allow_negative_numbers = true)]
    pub gamma_r: f64,
    /// Stretch λ₀ > 0 of the stress-free body (1: a stress-free sphere)
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub lambda0: f64,
}

/// The name of a shape class.
pub fn shape_name(shape: Shape) -> &'static str {
    match shape {
        Shape::Pancake => "pancake",
        Shape::Sphere => "sphere",
        Shape::Worm => "worm",
    }
}

impl Run for MinimaArgs {
    fn run(&self, _global: &Global) -> anyhow::Result<Output> {
        let body = MooneyRivlinEllipsoid {
            alpha: self.alpha,
            kappa_r: self.kappa_r,
            gamma_r: self.gamma_r,
            lambda0: self.lambda0,
        };
        let table: [Flag; 4] = [
            ("alpha", "--alpha", &self.alpha),
            ("kappa_r", "--kappa-r", &self.kappa_r),
            ("gamma_r", "--gamma-r", &self.gamma_r),
            ("lambda0", "--lambda0", &self.lambda0),
        ];
        let opts = MinimaOptions::default();
        let report = body.minima(&opts).map_err(|e| flags(e, &table))?;

        let mut text = String::new();
        let _ = writeln!(
            text,
            "Mooney–Rivlin ellipsoid, α̃ = {}, κ̃_R = {}, γ̃_R = {}, λ₀ = {}",
            num(body.alpha),
            num(body.kappa_r),
            num(body.gamma_r),
            num(body.lambda0)
        );
        if report.minima.is_empty() {
            let _ = writeln!(
                text,
                "  no local minimum of F̃(λ) on {} ≤ λ ≤ {}",
                num(opts.lambda_lo),
                num(opts.lambda_hi)
            );
        } else {
            let _ = writeln!(
                text,
                "  local minima of F̃(λ) on {} ≤ λ ≤ {}:",
                num(opts.lambda_lo),
                num(opts.lambda_hi)
            );
            let _ = writeln!(
                text,
                "  {} {} {} {} shape",
                pad("λ", 16),
                pad("Λ = λ₀λ", 16),
                pad("F̃(λ)", 16),
                pad("F̃''(λ)", 16)
            );
            for (i, m) in report.minima.iter().enumerate() {
                let global = if report.global == Some(i) {
                    "  (global)"
                } else {
                    ""
                };
                let _ = writeln!(
                    text,
                    "  {:<16} {:<16} {:<16} {:<16} {}{global}",
                    num(m.lambda),
                    num(body.lambda0 * m.lambda),
                    num(m.energy),
                    num(m.curvature),
                    shape_name(m.shape)
                );
            }
        }
        if report.runaway_low {
            let _ = writeln!(
                text,
                "  F̃ still decreases at λ = {}: the body flattens without bound (pancake runaway)",
                num(opts.lambda_lo)
            );
        }
        if report.runaway_high {
            let _ = writeln!(
                text,
                "  F̃ still decreases at λ = {}: the body elongates without bound (worm runaway)",
                num(opts.lambda_hi)
            );
        }
        let _ = writeln!(
            text,
            "units: F̃ = F/(μR³), γ̃_R = γ/(μR), κ̃_R = κ/(μR³), α̃ = α/μ; λ stretch along the axis"
        );

        let minima: Vec<_> = report
            .minima
            .iter()
            .enumerate()
            .map(|(i, m)| {
                json!({
                    "lambda": json_num(m.lambda),
                    "stretch": json_num(body.lambda0 * m.lambda),
                    "energy": json_num(m.energy),
                    "curvature": json_num(m.curvature),
                    "shape": shape_name(m.shape),
                    "global": report.global == Some(i),
                })
            })
            .collect();
        let json = json!({
            "command": "shape minima",
            "model": "mooney-rivlin",
            "alpha": json_num(body.alpha),
            "kappa_r": json_num(body.kappa_r),
            "gamma_r": json_num(body.gamma_r),
            "lambda0": json_num(body.lambda0),
            "lambda_range": [json_num(opts.lambda_lo), json_num(opts.lambda_hi)],
            "minima": minima,
            "global": report.global,
            "runaway_low": report.runaway_low,
            "runaway_high": report.runaway_high,
            "units": {
                "alpha": "α̃ = α/μ, Mooney–Rivlin nonlinearity",
                "kappa_r": "κ̃_R = κ/(μR³)",
                "gamma_r": "γ̃_R = γ/(μR)",
                "lambda0": "stress-free stretch λ₀, dimensionless",
                "lambda": "stretch λ along the axis relative to the stress-free body, dimensionless",
                "stretch": "current stretch Λ = λ₀λ (worm > 1, pancake < 1)",
                "energy": "F̃ = F/(μR³)",
                "curvature": "F̃''(λ) > 0, units of μR³",
                "global": "index in minima of the lowest one (null: none)",
                "runaway_low": "F̃ still decreasing at the lower end of lambda_range",
                "runaway_high": "F̃ still decreasing at the upper end of lambda_range",
            },
        });
        Ok(Output::new(text, json))
    }
}

//! What every subcommand shares: the global options ([`Global`]) and the [`Run`] trait it
//! implements. A leaf module: the subcommands and the dispatcher in [`crate::cli`] both use it,
//! and it uses neither (`cli` re-exports both names, so `cli::Global` and `cli::Run` stay).

use crate::Output;

/// Options of every subcommand (accepted before or after it).
#[derive(Debug, Clone, Default, clap::Args)]
pub struct Global {
    /// Print one JSON object (named fields, units) instead of text
    #[arg(long, global = true)]
    pub json: bool,
}

/// A runnable subcommand: computes its result and returns it as text and JSON.
pub trait Run {
    /// Runs the subcommand. Reject bad argument values with an [`ArgError`](crate::error::ArgError) (exit status 2);
    /// anything else that fails is a runtime error (exit status 1).
    fn run(&self, global: &Global) -> anyhow::Result<Output>;
}

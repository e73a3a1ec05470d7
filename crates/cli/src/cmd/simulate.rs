//! `smact simulate` (being built).

/// Arguments of `smact simulate`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `smact simulate`.
pub fn run(_args: &Args) -> anyhow::Result<()> {
    anyhow::bail!("`smact simulate` is not available yet")
}

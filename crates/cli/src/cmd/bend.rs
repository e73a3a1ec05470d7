//! `smact bend` (being built).

/// Arguments of `smact bend`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `smact bend`.
pub fn run(_args: &Args) -> anyhow::Result<()> {
    anyhow::bail!("`smact bend` is not available yet")
}

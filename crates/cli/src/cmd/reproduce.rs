//! `smact reproduce` (being built).

/// Arguments of `smact reproduce`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `smact reproduce`.
pub fn run(_args: &Args) -> anyhow::Result<()> {
    anyhow::bail!("`smact reproduce` is not available yet")
}

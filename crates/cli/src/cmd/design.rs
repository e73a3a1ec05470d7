//! `smact design` (being built).

/// Arguments of `smact design`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `smact design`.
pub fn run(_args: &Args) -> anyhow::Result<()> {
    anyhow::bail!("`smact design` is not available yet")
}

//! `smact compare` (being built).

/// Arguments of `smact compare`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `smact compare`.
pub fn run(_args: &Args) -> anyhow::Result<()> {
    anyhow::bail!("`smact compare` is not available yet")
}

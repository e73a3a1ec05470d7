//! `smact fiber`: one fiber (being built).

/// Subcommands of `smact fiber`.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Temperature versus time for current pulses.
    Heat,
}

/// Runs `smact fiber`.
pub fn run(_cmd: &Command) -> anyhow::Result<()> {
    anyhow::bail!("`smact fiber` is not available yet")
}

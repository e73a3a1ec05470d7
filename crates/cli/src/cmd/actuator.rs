//! `smact actuator` (being built).

/// Subcommands of `smact actuator`.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Geometry and derived figures of an actuator.
    Info,
}

/// Runs `smact actuator`.
pub fn run(_cmd: &Command) -> anyhow::Result<()> {
    anyhow::bail!("`smact actuator` is not available yet")
}

//! The main job (`smact` with no arguments): a summary of the built-in
//! thesis fiber and its figures.

use anyhow::Result;

use crate::output::Format;

/// Arguments of the main job.
#[derive(Debug, Default, clap::Args)]
pub struct Args {
    /// Directory to write the figures to (created if missing); none to skip figures.
    #[arg(long, value_name = "DIR")]
    pub figures: Option<std::path::PathBuf>,
}

/// Runs the main job.
pub fn run(_args: &Args) -> Result<()> {
    let m = smact::fiber::Material::thesis_niti();
    print!("{}", super::material::describe(&m)?.render(Format::Table)?);
    Ok(())
}

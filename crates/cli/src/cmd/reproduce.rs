//! `smact reproduce`: every figure of the thesis that shows a computed result
//! (data as CSV, plots as SVG and PNG) and a report setting each numeric
//! claim beside the model's value (Markdown and HTML).

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use rayon::prelude::*;
use smact_plot::ImageFormat;

use crate::output::{check_output_path, write_atomic};

/// Arguments of `smact reproduce`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Directory for the figures, data and reports (created if missing).
    #[arg(long, value_name = "DIR", default_value = "reproduce-out")]
    pub out: PathBuf,
    /// Also write the Markdown report here, with figure links relative to it
    /// (the project keeps it as docs/VALIDATION.md).
    #[arg(long, value_name = "FILE.md")]
    pub validation: Option<PathBuf>,
}

/// Runs `smact reproduce`.
pub fn run(args: &Args) -> Result<()> {
    // Check the destinations before the work, so that a bad path fails at
    // once and never after the figures were written.
    if args.out.exists() && !args.out.is_dir() {
        bail!("--out {}: exists and is not a folder", args.out.display());
    }
    if let Some(v) = &args.validation {
        check_output_path("--validation", v)?;
    }
    let r = smact_reproduce::reproduce()?;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let svgs: Vec<(String, String)> = r
        .figures
        .par_iter()
        .map(|f| -> Result<(String, String)> {
            let svg = f
                .figure
                .render(ImageFormat::Svg)
                .with_context(|| format!("rendering {}", f.id))?;
            let png = f
                .figure
                .render(ImageFormat::Png)
                .with_context(|| format!("rendering {}", f.id))?;
            write_atomic(&args.out.join(format!("{}.svg", f.id)), &svg)?;
            write_atomic(&args.out.join(format!("{}.png", f.id)), &png)?;
            write_atomic(
                &args.out.join(format!("{}.csv", f.id)),
                f.data.to_csv().as_bytes(),
            )?;
            Ok((f.id.clone(), String::from_utf8(svg)?))
        })
        .collect::<Result<_>>()?;
    write_atomic(
        &args.out.join("report.md"),
        smact_reproduce::markdown(&r, ".").as_bytes(),
    )?;
    write_atomic(
        &args.out.join("report.html"),
        smact_reproduce::html(&r, &svgs).as_bytes(),
    )?;
    if let Some(v) = &args.validation {
        let rel = relative_dir(v, &args.out);
        write_atomic(v, smact_reproduce::markdown(&r, &rel).as_bytes())?;
    }
    let agree = r.claims.iter().filter(|c| c.agrees()).count();
    let checks: usize = r.figures.iter().map(|f| f.checks.len()).sum();
    let ok: usize = r
        .figures
        .iter()
        .map(|f| f.checks.iter().filter(|c| c.1).count())
        .sum();
    println!(
        "reproduced {} figures and {} claims into {}: {agree} claims agree with the thesis, {} differ (see report.md); {ok}/{checks} figure checks hold",
        r.figures.len(),
        r.claims.len(),
        args.out.display(),
        r.claims.len() - agree
    );
    Ok(())
}

/// The figure directory as seen from the report file's directory.
fn relative_dir(report: &std::path::Path, figures: &std::path::Path) -> String {
    let base = report.parent().unwrap_or(std::path::Path::new(""));
    match figures.strip_prefix(base) {
        Ok(rel) if !rel.as_os_str().is_empty() => rel.to_string_lossy().into_owned(),
        Ok(_) => ".".into(),
        Err(_) => figures.to_string_lossy().into_owned(),
    }
}

//! The front end's side of a study: check the output paths before any work,
//! render the study in the requested format, write the report, the figure
//! and the artifacts atomically (a temporary file, then a rename, so a
//! failure never leaves a half-written file), print warnings to standard
//! error. The only module of smact that writes files. A report with a
//! streamed table (a long run's time series as CSV) is rendered straight
//! into the temporary file, row by row, so its memory does not grow with
//! its length.

use std::io::Write;
use std::path::{Path, PathBuf};

use smact_app::render::{Format, render_to};
use smact_app::study::SourceFailure;
use smact_app::{AppError, Command, OutputArgs, Result, usage};
use smact_plot::{Figure, ImageFormat};

/// Options of every command, given before or after it.
#[derive(Debug, Clone, clap::Args)]
pub struct GlobalArgs {
    /// Turn every warning into a failure (exit 1 after the output is written),
    /// for scripts that must not accept a result the model warns about.
    #[arg(long, global = true)]
    pub deny_warnings: bool,
    /// Figure size in pixels, WIDTHxHEIGHT (e.g. 1200x800); default: the
    /// figure's own.
    #[arg(long, global = true, value_name = "WxH", value_parser = parse_size)]
    pub size: Option<(u32, u32)>,
    /// Scale of PNG figures: 2 gives twice the pixels, recorded as 192 dpi (the
    /// DPI is 96 times the scale); 0.25 to 8. SVG is resolution-free.
    #[arg(long, global = true, value_name = "FACTOR", default_value_t = 1.0)]
    pub scale: f64,
}

fn parse_size(s: &str) -> std::result::Result<(u32, u32), String> {
    let bad = || format!("{s}: give WIDTHxHEIGHT in pixels, each 100 to 10000 (e.g. 1200x800)");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if !(100..=10_000).contains(&w) || !(100..=10_000).contains(&h) {
        return Err(bad());
    }
    Ok((w, h))
}

/// Runs a command end to end; the exit status on success (0, or 1 when
/// `--deny-warnings` meets a warning).
pub fn run(command: &Command, global: &GlobalArgs) -> Result<u8> {
    smact_app::cmd::common::within("--scale", global.scale, 0.25, 8.0)?;
    let out = command.output();
    // A PNG too large to draw is refused before any work.
    if let (Some((w, h)), Some(p)) = (global.size, out.as_ref().and_then(|o| o.plot.as_ref()))
        && figure_format(p)? == ImageFormat::Png
    {
        smact_plot::check_png_size(w, h, global.scale)
            .map_err(|e| usage!("--size {w}x{h}: {e}"))?;
    }
    if let Some(o) = &out {
        check_outputs(o)?;
    }
    check_request_paths(command)?;
    let study = smact_app::study(command)?;
    let format = match (&out, command) {
        (Some(o), _) => o.format,
        (None, Command::Run(a)) => a.format,
        (None, _) => Format::Table,
    };
    // Figures and artifacts first, the report last: a report that says
    // "written" is never printed for a file that failed.
    if let Some(path) = out.as_ref().and_then(|o| o.plot.as_ref()) {
        if let Some(chart) = study.charts.first() {
            save_figure(&sized(&chart.figure, global), path)?;
        } else if !study.artifacts.iter().any(|a| &a.path == path) {
            return Err(usage!("--plot: this command has no figure to draw"));
        }
    }
    for a in study.all_artifacts() {
        if let Some(dir) = a.path.parent()
            && !dir.as_os_str().is_empty()
            && !dir.exists()
            && matches!(command, Command::Run(_) | Command::Reproduce(_))
        {
            std::fs::create_dir_all(dir).map_err(|e| io_error(dir, e))?;
        }
        write_atomic(&a.path, &a.bytes)?;
    }
    let mut tail = String::new();
    if matches!(command, Command::Run(_)) && format == Format::Table {
        for a in study.all_artifacts() {
            tail += &format!("figure: {}\n", a.path.display());
        }
    }
    let report = |w: &mut dyn Write| -> std::io::Result<()> {
        render_to(&study, format, w)?;
        w.write_all(tail.as_bytes())
    };
    match out.as_ref().and_then(|o| o.out.as_ref()) {
        Some(path) => write_atomic_with(path, report)?,
        None => print_stdout(report)?,
    }
    let warnings = study.all_warnings();
    for w in &warnings {
        eprintln!("warning: {}", w.message);
    }
    if global.deny_warnings && !warnings.is_empty() {
        eprintln!("error: {} warning(s) and --deny-warnings", warnings.len());
        return Ok(1);
    }
    Ok(0)
}

fn sized(fig: &Figure, global: &GlobalArgs) -> Figure {
    let mut f = fig.clone().scale(global.scale);
    if let Some((w, h)) = global.size {
        f = f.size(w, h);
    }
    f
}

/// Output paths of the request: folders exist, `--out`'s extension agrees
/// with `--format`, `--plot` ends in .svg or .png.
fn check_outputs(o: &OutputArgs) -> Result<()> {
    if let Some(p) = &o.plot {
        figure_format(p)?;
        check_output_path("--plot", p)?;
    }
    if let Some(p) = &o.out {
        check_output_path("--out", p)?;
        if let Some(ext) = p
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
        {
            let known = ["txt", "text", "log", "md", "csv", "tsv", "json"];
            if known.contains(&ext.as_str()) && !o.format.extensions().contains(&ext.as_str()) {
                return Err(usage!(
                    "--out {}: a .{ext} file, but --format is {}; give --format {} or a .{} file",
                    p.display(),
                    o.format.name(),
                    match ext.as_str() {
                        "json" => "json",
                        "csv" | "tsv" => "csv",
                        _ => "table",
                    },
                    o.format.extensions()[0]
                ));
            }
        }
    }
    Ok(())
}

/// The command's own output paths (3D views, fitted materials, the
/// reproduction's folder), checked before any work.
fn check_request_paths(command: &Command) -> Result<()> {
    use smact_app::cmd::fiber::Command as Fiber;
    match command {
        Command::Bend(a) => {
            for (flag, p) in [("--view", &a.view), ("--gltf", &a.gltf)] {
                if let Some(p) = p {
                    check_output_path(flag, p)?;
                }
            }
        }
        Command::Fiber(Fiber::Fit(a)) => check_output_path("--out", &a.out)?,
        Command::Fmu(a) => check_output_path("--out", &a.out)?,
        Command::Fiber(Fiber::Calibrate(a)) => {
            if let Some(p) = &a.write_material {
                check_output_path("--write-material", p)?;
            }
        }
        Command::Reproduce(a) => {
            if a.out.exists() && !a.out.is_dir() {
                return Err(usage!(
                    "--out {}: exists and is not a folder",
                    a.out.display()
                ));
            }
            if let Some(v) = &a.validation {
                check_output_path("--validation", v)?;
            }
        }
        _ => {}
    }
    Ok(())
}

/// Checks, before any work, that `path`'s folder exists, so that a bad path
/// fails at once and never after other outputs were written.
pub fn check_output_path(flag: &str, path: &Path) -> Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    if !dir.is_dir() {
        return Err(usage!(
            "{flag} {}: folder {} does not exist",
            path.display(),
            dir.display()
        ));
    }
    if path.is_dir() {
        return Err(usage!(
            "{flag} {}: is a folder, give a file name",
            path.display()
        ));
    }
    Ok(())
}

/// Writes the report to standard output (buffered; a reader that closed
/// the pipe, `smact ... | head`, ends the output without an error).
fn print_stdout(report: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> Result<()> {
    let stdout = std::io::stdout();
    let mut w = std::io::BufWriter::with_capacity(1 << 16, stdout.lock());
    match report(&mut w).and_then(|()| w.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(io_error(Path::new("-"), e)),
        _ => Ok(()),
    }
}

fn io_error(path: &Path, e: std::io::Error) -> AppError {
    AppError::Failure(format!("cannot write {}: {e}", path.display()))
}

/// The image format of a figure path, or an error naming the path.
pub fn figure_format(path: &Path) -> Result<ImageFormat> {
    ImageFormat::from_path(&path.to_string_lossy()).ok_or_else(|| {
        usage!(
            "--plot {}: the file name must end in .svg or .png",
            path.display()
        )
    })
}

/// Renders a figure to a file whose extension says the format.
pub fn save_figure(fig: &Figure, path: &Path) -> Result<()> {
    let format = figure_format(path)?;
    let bytes = fig.render(format)?;
    write_atomic(path, &bytes)
}

/// Writes a file atomically: a temporary file beside it, then a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    write_atomic_with(path, |w| w.write_all(bytes))
}

/// Writes a file atomically from `content`, which writes into the
/// temporary file beside it (buffered); the rename follows only when
/// `content` and the flush succeed. On any error the temporary file is
/// removed, so the path keeps what it held before (or stays absent).
pub fn write_atomic_with(
    path: &Path,
    content: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if !dir.is_dir() {
        return Err(AppError::Failure(format!(
            "cannot write {}: directory {} does not exist",
            path.display(),
            dir.display()
        )));
    }
    let name = path
        .file_name()
        .ok_or_else(|| AppError::Failure(format!("{} is not a file path", path.display())))?;
    let tmp = dir.join(format!(
        ".{}.tmp{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let written = std::fs::File::create(&tmp).and_then(|f| {
        let mut w = std::io::BufWriter::with_capacity(1 << 16, f);
        content(&mut w)?;
        w.into_inner().map(drop).map_err(|e| e.into_error())
    });
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(match SourceFailure::of(&e) {
            // A failure of a streamed table's source, not of the file.
            Some(f) => AppError::Failure(format!("{} not written: {f}", path.display())),
            None => io_error(path, e),
        });
    }
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io_error(path, e)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_report_that_fails_midway_leaves_no_file_and_keeps_the_old_one() {
        let dir = std::env::temp_dir().join(format!("smact-write-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("run.csv");
        let fail = |w: &mut dyn Write| -> std::io::Result<()> {
            w.write_all(&[b'x'; 200_000])?;
            Err(SourceFailure::error("the source stopped"))
        };
        let e = write_atomic_with(&path, fail).unwrap_err();
        assert_eq!(e.exit_code(), 1);
        assert!(
            e.message().contains("the source stopped"),
            "{}",
            e.message()
        );
        assert!(
            e.message()
                .contains("run.csv not written: the source stopped"),
            "a source's failure is said as such: {}",
            e.message()
        );
        assert!(!path.exists(), "a half-written file was left");
        // An existing file is kept as it was.
        write_atomic(&path, b"old").unwrap();
        assert!(write_atomic_with(&path, fail).is_err());
        assert_eq!(std::fs::read(&path).unwrap(), b"old");
        let left: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
        assert_eq!(left.len(), 1, "stray temporary files: {left:?}");
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn a_write_failure_of_kind_other_is_not_taken_for_the_sources() {
        // An I/O error of kind `Other` (what a filesystem or a writer may
        // give, e.g. a quota) is a failure to write the file, not a failure
        // of a streamed table's source, which only `SourceFailure` marks.
        let dir = std::env::temp_dir().join(format!("smact-write-other-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("run.csv");
        let e = write_atomic_with(&path, |w| {
            w.write_all(b"x")?;
            Err(std::io::Error::other("quota exceeded"))
        })
        .unwrap_err();
        assert!(
            e.message()
                .starts_with(&format!("cannot write {}: quota exceeded", path.display())),
            "{}",
            e.message()
        );
        assert!(!e.message().contains("not written"), "{}", e.message());
        assert!(!path.exists());
        // The marker is found through the io::Error, and only there.
        assert!(SourceFailure::of(&SourceFailure::error("stopped")).is_some());
        assert!(SourceFailure::of(&std::io::Error::other("stopped")).is_none());
        assert!(SourceFailure::of(&std::io::ErrorKind::Other.into()).is_none());
        std::fs::remove_dir_all(&dir).ok();
    }
}

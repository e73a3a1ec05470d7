//! `smact fmu SCENARIO.toml --out actuator.fmu [--fmi 3|2]`: a co-simulation
//! FMU of the scenario's actuator and load (or antagonistic pair). The FMU
//! is a zip of `modelDescription.xml` (generated from the scenario by
//! `smact_fmu`: which variables exist depends on single vs pair),
//! `binaries/<platform>/smact_fmu.<so|dylib|dll>` (the `smact-fmu` shared
//! library, built beforehand with `cargo build --release -p smact-fmu-ffi`) and
//! `resources/scenario.toml` (the scenario, `[input]` off: the importer gives
//! the currents), so it is self-contained.
//!
//! The shared library is an input file of the request: `--lib FILE`, else
//! the environment variable `SMACT_FMU_LIB`, else the file beside the
//! running `smact` executable (where cargo puts both). The FMU is returned
//! as an artifact; the front end writes it.

use std::io::Write;
use std::path::{Path, PathBuf};

#[allow(unused_imports)]
use crate::prelude::*;
use smact_fmu::model::{Causality, fmu_model};
use smact_fmu::{FmiVersion, MODEL_IDENTIFIER, model_description};

use crate::study::{Study, Table, Value};

/// Environment variable naming the FMU's shared library.
pub const LIB_ENV: &str = "SMACT_FMU_LIB";

/// Arguments of `smact fmu`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scenario file (TOML): one actuator against its load, or an antagonistic
    /// pair (see examples/*.toml). Its [input] is replaced by the FMU's inputs.
    pub scenario: PathBuf,
    /// The FMU file to write (.fmu).
    #[arg(long, value_name = "FILE.fmu")]
    pub out: PathBuf,
    /// FMI version of the FMU: 3 (FMI 3.0) or 2 (FMI 2.0, which most Simulink
    /// and Modelica tools import).
    #[arg(long, value_name = "2|3", default_value_t = 3)]
    pub fmi: u32,
    /// Override a scenario field before packaging, e.g. `--set load.force_n=2.0` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// The FMU's shared library (libsmact_fmu_ffi.so), built by `cargo build
    /// --release -p smact-fmu-ffi`. Default: $SMACT_FMU_LIB, else the file beside
    /// the smact executable.
    #[arg(long, value_name = "FILE")]
    pub lib: Option<PathBuf>,
}

/// The shared library's file name on this platform (as cargo writes it)
/// and its name inside the FMU (`<modelIdentifier>.<ext>`).
fn library_names() -> (String, String) {
    let (prefix, ext) = (
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_EXTENSION,
    );
    (
        format!("{prefix}smact_fmu_ffi.{ext}"),
        format!("{MODEL_IDENTIFIER}.{ext}"),
    )
}

/// Where the shared library is: `--lib`, `$SMACT_FMU_LIB`, beside the
/// executable. The error says how to build it.
fn find_library(args: &Args) -> Result<PathBuf> {
    if let Some(p) = &args.lib {
        if let Some(why) = not_a_file(p) {
            bail!(
                "--lib {}: {why} (give the smact-fmu shared library, built by `cargo build \
                 --release -p smact-fmu-ffi`)",
                p.display()
            );
        }
        return Ok(p.clone());
    }
    if let Some(p) = std::env::var_os(LIB_ENV).filter(|p| !p.is_empty()) {
        let p = PathBuf::from(p);
        if let Some(why) = not_a_file(&p) {
            bail!(
                "{LIB_ENV}={}: {why} (it must name the smact-fmu shared library)",
                p.display()
            );
        }
        return Ok(p);
    }
    let (file, _) = library_names();
    let mut looked = Vec::new();
    // Beside the executable (`cargo build -p smact-fmu-ffi` writes it there),
    // or in its deps/ folder: the newer of the two, so a stale one is not
    // packaged.
    let mut found: Option<(std::time::SystemTime, PathBuf)> = None;
    if let Some(dir) = std::env::current_exe()
        .ok()
        .and_then(|e| e.parent().map(Path::to_path_buf))
    {
        for d in [dir.clone(), dir.join("deps")] {
            let p = d.join(&file);
            if let Ok(modified) = std::fs::metadata(&p).and_then(|m| m.modified()) {
                if found.as_ref().is_none_or(|(t, _)| modified > *t) {
                    found = Some((modified, p.clone()));
                }
            }
            looked.push(p.display().to_string());
        }
    }
    if let Some((_, p)) = found {
        return Ok(p);
    }
    Err(AppError::Failure(format!(
        "the FMU's shared library {file} was not found (looked at {}); build it first with \
         `cargo build --release -p smact-fmu-ffi` (cargo writes it beside target/release/smact), or \
         name it with --lib FILE or {LIB_ENV}=FILE",
        if looked.is_empty() {
            "nothing: the executable's folder is unknown".to_string()
        } else {
            looked.join(", ")
        }
    )))
}

/// Why `p` cannot be the library file, if it cannot: missing, or not a
/// regular file (`--lib /dev/null` said "no such file").
fn not_a_file(p: &Path) -> Option<&'static str> {
    match std::fs::metadata(p) {
        Err(_) => Some("no such file"),
        Ok(m) if m.is_dir() => Some("a folder, not a file"),
        Ok(m) if !m.is_file() => Some("not a regular file (a device, a pipe or a socket)"),
        Ok(_) => None,
    }
}

/// The FMU's bytes: a zip of the model description, the library and the scenario.
fn zip_fmu(
    description: &str,
    platform: &str,
    library_name: &str,
    library: &[u8],
    scenario: &str,
) -> Result<Vec<u8>> {
    use zip::write::SimpleFileOptions;
    let fail =
        |e: zip::result::ZipError| AppError::Failure(format!("cannot build the FMU zip: {e}"));
    let io = |e: std::io::Error| AppError::Failure(format!("cannot build the FMU zip: {e}"));
    // Level 1: a debug build of the library is tens of MB, and level 6 costs
    // seconds for a few per cent of size.
    let opts = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .compression_level(Some(1));
    let mut z = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    for (name, bytes) in [
        ("modelDescription.xml".to_string(), description.as_bytes()),
        (format!("binaries/{platform}/{library_name}"), library),
        ("resources/scenario.toml".to_string(), scenario.as_bytes()),
    ] {
        z.start_file(name, opts).map_err(fail)?;
        z.write_all(bytes).map_err(io)?;
    }
    Ok(z.finish().map_err(fail)?.into_inner())
}

/// Runs `smact fmu`.
pub fn study(args: &Args) -> Result<Study> {
    let Some(version) = FmiVersion::from_number(args.fmi) else {
        bail!("--fmi {}: must be 2 (FMI 2.0) or 3 (FMI 3.0)", args.fmi);
    };
    if args.out.extension().and_then(|e| e.to_str()) != Some("fmu") {
        bail!(
            "--out {}: an FMU's file name must end in .fmu",
            args.out.display()
        );
    }
    let Some(platform) = version.platform() else {
        return Err(AppError::Failure(format!(
            "FMI {} names no binaries folder for this platform ({} {})",
            args.fmi,
            std::env::consts::ARCH,
            std::env::consts::OS
        )));
    };
    let text = crate::error::read_text(&args.scenario)?;
    let model = fmu_model(&text, &args.set)
        .map_err(|e| AppError::Usage(format!("scenario {}: {e}", args.scenario.display())))?;
    let lib_path = find_library(args)?;
    let library = std::fs::read(&lib_path).map_err(|source| AppError::Read {
        path: lib_path.display().to_string(),
        source,
    })?;
    let symbol: &[u8] = match version {
        FmiVersion::Fmi3 => b"fmi3InstantiateCoSimulation",
        FmiVersion::Fmi2 => b"fmi2Instantiate",
    };
    if !library.windows(symbol.len()).any(|w| w == symbol) {
        return Err(AppError::Failure(format!(
            "{}: not the smact-fmu shared library (it has no {}); build it with `cargo build \
             --release -p smact-fmu-ffi`",
            lib_path.display(),
            String::from_utf8_lossy(symbol)
        )));
    }
    let description = model_description(&model, version);
    let (_, inner_name) = library_names();
    let bytes = zip_fmu(
        &description,
        platform,
        &inner_name,
        &library,
        &model.scenario_text,
    )?;

    let mut r = Study::new(format!("FMU: {}", model.name));
    r.kv(
        "fmi_version",
        match version {
            FmiVersion::Fmi2 => "2.0",
            FmiVersion::Fmi3 => "3.0",
        },
    )
    .kv("kind", "co-simulation")
    .kv(
        "actuators",
        if model.pair {
            "antagonistic pair (driven + bias)"
        } else {
            "one actuator against its load"
        },
    )
    .kv("model_identifier", MODEL_IDENTIFIER)
    .kv("platform", platform)
    .kv("library", lib_path.display().to_string())
    .kv("internal_step_s", model.step_s)
    .kv("default_stop_time_s", model.duration_s)
    .kv("fmu_bytes", bytes.len() as i64);
    let mut t = Table::new(
        "variables",
        &[
            "name",
            "value_reference",
            "causality",
            "unit",
            "start",
            "description",
        ],
    );
    for (vr, v) in model.variables.iter().enumerate() {
        if version == FmiVersion::Fmi2 && v.causality() == Causality::Independent {
            continue;
        }
        t.push(vec![
            Value::Text(v.name.clone()),
            Value::Int(vr as i64),
            Value::Text(v.causality().name().into()),
            Value::Text(v.unit.unwrap_or("1").into()),
            v.start
                .map(Value::Num)
                .unwrap_or(Value::Text(String::new())),
            Value::Text(v.description.clone()),
        ]);
    }
    r.tables.push(t);
    r.note(format!(
        "the FMU holds each input over a communication step and takes internal steps of {} s, \
         the last one shortened: any communication step size works",
        crate::format::number(model.step_s)
    ));
    r.note(format!(
        "written: {} (the front end writes it); next: python3 -c \"import fmpy; \
         fmpy.dump('{}')\" (docs/FMU.md: FMPy, OpenModelica, Simulink)",
        args.out.display(),
        args.out.display()
    ));
    r.artifact(&args.out, bytes, "FMU");
    Ok(r)
}

//! Output of every command: a [`Report`] (a summary of named values plus
//! tables whose column names carry their units) rendered as an aligned text
//! table, CSV or JSON; figures saved through smact-plot. Files are written
//! atomically (temporary file, then rename), so a failure never leaves a
//! half-written output.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use serde_json::{Map, Value as Json};
use smact_plot::{Figure, ImageFormat};

/// Output format of a report.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Aligned, human-readable text.
    Table,
    /// Comma-separated values; the summary and table names as `#` comment lines.
    Csv,
    /// One JSON object: `{title, summary, tables: {name: [row objects]}, notes}`.
    Json,
}

/// The output options shared by every command.
#[derive(Clone, Debug, clap::Args)]
pub struct OutputArgs {
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Write the report to this file instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Render the command's figure to this file (.svg or .png).
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    pub plot: Option<PathBuf>,
}

impl OutputArgs {
    /// Checks the options before any work is done (a bad plot extension
    /// should fail at once, not after a long simulation).
    /// Also checks that the folders of `--out` and `--plot` exist, so that
    /// one bad path never leaves the other output written.
    pub fn validate(&self) -> Result<()> {
        if let Some(p) = &self.plot {
            figure_format(p)?;
            check_output_path("--plot", p)?;
        }
        if let Some(p) = &self.out {
            check_output_path("--out", p)?;
        }
        Ok(())
    }
}

/// Checks, before any work, that `path`'s folder exists, so that a bad path
/// fails at once and never after other outputs were written.
pub fn check_output_path(flag: &str, path: &Path) -> Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    if !dir.is_dir() {
        bail!(
            "{flag} {}: folder {} does not exist",
            path.display(),
            dir.display()
        );
    }
    if path.is_dir() {
        bail!("{flag} {}: is a folder, give a file name", path.display());
    }
    Ok(())
}

/// One cell of a table.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A number.
    Num(f64),
    /// An integer count.
    Int(i64),
    /// Text.
    Text(String),
    /// A flag.
    Bool(bool),
}

impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Value::Num(v)
    }
}
impl From<usize> for Value {
    fn from(v: usize) -> Self {
        Value::Int(v as i64)
    }
}
impl From<u32> for Value {
    fn from(v: u32) -> Self {
        Value::Int(v as i64)
    }
}
impl From<i64> for Value {
    fn from(v: i64) -> Self {
        Value::Int(v)
    }
}
impl From<bool> for Value {
    fn from(v: bool) -> Self {
        Value::Bool(v)
    }
}
impl From<&str> for Value {
    fn from(v: &str) -> Self {
        Value::Text(v.to_string())
    }
}
impl From<String> for Value {
    fn from(v: String) -> Self {
        Value::Text(v)
    }
}

impl Value {
    fn text(&self) -> String {
        match self {
            Value::Num(v) => format_num(*v),
            Value::Int(v) => v.to_string(),
            Value::Text(s) => s.clone(),
            Value::Bool(b) => b.to_string(),
        }
    }
    fn json(&self) -> Json {
        match self {
            Value::Num(v) if v.is_finite() => serde_json::Number::from_f64(*v)
                .map(Json::Number)
                .unwrap_or(Json::Null),
            Value::Num(_) => Json::Null,
            Value::Int(v) => Json::from(*v),
            Value::Text(s) => Json::from(s.clone()),
            Value::Bool(b) => Json::from(*b),
        }
    }
}

/// Numbers with six significant digits, without trailing noise.
pub fn format_num(v: f64) -> String {
    // Commands use NaN for "not applicable" (no lag in a run that never moves):
    // a dash in text, an empty cell in CSV, null in JSON.
    if v.is_nan() {
        return "-".into();
    }
    if !v.is_finite() {
        return v.to_string();
    }
    if v == 0.0 {
        return "0".into();
    }
    let mag = v.abs().log10().floor() as i32;
    if !(-4..6).contains(&mag) {
        return format!("{v:.5e}");
    }
    let decimals = (5 - mag).max(0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A table: named columns (with units in the names) and rows.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// Table name (a JSON key, a CSV comment).
    pub name: String,
    /// Column names, with units (`time_s`, `temperature_c`).
    pub columns: Vec<String>,
    /// Rows, each as long as `columns`.
    pub rows: Vec<Vec<Value>>,
}

impl Table {
    /// An empty table with these columns.
    pub fn new(name: &str, columns: &[&str]) -> Self {
        Table {
            name: name.into(),
            columns: columns.iter().map(|c| c.to_string()).collect(),
            rows: Vec::new(),
        }
    }
    /// Appends a row (must match the columns).
    pub fn push(&mut self, row: Vec<Value>) {
        debug_assert_eq!(
            row.len(),
            self.columns.len(),
            "row length of table {}",
            self.name
        );
        self.rows.push(row);
    }
    /// Appends a row of numbers.
    pub fn push_nums(&mut self, row: &[f64]) {
        self.push(row.iter().map(|&v| Value::Num(v)).collect());
    }
}

/// What a command reports.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Report {
    /// Title line.
    pub title: String,
    /// Named scalar results (keys with units).
    pub summary: Vec<(String, Value)>,
    /// Data tables.
    pub tables: Vec<Table>,
    /// Free-text notes (assumptions, warnings).
    pub notes: Vec<String>,
}

impl Report {
    /// An empty report.
    pub fn new(title: impl Into<String>) -> Self {
        Report {
            title: title.into(),
            ..Default::default()
        }
    }
    /// Adds a summary value.
    pub fn kv(&mut self, key: &str, v: impl Into<Value>) -> &mut Self {
        self.summary.push((key.to_string(), v.into()));
        self
    }
    /// Adds a note.
    pub fn note(&mut self, n: impl Into<String>) -> &mut Self {
        self.notes.push(n.into());
        self
    }

    /// Renders in a format.
    pub fn render(&self, format: Format) -> Result<String> {
        Ok(match format {
            Format::Table => self.render_text(),
            Format::Csv => self.render_csv()?,
            Format::Json => serde_json::to_string_pretty(&self.to_json())? + "\n",
        })
    }

    fn render_text(&self) -> String {
        let mut s = String::new();
        if !self.title.is_empty() {
            s += &format!(
                "{}\n{}\n",
                self.title,
                "=".repeat(self.title.chars().count())
            );
        }
        let w = self.summary.iter().map(|(k, _)| k.len()).max().unwrap_or(0);
        for (k, v) in &self.summary {
            s += &format!("{k:<w$}  {}\n", v.text());
        }
        for t in &self.tables {
            s += &format!("\n[{}]\n", t.name);
            let cells: Vec<Vec<String>> = t
                .rows
                .iter()
                .map(|r| r.iter().map(Value::text).collect())
                .collect();
            let widths: Vec<usize> = (0..t.columns.len())
                .map(|i| {
                    cells
                        .iter()
                        .map(|r| r[i].len())
                        .chain([t.columns[i].len()])
                        .max()
                        .unwrap_or(0)
                })
                .collect();
            let line = |row: &[String]| -> String {
                row.iter()
                    .zip(&widths)
                    .map(|(c, w)| format!("{c:>w$}"))
                    .collect::<Vec<_>>()
                    .join("  ")
                    + "\n"
            };
            s += &line(&t.columns);
            for r in &cells {
                s += &line(r);
            }
        }
        for n in &self.notes {
            s += &format!("\nnote: {n}");
        }
        if !self.notes.is_empty() {
            s.push('\n');
        }
        s
    }

    fn render_csv(&self) -> Result<String> {
        let mut s = String::new();
        for (k, v) in &self.summary {
            s += &format!("# {k} = {}\n", v.text());
        }
        for n in &self.notes {
            s += &format!("# note: {n}\n");
        }
        for (i, t) in self.tables.iter().enumerate() {
            if i > 0 {
                s.push('\n');
            }
            if self.tables.len() > 1 {
                s += &format!("# table: {}\n", t.name);
            }
            let mut w = csv::Writer::from_writer(Vec::new());
            w.write_record(&t.columns)?;
            for r in &t.rows {
                w.write_record(r.iter().map(|v| match v {
                    Value::Num(x) if x.is_nan() => String::new(),
                    Value::Num(x) => format!("{x}"),
                    other => other.text(),
                }))?;
            }
            s += &String::from_utf8(w.into_inner()?)?;
        }
        Ok(s)
    }

    /// The report as a JSON value.
    pub fn to_json(&self) -> Json {
        let mut summary = Map::new();
        for (k, v) in &self.summary {
            summary.insert(k.clone(), v.json());
        }
        let mut tables = Map::new();
        for t in &self.tables {
            let rows = t
                .rows
                .iter()
                .map(|r| {
                    Json::Object(
                        t.columns
                            .iter()
                            .cloned()
                            .zip(r.iter().map(Value::json))
                            .collect(),
                    )
                })
                .collect();
            tables.insert(t.name.clone(), Json::Array(rows));
        }
        let mut o = Map::new();
        o.insert("title".into(), Json::from(self.title.clone()));
        o.insert("summary".into(), Json::Object(summary));
        o.insert("tables".into(), Json::Object(tables));
        o.insert("notes".into(), Json::from(self.notes.clone()));
        Json::Object(o)
    }
}

/// Writes the report where the options say, and its figure if asked.
pub fn emit(report: &Report, out: &OutputArgs, figure: Option<&Figure>) -> Result<()> {
    let text = report.render(out.format)?;
    if let (Some(path), Some(fig)) = (&out.plot, figure) {
        save_figure(fig, path)?;
    } else if out.plot.is_some() {
        bail!("--plot: this command has no figure to draw");
    }
    match &out.out {
        Some(path) => write_atomic(path, text.as_bytes()),
        None => {
            let stdout = std::io::stdout();
            let mut lock = stdout.lock();
            lock.write_all(text.as_bytes())
                .or_else(ignore_broken_pipe)?;
            Ok(())
        }
    }
}

fn ignore_broken_pipe(e: std::io::Error) -> std::io::Result<()> {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        Ok(())
    } else {
        Err(e)
    }
}

/// The image format of a figure path, or an error naming the path.
pub fn figure_format(path: &Path) -> Result<ImageFormat> {
    ImageFormat::from_path(&path.to_string_lossy()).with_context(|| {
        format!(
            "--plot {}: the file name must end in .svg or .png",
            path.display()
        )
    })
}

/// Renders a figure to a file whose extension says the format.
pub fn save_figure(fig: &Figure, path: &Path) -> Result<()> {
    let format = figure_format(path)?;
    let bytes = fig
        .render(format)
        .with_context(|| format!("rendering {}", path.display()))?;
    write_atomic(path, &bytes)
}

/// Writes a file atomically: a temporary file beside it, then a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if !dir.is_dir() {
        bail!(
            "cannot write {}: directory {} does not exist",
            path.display(),
            dir.display()
        );
    }
    let name = path
        .file_name()
        .with_context(|| format!("{} is not a file path", path.display()))?;
    let tmp = dir.join(format!(
        ".{}.tmp{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    std::fs::write(&tmp, bytes).with_context(|| format!("writing {}", tmp.display()))?;
    std::fs::rename(&tmp, path).with_context(|| {
        let _ = std::fs::remove_file(&tmp);
        format!("writing {}", path.display())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_six_significant_digits() {
        assert_eq!(format_num(4179.6543), "4179.65");
        assert_eq!(format_num(0.65652), "0.65652");
        assert_eq!(format_num(2.0), "2");
        assert_eq!(format_num(1.5e-7), "1.50000e-7");
    }

    #[test]
    fn regression_not_applicable_is_a_dash_or_an_empty_cell_not_nan() {
        // `simulate --summary-only` printed NaN as the lag of runs that never move.
        let mut r = Report::new("t");
        let mut t = Table::new("runs", &["amplitude_a", "lag_s"]);
        t.push_nums(&[4.2, f64::NAN]);
        r.tables.push(t);
        let text = r.render(Format::Table).unwrap();
        assert!(!text.contains("NaN") && text.contains(" -"), "{text}");
        let csv = r.render(Format::Csv).unwrap();
        assert!(csv.contains("4.2,\n"), "{csv}");
    }

    #[test]
    fn json_rows_are_keyed_by_column() {
        let mut r = Report::new("t");
        let mut t = Table::new("data", &["time_s", "temperature_c"]);
        t.push_nums(&[0.0, 25.0]);
        r.tables.push(t);
        let j = r.to_json();
        assert_eq!(j["tables"]["data"][0]["temperature_c"], 25.0);
    }

    #[test]
    fn nan_becomes_json_null_not_invalid_json() {
        let mut r = Report::new("t");
        r.kv("x", f64::NAN);
        let text = r.render(Format::Json).unwrap();
        assert!(serde_json::from_str::<Json>(&text).unwrap()["summary"]["x"].is_null());
    }
}

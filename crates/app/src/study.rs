//! The result of every command: a [`Study`] — plain data that a front end
//! renders (text, CSV, JSON, a figure) or hands to its user (a Python dict, an
//! FMU's log). A study holds a title, a summary of named values whose keys
//! carry their units, tables whose column names carry their units, charts,
//! warnings with their reasons, notes, and the files the request asked for
//! (artifacts), which the front end writes.

use std::path::PathBuf;
use std::sync::Arc;

use smact_plot::Figure;

/// One value of a summary or a table cell.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A number in the unit its key names. NaN means "not applicable" (a dash
    /// in text, an empty CSV cell, null in JSON).
    Num(f64),
    /// An integer count.
    Int(i64),
    /// Text.
    Text(String),
    /// A flag.
    Bool(bool),
    /// Several numbers of one key (e.g. the four transformation temperatures),
    /// a JSON array of numbers.
    List(Vec<f64>),
}

impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Value::Num(v)
    }
}
/// A figure that may be undefined (a lag where nothing moved): `None` is
/// NaN, which every renderer prints as blank.
impl From<Option<f64>> for Value {
    fn from(v: Option<f64>) -> Self {
        Value::Num(v.unwrap_or(f64::NAN))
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
impl From<Vec<f64>> for Value {
    fn from(v: Vec<f64>) -> Self {
        Value::List(v)
    }
}
impl<const N: usize> From<[f64; N]> for Value {
    fn from(v: [f64; N]) -> Self {
        Value::List(v.to_vec())
    }
}

/// A table: named columns (units in the names) and rows.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// Table name (a JSON key, a CSV comment, a Python dict key).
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
    /// The table in tidy long form: the columns `value_cols` (one per curve)
    /// become two, `curve_col` (the curve's label from `labels`, in the same
    /// order) and `value_col`; every other column is kept, in order, and each
    /// row becomes one row per curve. So `pandas.read_csv` gives one
    /// observation per row.
    ///
    /// ```
    /// use smact_app::{Table, Value};
    /// let mut t = Table::new("heat", &["time_s", "t@1a", "t@2a"]);
    /// t.push_nums(&[0.0, 25.0, 26.0]);
    /// let long = t.melt(&[1, 2], "current_a", &[1.0.into(), 2.0.into()], "temperature_c");
    /// assert_eq!(long.columns, ["time_s", "current_a", "temperature_c"]);
    /// assert_eq!(long.rows[1], vec![Value::Num(0.0), Value::Num(2.0), Value::Num(26.0)]);
    /// ```
    pub fn melt(
        &self,
        value_cols: &[usize],
        curve_col: &str,
        labels: &[Value],
        value_col: &str,
    ) -> Table {
        let (columns, rows) = smact_reproduce::melt(
            &self.columns,
            &self.rows,
            value_cols,
            curve_col,
            labels,
            value_col,
        );
        Table {
            name: self.name.clone(),
            columns,
            rows,
        }
    }
    /// The index of a column.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }
    /// A numeric column as numbers (non-numbers as NaN).
    pub fn numbers(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.column(name)?;
        Some(
            self.rows
                .iter()
                .map(|r| match &r[i] {
                    Value::Num(v) => *v,
                    Value::Int(v) => *v as f64,
                    _ => f64::NAN,
                })
                .collect(),
        )
    }
}

/// The rows of a [`StreamedTable`], produced on demand (a simulation
/// replayed step by step), so that a table of any length is written without
/// being held in memory.
pub trait RowSource: Send + Sync {
    /// Calls `row` with every row of the table, in order, each as many
    /// numbers as the table has columns; stops at the first error `row`
    /// returns and returns it. A failure of the source itself comes back as
    /// a [`SourceFailure`] (made by [`SourceFailure::error`]).
    fn each_row(&self, row: &mut dyn FnMut(&[f64]) -> std::io::Result<()>) -> std::io::Result<()>;
}

/// The failure of a [`RowSource`] itself (a replayed simulation that
/// stopped), not of the writer its rows go to. It travels inside an
/// `io::Error` through the renderers' writers; a front end tells it from a
/// failure to write, whatever that one's kind, with [`SourceFailure::of`].
#[derive(Debug)]
pub struct SourceFailure(String);

impl SourceFailure {
    /// An `io::Error` carrying the source's failure, described by `message`.
    pub fn error(message: impl Into<String>) -> std::io::Error {
        std::io::Error::other(SourceFailure(message.into()))
    }

    /// The source's failure that `e` carries, or `None` for any other
    /// error (an I/O error of kind `Other` included).
    pub fn of(e: &std::io::Error) -> Option<&SourceFailure> {
        e.get_ref()?.downcast_ref()
    }
}

impl std::fmt::Display for SourceFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SourceFailure {}

/// A numeric table whose rows are not kept: they come from a [`RowSource`]
/// each time the table is rendered (the time series of a long run, written
/// to its file row by row). Its size and the largest magnitude of each
/// column (for the renderers' noise rule, [`crate::format::COLUMN_NOISE`])
/// are known before any row is rendered, so a streamed table renders to the
/// same bytes as the [`Table`] of the same rows.
#[derive(Clone)]
pub struct StreamedTable {
    /// Table name.
    pub name: String,
    /// Column names, with units.
    pub columns: Vec<String>,
    /// Number of rows the source gives.
    pub rows: u64,
    /// The largest finite magnitude of each column over every row (0 for a
    /// column without a finite entry).
    pub scale: Vec<f64>,
    /// Where the rows come from.
    pub source: Arc<dyn RowSource>,
}

impl std::fmt::Debug for StreamedTable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("StreamedTable")
            .field("name", &self.name)
            .field("columns", &self.columns)
            .field("rows", &self.rows)
            .finish_non_exhaustive()
    }
}

/// A warning: something the numbers mean that an engineer must not miss
/// (a limit exceeded, an optimum on a search bound), with its reason.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning {
    /// Stable identifier of the warning's class, e.g. `strain-beyond-limit`.
    pub code: String,
    /// The sentence shown to the user: what, by how much, and why it matters.
    pub message: String,
}

/// A figure of the study, with a name (the file stem a front end may use).
#[derive(Clone, Debug)]
pub struct Chart {
    /// Short name, e.g. `force-stroke`.
    pub name: String,
    /// The figure (drawn by smact-plot).
    pub figure: Figure,
}

/// A file the request asked for (a fitted material, a 3D view, the
/// reproduction's figures): the front end writes it, atomically.
#[derive(Clone, Debug, PartialEq)]
pub struct Artifact {
    /// Where the request asked for it.
    pub path: PathBuf,
    /// Its content.
    pub bytes: Vec<u8>,
    /// What it is, for listings (`fitted material`, `3D view`).
    pub what: String,
}

/// What a command found: plain data for every front end.
#[derive(Clone, Debug, Default)]
pub struct Study {
    /// Title line.
    pub title: String,
    /// Named scalar results (keys with units).
    pub summary: Vec<(String, Value)>,
    /// Data tables.
    pub tables: Vec<Table>,
    /// A table streamed from its source rather than kept (a long run's time
    /// series): every renderer puts it after `tables`, as their last.
    pub stream: Option<StreamedTable>,
    /// Figures; the first is the one `--plot` draws.
    pub charts: Vec<Chart>,
    /// Warnings with their reasons.
    pub warnings: Vec<Warning>,
    /// Free-text notes (assumptions, conventions).
    pub notes: Vec<String>,
    /// Files to write.
    pub artifacts: Vec<Artifact>,
    /// Sub-studies (the main job's parts), each under a name.
    pub parts: Vec<(String, Study)>,
    /// A finished document that stands for the study in every format (a
    /// material or configuration file as TOML, or as JSON when asked):
    /// printed as it is.
    pub document: Option<String>,
}

impl Study {
    /// An empty study.
    pub fn new(title: impl Into<String>) -> Self {
        Study {
            title: title.into(),
            ..Default::default()
        }
    }
    /// Adds a summary value.
    pub fn kv(&mut self, key: &str, v: impl Into<Value>) -> &mut Self {
        self.summary.push((key.to_string(), v.into()));
        self
    }
    /// Adds a summary number that a solver computed to within `tol` (in the
    /// key's unit): within `tol` of zero it is reported as 0, so solver noise
    /// (`-1.5e-14`) never reads as a result.
    pub fn kv_tol(&mut self, key: &str, v: f64, tol: f64) -> &mut Self {
        self.kv(key, crate::format::snap(v, tol))
    }
    /// Adds a note.
    pub fn note(&mut self, n: impl Into<String>) -> &mut Self {
        self.notes.push(n.into());
        self
    }
    /// Adds a warning.
    pub fn warn(&mut self, code: &str, message: impl Into<String>) -> &mut Self {
        let w = Warning {
            code: code.into(),
            message: message.into(),
        };
        if !self.warnings.contains(&w) {
            self.warnings.push(w);
        }
        self
    }
    /// Adds a chart.
    pub fn chart(&mut self, name: &str, figure: Figure) -> &mut Self {
        self.charts.push(Chart {
            name: name.into(),
            figure,
        });
        self
    }
    /// Adds a file to write.
    pub fn artifact(
        &mut self,
        path: impl Into<PathBuf>,
        bytes: impl Into<Vec<u8>>,
        what: &str,
    ) -> &mut Self {
        self.artifacts.push(Artifact {
            path: path.into(),
            bytes: bytes.into(),
            what: what.into(),
        });
        self
    }
    /// A summary value by key.
    pub fn get(&self, key: &str) -> Option<&Value> {
        self.summary.iter().find(|(k, _)| k == key).map(|(_, v)| v)
    }
    /// A table by name.
    pub fn table(&self, name: &str) -> Option<&Table> {
        self.tables.iter().find(|t| t.name == name)
    }
    /// Every warning of this study and its parts.
    pub fn all_warnings(&self) -> Vec<&Warning> {
        let mut w: Vec<&Warning> = self.warnings.iter().collect();
        for (_, p) in &self.parts {
            w.extend(p.all_warnings());
        }
        w
    }
    /// Every artifact of this study and its parts.
    pub fn all_artifacts(&self) -> Vec<&Artifact> {
        let mut a: Vec<&Artifact> = self.artifacts.iter().collect();
        for (_, p) in &self.parts {
            a.extend(p.all_artifacts());
        }
        a
    }
}

//! Renderers of a [`Study`]: aligned text, CSV and JSON, one schema for every
//! command. Numbers go through [`crate::format::number`] (text, CSV comments)
//! or stay numbers (JSON, CSV cells); table entries within
//! [`crate::format::COLUMN_NOISE`] of their column's scale print as 0.
//!
//! The JSON schema (every command, every part of the main job):
//!
//! ```text
//! { "title": str, "summary": {key: number|int|str|bool|[number]|null},
//!   "tables": {name: [ {column: value} ]}, "warnings": [ {"code": str, "message": str} ],
//!   "notes": [str], "charts": [str], "files": [str], "parts": {name: <same schema>} }
//! ```

use std::io::{self, Write};

use serde_json::{Map, Value as Json};

use crate::format::{COLUMN_NOISE, number};
use crate::study::{StreamedTable, Study, Table, Value};

/// Output format of a study.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Aligned, human-readable text.
    #[default]
    Table,
    /// Comma-separated values; the summary, warnings and notes as `#` comment
    /// lines (`pandas.read_csv(f, comment="#")` reads it).
    Csv,
    /// One JSON object (see the module doc for the schema).
    Json,
}

impl Format {
    /// The file extensions that agree with this format.
    pub fn extensions(self) -> &'static [&'static str] {
        match self {
            Format::Table => &["txt", "text", "log", "md"],
            Format::Csv => &["csv", "tsv"],
            Format::Json => &["json"],
        }
    }
    /// The format's name as given on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Format::Table => "table",
            Format::Csv => "csv",
            Format::Json => "json",
        }
    }
}

/// Renders a study in a format. A streamed table ([`Study::stream`]) is
/// replayed into the text; [`render_to`] writes it to a writer instead, in
/// memory independent of its length, and reports failures.
pub fn render(study: &Study, format: Format) -> String {
    let mut bytes = Vec::new();
    if let Err(e) = render_to(study, format, &mut bytes) {
        // Only the source can fail on a Vec: a replay the first pass ran
        // without error (the stepping is deterministic), so not seen in
        // practice; the text says so rather than ending silently short.
        bytes.extend_from_slice(format!("\nerror: the streamed table stopped: {e}\n").as_bytes());
    }
    String::from_utf8(bytes).unwrap_or_default()
}

/// Writes a study in a format to `w`. A streamed table ([`Study::stream`])
/// is written row by row in every format, so the memory does not grow with
/// its length, with the same bytes as the study with the rows kept (as its
/// study's last table): CSV and JSON in one replay of the source, aligned
/// text in two (the first finds each column's width). Errors: the writer's,
/// or a failure of the table's source (a [`crate::study::SourceFailure`]).
pub fn render_to(study: &Study, format: Format, w: &mut dyn Write) -> io::Result<()> {
    if let Some(doc) = &study.document {
        return w.write_all(doc.as_bytes());
    }
    match format {
        Format::Csv => csv_to(study, w),
        Format::Table => text_to(study, w),
        Format::Json => json_to(study, w),
    }
}

fn cell_text(v: &Value) -> String {
    match v {
        Value::Num(v) => number(*v),
        Value::Int(v) => v.to_string(),
        Value::Text(s) => s.clone(),
        Value::Bool(b) => b.to_string(),
        Value::List(v) => v.iter().map(|x| number(*x)).collect::<Vec<_>>().join(" / "),
    }
}

fn num_json(v: f64) -> Json {
    if v.is_finite() {
        serde_json::Number::from_f64(v)
            .map(Json::Number)
            .unwrap_or(Json::Null)
    } else {
        Json::Null
    }
}

fn value_json(v: &Value) -> Json {
    match v {
        Value::Num(v) => num_json(*v),
        Value::Int(v) => Json::from(*v),
        Value::Text(s) => Json::from(s.clone()),
        Value::Bool(b) => Json::from(*b),
        Value::List(v) => Json::Array(v.iter().map(|x| num_json(*x)).collect()),
    }
}

/// The table with solver noise snapped to 0, column by column.
fn snapped(t: &Table) -> Vec<Vec<Value>> {
    let scale: Vec<f64> = (0..t.columns.len())
        .map(|i| {
            t.rows
                .iter()
                .filter_map(|r| match r.get(i) {
                    Some(Value::Num(v)) if v.is_finite() => Some(v.abs()),
                    _ => None,
                })
                .fold(0.0, f64::max)
        })
        .collect();
    t.rows
        .iter()
        .map(|r| {
            r.iter()
                .enumerate()
                .map(|(i, v)| match v {
                    Value::Num(x) if x.abs() <= COLUMN_NOISE * scale[i] => Value::Num(0.0),
                    other => other.clone(),
                })
                .collect()
        })
        .collect()
}

/// Aligned text of the study to `w`.
fn text_to(study: &Study, w: &mut dyn Write) -> io::Result<()> {
    let mut s = String::new();
    if !study.title.is_empty() {
        s += &format!(
            "{}\n{}\n",
            study.title,
            "=".repeat(study.title.chars().count())
        );
    }
    let width = study
        .summary
        .iter()
        .map(|(k, _)| k.len())
        .max()
        .unwrap_or(0);
    for (k, v) in &study.summary {
        s += &format!("{k:<width$}  {}\n", cell_text(v));
    }
    let mut wrote = !s.is_empty();
    w.write_all(s.as_bytes())?;
    for t in &study.tables {
        let cells: Vec<Vec<String>> = snapped(t)
            .iter()
            .map(|r| r.iter().map(cell_text).collect())
            .collect();
        let mut widths: Vec<usize> = t.columns.iter().map(|c| c.chars().count()).collect();
        for r in &cells {
            for (wi, c) in widths.iter_mut().zip(r) {
                *wi = (*wi).max(c.chars().count());
            }
        }
        write!(w, "\n[{}]\n", t.name)?;
        text_line(w, &t.columns, &widths)?;
        for r in &cells {
            text_line(w, r, &widths)?;
        }
        wrote = true;
    }
    if let Some(st) = &study.stream {
        stream_text(st, w)?;
        wrote = true;
    }
    // Parts before the notes, so that a closing note ("next: ...") ends the text.
    for (i, (_, part)) in study.parts.iter().enumerate() {
        if i > 0 || wrote {
            w.write_all(b"\n")?;
        }
        text_to(part, w)?;
    }
    let mut s = String::new();
    for n in &study.notes {
        s += &format!("\nnote: {n}");
    }
    if !study.notes.is_empty() {
        s.push('\n');
    }
    w.write_all(s.as_bytes())
}

/// One line of an aligned table: the cells right-aligned in their widths.
fn text_line<S: AsRef<str>>(w: &mut dyn Write, row: &[S], widths: &[usize]) -> io::Result<()> {
    let line = row
        .iter()
        .zip(widths)
        .map(|(c, wi)| format!("{:>wi$}", c.as_ref()))
        .collect::<Vec<_>>()
        .join("  ");
    writeln!(w, "{line}")
}

/// A streamed table as aligned text, as a kept table's: one replay for the
/// columns' widths, one to write the rows.
fn stream_text(t: &StreamedTable, w: &mut dyn Write) -> io::Result<()> {
    let mut widths: Vec<usize> = t.columns.iter().map(|c| c.chars().count()).collect();
    each_snapped_row(t, &mut |row| {
        for (wi, &x) in widths.iter_mut().zip(row) {
            *wi = (*wi).max(number(x).chars().count());
        }
        Ok(())
    })?;
    write!(w, "\n[{}]\n", t.name)?;
    text_line(w, &t.columns, &widths)?;
    each_snapped_row(t, &mut |row| {
        let cells: Vec<String> = row.iter().map(|&x| number(x)).collect();
        text_line(w, &cells, &widths)
    })
}

fn csv_to(study: &Study, w: &mut dyn Write) -> io::Result<()> {
    for (k, v) in &study.summary {
        writeln!(w, "# {k} = {}", cell_text(v))?;
    }
    for x in &study.warnings {
        writeln!(w, "# warning: {}", x.message)?;
    }
    for n in &study.notes {
        writeln!(w, "# note: {n}")?;
    }
    let count = study.tables.len() + usize::from(study.stream.is_some());
    let names = study
        .tables
        .iter()
        .map(|t| &t.name)
        .chain(study.stream.as_ref().map(|t| &t.name));
    for (i, name) in names.enumerate() {
        if i > 0 {
            w.write_all(b"\n")?;
        }
        if count > 1 {
            writeln!(w, "# table: {name}")?;
        }
        match study.tables.get(i) {
            Some(t) => w.write_all(table_csv(t).as_bytes())?,
            None => {
                if let Some(st) = &study.stream {
                    stream_csv(st, w)?;
                }
            }
        }
    }
    for (name, part) in &study.parts {
        write!(w, "\n# part: {name}\n")?;
        csv_to(part, w)?;
    }
    Ok(())
}

/// The text of a CSV cell of a number (NaN and infinities as an empty cell).
fn csv_number(x: f64) -> String {
    if x.is_finite() {
        format!("{x}")
    } else {
        String::new()
    }
}

/// One table as CSV (header and rows; NaN as an empty cell).
pub fn table_csv(t: &Table) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    // Writing to a Vec cannot fail.
    let _ = w.write_record(&t.columns);
    for r in snapped(t) {
        let _ = w.write_record(r.iter().map(|v| match v {
            Value::Num(x) => csv_number(*x),
            other => cell_text(other),
        }));
    }
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}

/// A streamed table as CSV, row by row: the bytes of [`table_csv`] of the
/// same rows (the same writer, the same noise rule from the table's column
/// scales), in memory independent of the number of rows.
fn stream_csv(t: &StreamedTable, w: &mut dyn Write) -> io::Result<()> {
    let mut out = csv::Writer::from_writer(w);
    out.write_record(&t.columns).map_err(csv_io)?;
    each_snapped_row(t, &mut |row| {
        out.write_record(row.iter().map(|&x| csv_number(x)))
            .map_err(csv_io)
    })?;
    out.flush()
}

/// One replay of a streamed table's rows with the noise rule of
/// [`snapped`] applied (within [`COLUMN_NOISE`] of its column's scale, a
/// 0), every renderer's view of a streamed row; the row's buffer is reused.
fn each_snapped_row(
    t: &StreamedTable,
    f: &mut dyn FnMut(&[f64]) -> io::Result<()>,
) -> io::Result<()> {
    let limit: Vec<f64> = t.scale.iter().map(|s| COLUMN_NOISE * s).collect();
    let mut snapped = Vec::with_capacity(limit.len());
    t.source.each_row(&mut |row| {
        snapped.clear();
        snapped.extend(
            row.iter()
                .zip(&limit)
                .map(|(&x, &lim)| crate::format::snap(x, lim)),
        );
        f(&snapped)
    })
}

fn csv_io(e: csv::Error) -> io::Error {
    match e.into_kind() {
        csv::ErrorKind::Io(e) => e,
        other => io::Error::other(format!("{other:?}")),
    }
}

/// The study as JSON to `w`, pretty-printed. A streamed table is written
/// row by row where the kept table would be: the study is serialised with a
/// marker string in place of the table's rows, and the rows replace the
/// marker's line, each row printed as the pretty printer prints it there.
fn json_to(study: &Study, w: &mut dyn Write) -> io::Result<()> {
    let mut streams = Vec::new();
    let text = serde_json::to_string_pretty(&json(study, &mut streams)).unwrap_or_default();
    let mut rest = text.as_str();
    for (k, st) in streams.iter().enumerate() {
        // The marker's own line: `<indent>"<marker>"`.
        let needle = Json::from(marker(k)).to_string();
        let Some(at) = rest.find(&needle) else {
            return Err(io::Error::other("a streamed table's place was not found"));
        };
        let line_start = rest[..at].rfind('\n').map_or(0, |i| i + 1);
        let indent = &rest[line_start..at];
        w.write_all(&rest.as_bytes()[..line_start])?;
        stream_json(st, indent, w)?;
        rest = &rest[at + needle.len()..];
    }
    w.write_all(rest.as_bytes())?;
    w.write_all(b"\n")
}

/// The placeholder of the `k`-th streamed table's rows in the serialised
/// study (control characters, so that no text of a study is one).
fn marker(k: usize) -> String {
    format!("\u{1}smact-streamed-rows-{k}\u{1}")
}

/// A streamed table's rows as JSON objects, each line after `indent`, the
/// rows joined by commas: the text of the kept table's array elements.
fn stream_json(t: &StreamedTable, indent: &str, w: &mut dyn Write) -> io::Result<()> {
    let keys: Vec<String> = t
        .columns
        .iter()
        .map(|c| Json::from(c.as_str()).to_string())
        .collect();
    let mut first = true;
    each_snapped_row(t, &mut |row| {
        let mut s = String::new();
        if !first {
            s += ",\n";
        }
        first = false;
        s += indent;
        s += "{";
        for (i, (key, &x)) in keys.iter().zip(row).enumerate() {
            s += if i == 0 { "\n" } else { ",\n" };
            // As `value_json` of a kept cell.
            s += &format!("{indent}  {key}: {}", num_json(x));
        }
        s += &format!("\n{indent}}}");
        w.write_all(s.as_bytes())
    })
}

/// The study as a JSON value (the schema in the module doc). A streamed
/// table with rows is the placeholder [`marker`] (its table pushed onto
/// `streams`), in the kept table's place: the last of its study's tables.
fn json<'a>(study: &'a Study, streams: &mut Vec<&'a StreamedTable>) -> Json {
    let mut summary = Map::new();
    for (k, v) in &study.summary {
        summary.insert(k.clone(), value_json(v));
    }
    let mut tables = Map::new();
    for t in &study.tables {
        let rows = snapped(t)
            .iter()
            .map(|r| {
                Json::Object(
                    t.columns
                        .iter()
                        .cloned()
                        .zip(r.iter().map(value_json))
                        .collect(),
                )
            })
            .collect();
        tables.insert(t.name.clone(), Json::Array(rows));
    }
    if let Some(st) = &study.stream {
        let rows = if st.rows == 0 {
            Vec::new()
        } else {
            streams.push(st);
            vec![Json::from(marker(streams.len() - 1))]
        };
        tables.insert(st.name.clone(), Json::Array(rows));
    }
    let mut o = Map::new();
    o.insert("title".into(), Json::from(study.title.clone()));
    o.insert("summary".into(), Json::Object(summary));
    o.insert("tables".into(), Json::Object(tables));
    o.insert(
        "warnings".into(),
        Json::Array(
            study
                .warnings
                .iter()
                .map(|w| serde_json::json!({"code": w.code, "message": w.message}))
                .collect(),
        ),
    );
    o.insert("notes".into(), Json::from(study.notes.clone()));
    o.insert(
        "charts".into(),
        Json::from(
            study
                .charts
                .iter()
                .map(|c| c.name.clone())
                .collect::<Vec<_>>(),
        ),
    );
    o.insert(
        "files".into(),
        Json::from(
            study
                .artifacts
                .iter()
                .map(|a| a.path.display().to_string())
                .collect::<Vec<_>>(),
        ),
    );
    if !study.parts.is_empty() {
        let mut parts = Map::new();
        for (name, p) in &study.parts {
            parts.insert(name.to_string(), json(p, streams));
        }
        o.insert("parts".into(), Json::Object(parts));
    }
    Json::Object(o)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn json(study: &Study) -> Json {
        serde_json::from_str(&render(study, Format::Json)).unwrap()
    }

    #[test]
    fn regression_not_applicable_is_a_dash_or_an_empty_cell_not_nan() {
        // `simulate --summary-only` printed NaN as the lag of runs that never move.
        let mut r = Study::new("t");
        let mut t = Table::new("runs", &["amplitude_a", "lag_s"]);
        t.push_nums(&[4.2, f64::NAN]);
        r.tables.push(t);
        let text = render(&r, Format::Table);
        assert!(!text.contains("NaN") && text.contains(" -"), "{text}");
        let csv = render(&r, Format::Csv);
        assert!(csv.contains("4.2,\n"), "{csv}");
    }

    #[test]
    fn json_rows_are_keyed_by_column_and_lists_are_numbers() {
        let mut r = Study::new("t");
        r.kv("phase_temperatures_c", [72.0, 62.0, 87.5, 97.5]);
        let mut t = Table::new("data", &["time_s", "temperature_c"]);
        t.push_nums(&[0.0, 25.0]);
        r.tables.push(t);
        let j = json(&r);
        assert_eq!(j["tables"]["data"][0]["temperature_c"], 25.0);
        assert_eq!(j["summary"]["phase_temperatures_c"][2], 87.5);
        assert!(j["warnings"].as_array().unwrap().is_empty());
    }

    #[test]
    fn nan_becomes_json_null_not_invalid_json() {
        let mut r = Study::new("t");
        r.kv("x", f64::NAN);
        let text = render(&r, Format::Json);
        assert!(serde_json::from_str::<Json>(&text).unwrap()["summary"]["x"].is_null());
    }

    #[test]
    fn regression_solver_noise_prints_as_zero() {
        // `margin -1.53e-14` was printed as a result next to margins of order 1.
        let mut r = Study::new("t");
        let mut t = Table::new("c", &["margin"]);
        t.push_nums(&[-1.53e-14]);
        t.push_nums(&[0.75]);
        r.tables.push(t);
        let text = render(&r, Format::Table);
        assert!(!text.contains("e-14"), "{text}");
        assert_eq!(json(&r)["tables"]["c"][0]["margin"], 0.0);
        // A column whose largest entry is itself tiny keeps its values.
        let mut t = Table::new("d", &["x"]);
        t.push_nums(&[1e-14]);
        r.tables = vec![t];
        assert_eq!(json(&r)["tables"]["d"][0]["x"], 1e-14);
    }
}

//! TOML errors that keep the key: every configuration file of smact
//! (material, actuator, scenario, bend) is read through [`from_str`] or
//! [`from_table`], so a type error names the full dotted key path of the
//! field (`input.amplitude_a`), with the line and column when the text is
//! known, the value and what was expected.
//!
//! The path comes from `serde_path_to_error`; inside internally tagged or
//! untagged enums (where serde buffers the table and the path stops at the
//! enum) it is completed by finding, under that table, the one value the
//! message describes (`string "six"`, `boolean true`, `integer -1`, an array
//! of the wrong length).

use serde::de::{DeserializeOwned, Error as _};
use serde::{Deserialize, Deserializer};

/// Deserialises `T` from TOML text; the error message starts with the key
/// path and its line and column: `` at `input.amplitude_a` (line 7, column
/// 15): invalid type: string "six", expected f64 ``.
///
/// ```
/// #[derive(serde::Deserialize, Debug)]
/// struct Time { step_s: f64 }
/// #[derive(serde::Deserialize, Debug)]
/// struct Doc { time: Time }
/// let err = smact_fiber::toml_path::from_str::<Doc>("[time]\nstep_s = true\n").unwrap_err();
/// assert!(err.starts_with("at `time.step_s` (line 2, column 10)"), "{err}");
/// ```
pub fn from_str<T: DeserializeOwned>(text: &str) -> Result<T, String> {
    let de = toml::Deserializer::new(text);
    let e = match serde_path_to_error::deserialize::<_, T>(de) {
        Ok(v) => return Ok(v),
        Err(e) => e,
    };
    // Only on the error path: the table, to refine the key path.
    let table: toml::Table = match text.parse() {
        Ok(t) => t,
        // Not TOML at all: the parser's message has the line and column.
        Err(e) => return Err(one_line(&e.to_string())),
    };
    let prefix = e.path().to_string();
    let inner = e.into_inner();
    let msg = inner.message().to_string();
    let (path, msg) = nested(refine(&table, &prefix, &msg), msg);
    let at = locate(text, &path, inner.span().map(|s| s.start));
    Err(format!("at `{path}`{at}: {msg}"))
}

/// Deserialises `T` from a TOML table (a document after `--set` overrides,
/// so without positions); the error message starts with the key path.
pub fn from_table<T: DeserializeOwned>(table: &toml::Table) -> Result<T, String> {
    let value = toml::Value::Table(table.clone());
    match serde_path_to_error::deserialize::<_, T>(value) {
        Ok(v) => Ok(v),
        Err(e) => {
            let prefix = e.path().to_string();
            let msg = e.into_inner().message().to_string();
            let (path, msg) = nested(refine(table, &prefix, &msg), msg);
            Err(format!("at `{path}`: {msg}"))
        }
    }
}

/// A preset name or an inline table of `T` (a material: `material =
/// "thesis-niti"` or `[material]` with its keys), read so that an error in
/// the table keeps its key path (serde's untagged enums lose it).
pub enum NameOr<T> {
    /// A name, as written.
    Name(String),
    /// The inline table, deserialised.
    Inline(T),
}

/// Deserialises a [`NameOr`]: a string is a name, a table is a `T` whose
/// errors name their key below this one.
pub fn name_or_inline<'de, D: Deserializer<'de>, T: DeserializeOwned>(
    d: D,
) -> Result<NameOr<T>, D::Error> {
    match toml::Value::deserialize(d)? {
        toml::Value::String(s) => Ok(NameOr::Name(s)),
        toml::Value::Table(t) => from_table::<T>(&t)
            .map(NameOr::Inline)
            .map_err(D::Error::custom),
        other => Err(D::Error::custom(format!(
            "invalid type: {}, expected a preset name or a table",
            other.type_str()
        ))),
    }
}

/// Joins a nested error's own path (`at `ep_mpa`: ...`, from
/// [`name_or_inline`]) to the outer path.
fn nested(path: String, msg: String) -> (String, String) {
    if let Some(rest) = msg.strip_prefix("at `")
        && let Some((inner, tail)) = rest.split_once('`')
    {
        let tail = tail.trim_start_matches(':').trim_start().to_string();
        let path = if path == "(top level)" {
            inner.to_string()
        } else {
            format!("{path}.{inner}")
        };
        return (path, tail);
    }
    (path, msg)
}

/// The first line of a multi-line parser message, plus its last line (the
/// reason), so that it reads as one sentence.
fn one_line(msg: &str) -> String {
    let lines: Vec<&str> = msg
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    match (lines.first(), lines.last()) {
        (Some(a), Some(b)) if a != b => format!("{a}: {b}"),
        (Some(a), _) => a.to_string(),
        _ => msg.to_string(),
    }
}

/// The path `prefix` (`.` for the root), completed to the one value under it
/// that `msg` is about, when the message describes a value and exactly one
/// matches.
fn refine(root: &toml::Table, prefix: &str, msg: &str) -> String {
    let prefix = if prefix == "." { "" } else { prefix };
    let mut node = toml::Value::Table(root.clone());
    for part in prefix.split('.').filter(|p| !p.is_empty()) {
        let next = match &node {
            toml::Value::Table(t) => t.get(part).cloned(),
            toml::Value::Array(a) => part.parse::<usize>().ok().and_then(|i| a.get(i).cloned()),
            _ => None,
        };
        match next {
            Some(n) => node = n,
            None => return or_root(prefix),
        }
    }
    let Some(matches) = described(msg) else {
        return or_root(prefix);
    };
    let mut found = Vec::new();
    walk(&node, prefix, &matches, &mut found);
    found.retain(|p| !p.is_empty());
    if found.is_empty() {
        or_root(prefix)
    } else {
        // Several values fit the description (two fields of "six"): name
        // them all rather than guess.
        found.join("` or `")
    }
}

fn or_root(prefix: &str) -> String {
    if prefix.is_empty() {
        "(top level)".into()
    } else {
        prefix.to_string()
    }
}

/// What a serde message says about the offending value.
enum Described {
    Str(String),
    Bool(bool),
    Int(i64),
    Float(f64),
    Len(usize),
    Key(String),
    /// Any array (`invalid type: sequence`).
    Array,
}

fn described(msg: &str) -> Option<Described> {
    let tick = |r: &str| r.split('`').nth(1).map(str::to_string);
    if msg.starts_with("unknown field `") {
        return tick(msg).map(Described::Key);
    }
    if msg.starts_with("unknown variant `") {
        return tick(msg).map(Described::Str);
    }
    if let Some(r) = msg.strip_prefix("invalid length ") {
        let n = r.split(',').next()?.trim();
        return n.parse().ok().map(Described::Len);
    }
    let rest = msg
        .strip_prefix("invalid type: ")
        .or_else(|| msg.strip_prefix("invalid value: "))?;
    if rest.starts_with("sequence") {
        return Some(Described::Array);
    }
    if let Some(r) = rest.strip_prefix("string \"") {
        return Some(Described::Str(r.split('"').next()?.to_string()));
    }
    if let Some(r) = rest.strip_prefix("boolean ") {
        return Some(Described::Bool(tick(r)? == "true"));
    }
    if let Some(r) = rest.strip_prefix("integer ") {
        return tick(r)?.parse().ok().map(Described::Int);
    }
    if let Some(r) = rest.strip_prefix("floating point ") {
        return tick(r)?.parse().ok().map(Described::Float);
    }
    None
}

fn walk(v: &toml::Value, path: &str, d: &Described, out: &mut Vec<String>) {
    let hit = match (v, d) {
        (toml::Value::String(s), Described::Str(x)) => s == x,
        (toml::Value::Boolean(b), Described::Bool(x)) => b == x,
        (toml::Value::Integer(i), Described::Int(x)) => i == x,
        (toml::Value::Float(f), Described::Float(x)) => f == x || (f.is_nan() && x.is_nan()),
        (toml::Value::Array(a), Described::Len(n)) => a.len() == *n,
        (_, Described::Key(k)) => path.rsplit('.').next() == Some(k.as_str()),
        (toml::Value::Array(_), Described::Array) => true,
        _ => false,
    };
    if hit {
        out.push(path.to_string());
    }
    let join = |k: &str| {
        if path.is_empty() {
            k.to_string()
        } else {
            format!("{path}.{k}")
        }
    };
    match v {
        toml::Value::Table(t) => {
            for (k, x) in t {
                walk(x, &join(k), d, out);
            }
        }
        toml::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                walk(x, &join(&i.to_string()), d, out);
            }
        }
        _ => {}
    }
}

/// ` (line L, column C)` of the key `path` in `text`: the line where its last
/// name is assigned, searched from the error's span (the enclosing table
/// when serde buffered it), else the span's own position.
fn locate(text: &str, path: &str, span_start: Option<usize>) -> String {
    let first = path.split("` or `").next().unwrap_or(path);
    let key = first
        .rsplit('.')
        .find(|p| p.parse::<usize>().is_err())
        .unwrap_or(first);
    let from = span_start.unwrap_or(0).min(text.len());
    let line_col = |offset: usize| {
        let before = &text[..offset];
        let line = before.matches('\n').count() + 1;
        let col = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
        (line, col)
    };
    let mut offset = from;
    for line in text[from..].split_inclusive('\n') {
        let trimmed = line.trim_start();
        if let Some(rest) = trimmed.strip_prefix(key)
            && rest.trim_start().starts_with('=')
        {
            let eq = line.find('=').unwrap_or(0);
            let value_at = eq + 1 + (line[eq + 1..].len() - line[eq + 1..].trim_start().len());
            let (l, c) = line_col(offset + value_at);
            return format!(" (line {l}, column {c})");
        }
        offset += line.len();
    }
    match span_start {
        Some(s) => {
            let (l, c) = line_col(s.min(text.len()));
            format!(" (line {l}, column {c})")
        }
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Deserialize, Debug, PartialEq)]
    struct Time {
        step_s: f64,
    }
    #[derive(serde::Deserialize, Debug, PartialEq)]
    struct Doc {
        time: Time,
    }

    #[test]
    fn a_valid_text_reads_and_a_text_that_is_not_toml_gives_the_parsers_position() {
        assert_eq!(
            from_str::<Doc>("[time]\nstep_s = 0.5\n"),
            Ok(Doc {
                time: Time { step_s: 0.5 }
            })
        );
        // Not TOML: the second `=` of line 2 is its 10th character. The
        // message is the parser's, on one line, without a key path.
        let e = from_str::<Doc>("[time]\nstep_s = = 1\n").unwrap_err();
        assert!(e.contains("line 2, column 10"), "{e}");
        assert!(!e.contains('\n') && !e.starts_with("at `"), "{e}");
    }

    #[test]
    fn a_type_error_inside_a_valid_text_names_the_key_path() {
        // A missing field and a wrong type: the key path (refined from the
        // table read on the error path) and, for the value, its position.
        let e = from_str::<Doc>("[time]\nstep_s = \"six\"\n").unwrap_err();
        assert!(
            e.starts_with("at `time.step_s` (line 2, column 10): "),
            "{e}"
        );
        assert!(e.contains("string \"six\""), "{e}");
        let e = from_str::<Doc>("[time]\n").unwrap_err();
        assert!(e.starts_with("at `time`") && e.contains("step_s"), "{e}");
    }
}

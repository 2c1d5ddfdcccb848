//! Preset files: start values, one `name = value` per line.
//!
//! ```text
//! # gains of a controller
//! K1[3] = 250
//! use_adaptation = true
//! mode = 2
//! K2 = 10            # array shorthand: every element K2[i]
//! lambda = [1, 2, 3] # array shorthand: element-wise, sizes must match
//! ```
//!
//! The text after `=` is kept as written and parsed with the variable's declared
//! type when the preset is applied to an instance ([`super::System::apply_preset`]).

use std::path::Path;

use super::connections::strip_comment;
use super::error::{Error, Result};

/// One `name = value` line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PresetEntry {
    pub name: String,
    pub value: String,
    /// 1-based line number in the source.
    pub line: usize,
}

/// A parsed preset file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Preset {
    /// File name (or other label) used in error messages.
    pub source: String,
    pub entries: Vec<PresetEntry>,
}

impl Preset {
    /// Parse preset text; `source` names it in error messages.
    pub fn parse(text: &str, source: &str) -> Result<Preset> {
        let mut entries = Vec::new();
        for (i, raw) in text.lines().enumerate() {
            let line = strip_comment(raw).trim();
            if line.is_empty() {
                continue;
            }
            let err = |msg: String| Error::Parse {
                file: source.to_owned(),
                line: i + 1,
                msg,
            };
            let (name, value) = line
                .split_once('=')
                .ok_or_else(|| err(format!("expected 'name = value', got '{line}'")))?;
            let (name, value) = (name.trim(), value.trim());
            if name.is_empty() {
                return Err(err("missing variable name before '='".into()));
            }
            if value.is_empty() {
                return Err(err(format!("missing value for '{name}'")));
            }
            entries.push(PresetEntry {
                name: name.to_owned(),
                value: value.to_owned(),
                line: i + 1,
            });
        }
        Ok(Preset {
            source: source.to_owned(),
            entries,
        })
    }

    /// Read and parse a preset file.
    pub fn load(path: impl AsRef<Path>) -> Result<Preset> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Preset::parse(&text, &path.display().to_string())
    }

    /// Build an error pointing at one entry.
    pub fn error_at(&self, entry: &PresetEntry, msg: impl Into<String>) -> Error {
        Error::Parse {
            file: self.source.clone(),
            line: entry.line,
            msg: msg.into(),
        }
    }
}

/// Split an array literal `[a, b, c]` into its items; `None` if `text` is not one.
pub fn split_list(text: &str) -> Option<Vec<&str>> {
    let inner = text.trim().strip_prefix('[')?.strip_suffix(']')?;
    Some(
        inner
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|s| !s.is_empty())
            .collect(),
    )
}

/// Parse a `--set` argument `instance.var=value`.
pub fn parse_assignment(arg: &str) -> Result<(super::connections::VarRef, String)> {
    let bad = || Error::InvalidArgument(format!("expected instance.var=value, got '{arg}'"));
    let (lhs, value) = arg.split_once('=').ok_or_else(bad)?;
    let target = super::connections::VarRef::parse(lhs).ok_or_else(bad)?;
    let value = value.trim();
    if value.is_empty() {
        return Err(bad());
    }
    Ok((target, value.to_owned()))
}

//! Connection lists: `a.y[1] -> b.u[1]`, one per line.
//!
//! Format:
//! * one connection per line, `FROM -> TO`, each side `instance.variable`;
//! * everything after `#` is a comment, blank lines are ignored;
//! * array shorthand: `a.y -> b.u` connects every element
//!   `y[i]` of the left side to the element of the same rank on the right
//!   side (elements sorted by index); the two arrays must have the same size.
//!
//! The instance name is everything before the first `.`; the variable name is the
//! rest (it may itself contain dots).

use std::collections::BTreeMap;
use std::fmt;
use std::path::Path;

use super::error::{Error, Result};

/// A variable of an instance: `instance.var`.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarRef {
    pub instance: String,
    pub var: String,
}

impl VarRef {
    pub fn new(instance: impl Into<String>, var: impl Into<String>) -> Self {
        VarRef {
            instance: instance.into(),
            var: var.into(),
        }
    }

    /// Parse `instance.var`; `None` when there is no `.` or a side is empty.
    pub fn parse(s: &str) -> Option<VarRef> {
        let s = s.trim();
        let (instance, var) = s.split_once('.')?;
        let (instance, var) = (instance.trim(), var.trim());
        if instance.is_empty() || var.is_empty() || instance.contains(char::is_whitespace) {
            return None;
        }
        Some(VarRef::new(instance, var))
    }
}

impl fmt::Display for VarRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}.{}", self.instance, self.var)
    }
}

/// An output-to-input connection (possibly an array shorthand before expansion).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Connection {
    pub from: VarRef,
    pub to: VarRef,
}

impl Connection {
    pub fn new(from: VarRef, to: VarRef) -> Self {
        Connection { from, to }
    }
}

impl fmt::Display for Connection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} -> {}", self.from, self.to)
    }
}

/// Parse a connection list. `source` names the text in error messages (a file name).
pub fn parse_connections(text: &str, source: &str) -> Result<Vec<Connection>> {
    let mut out = Vec::new();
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
        let (lhs, rhs) = line.split_once("->").ok_or_else(|| {
            err(format!(
                "expected 'instance.var -> instance.var', got '{line}'"
            ))
        })?;
        if rhs.contains("->") {
            return Err(err(format!("more than one '->' in '{line}'")));
        }
        let from = VarRef::parse(lhs)
            .ok_or_else(|| err(format!("'{}' is not of the form instance.var", lhs.trim())))?;
        let to = VarRef::parse(rhs)
            .ok_or_else(|| err(format!("'{}' is not of the form instance.var", rhs.trim())))?;
        out.push(Connection { from, to });
    }
    Ok(out)
}

/// Read and parse a connection list file.
pub fn load_connections(path: impl AsRef<Path>) -> Result<Vec<Connection>> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    parse_connections(&text, &path.display().to_string())
}

pub(crate) fn strip_comment(line: &str) -> &str {
    match line.find('#') {
        Some(i) => &line[..i],
        None => line,
    }
}

/// Split `name[1,2]` into (`name`, \[1, 2\]); `None` for a name without a trailing index.
pub fn split_index(name: &str) -> Option<(&str, Vec<i64>)> {
    let open = name.rfind('[')?;
    let inner = name.strip_suffix(']')?.get(open + 1..)?;
    let idx = inner
        .split(',')
        .map(|p| p.trim().parse::<i64>().ok())
        .collect::<Option<Vec<_>>>()?;
    Some((&name[..open], idx))
}

/// The elements `base[i]` (any number of indices) among `names`, sorted by index.
pub fn array_elements<'a>(names: &'a [String], base: &str) -> Vec<&'a str> {
    let mut elems: Vec<(Vec<i64>, &str)> = names
        .iter()
        .filter_map(|n| match split_index(n) {
            Some((b, idx)) if b == base => Some((idx, n.as_str())),
            _ => None,
        })
        .collect();
    elems.sort();
    elems.into_iter().map(|(_, n)| n).collect()
}

/// Resolve one side of a shorthand: exact variable name, or array elements.
fn expand_side(vars: &BTreeMap<String, Vec<String>>, r: &VarRef) -> Result<Vec<String>> {
    let names = vars
        .get(&r.instance)
        .ok_or_else(|| Error::UnknownInstance {
            name: r.instance.clone(),
            known: vars.keys().cloned().collect::<Vec<_>>().join(", "),
        })?;
    if names.iter().any(|n| n == &r.var) {
        return Ok(vec![r.var.clone()]);
    }
    let elems = array_elements(names, &r.var);
    if elems.is_empty() {
        return Err(Error::UnknownVariable {
            instance: r.instance.clone(),
            var: r.var.clone(),
        });
    }
    Ok(elems.into_iter().map(str::to_owned).collect())
}

/// Expand array shorthands element-wise and check that every name exists.
///
/// `vars` maps each instance name to the names of its variables.
pub fn expand_connections(
    conns: &[Connection],
    vars: &BTreeMap<String, Vec<String>>,
) -> Result<Vec<Connection>> {
    let mut out = Vec::new();
    for c in conns {
        let from = expand_side(vars, &c.from)?;
        let to = expand_side(vars, &c.to)?;
        if from.len() != to.len() {
            return Err(Error::ArraySizeMismatch {
                from: c.from.to_string(),
                n_from: from.len(),
                to: c.to.to_string(),
                n_to: to.len(),
            });
        }
        for (f, t) in from.into_iter().zip(to) {
            out.push(Connection::new(
                VarRef::new(&c.from.instance, f),
                VarRef::new(&c.to.instance, t),
            ));
        }
    }
    Ok(out)
}

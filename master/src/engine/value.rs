//! Scalar variable types and values.

use std::fmt;

/// The FMI 2.0 types the master exchanges.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarKind {
    Real,
    Integer,
    Boolean,
}

impl VarKind {
    pub fn name(self) -> &'static str {
        match self {
            VarKind::Real => "Real",
            VarKind::Integer => "Integer",
            VarKind::Boolean => "Boolean",
        }
    }
}

impl fmt::Display for VarKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A typed scalar value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Value {
    /// Parse `text` as a value of the declared type `kind`.
    ///
    /// Booleans accept `true`/`false` (and `1`/`0`); integers must be exact i32
    /// literals; reals accept anything `f64::from_str` does.
    pub fn parse_as(kind: VarKind, text: &str) -> Result<Value, String> {
        let t = text.trim();
        match kind {
            VarKind::Real => t
                .parse::<f64>()
                .map(Value::Real)
                .map_err(|_| format!("'{t}' is not a real number")),
            VarKind::Integer => t
                .parse::<i32>()
                .map(Value::Integer)
                .map_err(|_| format!("'{t}' is not an integer")),
            VarKind::Boolean => match t {
                "true" | "1" => Ok(Value::Boolean(true)),
                "false" | "0" => Ok(Value::Boolean(false)),
                _ => Err(format!("'{t}' is not a boolean (true/false)")),
            },
        }
    }

    pub fn kind(&self) -> VarKind {
        match self {
            Value::Real(_) => VarKind::Real,
            Value::Integer(_) => VarKind::Integer,
            Value::Boolean(_) => VarKind::Boolean,
        }
    }

    /// Convert to the declared type `kind` where this is lossless
    /// (Integer -> Real, exact integral Real -> Integer).
    pub fn coerce(self, kind: VarKind) -> Result<Value, String> {
        match (self, kind) {
            (v, k) if v.kind() == k => Ok(v),
            (Value::Integer(i), VarKind::Real) => Ok(Value::Real(f64::from(i))),
            (Value::Real(x), VarKind::Integer)
                if x.fract() == 0.0 && x >= f64::from(i32::MIN) && x <= f64::from(i32::MAX) =>
            {
                Ok(Value::Integer(x as i32))
            }
            (v, k) => Err(format!(
                "a {} value cannot be given to a {k} variable",
                v.kind()
            )),
        }
    }

    /// The value as f64 (booleans as 0/1), as recorded.
    pub fn as_f64(&self) -> f64 {
        match *self {
            Value::Real(x) => x,
            Value::Integer(i) => f64::from(i),
            Value::Boolean(b) => f64::from(u8::from(b)),
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{x}"),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Boolean(b) => write!(f, "{b}"),
        }
    }
}

impl From<f64> for Value {
    fn from(x: f64) -> Self {
        Value::Real(x)
    }
}

impl From<i32> for Value {
    fn from(i: i32) -> Self {
        Value::Integer(i)
    }
}

impl From<bool> for Value {
    fn from(b: bool) -> Self {
        Value::Boolean(b)
    }
}

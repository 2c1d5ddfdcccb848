//! Error type of the co-simulation master.

use std::path::PathBuf;

/// Result alias used throughout the crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Everything that can go wrong while setting up or running a co-simulation.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The FMU file could not be loaded (unzipped, parsed, shared library opened).
    #[error("cannot load FMU '{instance}' from {path}: {source}")]
    Load {
        instance: String,
        path: PathBuf,
        #[source]
        source: fmi::Error,
    },

    /// `fmi2Instantiate` failed or the FMU is not a co-simulation FMU.
    #[error("cannot instantiate FMU '{instance}': {source}")]
    Instantiate {
        instance: String,
        #[source]
        source: fmi::Error,
    },

    /// An FMI call returned fmi2Discard, fmi2Error or fmi2Fatal.
    #[error("{instance}: {call} returned fmi2{status} at t = {time}")]
    Fmi {
        instance: String,
        call: &'static str,
        status: String,
        time: f64,
    },

    #[error("an FMU instance named '{0}' already exists")]
    DuplicateInstance(String),

    #[error("unknown FMU instance '{name}' (known: {known})")]
    UnknownInstance { name: String, known: String },

    #[error("instance '{instance}' has no variable named '{var}'")]
    UnknownVariable { instance: String, var: String },

    #[error("{instance}.{var} has type {found}, which is not supported here (only Real, Integer, Boolean)")]
    UnsupportedType {
        instance: String,
        var: String,
        found: String,
    },

    #[error("cannot connect {from} ({from_type}) to {to} ({to_type}): types differ")]
    TypeMismatch {
        from: String,
        from_type: &'static str,
        to: String,
        to_type: &'static str,
    },

    #[error("cannot connect {from} to {to}: {what}")]
    Causality {
        from: String,
        to: String,
        what: String,
    },

    #[error("input {to} is connected twice (from {first} and from {second})")]
    InputConnectedTwice {
        to: String,
        first: String,
        second: String,
    },

    #[error(
        "cannot connect array {from} ({n_from} elements) to {to} ({n_to} elements): sizes differ"
    )]
    ArraySizeMismatch {
        from: String,
        n_from: usize,
        to: String,
        n_to: usize,
    },

    #[error("algebraic loop through direct-feedthrough connections: {}", .cycle.join(" -> "))]
    AlgebraicLoop { cycle: Vec<String> },

    #[error("{file}:{line}: {msg}")]
    Parse {
        file: String,
        line: usize,
        msg: String,
    },

    #[error("cannot set {instance}.{var} to '{value}': {msg}")]
    BadValue {
        instance: String,
        var: String,
        value: String,
        msg: String,
    },

    #[error("{0}")]
    InvalidState(String),

    #[error("{0}")]
    InvalidArgument(String),

    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },

    /// A scenario run stopped by `error` at t = `time` \[s\], with the rows
    /// it recorded until then, so that what the run produced is not lost.
    /// Displays as `error` itself.
    #[error("{error}")]
    Stopped {
        error: Box<Error>,
        time: f64,
        /// The rows kept in memory (empty when they were streamed).
        recorded: Box<super::recorder::Recorder>,
        /// The CSV file the rows were streamed to, and how many, if they were.
        csv: Option<(PathBuf, usize)>,
    },
}

impl Error {
    pub(crate) fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }
}

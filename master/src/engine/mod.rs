//! The generic co-simulation engine: any set of FMI 2.0 Co-Simulation FMUs,
//! joined by a connection list, stepped at a fixed communication step with a
//! [`Coupling`] scheme, recorded. It knows no model by name: what is
//! connected, set and recorded comes from its caller (files or code).
//!
//! - [`instance`]: loading and instantiating one FMU, its calls;
//! - [`model`]: what the engine reads from a model description;
//! - [`connections`], [`preset`]: the connection-list and start-value files;
//! - [`schedule`](mod@schedule), [`exchange`]: the exchange order and plan of a coupling;
//! - [`system`], [`start`], [`record`]: the [`System`] that runs it all;
//! - [`recorder`]: the recorded series and their CSV.

pub mod connections;
pub mod error;
pub mod exchange;
pub mod instance;
pub mod model;
pub mod preset;
pub mod record;
pub mod recorder;
pub mod schedule;
pub mod start;
pub mod system;
pub mod value;

pub use connections::{
    expand_connections, load_connections, parse_connections, Connection, VarRef,
};
pub use error::{Error, Result};
pub use exchange::Coupling;
pub use instance::FmuOptions;
pub use model::{Causality, VariableInfo};
pub use preset::{parse_assignment, Preset, PresetEntry};
pub use recorder::{format_f64, ColumnStats, CsvStream, Recorder};
pub use schedule::{schedule, Feedthrough, Link};
pub use system::{StepInfo, System};
pub use value::{Value, VarKind};

//! `cogiro_cosim`: a fixed-step FMI 2.0 co-simulation master.
//!
//! Build a [`System`] of FMU instances, connect outputs to inputs by name, set
//! start values (directly or from [`Preset`] files), then [`System::run`].
//!
//! # Coupling scheme
//! At each communication point `t_k` the outputs are exchanged in dependency
//! order (Gauss-Seidel ordering of the exchange): first the outputs that do not
//! depend on any connected input at the same instant (no direct feedthrough,
//! e.g. the plant's pose), then, level by level, the outputs with direct
//! feedthrough from inputs already set (the controller's torque). Then every FMU
//! does `fmi2DoStep(t_k, h)` from the same `t_k`, so no FMU sees values from the
//! future. Feedthrough comes from `ModelStructure/Outputs/Unknown@dependencies`;
//! a cycle of feedthrough connections (algebraic loop) is refused.
//!
//! ```no_run
//! use cogiro_cosim::{System, cogiro_connections};
//! let mut sys = System::new();
//! sys.add_fmu("plant", "build/fmus/cogiro_plant.fmu")?;
//! sys.add_fmu("controller", "build/fmus/cogiro_controller.fmu")?;
//! sys.add_connections(&cogiro_connections())?;
//! sys.run(1.0, 1e-3, |_, _| Ok(()))?;
//! let pose1 = sys.recorder().column("plant.pose[1]");
//! # Ok::<(), cogiro_cosim::Error>(())
//! ```

pub mod connections;
pub mod error;
pub mod model;
pub mod preset;
pub mod recorder;
pub mod scenario;
pub mod schedule;
pub mod summary;
pub mod system;
pub mod value;

pub use connections::{
    cogiro_connections, expand_connections, load_connections, parse_connections, Connection,
    VarRef, COGIRO_CONNECTIONS,
};
pub use error::{Error, Result};
pub use model::{Causality, VariableInfo};
pub use preset::{parse_assignment, Preset, PresetEntry};
pub use recorder::{format_f64, ColumnStats, CsvStream, Recorder};
pub use scenario::{Case, GainPreset, RunResult, Scenario};
pub use schedule::{schedule, Feedthrough, Link};
pub use summary::{LoadChange, RunInfo, Summary};
pub use system::{FmuOptions, StepInfo, System};
pub use value::{Value, VarKind};

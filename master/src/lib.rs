//! `cogiro_cosim`: a fixed-step FMI 2.0 co-simulation master, in two parts:
//!
//! - [`engine`]: the generic engine (any set of FMUs, a connection list, a
//!   coupling scheme, recording); it knows no CoGiRo name;
//! - [`cogiro`]: the CoGiRo application (its connections, the paper's
//!   scenarios, their summaries, the `cosim` command line).
//!
//! Build a [`System`] of FMU instances, connect outputs to inputs by name, set
//! start values (directly or from [`Preset`] files), choose a [`Coupling`],
//! then [`System::run`]. The coupling schemes and the time arithmetic are
//! explained in master/README.md.
//!
//! ```no_run
//! use cogiro_cosim::{cogiro, System};
//! let mut sys = System::new();
//! sys.add_fmu("plant", "build/fmus/cogiro_plant.fmu")?;
//! sys.add_fmu("controller", "build/fmus/cogiro_controller.fmu")?;
//! sys.add_connections(&cogiro::connections())?;
//! sys.run(1.0, 1e-3, |_, _| Ok(()))?;
//! let pose1 = sys.recorder().column("plant.pose[1]");
//! # Ok::<(), cogiro_cosim::Error>(())
//! ```

pub mod cogiro;
pub mod engine;

pub use engine::{
    expand_connections, format_f64, load_connections, parse_assignment, parse_connections,
    Causality, ColumnStats, Connection, Coupling, CsvStream, Error, FmuOptions, Preset,
    PresetEntry, Recorder, Result, StepInfo, System, Value, VarKind, VarRef, VariableInfo,
};

//! What an FMU crate implements: [`CoSimModel`], plus its [`ModelInfo`].

use std::fmt;

use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::log::{Category, Log};
use crate::values::Values;
use crate::variables::VariableTable;

/// `<DefaultExperiment>`.
#[derive(Clone, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
    pub tolerance: Option<f64>,
}

/// `<BaseUnit>` exponents (and factor/offset) of a unit.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
    pub factor: f64,
    pub offset: f64,
}

impl Default for BaseUnit {
    fn default() -> Self {
        BaseUnit {
            kg: 0,
            m: 0,
            s: 0,
            a: 0,
            k: 0,
            mol: 0,
            cd: 0,
            rad: 0,
            factor: 1.0,
            offset: 0.0,
        }
    }
}

/// `<DisplayUnit>`: value_in_display_unit = factor * value + offset.
#[derive(Clone, Debug, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// `<Unit>` of `<UnitDefinitions>`.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitDefinition {
    pub name: &'static str,
    pub base_unit: BaseUnit,
    pub display_units: Vec<DisplayUnit>,
}

impl UnitDefinition {
    pub fn new(name: &'static str, base_unit: BaseUnit) -> UnitDefinition {
        UnitDefinition {
            name,
            base_unit,
            display_units: Vec::new(),
        }
    }
    /// Add a display unit (`display = factor * value + offset`).
    pub fn with_display(mut self, name: &'static str, factor: f64, offset: f64) -> UnitDefinition {
        self.display_units.push(DisplayUnit {
            name,
            factor,
            offset,
        });
        self
    }
}

/// The model-level facts written to `modelDescription.xml` and checked at
/// `fmi2Instantiate` (the GUID).
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInfo {
    /// C identifier; the binary is `binaries/linux64/<model_identifier>.so`.
    pub model_identifier: &'static str,
    pub model_name: String,
    /// Must change whenever the variable table changes.
    pub guid: String,
    pub description: String,
    pub author: String,
    pub version: String,
    pub copyright: Option<String>,
    pub license: Option<String>,
    pub generation_tool: String,
    /// Fixed xs:dateTime (e.g. `2026-01-01T00:00:00Z`) so the XML is reproducible.
    pub generation_date_and_time: String,
    pub default_experiment: Option<DefaultExperiment>,
    pub unit_definitions: Vec<UnitDefinition>,
}

/// Why the model refused (initialization, a step, an output calculation, a tunable change).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelError {
    pub message: String,
    /// `fmi2Fatal` instead of `fmi2Error`: the model cannot be trusted any more.
    pub fatal: bool,
}

impl ModelError {
    pub fn new(message: impl Into<String>) -> ModelError {
        ModelError {
            message: message.into(),
            fatal: false,
        }
    }
    /// A variable has a value the model cannot work with.
    pub fn bad_value(name: &str, value: impl fmt::Display, why: &str) -> ModelError {
        ModelError::new(format!("{name} = {value}: {why}"))
    }
    pub fn fatal(message: impl Into<String>) -> ModelError {
        ModelError {
            message: message.into(),
            fatal: true,
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ModelError {}

/// What a completed call of [`CoSimModel::do_step`] reports.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StepOutcome {
    /// `fmi2OK`.
    Ok,
    /// The step was done but something is dubious (`fmi2Warning`, message logged).
    Warning(String),
    /// The step could not be done (`fmi2Discard`): the layer restores the
    /// state from before the step, the instance goes to stepFailed and
    /// `fmi2LastSuccessfulTime` is the step's start.
    Discard(String),
}

/// Lets the model log through the importer's callback, filtered by
/// `loggingOn` and `fmi2SetDebugLogging`.
pub struct Logger<'a> {
    pub(crate) log: &'a Log,
}

impl Logger<'_> {
    /// An event (category `logEvents`, status OK).
    pub fn event(&mut self, message: &str) {
        self.log.emit(Category::Events, message);
    }
    /// A warning (category `logStatusWarning`).
    pub fn warning(&mut self, message: &str) {
        self.log.emit(Category::Warning, message);
    }
    /// A debug message (category `logAll`, status OK).
    pub fn debug(&mut self, message: &str) {
        self.log.emit(Category::All, message);
    }
    /// Whether `logEvents` is switched on (to skip formatting costly messages).
    pub fn events_enabled(&self) -> bool {
        self.log.enabled(Category::Events)
    }
    /// Whether `logAll` is switched on.
    pub fn debug_enabled(&self) -> bool {
        self.log.enabled(Category::All)
    }
}

/// A co-simulation model: safe Rust, no pointers. The FFI layer owns the
/// values, the time and the state machine; the model owns its state.
///
/// `Clone` is used to snapshot the model before a step (so that a Discard
/// or Error leaves it unchanged) and for `fmi2GetFMUstate`; serde for
/// `fmi2SerializeFMUstate` (bit-exact for `f64`).
pub trait CoSimModel: Sized + Clone + Send + Serialize + DeserializeOwned + 'static {
    /// Model-level facts (identifier, GUID, units, default experiment).
    fn info() -> ModelInfo;

    /// The variable table. Called once per instance (at `fmi2Instantiate`)
    /// and by the XML writer; keep it a pure function of nothing (or a
    /// `OnceLock` of an immutable table).
    fn variables() -> VariableTable;

    /// Build the model from the parameter and start values at
    /// `fmi2ExitInitializationMode` (and provisionally for a get in
    /// initialization mode), or say which variable is wrong.
    fn initialize(values: &Values, start_time: f64) -> Result<Self, ModelError>;

    /// Write all outputs (and calculated parameters) for the current time
    /// from the model state and the current inputs. Called after
    /// `initialize`, after every step, and lazily before a get when inputs
    /// or tunable parameters were set since the last calculation.
    fn calculate_outputs(
        &mut self,
        values: &mut Values,
        log: &mut Logger,
    ) -> Result<(), ModelError>;

    /// Write only the outputs declared without direct feedthrough
    /// ([`crate::Var::no_feedthrough`]), which depend on the state alone.
    /// Called instead of [`CoSimModel::calculate_outputs`] when a get asks
    /// for nothing else (a master reads a plant's state before it sets the
    /// new inputs; the feedthrough outputs are calculated later, once, for
    /// those inputs). Return `Ok(false)` (the default) to have the layer call
    /// `calculate_outputs` instead.
    fn calculate_state_outputs(
        &mut self,
        values: &mut Values,
        log: &mut Logger,
    ) -> Result<bool, ModelError> {
        let _ = (values, log);
        Ok(false)
    }

    /// Write only the outputs with direct feedthrough. Called instead of
    /// [`CoSimModel::calculate_outputs`] when the others are current: written
    /// for the present state by either calculation, with only inputs set
    /// since (a master reads a plant's state, then sets its new inputs).
    /// Return `Ok(false)` (the default) to have the layer call
    /// `calculate_outputs` instead.
    fn calculate_feedthrough_outputs(
        &mut self,
        values: &mut Values,
        log: &mut Logger,
    ) -> Result<bool, ModelError> {
        let _ = (values, log);
        Ok(false)
    }

    /// Write the outputs declared [`crate::Var::on_request`], which no other
    /// calculation writes: called before a get that asks for one of them,
    /// once per state (after each step, initialization, a tunable parameter
    /// set or a restored FMU state), and at `fmi2Terminate`. The default
    /// writes nothing, for models without such outputs.
    fn calculate_requested_outputs(
        &mut self,
        values: &mut Values,
        log: &mut Logger,
    ) -> Result<(), ModelError> {
        let _ = (values, log);
        Ok(())
    }

    /// True when [`CoSimModel::do_step`] leaves the model and `values`
    /// unchanged whenever it returns `Discard` or `Err`. The layer then steps
    /// in place instead of on copies, which saves two clones per step.
    const TRANSACTIONAL_STEP: bool = false;

    /// Advance from `t` to `t + h` with the inputs in `values`. The outputs
    /// are computed afterwards, lazily, by [`CoSimModel::calculate_outputs`]
    /// before the next get (so that a master which sets new inputs first
    /// pays for one output calculation per step, not two).
    fn do_step(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        log: &mut Logger,
    ) -> Result<StepOutcome, ModelError>;

    /// A tunable parameter was set in stepComplete; `values` holds the new
    /// value(s). Accept (and update derived state) or refuse; on refusal the
    /// layer restores the old values and the old model.
    fn tunable_changed(&mut self, values: &Values) -> Result<(), ModelError> {
        let _ = values;
        Ok(())
    }
}

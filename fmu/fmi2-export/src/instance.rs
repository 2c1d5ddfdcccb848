//! One FMU instance in safe Rust: state machine, value dispatch, lazy output
//! calculation, stepping and FMU state. The FFI functions only check
//! pointers, turn them into slices and call the methods here.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::fmustate;
use crate::log::{Category, Log};
use crate::model::{CoSimModel, Logger, ModelError, ModelInfo, StepOutcome};
use crate::state::{Call, ModelState};
use crate::types::{fmi2LastSuccessfulTime, fmi2Status, fmi2StatusKind, fmi2Terminated};
use crate::values::Values;
use crate::variables::{VarType, Variable, VariableTable};

use fmi2Status::{fmi2Discard as DISCARD, fmi2Error as ERROR, fmi2Fatal as FATAL, fmi2OK as OK};

/// Everything that an FMU state (`fmi2GetFMUstate`) captures.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(bound = "M: CoSimModel")]
pub(crate) struct Core<M> {
    pub state: ModelState,
    pub values: Values,
    /// `Some` from `fmi2ExitInitializationMode` on.
    pub model: Option<M>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// The time of the FMU: the next expected communication point.
    pub time: f64,
    pub last_successful_time: f64,
    /// Inputs or parameters were set since the outputs were last calculated.
    pub dirty: bool,
    /// While `dirty`: the outputs without direct feedthrough are current
    /// anyway (only inputs were set since, or the model wrote them through
    /// [`CoSimModel::calculate_state_outputs`]).
    pub state_outputs_current: bool,
    /// The outputs calculated on request ([`crate::Var::on_request`]) are
    /// those of the present state.
    pub requested_current: bool,
}

impl<M: CoSimModel> Core<M> {
    fn fresh(values: Values) -> Core<M> {
        Core {
            state: ModelState::Instantiated,
            values,
            model: None,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            last_successful_time: 0.0,
            dirty: true,
            state_outputs_current: false,
            requested_current: false,
        }
    }
}

pub(crate) struct Instance<M: CoSimModel> {
    pub log: Log,
    pub info: ModelInfo,
    pub table: Arc<VariableTable>,
    start_values: Values,
    pub core: Core<M>,
}

/// A status plus, for `Err`, the reason already logged.
pub(crate) type Res<T> = Result<T, fmi2Status>;

fn describe(v: &Variable) -> String {
    format!("variable '{}' (vr {})", v.name, v.value_reference)
}

/// What a get or set needs to know of one FMI variable type: its calls,
/// its vector in the store and the conversion between the stored value and
/// the importer's (`fmi2Boolean` is an `int`).
trait Kind {
    const TY: VarType;
    const GET: Call;
    const SET: Call;
    /// The importer's type.
    type Fmi: Copy + Default + std::fmt::Display;
    /// The store's type.
    type Stored: Copy;
    fn store(values: &Values) -> &[Self::Stored];
    fn store_mut(values: &mut Values) -> &mut [Self::Stored];
    fn to_fmi(x: Self::Stored) -> Self::Fmi;
    fn from_fmi(x: Self::Fmi) -> Self::Stored;
    /// Whether a value may be handed to the importer.
    fn gettable(_: Self::Fmi) -> bool {
        true
    }
    /// Whether the importer may set a value.
    fn settable(_: Self::Fmi) -> bool {
        true
    }
}

struct RealKind;
struct IntegerKind;
struct BooleanKind;

impl Kind for RealKind {
    const TY: VarType = VarType::Real;
    const GET: Call = Call::GetReal;
    const SET: Call = Call::SetReal;
    type Fmi = f64;
    type Stored = f64;
    fn store(values: &Values) -> &[f64] {
        &values.reals
    }
    fn store_mut(values: &mut Values) -> &mut [f64] {
        &mut values.reals
    }
    fn to_fmi(x: f64) -> f64 {
        x
    }
    fn from_fmi(x: f64) -> f64 {
        x
    }
    /// A NaN or infinity never reaches the importer.
    fn gettable(x: f64) -> bool {
        x.is_finite()
    }
    fn settable(x: f64) -> bool {
        x.is_finite()
    }
}

impl Kind for IntegerKind {
    const TY: VarType = VarType::Integer;
    const GET: Call = Call::GetInteger;
    const SET: Call = Call::SetInteger;
    type Fmi = i32;
    type Stored = i32;
    fn store(values: &Values) -> &[i32] {
        &values.integers
    }
    fn store_mut(values: &mut Values) -> &mut [i32] {
        &mut values.integers
    }
    fn to_fmi(x: i32) -> i32 {
        x
    }
    fn from_fmi(x: i32) -> i32 {
        x
    }
}

impl Kind for BooleanKind {
    const TY: VarType = VarType::Boolean;
    const GET: Call = Call::GetBoolean;
    const SET: Call = Call::SetBoolean;
    type Fmi = i32;
    type Stored = bool;
    fn store(values: &Values) -> &[bool] {
        &values.booleans
    }
    fn store_mut(values: &mut Values) -> &mut [bool] {
        &mut values.booleans
    }
    fn to_fmi(x: bool) -> i32 {
        i32::from(x)
    }
    fn from_fmi(x: i32) -> bool {
        x != 0
    }
}

impl<M: CoSimModel> Instance<M> {
    pub fn new(info: ModelInfo, table: VariableTable, log: Log) -> Instance<M> {
        let start_values = Values::from_table(&table);
        Instance {
            log,
            info,
            table: Arc::new(table),
            core: Core::fresh(start_values.clone()),
            start_values,
        }
    }

    /// Log an error and return `fmi2Error`: an illegal call, a bad argument
    /// (NULL pointer, unknown value reference, wrong type, a variable not
    /// settable in this state, a wrong communication point) or a model that
    /// cannot compute. Nothing is written; [`Instance::settle`] then puts
    /// the instance in the error state.
    pub fn fail(&self, message: &str) -> fmi2Status {
        self.log.error(message);
        ERROR
    }

    /// Log (category `logStatusDiscard`) and return `fmi2Discard`: a set
    /// whose value is outside its validity range (FMI 2.0 section 2.1.3,
    /// fmi2Discard for fmi2SetXXX: "fmi2SetXXX functions could check whether
    /// the input arguments are in their validity range. If not, these
    /// functions could return with fmi2Discard"). Nothing is written and the
    /// state is kept: the master may set a valid value.
    fn discard(&self, message: &str) -> fmi2Status {
        self.log.emit(Category::Discard, message);
        DISCARD
    }

    /// The state machine's answer to the status a call returns
    /// ([`ModelState::after`]): after `fmi2Error` the instance is in the
    /// error state, after `fmi2Fatal` in the fatal one. Every instance
    /// function of the FFI passes its status through here.
    pub fn settle(&mut self, status: fmi2Status) -> fmi2Status {
        self.core.state = self.core.state.after(status);
        status
    }

    /// The model refused: log, enter the error (or fatal) state.
    fn model_failed(&mut self, call: Call, e: &ModelError) -> fmi2Status {
        if e.fatal {
            self.log
                .emit(Category::Fatal, &format!("{}: {}", call.name(), e.message));
            self.core.state = ModelState::Fatal;
            FATAL
        } else {
            self.log.error(&format!("{}: {}", call.name(), e.message));
            self.core.state = ModelState::Error;
            ERROR
        }
    }

    /// A panic was caught in a call on this instance.
    pub fn panicked(&mut self, function: &str, message: &str) -> fmi2Status {
        self.core.state = self.core.state.after(ERROR);
        self.log
            .error(&format!("{function}: internal error (panic): {message}"));
        ERROR
    }

    /// The mask check.
    pub fn check(&self, call: Call) -> Res<()> {
        if call.allowed_in(self.core.state) {
            Ok(())
        } else {
            Err(self.fail(&format!(
                "{}: illegal call sequence (instance is in state {:?})",
                call.name(),
                self.core.state
            )))
        }
    }

    pub fn not_supported(&self, call: Call, what: &str) -> fmi2Status {
        if let Err(s) = self.check(call) {
            return s;
        }
        self.fail(&format!("{}: not supported ({what})", call.name()))
    }

    // ---------------------------------------------------------------- lifecycle

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> fmi2Status {
        if let Err(s) = self.check(Call::SetDebugLogging) {
            return s;
        }
        if categories.is_empty() {
            self.log.set_all(on);
            return OK;
        }
        let mut status = OK;
        for name in categories {
            match Category::from_name(name) {
                Some(c) => self.log.set(c, on),
                None => {
                    self.log.sink.emit(
                        fmi2Status::fmi2Warning,
                        Category::Warning.name(),
                        &format!("fmi2SetDebugLogging: unknown log category '{name}' ignored"),
                    );
                    status = fmi2Status::fmi2Warning;
                }
            }
        }
        status
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> fmi2Status {
        if let Err(s) = self.check(Call::SetupExperiment) {
            return s;
        }
        if !start.is_finite() {
            return self.fail(&format!(
                "fmi2SetupExperiment: startTime {start} is not finite"
            ));
        }
        if let Some(stop) = stop {
            if stop.is_nan() {
                return self.fail("fmi2SetupExperiment: stopTime NaN is not a number");
            }
            if stop < start {
                return self.fail(&format!(
                    "fmi2SetupExperiment: stopTime {stop} is before startTime {start}"
                ));
            }
        }
        self.core.start_time = start;
        self.core.stop_time = stop;
        self.core.time = start;
        self.core.last_successful_time = start;
        OK
    }

    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        if let Err(s) = self.check(Call::EnterInitializationMode) {
            return s;
        }
        self.core.state = ModelState::InitializationMode;
        self.core.dirty = true;
        self.core.state_outputs_current = false;
        self.core.requested_current = false;
        OK
    }

    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        if let Err(s) = self.check(Call::ExitInitializationMode) {
            return s;
        }
        let mut values = self.core.values.clone();
        let mut logger = Logger { log: &self.log };
        let built = M::initialize(&values, self.core.start_time)
            .and_then(|mut m| m.calculate_outputs(&mut values, &mut logger).map(|()| m));
        match built {
            Ok(model) => {
                self.core.model = Some(model);
                self.core.values = values;
                self.core.dirty = false;
                self.core.state_outputs_current = true;
                self.core.requested_current = false;
                self.core.state = ModelState::StepComplete;
                OK
            }
            Err(e) => self.model_failed(Call::ExitInitializationMode, &e),
        }
    }

    pub fn terminate(&mut self) -> fmi2Status {
        if let Err(s) = self.check(Call::Terminate) {
            return s;
        }
        // Outputs are computed lazily: bring them up to date while the model
        // can still compute, since after this call the last values stand.
        if let Err(s) = self.refresh(Call::Terminate) {
            return s;
        }
        if let Err(s) = self.refresh_requested(Call::Terminate) {
            return s;
        }
        self.core.state = ModelState::Terminated;
        OK
    }

    /// Back to the state right after `fmi2Instantiate`: start values, no
    /// model, time 0 (the log settings are kept).
    pub fn reset(&mut self) -> fmi2Status {
        if let Err(s) = self.check(Call::Reset) {
            return s;
        }
        self.core = Core::fresh(self.start_values.clone());
        OK
    }

    // ---------------------------------------------------------------- get / set

    fn variable(&self, call: Call, vr: u32, ty: VarType) -> Res<&Variable> {
        match self.table.get(vr) {
            None => Err(self.fail(&format!("{}: unknown value reference {vr}", call.name()))),
            Some(v) if v.ty != ty => Err(self.fail(&format!(
                "{}: {} is {}, not {ty}",
                call.name(),
                describe(v),
                v.ty
            ))),
            Some(v) => Ok(v),
        }
    }

    /// Bring outputs up to date before a get (lazy calculation).
    fn refresh(&mut self, call: Call) -> Res<()> {
        if !self.core.dirty {
            return Ok(());
        }
        match self.core.state {
            ModelState::InitializationMode => {
                // Provisional model from the current values; nothing is kept
                // but the outputs it computes.
                let mut values = self.core.values.clone();
                let mut logger = Logger { log: &self.log };
                let r = M::initialize(&values, self.core.start_time)
                    .and_then(|mut m| m.calculate_outputs(&mut values, &mut logger));
                match r {
                    Ok(()) => {
                        self.core.values = values;
                        self.core.dirty = false;
                        Ok(())
                    }
                    Err(e) if e.fatal => Err(self.model_failed(call, &e)),
                    Err(e) => Err(self.fail(&format!(
                        "{}: cannot compute values in initialization mode: {}",
                        call.name(),
                        e.message
                    ))),
                }
            }
            ModelState::StepComplete => {
                let Some(model) = self.core.model.as_mut() else {
                    return Err(self.fail(&format!("{}: internal error: no model", call.name())));
                };
                let mut logger = Logger { log: &self.log };
                let values = &mut self.core.values;
                // The outputs without feedthrough current: only the others.
                let calculated = match self.core.state_outputs_current {
                    true => model.calculate_feedthrough_outputs(values, &mut logger),
                    false => Ok(false),
                }
                .and_then(|done| match done {
                    true => Ok(()),
                    false => model.calculate_outputs(values, &mut logger),
                });
                match calculated {
                    Ok(()) => {
                        self.core.dirty = false;
                        self.core.state_outputs_current = true;
                        Ok(())
                    }
                    Err(e) => Err(self.model_failed(call, &e)),
                }
            }
            // stepFailed, terminated, error: the last valid values stand.
            _ => Ok(()),
        }
    }

    /// Brings the outputs calculated on request up to date (once per state):
    /// in initialization mode from a provisional model, as [`Self::refresh`];
    /// after a step (also a discarded one: the model is that of the last
    /// successful time); in the other states the last values stand.
    fn refresh_requested(&mut self, call: Call) -> Res<()> {
        if self.core.requested_current {
            return Ok(());
        }
        let mut logger = Logger { log: &self.log };
        let calculated = match self.core.state {
            ModelState::InitializationMode => {
                let values = &mut self.core.values;
                M::initialize(values, self.core.start_time)
                    .and_then(|mut m| m.calculate_requested_outputs(values, &mut logger))
            }
            ModelState::StepComplete | ModelState::StepFailed => match self.core.model.as_mut() {
                Some(model) => {
                    model.calculate_requested_outputs(&mut self.core.values, &mut logger)
                }
                None => {
                    return Err(self.fail(&format!("{}: internal error: no model", call.name())))
                }
            },
            _ => return Ok(()),
        };
        match calculated {
            Ok(()) => {
                self.core.requested_current = true;
                Ok(())
            }
            Err(e) if e.fatal => Err(self.model_failed(call, &e)),
            Err(e) => Err(self.fail(&format!(
                "{}: cannot compute the values asked for: {}",
                call.name(),
                e.message
            ))),
        }
    }

    /// Before a get: when the variables asked for are all outputs without
    /// direct feedthrough (`state_only`), only those need to be current (a
    /// master reads the plant's pose before it sets the new torques);
    /// otherwise everything.
    fn refresh_for(&mut self, call: Call, state_only: bool) -> Res<()> {
        if !self.core.dirty {
            return Ok(());
        }
        let state_only = state_only && self.core.state == ModelState::StepComplete;
        if !state_only {
            return self.refresh(call);
        }
        if self.core.state_outputs_current {
            return Ok(());
        }
        let Some(model) = self.core.model.as_mut() else {
            return Err(self.fail(&format!("{}: internal error: no model", call.name())));
        };
        let mut logger = Logger { log: &self.log };
        match model.calculate_state_outputs(&mut self.core.values, &mut logger) {
            Ok(true) => {
                self.core.state_outputs_current = true;
                Ok(())
            }
            // The model computes all its outputs at once.
            Ok(false) => self.refresh(call),
            Err(e) => Err(self.model_failed(call, &e)),
        }
    }

    /// The refusal of `vr`, which has no slot of type `ty`: unknown, of
    /// another type, or (never) missing from the store.
    fn slot_refusal(&self, call: Call, vr: u32, ty: VarType) -> fmi2Status {
        match self.variable(call, vr, ty) {
            Err(s) => s,
            Ok(_) => self.fail(&format!(
                "{}: internal error: vr {vr} has no {ty} slot",
                call.name()
            )),
        }
    }

    /// Checks every value reference (known, of kind `K`) and every value
    /// ([`Kind::gettable`]), then writes `out`: a refused get leaves the
    /// importer's buffer untouched, so that a NaN never reaches it.
    fn get<K: Kind>(&mut self, vrs: &[u32], out: &mut [K::Fmi]) -> fmi2Status {
        let (call, ty) = (K::GET, K::TY);
        if let Err(s) = self.check(call) {
            return s;
        }
        if vrs.is_empty() {
            return OK;
        }
        // One pass over the value references answers what the get needs to
        // know before it reads; an unknown one is refused before anything
        // is computed, and before an invalid value.
        let Some(survey) = self.core.values.survey(vrs, ty) else {
            let bad = vrs
                .iter()
                .copied()
                .find(|&vr| self.core.values.slot(vr).is_none_or(|slot| slot.ty != ty));
            return self.slot_refusal(call, bad.unwrap_or(vrs[0]), ty);
        };
        if let Err(s) = self.refresh_for(call, survey.state_only) {
            return s;
        }
        if survey.on_request && !self.core.requested_current {
            if let Err(s) = self.refresh_requested(call) {
                return s;
            }
        }
        let values = &self.core.values;
        let store = K::store(values);
        // Every value tested (no early exit): one straight pass. One array
        // is a slice copy; any other set of variables a gather.
        if let Some(first) = values.consecutive(vrs, ty) {
            let run = &store[first..first + vrs.len()];
            if run
                .iter()
                .fold(true, |ok, &x| ok & K::gettable(K::to_fmi(x)))
            {
                for (o, &x) in out.iter_mut().zip(run) {
                    *o = K::to_fmi(x);
                }
                return OK;
            }
        } else {
            // The survey found every vr, of this type: its slot indexes the store.
            let slots = &values.layout.slots;
            let value = |vr: u32| K::to_fmi(store[slots[vr as usize].index]);
            // Up to a buffer's length (a master's usual list), one pass
            // gathers and tests into the buffer, then one copy; a longer
            // list is tested, then gathered.
            const GATHERED: usize = 64;
            if vrs.len() <= GATHERED {
                let mut buffer = [K::Fmi::default(); GATHERED];
                let mut ok = true;
                for (b, &vr) in buffer.iter_mut().zip(vrs) {
                    let x = value(vr);
                    ok &= K::gettable(x);
                    *b = x;
                }
                if ok {
                    out.copy_from_slice(&buffer[..vrs.len()]);
                    return OK;
                }
            } else if vrs.iter().fold(true, |ok, &vr| ok & K::gettable(value(vr))) {
                for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
                    *o = value(vr);
                }
                return OK;
            }
        }
        // A value that is not gettable: refused, named, the buffer untouched.
        let invalid = vrs.iter().find_map(|&vr| {
            let x = values.slot(vr).map(|slot| K::to_fmi(store[slot.index]))?;
            (!K::gettable(x)).then_some((vr, x))
        });
        let Some((vr, x)) = invalid else {
            return self.fail(&format!(
                "{}: internal error: no invalid value",
                call.name()
            ));
        };
        let var = self.table.get(vr).map_or_else(String::new, describe);
        self.fail(&format!(
            "{}: {var} is {x}, not a finite number",
            call.name()
        ))
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        self.get::<RealKind>(vrs, out)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        self.get::<IntegerKind>(vrs, out)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        self.get::<BooleanKind>(vrs, out)
    }

    /// There are no String variables: any value reference is an error.
    pub fn strings(&self, call: Call, vrs: &[u32]) -> fmi2Status {
        if let Err(s) = self.check(call) {
            return s;
        }
        match vrs.first() {
            None => OK,
            Some(&vr) => match self.table.get(vr) {
                None => self.fail(&format!("{}: unknown value reference {vr}", call.name())),
                Some(v) => self.fail(&format!(
                    "{}: {} is {}, not String",
                    call.name(),
                    describe(v),
                    v.ty
                )),
            },
        }
    }

    /// Checks `vrs` and `vals` one by one for a set: `Ok(tunable)` (whether
    /// a parameter is among them), or the refusal, logged. The compact slot
    /// answers every question; the full table entry is only read to word a
    /// refusal.
    fn check_set<K: Kind>(&self, vrs: &[u32], vals: &[K::Fmi]) -> Res<bool> {
        let (call, ty, state) = (K::SET, K::TY, self.core.state);
        // The usual call: every check passes, in two straight passes.
        if let Some(tunable) = self.core.values.survey_set(vrs, ty, state) {
            if vals.iter().fold(true, |ok, &x| ok & K::settable(x)) {
                return Ok(tunable);
            }
        }
        // Some check fails: the first refusal, in the order of `vrs`.
        let mut tunable = false;
        for (&vr, &x) in vrs.iter().zip(vals) {
            let slot = match self.core.values.slot(vr) {
                Some(slot) if slot.ty == ty => slot,
                _ => return Err(self.slot_refusal(call, vr, ty)),
            };
            if !slot.settable(state) || !K::settable(x) {
                let Some(v) = self.table.get(vr) else {
                    return Err(self.fail(&format!("{}: internal error: vr {vr}", call.name())));
                };
                return Err(if !slot.settable(state) {
                    self.fail(&format!(
                        "{}: {} (causality {}, variability {}) cannot be set in state {state:?}",
                        call.name(),
                        describe(v),
                        v.causality.as_str(),
                        v.variability.as_str(),
                    ))
                } else {
                    self.discard(&format!(
                        "{}: {}: value {x} refused: not a finite number",
                        call.name(),
                        describe(v)
                    ))
                });
            }
            tunable |= slot.parameter;
        }
        Ok(tunable)
    }

    fn set<K: Kind>(&mut self, vrs: &[u32], vals: &[K::Fmi]) -> fmi2Status {
        let (call, ty) = (K::SET, K::TY);
        if let Err(s) = self.check(call) {
            return s;
        }
        if vrs.is_empty() {
            return OK;
        }
        // Check everything first, so that a refused call changes nothing;
        // then one array is a slice copy, anything else goes value by value.
        let tunable = match self.check_set::<K>(vrs, vals) {
            Ok(tunable) => tunable,
            Err(s) => return s,
        };
        let run = self.core.values.consecutive(vrs, ty);
        let old = (self.core.state == ModelState::StepComplete && tunable)
            .then(|| self.core.values.clone());
        match run {
            Some(first) => {
                let slice = &mut K::store_mut(&mut self.core.values)[first..first + vrs.len()];
                for (slot, &x) in slice.iter_mut().zip(vals) {
                    *slot = K::from_fmi(x);
                }
            }
            None => {
                for (&vr, &x) in vrs.iter().zip(vals) {
                    // Every vr was checked above: its slot exists and has this type.
                    if let Some(slot) = self.core.values.slot(vr) {
                        K::store_mut(&mut self.core.values)[slot.index] = K::from_fmi(x);
                    }
                }
            }
        }
        self.core.values.generation = self.core.values.generation.wrapping_add(1);
        self.core.dirty = true;
        // Inputs do not change the outputs without direct feedthrough;
        // parameters (and anything before the model exists) may.
        if tunable || self.core.state != ModelState::StepComplete {
            self.core.state_outputs_current = false;
            self.core.requested_current = false;
        }
        if let (Some(old), Some(model)) = (old, self.core.model.as_ref()) {
            let mut candidate = model.clone();
            match candidate.tunable_changed(&self.core.values) {
                Ok(()) => self.core.model = Some(candidate),
                Err(e) => {
                    self.core.values = old;
                    if e.fatal {
                        return self.model_failed(call, &e);
                    }
                    return self.discard(&format!(
                        "{}: tunable parameter refused: {}",
                        call.name(),
                        e.message
                    ));
                }
            }
        }
        OK
    }

    pub fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> fmi2Status {
        self.set::<RealKind>(vrs, vals)
    }

    pub fn set_integer(&mut self, vrs: &[u32], vals: &[i32]) -> fmi2Status {
        self.set::<IntegerKind>(vrs, vals)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], vals: &[i32]) -> fmi2Status {
        self.set::<BooleanKind>(vrs, vals)
    }

    // ---------------------------------------------------------------- stepping

    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        if let Err(s) = self.check(Call::DoStep) {
            return s;
        }
        if !(h.is_finite() && h > 0.0) {
            return self.fail(&format!(
                "fmi2DoStep: communicationStepSize {h} must be positive and finite"
            ));
        }
        let time = self.core.time;
        let tolerance = 1e-9 * time.abs().max(1.0);
        if !t.is_finite() || (t - time).abs() > tolerance {
            return self.fail(&format!(
                "fmi2DoStep: currentCommunicationPoint {t} is not the time of the FMU {time}"
            ));
        }
        let mut logger = Logger { log: &self.log };
        let (outcome, stepped) = if M::TRANSACTIONAL_STEP {
            // The model promises to leave itself and the values untouched on
            // Discard or Error: step in place.
            let Some(model) = self.core.model.as_mut() else {
                return self.fail("fmi2DoStep: internal error: no model");
            };
            (
                model.do_step(&mut self.core.values, t, h, &mut logger),
                None,
            )
        } else {
            // Work on copies: a Discard or an Error leaves the instance as it was.
            let Some(model) = self.core.model.as_ref() else {
                return self.fail("fmi2DoStep: internal error: no model");
            };
            let mut model = model.clone();
            let mut values = self.core.values.clone();
            let outcome = model.do_step(&mut values, t, h, &mut logger);
            (outcome, Some((model, values)))
        };
        match outcome {
            Ok(StepOutcome::Discard(why)) => {
                self.log.emit(
                    Category::Discard,
                    &format!("fmi2DoStep: step from t = {t} by h = {h} discarded: {why}"),
                );
                self.core.state = ModelState::StepFailed;
                self.core.last_successful_time = time;
                DISCARD
            }
            Ok(o) => {
                if let Some((model, values)) = stepped {
                    self.core.model = Some(model);
                    self.core.values = values;
                }
                // Outputs are brought up to date by the next get (`refresh`).
                self.core.dirty = true;
                self.core.state_outputs_current = false;
                self.core.requested_current = false;
                self.core.time = t + h;
                self.core.last_successful_time = t + h;
                if let StepOutcome::Warning(why) = o {
                    self.log.warning(&format!("fmi2DoStep: at t = {t}: {why}"));
                    return fmi2Status::fmi2Warning;
                }
                OK
            }
            Err(e) => self.model_failed(Call::DoStep, &e),
        }
    }

    pub fn get_status(&self, call: Call) -> Res<()> {
        self.check(call)?;
        self.log.emit(
            Category::Discard,
            &format!(
                "{}: status not available (doStep is never asynchronous)",
                call.name()
            ),
        );
        Err(DISCARD)
    }

    pub fn get_real_status(&self, kind: fmi2StatusKind) -> Res<f64> {
        self.check(Call::GetRealStatus)?;
        if kind == fmi2LastSuccessfulTime {
            Ok(self.core.last_successful_time)
        } else {
            self.get_status(Call::GetRealStatus).map(|()| 0.0)
        }
    }

    /// `fmi2Terminated`: the model never asks to end the simulation.
    pub fn get_boolean_status(&self, kind: fmi2StatusKind) -> Res<bool> {
        self.check(Call::GetBooleanStatus)?;
        if kind == fmi2Terminated {
            Ok(false)
        } else {
            self.get_status(Call::GetBooleanStatus).map(|()| false)
        }
    }

    // ---------------------------------------------------------------- FMU state

    pub fn get_fmu_state(&self) -> Res<Box<Core<M>>> {
        self.check(Call::GetFMUstate)?;
        Ok(Box::new(self.core.clone()))
    }

    pub fn set_fmu_state(&mut self, state: &Core<M>) -> fmi2Status {
        if let Err(s) = self.check(Call::SetFMUstate) {
            return s;
        }
        self.core = state.clone();
        OK
    }

    pub fn serialize(&self, call: Call, state: &Core<M>) -> Res<Vec<u8>> {
        self.check(call)?;
        fmustate::encode(&self.info.guid, state)
            .map_err(|e| self.fail(&format!("{}: cannot serialize: {e}", call.name())))
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Res<Box<Core<M>>> {
        self.check(Call::DeSerializeFMUstate)?;
        let mut core: Core<M> = fmustate::decode(&self.info.guid, bytes)
            .map_err(|e| self.fail(&format!("fmi2DeSerializeFMUstate: {e}")))?;
        core.values.layout = self.start_values.layout.clone();
        if !core.values.matches_layout() {
            return Err(
                self.fail("fmi2DeSerializeFMUstate: the state does not match the variable table")
            );
        }
        Ok(Box::new(core))
    }
}

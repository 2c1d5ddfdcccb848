//! The FMI 2.0 co-simulation state machine: the states, for every
//! function the mask of states in which it may be called, and the state a
//! call's status leaves the instance in. The masks are those of the FMI 2.0
//! co-simulation state table (section 4.2.4) and modelica/Reference-FMUs
//! (`fmi2Functions.c`), plus `Fatal`, in which nothing is legal.

use serde::{Deserialize, Serialize};

use crate::types::fmi2Status;

/// The states of an instance (stepInProgress is never entered: `fmi2DoStep`
/// is synchronous and never returns `fmi2Pending`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum ModelState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl ModelState {
    pub const ALL: [ModelState; 9] = [
        ModelState::Instantiated,
        ModelState::InitializationMode,
        ModelState::StepComplete,
        ModelState::StepInProgress,
        ModelState::StepFailed,
        ModelState::StepCanceled,
        ModelState::Terminated,
        ModelState::Error,
        ModelState::Fatal,
    ];

    pub const fn bit(self) -> u16 {
        1 << (self as u16)
    }

    /// The state after a call that left the instance in `self` and returned
    /// `status` (FMI 2.0 section 2.1.3): after `fmi2Error` "the simulation
    /// cannot be continued with this FMU instance" (only the calls of the
    /// `error` column remain: fmi2Reset, fmi2SetFMUstate, the getters for
    /// debugging, fmi2FreeInstance), after `fmi2Fatal` nothing can; every
    /// other status keeps the state the call chose. Fatal is never left.
    pub const fn after(self, status: fmi2Status) -> ModelState {
        match (self, status) {
            (ModelState::Fatal, _) | (_, fmi2Status::fmi2Fatal) => ModelState::Fatal,
            (_, fmi2Status::fmi2Error) => ModelState::Error,
            (state, _) => state,
        }
    }
}

const INSTANTIATED: u16 = ModelState::Instantiated.bit();
const INIT: u16 = ModelState::InitializationMode.bit();
const STEP_COMPLETE: u16 = ModelState::StepComplete.bit();
const STEP_IN_PROGRESS: u16 = ModelState::StepInProgress.bit();
const STEP_FAILED: u16 = ModelState::StepFailed.bit();
const STEP_CANCELED: u16 = ModelState::StepCanceled.bit();
const TERMINATED: u16 = ModelState::Terminated.bit();
const ERROR: u16 = ModelState::Error.bit();

/// Every instance function of the API that has a mask.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

impl Call {
    /// The states in which the call is legal.
    pub const fn mask(self) -> u16 {
        // Reference-FMUs' MASK_fmi2FreeInstance: every state but stepInProgress.
        const ANY_BUT_IN_PROGRESS: u16 =
            INSTANTIATED | INIT | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;
        const GETTERS: u16 =
            INIT | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;
        const SETTERS: u16 = INSTANTIATED | INIT | STEP_COMPLETE;
        const STATUS: u16 = STEP_COMPLETE | STEP_IN_PROGRESS | STEP_FAILED | TERMINATED;
        match self {
            Call::SetDebugLogging => ANY_BUT_IN_PROGRESS | STEP_IN_PROGRESS,
            Call::SetupExperiment | Call::EnterInitializationMode => INSTANTIATED,
            Call::ExitInitializationMode => INIT,
            Call::Terminate => STEP_COMPLETE | STEP_FAILED,
            Call::Reset => ANY_BUT_IN_PROGRESS,
            Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::GetString => GETTERS,
            Call::SetReal | Call::SetInteger | Call::SetBoolean | Call::SetString => SETTERS,
            Call::GetFMUstate
            | Call::SetFMUstate
            | Call::FreeFMUstate
            | Call::SerializedFMUstateSize
            | Call::SerializeFMUstate
            | Call::DeSerializeFMUstate => ANY_BUT_IN_PROGRESS,
            Call::GetDirectionalDerivative => GETTERS,
            Call::SetRealInputDerivatives => SETTERS,
            Call::GetRealOutputDerivatives => {
                STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR
            }
            Call::DoStep => STEP_COMPLETE,
            Call::CancelStep => STEP_IN_PROGRESS,
            Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => STATUS,
        }
    }

    pub fn allowed_in(self, state: ModelState) -> bool {
        self.mask() & state.bit() != 0
    }

    /// The C name of the function.
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::GetString => "fmi2GetString",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetString => "fmi2SetString",
            Call::GetFMUstate => "fmi2GetFMUstate",
            Call::SetFMUstate => "fmi2SetFMUstate",
            Call::FreeFMUstate => "fmi2FreeFMUstate",
            Call::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Call::SerializeFMUstate => "fmi2SerializeFMUstate",
            Call::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::GetRealStatus => "fmi2GetRealStatus",
            Call::GetIntegerStatus => "fmi2GetIntegerStatus",
            Call::GetBooleanStatus => "fmi2GetBooleanStatus",
            Call::GetStringStatus => "fmi2GetStringStatus",
        }
    }
}

//! [`export_fmu!`](crate::export_fmu): the `#[no_mangle]` FMI 2.0 symbols,
//! and the one list of the 44 FMI 2.0 functions they are generated from.

/// Export every FMI 2.0 function for the model type `$model` (a
/// [`CoSimModel`](crate::CoSimModel)). Invoke it exactly once, at the root of
/// the FMU crate (a `cdylib`):
///
/// ```ignore
/// fmi2_export::export_fmu!(MyModel);
/// ```
///
/// Each symbol is a one-line forward into the generic functions of
/// [`ffi`](crate::ffi), which hold the panic guard and the pointer checks.
/// In a portable binary it first forwards to the x86-64-v3 build of the
/// same FMU when [`dispatch`](crate::dispatch) chose it (one atomic load and
/// a branch per call; compiled out of a binary built for AVX2).
/// The crate may use `#![deny(unsafe_code)]`: the generated items allow it
/// locally (`forbid` cannot be used, since it cannot be overridden).
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        #[doc(hidden)]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub mod __fmi2_exports {
            use super::*;
            use $crate::ffi;
            use $crate::types::*;
            type M = $model;

            $crate::__with_fmi2_functions!($crate::__export_fmi2_symbols);
        }
    };
}

/// The `#[no_mangle]` symbols of [`export_fmu!`], from the list of
/// [`__with_fmi2_functions!`]; expanded where `M` is the model type.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2_symbols {
    ($(fn $name:ident($($arg:ident: $ty:ty),*) -> $ret:ty => $forward:expr;)*) => {
        $(
            #[unsafe(no_mangle)]
            // `unused_unsafe`: two forwards (fmi2GetVersion,
            // fmi2GetTypesPlatform) are safe functions; `unused_unit`:
            // fmi2FreeInstance returns `()`, written out in the list.
            #[allow(unused_unsafe, clippy::unused_unit)]
            pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
                if let Some(sibling) = $crate::dispatch::sibling() {
                    // SAFETY: the importer's arguments, passed unchanged to
                    // the same FMI 2.0 function of the x86-64-v3 build of
                    // this FMU, which keeps the same contract.
                    return unsafe { (sibling.$name)($($arg),*) };
                }
                // SAFETY: forwards the importer's arguments under the FMI
                // 2.0 contract documented in `ffi`.
                unsafe { $forward }
            }
        )*
    };
}

/// Invoke the macro `$callback` with the signature of every FMI 2.0
/// function and its forward into [`ffi`](crate::ffi) (an expression in `M`,
/// the model type, and the arguments), as
/// `fn fmi2Xxx(arg: Type, ...) -> Ret => ffi::xxx::<M>(arg, ...);`.
/// The one place the 44 signatures are written: the exported symbols and
/// the dispatch's table of function pointers are both generated from it.
#[doc(hidden)]
#[macro_export]
macro_rules! __with_fmi2_functions {
    ($($callback:tt)+) => {
        $($callback)+! {
            fn fmi2GetTypesPlatform() -> fmi2String => ffi::get_types_platform();
            fn fmi2GetVersion() -> fmi2String => ffi::get_version();
            fn fmi2SetDebugLogging(
                c: fmi2Component,
                loggingOn: fmi2Boolean,
                nCategories: usize,
                categories: *const fmi2String
            ) -> fmi2Status => ffi::set_debug_logging::<M>(c, loggingOn, nCategories, categories);
            fn fmi2Instantiate(
                instanceName: fmi2String,
                fmuType: fmi2Type,
                fmuGUID: fmi2String,
                fmuResourceLocation: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                loggingOn: fmi2Boolean
            ) -> fmi2Component => ffi::instantiate::<M>(
                instanceName,
                fmuType,
                fmuGUID,
                fmuResourceLocation,
                functions,
                visible,
                loggingOn
            );
            fn fmi2FreeInstance(c: fmi2Component) -> () => ffi::free_instance::<M>(c);
            fn fmi2SetupExperiment(
                c: fmi2Component,
                toleranceDefined: fmi2Boolean,
                tolerance: fmi2Real,
                startTime: fmi2Real,
                stopTimeDefined: fmi2Boolean,
                stopTime: fmi2Real
            ) -> fmi2Status => ffi::setup_experiment::<M>(
                c,
                toleranceDefined,
                tolerance,
                startTime,
                stopTimeDefined,
                stopTime
            );
            fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status =>
                ffi::enter_initialization_mode::<M>(c);
            fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status =>
                ffi::exit_initialization_mode::<M>(c);
            fn fmi2Terminate(c: fmi2Component) -> fmi2Status => ffi::terminate::<M>(c);
            fn fmi2Reset(c: fmi2Component) -> fmi2Status => ffi::reset::<M>(c);
            fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Real
            ) -> fmi2Status => ffi::get_real::<M>(c, vr, nvr, value);
            fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Integer
            ) -> fmi2Status => ffi::get_integer::<M>(c, vr, nvr, value);
            fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Boolean
            ) -> fmi2Status => ffi::get_boolean::<M>(c, vr, nvr, value);
            fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2String
            ) -> fmi2Status => ffi::get_string::<M>(c, vr, nvr, value);
            fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Real
            ) -> fmi2Status => ffi::set_real::<M>(c, vr, nvr, value);
            fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Integer
            ) -> fmi2Status => ffi::set_integer::<M>(c, vr, nvr, value);
            fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Boolean
            ) -> fmi2Status => ffi::set_boolean::<M>(c, vr, nvr, value);
            fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2String
            ) -> fmi2Status => ffi::set_string::<M>(c, vr, nvr, value);
            fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status =>
                ffi::get_fmu_state::<M>(c, FMUstate);
            fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status =>
                ffi::set_fmu_state::<M>(c, FMUstate);
            fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status =>
                ffi::free_fmu_state::<M>(c, FMUstate);
            fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                FMUstate: fmi2FMUstate,
                size: *mut usize
            ) -> fmi2Status => ffi::serialized_fmu_state_size::<M>(c, FMUstate, size);
            fn fmi2SerializeFMUstate(
                c: fmi2Component,
                FMUstate: fmi2FMUstate,
                serializedState: *mut fmi2Byte,
                size: usize
            ) -> fmi2Status => ffi::serialize_fmu_state::<M>(c, FMUstate, serializedState, size);
            fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                serializedState: *const fmi2Byte,
                size: usize,
                FMUstate: *mut fmi2FMUstate
            ) -> fmi2Status => ffi::de_serialize_fmu_state::<M>(c, serializedState, size, FMUstate);
            fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                vUnknown_ref: *const fmi2ValueReference,
                nUnknown: usize,
                vKnown_ref: *const fmi2ValueReference,
                nKnown: usize,
                dvKnown: *const fmi2Real,
                dvUnknown: *mut fmi2Real
            ) -> fmi2Status => ffi::get_directional_derivative::<M>(
                c,
                vUnknown_ref,
                nUnknown,
                vKnown_ref,
                nKnown,
                dvKnown,
                dvUnknown
            );
            fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                order: *const fmi2Integer,
                value: *const fmi2Real
            ) -> fmi2Status => ffi::set_real_input_derivatives::<M>(c, vr, nvr, order, value);
            fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                order: *const fmi2Integer,
                value: *mut fmi2Real
            ) -> fmi2Status => ffi::get_real_output_derivatives::<M>(c, vr, nvr, order, value);
            fn fmi2DoStep(
                c: fmi2Component,
                currentCommunicationPoint: fmi2Real,
                communicationStepSize: fmi2Real,
                noSetFMUStatePriorToCurrentPoint: fmi2Boolean
            ) -> fmi2Status => ffi::do_step::<M>(
                c,
                currentCommunicationPoint,
                communicationStepSize,
                noSetFMUStatePriorToCurrentPoint
            );
            fn fmi2CancelStep(c: fmi2Component) -> fmi2Status => ffi::cancel_step::<M>(c);
            fn fmi2GetStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Status
            ) -> fmi2Status => ffi::get_status::<M>(c, s, value);
            fn fmi2GetRealStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Real
            ) -> fmi2Status => ffi::get_real_status::<M>(c, s, value);
            fn fmi2GetIntegerStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Integer
            ) -> fmi2Status => ffi::get_integer_status::<M>(c, s, value);
            fn fmi2GetBooleanStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Boolean
            ) -> fmi2Status => ffi::get_boolean_status::<M>(c, s, value);
            fn fmi2GetStringStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2String
            ) -> fmi2Status => ffi::get_string_status::<M>(c, s, value);

            // Model Exchange only: logged, fmi2Error.
            fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status =>
                ffi::model_exchange_only::<M>(c, "fmi2EnterEventMode");
            fn fmi2NewDiscreteStates(c: fmi2Component, _eventInfo: ffi::EventInfoPtr) -> fmi2Status =>
                ffi::model_exchange_only::<M>(c, "fmi2NewDiscreteStates");
            fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status =>
                ffi::model_exchange_only::<M>(c, "fmi2EnterContinuousTimeMode");
            fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
                _enterEventMode: *mut fmi2Boolean,
                _terminateSimulation: *mut fmi2Boolean
            ) -> fmi2Status => ffi::model_exchange_only::<M>(c, "fmi2CompletedIntegratorStep");
            fn fmi2SetTime(c: fmi2Component, _time: fmi2Real) -> fmi2Status =>
                ffi::model_exchange_only::<M>(c, "fmi2SetTime");
            fn fmi2SetContinuousStates(c: fmi2Component, _x: *const fmi2Real, _nx: usize) -> fmi2Status =>
                ffi::model_exchange_only::<M>(c, "fmi2SetContinuousStates");
            fn fmi2GetDerivatives(c: fmi2Component, _derivatives: *mut fmi2Real, _nx: usize) -> fmi2Status =>
                ffi::model_exchange_only::<M>(c, "fmi2GetDerivatives");
            fn fmi2GetEventIndicators(
                c: fmi2Component,
                _eventIndicators: *mut fmi2Real,
                _ni: usize
            ) -> fmi2Status => ffi::model_exchange_only::<M>(c, "fmi2GetEventIndicators");
            fn fmi2GetContinuousStates(c: fmi2Component, _x: *mut fmi2Real, _nx: usize) -> fmi2Status =>
                ffi::model_exchange_only::<M>(c, "fmi2GetContinuousStates");
            fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                _x_nominal: *mut fmi2Real,
                _nx: usize
            ) -> fmi2Status => ffi::model_exchange_only::<M>(c, "fmi2GetNominalsOfContinuousStates");
        }
    };
}

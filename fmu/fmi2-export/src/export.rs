//! [`export_fmu!`](crate::export_fmu): the `#[no_mangle]` FMI 2.0 symbols.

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

            // SAFETY (every function below): the importer keeps the FMI 2.0
            // calling contract, which is exactly the contract the `ffi`
            // functions document; the bodies only forward the arguments.

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetTypesPlatform() -> fmi2String {
                ffi::get_types_platform()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetVersion() -> fmi2String {
                ffi::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                loggingOn: fmi2Boolean,
                nCategories: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::set_debug_logging::<M>(c, loggingOn, nCategories, categories) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                instanceName: fmi2String,
                fmuType: fmi2Type,
                fmuGUID: fmi2String,
                fmuResourceLocation: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                loggingOn: fmi2Boolean,
            ) -> fmi2Component {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe {
                    ffi::instantiate::<M>(
                        instanceName,
                        fmuType,
                        fmuGUID,
                        fmuResourceLocation,
                        functions,
                        visible,
                        loggingOn,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::free_instance::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                toleranceDefined: fmi2Boolean,
                tolerance: fmi2Real,
                startTime: fmi2Real,
                stopTimeDefined: fmi2Boolean,
                stopTime: fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe {
                    ffi::setup_experiment::<M>(
                        c,
                        toleranceDefined,
                        tolerance,
                        startTime,
                        stopTimeDefined,
                        stopTime,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::enter_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::exit_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::terminate::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::reset::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::get_real::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::get_integer::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::get_boolean::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::get_string::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::set_real::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::set_integer::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::set_boolean::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::set_string::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                FMUstate: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::get_fmu_state::<M>(c, FMUstate) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                FMUstate: fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::set_fmu_state::<M>(c, FMUstate) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                FMUstate: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::free_fmu_state::<M>(c, FMUstate) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                FMUstate: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::serialized_fmu_state_size::<M>(c, FMUstate, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                FMUstate: fmi2FMUstate,
                serializedState: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::serialize_fmu_state::<M>(c, FMUstate, serializedState, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                serializedState: *const fmi2Byte,
                size: usize,
                FMUstate: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::de_serialize_fmu_state::<M>(c, serializedState, size, FMUstate) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                vUnknown_ref: *const fmi2ValueReference,
                nUnknown: usize,
                vKnown_ref: *const fmi2ValueReference,
                nKnown: usize,
                dvKnown: *const fmi2Real,
                dvUnknown: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe {
                    ffi::get_directional_derivative::<M>(
                        c,
                        vUnknown_ref,
                        nUnknown,
                        vKnown_ref,
                        nKnown,
                        dvKnown,
                        dvUnknown,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                order: *const fmi2Integer,
                value: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::set_real_input_derivatives::<M>(c, vr, nvr, order, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                order: *const fmi2Integer,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::get_real_output_derivatives::<M>(c, vr, nvr, order, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                currentCommunicationPoint: fmi2Real,
                communicationStepSize: fmi2Real,
                noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe {
                    ffi::do_step::<M>(
                        c,
                        currentCommunicationPoint,
                        communicationStepSize,
                        noSetFMUStatePriorToCurrentPoint,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::cancel_step::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Status,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::get_status::<M>(c, s, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::get_real_status::<M>(c, s, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::get_integer_status::<M>(c, s, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::get_boolean_status::<M>(c, s, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::get_string_status::<M>(c, s, value) }
            }

            // Model Exchange only: logged, fmi2Error.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::model_exchange_only::<M>(c, "fmi2EnterEventMode") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                _eventInfo: ffi::EventInfoPtr,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::model_exchange_only::<M>(c, "fmi2NewDiscreteStates") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::model_exchange_only::<M>(c, "fmi2EnterContinuousTimeMode") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
                _enterEventMode: *mut fmi2Boolean,
                _terminateSimulation: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::model_exchange_only::<M>(c, "fmi2CompletedIntegratorStep") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, _time: fmi2Real) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::model_exchange_only::<M>(c, "fmi2SetTime") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                _x: *const fmi2Real,
                _nx: usize,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::model_exchange_only::<M>(c, "fmi2SetContinuousStates") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                _derivatives: *mut fmi2Real,
                _nx: usize,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::model_exchange_only::<M>(c, "fmi2GetDerivatives") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                _eventIndicators: *mut fmi2Real,
                _ni: usize,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::model_exchange_only::<M>(c, "fmi2GetEventIndicators") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _nx: usize,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::model_exchange_only::<M>(c, "fmi2GetContinuousStates") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                _x_nominal: *mut fmi2Real,
                _nx: usize,
            ) -> fmi2Status {
                // SAFETY: forwards the importer's arguments under the FMI 2.0 contract documented in `ffi`.
                unsafe { ffi::model_exchange_only::<M>(c, "fmi2GetNominalsOfContinuousStates") }
            }
        }
    };
}

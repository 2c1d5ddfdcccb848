//! The C side: one generic function per FMI 2.0 function, forwarded to by
//! the `#[no_mangle]` symbols that [`export_fmu!`](crate::export_fmu)
//! generates in the FMU crate.
//!
//! Each function (1) checks the component pointer, (2) runs its body inside
//! `guard!` (a panic becomes `fmi2Error` — `fmi2Fatal` or NULL for the
//! instance-less calls — plus a log message, and never unwinds into C),
//! (3) turns the importer's pointers into slices and references with the
//! checking helpers `slice`, `slice_mut` and `out` (a NULL pointer is
//! logged and refused with `fmi2Error`), and (4) calls the safe
//! `Instance` method, where the state mask is checked.
//!
//! # Safety (common to every function here)
//! The caller is an FMI 2.0 importer keeping to the standard's contract:
//! `c` is NULL or a pointer returned by [`instantiate`] for the same model
//! type `M` and not yet freed, not used concurrently from two threads; every
//! array argument points to at least the given number of elements; strings
//! are NUL-terminated; an `fmi2FMUstate` is one this instance handed out.
#![allow(clippy::missing_safety_doc)]

use std::any::Any;
use std::ffi::{c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use crate::instance::{Core, Instance, Res};
use crate::log::{Category, Log};
use crate::model::CoSimModel;
use crate::state::Call;
use crate::types::*;

use fmi2Status::{fmi2Error as ERROR, fmi2OK as OK};

// ------------------------------------------------------------------ logging

/// The importer's logger, with owned copies of the instance name and the
/// componentEnvironment pointer value.
pub(crate) struct LogSink {
    logger: Option<fmi2CallbackLogger>,
    env: fmi2ComponentEnvironment,
    name: CString,
}

fn cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "?")).unwrap_or_default()
}

impl LogSink {
    pub(crate) fn new(
        logger: Option<fmi2CallbackLogger>,
        env: fmi2ComponentEnvironment,
        name: &str,
    ) -> LogSink {
        LogSink {
            logger,
            env,
            name: cstring(name),
        }
    }

    /// Call the logger as `(env, name, status, category, "%s", message)`, so
    /// that a `%` in the message is never taken for a format directive.
    pub(crate) fn emit(&self, status: fmi2Status, category: &str, message: &str) {
        let Some(logger) = self.logger else { return };
        let category = cstring(category);
        let message = cstring(message);
        // SAFETY: `logger` is the importer's fmi2CallbackLogger; all string
        // arguments are NUL-terminated and outlive the call; the format "%s"
        // consumes exactly the one `char *` variadic argument passed.
        unsafe {
            logger(
                self.env,
                self.name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

// ------------------------------------------------------------------ guards

pub(crate) fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_owned()
    }
}

/// Run `$body`; if it panics, evaluate `$on_panic` with the panic message
/// bound to `$msg`. Nothing unwinds past this point.
macro_rules! guard {
    (|$msg:ident| $on_panic:expr, $body:expr) => {
        match catch_unwind(AssertUnwindSafe(|| $body)) {
            Ok(value) => value,
            Err(payload) => {
                let $msg = panic_message(&*payload);
                // Dropping a payload could panic in theory: keep it contained.
                let _ = catch_unwind(AssertUnwindSafe(move || drop(payload)));
                $on_panic
            }
        }
    };
}

/// Resolve `c` and run `f` on the instance inside [`guard!`], then let the
/// returned status move the state machine (`Instance::settle`: fmi2Error
/// to the error state, fmi2Fatal to the fatal one). A NULL component
/// cannot be logged (no logger): it returns `fmi2Error`. A panic puts the
/// instance into the error state and logs the panic message.
unsafe fn with<M: CoSimModel>(
    c: fmi2Component,
    function: &str,
    f: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> fmi2Status {
    let p = c as *mut Instance<M>;
    if p.is_null() {
        return ERROR;
    }
    guard!(
        |msg| {
            // SAFETY: the `&mut` created inside the closure died with the
            // unwinding; `p` is still the live instance (see module docs).
            let instance = unsafe { &mut *p };
            guard!(|_m| ERROR, instance.panicked(function, &msg))
        },
        {
            // SAFETY: `p` is non-null and, by the importer's contract, points
            // to an `Instance<M>` created by `instantiate::<M>` and not yet
            // freed; no other reference to it exists during this call.
            let instance = unsafe { &mut *p };
            let status = f(&mut *instance);
            // The one place where a status moves the state machine.
            instance.settle(status)
        }
    )
}

/// Like [`with`] for functions that return a value through an out pointer
/// via a `Res`.
unsafe fn with_res<M: CoSimModel>(
    c: fmi2Component,
    function: &str,
    f: impl FnOnce(&mut Instance<M>) -> Res<()>,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe { with::<M>(c, function, |i| f(i).map_or_else(|s| s, |()| OK)) }
}

// ------------------------------------------------------------------ pointer checks

/// `(p, n)` as a slice; NULL with `n > 0` is logged and refused.
unsafe fn slice<'a, T, M: CoSimModel>(
    i: &Instance<M>,
    function: &str,
    what: &str,
    p: *const T,
    n: usize,
) -> Res<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(i.fail(&format!("{function}: argument {what} is NULL")));
    }
    // SAFETY: non-null, and the importer guarantees `n` readable elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// `(p, n)` as a mutable slice; NULL with `n > 0` is logged and refused.
unsafe fn slice_mut<'a, T, M: CoSimModel>(
    i: &Instance<M>,
    function: &str,
    what: &str,
    p: *mut T,
    n: usize,
) -> Res<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(i.fail(&format!("{function}: argument {what} is NULL")));
    }
    // SAFETY: non-null, and the importer guarantees `n` writable elements
    // that it does not access during the call.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// An out pointer as `&mut T`; NULL is logged and refused.
unsafe fn out<'a, T, M: CoSimModel>(
    i: &Instance<M>,
    function: &str,
    what: &str,
    p: *mut T,
) -> Res<&'a mut T> {
    if p.is_null() {
        return Err(i.fail(&format!("{function}: argument {what} is NULL")));
    }
    // SAFETY: non-null and, by the importer's contract, valid for writes.
    Ok(unsafe { &mut *p })
}

/// A C string argument (NULL -> None), copied.
unsafe fn string(p: fmi2String) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null and NUL-terminated by the importer's contract.
    Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

// ------------------------------------------------------------------ instance-less

pub fn get_types_platform() -> fmi2String {
    c"default".as_ptr()
}

pub fn get_version() -> fmi2String {
    c"2.0".as_ptr()
}

// ------------------------------------------------------------------ unloading

/// Keeps the shared library mapped until the process exits (glibc's
/// `RTLD_NODELETE` on the object that contains this code), once per load.
///
/// When the importer `dlclose`s the FMU, unmapping it would (1) leak every
/// heap block owned by the FMU's statics (its `OnceLock` variable table:
/// "definitely lost" for memcheck, once per load) and (2) leave dangling the
/// thread-local destructors the Rust runtime registered with the C library,
/// which would crash the importer at the next thread exit. Pinned, a later
/// `dlopen` of the same path gets the same library back.
#[cfg(all(target_os = "linux", not(test)))]
pub(crate) fn pin_library() {
    use std::sync::Once;
    static PINNED: Once = Once::new();
    PINNED.call_once(|| {
        let Some(path) = crate::dispatch::own_library_path() else {
            return;
        };
        let Ok(path) = CString::new(path.into_os_string().into_encoded_bytes()) else {
            return;
        };
        // SAFETY: dlopen with RTLD_NOLOAD only promotes the already loaded
        // object named by dladdr to NODELETE (one reference more, never
        // released: the point); it loads and initialises nothing.
        unsafe {
            libc::dlopen(
                path.as_ptr(),
                libc::RTLD_LAZY | libc::RTLD_NOLOAD | libc::RTLD_NODELETE,
            );
        }
    });
}

#[cfg(not(all(target_os = "linux", not(test))))]
pub(crate) fn pin_library() {}

#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: CoSimModel>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    _fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    pin_library();
    if functions.is_null() {
        return ptr::null_mut();
    }
    // SAFETY: non-null; the importer passes a valid fmi2CallbackFunctions,
    // which is copied here (the importer may free it after the call).
    let callbacks = unsafe { *functions };
    // SAFETY: NULL or a NUL-terminated string (importer's contract).
    let name = unsafe { string(instance_name) };
    // SAFETY: as above.
    let guid = unsafe { string(fmu_guid) };
    let sink = LogSink::new(
        callbacks.logger,
        callbacks.componentEnvironment,
        name.as_deref().unwrap_or("(NULL)"),
    );
    let refuse = |sink: &LogSink, message: String| {
        sink.emit(ERROR, "logStatusError", &message);
        ptr::null_mut()
    };
    guard!(
        |msg| refuse(
            &sink,
            format!("fmi2Instantiate: internal error (panic): {msg}")
        ),
        {
            let info = M::info();
            if name.is_none() {
                return refuse(&sink, "fmi2Instantiate: instanceName is NULL".to_owned());
            }
            if fmu_type != fmi2CoSimulation {
                return refuse(
                    &sink,
                    format!("fmi2Instantiate: fmuType {fmu_type} requested, this FMU supports fmi2CoSimulation (1) only"),
                );
            }
            if let Some(message) = crate::cpu::refusal() {
                return refuse(&sink, message);
            }
            match guid.as_deref() {
                Some(g) if g == info.guid => {}
                g => {
                    return refuse(
                        &sink,
                        format!(
                            "fmi2Instantiate: GUID {} does not match the GUID of this FMU {}",
                            g.unwrap_or("(NULL)"),
                            info.guid
                        ),
                    )
                }
            }
            let table = M::variables();
            if let Err(e) = table.validate() {
                return refuse(
                    &sink,
                    format!("fmi2Instantiate: invalid variable table: {e}"),
                );
            }
            let log = Log::new(
                LogSink::new(
                    callbacks.logger,
                    callbacks.componentEnvironment,
                    name.as_deref().unwrap_or(""),
                ),
                logging_on != fmi2False,
            );
            // Which binary runs (the portable or the x86-64-v3 build, and
            // why): once per instance, with loggingOn only.
            if log.enabled(Category::All) {
                log.emit(Category::All, &crate::dispatch::running_message());
            }
            Box::into_raw(Box::new(Instance::<M>::new(info, table, log))) as fmi2Component
        }
    )
}

pub unsafe fn free_instance<M: CoSimModel>(c: fmi2Component) {
    let p = c as *mut Instance<M>;
    if p.is_null() {
        return;
    }
    // SAFETY: `p` came from `Box::into_raw` in `instantiate::<M>` and the
    // importer does not use it after this call.
    let instance = unsafe { Box::from_raw(p) };
    guard!(|_m| (), drop(instance));
}

// ------------------------------------------------------------------ common functions

pub unsafe fn set_debug_logging<M: CoSimModel>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with::<M>(c, F, |i| {
            let cats = match slice(i, F, "categories[]", categories, n_categories) {
                Ok(s) => s,
                Err(s) => return s,
            };
            let mut names = Vec::with_capacity(cats.len());
            for &p in cats {
                match string(p) {
                    Some(n) => names.push(n),
                    None => return i.fail("fmi2SetDebugLogging: a category name is NULL"),
                }
            }
            i.set_debug_logging(logging_on != fmi2False, &names)
        })
    }
}

pub unsafe fn setup_experiment<M: CoSimModel>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let stop = (stop_time_defined != fmi2False).then_some(stop_time);
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with::<M>(c, "fmi2SetupExperiment", |i| {
            i.setup_experiment(start_time, stop)
        })
    }
}

pub unsafe fn enter_initialization_mode<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with::<M>(c, "fmi2EnterInitializationMode", |i| {
            i.enter_initialization_mode()
        })
    }
}

pub unsafe fn exit_initialization_mode<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with::<M>(c, "fmi2ExitInitializationMode", |i| {
            i.exit_initialization_mode()
        })
    }
}

pub unsafe fn terminate<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe { with::<M>(c, "fmi2Terminate", |i| i.terminate()) }
}

pub unsafe fn reset<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe { with::<M>(c, "fmi2Reset", |i| i.reset()) }
}

// ------------------------------------------------------------------ get / set

/// Shared shape of the eight get/set functions: check both arrays, then call.
unsafe fn get_with<M: CoSimModel, T>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    f: impl FnOnce(&mut Instance<M>, &[u32], &mut [T]) -> fmi2Status,
) -> fmi2Status {
    let name = call.name();
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with::<M>(c, name, |i| {
            let vrs = match slice(i, name, "vr[]", vr, nvr) {
                Ok(s) => s,
                Err(s) => return s,
            };
            let values = match slice_mut(i, name, "value[]", value, nvr) {
                Ok(s) => s,
                Err(s) => return s,
            };
            f(i, vrs, values)
        })
    }
}

unsafe fn set_with<M: CoSimModel, T>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    f: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> fmi2Status,
) -> fmi2Status {
    let name = call.name();
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with::<M>(c, name, |i| {
            let vrs = match slice(i, name, "vr[]", vr, nvr) {
                Ok(s) => s,
                Err(s) => return s,
            };
            let values = match slice(i, name, "value[]", value, nvr) {
                Ok(s) => s,
                Err(s) => return s,
            };
            f(i, vrs, values)
        })
    }
}

pub unsafe fn get_real<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe { get_with::<M, _>(c, Call::GetReal, vr, nvr, value, |i, v, o| i.get_real(v, o)) }
}

pub unsafe fn get_integer<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        get_with::<M, _>(c, Call::GetInteger, vr, nvr, value, |i, v, o| {
            i.get_integer(v, o)
        })
    }
}

pub unsafe fn get_boolean<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        get_with::<M, _>(c, Call::GetBoolean, vr, nvr, value, |i, v, o| {
            i.get_boolean(v, o)
        })
    }
}

pub unsafe fn get_string<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        get_with::<M, _>(c, Call::GetString, vr, nvr, value, |i, v, _| {
            i.strings(Call::GetString, v)
        })
    }
}

pub unsafe fn set_real<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe { set_with::<M, _>(c, Call::SetReal, vr, nvr, value, |i, v, x| i.set_real(v, x)) }
}

pub unsafe fn set_integer<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        set_with::<M, _>(c, Call::SetInteger, vr, nvr, value, |i, v, x| {
            i.set_integer(v, x)
        })
    }
}

pub unsafe fn set_boolean<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        set_with::<M, _>(c, Call::SetBoolean, vr, nvr, value, |i, v, x| {
            i.set_boolean(v, x)
        })
    }
}

pub unsafe fn set_string<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        set_with::<M, _>(c, Call::SetString, vr, nvr, value, |i, v, _| {
            i.strings(Call::SetString, v)
        })
    }
}

// ------------------------------------------------------------------ FMU state

/// `state` as the `Core<M>` it points to; NULL is refused.
unsafe fn core_ref<'a, M: CoSimModel>(
    i: &Instance<M>,
    function: &str,
    state: fmi2FMUstate,
) -> Res<&'a Core<M>> {
    if state.is_null() {
        return Err(i.fail(&format!("{function}: argument FMUstate is NULL")));
    }
    // SAFETY: a non-null fmi2FMUstate passed to this instance is one it
    // created with `Box::into_raw(Box<Core<M>>)` (importer's contract).
    Ok(unsafe { &*(state as *const Core<M>) })
}

pub unsafe fn get_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with_res::<M>(c, F, |i| {
            let slot = out(i, F, "FMUstate", state)?;
            let core = i.get_fmu_state()?;
            if slot.is_null() {
                *slot = Box::into_raw(core) as fmi2FMUstate;
            } else {
                // The standard: a non-NULL *FMUstate is a state previously
                // returned by this instance and not freed: overwrite it.
                // SAFETY: see above; the importer holds no reference into it.
                *(*slot as *mut Core<M>) = *core;
            }
            Ok(())
        })
    }
}

pub unsafe fn set_fmu_state<M: CoSimModel>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with::<M>(c, F, |i| match core_ref(i, F, state) {
            Ok(core) => {
                let core = core.clone();
                i.set_fmu_state(&core)
            }
            Err(s) => s,
        })
    }
}

pub unsafe fn free_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with_res::<M>(c, F, |i| {
            i.check(Call::FreeFMUstate)?;
            let slot = out(i, F, "FMUstate", state)?;
            if !slot.is_null() {
                // SAFETY: created by `Box::into_raw` in get/deserialize and
                // not used by the importer after this call.
                drop(Box::from_raw(*slot as *mut Core<M>));
                *slot = ptr::null_mut();
            }
            Ok(())
        })
    }
}

pub unsafe fn serialized_fmu_state_size<M: CoSimModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with_res::<M>(c, F, |i| {
            let core = core_ref(i, F, state)?;
            let size = out(i, F, "size", size)?;
            *size = i.serialize(Call::SerializedFMUstateSize, core)?.len();
            Ok(())
        })
    }
}

pub unsafe fn serialize_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with_res::<M>(c, F, |i| {
            let core = core_ref(i, F, state)?;
            let data = i.serialize(Call::SerializeFMUstate, core)?;
            if size < data.len() {
                return Err(i.fail(&format!(
                    "{F}: buffer of {size} bytes is too small, fmi2SerializedFMUstateSize is {}",
                    data.len()
                )));
            }
            let buffer = slice_mut(i, F, "serializedState[]", bytes, size)?;
            for (b, &d) in buffer.iter_mut().zip(&data) {
                *b = d as fmi2Byte;
            }
            Ok(())
        })
    }
}

pub unsafe fn de_serialize_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with_res::<M>(c, F, |i| {
            i.check(Call::DeSerializeFMUstate)?;
            let data = slice(i, F, "serializedState[]", bytes as *const u8, size)?;
            let slot = out(i, F, "FMUstate", state)?;
            let core = i.deserialize(data)?;
            // Always a new allocation (the standard: "creates a copy").
            *slot = Box::into_raw(core) as fmi2FMUstate;
            Ok(())
        })
    }
}

// ------------------------------------------------------------------ not provided

pub unsafe fn get_directional_derivative<M: CoSimModel>(
    c: fmi2Component,
    _v_unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _v_known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with::<M>(c, "fmi2GetDirectionalDerivative", |i| {
            i.not_supported(
                Call::GetDirectionalDerivative,
                "providesDirectionalDerivative=false",
            )
        })
    }
}

pub unsafe fn set_real_input_derivatives<M: CoSimModel>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with::<M>(c, "fmi2SetRealInputDerivatives", |i| {
            i.not_supported(Call::SetRealInputDerivatives, "canInterpolateInputs=false")
        })
    }
}

pub unsafe fn get_real_output_derivatives<M: CoSimModel>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with::<M>(c, "fmi2GetRealOutputDerivatives", |i| {
            i.not_supported(Call::GetRealOutputDerivatives, "maxOutputDerivativeOrder=0")
        })
    }
}

// ------------------------------------------------------------------ co-simulation

pub unsafe fn do_step<M: CoSimModel>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with::<M>(c, "fmi2DoStep", |i| {
            i.do_step(current_communication_point, communication_step_size)
        })
    }
}

pub unsafe fn cancel_step<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with::<M>(c, "fmi2CancelStep", |i| {
            i.not_supported(Call::CancelStep, "doStep is synchronous")
        })
    }
}

pub unsafe fn get_status<M: CoSimModel>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe { with_res::<M>(c, "fmi2GetStatus", |i| i.get_status(Call::GetStatus)) }
}

pub unsafe fn get_real_status<M: CoSimModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with_res::<M>(c, F, |i| {
            let x = i.get_real_status(kind)?;
            *out(i, F, "value", value)? = x;
            Ok(())
        })
    }
}

pub unsafe fn get_integer_status<M: CoSimModel>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with_res::<M>(c, "fmi2GetIntegerStatus", |i| {
            i.get_status(Call::GetIntegerStatus)
        })
    }
}

pub unsafe fn get_boolean_status<M: CoSimModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with_res::<M>(c, F, |i| {
            let b = i.get_boolean_status(kind)?;
            *out(i, F, "value", value)? = if b { fmi2True } else { fmi2False };
            Ok(())
        })
    }
}

pub unsafe fn get_string_status<M: CoSimModel>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with_res::<M>(c, "fmi2GetStringStatus", |i| {
            i.get_status(Call::GetStringStatus)
        })
    }
}

// ------------------------------------------------------------------ model exchange

/// Every Model Exchange function: logged and refused (co-simulation only).
pub unsafe fn model_exchange_only<M: CoSimModel>(
    c: fmi2Component,
    function: &'static str,
) -> fmi2Status {
    // SAFETY: forwarded contract (module docs).
    unsafe {
        with::<M>(c, function, |i| {
            i.fail(&format!(
                "{function}: not supported: this FMU implements co-simulation only"
            ))
        })
    }
}

/// The pointer type of `fmi2NewDiscreteStates`' `fmi2EventInfo*` argument
/// (never dereferenced).
pub type EventInfoPtr = *mut c_void;

//! Test harness: drives the generic `ffi` functions of fmi2-export exactly
//! as an importer would, with a real variadic C logger (fmi2-test-logger).
#![allow(dead_code)]

pub mod faulty;
#[path = "../../examples/oscillator_model.rs"]
pub mod oscillator;

use std::ffi::{c_char, c_int, c_void, CString};
use std::marker::PhantomData;
use std::ptr;

use fmi2_export::ffi;
pub use fmi2_export::state::ModelState;
use fmi2_export::types::*;
use fmi2_export::CoSimModel;
use fmi2_test_logger::{fmi2_test_logger, Capture};

pub use fmi2Status::*;

type CLogger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

pub fn logger() -> fmi2CallbackLogger {
    let f: CLogger = fmi2_test_logger;
    // SAFETY: identical C signatures: fmi2Status is a #[repr(C)] enum with
    // the ABI of `int`, which the C logger takes.
    unsafe { std::mem::transmute::<CLogger, fmi2CallbackLogger>(f) }
}

/// One instance plus the messages its logger received.
pub struct Fmu<M: CoSimModel> {
    pub c: fmi2Component,
    pub log: Box<Capture>,
    _m: PhantomData<M>,
}

/// Call `fmi2Instantiate` with the given arguments (NULL if refused).
pub fn instantiate<M: CoSimModel>(
    name: &str,
    ty: fmi2Type,
    guid: &str,
    logging_on: bool,
) -> (fmi2Component, Box<Capture>) {
    let log = Capture::new();
    let callbacks = fmi2CallbackFunctions {
        logger: Some(logger()),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log.env(),
    };
    let name = CString::new(name).unwrap();
    let guid = CString::new(guid).unwrap();
    // SAFETY: valid strings and callbacks; the FMU copies what it keeps.
    let c = unsafe {
        ffi::instantiate::<M>(
            name.as_ptr(),
            ty,
            guid.as_ptr(),
            ptr::null(),
            &callbacks,
            fmi2False,
            if logging_on { fmi2True } else { fmi2False },
        )
    };
    (c, log)
}

impl<M: CoSimModel> Fmu<M> {
    pub fn new(logging_on: bool) -> Fmu<M> {
        let guid = M::info().guid;
        let (c, log) = instantiate::<M>("test", fmi2CoSimulation, &guid, logging_on);
        assert!(!c.is_null(), "instantiate failed: {:?}", log.records());
        Fmu {
            c,
            log,
            _m: PhantomData,
        }
    }

    /// Instantiated, set up at `t0`, initialized: stepComplete.
    pub fn ready(t0: f64) -> Fmu<M> {
        let f = Fmu::new(true);
        assert_eq!(f.setup(t0), fmi2OK);
        assert_eq!(f.enter_init(), fmi2OK);
        assert_eq!(f.exit_init(), fmi2OK);
        f
    }

    pub fn messages(&self) -> Vec<String> {
        self.log.records().into_iter().map(|r| r.message).collect()
    }

    pub fn logged(&self, needle: &str) -> bool {
        self.log.contains(needle)
    }

    // SAFETY (all wrappers below): `self.c` is a live instance of `M` and
    // every pointer passed points to a live buffer of the stated length.

    pub fn setup(&self, t0: f64) -> fmi2Status {
        unsafe { ffi::setup_experiment::<M>(self.c, fmi2False, 0.0, t0, fmi2False, 0.0) }
    }
    pub fn enter_init(&self) -> fmi2Status {
        unsafe { ffi::enter_initialization_mode::<M>(self.c) }
    }
    pub fn exit_init(&self) -> fmi2Status {
        unsafe { ffi::exit_initialization_mode::<M>(self.c) }
    }
    pub fn terminate(&self) -> fmi2Status {
        unsafe { ffi::terminate::<M>(self.c) }
    }
    pub fn reset(&self) -> fmi2Status {
        unsafe { ffi::reset::<M>(self.c) }
    }
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { ffi::do_step::<M>(self.c, t, h, fmi2True) }
    }
    pub fn get_real(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![-12345.0; vrs.len()];
        let s = unsafe { ffi::get_real::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn real(&self, vr: u32) -> f64 {
        let (s, v) = self.get_real(&[vr]);
        assert_eq!(s, fmi2OK, "{:?}", self.messages());
        v[0]
    }
    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        unsafe { ffi::set_real::<M>(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn get_integer(&self, vrs: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut out = vec![-1; vrs.len()];
        let s = unsafe { ffi::get_integer::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn set_integer(&self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        unsafe { ffi::set_integer::<M>(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn get_boolean(&self, vrs: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut out = vec![-1; vrs.len()];
        let s = unsafe { ffi::get_boolean::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn set_boolean(&self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        unsafe { ffi::set_boolean::<M>(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn get_string(&self, vrs: &[u32]) -> fmi2Status {
        let mut out = vec![ptr::null(); vrs.len()];
        unsafe { ffi::get_string::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    pub fn set_string(&self, vrs: &[u32]) -> fmi2Status {
        let s = c"x";
        let values = vec![s.as_ptr(); vrs.len()];
        unsafe { ffi::set_string::<M>(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> fmi2Status {
        let owned: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c).unwrap())
            .collect();
        let ptrs: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        unsafe {
            ffi::set_debug_logging::<M>(
                self.c,
                if on { fmi2True } else { fmi2False },
                ptrs.len(),
                ptrs.as_ptr(),
            )
        }
    }
    pub fn get_state(&self) -> (fmi2Status, fmi2FMUstate) {
        let mut s: fmi2FMUstate = ptr::null_mut();
        let st = unsafe { ffi::get_fmu_state::<M>(self.c, &mut s) };
        (st, s)
    }
    /// `fmi2GetFMUstate` into a state this instance handed out (overwritten in place).
    pub fn get_fmu_state_into(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { ffi::get_fmu_state::<M>(self.c, s) }
    }
    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        unsafe { ffi::set_fmu_state::<M>(self.c, s) }
    }
    pub fn free_state(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { ffi::free_fmu_state::<M>(self.c, s) }
    }
    pub fn state_size(&self, s: fmi2FMUstate) -> (fmi2Status, usize) {
        let mut n = 0usize;
        let st = unsafe { ffi::serialized_fmu_state_size::<M>(self.c, s, &mut n) };
        (st, n)
    }
    pub fn serialize(&self, s: fmi2FMUstate) -> (fmi2Status, Vec<u8>) {
        let (st, n) = self.state_size(s);
        if st != fmi2OK {
            return (st, Vec::new());
        }
        let mut buf = vec![0u8; n];
        let st = unsafe {
            ffi::serialize_fmu_state::<M>(self.c, s, buf.as_mut_ptr() as *mut fmi2Byte, n)
        };
        (st, buf)
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut s: fmi2FMUstate = ptr::null_mut();
        let st = unsafe {
            ffi::de_serialize_fmu_state::<M>(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut s,
            )
        };
        (st, s)
    }
    /// Serialized bytes of the current state (get + serialize + free).
    pub fn snapshot(&self) -> Vec<u8> {
        let (st, mut s) = self.get_state();
        assert_eq!(st, fmi2OK, "{:?}", self.messages());
        let (st, bytes) = self.serialize(s);
        assert_eq!(st, fmi2OK, "{:?}", self.messages());
        assert_eq!(self.free_state(&mut s), fmi2OK);
        bytes
    }
    /// The state-machine state, read without changing it: from the
    /// serialized FMU state (README, "Serialized format": after the 24 + n
    /// header bytes, the postcard payload begins with the core's first
    /// field, the state, as its variant index in declaration order). In the
    /// fatal state fmi2GetFMUstate itself is refused.
    pub fn state(&self) -> ModelState {
        let (st, mut s) = self.get_state();
        if st != fmi2OK {
            assert!(
                self.logged("fmi2GetFMUstate: illegal call sequence (instance is in state Fatal)")
            );
            return ModelState::Fatal;
        }
        let (st, bytes) = self.serialize(s);
        assert_eq!(st, fmi2OK, "{:?}", self.messages());
        assert_eq!(self.free_state(&mut s), fmi2OK);
        let guid_len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
        ModelState::ALL[bytes[24 + guid_len] as usize]
    }
    pub fn real_status(&self, kind: fmi2StatusKind) -> (fmi2Status, f64) {
        let mut x = f64::NAN;
        let st = unsafe { ffi::get_real_status::<M>(self.c, kind, &mut x) };
        (st, x)
    }
    pub fn boolean_status(&self, kind: fmi2StatusKind) -> (fmi2Status, i32) {
        let mut x = -1;
        let st = unsafe { ffi::get_boolean_status::<M>(self.c, kind, &mut x) };
        (st, x)
    }
}

impl<M: CoSimModel> Drop for Fmu<M> {
    fn drop(&mut self) {
        // SAFETY: `self.c` is live and not used afterwards.
        unsafe { ffi::free_instance::<M>(self.c) }
    }
}

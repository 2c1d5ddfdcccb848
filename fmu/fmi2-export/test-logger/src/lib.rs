//! Test helper of `fmi2-export`: a real variadic `fmi2CallbackLogger`
//! written in C (stable Rust cannot define variadic functions), which formats
//! the message with `vsnprintf` and hands it to a [`Capture`].
//!
//! Pass [`Capture::env`] as `componentEnvironment` and [`fmi2_test_logger`]
//! (cast to the importer's logger type) as `logger`.

use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

extern "C" {
    /// `void fmi2_test_logger(void *env, const char *instance, int status,
    /// const char *category, const char *format, ...)`
    pub fn fmi2_test_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

/// One message received by the logger.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Record {
    pub instance: String,
    pub status: i32,
    pub category: String,
    pub message: String,
}

type Sink = extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

/// The component environment: the C side only reads the first field.
#[repr(C)]
pub struct Capture {
    sink: Sink,
    records: Mutex<Vec<Record>>,
}

fn text(p: *const c_char) -> String {
    if p.is_null() {
        return "<NULL>".to_owned();
    }
    // SAFETY: the C logger passes NUL-terminated strings (its own buffer and
    // the strings the FMU handed it), valid for the duration of the call.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

extern "C" fn sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: `env` is the pointer returned by `Capture::env`, and the
    // Capture outlives every instance that uses it (test discipline).
    let capture = unsafe { &*(env as *const Capture) };
    let record = Record {
        instance: text(instance),
        status,
        category: text(category),
        message: text(message),
    };
    if let Ok(mut r) = capture.records.lock() {
        r.push(record);
    }
}

impl Capture {
    /// A new, empty capture; box it so that its address stays put.
    pub fn new() -> Box<Capture> {
        Box::new(Capture {
            sink,
            records: Mutex::new(Vec::new()),
        })
    }
    /// The pointer to pass as `componentEnvironment`.
    pub fn env(&self) -> *mut c_void {
        self as *const Capture as *mut c_void
    }
    /// All messages received so far.
    pub fn records(&self) -> Vec<Record> {
        self.records.lock().map(|r| r.clone()).unwrap_or_default()
    }
    /// Forget the messages received so far.
    pub fn clear(&self) {
        if let Ok(mut r) = self.records.lock() {
            r.clear();
        }
    }
    /// Whether any message contains `needle`.
    pub fn contains(&self, needle: &str) -> bool {
        self.records().iter().any(|r| r.message.contains(needle))
    }
}

//! Log categories and their filter (Reference-FMUs semantics).
//!
//! - At `fmi2Instantiate`, `loggingOn` switches all categories on or off,
//!   except `logStatusError` and `logStatusFatal`, which are on from the
//!   start: an error is always reported unless the importer explicitly
//!   switches that category off with `fmi2SetDebugLogging`.
//! - `fmi2SetDebugLogging(c, on, 0, NULL)` sets every category to `on`;
//!   with a list, only the named categories (`logAll` names all of them).

use crate::ffi::LogSink;
use crate::types::fmi2Status;

/// The categories declared in `<LogCategories>`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Events,
    Warning,
    Discard,
    Error,
    Fatal,
    All,
}

impl Category {
    pub const ALL: [Category; 6] = [
        Category::Events,
        Category::Warning,
        Category::Discard,
        Category::Error,
        Category::Fatal,
        Category::All,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Category::Events => "logEvents",
            Category::Warning => "logStatusWarning",
            Category::Discard => "logStatusDiscard",
            Category::Error => "logStatusError",
            Category::Fatal => "logStatusFatal",
            Category::All => "logAll",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            Category::Events => "Log events",
            Category::Warning => "Log messages with status fmi2Warning",
            Category::Discard => "Log messages with status fmi2Discard",
            Category::Error => "Log messages with status fmi2Error",
            Category::Fatal => "Log messages with status fmi2Fatal",
            Category::All => "Log all messages (debug)",
        }
    }

    pub fn status(self) -> fmi2Status {
        match self {
            Category::Events | Category::All => fmi2Status::fmi2OK,
            Category::Warning => fmi2Status::fmi2Warning,
            Category::Discard => fmi2Status::fmi2Discard,
            Category::Error => fmi2Status::fmi2Error,
            Category::Fatal => fmi2Status::fmi2Fatal,
        }
    }

    fn index(self) -> usize {
        self as usize
    }

    pub fn from_name(name: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.name() == name)
    }
}

/// The logger of one instance: the importer's callback plus the filter.
pub(crate) struct Log {
    pub sink: LogSink,
    enabled: [bool; 6],
}

impl Log {
    pub fn new(sink: LogSink, logging_on: bool) -> Log {
        let mut enabled = [logging_on; 6];
        enabled[Category::Error.index()] = true;
        enabled[Category::Fatal.index()] = true;
        Log { sink, enabled }
    }

    pub fn enabled(&self, c: Category) -> bool {
        self.enabled[c.index()]
    }

    pub fn set_all(&mut self, on: bool) {
        self.enabled = [on; 6];
    }

    pub fn set(&mut self, c: Category, on: bool) {
        if c == Category::All {
            self.set_all(on);
        } else {
            self.enabled[c.index()] = on;
        }
    }

    pub fn emit(&self, c: Category, message: &str) {
        if self.enabled(c) {
            self.sink.emit(c.status(), c.name(), message);
        }
    }

    pub fn error(&self, message: &str) {
        self.emit(Category::Error, message);
    }

    pub fn warning(&self, message: &str) {
        self.emit(Category::Warning, message);
    }
}

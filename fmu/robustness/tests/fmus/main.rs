//! Robustness and acceptance tests of the CoGiRo FMUs (issues #3 and #6),
//! on the packaged shared libraries loaded by the `fmi` importer crate.
//! One test binary (link time on a shared 2-core machine).

mod common;

mod acceptance;
mod bad_inputs;
mod bad_parameters;
mod call_sequences;
mod concurrency;
mod cpu_dispatch;
mod laws;
mod valgrind;

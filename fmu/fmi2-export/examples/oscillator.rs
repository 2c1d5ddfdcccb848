//! The oscillator example FMU (a cdylib): what an FMU crate's lib.rs looks like.
//!
//! Build: `cargo build --release -p fmi2-export --example oscillator`
//! (gives `target/release/examples/liboscillator.so`); its
//! modelDescription.xml is `examples/oscillator.xml`, checked by a test.
#![deny(unsafe_code)]

mod oscillator_model;

pub use oscillator_model::Oscillator;

fmi2_export::export_fmu!(Oscillator);

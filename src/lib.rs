//! Pure, safe model of the CoGiRo cable-driven parallel robot (CDPR) and its
//! adaptive non-singular terminal sliding mode controller.
//!
//! No FFI, no file I/O: everything here is plain computation on fixed-size
//! `nalgebra` types, testable with `cargo test`. See `docs/model.md` for every
//! convention and every deviation from the printed paper.
#![forbid(unsafe_code)]

pub mod closed_loop;
pub mod control;
pub mod dynamics;
pub mod elementary;
pub mod feedback;
pub mod kinematics;
pub mod ode;
pub mod plant;
pub mod preset;
pub mod robot;
pub mod sensors;
pub mod tension;
pub mod trajectory;

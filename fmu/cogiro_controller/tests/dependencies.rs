//! The declared `ModelStructure` dependencies against the controller's
//! behaviour: each known is perturbed in turn (through the instance an
//! importer drives) and the unknowns that change are exactly the declared
//! ones for the inputs, and never an undeclared one.

use cogiro_controller::ControllerFmu;
use fmi2_export::probe;

/// Zero while the tensions are feasible, as they are at the start: a small
/// perturbation of the measurements leaves it at zero.
const INERT: &[&str] = &["wrench_residual"];

#[test]
fn initial_unknowns_depend_on_what_they_declare() {
    let (observed, declared) = probe::check_initial_dependencies::<ControllerFmu>(0.0, INERT)
        .unwrap_or_else(|e| panic!("{e}"));
    eprintln!("initialization: {observed} of {declared} declared dependencies observed");
}

#[test]
fn outputs_depend_on_the_declared_inputs() {
    probe::check_output_dependencies::<ControllerFmu>(0.0, INERT).unwrap_or_else(|e| panic!("{e}"));
}

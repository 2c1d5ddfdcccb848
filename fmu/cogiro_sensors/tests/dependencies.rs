//! The declared `ModelStructure` dependencies against the sensors'
//! behaviour: each known is perturbed in turn (through the instance an
//! importer drives) and the unknowns that change are exactly the declared
//! ones for the inputs, and never an undeclared one.

use cogiro_sensors::SensorsFmu;
use fmi2_export::probe;

#[test]
fn initial_unknowns_depend_on_what_they_declare() {
    let (observed, declared) =
        probe::check_initial_dependencies::<SensorsFmu>(0.0, &[]).unwrap_or_else(|e| panic!("{e}"));
    eprintln!("initialization: {observed} of {declared} declared dependencies observed");
}

#[test]
fn outputs_depend_on_the_declared_inputs() {
    probe::check_output_dependencies::<SensorsFmu>(0.0, &[]).unwrap_or_else(|e| panic!("{e}"));
}

//! The declared `ModelStructure` dependencies against the controller's
//! behaviour: each known is perturbed in turn (through the instance an
//! importer drives), in each feedback setting, and the unknowns that change
//! are exactly the declared ones for the inputs (each seen in some setting),
//! and never an undeclared one.

use cogiro_controller::ControllerFmu;
use fmi2_export::probe;

/// Zero while the tensions are feasible, as they are at the start: a small
/// perturbation of the measurements leaves it at zero.
const INERT: &[&str] = &["wrench_residual"];

/// The settings the inputs are used in: the pose inputs (`feedback` = 0,
/// the default), the winch encoders, the encoders with the stretch
/// compensation (which brings in EA and the tension in force), and the
/// encoders in motion (at rest the rate is zero whatever the pose, so its
/// dependency on the winch angles shows only when they turn).
const FEEDBACKS: &[probe::Setting] = &[
    &[],
    &[("feedback", 1.0)],
    &[("feedback", 1.0), ("stretch_compensation", 1.0)],
    &[
        ("feedback", 1.0),
        ("winch_speed[1]", 0.02),
        ("winch_speed[4]", -0.01),
    ],
];

/// Each input is used in some setting, and then the outputs depend on it as
/// declared; in the default one the winch inputs are not read, so the
/// checks of the default alone would find them unmoved.
#[test]
fn every_dependency_is_declared_and_seen_in_some_feedback_setting() {
    let ((initial, initial_declared), (outputs, outputs_declared)) =
        probe::check_dependencies_over::<ControllerFmu>(0.0, INERT, FEEDBACKS)
            .unwrap_or_else(|e| panic!("{e}"));
    eprintln!(
        "over the feedback settings: initialization {initial} of {initial_declared}, outputs {outputs} of {outputs_declared} declared dependencies observed"
    );
}

/// With the pose inputs, nothing depends on the winch inputs: the default
/// controller does not read them.
#[test]
fn the_default_feedback_reads_no_winch_input() {
    let observed = probe::output_dependencies::<ControllerFmu>(0.0).unwrap();
    let table = <ControllerFmu as fmi2_export::CoSimModel>::variables();
    for (u, seen) in observed {
        for k in seen {
            let name = &table.get(k).unwrap().name;
            assert!(
                !name.starts_with("winch_"),
                "{} depends on {name} with feedback = 0",
                table.get(u).unwrap().name
            );
        }
    }
}

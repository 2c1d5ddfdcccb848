//! The controller's laws (issue 19) through the importer: each law runs the
//! closed loop with finite outputs, gives its own torques, and its FMU state
//! (the estimate, and the computed-torque PID's integral of the error)
//! round-trips bit for bit through get / serialize / deserialize / set, and
//! a reset instance repeats a fresh one's run. The bad parameters and bad
//! tunable gains of every law are in `bad_parameters.rs`.

use fmu_robustness::*;

use crate::common::*;

/// 0.2 s at 10 ms: the PID's integral and the sliding variable are non-zero
/// (the estimate starts 20 % off).
const STEPS: usize = 20;

#[test]
fn every_law_runs_and_its_fmu_state_round_trips() {
    let (p, c) = (plant(), controller());
    let mut torques: Vec<Vec<f64>> = Vec::new();
    for law in 0..=2 {
        let integers = [(c.vr("law"), law)];
        let name = format!("law{law}");
        let mut lp = ClosedLoop::with_controller_integers(
            &p,
            &c,
            &Vec::new(),
            &Vec::new(),
            &integers,
            &name,
        );
        let first = lp.run(0.01, STEPS);
        let saved = lp.save();
        let reference = lp.run(0.01, STEPS);
        assert!(
            first.iter().chain(&reference).all(|s| s
                .pose
                .iter()
                .chain(&s.torque)
                .all(|v| v.is_finite())),
            "law {law}: a non-finite pose or torque"
        );
        torques.push(reference.last().unwrap().torque.clone());
        // The state restored into a fresh instance repeats the second half.
        lp.restore_with_fresh_controller(&c, &saved, &format!("{name}_fresh"));
        let again = lp.run(0.01, STEPS);
        assert!(
            same_bits(&reference, &again),
            "law {law}: the FMU state does not reproduce the run"
        );
        // A second loop from fresh instances repeats the first one.
        let mut other = ClosedLoop::with_controller_integers(
            &p,
            &c,
            &Vec::new(),
            &Vec::new(),
            &integers,
            &format!("{name}_again"),
        );
        let repeat = other.run(0.01, STEPS);
        assert!(
            same_bits(&first, &repeat),
            "law {law}: a fresh loop differs"
        );
    }
    // The law parameter takes effect: three laws, three torques.
    assert_ne!(torques[0], torques[1]);
    assert_ne!(torques[0], torques[2]);
    assert_ne!(torques[1], torques[2]);
}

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

/// The controller keeps the update of a get for the step that follows
/// (`Values::generation`): inputs set between the get and the step must be
/// the ones the step integrates, as if no get had happened, and a set of
/// the same values over again changes nothing.
#[test]
fn the_step_uses_the_inputs_set_after_the_get() {
    let c = controller();
    let b = c.binding();
    let pose = c.array("pose", 6);
    let torque = c.array("torque", 8);
    let chi = c.array("chi_hat", 34);
    let start: Vec<f64> = (1..=6).map(|k| c.start(&format!("pose[{k}]"))).collect();
    let mut moved = start.clone();
    moved[0] += 1e-3;
    // The estimate after three steps, each from the poses set in turn, a
    // get after each but the last (the step then follows a set).
    let run = |sets: &[&[f64]]| -> Vec<u64> {
        let i = RawInstance::ready(&c, &b);
        for k in 0..3 {
            for (n, x) in sets.iter().enumerate() {
                assert_eq!(i.set_reals(&pose, x), Status::Ok);
                if n + 1 < sets.len() {
                    let _ = i.reals(&torque);
                }
            }
            let t = 0.01 * k as f64;
            assert!(i.do_step(t, 0.01).is_success(), "{:?}", i.messages());
        }
        i.reals(&chi).iter().map(|v| v.to_bits()).collect()
    };
    let direct = run(&[&moved]);
    assert_ne!(run(&[&start]), direct, "the pose changes the estimate");
    assert_eq!(
        run(&[&start, &moved]),
        direct,
        "the steps after a stale get"
    );
    assert_eq!(run(&[&moved, &moved]), direct, "the same values set twice");
    // A get right before the step: its update is the step's.
    let i = RawInstance::ready(&c, &b);
    for k in 0..3 {
        assert_eq!(i.set_reals(&pose, &moved), Status::Ok);
        let _ = i.reals(&torque);
        assert!(i.do_step(0.01 * k as f64, 0.01).is_success());
    }
    let after_get: Vec<u64> = i.reals(&chi).iter().map(|v| v.to_bits()).collect();
    assert_eq!(after_get, direct, "the step that reuses the get's update");
}

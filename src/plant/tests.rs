//! The two memos: a kept value is used only for exactly the state (and,
//! for the derivative, time, inputs and payload) it was computed for.

use nalgebra::Vector6;

use super::{PayloadSchedule, Plant, PlantConfig, PlantError, Solver};
use crate::ode::Tolerance;
use crate::preset::{cogiro_robot, cogiro_trajectory, CableModel, CableVector};
use crate::robot::{holding_torques, outside_workspace};

const H: f64 = 1e-3;

fn config(solver: Solver, payload: PayloadSchedule) -> PlantConfig {
    PlantConfig {
        robot: cogiro_robot(),
        payload,
        pose_start: cogiro_trajectory().poses[0],
        velocity_start: Vector6::new(0.05, -0.03, 0.02, 0.01, -0.02, 0.03),
        tolerance: Tolerance {
            relative: 1e-8,
            absolute: 1e-9,
        },
        solver,
    }
}

fn no_payload() -> PayloadSchedule {
    PayloadSchedule {
        enabled: false,
        attach_time: 0.0,
        release_time: 0.0,
    }
}

fn solvers() -> [Solver; 3] {
    [
        Solver::DormandPrince,
        Solver::Kutta3 { max_step: H },
        Solver::Kutta32,
    ]
}

/// Torques that hold the platform, plus a push that makes it move.
fn torques(plant: &Plant) -> (CableVector, CableVector) {
    let robot = &plant.config().robot;
    let (holding, _) = holding_torques(robot, &robot.platform, &plant.pose());
    let other = holding + CableVector::from_fn(|i, _| 3.0 * (i as f64 - 3.5));
    (holding, other)
}

/// A plant built afresh at `plant`'s state: nothing kept.
fn fresh_at(plant: &Plant) -> Plant {
    let mut c = plant.config().clone();
    c.pose_start = plant.pose();
    c.velocity_start = plant.velocity();
    let mut fresh = Plant::new(c).unwrap();
    fresh.set_time(plant.time());
    fresh
}

#[test]
fn kept_derivative_gives_the_same_step_as_none() {
    for model in [CableModel::Rigid, CableModel::Elastic, CableModel::Sagging] {
        for solver in solvers() {
            let mut c = config(solver, no_payload());
            c.robot.cables.model = model;
            let mut with_memo = Plant::new(c.clone()).unwrap();
            let (torque, _) = torques(&with_memo);
            let mut without = with_memo.clone();
            let disturbance = Vector6::new(1.0, -2.0, 3.0, 0.1, -0.2, 0.3);
            // Twice: the second step starts where the first left the
            // catenaries' warm starts.
            for _ in 0..2 {
                with_memo.outputs(&torque, &disturbance).unwrap();
                with_memo.step(&torque, &disturbance, H).unwrap();
                without.step(&torque, &disturbance, H).unwrap();
                assert_eq!(
                    with_memo.snapshot(),
                    without.snapshot(),
                    "{model:?} {solver:?}"
                );
            }
            assert_ne!(with_memo.state, Plant::new(c).unwrap().state);
        }
    }
}

#[test]
fn derivative_for_other_inputs_is_not_used() {
    for solver in solvers() {
        let start = Plant::new(config(solver, no_payload())).unwrap();
        let (torque, _) = torques(&start);
        let disturbance = Vector6::new(1.0, 0.0, 5.0, 0.0, 0.0, 0.5);
        let mut expected = start.clone();
        expected.step(&torque, &disturbance, H).unwrap();
        // Outputs for inputs that differ in their last component only.
        let mut last_torque = torque;
        last_torque[7] += 5.0;
        let mut last_moment = disturbance;
        last_moment[5] -= 1.0;
        for (t, d) in [(&last_torque, &disturbance), (&torque, &last_moment)] {
            let mut plant = start.clone();
            plant.outputs(t, d).unwrap();
            plant.step(&torque, &disturbance, H).unwrap();
            assert_eq!(plant.state, expected.state, "{solver:?}");
        }
    }
}

#[test]
fn derivative_at_another_state_is_not_used() {
    for solver in solvers() {
        let mut plant = Plant::new(config(solver, no_payload())).unwrap();
        let (torque, _) = torques(&plant);
        plant.outputs(&torque, &Vector6::zeros()).unwrap();
        plant.step(&torque, &Vector6::zeros(), H).unwrap();
        // Back to the time of the kept derivative, at the new state.
        plant.set_time(0.0);
        let mut expected = fresh_at(&plant);
        expected.step(&torque, &Vector6::zeros(), H).unwrap();
        plant.step(&torque, &Vector6::zeros(), H).unwrap();
        assert_eq!(plant.state, expected.state, "{solver:?}");
        // Same time and pose, other rates (a snapshot of a twin plant).
        let mut twin_config = config(solver, no_payload());
        twin_config.velocity_start[5] = -0.01;
        let mut twin = Plant::new(twin_config).unwrap();
        let mut plant = Plant::new(config(solver, no_payload())).unwrap();
        plant.outputs(&torque, &Vector6::zeros()).unwrap();
        plant.restore(&twin.snapshot());
        plant.step(&torque, &Vector6::zeros(), H).unwrap();
        twin.step(&torque, &Vector6::zeros(), H).unwrap();
        assert_eq!(plant.state, twin.state, "{solver:?}");
    }
}

#[test]
fn derivative_at_another_time_or_payload_is_not_used() {
    // The payload is on from t = 0.5 s: the same state at t = 0 and at
    // t = 0.5 has other dynamics.
    let payload = PayloadSchedule {
        enabled: true,
        attach_time: 0.5,
        release_time: 10.0,
    };
    for solver in solvers() {
        let start = Plant::new(config(solver, payload)).unwrap();
        let (torque, _) = torques(&start);
        let mut expected = start.clone();
        expected.set_time(0.5);
        expected.step(&torque, &Vector6::zeros(), H).unwrap();
        let mut plant = start.clone();
        plant.outputs(&torque, &Vector6::zeros()).unwrap();
        plant.set_time(0.5);
        plant.step(&torque, &Vector6::zeros(), H).unwrap();
        assert_eq!(plant.state, expected.state, "{solver:?}");
        // The payload makes a difference, so the test can fail.
        let mut unloaded = start.clone();
        unloaded.step(&torque, &Vector6::zeros(), H).unwrap();
        assert_ne!(plant.state, unloaded.state);
    }
    // A step across the attach instant: the second part starts from
    // another state with the other platform.
    let payload = PayloadSchedule {
        attach_time: 0.4 * H,
        ..payload
    };
    let start = Plant::new(config(Solver::Kutta3 { max_step: H }, payload)).unwrap();
    let (torque, _) = torques(&start);
    let mut expected = start.clone();
    expected.step(&torque, &Vector6::zeros(), H).unwrap();
    let mut plant = start;
    plant.outputs(&torque, &Vector6::zeros()).unwrap();
    plant.step(&torque, &Vector6::zeros(), H).unwrap();
    assert_eq!(plant.state, expected.state);
}

#[test]
fn kinematics_follow_the_state() {
    for solver in solvers() {
        let mut plant = Plant::new(config(solver, no_payload())).unwrap();
        let (_, torque) = torques(&plant);
        let before = *plant.kinematic_outputs();
        assert_eq!(before, *fresh_at(&plant).kinematic_outputs());
        let snapshot = plant.snapshot();
        plant.step(&torque, &Vector6::zeros(), H).unwrap();
        // After a step: the new state's, not the kept ones.
        let after = *plant.kinematic_outputs();
        assert_ne!(after, before);
        let fresh = fresh_at(&plant);
        assert_eq!(after, *fresh.kinematic_outputs());
        let outputs = plant.outputs(&torque, &Vector6::zeros()).unwrap();
        assert_eq!(outputs, fresh.outputs(&torque, &Vector6::zeros()).unwrap());
        // After a restore: the old state's again.
        plant.restore(&snapshot);
        assert_eq!(*plant.kinematic_outputs(), before);
        assert_eq!(
            plant.outputs(&torque, &Vector6::zeros()).unwrap().kinematic,
            before
        );
    }
}

#[test]
fn a_non_finite_input_is_named_and_changes_nothing() {
    let mut plant = Plant::new(config(Solver::Kutta3 { max_step: H }, no_payload())).unwrap();
    let (torque, _) = torques(&plant);
    let before = plant.clone();
    let mut bad_torque = torque;
    bad_torque[3] = f64::NAN;
    bad_torque[5] = f64::INFINITY;
    let mut bad_wrench = Vector6::zeros();
    bad_wrench[5] = f64::NEG_INFINITY;
    for (t, d, name, value) in [
        (&bad_torque, &Vector6::zeros(), "torque[4]", f64::NAN),
        (
            &torque,
            &bad_wrench,
            "wrench_disturbance[6]",
            f64::NEG_INFINITY,
        ),
        (&bad_torque, &bad_wrench, "torque[4]", f64::NAN),
    ] {
        match plant.step(t, d, H) {
            Err(PlantError::NonFiniteInput { name: n, value: v }) => {
                assert_eq!(n, name);
                // Bits: the NaN itself, not just any non-finite value.
                assert_eq!(v.to_bits(), value.to_bits(), "{n}");
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(plant.snapshot(), before.snapshot());
    }
}

#[test]
fn outside_workspace_is_the_shared_test_of_the_current_pose() {
    let robot = cogiro_robot();
    let mut inside = Plant::new(config(Solver::DormandPrince, no_payload())).unwrap();
    assert_eq!(inside.outside_workspace(), None);
    for (pose, fault) in [
        (Vector6::new(7.3, 0.0, 1.3, 0.0, 0.0, 0.0), Some(0)),
        (Vector6::new(0.0, 5.3, 1.3, 0.0, 0.0, 0.2), Some(1)),
        (Vector6::new(0.0, 0.0, 0.05, 0.2, 0.0, 0.0), Some(2)),
        (Vector6::new(1.0, -1.0, 2.0, 0.1, -0.1, 0.5), None),
    ] {
        let mut c = config(Solver::DormandPrince, no_payload());
        c.pose_start = pose;
        let plant = Plant::new(c).unwrap();
        assert_eq!(plant.outside_workspace(), fault, "{pose}");
        assert_eq!(outside_workspace(&robot.geometry, &pose), fault);
    }
    // Out of the frame after a step with absurd torques: the check
    // looks at the new pose, not at the kept kinematics of the old one.
    let torque = CableVector::from_fn(|i, _| if i < 4 { 5e4 } else { 0.0 });
    while inside.outside_workspace().is_none() {
        inside.step(&torque, &Vector6::zeros(), H).unwrap();
        assert_eq!(
            inside.outside_workspace(),
            outside_workspace(&robot.geometry, &inside.pose())
        );
        assert!(inside.time() < 1.0, "never left the frame");
    }
}

/// The step does read the kept derivative, for every cable model: a kept
/// derivative altered after the outputs changes the step.
#[test]
fn kept_derivative_is_the_first_stage() {
    for model in [CableModel::Rigid, CableModel::Elastic, CableModel::Sagging] {
        let mut c = config(Solver::Kutta32, no_payload());
        c.robot.cables.model = model;
        let mut altered = Plant::new(c).unwrap();
        let (torque, _) = torques(&altered);
        let mut plain = altered.clone();
        let disturbance = Vector6::zeros();
        altered.outputs(&torque, &disturbance).unwrap();
        let mut kept = altered
            .derivative_memo
            .0
            .get()
            .expect("the outputs keep it");
        kept.derivative[6] += 1e-3;
        altered.derivative_memo.keep(kept);
        altered.step(&torque, &disturbance, H).unwrap();
        plain.step(&torque, &disturbance, H).unwrap();
        assert_ne!(altered.state, plain.state, "{model:?}");
    }
}

//! Closed loop of the library's own plant and controller: the adaptation
//! moves the estimate the right way, and exact estimates hold the platform.

use cogiro::closed_loop::ClosedLoop;
use cogiro::control::ControllerConfig;
use cogiro::dynamics::parameter_vector;
use cogiro::ode::Tolerance;
use cogiro::plant::{PayloadSchedule, PlantConfig};
use cogiro::preset::{
    cogiro_paper_gains, cogiro_robot, cogiro_trajectory, ParameterVector, TrajectorySpec,
};
use nalgebra::Vector6;

const H: f64 = 1e-3;

fn hold_x0() -> TrajectorySpec {
    let mut spec = cogiro_trajectory();
    spec.poses.truncate(1);
    spec.poses.push(spec.poses[0]); // x0 -> x0: hold the rest pose
    spec
}

fn plant_config() -> PlantConfig {
    PlantConfig {
        robot: cogiro_robot(),
        payload: PayloadSchedule {
            enabled: false,
            attach_time: 0.0,
            release_time: 0.0,
        },
        pose_start: cogiro_trajectory().poses[0],
        velocity_start: Vector6::zeros(),
        tolerance: Tolerance {
            relative: 1e-9,
            absolute: 1e-11,
        },
    }
}

fn true_parameters() -> ParameterVector {
    let robot = cogiro_robot();
    parameter_vector(&robot.platform, &robot.winches)
}

fn controller_config(chi_hat_start: ParameterVector) -> ControllerConfig {
    ControllerConfig {
        model: cogiro_robot(),
        gains: cogiro_paper_gains(),
        chi_hat_start,
        trajectory: hold_x0(),
    }
}

#[test]
fn exact_estimates_hold_the_rest_pose() {
    let mut lp =
        ClosedLoop::new(plant_config(), controller_config(true_parameters()), 0.0).unwrap();
    let x0 = cogiro_trajectory().poses[0];
    let mut worst: f64 = 0.0;
    for _ in 0..1000 {
        let s = lp.sample(H).unwrap();
        assert_eq!(
            s.control.tension_status,
            cogiro::tension::TensionStatus::Feasible
        );
        lp.advance(&s, H).unwrap();
        worst = worst.max((lp.plant.pose() - x0).amax());
    }
    assert!(worst < 1e-9, "drift {worst:e}");
}

#[test]
fn underestimated_mass_sags_then_the_estimate_rises() {
    let truth = true_parameters();
    let mut start = truth;
    start[9] *= 0.8; // M_hat = 63.2 kg instead of 79 kg
    let mut lp = ClosedLoop::new(plant_config(), controller_config(start), 0.0).unwrap();
    let x0 = cogiro_trajectory().poses[0];
    let mut lowest = x0[2];
    let mut mass = Vec::new();
    for k in 0..5000 {
        let s = lp.sample(H).unwrap();
        lp.advance(&s, H).unwrap();
        lowest = lowest.min(lp.plant.pose()[2]);
        if k % 500 == 0 {
            mass.push(lp.controller.chi_hat()[9]);
        }
    }
    let m_end = lp.controller.chi_hat()[9];
    // Too little gravity compensation: the platform sags below x0 ...
    assert!(lowest < x0[2] - 1e-3, "no sag: lowest z = {lowest}");
    // ... and the mass estimate rises first, then settles near the true 79 kg.
    assert!(
        mass[1] > start[9] + 5.0,
        "mass estimate did not rise: {mass:?}"
    );
    assert!(
        (m_end - truth[9]).abs() < 0.2 * (start[9] - truth[9]).abs(),
        "not close to the truth after 5 s: {mass:?}"
    );
    // The other platform parameters barely move in a purely vertical sag.
    assert!((lp.controller.chi_hat()[0] - start[0]).abs() < 0.2 * start[0].abs());
}

#[test]
fn overestimated_mass_lifts_then_the_estimate_falls() {
    // The mirror case: a sign error in the adaptation law would pass only one of the two tests.
    let truth = true_parameters();
    let mut start = truth;
    start[9] *= 1.2;
    let mut lp = ClosedLoop::new(plant_config(), controller_config(start), 0.0).unwrap();
    let x0 = cogiro_trajectory().poses[0];
    let mut highest = x0[2];
    for _ in 0..5000 {
        let s = lp.sample(H).unwrap();
        lp.advance(&s, H).unwrap();
        highest = highest.max(lp.plant.pose()[2]);
    }
    let m_end = lp.controller.chi_hat()[9];
    assert!(highest > x0[2] + 1e-3, "no lift: highest z = {highest}");
    assert!(
        m_end < start[9] - 1.0,
        "mass estimate did not fall: {m_end}"
    );
    assert!(
        (m_end - truth[9]).abs() < 0.2 * (start[9] - truth[9]).abs(),
        "{m_end}"
    );
}

//! The plant's `torque` inputs start at the holding torques rounded to
//! `START_TORQUE_RESOLUTION`, so that a round-off change in the core does
//! not move the interface; the plant alone with them stays at `pose_start`
//! within the drift that rounding allows.
//!
//! The bound. Each start torque is within eps/2 of the holding torque
//! (eps = the resolution), |dGamma| <= sqrt(8) eps/2. Near rest the smooth
//! Coulomb friction is a viscous damping c_i = F_c,i / friction_speed + F_v,i
//! per winch (tanh is linear there), and the rigid cables give the platform
//! no stiffness: after a transient of about I_a / c (milliseconds) the
//! residual torque drives a steady pose rate x_dot with
//! J^T R^-1 C R^-1 J x_dot = J^T R^-1 dGamma, so
//! |x_dot| <= |dGamma| sigma_max(J) / (r_min d_min sigma_min(J)^2) with
//! d_min = min c_i / r_i^2, and the position drifts by at most T |x_dot|
//! over T (the rate rises monotonically to the steady one).

use cogiro::kinematics::CableState;
use cogiro::ode::Solver;
use cogiro::plant::Plant;
use cogiro::preset::{plant_config, CableVector, DEFAULT_MAX_STEP};
use cogiro::robot::holding_torques;
use cogiro_plant::{start_torques, PlantFmu, START_TORQUE_RESOLUTION as EPS};
use fmi2_export::{CoSimModel, Start};
use nalgebra::Vector6;

fn declared_start_torques() -> Vec<f64> {
    let table = PlantFmu::variables();
    (1..=8)
        .map(
            |i| match table.by_name(&format!("torque[{i}]")).unwrap().start {
                Some(Start::Real(x)) => x,
                other => panic!("torque[{i}] starts at {other:?}"),
            },
        )
        .collect()
}

#[test]
fn the_start_torques_are_the_holding_torques_rounded() {
    let config = plant_config();
    let (holding, _) = holding_torques(&config.robot, &config.robot.platform, &config.pose_start);
    let declared = declared_start_torques();
    assert_eq!(declared, start_torques().as_slice());
    for (i, (&s, &h)) in declared.iter().zip(holding.iter()).enumerate() {
        assert!(
            (s - h).abs() <= 0.5 * EPS * (1.0 + 1e-9),
            "torque[{}]: {s} for {h}",
            i + 1
        );
        let k = s / EPS;
        assert!(
            (k - k.round()).abs() < 1e-6,
            "torque[{}] = {s} is not a multiple of {EPS}",
            i + 1
        );
        // A round-off change of the core moves the holding torques by some
        // 1e-13 N m: far from a rounding boundary, the start value stays.
        let margin = ((h / EPS).fract().abs() - 0.5).abs() * EPS;
        assert!(
            margin > 1e-10,
            "torque[{}]: the holding torque {h} is {margin:e} N m from a rounding boundary of {EPS} N m, where round-off moves the start value",
            i + 1
        );
    }
}

#[test]
fn the_plant_alone_with_the_start_torques_stays_at_pose_start() {
    let mut config = plant_config();
    config.payload.enabled = false;
    // The fixed-step solver: no error control whose own noise could move the
    // platform, so that only the torques do.
    config.solver = Solver::Kutta3 {
        max_step: DEFAULT_MAX_STEP,
    };
    let x0 = config.pose_start;
    let (holding, _) = holding_torques(&config.robot, &config.robot.platform, &x0);
    let rounded = start_torques();
    const H: f64 = 1e-3;
    const T: f64 = 5.0;
    let drift = |torque: &CableVector| {
        let mut plant = Plant::new(config.clone()).unwrap();
        let mut worst = 0.0f64;
        for _ in 0..(T / H) as usize {
            plant.step(torque, &Vector6::zeros(), H).unwrap();
            let d = (plant.pose() - x0).fixed_rows::<3>(0).norm();
            worst = worst.max(d);
        }
        worst
    };
    let (exact, stated) = (drift(&holding), drift(&rounded));

    let robot = &config.robot;
    let w = &robot.winches;
    let jacobian = CableState::new(&robot.geometry, &x0).jacobian;
    let sigma = jacobian.singular_values();
    let (sigma_min, sigma_max) = (sigma.min(), sigma.max());
    let d_min = (0..8)
        .map(|i| (w.coulomb[i] / robot.friction_speed + w.viscous[i]) / w.ratio[i].powi(2))
        .fold(f64::INFINITY, f64::min);
    let r_min = w.ratio.min();
    let torque_error = 8f64.sqrt() * EPS / 2.0;
    let bound = T * torque_error * sigma_max / (r_min * d_min * sigma_min.powi(2));
    eprintln!(
        "over {T} s: drift {exact:.3e} m with the exact holding torques, {stated:.3e} m with the stated ones (bound {bound:.3e} m)"
    );
    assert!(
        stated <= exact + bound,
        "{stated:e} m > {exact:e} + {bound:e} m"
    );
    // The bound is not vacuous: a thousand times the rounding would break it.
    let coarse = holding.map(|x| (x / (1e3 * EPS)).round() * 1e3 * EPS + 0.5e3 * EPS);
    assert!(drift(&coarse) > exact + bound);
}

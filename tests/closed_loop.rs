//! Closed loop of the library's own plant and controller: the adaptation
//! moves the estimate the right way, and exact estimates hold the platform.

use cogiro::closed_loop::ClosedLoop;
use cogiro::control::ControllerConfig;
use cogiro::dynamics::parameter_vector;
use cogiro::ode::Solver;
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
        solver: Solver::DormandPrince,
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
        feedback: cogiro::preset::controller_config().feedback,
        law: cogiro::preset::controller_config().law,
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

/// Runs `steps` communication steps of the paper's trajectory (exact
/// estimates, paper gains), returning the plant pose after each step.
fn first_segment(solver: Solver, steps: usize) -> Vec<Vector6<f64>> {
    let mut plant = plant_config();
    plant.solver = solver;
    first_segment_of(plant, steps)
}

/// [`first_segment`] for any plant configuration.
fn first_segment_of(plant: PlantConfig, steps: usize) -> Vec<Vector6<f64>> {
    let mut controller = controller_config(true_parameters());
    controller.trajectory = cogiro_trajectory();
    let mut lp = ClosedLoop::new(plant, controller, 0.0).unwrap();
    (0..steps)
        .map(|_| {
            let s = lp.sample(H).unwrap();
            lp.advance(&s, H).unwrap();
            lp.plant.pose()
        })
        .collect()
}

fn largest_difference(a: &[Vector6<f64>], b: &[Vector6<f64>]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(a, b)| (a - b).amax())
        .fold(0.0, f64::max)
}

#[test]
fn fixed_step_solver_follows_the_error_controlled_one() {
    // 4 s, starting from rest and accelerating towards x1: stiff friction near
    // rest, then motion.
    let steps = 4000;
    let reference = first_segment(Solver::DormandPrince, steps);
    let fixed = first_segment(Solver::Kutta3 { max_step: 1e-3 }, steps);
    let worst = largest_difference(&reference, &fixed);
    let moved = (reference[steps - 1] - reference[0])
        .fixed_rows::<3>(0)
        .norm();
    println!("moved {moved:.4} m; largest pose difference {worst:e}");
    assert!(moved > 1e-3, "the platform should move ({moved} m)");
    // Observed 9.1e-7 m.
    assert!(
        worst < 5e-6,
        "RK3 at 1 ms drifts {worst:e} from Dormand-Prince"
    );
    assert!(worst > 0.0, "the two solvers cannot agree to the last bit");
}

#[test]
fn error_controlled_rk3_follows_dormand_prince_and_a_stiffer_friction() {
    // The plant FMU's default: Kutta 3(2) at tolerance 1e-6 / 1e-6.
    let steps = 4000;
    let reference = first_segment(Solver::DormandPrince, steps);
    let mut plant = plant_config();
    plant.solver = cogiro::preset::DEFAULT_SOLVER;
    plant.tolerance = cogiro::preset::DEFAULT_TOLERANCE;
    let kutta32 = first_segment_of(plant.clone(), steps);
    let worst = largest_difference(&reference, &kutta32);
    println!("Kutta 3(2): largest pose difference {worst:e}");
    // Observed 8.3e-7 m (RK3 at 1 ms: 9.1e-7 m; the tolerance accepts most
    // 1 ms steps whole).
    assert!(
        worst < 5e-6,
        "Kutta 3(2) drifts {worst:e} from Dormand-Prince"
    );
    assert!(worst > 0.0);

    // Ten times sharper Coulomb friction: winch time constant about 0.07 ms,
    // so the fixed step is refused at 1 ms, while the error control stays
    // stable and close to Dormand-Prince by shortening its substeps.
    plant.robot.friction_speed = 0.005;
    let mut fixed = plant.clone();
    fixed.solver = Solver::Kutta3 { max_step: 1e-3 };
    assert!(cogiro::plant::Plant::new(fixed).is_err());
    let steps = 1000;
    let stiff = first_segment_of(plant.clone(), steps);
    plant.solver = Solver::DormandPrince;
    plant.tolerance = plant_config().tolerance;
    let stiff_reference = first_segment_of(plant, steps);
    let worst = largest_difference(&stiff_reference, &stiff);
    println!("Kutta 3(2), friction_speed 0.005: largest pose difference {worst:e}");
    // Observed 7.7e-9 m: with 1 ms substeps (|h lambda| ~ 35) it would blow up.
    assert!(worst < 5e-6, "{worst:e}");
}

#[test]
fn fixed_step_solver_refuses_an_unstable_substep() {
    let limit = cogiro::plant::kutta3_step_limit(&cogiro_robot());
    // Table 3: I_a / (F_c / 0.05 + F_v) = 0.0311 / 60.02 s, times 2.5.
    assert!((limit - 2.5 * 0.0311 / 60.02).abs() < 1e-12, "{limit}");
    let mut config = plant_config();
    config.solver = Solver::Kutta3 { max_step: 1e-3 };
    assert!(cogiro::plant::Plant::new(config.clone()).is_ok());
    config.solver = Solver::Kutta3 {
        max_step: 1.01 * limit,
    };
    let err = cogiro::plant::Plant::new(config.clone())
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("max_step") && err.contains("stability limit"),
        "{err}"
    );
    for tiny in [0.0, 1e-9, f64::NAN] {
        config.solver = Solver::Kutta3 { max_step: tiny };
        let err = cogiro::plant::Plant::new(config.clone())
            .unwrap_err()
            .to_string();
        assert!(err.contains("max_step"), "{err}");
    }
}

#[test]
fn plant_and_controller_can_move_to_another_thread() {
    // Compile-time check: a sweep gives each thread its own plant.
    fn send<T: Send>() {}
    send::<cogiro::plant::Plant>();
    send::<cogiro::control::AdaptiveNtsm>();
    send::<ClosedLoop>();
}

//! The closed loop of the core library with encoder feedback and stretch
//! compensation (docs/model.md, section 13), with the tuned gains of
//! presets/tuned.txt: the compensation assumes the tension of the model part
//! of the command (the command less the minimum-norm tensions of its
//! feedback), not the tension command, so that the estimate does not feed
//! its own error back through K1 (with the command, a loop of gain about
//! K1 l / EA over the cables' share, above 1 with the tuned K1: the
//! estimate runs away).
//!
//! The references are the static stretch of linear elastic cables, computed
//! here from the cable lengths of the geometry and the tensions the loop
//! assumes, not from the loop.

use cogiro::closed_loop::ClosedLoop;
use cogiro::control::ControllerConfig;
use cogiro::dynamics::parameter_vector;
use cogiro::feedback::{feedback_code, FeedbackSource};
use cogiro::kinematics::{CableState, PreparedGeometry};
use cogiro::plant::{PayloadSchedule, PlantConfig};
use cogiro::preset::{
    cogiro_robot, cogiro_trajectory, CableModel, CableVector, ControllerGains, TrajectorySpec,
};
use cogiro::robot::{forward_kinematics, holding_torques};
use nalgebra::Vector6;

const H: f64 = 1e-3;

/// The gains of presets/tuned.txt, read from the file the master reads.
fn tuned_gains() -> ControllerGains {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/presets/tuned.txt"))
        .expect("presets/tuned.txt");
    let mut gains = cogiro::preset::cogiro_paper_gains();
    let mut read = 0;
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && l.contains('='))
    {
        let (name, value) = line.split_once('=').unwrap();
        let (name, value) = (name.trim(), value.trim().parse::<f64>().unwrap());
        let index = |n: &str| {
            n.split(['[', ']'])
                .nth(1)
                .unwrap()
                .parse::<usize>()
                .unwrap()
                - 1
        };
        match name {
            "beta" => gains.beta = value,
            "gamma" => gains.gamma = value,
            "rho" => gains.rho = value,
            n if n.starts_with("K1[") => gains.k1[index(n)] = value,
            n if n.starts_with("K2[") => gains.k2[index(n)] = value,
            n if n.starts_with("Lambda[") => gains.lambda[index(n)] = value,
            n => panic!("unexpected preset entry {n}"),
        }
        read += 1;
    }
    assert_eq!(read, 3 + 6 + 6 + 34, "every gain of the preset");
    gains
}

/// Hold x0 for `duration` s (the trajectory x0 -> x0).
fn hold_x0() -> TrajectorySpec {
    let mut spec = cogiro_trajectory();
    spec.poses.truncate(1);
    spec.poses.push(spec.poses[0]);
    spec
}

fn plant(cables: CableModel) -> PlantConfig {
    let mut config = cogiro::preset::plant_config();
    config.robot.cables.model = cables;
    config.payload = PayloadSchedule {
        enabled: false,
        attach_time: 0.0,
        release_time: 0.0,
    };
    config
}

/// The controller with exact estimates (so that the model tension is the
/// tension that holds the true platform) and encoder feedback.
fn controller(stretch_compensation: bool) -> ControllerConfig {
    let robot = cogiro_robot();
    let mut config = cogiro::preset::controller_config();
    config.gains = tuned_gains();
    config.chi_hat_start = parameter_vector(&robot.platform, &robot.winches);
    config.trajectory = hold_x0();
    config.feedback.code = feedback_code(FeedbackSource::Encoders);
    config.feedback.stretch_compensation = stretch_compensation;
    config
}

/// Runs `steps` steps; returns the largest true position error |x - x_d|
/// over the run, and the loop at the end.
fn run(plant: PlantConfig, controller: ControllerConfig, steps: usize) -> (f64, ClosedLoop) {
    let mut lp = ClosedLoop::new(plant, controller, 0.0).unwrap();
    let mut worst: f64 = 0.0;
    for _ in 0..steps {
        let sample = lp.sample(H).unwrap();
        let error = (lp.plant.pose() - sample.control.desired.position)
            .fixed_rows::<3>(0)
            .norm();
        worst = worst.max(error);
        lp.advance(&sample, H).unwrap();
    }
    (worst, lp)
}

/// The pose whose cable lengths are those of x0 each scaled by
/// `scale(i, l_i)`: where the platform settles when the controller holds
/// its estimate at x0 but the cables' true lengths differ from the ones it
/// assumes by that factor.
fn scaled_pose(scale: impl Fn(usize) -> f64) -> Vector6<f64> {
    let robot = cogiro_robot();
    let x0 = cogiro_trajectory().poses[0];
    let lengths = CableState::new(&robot.geometry, &x0).lengths;
    let target = CableVector::from_fn(|i, _| lengths[i] * scale(i));
    forward_kinematics(&PreparedGeometry::from(&robot.geometry), &target, &x0)
        .unwrap()
        .pose
}

fn position_distance(a: &Vector6<f64>, b: &Vector6<f64>) -> f64 {
    (a - b).fixed_rows::<3>(0).norm()
}

/// The model tension at rest is the statics of the platform: at x0 with
/// the true estimate and no error it is the holding tension (computed from
/// the platform's force, `platform_force`, not from the regressor), the
/// command's too.
#[test]
fn the_model_tension_at_rest_is_the_holding_tension() {
    let robot = cogiro_robot();
    let x0 = cogiro_trajectory().poses[0];
    let controller = cogiro::control::AdaptiveNtsm::new(controller(true)).unwrap();
    let (_, holding) = holding_torques(&robot, &robot.platform, &x0);
    let out = controller.compute(0.0, &x0, &Vector6::zeros());
    let model = out.model_tension;
    assert!((model - out.tension_command).norm() < 1e-9 * model.norm());
    for i in 0..8 {
        assert!(
            (model[i] - holding.tensions[i]).abs() < 1e-9 * holding.tensions[i],
            "cable {}: {} vs {}",
            i + 1,
            model[i],
            holding.tensions[i]
        );
    }
}

/// Off the trajectory and accelerating, the model tension is the
/// distribution of the wrench that carries the estimated platform along
/// the trajectory's acceleration at the measured state, Phi_p(x, x_dot,
/// x_d_ddot) chi_hat_p (here `platform_force` of the true platform, the
/// estimate): W t_m is that wrench, and t_m is the distribution of it at
/// that pose (`distribute_from_jacobian`), not the command (which carries
/// the feedback too). With the feedback's acceleration instead of
/// x_d_ddot the first check fails; without compensation it is 0.
#[test]
fn the_model_tension_is_the_distribution_of_the_model_wrench() {
    let robot = cogiro_robot();
    let mut config = controller(true);
    config.trajectory = cogiro_trajectory();
    let controller = cogiro::control::AdaptiveNtsm::new(config.clone()).unwrap();
    let t = 1.2;
    let desired = controller.trajectory().sample(t);
    assert!(
        desired.acceleration.norm() > 0.05,
        "{:?}",
        desired.acceleration
    );
    let offset = Vector6::new(3e-3, -2e-3, 4e-3, 2e-3, -1e-3, 1.5e-3);
    let pose = desired.position + offset;
    let velocity = desired.velocity + 10.0 * offset;
    let out = controller.compute(t, &pose, &velocity);
    let model = out.model_tension;
    assert!(model.iter().all(|&x| x > 1.0 && x < 4999.0), "{model:?}");

    let cables = CableState::new(&robot.geometry, &pose);
    let wrench = cogiro::dynamics::platform_force(
        &robot.platform,
        &cables,
        &velocity,
        &desired.acceleration,
        &robot.gravity,
    );
    let carried = -cables.jacobian.transpose() * model;
    assert!(
        (carried - wrench).norm() < 1e-9 * wrench.norm(),
        "W t_m = {carried:?}, the model wrench {wrench:?}"
    );
    let distributed =
        cogiro::tension::distribute_from_jacobian(&cables.jacobian, &wrench, &robot.tension_limits);
    assert!(
        (distributed.tensions - model).norm() < 1e-9 * model.norm(),
        "{:?} against {model:?}",
        distributed.tensions
    );
    assert!(
        (out.tension_command - model).norm() > 100.0,
        "the command carries the feedback"
    );

    config.feedback.stretch_compensation = false;
    let plain = cogiro::control::AdaptiveNtsm::new(config).unwrap();
    let out_plain = plain.compute(t, &pose, &velocity);
    assert_eq!(out_plain.model_tension, CableVector::zeros());
    assert_eq!(out_plain.tension_command, out.tension_command);
}

/// On rigid cables the compensation lengthens every cable by a strain
/// t / EA it does not have: the platform settles where the cables are
/// shorter by that factor, a bias of a few mm, and stays there. With the
/// tension command in the compensation (the loop through K1) the tuned
/// gains run away.
#[test]
fn on_rigid_cables_the_compensation_is_a_bounded_bias() {
    let (worst, lp) = run(plant(CableModel::Rigid), controller(true), 1500);
    assert!(lp.encoders().unwrap().compensates());
    let ea = controller(true).feedback.stiffness;
    // The tensions the compensation assumes now (the model part: those
    // that hold the estimated platform at x0).
    let t = *lp.encoders().unwrap().assumed_tension();
    let expected = scaled_pose(|i| 1.0 / (1.0 + t[i] / ea[i]));
    let x0 = cogiro_trajectory().poses[0];
    let bias = position_distance(&expected, &x0);
    assert!(bias > 1e-3, "a bias of mm expected: {bias:.3e} m");
    let off = position_distance(&lp.plant.pose(), &expected);
    assert!(
        off < 0.05 * bias,
        "settled {off:.3e} m from the biased pose (bias {bias:.3e} m)"
    );
    assert!(
        worst < 1.2 * bias,
        "largest error {worst:.3e} m, bias {bias:.3e} m"
    );
}

/// On elastic cables (the plant's default rope, EA as the controller's
/// model) the encoders read the unstretched lengths: without compensation
/// the platform settles where the cables are longer by the strain of their
/// tension (mm low); with it, at x0.
#[test]
fn on_elastic_cables_the_compensation_removes_the_stretch_error() {
    let x0 = cogiro_trajectory().poses[0];
    let ea = controller(true).feedback.stiffness;
    let robot = cogiro_robot();
    let (_, holding) = holding_torques(&robot, &robot.platform, &x0);
    let t = holding.tensions;
    let stretched = scaled_pose(|i| 1.0 + t[i] / ea[i]);
    let stretch_error = position_distance(&stretched, &x0);
    assert!(stretch_error > 1e-3, "{stretch_error:.3e} m");

    let (_, plain) = run(plant(CableModel::Elastic), controller(false), 1500);
    let off = position_distance(&plain.plant.pose(), &stretched);
    assert!(
        off < 0.05 * stretch_error,
        "without compensation: {off:.3e} m from the stretched pose (stretch error {stretch_error:.3e} m)"
    );

    let (worst, compensated) = run(plant(CableModel::Elastic), controller(true), 1500);
    let error = position_distance(&compensated.plant.pose(), &x0);
    assert!(
        error < 0.02 * stretch_error,
        "with compensation: {error:.3e} m from x0 (stretch error {stretch_error:.3e} m)"
    );
    assert!(
        worst < 0.1 * stretch_error,
        "with compensation: largest error {worst:.3e} m"
    );
}

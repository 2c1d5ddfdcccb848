//! The baseline laws (computed torque with PID, law 1; classical sliding
//! mode with a boundary layer, law 2) against hand derivations and the
//! plant: the wrench the torques produce is Phi(x, x_dot, v) chi_hat + u with
//! v and u written out from the equations (the regressor of
//! `dynamics::regressor`, checked against Newton-Euler in tests/dynamics.rs);
//! with an exact model the plant's acceleration is v, so that the error obeys
//! e_ddot + Kd e_dot + Kp e + Ki int(e) = 0; a PD from an offset follows the
//! closed-form solution of that ODE; each law holds the rest pose with exact
//! estimates; bad gains are refused by name.

use cogiro::closed_loop::ClosedLoop;
use cogiro::control::{law_code, AdaptiveNtsm, ControlError, ControllerConfig, Law};
use cogiro::dynamics::{parameter_vector, regressor};
use cogiro::kinematics::CableState;
use cogiro::plant::{PayloadSchedule, Plant, PlantConfig};
use cogiro::preset::{
    cogiro_robot, cogiro_trajectory, controller_config, ParameterVector, TrajectorySpec,
};
use cogiro::tension::TensionStatus;
use nalgebra::Vector6;

const H: f64 = 1e-3;

fn hold_x0() -> TrajectorySpec {
    let mut spec = cogiro_trajectory();
    spec.poses.truncate(1);
    spec.poses.push(spec.poses[0]);
    spec
}

fn truth() -> ParameterVector {
    let robot = cogiro_robot();
    parameter_vector(&robot.platform, &robot.winches)
}

/// The controller with `law`, estimate `chi_hat_start`, holding x0.
fn config(law: Law, chi_hat_start: ParameterVector) -> ControllerConfig {
    let mut c = controller_config();
    c.law.code = law_code(law);
    c.chi_hat_start = chi_hat_start;
    c.trajectory = hold_x0();
    c
}

fn plant(pose: Vector6<f64>, velocity: Vector6<f64>) -> PlantConfig {
    let mut p = cogiro::preset::plant_config();
    p.payload = PayloadSchedule {
        enabled: false,
        attach_time: 0.0,
        release_time: 0.0,
    };
    p.pose_start = pose;
    p.velocity_start = velocity;
    p
}

/// -J^T R^-1 Gamma: the wrench the torques apply to the platform and winches.
fn produced(pose: &Vector6<f64>, torque: &cogiro::preset::CableVector) -> Vector6<f64> {
    let robot = cogiro_robot();
    let cables = CableState::new(&robot.geometry, pose);
    -cables.jacobian.transpose() * torque.component_div(&robot.winches.ratio)
}

/// The PID update off the trajectory, with a non-zero integral: the torques
/// produce Phi(x, x_dot, v) chi_hat with v = -Kd e_dot - Kp e - Ki z
/// (x_d at rest), and with chi_hat = chi the plant's acceleration is v, so
/// e_ddot = -Kd e_dot - Kp e - Ki z: the hand-derived error dynamics.
#[test]
fn computed_torque_gives_the_pid_error_dynamics() {
    let mut c = config(Law::ComputedTorque, truth());
    c.law.computed_torque.kp = Vector6::new(400.0, 300.0, 500.0, 200.0, 250.0, 350.0);
    c.law.computed_torque.kd = Vector6::new(40.0, 30.0, 50.0, 20.0, 25.0, 35.0);
    c.law.computed_torque.ki = Vector6::new(2000.0, 1000.0, 3000.0, 500.0, 800.0, 1500.0);
    let gains = c.law.computed_torque.clone();
    let mut ctrl = AdaptiveNtsm::new(c).unwrap();
    let x0 = cogiro_trajectory().poses[0];
    let e = Vector6::new(0.004, -0.003, 0.006, 0.002, -0.001, 0.003);
    let e_dot = Vector6::new(0.01, 0.02, -0.015, 0.005, 0.004, -0.006);
    let pose = x0 + e;
    let e = pose - x0;
    // One step at the error e gives the integral z = e h.
    let first = ctrl.compute(0.5, &pose, &e_dot);
    ctrl.advance(&first, H).unwrap();
    let z = e * H;
    assert_eq!(*ctrl.error_integral(), z);
    let out = ctrl.compute(0.5, &pose, &e_dot);
    assert_eq!(out.tension_status, TensionStatus::Feasible);
    assert_eq!(out.chi_hat_rate, ParameterVector::zeros());
    assert_eq!(out.sliding_variable, Vector6::zeros());
    let v =
        Vector6::from_fn(|i, _| -gains.kd[i] * e_dot[i] - gains.kp[i] * e[i] - gains.ki[i] * z[i]);
    let robot = cogiro_robot();
    let cables = CableState::new(&robot.geometry, &pose);
    let f_ext = regressor(&robot, &cables, &e_dot, &v) * truth();
    let w = produced(&pose, &out.torque);
    assert!((w - f_ext).norm() < 1e-9 * f_ext.norm(), "{w} vs {f_ext}");
    // The plant at this state under these torques accelerates by v.
    let p = Plant::new(plant(pose, e_dot)).unwrap();
    let a = p
        .outputs(&out.torque, &Vector6::zeros())
        .unwrap()
        .acceleration;
    assert!((a - v).amax() < 1e-7 * v.amax(), "x_ddot {a} vs v {v}");
}

/// PD (Ki = 0) with an exact model from a 1 cm offset along z at rest:
/// e'' + 2 w e' + w^2 e = 0 gives e(t) = e0 (1 + w t) exp(-w t). The loop
/// holds its torques over each 1 ms step, i.e. a constant acceleration
/// a_k = -Kd e_dot_k - Kp e_k per step: it follows that sampled recursion
/// (e += h e_dot + h^2 a / 2, e_dot += h a) closely and the continuous
/// solution within 2 % of e0. Without Coulomb friction in the plant and
/// the model: its smooth sign tanh(q_dot / friction_speed) rises from 0
/// within the first step from rest, where a held torque cannot follow it.
#[test]
fn computed_torque_pd_follows_the_closed_form_error() {
    let omega = 5.0;
    let mut robot = cogiro_robot();
    robot.winches.coulomb = cogiro::preset::CableVector::zeros();
    let mut c = config(
        Law::ComputedTorque,
        parameter_vector(&robot.platform, &robot.winches),
    );
    c.law.computed_torque.kp = Vector6::repeat(omega * omega);
    c.law.computed_torque.kd = Vector6::repeat(2.0 * omega);
    c.law.computed_torque.ki = Vector6::zeros();
    let x0 = cogiro_trajectory().poses[0];
    let e0 = 0.01;
    let start = x0 + Vector6::new(0.0, 0.0, e0, 0.0, 0.0, 0.0);
    let mut p = plant(start, Vector6::zeros());
    p.robot = robot;
    let mut lp = ClosedLoop::new(p, c, 0.0).unwrap();
    let mut worst: f64 = 0.0;
    let mut worst_sampled: f64 = 0.0;
    let mut others: f64 = 0.0;
    let (mut e_k, mut e_dot_k) = (start[2] - x0[2], 0.0);
    for k in 0..1000 {
        let t = k as f64 * H;
        let s = lp.sample(H).unwrap();
        assert_eq!(s.control.tension_status, TensionStatus::Feasible);
        let expected = e0 * (1.0 + omega * t) * (-omega * t).exp();
        let e = lp.plant.pose() - x0;
        worst = worst.max((e[2] - expected).abs());
        worst_sampled = worst_sampled.max((e[2] - e_k).abs());
        let a = -2.0 * omega * e_dot_k - omega * omega * e_k;
        e_k += H * e_dot_k + 0.5 * H * H * a;
        e_dot_k += H * a;
        others = others
            .max(e[0].abs().max(e[1].abs()))
            .max(e.fixed_rows::<3>(3).amax());
        lp.advance(&s, H).unwrap();
    }
    assert!(worst < 0.02 * e0, "largest departure {worst:e} m");
    assert!(
        worst_sampled < 1e-4 * e0,
        "largest departure from the sampled recursion {worst_sampled:e} m"
    );
    assert!(others < 1e-6, "other DOFs moved by {others:e}");
}

/// The sliding-mode update at rest off x0: s = e_dot + lambda e, and the
/// torques produce Phi(x, x_dot, v) chi + u with v = -lambda e_dot and
/// u = -k sat(s / phi), linear inside the layer and -k sign(s) outside.
#[test]
fn sliding_mode_surface_and_boundary_layer_follow_the_formula() {
    let mut c = config(Law::SlidingMode, truth());
    c.law.sliding_mode.lambda = Vector6::new(10.0, 20.0, 30.0, 15.0, 25.0, 5.0);
    c.law.sliding_mode.gain = Vector6::new(200.0, 150.0, 300.0, 30.0, 40.0, 20.0);
    c.law.sliding_mode.boundary_layer = Vector6::repeat(0.05);
    let g = c.law.sliding_mode.clone();
    let ctrl = AdaptiveNtsm::new(c).unwrap();
    let x0 = cogiro_trajectory().poses[0];
    let robot = cogiro_robot();
    // Inside the layer on x, y, theta, psi (|s| < 0.05); outside on z and phi.
    let e = Vector6::new(0.001, -0.0005, 0.01, 0.005, 0.0002, -0.001);
    let e_dot = Vector6::new(0.002, 0.003, -0.01, 0.01, -0.004, 0.002);
    let pose = x0 + e;
    let e = pose - x0;
    let out = ctrl.compute(0.5, &pose, &e_dot);
    assert_eq!(out.tension_status, TensionStatus::Feasible);
    let s = Vector6::from_fn(|i, _| e_dot[i] + g.lambda[i] * e[i]);
    assert!(
        (out.sliding_variable - s).amax() < 1e-15,
        "{}",
        out.sliding_variable
    );
    let sat = |y: f64| if y.abs() <= 1.0 { y } else { y.signum() };
    let u = Vector6::from_fn(|i, _| -g.gain[i] * sat(s[i] / g.boundary_layer[i]));
    // The layer is where expected: linear on 0, 1, 4, 5; saturated on 2, 3.
    for i in [0, 1, 4, 5] {
        assert!(s[i].abs() < g.boundary_layer[i]);
    }
    assert_eq!(u[2], -g.gain[2] * s[2].signum());
    assert_eq!(u[3], -g.gain[3] * s[3].signum());
    let v = -e_dot.component_mul(&g.lambda);
    let cables = CableState::new(&robot.geometry, &pose);
    let f_ext = regressor(&robot, &cables, &e_dot, &v) * truth() + u;
    let w = produced(&pose, &out.torque);
    assert!((w - f_ext).norm() < 1e-9 * f_ext.norm(), "{w} vs {f_ext}");
    assert_eq!(out.chi_hat_rate, ParameterVector::zeros());
}

/// Each law with exact estimates at rest at x0 stays there (to round-off).
#[test]
fn every_law_holds_the_rest_pose_with_exact_estimates() {
    let x0 = cogiro_trajectory().poses[0];
    for law in [Law::AdaptiveNtsm, Law::ComputedTorque, Law::SlidingMode] {
        let mut lp =
            ClosedLoop::new(plant(x0, Vector6::zeros()), config(law, truth()), 0.0).unwrap();
        let mut worst: f64 = 0.0;
        for _ in 0..1000 {
            let s = lp.sample(H).unwrap();
            assert_eq!(s.control.tension_status, TensionStatus::Feasible);
            lp.advance(&s, H).unwrap();
            worst = worst.max((lp.plant.pose() - x0).amax());
        }
        assert!(worst < 1e-9, "{law:?}: drift {worst:e}");
    }
}

/// The baselines do not adapt: 1 s of the 20 %-off model under the weight
/// leaves chi_hat at its start value, while the NTSM moves it; the PID's
/// integral grows with the sag (positive e_z integrates, the law pushes up).
#[test]
fn the_baselines_keep_the_start_estimate() {
    let x0 = cogiro_trajectory().poses[0];
    let start = truth() * 0.8;
    for law in [Law::AdaptiveNtsm, Law::ComputedTorque, Law::SlidingMode] {
        let mut lp = ClosedLoop::new(plant(x0, Vector6::zeros()), config(law, start), 0.0).unwrap();
        for _ in 0..1000 {
            let s = lp.sample(H).unwrap();
            lp.advance(&s, H).unwrap();
        }
        let moved = (lp.controller.chi_hat() - start).amax();
        match law {
            Law::AdaptiveNtsm => assert!(moved > 0.0),
            _ => assert_eq!(moved, 0.0, "{law:?}"),
        }
        let z = lp.controller.error_integral();
        match law {
            // Too little modelled weight: the platform sags, e_z < 0.
            Law::ComputedTorque => assert!(z[2] < 0.0, "{z}"),
            _ => assert_eq!(*z, Vector6::zeros(), "{law:?}"),
        }
    }
}

/// Bad choices and gains, refused by name whichever law runs.
#[test]
fn bad_law_parameters_are_refused_by_name() {
    let bad = |edit: &dyn Fn(&mut ControllerConfig), name: &str| {
        for law in [Law::AdaptiveNtsm, Law::ComputedTorque, Law::SlidingMode] {
            let mut c = config(law, truth());
            edit(&mut c);
            match AdaptiveNtsm::new(c) {
                Err(ControlError::InvalidParameter(p)) => {
                    assert_eq!(p.name, name, "{law:?}: {p}")
                }
                other => panic!("{law:?}, {name}: {:?}", other.map(|_| ())),
            }
        }
    };
    bad(&|c| c.law.code = 3, "law");
    bad(&|c| c.law.code = -1, "law");
    bad(&|c| c.law.computed_torque.kp[1] = 0.0, "Kp[2]");
    bad(&|c| c.law.computed_torque.kd[5] = -1.0, "Kd[6]");
    bad(&|c| c.law.computed_torque.ki[0] = f64::NAN, "Ki[1]");
    bad(&|c| c.law.computed_torque.ki[2] = -1.0, "Ki[3]");
    // Routh-Hurwitz: s^3 + Kd s^2 + Kp s + Ki is unstable for Ki >= Kd Kp.
    bad(
        &|c| {
            c.law.computed_torque.kd[3] = 10.0;
            c.law.computed_torque.kp[3] = 100.0;
            c.law.computed_torque.ki[3] = 1000.0;
        },
        "Ki[4]",
    );
    bad(&|c| c.law.sliding_mode.lambda[2] = 0.0, "smc_lambda[3]");
    bad(&|c| c.law.sliding_mode.gain[4] = -5.0, "smc_gain[5]");
    bad(
        &|c| c.law.sliding_mode.boundary_layer[0] = 0.0,
        "boundary_layer[1]",
    );
    bad(
        &|c| c.law.sliding_mode.boundary_layer[5] = f64::INFINITY,
        "boundary_layer[6]",
    );
    // Just inside the Routh-Hurwitz bound is accepted.
    let mut c = config(Law::ComputedTorque, truth());
    c.law.computed_torque.kd[3] = 10.0;
    c.law.computed_torque.kp[3] = 100.0;
    c.law.computed_torque.ki[3] = 999.0;
    AdaptiveNtsm::new(c).unwrap();
}

/// A changed baseline gain is checked with the rest and applied whole, or
/// not at all; the PID's integral survives serialization (an FMU state).
#[test]
fn tunable_baseline_gains_and_the_integral_round_trip() {
    let x0 = cogiro_trajectory().poses[0];
    let mut ctrl = AdaptiveNtsm::new(config(Law::ComputedTorque, truth() * 0.8)).unwrap();
    let pose = x0 + Vector6::new(0.0, 0.0, -0.002, 0.0, 0.0, 0.0);
    let out = ctrl.compute(0.1, &pose, &Vector6::zeros());
    ctrl.advance(&out, H).unwrap();
    let bytes = postcard::to_allocvec(&ctrl).unwrap();
    let restored: AdaptiveNtsm = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(restored, ctrl);
    assert_eq!(restored.error_integral()[2], (pose[2] - x0[2]) * H);
    assert!(restored.error_integral()[2] < 0.0);

    let before = ctrl.config().clone();
    let mut ct = before.law.computed_torque.clone();
    ct.kp[0] *= 2.0;
    let mut sm = before.law.sliding_mode.clone();
    sm.boundary_layer[0] = 0.0;
    assert!(ctrl
        .set_tunable(before.gains.clone(), ct.clone(), sm)
        .is_err());
    assert_eq!(*ctrl.config(), before, "half applied");
    ctrl.set_tunable(
        before.gains.clone(),
        ct.clone(),
        before.law.sliding_mode.clone(),
    )
    .unwrap();
    assert_eq!(ctrl.config().law.computed_torque, ct);
}

//! The control law of one update against the paper's equations written out
//! with `powf` (eqs. (36), (49)-(52), corrected signs of docs/model.md), the
//! regressor from `dynamics::regressor` (checked against Newton-Euler in
//! tests/dynamics.rs) and the winch motion from the cable Jacobian (checked
//! against finite differences in tests/kinematics.rs), and the signs the
//! adaptation must have: a sinking platform raises the mass estimate, a
//! rising one lowers it.

use cogiro::control::{AdaptiveNtsm, ControlOutput, ControllerConfig};
use cogiro::dynamics::{parameter_vector, regressor};
use cogiro::kinematics::CableState;
use cogiro::preset::{
    cogiro_paper_gains, cogiro_robot, cogiro_trajectory, controller_config, ControllerGains,
    ParameterVector, TrajectorySpec,
};
use cogiro::tension::TensionStatus;
use nalgebra::Vector6;

/// x0 -> x0: the desired motion is x0 at rest at every t.
fn hold_x0() -> TrajectorySpec {
    let mut spec = cogiro_trajectory();
    spec.poses.truncate(1);
    spec.poses.push(spec.poses[0]);
    spec
}

/// An estimate away from the truth in every entry (10 % to 30 % off), so that
/// no column of the regressor multiplies a zero.
fn estimate() -> ParameterVector {
    let robot = cogiro_robot();
    let truth = parameter_vector(&robot.platform, &robot.winches);
    ParameterVector::from_fn(|k, _| truth[k] * (0.7 + 0.6 * ((k * 7) % 11) as f64 / 11.0))
}

fn controller(gains: ControllerGains) -> AdaptiveNtsm {
    AdaptiveNtsm::new(ControllerConfig {
        model: cogiro_robot(),
        gains,
        chi_hat_start: estimate(),
        trajectory: hold_x0(),
        feedback: controller_config().feedback,
        law: cogiro::preset::controller_config().law,
    })
    .unwrap()
}

/// |x|^p sign(x) with `powf`, 0 at 0.
fn signed_pow(x: f64, p: f64) -> f64 {
    if x == 0.0 {
        0.0
    } else {
        x.abs().powf(p) * x.signum()
    }
}

/// The update at x0 + e with rates e_dot, checked against the equations.
fn check_update(gains: &ControllerGains, e: Vector6<f64>, e_dot: Vector6<f64>) -> ControlOutput {
    let ctrl = controller(gains.clone());
    let robot = cogiro_robot();
    let x0 = cogiro_trajectory().poses[0];
    let pose = x0 + e;
    // e as the pose carries it (x0 + e - x0 rounds).
    let e = pose - x0;
    let out = ctrl.compute(0.5, &pose, &e_dot);
    let ControllerGains {
        beta,
        gamma,
        rho,
        k1,
        k2,
        lambda,
    } = gains;

    // (36) s = e + beta |e_dot|^gamma sign(e_dot)
    let s = Vector6::from_fn(|i, _| e[i] + beta * signed_pow(e_dot[i], *gamma));
    // (50) v = x_d_ddot - 1/(beta gamma) |e_dot|^(2 - gamma) sign(e_dot), x_d_ddot = 0
    let v = Vector6::from_fn(|i, _| -signed_pow(e_dot[i], 2.0 - gamma) / (beta * gamma));
    // (51) u_s = -K1 s - K2 |s|^rho sign(s)
    let u_s = Vector6::from_fn(|i, _| -k1[i] * s[i] - k2[i] * signed_pow(s[i], *rho));

    let close = |a: &Vector6<f64>, b: &Vector6<f64>, what: &str| {
        let scale = b.amax().max(1e-12);
        assert!((a - b).amax() <= 1e-12 * scale, "{what}: {a} vs {b}");
    };
    assert_eq!(out.tracking_error, e);
    assert_eq!(out.error_rate, e_dot);
    close(&out.sliding_variable, &s, "s");
    assert_eq!(out.tension_status, TensionStatus::Feasible);

    // (49) F_ext = Phi(x, x_dot, v) chi_hat + u_s must be what the torques
    // produce: -J^T R^-1 Gamma = F_ext.
    let cables = CableState::new(&robot.geometry, &pose);
    let phi = regressor(&robot, &cables, &e_dot, &v);
    let chi_hat = estimate();
    let f_ext = phi * chi_hat + u_s;
    let ratio = &robot.winches.ratio;
    let produced = -cables.jacobian.transpose() * out.torque.component_div(ratio);
    assert!(
        (produced - f_ext).norm() < 1e-9 * f_ext.norm(),
        "-J^T R^-1 Gamma = {produced} vs F_ext = {f_ext}"
    );
    // The commanded tensions carry the platform part, within the limits:
    // -J^T t = Phi_p chi_hat_p + u_s.
    let phi_p = phi.fixed_columns::<10>(0);
    let platform_wrench = phi_p * chi_hat.fixed_rows::<10>(0) + u_s;
    let carried = -cables.jacobian.transpose() * out.tension_command;
    assert!(
        (carried - platform_wrench).norm() < 1e-9 * platform_wrench.norm(),
        "-J^T t = {carried} vs {platform_wrench}"
    );
    let limits = &robot.tension_limits;
    assert!(out
        .tension_command
        .iter()
        .all(|&t| t >= limits.min && t <= limits.max));
    // Winch by winch: Gamma_i = r_i t_i - (I_a q_ddot + F_v q_dot + F_c sigma(q_dot))_i,
    // q_dot = L_dot / r, q_ddot = (J v + J_dot x_dot) / r, sigma = tanh(q_dot / friction_speed).
    let q_dot = cables.jacobian * e_dot;
    let q_ddot = cables.jacobian * v + cables.jacobian_rate_times_velocity(&e_dot);
    for i in 0..8 {
        let (qd, qdd) = (q_dot[i] / ratio[i], q_ddot[i] / ratio[i]);
        let winch = chi_hat[10 + i] * qdd
            + chi_hat[18 + i] * qd
            + chi_hat[26 + i] * (qd / robot.friction_speed).tanh();
        let expected = ratio[i] * out.tension_command[i] - winch;
        assert!(
            (out.torque[i] - expected).abs() < 1e-9 * expected.abs().max(1.0),
            "Gamma_{} = {} vs {expected}",
            i + 1,
            out.torque[i]
        );
    }

    // (52) corrected: chi_hat_dot = -beta gamma Lambda Phi^T (|e_dot|^(gamma - 1) o s).
    let y = Vector6::from_fn(|i, _| e_dot[i].abs().powf(gamma - 1.0) * s[i]);
    let rate = (phi.transpose() * y).component_mul(lambda) * -(beta * gamma);
    let scale = rate.amax();
    assert!(scale > 0.0);
    for k in 0..rate.len() {
        assert!(
            (out.chi_hat_rate[k] - rate[k]).abs() <= 1e-9 * scale,
            "chi_hat_dot[{k}] = {} vs {}",
            out.chi_hat_rate[k],
            rate[k]
        );
    }
    out
}

#[test]
fn one_update_is_the_papers_law_with_the_square_root_power() {
    // gamma = 1.5 of Table 6: |e_dot|^(gamma - 1) is a square root.
    let gains = cogiro_paper_gains();
    assert_eq!(gains.gamma, 1.5);
    let e = Vector6::new(0.004, -0.003, -0.006, 0.002, -0.001, 0.003);
    let e_dot = Vector6::new(-0.02, 0.015, -0.03, 0.01, 0.0, -0.012);
    check_update(&gains, e, e_dot);
}

#[test]
fn one_update_is_the_papers_law_with_another_power() {
    // gamma = 1.7: the general power, and every entry of e_dot non-zero.
    let mut gains = cogiro_paper_gains();
    gains.gamma = 1.7;
    gains.beta = 0.8;
    gains.rho = 0.5;
    let e = Vector6::new(-0.005, 0.002, 0.004, -0.002, 0.003, -0.001);
    let e_dot = Vector6::new(0.03, -0.01, 0.02, -0.015, 0.01, 0.02);
    check_update(&gains, e, e_dot);
}

/// The update at x0 + e with rates e_dot, adapting the mass alone.
fn mass_rate(e_z: f64, e_dot_z: f64) -> (f64, ControlOutput, AdaptiveNtsm) {
    let mut gains = cogiro_paper_gains();
    let lambda_mass = gains.lambda[9];
    gains.lambda = ParameterVector::zeros();
    gains.lambda[9] = lambda_mass;
    let ctrl = controller(gains);
    let x0 = cogiro_trajectory().poses[0];
    let e = Vector6::new(0.0, 0.0, e_z, 0.0, 0.0, 0.0);
    let e_dot = Vector6::new(0.0, 0.0, e_dot_z, 0.0, 0.0, 0.0);
    let out = ctrl.compute(0.5, &(x0 + e), &e_dot);
    (out.chi_hat_rate[9], out, ctrl)
}

#[test]
fn a_sinking_platform_raises_the_mass_estimate_and_a_rising_one_lowers_it() {
    // Below x0 and sinking, the model holds too little weight: M_hat must
    // grow; above and rising, shrink. Only the mass adapts (Lambda = 0 else).
    let (down, out, mut ctrl) = mass_rate(-0.01, -0.02);
    assert!(down > 0.0, "sinking: M_hat_dot = {down}");
    let (up, _, _) = mass_rate(0.01, 0.02);
    assert!(up < 0.0, "rising: M_hat_dot = {up}");
    assert!(out
        .chi_hat_rate
        .iter()
        .enumerate()
        .all(|(k, &r)| k == 9 || r == 0.0));
    // advance integrates the rate: chi_hat += h chi_hat_dot (explicit Euler).
    let before = *ctrl.chi_hat();
    let h = 1e-3;
    ctrl.advance(&out, h).unwrap();
    let after = *ctrl.chi_hat();
    assert_eq!(after[9], before[9] + down * h);
    assert!(after[9] > before[9]);
    assert!((0..after.len()).all(|k| k == 9 || after[k] == before[k]));
}

#[test]
fn the_sliding_correction_opposes_the_error() {
    // Exact estimates, the platform 1 cm too high at rest: the torques must
    // ask for less upward force than the weight at that pose, by
    // K1 s + K2 |s|^rho at s = e, and along z only.
    let robot = cogiro_robot();
    let truth = parameter_vector(&robot.platform, &robot.winches);
    let gains = cogiro_paper_gains();
    let ctrl = AdaptiveNtsm::new(ControllerConfig {
        model: robot.clone(),
        gains: gains.clone(),
        chi_hat_start: truth,
        trajectory: hold_x0(),
        feedback: controller_config().feedback,
        law: cogiro::preset::controller_config().law,
    })
    .unwrap();
    let x0 = cogiro_trajectory().poses[0];
    let e = Vector6::new(0.0, 0.0, 0.01, 0.0, 0.0, 0.0);
    let high = ctrl.compute(0.5, &(x0 + e), &Vector6::zeros());
    let cables = CableState::new(&robot.geometry, &(x0 + e));
    let produced: Vector6<f64> =
        -cables.jacobian.transpose() * high.torque.component_div(&robot.winches.ratio);
    // The gravity load at the same pose, from the regressor at rest.
    let weight = regressor(&robot, &cables, &Vector6::zeros(), &Vector6::zeros()) * truth;
    let correction = produced - weight;
    let expected_z = -gains.k1[2] * 0.01 - gains.k2[2] * 0.01f64.powf(gains.rho);
    assert!(
        (correction[2] - expected_z).abs() < 1e-9 * weight[2],
        "{correction}"
    );
    assert!(correction[2] < 0.0);
    // Nothing else: s has no other entry.
    assert!(correction.fixed_rows::<2>(0).amax() < 1e-9 * weight[2]);
    assert!(correction.fixed_rows::<3>(3).amax() < 1e-9 * weight[2]);
}

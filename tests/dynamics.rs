//! Dynamics: the regressor against an independent Newton-Euler computation,
//! A_eq positive definite, energy conservation of the free platform, and the
//! forward dynamics consistent with the inverse (regressor) model.

use cogiro::dynamics::{
    forward_dynamics, parameter_vector, platform_force, platform_mass_matrix, platform_regressor,
    platform_regressor_with, regressor, ForwardDynamics, ForwardModel, Inputs,
    OperationalSpaceModel, PlatformRegressor, PlatformState, WinchFactors,
};
use cogiro::kinematics::{rotation, CableState};
use cogiro::ode::{Integrator, Solver, Tolerance};
use cogiro::preset::{cogiro_robot, CableVector, InertialParameters, RobotParameters};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3, Vector6};
use proptest::prelude::*;

fn workspace_pose() -> impl Strategy<Value = Vector6<f64>> {
    (
        -3.5..3.5f64,
        -2.5..2.5f64,
        1.2..2.5f64,
        -0.3..0.3f64,
        -0.3..0.3f64,
        -0.9..0.9f64,
    )
        .prop_map(|(x, y, z, a, b, c)| Vector6::new(x, y, z, a, b, c))
}

fn six(range: f64) -> impl Strategy<Value = Vector6<f64>> {
    prop::array::uniform6(-range..range).prop_map(Vector6::from)
}

/// [`forward_dynamics`] of `robot` with its unloaded platform at the pose
/// of `cables` and the rates `velocity`.
fn forward(
    robot: &RobotParameters,
    cables: &CableState,
    velocity: &Vector6<f64>,
    torque: &CableVector,
    disturbance: &Vector6<f64>,
) -> ForwardDynamics {
    let factors = WinchFactors::new(robot);
    let model = ForwardModel {
        robot,
        factors: &factors,
        platform: &robot.platform,
    };
    let inputs = Inputs {
        torque,
        disturbance,
    };
    forward_dynamics(&model, &PlatformState::new(cables, velocity), &inputs).unwrap()
}

/// Newton-Euler written about the centre of mass, independently of the
/// regressor's origin-based form: F = M a_G, N_G = I_G alpha + omega x I_G omega,
/// with I_G = I_p + M \[S\]x \[S\]x (the parallel-axis theorem of section 2.2).
fn newton_euler_about_com(
    params: &InertialParameters,
    pose: &Vector6<f64>,
    velocity: &Vector6<f64>,
    acceleration: &Vector6<f64>,
    gravity: &Vector3<f64>,
) -> Vector6<f64> {
    let angles = pose.fixed_rows::<3>(3).into_owned();
    let r = rotation(&angles);
    // Angular velocity and acceleration from finite differences of R, so that
    // nothing of the Euler-rate map of the library is reused.
    let h = 1e-5;
    let rot_at = |s: f64| {
        let a = angles
            + velocity.fixed_rows::<3>(3) * s
            + acceleration.fixed_rows::<3>(3) * (0.5 * s * s);
        rotation(&a)
    };
    let omega_at = |s: f64| {
        let w = (rot_at(s + h) - rot_at(s - h)) / (2.0 * h) * rot_at(s).transpose();
        Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)])
    };
    let omega = omega_at(0.0);
    let alpha = (omega_at(h) - omega_at(-h)) / (2.0 * h);
    let mass = params.mass();
    let s = params.first_moment() / mass;
    let c = r * s;
    let a_origin = acceleration.fixed_rows::<3>(0).into_owned();
    let a_com = a_origin + alpha.cross(&c) + omega.cross(&omega.cross(&c));
    let force = (a_com - gravity) * mass;
    let s_x = s.cross_matrix();
    let inertia_com = r * (params.inertia() + s_x * s_x * mass) * r.transpose();
    let moment_com = inertia_com * alpha + omega.cross(&(inertia_com * omega));
    let moment_origin = moment_com + c.cross(&force);
    // Euler-rate coordinates: the moment is mapped by T^T, T from omega = T phi_dot.
    let t = CableState::new(&cogiro_robot().geometry, pose).euler_rate;
    let n = t.transpose() * moment_origin;
    Vector6::new(force[0], force[1], force[2], n[0], n[1], n[2])
}

/// A(x) of eq. (12) block by block, E^T [[M I, -\[R MS\]x], [\[R MS\]x, R I_p R^T]] E.
fn block_mass_matrix(params: &InertialParameters, cables: &CableState) -> nalgebra::Matrix6<f64> {
    let r = cables.rotation;
    let ms_x = (r * params.first_moment()).cross_matrix();
    let inertia = r * params.inertia() * r.transpose();
    let mut inner = nalgebra::Matrix6::zeros();
    inner
        .fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * params.mass()));
    inner.fixed_view_mut::<3, 3>(0, 3).copy_from(&-ms_x);
    inner.fixed_view_mut::<3, 3>(3, 0).copy_from(&ms_x);
    inner.fixed_view_mut::<3, 3>(3, 3).copy_from(&inertia);
    let mut e = nalgebra::Matrix6::identity();
    e.fixed_view_mut::<3, 3>(3, 3).copy_from(&cables.euler_rate);
    e.transpose() * inner * e
}

/// Phi_p written with whole matrices: omega = T phi_dot and
/// alpha = T phi_ddot + T_dot phi_dot, every block a plain matrix product
/// (the form of the controller before it took the angular rates at hand).
fn straightforward_platform_regressor(
    cables: &CableState,
    velocity: &Vector6<f64>,
    acceleration: &Vector6<f64>,
    gravity: &Vector3<f64>,
) -> PlatformRegressor {
    let t = &cables.euler_rate;
    let rates = velocity.fixed_rows::<3>(3).into_owned();
    let omega = t * rates;
    let alpha = t * acceleration.fixed_rows::<3>(3) + cables.trig.rate_bias(&rates);
    let accel_minus_g = acceleration.fixed_rows::<3>(0) - gravity;
    let r = &cables.rotation;
    let omega_p = r.transpose() * omega;
    let alpha_p = r.transpose() * alpha;
    let inertia_map = |w: &Vector3<f64>| {
        SMatrix::<f64, 3, 6>::new(
            w[0], w[1], w[2], 0.0, 0.0, 0.0, //
            0.0, w[0], 0.0, w[1], w[2], 0.0, //
            0.0, 0.0, w[0], 0.0, w[1], w[2],
        )
    };
    let inertia_block =
        r * (inertia_map(&alpha_p) + omega_p.cross_matrix() * inertia_map(&omega_p));
    let moment_block = (alpha.cross_matrix() + omega.cross_matrix() * omega.cross_matrix()) * r;
    let mut phi = PlatformRegressor::zeros();
    phi.fixed_view_mut::<3, 3>(0, 6).copy_from(&moment_block);
    phi.fixed_view_mut::<3, 1>(0, 9).copy_from(&accel_minus_g);
    phi.fixed_view_mut::<3, 6>(3, 0)
        .copy_from(&(t.transpose() * inertia_block));
    phi.fixed_view_mut::<3, 3>(3, 6)
        .copy_from(&(t.transpose() * (-accel_minus_g.cross_matrix() * r)));
    phi
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// The regressor from the angular rates at hand is the whole-matrix one
    /// bit for bit (T's zeros and ones only ever added or multiplied exactly).
    /// Same helpers on both sides (the rotation, T, `rate_bias`): this pins
    /// the rewriting, not the physics; `platform_regressor_equals_newton_euler`
    /// is the independent check.
    #[test]
    fn platform_regressor_with_rates_is_the_matrix_form_bit_for_bit(pose in workspace_pose(), v in six(1.0), a in six(2.0)) {
        let robot = cogiro_robot();
        let cables = CableState::new(&robot.geometry, &pose);
        let reference = straightforward_platform_regressor(&cables, &v, &a, &robot.gravity);
        let ours = platform_regressor_with(&cables, &cables.angular_rates(&v), &a, &robot.gravity);
        let bits = |m: &PlatformRegressor| m.map(f64::to_bits);
        prop_assert_eq!(bits(&ours), bits(&reference));
        prop_assert_eq!(bits(&platform_regressor(&cables, &v, &a, &robot.gravity)), bits(&reference));
    }

    #[test]
    fn platform_regressor_equals_newton_euler(pose in workspace_pose(), v in six(1.0), a in six(2.0), loaded: bool) {
        let robot = cogiro_robot();
        let params = if loaded { robot.platform_with_payload } else { robot.platform };
        let cables = CableState::new(&robot.geometry, &pose);
        let phi = platform_regressor(&cables, &v, &a, &robot.gravity);
        let by_regressor = phi * params.0;
        let direct = newton_euler_about_com(&params, &pose, &v, &a, &robot.gravity);
        let scale = direct.norm().max(1.0);
        prop_assert!((by_regressor - direct).norm() < 1e-6 * scale, "{by_regressor} vs {direct}");
        let fast = platform_force(&params, &cables, &v, &a, &robot.gravity);
        prop_assert!((fast - by_regressor).norm() < 1e-9 * scale);
    }

    #[test]
    fn full_regressor_equals_operational_space_model(pose in workspace_pose(), v in six(0.5), a in six(1.0)) {
        let robot = cogiro_robot();
        let cables = CableState::new(&robot.geometry, &pose);
        let chi = parameter_vector(&robot.platform, &robot.winches);
        let lhs = regressor(&robot, &cables, &v, &a) * chi;
        let model = OperationalSpaceModel::new(&robot.platform, &robot.winches, &robot.gravity, robot.friction_speed, &cables, &v);
        let rhs = model.inertia * a + model.bias();
        prop_assert!((lhs - rhs).norm() < 1e-9 * rhs.norm().max(1.0));
    }

    #[test]
    fn equivalent_inertia_is_symmetric_positive_definite(pose in workspace_pose(), loaded: bool) {
        let robot = cogiro_robot();
        let params = if loaded { robot.platform_with_payload } else { robot.platform };
        let cables = CableState::new(&robot.geometry, &pose);
        let model = OperationalSpaceModel::new(&params, &robot.winches, &robot.gravity, robot.friction_speed, &cables, &Vector6::zeros());
        let a = model.inertia;
        // Against A + J^T R^-1 I_a R^-1 J rebuilt from the same rotation, T
        // and J (the block formula of A(x) and the product with the diagonal
        // of I_a / r^2): a check of the assembly; `equivalent_inertia_is_the_kinetic_energy`
        // is the independent one.
        let w = &robot.winches;
        let d = nalgebra::SMatrix::<f64, 8, 8>::from_diagonal(&w.inertia.component_div(&w.ratio.component_mul(&w.ratio)));
        let expected = block_mass_matrix(&params, &cables) + cables.jacobian.transpose() * d * cables.jacobian;
        prop_assert!((a - expected).amax() < 1e-12 * a.amax(), "{a} vs {expected}");
        let eig = a.symmetric_eigen().eigenvalues;
        prop_assert!(eig.min() > 1.0, "eigenvalues {eig}");
        // The winches add inertia: A_eq - A is positive semi-definite.
        let extra = (a - platform_mass_matrix(&params, &cables)).symmetric_eigen().eigenvalues;
        prop_assert!(extra.min() > -1e-9, "winch part {extra}");
    }

    #[test]
    fn forward_dynamics_inverts_the_regressor(pose in workspace_pose(), v in six(0.5), tau in prop::array::uniform8(20.0..60.0f64), fd in six(50.0)) {
        let robot = cogiro_robot();
        let cables = CableState::new(&robot.geometry, &pose);
        let torque = CableVector::from(tau);
        let out = forward(&robot, &cables, &v, &torque, &fd);
        // Phi(x, x_dot, x_ddot) chi = F_ext + E^T F_d with F_ext = -J^T R^-1 Gamma.
        let chi = parameter_vector(&robot.platform, &robot.winches);
        let lhs = regressor(&robot, &cables, &v, &out.acceleration) * chi;
        let f_ext = -cables.jacobian.transpose() * torque.component_div(&robot.winches.ratio);
        let rhs = f_ext + cogiro::dynamics::generalised_force(&cables, &fd);
        prop_assert!((lhs - rhs).norm() < 1e-9 * rhs.norm().max(1.0));
        // The tensions are the ones the platform feels: Phi_p chi_p = -J^T t + E^T F_d.
        let platform_side = platform_force(&robot.platform, &cables, &v, &out.acceleration, &robot.gravity);
        let cable_side = -cables.jacobian.transpose() * out.tensions + cogiro::dynamics::generalised_force(&cables, &fd);
        prop_assert!((platform_side - cable_side).norm() < 1e-9 * platform_side.norm().max(1.0));
    }
}

/// Kinetic energy of platform and winches at (x, x_dot), from positions
/// only: the centre of mass p + R S and the rotation by central differences
/// along x_dot (v_G, omega from R_dot R^T), 1/2 M |v_G|^2 + 1/2 omega^T I_G omega
/// with I_G by the parallel-axis theorem, and the winches' 1/2 I_a (L_dot / r)^2
/// with L_dot from the cable lengths |p + R b_i - a_i|. Nothing of the
/// library's Euler-rate map, Jacobian or inertia matrices is used.
fn kinetic_energy(
    robot: &RobotParameters,
    params: &InertialParameters,
    pose: &Vector6<f64>,
    velocity: &Vector6<f64>,
) -> f64 {
    let h = 1e-6;
    let at = |s: f64| {
        let x = pose + velocity * s;
        (
            rotation(&x.fixed_rows::<3>(3).into_owned()),
            x.fixed_rows::<3>(0).into_owned(),
        )
    };
    let ((r_plus, p_plus), (r_minus, p_minus), (r, _)) = (at(h), at(-h), at(0.0));
    let mass = params.mass();
    let s = params.first_moment() / mass;
    let v_com = ((p_plus + r_plus * s) - (p_minus + r_minus * s)) / (2.0 * h);
    let w = (r_plus - r_minus) / (2.0 * h) * r.transpose();
    let omega = Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
    let s_x = s.cross_matrix();
    let inertia_com = r * (params.inertia() + s_x * s_x * mass) * r.transpose();
    let g = &robot.geometry;
    let length = |(r, p): &(Matrix3<f64>, Vector3<f64>), i: usize| {
        (p + r * g.platform_points[i] - g.base_points[i]).norm()
    };
    let (plus, minus) = (at(h), at(-h));
    let winches: f64 = (0..8)
        .map(|i| {
            let q_dot = (length(&plus, i) - length(&minus, i)) / (2.0 * h) / robot.winches.ratio[i];
            0.5 * robot.winches.inertia[i] * q_dot * q_dot
        })
        .sum();
    0.5 * mass * v_com.norm_squared() + 0.5 * omega.dot(&(inertia_com * omega)) + winches
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// A_eq is the matrix of the kinetic energy, 1/2 x_dot^T A_eq x_dot = T,
    /// with T from finite differences of positions: the independent check of
    /// A(x) and of the winches' J^T R^-1 I_a R^-1 J beside the block-formula
    /// tests (which rebuild A_eq from the same rotation, T and J).
    #[test]
    fn equivalent_inertia_is_the_kinetic_energy(pose in workspace_pose(), v in six(1.0), loaded: bool) {
        let robot = cogiro_robot();
        let params = if loaded { robot.platform_with_payload } else { robot.platform };
        let cables = CableState::new(&robot.geometry, &pose);
        let model = OperationalSpaceModel::new(&params, &robot.winches, &robot.gravity, robot.friction_speed, &cables, &v);
        let quadratic = 0.5 * v.dot(&(model.inertia * v));
        let energy = kinetic_energy(&robot, &params, &pose, &v);
        prop_assert!((quadratic - energy).abs() < 1e-7 * energy, "1/2 x_dot^T A_eq x_dot = {quadratic} vs T = {energy}");
    }
}

#[test]
fn static_torques_are_ratio_times_tension() {
    // At rest (no friction, no acceleration) the motor torque balances the
    // tension: Gamma = r t, the sign convention of the FMU interface.
    let robot = cogiro_robot();
    let pose = Vector6::new(0.0, 0.0, 1.296, 0.0, 0.0, 0.0);
    let cables = CableState::new(&robot.geometry, &pose);
    let weight = platform_force(
        &robot.platform,
        &cables,
        &Vector6::zeros(),
        &Vector6::zeros(),
        &robot.gravity,
    );
    // Tensions holding the platform: minimum-norm solution of -J^T t = weight.
    let w = cables.wrench_matrix();
    let t = w.transpose() * (w * w.transpose()).try_inverse().unwrap() * weight;
    let torque = robot.winches.ratio.component_mul(&t);
    let out = forward(
        &robot,
        &cables,
        &Vector6::zeros(),
        &torque,
        &Vector6::zeros(),
    );
    assert!(out.acceleration.norm() < 1e-9, "{}", out.acceleration);
    assert!((out.tensions - t).norm() < 1e-9 * t.norm());
    // Weight is carried upwards: the z-component of the cable force is +M g.
    assert!((weight[2] - 79.0 * 9.81).abs() < 1e-9);
}

#[test]
fn more_torque_winds_the_cables_in() {
    // Adding torque on every winch (winding in) must lift the platform.
    let robot = cogiro_robot();
    let pose = Vector6::new(0.0, 0.0, 1.296, 0.0, 0.0, 0.0);
    let cables = CableState::new(&robot.geometry, &pose);
    let base = forward(
        &robot,
        &cables,
        &Vector6::zeros(),
        &CableVector::repeat(20.0),
        &Vector6::zeros(),
    );
    let more = forward(
        &robot,
        &cables,
        &Vector6::zeros(),
        &CableVector::repeat(25.0),
        &Vector6::zeros(),
    );
    assert!(more.acceleration[2] > base.acceleration[2] + 1e-3);
    // And the cables shorten faster: J x_ddot decreases.
    assert!((cables.jacobian * (more.acceleration - base.acceleration)).max() < 0.0);
}

#[test]
fn free_platform_conserves_energy() {
    // No cables, no winches, only gravity: E = 1/2 x_dot^T A x_dot - g^T (M p + R MS)
    // must be conserved. A wrong Coriolis sign or a wrong T_dot breaks this.
    let robot = cogiro_robot();
    let params = robot.platform_with_payload;
    let gravity = robot.gravity;
    let energy = |y: &SVector<f64, 12>| {
        let pose = y.fixed_rows::<6>(0).into_owned();
        let vel = y.fixed_rows::<6>(6).into_owned();
        let cables = CableState::new(&robot.geometry, &pose);
        let a = platform_mass_matrix(&params, &cables);
        let p = pose.fixed_rows::<3>(0).into_owned();
        let r: Matrix3<f64> = cables.rotation;
        0.5 * vel.dot(&(a * vel)) - gravity.dot(&(p * params.mass() + r * params.first_moment()))
    };
    let rhs = |_t: f64, y: &SVector<f64, 12>| -> Result<SVector<f64, 12>, String> {
        let pose = y.fixed_rows::<6>(0).into_owned();
        let vel = y.fixed_rows::<6>(6).into_owned();
        let cables = CableState::new(&robot.geometry, &pose);
        let a = platform_mass_matrix(&params, &cables);
        let bias = platform_force(&params, &cables, &vel, &Vector6::zeros(), &gravity);
        let acc = a.cholesky().ok_or("A not SPD")?.solve(&(-bias));
        let mut d = SVector::<f64, 12>::zeros();
        d.fixed_rows_mut::<6>(0).copy_from(&vel);
        d.fixed_rows_mut::<6>(6).copy_from(&acc);
        Ok(d)
    };
    let mut y = SVector::<f64, 12>::zeros();
    y.fixed_rows_mut::<6>(0)
        .copy_from(&Vector6::new(0.5, -0.3, 2.0, 0.1, -0.2, 0.3));
    y.fixed_rows_mut::<6>(6)
        .copy_from(&Vector6::new(0.3, 0.2, 1.0, 0.4, -0.3, 0.6));
    let e0 = energy(&y);
    let tol = Tolerance {
        relative: 1e-13,
        absolute: 1e-13,
    };
    let mut integrator = Integrator::new(Solver::DormandPrince, tol, 1e-3);
    let mut worst: f64 = 0.0;
    for k in 0..200 {
        let t0 = k as f64 * 0.01;
        y = integrator.integrate(rhs, t0, t0 + 0.01, &y, None).unwrap();
        worst = worst.max(((energy(&y) - e0) / e0).abs());
    }
    eprintln!("free platform: relative energy drift over 2 s = {worst:e}");
    assert!(worst < 1e-9, "relative energy drift {worst:e}");
    // The platform really moved and turned, so the test is not trivially true.
    assert!((y[2] - 2.0).abs() > 1.0 && y.fixed_rows::<3>(9).norm() > 0.1);
}

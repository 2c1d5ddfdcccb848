//! The full regressor Phi of eq. (24) and the parameter vector chi it
//! multiplies.

use super::{platform_regressor, Regressor, WinchFactors, WinchMotion};
use crate::kinematics::CableState;
use crate::preset::{
    CableVector, InertialParameters, ParameterVector, RobotParameters, WinchParameters, CABLES,
    PLATFORM_PARAMETERS,
};
use nalgebra::Vector6;

/// Phi(x, x_dot, x_ddot) of eq. (24), 6 x 34, with the corrected winch sign:
/// Phi = \[Phi_p | J^T R^-1 diag(q_ddot) | J^T R^-1 diag(q_dot) | J^T R^-1 diag(sigma)\].
pub fn regressor(
    robot: &RobotParameters,
    cables: &CableState,
    velocity: &Vector6<f64>,
    acceleration: &Vector6<f64>,
) -> Regressor {
    let jdot_xdot = cables.jacobian_rate_times_velocity(velocity);
    let motion = WinchMotion::new(
        &WinchFactors::new(robot),
        &cables.cable_speeds(velocity),
        &(cables.jacobian * acceleration + jdot_xdot),
    );
    let mut phi = Regressor::zeros();
    phi.fixed_view_mut::<6, PLATFORM_PARAMETERS>(0, 0)
        .copy_from(&platform_regressor(
            cables,
            velocity,
            acceleration,
            &robot.gravity,
        ));
    for i in 0..CABLES {
        let column = cables.jacobian.row(i).transpose() / robot.winches.ratio[i];
        let base = PLATFORM_PARAMETERS;
        phi.set_column(base + i, &(column * motion.acceleration[i]));
        phi.set_column(base + CABLES + i, &(column * motion.speed[i]));
        phi.set_column(base + 2 * CABLES + i, &(column * motion.friction_sign[i]));
    }
    phi
}

/// Stacks chi = \[chi_p; I_a; F_v; F_c\] (34 parameters) from the two halves.
pub fn parameter_vector(
    platform: &InertialParameters,
    winches: &WinchParameters,
) -> ParameterVector {
    let mut chi = ParameterVector::zeros();
    chi.fixed_rows_mut::<PLATFORM_PARAMETERS>(0)
        .copy_from(&platform.0);
    chi.fixed_rows_mut::<CABLES>(10).copy_from(&winches.inertia);
    chi.fixed_rows_mut::<CABLES>(18).copy_from(&winches.viscous);
    chi.fixed_rows_mut::<CABLES>(26).copy_from(&winches.coulomb);
    chi
}

/// Splits chi back into platform and winch parameters (the ratios come from `ratio`).
pub fn split_parameter_vector(
    chi: &ParameterVector,
    ratio: &CableVector,
) -> (InertialParameters, WinchParameters) {
    let platform = InertialParameters(chi.fixed_rows::<PLATFORM_PARAMETERS>(0).into_owned());
    let winches = WinchParameters {
        inertia: chi.fixed_rows::<CABLES>(10).into_owned(),
        viscous: chi.fixed_rows::<CABLES>(18).into_owned(),
        coulomb: chi.fixed_rows::<CABLES>(26).into_owned(),
        ratio: *ratio,
    };
    (platform, winches)
}

//! Computed-torque control with PID on the nominal model (law 1), the
//! standard baseline of cable-robot papers:
//!
//! - e = x - x_d, e_dot = x_dot - x_d_dot, z = int(e) dt (advanced by
//!   [`AdaptiveNtsm::advance`]);
//! - v = x_d_ddot - Kd e_dot - Kp e - Ki z;
//! - F_ext = Phi(x, x_dot, v) chi_hat, with chi_hat = `chi_hat_start` held
//!   (no adaptation), through the shared model-based path.
//!
//! With an exact model and no saturation, M(x) (x_ddot - v) = 0, so that
//! e_ddot + Kd e_dot + Kp e + Ki z = 0 per DOF (docs/controllers.md).

use nalgebra::Vector6;

use super::{AdaptiveNtsm, ControlOutput};
use crate::kinematics::CableState;

/// The computed-torque update of `controller` at `t` into `out`: its
/// sliding variable is 0 (the law has none) and its estimate rate 0.
pub(super) fn compute_into(
    controller: &AdaptiveNtsm,
    t: f64,
    pose: &Vector6<f64>,
    velocity: &Vector6<f64>,
    cables: &CableState,
    out: &mut ControlOutput,
) {
    let gains = &controller.config.law.computed_torque;
    let z = &controller.error_integral;
    controller.fixed_model_into(t, pose, velocity, cables, out, |desired, e, e_dot| {
        let v = Vector6::from_fn(|i, _| {
            desired.acceleration[i]
                - gains.kd[i] * e_dot[i]
                - gains.kp[i] * e[i]
                - gains.ki[i] * z[i]
        });
        (v, Vector6::zeros(), Vector6::zeros())
    });
}

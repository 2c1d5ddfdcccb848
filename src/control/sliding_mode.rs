//! Classical sliding mode control with a linear surface and a boundary layer
//! (law 2):
//!
//! - e = x - x_d, e_dot = x_dot - x_d_dot;
//! - s = e_dot + lambda e;
//! - v = x_d_ddot - lambda e_dot (the equivalent control's acceleration:
//!   s_dot = 0 for the nominal model);
//! - u = -k sat(s / phi), sat(y) = y for |y| <= 1, sign(y) beyond;
//! - F_ext = Phi(x, x_dot, v) chi_hat + u, with chi_hat = `chi_hat_start`
//!   held (no adaptation), through the shared model-based path.
//!
//! Inside the layer (|s| < phi) the switching term is the linear feedback
//! -(k / phi) s: the boundary layer trades the exact sliding for a bounded
//! error |s| <= phi (docs/controllers.md).

use nalgebra::Vector6;

use super::{AdaptiveNtsm, ControlOutput};
use crate::kinematics::CableState;

/// sat(y): y clamped to \[-1, 1\].
#[inline]
fn saturation(y: f64) -> f64 {
    y.clamp(-1.0, 1.0)
}

/// The sliding-mode update of `controller` at `t` into `out`: its sliding
/// variable is s = e_dot + lambda e, its estimate rate 0.
pub(super) fn compute_into(
    controller: &AdaptiveNtsm,
    t: f64,
    pose: &Vector6<f64>,
    velocity: &Vector6<f64>,
    cables: &CableState,
    out: &mut ControlOutput,
) {
    let gains = &controller.config.law.sliding_mode;
    controller.fixed_model_into(t, pose, velocity, cables, out, |desired, e, e_dot| {
        let s = Vector6::from_fn(|i, _| e_dot[i] + gains.lambda[i] * e[i]);
        let v = Vector6::from_fn(|i, _| desired.acceleration[i] - gains.lambda[i] * e_dot[i]);
        let u =
            Vector6::from_fn(|i, _| -gains.gain[i] * saturation(s[i] / gains.boundary_layer[i]));
        (v, u, s)
    });
}

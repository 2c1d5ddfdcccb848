//! The winches: the constants the dynamics divide by, inverted once, and
//! the winch motion (speeds, accelerations, smooth Coulomb signs) that the
//! platform motion imposes, eqs. (8)-(9) and (17).

use nalgebra::Vector6;

use crate::kinematics::CableState;
use crate::preset::{CableVector, RobotParameters, WinchParameters};

/// The winch constants the dynamics divide by, inverted once: 1 / r, the
/// reflected inertias I_a / r^2 and 1 / friction_speed. A plant's winches
/// are fixed, so it derives these once instead of dividing by them at every
/// right-hand side (five vector divisions each).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinchFactors {
    /// 1 / r \[rad/m\].
    pub inverse_ratio: CableVector,
    /// I_a / r^2 \[kg\]: a winch's share of A_eq along its cable.
    pub reflected_inertia: CableVector,
    /// 1 / friction_speed \[s/rad\].
    pub inverse_friction_speed: f64,
}

impl WinchFactors {
    /// The factors of `robot`'s winches and smooth Coulomb sign.
    pub fn new(robot: &RobotParameters) -> Self {
        Self::of(&robot.winches, robot.friction_speed)
    }

    /// The factors of `winches` and `friction_speed` \[rad/s\].
    pub fn of(winches: &WinchParameters, friction_speed: f64) -> Self {
        let ratio = &winches.ratio;
        Self {
            inverse_ratio: ratio.map(|r| 1.0 / r),
            reflected_inertia: CableVector::from_fn(|k, _| {
                winches.inertia[k] / (ratio[k] * ratio[k])
            }),
            inverse_friction_speed: 1.0 / friction_speed,
        }
    }
}

/// Winch speeds and accelerations from the platform motion, eqs. (8)-(9).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinchMotion {
    /// q_dot = R^-1 J x_dot \[rad/s\].
    pub speed: CableVector,
    /// q_ddot = R^-1 (J x_ddot + J_dot x_dot) \[rad/s^2\].
    pub acceleration: CableVector,
    /// sigma(q_dot), the smooth Coulomb sign.
    pub friction_sign: CableVector,
}

impl WinchMotion {
    /// Winch motion from J x_dot and J x_ddot + J_dot x_dot, with the
    /// winches' [`WinchFactors`] (1 / r, 1 / friction_speed).
    #[inline]
    pub fn new(
        factors: &WinchFactors,
        cable_speed: &CableVector,
        cable_acceleration: &CableVector,
    ) -> Self {
        let speed = cable_speed.component_mul(&factors.inverse_ratio);
        let acceleration = cable_acceleration.component_mul(&factors.inverse_ratio);
        // The smooth Coulomb sign tanh(q_dot / friction_speed) (docs/model.md)
        // of each winch, by the branch-free tanh of `crate::elementary`: all
        // lanes at once in vector registers.
        let friction_sign =
            crate::elementary::tanh_vector(&(speed * factors.inverse_friction_speed));
        Self {
            speed,
            acceleration,
            friction_sign,
        }
    }

    /// Phi_a chi_a = I_a q_ddot + F_v q_dot + F_c sigma(q_dot) \[N m\], per winch:
    /// the torque the motor must add to R t to produce this motion, eq. (17).
    pub fn winch_torque(&self, winches: &WinchParameters) -> CableVector {
        winches.inertia.component_mul(&self.acceleration)
            + winches.viscous.component_mul(&self.speed)
            + winches.coulomb.component_mul(&self.friction_sign)
    }
}

/// J^T R^-1 y: maps per-winch torques to a generalised force.
pub(super) fn project_torque(
    cables: &CableState,
    inverse_ratio: &CableVector,
    torque: &CableVector,
) -> Vector6<f64> {
    cables.jacobian.transpose() * torque.component_mul(inverse_ratio)
}

//! Forward dynamics of the rigid-cable robot: the platform acceleration
//! (the integrator's right-hand side) and the cable tensions for given
//! motor torques and disturbance.

use nalgebra::Vector6;

use super::operational_space::equivalent_inertia_lower;
use super::platform::{generalised_force, FrameMotion, RotatedInertia};
use super::spd::solve_spd;
use super::winch::project_torque;
use super::{DynamicsError, WinchFactors, WinchMotion};
use crate::kinematics::CableState;
use crate::preset::{CableVector, InertialParameters, RobotParameters};

/// The robot as the forward dynamics see it: its parameters, their winch
/// factors and the platform's current inertial parameters.
#[derive(Clone, Copy, Debug)]
pub struct ForwardModel<'a> {
    /// Geometry, winches, gravity and friction-sign width.
    pub robot: &'a RobotParameters,
    /// [`WinchFactors::new`] of `robot`, derived once by the caller.
    pub factors: &'a WinchFactors,
    /// The platform's inertial parameters chi_p now (with or without
    /// payload); `robot`'s own two are not read.
    pub platform: &'a InertialParameters,
}

/// The platform's state at one instant as the dynamics read it.
#[derive(Clone, Copy, Debug)]
pub struct PlatformState<'a> {
    /// The cables at the pose x.
    pub cables: &'a CableState,
    /// x_dot \[m/s, rad/s\].
    pub velocity: &'a Vector6<f64>,
    /// Cable speeds J x_dot \[m/s\].
    pub cable_speeds: CableVector,
}

impl<'a> PlatformState<'a> {
    /// The state at the pose of `cables` with the rates `velocity`.
    #[inline]
    pub fn new(cables: &'a CableState, velocity: &'a Vector6<f64>) -> Self {
        Self {
            cables,
            velocity,
            cable_speeds: cables.cable_speeds(velocity),
        }
    }
}

/// What acts on the robot besides gravity, held over a step.
#[derive(Clone, Copy, Debug)]
pub struct Inputs<'a> {
    /// Motor torques Gamma, positive when winding in \[N m\].
    pub torque: &'a CableVector,
    /// Disturbance wrench \[f; n\] in R_b, n about the platform origin \[N, N m\].
    pub disturbance: &'a Vector6<f64>,
}

/// Result of the forward dynamics.
#[derive(Clone, Copy, Debug)]
pub struct ForwardDynamics {
    /// x_ddot \[m/s^2, rad/s^2\].
    pub acceleration: Vector6<f64>,
    /// Cable tensions t \[N\]; negative means the rigid-cable model asks a cable to push.
    pub tensions: CableVector,
}

/// Platform acceleration x_ddot of the rigid-cable robot \[m/s^2, rad/s^2\].
/// The integrator's right-hand side: one Newton-Euler pass for
/// C_eq x_dot + Q_eq, one J_dot x_dot, one L D L^T factorisation.
pub fn forward_acceleration(
    model: &ForwardModel,
    state: &PlatformState,
    inputs: &Inputs,
) -> Result<Vector6<f64>, DynamicsError> {
    acceleration_and_winch_motion(model, state, inputs).map(|(acceleration, _, _)| acceleration)
}

/// [`forward_acceleration`], also returning J_dot x_dot and the winch
/// motion at x_ddot = 0 (speeds and friction signs, which the tensions
/// reuse). Inlined: the integrator's right-hand side keeps only the
/// acceleration, and the rest is then not copied out.
#[inline(always)]
fn acceleration_and_winch_motion(
    model: &ForwardModel,
    state: &PlatformState,
    inputs: &Inputs,
) -> Result<(Vector6<f64>, CableVector, WinchMotion), DynamicsError> {
    let ForwardModel {
        robot,
        factors,
        platform,
    } = *model;
    let PlatformState {
        cables,
        velocity,
        cable_speeds,
    } = state;
    let winches = &robot.winches;
    let rates = cables.angular_rates(velocity);
    let jdot_xdot = cables.jacobian_rate_times_velocity_with(velocity, &rates);
    let at_rest_acceleration = WinchMotion::new(factors, cable_speeds, &jdot_xdot);
    // Everything but the inertial term, and the motor torques, in one projection:
    // J^T R^-1 (Gamma + Phi_a(q, q_dot, q_ddot = R^-1 J_dot x_dot) chi_a).
    let winch_side = inputs.torque + at_rest_acceleration.winch_torque(winches);
    // R MS and R I_p R^T once for the bias and A(x).
    let rotated = RotatedInertia::new(platform, cables);
    let platform_bias = rotated.newton_euler(cables, &FrameMotion::at_rest(&rates, &robot.gravity));
    let rhs = generalised_force(cables, inputs.disturbance)
        - platform_bias
        - project_torque(cables, &factors.inverse_ratio, &winch_side);
    let inertia = equivalent_inertia_lower(&rotated, &factors.reflected_inertia, cables);
    let acceleration =
        solve_spd(&inertia, &rhs).ok_or(DynamicsError::InertiaNotPositiveDefinite)?;
    Ok((acceleration, jdot_xdot, at_rest_acceleration))
}

/// Forward dynamics of the rigid-cable robot: platform acceleration and
/// cable tensions.
pub fn forward_dynamics(
    model: &ForwardModel,
    state: &PlatformState,
    inputs: &Inputs,
) -> Result<ForwardDynamics, DynamicsError> {
    let (acceleration, jdot_xdot, at_rest) = acceleration_and_winch_motion(model, state, inputs)?;
    let factors = model.factors;
    let cables = state.cables;
    // Speeds and friction signs are those at x_ddot = 0 (no second tanh).
    let motion = WinchMotion {
        acceleration: (cables.jacobian * acceleration + jdot_xdot)
            .component_mul(&factors.inverse_ratio),
        ..at_rest
    };
    let tensions = (inputs.torque + motion.winch_torque(&model.robot.winches))
        .component_mul(&factors.inverse_ratio);
    Ok(ForwardDynamics {
        acceleration,
        tensions,
    })
}

//! Forward dynamics with elastic cables (`cable_model` = 1): each cable an
//! axial Kelvin-Voigt spring between its winch and the platform, the winch
//! angles states of their own (docs/model.md, section 11).
//!
//! With L0 = r q the unstretched length out of the drum, the strain is
//! e = (l - L0) / L0 and the tension t = max(0, EA e + c e_dot). The winch
//! obeys I_a q_ddot = r t - Gamma - F_v q_dot - F_c sigma(q_dot), the
//! platform A(x) x_ddot = E^T F_d - (C x_dot + G) - J^T t: the rigid model's
//! platform without the cable constraint.

use nalgebra::Vector6;

use super::platform::{generalised_force, FrameMotion, RotatedInertia};
use super::spd::solve_spd;
use super::{DynamicsError, ForwardModel, Inputs, PlatformState};
use crate::preset::{CableParameters, CableVector};

/// The winches' state: angles and speeds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinchState {
    /// q \[rad\], r q = L0 the unstretched cable length out of the drum.
    pub angle: CableVector,
    /// q_dot \[rad/s\].
    pub speed: CableVector,
}

/// The cables' forces at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CableForces {
    /// t = max(0, EA e + c e_dot) \[N\].
    pub tensions: CableVector,
    /// Strain e = (l - L0) / L0.
    pub strain: CableVector,
    /// Number of cables whose spring would push (EA e + c e_dot < 0): they
    /// are slack and carry nothing.
    pub slack_cables: u32,
}

/// The Kelvin-Voigt tensions of cables of lengths `lengths` \[m\] and rates
/// `speeds` \[m/s\] whose unstretched lengths are `unstretched` \[m\] and
/// change at `unstretched_rates` \[m/s\].
pub fn cable_forces(
    cables: &CableParameters,
    lengths: &CableVector,
    speeds: &CableVector,
    unstretched: &CableVector,
    unstretched_rates: &CableVector,
) -> CableForces {
    let mut tensions = CableVector::zeros();
    let mut strain = CableVector::zeros();
    let mut slack_cables = 0;
    for i in 0..tensions.len() {
        let l0 = unstretched[i];
        let e = (lengths[i] - l0) / l0;
        // d/dt (l / L0) = (l_dot - (1 + e) L0_dot) / L0.
        let e_dot = (speeds[i] - (1.0 + e) * unstretched_rates[i]) / l0;
        let t = cables.stiffness[i] * e + cables.damping[i] * e_dot;
        strain[i] = e;
        if t < 0.0 {
            slack_cables += 1;
        } else {
            tensions[i] = t;
        }
    }
    CableForces {
        tensions,
        strain,
        slack_cables,
    }
}

/// Result of the elastic forward dynamics.
#[derive(Clone, Copy, Debug)]
pub struct ElasticDynamics {
    /// x_ddot \[m/s^2, rad/s^2\].
    pub acceleration: Vector6<f64>,
    /// q_ddot \[rad/s^2\].
    pub winch_acceleration: CableVector,
    /// The cable forces the accelerations come from.
    pub forces: CableForces,
}

/// Platform and winch accelerations of the elastic-cable robot for the
/// platform state `state` and winch state `winches`.
pub fn elastic_dynamics(
    model: &ForwardModel,
    state: &PlatformState,
    winches: &WinchState,
    inputs: &Inputs,
) -> Result<ElasticDynamics, DynamicsError> {
    let ForwardModel {
        robot,
        factors,
        platform,
    } = *model;
    let cables = state.cables;
    let w = &robot.winches;
    let unstretched = winches.angle.component_mul(&w.ratio);
    let unstretched_rates = winches.speed.component_mul(&w.ratio);
    let forces = cable_forces(
        &robot.cables,
        &cables.lengths,
        &state.cable_speeds,
        &unstretched,
        &unstretched_rates,
    );
    let t = &forces.tensions;
    let rates = cables.angular_rates(state.velocity);
    let rotated = RotatedInertia::new(platform, cables);
    let bias = rotated.newton_euler(cables, &FrameMotion::at_rest(&rates, &robot.gravity));
    let rhs =
        generalised_force(cables, inputs.disturbance) - bias - cables.jacobian.transpose() * t;
    let acceleration = solve_spd(&rotated.mass_matrix_lower(cables), &rhs)
        .ok_or(DynamicsError::InertiaNotPositiveDefinite)?;
    let friction_sign =
        crate::elementary::tanh_vector(&(winches.speed * factors.inverse_friction_speed));
    let winch_torque = w.ratio.component_mul(t)
        - inputs.torque
        - w.viscous.component_mul(&winches.speed)
        - w.coulomb.component_mul(&friction_sign);
    Ok(ElasticDynamics {
        acceleration,
        winch_acceleration: winch_torque.component_div(&w.inertia),
        forces,
    })
}

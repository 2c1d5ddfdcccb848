//! Forward dynamics with sagging cables (`cable_model` = 2): the elastic
//! cables' winches (docs/model.md, section 11), each cable a quasi-static
//! elastic catenary (section 12, [`catenary_3d`]) instead of a straight spring.
//!
//! The catenary gives the force at B_i (along the cable's tangent there, not
//! the chord) and the tension at the exit point A_i, which the winch feels.
//! The elastic model's Kelvin-Voigt damping c e_dot, with e the chord strain
//! (l - L0) / L0, is added to the tension at both ends, and a cable whose
//! total would be negative carries nothing: with w = 0 this is the elastic
//! model exactly.

use nalgebra::{Vector3, Vector6};

use super::catenary::{catenary_3d, CatenaryWarmStart};
use super::elastic::WinchState;
use super::platform::{generalised_force, FrameMotion, RotatedInertia};
use super::spd::solve_spd;
use super::{DynamicsError, ForwardModel, Inputs, PlatformState};
use crate::kinematics::PreparedGeometry;
use crate::preset::{CableVector, RobotParameters, CABLES};

/// The last catenary solutions, one per cable: the next solve's warm start.
pub type CatenaryGuesses = [Option<CatenaryWarmStart>; CABLES];

/// The sagging cables' forces at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SaggingForces {
    /// Tension at the platform, |force at B_i| \[N\].
    pub tensions: CableVector,
    /// Tension at the exit point A_i \[N\]: what the winch feels.
    pub exit_tensions: CableVector,
    /// The cables' wrench on the platform, \[force; moment about its
    /// origin\] in R_b \[N, N m\].
    pub wrench: Vector6<f64>,
    /// Cables carrying nothing (the damped tension would be negative) or
    /// hanging below both ends (`Catenary3d::slack`).
    pub slack_cables: u32,
}

/// The sagging cables' forces at the pose whose cables are `state`, the
/// platform origin at `position` \[m\], with the unstretched lengths
/// `unstretched` \[m\] changing at `unstretched_rates` \[m/s\]; `guesses` are
/// the warm starts, updated with the new solutions. With `sags`, the
/// cables' mid-span sags below their chords \[m\] are written there (a search
/// along each cable, which the forces do not need: outputs only).
#[allow(clippy::too_many_arguments)]
pub fn sagging_forces(
    robot: &RobotParameters,
    geometry: &PreparedGeometry,
    position: &Vector3<f64>,
    state: &PlatformState,
    unstretched: &CableVector,
    unstretched_rates: &CableVector,
    guesses: &mut CatenaryGuesses,
    mut sags: Option<&mut CableVector>,
) -> Result<SaggingForces, DynamicsError> {
    let cables = state.cables;
    let c = &robot.cables;
    let mut out = SaggingForces {
        tensions: CableVector::zeros(),
        exit_tensions: CableVector::zeros(),
        wrench: Vector6::zeros(),
        slack_cables: 0,
    };
    for i in 0..CABLES {
        let arm = cables.lever_arms.get(i);
        let exit = geometry.base.get(i);
        let attach = position + arm;
        let l0 = unstretched[i];
        let catenary = catenary_3d(
            &exit,
            &attach,
            &robot.gravity,
            l0,
            c.stiffness[i],
            c.linear_mass[i],
            guesses[i].as_ref(),
        )
        .map_err(|source| DynamicsError::Catenary {
            cable: i + 1,
            source,
        })?;
        guesses[i] = Some(CatenaryWarmStart::new(
            &catenary.cable,
            catenary.span,
            catenary.rise,
            &catenary.solution,
        ));
        let l = cables.lengths[i];
        let e = (l - l0) / l0;
        let e_dot = (state.cable_speeds[i] - (1.0 + e) * unstretched_rates[i]) / l0;
        let damping = c.damping[i] * e_dot;
        let at_platform = catenary.tension_at_platform + damping;
        let at_exit = catenary.tension_at_exit + damping;
        if let Some(sags) = sags.as_deref_mut() {
            sags[i] = catenary.sag();
        }
        if catenary.slack {
            out.slack_cables += 1;
        }
        if at_platform <= 0.0 || at_exit <= 0.0 {
            if !catenary.slack {
                out.slack_cables += 1;
            }
            continue;
        }
        let force = at_platform * catenary.direction_at_platform;
        out.tensions[i] = at_platform;
        out.exit_tensions[i] = at_exit;
        let moment = arm.cross(&force);
        out.wrench += Vector6::new(
            force[0], force[1], force[2], moment[0], moment[1], moment[2],
        );
    }
    Ok(out)
}

/// Result of the sagging forward dynamics.
#[derive(Clone, Copy, Debug)]
pub struct SaggingDynamics {
    /// x_ddot \[m/s^2, rad/s^2\].
    pub acceleration: Vector6<f64>,
    /// q_ddot \[rad/s^2\].
    pub winch_acceleration: CableVector,
    /// The cable forces the accelerations come from.
    pub forces: SaggingForces,
}

/// Platform and winch accelerations of the sagging-cable robot at the pose
/// `pose`, platform state `state`, winch state `winches`; `guesses` as for
/// [`sagging_forces`].
pub fn sagging_dynamics(
    model: &ForwardModel,
    geometry: &PreparedGeometry,
    pose: &Vector6<f64>,
    state: &PlatformState,
    winches: &WinchState,
    inputs: &Inputs,
    guesses: &mut CatenaryGuesses,
) -> Result<SaggingDynamics, DynamicsError> {
    let ForwardModel {
        robot,
        factors,
        platform,
    } = *model;
    let cables = state.cables;
    let w = &robot.winches;
    let forces = sagging_forces(
        robot,
        geometry,
        &pose.fixed_rows::<3>(0).into_owned(),
        state,
        &winches.angle.component_mul(&w.ratio),
        &winches.speed.component_mul(&w.ratio),
        guesses,
        None,
    )?;
    let rates = cables.angular_rates(state.velocity);
    let rotated = RotatedInertia::new(platform, cables);
    let bias = rotated.newton_euler(cables, &FrameMotion::at_rest(&rates, &robot.gravity));
    let rhs = generalised_force(cables, &(inputs.disturbance + forces.wrench)) - bias;
    let acceleration = solve_spd(&rotated.mass_matrix_lower(cables), &rhs)
        .ok_or(DynamicsError::InertiaNotPositiveDefinite)?;
    let friction_sign =
        crate::elementary::tanh_vector(&(winches.speed * factors.inverse_friction_speed));
    let winch_torque = w.ratio.component_mul(&forces.exit_tensions)
        - inputs.torque
        - w.viscous.component_mul(&winches.speed)
        - w.coulomb.component_mul(&friction_sign);
    Ok(SaggingDynamics {
        acceleration,
        winch_acceleration: winch_torque.component_div(&w.inertia),
        forces,
    })
}

//! The plant with elastic cables (`cable_model` = 1): the start, where the
//! cables are pre-stretched to hold the platform, and the dynamics now (the
//! step is `step`'s, as for every cable model).

use nalgebra::Vector6;

use super::{Plant, PlantConfig, PlantError, WinchStateVector};
use crate::dynamics::{elastic_dynamics, ElasticDynamics, ForwardModel, Inputs, WinchState};
use crate::kinematics::CableState;
use crate::preset::CableVector;
use crate::robot::holding_torques;

/// \[q; q_dot\] from the winch angles and speeds.
pub(super) fn winch_vector(winches: &WinchState) -> WinchStateVector {
    let mut y = WinchStateVector::zeros();
    y.fixed_rows_mut::<8>(0).copy_from(&winches.angle);
    y.fixed_rows_mut::<8>(8).copy_from(&winches.speed);
    y
}

/// The winch angles and speeds of \[q; q_dot\].
pub(super) fn winch_state(y: &WinchStateVector) -> WinchState {
    WinchState {
        angle: y.fixed_rows::<8>(0).into_owned(),
        speed: y.fixed_rows::<8>(8).into_owned(),
    }
}

/// The winch state at the start: each cable stretched by the tension that
/// holds the platform at `pose_start` (the tension distribution of
/// [`holding_torques`], whose torques r t are the plant FMU's start torques),
/// L0 = l / (1 + t / EA), and paid out at the rate that keeps its strain
/// constant, L0_dot = l_dot / (1 + e). With the holding torques and
/// `velocity_start` = 0 the start is an equilibrium: r t = Gamma at the
/// winches, W t balances gravity at the platform.
pub(super) fn start_winch_state(config: &PlantConfig) -> WinchStateVector {
    let robot = &config.robot;
    let platform = if config.payload.enabled
        && 0.0 >= config.payload.attach_time
        && 0.0 < config.payload.release_time
    {
        &robot.platform_with_payload
    } else {
        &robot.platform
    };
    let (_, solution) = holding_torques(robot, platform, &config.pose_start);
    let cables = CableState::new(&robot.geometry, &config.pose_start);
    let speeds = cables.cable_speeds(&config.velocity_start);
    let r = &robot.winches.ratio;
    let mut winches = WinchState {
        angle: CableVector::zeros(),
        speed: CableVector::zeros(),
    };
    for i in 0..r.len() {
        let strain = solution.tensions[i].max(0.0) / robot.cables.stiffness[i];
        winches.angle[i] = cables.lengths[i] / (1.0 + strain) / r[i];
        winches.speed[i] = speeds[i] / (1.0 + strain) / r[i];
    }
    winch_vector(&winches)
}

impl Plant {
    /// The elastic dynamics at the current time and state for these inputs.
    pub(super) fn elastic_now(
        &self,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
    ) -> Result<ElasticDynamics, PlantError> {
        let model = ForwardModel {
            robot: &self.config.robot,
            factors: self.factors(),
            platform: self.platform_at(self.time),
        };
        // The cables of the kinematic outputs (the same J and J x_dot).
        Ok(elastic_dynamics(
            &model,
            &self.kinematics().platform_state(),
            &winch_state(&self.winch_state),
            &Inputs {
                torque,
                disturbance,
            },
        )?)
    }
}

//! The robot at rest: the motor torques that hold the platform still.

use nalgebra::Vector6;

use crate::dynamics::platform_force;
use crate::kinematics::CableState;
use crate::preset::{CableVector, InertialParameters, RobotParameters};
use crate::tension::{distribute_from_jacobian, TensionSolution};

/// Motor torques that hold the platform `platform` at rest at `pose` \[N m\],
/// with the tensions of the feasible-polygon centroid (friction is zero at rest).
pub fn holding_torques(
    model: &RobotParameters,
    platform: &InertialParameters,
    pose: &Vector6<f64>,
) -> (CableVector, TensionSolution) {
    let cables = CableState::new(&model.geometry, pose);
    let zero = Vector6::zeros();
    let weight = platform_force(platform, &cables, &zero, &zero, &model.gravity);
    let solution = distribute_from_jacobian(&cables.jacobian, &weight, &model.tension_limits);
    (
        model.winches.ratio.component_mul(&solution.tensions),
        solution,
    )
}

//! What the plant and the controller both know about the robot apart from
//! its dynamics: which model parameters are valid, where the platform may
//! be (inside the frame, away from the Euler-angle singularity), the
//! motor torques that hold it at rest, and the pose from the cable lengths
//! (forward kinematics).
//!
//! Both sides use this module; neither imports the other.

pub mod forward_kinematics;
mod parameters;
mod statics;
mod workspace;

pub use forward_kinematics::{
    forward_kinematics, forward_kinematics_into, pose_rate, ForwardFit, ForwardKinematicsError,
    ForwardSolution,
};
pub use parameters::{validate_inertial, validate_shared_parameters, InvalidParameter};
pub use statics::holding_torques;
pub use workspace::{outside_workspace, MIN_ORIENTATION_MARGIN, MIN_TRAJECTORY_ORIENTATION_MARGIN};

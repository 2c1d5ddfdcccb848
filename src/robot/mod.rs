//! What the plant and the controller both know about the robot apart from
//! its dynamics: which model parameters are valid, where the platform may
//! be (inside the frame, away from the Euler-angle singularity), and the
//! motor torques that hold it at rest.
//!
//! Both sides use this module; neither imports the other.

mod parameters;
mod statics;
mod workspace;

pub use parameters::{validate_inertial, validate_shared_parameters, InvalidParameter};
pub use statics::holding_torques;
pub use workspace::{outside_workspace, MIN_ORIENTATION_MARGIN, MIN_TRAJECTORY_ORIENTATION_MARGIN};

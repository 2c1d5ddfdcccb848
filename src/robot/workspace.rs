//! Where the platform may be: every cable attach point inside the frame,
//! and the pitch away from the Euler-angle singularity.

use nalgebra::Vector6;

use crate::kinematics::{rotation, split, CableVectors, FrameBounds};
use crate::preset::Geometry;

/// Smallest |cos(theta)| the plant accepts before it stops with an error
/// (and the controller FMU refuses as an input pose).
pub const MIN_ORIENTATION_MARGIN: f64 = 0.05;

/// Smallest |cos(theta)| of a pose of the reference trajectory: a wider
/// margin than [`MIN_ORIENTATION_MARGIN`], so that tracking errors around
/// the reference stay clear of the plant's limit.
pub const MIN_TRAJECTORY_ORIENTATION_MARGIN: f64 = 0.1;

/// The workspace test of a pose: `Some(j)` (0..3, the position coordinate
/// at fault) when a cable attach point is outside the frame, i.e. x or y
/// beyond the extent of the cable exit points, z below the floor (z = 0 of
/// the base frame) or above the highest exit point, or not finite.
pub fn outside_workspace(geometry: &Geometry, pose: &Vector6<f64>) -> Option<usize> {
    let (position, angles) = split(pose);
    let r = rotation(&angles);
    let lever_arms = geometry.platform_points.map(|b| r * b);
    FrameBounds::new(geometry).attach_point_outside(&position, &CableVectors::from(&lever_arms))
}

//! The set-up the elastic and sagging cable tests share (included by
//! `tests/elastic_cables.rs` and `tests/sagging_cables.rs` with `#[path]`).

use cogiro::ode::{Solver, Tolerance};
use cogiro::plant::{PayloadSchedule, PlantConfig};
use cogiro::preset::{plant_config, CableModel};
use nalgebra::{Matrix3, Rotation3, Vector3, Vector6};

/// The default plant with the cable model `model`, no payload, and
/// Dormand-Prince at `tolerance` (relative and absolute): tight enough for
/// the physics the tests compare against.
pub fn cable_config(model: CableModel, tolerance: f64) -> PlantConfig {
    let mut config = plant_config();
    config.robot.cables.model = model;
    config.payload = PayloadSchedule {
        enabled: false,
        attach_time: 0.0,
        release_time: 0.0,
    };
    config.tolerance = Tolerance {
        relative: tolerance,
        absolute: tolerance,
    };
    config.solver = Solver::DormandPrince;
    config
}

/// R = Rot(x, phi) Rot(y, theta) Rot(z, psi) from nalgebra's axis-angle
/// rotations, independently of the core's kinematics.
pub fn rotation(pose: &Vector6<f64>) -> Matrix3<f64> {
    let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), pose[3]);
    let ry = Rotation3::from_axis_angle(&Vector3::y_axis(), pose[4]);
    let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), pose[5]);
    (rx * ry * rz).into_inner()
}

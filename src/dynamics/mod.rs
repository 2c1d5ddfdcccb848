//! Dynamics in regressor form, eqs. (12)-(26), with the winch sign convention
//! of docs/model.md.
//!
//! Conventions (derived in docs/model.md, they differ from the printed paper):
//! - Generalised forces are in Euler-rate coordinates: a base-frame wrench
//!   \[f; n\] (n about the platform origin) acts as E^T \[f; n\], E = diag(I, T).
//! - Cable tensions t >= 0 pull the platform towards the exit points, giving
//!   the generalised force -J^T t.
//! - The motor torque Gamma_i is positive when it winds cable i in. The winch
//!   angle q = L / r grows when cable is paid out, so tension drives q up and
//!   the motor drives it down:
//!   I_a q_ddot = R t - Gamma - F_v q_dot - F_c sigma(q_dot), i.e.
//!   t = R^-1 (Gamma + I_a q_ddot + F_v q_dot + F_c sigma(q_dot)).
//! - sigma(q_dot) = tanh(q_dot / friction_speed), a smooth Coulomb sign.
//!
//! With these, Phi(x, x_dot, x_ddot) chi = F_ext + F_d where
//! Phi = \[Phi_p | +J^T R^-1 Phi_a\] and F_ext = -J^T R^-1 Gamma, and the
//! equivalent inertia A_eq = A + J^T R^-1 I_a R^-1 J is positive definite.
//!
//! The files: `platform` (the rigid body: Newton-Euler terms, Phi_p, A(x)),
//! `winch` (winch factors and motion), `regressor` (Phi and chi),
//! `operational_space` (the model of eq. (26) and A_eq), `spd` (the 6 x 6
//! solve), `forward` (acceleration and tensions from torques), `elastic`
//! (the same with elastic cables, the winch angles free), `catenary` (one
//! sagging cable), `sagging` (the robot with sagging cables).

mod catenary;
mod elastic;
mod forward;
mod operational_space;
mod platform;
mod regressor;
mod sagging;
mod spd;
mod winch;

#[cfg(test)]
mod tests;

use nalgebra::SMatrix;

use crate::preset::{PARAMETERS, PLATFORM_PARAMETERS};

pub use catenary::{
    cable_point, catenary_3d, mid_span_sag, solve_catenary, span_equations, Catenary3d,
    CatenaryCable, CatenaryError, CatenarySolution, CatenaryWarmStart, EndForce,
    CATENARY_MAX_ITERATIONS, CATENARY_TOLERANCE,
};
pub use elastic::{cable_forces, elastic_dynamics, CableForces, ElasticDynamics, WinchState};
pub use forward::{
    forward_acceleration, forward_dynamics, ForwardDynamics, ForwardModel, Inputs, PlatformState,
};
pub use operational_space::OperationalSpaceModel;
pub use platform::{
    generalised_force, platform_force, platform_mass_matrix, platform_regressor,
    platform_regressor_with, RegressorAtState,
};
pub use regressor::{parameter_vector, regressor, split_parameter_vector};
pub use sagging::{
    sagging_dynamics, sagging_forces, CatenaryGuesses, SaggingDynamics, SaggingForces,
};
/// The fixed-size L D L^T solve, shared with the forward kinematics.
pub(crate) use spd::solve_spd;
pub use winch::{WinchFactors, WinchMotion};

/// The 6 x 10 platform regressor Phi_p of eq. (14).
pub type PlatformRegressor = SMatrix<f64, 6, PLATFORM_PARAMETERS>;
/// The 6 x 34 regressor Phi of eq. (23)-(24).
pub type Regressor = SMatrix<f64, 6, PARAMETERS>;

/// Errors of the dynamics.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// A sagging cable's catenary was not solved.
    #[error("cable {cable}: {source}")]
    Catenary {
        /// Cable number, 1 to 8.
        cable: usize,
        /// Why.
        source: CatenaryError,
    },
    /// A_eq is not positive definite (bad inertial parameters or a singular orientation).
    #[error("the equivalent inertia matrix A_eq is not positive definite")]
    InertiaNotPositiveDefinite,
}

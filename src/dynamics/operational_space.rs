//! The operational-space model of eq. (26) and its equivalent inertia
//! A_eq, which the forward dynamics factorise.

use nalgebra::{Matrix6, Vector3, Vector6};

use super::platform::{FrameMotion, RotatedInertia};
use super::winch::project_torque;
use super::{WinchFactors, WinchMotion};
use crate::kinematics::{AngularRates, CableState};
use crate::preset::{CableVector, InertialParameters, WinchParameters, CABLES};

/// The operational-space model of eq. (26):
/// A_eq x_ddot + C_eq x_dot + Q_eq + F_eq = F_ext + F_d.
#[derive(Clone, Copy, Debug)]
pub struct OperationalSpaceModel {
    /// A_eq = A + J^T R^-1 I_a R^-1 J \[kg, kg m, kg m^2\].
    pub inertia: Matrix6<f64>,
    /// C_eq x_dot = C x_dot + J^T R^-1 I_a R^-1 J_dot x_dot.
    pub coriolis: Vector6<f64>,
    /// Q_eq = Q: gravity.
    pub gravity: Vector6<f64>,
    /// F_eq = J^T R^-1 (F_v q_dot + F_c sigma(q_dot)).
    pub friction: Vector6<f64>,
}

impl OperationalSpaceModel {
    /// Builds A_eq, C_eq x_dot, Q_eq and F_eq at (x, x_dot).
    pub fn new(
        platform: &InertialParameters,
        winches: &WinchParameters,
        gravity: &Vector3<f64>,
        friction_speed: f64,
        cables: &CableState,
        velocity: &Vector6<f64>,
    ) -> Self {
        let rates = cables.angular_rates(velocity);
        let jdot_xdot = cables.jacobian_rate_times_velocity_with(velocity, &rates);
        let factors = WinchFactors::of(winches, friction_speed);
        let inverse_ratio = &factors.inverse_ratio;
        let motion = WinchMotion::new(&factors, &cables.cable_speeds(velocity), &jdot_xdot);
        let rotated = RotatedInertia::new(platform, cables);
        let mut inertia = equivalent_inertia_lower(&rotated, &factors.reflected_inertia, cables);
        inertia.fill_upper_triangle_with_lower_triangle();
        let gravity_force = rotated.newton_euler(
            cables,
            &FrameMotion::at_rest(&AngularRates::default(), gravity),
        );
        let coriolis = rotated
            .newton_euler(cables, &FrameMotion::at_rest(&rates, &Vector3::zeros()))
            + project_torque(
                cables,
                inverse_ratio,
                &winches.inertia.component_mul(&motion.acceleration),
            );
        let friction = project_torque(
            cables,
            inverse_ratio,
            &(winches.viscous.component_mul(&motion.speed)
                + winches.coulomb.component_mul(&motion.friction_sign)),
        );
        Self {
            inertia,
            coriolis,
            gravity: gravity_force,
            friction,
        }
    }

    /// C_eq x_dot + Q_eq + F_eq: everything but the inertial term.
    pub fn bias(&self) -> Vector6<f64> {
        self.coriolis + self.gravity + self.friction
    }
}

/// The lower triangle of A_eq = A + J^T R^-1 I_a R^-1 J, eq. (26) corrected
/// (the upper triangle is zero): all that [`solve_spd`] reads.
///
/// J^T diag(w) J is summed cable by cable, each entry as
/// J_ki (J_kj w_k) in ascending k: the terms and the order of nalgebra's
/// product J^T (diag(w) J), which computed the 15 entries above the diagonal
/// as well. (Rows of J copied out contiguous, or the sums written
/// column-wise, row-wise or over whole columns, all vectorised worse: LLVM
/// packs the 21 sums with shuffles and spills.)
pub(super) fn equivalent_inertia_lower(
    inertia: &RotatedInertia,
    weights: &CableVector,
    cables: &CableState,
) -> Matrix6<f64> {
    let mut winch_part = Matrix6::<f64>::zeros();
    for k in 0..CABLES {
        let w = weights[k];
        let row = cables.jacobian.row(k);
        for j in 0..6 {
            let weighted = row[j] * w;
            for i in j..6 {
                winch_part[(i, j)] += row[i] * weighted;
            }
        }
    }
    let platform = inertia.mass_matrix_lower(cables);
    // Built whole (from_fn), not added in place: that was copied out by memcpy.
    Matrix6::from_fn(|i, j| {
        if i >= j {
            platform[(i, j)] + winch_part[(i, j)]
        } else {
            0.0
        }
    })
}

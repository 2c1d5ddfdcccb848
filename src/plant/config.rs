//! What the plant is built from, and the checks [`super::Plant::new`] makes.

use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

use super::{PlantError, Solver, MIN_ORIENTATION_MARGIN};
use crate::kinematics::orientation_margin;
use crate::ode::Tolerance;
use crate::preset::{CableVector, RobotParameters, CABLES};
use crate::robot::{validate_inertial, validate_shared_parameters, InvalidParameter};

/// When the payload is on the platform.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PayloadSchedule {
    /// Whether a payload is attached at all (false: the paper's Case A).
    pub enabled: bool,
    /// Attach instant \[s\]: from then on the platform has chi_PL.
    pub attach_time: f64,
    /// Release instant \[s\]: from then on the platform is back to chi_PNL.
    pub release_time: f64,
}

/// Everything the plant is configured with.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantConfig {
    /// True parameters of the robot.
    pub robot: RobotParameters,
    /// Payload attach/release schedule.
    pub payload: PayloadSchedule,
    /// Initial pose \[m, rad\].
    pub pose_start: Vector6<f64>,
    /// Initial pose rates \[m/s, rad/s\].
    pub velocity_start: Vector6<f64>,
    /// Error tolerances of the integrator (used by [`Solver::Kutta32`] and
    /// [`Solver::DormandPrince`]).
    pub tolerance: Tolerance,
    /// How a step is integrated.
    pub solver: Solver,
}

/// Smallest `max_step` \[s\] [`Plant::new`](super::Plant::new) accepts for [`Solver::Kutta3`].
pub const MIN_MAX_STEP: f64 = 1e-6;

/// Largest substep \[s\] [`Solver::Kutta3`] accepts for `robot`: 2.5 times the
/// fastest winch time constant near rest, I_a / (F_c / friction_speed + F_v)
/// (the smooth Coulomb friction's slope at q_dot = 0 is F_c / friction_speed).
/// The platform's share of the inertia only makes the real time constants
/// longer, so this bound is conservative; RK3 is stable up to |h lambda| = 2.51.
pub fn kutta3_step_limit(robot: &RobotParameters) -> f64 {
    let w = &robot.winches;
    (0..w.ratio.len())
        .map(|i| {
            let damping = w.coulomb[i] / robot.friction_speed + w.viscous[i];
            if damping > 0.0 {
                2.5 * w.inertia[i] / damping
            } else {
                f64::INFINITY
            }
        })
        .fold(f64::INFINITY, f64::min)
}

/// Refuses the first entry, cable by cable and in the order given, of the
/// per-cable parameters `checks` (name, values, whether they must be > 0
/// rather than >= 0) that is not finite or out of range, named `name[i]`.
fn check_per_cable(checks: &[(&str, &CableVector, bool)]) -> Result<(), InvalidParameter> {
    for i in 0..CABLES {
        for &(name, values, positive) in checks {
            let v = values[i];
            let ok = v.is_finite() && if positive { v > 0.0 } else { v >= 0.0 };
            if !ok {
                return Err(InvalidParameter {
                    name: format!("{name}[{}]", i + 1),
                    value: v,
                    reason: if positive {
                        "must be finite and > 0".into()
                    } else {
                        "must be finite and >= 0".into()
                    },
                });
            }
        }
    }
    Ok(())
}

impl PlantConfig {
    /// Refuses a configuration the plant cannot run, naming the parameter
    /// as in the FMU interface.
    pub(super) fn validate(&self) -> Result<(), PlantError> {
        let robot = &self.robot;
        validate_shared_parameters(robot)?;
        validate_inertial("chi_p", &robot.platform)?;
        validate_inertial("payload_chi_p", &robot.platform_with_payload)?;
        let w = &robot.winches;
        check_per_cable(&[
            ("Ia", &w.inertia, true),
            ("Fv", &w.viscous, false),
            ("Fc", &w.coulomb, false),
        ])?;
        // Checked whichever the cable model, so that a bad value does not
        // lie in wait for a later switch to elastic cables.
        let c = &robot.cables;
        check_per_cable(&[
            ("EA", &c.stiffness, true),
            ("cable_damping", &c.damping, false),
            ("cable_linear_mass", &c.linear_mass, false),
        ])?;
        let tol = &self.tolerance;
        for (name, v) in [
            ("tolerance", tol.relative),
            ("absolute_tolerance", tol.absolute),
        ] {
            if !(v.is_finite() && v > 0.0 && v < 1.0) {
                return Err(InvalidParameter {
                    name: name.into(),
                    value: v,
                    reason: "must be in (0, 1)".into(),
                }
                .into());
            }
        }
        if let Solver::Kutta3 { max_step } = self.solver {
            // Below a microsecond the fixed-step solver would take a million
            // substeps per millisecond: the error-controlled one is the tool.
            if !(max_step >= MIN_MAX_STEP && max_step.is_finite()) {
                return Err(InvalidParameter {
                    name: "max_step".into(),
                    value: max_step,
                    reason: "must be finite and >= 1e-6 s".into(),
                }
                .into());
            }
            let limit = kutta3_step_limit(robot);
            if max_step > limit {
                // The winch that sets the limit, named with its values.
                let w = &robot.winches;
                let winch = (0..w.ratio.len())
                    .find(|&i| {
                        2.5 * w.inertia[i] / (w.coulomb[i] / robot.friction_speed + w.viscous[i])
                            == limit
                    })
                    .unwrap_or(0);
                return Err(PlantError::UnstableStep {
                    value: max_step,
                    limit,
                    winch: winch + 1,
                    inertia: w.inertia[winch],
                    coulomb: w.coulomb[winch],
                    viscous: w.viscous[winch],
                    friction_speed: robot.friction_speed,
                });
            }
        }
        let p = &self.payload;
        for (name, v) in [
            ("payload_attach_time", p.attach_time),
            ("payload_release_time", p.release_time),
        ] {
            if v.is_nan() {
                return Err(InvalidParameter {
                    name: name.into(),
                    value: v,
                    reason: "must not be NaN".into(),
                }
                .into());
            }
        }
        for i in 0..6 {
            for (name, v) in [
                ("pose_start", self.pose_start[i]),
                ("velocity_start", self.velocity_start[i]),
            ] {
                if !v.is_finite() {
                    return Err(InvalidParameter {
                        name: format!("{name}[{}]", i + 1),
                        value: v,
                        reason: "must be finite".into(),
                    }
                    .into());
                }
            }
        }
        if orientation_margin(&self.pose_start) < MIN_ORIENTATION_MARGIN {
            return Err(PlantError::NearSingularOrientation {
                theta: self.pose_start[4],
            });
        }
        Ok(())
    }
}

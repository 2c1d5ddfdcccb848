//! Which control law the controller runs, and the gains of the baselines
//! (the adaptive NTSM's gains are [`crate::preset::ControllerGains`]).
//!
//! Every law computes the same kind of command: a desired acceleration v for
//! the model-based wrench Phi(x, x_dot, v) chi_hat and an added wrench u,
//! distributed on the cables by the same feasible-polygon path
//! (docs/controllers.md).

use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

use crate::robot::InvalidParameter;

/// The control laws, by the controller FMU's `law` parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Law {
    /// 0: the adaptive non-singular terminal sliding mode of the paper.
    AdaptiveNtsm,
    /// 1: computed-torque control with PID on the nominal model chi_hat(0).
    ComputedTorque,
    /// 2: classical sliding mode, s = e_dot + lambda e, with a boundary layer.
    SlidingMode,
}

/// The law of a `law` code, `None` for a code out of 0..=2.
pub fn law_from_code(code: i32) -> Option<Law> {
    match code {
        0 => Some(Law::AdaptiveNtsm),
        1 => Some(Law::ComputedTorque),
        2 => Some(Law::SlidingMode),
        _ => None,
    }
}

/// The `law` code of a law (the inverse of [`law_from_code`]).
pub fn law_code(law: Law) -> i32 {
    match law {
        Law::AdaptiveNtsm => 0,
        Law::ComputedTorque => 1,
        Law::SlidingMode => 2,
    }
}

/// PID gains of computed-torque control, per DOF (x, y, z, phi, theta, psi):
/// v = x_d_ddot - Kd e_dot - Kp e - Ki int(e), so that with an exact model
/// e''' + Kd e'' + Kp e' + Ki e = 0.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ComputedTorqueGains {
    /// Kp \[1/s^2\].
    pub kp: Vector6<f64>,
    /// Ki \[1/s^3\] (0: PD).
    pub ki: Vector6<f64>,
    /// Kd \[1/s\].
    pub kd: Vector6<f64>,
}

/// Gains of the classical sliding mode, per DOF: s = e_dot + lambda e,
/// u = -k sat(s / phi).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SlidingModeGains {
    /// lambda \[1/s\] of the surface.
    pub lambda: Vector6<f64>,
    /// k, the switching gain \[N or N m\].
    pub gain: Vector6<f64>,
    /// phi, the boundary layer's half width in s \[m/s or rad/s\].
    pub boundary_layer: Vector6<f64>,
}

/// The law and the baselines' gains.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LawConfig {
    /// The `law` code ([`law_from_code`]; checked by [`LawConfig::validate`]).
    pub code: i32,
    /// Gains of law 1.
    pub computed_torque: ComputedTorqueGains,
    /// Gains of law 2.
    pub sliding_mode: SlidingModeGains,
}

fn check(
    name: &str,
    values: &Vector6<f64>,
    ok: impl Fn(f64) -> bool,
    reason: &str,
) -> Result<(), InvalidParameter> {
    for (i, &v) in values.iter().enumerate() {
        if !(v.is_finite() && ok(v)) {
            return Err(InvalidParameter::new(
                format!("{name}[{}]", i + 1),
                v,
                reason,
            ));
        }
    }
    Ok(())
}

impl LawConfig {
    /// The law; the adaptive NTSM for a code [`LawConfig::validate`] refuses.
    pub fn law(&self) -> Law {
        law_from_code(self.code).unwrap_or(Law::AdaptiveNtsm)
    }

    /// Checks the code and every baseline gain, whichever law is chosen (so
    /// that a bad value does not lie in wait for a later switch). The PID's
    /// error dynamics s^3 + Kd s^2 + Kp s + Ki are stable (Routh-Hurwitz)
    /// only for Kd Kp > Ki.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        if law_from_code(self.code).is_none() {
            return Err(InvalidParameter::new(
                "law",
                f64::from(self.code),
                "must be 0 (adaptive NTSM), 1 (computed torque with PID) or 2 (sliding mode with a boundary layer)",
            ));
        }
        let ct = &self.computed_torque;
        check("Kp", &ct.kp, |v| v > 0.0, "must be finite and > 0")?;
        check("Kd", &ct.kd, |v| v > 0.0, "must be finite and > 0")?;
        check("Ki", &ct.ki, |v| v >= 0.0, "must be finite and >= 0")?;
        for i in 0..6 {
            let bound = ct.kd[i] * ct.kp[i];
            if ct.ki[i] >= bound {
                return Err(InvalidParameter::new(
                    format!("Ki[{}]", i + 1),
                    ct.ki[i],
                    format!(
                        "must be < Kd Kp = {} x {} = {bound} (else the PID error dynamics are unstable, Routh-Hurwitz)",
                        ct.kd[i], ct.kp[i]
                    ),
                ));
            }
        }
        let sm = &self.sliding_mode;
        check(
            "smc_lambda",
            &sm.lambda,
            |v| v > 0.0,
            "must be finite and > 0",
        )?;
        check(
            "smc_gain",
            &sm.gain,
            |v| v >= 0.0,
            "must be finite and >= 0",
        )?;
        check(
            "boundary_layer",
            &sm.boundary_layer,
            |v| v > 0.0,
            "must be finite and > 0",
        )?;
        Ok(())
    }
}

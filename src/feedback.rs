//! What the controller measures the platform by: its pose and rate as
//! given (a motion-capture system, or the plant's own state), or the winch
//! encoders through forward kinematics.
//!
//! From the encoders, with the project's convention r_i q_i = L0_i (the
//! unstretched cable length out of the drum; the cable length itself for
//! rigid cables):
//! - the cable lengths are l = r q, or with stretch compensation
//!   l = r q (1 + t / EA) from the controller's own cable model EA and the
//!   tension t of the model part of the last step's command
//!   ([`crate::control::ControlOutput::model_tension`]);
//! - the pose is the forward kinematics of l
//!   ([`crate::robot::forward_kinematics`]), warm-started from the pose of
//!   the last accepted step advanced by its rate over the step;
//! - the rate is the least-squares solution of L_dot = J x_dot, with
//!   L_dot = r q_dot (times the same 1 + t / EA when compensating; the rate
//!   of the tension is left out).
//!
//! Why not the tension command: it contains the feedback -K1 s of the very
//! estimate it would correct, so the estimate would move by about
//! K1 L / EA (over the cables' share) per unit of its own error, a loop
//! through the gains of gain above 1 with the tuned K1 (docs/model.md,
//! section 13). The model part leaves out the minimum-norm tensions of the
//! feedback, which breaks that loop; the stretch of the feedback part is
//! left uncompensated.

use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

use crate::kinematics::{CableState, PreparedGeometry};
use crate::preset::{CableVector, InertialParameters, RobotParameters, PLATFORM_PARAMETERS};
use crate::robot::{
    forward_kinematics_into, holding_torques, pose_rate, ForwardKinematicsError, InvalidParameter,
};

/// Where the pose and rate the control law uses come from (the controller
/// FMU's `feedback` parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum FeedbackSource {
    /// The pose and rate inputs (`feedback` = 0).
    Pose,
    /// The winch angles and speeds through forward kinematics (`feedback` = 1).
    Encoders,
}

/// The `feedback` number of a source: 0 pose, 1 encoders.
pub fn feedback_code(source: FeedbackSource) -> i32 {
    match source {
        FeedbackSource::Pose => 0,
        FeedbackSource::Encoders => 1,
    }
}

/// The source of a `feedback` number, `None` for any other number.
pub fn feedback_from_code(code: i32) -> Option<FeedbackSource> {
    match code {
        0 => Some(FeedbackSource::Pose),
        1 => Some(FeedbackSource::Encoders),
        _ => None,
    }
}

/// How the controller measures the platform.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FeedbackConfig {
    /// Pose inputs or encoders, by the number of the controller FMU's
    /// `feedback` parameter ([`feedback_code`]; checked by
    /// [`FeedbackConfig::validate`], read by [`FeedbackConfig::source`]).
    pub code: i32,
    /// With encoders: lengthen each cable by the stretch its commanded
    /// tension implies, l = L0 (1 + t / EA).
    pub stretch_compensation: bool,
    /// The controller's model of the cables' axial stiffness EA \[N\]
    /// (read only with `stretch_compensation`).
    pub stiffness: CableVector,
}

impl FeedbackConfig {
    /// Encoder feedback with the stretch compensation on.
    pub fn compensates_stretch(&self) -> bool {
        self.source() == FeedbackSource::Encoders && self.stretch_compensation
    }

    /// The feedback source; the pose inputs for a code
    /// [`FeedbackConfig::validate`] refuses.
    pub fn source(&self) -> FeedbackSource {
        feedback_from_code(self.code).unwrap_or(FeedbackSource::Pose)
    }

    /// Checks the code and EA (finite and > 0, whether used or not, so that
    /// a bad value does not lie in wait for a later switch).
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        if feedback_from_code(self.code).is_none() {
            return Err(InvalidParameter::new(
                "feedback",
                f64::from(self.code),
                "must be 0 (the pose and velocity inputs) or 1 (the winch encoders)",
            ));
        }
        for (i, &ea) in self.stiffness.iter().enumerate() {
            if !(ea.is_finite() && ea > 0.0) {
                return Err(InvalidParameter::new(
                    format!("EA[{}]", i + 1),
                    ea,
                    "must be finite and > 0",
                ));
            }
        }
        Ok(())
    }
}

/// The stretched lengths l = L0 (1 + t / EA) \[m\] of cables of unstretched
/// length `unstretched` L0 \[m\] under tensions `tension` t \[N\] with axial
/// stiffness `stiffness` EA \[N\]: a linear elastic cable's strain is t / EA.
pub fn compensate_stretch(
    unstretched: &CableVector,
    tension: &CableVector,
    stiffness: &CableVector,
) -> CableVector {
    CableVector::from_fn(|i, _| unstretched[i] * (1.0 + tension[i] / stiffness[i]))
}

/// The pose and rate from one encoder reading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// x \[m, rad\].
    pub pose: Vector6<f64>,
    /// x_dot \[m/s, rad/s\].
    pub velocity: Vector6<f64>,
    /// Largest |l_i(x) - l_i| \[m\] of the forward kinematics.
    pub residual: f64,
    /// Iterations of the forward kinematics.
    pub iterations: u32,
}

/// The encoder feedback of one controller: what it keeps from step to step
/// (the warm start of the forward kinematics and, for the compensation,
/// the tension it assumes).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EncoderFeedback {
    /// Transmission ratios r \[m/rad\].
    ratio: CableVector,
    /// EA \[N\] when compensating the stretch.
    compensation: Option<CableVector>,
    /// The start of the next forward kinematics \[m, rad\]: the pose of the
    /// last accepted step advanced by its rate over the step.
    warm_start: Vector6<f64>,
    /// The tension the compensation assumes at the next reading \[N\]
    /// (read only when compensating).
    tension: CableVector,
}

impl EncoderFeedback {
    /// Starts at `start_pose` \[m, rad\] (the trajectory's first pose), with
    /// the tensions that hold the platform of the estimate `platform` at
    /// rest there: the model tension at the start of a trajectory that
    /// starts at rest.
    pub fn new(
        config: &FeedbackConfig,
        model: &RobotParameters,
        platform: &InertialParameters,
        start_pose: &Vector6<f64>,
    ) -> Self {
        let (_, holding) = holding_torques(model, platform, start_pose);
        Self {
            ratio: model.winches.ratio,
            compensation: config.stretch_compensation.then_some(config.stiffness),
            warm_start: *start_pose,
            tension: holding.tensions,
        }
    }

    /// The encoder feedback a controller configuration asks for (`None` with
    /// pose feedback): started at the trajectory's first pose with the
    /// tensions that hold the platform of `chi_hat_start` there.
    pub fn of_controller(config: &crate::control::ControllerConfig) -> Option<Self> {
        (config.feedback.source() == FeedbackSource::Encoders).then(|| {
            Self::new(
                &config.feedback,
                &config.model,
                &Self::platform_of(&config.chi_hat_start),
                &config.trajectory.poses[0],
            )
        })
    }

    /// The platform part chi_p of a full parameter vector.
    pub fn platform_of(chi: &crate::preset::ParameterVector) -> InertialParameters {
        InertialParameters(chi.fixed_rows::<PLATFORM_PARAMETERS>(0).into_owned())
    }

    /// Where the next forward kinematics starts \[m, rad\].
    pub fn warm_start(&self) -> &Vector6<f64> {
        &self.warm_start
    }

    /// The cable lengths and speeds \[m, m/s\] the winch angles `angle`
    /// \[rad\] and speeds `speed` \[rad/s\] give.
    pub fn cable_lengths(
        &self,
        angle: &CableVector,
        speed: &CableVector,
    ) -> (CableVector, CableVector) {
        let unstretched = angle.component_mul(&self.ratio);
        let unstretched_rate = speed.component_mul(&self.ratio);
        match &self.compensation {
            None => (unstretched, unstretched_rate),
            Some(stiffness) => (
                compensate_stretch(&unstretched, &self.tension, stiffness),
                compensate_stretch(&unstretched_rate, &self.tension, stiffness),
            ),
        }
    }

    /// The pose and rate from the winch angles `angle` \[rad\] and speeds
    /// `speed` \[rad/s\], in the frame of `geometry`. Changes nothing: the
    /// next warm start is set by [`EncoderFeedback::accept`].
    pub fn estimate(
        &self,
        geometry: &PreparedGeometry,
        angle: &CableVector,
        speed: &CableVector,
    ) -> Result<Estimate, ForwardKinematicsError> {
        self.estimate_into(geometry, angle, speed, &mut CableState::default())
    }

    /// [`EncoderFeedback::estimate`] with the cables at the pose found
    /// written into `cables` (for the law, which would otherwise compute
    /// them again; a caller at every step keeps them, and no cable state is
    /// moved).
    pub fn estimate_into(
        &self,
        geometry: &PreparedGeometry,
        angle: &CableVector,
        speed: &CableVector,
        cables: &mut CableState,
    ) -> Result<Estimate, ForwardKinematicsError> {
        let (lengths, speeds) = self.cable_lengths(angle, speed);
        let fit = forward_kinematics_into(geometry, &lengths, &self.warm_start, cables)?;
        let velocity =
            pose_rate(cables, &speeds).ok_or(ForwardKinematicsError::OutsideWorkspace {
                coordinate: 4,
                value: fit.pose[4],
            })?;
        Ok(Estimate {
            pose: fit.pose,
            velocity,
            residual: fit.residual,
            iterations: fit.iterations,
        })
    }

    /// Whether the cable lengths are corrected for the stretch.
    pub fn compensates(&self) -> bool {
        self.compensation.is_some()
    }

    /// After a step of `h` \[s\]: the next forward kinematics starts from
    /// the pose of `estimate` advanced by its rate over the step (one
    /// Gauss-Newton iteration fewer than from the pose itself), and, when
    /// compensating, `model_tension` \[N\] is the tension to assume at the
    /// next reading: the model part of the step's command
    /// ([`crate::control::ControlOutput::model_tension`]).
    pub fn accept(&mut self, estimate: &Estimate, model_tension: &CableVector, h: f64) {
        self.warm_start = estimate.pose + estimate.velocity * h;
        if self.compensates() {
            self.tension = *model_tension;
        }
    }

    /// The tension the compensation assumes at the next reading \[N\].
    pub fn assumed_tension(&self) -> &CableVector {
        &self.tension
    }
}

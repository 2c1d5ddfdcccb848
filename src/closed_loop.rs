//! The closed loop of the core library alone, with the exchange an FMI
//! master performs at each communication point t_k: read the plant's pose
//! and rates, compute the controller's torques from them (direct
//! feedthrough), then advance both over \[t_k, t_k + h\] with those inputs held.
//!
//! The co-simulation through the two FMUs must reproduce this exactly; it is
//! the reference the FMI tests compare against.
//!
//! With the controller's `feedback` = encoders the pose and rate come from
//! the plant's winch angles and speeds through [`EncoderFeedback`], as in
//! the controller FMU: the estimate of t_k from the angles of t_k, and
//! after the step the warm start and the compensation's tension for t_k + h.

use nalgebra::Vector6;

use crate::control::{AdaptiveNtsm, ControlOutput, ControllerConfig};
use crate::feedback::{EncoderFeedback, Estimate};
use crate::plant::{Plant, PlantConfig, PlantError, PlantOutputs};
use crate::robot::ForwardKinematicsError;

/// Plant plus controller, stepped at a fixed communication step.
#[derive(Clone, Debug)]
pub struct ClosedLoop {
    /// The plant.
    pub plant: Plant,
    /// The controller.
    pub controller: AdaptiveNtsm,
    /// The encoder feedback, with the controller's `feedback` = encoders.
    encoders: Option<EncoderFeedback>,
    start_time: f64,
    steps: u64,
}

/// Everything one communication point shows.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    /// t_k \[s\].
    pub time: f64,
    /// Controller outputs at t_k.
    pub control: ControlOutput,
    /// Plant outputs at t_k for those torques.
    pub plant: PlantOutputs,
}

/// Why the closed loop stopped.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ClosedLoopError {
    /// Bad controller configuration.
    #[error("controller: {0}")]
    Controller(#[from] crate::control::ControlError),
    /// The plant refused its configuration or a step.
    #[error("plant: {0}")]
    Plant(#[from] PlantError),
    /// No pose from the winch angles (encoder feedback).
    #[error("encoder feedback: {0}")]
    ForwardKinematics(#[from] ForwardKinematicsError),
}

impl ClosedLoop {
    /// Builds both sides at `start_time` \[s\].
    pub fn new(
        plant: PlantConfig,
        controller: ControllerConfig,
        start_time: f64,
    ) -> Result<Self, ClosedLoopError> {
        let mut plant = Plant::new(plant)?;
        plant.set_time(start_time);
        let controller = AdaptiveNtsm::new(controller)?;
        let config = controller.config();
        let encoders = EncoderFeedback::of_controller(config);
        Ok(Self {
            plant,
            controller,
            encoders,
            start_time,
            steps: 0,
        })
    }

    /// Current communication point t_k = t_0 + k h is computed by the caller;
    /// this is t_0 + (number of steps) * h for the step `h` used so far.
    pub fn time(&self, h: f64) -> f64 {
        self.start_time + self.steps as f64 * h
    }

    /// The pose and rate the controller reads: the plant's, or with encoder
    /// feedback the estimate from its winch angles and speeds.
    pub fn measurement(&self) -> Result<Estimate, ClosedLoopError> {
        match &self.encoders {
            None => Ok(Estimate {
                pose: self.plant.pose(),
                velocity: self.plant.velocity(),
                residual: 0.0,
                iterations: 0,
            }),
            Some(encoders) => Ok(encoders.estimate(
                self.controller.geometry(),
                self.plant.winch_angles(),
                self.plant.winch_speeds(),
            )?),
        }
    }

    /// The encoder feedback, with the controller's `feedback` = encoders.
    pub fn encoders(&self) -> Option<&EncoderFeedback> {
        self.encoders.as_ref()
    }

    /// The exchange at the current communication point: controller outputs
    /// from the measured pose, then the plant's outputs for those torques.
    pub fn sample(&self, h: f64) -> Result<Sample, ClosedLoopError> {
        let time = self.time(h);
        let measured = self.measurement()?;
        let control = self
            .controller
            .compute(time, &measured.pose, &measured.velocity);
        let plant = self.plant.outputs(&control.torque, &Vector6::zeros())?;
        Ok(Sample {
            time,
            control,
            plant,
        })
    }

    /// Advances both sides over one communication step `h` with the inputs of `sample`.
    pub fn advance(&mut self, sample: &Sample, h: f64) -> Result<(), ClosedLoopError> {
        // The estimate `sample` used (a pure function of the angles, which
        // the step is about to change).
        let measured = match self.encoders {
            Some(_) => Some(self.measurement()?),
            None => None,
        };
        self.plant
            .step(&sample.control.torque, &Vector6::zeros(), h)?;
        self.controller.advance(&sample.control, h)?;
        if let (Some(encoders), Some(measured)) = (&mut self.encoders, measured) {
            encoders.accept(&measured, &sample.control.model_tension, h);
        }
        self.steps += 1;
        Ok(())
    }
}

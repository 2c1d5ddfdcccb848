//! The CoGiRo plant: rigid cables, winches with inertia and friction, a
//! payload that can be attached and released, integrated with error control.
//!
//! The state is \[x; x_dot\] (12). Over one step the motor torques and the
//! disturbance are held constant (zero-order hold, as an FMI master gives
//! them). The integration stops exactly at the payload attach and release
//! instants, where the platform's inertial parameters switch.
//!
//! The files: `config` (what the plant is built from, and its checks),
//! `memo` (what it keeps between calls without being part of its value),
//! `outputs` (what it shows at one instant), `step` (the integration of one
//! communication step).

mod config;
mod memo;
mod outputs;
mod step;

#[cfg(test)]
mod tests;

use nalgebra::{SVector, Vector6};
use serde::{Deserialize, Serialize};

use crate::dynamics::{DynamicsError, WinchFactors};
use crate::kinematics::PreparedGeometry;
use crate::ode::{Solver, Statistics};
use crate::preset::{CableVector, InertialParameters};
use crate::robot::{InvalidParameter, MIN_ORIENTATION_MARGIN};
use memo::{DerivativeMemo, Kinematics, Memo};

pub use config::{kutta3_step_limit, PayloadSchedule, PlantConfig, MIN_MAX_STEP};
pub use outputs::{FeedthroughOutputs, KinematicOutputs, PlantOutputs};

/// First step \[s\] the error-controlled solvers try after [`Plant::new`].
const FIRST_STEP: f64 = 1e-3;

/// State of the integrator: \[x; x_dot\].
pub type PlantState = SVector<f64, 12>;

/// Why the plant refused a configuration or a step.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlantError {
    /// A parameter is out of range.
    #[error(transparent)]
    Parameter(#[from] InvalidParameter),
    /// The orientation is too close to the Euler-angle singularity.
    #[error("orientation theta = {theta} rad is too close to the Euler-angle singularity (|cos theta| < {MIN_ORIENTATION_MARGIN})")]
    NearSingularOrientation {
        /// Pitch angle reached \[rad\].
        theta: f64,
    },
    /// The dynamics could not be evaluated.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// The integrator failed.
    #[error("integration failed: {0}")]
    Integration(String),
    /// The fixed-step solver's substep is outside its stability limit.
    #[error("max_step = {value} s is above the stability limit {limit:.3e} s of the fixed-step solver (2.5 x the fastest winch time constant I_a / (F_c / friction_speed + F_v)): lower max_step or use the error-controlled solver")]
    UnstableStep {
        /// The substep asked for \[s\].
        value: f64,
        /// The limit \[s\].
        limit: f64,
    },
    /// An input is not finite.
    #[error("input {name} = {value} is not finite")]
    NonFiniteInput {
        /// Input name as in the FMU interface.
        name: String,
        /// Its value.
        value: f64,
    },
}

/// The time-varying part of a [`Plant`], see [`Plant::snapshot`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantSnapshot {
    time: f64,
    state: PlantState,
    step_hint: f64,
    stats: Statistics,
}

/// The plant: configuration, time and state.
///
/// `Send` but not `Sync`: [`Plant::feedthrough_outputs`] keeps the derivative it computed
/// in a `Cell` for the next step, and the kinematics of the current state are
/// computed once, on first use, into a `OnceCell`. Give each thread its own
/// plant (clones are cheap: fixed-size data).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plant {
    config: PlantConfig,
    time: f64,
    state: PlantState,
    /// Step the error control proposes next \[s\].
    step_hint: f64,
    stats: Statistics,
    /// The state derivative [`Plant::feedthrough_outputs`] computed last: the first stage
    /// of the next step when time, state and inputs are still the same (a
    /// master asks for the outputs, then steps with the same inputs).
    #[serde(skip)]
    derivative_memo: DerivativeMemo,
    /// The kinematics of `state`, shared by [`Plant::kinematic_outputs`],
    /// [`Plant::outputs`] and [`Plant::outside_workspace`] (a master calls
    /// all three for the same state). Emptied whenever `state` changes.
    #[serde(skip)]
    kinematics_memo: Memo<Kinematics>,
    /// The geometry prepared for the per-pose computations, derived from
    /// the configuration on first use.
    #[serde(skip)]
    geometry_memo: Memo<PreparedGeometry>,
    /// The winch constants inverted, derived from the configuration on
    /// first use.
    #[serde(skip)]
    factors_memo: Memo<WinchFactors>,
}

/// d/dt \[x; x_dot\] = \[x_dot; x_ddot\].
fn state_derivative(velocity: &Vector6<f64>, acceleration: &Vector6<f64>) -> PlantState {
    let mut dy = PlantState::zeros();
    dy.fixed_rows_mut::<6>(0).copy_from(velocity);
    dy.fixed_rows_mut::<6>(6).copy_from(acceleration);
    dy
}

impl Plant {
    /// Checks the configuration and builds the plant at rest at `pose_start`.
    pub fn new(config: PlantConfig) -> Result<Self, PlantError> {
        config.validate()?;
        let mut state = PlantState::zeros();
        state.fixed_rows_mut::<6>(0).copy_from(&config.pose_start);
        state
            .fixed_rows_mut::<6>(6)
            .copy_from(&config.velocity_start);
        Ok(Self {
            config,
            time: 0.0,
            state,
            step_hint: FIRST_STEP,
            stats: Statistics::default(),
            derivative_memo: DerivativeMemo::default(),
            kinematics_memo: Memo::default(),
            geometry_memo: Memo::default(),
            factors_memo: Memo::default(),
        })
    }

    /// The configuration.
    pub fn config(&self) -> &PlantConfig {
        &self.config
    }

    /// Current time \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Sets the current time \[s\] (the master's start time).
    pub fn set_time(&mut self, t: f64) {
        self.time = t;
    }

    /// Pose \[m, rad\].
    pub fn pose(&self) -> Vector6<f64> {
        self.state.fixed_rows::<6>(0).into_owned()
    }

    /// Pose rates \[m/s, rad/s\].
    pub fn velocity(&self) -> Vector6<f64> {
        self.state.fixed_rows::<6>(6).into_owned()
    }

    /// Winch angles q \[rad\]: r q = L0, the unstretched cable length out of
    /// the drum, which for rigid cables is the cable length (q = l / r).
    pub fn winch_angles(&self) -> &CableVector {
        &self.kinematic_outputs().winch_angles
    }

    /// Winch speeds q_dot \[rad/s\]: r q_dot = L0_dot (for rigid cables the
    /// cable speed, q_dot = l_dot / r).
    pub fn winch_speeds(&self) -> &CableVector {
        &self.kinematic_outputs().winch_speeds
    }

    /// Integrator counters since construction.
    pub fn statistics(&self) -> Statistics {
        self.stats
    }

    /// True when the payload is on the platform at time `t`.
    pub fn payload_attached(&self, t: f64) -> bool {
        let p = &self.config.payload;
        p.enabled && t >= p.attach_time && t < p.release_time
    }

    /// The platform's inertial parameters at time `t` \[s\]: with or without payload.
    fn platform_at(&self, t: f64) -> &InertialParameters {
        if self.payload_attached(t) {
            &self.config.robot.platform_with_payload
        } else {
            &self.config.robot.platform
        }
    }

    /// Sets the state, dropping what was computed for the old one.
    fn set_state(&mut self, state: PlantState) {
        self.state = state;
        self.kinematics_memo.clear();
    }

    /// What a step changes (time, state, integrator hint and counters): a
    /// caller that may reject a successful step saves this instead of
    /// cloning the whole plant, configuration included.
    pub fn snapshot(&self) -> PlantSnapshot {
        PlantSnapshot {
            time: self.time,
            state: self.state,
            step_hint: self.step_hint,
            stats: self.stats,
        }
    }

    /// Goes back to a [`Plant::snapshot`] of this plant.
    pub fn restore(&mut self, snapshot: &PlantSnapshot) {
        self.time = snapshot.time;
        self.set_state(snapshot.state);
        self.step_hint = snapshot.step_hint;
        self.stats = snapshot.stats;
    }
}

//! One communication step, for every cable model: the integration of the
//! model's state (\[x; x_dot\] rigid, \[x; x_dot; q; q_dot\] elastic or
//! sagging) over it, cut at the payload's attach and release instants.

use nalgebra::{SVector, Vector6};

use super::elastic::winch_state;
use super::memo::Evaluated;
use super::{
    state_derivative, Plant, PlantError, PlantState, WinchStateVector, MIN_ORIENTATION_MARGIN,
};
use crate::dynamics::{
    elastic_dynamics, forward_acceleration, sagging_dynamics, CatenaryGuesses, ForwardModel,
    Inputs, PlatformState, WinchState,
};
use crate::kinematics::{CableState, PreparedGeometry};
use crate::ode::{IntegrationError, Integrator};
use crate::preset::{CableModel, CableVector, RobotParameters};

/// The error for the first input of `torque`, `disturbance` that is not
/// finite (out of line: only a refused step builds the name).
#[cold]
pub(super) fn non_finite_input(torque: &CableVector, disturbance: &Vector6<f64>) -> PlantError {
    let torques = torque.iter().enumerate().map(|(i, &v)| ("torque", i, v));
    let wrench = (disturbance.iter().enumerate()).map(|(i, &v)| ("wrench_disturbance", i, v));
    let (input, i, value) = torques
        .chain(wrench)
        .find(|(_, _, v)| !v.is_finite())
        .expect("an input is not finite");
    PlantError::NonFiniteInput {
        name: format!("{input}[{}]", i + 1),
        value,
    }
}

impl Plant {
    /// A copy of the plant's integrator: a step works on it, so that a
    /// refused step changes nothing.
    pub(super) fn integrator(&self) -> Integrator {
        Integrator {
            solver: self.config.solver,
            tolerance: self.config.tolerance,
            step_hint: self.step_hint,
            statistics: self.stats,
        }
    }

    /// The ends of the pieces of the step from now to `t_end` \[s\]: the
    /// payload's switching instants inside it, in time order, then `t_end`
    /// (attach and release are not NaN: `Plant::new` checks).
    pub(super) fn segment_ends(&self, t_end: f64) -> std::iter::Take<std::array::IntoIter<f64, 3>> {
        let t = self.time;
        let p = &self.config.payload;
        let mut cuts = [t_end; 3];
        let mut n = 0;
        for s in [
            p.attach_time.min(p.release_time),
            p.attach_time.max(p.release_time),
        ] {
            if p.enabled && s > t && s < t_end {
                cuts[n] = s;
                n += 1;
            }
        }
        cuts.into_iter().take(n + 1)
    }

    /// Advances from the current time by `h` \[s\] with the inputs held constant.
    /// On error the plant is left unchanged.
    pub fn step(
        &mut self,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
        h: f64,
    ) -> Result<(), PlantError> {
        if !torque.iter().chain(disturbance).all(|v| v.is_finite()) {
            return Err(non_finite_input(torque, disturbance));
        }
        match self.config.robot.cables.model {
            CableModel::Rigid => {
                let state =
                    self.integrate_step(&mut RigidCables, self.state, torque, disturbance, h)?;
                self.set_state(state);
            }
            CableModel::Elastic => {
                let y0 = join(&self.state, &self.winch_state);
                let y = self.integrate_step(&mut ElasticCables, y0, torque, disturbance, h)?;
                self.set_joined(&y);
            }
            CableModel::Sagging => {
                let y0 = join(&self.state, &self.winch_state);
                let mut cables = SaggingCables {
                    guesses: self.catenary_guesses,
                };
                let y = self.integrate_step(&mut cables, y0, torque, disturbance, h)?;
                self.set_joined(&y);
                // The last stage's solutions: the next step's warm start.
                self.catenary_guesses = cables.guesses;
            }
        }
        self.time += h;
        Ok(())
    }

    /// The one step loop of every cable model: integrates `y0` (the model's
    /// state at the current time) over \[t, t + h\], cut at the payload's
    /// switching instants, on a copy of the integrator; returns the state at
    /// t + h and keeps the integrator's step hint and counters. On error
    /// changes nothing but the memos.
    fn integrate_step<const N: usize, M: CableStep<N>>(
        &mut self,
        cables: &mut M,
        y0: SVector<f64, N>,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
        h: f64,
    ) -> Result<SVector<f64, N>, PlantError> {
        let t_end = self.time + h;
        let mut t = self.time;
        let mut y = y0;
        // Works on a copy of the integrator: a refused step changes nothing.
        let mut integrator = self.integrator();
        let units = M::units(&self.config.robot);
        for cut in self.segment_ends(t_end) {
            if cut <= t {
                continue;
            }
            let platform = *self.platform_at(0.5 * (t + cut));
            let robot = &self.config.robot;
            // The fields, not `self.geometry()`: the memo below is borrowed mutably.
            let geometry = self.geometry_memo.geometry(robot);
            let factors = self.factors_memo.factors(robot);
            let model = ForwardModel {
                robot,
                factors,
                platform: &platform,
            };
            let inputs = Inputs {
                torque,
                disturbance,
            };
            let start = (self.derivative_memo)
                .get(
                    t,
                    &self.state,
                    &self.winch_state,
                    torque,
                    disturbance,
                    &platform,
                )
                .map(|e| cables.first_stage(e));
            let rhs =
                |_t: f64, y: &SVector<f64, N>| cables.derivative(&model, geometry, &inputs, y);
            let integrated =
                integrator.integrate_in_units(rhs, t, cut, &y, start.as_ref(), units.as_ref());
            y = integrated.map_err(|e| match e {
                IntegrationError::RightHandSide { source, .. } => source,
                other => PlantError::Integration(other.to_string()),
            })?;
            t = cut;
        }
        self.step_hint = integrator.step_hint;
        self.stats = integrator.statistics;
        Ok(y)
    }

    /// Sets \[x; x_dot; q; q_dot\] from the elastic and sagging models' state.
    fn set_joined(&mut self, y: &CableModelState) {
        self.set_state(rows(y, 0));
        self.winch_state = rows(y, 12);
    }
}

/// The integrator's state with elastic or sagging cables: \[x; x_dot; q; q_dot\].
type CableModelState = SVector<f64, 28>;

/// \[x; x_dot; q; q_dot\] from the platform's and the winches' states.
fn join(state: &PlantState, winches: &WinchStateVector) -> CableModelState {
    let mut y = CableModelState::zeros();
    y.fixed_rows_mut::<12>(0).copy_from(state);
    y.fixed_rows_mut::<16>(12).copy_from(winches);
    y
}

/// What a cable model gives the step loop: the derivative of its
/// integrator state (N components, \[x; x_dot\] first).
trait CableStep<const N: usize> {
    /// d/dt `y` for the platform, geometry and inputs of `model`, `inputs`.
    fn derivative(
        &mut self,
        model: &ForwardModel,
        geometry: &PreparedGeometry,
        inputs: &Inputs,
        y: &SVector<f64, N>,
    ) -> Result<SVector<f64, N>, PlantError>;

    /// The units the error control measures the components in (see
    /// `Integrator::integrate_in_units`); `None`: the state's own.
    fn units(_robot: &RobotParameters) -> Option<SVector<f64, N>> {
        None
    }

    /// The derivative the plant's outputs computed at the step's start
    /// for its inputs and platform (`Plant::feedthrough_outputs`), taken as
    /// the first stage: the same evaluation from the same arguments, so
    /// reusing it changes no bit of the result.
    fn first_stage(&mut self, evaluated: &Evaluated) -> SVector<f64, N>;
}

/// Rows `offset .. offset + R` of `y`, copied (`into_owned` of a view goes
/// through nalgebra's iterator allocation, element by element, not inlined).
#[inline(always)]
fn rows<const R: usize, const N: usize>(y: &SVector<f64, N>, offset: usize) -> SVector<f64, R> {
    let mut rows = [0.0; R];
    rows.copy_from_slice(&y.as_slice()[offset..offset + R]);
    SVector::from(rows)
}

/// The pose and rates of the state \[x; x_dot; ...\].
#[inline(always)]
fn pose_velocity<const N: usize>(y: &SVector<f64, N>) -> (Vector6<f64>, Vector6<f64>) {
    (rows(y, 0), rows(y, 6))
}

/// Refuses the pose whose cables are `cables` near the Euler-angle
/// singularity, from |cos theta| of the cables' sines and cosines (one cos
/// less). The cables are built in place by each model, not returned from
/// here: a returned `CableState` is copied.
#[inline(always)]
fn check_orientation(cables: &CableState, pose: &Vector6<f64>) -> Result<(), PlantError> {
    if cables.trig.ct.abs() < MIN_ORIENTATION_MARGIN {
        return Err(PlantError::NearSingularOrientation { theta: pose[4] });
    }
    Ok(())
}

/// Rigid cables: \[x; x_dot\].
struct RigidCables;

impl CableStep<12> for RigidCables {
    // Inlined into the integrator's stages, as the closure it replaces was.
    #[inline(always)]
    fn derivative(
        &mut self,
        model: &ForwardModel,
        geometry: &PreparedGeometry,
        inputs: &Inputs,
        y: &PlantState,
    ) -> Result<PlantState, PlantError> {
        let (pose, velocity) = pose_velocity(y);
        let cables = CableState::from_prepared(geometry, &pose);
        check_orientation(&cables, &pose)?;
        let acceleration =
            forward_acceleration(model, &PlatformState::new(&cables, &velocity), inputs)?;
        Ok(state_derivative(&velocity, &acceleration))
    }

    fn first_stage(&mut self, evaluated: &Evaluated) -> PlantState {
        evaluated.derivative.fixed_rows::<12>(0).into_owned()
    }
}

/// d/dt \[x; x_dot; q; q_dot\] from the accelerations.
pub(super) fn cable_model_derivative(
    velocity: &Vector6<f64>,
    acceleration: &Vector6<f64>,
    winches: &WinchState,
    winch_acceleration: &CableVector,
) -> CableModelState {
    let mut dy = CableModelState::zeros();
    dy.fixed_rows_mut::<6>(0).copy_from(velocity);
    dy.fixed_rows_mut::<6>(6).copy_from(acceleration);
    dy.fixed_rows_mut::<8>(12).copy_from(&winches.speed);
    dy.fixed_rows_mut::<8>(20).copy_from(winch_acceleration);
    dy
}

/// The error control of the elastic and sagging models counts a winch
/// angle's or speed's error as the cable length (rate) it pays out, r q and
/// r q_dot \[m, m/s\], like the platform's position: in radians, with
/// r = 0.0225 m/rad, the absolute tolerance would ask 44 times more of the
/// cable than of the platform, and the steps shrink to meet it.
fn winch_units(robot: &RobotParameters) -> Option<CableModelState> {
    let mut u = CableModelState::repeat(1.0);
    let r = &robot.winches.ratio;
    u.fixed_rows_mut::<8>(12).copy_from(r);
    u.fixed_rows_mut::<8>(20).copy_from(r);
    Some(u)
}

/// Elastic cables: \[x; x_dot; q; q_dot\].
struct ElasticCables;

impl CableStep<28> for ElasticCables {
    fn derivative(
        &mut self,
        model: &ForwardModel,
        geometry: &PreparedGeometry,
        inputs: &Inputs,
        y: &CableModelState,
    ) -> Result<CableModelState, PlantError> {
        let (pose, velocity) = pose_velocity(y);
        let cables = CableState::from_prepared(geometry, &pose);
        check_orientation(&cables, &pose)?;
        let winches = winch_state(&rows(y, 12));
        let d = elastic_dynamics(
            model,
            &PlatformState::new(&cables, &velocity),
            &winches,
            inputs,
        )?;
        Ok(cable_model_derivative(
            &velocity,
            &d.acceleration,
            &winches,
            &d.winch_acceleration,
        ))
    }

    fn units(robot: &RobotParameters) -> Option<CableModelState> {
        winch_units(robot)
    }

    fn first_stage(&mut self, evaluated: &Evaluated) -> CableModelState {
        evaluated.derivative
    }
}

/// Sagging cables: \[x; x_dot; q; q_dot\], each stage's catenaries
/// warm-started from the last solve, wherever it was.
struct SaggingCables {
    guesses: CatenaryGuesses,
}

impl CableStep<28> for SaggingCables {
    fn derivative(
        &mut self,
        model: &ForwardModel,
        geometry: &PreparedGeometry,
        inputs: &Inputs,
        y: &CableModelState,
    ) -> Result<CableModelState, PlantError> {
        let (pose, velocity) = pose_velocity(y);
        let cables = CableState::from_prepared(geometry, &pose);
        check_orientation(&cables, &pose)?;
        let winches = winch_state(&rows(y, 12));
        let d = sagging_dynamics(
            model,
            geometry,
            &pose,
            &PlatformState::new(&cables, &velocity),
            &winches,
            inputs,
            &mut self.guesses,
        )?;
        Ok(cable_model_derivative(
            &velocity,
            &d.acceleration,
            &winches,
            &d.winch_acceleration,
        ))
    }

    fn units(robot: &RobotParameters) -> Option<CableModelState> {
        winch_units(robot)
    }

    /// The outputs' solutions at the start: the next stage's warm start, as
    /// when the step evaluates its first stage itself.
    fn first_stage(&mut self, evaluated: &Evaluated) -> CableModelState {
        self.guesses = evaluated.guesses;
        evaluated.derivative
    }
}

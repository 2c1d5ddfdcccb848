//! The CoGiRo plant: rigid cables, winches with inertia and friction, a
//! payload that can be attached and released, integrated with error control.
//!
//! The state is \[x; x_dot\] (12). Over one step the motor torques and the
//! disturbance are held constant (zero-order hold, as an FMI master gives
//! them). The integration stops exactly at the payload attach and release
//! instants, where the platform's inertial parameters switch.

use nalgebra::{SVector, Vector6};
use serde::{Deserialize, Serialize};

use crate::control::{validate_known_model, ControlError};
use crate::dynamics::{
    forward_acceleration, forward_dynamics_with_speeds, DynamicsError, WinchFactors,
};
use crate::kinematics::{orientation_margin, winch_angles, CableState, PreparedGeometry};
use crate::ode::{
    integrate_from, integrate_kutta3, integrate_kutta32, IntegrationError, Statistics, Tolerance,
};
use crate::preset::{CableVector, InertialParameters, RobotParameters};

/// State of the integrator: \[x; x_dot\].
pub type PlantState = SVector<f64, 12>;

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

/// Smallest |cos(theta)| the plant accepts before it stops with an error.
pub const MIN_ORIENTATION_MARGIN: f64 = 0.05;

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

/// The plant's integrator.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Solver {
    /// Dormand-Prince 5(4) with error control (`tolerance`): accurate for any
    /// communication step, about seven right-hand sides per millisecond.
    DormandPrince,
    /// Kutta's third-order Runge-Kutta in equal substeps of at most
    /// `max_step` \[s\]: three right-hand sides per substep (two when the
    /// master read the outputs first), no error control. `max_step` must be
    /// inside the stability limit that [`Plant::new`] checks (see
    /// [`kutta3_step_limit`]).
    Kutta3 {
        /// Largest substep \[s\].
        max_step: f64,
    },
    /// Kutta's third-order Runge-Kutta with error control (`tolerance`), the
    /// embedded midpoint solution as error estimate: three right-hand sides
    /// per substep (two when the master read the outputs first), and a step
    /// the tolerance accepts whole is [`Solver::Kutta3`]'s step to the bit.
    Kutta32,
}

/// Smallest `max_step` \[s\] [`Plant::new`] accepts for [`Solver::Kutta3`].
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

/// Why the plant refused a configuration or a step.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlantError {
    /// A parameter is out of range.
    #[error(transparent)]
    Parameter(#[from] ControlError),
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

/// What the plant shows the outside world at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantOutputs {
    /// Pose, rates, cable and winch positions and speeds: what the state
    /// alone determines.
    pub kinematic: KinematicOutputs,
    /// x_ddot \[m/s^2, rad/s^2\].
    pub acceleration: Vector6<f64>,
    /// Cable tensions t \[N\].
    pub tensions: CableVector,
    /// Number of cables whose rigid-cable tension is negative (they would go slack).
    pub slack_cables: u32,
}

/// The part of [`PlantOutputs`] that depends on the inputs, see
/// [`Plant::feedthrough_outputs`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeedthroughOutputs {
    /// x_ddot \[m/s^2, rad/s^2\].
    pub acceleration: Vector6<f64>,
    /// Cable tensions t \[N\].
    pub tensions: CableVector,
    /// Number of cables whose rigid-cable tension is negative (they would go slack).
    pub slack_cables: u32,
}

/// The time-varying part of a [`Plant`], see [`Plant::snapshot`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantSnapshot {
    time: f64,
    state: PlantState,
    step_hint: f64,
    stats: Statistics,
}

/// The part of [`PlantOutputs`] that the state alone determines (no input).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KinematicOutputs {
    /// x \[m, rad\].
    pub pose: Vector6<f64>,
    /// x_dot \[m/s, rad/s\].
    pub velocity: Vector6<f64>,
    /// Cable lengths L \[m\].
    pub cable_lengths: CableVector,
    /// Cable speeds L_dot \[m/s\].
    pub cable_speeds: CableVector,
    /// Winch angles q = L / r \[rad\].
    pub winch_angles: CableVector,
    /// Winch speeds q_dot \[rad/s\].
    pub winch_speeds: CableVector,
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

/// A cache, not part of the plant's value: equal to any other (the plant's
/// equality ignores it) and not serialized (a restored plant computes it
/// again).
#[derive(Clone, Debug)]
struct Memo<T>(std::cell::OnceCell<T>);

impl<T> Default for Memo<T> {
    fn default() -> Self {
        Self(std::cell::OnceCell::new())
    }
}

impl<T> PartialEq for Memo<T> {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl Memo<PreparedGeometry> {
    /// The geometry of `robot` (always the plant's own) prepared.
    fn geometry(&self, robot: &RobotParameters) -> &PreparedGeometry {
        self.0
            .get_or_init(|| PreparedGeometry::from(&robot.geometry))
    }
}

impl Memo<WinchFactors> {
    /// The winch factors of `robot` (always the plant's own).
    fn factors(&self, robot: &RobotParameters) -> &WinchFactors {
        self.0.get_or_init(|| WinchFactors::new(robot))
    }
}

/// Cables and outputs of one state: what the state alone determines.
#[derive(Clone, Debug)]
struct Kinematics {
    cables: CableState,
    outputs: KinematicOutputs,
}

/// Where and for which inputs a state derivative was evaluated.
#[derive(Clone, Copy, Debug)]
struct Evaluated {
    time: f64,
    state: PlantState,
    torque: CableVector,
    disturbance: Vector6<f64>,
    platform: InertialParameters,
    derivative: PlantState,
}

/// A cache, not part of the plant's value: ignored by equality and
/// serialization (a restored plant simply evaluates once more).
#[derive(Clone, Debug, Default)]
struct DerivativeMemo(std::cell::Cell<Option<Evaluated>>);

impl PartialEq for DerivativeMemo {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl DerivativeMemo {
    /// The derivative for exactly these arguments, if it is the one kept
    /// (`&mut self`: read in place, not copied out of the `Cell`).
    fn get(
        &mut self,
        time: f64,
        state: &PlantState,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
        platform: &InertialParameters,
    ) -> Option<PlantState> {
        self.0
            .get_mut()
            .as_ref()
            .filter(|e| {
                e.time == time
                    && e.state == *state
                    && e.torque == *torque
                    && e.disturbance == *disturbance
                    && e.platform == *platform
            })
            .map(|e| e.derivative)
    }
}

/// The error for the first input of `torque`, `disturbance` that is not
/// finite (out of line: only a refused step builds the name).
#[cold]
fn non_finite_input(torque: &CableVector, disturbance: &Vector6<f64>) -> PlantError {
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

/// d/dt \[x; x_dot\] = \[x_dot; x_ddot\].
fn state_derivative(velocity: &Vector6<f64>, acceleration: &Vector6<f64>) -> PlantState {
    let mut dy = PlantState::zeros();
    dy.fixed_rows_mut::<6>(0).copy_from(velocity);
    dy.fixed_rows_mut::<6>(6).copy_from(acceleration);
    dy
}

fn check_inertial(name: &str, p: &InertialParameters) -> Result<(), ControlError> {
    for (i, &v) in p.0.iter().enumerate() {
        if !v.is_finite() {
            return Err(ControlError::InvalidParameter {
                name: format!("{name}[{}]", i + 1),
                value: v,
                reason: "must be finite",
            });
        }
    }
    if p.mass() <= 0.0 {
        return Err(ControlError::InvalidParameter {
            name: format!("{name}[10]"),
            value: p.mass(),
            reason: "the mass M must be > 0",
        });
    }
    // The inertia about the centre of mass, I_p + M [S]x [S]x, must be positive definite.
    let s = p.first_moment() / p.mass();
    let sx = s.cross_matrix();
    let about_com = p.inertia() + sx * sx * p.mass();
    let min_eig = about_com.symmetric_eigen().eigenvalues.min();
    if min_eig.is_nan() || min_eig <= 0.0 {
        return Err(ControlError::InvalidParameter {
            name: format!("{name}[1..6]"),
            value: min_eig,
            reason: "the inertia tensor about the centre of mass is not positive definite (smallest eigenvalue shown)",
        });
    }
    Ok(())
}

impl Plant {
    /// Checks the configuration and builds the plant at rest at `pose_start`.
    pub fn new(config: PlantConfig) -> Result<Self, PlantError> {
        let robot = &config.robot;
        validate_known_model(robot)?;
        check_inertial("chi_p", &robot.platform)?;
        check_inertial("payload_chi_p", &robot.platform_with_payload)?;
        let w = &robot.winches;
        for i in 0..w.ratio.len() {
            for (name, v, positive) in [
                ("Ia", w.inertia[i], true),
                ("Fv", w.viscous[i], false),
                ("Fc", w.coulomb[i], false),
            ] {
                let ok = v.is_finite() && if positive { v > 0.0 } else { v >= 0.0 };
                if !ok {
                    return Err(ControlError::InvalidParameter {
                        name: format!("{name}[{}]", i + 1),
                        value: v,
                        reason: if positive {
                            "must be > 0"
                        } else {
                            "must be >= 0"
                        },
                    }
                    .into());
                }
            }
        }
        let tol = &config.tolerance;
        for (name, v) in [
            ("tolerance", tol.relative),
            ("absolute_tolerance", tol.absolute),
        ] {
            if !(v.is_finite() && v > 0.0 && v < 1.0) {
                return Err(ControlError::InvalidParameter {
                    name: name.into(),
                    value: v,
                    reason: "must be in (0, 1)",
                }
                .into());
            }
        }
        if let Solver::Kutta3 { max_step } = config.solver {
            // Below a microsecond the fixed-step solver would take a million
            // substeps per millisecond: the error-controlled one is the tool.
            if !(max_step >= MIN_MAX_STEP && max_step.is_finite()) {
                return Err(ControlError::InvalidParameter {
                    name: "max_step".into(),
                    value: max_step,
                    reason: "must be finite and >= 1e-6 s",
                }
                .into());
            }
            let limit = kutta3_step_limit(robot);
            if max_step > limit {
                return Err(PlantError::UnstableStep {
                    value: max_step,
                    limit,
                });
            }
        }
        let p = &config.payload;
        for (name, v) in [
            ("payload_attach_time", p.attach_time),
            ("payload_release_time", p.release_time),
        ] {
            if v.is_nan() {
                return Err(ControlError::InvalidParameter {
                    name: name.into(),
                    value: v,
                    reason: "must not be NaN",
                }
                .into());
            }
        }
        for i in 0..6 {
            for (name, v) in [
                ("pose_start", config.pose_start[i]),
                ("velocity_start", config.velocity_start[i]),
            ] {
                if !v.is_finite() {
                    return Err(ControlError::InvalidParameter {
                        name: format!("{name}[{}]", i + 1),
                        value: v,
                        reason: "must be finite",
                    }
                    .into());
                }
            }
        }
        if orientation_margin(&config.pose_start) < MIN_ORIENTATION_MARGIN {
            return Err(PlantError::NearSingularOrientation {
                theta: config.pose_start[4],
            });
        }
        let mut state = PlantState::zeros();
        state.fixed_rows_mut::<6>(0).copy_from(&config.pose_start);
        state
            .fixed_rows_mut::<6>(6)
            .copy_from(&config.velocity_start);
        Ok(Self {
            config,
            time: 0.0,
            state,
            step_hint: 1e-3,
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

    /// Integrator counters since construction.
    pub fn statistics(&self) -> Statistics {
        self.stats
    }

    /// True when the payload is on the platform at time `t`.
    pub fn payload_attached(&self, t: f64) -> bool {
        let p = &self.config.payload;
        p.enabled && t >= p.attach_time && t < p.release_time
    }

    fn platform_at(&self, t: f64) -> &InertialParameters {
        if self.payload_attached(t) {
            &self.config.robot.platform_with_payload
        } else {
            &self.config.robot.platform
        }
    }

    /// Outputs at the current time for the inputs `torque` \[N m\] and `disturbance` \[N, N m\].
    pub fn outputs(
        &self,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
    ) -> Result<PlantOutputs, PlantError> {
        let FeedthroughOutputs {
            acceleration,
            tensions,
            slack_cables,
        } = self.feedthrough_outputs(torque, disturbance)?;
        Ok(PlantOutputs {
            kinematic: *self.kinematic_outputs(),
            acceleration,
            tensions,
            slack_cables,
        })
    }

    /// The outputs that depend on the inputs: the same values as the
    /// corresponding fields of [`Plant::outputs`], without copying the
    /// [`Plant::kinematic_outputs`] (an FMU writes those from the reference).
    pub fn feedthrough_outputs(
        &self,
        torque: &CableVector,
        disturbance: &Vector6<f64>,
    ) -> Result<FeedthroughOutputs, PlantError> {
        let Kinematics {
            cables,
            outputs: kinematic,
        } = self.kinematics();
        let platform = self.platform_at(self.time);
        // The cable speeds of the kinematic outputs: the same J x_dot.
        let dynamics = forward_dynamics_with_speeds(
            &self.config.robot,
            self.factors(),
            platform,
            cables,
            &kinematic.velocity,
            &kinematic.cable_speeds,
            torque,
            disturbance,
        )?;
        self.derivative_memo.0.set(Some(Evaluated {
            time: self.time,
            state: self.state,
            torque: *torque,
            disturbance: *disturbance,
            platform: *platform,
            derivative: state_derivative(&kinematic.velocity, &dynamics.acceleration),
        }));
        Ok(FeedthroughOutputs {
            acceleration: dynamics.acceleration,
            tensions: dynamics.tensions,
            slack_cables: dynamics.tensions.iter().filter(|&&t| t < 0.0).count() as u32,
        })
    }

    /// The outputs that depend on the state alone, not on the inputs: the
    /// same values as the corresponding fields of [`Plant::outputs`].
    pub fn kinematic_outputs(&self) -> &KinematicOutputs {
        &self.kinematics().outputs
    }

    /// The workspace test of [`crate::control::outside_workspace`] for the
    /// current pose, from the kinematics the outputs use (no second
    /// rotation): `Some(j)` (0..3, the position coordinate at fault) when a
    /// cable attach point is outside the frame.
    pub fn outside_workspace(&self) -> Option<usize> {
        let Kinematics { cables, outputs } = self.kinematics();
        self.geometry().frame.attach_point_outside(
            &outputs.pose.fixed_rows::<3>(0).into_owned(),
            &cables.lever_arms,
        )
    }

    /// The winch constants inverted.
    fn factors(&self) -> &WinchFactors {
        self.factors_memo.factors(&self.config.robot)
    }

    /// The geometry prepared for the per-pose computations.
    fn geometry(&self) -> &PreparedGeometry {
        self.geometry_memo.geometry(&self.config.robot)
    }

    /// The kinematics of the current state, computed on first use.
    fn kinematics(&self) -> &Kinematics {
        self.kinematics_memo.0.get_or_init(|| {
            let robot = &self.config.robot;
            let pose = self.pose();
            let velocity = self.velocity();
            let cables = CableState::from_prepared(self.geometry(), &pose);
            let cable_speeds = cables.cable_speeds(&velocity);
            let ratio = &robot.winches.ratio;
            let outputs = KinematicOutputs {
                pose,
                velocity,
                cable_lengths: cables.lengths,
                cable_speeds,
                winch_angles: winch_angles(&cables.lengths, ratio),
                winch_speeds: cable_speeds.component_div(ratio),
            };
            Kinematics { cables, outputs }
        })
    }

    /// Sets the state, dropping what was computed for the old one.
    fn set_state(&mut self, state: PlantState) {
        self.state = state;
        self.kinematics_memo.0.take();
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
        let t_end = self.time + h;
        let mut t = self.time;
        let mut state = self.state;
        let mut step_hint = self.step_hint;
        let mut stats = self.stats;
        // Cut the interval at the payload switching instants inside it, in
        // time order (attach and release are not NaN: `Plant::new` checks).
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
        for cut in cuts.into_iter().take(n + 1) {
            if cut <= t {
                continue;
            }
            let platform = *self.platform_at(0.5 * (t + cut));
            let robot = &self.config.robot;
            // The fields, not `self.geometry()`: the memo below is borrowed mutably.
            let geometry = self.geometry_memo.geometry(robot);
            let factors = self.factors_memo.factors(robot);
            let rhs = |_t: f64, y: &PlantState| -> Result<PlantState, PlantError> {
                let pose = y.fixed_rows::<6>(0).into_owned();
                let velocity = y.fixed_rows::<6>(6).into_owned();
                let cables = CableState::from_prepared(geometry, &pose);
                // |cos theta| from the cables' sines and cosines (one cos less).
                if cables.trig.ct.abs() < MIN_ORIENTATION_MARGIN {
                    return Err(PlantError::NearSingularOrientation { theta: pose[4] });
                }
                let acceleration = forward_acceleration(
                    robot,
                    factors,
                    &platform,
                    &cables,
                    &velocity,
                    torque,
                    disturbance,
                )?;
                Ok(state_derivative(&velocity, &acceleration))
            };
            // Same evaluation as in `outputs` (same function, same
            // arguments), so reusing it changes no bit of the result; the
            // memo's key (time and state) fails after a payload cut.
            let start = self
                .derivative_memo
                .get(t, &state, torque, disturbance, &platform);
            let integrated = match self.config.solver {
                Solver::DormandPrince => integrate_from(
                    rhs,
                    t,
                    cut,
                    &state,
                    start.as_ref(),
                    &self.config.tolerance,
                    &mut step_hint,
                    &mut stats,
                ),
                Solver::Kutta3 { max_step } => {
                    integrate_kutta3(rhs, t, cut, &state, start.as_ref(), max_step, &mut stats)
                }
                Solver::Kutta32 => integrate_kutta32(
                    rhs,
                    t,
                    cut,
                    &state,
                    start.as_ref(),
                    &self.config.tolerance,
                    &mut step_hint,
                    &mut stats,
                ),
            };
            state = integrated.map_err(|e| match e {
                IntegrationError::RightHandSide { source, .. } => source,
                other => PlantError::Integration(other.to_string()),
            })?;
            t = cut;
        }
        self.set_state(state);
        self.time = t_end;
        self.step_hint = step_hint;
        self.stats = stats;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    //! The two memos: a kept value is used only for exactly the state (and,
    //! for the derivative, time, inputs and payload) it was computed for.
    use super::*;
    use crate::control::{holding_torques, outside_workspace};
    use crate::preset::{cogiro_robot, cogiro_trajectory};

    const H: f64 = 1e-3;

    fn config(solver: Solver, payload: PayloadSchedule) -> PlantConfig {
        PlantConfig {
            robot: cogiro_robot(),
            payload,
            pose_start: cogiro_trajectory().poses[0],
            velocity_start: Vector6::new(0.05, -0.03, 0.02, 0.01, -0.02, 0.03),
            tolerance: Tolerance {
                relative: 1e-8,
                absolute: 1e-9,
            },
            solver,
        }
    }

    fn no_payload() -> PayloadSchedule {
        PayloadSchedule {
            enabled: false,
            attach_time: 0.0,
            release_time: 0.0,
        }
    }

    fn solvers() -> [Solver; 3] {
        [
            Solver::DormandPrince,
            Solver::Kutta3 { max_step: H },
            Solver::Kutta32,
        ]
    }

    /// Torques that hold the platform, plus a push that makes it move.
    fn torques(plant: &Plant) -> (CableVector, CableVector) {
        let robot = &plant.config().robot;
        let (holding, _) = holding_torques(robot, &robot.platform, &plant.pose());
        let other = holding + CableVector::from_fn(|i, _| 3.0 * (i as f64 - 3.5));
        (holding, other)
    }

    /// A plant built afresh at `plant`'s state: nothing kept.
    fn fresh_at(plant: &Plant) -> Plant {
        let mut c = plant.config().clone();
        c.pose_start = plant.pose();
        c.velocity_start = plant.velocity();
        let mut fresh = Plant::new(c).unwrap();
        fresh.set_time(plant.time());
        fresh
    }

    #[test]
    fn kept_derivative_gives_the_same_step_as_none() {
        for solver in solvers() {
            let mut with_memo = Plant::new(config(solver, no_payload())).unwrap();
            let (torque, _) = torques(&with_memo);
            let mut without = with_memo.clone();
            let disturbance = Vector6::new(1.0, -2.0, 3.0, 0.1, -0.2, 0.3);
            with_memo.outputs(&torque, &disturbance).unwrap();
            with_memo.step(&torque, &disturbance, H).unwrap();
            without.step(&torque, &disturbance, H).unwrap();
            assert_eq!(with_memo.state, without.state);
            assert_ne!(
                with_memo.state,
                Plant::new(config(solver, no_payload())).unwrap().state
            );
        }
    }

    #[test]
    fn derivative_for_other_inputs_is_not_used() {
        for solver in solvers() {
            let start = Plant::new(config(solver, no_payload())).unwrap();
            let (torque, _) = torques(&start);
            let disturbance = Vector6::new(1.0, 0.0, 5.0, 0.0, 0.0, 0.5);
            let mut expected = start.clone();
            expected.step(&torque, &disturbance, H).unwrap();
            // Outputs for inputs that differ in their last component only.
            let mut last_torque = torque;
            last_torque[7] += 5.0;
            let mut last_moment = disturbance;
            last_moment[5] -= 1.0;
            for (t, d) in [(&last_torque, &disturbance), (&torque, &last_moment)] {
                let mut plant = start.clone();
                plant.outputs(t, d).unwrap();
                plant.step(&torque, &disturbance, H).unwrap();
                assert_eq!(plant.state, expected.state, "{solver:?}");
            }
        }
    }

    #[test]
    fn derivative_at_another_state_is_not_used() {
        for solver in solvers() {
            let mut plant = Plant::new(config(solver, no_payload())).unwrap();
            let (torque, _) = torques(&plant);
            plant.outputs(&torque, &Vector6::zeros()).unwrap();
            plant.step(&torque, &Vector6::zeros(), H).unwrap();
            // Back to the time of the kept derivative, at the new state.
            plant.set_time(0.0);
            let mut expected = fresh_at(&plant);
            expected.step(&torque, &Vector6::zeros(), H).unwrap();
            plant.step(&torque, &Vector6::zeros(), H).unwrap();
            assert_eq!(plant.state, expected.state, "{solver:?}");
            // Same time and pose, other rates (a snapshot of a twin plant).
            let mut twin_config = config(solver, no_payload());
            twin_config.velocity_start[5] = -0.01;
            let mut twin = Plant::new(twin_config).unwrap();
            let mut plant = Plant::new(config(solver, no_payload())).unwrap();
            plant.outputs(&torque, &Vector6::zeros()).unwrap();
            plant.restore(&twin.snapshot());
            plant.step(&torque, &Vector6::zeros(), H).unwrap();
            twin.step(&torque, &Vector6::zeros(), H).unwrap();
            assert_eq!(plant.state, twin.state, "{solver:?}");
        }
    }

    #[test]
    fn derivative_at_another_time_or_payload_is_not_used() {
        // The payload is on from t = 0.5 s: the same state at t = 0 and at
        // t = 0.5 has other dynamics.
        let payload = PayloadSchedule {
            enabled: true,
            attach_time: 0.5,
            release_time: 10.0,
        };
        for solver in solvers() {
            let start = Plant::new(config(solver, payload)).unwrap();
            let (torque, _) = torques(&start);
            let mut expected = start.clone();
            expected.set_time(0.5);
            expected.step(&torque, &Vector6::zeros(), H).unwrap();
            let mut plant = start.clone();
            plant.outputs(&torque, &Vector6::zeros()).unwrap();
            plant.set_time(0.5);
            plant.step(&torque, &Vector6::zeros(), H).unwrap();
            assert_eq!(plant.state, expected.state, "{solver:?}");
            // The payload makes a difference, so the test can fail.
            let mut unloaded = start.clone();
            unloaded.step(&torque, &Vector6::zeros(), H).unwrap();
            assert_ne!(plant.state, unloaded.state);
        }
        // A step across the attach instant: the second part starts from
        // another state with the other platform.
        let payload = PayloadSchedule {
            attach_time: 0.4 * H,
            ..payload
        };
        let start = Plant::new(config(Solver::Kutta3 { max_step: H }, payload)).unwrap();
        let (torque, _) = torques(&start);
        let mut expected = start.clone();
        expected.step(&torque, &Vector6::zeros(), H).unwrap();
        let mut plant = start;
        plant.outputs(&torque, &Vector6::zeros()).unwrap();
        plant.step(&torque, &Vector6::zeros(), H).unwrap();
        assert_eq!(plant.state, expected.state);
    }

    #[test]
    fn kinematics_follow_the_state() {
        for solver in solvers() {
            let mut plant = Plant::new(config(solver, no_payload())).unwrap();
            let (_, torque) = torques(&plant);
            let before = *plant.kinematic_outputs();
            assert_eq!(before, *fresh_at(&plant).kinematic_outputs());
            let snapshot = plant.snapshot();
            plant.step(&torque, &Vector6::zeros(), H).unwrap();
            // After a step: the new state's, not the kept ones.
            let after = *plant.kinematic_outputs();
            assert_ne!(after, before);
            let fresh = fresh_at(&plant);
            assert_eq!(after, *fresh.kinematic_outputs());
            let outputs = plant.outputs(&torque, &Vector6::zeros()).unwrap();
            assert_eq!(outputs, fresh.outputs(&torque, &Vector6::zeros()).unwrap());
            // After a restore: the old state's again.
            plant.restore(&snapshot);
            assert_eq!(*plant.kinematic_outputs(), before);
            assert_eq!(
                plant.outputs(&torque, &Vector6::zeros()).unwrap().kinematic,
                before
            );
        }
    }

    #[test]
    fn a_non_finite_input_is_named_and_changes_nothing() {
        let mut plant = Plant::new(config(Solver::Kutta3 { max_step: H }, no_payload())).unwrap();
        let (torque, _) = torques(&plant);
        let before = plant.clone();
        let mut bad_torque = torque;
        bad_torque[3] = f64::NAN;
        bad_torque[5] = f64::INFINITY;
        let mut bad_wrench = Vector6::zeros();
        bad_wrench[5] = f64::NEG_INFINITY;
        for (t, d, name, value) in [
            (&bad_torque, &Vector6::zeros(), "torque[4]", f64::NAN),
            (
                &torque,
                &bad_wrench,
                "wrench_disturbance[6]",
                f64::NEG_INFINITY,
            ),
            (&bad_torque, &bad_wrench, "torque[4]", f64::NAN),
        ] {
            match plant.step(t, d, H) {
                Err(PlantError::NonFiniteInput { name: n, value: v }) => {
                    assert_eq!(n, name);
                    // Bits: the NaN itself, not just any non-finite value.
                    assert_eq!(v.to_bits(), value.to_bits(), "{n}");
                }
                other => panic!("{other:?}"),
            }
            assert_eq!(plant.snapshot(), before.snapshot());
        }
    }

    #[test]
    fn outside_workspace_is_the_controller_test_of_the_current_pose() {
        let robot = cogiro_robot();
        let mut inside = Plant::new(config(Solver::DormandPrince, no_payload())).unwrap();
        assert_eq!(inside.outside_workspace(), None);
        for (pose, fault) in [
            (Vector6::new(7.3, 0.0, 1.3, 0.0, 0.0, 0.0), Some(0)),
            (Vector6::new(0.0, 5.3, 1.3, 0.0, 0.0, 0.2), Some(1)),
            (Vector6::new(0.0, 0.0, 0.05, 0.2, 0.0, 0.0), Some(2)),
            (Vector6::new(1.0, -1.0, 2.0, 0.1, -0.1, 0.5), None),
        ] {
            let mut c = config(Solver::DormandPrince, no_payload());
            c.pose_start = pose;
            let plant = Plant::new(c).unwrap();
            assert_eq!(plant.outside_workspace(), fault, "{pose}");
            assert_eq!(outside_workspace(&robot.geometry, &pose), fault);
        }
        // Out of the frame after a step with absurd torques: the check
        // looks at the new pose, not at the kept kinematics of the old one.
        let torque = CableVector::from_fn(|i, _| if i < 4 { 5e4 } else { 0.0 });
        while inside.outside_workspace().is_none() {
            inside.step(&torque, &Vector6::zeros(), H).unwrap();
            assert_eq!(
                inside.outside_workspace(),
                outside_workspace(&robot.geometry, &inside.pose())
            );
            assert!(inside.time() < 1.0, "never left the frame");
        }
    }
}

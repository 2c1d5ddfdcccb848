//! Adaptive non-singular terminal sliding mode controller, eqs. (36), (49)-(52),
//! with the tension distribution of eq. (25) (see docs/model.md for the signs).
//!
//! One control update, at time t with the measured pose x and rates x_dot:
//! - e = x - x_d, e_dot = x_dot - x_d_dot;
//! - s = e + beta |e_dot|^gamma sign(e_dot) (36);
//! - v = x_d_ddot - 1/(beta gamma) |e_dot|^(2 - gamma) sign(e_dot) (50);
//! - u_s = -K1 s - K2 |s|^rho sign(s) (51);
//! - F_ext = Phi(x, x_dot, v) chi_hat + u_s (49);
//! - the platform part w = Phi_p chi_hat_p + u_s is distributed on the cables
//!   (-J^T t = w, t in \[t_min, t_max\]) and the torques are
//!   Gamma = R t - Phi_a chi_hat_a, so that -J^T R^-1 Gamma = F_ext;
//! - chi_hat_dot = -beta gamma Lambda Phi^T (|e_dot|^(gamma - 1) o s), the
//!   corrected eq. (52).
//!
//! The baselines of [`ControllerConfig::law`] ([`computed_torque`],
//! [`sliding_mode`]) share the model-based path from v and u_s to the torques
//! ([`ModelCommand`]); docs/controllers.md documents every law.

mod computed_torque;
mod law;
mod sliding_mode;

pub use law::{law_code, law_from_code, ComputedTorqueGains, Law, LawConfig, SlidingModeGains};

use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

use crate::dynamics::{PlatformRegressor, RegressorAtState, WinchFactors, WinchMotion};
use crate::feedback::FeedbackConfig;
use crate::kinematics::{orientation_margin, CableState, PreparedGeometry};
use crate::preset::{
    CableVector, ControllerGains, ParameterVector, RobotParameters, TrajectorySpec, CABLES,
    PLATFORM_PARAMETERS,
};
use crate::robot::{
    outside_workspace, validate_shared_parameters, InvalidParameter,
    MIN_TRAJECTORY_ORIENTATION_MARGIN,
};
use crate::tension::{
    distribute_from_jacobian, distribute_with_part_from_jacobian, TensionSolution, TensionStatus,
};
use crate::trajectory::{Trajectory, TrajectoryError, TrajectorySample};

/// Everything the controller is configured with.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerConfig {
    /// The controller's own model of the robot. Only the geometry, the winch
    /// ratios, gravity, the friction-sign width and the tension limits are
    /// read; the inertial and friction parameters come from `chi_hat_start`.
    pub model: RobotParameters,
    /// beta, gamma, rho, K1, K2, Lambda.
    pub gains: ControllerGains,
    /// Initial estimate of chi = \[chi_p; I_a; F_v; F_c\].
    pub chi_hat_start: ParameterVector,
    /// The reference trajectory.
    pub trajectory: TrajectorySpec,
    /// What the pose and rate come from: the inputs or the winch encoders
    /// (read by the controller FMU, see [`crate::feedback`]).
    pub feedback: FeedbackConfig,
    /// The control law (the adaptive NTSM or a baseline) and the baselines' gains.
    pub law: LawConfig,
}

/// A configuration value out of its range.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ControlError {
    /// A named parameter is invalid.
    #[error(transparent)]
    InvalidParameter(#[from] InvalidParameter),
    /// The trajectory specification is invalid.
    #[error("trajectory: {0}")]
    Trajectory(#[from] TrajectoryError),
    /// The adaptation would make the parameter estimate infinite or NaN.
    #[error("the parameter estimate diverged (not finite)")]
    EstimateDiverged,
}

fn invalid(name: impl Into<String>, value: f64, reason: impl Into<String>) -> ControlError {
    InvalidParameter::new(name, value, reason).into()
}

/// Result of one control update.
#[derive(Clone, Copy, Debug)]
pub struct ControlOutput {
    /// Motor torques Gamma, positive when winding in \[N m\].
    pub torque: CableVector,
    /// Cable tensions the torques are meant to produce \[N\].
    pub tension_command: CableVector,
    /// Desired pose, rates and accelerations.
    pub desired: TrajectorySample,
    /// e = x - x_d \[m, rad\].
    pub tracking_error: Vector6<f64>,
    /// e_dot \[m/s, rad/s\].
    pub error_rate: Vector6<f64>,
    /// s of eq. (36).
    pub sliding_variable: Vector6<f64>,
    /// chi_hat_dot of the corrected eq. (52).
    pub chi_hat_rate: ParameterVector,
    /// Whether the platform wrench was feasible within the tension limits.
    pub tension_status: TensionStatus,
    /// |W t - w| of the distribution \[N, N m\]: 0 when feasible.
    pub wrench_residual: f64,
    /// With stretch compensation (zero otherwise): the tensions of the
    /// model part of the command \[N\], which the compensation assumes at the
    /// next reading ([`crate::feedback`], docs/model.md section 13): the
    /// distribution, at the measured pose, of the wrench
    /// Phi_p(x, x_dot, x_d_ddot) chi_hat_p that carries the estimated
    /// platform along the trajectory's acceleration, without the feedback
    /// terms of e, e_dot and s, which would close a loop through the gains.
    pub model_tension: CableVector,
}

impl Default for ControlOutput {
    /// All zero with status [`TensionStatus::InvalidInput`]: no update yet
    /// (a slot for [`AdaptiveNtsm::compute_in_workspace_into`]).
    fn default() -> Self {
        Self {
            torque: CableVector::zeros(),
            tension_command: CableVector::zeros(),
            desired: TrajectorySample {
                position: Vector6::zeros(),
                velocity: Vector6::zeros(),
                acceleration: Vector6::zeros(),
            },
            tracking_error: Vector6::zeros(),
            error_rate: Vector6::zeros(),
            sliding_variable: Vector6::zeros(),
            chi_hat_rate: ParameterVector::zeros(),
            tension_status: TensionStatus::InvalidInput,
            wrench_residual: 0.0,
            model_tension: CableVector::zeros(),
        }
    }
}

/// `|x|^p sign(x)` entry by entry, with 0 at 0.
#[inline]
fn signed_power(x: &Vector6<f64>, p: f64) -> Vector6<f64> {
    power(&x.abs(), p).zip_map(x, |y, x| if x == 0.0 { 0.0 } else { y.copysign(x) })
}

/// `x^p` entry by entry for x >= 0: a square root for the common p = 1/2
/// (gamma = 1.5 gives it in the law), else the six powers at once in vector
/// registers (`elementary::powf_vector`), which is cheaper than six calls
/// of glibc's `powf`.
#[inline]
fn power(x: &Vector6<f64>, p: f64) -> Vector6<f64> {
    if p == 0.5 {
        x.map(f64::sqrt)
    } else {
        crate::elementary::powf_vector(x, p)
    }
}

/// The controller: configuration, trajectory, the estimate chi_hat and the
/// integral of the error (computed-torque PID only). It runs the adaptive
/// NTSM, or the baseline law `config.law` chooses.
///
/// Serialized (an FMU state) as its configuration, trajectory and estimate
/// only (`StoredNtsm`); the prepared geometry (points by coordinate, frame
/// box) is derived from the geometry when built or deserialized, so that it
/// can never disagree with it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "StoredNtsm")]
pub struct AdaptiveNtsm {
    config: ControllerConfig,
    trajectory: Trajectory,
    chi_hat: ParameterVector,
    /// int(e) dt \[m s, rad s\] of the PID (zero for the other laws).
    error_integral: Vector6<f64>,
    /// `PreparedGeometry::from(&config.model.geometry)`, for the kinematics
    /// and the workspace test of every update (built once).
    #[serde(skip_serializing)]
    geometry: PreparedGeometry,
    /// `WinchFactors::new(&config.model)`: 1 / r and 1 / friction_speed for
    /// every update (derived once).
    #[serde(skip_serializing)]
    winch_factors: WinchFactors,
}

/// The serialized fields of [`AdaptiveNtsm`], in its field order.
#[derive(Deserialize)]
struct StoredNtsm {
    config: ControllerConfig,
    trajectory: Trajectory,
    chi_hat: ParameterVector,
    error_integral: Vector6<f64>,
}

impl From<StoredNtsm> for AdaptiveNtsm {
    fn from(stored: StoredNtsm) -> Self {
        let StoredNtsm {
            config,
            trajectory,
            chi_hat,
            error_integral,
        } = stored;
        let geometry = PreparedGeometry::from(&config.model.geometry);
        let winch_factors = WinchFactors::new(&config.model);
        Self {
            config,
            trajectory,
            chi_hat,
            error_integral,
            geometry,
            winch_factors,
        }
    }
}

impl AdaptiveNtsm {
    /// Checks the configuration and builds the controller.
    pub fn new(config: ControllerConfig) -> Result<Self, ControlError> {
        let g = &config.gains;
        if !(g.beta.is_finite() && g.beta > 0.0) {
            return Err(invalid("beta", g.beta, "must be > 0"));
        }
        if !(g.gamma > 1.0 && g.gamma < 2.0) {
            return Err(invalid("gamma", g.gamma, "must be in (1, 2)"));
        }
        if !(g.rho > 0.0 && g.rho < 1.0) {
            return Err(invalid("rho", g.rho, "must be in (0, 1)"));
        }
        for i in 0..6 {
            if !(g.k1[i].is_finite() && g.k1[i] > 0.0) {
                return Err(invalid(format!("K1[{}]", i + 1), g.k1[i], "must be > 0"));
            }
            if !(g.k2[i].is_finite() && g.k2[i] > 0.0) {
                return Err(invalid(format!("K2[{}]", i + 1), g.k2[i], "must be > 0"));
            }
        }
        for (i, &l) in g.lambda.iter().enumerate() {
            if !(l.is_finite() && l >= 0.0) {
                return Err(invalid(format!("Lambda[{}]", i + 1), l, "must be >= 0"));
            }
        }
        for (i, &c) in config.chi_hat_start.iter().enumerate() {
            if !c.is_finite() {
                return Err(invalid(
                    format!("chi_hat_start[{}]", i + 1),
                    c,
                    "must be finite",
                ));
            }
        }
        let limits = &config.model.tension_limits;
        if !(limits.min.is_finite() && limits.min >= 0.0) {
            return Err(invalid("t_min", limits.min, "must be finite and >= 0"));
        }
        if !(limits.max.is_finite() && limits.max > limits.min) {
            return Err(invalid(
                "t_max",
                limits.max,
                format!("must be finite and > t_min = {}", limits.min),
            ));
        }
        validate_shared_parameters(&config.model)?;
        config.feedback.validate()?;
        config.law.validate()?;
        validate_trajectory(&config.trajectory, &config.model)?;
        let trajectory = Trajectory::new(&config.trajectory)?;
        let chi_hat = config.chi_hat_start;
        let geometry = PreparedGeometry::from(&config.model.geometry);
        let winch_factors = WinchFactors::new(&config.model);
        Ok(Self {
            config,
            trajectory,
            chi_hat,
            error_integral: Vector6::zeros(),
            geometry,
            winch_factors,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// The geometry prepared for the per-pose computations.
    pub fn geometry(&self) -> &PreparedGeometry {
        &self.geometry
    }

    /// The reference trajectory.
    pub fn trajectory(&self) -> &Trajectory {
        &self.trajectory
    }

    /// The current estimate chi_hat.
    pub fn chi_hat(&self) -> &ParameterVector {
        &self.chi_hat
    }

    /// int(e) dt of the computed-torque PID \[m s, rad s\].
    pub fn error_integral(&self) -> &Vector6<f64> {
        &self.error_integral
    }

    /// Puts the estimate back to `chi_hat_start` (and the PID's integral to 0).
    pub fn reset_estimate(&mut self) {
        self.chi_hat = self.config.chi_hat_start;
        self.error_integral = Vector6::zeros();
    }

    /// Replaces the gains (tunable during a simulation).
    pub fn set_gains(&mut self, gains: ControllerGains) -> Result<(), ControlError> {
        let law = self.config.law.clone();
        self.set_tunable(gains, law.computed_torque, law.sliding_mode)
    }

    /// Replaces every tunable gain at once, the NTSM's and the baselines',
    /// or none of them when one is invalid.
    pub fn set_tunable(
        &mut self,
        gains: ControllerGains,
        computed_torque: ComputedTorqueGains,
        sliding_mode: SlidingModeGains,
    ) -> Result<(), ControlError> {
        let mut config = self.config.clone();
        config.gains = gains;
        config.law.computed_torque = computed_torque;
        config.law.sliding_mode = sliding_mode;
        let checked = Self::new(config)?;
        self.config = checked.config;
        self.geometry = checked.geometry;
        self.winch_factors = checked.winch_factors;
        Ok(())
    }

    /// One control update at time `t` \[s\] from the measured pose and rates.
    pub fn compute(&self, t: f64, pose: &Vector6<f64>, velocity: &Vector6<f64>) -> ControlOutput {
        let cables = CableState::from_prepared(&self.geometry, pose);
        let mut out = ControlOutput::default();
        self.compute_into(t, pose, velocity, &cables, &mut out);
        out
    }

    /// [`Self::compute`] for a pose inside the workspace, else `Err(j)` with
    /// the position coordinate at fault, exactly as [`crate::robot::outside_workspace`]
    /// (whose platform points the update computes anyway: the test reuses them).
    pub fn compute_in_workspace(
        &self,
        t: f64,
        pose: &Vector6<f64>,
        velocity: &Vector6<f64>,
    ) -> Result<ControlOutput, usize> {
        let mut out = ControlOutput::default();
        self.compute_in_workspace_into(t, pose, velocity, &mut out)?;
        Ok(out)
    }

    /// [`Self::compute_in_workspace`] written into `out` (left unchanged on
    /// `Err`): the ~700-byte output is built where the caller keeps it,
    /// not copied there.
    pub fn compute_in_workspace_into(
        &self,
        t: f64,
        pose: &Vector6<f64>,
        velocity: &Vector6<f64>,
        out: &mut ControlOutput,
    ) -> Result<(), usize> {
        let cables = CableState::from_prepared(&self.geometry, pose);
        self.compute_in_workspace_with_cables_into(t, pose, velocity, &cables, out)
    }

    /// [`Self::compute_in_workspace_into`] with `cables` =
    /// `CableState::from_prepared(self.geometry(), pose)` already at hand
    /// (the forward kinematics' cables at the pose it found).
    pub fn compute_in_workspace_with_cables_into(
        &self,
        t: f64,
        pose: &Vector6<f64>,
        velocity: &Vector6<f64>,
        cables: &CableState,
        out: &mut ControlOutput,
    ) -> Result<(), usize> {
        let position = pose.fixed_rows::<3>(0).into_owned();
        match self
            .geometry
            .frame
            .attach_point_outside(&position, &cables.lever_arms)
        {
            Some(j) => Err(j),
            None => {
                self.compute_into(t, pose, velocity, cables, out);
                Ok(())
            }
        }
    }

    /// The update with `cables` = `CableState::new(geometry, pose)`, into
    /// `out`, by the law of the configuration.
    fn compute_into(
        &self,
        t: f64,
        pose: &Vector6<f64>,
        velocity: &Vector6<f64>,
        cables: &CableState,
        out: &mut ControlOutput,
    ) {
        match self.config.law.law() {
            Law::AdaptiveNtsm => self.ntsm_into(t, pose, velocity, cables, out),
            Law::ComputedTorque => {
                computed_torque::compute_into(self, t, pose, velocity, cables, out)
            }
            Law::SlidingMode => sliding_mode::compute_into(self, t, pose, velocity, cables, out),
        }
    }

    /// The adaptive NTSM update, eqs. (36), (49)-(52), into `out`.
    fn ntsm_into(
        &self,
        t: f64,
        pose: &Vector6<f64>,
        velocity: &Vector6<f64>,
        cables: &CableState,
        out: &mut ControlOutput,
    ) {
        let ControllerGains {
            beta,
            gamma,
            rho,
            k1,
            k2,
            lambda,
        } = &self.config.gains;
        let desired = self.trajectory.sample(t);
        let e = pose - desired.position;
        let e_dot = velocity - desired.velocity;

        // |e_dot|^(gamma - 1) is the one power of e_dot the law needs:
        // |e_dot|^gamma = |e_dot| |e_dot|^(gamma - 1) and
        // |e_dot|^(2 - gamma) = |e_dot| / |e_dot|^(gamma - 1) (0 at 0, gamma < 2).
        let rate_power = power(&e_dot.abs(), gamma - 1.0);
        let s = Vector6::from_fn(|i, _| {
            e[i] + beta * (e_dot[i].abs() * rate_power[i]).copysign(e_dot[i])
        });
        let v = Vector6::from_fn(|i, _| {
            let x = e_dot[i];
            let p = if x == 0.0 {
                0.0
            } else {
                (x.abs() / rate_power[i]).copysign(x)
            };
            desired.acceleration[i] - p / (beta * gamma)
        });
        let s_power = signed_power(&s, *rho);
        let u_s = Vector6::from_fn(|i, _| -k1[i] * s[i] - k2[i] * s_power[i]);

        let ModelCommand {
            phi_p,
            winch,
            solution,
            torque,
            model_tension,
        } = self.model_command(cables, velocity, &desired, &v, &u_s);
        let factors = &self.winch_factors;

        // chi_hat_dot = -beta gamma Lambda Phi^T y with y = |e_dot|^(gamma-1) o s.
        let y = rate_power.component_mul(&s);
        let phi_p_t_y = phi_p.tr_mul(&y);
        // Winch columns of Phi are J_i^T / r_i times q_ddot_i, q_dot_i, sigma_i.
        let z = (cables.jacobian * y).component_mul(&factors.inverse_ratio);
        let mut rate = ParameterVector::zeros();
        rate.fixed_rows_mut::<PLATFORM_PARAMETERS>(0)
            .copy_from(&phi_p_t_y);
        for i in 0..CABLES {
            rate[PLATFORM_PARAMETERS + i] = z[i] * winch.acceleration[i];
            rate[PLATFORM_PARAMETERS + CABLES + i] = z[i] * winch.speed[i];
            rate[PLATFORM_PARAMETERS + 2 * CABLES + i] = z[i] * winch.friction_sign[i];
        }
        let chi_hat_rate = rate.zip_map(lambda, |r, l| -(r * l) * (beta * gamma));

        // Field by field: each is stored into `out` once (a struct literal
        // assigned to `*out` may be built on the stack and copied).
        out.torque = torque;
        out.tension_command = solution.tensions;
        out.desired = desired;
        out.tracking_error = e;
        out.error_rate = e_dot;
        out.sliding_variable = s;
        out.chi_hat_rate = chi_hat_rate;
        out.tension_status = solution.status;
        out.wrench_residual = solution.wrench_residual;
        out.model_tension = model_tension;
    }

    /// The update of a law that keeps `chi_hat_start` (computed torque,
    /// sliding mode) into `out`: from the desired state at `t` and the
    /// tracking error e = x - x_d and its rate e_dot, `law` gives the
    /// acceleration v, the added wrench u and the sliding variable s of the
    /// shared model-based command ([`AdaptiveNtsm::model_command`]); the
    /// estimate rate is 0.
    fn fixed_model_into(
        &self,
        t: f64,
        pose: &Vector6<f64>,
        velocity: &Vector6<f64>,
        cables: &CableState,
        out: &mut ControlOutput,
        law: impl FnOnce(
            &TrajectorySample,
            &Vector6<f64>,
            &Vector6<f64>,
        ) -> (Vector6<f64>, Vector6<f64>, Vector6<f64>),
    ) {
        let desired = self.trajectory.sample(t);
        let e = pose - desired.position;
        let e_dot = velocity - desired.velocity;
        let (v, u, s) = law(&desired, &e, &e_dot);
        let ModelCommand {
            solution,
            torque,
            model_tension,
            ..
        } = self.model_command(cables, velocity, &desired, &v, &u);
        out.torque = torque;
        out.tension_command = solution.tensions;
        out.desired = desired;
        out.tracking_error = e;
        out.error_rate = e_dot;
        out.sliding_variable = s;
        out.chi_hat_rate = ParameterVector::zeros();
        out.tension_status = solution.status;
        out.wrench_residual = solution.wrench_residual;
        out.model_tension = model_tension;
    }

    /// The model-based command of every law: the platform wrench
    /// w = Phi_p(x, x_dot, v) chi_hat_p + u distributed on the cables
    /// (-J^T t = w, t in \[t_min, t_max\]) and the torques
    /// Gamma = R t - Phi_a(v) chi_hat_a, so that -J^T R^-1 Gamma = Phi(x, x_dot, v) chi_hat + u
    /// when feasible; v is the desired acceleration \[m/s^2, rad/s^2\], u an
    /// added wrench \[N, N m\]. With stretch compensation, also the model
    /// tension of [`AdaptiveNtsm::model_tension_of`] for the trajectory
    /// sample `desired`.
    #[inline]
    fn model_command(
        &self,
        cables: &CableState,
        velocity: &Vector6<f64>,
        desired: &TrajectorySample,
        v: &Vector6<f64>,
        u: &Vector6<f64>,
    ) -> ModelCommand {
        let model = &self.config.model;
        // omega and T_dot phi_dot once, for Phi_p and J_dot x_dot.
        let rates = cables.angular_rates(velocity);
        let at_state = RegressorAtState::new(cables, &rates);
        let phi_p = at_state.regressor(v, &model.gravity);
        let chi_p = self.chi_hat.fixed_rows::<PLATFORM_PARAMETERS>(0);
        let ratio = &model.winches.ratio;
        let factors = &self.winch_factors;
        let winch = WinchMotion::new(
            factors,
            &cables.cable_speeds(velocity),
            &(cables.jacobian * v + cables.jacobian_rate_times_velocity_with(velocity, &rates)),
        );
        let ia = self.chi_hat.fixed_rows::<CABLES>(PLATFORM_PARAMETERS);
        let fv = self
            .chi_hat
            .fixed_rows::<CABLES>(PLATFORM_PARAMETERS + CABLES);
        let fc = self
            .chi_hat
            .fixed_rows::<CABLES>(PLATFORM_PARAMETERS + 2 * CABLES);
        // Phi_a chi_hat_a: what the winches need on top of R t [N m].
        let winch_torque = ia.component_mul(&winch.acceleration)
            + fv.component_mul(&winch.speed)
            + fc.component_mul(&winch.friction_sign);

        let platform_wrench = phi_p * chi_p + u;
        let (solution, model_tension) = if self.config.feedback.compensates_stretch() {
            // The model part: the same state, the trajectory's acceleration,
            // no added wrench.
            let phi_model = at_state.regressor(&desired.acceleration, &model.gravity);
            distribute_with_part_from_jacobian(
                &cables.jacobian,
                &platform_wrench,
                &(phi_model * chi_p),
                &model.tension_limits,
            )
        } else {
            let solution =
                distribute_from_jacobian(&cables.jacobian, &platform_wrench, &model.tension_limits);
            (solution, CableVector::zeros())
        };
        let torque = ratio.component_mul(&solution.tensions) - winch_torque;
        ModelCommand {
            phi_p,
            winch,
            solution,
            torque,
            model_tension,
        }
    }

    /// Integrates the adaptation law over `h` \[s\] (explicit Euler with the rate
    /// of the last update, i.e. the inputs held over the step), and with
    /// computed torque the PID's integral of e. A step that would make the
    /// estimate non-finite is refused and changes nothing.
    pub fn advance(&mut self, output: &ControlOutput, h: f64) -> Result<(), ControlError> {
        if self.config.law.law() == Law::ComputedTorque {
            let next = self.error_integral + output.tracking_error * h;
            if !next.iter().all(|v| v.is_finite()) {
                return Err(ControlError::EstimateDiverged);
            }
            self.error_integral = next;
        }
        // On the slices: the same sums, but nalgebra's generic 34-element
        // expression cost several times more instructions.
        let mut next = self.chi_hat;
        for (c, rate) in next
            .as_mut_slice()
            .iter_mut()
            .zip(output.chi_hat_rate.as_slice())
        {
            *c += rate * h;
        }
        if !next.as_slice().iter().all(|v| v.is_finite()) {
            return Err(ControlError::EstimateDiverged);
        }
        self.chi_hat = next;
        Ok(())
    }
}

/// What [`AdaptiveNtsm::model_command`] computes.
struct ModelCommand {
    /// Phi_p(x, x_dot, v).
    phi_p: PlatformRegressor,
    /// Winch speeds and accelerations q_dot, R^-1 (J v + J_dot x_dot), and the Coulomb sign.
    winch: WinchMotion,
    /// The distributed tensions.
    solution: TensionSolution,
    /// Gamma \[N m\].
    torque: CableVector,
    /// [`ControlOutput::model_tension`].
    model_tension: CableVector,
}

/// Checks the trajectory specification with the names of the FMU interface
/// (`trajectory_pose[k,j]`, `max_velocity[j]`, `max_acceleration[j]`, 1-based):
/// finite limits > 0, finite poses away from the Euler-angle singularity,
/// and every pose inside the workspace, i.e. every cable attach point inside
/// the frame: x and y within the extent of the cable exit points, z between
/// the floor (z = 0) and the highest exit point (a suspended robot cannot
/// hold its platform outside its frame).
pub fn validate_trajectory(
    spec: &TrajectorySpec,
    model: &RobotParameters,
) -> Result<(), ControlError> {
    for j in 0..6 {
        let v = spec.max_velocity[j];
        if !(v.is_finite() && v > 0.0) {
            return Err(invalid(
                format!("max_velocity[{}]", j + 1),
                v,
                "must be finite and > 0",
            ));
        }
        let a = spec.max_acceleration[j];
        if !(a.is_finite() && a > 0.0) {
            return Err(invalid(
                format!("max_acceleration[{}]", j + 1),
                a,
                "must be finite and > 0",
            ));
        }
    }
    for (k, pose) in spec.poses.iter().enumerate() {
        let name = |j: usize| format!("trajectory_pose[{},{}]", k + 1, j + 1);
        for j in 0..6 {
            if !pose[j].is_finite() {
                return Err(invalid(name(j), pose[j], "must be finite"));
            }
        }
        let margin = orientation_margin(pose);
        if margin < MIN_TRAJECTORY_ORIENTATION_MARGIN {
            return Err(invalid(
                name(4),
                pose[4],
                format!(
                    "too close to the Euler-angle singularity |theta| = 90 deg: |cos theta| = {margin} < {MIN_TRAJECTORY_ORIENTATION_MARGIN}"
                ),
            ));
        }
        if let Some(j) = outside_workspace(&model.geometry, pose) {
            // The frame along the coordinate at fault, as FrameBounds has it.
            let exits = model.geometry.base_points.iter().map(|a| a[j]);
            let lower = exits.clone().fold(f64::INFINITY, f64::min);
            let upper = exits.fold(f64::NEG_INFINITY, f64::max);
            let lower = if j == 2 { lower.min(0.0) } else { lower };
            let axis = ["x", "y", "z"][j];
            return Err(invalid(
                name(j),
                pose[j],
                format!(
                    "outside the workspace: a cable attach point leaves the frame, {axis} in [{lower}, {upper}] m \
                     (x, y within the exit points, z from the floor to the highest exit point)"
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::parameter_vector;
    use crate::kinematics::FrameBounds;
    use crate::preset::{cogiro_paper_gains, cogiro_robot, cogiro_trajectory};

    /// The frame box is derived, never stale: built from the geometry by
    /// `new`, and again when a serialized controller (an FMU state) is read
    /// back, which then equals the original.
    #[test]
    fn the_frame_box_follows_the_geometry_through_serialization() {
        let mut robot = cogiro_robot();
        // A frame other than the preset's, so that a default could not pass.
        robot.geometry.base_points[3][0] += 0.75;
        robot.geometry.base_points[5][2] += 0.5;
        let mut controller = AdaptiveNtsm::new(ControllerConfig {
            model: robot.clone(),
            gains: cogiro_paper_gains(),
            chi_hat_start: parameter_vector(&robot.platform, &robot.winches),
            trajectory: cogiro_trajectory(),
            feedback: crate::preset::controller_config().feedback,
            law: crate::preset::controller_config().law,
        })
        .unwrap();
        let expected = FrameBounds::new(&robot.geometry);
        assert_eq!(controller.geometry.frame, expected);
        assert_ne!(expected, FrameBounds::new(&cogiro_robot().geometry));
        controller.set_gains(cogiro_paper_gains()).unwrap();
        assert_eq!(controller.geometry.frame, expected);
        let bytes = postcard::to_allocvec(&controller).unwrap();
        let restored: AdaptiveNtsm = postcard::from_bytes(&bytes).unwrap();
        assert_eq!(restored.geometry.frame, expected);
        assert_eq!(restored, controller);
        // The box is not part of the serialized state.
        let stored = (
            &controller.config,
            &controller.trajectory,
            &controller.chi_hat,
            &controller.error_integral,
        );
        assert_eq!(bytes, postcard::to_allocvec(&stored).unwrap());
    }

    #[test]
    fn compute_in_workspace_is_compute_or_the_workspace_refusal() {
        let robot = cogiro_robot();
        let controller = AdaptiveNtsm::new(crate::preset::controller_config()).unwrap();
        let x0 = cogiro_trajectory().poses[0];
        let velocity = Vector6::new(0.01, -0.02, 0.03, 0.001, 0.002, -0.003);
        let (mut inside, mut outside) = (0, 0);
        for k in 0..200 {
            // Poses from well inside to far outside the frame, every coordinate.
            let f = k as f64;
            let offset = Vector6::new(
                4.0 * (0.7 * f).sin(),
                3.0 * (1.3 * f).sin(),
                2.0 * (0.9 * f).sin(),
                0.2 * (1.1 * f).sin(),
                0.2 * (0.5 * f).sin(),
                0.2 * (1.7 * f).sin(),
            );
            let pose = x0 + offset;
            let t = 0.05 * f;
            match (
                controller.compute_in_workspace(t, &pose, &velocity),
                outside_workspace(&robot.geometry, &pose),
            ) {
                (Ok(out), None) => {
                    let expected = controller.compute(t, &pose, &velocity);
                    assert_eq!(out.torque, expected.torque);
                    assert_eq!(out.chi_hat_rate, expected.chi_hat_rate);
                    inside += 1;
                }
                (Err(j), Some(expected)) => {
                    assert_eq!(j, expected);
                    outside += 1;
                }
                (got, expected) => panic!("pose {pose:?}: {:?} vs {expected:?}", got.err()),
            }
        }
        assert!(
            inside > 20 && outside > 20,
            "{inside} inside, {outside} outside"
        );
    }
}

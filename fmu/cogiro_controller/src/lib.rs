//! The CoGiRo controller FMU: the 12-pose pick-and-place trajectory, the
//! adaptive non-singular terminal sliding mode controller and the
//! feasible-polygon tension distribution.
//!
//! This crate only declares the variables and calls
//! [`cogiro::control::AdaptiveNtsm`]; the FMI functions come from `fmi2-export`.
#![deny(unsafe_code)]

use std::sync::OnceLock;

use cogiro::control::{AdaptiveNtsm, ControlOutput, ControllerConfig};
use cogiro::dynamics::parameter_vector;
use cogiro::kinematics::orientation_margin;
use cogiro::plant::MIN_ORIENTATION_MARGIN;
use cogiro::preset::{
    cogiro_paper_gains, cogiro_robot, cogiro_trajectory, ControllerGains, TrajectorySpec, CABLES,
    PARAMETERS,
};
use cogiro::tension::TensionStatus;
use cogiro::trajectory::Trajectory;
use cogiro_fmu_common::{
    add_dof_array, add_parameter_array, add_robot_model, model_info, read_parameter_vector,
    read_robot_model, read_vector6, GeometryVrs, PoseQuantity, DOF_NAMES,
};
use fmi2_export::{
    Causality, CoSimModel, DefaultExperiment, Logger, ModelError, ModelInfo, StepOutcome, Values,
    Var, Variability, VariableTable, VrRange,
};
use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

/// The model identifier: the binary is `binaries/linux64/cogiro_controller.so`.
pub const MODEL_IDENTIFIER: &str = "cogiro_controller";

/// Number of trajectory poses the interface carries (Table 4).
pub const TRAJECTORY_POSES: usize = 12;

/// Fraction of the true no-load parameters the estimate starts from (the paper's 20 % error).
pub const DEFAULT_ESTIMATE_FACTOR: f64 = 0.8;

/// `tension_status` values.
pub mod status {
    /// The platform wrench is feasible within \[t_min, t_max\].
    pub const FEASIBLE: i32 = 0;
    /// Not feasible: the tensions are saturated inside the limits.
    pub const SATURATED: i32 = 1;
    /// Singular pose or non-finite wrench: no distribution possible.
    pub const SINGULAR: i32 = 2;
}

/// Value references of the controller's variables.
#[derive(Clone, Copy, Debug)]
pub struct Vrs {
    pub pose: VrRange,
    pub velocity: VrRange,
    pub beta: u32,
    pub gamma: u32,
    pub rho: u32,
    pub k1: VrRange,
    pub k2: VrRange,
    pub lambda: VrRange,
    pub chi_hat_start: VrRange,
    pub t_min: u32,
    pub t_max: u32,
    pub geometry: GeometryVrs,
    pub trajectory_pose: VrRange,
    pub max_velocity: VrRange,
    pub max_acceleration: VrRange,
    pub trajectory_duration: u32,
    pub arrival_time: VrRange,
    pub torque: VrRange,
    pub tension_command: VrRange,
    pub pose_desired: VrRange,
    pub velocity_desired: VrRange,
    pub tracking_error: VrRange,
    pub sliding_variable: VrRange,
    pub chi_hat: VrRange,
    pub tension_status: u32,
    pub wrench_residual: u32,
}

/// The variable table and its value references, built once from the preset.
pub fn layout() -> &'static (VariableTable, Vrs) {
    static LAYOUT: OnceLock<(VariableTable, Vrs)> = OnceLock::new();
    LAYOUT.get_or_init(build_layout)
}

fn build_layout() -> (VariableTable, Vrs) {
    use Causality::*;
    use Variability::*;
    let robot = cogiro_robot();
    let gains = cogiro_paper_gains();
    let spec = cogiro_trajectory();
    let chi_true = parameter_vector(&robot.platform, &robot.winches);
    let mut t = VariableTable::new();
    let pose = add_dof_array(
        &mut t,
        "pose",
        Input,
        Continuous,
        PoseQuantity::Pose,
        Some(&spec.poses[0]),
        "Measured platform pose",
        |v| v,
    );
    let velocity = add_dof_array(
        &mut t,
        "velocity",
        Input,
        Continuous,
        PoseQuantity::Rate,
        Some(&Vector6::zeros()),
        "Measured pose rate (Euler-angle rates)",
        |v| v,
    );
    let scalar = |t: &mut VariableTable, name: &str, value: f64, what: &str| {
        t.add(
            Var::real(name, Parameter, Tunable)
                .start(value)
                .description(what),
        )
    };
    let beta = scalar(
        &mut t,
        "beta",
        gains.beta,
        "Sliding surface gain beta > 0, eq. (36) (Table 6)",
    );
    let gamma = scalar(
        &mut t,
        "gamma",
        gains.gamma,
        "Sliding surface exponent gamma in (1, 2), eq. (36) (Table 6)",
    );
    let rho = scalar(
        &mut t,
        "rho",
        gains.rho,
        "Reaching law exponent rho in (0, 1), eq. (51) (Table 6)",
    );
    let k1 = add_dof_array(
        &mut t,
        "K1",
        Parameter,
        Tunable,
        PoseQuantity::None,
        Some(&gains.k1),
        "Linear reaching gain K1 [N/m or N.m/rad], eq. (51) (Table 6)",
        |v| v,
    );
    let k2 = add_dof_array(
        &mut t,
        "K2",
        Parameter,
        Tunable,
        PoseQuantity::None,
        Some(&gains.k2),
        "Terminal reaching gain K2, eq. (51) (Table 6)",
        |v| v,
    );
    let lambda = add_parameter_array(
        &mut t,
        "Lambda",
        Parameter,
        Tunable,
        Some(gains.lambda.as_slice()),
        PARAMETERS,
        false,
        "Adaptation gain (Table 6; the mass gain is ours, see docs/model.md)",
        |v| v,
    );
    let start = chi_true * DEFAULT_ESTIMATE_FACTOR;
    let chi_hat_start = add_parameter_array(
        &mut t,
        "chi_hat_start",
        Parameter,
        Fixed,
        Some(start.as_slice()),
        PARAMETERS,
        true,
        "Initial parameter estimate (default 0.8 times the true no-load values)",
        |v| v,
    );
    let t_min = t.add(
        Var::real("t_min", Parameter, Fixed)
            .start(robot.tension_limits.min)
            .unit("N")
            .description("Lowest admissible cable tension"),
    );
    let t_max = t.add(
        Var::real("t_max", Parameter, Fixed)
            .start(robot.tension_limits.max)
            .unit("N")
            .description("Highest admissible cable tension"),
    );
    let geometry = add_robot_model(&mut t, &robot);
    let first = t.len() as u32;
    for (k, p) in spec.poses.iter().enumerate() {
        for (j, name) in DOF_NAMES.iter().enumerate() {
            let mut v = Var::real(
                &format!("trajectory_pose[{},{}]", k + 1, j + 1),
                Parameter,
                Fixed,
            )
            .start(p[j])
            .description(&format!("Trajectory pose x{k}, {name} (Table 4)"));
            v = if j < 3 {
                v.unit("m")
            } else {
                v.unit("rad").display_unit("deg")
            };
            t.add(v);
        }
    }
    let trajectory_pose = VrRange {
        start: first,
        len: (TRAJECTORY_POSES * 6) as u32,
        cols: 6,
    };
    let max_velocity = add_dof_array(
        &mut t,
        "max_velocity",
        Parameter,
        Fixed,
        PoseQuantity::Rate,
        Some(&spec.max_velocity),
        "Velocity limit of the trajectory (Table 5)",
        |v| v,
    );
    let max_acceleration = add_dof_array(
        &mut t,
        "max_acceleration",
        Parameter,
        Fixed,
        PoseQuantity::Acceleration,
        Some(&spec.max_acceleration),
        "Acceleration limit of the trajectory (Table 5)",
        |v| v,
    );
    let trajectory_duration = t.add(
        Var::real("trajectory_duration", CalculatedParameter, Fixed)
            .unit("s")
            .description("Time at which the trajectory reaches its last pose"),
    );
    let arrival_time = t.add_array(
        Var::real("arrival_time", CalculatedParameter, Fixed)
            .unit("s")
            .description(
                "Time at which the trajectory reaches pose x_(i-1) (arrival_time[4] is x3)",
            ),
        TRAJECTORY_POSES,
    );
    let inputs: Vec<u32> = pose.iter().chain(velocity.iter()).collect();
    let feed = |v: Var| v.depends_on(inputs.iter().copied());
    let torque = t.add_array(
        feed(Var::real("torque", Output, Continuous).unit("N.m"))
            .description("Motor torque command, positive when winding the cable in"),
        CABLES,
    );
    let tension_command = t.add_array(
        feed(Var::real("tension_command", Output, Continuous).unit("N"))
            .description("Cable tensions from the tension distribution"),
        CABLES,
    );
    let pose_desired = add_dof_array(
        &mut t,
        "pose_desired",
        Output,
        Continuous,
        PoseQuantity::Pose,
        None,
        "Desired pose x_d",
        |v| v.no_feedthrough(),
    );
    let velocity_desired = add_dof_array(
        &mut t,
        "velocity_desired",
        Output,
        Continuous,
        PoseQuantity::Rate,
        None,
        "Desired pose rate",
        |v| v.no_feedthrough(),
    );
    let tracking_error = add_dof_array(
        &mut t,
        "tracking_error",
        Output,
        Continuous,
        PoseQuantity::Pose,
        None,
        "Tracking error e = x - x_d",
        |v| v.depends_on(pose.iter()),
    );
    let sliding_variable = add_dof_array(
        &mut t,
        "sliding_variable",
        Output,
        Continuous,
        PoseQuantity::None,
        None,
        "Sliding variable s = e + beta |e_dot|^gamma sign(e_dot)",
        feed,
    );
    let chi_hat = add_parameter_array(
        &mut t,
        "chi_hat",
        Output,
        Continuous,
        None,
        PARAMETERS,
        true,
        "Parameter estimate",
        |v| v.no_feedthrough(),
    );
    let tension_status = t.add(
        feed(Var::integer("tension_status", Output, Discrete))
            .description("Tension distribution: 0 feasible, 1 saturated inside the limits, 2 singular pose or invalid wrench"),
    );
    let wrench_residual = t.add(
        feed(Var::real("wrench_residual", Output, Continuous)).description(
            "Norm of the platform wrench the saturated tensions miss [N, N.m] (0 when feasible)",
        ),
    );
    let vrs = Vrs {
        pose,
        velocity,
        beta,
        gamma,
        rho,
        k1,
        k2,
        lambda,
        chi_hat_start,
        t_min,
        t_max,
        geometry,
        trajectory_pose,
        max_velocity,
        max_acceleration,
        trajectory_duration,
        arrival_time,
        torque,
        tension_command,
        pose_desired,
        velocity_desired,
        tracking_error,
        sliding_variable,
        chi_hat,
        tension_status,
        wrench_residual,
    };
    (t, vrs)
}

fn vrs() -> &'static Vrs {
    &layout().1
}

fn gains_from_values(values: &Values) -> ControllerGains {
    let r = vrs();
    ControllerGains {
        beta: values.real(r.beta),
        gamma: values.real(r.gamma),
        rho: values.real(r.rho),
        k1: read_vector6(values, r.k1),
        k2: read_vector6(values, r.k2),
        lambda: read_parameter_vector(values, r.lambda),
    }
}

/// Builds the core controller configuration from the FMU's parameter values.
pub fn config_from_values(values: &Values) -> ControllerConfig {
    let r = vrs();
    let mut model = cogiro_robot();
    read_robot_model(values, &r.geometry, &mut model);
    model.tension_limits.min = values.real(r.t_min);
    model.tension_limits.max = values.real(r.t_max);
    let poses = (0..TRAJECTORY_POSES)
        .map(|k| Vector6::from_column_slice(values.reals(r.trajectory_pose.at(k, 0), 6)))
        .collect();
    ControllerConfig {
        model,
        gains: gains_from_values(values),
        chi_hat_start: read_parameter_vector(values, r.chi_hat_start),
        trajectory: TrajectorySpec {
            poses,
            max_velocity: read_vector6(values, r.max_velocity),
            max_acceleration: read_vector6(values, r.max_acceleration),
        },
    }
}

/// The controller FMU's model: the core controller and the current time.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ControllerFmu {
    controller: AdaptiveNtsm,
    time: f64,
    saturation_reported: bool,
    /// The time and the 12 inputs (bit patterns) of the control update in
    /// `last_output`, reused by the step that follows the get; `None` when
    /// `last_output` holds no valid update. Derived data, so not part of the
    /// serialized state (it is recomputed identically).
    #[serde(skip)]
    last: Option<(f64, [u64; 12])>,
    /// The last control update, computed in place (not moved in: a copy of
    /// ~700 bytes); valid only as `last` says.
    #[serde(skip)]
    last_output: ControlOutput,
    /// Whether the calculated parameters (fixed once the model is built)
    /// are in the values already: they are written by the first output
    /// calculation, not at every step. Not serialized: a restored state
    /// writes them once more.
    #[serde(skip)]
    calculated_parameters_written: bool,
}

/// The measured pose x and pose rate x_dot (the inputs), read once per
/// output calculation or step.
struct Measurement {
    pose: Vector6<f64>,
    velocity: Vector6<f64>,
}

impl Measurement {
    fn read(values: &Values) -> Measurement {
        let r = vrs();
        if r.velocity.start == r.pose.start + 6 {
            // The layout declares velocity right after pose: one look-up of
            // the 12 inputs instead of two (this runs twice per step).
            let inputs = values.reals(r.pose.start, 12);
            return Measurement {
                pose: Vector6::from_column_slice(&inputs[..6]),
                velocity: Vector6::from_column_slice(&inputs[6..]),
            };
        }
        Measurement {
            pose: read_vector6(values, r.pose),
            velocity: read_vector6(values, r.velocity),
        }
    }

    /// The 12 inputs' bit patterns, to recognise exactly the same inputs.
    fn bits(&self) -> [u64; 12] {
        std::array::from_fn(|i| {
            if i < 6 {
                self.pose[i].to_bits()
            } else {
                self.velocity[i - 6].to_bits()
            }
        })
    }
}

/// Whether the cached update of key `last` was computed at `t` from exactly
/// these inputs.
fn cached(last: &Option<(f64, [u64; 12])>, inputs: &Measurement, t: f64) -> bool {
    matches!(last, Some((time, bits)) if time.to_bits() == t.to_bits() && *bits == inputs.bits())
}

fn status_code(status: TensionStatus) -> i32 {
    match status {
        TensionStatus::Feasible => status::FEASIBLE,
        TensionStatus::Saturated => status::SATURATED,
        TensionStatus::Singular | TensionStatus::InvalidInput => status::SINGULAR,
    }
}

/// Whether the torques, tensions, sliding variable and adaptation rate of
/// `out` are all finite. Every value is tested (no early exit): the usual
/// all-finite case is then one straight, vectorisable pass.
fn control_is_finite(out: &ControlOutput) -> bool {
    [
        out.torque.as_slice(),
        out.tension_command.as_slice(),
        out.sliding_variable.as_slice(),
        out.chi_hat_rate.as_slice(),
    ]
    .iter()
    .fold(true, |ok, values| {
        values.iter().fold(ok, |ok, v| ok & v.is_finite())
    })
}

/// Why no control update is possible for the current inputs.
enum Refusal {
    /// Not finite, or a non-finite control (absurd measurements): discard.
    Implausible(String),
    /// The measured pose is near the Euler-angle singularity: error.
    Singular(String),
}

impl ControllerFmu {
    /// trajectory_duration and arrival_time.
    fn write_calculated_parameters(&self, values: &mut Values) {
        let r = vrs();
        let trajectory = self.controller.trajectory();
        values.set_real(r.trajectory_duration, trajectory.duration());
        for k in 0..TRAJECTORY_POSES {
            values.set_real(
                r.arrival_time.vr(k),
                trajectory.arrival_time(k.min(trajectory.poses().len() - 1)),
            );
        }
    }
}

/// The control update of `controller` at `time` for the measured `inputs`,
/// into `out`; refused when they are not finite, near the Euler-angle
/// singularity, or give a non-finite control (`out` is then not a valid
/// update). A function of the fields, not of the model, so that the update
/// is written into the model's own cache while its controller is borrowed.
fn update_into(
    controller: &AdaptiveNtsm,
    inputs: &Measurement,
    time: f64,
    out: &mut ControlOutput,
) -> Result<(), Refusal> {
    let Measurement { pose, velocity } = inputs;
    if !pose.iter().chain(velocity.iter()).all(|v| v.is_finite()) {
        return Err(Refusal::Implausible(
            "pose or velocity input is not finite".to_owned(),
        ));
    }
    if orientation_margin(pose) < MIN_ORIENTATION_MARGIN {
        // Check before the maths breaks (the Euler-rate map is singular).
        return Err(Refusal::Singular(format!(
            "input pose[5] = {} rad is too close to the Euler-angle singularity (|cos theta| < {MIN_ORIENTATION_MARGIN})",
            pose[4]
        )));
    }
    match controller.compute_in_workspace_into(time, pose, velocity, out) {
        Ok(()) if control_is_finite(out) => Ok(()),
        Ok(()) => Err(Refusal::Implausible(format!(
            "the measured pose {:?} and velocity {:?} give a non-finite control (implausible inputs)",
            pose.as_slice(),
            velocity.as_slice()
        ))),
        Err(j) => Err(Refusal::Implausible(format!(
            "input pose[{}] = {} is outside the workspace (a cable attach point leaves the frame)",
            j + 1,
            pose[j]
        ))),
    }
}

impl CoSimModel for ControllerFmu {
    // do_step changes nothing unless the step succeeds.
    const TRANSACTIONAL_STEP: bool = true;

    fn info() -> ModelInfo {
        let duration = Trajectory::new(&cogiro_trajectory())
            .expect("the preset trajectory is valid")
            .duration();
        model_info(
            MODEL_IDENTIFIER,
            "CoGiRo adaptive terminal sliding mode controller",
            "Adaptive non-singular terminal sliding mode control with feasible-polygon tension distribution and the pick-and-place trajectory of CoGiRo (El-Ghazaly, Gouttefarde, Creuze 2014)",
            &layout().0,
            DefaultExperiment { start_time: 0.0, stop_time: duration + 2.0, step_size: 1e-3, tolerance: None },
        )
    }

    fn variables() -> VariableTable {
        layout().0.clone()
    }

    fn initialize(values: &Values, start_time: f64) -> Result<Self, ModelError> {
        let controller = AdaptiveNtsm::new(config_from_values(values))
            .map_err(|e| ModelError::new(e.to_string()))?;
        Ok(Self {
            controller,
            time: start_time,
            saturation_reported: false,
            last: None,
            last_output: ControlOutput::default(),
            calculated_parameters_written: false,
        })
    }

    fn calculate_outputs(
        &mut self,
        values: &mut Values,
        log: &mut Logger,
    ) -> Result<(), ModelError> {
        let r = vrs();
        if !self.calculated_parameters_written {
            self.write_calculated_parameters(values);
            self.calculated_parameters_written = true;
        }
        values.set_reals(r.chi_hat.start, self.controller.chi_hat().as_slice());
        let inputs = Measurement::read(values);
        // The update is computed into the cache and the outputs written from there.
        self.last = None;
        match update_into(&self.controller, &inputs, self.time, &mut self.last_output) {
            Ok(()) => self.last = Some((self.time, inputs.bits())),
            Err(Refusal::Implausible(m) | Refusal::Singular(m)) => {
                log.warning(&format!("{m}: outputs keep their last valid values"));
                return Ok(());
            }
        }
        let out = &self.last_output;
        if out.tension_status != TensionStatus::Feasible && !self.saturation_reported {
            log.warning(&format!(
                "t = {}: the platform wrench is not feasible within [t_min, t_max] ({:?}); tensions saturated, residual {:.3e}",
                self.time, out.tension_status, out.wrench_residual
            ));
            self.saturation_reported = true;
        } else if out.tension_status == TensionStatus::Feasible {
            self.saturation_reported = false;
        }
        values.set_reals(r.torque.start, out.torque.as_slice());
        values.set_reals(r.tension_command.start, out.tension_command.as_slice());
        values.set_reals(r.pose_desired.start, out.desired.position.as_slice());
        values.set_reals(r.velocity_desired.start, out.desired.velocity.as_slice());
        values.set_reals(r.tracking_error.start, out.tracking_error.as_slice());
        values.set_reals(r.sliding_variable.start, out.sliding_variable.as_slice());
        values.set_integer(r.tension_status, status_code(out.tension_status));
        values.set_real(r.wrench_residual, out.wrench_residual);
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        _log: &mut Logger,
    ) -> Result<StepOutcome, ModelError> {
        // The step uses the outputs of the last get when the inputs and the
        // time are the same (the usual master sequence), else recomputes.
        let inputs = Measurement::read(values);
        if !cached(&self.last, &inputs, t) {
            self.last = None;
            match update_into(&self.controller, &inputs, t, &mut self.last_output) {
                Ok(()) => {}
                Err(Refusal::Implausible(m)) => return Ok(StepOutcome::Discard(m)),
                Err(Refusal::Singular(m)) => return Err(ModelError::new(m)),
            }
        }
        self.controller
            .advance(&self.last_output, h)
            .map_err(|e| ModelError::new(e.to_string()))?;
        self.time = t + h;
        self.last = None;
        Ok(StepOutcome::Ok)
    }

    fn tunable_changed(&mut self, values: &Values) -> Result<(), ModelError> {
        self.last = None; // computed with the old gains
        self.controller
            .set_gains(gains_from_values(values))
            .map_err(|e| ModelError::new(e.to_string()))
    }
}

fmi2_export::export_fmu!(ControllerFmu);

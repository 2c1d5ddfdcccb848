//! The CoGiRo controller FMU: the 12-pose pick-and-place trajectory, the
//! adaptive non-singular terminal sliding mode controller and the
//! feasible-polygon tension distribution.
//!
//! This crate only declares the variables and calls
//! [`cogiro::control::AdaptiveNtsm`]; the FMI functions come from `fmi2-export`.
#![deny(unsafe_code)]

use std::sync::OnceLock;

use cogiro::control::{AdaptiveNtsm, ControlOutput, ControllerConfig};
use cogiro::kinematics::orientation_margin;
use cogiro::preset::{cogiro_trajectory, controller_config, CABLES, PARAMETERS};
use cogiro::robot::MIN_ORIENTATION_MARGIN;
use cogiro::tension::TensionStatus;
use cogiro::trajectory::Trajectory;
use cogiro_fmu_common::{
    chi, declare_robot_model, dof, model_info, PoseQuantity, DOF_NAMES, ROBOT_MODEL,
};
use fmi2_export::{
    Access, Causality, CoSimModel, Declaration, DefaultExperiment, Dep, Emit, Interface, Logger,
    ModelError, ModelInfo, StepOutcome, Values, Var, Variability, VariableTable, Vars, Written,
};
use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

/// The model identifier: the binary is `binaries/linux64/cogiro_controller.so`.
pub const MODEL_IDENTIFIER: &str = "cogiro_controller";

/// Number of trajectory poses the interface carries (Table 4).
pub const TRAJECTORY_POSES: usize = 12;

/// `tension_status` values.
pub mod status {
    /// The platform wrench is feasible within \[t_min, t_max\].
    pub const FEASIBLE: i32 = 0;
    /// Not feasible: the tensions are saturated inside the limits.
    pub const SATURATED: i32 = 1;
    /// Singular pose or non-finite wrench: no distribution possible.
    pub const SINGULAR: i32 = 2;
}

/// The trajectory's parameters: what the desired motion depends on.
const TRAJECTORY: [&str; 3] = ["trajectory_pose", "max_velocity", "max_acceleration"];

/// What one control update (torques, tensions) depends on, besides the
/// robot model and the trajectory: the measurements, the gains that act at
/// the instant (not Lambda, which acts on the estimate's rate), the estimate
/// and the tension limits.
const CONTROL: [&str; 10] = [
    "pose",
    "velocity",
    "beta",
    "gamma",
    "rho",
    "K1",
    "K2",
    "chi_hat_start",
    "t_min",
    "t_max",
];

/// The controller's variables, each declared once, in value-reference
/// order: a new variable goes last, so that the others keep their references.
pub fn interface() -> &'static Interface<ControllerConfig, Measurement, ControllerFmu> {
    static INTERFACE: OnceLock<Interface<ControllerConfig, Measurement, ControllerFmu>> =
        OnceLock::new();
    INTERFACE.get_or_init(declare)
}

fn declare() -> Interface<ControllerConfig, Measurement, ControllerFmu> {
    use Causality::*;
    use Variability::*;
    let config = controller_config();
    let measured = Measurement {
        pose: config.trajectory.poses[0],
        velocity: Vector6::zeros(),
    };
    let mut d = Declaration::new(config, measured);
    d.input(
        dof(
            "pose",
            Input,
            Continuous,
            PoseQuantity::Pose,
            "Measured platform pose",
        ),
        Access::reals(|m: &mut Measurement| m.pose.as_mut_slice()),
    );
    d.input(
        dof(
            "velocity",
            Input,
            Continuous,
            PoseQuantity::Rate,
            "Measured pose rate (Euler-angle rates)",
        ),
        Access::reals(|m: &mut Measurement| m.velocity.as_mut_slice()),
    );
    let gain = |name: &str, what: &str| Var::real(name, Parameter, Tunable).description(what);
    d.parameter(
        gain("beta", "Sliding surface gain beta > 0, eq. (36) (Table 6)"),
        Access::real(|c: &mut ControllerConfig| &mut c.gains.beta),
    );
    d.parameter(
        gain(
            "gamma",
            "Sliding surface exponent gamma in (1, 2), eq. (36) (Table 6)",
        ),
        Access::real(|c: &mut ControllerConfig| &mut c.gains.gamma),
    );
    d.parameter(
        gain(
            "rho",
            "Reaching law exponent rho in (0, 1), eq. (51) (Table 6)",
        ),
        Access::real(|c: &mut ControllerConfig| &mut c.gains.rho),
    );
    d.parameter(
        dof(
            "K1",
            Parameter,
            Tunable,
            PoseQuantity::None,
            "Linear reaching gain K1 [N/m or N.m/rad], eq. (51) (Table 6)",
        ),
        Access::reals(|c: &mut ControllerConfig| c.gains.k1.as_mut_slice()),
    );
    d.parameter(
        dof(
            "K2",
            Parameter,
            Tunable,
            PoseQuantity::None,
            "Terminal reaching gain K2, eq. (51) (Table 6)",
        ),
        Access::reals(|c: &mut ControllerConfig| c.gains.k2.as_mut_slice()),
    );
    d.parameter(
        chi(
            "Lambda",
            Parameter,
            Tunable,
            PARAMETERS,
            false,
            "Adaptation gain (Table 6; the mass gain is ours, see docs/model.md)",
        ),
        Access::reals(|c: &mut ControllerConfig| c.gains.lambda.as_mut_slice()),
    );
    d.parameter(
        chi(
            "chi_hat_start",
            Parameter,
            Fixed,
            PARAMETERS,
            true,
            "Initial parameter estimate (default 0.8 times the true no-load values)",
        ),
        Access::reals(|c: &mut ControllerConfig| c.chi_hat_start.as_mut_slice()),
    );
    d.parameter(
        Var::real("t_min", Parameter, Fixed)
            .unit("N")
            .description("Lowest admissible cable tension"),
        Access::real(|c: &mut ControllerConfig| &mut c.model.tension_limits.min),
    );
    d.parameter(
        Var::real("t_max", Parameter, Fixed)
            .unit("N")
            .description("Highest admissible cable tension"),
        Access::real(|c: &mut ControllerConfig| &mut c.model.tension_limits.max),
    );
    declare_robot_model(&mut d, |c: &mut ControllerConfig| &mut c.model);
    let poses = (0..TRAJECTORY_POSES * 6)
        .map(|n| {
            let (k, j) = (n / 6, n % 6);
            let v = Var::real(
                &format!("trajectory_pose[{},{}]", k + 1, j + 1),
                Parameter,
                Fixed,
            )
            .description(&format!("Trajectory pose x{k}, {} (Table 4)", DOF_NAMES[j]));
            if j < 3 {
                v.unit("m")
            } else {
                v.unit("rad").display_unit("deg")
            }
        })
        .collect();
    d.parameter(
        Vars::from_elements("trajectory_pose", poses, 6),
        Access::converted(
            |c: &ControllerConfig| {
                c.trajectory
                    .poses
                    .iter()
                    .flat_map(|p| p.iter().copied())
                    .collect()
            },
            |c: &mut ControllerConfig, v: &[f64]| {
                c.trajectory.poses = v.chunks_exact(6).map(Vector6::from_column_slice).collect()
            },
        ),
    );
    d.parameter(
        dof(
            "max_velocity",
            Parameter,
            Fixed,
            PoseQuantity::Rate,
            "Velocity limit of the trajectory (Table 5)",
        ),
        Access::reals(|c: &mut ControllerConfig| c.trajectory.max_velocity.as_mut_slice()),
    );
    d.parameter(
        dof(
            "max_acceleration",
            Parameter,
            Fixed,
            PoseQuantity::Acceleration,
            "Acceleration limit of the trajectory (Table 5)",
        ),
        Access::reals(|c: &mut ControllerConfig| c.trajectory.max_acceleration.as_mut_slice()),
    );
    d.emitted(
        Var::real("trajectory_duration", CalculatedParameter, Fixed)
            .unit("s")
            .description("Time at which the trajectory reaches its last pose"),
        Emit::real(|m: &ControllerFmu| m.controller.trajectory().duration()),
        &Dep::all(&TRAJECTORY),
    );
    d.emitted(
        Var::real("arrival_time", CalculatedParameter, Fixed)
            .unit("s")
            .description(
                "Time at which the trajectory reaches pose x_(i-1) (arrival_time[4] is x3)",
            )
            .array(TRAJECTORY_POSES),
        Emit::computed(|m: &ControllerFmu, out: &mut [f64]| {
            let trajectory = m.controller.trajectory();
            let last = trajectory.poses().len() - 1;
            for (k, t) in out.iter_mut().enumerate() {
                *t = trajectory.arrival_time(k.min(last));
            }
        }),
        &Dep::all(&TRAJECTORY),
    );
    let trajectory = Dep::all(&TRAJECTORY);
    let control = Dep::all(&[&CONTROL[..], &ROBOT_MODEL, &TRAJECTORY].concat());
    d.emitted(
        Var::real("torque", Output, Continuous)
            .unit("N.m")
            .description("Motor torque command, positive when winding the cable in")
            .array(CABLES),
        Emit::reals(|m: &ControllerFmu| m.last_output.torque.as_slice()),
        &control,
    );
    d.emitted(
        Var::real("tension_command", Output, Continuous)
            .unit("N")
            .description("Cable tensions from the tension distribution")
            .array(CABLES),
        Emit::reals(|m: &ControllerFmu| m.last_output.tension_command.as_slice()),
        &control,
    );
    d.emitted(
        dof(
            "pose_desired",
            Output,
            Continuous,
            PoseQuantity::Pose,
            "Desired pose x_d",
        ),
        Emit::reals(|m: &ControllerFmu| m.last_output.desired.position.as_slice()),
        &Dep::all(&TRAJECTORY),
    );
    d.emitted(
        dof(
            "velocity_desired",
            Output,
            Continuous,
            PoseQuantity::Rate,
            "Desired pose rate",
        ),
        Emit::reals(|m: &ControllerFmu| m.last_output.desired.velocity.as_slice()),
        &Dep::all(&TRAJECTORY),
    );
    // e and s are per DOF: each element depends on its own DOF's measurements.
    d.emitted(
        dof(
            "tracking_error",
            Output,
            Continuous,
            PoseQuantity::Pose,
            "Tracking error e = x - x_d",
        ),
        Emit::reals(|m: &ControllerFmu| m.last_output.tracking_error.as_slice()),
        &[&[Dep::Same("pose")][..], &trajectory].concat(),
    );
    d.emitted(
        dof(
            "sliding_variable",
            Output,
            Continuous,
            PoseQuantity::None,
            "Sliding variable s = e + beta |e_dot|^gamma sign(e_dot)",
        ),
        Emit::reals(|m: &ControllerFmu| m.last_output.sliding_variable.as_slice()),
        &[
            &[
                Dep::Same("pose"),
                Dep::Same("velocity"),
                Dep::All("beta"),
                Dep::All("gamma"),
            ][..],
            &trajectory,
        ]
        .concat(),
    );
    d.emitted(
        chi(
            "chi_hat",
            Output,
            Continuous,
            PARAMETERS,
            true,
            "Parameter estimate",
        ),
        Emit::reals(|m: &ControllerFmu| m.controller.chi_hat().as_slice()),
        &[Dep::Same("chi_hat_start")],
    );
    d.emitted(
        Var::integer("tension_status", Output, Discrete)
            .description("Tension distribution: 0 feasible, 1 saturated inside the limits, 2 singular pose or invalid wrench"),
        Emit::integer(|m: &ControllerFmu| status_code(m.last_output.tension_status)),
        &control,
    );
    d.emitted(
        Var::real("wrench_residual", Output, Continuous).description(
            "Norm of the platform wrench the saturated tensions miss [N, N.m] (0 when feasible)",
        ),
        Emit::real(|m: &ControllerFmu| m.last_output.wrench_residual),
        &control,
    );
    d.finish()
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
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement {
    /// x \[m, rad\].
    pub pose: Vector6<f64>,
    /// x_dot \[m/s, rad/s\].
    pub velocity: Vector6<f64>,
}

impl Measurement {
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
        return Err(Refusal::Implausible(format!(
            "an input is not finite: pose = {:?}, velocity = {:?}",
            pose.as_slice(),
            velocity.as_slice()
        )));
    }
    let margin = orientation_margin(pose);
    if margin < MIN_ORIENTATION_MARGIN {
        // Check before the maths breaks (the Euler-rate map is singular).
        return Err(Refusal::Singular(format!(
            "input pose[5] = {} rad is too close to the Euler-angle singularity (|cos theta| = {margin} < {MIN_ORIENTATION_MARGIN})",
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
            interface().table(),
            DefaultExperiment { start_time: 0.0, stop_time: duration + 2.0, step_size: 1e-3, tolerance: None },
        )
    }

    fn variables() -> VariableTable {
        interface().table().clone()
    }

    fn initialize(values: &Values, start_time: f64) -> Result<Self, ModelError> {
        let controller = AdaptiveNtsm::new(interface().parameters(values))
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
        if !self.calculated_parameters_written {
            interface().write(Written::CalculatedParameters, self, values);
            self.calculated_parameters_written = true;
        }
        let inputs = interface().inputs(values);
        // The update is computed into the cache and the outputs written from there.
        self.last = None;
        match update_into(&self.controller, &inputs, self.time, &mut self.last_output) {
            Ok(()) => self.last = Some((self.time, inputs.bits())),
            Err(Refusal::Implausible(m) | Refusal::Singular(m)) => {
                interface().write_only("chi_hat", self, values);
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
        interface().write(Written::Outputs, self, values);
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
        let inputs = interface().inputs(values);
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
            .set_gains(interface().parameters(values).gains)
            .map_err(|e| ModelError::new(e.to_string()))
    }
}

fmi2_export::export_fmu!(ControllerFmu);

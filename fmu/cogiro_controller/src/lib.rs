//! The CoGiRo controller FMU: the 12-pose pick-and-place trajectory, the
//! adaptive non-singular terminal sliding mode controller and the
//! feasible-polygon tension distribution; by its `law` parameter, the
//! baselines computed torque with PID and classical sliding mode instead.
//!
//! This crate only declares the variables and calls
//! [`cogiro::control::AdaptiveNtsm`]; the FMI functions come from `fmi2-export`.
#![deny(unsafe_code)]

use std::sync::OnceLock;

use cogiro::control::{AdaptiveNtsm, ControlOutput, ControllerConfig};
use cogiro::feedback::{EncoderFeedback, Estimate};
use cogiro::kinematics::{orientation_margin, CableState};
use cogiro::preset::{cogiro_trajectory, controller_config, CableVector, CABLES, PARAMETERS};
use cogiro::robot::{ForwardKinematicsError, MIN_ORIENTATION_MARGIN};
use cogiro::tension::TensionStatus;
use cogiro::trajectory::Trajectory;
use cogiro_fmu_common::{
    chi, declare_robot_model, dof, model_info, start_winch_angles, PoseQuantity, DOF_NAMES,
    ROBOT_MODEL,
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

/// `forward_kinematics_status` values.
pub mod forward_kinematics_status {
    /// Converged (or `feedback` = 0: no forward kinematics).
    pub const CONVERGED: i32 = 0;
    /// The iterations ran out.
    pub const NO_CONVERGENCE: i32 = 1;
    /// The pose found is outside the workspace.
    pub const OUTSIDE_WORKSPACE: i32 = 2;
    /// No pose fits the cable lengths within 0.1 m.
    pub const INCONSISTENT: i32 = 3;
    /// A winch input is not finite, or gives a cable length <= 0.
    pub const INVALID_INPUT: i32 = 4;
}

/// The `forward_kinematics_status` of a failure.
fn forward_kinematics_code(e: &ForwardKinematicsError) -> i32 {
    use forward_kinematics_status::*;
    match e {
        ForwardKinematicsError::InvalidLength { .. } => INVALID_INPUT,
        ForwardKinematicsError::NoConvergence { .. } => NO_CONVERGENCE,
        ForwardKinematicsError::OutsideWorkspace { .. } => OUTSIDE_WORKSPACE,
        ForwardKinematicsError::Inconsistent { .. } => INCONSISTENT,
    }
}

/// The tunable gains of the baseline laws 1 and 2 (computed torque, sliding
/// mode; docs/controllers.md): not in the paper's Table 6, hence not in
/// presets/paper.txt.
pub const BASELINE_GAINS: [&str; 6] =
    ["Kp", "Ki", "Kd", "smc_lambda", "smc_gain", "boundary_layer"];

/// The trajectory's parameters: what the desired motion depends on.
const TRAJECTORY: [&str; 3] = ["trajectory_pose", "max_velocity", "max_acceleration"];

/// What one control update (torques, tensions) depends on, besides the
/// robot model and the trajectory: the measurements, the gains that act at
/// the instant (not Lambda, which acts on the estimate's rate), the estimate
/// and the tension limits.
const CONTROL: [&str; 22] = [
    "pose",
    "velocity",
    "winch_angle",
    "winch_speed",
    "feedback",
    "stretch_compensation",
    "EA",
    "beta",
    "gamma",
    "rho",
    "K1",
    "K2",
    "chi_hat_start",
    "t_min",
    "t_max",
    "law",
    "Kp",
    "Ki",
    "Kd",
    "smc_lambda",
    "smc_gain",
    "boundary_layer",
];

/// What the pose the law uses depends on besides the `pose` input and the
/// robot model: with `feedback` = 1 the winch angles, and with the stretch
/// compensation the tension in force, at the start the one that holds the
/// estimated platform (`chi_hat_start`) at rest within the tension limits;
/// the forward kinematics starts from the trajectory's first pose (which
/// moves its result by round-off).
const POSE_FEEDBACK: [&str; 8] = [
    "winch_angle",
    "trajectory_pose",
    "feedback",
    "stretch_compensation",
    "EA",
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
        winch_angle: start_winch_angles(),
        winch_speed: CableVector::zeros(),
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
    let pose_feedback = Dep::all(&[&POSE_FEEDBACK[..], &ROBOT_MODEL].concat());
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
        &[&[Dep::Same("pose")][..], &pose_feedback, &trajectory].concat(),
    );
    d.emitted(
        dof(
            "sliding_variable",
            Output,
            Continuous,
            PoseQuantity::None,
            "Sliding variable: s = e + beta |e_dot|^gamma sign(e_dot) (law 0), s = e_dot + smc_lambda e (law 2), 0 (law 1)",
        ),
        Emit::reals(|m: &ControllerFmu| m.last_output.sliding_variable.as_slice()),
        &[
            &[
                Dep::Same("pose"),
                Dep::Same("velocity"),
                Dep::All("winch_speed"),
                Dep::All("beta"),
                Dep::All("gamma"),
                Dep::All("law"),
                Dep::All("smc_lambda"),
            ][..],
            &pose_feedback,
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
    // Encoder feedback (issue 18): declared after the first interface, so
    // that the value references above stay as they were.
    d.parameter(
        Var::integer("feedback", Parameter, Fixed)
            .description("What the pose and rate of the control law come from: 0 = the pose and velocity inputs (default); 1 = the winch encoders, winch_angle and winch_speed, through forward kinematics (see forward_kinematics_status)"),
        Access::integer(|c: &mut ControllerConfig| &mut c.feedback.code),
    );
    d.parameter(
        Var::boolean("stretch_compensation", Parameter, Fixed)
            .description("With feedback = 1, for elastic cables: lengthen each cable by the stretch the model part of the law implies, l = r q (1 + t / EA) with t the tensions that carry the estimated platform along the desired trajectory (not the tension command, whose feedback part would close a loop through the gains). On rigid cables it biases the pose by a stretch they do not have (docs/model.md, encoder feedback)"),
        Access::boolean(|c: &mut ControllerConfig| &mut c.feedback.stretch_compensation),
    );
    d.parameter(
        Var::real("EA", Parameter, Fixed)
            .unit("N")
            .min(0.0)
            .description("The controller's model of the cables' axial stiffness (tension per unit strain), for stretch_compensation")
            .array(CABLES),
        Access::reals(|c: &mut ControllerConfig| c.feedback.stiffness.as_mut_slice()),
    );
    d.input(
        Var::real("winch_angle", Input, Continuous)
            .unit("rad")
            .description("Measured winch angle q, r q the cable length out of the drum (read with feedback = 1)")
            .array(CABLES),
        Access::reals(|m: &mut Measurement| m.winch_angle.as_mut_slice()),
    );
    d.input(
        Var::real("winch_speed", Input, Continuous)
            .unit("rad/s")
            .description("Measured winch speed q_dot (read with feedback = 1)")
            .array(CABLES),
        Access::reals(|m: &mut Measurement| m.winch_speed.as_mut_slice()),
    );
    d.emitted(
        dof(
            "pose_feedback",
            Output,
            Continuous,
            PoseQuantity::Pose,
            "The pose the control law uses: the pose input (feedback = 0) or the forward kinematics of the winch angles (feedback = 1)",
        ),
        Emit::reals(|m: &ControllerFmu| m.feedback.pose.as_slice()),
        &[&[Dep::Same("pose")][..], &pose_feedback].concat(),
    );
    d.emitted(
        dof(
            "velocity_feedback",
            Output,
            Continuous,
            PoseQuantity::Rate,
            "The pose rate the control law uses: the velocity input (feedback = 0) or the least-squares solution of r q_dot = J x_dot (feedback = 1)",
        ),
        Emit::reals(|m: &ControllerFmu| m.feedback.velocity.as_slice()),
        &[
            &[Dep::Same("velocity"), Dep::All("winch_speed")][..],
            &pose_feedback,
        ]
        .concat(),
    );
    d.emitted(
        Var::integer("forward_kinematics_status", Output, Discrete)
            .description("Forward kinematics of the winch angles: 0 converged (or feedback = 0), 1 no convergence, 2 pose outside the workspace, 3 no pose fits the cable lengths within 0.1 m, 4 a winch input not finite or a cable length <= 0 (1-4: the step is refused)"),
        Emit::integer(|m: &ControllerFmu| m.feedback.status),
        &pose_feedback,
    );
    d.emitted(
        Var::real("forward_kinematics_residual", Output, Continuous)
            .unit("m")
            .description("Largest difference between a cable length from the encoders and that of the pose found: round-off for rigid cables, the stretch no pose explains for elastic ones (0 with feedback = 0)"),
        Emit::real(|m: &ControllerFmu| m.feedback.residual),
        &pose_feedback,
    );
    d.emitted(
        Var::integer("forward_kinematics_iterations", Output, Discrete).description(
            "Iterations of the forward kinematics at this update (0 with feedback = 0)",
        ),
        Emit::integer(|m: &ControllerFmu| m.feedback.iterations),
        &pose_feedback,
    );
    // The control laws (issue 19), declared after the encoder feedback's
    // variables; every law shares the trajectory, the tension distribution
    // and the feedback (docs/controllers.md).
    d.parameter(
        Var::integer("law", Parameter, Fixed)
            .description("Control law: 0 = adaptive NTSM (default; beta ... Lambda); 1 = computed torque with PID on the model chi_hat_start (Kp, Ki, Kd); 2 = classical sliding mode, s = e_dot + smc_lambda e, u = -smc_gain sat(s / boundary_layer), on the model chi_hat_start; laws 1 and 2 do not adapt chi_hat"),
        Access::integer(|c: &mut ControllerConfig| &mut c.law.code),
    );
    d.parameter(
        dof(
            "Kp",
            Parameter,
            Tunable,
            PoseQuantity::None,
            "Computed torque (law 1): proportional gain Kp > 0 [1/s2], v = x_d_ddot - Kd e_dot - Kp e - Ki int(e)",
        ),
        Access::reals(|c: &mut ControllerConfig| c.law.computed_torque.kp.as_mut_slice()),
    );
    d.parameter(
        dof(
            "Ki",
            Parameter,
            Tunable,
            PoseQuantity::None,
            "Computed torque (law 1): integral gain 0 <= Ki < Kd Kp [1/s3]",
        ),
        Access::reals(|c: &mut ControllerConfig| c.law.computed_torque.ki.as_mut_slice()),
    );
    d.parameter(
        dof(
            "Kd",
            Parameter,
            Tunable,
            PoseQuantity::None,
            "Computed torque (law 1): derivative gain Kd > 0 [1/s]",
        ),
        Access::reals(|c: &mut ControllerConfig| c.law.computed_torque.kd.as_mut_slice()),
    );
    d.parameter(
        dof(
            "smc_lambda",
            Parameter,
            Tunable,
            PoseQuantity::None,
            "Sliding mode (law 2): slope lambda > 0 of the surface s = e_dot + lambda e [1/s]",
        ),
        Access::reals(|c: &mut ControllerConfig| c.law.sliding_mode.lambda.as_mut_slice()),
    );
    d.parameter(
        dof(
            "smc_gain",
            Parameter,
            Tunable,
            PoseQuantity::Wrench,
            "Sliding mode (law 2): switching gain k >= 0 of u = -k sat(s / boundary_layer)",
        ),
        Access::reals(|c: &mut ControllerConfig| c.law.sliding_mode.gain.as_mut_slice()),
    );
    d.parameter(
        dof(
            "boundary_layer",
            Parameter,
            Tunable,
            PoseQuantity::Rate,
            "Sliding mode (law 2): boundary layer half width phi > 0 in s, where the switching term is linear",
        ),
        Access::reals(|c: &mut ControllerConfig| {
            c.law.sliding_mode.boundary_layer.as_mut_slice()
        }),
    );
    d.finish()
}

/// The controller FMU's model: the core controller and the current time.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ControllerFmu {
    controller: AdaptiveNtsm,
    /// The encoder feedback (its warm start and the tension in force), with
    /// `feedback` = 1.
    encoders: Option<EncoderFeedback>,
    time: f64,
    saturation_reported: bool,
    /// The time and the values' generation ([`Values::generation`]: the
    /// inputs as they were) of the control update in `last_output`, reused
    /// by the step that follows the get; `None` when `last_output` holds no
    /// valid update. Derived data, so not part of the serialized state (it
    /// is recomputed identically).
    #[serde(skip)]
    last: Option<(f64, u64)>,
    /// The pose and rate of the update in `last_output`, and how the
    /// forward kinematics went (derived with it, not serialized).
    #[serde(skip, default = "no_feedback")]
    feedback: FeedbackOutputs,
    /// The last control update, computed in place (not moved in: a copy of
    /// ~700 bytes); valid only as `last` says.
    #[serde(skip)]
    last_output: ControlOutput,
    /// With encoder feedback, the cables at the pose of the update in
    /// `last_output`, written there by the forward kinematics (not moved:
    /// a cable state is ~900 bytes).
    #[serde(skip)]
    cables: CableState,
    /// Whether the calculated parameters (fixed once the model is built)
    /// are in the values already: they are written by the first output
    /// calculation, not at every step. Not serialized: a restored state
    /// writes them once more.
    #[serde(skip)]
    calculated_parameters_written: bool,
}

/// The pose and rate an update used, and the forward kinematics' report.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeedbackOutputs {
    /// x \[m, rad\].
    pub pose: Vector6<f64>,
    /// x_dot \[m/s, rad/s\].
    pub velocity: Vector6<f64>,
    /// `forward_kinematics_status`.
    pub status: i32,
    /// `forward_kinematics_residual` \[m\].
    pub residual: f64,
    /// `forward_kinematics_iterations`.
    pub iterations: i32,
}

fn no_feedback() -> FeedbackOutputs {
    FeedbackOutputs {
        pose: Vector6::zeros(),
        velocity: Vector6::zeros(),
        status: forward_kinematics_status::CONVERGED,
        residual: 0.0,
        iterations: 0,
    }
}

/// The measurements (the inputs), read once per output calculation or step:
/// the pose x and pose rate x_dot, and the winch angles and speeds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement {
    /// x \[m, rad\].
    pub pose: Vector6<f64>,
    /// x_dot \[m/s, rad/s\].
    pub velocity: Vector6<f64>,
    /// q \[rad\].
    pub winch_angle: CableVector,
    /// q_dot \[rad/s\].
    pub winch_speed: CableVector,
}

/// Whether the cached update of key `last` was computed at `t` from the
/// values as they are (no importer's write since).
fn cached(last: &Option<(f64, u64)>, values: &Values, t: f64) -> bool {
    matches!(last, Some((time, generation)) if time.to_bits() == t.to_bits() && *generation == values.generation())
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
    encoders: Option<&EncoderFeedback>,
    inputs: &Measurement,
    time: f64,
    out: &mut ControlOutput,
    feedback: &mut FeedbackOutputs,
    cables: &mut CableState,
) -> Result<(), Refusal> {
    let estimate = match encoders {
        None => Estimate {
            pose: inputs.pose,
            velocity: inputs.velocity,
            residual: 0.0,
            iterations: 0,
        },
        Some(encoders) => {
            let q = &inputs.winch_angle;
            let q_dot = &inputs.winch_speed;
            if !q.iter().chain(q_dot.iter()).all(|v| v.is_finite()) {
                feedback.status = forward_kinematics_status::INVALID_INPUT;
                return Err(Refusal::Implausible(
                    "winch_angle or winch_speed input is not finite".to_owned(),
                ));
            }
            encoders
                .estimate_into(controller.geometry(), q, q_dot, cables)
                .map_err(|e| {
                    feedback.status = forward_kinematics_code(&e);
                    Refusal::Implausible(format!(
                        "t = {time}: no pose from the winch angles {:?}: {e}",
                        q.as_slice()
                    ))
                })?
        }
    };
    *feedback = FeedbackOutputs {
        pose: estimate.pose,
        velocity: estimate.velocity,
        status: forward_kinematics_status::CONVERGED,
        residual: estimate.residual,
        iterations: i32::try_from(estimate.iterations).unwrap_or(i32::MAX),
    };
    let (pose, velocity) = (&estimate.pose, &estimate.velocity);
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
    let computed = match encoders {
        // The forward kinematics' cables are those of the pose it found.
        Some(_) => {
            controller.compute_in_workspace_with_cables_into(time, pose, velocity, cables, out)
        }
        None => controller.compute_in_workspace_into(time, pose, velocity, out),
    };
    match computed {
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
            "Adaptive non-singular terminal sliding mode control (or, by the law parameter, computed torque with PID or classical sliding mode) with feasible-polygon tension distribution and the pick-and-place trajectory of CoGiRo (El-Ghazaly, Gouttefarde, Creuze 2014)",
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
        let config = controller.config();
        let encoders = EncoderFeedback::of_controller(config);
        Ok(Self {
            controller,
            encoders,
            time: start_time,
            saturation_reported: false,
            last: None,
            feedback: no_feedback(),
            last_output: ControlOutput::default(),
            cables: CableState::default(),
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
        match update_into(
            &self.controller,
            self.encoders.as_ref(),
            &inputs,
            self.time,
            &mut self.last_output,
            &mut self.feedback,
            &mut self.cables,
        ) {
            Ok(()) => self.last = Some((self.time, values.generation())),
            Err(Refusal::Implausible(m) | Refusal::Singular(m)) => {
                interface().write_only("chi_hat", self, values);
                interface().write_only("forward_kinematics_status", self, values);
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
        if !cached(&self.last, values, t) {
            let inputs = interface().inputs(values);
            self.last = None;
            match update_into(
                &self.controller,
                self.encoders.as_ref(),
                &inputs,
                t,
                &mut self.last_output,
                &mut self.feedback,
                &mut self.cables,
            ) {
                Ok(()) => {}
                Err(Refusal::Implausible(m)) => return Ok(StepOutcome::Discard(m)),
                Err(Refusal::Singular(m)) => return Err(ModelError::new(m)),
            }
        }
        self.controller
            .advance(&self.last_output, h)
            .map_err(|e| ModelError::new(e.to_string()))?;
        if let Some(encoders) = &mut self.encoders {
            // The next reading starts from this pose; the compensation
            // assumes the model part of this step's command (src/feedback.rs:
            // not the command itself).
            let estimate = Estimate {
                pose: self.feedback.pose,
                velocity: self.feedback.velocity,
                residual: self.feedback.residual,
                iterations: 0,
            };
            encoders.accept(&estimate, &self.last_output.model_tension, h);
        }
        self.time = t + h;
        self.last = None;
        Ok(StepOutcome::Ok)
    }

    fn tunable_changed(&mut self, values: &Values) -> Result<(), ModelError> {
        self.last = None; // computed with the old gains
        let parameters = interface().parameters(values);
        self.controller
            .set_tunable(
                parameters.gains,
                parameters.law.computed_torque,
                parameters.law.sliding_mode,
            )
            .map_err(|e| ModelError::new(e.to_string()))
    }
}

fmi2_export::export_fmu!(ControllerFmu);

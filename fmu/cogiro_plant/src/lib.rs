//! The CoGiRo plant FMU: 8 cables (rigid, elastic with `cable_model` = 1, sagging with 2), winches with inertia and friction,
//! a 6-DOF platform and a payload that can be attached and released.
//!
//! This crate only declares the variables and steps [`cogiro::plant::Plant`];
//! the FMI functions come from `fmi2-export`.
#![deny(unsafe_code)]

use std::sync::OnceLock;

use cogiro::plant::{FeedthroughOutputs, Plant, PlantConfig, PlantError, MIN_MAX_STEP};
use cogiro::preset::{
    cable_model_code, cable_model_from_code, cogiro_trajectory, plant_config, solver_code,
    solver_from_code, CableModel, CableVector, CABLES, DEFAULT_MAX_STEP,
};
use cogiro::robot::holding_torques;
use cogiro::trajectory::Trajectory;
use cogiro_fmu_common::{chi, declare_robot_model, dof, model_info, PoseQuantity, ROBOT_MODEL};
use fmi2_export::{
    Access, Causality, CoSimModel, Declaration, DefaultExperiment, Dep, Emit, Interface, Logger,
    ModelError, ModelInfo, StepOutcome, Values, Var, Variability, VariableTable, Written,
};
use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

/// The model identifier: the binary is `binaries/linux64/cogiro_plant.so`.
pub const MODEL_IDENTIFIER: &str = "cogiro_plant";

/// What the plant's parameters set: the core configuration, and the
/// integrator as the interface states it (a number and a substep).
#[derive(Clone, Debug, PartialEq)]
pub struct PlantParameters {
    /// The core plant's configuration.
    pub config: PlantConfig,
    /// `solver`: see [`cogiro::preset::solver_from_code`].
    pub solver: i32,
    /// `max_step` \[s\] of the fixed-step solver.
    pub max_step: f64,
    /// `cable_model`: see [`cogiro::preset::cable_model_from_code`].
    pub cable_model: i32,
}

impl PlantParameters {
    /// The core's defaults ([`cogiro::preset::plant_config`]).
    pub fn defaults() -> PlantParameters {
        let config = plant_config();
        PlantParameters {
            solver: solver_code(config.solver),
            max_step: DEFAULT_MAX_STEP,
            cable_model: cable_model_code(config.robot.cables.model),
            config,
        }
    }

    /// The core configuration, or which parameter is wrong.
    pub fn into_config(self) -> Result<PlantConfig, ModelError> {
        let PlantParameters {
            mut config,
            solver,
            max_step,
            cable_model,
        } = self;
        config.robot.cables.model = cable_model_from_code(cable_model).ok_or_else(|| {
            ModelError::bad_value(
                "cable_model",
                cable_model,
                "must be 0 (rigid cables), 1 (elastic cables) or 2 (sagging cables)",
            )
        })?;
        // max_step is checked whichever solver is chosen, so that a bad value
        // does not lie in wait for a later switch of `solver`; the core checks
        // it again, with the stability limit, for the fixed-step solver.
        if !(max_step >= MIN_MAX_STEP && max_step.is_finite()) {
            return Err(ModelError::bad_value(
                "max_step",
                max_step,
                "must be finite and >= 1e-6 s",
            ));
        }
        config.solver = solver_from_code(solver, max_step).ok_or_else(|| {
            ModelError::bad_value(
                "solver",
                solver,
                "must be 1 (Dormand-Prince 5(4)), 2 (Kutta's RK3, fixed step) or 3 (Kutta's RK3 with error control)",
            )
        })?;
        Ok(config)
    }
}

/// The plant's inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantInputs {
    /// Motor torques Gamma \[N m\].
    pub torque: CableVector,
    /// External wrench F_d on the platform \[N, N m\].
    pub wrench_disturbance: Vector6<f64>,
}

/// Decimals of the start values of `torque` \[N m\] (a resolution of
/// 1e-6 N m, [`START_TORQUE_RESOLUTION`]): the holding torques are stated
/// rounded to them, so that a round-off change in the core's
/// kinematics or tension distribution (some 1e-13 N m) does not change the
/// interface (the modelDescription and its GUID). The plant alone with these
/// torques stays at `pose_start` to within the drift this rounding allows
/// (see `tests/start_torques.rs`).
pub const START_TORQUE_DECIMALS: i32 = 6;

/// The resolution \[N m\] of the start values of `torque`.
pub const START_TORQUE_RESOLUTION: f64 = 1e-6;

/// The start values of `torque`: the torques that hold the platform (without
/// payload) at rest at the default `pose_start`, with the tensions of the
/// feasible-polygon centroid, rounded to [`START_TORQUE_DECIMALS`] decimals
/// (the nearest double to the decimal, which the XML shows as written).
pub fn start_torques() -> CableVector {
    let config = plant_config();
    let (holding, _) = holding_torques(&config.robot, &config.robot.platform, &config.pose_start);
    let scale = 10f64.powi(START_TORQUE_DECIMALS);
    holding.map(|x| (x * scale).round() / scale)
}

/// What the platform's dynamics at one instant (every acceleration, tension
/// and slack count) depend on besides the robot model: the inputs and the
/// plant's own parameters, the payload's included (whether it is on the
/// platform at the start time depends on its schedule).
const DYNAMICS: [&str; 16] = [
    "chi_p",
    "payload_chi_p",
    "payload_enabled",
    "payload_attach_time",
    "payload_release_time",
    "Ia",
    "Fv",
    "Fc",
    "pose_start",
    "velocity_start",
    "torque",
    "wrench_disturbance",
    "cable_model",
    "EA",
    "cable_damping",
    "cable_linear_mass",
];

/// The plant's variables, each declared once, in value-reference order:
/// a new variable goes last, so that the others keep their references.
pub fn interface() -> &'static Interface<PlantParameters, PlantInputs, PlantFmu> {
    static INTERFACE: OnceLock<Interface<PlantParameters, PlantInputs, PlantFmu>> = OnceLock::new();
    INTERFACE.get_or_init(declare)
}

fn declare() -> Interface<PlantParameters, PlantInputs, PlantFmu> {
    use Causality::*;
    use Variability::*;
    let inputs = PlantInputs {
        // Inputs start at the torques that hold the platform at rest at x0,
        // so that the plant alone stays put.
        torque: start_torques(),
        wrench_disturbance: Vector6::zeros(),
    };
    let mut d = Declaration::new(PlantParameters::defaults(), inputs);
    d.input(
        Var::real("torque", Input, Continuous)
            .unit("N.m")
            .description("Motor torque, positive when winding the cable in (at rest without friction torque = r tension)")
            .array(CABLES),
        Access::reals(|i: &mut PlantInputs| i.torque.as_mut_slice()),
    );
    d.input(
        dof("wrench_disturbance", Input, Continuous, PoseQuantity::Wrench,
            "External wrench F_d on the platform: force in the base frame, moment about the platform origin"),
        Access::reals(|i: &mut PlantInputs| i.wrench_disturbance.as_mut_slice()),
    );
    d.parameter(
        chi(
            "chi_p",
            Parameter,
            Fixed,
            10,
            true,
            "True platform inertial parameters without payload, eq. (13) order (Table 2, chi_PNL)",
        ),
        Access::reals(|p: &mut PlantParameters| p.config.robot.platform.0.as_mut_slice()),
    );
    d.parameter(
        chi("payload_chi_p", Parameter, Fixed, 10, true,
            "Platform with its payload, replacing chi_p while the payload is attached (Table 2, chi_PL)"),
        Access::reals(|p: &mut PlantParameters| p.config.robot.platform_with_payload.0.as_mut_slice()),
    );
    d.parameter(
        Var::boolean("payload_enabled", Parameter, Fixed)
            .description("Attach the payload at payload_attach_time and release it at payload_release_time (Case B); false for Case A"),
        Access::boolean(|p: &mut PlantParameters| &mut p.config.payload.enabled),
    );
    d.parameter(
        Var::real("payload_attach_time", Parameter, Fixed)
            .unit("s")
            .description("Instant the payload is attached (default: the trajectory reaches x3)"),
        Access::real(|p: &mut PlantParameters| &mut p.config.payload.attach_time),
    );
    d.parameter(
        Var::real("payload_release_time", Parameter, Fixed)
            .unit("s")
            .description("Instant the payload is released (default: the trajectory reaches x6)"),
        Access::real(|p: &mut PlantParameters| &mut p.config.payload.release_time),
    );
    let winch = |name: &str, unit: &'static str, what: &str| {
        Var::real(name, Parameter, Fixed)
            .unit(unit)
            .min(0.0)
            .description(what)
            .array(CABLES)
    };
    d.parameter(
        winch("Ia", "kg.m2", "Winch inertia (Table 3)"),
        Access::reals(|p: &mut PlantParameters| p.config.robot.winches.inertia.as_mut_slice()),
    );
    d.parameter(
        winch("Fv", "N.m.s/rad", "Winch viscous friction (Table 3)"),
        Access::reals(|p: &mut PlantParameters| p.config.robot.winches.viscous.as_mut_slice()),
    );
    d.parameter(
        winch("Fc", "N.m", "Winch Coulomb friction torque (Table 3)"),
        Access::reals(|p: &mut PlantParameters| p.config.robot.winches.coulomb.as_mut_slice()),
    );
    declare_robot_model(&mut d, |p: &mut PlantParameters| &mut p.config.robot);
    d.parameter(
        Var::real("tolerance", Parameter, Fixed)
            .min(0.0)
            .description("Relative error tolerance of the plant's error-controlled integrators (solver = 1 or 3)"),
        Access::real(|p: &mut PlantParameters| &mut p.config.tolerance.relative),
    );
    d.parameter(
        Var::real("absolute_tolerance", Parameter, Fixed)
            .min(0.0)
            .description(
            "Absolute error tolerance of the integrator, on pose [m, rad] and rates [m/s, rad/s]",
        ),
        Access::real(|p: &mut PlantParameters| &mut p.config.tolerance.absolute),
    );
    d.parameter(
        dof(
            "pose_start",
            Parameter,
            Fixed,
            PoseQuantity::Pose,
            "Initial pose",
        ),
        Access::reals(|p: &mut PlantParameters| p.config.pose_start.as_mut_slice()),
    );
    d.parameter(
        dof(
            "velocity_start",
            Parameter,
            Fixed,
            PoseQuantity::Rate,
            "Initial pose rate",
        ),
        Access::reals(|p: &mut PlantParameters| p.config.velocity_start.as_mut_slice()),
    );
    // The outputs. The cable quantities depend on the pose (and rates) and
    // on their own cable's points and winch.
    let cable = |deps: &[Dep], more: &[Dep]| [deps, more].concat();
    let lengths = [
        Dep::All("pose_start"),
        Dep::Row("base_point"),
        Dep::Row("platform_point"),
    ];
    let speeds = cable(&lengths, &[Dep::All("velocity_start")]);
    let dynamics = Dep::all(&[&DYNAMICS[..], &ROBOT_MODEL].concat());
    // What the state at the start depends on: the parameters, not the inputs
    // (with elastic or sagging cables the winch angles, stretches and
    // unstretched lengths come from the start equilibrium).
    let start_names: Vec<&str> = (DYNAMICS.iter().copied())
        .filter(|n| !matches!(*n, "torque" | "wrench_disturbance"))
        .chain(ROBOT_MODEL)
        .collect();
    let start = Dep::all(&start_names);
    d.emitted(
        dof(
            "pose",
            Output,
            Continuous,
            PoseQuantity::Pose,
            "Platform pose",
        ),
        Emit::reals(|m: &PlantFmu| m.plant.kinematic_outputs().pose.as_slice()),
        &[Dep::Same("pose_start")],
    );
    d.emitted(
        dof(
            "velocity",
            Output,
            Continuous,
            PoseQuantity::Rate,
            "Pose rate (Euler-angle rates, not the angular velocity)",
        ),
        Emit::reals(|m: &PlantFmu| m.plant.kinematic_outputs().velocity.as_slice()),
        &[Dep::Same("velocity_start")],
    );
    d.emitted(
        dof(
            "acceleration",
            Output,
            Continuous,
            PoseQuantity::Acceleration,
            "Pose acceleration",
        ),
        Emit::reals(|m: &PlantFmu| m.feedthrough.acceleration.as_slice()),
        &dynamics,
    );
    d.emitted(
        Var::real("tension", Output, Continuous)
            .unit("N")
            .description("Cable tension at the platform (rigid cables: negative when the model would need the cable to push, see slack_cables; elastic cables: never negative)")
            .array(CABLES),
        Emit::reals(|m: &PlantFmu| m.feedthrough.tensions.as_slice()),
        &dynamics,
    );
    let output = |name: &str, unit: &'static str, what: &str| {
        Var::real(name, Output, Continuous)
            .unit(unit)
            .description(what)
            .array(CABLES)
    };
    d.emitted(
        output(
            "cable_length",
            "m",
            "Cable length from exit point to platform",
        ),
        Emit::reals(|m: &PlantFmu| m.plant.kinematic_outputs().cable_lengths.as_slice()),
        &lengths,
    );
    d.emitted(
        output(
            "cable_speed",
            "m/s",
            "Cable length rate (positive when paying out)",
        ),
        Emit::reals(|m: &PlantFmu| m.plant.kinematic_outputs().cable_speeds.as_slice()),
        &speeds,
    );
    d.emitted(
        output(
            "winch_angle",
            "rad",
            "Winch angle q, r q = unstretched cable length (= cable_length with rigid cables)",
        ),
        Emit::reals(|m: &PlantFmu| m.plant.winch_angles().as_slice()),
        &start,
    );
    d.emitted(
        output("winch_speed", "rad/s", "Winch speed"),
        Emit::reals(|m: &PlantFmu| m.plant.winch_speeds().as_slice()),
        &start,
    );
    d.emitted(
        Var::integer("slack_cables", Output, Discrete)
            .description("Number of slack cables: rigid cables whose tension is negative (they would go slack); elastic cables whose spring would push (they carry nothing)"),
        Emit::integer(|m: &PlantFmu| m.feedthrough.slack_cables as i32),
        &dynamics,
    );
    d.emitted(
        Var::boolean("payload_attached", Output, Discrete)
            .description("Whether the payload is on the platform"),
        Emit::boolean(|m: &PlantFmu| m.plant.payload_attached(m.plant.time())),
        &[
            Dep::All("payload_enabled"),
            Dep::All("payload_attach_time"),
            Dep::All("payload_release_time"),
        ],
    );
    // Added after the first release: declared last so that the value
    // references above stay as they were.
    d.parameter(
        Var::integer("solver", Parameter, Fixed)
            .description("Integrator: 1 = Dormand-Prince 5(4) with error control (tolerance, absolute_tolerance); 2 = Kutta's 3rd-order Runge-Kutta in fixed substeps of at most max_step (no error control); 3 = Kutta's 3rd-order Runge-Kutta with error control (tolerance, absolute_tolerance), the midpoint solution as estimate (default)"),
        Access::integer(|p: &mut PlantParameters| &mut p.solver),
    );
    d.parameter(
        Var::real("max_step", Parameter, Fixed)
            .min(0.0)
            .unit("s")
            .description("Largest substep of the fixed-step integrator (solver = 2): from 1e-6 s up to its stability limit, about 1.3 ms for Table 3's winches"),
        Access::real(|p: &mut PlantParameters| &mut p.max_step),
    );
    // The integrator's work, for choosing a solver and a tolerance (0 at
    // initialization).
    let count = |n: u64| i32::try_from(n).unwrap_or(i32::MAX);
    d.emitted(
        Var::integer("integrator_steps", Output, Discrete).description(
            "Substeps the integrator accepted since initialization (saturates at 2^31 - 1)",
        ),
        Emit::integer(move |m: &PlantFmu| count(m.plant.statistics().accepted)),
        &[],
    );
    d.emitted(
        Var::integer("integrator_rejected_steps", Output, Discrete)
            .description("Substeps the error control rejected and retried shorter since initialization (solver = 1 or 3)"),
        Emit::integer(move |m: &PlantFmu| count(m.plant.statistics().rejected)),
        &[],
    );
    // Elastic cables (issue 18), declared last for the same reason. The
    // stretch and unstretched lengths are state: they depend on the
    // parameters that set the start, not on the inputs.
    d.parameter(
        Var::integer("cable_model", Parameter, Fixed)
            .description("Cable model: 0 = rigid massless cables, the winch angles follow the pose (the paper's model, default); 1 = elastic cables, each an axial Kelvin-Voigt spring (EA, cable_damping) between its winch and the platform, the winch angles states of their own with r q = unstretched length; pre-stretched at the start so that pose_start with the holding torques is an equilibrium; 2 = sagging cables, the elastic cables' winches with each cable a quasi-static elastic catenary of linear mass cable_linear_mass, started in equilibrium at pose_start with torques that hold the cables' weight too (they differ from the start torques of torque by up to 0.25 N.m, docs/model.md section 12)"),
        Access::integer(|p: &mut PlantParameters| &mut p.cable_model),
    );
    d.parameter(
        Var::real("EA", Parameter, Fixed)
            .unit("N")
            .min(0.0)
            .description("Axial stiffness of the cable, tension per unit strain (cable_model = 1); default: CASPR's CoGiRo section 8.2051e-6 m2 at 100 GPa")
            .array(CABLES),
        Access::reals(|p: &mut PlantParameters| p.config.robot.cables.stiffness.as_mut_slice()),
    );
    d.parameter(
        Var::real("cable_damping", Parameter, Fixed)
            .unit("N.s")
            .min(0.0)
            .description("Kelvin-Voigt damping of the cable, tension per unit strain rate (cable_model = 1); default: EA x 2 ms")
            .array(CABLES),
        Access::reals(|p: &mut PlantParameters| p.config.robot.cables.damping.as_mut_slice()),
    );
    d.emitted(
        output(
            "cable_stretch",
            "m",
            "Cable stretch: cable_length minus unstretched_length (0 with rigid cables; negative when slack)",
        ),
        Emit::reals(|m: &PlantFmu| m.plant.kinematic_outputs().cable_stretches.as_slice()),
        &start,
    );
    d.emitted(
        output(
            "unstretched_length",
            "m",
            "Unstretched cable length out of the drum, r winch_angle (cable_length with rigid cables)",
        ),
        Emit::reals(|m: &PlantFmu| m.plant.kinematic_outputs().unstretched_lengths.as_slice()),
        &start,
    );
    // Sagging cables (issue 18), declared last for the same reason.
    d.parameter(
        Var::real("cable_linear_mass", Parameter, Fixed)
            .unit("kg/m")
            .min(0.0)
            .description("Mass of the cable per unit unstretched length (cable_model = 2); default: steel, 7850 kg/m3 x CASPR's CoGiRo section 8.2051e-6 m2")
            .array(CABLES),
        Access::reals(|p: &mut PlantParameters| p.config.robot.cables.linear_mass.as_mut_slice()),
    );
    // On request: a search along each of the eight catenaries, which the
    // step does not need (a master that does not read it does not pay).
    d.emitted(
        Var::real("cable_sag", Output, Continuous)
            .unit("m")
            .description("Vertical distance from the chord down to the cable at mid-span (cable_model = 2; 0 otherwise)")
            .on_request()
            .array(CABLES),
        Emit::computed(|m: &PlantFmu, out: &mut [f64]| {
            out.copy_from_slice(m.plant.cable_sags().as_slice())
        }),
        &start,
    );
    d.finish()
}

/// The plant FMU's model: the core plant plus what the interface needs.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PlantFmu {
    plant: Plant,
    /// Last time \[s\] a cable was found slack, if ever: one warning per
    /// episode, and slack points less than [`SLACK_QUIET_TIME`] apart are
    /// one episode (a cable hovering at zero tension goes slack and taut at
    /// alternate steps, which would otherwise warn at every other step).
    last_slack_time: Option<f64>,
    /// The outputs with direct feedthrough last calculated (derived data,
    /// recalculated before any get after a restore).
    #[serde(skip, default = "no_feedthrough")]
    feedthrough: FeedthroughOutputs,
}

fn no_feedthrough() -> FeedthroughOutputs {
    FeedthroughOutputs {
        acceleration: Vector6::zeros(),
        tensions: CableVector::zeros(),
        slack_cables: 0,
    }
}

/// Taut time \[s\] after which a slack cable is a new episode, warned again.
pub const SLACK_QUIET_TIME: f64 = 0.1;

fn model_error(e: PlantError) -> ModelError {
    ModelError::new(e.to_string())
}

impl PlantFmu {
    /// The feedthrough outputs for the inputs in `values`, the slack cables
    /// reported once per episode; false, with nothing written, when an input
    /// is not finite (the outputs keep their last valid values, and the next
    /// doStep refuses the input).
    fn write_feedthrough_outputs(
        &mut self,
        values: &mut Values,
        log: &mut Logger,
    ) -> Result<bool, ModelError> {
        let PlantInputs {
            torque,
            wrench_disturbance: disturbance,
        } = interface().inputs(values);
        let finite = torque
            .iter()
            .chain(disturbance.iter())
            .all(|v| v.is_finite());
        if !finite {
            log.warning("an input is not finite: outputs keep their last valid values");
            return Ok(false);
        }
        let out = self
            .plant
            .feedthrough_outputs(&torque, &disturbance)
            .map_err(model_error)?;
        if out.slack_cables > 0 {
            let t = self.plant.time();
            let new_episode = self
                .last_slack_time
                .is_none_or(|last| t - last > SLACK_QUIET_TIME);
            if new_episode {
                let what = match self.plant.config().robot.cables.model {
                    CableModel::Rigid => format!(
                        "would go slack (negative rigid-cable tension {:.1} N)",
                        out.tensions.min()
                    ),
                    CableModel::Elastic => "went slack (elastic cables: no tension)".into(),
                    CableModel::Sagging => {
                        "went slack (sagging cables: no tension, or hanging below both ends)".into()
                    }
                };
                log.warning(&format!(
                    "t = {t}: {} cable(s) {what}; \
                     not reported again until the cables stay taut for {SLACK_QUIET_TIME} s \
                     (slack_cables counts every point)",
                    out.slack_cables,
                ));
            }
            self.last_slack_time = Some(t);
        }
        self.feedthrough = out;
        interface().write(Written::FeedthroughOutputs, self, values);
        Ok(true)
    }

    /// The outputs without feedthrough, from the plant's kept kinematics.
    fn write_state_outputs(&self, values: &mut Values) {
        interface().write(Written::StateOutputs, self, values);
    }
}

impl CoSimModel for PlantFmu {
    // do_step changes nothing unless the step succeeds.
    const TRANSACTIONAL_STEP: bool = true;

    fn info() -> ModelInfo {
        let trajectory =
            Trajectory::new(&cogiro_trajectory()).expect("the preset trajectory is valid");
        model_info(
            MODEL_IDENTIFIER,
            "CoGiRo cable-driven parallel robot (plant)",
            "CoGiRo: 8 rigid cables, winches with inertia, viscous and Coulomb friction, a 6-DOF platform and a payload (El-Ghazaly, Gouttefarde, Creuze 2014)",
            interface().table(),
            DefaultExperiment { start_time: 0.0, stop_time: trajectory.duration() + 2.0, step_size: 1e-3, tolerance: Some(plant_config().tolerance.relative) },
        )
    }

    fn variables() -> VariableTable {
        interface().table().clone()
    }

    fn initialize(values: &Values, start_time: f64) -> Result<Self, ModelError> {
        let config = interface().parameters(values).into_config()?;
        let mut plant = Plant::new(config).map_err(|e| match e {
            // Name the parameter: the core error only knows the angle.
            PlantError::NearSingularOrientation { theta } => {
                ModelError::bad_value("pose_start[5]", theta, &e.to_string())
            }
            e => model_error(e),
        })?;
        plant.set_time(start_time);
        Ok(Self {
            plant,
            last_slack_time: None,
            feedthrough: no_feedthrough(),
        })
    }

    fn calculate_outputs(
        &mut self,
        values: &mut Values,
        log: &mut Logger,
    ) -> Result<(), ModelError> {
        if self.write_feedthrough_outputs(values, log)? {
            self.write_state_outputs(values);
        }
        Ok(())
    }

    fn calculate_state_outputs(
        &mut self,
        values: &mut Values,
        _log: &mut Logger,
    ) -> Result<bool, ModelError> {
        self.write_state_outputs(values);
        Ok(true)
    }

    fn calculate_requested_outputs(
        &mut self,
        values: &mut Values,
        _log: &mut Logger,
    ) -> Result<(), ModelError> {
        interface().write(Written::RequestedOutputs, self, values);
        Ok(())
    }

    fn calculate_feedthrough_outputs(
        &mut self,
        values: &mut Values,
        log: &mut Logger,
    ) -> Result<bool, ModelError> {
        self.write_feedthrough_outputs(values, log)?;
        Ok(true)
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        _t: f64,
        h: f64,
        _log: &mut Logger,
    ) -> Result<StepOutcome, ModelError> {
        let PlantInputs {
            torque,
            wrench_disturbance: disturbance,
        } = interface().inputs(values);
        // A refused step must leave the model as it was (which lets the layer
        // step in place): `Plant::step` does on error; a step that succeeds
        // but ends outside the workspace is undone from a snapshot.
        let before = self.plant.snapshot();
        match self.plant.step(&torque, &disturbance, h) {
            Ok(()) => {
                match self.plant.outside_workspace() {
                    // Implausible inputs (absurd torques or disturbance): the
                    // rigid-cable model does not hold outside the frame.
                    Some(j) => {
                        let message = format!(
                        "t = {}: the platform would leave the workspace (pose[{}] = {}): implausible inputs (torque = {:?}, wrench_disturbance = {:?})",
                        self.plant.time(),
                        j + 1,
                        self.plant.pose()[j],
                        torque.as_slice(),
                        disturbance.as_slice()
                    );
                        self.plant.restore(&before);
                        Ok(StepOutcome::Discard(message))
                    }
                    None => Ok(StepOutcome::Ok),
                }
            }
            Err(e @ PlantError::NonFiniteInput { .. }) => Ok(StepOutcome::Discard(e.to_string())),
            Err(e @ PlantError::Integration(_)) => Ok(StepOutcome::Discard(e.to_string())),
            Err(e) => Err(model_error(e)),
        }
    }
}

fmi2_export::export_fmu!(PlantFmu);

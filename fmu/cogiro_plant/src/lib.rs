//! The CoGiRo plant FMU: 8 rigid cables, winches with inertia and friction,
//! a 6-DOF platform and a payload that can be attached and released.
//!
//! This crate only declares the variables and steps [`cogiro::plant::Plant`];
//! the FMI functions come from `fmi2-export`.
#![deny(unsafe_code)]

use std::sync::OnceLock;

use cogiro::control::holding_torques;
use cogiro::ode::Tolerance;
use cogiro::plant::{
    FeedthroughOutputs, KinematicOutputs, PayloadSchedule, Plant, PlantConfig, PlantError, Solver,
    MIN_MAX_STEP,
};
use cogiro::preset::{cogiro_robot, cogiro_trajectory, InertialParameters, CABLES};
use cogiro::trajectory::Trajectory;
use cogiro_fmu_common::{
    add_dof_array, add_parameter_array, add_robot_model, model_info, read_cable_vector,
    read_robot_model, read_vector6, GeometryVrs, PoseQuantity,
};
use fmi2_export::{
    Causality, CoSimModel, DefaultExperiment, Logger, ModelError, ModelInfo, StepOutcome, Values,
    Var, Variability, VariableTable, VrRange,
};
use nalgebra::{SVector, Vector6};
use serde::{Deserialize, Serialize};

/// The model identifier: the binary is `binaries/linux64/cogiro_plant.so`.
pub const MODEL_IDENTIFIER: &str = "cogiro_plant";

/// Default relative tolerance of the plant's integrator. Chosen for the
/// default solver: 1 um (or 1 urad, 1 um/s) per step on the estimate of the
/// embedded second-order solution lets Kutta 3(2) take the 1 ms
/// communication step whole (Case B: 1.0085 substeps per ms), and the
/// third-order solution it keeps stays within 0.4 um of a Dormand-Prince
/// reference at 1e-10 until t = 99 s, 2.5 um over the whole run, where the
/// closed loop is sensitive to round-off (docs/model.md, section 5).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;
/// Default absolute tolerance of the plant's integrator \[m, rad, m/s, rad/s\].
pub const DEFAULT_ABSOLUTE_TOLERANCE: f64 = 1e-6;

/// `solver` = 1: Dormand-Prince 5(4) with error control.
pub const SOLVER_DORMAND_PRINCE: i32 = 1;
/// `solver` = 2: Kutta's third-order Runge-Kutta in fixed substeps.
pub const SOLVER_KUTTA3: i32 = 2;
/// `solver` = 3: Kutta's third-order Runge-Kutta with error control (the default).
pub const SOLVER_KUTTA32: i32 = 3;
/// Default `max_step` of the fixed-step solver \[s\].
pub const DEFAULT_MAX_STEP: f64 = 1e-3;

/// Value references of the plant's variables.
#[derive(Clone, Copy, Debug)]
pub struct Vrs {
    pub torque: VrRange,
    pub wrench_disturbance: VrRange,
    pub chi_p: VrRange,
    pub payload_chi_p: VrRange,
    pub payload_enabled: u32,
    pub payload_attach_time: u32,
    pub payload_release_time: u32,
    pub ia: VrRange,
    pub fv: VrRange,
    pub fc: VrRange,
    pub geometry: GeometryVrs,
    pub tolerance: u32,
    pub absolute_tolerance: u32,
    pub solver: u32,
    pub max_step: u32,
    pub pose_start: VrRange,
    pub velocity_start: VrRange,
    pub pose: VrRange,
    pub velocity: VrRange,
    pub acceleration: VrRange,
    pub tension: VrRange,
    pub cable_length: VrRange,
    pub cable_speed: VrRange,
    pub winch_angle: VrRange,
    pub winch_speed: VrRange,
    pub slack_cables: u32,
    pub payload_attached: u32,
    pub integrator_steps: u32,
    pub integrator_rejected_steps: u32,
}

/// The default payload schedule: attach at x3, release at x6 (the paper's Case B).
pub fn default_payload_times() -> (f64, f64) {
    let trajectory = Trajectory::new(&cogiro_trajectory()).expect("the preset trajectory is valid");
    (trajectory.arrival_time(3), trajectory.arrival_time(6))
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
    let pose_start = cogiro_trajectory().poses[0];
    let (attach, release) = default_payload_times();
    // Inputs start at the torques that hold the platform at rest at x0, so
    // that the plant alone stays put.
    let (holding, _) = holding_torques(&robot, &robot.platform, &pose_start);
    let mut t = VariableTable::new();
    let torque = t.add_real_array(
        Var::real("torque", Input, Continuous)
            .unit("N.m")
            .description("Motor torque, positive when winding the cable in (at rest without friction torque = r tension)"),
        holding.as_slice(),
    );
    let wrench_disturbance = add_dof_array(
        &mut t,
        "wrench_disturbance",
        Input,
        Continuous,
        PoseQuantity::Wrench,
        Some(&Vector6::zeros()),
        "External wrench F_d on the platform: force in the base frame, moment about the platform origin",
        |v| v,
    );
    let chi_p = add_parameter_array(
        &mut t,
        "chi_p",
        Parameter,
        Fixed,
        Some(robot.platform.0.as_slice()),
        10,
        true,
        "True platform inertial parameters without payload, eq. (13) order (Table 2, chi_PNL)",
        |v| v,
    );
    let payload_chi_p = add_parameter_array(
        &mut t, "payload_chi_p", Parameter, Fixed, Some(robot.platform_with_payload.0.as_slice()), 10, true,
        "Platform with its payload, replacing chi_p while the payload is attached (Table 2, chi_PL)", |v| v,
    );
    let payload_enabled = t.add(
        Var::boolean("payload_enabled", Parameter, Fixed)
            .start(true)
            .description("Attach the payload at payload_attach_time and release it at payload_release_time (Case B); false for Case A"),
    );
    let payload_attach_time = t.add(
        Var::real("payload_attach_time", Parameter, Fixed)
            .start(attach)
            .unit("s")
            .description("Instant the payload is attached (default: the trajectory reaches x3)"),
    );
    let payload_release_time = t.add(
        Var::real("payload_release_time", Parameter, Fixed)
            .start(release)
            .unit("s")
            .description("Instant the payload is released (default: the trajectory reaches x6)"),
    );
    let winch =
        |t: &mut VariableTable, name: &str, unit: &'static str, values: &[f64], what: &str| {
            t.add_real_array(
                Var::real(name, Parameter, Fixed)
                    .unit(unit)
                    .min(0.0)
                    .description(what),
                values,
            )
        };
    let ia = winch(
        &mut t,
        "Ia",
        "kg.m2",
        robot.winches.inertia.as_slice(),
        "Winch inertia (Table 3)",
    );
    let fv = winch(
        &mut t,
        "Fv",
        "N.m.s/rad",
        robot.winches.viscous.as_slice(),
        "Winch viscous friction (Table 3)",
    );
    let fc = winch(
        &mut t,
        "Fc",
        "N.m",
        robot.winches.coulomb.as_slice(),
        "Winch Coulomb friction torque (Table 3)",
    );
    let geometry = add_robot_model(&mut t, &robot);
    let tolerance = t.add(
        Var::real("tolerance", Parameter, Fixed)
            .start(DEFAULT_TOLERANCE)
            .min(0.0)
            .description("Relative error tolerance of the plant's error-controlled integrators (solver = 1 or 3)"),
    );
    let absolute_tolerance = t.add(
        Var::real("absolute_tolerance", Parameter, Fixed)
            .start(DEFAULT_ABSOLUTE_TOLERANCE)
            .min(0.0)
            .description("Absolute error tolerance of the integrator, on pose [m, rad] and rates [m/s, rad/s]"),
    );
    let pose_start = add_dof_array(
        &mut t,
        "pose_start",
        Parameter,
        Fixed,
        PoseQuantity::Pose,
        Some(&pose_start),
        "Initial pose",
        |v| v,
    );
    let velocity_start = add_dof_array(
        &mut t,
        "velocity_start",
        Parameter,
        Fixed,
        PoseQuantity::Rate,
        Some(&Vector6::zeros()),
        "Initial pose rate",
        |v| v,
    );
    let inputs: Vec<u32> = torque.iter().chain(wrench_disturbance.iter()).collect();
    let state_output = |v: Var| v.no_feedthrough();
    let pose = add_dof_array(
        &mut t,
        "pose",
        Output,
        Continuous,
        PoseQuantity::Pose,
        None,
        "Platform pose",
        state_output,
    );
    let velocity = add_dof_array(
        &mut t,
        "velocity",
        Output,
        Continuous,
        PoseQuantity::Rate,
        None,
        "Pose rate (Euler-angle rates, not the angular velocity)",
        state_output,
    );
    let acceleration = add_dof_array(
        &mut t,
        "acceleration",
        Output,
        Continuous,
        PoseQuantity::Acceleration,
        None,
        "Pose acceleration",
        |v| v.depends_on(inputs.iter().copied()),
    );
    let tension = t.add_array(
        Var::real("tension", Output, Continuous)
            .unit("N")
            .depends_on(inputs.iter().copied())
            .description("Cable tension (negative: the rigid-cable model would need the cable to push; see slack_cables)"),
        CABLES,
    );
    let cable = |t: &mut VariableTable, name: &str, unit: &'static str, what: &str| {
        t.add_array(
            Var::real(name, Output, Continuous)
                .unit(unit)
                .no_feedthrough()
                .description(what),
            CABLES,
        )
    };
    let cable_length = cable(
        &mut t,
        "cable_length",
        "m",
        "Cable length from exit point to platform",
    );
    let cable_speed = cable(
        &mut t,
        "cable_speed",
        "m/s",
        "Cable length rate (positive when paying out)",
    );
    let winch_angle = cable(
        &mut t,
        "winch_angle",
        "rad",
        "Winch angle q = cable_length / r",
    );
    let winch_speed = cable(&mut t, "winch_speed", "rad/s", "Winch speed");
    let slack_cables = t.add(
        Var::integer("slack_cables", Output, Discrete)
            .depends_on(inputs.iter().copied())
            .description("Number of cables whose tension is negative (they would go slack)"),
    );
    let payload_attached = t.add(
        Var::boolean("payload_attached", Output, Discrete)
            .no_feedthrough()
            .description("Whether the payload is on the platform"),
    );
    // Added after the first release: declared last so that the value
    // references above stay as they were.
    let solver = t.add(
        Var::integer("solver", Parameter, Fixed)
            .start(SOLVER_KUTTA32)
            .description("Integrator: 1 = Dormand-Prince 5(4) with error control (tolerance, absolute_tolerance); 2 = Kutta's 3rd-order Runge-Kutta in fixed substeps of at most max_step (no error control); 3 = Kutta's 3rd-order Runge-Kutta with error control (tolerance, absolute_tolerance), the midpoint solution as estimate (default)"),
    );
    let max_step = t.add(
        Var::real("max_step", Parameter, Fixed)
            .start(DEFAULT_MAX_STEP)
            .min(0.0)
            .unit("s")
            .description("Largest substep of the fixed-step integrator (solver = 2): from 1e-6 s up to its stability limit, about 1.3 ms for Table 3's winches"),
    );
    // The integrator's work, for choosing a solver and a tolerance.
    let integrator_steps = t.add(
        Var::integer("integrator_steps", Output, Discrete)
            .no_feedthrough()
            .description(
                "Substeps the integrator accepted since initialization (saturates at 2^31 - 1)",
            ),
    );
    let integrator_rejected_steps = t.add(
        Var::integer("integrator_rejected_steps", Output, Discrete)
            .no_feedthrough()
            .description("Substeps the error control rejected and retried shorter since initialization (solver = 1 or 3)"),
    );
    let vrs = Vrs {
        torque,
        wrench_disturbance,
        chi_p,
        payload_chi_p,
        payload_enabled,
        payload_attach_time,
        payload_release_time,
        ia,
        fv,
        fc,
        geometry,
        tolerance,
        absolute_tolerance,
        solver,
        max_step,
        pose_start,
        velocity_start,
        pose,
        velocity,
        acceleration,
        tension,
        cable_length,
        cable_speed,
        winch_angle,
        winch_speed,
        slack_cables,
        payload_attached,
        integrator_steps,
        integrator_rejected_steps,
    };
    (t, vrs)
}

fn vrs() -> &'static Vrs {
    &layout().1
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
}

/// Taut time \[s\] after which a slack cable is a new episode, warned again.
pub const SLACK_QUIET_TIME: f64 = 0.1;

fn model_error(e: PlantError) -> ModelError {
    ModelError::new(e.to_string())
}

/// Builds the core plant configuration from the FMU's parameter values.
pub fn config_from_values(values: &Values) -> Result<PlantConfig, ModelError> {
    let r = vrs();
    let mut robot = cogiro_robot();
    robot.platform =
        InertialParameters(SVector::from_column_slice(values.reals(r.chi_p.start, 10)));
    robot.platform_with_payload = InertialParameters(SVector::from_column_slice(
        values.reals(r.payload_chi_p.start, 10),
    ));
    robot.winches.inertia = read_cable_vector(values, r.ia);
    robot.winches.viscous = read_cable_vector(values, r.fv);
    robot.winches.coulomb = read_cable_vector(values, r.fc);
    read_robot_model(values, &r.geometry, &mut robot);
    // max_step is checked whichever solver is chosen, so that a bad value
    // does not lie in wait for a later switch of `solver`; the core checks
    // it again, with the stability limit, for the fixed-step solver.
    let max_step = values.real(r.max_step);
    if !(max_step >= MIN_MAX_STEP && max_step.is_finite()) {
        return Err(ModelError::bad_value(
            "max_step",
            max_step,
            "must be finite and >= 1e-6 s",
        ));
    }
    Ok(PlantConfig {
        robot,
        payload: PayloadSchedule {
            enabled: values.boolean(r.payload_enabled),
            attach_time: values.real(r.payload_attach_time),
            release_time: values.real(r.payload_release_time),
        },
        pose_start: read_vector6(values, r.pose_start),
        velocity_start: read_vector6(values, r.velocity_start),
        tolerance: Tolerance {
            relative: values.real(r.tolerance),
            absolute: values.real(r.absolute_tolerance),
        },
        solver: match values.integer(r.solver) {
            SOLVER_DORMAND_PRINCE => Solver::DormandPrince,
            SOLVER_KUTTA3 => Solver::Kutta3 { max_step },
            SOLVER_KUTTA32 => Solver::Kutta32,
            other => {
                return Err(ModelError::bad_value(
                    "solver",
                    other,
                    "must be 1 (Dormand-Prince 5(4)), 2 (Kutta's RK3, fixed step) or 3 (Kutta's RK3 with error control)",
                ))
            }
        },
    })
}

fn inputs(values: &Values) -> (cogiro::preset::CableVector, Vector6<f64>) {
    let r = vrs();
    (
        read_cable_vector(values, r.torque),
        read_vector6(values, r.wrench_disturbance),
    )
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
        let (torque, disturbance) = inputs(values);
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
                log.warning(&format!(
                    "t = {t}: {} cable(s) would go slack (negative rigid-cable tension {:.1} N); \
                     not reported again until the cables stay taut for {SLACK_QUIET_TIME} s \
                     (slack_cables counts every point)",
                    out.slack_cables,
                    out.tensions.min()
                ));
            }
            self.last_slack_time = Some(t);
        }
        Self::write_feedthrough(values, &out);
        Ok(true)
    }

    /// The outputs without feedthrough, from the plant's kept kinematics.
    fn write_state_outputs(&self, values: &mut Values) {
        let attached = self.plant.payload_attached(self.plant.time());
        Self::write_kinematic(values, self.plant.kinematic_outputs(), attached);
        let r = vrs();
        let stats = self.plant.statistics();
        let count = |n: u64| i32::try_from(n).unwrap_or(i32::MAX);
        values.set_integer(r.integrator_steps, count(stats.accepted));
        values.set_integer(r.integrator_rejected_steps, count(stats.rejected));
    }

    /// The outputs with direct feedthrough.
    fn write_feedthrough(values: &mut Values, o: &FeedthroughOutputs) {
        let r = vrs();
        values.set_reals(r.acceleration.start, o.acceleration.as_slice());
        values.set_reals(r.tension.start, o.tensions.as_slice());
        values.set_integer(r.slack_cables, o.slack_cables as i32);
    }

    /// The outputs declared `no_feedthrough`: exactly these, no more.
    fn write_kinematic(values: &mut Values, o: &KinematicOutputs, attached: bool) {
        let r = vrs();
        values.set_reals(r.pose.start, o.pose.as_slice());
        values.set_reals(r.velocity.start, o.velocity.as_slice());
        values.set_reals(r.cable_length.start, o.cable_lengths.as_slice());
        values.set_reals(r.cable_speed.start, o.cable_speeds.as_slice());
        values.set_reals(r.winch_angle.start, o.winch_angles.as_slice());
        values.set_reals(r.winch_speed.start, o.winch_speeds.as_slice());
        values.set_boolean(r.payload_attached, attached);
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
            &layout().0,
            DefaultExperiment { start_time: 0.0, stop_time: trajectory.duration() + 2.0, step_size: 1e-3, tolerance: Some(DEFAULT_TOLERANCE) },
        )
    }

    fn variables() -> VariableTable {
        layout().0.clone()
    }

    fn initialize(values: &Values, start_time: f64) -> Result<Self, ModelError> {
        let mut plant = Plant::new(config_from_values(values)?).map_err(|e| match e {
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
        let (torque, disturbance) = inputs(values);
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

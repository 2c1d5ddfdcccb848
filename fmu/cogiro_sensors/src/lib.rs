//! The CoGiRo sensors FMU: between the plant and the controller, it reads
//! the true pose, pose rate, winch angles and winch speeds and outputs what
//! imperfect sensors would measure (encoder quantisation, seeded noise, a
//! delay of whole communication steps; each off by default, and then the
//! outputs are the inputs bit for bit).
//!
//! This crate only declares the variables and calls
//! [`cogiro::sensors::Sensors`]; the FMI functions come from `fmi2-export`.
#![deny(unsafe_code)]

use std::sync::OnceLock;

use cogiro::preset::{plant_config, sensor_config, CABLES};
use cogiro::sensors::{
    Rounding, SensorConfig, Sensors, Signals, CHANNELS, MAX_DELAY_STEPS, POSE, VELOCITY,
    WINCH_ANGLE, WINCH_SPEED,
};
use cogiro_fmu_common::{dof, model_info, start_winch_angles, PoseQuantity};
use fmi2_export::{
    Access, Causality, CoSimModel, Declaration, DefaultExperiment, Dep, Emit, Interface, Logger,
    ModelError, ModelInfo, StepOutcome, Values, Var, Variability, VariableTable, Written,
};
use serde::{Deserialize, Serialize};

/// The model identifier: the binary is `binaries/linux64/cogiro_sensors.so`.
pub const MODEL_IDENTIFIER: &str = "cogiro_sensors";

/// The sensors' parameters as the interface holds them.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameters {
    /// Encoder counts per drum revolution; 0 = no quantisation.
    pub counts_per_revolution: i32,
    /// 0 = floor to the count below, 1 = nearest count.
    pub quantisation: i32,
    /// Seed of the noise generator (its 32 bits, as an unsigned number).
    pub noise_seed: i32,
    /// Delay in communication steps.
    pub delay_steps: i32,
    /// Noise standard deviation of each channel (units of the channel).
    pub noise: Signals,
}

/// The true signals (the inputs).
#[derive(Clone, Debug, PartialEq)]
pub struct Truth(pub Signals);

/// The parameters for the core's configuration `c`.
pub fn parameters_of(c: &SensorConfig) -> Parameters {
    Parameters {
        counts_per_revolution: i32::try_from(c.counts_per_revolution).unwrap_or(i32::MAX),
        quantisation: match c.rounding {
            Rounding::Floor => 0,
            Rounding::Nearest => 1,
        },
        noise_seed: c.seed as u32 as i32,
        delay_steps: i32::try_from(c.delay_steps).unwrap_or(i32::MAX),
        noise: c.noise_std,
    }
}

/// The name of channel `c`'s noise parameter, as in the interface.
pub fn noise_name(c: usize) -> String {
    match c {
        _ if c < VELOCITY => format!("pose_noise[{}]", c - POSE + 1),
        _ if c < WINCH_ANGLE => format!("velocity_noise[{}]", c - VELOCITY + 1),
        _ if c < WINCH_SPEED => format!("winch_angle_noise[{}]", c - WINCH_ANGLE + 1),
        _ => format!("winch_speed_noise[{}]", c - WINCH_SPEED + 1),
    }
}

/// The core's configuration from the parameters; refuses, by name, what
/// is out of range.
pub fn config_of(p: &Parameters) -> Result<SensorConfig, ModelError> {
    let counts_per_revolution = u32::try_from(p.counts_per_revolution).map_err(|_| {
        ModelError::bad_value(
            "counts_per_revolution",
            p.counts_per_revolution,
            "must be >= 0 (0 = no quantisation)",
        )
    })?;
    let rounding = match p.quantisation {
        0 => Rounding::Floor,
        1 => Rounding::Nearest,
        q => {
            return Err(ModelError::bad_value(
                "quantisation",
                q,
                "must be 0 (floor) or 1 (nearest count)",
            ))
        }
    };
    let delay_steps = usize::try_from(p.delay_steps)
        .ok()
        .filter(|d| *d <= MAX_DELAY_STEPS)
        .ok_or_else(|| {
            ModelError::bad_value(
                "delay_steps",
                p.delay_steps,
                &format!("must be in [0, {MAX_DELAY_STEPS}]"),
            )
        })?;
    Ok(SensorConfig {
        counts_per_revolution,
        rounding,
        noise_std: p.noise,
        seed: u64::from(p.noise_seed as u32),
        delay_steps,
    })
}

/// The sensors' variables, each declared once, in value-reference order: a
/// new variable goes last, so that the others keep their references.
pub fn interface() -> &'static Interface<Parameters, Truth, SensorsFmu> {
    static INTERFACE: OnceLock<Interface<Parameters, Truth, SensorsFmu>> = OnceLock::new();
    INTERFACE.get_or_init(declare)
}

/// The inputs' start values: the plant's start pose, at rest, with the
/// winch angles of the controller's encoder inputs (the same start).
fn start_truth() -> Truth {
    let mut s = [0.0; CHANNELS];
    s[POSE..VELOCITY].copy_from_slice(plant_config().pose_start.as_slice());
    s[WINCH_ANGLE..WINCH_SPEED].copy_from_slice(start_winch_angles().as_slice());
    Truth(s)
}

fn winch(name: &str, causality: Causality, unit: &'static str, what: &str) -> fmi2_export::Vars {
    let variability = match causality {
        Causality::Parameter => Variability::Fixed,
        _ => Variability::Continuous,
    };
    let elements = (1..=CABLES)
        .map(|i| {
            Var::real(&format!("{name}[{i}]"), causality, variability)
                .unit(unit)
                .description(&format!("{what} (winch {i})"))
        })
        .collect();
    fmi2_export::Vars::from_elements(name, elements, 1)
}

fn declare() -> Interface<Parameters, Truth, SensorsFmu> {
    use Causality::*;
    use Variability::*;
    let mut d = Declaration::new(parameters_of(&sensor_config()), start_truth());
    let slice = |a: usize, b: usize| Access::reals(move |t: &mut Truth| &mut t.0[a..b]);
    d.input(
        dof(
            "pose",
            Input,
            Continuous,
            PoseQuantity::Pose,
            "True platform pose",
        ),
        slice(POSE, VELOCITY),
    );
    d.input(
        dof(
            "velocity",
            Input,
            Continuous,
            PoseQuantity::Rate,
            "True pose rate (Euler-angle rates)",
        ),
        slice(VELOCITY, WINCH_ANGLE),
    );
    d.input(
        winch("winch_angle", Input, "rad", "True winch angle q"),
        slice(WINCH_ANGLE, WINCH_SPEED),
    );
    d.input(
        winch("winch_speed", Input, "rad/s", "True winch speed q_dot"),
        slice(WINCH_SPEED, CHANNELS),
    );
    d.parameter(
        Var::integer("counts_per_revolution", Parameter, Fixed)
            .description("Encoder counts per drum revolution; 0 = no quantisation"),
        Access::integer(|p: &mut Parameters| &mut p.counts_per_revolution),
    );
    d.parameter(
        Var::integer("quantisation", Parameter, Fixed).description(
            "Winch angle to a count: 0 = the count below (floor), 1 = the nearest count",
        ),
        Access::integer(|p: &mut Parameters| &mut p.quantisation),
    );
    d.parameter(
        Var::integer("noise_seed", Parameter, Fixed).description(
            "Seed of the noise generator (SplitMix64, Box-Muller): same seed, same noise",
        ),
        Access::integer(|p: &mut Parameters| &mut p.noise_seed),
    );
    d.parameter(
        Var::integer("delay_steps", Parameter, Fixed)
            .description("Delay of every measurement in communication steps"),
        Access::integer(|p: &mut Parameters| &mut p.delay_steps),
    );
    let noise = |a: usize, b: usize| Access::reals(move |p: &mut Parameters| &mut p.noise[a..b]);
    d.parameter(
        dof(
            "pose_noise",
            Parameter,
            Fixed,
            PoseQuantity::Pose,
            "Standard deviation of the pose measurement noise",
        ),
        noise(POSE, VELOCITY),
    );
    d.parameter(
        dof(
            "velocity_noise",
            Parameter,
            Fixed,
            PoseQuantity::Rate,
            "Standard deviation of the pose-rate measurement noise",
        ),
        noise(VELOCITY, WINCH_ANGLE),
    );
    d.parameter(
        winch(
            "winch_angle_noise",
            Parameter,
            "rad",
            "Standard deviation of the winch angle noise, before quantisation",
        ),
        noise(WINCH_ANGLE, WINCH_SPEED),
    );
    d.parameter(
        winch(
            "winch_speed_noise",
            Parameter,
            "rad/s",
            "Standard deviation of the winch speed noise",
        ),
        noise(WINCH_SPEED, CHANNELS),
    );
    // Each element depends on its own input and noise level, the seed and
    // the delay; the winch angles also on the encoder.
    let deps = |input: &'static str, noise: &'static str, quantised: bool| {
        let mut deps = vec![
            Dep::Same(input),
            Dep::Same(noise),
            Dep::All("noise_seed"),
            Dep::All("delay_steps"),
        ];
        if quantised {
            deps.extend(Dep::all(&["counts_per_revolution", "quantisation"]));
        }
        deps
    };
    let out = |a: usize, b: usize| Emit::reals(move |m: &SensorsFmu| &m.output[a..b]);
    d.emitted(
        dof(
            "measured_pose",
            Output,
            Continuous,
            PoseQuantity::Pose,
            "Measured platform pose",
        ),
        out(POSE, VELOCITY),
        &deps("pose", "pose_noise", false),
    );
    d.emitted(
        dof(
            "measured_velocity",
            Output,
            Continuous,
            PoseQuantity::Rate,
            "Measured pose rate",
        ),
        out(VELOCITY, WINCH_ANGLE),
        &deps("velocity", "velocity_noise", false),
    );
    d.emitted(
        winch(
            "measured_winch_angle",
            Output,
            "rad",
            "Measured winch angle",
        ),
        out(WINCH_ANGLE, WINCH_SPEED),
        &deps("winch_angle", "winch_angle_noise", true),
    );
    d.emitted(
        winch(
            "measured_winch_speed",
            Output,
            "rad/s",
            "Measured winch speed",
        ),
        out(WINCH_SPEED, CHANNELS),
        &deps("winch_speed", "winch_speed_noise", false),
    );
    d.finish()
}

/// The sensors FMU's model: the core sensors and the current output.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SensorsFmu {
    sensors: Sensors,
    /// The measurement at the current communication point.
    output: Signals,
}

impl SensorsFmu {
    /// The core sensors (their delay buffer and sample count).
    pub fn sensors(&self) -> &Sensors {
        &self.sensors
    }
}

fn finite(truth: &Truth) -> Result<(), String> {
    match truth.0.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(c) => Err(format!(
            "input channel {c} ({}) = {} is not finite",
            noise_name(c).replace("_noise", ""),
            truth.0[c]
        )),
    }
}

impl CoSimModel for SensorsFmu {
    // do_step changes nothing unless the step succeeds.
    const TRANSACTIONAL_STEP: bool = true;

    fn info() -> ModelInfo {
        model_info(
            MODEL_IDENTIFIER,
            "CoGiRo imperfect sensors",
            "Encoder quantisation, seeded measurement noise and a delay of whole communication steps on the pose, pose rate, winch angles and winch speeds of CoGiRo; every effect off by default",
            interface().table(),
            DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 1e-3, tolerance: None },
        )
    }

    fn variables() -> VariableTable {
        interface().table().clone()
    }

    fn initialize(values: &Values, _start_time: f64) -> Result<Self, ModelError> {
        let config = config_of(&interface().parameters(values))?;
        let sensors = Sensors::new(config, noise_name)
            .map_err(|e| ModelError::bad_value(&e.name, e.value, &e.reason))?;
        Ok(SensorsFmu {
            sensors,
            output: [0.0; CHANNELS],
        })
    }

    fn calculate_outputs(
        &mut self,
        values: &mut Values,
        log: &mut Logger,
    ) -> Result<(), ModelError> {
        let truth = interface().inputs(values);
        if let Err(m) = finite(&truth) {
            log.warning(&format!("{m}: outputs keep their last valid values"));
            return Ok(());
        }
        self.output = self.sensors.output(&truth.0);
        interface().write(Written::Outputs, self, values);
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        _t: f64,
        _h: f64,
        _log: &mut Logger,
    ) -> Result<StepOutcome, ModelError> {
        let truth = interface().inputs(values);
        if let Err(m) = finite(&truth) {
            return Ok(StepOutcome::Discard(m));
        }
        self.sensors.advance(&truth.0);
        Ok(StepOutcome::Ok)
    }
}

fmi2_export::export_fmu!(SensorsFmu);

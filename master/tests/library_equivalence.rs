//! The co-simulation through the two FMUs reproduces the core library's own
//! closed loop (`cogiro::closed_loop::ClosedLoop`, same step, same exchange)
//! bit for bit: every output of both FMUs (each element of every array,
//! Integer and Boolean outputs included) equals the library's value of the
//! same quantity, to the last bit, at every communication point of the run:
//! the FMI layer adds nothing but transport. Full Case B with the tuned gains
//! (each of the plant's three solvers), 20 s of Case A with the paper's
//! gains. Needs `build/fmus/*.fmu`.
//!
//! Exact equality needs an exact replica of the exchange: the reference
//! advances by the step the master passes to `fmi2DoStep`, `t_(k+1) - t_k`
//! with `t_k = k h` (which differs from `h` in the last bits at some steps;
//! advanced by `h` instead, the reference leaves the FMUs from the tenth
//! point on: the terminal sliding mode loop amplifies round-off),
//! and its controller is evaluated at the master's clock (the last point is
//! the stop time, which need not be `k h` to the last bit).

mod common;

use cogiro::closed_loop::{ClosedLoop, Sample};
use cogiro::ode::Tolerance;
use cogiro::preset::{
    cogiro_paper_gains, controller_config, plant_config, solver_from_code, ControllerGains,
};
use cogiro::tension::TensionStatus;
use cogiro_cosim::cogiro::scenario::{self, Case, GainPreset, Scenario};
use cogiro_cosim::{Causality, Preset, System, VarRef};
use nalgebra::Vector6;

/// The preset file's controller gains, on top of Table 6.
fn gains_from_preset(preset: &Preset) -> ControllerGains {
    let mut g = cogiro_paper_gains();
    for e in &preset.entries {
        let v: f64 = e
            .value
            .parse()
            .unwrap_or_else(|_| panic!("{}:{}: not a number: {}", preset.source, e.line, e.value));
        let index = |prefix: &str| -> Option<usize> {
            let rest = e.name.strip_prefix(prefix)?.strip_prefix('[')?;
            Some(rest.strip_suffix(']')?.parse::<usize>().ok()? - 1)
        };
        match e.name.as_str() {
            "beta" => g.beta = v,
            "gamma" => g.gamma = v,
            "rho" => g.rho = v,
            _ => {
                if let Some(i) = index("K1") {
                    g.k1[i] = v;
                } else if let Some(i) = index("K2") {
                    g.k2[i] = v;
                } else if let Some(i) = index("Lambda") {
                    g.lambda[i] = v;
                } else {
                    panic!("{}:{}: unexpected '{}'", preset.source, e.line, e.name);
                }
            }
        }
    }
    g
}

/// Start value of a plant parameter as declared in its modelDescription.
fn plant_start(sys: &System, name: &str) -> f64 {
    let v = sys
        .variables("plant")
        .unwrap()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("plant has no {name}"));
    v.start.as_deref().unwrap().parse().unwrap()
}

/// How the library shows one FMU output at a communication point.
type Reading = Box<dyn Fn(&ClosedLoop, &Sample) -> f64>;

/// The library's value of the FMU output `instance.name`, written from the
/// interface's documentation (README, modelDescription), not from the FMU
/// crates' code. An output this test does not know fails it: a new output
/// must be added here.
fn library_reading(instance: &str, name: &str) -> Reading {
    let (base, index) = match name.split_once('[') {
        Some((base, rest)) => {
            let i: usize = rest.trim_end_matches(']').parse().unwrap();
            (base, i - 1)
        }
        None => (name, 0),
    };
    let i = index;
    let r: Reading = match (instance, base) {
        ("plant", "pose") => Box::new(move |_, s| s.plant.kinematic.pose[i]),
        ("plant", "velocity") => Box::new(move |_, s| s.plant.kinematic.velocity[i]),
        ("plant", "acceleration") => Box::new(move |_, s| s.plant.acceleration[i]),
        ("plant", "tension") => Box::new(move |_, s| s.plant.tensions[i]),
        ("plant", "cable_length") => Box::new(move |_, s| s.plant.kinematic.cable_lengths[i]),
        ("plant", "cable_speed") => Box::new(move |_, s| s.plant.kinematic.cable_speeds[i]),
        ("plant", "winch_angle") => Box::new(move |_, s| s.plant.kinematic.winch_angles[i]),
        ("plant", "winch_speed") => Box::new(move |_, s| s.plant.kinematic.winch_speeds[i]),
        ("plant", "slack_cables") => Box::new(|_, s| f64::from(s.plant.slack_cables)),
        ("plant", "payload_attached") => {
            Box::new(|cl, _| f64::from(u8::from(cl.plant.payload_attached(cl.plant.time()))))
        }
        ("plant", "integrator_steps") => Box::new(|cl, _| cl.plant.statistics().accepted as f64),
        ("plant", "integrator_rejected_steps") => {
            Box::new(|cl, _| cl.plant.statistics().rejected as f64)
        }
        ("plant", "cable_stretch") => Box::new(move |_, s| s.plant.kinematic.cable_stretches[i]),
        ("plant", "unstretched_length") => {
            Box::new(move |_, s| s.plant.kinematic.unstretched_lengths[i])
        }
        ("plant", "cable_sag") => Box::new(move |cl, _| cl.plant.cable_sags()[i]),
        ("controller", "torque") => Box::new(move |_, s| s.control.torque[i]),
        ("controller", "tension_command") => Box::new(move |_, s| s.control.tension_command[i]),
        ("controller", "pose_desired") => Box::new(move |_, s| s.control.desired.position[i]),
        ("controller", "velocity_desired") => Box::new(move |_, s| s.control.desired.velocity[i]),
        ("controller", "tracking_error") => Box::new(move |_, s| s.control.tracking_error[i]),
        ("controller", "sliding_variable") => Box::new(move |_, s| s.control.sliding_variable[i]),
        ("controller", "chi_hat") => Box::new(move |cl, _| cl.controller.chi_hat()[i]),
        // 0 feasible, 1 saturated, 2 singular pose or invalid wrench.
        ("controller", "tension_status") => Box::new(|_, s| match s.control.tension_status {
            TensionStatus::Feasible => 0.0,
            TensionStatus::Saturated => 1.0,
            TensionStatus::Singular | TensionStatus::InvalidInput => 2.0,
        }),
        ("controller", "wrench_residual") => Box::new(|_, s| s.control.wrench_residual),
        // feedback = 0: the control law reads the pose and velocity inputs,
        // the plant's state at the exchange; no forward kinematics runs.
        ("controller", "pose_feedback") => Box::new(move |_, s| s.plant.kinematic.pose[i]),
        ("controller", "velocity_feedback") => Box::new(move |_, s| s.plant.kinematic.velocity[i]),
        ("controller", "forward_kinematics_status")
        | ("controller", "forward_kinematics_residual")
        | ("controller", "forward_kinematics_iterations") => Box::new(|_, _| 0.0),
        _ => panic!("{instance}.{name}: an FMU output this test does not compare yet"),
    };
    r
}

/// Where an output first differed, and by how much at most.
struct Difference {
    name: String,
    first_time: f64,
    points: usize,
    largest: f64,
}

/// Run `case` with `preset` through the FMUs and through `ClosedLoop` and
/// compare every output of both FMUs at every communication point: returns
/// (points, outputs, differences).
fn compare(
    case: Case,
    preset: GainPreset,
    stop: Option<f64>,
    plant_sets: &[(&str, &str)],
) -> (usize, usize, Vec<Difference>) {
    let (plant_fmu, controller_fmu) = common::require_cogiro_fmus();
    let mut s = Scenario::new(case, preset.clone());
    s.plant_fmu = plant_fmu;
    s.controller_fmu = controller_fmu;
    s.fmu_logging = false;
    s.sets = plant_sets
        .iter()
        .map(|(name, value)| (VarRef::new("plant", *name), value.to_string()))
        .collect();
    let mut sys = scenario::build(&s).unwrap();
    // The integrator as the FMU's start values (and the sets above) choose it.
    let set_or_start = |name: &str| -> f64 {
        plant_sets
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v.parse().unwrap())
            .unwrap_or_else(|| plant_start(&sys, name))
    };
    let tolerance = Tolerance {
        relative: set_or_start("tolerance"),
        absolute: set_or_start("absolute_tolerance"),
    };
    let code = set_or_start("solver") as i32;
    let solver = solver_from_code(code, set_or_start("max_step"))
        .unwrap_or_else(|| panic!("unknown solver {code}"));

    // Every output of both FMUs, read at every point (monitored, not kept);
    // only the first and last rows are recorded.
    let mut outputs = Vec::new();
    for instance in ["plant", "controller"] {
        for v in sys.variables(instance).unwrap() {
            if v.causality == Causality::Output {
                outputs.push((instance, v.name.clone()));
            }
        }
    }
    let refs: Vec<VarRef> = outputs.iter().map(|(i, n)| VarRef::new(*i, n)).collect();
    sys.monitor(&refs).unwrap();
    sys.set_record_interval(usize::MAX);
    let readings: Vec<Reading> = outputs.iter().map(|(i, n)| library_reading(i, n)).collect();

    sys.setup_experiment(0.0, None).unwrap();
    sys.initialize().unwrap();
    let duration = sys
        .get("controller", "trajectory_duration")
        .unwrap()
        .as_f64();
    let stop = stop.unwrap_or(duration + 2.0);

    let mut plant = plant_config();
    plant.payload.enabled = case == Case::B;
    for (name, value) in [
        ("payload_attach_time", plant.payload.attach_time),
        ("payload_release_time", plant.payload.release_time),
    ] {
        assert_eq!(sys.get("plant", name).unwrap().as_f64(), value, "{name}");
    }
    plant.tolerance = tolerance;
    plant.solver = solver;
    let mut controller = controller_config();
    controller.gains = gains_from_preset(&Preset::load(preset.path()).unwrap());
    let mut cl = ClosedLoop::new(plant, controller, 0.0).unwrap();

    let h = s.step;
    let mut previous: Option<(f64, Sample)> = None;
    let mut points = 0;
    let mut differences: Vec<Option<Difference>> = outputs.iter().map(|_| None).collect();
    sys.run(stop, h, |sys, _| {
        let t = sys.time();
        if let Some((t_previous, sample)) = &previous {
            // The step the master passed to fmi2DoStep: t_(k+1) - t_k.
            cl.advance(sample, t - t_previous).unwrap();
        }
        let mut sample = cl.sample(h).unwrap();
        if sample.time != t {
            // Only the stop time is not k h to the last bit.
            assert_eq!(t, stop, "the library's clock is {} at t = {t}", sample.time);
            let control = cl
                .controller
                .compute(t, &cl.plant.pose(), &cl.plant.velocity());
            let plant = cl
                .plant
                .outputs(&control.torque, &Vector6::zeros())
                .unwrap();
            sample = Sample {
                time: t,
                control,
                plant,
            };
        }
        let fmu = sys.monitored();
        assert_eq!(fmu.len(), readings.len());
        for (j, (read, &value)) in readings.iter().zip(fmu).enumerate() {
            let library = read(&cl, &sample);
            if library.to_bits() != value.to_bits() {
                let d = differences[j].get_or_insert_with(|| Difference {
                    name: format!("{}.{}", outputs[j].0, outputs[j].1),
                    first_time: t,
                    points: 0,
                    largest: 0.0,
                });
                d.points += 1;
                d.largest = d.largest.max((library - value).abs());
            }
        }
        points += 1;
        previous = Some((t, sample));
        Ok(())
    })
    .unwrap();
    let differences: Vec<Difference> = differences.into_iter().flatten().collect();
    println!(
        "{} {}: {points} points x {} outputs, {} outputs differ somewhere",
        case,
        preset.label(),
        readings.len(),
        differences.len()
    );
    (points, readings.len(), differences)
}

/// Fails naming each output that differs, where first and by how much.
fn assert_bit_identical(what: &str, differences: &[Difference]) {
    let listed: Vec<String> = differences
        .iter()
        .map(|d| {
            format!(
                "{} (from t = {} s, at {} points, up to {:e})",
                d.name, d.first_time, d.points, d.largest
            )
        })
        .collect();
    assert!(
        listed.is_empty(),
        "{what}: {} outputs differ from the library: {}",
        listed.len(),
        listed.join("; ")
    );
}

/// Outputs of the two FMUs, counted from the interface (README): the plant's
/// pose, velocity, acceleration (6 each), tension, cable_length,
/// cable_speed, winch_angle, winch_speed, cable_stretch, unstretched_length,
/// cable_sag (8 each), 4 scalars; the controller's torque, tension_command
/// (8 each), pose_desired, velocity_desired, tracking_error,
/// sliding_variable, pose_feedback, velocity_feedback (6 each), chi_hat (34),
/// 5 scalars.
const OUTPUTS: usize = (3 * 6 + 8 * 8 + 4) + (2 * 8 + 6 * 6 + 34 + 5);

#[test]
fn case_b_tuned_equals_library() {
    let (n, outputs, differences) = compare(Case::B, GainPreset::Tuned, None, &[]);
    assert_eq!(n, 108_310, "t = 0 to 108.309 s at 1 ms");
    assert_eq!(outputs, OUTPUTS);
    assert_bit_identical("Case B tuned", &differences);
}

#[test]
fn case_a_paper_20s_equals_library() {
    let (n, outputs, differences) = compare(Case::A, GainPreset::Paper, Some(20.0), &[]);
    assert_eq!(n, 20_001);
    assert_eq!(outputs, OUTPUTS);
    assert_bit_identical("Case A paper", &differences);
}

#[test]
fn case_b_tuned_dormand_prince_equals_library() {
    // The plant's Dormand-Prince solver chosen through its parameters, at
    // the tolerance of a reference run.
    let sets = [
        ("solver", "1"),
        ("tolerance", "1e-8"),
        ("absolute_tolerance", "1e-9"),
    ];
    let (n, outputs, differences) = compare(Case::B, GainPreset::Tuned, None, &sets);
    assert_eq!(n, 108_310);
    assert_eq!(outputs, OUTPUTS);
    assert_bit_identical("Case B tuned, Dormand-Prince", &differences);
}

#[test]
fn case_b_tuned_fixed_step_solver_equals_library() {
    // The plant's fixed-step solver chosen through its parameters.
    let (n, outputs, differences) = compare(Case::B, GainPreset::Tuned, None, &[("solver", "2")]);
    assert_eq!(n, 108_310);
    assert_eq!(outputs, OUTPUTS);
    assert_bit_identical("Case B tuned, fixed-step RK3", &differences);
}

//! Issue #6, bad parameters: refused with fmi2Error at the latest at
//! fmi2ExitInitializationMode, with a log message naming the variable and
//! the value; nothing half-applied.

use fmu_robustness::*;

use crate::common::*;

/// A composite check (the inertia tensor) shows its smallest eigenvalue,
/// not the entry set: the message must name the variable but not the value.
const NO_VALUE: &str = "<no value>";

/// (variable, value, extra words the message must contain).
type Case = (&'static str, f64, &'static [&'static str]);

pub const PLANT_CASES: &[Case] = &[
    ("chi_p[10]", -1.0, &["mass"]),
    ("chi_p[10]", 0.0, &["mass"]),
    ("chi_p[1]", -10.0, &["positive definite", NO_VALUE]),
    ("chi_p[2]", 1.0e4, &["positive definite", NO_VALUE]),
    ("payload_chi_p[10]", 0.0, &["mass"]),
    ("payload_chi_p[6]", -3.0, &["positive definite", NO_VALUE]),
    ("Ia[1]", 0.0, &[]),
    ("Ia[3]", -1.0, &[]),
    ("Fv[2]", -0.5, &[]),
    ("Fc[8]", -1.0, &[]),
    ("r[1]", 0.0, &[]),
    ("r[5]", -0.1, &[]),
    ("tolerance", 0.0, &[]),
    ("tolerance", 1.5, &[]),
    ("absolute_tolerance", -1e-10, &[]),
    ("max_step", 0.0, &[]),
    ("max_step", -1e-3, &[]),
    ("friction_speed", 0.0, &[]),
    ("pose_start[5]", 1.55, &["singular"]),
    ("pose_start[5]", -1.56, &["singular"]),
    // Non-finite values (refused by fmi2SetReal already).
    ("chi_p[10]", f64::NAN, &[]),
    ("base_point[1,1]", f64::INFINITY, &[]),
    ("g", f64::NAN, &[]),
    ("pose_start[1]", f64::NEG_INFINITY, &[]),
    ("payload_attach_time", f64::NAN, &[]),
];

pub const CONTROLLER_CASES: &[Case] = &[
    ("beta", 0.0, &[]),
    ("beta", -1.0, &[]),
    ("gamma", 1.0, &["(1, 2)"]),
    ("gamma", 2.0, &["(1, 2)"]),
    ("gamma", 0.5, &["(1, 2)"]),
    ("gamma", 3.0, &["(1, 2)"]),
    ("rho", 0.0, &["(0, 1)"]),
    ("rho", 1.0, &["(0, 1)"]),
    ("rho", -0.2, &["(0, 1)"]),
    ("K1[1]", 0.0, &[]),
    ("K2[6]", -1.0, &[]),
    ("Lambda[1]", -1.0, &[]),
    ("t_min", -1.0, &[]),
    ("t_max", 0.0, &["t_min"]),
    ("t_max", -5.0, &["t_min"]),
    ("r[2]", 0.0, &[]),
    ("r[8]", -0.05, &[]),
    ("friction_speed", -1.0, &[]),
    ("max_velocity[1]", 0.0, &[]),
    ("max_acceleration[3]", -1.0, &[]),
    ("trajectory_pose[2,1]", 100.0, &["workspace"]),
    ("trajectory_pose[3,3]", -50.0, &["workspace"]),
    ("trajectory_pose[2,5]", 1.5, &["singular"]),
    // Non-finite values.
    ("gamma", f64::NAN, &[]),
    ("chi_hat_start[1]", f64::INFINITY, &[]),
    ("g", f64::INFINITY, &[]),
    ("trajectory_pose[1,1]", f64::NAN, &[]),
    // The controller's cable model of the stretch compensation.
    ("EA[3]", 0.0, &[]),
    ("EA[8]", -1.0e5, &[]),
    ("EA[1]", f64::NAN, &[]),
];

/// Integer parameters are set with fmi2SetInteger (the values are whole).
pub const SENSORS_CASES: &[Case] = &[
    ("counts_per_revolution", -1.0, &[">= 0"]),
    ("quantisation", 2.0, &["floor", "nearest"]),
    ("quantisation", -1.0, &["floor"]),
    ("delay_steps", -1.0, &["[0, 1000]"]),
    ("delay_steps", 1001.0, &["[0, 1000]"]),
    ("pose_noise[1]", -1e-3, &[">= 0"]),
    ("velocity_noise[6]", -1.0, &[">= 0"]),
    ("winch_angle_noise[3]", -1e-6, &[">= 0"]),
    ("winch_speed_noise[8]", -2.0, &[">= 0"]),
    // Non-finite values.
    ("winch_angle_noise[1]", f64::NAN, &[]),
    ("pose_noise[4]", f64::INFINITY, &[]),
];

/// The list of bad parameters tried (for the report).
pub fn describe(cases: &[Case]) -> String {
    cases
        .iter()
        .map(|(n, v, _)| format!("{n}={v}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Runs every case; returns the failures.
fn check(fmu: &Fmu, cases: &[Case]) -> Vec<String> {
    let b = fmu.binding();
    // Outputs of a good instance right after initialization (reference).
    let outputs: Vec<u32> = fmu
        .vars
        .iter()
        .filter(|v| v.is_output() && v.kind == Kind::Real)
        .map(|v| v.vr)
        .collect();
    let good = RawInstance::ready(fmu, &b).reals(&outputs);
    let mut failures = Vec::new();
    for &(name, value, words) in cases {
        let i = RawInstance::new(fmu, &b);
        assert_eq!(i.setup(0.0), Status::Ok);
        assert_eq!(i.enter_init(), Status::Ok);
        let vr = fmu.vr(name);
        let (setter, set) = match fmu.var(name).kind {
            Kind::Integer => ("fmi2SetInteger", i.set_integers(&[vr], &[value as i32])),
            _ => ("fmi2SetReal", i.set_reals(&[vr], &[value])),
        };
        let (stage, status) = if set == Status::Error {
            (setter, set)
        } else {
            ("fmi2ExitInitializationMode", i.exit_init())
        };
        let msgs = i.messages().join(" | ");
        if status != Status::Error {
            failures.push(format!(
                "{}: {name} = {value} was accepted ({stage} -> {status:?}); log: {msgs}",
                fmu.id
            ));
            continue;
        }
        let mut needles = vec![name.split('[').next().unwrap().to_owned()];
        if !words.contains(&NO_VALUE) {
            needles.push(format!("{value}"));
        }
        needles.extend(
            words
                .iter()
                .filter(|w| **w != NO_VALUE)
                .map(|w| w.to_string()),
        );
        if let Some(missing) = needles.iter().find(|n| !msgs.contains(n.as_str())) {
            failures.push(format!(
                "{}: {name} = {value} refused at {stage}, but the log does not name '{missing}': {msgs}",
                fmu.id
            ));
        }
        // Nothing half-applied: after a reset, a good initialization gives
        // exactly the outputs of a fresh instance.
        assert_eq!(i.reset(), Status::Ok);
        assert_eq!(i.setup(0.0), Status::Ok);
        assert_eq!(i.enter_init(), Status::Ok);
        assert!(i.exit_init().is_success(), "{name}: {:?}", i.messages());
        let after = i.reals(&outputs);
        if after
            .iter()
            .map(|v| v.to_bits())
            .ne(good.iter().map(|v| v.to_bits()))
        {
            failures.push(format!(
                "{}: {name} = {value}: outputs after reset differ from a fresh instance",
                fmu.id
            ));
        }
    }
    failures
}

#[test]
fn bad_plant_parameters_are_refused_with_a_message() {
    let fmu = plant();
    eprintln!(
        "plant bad parameters tried ({}): {}",
        PLANT_CASES.len(),
        describe(PLANT_CASES)
    );
    let f = check(&fmu, PLANT_CASES);
    assert!(f.is_empty(), "{} failure(s):\n{}", f.len(), f.join("\n"));
}

#[test]
fn bad_controller_parameters_are_refused_with_a_message() {
    let fmu = controller();
    eprintln!(
        "controller bad parameters tried ({}): {}",
        CONTROLLER_CASES.len(),
        describe(CONTROLLER_CASES)
    );
    let f = check(&fmu, CONTROLLER_CASES);
    assert!(f.is_empty(), "{} failure(s):\n{}", f.len(), f.join("\n"));
}

#[test]
fn bad_sensors_parameters_are_refused_with_a_message() {
    let fmu = sensors();
    eprintln!(
        "sensors bad parameters tried ({}): {}",
        SENSORS_CASES.len(),
        describe(SENSORS_CASES)
    );
    let f = check(&fmu, SENSORS_CASES);
    assert!(f.is_empty(), "{} failure(s):\n{}", f.len(), f.join("\n"));
}

/// Tunable gains set during the simulation: a bad value (alone or with good
/// ones in the same call) is refused, the old values stay, and the run goes
/// on exactly as if the call had not been made.
#[test]
fn bad_tunable_gains_in_step_complete_are_refused_and_not_half_applied() {
    let fmu = controller();
    let b = fmu.binding();
    let h = 0.01;
    let outputs = fmu.array("torque", 8);
    let run = |bad_sets: bool| -> Vec<u64> {
        let i = RawInstance::ready(&fmu, &b);
        let mut out = Vec::new();
        for k in 0..20 {
            if bad_sets && k == 5 {
                let beta = fmu.vr("beta");
                let gamma = fmu.vr("gamma");
                let rho = fmu.vr("rho");
                let old = i.reals(&[beta, gamma, rho]);
                for (vrs, vals) in [
                    (vec![gamma], vec![2.5]),
                    (vec![rho], vec![1.0]),
                    (vec![beta, gamma], vec![old[0] * 2.0, 0.9]),
                    (vec![fmu.vr("K1[3]"), fmu.vr("K2[3]")], vec![10.0, -1.0]),
                    (vec![fmu.vr("Lambda[10]")], vec![-5.0]),
                ] {
                    let s = i.set_reals(&vrs, &vals);
                    assert_eq!(s, Status::Error, "tunable {vrs:?} = {vals:?} accepted");
                }
                assert_eq!(
                    i.reals(&[beta, gamma, rho]),
                    old,
                    "a refused set changed a gain"
                );
                assert!(i.logged("gamma = 2.5"), "{:?}", i.messages());
            }
            assert!(
                i.do_step(k as f64 * h, h).is_success(),
                "{:?}",
                i.messages()
            );
            out.extend(i.reals(&outputs).iter().map(|v| v.to_bits()));
        }
        out
    };
    assert_eq!(run(false), run(true), "refused sets changed the run");
}

/// The controller's `feedback` choice: only 0 (pose inputs) and 1 (winch
/// encoders) initialize.
#[test]
fn bad_feedback_choices_are_refused_with_a_message() {
    let fmu = controller();
    let b = fmu.binding();
    let feedback = fmu.vr("feedback");
    for choice in [-1, 2, 7] {
        let i = RawInstance::new(&fmu, &b);
        assert_eq!(i.setup(0.0), Status::Ok);
        assert_eq!(i.enter_init(), Status::Ok);
        assert_eq!(i.set_integers(&[feedback], &[choice]), Status::Ok);
        assert_eq!(i.exit_init(), Status::Error, "feedback {choice}");
        let msgs = i.messages().join(" | ");
        for w in ["feedback", &choice.to_string()] {
            assert!(
                msgs.contains(w),
                "feedback {choice}: '{w}' missing in {msgs}"
            );
        }
    }
    for choice in [0, 1] {
        let i = RawInstance::new(&fmu, &b);
        assert_eq!(i.setup(0.0), Status::Ok);
        assert_eq!(i.enter_init(), Status::Ok);
        assert_eq!(i.set_integers(&[feedback], &[choice]), Status::Ok);
        assert_eq!(
            i.exit_init(),
            Status::Ok,
            "feedback {choice}: {:?}",
            i.messages()
        );
    }
}

#[test]
fn bad_solver_choices_are_refused_with_a_message() {
    let fmu = Fmu::plant();
    let b = fmu.binding();
    let (solver, max_step) = (fmu.vr("solver"), fmu.vr("max_step"));
    // (solver, max_step, words of the message)
    let cases: &[(i32, f64, &[&str])] = &[
        (0, 1e-3, &["solver", "0"]),
        (4, 1e-3, &["solver", "4"]),
        // Above RK3's stability limit for Table 3's winches (1.3 ms).
        (2, 5e-3, &["max_step", "0.005", "stability limit"]),
        (2, 1e-9, &["max_step", "1e-6"]),
    ];
    for &(choice, step, words) in cases {
        let i = RawInstance::new(&fmu, &b);
        assert_eq!(i.setup(0.0), Status::Ok);
        assert_eq!(i.enter_init(), Status::Ok);
        assert_eq!(i.set_integers(&[solver], &[choice]), Status::Ok);
        assert_eq!(i.set_reals(&[max_step], &[step]), Status::Ok);
        assert_eq!(
            i.exit_init(),
            Status::Error,
            "solver {choice}, max_step {step}"
        );
        let msgs = i.messages().join(" | ");
        for w in words {
            assert!(
                msgs.contains(w),
                "solver {choice}, max_step {step}: '{w}' missing in {msgs}"
            );
        }
    }
    // And every solver initializes: the fixed-step one inside its limit, and
    // the error-controlled ones with a max_step they do not use.
    for (choice, step) in [(1, 5e-3), (2, 1e-3), (3, 5e-3)] {
        let i = RawInstance::new(&fmu, &b);
        assert_eq!(i.setup(0.0), Status::Ok);
        assert_eq!(i.enter_init(), Status::Ok);
        assert_eq!(i.set_integers(&[solver], &[choice]), Status::Ok);
        assert_eq!(i.set_reals(&[max_step], &[step]), Status::Ok);
        assert!(i.exit_init().is_success(), "{choice}: {:?}", i.messages());
    }
}

//! Issue #6, bad parameters: refused with a log message naming the variable
//! and the value, nothing half-applied. A value outside its validity range on
//! its own (a non-finite Real) is refused by fmi2SetReal with fmi2Discard
//! (FMI 2.0 section 2.1.3): nothing written, the instance stays in
//! initialization mode and initializes with the value it had. The rest is
//! refused by fmi2ExitInitializationMode with fmi2Error (the models check
//! their parameters together): the error state, left by fmi2Reset.

use fmu_robustness::*;

use crate::common::*;

/// (variable, value, extra words the message must contain).
type Case = (&'static str, f64, &'static [&'static str]);

pub const PLANT_CASES: &[Case] = &[
    ("chi_p[10]", -1.0, &["mass"]),
    ("chi_p[10]", 0.0, &["mass"]),
    // A composite check names every entry it involves.
    ("chi_p[1]", -10.0, &["positive definite", "XX = -10, XY = "]),
    (
        "chi_p[2]",
        1.0e4,
        &["positive definite", "XY = 10000, XZ = "],
    ),
    ("payload_chi_p[10]", 0.0, &["mass"]),
    (
        "payload_chi_p[6]",
        -3.0,
        &["positive definite", "ZZ = -3, MX = "],
    ),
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
    ("pose_start[5]", 1.55, &["singular", "|cos theta| < 0.05"]),
    ("pose_start[5]", -1.56, &["singular", "|cos theta| < 0.05"]),
    // Non-finite values (refused by fmi2SetReal already).
    ("chi_p[10]", f64::NAN, &[]),
    ("base_point[1,1]", f64::INFINITY, &[]),
    ("g", f64::NAN, &[]),
    ("pose_start[1]", f64::NEG_INFINITY, &[]),
    ("payload_attach_time", f64::NAN, &[]),
    // Elastic cables: checked whichever cable_model is chosen.
    ("EA[1]", 0.0, &["> 0"]),
    ("EA[4]", -1.0, &["> 0"]),
    ("EA[3]", f64::NAN, &[]),
    ("cable_damping[2]", -1.0, &[">= 0"]),
    ("cable_damping[8]", f64::INFINITY, &[]),
    ("cable_linear_mass[3]", -0.1, &[">= 0"]),
    ("cable_linear_mass[6]", f64::NAN, &[]),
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
    ("t_max", 0.0, &["must be finite and > t_min = 0"]),
    ("t_max", -5.0, &["must be finite and > t_min = 0"]),
    ("r[2]", 0.0, &[]),
    ("r[8]", -0.05, &[]),
    ("friction_speed", -1.0, &[]),
    ("max_velocity[1]", 0.0, &[]),
    ("max_acceleration[3]", -1.0, &[]),
    ("trajectory_pose[2,1]", 100.0, &["workspace", "x in ["]),
    ("trajectory_pose[3,3]", -50.0, &["workspace", "z in [0, "]),
    (
        "trajectory_pose[2,5]",
        1.5,
        &["singular", "|cos theta| = ", " < 0.1"],
    ),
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

/// The control laws' parameters (issue 19), refused whichever law runs.
pub const LAW_CASES: &[Case] = &[
    ("law", 3.0, &["computed torque", "sliding mode"]),
    ("law", -1.0, &["adaptive NTSM"]),
    ("Kp[1]", 0.0, &["> 0"]),
    ("Kd[6]", -1.0, &["> 0"]),
    ("Ki[2]", -1.0, &[">= 0"]),
    // Routh-Hurwitz with the defaults Kd = 90, Kp = 2700 (Kd Kp = 243000).
    ("Ki[3]", 3.0e5, &["Kd Kp", "243000"]),
    ("smc_lambda[2]", 0.0, &["> 0"]),
    ("smc_gain[4]", -1.0, &[">= 0"]),
    ("boundary_layer[5]", 0.0, &["> 0"]),
    ("Kp[4]", f64::NAN, &[]),
    ("boundary_layer[1]", f64::INFINITY, &[]),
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

/// Integer or Boolean parameters set before the cases: (name, value).
type Context = &'static [(&'static str, i32)];

/// Runs every case; returns the failures.
fn check(fmu: &Fmu, cases: &[Case]) -> Vec<String> {
    check_in(fmu, cases, &[])
}

/// Sets the Integer or Boolean parameters `context` (name, value) of `i`.
fn set_context(fmu: &Fmu, i: &RawInstance, context: &[(&str, i32)]) {
    for &(name, v) in context {
        let vr = fmu.vr(name);
        let s = match fmu.var(name).kind {
            Kind::Boolean => i.set_booleans(&[vr], &[v]),
            _ => i.set_integers(&[vr], &[v]),
        };
        assert_eq!(s, Status::Ok, "{name} = {v}");
    }
}

/// [`check`] with the Integer or Boolean parameters `context` set before
/// each case (and again after fmi2Reset): the checks hold in every
/// configuration (elastic or sagging cables, encoder feedback, sensors on).
fn check_in(fmu: &Fmu, cases: &[Case], context: &[(&str, i32)]) -> Vec<String> {
    let b = fmu.binding();
    // Outputs of a good instance right after initialization (reference).
    let outputs: Vec<u32> = fmu
        .vars
        .iter()
        .filter(|v| v.is_output() && v.kind == Kind::Real)
        .map(|v| v.vr)
        .collect();
    let good = {
        let i = RawInstance::new(fmu, &b);
        assert_eq!(i.setup(0.0), Status::Ok);
        assert_eq!(i.enter_init(), Status::Ok);
        set_context(fmu, &i, context);
        assert!(
            i.exit_init().is_success(),
            "{context:?}: {:?}",
            i.messages()
        );
        i.reals(&outputs)
    };
    let mut failures = Vec::new();
    for &(name, value, words) in cases {
        let i = RawInstance::new(fmu, &b);
        assert_eq!(i.setup(0.0), Status::Ok);
        assert_eq!(i.enter_init(), Status::Ok);
        set_context(fmu, &i, context);
        let vr = fmu.vr(name);
        let (setter, set) = match fmu.var(name).kind {
            Kind::Integer => ("fmi2SetInteger", i.set_integers(&[vr], &[value as i32])),
            _ => ("fmi2SetReal", i.set_reals(&[vr], &[value])),
        };
        let (stage, status, refused) = if value.is_finite() {
            ("fmi2ExitInitializationMode", i.exit_init(), Status::Error)
        } else {
            (setter, set, Status::Discard)
        };
        let msgs = i.messages().join(" | ");
        if set != Status::Ok && value.is_finite() {
            failures.push(format!(
                "{}: {name} = {value}: {setter} -> {set:?} (the models check finite values at initialization); log: {msgs}",
                fmu.id
            ));
            continue;
        }
        if status != refused {
            failures.push(format!(
                "{}: {name} = {value}: {stage} -> {status:?}, not {refused:?}; log: {msgs}",
                fmu.id
            ));
            continue;
        }
        let mut needles = vec![name.split('[').next().unwrap().to_owned()];
        needles.push(format!("{value}"));
        needles.extend(words.iter().map(|w| w.to_string()));
        if let Some(missing) = needles.iter().find(|n| !msgs.contains(n.as_str())) {
            failures.push(format!(
                "{}: {name} = {value} refused at {stage}, but the log does not name '{missing}': {msgs}",
                fmu.id
            ));
        }
        // Nothing half-applied: a good initialization gives exactly the
        // outputs of a fresh instance, after a Discard at once (the state
        // was kept), after an Error once fmi2Reset left the error state.
        if status == Status::Error {
            assert!(
                i.set_reals(&[vr], &[1.0]) == Status::Error
                    && i.logged("fmi2SetReal: illegal call sequence (instance is in state Error)"),
                "{name}: the error state refuses a set: {:?}",
                i.messages()
            );
            assert_eq!(i.reset(), Status::Ok);
            assert_eq!(i.setup(0.0), Status::Ok);
            assert_eq!(i.enter_init(), Status::Ok);
            set_context(fmu, &i, context);
        }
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
    let mut f = check(&fmu, CONTROLLER_CASES);
    f.extend(check(&fmu, LAW_CASES));
    assert!(f.is_empty(), "{} failure(s):\n{}", f.len(), f.join("\n"));
}

/// The controller's bad parameters, the NTSM's and the laws', refused the
/// same way when a baseline law runs (issue 19).
#[test]
fn bad_controller_parameters_are_refused_for_every_law() {
    let fmu = controller();
    let mut f = Vec::new();
    for law in 1..=2 {
        f.extend(check_in(&fmu, CONTROLLER_CASES, &[("law", law)]));
        f.extend(check_in(&fmu, LAW_CASES, &[("law", law)]));
    }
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

/// The same cases in the configurations of issue 18: the plant with
/// elastic and with sagging cables, the controller on encoder feedback with
/// stretch compensation, the sensors with quantisation and a delay.
#[test]
fn bad_parameters_are_refused_in_every_configuration() {
    let configurations: [(Fmu, &[Case], Context); 5] = [
        (plant(), PLANT_CASES, &[("cable_model", 1)]),
        (plant(), PLANT_CASES, &[("cable_model", 2)]),
        (
            controller(),
            CONTROLLER_CASES,
            &[("feedback", 1), ("stretch_compensation", 1)],
        ),
        (
            sensors(),
            SENSORS_CASES,
            &[("counts_per_revolution", 262144), ("delay_steps", 3)],
        ),
        (sensors(), SENSORS_CASES, &[("quantisation", 1)]),
    ];
    let mut f = Vec::new();
    for (fmu, cases, context) in &configurations {
        // A case on a context variable itself stands as it is (its value
        // is the one checked).
        let cases: Vec<Case> = cases
            .iter()
            .filter(|c| context.iter().all(|(n, _)| *n != c.0))
            .copied()
            .collect();
        eprintln!(
            "{} with {context:?}: {} bad parameters",
            fmu.id,
            cases.len()
        );
        f.extend(check_in(fmu, &cases, context));
    }
    assert!(f.is_empty(), "{} failure(s):\n{}", f.len(), f.join("\n"));
}

/// Tunable gains set during the simulation: a bad value (alone or with good
/// ones in the same call) is refused with fmi2Discard (outside its validity
/// range, FMI 2.0 section 2.1.3), the old values stay, and the run goes on
/// exactly as if the call had not been made.
#[test]
fn bad_tunable_gains_in_step_complete_are_refused_and_not_half_applied() {
    for law in 0..=2 {
        bad_tunable_gains_are_refused(law);
    }
}

/// The test above with the controller's `law`.
fn bad_tunable_gains_are_refused(law: i32) {
    let fmu = controller();
    let b = fmu.binding();
    let h = 0.01;
    let outputs = fmu.array("torque", 8);
    let run = |bad_sets: bool| -> Vec<u64> {
        let i = RawInstance::new(&fmu, &b);
        assert_eq!(i.setup(0.0), Status::Ok);
        assert_eq!(i.enter_init(), Status::Ok);
        assert_eq!(i.set_integers(&[fmu.vr("law")], &[law]), Status::Ok);
        assert!(i.exit_init().is_success(), "{:?}", i.messages());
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
                    (vec![fmu.vr("Kp[1]"), fmu.vr("Kd[1]")], vec![100.0, -1.0]),
                    (vec![fmu.vr("Ki[2]")], vec![1.0e9]),
                    (
                        vec![fmu.vr("smc_lambda[3]"), fmu.vr("boundary_layer[3]")],
                        vec![5.0, 0.0],
                    ),
                    (vec![fmu.vr("smc_gain[6]")], vec![-2.0]),
                ] {
                    let s = i.set_reals(&vrs, &vals);
                    assert_eq!(s, Status::Discard, "tunable {vrs:?} = {vals:?}");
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
    assert_eq!(
        run(false),
        run(true),
        "law {law}: refused sets changed the run"
    );
}

/// A value that is only wrong with another one: the message names both
/// (the brief of issue 17: `t_max = 5000 is invalid: must be > t_min = 6000`).
#[test]
fn a_refusal_names_every_value_involved() {
    let fmu = controller();
    let b = fmu.binding();
    let i = RawInstance::new(&fmu, &b);
    assert_eq!(i.setup(0.0), Status::Ok);
    assert_eq!(i.enter_init(), Status::Ok);
    assert_eq!(fmu.start("t_max"), 5000.0, "Table 3's t_max");
    assert_eq!(i.set_reals(&[fmu.vr("t_min")], &[6000.0]), Status::Ok);
    assert_eq!(i.exit_init(), Status::Error);
    assert!(
        i.logged("fmi2ExitInitializationMode: t_max = 5000 is invalid: must be finite and > t_min = 6000"),
        "{:?}",
        i.messages()
    );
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
        // Above RK3's stability limit for Table 3's winches (1.3 ms), named
        // with the values it comes from (all eight winches alike: the first).
        (
            2,
            5e-3,
            &[
                "max_step = 0.005 s",
                "stability limit",
                "of winch 1: Ia[1] = 0.0311, Fc[1] = 3, Fv[1] = 0.02, friction_speed = ",
            ],
        ),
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

#[test]
fn bad_cable_models_are_refused_and_the_elastic_one_steps() {
    let fmu = Fmu::plant();
    let b = fmu.binding();
    let cable_model = fmu.vr("cable_model");
    for choice in [-1, 3] {
        let i = RawInstance::new(&fmu, &b);
        assert_eq!(i.setup(0.0), Status::Ok);
        assert_eq!(i.enter_init(), Status::Ok);
        assert_eq!(i.set_integers(&[cable_model], &[choice]), Status::Ok);
        assert_eq!(i.exit_init(), Status::Error, "cable_model {choice}");
        let msgs = i.messages().join(" | ");
        assert!(
            msgs.contains("cable_model") && msgs.contains(&choice.to_string()),
            "cable_model {choice}: {msgs}"
        );
    }
    // Elastic and sagging cables step, pre-stretched (and sagging under
    // their weight). At the torque inputs' start values (the holding
    // torques of massless cables) the elastic platform stays put; the
    // sagging one moves off, as those torques do not hold the cables'
    // weight (docs/model.md section 12), so it is not held to that.
    for choice in [1, 2] {
        let i = RawInstance::new(&fmu, &b);
        assert_eq!(i.setup(0.0), Status::Ok);
        assert_eq!(i.enter_init(), Status::Ok);
        assert_eq!(i.set_integers(&[cable_model], &[choice]), Status::Ok);
        assert!(i.exit_init().is_success(), "{:?}", i.messages());
        let pose: Vec<u32> = (1..=6).map(|k| fmu.vr(&format!("pose[{k}]"))).collect();
        let before = i.reals(&pose);
        for k in 0..100 {
            assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), Status::Ok);
        }
        let after = i.reals(&pose);
        for (a, b) in after.iter().zip(&before) {
            assert!(
                choice == 2 || (a - b).abs() < 1e-6,
                "{choice}: {before:?} -> {after:?}"
            );
        }
        let stretch = i.reals(&[fmu.vr("cable_stretch[1]")])[0];
        assert!(stretch > 0.0, "{choice}: pre-stretched: {stretch}");
        let sag = i.reals(&[fmu.vr("cable_sag[1]")])[0];
        assert_eq!(sag > 0.0, choice == 2, "cable_model {choice}: sag {sag}");
    }
}

//! The FFI layer driven as an importer drives it.

mod common;

use std::ptr;

use common::faulty::{self, Faulty};
use common::oscillator::{self, Oscillator};
use common::*;
use fmi2_export::ffi;
use fmi2_export::types::*;

fn faulty_ready() -> Fmu<Faulty> {
    Fmu::<Faulty>::ready(0.0)
}

// ------------------------------------------------------------------ instantiate

#[test]
fn instantiate_refuses_wrong_guid_and_type() {
    let (c, log) = instantiate::<Oscillator>("osc", fmi2CoSimulation, "{wrong}", true);
    assert!(c.is_null());
    let r = log.records();
    assert!(
        r.iter()
            .any(|r| r.message.contains("GUID {wrong} does not match") && r.status == 3),
        "{r:?}"
    );
    assert_eq!(r[0].instance, "osc");

    let (c, log) = instantiate::<Oscillator>("osc", fmi2ModelExchange, oscillator::GUID, true);
    assert!(c.is_null());
    assert!(
        log.contains("co-simulation") || log.contains("fmi2CoSimulation"),
        "{:?}",
        log.records()
    );

    let (c, log) = instantiate::<Oscillator>("osc", 7, oscillator::GUID, false);
    assert!(c.is_null());
    assert!(
        log.contains("fmuType 7"),
        "errors are logged even with loggingOn=false"
    );

    // SAFETY: a NULL callbacks pointer must be refused without a crash.
    let c = unsafe {
        ffi::instantiate::<Oscillator>(
            c"x".as_ptr(),
            fmi2CoSimulation,
            c"g".as_ptr(),
            ptr::null(),
            ptr::null(),
            0,
            0,
        )
    };
    assert!(c.is_null());
}

/// The code of this test is linked into its executable, portable: the
/// message names the executable and why the x86-64-v3 build does not run
/// (there is none next to it). The real FMUs are tested in fmu/robustness.
#[cfg(all(target_os = "linux", target_arch = "x86_64"))]
#[test]
fn instantiate_logs_which_build_runs_with_logging_on_only() {
    let quiet = Fmu::<Oscillator>::new(false);
    assert!(quiet.messages().is_empty(), "{:?}", quiet.messages());

    let f = Fmu::<Oscillator>::new(true);
    let exe = std::env::current_exe().unwrap();
    let running = format!("running the portable x86-64 build ({}): ", exe.display());
    use std::arch::is_x86_feature_detected as has;
    let v3 = has!("avx2") && has!("bmi1") && has!("bmi2") && has!("fma") && has!("f16c");
    let v3 = v3 && has!("lzcnt") && has!("movbe") && has!("xsave") && has!("sse4.2");
    let why = if std::env::var_os("FMI2_EXPORT_CPU_DISPATCH").is_some_and(|v| v == "0") {
        "disabled by FMI2_EXPORT_CPU_DISPATCH=0"
    } else if !v3 {
        "CPU lacks "
    } else {
        "no x86-64-v3 build next to this binary"
    };
    let records = f.log.records();
    assert_eq!(records.len(), 1, "{records:?}");
    assert!(
        records[0].message.starts_with(&format!("{running}{why}")),
        "{records:?}"
    );
    assert_eq!(
        (records[0].status, records[0].category.as_str()),
        (0, "logAll")
    );
}

#[test]
fn version_and_platform() {
    // SAFETY: static NUL-terminated strings.
    unsafe {
        assert_eq!(
            std::ffi::CStr::from_ptr(ffi::get_version())
                .to_str()
                .unwrap(),
            "2.0"
        );
        assert_eq!(
            std::ffi::CStr::from_ptr(ffi::get_types_platform())
                .to_str()
                .unwrap(),
            "default"
        );
    }
}

#[test]
fn null_component_is_an_error_not_a_crash() {
    let c = ptr::null_mut();
    // SAFETY: NULL is checked before anything else.
    unsafe {
        assert_eq!(ffi::do_step::<Oscillator>(c, 0.0, 1.0, 0), fmi2Error);
        assert_eq!(ffi::reset::<Oscillator>(c), fmi2Error);
        assert_eq!(
            ffi::model_exchange_only::<Oscillator>(c, "fmi2SetTime"),
            fmi2Error
        );
        ffi::free_instance::<Oscillator>(c);
    }
}

// ------------------------------------------------------------------ simulation

#[test]
fn oscillator_free_response_matches_analytic_solution() {
    let f = Fmu::<Oscillator>::new(false);
    let r = &oscillator::layout().1;
    assert_eq!(f.set_real(&[r.d], &[0.0]), fmi2OK);
    assert_eq!(f.setup(0.0), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    // Provisional values in initialization mode.
    assert_eq!(f.real(r.x), 1.0);
    assert_eq!(f.real(r.omega0), 2.0);
    assert_eq!(f.exit_init(), fmi2OK);
    let h = 0.01;
    let mut t = 0.0;
    for i in 0..100 {
        assert_eq!(f.do_step(t, h), fmi2OK);
        t = f64::from(i + 1) * h;
    }
    let x = f.real(r.x);
    assert!((x - (2.0 * t).cos()).abs() < 1e-9, "x = {x}");
    // Direct feedthrough: a = (F - k x) / m, computed lazily after a set.
    assert_eq!(f.set_real(&[r.f], &[3.0]), fmi2OK);
    let a = f.real(r.a);
    assert!((a - (3.0 - 4.0 * x)).abs() < 1e-12);
    // Tunable k in stepComplete.
    assert_eq!(f.set_real(&[r.k], &[9.0]), fmi2OK);
    assert_eq!(f.real(r.omega0), 3.0);
    assert_eq!(f.terminate(), fmi2OK);
    assert_eq!(f.real(r.omega0), 3.0, "gets are legal after terminate");
}

#[test]
fn do_step_checks_time_and_step_size() {
    // Each refused argument is an fmi2Error, after which "the simulation
    // cannot be continued with this FMU instance" (FMI 2.0 section 2.1.3):
    // the instance is in the error state, where fmi2DoStep is illegal.
    for (t, h, message) in [
        (
            0.0,
            0.1,
            "currentCommunicationPoint 0 is not the time of the FMU 1",
        ),
        (
            1.0,
            0.0,
            "communicationStepSize 0 must be positive and finite",
        ),
        (
            1.0,
            -0.1,
            "communicationStepSize -0.1 must be positive and finite",
        ),
        (
            1.0,
            f64::NAN,
            "communicationStepSize NaN must be positive and finite",
        ),
        (
            1.0,
            f64::INFINITY,
            "communicationStepSize inf must be positive and finite",
        ),
    ] {
        let f = Fmu::<Oscillator>::ready(1.0);
        assert_eq!(f.do_step(t, h), fmi2Error);
        assert!(f.logged(message), "{:?}", f.messages());
        assert_eq!(f.state(), ModelState::Error);
        assert_eq!(f.do_step(1.0, 0.1), fmi2Error, "no step after fmi2Error");
        assert!(f.logged("fmi2DoStep: illegal call sequence (instance is in state Error)"));
    }
    // Accumulated rounding passes.
    let f = Fmu::<Oscillator>::ready(1.0);
    let mut t = 1.0;
    for _ in 0..10 {
        assert_eq!(f.do_step(t, 0.1), fmi2OK);
        t += 0.1;
    }
    assert_eq!(
        f.real_status(fmi2LastSuccessfulTime),
        (fmi2OK, t),
        "the master's own time"
    );
}

#[test]
fn variable_step_size() {
    let f = Fmu::<Oscillator>::ready(0.0);
    let mut t = 0.0;
    for h in [0.001, 0.5, 0.0001, 0.25] {
        assert_eq!(f.do_step(t, h), fmi2OK);
        t += h;
    }
}

// ------------------------------------------------------------------ get / set rules

#[test]
fn set_rules_follow_causality_variability_and_state() {
    let r = faulty::vrs();
    let f = Fmu::<Faulty>::new(true);
    // instantiated: parameters (exact) and inputs yes, calculated no.
    assert_eq!(f.set_real(&[r.gain], &[3.0]), fmi2OK);
    assert_eq!(f.set_real(&[r.u], &[1.0]), fmi2OK);
    // u and gain are consecutive Reals: one array for the layer.
    assert_eq!(r.gain, r.u + 1);
    assert_eq!(f.set_real(&[r.u, r.gain], &[1.0, 3.0]), fmi2OK);
    // Each refusal is an fmi2Error (error state); an FMU state saved before
    // brings the instance back (FMI 2.0 section 2.1.3).
    let (_, mut saved) = f.get_state();
    assert_eq!(f.set_real(&[r.twice], &[1.0]), fmi2Error);
    assert!(f.logged("variable 'twice' (vr 7)"), "{:?}", f.messages());
    assert_eq!(f.state(), ModelState::Error);
    assert_eq!(f.set_state(saved), fmi2OK);
    assert_eq!(f.state(), ModelState::Instantiated);
    assert_eq!(f.set_real(&[r.y], &[1.0]), fmi2Error);
    assert!(f.logged("variable 'y'"));
    assert_eq!(f.set_state(saved), fmi2OK);
    assert_eq!(f.setup(0.0), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert_eq!(f.set_real(&[r.gain], &[2.0]), fmi2OK);
    assert_eq!(f.exit_init(), fmi2OK);
    assert_eq!(f.get_real(&[r.u, r.gain]), (fmi2OK, vec![1.0, 2.0]));
    // stepComplete: inputs and tunable parameters only.
    assert_eq!(f.get_fmu_state_into(&mut saved), fmi2OK);
    f.log.clear();
    assert_eq!(
        f.set_real(&[r.gain], &[1.0]),
        fmi2Error,
        "fixed parameter after init"
    );
    assert!(
        f.logged("variable 'gain' (vr 1) (causality parameter, variability fixed) cannot be set")
    );
    assert_eq!(f.set_state(saved), fmi2OK);
    assert_eq!(f.set_real(&[r.y], &[1.0]), fmi2Error, "output");
    assert_eq!(f.set_state(saved), fmi2OK);
    assert_eq!(f.set_integer(&[r.mode], &[0]), fmi2OK, "tunable");
    assert_eq!(f.set_boolean(&[r.flag], &[1]), fmi2OK, "tunable boolean");
    assert_eq!(f.get_boolean(&[r.flag]), (fmi2OK, vec![1]));
    assert_eq!(f.set_real(&[r.u], &[2.5]), fmi2OK);
    assert_eq!(f.real(r.y), 5.0, "lazy recalculation after an input set");
    assert_eq!(f.get_fmu_state_into(&mut saved), fmi2OK);
    // A call with one bad element changes nothing (read in the error
    // state, where gets are legal for debugging).
    assert_eq!(f.set_real(&[r.u, r.y], &[7.0, 0.0]), fmi2Error);
    assert_eq!(f.real(r.u), 2.5);
    assert_eq!(f.set_state(saved), fmi2OK);
    // Also when the elements are one array and only the last is refused.
    f.log.clear();
    assert_eq!(f.set_real(&[r.u, r.gain], &[7.0, 1.0]), fmi2Error);
    assert!(
        f.logged("variable 'gain' (vr 1) (causality parameter, variability fixed) cannot be set")
    );
    assert_eq!(f.real(r.u), 2.5);
    assert_eq!(f.set_state(saved), fmi2OK);
    // A non-finite value is outside the validity range of a Real: fmi2Discard
    // (FMI 2.0 section 2.1.3), nothing written, the state kept.
    assert_eq!(f.set_real(&[r.u, r.u], &[7.0, f64::INFINITY]), fmi2Discard);
    assert_eq!(f.real(r.u), 2.5);
    assert_eq!(f.set_real(&[r.u], &[f64::NAN]), fmi2Discard);
    assert!(f.logged("fmi2SetReal: variable 'u' (vr 0): value NaN refused: not a finite number"));
    assert_eq!(f.state(), ModelState::StepComplete);
    assert_eq!(f.real(r.u), 2.5);
    assert_eq!(f.do_step(0.0, 0.1), fmi2OK, "the instance steps on");
    assert_eq!(f.free_state(&mut saved), fmi2OK);
}

#[test]
fn a_refused_value_is_logged_as_discard_only_with_logging_on() {
    // fmi2Discard messages are for debug mode only (FMI 2.0 section 2.1.3).
    let r = faulty::vrs();
    for on in [false, true] {
        let f = Fmu::<Faulty>::new(on);
        f.log.clear();
        assert_eq!(f.set_real(&[r.u], &[f64::NAN]), fmi2Discard);
        let rec = f.log.records();
        assert_eq!(rec.len(), usize::from(on), "{rec:?}");
        if on {
            assert_eq!(
                (rec[0].status, rec[0].category.as_str()),
                (2, "logStatusDiscard")
            );
        }
        assert_eq!(f.state(), ModelState::Instantiated);
    }
}

#[test]
fn unknown_vr_wrong_type_and_strings() {
    let r = faulty::vrs();
    // Each refusal on a fresh stepComplete instance: fmi2Error, the message,
    // the error state.
    type Call = fn(&Fmu<Faulty>, &faulty::Vrs) -> fmi2Status;
    let cases: [(Call, &str); 9] = [
        (
            |f, _| f.get_real(&[999]).0,
            "fmi2GetReal: unknown value reference 999",
        ),
        (
            |f, _| f.set_real(&[999], &[0.0]),
            "fmi2SetReal: unknown value reference 999",
        ),
        (
            |f, r| f.get_integer(&[r.u]).0,
            "fmi2GetInteger: variable 'u' (vr 0) is Real, not Integer",
        ),
        (|f, r| f.get_real(&[r.count]).0, "is Integer, not Real"),
        (|f, r| f.get_boolean(&[r.mode]).0, "is Integer, not Boolean"),
        (
            |f, r| f.set_integer(&[r.flag], &[1]),
            "is Boolean, not Integer",
        ),
        (
            |f, r| f.get_string(&[r.u]),
            "fmi2GetString: variable 'u' (vr 0) is Real, not String",
        ),
        (
            |f, _| f.get_string(&[42]),
            "fmi2GetString: unknown value reference 42",
        ),
        (
            |f, _| f.set_string(&[42]),
            "fmi2SetString: unknown value reference 42",
        ),
    ];
    for (call, message) in cases {
        let f = faulty_ready();
        assert_eq!(call(&f, r), fmi2Error, "{message}");
        assert!(f.logged(message), "{message}: {:?}", f.messages());
        assert_eq!(f.state(), ModelState::Error, "{message}");
    }
    let f = faulty_ready();
    assert_eq!(f.get_string(&[]), fmi2OK);
    assert_eq!(f.get_integer(&[r.count, r.mode]), (fmi2OK, vec![0, 0]));
    assert_eq!(f.state(), ModelState::StepComplete);
}

#[test]
fn null_arrays_are_refused() {
    // SAFETY (every call): the NULL arrays are what is being tested; the
    // other arguments are valid.
    type Call = unsafe fn(fmi2Component) -> fmi2Status;
    let cases: [(Call, &str); 6] = [
        (
            |c| unsafe { ffi::get_real::<Faulty>(c, ptr::null(), 1, &mut 0.0) },
            "fmi2GetReal: argument vr[] is NULL",
        ),
        (
            |c| unsafe { ffi::get_real::<Faulty>(c, [0u32].as_ptr(), 1, ptr::null_mut()) },
            "fmi2GetReal: argument value[] is NULL",
        ),
        (
            |c| unsafe { ffi::get_fmu_state::<Faulty>(c, ptr::null_mut()) },
            "fmi2GetFMUstate: argument FMUstate is NULL",
        ),
        (
            |c| unsafe { ffi::set_fmu_state::<Faulty>(c, ptr::null_mut()) },
            "fmi2SetFMUstate: argument FMUstate is NULL",
        ),
        (
            |c| unsafe {
                ffi::get_real_status::<Faulty>(c, fmi2LastSuccessfulTime, ptr::null_mut())
            },
            "fmi2GetRealStatus: argument value is NULL",
        ),
        (
            |c| unsafe { ffi::set_debug_logging::<Faulty>(c, 1, 2, ptr::null()) },
            "fmi2SetDebugLogging: argument categories[] is NULL",
        ),
    ];
    for (call, message) in cases {
        let f = faulty_ready();
        // SAFETY: see above; `f.c` is a live instance.
        assert_eq!(unsafe { call(f.c) }, fmi2Error, "{message}");
        assert!(f.logged(message), "{message}: {:?}", f.messages());
        assert_eq!(f.state(), ModelState::Error, "{message}");
    }
    let f = faulty_ready();
    // SAFETY: nvr = 0: the arrays are not read.
    let st = unsafe { ffi::set_real::<Faulty>(f.c, ptr::null(), 0, ptr::null()) };
    assert_eq!(st, fmi2OK, "nvr = 0");
    assert_eq!(f.state(), ModelState::StepComplete);
}

// ------------------------------------------------------------------ failures

#[test]
fn nan_output_is_refused() {
    let r = faulty::vrs();
    let f = faulty_ready();
    assert_eq!(f.set_integer(&[r.mode], &[5]), fmi2OK);
    assert_eq!(f.get_real(&[r.y]).0, fmi2Error);
    assert!(f.logged("fmi2GetReal: variable 'y' (vr 5) is NaN, not a finite number"));
    assert_eq!(f.state(), ModelState::Error);
    // The gets that follow, legal in the error state (for debugging):
    // not even the finite values before the NaN reach the buffer.
    assert_eq!(
        f.get_real(&[r.z, r.y]),
        (fmi2Error, vec![-12345.0; 2]),
        "a refused get leaves the buffer as it was"
    );
    // The same for one array (y and z are consecutive Reals).
    assert_eq!(r.z, r.y + 1);
    f.log.clear();
    assert_eq!(f.get_real(&[r.y, r.z]), (fmi2Error, vec![-12345.0; 2]));
    assert!(f.logged("fmi2GetReal: variable 'y' (vr 5) is NaN, not a finite number"));
    // A list longer than the layer's gather buffer (64) takes another path:
    // the same answers, the NaN last.
    let mut long = [r.z, r.u].repeat(40);
    assert_eq!(
        f.get_real(&long).0,
        fmi2OK,
        "80 finite values, none consecutive"
    );
    assert_eq!(f.get_real(&long).1, [0.0, f.real(r.u)].repeat(40));
    long.push(r.y);
    f.log.clear();
    assert_eq!(f.get_real(&long), (fmi2Error, vec![-12345.0; 81]));
    assert!(f.logged("fmi2GetReal: variable 'y' (vr 5) is NaN, not a finite number"));
    long.truncate(40);
    long.push(r.y);
    assert_eq!(f.get_real(&long), (fmi2Error, vec![-12345.0; 41]));
    // A bad value reference is what a get with both problems reports.
    assert_eq!(f.get_real(&[r.y, 999]).0, fmi2Error);
    assert!(f.logged("fmi2GetReal: unknown value reference 999"));
    assert_eq!(
        f.get_real(&[r.z]),
        (fmi2OK, vec![0.0]),
        "finite outputs still readable"
    );
}

#[test]
fn panics_become_errors() {
    let r = faulty::vrs();
    let f = faulty_ready();
    assert_eq!(f.set_integer(&[r.mode], &[4]), fmi2OK);
    assert_eq!(f.do_step(0.0, 0.1), fmi2Error);
    assert!(f.logged("fmi2DoStep: internal error (panic): do_step panics on purpose"));
    assert_eq!(
        f.do_step(0.0, 0.1),
        fmi2Error,
        "the instance is in the error state"
    );
    assert!(f.logged("fmi2DoStep: illegal call sequence"));
    assert_eq!(f.reset(), fmi2OK, "reset is legal in the error state");

    let g = faulty_ready();
    assert_eq!(g.set_integer(&[r.mode], &[6]), fmi2OK);
    assert_eq!(g.get_real(&[r.y]).0, fmi2Error);
    assert!(g.logged("fmi2GetReal: internal error (panic): calculate_outputs panics on purpose"));
}

#[test]
fn discard_restores_state_and_answers_status() {
    let r = faulty::vrs();
    let f = faulty_ready();
    assert_eq!(f.set_real(&[r.u], &[1.0]), fmi2OK);
    assert_eq!(f.do_step(0.0, 0.5), fmi2OK);
    let before = f.snapshot();
    let (_, z) = f.get_real(&[r.z]);
    assert_eq!(f.set_integer(&[r.mode], &[1]), fmi2OK);
    let (st, mut saved) = f.get_state();
    assert_eq!(st, fmi2OK);
    assert_eq!(f.do_step(0.5, 0.5), fmi2Discard);
    assert!(f.logged("fmi2DoStep: step from t = 0.5 by h = 0.5 discarded: mode 1 discards"));
    assert_eq!(
        f.get_real(&[r.z]),
        (fmi2OK, z),
        "outputs keep their last valid values"
    );
    assert_eq!(f.get_integer(&[r.count]), (fmi2OK, vec![1]));
    assert_eq!(f.real_status(fmi2LastSuccessfulTime), (fmi2OK, 0.5));
    assert_eq!(f.boolean_status(fmi2Terminated), (fmi2OK, fmi2False));
    assert_eq!(f.do_step(0.5, 0.5), fmi2Error, "stepFailed: doStep illegal");
    // Back to the saved state: stepComplete again, and the step works with mode 0.
    assert_eq!(f.set_state(saved), fmi2OK);
    assert_eq!(f.set_integer(&[r.mode], &[0]), fmi2OK);
    assert_eq!(f.do_step(0.5, 0.5), fmi2OK);
    assert_eq!(f.get_integer(&[r.count]), (fmi2OK, vec![2]));
    assert_ne!(f.snapshot(), before);
    assert_eq!(f.free_state(&mut saved), fmi2OK);
    assert!(saved.is_null());
}

#[test]
fn error_and_fatal_from_the_model() {
    let r = faulty::vrs();
    let f = faulty_ready();
    assert_eq!(f.set_integer(&[r.mode], &[2]), fmi2OK);
    assert_eq!(f.do_step(0.0, 0.1), fmi2Error);
    assert!(f.logged("fmi2DoStep: mode 2 fails"));
    assert_eq!(
        f.get_integer(&[r.count]),
        (fmi2OK, vec![0]),
        "gets legal in error"
    );

    let g = faulty_ready();
    assert_eq!(g.set_integer(&[r.mode], &[3]), fmi2OK);
    assert_eq!(g.do_step(0.0, 0.1), fmi2Fatal);
    let rec = g.log.records();
    assert!(rec.iter().any(|x| x.status == 4
        && x.category == "logStatusFatal"
        && x.message.contains("mode 3 is fatal")));
    assert_eq!(g.reset(), fmi2Error, "nothing is legal after fatal");
    assert_eq!(g.get_integer(&[r.count]).0, fmi2Error);
}

#[test]
fn refused_tunable_is_rolled_back() {
    // A tunable value the model refuses is outside its validity range:
    // fmi2Discard (FMI 2.0 section 2.1.3), the old value kept, the state too.
    let r = faulty::vrs();
    let f = faulty_ready();
    assert_eq!(f.set_integer(&[r.mode], &[-1]), fmi2Discard);
    assert!(f.logged("fmi2SetInteger: tunable parameter refused: mode = -1: must be >= 0"));
    assert_eq!(f.state(), ModelState::StepComplete);
    assert_eq!(f.get_integer(&[r.mode]), (fmi2OK, vec![0]));
    assert_eq!(f.do_step(0.0, 0.1), fmi2OK, "the instance is still usable");
}

#[test]
fn failed_initialization_enters_error_and_reset_recovers() {
    let r = faulty::vrs();
    let f = Fmu::<Faulty>::new(true);
    assert_eq!(f.setup(0.0), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    // The value is stored (the model checks its parameters together, at
    // initialization); a get in initialization mode, which initializes a
    // provisional model, reports the refusal: fmi2Error, the error state.
    assert_eq!(f.set_real(&[r.gain], &[-1.0]), fmi2OK);
    assert_eq!(f.get_real(&[r.y]).0, fmi2Error);
    assert!(f.logged("cannot compute values in initialization mode: gain = -1: must be >= 0"));
    assert_eq!(f.state(), ModelState::Error);
    assert_eq!(f.exit_init(), fmi2Error);
    assert!(f.logged("fmi2ExitInitializationMode: illegal call sequence"));
    assert_eq!(f.reset(), fmi2OK);
    assert_eq!(f.state(), ModelState::Instantiated);
    // Without the get, fmi2ExitInitializationMode refuses it.
    assert_eq!(f.setup(0.0), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert_eq!(f.set_real(&[r.gain], &[-1.0]), fmi2OK);
    assert_eq!(f.exit_init(), fmi2Error);
    assert!(f.logged("fmi2ExitInitializationMode: gain = -1: must be >= 0"));
    assert_eq!(f.state(), ModelState::Error);
    assert_eq!(f.do_step(0.0, 0.1), fmi2Error);
    assert!(f.logged("illegal call sequence (instance is in state Error)"));
    assert_eq!(f.reset(), fmi2OK);
    assert_eq!(
        f.get_real(&[r.gain]).0,
        fmi2Error,
        "instantiated: get illegal"
    );
    assert_eq!(f.reset(), fmi2OK);
    assert_eq!(f.setup(0.0), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert_eq!(f.real(r.gain), 2.0, "reset restored the start value");
    assert_eq!(f.real(r.twice), 4.0);
    assert_eq!(f.exit_init(), fmi2OK);
}

// ------------------------------------------------------------------ FMU state

#[test]
fn fmu_state_round_trip_is_bit_exact() {
    let r = &oscillator::layout().1;
    let f = Fmu::<Oscillator>::ready(0.0);
    assert_eq!(f.set_real(&[r.f], &[0.1234567890123]), fmi2OK);
    let mut t = 0.0;
    for _ in 0..37 {
        assert_eq!(f.do_step(t, 0.013), fmi2OK);
        t += 0.013;
    }
    let all: Vec<u32> = (0..9).collect();
    let (_, at_save) = f.get_real(&all);
    let (_, t_at_save) = f.real_status(fmi2LastSuccessfulTime);
    let (st, mut s) = f.get_state();
    assert_eq!(st, fmi2OK);
    let (st, bytes) = f.serialize(s);
    assert_eq!(st, fmi2OK);
    assert_eq!(&bytes[..8], fmi2_export::FMU_STATE_MAGIC);
    // Too small a buffer is refused.
    let mut small = vec![0u8; bytes.len() - 1];
    // SAFETY: `small` has the stated length.
    let st = unsafe {
        ffi::serialize_fmu_state::<Oscillator>(
            f.c,
            s,
            small.as_mut_ptr() as *mut fmi2Byte,
            small.len(),
        )
    };
    assert_eq!(st, fmi2Error);
    // An fmi2Error: the error state, left by restoring the saved state.
    assert_eq!(f.state(), ModelState::Error);
    assert_eq!(f.set_state(s), fmi2OK);

    for _ in 0..20 {
        assert_eq!(f.do_step(t, 0.013), fmi2OK);
        t += 0.013;
    }
    // Restore from the deserialized copy, in another instance too.
    let g = Fmu::<Oscillator>::new(false);
    for target in [&f, &g] {
        let (st, mut d) = target.deserialize(&bytes);
        assert_eq!(st, fmi2OK, "{:?}", target.messages());
        assert_eq!(target.set_state(d), fmi2OK);
        let (_, now) = target.get_real(&all);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&now), bits(&at_save));
        assert_eq!(
            target.snapshot(),
            bytes,
            "serializing the restored state gives the same bytes"
        );
        assert_eq!(target.free_state(&mut d), fmi2OK);
    }
    // The time travels with the state.
    assert_eq!(
        g.real_status(fmi2LastSuccessfulTime).1.to_bits(),
        t_at_save.to_bits()
    );
    assert_eq!(f.free_state(&mut s), fmi2OK);
}

#[test]
fn get_fmu_state_reuses_a_given_state() {
    let f = Fmu::<Oscillator>::ready(0.0);
    let (_, mut s) = f.get_state();
    assert_eq!(f.do_step(0.0, 0.1), fmi2OK);
    let mut same = s;
    // SAFETY: `same` holds a state this instance returned and that was not freed.
    assert_eq!(
        unsafe { ffi::get_fmu_state::<Oscillator>(f.c, &mut same) },
        fmi2OK
    );
    assert_eq!(same, s, "overwritten in place");
    let (_, now) = f.serialize(s);
    assert_eq!(now, f.snapshot());
    assert_eq!(f.free_state(&mut s), fmi2OK);
    let mut null: fmi2FMUstate = ptr::null_mut();
    assert_eq!(f.free_state(&mut null), fmi2OK, "freeing NULL is a no-op");
}

#[test]
fn foreign_state_bytes_are_refused() {
    let f = Fmu::<Oscillator>::ready(0.0);
    let good = f.snapshot();
    let other = Fmu::<Faulty>::ready(0.0).snapshot();
    let mut bad_magic = good.clone();
    bad_magic[0] ^= 1;
    let mut bad_version = good.clone();
    bad_version[8] = 99;
    let cases: Vec<(&str, Vec<u8>)> = vec![
        ("bad magic", bad_magic),
        ("format version 99", bad_version),
        ("not of this model", other),
        ("truncated", good[..good.len() - 3].to_vec()),
        ("truncated", good[..5].to_vec()),
        ("truncated", Vec::new()),
    ];
    for (why, bytes) in cases {
        f.log.clear();
        let (st, s) = f.deserialize(&bytes);
        assert_eq!(st, fmi2Error, "{why}");
        assert!(s.is_null());
        assert!(f.logged(why), "{why}: {:?}", f.messages());
    }
    // Corrupt payload with a consistent header.
    let mut corrupt = good.clone();
    let n = corrupt.len();
    corrupt[n - 1] = 0xff;
    corrupt[n - 2] = 0xff;
    let (st, _) = f.deserialize(&corrupt);
    assert_eq!(st, fmi2Error);
}

#[test]
fn reset_equals_a_fresh_instance() {
    let r = &oscillator::layout().1;
    let fresh = Fmu::<Oscillator>::new(true);
    let used = Fmu::<Oscillator>::new(true);
    assert_eq!(used.set_real(&[r.k, r.x0], &[7.0, -2.0]), fmi2OK);
    assert_eq!(used.setup(3.0), fmi2OK);
    assert_eq!(used.enter_init(), fmi2OK);
    assert_eq!(used.exit_init(), fmi2OK);
    assert_eq!(used.do_step(3.0, 0.5), fmi2OK);
    assert_eq!(used.reset(), fmi2OK);
    assert_eq!(used.snapshot(), fresh.snapshot());
    for f in [&fresh, &used] {
        assert_eq!(f.setup(0.0), fmi2OK);
        assert_eq!(f.enter_init(), fmi2OK);
        assert_eq!(f.exit_init(), fmi2OK);
        assert_eq!(f.do_step(0.0, 0.25), fmi2OK);
    }
    assert_eq!(used.snapshot(), fresh.snapshot());
    assert_eq!(used.real(r.x).to_bits(), fresh.real(r.x).to_bits());
}

// ------------------------------------------------------------------ logging

#[test]
fn logging_filter_and_format_safety() {
    let r = faulty::vrs();
    let f = Fmu::<Faulty>::new(false);
    assert_eq!(f.setup(0.0), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    assert_eq!(f.exit_init(), fmi2OK);
    assert_eq!(f.do_step(0.0, 0.1), fmi2OK);
    assert!(!f.logged("step"), "events are off with loggingOn=false");
    assert_eq!(f.set_debug_logging(true, &["logEvents"]), fmi2OK);
    assert_eq!(f.do_step(0.1, 0.1), fmi2OK);
    let rec = f.log.records();
    let ev = rec
        .iter()
        .find(|x| x.message.starts_with("step"))
        .expect("event logged");
    assert_eq!(
        ev.message, "step %d %s at t = 0.1",
        "a % in a message is not a format directive"
    );
    assert_eq!(ev.category, "logEvents");
    assert_eq!(ev.instance, "test");
    assert_eq!(f.set_debug_logging(false, &[]), fmi2OK);
    f.log.clear();
    assert_eq!(f.do_step(0.2, 0.1), fmi2OK);
    assert!(f.log.records().is_empty());
    let (_, mut saved) = f.get_state();
    assert_eq!(f.set_real(&[r.y], &[0.0]), fmi2Error);
    assert!(
        f.log.records().is_empty(),
        "all categories off: even errors"
    );
    assert_eq!(
        f.set_debug_logging(true, &["logStatusError", "noSuchCategory"]),
        fmi2Warning
    );
    assert!(f.logged("unknown log category 'noSuchCategory'"));
    assert_eq!(f.set_state(saved), fmi2OK);
    assert_eq!(f.set_real(&[r.y], &[0.0]), fmi2Error);
    assert!(f.logged("variable 'y'"));
    assert_eq!(f.free_state(&mut saved), fmi2OK);
}

#[test]
fn instances_are_independent() {
    let r = &oscillator::layout().1;
    let a = Fmu::<Oscillator>::ready(0.0);
    let b = Fmu::<Oscillator>::ready(0.0);
    assert_eq!(a.set_real(&[r.f], &[10.0]), fmi2OK);
    assert_eq!(a.do_step(0.0, 0.1), fmi2OK);
    assert_eq!(b.do_step(0.0, 0.1), fmi2OK);
    assert_ne!(a.real(r.x), b.real(r.x));
}

#[test]
fn model_exchange_functions_are_refused() {
    let f = faulty_ready();
    // SAFETY: live instance.
    let st = unsafe { ffi::model_exchange_only::<Faulty>(f.c, "fmi2GetDerivatives") };
    assert_eq!(st, fmi2Error);
    assert!(f.logged("fmi2GetDerivatives: not supported: this FMU implements co-simulation only"));
}

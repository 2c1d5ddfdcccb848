//! Every function in every reachable state: legal, or "illegal call
//! sequence" + fmi2Error. The expected table is written out here from the
//! FMI 2.0.4 co-simulation state machine / Reference-FMUs masks,
//! independently of `fmi2_export::state`.

mod common;

use std::ptr;

use common::faulty::{self, Faulty};
use common::*;
use fmi2_export::ffi;
use fmi2_export::state::{Call, ModelState};
use fmi2_export::types::*;

/// States reachable with a co-simulation FMU (stepInProgress and
/// stepCanceled are never entered: doStep is synchronous).
/// I instantiated, N initializationMode, C stepComplete, F stepFailed,
/// T terminated, E error, X fatal.
const STATES: &str = "INCFTEX";

/// (function, states in which it is legal)
const EXPECTED: &[(&str, &str)] = &[
    ("fmi2SetDebugLogging", "INCFTE"),
    ("fmi2SetupExperiment", "I"),
    ("fmi2EnterInitializationMode", "I"),
    ("fmi2ExitInitializationMode", "N"),
    ("fmi2Terminate", "CF"),
    ("fmi2Reset", "INCFTE"),
    ("fmi2GetReal", "NCFTE"),
    ("fmi2GetInteger", "NCFTE"),
    ("fmi2GetBoolean", "NCFTE"),
    ("fmi2GetString", "NCFTE"),
    ("fmi2SetReal", "INC"),
    ("fmi2SetInteger", "INC"),
    ("fmi2SetBoolean", "INC"),
    ("fmi2SetString", "INC"),
    ("fmi2GetFMUstate", "INCFTE"),
    ("fmi2SetFMUstate", "INCFTE"),
    ("fmi2FreeFMUstate", "INCFTE"),
    ("fmi2SerializedFMUstateSize", "INCFTE"),
    ("fmi2SerializeFMUstate", "INCFTE"),
    ("fmi2DeSerializeFMUstate", "INCFTE"),
    ("fmi2GetDirectionalDerivative", "NCFTE"),
    ("fmi2SetRealInputDerivatives", "INC"),
    ("fmi2GetRealOutputDerivatives", "CFTE"),
    ("fmi2DoStep", "C"),
    ("fmi2CancelStep", ""),
    ("fmi2GetStatus", "CFT"),
    ("fmi2GetRealStatus", "CFT"),
    ("fmi2GetIntegerStatus", "CFT"),
    ("fmi2GetBooleanStatus", "CFT"),
    ("fmi2GetStringStatus", "CFT"),
];

fn drive(state: char) -> Fmu<Faulty> {
    let r = faulty::vrs();
    let f = Fmu::<Faulty>::new(true);
    let step = |mode: i32, expect: fmi2Status| {
        assert_eq!(f.setup(0.0), fmi2OK);
        assert_eq!(f.enter_init(), fmi2OK);
        assert_eq!(f.exit_init(), fmi2OK);
        if mode >= 0 {
            assert_eq!(f.set_integer(&[r.mode], &[mode]), fmi2OK);
            assert_eq!(f.do_step(0.0, 0.1), expect);
        }
    };
    match state {
        'I' => {}
        'N' => {
            assert_eq!(f.setup(0.0), fmi2OK);
            assert_eq!(f.enter_init(), fmi2OK);
        }
        'C' => step(-1, fmi2OK),
        'F' => step(1, fmi2Discard),
        'T' => {
            step(-1, fmi2OK);
            assert_eq!(f.terminate(), fmi2OK);
        }
        'E' => step(2, fmi2Error),
        'X' => step(3, fmi2Fatal),
        _ => unreachable!(),
    }
    f.log.clear();
    f
}

/// A valid FMU state and its bytes, from a healthy instance.
fn donor() -> (Fmu<Faulty>, fmi2FMUstate, Vec<u8>) {
    let d = Fmu::<Faulty>::ready(0.0);
    let (st, s) = d.get_state();
    assert_eq!(st, fmi2OK);
    let (st, bytes) = d.serialize(s);
    assert_eq!(st, fmi2OK);
    (d, s, bytes)
}

/// Call `name` with valid arguments.
fn call(f: &Fmu<Faulty>, name: &str, state: fmi2FMUstate, bytes: &[u8]) -> fmi2Status {
    let r = faulty::vrs();
    let c = f.c;
    let mut x = 0.0f64;
    let mut i = 0i32;
    let mut st = fmi2OK;
    let mut s: fmi2FMUstate = ptr::null_mut();
    let mut n = 0usize;
    let mut buf = vec![0 as fmi2Byte; bytes.len()];
    let mut sp: fmi2String = ptr::null();
    let vr = [r.u];
    // SAFETY: valid instance, valid buffers, `state` from a live donor.
    unsafe {
        match name {
            "fmi2SetDebugLogging" => f.set_debug_logging(true, &[]),
            "fmi2SetupExperiment" => f.setup(0.0),
            "fmi2EnterInitializationMode" => f.enter_init(),
            "fmi2ExitInitializationMode" => f.exit_init(),
            "fmi2Terminate" => f.terminate(),
            "fmi2Reset" => f.reset(),
            "fmi2GetReal" => f.get_real(&[r.u]).0,
            "fmi2GetInteger" => f.get_integer(&[r.mode]).0,
            "fmi2GetBoolean" => f.get_boolean(&[r.flag]).0,
            "fmi2GetString" => f.get_string(&[]),
            "fmi2SetReal" => f.set_real(&[r.u], &[1.0]),
            "fmi2SetInteger" => f.set_integer(&[r.mode], &[0]),
            "fmi2SetBoolean" => f.set_boolean(&[r.flag], &[1]),
            "fmi2SetString" => f.set_string(&[]),
            "fmi2GetFMUstate" => {
                let st = ffi::get_fmu_state::<Faulty>(c, &mut s);
                if !s.is_null() {
                    let d = Fmu::<Faulty>::new(false);
                    assert_eq!(d.free_state(&mut s), fmi2OK);
                }
                st
            }
            "fmi2SetFMUstate" => ffi::set_fmu_state::<Faulty>(c, state),
            "fmi2FreeFMUstate" => {
                let mut null: fmi2FMUstate = ptr::null_mut();
                ffi::free_fmu_state::<Faulty>(c, &mut null)
            }
            "fmi2SerializedFMUstateSize" => {
                ffi::serialized_fmu_state_size::<Faulty>(c, state, &mut n)
            }
            "fmi2SerializeFMUstate" => {
                ffi::serialize_fmu_state::<Faulty>(c, state, buf.as_mut_ptr(), buf.len())
            }
            "fmi2DeSerializeFMUstate" => {
                let st = ffi::de_serialize_fmu_state::<Faulty>(
                    c,
                    bytes.as_ptr() as *const fmi2Byte,
                    bytes.len(),
                    &mut s,
                );
                if !s.is_null() {
                    let d = Fmu::<Faulty>::new(false);
                    assert_eq!(d.free_state(&mut s), fmi2OK);
                }
                st
            }
            "fmi2GetDirectionalDerivative" => {
                let mut out = 0.0;
                ffi::get_directional_derivative::<Faulty>(
                    c,
                    vr.as_ptr(),
                    1,
                    vr.as_ptr(),
                    1,
                    &1.0,
                    &mut out,
                )
            }
            "fmi2SetRealInputDerivatives" => {
                ffi::set_real_input_derivatives::<Faulty>(c, vr.as_ptr(), 1, &1, &1.0)
            }
            "fmi2GetRealOutputDerivatives" => {
                ffi::get_real_output_derivatives::<Faulty>(c, vr.as_ptr(), 1, &1, &mut x)
            }
            "fmi2DoStep" => f.do_step(0.0, 0.1),
            "fmi2CancelStep" => ffi::cancel_step::<Faulty>(c),
            "fmi2GetStatus" => ffi::get_status::<Faulty>(c, fmi2DoStepStatus, &mut st),
            "fmi2GetRealStatus" => {
                ffi::get_real_status::<Faulty>(c, fmi2LastSuccessfulTime, &mut x)
            }
            "fmi2GetIntegerStatus" => {
                ffi::get_integer_status::<Faulty>(c, fmi2DoStepStatus, &mut i)
            }
            "fmi2GetBooleanStatus" => ffi::get_boolean_status::<Faulty>(c, fmi2Terminated, &mut i),
            "fmi2GetStringStatus" => {
                ffi::get_string_status::<Faulty>(c, fmi2PendingStatus, &mut sp)
            }
            other => panic!("no call for {other}"),
        }
    }
}

#[test]
fn every_function_in_every_state() {
    let (donor, mut state, bytes) = donor();
    for &(name, legal) in EXPECTED {
        for st in STATES.chars() {
            let f = drive(st);
            let status = call(&f, name, state, &bytes);
            let illegal = f.logged(&format!("{name}: illegal call sequence"));
            if legal.contains(st) {
                assert!(
                    !illegal,
                    "{name} must be legal in state {st}: {:?}",
                    f.messages()
                );
            } else {
                assert_eq!(status, fmi2Error, "{name} in state {st}");
                assert!(
                    illegal,
                    "{name} in state {st} must log 'illegal call sequence': {:?}",
                    f.messages()
                );
                // fmi2Error: the error state (FMI 2.0 section 2.1.3); fatal is final.
                let after = if st == 'X' {
                    ModelState::Fatal
                } else {
                    ModelState::Error
                };
                assert_eq!(f.state(), after, "{name} in state {st}");
            }
        }
    }
    assert_eq!(donor.free_state(&mut state), fmi2OK);
}

#[test]
fn expected_table_matches_the_crate_masks() {
    // The crate's own masks (used at run time) agree with the table above,
    // including for the two states the FFI test cannot reach.
    let letter = |s: ModelState| match s {
        ModelState::Instantiated => 'I',
        ModelState::InitializationMode => 'N',
        ModelState::StepComplete => 'C',
        ModelState::StepFailed => 'F',
        ModelState::Terminated => 'T',
        ModelState::Error => 'E',
        ModelState::Fatal => 'X',
        ModelState::StepInProgress => 'P',
        ModelState::StepCanceled => 'K',
    };
    let calls = [
        Call::SetDebugLogging,
        Call::SetupExperiment,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::Terminate,
        Call::Reset,
        Call::GetReal,
        Call::GetInteger,
        Call::GetBoolean,
        Call::GetString,
        Call::SetReal,
        Call::SetInteger,
        Call::SetBoolean,
        Call::SetString,
        Call::GetFMUstate,
        Call::SetFMUstate,
        Call::FreeFMUstate,
        Call::SerializedFMUstateSize,
        Call::SerializeFMUstate,
        Call::DeSerializeFMUstate,
        Call::GetDirectionalDerivative,
        Call::SetRealInputDerivatives,
        Call::GetRealOutputDerivatives,
        Call::DoStep,
        Call::CancelStep,
        Call::GetStatus,
        Call::GetRealStatus,
        Call::GetIntegerStatus,
        Call::GetBooleanStatus,
        Call::GetStringStatus,
    ];
    assert_eq!(calls.len(), EXPECTED.len());
    for c in calls {
        let (_, legal) = EXPECTED
            .iter()
            .find(|(n, _)| *n == c.name())
            .expect("listed");
        for s in ModelState::ALL {
            let l = letter(s);
            if STATES.contains(l) {
                assert_eq!(c.allowed_in(s), legal.contains(l), "{} in {s:?}", c.name());
            }
        }
        // stepCanceled is allowed wherever Reference-FMUs allow it.
        assert!(!c.allowed_in(ModelState::Fatal));
    }
    assert!(Call::CancelStep.allowed_in(ModelState::StepInProgress));
    assert!(Call::GetStatus.allowed_in(ModelState::StepInProgress));
    assert!(!Call::GetStatus.allowed_in(ModelState::StepCanceled));
    assert!(Call::Reset.allowed_in(ModelState::StepCanceled));
}

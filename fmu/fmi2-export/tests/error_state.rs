//! After fmi2Error and fmi2Fatal, the FMI 2.0 state machine (section 2.1.3:
//! after fmi2Error "the simulation cannot be continued with this FMU
//! instance", a formerly stored FMU state may be restored, else
//! fmi2FreeInstance or fmi2Reset must follow; after fmi2Fatal "it is not
//! possible to call any other function"), and the way back: fmi2Reset gives
//! a fresh instance, fmi2SetFMUstate the saved one, each checked against a
//! run that never failed.

mod common;

use common::faulty::{self, Faulty};
use common::oscillator::{self, Oscillator};
use common::*;
use fmi2_export::types::*;

/// A call on an oscillator instance.
type Call = fn(&Fmu<Oscillator>) -> fmi2Status;

/// Every way of getting fmi2Error from a stepComplete oscillator.
fn error_calls() -> Vec<(&'static str, Call)> {
    vec![
        ("illegal call", |f| f.enter_init()),
        ("wrong communication point", |f| f.do_step(5.0, 0.1)),
        ("non-positive step", |f| f.do_step(0.0, 0.0)),
        ("unknown value reference", |f| f.get_real(&[9999]).0),
        ("wrong type", |f| f.get_integer(&[0]).0),
        ("output set", |f| {
            f.set_real(&[oscillator::layout().1.x], &[1.0])
        }),
        ("foreign FMU state bytes", |f| {
            f.deserialize(b"not a state").0
        }),
    ]
}

/// The outputs after `steps` steps of 0.1 s from t = 0 with force `force`.
fn run(f: &Fmu<Oscillator>, t0: f64, steps: usize, force: f64) -> Vec<u64> {
    let r = &oscillator::layout().1;
    assert_eq!(f.set_real(&[r.f], &[force]), fmi2OK);
    let mut t = t0;
    for _ in 0..steps {
        assert_eq!(f.do_step(t, 0.1), fmi2OK, "{:?}", f.messages());
        t += 0.1;
    }
    let (st, v) = f.get_real(&[r.x, r.v, r.a]);
    assert_eq!(st, fmi2OK);
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn every_fmi2error_leaves_the_instance_in_the_error_state() {
    for (why, call) in error_calls() {
        let f = Fmu::<Oscillator>::ready(0.0);
        assert_eq!(call(&f), fmi2Error, "{why}");
        assert_eq!(f.state(), ModelState::Error, "{why}");
        // The error column of the state table: no step, no set, no terminate.
        f.log.clear();
        assert_eq!(f.do_step(0.0, 0.1), fmi2Error, "{why}");
        assert_eq!(f.set_real(&[0], &[1.0]), fmi2Error, "{why}");
        assert_eq!(f.terminate(), fmi2Error, "{why}");
        for name in ["fmi2DoStep", "fmi2SetReal", "fmi2Terminate"] {
            let m = format!("{name}: illegal call sequence (instance is in state Error)");
            assert!(f.logged(&m), "{why}: {m}: {:?}", f.messages());
        }
        // Still legal: gets (for debugging), logging, FMU state, reset.
        assert_eq!(f.get_real(&[0]).0, fmi2OK, "{why}");
        assert_eq!(f.set_debug_logging(true, &[]), fmi2OK, "{why}");
        let (st, mut s) = f.get_state();
        assert_eq!(st, fmi2OK, "{why}");
        assert_eq!(f.free_state(&mut s), fmi2OK, "{why}");
        assert_eq!(
            f.state(),
            ModelState::Error,
            "{why}: legal calls keep the state"
        );
        assert_eq!(f.reset(), fmi2OK, "{why}");
        assert_eq!(f.state(), ModelState::Instantiated, "{why}");
    }
}

#[test]
fn the_model_failing_gives_error_and_fatal() {
    let r = faulty::vrs();
    let f = Fmu::<Faulty>::ready(0.0);
    assert_eq!(f.set_integer(&[r.mode], &[2]), fmi2OK);
    assert_eq!(f.do_step(0.0, 0.1), fmi2Error);
    assert_eq!(f.state(), ModelState::Error);

    let g = Fmu::<Faulty>::ready(0.0);
    assert_eq!(g.set_integer(&[r.mode], &[3]), fmi2OK);
    assert_eq!(g.do_step(0.0, 0.1), fmi2Fatal);
    // Nothing is legal any more, and a refusal does not make it an error.
    for (name, status) in [
        ("fmi2Reset", g.reset()),
        ("fmi2SetDebugLogging", g.set_debug_logging(true, &[])),
        ("fmi2GetInteger", g.get_integer(&[r.count]).0),
        ("fmi2DoStep", g.do_step(0.0, 0.1)),
    ] {
        assert_eq!(status, fmi2Error, "{name}");
        let m = format!("{name}: illegal call sequence (instance is in state Fatal)");
        assert!(g.logged(&m), "{m}: {:?}", g.messages());
    }
    assert_eq!(g.state(), ModelState::Fatal);
    // fmi2FreeInstance (at drop) still frees it.
}

#[test]
fn a_discard_keeps_the_state() {
    let r = faulty::vrs();
    let f = Fmu::<Faulty>::ready(0.0);
    assert_eq!(f.set_real(&[r.u], &[f64::INFINITY]), fmi2Discard);
    assert_eq!(f.state(), ModelState::StepComplete);
    assert_eq!(f.set_integer(&[r.mode], &[-3]), fmi2Discard);
    assert_eq!(f.state(), ModelState::StepComplete);
    assert_eq!(f.do_step(0.0, 0.1), fmi2OK);
    assert_eq!(f.set_integer(&[r.mode], &[1]), fmi2OK);
    assert_eq!(f.do_step(0.1, 0.1), fmi2Discard);
    assert_eq!(f.state(), ModelState::StepFailed);
}

#[test]
fn reset_after_an_error_gives_a_fresh_instance() {
    // The reference: a fresh instance's bytes and run.
    let fresh = Fmu::<Oscillator>::new(true);
    let fresh_bytes = fresh.snapshot();
    let ready = |f: &Fmu<Oscillator>| {
        assert_eq!(f.setup(0.0), fmi2OK);
        assert_eq!(f.enter_init(), fmi2OK);
        assert_eq!(f.exit_init(), fmi2OK);
    };
    ready(&fresh);
    let expected = run(&fresh, 0.0, 25, 0.7);
    for (why, call) in error_calls() {
        let f = Fmu::<Oscillator>::new(true);
        ready(&f);
        run(&f, 0.0, 3, -2.0);
        assert_eq!(call(&f), fmi2Error, "{why}");
        assert_eq!(f.reset(), fmi2OK, "{why}");
        assert_eq!(f.snapshot(), fresh_bytes, "{why}: reset = a fresh instance");
        ready(&f);
        assert_eq!(
            run(&f, 0.0, 25, 0.7),
            expected,
            "{why}: the same run, bit for bit"
        );
    }
}

#[test]
fn a_saved_state_brings_back_the_instance_after_an_error() {
    // A run that never failed: 10 steps, then 15 more.
    let clean = Fmu::<Oscillator>::ready(0.0);
    run(&clean, 0.0, 10, 1.5);
    let expected = run(&clean, 1.0, 15, -0.4);
    for (why, call) in error_calls() {
        let f = Fmu::<Oscillator>::ready(0.0);
        run(&f, 0.0, 10, 1.5);
        // Saved in a non-erroneous state, as the standard requires.
        let (st, mut saved) = f.get_state();
        assert_eq!(st, fmi2OK);
        run(&f, 1.0, 4, 9.0);
        assert_eq!(call(&f), fmi2Error, "{why}");
        assert_eq!(f.set_state(saved), fmi2OK, "{why}");
        assert_eq!(f.state(), ModelState::StepComplete, "{why}");
        assert_eq!(
            run(&f, 1.0, 15, -0.4),
            expected,
            "{why}: as if nothing happened"
        );
        assert_eq!(f.free_state(&mut saved), fmi2OK);
    }
}

#[test]
fn after_is_the_standard_rule() {
    // Written out from section 2.1.3, independently of `ModelState::after`.
    use fmi2Status::*;
    for s in ModelState::ALL {
        for status in [fmi2OK, fmi2Warning, fmi2Discard, fmi2Pending] {
            assert_eq!(s.after(status), s, "{s:?} after {status:?}");
        }
        let error = if s == ModelState::Fatal {
            ModelState::Fatal
        } else {
            ModelState::Error
        };
        assert_eq!(s.after(fmi2Error), error, "{s:?}");
        assert_eq!(s.after(fmi2Fatal), ModelState::Fatal, "{s:?}");
    }
}

//! Driver of `scripts/valgrind.sh`: the code paths a master uses, through
//! the shared libraries of every FMU of fmu/fmus.txt (build/fmus or
//! $COGIRO_FMU_DIR):
//!
//! 1. a closed loop of `seconds` (default 2 s) at 1 ms through the plant and
//!    the controller (the fmi importer's safe API), with a tuned gain, every
//!    FMU state saved and serialized in the middle, and a stretch re-run from
//!    the deserialized states that must give the same bits; the same for
//!    `seconds` of the three-FMU loop plant -> sensors -> controller of the
//!    realistic robot (elastic cables, encoder feedback with stretch
//!    compensation, quantised, noisy and delayed encoders), and for 0.5 s of
//!    it with sagging cables;
//! 2. FMU state cycles on each FMU through the raw C functions: get (new and
//!    in place), serialized size, serialize, deserialize, set, free (also
//!    NULL), with steps in between;
//! 3. instantiate / initialize / step / reset / free cycles on each FMU,
//!    freed in every state a master leaves an instance in (instantiated,
//!    initialization mode, stepComplete, stepFailed, terminated, error),
//!    with refused calls (fmi2Discard and fmi2Error, the logging paths).
//!
//! Usage: valgrind_loop \[seconds\]

use fmi::fmi2::instance::Common;
use fmu_robustness::*;

/// Step of the closed loop \[s\].
const H: f64 = 1e-3;
/// FMU state cycles per FMU.
const STATE_CYCLES: usize = 20;
/// Instantiate / reset / free cycles per FMU.
const LIFE_CYCLES: usize = 6;
/// Simulated time of the sagging-cable loop \[s\]: the catenary solver's
/// paths (Newton, warm start, its state) in a fraction of the elastic run's
/// time, as each step solves eight catenaries.
const SAGGING_SECONDS: f64 = 0.5;

/// Steps `lp` for `n` steps of [`H`], with every instance's FMU state saved
/// and serialized half-way, deserialized, and a stretch re-run from it
/// compared bit for bit; terminates the instances. Returns the last sample.
fn run_checked(mut lp: ClosedLoop, n: usize) -> Sample {
    let first = lp.run(H, n / 2);
    let saved = lp.save();
    let second = lp.run(H, n - n / 2);
    // Re-run a stretch from the deserialized states: the same bits.
    let stretch = (n - n / 2).min(100);
    lp.restore_serialized(&saved);
    let again = lp.run(H, stretch);
    assert!(
        same_bits(&second[..stretch], &again[..stretch]),
        "the restored run differs"
    );
    for i in lp.instances() {
        i.terminate().expect("terminate");
    }
    second.last().or(first.last()).expect("samples").clone()
}

fn closed_loop(seconds: f64) -> (usize, Sample) {
    let (p, c) = (Fmu::plant(), Fmu::controller());
    let n = (seconds / H).round() as usize;
    let gain = vec![(c.vr("K1[1]"), c.start("K1[1]") * 1.1)];
    let lp = ClosedLoop::new(&p, &c, &Vec::new(), &gain, "valgrind");
    (n, run_checked(lp, n))
}

/// The three-FMU loop of the realistic robot (`realistic`: encoder
/// feedback with stretch compensation, sensors on with a delay line) on
/// cables `cable_model`.
fn realistic_loop(seconds: f64, cable_model: i32) -> (usize, Sample) {
    let (p, s, c) = (Fmu::plant(), Fmu::load(SENSORS), Fmu::controller());
    let n = (seconds / H).round() as usize;
    let (pp, sp, cp) = realistic(&p, &s, &c, cable_model);
    let lp = ClosedLoop::with((&p, &pp), Some((&s, &sp)), (&c, &cp), "valgrind3");
    (n, run_checked(lp, n))
}

fn state_cycles(fmu: &Fmu) {
    let b = fmu.binding();
    let i = RawInstance::ready(fmu, &b);
    let (s, mut kept) = i.get_state();
    assert_eq!(s, Status::Ok);
    let mut t = 0.0;
    for _ in 0..STATE_CYCLES {
        assert!(i.do_step(t, H).is_success(), "{:?}", i.messages());
        t += H;
        // A given state is overwritten in place.
        let mut again = kept;
        // SAFETY: `again` is a live state of this instance.
        let s = unsafe { b.fmi2GetFMUstate(i.c, &mut again) };
        assert_eq!((Status::from_raw(s), again), (Status::Ok, kept));
        let bytes = i.serialize(kept).expect("serialize");
        let (s, mut copy) = i.deserialize(&bytes);
        assert_eq!(s, Status::Ok);
        assert!(i.do_step(t, H).is_success());
        assert_eq!(i.set_state(copy), Status::Ok);
        assert_eq!(i.serialize(copy).expect("serialize the copy"), bytes);
        assert_eq!(i.free_state(&mut copy), Status::Ok);
        assert!(copy.is_null());
        let (s, mut fresh) = i.get_state();
        assert_eq!(s, Status::Ok);
        assert_eq!(i.free_state(&mut fresh), Status::Ok);
    }
    let mut null = std::ptr::null_mut();
    assert_eq!(i.free_state(&mut null), Status::Ok, "freeing NULL");
    assert_eq!(i.free_state(&mut kept), Status::Ok);
}

fn life_cycles(fmu: &Fmu) {
    let b = fmu.binding();
    let first_input = fmu.vars.iter().find(|v| v.is_input()).expect("an input").vr;
    for k in 0..LIFE_CYCLES {
        let i = RawInstance::new(fmu, &b);
        match k {
            0 => {} // freed right after fmi2Instantiate
            1 => {
                assert_eq!(i.setup(0.0), Status::Ok);
                assert_eq!(i.enter_init(), Status::Ok);
            }
            _ => {
                assert_eq!(i.setup(0.0), Status::Ok);
                assert_eq!(i.enter_init(), Status::Ok);
                assert!(i.exit_init().is_success(), "{:?}", i.messages());
                assert!(i.do_step(0.0, H).is_success());
                // A refused value: fmi2Discard, the instance goes on.
                assert_eq!(i.set_reals(&[first_input], &[f64::NAN]), Status::Discard);
                assert!(i.do_step(H, H).is_success());
                // An illegal call: fmi2Error, the error state; reset recovers.
                assert_eq!(i.enter_init(), Status::Error);
                assert_eq!(i.reset(), Status::Ok);
                assert_eq!(i.setup(0.0), Status::Ok);
                assert_eq!(i.enter_init(), Status::Ok);
                assert!(i.exit_init().is_success());
                assert!(i.do_step(0.0, H).is_success());
                match k {
                    2 => {} // freed in stepComplete
                    3 => assert_eq!(i.terminate(), Status::Ok),
                    4 => assert_eq!(i.do_step(5.0, H), Status::Error), // freed in error
                    _ => {
                        // Absurd inputs: the plant discards (stepFailed); the
                        // controller keeps stepping.
                        let v = if fmu.id == PLANT { 1e9 } else { 1e3 };
                        assert_eq!(i.set_reals(&[first_input], &[v]), Status::Ok);
                        let _ = i.do_step(H, H);
                    }
                }
            }
        }
        drop(i); // fmi2FreeInstance
    }
}

fn main() {
    let seconds: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(2.0);
    let (n, last) = closed_loop(seconds);
    let (n3, last3) = realistic_loop(seconds, 1);
    let (n_sag, last_sag) = realistic_loop(SAGGING_SECONDS.min(seconds), 2);
    let fmus = Fmu::all();
    for fmu in &fmus {
        state_cycles(fmu);
        life_cycles(fmu);
    }
    println!(
        "valgrind_loop: {n} closed-loop steps of {H} s (plant -> controller), final z = {:.6} m, torque[1] = {:.3} N.m; \
         {n3} steps of the three-FMU loop with elastic cables, encoder feedback and sensors, final z = {:.6} m; \
         {n_sag} steps of it with sagging cables, final z = {:.6} m; \
         {STATE_CYCLES} FMU state cycles and {LIFE_CYCLES} instantiate/free cycles per FMU ({})",
        last.pose[2],
        last.torque[0],
        last3.pose[2],
        last_sag.pose[2],
        fmus.iter().map(|f| f.id.as_str()).collect::<Vec<_>>().join(", ")
    );
}

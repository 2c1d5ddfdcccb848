//! Driver of `scripts/valgrind.sh`: a short closed loop (default 0.3 s at
//! 10 ms) through both FMU shared libraries, loaded by the fmi importer,
//! plus the other code paths a master uses: parameters, FMU state get /
//! serialize / deserialize / set / free, a refused call (logging), reset,
//! terminate, free.
//!
//! Usage: valgrind_loop \[seconds\]   (FMUs from build/fmus or $COGIRO_FMU_DIR)

use fmi::fmi2::instance::Common;
use fmu_robustness::*;

fn main() {
    let seconds: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.3);
    let h = 0.01;
    let n = (seconds / h).round() as usize;
    let (p, c) = (Fmu::plant(), Fmu::controller());
    let gain = vec![(c.vr("K1[1]"), c.start("K1[1]") * 1.1)];
    let mut lp = ClosedLoop::new(&p, &c, &Vec::new(), &gain, "valgrind");
    let first = lp.run(h, n / 2);
    // FMU state round trip in the middle.
    let sp = lp.plant.get_fmu_state().expect("get plant state");
    let sc = lp.ctrl.get_fmu_state().expect("get controller state");
    let bp = lp.plant.serialize_fmu_state(&sp).expect("serialize plant");
    let bc = lp
        .ctrl
        .serialize_fmu_state(&sc)
        .expect("serialize controller");
    let dp = lp
        .plant
        .deserialize_fmu_state(&bp)
        .expect("deserialize plant");
    let dc = lp
        .ctrl
        .deserialize_fmu_state(&bc)
        .expect("deserialize controller");
    let t = lp.time;
    let second = lp.run(h, n - n / 2);
    let _ = lp.plant.set_fmu_state(&dp);
    let _ = lp.ctrl.set_fmu_state(&dc);
    lp.time = t;
    let again = lp.run(h, n - n / 2);
    assert!(same_bits(&second, &again), "restored run differs");
    // Refused calls (the logging path): NaN input, illegal call.
    assert!(lp
        .plant
        .set_real(&lp.vrs.plant_torque[..1], &[f64::NAN])
        .is_err());
    assert!(lp.ctrl.enter_initialization_mode().is_err());
    lp.plant.terminate().expect("terminate plant");
    lp.ctrl.terminate().expect("terminate controller");
    lp.plant.reset().expect("reset plant");
    lp.ctrl.reset().expect("reset controller");
    let last = again.last().or(first.last()).expect("samples");
    println!(
        "valgrind_loop: {} steps of {h} s, final z = {:.6} m, torque[1] = {:.3} N.m",
        n, last.pose[2], last.torque[0]
    );
}

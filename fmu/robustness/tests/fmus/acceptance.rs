//! Issue #3, FMU acceptance through the importer: instantiation, wrong GUID,
//! FMU state round trip, reset = fresh instance, statics through both FMUs,
//! plant step-size independence.

use fmi::fmi2::binding;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiStatus};
use fmu_robustness::*;

use crate::common::*;

#[test]
fn instantiation_through_the_importer() {
    for fmu in Fmu::all() {
        let md = fmu.import.model_description();
        assert_eq!(md.fmi_version, "2.0");
        let cs = md.co_simulation.as_ref().expect("CoSimulation element");
        assert_eq!(cs.model_identifier, fmu.id);
        let mut inst = fmu.instantiate("acceptance");
        assert_eq!(Common::get_version(&inst), "2.0");
        assert_eq!(inst.get_types_platform(), "default");
        initialize(&mut inst, &Vec::new(), 0.0);
        inst.do_step(0.0, 1e-3, true).expect("first step");
        inst.terminate().expect("terminate");
    }
}

#[test]
fn wrong_guid_is_refused() {
    for fmu in Fmu::all() {
        // Through the importer: the same unpacked archive with a
        // modelDescription.xml whose GUID differs.
        let dir = tempfile::tempdir().unwrap();
        copy_dir(fmu.import.archive_path(), dir.path());
        let xml_path = dir.path().join("modelDescription.xml");
        let xml = std::fs::read_to_string(&xml_path).unwrap();
        let bad = xml.replace(&fmu.guid, "{00000000-0000-0000-0000-000000000000}");
        assert_ne!(xml, bad);
        std::fs::write(&xml_path, &bad).unwrap();
        let import = fmi::fmi2::import::Fmi2Import::new(dir, &bad).unwrap();
        let err = import.instantiate_cs("wrong_guid", false, false);
        assert!(err.is_err(), "{}: a wrong GUID was accepted", fmu.id);
        // Raw: NULL plus a message naming both GUIDs.
        let b = fmu.binding();
        for guid in ["{00000000-0000-0000-0000-000000000000}", "", "garbage"] {
            let r = raw_instantiate(
                &fmu,
                &b,
                &InstantiateArgs {
                    name: Some("wrong_guid"),
                    fmu_type: binding::fmi2Type_fmi2CoSimulation,
                    guid,
                    logging_on: false,
                },
            );
            let log = r.err().expect("wrong GUID accepted");
            assert!(
                log.iter()
                    .any(|r| r.message.contains("GUID") && r.message.contains(guid)),
                "{log:?}"
            );
        }
        // Model exchange and a NULL instance name are refused too.
        for (name, ty) in [
            (Some("me"), binding::fmi2Type_fmi2ModelExchange),
            (None, binding::fmi2Type_fmi2CoSimulation),
        ] {
            let r = raw_instantiate(
                &fmu,
                &b,
                &InstantiateArgs {
                    name,
                    fmu_type: ty,
                    guid: &fmu.guid,
                    logging_on: false,
                },
            );
            assert!(r.is_err());
        }
    }
}

fn copy_dir(from: &std::path::Path, to: &std::path::Path) {
    for e in std::fs::read_dir(from).unwrap().flatten() {
        let target = to.join(e.file_name());
        if e.path().is_dir() {
            std::fs::create_dir_all(&target).unwrap();
            copy_dir(&e.path(), &target);
        } else {
            std::fs::copy(e.path(), &target).unwrap();
        }
    }
}

#[test]
fn fmu_state_get_set_serialize_round_trip_bit_for_bit() {
    let (p, c) = (plant(), controller());
    let mut lp = ClosedLoop::new(&p, &c, &Vec::new(), &Vec::new(), "state");
    lp.run(0.01, 20);
    let sp = lp.plant.get_fmu_state().unwrap();
    let sc = lp.ctrl.get_fmu_state().unwrap();
    let bytes_p = lp.plant.serialize_fmu_state(&sp).unwrap();
    let bytes_c = lp.ctrl.serialize_fmu_state(&sc).unwrap();
    let t_saved = lp.time;
    let reference = lp.run(0.01, 30);
    // Each point holds every output of both FMUs.
    let outputs = |f: &Fmu| f.vars.iter().filter(|v| v.is_output()).count();
    assert_eq!(reference[0].outputs.len(), outputs(&p) + outputs(&c));

    // Restore in place.
    lp.plant.set_fmu_state(&sp).ok().expect("set plant state");
    lp.ctrl
        .set_fmu_state(&sc)
        .ok()
        .expect("set controller state");
    lp.time = t_saved;
    let again = lp.run(0.01, 30);
    assert!(
        same_bits(&reference, &again),
        "set FMU state does not reproduce the run"
    );

    // Deserialize into fresh instances (instantiated state).
    let mut fresh = ClosedLoop {
        plant: p.instantiate("fresh_plant"),
        ctrl: c.instantiate("fresh_controller"),
        sensors: None,
        vrs: LoopVrs::new(&p, &c),
        time: t_saved,
    };
    let dp = fresh.plant.deserialize_fmu_state(&bytes_p).unwrap();
    let dc = fresh.ctrl.deserialize_fmu_state(&bytes_c).unwrap();
    assert_eq!(
        fresh.plant.serialize_fmu_state(&dp).unwrap(),
        bytes_p,
        "serialize(deserialize(b)) != b"
    );
    assert_eq!(fresh.ctrl.serialize_fmu_state(&dc).unwrap(), bytes_c);
    fresh
        .plant
        .set_fmu_state(&dp)
        .ok()
        .expect("set plant state");
    fresh
        .ctrl
        .set_fmu_state(&dc)
        .ok()
        .expect("set controller state");
    let restored = fresh.run(0.01, 30);
    assert!(
        same_bits(&reference, &restored),
        "deserialized FMU state does not reproduce the run"
    );
}

#[test]
fn reset_gives_the_results_of_a_fresh_instance() {
    let (p, c) = (plant(), controller());
    let fresh = closed_loop(&p, &c, &Vec::new(), &Vec::new(), 0.01, 40);
    let mut lp = ClosedLoop::new(&p, &c, &Vec::new(), &Vec::new(), "reset");
    lp.run(0.01, 25);
    // Reset from stepComplete (and once more from initialization mode).
    lp.plant.reset().unwrap();
    lp.ctrl.reset().unwrap();
    lp.plant.setup_experiment(None, 0.0, None).unwrap();
    lp.plant.enter_initialization_mode().unwrap();
    lp.plant.reset().unwrap();
    initialize(&mut lp.plant, &Vec::new(), 0.0);
    initialize(&mut lp.ctrl, &Vec::new(), 0.0);
    lp.time = 0.0;
    let after = lp.run(0.01, 40);
    assert!(
        same_bits(&fresh, &after),
        "reset + re-initialization differs from a fresh instance"
    );
}

/// The controller's first torques with exact parameter estimates and the
/// platform at rest at x0, held constant, keep the plant at x0 (1 s).
#[test]
fn statics_through_both_fmus() {
    let (p, c) = (plant(), controller());
    let mut ctrl = c.instantiate("statics_controller");
    initialize(&mut ctrl, &exact_estimates(&c), 0.0);
    let x0: Vec<f64> = (1..=6).map(|i| c.start(&format!("pose[{i}]"))).collect();
    ctrl.set_real(&c.array("pose", 6), &x0).unwrap();
    ctrl.set_real(&c.array("velocity", 6), &[0.0; 6]).unwrap();
    let mut torque = vec![0.0; 8];
    ctrl.get_real(&c.array("torque", 8), &mut torque).unwrap();
    let mut status = [0];
    ctrl.get_integer(&[c.vr("tension_status")], &mut status)
        .unwrap();
    assert_eq!(status[0], 0, "the static wrench at x0 must be feasible");

    let mut plant = p.instantiate("statics_plant");
    initialize(&mut plant, &Vec::new(), 0.0);
    plant.set_real(&p.array("torque", 8), &torque).unwrap();
    let h = 1e-3;
    let mut worst = 0.0f64;
    for k in 0..1000 {
        plant.do_step(k as f64 * h, h, true).unwrap();
        let mut pose = vec![0.0; 6];
        plant.get_real(&p.array("pose", 6), &mut pose).unwrap();
        let d = (0..3)
            .map(|i| (pose[i] - x0[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        worst = worst.max(d);
    }
    eprintln!("statics: largest position drift over 1 s = {worst:.3e} m");
    assert!(worst < 1e-6, "the plant drifts {worst:.3e} m from x0");
}

/// The plant alone, driven by a recorded torque sequence (the controller's
/// torques of the first 2.5 s of Case B at 10 ms, piecewise constant), ends
/// at the same pose whether stepped at 10 ms, 1 ms or 0.25 ms.
#[test]
fn plant_step_size_independence() {
    let (p, c) = (plant(), controller());
    let h = 0.01;
    let n = 250;
    let trace = closed_loop(&p, &c, &Vec::new(), &Vec::new(), h, n);
    let torques: Vec<Vec<f64>> = trace[..n].iter().map(|s| s.torque.clone()).collect();
    let run = |sub: usize| -> Vec<f64> {
        let mut plant = p.instantiate("step_size");
        initialize(&mut plant, &Vec::new(), 0.0);
        let dt = h / sub as f64;
        let mut t = 0.0;
        for (k, tq) in torques.iter().enumerate() {
            plant.set_real(&p.array("torque", 8), tq).unwrap();
            for j in 0..sub {
                // The master's time: k h + j dt, computed without drift.
                t = k as f64 * h + j as f64 * dt;
                plant.do_step(t, dt, true).unwrap();
            }
        }
        let _ = t;
        let mut pose = vec![0.0; 6];
        plant.get_real(&p.array("pose", 6), &mut pose).unwrap();
        pose
    };
    let p10 = run(1);
    let p1 = run(10);
    let p025 = run(40);
    let dist = |a: &[f64], b: &[f64]| (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt();
    let ang = |a: &[f64], b: &[f64]| (3..6).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max);
    eprintln!(
        "step-size independence after {} s: |10ms-1ms| = {:.3e} m, |0.25ms-1ms| = {:.3e} m, |10ms-0.25ms| = {:.3e} m; angles {:.3e} / {:.3e} / {:.3e} rad; moved {:.3} m from x0",
        n as f64 * h,
        dist(&p10, &p1),
        dist(&p025, &p1),
        dist(&p10, &p025),
        ang(&p10, &p1),
        ang(&p025, &p1),
        ang(&p10, &p025),
        dist(&p1, &trace[0].pose),
    );
    assert!(
        dist(&p10, &p1) < 1e-6,
        "10 ms vs 1 ms: {:.3e} m",
        dist(&p10, &p1)
    );
    assert!(
        dist(&p025, &p1) < 1e-6,
        "0.25 ms vs 1 ms: {:.3e} m",
        dist(&p025, &p1)
    );
    assert!(dist(&p10, &p025) < 1e-6);
}

/// The plant writes its outputs without feedthrough once per state (the
/// layer asks for them alone before the master sets the inputs, then for
/// all outputs): reading them first or only with all the outputs gives the
/// same values bit for bit, step after step.
#[test]
fn plant_state_outputs_read_first_or_with_all_are_the_same() {
    let p = plant();
    let b = p.binding();
    let state: Vec<u32> = ["pose", "velocity"]
        .iter()
        .flat_map(|n| p.array(n, 6))
        .chain(
            ["cable_length", "cable_speed", "winch_angle", "winch_speed"]
                .iter()
                .flat_map(|n| p.array(n, 8)),
        )
        .collect();
    let all: Vec<u32> = state
        .iter()
        .copied()
        .chain(p.array("acceleration", 6))
        .chain(p.array("tension", 8))
        .collect();
    let torque_vrs = p.array("torque", 8);
    let holding: Vec<f64> = (1..=8).map(|i| p.start(&format!("torque[{i}]"))).collect();
    let h = 1e-3;
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<u64>>();
    let run = |read_state_first: bool| -> Vec<Vec<u64>> {
        let i = RawInstance::ready(&p, &b);
        let mut trace = Vec::new();
        for k in 0..30 {
            if read_state_first {
                trace.push(bits(&i.reals(&state)));
            }
            let torque: Vec<f64> = (0..8)
                .map(|c| holding[c] + 2.0 * ((k * 8 + c) as f64).sin())
                .collect();
            assert_eq!(i.set_reals(&torque_vrs, &torque), Status::Ok);
            trace.push(bits(&i.reals(&all)));
            let t = k as f64 * h;
            assert!(i.do_step(t, h).is_success(), "{:?}", i.messages());
        }
        trace
    };
    let first = run(true);
    let with_all = run(false);
    for k in 0..30 {
        let (alone, then_all) = (&first[2 * k], &first[2 * k + 1]);
        assert_eq!(alone[..], then_all[..state.len()], "step {k}");
        assert_eq!(then_all, &with_all[k], "step {k}");
    }
    assert_ne!(with_all[0], with_all[29], "the plant did not move");
}

/// The sensors FMU with `delay_steps` and its effects set at initialization.
fn sensors_instance<'a>(
    fmu: &Fmu,
    b: &'a binding::Fmi2Binding,
    delay: i32,
    effects: bool,
) -> RawInstance<'a> {
    let i = RawInstance::new(fmu, b);
    assert_eq!(i.setup(0.0), Status::Ok);
    assert_eq!(i.enter_init(), Status::Ok);
    assert_eq!(
        i.set_integers(&[fmu.vr("delay_steps")], &[delay]),
        Status::Ok
    );
    if effects {
        let ints = [fmu.vr("counts_per_revolution"), fmu.vr("noise_seed")];
        assert_eq!(i.set_integers(&ints, &[1 << 18, 42]), Status::Ok);
        let noise: Vec<u32> = ["pose_noise", "velocity_noise"]
            .iter()
            .flat_map(|n| fmu.array(n, 6))
            .chain(
                ["winch_angle_noise", "winch_speed_noise"]
                    .iter()
                    .flat_map(|n| fmu.array(n, 8)),
            )
            .collect();
        assert_eq!(i.set_reals(&noise, &vec![1e-4; noise.len()]), Status::Ok);
    }
    assert!(i.exit_init().is_success(), "{:?}", i.messages());
    i
}

/// The 28 true inputs at step `n`: a different value per channel and step.
fn sensor_truth(n: usize) -> Vec<f64> {
    (0..28)
        .map(|c| 0.5 + ((n * 29 + c) as f64 * 0.013).sin())
        .collect()
}

/// Sets the inputs of step `n`, reads the outputs, steps: the outputs' bits per step.
fn sensor_run(fmu: &Fmu, i: &RawInstance, from: usize, steps: usize) -> Vec<Vec<u64>> {
    let inputs: Vec<u32> = fmu
        .vars
        .iter()
        .filter(|v| v.is_input())
        .map(|v| v.vr)
        .collect();
    let outputs: Vec<u32> = fmu
        .vars
        .iter()
        .filter(|v| v.is_output())
        .map(|v| v.vr)
        .collect();
    assert_eq!((inputs.len(), outputs.len()), (28, 28));
    (from..from + steps)
        .map(|n| {
            assert_eq!(i.set_reals(&inputs, &sensor_truth(n)), Status::Ok);
            let y = i.reals(&outputs).iter().map(|v| v.to_bits()).collect();
            assert!(
                i.do_step(n as f64 * 1e-3, 1e-3).is_success(),
                "{:?}",
                i.messages()
            );
            y
        })
        .collect()
}

/// Through the importer: the delayed outputs are the inputs of exactly
/// `delay` steps before (the first ones until then), bit for bit, in the
/// order of the variable table (inputs and outputs both pose, velocity,
/// winch_angle, winch_speed).
#[test]
fn sensors_delay_is_an_exact_shift_through_the_importer() {
    let fmu = sensors();
    let b = fmu.binding();
    for delay in [0, 1, 4] {
        let i = sensors_instance(&fmu, &b, delay, false);
        let out = sensor_run(&fmu, &i, 0, 30);
        for (n, y) in out.iter().enumerate() {
            let x: Vec<u64> = sensor_truth(n.saturating_sub(delay as usize))
                .iter()
                .map(|v| v.to_bits())
                .collect();
            assert_eq!(y, &x, "delay {delay}, step {n}");
        }
    }
}

/// The delay buffer, the sample count (hence the noise) and the encoder are
/// in the FMU state: get / set and serialize / deserialize reproduce the run.
#[test]
fn sensors_fmu_state_round_trip_bit_for_bit() {
    let fmu = sensors();
    let b = fmu.binding();
    let i = sensors_instance(&fmu, &b, 3, true);
    sensor_run(&fmu, &i, 0, 20);
    let (s, mut st) = i.get_state();
    assert_eq!(s, Status::Ok);
    let bytes = i.serialize(st).unwrap();
    let reference = sensor_run(&fmu, &i, 20, 30);
    assert_eq!(i.set_state(st), Status::Ok);
    assert_eq!(sensor_run(&fmu, &i, 20, 30), reference, "set FMU state");
    assert_eq!(i.free_state(&mut st), Status::Ok);

    let fresh = RawInstance::new(&fmu, &b);
    let (s, mut dst) = fresh.deserialize(&bytes);
    assert_eq!(s, Status::Ok);
    assert_eq!(
        fresh.serialize(dst).unwrap(),
        bytes,
        "serialize(deserialize(b)) != b"
    );
    assert_eq!(fresh.set_state(dst), Status::Ok);
    assert_eq!(
        sensor_run(&fmu, &fresh, 20, 30),
        reference,
        "deserialized FMU state"
    );
    assert_eq!(fresh.free_state(&mut dst), Status::Ok);
    // The effects are on: the outputs are not the inputs.
    let x: Vec<u64> = sensor_truth(17).iter().map(|v| v.to_bits()).collect();
    assert_ne!(reference[0], x);
}

/// Encoder feedback (`feedback` = 1) through both FMUs: on rigid cables the
/// forward kinematics of the winch angles is the plant's pose, so the loop
/// follows the pose-feedback loop to round-off; and its FMU state (the warm
/// start of the forward kinematics) round-trips bit for bit.
#[test]
fn encoder_feedback_follows_the_pose_and_its_state_round_trips() {
    let (p, c) = (plant(), controller());
    let encoders = [(c.vr("feedback"), 1)];
    let pose_loop = closed_loop(&p, &c, &Vec::new(), &Vec::new(), 0.01, 50);
    let mut lp = ClosedLoop::with_controller_integers(
        &p,
        &c,
        &Vec::new(),
        &Vec::new(),
        &encoders,
        "encoders",
    );
    let first = lp.run(0.01, 20);
    let saved = lp.save();
    let reference = lp.run(0.01, 30);
    // The trace of pose feedback, to round-off (the two loops differ by the
    // forward kinematics' error, some 1e-14 m, amplified by the gains).
    for (k, (a, b)) in pose_loop
        .iter()
        .zip(first.iter().take(20).chain(&reference))
        .enumerate()
    {
        for j in 0..6 {
            assert!(
                (a.pose[j] - b.pose[j]).abs() < 1e-9,
                "step {k}: pose[{j}] {} with pose feedback, {} with encoders",
                a.pose[j],
                b.pose[j]
            );
        }
    }
    lp.restore_with_fresh_controller(&c, &saved, "encoders_fresh");
    let again = lp.run(0.01, 30);
    assert!(
        same_bits(&reference, &again),
        "the encoder feedback's FMU state does not reproduce the run"
    );
}

/// The realistic robot through the three-FMU loop (plant -> sensors ->
/// controller, `realistic`): elastic and sagging cables, encoder feedback
/// with stretch compensation, quantised, noisy and one step late encoders.
/// Every instance's FMU state, restored in place and deserialized into fresh
/// instances, reproduces the run bit for bit (every output of the three
/// FMUs at every point); the sensors' state holds their delay line: with
/// the plant and the controller restored but not the sensors, the run
/// differs (the measurement the delay holds back is the wandered one).
#[test]
fn realistic_three_fmu_loop_state_round_trips_bit_for_bit() {
    const H: f64 = 1e-3;
    let (p, s, c) = (plant(), sensors(), controller());
    for cable_model in [1, 2] {
        let (pp, sp, cp) = realistic(&p, &s, &c, cable_model);
        let build = |name: &str| ClosedLoop::with((&p, &pp), Some((&s, &sp)), (&c, &cp), name);
        let mut lp = build("realistic");
        lp.run(H, 20);
        let saved = lp.save();
        let reference = lp.run(H, 30);
        let outputs = |f: &Fmu| f.vars.iter().filter(|v| v.is_output()).count();
        assert_eq!(
            reference[0].outputs.len(),
            outputs(&p) + outputs(&c) + outputs(&s)
        );
        // The loop is the one meant: the measured winch angle is a whole
        // count (2^18 per revolution, presets/sensors.txt) and differs from
        // the true one; the forward kinematics converges.
        let q = lp.sensors.as_mut().map(|i| {
            let mut x = [0.0; 2];
            i.get_real(
                &[s.vr("winch_angle[1]"), s.vr("measured_winch_angle[1]")],
                &mut x,
            )
            .unwrap();
            x
        });
        let [q_true, q_measured] = q.unwrap();
        let counts = q_measured / (2.0 * std::f64::consts::PI) * 262144.0;
        assert!((counts - counts.round()).abs() < 1e-6, "{counts} counts");
        assert_ne!(q_true.to_bits(), q_measured.to_bits());
        let mut fk = [0];
        lp.ctrl
            .get_integer(&[c.vr("forward_kinematics_status")], &mut fk)
            .unwrap();
        assert_eq!(
            fk[0], 0,
            "cable_model {cable_model}: forward kinematics status"
        );

        lp.restore(&saved);
        assert!(
            same_bits(&reference, &lp.run(H, 30)),
            "cable_model {cable_model}: set FMU state does not reproduce the run"
        );
        let mut fresh = ClosedLoop {
            plant: p.instantiate("fresh_plant"),
            ctrl: c.instantiate("fresh_controller"),
            sensors: Some(s.instantiate("fresh_sensors")),
            vrs: LoopVrs::with_sensors(&p, Some(&s), &c),
            time: 0.0,
        };
        fresh.restore_serialized(&saved);
        assert!(
            same_bits(&reference, &fresh.run(H, 30)),
            "cable_model {cable_model}: deserialized FMU states do not reproduce the run"
        );
        // The plant and the controller restored, the sensors given the state
        // of a loop started 1 cm away at the same time: the delay line holds
        // that loop's last measurement, and the run differs.
        let dx = Params::named(
            &p,
            &[("pose_start[1]", p.start("pose_start[1]") + 0.01)],
            &[],
            &[],
        );
        let mut other = ClosedLoop::with(
            (&p, &pp.clone().and(dx)),
            Some((&s, &sp)),
            (&c, &cp),
            "other",
        );
        other.run(H, 20);
        let other_saved = other.save();
        lp.plant.set_fmu_state(&saved.states[0]).ok().unwrap();
        lp.ctrl.set_fmu_state(&saved.states[1]).ok().unwrap();
        let sensors = lp.sensors.as_mut().unwrap();
        let st = sensors
            .deserialize_fmu_state(&other_saved.bytes[2])
            .unwrap();
        sensors.set_fmu_state(&st).ok().unwrap();
        lp.time = saved.time;
        assert!(
            !same_bits(&reference, &lp.run(H, 30)),
            "cable_model {cable_model}: the sensors' FMU state changes nothing"
        );
    }
}

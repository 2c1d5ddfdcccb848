//! Issue #6, bad inputs during stepping and physical faults.

use fmu_robustness::*;

use crate::common::*;

/// Every Real output, its bits.
fn output_bits(fmu: &Fmu, i: &RawInstance) -> Vec<u64> {
    let vrs: Vec<u32> = fmu
        .vars
        .iter()
        .filter(|v| v.is_output() && v.kind == Kind::Real)
        .map(|v| v.vr)
        .collect();
    i.reals(&vrs).iter().map(|v| v.to_bits()).collect()
}

/// Non-finite inputs are refused by fmi2SetReal with fmi2Discard (outside
/// the validity range of a Real, FMI 2.0 section 2.1.3; the message names
/// the variable): the state is kept, the outputs keep their values and
/// stepping goes on.
#[test]
fn non_finite_inputs_are_refused_and_outputs_stay_valid() {
    for fmu in Fmu::all() {
        let b = fmu.binding();
        let i = RawInstance::ready(&fmu, &b);
        assert!(i.do_step(0.0, 0.01).is_success());
        let before = output_bits(&fmu, &i);
        let inputs: Vec<&VarDesc> = fmu.vars.iter().filter(|v| v.is_input()).collect();
        for v in &inputs {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                assert_eq!(
                    i.set_reals(&[v.vr], &[bad]),
                    Status::Discard,
                    "{} = {bad}",
                    v.name
                );
                assert!(i.logged(&v.name), "{}: {:?}", v.name, i.messages());
            }
        }
        assert_eq!(output_bits(&fmu, &i), before, "{}: outputs changed", fmu.id);
        assert!(i.do_step(0.01, 0.01).is_success(), "{:?}", i.messages());
        eprintln!(
            "{}: non-finite values tried on {} inputs",
            fmu.id,
            inputs.len()
        );
    }
}

/// Absurd (finite) torques and disturbances: the plant's step is discarded
/// or refused with a message, the outputs stay the last valid ones, no NaN.
#[test]
fn absurd_plant_inputs_give_discard_or_error_and_keep_the_outputs() {
    let fmu = plant();
    let b = fmu.binding();
    let torque = fmu.array("torque", 8);
    let wd = fmu.array("wrench_disturbance", 6);
    let cases: Vec<(&str, u32, f64)> = vec![
        ("torque[1]", torque[0], 1e6),
        ("torque[1]", torque[0], -1e6),
        ("torque[3]", torque[2], 1e9),
        ("torque[8]", torque[7], 1e15),
        ("torque[1]", torque[0], 1e300),
        ("torque[2]", torque[1], f64::MAX),
        ("torque[5]", torque[4], -f64::MAX),
        ("wrench_disturbance[3]", wd[2], 1e8),
        ("wrench_disturbance[5]", wd[4], 1e9),
        ("wrench_disturbance[1]", wd[0], -1e300),
    ];
    for (name, vr, value) in cases {
        let i = RawInstance::ready(&fmu, &b);
        assert!(i.do_step(0.0, 0.01).is_success());
        let before = output_bits(&fmu, &i);
        assert_eq!(i.set_reals(&[vr], &[value]), Status::Ok);
        let s = i.do_step(0.01, 0.01);
        assert!(
            matches!(s, Status::Discard | Status::Error),
            "{name} = {value}: fmi2DoStep returned {s:?}"
        );
        let msgs = i.messages();
        assert!(
            msgs.iter().any(|m| m.starts_with("fmi2DoStep")),
            "{name} = {value}: no message: {msgs:?}"
        );
        // Outputs: the last valid ones (the absurd input is not taken into
        // account by the feedthrough outputs of a failed step either).
        let pose = fmu.array("pose", 6);
        let before_pose: Vec<u64> = before[..6].to_vec();
        let (gs, now) = i.get_reals(&pose);
        assert!(gs.is_success());
        assert_eq!(
            now.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            before_pose
        );
        let all: Vec<u32> = fmu
            .vars
            .iter()
            .filter(|v| v.is_output() && v.kind == Kind::Real)
            .map(|v| v.vr)
            .collect();
        let (_, vals) = i.get_reals(&all);
        assert!(
            vals.iter().all(|v| v.is_finite() || *v == -12345.0),
            "{name}: NaN returned"
        );
        eprintln!("plant {name} = {value:e}: {s:?}: {}", msgs.last().unwrap());
    }
}

/// Absurd (finite) measurements to the controller: a step is discarded or
/// refused with a message; a get never returns a NaN (buffer untouched).
#[test]
fn absurd_controller_inputs_never_give_nan() {
    let fmu = controller();
    let b = fmu.binding();
    let torque = fmu.array("torque", 8);
    for (name, value) in [
        ("velocity[1]", 1e300),
        ("velocity[4]", 1e150),
        ("velocity[2]", -1e200),
        ("pose[1]", 1e300),
    ] {
        let i = RawInstance::ready(&fmu, &b);
        assert!(i.do_step(0.0, 0.01).is_success());
        let last = i.reals(&torque);
        assert_eq!(i.set_reals(&[fmu.vr(name)], &[value]), Status::Ok);
        let (gs, now) = i.get_reals(&torque);
        assert!(
            now.iter().all(|v| v.is_finite()),
            "{name} = {value}: {gs:?} {now:?}"
        );
        if gs.is_success() {
            assert_eq!(now, last, "{name}: outputs are not the last valid ones");
        }
        let s = i.do_step(0.01, 0.01);
        assert!(
            matches!(s, Status::Discard | Status::Error),
            "{name} = {value}: {s:?}"
        );
        let (_, after) = i.get_reals(&torque);
        assert!(after.iter().all(|v| v.is_finite()));
        eprintln!(
            "controller {name} = {value:e}: get {gs:?}, step {s:?}: {:?}",
            i.messages().last()
        );
    }
}

/// A wrench the cables cannot produce: the controller saturates the
/// tensions inside \[t_min, t_max\], reports it in tension_status and logs a warning.
#[test]
fn infeasible_wrench_is_saturated_reported_and_warned() {
    let fmu = controller();
    let b = fmu.binding();
    let i = RawInstance::new(&fmu, &b);
    assert_eq!(i.setup(0.0), Status::Ok);
    assert_eq!(i.enter_init(), Status::Ok);
    // 8 cables at most 50 N cannot hold a 79 kg platform.
    assert_eq!(i.set_reals(&[fmu.vr("t_max")], &[50.0]), Status::Ok);
    assert!(i.exit_init().is_success());
    let (t_min, t_max) = (i.real(fmu.vr("t_min")), i.real(fmu.vr("t_max")));
    let tensions = i.reals(&fmu.array("tension_command", 8));
    assert_eq!(
        i.integer(fmu.vr("tension_status")),
        1,
        "status must be 'saturated'"
    );
    assert!(i.real(fmu.vr("wrench_residual")) > 0.0);
    for t in &tensions {
        assert!(
            *t >= t_min - 1e-9 && *t <= t_max + 1e-9,
            "tension {t} outside [{t_min}, {t_max}]"
        );
    }
    assert!(i.logged("not feasible"), "{:?}", i.messages());
    assert!(
        i.log.records().iter().any(|r| r.status == 1),
        "no warning status in the log"
    );
    assert!(i.do_step(0.0, 0.01).is_success());
}

/// A cable that would go slack in the plant: indicator and warning.
#[test]
fn slack_cable_is_indicated_and_warned() {
    let fmu = plant();
    let b = fmu.binding();
    let i = RawInstance::ready(&fmu, &b);
    assert_eq!(i.integer(fmu.vr("slack_cables")), 0);
    let torque = fmu.array("torque", 8);
    let mut t = i.reals(&torque);
    t[0] = 1e3; // wind cable 1 hard: others would have to push
    assert_eq!(i.set_reals(&torque, &t), Status::Ok);
    let slack = i.integer(fmu.vr("slack_cables"));
    assert!(slack > 0, "slack_cables = {slack}");
    let tension = i.reals(&fmu.array("tension", 8));
    assert_eq!(tension.iter().filter(|&&x| x < 0.0).count() as i32, slack);
    assert!(i.logged("would go slack"), "{:?}", i.messages());
    assert!(i.do_step(0.0, 0.01).is_success());
}

/// A cable that hovers at zero tension (slack and taut at alternate steps) is
/// one episode and one warning; after the quiet time taut, a new one.
#[test]
fn a_cable_hovering_at_zero_tension_is_warned_once_per_episode() {
    let fmu = plant();
    let b = fmu.binding();
    let i = RawInstance::ready(&fmu, &b);
    let torque = fmu.array("torque", 8);
    let slack_cables = fmu.vr("slack_cables");
    let taut = i.reals(&torque);
    let mut slack = taut.clone();
    slack[0] = 1e3;
    let warnings = |i: &RawInstance| {
        i.messages()
            .iter()
            .filter(|m| m.contains("would go slack"))
            .count()
    };
    let h = 1e-3;
    let mut t = 0.0;
    let step_with = |input: &[f64], t: &mut f64| {
        assert_eq!(i.set_reals(&torque, input), Status::Ok);
        let n = i.integer(slack_cables);
        assert!(i.do_step(*t, h).is_success());
        *t += h;
        n
    };
    for k in 0..40 {
        let slack_now = step_with(if k % 2 == 0 { &slack } else { &taut }, &mut t) > 0;
        assert_eq!(slack_now, k % 2 == 0, "step {k}");
    }
    assert_eq!(warnings(&i), 1, "{:?}", i.messages());
    // Taut for longer than the quiet time (0.1 s, cogiro_plant's
    // SLACK_QUIET_TIME): the next slack point warns again.
    for _ in 0..110 {
        assert_eq!(step_with(&taut, &mut t), 0);
    }
    assert!(step_with(&slack, &mut t) > 0);
    assert_eq!(warnings(&i), 2, "{:?}", i.messages());
}

/// Near the Euler-angle singularity: a clear error, before the maths breaks.
#[test]
fn near_singular_orientation_is_a_clear_error() {
    // Plant: a pitching moment drives theta towards 90 deg.
    let fmu = plant();
    let b = fmu.binding();
    let i = RawInstance::ready(&fmu, &b);
    let wd = fmu.array("wrench_disturbance", 6);
    assert_eq!(i.set_reals(&[wd[4]], &[1e5]), Status::Ok);
    let mut status = Status::Ok;
    let mut last_pose = Vec::new();
    for k in 0..500 {
        status = i.do_step(k as f64 * 0.01, 0.01);
        if !status.is_success() {
            break;
        }
        last_pose = i.reals(&fmu.array("pose", 6));
    }
    assert!(
        matches!(status, Status::Error | Status::Discard),
        "{status:?}"
    );
    let msgs = i.messages().join(" | ");
    assert!(
        msgs.contains("singularity") || msgs.contains("workspace"),
        "{msgs}"
    );
    let (_, pose) = i.get_reals(&fmu.array("pose", 6));
    assert!(pose.iter().all(|v| v.is_finite()));
    assert_eq!(pose, last_pose);

    // Controller: a measured pose at theta = 89.9 deg.
    let fmu = controller();
    let b = fmu.binding();
    let i = RawInstance::ready(&fmu, &b);
    let torque = fmu.array("torque", 8);
    let before = i.reals(&torque);
    assert_eq!(
        i.set_reals(&[fmu.vr("pose[5]")], &[89.9f64.to_radians()]),
        Status::Ok
    );
    let (gs, now) = i.get_reals(&torque);
    assert!(gs.is_success());
    assert_eq!(now, before, "outputs must keep their last valid values");
    assert_eq!(i.do_step(0.0, 0.01), Status::Error);
    assert!(
        i.logged("pose[5]") && i.logged("singularity"),
        "{:?}",
        i.messages()
    );
}

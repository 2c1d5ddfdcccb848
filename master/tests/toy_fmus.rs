//! The master against two small C FMUs shaped like the CoGiRo loop.

mod common;

use cogiro_cosim::{parse_connections, Coupling, Error, Preset, Recorder, System, Value, VarRef};

fn toy_system() -> Option<(tempfile::TempDir, System)> {
    let (dir, plant, controller) = common::toy_pair()?;
    let mut sys = System::new();
    sys.add_fmu("plant", &plant).unwrap();
    sys.add_fmu("controller", &controller).unwrap();
    Some((dir, sys))
}

const LOOP: &str = "plant.pose -> controller.pose\nplant.velocity -> controller.velocity\ncontroller.torque -> plant.torque\n";

#[test]
fn gauss_seidel_matches_hand_written_loop() {
    let Some((_dir, mut sys)) = toy_system() else {
        return;
    };
    sys.add_connections(&parse_connections(LOOP, "loop").unwrap())
        .unwrap();
    // Level 0: plant pose/velocity (no feedthrough); level 1: controller torque.
    let levels = sys.exchange_levels().unwrap();
    assert_eq!(levels.len(), 2);
    assert!(levels[0].iter().all(|c| c.from.instance == "plant"));
    assert!(levels[1].iter().all(|c| c.from.instance == "controller"));

    let h = 1e-3;
    sys.run(0.5, h, |_, _| Ok(())).unwrap();
    let rec = sys.recorder();
    assert_eq!(rec.len(), 501);
    assert_eq!(rec.columns()[0], "time");
    assert!(rec.columns().iter().any(|c| c == "plant.pose[1]"));
    assert!(rec
        .columns()
        .iter()
        .any(|c| c == "controller.tension_status"));

    // Same scheme by hand: u_k = -(kp x_k + kd v_k); explicit Euler in the plant.
    let (m, kp, kd) = (2.0, 40.0, 12.0);
    let (mut x, mut v) = ([0.5f64, -0.25], [0.0f64; 2]);
    let px = rec.column("plant.pose[1]").unwrap();
    let py = rec.column("plant.pose[2]").unwrap();
    let tq = rec.column("controller.torque[1]").unwrap();
    let ten = rec.column("plant.tension[1]").unwrap();
    for k in 0..rec.len() {
        assert!(
            (px[k] - x[0]).abs() < 1e-12,
            "step {k}: {} vs {}",
            px[k],
            x[0]
        );
        assert!((py[k] - x[1]).abs() < 1e-12);
        let u = [-(kp * x[0] + kd * v[0]), -(kp * x[1] + kd * v[1])];
        assert!((tq[k] - u[0]).abs() < 1e-12);
        // tension has feedthrough from torque: consistent at the same point.
        assert_eq!(ten[k], tq[k]);
        for i in 0..2 {
            let (xo, vo) = (x[i], v[i]);
            x[i] = xo + h * vo;
            v[i] = vo + h * u[i] / m;
        }
    }
    let t = rec.time();
    assert_eq!(t[0], 0.0);
    assert_eq!(*t.last().unwrap(), 0.5);
    sys.terminate().unwrap();
}

#[test]
fn start_values_presets_and_types() {
    let Some((dir, mut sys)) = toy_system() else {
        return;
    };
    sys.add_connections(&parse_connections(LOOP, "loop").unwrap())
        .unwrap();
    let preset_path = dir.path().join("ctrl.txt");
    std::fs::write(
        &preset_path,
        "# gains\nkp = 0\nkd = 0\nmode = 2\nenabled = true\n",
    )
    .unwrap();
    sys.apply_preset("controller", &Preset::load(&preset_path).unwrap())
        .unwrap();
    sys.apply_preset(
        "plant",
        &Preset::parse("pose0 = [1.5, 2]\nfrozen = false", "p").unwrap(),
    )
    .unwrap();
    sys.set_start("plant", "mass", 3).unwrap(); // Integer accepted for a Real
    sys.run(0.01, 1e-3, |_, _| Ok(())).unwrap();
    // No control force: the plant stays at its (preset) start.
    assert_eq!(sys.get("plant", "pose[1]").unwrap(), Value::Real(1.5));
    assert_eq!(sys.get("plant", "pose[2]").unwrap(), Value::Real(2.0));
    assert_eq!(sys.get("controller", "mode").unwrap(), Value::Integer(2));
    assert_eq!(
        sys.get("controller", "enabled").unwrap(),
        Value::Boolean(true)
    );
    assert_eq!(sys.get("plant", "mass").unwrap(), Value::Real(3.0));

    // Errors name the file and line / the variable.
    let bad = Preset::parse("kp = 1\nnope = 3\n", "bad.txt").unwrap();
    let Some((_d2, mut sys2)) = toy_system() else {
        return;
    };
    let e = sys2
        .apply_preset("controller", &bad)
        .unwrap_err()
        .to_string();
    assert!(e.contains("bad.txt:2") && e.contains("nope"), "{e}");
    let e = sys2
        .set_start_text("controller", "mode", "1.5")
        .unwrap_err()
        .to_string();
    assert!(e.contains("not an integer"), "{e}");
    let e = sys2
        .set_start_text("controller", "torque[1]", "1")
        .unwrap_err()
        .to_string();
    assert!(e.contains("output"), "{e}");
    let e = sys2.apply_preset(
        "plant",
        &Preset::parse("pose0 = [1, 2, 3]", "q.txt").unwrap(),
    );
    assert!(e.unwrap_err().to_string().contains("q.txt:1"));
}

#[test]
fn connection_errors_are_clear() {
    let Some((_dir, mut sys)) = toy_system() else {
        return;
    };
    let e = sys.connect(
        VarRef::new("plant", "posex"),
        VarRef::new("controller", "pose[1]"),
    );
    assert!(matches!(e, Err(Error::UnknownVariable { ref var, .. }) if var == "posex"));
    let e = sys.connect(
        VarRef::new("robot", "pose"),
        VarRef::new("controller", "pose"),
    );
    assert!(e
        .unwrap_err()
        .to_string()
        .contains("unknown FMU instance 'robot'"));
    let e = sys.connect(
        VarRef::new("plant", "pose"),
        VarRef::new("controller", "velocity[1]"),
    );
    assert!(matches!(
        e,
        Err(Error::ArraySizeMismatch {
            n_from: 2,
            n_to: 1,
            ..
        })
    ));
    let e = sys.connect(
        VarRef::new("plant", "slack_cables"),
        VarRef::new("controller", "pose[1]"),
    );
    assert!(matches!(e, Err(Error::TypeMismatch { .. })));
    let e = sys.connect(
        VarRef::new("controller", "pose[1]"),
        VarRef::new("plant", "torque[1]"),
    );
    assert!(matches!(e, Err(Error::Causality { .. })));
    sys.connect(
        VarRef::new("plant", "pose[1]"),
        VarRef::new("controller", "pose[1]"),
    )
    .unwrap();
    let e = sys.connect(
        VarRef::new("plant", "pose[2]"),
        VarRef::new("controller", "pose[1]"),
    );
    assert!(matches!(e, Err(Error::InputConnectedTwice { .. })));
}

#[test]
fn algebraic_loop_is_refused() {
    let Some((_dir, mut sys)) = toy_system() else {
        return;
    };
    // tension depends on torque, torque depends on pose: a feedthrough cycle.
    let text = "plant.tension -> controller.pose\ncontroller.torque -> plant.torque\n";
    sys.add_connections(&parse_connections(text, "loop").unwrap())
        .unwrap();
    let e = sys.initialize().unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, Error::AlgebraicLoop { .. }), "{msg}");
    assert!(
        msg.contains("plant.tension[1]") && msg.contains("controller.torque[1]"),
        "{msg}"
    );
}

#[test]
fn fmu_error_stops_run_with_instance_and_call() {
    let Some((_dir, mut sys)) = toy_system() else {
        return;
    };
    sys.set_start("plant", "mass", -1.0).unwrap();
    let e = sys.run(0.1, 1e-3, |_, _| Ok(())).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("plant") && msg.contains("fmi2DoStep") && msg.contains("Discard"),
        "{msg}"
    );
}

#[test]
fn recording_selection_interval_csv_and_reset() {
    let Some((dir, mut sys)) = toy_system() else {
        return;
    };
    sys.add_connections(&parse_connections(LOOP, "loop").unwrap())
        .unwrap();
    sys.record(&[
        VarRef::new("plant", "pose"),
        VarRef::new("controller", "tension_status"),
    ])
    .unwrap();
    sys.set_record_interval(10);
    let mut seen = 0;
    sys.run(0.105, 1e-3, |_, p| {
        seen = p.step;
        assert_eq!(p.total_steps, 105);
        Ok(())
    })
    .unwrap();
    assert_eq!(seen, 105);
    let rec = sys.recorder();
    assert_eq!(
        rec.columns(),
        [
            "time",
            "plant.pose[1]",
            "plant.pose[2]",
            "controller.tension_status"
        ]
    );
    // t0, every 10th step, and the final point.
    assert_eq!(rec.len(), 1 + 10 + 1);
    assert_eq!(rec.last_row().unwrap()[0], 0.105);
    let csv = dir.path().join("out/run.csv");
    rec.save_csv(&csv).unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time,plant.pose[1],plant.pose[2],controller.tension_status"
    );
    let first: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|s| s.parse().unwrap())
        .collect();
    assert_eq!(first, rec.row(0).unwrap());

    // Reset and run again from the start: same result.
    let before = rec.column("plant.pose[1]").unwrap();
    sys.terminate().unwrap();
    sys.reset().unwrap();
    sys.take_recorder();
    sys.run(0.105, 1e-3, |_, _| Ok(())).unwrap();
    assert_eq!(sys.recorder().column("plant.pose[1]").unwrap(), before);
}

/// The monitored values equal what `get` reads at every point, recorded or
/// not; recorded columns taken from the exchange (pose) or the monitor
/// (tension, slack_cables) equal the values read at the recorded points.
/// With Jacobi too, where the exchange reads the controller's torque before
/// it sets the pose the torque depends on (so it must be read again).
#[test]
fn monitor_every_point_and_recorded_copies() {
    monitor_and_copies(Coupling::GaussSeidel);
    monitor_and_copies(Coupling::Jacobi);
}

fn monitor_and_copies(coupling: Coupling) {
    let Some((_dir, mut sys)) = toy_system() else {
        return;
    };
    sys.set_coupling(coupling).unwrap();
    sys.add_connections(&parse_connections(LOOP, "loop").unwrap())
        .unwrap();
    sys.monitor(&[
        VarRef::new("plant", "tension"),
        VarRef::new("plant", "slack_cables"),
        VarRef::new("controller", "torque[2]"),
    ])
    .unwrap();
    sys.record(&[
        VarRef::new("plant", "pose"),
        VarRef::new("plant", "tension[2]"),
        VarRef::new("plant", "slack_cables"),
        VarRef::new("plant", "velocity[1]"),
    ])
    .unwrap();
    sys.set_record_interval(7);
    let mut expected_rows = Vec::new();
    let mut points = 0;
    sys.run(0.1, 1e-3, |sys, p| {
        let names = [
            ("plant", "tension[1]"),
            ("plant", "tension[2]"),
            ("plant", "slack_cables"),
            ("controller", "torque[2]"),
        ];
        let read: Vec<f64> = names
            .iter()
            .map(|(i, v)| sys.get(i, v).unwrap().as_f64())
            .collect();
        assert_eq!(sys.monitored(), read, "t = {}", p.time);
        assert!(
            read[0] != 0.0,
            "the tension moves: the test compares something"
        );
        if p.step % 7 == 0 || p.step == p.total_steps {
            let mut row = vec![p.time];
            for v in [
                "pose[1]",
                "pose[2]",
                "tension[2]",
                "slack_cables",
                "velocity[1]",
            ] {
                row.push(sys.get("plant", v).unwrap().as_f64());
            }
            expected_rows.push(row);
        }
        points += 1;
        Ok(())
    })
    .unwrap();
    assert_eq!(points, 101);
    let rows: Vec<Vec<f64>> = sys.recorder().rows().map(<[f64]>::to_vec).collect();
    assert_eq!(rows.len(), 1 + 14 + 1);
    assert_eq!(rows, expected_rows);
}

/// One Jacobi run of the toy loop for `stop` s at 1 ms, every point recorded.
fn jacobi_run(stop: f64) -> Option<(tempfile::TempDir, Recorder)> {
    let (dir, mut sys) = toy_system()?;
    sys.add_connections(&parse_connections(LOOP, "loop").unwrap())
        .unwrap();
    sys.set_coupling(Coupling::Jacobi).unwrap();
    assert_eq!(
        sys.exchange_levels().unwrap().len(),
        1,
        "one level: all reads, then all sets"
    );
    sys.run(stop, 1e-3, |_, _| Ok(())).unwrap();
    sys.terminate().unwrap();
    Some((dir, sys.take_recorder()))
}

/// Jacobi against a hand derivation of the scheme on the toy loop (explicit
/// Euler plant x' = v, v' = a/m; PD controller u(x, v) = -(kp x + kd v)
/// with direct feedthrough). After initialization the exchange has passed
/// on u(x_0, v_0); then at each step both FMUs step with the inputs they
/// hold, and the exchange reads the torque before it sets the new pose: the
/// plant integrates a_0 = u(x_0, v_0) over the first step and
/// a_k = u(x_{k-1}, v_{k-1}) over step k >= 1, one step behind
/// Gauss-Seidel. Recorded after the exchange: the plant's tension (= the
/// torque input it holds) is a_k, the controller's torque (its inputs now
/// hold x_k) is u(x_k, v_k).
#[test]
fn jacobi_lags_one_step_as_derived_by_hand() {
    let Some((_dir, rec)) = jacobi_run(0.5) else {
        return;
    };
    assert_eq!(rec.len(), 501);
    let (m, kp, kd, h) = (2.0, 40.0, 12.0, 1e-3);
    let u = |x: [f64; 2], v: [f64; 2]| [-(kp * x[0] + kd * v[0]), -(kp * x[1] + kd * v[1])];
    let (mut x, mut v) = ([0.5f64, -0.25], [0.0f64; 2]);
    let mut held = u(x, v);
    let col = |n: &str| rec.column(n).unwrap();
    let (px, py, vx) = (
        col("plant.pose[1]"),
        col("plant.pose[2]"),
        col("plant.velocity[1]"),
    );
    let (tq, ten) = (col("controller.torque[1]"), col("plant.tension[1]"));
    for k in 0..rec.len() {
        assert!(
            (px[k] - x[0]).abs() < 1e-12,
            "step {k}: {} vs {}",
            px[k],
            x[0]
        );
        assert!((py[k] - x[1]).abs() < 1e-12, "step {k}");
        assert!((vx[k] - v[0]).abs() < 1e-12, "step {k}");
        assert!((ten[k] - held[0]).abs() < 1e-12, "step {k}: applied torque");
        assert!(
            (tq[k] - u(x, v)[0]).abs() < 1e-12,
            "step {k}: torque after the exchange"
        );
        let next_held = u(x, v);
        for i in 0..2 {
            let (xo, vo) = (x[i], v[i]);
            x[i] = xo + h * vo;
            v[i] = vo + h * held[i] / m;
        }
        held = next_held;
    }
}

/// Jacobi and Gauss-Seidel agree while the lag has not reached the pose
/// (x_1 and x_2 do not depend on the second torque), then differ.
#[test]
fn jacobi_differs_from_gauss_seidel_after_two_steps() {
    let Some((_dir, jac)) = jacobi_run(0.05) else {
        return;
    };
    let Some((_d, mut sys)) = toy_system() else {
        return;
    };
    sys.add_connections(&parse_connections(LOOP, "loop").unwrap())
        .unwrap();
    sys.run(0.05, 1e-3, |_, _| Ok(())).unwrap();
    let gs = sys.recorder();
    let (pj, pg) = (
        jac.column("plant.pose[1]").unwrap(),
        gs.column("plant.pose[1]").unwrap(),
    );
    assert_eq!(pj[..3], pg[..3]);
    assert!(pj[3..].iter().zip(&pg[3..]).all(|(a, b)| a != b));
}

/// Two Jacobi runs give the same series bit for bit.
#[test]
fn jacobi_is_deterministic() {
    let (Some((_a, first)), Some((_b, second))) = (jacobi_run(0.3), jacobi_run(0.3)) else {
        return;
    };
    assert_eq!(first.columns(), second.columns());
    let bits = |r: &Recorder| -> Vec<u64> { r.rows().flatten().map(|x| x.to_bits()).collect() };
    assert_eq!(bits(&first), bits(&second));
}

/// Jacobi needs no exchange order: a feedthrough cycle, refused by
/// Gauss-Seidel, runs (each FMU sees the other's outputs one step late).
#[test]
fn jacobi_runs_an_algebraic_loop() {
    let Some((_dir, mut sys)) = toy_system() else {
        return;
    };
    let text = "plant.tension -> controller.pose\ncontroller.torque -> plant.torque\n";
    sys.add_connections(&parse_connections(text, "loop").unwrap())
        .unwrap();
    sys.set_coupling(Coupling::Jacobi).unwrap();
    sys.run(0.01, 1e-3, |_, _| Ok(())).unwrap();
    assert_eq!(sys.recorder().len(), 11);
}

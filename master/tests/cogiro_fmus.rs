//! The default CoGiRo loop on the real FMUs (`build/fmus`, required).

mod common;

use cogiro_cosim::{cogiro, System};

#[test]
fn default_loop_half_second_at_1ms() {
    let (plant, controller) = common::require_cogiro_fmus();
    let mut sys = System::new();
    sys.add_fmu("plant", &plant).unwrap();
    sys.add_fmu("controller", &controller).unwrap();
    cogiro::connect_loop(&mut sys).unwrap();
    // The controller's feedback starts at 0 (pose): no encoder connections.
    assert_eq!(sys.connections().len(), 20);
    let levels = sys.exchange_levels().unwrap();
    assert!(
        levels[0].iter().all(|c| c.from.instance == "plant"),
        "{levels:?}"
    );
    sys.run(0.5, 1e-3, |_, _| Ok(())).unwrap();
    let rec = sys.recorder();
    assert_eq!(rec.len(), 501);
    for (k, row) in rec.rows().enumerate() {
        for (j, v) in row.iter().enumerate() {
            assert!(v.is_finite(), "row {k}: {} = {v}", rec.columns()[j]);
        }
    }
    for i in 1..=6 {
        let p = rec.column(&format!("plant.pose[{i}]")).unwrap();
        let drift = p.iter().map(|x| (x - p[0]).abs()).fold(0.0, f64::max);
        // Near its start: position components within 5 cm / 0.05 rad in 0.5 s.
        assert!(drift < 0.05, "plant.pose[{i}] moved {drift} from {}", p[0]);
    }
    sys.terminate().unwrap();
}

/// With the controller's feedback set to 1 (a preset or --set), the loop
/// carries the encoders instead of the pose; on the rigid plant the forward
/// kinematics recover the pose, so the run follows the pose-feedback one.
#[test]
fn encoder_feedback_start_value_selects_the_encoder_loop() {
    let (plant, controller) = common::require_cogiro_fmus();
    let run = |feedback: i32| {
        let mut sys = System::new();
        sys.add_fmu("plant", &plant).unwrap();
        sys.add_fmu("controller", &controller).unwrap();
        assert_eq!(
            sys.start_value("controller", "feedback").unwrap(),
            Some(cogiro_cosim::Value::Integer(0))
        );
        sys.set_start("controller", "feedback", feedback).unwrap();
        assert_eq!(
            sys.start_value("controller", "feedback").unwrap(),
            Some(cogiro_cosim::Value::Integer(feedback))
        );
        cogiro::connect_loop(&mut sys).unwrap();
        let conns = sys.connections();
        let encoders = conns.iter().any(|c| c.to.var == "winch_angle[8]");
        let pose = conns.iter().any(|c| c.to.var == "pose[1]");
        assert_eq!(
            (conns.len(), encoders, pose),
            if feedback == 1 {
                (24, true, false)
            } else {
                (20, false, true)
            }
        );
        sys.run(0.2, 1e-3, |_, _| Ok(())).unwrap();
        let poses: Vec<Vec<f64>> = (1..=6)
            .map(|i| sys.recorder().column(&format!("plant.pose[{i}]")).unwrap())
            .collect();
        sys.terminate().unwrap();
        poses
    };
    let (by_pose, by_encoders) = (run(0), run(1));
    for (i, (a, b)) in by_pose.iter().zip(&by_encoders).enumerate() {
        let gap = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        assert!(
            gap < 1e-6,
            "plant.pose[{}]: the encoder loop is {gap} away",
            i + 1
        );
    }
}

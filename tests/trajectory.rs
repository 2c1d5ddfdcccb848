//! Tests of the quintic point-to-point trajectory of Tables 4-5.

use cogiro::preset::{cogiro_trajectory, TrajectorySpec};
use cogiro::trajectory::{minimal_duration, Trajectory, TrajectoryError};
use nalgebra::Vector6;

fn paper() -> Trajectory {
    Trajectory::new(&cogiro_trajectory()).expect("Table 4 is valid")
}

#[test]
fn prints_duration_and_payload_instants() {
    let traj = paper();
    let spec = cogiro_trajectory();
    assert_eq!(traj.segment_durations().len(), spec.poses.len() - 1);
    println!("segment durations [s]: {:?}", traj.segment_durations());
    for k in 0..spec.poses.len() {
        println!("arrival at x{k}: {:.6} s", traj.arrival_time(k));
    }
    println!("total duration: {:.6} s", traj.duration());
    println!(
        "x3 (payload attach) reached at {:.6} s",
        traj.arrival_time(3)
    );
    println!(
        "x6 (payload release) reached at {:.6} s",
        traj.arrival_time(6)
    );
    // The issue expects about 110 s for the whole task.
    assert!(
        (100.0..120.0).contains(&traj.duration()),
        "duration {}",
        traj.duration()
    );
    assert_eq!(traj.arrival_time(0), 0.0);
    let sum: f64 = traj.segment_durations().iter().sum();
    assert!((sum - traj.duration()).abs() < 1e-12);
    // Hand check of segment 0 (dz = 1 m, acceleration-bound): T = sqrt(10/sqrt(3) / 0.1).
    let t0 = (10.0 / 3f64.sqrt() / 0.1).sqrt();
    assert!((traj.segment_durations()[0] - t0).abs() < 1e-12);
}

#[test]
fn poses_reached_at_rest_at_arrival_times() {
    let traj = paper();
    let spec = cogiro_trajectory();
    for (k, pose) in spec.poses.iter().enumerate() {
        let s = traj.sample(traj.arrival_time(k));
        assert!((s.position - pose).amax() < 1e-12, "pose {k}");
        assert!(s.velocity.amax() < 1e-12, "velocity at pose {k}");
        assert!(s.acceleration.amax() < 1e-12, "acceleration at pose {k}");
    }
    // Held before the start and after the end.
    let before = traj.sample(-5.0);
    assert_eq!(before.position, spec.poses[0]);
    assert_eq!(before.velocity, Vector6::zeros());
    let nan = traj.sample(f64::NAN);
    assert_eq!(nan.position, spec.poses[0]);
    let after = traj.sample(traj.duration() + 10.0);
    assert_eq!(after.position, *spec.poses.last().unwrap());
    assert_eq!(after.acceleration, Vector6::zeros());
}

#[test]
fn continuous_at_segment_joints() {
    let traj = paper();
    let eps = 1e-7;
    for k in 1..traj.segment_durations().len() {
        let t = traj.arrival_time(k);
        let a = traj.sample(t - eps);
        let b = traj.sample(t + eps);
        assert!(
            (a.position - b.position).amax() < 1e-9,
            "position jump at x{k}"
        );
        assert!(
            (a.velocity - b.velocity).amax() < 1e-6,
            "velocity jump at x{k}"
        );
        // s'' ~ 60 tau near a rest point: |x_ddot| <= 60 eps / T^2 |dq| << 1e-5.
        assert!(
            (a.acceleration - b.acceleration).amax() < 1e-5,
            "acceleration jump at x{k}"
        );
        assert!(a.velocity.amax() < 1e-6 && b.velocity.amax() < 1e-6);
    }
}

#[test]
fn limits_respected_and_reached_on_every_segment() {
    let spec = cogiro_trajectory();
    let traj = paper();
    let kv = spec.max_velocity;
    let ka = spec.max_acceleration;
    let n_samples = 2000;
    let tau_acc = 0.5 - 3f64.sqrt() / 6.0;
    for (k, &duration) in traj.segment_durations().iter().enumerate() {
        assert!(duration > 0.0, "Table 4 has no repeated pose");
        let start = traj.arrival_time(k);
        // Dense sampling: never above the limits.
        for i in 0..=n_samples {
            let s = traj.sample(start + duration * i as f64 / n_samples as f64);
            for j in 0..6 {
                assert!(
                    s.velocity[j].abs() <= kv[j] * (1.0 + 1e-9),
                    "seg {k} dof {j} velocity"
                );
                assert!(
                    s.acceleration[j].abs() <= ka[j] * (1.0 + 1e-9),
                    "seg {k} dof {j} acceleration"
                );
            }
        }
        // Minimality: at the analytic peaks one limit is reached within 1e-9.
        let v = traj.sample(start + 0.5 * duration).velocity;
        let a = traj.sample(start + tau_acc * duration).acceleration;
        let usage = (0..6)
            .map(|j| (v[j].abs() / kv[j]).max(a[j].abs() / ka[j]))
            .fold(0.0, f64::max);
        assert!(
            (usage - 1.0).abs() < 1e-9,
            "segment {k} uses {usage} of its limits"
        );
    }
}

#[test]
fn finite_differences_match_derivatives() {
    let traj = paper();
    let h = 1e-4;
    let n = 3000;
    for i in 1..n {
        let t = traj.duration() * i as f64 / n as f64;
        let (m, c, p) = (traj.sample(t - h), traj.sample(t), traj.sample(t + h));
        let fd_v = (p.position - m.position) / (2.0 * h);
        let fd_a = (p.velocity - m.velocity) / (2.0 * h);
        // Central differences: error O(h^2 x''') ~ 1e-8 * jerk, jerk <= 60 |dq|/T^3 < 1.
        assert!((fd_v - c.velocity).amax() < 1e-7, "velocity at t = {t}");
        assert!(
            (fd_a - c.acceleration).amax() < 1e-7,
            "acceleration at t = {t}"
        );
    }
}

#[test]
fn repeated_pose_gives_zero_duration_segment() {
    let mut spec = cogiro_trajectory();
    let p1 = spec.poses[1];
    spec.poses.insert(2, p1);
    let traj = Trajectory::new(&spec).unwrap();
    assert_eq!(traj.segment_durations()[1], 0.0);
    assert_eq!(traj.arrival_time(1), traj.arrival_time(2));
    let reference = paper();
    assert!((traj.duration() - reference.duration()).abs() < 1e-12);
    for i in 0..=5000 {
        let t = -1.0 + (traj.duration() + 2.0) * i as f64 / 5000.0;
        let (a, b) = (traj.sample(t), reference.sample(t));
        assert!(a
            .position
            .iter()
            .chain(a.velocity.iter())
            .chain(a.acceleration.iter())
            .all(|v| v.is_finite()));
        assert!((a.position - b.position).amax() < 1e-12);
        assert!((a.velocity - b.velocity).amax() < 1e-12);
    }
    let s = traj.sample(traj.arrival_time(2));
    assert!((s.position - p1).amax() < 1e-12);
    // All poses equal: zero total duration, constant sample.
    let still = TrajectorySpec {
        poses: vec![p1; 3],
        ..cogiro_trajectory()
    };
    let traj = Trajectory::new(&still).unwrap();
    assert_eq!(traj.duration(), 0.0);
    assert_eq!(traj.sample(0.0).position, p1);
    assert_eq!(traj.sample(1.0).velocity, Vector6::zeros());
}

#[test]
fn invalid_specs_are_errors() {
    let base = cogiro_trajectory();
    let one = TrajectorySpec {
        poses: vec![base.poses[0]],
        ..base.clone()
    };
    assert_eq!(Trajectory::new(&one), Err(TrajectoryError::TooFewPoses(1)));
    let mut nan = base.clone();
    nan.poses[4][2] = f64::NAN;
    assert_eq!(
        Trajectory::new(&nan),
        Err(TrajectoryError::NonFinitePose(4))
    );
    let mut inf = base.clone();
    inf.poses[0][0] = f64::INFINITY;
    assert_eq!(
        Trajectory::new(&inf),
        Err(TrajectoryError::NonFinitePose(0))
    );
    let mut v = base.clone();
    v.max_velocity[3] = 0.0;
    assert!(matches!(
        Trajectory::new(&v),
        Err(TrajectoryError::InvalidVelocityLimit { dof: 3, .. })
    ));
    let mut a = base.clone();
    a.max_acceleration[5] = -1.0;
    assert!(matches!(
        Trajectory::new(&a),
        Err(TrajectoryError::InvalidAccelerationLimit { dof: 5, .. })
    ));
    let mut a = base;
    a.max_acceleration[0] = f64::NAN;
    assert!(matches!(
        Trajectory::new(&a),
        Err(TrajectoryError::InvalidAccelerationLimit { dof: 0, .. })
    ));
}

#[test]
fn minimal_duration_formula() {
    let kv = Vector6::repeat(1.0);
    let ka = Vector6::repeat(1.0);
    // Velocity-bound step: 15/8 * 100 = 187.5 > sqrt(577.35) = 24.03.
    let dq = Vector6::new(100.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    assert!((minimal_duration(&dq, &kv, &ka) - 187.5).abs() < 1e-12);
    // Acceleration-bound step.
    let dq = Vector6::new(0.0, -0.3, 0.0, 0.0, 0.0, 0.0);
    let expected = (10.0 / 3f64.sqrt() * 0.3).sqrt();
    assert!((minimal_duration(&dq, &kv, &ka) - expected).abs() < 1e-12);
    assert_eq!(minimal_duration(&Vector6::zeros(), &kv, &ka), 0.0);
}

//! Forward kinematics and the encoder feedback against what they invert:
//! the inverse kinematics l(x) of eq. (7) (computed here from the points
//! directly), finite differences of l along a motion, and the linear elastic
//! stretch t / EA of a cable.

use cogiro::feedback::{
    compensate_stretch, feedback_code, EncoderFeedback, FeedbackConfig, FeedbackSource,
};
use cogiro::kinematics::{rotation, CableState, PreparedGeometry};
use cogiro::preset::{
    cogiro_geometry, cogiro_robot, cogiro_trajectory, CableVector, CABLE_SECTION,
    CABLE_YOUNG_MODULUS,
};
use cogiro::robot::forward_kinematics::RESIDUAL_LIMIT;
use cogiro::robot::{
    forward_kinematics, holding_torques, outside_workspace, pose_rate, ForwardKinematicsError,
};
use nalgebra::Vector6;

/// Cable lengths |p + R b_i - a_i| written out from Table 1's points.
fn lengths(pose: &Vector6<f64>) -> CableVector {
    let g = cogiro_geometry();
    let r = rotation(&pose.fixed_rows::<3>(3).into_owned());
    let p = pose.fixed_rows::<3>(0).into_owned();
    CableVector::from_fn(|i, _| (p + r * g.platform_points[i] - g.base_points[i]).norm())
}

fn prepared() -> PreparedGeometry {
    PreparedGeometry::from(&cogiro_geometry())
}

/// Poses across the workspace (inside the frame, tilts up to 0.3 rad, yaw
/// up to 1 rad), from a fixed pseudo-random sequence.
fn workspace_poses(n: usize) -> Vec<Vector6<f64>> {
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut uniform = move |low: f64, high: f64| {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        low + (high - low) * ((seed >> 11) as f64 / (1u64 << 53) as f64)
    };
    let geometry = cogiro_geometry();
    let mut poses = Vec::new();
    while poses.len() < n {
        let pose = Vector6::new(
            uniform(-5.5, 5.5),
            uniform(-3.8, 3.8),
            uniform(0.3, 4.5),
            uniform(-0.3, 0.3),
            uniform(-0.3, 0.3),
            uniform(-1.0, 1.0),
        );
        if outside_workspace(&geometry, &pose).is_none() {
            poses.push(pose);
        }
    }
    poses
}

fn assert_pose_near(found: &Vector6<f64>, expected: &Vector6<f64>, tolerance: f64) {
    let error = (found - expected).amax();
    assert!(
        error <= tolerance,
        "pose {found:?} is {error:.3e} from {expected:?}"
    );
}

#[test]
fn recovers_workspace_poses_from_a_cold_start_at_x0() {
    let x0 = cogiro_trajectory().poses[0];
    let geometry = prepared();
    let mut most_iterations = 0;
    for pose in workspace_poses(300) {
        let solution = forward_kinematics(&geometry, &lengths(&pose), &x0)
            .unwrap_or_else(|e| panic!("pose {pose:?}: {e}"));
        // Metres and radians alike.
        assert_pose_near(&solution.pose, &pose, 1e-9);
        assert!(solution.residual < 1e-12, "residual {}", solution.residual);
        most_iterations = most_iterations.max(solution.iterations);
    }
    eprintln!("cold start: at most {most_iterations} iterations");
}

#[test]
fn a_warm_start_one_step_behind_converges_in_a_few_iterations() {
    let geometry = prepared();
    // The previous pose 1 ms earlier at 1 m/s and 1.57 rad/s (Table 5's limits).
    let w = cogiro_trajectory().max_velocity[3];
    let rate = Vector6::new(1.0, -1.0, 1.0, w, -w, w);
    for pose in workspace_poses(300) {
        let previous = pose - rate * 1e-3;
        let solution = forward_kinematics(&geometry, &lengths(&pose), &previous).unwrap();
        assert_pose_near(&solution.pose, &pose, 1e-9);
        assert!(
            solution.iterations <= 4,
            "{} iterations from one step behind",
            solution.iterations
        );
    }
}

#[test]
fn the_rate_is_the_least_squares_inverse_of_the_length_rates() {
    let h = 1e-6;
    for (k, pose) in workspace_poses(100).into_iter().enumerate() {
        let f = k as f64;
        let velocity = Vector6::new(
            0.8 * (0.7 * f).sin(),
            -0.6 * (1.3 * f).cos(),
            0.4 * (0.9 * f).sin(),
            0.3 * (1.1 * f).cos(),
            -0.2 * (0.5 * f).sin(),
            0.5 * (1.7 * f).cos(),
        );
        // Central differences of the lengths along the motion.
        let speeds =
            (lengths(&(pose + velocity * h)) - lengths(&(pose - velocity * h))) / (2.0 * h);
        let cables = CableState::new(&cogiro_geometry(), &pose);
        let rate = pose_rate(&cables, &speeds).unwrap();
        assert_pose_near(&rate, &velocity, 1e-7);
    }
}

#[test]
fn impossible_lengths_fail_clearly() {
    let geometry = prepared();
    let x0 = cogiro_trajectory().poses[0];
    // One cable half a metre longer than any pose allows with the others.
    let mut one_long = lengths(&x0);
    one_long[2] += 0.5;
    match forward_kinematics(&geometry, &one_long, &x0) {
        Err(ForwardKinematicsError::Inconsistent { residual, .. }) => {
            assert!(residual > RESIDUAL_LIMIT)
        }
        other => panic!("{other:?}"),
    }
    // Cables longer than the frame's diagonal (19.6 m): no pose inside it.
    let too_long = CableVector::repeat(30.0);
    let e = forward_kinematics(&geometry, &too_long, &x0).unwrap_err();
    assert!(
        matches!(
            e,
            ForwardKinematicsError::Inconsistent { .. }
                | ForwardKinematicsError::OutsideWorkspace { .. }
                | ForwardKinematicsError::NoConvergence { .. }
        ),
        "{e:?}"
    );
    eprintln!("30 m cables: {e}");
    let mut bad = lengths(&x0);
    bad[5] = f64::NAN;
    assert!(matches!(
        forward_kinematics(&geometry, &bad, &x0),
        Err(ForwardKinematicsError::InvalidLength { cable: 5, .. })
    ));
    bad[5] = -1.0;
    assert!(matches!(
        forward_kinematics(&geometry, &bad, &x0),
        Err(ForwardKinematicsError::InvalidLength { cable: 5, .. })
    ));
}

fn encoder_config(stretch_compensation: bool) -> FeedbackConfig {
    FeedbackConfig {
        code: feedback_code(FeedbackSource::Encoders),
        stretch_compensation,
        stiffness: CableVector::repeat(CABLE_SECTION * CABLE_YOUNG_MODULUS),
    }
}

/// The static elastic case: cables holding the platform at rest at a pose,
/// stretched by their tension (strain t / EA), so that the encoders read
/// the unstretched lengths L0 = l / (1 + t / EA). Without compensation the
/// forward kinematics of L0 is off by millimetres; with it, the pose comes
/// back to round-off.
#[test]
fn stretch_compensation_removes_the_static_stretch_bias() {
    let robot = cogiro_robot();
    let geometry = prepared();
    let ea = CABLE_SECTION * CABLE_YOUNG_MODULUS;
    for pose in cogiro_trajectory().poses {
        let (_, holding) = holding_torques(&robot, &robot.platform, &pose);
        let t = holding.tensions;
        let unstretched = lengths(&pose).zip_map(&t, |l, t| l / (1.0 + t / ea));
        let angle = unstretched.component_div(&robot.winches.ratio);
        let speed = CableVector::zeros();
        // Both feedbacks start one step away and learn the tension in force.
        let start = pose + Vector6::repeat(1e-3);
        let mut plain =
            EncoderFeedback::new(&encoder_config(false), &robot, &robot.platform, &start);
        let mut compensated =
            EncoderFeedback::new(&encoder_config(true), &robot, &robot.platform, &start);
        let warm = plain.estimate(&geometry, &angle, &speed).unwrap();
        plain.accept(&warm, &t, 1e-3);
        compensated.accept(&warm, &t, 1e-3);
        let biased = plain.estimate(&geometry, &angle, &speed).unwrap();
        let bias = (biased.pose - pose).fixed_rows::<3>(0).amax();
        assert!(
            bias > 1e-3,
            "the stretch should bias the pose: {bias:.3e} m"
        );
        let corrected = compensated.estimate(&geometry, &angle, &speed).unwrap();
        assert_pose_near(&corrected.pose, &pose, 1e-9);
        assert!(corrected.velocity.amax() < 1e-12);
    }
}

#[test]
fn compensation_is_the_linear_elastic_stretch() {
    let l0 = CableVector::from_fn(|i, _| 5.0 + i as f64);
    let t = CableVector::from_fn(|i, _| 100.0 * (i + 1) as f64);
    let ea = CableVector::repeat(8.0e5);
    let l = compensate_stretch(&l0, &t, &ea);
    for i in 0..8 {
        // Hooke: (l - L0) / L0 = t / EA.
        let strain = (l[i] - l0[i]) / l0[i];
        assert!((strain - t[i] / ea[i]).abs() < 1e-15);
    }
}

#[test]
fn without_compensation_the_encoders_give_the_pose_of_rigid_cables() {
    let robot = cogiro_robot();
    let geometry = prepared();
    let x0 = cogiro_trajectory().poses[0];
    let mut feedback = EncoderFeedback::new(&encoder_config(false), &robot, &robot.platform, &x0);
    // A motion sampled every ms: each reading starts from the last, advanced
    // by its rate.
    let rate = Vector6::new(0.5, -0.3, 0.2, 0.05, -0.04, 0.3);
    for k in 1..200 {
        let pose = x0 + rate * (k as f64 * 1e-3);
        let cables = CableState::new(&cogiro_geometry(), &pose);
        let angle = cables.lengths.component_div(&robot.winches.ratio);
        let speed = cables
            .cable_speeds(&rate)
            .component_div(&robot.winches.ratio);
        let estimate = feedback.estimate(&geometry, &angle, &speed).unwrap();
        assert_pose_near(&estimate.pose, &pose, 1e-9);
        assert_pose_near(&estimate.velocity, &rate, 1e-9);
        // The first reading starts from x0 at rest; then the warm start,
        // advanced by the rate, is the pose of this uniform motion.
        let most = if k == 1 { 3 } else { 1 };
        assert!(estimate.iterations <= most, "{}", estimate.iterations);
        feedback.accept(&estimate, &CableVector::repeat(1000.0), 1e-3);
    }
}

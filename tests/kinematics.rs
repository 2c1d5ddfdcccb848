//! Kinematics against finite differences: a wrong sign or factor in J, T or
//! J_dot x_dot makes these fail.

use cogiro::kinematics::{rotation, CableState, EulerTrig, FrameBounds};
use cogiro::preset::{cogiro_geometry, CableVector, Geometry};
use cogiro::robot::outside_workspace;
use nalgebra::{Vector3, Vector6};
use proptest::prelude::*;

/// The workspace test written out: the attach points p + R b_i from the
/// rotation, the frame's extent from the exit points, coordinate by coordinate.
fn outside_reference(g: &Geometry, pose: &Vector6<f64>) -> Option<usize> {
    let r = rotation(&pose.fixed_rows::<3>(3).into_owned());
    let p = pose.fixed_rows::<3>(0).into_owned();
    let extent = |j: usize| {
        let values = g.base_points.iter().map(|a| a[j]);
        let low = values.clone().fold(f64::INFINITY, f64::min);
        let high = values.fold(f64::NEG_INFINITY, f64::max);
        (if j == 2 { low.min(0.0) } else { low }, high)
    };
    g.platform_points.iter().find_map(|b| {
        let point = p + r * b;
        (0..3).find(|&j| {
            let (low, high) = extent(j);
            point[j].is_nan() || point[j] < low || point[j] > high
        })
    })
}

fn lengths(pose: &Vector6<f64>) -> CableVector {
    CableState::new(&cogiro_geometry(), pose).lengths
}

/// Central difference of the cable lengths along x_dot: (L(x + h v) - L(x - h v)) / 2h.
fn length_rate(pose: &Vector6<f64>, velocity: &Vector6<f64>, h: f64) -> CableVector {
    (lengths(&(pose + velocity * h)) - lengths(&(pose - velocity * h))) / (2.0 * h)
}

/// Second central difference along the straight path x + tau v: L'' = J_dot x_dot.
fn length_second_derivative(pose: &Vector6<f64>, velocity: &Vector6<f64>, h: f64) -> CableVector {
    (lengths(&(pose + velocity * h)) - lengths(pose) * 2.0 + lengths(&(pose - velocity * h)))
        / (h * h)
}

fn workspace_pose() -> impl Strategy<Value = Vector6<f64>> {
    (
        -3.5..3.5f64,
        -2.5..2.5f64,
        1.2..2.5f64,
        -0.3..0.3f64,
        -0.3..0.3f64,
        -0.9..0.9f64,
    )
        .prop_map(|(x, y, z, a, b, c)| Vector6::new(x, y, z, a, b, c))
}

fn rates() -> impl Strategy<Value = Vector6<f64>> {
    prop::array::uniform6(-1.0..1.0f64).prop_map(Vector6::from)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn jacobian_matches_finite_differences(pose in workspace_pose(), v in rates()) {
        let cables = CableState::new(&cogiro_geometry(), &pose);
        let analytic = cables.cable_speeds(&v);
        let numeric = length_rate(&pose, &v, 1e-6);
        prop_assert!((analytic - numeric).amax() < 1e-7, "J x_dot {analytic} vs {numeric}");
    }

    #[test]
    fn jacobian_rate_matches_finite_differences(pose in workspace_pose(), v in rates()) {
        let cables = CableState::new(&cogiro_geometry(), &pose);
        let analytic = cables.jacobian_rate_times_velocity(&v);
        let numeric = length_second_derivative(&pose, &v, 1e-4);
        prop_assert!((analytic - numeric).amax() < 1e-5, "J_dot x_dot {analytic} vs {numeric}");
    }

    #[test]
    fn lengths_are_distances_between_attach_points(pose in workspace_pose()) {
        let g = cogiro_geometry();
        let cables = CableState::new(&g, &pose);
        let r = rotation(&pose.fixed_rows::<3>(3).into_owned());
        let p = pose.fixed_rows::<3>(0).into_owned();
        for i in 0..8 {
            let b_world = p + r * g.platform_points[i];
            prop_assert!(((b_world - g.base_points[i]).norm() - cables.lengths[i]).abs() < 1e-12);
            // The unit vector points from the base exit point to the platform.
            prop_assert!((cables.unit_vector(i) - (b_world - g.base_points[i]).normalize()).norm() < 1e-12);
        }
    }

    #[test]
    fn euler_rate_products_equal_the_matrix_products(pose in workspace_pose(), v in rates()) {
        // The written-out products skip T's zeros and ones only: same terms,
        // same order, so equal to the bit. Both sides are `EulerTrig`'s own
        // T: the independent check is `angular_velocity_matches_finite_differences`.
        let trig = EulerTrig::new(&pose.fixed_rows::<3>(3).into_owned());
        let t = trig.rate_matrix();
        let (a, b) = (v.fixed_rows::<3>(0).into_owned(), v.fixed_rows::<3>(3).into_owned());
        prop_assert_eq!(trig.angular_velocity(&a), t * a);
        prop_assert_eq!(trig.rate_transpose_times(&b), t.transpose() * b);
    }

    /// omega = T phi_dot against R_dot R^T by central differences of the
    /// rotation, and T^T by duality (T^T n . phi_dot = n . T phi_dot): the
    /// independent check of `EulerTrig` beside the bit-for-bit one above.
    #[test]
    fn angular_velocity_matches_finite_differences(pose in workspace_pose(), v in rates(), n in rates()) {
        let h = 1e-6;
        let ang = |s: f64| (pose + v * s).fixed_rows::<3>(3).into_owned();
        let w = (rotation(&ang(h)) - rotation(&ang(-h))) / (2.0 * h) * rotation(&ang(0.0)).transpose();
        let omega = Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
        let trig = EulerTrig::new(&ang(0.0));
        let phi_dot = v.fixed_rows::<3>(3).into_owned();
        let analytic = trig.angular_velocity(&phi_dot);
        prop_assert!((analytic - omega).norm() < 1e-8, "T phi_dot {analytic} vs {omega}");
        let moment = n.fixed_rows::<3>(0).into_owned();
        prop_assert!((trig.rate_transpose_times(&moment).dot(&phi_dot) - moment.dot(&omega)).abs() < 1e-8);
    }

    /// Rows of J rebuilt from the same helpers (`unit_vector`, the rotation,
    /// T): a check of the assembly only. The independent checks are
    /// `jacobian_matches_finite_differences` (J x_dot = L_dot) and, at x0,
    /// the hand-built W of tests/tension.rs.
    #[test]
    fn jacobian_rows_are_unit_vector_and_mapped_lever_cross_unit_same_helpers(pose in workspace_pose()) {
        let g = cogiro_geometry();
        let cables = CableState::new(&g, &pose);
        let r = rotation(&pose.fixed_rows::<3>(3).into_owned());
        for i in 0..8 {
            let lever = r * g.platform_points[i];
            let u = cables.unit_vector(i);
            let angular = cables.euler_rate.transpose() * lever.cross(&u);
            for k in 0..3 {
                prop_assert_eq!(cables.jacobian[(i, k)], u[k]);
                prop_assert_eq!(cables.jacobian[(i, 3 + k)], angular[k]);
            }
        }
    }

    #[test]
    fn workspace_test_is_the_written_out_reference(
        x in -8.5..8.5f64, y in -6.5..6.5f64, z in -1.0..7.0f64,
        a in -0.6..0.6f64, b in -0.6..0.6f64, c in -3.2..3.2f64,
    ) {
        // Ranges reach past the frame on every side, so both answers occur.
        let g = cogiro_geometry();
        let pose = Vector6::new(x, y, z, a, b, c);
        let cables = CableState::new(&g, &pose);
        let expected = outside_reference(&g, &pose);
        let ours = FrameBounds::new(&g).attach_point_outside(&Vector3::new(x, y, z), &cables.lever_arms);
        prop_assert_eq!(ours, expected);
        prop_assert_eq!(outside_workspace(&g, &pose), expected);
    }

    #[test]
    fn rotation_is_proper_orthogonal(pose in workspace_pose()) {
        let r = rotation(&pose.fixed_rows::<3>(3).into_owned());
        prop_assert!((r.transpose() * r - nalgebra::Matrix3::identity()).amax() < 1e-12);
        prop_assert!((r.determinant() - 1.0).abs() < 1e-12);
    }
}

#[test]
fn rotation_order_is_x_then_y_then_z() {
    // R = Rot(x, phi) Rot(y, theta) Rot(z, psi), eq. (1): compare to the
    // product of nalgebra's elementary rotations.
    let angles = Vector3::new(0.3, -0.2, 0.7);
    let rx = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), angles[0]);
    let ry = nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), angles[1]);
    let rz = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), angles[2]);
    let expected = (rx * ry * rz).into_inner();
    assert!((rotation(&angles) - expected).amax() < 1e-14);
}

#[test]
fn euler_rates_give_the_angular_velocity() {
    // omega from R_dot R^T (finite differences) must equal T phi_dot.
    let pose = Vector6::new(0.0, 0.0, 1.3, 0.25, -0.15, 0.6);
    let v = Vector6::new(0.0, 0.0, 0.0, 0.4, -0.7, 0.9);
    let h = 1e-6;
    let ang = |s: f64| (pose + v * s).fixed_rows::<3>(3).into_owned();
    let r_dot = (rotation(&ang(h)) - rotation(&ang(-h))) / (2.0 * h);
    let w = r_dot * rotation(&ang(0.0)).transpose();
    let omega_numeric = Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
    let cables = CableState::new(&cogiro_geometry(), &pose);
    assert!((cables.angular_velocity(&v) - omega_numeric).norm() < 1e-8);
}

#[test]
fn cables_at_rest_pose_go_up_to_the_frame() {
    // At x0 every cable rises from the platform to the base exit point at z = 6 m,
    // so u_i (base -> platform) points down.
    let cables = CableState::new(
        &cogiro_geometry(),
        &Vector6::new(0.0, 0.0, 1.296, 0.0, 0.0, 0.0),
    );
    for u in (0..8).map(|i| cables.unit_vector(i)) {
        assert!(u.z < -0.3, "{u}");
    }
}

#[test]
fn frame_bounds_name_the_coordinate_at_fault() {
    let g = cogiro_geometry();
    let frame = FrameBounds::new(&g);
    let check = |pose: Vector6<f64>| {
        let cables = CableState::new(&g, &pose);
        let fault =
            frame.attach_point_outside(&pose.fixed_rows::<3>(0).into_owned(), &cables.lever_arms);
        assert_eq!(fault, outside_workspace(&g, &pose), "{pose}");
        fault
    };
    assert_eq!(check(Vector6::new(0.0, 0.0, 1.296, 0.0, 0.0, 0.0)), None);
    assert_eq!(
        check(Vector6::new(50.0, 0.0, 1.296, 0.0, 0.0, 0.0)),
        Some(0)
    );
    assert_eq!(
        check(Vector6::new(0.0, -50.0, 1.296, 0.0, 0.0, 0.0)),
        Some(1)
    );
    assert_eq!(check(Vector6::new(0.0, 0.0, -0.5, 0.0, 0.0, 0.0)), Some(2));
    assert_eq!(check(Vector6::new(0.0, 0.0, 50.0, 0.0, 0.0, 0.0)), Some(2));
    assert_eq!(
        check(Vector6::new(f64::NAN, 0.0, 1.296, 0.0, 0.0, 0.0)),
        Some(0)
    );
}

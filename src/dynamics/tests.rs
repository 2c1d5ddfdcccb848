//! solve_spd against nalgebra, and the shared pieces of the forward
//! dynamics against the formulas they replaced, written the
//! straightforward way.

use nalgebra::{Matrix3, Matrix6, Vector6};

use super::operational_space::equivalent_inertia_lower;
use super::platform::{FrameMotion, RotatedInertia};
use super::spd::solve_spd;
use super::{platform_force, platform_mass_matrix, WinchFactors};
use crate::kinematics::CableState;
use crate::preset::{cogiro_robot, InertialParameters, CABLES};

#[test]
fn solve_spd_agrees_with_nalgebra_and_refuses_indefinite_matrices() {
    // A = B B^T + I from a fixed, non-trivial B.
    let b = Matrix6::from_fn(|i, j| ((i * 7 + j * 3) % 11) as f64 - 5.0 + 0.1 * (i as f64));
    let a = b * b.transpose() + Matrix6::identity();
    let rhs = Vector6::new(1.0, -2.0, 3.0, 0.5, -0.25, 4.0);
    let ours = solve_spd(&a, &rhs).unwrap();
    let reference = a.cholesky().unwrap().solve(&rhs);
    assert!(
        (ours - reference).amax() < 1e-9 * reference.amax(),
        "{ours} vs {reference}"
    );
    assert!((a * ours - rhs).amax() < 1e-9);

    let mut indefinite = a;
    indefinite[(3, 3)] = -1.0;
    assert!(solve_spd(&indefinite, &rhs).is_none());
    let mut nan = a;
    nan[(0, 0)] = f64::NAN;
    assert!(solve_spd(&nan, &rhs).is_none());
    assert!(solve_spd(&Matrix6::zeros(), &rhs).is_none());
}

fn poses() -> [Vector6<f64>; 3] {
    [
        Vector6::new(0.0, 0.0, 1.296, 0.0, 0.0, 0.0),
        Vector6::new(-1.2, 0.8, 1.9, 0.2, -0.25, -0.6),
        Vector6::new(2.5, -1.7, 2.3, -0.3, 0.28, 0.85),
    ]
}

/// A(x) as E^T [[M I, -\[R MS\]x], [\[R MS\]x, R I_p R^T]] E, block by block.
fn straightforward_mass_matrix(params: &InertialParameters, cables: &CableState) -> Matrix6<f64> {
    let r = &cables.rotation;
    let t = &cables.euler_rate;
    let ms_x = (r * params.first_moment()).cross_matrix();
    let inertia = r * params.inertia() * r.transpose();
    let mut a = Matrix6::zeros();
    a.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * params.mass()));
    a.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-ms_x * t));
    a.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&(t.transpose() * ms_x));
    a.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(t.transpose() * inertia * t));
    a
}

// The two tests below rebuild A(x) and A_eq from the same rotation, T and J
// as the code: they pin the rewriting (terms, order, triangle), not the
// physics. The independent check is `equivalent_inertia_is_the_kinetic_energy`
// in tests/dynamics.rs (finite differences of positions).
#[test]
fn equivalent_inertia_lower_is_the_lower_triangle_of_the_matrix_product() {
    let robot = cogiro_robot();
    let w = &robot.winches;
    for params in [robot.platform, robot.platform_with_payload] {
        for pose in poses() {
            let cables = CableState::new(&robot.geometry, &pose);
            let mut weighted = cables.jacobian;
            for i in 0..CABLES {
                weighted
                    .row_mut(i)
                    .scale_mut(w.inertia[i] / (w.ratio[i] * w.ratio[i]));
            }
            let reference = straightforward_mass_matrix(&params, &cables)
                + cables.jacobian.transpose() * weighted;
            let ours = equivalent_inertia_lower(
                &RotatedInertia::new(&params, &cables),
                &WinchFactors::of(w, robot.friction_speed).reflected_inertia,
                &cables,
            );
            for j in 0..6 {
                for i in 0..6 {
                    // Same terms in the same order: equal to the bit.
                    let expected = if i >= j { reference[(i, j)] } else { 0.0 };
                    assert_eq!(ours[(i, j)], expected, "({i}, {j}) at {pose}");
                }
            }
        }
    }
}

#[test]
fn platform_mass_matrix_is_the_symmetric_block_formula() {
    let robot = cogiro_robot();
    for params in [robot.platform, robot.platform_with_payload] {
        for pose in poses() {
            let cables = CableState::new(&robot.geometry, &pose);
            let reference = straightforward_mass_matrix(&params, &cables);
            let ours = platform_mass_matrix(&params, &cables);
            for j in 0..6 {
                for i in j..6 {
                    assert_eq!(ours[(i, j)], reference[(i, j)], "({i}, {j}) at {pose}");
                }
            }
            // Above the diagonal the mirror differs from the block
            // formula by round-off only.
            assert!((ours - reference).amax() < 1e-12 * reference.amax());
        }
    }
}

#[test]
fn newton_euler_at_rest_is_platform_force_at_zero_acceleration() {
    let robot = cogiro_robot();
    let velocity = Vector6::new(0.3, -0.2, 0.1, 0.05, -0.04, 0.08);
    for params in [robot.platform, robot.platform_with_payload] {
        for pose in poses() {
            let cables = CableState::new(&robot.geometry, &pose);
            let rates = cables.angular_rates(&velocity);
            let ours = RotatedInertia::new(&params, &cables)
                .newton_euler(&cables, &FrameMotion::at_rest(&rates, &robot.gravity));
            let reference = platform_force(
                &params,
                &cables,
                &velocity,
                &Vector6::zeros(),
                &robot.gravity,
            );
            assert_eq!(ours, reference, "at {pose}");
            // Not trivially equal: the velocity terms are there.
            let still = platform_force(
                &params,
                &cables,
                &Vector6::zeros(),
                &Vector6::zeros(),
                &robot.gravity,
            );
            assert!((ours - still).amax() > 1e-3);
        }
    }
}

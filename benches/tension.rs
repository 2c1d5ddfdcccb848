//! Timing of the feasible-polygon tension distribution.
//!
//! `cargo bench -p cogiro --bench tension`: `distribute` (and
//! `distribute_from_jacobian`) at x0 with the static wrench of the 79 kg
//! platform, the same along the 12 poses of Table 4 with a 10 % perturbed
//! wrench, an infeasible (saturated) wrench, and the general QP for comparison.

use std::hint::black_box;

use cogiro::kinematics::CableState;
use cogiro::preset::{cogiro_geometry, cogiro_trajectory, TensionLimits};
use cogiro::tension::{
    distribute, distribute_from_jacobian, feasible_polygon, null_space_basis, particular_solution,
};
use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::{DMatrix, DVector, Vector6};

/// The test reference (Clarabel), for comparison.
#[path = "../tests/support/general_qp.rs"]
mod general_qp;
use general_qp::general_qp;

fn bench(c: &mut Criterion) {
    let limits = TensionLimits {
        min: 0.0,
        max: 5000.0,
    };
    let geometry = cogiro_geometry();
    let weight = Vector6::new(0.0, 0.0, 79.0 * 9.81, 0.0, 0.0, 0.0);
    let x0 = Vector6::new(0.0, 0.0, 1.296, 0.0, 0.0, 0.0);
    let w0 = CableState::new(&geometry, &x0).wrench_matrix();
    let matrices: Vec<_> = cogiro_trajectory()
        .poses
        .iter()
        .map(|p| CableState::new(&geometry, p).wrench_matrix())
        .collect();
    let perturbed = weight + Vector6::new(40.0, -30.0, 50.0, 20.0, -25.0, 10.0);

    c.bench_function("distribute/x0_static", |b| {
        b.iter(|| distribute(black_box(&w0), black_box(&weight), black_box(&limits)))
    });
    let j0 = CableState::new(&geometry, &x0).jacobian;
    c.bench_function("distribute_from_jacobian/x0_static", |b| {
        b.iter(|| distribute_from_jacobian(black_box(&j0), black_box(&weight), black_box(&limits)))
    });
    c.bench_function("distribute/table4_poses_perturbed (per call)", |b| {
        let mut k = 0;
        b.iter(|| {
            k = (k + 1) % matrices.len();
            distribute(
                black_box(&matrices[k]),
                black_box(&perturbed),
                black_box(&limits),
            )
        })
    });
    c.bench_function("distribute/x0_saturated", |b| {
        let too_heavy = weight * 200.0;
        b.iter(|| distribute(black_box(&w0), black_box(&too_heavy), black_box(&limits)))
    });
    c.bench_function("null_space_basis/x0", |b| {
        b.iter(|| null_space_basis(black_box(&w0)))
    });
    let n0 = null_space_basis(&w0).unwrap();
    let tp0 = particular_solution(&w0, &weight).unwrap();
    c.bench_function("particular_solution/x0", |b| {
        b.iter(|| particular_solution(black_box(&w0), black_box(&weight)))
    });
    c.bench_function("feasible_polygon_centroid/x0", |b| {
        b.iter(|| {
            feasible_polygon(black_box(&tp0), black_box(&n0), black_box(&limits), 1e-8).centroid()
        })
    });
    let wd = DMatrix::from_fn(6, 8, |i, j| w0[(i, j)]);
    let wrench = DVector::from_column_slice(weight.as_slice());
    c.bench_function("general_qp/x0_static", |b| {
        b.iter(|| general_qp(black_box(&wd), black_box(&wrench), black_box(&limits)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);

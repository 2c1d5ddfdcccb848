//! The tension distribution of eq. (25): W t = w within the limits, by the
//! feasible-polygon centroid, or the closest admissible tensions.

use nalgebra::{SMatrix, Vector2, Vector6};

use super::least_violation::least_violation;
use super::polygon::{clip_feasible_polygon, FeasiblePolygon};
use super::qr::{columns_of, columns_of_jacobian, Householder, WrenchColumns};
use super::{
    all_finite, finite, limits_valid, tension_scale, NullSpaceBasis, TensionSolution,
    TensionStatus, WrenchMatrix, FEASIBILITY_TOLERANCE,
};
use crate::preset::{CableVector, TensionLimits, CABLES, DOF};

/// W t from the columns of W: entry j is sum_i W_ji t_i, summed in order of i.
fn wrench_of(columns: &WrenchColumns, tensions: &CableVector) -> Vector6<f64> {
    let mut sum = [0.0; DOF];
    for (column, t) in columns.iter().zip(tensions.iter()) {
        for (s, w) in sum.iter_mut().zip(column) {
            *s += w * t;
        }
    }
    Vector6::from(sum)
}

/// |W t - w|, `f64::INFINITY` when not finite.
fn residual(columns: &WrenchColumns, tensions: &CableVector, wrench: &Vector6<f64>) -> f64 {
    let residual = (wrench_of(columns, tensions) - wrench).norm();
    if residual.is_finite() {
        residual
    } else {
        f64::INFINITY
    }
}

/// t clamped into \[t_min, t_max\] entry by entry.
fn clamp(t: &CableVector, limits: &TensionLimits) -> CableVector {
    t.map(|v| v.clamp(limits.min, limits.max))
}

/// The answer when no distribution is attempted: t = t_min for every
/// cable (0 when the limits are invalid) with `status`.
fn fallback(
    columns: &WrenchColumns,
    wrench: &Vector6<f64>,
    limits: &TensionLimits,
    status: TensionStatus,
) -> TensionSolution {
    let tensions = if limits_valid(limits) {
        CableVector::repeat(limits.min)
    } else {
        CableVector::zeros()
    };
    TensionSolution {
        tensions,
        status,
        wrench_residual: residual(columns, &tensions, wrench),
        lambda: Vector2::zeros(),
    }
}

/// The tensions, the null-space coordinates lambda and the status from t_p
/// and a basis N of ker W (module docs, steps 2-5).
fn centroid_tensions(
    tp: &CableVector,
    basis: &NullSpaceBasis,
    limits: &TensionLimits,
) -> (CableVector, Vector2<f64>, TensionStatus) {
    let tolerance = FEASIBILITY_TOLERANCE * tension_scale(tp, limits);
    let mut buffers = [FeasiblePolygon::EMPTY; 2];
    let polygon = clip_feasible_polygon(tp, basis, limits, tolerance, &mut buffers);
    let (lambda, status) = match polygon.centroid() {
        Some(c) => (c, TensionStatus::Feasible),
        None => (least_violation(tp, basis, limits), TensionStatus::Saturated),
    };
    (clamp(&(tp + basis * lambda), limits), lambda, status)
}

/// The distribution from t_p and a basis N of ker W, with its residual.
fn solve(
    columns: &WrenchColumns,
    wrench: &Vector6<f64>,
    tp: &CableVector,
    basis: &NullSpaceBasis,
    limits: &TensionLimits,
) -> TensionSolution {
    let (tensions, lambda, status) = centroid_tensions(tp, basis, limits);
    TensionSolution {
        tensions,
        status,
        wrench_residual: residual(columns, &tensions, wrench),
        lambda,
    }
}

/// Tension distribution of eq. (25) by the feasible-polygon centroid method
/// (module docs), with the null-space basis of [`null_space_basis`](super::null_space_basis).
///
/// `wrench_matrix` is W = -J^T, `wrench` the generalised force w \[N, N m\]
/// the cables must produce (W t = w), `limits` the admissible tensions \[N\].
/// Never panics, never returns NaN; allocation-free.
pub fn distribute(
    wrench_matrix: &WrenchMatrix,
    wrench: &Vector6<f64>,
    limits: &TensionLimits,
) -> TensionSolution {
    distribute_columns(columns_of(wrench_matrix), wrench, limits)
}

/// [`distribute`] for W = -J^T given by the cable Jacobian J (8 x 6, as in
/// `kinematics::CableState`), without forming W: the same result, bit for bit.
pub fn distribute_from_jacobian(
    jacobian: &SMatrix<f64, CABLES, DOF>,
    wrench: &Vector6<f64>,
    limits: &TensionLimits,
) -> TensionSolution {
    distribute_columns(columns_of_jacobian(jacobian), wrench, limits)
}

/// [`distribute_from_jacobian`] of `wrench` and of a second wrench `part`
/// at the same pose: the tensions \[N\] of `part` are its own distribution
/// (the same as `distribute_from_jacobian(jacobian, part, limits).tensions`),
/// from the one factorisation of W that both share. When the distribution
/// falls back (invalid input, singular W), `part`'s tensions are the
/// fallback's too.
pub fn distribute_with_part_from_jacobian(
    jacobian: &SMatrix<f64, CABLES, DOF>,
    wrench: &Vector6<f64>,
    part: &Vector6<f64>,
    limits: &TensionLimits,
) -> (TensionSolution, CableVector) {
    let columns = columns_of_jacobian(jacobian);
    let qr = match factorise(&columns, wrench, limits, all_finite(part)) {
        Ok(qr) => qr,
        Err(solution) => return (solution, solution.tensions),
    };
    let (tp, part_tp, basis) = qr.particular_pair_and_basis(wrench, part);
    let solution = solve(&columns, wrench, &tp, &basis, limits);
    let (part_tensions, _, _) = centroid_tensions(&part_tp, &basis, limits);
    (solution, part_tensions)
}

/// The Householder QR of W^T (from its columns), or the fallback answer for
/// `wrench`: invalid input (the limits, W, `wrench`, or whatever else the
/// caller checked, `others_finite`) or a singular W.
fn factorise(
    columns: &WrenchColumns,
    wrench: &Vector6<f64>,
    limits: &TensionLimits,
    others_finite: bool,
) -> Result<Householder, TensionSolution> {
    if !limits_valid(limits)
        || !finite(columns.as_flattened())
        || !all_finite(wrench)
        || !others_finite
    {
        return Err(fallback(
            columns,
            wrench,
            limits,
            TensionStatus::InvalidInput,
        ));
    }
    Householder::new(columns)
        .map_err(|_| fallback(columns, wrench, limits, TensionStatus::Singular))
}

/// [`distribute`] from the columns of W.
fn distribute_columns(
    columns: WrenchColumns,
    wrench: &Vector6<f64>,
    limits: &TensionLimits,
) -> TensionSolution {
    let qr = match factorise(&columns, wrench, limits, true) {
        Ok(qr) => qr,
        Err(solution) => return solution,
    };
    let (tp, basis) = qr.particular_and_basis(wrench);
    solve(&columns, wrench, &tp, &basis, limits)
}

/// As [`distribute`] with a caller-supplied basis N of ker W (any full-rank
/// 8 x 2 matrix with W N = 0; `lambda` is then in its coordinates).
/// A basis that is rank-deficient, non-finite or with |W N| above 1e-8
/// |W| |N| gives [`TensionStatus::InvalidInput`].
pub fn distribute_with_basis(
    wrench_matrix: &WrenchMatrix,
    wrench: &Vector6<f64>,
    null_basis: &NullSpaceBasis,
    limits: &TensionLimits,
) -> TensionSolution {
    let columns = columns_of(wrench_matrix);
    if !limits_valid(limits) || !all_finite(wrench_matrix) || !all_finite(wrench) {
        return fallback(&columns, wrench, limits, TensionStatus::InvalidInput);
    }
    let Ok(qr) = Householder::new(&columns) else {
        return fallback(&columns, wrench, limits, TensionStatus::Singular);
    };
    if !all_finite(null_basis) {
        return fallback(&columns, wrench, limits, TensionStatus::InvalidInput);
    }
    let gram = null_basis.transpose() * null_basis;
    let det = gram.determinant();
    let residual = (wrench_matrix * null_basis).norm();
    if det.is_nan()
        || det <= 1e-20 * gram.trace() * gram.trace()
        || residual > 1e-8 * wrench_matrix.norm() * null_basis.norm()
    {
        return fallback(&columns, wrench, limits, TensionStatus::InvalidInput);
    }
    let tp = qr.particular(wrench);
    solve(&columns, wrench, &tp, null_basis, limits)
}

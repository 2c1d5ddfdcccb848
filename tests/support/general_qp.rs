//! The test reference of the tension distribution: a general QP for any
//! number of cables, solved by an interior-point method (Clarabel), against
//! which the feasible-polygon algorithm of `cogiro::tension` is checked.
//! Included by `tests/tension.rs` and `benches/tension.rs` (`#[path]`);
//! Clarabel is a dev-dependency, not one of the library.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, ZeroConeT,
};
use cogiro::preset::TensionLimits;
use nalgebra::{DMatrix, DVector};

/// Why [`general_qp`] gave no answer.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum QpError {
    /// The wrench matrix or the wrench holds a NaN or an infinity.
    #[error("wrench matrix or wrench is not finite")]
    NonFinite,
    /// t_min > t_max or a limit is not finite.
    #[error("invalid tension limits: min {min} N, max {max} N")]
    InvalidLimits {
        /// t_min \[N\].
        min: f64,
        /// t_max \[N\].
        max: f64,
    },
    /// Sizes of W and w do not match, or fewer cables than DOFs.
    #[error("dimension mismatch: W is {rows} x {cols}, w has {wrench} entries")]
    Dimensions {
        /// Rows of W (must equal the length of w).
        rows: usize,
        /// Columns of W, the number of cables (must be >= rows).
        cols: usize,
        /// Length of w.
        wrench: usize,
    },
    /// The QP solver stopped without a solution nor an infeasibility certificate.
    #[error("QP solver failed: {0}")]
    Solver(String),
}

/// General tension distribution for any number of cables m >= n
/// (heap-allocating, not for the control loop):
///
/// ```text
/// min |t - t_mid|^2   s.t.   W t = w,   t_min <= t <= t_max,   t_mid = (t_min + t_max) / 2,
/// ```
///
/// solved by the Clarabel interior-point solver in the scaled variable
/// s = (t - t_mid) / h, h = (t_max - t_min) / 2, so that s is in \[-1, 1\].
/// `Ok(Some(t))` for a feasible wrench, `Ok(None)` when the solver certifies
/// infeasibility, `Err` for bad input or a solver failure.
pub fn general_qp(
    wrench_matrix: &DMatrix<f64>,
    wrench: &DVector<f64>,
    limits: &TensionLimits,
) -> Result<Option<DVector<f64>>, QpError> {
    let (rows, m) = wrench_matrix.shape();
    if rows != wrench.len() || m < rows || m == 0 {
        return Err(QpError::Dimensions {
            rows,
            cols: m,
            wrench: wrench.len(),
        });
    }
    if !(limits.min.is_finite() && limits.max.is_finite() && limits.min <= limits.max) {
        return Err(QpError::InvalidLimits {
            min: limits.min,
            max: limits.max,
        });
    }
    if !wrench_matrix
        .iter()
        .chain(wrench.iter())
        .all(|v| v.is_finite())
    {
        return Err(QpError::NonFinite);
    }
    let mid = 0.5 * (limits.min + limits.max);
    let half = 0.5 * (limits.max - limits.min);
    let t_mid = DVector::from_element(m, mid);
    let rhs = wrench - wrench_matrix * &t_mid;
    if half <= 0.0 {
        // A single admissible tension vector.
        let scale = wrench.amax().max(wrench_matrix.amax() * mid.abs()).max(1.0);
        return Ok((rhs.amax() <= 1e-9 * scale).then_some(t_mid));
    }
    // Equality rows scaled to unit norm (row scaling leaves W t = w unchanged).
    let mut a_eq = wrench_matrix * half;
    let mut b_eq = rhs;
    for r in 0..rows {
        let norm = a_eq.row(r).norm();
        if norm > 0.0 {
            a_eq.row_mut(r).scale_mut(1.0 / norm);
            b_eq[r] /= norm;
        }
    }
    // Constraint rows: [W h; I; -I] s (+ slack) = [b; 1; 1].
    let mut a = DMatrix::<f64>::zeros(rows + 2 * m, m);
    a.view_mut((0, 0), (rows, m)).copy_from(&a_eq);
    for i in 0..m {
        a[(rows + i, i)] = 1.0;
        a[(rows + m + i, i)] = -1.0;
    }
    let mut b = vec![1.0; rows + 2 * m];
    b[..rows].copy_from_slice(b_eq.as_slice());
    let dense_to_csc = |mat: &DMatrix<f64>| {
        let (nr, nc) = mat.shape();
        let mut colptr = Vec::with_capacity(nc + 1);
        let mut rowval = Vec::new();
        let mut nzval = Vec::new();
        colptr.push(0);
        for j in 0..nc {
            for i in 0..nr {
                let v = mat[(i, j)];
                if v != 0.0 {
                    rowval.push(i);
                    nzval.push(v);
                }
            }
            colptr.push(rowval.len());
        }
        CscMatrix::new(nr, nc, colptr, rowval, nzval)
    };
    let p = dense_to_csc(&DMatrix::identity(m, m));
    let a = dense_to_csc(&a);
    let q = vec![0.0; m];
    let cones = [ZeroConeT(rows), NonnegativeConeT(2 * m)];
    let settings = DefaultSettings {
        verbose: false,
        ..DefaultSettings::default()
    };
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings)
        .map_err(|e| QpError::Solver(e.to_string()))?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            let s = DVector::from_column_slice(&solver.solution.x);
            let t = (t_mid + s * half).map(|v| v.clamp(limits.min, limits.max));
            Ok(Some(t))
        }
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => Ok(None),
        other => Err(QpError::Solver(other.to_string())),
    }
}

//! Cable tension distribution for CoGiRo's m = n + 2 = 8 cables, eq. (25).
//!
//! # Problem
//!
//! The wrench matrix W = -J^T (6 x 8, see `kinematics::CableState::wrench_matrix`)
//! maps cable tensions t \[N\] to the generalised force w = W t on the platform
//! \[N, N m per rad of Euler angle\]. Every solution of W t = w is
//!
//! ```text
//! t = t_p + N lambda,   t_p = W^+ w,   lambda in R^2,
//! ```
//!
//! with W^+ = W^T (W W^T)^-1 the Moore-Penrose pseudo-inverse and N an 8 x 2
//! basis of ker W. Both come from a Householder QR of W^T (better conditioned
//! than the Cholesky factor of W W^T, whose diagonal it shares). The
//! 16 bounds t_min <= t_p,i + n_i^T lambda <= t_max (n_i^T = row i of N) are
//! half-planes in the lambda plane; their intersection is the convex
//! *feasible polygon* of Gouttefarde, Lamaury, Reichert and Bruckmann,
//! "A versatile tension distribution algorithm for n-DOF parallel robots
//! driven by n+2 cables", IEEE T-RO 31(6), 2015.
//!
//! # Algorithm ([`distribute`], [`distribute_from_jacobian`], [`distribute_with_basis`])
//!
//! 1. Householder QR of W^T = Q R (8 x 8 orthogonal Q): t_p = W^+ w and an
//!    orthonormal N (last two columns of Q) from one factorisation
//!    ([`particular_solution`], [`null_space_basis`]).
//! 2. A bounding box of the polygon, exact by interval arithmetic: every
//!    feasible lambda equals P (t - t_p) with P = (N^T N)^-1 N^T and t in the
//!    tension box, so lambda_k lies between the sums of the smaller and of the
//!    larger of P_ki (t_min - t_p,i), P_ki (t_max - t_p,i).
//! 3. Sutherland-Hodgman clipping of that box by the 16 half-planes. Clipping
//!    a convex polygon by one half-plane adds at most one vertex, so the
//!    polygon never has more than 4 + 16 = 20 vertices; they live in a fixed
//!    array ([`FeasiblePolygon`]). Each bound is relaxed by
//!    [`FEASIBILITY_TOLERANCE`] times the tension scale so that a polygon that
//!    degenerates to a segment or a point is not lost to rounding. A clip
//!    that would cut nothing returns its input unchanged, so it is skipped
//!    after a cheaper test of the vertices (most of the 16 cut nothing).
//! 4. The **area centroid** of the polygon (shoelace formula about its first
//!    vertex), or, if the area is below [`DEGENERATE_AREA`] times its squared
//!    diameter, the midpoint of its two farthest vertices (the midpoint of a
//!    segment, the point itself for a point).
//! 5. t = t_p + N lambda, clamped into \[t_min, t_max\] (the clamp only removes
//!    the tolerance of step 3 and rounding).
//!
//! The area centroid is affine-equivariant, so the tensions do not depend on
//! which basis N of ker W is used (tested to 1e-9).
//!
//! # Infeasible wrenches
//!
//! When the polygon is empty, lambda minimises the sum of the squared bound
//! violations
//!
//! ```text
//! f(lambda) = sum_i dist(t_p,i + n_i^T lambda, [t_min, t_max])^2,
//! ```
//!
//! a convex, C^1, piecewise-quadratic function of two variables, by Newton
//! steps on the active (violated) set with Armijo backtracking (at most
//! [`MAX_NEWTON_ITERATIONS`]); the tensions are then clamped into the box.
//! So t_eq = t_p + N lambda* is the exact solution of W t = w nearest
//! (Euclidean, in tension space) to the box of admissible tensions, and the
//! returned t = clamp(t_eq) is the admissible tension vector nearest to t_eq:
//! "closest" means the pair (exact solution, admissible tensions) at minimum
//! Euclidean distance. The status is [`TensionStatus::Saturated`] and
//! `wrench_residual` = |W t - w| tells how much wrench is missing.
//!
//! # Cost
//!
//! No heap allocation (fixed-size `nalgebra` types and arrays only; checked
//! by a counting global allocator in `tests/tension_alloc.rs`, which sees 0
//! allocations in 1000 feasible and saturated calls). `benches/tension.rs`
//! times it; the measured figures are in docs/benchmarks.md.
//!
//! The files: `qr` (the Householder QR of W^T: t_p and N), `polygon` (the
//! feasible polygon and its centroid), `least_violation` (the infeasible
//! case), `distribute` (the whole distribution). A general QP for any
//! number of cables, which cross-checks this one, is a test reference
//! (`tests/support/general_qp.rs`), not part of the library.

mod distribute;
mod least_violation;
mod polygon;
mod qr;

use nalgebra::{SMatrix, Vector2};
use thiserror::Error;

use crate::preset::{CableVector, TensionLimits, CABLES, DOF};

pub use distribute::{
    distribute, distribute_from_jacobian, distribute_with_basis, distribute_with_part_from_jacobian,
};
pub use polygon::{feasible_polygon, FeasiblePolygon};
pub use qr::{null_space_basis, particular_solution};

/// Degree of redundancy m - n of CoGiRo: the dimension of ker W.
pub const REDUNDANCY: usize = CABLES - DOF;
/// The 6 x 8 wrench matrix W = -J^T.
pub type WrenchMatrix = SMatrix<f64, DOF, CABLES>;
/// An 8 x 2 basis of the null space of W.
pub type NullSpaceBasis = SMatrix<f64, CABLES, REDUNDANCY>;

/// Relative relaxation of the tension bounds when clipping the polygon,
/// in units of max(|t_min|, |t_max|, |t_p|_inf) (5e-8 N for CoGiRo).
pub const FEASIBILITY_TOLERANCE: f64 = 1e-11;
/// A polygon whose area is below this times its squared diameter is treated
/// as a segment (or a point).
pub const DEGENERATE_AREA: f64 = 1e-9;
/// W W^T counts as singular when the ratio of the smallest to the largest
/// diagonal entry of its Cholesky factor is below this (condition number of
/// W W^T above about 1e14).
pub const SINGULAR_RATIO: f64 = 1e-7;
/// Iteration cap of the infeasible-wrench fallback.
pub const MAX_NEWTON_ITERATIONS: usize = 50;
/// Vertex capacity of a [`FeasiblePolygon`]: 4 box corners + 16 clips, with margin.
pub const POLYGON_CAPACITY: usize = 24;

/// How a [`TensionSolution`] was obtained.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TensionStatus {
    /// The wrench is feasible: W t = w and t_min <= t <= t_max; t is the
    /// area centroid of the feasible polygon.
    Feasible,
    /// The wrench is not feasible within the limits: t is admissible and as
    /// close as possible to an exact solution (see the module docs);
    /// `wrench_residual` > 0.
    Saturated,
    /// W is (numerically) rank-deficient, a singular pose: no distribution is
    /// attempted and t = t_min for every cable.
    Singular,
    /// Non-finite W or w, invalid limits (non-finite or t_min > t_max), or a
    /// given basis that is not a basis of ker W: t = t_min for every cable
    /// (0 if the limits themselves are invalid).
    InvalidInput,
}

/// Result of a tension distribution. Always finite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TensionSolution {
    /// Cable tensions t \[N\], always within \[t_min, t_max\] (when the limits are valid).
    pub tensions: CableVector,
    /// See [`TensionStatus`].
    pub status: TensionStatus,
    /// |W t - w| (Euclidean) \[N, N m\]; `f64::INFINITY` when W or w is not finite.
    pub wrench_residual: f64,
    /// Null-space coordinates lambda of t = t_p + N lambda in the basis used
    /// \[N per unit of the basis vectors\]; zero unless Feasible or Saturated.
    pub lambda: Vector2<f64>,
}

impl TensionSolution {
    /// True when the wrench was feasible.
    pub fn is_feasible(&self) -> bool {
        self.status == TensionStatus::Feasible
    }
}

/// Errors of the helper functions of this module.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum TensionError {
    /// The wrench matrix or the wrench holds a NaN or an infinity.
    #[error("wrench matrix or wrench is not finite")]
    NonFinite,
    /// W is rank-deficient (singular pose).
    #[error("wrench matrix is rank-deficient (singular pose)")]
    Singular,
}

/// Whether the limits are finite and t_min <= t_max.
fn limits_valid(limits: &TensionLimits) -> bool {
    limits.min.is_finite() && limits.max.is_finite() && limits.min <= limits.max
}

/// Whether every value is finite. All are tested (no early exit), so that
/// the usual all-finite case is one straight pass the compiler vectorises.
fn finite(values: &[f64]) -> bool {
    values.iter().fold(true, |ok, v| ok & v.is_finite())
}

/// Whether every entry of `m` is finite.
fn all_finite<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> bool {
    finite(m.as_slice())
}

/// Tension scale used by the tolerances \[N\].
fn tension_scale(tp: &CableVector, limits: &TensionLimits) -> f64 {
    limits
        .min
        .abs()
        .max(limits.max.abs())
        .max(tp.amax())
        .max(f64::MIN_POSITIVE)
}

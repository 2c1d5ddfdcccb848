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
//! times it; the measured figures are in the README (Benchmarks).

use nalgebra::{DMatrix, DVector, Matrix2, SMatrix, Vector2, Vector6};
use thiserror::Error;

use crate::preset::{CableVector, TensionLimits, CABLES, DOF};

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
    /// t_min > t_max or a limit is not finite.
    #[error("invalid tension limits: min {min} N, max {max} N")]
    InvalidLimits {
        /// t_min \[N\].
        min: f64,
        /// t_max \[N\].
        max: f64,
    },
    /// W is rank-deficient (singular pose).
    #[error("wrench matrix is rank-deficient (singular pose)")]
    Singular,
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

fn limits_valid(limits: &TensionLimits) -> bool {
    limits.min.is_finite() && limits.max.is_finite() && limits.min <= limits.max
}

/// Whether every value is finite. All are tested (no early exit), so that
/// the usual all-finite case is one straight pass the compiler vectorises.
fn finite(values: &[f64]) -> bool {
    values.iter().fold(true, |ok, v| ok & v.is_finite())
}

fn all_finite<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> bool {
    finite(m.as_slice())
}

/// The columns of W (one per cable), i.e. the rows of W^T, as plain arrays:
/// the layout the Householder QR works in. Entry j of every column sits at
/// the same place, so the loops over the 6 columns of W^T (the dot products
/// and updates of a reflector, W t) run along contiguous memory and
/// vectorise, each lane doing the scalar operations of its column in order.
type WrenchColumns = [[f64; DOF]; CABLES];

fn columns_of(wrench_matrix: &WrenchMatrix) -> WrenchColumns {
    std::array::from_fn(|i| std::array::from_fn(|j| wrench_matrix[(j, i)]))
}

fn columns_of_jacobian(jacobian: &SMatrix<f64, CABLES, DOF>) -> WrenchColumns {
    std::array::from_fn(|i| std::array::from_fn(|j| -jacobian[(i, j)]))
}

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

/// Householder QR factorisation W^T = Q R: Q = H_0 H_1 ... H_5 (8 x 8,
/// orthogonal), R (8 x 6) upper triangular. Then W = R^T Q^T, so
///
/// * t_p = W^+ w = Q \[R_6^-T w; 0; 0\] (R_6 the top 6 x 6 block),
/// * the last two columns of Q are an orthonormal basis of ker W.
///
/// W W^T = R_6^T R_6, so |R_kk| are the diagonal of the Cholesky factor of
/// W W^T, which is what [`SINGULAR_RATIO`] tests. Plain arrays, no heap.
///
/// Each reflector is a separate monomorphised step (`const K`): the loops
/// over entries K..8 then have constant bounds, which the compiler unrolls
/// (with a run-time k they cost three times as many instructions).
struct Householder {
    /// Reflector k: H_k = I - beta_k v_k v_k^T, v_k zero above entry k.
    v: [[f64; CABLES]; DOF],
    beta: [f64; DOF],
    /// r[k][j] = R_kj for j >= k.
    r: [[f64; DOF]; DOF],
}

impl Householder {
    /// Factorises W^T (given as the columns of W), or `Singular` when W is
    /// (numerically) rank-deficient.
    fn new(columns: &WrenchColumns) -> Result<Self, TensionError> {
        let mut qr = Self {
            v: [[0.0; CABLES]; DOF],
            beta: [0.0; DOF],
            r: [[0.0; DOF]; DOF],
        };
        // Reflector 0 reads `columns` and writes the reflected columns into
        // the working copy `a`: the copy costs no separate pass (`columns`
        // stays intact for the caller's residual). Column 0 of `a` is never
        // read again.
        let scale = qr.reflector::<0>(columns);
        let mut a = [[0.0; DOF]; CABLES];
        for ((out, row), v) in a.iter_mut().zip(columns).zip(&qr.v[0]) {
            for ((x, y), s) in out[1..].iter_mut().zip(&row[1..]).zip(&scale[1..]) {
                *x = y - s * v;
            }
        }
        qr.r[0][1..].copy_from_slice(&a[0][1..]);
        qr.reflect::<1>(&mut a);
        qr.reflect::<2>(&mut a);
        qr.reflect::<3>(&mut a);
        qr.reflect::<4>(&mut a);
        qr.reflect::<5>(&mut a);
        let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
        for (k, row) in qr.r.iter().enumerate() {
            lo = lo.min(row[k].abs());
            hi = hi.max(row[k].abs());
        }
        if hi <= 0.0 || lo < SINGULAR_RATIO * hi {
            return Err(TensionError::Singular);
        }
        Ok(qr)
    }

    /// Reflector K for column K of W^T (entry K of every `a[i]`): stores
    /// v_K, beta_K and R_KK, and returns beta_K (v_K . a_j) for the columns
    /// j > K, the multiples of v_K that H_K subtracts from them.
    fn reflector<const K: usize>(&mut self, a: &WrenchColumns) -> [f64; DOF] {
        let norm = a[K..].iter().map(|row| row[K] * row[K]).sum::<f64>().sqrt();
        // Reflect onto -sign(a_KK) |a_K| e_K to avoid cancellation.
        let alpha = if a[K][K] >= 0.0 { -norm } else { norm };
        let mut vk = [0.0; CABLES];
        for (v, row) in vk[K..].iter_mut().zip(&a[K..]) {
            *v = row[K];
        }
        vk[K] -= alpha;
        let vv: f64 = vk[K..].iter().map(|x| x * x).sum();
        let b = if vv > 0.0 { 2.0 / vv } else { 0.0 };
        self.r[K][K] = alpha;
        // All dot products v_K . a_j at once (independent accumulators, one
        // per column j, each summed in order of i).
        let mut dots = [0.0; DOF];
        for (row, v) in a[K..].iter().zip(&vk[K..]) {
            for (d, x) in dots[K + 1..].iter_mut().zip(&row[K + 1..]) {
                *d += v * x;
            }
        }
        let mut scale = [0.0; DOF];
        for (s, d) in scale[K + 1..].iter_mut().zip(&dots[K + 1..]) {
            *s = b * d;
        }
        self.v[K] = vk;
        self.beta[K] = b;
        scale
    }

    /// Reflector K: zeroes column K of W^T below its diagonal and applies
    /// H_K to the columns on its right, in place; stores v_K, beta_K and
    /// row K of R.
    fn reflect<const K: usize>(&mut self, a: &mut WrenchColumns) {
        let scale = self.reflector::<K>(a);
        for (row, v) in a[K..].iter_mut().zip(&self.v[K][K..]) {
            for (x, s) in row[K + 1..].iter_mut().zip(&scale[K + 1..]) {
                *x -= s * v;
            }
        }
        self.r[K][K + 1..].copy_from_slice(&a[K][K + 1..]);
    }

    /// x_c <- H_K x_c for every column c (processed together so that their
    /// dot products overlap).
    fn apply_reflector<const K: usize, const C: usize>(&self, x: &mut [[f64; CABLES]; C]) {
        let vk = &self.v[K];
        let mut dots = [0.0; C];
        for i in K..CABLES {
            for c in 0..C {
                dots[c] += vk[i] * x[c][i];
            }
        }
        for c in 0..C {
            let s = self.beta[K] * dots[c];
            for i in K..CABLES {
                x[c][i] -= s * vk[i];
            }
        }
    }

    /// x_c <- Q x_c = H_0 (H_1 (... H_5 x_c)) for every column c.
    fn apply_q<const C: usize>(&self, x: &mut [[f64; CABLES]; C]) {
        self.apply_reflector::<5, C>(x);
        self.apply_reflector::<4, C>(x);
        self.apply_reflector::<3, C>(x);
        self.apply_reflector::<2, C>(x);
        self.apply_reflector::<1, C>(x);
        self.apply_reflector::<0, C>(x);
    }

    /// y with R_6^T y = w (forward substitution), padded with two zeros.
    fn forward(&self, wrench: &Vector6<f64>) -> [f64; CABLES] {
        let mut y = [0.0; CABLES];
        for k in 0..DOF {
            let mut s = wrench[k];
            for (row, yj) in self.r.iter().zip(&y[..k]) {
                s -= row[k] * yj;
            }
            y[k] = s / self.r[k][k];
        }
        y
    }

    /// t_p = W^+ w and the basis N = \[Q e_7, Q e_8\] in one pass over Q.
    fn particular_and_basis(&self, wrench: &Vector6<f64>) -> (CableVector, NullSpaceBasis) {
        let mut x = [[0.0; CABLES]; 3];
        x[0] = self.forward(wrench);
        x[1][DOF] = 1.0;
        x[2][DOF + 1] = 1.0;
        self.apply_q(&mut x);
        let basis = NullSpaceBasis::from_fn(|i, c| x[c + 1][i]);
        (CableVector::from(x[0]), basis)
    }

    /// t_p = W^+ w = Q \[y; 0; 0\].
    fn particular(&self, wrench: &Vector6<f64>) -> CableVector {
        let mut x = [self.forward(wrench)];
        self.apply_q(&mut x);
        CableVector::from(x[0])
    }

    /// Q e_7, Q e_8: orthonormal basis of ker W.
    fn null_basis(&self) -> NullSpaceBasis {
        let mut x = [[0.0; CABLES]; REDUNDANCY];
        for (c, col) in x.iter_mut().enumerate() {
            col[DOF + c] = 1.0;
        }
        self.apply_q(&mut x);
        NullSpaceBasis::from_fn(|i, c| x[c][i])
    }
}

/// The minimum-norm solution t_p = W^+ w = W^T (W W^T)^-1 w of W t = w \[N\],
/// computed from a Householder QR of W^T.
pub fn particular_solution(
    wrench_matrix: &WrenchMatrix,
    wrench: &Vector6<f64>,
) -> Result<CableVector, TensionError> {
    if !all_finite(wrench_matrix) || !all_finite(wrench) {
        return Err(TensionError::NonFinite);
    }
    Ok(Householder::new(&columns_of(wrench_matrix))?.particular(wrench))
}

/// An orthonormal 8 x 2 basis N of ker W (W N = 0 to about 1e-16 |W|): the
/// last two columns of Q in the Householder QR W^T = Q R.
///
/// The basis is a smooth function of W except where the sign choice of a
/// reflector flips (a_kk crossing 0); the tensions do not depend on the basis.
///
/// Errors: `NonFinite` for a NaN/infinite W, `Singular` when W is
/// rank-deficient (then ker W has dimension > 2).
pub fn null_space_basis(wrench_matrix: &WrenchMatrix) -> Result<NullSpaceBasis, TensionError> {
    if !all_finite(wrench_matrix) {
        return Err(TensionError::NonFinite);
    }
    Ok(Householder::new(&columns_of(wrench_matrix))?.null_basis())
}

/// A convex polygon in the lambda plane with at most [`POLYGON_CAPACITY`]
/// vertices in counter-clockwise order, stored without heap allocation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeasiblePolygon {
    vertices: [Vector2<f64>; POLYGON_CAPACITY],
    len: usize,
}

impl FeasiblePolygon {
    /// No vertex.
    const EMPTY: Self = Self {
        vertices: [Vector2::new(0.0, 0.0); POLYGON_CAPACITY],
        len: 0,
    };

    /// The axis-aligned box \[lo_x, hi_x\] x \[lo_y, hi_y\] (empty if lo > hi).
    pub fn from_box(lo: Vector2<f64>, hi: Vector2<f64>) -> Self {
        let mut polygon = Self::EMPTY;
        polygon.set_box(lo, hi);
        polygon
    }

    /// Makes `self` the box of [`Self::from_box`] (in place: no new array).
    fn set_box(&mut self, lo: Vector2<f64>, hi: Vector2<f64>) {
        if lo.x.is_nan()
            || lo.y.is_nan()
            || hi.x.is_nan()
            || hi.y.is_nan()
            || lo.x > hi.x
            || lo.y > hi.y
        {
            self.len = 0;
            return;
        }
        self.vertices[0] = Vector2::new(lo.x, lo.y);
        self.vertices[1] = Vector2::new(hi.x, lo.y);
        self.vertices[2] = Vector2::new(hi.x, hi.y);
        self.vertices[3] = Vector2::new(lo.x, hi.y);
        self.len = 4;
    }

    /// The vertices, counter-clockwise (consecutive duplicates possible).
    pub fn vertices(&self) -> &[Vector2<f64>] {
        &self.vertices[..self.len]
    }

    /// True when nothing is left.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Keeps the part where a . lambda <= c (Sutherland-Hodgman step).
    pub fn clip(&mut self, a: &Vector2<f64>, c: f64) {
        let input = *self;
        input.clip_into(a, c, self);
    }

    /// Whether some vertex violates a . lambda <= upper, and whether some
    /// violates -a . lambda <= lower: exactly when [`Self::clip_into`] by
    /// (a, upper), resp. (-a, lower), would change the polygon (it tests
    /// a . v - c <= 0, which is a . v <= c, and (-a) . v = -(a . v) exactly).
    // `!(d <= c)` on purpose: a NaN must count as a cut, as in `clip_into`.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    fn crosses(&self, a: &Vector2<f64>, upper: f64, lower: f64) -> (bool, bool) {
        let (mut above, mut below) = (false, false);
        for v in self.vertices() {
            let d = a.dot(v);
            above |= !(d <= upper);
            below |= !(-d <= lower);
        }
        (above, below)
    }

    /// Writes into `out` the part of `self` where a . lambda <= c.
    fn clip_into(&self, a: &Vector2<f64>, c: f64, out: &mut Self) {
        let n = self.len;
        // The count lives in a local (not in `out`) so that it stays in a register.
        let mut len = 0;
        let mut push = |v: Vector2<f64>| {
            // Exact arithmetic never exceeds 4 + 16 vertices; rounding on
            // nearly collinear vertices could, so extra ones are dropped.
            if len < POLYGON_CAPACITY {
                out.vertices[len] = v;
                len += 1;
            }
        };
        if n > 0 {
            let mut prev = self.vertices[n - 1];
            let mut d_prev = a.dot(&prev) - c;
            for &cur in &self.vertices[..n] {
                let d_cur = a.dot(&cur) - c;
                if d_cur <= 0.0 {
                    if d_prev > 0.0 {
                        push(prev + (cur - prev) * (d_prev / (d_prev - d_cur)));
                    }
                    push(cur);
                } else if d_prev <= 0.0 {
                    push(prev + (cur - prev) * (d_prev / (d_prev - d_cur)));
                }
                prev = cur;
                d_prev = d_cur;
            }
        }
        out.len = len;
    }

    /// Signed area (positive for counter-clockwise vertices), shoelace formula.
    pub fn area(&self) -> f64 {
        self.moments().0
    }

    /// Area and area-weighted centroid sum about the first vertex.
    fn moments(&self) -> (f64, Vector2<f64>) {
        let v = self.vertices();
        if v.len() < 3 {
            return (0.0, Vector2::zeros());
        }
        let origin = v[0];
        let mut area2 = 0.0;
        let mut first = Vector2::zeros();
        for k in 1..v.len() - 1 {
            let p = v[k] - origin;
            let q = v[k + 1] - origin;
            let cross = p.x * q.y - p.y * q.x;
            area2 += cross;
            first += (p + q) * cross;
        }
        (0.5 * area2, first)
    }

    /// Area centroid; for a degenerate polygon (area below [`DEGENERATE_AREA`]
    /// times the squared diameter) the midpoint of the two farthest vertices.
    /// `None` when empty.
    pub fn centroid(&self) -> Option<Vector2<f64>> {
        let v = self.vertices();
        if v.is_empty() {
            return None;
        }
        let (area, first) = self.moments();
        // Diameter estimate from the bounding box of the vertices.
        let (mut lo, mut hi) = (v[0], v[0]);
        for p in v {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        let diameter2 = (hi - lo).norm_squared();
        if area.abs() > DEGENERATE_AREA * diameter2 && area.abs() > 0.0 {
            // sum (p + q) cross / 6 / area, with cross summed as 2 * area.
            return Some(v[0] + first / (6.0 * area));
        }
        let mut best = (v[0], v[0], -1.0);
        for (i, p) in v.iter().enumerate() {
            for q in &v[i..] {
                let d = (q - p).norm_squared();
                if d > best.2 {
                    best = (*p, *q, d);
                }
            }
        }
        Some((best.0 + best.1) * 0.5)
    }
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

/// The feasible polygon {lambda : t_min <= t_p + N lambda <= t_max}, each
/// bound relaxed by `tolerance` \[N\]. Empty when infeasible. `N` must have
/// full column rank (else the result is empty).
pub fn feasible_polygon(
    particular: &CableVector,
    null_basis: &NullSpaceBasis,
    limits: &TensionLimits,
    tolerance: f64,
) -> FeasiblePolygon {
    let mut buffers = [FeasiblePolygon::EMPTY; 2];
    *clip_feasible_polygon(particular, null_basis, limits, tolerance, &mut buffers)
}

/// [`feasible_polygon`] built in `buffers` (a double buffer for the clips),
/// returned by reference: the caller reads it where it is, without a copy.
fn clip_feasible_polygon<'a>(
    particular: &CableVector,
    null_basis: &NullSpaceBasis,
    limits: &TensionLimits,
    tolerance: f64,
    buffers: &'a mut [FeasiblePolygon; 2],
) -> &'a FeasiblePolygon {
    let [first, second] = buffers;
    let gram = null_basis.transpose() * null_basis;
    let Some(gram_inv) = gram.try_inverse() else {
        first.len = 0;
        return first;
    };
    let pinv = gram_inv * null_basis.transpose(); // 2 x 8, P N = I
    let (mut lo, mut hi) = (Vector2::zeros(), Vector2::zeros());
    for i in 0..CABLES {
        let below = limits.min - tolerance - particular[i];
        let above = limits.max + tolerance - particular[i];
        for k in 0..REDUNDANCY {
            let a = pinv[(k, i)] * below;
            let b = pinv[(k, i)] * above;
            lo[k] += a.min(b);
            hi[k] += a.max(b);
        }
    }
    // Enlarge a little so that rounding in the box never cuts the polygon.
    let pad = (hi - lo) * 1e-3 + Vector2::repeat(f64::MIN_POSITIVE);
    first.set_box(lo - pad, hi + pad);
    // Double buffer: clip `polygon` into `scratch`, then swap the references.
    let (mut polygon, mut scratch) = (first, second);
    for i in 0..CABLES {
        let n = Vector2::new(null_basis[(i, 0)], null_basis[(i, 1)]);
        // Cable i: n . lambda <= t_max - t_p,i and -n . lambda <= t_p,i - t_min
        // (relaxed). Most cables cut nothing, and a clip that cuts nothing
        // returns its input unchanged: test first, clip only when needed.
        let upper = limits.max + tolerance - particular[i];
        let lower = particular[i] - limits.min + tolerance;
        let (cuts_upper, cuts_lower) = polygon.crosses(&n, upper, lower);
        if cuts_upper {
            polygon.clip_into(&n, upper, scratch);
            std::mem::swap(&mut polygon, &mut scratch);
        }
        if cuts_lower {
            polygon.clip_into(&(-n), lower, scratch);
            std::mem::swap(&mut polygon, &mut scratch);
        }
        if polygon.is_empty() {
            break;
        }
    }
    polygon
}

/// Sum of squared bound violations f(lambda), its gradient and (generalised) Hessian.
fn violation(
    tp: &CableVector,
    basis: &NullSpaceBasis,
    limits: &TensionLimits,
    lambda: &Vector2<f64>,
) -> (f64, Vector2<f64>, Matrix2<f64>) {
    let t = tp + basis * lambda;
    let mut f = 0.0;
    let mut g = Vector2::zeros();
    let mut h = Matrix2::zeros();
    for i in 0..CABLES {
        let e = if t[i] < limits.min {
            t[i] - limits.min
        } else if t[i] > limits.max {
            t[i] - limits.max
        } else {
            continue;
        };
        let n = Vector2::new(basis[(i, 0)], basis[(i, 1)]);
        f += e * e;
        g += n * (2.0 * e);
        h += n * n.transpose() * 2.0;
    }
    (f, g, h)
}

/// lambda minimising the sum of squared bound violations (module docs).
fn least_violation(
    tp: &CableVector,
    basis: &NullSpaceBasis,
    limits: &TensionLimits,
) -> Vector2<f64> {
    let gram = basis.transpose() * basis;
    let mu = 1e-12 * gram.trace() + f64::MIN_POSITIVE;
    let scale = tension_scale(tp, limits);
    let mut lambda = Vector2::zeros();
    let (mut f, mut g, mut h) = violation(tp, basis, limits, &lambda);
    for _ in 0..MAX_NEWTON_ITERATIONS {
        if f <= 0.0 {
            break;
        }
        let Some(inv) = (h + Matrix2::identity() * mu).try_inverse() else {
            break;
        };
        let step = -(inv * g);
        let slope = g.dot(&step);
        if slope.is_nan() || slope >= 0.0 {
            break;
        }
        let mut alpha = 1.0;
        let mut accepted = None;
        for _ in 0..60 {
            let candidate = lambda + step * alpha;
            let next = violation(tp, basis, limits, &candidate);
            if next.0 <= f + 1e-4 * alpha * slope {
                accepted = Some((candidate, next));
                break;
            }
            alpha *= 0.5;
        }
        let Some((candidate, next)) = accepted else {
            break;
        };
        let moved = (basis * (candidate - lambda)).amax();
        lambda = candidate;
        (f, g, h) = next;
        if moved <= 1e-14 * scale {
            break;
        }
    }
    lambda
}

fn clamp(t: &CableVector, limits: &TensionLimits) -> CableVector {
    t.map(|v| v.clamp(limits.min, limits.max))
}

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

fn solve(
    columns: &WrenchColumns,
    wrench: &Vector6<f64>,
    tp: &CableVector,
    basis: &NullSpaceBasis,
    limits: &TensionLimits,
) -> TensionSolution {
    let tolerance = FEASIBILITY_TOLERANCE * tension_scale(tp, limits);
    let mut buffers = [FeasiblePolygon::EMPTY; 2];
    let polygon = clip_feasible_polygon(tp, basis, limits, tolerance, &mut buffers);
    let (lambda, status) = match polygon.centroid() {
        Some(c) => (c, TensionStatus::Feasible),
        None => (least_violation(tp, basis, limits), TensionStatus::Saturated),
    };
    let tensions = clamp(&(tp + basis * lambda), limits);
    TensionSolution {
        tensions,
        status,
        wrench_residual: residual(columns, &tensions, wrench),
        lambda,
    }
}

/// Tension distribution of eq. (25) by the feasible-polygon centroid method
/// (module docs), with the null-space basis of [`null_space_basis`].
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

fn distribute_columns(
    columns: WrenchColumns,
    wrench: &Vector6<f64>,
    limits: &TensionLimits,
) -> TensionSolution {
    if !limits_valid(limits) || !finite(columns.as_flattened()) || !all_finite(wrench) {
        return fallback(&columns, wrench, limits, TensionStatus::InvalidInput);
    }
    let Ok(qr) = Householder::new(&columns) else {
        return fallback(&columns, wrench, limits, TensionStatus::Singular);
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

/// General tension distribution for any number of cables m >= n (the
/// cross-check of the tests; heap-allocating, not for the control loop):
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
) -> Result<Option<DVector<f64>>, TensionError> {
    use clarabel::algebra::CscMatrix;
    use clarabel::solver::{
        DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, ZeroConeT,
    };

    let (rows, m) = wrench_matrix.shape();
    if rows != wrench.len() || m < rows || m == 0 {
        return Err(TensionError::Dimensions {
            rows,
            cols: m,
            wrench: wrench.len(),
        });
    }
    if !limits_valid(limits) {
        return Err(TensionError::InvalidLimits {
            min: limits.min,
            max: limits.max,
        });
    }
    if !wrench_matrix
        .iter()
        .chain(wrench.iter())
        .all(|v| v.is_finite())
    {
        return Err(TensionError::NonFinite);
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
        .map_err(|e| TensionError::Solver(e.to_string()))?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            let s = DVector::from_column_slice(&solver.solution.x);
            let t = (t_mid + s * half).map(|v| v.clamp(limits.min, limits.max));
            Ok(Some(t))
        }
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => Ok(None),
        other => Err(TensionError::Solver(other.to_string())),
    }
}

//! The Householder QR of W^T: the minimum-norm solution t_p = W^+ w and an
//! orthonormal basis N of ker W from one factorisation.

use nalgebra::{SMatrix, Vector6};

use super::{
    all_finite, NullSpaceBasis, TensionError, WrenchMatrix, DOF, REDUNDANCY, SINGULAR_RATIO,
};
use crate::preset::{CableVector, CABLES};

/// The columns of W (one per cable), i.e. the rows of W^T, as plain arrays:
/// the layout the Householder QR works in. Entry j of every column sits at
/// the same place, so the loops over the 6 columns of W^T (the dot products
/// and updates of a reflector, W t) run along contiguous memory and
/// vectorise, each lane doing the scalar operations of its column in order.
pub(super) type WrenchColumns = [[f64; DOF]; CABLES];

/// The columns of `wrench_matrix` = W.
pub(super) fn columns_of(wrench_matrix: &WrenchMatrix) -> WrenchColumns {
    std::array::from_fn(|i| std::array::from_fn(|j| wrench_matrix[(j, i)]))
}

/// The columns of W = -J^T from the cable Jacobian J (8 x 6).
pub(super) fn columns_of_jacobian(jacobian: &SMatrix<f64, CABLES, DOF>) -> WrenchColumns {
    std::array::from_fn(|i| std::array::from_fn(|j| -jacobian[(i, j)]))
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
/// (with a run-time k it does not).
pub(super) struct Householder {
    /// Reflector k: H_k = I - beta_k v_k v_k^T, v_k zero above entry k.
    v: [[f64; CABLES]; DOF],
    beta: [f64; DOF],
    /// r[k][j] = R_kj for j >= k.
    r: [[f64; DOF]; DOF],
}

impl Householder {
    /// Factorises W^T (given as the columns of W), or `Singular` when W is
    /// (numerically) rank-deficient.
    pub(super) fn new(columns: &WrenchColumns) -> Result<Self, TensionError> {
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

    /// Q \[y_k; 0; 0\] (R_6^T y_k = w_k) for each of the C - 2 `wrenches`,
    /// then Q e_7 and Q e_8, in one pass over Q.
    fn particulars_and_basis<const C: usize>(
        &self,
        wrenches: &[&Vector6<f64>],
    ) -> [[f64; CABLES]; C] {
        let n = C - REDUNDANCY;
        debug_assert_eq!(wrenches.len(), n);
        let mut x = [[0.0; CABLES]; C];
        for (column, wrench) in x.iter_mut().zip(wrenches) {
            *column = self.forward(wrench);
        }
        x[n][DOF] = 1.0;
        x[n + 1][DOF + 1] = 1.0;
        self.apply_q(&mut x);
        x
    }

    /// t_p = W^+ w and the basis N = \[Q e_7, Q e_8\] in one pass over Q.
    pub(super) fn particular_and_basis(
        &self,
        wrench: &Vector6<f64>,
    ) -> (CableVector, NullSpaceBasis) {
        let x = self.particulars_and_basis::<3>(&[wrench]);
        let basis = NullSpaceBasis::from_fn(|i, c| x[c + 1][i]);
        (CableVector::from(x[0]), basis)
    }

    /// t_p = W^+ w, W^+ `part` and the basis N in one pass over Q.
    pub(super) fn particular_pair_and_basis(
        &self,
        wrench: &Vector6<f64>,
        part: &Vector6<f64>,
    ) -> (CableVector, CableVector, NullSpaceBasis) {
        let x = self.particulars_and_basis::<4>(&[wrench, part]);
        let basis = NullSpaceBasis::from_fn(|i, c| x[c + 2][i]);
        (CableVector::from(x[0]), CableVector::from(x[1]), basis)
    }

    /// t_p = W^+ w = Q \[y; 0; 0\].
    pub(super) fn particular(&self, wrench: &Vector6<f64>) -> CableVector {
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

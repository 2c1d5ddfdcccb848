//! A x = b for the 6 x 6 symmetric positive definite A_eq, by an L D L^T
//! factorisation written out for the fixed size.

use nalgebra::{Matrix6, Vector6};

/// Column `J` of the factorisation A = L D L^T (lower triangle of `a`, L
/// unit lower triangular): L_iJ into `l`, L_iJ D_J into `u` and 1 / D_J into
/// `inv`; false when the pivot D_J is not positive (A not positive definite).
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn ldl_column<const J: usize>(
    a: &Matrix6<f64>,
    l: &mut [[f64; 6]; 6],
    u: &mut [[f64; 6]; 6],
    inv: &mut [f64; 6],
) -> bool {
    // D_J = A_JJ - sum_k L_Jk (L_Jk D_k); u holds the products, which are
    // ready before the pivot's division (only L waits for it).
    // The last term, L_J,J-1 (L_J,J-1 D_J-1) = u_J,J-1^2 / D_J-1, waits on
    // the previous pivot's division: as (u u) r it is one product after it.
    let mut d = a[(J, J)];
    if J > 0 {
        for k in 0..J - 1 {
            d -= l[J][k] * u[J][k];
        }
        d -= (u[J][J - 1] * u[J][J - 1]) * inv[J - 1];
    }
    // Also refuses NaN.
    if d.is_nan() || d <= 0.0 {
        return false;
    }
    let r = 1.0 / d;
    inv[J] = r;
    for i in J + 1..6 {
        let mut v = a[(i, J)];
        if J > 0 {
            for k in 0..J - 1 {
                v -= l[i][k] * u[J][k];
            }
            v -= (u[i][J - 1] * u[J][J - 1]) * inv[J - 1];
        }
        u[i][J] = v;
        l[i][J] = v * r;
    }
    true
}

/// Solves A x = b for a symmetric positive definite 6 x 6 A (reads the
/// lower triangle); None when A is not positive definite.
///
/// Written out for the fixed size: nalgebra's generic `cholesky().solve()`
/// costs more (see docs/benchmarks.md). A = L D L^T
/// rather than L L^T: the plant's three right-hand sides per step wait on
/// this chain, and L D L^T has no square root on it (one division per
/// column instead of a square root and a division), and its triangular
/// solves have unit diagonals (no multiplication by 1 / L_ii per row).
// Index loops read like the textbook algorithm here.
#[allow(clippy::needless_range_loop)]
pub(crate) fn solve_spd(a: &Matrix6<f64>, b: &Vector6<f64>) -> Option<Vector6<f64>> {
    const N: usize = 6;
    let mut l = [[0.0f64; N]; N];
    let mut u = [[0.0f64; N]; N];
    let mut inv = [0.0f64; N];
    // One call per column with J a constant, so that every loop has a fixed
    // trip count and unrolls (as a loop over j the inner loops did not).
    let factored = ldl_column::<0>(a, &mut l, &mut u, &mut inv)
        && ldl_column::<1>(a, &mut l, &mut u, &mut inv)
        && ldl_column::<2>(a, &mut l, &mut u, &mut inv)
        && ldl_column::<3>(a, &mut l, &mut u, &mut inv)
        && ldl_column::<4>(a, &mut l, &mut u, &mut inv)
        && ldl_column::<5>(a, &mut l, &mut u, &mut inv);
    if !factored {
        return None;
    }
    // L z = b, then L^T x = D^-1 z.
    let mut z = [0.0f64; N];
    for i in 0..N {
        let mut v = b[i];
        for k in 0..i {
            v -= l[i][k] * z[k];
        }
        z[i] = v;
    }
    let mut x = Vector6::zeros();
    for i in (0..N).rev() {
        let mut v = z[i] * inv[i];
        // x_(i+1), the latest, subtracted last: the chain from row to row
        // is then one product and one subtraction.
        for k in (i + 1..N).rev() {
            v -= l[k][i] * x[k];
        }
        x[i] = v;
    }
    Some(x)
}

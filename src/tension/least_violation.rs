//! The infeasible case: the null-space coordinates that minimise the sum
//! of the squared bound violations (see the module docs of `tension`).

use nalgebra::{Matrix2, Vector2};

use super::{tension_scale, NullSpaceBasis, MAX_NEWTON_ITERATIONS};
use crate::preset::{CableVector, TensionLimits, CABLES};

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
pub(super) fn least_violation(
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

//! Kutta's third-order Runge-Kutta method: in fixed substeps, and with the
//! midpoint method as embedded second-order solution for error control.

use nalgebra::SVector;

use super::embedded::{EmbeddedPair, Trial};
use super::{tag_time, IntegrationError, Statistics, TaggedRhs};

/// Kutta's third-order method with the midpoint method as embedded
/// second-order solution.
pub(super) struct Kutta32;

impl EmbeddedPair for Kutta32 {
    const EXPONENT: f64 = -1.0 / 3.0;
    // 0.9 0.005^(-1/3) = 5.26.
    const LARGE_FACTOR_NORM: f64 = 0.005;

    #[inline(always)]
    fn trial<const N: usize, E>(
        rhs: &mut impl TaggedRhs<N, E>,
        t: f64,
        y: &SVector<f64, N>,
        k1: &SVector<f64, N>,
        h: f64,
        _t_new: f64,
    ) -> Result<Trial<N>, IntegrationError<E>> {
        let (k2, k3) = kutta3_stages(rhs, t, y, k1, h)?;
        Ok(Trial {
            y: y + kutta3_increment(k1, &k2, &k3, h),
            // y3 - (y + h k2) = h/6 (k1 - 2 k2 + k3)
            error: (k1 - k2 * 2.0 + k3) * (h / 6.0),
            end_derivative: None,
        })
    }
}

/// The second and third stages of Kutta's method from (t, y) with k1.
#[inline(always)]
fn kutta3_stages<const N: usize, E>(
    rhs: &mut impl TaggedRhs<N, E>,
    t: f64,
    y: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
) -> Result<(SVector<f64, N>, SVector<f64, N>), IntegrationError<E>> {
    let k2 = rhs(t + 0.5 * h, &(y + k1 * (0.5 * h)))?;
    let k3 = rhs(t + h, &(y + (k2 * 2.0 - k1) * h))?;
    Ok((k2, k3))
}

/// Kutta's third-order increment h/6 (k1 + 4 k2 + k3).
#[inline(always)]
fn kutta3_increment<const N: usize>(
    k1: &SVector<f64, N>,
    k2: &SVector<f64, N>,
    k3: &SVector<f64, N>,
    h: f64,
) -> SVector<f64, N> {
    (k1 + k2 * 4.0 + k3) * (h / 6.0)
}

/// Integrates y' = f(t, y) from `t0` to `t1` with Kutta's third-order
/// Runge-Kutta method in equal substeps of at most `max_step`, and returns
/// y(t1) ([`super::Solver::Kutta3`]); counts the substeps in `stats`.
pub(super) fn integrate_fixed<const N: usize, E, F>(
    f: F,
    t0: f64,
    t1: f64,
    y0: &SVector<f64, N>,
    dy0: Option<&SVector<f64, N>>,
    max_step: f64,
    stats: &mut Statistics,
) -> Result<SVector<f64, N>, IntegrationError<E>>
where
    F: FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
{
    let mut rhs = tag_time(f);
    let span = t1 - t0;
    if span <= 0.0 {
        return Ok(*y0);
    }
    // The smallest number of equal substeps that respects max_step, with a
    // relative slack of 1e-6: t1 - t0 of a 1 ms communication step late in a
    // run differs from 1 ms by round-off, which must not double the work.
    let substeps = (span / max_step * (1.0 - 1e-6)).ceil().max(1.0);
    // A guard for direct callers (the plant refuses max_step < 1 us): more
    // substeps than this is a step size that cannot be meant.
    if substeps.is_nan() || substeps > 1e9 {
        return Err(IntegrationError::StepSizeUnderflow {
            time: t0,
            step: max_step,
        });
    }
    let h = span / substeps;
    let mut y = *y0;
    for k in 0..substeps as u64 {
        let t = t0 + k as f64 * h;
        let k1 = match (k, dy0) {
            (0, Some(d)) => *d,
            _ => rhs(t, &y)?,
        };
        let (k2, k3) = kutta3_stages(&mut rhs, t, &y, &k1, h)?;
        y += kutta3_increment(&k1, &k2, &k3, h);
        stats.accepted += 1;
    }
    if !y.iter().all(|v| v.is_finite()) {
        return Err(IntegrationError::NotFinite { time: t1 });
    }
    Ok(y)
}

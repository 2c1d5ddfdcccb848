//! The plant's explicit Runge-Kutta integrators, allocation-free.
//!
//! - [`integrate_kutta32`]: Kutta's third-order method with error control,
//!   the embedded second-order midpoint solution as estimate (the plant's
//!   default). Three evaluations per step, the cost of the fixed-step method
//!   whenever the tolerance accepts the whole communication step.
//! - [`integrate`] / [`integrate_from`]: Dormand-Prince 5(4) with error
//!   control, seven evaluations per step (six with FSAL).
//! - [`integrate_kutta3`]: Kutta's third-order method in fixed substeps.
//!
//! With error control the step is chosen from the local error estimate, so
//! the plant stays accurate and stable for any communication step a master
//! chooses (the smooth Coulomb friction makes the system stiff near rest;
//! the control then simply takes smaller steps). Both error-controlled
//! methods share one step-size control (`integrate_adaptive`).

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// Error tolerances of the step-size control.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tolerance {
    /// Relative tolerance per component.
    pub relative: f64,
    /// Absolute tolerance per component (in the state's units).
    pub absolute: f64,
}

/// Counters of one integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Statistics {
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps.
    pub rejected: u64,
}

/// Why an integration failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IntegrationError<E> {
    /// The right-hand side refused the state.
    #[error("right-hand side failed at t = {time}: {source}")]
    RightHandSide {
        /// Time of the failed evaluation \[s\].
        time: f64,
        /// What the right-hand side said.
        source: E,
    },
    /// The step size fell below the resolution of the time axis.
    #[error("step size underflow at t = {time} (h = {step:e})")]
    StepSizeUnderflow {
        /// Time reached \[s\].
        time: f64,
        /// Last step tried \[s\].
        step: f64,
    },
    /// The state became NaN or infinite.
    #[error("state is not finite at t = {time}")]
    NotFinite {
        /// Time reached \[s\].
        time: f64,
    },
}

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
// Difference between the 5th- and the embedded 4th-order weights.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

/// The right-hand side with its errors tagged with the time of the evaluation.
fn tag_time<const N: usize, E>(
    mut f: impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
) -> impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, IntegrationError<E>> {
    move |t, y| f(t, y).map_err(|source| IntegrationError::RightHandSide { time: t, source })
}

/// Integrates y' = f(t, y) from `t0` to `t1` and returns y(t1).
///
/// `step` is the initial step guess; on return it holds the step the error
/// control proposes next, so that consecutive calls continue smoothly.
pub fn integrate<const N: usize, E, F>(
    f: F,
    t0: f64,
    t1: f64,
    y0: &SVector<f64, N>,
    tolerance: &Tolerance,
    step: &mut f64,
    stats: &mut Statistics,
) -> Result<SVector<f64, N>, IntegrationError<E>>
where
    F: FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
{
    integrate_from(f, t0, t1, y0, None, tolerance, step, stats)
}

/// [`integrate`] with the derivative at the start, f(t0, y0), when the caller
/// already has it (the plant computed it for its outputs): it saves one of
/// the seven evaluations of a step. It must equal f(t0, y0) exactly for the
/// result to be the same as [`integrate`]'s.
#[allow(clippy::too_many_arguments)]
pub fn integrate_from<const N: usize, E, F>(
    f: F,
    t0: f64,
    t1: f64,
    y0: &SVector<f64, N>,
    dy0: Option<&SVector<f64, N>>,
    tolerance: &Tolerance,
    step: &mut f64,
    stats: &mut Statistics,
) -> Result<SVector<f64, N>, IntegrationError<E>>
where
    F: FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
{
    integrate_adaptive::<DormandPrince, N, E, F>(f, t0, t1, y0, dy0, tolerance, step, stats)
}

/// Integrates y' = f(t, y) from `t0` to `t1` with Kutta's third-order method
/// and error control, and returns y(t1). `dy0` and `step` as for
/// [`integrate_from`].
///
/// The error estimate is the difference to the embedded second-order
/// midpoint solution y + h k2, which costs no evaluation: a step takes three
/// evaluations (two when `dy0` is known), like [`integrate_kutta3`], and a
/// step that meets the tolerance gives the same bits as [`integrate_kutta3`]'s
/// substep of the same size. The method is not "first same as last": after
/// an accepted substep inside the interval the next one evaluates its start.
#[allow(clippy::too_many_arguments)]
pub fn integrate_kutta32<const N: usize, E, F>(
    f: F,
    t0: f64,
    t1: f64,
    y0: &SVector<f64, N>,
    dy0: Option<&SVector<f64, N>>,
    tolerance: &Tolerance,
    step: &mut f64,
    stats: &mut Statistics,
) -> Result<SVector<f64, N>, IntegrationError<E>>
where
    F: FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
{
    integrate_adaptive::<Kutta32, N, E, F>(f, t0, t1, y0, dy0, tolerance, step, stats)
}

/// One tried step of an embedded pair.
struct Trial<const N: usize> {
    /// The higher-order solution at the end of the step.
    y: SVector<f64, N>,
    /// Its estimated local error (difference to the embedded solution).
    error: SVector<f64, N>,
    /// f at the end of the step, when the method evaluates it anyway.
    end_derivative: Option<SVector<f64, N>>,
}

/// An explicit Runge-Kutta method with an embedded error estimate.
trait EmbeddedPair {
    /// -1 / (q + 1) for an error estimate of order q + 1 in h: the step
    /// factor is 0.9 norm^EXPONENT.
    const EXPONENT: f64;

    /// An error norm at or below which 0.9 norm^EXPONENT exceeds the
    /// largest step factor, 5, with a margin (0.9 LARGE^EXPONENT >= 5.2):
    /// the factor is then 5 without computing the power.
    const LARGE_FACTOR_NORM: f64;

    /// One step of size `h` from (t, y) with k1 = f(t, y), landing at `t_new`.
    fn trial<const N: usize, E>(
        rhs: &mut impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, IntegrationError<E>>,
        t: f64,
        y: &SVector<f64, N>,
        k1: &SVector<f64, N>,
        h: f64,
        t_new: f64,
    ) -> Result<Trial<N>, IntegrationError<E>>;
}

/// Dormand-Prince 5(4), first same as last.
struct DormandPrince;

impl EmbeddedPair for DormandPrince {
    const EXPONENT: f64 = -0.2;
    // 0.9 (1.5e-4)^-0.2 = 5.23.
    const LARGE_FACTOR_NORM: f64 = 1.5e-4;

    #[inline(always)]
    fn trial<const N: usize, E>(
        rhs: &mut impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, IntegrationError<E>>,
        t: f64,
        y: &SVector<f64, N>,
        k1: &SVector<f64, N>,
        h: f64,
        t_new: f64,
    ) -> Result<Trial<N>, IntegrationError<E>> {
        let k1 = *k1;
        let k2 = rhs(t + C2 * h, &(y + k1 * (A21 * h)))?;
        let k3 = rhs(t + C3 * h, &(y + (k1 * A31 + k2 * A32) * h))?;
        let k4 = rhs(t + C4 * h, &(y + (k1 * A41 + k2 * A42 + k3 * A43) * h))?;
        let k5 = rhs(
            t + C5 * h,
            &(y + (k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54) * h),
        )?;
        let k6 = rhs(
            t + h,
            &(y + (k1 * A61 + k2 * A62 + k3 * A63 + k4 * A64 + k5 * A65) * h),
        )?;
        let y_new = y + (k1 * B1 + k3 * B3 + k4 * B4 + k5 * B5 + k6 * B6) * h;
        let k7 = rhs(t_new, &y_new)?;
        let error = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * h;
        Ok(Trial {
            y: y_new,
            error,
            end_derivative: Some(k7),
        })
    }
}

/// Kutta's third-order method with the midpoint method as embedded
/// second-order solution.
struct Kutta32;

impl EmbeddedPair for Kutta32 {
    const EXPONENT: f64 = -1.0 / 3.0;
    // 0.9 0.005^(-1/3) = 5.26.
    const LARGE_FACTOR_NORM: f64 = 0.005;

    #[inline(always)]
    fn trial<const N: usize, E>(
        rhs: &mut impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, IntegrationError<E>>,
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
    rhs: &mut impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, IntegrationError<E>>,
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

/// The step-size control shared by the embedded pairs.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn integrate_adaptive<P: EmbeddedPair, const N: usize, E, F>(
    f: F,
    t0: f64,
    t1: f64,
    y0: &SVector<f64, N>,
    dy0: Option<&SVector<f64, N>>,
    tolerance: &Tolerance,
    step: &mut f64,
    stats: &mut Statistics,
) -> Result<SVector<f64, N>, IntegrationError<E>>
where
    F: FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
{
    let mut rhs = tag_time(f);
    let span = t1 - t0;
    let mut t = t0;
    let mut y = *y0;
    if span <= 0.0 {
        return Ok(y);
    }
    let mut h = if step.is_finite() && *step > 0.0 {
        step.min(span)
    } else {
        span
    };
    let mut k1 = match dy0 {
        Some(d) => *d,
        None => rhs(t, &y)?,
    };
    loop {
        let remaining = t1 - t;
        // Land exactly on t1, and avoid a sliver of a last step.
        let last = h >= remaining * (1.0 - 1e-12) || remaining - h < 1e-3 * h;
        let h_try = if last { remaining } else { h };
        let t_new = if last { t1 } else { t + h_try };
        let trial = P::trial(&mut rhs, t, &y, &k1, h_try, t_new)?;
        let y_new = trial.y;
        let error = trial.error;
        let mut sum = 0.0;
        for i in 0..N {
            let scale = tolerance.absolute + tolerance.relative * y[i].abs().max(y_new[i].abs());
            sum += (error[i] / scale).powi(2);
        }
        let norm = (sum / N as f64).sqrt();
        if !norm.is_finite() {
            stats.rejected += 1;
            h = h_try * 0.2;
        } else if norm <= 1.0 {
            stats.accepted += 1;
            t = t_new;
            y = y_new;
            // Smooth stretches have tiny errors: the power (glibc's pow,
            // 1.5 % of the closed loop) only when it can matter.
            let factor = if norm <= P::LARGE_FACTOR_NORM {
                5.0
            } else {
                (0.9 * norm.powf(P::EXPONENT)).clamp(0.2, 5.0)
            };
            let proposal = h_try * factor;
            if last {
                if !y.iter().all(|v| v.is_finite()) {
                    return Err(IntegrationError::NotFinite { time: t });
                }
                // A last step shortened to land on t1 says little about the
                // step the dynamics allow: keep the larger proposal.
                *step = if h_try < h { h.max(proposal) } else { proposal };
                return Ok(y);
            }
            k1 = match trial.end_derivative {
                Some(k) => k, // first same as last
                None => rhs(t, &y)?,
            };
            h = proposal;
        } else {
            stats.rejected += 1;
            h = h_try * (0.9 * norm.powf(P::EXPONENT)).max(0.2);
        }
        if h <= 1e-14 * t.abs().max(1.0) {
            return Err(IntegrationError::StepSizeUnderflow { time: t, step: h });
        }
    }
}

/// Integrates y' = f(t, y) from `t0` to `t1` with Kutta's third-order
/// Runge-Kutta method in equal substeps of at most `max_step`, and returns
/// y(t1). `dy0`, when given, is f(t0, y0) (as for [`integrate_from`]).
///
/// Three evaluations per substep (two when `dy0` is known), no error control:
/// the caller picks `max_step` inside the method's stability region, which
/// reaches |h lambda| = 2.51 on the negative real axis.
#[allow(clippy::too_many_arguments)]
pub fn integrate_kutta3<const N: usize, E, F>(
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Below `LARGE_FACTOR_NORM` the power would have given the largest
    /// factor anyway: skipping it changes no step size.
    fn skipping_the_power_changes_nothing<P: EmbeddedPair>() {
        let factor = |norm: f64| (0.9 * norm.powf(P::EXPONENT)).clamp(0.2, 5.0);
        assert!(0.9 * P::LARGE_FACTOR_NORM.powf(P::EXPONENT) >= 5.2);
        for k in 0..=10_000 {
            // Log-spaced from 1e-300 up to the bound itself.
            let norm = P::LARGE_FACTOR_NORM * 10f64.powf(-300.0 * k as f64 / 10_000.0);
            assert_eq!(factor(norm), 5.0, "{norm}");
        }
        // Above it the power matters (the bound is not needlessly low).
        assert!(factor(P::LARGE_FACTOR_NORM * 10.0) < 5.0);
    }

    #[test]
    fn the_largest_step_factor_needs_no_power_below_the_bound() {
        skipping_the_power_changes_nothing::<Kutta32>();
        skipping_the_power_changes_nothing::<DormandPrince>();
    }
}

//! The step-size control of the embedded Runge-Kutta pairs.

use nalgebra::SVector;

use super::{tag_time, IntegrationError, Integrator, TaggedRhs};

/// One tried step of an embedded pair.
pub(super) struct Trial<const N: usize> {
    /// The higher-order solution at the end of the step.
    pub y: SVector<f64, N>,
    /// Its estimated local error (difference to the embedded solution).
    pub error: SVector<f64, N>,
    /// f at the end of the step, when the method evaluates it anyway.
    pub end_derivative: Option<SVector<f64, N>>,
}

/// An explicit Runge-Kutta method with an embedded error estimate.
pub(super) trait EmbeddedPair {
    /// -1 / (q + 1) for an error estimate of order q + 1 in h: the step
    /// factor is 0.9 norm^EXPONENT.
    const EXPONENT: f64;

    /// An error norm at or below which 0.9 norm^EXPONENT exceeds the
    /// largest step factor, 5, with a margin (0.9 LARGE^EXPONENT >= 5.2):
    /// the factor is then 5 without computing the power.
    const LARGE_FACTOR_NORM: f64;

    /// One step of size `h` from (t, y) with k1 = f(t, y), landing at `t_new`.
    fn trial<const N: usize, E>(
        rhs: &mut impl TaggedRhs<N, E>,
        t: f64,
        y: &SVector<f64, N>,
        k1: &SVector<f64, N>,
        h: f64,
        t_new: f64,
    ) -> Result<Trial<N>, IntegrationError<E>>;
}

/// Integrates y' = f(t, y) from `t0` to `t1` with the pair `P` under the
/// integrator's tolerance, starting from its step hint and leaving there
/// the step proposed next; counts the steps in its statistics. `units` as
/// for [`Integrator::integrate_in_units`].
pub(super) fn integrate_adaptive<P: EmbeddedPair, const N: usize, E, F>(
    f: F,
    t0: f64,
    t1: f64,
    y0: &SVector<f64, N>,
    dy0: Option<&SVector<f64, N>>,
    units: Option<&SVector<f64, N>>,
    integrator: &mut Integrator,
) -> Result<SVector<f64, N>, IntegrationError<E>>
where
    F: FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
{
    let Integrator {
        tolerance,
        step_hint: step,
        statistics: stats,
        ..
    } = integrator;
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
    let mut trials: u64 = 0;
    loop {
        trials += 1;
        if trials > super::MAX_TRIALS {
            return Err(IntegrationError::TooManySteps {
                time: t,
                trials: super::MAX_TRIALS,
                step: h,
            });
        }
        let remaining = t1 - t;
        // Land exactly on t1, and avoid a sliver of a last step.
        let last = h >= remaining * (1.0 - 1e-12) || remaining - h < 1e-3 * h;
        let h_try = if last { remaining } else { h };
        let t_new = if last { t1 } else { t + h_try };
        let trial = P::trial(&mut rhs, t, &y, &k1, h_try, t_new)?;
        let y_new = trial.y;
        let error = trial.error;
        let mut sum = 0.0;
        match units {
            None => {
                for i in 0..N {
                    let size = y[i].abs().max(y_new[i].abs());
                    let scale = tolerance.absolute + tolerance.relative * size;
                    sum += (error[i] / scale).powi(2);
                }
            }
            Some(u) => {
                for i in 0..N {
                    let size = u[i] * y[i].abs().max(y_new[i].abs());
                    let scale = tolerance.absolute + tolerance.relative * size;
                    sum += (u[i] * error[i] / scale).powi(2);
                }
            }
        }
        let norm = (sum / N as f64).sqrt();
        if !norm.is_finite() {
            stats.rejected += 1;
            h = h_try * 0.2;
        } else if norm <= 1.0 {
            stats.accepted += 1;
            t = t_new;
            y = y_new;
            // Smooth stretches have tiny errors: the power (a call of
            // glibc's pow) only when it can matter.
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

#[cfg(test)]
mod tests {
    use super::super::dormand_prince::DormandPrince;
    use super::super::kutta::Kutta32;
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

    /// A problem whose explicit stability limit (h < 3.3 / 1e12 s for
    /// Dormand-Prince on y' = -1e12 y) would need some 3e11 steps over one
    /// second is refused after MAX_TRIALS, not integrated for hours.
    #[test]
    fn a_call_that_needs_too_many_steps_is_refused() {
        use super::super::{Integrator, Solver, Tolerance};
        let integrator_for = || {
            Integrator::new(
                Solver::DormandPrince,
                Tolerance {
                    relative: 1e-9,
                    absolute: 1e-12,
                },
                f64::NAN,
            )
        };
        let mut integrator = integrator_for();
        let y0 = SVector::<f64, 1>::new(1.0);
        let rhs = |_t: f64, y: &SVector<f64, 1>| Ok::<_, ()>(y * -1e12);
        match integrator.integrate(rhs, 0.0, 1.0, &y0, None) {
            Err(IntegrationError::TooManySteps { trials, time, .. }) => {
                assert_eq!(trials, super::super::MAX_TRIALS);
                assert!(time > 0.0 && time < 1e-3, "{time}");
            }
            other => panic!("{other:?}"),
        }
        let s = integrator.statistics;
        assert_eq!(s.accepted + s.rejected, super::super::MAX_TRIALS);
        // The same problem over a span it can take is integrated.
        let mut integrator = integrator_for();
        let y = integrator.integrate(rhs, 0.0, 1e-8, &y0, None).unwrap();
        assert!(y[0].abs() < 1e-9, "{y}");
    }

    #[test]
    fn the_largest_step_factor_needs_no_power_below_the_bound() {
        skipping_the_power_changes_nothing::<Kutta32>();
        skipping_the_power_changes_nothing::<DormandPrince>();
    }
}

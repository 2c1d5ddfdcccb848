//! The plant's explicit Runge-Kutta integrators, allocation-free, behind one
//! entry point: [`Integrator::integrate`] with the method chosen by
//! [`Solver`].
//!
//! - [`Solver::Kutta32`]: Kutta's third-order method with error control,
//!   the embedded second-order midpoint solution as estimate (the plant's
//!   default). Three evaluations per step, the cost of the fixed-step method
//!   whenever the tolerance accepts the whole communication step.
//! - [`Solver::DormandPrince`]: Dormand-Prince 5(4) with error control,
//!   seven evaluations per step (six with FSAL).
//! - [`Solver::Kutta3`]: Kutta's third-order method in fixed substeps.
//!
//! With error control the step is chosen from the local error estimate, so
//! the plant stays accurate and stable for any communication step a master
//! chooses (the smooth Coulomb friction makes the system stiff near rest;
//! the control then simply takes smaller steps). Both error-controlled
//! methods share one step-size control (`embedded`).

mod dormand_prince;
mod embedded;
mod kutta;

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use dormand_prince::DormandPrince;
use embedded::integrate_adaptive;
use kutta::{integrate_fixed, Kutta32};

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

/// Most steps (accepted and rejected) an error-controlled call may try:
/// a 1 ms interval in steps of 10 ns. The plant's solvers take one or two
/// per millisecond.
pub const MAX_TRIALS: u64 = 100_000;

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
    /// The error control asked for more than [`MAX_TRIALS`] steps in one
    /// call: dynamics far faster than the interval (a platform falling on
    /// slack cables, a state leaving the model's range), which would
    /// otherwise take steps near the time axis' resolution for hours.
    #[error("more than {trials} error-controlled steps in one call, at t = {time} (h = {step:e}): the dynamics are far faster than the interval")]
    TooManySteps {
        /// Time reached \[s\].
        time: f64,
        /// Steps tried (accepted and rejected).
        trials: u64,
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

/// The integration method.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Solver {
    /// Dormand-Prince 5(4) with error control (`tolerance`): accurate for any
    /// communication step, about seven right-hand sides per millisecond.
    DormandPrince,
    /// Kutta's third-order Runge-Kutta in equal substeps of at most
    /// `max_step` \[s\]: three right-hand sides per substep (two when the
    /// caller supplies f(t0, y0)), no error control. `max_step` must be
    /// inside the method's stability region, which reaches |h lambda| = 2.51
    /// on the negative real axis (the plant checks it, see
    /// [`crate::plant::kutta3_step_limit`]).
    Kutta3 {
        /// Largest substep \[s\].
        max_step: f64,
    },
    /// Kutta's third-order Runge-Kutta with error control (`tolerance`), the
    /// embedded midpoint solution as error estimate: three right-hand sides
    /// per substep (two when the caller supplies f(t0, y0)), and a step the
    /// tolerance accepts whole is [`Solver::Kutta3`]'s step to the bit.
    Kutta32,
}

/// An integrator: its method, its tolerance, and what it carries from one
/// call of [`Integrator::integrate`] to the next (the step the error control
/// proposes, the step counters).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Integrator {
    /// The method.
    pub solver: Solver,
    /// Error tolerances of the error-controlled methods (the fixed-step
    /// method ignores them).
    pub tolerance: Tolerance,
    /// First step the error control tries in the next call \[s\]: on return
    /// the step it proposes next, so that consecutive calls continue
    /// smoothly. Not finite or not positive: the whole interval. The
    /// fixed-step method neither reads nor changes it.
    pub step_hint: f64,
    /// Steps accepted and rejected by every call so far.
    pub statistics: Statistics,
}

impl Integrator {
    /// An integrator that has not taken a step yet, whose first trial step
    /// is `first_step` \[s\].
    pub fn new(solver: Solver, tolerance: Tolerance, first_step: f64) -> Self {
        Self {
            solver,
            tolerance,
            step_hint: first_step,
            statistics: Statistics::default(),
        }
    }

    /// Integrates y' = f(t, y) from `t0` to `t1` and returns y(t1).
    ///
    /// `dy0` is f(t0, y0) when the caller already has it (the plant computed
    /// it for its outputs): it saves one evaluation. It must equal f(t0, y0)
    /// exactly for the result to be the same as without it.
    ///
    /// On error, `step_hint` and `statistics` may hold the values of the
    /// steps taken before the failure: a caller that must stay unchanged
    /// works on a copy.
    pub fn integrate<const N: usize, E, F>(
        &mut self,
        f: F,
        t0: f64,
        t1: f64,
        y0: &SVector<f64, N>,
        dy0: Option<&SVector<f64, N>>,
    ) -> Result<SVector<f64, N>, IntegrationError<E>>
    where
        F: FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
    {
        self.integrate_in_units(f, t0, t1, y0, dy0, None)
    }

    /// [`Integrator::integrate`] with the error control measuring component
    /// i in units of `units[i]` (the tolerance's unit per unit of the
    /// component, e.g. the winch ratio r \[m/rad\] for a winch angle whose
    /// error is to count as the cable length it pays out). `None`: every
    /// component in the tolerance's units, exactly as `integrate`.
    pub fn integrate_in_units<const N: usize, E, F>(
        &mut self,
        f: F,
        t0: f64,
        t1: f64,
        y0: &SVector<f64, N>,
        dy0: Option<&SVector<f64, N>>,
        units: Option<&SVector<f64, N>>,
    ) -> Result<SVector<f64, N>, IntegrationError<E>>
    where
        F: FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
    {
        match self.solver {
            Solver::DormandPrince => {
                integrate_adaptive::<DormandPrince, N, E, F>(f, t0, t1, y0, dy0, units, self)
            }
            Solver::Kutta3 { max_step } => {
                integrate_fixed(f, t0, t1, y0, dy0, max_step, &mut self.statistics)
            }
            Solver::Kutta32 => {
                integrate_adaptive::<Kutta32, N, E, F>(f, t0, t1, y0, dy0, units, self)
            }
        }
    }
}

/// A right-hand side y' = f(t, y) whose errors carry the time of the
/// evaluation (what the methods call, see [`tag_time`]).
trait TaggedRhs<const N: usize, E>:
    FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, IntegrationError<E>>
{
}

impl<const N: usize, E, F> TaggedRhs<N, E> for F where
    F: FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, IntegrationError<E>>
{
}

/// The right-hand side with its errors tagged with the time of the evaluation.
fn tag_time<const N: usize, E>(
    mut f: impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
) -> impl TaggedRhs<N, E> {
    move |t, y| f(t, y).map_err(|source| IntegrationError::RightHandSide { time: t, source })
}

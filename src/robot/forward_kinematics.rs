//! Forward kinematics: the pose from the eight cable lengths (8 equations,
//! 6 unknowns), and the pose rate from the cable speeds.
//!
//! The pose is the least-squares solution of l(x) = l_measured, found by
//! Levenberg-Marquardt from a starting pose (the previous pose when
//! tracking: a warm start converges in two or three iterations). The rate
//! solves L_dot = J x_dot in the least-squares sense with the Jacobian J of
//! eq. (8) at that pose. Both are pure and allocate nothing (fixed-size
//! matrices). Tested in `tests/forward_kinematics.rs`.

use nalgebra::{Matrix6, SMatrix, Vector6};

use crate::dynamics::solve_spd;

use super::MIN_ORIENTATION_MARGIN;
use crate::kinematics::{orientation_margin, CableState, PreparedGeometry};
use crate::preset::{CableVector, CABLES};

/// Most iterations (accepted or rejected steps) the solver takes.
pub const MAX_ITERATIONS: u32 = 40;

/// The solver stops when the distance left to the solution after its step
/// is below this in every coordinate \[m, rad\]: when the step itself is,
/// or when the steps contract by rho < 1/2 per iteration and the geometric
/// sum of those still to come, step rho / (1 - rho), is (Gauss-Newton
/// converges linearly on inconsistent lengths, such as stretched cables,
/// and quadratically on consistent ones, where the error left is about the
/// round-off of the lengths, 1e-14 m on CoGiRo's 5-15 m cables).
pub const STEP_TOLERANCE: f64 = 1e-11;

/// A step below this in every coordinate \[m, rad\] is not taken: it
/// would change the cable lengths (Jacobian entries of order 1) by about
/// their round-off; the solver returns the pose it has.
const NEGLIGIBLE_STEP: f64 = 1e-13;

/// Largest |l_i(x) - l_i| \[m\] the solution may leave: lengths that no pose
/// fits within it are refused as inconsistent. 0.1 m is far beyond what a
/// taut CoGiRo cable stretches (a strain of 1e-3 on 15 m is 15 mm) or what
/// the rigid-cable model leaves, and far below a wrong cable or a wrong
/// geometry.
pub const RESIDUAL_LIMIT: f64 = 0.1;

/// Levenberg-Marquardt damping \[1\] above which the solver gives up: the
/// step has shrunk to a gradient step that reduces nothing.
const MAX_DAMPING: f64 = 1e12;

/// Why no pose was found.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum ForwardKinematicsError {
    /// A cable length is not finite or not positive.
    #[error("cable length {} = {value} m is not finite and positive", cable + 1)]
    InvalidLength {
        /// Cable (0-based).
        cable: usize,
        /// Its length \[m\].
        value: f64,
    },
    /// The iterations ran out before the step fell below [`STEP_TOLERANCE`].
    #[error("no convergence in {MAX_ITERATIONS} iterations (last step {step:.3e}, largest length residual {residual:.3e} m)")]
    NoConvergence {
        /// Largest component of the last step \[m, rad\].
        step: f64,
        /// Largest |l_i(x) - l_i| at the last pose \[m\].
        residual: f64,
    },
    /// The pose found puts a cable attach point outside the frame, or is
    /// too close to the Euler-angle singularity.
    #[error("the pose found is outside the workspace (pose[{}] = {value})", coordinate + 1)]
    OutsideWorkspace {
        /// The coordinate at fault (0-based: 0..3 position, 4 the pitch).
        coordinate: usize,
        /// Its value \[m or rad\].
        value: f64,
    },
    /// No pose fits the lengths within [`RESIDUAL_LIMIT`].
    #[error("no pose fits the cable lengths: largest residual {residual:.3e} m > {RESIDUAL_LIMIT} m (cable {})", cable + 1)]
    Inconsistent {
        /// Largest |l_i(x) - l_i| at the least-squares pose \[m\].
        residual: f64,
        /// The cable with that residual (0-based).
        cable: usize,
    },
}

/// The pose that fits the lengths, and how well.
#[derive(Clone, Debug)]
pub struct ForwardSolution {
    /// x \[m, rad\].
    pub pose: Vector6<f64>,
    /// The cables at `pose` (their Jacobian gives the rate).
    pub cables: CableState,
    /// Largest |l_i(x) - l_i| \[m\]: round-off for consistent lengths; the
    /// part of the cables' stretch or of a sensor error that no pose explains.
    pub residual: f64,
    /// Iterations taken (accepted and rejected steps).
    pub iterations: u32,
}

/// The pose that fits the lengths, and how well, from
/// [`forward_kinematics_into`] (which writes its cables where the caller
/// keeps them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForwardFit {
    /// x \[m, rad\].
    pub pose: Vector6<f64>,
    /// As [`ForwardSolution::residual`] \[m\].
    pub residual: f64,
    /// Iterations taken (accepted and rejected steps).
    pub iterations: u32,
}

/// Residuals l(x) - l and their sum of squares.
fn residuals(cables: &CableState, lengths: &CableVector) -> (CableVector, f64) {
    let r = cables.lengths - lengths;
    (r, r.norm_squared())
}

/// The lower triangle of J^T J (the upper is left zero: `solve_spd` reads
/// the lower one), written out: nalgebra's `tr_mul` fills all 36 entries.
/// Accumulated cable by cable as the sum of the rows' outer products, each
/// entry summed over the cables in order (the terms and order of the dot
/// product of two columns), so that the six entries of a column are
/// updated together (vectorised) instead of one dot product at a time.
#[allow(clippy::needless_range_loop)]
fn normal_lower(j: &SMatrix<f64, CABLES, 6>) -> Matrix6<f64> {
    // sums[c][r] = sum over the cables i of J_ir J_ic.
    let mut sums = [[0.0f64; 6]; 6];
    for i in 0..CABLES {
        let row = [
            j[(i, 0)],
            j[(i, 1)],
            j[(i, 2)],
            j[(i, 3)],
            j[(i, 4)],
            j[(i, 5)],
        ];
        for c in 0..6 {
            for r in 0..6 {
                sums[c][r] += row[r] * row[c];
            }
        }
    }
    Matrix6::from_fn(|r, c| if r >= c { sums[c][r] } else { 0.0 })
}

/// A pose the cable model can be evaluated at: finite and away from the
/// Euler-angle singularity.
fn admissible(pose: &Vector6<f64>) -> bool {
    pose.iter().all(|v| v.is_finite()) && orientation_margin(pose) >= MIN_ORIENTATION_MARGIN
}

/// The pose whose cable lengths are `lengths` \[m\] (least squares), by
/// Levenberg-Marquardt from `start` \[m, rad\]: [`forward_kinematics_into`]
/// with the cables returned in the solution.
pub fn forward_kinematics(
    geometry: &PreparedGeometry,
    lengths: &CableVector,
    start: &Vector6<f64>,
) -> Result<ForwardSolution, ForwardKinematicsError> {
    let mut cables = CableState::default();
    let fit = forward_kinematics_into(geometry, lengths, start, &mut cables)?;
    Ok(ForwardSolution {
        pose: fit.pose,
        cables,
        residual: fit.residual,
        iterations: fit.iterations,
    })
}

/// The pose whose cable lengths are `lengths` \[m\] (least squares), by
/// Levenberg-Marquardt from `start` \[m, rad\], with the cables at that pose
/// written into `cables` (whatever it held; on an error it holds the cables
/// of some pose tried). A caller at every step keeps `cables` and moves no
/// cable state: the solver's trial states alternate between it and one of
/// its own.
///
/// Each iteration solves (J^T J + mu diag(J^T J)) dx = -J^T r for the
/// residuals r = l(x) - l; a step that lowers |r|^2 is taken and mu divided
/// by 10 (mu = 0 is Gauss-Newton, where it starts), one that does not is
/// refused and mu raised. It stops when the step, or the steps still to come
/// as their contraction says, is below [`STEP_TOLERANCE`] in every
/// coordinate, and then checks the pose: inside
/// the frame (as [`crate::robot::outside_workspace`]) and the residual below
/// [`RESIDUAL_LIMIT`].
pub fn forward_kinematics_into(
    geometry: &PreparedGeometry,
    lengths: &CableVector,
    start: &Vector6<f64>,
    cables: &mut CableState,
) -> Result<ForwardFit, ForwardKinematicsError> {
    if let Some(cable) = (0..CABLES).find(|&i| !(lengths[i].is_finite() && lengths[i] > 0.0)) {
        return Err(ForwardKinematicsError::InvalidLength {
            cable,
            value: lengths[cable],
        });
    }
    if !admissible(start) {
        return Err(outside(start));
    }
    let mut pose = *start;
    cables.prepare_into(geometry, &pose);
    // The current and the trial cables: `cables` and `spare`, by turns (an
    // accepted trial swaps the references, not the ~900-byte states).
    let mut spare = CableState::default();
    let (mut current, mut trial) = (cables, &mut spare);
    let mut current_is_spare = false;
    let (mut r, mut cost) = residuals(current, lengths);
    let mut damping = 0.0;
    let mut step = f64::INFINITY;
    // The last step taken, for the contraction rate.
    let mut taken = f64::INFINITY;
    let mut found = None;
    for iteration in 1..=MAX_ITERATIONS {
        let j = &current.jacobian;
        let normal = normal_lower(j);
        let gradient = j.tr_mul(&r);
        let mut system = normal;
        for k in 0..6 {
            system[(k, k)] += damping * normal[(k, k)];
        }
        let Some(solution) = solve_spd(&system, &gradient) else {
            // J rank-deficient at this pose: damp and try again.
            taken = f64::INFINITY;
            damping = (damping * 10.0).max(1e-6);
            if damping > MAX_DAMPING {
                break;
            }
            continue;
        };
        let dx = -solution;
        step = dx.amax();
        // rho between two Gauss-Newton steps in a row (`taken` is reset by
        // a refusal: a damped step is short because of the damping).
        let rho = step / taken;
        let converged = step < STEP_TOLERANCE
            || (damping == 0.0
                && taken.is_finite()
                && rho < 0.5
                && step * rho / (1.0 - rho) < STEP_TOLERANCE);
        if step < NEGLIGIBLE_STEP {
            // Converged, and the step would change the lengths by about
            // their round-off: the pose and its cables are kept as they are.
            found = Some(iteration);
            break;
        }
        let trial_pose = pose + dx;
        // Admissible as `admissible` says, |cos theta| from the trial's
        // cables (one cos less).
        let mut accepted = false;
        if trial_pose.iter().all(|v| v.is_finite()) {
            trial.prepare_into(geometry, &trial_pose);
            if trial.trig.ct.abs() >= MIN_ORIENTATION_MARGIN {
                let (trial_r, trial_cost) = residuals(trial, lengths);
                if trial_cost <= cost {
                    pose = trial_pose;
                    std::mem::swap(&mut current, &mut trial);
                    current_is_spare = !current_is_spare;
                    r = trial_r;
                    cost = trial_cost;
                    // Only an undamped step measures the contraction.
                    taken = if damping == 0.0 { step } else { f64::INFINITY };
                    damping = if damping < 1e-9 { 0.0 } else { damping / 10.0 };
                    accepted = true;
                }
            }
        }
        // Refused: a step below the tolerance is lost in the round-off of
        // |r|^2, the pose is as good as it gets; any other (a NaN one too)
        // is damped and tried again.
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !accepted && !(step < STEP_TOLERANCE) {
            taken = f64::INFINITY;
            damping = (damping * 10.0).max(1e-6);
            if damping > MAX_DAMPING {
                break;
            }
            continue;
        }
        if converged {
            found = Some(iteration);
            break;
        }
    }
    if current_is_spare {
        // `trial` is the caller's buffer now: the cables found go there.
        trial.clone_from(current);
        current = trial;
    }
    match found {
        Some(iterations) => check(geometry, pose, current, &r, iterations),
        None => Err(ForwardKinematicsError::NoConvergence {
            step,
            residual: r.amax(),
        }),
    }
}

/// The workspace error of a pose the model cannot be evaluated at.
fn outside(pose: &Vector6<f64>) -> ForwardKinematicsError {
    let coordinate = (0..6).find(|&k| !pose[k].is_finite()).unwrap_or(4);
    ForwardKinematicsError::OutsideWorkspace {
        coordinate,
        value: pose[coordinate],
    }
}

/// The converged pose, checked: inside the frame, residual within the limit.
fn check(
    geometry: &PreparedGeometry,
    pose: Vector6<f64>,
    cables: &CableState,
    r: &CableVector,
    iterations: u32,
) -> Result<ForwardFit, ForwardKinematicsError> {
    let position = pose.fixed_rows::<3>(0).into_owned();
    if let Some(coordinate) = geometry
        .frame
        .attach_point_outside(&position, &cables.lever_arms)
    {
        return Err(ForwardKinematicsError::OutsideWorkspace {
            coordinate,
            value: pose[coordinate],
        });
    }
    let cable = r.iamax();
    let residual = r[cable].abs();
    if residual.is_nan() || residual > RESIDUAL_LIMIT {
        return Err(ForwardKinematicsError::Inconsistent { residual, cable });
    }
    Ok(ForwardFit {
        pose,
        residual,
        iterations,
    })
}

/// The pose rate x_dot \[m/s, rad/s\] that best explains the cable speeds
/// `cable_speeds` L_dot \[m/s\] at `cables`: the least-squares solution of
/// L_dot = J x_dot, (J^T J) x_dot = J^T L_dot. `None` when J is rank
/// deficient (a singular pose).
pub fn pose_rate(cables: &CableState, cable_speeds: &CableVector) -> Option<Vector6<f64>> {
    let j = &cables.jacobian;
    solve_spd(&normal_lower(j), &j.tr_mul(cable_speeds))
}

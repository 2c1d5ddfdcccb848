//! Point-to-point reference trajectory through the poses of Table 4.
//!
//! Consecutive poses x_k, x_{k+1} \[m, rad\] are joined by a rest-to-rest
//! quintic segment
//!
//! ```text
//! x(t) = x_k + (x_{k+1} - x_k) s(tau),   tau = (t - t_k) / T_k in [0, 1],
//! s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5,
//! ```
//!
//! so velocity and acceleration are zero at every pose (and position,
//! velocity and acceleration are continuous at the joints). On a segment of
//! duration T and step dq, one DOF peaks at
//!
//! * velocity     `max s' / T * |dq|   = 15/8 |dq| / T`        (tau = 1/2),
//! * acceleration `max s'' / T^2 * |dq| = 10/sqrt(3) |dq| / T^2` (tau = 1/2 -+ sqrt(3)/6).
//!
//! Every segment gets the smallest duration for which every DOF respects its
//! velocity limit K_v and acceleration limit K_a of Table 5; all DOFs of a
//! segment share that duration (synchronised motion, straight line in pose
//! space):
//!
//! ```text
//! T_k = max_j max( 15/8 |dq_j| / K_v,j , sqrt(10/sqrt(3) |dq_j| / K_a,j) ).
//! ```
//!
//! Two identical consecutive poses give T_k = 0: the segment is kept (so
//! segment k always joins pose k and pose k+1) but has zero duration and is
//! never sampled.

use nalgebra::Vector6;
use thiserror::Error;

use crate::preset::TrajectorySpec;

/// Peak of s'(tau) on \[0, 1\]: s'(1/2) = 15/8.
pub const PEAK_VELOCITY_FACTOR: f64 = 15.0 / 8.0;
/// Peak of |s''(tau)| on \[0, 1\]: 10 / sqrt(3), at tau = 1/2 -+ sqrt(3)/6.
pub const PEAK_ACCELERATION_FACTOR: f64 = 5.773_502_691_896_258; // 10 / sqrt(3)

/// Why a [`TrajectorySpec`] cannot be turned into a [`Trajectory`].
#[derive(Clone, Debug, PartialEq, Error)]
pub enum TrajectoryError {
    /// Fewer than two poses were given.
    #[error("a trajectory needs at least 2 poses, got {0}")]
    TooFewPoses(usize),
    /// A pose holds a NaN or an infinity.
    #[error("pose {0} is not finite")]
    NonFinitePose(usize),
    /// A velocity limit is not finite and positive.
    #[error("velocity limit of DOF {dof} must be finite and > 0, got {value}")]
    InvalidVelocityLimit {
        /// DOF index 0..6 (x y z phi theta psi).
        dof: usize,
        /// The offending value \[m/s or rad/s\].
        value: f64,
    },
    /// An acceleration limit is not finite and positive.
    #[error("acceleration limit of DOF {dof} must be finite and > 0, got {value}")]
    InvalidAccelerationLimit {
        /// DOF index 0..6 (x y z phi theta psi).
        dof: usize,
        /// The offending value \[m/s^2 or rad/s^2\].
        value: f64,
    },
}

/// Reference pose, pose rate and pose acceleration at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrajectorySample {
    /// x \[m, rad\].
    pub position: Vector6<f64>,
    /// x_dot \[m/s, rad/s\] (Euler-angle rates, not the angular velocity).
    pub velocity: Vector6<f64>,
    /// x_ddot \[m/s^2, rad/s^2\].
    pub acceleration: Vector6<f64>,
}

/// The whole multi-segment trajectory, built once, sampled without allocation.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Trajectory {
    /// The poses x_0 .. x_{n-1} \[m, rad\].
    poses: Vec<Vector6<f64>>,
    /// T_k of segment k, from pose k to pose k+1 \[s\].
    durations: Vec<f64>,
    /// arrival\[k\] = time at which pose k is reached \[s\]; arrival\[0\] = 0.
    arrival: Vec<f64>,
}

/// s, s' and s'' of the quintic rest-to-rest profile at tau in \[0, 1\].
fn profile(tau: f64) -> (f64, f64, f64) {
    let t2 = tau * tau;
    let t3 = t2 * tau;
    let s = t3 * (10.0 + tau * (-15.0 + 6.0 * tau));
    let ds = 30.0 * t2 * (1.0 + tau * (-2.0 + tau));
    let dds = 60.0 * tau * (1.0 + tau * (-3.0 + 2.0 * tau));
    (s, ds, dds)
}

/// Smallest duration \[s\] of a rest-to-rest quintic for the step `dq` \[m, rad\]
/// within the velocity and acceleration limits (all DOFs synchronised).
pub fn minimal_duration(
    dq: &Vector6<f64>,
    max_velocity: &Vector6<f64>,
    max_acceleration: &Vector6<f64>,
) -> f64 {
    let mut duration: f64 = 0.0;
    for j in 0..6 {
        let step = dq[j].abs();
        let by_velocity = PEAK_VELOCITY_FACTOR * step / max_velocity[j];
        let by_acceleration = (PEAK_ACCELERATION_FACTOR * step / max_acceleration[j]).sqrt();
        duration = duration.max(by_velocity).max(by_acceleration);
    }
    duration
}

impl Trajectory {
    /// Builds the trajectory through `spec.poses` within `spec`'s limits.
    pub fn new(spec: &TrajectorySpec) -> Result<Self, TrajectoryError> {
        if spec.poses.len() < 2 {
            return Err(TrajectoryError::TooFewPoses(spec.poses.len()));
        }
        if let Some(k) = spec
            .poses
            .iter()
            .position(|p| !p.iter().all(|v| v.is_finite()))
        {
            return Err(TrajectoryError::NonFinitePose(k));
        }
        for dof in 0..6 {
            let value = spec.max_velocity[dof];
            if !(value.is_finite() && value > 0.0) {
                return Err(TrajectoryError::InvalidVelocityLimit { dof, value });
            }
            let value = spec.max_acceleration[dof];
            if !(value.is_finite() && value > 0.0) {
                return Err(TrajectoryError::InvalidAccelerationLimit { dof, value });
            }
        }
        let poses = spec.poses.clone();
        let durations: Vec<f64> = poses
            .windows(2)
            .map(|w| minimal_duration(&(w[1] - w[0]), &spec.max_velocity, &spec.max_acceleration))
            .collect();
        let mut arrival = Vec::with_capacity(poses.len());
        let mut time = 0.0;
        arrival.push(time);
        for d in &durations {
            time += d;
            arrival.push(time);
        }
        Ok(Self {
            poses,
            durations,
            arrival,
        })
    }

    /// Total duration \[s\]: arrival time of the last pose.
    pub fn duration(&self) -> f64 {
        self.arrival[self.arrival.len() - 1]
    }

    /// Time \[s\] at which pose `pose_index` is reached (0 for pose 0). Indices
    /// past the last pose give the total duration.
    pub fn arrival_time(&self, pose_index: usize) -> f64 {
        self.arrival[pose_index.min(self.arrival.len() - 1)]
    }

    /// Durations T_k \[s\] of the segments (segment k joins pose k and pose k+1).
    pub fn segment_durations(&self) -> &[f64] {
        &self.durations
    }

    /// The poses the trajectory visits \[m, rad\].
    pub fn poses(&self) -> &[Vector6<f64>] {
        &self.poses
    }

    /// Reference at time `t` \[s\]. Before 0 (and for a NaN `t`) it holds x_0,
    /// after [`Self::duration`] the last pose, at rest. Allocation-free.
    pub fn sample(&self, t: f64) -> TrajectorySample {
        let at_rest = |position: Vector6<f64>| TrajectorySample {
            position,
            velocity: Vector6::zeros(),
            acceleration: Vector6::zeros(),
        };
        if t.is_nan() || t <= 0.0 {
            return at_rest(self.poses[0]);
        }
        if t >= self.duration() {
            return at_rest(self.poses[self.poses.len() - 1]);
        }
        // Segment k with arrival[k] <= t < arrival[k+1]; a zero-duration
        // segment has arrival[k] == arrival[k+1] and so is never chosen.
        let k = self.arrival.partition_point(|&a| a <= t) - 1;
        let duration = self.durations[k];
        let tau = ((t - self.arrival[k]) / duration).clamp(0.0, 1.0);
        let (s, ds, dds) = profile(tau);
        let step = self.poses[k + 1] - self.poses[k];
        TrajectorySample {
            position: self.poses[k] + step * s,
            velocity: step * (ds / duration),
            acceleration: step * (dds / (duration * duration)),
        }
    }
}

//! Figures of merit of a CoGiRo run, computed online one communication point
//! at a time ([`SummaryBuilder`], O(1) memory: what `scenario::run` does while
//! the run goes) or from a recorded series ([`Summary::from_recorder`], which
//! feeds the recorder's rows to the same builder).
//!
//! Definitions (every communication point counts, time first):
//! - **position error** `|e_p|`: the error of the TRUE pose, Euclidean norm of
//!   `plant.pose[1..3] - controller.pose_desired[1..3]` at each point; max and
//!   RMS over all points \[mm\] (with the pose fed back as it is, the
//!   controller's `tracking_error` is this very difference; with encoder
//!   feedback or sensors the controller sees its estimate instead);
//! - **orientation error**: the largest `|plant.pose[4..6] -
//!   controller.pose_desired[4..6]|` (the three angle errors) over all points \[deg\];
//! - **estimate error**: the same two figures of `controller.pose_feedback -
//!   plant.pose`, the error of the pose the control law uses (zero when the
//!   plant's pose is fed back unchanged; encoder feedback and sensors make it
//!   nonzero);
//! - **control effort**: the integral over the run of |Gamma . q'|, the
//!   absolute mechanical power of the eight winches (`controller.torque` dot
//!   `plant.winch_speed`), each point's value held up to the next \[J\];
//! - **tension range**: min and max of every `plant.tension[i]` over all points \[N\];
//! - **time at the limits**: each point stands for the interval up to the next one
//!   (sample and hold); the time at the lower (upper) limit is the total length of
//!   the intervals where some plant tension is `<= t_min + 1 N` (`>= t_max - 1 N`);
//!   "any" counts an interval once when either holds;
//! - **saturations**: number of points with `controller.tension_status != 0`
//!   (1 saturated, 2 singular, also counted apart);
//! - **slack**: number of points with `plant.slack_cables > 0`;
//! - **load changes** (Case B): for each of `payload_attach_time` and
//!   `payload_release_time` (plant parameters) inside the run, the window from the
//!   change to 2 s later, or to the next change, or to the end; the peak position
//!   error in that window and the recovery time: time from the change to the first
//!   point after which the error stays below 1 mm up to the end of the window
//!   (0 if it never exceeds 1 mm; none if it is still above at the window's end);
//! - **optional inputs**: a recorded series without `controller.pose_feedback`
//!   (or without `controller.torque` and `plant.winch_speed`) gives no estimate
//!   error (no control effort): `None`, `null` in the JSON;
//! - **non-finite values**: NaN or infinite values among the values read: the
//!   inputs of every point ([`INPUTS`] and the time) plus the other columns of
//!   every recorded row (so, when every point is recorded, all the values of
//!   all the rows).

use std::fmt;

use serde::Serialize;

use crate::engine::{Coupling, Error, Recorder, Result};

/// Error threshold of the recovery time \[m\].
pub const RECOVERY_THRESHOLD: f64 = 1e-3;
/// Length of the window after a load change \[s\].
pub const LOAD_CHANGE_WINDOW: f64 = 2.0;
/// Distance from a tension limit that counts as "at the limit" \[N\].
pub const LIMIT_BAND: f64 = 1.0;

/// What the summary needs besides the recorded series.
#[derive(Clone, Debug, Default, Serialize)]
pub struct RunInfo {
    /// `case-a`, `case-b`, ...
    pub case: String,
    /// Gain preset label (`paper`, `tuned`, or a file stem).
    pub preset: String,
    /// Communication step \[s\].
    pub step: f64,
    /// The coupling scheme of the run.
    #[serde(skip)]
    pub coupling: Coupling,
    /// Start and stop time \[s\].
    pub start: f64,
    pub stop: f64,
    /// Controller's tension limits \[N\].
    pub t_min: f64,
    pub t_max: f64,
    /// Plant's payload schedule.
    pub payload_enabled: bool,
    pub payload_attach_time: f64,
    pub payload_release_time: f64,
    /// Controller's `trajectory_duration` \[s\].
    pub trajectory_duration: f64,
    /// Wall-clock time of the run \[s\] (0 if unknown).
    pub wall_time: f64,
}

/// One load change of Case B.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LoadChange {
    /// `attach` or `release`.
    pub kind: String,
    /// Instant of the change \[s\].
    pub time: f64,
    /// End of the window examined \[s\].
    pub window_end: f64,
    /// Peak position error in the window \[mm\] and when it occurred \[s\].
    pub peak_error_mm: f64,
    pub peak_time: f64,
    /// Time from the change until the error is below 1 mm for good within the
    /// window \[s\]; `None` if it is not back below 1 mm at the window's end.
    pub recovery_time: Option<f64>,
}

/// The figures of one run (see the module documentation for the definitions).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    pub case: String,
    pub preset: String,
    /// `jacobi` for a Jacobi run; absent (Gauss-Seidel, the default) from
    /// the JSON and the text.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coupling: Option<String>,
    pub step: f64,
    pub start: f64,
    pub stop: f64,
    /// Recorded communication points.
    pub points: usize,
    pub wall_time_s: f64,
    /// Simulated time / wall time (0 if the wall time is unknown).
    pub real_time_factor: f64,
    pub max_position_error_mm: f64,
    pub max_position_error_time: f64,
    pub rms_position_error_mm: f64,
    pub max_orientation_error_deg: f64,
    pub max_orientation_error_time: f64,
    pub tension_min: f64,
    pub tension_max: f64,
    pub t_min: f64,
    pub t_max: f64,
    pub time_at_lower_limit_s: f64,
    pub time_at_upper_limit_s: f64,
    pub time_at_limits_s: f64,
    /// Points with `tension_status != 0` (saturated or singular).
    pub saturation_steps: usize,
    /// Of which `tension_status == 2` (singular pose or invalid wrench).
    pub singular_steps: usize,
    /// Points with `plant.slack_cables > 0`.
    pub slack_steps: usize,
    /// Mean of |t_i(t_k+1) - t_i(t_k)| over the cables and the recorded
    /// steps \[N\]: a chattering measure (a smooth run moves its tensions by a
    /// small fraction of a newton per millisecond).
    pub mean_tension_change_n: f64,
    /// Non-finite values read: the inputs of every point (time, tracking
    /// errors, tensions, status, slack cables) and the other columns of every
    /// recorded row (see the module documentation).
    pub non_finite_values: usize,
    /// Case B: attach and release (empty without payload).
    pub load_changes: Vec<LoadChange>,
    /// Max and RMS position error of the controller's pose estimate,
    /// `|pose_feedback[1..3] - plant.pose[1..3]|` \[mm\], its max orientation
    /// error \[deg\]; `None` without the `controller.pose_feedback` input.
    pub max_estimate_error_mm: Option<f64>,
    pub rms_estimate_error_mm: Option<f64>,
    pub max_estimate_orientation_error_deg: Option<f64>,
    /// Integral of |Gamma . q'| over the run \[J\]; `None` without the
    /// torque and winch speed inputs.
    pub control_effort_j: Option<f64>,
}

/// The summary inputs, in the order of [`Point::from_inputs`]: what is read at
/// every communication point. The first [`REQUIRED_INPUTS`] must be there;
/// the estimate group (`controller.pose_feedback`) and the effort group
/// (`controller.torque`, `plant.winch_speed`) are optional in a recorded
/// series ([`Summary::from_recorder`]).
pub const INPUTS: [&str; 50] = [
    "controller.tracking_error[1]",
    "controller.tracking_error[2]",
    "controller.tracking_error[3]",
    "controller.tracking_error[4]",
    "controller.tracking_error[5]",
    "controller.tracking_error[6]",
    "plant.tension[1]",
    "plant.tension[2]",
    "plant.tension[3]",
    "plant.tension[4]",
    "plant.tension[5]",
    "plant.tension[6]",
    "plant.tension[7]",
    "plant.tension[8]",
    "controller.tension_status",
    "plant.slack_cables",
    "plant.pose[1]",
    "plant.pose[2]",
    "plant.pose[3]",
    "plant.pose[4]",
    "plant.pose[5]",
    "plant.pose[6]",
    "controller.pose_desired[1]",
    "controller.pose_desired[2]",
    "controller.pose_desired[3]",
    "controller.pose_desired[4]",
    "controller.pose_desired[5]",
    "controller.pose_desired[6]",
    "controller.pose_feedback[1]",
    "controller.pose_feedback[2]",
    "controller.pose_feedback[3]",
    "controller.pose_feedback[4]",
    "controller.pose_feedback[5]",
    "controller.pose_feedback[6]",
    "controller.torque[1]",
    "controller.torque[2]",
    "controller.torque[3]",
    "controller.torque[4]",
    "controller.torque[5]",
    "controller.torque[6]",
    "controller.torque[7]",
    "controller.torque[8]",
    "plant.winch_speed[1]",
    "plant.winch_speed[2]",
    "plant.winch_speed[3]",
    "plant.winch_speed[4]",
    "plant.winch_speed[5]",
    "plant.winch_speed[6]",
    "plant.winch_speed[7]",
    "plant.winch_speed[8]",
];

/// How many of the [`INPUTS`] a recorded series must hold (tracking errors,
/// tensions, status, slack, true and desired pose).
pub const REQUIRED_INPUTS: usize = 28;
/// Where the optional groups start in [`INPUTS`]: `controller.pose_feedback`
/// (6 values), then `controller.torque` and `plant.winch_speed` (8 + 8).
const ESTIMATE_INPUTS: std::ops::Range<usize> = 28..34;
const EFFORT_INPUTS: std::ops::Range<usize> = 34..50;

/// What the summary takes of one communication point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// Communication point \[s\].
    pub time: f64,
    /// `controller.tracking_error[1..6]`: e = x - x_d (x, y, z \[m\], then the
    /// three angles \[rad\]).
    pub tracking_error: [f64; 6],
    /// `plant.tension[1..8]` \[N\].
    pub tension: [f64; 8],
    /// `controller.tension_status` (0 ok, 1 saturated, 2 singular).
    pub tension_status: f64,
    /// `plant.slack_cables` (number of slack cables).
    pub slack_cables: f64,
    /// `plant.pose[1..6]`: the true pose (m, rad).
    pub pose: [f64; 6],
    /// `controller.pose_desired[1..6]` x_d (m, rad).
    pub pose_desired: [f64; 6],
    /// `controller.pose_feedback[1..6]`: the pose the control law uses (m, rad).
    pub pose_feedback: Option<[f64; 6]>,
    /// `controller.torque[1..8]` Gamma \[N m\] and `plant.winch_speed[1..8]`
    /// q' \[rad/s\].
    pub torque_and_speed: Option<([f64; 8], [f64; 8])>,
}

impl Point {
    /// The point at `time` from the values of [`INPUTS`], in that order.
    pub fn from_inputs(time: f64, inputs: &[f64; 50]) -> Point {
        let arr6 =
            |r: std::ops::Range<usize>| -> [f64; 6] { inputs[r].try_into().expect("six values") };
        let arr8 =
            |r: std::ops::Range<usize>| -> [f64; 8] { inputs[r].try_into().expect("eight values") };
        Point {
            time,
            tracking_error: arr6(0..6),
            tension: arr8(6..14),
            tension_status: inputs[14],
            slack_cables: inputs[15],
            pose: arr6(16..22),
            pose_desired: arr6(22..28),
            pose_feedback: Some(arr6(ESTIMATE_INPUTS)),
            torque_and_speed: Some((arr8(34..42), arr8(42..50))),
        }
    }

    /// Non-finite values among the point's inputs (time included).
    fn non_finite(&self) -> usize {
        let count = |values: &[f64]| values.iter().filter(|v| !v.is_finite()).count();
        let optional = self.pose_feedback.as_ref().map_or(0, |fb| count(fb))
            + self
                .torque_and_speed
                .as_ref()
                .map_or(0, |(g, q)| count(g) + count(q));
        count(&[self.time, self.tension_status, self.slack_cables])
            + count(&self.tracking_error)
            + count(&self.tension)
            + count(&self.pose)
            + count(&self.pose_desired)
            + optional
    }

    /// |e_p|: Euclidean norm of the true position error x - x_d \[m\].
    fn position_error(&self) -> f64 {
        position_norm(&self.pose, &self.pose_desired)
    }

    /// Largest |angle of x - x_d| \[rad\].
    fn orientation_error(&self) -> f64 {
        angle_max(&self.pose, &self.pose_desired)
    }

    /// |Gamma . q'| \[W\], if the point has them.
    fn power(&self) -> Option<f64> {
        self.torque_and_speed
            .map(|(g, q)| g.iter().zip(&q).map(|(g, q)| g * q).sum::<f64>().abs())
    }
}

/// |a[0..3] - b[0..3]|.
fn position_norm(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// max |a[i] - b[i]| over the three angles (NaN propagates).
fn angle_max(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    (3..6).map(|i| (a[i] - b[i]).abs()).fold(0.0, nan_max)
}

/// `max` that propagates NaN (f64::max ignores it).
fn nan_max(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

/// Whether `value` replaces the running maximum `max`: larger, or the first
/// NaN (the maximum then stays NaN).
fn exceeds(value: f64, max: f64) -> bool {
    (value.is_nan() && !max.is_nan()) || value > max
}

/// The running figures of one load-change window.
#[derive(Clone, Debug)]
struct Window {
    kind: &'static str,
    /// Instant of the change \[s\].
    time: f64,
    /// min(change + 2 s, next change) \[s\]; the end of the run cuts it further.
    end: f64,
    peak: f64,
    peak_time: f64,
    /// Some point in the window had an error >= 1 mm (or NaN).
    exceeded: bool,
    /// First point after the last one >= 1 mm so far; `None` while the latest
    /// point is >= 1 mm.
    back_below: Option<f64>,
}

impl Window {
    fn push(&mut self, t: f64, error: f64) {
        if !(t >= self.time && t <= self.end) {
            return;
        }
        if exceeds(error, self.peak) {
            self.peak = error;
            self.peak_time = t;
        }
        if error >= RECOVERY_THRESHOLD || error.is_nan() {
            self.exceeded = true;
            self.back_below = None;
        } else if self.exceeded && self.back_below.is_none() {
            self.back_below = Some(t);
        }
    }

    fn finish(&self, run_end: f64) -> LoadChange {
        let recovery_time = if self.exceeded {
            self.back_below.map(|t| t - self.time)
        } else {
            Some(0.0)
        };
        LoadChange {
            kind: self.kind.to_owned(),
            time: self.time,
            window_end: self.end.min(run_end),
            peak_error_mm: self.peak * 1e3,
            peak_time: self.peak_time,
            recovery_time,
        }
    }
}

/// The summary computed online, one communication point at a time, in O(1)
/// memory (no series is kept): [`SummaryBuilder::push`] every point in time
/// order, [`SummaryBuilder::count_non_finite`] the other values read, then
/// [`SummaryBuilder::finish`].
#[derive(Clone, Debug)]
pub struct SummaryBuilder {
    info: RunInfo,
    points: usize,
    /// The previous point (its tensions for the change per step, its limit
    /// flags for the time at the limits: sample and hold up to this point).
    previous: Option<(f64, [f64; 8], bool, bool)>,
    max_pos: f64,
    max_pos_t: f64,
    sum_sq: f64,
    max_ang: f64,
    max_ang_t: f64,
    tension_min: f64,
    tension_max: f64,
    at_low: f64,
    at_high: f64,
    at_any: f64,
    saturated: usize,
    singular: usize,
    slack: usize,
    change_sum: f64,
    non_finite: usize,
    windows: Vec<Window>,
    /// Estimate error: every point had `pose_feedback` so far, max, sum of squares, max angle.
    estimate: bool,
    est_max: f64,
    est_sum_sq: f64,
    est_ang: f64,
    /// Control effort: every point had torque and speed so far; the integral,
    /// and the previous point's power held up to this one.
    effort: bool,
    effort_sum: f64,
    power_prev: Option<f64>,
    /// Time of the previous point (for the effort's sample and hold).
    previous_time: Option<f64>,
}

impl SummaryBuilder {
    /// A builder for a run with these limits and payload schedule (the wall
    /// time is given to [`SummaryBuilder::finish`]).
    pub fn new(info: &RunInfo) -> SummaryBuilder {
        let mut changes: Vec<(f64, &'static str)> = Vec::new();
        if info.payload_enabled {
            changes.push((info.payload_attach_time, "attach"));
            changes.push((info.payload_release_time, "release"));
        }
        // Changes after the end of the run are dropped by `finish`.
        changes.retain(|(t, _)| t.is_finite() && *t >= info.start);
        changes.sort_by(|a, b| a.0.total_cmp(&b.0));
        let windows = changes
            .iter()
            .enumerate()
            .map(|(i, &(time, kind))| {
                let next = changes.get(i + 1).map_or(f64::INFINITY, |c| c.0);
                Window {
                    kind,
                    time,
                    end: (time + LOAD_CHANGE_WINDOW).min(next),
                    peak: 0.0,
                    peak_time: time,
                    exceeded: false,
                    back_below: None,
                }
            })
            .collect();
        SummaryBuilder {
            info: info.clone(),
            points: 0,
            previous: None,
            max_pos: 0.0,
            max_pos_t: 0.0,
            sum_sq: 0.0,
            max_ang: 0.0,
            max_ang_t: 0.0,
            tension_min: f64::INFINITY,
            tension_max: f64::NEG_INFINITY,
            at_low: 0.0,
            at_high: 0.0,
            at_any: 0.0,
            saturated: 0,
            singular: 0,
            slack: 0,
            change_sum: 0.0,
            non_finite: 0,
            windows,
            estimate: true,
            est_max: 0.0,
            est_sum_sq: 0.0,
            est_ang: 0.0,
            effort: true,
            effort_sum: 0.0,
            power_prev: None,
            previous_time: None,
        }
    }

    /// Add the next communication point (times in increasing order).
    pub fn push(&mut self, p: &Point) {
        let t = p.time;
        if self.points == 0 {
            self.max_pos_t = t;
            self.max_ang_t = t;
        }
        self.points += 1;
        self.non_finite += p.non_finite();
        if let Some((t_prev, tension_prev, low, high)) = self.previous {
            self.change_sum += tension_prev
                .iter()
                .zip(&p.tension)
                .map(|(a, b)| (b - a).abs())
                .sum::<f64>();
            let dt = t - t_prev;
            if low {
                self.at_low += dt;
            }
            if high {
                self.at_high += dt;
            }
            if low || high {
                self.at_any += dt;
            }
        }
        let error = p.position_error();
        if exceeds(error, self.max_pos) {
            self.max_pos = error;
            self.max_pos_t = t;
        }
        self.sum_sq += error * error;
        let ang = p.orientation_error();
        if exceeds(ang, self.max_ang) {
            self.max_ang = ang;
            self.max_ang_t = t;
        }
        let (mut low, mut high) = (false, false);
        for &v in &p.tension {
            self.tension_min = self.tension_min.min(v);
            self.tension_max = self.tension_max.max(v);
            low |= v <= self.info.t_min + LIMIT_BAND;
            high |= v >= self.info.t_max - LIMIT_BAND;
        }
        self.previous = Some((t, p.tension, low, high));
        if p.tension_status != 0.0 {
            self.saturated += 1;
        }
        if p.tension_status == 2.0 {
            self.singular += 1;
        }
        if p.slack_cables > 0.0 {
            self.slack += 1;
        }
        for w in &mut self.windows {
            w.push(t, error);
        }
        match &p.pose_feedback {
            Some(fb) if self.estimate => {
                let e = position_norm(fb, &p.pose);
                self.est_max = nan_max(self.est_max, e);
                self.est_sum_sq += e * e;
                self.est_ang = nan_max(self.est_ang, angle_max(fb, &p.pose));
            }
            _ => self.estimate = false,
        }
        match p.power() {
            Some(power) if self.effort => {
                if let (Some(prev), Some(t_prev)) = (self.power_prev, self.previous_time) {
                    self.effort_sum += prev * (t - t_prev);
                }
                self.power_prev = Some(power);
            }
            _ => self.effort = false,
        }
        self.previous_time = Some(t);
    }

    /// Count the non-finite values among `values`: values the run read besides
    /// the points' inputs (the other columns of a recorded row).
    pub fn count_non_finite(&mut self, values: impl IntoIterator<Item = f64>) {
        self.non_finite += values.into_iter().filter(|v| !v.is_finite()).count();
    }

    /// The summary of the points pushed so far; `wall_time` \[s\] of the run.
    pub fn finish(&self, wall_time: f64) -> Summary {
        let info = &self.info;
        let n = self.points;
        let end = self.previous.map_or(info.stop, |p| p.0);
        let mean_tension_change_n = if n > 1 {
            self.change_sum / ((n - 1) * 8) as f64
        } else {
            0.0
        };
        let rms = if n > 0 {
            (self.sum_sq / n as f64).sqrt()
        } else {
            0.0
        };
        let load_changes = self
            .windows
            .iter()
            .filter(|w| w.time <= end)
            .map(|w| w.finish(end))
            .collect();
        let sim = end - info.start;
        Summary {
            case: info.case.clone(),
            preset: info.preset.clone(),
            coupling: (info.coupling != Coupling::GaussSeidel).then(|| info.coupling.to_string()),
            step: info.step,
            start: info.start,
            stop: end,
            points: n,
            wall_time_s: wall_time,
            real_time_factor: if wall_time > 0.0 {
                sim / wall_time
            } else {
                0.0
            },
            max_position_error_mm: self.max_pos * 1e3,
            max_position_error_time: self.max_pos_t,
            rms_position_error_mm: rms * 1e3,
            max_orientation_error_deg: self.max_ang.to_degrees(),
            max_orientation_error_time: self.max_ang_t,
            tension_min: self.tension_min,
            tension_max: self.tension_max,
            t_min: info.t_min,
            t_max: info.t_max,
            time_at_lower_limit_s: self.at_low,
            time_at_upper_limit_s: self.at_high,
            time_at_limits_s: self.at_any,
            saturation_steps: self.saturated,
            singular_steps: self.singular,
            slack_steps: self.slack,
            mean_tension_change_n,
            non_finite_values: self.non_finite,
            load_changes,
            max_estimate_error_mm: (self.estimate && n > 0).then_some(self.est_max * 1e3),
            rms_estimate_error_mm: (self.estimate && n > 0)
                .then(|| (self.est_sum_sq / n as f64).sqrt() * 1e3),
            max_estimate_orientation_error_deg: (self.estimate && n > 0)
                .then(|| self.est_ang.to_degrees()),
            control_effort_j: (self.effort && n > 0).then_some(self.effort_sum),
        }
    }
}

/// Where the [`INPUTS`] are in a recorded row, and which columns are the others.
#[derive(Clone, Debug)]
pub(crate) struct RowLayout {
    /// Column of each input; `None` for an optional one the row lacks.
    inputs: [Option<usize>; 50],
    /// The other columns, time excluded.
    others: Vec<usize>,
}

impl RowLayout {
    /// The layout of rows with these `columns` (`time` first); an error names
    /// a missing required input. An optional group counts only when all its
    /// columns are there.
    pub(crate) fn of(columns: &[String]) -> Result<RowLayout> {
        let find = |name: &str| columns.iter().position(|c| c == name);
        let mut inputs = [None; 50];
        for (j, name) in inputs.iter_mut().zip(INPUTS).take(REQUIRED_INPUTS) {
            *j = Some(find(name).ok_or_else(|| {
                Error::InvalidArgument(format!(
                    "the summary needs the recorded column '{name}', which is missing"
                ))
            })?);
        }
        for group in [ESTIMATE_INPUTS, EFFORT_INPUTS] {
            let found: Vec<Option<usize>> = group.clone().map(|k| find(INPUTS[k])).collect();
            if found.iter().all(Option::is_some) {
                for (k, j) in group.zip(found) {
                    inputs[k] = j;
                }
            }
        }
        let others = (1..columns.len())
            .filter(|j| !inputs.contains(&Some(*j)))
            .collect();
        Ok(RowLayout { inputs, others })
    }

    pub(crate) fn point(&self, row: &[f64]) -> Point {
        let mut p = Point::from_inputs(row[0], &self.inputs.map(|j| j.map_or(0.0, |j| row[j])));
        if self.inputs[ESTIMATE_INPUTS.start].is_none() {
            p.pose_feedback = None;
        }
        if self.inputs[EFFORT_INPUTS.start].is_none() {
            p.torque_and_speed = None;
        }
        p
    }

    /// The values of the other columns.
    pub(crate) fn others<'a>(&'a self, row: &'a [f64]) -> impl Iterator<Item = f64> + 'a {
        self.others.iter().map(|&j| row[j])
    }
}

impl Summary {
    /// The summary of a recorded CoGiRo run: every row is a point for
    /// [`SummaryBuilder`], and its other columns count in `non_finite_values`.
    /// The recorder must hold the [`INPUTS`] columns.
    pub fn from_recorder(rec: &Recorder, info: &RunInfo) -> Result<Summary> {
        let layout = RowLayout::of(rec.columns())?;
        let mut builder = SummaryBuilder::new(info);
        for row in rec.rows() {
            builder.push(&layout.point(row));
            builder.count_non_finite(layout.others(row));
        }
        Ok(builder.finish(info.wall_time))
    }

    /// The summary as pretty-printed JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a summary always serializes")
    }
}

impl fmt::Display for Summary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let coupling = match &self.coupling {
            Some(c) => format!(", {c} coupling"),
            None => String::new(),
        };
        writeln!(
            f,
            "{} with the {} preset{coupling}: t = {} .. {} s at h = {} s ({} points)",
            self.case, self.preset, self.start, self.stop, self.step, self.points
        )?;
        if self.wall_time_s > 0.0 {
            writeln!(
                f,
                "  wall time                  {:.3} s ({:.1}x real time)",
                self.wall_time_s, self.real_time_factor
            )?;
        }
        writeln!(
            f,
            "  true-pose error            max {:.4} mm (t = {:.3} s), RMS {:.4} mm",
            self.max_position_error_mm, self.max_position_error_time, self.rms_position_error_mm
        )?;
        writeln!(
            f,
            "  orientation error          max {:.5} deg (t = {:.3} s)",
            self.max_orientation_error_deg, self.max_orientation_error_time
        )?;
        writeln!(
            f,
            "  plant tensions             [{:.1}, {:.1}] N (limits [{}, {}] N)",
            self.tension_min, self.tension_max, self.t_min, self.t_max
        )?;
        writeln!(
            f,
            "  time at the limits (1 N)   {:.3} s (lower {:.3} s, upper {:.3} s)",
            self.time_at_limits_s, self.time_at_lower_limit_s, self.time_at_upper_limit_s
        )?;
        writeln!(
            f,
            "  tension saturations        {} steps ({} singular)",
            self.saturation_steps, self.singular_steps
        )?;
        writeln!(f, "  slack-cable steps          {}", self.slack_steps)?;
        writeln!(
            f,
            "  tension change per step    {:.3} N (mean over cables and steps)",
            self.mean_tension_change_n
        )?;
        if let Some(e) = self.control_effort_j {
            writeln!(
                f,
                "  control effort             {e:.1} J (integral of |Gamma . q'|)"
            )?;
        }
        // The estimate's error, when the control law's pose is not the
        // plant's (encoder feedback, sensors).
        if let (Some(max), Some(rms), Some(ang)) = (
            self.max_estimate_error_mm,
            self.rms_estimate_error_mm,
            self.max_estimate_orientation_error_deg,
        ) {
            if max > 0.0 || ang > 0.0 || max.is_nan() {
                writeln!(
                    f,
                    "  pose estimate error        max {:.3} µm, RMS {:.3} µm, orientation max {ang:.2e} deg",
                    max * 1e3,
                    rms * 1e3
                )?;
            }
        }
        if self.non_finite_values > 0 {
            writeln!(f, "  NON-FINITE VALUES          {}", self.non_finite_values)?;
        }
        for c in &self.load_changes {
            let rec = match c.recovery_time {
                Some(t) => format!("below 1 mm for good after {t:.3} s"),
                None => format!("NOT back below 1 mm by t = {:.3} s", c.window_end),
            };
            writeln!(
                f,
                "  payload {:<7} t = {:.3} s  peak {:.4} mm (t = {:.3} s), {rec}",
                c.kind, c.time, c.peak_error_mm, c.peak_time
            )?;
        }
        Ok(())
    }
}

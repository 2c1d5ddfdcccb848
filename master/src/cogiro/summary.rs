//! Figures of merit of a CoGiRo run, computed online one communication point
//! at a time ([`SummaryBuilder`], O(1) memory: what `scenario::run` does while
//! the run goes) or from a recorded series ([`Summary::from_recorder`], which
//! feeds the recorder's rows to the same builder).
//!
//! Definitions (every communication point counts, time first):
//! - **position error** `|e_p|`: Euclidean norm of `controller.tracking_error[1..3]`
//!   (x, y, z of e = x - x_d) at each point; max and RMS over all points \[mm\];
//! - **orientation error**: the largest `|controller.tracking_error[4..6]|` (the
//!   three angle errors) over all points \[deg\];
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
}

/// The summary inputs, in the order of [`Point::from_inputs`]: what is read at
/// every communication point.
pub const INPUTS: [&str; 16] = [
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
];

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
}

impl Point {
    /// The point at `time` from the values of [`INPUTS`], in that order.
    pub fn from_inputs(time: f64, inputs: &[f64; 16]) -> Point {
        let mut tracking_error = [0.0; 6];
        tracking_error.copy_from_slice(&inputs[..6]);
        let mut tension = [0.0; 8];
        tension.copy_from_slice(&inputs[6..14]);
        Point {
            time,
            tracking_error,
            tension,
            tension_status: inputs[14],
            slack_cables: inputs[15],
        }
    }

    /// Non-finite values among the point's inputs (time included).
    fn non_finite(&self) -> usize {
        std::iter::once(self.time)
            .chain(self.tracking_error)
            .chain(self.tension)
            .chain([self.tension_status, self.slack_cables])
            .filter(|v| !v.is_finite())
            .count()
    }

    /// |e_p|: Euclidean norm of the position error \[m\].
    fn position_error(&self) -> f64 {
        let e = &self.tracking_error;
        (e[0].powi(2) + e[1].powi(2) + e[2].powi(2)).sqrt()
    }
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
        let ang = p.tracking_error[3..]
            .iter()
            .map(|a| a.abs())
            .fold(0.0, nan_max);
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
        }
    }
}

/// Where the [`INPUTS`] are in a recorded row, and which columns are the others.
#[derive(Clone, Debug)]
pub(crate) struct RowLayout {
    inputs: [usize; 16],
    /// The other columns, time excluded.
    others: Vec<usize>,
}

impl RowLayout {
    /// The layout of rows with these `columns` (`time` first); an error names
    /// a missing input.
    pub(crate) fn of(columns: &[String]) -> Result<RowLayout> {
        let mut inputs = [0; 16];
        for (j, name) in inputs.iter_mut().zip(INPUTS) {
            *j = columns.iter().position(|c| c == name).ok_or_else(|| {
                Error::InvalidArgument(format!(
                    "the summary needs the recorded column '{name}', which is missing"
                ))
            })?;
        }
        let others = (1..columns.len()).filter(|j| !inputs.contains(j)).collect();
        Ok(RowLayout { inputs, others })
    }

    pub(crate) fn point(&self, row: &[f64]) -> Point {
        Point::from_inputs(row[0], &self.inputs.map(|j| row[j]))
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
            "  position error             max {:.4} mm (t = {:.3} s), RMS {:.4} mm",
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

//! Figures of merit of a CoGiRo run, computed from the recorded series.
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
//!   (0 if it never exceeds 1 mm; none if it is still above at the window's end).

use std::fmt;

use serde::Serialize;

use crate::error::{Error, Result};
use crate::recorder::Recorder;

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
    /// Non-finite values in the recorded columns (all columns).
    pub non_finite_values: usize,
    /// Case B: attach and release (empty without payload).
    pub load_changes: Vec<LoadChange>,
}

fn col(rec: &Recorder, name: &str) -> Result<usize> {
    rec.column_index(name).ok_or_else(|| {
        Error::InvalidArgument(format!(
            "the summary needs the recorded column '{name}', which is missing"
        ))
    })
}

/// `max` that propagates NaN (f64::max ignores it).
fn nan_max(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

impl Summary {
    /// Compute the summary of a recorded CoGiRo run. The recorder must hold
    /// `controller.tracking_error[1..6]`, `controller.tension_status`,
    /// `plant.tension[1..8]` and `plant.slack_cables`.
    pub fn from_recorder(rec: &Recorder, info: &RunInfo) -> Result<Summary> {
        let e: Vec<usize> = (1..=6)
            .map(|i| col(rec, &format!("controller.tracking_error[{i}]")))
            .collect::<Result<_>>()?;
        let tension: Vec<usize> = (1..=8)
            .map(|i| col(rec, &format!("plant.tension[{i}]")))
            .collect::<Result<_>>()?;
        let status = col(rec, "controller.tension_status")?;
        let slack = col(rec, "plant.slack_cables")?;

        let time = rec.time();
        let n = time.len();
        let pos_err: Vec<f64> = rec
            .rows()
            .map(|r| (r[e[0]].powi(2) + r[e[1]].powi(2) + r[e[2]].powi(2)).sqrt())
            .collect();
        let (mut max_pos, mut max_pos_t, mut sum_sq) =
            (0.0f64, time.first().copied().unwrap_or(0.0), 0.0);
        let (mut max_ang, mut max_ang_t) = (0.0f64, max_pos_t);
        let (mut tmin, mut tmax) = (f64::INFINITY, f64::NEG_INFINITY);
        let (mut at_low, mut at_high, mut at_any) = (0.0, 0.0, 0.0);
        let (mut sat, mut sing, mut slack_steps, mut non_finite) = (0, 0, 0, 0);
        let (mut change_sum, mut previous): (f64, Option<Vec<f64>>) = (0.0, None);
        for (k, r) in rec.rows().enumerate() {
            let current: Vec<f64> = tension.iter().map(|&j| r[j]).collect();
            if let Some(prev) = &previous {
                change_sum += prev
                    .iter()
                    .zip(&current)
                    .map(|(a, b)| (b - a).abs())
                    .sum::<f64>();
            }
            previous = Some(current);
            let t = r[0];
            non_finite += r.iter().filter(|v| !v.is_finite()).count();
            let p = pos_err[k];
            // The first NaN error makes the maximum NaN (and it stays NaN).
            if (p.is_nan() && !max_pos.is_nan()) || p > max_pos {
                max_pos = p;
                max_pos_t = t;
            }
            sum_sq += p * p;
            let ang = (3..6).map(|j| r[e[j]].abs()).fold(0.0, nan_max);
            if (ang.is_nan() && !max_ang.is_nan()) || ang > max_ang {
                max_ang = ang;
                max_ang_t = t;
            }
            let dt = if k + 1 < n { time[k + 1] - t } else { 0.0 };
            let (mut low, mut high) = (false, false);
            for &j in &tension {
                let v = r[j];
                tmin = tmin.min(v);
                tmax = tmax.max(v);
                low |= v <= info.t_min + LIMIT_BAND;
                high |= v >= info.t_max - LIMIT_BAND;
            }
            if low {
                at_low += dt;
            }
            if high {
                at_high += dt;
            }
            if low || high {
                at_any += dt;
            }
            let s = r[status];
            if s != 0.0 {
                sat += 1;
            }
            if s == 2.0 {
                sing += 1;
            }
            if r[slack] > 0.0 {
                slack_steps += 1;
            }
        }
        let mean_tension_change_n = if n > 1 {
            change_sum / ((n - 1) * tension.len()) as f64
        } else {
            0.0
        };
        let rms = if n > 0 {
            (sum_sq / n as f64).sqrt()
        } else {
            0.0
        };

        let mut changes: Vec<(f64, &str)> = Vec::new();
        if info.payload_enabled {
            changes.push((info.payload_attach_time, "attach"));
            changes.push((info.payload_release_time, "release"));
        }
        let end = time.last().copied().unwrap_or(info.stop);
        changes.retain(|(t, _)| t.is_finite() && *t >= info.start && *t <= end);
        changes.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut load_changes = Vec::new();
        for (i, &(tc, kind)) in changes.iter().enumerate() {
            let mut window_end = (tc + LOAD_CHANGE_WINDOW).min(end);
            if let Some(&(next, _)) = changes.get(i + 1) {
                window_end = window_end.min(next);
            }
            let idx: Vec<usize> = (0..n)
                .filter(|&k| time[k] >= tc && time[k] <= window_end)
                .collect();
            let (mut peak, mut peak_t) = (0.0f64, tc);
            for &k in &idx {
                if (pos_err[k].is_nan() && !peak.is_nan()) || pos_err[k] > peak {
                    peak = pos_err[k];
                    peak_t = time[k];
                }
            }
            let last_bad = idx
                .iter()
                .rposition(|&k| pos_err[k] >= RECOVERY_THRESHOLD || pos_err[k].is_nan());
            let recovery_time = match last_bad {
                None => Some(0.0),
                Some(p) if p + 1 < idx.len() => Some(time[idx[p + 1]] - tc),
                Some(_) => None,
            };
            load_changes.push(LoadChange {
                kind: kind.to_owned(),
                time: tc,
                window_end,
                peak_error_mm: peak * 1e3,
                peak_time: peak_t,
                recovery_time,
            });
        }

        let sim = end - info.start;
        Ok(Summary {
            case: info.case.clone(),
            preset: info.preset.clone(),
            step: info.step,
            start: info.start,
            stop: end,
            points: n,
            wall_time_s: info.wall_time,
            real_time_factor: if info.wall_time > 0.0 {
                sim / info.wall_time
            } else {
                0.0
            },
            max_position_error_mm: max_pos * 1e3,
            max_position_error_time: max_pos_t,
            rms_position_error_mm: rms * 1e3,
            max_orientation_error_deg: max_ang.to_degrees(),
            max_orientation_error_time: max_ang_t,
            tension_min: tmin,
            tension_max: tmax,
            t_min: info.t_min,
            t_max: info.t_max,
            time_at_lower_limit_s: at_low,
            time_at_upper_limit_s: at_high,
            time_at_limits_s: at_any,
            saturation_steps: sat,
            singular_steps: sing,
            slack_steps,
            mean_tension_change_n,
            non_finite_values: non_finite,
            load_changes,
        })
    }

    /// The summary as pretty-printed JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a summary always serializes")
    }
}

impl fmt::Display for Summary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{} with the {} preset: t = {} .. {} s at h = {} s ({} points)",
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

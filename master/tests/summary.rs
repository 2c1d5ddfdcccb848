//! `Summary::from_recorder` and the online `SummaryBuilder` on hand-made
//! series (no FMU needed).

use cogiro_cosim::cogiro::summary::{LoadChange, RunInfo, Summary};
use cogiro_cosim::cogiro::summary::{
    Point, SummaryBuilder, INPUTS, LIMIT_BAND, RECOVERY_THRESHOLD,
};
use cogiro_cosim::Recorder;

fn columns() -> Vec<String> {
    let mut c: Vec<String> = (1..=6)
        .map(|i| format!("controller.tracking_error[{i}]"))
        .collect();
    c.extend((1..=8).map(|i| format!("plant.tension[{i}]")));
    c.push("controller.tension_status".into());
    c.push("plant.slack_cables".into());
    c.extend((1..=6).map(|i| format!("plant.pose[{i}]")));
    c.extend((1..=6).map(|i| format!("controller.pose_desired[{i}]")));
    c
}

/// Rows at h = 0.1 s; `err(t)` is the x error, `tension(t)` every tension.
fn recorder(n: usize, err: impl Fn(f64) -> f64, tension: impl Fn(f64) -> f64) -> Recorder {
    let mut rec = Recorder::new(columns());
    for k in 0..n {
        let t = k as f64 / 10.0;
        let mut row = vec![t, err(t), 0.0, 0.0, 0.0, 0.0, 0.001];
        row.extend([tension(t); 8]);
        row.push(if (1.0..1.25).contains(&t) { 1.0 } else { 0.0 });
        row.push(if (2.95..3.05).contains(&t) { 1.0 } else { 0.0 });
        // The true pose x = x_d + e, x_d a moving target.
        let desired = [0.5 * t, 1.0, 2.0, 0.0, 0.0, 0.1];
        let e = [err(t), 0.0, 0.0, 0.0, 0.0, 0.001];
        row.extend((0..6).map(|i| desired[i] + e[i]));
        row.extend(desired);
        rec.push_row(&row);
    }
    rec
}

fn info() -> RunInfo {
    RunInfo {
        case: "case-b".into(),
        preset: "test".into(),
        step: 0.1,
        start: 0.0,
        stop: 10.0,
        t_min: 0.0,
        t_max: 5000.0,
        payload_enabled: true,
        payload_attach_time: 2.0,
        payload_release_time: 5.0,
        ..RunInfo::default()
    }
}

#[test]
fn errors_tensions_counts() {
    // 3 mm at t = 2.0 .. 2.5, 0.5 mm elsewhere; 3999 N with 4999.5 N at t in [4, 4.2].
    let rec = recorder(
        101,
        |t| if (2.0..2.55).contains(&t) { 3e-3 } else { 5e-4 },
        |t| {
            if (3.95..4.25).contains(&t) {
                4999.5
            } else {
                3999.0
            }
        },
    );
    let s = Summary::from_recorder(&rec, &info()).unwrap();
    assert_eq!(s.points, 101);
    assert!((s.max_position_error_mm - 3.0).abs() < 1e-12);
    assert_eq!(s.max_position_error_time, 2.0);
    assert!((s.max_orientation_error_deg - 0.001f64.to_degrees()).abs() < 1e-12);
    assert_eq!(s.tension_min, 3999.0);
    assert_eq!(s.tension_max, 4999.5);
    // Points 4.0, 4.1, 4.2 at the upper limit, each for 0.1 s.
    assert!((s.time_at_upper_limit_s - 0.3).abs() < 1e-9, "{s}");
    assert_eq!(s.time_at_lower_limit_s, 0.0);
    assert!((s.time_at_limits_s - 0.3).abs() < 1e-9);
    assert_eq!(s.saturation_steps, 3); // 1.0, 1.1, 1.2
    assert_eq!(s.singular_steps, 0);
    assert_eq!(s.slack_steps, 1); // 3.0
    assert_eq!(s.non_finite_values, 0);
    // RMS: 6 points of 3 mm, 95 of 0.5 mm.
    let rms = ((6.0 * 9.0 + 95.0 * 0.25) / 101.0f64).sqrt();
    assert!((s.rms_position_error_mm - rms).abs() < 1e-9);
    assert_eq!(s.load_changes.len(), 2);
    let a = &s.load_changes[0];
    assert_eq!(a.kind, "attach");
    assert_eq!((a.time, a.window_end), (2.0, 4.0));
    assert!((a.peak_error_mm - 3.0).abs() < 1e-12);
    // Last point >= 1 mm is t = 2.5: recovered at the next point, 2.6.
    assert!((a.recovery_time.unwrap() - 0.6).abs() < 1e-9, "{a:?}");
    let r = &s.load_changes[1];
    assert_eq!(r.kind, "release");
    assert_eq!(r.recovery_time, Some(0.0));
    assert!((r.peak_error_mm - 0.5).abs() < 1e-12);
    let text = s.to_string();
    assert!(text.contains("below 1 mm for good after 0.600 s"), "{text}");
    assert!(s.to_json().contains("\"recovery_time\": 0.6"));
}

#[test]
fn not_recovered_and_window_cut_by_next_change() {
    let mut i = info();
    i.payload_release_time = 3.0; // attach window cut at 3.0
    let rec = recorder(
        101,
        |t| if (2.0..=3.0).contains(&t) { 2e-3 } else { 0.0 },
        |_| 100.0,
    );
    let s = Summary::from_recorder(&rec, &i).unwrap();
    let a = &s.load_changes[0];
    assert_eq!(a.window_end, 3.0);
    assert_eq!(a.recovery_time, None);
    assert!(s.to_string().contains("NOT back below 1 mm"));
    // Release at 3.0: still 2 mm at 3.0 itself, then 0: recovered at 3.1.
    assert!((s.load_changes[1].recovery_time.unwrap() - 0.1).abs() < 1e-9);
    // Without payload: no load changes.
    i.payload_enabled = false;
    assert!(Summary::from_recorder(&rec, &i)
        .unwrap()
        .load_changes
        .is_empty());
}

#[test]
fn nan_is_counted_and_missing_column_is_an_error() {
    let rec = recorder(11, |t| if t > 0.45 { f64::NAN } else { 0.0 }, |_| 1.0);
    let s = Summary::from_recorder(&rec, &info()).unwrap();
    assert!(s.max_position_error_mm.is_nan());
    // t = 0.5 .. 1.0: the tracking error and the true pose's x.
    assert_eq!(s.non_finite_values, 12);
    let bad = Recorder::new(vec!["plant.pose[1]".to_owned()]);
    let e = Summary::from_recorder(&bad, &info()).unwrap_err();
    assert!(
        e.to_string().contains("controller.tracking_error[1]"),
        "{e}"
    );
}

/// The summary as it was computed before the online builder: from whole
/// recorded columns, load-change windows by index search. The reference of
/// `online_builder_equals_whole_series_reference`.
fn reference_summary(rec: &Recorder, info: &RunInfo) -> Summary {
    let col = |name: &str| rec.column_index(name).unwrap();
    let e: Vec<usize> = (1..=6)
        .map(|i| col(&format!("controller.tracking_error[{i}]")))
        .collect();
    let tension: Vec<usize> = (1..=8)
        .map(|i| col(&format!("plant.tension[{i}]")))
        .collect();
    let (status, slack) = (col("controller.tension_status"), col("plant.slack_cables"));
    let cols = |base: &str, n: usize| -> Vec<usize> {
        (1..=n).map(|i| col(&format!("{base}[{i}]"))).collect()
    };
    let (x, xd, fb) = (
        cols("plant.pose", 6),
        cols("controller.pose_desired", 6),
        cols("controller.pose_feedback", 6),
    );
    let (gamma, qd) = (cols("controller.torque", 8), cols("plant.winch_speed", 8));
    let _ = &e;
    let time = rec.time();
    let n = time.len();
    let pos_err: Vec<f64> = rec
        .rows()
        .map(|r| ((0..3).map(|j| (r[x[j]] - r[xd[j]]).powi(2)).sum::<f64>()).sqrt())
        .collect();
    let est_err: Vec<f64> = rec
        .rows()
        .map(|r| ((0..3).map(|j| (r[fb[j]] - r[x[j]]).powi(2)).sum::<f64>()).sqrt())
        .collect();
    let power: Vec<f64> = rec
        .rows()
        .map(|r| (0..8).map(|i| r[gamma[i]] * r[qd[i]]).sum::<f64>().abs())
        .collect();
    let nan_max = |a: f64, b: f64| {
        if a.is_nan() || b.is_nan() {
            f64::NAN
        } else {
            a.max(b)
        }
    };
    let exceeds = |v: f64, max: f64| (v.is_nan() && !max.is_nan()) || v > max;
    let (mut max_pos, mut max_pos_t, mut sum_sq) = (0.0f64, time[0], 0.0);
    let (mut max_ang, mut max_ang_t) = (0.0f64, time[0]);
    let (mut tmin, mut tmax) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut at_low, mut at_high, mut at_any) = (0.0, 0.0, 0.0);
    let (mut sat, mut sing, mut slack_steps, mut non_finite) = (0, 0, 0, 0);
    let mut change_sum = 0.0;
    let (mut est_max, mut est_sq, mut est_ang) = (0.0f64, 0.0, 0.0f64);
    // Sample and hold: each point's power up to the next point.
    let effort: f64 = (1..n).map(|k| power[k - 1] * (time[k] - time[k - 1])).sum();
    for (k, r) in rec.rows().enumerate() {
        if k > 0 {
            let prev = rec.row(k - 1).unwrap();
            change_sum += tension.iter().map(|&j| (r[j] - prev[j]).abs()).sum::<f64>();
        }
        let t = r[0];
        non_finite += r.iter().filter(|v| !v.is_finite()).count();
        if exceeds(pos_err[k], max_pos) {
            (max_pos, max_pos_t) = (pos_err[k], t);
        }
        sum_sq += pos_err[k] * pos_err[k];
        let ang = (3..6)
            .map(|j| (r[x[j]] - r[xd[j]]).abs())
            .fold(0.0, nan_max);
        est_max = nan_max(est_max, est_err[k]);
        est_sq += est_err[k] * est_err[k];
        est_ang = (3..6).fold(est_ang, |a, j| nan_max(a, (r[fb[j]] - r[x[j]]).abs()));
        if exceeds(ang, max_ang) {
            (max_ang, max_ang_t) = (ang, t);
        }
        let dt = if k + 1 < n { time[k + 1] - t } else { 0.0 };
        let low = tension.iter().any(|&j| r[j] <= info.t_min + LIMIT_BAND);
        let high = tension.iter().any(|&j| r[j] >= info.t_max - LIMIT_BAND);
        for &j in &tension {
            tmin = tmin.min(r[j]);
            tmax = tmax.max(r[j]);
        }
        at_low += if low { dt } else { 0.0 };
        at_high += if high { dt } else { 0.0 };
        at_any += if low || high { dt } else { 0.0 };
        sat += usize::from(r[status] != 0.0);
        sing += usize::from(r[status] == 2.0);
        slack_steps += usize::from(r[slack] > 0.0);
    }
    let end = time[n - 1];
    let mut changes = vec![
        (info.payload_attach_time, "attach"),
        (info.payload_release_time, "release"),
    ];
    changes.retain(|(t, _)| info.payload_enabled && *t >= info.start && *t <= end);
    changes.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut load_changes = Vec::new();
    for (i, &(tc, kind)) in changes.iter().enumerate() {
        let mut window_end = (tc + 2.0).min(end);
        if let Some(&(next, _)) = changes.get(i + 1) {
            window_end = window_end.min(next);
        }
        let idx: Vec<usize> = (0..n)
            .filter(|&k| time[k] >= tc && time[k] <= window_end)
            .collect();
        let (mut peak, mut peak_time) = (0.0f64, tc);
        for &k in &idx {
            if exceeds(pos_err[k], peak) {
                (peak, peak_time) = (pos_err[k], time[k]);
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
            peak_time,
            recovery_time,
        });
    }
    Summary {
        case: info.case.clone(),
        preset: info.preset.clone(),
        coupling: None,
        step: info.step,
        start: info.start,
        stop: end,
        points: n,
        wall_time_s: info.wall_time,
        real_time_factor: (end - info.start) / info.wall_time,
        max_position_error_mm: max_pos * 1e3,
        max_position_error_time: max_pos_t,
        rms_position_error_mm: (sum_sq / n as f64).sqrt() * 1e3,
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
        mean_tension_change_n: change_sum / ((n - 1) * 8) as f64,
        non_finite_values: non_finite,
        load_changes,
        max_estimate_error_mm: Some(est_max * 1e3),
        rms_estimate_error_mm: Some((est_sq / n as f64).sqrt() * 1e3),
        max_estimate_orientation_error_deg: Some(est_ang.to_degrees()),
        control_effort_j: Some(effort),
    }
}

/// A point of a synthetic run with varied values: errors crossing 1 mm, each tension its own curve touching both limits, status
/// and slack flags, NaN (error and tension) after `nan_after`.
fn synthetic_point(k: usize, nan_after: f64) -> Point {
    // An irregular time grid (a shortened last step in a real run).
    let time = k as f64 * 0.01 + if k % 7 == 3 { 0.004 } else { 0.0 };
    // Two bursts above 1 mm every 2.5 s (above, below, above, below within a
    // load-change window).
    let phase = time % 2.5;
    let burst = (0.3..0.5).contains(&phase) || (0.9..1.0).contains(&phase);
    let x = 0.6e-3 * (time * 3.1).sin().powi(2) + if burst { 1.2e-3 } else { 0.0 };
    let mut tracking_error = [
        x,
        -0.4 * x,
        0.2e-3 * (time * 5.0).cos(),
        1e-4,
        -3e-4 * (time * 2.0).sin(),
        2e-5 * time,
    ];
    let mut tension = [0.0; 8];
    for (i, t) in tension.iter_mut().enumerate() {
        *t = 2500.0 + 2600.0 * (time * (0.5 + 0.3 * i as f64) + i as f64).sin();
    }
    if time > nan_after {
        tracking_error[1] = f64::NAN;
        tracking_error[4] = f64::NAN;
        tension[3] = f64::INFINITY;
    }
    let nan = time > nan_after;
    // x_d moves; the true pose is x_d + e; the estimate is off by a wobble.
    let pose_desired = [0.3 * time, 1.0 - 0.1 * time, 2.0, 0.01, 0.0, -0.02 * time];
    let mut pose: [f64; 6] = std::array::from_fn(|i| pose_desired[i] + tracking_error[i]);
    if nan {
        pose[1] = f64::NAN;
        pose[4] = f64::NAN;
    }
    let pose_feedback: [f64; 6] =
        std::array::from_fn(|i| pose[i] + 1e-4 * (time * (1.0 + i as f64)).sin());
    let torque: [f64; 8] = std::array::from_fn(|i| 40.0 + 10.0 * (time + i as f64).cos());
    let speed: [f64; 8] = std::array::from_fn(|i| (time * 0.7 - i as f64).sin());
    Point {
        time,
        tracking_error,
        tension,
        tension_status: [0.0, 0.0, 1.0, 0.0, 2.0][k % 5],
        slack_cables: if k % 11 == 0 { 2.0 } else { 0.0 },
        pose,
        pose_desired,
        pose_feedback: Some(pose_feedback),
        torque_and_speed: Some((torque, speed)),
    }
}

/// The same series pushed point by point into the builder, through a
/// recorder (with extra, shuffled columns) into `Summary::from_recorder`, and
/// into the whole-series reference: every field equal (NaN included), for a
/// Case B with both load changes inside the run, a release window cut by the
/// end of the run, an attach window cut by the release while above 1 mm, a
/// release after the end, NaN from some point on, and no payload.
#[test]
fn online_builder_equals_whole_series_reference() {
    // Columns: the inputs in reverse order, with two extra columns in between.
    let mut columns: Vec<String> = INPUTS.iter().rev().map(|c| c.to_string()).collect();
    columns.insert(3, "plant.cable_length[1]".into());
    columns.push("controller.chi_hat[1]".into());
    let cases = [
        // (attach, release, stop, NaN after, payload)
        (2.0, 5.0, 10.0, f64::INFINITY, true),
        (2.0, 9.3, 10.0, f64::INFINITY, true),
        (2.0, 2.95, 10.0, 7.5, true),
        (4.0, 12.0, 10.0, 4.6, true),
        (2.0, 5.0, 10.0, 8.0, false),
    ];
    for (attach, release, stop, nan_after, payload) in cases {
        let info = RunInfo {
            case: "case-b".into(),
            preset: "synthetic".into(),
            step: 0.01,
            coupling: Default::default(),
            start: 0.0,
            stop,
            t_min: 10.0,
            t_max: 5000.0,
            payload_enabled: payload,
            payload_attach_time: attach,
            payload_release_time: release,
            trajectory_duration: stop - 2.0,
            wall_time: 0.25,
        };
        let n = (stop / 0.01) as usize + 1;
        let mut builder = SummaryBuilder::new(&info);
        let mut rec = Recorder::new(columns.clone());
        for k in 0..n {
            let p = synthetic_point(k, nan_after);
            let inputs: Vec<f64> = p
                .tracking_error
                .iter()
                .chain(&p.tension)
                .chain(&[p.tension_status, p.slack_cables])
                .chain(&p.pose)
                .chain(&p.pose_desired)
                .chain(p.pose_feedback.as_ref().unwrap())
                .chain(&p.torque_and_speed.unwrap().0)
                .chain(&p.torque_and_speed.unwrap().1)
                .copied()
                .collect();
            let others = [
                0.1 * k as f64,
                if p.time > nan_after { f64::NAN } else { 1.0 },
            ];
            let mut row = vec![p.time];
            row.extend(inputs.iter().rev());
            row.insert(4, others[0]);
            row.push(others[1]);
            rec.push_row(&row);
            builder.push(&p);
            builder.count_non_finite(others);
        }
        let online = builder.finish(info.wall_time);
        let from_recorder = Summary::from_recorder(&rec, &info).unwrap();
        let reference = reference_summary(&rec, &info);
        // Debug shows every field, NaN as NaN (`==` would fail on NaN).
        let label =
            format!("attach {attach}, release {release}, NaN after {nan_after}, payload {payload}");
        assert_eq!(format!("{online:?}"), format!("{reference:?}"), "{label}");
        assert_eq!(
            format!("{from_recorder:?}"),
            format!("{reference:?}"),
            "{label}"
        );
        // The series exercises what it is meant to.
        assert!(
            online.time_at_lower_limit_s > 0.0 && online.time_at_upper_limit_s > 0.0,
            "{label}"
        );
        assert!(online.saturation_steps > online.singular_steps && online.singular_steps > 0);
        assert!(online.slack_steps > 0);
        if nan_after.is_finite() {
            assert!(online.max_position_error_mm.is_nan(), "{label}");
            assert!(online.max_orientation_error_deg.is_nan(), "{label}");
            // inf - inf: the infinite tension makes the change per step NaN.
            assert!(online.mean_tension_change_n.is_nan(), "{label}");
            assert!(online.non_finite_values >= 6 * (n - (nan_after / 0.01) as usize - 1));
        } else {
            assert!(online.max_position_error_mm > 1.0, "{label}");
            assert!(online.mean_tension_change_n > 0.0, "{label}");
            assert_eq!(online.non_finite_values, 0);
        }
        if payload {
            let expect = if release <= stop { 2 } else { 1 };
            assert_eq!(online.load_changes.len(), expect, "{label}");
            // Above 1 mm in some window (NaN when the NaN falls inside it).
            let above = |c: &LoadChange| c.peak_error_mm > 1.0 || c.peak_error_mm.is_nan();
            assert!(online.load_changes.iter().any(above), "{label}");
        } else {
            assert!(online.load_changes.is_empty());
        }
    }
}

/// Control effort and estimate error against a hand computation: every
/// winch at Gamma = -3 N m turning at 0.5 rad/s (|Gamma . q'| = 8 x 1.5 =
/// 12 W) for 10 s is 120 J; an estimate off by (3, 4, 0) mm and 0.01 rad is
/// 5 mm and 0.573 deg; a series without those columns gives none.
#[test]
fn control_effort_and_estimate_error_by_hand() {
    let columns: Vec<String> = INPUTS.iter().map(|c| c.to_string()).collect();
    let mut rec = Recorder::new(columns);
    for k in 0..=100 {
        let t = k as f64 * 0.1;
        let mut row = vec![t];
        row.extend([0.0; 6]); // tracking error
        row.extend([1000.0; 8]);
        row.extend([0.0, 0.0]);
        let pose = [t, 0.0, 1.0, 0.0, 0.0, 0.0];
        row.extend(pose); // true pose
        row.extend(pose); // desired: no true error
        row.extend([t + 3e-3, 4e-3, 1.0, 0.0, 0.01, 0.0]); // estimate
        row.extend([-3.0; 8]);
        row.extend([0.5; 8]);
        rec.push_row(&row);
    }
    let s = Summary::from_recorder(&rec, &info()).unwrap();
    assert_eq!(s.max_position_error_mm, 0.0);
    assert!((s.control_effort_j.unwrap() - 120.0).abs() < 1e-9, "{s}");
    assert!((s.max_estimate_error_mm.unwrap() - 5.0).abs() < 1e-9);
    assert!((s.rms_estimate_error_mm.unwrap() - 5.0).abs() < 1e-9);
    assert!((s.max_estimate_orientation_error_deg.unwrap() - 0.01f64.to_degrees()).abs() < 1e-12);
    let text = s.to_string();
    assert!(
        text.contains("control effort             120.0 J"),
        "{text}"
    );
    assert!(
        text.contains("pose estimate error        max 5000.000 µm"),
        "{text}"
    );
    let json: serde_json::Value = serde_json::from_str(&s.to_json()).unwrap();
    assert!((json["control_effort_j"].as_f64().unwrap() - 120.0).abs() < 1e-9);
    assert!((json["max_estimate_error_mm"].as_f64().unwrap() - 5.0).abs() < 1e-9);
    // Without the optional columns: none, and no such lines.
    let s = Summary::from_recorder(&recorder(11, |_| 0.0, |_| 1.0), &info()).unwrap();
    assert_eq!((s.control_effort_j, s.max_estimate_error_mm), (None, None));
    assert!(!s.to_string().contains("control effort"));
    assert!(s.to_json().contains("\"control_effort_j\": null"));
}

//! `Summary::from_recorder` on hand-made series (no FMU needed).

use cogiro_cosim::{Recorder, RunInfo, Summary};

fn columns() -> Vec<String> {
    let mut c: Vec<String> = (1..=6)
        .map(|i| format!("controller.tracking_error[{i}]"))
        .collect();
    c.extend((1..=8).map(|i| format!("plant.tension[{i}]")));
    c.push("controller.tension_status".into());
    c.push("plant.slack_cables".into());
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
    assert_eq!(s.non_finite_values, 6);
    let bad = Recorder::new(vec!["plant.pose[1]".to_owned()]);
    let e = Summary::from_recorder(&bad, &info()).unwrap_err();
    assert!(
        e.to_string().contains("controller.tracking_error[1]"),
        "{e}"
    );
}

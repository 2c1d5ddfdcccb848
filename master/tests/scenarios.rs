//! The paper's Case A and Case B, full length (trajectory + 2 s) at 1 ms,
//! through the master and both FMUs, with the `tuned` preset (acceptance
//! thresholds of issue #4) and the `paper` preset (bounded and finite only; its
//! figures are printed as they come out). Needs `build/fmus/*.fmu` (see
//! `common::require_cogiro_fmus`). The results are written to
//! `target/tmp/scenarios/` for inspection.

mod common;

use cogiro_cosim::cogiro::scenario::{self, Case, GainPreset, RunResult, Scenario};

/// `case` with `preset` on the built FMUs, their logging off.
fn scenario_of(case: Case, preset: GainPreset) -> Scenario {
    let (plant, controller) = common::require_cogiro_fmus();
    let mut s = Scenario::new(case, preset);
    s.plant_fmu = plant;
    s.controller_fmu = controller;
    s.fmu_logging = false;
    s
}

/// Case A for 3 s with a 100 kN downward push on the platform, which drives
/// it out of its workspace after about 0.5 s: the plant stops the run.
fn pushed_out_of_the_workspace() -> Scenario {
    let mut s = scenario_of(Case::A, GainPreset::Tuned);
    s.stop = Some(3.0);
    s.sets.push((
        cogiro_cosim::VarRef::new("plant", "wrench_disturbance[3]"),
        "-1e5".into(),
    ));
    s
}

fn run(case: Case, preset: GainPreset) -> RunResult {
    let s = scenario_of(case, preset);
    let res = scenario::run(&s).unwrap_or_else(|e| panic!("{} failed: {e}", s.stem()));
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("scenarios");
    res.save(&out).unwrap();
    println!("{}", res.summary);
    println!("{}", res.summary.to_json());
    res
}

/// Common to every run: the whole trajectory + 2 s was simulated, at every
/// 1 ms point, and nothing is NaN or infinite.
fn check_complete(res: &RunResult) {
    let s = &res.summary;
    let stop = res.info.trajectory_duration + 2.0;
    assert!(
        (s.stop - stop).abs() < 1e-9,
        "stopped at {} not {stop}",
        s.stop
    );
    assert_eq!(s.points, (stop / 1e-3).ceil() as usize + 1);
    assert_eq!(s.non_finite_values, 0, "{s}");
    assert!(
        res.info.trajectory_duration > 100.0,
        "{}",
        res.info.trajectory_duration
    );
}

fn check_tuned_tensions(res: &RunResult) {
    let s = &res.summary;
    assert!(
        s.tension_min >= 0.0 && s.tension_max <= 5000.0,
        "plant tensions [{}, {}] N leave [0, 5000] N",
        s.tension_min,
        s.tension_max
    );
    assert_eq!(s.slack_steps, 0, "slack cables");
    assert_eq!(s.saturation_steps, 0, "tension-distribution saturations");
    // No chattering: a smooth run moves each tension by well under 1 N per ms
    // (the K2 = 100 x Table 6 gains of an earlier preset chattered at 20 N).
    assert!(
        s.mean_tension_change_n < 1.0,
        "the tensions chatter: {} N per step on average",
        s.mean_tension_change_n
    );
}

#[test]
fn case_a_tuned() {
    let res = run(Case::A, GainPreset::Tuned);
    check_complete(&res);
    let s = &res.summary;
    assert!(!res.info.payload_enabled);
    assert!(s.load_changes.is_empty());
    assert!(s.max_position_error_mm <= 1.0, "{s}");
    assert!(s.max_orientation_error_deg <= 0.05, "{s}");
    check_tuned_tensions(&res);
}

#[test]
fn case_b_tuned() {
    let res = run(Case::B, GainPreset::Tuned);
    check_complete(&res);
    let s = &res.summary;
    assert!(res.info.payload_enabled);
    // Attach at x3, release at x6 (arrival_time[i] is the arrival at x_(i-1)).
    assert_eq!(res.info.payload_attach_time, res.arrival_times[3]);
    assert_eq!(res.info.payload_release_time, res.arrival_times[6]);
    assert!(s.max_position_error_mm <= 5.0, "{s}");
    check_tuned_tensions(&res);
    assert_eq!(s.load_changes.len(), 2, "{s}");
    for c in &s.load_changes {
        let r = c
            .recovery_time
            .unwrap_or_else(|| panic!("not back below 1 mm after the {}: {s}", c.kind));
        assert!(r <= 2.0, "{s}");
        assert!(c.window_end - c.time >= 2.0 - 1e-9, "{s}");
    }
    // The plant's default integrator, Kutta 3(2) at its default tolerance,
    // takes the 1 ms step whole almost everywhere: the cost of the fixed
    // step, with error control (observed 109 237 accepted, 134 rejected
    // for 108 309 steps, two of them split at the payload instants).
    let work = |name: &str| *res.recorder.column(name).unwrap().last().unwrap();
    let (accepted, rejected) = (
        work("plant.integrator_steps"),
        work("plant.integrator_rejected_steps"),
    );
    let steps = (s.points - 1) as f64;
    assert!(
        accepted >= steps + 2.0,
        "{accepted} substeps for {steps} steps"
    );
    assert!(
        accepted + rejected <= 1.02 * steps,
        "{accepted} accepted and {rejected} rejected substeps for {steps} steps"
    );
    // The payload flag of the plant follows the schedule.
    let attached = res.recorder.column("plant.payload_attached").unwrap();
    let time = res.recorder.time();
    for (t, a) in time.iter().zip(&attached) {
        let expect = *t >= res.info.payload_attach_time && *t < res.info.payload_release_time;
        assert_eq!(*a != 0.0, expect, "payload_attached at t = {t}");
    }
}

/// The paper's gains: the run must stay bounded and finite; the figures
/// (errors, slack cables, saturations the FMUs flag) are reported, not asserted.
fn check_paper(res: &RunResult) {
    check_complete(res);
    let s = &res.summary;
    assert!(
        s.max_position_error_mm < 1000.0,
        "diverged: max position error {} mm",
        s.max_position_error_mm
    );
    assert!(s.max_orientation_error_deg < 90.0, "{s}");
    assert!(s.tension_min.is_finite() && s.tension_max.is_finite());
}

#[test]
fn case_a_paper() {
    let res = run(Case::A, GainPreset::Paper);
    check_paper(&res);
}

#[test]
fn case_b_paper() {
    let res = run(Case::B, GainPreset::Paper);
    check_paper(&res);
}

/// A run that an FMU stops (here the plant, when a 100 kN downward push
/// drives the platform out of its workspace after about 0.5 s) comes back
/// as `Error::Stopped` with the error and the rows recorded until then.
#[test]
fn a_stopped_run_keeps_its_rows() {
    let s = pushed_out_of_the_workspace();
    let Err(cogiro_cosim::Error::Stopped {
        error,
        time,
        recorded,
        csv: None,
    }) = scenario::run(&s)
    else {
        panic!("the run should stop with Error::Stopped");
    };
    let message = error.to_string();
    assert!(message.contains("plant: fmi2DoStep"), "{message}");
    assert!(time > 0.1 && time < 3.0, "stopped at {time}");
    // Every 10th point from t = 0 up to the last one before the failure.
    assert_eq!(recorded.len(), (time / 0.01).floor() as usize + 1);
    let times = recorded.time();
    assert_eq!(times[0], 0.0);
    let last = *times.last().unwrap();
    assert!(
        last <= time && time - last < 0.01,
        "last row at {last}, stop {time}"
    );
    // The rows show the fall: the platform ended lower than it started.
    let z = recorded.column("plant.pose[3]").unwrap();
    assert!(
        z.last().unwrap() < &(z[0] - 0.01),
        "z from {} to {:?}",
        z[0],
        z.last()
    );
}

/// The summary as JSON without its wall-clock figures.
fn summary_without_wall_time(res: &RunResult) -> String {
    common::without_wall_clock(&res.summary.to_json())
}

/// Rows streamed to a CSV as they come are the rows a run keeps in memory,
/// byte for byte, with nothing kept in memory; the summary is the same.
#[test]
fn streamed_rows_equal_the_rows_kept_in_memory() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("streamed");
    let _ = std::fs::remove_dir_all(&dir);
    let mut s = scenario_of(Case::B, GainPreset::Tuned);
    s.stop = Some(5.0);
    let kept = scenario::run(&s).unwrap();
    let written = kept.save(dir.join("kept")).unwrap();
    assert_eq!(written.len(), 3, "{written:?}");
    let streamed_path = dir.join("streamed.csv");
    s.stream_csv = Some(streamed_path.clone());
    let streamed = scenario::run(&s).unwrap();
    assert_eq!(
        streamed.csv,
        Some((streamed_path.clone(), kept.recorder.len()))
    );
    assert_eq!(streamed.recorder.len(), 0, "rows kept in memory too");
    assert_eq!(
        std::fs::read(&streamed_path).unwrap(),
        std::fs::read(&written[0]).unwrap()
    );
    assert_eq!(
        summary_without_wall_time(&streamed),
        summary_without_wall_time(&kept)
    );
    // save() does not write the CSV again (nor an empty one).
    let saved = streamed.save(dir.join("summary-only")).unwrap();
    assert!(
        saved.iter().all(|p| !p.to_string_lossy().ends_with(".csv")),
        "{saved:?}"
    );
}

/// A streamed run that an FMU stops leaves the rows recorded until then in
/// its file, the same rows a run in memory keeps.
#[test]
fn a_stopped_streamed_run_leaves_its_rows_in_the_file() {
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("stopped-streamed.csv");
    let mut s = pushed_out_of_the_workspace();
    let Err(cogiro_cosim::Error::Stopped { recorded, .. }) = scenario::run(&s) else {
        panic!("the run should stop");
    };
    s.stream_csv = Some(path.clone());
    let Err(cogiro_cosim::Error::Stopped {
        recorded: in_memory,
        csv,
        ..
    }) = scenario::run(&s)
    else {
        panic!("the streamed run should stop");
    };
    assert_eq!(in_memory.len(), 0);
    assert_eq!(csv, Some((path.clone(), recorded.len())));
    let mut expected = Vec::new();
    recorded.write_csv(&mut expected).unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), expected);
}

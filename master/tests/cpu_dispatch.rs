//! The FMUs' run-time CPU dispatch end to end: `cosim case-b` in two child
//! processes (the decision, and its environment variable, are per process),
//! one that runs the x86-64-v3 builds and one with
//! `FMI2_EXPORT_CPU_DISPATCH=0`, which runs the portable ones. Each says so
//! in its FMU log, and the two give the same Case B bit for bit: the
//! scenario's CSV and summary, and every output of both FMUs at every
//! communication point (`cosim run`, which records them all). On a CPU
//! without x86-64-v3 both runs would be the portable build: the tests say
//! `SKIPPED` (the only skip allowed under CI).

mod common;

use std::path::Path;
use std::process::Command;

const ENV_VAR: &str = "FMI2_EXPORT_CPU_DISPATCH";

/// Why these tests skip on this CPU, if they do.
const NOT_V3: &str = "this CPU is not x86-64-v3: both runs would be the portable build";

fn cpu_is_x86_64_v3() -> bool {
    use std::arch::is_x86_feature_detected as has;
    let v2 = has!("sse3") && has!("ssse3") && has!("sse4.1") && has!("sse4.2") && has!("popcnt");
    let v3 = has!("avx") && has!("avx2") && has!("bmi1") && has!("bmi2") && has!("f16c");
    v2 && v3 && has!("cmpxchg16b") && has!("fma") && has!("lzcnt") && has!("movbe") && has!("xsave")
}

/// `cosim case-b --stop 5` into `out`, with the dispatch variable set to
/// `dispatch` (None: removed); its stderr, where the FMU messages go.
fn case_b(plant: &Path, controller: &Path, out: &Path, dispatch: Option<&str>) -> String {
    let mut command = Command::new(env!("CARGO_BIN_EXE_cosim"));
    command
        .args(["case-b", "--preset", "tuned", "--stop", "5", "--quiet"])
        .arg("--plant")
        .arg(plant)
        .arg("--controller")
        .arg(controller)
        .arg("--out")
        .arg(out)
        .env("RUST_LOG", "info");
    match dispatch {
        Some(value) => command.env(ENV_VAR, value),
        None => command.env_remove(ENV_VAR),
    };
    let output = command.output().expect("cosim runs");
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(output.status.success(), "cosim failed: {stderr}");
    stderr
}

/// The summary without its wall-clock fields.
fn summary_without_timing(dir: &Path) -> String {
    common::without_wall_clock(
        &std::fs::read_to_string(dir.join("case-b-tuned-summary.json")).unwrap(),
    )
}

#[test]
fn case_b_is_bit_identical_with_and_without_the_x86_64_v3_builds() {
    let (plant, controller) = common::require_cogiro_fmus();
    if !cpu_is_x86_64_v3() {
        fmu_packager::mark_skipped(NOT_V3);
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let (on, off) = (dir.path().join("on"), dir.path().join("off"));
    let log_on = case_b(&plant, &controller, &on, None);
    let log_off = case_b(&plant, &controller, &off, Some("0"));
    for id in ["cogiro_plant", "cogiro_controller"] {
        let runs_v3 = |line: &str| {
            line.contains("running the x86-64-v3 build (")
                && line.ends_with(&format!("/binaries/linux64/{id}.x86-64-v3.so)"))
        };
        assert!(log_on.lines().any(runs_v3), "{id}: {log_on}");
        let runs_portable = |line: &str| {
            line.contains("running the portable x86-64 build (")
                && line.ends_with(&format!(
                    "/binaries/linux64/{id}.so): disabled by FMI2_EXPORT_CPU_DISPATCH=0"
                ))
        };
        assert!(log_off.lines().any(runs_portable), "{id}: {log_off}");
    }
    let csv = |d: &Path| std::fs::read(d.join("case-b-tuned.csv")).unwrap();
    let (csv_on, csv_off) = (csv(&on), csv(&off));
    assert!(csv_on.len() > 100_000, "{} bytes", csv_on.len());
    assert!(
        csv_on == csv_off,
        "Case B CSVs differ between the x86-64-v3 and the portable builds"
    );
    assert_eq!(summary_without_timing(&on), summary_without_timing(&off));
}

/// `cosim run` of the CoGiRo loop (Case B, tuned gains) for `stop` s into
/// `csv`, every output of both FMUs at every point, with the dispatch
/// variable set to `dispatch` (None: removed).
fn run_all_outputs(
    plant: &Path,
    controller: &Path,
    csv: &Path,
    stop: &str,
    dispatch: Option<&str>,
) {
    let tuned = Path::new(env!("CARGO_MANIFEST_DIR")).join("../presets/tuned.txt");
    let mut command = Command::new(env!("CARGO_BIN_EXE_cosim"));
    command
        .args(["run", "--quiet", "--no-fmu-logging", "--stop", stop])
        .arg("--plant")
        .arg(plant)
        .arg("--controller")
        .arg(controller)
        .arg("--preset-controller")
        .arg(tuned)
        .arg("--csv")
        .arg(csv);
    match dispatch {
        Some(value) => command.env(ENV_VAR, value),
        None => command.env_remove(ENV_VAR),
    };
    let output = command.output().expect("cosim runs");
    assert!(
        output.status.success(),
        "cosim run failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
}

#[test]
fn every_output_is_bit_identical_with_and_without_the_x86_64_v3_builds() {
    let (plant, controller) = common::require_cogiro_fmus();
    if !cpu_is_x86_64_v3() {
        fmu_packager::mark_skipped(NOT_V3);
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let (on, off) = (dir.path().join("on.csv"), dir.path().join("off.csv"));
    run_all_outputs(&plant, &controller, &on, "5", None);
    run_all_outputs(&plant, &controller, &off, "5", Some("0"));
    let (on, off) = (
        std::fs::read_to_string(on).unwrap(),
        std::fs::read_to_string(off).unwrap(),
    );
    // time and every output of both FMUs (their modelDescriptions), at
    // t = 0 and the 5000 steps; the CSV holds each double in shortest
    // round-trip form, so equal text is equal bits.
    let outputs: usize = ["cogiro_plant", "cogiro_controller"]
        .iter()
        .map(|id| {
            let xml = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join(format!("../modelDescription/{id}.xml"));
            std::fs::read_to_string(&xml)
                .unwrap()
                .matches("causality=\"output\"")
                .count()
        })
        .sum();
    let header = on.lines().next().unwrap();
    assert_eq!(header.split(',').count(), 1 + outputs, "{header}");
    assert_eq!(on.lines().count(), 1 + 5001);
    let differing: Vec<(usize, &str, &str)> = on
        .lines()
        .zip(off.lines())
        .enumerate()
        .filter(|(_, (a, b))| a != b)
        .map(|(i, (a, b))| (i, a, b))
        .take(3)
        .collect();
    assert!(
        differing.is_empty() && on.lines().count() == off.lines().count(),
        "x86-64-v3 and portable builds differ, first rows: {differing:?}"
    );
}

//! The files `cosim case-a`/`case-b` leave: the rows stream to
//! `<stem>.csv.part`, which becomes `<stem>.csv` at the end, or
//! `<stem>-partial.csv` when an FMU stops the run; a run that fails before
//! its first step leaves no file; a Jacobi run has its own names.

mod common;

use std::path::Path;
use std::process::{Command, Output};

fn cosim(out: &Path, args: &[&str]) -> Output {
    let (plant, controller) = common::require_cogiro_fmus();
    Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(args)
        .args(["--quiet", "--no-fmu-logging", "--out"])
        .arg(out)
        .arg("--plant")
        .arg(plant)
        .arg("--controller")
        .arg(controller)
        .output()
        .expect("cosim runs")
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map(|d| {
            d.map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

#[test]
fn a_finished_run_leaves_its_csv_and_summaries() {
    let dir = tempfile::tempdir().unwrap();
    let out = cosim(dir.path(), &["case-b", "--stop", "0.5"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        files_in(dir.path()),
        [
            "case-b-tuned-summary.json",
            "case-b-tuned-summary.txt",
            "case-b-tuned.csv"
        ]
    );
    let csv = std::fs::read_to_string(dir.path().join("case-b-tuned.csv")).unwrap();
    // Header, t = 0 and every 10th point up to 0.5 s.
    assert_eq!(csv.lines().count(), 1 + 51);
}

#[test]
fn a_stopped_run_leaves_its_rows_as_partial_csv() {
    let dir = tempfile::tempdir().unwrap();
    let out = cosim(
        dir.path(),
        &[
            "case-a",
            "--stop",
            "3",
            "--set",
            "plant.wrench_disturbance[3]=-1e5",
        ],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{stderr}");
    assert_eq!(files_in(dir.path()), ["case-a-tuned-partial.csv"]);
    let csv = std::fs::read_to_string(dir.path().join("case-a-tuned-partial.csv")).unwrap();
    let rows = csv.lines().count() - 1;
    assert!(
        stderr.contains(&format!("wrote the {rows} rows recorded until then")),
        "{stderr}"
    );
    assert!(rows > 10, "{rows} rows");
}

#[test]
fn a_run_that_fails_before_its_first_step_leaves_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = cosim(dir.path(), &["case-b", "--set", "plant.max_step=1e-9"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{stderr}");
    assert!(stderr.contains("max_step"), "{stderr}");
    assert_eq!(files_in(dir.path()), Vec::<String>::new());
}

/// `--coupling jacobi`: its own file names (a Gauss-Seidel run beside it
/// keeps its own), the coupling named in the summaries, and the one-step lag
/// in the pose: the first two points equal, the later ones not.
#[test]
fn a_jacobi_run_has_its_own_files_and_lags() {
    let dir = tempfile::tempdir().unwrap();
    for extra in [&[][..], &["--coupling", "jacobi"][..]] {
        let mut args = vec!["case-b", "--stop", "0.05", "--csv-every", "1"];
        args.extend_from_slice(extra);
        let out = cosim(dir.path(), &args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    assert_eq!(
        files_in(dir.path()),
        [
            "case-b-tuned-jacobi-summary.json",
            "case-b-tuned-jacobi-summary.txt",
            "case-b-tuned-jacobi.csv",
            "case-b-tuned-summary.json",
            "case-b-tuned-summary.txt",
            "case-b-tuned.csv"
        ]
    );
    let read = |name: &str| std::fs::read_to_string(dir.path().join(name)).unwrap();
    assert!(read("case-b-tuned-jacobi-summary.txt").contains("jacobi coupling"));
    assert!(read("case-b-tuned-jacobi-summary.json").contains("\"coupling\": \"jacobi\""));
    assert!(!read("case-b-tuned-summary.json").contains("coupling"));
    let pose1 = |name: &str| -> Vec<String> {
        read(name)
            .lines()
            .skip(1)
            .map(|l| l.split(',').nth(1).unwrap().to_owned())
            .collect()
    };
    let (gs, jac) = (pose1("case-b-tuned.csv"), pose1("case-b-tuned-jacobi.csv"));
    assert_eq!(gs.len(), 51);
    assert_eq!(gs[..2], jac[..2]);
    assert!(
        gs[2..].iter().zip(&jac[2..]).all(|(a, b)| a != b),
        "{gs:?}\n{jac:?}"
    );
}

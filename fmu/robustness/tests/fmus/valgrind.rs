//! Issues #6 and #17, memory: `scripts/valgrind.sh` on the example driver
//! that `cargo test` builds (no nested cargo): 2 s of the closed loop at
//! 1 ms through both FMUs, FMU state get / set / serialize / deserialize /
//! free cycles and instantiate / reset / free cycles under valgrind
//! memcheck; it fails on any memcheck error and on definitely or indirectly
//! lost bytes (its wall time: fmu/robustness/README.md). Without valgrind the test
//! is skipped with the reason, except under CI (CI=true), where it fails
//! (scripts/setup.sh installs valgrind).

use std::process::Command;

use fmu_robustness::workspace_root;

/// Simulated time of the closed loop under valgrind \[s\].
const SECONDS: &str = "2";

#[test]
fn closed_loop_under_valgrind_has_no_errors_and_no_leak() {
    if Command::new("valgrind").arg("--version").output().is_err() {
        // A failure under CI.
        fmu_packager::missing_prerequisite(
            "valgrind is not installed (apt-get install valgrind; scripts/setup.sh installs it)",
        );
        return;
    }
    let exe = std::env::current_exe().unwrap();
    let driver = exe
        .parent()
        .and_then(|deps| deps.parent())
        .map(|profile| profile.join("examples/valgrind_loop"))
        .unwrap();
    assert!(
        driver.exists(),
        "{} not built (cargo test builds the examples of fmu-robustness)",
        driver.display()
    );
    let out = Command::new(workspace_root().join("scripts/valgrind.sh"))
        .arg("--bin")
        .arg(&driver)
        .arg(SECONDS)
        .output()
        .unwrap();
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    eprintln!("{text}");
    assert!(out.status.success(), "scripts/valgrind.sh failed");
    assert!(text.contains("ERROR SUMMARY: 0 errors"));
    // The driver ran to its end: 2000 steps of the closed loop.
    assert!(
        text.contains("valgrind_loop: 2000 closed-loop steps of 0.001 s"),
        "the driver did not finish"
    );
}

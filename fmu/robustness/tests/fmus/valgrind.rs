//! Issue #6, memory: `scripts/valgrind.sh` on the example driver that
//! `cargo test` builds (no nested cargo); without valgrind a failure under
//! CI, elsewhere marked `SKIPPED` with the reason (scripts/setup.sh installs
//! it).

use std::process::Command;

use fmu_robustness::workspace_root;

#[test]
fn closed_loop_under_valgrind_has_no_errors_and_no_definite_leak() {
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
        .arg("0.3")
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
}

//! The run-time CPU dispatch of the packaged FMUs (fmi2-export's
//! `dispatch.rs`): the portable `binaries/linux64/<id>.so` forwards every
//! call to `<id>.x86-64-v3.so` next to it on a CPU that has x86-64-v3, and
//! says so at `fmi2Instantiate` with loggingOn.
//!
//! The decision is made once per loaded library. Each `Fmu::load` unpacks
//! the archive into a new folder, so its binary is a new library with a
//! decision of its own: the tests below break the sibling of one unpacked
//! copy and see that copy fall back. (`FMI2_EXPORT_CPU_DISPATCH=0` is read
//! once per process too: master/tests/cpu_dispatch.rs runs child processes.)

use std::path::PathBuf;

use fmu_robustness::fmi::traits::FmiImport;
use fmu_robustness::*;

use crate::common::{controller, plant};

/// Whether the x86-64-v3 build cannot be expected to run here; if so, the
/// test is marked skipped (`SKIPPED: <test>: <reason>`). A CPU without
/// x86-64-v3 is the one reason allowed under CI; the dispatch turned off by
/// the environment is a missing prerequisite there (a failure).
fn skipped() -> bool {
    use std::arch::is_x86_feature_detected as has;
    let v2 = has!("sse3") && has!("ssse3") && has!("sse4.1") && has!("sse4.2") && has!("popcnt");
    let v3 = has!("avx") && has!("avx2") && has!("bmi1") && has!("bmi2") && has!("f16c");
    let v3 = v3 && has!("fma") && has!("lzcnt") && has!("movbe") && has!("xsave");
    if !(v2 && v3 && has!("cmpxchg16b")) {
        fmu_packager::mark_skipped("this CPU is not x86-64-v3: the portable build runs");
        return true;
    }
    if std::env::var_os("FMI2_EXPORT_CPU_DISPATCH").is_some_and(|v| v == "0") {
        fmu_packager::missing_prerequisite(
            "FMI2_EXPORT_CPU_DISPATCH=0 in this environment turns the dispatch off (unset it)",
        );
        return true;
    }
    false
}

/// The unpacked portable binary and its x86-64-v3 sibling.
fn binaries(fmu: &Fmu) -> (PathBuf, PathBuf) {
    let dir = fmu.import.archive_path().join("binaries/linux64");
    (
        dir.join(format!("{}.so", fmu.id)),
        dir.join(format!("{}.x86-64-v3.so", fmu.id)),
    )
}

/// The message of an `fmi2Instantiate` with loggingOn that says which
/// build runs; the instance is then stepped once, to show it works.
fn running_message(fmu: &Fmu) -> String {
    let b = fmu.binding();
    let i = RawInstance::ready(fmu, &b);
    assert!(i.do_step(0.0, 1e-3).is_success(), "{:?}", i.messages());
    let messages = i.messages();
    let running: Vec<&String> = messages
        .iter()
        .filter(|m| m.starts_with("running the "))
        .collect();
    assert_eq!(running.len(), 1, "{messages:?}");
    running[0].clone()
}

#[test]
fn both_fmus_run_their_x86_64_v3_build_on_this_cpu() {
    if skipped() {
        return;
    }
    for fmu in Fmu::all() {
        let (_, sibling) = binaries(&fmu);
        assert!(
            sibling.is_file(),
            "{}: the FMU has no {} (packaged with --no-cpu-dispatch?)",
            fmu.id,
            sibling.display()
        );
        assert_eq!(
            running_message(&fmu),
            format!("running the x86-64-v3 build ({})", sibling.display())
        );
    }
}

#[test]
fn without_a_loadable_sibling_the_portable_build_runs() {
    if skipped() {
        return;
    }
    let portable = |fmu: &Fmu| {
        format!(
            "running the portable x86-64 build ({}): ",
            binaries(fmu).0.display()
        )
    };

    let fmu = plant();
    let (_, sibling) = binaries(&fmu);
    assert!(sibling.is_file(), "the FMU has no {}", sibling.display());
    std::fs::remove_file(&sibling).unwrap();
    assert_eq!(
        running_message(&fmu),
        format!("{}no x86-64-v3 build next to this binary", portable(&fmu))
    );

    let fmu = plant();
    let (_, sibling) = binaries(&fmu);
    std::fs::write(&sibling, b"not a shared library").unwrap();
    let message = running_message(&fmu);
    let cannot_load = format!("{}cannot load {}: ", portable(&fmu), sibling.display());
    assert!(message.starts_with(&cannot_load), "{message}");

    // A shared library that is not an FMU: it loads, but lacks the symbols.
    let library = loaded_c_library();
    let fmu = controller();
    let (_, sibling) = binaries(&fmu);
    std::fs::copy(&library, &sibling).unwrap();
    assert_eq!(
        running_message(&fmu),
        format!(
            "{}cannot load {}: no symbol fmi2GetTypesPlatform",
            portable(&fmu),
            sibling.display()
        )
    );
}

/// A shared library that is not an FMU: the C math library this process
/// has loaded (the FMUs link it), else the C library (every Rust program on
/// Linux links it).
fn loaded_c_library() -> PathBuf {
    let maps = std::fs::read_to_string("/proc/self/maps").expect("/proc/self/maps");
    let mapped: Vec<&str> = maps
        .lines()
        .filter_map(|line| line.split_whitespace().nth(5))
        .collect();
    ["/libm.so", "/libc.so"]
        .iter()
        .find_map(|name| mapped.iter().find(|path| path.contains(name)))
        .map(PathBuf::from)
        .expect("neither libm nor libc is in /proc/self/maps")
}

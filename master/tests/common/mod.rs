//! Shared helpers: build the toy C FMUs of `tests/fixtures` and find the real ones.
#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Compile `fixtures/toy_fmu.c` for `which` ("plant" or "controller") and zip it
/// as `<dir>/toy_<which>.fmu`. `None` when no C compiler works, marked
/// skipped (`SKIPPED: <test>: ...`, counted by scripts/test.sh); a failure
/// under CI.
pub fn build_toy(dir: &Path, which: &str) -> Option<PathBuf> {
    let fixtures = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures");
    let ident = format!("toy_{which}");
    let so = dir.join(format!("{ident}.so"));
    let define = format!("-DTOY_{}", which.to_uppercase());
    let out = Command::new("cc")
        .args([
            "-shared",
            "-fPIC",
            "-O2",
            "-fvisibility=hidden",
            &define,
            "-o",
        ])
        .arg(&so)
        .arg(fixtures.join("toy_fmu.c"))
        .arg("-lm")
        .output();
    let failure = match out {
        Ok(o) if o.status.success() => None,
        Ok(o) => Some(format!("cc failed: {}", String::from_utf8_lossy(&o.stderr))),
        Err(e) => Some(format!("no C compiler (cc) to build the toy FMUs: {e}")),
    };
    if let Some(why) = failure {
        // Under CI a missing prerequisite fails the test.
        fmu_packager::missing_prerequisite(&format!(
            "{why} (install a C compiler: apt-get install build-essential, as scripts/setup.sh does)"
        ));
        return None;
    }
    let xml = std::fs::read(fixtures.join(format!("{ident}.xml"))).unwrap();
    let lib = std::fs::read(&so).unwrap();
    let fmu = dir.join(format!("{ident}.fmu"));
    let mut zw = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Stored)
        .unix_permissions(0o755);
    zw.start_file("modelDescription.xml", opts).unwrap();
    zw.write_all(&xml).unwrap();
    zw.start_file(format!("binaries/linux64/{ident}.so"), opts)
        .unwrap();
    zw.write_all(&lib).unwrap();
    zw.finish().unwrap();
    Some(fmu)
}

/// Both toy FMUs in a fresh temporary directory (kept alive by the returned guard).
pub fn toy_pair() -> Option<(tempfile::TempDir, PathBuf, PathBuf)> {
    let dir = tempfile::tempdir().unwrap();
    let plant = build_toy(dir.path(), "plant")?;
    let controller = build_toy(dir.path(), "controller")?;
    Some((dir, plant, controller))
}

/// The real CoGiRo FMUs (plant, controller) under `<workspace>/build/fmus`,
/// required: panics with the command to build them when they are missing,
/// or older than their sources under CI (`fmu_packager::require_built`, the
/// one check of the project; elsewhere a warning). `scripts/setup.sh`, run
/// by `scripts/test.sh`, builds them.
pub fn require_cogiro_fmus() -> (PathBuf, PathBuf) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .canonicalize()
        .expect("the workspace root");
    let dir = root.join("build/fmus");
    let ids = fmu_packager::fmu_ids(&root).unwrap_or_else(|e| panic!("{e}"));
    let built = |id: &str| {
        assert!(
            ids.iter().any(|i| i == id),
            "{id} is not in {}",
            fmu_packager::FMU_LIST
        );
        fmu_packager::require_built(&root, &dir, id).unwrap_or_else(|e| panic!("{e}"))
    };
    (built("cogiro_plant"), built("cogiro_controller"))
}

/// A summary's JSON without its wall-clock fields (`wall_time_s`,
/// `real_time_factor`), for comparing two runs' summaries.
pub fn without_wall_clock(summary_json: &str) -> String {
    summary_json
        .lines()
        .filter(|l| !l.contains("wall_time") && !l.contains("real_time_factor"))
        .collect::<Vec<_>>()
        .join("\n")
}

//! Shared helpers: build the toy C FMUs of `tests/fixtures` and find the real ones.
#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Compile `fixtures/toy_fmu.c` for `which` ("plant" or "controller") and zip it
/// as `<dir>/toy_<which>.fmu`. `None` (with a message) when no C compiler works.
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
    match out {
        Ok(o) if o.status.success() => {}
        Ok(o) => {
            eprintln!("SKIP: cc failed: {}", String::from_utf8_lossy(&o.stderr));
            return None;
        }
        Err(e) => {
            eprintln!("SKIP: no C compiler (cc) to build the toy FMUs: {e}");
            return None;
        }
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

/// The real CoGiRo FMUs under `<workspace>/build/fmus`, if they were built.
pub fn cogiro_fmus() -> Option<(PathBuf, PathBuf)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let plant = root.join("build/fmus/cogiro_plant.fmu");
    let controller = root.join("build/fmus/cogiro_controller.fmu");
    if plant.exists() && controller.exists() {
        Some((plant, controller))
    } else {
        eprintln!(
            "SKIP: {} / {} not built yet (cargo run --release -p fmu-packager -- --out build/fmus cogiro_plant cogiro_controller)",
            plant.display(),
            controller.display()
        );
        None
    }
}

/// Newest modification time of the files under `dir` (recursively).
fn newest_mtime(dir: &Path) -> Option<std::time::SystemTime> {
    let mut newest = None;
    for entry in std::fs::read_dir(dir).ok()?.flatten() {
        let path = entry.path();
        let t = if path.is_dir() {
            newest_mtime(&path)
        } else {
            entry.metadata().ok().and_then(|m| m.modified().ok())
        };
        if let Some(t) = t {
            newest = Some(newest.map_or(t, |n: std::time::SystemTime| n.max(t)));
        }
    }
    newest
}

/// The real CoGiRo FMUs under `<workspace>/build/fmus`, required: panics with
/// the command to build them when they are missing (`scripts/setup.sh`, run by
/// `scripts/test.sh`, builds them). When they are older than their sources
/// (`src/`, `fmu/*/src/` of the crates they are built from) a warning is
/// printed, or, with `COGIRO_REQUIRE_FRESH_FMUS=1`, the test fails.
pub fn require_cogiro_fmus() -> (PathBuf, PathBuf) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let plant = root.join("build/fmus/cogiro_plant.fmu");
    let controller = root.join("build/fmus/cogiro_controller.fmu");
    let build = "cargo run -q --release -p fmu-packager -- --out build/fmus cogiro_plant cogiro_controller (or scripts/setup.sh)";
    for f in [&plant, &controller] {
        assert!(
            f.exists(),
            "{} is missing: these tests run the FMUs, build them first with: {build}",
            f.display()
        );
    }
    let sources = [
        "src",
        "fmu/cogiro_plant/src",
        "fmu/cogiro_controller/src",
        "fmu/cogiro_fmu_common/src",
        "fmu/fmi2-export/src",
    ];
    let newest_source = sources
        .iter()
        .filter_map(|d| newest_mtime(&root.join(d)))
        .max();
    let require_fresh = std::env::var_os("COGIRO_REQUIRE_FRESH_FMUS").is_some_and(|v| v == "1");
    for f in [&plant, &controller] {
        let built = std::fs::metadata(f).and_then(|m| m.modified()).ok();
        if let (Some(src), Some(built)) = (newest_source, built) {
            if src > built {
                let msg = format!(
                    "{} is older than its sources: rebuild it with: {build}",
                    f.display()
                );
                assert!(!require_fresh, "{msg}");
                eprintln!("WARNING: {msg}");
            }
        }
    }
    (plant, controller)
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

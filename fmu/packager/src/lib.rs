//! The project's FMUs as the packager, the tests and the scripts know them:
//! the one list `fmu/fmus.txt` (one crate name = model identifier a line,
//! `#` comments) and the one check that a built `.fmu` is there and not
//! older than what it is built from.
//!
//! Used by the `fmu-packager` binary (`--all`), the robustness suite and the
//! master's tests.

use std::path::{Path, PathBuf};
use std::time::SystemTime;

/// The list of FMUs, relative to the workspace root.
pub const FMU_LIST: &str = "fmu/fmus.txt";

/// How to build every FMU of the list into `build/fmus`.
pub const BUILD_COMMAND: &str =
    "cargo run -q --release -p fmu-packager -- --out build/fmus --all (or scripts/setup.sh)";

/// The model identifiers of a list's text: one a line, `#` starts a
/// comment, blank lines ignored.
pub fn parse_fmu_list(text: &str) -> Vec<String> {
    text.lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .filter(|l| !l.is_empty())
        .map(str::to_owned)
        .collect()
}

/// The model identifiers of `<workspace>/fmu/fmus.txt`, in build order.
pub fn fmu_ids(workspace: &Path) -> Result<Vec<String>, String> {
    let path = workspace.join(FMU_LIST);
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read the FMU list {}: {e}", path.display()))?;
    let ids = parse_fmu_list(&text);
    if ids.is_empty() {
        return Err(format!("{} lists no FMU", path.display()));
    }
    Ok(ids)
}

/// Whether the tests run under CI (`CI` set to anything but empty, `0` or
/// `false`), where a missing or stale FMU is an error, not a warning.
pub fn under_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| !matches!(v.trim(), "" | "0" | "false"))
}

/// The marker a skipped test prints, which `scripts/test.sh` counts.
pub const SKIP_MARKER: &str = "SKIPPED: ";

/// Says that the running test skips (all or part of) its checks, on a line
/// `SKIPPED: <test>: <reason>` written to stderr past the test harness's
/// capture, so that `cargo test` shows it whether the test passes or not.
/// The test is the thread's name, which the harness sets to the test's.
pub fn mark_skipped(reason: &str) {
    use std::io::Write;
    let thread = std::thread::current();
    let test = thread.name().unwrap_or("<unnamed test>");
    // One write, so that the line is not split by another thread's output.
    let line = format!("{SKIP_MARKER}{test}: {reason}\n");
    let _ = std::io::stderr().write_all(line.as_bytes());
}

/// A prerequisite of the running test is missing (`what`, which says how to
/// install it or what to change): a failure under CI ([`under_ci`]), where nothing may skip
/// for want of a tool; elsewhere [`mark_skipped`]. The caller then returns.
#[track_caller]
pub fn missing_prerequisite(what: &str) {
    assert!(
        !under_ci(),
        "{what} (under CI a missing prerequisite fails the test)"
    );
    mark_skipped(what);
}

/// The newest file an FMU is built from and its time: the `src/` folders
/// (and `build.rs`) of its crate `fmu/<id>` and of every crate it depends on
/// by path (followed through their `Cargo.toml` files: `[dependencies]`
/// and `[build-dependencies]`, not dev-dependencies), and its
/// `modelDescription/<id>.xml` and `fmu/<id>/doc`, which go into the
/// archive.
pub fn newest_source(workspace: &Path, id: &str) -> Option<(SystemTime, PathBuf)> {
    let crate_dir = workspace.join("fmu").join(id);
    let mut dirs = Vec::new();
    crate_closure(&crate_dir, &mut dirs);
    let mut roots: Vec<PathBuf> = dirs
        .iter()
        .flat_map(|d| [d.join("src"), d.join("build.rs")])
        .collect();
    roots.push(workspace.join("modelDescription").join(format!("{id}.xml")));
    roots.push(crate_dir.join("doc"));
    let mut newest: Option<(SystemTime, PathBuf)> = None;
    for root in roots {
        newest_file(&root, &mut newest);
    }
    newest
}

/// `dir` and the crates it depends on by path, recursively (canonical paths).
fn crate_closure(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(dir) = dir.canonicalize() else {
        return;
    };
    if out.contains(&dir) {
        return;
    }
    let Ok(manifest) = std::fs::read_to_string(dir.join("Cargo.toml")) else {
        return;
    };
    out.push(dir.clone());
    for dep in path_dependencies(&manifest) {
        let dep = dir.join(dep);
        if dep.join("Cargo.toml").exists() {
            crate_closure(&dep, out);
        }
    }
}

/// The `path = "..."` values of a manifest's `[dependencies]` and
/// `[build-dependencies]` (also `[target.*.…]` and `[dependencies.NAME]`).
fn path_dependencies(manifest: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut in_deps = false;
    for line in manifest.lines() {
        let line = line.split('#').next().unwrap_or("").trim();
        if let Some(section) = line.strip_prefix('[') {
            let section = section.trim_matches(|c| c == '[' || c == ']').trim();
            let last = section
                .split('.')
                .rev()
                .find(|p| p.ends_with("dependencies"));
            in_deps = matches!(last, Some("dependencies" | "build-dependencies"));
            continue;
        }
        if !in_deps {
            continue;
        }
        if let Some(at) = line.find("path") {
            let rest = line[at + 4..].trim_start();
            if let Some(rest) = rest.strip_prefix('=') {
                if let Some(value) = rest.trim_start().strip_prefix('"') {
                    if let Some(end) = value.find('"') {
                        out.push(value[..end].to_owned());
                    }
                }
            }
        }
    }
    out
}

fn newest_file(path: &Path, newest: &mut Option<(SystemTime, PathBuf)>) {
    let Ok(meta) = std::fs::metadata(path) else {
        return;
    };
    if meta.is_dir() {
        let Ok(entries) = std::fs::read_dir(path) else {
            return;
        };
        for e in entries.flatten() {
            newest_file(&e.path(), newest);
        }
    } else if let Ok(t) = meta.modified() {
        if newest.as_ref().is_none_or(|(n, _)| t > *n) {
            *newest = Some((t, path.to_owned()));
        }
    }
}

/// The state of a built `.fmu` against its sources.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Built {
    /// There, and newer than every source.
    Current,
    /// Not there.
    Missing,
    /// Older than `newer`, one of its sources.
    Stale { newer: PathBuf },
}

/// Whether the archive `fmu` of model `id` is there and current.
pub fn check_built(workspace: &Path, fmu: &Path, id: &str) -> Built {
    let Ok(built) = std::fs::metadata(fmu).and_then(|m| m.modified()) else {
        return Built::Missing;
    };
    match newest_source(workspace, id) {
        Some((t, newer)) if t > built => Built::Stale { newer },
        _ => Built::Current,
    }
}

/// `<dir>/<id>.fmu`, for a test that runs it: an error naming the build
/// command when it is missing, or stale under CI ([`under_ci`], or
/// `COGIRO_REQUIRE_FRESH_FMUS=1`); a stale one elsewhere is a warning on
/// stderr.
pub fn require_built(workspace: &Path, dir: &Path, id: &str) -> Result<PathBuf, String> {
    let fmu = dir.join(format!("{id}.fmu"));
    match check_built(workspace, &fmu, id) {
        Built::Current => Ok(fmu),
        Built::Missing => Err(format!(
            "{} is missing: the tests run it; build it with: {BUILD_COMMAND}",
            fmu.display()
        )),
        Built::Stale { newer } => {
            let msg = format!(
                "{} is older than its source {}: rebuild it with: {BUILD_COMMAND}",
                fmu.display(),
                newer.display()
            );
            let strict = under_ci()
                || std::env::var_os("COGIRO_REQUIRE_FRESH_FMUS").is_some_and(|v| v == "1");
            if strict {
                return Err(msg);
            }
            eprintln!("WARNING: {msg}");
            Ok(fmu)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn list_comments_and_blank_lines() {
        let text = "# the FMUs\n\ncogiro_plant\n  cogiro_controller  # the law\n#x\n";
        assert_eq!(parse_fmu_list(text), ["cogiro_plant", "cogiro_controller"]);
    }

    #[test]
    fn path_dependencies_of_a_manifest() {
        let manifest = r#"
[package]
name = "x"
[lib]
path = "src/lib.rs"
[dependencies]
core = { path = "../..", version = "0.1" }
serde.workspace = true
[dependencies.common]
path = "../common"
[dev-dependencies]
helper = { path = "../helper" }
[build-dependencies]
gen = { path = "../gen" } # a comment
[target.'cfg(unix)'.dependencies]
unixy = { path = "../unixy" }
"#;
        assert_eq!(
            path_dependencies(manifest),
            ["../..", "../common", "../gen", "../unixy"]
        );
    }

    #[test]
    fn the_workspace_list_names_crates() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        for id in fmu_ids(&root).unwrap() {
            assert!(
                root.join("fmu").join(&id).join("Cargo.toml").exists(),
                "{id} of {FMU_LIST} is not a crate under fmu/"
            );
        }
    }

    #[test]
    fn staleness_follows_path_dependencies() {
        let dir = tempfile_dir();
        let w = dir.as_path();
        for (d, manifest) in [
            ("fmu/m", "[dependencies]\nbase = { path = \"../base\" }\n"),
            ("fmu/base", "[dependencies]\n"),
        ] {
            std::fs::create_dir_all(w.join(d).join("src")).unwrap();
            std::fs::write(w.join(d).join("Cargo.toml"), manifest).unwrap();
        }
        let at = |path: &Path, secs: u64| {
            let t = SystemTime::UNIX_EPOCH + std::time::Duration::from_secs(secs);
            let f = std::fs::File::create(path).unwrap();
            f.set_modified(t).unwrap();
        };
        at(&w.join("fmu/m/src/lib.rs"), 1_000);
        at(&w.join("fmu/base/src/lib.rs"), 1_000);
        let fmu = w.join("m.fmu");
        assert_eq!(check_built(w, &fmu, "m"), Built::Missing);
        at(&fmu, 2_000);
        assert_eq!(check_built(w, &fmu, "m"), Built::Current);
        let base = w.join("fmu/base/src/lib.rs");
        at(&base, 3_000);
        let newer = base.canonicalize().unwrap();
        assert_eq!(check_built(w, &fmu, "m"), Built::Stale { newer });
        std::fs::remove_dir_all(w).unwrap();
    }

    fn tempfile_dir() -> PathBuf {
        let d = std::env::temp_dir().join(format!("fmu-list-test-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }
}

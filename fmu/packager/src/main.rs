//! `fmu-packager`: builds FMU cdylibs and zips them into `.fmu` archives.
//!
//! ```text
//! fmu-packager [--out DIR] [--no-build] [--workspace DIR] [--target-dir DIR]
//!              [--target-cpu CPU | --no-cpu-dispatch] [--lib PATH] [--lib-v3 PATH]
//!              [--xml PATH] [--doc PATH] (MODEL_IDENTIFIER... | --all)
//! ```
//! `--all` packages every FMU of `<workspace>/fmu/fmus.txt`, in its order.
//! For each identifier `<id>`: `cargo build --profile fmu -p <id>` (unless
//! `--no-build`; the workspace's `fmu` profile is release with fat LTO), then
//! `<out>/<id>.fmu` with
//! - `modelDescription.xml` from `<workspace>/modelDescription/<id>.xml`
//!   (or `--xml`), whose `CoSimulation/@modelIdentifier` must be `<id>`,
//! - `binaries/linux64/<id>.so` from `<target>/fmu/lib<id>.so` (or `--lib`),
//!   portable x86-64: the binary FMI importers load,
//! - `binaries/linux64/<id>.x86-64-v3.so`, the same model built with
//!   `-C target-cpu=x86-64-v3` (AVX2, FMA, BMI; Intel since 2013, AMD since
//!   2015) in `<target>/cpu-x86-64-v3`, from
//!   `<target>/cpu-x86-64-v3/fmu/lib<id>.so` (or `--lib-v3`). The portable
//!   binary forwards every call to it where the CPU has those features (the
//!   run-time dispatch of fmi2-export; same results bit for bit). Built by
//!   default on x86-64 Linux; `--no-cpu-dispatch` leaves it out,
//! - `documentation/index.html` from `<workspace>/fmu/<id>/doc/index.html`
//!   (or `--doc`) if it exists, else a page generated from the model description.
//!
//! `--no-build` takes both binaries from the target directories (an error if
//! one is missing). `--lib PATH` packages a given portable binary and no
//! x86-64-v3 sibling, unless `--lib-v3 PATH` gives that too; `--lib-v3`
//! alone takes the sibling from PATH and builds (or, with `--no-build`,
//! takes) the portable binary as usual.
//!
//! `--target-cpu CPU` builds one binary for a CPU level (`-C
//! target-cpu=CPU`) in `<target>/cpu-CPU`, so that the portable build is
//! kept, and packages no sibling. Such an FMU runs only on CPUs of that
//! level (it refuses to instantiate elsewhere, best effort).
//!
//! `--lib/--lib-v3/--xml/--doc` take a single identifier. Exit status 1 on
//! any error.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use quick_xml::escape::escape;
use quick_xml::events::Event;
use quick_xml::Reader;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

const USAGE: &str =
    "usage: fmu-packager [--out DIR] [--no-build] [--workspace DIR] [--target-dir DIR] \
[--target-cpu CPU | --no-cpu-dispatch] [--lib PATH] [--lib-v3 PATH] [--xml PATH] [--doc PATH] \
(MODEL_IDENTIFIER... | --all)";

// The CPU level of the sibling binary the portable one dispatches to (its
// `-C target-cpu`) and its file name: from fmi2-export's dispatch, which
// looks for that name.
use fmi2_export::dispatch::{sibling_file_name, SIBLING_CPU};

/// Whether the FMU gets the x86-64-v3 sibling by default: where the
/// packager builds x86-64 Linux binaries (it builds for its own host).
const DISPATCH_BY_DEFAULT: bool = cfg!(all(target_os = "linux", target_arch = "x86_64"));

#[derive(Debug, Default)]
struct Args {
    out: Option<PathBuf>,
    no_build: bool,
    workspace: Option<PathBuf>,
    target_dir: Option<PathBuf>,
    target_cpu: Option<String>,
    no_cpu_dispatch: bool,
    lib: Option<PathBuf>,
    lib_v3: Option<PathBuf>,
    xml: Option<PathBuf>,
    doc: Option<PathBuf>,
    /// `--all`: the identifiers of fmu/fmus.txt.
    all: bool,
    ids: Vec<String>,
}

fn parse_args(mut it: impl Iterator<Item = String>) -> Result<Args, String> {
    let mut a = Args::default();
    while let Some(arg) = it.next() {
        let mut value = |name: &str| {
            it.next()
                .map(PathBuf::from)
                .ok_or_else(|| format!("{name} needs a value"))
        };
        match arg.as_str() {
            "--out" => a.out = Some(value("--out")?),
            "--workspace" => a.workspace = Some(value("--workspace")?),
            "--target-dir" => a.target_dir = Some(value("--target-dir")?),
            "--target-cpu" => {
                let cpu = value("--target-cpu")?.to_string_lossy().into_owned();
                let plain = !cpu.is_empty()
                    && cpu
                        .chars()
                        .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_');
                if !plain {
                    return Err(format!("--target-cpu '{cpu}' is not a CPU name"));
                }
                a.target_cpu = Some(cpu);
            }
            "--lib" => a.lib = Some(value("--lib")?),
            "--lib-v3" => a.lib_v3 = Some(value("--lib-v3")?),
            "--no-cpu-dispatch" => a.no_cpu_dispatch = true,
            "--xml" => a.xml = Some(value("--xml")?),
            "--doc" => a.doc = Some(value("--doc")?),
            "--no-build" => a.no_build = true,
            "--all" => a.all = true,
            "-h" | "--help" => return Err(USAGE.to_owned()),
            s if s.starts_with('-') => return Err(format!("unknown option {s}\n{USAGE}")),
            s => a.ids.push(s.to_owned()),
        }
    }
    if a.all {
        if !a.ids.is_empty() {
            return Err("--all or model identifiers, not both".to_owned());
        }
        a.ids = fmu_packager::fmu_ids(&workspace_root(&a))?;
    }
    if a.ids.is_empty() {
        return Err(format!("no model identifier given (or --all)\n{USAGE}"));
    }
    if a.ids.len() > 1
        && (a.lib.is_some() || a.lib_v3.is_some() || a.xml.is_some() || a.doc.is_some())
    {
        return Err("--lib, --lib-v3, --xml and --doc take a single model identifier".to_owned());
    }
    if a.lib_v3.is_some() && (a.target_cpu.is_some() || a.no_cpu_dispatch) {
        return Err(
            "--lib-v3 gives the x86-64-v3 sibling: not with --target-cpu or \
                    --no-cpu-dispatch"
                .to_owned(),
        );
    }
    for id in &a.ids {
        let c_ident = id
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !c_ident {
            return Err(format!("model identifier '{id}' is not a C identifier"));
        }
    }
    Ok(a)
}

/// The workspace root: `--workspace`, else two levels above this crate.
fn workspace_root(a: &Args) -> PathBuf {
    let root = a
        .workspace
        .clone()
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../.."));
    root.canonicalize().unwrap_or(root)
}

fn build(workspace: &Path, target: &Path, cpu: Option<&str>, id: &str) -> Result<(), String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut command = Command::new(&cargo);
    command
        .args(["build", "--profile", "fmu", "-p", id])
        .current_dir(workspace)
        .env("CARGO_TARGET_DIR", target);
    if let Some(cpu) = cpu {
        eprintln!("fmu-packager: cargo build --profile fmu -p {id} (-C target-cpu={cpu})");
        // Added to the caller's RUSTFLAGS; CARGO_ENCODED_RUSTFLAGS would
        // take precedence over them.
        let mut flags = std::env::var("RUSTFLAGS").unwrap_or_default();
        flags.push_str(&format!(" -C target-cpu={cpu}"));
        command
            .env_remove("CARGO_ENCODED_RUSTFLAGS")
            .env("RUSTFLAGS", flags.trim_start());
    } else {
        eprintln!("fmu-packager: cargo build --profile fmu -p {id}");
    }
    let status = command
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "cargo build --profile fmu -p {id} failed ({status})"
        ))
    }
}

fn read(path: &Path, what: &str) -> Result<Vec<u8>, String> {
    fs::read(path).map_err(|e| format!("{what} {}: {e}", path.display()))
}

/// The facts of a model description the packager needs.
#[derive(Debug, Default)]
struct Described {
    model_name: String,
    description: String,
    guid: String,
    model_identifier: Option<String>,
    /// (name, causality, variability, unit, description)
    variables: Vec<[String; 5]>,
}

fn describe(xml: &str) -> Result<Described, String> {
    let mut d = Described::default();
    let mut reader = Reader::from_str(xml);
    let mut seen_root = false;
    let mut current: Option<[String; 5]> = None;
    loop {
        let event = reader
            .read_event()
            .map_err(|e| format!("invalid XML: {e}"))?;
        match event {
            Event::Start(ref e) | Event::Empty(ref e) => {
                let mut attrs = std::collections::HashMap::new();
                for a in e.attributes() {
                    let a = a.map_err(|e| format!("invalid XML attribute: {e}"))?;
                    let v = a
                        .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                        .map_err(|e| format!("invalid XML attribute value: {e}"))?;
                    attrs.insert(a.key.0.to_owned(), v.into_owned());
                }
                let get = |k: &str| attrs.get(k).cloned().unwrap_or_default();
                match e.name().0 {
                    "fmiModelDescription" => {
                        seen_root = true;
                        if attrs.get("fmiVersion").map(String::as_str) != Some("2.0") {
                            return Err("fmiModelDescription/@fmiVersion is not 2.0".to_owned());
                        }
                        d.model_name = get("modelName");
                        d.description = get("description");
                        d.guid = get("guid");
                    }
                    "CoSimulation" => d.model_identifier = attrs.get("modelIdentifier").cloned(),
                    "ScalarVariable" => {
                        if let Some(v) = current.take() {
                            d.variables.push(v);
                        }
                        current = Some([
                            get("name"),
                            get("causality"),
                            get("variability"),
                            String::new(),
                            get("description"),
                        ]);
                    }
                    "Real" | "Integer" | "Boolean" | "String" | "Enumeration" => {
                        if let Some(v) = current.as_mut() {
                            v[3] = get("unit");
                        }
                    }
                    _ => {}
                }
            }
            Event::End(ref e) if e.name().0 == "ScalarVariable" => {
                if let Some(v) = current.take() {
                    d.variables.push(v);
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if !seen_root {
        return Err("no fmiModelDescription element".to_owned());
    }
    Ok(d)
}

fn generated_doc(d: &Described) -> String {
    let mut rows = String::new();
    for v in &d.variables {
        rows.push_str("<tr>");
        for cell in v {
            rows.push_str(&format!("<td>{}</td>", escape(cell.as_str())));
        }
        rows.push_str("</tr>\n");
    }
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name}</title></head>\n<body>\n\
         <h1>{name}</h1>\n<p>{desc}</p>\n<p>GUID: <code>{guid}</code></p>\n\
         <table border=\"1\">\n<tr><th>name</th><th>causality</th><th>variability</th><th>unit</th><th>description</th></tr>\n\
         {rows}</table>\n</body></html>\n",
        name = escape(d.model_name.as_str()),
        desc = escape(d.description.as_str()),
        guid = escape(d.guid.as_str()),
    )
}

/// The contents of one `.fmu`.
struct FmuFiles<'a> {
    xml: &'a [u8],
    /// The portable binary, `binaries/linux64/<id>.so`.
    so: &'a [u8],
    /// The x86-64-v3 sibling, `binaries/linux64/<id>.x86-64-v3.so`.
    sibling: Option<&'a [u8]>,
    doc: &'a [u8],
}

fn write_fmu(path: &Path, id: &str, files: &FmuFiles) -> Result<(), String> {
    let tmp = path.with_extension("fmu.tmp");
    let file =
        fs::File::create(&tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
    let mut zip = ZipWriter::new(file);
    // The binaries are stored, not deflated: an importer unzips the FMU at
    // every load, and inflating the two binaries cost more than the rest of
    // loading (68 M instructions, about 10 ms of a 20-30 ms load), for
    // files 2.3 times smaller. The text files are deflated.
    let (text, binary) = (
        SimpleFileOptions::default().compression_method(CompressionMethod::Deflated),
        SimpleFileOptions::default().compression_method(CompressionMethod::Stored),
    );
    let mut entries: Vec<(String, &[u8], SimpleFileOptions)> = vec![
        (
            "modelDescription.xml".to_owned(),
            files.xml,
            text.unix_permissions(0o644),
        ),
        (
            format!("binaries/linux64/{id}.so"),
            files.so,
            binary.unix_permissions(0o755),
        ),
    ];
    if let Some(sibling) = files.sibling {
        entries.push((
            format!("binaries/linux64/{}", sibling_file_name(id)),
            sibling,
            binary.unix_permissions(0o755),
        ));
    }
    entries.push((
        "documentation/index.html".to_owned(),
        files.doc,
        text.unix_permissions(0o644),
    ));
    for (name, data, opts) in entries {
        zip.start_file(name.as_str(), opts)
            .and_then(|()| zip.write_all(data).map_err(Into::into))
            .map_err(|e| format!("cannot write {name} into {}: {e}", tmp.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("cannot finish {}: {e}", tmp.display()))?;
    fs::rename(&tmp, path)
        .map_err(|e| format!("cannot move {} to {}: {e}", tmp.display(), path.display()))
}

/// A shared library's bytes, checked to be ELF; `hint` says how to get it.
fn read_library(path: &Path, hint: &str) -> Result<Vec<u8>, String> {
    let so = read(path, "shared library").map_err(|e| format!("{e}\n  ({hint})"))?;
    if !so.starts_with(b"\x7fELF") {
        return Err(format!("{} is not an ELF shared library", path.display()));
    }
    Ok(so)
}

fn package(a: &Args, workspace: &Path, out: &Path, id: &str) -> Result<PathBuf, String> {
    let base_target = a
        .target_dir
        .clone()
        .or_else(|| std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from))
        .unwrap_or_else(|| workspace.join("target"));
    let target = match &a.target_cpu {
        Some(cpu) => base_target.join(format!("cpu-{cpu}")),
        None => base_target.clone(),
    };
    // The x86-64-v3 sibling: given (--lib-v3), or built next to a portable
    // build, or none (--target-cpu, --no-cpu-dispatch, --lib alone, or a
    // host other than x86-64 Linux).
    let sibling_target = base_target.join(format!("cpu-{SIBLING_CPU}"));
    let build_sibling = a.lib_v3.is_none()
        && a.lib.is_none()
        && a.target_cpu.is_none()
        && !a.no_cpu_dispatch
        && DISPATCH_BY_DEFAULT;
    if !a.no_build && a.lib.is_none() {
        build(workspace, &target, a.target_cpu.as_deref(), id)?;
    }
    if !a.no_build && build_sibling {
        build(workspace, &sibling_target, Some(SIBLING_CPU), id)?;
    }
    let lib = a
        .lib
        .clone()
        .unwrap_or_else(|| target.join("fmu").join(format!("lib{id}.so")));
    let sibling_lib = a
        .lib_v3
        .clone()
        .or_else(|| build_sibling.then(|| sibling_target.join("fmu").join(format!("lib{id}.so"))));
    let xml_path = a
        .xml
        .clone()
        .unwrap_or_else(|| workspace.join("modelDescription").join(format!("{id}.xml")));
    let so = read_library(
        &lib,
        &format!("build it with `cargo build --profile fmu -p {id}` or pass --lib"),
    )?;
    let sibling = match &sibling_lib {
        Some(path) => Some(read_library(
            path,
            &format!(
                "build it with `fmu-packager --target-cpu {SIBLING_CPU} {id}`, pass --lib-v3, \
                 or leave it out with --no-cpu-dispatch"
            ),
        )?),
        None => None,
    };
    let xml = read(&xml_path, "model description")?;
    let text = std::str::from_utf8(&xml)
        .map_err(|e| format!("{} is not UTF-8: {e}", xml_path.display()))?;
    let d = describe(text).map_err(|e| format!("{}: {e}", xml_path.display()))?;
    match d.model_identifier.as_deref() {
        Some(m) if m == id => {}
        Some(m) => {
            return Err(format!(
                "{}: CoSimulation/@modelIdentifier is '{m}', not '{id}'",
                xml_path.display()
            ))
        }
        None => return Err(format!("{}: no CoSimulation element", xml_path.display())),
    }
    let doc_path = a.doc.clone().unwrap_or_else(|| {
        workspace
            .join("fmu")
            .join(id)
            .join("doc")
            .join("index.html")
    });
    let doc = if doc_path.exists() {
        read(&doc_path, "documentation")?
    } else {
        generated_doc(&d).into_bytes()
    };
    fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let path = out.join(format!("{id}.fmu"));
    let files = FmuFiles {
        xml: &xml,
        so: &so,
        sibling: sibling.as_deref(),
        doc: &doc,
    };
    write_fmu(&path, id, &files)?;
    Ok(path)
}

fn run() -> Result<(), String> {
    let a = parse_args(std::env::args().skip(1))?;
    let workspace = workspace_root(&a);
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| workspace.join("build").join("fmus"));
    for id in &a.ids {
        let path = package(&a, &workspace, &out, id).map_err(|e| format!("{id}: {e}"))?;
        println!("{}", path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-packager: error: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M &amp; N" guid="{g}" description="d">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <ScalarVariable name="x" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="b" causality="parameter" variability="fixed"><Boolean start="true"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    fn args(s: &[&str]) -> Result<Args, String> {
        parse_args(s.iter().map(|x| x.to_string()))
    }

    #[test]
    fn parses_arguments() {
        let a = args(&["--out", "o", "--no-build", "a", "b"]).unwrap();
        assert_eq!(a.ids, ["a", "b"]);
        assert!(a.no_build);
        assert_eq!(a.out, Some(PathBuf::from("o")));
        assert!(args(&[]).is_err());
        assert!(args(&["--bogus", "a"])
            .unwrap_err()
            .contains("unknown option"));
        assert!(args(&["--lib", "x.so", "a", "b"]).is_err());
        assert!(args(&["lib-with-dash"])
            .unwrap_err()
            .contains("not a C identifier"));
        assert!(args(&["--out"]).unwrap_err().contains("needs a value"));
        let all = args(&["--all"]).unwrap();
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        assert_eq!(all.ids, fmu_packager::fmu_ids(&root).unwrap());
        assert!(all.ids.iter().any(|id| id == "cogiro_plant"));
        assert!(args(&["--all", "a"]).unwrap_err().contains("not both"));
        let a = args(&["--target-cpu", "x86-64-v3", "a"]).unwrap();
        assert_eq!(a.target_cpu.as_deref(), Some("x86-64-v3"));
        assert!(args(&["--target-cpu", "x86-64 -C opt-level=0", "a"])
            .unwrap_err()
            .contains("not a CPU name"));
        let a = args(&["--no-cpu-dispatch", "a"]).unwrap();
        assert!(a.no_cpu_dispatch && a.lib_v3.is_none());
        let a = args(&["--lib", "p.so", "--lib-v3", "v3.so", "a"]).unwrap();
        assert_eq!(a.lib_v3, Some(PathBuf::from("v3.so")));
        assert!(args(&["--lib-v3", "v3.so", "a", "b"])
            .unwrap_err()
            .contains("single model identifier"));
        for conflict in [["--no-cpu-dispatch", ""], ["--target-cpu", "x86-64-v3"]] {
            let mut given = vec!["--lib-v3", "v3.so"];
            given.extend(conflict.iter().filter(|s| !s.is_empty()));
            given.push("a");
            assert!(args(&given).unwrap_err().contains("not with"), "{given:?}");
        }
    }

    #[test]
    fn reads_the_model_description() {
        let d = describe(XML).unwrap();
        assert_eq!(d.model_name, "M & N");
        assert_eq!(d.model_identifier.as_deref(), Some("m"));
        assert_eq!(d.variables.len(), 2);
        assert_eq!(d.variables[0][3], "m");
        let html = generated_doc(&d);
        assert!(html.contains("<h1>M &amp; N</h1>"));
        assert!(describe("<a/>").is_err());
    }

    /// The sorted entry names of a written FMU (its binaries must be
    /// executable and stored, the text files deflated).
    fn entries(path: &Path) -> Vec<String> {
        let mut z = zip::ZipArchive::new(fs::File::open(path).unwrap()).unwrap();
        let mut names: Vec<String> = z.file_names().map(str::to_owned).collect();
        names.sort();
        for name in &names {
            let entry = z.by_name(name).unwrap();
            if name.ends_with(".so") {
                assert_eq!(entry.unix_mode().map(|m| m & 0o777), Some(0o755), "{name}");
                assert_eq!(entry.compression(), CompressionMethod::Stored, "{name}");
            } else {
                assert_eq!(entry.compression(), CompressionMethod::Deflated, "{name}");
            }
        }
        names
    }

    /// A workspace with the model description of `m` and, where asked, its
    /// portable and x86-64-v3 binaries in the target directories.
    fn workspace(name: &str, portable: bool, sibling: bool) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("fmu-packager-test-{name}-{}", std::process::id()));
        let ws = dir.join("ws");
        fs::create_dir_all(ws.join("modelDescription")).unwrap();
        fs::write(ws.join("modelDescription/m.xml"), XML).unwrap();
        fs::create_dir_all(ws.join("target/fmu")).unwrap();
        fs::create_dir_all(ws.join("target/cpu-x86-64-v3/fmu")).unwrap();
        if portable {
            fs::write(ws.join("target/fmu/libm.so"), b"\x7fELF portable").unwrap();
        }
        if sibling {
            fs::write(ws.join("target/cpu-x86-64-v3/fmu/libm.so"), b"\x7fELF v3").unwrap();
        }
        dir
    }

    fn no_build(ws: &Path) -> Args {
        Args {
            no_build: true,
            workspace: Some(ws.to_owned()),
            ..Args::default()
        }
    }

    const PORTABLE_ONLY: [&str; 3] = [
        "binaries/linux64/m.so",
        "documentation/index.html",
        "modelDescription.xml",
    ];
    const WITH_SIBLING: [&str; 4] = [
        "binaries/linux64/m.so",
        "binaries/linux64/m.x86-64-v3.so",
        "documentation/index.html",
        "modelDescription.xml",
    ];

    #[test]
    fn packages_and_reports_missing_files() {
        let dir = workspace("missing", false, true);
        let ws = dir.join("ws");
        let a = Args {
            no_cpu_dispatch: true,
            ..no_build(&ws)
        };
        let out = dir.join("out");
        let e = package(&a, &ws, &out, "m").unwrap_err();
        assert!(e.contains("shared library") && e.contains("libm.so"), "{e}");
        fs::write(ws.join("target/fmu/libm.so"), b"not ELF").unwrap();
        let e = package(&a, &ws, &out, "m").unwrap_err();
        assert!(e.contains("is not an ELF shared library"), "{e}");
        fs::write(ws.join("target/fmu/libm.so"), b"\x7fELF fake").unwrap();
        fs::remove_file(ws.join("modelDescription/m.xml")).unwrap();
        let e = package(&a, &ws, &out, "m").unwrap_err();
        assert!(
            e.contains("model description") && e.contains("m.xml"),
            "{e}"
        );
        fs::write(
            ws.join("modelDescription/m.xml"),
            XML.replace("\"m\"", "\"other\""),
        )
        .unwrap();
        assert!(package(&a, &ws, &out, "m")
            .unwrap_err()
            .contains("is 'other', not 'm'"));
        fs::write(ws.join("modelDescription/m.xml"), XML).unwrap();
        let path = package(&a, &ws, &out, "m").unwrap();
        assert_eq!(entries(&path), PORTABLE_ONLY);
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn packages_the_x86_64_v3_sibling_by_default() {
        let dir = workspace("sibling", true, true);
        let ws = dir.join("ws");
        let out = dir.join("out");
        let path = package(&no_build(&ws), &ws, &out, "m").unwrap();
        let mut z = zip::ZipArchive::new(fs::File::open(&path).unwrap()).unwrap();
        if !DISPATCH_BY_DEFAULT {
            assert_eq!(entries(&path), PORTABLE_ONLY);
            return fs::remove_dir_all(&dir).unwrap();
        }
        assert_eq!(entries(&path), WITH_SIBLING);
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(
            &mut z.by_name("binaries/linux64/m.x86-64-v3.so").unwrap(),
            &mut bytes,
        )
        .unwrap();
        assert_eq!(
            bytes, b"\x7fELF v3",
            "the sibling comes from target/cpu-x86-64-v3"
        );

        // --no-cpu-dispatch and --target-cpu: one binary.
        let one = Args {
            no_cpu_dispatch: true,
            ..no_build(&ws)
        };
        assert_eq!(
            entries(&package(&one, &ws, &out, "m").unwrap()),
            PORTABLE_ONLY
        );
        let v3 = Args {
            target_cpu: Some("x86-64-v3".to_owned()),
            ..no_build(&ws)
        };
        assert_eq!(
            entries(&package(&v3, &ws, &out, "m").unwrap()),
            PORTABLE_ONLY
        );

        // --lib alone: no sibling; with --lib-v3: that one.
        fs::write(dir.join("given.so"), b"\x7fELF given").unwrap();
        fs::write(dir.join("given-v3.so"), b"\x7fELF given v3").unwrap();
        let lib = Args {
            lib: Some(dir.join("given.so")),
            ..no_build(&ws)
        };
        assert_eq!(
            entries(&package(&lib, &ws, &out, "m").unwrap()),
            PORTABLE_ONLY
        );
        let both = Args {
            lib_v3: Some(dir.join("given-v3.so")),
            ..lib
        };
        assert_eq!(
            entries(&package(&both, &ws, &out, "m").unwrap()),
            WITH_SIBLING
        );

        // --no-build without the sibling: an error that says how to get it.
        fs::remove_file(ws.join("target/cpu-x86-64-v3/fmu/libm.so")).unwrap();
        let e = package(&no_build(&ws), &ws, &out, "m").unwrap_err();
        assert!(
            e.contains("cpu-x86-64-v3/fmu/libm.so") && e.contains("--no-cpu-dispatch"),
            "{e}"
        );
        fs::remove_dir_all(&dir).unwrap();
    }
}

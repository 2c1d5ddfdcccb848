//! `fmu-packager`: builds FMU cdylibs and zips them into `.fmu` archives.
//!
//! ```text
//! fmu-packager [--out DIR] [--no-build] [--workspace DIR] [--target-dir DIR]
//!              [--target-cpu CPU] [--lib PATH] [--xml PATH] [--doc PATH]
//!              MODEL_IDENTIFIER...
//! ```
//! For each identifier `<id>`: `cargo build --profile fmu -p <id>` (unless
//! `--no-build`; the workspace's `fmu` profile is release with fat LTO), then
//! `<out>/<id>.fmu` with
//! - `modelDescription.xml` from `<workspace>/modelDescription/<id>.xml`
//!   (or `--xml`), whose `CoSimulation/@modelIdentifier` must be `<id>`,
//! - `binaries/linux64/<id>.so` from `<target>/fmu/lib<id>.so` (or `--lib`),
//! - `documentation/index.html` from `<workspace>/fmu/<id>/doc/index.html`
//!   (or `--doc`) if it exists, else a page generated from the model description.
//!
//! `--target-cpu CPU` builds for a CPU level (`-C target-cpu=CPU`, e.g.
//! `x86-64-v3`: AVX2, FMA, BMI; Intel since 2013, AMD since 2015) in
//! `<target>/cpu-CPU`, so that the portable build is kept. Such an FMU runs
//! only on CPUs of that level (it refuses to instantiate elsewhere, best
//! effort); the default is portable x86-64.
//!
//! `--lib/--xml/--doc` take a single identifier. Exit status 1 on any error.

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
[--target-cpu CPU] [--lib PATH] [--xml PATH] [--doc PATH] MODEL_IDENTIFIER...";

#[derive(Debug, Default)]
struct Args {
    out: Option<PathBuf>,
    no_build: bool,
    workspace: Option<PathBuf>,
    target_dir: Option<PathBuf>,
    target_cpu: Option<String>,
    lib: Option<PathBuf>,
    xml: Option<PathBuf>,
    doc: Option<PathBuf>,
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
            "--xml" => a.xml = Some(value("--xml")?),
            "--doc" => a.doc = Some(value("--doc")?),
            "--no-build" => a.no_build = true,
            "-h" | "--help" => return Err(USAGE.to_owned()),
            s if s.starts_with('-') => return Err(format!("unknown option {s}\n{USAGE}")),
            s => a.ids.push(s.to_owned()),
        }
    }
    if a.ids.is_empty() {
        return Err(format!("no model identifier given\n{USAGE}"));
    }
    if a.ids.len() > 1 && (a.lib.is_some() || a.xml.is_some() || a.doc.is_some()) {
        return Err("--lib, --xml and --doc take a single model identifier".to_owned());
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

fn write_fmu(path: &Path, xml: &[u8], so: &[u8], id: &str, doc: &[u8]) -> Result<(), String> {
    let tmp = path.with_extension("fmu.tmp");
    let file =
        fs::File::create(&tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
    let mut zip = ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(CompressionMethod::Deflated);
    let entries: [(String, &[u8], u32); 3] = [
        ("modelDescription.xml".to_owned(), xml, 0o644),
        (format!("binaries/linux64/{id}.so"), so, 0o755),
        ("documentation/index.html".to_owned(), doc, 0o644),
    ];
    for (name, data, mode) in entries {
        zip.start_file(name.as_str(), opts.unix_permissions(mode))
            .and_then(|()| zip.write_all(data).map_err(Into::into))
            .map_err(|e| format!("cannot write {name} into {}: {e}", tmp.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("cannot finish {}: {e}", tmp.display()))?;
    fs::rename(&tmp, path)
        .map_err(|e| format!("cannot move {} to {}: {e}", tmp.display(), path.display()))
}

fn package(a: &Args, workspace: &Path, out: &Path, id: &str) -> Result<PathBuf, String> {
    let mut target = a
        .target_dir
        .clone()
        .or_else(|| std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from))
        .unwrap_or_else(|| workspace.join("target"));
    if let Some(cpu) = &a.target_cpu {
        target = target.join(format!("cpu-{cpu}"));
    }
    if !a.no_build && a.lib.is_none() {
        build(workspace, &target, a.target_cpu.as_deref(), id)?;
    }
    let lib = a
        .lib
        .clone()
        .unwrap_or_else(|| target.join("fmu").join(format!("lib{id}.so")));
    let xml_path = a
        .xml
        .clone()
        .unwrap_or_else(|| workspace.join("modelDescription").join(format!("{id}.xml")));
    let so = read(&lib, "shared library").map_err(|e| {
        format!("{e}\n  (build it with `cargo build --profile fmu -p {id}` or pass --lib)")
    })?;
    if !so.starts_with(b"\x7fELF") {
        return Err(format!("{} is not an ELF shared library", lib.display()));
    }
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
    write_fmu(&path, &xml, &so, id, &doc)?;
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
        let a = args(&["--target-cpu", "x86-64-v3", "a"]).unwrap();
        assert_eq!(a.target_cpu.as_deref(), Some("x86-64-v3"));
        assert!(args(&["--target-cpu", "x86-64 -C opt-level=0", "a"])
            .unwrap_err()
            .contains("not a CPU name"));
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

    #[test]
    fn packages_and_reports_missing_files() {
        let dir = std::env::temp_dir().join(format!("fmu-packager-test-{}", std::process::id()));
        let ws = dir.join("ws");
        fs::create_dir_all(ws.join("modelDescription")).unwrap();
        fs::create_dir_all(ws.join("target/fmu")).unwrap();
        let a = Args {
            no_build: true,
            workspace: Some(ws.clone()),
            ..Args::default()
        };
        let out = dir.join("out");
        let e = package(&a, &ws, &out, "m").unwrap_err();
        assert!(e.contains("shared library") && e.contains("libm.so"), "{e}");
        fs::write(ws.join("target/fmu/libm.so"), b"\x7fELF fake").unwrap();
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
        let mut z = zip::ZipArchive::new(fs::File::open(&path).unwrap()).unwrap();
        let mut names: Vec<String> = z.file_names().map(str::to_owned).collect();
        names.sort();
        assert_eq!(
            names,
            [
                "binaries/linux64/m.so",
                "documentation/index.html",
                "modelDescription.xml"
            ]
        );
        let so = z.by_name("binaries/linux64/m.so").unwrap();
        assert_eq!(so.unix_mode().map(|m| m & 0o777), Some(0o755));
        drop(so);
        fs::remove_dir_all(&dir).unwrap();
    }
}

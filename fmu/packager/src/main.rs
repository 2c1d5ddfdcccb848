//! `fmu-packager`: builds FMU cdylibs and zips them into `.fmu` archives.
//!
//! ```text
//! fmu-packager [--out DIR] [--no-build] [--workspace DIR] [--target-dir DIR]
//!              [--target-cpu CPU | --no-cpu-dispatch] [--lib PATH] [--lib-v3 PATH]
//!              [--platforms LIST] [--cross-target-dir DIR]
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
//!   run-time dispatch of fmi2-export, on x86-64 Linux only; same results
//!   bit for bit). Built by default on x86-64 Linux; `--no-cpu-dispatch`
//!   leaves it out,
//! - the binaries of the other platforms `--platforms` names (below),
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
//! `--platforms LIST` (comma-separated; default `linux64`) chooses the
//! binaries of the FMU:
//! - `linux64`: the x86-64 Linux binaries above,
//! - `win64`: `binaries/win64/<id>.dll`, x86-64 Windows (Rust target
//!   `x86_64-win7-windows-gnu`: runs on Windows 7 to 11 and in wine),
//! - `aarch64-linux`: `binaries/aarch64-linux/<id>.so`, 64-bit ARM Linux, in
//!   the folder FMI 3.0 names it; FMI 2.0 names no ARM platform, and FMI 2.0
//!   importers on ARM Linux (fmpy, the FMI Library) load `binaries/linux64`,
//! - `linux64-aarch64`: the same ARM binary in `binaries/linux64`, the one
//!   such importers load (an FMU for ARM Linux machines; not with `linux64`),
//! - `all`: `linux64,win64,aarch64-linux`.
//!
//! The packager builds only the host's binaries; the other platforms' are
//! built by `scripts/cross.sh` (Debian's rustc with `-Zbuild-std`, the MinGW
//! and aarch64 GNU linkers) into `<cross-target-dir>/<rust target>/fmu/`
//! (`--cross-target-dir`, default `<target>/cross`), where the packager takes
//! them. macOS binaries cannot be built on Linux (no Apple SDK or linker):
//! no `darwin64` platform. Every binary is checked to be a shared library of
//! its platform's format and CPU (ELF x86-64 or AArch64, PE x86-64).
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
[--target-cpu CPU | --no-cpu-dispatch] [--lib PATH] [--lib-v3 PATH] [--platforms LIST] \
[--cross-target-dir DIR] [--xml PATH] [--doc PATH] (MODEL_IDENTIFIER... | --all)
  --all             every FMU of <workspace>/fmu/fmus.txt, in its order
  --platforms LIST  comma-separated, default linux64: linux64 (x86-64 Linux, built here),
                    win64 (x86-64 Windows 7-11), aarch64-linux (ARM Linux, FMI 3.0 folder name),
                    linux64-aarch64 (the ARM binary in binaries/linux64, where FMI 2.0 importers
                    on ARM Linux look), all (= linux64,win64,aarch64-linux). The win64 and ARM
                    binaries are built by scripts/cross.sh into <target>/cross (or
                    --cross-target-dir); macOS cannot be built on Linux.";

// The CPU level of the sibling binary the portable one dispatches to (its
// `-C target-cpu`) and its file name: from fmi2-export's dispatch, which
// looks for that name.
use fmi2_export::dispatch::{sibling_file_name, SIBLING_CPU};

/// Whether the FMU gets the x86-64-v3 sibling by default: where the
/// packager builds x86-64 Linux binaries (it builds for its own host).
const DISPATCH_BY_DEFAULT: bool = cfg!(all(target_os = "linux", target_arch = "x86_64"));

/// A platform whose binary an FMU can carry (`--platforms`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Platform {
    /// The host's Linux build (x86-64, with its x86-64-v3 sibling).
    Linux64,
    /// x86-64 Windows.
    Win64,
    /// 64-bit ARM Linux in `binaries/aarch64-linux`.
    Aarch64Linux,
    /// 64-bit ARM Linux in `binaries/linux64`.
    Linux64Aarch64,
}

/// The ELF machine numbers (`e_machine`) of x86-64 and AArch64.
const EM_X86_64: u16 = 62;
const EM_AARCH64: u16 = 183;

/// The binary format and CPU of a platform's shared library.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    /// 64-bit ELF for this `e_machine`.
    Elf(u16),
    /// PE32+ for x86-64 (machine 0x8664).
    PeX86_64,
}

impl Platform {
    const NAMES: [(&'static str, Platform); 4] = [
        ("linux64", Platform::Linux64),
        ("win64", Platform::Win64),
        ("aarch64-linux", Platform::Aarch64Linux),
        ("linux64-aarch64", Platform::Linux64Aarch64),
    ];
    const ALL: [Platform; 3] = [Platform::Linux64, Platform::Win64, Platform::Aarch64Linux];

    fn name(self) -> &'static str {
        Self::NAMES
            .iter()
            .find(|(_, p)| *p == self)
            .map_or("", |(n, _)| n)
    }

    /// Its folder under `binaries/`.
    fn folder(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Linux64Aarch64 => "linux64",
            Platform::Win64 => "win64",
            Platform::Aarch64Linux => "aarch64-linux",
        }
    }

    /// The Rust target `scripts/cross.sh` builds it for (None: the host's
    /// own build). Windows: the `win7` target, whose std takes its random
    /// numbers from advapi32 (every Windows, and wine) instead of
    /// `bcryptprimitives.dll` (Windows 8 and later, not in wine 8.0).
    fn cross_target(self) -> Option<&'static str> {
        match self {
            Platform::Linux64 => None,
            Platform::Win64 => Some("x86_64-win7-windows-gnu"),
            Platform::Aarch64Linux | Platform::Linux64Aarch64 => Some("aarch64-unknown-linux-gnu"),
        }
    }

    /// The file cargo writes for the cdylib `id` and its name in the FMU.
    fn file_names(self, id: &str) -> (String, String) {
        match self {
            Platform::Win64 => (format!("{id}.dll"), format!("{id}.dll")),
            _ => (format!("lib{id}.so"), format!("{id}.so")),
        }
    }

    fn format(self) -> Format {
        match self {
            // The host's build: x86-64, or AArch64 on an ARM Linux host.
            Platform::Linux64 if cfg!(target_arch = "aarch64") => Format::Elf(EM_AARCH64),
            Platform::Linux64 => Format::Elf(EM_X86_64),
            Platform::Win64 => Format::PeX86_64,
            Platform::Aarch64Linux | Platform::Linux64Aarch64 => Format::Elf(EM_AARCH64),
        }
    }
}

/// The platforms of `--platforms LIST`, in the order given, without repeats.
fn parse_platforms(list: &str) -> Result<Vec<Platform>, String> {
    let mut platforms = Vec::new();
    for name in list.split(',').map(str::trim) {
        let named: &[Platform] = match Platform::NAMES.iter().find(|(n, _)| *n == name) {
            Some((_, p)) => std::slice::from_ref(p),
            None if name == "all" => &Platform::ALL,
            None => {
                let known: Vec<&str> = Platform::NAMES.iter().map(|(n, _)| *n).collect();
                return Err(format!(
                    "unknown platform '{name}' in --platforms (known: {}, all)",
                    known.join(", ")
                ));
            }
        };
        for p in named {
            if !platforms.contains(p) {
                platforms.push(*p);
            }
        }
    }
    if platforms.contains(&Platform::Linux64) && platforms.contains(&Platform::Linux64Aarch64) {
        return Err(
            "--platforms: linux64 and linux64-aarch64 both go to binaries/linux64".to_owned(),
        );
    }
    Ok(platforms)
}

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
    /// Empty: `linux64`.
    platforms: Vec<Platform>,
    cross_target_dir: Option<PathBuf>,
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
            "--platforms" => {
                a.platforms = parse_platforms(&value("--platforms")?.to_string_lossy())?;
            }
            "--cross-target-dir" => a.cross_target_dir = Some(value("--cross-target-dir")?),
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
    if (a.lib.is_some() || a.lib_v3.is_some()) && !a.platforms().contains(&Platform::Linux64) {
        return Err(
            "--lib and --lib-v3 give linux64 binaries: --platforms has no linux64".to_owned(),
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

impl Args {
    /// The platforms of the FMU (`--platforms`, default `linux64`).
    fn platforms(&self) -> &[Platform] {
        if self.platforms.is_empty() {
            &[Platform::Linux64]
        } else {
            &self.platforms
        }
    }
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
    /// (name in the archive, bytes) of every binary, e.g.
    /// `binaries/linux64/<id>.so`.
    binaries: &'a [(String, Vec<u8>)],
    doc: &'a [u8],
}

fn write_fmu(path: &Path, files: &FmuFiles) -> Result<(), String> {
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
    let mut entries: Vec<(String, &[u8], SimpleFileOptions)> = vec![(
        "modelDescription.xml".to_owned(),
        files.xml,
        text.unix_permissions(0o644),
    )];
    for (name, bytes) in files.binaries {
        entries.push((name.clone(), bytes, binary.unix_permissions(0o755)));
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

/// A shared library's bytes, checked to be of `format`; `hint` says how to
/// get it.
fn read_library(path: &Path, format: Format, hint: &str) -> Result<Vec<u8>, String> {
    let bytes = read(path, "shared library").map_err(|e| format!("{e}\n  ({hint})"))?;
    check_format(&bytes, format).map_err(|e| format!("{} {e}", path.display()))?;
    Ok(bytes)
}

/// Whether `bytes` start like a shared library of `format` (the headers'
/// magic numbers, class and machine), else what they are.
fn check_format(bytes: &[u8], format: Format) -> Result<(), String> {
    let u16_at = |at: usize| {
        bytes
            .get(at..at + 2)
            .map(|b| u16::from_le_bytes([b[0], b[1]]))
    };
    match format {
        Format::Elf(machine) => {
            if !bytes.starts_with(b"\x7fELF") {
                return Err("is not an ELF shared library".to_owned());
            }
            // EI_CLASS 2: 64-bit; e_machine at offset 18 (little-endian).
            let (class, found) = (bytes.get(4).copied(), u16_at(18));
            if class != Some(2) || found != Some(machine) {
                return Err(format!(
                    "is not a 64-bit ELF file for machine {machine} (class {class:?}, machine \
                     {found:?})"
                ));
            }
        }
        Format::PeX86_64 => {
            // The PE header's offset at 0x3c; its signature, then the machine.
            let pe = bytes
                .get(0x3c..0x40)
                .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize);
            let x86_64 = bytes.starts_with(b"MZ")
                && pe.is_some_and(|pe| {
                    bytes.get(pe..pe + 4) == Some(b"PE\0\0") && u16_at(pe + 4) == Some(0x8664)
                });
            if !x86_64 {
                return Err("is not an x86-64 Windows DLL (PE32+, machine 0x8664)".to_owned());
            }
        }
    }
    Ok(())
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
    // host other than x86-64 Linux), and none without linux64.
    let sibling_target = base_target.join(format!("cpu-{SIBLING_CPU}"));
    let linux64 = a.platforms().contains(&Platform::Linux64);
    let build_sibling = linux64
        && a.lib_v3.is_none()
        && a.lib.is_none()
        && a.target_cpu.is_none()
        && !a.no_cpu_dispatch
        && DISPATCH_BY_DEFAULT;
    if !a.no_build && a.lib.is_none() && linux64 {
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
    let mut binaries: Vec<(String, Vec<u8>)> = Vec::new();
    if linux64 {
        let so = read_library(
            &lib,
            Platform::Linux64.format(),
            &format!("build it with `cargo build --profile fmu -p {id}` or pass --lib"),
        )?;
        binaries.push((format!("binaries/linux64/{id}.so"), so));
    }
    if let Some(path) = &sibling_lib {
        let sibling = read_library(
            path,
            Platform::Linux64.format(),
            &format!(
                "build it with `fmu-packager --target-cpu {SIBLING_CPU} {id}`, pass --lib-v3, \
                 or leave it out with --no-cpu-dispatch"
            ),
        )?;
        binaries.push((
            format!("binaries/linux64/{}", sibling_file_name(id)),
            sibling,
        ));
    }
    let cross_target = a
        .cross_target_dir
        .clone()
        .unwrap_or_else(|| base_target.join("cross"));
    for &platform in a.platforms() {
        let Some(rust_target) = platform.cross_target() else {
            continue;
        };
        let (built, packaged) = platform.file_names(id);
        let path = cross_target.join(rust_target).join("fmu").join(built);
        let bytes = read_library(
            &path,
            platform.format(),
            &format!(
                "the {} binary: build it with scripts/cross.sh (target {rust_target})",
                platform.name()
            ),
        )?;
        binaries.push((format!("binaries/{}/{packaged}", platform.folder()), bytes));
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
    let files = FmuFiles {
        xml: &xml,
        binaries: &binaries,
        doc: &doc,
    };
    write_fmu(&path, &files)?;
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
            if name.ends_with(".so") || name.ends_with(".dll") {
                assert_eq!(entry.unix_mode().map(|m| m & 0o777), Some(0o755), "{name}");
                assert_eq!(entry.compression(), CompressionMethod::Stored, "{name}");
            } else {
                assert_eq!(entry.compression(), CompressionMethod::Deflated, "{name}");
            }
        }
        names
    }

    /// The first bytes of a 64-bit ELF shared library for `machine`, then
    /// `tag` (enough for the packager's check).
    fn elf(machine: u16, tag: &str) -> Vec<u8> {
        let mut bytes = b"\x7fELF\x02\x01\x01".to_vec();
        bytes.resize(18, 0);
        bytes.extend(machine.to_le_bytes());
        bytes.extend(tag.as_bytes());
        bytes
    }

    /// The host's Linux shared library (x86-64 here) with `tag`.
    fn host_elf(tag: &str) -> Vec<u8> {
        match Platform::Linux64.format() {
            Format::Elf(machine) => elf(machine, tag),
            Format::PeX86_64 => unreachable!(),
        }
    }

    /// The first bytes of an x86-64 PE file (MZ header pointing at the PE
    /// signature at 0x40, machine 0x8664), then `tag`.
    fn pe(tag: &str) -> Vec<u8> {
        let mut bytes = b"MZ".to_vec();
        bytes.resize(0x3c, 0);
        bytes.extend(0x40u32.to_le_bytes());
        bytes.extend(b"PE\0\0");
        bytes.extend(0x8664u16.to_le_bytes());
        bytes.extend(tag.as_bytes());
        bytes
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
            fs::write(ws.join("target/fmu/libm.so"), host_elf("portable")).unwrap();
        }
        if sibling {
            fs::write(ws.join("target/cpu-x86-64-v3/fmu/libm.so"), host_elf("v3")).unwrap();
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
        fs::write(ws.join("target/fmu/libm.so"), host_elf("fake")).unwrap();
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
            bytes,
            host_elf("v3"),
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
        fs::write(dir.join("given.so"), host_elf("given")).unwrap();
        fs::write(dir.join("given-v3.so"), host_elf("given v3")).unwrap();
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
    #[test]
    fn parses_platforms() {
        let platforms = |list: &str| parse_platforms(list);
        assert_eq!(platforms("linux64").unwrap(), [Platform::Linux64]);
        assert_eq!(platforms("all").unwrap(), Platform::ALL);
        assert_eq!(
            platforms("win64, linux64,win64,all").unwrap(),
            [Platform::Win64, Platform::Linux64, Platform::Aarch64Linux]
        );
        assert_eq!(
            platforms("linux64-aarch64").unwrap(),
            [Platform::Linux64Aarch64]
        );
        let e = platforms("linux64,darwin64").unwrap_err();
        assert!(
            e.contains("unknown platform 'darwin64'") && e.contains("win64"),
            "{e}"
        );
        assert!(platforms("all,linux64-aarch64")
            .unwrap_err()
            .contains("both go to binaries/linux64"));
        assert_eq!(args(&["a"]).unwrap().platforms(), [Platform::Linux64]);
        assert!(args(&["--platforms", "win64", "--lib", "x.so", "a"])
            .unwrap_err()
            .contains("has no linux64"));
        assert!(args(&["--platforms"])
            .unwrap_err()
            .contains("needs a value"));
    }

    #[test]
    fn checks_the_format_and_cpu_of_each_binary() {
        // This test executable is a real ELF file of the host's platform.
        let exe = fs::read(std::env::current_exe().unwrap()).unwrap();
        assert_eq!(check_format(&exe, Platform::Linux64.format()), Ok(()));
        assert!(check_format(&exe, Format::PeX86_64).is_err());
        assert_eq!(
            check_format(&elf(EM_AARCH64, ""), Format::Elf(EM_AARCH64)),
            Ok(())
        );
        let e = check_format(&elf(EM_X86_64, ""), Format::Elf(EM_AARCH64)).unwrap_err();
        assert!(
            e.contains("for machine 183") && e.contains("Some(62)"),
            "{e}"
        );
        let mut elf32 = elf(EM_AARCH64, "");
        elf32[4] = 1;
        assert!(check_format(&elf32, Format::Elf(EM_AARCH64)).is_err());
        assert_eq!(check_format(&pe(""), Format::PeX86_64), Ok(()));
        let mut arm_pe = pe("");
        arm_pe[0x44..0x46].copy_from_slice(&0xaa64u16.to_le_bytes());
        assert!(check_format(&arm_pe, Format::PeX86_64).is_err());
        assert!(check_format(b"MZ", Format::PeX86_64).is_err());
        assert_eq!(
            check_format(&pe(""), Format::Elf(EM_X86_64)).unwrap_err(),
            "is not an ELF shared library"
        );
    }

    #[test]
    fn packages_the_cross_built_binaries() {
        let dir = workspace("cross", true, true);
        let ws = dir.join("ws");
        let out = dir.join("out");
        let win = ws.join("target/cross/x86_64-win7-windows-gnu/fmu");
        let arm = ws.join("target/cross/aarch64-unknown-linux-gnu/fmu");
        fs::create_dir_all(&win).unwrap();
        fs::create_dir_all(&arm).unwrap();
        let all = Args {
            platforms: Platform::ALL.to_vec(),
            no_cpu_dispatch: true,
            ..no_build(&ws)
        };
        // Missing: an error naming the file and the script that builds it.
        let e = package(&all, &ws, &out, "m").unwrap_err();
        assert!(e.contains("m.dll") && e.contains("scripts/cross.sh"), "{e}");
        fs::write(win.join("m.dll"), pe("windows")).unwrap();
        // An x86-64 library where the ARM one belongs: refused.
        fs::write(arm.join("libm.so"), elf(EM_X86_64, "wrong")).unwrap();
        let e = package(&all, &ws, &out, "m").unwrap_err();
        assert!(
            e.contains("libm.so is not a 64-bit ELF file for machine 183"),
            "{e}"
        );
        fs::write(arm.join("libm.so"), elf(EM_AARCH64, "arm")).unwrap();
        let path = package(&all, &ws, &out, "m").unwrap();
        assert_eq!(
            entries(&path),
            [
                "binaries/aarch64-linux/m.so",
                "binaries/linux64/m.so",
                "binaries/win64/m.dll",
                "documentation/index.html",
                "modelDescription.xml",
            ]
        );
        let read = |path: &Path, name: &str| {
            let mut z = zip::ZipArchive::new(fs::File::open(path).unwrap()).unwrap();
            let mut bytes = Vec::new();
            std::io::Read::read_to_end(&mut z.by_name(name).unwrap(), &mut bytes).unwrap();
            bytes
        };
        assert_eq!(read(&path, "binaries/win64/m.dll"), pe("windows"));
        assert_eq!(
            read(&path, "binaries/aarch64-linux/m.so"),
            elf(EM_AARCH64, "arm")
        );

        // For ARM Linux machines: the ARM binary in linux64, nothing else
        // (no host build, no x86-64-v3 sibling), from --cross-target-dir.
        let moved = dir.join("elsewhere");
        fs::rename(ws.join("target/cross"), &moved).unwrap();
        let arm_only = Args {
            platforms: vec![Platform::Linux64Aarch64],
            cross_target_dir: Some(moved),
            ..no_build(&ws)
        };
        let path = package(&arm_only, &ws, &out, "m").unwrap();
        assert_eq!(entries(&path), PORTABLE_ONLY);
        assert_eq!(read(&path, "binaries/linux64/m.so"), elf(EM_AARCH64, "arm"));
        fs::remove_dir_all(&dir).unwrap();
    }
}

//! Run-time CPU dispatch: a portable FMU binary runs the x86-64-v3 build of
//! the same FMU where the CPU can.
//!
//! The packager puts two builds of each model into the FMU:
//! `binaries/linux64/<id>.so`, portable x86-64 (the one importers load), and
//! `binaries/linux64/<id>.x86-64-v3.so`, the same code compiled with
//! `-C target-cpu=x86-64-v3` (AVX2, FMA, BMI). At the first FMI call, the
//! portable binary decides once for the process (a `OnceLock`) whether every
//! call goes to the x86-64-v3 build. It does only if
//! 1. the environment variable [`ENV_VAR`] (`FMI2_EXPORT_CPU_DISPATCH`) is
//!    not `0`,
//! 2. the CPU has every feature of x86-64-v2 and x86-64-v3 (`cpu.rs`),
//! 3. `<directory of this binary>/<its stem>.x86-64-v3.so` exists (this
//!    binary's path from `dladdr`),
//! 4. it loads (`dlopen`, `RTLD_NOW | RTLD_LOCAL`), every FMI 2.0 symbol
//!    resolves, and it answers `fmi2GetVersion` "2.0" and
//!    `fmi2GetTypesPlatform` "default".
//!
//! Otherwise the portable code runs, as without the sibling; the
//! instantiate log says why (`running_message`). The sibling is never
//! unloaded: its function pointers stay valid for the process. The two
//! builds give the same results bit for bit (rustc never contracts
//! `a * b + c` into an FMA, so wider instructions change no rounding). The
//! price is the size of the FMU, which holds two binaries (about twice as
//! large), and one atomic load and a branch per call in the portable code.
//!
//! In a binary compiled for AVX2 (the sibling itself, or a `fmu-packager
//! --target-cpu x86-64-v3` FMU) the decision is compiled out: it never
//! forwards, so the sibling cannot forward back.
//!
//! **x86-64 Linux only.** Everywhere else (the `win64` and ARM Linux
//! binaries of `fmu-packager --platforms`) the decision is compiled out the
//! same way (`cfg`): the FMU carries one binary for that platform, built for
//! its baseline CPU, which runs its own code; [`sibling`] is always None.
//! (`own_library_path`, for the instantiate log, uses `dladdr`: on Windows
//! the log says "path unknown".)

use std::ffi::{CStr, OsStr};
use std::fmt;
use std::path::{Path, PathBuf};

use crate::cpu;
use crate::ffi;
use crate::types::*;

/// The environment variable that turns the dispatch off: `0` keeps the
/// portable code; unset or any other value lets it dispatch.
pub const ENV_VAR: &str = "FMI2_EXPORT_CPU_DISPATCH";

/// The CPU level of the sibling build: its `-C target-cpu` and the infix
/// of its file name.
pub const SIBLING_CPU: &str = "x86-64-v3";
const SIBLING_LEVEL: u8 = 3;

macro_rules! function_table {
    ($(fn $name:ident($($arg:ident: $ty:ty),*) -> $ret:ty => $forward:expr;)*) => {
        /// The FMI 2.0 functions of the loaded x86-64-v3 build, one field
        /// per function, named and typed as the function.
        #[doc(hidden)]
        #[allow(non_snake_case, clippy::unused_unit)]
        pub struct Fmi2Functions {
            $(pub $name: unsafe extern "C" fn($($ty),*) -> $ret,)*
        }

        #[cfg(all(target_os = "linux", target_arch = "x86_64", not(target_feature = "avx2")))]
        impl Fmi2Functions {
            /// Every function of the table from `library`, or the first
            /// that is missing.
            #[allow(clippy::unused_unit)]
            fn resolve(library: &libloading::Library) -> Result<Fmi2Functions, String> {
                Ok(Fmi2Functions {
                    $($name: {
                        let name = concat!(stringify!($name), "\0");
                        // SAFETY: in an FMI 2.0 binary the symbol of that
                        // name is that function, of exactly the field's type
                        // (fmi2FunctionTypes.h, as the list spells it). The
                        // library is never unloaded, so the pointer copied
                        // out of the `Symbol` stays valid.
                        let symbol = unsafe {
                            library.get::<unsafe extern "C" fn($($ty),*) -> $ret>(name.as_bytes())
                        };
                        *symbol.map_err(|_| format!("no symbol {}", stringify!($name)))?
                    },)*
                })
            }
        }
    };
}
crate::__with_fmi2_functions!(function_table);

/// Why the portable code runs instead of the x86-64-v3 build.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Fallback {
    /// `FMI2_EXPORT_CPU_DISPATCH=0`.
    Disabled,
    /// The CPU lacks these features of x86-64-v2 or v3.
    CpuLacks(Vec<&'static str>),
    /// `dladdr` did not name the file of this binary.
    OwnPathUnknown,
    /// No `<stem>.x86-64-v3.so` next to this binary.
    NoSibling,
    /// The sibling is there but does not load, misses a symbol, or is not an
    /// FMI 2.0 binary for the default platform types.
    CannotLoad(PathBuf, String),
    /// The decision itself panicked (a bug; the panic did not leave it).
    Failed(String),
}

impl fmt::Display for Fallback {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Fallback::Disabled => write!(f, "disabled by {ENV_VAR}=0"),
            Fallback::CpuLacks(features) => write!(f, "CPU lacks {}", features.join(", ")),
            Fallback::OwnPathUnknown => write!(f, "dladdr does not name the file of this binary"),
            Fallback::NoSibling => write!(f, "no {SIBLING_CPU} build next to this binary"),
            Fallback::CannotLoad(path, error) => {
                write!(f, "cannot load {}: {error}", path.display())
            }
            Fallback::Failed(message) => write!(f, "dispatch failed: {message}"),
        }
    }
}

/// Whether the value of [`ENV_VAR`] (None: unset) lets the binary dispatch:
/// only `0` (surrounding blanks ignored) turns it off.
fn dispatch_enabled(value: Option<&OsStr>) -> bool {
    value.is_none_or(|v| v.to_str().map(str::trim) != Some("0"))
}

/// The file name of the x86-64-v3 build of the binary `<stem>.so`:
/// `<stem>.x86-64-v3.so`. The packager names the file so (`fmu-packager`
/// calls this), and the dispatch looks for it.
pub fn sibling_file_name(stem: &str) -> String {
    format!("{stem}.{SIBLING_CPU}.so")
}

/// `<directory>/<stem>.x86-64-v3.so` for this binary's `<directory>/<stem>.so`
/// (None for a path without a file name).
fn sibling_path(own: &Path) -> Option<PathBuf> {
    let stem = own.file_stem()?.to_string_lossy();
    Some(own.with_file_name(sibling_file_name(&stem)))
}

/// Checks 1 to 3 of the module docs, in that order: the sibling to load, or
/// why the portable code runs. `lacking` is what the CPU lacks for
/// x86-64-v3, `own` this binary's path, `exists` whether a file exists.
fn sibling_to_load(
    env_value: Option<&OsStr>,
    lacking: &[&'static str],
    own: Option<&Path>,
    exists: impl Fn(&Path) -> bool,
) -> Result<PathBuf, Fallback> {
    if !dispatch_enabled(env_value) {
        return Err(Fallback::Disabled);
    }
    if !lacking.is_empty() {
        return Err(Fallback::CpuLacks(lacking.to_vec()));
    }
    let sibling = own.and_then(sibling_path).ok_or(Fallback::OwnPathUnknown)?;
    if exists(&sibling) {
        Ok(sibling)
    } else {
        Err(Fallback::NoSibling)
    }
}

/// Check 4 of the module docs on the answers of the loaded sibling.
fn check_identity(version: Option<&str>, types_platform: Option<&str>) -> Result<(), String> {
    let shown = |s: Option<&str>| s.map_or("NULL".to_owned(), |s| format!("\"{s}\""));
    if version != Some("2.0") {
        return Err(format!("fmi2GetVersion is {}, not \"2.0\"", shown(version)));
    }
    if types_platform != Some("default") {
        return Err(format!(
            "fmi2GetTypesPlatform is {}, not \"default\"",
            shown(types_platform)
        ));
    }
    Ok(())
}

/// `dlerror`'s message without the path it starts with (the fallback
/// message names the path once).
fn without_path_prefix(error: &str, path: &Path) -> String {
    let prefix = format!("{}: ", path.display());
    error.strip_prefix(&prefix).unwrap_or(error).to_owned()
}

/// The file this code was loaded from, as the loader names it (the path
/// given to `dlopen`; for code linked into an executable, the executable).
#[cfg(target_os = "linux")]
pub(crate) fn own_library_path() -> Option<PathBuf> {
    use std::os::unix::ffi::OsStrExt;
    // SAFETY: Dl_info is four pointers; all-zero (NULL) is a valid value.
    let mut info: libc::Dl_info = unsafe { std::mem::zeroed() };
    // SAFETY: dladdr only looks the address up (a function of this object)
    // and fills `info`.
    let found = unsafe { libc::dladdr(own_library_path as *const libc::c_void, &mut info) };
    if found == 0 || info.dli_fname.is_null() {
        return None;
    }
    // SAFETY: dli_fname is the loader's NUL-terminated name of this object,
    // valid while it is loaded (during this call at least; it is copied).
    let name = unsafe { CStr::from_ptr(info.dli_fname) };
    Some(PathBuf::from(OsStr::from_bytes(name.to_bytes())))
}

#[cfg(not(target_os = "linux"))]
pub(crate) fn own_library_path() -> Option<PathBuf> {
    None
}

/// A string returned by an instance-less FMI function, copied (None: NULL
/// or not UTF-8).
///
/// # Safety
/// `p` is NULL or a NUL-terminated string that lives during the call.
unsafe fn returned_string(p: fmi2String) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null and NUL-terminated (the caller's contract).
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .ok()
        .map(str::to_owned)
}

/// The decision, where it is compiled in: a portable binary on x86-64 Linux.
#[cfg(all(
    target_os = "linux",
    target_arch = "x86_64",
    not(target_feature = "avx2")
))]
mod portable {
    use std::mem::ManuallyDrop;
    use std::panic::{catch_unwind, AssertUnwindSafe};
    use std::path::Path;
    use std::sync::OnceLock;

    use libloading::os::unix::{Library, RTLD_LOCAL, RTLD_NOW};

    use super::*;

    /// What the binary does with every FMI call, decided at the first one.
    // One static: the table inline (not boxed) spares each call a load.
    #[allow(clippy::large_enum_variant)]
    pub(super) enum Decision {
        /// Forward it to the x86-64-v3 build.
        Forward(Fmi2Functions),
        /// Run the portable code, for this reason.
        Portable(Fallback),
    }

    static DECISION: OnceLock<Decision> = OnceLock::new();

    /// The decision of this library in this process (made by the first
    /// FMI call; concurrent first calls wait for it).
    #[inline]
    pub(super) fn decision() -> &'static Decision {
        DECISION.get_or_init(decide)
    }

    /// The decision, never panicking: a panic (a bug) falls back to the
    /// portable code.
    fn decide() -> Decision {
        match catch_unwind(decide_unguarded) {
            Ok(decision) => decision,
            Err(payload) => {
                let message = ffi::panic_message(&*payload);
                // Dropping a payload could panic in theory: keep it contained.
                let _ = catch_unwind(AssertUnwindSafe(move || drop(payload)));
                Decision::Portable(Fallback::Failed(message))
            }
        }
    }

    fn decide_unguarded() -> Decision {
        let env_value = std::env::var_os(ENV_VAR);
        let lacking = cpu::lacking_for_level(SIBLING_LEVEL);
        let own = own_library_path();
        let sibling = match sibling_to_load(
            env_value.as_deref(),
            &lacking,
            own.as_deref(),
            Path::is_file,
        ) {
            Ok(sibling) => sibling,
            Err(why) => return Decision::Portable(why),
        };
        match load(&sibling) {
            Ok(functions) => {
                // A forwarding binary never runs its own fmi2Instantiate,
                // which would pin it: pin it here, so that it stays loaded
                // like a binary that runs its own code (its decision holds
                // the sibling's functions).
                ffi::pin_library();
                Decision::Forward(functions)
            }
            Err(error) => Decision::Portable(Fallback::CannotLoad(sibling, error)),
        }
    }

    /// Loads the sibling and checks that it is an FMI 2.0 binary (check 4).
    fn load(path: &Path) -> Result<Fmi2Functions, String> {
        // SAFETY: loading runs the library's initialisers. The file is the
        // x86-64-v3 build of this same FMU, put next to it by the packager;
        // a Rust cdylib's initialisers only record the process arguments.
        // RTLD_LOCAL keeps its symbols (the same fmi2* names as ours) out of
        // the global scope, so they interpose on nothing; RTLD_NOW resolves
        // everything now, so a broken file fails here, not at a later call.
        let library = unsafe { Library::open(Some(path.as_os_str()), RTLD_NOW | RTLD_LOCAL) }
            .map_err(|e| without_path_prefix(&e.to_string(), path))?;
        // Never unloaded, even when refused below: the function pointers must
        // stay valid for the process, and its code has run (initialisers,
        // fmi2GetVersion); unmapping such a library is what
        // `ffi::pin_library` avoids for this one.
        let library = ManuallyDrop::new(libloading::Library::from(library));
        let functions = Fmi2Functions::resolve(&library)?;
        // SAFETY: instance-less FMI 2.0 functions without arguments that
        // return a static NUL-terminated string (NULL is handled).
        let (version, types_platform) = unsafe {
            (
                returned_string((functions.fmi2GetVersion)()),
                returned_string((functions.fmi2GetTypesPlatform)()),
            )
        };
        check_identity(version.as_deref(), types_platform.as_deref())?;
        Ok(functions)
    }
}

/// The x86-64-v3 build's functions when this binary forwards every FMI
/// call to it, else None (always None where the dispatch is compiled out).
/// The cost per call: one atomic load and a branch.
#[doc(hidden)]
#[inline]
pub fn sibling() -> Option<&'static Fmi2Functions> {
    #[cfg(all(
        target_os = "linux",
        target_arch = "x86_64",
        not(target_feature = "avx2")
    ))]
    if let portable::Decision::Forward(functions) = portable::decision() {
        return Some(functions);
    }
    None
}

/// The message of `fmi2Instantiate` (with `loggingOn`) that says which
/// binary runs: "running the x86-64-v3 build (<path>)", or from a portable
/// binary "running the portable x86-64 build (<path>): <why not v3>".
pub(crate) fn running_message() -> String {
    let path =
        own_library_path().map_or_else(|| "path unknown".to_owned(), |p| p.display().to_string());
    let running = format!("running the {} build ({path})", cpu::build_name());
    #[cfg(all(
        target_os = "linux",
        target_arch = "x86_64",
        not(target_feature = "avx2")
    ))]
    if let portable::Decision::Portable(why) = portable::decision() {
        return format!("{running}: {why}");
    }
    running
}

#[cfg(test)]
mod tests {
    use super::*;

    fn os(s: &str) -> Option<&OsStr> {
        Some(OsStr::new(s))
    }

    #[test]
    fn only_zero_turns_the_dispatch_off() {
        assert!(dispatch_enabled(None));
        assert!(!dispatch_enabled(os("0")));
        assert!(!dispatch_enabled(os(" 0\n")));
        for on in ["1", "", "00", "off", "false", "yes"] {
            assert!(dispatch_enabled(os(on)), "{on:?}");
        }
    }

    #[test]
    fn the_sibling_sits_next_to_this_binary() {
        let sibling = |p: &str| sibling_path(Path::new(p)).map(|p| p.display().to_string());
        assert_eq!(
            sibling("/tmp/fmu.a1/binaries/linux64/cogiro_plant.so").as_deref(),
            Some("/tmp/fmu.a1/binaries/linux64/cogiro_plant.x86-64-v3.so")
        );
        assert_eq!(sibling("m.so").as_deref(), Some("m.x86-64-v3.so"));
        assert_eq!(sibling("/").as_deref(), None);
    }

    #[test]
    fn the_decision_checks_env_cpu_and_file_in_this_order() {
        let own = Some(Path::new("/f/binaries/linux64/m.so"));
        let there = |p: &Path| p == Path::new("/f/binaries/linux64/m.x86-64-v3.so");
        let nowhere = |_: &Path| false;
        assert_eq!(
            sibling_to_load(None, &[], own, there),
            Ok(PathBuf::from("/f/binaries/linux64/m.x86-64-v3.so"))
        );
        assert_eq!(
            sibling_to_load(os("1"), &[], own, there),
            Ok(PathBuf::from("/f/binaries/linux64/m.x86-64-v3.so"))
        );
        assert_eq!(
            sibling_to_load(os("0"), &["avx2"], None, nowhere),
            Err(Fallback::Disabled)
        );
        assert_eq!(
            sibling_to_load(None, &["avx2", "bmi2"], own, there),
            Err(Fallback::CpuLacks(vec!["avx2", "bmi2"]))
        );
        assert_eq!(
            sibling_to_load(None, &[], None, there),
            Err(Fallback::OwnPathUnknown)
        );
        assert_eq!(
            sibling_to_load(None, &[], own, nowhere),
            Err(Fallback::NoSibling)
        );
    }

    #[test]
    fn fallback_messages_are_short_and_exact() {
        assert_eq!(
            Fallback::Disabled.to_string(),
            "disabled by FMI2_EXPORT_CPU_DISPATCH=0"
        );
        assert_eq!(
            Fallback::CpuLacks(vec!["avx2", "bmi2"]).to_string(),
            "CPU lacks avx2, bmi2"
        );
        assert_eq!(
            Fallback::NoSibling.to_string(),
            "no x86-64-v3 build next to this binary"
        );
        let path = Path::new("/f/m.x86-64-v3.so");
        let error = without_path_prefix("/f/m.x86-64-v3.so: invalid ELF header", path);
        assert_eq!(
            Fallback::CannotLoad(path.to_owned(), error).to_string(),
            "cannot load /f/m.x86-64-v3.so: invalid ELF header"
        );
    }

    #[test]
    fn the_sibling_must_be_fmi_2_0_with_default_types() {
        assert_eq!(check_identity(Some("2.0"), Some("default")), Ok(()));
        assert_eq!(
            check_identity(Some("3.0"), Some("default")).unwrap_err(),
            "fmi2GetVersion is \"3.0\", not \"2.0\""
        );
        assert_eq!(
            check_identity(Some("2.0"), None).unwrap_err(),
            "fmi2GetTypesPlatform is NULL, not \"default\""
        );
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn this_code_finds_its_own_file() {
        // In a unit test the code is linked into the test executable.
        let own = own_library_path().expect("dladdr names this binary");
        let exe = std::env::current_exe().unwrap();
        assert_eq!(
            own.canonicalize().unwrap(),
            exe.canonicalize().unwrap(),
            "{}",
            own.display()
        );
    }
}

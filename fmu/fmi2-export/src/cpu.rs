//! The CPU features a binary was compiled to assume against those of the
//! machine that loads it.
//!
//! An FMU built for a newer CPU level (`fmu-packager --target-cpu
//! x86-64-v3`, i.e. `-C target-cpu=x86-64-v3`) executes AVX2, FMA and BMI
//! instructions; on an older CPU it would stop with an illegal instruction
//! somewhere inside the importer. `fmi2Instantiate` refuses it with a message
//! naming the missing features instead. Best effort: the check is compiled
//! for the same level, so the compiler may already have used a newer
//! instruction before it runs (in practice the entry of `fmi2Instantiate`
//! copies a few pointers and strings). A portable build assumes nothing
//! beyond x86-64 and never refuses.
//!
//! The same table tells the run-time dispatch of a portable binary
//! ([`crate::dispatch`], compiled on x86-64 Linux only) whether the running
//! CPU can execute the x86-64-v3 build ([`lacking_for_level`]). On other
//! architectures (the ARM Linux build) the table is empty: nothing to check
//! or refuse; a Windows x86-64 build checks as on Linux but never dispatches.

/// One feature above the x86-64 baseline.
struct Feature {
    /// As rustc and `is_x86_feature_detected!` name it.
    name: &'static str,
    /// The x86-64 micro-architecture level that adds it (2, 3 or 4).
    level: u8,
    /// Whether this binary was compiled to use it.
    compiled: bool,
    /// The run-time detection (which for AVX also checks that the OS saves
    /// the wide registers).
    detected: fn() -> bool,
}

#[cfg(target_arch = "x86_64")]
macro_rules! features {
    ($($level:literal: $($name:tt),+;)*) => {
        [$($(Feature {
            name: $name,
            level: $level,
            compiled: cfg!(target_feature = $name),
            detected: || std::arch::is_x86_feature_detected!($name),
        }),+),*]
    };
}

/// What `-C target-cpu` levels x86-64-v2 .. v4 add to x86-64, as rustc
/// names them (`rustc --print cfg -C target-cpu=x86-64-v3`).
#[cfg(target_arch = "x86_64")]
fn level_features() -> [Feature; 20] {
    features![
        2: "sse3", "ssse3", "sse4.1", "sse4.2", "popcnt", "cmpxchg16b";
        3: "avx", "avx2", "bmi1", "bmi2", "f16c", "fma", "lzcnt", "movbe", "xsave";
        4: "avx512f", "avx512bw", "avx512cd", "avx512dq", "avx512vl";
    ]
}

#[cfg(not(target_arch = "x86_64"))]
fn level_features() -> [Feature; 0] {
    []
}

/// The features this binary was compiled for that the running CPU lacks
/// (empty for a portable build).
pub fn missing_features() -> Vec<&'static str> {
    missing(&level_features())
}

fn missing(features: &[Feature]) -> Vec<&'static str> {
    features
        .iter()
        .filter(|f| f.compiled && !(f.detected)())
        .map(|f| f.name)
        .collect()
}

/// The features of the x86-64 levels up to `level` that the running CPU
/// lacks (empty: it can run a build for that level). On another
/// architecture every feature is lacking: the list names the level.
/// (Unused where the dispatch is compiled out: in a binary built for AVX2,
/// and off x86-64 Linux; the condition of lib.rs. An allowed dead function
/// keeps what it calls alive.)
#[cfg_attr(
    not(all(
        target_os = "linux",
        target_arch = "x86_64",
        not(target_feature = "avx2")
    )),
    allow(dead_code)
)]
pub fn lacking_for_level(level: u8) -> Vec<&'static str> {
    if cfg!(target_arch = "x86_64") {
        lacking(&level_features(), level)
    } else {
        vec!["an x86-64 CPU"]
    }
}

fn lacking(features: &[Feature], level: u8) -> Vec<&'static str> {
    features
        .iter()
        .filter(|f| f.level <= level && !(f.detected)())
        .map(|f| f.name)
        .collect()
}

/// The highest x86-64 level (1 = the baseline) all of whose features this
/// binary was compiled for.
fn compiled_level(features: &[Feature]) -> u8 {
    (2..=4)
        .take_while(|&level| {
            features
                .iter()
                .filter(|f| f.level == level)
                .all(|f| f.compiled)
        })
        .last()
        .unwrap_or(1)
}

/// What this binary was compiled for, as the instantiate log names it:
/// "portable x86-64", "x86-64-v2", "x86-64-v3", "x86-64-v4" (or the
/// architecture elsewhere).
pub fn build_name() -> String {
    if !cfg!(target_arch = "x86_64") {
        return std::env::consts::ARCH.to_owned();
    }
    level_name(compiled_level(&level_features()))
}

fn level_name(level: u8) -> String {
    match level {
        1 => "portable x86-64".to_owned(),
        level => format!("x86-64-v{level}"),
    }
}

/// The refusal of `fmi2Instantiate` for [`missing_features`], or None.
pub fn refusal() -> Option<String> {
    let missing = missing_features();
    (!missing.is_empty()).then(|| refusal_message(&missing))
}

fn refusal_message(missing: &[&str]) -> String {
    format!(
        "fmi2Instantiate: this FMU's binary was built for a newer CPU (it uses {}, which this \
         CPU lacks); use the portable build (fmu-packager without --target-cpu)",
        missing.join(", ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn feature(name: &'static str, level: u8, compiled: bool, detected: bool) -> Feature {
        Feature {
            name,
            level,
            compiled,
            detected: if detected { || true } else { || false },
        }
    }

    #[test]
    fn only_features_compiled_in_and_not_detected_are_missing() {
        let features = [
            feature("avx2", 3, true, false),
            feature("fma", 3, true, true),
            feature("bmi2", 3, false, false),
            feature("movbe", 3, true, false),
        ];
        assert_eq!(missing(&features), ["avx2", "movbe"]);
        let message = refusal_message(&missing(&features));
        assert!(message.contains("uses avx2, movbe,"), "{message}");
    }

    #[test]
    fn a_level_lacks_the_undetected_features_of_it_and_below() {
        let features = [
            feature("popcnt", 2, false, false),
            feature("avx2", 3, false, true),
            feature("bmi2", 3, false, false),
            feature("avx512f", 4, false, false),
        ];
        assert_eq!(lacking(&features, 3), ["popcnt", "bmi2"]);
        assert_eq!(lacking(&features, 2), ["popcnt"]);
        let all_there = [
            feature("avx2", 3, false, true),
            feature("avx512f", 4, false, false),
        ];
        assert!(lacking(&all_there, 3).is_empty());
    }

    #[test]
    fn the_build_is_named_after_the_highest_complete_level() {
        let v3 = [
            feature("popcnt", 2, true, true),
            feature("avx2", 3, true, true),
            feature("avx512f", 4, false, true),
        ];
        assert_eq!(level_name(compiled_level(&v3)), "x86-64-v3");
        let partial = [
            feature("popcnt", 2, false, true),
            feature("avx2", 3, true, true),
        ];
        assert_eq!(level_name(compiled_level(&partial)), "portable x86-64");
        // This test binary is compiled without -C target-cpu.
        if cfg!(all(target_arch = "x86_64", not(target_feature = "sse3"))) {
            assert_eq!(build_name(), "portable x86-64");
        }
    }

    #[test]
    fn the_table_has_the_x86_64_v3_features() {
        if cfg!(target_arch = "x86_64") {
            let v3: Vec<&str> = level_features()
                .iter()
                .filter(|f| f.level == 3)
                .map(|f| f.name)
                .collect();
            assert_eq!(
                v3,
                ["avx", "avx2", "bmi1", "bmi2", "f16c", "fma", "lzcnt", "movbe", "xsave"]
            );
        }
    }
}

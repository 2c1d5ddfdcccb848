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

/// One feature above the x86-64 baseline: its name, whether this binary was
/// compiled to use it, and the run-time detection.
type Feature = (&'static str, bool, fn() -> bool);

macro_rules! features {
    ($($name:tt),* $(,)?) => {
        [$(($name, cfg!(target_feature = $name), (|| std::arch::is_x86_feature_detected!($name)) as fn() -> bool)),*]
    };
}

/// What `-C target-cpu` levels x86-64-v2 .. v4 add to x86-64, as rustc
/// names them.
#[cfg(target_arch = "x86_64")]
fn compiled_features() -> [Feature; 19] {
    features![
        "sse3",
        "ssse3",
        "sse4.1",
        "sse4.2",
        "popcnt",
        "cmpxchg16b",
        "avx",
        "avx2",
        "fma",
        "bmi1",
        "bmi2",
        "lzcnt",
        "movbe",
        "f16c",
        "avx512f",
        "avx512bw",
        "avx512cd",
        "avx512dq",
        "avx512vl",
    ]
}

#[cfg(not(target_arch = "x86_64"))]
fn compiled_features() -> [Feature; 0] {
    []
}

/// The features this binary was compiled for that the running CPU lacks
/// (empty for a portable build).
pub fn missing_features() -> Vec<&'static str> {
    missing(&compiled_features())
}

fn missing(features: &[Feature]) -> Vec<&'static str> {
    features
        .iter()
        .filter(|(_, compiled, detected)| *compiled && !detected())
        .map(|(name, _, _)| *name)
        .collect()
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

    #[test]
    fn only_features_compiled_in_and_not_detected_are_missing() {
        let features: [Feature; 4] = [
            ("avx2", true, || false),
            ("fma", true, || true),
            ("bmi2", false, || false),
            ("movbe", true, || false),
        ];
        assert_eq!(missing(&features), ["avx2", "movbe"]);
        let message = refusal_message(&missing(&features));
        assert!(message.contains("uses avx2, movbe,"), "{message}");
    }
}

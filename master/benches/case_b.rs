//! Benchmark (not a test): the whole Case B (trajectory + 2 s at 1 ms, tuned
//! gains) through the master and both FMUs, in this process on one core.
//! Prints the wall time of each run and the real-time factor
//! (simulated time / wall time; the target of issue #4 is >= 500).
//!
//! `cargo bench -p cogiro-cosim --bench case_b [-- RUNS]` (default 3 runs);
//! needs `build/fmus/*.fmu`. The run is `cosim case-b`'s without its files:
//! the summary inputs read at every step and summarized online, the
//! `scenario::RECORDED` variables recorded in memory every 10th step, no CSV
//! written. The wall time covers loading the FMUs (unzip, dlopen),
//! initialization, the run and the summary. `COGIRO_FMU_DIR=DIR` takes the
//! two FMUs from DIR instead (e.g. a `fmu-packager --target-cpu` build).
//! The default FMUs run their x86-64-v3 build where the CPU has it;
//! `FMI2_EXPORT_CPU_DISPATCH=0` times their portable code (scripts/bench.sh
//! does both).

use std::time::Instant;

use cogiro_cosim::cogiro::scenario::{self, Case, GainPreset, Scenario};
use cogiro_cosim::VarRef;

fn main() {
    let runs: usize = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(3);
    let mut s = Scenario {
        fmu_logging: false,
        ..Scenario::new(Case::B, GainPreset::Tuned)
    };
    if let Some(dir) = std::env::var_os("COGIRO_FMU_DIR") {
        let dir = std::path::PathBuf::from(dir);
        s.plant_fmu = dir.join("cogiro_plant.fmu");
        s.controller_fmu = dir.join("cogiro_controller.fmu");
    }
    println!(
        "FMUs: {} and {} (FMI2_EXPORT_CPU_DISPATCH={})",
        s.plant_fmu.display(),
        s.controller_fmu.display(),
        std::env::var("FMI2_EXPORT_CPU_DISPATCH").unwrap_or_else(|_| "unset".to_owned())
    );
    for f in [&s.plant_fmu, &s.controller_fmu] {
        if !f.exists() {
            eprintln!(
                "{} is missing: cargo run --release -p fmu-packager -- --out build/fmus cogiro_plant cogiro_controller",
                f.display()
            );
            std::process::exit(1);
        }
    }
    let configurations = [
        ("plant solver 3 (Kutta 3(2), error control, default)", None),
        ("plant solver 1 (Dormand-Prince 5(4))", Some("1")),
        ("plant solver 2 (RK3, fixed 1 ms substeps)", Some("2")),
    ];
    for (label, solver) in configurations {
        let mut s = s.clone();
        if let Some(v) = solver {
            s.sets.push((VarRef::new("plant", "solver"), v.to_string()));
        }
        let mut walls = Vec::new();
        let mut sim = 0.0;
        for k in 0..runs {
            let start = Instant::now();
            let res = scenario::run(&s).expect("Case B runs");
            let wall = start.elapsed().as_secs_f64();
            sim = res.summary.stop - res.summary.start;
            println!(
                "case_b, {label}, run {}: {sim:.3} s simulated ({} points) in {wall:.3} s wall: {:.1}x real time (stepping alone {:.1}x); max position error {:.4} mm",
                k + 1,
                res.summary.points,
                sim / wall,
                res.summary.real_time_factor,
                res.summary.max_position_error_mm,
            );
            walls.push(wall);
        }
        walls.sort_by(f64::total_cmp);
        let best = walls[0];
        let median = walls[walls.len() / 2];
        println!(
            "case_b, {label}: best {best:.3} s ({:.1}x real time), median {median:.3} s ({:.1}x); target >= 500x",
            sim / best,
            sim / median
        );
    }
}

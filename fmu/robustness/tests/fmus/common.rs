//! Shared helpers of the test binary.
#![allow(dead_code)]

use fmu_robustness::*;

pub fn plant() -> Fmu {
    Fmu::plant()
}

pub fn controller() -> Fmu {
    Fmu::controller()
}

pub fn sensors() -> Fmu {
    Fmu::load(SENSORS)
}

/// `chi_hat_start` = the true no-load parameters (exact estimates).
pub fn exact_estimates(c: &Fmu) -> Starts {
    let robot = cogiro::preset::cogiro_robot();
    let chi = cogiro::dynamics::parameter_vector(&robot.platform, &robot.winches);
    c.array("chi_hat_start", chi.len())
        .into_iter()
        .zip(chi.iter().copied())
        .collect()
}

/// An environment variable as a number, or the default.
pub fn env_usize(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

//! The co-simulation through the two FMUs reproduces the core library's own
//! closed loop (`cogiro::closed_loop::ClosedLoop`, same step, same exchange)
//! to 1e-9 m at every communication point: the FMI layer adds nothing but
//! transport. Full Case B with the tuned gains, 20 s of Case A with the
//! paper's gains. Needs `build/fmus/*.fmu`.
//!
//! Observed: bit-identical (difference 0) at every point, provided the
//! reference advances by the same step the master passes to `fmi2DoStep`,
//! `t_(k+1) - t_k` with `t_k = k h`. With `h` itself instead (which differs in
//! the last bit at some steps) the two drift apart to 1.1e-6 m (Case A, paper
//! gains, 20 s) and 1.8e-7 m (Case B, tuned): the terminal sliding mode loop
//! amplifies round-off, so only an exact replica of the exchange can be
//! compared at 1e-9 m.

mod common;

use cogiro::closed_loop::ClosedLoop;
use cogiro::ode::Tolerance;
use cogiro::preset::{
    cogiro_paper_gains, controller_config, plant_config, solver_from_code, ControllerGains,
};
use cogiro_cosim::cogiro::scenario::{self, Case, GainPreset, Scenario};
use cogiro_cosim::{Preset, System, VarRef};
use nalgebra::Vector6;

/// The preset file's controller gains, on top of Table 6.
fn gains_from_preset(preset: &Preset) -> ControllerGains {
    let mut g = cogiro_paper_gains();
    for e in &preset.entries {
        let v: f64 = e
            .value
            .parse()
            .unwrap_or_else(|_| panic!("{}:{}: not a number: {}", preset.source, e.line, e.value));
        let index = |prefix: &str| -> Option<usize> {
            let rest = e.name.strip_prefix(prefix)?.strip_prefix('[')?;
            Some(rest.strip_suffix(']')?.parse::<usize>().ok()? - 1)
        };
        match e.name.as_str() {
            "beta" => g.beta = v,
            "gamma" => g.gamma = v,
            "rho" => g.rho = v,
            _ => {
                if let Some(i) = index("K1") {
                    g.k1[i] = v;
                } else if let Some(i) = index("K2") {
                    g.k2[i] = v;
                } else if let Some(i) = index("Lambda") {
                    g.lambda[i] = v;
                } else {
                    panic!("{}:{}: unexpected '{}'", preset.source, e.line, e.name);
                }
            }
        }
    }
    g
}

/// Start value of a plant parameter as declared in its modelDescription.
fn plant_start(sys: &System, name: &str) -> f64 {
    let v = sys
        .variables("plant")
        .unwrap()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("plant has no {name}"));
    v.start.as_deref().unwrap().parse().unwrap()
}

/// Run `case` with `preset` through the FMUs and through `ClosedLoop`; return
/// the largest |pose difference| (position and angles) over all points.
fn compare(
    case: Case,
    preset: GainPreset,
    stop: Option<f64>,
    plant_sets: &[(&str, &str)],
) -> (f64, f64, usize) {
    let (plant_fmu, controller_fmu) = common::require_cogiro_fmus();
    let mut s = Scenario::new(case, preset.clone());
    s.plant_fmu = plant_fmu;
    s.controller_fmu = controller_fmu;
    s.fmu_logging = false;
    s.stop = stop;
    // Every point: the reference is compared, and advanced, point by point.
    s.record_every = 1;
    s.sets = plant_sets
        .iter()
        .map(|(name, value)| (VarRef::new("plant", *name), value.to_string()))
        .collect();
    let sys = scenario::build(&s).unwrap();
    // The integrator as the FMU's start values (and the sets above) choose it.
    let set_or_start = |name: &str| -> f64 {
        plant_sets
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v.parse().unwrap())
            .unwrap_or_else(|| plant_start(&sys, name))
    };
    let tolerance = Tolerance {
        relative: set_or_start("tolerance"),
        absolute: set_or_start("absolute_tolerance"),
    };
    let code = set_or_start("solver") as i32;
    let solver = solver_from_code(code, set_or_start("max_step"))
        .unwrap_or_else(|| panic!("unknown solver {code}"));
    drop(sys);
    let res = scenario::run(&s).unwrap();

    let mut plant = plant_config();
    plant.payload.enabled = case == Case::B;
    assert_eq!(plant.payload.attach_time, res.info.payload_attach_time);
    assert_eq!(plant.payload.release_time, res.info.payload_release_time);
    plant.tolerance = tolerance;
    plant.solver = solver;
    let mut controller = controller_config();
    controller.gains = gains_from_preset(&Preset::load(preset.path()).unwrap());
    let mut cl = ClosedLoop::new(plant, controller, 0.0).unwrap();

    let rec = &res.recorder;
    let pose_cols: Vec<usize> = (1..=6)
        .map(|i| rec.column_index(&format!("plant.pose[{i}]")).unwrap())
        .collect();
    let torque_cols: Vec<usize> = (1..=8)
        .map(|i| {
            rec.column_index(&format!("controller.torque[{i}]"))
                .unwrap()
        })
        .collect();
    let h = s.step;
    let n = rec.len();
    let (mut max_pos, mut max_ang, mut max_torque, mut exact) = (0.0f64, 0.0f64, 0.0f64, 0);
    for (k, row) in rec.rows().enumerate() {
        let sample = cl.sample(h).unwrap();
        let d = Vector6::from_fn(|i, _| (row[pose_cols[i]] - sample.plant.kinematic.pose[i]).abs());
        max_pos = max_pos.max(d.fixed_rows::<3>(0).amax());
        max_ang = max_ang.max(d.fixed_rows::<3>(3).amax());
        exact += usize::from(d.amax() == 0.0);
        if k + 1 < n {
            // The step the master passed to fmi2DoStep: t_(k+1) - t_k with
            // t_k = t0 + k h (not h itself: the difference differs from h in
            // the last bits, and the last step is shortened to land on stop).
            let hk = rec.row(k + 1).unwrap()[0] - row[0];
            // Torques are compared where the controller's clock agrees (not
            // after the shortened last step).
            for (i, &c) in torque_cols.iter().enumerate() {
                max_torque = max_torque.max((row[c] - sample.control.torque[i]).abs());
            }
            cl.advance(&sample, hk).unwrap();
        }
    }
    println!(
        "{} {}: {n} points, max |pose diff| position {max_pos:e} m, angles {max_ang:e} rad, \
         max |torque diff| {max_torque:e} N m, {exact} points bit-identical",
        case,
        preset.label()
    );
    (max_pos, max_ang, n)
}

#[test]
fn case_b_tuned_equals_library() {
    let (pos, ang, n) = compare(Case::B, GainPreset::Tuned, None, &[]);
    assert!(n > 100_000);
    assert!(pos <= 1e-9, "position differs by {pos} m");
    assert!(ang <= 1e-9, "angles differ by {ang} rad");
}

#[test]
fn case_a_paper_20s_equals_library() {
    let (pos, ang, n) = compare(Case::A, GainPreset::Paper, Some(20.0), &[]);
    assert_eq!(n, 20_001);
    assert!(pos <= 1e-9, "position differs by {pos} m");
    assert!(ang <= 1e-9, "angles differ by {ang} rad");
}

#[test]
fn case_b_tuned_dormand_prince_equals_library() {
    // The plant's Dormand-Prince solver chosen through its parameters, at
    // the tolerance of a reference run.
    let sets = [
        ("solver", "1"),
        ("tolerance", "1e-8"),
        ("absolute_tolerance", "1e-9"),
    ];
    let (pos, ang, n) = compare(Case::B, GainPreset::Tuned, None, &sets);
    assert!(n > 100_000);
    assert!(pos <= 1e-9, "position differs by {pos} m");
    assert!(ang <= 1e-9, "angles differ by {ang} rad");
}

#[test]
fn case_b_tuned_fixed_step_solver_equals_library() {
    // The plant's fixed-step solver chosen through its parameters.
    let (pos, ang, n) = compare(Case::B, GainPreset::Tuned, None, &[("solver", "2")]);
    assert!(n > 100_000);
    assert!(pos <= 1e-9, "position differs by {pos} m");
    assert!(ang <= 1e-9, "angles differ by {ang} rad");
}

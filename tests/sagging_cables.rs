//! The plant with sagging cables (`cable_model` = 2) against physics: the
//! start holds (the exit points carry the platform and the cables' weight),
//! the sag is the taut cable's w l^2 / (8 T), and as the linear mass goes
//! to zero the plant becomes the elastic one; bad linear masses are refused.

use cogiro::dynamics::catenary_3d;
use cogiro::plant::{Plant, PlantConfig, PlantError};
use cogiro::preset::{plant_config, CableModel, CableVector};
use cogiro::robot::holding_torques;
use nalgebra::Vector6;

#[path = "support/cable_models.rs"]
mod cable_models;
use cable_models::{cable_config, rotation};

fn config(model: CableModel, mass_scale: f64) -> PlantConfig {
    let mut config = cable_config(model, 1e-8);
    config.robot.cables.linear_mass *= mass_scale;
    config
}

#[test]
fn the_sagging_plant_stays_put_at_the_start_and_its_exits_carry_all_the_weight() {
    let config = config(CableModel::Sagging, 1.0);
    let robot = config.robot.clone();
    let mut plant = Plant::new(config.clone()).unwrap();
    let torque = plant.start_torques().unwrap();
    let out = plant.outputs(&torque, &Vector6::zeros()).unwrap();
    // Statics of platform + cables: the exit points' vertical pulls carry
    // the platform's weight and every cable's, m_p g + sum m_lin L0 g.
    let g = 9.81;
    let lengths = out.kinematic.unstretched_lengths;
    let mut lift = 0.0;
    let mut cable_weight = 0.0;
    for i in 0..8 {
        let exit = robot.geometry.base_points[i];
        let p = config.pose_start;
        let rot = rotation(&p);
        let attach = p.fixed_rows::<3>(0) + rot * robot.geometry.platform_points[i];
        let c = catenary_3d(
            &exit,
            &attach,
            &robot.gravity,
            lengths[i],
            robot.cables.stiffness[i],
            robot.cables.linear_mass[i],
            None,
        )
        .unwrap();
        // The cable pulls A towards itself; A holds it up with the opposite force.
        lift -= c.tension_at_exit * c.direction_at_exit[2];
        cable_weight += robot.cables.linear_mass[i] * lengths[i] * g;
        // The platform's tension output is the catenary's at B.
        assert!(
            (out.tensions[i] - c.tension_at_platform).abs() < 1e-6,
            "cable {}",
            i + 1
        );
    }
    let platform_weight = robot.platform.mass() * g;
    assert!(
        (lift - platform_weight - cable_weight).abs() < 1e-6 * platform_weight,
        "lift {lift} vs {platform_weight} + {cable_weight}"
    );
    // The start torques hold the cables' weight too: they differ from the
    // rigid holding torques.
    let (rigid, _) = holding_torques(&robot, &robot.platform, &config.pose_start);
    eprintln!(
        "start torques minus rigid holding torques: {:?} N m; cable weight {cable_weight:.2} N",
        (torque - rigid).as_slice()
    );
    assert!((torque - rigid).amax() > 1e-3);
    // Stays put for 0.5 s.
    let start = plant.pose();
    let mut drift: f64 = 0.0;
    for _ in 0..500 {
        plant.step(&torque, &Vector6::zeros(), 1e-3).unwrap();
        drift = drift.max((plant.pose() - start).amax());
    }
    eprintln!("sagging start: drift over 0.5 s {drift:.2e}");
    assert!(drift < 1e-8, "drift {drift}");
    assert_eq!(out.slack_cables, 0);
}

#[test]
fn the_sag_is_the_taut_cables_w_l2_over_8t() {
    let config = config(CableModel::Sagging, 1.0);
    let plant = Plant::new(config.clone()).unwrap();
    let torque = plant.start_torques().unwrap();
    let out = plant.outputs(&torque, &Vector6::zeros()).unwrap();
    let sags = plant.cable_sags();
    for i in 0..8 {
        let l = out.kinematic.cable_lengths[i];
        let w = config.robot.cables.linear_mass[i] * 9.81;
        let parabola = w * l * l / (8.0 * out.tensions[i]);
        let rel = (sags[i] / parabola - 1.0).abs();
        eprintln!(
            "cable {}: sag {:.3} mm, w l^2/(8T) {:.3} mm",
            i + 1,
            sags[i] * 1e3,
            parabola * 1e3
        );
        // The tension varies along the cable by w times its drop: about 1 %.
        assert!(rel < 0.02, "cable {}: {} vs {parabola}", i + 1, sags[i]);
    }
    let rigid = Plant::new(plant_config()).unwrap();
    assert_eq!(rigid.cable_sags(), CableVector::zeros());
}

#[test]
fn as_the_linear_mass_vanishes_the_sagging_plant_becomes_the_elastic_one() {
    let run = |model: CableModel, scale: f64| -> Vec<Vector6<f64>> {
        let config = config(model, scale);
        let robot = config.robot.clone();
        let (holding, _) = holding_torques(&robot, &robot.platform, &config.pose_start);
        let mut plant = Plant::new(config).unwrap();
        let mut poses = Vec::new();
        for k in 0..300 {
            let t = k as f64 * 1e-3;
            let torque = holding
                + CableVector::from_fn(|i, _| {
                    2.0 * (std::f64::consts::TAU * (0.7 + 0.23 * i as f64) * t).sin()
                });
            plant.step(&torque, &Vector6::zeros(), 1e-3).unwrap();
            poses.push(plant.pose());
        }
        poses
    };
    let elastic = run(CableModel::Elastic, 1.0);
    let deviation = |scale: f64| {
        let sagging = run(CableModel::Sagging, scale);
        (sagging.iter().zip(&elastic))
            .map(|(s, e)| (s - e).amax())
            .fold(0.0, f64::max)
    };
    let deviations: Vec<f64> = [1.0, 0.1, 0.01, 0.0]
        .iter()
        .map(|&s| deviation(s))
        .collect();
    eprintln!("sagging vs elastic at linear mass x1, x0.1, x0.01, x0: {deviations:?}");
    for w in deviations.windows(2) {
        assert!(w[1] < 0.2 * w[0], "{deviations:?}");
    }
    assert!(deviations[3] < 1e-9, "{deviations:?}");
}

#[test]
fn bad_linear_masses_are_refused_by_name() {
    for (i, bad) in [(3, -0.1), (0, f64::NAN), (7, f64::INFINITY)] {
        let mut config = config(CableModel::Sagging, 1.0);
        config.robot.cables.linear_mass[i] = bad;
        match Plant::new(config) {
            Err(PlantError::Parameter(p)) => {
                assert_eq!(p.name, format!("cable_linear_mass[{}]", i + 1))
            }
            other => panic!("{other:?}"),
        }
    }
}

/// A stiffer rope starts too: the start balances the platform as well as
/// the catenaries resolve their forces (EA x 1e-12 per cable), not to a
/// fixed 1e-9 of the weight that a rope ten times stiffer cannot reach; and
/// the plant stays put.
#[test]
fn stiffer_sagging_ropes_start_and_stay_put() {
    for factor in [10.0, 30.0, 100.0, 1000.0] {
        let mut config = config(CableModel::Sagging, 1.0);
        config.robot.cables.stiffness *= factor;
        config.robot.cables.damping *= factor;
        let mut plant = Plant::new(config.clone()).unwrap_or_else(|e| panic!("EA x {factor}: {e}"));
        let torque = plant.start_torques().unwrap();
        let start = plant.pose();
        let mut drift: f64 = 0.0;
        for _ in 0..200 {
            plant.step(&torque, &Vector6::zeros(), 1e-3).unwrap();
            drift = drift.max((plant.pose() - start).amax());
        }
        eprintln!("EA x {factor}: drift over 0.2 s {drift:.2e}");
        assert!(drift < 1e-6, "EA x {factor}: drift {drift}");
    }
}

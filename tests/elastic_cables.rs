//! The plant with elastic cables (`cable_model` = 1), checked against
//! physics computed here, independently of the core's dynamics.
//!
//! The geometry, the cable lengths l_i = |p + R b_i - a_i| and the potential
//! energy -g . (M p + R MS) come from nalgebra's axis-angle rotations
//! R = Rot(x, phi) Rot(y, theta) Rot(z, psi); the elastic energy of a taut
//! cable is EA (l - L0)^2 / (2 L0), with L0 = r q from the plant's winch
//! angles; the platform's kinetic energy from chi_p as in
//! tests/power_balance.rs.
//!
//! - statics: the stiffness with the winches locked, J^T diag(EA / L0) J +
//!   sum t_i H_i + H_V (J_i and H_i the gradient and Hessian of l_i, H_V the
//!   Hessian of the potential energy, all by finite differences of the
//!   functions above) equals the finite-difference derivative of the plant's
//!   generalised force A(x) x_ddot; a load step settles at K^-1 f.
//! - energy: with damping and friction off and the torques held, motor
//!   work = change of kinetic + potential + elastic energy + the drum term
//!   (docs/model.md, section 11); with them on, the loss is never negative.
//! - rigid limit: the trajectory tends to the rigid plant's as EA grows.
//! - slack: a cable paid out carries exactly zero and is counted slack.

use cogiro::dynamics::{
    elastic_dynamics, platform_mass_matrix, ForwardModel, Inputs, PlatformState, WinchFactors,
    WinchState,
};
use cogiro::kinematics::CableState;
use cogiro::ode::Solver;
use cogiro::plant::{Plant, PlantConfig, PlantError};
use cogiro::preset::{plant_config, CableModel, CableVector, RobotParameters, CABLES};
use cogiro::robot::holding_torques;
use nalgebra::{Matrix3, Matrix6, Rotation3, SMatrix, Vector3, Vector6};

#[path = "support/cable_models.rs"]
mod cable_models;
use cable_models::{cable_config, rotation};

fn omega(pose: &Vector6<f64>, rates: &Vector6<f64>) -> Vector3<f64> {
    let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), pose[3]);
    let ry = Rotation3::from_axis_angle(&Vector3::y_axis(), pose[4]);
    Vector3::x() * rates[3] + rx * Vector3::y() * rates[4] + (rx * ry) * Vector3::z() * rates[5]
}

/// |p + R b_i - a_i| \[m\].
fn length(robot: &RobotParameters, pose: &Vector6<f64>, i: usize) -> f64 {
    let g = &robot.geometry;
    let p = pose.fixed_rows::<3>(0).into_owned();
    (p + rotation(pose) * g.platform_points[i] - g.base_points[i]).norm()
}

/// -g . (M p + R MS) \[J\].
fn potential(robot: &RobotParameters, pose: &Vector6<f64>) -> f64 {
    let c = &robot.platform.0;
    let p = pose.fixed_rows::<3>(0).into_owned();
    let ms = rotation(pose) * Vector3::new(c[6], c[7], c[8]);
    -robot.gravity.dot(&(p * c[9] + ms))
}

/// Kinetic energy of the platform \[J\].
fn platform_kinetic(robot: &RobotParameters, pose: &Vector6<f64>, rates: &Vector6<f64>) -> f64 {
    let c = &robot.platform.0;
    let r = rotation(pose);
    let w = omega(pose, rates);
    let p_dot = rates.fixed_rows::<3>(0).into_owned();
    let inertia = Matrix3::new(c[0], c[1], c[2], c[1], c[3], c[4], c[2], c[4], c[5]);
    let ms = r * Vector3::new(c[6], c[7], c[8]);
    let wp = r.transpose() * w;
    0.5 * c[9] * p_dot.norm_squared() + p_dot.dot(&w.cross(&ms)) + 0.5 * wp.dot(&(inertia * wp))
}

fn unit(k: usize) -> Vector6<f64> {
    let mut e = Vector6::zeros();
    e[k] = 1.0;
    e
}

/// Gradient and Hessian of f at x by central differences (step h).
fn gradient_hessian(
    f: impl Fn(&Vector6<f64>) -> f64,
    x: &Vector6<f64>,
    h: f64,
) -> (Vector6<f64>, Matrix6<f64>) {
    let mut g = Vector6::zeros();
    let mut hess = Matrix6::zeros();
    let f0 = f(x);
    for a in 0..6 {
        let ea = unit(a) * h;
        g[a] = (f(&(x + ea)) - f(&(x - ea))) / (2.0 * h);
        for b in 0..6 {
            let eb = unit(b) * h;
            hess[(a, b)] = if a == b {
                (f(&(x + ea)) - 2.0 * f0 + f(&(x - ea))) / (h * h)
            } else {
                (f(&(x + ea + eb)) - f(&(x + ea - eb)) - f(&(x - ea + eb)) + f(&(x - ea - eb)))
                    / (4.0 * h * h)
            };
        }
    }
    (g, hess)
}

fn elastic_config(tolerance: f64) -> PlantConfig {
    cable_config(CableModel::Elastic, tolerance)
}

/// The plant's generalised cable-and-gravity force A(x) x_ddot at rest at
/// `pose`, the winches at `angles` (no disturbance).
fn plant_force(robot: &RobotParameters, pose: &Vector6<f64>, angles: &CableVector) -> Vector6<f64> {
    let cables = CableState::new(&robot.geometry, pose);
    let zero = Vector6::zeros();
    let factors = WinchFactors::new(robot);
    let model = ForwardModel {
        robot,
        factors: &factors,
        platform: &robot.platform,
    };
    let d = elastic_dynamics(
        &model,
        &PlatformState::new(&cables, &zero),
        &WinchState {
            angle: *angles,
            speed: CableVector::zeros(),
        },
        &Inputs {
            torque: &CableVector::zeros(),
            disturbance: &zero,
        },
    )
    .unwrap();
    platform_mass_matrix(&robot.platform, &cables) * d.acceleration
}

/// The locked-winch stiffness at x0 from the independent functions:
/// J^T diag(EA / L0) J + sum t_i H_i + H_V.
fn expected_stiffness(
    robot: &RobotParameters,
    pose: &Vector6<f64>,
    l0: &CableVector,
) -> Matrix6<f64> {
    let h = 1e-4;
    let (_, mut k) = gradient_hessian(|x| potential(robot, x), pose, h);
    for i in 0..CABLES {
        let (j, hess) = gradient_hessian(|x| length(robot, x, i), pose, h);
        let ea = robot.cables.stiffness[i];
        let t = ea * (length(robot, pose, i) - l0[i]) / l0[i];
        k += j * j.transpose() * (ea / l0[i]) + hess * t;
    }
    k
}

#[test]
fn the_start_is_an_equilibrium_and_the_stiffness_is_the_elastic_plus_geometric_term() {
    let config = elastic_config(1e-9);
    let robot = config.robot.clone();
    let x0 = config.pose_start;
    let plant = Plant::new(config).unwrap();
    let l0 = plant.kinematic_outputs().unstretched_lengths;
    let angles = *plant.winch_angles();
    assert_eq!(l0, angles.component_mul(&robot.winches.ratio));
    // Pre-stretched: each cable carries the holding tension at x0.
    let (holding, solution) = holding_torques(&robot, &robot.platform, &x0);
    for i in 0..CABLES {
        let t = robot.cables.stiffness[i] * (length(&robot, &x0, i) - l0[i]) / l0[i];
        assert!(
            (t - solution.tensions[i]).abs() < 1e-6 * t,
            "cable {i}: {t}"
        );
    }
    let out = plant.outputs(&holding, &Vector6::zeros()).unwrap();
    assert!(out.acceleration.amax() < 1e-9, "{:?}", out.acceleration);
    assert!((out.tensions - solution.tensions).amax() < 1e-6);
    assert_eq!(out.slack_cables, 0);

    // -dF/dx by central differences of the plant's force.
    let h = 1e-6;
    let mut k_plant = Matrix6::zeros();
    for b in 0..6 {
        let e = unit(b) * h;
        let column = (plant_force(&robot, &(x0 + e), &angles)
            - plant_force(&robot, &(x0 - e), &angles))
            / (-2.0 * h);
        k_plant.set_column(b, &column);
    }
    let k = expected_stiffness(&robot, &x0, &l0);
    let scale = k.amax();
    let error = (k_plant - k).amax();
    eprintln!("stiffness at x0: largest entry {scale:.4e}, mismatch {error:.3e}");
    assert!(error < 1e-6 * scale, "{error} of {scale}\n{k_plant}\n{k}");
    // The platform's modes with the winches locked, for docs/model.md:
    // A^-1 K through the Cholesky factor of A, and the damping ratio of the
    // stiffness-proportional cable damping, zeta = omega tau / 2.
    let a = platform_mass_matrix(&robot.platform, &CableState::new(&robot.geometry, &x0));
    let l_inv = a.cholesky().unwrap().l().try_inverse().unwrap();
    let symmetric = l_inv * k * l_inv.transpose();
    let eigenvalues = ((symmetric + symmetric.transpose()) * 0.5)
        .symmetric_eigen()
        .eigenvalues;
    let mut omegas: Vec<f64> = eigenvalues.iter().map(|l| l.sqrt()).collect();
    omegas.sort_by(f64::total_cmp);
    let tau = robot.cables.damping[0] / robot.cables.stiffness[0];
    eprintln!(
        "locked-winch modes at x0 [Hz]: {:?}; damping ratios {:?}; holding tensions {:?} N",
        omegas
            .iter()
            .map(|w| w / std::f64::consts::TAU)
            .collect::<Vec<_>>(),
        omegas.iter().map(|w| w * tau / 2.0).collect::<Vec<_>>(),
        solution.tensions.as_slice()
    );
    assert!(eigenvalues.min() > 0.0, "the start is a stable equilibrium");
    // Without the geometric and gravity terms the match fails: the test sees them.
    let mut elastic_only = Matrix6::zeros();
    for i in 0..CABLES {
        let (j, _) = gradient_hessian(|x| length(&robot, x, i), &x0, 1e-4);
        elastic_only += j * j.transpose() * (robot.cables.stiffness[i] / l0[i]);
    }
    assert!((k_plant - elastic_only).amax() > 1e3 * error);
}

#[test]
fn a_load_step_settles_where_the_stiffness_says() {
    let mut config = elastic_config(1e-9);
    // Winches locked by a huge inertia (no friction), damping raised so the
    // platform settles within the run.
    config.robot.winches.inertia = CableVector::repeat(1e9);
    config.robot.winches.viscous = CableVector::zeros();
    config.robot.winches.coulomb = CableVector::zeros();
    config.robot.cables.damping = config.robot.cables.stiffness * 0.02;
    let robot = config.robot.clone();
    let x0 = config.pose_start;
    let mut plant = Plant::new(config).unwrap();
    let l0 = plant.kinematic_outputs().unstretched_lengths;
    let (holding, _) = holding_torques(&robot, &robot.platform, &x0);
    // 200 N along x and 100 N up, 20 N m about z (moment about the origin).
    let load = Vector6::new(200.0, 0.0, 100.0, 0.0, 0.0, 20.0);
    for _ in 0..4000 {
        plant.step(&holding, &load, 1e-3).unwrap();
    }
    // The generalised load: E^T [f; n], E = diag(I, T), T the Euler-rate map at x0.
    let t_map = {
        let mut t = Matrix3::zeros();
        for k in 0..3 {
            t.set_column(k, &omega(&x0, &unit(3 + k)));
        }
        t
    };
    let n = t_map.transpose() * load.fixed_rows::<3>(3);
    let generalised = Vector6::new(load[0], load[1], load[2], n[0], n[1], n[2]);
    let k = expected_stiffness(&robot, &x0, &l0);
    let predicted = k.lu().solve(&generalised).unwrap();
    let moved = plant.pose() - x0;
    let error = (moved - predicted).amax();
    eprintln!(
        "load step: moved {:?}, predicted {:?}, error {error:.3e}, rest speed {:.3e}",
        moved.as_slice(),
        predicted.as_slice(),
        plant.velocity().amax()
    );
    assert!(
        predicted.amax() > 1e-4,
        "the load moves the platform: {predicted}"
    );
    // Linear prediction: its error is second order in the displacement.
    assert!(error < 2e-2 * predicted.amax(), "{moved} vs {predicted}");
    assert!(plant.velocity().amax() < 1e-4 * predicted.amax());
}

/// The payload's weight on the default rope, the winches held: at x3,
/// where Case B attaches it, the platform sinks to K^-1 f, with K the
/// locked-winch stiffness of the loaded platform and f the payload's
/// generalised weight. An encoder loop sees this stretch only through its
/// own model of the tensions (docs/tuning.md, elastic cables), so it bounds
/// what such a loop can hold at the attach before its mass estimate
/// catches up.
#[test]
fn the_payload_sinks_the_platform_by_its_weight_over_the_stiffness() {
    // The winches held by a huge inertia, no friction; `damping`: the
    // cable damping as a multiple of EA [s].
    let hold_at_x3 = |damping: Option<f64>| {
        let mut config = elastic_config(1e-9);
        config.pose_start = cogiro::preset::cogiro_trajectory().poses[3];
        config.robot.winches.inertia = CableVector::repeat(1e9);
        config.robot.winches.viscous = CableVector::zeros();
        config.robot.winches.coulomb = CableVector::zeros();
        if let Some(tau) = damping {
            config.robot.cables.damping = config.robot.cables.stiffness * tau;
        }
        config.payload = cogiro::plant::PayloadSchedule {
            enabled: true,
            attach_time: 1e-3,
            release_time: f64::INFINITY,
        };
        config
    };
    let config = hold_at_x3(Some(0.02));
    let x3 = config.pose_start;
    let robot = config.robot.clone();
    let mut loaded = robot.clone();
    loaded.platform = robot.platform_with_payload;
    // The start torques hold the platform without the payload.
    let (holding, _) = holding_torques(&robot, &robot.platform, &x3);
    let run = |config: PlantConfig| {
        let mut plant = Plant::new(config).unwrap();
        let l0 = plant.kinematic_outputs().unstretched_lengths;
        let mut peak: f64 = 0.0;
        for _ in 0..5000 {
            plant.step(&holding, &Vector6::zeros(), 1e-3).unwrap();
            peak = peak.max((plant.pose() - x3).fixed_rows::<3>(0).norm());
        }
        (plant.pose() - x3, peak, l0)
    };
    // Heavily damped (20 ms), it settles where the stiffness says.
    let (moved, _, l0) = run(config);
    let h = 1e-4;
    let (g_empty, _) = gradient_hessian(|x| potential(&robot, x), &x3, h);
    let (g_loaded, _) = gradient_hessian(|x| potential(&loaded, x), &x3, h);
    let weight = -(g_loaded - g_empty);
    let k = expected_stiffness(&loaded, &x3, &l0);
    let predicted = k.lu().solve(&weight).unwrap();
    let error = (moved - predicted).amax();
    let settled = moved.fixed_rows::<3>(0).norm();
    // With the default rope's damping (2 ms) it overshoots on the way.
    let (_, peak, _) = run(hold_at_x3(None));
    eprintln!(
        "payload at x3, winches held: weight {:.1} N; settles {:.2} mm lower, {:.2} mm in all (predicted {:?}, error {error:.2e}); with the default damping the platform's point moves by up to {:.2} mm",
        -weight[2],
        -moved[2] * 1e3,
        settled * 1e3,
        predicted.as_slice(),
        peak * 1e3
    );
    // It sinks (z down) and by what the stiffness says, to the second-order
    // error of a linear prediction; lightly damped, it overshoots.
    assert!(predicted[2] < 0.0 && moved[2] < 0.0);
    assert!(error < 3e-2 * predicted.amax(), "{moved} vs {predicted}");
    assert!(peak > 1.2 * settled, "{peak} vs {settled}");
}

/// Mechanical energy with elastic cables: platform kinetic + potential +
/// winch kinetic + elastic \[J\].
fn energy(robot: &RobotParameters, plant: &Plant) -> f64 {
    let pose = plant.pose();
    let rates = plant.velocity();
    let w = &robot.winches;
    let l0 = plant.winch_angles().component_mul(&w.ratio);
    let speeds = *plant.winch_speeds();
    let mut e = platform_kinetic(robot, &pose, &rates) + potential(robot, &pose);
    for i in 0..CABLES {
        e += 0.5 * w.inertia[i] * speeds[i] * speeds[i];
        let stretch = length(robot, &pose, i) - l0[i];
        if stretch > 0.0 {
            e += 0.5 * robot.cables.stiffness[i] * stretch * stretch / l0[i];
        }
    }
    e
}

/// The drum term's power 1/2 EA e^2 L0_dot \[W\]: the elastic energy the
/// cable takes onto the drum, where the model winds it as unstretched.
fn drum_power(robot: &RobotParameters, plant: &Plant) -> f64 {
    let pose = plant.pose();
    let r = &robot.winches.ratio;
    let l0 = plant.winch_angles().component_mul(r);
    let l0_dot = plant.winch_speeds().component_mul(r);
    (0..CABLES)
        .map(|i| {
            let e = (length(robot, &pose, i) - l0[i]) / l0[i];
            if e > 0.0 {
                0.5 * robot.cables.stiffness[i] * e * e * l0_dot[i]
            } else {
                0.0
            }
        })
        .sum()
}

struct Balance {
    /// Motor work \[J\].
    work: f64,
    /// Change of mechanical energy \[J\].
    energy_change: f64,
    /// Integral of the drum term \[J\].
    drum: f64,
    /// Integral of |drum term| \[J\].
    drum_bound: f64,
    /// Least loss W - dE - drum over a 10 ms window \[J\].
    least_window_loss: f64,
    /// Gross motor work \[J\].
    gross_work: f64,
}

/// Runs `config` for 1 s with the holding torques held (plus a constant
/// offset per winch) from a moving start, 0.1 ms steps.
fn run_balance(config: PlantConfig) -> Balance {
    let robot = config.robot.clone();
    let (holding, _) = holding_torques(&robot, &robot.platform, &config.pose_start);
    let torque = holding + CableVector::from_fn(|i, _| 0.3 * ((i as f64) * 1.7).sin());
    let mut plant = Plant::new(config).unwrap();
    let h = 1e-4;
    let start = energy(&robot, &plant);
    let (mut work, mut drum, mut drum_bound, mut gross_work) = (0.0, 0.0, 0.0, 0.0);
    let mut least_window_loss = f64::INFINITY;
    let (mut window_start, mut window_work, mut window_drum) = (start, 0.0, 0.0);
    let mut p0 = drum_power(&robot, &plant);
    for k in 0..5000 {
        // Simpson over two steps of the same torque.
        let q0 = *plant.winch_angles();
        plant.step(&torque, &Vector6::zeros(), h).unwrap();
        let p1 = drum_power(&robot, &plant);
        plant.step(&torque, &Vector6::zeros(), h).unwrap();
        let p2 = drum_power(&robot, &plant);
        let step_work = -torque.dot(&(plant.winch_angles() - q0));
        let step_drum = 2.0 * h / 6.0 * (p0 + 4.0 * p1 + p2);
        work += step_work;
        gross_work += step_work.abs();
        drum += step_drum;
        drum_bound += 2.0 * h / 6.0 * (p0.abs() + 4.0 * p1.abs() + p2.abs());
        window_work += step_work;
        window_drum += step_drum;
        p0 = p2;
        if (k + 1) % 50 == 0 {
            let now = energy(&robot, &plant);
            least_window_loss =
                least_window_loss.min(window_work - (now - window_start) - window_drum);
            (window_start, window_work, window_drum) = (now, 0.0, 0.0);
        }
    }
    Balance {
        work,
        energy_change: energy(&robot, &plant) - start,
        drum,
        drum_bound,
        least_window_loss,
        gross_work,
    }
}

#[test]
fn without_damping_or_friction_motor_work_is_the_energy_change_plus_the_drum_term() {
    let mut config = elastic_config(1e-11);
    config.robot.winches.viscous = CableVector::zeros();
    config.robot.winches.coulomb = CableVector::zeros();
    config.robot.cables.damping = CableVector::zeros();
    config.velocity_start = Vector6::new(0.05, -0.03, 0.02, 0.01, -0.01, 0.02);
    let b = run_balance(config);
    let residual = b.work - b.energy_change - b.drum;
    eprintln!(
        "conservative run: work {:.6} J (gross {:.6} J), energy change {:.6} J, drum term {:.3e} J \
         (bound {:.3e} J), residual {residual:.3e} J",
        b.work, b.gross_work, b.energy_change, b.drum, b.drum_bound
    );
    assert!(b.gross_work > 1.0, "the motors work: {}", b.gross_work);
    // Without the drum term the balance misses by at most its bound...
    assert!((b.work - b.energy_change).abs() <= b.drum_bound + 1e-6);
    // ...and with it the balance closes to the integration error.
    assert!(residual.abs() < 1e-6 * b.gross_work, "{residual}");
    assert!(
        residual.abs() < 1e-2 * b.drum.abs(),
        "the drum term is resolved"
    );
}

#[test]
fn with_damping_and_friction_the_loss_is_never_negative() {
    let mut config = elastic_config(1e-11);
    config.velocity_start = Vector6::new(0.05, -0.03, 0.02, 0.01, -0.01, 0.02);
    let b = run_balance(config);
    let loss = b.work - b.energy_change - b.drum;
    eprintln!(
        "dissipative run: loss {loss:.6} J, least 10 ms loss {:.3e} J",
        b.least_window_loss
    );
    assert!(loss > 1e-3, "friction and damping take energy: {loss}");
    assert!(b.least_window_loss > -1e-8, "{}", b.least_window_loss);
}

#[test]
fn as_ea_grows_the_elastic_plant_tends_to_the_rigid_one() {
    let run = |model: CableModel, scale: f64| -> Vec<Vector6<f64>> {
        let mut config = elastic_config(1e-10);
        config.robot.cables.model = model;
        config.robot.cables.stiffness *= scale;
        config.robot.cables.damping *= scale;
        let robot = config.robot.clone();
        let (holding, _) = holding_torques(&robot, &robot.platform, &config.pose_start);
        let mut plant = Plant::new(config).unwrap();
        let mut poses = Vec::new();
        for k in 0..500 {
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
    let rigid = run(CableModel::Rigid, 1.0);
    let motion = rigid
        .iter()
        .map(|p| (p - rigid[0]).amax())
        .fold(0.0, f64::max);
    let deviations: Vec<f64> = [10.0, 100.0, 1000.0]
        .iter()
        .map(|&s| {
            let elastic = run(CableModel::Elastic, s);
            (elastic.iter().zip(&rigid))
                .map(|(e, r)| (e - r).amax())
                .fold(0.0, f64::max)
        })
        .collect();
    eprintln!("rigid limit: motion {motion:.3e}, deviation at EA x10, x100, x1000: {deviations:?}");
    assert!(motion > 1e-4, "the platform moves: {motion}");
    for w in deviations.windows(2) {
        assert!(w[1] < 0.3 * w[0], "{deviations:?}");
    }
    assert!(deviations[2] < 1e-3 * motion, "{deviations:?}");
}

#[test]
fn a_cable_paid_out_goes_slack_and_carries_nothing() {
    let config = elastic_config(1e-8);
    let robot = config.robot.clone();
    let (mut torque, _) = holding_torques(&robot, &robot.platform, &config.pose_start);
    let mut plant = Plant::new(config).unwrap();
    // Winch 1's motor unwinds, harder than its Coulomb friction (3 N m) holds, for 0.2 s.
    torque[0] = -5.0;
    let mut slack_seen = false;
    for _ in 0..200 {
        plant.step(&torque, &Vector6::zeros(), 1e-3).unwrap();
        let out = plant.outputs(&torque, &Vector6::zeros()).unwrap();
        let stretch = out.kinematic.cable_stretches[0];
        if stretch < 0.0 {
            slack_seen = true;
            assert_eq!(out.tensions[0], 0.0);
            assert!(out.slack_cables >= 1);
        }
        assert!(out.tensions.iter().all(|&t| t >= 0.0));
    }
    assert!(slack_seen, "cable 1 went slack");
    let k = plant.kinematic_outputs();
    assert!((k.cable_stretches[0] - (k.cable_lengths[0] - k.unstretched_lengths[0])).abs() < 1e-12);
}

#[test]
fn bad_cable_parameters_are_refused_by_name() {
    let refused = |f: &dyn Fn(&mut PlantConfig)| {
        let mut config = elastic_config(1e-6);
        f(&mut config);
        match Plant::new(config) {
            Err(PlantError::Parameter(e)) => e.name,
            other => panic!("{other:?}"),
        }
    };
    assert_eq!(refused(&|c| c.robot.cables.stiffness[2] = 0.0), "EA[3]");
    assert_eq!(refused(&|c| c.robot.cables.stiffness[0] = -1.0), "EA[1]");
    assert_eq!(
        refused(&|c| c.robot.cables.stiffness[7] = f64::NAN),
        "EA[8]"
    );
    assert_eq!(
        refused(&|c| c.robot.cables.damping[4] = -1.0),
        "cable_damping[5]"
    );
    assert_eq!(
        refused(&|c| c.robot.cables.damping[1] = f64::INFINITY),
        "cable_damping[2]"
    );
    // Also with rigid cables: a bad value does not wait for the switch.
    assert_eq!(
        refused(&|c| {
            c.robot.cables.model = CableModel::Rigid;
            c.robot.cables.stiffness[5] = f64::NAN;
        }),
        "EA[6]"
    );
}

#[test]
fn rigid_winch_angles_follow_the_cables() {
    let config = plant_config();
    let r = config.robot.winches.ratio;
    let plant = Plant::new(config).unwrap();
    let k = plant.kinematic_outputs();
    assert_eq!(*plant.winch_angles(), k.cable_lengths.component_div(&r));
    assert_eq!(k.cable_stretches, CableVector::zeros());
    assert_eq!(k.unstretched_lengths, k.cable_lengths);
    let _: SMatrix<f64, CABLES, 1> = *plant.winch_speeds();
}

/// The stiff cable modes (EA / L0 ~ 1e5 N/m on the platform and the reflected
/// winch inertias) leave the default error-controlled solvers a few substeps
/// per millisecond: the figure is printed for docs/benchmarks.md, the bound
/// asserted is loose.
#[test]
fn the_error_controlled_solvers_take_few_substeps_per_millisecond() {
    for solver in [Solver::Kutta32, Solver::DormandPrince] {
        let mut config = elastic_config(1e-6);
        config.solver = solver;
        let robot = config.robot.clone();
        let (holding, _) = holding_torques(&robot, &robot.platform, &config.pose_start);
        let mut plant = Plant::new(config).unwrap();
        let steps = 2000;
        let clock = std::time::Instant::now();
        for k in 0..steps {
            let t = k as f64 * 1e-3;
            let torque = holding
                + CableVector::from_fn(|i, _| {
                    2.0 * (std::f64::consts::TAU * (0.7 + 0.23 * i as f64) * t).sin()
                });
            plant.step(&torque, &Vector6::zeros(), 1e-3).unwrap();
        }
        let s = plant.statistics();
        let per_ms = s.accepted as f64 / steps as f64;
        eprintln!(
            "{solver:?}: {per_ms:.2} accepted substeps per ms ({} rejected) over 2 s, {:.1} us per 1 ms step",
            s.rejected,
            clock.elapsed().as_secs_f64() * 1e6 / steps as f64
        );
        assert!((1.0..=20.0).contains(&per_ms), "{per_ms}");
    }
}

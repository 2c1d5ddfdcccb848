//! Power balance of the whole plant, winches included.
//!
//! The plant alone (no payload, no disturbance wrench) is driven by the
//! holding torques of x0 plus a smooth sinusoid of 5 N m per winch (above
//! the Coulomb torque F_c = 3 N m), so that the platform and the winches move, and integrated in 0.1 ms steps by
//! Dormand-Prince at a tolerance of 1e-10. Over the run the work of the
//! motors must equal the change of kinetic energy (platform and winches)
//! plus potential energy plus the friction dissipation, and the dissipation
//! the plant shows (motor work minus the change of mechanical energy over
//! each 10 ms window) is never negative.
//!
//! Every energy is computed here from the state and the parameters, not
//! from the core's dynamics: the rotation R = Rot(x, phi) Rot(y, theta)
//! Rot(z, psi) and omega from nalgebra's axis-angle rotations, the cable
//! lengths |p + R b_i - a_i| and speeds u_i . (p_dot + omega x R b_i), the
//! platform's kinetic energy from the 10 inertial parameters chi_p,
//! 1/2 M |p_dot|^2 + p_dot . (omega x R MS) + 1/2 omega_p^T I_p omega_p,
//! the potential energy -g . (M p + R MS), the winches' 1/2 I_a q_dot^2 with
//! q = L / r, and the dissipation F_v q_dot^2 + F_c tanh(q_dot / eps) q_dot
//! (std's tanh, not the core's).
//!
//! Sign of the motor power (docs/model.md, section 4): Gamma winds in, i.e.
//! turns the drum towards -q, so its power is -Gamma q_dot (a torque
//! winding in on a cable paying out does negative work). From
//! I_a q_ddot = r t - Gamma - F_v q_dot - F_c sigma(q_dot) times q_dot, and
//! the cable force -t u_i on the platform, whose power is -t L_dot:
//! d/dt (T + V) = sum(-Gamma q_dot) - dissipation.
//!
//! The torques are held over each plant step (as the plant does), so the
//! motor work of a step is exactly -Gamma . (q(t + h) - q(t)), no quadrature.
//! The dissipation integral is the only quadrature: Simpson's rule over each
//! interval of constant torque (two plant steps of 0.1 ms), where the
//! integrand is smooth; its error, with winch time constants of about 1 ms,
//! and the integration error at 1e-10 bound the residual, asserted below
//! 1e-6 of the gross motor work (sum of |work| over the intervals).
//!
//! Checked to fail: with the Coulomb or the viscous friction sign flipped in
//! `WinchMotion::winch_torque` (friction then drives the motion), the residual
//! exceeds the bound by orders of magnitude; with the Coulomb sign flipped the
//! 10 ms losses also go negative.

use cogiro::ode::{Solver, Tolerance};
use cogiro::plant::{PayloadSchedule, Plant, PlantConfig};
use cogiro::preset::{cogiro_robot, cogiro_trajectory, CableVector, RobotParameters};
use cogiro::robot::holding_torques;
use nalgebra::{Matrix3, Rotation3, Vector3, Vector6};

/// Plant step \[s\].
const STEP: f64 = 1e-4;
/// Plant steps per interval of constant torque (Simpson needs the midpoint).
const STEPS_PER_INTERVAL: usize = 2;
/// Run length \[s\].
const DURATION: f64 = 2.0;
/// Intervals per window of the inferred dissipation's sign check (10 ms).
const WINDOW: usize = 50;

/// What the energy balance reads at one instant, computed independently.
struct EnergyState {
    /// Winch angles q = L / r \[rad\].
    angles: CableVector,
    /// Winch speeds q_dot \[rad/s\].
    speeds: CableVector,
    /// Kinetic energy of platform and winches plus potential energy \[J\].
    mechanical: f64,
    /// Dissipation rate F_v q_dot^2 + F_c sigma(q_dot) q_dot \[W\].
    dissipation: f64,
}

fn energy_state(robot: &RobotParameters, pose: &Vector6<f64>, rates: &Vector6<f64>) -> EnergyState {
    let (p, p_dot) = (pose.fixed_rows::<3>(0), rates.fixed_rows::<3>(0));
    let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), pose[3]);
    let ry = Rotation3::from_axis_angle(&Vector3::y_axis(), pose[4]);
    let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), pose[5]);
    let rotation: Matrix3<f64> = (rx * ry * rz).into_inner();
    // The three Euler rates about their own axes: x, x-rotated y, xy-rotated z.
    let omega = Vector3::x() * rates[3]
        + rx * Vector3::y() * rates[4]
        + (rx * ry) * Vector3::z() * rates[5];
    let c = &robot.platform.0;
    let inertia = Matrix3::new(c[0], c[1], c[2], c[1], c[3], c[4], c[2], c[4], c[5]);
    let first_moment = rotation * Vector3::new(c[6], c[7], c[8]);
    let mass = c[9];
    let omega_p = rotation.transpose() * omega;
    let platform_kinetic = 0.5 * mass * p_dot.norm_squared()
        + p_dot.dot(&omega.cross(&first_moment))
        + 0.5 * omega_p.dot(&(inertia * omega_p));
    let potential = -robot.gravity.dot(&(p * mass + first_moment));
    let w = &robot.winches;
    let g = &robot.geometry;
    let mut angles = CableVector::zeros();
    let mut speeds = CableVector::zeros();
    let mut winch_kinetic = 0.0;
    let mut dissipation = 0.0;
    for i in 0..angles.len() {
        let arm = rotation * g.platform_points[i];
        let cable = p + arm - g.base_points[i];
        let length = cable.norm();
        let speed = (cable / length).dot(&(p_dot + omega.cross(&arm)));
        angles[i] = length / w.ratio[i];
        speeds[i] = speed / w.ratio[i];
        let q_dot = speeds[i];
        winch_kinetic += 0.5 * w.inertia[i] * q_dot * q_dot;
        dissipation += w.viscous[i] * q_dot * q_dot
            + w.coulomb[i] * (q_dot / robot.friction_speed).tanh() * q_dot;
    }
    EnergyState {
        angles,
        speeds,
        mechanical: platform_kinetic + winch_kinetic + potential,
        dissipation,
    }
}

#[test]
fn motor_work_equals_kinetic_plus_potential_energy_plus_friction_dissipation() {
    let robot = cogiro_robot();
    let pose_start = cogiro_trajectory().poses[0];
    let (holding, _) = holding_torques(&robot, &robot.platform, &pose_start);
    let mut plant = Plant::new(PlantConfig {
        robot: robot.clone(),
        payload: PayloadSchedule {
            enabled: false,
            attach_time: 0.0,
            release_time: 0.0,
        },
        pose_start,
        velocity_start: Vector6::zeros(),
        tolerance: Tolerance {
            relative: 1e-10,
            absolute: 1e-10,
        },
        solver: Solver::DormandPrince,
    })
    .unwrap();
    let no_wrench = Vector6::zeros();
    // A different frequency and phase per winch, so that the sinusoids do
    // not all fall in the null space of J^T (internal tension only).
    let torque_at = |t: f64| {
        holding
            + CableVector::from_fn(|i, _| {
                let f = 0.7 + 0.23 * i as f64;
                5.0 * (std::f64::consts::TAU * f * t + 0.9 * i as f64).sin()
            })
    };
    let start = energy_state(&robot, &plant.pose(), &plant.velocity());
    let mut before = energy_state(&robot, &plant.pose(), &plant.velocity());
    let (mut work, mut dissipated, mut gross_work) = (0.0, 0.0, 0.0);
    let (mut window_work, mut window_energy, mut window_dissipated) = (0.0, start.mechanical, 0.0);
    let (mut worst_residual, mut least_window_loss, mut worst_window_mismatch) =
        (0.0f64, f64::INFINITY, 0.0f64);
    let (mut fastest_winch, mut furthest) = (0.0f64, 0.0f64);
    let interval = STEP * STEPS_PER_INTERVAL as f64;
    let intervals = (DURATION / interval).round() as usize;
    for k in 0..intervals {
        let t = k as f64 * interval;
        let torque = torque_at(t + 0.5 * interval);
        let mut samples = [before.dissipation, 0.0, 0.0];
        let mut after = None;
        for (s, sample) in samples.iter_mut().enumerate().skip(1) {
            plant.step(&torque, &no_wrench, STEP).unwrap();
            let now = energy_state(&robot, &plant.pose(), &plant.velocity());
            *sample = now.dissipation;
            if s == STEPS_PER_INTERVAL {
                after = Some(now);
            }
        }
        let after = after.unwrap();
        // -Gamma . dq: exact for a torque held over the interval.
        let step_work = -torque.dot(&(after.angles - before.angles));
        let step_dissipated = interval / 6.0 * (samples[0] + 4.0 * samples[1] + samples[2]);
        work += step_work;
        gross_work += step_work.abs();
        dissipated += step_dissipated;
        window_work += step_work;
        window_dissipated += step_dissipated;
        let residual = work - (after.mechanical - start.mechanical) - dissipated;
        worst_residual = worst_residual.max(residual.abs());
        if (k + 1) % WINDOW == 0 {
            // The energy the plant lost over the window: what friction took.
            let loss = window_work - (after.mechanical - window_energy);
            least_window_loss = least_window_loss.min(loss);
            worst_window_mismatch = worst_window_mismatch.max((loss - window_dissipated).abs());
            (window_work, window_energy, window_dissipated) = (0.0, after.mechanical, 0.0);
        }
        fastest_winch = fastest_winch.max(after.speeds.amax());
        furthest = furthest.max((plant.pose() - pose_start).fixed_rows::<3>(0).norm());
        before = after;
    }
    let relative = worst_residual / gross_work;
    eprintln!(
        "power balance over {DURATION} s: motor work {work:.6} J (gross {gross_work:.6} J), \
         mechanical energy change {:.6} J, dissipation {dissipated:.6} J; \
         worst residual {worst_residual:.3e} J = {relative:.3e} of the gross work; \
         least 10 ms loss {least_window_loss:.3e} J, worst window mismatch \
         {worst_window_mismatch:.3e} J; fastest winch {fastest_winch:.3} rad/s, \
         furthest {furthest:.4} m",
        before.mechanical - start.mechanical
    );
    // The run is not trivially balanced: the winches turn well beyond the
    // friction sign's width, the platform moves, and friction takes a fair
    // share of the motor work.
    assert!(
        fastest_winch > 20.0 * robot.friction_speed,
        "{fastest_winch}"
    );
    assert!(furthest > 5e-3, "{furthest}");
    assert!(
        dissipated > 0.05 * gross_work,
        "{dissipated} of {gross_work}"
    );
    // Quadrature and integration error only (see the module's comment).
    assert!(
        relative < 1e-6,
        "energy residual {relative:e} of the gross motor work"
    );
    // The plant never creates energy: its losses are the friction's and not negative.
    assert!(
        least_window_loss > -1e-9 * gross_work,
        "the plant gained {least_window_loss:e} J over a 10 ms window"
    );
    assert!(
        worst_window_mismatch < 1e-6 * gross_work,
        "a window's loss differs from the friction dissipation by {worst_window_mismatch:e} J"
    );
}

//! Closed loop of the core library alone (no FMI): plant + controller at a
//! fixed step, the same exchange the co-simulation master performs.
//! `cargo run --release --example closed_loop -- [case-a|case-b] [step] [K1scale K2scale LambdaScale]`

use cogiro::control::{AdaptiveNtsm, ControllerConfig};
use cogiro::dynamics::parameter_vector;
use cogiro::ode::Tolerance;
use cogiro::plant::{PayloadSchedule, Plant, PlantConfig};
use cogiro::preset::*;
use nalgebra::Vector6;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let case_b = args.get(1).map(|s| s == "case-b").unwrap_or(false);
    let h: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1e-3);
    let k1s: f64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let k2s: f64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let ls: f64 = args.get(5).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let beta: f64 = args.get(6).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let robot = cogiro_robot();
    let mut gains = cogiro_paper_gains();
    gains.k1 *= k1s;
    gains.k2 *= k2s;
    gains.lambda *= ls;
    gains.beta = beta;
    let spec = cogiro_trajectory();
    let chi_true = parameter_vector(&robot.platform, &robot.winches);
    let mut ctl_model = robot.clone();
    if let Ok(v) = std::env::var("CTL_FRICTION_SPEED") {
        ctl_model.friction_speed = v.parse().unwrap();
    }
    let ctl_cfg = ControllerConfig {
        model: ctl_model,
        gains,
        chi_hat_start: chi_true * 0.8,
        trajectory: spec.clone(),
    };
    let mut ctl = AdaptiveNtsm::new(ctl_cfg).unwrap();
    let traj = ctl.trajectory().clone();
    let payload = PayloadSchedule {
        enabled: case_b,
        attach_time: traj.arrival_time(3),
        release_time: traj.arrival_time(6),
    };
    let mut plant = Plant::new(PlantConfig {
        robot,
        payload,
        pose_start: spec.poses[0],
        velocity_start: Vector6::zeros(),
        tolerance: Tolerance {
            relative: 1e-8,
            absolute: 1e-10,
        },
    })
    .unwrap();
    let stop = traj.duration() + 2.0;
    let n = (stop / h).round() as usize;
    let (mut max_pos, mut max_ang, mut sat, mut tmin, mut tmax, mut slack) =
        (0.0f64, 0.0f64, 0, f64::MAX, f64::MIN, 0);
    let start = std::time::Instant::now();
    for k in 0..n {
        let t = k as f64 * h;
        let out = ctl.compute(t, &plant.pose(), &plant.velocity());
        let po = plant.outputs(&out.torque, &Vector6::zeros()).unwrap();
        max_pos = max_pos.max(out.tracking_error.fixed_rows::<3>(0).norm());
        max_ang = max_ang.max(out.tracking_error.fixed_rows::<3>(3).amax());
        if out.tension_status != cogiro::tension::TensionStatus::Feasible {
            sat += 1;
        }
        tmin = tmin.min(po.tensions.min());
        tmax = tmax.max(po.tensions.max());
        slack += (po.slack_cables > 0) as usize;
        if k % (n / 20) == 0 {
            println!(
                "t={t:7.2} e={:.4e} m  M_hat={:.2} ang={:.3e}",
                out.tracking_error.fixed_rows::<3>(0).norm(),
                ctl.chi_hat()[9],
                out.tracking_error.fixed_rows::<3>(3).amax().to_degrees()
            );
        }
        if let Err(e) = plant.step(&out.torque, &Vector6::zeros(), h) {
            println!("plant error at {t}: {e}");
            break;
        }
        ctl.advance(&out, h);
    }
    println!(
        "elapsed {:?}, steps {:?}",
        start.elapsed(),
        plant.statistics()
    );
    println!("max pos err {:.3} mm, max ang err {:.4} deg, sat {sat}, tensions [{tmin:.1}, {tmax:.1}], slack steps {slack}", max_pos * 1e3, max_ang.to_degrees());
}

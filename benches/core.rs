//! Timing of the core's hot paths: kinematics + Jacobian, the 6 x 34
//! regressor, one full controller update (kinematics, regressor,
//! adaptation, tension distribution, torques), the same from the winch
//! encoders (forward kinematics first), and one 1 ms plant step.
//!
//! `cargo bench -p cogiro --bench core`

use std::hint::black_box;

use cogiro::control::{AdaptiveNtsm, ControlOutput};
use cogiro::dynamics::{
    forward_dynamics, regressor, ForwardModel, Inputs, PlatformState, WinchFactors,
};
use cogiro::feedback::{feedback_code, EncoderFeedback, Estimate, FeedbackSource};
use cogiro::kinematics::CableState;
use cogiro::ode::Solver;
use cogiro::ode::Tolerance;
use cogiro::plant::{PayloadSchedule, Plant, PlantConfig};
use cogiro::preset::{
    cogiro_robot, cogiro_trajectory, controller_config, CableVector, DEFAULT_MAX_STEP,
    DEFAULT_SOLVER, DEFAULT_TOLERANCE,
};
use cogiro::robot::forward_kinematics_into;
use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Vector6;

fn bench(c: &mut Criterion) {
    let robot = cogiro_robot();
    let pose = Vector6::new(-1.2, 0.8, 1.9, 0.01, -0.02, -0.4);
    let velocity = Vector6::new(0.3, -0.2, 0.1, 0.01, 0.02, 0.05);
    let acceleration = Vector6::new(0.05, 0.02, -0.03, 0.0, 0.01, 0.02);

    c.bench_function("kinematics_and_jacobian", |b| {
        b.iter(|| CableState::new(black_box(&robot.geometry), black_box(&pose)))
    });
    let cables = CableState::new(&robot.geometry, &pose);
    c.bench_function("regressor_6x34", |b| {
        b.iter(|| regressor(black_box(&robot), &cables, &velocity, &acceleration))
    });
    let torque = robot.winches.ratio * 300.0;
    let factors = WinchFactors::new(&robot);
    let model = ForwardModel {
        robot: &robot,
        factors: &factors,
        platform: &robot.platform,
    };
    let inputs = Inputs {
        torque: &torque,
        disturbance: &Vector6::zeros(),
    };
    c.bench_function("forward_dynamics", |b| {
        b.iter(|| {
            forward_dynamics(
                black_box(&model),
                &PlatformState::new(&cables, &velocity),
                &inputs,
            )
        })
    });

    let mut controller = AdaptiveNtsm::new(controller_config()).unwrap();
    let mut t = 20.0;
    c.bench_function("controller_update", |b| {
        b.iter(|| {
            let out = controller.compute(black_box(t), black_box(&pose), black_box(&velocity));
            controller.advance(&out, 1e-3).unwrap();
            t += 1e-6;
            out.torque
        })
    });

    // The same update from the winch encoders: forward kinematics warm-started
    // one 1 ms step behind (as when tracking at `velocity`), the rate by least
    // squares, then the law.
    let mut config = controller_config();
    config.feedback.code = feedback_code(FeedbackSource::Encoders);
    let mut controller = AdaptiveNtsm::new(config).unwrap();
    let mut encoders = EncoderFeedback::new(
        &controller.config().feedback,
        &robot,
        &robot.platform,
        &pose,
    );
    let behind = Estimate {
        pose: pose - velocity * 1e-3,
        velocity,
        residual: 0.0,
        iterations: 0,
    };
    // h = 0: the warm start is the pose one step behind itself, not advanced
    // by the rate as in the loop (where it is one iteration closer).
    encoders.accept(&behind, &CableVector::repeat(1000.0), 0.0);
    let angle = cables.lengths.component_div(&robot.winches.ratio);
    let speed = cables
        .cable_speeds(&velocity)
        .component_div(&robot.winches.ratio);
    // As the controller FMU does it: the forward kinematics write the cables
    // of the pose found into a kept buffer, and the law takes them from there.
    let mut t = 20.0;
    let mut found = CableState::default();
    let mut out = ControlOutput::default();
    c.bench_function("controller_update_encoders", |b| {
        b.iter(|| {
            let estimate = encoders
                .estimate_into(
                    controller.geometry(),
                    black_box(&angle),
                    black_box(&speed),
                    &mut found,
                )
                .unwrap();
            controller
                .compute_in_workspace_with_cables_into(
                    black_box(t),
                    &estimate.pose,
                    &estimate.velocity,
                    &found,
                    &mut out,
                )
                .unwrap();
            controller.advance(&out, 1e-3).unwrap();
            t += 1e-6;
            out.torque
        })
    });
    c.bench_function("forward_kinematics_warm", |b| {
        b.iter(|| {
            forward_kinematics_into(
                controller.geometry(),
                black_box(&cables.lengths),
                black_box(&behind.pose),
                &mut found,
            )
            .unwrap()
            .pose
        })
    });

    let x0 = cogiro_trajectory().poses[0];
    let mut plant = Plant::new(PlantConfig {
        robot: robot.clone(),
        payload: PayloadSchedule {
            enabled: false,
            attach_time: 0.0,
            release_time: 0.0,
        },
        pose_start: x0,
        velocity_start: Vector6::zeros(),
        tolerance: Tolerance {
            relative: 1e-8,
            absolute: 1e-10,
        },
        solver: Solver::DormandPrince,
    })
    .unwrap();
    let (holding, _) = cogiro::robot::holding_torques(&robot, &robot.platform, &x0);
    c.bench_function("plant_step_1ms_at_rest", |b| {
        b.iter(|| {
            plant
                .step(black_box(&holding), &Vector6::zeros(), 1e-3)
                .unwrap()
        })
    });
    let mut config = plant.config().clone();
    config.solver = Solver::Kutta3 {
        max_step: DEFAULT_MAX_STEP,
    };
    let mut rk3 = Plant::new(config).unwrap();
    c.bench_function("plant_step_1ms_at_rest_rk3", |b| {
        b.iter(|| {
            rk3.step(black_box(&holding), &Vector6::zeros(), 1e-3)
                .unwrap()
        })
    });
    // The plant FMU's default: Kutta 3(2) at its default tolerance.
    let mut config = plant.config().clone();
    config.solver = DEFAULT_SOLVER;
    config.tolerance = DEFAULT_TOLERANCE;
    let mut kutta32 = Plant::new(config).unwrap();
    c.bench_function("plant_step_1ms_at_rest_kutta32", |b| {
        b.iter(|| {
            kutta32
                .step(black_box(&holding), &Vector6::zeros(), 1e-3)
                .unwrap()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);

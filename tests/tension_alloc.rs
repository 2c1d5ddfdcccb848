//! The hot paths do not touch the heap: a counting global allocator (per
//! thread, so the harness's own allocations on other threads do not count)
//! sees zero allocations during 1000 calls of `distribute` (feasible and
//! saturated wrenches, several poses), of `distribute_with_basis`, of
//! `Trajectory::sample`, of the controller update, and of the encoder
//! feedback (forward kinematics and rate).
//!
//! This file holds the core's only `unsafe` (a test, not the library): the
//! `GlobalAlloc` impl, which forwards to the system allocator unchanged.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use cogiro::kinematics::CableState;
use cogiro::preset::{cogiro_geometry, cogiro_trajectory, TensionLimits};
use cogiro::tension::{distribute, distribute_with_basis, null_space_basis, TensionStatus};
use cogiro::trajectory::Trajectory;
use nalgebra::Vector6;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

// SAFETY: every call is forwarded to `System` with the same arguments.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

#[test]
fn distribute_does_not_allocate() {
    let limits = TensionLimits {
        min: 0.0,
        max: 5000.0,
    };
    let geometry = cogiro_geometry();
    let poses: Vec<Vector6<f64>> = cogiro_trajectory().poses;
    let matrices: Vec<_> = poses
        .iter()
        .map(|p| CableState::new(&geometry, p).wrench_matrix())
        .collect();
    let bases: Vec<_> = matrices
        .iter()
        .map(|w| null_space_basis(w).unwrap())
        .collect();
    let weight = Vector6::new(0.0, 0.0, 79.0 * 9.81, 0.0, 0.0, 0.0);
    let (mut feasible, mut saturated) = (0, 0);
    let before = allocations();
    for k in 0..1000 {
        let i = k % matrices.len();
        // Every fourth wrench is far too large: the saturated fallback runs too.
        let wrench = if k % 4 == 3 {
            weight * 200.0
        } else {
            weight * (1.0 + 0.001 * (k % 7) as f64)
        };
        let sol = distribute(&matrices[i], &wrench, &limits);
        let other = distribute_with_basis(&matrices[i], &wrench, &bases[i], &limits);
        match sol.status {
            TensionStatus::Feasible => feasible += 1,
            TensionStatus::Saturated => saturated += 1,
            _ => {}
        }
        std::hint::black_box((sol, other));
    }
    let after = allocations();
    assert_eq!(
        after - before,
        0,
        "distribute allocated {} times",
        after - before
    );
    assert_eq!((feasible, saturated), (750, 250));
}

#[test]
fn trajectory_sample_does_not_allocate() {
    let trajectory = Trajectory::new(&cogiro_trajectory()).unwrap();
    let before = allocations();
    let mut sum = 0.0;
    for k in 0..1000 {
        let s = trajectory.sample(-1.0 + k as f64 * 0.11);
        sum += s.position[0] + s.velocity[1] + s.acceleration[2];
    }
    let after = allocations();
    std::hint::black_box(sum);
    assert_eq!(after - before, 0);
}

#[test]
fn counter_sees_allocations() {
    let before = allocations();
    let v = std::hint::black_box(vec![1u8; 64]);
    assert!(allocations() > before);
    drop(v);
}

#[test]
fn controller_update_does_not_allocate() {
    use cogiro::control::AdaptiveNtsm;
    let mut controller = AdaptiveNtsm::new(cogiro::preset::controller_config()).unwrap();
    let poses = cogiro_trajectory().poses;
    let before = allocations();
    for k in 0..1000 {
        let t = k as f64 * 0.1;
        let pose = poses[k % poses.len()] + Vector6::repeat(1e-3);
        let out = controller.compute(t, &pose, &Vector6::repeat(0.01));
        controller.advance(&out, 1e-3).unwrap();
    }
    assert_eq!(
        allocations() - before,
        0,
        "a full controller update allocated"
    );
}

#[test]
fn encoder_feedback_does_not_allocate() {
    use cogiro::feedback::{feedback_code, EncoderFeedback, FeedbackSource};
    let mut config = cogiro::preset::controller_config();
    config.feedback.code = feedback_code(FeedbackSource::Encoders);
    config.feedback.stretch_compensation = true;
    let robot = cogiro::preset::cogiro_robot();
    let geometry = cogiro::kinematics::PreparedGeometry::from(&robot.geometry);
    let poses = cogiro_trajectory().poses;
    let mut feedback = EncoderFeedback::new(&config.feedback, &robot, &robot.platform, &poses[0]);
    let velocity = Vector6::repeat(0.01);
    let readings: Vec<_> = (0..1000)
        .map(|k| {
            let pose = poses[k % poses.len()] + Vector6::repeat(1e-3);
            let cables = CableState::new(&cogiro_geometry(), &pose);
            (
                cables.lengths.component_div(&robot.winches.ratio),
                cables
                    .cable_speeds(&velocity)
                    .component_div(&robot.winches.ratio),
            )
        })
        .collect();
    let before = allocations();
    for (angle, speed) in &readings {
        let estimate = feedback.estimate(&geometry, angle, speed).unwrap();
        feedback.accept(&estimate, &cogiro::preset::CableVector::repeat(500.0), 1e-3);
    }
    assert_eq!(
        allocations() - before,
        0,
        "the forward kinematics allocated"
    );
}

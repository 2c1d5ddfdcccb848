//! The plant's integrators on problems with known solutions: the error
//! control meets its tolerance, the fixed-step method converges at third
//! order, the error-controlled third-order method keeps a stiff problem
//! stable where the fixed step blows up, and a supplied first derivative
//! changes nothing.

use cogiro::ode::{Integrator, Solver, Tolerance};
use nalgebra::SVector;

type V2 = SVector<f64, 2>;

/// Undamped oscillator y'' = -w^2 y as \[y, y'\]: y(t) = cos(w t) from \[1, 0\].
fn oscillator(w: f64) -> impl FnMut(f64, &V2) -> Result<V2, ()> {
    move |_t, y| Ok(V2::new(y[1], -w * w * y[0]))
}

fn exact(w: f64, t: f64) -> V2 {
    V2::new((w * t).cos(), -w * (w * t).sin())
}

/// The fixed-step method with substeps of at most `max_step` (it reads no
/// tolerance and no step hint).
fn fixed(max_step: f64) -> Integrator {
    let unused = Tolerance {
        relative: f64::NAN,
        absolute: f64::NAN,
    };
    Integrator::new(Solver::Kutta3 { max_step }, unused, f64::NAN)
}

#[test]
fn dormand_prince_meets_its_tolerance() {
    let w = 3.0;
    let tol = Tolerance {
        relative: 1e-10,
        absolute: 1e-12,
    };
    let mut integrator = Integrator::new(Solver::DormandPrince, tol, 1e-3);
    let y = integrator
        .integrate(oscillator(w), 0.0, 2.0, &V2::new(1.0, 0.0), None)
        .unwrap();
    let err = (y - exact(w, 2.0)).amax();
    assert!(err < 1e-8, "error {err:e}");
    assert!(integrator.statistics.accepted > 10, "{integrator:?}");
}

#[test]
fn kutta32_meets_its_tolerance_and_tighter_costs_more() {
    let w = 3.0;
    let run = |relative: f64| {
        let tol = Tolerance {
            relative,
            absolute: relative * 1e-2,
        };
        let mut integrator = Integrator::new(Solver::Kutta32, tol, 1e-3);
        let y = integrator
            .integrate(oscillator(w), 0.0, 2.0, &V2::new(1.0, 0.0), None)
            .unwrap();
        ((y - exact(w, 2.0)).amax(), integrator.statistics)
    };
    let (loose, loose_stats) = run(1e-6);
    let (tight, tight_stats) = run(1e-9);
    // A global error near the local tolerance (the estimate is that of the
    // second-order solution, the third-order one is kept).
    assert!(loose < 1e-5, "error {loose:e}");
    assert!(tight < 1e-8, "error {tight:e}");
    // Error per step ~ h^3: 1000 times tighter is about 10 times more steps.
    let ratio = tight_stats.accepted as f64 / loose_stats.accepted as f64;
    assert!(
        (6.0..14.0).contains(&ratio),
        "{loose_stats:?} {tight_stats:?}"
    );
}

#[test]
fn kutta32_step_the_tolerance_accepts_is_the_fixed_step_bit_for_bit() {
    let y0 = V2::new(0.3, -0.2);
    let tol = Tolerance {
        relative: 1e-3,
        absolute: 1e-3,
    };
    let mut integrator = Integrator::new(Solver::Kutta32, tol, 1.0);
    let a = integrator
        .integrate(oscillator(2.0), 0.0, 1e-3, &y0, None)
        .unwrap();
    let stats = integrator.statistics;
    assert_eq!((stats.accepted, stats.rejected), (1, 0));
    // The accepted step proposes a larger one for the next call.
    assert!(integrator.step_hint > 1e-3, "{integrator:?}");
    let b = fixed(1e-3)
        .integrate(oscillator(2.0), 0.0, 1e-3, &y0, None)
        .unwrap();
    assert_eq!(a, b);
}

#[test]
fn kutta32_keeps_a_stiff_problem_stable_where_the_fixed_step_blows_up() {
    // y' = -5000 y in 1 ms communication steps: |h lambda| = 5 is outside
    // RK3's stability region (see kutta3_reports_a_blow_up); the error
    // control must shorten the substeps instead.
    let lambda = 5000.0;
    let f = move |_t: f64, y: &SVector<f64, 1>| -> Result<SVector<f64, 1>, ()> { Ok(y * -lambda) };
    let tol = Tolerance {
        relative: 1e-6,
        absolute: 1e-6,
    };
    let mut integrator = Integrator::new(Solver::Kutta32, tol, 1e-3);
    let mut y = SVector::<f64, 1>::new(1.0);
    for k in 0..100 {
        let t = k as f64 * 1e-3;
        y = integrator.integrate(f, t, t + 1e-3, &y, None).unwrap();
        assert!(y[0].abs() <= 1.0, "not decaying at step {k}: {y}");
    }
    // exp(-500) is 0: what is left is below the absolute tolerance.
    assert!(y[0].abs() < 1e-6, "{y}");
    assert!(integrator.statistics.accepted > 200, "{integrator:?}");
    let blown = fixed(1e-3).integrate(f, 0.0, 0.1, &SVector::<f64, 1>::new(1.0), None);
    assert!(blown.map_or(true, |y| y[0].abs() > 1.0));
}

#[test]
fn kutta3_converges_at_third_order() {
    let w = 3.0;
    let error = |max_step: f64| {
        let mut integrator = fixed(max_step);
        let y = integrator
            .integrate(oscillator(w), 0.0, 1.0, &V2::new(1.0, 0.0), None)
            .unwrap();
        assert_eq!(
            integrator.statistics.accepted,
            (1.0 / max_step).round() as u64
        );
        (y - exact(w, 1.0)).amax()
    };
    let (e1, e2, e3) = (error(0.02), error(0.01), error(0.005));
    // Halving h divides a third-order global error by about 8.
    for (a, b) in [(e1, e2), (e2, e3)] {
        let order = (a / b).log2();
        assert!(
            (order - 3.0).abs() < 0.2,
            "observed order {order} ({a:e} -> {b:e})"
        );
    }
}

#[test]
fn kutta3_takes_equal_substeps_no_longer_than_max_step() {
    let mut integrator = fixed(1e-3);
    let y0 = V2::new(1.0, 0.0);
    // 1 ms late in a run is not exactly 1e-3: still one substep.
    let (t0, t1) = (100.0, 100.0 + 1e-3);
    integrator
        .integrate(oscillator(1.0), t0, t1, &y0, None)
        .unwrap();
    assert_eq!(integrator.statistics.accepted, 1);
    integrator
        .integrate(oscillator(1.0), 0.0, 0.01, &y0, None)
        .unwrap();
    assert_eq!(integrator.statistics.accepted, 11);
    integrator
        .integrate(oscillator(1.0), 0.0, 0.0105, &y0, None)
        .unwrap();
    assert_eq!(integrator.statistics.accepted, 22);
    // The fixed step neither reads nor changes the step hint.
    assert!(integrator.step_hint.is_nan());
}

#[test]
fn a_supplied_start_derivative_gives_the_same_bits() {
    let y0 = V2::new(0.3, -0.2);
    let dy0 = V2::new(y0[1], -4.0 * y0[0]);
    let tol = Tolerance {
        relative: 1e-8,
        absolute: 1e-10,
    };
    for solver in [
        Solver::DormandPrince,
        Solver::Kutta32,
        Solver::Kutta3 { max_step: 1e-3 },
    ] {
        let (mut without, mut with) = (
            Integrator::new(solver, tol, 1e-3),
            Integrator::new(solver, tol, 1e-3),
        );
        let a = without
            .integrate(oscillator(2.0), 0.0, 0.05, &y0, None)
            .unwrap();
        let b = with
            .integrate(oscillator(2.0), 0.0, 0.05, &y0, Some(&dy0))
            .unwrap();
        assert_eq!(a, b, "{solver:?}");
        assert_eq!(without, with, "{solver:?}");
        // And a wrong one is really used (the test above could not fail otherwise).
        let wrong = dy0 * 2.0;
        let c = Integrator::new(solver, tol, 1e-3)
            .integrate(oscillator(2.0), 0.0, 0.05, &y0, Some(&wrong))
            .unwrap();
        assert_ne!(a, c, "{solver:?}");
    }
}

#[test]
fn kutta3_reports_a_blow_up() {
    // y' = -5000 y with 1 ms steps: |h lambda| = 5, outside RK3's stability region.
    let f = |_t: f64, y: &SVector<f64, 1>| -> Result<SVector<f64, 1>, ()> { Ok(y * -5000.0) };
    let r = fixed(1e-3).integrate(f, 0.0, 10.0, &SVector::<f64, 1>::new(1.0), None);
    assert!(r.is_err(), "{r:?}");
}

#[test]
fn kutta3_refuses_an_absurd_number_of_substeps() {
    let mut integrator = fixed(1e-12);
    let r = integrator.integrate(oscillator(1.0), 0.0, 1.0, &V2::new(1.0, 0.0), None);
    assert!(r.is_err(), "{r:?}");
    assert_eq!(integrator.statistics.accepted, 0);
}

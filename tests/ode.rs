//! The plant's integrators on problems with known solutions: the error
//! control meets its tolerance, the fixed-step method converges at third
//! order, the error-controlled third-order method keeps a stiff problem
//! stable where the fixed step blows up, and a supplied first derivative
//! changes nothing.

use cogiro::ode::{
    integrate, integrate_from, integrate_kutta3, integrate_kutta32, Statistics, Tolerance,
};
use nalgebra::SVector;

type V2 = SVector<f64, 2>;

/// Undamped oscillator y'' = -w^2 y as \[y, y'\]: y(t) = cos(w t) from \[1, 0\].
fn oscillator(w: f64) -> impl FnMut(f64, &V2) -> Result<V2, ()> {
    move |_t, y| Ok(V2::new(y[1], -w * w * y[0]))
}

fn exact(w: f64, t: f64) -> V2 {
    V2::new((w * t).cos(), -w * (w * t).sin())
}

#[test]
fn dormand_prince_meets_its_tolerance() {
    let w = 3.0;
    let tol = Tolerance {
        relative: 1e-10,
        absolute: 1e-12,
    };
    let (mut h, mut stats) = (1e-3, Statistics::default());
    let y = integrate(
        oscillator(w),
        0.0,
        2.0,
        &V2::new(1.0, 0.0),
        &tol,
        &mut h,
        &mut stats,
    )
    .unwrap();
    let err = (y - exact(w, 2.0)).amax();
    assert!(err < 1e-8, "error {err:e}");
    assert!(stats.accepted > 10, "{stats:?}");
}

#[test]
fn kutta32_meets_its_tolerance_and_tighter_costs_more() {
    let w = 3.0;
    let run = |relative: f64| {
        let tol = Tolerance {
            relative,
            absolute: relative * 1e-2,
        };
        let (mut h, mut stats) = (1e-3, Statistics::default());
        let y = integrate_kutta32(
            oscillator(w),
            0.0,
            2.0,
            &V2::new(1.0, 0.0),
            None,
            &tol,
            &mut h,
            &mut stats,
        )
        .unwrap();
        ((y - exact(w, 2.0)).amax(), stats)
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
    let (mut h, mut stats) = (1.0, Statistics::default());
    let a = integrate_kutta32(
        oscillator(2.0),
        0.0,
        1e-3,
        &y0,
        None,
        &tol,
        &mut h,
        &mut stats,
    )
    .unwrap();
    assert_eq!((stats.accepted, stats.rejected), (1, 0));
    // The accepted step proposes a larger one for the next call.
    assert!(h > 1e-3, "{h}");
    let mut fixed = Statistics::default();
    let b = integrate_kutta3(oscillator(2.0), 0.0, 1e-3, &y0, None, 1e-3, &mut fixed).unwrap();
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
    let (mut h, mut stats) = (1e-3, Statistics::default());
    let mut y = SVector::<f64, 1>::new(1.0);
    for k in 0..100 {
        let t = k as f64 * 1e-3;
        y = integrate_kutta32(f, t, t + 1e-3, &y, None, &tol, &mut h, &mut stats).unwrap();
        assert!(y[0].abs() <= 1.0, "not decaying at step {k}: {y}");
    }
    // exp(-500) is 0: what is left is below the absolute tolerance.
    assert!(y[0].abs() < 1e-6, "{y}");
    assert!(stats.accepted > 200, "{stats:?}");
    let mut fixed = Statistics::default();
    let blown = integrate_kutta3(
        f,
        0.0,
        0.1,
        &SVector::<f64, 1>::new(1.0),
        None,
        1e-3,
        &mut fixed,
    );
    assert!(blown.map_or(true, |y| y[0].abs() > 1.0));
}

#[test]
fn kutta3_converges_at_third_order() {
    let w = 3.0;
    let error = |max_step: f64| {
        let mut stats = Statistics::default();
        let y = integrate_kutta3(
            oscillator(w),
            0.0,
            1.0,
            &V2::new(1.0, 0.0),
            None,
            max_step,
            &mut stats,
        )
        .unwrap();
        assert_eq!(stats.accepted, (1.0 / max_step).round() as u64);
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
    let mut stats = Statistics::default();
    // 1 ms late in a run is not exactly 1e-3: still one substep.
    let (t0, t1) = (100.0, 100.0 + 1e-3);
    integrate_kutta3(
        oscillator(1.0),
        t0,
        t1,
        &V2::new(1.0, 0.0),
        None,
        1e-3,
        &mut stats,
    )
    .unwrap();
    assert_eq!(stats.accepted, 1);
    integrate_kutta3(
        oscillator(1.0),
        0.0,
        0.01,
        &V2::new(1.0, 0.0),
        None,
        1e-3,
        &mut stats,
    )
    .unwrap();
    assert_eq!(stats.accepted, 11);
    integrate_kutta3(
        oscillator(1.0),
        0.0,
        0.0105,
        &V2::new(1.0, 0.0),
        None,
        1e-3,
        &mut stats,
    )
    .unwrap();
    assert_eq!(stats.accepted, 22);
}

#[test]
fn a_supplied_start_derivative_gives_the_same_bits() {
    let y0 = V2::new(0.3, -0.2);
    let dy0 = V2::new(y0[1], -4.0 * y0[0]);
    let tol = Tolerance {
        relative: 1e-8,
        absolute: 1e-10,
    };
    let (mut h1, mut h2) = (1e-3, 1e-3);
    let (mut s1, mut s2) = (Statistics::default(), Statistics::default());
    let a = integrate(oscillator(2.0), 0.0, 0.05, &y0, &tol, &mut h1, &mut s1).unwrap();
    let b = integrate_from(
        oscillator(2.0),
        0.0,
        0.05,
        &y0,
        Some(&dy0),
        &tol,
        &mut h2,
        &mut s2,
    )
    .unwrap();
    assert_eq!(a, b);
    assert_eq!(h1, h2);
    let c = integrate_kutta3(oscillator(2.0), 0.0, 0.05, &y0, None, 1e-3, &mut s1).unwrap();
    let d = integrate_kutta3(oscillator(2.0), 0.0, 0.05, &y0, Some(&dy0), 1e-3, &mut s2).unwrap();
    assert_eq!(c, d);
    let (mut h3, mut h4) = (1e-3, 1e-3);
    let k = integrate_kutta32(
        oscillator(2.0),
        0.0,
        0.05,
        &y0,
        None,
        &tol,
        &mut h3,
        &mut s1,
    );
    let m = integrate_kutta32(
        oscillator(2.0),
        0.0,
        0.05,
        &y0,
        Some(&dy0),
        &tol,
        &mut h4,
        &mut s2,
    );
    assert_eq!(k.unwrap(), m.unwrap());
    assert_eq!(h3, h4);
    // And a wrong one is really used (the test above could not fail otherwise).
    let wrong = dy0 * 2.0;
    let e = integrate_kutta3(oscillator(2.0), 0.0, 0.05, &y0, Some(&wrong), 1e-3, &mut s2).unwrap();
    assert_ne!(c, e);
}

#[test]
fn kutta3_reports_a_blow_up() {
    // y' = -5000 y with 1 ms steps: |h lambda| = 5, outside RK3's stability region.
    let f = |_t: f64, y: &SVector<f64, 1>| -> Result<SVector<f64, 1>, ()> { Ok(y * -5000.0) };
    let mut stats = Statistics::default();
    let r = integrate_kutta3(
        f,
        0.0,
        10.0,
        &SVector::<f64, 1>::new(1.0),
        None,
        1e-3,
        &mut stats,
    );
    assert!(r.is_err(), "{r:?}");
}

#[test]
fn kutta3_refuses_an_absurd_number_of_substeps() {
    let mut stats = Statistics::default();
    let r = integrate_kutta3(
        oscillator(1.0),
        0.0,
        1.0,
        &V2::new(1.0, 0.0),
        None,
        1e-12,
        &mut stats,
    );
    assert!(r.is_err(), "{r:?}");
    assert_eq!(stats.accepted, 0);
}

//! The catenary against answers computed independently of its span
//! equations: the straight elastic cable, the taut cable's parabolic sag, the
//! symmetric cable's shared weight and cosh profile, finite differences, and
//! the constitutive law integrated along the cable by quadrature.

use nalgebra::Vector3;

use super::*;

/// A CoGiRo-like steel rope: EA = 8.2051e5 N, 0.0644 kg/m.
const EA: f64 = 8.2051e5;
const W: f64 = 0.0644 * 9.81;

fn cable(l0: f64, w: f64) -> CatenaryCable {
    CatenaryCable {
        unstretched_length: l0,
        stiffness: EA,
        weight: w,
    }
}

/// The unstretched length of a straight cable of chord `l` under tension `t`.
fn l0_for(l: f64, t: f64) -> f64 {
    l / (1.0 + t / EA)
}

#[test]
fn zero_mass_is_the_straight_elastic_cable_exactly() {
    let a = Vector3::new(-7.0, 5.0, 5.5);
    let b = Vector3::new(1.0, -2.0, 1.2);
    let l = (b - a).norm();
    let l0 = l0_for(l, 250.0);
    let c = catenary_3d(&a, &b, &Vector3::new(0.0, 0.0, -9.81), l0, EA, 0.0, None).unwrap();
    let t = EA * (l - l0) / l0;
    let expected = -t * (b - a) / l;
    assert!(
        (c.force_on_platform - expected).norm() <= 1e-12 * t,
        "{c:?}"
    );
    assert_eq!(c.solution.iterations, 0);
    assert!(!c.slack);
    assert_eq!(c.sag(), 0.0);
    // Newton with a vanishing weight lands on the same cable.
    let tiny = catenary_3d(&a, &b, &Vector3::new(0.0, 0.0, -9.81), l0, EA, 1e-12, None).unwrap();
    assert!(
        (tiny.force_on_platform - expected).norm() <= 1e-9 * t,
        "{tiny:?}"
    );
    // A chord no longer than L0 is slack: the signed straight tension, <= 0.
    let slack = catenary_3d(
        &a,
        &b,
        &Vector3::new(0.0, 0.0, -9.81),
        1.01 * l,
        EA,
        0.0,
        None,
    )
    .unwrap();
    assert!(slack.slack && slack.tension_at_platform < 0.0);
    assert!((slack.tension_at_platform - EA * (l - 1.01 * l) / (1.01 * l)).abs() < 1e-9);
}

#[test]
fn a_taut_cable_sags_by_w_l2_over_8t() {
    // Horizontal and inclined chords, tensions from 50 N to 5 kN: the
    // vertical mid-span sag below the chord is w l^2 / (8 T) (parabola, T the
    // chord tension H l / span) up to the strain T / EA (the weight per
    // stretched length is w / (1 + e)) and terms of order (w l / T)^2.
    for (span, rise) in [(10.0, 0.0), (8.0, -4.0), (6.0, 3.5), (12.0, -2.0)] {
        let l = f64::hypot(span, rise);
        for t in [50.0, 300.0, 5000.0] {
            let c = cable(l0_for(l, t), W);
            let s = solve_catenary(&c, span, rise, None).unwrap();
            let chord_tension = s.force.horizontal * l / span;
            let sag = mid_span_sag(&c, &s.force, span, rise);
            let parabola = W * l * l / (8.0 * chord_tension);
            let rel = (sag / parabola - 1.0).abs();
            // The stretch e = t / EA lowers the weight per stretched length.
            let bound = 0.01 * (W * l / chord_tension).powi(2) + 1.2 * chord_tension / EA;
            assert!(
                rel <= bound,
                "span {span} rise {rise} T {t}: sag {sag} parabola {parabola} rel {rel:e} > {bound:e}"
            );
        }
    }
}

#[test]
fn a_level_cable_shares_its_weight_and_hangs_as_a_cosh() {
    // Both ends level: by symmetry each carries half the weight, V = w L0 / 2;
    // very stiff, the profile is the inextensible catenary
    // d = (H / w) (cosh(w span / (2 H)) - 1), deep or shallow.
    for (span, l0) in [(10.0, 10.001), (10.0, 11.0), (4.0, 9.0)] {
        let stiff = CatenaryCable {
            unstretched_length: l0,
            stiffness: 1e12,
            weight: W,
        };
        let s = solve_catenary(&stiff, span, 0.0, None).unwrap();
        assert!(
            (s.force.vertical - 0.5 * W * l0).abs() <= 1e-9 * W * l0,
            "{s:?}"
        );
        let h = s.force.horizontal;
        let cosh = h / W * ((W * span / (2.0 * h)).cosh() - 1.0);
        let sag = mid_span_sag(&stiff, &s.force, span, 0.0);
        assert!(
            (sag - cosh).abs() <= 1e-9 * cosh.max(1e-3),
            "{sag} vs {cosh}"
        );
        // Inextensible: the arc length is L0, 2 (H / w) sinh(w span / (2 H)).
        let arc = 2.0 * h / W * (W * span / (2.0 * h)).sinh();
        assert!((arc - l0).abs() <= 1e-8 * l0, "{arc} vs {l0}");
    }
}

#[test]
fn newton_jacobian_matches_finite_differences() {
    for (l0, h, v) in [
        (10.0, 250.0, -180.0),
        (7.0, 30.0, 2.0),
        (12.0, 1.5, 4.0),
        (3.0, 4000.0, -2000.0),
    ] {
        let c = cable(l0, W);
        let f = EndForce {
            horizontal: h,
            vertical: v,
        };
        let (_, j) = span_equations(&c, &f);
        for (k, dh, dv) in [(0, 1.0, 0.0), (1, 0.0, 1.0)] {
            let step = 1e-5 * h.hypot(v);
            let at = |sign: f64| {
                span_equations(
                    &c,
                    &EndForce {
                        horizontal: h + sign * step * dh,
                        vertical: v + sign * step * dv,
                    },
                )
                .0
            };
            let ((xp, zp), (xm, zm)) = (at(1.0), at(-1.0));
            let fd = [(xp - xm) / (2.0 * step), (zp - zm) / (2.0 * step)];
            for row in 0..2 {
                let scale = j[0][0].abs().max(j[1][1].abs());
                assert!(
                    (fd[row] - j[row][k]).abs() <= 1e-6 * scale,
                    "L0 {l0} H {h} V {v}: d{row}/d{k} = {} vs fd {}",
                    j[row][k],
                    fd[row]
                );
            }
        }
    }
}

#[test]
fn the_shape_obeys_statics_and_hookes_law() {
    // Integrate dr/ds = (H, Tz(s)) (1/|T| + 1/EA) by Simpson's rule, from the
    // constitutive law alone: it reaches B. Then read the force back off the
    // closed-form profile: |dr/ds| = 1 + |T|/EA along the tangent; H is the
    // same all along and Tz grows by w per unit length, V - w L0 at A to V at B.
    for (span, rise, t) in [(9.0, -4.3, 260.0), (5.0, 2.0, 20.0), (10.0, 0.0, 5.0)] {
        let l = f64::hypot(span, rise);
        let c = cable(l0_for(l, t), W);
        let sol = solve_catenary(&c, span, rise, None).unwrap();
        let (h, v) = (sol.force.horizontal, sol.force.vertical);
        let l0 = c.unstretched_length;
        let tz = |s: f64| v - W * (l0 - s);
        let rate = |s: f64| {
            let tt = h.hypot(tz(s));
            (h * (1.0 / tt + 1.0 / EA), tz(s) * (1.0 / tt + 1.0 / EA))
        };
        let n = 2000;
        let ds = l0 / n as f64;
        let (mut x, mut z) = (0.0, 0.0);
        for k in 0..n {
            let s0 = k as f64 * ds;
            let (a, m, b) = (rate(s0), rate(s0 + 0.5 * ds), rate(s0 + ds));
            x += ds / 6.0 * (a.0 + 4.0 * m.0 + b.0);
            z += ds / 6.0 * (a.1 + 4.0 * m.1 + b.1);
        }
        assert!(
            (x - span).abs() < 1e-9 && (z - rise).abs() < 1e-9,
            "({x}, {z}) vs ({span}, {rise})"
        );
        let e = 1e-4;
        let end_force = sol.force;
        let force_at = |at: f64| {
            let (xp, zp) = cable_point(&c, &end_force, at + e);
            let (xm, zm) = cable_point(&c, &end_force, at - e);
            let (dx, dz) = ((xp - xm) / (2.0 * e), (zp - zm) / (2.0 * e));
            let stretch = dx.hypot(dz);
            let tension = EA * (stretch - 1.0);
            (tension * dx / stretch, tension * dz / stretch)
        };
        let ends = [e, l0 - e];
        let (ha, va) = force_at(ends[0]);
        let (hb, vb) = force_at(ends[1]);
        for k in 1..10 {
            let (hk, _) = force_at(l0 * k as f64 / 10.0);
            assert!((hk - h).abs() <= 1e-4 * h.max(1.0), "H {hk} vs {h}");
        }
        assert!((ha - h).abs() <= 1e-4 * h.max(1.0) && (hb - h).abs() <= 1e-4 * h.max(1.0));
        // vb - va = w (L0 - 2e): the weight of the cable between the two points.
        assert!(
            ((vb - va) - W * (l0 - 2.0 * e)).abs() <= 1e-4 * h.max(1.0),
            "{vb} - {va} vs {}",
            W * l0
        );
        assert!((vb - v).abs() <= 1e-4 * h.max(1.0));
    }
}

#[test]
fn forces_on_the_cable_balance_its_weight_in_3d() {
    // Gravity along a tilted axis: the frame comes from `gravity`, not from z.
    let g = Vector3::new(1.0, -2.0, -9.5);
    let a = Vector3::new(-6.0, 4.0, 5.0);
    let b = Vector3::new(0.5, -1.0, 1.5);
    let lm = 0.0644;
    let c = catenary_3d(&a, &b, &g, 0.999 * (b - a).norm(), EA, lm, None).unwrap();
    let platform_on_cable = -c.force_on_platform;
    let exit_on_cable = -c.tension_at_exit * c.direction_at_exit;
    let weight = lm * 0.999 * (b - a).norm() * g;
    let sum = platform_on_cable + exit_on_cable + weight;
    assert!(sum.norm() <= 1e-9 * c.tension_at_platform, "{sum}");
    // The force at B lies in the vertical plane of A and B.
    let normal = (b - a).cross(&g);
    assert!(c.force_on_platform.dot(&normal).abs() <= 1e-9 * c.tension_at_platform * normal.norm());
    assert!((c.direction_at_platform.norm() - 1.0).abs() < 1e-15);
    assert!(!c.slack && c.sag() > 0.0);
}

#[test]
fn newton_converges_fast_warm_and_cold_and_reports_its_faults() {
    let (span, rise) = (8.0, -4.0);
    let l = f64::hypot(span, rise);
    let c = cable(l0_for(l, 250.0), W);
    let cold = solve_catenary(&c, span, rise, None).unwrap();
    assert!(cold.iterations <= 10, "{cold:?}");
    // A warm start from the solution for a span 0.1 mm shorter.
    let near = solve_catenary(&c, span - 1e-4, rise, None).unwrap();
    let warm = solve_catenary(&c, span, rise, Some(near.force)).unwrap();
    assert!(warm.iterations <= 3, "{warm:?}");
    assert!((warm.force.horizontal - cold.force.horizontal).abs() < 1e-6);
    // A deep, slack-looking cable still solves, with H > 0 and its lowest
    // point between the ends.
    let deep = catenary_3d(
        &Vector3::new(0.0, 0.0, 5.0),
        &Vector3::new(4.0, 0.0, 4.0),
        &Vector3::new(0.0, 0.0, -9.81),
        9.0,
        EA,
        0.0644,
        None,
    )
    .unwrap();
    assert!(
        deep.slack && deep.solution.force.horizontal > 0.0,
        "{deep:?}"
    );
    assert!(deep.sag() > 1.0, "{deep:?}");
    assert!(matches!(
        solve_catenary(&c, 0.0, -3.0, None),
        Err(CatenaryError::Vertical { .. })
    ));
    for bad in [
        cable(0.0, W),
        cable(f64::NAN, W),
        cable(5.0, -1.0),
        CatenaryCable {
            unstretched_length: 5.0,
            stiffness: 0.0,
            weight: W,
        },
    ] {
        assert!(matches!(
            solve_catenary(&bad, 4.0, -3.0, None),
            Err(CatenaryError::BadInput { .. })
        ));
    }
}

/// The warm start's prediction is first order: moving span, rise and L0
/// together by d, the predicted force misses the solved one by O(d^2)
/// (halving d quarters the miss), against the O(d) of the stored force.
#[test]
fn the_warm_start_predicts_to_second_order() {
    let (span, rise) = (8.0, -4.0);
    let l0 = l0_for(f64::hypot(span, rise), 250.0);
    let c = cable(l0, W);
    let solved = solve_catenary(&c, span, rise, None).unwrap();
    let warm = CatenaryWarmStart::new(&c, span, rise, &solved);
    let miss = |d: f64| {
        let moved = cable(l0 + 0.3 * d, W);
        let (s, r) = (span + d, rise - 0.5 * d);
        let exact = solve_catenary(&moved, s, r, None).unwrap().force;
        let predicted = warm.predict(&moved, s, r);
        let off =
            |f: EndForce| f64::hypot(f.horizontal - exact.horizontal, f.vertical - exact.vertical);
        (off(predicted), off(warm.force))
    };
    let (p1, stored1) = miss(1e-3);
    let (p2, _) = miss(5e-4);
    assert!(stored1 > 1.0, "the move changes the force: {stored1} N");
    assert!(p1 < 0.05 * stored1, "prediction {p1} N, stored {stored1} N");
    let ratio = p1 / p2;
    assert!(
        (3.5..4.5).contains(&ratio),
        "miss ratio {ratio} (p1 {p1}, p2 {p2})"
    );

    // From a small move both starts reach the same force; the prediction
    // never needs more Newton steps than the stored force.
    let moved = cable(l0 + 3e-7, W);
    let (s, r) = (span + 1e-6, rise - 5e-7);
    let from_prediction = solve_catenary(&moved, s, r, Some(warm.predict(&moved, s, r))).unwrap();
    let from_stored = solve_catenary(&moved, s, r, Some(warm.force)).unwrap();
    assert!(from_prediction.iterations <= from_stored.iterations);
    let (a, b) = (from_prediction.force, from_stored.force);
    assert!((a.horizontal - b.horizontal).abs() < 1e-6 && (a.vertical - b.vertical).abs() < 1e-6);
}

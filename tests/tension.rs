//! Tests of the feasible-polygon tension distribution (eq. 25) and its
//! cross-check with the general QP.

use cogiro::kinematics::CableState;
use cogiro::preset::{cogiro_geometry, CableVector, TensionLimits, CABLES};
use cogiro::tension::{
    distribute, distribute_from_jacobian, distribute_with_basis,
    distribute_with_part_from_jacobian, feasible_polygon, null_space_basis, particular_solution,
    FeasiblePolygon, NullSpaceBasis, TensionError, TensionStatus, WrenchMatrix,
};
use nalgebra::{DMatrix, DVector, Matrix2, SMatrix, Vector2, Vector6};
use proptest::prelude::*;

#[path = "support/general_qp.rs"]
mod general_qp;
use general_qp::{general_qp, QpError};

const LIMITS: TensionLimits = TensionLimits {
    min: 0.0,
    max: 5000.0,
};
const MASS: f64 = 79.0;
const G: f64 = 9.81;

/// Small deterministic generator (SplitMix64), so that no extra dev-dependency is needed.
struct Rng(u64);
impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
    fn pose(&mut self) -> Vector6<f64> {
        Vector6::new(
            self.uniform(-3.5, 3.5),
            self.uniform(-2.5, 2.5),
            self.uniform(1.2, 2.5),
            self.uniform(-0.3, 0.3),
            self.uniform(-0.3, 0.3),
            self.uniform(-0.3, 0.3),
        )
    }
    fn unit6(&mut self) -> Vector6<f64> {
        Vector6::from_fn(|_, _| self.uniform(-1.0, 1.0)).normalize()
    }
}

fn x0() -> Vector6<f64> {
    Vector6::new(0.0, 0.0, 1.296, 0.0, 0.0, 0.0)
}

fn static_wrench() -> Vector6<f64> {
    Vector6::new(0.0, 0.0, MASS * G, 0.0, 0.0, 0.0)
}

fn wrench_matrix(pose: &Vector6<f64>) -> WrenchMatrix {
    CableState::new(&cogiro_geometry(), pose).wrench_matrix()
}

/// W at x0 built by hand from Table 1: row i of J is \[u_i^T, (b_i x u_i)^T\] (R = T = I).
fn hand_wrench_matrix_x0() -> WrenchMatrix {
    let g = cogiro_geometry();
    let p = x0().fixed_rows::<3>(0).into_owned();
    let mut w = WrenchMatrix::zeros();
    for i in 0..CABLES {
        let b = g.platform_points[i];
        let u = (p + b - g.base_points[i]).normalize();
        let m = b.cross(&u);
        for k in 0..3 {
            w[(k, i)] = -u[k];
            w[(k + 3, i)] = -m[k];
        }
    }
    w
}

/// Basis of ker W by an independent method: W = \[W_d W_c\], N = \[-W_d^-1 W_c; I_2\].
fn eliminated_basis(w: &WrenchMatrix) -> NullSpaceBasis {
    let wd = w.fixed_columns::<6>(0).into_owned();
    let wc = w.fixed_columns::<2>(6).into_owned();
    let top = -(wd.lu().solve(&wc).expect("W_d invertible"));
    let mut n = NullSpaceBasis::zeros();
    n.fixed_rows_mut::<6>(0).copy_from(&top);
    n[(6, 0)] = 1.0;
    n[(7, 1)] = 1.0;
    n
}

fn assert_admissible(t: &CableVector, limits: &TensionLimits) {
    for (i, v) in t.iter().enumerate() {
        assert!(v.is_finite(), "cable {i} tension not finite");
        assert!(
            *v >= limits.min - 1e-9 && *v <= limits.max + 1e-9,
            "cable {i}: {v} N outside limits"
        );
    }
}

fn assert_balances(w: &WrenchMatrix, t: &CableVector, wrench: &Vector6<f64>) {
    let err = (w * t - wrench).norm();
    assert!(
        err <= 1e-9 * wrench.norm().max(1.0),
        "|W t - w| = {err} for |w| = {}",
        wrench.norm()
    );
}

fn relative_diff(a: &CableVector, b: &CableVector) -> f64 {
    (a - b).norm() / a.norm().max(b.norm()).max(1.0)
}

#[test]
fn kinematics_wrench_matrix_matches_hand_built_one_at_x0() {
    let diff = (wrench_matrix(&x0()) - hand_wrench_matrix_x0()).amax();
    assert!(diff < 1e-12, "{diff}");
}

#[test]
fn static_wrench_at_x0_is_feasible_and_balanced() {
    let w = hand_wrench_matrix_x0();
    let sol = distribute(&w, &static_wrench(), &LIMITS);
    println!("tensions at x0 [N]: {:?}", sol.tensions.as_slice());
    assert_eq!(sol.status, TensionStatus::Feasible);
    assert!(sol.is_feasible());
    assert_balances(&w, &sol.tensions, &static_wrench());
    assert_admissible(&sol.tensions, &LIMITS);
    assert!(sol.wrench_residual < 1e-9);
    // Cables can only pull the platform up: total vertical pull equals the weight.
    let vertical: f64 = (0..CABLES).map(|i| -w[(2, i)] * sol.tensions[i]).sum();
    assert!((vertical + MASS * G).abs() < 1e-8);
    // The centroid is strictly inside: every cable is slack-free and below t_max.
    assert!(sol.tensions.iter().all(|&t| t > 1.0 && t < 4999.0));
    // The tensions are t_p + N lambda for the basis of null_space_basis.
    let n = null_space_basis(&w).unwrap();
    let tp = particular_solution(&w, &static_wrench()).unwrap();
    assert!(relative_diff(&(tp + n * sol.lambda), &sol.tensions) < 1e-12);
}

#[test]
fn wrong_sign_wrench_is_infeasible() {
    // All cables leave the platform upwards: they cannot push it down.
    let w = wrench_matrix(&x0());
    let sol = distribute(&w, &(-static_wrench()), &LIMITS);
    assert_eq!(sol.status, TensionStatus::Saturated);
    assert_admissible(&sol.tensions, &LIMITS);
    assert!(sol.wrench_residual > 0.5 * MASS * G);
}

#[test]
fn null_space_basis_is_orthonormal_and_exact() {
    let mut rng = Rng(1);
    for _ in 0..200 {
        let w = wrench_matrix(&rng.pose());
        let n = null_space_basis(&w).unwrap();
        assert!(
            (w * n).amax() <= 1e-12 * w.amax(),
            "|W N| = {}",
            (w * n).amax()
        );
        assert!((n.transpose() * n - Matrix2::identity()).amax() < 1e-12);
    }
}

#[test]
fn tensions_independent_of_null_space_basis() {
    let mut rng = Rng(2);
    let mut checked = 0;
    for _ in 0..300 {
        let w = wrench_matrix(&rng.pose());
        let wrench = static_wrench() + rng.unit6() * rng.uniform(0.0, 0.1 * MASS * G);
        let reference = distribute(&w, &wrench, &LIMITS);
        let n = null_space_basis(&w).unwrap();
        let m = loop {
            let m = Matrix2::from_fn(|_, _| rng.uniform(-2.0, 2.0));
            if m.determinant().abs() > 0.3 {
                break m;
            }
        };
        for basis in [n, n * m, eliminated_basis(&w), eliminated_basis(&w) * m] {
            let sol = distribute_with_basis(&w, &wrench, &basis, &LIMITS);
            assert_eq!(sol.status, reference.status);
            let d = relative_diff(&sol.tensions, &reference.tensions);
            assert!(d < 1e-9, "basis changes the tensions by {d} (relative)");
        }
        checked += reference.is_feasible() as usize;
    }
    assert!(checked > 250, "too few feasible cases: {checked}");
}

/// Random full-rank 6 x m matrix with entries in \[-1, 1\].
fn random_matrix(rng: &mut Rng, m: usize) -> DMatrix<f64> {
    DMatrix::from_fn(6, m, |_, _| rng.uniform(-1.0, 1.0))
}

/// A wrench strictly inside the wrench set: W t with every t_i at least 5 % of
/// the range away from the limits (so any method must find it feasible).
fn inside_wrench(rng: &mut Rng, w: &DMatrix<f64>, limits: &TensionLimits) -> DVector<f64> {
    let span = limits.max - limits.min;
    let t = DVector::from_fn(w.ncols(), |_, _| {
        rng.uniform(limits.min + 0.05 * span, limits.max - 0.05 * span)
    });
    w * t
}

/// A wrench 20 % (of the centre-to-face distance) beyond a supporting
/// hyperplane of the wrench set {W t : t in the box}: d^T w > max_t d^T W t,
/// so it is infeasible with a wide margin.
fn outside_wrench(rng: &mut Rng, w: &DMatrix<f64>, limits: &TensionLimits) -> DVector<f64> {
    let d = DVector::from_column_slice(rng.unit6().as_slice());
    let c = w.transpose() * &d;
    let support: f64 = c
        .iter()
        .map(|&ci| (ci * limits.min).max(ci * limits.max))
        .sum();
    let centre = w * DVector::from_element(w.ncols(), 0.5 * (limits.min + limits.max));
    let gap = support - d.dot(&centre);
    let along = support + 0.2 * gap - d.dot(&centre);
    // Move from the centre along d (|d| = 1) until beyond the hyperplane.
    &centre + &d * along
}

fn to_static(w: &DMatrix<f64>) -> WrenchMatrix {
    WrenchMatrix::from_fn(|i, j| w[(i, j)])
}

#[test]
fn agrees_with_general_qp_on_feasibility() {
    let mut rng = Rng(3);
    let mut counts = [0usize; 2];
    for case in 0..400 {
        let w = if case % 2 == 0 {
            let s = wrench_matrix(&rng.pose());
            DMatrix::from_fn(6, 8, |i, j| s[(i, j)])
        } else {
            random_matrix(&mut rng, 8)
        };
        let feasible = case % 4 < 2;
        let wrench = if feasible {
            inside_wrench(&mut rng, &w, &LIMITS)
        } else {
            outside_wrench(&mut rng, &w, &LIMITS)
        };
        let ws = to_static(&w);
        let wrench6 = Vector6::from_column_slice(wrench.as_slice());
        let sol = distribute(&ws, &wrench6, &LIMITS);
        let qp = general_qp(&w, &wrench, &LIMITS).expect("solver runs");
        assert_eq!(sol.is_feasible(), feasible, "polygon method, case {case}");
        assert_eq!(qp.is_some(), feasible, "general QP, case {case}");
        assert_admissible(&sol.tensions, &LIMITS);
        if let Some(t) = qp {
            let err = (&w * &t - &wrench).norm();
            assert!(err <= 1e-6 * wrench.norm(), "QP residual {err}");
            assert_balances(&ws, &sol.tensions, &wrench6);
        } else {
            assert_eq!(sol.status, TensionStatus::Saturated);
            assert!(sol.wrench_residual > 0.0);
        }
        counts[feasible as usize] += 1;
    }
    assert_eq!(counts, [200, 200]);
}

#[test]
fn general_qp_handles_other_cable_counts() {
    let mut rng = Rng(4);
    for m in [6, 7, 9, 12] {
        for _ in 0..20 {
            let w = random_matrix(&mut rng, m);
            let inside = inside_wrench(&mut rng, &w, &LIMITS);
            let t = general_qp(&w, &inside, &LIMITS).unwrap().expect("feasible");
            assert!((&w * &t - &inside).norm() <= 1e-6 * inside.norm());
            assert!(t.iter().all(|&v| (LIMITS.min..=LIMITS.max).contains(&v)));
            let outside = outside_wrench(&mut rng, &w, &LIMITS);
            assert_eq!(general_qp(&w, &outside, &LIMITS).unwrap(), None);
        }
    }
    let w = random_matrix(&mut rng, 5);
    let err = general_qp(&w, &DVector::zeros(6), &LIMITS).unwrap_err();
    assert!(matches!(err, QpError::Dimensions { .. }));
    let w = random_matrix(&mut rng, 8);
    let bad = TensionLimits {
        min: 10.0,
        max: 1.0,
    };
    assert!(matches!(
        general_qp(&w, &DVector::zeros(6), &bad),
        Err(QpError::InvalidLimits { .. })
    ));
    let mut nan = DVector::zeros(6);
    nan[2] = f64::NAN;
    assert_eq!(general_qp(&w, &nan, &LIMITS), Err(QpError::NonFinite));
}

/// Shoelace area and centroid of a simple polygon, written independently.
fn shoelace(v: &[Vector2<f64>]) -> (f64, Vector2<f64>) {
    let mut a = 0.0;
    let mut c = Vector2::zeros();
    for k in 0..v.len() {
        let (p, q) = (v[k], v[(k + 1) % v.len()]);
        let cross = p.x * q.y - q.x * p.y;
        a += cross / 2.0;
        c += (p + q) * cross;
    }
    (a, c / (6.0 * a))
}

#[test]
fn centroid_is_area_centroid_of_hand_made_polygon() {
    // Box [0, 4] x [0, 2] minus the corner x + y > 5: the pentagon
    // (0,0) (4,0) (4,1) (3,2) (0,2).
    let mut poly = FeasiblePolygon::from_box(Vector2::new(0.0, 0.0), Vector2::new(4.0, 2.0));
    poly.clip(&Vector2::new(1.0, 1.0), 5.0);
    let expected = [
        Vector2::new(0.0, 0.0),
        Vector2::new(4.0, 0.0),
        Vector2::new(4.0, 1.0),
        Vector2::new(3.0, 2.0),
        Vector2::new(0.0, 2.0),
    ];
    let (area, centroid) = shoelace(&expected);
    assert!((area - 7.5).abs() < 1e-12);
    assert!((poly.area() - area).abs() < 1e-12);
    let c = poly.centroid().unwrap();
    assert!((c - centroid).norm() < 1e-12, "{c} vs {centroid}");
    // By hand: (8*(2,1) - 0.5*(11/3, 5/3)) / 7.5.
    let by_hand = (Vector2::new(2.0, 1.0) * 8.0 - Vector2::new(11.0 / 3.0, 5.0 / 3.0) * 0.5) / 7.5;
    assert!((c - by_hand).norm() < 1e-12);
    // Not the vertex average (which would be (2.2, 1.0)).
    let average = expected.iter().sum::<Vector2<f64>>() / 5.0;
    assert!((c - average).norm() > 0.05);
}

#[test]
fn a_thin_polygon_keeps_its_area_centroid_wherever_it_lies() {
    // The right triangle (0,0) (1,0) (0,1e-6): area 5e-7, far above
    // DEGENERATE_AREA (1e-9) times its squared diameter (about 1), so its
    // centroid is the area centroid (1/3, 1e-6/3), not the midpoint of its
    // farthest vertices (1/2, 5e-7). Translated by 1000 along x the test of
    // degeneracy must not change (it depends on the size, not the place),
    // and the centroid moves by the translation.
    let triangle = |x0: f64| {
        let mut poly =
            FeasiblePolygon::from_box(Vector2::new(x0, 0.0), Vector2::new(x0 + 1.0, 1e-6));
        poly.clip(&Vector2::new(1.0, 1e6), x0 + 1.0);
        poly
    };
    for x0 in [0.0, 1000.0] {
        let poly = triangle(x0);
        assert!((poly.area() - 5e-7).abs() < 1e-12, "area {}", poly.area());
        let c = poly.centroid().unwrap();
        let expected = Vector2::new(x0 + 1.0 / 3.0, 1e-6 / 3.0);
        assert!(
            (c.x - expected.x).abs() < 1e-9,
            "{c} vs {expected} at x0 = {x0}"
        );
        assert!(
            (c.y - expected.y).abs() < 1e-12,
            "{c} vs {expected} at x0 = {x0}"
        );
    }
}

#[test]
fn a_sliver_is_taken_as_its_longest_chord() {
    // The mirror of the test above: the right triangle (0,0) (1,0) (0,1e-10)
    // has area 5e-11, below DEGENERATE_AREA (1e-9) times its squared
    // diameter (about 1): a segment to within round-off, whose centroid is
    // the midpoint of its farthest vertices, x = 1/2 (of either longest
    // chord: (0,0)-(1,0) or (1,0)-(0,1e-10)), not the area centroid's 1/3.
    for x0 in [0.0, 1000.0] {
        let mut poly =
            FeasiblePolygon::from_box(Vector2::new(x0, 0.0), Vector2::new(x0 + 1.0, 1e-10));
        poly.clip(&Vector2::new(1.0, 1e10), x0 + 1.0);
        assert!(
            poly.area() > 0.0 && poly.area() < 1e-10,
            "area {}",
            poly.area()
        );
        let c = poly.centroid().unwrap();
        assert!((c.x - (x0 + 0.5)).abs() < 1e-9, "{c} at x0 = {x0}");
        assert!((0.0..=1e-10).contains(&c.y), "{c} at x0 = {x0}");
    }
}

#[test]
fn centroid_of_real_polygon_matches_monte_carlo() {
    // A strongly asymmetric wrench so the polygon is irregular.
    let pose = Vector6::new(2.5, -1.5, 1.5, 0.1, -0.2, 0.25);
    let w = wrench_matrix(&pose);
    let wrench = Vector6::new(300.0, -200.0, 2500.0, 150.0, -100.0, 50.0);
    let limits = TensionLimits {
        min: 100.0,
        max: 3000.0,
    };
    let sol = distribute(&w, &wrench, &limits);
    assert_eq!(sol.status, TensionStatus::Feasible);
    let n = null_space_basis(&w).unwrap();
    let tp = particular_solution(&w, &wrench).unwrap();
    let poly = feasible_polygon(&tp, &n, &limits, 0.0);
    let v = poly.vertices();
    println!(
        "polygon with {} vertices, area {} N^2",
        v.len(),
        poly.area()
    );
    assert!(v.len() >= 4);
    // The region sampled comes from the problem, not from the polygon: N has
    // orthonormal columns, so a feasible lambda is N^T (t - t_p) with every
    // t_i in [t_min, t_max], and each coordinate lies in the interval sum of
    // N_ik [t_min - t_p,i, t_max - t_p,i]. That box holds every feasible
    // lambda whatever the clipping code computes.
    assert!((n.transpose() * n - Matrix2::identity()).amax() < 1e-12);
    let bound = |k: usize, pick: fn(f64, f64) -> f64| {
        (0..CABLES)
            .map(|i| {
                let (a, b) = (
                    n[(i, k)] * (limits.min - tp[i]),
                    n[(i, k)] * (limits.max - tp[i]),
                );
                pick(a, b)
            })
            .sum::<f64>()
    };
    let lo = Vector2::new(bound(0, f64::min), bound(1, f64::min));
    let hi = Vector2::new(bound(0, f64::max), bound(1, f64::max));
    // The polygon lies inside it (the converse of what is sampled).
    assert!(v
        .iter()
        .all(|p| p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y));
    // Rejection sampling of {lambda : limits hold} in that box (pure bound
    // checks: independent of the clipping code).
    let mut rng = Rng(5);
    let (mut sum, mut hits, total) = (Vector2::zeros(), 0usize, 2_000_000);
    for _ in 0..total {
        let l = Vector2::new(rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y));
        let t = tp + n * l;
        if t.iter().all(|&x| x >= limits.min && x <= limits.max) {
            sum += l;
            hits += 1;
        }
    }
    println!("{hits} of {total} samples in the polygon");
    assert!(hits > 10_000, "too few samples in the polygon: {hits}");
    let mc = sum / hits as f64;
    let mc_area = (hi - lo).x * (hi - lo).y * hits as f64 / total as f64;
    // The tolerances scale with the size of the sampled set, sqrt(area).
    let size = mc_area.sqrt();
    println!(
        "centroid {:?} vs Monte Carlo {:?} (size {size})",
        sol.lambda.as_slice(),
        mc.as_slice()
    );
    assert!((mc_area / poly.area() - 1.0).abs() < 0.02);
    assert!(
        (sol.lambda - mc).norm() < 5e-3 * size,
        "centroid off by {}",
        (sol.lambda - mc).norm()
    );
    let average = v.iter().sum::<Vector2<f64>>() / v.len() as f64;
    let off = (average - mc).norm() / size;
    println!(
        "vertex average {:?} is off by {off} (relative)",
        average.as_slice()
    );
    // The test can tell the area centroid from the vertex average.
    assert!(
        off > 2.0 * 5e-3,
        "vertex average too close to the centroid for this test"
    );
}

#[test]
fn degenerate_polygons() {
    let b = FeasiblePolygon::from_box(Vector2::new(0.0, 0.0), Vector2::new(4.0, 2.0));
    // Segment x = 1, y in [0, 2].
    let mut seg = b;
    seg.clip(&Vector2::new(1.0, 0.0), 1.0);
    seg.clip(&Vector2::new(-1.0, 0.0), -1.0);
    assert!(!seg.is_empty());
    assert!((seg.centroid().unwrap() - Vector2::new(1.0, 1.0)).norm() < 1e-12);
    // Point (4, 2).
    let mut point = b;
    point.clip(&Vector2::new(-1.0, -1.0), -6.0);
    assert!((point.centroid().unwrap() - Vector2::new(4.0, 2.0)).norm() < 1e-12);
    // Empty.
    let mut empty = b;
    empty.clip(&Vector2::new(1.0, 0.0), -1.0);
    assert!(empty.is_empty());
    assert_eq!(empty.centroid(), None);
    assert!(FeasiblePolygon::from_box(Vector2::new(1.0, 0.0), Vector2::new(0.0, 1.0)).is_empty());

    // End to end: t_min = t_max leaves a single admissible tension vector.
    let w = wrench_matrix(&x0());
    let t_star = CableVector::repeat(800.0);
    let wrench = w * t_star;
    let limits = TensionLimits {
        min: 800.0,
        max: 800.0,
    };
    let sol = distribute(&w, &wrench, &limits);
    assert_eq!(sol.status, TensionStatus::Feasible);
    assert!(relative_diff(&sol.tensions, &t_star) < 1e-12);
    // A segment: the tensions of two cables pinned by t_max at once.
    let a = distribute(&w, &static_wrench(), &LIMITS);
    let pinned = TensionLimits {
        min: 0.0,
        max: a.tensions.max(),
    };
    let sol = distribute(&w, &static_wrench(), &pinned);
    assert_eq!(sol.status, TensionStatus::Feasible);
    assert_admissible(&sol.tensions, &pinned);
    assert_balances(&w, &sol.tensions, &static_wrench());
}

/// Sum of squared bound violations of t_p + N lambda (the fallback's objective).
fn violation(
    tp: &CableVector,
    n: &NullSpaceBasis,
    limits: &TensionLimits,
    l: &Vector2<f64>,
) -> f64 {
    (tp + n * l)
        .iter()
        .map(|&t| {
            let e = (limits.min - t).max(t - limits.max).max(0.0);
            e * e
        })
        .sum()
}

#[test]
fn infeasible_wrench_gives_admissible_closest_tensions() {
    let w = wrench_matrix(&x0());
    let n = null_space_basis(&w).unwrap();
    let cases = [
        static_wrench() * 100.0,
        -static_wrench(),
        Vector6::new(0.0, 0.0, MASS * G, 0.0, 0.0, 5.0e4),
        Vector6::new(2.0e4, 0.0, 1.0e3, 0.0, 0.0, 0.0),
        Vector6::new(1e12, -1e12, 1e12, 1e11, 0.0, -1e12),
    ];
    for wrench in cases {
        let sol = distribute(&w, &wrench, &LIMITS);
        assert_eq!(sol.status, TensionStatus::Saturated, "{wrench}");
        assert_admissible(&sol.tensions, &LIMITS);
        assert!(sol.wrench_residual.is_finite() && sol.wrench_residual > 0.0);
        assert!(
            ((w * sol.tensions - wrench).norm() - sol.wrench_residual).abs()
                <= 1e-9 * wrench.norm()
        );
        assert!(sol.lambda.iter().all(|v| v.is_finite()));
        // lambda is a minimiser of the violation: no small move improves it.
        let tp = particular_solution(&w, &wrench).unwrap();
        let f0 = violation(&tp, &n, &LIMITS, &sol.lambda);
        let h = 1e-6 * (1.0 + sol.lambda.norm());
        for k in 0..16 {
            let a = k as f64 * std::f64::consts::PI / 8.0;
            let f = violation(
                &tp,
                &n,
                &LIMITS,
                &(sol.lambda + Vector2::new(a.cos(), a.sin()) * h),
            );
            assert!(
                f >= f0 * (1.0 - 1e-9) - 1e-12,
                "violation decreases: {f} < {f0}"
            );
        }
        // And it does better than the minimum-norm solution clamped.
        assert!(f0 <= violation(&tp, &n, &LIMITS, &Vector2::zeros()) + 1e-9);
    }
}

#[test]
fn singular_and_invalid_inputs_never_give_nan() {
    let w = wrench_matrix(&x0());
    // Rank-deficient: two identical pairs of columns collapse W to rank 5.
    let mut singular = w;
    singular.row_mut(5).fill(0.0);
    let sol = distribute(&singular, &static_wrench(), &LIMITS);
    assert_eq!(sol.status, TensionStatus::Singular);
    assert_admissible(&sol.tensions, &LIMITS);
    assert!(sol.wrench_residual.is_finite());
    assert_eq!(null_space_basis(&singular), Err(TensionError::Singular));
    assert_eq!(
        particular_solution(&singular, &static_wrench()),
        Err(TensionError::Singular)
    );
    let sol = distribute(&WrenchMatrix::zeros(), &static_wrench(), &LIMITS);
    assert_eq!(sol.status, TensionStatus::Singular);

    let mut nan = static_wrench();
    nan[0] = f64::NAN;
    let sol = distribute(&w, &nan, &LIMITS);
    assert_eq!(sol.status, TensionStatus::InvalidInput);
    assert!(sol.tensions.iter().all(|v| v.is_finite()));
    assert!(!sol.wrench_residual.is_nan());
    let mut inf_w = w;
    inf_w[(1, 1)] = f64::INFINITY;
    assert_eq!(
        distribute(&inf_w, &static_wrench(), &LIMITS).status,
        TensionStatus::InvalidInput
    );
    assert_eq!(null_space_basis(&inf_w), Err(TensionError::NonFinite));
    for bad in [
        TensionLimits {
            min: 10.0,
            max: 1.0,
        },
        TensionLimits {
            min: f64::NAN,
            max: 1.0,
        },
        TensionLimits {
            min: 0.0,
            max: f64::INFINITY,
        },
    ] {
        let sol = distribute(&w, &static_wrench(), &bad);
        assert_eq!(sol.status, TensionStatus::InvalidInput);
        assert!(sol.tensions.iter().all(|v| v.is_finite()));
    }
    // A basis that is not a basis of ker W.
    let n = null_space_basis(&w).unwrap();
    let not_null = NullSpaceBasis::from_fn(|i, j| (i + 2 * j) as f64);
    let rank_one = NullSpaceBasis::from_columns(&[n.column(0).into_owned(), n.column(0) * 2.0]);
    for basis in [not_null, rank_one, NullSpaceBasis::zeros(), n * f64::NAN] {
        let sol = distribute_with_basis(&w, &static_wrench(), &basis, &LIMITS);
        assert_eq!(sol.status, TensionStatus::InvalidInput);
        assert!(sol.tensions.iter().all(|v| v.is_finite()));
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 512,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    /// Random workspace poses, static wrench of the 79 kg platform with up to
    /// 10 % perturbation: always feasible, balanced, within limits, basis-free.
    #[test]
    fn static_wrench_over_workspace(
        x in -3.5f64..3.5, y in -2.5f64..2.5, z in 1.2f64..2.5,
        phi in -0.3f64..0.3, theta in -0.3f64..0.3, psi in -0.3f64..0.3,
        perturbation in proptest::array::uniform6(-1.0f64..1.0),
        size in 0.0f64..0.1,
        m in proptest::array::uniform4(-2.0f64..2.0),
    ) {
        let pose = Vector6::new(x, y, z, phi, theta, psi);
        let w = wrench_matrix(&pose);
        let dir = Vector6::from_column_slice(&perturbation);
        let dir = if dir.norm() > 1e-9 { dir.normalize() } else { Vector6::zeros() };
        let wrench = static_wrench() + dir * (size * MASS * G);
        let sol = distribute(&w, &wrench, &LIMITS);
        prop_assert_eq!(sol.status, TensionStatus::Feasible);
        assert_balances(&w, &sol.tensions, &wrench);
        assert_admissible(&sol.tensions, &LIMITS);
        let m = Matrix2::new(m[0], m[1], m[2], m[3]);
        if m.determinant().abs() > 0.1 {
            let n = null_space_basis(&w).unwrap() * m;
            let other = distribute_with_basis(&w, &wrench, &n, &LIMITS);
            prop_assert_eq!(other.status, TensionStatus::Feasible);
            prop_assert!(relative_diff(&other.tensions, &sol.tensions) < 1e-9);
        }
    }

    /// Any wrench at all (including absurd ones): finite, admissible tensions.
    #[test]
    fn any_wrench_gives_admissible_tensions(
        x in -3.5f64..3.5, y in -2.5f64..2.5, z in 1.2f64..2.5,
        phi in -0.3f64..0.3, theta in -0.3f64..0.3, psi in -0.3f64..0.3,
        wrench in proptest::array::uniform6(-2.0e4f64..2.0e4),
    ) {
        let w = wrench_matrix(&Vector6::new(x, y, z, phi, theta, psi));
        let wrench = Vector6::from_column_slice(&wrench);
        let sol = distribute(&w, &wrench, &LIMITS);
        assert_admissible(&sol.tensions, &LIMITS);
        prop_assert!(sol.wrench_residual.is_finite());
        match sol.status {
            TensionStatus::Feasible => assert_balances(&w, &sol.tensions, &wrench),
            TensionStatus::Saturated => prop_assert!(sol.wrench_residual > 0.0),
            other => prop_assert!(false, "unexpected status {:?}", other),
        }
    }
}

#[test]
fn static_matrix_helpers_are_consistent() {
    // The independent basis spans the same space as null_space_basis.
    let w = wrench_matrix(&Vector6::new(1.0, 1.0, 2.0, 0.1, 0.0, -0.1));
    let n = null_space_basis(&w).unwrap();
    let e = eliminated_basis(&w);
    assert!((w * e).amax() < 1e-12);
    let projected = n * (n.transpose() * e);
    assert!((projected - e).amax() < 1e-10);
    let _: SMatrix<f64, 8, 2> = n;
}

/// Random wrenches at random poses: half of them feasible (around the
/// static weight), half far too large (saturated).
fn random_cases(count: usize) -> Vec<(Vector6<f64>, Vector6<f64>)> {
    let mut rng = Rng(17);
    (0..count)
        .map(|k| {
            let pose = rng.pose();
            let scale = if k % 2 == 0 { 300.0 } else { 2.0e4 };
            (pose, static_wrench() + rng.unit6() * scale)
        })
        .collect()
}

#[test]
fn distribute_from_jacobian_is_distribute_of_minus_j_transpose() {
    let limits = TensionLimits {
        min: 50.0,
        max: 3000.0,
    };
    let mut statuses = Vec::new();
    for (pose, wrench) in random_cases(400) {
        let cables = CableState::new(&cogiro_geometry(), &pose);
        let w = -cables.jacobian.transpose();
        let expected = distribute(&w, &wrench, &limits);
        let got = distribute_from_jacobian(&cables.jacobian, &wrench, &limits);
        assert_eq!(got, expected, "pose {pose:?}, wrench {wrench:?}");
        statuses.push(got.status);
    }
    // Both branches were exercised.
    assert!(statuses.contains(&TensionStatus::Feasible));
    assert!(statuses.contains(&TensionStatus::Saturated));
    // Invalid input is reported the same way.
    let mut jacobian = CableState::new(&cogiro_geometry(), &x0()).jacobian;
    jacobian[(3, 2)] = f64::NAN;
    let got = distribute_from_jacobian(&jacobian, &static_wrench(), &limits);
    assert_eq!(got.status, TensionStatus::InvalidInput);
    assert_eq!(
        got,
        distribute(&-jacobian.transpose(), &static_wrench(), &limits)
    );
}

/// Two wrenches from one factorisation: each is its own distribution, bit
/// for bit (feasible and saturated ones, and the fallback of invalid input).
#[test]
fn a_part_distributed_with_a_wrench_is_its_own_distribution() {
    let limits = TensionLimits {
        min: 50.0,
        max: 3000.0,
    };
    let cases = random_cases(400);
    let mut statuses = Vec::new();
    for (k, (pose, wrench)) in cases.iter().enumerate() {
        let cables = CableState::new(&cogiro_geometry(), pose);
        let part = cases[(k + 1) % cases.len()].1;
        let (solution, part_tensions) =
            distribute_with_part_from_jacobian(&cables.jacobian, wrench, &part, &limits);
        assert_eq!(
            solution,
            distribute_from_jacobian(&cables.jacobian, wrench, &limits)
        );
        let own = distribute_from_jacobian(&cables.jacobian, &part, &limits);
        assert_eq!(part_tensions, own.tensions, "pose {pose:?}, part {part:?}");
        statuses.push(own.status);
    }
    assert!(statuses.contains(&TensionStatus::Feasible));
    assert!(statuses.contains(&TensionStatus::Saturated));
    let jacobian = CableState::new(&cogiro_geometry(), &x0()).jacobian;
    let mut bad = static_wrench();
    bad[0] = f64::NAN;
    let (solution, part_tensions) =
        distribute_with_part_from_jacobian(&jacobian, &static_wrench(), &bad, &limits);
    assert_eq!(solution.status, TensionStatus::InvalidInput);
    assert_eq!(part_tensions, CableVector::repeat(limits.min));
}

/// The polygon of `feasible_polygon` (which skips the clips that cut
/// nothing) against the plain Sutherland-Hodgman reference: a huge box
/// clipped by all 16 half-planes in turn.
#[test]
fn feasible_polygon_matches_clipping_by_every_half_plane() {
    let limits = TensionLimits {
        min: 50.0,
        max: 3000.0,
    };
    let mut compared = 0;
    for (pose, wrench) in random_cases(400) {
        let w = wrench_matrix(&pose);
        let n = null_space_basis(&w).unwrap();
        let tp = particular_solution(&w, &wrench).unwrap();
        let polygon = feasible_polygon(&tp, &n, &limits, 0.0);
        let big = 1.0e3 * (limits.max + tp.amax());
        let mut reference = FeasiblePolygon::from_box(Vector2::repeat(-big), Vector2::repeat(big));
        for i in 0..CABLES {
            let ni = Vector2::new(n[(i, 0)], n[(i, 1)]);
            reference.clip(&ni, limits.max - tp[i]);
            reference.clip(&-ni, tp[i] - limits.min);
        }
        assert_eq!(polygon.is_empty(), reference.is_empty(), "pose {pose:?}");
        if polygon.is_empty() {
            continue;
        }
        compared += 1;
        let size = limits.max;
        // The same vertex set (up to duplicates and rounding)...
        for (a, b) in [(&polygon, &reference), (&reference, &polygon)] {
            for v in a.vertices() {
                let nearest = b
                    .vertices()
                    .iter()
                    .map(|u| (u - v).norm())
                    .fold(f64::INFINITY, f64::min);
                assert!(nearest < 1e-9 * size, "vertex {v:?} missing ({nearest})");
            }
        }
        // ... hence the same area and centroid.
        assert!((polygon.area() - reference.area()).abs() < 1e-9 * size * size);
        let (c, r) = (polygon.centroid().unwrap(), reference.centroid().unwrap());
        assert!((c - r).norm() < 1e-9 * size, "centroid {c:?} vs {r:?}");
    }
    assert!(compared > 100, "only {compared} feasible cases");
}

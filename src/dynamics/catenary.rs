//! The quasi-static elastic catenary (Irvine, *Cable Structures*, 1981,
//! section 2.3): a cable of unstretched length L0, axial stiffness EA and
//! weight w per unit unstretched length hanging between the exit point A and
//! the platform's attach point B (docs/model.md, section 12).
//!
//! In the cable's vertical plane, with s the unstretched arc length from A
//! (s = 0) to B (s = L0), the force the platform exerts on the cable at B is
//! (H, V): H along the horizontal direction from A to B, V upwards. The force
//! in the cable is (H, V - w (L0 - s)), so H is the same all along and the
//! vertical components at the two ends differ by the weight w L0. With
//! a = V / H and b = (V - w L0) / H, Irvine's span equations give the
//! horizontal span and the rise of B over A:
//!
//! x = H L0 / EA + (H / w) (asinh a - asinh b)
//! z = (V L0 - w L0^2 / 2) / EA + (H / w) (sqrt(1 + a^2) - sqrt(1 + b^2)).
//!
//! Written with the divided differences of asinh and sqrt(1 + a^2)
//! (a - b = w L0 / H), they stay exact as w -> 0, where they become the
//! straight elastic cable. They are solved for (H, V) by Newton's method.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Newton stops when both span residuals are below this many metres per metre
/// of unstretched cable: 1e-12 (a few hundred times the round-off of the span
/// equations), which leaves a force error of about EA 1e-12, 1e-6 N for the
/// default cables.
pub const CATENARY_TOLERANCE: f64 = 1e-12;

/// Newton iterations before [`CatenaryError::NotConverged`]. A warm start
/// from the previous solution takes one to three; a cold start from the
/// straight cable, under ten on CoGiRo's workspace.
pub const CATENARY_MAX_ITERATIONS: u32 = 50;

/// A cable as the catenary sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CatenaryCable {
    /// Unstretched length L0 \[m\], > 0.
    pub unstretched_length: f64,
    /// Axial stiffness EA \[N\], > 0.
    pub stiffness: f64,
    /// Weight w per unit unstretched length \[N/m\], >= 0 (linear mass times |g|).
    pub weight: f64,
}

/// The end force (H, V) the platform exerts on the cable at B, in the
/// cable's vertical plane \[N\].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EndForce {
    /// H: horizontal, along the horizontal direction from A to B \[N\].
    pub horizontal: f64,
    /// V: vertical, upwards \[N\].
    pub vertical: f64,
}

/// Why the catenary was not solved.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum CatenaryError {
    /// B is (nearly) straight above or below A: the cable's vertical plane
    /// is undefined; no CoGiRo pose comes near it.
    #[error(
        "the cable is vertical (horizontal span {span:e} m): the catenary's plane is undefined"
    )]
    Vertical {
        /// Horizontal span \[m\].
        span: f64,
    },
    /// The data are not finite or out of range (L0 or EA <= 0, w < 0).
    #[error("catenary data out of range: L0 = {unstretched_length} m, EA = {stiffness} N, w = {weight} N/m, span = {span} m, rise = {rise} m")]
    BadInput {
        /// L0 \[m\].
        unstretched_length: f64,
        /// EA \[N\].
        stiffness: f64,
        /// w \[N/m\].
        weight: f64,
        /// Horizontal span \[m\].
        span: f64,
        /// Rise \[m\].
        rise: f64,
    },
    /// Newton did not reach [`CATENARY_TOLERANCE`] in
    /// [`CATENARY_MAX_ITERATIONS`] iterations.
    #[error("the catenary did not converge in {iterations} Newton iterations (span residual {residual:e} m)")]
    NotConverged {
        /// Iterations made.
        iterations: u32,
        /// Largest span residual left \[m\].
        residual: f64,
    },
}

/// sqrt(1 + a^2) without `hypot` (a libm call, the catenary's hot spot):
/// |a| = |V| / H stays far below the 1e154 where a^2 would overflow.
fn root1p(a: f64) -> f64 {
    (1.0 + a * a).sqrt()
}

/// asinh x as ln(1 + |x| + x^2 / (1 + sqrt(1 + x^2))) (std's goes through
/// `hypot`): accurate to a few ulp, |x| below 1e150.
fn asinh(x: f64) -> f64 {
    let ax = x.abs();
    (ax + ax * ax / (1.0 + root1p(ax))).ln_1p().copysign(x)
}

/// (asinh a - asinh b) / (a - b), without cancellation; `sa`, `sb` are
/// sqrt(1 + a^2), sqrt(1 + b^2).
fn asinh_slope(a: f64, b: f64, sa: f64, sb: f64) -> f64 {
    let d = a - b;
    if d == 0.0 {
        return 1.0 / sa;
    }
    // asinh a - asinh b = asinh(a sb - b sa); for a, b of one sign the
    // argument is (a^2 - b^2) / (a sb + b sa), free of cancellation.
    let arg = if a * b > 0.0 {
        d * (a + b) / (a * sb + b * sa)
    } else {
        a * sb - b * sa
    };
    asinh(arg) / d
}

/// (a / sqrt(1 + a^2) - b / sqrt(1 + b^2)) / (a - b), without cancellation.
fn ratio_slope(a: f64, b: f64, sa: f64, sb: f64) -> f64 {
    let d = a - b;
    if d == 0.0 {
        return 1.0 / (sa * sa * sa);
    }
    if a * b > 0.0 {
        (a + b) / ((a * sb + b * sa) * sa * sb)
    } else {
        (a * sb - b * sa) / (sa * sb * d)
    }
}

/// (sqrt(1 + a^2) - sqrt(1 + b^2)) / (a - b).
fn root_slope(a: f64, b: f64, sa: f64, sb: f64) -> f64 {
    (a + b) / (sa + sb)
}

/// The point of the cable at unstretched arc length `s` \[m\] from A, relative
/// to A: (horizontal, vertical) \[m\], for the end force `force` at B.
pub fn cable_point(cable: &CatenaryCable, force: &EndForce, s: f64) -> (f64, f64) {
    let CatenaryCable {
        unstretched_length: l0,
        stiffness: ea,
        weight: w,
    } = *cable;
    let h = force.horizontal;
    let v0 = force.vertical - w * l0;
    let (a, b) = ((v0 + w * s) / h, v0 / h);
    let (sa, sb) = (root1p(a), root1p(b));
    (
        h * s / ea + s * asinh_slope(a, b, sa, sb),
        (v0 * s + 0.5 * w * s * s) / ea + s * root_slope(a, b, sa, sb),
    )
}

/// Irvine's span equations: (horizontal span, rise of B over A) \[m\] of
/// `cable` under the end force `force` (H > 0), and their Jacobian
/// d(span, rise) / d(H, V) \[m/N\] (symmetric: the cable's compliance).
pub fn span_equations(cable: &CatenaryCable, force: &EndForce) -> ((f64, f64), [[f64; 2]; 2]) {
    let CatenaryCable {
        unstretched_length: l0,
        stiffness: ea,
        weight: w,
    } = *cable;
    let (h, v) = (force.horizontal, force.vertical);
    let (a, b) = (v / h, (v - w * l0) / h);
    let (sa, sb) = (root1p(a), root1p(b));
    let asinh = asinh_slope(a, b, sa, sb);
    let ratio = ratio_slope(a, b, sa, sb);
    let x = h * l0 / ea + l0 * asinh;
    let z = (v * l0 - 0.5 * w * l0 * l0) / ea + l0 * root_slope(a, b, sa, sb);
    // With 1 / w = L0 / (H (a - b)):
    // dx/dH = L0/EA + (asinh a - asinh b)/w - (a/sa - b/sb)/w,
    // dx/dV = dz/dH = (1/sa - 1/sb)/w, dz/dV = L0/EA + (a/sa - b/sb)/w.
    let cross = -(l0 / h) * (a + b) / ((sa + sb) * sa * sb);
    let jacobian = [
        [l0 / ea + (l0 / h) * (asinh - ratio), cross],
        [cross, l0 / ea + (l0 / h) * ratio],
    ];
    ((x, z), jacobian)
}

/// The solved catenary.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CatenarySolution {
    /// (H, V) at B.
    pub force: EndForce,
    /// d(span, rise) / d(H, V) at `force` \[m/N\] ([`span_equations`]; the
    /// straight cable's, along and across the chord, with w = 0).
    pub compliance: [[f64; 2]; 2],
    /// Newton iterations it took (0 for the closed form at w = 0).
    pub iterations: u32,
    /// With w = 0 only: the chord is not longer than L0, so the cable is slack
    /// and `force` is the straight cable's EA (l - L0) / L0 <= 0 along the
    /// chord, which the caller clamps (with a damping term, as the elastic
    /// model does). Always false with w > 0: a hanging cable carries its
    /// weight whatever its length, H > 0.
    pub slack: bool,
}

/// What a solved catenary leaves for the next solve of the same cable: its
/// end force, the span, rise and unstretched length it was solved for, and
/// the compliance there, from which [`CatenaryWarmStart::predict`] moves the
/// force to a nearby configuration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CatenaryWarmStart {
    /// (H, V) of the solution \[N\].
    pub force: EndForce,
    /// Horizontal span \[m\].
    pub span: f64,
    /// Rise of B over A \[m\].
    pub rise: f64,
    /// L0 \[m\].
    pub unstretched_length: f64,
    /// d(span, rise) / d(H, V) at `force` \[m/N\].
    pub compliance: [[f64; 2]; 2],
}

impl CatenaryWarmStart {
    /// The warm start a solution of `cable` at `span`, `rise` leaves.
    pub fn new(cable: &CatenaryCable, span: f64, rise: f64, solution: &CatenarySolution) -> Self {
        Self {
            force: solution.force,
            span,
            rise,
            unstretched_length: cable.unstretched_length,
            compliance: solution.compliance,
        }
    }

    /// The first-order prediction of the end force of `cable` at `span`,
    /// `rise` \[N\]: the change of the span equations' right-hand side,
    /// less the span and rise the change of L0 makes at the stored force
    /// (d/dL0 at fixed (H, V): H / EA + 1 / sqrt(1 + b^2) and
    /// (V - w L0) / EA + b / sqrt(1 + b^2), b = (V - w L0) / H), solved with
    /// the stored compliance. The stored force when the prediction would
    /// not keep H > 0 or is not finite (or with w = 0, the closed form's).
    pub fn predict(&self, cable: &CatenaryCable, span: f64, rise: f64) -> EndForce {
        let CatenaryCable {
            unstretched_length: l0,
            stiffness: ea,
            weight: w,
        } = *cable;
        let EndForce {
            horizontal: h,
            vertical: v,
        } = self.force;
        let c = &self.compliance;
        let det = c[0][0] * c[1][1] - c[0][1] * c[1][0];
        let dl = l0 - self.unstretched_length;
        let va = v - w * self.unstretched_length;
        let b = va / h;
        let sb = root1p(b);
        let dx = span - self.span - (h / ea + 1.0 / sb) * dl;
        let dz = rise - self.rise - (va / ea + b / sb) * dl;
        let dh = (c[1][1] * dx - c[0][1] * dz) / det;
        let dv = (c[0][0] * dz - c[1][0] * dx) / det;
        let predicted = EndForce {
            horizontal: h + dh,
            vertical: v + dv,
        };
        if predicted.horizontal > 0.0
            && predicted.horizontal.is_finite()
            && predicted.vertical.is_finite()
        {
            predicted
        } else {
            self.force
        }
    }
}

/// Solves the span equations for the end force (H, V) at B: `span` \[m\] the
/// horizontal distance from A to B (> 0), `rise` \[m\] the height of B over A,
/// `guess` the previous solution (a warm start) or `None` (the straight
/// cable, plus half the weight at B).
///
/// With w = 0 the answer is the straight elastic cable's, in closed form.
/// With w > 0 Newton's method, its steps halved while they would make H <= 0,
/// until both residuals are below [`CATENARY_TOLERANCE`] x max(L0, 1 m).
pub fn solve_catenary(
    cable: &CatenaryCable,
    span: f64,
    rise: f64,
    guess: Option<EndForce>,
) -> Result<CatenarySolution, CatenaryError> {
    let CatenaryCable {
        unstretched_length: l0,
        stiffness: ea,
        weight: w,
    } = *cable;
    let bad = || CatenaryError::BadInput {
        unstretched_length: l0,
        stiffness: ea,
        weight: w,
        span,
        rise,
    };
    if !(l0 > 0.0 && l0.is_finite() && ea > 0.0 && ea.is_finite() && w >= 0.0 && w.is_finite())
        || !(span.is_finite() && rise.is_finite() && span >= 0.0)
    {
        return Err(bad());
    }
    let chord = (span * span + rise * rise).sqrt();
    if span <= 1e-9 * chord.max(l0) {
        return Err(CatenaryError::Vertical { span });
    }
    // The straight elastic cable: tension EA (l - L0) / L0 along the chord.
    let straight = ea * (chord - l0) / l0;
    if w == 0.0 {
        return Ok(CatenarySolution {
            force: EndForce {
                horizontal: straight * span / chord,
                vertical: straight * rise / chord,
            },
            compliance: [[0.0; 2]; 2],
            iterations: 0,
            slack: chord <= l0,
        });
    }
    let mut force = match guess {
        Some(g) if g.horizontal > 0.0 && g.horizontal.is_finite() && g.vertical.is_finite() => g,
        _ => {
            // A taut straight cable with half its weight at B; a slack chord
            // starts from a sag of a tenth of the span (H ~ w span^2 / (8 sag)).
            let t = straight.max(1.25 * w * span * span / chord);
            EndForce {
                horizontal: t * span / chord,
                vertical: t * rise / chord + 0.5 * w * l0,
            }
        }
    };
    let tolerance = CATENARY_TOLERANCE * l0.max(1.0);
    let mut residual = f64::INFINITY;
    for iteration in 0..=CATENARY_MAX_ITERATIONS {
        let ((x, z), j) = span_equations(cable, &force);
        let (fx, fz) = (x - span, z - rise);
        residual = fx.abs().max(fz.abs());
        if !residual.is_finite() {
            break;
        }
        if residual <= tolerance {
            return Ok(CatenarySolution {
                force,
                compliance: j,
                iterations: iteration,
                slack: false,
            });
        }
        if iteration == CATENARY_MAX_ITERATIONS {
            break;
        }
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        let dh = -(j[1][1] * fx - j[0][1] * fz) / det;
        let dv = -(j[0][0] * fz - j[1][0] * fx) / det;
        // H stays positive: a step that would cross zero goes a tenth of the
        // way to it instead (the span equations grow without bound as H -> 0).
        let scale = if force.horizontal + dh > 0.0 {
            1.0
        } else {
            0.9 * force.horizontal / -dh
        };
        force.horizontal += scale * dh;
        force.vertical += scale * dv;
    }
    Err(CatenaryError::NotConverged {
        iterations: CATENARY_MAX_ITERATIONS,
        residual,
    })
}

/// The vertical distance \[m\] from the chord down to the cable at mid-span
/// (horizontal distance span / 2 from A), for the solved end force `force`.
/// Positive when the cable hangs below its chord; about w l^2 / (8 T) for a
/// taut cable of chord l and tension T.
pub fn mid_span_sag(cable: &CatenaryCable, force: &EndForce, span: f64, rise: f64) -> f64 {
    // x(s) grows with s (dx/ds = H (1/EA + 1/|T(s)|) > 0): Newton from the
    // chord's fraction, kept inside [0, L0] by bisection.
    let l0 = cable.unstretched_length;
    let target = 0.5 * span;
    let (mut lo, mut hi) = (0.0, l0);
    let mut s = 0.5 * l0;
    for _ in 0..60 {
        let (x, _) = cable_point(cable, force, s);
        let f = x - target;
        if f.abs() <= 1e-14 * span.max(1.0) {
            break;
        }
        if f > 0.0 {
            hi = s;
        } else {
            lo = s;
        }
        let tz = force.vertical - cable.weight * (l0 - s);
        let slope = force.horizontal * (1.0 / cable.stiffness + 1.0 / force.horizontal.hypot(tz));
        let next = s - f / slope;
        s = if next > lo && next < hi {
            next
        } else {
            0.5 * (lo + hi)
        };
    }
    let (_, z) = cable_point(cable, force, s);
    0.5 * rise - z
}

/// A cable solved in 3-D.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Catenary3d {
    /// The solution in the cable's plane.
    pub solution: CatenarySolution,
    /// Force the cable exerts on the platform at B, in R_b \[N\]:
    /// -(H e_h + V e_up).
    pub force_on_platform: Vector3<f64>,
    /// Tension at B, |(H, V)| \[N\] (signed along the chord when slack with w = 0).
    pub tension_at_platform: f64,
    /// Tension at A, |(H, V - w L0)| \[N\]: what the winch feels.
    pub tension_at_exit: f64,
    /// Unit vector along the cable at B, pointing from the cable towards A
    /// (the direction of `force_on_platform`).
    pub direction_at_platform: Vector3<f64>,
    /// Unit vector along the cable at A, pointing towards B.
    pub direction_at_exit: Vector3<f64>,
    /// The cable as solved.
    pub cable: CatenaryCable,
    /// Horizontal span from A to B \[m\].
    pub span: f64,
    /// Rise of B over A \[m\].
    pub rise: f64,
    /// True when the cable's lowest point lies strictly between its ends
    /// (V - w L0 < 0 < V): it hangs below both of them, a slack cable as a
    /// cable-robot operator sees one; or, with w = 0, the chord is not longer
    /// than L0.
    pub slack: bool,
}

impl Catenary3d {
    /// [`mid_span_sag`] \[m\] (0 for w = 0): a search along the cable, out
    /// of the solve, which the forces do not need.
    pub fn sag(&self) -> f64 {
        if self.cable.weight == 0.0 {
            0.0
        } else {
            mid_span_sag(&self.cable, &self.solution.force, self.span, self.rise)
        }
    }
}

/// The catenary from the exit point `exit` (A) to the attach point `attach`
/// (B), both in R_b \[m\], with gravity `gravity` \[m/s^2\] and linear mass
/// `linear_mass` \[kg/m\]; `warm` the last solution of this cable, whose
/// prediction ([`CatenaryWarmStart::predict`]) starts the solve (`None`:
/// [`solve_catenary`]'s cold start).
pub fn catenary_3d(
    exit: &Vector3<f64>,
    attach: &Vector3<f64>,
    gravity: &Vector3<f64>,
    unstretched_length: f64,
    stiffness: f64,
    linear_mass: f64,
    warm: Option<&CatenaryWarmStart>,
) -> Result<Catenary3d, CatenaryError> {
    let g = gravity.norm();
    let up = if g > 0.0 { -gravity / g } else { Vector3::z() };
    let chord = attach - exit;
    let rise = chord.dot(&up);
    let horizontal = chord - rise * up;
    let span = horizontal.norm();
    let cable = CatenaryCable {
        unstretched_length,
        stiffness,
        weight: linear_mass * g,
    };
    let guess = warm.map(|w| w.predict(&cable, span, rise));
    let solution = solve_catenary(&cable, span, rise, guess)?;
    let e_h = horizontal / span;
    let EndForce {
        horizontal: h,
        vertical: v,
    } = solution.force;
    let va = v - cable.weight * unstretched_length;
    let at_b = (h * h + v * v).sqrt();
    let (tension_at_platform, direction_at_platform, tension_at_exit, direction_at_exit) =
        if cable.weight == 0.0 {
            // The straight cable, tension signed (negative when slack).
            let straight = solution.force.horizontal * chord.norm() / span;
            let u = chord / chord.norm();
            (straight, -u, straight, u)
        } else {
            let a = (h * h + va * va).sqrt();
            (at_b, -(h * e_h + v * up) / at_b, a, (h * e_h + va * up) / a)
        };
    Ok(Catenary3d {
        solution,
        force_on_platform: -(h * e_h + v * up),
        tension_at_platform,
        tension_at_exit,
        direction_at_platform,
        direction_at_exit,
        cable,
        span,
        rise,
        slack: solution.slack || (cable.weight > 0.0 && va < 0.0 && v > 0.0),
    })
}

#[cfg(test)]
mod tests;

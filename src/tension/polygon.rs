//! The feasible polygon {lambda : t_min <= t_p + N lambda <= t_max} in the
//! plane of the null-space coordinates, and its area centroid.

use nalgebra::Vector2;

use super::{NullSpaceBasis, DEGENERATE_AREA, POLYGON_CAPACITY, REDUNDANCY};
use crate::preset::{CableVector, TensionLimits, CABLES};

/// A convex polygon in the lambda plane with at most [`POLYGON_CAPACITY`]
/// vertices in counter-clockwise order, stored without heap allocation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeasiblePolygon {
    vertices: [Vector2<f64>; POLYGON_CAPACITY],
    len: usize,
}

impl FeasiblePolygon {
    /// No vertex.
    pub(super) const EMPTY: Self = Self {
        vertices: [Vector2::new(0.0, 0.0); POLYGON_CAPACITY],
        len: 0,
    };

    /// The axis-aligned box \[lo_x, hi_x\] x \[lo_y, hi_y\] (empty if lo > hi).
    pub fn from_box(lo: Vector2<f64>, hi: Vector2<f64>) -> Self {
        let mut polygon = Self::EMPTY;
        polygon.set_box(lo, hi);
        polygon
    }

    /// Makes `self` the box of [`Self::from_box`] (in place: no new array).
    fn set_box(&mut self, lo: Vector2<f64>, hi: Vector2<f64>) {
        if lo.x.is_nan()
            || lo.y.is_nan()
            || hi.x.is_nan()
            || hi.y.is_nan()
            || lo.x > hi.x
            || lo.y > hi.y
        {
            self.len = 0;
            return;
        }
        self.vertices[0] = Vector2::new(lo.x, lo.y);
        self.vertices[1] = Vector2::new(hi.x, lo.y);
        self.vertices[2] = Vector2::new(hi.x, hi.y);
        self.vertices[3] = Vector2::new(lo.x, hi.y);
        self.len = 4;
    }

    /// The vertices, counter-clockwise (consecutive duplicates possible).
    pub fn vertices(&self) -> &[Vector2<f64>] {
        &self.vertices[..self.len]
    }

    /// True when nothing is left.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Keeps the part where a . lambda <= c (Sutherland-Hodgman step).
    pub fn clip(&mut self, a: &Vector2<f64>, c: f64) {
        let input = *self;
        input.clip_into(a, c, self);
    }

    /// Whether some vertex violates a . lambda <= upper, and whether some
    /// violates -a . lambda <= lower: exactly when [`Self::clip_into`] by
    /// (a, upper), resp. (-a, lower), would change the polygon (it tests
    /// a . v - c <= 0, which is a . v <= c, and (-a) . v = -(a . v) exactly).
    // `!(d <= c)` on purpose: a NaN must count as a cut, as in `clip_into`.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    fn crosses(&self, a: &Vector2<f64>, upper: f64, lower: f64) -> (bool, bool) {
        let (mut above, mut below) = (false, false);
        for v in self.vertices() {
            let d = a.dot(v);
            above |= !(d <= upper);
            below |= !(-d <= lower);
        }
        (above, below)
    }

    /// Writes into `out` the part of `self` where a . lambda <= c.
    fn clip_into(&self, a: &Vector2<f64>, c: f64, out: &mut Self) {
        let n = self.len;
        // The count lives in a local (not in `out`) so that it stays in a register.
        let mut len = 0;
        let mut push = |v: Vector2<f64>| {
            // Exact arithmetic never exceeds 4 + 16 vertices; rounding on
            // nearly collinear vertices could, so extra ones are dropped.
            if len < POLYGON_CAPACITY {
                out.vertices[len] = v;
                len += 1;
            }
        };
        if n > 0 {
            let mut prev = self.vertices[n - 1];
            let mut d_prev = a.dot(&prev) - c;
            for &cur in &self.vertices[..n] {
                let d_cur = a.dot(&cur) - c;
                if d_cur <= 0.0 {
                    if d_prev > 0.0 {
                        push(prev + (cur - prev) * (d_prev / (d_prev - d_cur)));
                    }
                    push(cur);
                } else if d_prev <= 0.0 {
                    push(prev + (cur - prev) * (d_prev / (d_prev - d_cur)));
                }
                prev = cur;
                d_prev = d_cur;
            }
        }
        out.len = len;
    }

    /// Signed area (positive for counter-clockwise vertices), shoelace formula.
    pub fn area(&self) -> f64 {
        self.moments().0
    }

    /// Area and area-weighted centroid sum about the first vertex.
    fn moments(&self) -> (f64, Vector2<f64>) {
        let v = self.vertices();
        if v.len() < 3 {
            return (0.0, Vector2::zeros());
        }
        let origin = v[0];
        let mut area2 = 0.0;
        let mut first = Vector2::zeros();
        for k in 1..v.len() - 1 {
            let p = v[k] - origin;
            let q = v[k + 1] - origin;
            let cross = p.x * q.y - p.y * q.x;
            area2 += cross;
            first += (p + q) * cross;
        }
        (0.5 * area2, first)
    }

    /// Area centroid; for a degenerate polygon (area below [`DEGENERATE_AREA`]
    /// times the squared diameter) the midpoint of the two farthest vertices.
    /// `None` when empty.
    pub fn centroid(&self) -> Option<Vector2<f64>> {
        let v = self.vertices();
        if v.is_empty() {
            return None;
        }
        let (area, first) = self.moments();
        // Diameter estimate from the bounding box of the vertices.
        let (mut lo, mut hi) = (v[0], v[0]);
        for p in v {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        let diameter2 = (hi - lo).norm_squared();
        if area.abs() > DEGENERATE_AREA * diameter2 && area.abs() > 0.0 {
            // sum (p + q) cross / 6 / area, with cross summed as 2 * area.
            return Some(v[0] + first / (6.0 * area));
        }
        let mut best = (v[0], v[0], -1.0);
        for (i, p) in v.iter().enumerate() {
            for q in &v[i..] {
                let d = (q - p).norm_squared();
                if d > best.2 {
                    best = (*p, *q, d);
                }
            }
        }
        Some((best.0 + best.1) * 0.5)
    }
}

/// The feasible polygon {lambda : t_min <= t_p + N lambda <= t_max}, each
/// bound relaxed by `tolerance` \[N\]. Empty when infeasible. `N` must have
/// full column rank (else the result is empty).
pub fn feasible_polygon(
    particular: &CableVector,
    null_basis: &NullSpaceBasis,
    limits: &TensionLimits,
    tolerance: f64,
) -> FeasiblePolygon {
    let mut buffers = [FeasiblePolygon::EMPTY; 2];
    *clip_feasible_polygon(particular, null_basis, limits, tolerance, &mut buffers)
}

/// [`feasible_polygon`] built in `buffers` (a double buffer for the clips),
/// returned by reference: the caller reads it where it is, without a copy.
pub(super) fn clip_feasible_polygon<'a>(
    particular: &CableVector,
    null_basis: &NullSpaceBasis,
    limits: &TensionLimits,
    tolerance: f64,
    buffers: &'a mut [FeasiblePolygon; 2],
) -> &'a FeasiblePolygon {
    let [first, second] = buffers;
    let gram = null_basis.transpose() * null_basis;
    let Some(gram_inv) = gram.try_inverse() else {
        first.len = 0;
        return first;
    };
    let pinv = gram_inv * null_basis.transpose(); // 2 x 8, P N = I
    let (mut lo, mut hi) = (Vector2::zeros(), Vector2::zeros());
    for i in 0..CABLES {
        let below = limits.min - tolerance - particular[i];
        let above = limits.max + tolerance - particular[i];
        for k in 0..REDUNDANCY {
            let a = pinv[(k, i)] * below;
            let b = pinv[(k, i)] * above;
            lo[k] += a.min(b);
            hi[k] += a.max(b);
        }
    }
    // Enlarge a little so that rounding in the box never cuts the polygon.
    let pad = (hi - lo) * 1e-3 + Vector2::repeat(f64::MIN_POSITIVE);
    first.set_box(lo - pad, hi + pad);
    // Double buffer: clip `polygon` into `scratch`, then swap the references.
    let (mut polygon, mut scratch) = (first, second);
    for i in 0..CABLES {
        let n = Vector2::new(null_basis[(i, 0)], null_basis[(i, 1)]);
        // Cable i: n . lambda <= t_max - t_p,i and -n . lambda <= t_p,i - t_min
        // (relaxed). Most cables cut nothing, and a clip that cuts nothing
        // returns its input unchanged: test first, clip only when needed.
        let upper = limits.max + tolerance - particular[i];
        let lower = particular[i] - limits.min + tolerance;
        let (cuts_upper, cuts_lower) = polygon.crosses(&n, upper, lower);
        if cuts_upper {
            polygon.clip_into(&n, upper, scratch);
            std::mem::swap(&mut polygon, &mut scratch);
        }
        if cuts_lower {
            polygon.clip_into(&(-n), lower, scratch);
            std::mem::swap(&mut polygon, &mut scratch);
        }
        if polygon.is_empty() {
            break;
        }
    }
    polygon
}

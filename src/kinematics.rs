//! Kinematics of the platform and its cables, eqs. (1)-(9).
//!
//! The pose is x = \[x y z phi theta psi\] \[m, rad\] with the rotation
//! R = Rot(x, phi) Rot(y, theta) Rot(z, psi) of eq. (1). Its time derivative
//! x_dot holds Euler-angle rates, which are not the angular velocity: the
//! angular velocity in the base frame is omega = T(phi, theta) [phi_dot
//! theta_dot psi_dot] (see [`EulerTrig::rate_matrix`]). The Jacobian therefore maps
//! x_dot, not the twist, to cable speeds: L_dot = J x_dot.

use nalgebra::{ArrayStorage, Matrix3, SMatrix, Vector3, Vector6};

use crate::preset::{CableVector, Geometry, CABLES};

/// Sines and cosines of the Euler angles \[phi theta psi\], computed once per
/// pose: every matrix below is built from them (instead of ten `sin_cos`/`cos`
/// calls per plant right-hand side).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EulerTrig {
    /// sin(phi).
    pub sf: f64,
    /// cos(phi).
    pub cf: f64,
    /// sin(theta).
    pub st: f64,
    /// cos(theta).
    pub ct: f64,
    /// sin(psi).
    pub sp: f64,
    /// cos(psi).
    pub cp: f64,
}

impl EulerTrig {
    /// Sines and cosines of `angles` = \[phi theta psi\] \[rad\].
    pub fn new(angles: &Vector3<f64>) -> Self {
        let (sf, cf) = angles[0].sin_cos();
        let (st, ct) = angles[1].sin_cos();
        let (sp, cp) = angles[2].sin_cos();
        Self {
            sf,
            cf,
            st,
            ct,
            sp,
            cp,
        }
    }

    /// R_b^p = Rot(x, phi) Rot(y, theta) Rot(z, psi), eq. (1)-(2).
    pub fn rotation(&self) -> Matrix3<f64> {
        let Self {
            sf,
            cf,
            st,
            ct,
            sp,
            cp,
        } = *self;
        Matrix3::new(
            ct * cp,
            -ct * sp,
            st,
            cf * sp + sf * st * cp,
            cf * cp - sf * st * sp,
            -sf * ct,
            sf * sp - cf * st * cp,
            sf * cp + cf * st * sp,
            cf * ct,
        )
    }

    /// T(phi, theta) with omega = T \[phi_dot theta_dot psi_dot\], omega in the base frame.
    ///
    /// Columns: e_x, Rot(x, phi) e_y, Rot(x, phi) Rot(y, theta) e_z. Singular when
    /// cos(theta) = 0 (gimbal lock), far outside CoGiRo's workspace.
    pub fn rate_matrix(&self) -> Matrix3<f64> {
        let Self { sf, cf, st, ct, .. } = *self;
        Matrix3::new(1.0, 0.0, st, 0.0, cf, -sf * ct, 0.0, sf, cf * ct)
    }

    /// omega = T(phi, theta) \[phi_dot theta_dot psi_dot\] \[rad/s\], the terms
    /// of the product with [`EulerTrig::rate_matrix`] without its zeros and ones.
    pub fn angular_velocity(&self, rates: &Vector3<f64>) -> Vector3<f64> {
        let Self { sf, cf, st, ct, .. } = *self;
        let (df, dt, dp) = (rates[0], rates[1], rates[2]);
        // Entries and summation order as in the matrix product.
        Vector3::new(
            df + st * dp,
            cf * dt + (-sf * ct) * dp,
            sf * dt + (cf * ct) * dp,
        )
    }

    /// T(phi, theta)^T v: maps a moment about the platform origin \[N m\] to
    /// its Euler-rate coordinates (and the cable's lever x unit vector to the
    /// Jacobian's angular part), like [`EulerTrig::angular_velocity`] without
    /// T's zeros and ones.
    pub fn rate_transpose_times(&self, v: &Vector3<f64>) -> Vector3<f64> {
        Vector3::from(self.rate_transpose_components(v[0], v[1], v[2]))
    }

    /// [`EulerTrig::rate_transpose_times`] of (x, y, z) given by components,
    /// for loops that hold each coordinate of the eight cables in an array.
    #[inline(always)]
    pub fn rate_transpose_components(&self, x: f64, y: f64, z: f64) -> [f64; 3] {
        let Self { sf, cf, st, ct, .. } = *self;
        [x, cf * y + sf * z, st * x + (-sf * ct) * y + (cf * ct) * z]
    }

    /// T_dot(phi, theta) \[phi_dot theta_dot psi_dot\]: the part of the angular
    /// acceleration alpha = T phi_ddot + T_dot phi_dot that the rates alone give.
    pub fn rate_bias(&self, rates: &Vector3<f64>) -> Vector3<f64> {
        let Self { sf, cf, st, ct, .. } = *self;
        let (df, dt, dp) = (rates[0], rates[1], rates[2]);
        // d/dt of the second and third columns of T, times theta_dot and psi_dot.
        let col2 = Vector3::new(0.0, -sf * df, cf * df);
        let col3 = Vector3::new(
            ct * dt,
            -cf * ct * df + sf * st * dt,
            -sf * ct * df - cf * st * dt,
        );
        col2 * dt + col3 * dp
    }
}

/// Rotation matrix R_b^p of eq. (1)-(2) from the Euler angles \[phi theta psi\] \[rad\].
pub fn rotation(angles: &Vector3<f64>) -> Matrix3<f64> {
    EulerTrig::new(angles).rotation()
}

/// Distance of the orientation from the Euler-angle singularity: |cos(theta)|.
pub fn orientation_margin(pose: &Vector6<f64>) -> f64 {
    pose[4].cos().abs()
}

/// Splits a 6-vector into its translational and rotational halves.
pub fn split(v: &Vector6<f64>) -> (Vector3<f64>, Vector3<f64>) {
    (
        v.fixed_rows::<3>(0).into_owned(),
        v.fixed_rows::<3>(3).into_owned(),
    )
}

/// A 3-vector per cable, stored by coordinate: `coords[j][i]` is
/// coordinate j of cable i. Loops over the cables then read contiguous
/// memory and vectorise (four cables per AVX2 instruction), where an array
/// of `Vector3` interleaves the coordinates and stays scalar.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CableVectors {
    /// x, y and z of the eight cables.
    pub coords: [[f64; CABLES]; 3],
}

impl CableVectors {
    /// The vector of cable `i`.
    pub fn get(&self, i: usize) -> Vector3<f64> {
        Vector3::new(self.coords[0][i], self.coords[1][i], self.coords[2][i])
    }
}

impl From<&[Vector3<f64>; CABLES]> for CableVectors {
    fn from(vectors: &[Vector3<f64>; CABLES]) -> Self {
        Self {
            coords: std::array::from_fn(|j| std::array::from_fn(|i| vectors[i][j])),
        }
    }
}

/// What a [`Geometry`] alone determines for the per-pose computations: its
/// exit points A_i and platform points B_i by coordinate, and its frame box.
/// Derived once, so that the plant and the controller, which build
/// [`CableState`]s and test the workspace for one geometry at every step,
/// do not convert it again each time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PreparedGeometry {
    /// Exit points A_i in R_b \[m\].
    pub base: CableVectors,
    /// Attach points B_i in R_p \[m\].
    pub platform: CableVectors,
    /// The frame box of the exit points, for the workspace test.
    pub frame: FrameBounds,
}

impl From<&Geometry> for PreparedGeometry {
    fn from(geometry: &Geometry) -> Self {
        Self {
            base: CableVectors::from(&geometry.base_points),
            platform: CableVectors::from(&geometry.platform_points),
            frame: FrameBounds::new(geometry),
        }
    }
}

/// One value per cable from `f(i)`.
#[inline(always)]
fn per_cable(mut f: impl FnMut(usize) -> f64) -> [f64; CABLES] {
    // A plain loop, not `array::from_fn`: inlined wherever this is (from_fn
    // was left out of line in the cable state's computation).
    let mut values = [0.0; CABLES];
    for (i, v) in values.iter_mut().enumerate() {
        *v = f(i);
    }
    values
}

/// Everything the cables look like at one pose. The default is all zeros,
/// the cables of no pose: a buffer for a routine that writes a state in
/// place (`robot::forward_kinematics_into`).
#[derive(Clone, Debug, Default)]
pub struct CableState {
    /// Sines and cosines of the Euler angles.
    pub trig: EulerTrig,
    /// R_b^p, eq. (2).
    pub rotation: Matrix3<f64>,
    /// T with omega = T phi_dot.
    pub euler_rate: Matrix3<f64>,
    /// R b_i: platform attach points relative to the platform origin, in R_b \[m\].
    pub lever_arms: CableVectors,
    /// Cable lengths l_i, eq. (7) \[m\].
    pub lengths: CableVector,
    /// 1 / l_i \[1/m\]: the unit vectors and J_dot x_dot multiply by it (one
    /// division per cable instead of four).
    pub inverse_lengths: CableVector,
    /// Jacobian J (8 x 6) with L_dot = J x_dot, eq. (8); its first three
    /// columns are the unit vectors u_i / l_i (see [`CableState::unit_vector`]).
    pub jacobian: SMatrix<f64, CABLES, 6>,
}

/// The angular motion at one pose and rate \[rad/s, rad/s^2\], computed once
/// per right-hand side: J_dot x_dot and the Newton-Euler terms both use it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AngularRates {
    /// omega = T phi_dot in R_b \[rad/s\].
    pub omega: Vector3<f64>,
    /// T_dot phi_dot \[rad/s^2\]: the angular acceleration at phi_ddot = 0.
    pub alpha_bias: Vector3<f64>,
}

impl CableState {
    /// Cable vectors, lengths and Jacobian at `pose` \[m, rad\].
    ///
    /// Computed coordinate by coordinate over the eight cables (so that it
    /// vectorises), each value with the terms and summation order of the
    /// `Vector3` operations it replaces: R b as nalgebra's product
    /// (R_j0 b_x + R_j1 b_y) + R_j2 b_z, |c| as sqrt((x^2 + y^2) + z^2).
    pub fn new(geometry: &Geometry, pose: &Vector6<f64>) -> Self {
        Self::from_prepared(&PreparedGeometry::from(geometry), pose)
    }

    /// [`CableState::new`] with the geometry already prepared.
    pub fn from_prepared(geometry: &PreparedGeometry, pose: &Vector6<f64>) -> Self {
        Self::compute(geometry, pose)
    }

    /// Makes `self` [`CableState::from_prepared`]`(geometry, pose)`, written
    /// in place (an assignment of the returned state copies its ~900 bytes).
    pub fn prepare_into(&mut self, geometry: &PreparedGeometry, pose: &Vector6<f64>) {
        *self = Self::compute(geometry, pose);
    }

    /// The body of [`CableState::from_prepared`], inlined into both callers.
    #[inline(always)]
    fn compute(geometry: &PreparedGeometry, pose: &Vector6<f64>) -> Self {
        let position = [pose[0], pose[1], pose[2]];
        let trig = EulerTrig::new(&Vector3::new(pose[3], pose[4], pose[5]));
        let rotation = trig.rotation();
        let r = &rotation;
        let [bx, by, bz] = &geometry.platform.coords;
        let row =
            |j: usize| per_cable(|i| r[(j, 0)] * bx[i] + r[(j, 1)] * by[i] + r[(j, 2)] * bz[i]);
        let lever_arms = CableVectors {
            coords: [row(0), row(1), row(2)],
        };
        let [lx, ly, lz] = &lever_arms.coords;
        // eq. (6): from the exit point A_i to the platform point B_i, (p + R b_i) - A_i.
        let [ax, ay, az] = &geometry.base.coords;
        let cx = per_cable(|i| (position[0] + lx[i]) - ax[i]);
        let cy = per_cable(|i| (position[1] + ly[i]) - ay[i]);
        let cz = per_cable(|i| (position[2] + lz[i]) - az[i]);
        let lengths = per_cable(|i| (cx[i] * cx[i] + cy[i] * cy[i] + cz[i] * cz[i]).sqrt());
        let inverse_lengths = per_cable(|i| 1.0 / lengths[i]);
        let ux = per_cable(|i| cx[i] * inverse_lengths[i]);
        let uy = per_cable(|i| cy[i] * inverse_lengths[i]);
        let uz = per_cable(|i| cz[i] * inverse_lengths[i]);
        // L_dot_i = u . p_dot + (R b_i x u) . omega, omega = T phi_dot: the
        // angular part is T^T (R b_i x u) (`EulerTrig::rate_transpose_times`).
        let mx = per_cable(|i| ly[i] * uz[i] - lz[i] * uy[i]);
        let my = per_cable(|i| lz[i] * ux[i] - lx[i] * uz[i]);
        let mz = per_cable(|i| lx[i] * uy[i] - ly[i] * ux[i]);
        // T^T's first row is (1, 0, 0): the x component is mx itself.
        let angular = |i: usize| trig.rate_transpose_components(mx[i], my[i], mz[i]);
        let angular_y = per_cable(|i| angular(i)[1]);
        let angular_z = per_cable(|i| angular(i)[2]);
        // Column-major: the columns are the per-cable arrays as they are.
        let jacobian = SMatrix::from_data(ArrayStorage([ux, uy, uz, mx, angular_y, angular_z]));
        Self {
            trig,
            rotation,
            euler_rate: trig.rate_matrix(),
            lever_arms,
            lengths: CableVector::from(lengths),
            inverse_lengths: CableVector::from(inverse_lengths),
            jacobian,
        }
    }

    /// The unit vector u_i / l_i of cable `i`, from the exit point A_i to the
    /// platform point B_i.
    pub fn unit_vector(&self, i: usize) -> Vector3<f64> {
        Vector3::new(
            self.jacobian[(i, 0)],
            self.jacobian[(i, 1)],
            self.jacobian[(i, 2)],
        )
    }

    /// Angular velocity omega in R_b \[rad/s\] from the pose rates x_dot.
    pub fn angular_velocity(&self, velocity: &Vector6<f64>) -> Vector3<f64> {
        self.trig
            .angular_velocity(&velocity.fixed_rows::<3>(3).into_owned())
    }

    /// omega and T_dot phi_dot from the pose rates x_dot.
    pub fn angular_rates(&self, velocity: &Vector6<f64>) -> AngularRates {
        let rates = velocity.fixed_rows::<3>(3).into_owned();
        AngularRates {
            omega: self.trig.angular_velocity(&rates),
            alpha_bias: self.trig.rate_bias(&rates),
        }
    }

    /// Cable speeds L_dot = J x_dot \[m/s\].
    pub fn cable_speeds(&self, velocity: &Vector6<f64>) -> CableVector {
        self.jacobian * velocity
    }

    /// J_dot x_dot of eq. (9) \[m/s^2\]: the cable accelerations at x_ddot = 0.
    pub fn jacobian_rate_times_velocity(&self, velocity: &Vector6<f64>) -> CableVector {
        self.jacobian_rate_times_velocity_with(velocity, &self.angular_rates(velocity))
    }

    /// [`CableState::jacobian_rate_times_velocity`] with `rates` =
    /// [`CableState::angular_rates`] of `velocity` already at hand.
    ///
    /// Per cable, with r = R b_i and u the unit vector, the point velocity
    /// v_B = p_dot + omega x r and d/dt(u) . v_B = (|v_B|^2 - (u . v_B)^2) / l,
    /// plus u . (alpha_bias x r + omega x (omega x r)); written out by
    /// coordinate over the eight cables so that it vectorises, with the
    /// terms and order of nalgebra's `cross`, `dot` ((a + b) + c) and
    /// `norm_squared`.
    pub fn jacobian_rate_times_velocity_with(
        &self,
        velocity: &Vector6<f64>,
        rates: &AngularRates,
    ) -> CableVector {
        let (p_dot, o, a) = (velocity, &rates.omega, &rates.alpha_bias);
        let [rx, ry, rz] = &self.lever_arms.coords;
        let u = self.jacobian.as_slice();
        let (ux, uy, uz) = (
            &u[..CABLES],
            &u[CABLES..2 * CABLES],
            &u[2 * CABLES..3 * CABLES],
        );
        let inverse_l = &self.inverse_lengths;
        CableVector::from(per_cable(|i| {
            let omega_r = [
                o[1] * rz[i] - o[2] * ry[i],
                o[2] * rx[i] - o[0] * rz[i],
                o[0] * ry[i] - o[1] * rx[i],
            ];
            let v = [
                p_dot[0] + omega_r[0],
                p_dot[1] + omega_r[1],
                p_dot[2] + omega_r[2],
            ];
            let along = ux[i] * v[0] + uy[i] * v[1] + uz[i] * v[2];
            let transverse =
                ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) - along * along) * inverse_l[i];
            let bias = [
                (a[1] * rz[i] - a[2] * ry[i]) + (o[1] * omega_r[2] - o[2] * omega_r[1]),
                (a[2] * rx[i] - a[0] * rz[i]) + (o[2] * omega_r[0] - o[0] * omega_r[2]),
                (a[0] * ry[i] - a[1] * rx[i]) + (o[0] * omega_r[1] - o[1] * omega_r[0]),
            ];
            transverse + (ux[i] * bias[0] + uy[i] * bias[1] + uz[i] * bias[2])
        }))
    }

    /// The wrench matrix W = -J^T (6 x 8): cable tensions t give the
    /// generalised force W t on the platform.
    pub fn wrench_matrix(&self) -> SMatrix<f64, 6, CABLES> {
        -self.jacobian.transpose()
    }
}

/// The box a cable attach point must stay in \[m\], in the base frame: x and
/// y within the extent of the cable exit points A_i, z from the floor (z = 0,
/// or the lowest exit point if lower) up to the highest exit point (a
/// suspended robot cannot hold its platform outside its frame). A min/max
/// over the exit points, cheap enough to build at each test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameBounds {
    /// Smallest x, y, z \[m\].
    lower: Vector3<f64>,
    /// Largest x, y, z \[m\].
    upper: Vector3<f64>,
}

impl FrameBounds {
    /// The frame of `geometry`'s exit points.
    pub fn new(geometry: &Geometry) -> Self {
        let base = &geometry.base_points;
        let (mut lower, mut upper) = (base[0], base[0]);
        // Plain comparisons, one `minsd`/`maxsd` each (the plant builds the
        // box at every step): `inf`/`sup` (`f64::min`/`max`) also handle NaN,
        // four instructions a comparison, and no exit point is NaN here
        // (`robot::validate_shared_parameters` refuses a non-finite one).
        for p in &base[1..] {
            for j in 0..3 {
                if p[j] < lower[j] {
                    lower[j] = p[j];
                }
                if p[j] > upper[j] {
                    upper[j] = p[j];
                }
            }
        }
        lower[2] = lower[2].min(0.0);
        Self { lower, upper }
    }

    /// `Some(j)` (0..3, the position coordinate at fault) when a cable
    /// attach point B_i = p + R b_i (`position` p \[m\], `lever_arms` R b_i
    /// \[m\], as in [`CableState::lever_arms`]) is outside the frame or not
    /// finite; the first such point and coordinate, in cable order.
    pub fn attach_point_outside(
        &self,
        position: &Vector3<f64>,
        lever_arms: &CableVectors,
    ) -> Option<usize> {
        // All 24 tests at once, without an early exit, so that they
        // vectorise; the points are inside at nearly every call, and only
        // then is the first one outside looked for.
        let outside = |j: usize, i: usize| {
            let coordinate = position[j] + lever_arms.coords[j][i];
            // Negated so that NaN is outside.
            !(coordinate >= self.lower[j] && coordinate <= self.upper[j])
        };
        let any_outside = (0..3).fold(false, |any, j| {
            (0..CABLES).fold(any, |any, i| any | outside(j, i))
        });
        if !any_outside {
            return None;
        }
        (0..CABLES).find_map(|i| (0..3).find(|&j| outside(j, i)))
    }
}

/// Winch angles q = R^-1 L \[rad\], eq. (4), from cable lengths and ratios.
pub fn winch_angles(lengths: &CableVector, ratio: &CableVector) -> CableVector {
    lengths.component_div(ratio)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::preset::cogiro_geometry;

    /// Poses across the workspace and beyond, and rates, from a fixed
    /// pseudo-random sequence.
    fn poses_and_rates() -> impl Iterator<Item = (Vector6<f64>, Vector6<f64>)> {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = move |scale: f64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            scale * ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
        };
        (0..500).map(move |_| {
            let pose = Vector6::new(
                next(20.0),
                next(15.0),
                1.5 + next(5.0),
                next(1.2),
                next(1.2),
                next(6.4),
            );
            let rates = Vector6::from_fn(|_, _| next(2.0));
            (pose, rates)
        })
    }

    #[test]
    fn cable_state_is_the_vector3_formulas_to_the_bit() {
        // The per-cable Vector3 code that the by-coordinate loops replaced,
        // from the same helpers (`EulerTrig`, `angular_rates`): this pins the
        // rewriting to the bit, not the physics. The independent checks are
        // the finite differences of the cable lengths in tests/kinematics.rs.
        let g = cogiro_geometry();
        for (pose, velocity) in poses_and_rates() {
            let cables = CableState::new(&g, &pose);
            let position = Vector3::new(pose[0], pose[1], pose[2]);
            let trig = EulerTrig::new(&Vector3::new(pose[3], pose[4], pose[5]));
            let rotation = trig.rotation();
            let rates = cables.angular_rates(&velocity);
            let p_dot = velocity.fixed_rows::<3>(0).into_owned();
            let AngularRates { omega, alpha_bias } = rates;
            let jdot_xdot = cables.jacobian_rate_times_velocity_with(&velocity, &rates);
            for i in 0..CABLES {
                let r = rotation * g.platform_points[i];
                assert_eq!(cables.lever_arms.get(i), r, "{pose}");
                let cable = position + r - g.base_points[i];
                let length = cable.norm();
                assert_eq!(cables.lengths[i], length, "{pose}");
                let u = cable * (1.0 / length);
                assert_eq!(cables.unit_vector(i), u, "{pose}");
                let angular = trig.rate_transpose_times(&r.cross(&u));
                for k in 0..3 {
                    assert_eq!(cables.jacobian[(i, 3 + k)], angular[k], "{pose}");
                }
                let point_velocity = p_dot + omega.cross(&r);
                let along = u.dot(&point_velocity);
                let transverse = (point_velocity.norm_squared() - along * along) * (1.0 / length);
                let bias_acceleration = alpha_bias.cross(&r) + omega.cross(&omega.cross(&r));
                let expected = transverse + u.dot(&bias_acceleration);
                assert_eq!(jdot_xdot[i], expected, "{pose} {velocity}");
            }
        }
    }

    #[test]
    fn attach_point_outside_is_the_first_point_and_coordinate_in_cable_order() {
        // The loop with an early exit that the all-at-once test replaced.
        let g = cogiro_geometry();
        let frame = FrameBounds::new(&g);
        let reference = |position: &Vector3<f64>, levers: &CableVectors| {
            for i in 0..CABLES {
                let point = position + levers.get(i);
                for j in 0..3 {
                    if !(point[j] >= frame.lower[j] && point[j] <= frame.upper[j]) {
                        return Some(j);
                    }
                }
            }
            None
        };
        let mut seen = [0usize; 4];
        for (pose, _) in poses_and_rates() {
            let cables = CableState::new(&g, &pose);
            let position = Vector3::new(pose[0], pose[1], pose[2]);
            let expected = reference(&position, &cables.lever_arms);
            assert_eq!(
                frame.attach_point_outside(&position, &cables.lever_arms),
                expected
            );
            let array: [Vector3<f64>; CABLES] = std::array::from_fn(|i| cables.lever_arms.get(i));
            assert_eq!(
                frame.attach_point_outside(&position, &CableVectors::from(&array)),
                expected
            );
            seen[expected.map_or(3, |j| j)] += 1;
        }
        // Every answer occurs.
        assert!(seen.iter().all(|&n| n > 0), "{seen:?}");
        let nan = Vector3::new(0.0, f64::NAN, 1.0);
        let cables = CableState::new(&g, &Vector6::new(0.0, 0.0, 1.3, 0.0, 0.0, 0.0));
        assert_eq!(
            frame.attach_point_outside(&nan, &cables.lever_arms),
            Some(1)
        );
    }

    #[test]
    fn frame_bounds_are_the_min_and_max_over_the_exit_points() {
        // The fold of nalgebra's inf/sup that `FrameBounds::new` replaced, on
        // the preset and on moved exit points (the extremes at other
        // cables, some below the floor).
        let reference = |g: &Geometry| {
            let base = &g.base_points;
            let mut lower = base.iter().fold(base[0], |m, p| m.inf(p));
            let upper = base.iter().fold(base[0], |m, p| m.sup(p));
            lower[2] = lower[2].min(0.0);
            FrameBounds { lower, upper }
        };
        let preset = cogiro_geometry();
        assert_eq!(FrameBounds::new(&preset), reference(&preset));
        for shift in 0..CABLES {
            let mut g = preset.clone();
            for (i, a) in g.base_points.iter_mut().enumerate() {
                let k = ((i + shift) % CABLES) as f64;
                *a += Vector3::new(0.7 * k - 2.0, 1.3 - 0.4 * k, 0.9 * k - 6.5);
            }
            assert_eq!(FrameBounds::new(&g), reference(&g), "shift {shift}");
        }
    }
}

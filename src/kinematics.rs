//! Kinematics of the platform and its cables, eqs. (1)-(9).
//!
//! The pose is x = \[x y z phi theta psi\] \[m, rad\] with the rotation
//! R = Rot(x, phi) Rot(y, theta) Rot(z, psi) of eq. (1). Its time derivative
//! x_dot holds Euler-angle rates, which are not the angular velocity: the
//! angular velocity in the base frame is omega = T(phi, theta) [phi_dot
//! theta_dot psi_dot] (see [`EulerTrig::rate_matrix`]). The Jacobian therefore maps
//! x_dot, not the twist, to cable speeds: L_dot = J x_dot.

use nalgebra::{Matrix3, SMatrix, Vector3, Vector4, Vector6};

use crate::preset::{CableVector, Geometry, CABLES};

/// Sines and cosines of the Euler angles \[phi theta psi\], computed once per
/// pose: every matrix below is built from them (with ten calls per plant
/// right-hand side, `sin_cos`/`cos` were 7 % of a whole Case B run in a profile).
#[derive(Clone, Copy, Debug, PartialEq)]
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
        // The three at once in vector registers (elementary::sin_cos_vector),
        // padded to four lanes: one AVX2 register, two SSE2 ones.
        let padded = Vector4::new(angles[0], angles[1], angles[2], 0.0);
        let (sin, cos) = crate::elementary::sin_cos_vector(&padded);
        let ([sf, st, sp, _], [cf, ct, cp, _]) = (sin.into(), cos.into());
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
        let Self { sf, cf, st, ct, .. } = *self;
        Vector3::new(
            v[0],
            cf * v[1] + sf * v[2],
            st * v[0] + (-sf * ct) * v[1] + (cf * ct) * v[2],
        )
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

/// Everything the cables look like at one pose.
#[derive(Clone, Debug)]
pub struct CableState {
    /// Sines and cosines of the Euler angles.
    pub trig: EulerTrig,
    /// R_b^p, eq. (2).
    pub rotation: Matrix3<f64>,
    /// T with omega = T phi_dot.
    pub euler_rate: Matrix3<f64>,
    /// R b_i: platform attach points relative to the platform origin, in R_b \[m\].
    pub lever_arms: [Vector3<f64>; CABLES],
    /// Unit vectors u_i / l_i from the base exit point A_i to the platform point B_i.
    pub unit_vectors: [Vector3<f64>; CABLES],
    /// Cable lengths l_i, eq. (7) \[m\].
    pub lengths: CableVector,
    /// Jacobian J (8 x 6) with L_dot = J x_dot, eq. (8).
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
    pub fn new(geometry: &Geometry, pose: &Vector6<f64>) -> Self {
        let position = Vector3::new(pose[0], pose[1], pose[2]);
        let trig = EulerTrig::new(&Vector3::new(pose[3], pose[4], pose[5]));
        let rotation = trig.rotation();
        // Each array is built whole (from_fn), not filled in a loop: zeroed
        // arrays filled in place were built on the stack and copied out,
        // three memcpy calls per evaluation.
        let lever_arms: [Vector3<f64>; CABLES] =
            std::array::from_fn(|i| rotation * geometry.platform_points[i]);
        // eq. (6): from the exit point A_i to the platform point B_i.
        let cables: [Vector3<f64>; CABLES] =
            std::array::from_fn(|i| position + lever_arms[i] - geometry.base_points[i]);
        let lengths = CableVector::from_fn(|i, _| cables[i].norm());
        let unit_vectors: [Vector3<f64>; CABLES] = std::array::from_fn(|i| cables[i] / lengths[i]);
        // L_dot_i = u . p_dot + (R b_i x u) . omega, omega = T phi_dot.
        let angular: [Vector3<f64>; CABLES] = std::array::from_fn(|i| {
            trig.rate_transpose_times(&lever_arms[i].cross(&unit_vectors[i]))
        });
        let jacobian = SMatrix::from_fn(|i, k| {
            if k < 3 {
                unit_vectors[i][k]
            } else {
                angular[i][k - 3]
            }
        });
        Self {
            trig,
            rotation,
            euler_rate: trig.rate_matrix(),
            lever_arms,
            unit_vectors,
            lengths,
            jacobian,
        }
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
    pub fn jacobian_rate_times_velocity_with(
        &self,
        velocity: &Vector6<f64>,
        rates: &AngularRates,
    ) -> CableVector {
        let p_dot = velocity.fixed_rows::<3>(0).into_owned();
        let AngularRates { omega, alpha_bias } = *rates;
        let mut out = CableVector::zeros();
        for i in 0..CABLES {
            let r = self.lever_arms[i];
            let u = self.unit_vectors[i];
            let point_velocity = p_dot + omega.cross(&r);
            let along = u.dot(&point_velocity);
            // d/dt(u) . v_B = (|v_B|^2 - (u . v_B)^2) / l, plus u . (bias acceleration of B).
            let transverse = (point_velocity.norm_squared() - along * along) / self.lengths[i];
            let bias_acceleration = alpha_bias.cross(&r) + omega.cross(&omega.cross(&r));
            out[i] = transverse + u.dot(&bias_acceleration);
        }
        out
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
        // (`validate_known_model` refuses a non-finite one).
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
        lever_arms: &[Vector3<f64>; CABLES],
    ) -> Option<usize> {
        for lever in lever_arms {
            let point = position + lever;
            for j in 0..3 {
                // Negated so that NaN is outside.
                if !(point[j] >= self.lower[j] && point[j] <= self.upper[j]) {
                    return Some(j);
                }
            }
        }
        None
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

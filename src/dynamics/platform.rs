//! The platform as a rigid body: its Newton-Euler terms, the regressor
//! Phi_p of eq. (14) and the inertia matrix A(x) of eq. (12).

use nalgebra::{Matrix3, Matrix6, SMatrix, Vector3, Vector6};

use super::PlatformRegressor;
use crate::kinematics::{split, AngularRates, CableState};
use crate::preset::InertialParameters;

/// Maps a base-frame wrench \[f; n\] (n about the platform origin) \[N, N m\]
/// to the generalised force E^T \[f; n\] conjugate to x_dot.
pub fn generalised_force(cables: &CableState, wrench: &Vector6<f64>) -> Vector6<f64> {
    let (f, n) = split(wrench);
    let n = cables.trig.rate_transpose_times(&n);
    Vector6::new(f[0], f[1], f[2], n[0], n[1], n[2])
}

/// Rigid-body motion of the platform frame in R_b.
#[derive(Clone, Copy, Debug)]
pub(super) struct FrameMotion {
    omega: Vector3<f64>,
    alpha: Vector3<f64>,
    /// Acceleration of the origin minus gravity, p_ddot - g \[m/s^2\].
    accel_minus_g: Vector3<f64>,
}

impl FrameMotion {
    /// The motion for x_ddot = `acceleration`, from the angular rates of the
    /// velocity (`CableState::angular_rates`, which the controller also uses
    /// for J_dot x_dot): alpha = T phi_ddot + T_dot phi_dot with T phi_ddot by
    /// [`EulerTrig::angular_velocity`], the terms of the product with T less
    /// its exact zeros and ones, so the bits of the whole-matrix form (tested).
    ///
    /// [`EulerTrig::angular_velocity`]: crate::kinematics::EulerTrig::angular_velocity
    pub(super) fn from_rates(
        cables: &CableState,
        rates: &AngularRates,
        acceleration: &Vector6<f64>,
        gravity: &Vector3<f64>,
    ) -> Self {
        let euler_acceleration = acceleration.fixed_rows::<3>(3).into_owned();
        Self {
            omega: rates.omega,
            alpha: cables.trig.angular_velocity(&euler_acceleration) + rates.alpha_bias,
            accel_minus_g: acceleration.fixed_rows::<3>(0) - gravity,
        }
    }

    /// The motion at x_ddot = 0 (the bias terms of the forward dynamics),
    /// from the angular rates the right-hand side computed already.
    pub(super) fn at_rest(rates: &AngularRates, gravity: &Vector3<f64>) -> Self {
        Self {
            omega: rates.omega,
            alpha: rates.alpha_bias,
            accel_minus_g: Vector3::zeros() - gravity,
        }
    }
}

/// The platform's inertial parameters turned into R_b at one pose, computed
/// once per right-hand side for both the Newton-Euler terms and A(x).
#[derive(Clone, Copy, Debug)]
pub(super) struct RotatedInertia {
    /// M \[kg\].
    mass: f64,
    /// R MS \[kg m\].
    first_moment: Vector3<f64>,
    /// R I_p R^T about the platform origin \[kg m^2\].
    inertia: Matrix3<f64>,
}

impl RotatedInertia {
    pub(super) fn new(params: &InertialParameters, cables: &CableState) -> Self {
        let r = &cables.rotation;
        Self {
            mass: params.mass(),
            first_moment: r * params.first_moment(),
            inertia: r * params.inertia() * r.transpose(),
        }
    }

    /// Phi_p chi_p for the frame motion `m`: f = M (a - g) + alpha x R MS +
    /// omega x (omega x R MS), n = I alpha + omega x I omega + R MS x (a - g),
    /// the moment in Euler-rate coordinates.
    pub(super) fn newton_euler(&self, cables: &CableState, m: &FrameMotion) -> Vector6<f64> {
        let (ms, inertia) = (&self.first_moment, &self.inertia);
        let f = m.accel_minus_g * self.mass + m.alpha.cross(ms) + m.omega.cross(&m.omega.cross(ms));
        let n =
            inertia * m.alpha + m.omega.cross(&(inertia * m.omega)) + ms.cross(&m.accel_minus_g);
        let n = cables.trig.rate_transpose_times(&n);
        Vector6::new(f[0], f[1], f[2], n[0], n[1], n[2])
    }

    /// The lower triangle of A(x), eq. (12) (the upper triangle is zero):
    /// E^T [[M I, -\[R MS\]x], [\[R MS\]x, R I_p R^T]] E, E = diag(I, T).
    pub(super) fn mass_matrix_lower(&self, cables: &CableState) -> Matrix6<f64> {
        // T^T [R MS]x and (T^T I) T through T^T v, which leaves out T's
        // zeros and ones: the terms and summation order of the matrix
        // products less the exact `1 y` and `0 y` (y finite).
        let trig = &cables.trig;
        let ms_x = self.first_moment.cross_matrix();
        let column =
            |m: &Matrix3<f64>, j: usize| trig.rate_transpose_times(&m.column(j).into_owned());
        let coupling: [Vector3<f64>; 3] = std::array::from_fn(|j| column(&ms_x, j));
        // Columns of T^T I; row i of (T^T I) T is T^T times row i of T^T I.
        let tt_inertia: [Vector3<f64>; 3] = std::array::from_fn(|j| column(&self.inertia, j));
        let mut a = Matrix6::zeros();
        for j in 0..3 {
            a[(j, j)] = self.mass;
            for i in 0..3 {
                a[(3 + i, j)] = coupling[j][i];
            }
        }
        for i in 0..3 {
            let row = Vector3::new(tt_inertia[0][i], tt_inertia[1][i], tt_inertia[2][i]);
            let rotational = trig.rate_transpose_times(&row);
            for j in 0..=i {
                a[(3 + i, 3 + j)] = rotational[j];
            }
        }
        a
    }
}

/// Phi_p(x, x_dot, x_ddot): generalised platform force = Phi_p chi_p, eq. (14).
///
/// Newton-Euler about the platform origin in R_b, linear in
/// chi_p = \[XX XY XZ YY YZ ZZ MX MY MZ M\]:
/// f = M (a - g) + alpha x (R MS) + omega x (omega x R MS),
/// n = R (I_p alpha_p + omega_p x I_p omega_p) + (R MS) x (a - g).
pub fn platform_regressor(
    cables: &CableState,
    velocity: &Vector6<f64>,
    acceleration: &Vector6<f64>,
    gravity: &Vector3<f64>,
) -> PlatformRegressor {
    platform_regressor_with(
        cables,
        &cables.angular_rates(velocity),
        acceleration,
        gravity,
    )
}

/// [`platform_regressor`] with `rates` = [`CableState::angular_rates`] of
/// the velocity already at hand.
pub fn platform_regressor_with(
    cables: &CableState,
    rates: &AngularRates,
    acceleration: &Vector6<f64>,
    gravity: &Vector3<f64>,
) -> PlatformRegressor {
    RegressorAtState::new(cables, rates).regressor(acceleration, gravity)
}

/// The terms of [`platform_regressor_with`] that the pose and the velocity
/// fix: the regressors of several accelerations at one state (the
/// controller's command and its model part) share them, each the same
/// bits as its own [`platform_regressor_with`].
#[derive(Clone, Copy, Debug)]
pub struct RegressorAtState<'a> {
    cables: &'a CableState,
    rates: &'a AngularRates,
    /// R^T.
    rt: Matrix3<f64>,
    /// omega_p x (I_p omega_p) as a linear map of \[XX XY XZ YY YZ ZZ\].
    gyroscopic: SMatrix<f64, 3, 6>,
    /// omega x omega x.
    omega_x_squared: Matrix3<f64>,
}

/// I w as a linear map of \[XX XY XZ YY YZ ZZ\].
fn inertia_map(w: &Vector3<f64>) -> SMatrix<f64, 3, 6> {
    SMatrix::<f64, 3, 6>::new(
        w[0], w[1], w[2], 0.0, 0.0, 0.0, //
        0.0, w[0], 0.0, w[1], w[2], 0.0, //
        0.0, 0.0, w[0], 0.0, w[1], w[2],
    )
}

impl<'a> RegressorAtState<'a> {
    /// The shared terms at the pose of `cables` and the rates `rates`.
    pub fn new(cables: &'a CableState, rates: &'a AngularRates) -> Self {
        let rt = cables.rotation.transpose();
        let omega_p = rt * rates.omega;
        let omega_x = rates.omega.cross_matrix();
        Self {
            cables,
            rates,
            rt,
            gyroscopic: omega_p.cross_matrix() * inertia_map(&omega_p),
            omega_x_squared: omega_x * omega_x,
        }
    }

    /// Phi_p at this state for x_ddot = `acceleration`.
    pub fn regressor(
        &self,
        acceleration: &Vector6<f64>,
        gravity: &Vector3<f64>,
    ) -> PlatformRegressor {
        let cables = self.cables;
        let m = FrameMotion::from_rates(cables, self.rates, acceleration, gravity);
        let r = &cables.rotation;
        let alpha_p = self.rt * m.alpha;
        let inertia_block = r * (inertia_map(&alpha_p) + self.gyroscopic);
        let moment_block = (m.alpha.cross_matrix() + self.omega_x_squared) * r;
        let coupling = -m.accel_minus_g.cross_matrix() * r;

        let mut phi = PlatformRegressor::zeros();
        phi.fixed_view_mut::<3, 3>(0, 6).copy_from(&moment_block);
        phi.fixed_view_mut::<3, 1>(0, 9).copy_from(&m.accel_minus_g);
        // The moment rows T^T [inertia_block, coupling], column by column with
        // `rate_transpose_times`: the terms and order of the product with T^T
        // less its exact zeros and ones (as in `mass_matrix_lower`).
        let trig = &cables.trig;
        for j in 0..6 {
            let column = trig.rate_transpose_times(&inertia_block.column(j).into_owned());
            phi.fixed_view_mut::<3, 1>(3, j).copy_from(&column);
        }
        for j in 0..3 {
            let column = trig.rate_transpose_times(&coupling.column(j).into_owned());
            phi.fixed_view_mut::<3, 1>(3, 6 + j).copy_from(&column);
        }
        phi
    }
}

/// Phi_p chi_p computed directly (no regressor), for the forward dynamics.
pub fn platform_force(
    params: &InertialParameters,
    cables: &CableState,
    velocity: &Vector6<f64>,
    acceleration: &Vector6<f64>,
    gravity: &Vector3<f64>,
) -> Vector6<f64> {
    RotatedInertia::new(params, cables).newton_euler(
        cables,
        &FrameMotion::from_rates(
            cables,
            &cables.angular_rates(velocity),
            acceleration,
            gravity,
        ),
    )
}

/// Platform inertia matrix A(x) of eq. (12) in Euler-rate coordinates:
/// E^T [[M I, -\[R MS\]x], [\[R MS\]x, R I_p R^T]] E.
pub fn platform_mass_matrix(params: &InertialParameters, cables: &CableState) -> Matrix6<f64> {
    let mut a = RotatedInertia::new(params, cables).mass_matrix_lower(cables);
    a.fill_upper_triangle_with_lower_triangle();
    a
}

//! Dynamics in regressor form, eqs. (12)-(26), with the winch sign convention
//! of docs/model.md.
//!
//! Conventions (derived in docs/model.md, they differ from the printed paper):
//! - Generalised forces are in Euler-rate coordinates: a base-frame wrench
//!   \[f; n\] (n about the platform origin) acts as E^T \[f; n\], E = diag(I, T).
//! - Cable tensions t >= 0 pull the platform towards the exit points, giving
//!   the generalised force -J^T t.
//! - The motor torque Gamma_i is positive when it winds cable i in. The winch
//!   angle q = L / r grows when cable is paid out, so tension drives q up and
//!   the motor drives it down:
//!   I_a q_ddot = R t - Gamma - F_v q_dot - F_c sigma(q_dot), i.e.
//!   t = R^-1 (Gamma + I_a q_ddot + F_v q_dot + F_c sigma(q_dot)).
//! - sigma(q_dot) = tanh(q_dot / friction_speed), a smooth Coulomb sign.
//!
//! With these, Phi(x, x_dot, x_ddot) chi = F_ext + F_d where
//! Phi = \[Phi_p | +J^T R^-1 Phi_a\] and F_ext = -J^T R^-1 Gamma, and the
//! equivalent inertia A_eq = A + J^T R^-1 I_a R^-1 J is positive definite.

use nalgebra::{Matrix3, Matrix6, SMatrix, Vector3, Vector6};

use crate::kinematics::{split, AngularRates, CableState};
use crate::preset::{
    CableVector, InertialParameters, ParameterVector, RobotParameters, WinchParameters, CABLES,
    PARAMETERS, PLATFORM_PARAMETERS,
};

/// The 6 x 10 platform regressor Phi_p of eq. (14).
pub type PlatformRegressor = SMatrix<f64, 6, PLATFORM_PARAMETERS>;
/// The 6 x 34 regressor Phi of eq. (23)-(24).
pub type Regressor = SMatrix<f64, 6, PARAMETERS>;

/// Smooth Coulomb sign tanh(q_dot / friction_speed), see docs/model.md.
/// The branch-free tanh of [`crate::elementary`], so that the eight winches'
/// signs are computed together in vector registers.
#[inline(always)]
pub fn smooth_sign(speed: f64, friction_speed: f64) -> f64 {
    // As `WinchMotion::new` computes it: times the inverse.
    crate::elementary::tanh(speed * (1.0 / friction_speed))
}

/// The winch constants the dynamics divide by, inverted once: 1 / r, the
/// reflected inertias I_a / r^2 and 1 / friction_speed. A plant's winches
/// are fixed, so it derives these once instead of dividing by them at every
/// right-hand side (five vector divisions each; multiplying instead made the
/// whole Case B 1.5 % faster).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinchFactors {
    /// 1 / r \[rad/m\].
    pub inverse_ratio: CableVector,
    /// I_a / r^2 \[kg\]: a winch's share of A_eq along its cable.
    pub reflected_inertia: CableVector,
    /// 1 / friction_speed \[s/rad\].
    pub inverse_friction_speed: f64,
}

impl WinchFactors {
    /// The factors of `robot`'s winches and smooth Coulomb sign.
    pub fn new(robot: &RobotParameters) -> Self {
        Self::of(&robot.winches, robot.friction_speed)
    }

    /// The factors of `winches` and `friction_speed` \[rad/s\].
    pub fn of(winches: &WinchParameters, friction_speed: f64) -> Self {
        let ratio = &winches.ratio;
        Self {
            inverse_ratio: ratio.map(|r| 1.0 / r),
            reflected_inertia: CableVector::from_fn(|k, _| {
                winches.inertia[k] / (ratio[k] * ratio[k])
            }),
            inverse_friction_speed: 1.0 / friction_speed,
        }
    }
}

/// Maps a base-frame wrench \[f; n\] (n about the platform origin) \[N, N m\]
/// to the generalised force E^T \[f; n\] conjugate to x_dot.
pub fn generalised_force(cables: &CableState, wrench: &Vector6<f64>) -> Vector6<f64> {
    let (f, n) = split(wrench);
    let n = cables.trig.rate_transpose_times(&n);
    Vector6::new(f[0], f[1], f[2], n[0], n[1], n[2])
}

/// Rigid-body motion of the platform frame in R_b.
#[derive(Clone, Copy, Debug)]
struct FrameMotion {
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
    fn from_rates(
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
    fn at_rest(rates: &AngularRates, gravity: &Vector3<f64>) -> Self {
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
struct RotatedInertia {
    /// M \[kg\].
    mass: f64,
    /// R MS \[kg m\].
    first_moment: Vector3<f64>,
    /// R I_p R^T about the platform origin \[kg m^2\].
    inertia: Matrix3<f64>,
}

impl RotatedInertia {
    fn new(params: &InertialParameters, cables: &CableState) -> Self {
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
    fn newton_euler(&self, cables: &CableState, m: &FrameMotion) -> Vector6<f64> {
        let (ms, inertia) = (&self.first_moment, &self.inertia);
        let f = m.accel_minus_g * self.mass + m.alpha.cross(ms) + m.omega.cross(&m.omega.cross(ms));
        let n =
            inertia * m.alpha + m.omega.cross(&(inertia * m.omega)) + ms.cross(&m.accel_minus_g);
        let n = cables.trig.rate_transpose_times(&n);
        Vector6::new(f[0], f[1], f[2], n[0], n[1], n[2])
    }

    /// The lower triangle of A(x), eq. (12) (the upper triangle is zero):
    /// E^T [[M I, -\[R MS\]x], [\[R MS\]x, R I_p R^T]] E, E = diag(I, T).
    fn mass_matrix_lower(&self, cables: &CableState) -> Matrix6<f64> {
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
    let m = FrameMotion::from_rates(cables, rates, acceleration, gravity);
    let r = &cables.rotation;
    let rt = r.transpose();
    let omega_p = rt * m.omega;
    let alpha_p = rt * m.alpha;
    let omega_x = m.omega.cross_matrix();
    // I w as a linear map of [XX XY XZ YY YZ ZZ].
    let inertia_map = |w: &Vector3<f64>| {
        SMatrix::<f64, 3, 6>::new(
            w[0], w[1], w[2], 0.0, 0.0, 0.0, //
            0.0, w[0], 0.0, w[1], w[2], 0.0, //
            0.0, 0.0, w[0], 0.0, w[1], w[2],
        )
    };
    let inertia_block =
        r * (inertia_map(&alpha_p) + omega_p.cross_matrix() * inertia_map(&omega_p));
    let moment_block = (m.alpha.cross_matrix() + omega_x * omega_x) * r;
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

/// Winch speeds and accelerations from the platform motion, eqs. (8)-(9).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinchMotion {
    /// q_dot = R^-1 J x_dot \[rad/s\].
    pub speed: CableVector,
    /// q_ddot = R^-1 (J x_ddot + J_dot x_dot) \[rad/s^2\].
    pub acceleration: CableVector,
    /// sigma(q_dot), the smooth Coulomb sign.
    pub friction_sign: CableVector,
}

impl WinchMotion {
    /// Winch motion from J x_dot and J x_ddot + J_dot x_dot, with the
    /// winches' [`WinchFactors`] (1 / r, 1 / friction_speed).
    #[inline]
    pub fn new(
        factors: &WinchFactors,
        cable_speed: &CableVector,
        cable_acceleration: &CableVector,
    ) -> Self {
        let speed = cable_speed.component_mul(&factors.inverse_ratio);
        let acceleration = cable_acceleration.component_mul(&factors.inverse_ratio);
        // `smooth_sign` of each winch, all lanes at once.
        let friction_sign =
            crate::elementary::tanh_vector(&(speed * factors.inverse_friction_speed));
        Self {
            speed,
            acceleration,
            friction_sign,
        }
    }

    /// Phi_a chi_a = I_a q_ddot + F_v q_dot + F_c sigma(q_dot) \[N m\], per winch:
    /// the torque the motor must add to R t to produce this motion, eq. (17).
    pub fn winch_torque(&self, winches: &WinchParameters) -> CableVector {
        winches.inertia.component_mul(&self.acceleration)
            + winches.viscous.component_mul(&self.speed)
            + winches.coulomb.component_mul(&self.friction_sign)
    }
}

/// J^T R^-1 y: maps per-winch torques to a generalised force.
fn project_torque(
    cables: &CableState,
    inverse_ratio: &CableVector,
    torque: &CableVector,
) -> Vector6<f64> {
    cables.jacobian.transpose() * torque.component_mul(inverse_ratio)
}

/// Phi(x, x_dot, x_ddot) of eq. (24), 6 x 34, with the corrected winch sign:
/// Phi = \[Phi_p | J^T R^-1 diag(q_ddot) | J^T R^-1 diag(q_dot) | J^T R^-1 diag(sigma)\].
pub fn regressor(
    robot: &RobotParameters,
    cables: &CableState,
    velocity: &Vector6<f64>,
    acceleration: &Vector6<f64>,
) -> Regressor {
    let jdot_xdot = cables.jacobian_rate_times_velocity(velocity);
    let motion = WinchMotion::new(
        &WinchFactors::new(robot),
        &cables.cable_speeds(velocity),
        &(cables.jacobian * acceleration + jdot_xdot),
    );
    let mut phi = Regressor::zeros();
    phi.fixed_view_mut::<6, PLATFORM_PARAMETERS>(0, 0)
        .copy_from(&platform_regressor(
            cables,
            velocity,
            acceleration,
            &robot.gravity,
        ));
    for i in 0..CABLES {
        let column = cables.jacobian.row(i).transpose() / robot.winches.ratio[i];
        let base = PLATFORM_PARAMETERS;
        phi.set_column(base + i, &(column * motion.acceleration[i]));
        phi.set_column(base + CABLES + i, &(column * motion.speed[i]));
        phi.set_column(base + 2 * CABLES + i, &(column * motion.friction_sign[i]));
    }
    phi
}

/// Stacks chi = \[chi_p; I_a; F_v; F_c\] (34 parameters) from the two halves.
pub fn parameter_vector(
    platform: &InertialParameters,
    winches: &WinchParameters,
) -> ParameterVector {
    let mut chi = ParameterVector::zeros();
    chi.fixed_rows_mut::<PLATFORM_PARAMETERS>(0)
        .copy_from(&platform.0);
    chi.fixed_rows_mut::<CABLES>(10).copy_from(&winches.inertia);
    chi.fixed_rows_mut::<CABLES>(18).copy_from(&winches.viscous);
    chi.fixed_rows_mut::<CABLES>(26).copy_from(&winches.coulomb);
    chi
}

/// Splits chi back into platform and winch parameters (the ratios come from `ratio`).
pub fn split_parameter_vector(
    chi: &ParameterVector,
    ratio: &CableVector,
) -> (InertialParameters, WinchParameters) {
    let platform = InertialParameters(chi.fixed_rows::<PLATFORM_PARAMETERS>(0).into_owned());
    let winches = WinchParameters {
        inertia: chi.fixed_rows::<CABLES>(10).into_owned(),
        viscous: chi.fixed_rows::<CABLES>(18).into_owned(),
        coulomb: chi.fixed_rows::<CABLES>(26).into_owned(),
        ratio: *ratio,
    };
    (platform, winches)
}

/// The operational-space model of eq. (26):
/// A_eq x_ddot + C_eq x_dot + Q_eq + F_eq = F_ext + F_d.
#[derive(Clone, Copy, Debug)]
pub struct OperationalSpaceModel {
    /// A_eq = A + J^T R^-1 I_a R^-1 J \[kg, kg m, kg m^2\].
    pub inertia: Matrix6<f64>,
    /// C_eq x_dot = C x_dot + J^T R^-1 I_a R^-1 J_dot x_dot.
    pub coriolis: Vector6<f64>,
    /// Q_eq = Q: gravity.
    pub gravity: Vector6<f64>,
    /// F_eq = J^T R^-1 (F_v q_dot + F_c sigma(q_dot)).
    pub friction: Vector6<f64>,
}

impl OperationalSpaceModel {
    /// Builds A_eq, C_eq x_dot, Q_eq and F_eq at (x, x_dot).
    pub fn new(
        platform: &InertialParameters,
        winches: &WinchParameters,
        gravity: &Vector3<f64>,
        friction_speed: f64,
        cables: &CableState,
        velocity: &Vector6<f64>,
    ) -> Self {
        let rates = cables.angular_rates(velocity);
        let jdot_xdot = cables.jacobian_rate_times_velocity_with(velocity, &rates);
        let factors = WinchFactors::of(winches, friction_speed);
        let inverse_ratio = &factors.inverse_ratio;
        let motion = WinchMotion::new(&factors, &cables.cable_speeds(velocity), &jdot_xdot);
        let rotated = RotatedInertia::new(platform, cables);
        let mut inertia = equivalent_inertia_lower(&rotated, &factors.reflected_inertia, cables);
        inertia.fill_upper_triangle_with_lower_triangle();
        let gravity_force = rotated.newton_euler(
            cables,
            &FrameMotion::at_rest(&AngularRates::default(), gravity),
        );
        let coriolis = rotated
            .newton_euler(cables, &FrameMotion::at_rest(&rates, &Vector3::zeros()))
            + project_torque(
                cables,
                inverse_ratio,
                &winches.inertia.component_mul(&motion.acceleration),
            );
        let friction = project_torque(
            cables,
            inverse_ratio,
            &(winches.viscous.component_mul(&motion.speed)
                + winches.coulomb.component_mul(&motion.friction_sign)),
        );
        Self {
            inertia,
            coriolis,
            gravity: gravity_force,
            friction,
        }
    }

    /// C_eq x_dot + Q_eq + F_eq: everything but the inertial term.
    pub fn bias(&self) -> Vector6<f64> {
        self.coriolis + self.gravity + self.friction
    }
}

/// Result of the forward dynamics.
#[derive(Clone, Copy, Debug)]
pub struct ForwardDynamics {
    /// x_ddot \[m/s^2, rad/s^2\].
    pub acceleration: Vector6<f64>,
    /// Cable tensions t \[N\]; negative means the rigid-cable model asks a cable to push.
    pub tensions: CableVector,
}

/// Errors of the dynamics.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// A_eq is not positive definite (bad inertial parameters or a singular orientation).
    #[error("the equivalent inertia matrix A_eq is not positive definite")]
    InertiaNotPositiveDefinite,
}

/// The lower triangle of A_eq = A + J^T R^-1 I_a R^-1 J, eq. (26) corrected
/// (the upper triangle is zero): all that [`solve_spd`] reads.
///
/// J^T diag(w) J is summed cable by cable, each entry as
/// J_ki (J_kj w_k) in ascending k: the terms and the order of nalgebra's
/// product J^T (diag(w) J), which computed the 15 entries above the diagonal
/// as well and was 12 % of the plant's instructions. (Rows of J copied out
/// contiguous, or the sums written column-wise, row-wise or over whole
/// columns, all vectorised worse: LLVM packs the 21 sums with shuffles and
/// spills, 7-30 % more instructions.)
fn equivalent_inertia_lower(
    inertia: &RotatedInertia,
    weights: &CableVector,
    cables: &CableState,
) -> Matrix6<f64> {
    let mut winch_part = Matrix6::<f64>::zeros();
    for k in 0..CABLES {
        let w = weights[k];
        let row = cables.jacobian.row(k);
        for j in 0..6 {
            let weighted = row[j] * w;
            for i in j..6 {
                winch_part[(i, j)] += row[i] * weighted;
            }
        }
    }
    let platform = inertia.mass_matrix_lower(cables);
    // Built whole (from_fn), not added in place: that was copied out by memcpy.
    Matrix6::from_fn(|i, j| {
        if i >= j {
            platform[(i, j)] + winch_part[(i, j)]
        } else {
            0.0
        }
    })
}

/// Column `J` of the factorisation A = L D L^T (lower triangle of `a`, L
/// unit lower triangular): L_iJ into `l`, L_iJ D_J into `u` and 1 / D_J into
/// `inv`; false when the pivot D_J is not positive (A not positive definite).
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn ldl_column<const J: usize>(
    a: &Matrix6<f64>,
    l: &mut [[f64; 6]; 6],
    u: &mut [[f64; 6]; 6],
    inv: &mut [f64; 6],
) -> bool {
    // D_J = A_JJ - sum_k L_Jk (L_Jk D_k); u holds the products, which are
    // ready before the pivot's division (only L waits for it).
    // The last term, L_J,J-1 (L_J,J-1 D_J-1) = u_J,J-1^2 / D_J-1, waits on
    // the previous pivot's division: as (u u) r it is one product after it.
    let mut d = a[(J, J)];
    if J > 0 {
        for k in 0..J - 1 {
            d -= l[J][k] * u[J][k];
        }
        d -= (u[J][J - 1] * u[J][J - 1]) * inv[J - 1];
    }
    // Also refuses NaN.
    if d.is_nan() || d <= 0.0 {
        return false;
    }
    let r = 1.0 / d;
    inv[J] = r;
    for i in J + 1..6 {
        let mut v = a[(i, J)];
        if J > 0 {
            for k in 0..J - 1 {
                v -= l[i][k] * u[J][k];
            }
            v -= (u[i][J - 1] * u[J][J - 1]) * inv[J - 1];
        }
        u[i][J] = v;
        l[i][J] = v * r;
    }
    true
}

/// Solves A x = b for a symmetric positive definite 6 x 6 A (reads the
/// lower triangle); None when A is not positive definite.
///
/// Written out for the fixed size: nalgebra's generic `cholesky().solve()`
/// was 20 % of a whole Case B closed-loop run in a profile. A = L D L^T
/// rather than L L^T: the plant's three right-hand sides per step wait on
/// this chain, and L D L^T has no square root on it (one division per
/// column instead of a square root and a division), and its triangular
/// solves have unit diagonals (no multiplication by 1 / L_ii per row).
// Index loops read like the textbook algorithm here.
#[allow(clippy::needless_range_loop)]
fn solve_spd(a: &Matrix6<f64>, b: &Vector6<f64>) -> Option<Vector6<f64>> {
    const N: usize = 6;
    let mut l = [[0.0f64; N]; N];
    let mut u = [[0.0f64; N]; N];
    let mut inv = [0.0f64; N];
    // One call per column with J a constant, so that every loop has a fixed
    // trip count and unrolls (as a loop over j the inner loops did not).
    let factored = ldl_column::<0>(a, &mut l, &mut u, &mut inv)
        && ldl_column::<1>(a, &mut l, &mut u, &mut inv)
        && ldl_column::<2>(a, &mut l, &mut u, &mut inv)
        && ldl_column::<3>(a, &mut l, &mut u, &mut inv)
        && ldl_column::<4>(a, &mut l, &mut u, &mut inv)
        && ldl_column::<5>(a, &mut l, &mut u, &mut inv);
    if !factored {
        return None;
    }
    // L z = b, then L^T x = D^-1 z.
    let mut z = [0.0f64; N];
    for i in 0..N {
        let mut v = b[i];
        for k in 0..i {
            v -= l[i][k] * z[k];
        }
        z[i] = v;
    }
    let mut x = Vector6::zeros();
    for i in (0..N).rev() {
        let mut v = z[i] * inv[i];
        // x_(i+1), the latest, subtracted last: the chain from row to row
        // is then one product and one subtraction.
        for k in (i + 1..N).rev() {
            v -= l[k][i] * x[k];
        }
        x[i] = v;
    }
    Some(x)
}

/// Platform acceleration x_ddot of the rigid-cable robot for motor torques
/// `torque` \[N m\] and a disturbance wrench `disturbance` = \[f; n\] in R_b
/// (n about the platform origin) \[N, N m\]. The integrator's right-hand
/// side: one Newton-Euler pass for C_eq x_dot + Q_eq, one J_dot x_dot, one
/// L D L^T factorisation. `factors`: [`WinchFactors::new`] of `robot`,
/// derived once by the caller.
#[allow(clippy::too_many_arguments)]
pub fn forward_acceleration(
    robot: &RobotParameters,
    factors: &WinchFactors,
    platform: &InertialParameters,
    cables: &CableState,
    velocity: &Vector6<f64>,
    torque: &CableVector,
    disturbance: &Vector6<f64>,
) -> Result<Vector6<f64>, DynamicsError> {
    let speeds = cables.cable_speeds(velocity);
    acceleration_and_winch_motion(
        robot,
        factors,
        platform,
        cables,
        velocity,
        &speeds,
        torque,
        disturbance,
    )
    .map(|(acceleration, _, _)| acceleration)
}

/// [`forward_acceleration`] with the cable speeds J x_dot at hand, also
/// returning the winch motion at x_ddot = 0 (speeds and friction signs,
/// which the tensions reuse). Inlined: the integrator's right-hand side
/// keeps only the acceleration, and the rest is then not copied out.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn acceleration_and_winch_motion(
    robot: &RobotParameters,
    factors: &WinchFactors,
    platform: &InertialParameters,
    cables: &CableState,
    velocity: &Vector6<f64>,
    cable_speeds: &CableVector,
    torque: &CableVector,
    disturbance: &Vector6<f64>,
) -> Result<(Vector6<f64>, CableVector, WinchMotion), DynamicsError> {
    let winches = &robot.winches;
    let rates = cables.angular_rates(velocity);
    let jdot_xdot = cables.jacobian_rate_times_velocity_with(velocity, &rates);
    let at_rest_acceleration = WinchMotion::new(factors, cable_speeds, &jdot_xdot);
    // Everything but the inertial term, and the motor torques, in one projection:
    // J^T R^-1 (Gamma + Phi_a(q, q_dot, q_ddot = R^-1 J_dot x_dot) chi_a).
    let winch_side = torque + at_rest_acceleration.winch_torque(winches);
    // R MS and R I_p R^T once for the bias and A(x).
    let rotated = RotatedInertia::new(platform, cables);
    let platform_bias = rotated.newton_euler(cables, &FrameMotion::at_rest(&rates, &robot.gravity));
    let rhs = generalised_force(cables, disturbance)
        - platform_bias
        - project_torque(cables, &factors.inverse_ratio, &winch_side);
    let inertia = equivalent_inertia_lower(&rotated, &factors.reflected_inertia, cables);
    let acceleration =
        solve_spd(&inertia, &rhs).ok_or(DynamicsError::InertiaNotPositiveDefinite)?;
    Ok((acceleration, jdot_xdot, at_rest_acceleration))
}

/// Forward dynamics of the rigid-cable robot: platform acceleration and cable
/// tensions for motor torques `torque` \[N m\] and a disturbance wrench
/// `disturbance` = \[f; n\] in R_b (n about the platform origin) \[N, N m\].
#[allow(clippy::too_many_arguments)]
pub fn forward_dynamics(
    robot: &RobotParameters,
    platform: &InertialParameters,
    cables: &CableState,
    velocity: &Vector6<f64>,
    torque: &CableVector,
    disturbance: &Vector6<f64>,
) -> Result<ForwardDynamics, DynamicsError> {
    let speeds = cables.cable_speeds(velocity);
    forward_dynamics_with_speeds(
        robot,
        &WinchFactors::new(robot),
        platform,
        cables,
        velocity,
        &speeds,
        torque,
        disturbance,
    )
}

/// [`forward_dynamics`] with `cable_speeds` = J x_dot (`cables.cable_speeds(velocity)`)
/// already at hand: the plant's outputs have them from its kinematic outputs.
#[allow(clippy::too_many_arguments)]
pub fn forward_dynamics_with_speeds(
    robot: &RobotParameters,
    factors: &WinchFactors,
    platform: &InertialParameters,
    cables: &CableState,
    velocity: &Vector6<f64>,
    cable_speeds: &CableVector,
    torque: &CableVector,
    disturbance: &Vector6<f64>,
) -> Result<ForwardDynamics, DynamicsError> {
    let (acceleration, jdot_xdot, at_rest) = acceleration_and_winch_motion(
        robot,
        factors,
        platform,
        cables,
        velocity,
        cable_speeds,
        torque,
        disturbance,
    )?;
    let winches = &robot.winches;
    // Speeds and friction signs are those at x_ddot = 0 (no second tanh).
    let motion = WinchMotion {
        acceleration: (cables.jacobian * acceleration + jdot_xdot)
            .component_mul(&factors.inverse_ratio),
        ..at_rest
    };
    let tensions = (torque + motion.winch_torque(winches)).component_mul(&factors.inverse_ratio);
    Ok(ForwardDynamics {
        acceleration,
        tensions,
    })
}

#[cfg(test)]
mod tests {
    //! solve_spd against nalgebra, and the shared pieces of the forward
    //! dynamics against the formulas they replaced, written the
    //! straightforward way.
    use super::*;
    use crate::preset::cogiro_robot;

    #[test]
    fn solve_spd_agrees_with_nalgebra_and_refuses_indefinite_matrices() {
        // A = B B^T + I from a fixed, non-trivial B.
        let b = Matrix6::from_fn(|i, j| ((i * 7 + j * 3) % 11) as f64 - 5.0 + 0.1 * (i as f64));
        let a = b * b.transpose() + Matrix6::identity();
        let rhs = Vector6::new(1.0, -2.0, 3.0, 0.5, -0.25, 4.0);
        let ours = solve_spd(&a, &rhs).unwrap();
        let reference = a.cholesky().unwrap().solve(&rhs);
        assert!(
            (ours - reference).amax() < 1e-9 * reference.amax(),
            "{ours} vs {reference}"
        );
        assert!((a * ours - rhs).amax() < 1e-9);

        let mut indefinite = a;
        indefinite[(3, 3)] = -1.0;
        assert!(solve_spd(&indefinite, &rhs).is_none());
        let mut nan = a;
        nan[(0, 0)] = f64::NAN;
        assert!(solve_spd(&nan, &rhs).is_none());
        assert!(solve_spd(&Matrix6::zeros(), &rhs).is_none());
    }

    fn poses() -> [Vector6<f64>; 3] {
        [
            Vector6::new(0.0, 0.0, 1.296, 0.0, 0.0, 0.0),
            Vector6::new(-1.2, 0.8, 1.9, 0.2, -0.25, -0.6),
            Vector6::new(2.5, -1.7, 2.3, -0.3, 0.28, 0.85),
        ]
    }

    /// A(x) as E^T [[M I, -\[R MS\]x], [\[R MS\]x, R I_p R^T]] E, block by block.
    fn straightforward_mass_matrix(
        params: &InertialParameters,
        cables: &CableState,
    ) -> Matrix6<f64> {
        let r = &cables.rotation;
        let t = &cables.euler_rate;
        let ms_x = (r * params.first_moment()).cross_matrix();
        let inertia = r * params.inertia() * r.transpose();
        let mut a = Matrix6::zeros();
        a.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * params.mass()));
        a.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-ms_x * t));
        a.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(t.transpose() * ms_x));
        a.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(t.transpose() * inertia * t));
        a
    }

    #[test]
    fn equivalent_inertia_lower_is_the_lower_triangle_of_the_matrix_product() {
        let robot = cogiro_robot();
        let w = &robot.winches;
        for params in [robot.platform, robot.platform_with_payload] {
            for pose in poses() {
                let cables = CableState::new(&robot.geometry, &pose);
                let mut weighted = cables.jacobian;
                for i in 0..CABLES {
                    weighted
                        .row_mut(i)
                        .scale_mut(w.inertia[i] / (w.ratio[i] * w.ratio[i]));
                }
                let reference = straightforward_mass_matrix(&params, &cables)
                    + cables.jacobian.transpose() * weighted;
                let ours = equivalent_inertia_lower(
                    &RotatedInertia::new(&params, &cables),
                    &WinchFactors::of(w, robot.friction_speed).reflected_inertia,
                    &cables,
                );
                for j in 0..6 {
                    for i in 0..6 {
                        // Same terms in the same order: equal to the bit.
                        let expected = if i >= j { reference[(i, j)] } else { 0.0 };
                        assert_eq!(ours[(i, j)], expected, "({i}, {j}) at {pose}");
                    }
                }
            }
        }
    }

    #[test]
    fn platform_mass_matrix_is_the_symmetric_block_formula() {
        let robot = cogiro_robot();
        for params in [robot.platform, robot.platform_with_payload] {
            for pose in poses() {
                let cables = CableState::new(&robot.geometry, &pose);
                let reference = straightforward_mass_matrix(&params, &cables);
                let ours = platform_mass_matrix(&params, &cables);
                for j in 0..6 {
                    for i in j..6 {
                        assert_eq!(ours[(i, j)], reference[(i, j)], "({i}, {j}) at {pose}");
                    }
                }
                // Above the diagonal the mirror differs from the block
                // formula by round-off only.
                assert!((ours - reference).amax() < 1e-12 * reference.amax());
            }
        }
    }

    #[test]
    fn newton_euler_at_rest_is_platform_force_at_zero_acceleration() {
        let robot = cogiro_robot();
        let velocity = Vector6::new(0.3, -0.2, 0.1, 0.05, -0.04, 0.08);
        for params in [robot.platform, robot.platform_with_payload] {
            for pose in poses() {
                let cables = CableState::new(&robot.geometry, &pose);
                let rates = cables.angular_rates(&velocity);
                let ours = RotatedInertia::new(&params, &cables)
                    .newton_euler(&cables, &FrameMotion::at_rest(&rates, &robot.gravity));
                let reference = platform_force(
                    &params,
                    &cables,
                    &velocity,
                    &Vector6::zeros(),
                    &robot.gravity,
                );
                assert_eq!(ours, reference, "at {pose}");
                // Not trivially equal: the velocity terms are there.
                let still = platform_force(
                    &params,
                    &cables,
                    &Vector6::zeros(),
                    &Vector6::zeros(),
                    &robot.gravity,
                );
                assert!((ours - still).amax() > 1e-3);
            }
        }
    }
}

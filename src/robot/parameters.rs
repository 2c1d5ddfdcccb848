//! Validation of the robot model's parameters, with the names of the FMU
//! interface in the errors.

use crate::preset::{InertialParameters, RobotParameters, CABLES};

/// A model parameter out of its range, named as in the FMU interface
/// (1-based indices, e.g. `r[3]`, `chi_p[10]`).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{name} = {value} is invalid: {reason}")]
pub struct InvalidParameter {
    /// Parameter name as in the FMU interface.
    pub name: String,
    /// Offending value.
    pub value: f64,
    /// What is expected, with every other value the check involves.
    pub reason: String,
}

impl InvalidParameter {
    /// `name` = `value` is refused because it does not satisfy `reason`.
    pub fn new(name: impl Into<String>, value: f64, reason: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            value,
            reason: reason.into(),
        }
    }
}

/// Checks the parts of a robot model that both plant and controller rely
/// on: winch ratios, cable attach points, gravity and the width of the
/// smooth Coulomb sign.
pub fn validate_shared_parameters(model: &RobotParameters) -> Result<(), InvalidParameter> {
    for i in 0..CABLES {
        let r = model.winches.ratio[i];
        if !(r.is_finite() && r > 0.0) {
            return Err(InvalidParameter::new(
                format!("r[{}]", i + 1),
                r,
                "must be > 0",
            ));
        }
        for k in 0..3 {
            let a = model.geometry.base_points[i][k];
            if !a.is_finite() {
                return Err(InvalidParameter::new(
                    format!("base_point[{},{}]", i + 1, k + 1),
                    a,
                    "must be finite",
                ));
            }
            let b = model.geometry.platform_points[i][k];
            if !b.is_finite() {
                return Err(InvalidParameter::new(
                    format!("platform_point[{},{}]", i + 1, k + 1),
                    b,
                    "must be finite",
                ));
            }
        }
    }
    // The FMUs declare gravity as `g` along -z (the other components are 0).
    if !model.gravity.iter().all(|g| g.is_finite()) {
        return Err(InvalidParameter::new(
            "g",
            -model.gravity.z,
            "must be finite",
        ));
    }
    if !(model.friction_speed.is_finite() && model.friction_speed > 0.0) {
        return Err(InvalidParameter::new(
            "friction_speed",
            model.friction_speed,
            "must be > 0",
        ));
    }
    Ok(())
}

/// Checks inertial parameters chi_p = \[XX XY XZ YY YZ ZZ MX MY MZ M\]
/// named `name` in the FMU interface: finite, a positive mass, and an
/// inertia tensor about the centre of mass that is positive definite.
pub fn validate_inertial(name: &str, p: &InertialParameters) -> Result<(), InvalidParameter> {
    for (i, &v) in p.0.iter().enumerate() {
        if !v.is_finite() {
            return Err(InvalidParameter::new(
                format!("{name}[{}]", i + 1),
                v,
                "must be finite",
            ));
        }
    }
    if p.mass() <= 0.0 {
        return Err(InvalidParameter::new(
            format!("{name}[10]"),
            p.mass(),
            "the mass M must be > 0",
        ));
    }
    let chi = &p.0;
    // The inertia about the centre of mass, I_p + M [S]x [S]x, must be positive definite.
    let s = p.first_moment() / p.mass();
    let sx = s.cross_matrix();
    let about_com = p.inertia() + sx * sx * p.mass();
    let min_eig = about_com.symmetric_eigen().eigenvalues.min();
    if min_eig.is_nan() || min_eig <= 0.0 {
        return Err(InvalidParameter::new(
            format!("{name}[1..6]"),
            min_eig,
            format!(
                "the inertia tensor about the centre of mass, I_p + M [S]x [S]x with S = [MX MY MZ] / M, \
                 is not positive definite (its smallest eigenvalue shown) for XX = {}, XY = {}, XZ = {}, \
                 YY = {}, YZ = {}, ZZ = {}, MX = {}, MY = {}, MZ = {}, M = {}",
                chi[0], chi[1], chi[2], chi[3], chi[4], chi[5], chi[6], chi[7], chi[8], chi[9]
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    //! Each refusal names the FMU parameter (1-based) and its value.
    use super::*;
    use crate::preset::cogiro_robot;

    fn refused(result: Result<(), InvalidParameter>) -> (String, f64) {
        let e = result.expect_err("must be refused");
        (e.name, e.value)
    }

    #[test]
    fn the_preset_passes_and_each_bad_value_is_named() {
        let robot = cogiro_robot();
        assert_eq!(validate_shared_parameters(&robot), Ok(()));
        assert_eq!(validate_inertial("chi_p", &robot.platform), Ok(()));
        assert_eq!(
            validate_inertial("payload_chi_p", &robot.platform_with_payload),
            Ok(())
        );

        let mut bad = robot.clone();
        bad.winches.ratio[2] = 0.0;
        assert_eq!(
            refused(validate_shared_parameters(&bad)),
            ("r[3]".into(), 0.0)
        );
        let mut bad = robot.clone();
        bad.geometry.base_points[1][2] = f64::INFINITY;
        assert_eq!(
            refused(validate_shared_parameters(&bad)),
            ("base_point[2,3]".into(), f64::INFINITY)
        );
        let mut bad = robot.clone();
        bad.geometry.platform_points[7][0] = f64::NEG_INFINITY;
        assert_eq!(
            refused(validate_shared_parameters(&bad)),
            ("platform_point[8,1]".into(), f64::NEG_INFINITY)
        );
        let mut bad = robot.clone();
        bad.friction_speed = -0.05;
        assert_eq!(
            refused(validate_shared_parameters(&bad)),
            ("friction_speed".into(), -0.05)
        );
        let mut bad = robot.clone();
        bad.gravity[2] = f64::INFINITY;
        assert_eq!(
            refused(validate_shared_parameters(&bad)),
            ("g".into(), f64::NEG_INFINITY)
        );

        let mut p = robot.platform;
        p.0[3] = f64::NAN;
        let (name, value) = refused(validate_inertial("chi_p", &p));
        assert_eq!(name, "chi_p[4]");
        assert!(value.is_nan());
        let mut p = robot.platform;
        p.0[9] = -1.0;
        assert_eq!(
            refused(validate_inertial("payload_chi_p", &p)),
            ("payload_chi_p[10]".into(), -1.0)
        );
        // XX = 0: the moment about x through the centre of mass,
        // XX - M (S_y^2 + S_z^2) = -MY^2 / M, is negative.
        let mut p = robot.platform;
        p.0[0] = 0.0;
        let e = validate_inertial("chi_p", &p).expect_err("must be refused");
        assert_eq!(e.name, "chi_p[1..6]");
        assert!(e.value <= 0.0, "{}", e.value);
        // The message names every entry the check involves.
        let c = p.0;
        assert_eq!(
            e.to_string(),
            format!(
                "chi_p[1..6] = {} is invalid: the inertia tensor about the centre of mass, \
                 I_p + M [S]x [S]x with S = [MX MY MZ] / M, is not positive definite (its smallest \
                 eigenvalue shown) for XX = 0, XY = {}, XZ = {}, YY = {}, YZ = {}, ZZ = {}, \
                 MX = {}, MY = {}, MZ = {}, M = {}",
                e.value, c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9]
            )
        );
    }
}

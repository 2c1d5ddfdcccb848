//! `cosim docs`: the result figures the documents state, measured by runs of
//! this code and written into marked blocks of the documents.
//!
//! A block is the text between `<!-- results:NAME -->` and
//! `<!-- /results:NAME -->` (on one line or over several); [`render`] measures
//! every block's text, [`rewrite`] replaces each block of a document with it.
//! The figures come from
//! - the paper's scenarios through the master and both FMUs ([`Measurement`]:
//!   both cases with both presets, the plant's solvers and tolerances on
//!   Case B, the Jacobi coupling, the gain experiments of docs/tuning.md), read
//!   from the run summaries and from variables traced at every 1 ms point;
//! - the core library at the pose x0 (docs/model.md section 5: the friction
//!   stiffness and the time constants it gives), computed with `cogiro::`.
//!
//! `cosim docs` rewrites the documents; `cosim docs --check` changes nothing
//! and fails with the differences when a committed block is not what a fresh
//! run gives (`master/tests/docs_results.rs` runs it).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use cogiro::dynamics::OperationalSpaceModel;
use cogiro::kinematics::CableState;
use cogiro::preset::{cogiro_paper_gains, cogiro_robot, cogiro_trajectory, RobotParameters};
use nalgebra::{Matrix6, SymmetricEigen, Vector6};

use super::compare;
use super::scenario::{self, Case, GainPreset, Scenario};
use super::summary::Summary;
use crate::engine::{Coupling, Error, Preset, Result, VarRef};

/// The documents that hold result blocks, relative to the workspace root.
pub const DOCUMENTS: &[&str] = &[
    "README.md",
    "docs/model.md",
    "docs/tuning.md",
    "master/README.md",
    "README-python.md",
    "docs/comparison.md",
    "docs/realistic.md",
];

/// Solver comparisons stop counting this early: after it the closed loop is
/// sensitive to round-off (docs/model.md section 5) \[s\].
pub const SOLVER_SPLIT_TIME: f64 = 99.0;

/// The two FMUs the runs use.
#[derive(Clone, Debug)]
pub struct Fmus {
    pub plant: PathBuf,
    pub controller: PathBuf,
}

impl Default for Fmus {
    /// `build/fmus/cogiro_{plant,controller}.fmu` (see [`scenario::workspace_path`]).
    fn default() -> Fmus {
        Fmus {
            plant: scenario::workspace_path("build/fmus/cogiro_plant.fmu"),
            controller: scenario::workspace_path("build/fmus/cogiro_controller.fmu"),
        }
    }
}

/// One run: its summary and the traced variables at every communication point.
#[derive(Clone, Debug)]
pub struct Run {
    pub summary: Summary,
    /// The communication points \[s\].
    pub time: Vec<f64>,
    /// The traced variables' names, in the order of a row of `values`.
    pub traced: Vec<String>,
    /// One row of `traced.len()` values per point.
    values: Vec<f64>,
}

impl Run {
    /// The value of traced variable `name` at every point (empty if not traced).
    pub fn column(&self, name: &str) -> Vec<f64> {
        let w = self.traced.len();
        match self.traced.iter().position(|n| n == name) {
            Some(j) => self.values.chunks(w).map(|row| row[j]).collect(),
            None => Vec::new(),
        }
    }
}

fn elements(base: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{base}[{i}]")).collect()
}

fn pose() -> Vec<String> {
    elements("plant.pose", 6)
}

/// Runs `case` with `preset`, the `sets` start values and `coupling`,
/// tracing `trace` at every point.
fn run(
    fmus: &Fmus,
    case: Case,
    preset: GainPreset,
    sets: &[(String, String)],
    coupling: Coupling,
    trace: Vec<String>,
) -> Result<Run> {
    let mut s = Scenario::new(case, preset);
    s.plant_fmu = fmus.plant.clone();
    s.controller_fmu = fmus.controller.clone();
    s.fmu_logging = false;
    s.coupling = coupling;
    // Only the first and last rows are recorded: the figures come from the
    // online summary and the trace.
    s.record_every = usize::MAX;
    for (var, value) in sets {
        let target = VarRef::parse(var)
            .ok_or_else(|| Error::InvalidArgument(format!("not INSTANCE.VAR: '{var}'")))?;
        s.sets.push((target, value.clone()));
    }
    let refs: Vec<VarRef> = trace
        .iter()
        .map(|n| VarRef::parse(n).expect("a traced variable is INSTANCE.VAR"))
        .collect();
    let mut time = Vec::new();
    let mut values = Vec::new();
    let res = scenario::run_traced(&s, &refs, |_, t, v| {
        time.push(t);
        values.extend_from_slice(v);
    })?;
    Ok(Run {
        summary: res.summary,
        time,
        traced: trace,
        values,
    })
}

/// Start values `controller.NAME[i] = factor x Table 6` for the elements
/// `first..=last` (1-based) of gain `name`.
fn table6_times(name: &str, first: usize, last: usize, factor: f64) -> Vec<(String, String)> {
    let g = cogiro_paper_gains();
    (first..=last)
        .map(|i| {
            let table6 = match name {
                "K1" => g.k1[i - 1],
                "K2" => g.k2[i - 1],
                _ => g.lambda[i - 1],
            };
            (
                format!("controller.{name}[{i}]"),
                (factor * table6).to_string(),
            )
        })
        .collect()
}

/// K1 = `k1` x, K2 = `k2` x, Lambda_MS = Lambda_M = `lambda_m` x Table 6
/// (the rest of the paper preset as it is).
fn gains(k1: f64, k2: f64, lambda_m: f64) -> Vec<(String, String)> {
    let mut sets = table6_times("K1", 1, 6, k1);
    sets.extend(table6_times("K2", 1, 6, k2));
    sets.extend(table6_times("Lambda", 7, 10, lambda_m));
    sets
}

/// Every run the documents' figures come from.
#[derive(Clone, Debug)]
pub struct Measurement {
    /// Case A and B with `tuned`, then with `paper`.
    pub case_a_tuned: Run,
    /// Traced: pose, M_hat, MX_hat, torques, integrator counters (the
    /// default solver, Kutta 3(2), in the solver comparison).
    pub case_b_tuned: Run,
    pub case_a_paper: Run,
    pub case_b_paper: Run,
    /// Case B tuned with `plant.solver` = 1 (Dormand-Prince) and 2 (fixed step).
    pub dormand_prince: Run,
    pub fixed_step: Run,
    /// Dormand-Prince at 1e-10 / 1e-11 (the reference) and 1e-8 / 1e-9.
    pub dormand_prince_tight: Run,
    pub dormand_prince_fine: Run,
    /// Case A and B tuned with the Jacobi coupling.
    pub case_a_jacobi: Run,
    pub case_b_jacobi: Run,
    /// Case B with the tuned preset but K2 = 3 x Table 6.
    pub k2_3x: Run,
    /// Case B with the tuned preset but Lambda_MS = Lambda_M = 200.
    pub lambda_200: Run,
    /// The first tuned preset (K1 = 3000 x, K2 = 100 x, Lambda_MS = Lambda_M
    /// = Table 6), Case A and B.
    pub first_a: Run,
    pub first_b: Run,
    /// The first K1, K2 with Lambda_MS = Lambda_M = 2e5 and 2e6 (Case B).
    pub first_lambda_2e5: Run,
    pub first_lambda_2e6: Run,
    /// The tuned preset's K1 (read from `presets/tuned.txt`).
    pub tuned_k1: [f64; 6],
    /// The controller comparison ([`compare::Matrix::standard`] of
    /// [`compare::CONTROLLERS`]), in the order of its cells.
    pub comparison: Vec<compare::Outcome>,
    /// The realistic-robot table ([`compare::Matrix::realistic`] of
    /// [`ADAPTIVE`] and [`ELASTIC`]), failed runs included.
    pub realistic: Vec<compare::Outcome>,
    /// Every controller of the comparison on the realistic rows of
    /// [`REALISTIC_COMPARISON_ROWS`], Case B with the paper's payload.
    pub comparison_realistic: Vec<compare::Outcome>,
}

impl Measurement {
    /// Runs them all: 16 runs of the whole task, in this process.
    pub fn run(fmus: &Fmus) -> Result<Measurement> {
        use Case::{A, B};
        use GainPreset::{Paper, Tuned};
        let gs = Coupling::GaussSeidel;
        let mass = || vec!["controller.chi_hat[10]".to_string()];
        let solver_trace = || {
            let mut t = pose();
            t.extend(mass());
            t.push("plant.integrator_steps".into());
            t.push("plant.integrator_rejected_steps".into());
            t
        };
        let mut tuned_trace = solver_trace();
        tuned_trace.push("controller.chi_hat[7]".into());
        tuned_trace.extend(elements("controller.torque", 8));
        let mut tension_trace = elements("plant.tension", 8);
        tension_trace.extend(mass());
        let solver = |code: &str, tolerances: Option<(&str, &str)>| {
            let mut sets = vec![("plant.solver".to_string(), code.to_string())];
            if let Some((rel, abs)) = tolerances {
                sets.push(("plant.tolerance".into(), rel.into()));
                sets.push(("plant.absolute_tolerance".into(), abs.into()));
            }
            run(fmus, B, Tuned, &sets, gs, solver_trace())
        };
        let path = Tuned.path();
        let tuned = preset_values(&path)?;
        let mut tuned_k1 = [0.0; 6];
        for (i, k1) in tuned_k1.iter_mut().enumerate() {
            let name = format!("K1[{}]", i + 1);
            *k1 = *tuned.get(&name).ok_or_else(|| {
                Error::InvalidArgument(format!("{}: no value of {name}", path.display()))
            })?;
        }
        let first = gains(3000.0, 100.0, 1.0);
        Ok(Measurement {
            case_a_tuned: run(fmus, A, Tuned, &[], gs, Vec::new())?,
            case_b_tuned: run(fmus, B, Tuned, &[], gs, tuned_trace)?,
            case_a_paper: run(fmus, A, Paper, &[], gs, Vec::new())?,
            case_b_paper: run(fmus, B, Paper, &[], gs, Vec::new())?,
            dormand_prince: solver("1", None)?,
            fixed_step: solver("2", None)?,
            dormand_prince_tight: solver("1", Some(("1e-10", "1e-11")))?,
            dormand_prince_fine: solver("1", Some(("1e-8", "1e-9")))?,
            case_a_jacobi: run(fmus, A, Tuned, &[], Coupling::Jacobi, pose())?,
            case_b_jacobi: run(fmus, B, Tuned, &[], Coupling::Jacobi, pose())?,
            k2_3x: run(
                fmus,
                B,
                Tuned,
                &table6_times("K2", 1, 6, 3.0),
                gs,
                Vec::new(),
            )?,
            lambda_200: run(
                fmus,
                B,
                Tuned,
                &table6_times("Lambda", 7, 10, 1.0),
                gs,
                mass(),
            )?,
            first_a: run(fmus, A, Paper, &first, gs, mass())?,
            first_b: run(fmus, B, Paper, &first, gs, mass())?,
            first_lambda_2e5: run(fmus, B, Paper, &gains(3000.0, 100.0, 1e3), gs, mass())?,
            first_lambda_2e6: run(
                fmus,
                B,
                Paper,
                &gains(3000.0, 100.0, 1e4),
                gs,
                tension_trace,
            )?,
            tuned_k1,
            comparison: comparison(fmus)?,
            realistic: realistic(fmus)?,
            comparison_realistic: comparison_realistic(fmus)?,
        })
    }
}

/// The controllers docs/comparison.md discusses by name: the adaptive NTSM
/// with the tuned gains, the same without adaptation, and the linear-surface
/// sliding mode (names of presets/controllers.txt).
const ADAPTIVE: &str = "tuned NTSM";
const FROZEN: &str = "frozen NTSM";
const LINEAR_SURFACE: &str = "sliding mode";

/// The NTSM with the gains for elastic cables (presets/elastic.txt), the
/// same without adaptation, and the sliding mode tuned on the realistic
/// robot to the elastic NTSM's admissibility (names of presets/controllers.txt).
const ELASTIC: &str = "elastic NTSM";
const ELASTIC_FROZEN: &str = "elastic frozen NTSM";
const ELASTIC_LINEAR_SURFACE: &str = "elastic sliding mode";
/// The rows of [`compare::Row::realistic`] every controller of the
/// comparison also runs (docs/comparison.md, the realistic robot).
const REALISTIC_COMPARISON_ROWS: [&str; 2] = [
    "elastic, encoders + compensation, sensors",
    "sagging, encoders + compensation, sensors",
];

/// The controllers of presets/controllers.txt named `names`, in that order.
fn controllers_named(names: &[&str]) -> Result<Vec<compare::Controller>> {
    let list = scenario::workspace_path(compare::CONTROLLERS);
    compare::select(&compare::load_controllers(&list)?, names, &list)
}

fn jobs() -> usize {
    std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
}

/// Runs the realistic-robot table on every core (a failed run is a result).
fn realistic(fmus: &Fmus) -> Result<Vec<compare::Outcome>> {
    let m = compare::Matrix::realistic(controllers_named(&[ADAPTIVE, ELASTIC])?)?;
    Ok(compare::run_matrix(&m, fmus, jobs(), |_, _, _| {}))
}

/// Runs every controller of the comparison on [`REALISTIC_COMPARISON_ROWS`].
fn comparison_realistic(fmus: &Fmus) -> Result<Vec<compare::Outcome>> {
    let controllers = compare::load_controllers(&scenario::workspace_path(compare::CONTROLLERS))?;
    let mut m = compare::Matrix::realistic(controllers)?;
    m.rows
        .retain(|r| REALISTIC_COMPARISON_ROWS.contains(&r.name.as_str()));
    if m.rows.len() != REALISTIC_COMPARISON_ROWS.len() {
        return Err(Error::InvalidArgument(format!(
            "the realistic rows {REALISTIC_COMPARISON_ROWS:?} are not all rows of compare::Row::realistic"
        )));
    }
    controllers_named(&[ELASTIC, ELASTIC_FROZEN, ELASTIC_LINEAR_SURFACE])?;
    let outcomes = compare::run_matrix(&m, fmus, jobs(), |_, _, _| {});
    // The runs the documents' sentences read must have run to the end.
    for o in &outcomes {
        let named = [ELASTIC, ELASTIC_FROZEN, ELASTIC_LINEAR_SURFACE]
            .contains(&o.cell.controller.name.as_str());
        if let (true, Err(e)) = (named, &o.result) {
            return Err(Error::InvalidArgument(format!(
                "realistic comparison run {} on {}: {e}",
                o.cell.controller.name, o.cell.row.name
            )));
        }
    }
    Ok(outcomes)
}

/// Runs the controller comparison on every core; an error when a run
/// failed or a controller the text names is not in the list.
fn comparison(fmus: &Fmus) -> Result<Vec<compare::Outcome>> {
    controllers_named(&[ADAPTIVE, FROZEN, LINEAR_SURFACE])?;
    let controllers = compare::load_controllers(&scenario::workspace_path(compare::CONTROLLERS))?;
    let outcomes = compare::run_matrix(
        &compare::Matrix::standard(controllers),
        fmus,
        jobs(),
        |_, _, _| {},
    );
    if let Some((o, e)) = outcomes
        .iter()
        .find_map(|o| o.result.as_ref().err().map(|e| (o, e)))
    {
        return Err(Error::InvalidArgument(format!(
            "comparison run {} case {} payload {:?} kg: {e}",
            o.cell.controller.name, o.cell.case, o.cell.mass
        )));
    }
    Ok(outcomes)
}

/// "RMS a and b mm, tension change c and d N per step, e and f saturation
/// steps" of two runs, the first's figure first.
fn rms_change_saturations(a: &Summary, b: &Summary) -> String {
    format!(
        "RMS {} and {} mm, tension change {} and {} N per step, {} and {} saturation steps",
        sig(a.rms_position_error_mm, 3),
        sig(b.rms_position_error_mm, 3),
        sig(a.mean_tension_change_n, 2),
        sig(b.mean_tension_change_n, 2),
        a.saturation_steps,
        b.saturation_steps,
    )
}

/// The summary of the comparison run of `controller` in `case` with payload
/// mass `mass` (`None` in Case A); [`comparison`] checked that it ran.
fn compared<'a>(
    outcomes: &'a [compare::Outcome],
    controller: &str,
    case: Case,
    mass: Option<f64>,
) -> &'a Summary {
    outcomes
        .iter()
        .find(|o| {
            o.cell.controller.name == controller && o.cell.case == case && o.cell.mass == mass
        })
        .and_then(|o| o.result.as_ref().ok())
        .expect("the comparison ran every controller it names")
}

/// The numeric `name = value` entries of a preset file.
fn preset_values(path: &Path) -> Result<BTreeMap<String, f64>> {
    let preset = Preset::load(path)?;
    Ok(preset
        .entries
        .iter()
        .filter_map(|e| e.value.trim().parse().ok().map(|v| (e.name.clone(), v)))
        .collect())
}

/// The friction stiffness at x0 (docs/model.md section 5), from the core.
#[derive(Clone, Debug)]
pub struct StiffnessAtX0 {
    /// F_c / epsilon: the smooth Coulomb sign's slope at rest \[N m s/rad\].
    pub coulomb_slope: f64,
    /// (F_c / epsilon) / r^2: the same along a cable \[N s/m\].
    pub cable_damping: f64,
    /// I_a / r^2: a winch's inertia seen along its cable \[kg\].
    pub reflected_inertia: f64,
    /// Sum over the cables of the squared z component of the unit vectors.
    pub sum_uz2: f64,
    /// Platform mass M \[kg\].
    pub mass: f64,
    /// A_eq at x0 \[kg, kg m, kg m^2\].
    pub inertia: Matrix6<f64>,
    /// D = J^T R^-1 (F_c/epsilon + F_v) R^-1 J at x0 \[N s/m, ...\].
    pub damping: Matrix6<f64>,
    /// Time constants of the six modes of A_eq^-1 D \[s\], ascending.
    pub time_constants: [f64; 6],
    /// The same with epsilon / 10 \[s\].
    pub time_constants_sharp: [f64; 6],
    /// The fixed-step solver's largest `max_step` (`kutta3_step_limit`) \[s\].
    pub kutta3_limit: f64,
    /// The translational diagonal of the paper's printed
    /// A_eq = A - J^T R^-1 I_a R^-1 J (docs/model.md section 10) \[kg\]:
    /// negative, not an inertia.
    pub printed_translation: [f64; 3],
}

impl StiffnessAtX0 {
    /// At the trajectory's x0, at rest, with Tables 1-3.
    pub fn compute() -> StiffnessAtX0 {
        let robot = cogiro_robot();
        let x0 = cogiro_trajectory().poses[0];
        let cables = CableState::new(&robot.geometry, &x0);
        let model = OperationalSpaceModel::new(
            &robot.platform,
            &robot.winches,
            &robot.gravity,
            robot.friction_speed,
            &cables,
            &Vector6::zeros(),
        );
        let w = &robot.winches;
        let inertia = model.inertia;
        let damping = damping_matrix(&robot, &cables, robot.friction_speed);
        let sharp = damping_matrix(&robot, &cables, robot.friction_speed / 10.0);
        StiffnessAtX0 {
            coulomb_slope: w.coulomb[0] / robot.friction_speed,
            cable_damping: w.coulomb[0] / robot.friction_speed / w.ratio[0].powi(2),
            reflected_inertia: w.inertia[0] / w.ratio[0].powi(2),
            sum_uz2: (0..8).map(|i| cables.jacobian[(i, 2)].powi(2)).sum(),
            mass: robot.platform.mass(),
            inertia,
            damping,
            time_constants: time_constants(&inertia, &damping),
            time_constants_sharp: time_constants(&inertia, &sharp),
            kutta3_limit: cogiro::plant::kutta3_step_limit(&robot),
            printed_translation: {
                let a = cogiro::dynamics::platform_mass_matrix(&robot.platform, &cables);
                // A_eq = A + W, the printed one A - W = 2 A - A_eq.
                std::array::from_fn(|i| 2.0 * a[(i, i)] - inertia[(i, i)])
            },
        }
    }
}

/// J^T R^-1 (F_c / friction_speed + F_v) R^-1 J: the friction's damping
/// near rest in operational space.
fn damping_matrix(
    robot: &RobotParameters,
    cables: &CableState,
    friction_speed: f64,
) -> Matrix6<f64> {
    let w = &robot.winches;
    let mut d = Matrix6::zeros();
    for i in 0..8 {
        let k = (w.coulomb[i] / friction_speed + w.viscous[i]) / w.ratio[i].powi(2);
        let row = cables.jacobian.row(i);
        d += row.transpose() * row * k;
    }
    d
}

/// 1 / lambda for the eigenvalues lambda of A^-1 D (A, D symmetric, A
/// positive definite), ascending.
fn time_constants(a: &Matrix6<f64>, d: &Matrix6<f64>) -> [f64; 6] {
    let l = a.cholesky().expect("A_eq is positive definite").l();
    let l_inv = l.try_inverse().expect("L is invertible");
    let m = l_inv * d * l_inv.transpose();
    let eig = SymmetricEigen::new(m);
    let mut tau: Vec<f64> = eig.eigenvalues.iter().map(|v| 1.0 / v).collect();
    tau.sort_by(f64::total_cmp);
    tau.try_into().expect("six modes")
}

/// `x` with `digits` significant digits, as 1.19e5 (or 0.0030 when it is
/// between 1e-3 and 1e4).
pub fn sig(x: f64, digits: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let exp = x.abs().log10().floor() as i32;
    if (-3..4).contains(&exp) {
        let decimals = (digits as i32 - 1 - exp).max(0) as usize;
        format!("{x:.decimals$}")
    } else {
        let m = x / 10f64.powi(exp);
        // 9.995e4 rounds to 10.0: carry into the exponent.
        let (m, exp) = if format!("{:.*}", digits - 1, m.abs()).starts_with("10") {
            (m / 10.0, exp + 1)
        } else {
            (m, exp)
        };
        format!("{m:.prec$}e{exp}", prec = digits - 1)
    }
}

/// Largest |p_a - p_b| (position, Euclidean) over the points before `until`
/// and over all, in m, with the time of the overall maximum; both runs at
/// the same points.
fn position_difference(a: &Run, b: &Run, until: f64) -> (f64, f64, f64) {
    let pa: Vec<Vec<f64>> = pose()[..3].iter().map(|n| a.column(n)).collect();
    let pb: Vec<Vec<f64>> = pose()[..3].iter().map(|n| b.column(n)).collect();
    let (mut before, mut all, mut at) = (0.0f64, 0.0f64, 0.0);
    for k in 0..a.time.len().min(b.time.len()) {
        let d = (0..3)
            .map(|j| (pa[j][k] - pb[j][k]).powi(2))
            .sum::<f64>()
            .sqrt();
        if a.time[k] < until {
            before = before.max(d);
        }
        if d > all {
            all = d;
            at = a.time[k];
        }
    }
    (before, all, at)
}

/// Largest |angle_a - angle_b| over the three angles and all points \[rad\].
fn orientation_difference(a: &Run, b: &Run) -> f64 {
    pose()[3..]
        .iter()
        .map(|n| max_abs_difference(&a.column(n), &b.column(n)))
        .fold(0.0, f64::max)
}

fn max_abs_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Tried substeps per communication step and (rejected, tried) over the run.
fn substeps(run: &Run) -> (f64, f64, f64) {
    let accepted = run.column("plant.integrator_steps");
    let rejected = run.column("plant.integrator_rejected_steps");
    let (acc, rej) = (
        accepted.last().copied().unwrap_or(0.0),
        rejected.last().copied().unwrap_or(0.0),
    );
    let steps = (run.time.len() - 1) as f64;
    ((acc + rej) / steps, rej, acc + rej)
}

/// `n` with a thin space every three digits (109 371).
fn grouped(n: f64) -> String {
    let s = format!("{}", n.round() as i64);
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i > 0 && (s.len() - i) % 3 == 0 {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

/// A length in mm: one decimal from 10 mm up, else 3 significant digits.
fn mm(x: f64) -> String {
    if x.abs() >= 10.0 {
        format!("{x:.1}")
    } else {
        sig(x, 3)
    }
}

fn recovery<'a>(s: &'a Summary, kind: &str) -> Option<&'a super::summary::LoadChange> {
    s.load_changes.iter().find(|c| c.kind == kind)
}

fn load_change_cell(s: &Summary) -> String {
    let (Some(a), Some(r)) = (recovery(s, "attach"), recovery(s, "release")) else {
        return "-".into();
    };
    let peaks = format!("peak {} / {} mm", mm(a.peak_error_mm), mm(r.peak_error_mm));
    match (a.recovery_time, r.recovery_time) {
        (Some(x), Some(y)) if x == 0.0 && y == 0.0 => format!("{peaks}, never above 1 mm"),
        (Some(x), Some(y)) => format!("{peaks}, below 1 mm after {x:.2} s / {y:.2} s"),
        _ => format!("{peaks}, not back below 1 mm within 2 s"),
    }
}

fn case_row(label: &str, s: &Summary) -> String {
    format!(
        "| {label} | {} mm | {} mm | {} deg | {:.1} .. {:.1} N | {} | {} | {} |\n",
        mm(s.max_position_error_mm),
        mm(s.rms_position_error_mm),
        sig(s.max_orientation_error_deg, 3),
        s.tension_min,
        s.tension_max,
        s.saturation_steps,
        s.slack_steps,
        load_change_cell(s),
    )
}

/// The values of `column` at the points in `[from, to]`.
fn window(run: &Run, column: &str, from: f64, to: f64) -> Vec<f64> {
    run.column(column)
        .into_iter()
        .zip(&run.time)
        .filter(|(_, t)| **t >= from && **t <= to)
        .map(|(v, _)| v)
        .collect()
}

fn range(v: &[f64]) -> (f64, f64) {
    v.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(*x), hi.max(*x))
        })
}

/// The value of `column` at the first point at or after `t`.
fn value_at(run: &Run, column: &str, t: f64) -> f64 {
    let k = run
        .time
        .iter()
        .position(|x| *x >= t - 1e-9)
        .unwrap_or(run.time.len() - 1);
    run.column(column)[k]
}

/// The peak position error after the load change `kind` \[mm\] (NaN without one).
fn peak_after(s: &Summary, kind: &str) -> f64 {
    recovery(s, kind).map_or(f64::NAN, |c| c.peak_error_mm)
}

/// Every block's text, by name.
pub fn render(m: &Measurement, x0: &StiffnessAtX0) -> BTreeMap<&'static str, String> {
    let mut b = BTreeMap::new();
    let tb = &m.case_b_tuned.summary;
    let ta = &m.case_a_tuned.summary;

    // The results table (README, docs/tuning.md).
    let mut t = String::from("\n| run | max position error | RMS position error | max orientation error | plant tensions | saturations | slack steps | Case B after attach / release |\n|---|---|---|---|---|---|---|---|\n");
    t += &case_row("Case A, tuned", ta);
    t += &case_row("Case B, tuned", tb);
    t += &case_row("Case A, paper (Table 6)", &m.case_a_paper.summary);
    t += &case_row("Case B, paper (Table 6)", &m.case_b_paper.summary);
    b.insert("cases", t);
    b.insert(
        "run-length",
        format!(
            "{:.3} s, {} points",
            tb.stop - tb.start,
            grouped(tb.points as f64)
        ),
    );
    b.insert(
        "tension-change",
        format!(
            "{:.3} N (case-a, tuned), {:.3} N (case-b, tuned), {:.3} N (case-a, paper), {:.3} N (case-b, paper)",
            ta.mean_tension_change_n,
            tb.mean_tension_change_n,
            m.case_a_paper.summary.mean_tension_change_n,
            m.case_b_paper.summary.mean_tension_change_n
        ),
    );
    b.insert(
        "tuned-load-changes",
        format!(
            "the error peaks at {:.3} and {:.3} mm after these, at most {:.3} mm over the whole run; the tensions change by {:.3} N per millisecond on average",
            peak_after(tb, "attach"),
            peak_after(tb, "release"),
            tb.max_position_error_mm,
            tb.mean_tension_change_n
        ),
    );
    if let (Some(a), Some(r)) = (recovery(tb, "attach"), recovery(tb, "release")) {
        b.insert(
            "payload-times",
            format!(
                "picked up at x3 ({:.1} s) and released at x6 ({:.1} s)",
                a.time, r.time
            ),
        );
    }
    let pb = &m.case_b_paper.summary;
    b.insert(
        "paper-case-b",
        format!(
            "it lets the platform sag by up to {:.0} mm, some cables would have to push (negative rigid-cable tensions down to {:.1} N, {} points with a slack cable, {:.2} s at the lower limit) and the tension distribution saturates at {} points",
            pb.max_position_error_mm, pb.tension_min, pb.slack_steps, pb.time_at_lower_limit_s, pb.saturation_steps
        ),
    );

    // Solvers (README, docs/model.md section 5).
    let k32 = &m.case_b_tuned;
    let reference = &m.dormand_prince_tight;
    let solvers = [
        ("3 (default), Kutta 3(2), 1e-6 / 1e-6", k32),
        ("1, Dormand-Prince 5(4), 1e-6 / 1e-6", &m.dormand_prince),
        (
            "1, Dormand-Prince 5(4), 1e-8 / 1e-9",
            &m.dormand_prince_fine,
        ),
        ("2, fixed-step RK3", &m.fixed_step),
        (
            "1, Dormand-Prince 5(4), 1e-10 / 1e-11 (reference)",
            reference,
        ),
    ];
    let mut t = format!("\n| `solver`, tolerance (relative / absolute) | max / RMS position error | tried substeps per 1 ms step | rejected of tried | max position difference to the reference before t = {SOLVER_SPLIT_TIME} s / overall | max orientation difference |\n|---|---|---|---|---|---|\n");
    for (label, r) in solvers {
        let (per_step, rejected, tried) = substeps(r);
        let (before, all, _) = position_difference(r, reference, SOLVER_SPLIT_TIME);
        let _ = writeln!(
            t,
            "| {label} | {:.6} / {:.6} mm | {:.4} | {} of {} | {:.2} / {:.2} µm | {} µrad |",
            r.summary.max_position_error_mm,
            r.summary.rms_position_error_mm,
            per_step,
            grouped(rejected),
            grouped(tried),
            before * 1e6,
            all * 1e6,
            sig(orientation_difference(r, reference) * 1e6, 2),
        );
    }
    b.insert("solvers", t);
    let maxima: Vec<f64> = solvers
        .iter()
        .map(|(_, r)| r.summary.max_position_error_mm)
        .collect();
    let (lo, hi) = range(&maxima);
    let (before, all, at) = position_difference(k32, &m.dormand_prince, SOLVER_SPLIT_TIME);
    let first_um = {
        let a: Vec<Vec<f64>> = pose()[..3].iter().map(|n| k32.column(n)).collect();
        let b: Vec<Vec<f64>> = pose()[..3]
            .iter()
            .map(|n| m.dormand_prince.column(n))
            .collect();
        (0..k32.time.len().min(m.dormand_prince.time.len()))
            .find(|&k| {
                (0..3)
                    .map(|j| (a[j][k] - b[j][k]).powi(2))
                    .sum::<f64>()
                    .sqrt()
                    > 1e-6
            })
            .map(|k| k32.time[k])
    };
    let mass_k32 = k32.column("controller.chi_hat[10]");
    let mass_dp = m.dormand_prince.column("controller.chi_hat[10]");
    b.insert(
        "solver-agreement",
        format!(
            "The three plant solvers give the same tracking figures to {} µm (max position error {:.6} to {:.6} mm for the five runs of docs/model.md section 5); the default solver's and Dormand-Prince's Case B trajectories (both at the default tolerance) agree to {:.2} µm until t = {SOLVER_SPLIT_TIME} s and {:.2} µm overall",
            sig((hi - lo) * 1e3, 1), lo, hi, before * 1e6, all * 1e6
        ),
    );
    b.insert(
        "roundoff",
        format!(
            "Kutta 3(2) and Dormand-Prince, both at the default tolerance, differ by {:.2} µm in position before t = {SOLVER_SPLIT_TIME} s{}; later the closed loop is sensitive to round-off and they differ by up to {:.2} µm (at t = {:.1} s). That is not integration error: there the runs' mass estimates differ by up to {} kg ({} kg at the end); the terms |e_dot|^(gamma-1) of the law are not Lipschitz where a component of e_dot crosses 0. The tracking figures agree to {} µm (max position error {:.6} to {:.6} mm for the five runs above)",
            before * 1e6,
            match first_um {
                Some(t) => format!(" and first by more than 1 µm at t = {t:.1} s"),
                None => " and never by more than 1 µm".into(),
            },
            all * 1e6,
            at,
            sig(max_abs_difference(&mass_k32, &mass_dp), 2),
            sig((mass_k32.last().unwrap_or(&0.0) - mass_dp.last().unwrap_or(&0.0)).abs(), 1),
            sig((hi - lo) * 1e3, 1),
            lo,
            hi
        ),
    );

    // Jacobi against Gauss-Seidel (master/README.md).
    let (ja, jb) = (&m.case_a_jacobi.summary, &m.case_b_jacobi.summary);
    let mut t = String::from("\n| | Gauss-Seidel | Jacobi |\n|---|---|---|\n");
    let _ = writeln!(
        t,
        "| max position tracking error | {:.4} mm (t = {:.3} s) | {:.4} mm (t = {:.3} s) |",
        tb.max_position_error_mm,
        tb.max_position_error_time,
        jb.max_position_error_mm,
        jb.max_position_error_time
    );
    let _ = writeln!(
        t,
        "| RMS position tracking error | {:.4} mm | {:.4} mm |",
        tb.rms_position_error_mm, jb.rms_position_error_mm
    );
    let _ = writeln!(
        t,
        "| max orientation tracking error | {:.5} deg | {:.5} deg |",
        tb.max_orientation_error_deg, jb.max_orientation_error_deg
    );
    let _ = writeln!(
        t,
        "| peak error after the attach / release | {:.4} / {:.4} mm | {:.4} / {:.4} mm |",
        peak_after(tb, "attach"),
        peak_after(tb, "release"),
        peak_after(jb, "attach"),
        peak_after(jb, "release")
    );
    let _ = writeln!(
        t,
        "| tension saturation steps | {} | {} |",
        tb.saturation_steps, jb.saturation_steps
    );
    let _ = writeln!(
        t,
        "| mean tension change per step | {:.3} N | {:.3} N |",
        tb.mean_tension_change_n, jb.mean_tension_change_n
    );
    b.insert("jacobi", t);
    let (gs_b, j_b) = (&m.case_b_tuned, &m.case_b_jacobi);
    let n = gs_b.time.len().min(j_b.time.len());
    let (mut dp_max, mut dp_at, mut dp_sq, mut da_max, mut da_sq) = (0.0f64, 0.0, 0.0, 0.0f64, 0.0);
    let mut first_diff = None;
    let mut max_20 = 0.0f64;
    let cols: Vec<(Vec<f64>, Vec<f64>)> = pose()
        .iter()
        .map(|c| (gs_b.column(c), j_b.column(c)))
        .collect();
    for k in 0..n {
        let d: Vec<f64> = cols.iter().map(|(a, b)| a[k] - b[k]).collect();
        if first_diff.is_none() && d.iter().any(|x| *x != 0.0) {
            first_diff = Some(gs_b.time[k]);
        }
        let dp = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let da = d[3..].iter().fold(0.0f64, |a, x| a.max(x.abs()));
        if dp > dp_max {
            dp_max = dp;
            dp_at = gs_b.time[k];
        }
        dp_sq += dp * dp;
        da_max = da_max.max(da);
        da_sq += da * da;
        if gs_b.time[k] <= 20.0 {
            max_20 = d.iter().fold(max_20, |a, x| a.max(x.abs()));
        }
    }
    b.insert("jacobi-first-20s", format!("{} m", sig(max_20, 2)));
    b.insert(
        "jacobi-difference",
        format!(
            "Jacobi against Gauss-Seidel, platform position `|Δp|` over the run: max {:.3} mm (t = {:.2} s), RMS {:.3} mm; orientation max {} rad, RMS {} rad (largest angle difference at each point); the first point that differs is t = {} ms, the end of the first step over which the plant integrates a different torque (u(x_0) instead of u(x_1)); over the first 20 s the largest pose component differs by {} m. Case A, tuned: max / RMS position error {:.4} / {:.4} mm with Jacobi, {:.4} / {:.4} mm with Gauss-Seidel",
            dp_max * 1e3,
            dp_at,
            (dp_sq / n as f64).sqrt() * 1e3,
            sig(da_max, 2),
            sig((da_sq / n as f64).sqrt(), 2),
            first_diff.map_or("none".into(), |t| format!("{}", (t * 1e3).round())),
            sig(max_20, 2),
            ja.max_position_error_mm,
            ja.rms_position_error_mm,
            ta.max_position_error_mm,
            ta.rms_position_error_mm
        ),
    );

    // Worked numbers at x0 (docs/model.md section 5, docs/tuning.md).
    let a = &x0.inertia;
    let tau = &x0.time_constants;
    let tau_z = a[(2, 2)] / x0.damping[(2, 2)];
    b.insert(
        "x0-stiffness",
        format!(
            "\n  - Near rest each winch sees a viscous-like slope F_c / ε = {} N m s/rad.\n  - In operational space this is Jᵀ R⁻¹ (F_c/ε) R⁻¹ J: (F_c/ε) / r² ≈ {} N s/m along each cable direction.\n  - Vertically, summed over the cables with their directions (Σ û_z² = {} at x0), this is about {} N s/m (F_v included), against an equivalent vertical mass A_eq,zz ≈ {} kg ({} kg plus Σ û_z² × I_a / r² = {} × {} kg). The vertical time constant is therefore about {} ms.\n  - All six modes of A_eq⁻¹ Jᵀ R⁻¹ (F_c/ε + F_v) R⁻¹ J at x0 have time constants between {} and {} ms.\n",
            sig(x0.coulomb_slope, 3),
            sig(x0.cable_damping, 3),
            sig(x0.sum_uz2, 3),
            sig(x0.damping[(2, 2)], 2),
            sig(a[(2, 2)], 3),
            sig(x0.mass, 2),
            sig(x0.sum_uz2, 3),
            sig(x0.reflected_inertia, 3),
            sig(tau_z * 1e3, 2),
            sig(tau[0] * 1e3, 2),
            sig(tau[5] * 1e3, 3),
        ),
    );
    let sharp = &x0.time_constants_sharp;
    b.insert(
        "x0-stability",
        format!(
            "for the fastest mode at x0, explicit Euler's edge is 2τ ≈ {} ms and RK3's 2.51τ ≈ {} ms, and the modes move with the pose. A sharper ε makes it unstable: ε = {} rad/s divides every time constant by about {:.0} ({} to {} ms at x0)",
            sig(2.0 * tau[0] * 1e3, 3),
            sig(2.51 * tau[0] * 1e3, 3),
            cogiro::preset::DEFAULT_FRICTION_SPEED / 10.0,
            tau[0] / sharp[0],
            sig(sharp[0] * 1e3, 2),
            sig(sharp[5] * 1e3, 2),
        ),
    );
    b.insert("printed-a-eq", {
        let (lo, hi) = range(&x0.printed_translation);
        format!("{lo:.0} to {hi:.0} kg")
    });
    b.insert(
        "paper-case-a-max",
        format!("{:.0} mm", m.case_a_paper.summary.max_position_error_mm),
    );
    b.insert(
        "kutta3-limit",
        format!("{} ms", sig(x0.kutta3_limit * 1e3, 3)),
    );
    let diag: Vec<f64> = (0..3).map(|i| a[(i, i)]).collect();
    let (mlo, mhi) = range(&diag);
    b.insert("a-eq-translation", format!("{:.0} to {:.0} kg", mlo, mhi));
    let omega_h: Vec<f64> = (0..3)
        .map(|i| (m.tuned_k1[i] / a[(i, i)]).sqrt() * 1e-3)
        .collect();
    let (wlo, whi) = range(&omega_h);
    b.insert("sqrt-k1-h", format!("{} to {}", sig(wlo, 2), sig(whi, 2)));
    b.insert(
        "reflected-inertia",
        format!("{} kg", sig(x0.reflected_inertia, 2)),
    );

    // The gain experiments of docs/tuning.md.
    b.insert(
        "k2-3x",
        format!(
            "{} N per step, max error {} mm in Case B",
            sig(m.k2_3x.summary.mean_tension_change_n, 2),
            sig(m.k2_3x.summary.max_position_error_mm, 3)
        ),
    );
    let chatter = &m.first_lambda_2e6;
    let tension: Vec<Vec<f64>> = elements("plant.tension", 8)
        .iter()
        .map(|c| chatter.column(c))
        .collect();
    let mut changes: Vec<f64> = Vec::new();
    for col in &tension {
        changes.extend(col.windows(2).map(|w| (w[1] - w[0]).abs()));
    }
    changes.sort_by(f64::total_cmp);
    let q999 = changes
        .get(((changes.len() as f64) * 0.999) as usize)
        .copied()
        .unwrap_or(f64::NAN);
    b.insert(
        "k2-100x",
        format!(
            "{:.1} N per 1 ms step on average (99.9 % quantile {:.0} N)",
            chatter.summary.mean_tension_change_n, q999
        ),
    );
    b.insert("tuned-change", format!("{:.3} N", tb.mean_tension_change_n));
    let carried = |r: &Run| {
        let s = &r.summary;
        let a = recovery(s, "attach").map_or(f64::NAN, |c| c.time);
        let rel = recovery(s, "release").map_or(f64::NAN, |c| c.time);
        (a, rel)
    };
    let l200 = &m.lambda_200;
    let mass200 = l200.column("controller.chi_hat[10]");
    let rec = |s: &Summary, kind: &str| match recovery(s, kind).and_then(|c| c.recovery_time) {
        Some(0.0) => "never above 1 mm".to_string(),
        Some(t) => format!("back below 1 mm for good {t:.2} s after it"),
        None => "not back below 1 mm within 2 s".to_string(),
    };
    b.insert(
        "lambda-200",
        format!(
            "M_hat goes {:.1} -> {:.1} kg over Case B, true 79 kg then 200 kg with the payload: the payload is held by K1 alone, the error peaking at {:.2} mm after the attach, {}",
            mass200.first().copied().unwrap_or(f64::NAN),
            mass200.last().copied().unwrap_or(f64::NAN),
            peak_after(&l200.summary, "attach"),
            rec(&l200.summary, "attach")
        ),
    );
    b.insert(
        "first-attach",
        format!("{:.2} mm", peak_after(&m.first_b.summary, "attach")),
    );
    let (ta_b, tr_b) = carried(k32);
    let mhat = |from: f64, to: f64| range(&window(k32, "controller.chi_hat[10]", from, to));
    let mx = range(&window(k32, "controller.chi_hat[7]", ta_b + 0.5, tr_b));
    let (c_lo, c_hi) = mhat(ta_b + 0.5, tr_b);
    let (after_lo, after_hi) = mhat(tr_b + 0.5, k32.summary.stop);
    let torque: Vec<Vec<f64>> = elements("controller.torque", 8)
        .iter()
        .map(|c| k32.column(c))
        .collect();
    let (mut calm, mut near) = (0.0f64, 0.0f64);
    for k in 1..k32.time.len() {
        let t = k32.time[k];
        let d = torque
            .iter()
            .map(|c| (c[k] - c[k - 1]).abs())
            .fold(0.0, f64::max);
        let close = [ta_b, tr_b].iter().any(|c| t > *c && t <= c + 0.2);
        if close {
            near = near.max(d);
        } else {
            calm = calm.max(d);
        }
    }
    b.insert(
        "lambda-2e6",
        format!(
            "M_hat goes {:.0} -> {:.0} kg in the first 5 s, to {:.0} kg 0.5 s after the attach and {:.0}-{:.0} kg while carrying the payload (true 200), back to {:.0} kg 0.5 s after the release and {:.0}-{:.0} kg afterwards (true 79); MX goes to {:.0}..{:.0} kg m with the payload (true -28). The torques change by at most {:.2} N m per 1 ms step, except in the 0.2 s after each load change (up to {:.1} N m, the load step itself)",
            value_at(k32, "controller.chi_hat[10]", 0.0),
            value_at(k32, "controller.chi_hat[10]", 5.0),
            value_at(k32, "controller.chi_hat[10]", ta_b + 0.5),
            c_lo,
            c_hi,
            value_at(k32, "controller.chi_hat[10]", tr_b + 0.5),
            after_lo,
            after_hi,
            mx.1,
            mx.0,
            calm,
            near
        ),
    );
    let l2e5 = &m.first_lambda_2e5.summary;
    b.insert(
        "lambda-2e5",
        format!(
            "peak {:.2} mm, {}",
            peak_after(l2e5, "attach"),
            rec(l2e5, "attach")
        ),
    );
    let mut t = String::from("\n| gains | case | max / RMS position error | max orientation error | plant tensions | saturations | after the attach | after the release | mean tension change per step |\n|---|---|---|---|---|---|---|---|---|\n");
    let history = [
        (
            "K1 = 3000 x, K2 = 100 x, Lambda_MS = Lambda_M = 200",
            "A",
            &m.first_a.summary,
        ),
        (
            "K1 = 3000 x, K2 = 100 x, Lambda_MS = Lambda_M = 200",
            "B",
            &m.first_b.summary,
        ),
        (
            "K1 = 3000 x, K2 = 100 x, Lambda_MS = Lambda_M = 2e5",
            "B",
            l2e5,
        ),
        (
            "K1 = 3000 x, K2 = 100 x, Lambda_MS = Lambda_M = 2e6",
            "B",
            &chatter.summary,
        ),
    ];
    for (gains, case, s) in history {
        let change = |kind: &str| match recovery(s, kind) {
            Some(c) => format!("peak {:.2} mm, {}", c.peak_error_mm, rec(s, kind)),
            None => "-".into(),
        };
        let _ = writeln!(
            t,
            "| {gains} | {case} | {:.3} / {:.3} mm | {:.4} deg | {:.1} .. {:.1} N | {} | {} | {} | {:.2} N |",
            s.max_position_error_mm,
            s.rms_position_error_mm,
            s.max_orientation_error_deg,
            s.tension_min,
            s.tension_max,
            s.saturation_steps,
            change("attach"),
            change("release"),
            s.mean_tension_change_n
        );
    }
    b.insert("history", t);

    // The controller comparison (docs/comparison.md).
    let c = &m.comparison;
    b.insert("comparison", compare::table(c));
    let mut t = String::new();
    let peak = |name: &str, mass: f64, kind: &str| {
        peak_after(compared(c, name, Case::B, Some(mass)), kind)
    };
    for mass in [compare::PAPER_PAYLOAD, 180.0] {
        let (adaptive, frozen) = (
            compared(c, ADAPTIVE, Case::B, Some(mass)),
            compared(c, FROZEN, Case::B, Some(mass)),
        );
        let _ = write!(
            t,
            "{}with {mass:.0} kg, the error peak after the attach is {} mm with adaptation and {} mm without ({:.1} times less), after the release {} and {} mm ({:.1} times less); over the whole run, max {} and {} mm, RMS {} and {} mm",
            if t.is_empty() { "" } else { "; " },
            sig(peak(ADAPTIVE, mass, "attach"), 3),
            sig(peak(FROZEN, mass, "attach"), 3),
            peak(FROZEN, mass, "attach") / peak(ADAPTIVE, mass, "attach"),
            sig(peak(ADAPTIVE, mass, "release"), 3),
            sig(peak(FROZEN, mass, "release"), 3),
            peak(FROZEN, mass, "release") / peak(ADAPTIVE, mass, "release"),
            sig(adaptive.max_position_error_mm, 3),
            sig(frozen.max_position_error_mm, 3),
            sig(adaptive.rms_position_error_mm, 3),
            sig(frozen.rms_position_error_mm, 3),
        );
    }
    b.insert("comparison-adaptation", t);
    let mut t = String::new();
    for (label, case, mass) in [
        ("Case A", Case::A, None),
        ("Case B with 121 kg", Case::B, Some(compare::PAPER_PAYLOAD)),
    ] {
        let (terminal, linear) = (
            compared(c, FROZEN, case, mass),
            compared(c, LINEAR_SURFACE, case, mass),
        );
        let _ = write!(
            t,
            "{}{label}: max error {} mm (terminal) and {} mm (linear), {}",
            if t.is_empty() { "" } else { "; " },
            sig(terminal.max_position_error_mm, 3),
            sig(linear.max_position_error_mm, 3),
            rms_change_saturations(terminal, linear),
        );
    }
    b.insert("comparison-terminal", t);
    b.insert(
        "comparison-realistic",
        compare::table(&m.comparison_realistic),
    );
    let r = &m.comparison_realistic;
    let on = |name: &str, row: &str| -> &Summary {
        r.iter()
            .find(|o| o.cell.controller.name == name && o.cell.row.name == row)
            .and_then(|o| o.result.as_ref().ok())
            .expect("comparison_realistic checked that the named runs ran")
    };
    let mut t = String::new();
    for row in REALISTIC_COMPARISON_ROWS {
        let (adaptive, frozen, linear) = (
            on(ELASTIC, row),
            on(ELASTIC_FROZEN, row),
            on(ELASTIC_LINEAR_SURFACE, row),
        );
        let _ = write!(
            t,
            "{}{row}: with adaptation RMS {} mm, without {} mm ({:.1} times less), max {} and {} mm (attach peak {} and {} mm); the terminal surface without adaptation against the linear one: max {} and {} mm, {}",
            if t.is_empty() { "" } else { "; " },
            sig(adaptive.rms_position_error_mm, 3),
            sig(frozen.rms_position_error_mm, 3),
            frozen.rms_position_error_mm / adaptive.rms_position_error_mm,
            sig(adaptive.max_position_error_mm, 3),
            sig(frozen.max_position_error_mm, 3),
            sig(peak_after(adaptive, "attach"), 3),
            sig(peak_after(frozen, "attach"), 3),
            sig(frozen.max_position_error_mm, 3),
            sig(linear.max_position_error_mm, 3),
            rms_change_saturations(frozen, linear),
        );
    }
    b.insert("comparison-realistic-answers", t);

    // The realistic robot (docs/realistic.md).
    b.insert("realistic", compare::table(&m.realistic));
    b
}

/// What [`rewrite`] changed in one block.
#[derive(Clone, Debug, PartialEq)]
pub struct BlockChange {
    pub name: String,
    pub old: String,
    pub new: String,
}

/// `text` with every block replaced by its rendering, and the blocks whose
/// text changed. An error names a block without rendering, a block without
/// its end marker, or a nested block; `source` names the document.
pub fn rewrite(
    text: &str,
    blocks: &BTreeMap<&str, String>,
    source: &str,
) -> Result<(String, Vec<BlockChange>)> {
    const OPEN: &str = "<!-- results:";
    let mut out = String::with_capacity(text.len());
    let mut changes = Vec::new();
    let mut rest = text;
    while let Some(start) = rest.find(OPEN) {
        let line = text[..text.len() - rest.len() + start]
            .matches('\n')
            .count()
            + 1;
        let after = &rest[start + OPEN.len()..];
        let close = after.find(" -->").ok_or_else(|| {
            Error::InvalidArgument(format!(
                "{source}:{line}: unterminated '<!-- results:' marker"
            ))
        })?;
        let name = &after[..close];
        let body_start = start + OPEN.len() + close + " -->".len();
        let end_marker = format!("<!-- /results:{name} -->");
        let body_len = rest[body_start..].find(&end_marker).ok_or_else(|| {
            Error::InvalidArgument(format!(
                "{source}:{line}: block '{name}' has no end marker '{end_marker}'"
            ))
        })?;
        let old = &rest[body_start..body_start + body_len];
        if old.contains(OPEN) {
            return Err(Error::InvalidArgument(format!(
                "{source}:{line}: block '{name}' holds another block"
            )));
        }
        let new = blocks.get(name).ok_or_else(|| {
            Error::InvalidArgument(format!(
                "{source}:{line}: unknown results block '{name}' (known: {})",
                blocks.keys().copied().collect::<Vec<_>>().join(", ")
            ))
        })?;
        out.push_str(&rest[..body_start]);
        out.push_str(new);
        out.push_str(&end_marker);
        if old != new {
            changes.push(BlockChange {
                name: name.to_owned(),
                old: old.to_owned(),
                new: new.clone(),
            });
        }
        rest = &rest[body_start + body_len + end_marker.len()..];
    }
    out.push_str(rest);
    Ok((out, changes))
}

/// The changes of one document.
#[derive(Clone, Debug)]
pub struct DocumentChanges {
    pub path: PathBuf,
    pub changes: Vec<BlockChange>,
}

impl std::fmt::Display for DocumentChanges {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for c in &self.changes {
            writeln!(f, "{}, block '{}':", self.path.display(), c.name)?;
            for l in c.old.lines() {
                writeln!(f, "- {l}")?;
            }
            for l in c.new.lines() {
                writeln!(f, "+ {l}")?;
            }
        }
        Ok(())
    }
}

/// Measures everything and brings the [`DOCUMENTS`] under `root` up to
/// date: rewrites them (`check` false) or leaves them as they are (`check`
/// true). Returns the documents whose blocks differed from the fresh run.
/// A rendered block that no document holds is an error (a figure lost).
pub fn update(root: &Path, fmus: &Fmus, check: bool) -> Result<Vec<DocumentChanges>> {
    update_with(root, &measure(fmus)?, check)
}

/// Every block's text from fresh runs on `fmus` ([`render`]).
pub fn measure(fmus: &Fmus) -> Result<BTreeMap<&'static str, String>> {
    Ok(render(&Measurement::run(fmus)?, &StiffnessAtX0::compute()))
}

/// [`update`] with the blocks already rendered.
pub fn update_with(
    root: &Path,
    blocks: &BTreeMap<&str, String>,
    check: bool,
) -> Result<Vec<DocumentChanges>> {
    let mut used: Vec<String> = Vec::new();
    let mut rewritten = Vec::new();
    let mut out = Vec::new();
    for doc in DOCUMENTS {
        let path = root.join(doc);
        let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
        let (new, changes) = rewrite(&text, blocks, doc)?;
        let mut rest = text.as_str();
        while let Some(i) = rest.find("<!-- results:") {
            let name: String = rest[i + 13..].chars().take_while(|c| *c != ' ').collect();
            used.push(name);
            rest = &rest[i + 13..];
        }
        if !changes.is_empty() {
            rewritten.push((path.clone(), new));
            out.push(DocumentChanges { path, changes });
        }
    }
    let unused: Vec<&str> = blocks
        .keys()
        .copied()
        .filter(|k| !used.iter().any(|u| u == k))
        .collect();
    if !unused.is_empty() {
        return Err(Error::InvalidArgument(format!(
            "no document holds the results block(s) {}",
            unused.join(", ")
        )));
    }
    if !check {
        for (path, text) in rewritten {
            std::fs::write(&path, text).map_err(|e| Error::io(&path, e))?;
        }
    }
    Ok(out)
}

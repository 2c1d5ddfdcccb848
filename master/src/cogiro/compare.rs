//! `cosim compare`: controllers side by side on the same plant (issue 19).
//!
//! A matrix of runs through this master, in parallel (one thread per job,
//! each run on its own FMU instances): every controller of a list
//! ([`load_controllers`], `presets/controllers.txt`: one `name = preset file`
//! line per controller) x Case A / Case B x payload mass x parameter
//! uncertainty x plant option row (a scenario preset, see
//! [`scenario::ScenarioPreset`](super::scenario::ScenarioPreset)).
//!
//! - **Payload mass** m (Case B only; Case A carries none and runs once): the
//!   plant's `payload_chi_p` is `chi_p + (chi_PL - chi_PNL) m / 121 kg`, the
//!   paper's 121 kg payload's inertial contribution scaled by the mass (the
//!   model of scripts/sweep.py).
//! - **Parameter uncertainty** (scripts/sweep.py's model): sample 0 is the
//!   nominal plant; sample k >= 1 multiplies the plant's `chi_p` and the winch
//!   parameters `Ia`, `Fv`, `Fc` element-wise by `1 + u U(-1, 1)`, drawn from
//!   a generator seeded with `seed` and k (the same draws on every machine;
//!   not numpy's stream, so not the sweep's numbers).
//! - A run that fails is a result: "failed at t = ... s: ..." in place of its
//!   figures.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use cogiro::preset::{cogiro_platform, cogiro_platform_with_payload, cogiro_winches};

use super::scenario::{self, Case, GainPreset, Scenario, ScenarioPreset};
use super::summary::Summary;
use crate::engine::{Error, Result, VarRef};

/// The paper's payload mass (Table 2: 200 kg with it, 79 kg without) \[kg\].
pub const PAPER_PAYLOAD: f64 = 121.0;
/// The payload masses of the matrix \[kg\].
pub const PAYLOAD_MASSES: [f64; 4] = [0.0, 60.0, 121.0, 180.0];

/// One controller: a name and the preset file of its parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    pub name: String,
    pub preset: PathBuf,
}

/// The controllers of a list file: lines `name = preset file` (the path
/// relative to the workspace, see [`scenario::workspace_path`]), `#`
/// comments. An error names the line.
pub fn load_controllers(path: &Path) -> Result<Vec<Controller>> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let mut out = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let (name, file) = line
            .split_once('=')
            .map(|(a, b)| (a.trim(), b.trim()))
            .filter(|(a, b)| !a.is_empty() && !b.is_empty())
            .ok_or_else(|| {
                Error::InvalidArgument(format!(
                    "{}:{}: expected 'name = preset file', got '{line}'",
                    path.display(),
                    i + 1
                ))
            })?;
        let preset = scenario::workspace_path(file);
        if !preset.exists() {
            return Err(Error::InvalidArgument(format!(
                "{}:{}: controller '{name}': no preset file '{file}'",
                path.display(),
                i + 1
            )));
        }
        out.push(Controller {
            name: name.to_owned(),
            preset,
        });
    }
    if out.is_empty() {
        return Err(Error::InvalidArgument(format!(
            "{}: no controller listed",
            path.display()
        )));
    }
    Ok(out)
}

/// The controllers of `controllers` named `names`, in that order; an error
/// names one that is not there (`list` names the list in it).
pub fn select(controllers: &[Controller], names: &[&str], list: &Path) -> Result<Vec<Controller>> {
    names
        .iter()
        .map(|name| {
            controllers
                .iter()
                .find(|c| c.name == *name)
                .cloned()
                .ok_or_else(|| {
                    Error::InvalidArgument(format!(
                        "{}: no controller '{name}' (listed: {})",
                        list.display(),
                        controllers
                            .iter()
                            .map(|c| c.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ))
                })
        })
        .collect()
}

/// A plant option row: a name and the scenario preset it applies (none for
/// the rigid default).
#[derive(Clone, Debug)]
pub struct Row {
    pub name: String,
    pub scenario: Option<ScenarioPreset>,
}

impl Row {
    /// The default plant: rigid cables, the pose fed back, no sensors.
    pub fn rigid() -> Row {
        Row {
            name: "rigid".into(),
            scenario: None,
        }
    }

    /// The rows of the realistic-robot table (docs/realistic.md, `--row
    /// realistic`): each cable model of [`CABLE_MODELS`] x each feedback of
    /// [`FEEDBACKS`] x sensors off / on (on: every line of [`SENSORS`] for the
    /// sensors FMU), named "cables, feedback[, sensors]".
    pub fn realistic() -> Result<Vec<Row>> {
        let path = scenario::workspace_path(SENSORS);
        let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
        let sensors: String = text
            .lines()
            .map(|l| l.split('#').next().unwrap_or("").trim())
            .filter(|l| !l.is_empty())
            .map(|l| format!("sensors.{l}\n"))
            .collect();
        let mut rows = Vec::new();
        for (cables, code) in CABLE_MODELS {
            for (feedback, lines) in FEEDBACKS {
                for with_sensors in [false, true] {
                    let mut name = format!("{cables}, {feedback}");
                    let mut text = format!("plant.cable_model = {code}\n{lines}\n");
                    if with_sensors {
                        name.push_str(", sensors");
                        text.push_str(&sensors);
                    }
                    rows.push(Row {
                        scenario: Some(ScenarioPreset::parse(&text, &name)?),
                        name,
                    });
                }
            }
        }
        Ok(rows)
    }

    /// A row from a scenario preset file, named after its stem.
    pub fn load(path: &Path) -> Result<Row> {
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scenario".into());
        Ok(Row {
            name,
            scenario: Some(ScenarioPreset::load(path)?),
        })
    }
}

/// The cable models of [`Row::realistic`]: name and `plant.cable_model`.
pub const CABLE_MODELS: [(&str, i32); 3] = [("rigid", 0), ("elastic", 1), ("sagging", 2)];
/// The feedbacks of [`Row::realistic`]: name and the controller's lines.
pub const FEEDBACKS: [(&str, &str); 3] = [
    ("pose", "controller.feedback = 0"),
    ("encoders", "controller.feedback = 1"),
    (
        "encoders + compensation",
        "controller.feedback = 1\ncontroller.stretch_compensation = true",
    ),
];
/// The sensors of [`Row::realistic`]'s rows with sensors: a preset of the
/// sensors FMU, relative to the workspace.
pub const SENSORS: &str = "presets/sensors.txt";

/// The axes of a matrix.
#[derive(Clone, Debug)]
pub struct Matrix {
    pub controllers: Vec<Controller>,
    pub cases: Vec<Case>,
    /// Payload masses of Case B \[kg\].
    pub masses: Vec<f64>,
    /// Relative uncertainty u of the perturbed samples.
    pub uncertainty: f64,
    /// Perturbed samples besides the nominal plant (sample 0).
    pub samples: usize,
    pub seed: u64,
    pub rows: Vec<Row>,
    /// Stop time \[s\] (`None`: the task's end + 2 s).
    pub stop: Option<f64>,
}

/// The controller list of the comparison, relative to the workspace.
pub const CONTROLLERS: &str = "presets/controllers.txt";
/// The relative parameter uncertainty u of the perturbed samples.
pub const UNCERTAINTY: f64 = 0.2;
/// The seed of the perturbed samples.
pub const SEED: u64 = 1;

impl Matrix {
    /// The comparison of docs/comparison.md: every controller of
    /// `controllers`, Case A and Case B with each of [`PAYLOAD_MASSES`], the
    /// nominal plant (no perturbed sample) with rigid cables, to the end of
    /// the task + 2 s.
    pub fn standard(controllers: Vec<Controller>) -> Matrix {
        Matrix {
            controllers,
            cases: vec![Case::A, Case::B],
            masses: PAYLOAD_MASSES.to_vec(),
            uncertainty: UNCERTAINTY,
            samples: 0,
            seed: SEED,
            rows: vec![Row::rigid()],
            stop: None,
        }
    }

    /// The realistic-robot table of docs/realistic.md: every controller of
    /// `controllers`, Case B with the paper's payload, the nominal plant,
    /// every row of [`Row::realistic`], to the end of the task + 2 s.
    pub fn realistic(controllers: Vec<Controller>) -> Result<Matrix> {
        Ok(Matrix {
            controllers,
            cases: vec![Case::B],
            masses: vec![PAPER_PAYLOAD],
            uncertainty: UNCERTAINTY,
            samples: 0,
            seed: SEED,
            rows: Row::realistic()?,
            stop: None,
        })
    }
}

/// One run of the matrix.
#[derive(Clone, Debug)]
pub struct Cell {
    pub controller: Controller,
    pub case: Case,
    /// Payload mass \[kg\] (`None` in Case A).
    pub mass: Option<f64>,
    /// 0 = nominal plant, k >= 1 = the k-th perturbed sample.
    pub sample: usize,
    pub row: Row,
}

/// A run's outcome: its summary, or where and why it failed.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub cell: Cell,
    pub result: std::result::Result<Summary, String>,
}

impl Matrix {
    /// Every cell: controllers, then rows, then cases (Case A once, Case B
    /// per mass), then samples.
    pub fn cells(&self) -> Vec<Cell> {
        let mut cells = Vec::new();
        for c in &self.controllers {
            for row in &self.rows {
                for &case in &self.cases {
                    let masses: Vec<Option<f64>> = match case {
                        Case::A => vec![None],
                        Case::B => self.masses.iter().map(|&m| Some(m)).collect(),
                    };
                    for mass in masses {
                        for sample in 0..=self.samples {
                            cells.push(Cell {
                                controller: c.clone(),
                                case,
                                mass,
                                sample,
                                row: row.clone(),
                            });
                        }
                    }
                }
            }
        }
        cells
    }
}

/// SplitMix64 (the core's, `cogiro::sensors::splitmix64_nth`) read in
/// sequence: a small, fixed, seedable generator (the draws must not depend
/// on a crate's version).
struct SplitMix {
    seed: u64,
    drawn: u64,
}

impl SplitMix {
    fn new(seed: u64) -> Self {
        Self { seed, drawn: 0 }
    }

    /// Uniform in \[-1, 1).
    fn symmetric(&mut self) -> f64 {
        self.drawn += 1;
        (cogiro::sensors::splitmix64_nth(self.seed, self.drawn) >> 11) as f64 / (1u64 << 53) as f64
            * 2.0
            - 1.0
    }
}

/// The plant start values of a payload mass and a sample: `chi_p`,
/// `payload_chi_p`, and for a perturbed sample `Ia`, `Fv`, `Fc`
/// (see the module documentation).
pub fn plant_values(
    mass: Option<f64>,
    sample: usize,
    uncertainty: f64,
    seed: u64,
) -> Vec<(String, f64)> {
    let chi_p = cogiro_platform().0;
    let chi_pl = cogiro_platform_with_payload().0;
    let w = cogiro_winches();
    let mut rng = SplitMix::new(seed.wrapping_mul(0x1000_0001).wrapping_add(sample as u64));
    let mut factor = |n: usize| -> Vec<f64> {
        (0..n)
            .map(|_| {
                if sample == 0 {
                    1.0
                } else {
                    1.0 + uncertainty * rng.symmetric()
                }
            })
            .collect()
    };
    let mut out = Vec::new();
    let f = factor(10);
    let chi: Vec<f64> = (0..10).map(|j| chi_p[j] * f[j]).collect();
    if sample > 0 {
        out.extend((0..10).map(|j| (format!("chi_p[{}]", j + 1), chi[j])));
    }
    if let Some(m) = mass {
        let scale = m / PAPER_PAYLOAD;
        out.extend((0..10).map(|j| {
            (
                format!("payload_chi_p[{}]", j + 1),
                chi[j] + (chi_pl[j] - chi_p[j]) * scale,
            )
        }));
    }
    if sample > 0 {
        for (name, nominal) in [("Ia", &w.inertia), ("Fv", &w.viscous), ("Fc", &w.coulomb)] {
            let f = factor(8);
            out.extend((0..8).map(|i| (format!("{name}[{}]", i + 1), nominal[i] * f[i])));
        }
    }
    out
}

/// The scenario of a cell on these FMUs.
pub fn scenario_of(cell: &Cell, m: &Matrix, fmus: &super::docs::Fmus) -> Result<Scenario> {
    let mut s = Scenario::new(cell.case, GainPreset::File(cell.controller.preset.clone()));
    s.plant_fmu = fmus.plant.clone();
    s.controller_fmu = fmus.controller.clone();
    s.fmu_logging = false;
    s.record_every = usize::MAX;
    s.stop = m.stop;
    if let Some(sc) = &cell.row.scenario {
        s.apply_scenario(sc)?;
    }
    for (name, v) in plant_values(cell.mass, cell.sample, m.uncertainty, m.seed) {
        s.sets.push((
            VarRef {
                instance: "plant".into(),
                var: name,
            },
            format!("{v:e}"),
        ));
    }
    Ok(s)
}

/// Runs one cell; a failure is described, not raised.
pub fn run_cell(cell: &Cell, m: &Matrix, fmus: &super::docs::Fmus) -> Outcome {
    let result = scenario_of(cell, m, fmus).and_then(|s| scenario::run(&s));
    let result = match result {
        Ok(r) => {
            let mut summary = r.summary;
            summary.preset = cell.controller.name.clone();
            Ok(summary)
        }
        Err(Error::Stopped { error, time, .. }) => {
            Err(format!("failed at t = {time:.3} s: {error}"))
        }
        Err(e) => Err(format!("failed before the first step: {e}")),
    };
    Outcome {
        cell: cell.clone(),
        result,
    }
}

/// Runs every cell of `m` on `jobs` threads (at least 1); the outcomes in
/// the order of [`Matrix::cells`]. `progress` is called after each run with
/// the number done.
pub fn run_matrix(
    m: &Matrix,
    fmus: &super::docs::Fmus,
    jobs: usize,
    progress: impl Fn(usize, usize, &Outcome) + Sync,
) -> Vec<Outcome> {
    let cells = m.cells();
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Outcome>>> = Mutex::new(vec![None; cells.len()]);
    std::thread::scope(|scope| {
        for _ in 0..jobs.max(1).min(cells.len().max(1)) {
            scope.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::SeqCst);
                let Some(cell) = cells.get(k) else { break };
                let outcome = run_cell(cell, m, fmus);
                let n = done.fetch_add(1, Ordering::SeqCst) + 1;
                progress(n, cells.len(), &outcome);
                if let Ok(mut r) = results.lock() {
                    r[k] = Some(outcome);
                }
            });
        }
    });
    results
        .into_inner()
        .unwrap_or_default()
        .into_iter()
        .map(|o| o.expect("every cell ran"))
        .collect()
}

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |v| format!("{v}"))
}

/// The CSV header of [`csv`].
pub const CSV_COLUMNS: &str = "controller,row,case,payload_kg,sample,uncertainty,seed,status,max_error_mm,rms_error_mm,max_orientation_deg,max_estimate_error_mm,tension_min_n,tension_max_n,saturation_steps,slack_steps,mean_tension_change_n,control_effort_j,attach_peak_mm,attach_recovery_s,release_peak_mm,release_recovery_s,stop_s,wall_s";

/// Every outcome as one CSV line (a failed run: its status, empty figures).
pub fn csv(outcomes: &[Outcome], m: &Matrix) -> String {
    let mut out = String::from(CSV_COLUMNS);
    out.push('\n');
    for o in outcomes {
        let c = &o.cell;
        let _ = write!(
            out,
            "{},{},{},{},{},{},{},",
            c.controller.name,
            c.row.name,
            c.case,
            opt(c.mass),
            c.sample,
            m.uncertainty,
            m.seed
        );
        match &o.result {
            Ok(s) => {
                let change = |kind: &str| {
                    s.load_changes
                        .iter()
                        .find(|l| l.kind == kind)
                        .map_or(",".to_string(), |l| {
                            format!("{},{}", l.peak_error_mm, opt(l.recovery_time))
                        })
                };
                let _ = writeln!(
                    out,
                    "ok,{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                    s.max_position_error_mm,
                    s.rms_position_error_mm,
                    s.max_orientation_error_deg,
                    opt(s.max_estimate_error_mm),
                    s.tension_min,
                    s.tension_max,
                    s.saturation_steps,
                    s.slack_steps,
                    s.mean_tension_change_n,
                    opt(s.control_effort_j),
                    change("attach"),
                    change("release"),
                    s.stop,
                    s.wall_time_s
                );
            }
            Err(e) => {
                let _ = writeln!(out, "\"{}\",,,,,,,,,,,,,,,,", e.replace('"', "'"));
            }
        }
    }
    out
}

/// "peak P mm, back below 1 mm after T s" of a load change, "-" without.
fn load_change(s: &Summary, kind: &str) -> String {
    match s.load_changes.iter().find(|l| l.kind == kind) {
        None => "-".into(),
        Some(l) => match l.recovery_time {
            Some(0.0) => format!("{:.3} mm, never above 1 mm", l.peak_error_mm),
            Some(t) => format!("{:.3} mm, {t:.2} s", l.peak_error_mm),
            None => format!("{:.3} mm, not within 2 s", l.peak_error_mm),
        },
    }
}

/// The outcomes as a Markdown table, one line per run (the sample column
/// only when there are perturbed samples, the row column only with rows
/// besides the rigid default).
pub fn table(outcomes: &[Outcome]) -> String {
    let samples = outcomes.iter().any(|o| o.cell.sample > 0);
    let rows = outcomes.iter().any(|o| o.cell.row.name != "rigid");
    let mut head = String::from("| controller |");
    if rows {
        head.push_str(" plant |");
    }
    head.push_str(" case | payload |");
    if samples {
        head.push_str(" sample |");
    }
    head.push_str(" max / RMS true-pose error | max orientation error | plant tensions | saturations | slack steps | tension change per step | control effort | attach: peak, recovery | release: peak, recovery |\n");
    let columns = head.matches('|').count() - 1;
    let mut t = String::from("\n");
    t.push_str(&head);
    t.push('|');
    t.push_str(&"---|".repeat(columns));
    t.push('\n');
    for o in outcomes {
        let c = &o.cell;
        let _ = write!(t, "| {} |", c.controller.name);
        if rows {
            let _ = write!(t, " {} |", c.row.name);
        }
        let _ = write!(
            t,
            " {} | {} |",
            if c.case == Case::A { "A" } else { "B" },
            c.mass.map_or("-".into(), |m| format!("{m:.0} kg"))
        );
        if samples {
            let _ = write!(t, " {} |", c.sample);
        }
        match &o.result {
            Ok(s) => {
                let _ = writeln!(
                    t,
                    " {:.3} / {:.3} mm | {:.4} deg | {:.1} .. {:.1} N | {} | {} | {:.3} N | {:.0} J | {} | {} |",
                    s.max_position_error_mm,
                    s.rms_position_error_mm,
                    s.max_orientation_error_deg,
                    s.tension_min,
                    s.tension_max,
                    s.saturation_steps,
                    s.slack_steps,
                    s.mean_tension_change_n,
                    s.control_effort_j.unwrap_or(f64::NAN),
                    load_change(s, "attach"),
                    load_change(s, "release"),
                );
            }
            Err(e) => {
                // The status is enough here; runs.csv keeps the whole message.
                let short = e.split(" (last successful").next().unwrap_or(e);
                let short = short
                    .split(" at t = ")
                    .take(2)
                    .collect::<Vec<_>>()
                    .join(" at t = ");
                let _ = writeln!(t, " {} |{}", short.replace('|', "/"), " - |".repeat(8));
            }
        }
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::Preset;

    fn value(row: &Row, instance: &str, var: &str) -> Option<String> {
        let sc = row.scenario.as_ref()?;
        let (_, p) = sc.presets.iter().find(|(i, _)| i == instance)?;
        p.entries
            .iter()
            .find(|e| e.name == var)
            .map(|e| e.value.trim().to_string())
    }

    /// 3 cable models x 3 feedbacks x sensors off / on, each row setting
    /// what its name says, the sensors rows every line of presets/sensors.txt.
    #[test]
    fn the_realistic_rows_are_the_product_their_names_say() {
        let rows = Row::realistic().unwrap();
        assert_eq!(rows.len(), 18);
        let names: std::collections::BTreeSet<_> = rows.iter().map(|r| r.name.clone()).collect();
        assert_eq!(names.len(), 18, "names are unique");
        let sensors = Preset::load(scenario::workspace_path(SENSORS)).unwrap();
        for row in &rows {
            let code = CABLE_MODELS
                .iter()
                .find(|(n, _)| row.name.starts_with(&format!("{n},")))
                .unwrap()
                .1;
            assert_eq!(value(row, "plant", "cable_model"), Some(code.to_string()));
            let encoders = row.name.contains("encoders");
            assert_eq!(
                value(row, "controller", "feedback"),
                Some(if encoders { "1" } else { "0" }.into()),
                "{}",
                row.name
            );
            assert_eq!(
                value(row, "controller", "stretch_compensation").is_some(),
                row.name.contains("compensation")
            );
            let with_sensors = row.name.ends_with(", sensors");
            assert_eq!(row.scenario.as_ref().unwrap().uses_sensors(), with_sensors);
            if with_sensors {
                for e in &sensors.entries {
                    assert_eq!(
                        value(row, "sensors", &e.name),
                        Some(e.value.trim().to_string())
                    );
                }
            }
        }
    }

    /// The draws are SplitMix64's sequence: its first output from seed 0 is
    /// 0xe220a8397b1dcdaf (Vigna's reference splitmix64.c), the second
    /// 0x6e789e6aa1b965f4.
    #[test]
    fn the_samples_draw_splitmix64_in_sequence() {
        let mut rng = SplitMix::new(0);
        for expected in [0xe220_a839_7b1d_cdaf_u64, 0x6e78_9e6a_a1b9_65f4] {
            let u = (expected >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
            assert_eq!(rng.symmetric(), u);
        }
    }

    #[test]
    fn select_keeps_the_order_asked_and_names_a_missing_controller() {
        let list = Path::new("list.txt");
        let c = |n: &str| Controller {
            name: n.into(),
            preset: PathBuf::from(format!("{n}.txt")),
        };
        let all = [c("a"), c("b"), c("c")];
        let picked = select(&all, &["c", "a"], list).unwrap();
        assert_eq!(picked, vec![c("c"), c("a")]);
        let e = select(&all, &["a", "z"], list).unwrap_err().to_string();
        assert!(
            e.contains("no controller 'z'") && e.contains("a, b, c"),
            "{e}"
        );
    }
}

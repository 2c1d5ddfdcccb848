//! The paper's two scenarios on the CoGiRo FMUs.
//!
//! - **Case A** (`case-a`): 20 % parametric uncertainty (the controller's
//!   estimate starts at its default 0.8 x the true no-load parameters), no
//!   payload (`plant.payload_enabled = false`).
//! - **Case B** (`case-b`): the same start estimate; the payload is attached at
//!   x3 and released at x6 (`plant.payload_enabled = true`, attach and release
//!   times = the plant's defaults, the trajectory's arrival times at x3 and x6).
//!
//! The gain preset is applied to the controller by variable name, the stop time
//! defaults to the controller's `trajectory_duration` + 2 s. The summary is
//! computed online from the [`summary::INPUTS`](super::summary::INPUTS), read
//! at every communication point; the [`RECORDED`] variables are recorded at
//! every `record_every`-th point (the CSV rows).
//!
//! ```no_run
//! use cogiro_cosim::cogiro::scenario::{self, Case, GainPreset, Scenario};
//! let result = scenario::run(&Scenario::new(Case::B, GainPreset::Tuned))?;
//! println!("{}", result.summary);
//! result.save("results")?;
//! # Ok::<(), cogiro_cosim::Error>(())
//! ```

use std::fmt;
use std::path::{Path, PathBuf};
use std::time::Instant;

use super::summary::{Point, RowLayout, RunInfo, Summary, SummaryBuilder, INPUTS};
use crate::engine::{
    Coupling, Error, FmuOptions, Preset, Recorder, Result, StepInfo, System, VarRef,
};

/// The variables recorded (arrays expanded), in this order after `time`: what
/// the summary and the paper's figures need, and the plant integrator's work.
pub const RECORDED: &[&str] = &[
    "plant.pose",
    "plant.velocity",
    "plant.tension",
    "plant.slack_cables",
    "plant.payload_attached",
    "plant.integrator_steps",
    "plant.integrator_rejected_steps",
    "controller.torque",
    "controller.tension_command",
    "controller.pose_desired",
    "controller.velocity_desired",
    "controller.tracking_error",
    "controller.sliding_variable",
    "controller.chi_hat",
    "controller.tension_status",
    "controller.wrench_residual",
];

/// Which of the paper's scenarios.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Case {
    /// 20 % parametric uncertainty, no payload.
    A,
    /// Payload attached at x3 and released at x6, estimates started 20 % off.
    B,
}

impl Case {
    /// `case-a` or `case-b`.
    pub fn name(self) -> &'static str {
        match self {
            Case::A => "case-a",
            Case::B => "case-b",
        }
    }

    /// Whether the plant carries the payload schedule.
    pub fn payload(self) -> bool {
        self == Case::B
    }
}

impl fmt::Display for Case {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Case {
    type Err = Error;
    fn from_str(s: &str) -> Result<Case> {
        match s {
            "case-a" | "a" | "A" => Ok(Case::A),
            "case-b" | "b" | "B" => Ok(Case::B),
            _ => Err(Error::InvalidArgument(format!(
                "unknown case '{s}' (case-a or case-b)"
            ))),
        }
    }
}

/// Controller gains: `presets/paper.txt`, `presets/tuned.txt` or any preset file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum GainPreset {
    Paper,
    Tuned,
    File(PathBuf),
}

impl GainPreset {
    /// `paper`, `tuned`, or else a file path.
    pub fn parse(s: &str) -> GainPreset {
        match s {
            "paper" => GainPreset::Paper,
            "tuned" => GainPreset::Tuned,
            _ => GainPreset::File(PathBuf::from(s)),
        }
    }

    /// Label used in file names and the summary: `paper`, `tuned` or the file stem.
    pub fn label(&self) -> String {
        match self {
            GainPreset::Paper => "paper".into(),
            GainPreset::Tuned => "tuned".into(),
            GainPreset::File(p) => p
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "preset".into()),
        }
    }

    /// The preset file (`presets/<name>.txt`, see [`workspace_path`]).
    pub fn path(&self) -> PathBuf {
        match self {
            GainPreset::Paper => workspace_path("presets/paper.txt"),
            GainPreset::Tuned => workspace_path("presets/tuned.txt"),
            GainPreset::File(p) => p.clone(),
        }
    }
}

/// The workspace this crate was built in (where `presets/` and `build/fmus/` live).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// A workspace-relative path: relative to the current directory if it exists
/// there, else under [`workspace_root`] if it exists there, else as given.
pub fn workspace_path(rel: &str) -> PathBuf {
    let here = PathBuf::from(rel);
    if here.exists() {
        return here;
    }
    let there = workspace_root().join(rel);
    if there.exists() {
        there
    } else {
        here
    }
}

/// A scenario preset: start values of several instances, one
/// `instance.var = value` per line (`#` comments; the array shorthands of a
/// preset, `EA = 1e6` for every `EA[i]`), e.g. `plant.cable_model = 1`,
/// `controller.feedback = 1`, `sensors.delay_steps = 1`. A `sensors.` line
/// puts the sensors FMU into the loop (see [`Scenario::sensors_fmu`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioPreset {
    /// File name (or other label) used in error messages.
    pub source: String,
    /// The entries of each instance (names without the instance), in the
    /// order of the instances' first lines.
    pub presets: Vec<(String, Preset)>,
}

impl ScenarioPreset {
    /// Parse the text; an error names the line and says what it expected.
    pub fn parse(text: &str, source: &str) -> Result<ScenarioPreset> {
        let all = Preset::parse(text, source)?;
        let mut presets: Vec<(String, Preset)> = Vec::new();
        for e in &all.entries {
            let target = VarRef::parse(&e.name).ok_or_else(|| {
                all.error_at(
                    e,
                    format!(
                        "'{}' does not name its instance: a scenario preset's lines are 'instance.var = value' (plant., controller., sensors.)",
                        e.name
                    ),
                )
            })?;
            if !["plant", "controller", "sensors"].contains(&target.instance.as_str()) {
                return Err(all.error_at(
                    e,
                    format!(
                        "unknown instance '{}' in '{}' (plant, controller or sensors)",
                        target.instance, e.name
                    ),
                ));
            }
            let mut entry = e.clone();
            entry.name = target.var;
            match presets.iter_mut().find(|(i, _)| *i == target.instance) {
                Some((_, p)) => p.entries.push(entry),
                None => presets.push((
                    target.instance,
                    Preset {
                        source: source.to_owned(),
                        entries: vec![entry],
                    },
                )),
            }
        }
        Ok(ScenarioPreset {
            source: source.to_owned(),
            presets,
        })
    }

    /// Read and parse a file.
    pub fn load(path: impl AsRef<Path>) -> Result<ScenarioPreset> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        ScenarioPreset::parse(&text, &path.display().to_string())
    }

    /// Whether it sets a parameter of the sensors FMU.
    pub fn uses_sensors(&self) -> bool {
        self.presets.iter().any(|(i, _)| i == "sensors")
    }
}

/// One scenario run: case, gains, step, stop time and the two FMUs.
#[derive(Clone, Debug)]
pub struct Scenario {
    pub case: Case,
    pub preset: GainPreset,
    /// Communication step \[s\] (default 1e-3).
    pub step: f64,
    /// Stop time \[s\]; `None` = controller's `trajectory_duration` + 2 s.
    pub stop: Option<f64>,
    /// Plant FMU (default `build/fmus/cogiro_plant.fmu`).
    pub plant_fmu: PathBuf,
    /// Controller FMU (default `build/fmus/cogiro_controller.fmu`).
    pub controller_fmu: PathBuf,
    /// `loggingOn` of both FMUs (messages go to the `log` crate).
    pub fmu_logging: bool,
    /// Extra start values `instance.var = value`, applied after the preset.
    pub sets: Vec<(VarRef, String)>,
    /// Record every N-th communication point (first and last always; default
    /// 10). The summary uses every point whatever N is.
    pub record_every: usize,
    /// Stream the recorded rows to this CSV file as they come instead of
    /// keeping them in memory (default `None`: in memory). Memory then stays
    /// constant however long the run, and a stopped run leaves its rows in
    /// the file; [`RunResult::recorder`] stays empty and [`RunResult::csv`]
    /// names the file.
    pub stream_csv: Option<PathBuf>,
    /// The coupling scheme (default Gauss-Seidel).
    pub coupling: Coupling,
    /// Scenario presets, applied after the gain preset and before `sets`.
    pub scenarios: Vec<ScenarioPreset>,
    /// The sensors FMU between plant and controller (instance `sensors`,
    /// master/connections/cogiro-sensors.txt); `None` (the default): the
    /// two-FMU loop.
    pub sensors_fmu: Option<PathBuf>,
}

impl Scenario {
    /// The defaults: 1 ms step, stop at the end of the trajectory + 2 s, the
    /// FMUs under `build/fmus/`.
    pub fn new(case: Case, preset: GainPreset) -> Scenario {
        Scenario {
            case,
            preset,
            step: 1e-3,
            stop: None,
            plant_fmu: workspace_path("build/fmus/cogiro_plant.fmu"),
            controller_fmu: workspace_path("build/fmus/cogiro_controller.fmu"),
            fmu_logging: true,
            sets: Vec::new(),
            record_every: 10,
            stream_csv: None,
            coupling: Coupling::default(),
            sensors_fmu: None,
            scenarios: Vec::new(),
        }
    }

    /// Adds a scenario preset ([`Scenario::scenarios`]); a `sensors.` line
    /// puts the sensors FMU (`build/fmus/cogiro_sensors.fmu` unless one is
    /// set) into the loop.
    pub fn apply_scenario(&mut self, preset: &ScenarioPreset) -> Result<()> {
        if preset.uses_sensors() && self.sensors_fmu.is_none() {
            self.sensors_fmu = Some(workspace_path("build/fmus/cogiro_sensors.fmu"));
        }
        self.scenarios.push(preset.clone());
        Ok(())
    }

    /// `<case>-<preset>`, the stem of the result files; `<case>-<preset>-jacobi`
    /// with the Jacobi coupling.
    pub fn stem(&self) -> String {
        stem(self.case.name(), &self.preset.label(), self.coupling)
    }
}

/// The outcome of [`run`].
#[derive(Debug)]
pub struct RunResult {
    /// The [`RECORDED`] variables at every `record_every`-th communication
    /// point (first and last always); empty when they were streamed.
    pub recorder: Recorder,
    /// The CSV file the rows were streamed to ([`Scenario::stream_csv`]) and
    /// the number of rows in it.
    pub csv: Option<(PathBuf, usize)>,
    /// Parameters read back from the FMUs, wall time.
    pub info: RunInfo,
    /// The figures of merit.
    pub summary: Summary,
    /// Controller's `arrival_time[1..12]` \[s\] (arrival at x0 .. x11).
    pub arrival_times: Vec<f64>,
}

impl RunResult {
    /// Write `<dir>/<case>-<preset>.csv` (the recorded rows, unless they
    /// were streamed to [`RunResult::csv`]), `<stem>-summary.txt` and
    /// `<stem>-summary.json`. Returns the paths written.
    pub fn save(&self, dir: impl AsRef<Path>) -> Result<Vec<PathBuf>> {
        let dir = dir.as_ref();
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        let stem = stem(&self.info.case, &self.info.preset, self.info.coupling);
        let mut written = Vec::new();
        if self.csv.is_none() {
            let csv = dir.join(format!("{stem}.csv"));
            self.recorder.save_csv(&csv)?;
            written.push(csv);
        }
        let txt = dir.join(format!("{stem}-summary.txt"));
        std::fs::write(&txt, self.summary.to_string()).map_err(|e| Error::io(&txt, e))?;
        let json = dir.join(format!("{stem}-summary.json"));
        std::fs::write(&json, self.summary.to_json() + "\n").map_err(|e| Error::io(&json, e))?;
        written.extend([txt, json]);
        Ok(written)
    }
}

fn stem(case: &str, preset: &str, coupling: Coupling) -> String {
    match coupling {
        Coupling::GaussSeidel => format!("{case}-{preset}"),
        other => format!("{case}-{preset}-{other}"),
    }
}

fn var_refs(names: &[&str]) -> Vec<VarRef> {
    names
        .iter()
        .map(|r| VarRef::parse(r).expect("valid variable name"))
        .collect()
}

/// Build the system of a scenario (FMUs loaded, CoGiRo connections, case and
/// preset applied, the summary inputs monitored, [`RECORDED`] recorded every
/// `record_every` points), not yet initialized.
pub fn build(s: &Scenario) -> Result<System> {
    let opts = FmuOptions {
        logging_on: s.fmu_logging,
        visible: false,
    };
    let mut sys = System::new();
    sys.add_fmu_with("plant", &s.plant_fmu, opts)?;
    if let Some(sensors) = &s.sensors_fmu {
        sys.add_fmu_with("sensors", sensors, opts)?;
    }
    sys.add_fmu_with("controller", &s.controller_fmu, opts)?;
    sys.set_start("plant", "payload_enabled", s.case.payload())?;
    sys.apply_preset("controller", &Preset::load(s.preset.path())?)?;
    for sc in &s.scenarios {
        for (instance, preset) in &sc.presets {
            if instance == "sensors" && s.sensors_fmu.is_none() {
                return Err(Error::InvalidArgument(format!(
                    "{}: sets sensors. parameters but the run has no sensors FMU",
                    sc.source
                )));
            }
            sys.apply_preset(instance, preset)?;
        }
    }
    for (target, value) in &s.sets {
        sys.set_start_text(&target.instance, &target.var, value)?;
    }
    if s.sensors_fmu.is_some() {
        sys.add_connections(&super::sensors_connections())?;
    } else {
        super::connect_loop(&mut sys)?;
    }
    sys.set_coupling(s.coupling)?;
    sys.monitor(&var_refs(&INPUTS))?;
    sys.record(&var_refs(RECORDED))?;
    sys.set_record_interval(s.record_every);
    Ok(sys)
}

/// Run a scenario to its stop time and summarize it.
pub fn run(s: &Scenario) -> Result<RunResult> {
    run_with(s, |_| {})
}

/// [`run`] with a progress observer, called after initialization and after
/// every communication step.
///
/// An error during the run comes as [`Error::Stopped`], which carries the
/// rows recorded until then (every `record_every`-th point).
pub fn run_with(s: &Scenario, mut progress: impl FnMut(&StepInfo)) -> Result<RunResult> {
    run_traced(s, &[], |p, _, _| progress(p))
}

/// [`run_with`] that also reads the `trace` variables (arrays expanded) at
/// every communication point, initialization included, and gives them to
/// `observer` with the step information and the time \[s\]: what a caller
/// needs of every point without recording whole rows.
pub fn run_traced(
    s: &Scenario,
    trace: &[VarRef],
    mut observer: impl FnMut(&StepInfo, f64, &[f64]),
) -> Result<RunResult> {
    let mut sys = build(s)?;
    if !trace.is_empty() {
        let mut monitored = var_refs(&INPUTS);
        monitored.extend_from_slice(trace);
        sys.monitor(&monitored)?;
    }
    if let Some(path) = &s.stream_csv {
        sys.stream_rows(path, false);
    }
    let wall = Instant::now();
    sys.setup_experiment(0.0, None)?;
    sys.initialize()?;
    let duration = sys.get("controller", "trajectory_duration")?.as_f64();
    let stop = s.stop.unwrap_or(duration + 2.0);
    let mut info = RunInfo {
        case: s.case.name().to_owned(),
        preset: s.preset.label(),
        step: s.step,
        coupling: s.coupling,
        start: 0.0,
        stop,
        t_min: sys.get("controller", "t_min")?.as_f64(),
        t_max: sys.get("controller", "t_max")?.as_f64(),
        payload_enabled: sys.get("plant", "payload_enabled")?.as_f64() != 0.0,
        payload_attach_time: sys.get("plant", "payload_attach_time")?.as_f64(),
        payload_release_time: sys.get("plant", "payload_release_time")?.as_f64(),
        trajectory_duration: duration,
        wall_time: 0.0,
    };
    let layout = RowLayout::of(sys.recorder().columns())?;
    let mut summary = SummaryBuilder::new(&info);
    let mut rows_seen = 0;
    let ran = sys.run(stop, s.step, |sys, p| {
        let (inputs, traced) = sys.monitored().split_at(INPUTS.len());
        let inputs = inputs.try_into().expect("the 50 summary inputs");
        summary.push(&Point::from_inputs(sys.time(), inputs));
        if sys.rows_recorded() > rows_seen {
            rows_seen = sys.rows_recorded();
            let row = sys.last_row().expect("a recorded row");
            summary.count_non_finite(layout.others(row));
        }
        observer(&p, sys.time(), traced);
        Ok(())
    });
    if let Err(error) = ran {
        // The streamed rows are flushed; a failure to do so is told, not
        // raised over the run's own error.
        let csv = sys.finish_stream().unwrap_or_else(|e| {
            log::error!("{e}");
            None
        });
        return Err(Error::Stopped {
            error: Box::new(error),
            time: sys.time(),
            recorded: Box::new(sys.take_recorder()),
            csv,
        });
    }
    let csv = sys.finish_stream()?;
    info.wall_time = wall.elapsed().as_secs_f64();
    let mut arrival_times = Vec::new();
    for i in 1..=12 {
        arrival_times.push(
            sys.get("controller", &format!("arrival_time[{i}]"))?
                .as_f64(),
        );
    }
    sys.terminate()?;
    Ok(RunResult {
        recorder: sys.take_recorder(),
        csv,
        summary: summary.finish(info.wall_time),
        info,
        arrival_times,
    })
}

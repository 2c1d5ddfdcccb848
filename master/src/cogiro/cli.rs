//! `cosim`: the command line. `run` and `info` take any FMUs (with CoGiRo
//! defaults for `--plant`/`--controller`), `case-a`/`case-b` run the
//! paper's scenarios, `docs` writes the documents' results (`super::docs`).
// The doc comments of the argument structs are the `--help` text, written for
// a terminal (`[s]`, `<case>`), not for rustdoc.
#![allow(rustdoc::broken_intra_doc_links, rustdoc::invalid_html_tags)]

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use super::scenario::{self, Case, GainPreset, Scenario};
use crate::engine::{
    load_connections, parse_assignment, Coupling, Error, FmuOptions, Preset, StepInfo, System,
    VarRef,
};
use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

#[derive(Parser)]
#[command(
    name = "cosim",
    version,
    about = "Fixed-step FMI 2.0 co-simulation master"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Run a co-simulation.
    Run(Box<RunArgs>),
    /// The paper's Case A: 20 % parametric uncertainty, no payload.
    #[command(name = "case-a")]
    CaseA(ScenarioArgs),
    /// The paper's Case B: payload attached at x3, released at x6, estimates 20 % off.
    #[command(name = "case-b")]
    CaseB(ScenarioArgs),
    /// Run the documents' headline cases and write their results blocks
    /// (README.md, README-python.md, docs/*.md, master/README.md); --check
    /// only compares.
    Docs(DocsArgs),
    /// Controllers side by side: a matrix of runs (controllers x cases x
    /// payload masses x parameter samples x plant rows) in parallel; writes
    /// runs.csv and table.md into --out.
    Compare(CompareArgs),
    /// List the variables of an FMU.
    Info {
        /// The .fmu file.
        fmu: PathBuf,
    },
}

#[derive(clap::Args)]
struct RunArgs {
    /// Plant FMU, loaded as instance `plant`.
    #[arg(long)]
    plant: Option<PathBuf>,
    /// Controller FMU, loaded as instance `controller`.
    #[arg(long)]
    controller: Option<PathBuf>,
    /// Any FMU, as NAME=PATH (repeatable).
    #[arg(long = "fmu", value_name = "NAME=PATH")]
    fmus: Vec<String>,
    /// Connection list file (default with --plant/--controller: the CoGiRo loop,
    /// master/connections/cogiro.txt, or cogiro-encoders.txt when the
    /// controller's feedback start value is 1).
    #[arg(long)]
    connections: Option<PathBuf>,
    /// Communication step size [s].
    #[arg(long, default_value_t = 1e-3)]
    step: f64,
    /// Start time [s].
    #[arg(long, default_value_t = 0.0)]
    start: f64,
    /// Stop time [s] (default: DefaultExperiment stopTime of the first FMU, else 1).
    #[arg(long)]
    stop: Option<f64>,
    /// Write the recorded time series to this CSV file.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Preset (start values) for the controller.
    #[arg(long, value_name = "FILE")]
    preset_controller: Option<PathBuf>,
    /// Preset (start values) for the plant.
    #[arg(long, value_name = "FILE")]
    preset_plant: Option<PathBuf>,
    /// Preset for any instance, as INSTANCE=FILE (repeatable).
    #[arg(long = "preset", value_name = "INSTANCE=FILE")]
    presets: Vec<String>,
    /// Start value, as INSTANCE.VAR=VALUE (repeatable; applied after presets).
    #[arg(long = "set", value_name = "INSTANCE.VAR=VALUE")]
    sets: Vec<String>,
    /// Record only these variables (repeatable; arrays allowed; default: all outputs).
    #[arg(long = "record", value_name = "INSTANCE.VAR")]
    record: Vec<String>,
    /// Record every N-th communication point.
    #[arg(long, default_value_t = 1)]
    record_every: usize,
    /// Coupling scheme: gauss-seidel or jacobi (master/README.md).
    #[arg(long, default_value = "gauss-seidel", value_parser = parse_coupling)]
    coupling: Coupling,
    /// Print min/max/mean/rms of every recorded column at the end.
    #[arg(long)]
    summary: bool,
    /// Instantiate the FMUs with loggingOn = false.
    #[arg(long)]
    no_fmu_logging: bool,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

#[derive(clap::Args)]
struct ScenarioArgs {
    /// Controller gains: `paper` (Table 6), `tuned`, or a preset file.
    #[arg(long, default_value = "tuned")]
    preset: String,
    /// Communication step [s].
    #[arg(long, default_value_t = 1e-3)]
    step: f64,
    /// Stop time [s] (default: the controller's trajectory_duration + 2 s).
    #[arg(long)]
    stop: Option<f64>,
    /// Folder of the results: <case>-<preset>.csv, -summary.txt, -summary.json.
    #[arg(long, default_value = "results")]
    out: PathBuf,
    /// Record (and write to the CSV) every N-th communication point (the summary always uses all).
    #[arg(long, default_value_t = 10, value_name = "N")]
    csv_every: usize,
    /// Coupling scheme: gauss-seidel or jacobi (master/README.md); a jacobi
    /// run's files are named <case>-<preset>-jacobi.*.
    #[arg(long, default_value = "gauss-seidel", value_parser = parse_coupling)]
    coupling: Coupling,
    /// Plant FMU.
    #[arg(long, default_value = "build/fmus/cogiro_plant.fmu")]
    plant: PathBuf,
    /// Controller FMU.
    #[arg(long, default_value = "build/fmus/cogiro_controller.fmu")]
    controller: PathBuf,
    /// Extra start value, as INSTANCE.VAR=VALUE (repeatable; applied after the preset).
    #[arg(long = "set", value_name = "INSTANCE.VAR=VALUE")]
    sets: Vec<String>,
    /// Scenario preset: lines `instance.var = value` (plant., controller.,
    /// sensors.; e.g. presets/realistic.txt), applied after the gain preset
    /// and before --set; a sensors. line puts the sensors FMU into the loop.
    #[arg(long, value_name = "FILE")]
    scenario: Option<PathBuf>,
    /// Sensors FMU (used when the scenario has a sensors. line).
    #[arg(long, default_value = "build/fmus/cogiro_sensors.fmu")]
    sensors: PathBuf,
    /// Instantiate the FMUs with loggingOn = false.
    #[arg(long)]
    no_fmu_logging: bool,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

#[derive(clap::Args)]
struct CompareArgs {
    /// Controller list: lines `name = preset file`.
    #[arg(long, default_value = super::compare::CONTROLLERS)]
    controllers: PathBuf,
    /// Only these controllers of the list, by name, comma separated (default: all).
    #[arg(long, value_delimiter = ',')]
    only: Vec<String>,
    /// Cases, comma separated (a, b).
    #[arg(long, default_value = "a,b", value_delimiter = ',')]
    cases: Vec<String>,
    /// Payload masses of Case B [kg], comma separated.
    #[arg(long, default_values_t = super::compare::PAYLOAD_MASSES, value_delimiter = ',')]
    masses: Vec<f64>,
    /// Perturbed plant samples besides the nominal one (scripts/sweep.py's model).
    #[arg(long, default_value_t = 0)]
    samples: usize,
    /// Relative parameter uncertainty u of the samples.
    #[arg(long, default_value_t = super::compare::UNCERTAINTY)]
    uncertainty: f64,
    /// Seed of the samples.
    #[arg(long, default_value_t = super::compare::SEED)]
    seed: u64,
    /// Plant option rows: scenario presets (repeatable); `rigid` is the default plant, `realistic` the 18 rows of docs/realistic.md (cable model x feedback x sensors).
    #[arg(long = "row", value_name = "FILE|rigid|realistic")]
    rows: Vec<String>,
    /// Parallel runs (threads; default: the available cores).
    #[arg(long)]
    jobs: Option<usize>,
    /// Stop time [s] (default: the end of the task + 2 s).
    #[arg(long)]
    stop: Option<f64>,
    /// Folder of runs.csv and table.md.
    #[arg(long, default_value = "results/compare")]
    out: PathBuf,
    /// Plant FMU.
    #[arg(long, default_value = "build/fmus/cogiro_plant.fmu")]
    plant: PathBuf,
    /// Controller FMU.
    #[arg(long, default_value = "build/fmus/cogiro_controller.fmu")]
    controller: PathBuf,
    /// No line per run.
    #[arg(long, short)]
    quiet: bool,
}

#[derive(clap::Args)]
struct DocsArgs {
    /// Change nothing: print the blocks that differ from a fresh run and
    /// fail if any does.
    #[arg(long)]
    check: bool,
    /// Change nothing: print every block as a fresh run gives it.
    #[arg(long, conflicts_with = "check")]
    print: bool,
    /// The workspace whose documents are rewritten (default: the current
    /// folder if it holds docs/model.md, else the one cosim was built in).
    #[arg(long)]
    root: Option<PathBuf>,
    /// Plant FMU.
    #[arg(long, default_value = "build/fmus/cogiro_plant.fmu")]
    plant: PathBuf,
    /// Controller FMU.
    #[arg(long, default_value = "build/fmus/cogiro_controller.fmu")]
    controller: PathBuf,
}

fn parse_coupling(s: &str) -> Result<Coupling, String> {
    s.parse().map_err(|e: Error| e.to_string())
}

/// The active progress bar, so that log lines are printed around it.
static BAR: Mutex<Option<ProgressBar>> = Mutex::new(None);

struct BarAwareLogger(env_logger::Logger);

impl log::Log for BarAwareLogger {
    fn enabled(&self, m: &log::Metadata) -> bool {
        self.0.enabled(m)
    }
    fn log(&self, r: &log::Record) {
        if !self.0.matches(r) {
            return;
        }
        let bar = BAR.lock().ok().and_then(|b| b.clone());
        match bar {
            Some(pb) if !pb.is_hidden() => pb.suspend(|| self.0.log(r)),
            _ => self.0.log(r),
        }
    }
    fn flush(&self) {
        self.0.flush()
    }
}

fn init_logging() {
    // FMU messages arrive through the `log` crate (fmi-sys' logger callback),
    // target = instance name: OK -> info, Warning -> warn, Error/Fatal -> error.
    let logger =
        env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("info"))
            .format_timestamp(None)
            .build();
    let max = logger.filter();
    if log::set_boxed_logger(Box::new(BarAwareLogger(logger))).is_ok() {
        log::set_max_level(max);
    }
}

/// Parse the command line and run it; errors are printed with their causes.
pub fn main() -> ExitCode {
    init_logging();
    let cli = Cli::parse();
    let res = match cli.cmd {
        Cmd::Run(args) => run(&args),
        Cmd::CaseA(args) => scenario(Case::A, &args),
        Cmd::CaseB(args) => scenario(Case::B, &args),
        Cmd::Docs(args) => docs(&args),
        Cmd::Compare(args) => compare(&args),
        Cmd::Info { fmu } => info(&fmu),
    };
    match res {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            if let Ok(mut b) = BAR.lock() {
                if let Some(pb) = b.take() {
                    pb.abandon();
                }
            }
            eprintln!("error: {e}");
            let mut src = std::error::Error::source(&e);
            while let Some(s) = src {
                eprintln!("  caused by: {s}");
                src = s.source();
            }
            ExitCode::FAILURE
        }
    }
}

/// A progress bar (stderr) that appears once a run has taken more than a
/// second, only when stdout and stderr are terminals and not `quiet`.
struct Progress {
    pb: ProgressBar,
    show: bool,
    shown: bool,
    wall: Instant,
}

impl Progress {
    fn new(quiet: bool) -> Progress {
        let show = !quiet && std::io::stdout().is_terminal() && std::io::stderr().is_terminal();
        let pb = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
        pb.set_style(
            ProgressStyle::with_template(
                "{elapsed_precise} [{bar:40}] t = {msg} s ({percent}%, eta {eta})",
            )
            .expect("valid template")
            .progress_chars("=> "),
        );
        if let Ok(mut b) = BAR.lock() {
            *b = Some(pb.clone());
        }
        Progress {
            pb,
            show,
            shown: false,
            wall: Instant::now(),
        }
    }

    fn update(&mut self, p: &StepInfo) {
        if p.step == 0 {
            self.pb.set_length(p.total_steps as u64);
        }
        if p.step % 64 == 0 || p.step == p.total_steps {
            if self.show && !self.shown && self.wall.elapsed() > Duration::from_secs(1) {
                self.pb.set_draw_target(ProgressDrawTarget::stderr());
                self.shown = true;
            }
            self.pb.set_position(p.step as u64);
            self.pb.set_message(format!("{:.3}", p.time));
        }
    }

    fn finish(&self) {
        self.pb.finish_and_clear();
        if let Ok(mut b) = BAR.lock() {
            *b = None;
        }
    }
}

fn scenario(case: Case, a: &ScenarioArgs) -> Result<(), Error> {
    let mut s = Scenario::new(case, GainPreset::parse(&a.preset));
    s.step = a.step;
    s.stop = a.stop;
    s.plant_fmu = scenario::workspace_path(&a.plant.to_string_lossy());
    s.controller_fmu = scenario::workspace_path(&a.controller.to_string_lossy());
    s.fmu_logging = !a.no_fmu_logging;
    s.record_every = a.csv_every;
    s.coupling = a.coupling;
    if let Some(file) = &a.scenario {
        s.sensors_fmu = Some(scenario::workspace_path(&a.sensors.to_string_lossy()));
        let preset = scenario::ScenarioPreset::load(file)?;
        if !preset.uses_sensors() {
            s.sensors_fmu = None;
        }
        s.apply_scenario(&preset)?;
    }
    for set in &a.sets {
        s.sets.push(parse_assignment(set)?);
    }
    // The rows go to disk as they come (constant memory); the file gets its
    // name when the run is over: <stem>.csv, or <stem>-partial.csv when an
    // FMU stopped it. A process that dies leaves <stem>.csv.part.
    let csv = a.out.join(format!("{}.csv", s.stem()));
    let part = a.out.join(format!("{}.csv.part", s.stem()));
    s.stream_csv = Some(part.clone());
    let mut progress = Progress::new(a.quiet);
    let res = scenario::run_with(&s, |p| progress.update(p));
    progress.finish();
    let res = match res {
        Err(Error::Stopped {
            error, time, csv, ..
        }) => {
            let partial = a.out.join(format!("{}-partial.csv", s.stem()));
            keep_partial(csv, &partial, time);
            return Err(*error);
        }
        Err(error) => {
            // Failed before its first step (loading, start values,
            // initialization): the file holds no row worth keeping.
            let _ = std::fs::remove_file(&part);
            return Err(error);
        }
        Ok(res) => res,
    };
    std::fs::rename(&part, &csv).map_err(|source| Error::Io {
        path: csv.clone(),
        source,
    })?;
    eprintln!("wrote {}", csv.display());
    for f in res.save(&a.out)? {
        eprintln!("wrote {}", f.display());
    }
    print!("{}", res.summary);
    Ok(())
}

/// Gives the streamed rows of a run that stopped at `time` their final name
/// (nothing lost: they show how it got there), and says so; a failure is
/// reported, not raised over the run's own error.
fn keep_partial(streamed: Option<(PathBuf, usize)>, path: &std::path::Path, time: f64) {
    match streamed {
        Some((part, rows)) => match std::fs::rename(&part, path) {
            Ok(()) => eprintln!(
                "the run stopped at t = {time} s: wrote the {rows} rows recorded until then to {}",
                path.display()
            ),
            Err(e) => eprintln!(
                "the run stopped at t = {time} s; its {rows} rows are in {} (cannot rename it to {}: {e})",
                part.display(),
                path.display()
            ),
        },
        None => eprintln!("the run stopped at t = {time} s before it recorded a row"),
    }
}

fn docs(a: &DocsArgs) -> Result<(), Error> {
    let root = a.root.clone().unwrap_or_else(|| {
        if std::path::Path::new("docs/model.md").exists() {
            PathBuf::from(".")
        } else {
            scenario::workspace_root()
        }
    });
    let fmus = super::docs::Fmus {
        plant: scenario::workspace_path(&a.plant.to_string_lossy()),
        controller: scenario::workspace_path(&a.controller.to_string_lossy()),
    };
    let wall = Instant::now();
    if a.print {
        for (name, text) in super::docs::measure(&fmus)? {
            println!("<!-- results:{name} -->{text}<!-- /results:{name} -->");
        }
        eprintln!("measured in {:.1} s", wall.elapsed().as_secs_f64());
        return Ok(());
    }
    let changed = super::docs::update(&root, &fmus, a.check)?;
    for d in &changed {
        print!("{d}");
    }
    let what = if a.check {
        "differ from"
    } else {
        "rewritten after"
    };
    eprintln!(
        "{} results block(s) in {} document(s) {what} the fresh runs ({:.1} s)",
        changed.iter().map(|d| d.changes.len()).sum::<usize>(),
        changed.len(),
        wall.elapsed().as_secs_f64()
    );
    if a.check && !changed.is_empty() {
        return Err(Error::InvalidArgument(
            "the documents' results are stale: run `cosim docs` (cargo run --release -p cogiro-cosim --bin cosim -- docs)".into(),
        ));
    }
    Ok(())
}

fn compare(a: &CompareArgs) -> Result<(), Error> {
    use super::compare::{self, Matrix, Row};
    let list = scenario::workspace_path(&a.controllers.to_string_lossy());
    let mut controllers = compare::load_controllers(&list)?;
    if !a.only.is_empty() {
        let names: Vec<&str> = a.only.iter().map(|n| n.trim()).collect();
        controllers = compare::select(&controllers, &names, &list)?;
    }
    let cases = a
        .cases
        .iter()
        .map(|c| c.parse())
        .collect::<Result<Vec<Case>, Error>>()?;
    let mut rows = Vec::new();
    for r in &a.rows {
        match r.as_str() {
            "rigid" => rows.push(Row::rigid()),
            "realistic" => rows.extend(Row::realistic()?),
            file => rows.push(Row::load(&scenario::workspace_path(file))?),
        }
    }
    if rows.is_empty() {
        rows.push(Row::rigid());
    }
    let m = Matrix {
        controllers,
        cases,
        masses: a.masses.clone(),
        uncertainty: a.uncertainty,
        samples: a.samples,
        seed: a.seed,
        rows,
        stop: a.stop,
    };
    let fmus = super::docs::Fmus {
        plant: scenario::workspace_path(&a.plant.to_string_lossy()),
        controller: scenario::workspace_path(&a.controller.to_string_lossy()),
    };
    let jobs = a.jobs.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    });
    let n = m.cells().len();
    eprintln!("{n} runs on {jobs} thread(s)");
    let wall = Instant::now();
    let outcomes = compare::run_matrix(&m, &fmus, jobs, |done, total, o| {
        if !a.quiet {
            let c = &o.cell;
            let what = match &o.result {
                Ok(s) => format!("max {:.3} mm", s.max_position_error_mm),
                Err(e) => e.clone(),
            };
            eprintln!(
                "[{done}/{total}] {} {} {} {} sample {}: {what}",
                c.controller.name,
                c.row.name,
                c.case,
                c.mass.map_or("-".into(), |m| format!("{m} kg")),
                c.sample
            );
        }
    });
    let elapsed = wall.elapsed().as_secs_f64();
    std::fs::create_dir_all(&a.out).map_err(|e| Error::io(&a.out, e))?;
    let csv = a.out.join("runs.csv");
    std::fs::write(&csv, compare::csv(&outcomes, &m)).map_err(|e| Error::io(&csv, e))?;
    let table = compare::table(&outcomes);
    let md = a.out.join("table.md");
    std::fs::write(&md, &table).map_err(|e| Error::io(&md, e))?;
    print!("{table}");
    let failed = outcomes.iter().filter(|o| o.result.is_err()).count();
    eprintln!(
        "{n} runs ({failed} failed) in {elapsed:.1} s on {jobs} thread(s): {:.1} runs per minute; wrote {} and {}",
        n as f64 / elapsed * 60.0,
        csv.display(),
        md.display()
    );
    Ok(())
}

fn split_pair<'a>(arg: &'a str, what: &str) -> Result<(&'a str, &'a str), Error> {
    arg.split_once('=')
        .map(|(a, b)| (a.trim(), b.trim()))
        .filter(|(a, b)| !a.is_empty() && !b.is_empty())
        .ok_or_else(|| Error::InvalidArgument(format!("expected {what}, got '{arg}'")))
}

fn info(path: &std::path::Path) -> Result<(), Error> {
    let mut sys = System::new();
    sys.add_fmu_with(
        "fmu",
        path,
        FmuOptions {
            logging_on: false,
            visible: false,
        },
    )?;
    let (stop, step) = sys.default_experiment("fmu")?;
    println!("{}", path.display());
    if stop.is_some() || step.is_some() {
        println!("DefaultExperiment: stopTime={stop:?} stepSize={step:?}");
    }
    println!(
        "{:<28} {:<20} {:<8} {:>6}  start",
        "name", "causality", "type", "vr"
    );
    for v in sys.variables("fmu")? {
        println!(
            "{:<28} {:<20} {:<8} {:>6}  {}",
            v.name,
            v.causality.name(),
            v.kind.map(|k| k.name()).unwrap_or("other"),
            v.value_reference,
            v.start.as_deref().unwrap_or("")
        );
    }
    Ok(())
}

fn run(a: &RunArgs) -> Result<(), Error> {
    let opts = FmuOptions {
        logging_on: !a.no_fmu_logging,
        visible: false,
    };
    let mut sys = System::new();
    let cogiro = a.plant.is_some() || a.controller.is_some();
    if let Some(p) = &a.plant {
        sys.add_fmu_with("plant", p, opts)?;
    }
    if let Some(c) = &a.controller {
        sys.add_fmu_with("controller", c, opts)?;
    }
    for f in &a.fmus {
        let (name, path) = split_pair(f, "--fmu NAME=PATH")?;
        sys.add_fmu_with(name, path, opts)?;
    }
    if sys.instance_names().is_empty() {
        return Err(Error::InvalidArgument(
            "no FMU given: use --plant/--controller or --fmu NAME=PATH".into(),
        ));
    }

    if let Some(f) = &a.connections {
        sys.add_connections(&load_connections(f)?)?;
    }

    if let Some(f) = &a.preset_plant {
        sys.apply_preset("plant", &Preset::load(f)?)?;
    }
    if let Some(f) = &a.preset_controller {
        sys.apply_preset("controller", &Preset::load(f)?)?;
    }
    for p in &a.presets {
        let (inst, file) = split_pair(p, "--preset INSTANCE=FILE")?;
        sys.apply_preset(inst, &Preset::load(file)?)?;
    }
    for s in &a.sets {
        let (target, value) = parse_assignment(s)?;
        sys.set_start_text(&target.instance, &target.var, &value)?;
    }
    // The built-in loop follows the controller's feedback start value.
    if a.connections.is_none() && cogiro && a.plant.is_some() && a.controller.is_some() {
        super::connect_loop(&mut sys)?;
    }
    sys.set_coupling(a.coupling)?;
    if !a.record.is_empty() {
        let vars = a
            .record
            .iter()
            .map(|r| {
                VarRef::parse(r).ok_or_else(|| {
                    Error::InvalidArgument(format!("--record expects INSTANCE.VAR, got '{r}'"))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        sys.record(&vars)?;
    }
    sys.set_record_interval(a.record_every);

    let first = sys.instance_names()[0].to_owned();
    let stop = match a.stop {
        Some(s) => s,
        None => sys.default_experiment(&first)?.0.unwrap_or(1.0),
    };
    sys.setup_experiment(a.start, Some(stop))?;
    for (i, lv) in sys.exchange_levels()?.iter().enumerate() {
        let list: Vec<String> = lv.iter().map(|c| c.to_string()).collect();
        log::debug!("exchange level {i}: {}", list.join(", "));
    }

    // The rows go to FILE.part as they come, kept in memory only for the
    // column statistics of --summary; FILE gets its name at the end, also
    // when an FMU stopped the run.
    let part = a.csv.as_ref().map(|path| {
        let mut part = path.clone().into_os_string();
        part.push(".part");
        PathBuf::from(part)
    });
    if let Some(part) = &part {
        sys.stream_rows(part, a.summary);
    }
    let mut progress = Progress::new(a.quiet);
    let wall = Instant::now();
    let ran = sys.run(stop, a.step, |_, p| {
        progress.update(&p);
        Ok(())
    });
    progress.finish();
    if let Err(error) = ran {
        if let Some(path) = &a.csv {
            let streamed = sys.finish_stream().unwrap_or_else(|e| {
                eprintln!("{e}");
                None
            });
            keep_partial(streamed, path, sys.time());
        }
        return Err(error);
    }
    sys.terminate()?;
    let elapsed = wall.elapsed().as_secs_f64();
    let sim = sys.time() - a.start;
    eprintln!(
        "simulated {sim} s in {elapsed:.3} s wall ({:.1}x real time), {} rows x {} columns",
        if elapsed > 0.0 {
            sim / elapsed
        } else {
            f64::INFINITY
        },
        sys.rows_recorded(),
        sys.recorder().columns().len()
    );
    if let (Some(path), Some((part, _))) = (&a.csv, sys.finish_stream()?) {
        std::fs::rename(&part, path).map_err(|source| Error::Io {
            path: path.clone(),
            source,
        })?;
        eprintln!("wrote {}", path.display());
    }
    let rec = sys.recorder();
    if a.summary {
        println!(
            "{:<32} {:>14} {:>14} {:>14} {:>14} {:>14}",
            "column", "min", "max", "mean", "rms", "last"
        );
        for c in &rec.columns()[1..] {
            if let Some(s) = rec.stats(c) {
                println!(
                    "{:<32} {:>14.6e} {:>14.6e} {:>14.6e} {:>14.6e} {:>14.6e}",
                    c, s.min, s.max, s.mean, s.rms, s.last
                );
            }
        }
    }
    Ok(())
}

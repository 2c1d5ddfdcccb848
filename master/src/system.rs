//! The co-simulation system: FMU instances, connections, start values, stepping.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::{Fmi2Error, Fmi2Res};
use fmi::traits::FmiImport;

use crate::connections::{expand_connections, Connection, VarRef};
use crate::error::{Error, Result};
use crate::model::{Causality, ModelInfo, VariableInfo};
use crate::preset::{split_list, Preset};
use crate::recorder::{CsvStream, Recorder};
use crate::schedule::{schedule, Link};
use crate::value::{Value, VarKind};

/// Options for loading one FMU.
#[derive(Clone, Copy, Debug)]
pub struct FmuOptions {
    /// `loggingOn` passed to `fmi2Instantiate` (FMU messages go to the `log` crate,
    /// target = instance name).
    pub logging_on: bool,
    /// `visible` passed to `fmi2Instantiate`.
    pub visible: bool,
}

impl Default for FmuOptions {
    fn default() -> Self {
        FmuOptions {
            logging_on: true,
            visible: false,
        }
    }
}

/// Progress information given to the observer of [`System::run`].
#[derive(Clone, Copy, Debug)]
pub struct StepInfo {
    /// Communication step just completed (1-based; 0 = after initialization).
    pub step: usize,
    pub total_steps: usize,
    /// Current communication point.
    pub time: f64,
    pub stop: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    Instantiated,
    Initialized,
    Terminated,
}

struct Member {
    name: String,
    path: PathBuf,
    info: ModelInfo,
    /// Start values (position in `info.vars`, value) applied before initialization.
    starts: Vec<(usize, Value)>,
    // Declared before `_import`: the instance is freed before the unzipped FMU.
    instance: InstanceCS,
    _import: Fmi2Import,
}

#[derive(Clone, Debug)]
struct ResolvedConn {
    from: (usize, usize),
    to: (usize, usize),
    kind: VarKind,
}

/// One batched get or set of variables of one kind on one instance.
#[derive(Debug)]
struct Batch {
    member: usize,
    kind: VarKind,
    vrs: Vec<u32>,
    /// For gets/sets: slot in the exchange buffer; in a [`Readout`]: index into
    /// its values.
    slots: Vec<usize>,
    real: Vec<f64>,
    int: Vec<i32>,
}

impl Batch {
    fn new(member: usize, kind: VarKind) -> Batch {
        Batch {
            member,
            kind,
            vrs: Vec::new(),
            slots: Vec::new(),
            real: Vec::new(),
            int: Vec::new(),
        }
    }
    fn push(&mut self, vr: u32, slot: usize) {
        self.vrs.push(vr);
        self.slots.push(slot);
        self.real.push(0.0);
        self.int.push(0);
    }
}

fn group(items: impl IntoIterator<Item = (usize, VarKind, u32, usize)>) -> Vec<Batch> {
    let mut out: Vec<Batch> = Vec::new();
    for (member, kind, vr, slot) in items {
        let i = match out
            .iter()
            .position(|b| b.member == member && b.kind == kind)
        {
            Some(i) => i,
            None => {
                out.push(Batch::new(member, kind));
                out.len() - 1
            }
        };
        out[i].push(vr, slot);
    }
    out
}

#[derive(Debug)]
struct Stage {
    gets: Vec<Batch>,
    sets: Vec<Batch>,
}

/// Where a monitored or recorded value is taken from when the master has
/// already read it at this communication point.
#[derive(Clone, Copy, Debug)]
enum Source {
    /// `real_buf[slot]` of the exchange.
    Real(usize),
    /// `int_buf[slot]` of the exchange (Integer or Boolean).
    Int(usize),
    /// `values[index]` of the monitor.
    Monitor(usize),
}

/// A list of variables read into `values` as f64 (Integer and Boolean as
/// numbers): by one batched get per instance and type, except those copied
/// from values already read at this point.
#[derive(Debug, Default)]
struct Readout {
    /// Batches whose `slots` are indices into `values`.
    reads: Vec<Batch>,
    /// (index into `values`, source).
    copies: Vec<(usize, Source)>,
    values: Vec<f64>,
}

impl Readout {
    /// Read the batches and copy the rest. `monitor`: the monitor's values at
    /// this point (for a [`Source::Monitor`]).
    fn fill(
        &mut self,
        members: &mut [Member],
        exchange: (&[f64], &[i32]),
        monitor: &[f64],
        t: f64,
    ) -> Result<()> {
        for b in self.reads.iter_mut() {
            read_batch(&mut members[b.member], b, t)?;
            match b.kind {
                VarKind::Real => {
                    for (&i, &v) in b.slots.iter().zip(&b.real) {
                        self.values[i] = v;
                    }
                }
                _ => {
                    for (&i, &v) in b.slots.iter().zip(&b.int) {
                        self.values[i] = f64::from(v);
                    }
                }
            }
        }
        for &(i, from) in &self.copies {
            self.values[i] = match from {
                Source::Real(slot) => exchange.0[slot],
                Source::Int(slot) => f64::from(exchange.1[slot]),
                Source::Monitor(j) => monitor[j],
            };
        }
        Ok(())
    }
}

#[derive(Debug, Default)]
struct Plan {
    stages: Vec<Stage>,
    real_buf: Vec<f64>,
    int_buf: Vec<i32>,
    /// Read at every communication point.
    monitor: Readout,
    /// Read at the recorded points; `values[0]` is the time.
    record: Readout,
}

/// Map an fmi call result to ours: Warning is logged and accepted, everything
/// other than OK/Warning is an error naming the instance and the call.
/// Inlined test for OK (several calls per step), the rest out of line.
#[inline]
fn check(
    instance: &str,
    call: &'static str,
    time: f64,
    r: Result<Fmi2Res, Fmi2Error>,
) -> Result<()> {
    match r {
        Ok(Fmi2Res::OK) => Ok(()),
        other => check_not_ok(instance, call, time, other),
    }
}

#[cold]
#[inline(never)]
fn check_not_ok(
    instance: &str,
    call: &'static str,
    time: f64,
    r: Result<Fmi2Res, Fmi2Error>,
) -> Result<()> {
    match r {
        Ok(Fmi2Res::OK) => Ok(()),
        Ok(Fmi2Res::Warning) => {
            log::warn!("{instance}: {call} returned fmi2Warning at t = {time}");
            Ok(())
        }
        Ok(Fmi2Res::Pending) => Err(Error::Fmi {
            instance: instance.to_owned(),
            call,
            status: "Pending (asynchronous doStep is not supported)".into(),
            time,
        }),
        Err(e) => Err(Error::Fmi {
            instance: instance.to_owned(),
            call,
            status: format!("{e}"),
            time,
        }),
    }
}

/// A set of FMU instances coupled by connections, stepped at a fixed
/// communication step (see the crate documentation for the coupling scheme).
pub struct System {
    members: Vec<Member>,
    conns: Vec<ResolvedConn>,
    recorded: Option<Vec<VarRef>>,
    monitored: Vec<VarRef>,
    record_every: usize,
    recorder: Recorder,
    /// Whether recorded rows are kept in `recorder` (else only streamed).
    keep_rows: bool,
    /// Where recorded rows are streamed, from `initialize` on.
    stream_path: Option<PathBuf>,
    stream: Option<CsvStream>,
    rows_recorded: usize,
    plan: Plan,
    phase: Phase,
    t0: f64,
    stop: Option<f64>,
    time: f64,
    steps: usize,
}

impl Default for System {
    fn default() -> Self {
        System::new()
    }
}

impl System {
    pub fn new() -> System {
        System {
            members: Vec::new(),
            conns: Vec::new(),
            recorded: None,
            monitored: Vec::new(),
            record_every: 1,
            recorder: Recorder::default(),
            keep_rows: true,
            stream_path: None,
            stream: None,
            rows_recorded: 0,
            plan: Plan::default(),
            phase: Phase::Instantiated,
            t0: 0.0,
            stop: None,
            time: 0.0,
            steps: 0,
        }
    }

    /// Load the FMU at `path` and instantiate it (co-simulation) as `name`.
    pub fn add_fmu(&mut self, name: &str, path: impl AsRef<Path>) -> Result<()> {
        self.add_fmu_with(name, path, FmuOptions::default())
    }

    /// [`System::add_fmu`] with explicit options.
    pub fn add_fmu_with(
        &mut self,
        name: &str,
        path: impl AsRef<Path>,
        opts: FmuOptions,
    ) -> Result<()> {
        let path = path.as_ref();
        if self.phase != Phase::Instantiated {
            return Err(Error::InvalidState(
                "FMUs must be added before initialize()".into(),
            ));
        }
        if name.is_empty() || name.contains(['.', ' ', ',']) {
            return Err(Error::InvalidArgument(format!(
                "instance name '{name}' must be non-empty and contain no '.', ',' or spaces"
            )));
        }
        if self.members.iter().any(|m| m.name == name) {
            return Err(Error::DuplicateInstance(name.to_owned()));
        }
        let import: Fmi2Import = fmi::import::from_path(path).map_err(|source| Error::Load {
            instance: name.to_owned(),
            path: path.to_owned(),
            source,
        })?;
        let xml = std::fs::read_to_string(import.archive_path().join("modelDescription.xml")).ok();
        let info = ModelInfo::from_description(import.model_description(), xml.as_deref());
        let instance = import
            .instantiate_cs(name, opts.visible, opts.logging_on)
            .map_err(|source| Error::Instantiate {
                instance: name.to_owned(),
                source,
            })?;
        log::debug!("loaded {name} from {}", path.display());
        self.members.push(Member {
            name: name.to_owned(),
            path: path.to_owned(),
            info,
            starts: Vec::new(),
            instance,
            _import: import,
        });
        Ok(())
    }

    /// Instance names in the order they were added.
    pub fn instance_names(&self) -> Vec<&str> {
        self.members.iter().map(|m| m.name.as_str()).collect()
    }

    /// Path the instance was loaded from.
    pub fn fmu_path(&self, instance: &str) -> Result<&Path> {
        Ok(&self.members[self.member(instance)?].path)
    }

    /// All variables of an instance, in model-description order.
    pub fn variables(&self, instance: &str) -> Result<&[VariableInfo]> {
        Ok(&self.members[self.member(instance)?].info.vars)
    }

    /// `DefaultExperiment` stop time and step size of an instance, if declared.
    pub fn default_experiment(&self, instance: &str) -> Result<(Option<f64>, Option<f64>)> {
        let m = &self.members[self.member(instance)?];
        Ok((m.info.default_stop, m.info.default_step))
    }

    fn member(&self, name: &str) -> Result<usize> {
        self.members
            .iter()
            .position(|m| m.name == name)
            .ok_or_else(|| Error::UnknownInstance {
                name: name.to_owned(),
                known: self.instance_names().join(", "),
            })
    }

    fn var(&self, r: &VarRef) -> Result<(usize, usize)> {
        let m = self.member(&r.instance)?;
        let v =
            *self.members[m]
                .info
                .by_name
                .get(&r.var)
                .ok_or_else(|| Error::UnknownVariable {
                    instance: r.instance.clone(),
                    var: r.var.clone(),
                })?;
        Ok((m, v))
    }

    fn var_info(&self, (m, v): (usize, usize)) -> &VariableInfo {
        &self.members[m].info.vars[v]
    }

    fn kind_of(&self, r: &VarRef, at: (usize, usize)) -> Result<VarKind> {
        self.var_info(at)
            .kind
            .ok_or_else(|| Error::UnsupportedType {
                instance: r.instance.clone(),
                var: r.var.clone(),
                found: "String/Enumeration".into(),
            })
    }

    fn var_names(&self) -> BTreeMap<String, Vec<String>> {
        self.members
            .iter()
            .map(|m| {
                (
                    m.name.clone(),
                    m.info.vars.iter().map(|v| v.name.clone()).collect(),
                )
            })
            .collect()
    }

    /// Connect an output to an input. Array shorthands (`plant.pose`) are expanded
    /// element-wise; names are resolved now, so unknown names fail here.
    pub fn connect(&mut self, from: VarRef, to: VarRef) -> Result<()> {
        self.add_connections(&[Connection::new(from, to)])
    }

    /// Add several connections (see [`System::connect`]). Nothing is added on error.
    pub fn add_connections(&mut self, conns: &[Connection]) -> Result<()> {
        if self.phase != Phase::Instantiated {
            return Err(Error::InvalidState(
                "connections must be made before initialize()".into(),
            ));
        }
        let expanded = expand_connections(conns, &self.var_names())?;
        let mut new = Vec::new();
        for c in &expanded {
            let from = self.var(&c.from)?;
            let to = self.var(&c.to)?;
            let (fi, ti) = (self.var_info(from), self.var_info(to));
            if fi.causality != Causality::Output {
                return Err(Error::Causality {
                    from: c.from.to_string(),
                    to: c.to.to_string(),
                    what: format!("{} is a {}, not an output", c.from, fi.causality.name()),
                });
            }
            if ti.causality != Causality::Input {
                return Err(Error::Causality {
                    from: c.from.to_string(),
                    to: c.to.to_string(),
                    what: format!("{} is a {}, not an input", c.to, ti.causality.name()),
                });
            }
            let fk = self.kind_of(&c.from, from)?;
            let tk = self.kind_of(&c.to, to)?;
            if fk != tk {
                return Err(Error::TypeMismatch {
                    from: c.from.to_string(),
                    from_type: fk.name(),
                    to: c.to.to_string(),
                    to_type: tk.name(),
                });
            }
            if let Some(prev) = self
                .conns
                .iter()
                .chain(new.iter())
                .find(|p: &&ResolvedConn| p.to == to)
            {
                return Err(Error::InputConnectedTwice {
                    to: c.to.to_string(),
                    first: self.name_of(prev.from),
                    second: c.from.to_string(),
                });
            }
            new.push(ResolvedConn { from, to, kind: fk });
        }
        self.conns.extend(new);
        Ok(())
    }

    fn name_of(&self, (m, v): (usize, usize)) -> String {
        format!(
            "{}.{}",
            self.members[m].name, self.members[m].info.vars[v].name
        )
    }

    fn vref(&self, at: (usize, usize)) -> VarRef {
        VarRef::new(&self.members[at.0].name, &self.var_info(at).name)
    }

    /// The (expanded) connections, in the order they were added.
    pub fn connections(&self) -> Vec<Connection> {
        self.conns
            .iter()
            .map(|c| Connection::new(self.vref(c.from), self.vref(c.to)))
            .collect()
    }

    fn links(&self) -> Vec<Link> {
        self.conns
            .iter()
            .map(|c| Link {
                from: self.vref(c.from),
                to: self.vref(c.to),
                feedthrough: self.members[c.from.0].info.feedthrough[&c.from.1].clone(),
            })
            .collect()
    }

    /// The exchange order: levels of connections, level 0 first (outputs that do
    /// not depend on connected inputs), each later level depending on earlier
    /// ones through direct feedthrough. Fails on an algebraic loop.
    pub fn exchange_levels(&self) -> Result<Vec<Vec<Connection>>> {
        let all = self.connections();
        Ok(schedule(&self.links())?
            .into_iter()
            .map(|lv| lv.into_iter().map(|i| all[i].clone()).collect())
            .collect())
    }

    /// Set a start value (applied in the instantiated state, before
    /// `fmi2EnterInitializationMode`). Integer values are accepted for Real
    /// variables and integral reals for Integer variables.
    pub fn set_start(&mut self, instance: &str, var: &str, value: impl Into<Value>) -> Result<()> {
        let value = value.into();
        let r = VarRef::new(instance, var);
        let at = self.var(&r)?;
        let info = self.var_info(at);
        let bad = |msg: String| Error::BadValue {
            instance: instance.to_owned(),
            var: var.to_owned(),
            value: value.to_string(),
            msg,
        };
        if !info.settable_at_start {
            return Err(bad(format!(
                "it is a {} that cannot be set before initialization",
                info.causality.name()
            )));
        }
        let kind = self.kind_of(&r, at)?;
        let value = value.coerce(kind).map_err(bad)?;
        if self.phase != Phase::Instantiated {
            return Err(Error::InvalidState(
                "start values must be set before initialize()".into(),
            ));
        }
        let starts = &mut self.members[at.0].starts;
        starts.retain(|(v, _)| *v != at.1);
        starts.push((at.1, value));
        Ok(())
    }

    /// Set a start value from text, parsed with the variable's declared type.
    pub fn set_start_text(&mut self, instance: &str, var: &str, text: &str) -> Result<()> {
        let r = VarRef::new(instance, var);
        let at = self.var(&r)?;
        let kind = self.kind_of(&r, at)?;
        let value = Value::parse_as(kind, text).map_err(|msg| Error::BadValue {
            instance: instance.to_owned(),
            var: var.to_owned(),
            value: text.to_owned(),
            msg,
        })?;
        self.set_start(instance, var, value)
    }

    /// Apply every entry of a preset to `instance` as start values. Errors name
    /// the preset file and line. Array shorthands: `K = 3` sets every `K[i]`,
    /// `K = [1, 2, 3]` sets them element-wise.
    pub fn apply_preset(&mut self, instance: &str, preset: &Preset) -> Result<()> {
        let m = self.member(instance)?;
        for e in &preset.entries {
            let names = &self.members[m].info.vars;
            let targets: Vec<String> = if self.members[m].info.by_name.contains_key(&e.name) {
                vec![e.name.clone()]
            } else {
                let all: Vec<String> = names.iter().map(|v| v.name.clone()).collect();
                let elems = crate::connections::array_elements(&all, &e.name);
                if elems.is_empty() {
                    return Err(preset
                        .error_at(e, format!("{instance} has no variable named '{}'", e.name)));
                }
                elems.into_iter().map(str::to_owned).collect()
            };
            let values: Vec<&str> = match split_list(&e.value) {
                Some(items) => items,
                None => vec![e.value.as_str(); targets.len()],
            };
            if values.len() != targets.len() {
                return Err(preset.error_at(
                    e,
                    format!(
                        "'{}' has {} elements but {} values were given",
                        e.name,
                        targets.len(),
                        values.len()
                    ),
                ));
            }
            for (t, v) in targets.iter().zip(values) {
                self.set_start_text(instance, t, v)
                    .map_err(|err| preset.error_at(e, err.to_string()))?;
            }
        }
        Ok(())
    }

    /// `vars` with the array shorthands expanded, each checked to exist with a
    /// supported type.
    fn expand_vars(&self, vars: &[VarRef]) -> Result<Vec<VarRef>> {
        let names = self.var_names();
        let mut out = Vec::new();
        for r in vars {
            let dummy = Connection::new(r.clone(), r.clone());
            for c in expand_connections(&[dummy], &names)? {
                let at = self.var(&c.from)?;
                self.kind_of(&c.from, at)?;
                out.push(c.from);
            }
        }
        Ok(out)
    }

    /// Choose the recorded variables (default: every output of every instance).
    /// Array shorthands are expanded.
    pub fn record(&mut self, vars: &[VarRef]) -> Result<()> {
        self.recorded = Some(self.expand_vars(vars)?);
        Ok(())
    }

    /// Choose variables read at every communication point, recorded or not
    /// (e.g. what an online summary needs); their values are
    /// [`System::monitored`]. Array shorthands are expanded. Default: none.
    pub fn monitor(&mut self, vars: &[VarRef]) -> Result<()> {
        self.monitored = self.expand_vars(vars)?;
        Ok(())
    }

    /// The values of the [`System::monitor`] variables at the current
    /// communication point, in that order (Integer and Boolean as numbers).
    pub fn monitored(&self) -> &[f64] {
        &self.plan.monitor.values
    }

    /// Record only every `n`-th communication point (the first and the last
    /// point of a run are always recorded).
    pub fn set_record_interval(&mut self, n: usize) {
        self.record_every = n.max(1);
    }

    /// Write every recorded row to the CSV file at `path` as it is recorded
    /// (the file is created at `initialize`, in the format of
    /// [`Recorder::write_csv`]); with `keep_rows` false the rows are not kept
    /// in memory as well, so that memory stays constant however long the run
    /// ([`System::recorder`] then stays empty). Call
    /// [`System::finish_stream`] at the end, also after a failed run.
    pub fn stream_rows(&mut self, path: impl Into<PathBuf>, keep_rows: bool) {
        self.stream_path = Some(path.into());
        self.keep_rows = keep_rows;
    }

    /// Flush and close the stream of [`System::stream_rows`]: its path and
    /// the rows written, or None without a stream.
    pub fn finish_stream(&mut self) -> Result<Option<(PathBuf, usize)>> {
        self.stream.take().map(CsvStream::finish).transpose()
    }

    /// Rows recorded so far (kept in memory or not).
    pub fn rows_recorded(&self) -> usize {
        self.rows_recorded
    }

    /// The row recorded last (time first), kept in memory or not.
    pub fn last_row(&self) -> Option<&[f64]> {
        (self.rows_recorded > 0).then_some(&self.plan.record.values[..])
    }

    /// Start and (optional) stop time given to `fmi2SetupExperiment`.
    pub fn setup_experiment(&mut self, t0: f64, stop: Option<f64>) -> Result<()> {
        if self.phase != Phase::Instantiated {
            return Err(Error::InvalidState(
                "setup_experiment must come before initialize()".into(),
            ));
        }
        self.t0 = t0;
        self.time = t0;
        self.stop = stop;
        Ok(())
    }

    /// setupExperiment, start values, enterInitializationMode, exchange,
    /// exitInitializationMode, exchange, and record the first row at t0.
    pub fn initialize(&mut self) -> Result<()> {
        if self.phase != Phase::Instantiated {
            return Err(Error::InvalidState(
                "initialize() was already called".into(),
            ));
        }
        self.build_plan()?;
        let (t0, stop) = (self.t0, self.stop);
        for m in &mut self.members {
            let n = m.name.clone();
            check(
                &n,
                "fmi2SetupExperiment",
                t0,
                m.instance.setup_experiment(None, t0, stop),
            )?;
            for &(v, value) in &m.starts {
                let vr = [m.info.vars[v].value_reference];
                let r = match value {
                    Value::Real(x) => m.instance.set_real(&vr, &[x]),
                    Value::Integer(i) => m.instance.set_integer(&vr, &[i]),
                    Value::Boolean(b) => m.instance.set_boolean(&vr, &[i32::from(b)]),
                };
                check(&n, "fmi2Set (start value)", t0, r).map_err(|e| Error::BadValue {
                    instance: n.clone(),
                    var: m.info.vars[v].name.clone(),
                    value: value.to_string(),
                    msg: e.to_string(),
                })?;
            }
            check(
                &n,
                "fmi2EnterInitializationMode",
                t0,
                m.instance.enter_initialization_mode(),
            )?;
        }
        self.exchange()?;
        for m in &mut self.members {
            check(
                &m.name,
                "fmi2ExitInitializationMode",
                t0,
                m.instance.exit_initialization_mode(),
            )?;
        }
        self.phase = Phase::Initialized;
        self.exchange()?;
        self.steps = 0;
        self.read_monitor()?;
        self.record_row()?;
        Ok(())
    }

    /// Position and type of each variable.
    fn resolve(&self, vars: &[VarRef]) -> Result<Vec<((usize, usize), VarKind)>> {
        vars.iter()
            .map(|r| {
                let at = self.var(r)?;
                Ok((at, self.kind_of(r, at)?))
            })
            .collect()
    }

    /// The readout of `vars` into `values[offset..]`. A variable the exchange
    /// reads (the source of a connection) is copied from the exchange buffer,
    /// one of `monitored` from the monitor's values: the value the master
    /// passed on at this point, not read a second time (the same for an FMU
    /// whose outputs depend only on the inputs it declares). The rest is read
    /// by one batched get per instance and type.
    fn readout(
        &self,
        vars: &[((usize, usize), VarKind)],
        offset: usize,
        monitored: &[((usize, usize), VarKind)],
    ) -> Result<Readout> {
        let mut copies = Vec::new();
        let mut items = Vec::new();
        for (k, &(at, kind)) in vars.iter().enumerate() {
            let i = offset + k;
            if let Some(slot) = self.conns.iter().position(|c| c.from == at) {
                let from = match kind {
                    VarKind::Real => Source::Real(slot),
                    _ => Source::Int(slot),
                };
                copies.push((i, from));
            } else if let Some(j) = monitored.iter().position(|m| m.0 == at) {
                copies.push((i, Source::Monitor(j)));
            } else {
                items.push((at.0, kind, self.var_info(at).value_reference, i));
            }
        }
        Ok(Readout {
            reads: group(items),
            copies,
            values: vec![0.0; offset + vars.len()],
        })
    }

    fn build_plan(&mut self) -> Result<()> {
        let levels = schedule(&self.links())?;
        let n = self.conns.len();
        let mut stages = Vec::new();
        for lv in levels {
            let gets = group(lv.iter().map(|&i| {
                let c = &self.conns[i];
                (c.from.0, c.kind, self.var_info(c.from).value_reference, i)
            }));
            let sets = group(lv.iter().map(|&i| {
                let c = &self.conns[i];
                (c.to.0, c.kind, self.var_info(c.to).value_reference, i)
            }));
            stages.push(Stage { gets, sets });
        }
        let recorded: Vec<VarRef> = match &self.recorded {
            Some(r) => r.clone(),
            None => self
                .members
                .iter()
                .flat_map(|m| {
                    m.info
                        .vars
                        .iter()
                        .filter(|v| v.causality == Causality::Output && v.kind.is_some())
                        .map(|v| VarRef::new(&m.name, &v.name))
                })
                .collect(),
        };
        let monitored = self.resolve(&self.monitored)?;
        let monitor = self.readout(&monitored, 0, &[])?;
        let record = self.readout(&self.resolve(&recorded)?, 1, &monitored)?;
        self.recorder = Recorder::new(recorded.iter().map(|r| r.to_string()));
        self.rows_recorded = 0;
        self.stream = match &self.stream_path {
            Some(path) => Some(CsvStream::create(path, self.recorder.columns())?),
            None => None,
        };
        self.plan = Plan {
            stages,
            real_buf: vec![0.0; n],
            int_buf: vec![0; n],
            monitor,
            record,
        };
        for (i, st) in self.plan.stages.iter().enumerate() {
            for b in &st.gets {
                log::debug!(
                    "exchange level {i}: read {} {} value(s) of {}",
                    b.vrs.len(),
                    b.kind,
                    self.members[b.member].name
                );
            }
        }
        Ok(())
    }

    /// Output -> input exchange at the current communication point, level by level.
    fn exchange(&mut self) -> Result<()> {
        let t = self.time;
        let System { members, plan, .. } = self;
        let Plan {
            stages,
            real_buf,
            int_buf,
            ..
        } = plan;
        for st in stages.iter_mut() {
            for b in st.gets.iter_mut() {
                let m = &mut members[b.member];
                read_batch(m, b, t)?;
                match b.kind {
                    VarKind::Real => {
                        for (&slot, &v) in b.slots.iter().zip(&b.real) {
                            real_buf[slot] = v;
                        }
                    }
                    _ => {
                        for (&slot, &v) in b.slots.iter().zip(&b.int) {
                            int_buf[slot] = v;
                        }
                    }
                }
            }
            for b in st.sets.iter_mut() {
                let m = &mut members[b.member];
                let name = &m.name;
                let r = match b.kind {
                    VarKind::Real => {
                        for (v, &slot) in b.real.iter_mut().zip(&b.slots) {
                            *v = real_buf[slot];
                        }
                        m.instance.set_real(&b.vrs, &b.real)
                    }
                    VarKind::Integer | VarKind::Boolean => {
                        for (v, &slot) in b.int.iter_mut().zip(&b.slots) {
                            *v = int_buf[slot];
                        }
                        if b.kind == VarKind::Integer {
                            m.instance.set_integer(&b.vrs, &b.int)
                        } else {
                            m.instance.set_boolean(&b.vrs, &b.int)
                        }
                    }
                };
                check(name, set_call(b.kind), t, r)?;
            }
        }
        Ok(())
    }

    /// Read the monitored variables at the current point (after the exchange).
    fn read_monitor(&mut self) -> Result<()> {
        let Plan {
            real_buf,
            int_buf,
            monitor,
            ..
        } = &mut self.plan;
        monitor.fill(&mut self.members, (real_buf, int_buf), &[], self.time)
    }

    /// Record a row at the current point (after [`System::read_monitor`]).
    fn record_row(&mut self) -> Result<()> {
        let t = self.time;
        let Plan {
            real_buf,
            int_buf,
            monitor,
            record,
            ..
        } = &mut self.plan;
        record.values[0] = t;
        record.fill(&mut self.members, (real_buf, int_buf), &monitor.values, t)?;
        if self.keep_rows {
            self.recorder.push_row(&record.values);
        }
        if let Some(stream) = &mut self.stream {
            stream.push_row(&record.values)?;
        }
        self.rows_recorded += 1;
        Ok(())
    }

    /// One communication step of size `h` from the current time: every FMU does
    /// `fmi2DoStep(t, h)`, then outputs are exchanged at `t + h` and recorded.
    pub fn step(&mut self, h: f64) -> Result<()> {
        let t_next = self.time + h;
        self.step_to(h, t_next, false)
    }

    fn step_to(&mut self, h: f64, t_next: f64, force_record: bool) -> Result<()> {
        if self.phase != Phase::Initialized {
            return Err(Error::InvalidState(
                "step() needs an initialized, not terminated system".into(),
            ));
        }
        if !(h > 0.0 && h.is_finite()) {
            return Err(Error::InvalidArgument(format!(
                "communication step must be > 0, got {h}"
            )));
        }
        let t = self.time;
        for m in &mut self.members {
            let r = m.instance.do_step(t, h, true);
            if let Err(e) = r {
                let mut status = format!("{e}");
                if matches!(e, Fmi2Error::Discard) {
                    if let Ok(ts) = m.instance.last_successful_time() {
                        status.push_str(&format!(" (last successful time {ts})"));
                    }
                    if let Ok(true) = m.instance.terminated() {
                        status.push_str(" (the FMU asks to terminate)");
                    }
                }
                return Err(Error::Fmi {
                    instance: m.name.clone(),
                    call: "fmi2DoStep",
                    status,
                    time: t,
                });
            }
            check(&m.name, "fmi2DoStep", t, r)?;
        }
        self.time = t_next;
        self.steps += 1;
        self.exchange()?;
        self.read_monitor()?;
        if force_record || self.steps % self.record_every == 0 {
            self.record_row()?;
        }
        Ok(())
    }

    /// Initialize if needed (start time as set by `setup_experiment`, default 0)
    /// and step with `h` until `stop`. The number of steps is
    /// `round((stop - t)/h)` when that is within 1e-9 relative of an integer,
    /// otherwise the last step is shortened to land on `stop`. `observer` is
    /// called after initialization and after every step; an error it returns
    /// stops the run.
    pub fn run<F>(&mut self, stop: f64, h: f64, mut observer: F) -> Result<()>
    where
        F: FnMut(&mut System, StepInfo) -> Result<()>,
    {
        if !(h > 0.0 && h.is_finite()) {
            return Err(Error::InvalidArgument(format!(
                "communication step must be > 0, got {h}"
            )));
        }
        if self.phase == Phase::Instantiated {
            if self.stop.is_none() {
                self.stop = Some(stop);
            }
            self.initialize()?;
        }
        let start = self.time;
        if stop.is_nan() || stop < start {
            return Err(Error::InvalidArgument(format!(
                "stop time {stop} is before the current time {start}"
            )));
        }
        let span = stop - start;
        let ratio = span / h;
        let total = if (ratio - ratio.round()).abs() <= 1e-9 * ratio.max(1.0) {
            ratio.round() as usize
        } else {
            ratio.ceil() as usize
        };
        // One row per recorded step, and the forced last one.
        if self.keep_rows {
            self.recorder.reserve_rows(total / self.record_every + 1);
        }
        observer(
            self,
            StepInfo {
                step: 0,
                total_steps: total,
                time: start,
                stop,
            },
        )?;
        for k in 0..total {
            let last = k + 1 == total;
            let t_next = if last {
                stop
            } else {
                start + (k + 1) as f64 * h
            };
            let hk = t_next - self.time;
            self.step_to(hk, t_next, last)?;
            observer(
                self,
                StepInfo {
                    step: k + 1,
                    total_steps: total,
                    time: t_next,
                    stop,
                },
            )?;
        }
        Ok(())
    }

    /// Current communication point.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Read any variable of an instance now.
    pub fn get(&mut self, instance: &str, var: &str) -> Result<Value> {
        let r = VarRef::new(instance, var);
        let at = self.var(&r)?;
        let kind = self.kind_of(&r, at)?;
        let vr = self.var_info(at).value_reference;
        let t = self.time;
        let m = &mut self.members[at.0];
        let mut b = Batch::new(at.0, kind);
        b.push(vr, 0);
        read_batch(m, &mut b, t)?;
        Ok(match kind {
            VarKind::Real => Value::Real(b.real[0]),
            VarKind::Integer => Value::Integer(b.int[0]),
            VarKind::Boolean => Value::Boolean(b.int[0] != 0),
        })
    }

    /// Set a variable now (after initialization: inputs and tunable parameters),
    /// e.g. an unconnected disturbance input between steps.
    pub fn set(&mut self, instance: &str, var: &str, value: impl Into<Value>) -> Result<()> {
        if self.phase == Phase::Instantiated {
            return self.set_start(instance, var, value);
        }
        let r = VarRef::new(instance, var);
        let at = self.var(&r)?;
        let kind = self.kind_of(&r, at)?;
        let value = value.into();
        let value = value.coerce(kind).map_err(|msg| Error::BadValue {
            instance: instance.to_owned(),
            var: var.to_owned(),
            value: value.to_string(),
            msg,
        })?;
        let vr = [self.var_info(at).value_reference];
        let t = self.time;
        let m = &mut self.members[at.0];
        let r = match value {
            Value::Real(x) => m.instance.set_real(&vr, &[x]),
            Value::Integer(i) => m.instance.set_integer(&vr, &[i]),
            Value::Boolean(b) => m.instance.set_boolean(&vr, &[i32::from(b)]),
        };
        check(&m.name, set_call(kind), t, r)
    }

    /// The recorded time series so far.
    pub fn recorder(&self) -> &Recorder {
        &self.recorder
    }

    /// Take the recorded time series out of the system.
    pub fn take_recorder(&mut self) -> Recorder {
        let cols = self.recorder.columns()[1..].to_vec();
        std::mem::replace(&mut self.recorder, Recorder::new(cols))
    }

    /// Serialize the FMU state of every instance (needs `canSerializeFMUstate`).
    pub fn serialize_states(&mut self) -> Result<Vec<(String, Vec<u8>)>> {
        let t = self.time;
        let mut out = Vec::new();
        for m in &mut self.members {
            let state = m.instance.get_fmu_state().map_err(|e| Error::Fmi {
                instance: m.name.clone(),
                call: "fmi2GetFMUstate",
                status: e.to_string(),
                time: t,
            })?;
            let bytes = m
                .instance
                .serialize_fmu_state(&state)
                .map_err(|e| Error::Fmi {
                    instance: m.name.clone(),
                    call: "fmi2SerializeFMUstate",
                    status: e.to_string(),
                    time: t,
                })?;
            out.push((m.name.clone(), bytes));
        }
        Ok(out)
    }

    /// `fmi2Terminate` on every instance (they are freed on drop).
    pub fn terminate(&mut self) -> Result<()> {
        if self.phase != Phase::Initialized {
            return Ok(());
        }
        self.phase = Phase::Terminated;
        let t = self.time;
        for m in &mut self.members {
            check(&m.name, "fmi2Terminate", t, m.instance.terminate())?;
        }
        Ok(())
    }

    /// `fmi2Reset` on every instance: back to the instantiated state, with the
    /// same connections and start values; call `initialize()`/`run()` again.
    pub fn reset(&mut self) -> Result<()> {
        let t = self.time;
        for m in &mut self.members {
            check(&m.name, "fmi2Reset", t, m.instance.reset())?;
        }
        self.phase = Phase::Instantiated;
        self.time = self.t0;
        self.steps = 0;
        Ok(())
    }
}

fn set_call(kind: VarKind) -> &'static str {
    match kind {
        VarKind::Real => "fmi2SetReal",
        VarKind::Integer => "fmi2SetInteger",
        VarKind::Boolean => "fmi2SetBoolean",
    }
}

fn read_batch(m: &mut Member, b: &mut Batch, t: f64) -> Result<()> {
    let (call, r) = match b.kind {
        VarKind::Real => ("fmi2GetReal", m.instance.get_real(&b.vrs, &mut b.real)),
        VarKind::Integer => ("fmi2GetInteger", m.instance.get_integer(&b.vrs, &mut b.int)),
        VarKind::Boolean => ("fmi2GetBoolean", m.instance.get_boolean(&b.vrs, &mut b.int)),
    };
    check(&m.name, call, t, r)
}

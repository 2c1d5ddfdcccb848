//! The co-simulation system: FMU instances, connections, start values,
//! initialization, stepping, recording.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use fmi::fmi2::instance::Common;

use super::connections::{expand_connections, Connection, VarRef};
use super::error::{Error, Result};
use super::exchange::{self, Conn, Coupling, Plan};
use super::instance::{check, Batch, FmuOptions, Member};
use super::model::{Causality, VariableInfo};
use super::recorder::{CsvStream, Recorder};
use super::value::{Value, VarKind};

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

/// Where a [`System`] is in the FMI state machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Phase {
    Instantiated,
    Initialized,
    Terminated,
}

/// A set of FMU instances coupled by connections, stepped at a fixed
/// communication step with a [`Coupling`] scheme (master/README.md).
pub struct System {
    pub(super) members: Vec<Member>,
    pub(super) conns: Vec<Conn>,
    pub(super) coupling: Coupling,
    pub(super) recorded: Option<Vec<VarRef>>,
    pub(super) monitored: Vec<VarRef>,
    pub(super) record_every: usize,
    pub(super) recorder: Recorder,
    /// Whether recorded rows are kept in `recorder` (else only streamed).
    pub(super) keep_rows: bool,
    /// Where recorded rows are streamed, from `initialize` on.
    pub(super) stream_path: Option<PathBuf>,
    pub(super) stream: Option<CsvStream>,
    pub(super) rows_recorded: usize,
    pub(super) plan: Plan,
    pub(super) phase: Phase,
    pub(super) t0: f64,
    pub(super) stop: Option<f64>,
    pub(super) time: f64,
    pub(super) steps: usize,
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
            coupling: Coupling::default(),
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
        self.members.push(Member::load(name, path, opts)?);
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

    pub(super) fn member(&self, name: &str) -> Result<usize> {
        self.members
            .iter()
            .position(|m| m.name == name)
            .ok_or_else(|| Error::UnknownInstance {
                name: name.to_owned(),
                known: self.instance_names().join(", "),
            })
    }

    pub(super) fn var(&self, r: &VarRef) -> Result<(usize, usize)> {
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

    pub(super) fn var_info(&self, (m, v): (usize, usize)) -> &VariableInfo {
        &self.members[m].info.vars[v]
    }

    pub(super) fn kind_of(&self, r: &VarRef, at: (usize, usize)) -> Result<VarKind> {
        self.var_info(at)
            .kind
            .ok_or_else(|| Error::UnsupportedType {
                instance: r.instance.clone(),
                var: r.var.clone(),
                found: "String/Enumeration".into(),
            })
    }

    pub(super) fn var_names(&self) -> BTreeMap<String, Vec<String>> {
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

    /// Connect an output to an input. Array shorthands (`a.y`) are expanded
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
                .find(|p: &&Conn| p.to == to)
            {
                return Err(Error::InputConnectedTwice {
                    to: c.to.to_string(),
                    first: self.name_of(prev.from),
                    second: c.from.to_string(),
                });
            }
            new.push(Conn { from, to, kind: fk });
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

    /// Choose the coupling scheme (before `initialize()`; default
    /// [`Coupling::GaussSeidel`]).
    pub fn set_coupling(&mut self, coupling: Coupling) -> Result<()> {
        if self.phase != Phase::Instantiated {
            return Err(Error::InvalidState(
                "the coupling must be chosen before initialize()".into(),
            ));
        }
        self.coupling = coupling;
        Ok(())
    }

    /// The coupling scheme.
    pub fn coupling(&self) -> Coupling {
        self.coupling
    }

    /// The exchange order: levels of connections, each read and then set in
    /// turn. Gauss-Seidel: level 0 first (outputs that do not depend on
    /// connected inputs), each later level depending on earlier ones through
    /// direct feedthrough; fails on an algebraic loop. Jacobi: one level
    /// holding every connection.
    pub fn exchange_levels(&self) -> Result<Vec<Vec<Connection>>> {
        let all = self.connections();
        Ok(exchange::levels(&self.members, &self.conns, self.coupling)?
            .into_iter()
            .map(|lv| lv.into_iter().map(|i| all[i].clone()).collect())
            .collect())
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

    /// setupExperiment, start values, enterInitializationMode, exchange (in
    /// the feedthrough order whichever the coupling, see
    /// `exchange::init_levels`), exitInitializationMode, exchange (the
    /// coupling's), and record the first row at t0.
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
            for (v, value) in m.starts.clone() {
                let vr = m.info.vars[v].value_reference;
                m.set_value(vr, value, t0).map_err(|e| Error::BadValue {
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
        self.plan.exchange_init(&mut self.members, t0)?;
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

    /// Output -> input exchange at the current communication point.
    fn exchange(&mut self) -> Result<()> {
        self.plan.exchange(&mut self.members, self.time)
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
            m.do_step(t, h)?;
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
        b.read(m, t)?;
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
        let vr = self.var_info(at).value_reference;
        let t = self.time;
        self.members[at.0].set_value(vr, value, t)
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

//! One FMU instance as the engine talks to it: loading and instantiation,
//! batched gets and sets, and the mapping of FMI call results to [`Error`]s.

use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::{Fmi2Error, Fmi2Res};
use fmi::traits::FmiImport;

use super::error::{Error, Result};
use super::model::ModelInfo;
use super::value::{Value, VarKind};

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

/// A loaded, instantiated co-simulation FMU.
pub(super) struct Member {
    pub name: String,
    pub path: PathBuf,
    pub info: ModelInfo,
    /// Start values (position in `info.vars`, value) applied before initialization.
    pub starts: Vec<(usize, Value)>,
    // Declared before `_import`: the instance is freed before the unzipped FMU.
    pub instance: InstanceCS,
    _import: Fmi2Import,
}

impl Member {
    /// Unzip the FMU at `path`, read its model description and instantiate it
    /// (co-simulation) as `name`.
    pub fn load(name: &str, path: &Path, opts: FmuOptions) -> Result<Member> {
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
        Ok(Member {
            name: name.to_owned(),
            path: path.to_owned(),
            info,
            starts: Vec::new(),
            instance,
            _import: import,
        })
    }

    /// Set one variable now.
    pub fn set_value(&mut self, vr: u32, value: Value, t: f64) -> Result<()> {
        let vr = [vr];
        let r = match value {
            Value::Real(x) => self.instance.set_real(&vr, &[x]),
            Value::Integer(i) => self.instance.set_integer(&vr, &[i]),
            Value::Boolean(b) => self.instance.set_boolean(&vr, &[i32::from(b)]),
        };
        check(&self.name, set_call(value.kind()), t, r)
    }

    /// `fmi2DoStep(t, h)`; a Discard says the last successful time and
    /// whether the FMU asks to terminate.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        let r = self.instance.do_step(t, h, true);
        if let Err(e) = r {
            let mut status = format!("{e}");
            if matches!(e, Fmi2Error::Discard) {
                if let Ok(ts) = self.instance.last_successful_time() {
                    status.push_str(&format!(" (last successful time {ts})"));
                }
                if let Ok(true) = self.instance.terminated() {
                    status.push_str(" (the FMU asks to terminate)");
                }
            }
            return Err(Error::Fmi {
                instance: self.name.clone(),
                call: "fmi2DoStep",
                status,
                time: t,
            });
        }
        check(&self.name, "fmi2DoStep", t, r)
    }
}

/// One batched get or set of variables of one kind on one instance.
#[derive(Debug)]
pub(super) struct Batch {
    pub member: usize,
    pub kind: VarKind,
    pub vrs: Vec<u32>,
    /// For the exchange: slot in the exchange buffer; in a readout: index
    /// into its values.
    pub slots: Vec<usize>,
    pub real: Vec<f64>,
    pub int: Vec<i32>,
}

impl Batch {
    pub fn new(member: usize, kind: VarKind) -> Batch {
        Batch {
            member,
            kind,
            vrs: Vec::new(),
            slots: Vec::new(),
            real: Vec::new(),
            int: Vec::new(),
        }
    }

    pub fn push(&mut self, vr: u32, slot: usize) {
        self.vrs.push(vr);
        self.slots.push(slot);
        self.real.push(0.0);
        self.int.push(0);
    }

    /// `(member, kind, value reference, slot)` items grouped into one batch
    /// per member and kind, in order of first appearance.
    pub fn group(items: impl IntoIterator<Item = (usize, VarKind, u32, usize)>) -> Vec<Batch> {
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

    /// Read the batch's variables into `real` / `int`.
    pub fn read(&mut self, m: &mut Member, t: f64) -> Result<()> {
        let (call, r) = match self.kind {
            VarKind::Real => (
                "fmi2GetReal",
                m.instance.get_real(&self.vrs, &mut self.real),
            ),
            VarKind::Integer => (
                "fmi2GetInteger",
                m.instance.get_integer(&self.vrs, &mut self.int),
            ),
            VarKind::Boolean => (
                "fmi2GetBoolean",
                m.instance.get_boolean(&self.vrs, &mut self.int),
            ),
        };
        check(&m.name, call, t, r)
    }

    /// Set the batch's variables from `real` / `int`.
    pub fn write(&self, m: &mut Member, t: f64) -> Result<()> {
        let r = match self.kind {
            VarKind::Real => m.instance.set_real(&self.vrs, &self.real),
            VarKind::Integer => m.instance.set_integer(&self.vrs, &self.int),
            VarKind::Boolean => m.instance.set_boolean(&self.vrs, &self.int),
        };
        check(&m.name, set_call(self.kind), t, r)
    }
}

/// Map an fmi call result to ours: Warning is logged and accepted, everything
/// other than OK/Warning is an error naming the instance and the call.
/// Inlined test for OK (several calls per step), the rest out of line.
#[inline]
pub(super) fn check(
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

fn set_call(kind: VarKind) -> &'static str {
    match kind {
        VarKind::Real => "fmi2SetReal",
        VarKind::Integer => "fmi2SetInteger",
        VarKind::Boolean => "fmi2SetBoolean",
    }
}

//! The exchange plan: which outputs are read and which inputs set at a
//! communication point, in which order (the coupling scheme), in batched
//! calls; and the readouts of the monitored and recorded variables.

use std::fmt;

use super::connections::VarRef;
use super::error::{Error, Result};
use super::instance::{Batch, Member};
use super::schedule::{schedule, Feedthrough, Link};
use super::value::VarKind;

/// How the FMUs are coupled at a communication point (master/README.md,
/// "Coupling schemes"). Both step every FMU from the same `t_k`; they differ
/// in the exchange that follows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Coupling {
    /// Outputs read and inputs set level by level in the order of direct
    /// feedthrough: an output with feedthrough is read after its inputs are
    /// set, so it is passed on at the same communication point. Algebraic
    /// loops are refused.
    #[default]
    GaussSeidel,
    /// Every connected output read, then every connected input set ("step
    /// all, then exchange all", as libcosim and ecos do): an output with
    /// feedthrough is passed on computed from the inputs its FMU held over
    /// the last step, one communication step late.
    Jacobi,
}

impl Coupling {
    /// `gauss-seidel` or `jacobi`.
    pub fn name(self) -> &'static str {
        match self {
            Coupling::GaussSeidel => "gauss-seidel",
            Coupling::Jacobi => "jacobi",
        }
    }
}

impl fmt::Display for Coupling {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Coupling {
    type Err = Error;
    fn from_str(s: &str) -> Result<Coupling> {
        match s {
            "gauss-seidel" => Ok(Coupling::GaussSeidel),
            "jacobi" => Ok(Coupling::Jacobi),
            _ => Err(Error::InvalidArgument(format!(
                "unknown coupling '{s}' (gauss-seidel or jacobi)"
            ))),
        }
    }
}

/// A variable: (member, position in its model description's variables).
pub(super) type At = (usize, usize);

/// A connection with both ends resolved.
#[derive(Clone, Debug)]
pub(super) struct Conn {
    pub from: At,
    pub to: At,
    pub kind: VarKind,
}

/// The connections as the scheduler sees them.
pub(super) fn links(members: &[Member], conns: &[Conn]) -> Vec<Link> {
    let vref = |(m, v): At| VarRef::new(&members[m].name, &members[m].info.vars[v].name);
    conns
        .iter()
        .map(|c| Link {
            from: vref(c.from),
            to: vref(c.to),
            feedthrough: feedthrough(members, c.from).clone(),
        })
        .collect()
}

fn feedthrough(members: &[Member], (m, v): At) -> &Feedthrough {
    &members[m].info.feedthrough[&v]
}

/// The exchange levels (indices into `conns`), exchanged in this order:
/// for Gauss-Seidel the levels of direct feedthrough (fails on an algebraic
/// loop), for Jacobi one level holding every connection.
pub(super) fn levels(
    members: &[Member],
    conns: &[Conn],
    coupling: Coupling,
) -> Result<Vec<Vec<usize>>> {
    match coupling {
        Coupling::GaussSeidel => schedule(&links(members, conns)),
        Coupling::Jacobi if conns.is_empty() => Ok(Vec::new()),
        Coupling::Jacobi => Ok(vec![(0..conns.len()).collect()]),
    }
}

/// The exchange levels in initialization mode: the Gauss-Seidel levels
/// whichever the coupling (what libcosim's and ecos's Jacobi iterations in
/// initialization mode reach when no feedthrough closes a loop); for Jacobi
/// with a feedthrough loop, its one level.
pub(super) fn init_levels(
    members: &[Member],
    conns: &[Conn],
    coupling: Coupling,
) -> Result<Vec<Vec<usize>>> {
    match (schedule(&links(members, conns)), coupling) {
        (Err(Error::AlgebraicLoop { .. }), Coupling::Jacobi) => {
            levels(members, conns, Coupling::Jacobi)
        }
        (result, _) => result,
    }
}

/// The gets and then the sets of one exchange level.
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
pub(super) struct Readout {
    /// Batches whose `slots` are indices into `values`.
    reads: Vec<Batch>,
    /// (index into `values`, source).
    copies: Vec<(usize, Source)>,
    pub values: Vec<f64>,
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
            b.read(&mut members[b.member], t)?;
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

/// Everything read and set at a communication point, prepared once.
#[derive(Debug, Default)]
pub(super) struct Plan {
    stages: Vec<Stage>,
    /// The stages of the exchange in initialization mode.
    init_stages: Vec<Stage>,
    real_buf: Vec<f64>,
    int_buf: Vec<i32>,
    /// Read at every communication point.
    pub monitor: Readout,
    /// Read at the recorded points; `values[0]` is the time.
    pub record: Readout,
}

/// The levels of an exchange plan: at the communication points (from
/// [`levels`]) and in initialization mode (from [`init_levels`]).
pub(super) struct Levels {
    pub step: Vec<Vec<usize>>,
    pub init: Vec<Vec<usize>>,
}

impl Plan {
    /// The plan of `conns` exchanged in `levels`, with the `monitored`
    /// variables read at every point and the `recorded` ones (after the
    /// time) at the recorded points.
    ///
    /// A monitored or recorded variable the exchange reads (the source of a
    /// connection) is copied from the exchange buffer where that equals what
    /// a read after the exchange gives ([`copyable_sources`]), one that is
    /// monitored from the monitor's values: not read a second time. The rest
    /// is read by one batched get per instance and type.
    pub fn new(
        members: &[Member],
        conns: &[Conn],
        levels: &Levels,
        monitored: &[(At, VarKind)],
        recorded: &[(At, VarKind)],
    ) -> Plan {
        let vr = |(m, v): At| members[m].info.vars[v].value_reference;
        let stages_of = |levels: &[Vec<usize>]| -> Vec<Stage> {
            levels
                .iter()
                .map(|lv| Stage {
                    gets: Batch::group(lv.iter().map(|&i| {
                        let c = &conns[i];
                        (c.from.0, c.kind, vr(c.from), i)
                    })),
                    sets: Batch::group(lv.iter().map(|&i| {
                        let c = &conns[i];
                        (c.to.0, c.kind, vr(c.to), i)
                    })),
                })
                .collect()
        };
        let copyable = copyable_sources(members, conns, &levels.step);
        let readout = |vars: &[(At, VarKind)], offset: usize, monitored: &[(At, VarKind)]| {
            let mut copies = Vec::new();
            let mut items = Vec::new();
            for (k, &(at, kind)) in vars.iter().enumerate() {
                let i = offset + k;
                let slot = conns
                    .iter()
                    .position(|c| c.from == at)
                    .filter(|&slot| copyable[slot]);
                if let Some(slot) = slot {
                    let from = match kind {
                        VarKind::Real => Source::Real(slot),
                        _ => Source::Int(slot),
                    };
                    copies.push((i, from));
                } else if let Some(j) = monitored.iter().position(|m| m.0 == at) {
                    copies.push((i, Source::Monitor(j)));
                } else {
                    items.push((at.0, kind, vr(at), i));
                }
            }
            Readout {
                reads: Batch::group(items),
                copies,
                values: vec![0.0; offset + vars.len()],
            }
        };
        let stages = stages_of(&levels.step);
        for (i, st) in stages.iter().enumerate() {
            for b in &st.gets {
                log::debug!(
                    "exchange level {i}: read {} {} value(s) of {}",
                    b.vrs.len(),
                    b.kind,
                    members[b.member].name
                );
            }
        }
        Plan {
            stages,
            init_stages: stages_of(&levels.init),
            real_buf: vec![0.0; conns.len()],
            int_buf: vec![0; conns.len()],
            monitor: readout(monitored, 0, &[]),
            record: readout(recorded, 1, monitored),
        }
    }

    /// Output -> input exchange at the current communication point, level by
    /// level: in each level every output is read, then every input set.
    pub fn exchange(&mut self, members: &mut [Member], t: f64) -> Result<()> {
        let Plan {
            stages,
            real_buf,
            int_buf,
            ..
        } = self;
        run_stages(stages, (real_buf, int_buf), members, t)
    }

    /// The exchange in initialization mode.
    pub fn exchange_init(&mut self, members: &mut [Member], t: f64) -> Result<()> {
        let Plan {
            init_stages,
            real_buf,
            int_buf,
            ..
        } = self;
        run_stages(init_stages, (real_buf, int_buf), members, t)
    }

    /// Read the monitored variables at the current point (after the exchange).
    pub fn read_monitor(&mut self, members: &mut [Member], t: f64) -> Result<()> {
        let Plan {
            real_buf,
            int_buf,
            monitor,
            ..
        } = self;
        monitor.fill(members, (real_buf, int_buf), &[], t)
    }

    /// Read the recorded row at the current point (after
    /// [`Plan::read_monitor`]) into `record.values`, time first.
    pub fn read_record(&mut self, members: &mut [Member], t: f64) -> Result<&[f64]> {
        let Plan {
            real_buf,
            int_buf,
            monitor,
            record,
            ..
        } = self;
        record.values[0] = t;
        record.fill(members, (real_buf, int_buf), &monitor.values, t)?;
        Ok(&record.values)
    }
}

/// Every stage in turn: its outputs read into the buffers, then its inputs
/// set from them.
fn run_stages(
    stages: &mut [Stage],
    (real_buf, int_buf): (&mut [f64], &mut [i32]),
    members: &mut [Member],
    t: f64,
) -> Result<()> {
    for st in stages.iter_mut() {
        for b in st.gets.iter_mut() {
            b.read(&mut members[b.member], t)?;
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
            match b.kind {
                VarKind::Real => {
                    for (v, &slot) in b.real.iter_mut().zip(&b.slots) {
                        *v = real_buf[slot];
                    }
                }
                VarKind::Integer | VarKind::Boolean => {
                    for (v, &slot) in b.int.iter_mut().zip(&b.slots) {
                        *v = int_buf[slot];
                    }
                }
            }
            b.write(&mut members[b.member], t)?;
        }
    }
    Ok(())
}

/// For each connection, whether the value its exchange read equals what the
/// source output holds after the exchange, so that a readout may copy it
/// instead of reading it again: unless an input the output depends on is set
/// in its own level or a later one (never for Gauss-Seidel, whose levels
/// follow the feedthrough; for Jacobi, an output with feedthrough from a
/// connected input).
fn copyable_sources(members: &[Member], conns: &[Conn], levels: &[Vec<usize>]) -> Vec<bool> {
    let mut level_of = vec![0; conns.len()];
    for (l, lv) in levels.iter().enumerate() {
        for &i in lv {
            level_of[i] = l;
        }
    }
    conns
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let ft = feedthrough(members, c.from);
            !conns.iter().enumerate().any(|(j, d)| {
                d.to.0 == c.from.0
                    && level_of[j] >= level_of[i]
                    && ft.includes(&members[d.to.0].info.vars[d.to.1].name)
            })
        })
        .collect()
}

//! What a [`System`] reads at each communication point besides the
//! exchange: the monitored variables (every point) and the recorded ones
//! (every n-th point, kept in memory and/or streamed to a CSV file).

use std::path::PathBuf;

use super::connections::{expand_connections, Connection, VarRef};
use super::error::Result;
use super::exchange::{self, At, Levels, Plan};
use super::model::Causality;
use super::recorder::{CsvStream, Recorder};
use super::system::System;
use super::value::VarKind;

impl System {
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

    /// Position and type of each variable.
    fn resolve(&self, vars: &[VarRef]) -> Result<Vec<(At, VarKind)>> {
        vars.iter()
            .map(|r| {
                let at = self.var(r)?;
                Ok((at, self.kind_of(r, at)?))
            })
            .collect()
    }

    /// The exchange plan of the coupling scheme, the readouts of the
    /// monitored and recorded variables, and the recorder (and its stream)
    /// with the recorded columns.
    pub(super) fn build_plan(&mut self) -> Result<()> {
        let levels = Levels {
            step: exchange::levels(&self.members, &self.conns, self.coupling)?,
            init: exchange::init_levels(&self.members, &self.conns, self.coupling)?,
        };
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
        let plan = Plan::new(
            &self.members,
            &self.conns,
            &levels,
            &monitored,
            &self.resolve(&recorded)?,
        );
        self.recorder = Recorder::new(recorded.iter().map(|r| r.to_string()));
        self.rows_recorded = 0;
        self.stream = match &self.stream_path {
            Some(path) => Some(CsvStream::create(path, self.recorder.columns())?),
            None => None,
        };
        self.plan = plan;
        Ok(())
    }

    /// Read the monitored variables at the current point (after the exchange).
    pub(super) fn read_monitor(&mut self) -> Result<()> {
        self.plan.read_monitor(&mut self.members, self.time)
    }

    /// Record a row at the current point (after [`System::read_monitor`]).
    pub(super) fn record_row(&mut self) -> Result<()> {
        let row = self.plan.read_record(&mut self.members, self.time)?;
        if self.keep_rows {
            self.recorder.push_row(row);
        }
        if let Some(stream) = &mut self.stream {
            stream.push_row(row)?;
        }
        self.rows_recorded += 1;
        Ok(())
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
}

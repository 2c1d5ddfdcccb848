//! Start values of a [`System`]: one by one, from text, or from a preset file.

use super::connections::{array_elements, VarRef};
use super::error::{Error, Result};
use super::preset::{split_list, Preset};
use super::system::{Phase, System};
use super::value::Value;

impl System {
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

    /// The start value `var` of `instance` will get at initialization: the
    /// one set (by [`set_start`](Self::set_start), a preset or text), else
    /// the modelDescription's `start`, else `None`. Lets an application
    /// choose its connections from its FMUs' configuration before it runs.
    pub fn start_value(&self, instance: &str, var: &str) -> Result<Option<Value>> {
        let r = VarRef::new(instance, var);
        let at = self.var(&r)?;
        if let Some((_, v)) = self.members[at.0].starts.iter().find(|(v, _)| *v == at.1) {
            return Ok(Some(*v));
        }
        let kind = self.kind_of(&r, at)?;
        match &self.var_info(at).start {
            Some(text) => Value::parse_as(kind, text)
                .map(Some)
                .map_err(|msg| Error::BadValue {
                    instance: instance.to_owned(),
                    var: var.to_owned(),
                    value: text.clone(),
                    msg: format!("the modelDescription's start value: {msg}"),
                }),
            None => Ok(None),
        }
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
                let elems = array_elements(&all, &e.name);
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
}

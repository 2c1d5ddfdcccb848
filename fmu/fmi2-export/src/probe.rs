//! What a model's unknowns really depend on, found by perturbing each known
//! in turn through the instance an importer drives: the check of the
//! dependencies a model declares (`ModelStructure` of its
//! modelDescription.xml) against its behaviour.

use std::collections::BTreeMap;
use std::ptr;

use crate::ffi::LogSink;
use crate::instance::Instance;
use crate::log::Log;
use crate::model::CoSimModel;
use crate::types::fmi2Status;
use crate::variables::{Causality, VarType, Variable};

/// For each unknown (value reference), the knowns whose perturbation
/// changed its value (bit for bit).
pub type Observed = BTreeMap<u32, Vec<u32>>;

/// One value of any type, compared bit for bit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Bits {
    Real(u64),
    Integer(i32),
}

struct Probe<M: CoSimModel> {
    instance: Instance<M>,
}

impl<M: CoSimModel> Probe<M> {
    fn new() -> Result<Probe<M>, String> {
        let sink = LogSink::new(None, ptr::null_mut(), "probe");
        let instance = Instance::new(M::info(), M::variables(), Log::new(sink, false));
        Ok(Probe { instance })
    }

    fn ok(status: fmi2Status, what: &str) -> Result<(), String> {
        match status {
            fmi2Status::fmi2OK | fmi2Status::fmi2Warning => Ok(()),
            s => Err(format!("{what}: {s:?}")),
        }
    }

    fn read(&mut self, vars: &[Variable]) -> Result<Vec<Bits>, String> {
        vars.iter()
            .map(|v| {
                let vr = [v.value_reference];
                match v.ty {
                    VarType::Real => {
                        let mut x = [0.0];
                        Self::ok(self.instance.get_real(&vr, &mut x), &v.name)?;
                        Ok(Bits::Real(x[0].to_bits()))
                    }
                    VarType::Integer => {
                        let mut x = [0];
                        Self::ok(self.instance.get_integer(&vr, &mut x), &v.name)?;
                        Ok(Bits::Integer(x[0]))
                    }
                    VarType::Boolean => {
                        let mut x = [0];
                        Self::ok(self.instance.get_boolean(&vr, &mut x), &v.name)?;
                        Ok(Bits::Integer(x[0]))
                    }
                }
            })
            .collect()
    }

    /// Sets `known` to `value` (a Real, or an Integer or Boolean as f64).
    fn set(&mut self, known: &Variable, value: f64) -> fmi2Status {
        let vr = [known.value_reference];
        match known.ty {
            VarType::Real => self.instance.set_real(&vr, &[value]),
            VarType::Integer => self.instance.set_integer(&vr, &[value as i32]),
            VarType::Boolean => self.instance.set_boolean(&vr, &[value as i32]),
        }
    }

    fn value(&mut self, known: &Variable) -> Result<f64, String> {
        let vr = [known.value_reference];
        let (status, x) = match known.ty {
            VarType::Real => {
                let mut x = [0.0];
                (self.instance.get_real(&vr, &mut x), x[0])
            }
            VarType::Integer => {
                let mut x = [0];
                (self.instance.get_integer(&vr, &mut x), f64::from(x[0]))
            }
            VarType::Boolean => {
                let mut x = [0];
                (self.instance.get_boolean(&vr, &mut x), f64::from(x[0]))
            }
        };
        Self::ok(status, &known.name)?;
        Ok(x)
    }

    /// For each of `unknowns`, the `knowns` that change it: each known is
    /// moved a little (a Real by 1e-6 of its size, at least 1e-6; an Integer
    /// by one, up or else down; a Boolean flipped) and put back.
    fn observe(&mut self, knowns: &[Variable], unknowns: &[Variable]) -> Result<Observed, String> {
        let base = self.read(unknowns)?;
        let mut observed: Observed = unknowns
            .iter()
            .map(|u| (u.value_reference, Vec::new()))
            .collect();
        for known in knowns {
            let original = self.value(known)?;
            let moves = match known.ty {
                VarType::Real => {
                    let d = 1e-6 * original.abs().max(1.0);
                    vec![original + d, original - d]
                }
                VarType::Integer => vec![original + 1.0, original - 1.0],
                VarType::Boolean => vec![1.0 - original],
            };
            let mut after = None;
            for moved in moves {
                if self.set(known, moved) != fmi2Status::fmi2OK {
                    continue;
                }
                if let Ok(values) = self.read(unknowns) {
                    after = Some(values);
                    break;
                }
            }
            Self::ok(self.set(known, original), &known.name)?;
            let after = after.ok_or_else(|| {
                format!("{}: the model refuses every perturbation tried", known.name)
            })?;
            for ((u, b), a) in unknowns.iter().zip(&base).zip(&after) {
                if a != b {
                    if let Some(list) = observed.get_mut(&u.value_reference) {
                        list.push(known.value_reference);
                    }
                }
            }
        }
        // Put back, the unknowns are what they were.
        if self.read(unknowns)? != base {
            return Err("the unknowns do not come back with the knowns".to_owned());
        }
        Ok(observed)
    }
}

/// Parameter settings a probe starts from: (name, value) pairs, an Integer
/// or Boolean given as f64, set in initialization mode.
pub type Setting<'a> = &'a [(&'a str, f64)];

/// A probe in initialization mode at `start_time` with the parameters of
/// `setting` set (`initialized`: then out of it, at the first communication
/// point), and the model's variables.
fn probe<M: CoSimModel>(
    start_time: f64,
    initialized: bool,
    setting: Setting,
) -> Result<(Probe<M>, Vec<Variable>), String> {
    let mut probe = Probe::<M>::new()?;
    Probe::<M>::ok(probe.instance.setup_experiment(start_time, None), "setup")?;
    Probe::<M>::ok(
        probe.instance.enter_initialization_mode(),
        "enter initialization",
    )?;
    let table = M::variables();
    for (name, value) in setting {
        let v = table
            .variables()
            .iter()
            .find(|v| v.name == *name)
            .ok_or_else(|| format!("setting: no variable {name}"))?
            .clone();
        Probe::<M>::ok(probe.set(&v, *value), name)?;
    }
    if initialized {
        Probe::<M>::ok(
            probe.instance.exit_initialization_mode(),
            "exit initialization",
        )?;
    }
    Ok((probe, M::variables().variables().to_vec()))
}

fn select(vars: &[Variable], keep: impl Fn(&Variable) -> bool) -> Vec<Variable> {
    vars.iter().filter(|v| keep(v)).cloned().collect()
}

/// In initialization mode at `start_time`, from the start values: for each
/// initial unknown, the knowns of initialization (inputs and variables with
/// `initial="exact"`, constants excepted) that change it.
pub fn initial_dependencies<M: CoSimModel>(start_time: f64) -> Result<Observed, String> {
    initial_dependencies_with::<M>(start_time, &[])
}

/// [`initial_dependencies`] from the start values changed by `setting`.
pub fn initial_dependencies_with<M: CoSimModel>(
    start_time: f64,
    setting: Setting,
) -> Result<Observed, String> {
    let (mut probe, vars) = probe::<M>(start_time, false, setting)?;
    let knowns = select(&vars, |v| {
        v.is_initial_known() && v.variability != crate::Variability::Constant
    });
    probe.observe(&knowns, &select(&vars, Variable::is_initial_unknown))
}

/// At the first communication point after initialization at `start_time`,
/// from the start values: for each output, the inputs that change it.
pub fn output_dependencies<M: CoSimModel>(start_time: f64) -> Result<Observed, String> {
    output_dependencies_with::<M>(start_time, &[])
}

/// [`output_dependencies`] from the start values changed by `setting`.
pub fn output_dependencies_with<M: CoSimModel>(
    start_time: f64,
    setting: Setting,
) -> Result<Observed, String> {
    let (mut probe, vars) = probe::<M>(start_time, true, setting)?;
    let inputs = select(&vars, |v| v.causality == Causality::Input);
    probe.observe(
        &inputs,
        &select(&vars, |v| v.causality == Causality::Output),
    )
}

/// Compares `observed` with what the table declares (`declared` picks the
/// declared list of an unknown): every observed dependency must be
/// declared, and every declared input of a Real unknown observed, but for
/// the unknowns named in `inert` (which a small perturbation need not move,
/// e.g. a residual that is zero while a constraint holds); Integers and
/// Booleans (counts, flags) need not move either. Returns, on success, how
/// many declared dependencies were observed, of how many.
fn compare(
    table: &crate::VariableTable,
    observed: &Observed,
    declared: impl Fn(&Variable) -> Option<&Vec<u32>>,
    inert: &[&str],
) -> Result<(usize, usize), String> {
    let name = |vr: &u32| table.get(*vr).map_or("?".to_owned(), |v| v.name.clone());
    let mut errors = Vec::new();
    let (mut seen_total, mut declared_total) = (0, 0);
    for (u, seen) in observed {
        let v = table.get(*u).ok_or("unknown value reference")?;
        let Some(list) = declared(v) else {
            errors.push(format!("{}: no dependencies declared", v.name));
            continue;
        };
        declared_total += list.len();
        seen_total += seen.len();
        let undeclared: Vec<String> = seen
            .iter()
            .filter(|k| !list.contains(k))
            .map(name)
            .collect();
        if !undeclared.is_empty() {
            errors.push(format!(
                "{} changes with undeclared {:?}",
                v.name, undeclared
            ));
        }
        let base = v.name.split('[').next().unwrap_or(&v.name);
        if v.ty == VarType::Real && !inert.contains(&base) {
            let unmoved: Vec<String> = list
                .iter()
                .filter(|k| {
                    table
                        .get(**k)
                        .is_some_and(|x| x.causality == Causality::Input)
                })
                .filter(|k| !seen.contains(k))
                .map(name)
                .collect();
            if !unmoved.is_empty() {
                errors.push(format!(
                    "{} does not change with declared inputs {:?}",
                    v.name, unmoved
                ));
            }
        }
    }
    if errors.is_empty() {
        Ok((seen_total, declared_total))
    } else {
        Err(errors.join("\n"))
    }
}

/// [`initial_dependencies`] checked against the declared `InitialUnknowns`
/// dependencies (see `compare` for `inert`): `Ok((observed, declared))`
/// counts of dependencies.
pub fn check_initial_dependencies<M: CoSimModel>(
    start_time: f64,
    inert: &[&str],
) -> Result<(usize, usize), String> {
    let observed = initial_dependencies::<M>(start_time)?;
    compare(
        &M::variables(),
        &observed,
        |v| v.initial_depends_on.as_ref(),
        inert,
    )
}

/// [`output_dependencies`] checked against the declared `Outputs`
/// dependencies (see `compare` for `inert`).
pub fn check_output_dependencies<M: CoSimModel>(
    start_time: f64,
    inert: &[&str],
) -> Result<(usize, usize), String> {
    let observed = output_dependencies::<M>(start_time)?;
    compare(&M::variables(), &observed, |v| v.depends_on.as_ref(), inert)
}

/// The union of the observations over `settings`: what an unknown depends on
/// in any of them.
fn union_over(
    settings: &[Setting],
    observe: impl Fn(Setting) -> Result<Observed, String>,
) -> Result<Observed, String> {
    let mut all = Observed::new();
    for setting in settings {
        for (u, seen) in observe(setting)? {
            let list = all.entry(u).or_default();
            for k in seen {
                if !list.contains(&k) {
                    list.push(k);
                }
            }
        }
    }
    Ok(all)
}

/// [`check_initial_dependencies`] and [`check_output_dependencies`] over
/// several parameter settings, for a model whose parameters switch inputs
/// in and out of use (a choice of sensor): a dependency observed in any
/// setting must be declared, and a declared input be observed in at least
/// one. `Ok` holds the (observed, declared) counts of the initial and of the
/// output dependencies.
pub fn check_dependencies_over<M: CoSimModel>(
    start_time: f64,
    inert: &[&str],
    settings: &[Setting],
) -> Result<((usize, usize), (usize, usize)), String> {
    let table = M::variables();
    let initial = union_over(settings, |s| initial_dependencies_with::<M>(start_time, s))?;
    let initial = compare(&table, &initial, |v| v.initial_depends_on.as_ref(), inert)
        .map_err(|e| format!("initial dependencies: {e}"))?;
    let outputs = union_over(settings, |s| output_dependencies_with::<M>(start_time, s))?;
    let outputs = compare(&table, &outputs, |v| v.depends_on.as_ref(), inert)
        .map_err(|e| format!("output dependencies: {e}"))?;
    Ok((initial, outputs))
}

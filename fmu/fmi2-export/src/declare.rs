//! One declaration per variable: its FMI attributes together with where its
//! value lives in the model's Rust types.
//!
//! An FMU crate lists its variables once, in value-reference order, on a
//! [`Declaration`]: a parameter with the field of the configuration it sets
//! ([`Access`]), an input with the field of the input struct it sets, an
//! output or calculated parameter with what of the model it shows ([`Emit`])
//! and what it depends on ([`Dep`]). [`Declaration::finish`] makes the
//! [`Interface`]: the [`VariableTable`] (hence `modelDescription.xml`) with
//! the start values read from the default configuration and inputs, the
//! `Outputs` and `InitialUnknowns` dependencies, and the three mappings the
//! model uses at run time ([`Interface::parameters`], [`Interface::inputs`],
//! [`Interface::write`]). Nothing else names a value reference.

use std::collections::{HashMap, HashSet};

use crate::values::Values;
use crate::variables::{Causality, Start, Var, VarType, VariableTable, VrRange};

/// The scalar variables of one declaration: one variable, or the elements of
/// an array (`name[i]`) or a matrix (`name[i,j]`, row-major).
#[derive(Clone, Debug)]
pub struct Vars {
    name: String,
    elements: Vec<Var>,
    /// Columns of a matrix; the length for an array or a scalar.
    cols: usize,
}

impl Vars {
    /// Elements already named and described one by one (e.g. with a unit per
    /// element); `cols` is the number of columns of a matrix, else the length.
    pub fn from_elements(name: &str, elements: Vec<Var>, cols: usize) -> Vars {
        Vars {
            name: name.to_owned(),
            elements,
            cols,
        }
    }
    /// Number of scalar variables.
    pub fn len(&self) -> usize {
        self.elements.len()
    }
    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.elements.is_empty()
    }
}

impl From<Var> for Vars {
    fn from(var: Var) -> Vars {
        Vars {
            name: var.name().to_owned(),
            elements: vec![var],
            cols: 1,
        }
    }
}

impl Var {
    /// `name[1]` .. `name[n]`, each with this variable's attributes.
    pub fn array(self, n: usize) -> Vars {
        let name = self.name().to_owned();
        let elements = (1..=n)
            .map(|i| self.clone().renamed(format!("{name}[{i}]")))
            .collect();
        Vars::from_elements(&name, elements, n)
    }
    /// `name[1,1]` .. `name[rows,cols]`, row-major.
    pub fn matrix(self, rows: usize, cols: usize) -> Vars {
        let name = self.name().to_owned();
        let elements = (0..rows * cols)
            .map(|k| {
                let (i, j) = (k / cols + 1, k % cols + 1);
                self.clone().renamed(format!("{name}[{i},{j}]"))
            })
            .collect();
        Vars::from_elements(&name, elements, cols)
    }
}

type Lens<T, V> = Box<dyn Fn(&mut T) -> &mut V + Send + Sync>;
type Shown<T> = Box<dyn Fn(&T) -> Vec<f64> + Send + Sync>;
type Stored<T> = Box<dyn Fn(&mut T, &[f64]) + Send + Sync>;
type Slice<M> = Box<dyn Fn(&M) -> &[f64] + Send + Sync>;
type Fill<M> = Box<dyn Fn(&M, &mut [f64]) + Send + Sync>;

/// Where a parameter's or an input's values live in `T` (the configuration,
/// or the inputs): read into it from the values, and read from its default
/// for the start values.
pub enum Access<T> {
    /// Reals stored as the interface shows them, one slice.
    Reals(Lens<T, [f64]>),
    /// One Integer.
    Integer(Lens<T, i32>),
    /// One Boolean.
    Boolean(Lens<T, bool>),
    /// Reals stored otherwise (another sign, a nested layout).
    Converted {
        /// The values the interface shows for `T`.
        get: Shown<T>,
        /// Stores the interface's values into `T`.
        set: Stored<T>,
    },
}

impl<T> Access<T> {
    /// Reals kept in a slice of `T`.
    pub fn reals(f: impl Fn(&mut T) -> &mut [f64] + Send + Sync + 'static) -> Access<T> {
        Access::Reals(Box::new(f))
    }
    /// One Real field of `T`.
    pub fn real(f: impl Fn(&mut T) -> &mut f64 + Send + Sync + 'static) -> Access<T> {
        Access::Reals(Box::new(move |t| std::slice::from_mut(f(t))))
    }
    /// One Integer field of `T`.
    pub fn integer(f: impl Fn(&mut T) -> &mut i32 + Send + Sync + 'static) -> Access<T> {
        Access::Integer(Box::new(f))
    }
    /// One Boolean field of `T`.
    pub fn boolean(f: impl Fn(&mut T) -> &mut bool + Send + Sync + 'static) -> Access<T> {
        Access::Boolean(Box::new(f))
    }
    /// Reals `T` stores in another form: `get` shows them, `set` stores them.
    pub fn converted(
        get: impl Fn(&T) -> Vec<f64> + Send + Sync + 'static,
        set: impl Fn(&mut T, &[f64]) + Send + Sync + 'static,
    ) -> Access<T> {
        Access::Converted {
            get: Box::new(get),
            set: Box::new(set),
        }
    }

    /// The start values `default` gives.
    fn starts(&self, default: &T) -> Vec<Start>
    where
        T: Clone,
    {
        let mut t = default.clone();
        match self {
            Access::Reals(f) => f(&mut t).iter().map(|&x| Start::Real(x)).collect(),
            Access::Integer(f) => vec![Start::Integer(*f(&mut t))],
            Access::Boolean(f) => vec![Start::Boolean(*f(&mut t))],
            Access::Converted { get, .. } => get(&t).into_iter().map(Start::Real).collect(),
        }
    }

    fn read(&self, values: &Values, vr: u32, len: usize, into: &mut T) {
        match self {
            Access::Reals(f) => f(into).copy_from_slice(values.reals(vr, len)),
            Access::Integer(f) => *f(into) = values.integer(vr),
            Access::Boolean(f) => *f(into) = values.boolean(vr),
            Access::Converted { set, .. } => set(into, values.reals(vr, len)),
        }
    }
}

/// What an output or a calculated parameter shows of the model `M`.
pub enum Emit<M> {
    /// Reals the model keeps in a slice.
    Reals(Slice<M>),
    /// Reals computed into the values' slots.
    Computed(Fill<M>),
    /// One Integer.
    Integer(Box<dyn Fn(&M) -> i32 + Send + Sync>),
    /// One Boolean.
    Boolean(Box<dyn Fn(&M) -> bool + Send + Sync>),
}

impl<M> Emit<M> {
    /// Reals the model keeps in a slice.
    pub fn reals(f: impl Fn(&M) -> &[f64] + Send + Sync + 'static) -> Emit<M> {
        Emit::Reals(Box::new(f))
    }
    /// One Real.
    pub fn real(f: impl Fn(&M) -> f64 + Send + Sync + 'static) -> Emit<M> {
        Emit::Computed(Box::new(move |m, out| out[0] = f(m)))
    }
    /// Reals computed into `out`, one per element.
    pub fn computed(f: impl Fn(&M, &mut [f64]) + Send + Sync + 'static) -> Emit<M> {
        Emit::Computed(Box::new(f))
    }
    /// One Integer.
    pub fn integer(f: impl Fn(&M) -> i32 + Send + Sync + 'static) -> Emit<M> {
        Emit::Integer(Box::new(f))
    }
    /// One Boolean.
    pub fn boolean(f: impl Fn(&M) -> bool + Send + Sync + 'static) -> Emit<M> {
        Emit::Boolean(Box::new(f))
    }

    fn write(&self, model: &M, values: &mut Values, vr: u32, len: usize) {
        match self {
            Emit::Reals(f) => values.reals_mut(vr, len).copy_from_slice(f(model)),
            Emit::Computed(f) => f(model, values.reals_mut(vr, len)),
            Emit::Integer(f) => values.set_integer(vr, f(model)),
            Emit::Boolean(f) => values.set_boolean(vr, f(model)),
        }
    }
}

/// What one element of an output or calculated parameter depends on, named
/// by another declaration: inputs (its `Outputs` dependencies and, with the
/// parameters, its `InitialUnknowns` dependencies) or parameters (its
/// `InitialUnknowns` dependencies only: FMI 2.0 counts the variables with
/// `initial="exact"` among the knowns of initialization).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dep {
    /// Every element of the named variable.
    All(&'static str),
    /// The element with the same index (the named variable has as many).
    Same(&'static str),
    /// The row with the element's index (a matrix with one row per element).
    Row(&'static str),
}

impl Dep {
    /// Every element of each of `names`.
    pub fn all(names: &[&'static str]) -> Vec<Dep> {
        names.iter().map(|&n| Dep::All(n)).collect()
    }
}

/// Which of the emitted variables [`Interface::write`] writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Written {
    /// Every output.
    Outputs,
    /// The outputs without direct feedthrough (no input among their dependencies).
    StateOutputs,
    /// The outputs with direct feedthrough.
    FeedthroughOutputs,
    /// The outputs calculated only when a get asks for them
    /// ([`crate::Var::on_request`]); in none of the other groups.
    RequestedOutputs,
    /// The calculated parameters.
    CalculatedParameters,
}

enum Binding<P, I, M> {
    Parameter(Access<P>),
    Input(Access<I>),
    Emitted(Emit<M>, Vec<Dep>),
}

/// The variables of an FMU being declared, in value-reference order; `P` is
/// what its parameters configure, `I` what its inputs set, `M` the model its
/// outputs show.
pub struct Declaration<P, I, M> {
    parameters: P,
    inputs: I,
    entries: Vec<(Vars, Binding<P, I, M>)>,
}

impl<P: Clone, I: Clone, M> Declaration<P, I, M> {
    /// An empty declaration; `parameters` and `inputs` are the defaults,
    /// hence the start values.
    pub fn new(parameters: P, inputs: I) -> Self {
        Declaration {
            parameters,
            inputs,
            entries: Vec::new(),
        }
    }

    /// A parameter (causality `parameter`), set into `access` of the configuration.
    pub fn parameter(&mut self, vars: impl Into<Vars>, access: Access<P>) {
        self.entries.push((vars.into(), Binding::Parameter(access)));
    }

    /// An input, set into `access` of the inputs.
    pub fn input(&mut self, vars: impl Into<Vars>, access: Access<I>) {
        self.entries.push((vars.into(), Binding::Input(access)));
    }

    /// An output or a calculated parameter, written from `emit`, depending
    /// on `deps` (inputs and parameters; none: a constant at initialization
    /// and no direct feedthrough).
    pub fn emitted(&mut self, vars: impl Into<Vars>, emit: Emit<M>, deps: &[Dep]) {
        self.entries
            .push((vars.into(), Binding::Emitted(emit, deps.to_vec())));
    }

    /// The table and the mappings. Mistakes of the declaration (a binding of
    /// the wrong length, causality or type, a dependency on an unknown name)
    /// are reported by [`VariableTable::validate`].
    pub fn finish(self) -> Interface<P, I, M> {
        let mut errors = Vec::new();
        // Value references, in declaration order.
        let mut groups: HashMap<String, (VrRange, Causality)> = HashMap::new();
        let mut next = 0u32;
        for (vars, _) in &self.entries {
            let range = VrRange {
                start: next,
                len: vars.len() as u32,
                cols: vars.cols as u32,
            };
            let causality = vars
                .elements
                .first()
                .map_or(Causality::Local, |v| v.causality_of());
            if groups
                .insert(vars.name.clone(), (range, causality))
                .is_some()
            {
                errors.push(format!("{}: declared twice", vars.name));
            }
            next += vars.len() as u32;
        }
        let input_vrs: HashSet<u32> = groups
            .values()
            .filter(|(_, c)| *c == Causality::Input)
            .flat_map(|(r, _)| r.iter())
            .collect();
        let mut table = VariableTable::new();
        let mut interface_parameters = Vec::new();
        let mut interface_inputs = Vec::new();
        let mut emitted = Vec::new();
        for (vars, binding) in self.entries {
            let range = groups[&vars.name].0;
            let n = vars.len();
            let (expected, starts): (&[Causality], Option<Vec<Start>>) = match &binding {
                Binding::Parameter(a) => {
                    (&[Causality::Parameter], Some(a.starts(&self.parameters)))
                }
                Binding::Input(a) => (&[Causality::Input], Some(a.starts(&self.inputs))),
                Binding::Emitted(..) => {
                    (&[Causality::Output, Causality::CalculatedParameter], None)
                }
            };
            if let Some(s) = &starts {
                if s.len() != n {
                    errors.push(format!(
                        "{}: {n} variables declared, {} values bound",
                        vars.name,
                        s.len()
                    ));
                }
            }
            let deps = match &binding {
                Binding::Emitted(_, deps) => Some(deps.as_slice()),
                _ => None,
            };
            for (i, mut var) in vars.elements.into_iter().enumerate() {
                if !expected.contains(&var.causality_of()) {
                    errors.push(format!(
                        "{}: causality {} does not match its binding",
                        var.name(),
                        var.causality_of().as_str()
                    ));
                }
                if let Some(s) = starts.as_ref().and_then(|s| s.get(i)) {
                    var = var.start(*s);
                }
                if let Some(deps) = deps {
                    let knowns = resolve(deps, i, n, &groups, &mut errors, var.name());
                    let inputs: Vec<u32> = knowns
                        .iter()
                        .copied()
                        .filter(|vr| input_vrs.contains(vr))
                        .collect();
                    if var.causality_of() == Causality::Output {
                        var = var.depends_on(inputs);
                    }
                    var = var.initial_depends_on(knowns);
                }
                table.add(var);
            }
            match binding {
                Binding::Parameter(a) => interface_parameters.push((range, a)),
                Binding::Input(a) => interface_inputs.push((range, a)),
                Binding::Emitted(e, _) => {
                    let first = table.get(range.start);
                    let which = match first {
                        Some(v) if v.causality == Causality::CalculatedParameter => {
                            Written::CalculatedParameters
                        }
                        Some(v) if v.on_request => Written::RequestedOutputs,
                        Some(v) if v.is_state_output() => Written::StateOutputs,
                        _ => Written::FeedthroughOutputs,
                    };
                    emitted.push((range, e, which));
                }
            }
        }
        // Types: a lens of one kind for variables of another is a mistake.
        for (range, a) in &interface_parameters {
            check_type(&table, *range, a, &mut errors);
        }
        for (range, a) in &interface_inputs {
            check_type(&table, *range, a, &mut errors);
        }
        for e in errors {
            table.report(e);
        }
        Interface {
            table,
            names: groups.into_iter().map(|(k, (r, _))| (k, r)).collect(),
            default_parameters: self.parameters,
            default_inputs: self.inputs,
            parameters: interface_parameters,
            inputs: interface_inputs,
            emitted,
        }
    }
}

fn check_type<T>(
    table: &VariableTable,
    range: VrRange,
    access: &Access<T>,
    errors: &mut Vec<String>,
) {
    let ty = match access {
        Access::Reals(_) | Access::Converted { .. } => VarType::Real,
        Access::Integer(_) => VarType::Integer,
        Access::Boolean(_) => VarType::Boolean,
    };
    for vr in range.iter() {
        if let Some(v) = table.get(vr) {
            if v.ty != ty {
                errors.push(format!("{}: {} bound as {ty}", v.name, v.ty));
            }
        }
    }
}

/// The value references element `i` (of `n`) of `name` depends on, sorted.
fn resolve(
    deps: &[Dep],
    i: usize,
    n: usize,
    groups: &HashMap<String, (VrRange, Causality)>,
    errors: &mut Vec<String>,
    name: &str,
) -> Vec<u32> {
    let mut out = Vec::new();
    for dep in deps {
        let (target, what) = match *dep {
            Dep::All(t) => (t, "All"),
            Dep::Same(t) => (t, "Same"),
            Dep::Row(t) => (t, "Row"),
        };
        let Some(&(range, _)) = groups.get(target) else {
            errors.push(format!(
                "{name}: depends on {target}, which is not declared"
            ));
            continue;
        };
        match *dep {
            Dep::All(_) => out.extend(range.iter()),
            Dep::Same(_) if range.len() == n => out.push(range.vr(i)),
            Dep::Row(_) if range.len() / range.cols.max(1) as usize == n => {
                out.extend((0..range.cols as usize).map(|j| range.at(i, j)))
            }
            _ => errors.push(format!(
                "{name}: {what}({target}) needs {target} to have one {} per element",
                if what == "Row" { "row" } else { "element" }
            )),
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}

/// An FMU's variables and their mappings, made by [`Declaration::finish`].
pub struct Interface<P, I, M> {
    table: VariableTable,
    names: HashMap<String, VrRange>,
    default_parameters: P,
    default_inputs: I,
    parameters: Vec<(VrRange, Access<P>)>,
    inputs: Vec<(VrRange, Access<I>)>,
    emitted: Vec<(VrRange, Emit<M>, Written)>,
}

impl<P: Clone, I: Clone, M> Interface<P, I, M> {
    /// The variable table (the start values are the defaults').
    pub fn table(&self) -> &VariableTable {
        &self.table
    }

    /// The value references of the declaration called `name`.
    pub fn range(&self, name: &str) -> Option<VrRange> {
        self.names.get(name).copied()
    }

    /// The defaults with every declared parameter read from `values`.
    pub fn parameters(&self, values: &Values) -> P {
        let mut p = self.default_parameters.clone();
        for (range, access) in &self.parameters {
            access.read(values, range.start, range.len(), &mut p);
        }
        p
    }

    /// The defaults with every declared input read from `values`.
    pub fn inputs(&self, values: &Values) -> I {
        let mut i = self.default_inputs.clone();
        for (range, access) in &self.inputs {
            access.read(values, range.start, range.len(), &mut i);
        }
        i
    }

    /// Writes `which` of the emitted variables from `model`.
    pub fn write(&self, which: Written, model: &M, values: &mut Values) {
        for (range, emit, kind) in &self.emitted {
            let selected = match which {
                Written::Outputs => {
                    *kind != Written::CalculatedParameters && *kind != Written::RequestedOutputs
                }
                _ => *kind == which,
            };
            if selected {
                emit.write(model, values, range.start, range.len());
            }
        }
    }

    /// Writes the one emitted variable called `name` (nothing if there is none).
    pub fn write_only(&self, name: &str, model: &M, values: &mut Values) {
        if let Some(range) = self.range(name) {
            for (r, emit, _) in &self.emitted {
                if *r == range {
                    emit.write(model, values, r.start, r.len());
                }
            }
        }
    }
}

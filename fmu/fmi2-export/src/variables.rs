//! The variable table: the single source of truth for value references,
//! start values, the FFI dispatch and `modelDescription.xml`.
//!
//! Value references are assigned by the table, consecutively from 0 in
//! declaration order, so `value_reference == position in the table`. Array
//! elements therefore have consecutive value references and the model can
//! address element `i` as `range.start + i`.

use std::collections::HashSet;
use std::fmt;

use crate::state::ModelState;

/// FMI 2.0 `causality`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 `variability`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

/// A start value (its variant must match the variable's type).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Start {
    pub fn ty(self) -> VarType {
        match self {
            Start::Real(_) => VarType::Real,
            Start::Integer(_) => VarType::Integer,
            Start::Boolean(_) => VarType::Boolean,
        }
    }
}

impl From<f64> for Start {
    fn from(x: f64) -> Self {
        Start::Real(x)
    }
}
impl From<i32> for Start {
    fn from(x: i32) -> Self {
        Start::Integer(x)
    }
}
impl From<bool> for Start {
    fn from(x: bool) -> Self {
        Start::Boolean(x)
    }
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}
impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}
impl Initial {
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}
impl fmt::Display for VarType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        })
    }
}

/// One scalar variable of the table.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// `None`: no `initial` attribute (inputs, independent) — see [`Variable::initial`].
    pub initial: Option<Initial>,
    /// `None` for variables that are calculated (no `start` attribute).
    pub start: Option<Start>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub description: String,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Outputs only: the value references of the inputs this output depends
    /// on directly (at the same instant); `Some(vec![])` = no direct feedthrough.
    pub depends_on: Option<Vec<u32>>,
    /// Initial unknowns only: the knowns of initialization (inputs and
    /// variables with `initial="exact"`) this one depends on; `None` = not
    /// stated (a master must assume all of them).
    pub initial_depends_on: Option<Vec<u32>>,
    /// Calculated only when a get asks for it ([`Var::on_request`]); not in
    /// the model description, which has no such notion.
    pub on_request: bool,
}

impl Variable {
    /// The effective `initial`: the declared one, or the FMI 2.0 default for
    /// the causality/variability combination (`None` for inputs and the
    /// independent variable, which have no `initial`).
    pub fn effective_initial(&self) -> Option<Initial> {
        self.initial
            .or_else(|| default_initial(self.causality, self.variability))
    }

    /// Whether `fmi2Set*` may write it in `state` (FMI 2.0 section 4.2.4).
    pub fn settable_in(&self, state: ModelState) -> bool {
        if self.variability == Variability::Constant || self.causality == Causality::Independent {
            return false;
        }
        let input = self.causality == Causality::Input;
        match state {
            ModelState::Instantiated => {
                input
                    || matches!(
                        self.effective_initial(),
                        Some(Initial::Exact | Initial::Approx)
                    )
            }
            ModelState::InitializationMode => {
                input || self.effective_initial() == Some(Initial::Exact)
            }
            ModelState::StepComplete => {
                input
                    || (self.causality == Causality::Parameter
                        && self.variability == Variability::Tunable)
            }
            _ => false,
        }
    }

    /// Listed under `<InitialUnknowns>`: an output with `initial` approx or
    /// calculated, or a calculated parameter.
    pub fn is_initial_unknown(&self) -> bool {
        let calculated = matches!(
            self.effective_initial(),
            Some(Initial::Approx | Initial::Calculated)
        );
        (self.causality == Causality::Output && calculated)
            || self.causality == Causality::CalculatedParameter
    }

    /// A known of initialization (FMI 2.0: an input or a variable with
    /// `initial="exact"`).
    pub fn is_initial_known(&self) -> bool {
        self.causality == Causality::Input || self.effective_initial() == Some(Initial::Exact)
    }

    /// An output without direct feedthrough: it depends on the state alone.
    pub fn is_state_output(&self) -> bool {
        self.causality == Causality::Output
            && self.depends_on.as_ref().is_some_and(|d| d.is_empty())
    }
}

/// The FMI 2.0 default of `initial` (table in section 2.2.7).
pub fn default_initial(c: Causality, v: Variability) -> Option<Initial> {
    use Causality as C;
    use Variability as V;
    match (c, v) {
        (C::Input | C::Independent, _) => None,
        (_, V::Constant) => Some(Initial::Exact),
        (C::Parameter, _) => Some(Initial::Exact),
        _ => Some(Initial::Calculated),
    }
}

/// The `initial` values FMI 2.0 allows for a causality/variability pair,
/// `None` if the pair itself is illegal. An empty slice means "no initial".
fn allowed_initials(c: Causality, v: Variability) -> Option<&'static [Initial]> {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    const EXACT: &[I] = &[I::Exact];
    const CALC_APPROX: &[I] = &[I::Calculated, I::Approx];
    const ANY: &[I] = &[I::Calculated, I::Exact, I::Approx];
    const NONE: &[I] = &[];
    match (c, v) {
        (C::Output | C::Local, V::Constant) => Some(EXACT),
        (C::Parameter, V::Fixed | V::Tunable) => Some(EXACT),
        (C::CalculatedParameter | C::Local, V::Fixed | V::Tunable) => Some(CALC_APPROX),
        (C::Input, V::Discrete | V::Continuous) => Some(NONE),
        (C::Output | C::Local, V::Discrete | V::Continuous) => Some(ANY),
        (C::Independent, V::Continuous) => Some(NONE),
        _ => None,
    }
}

/// A variable being declared: start from [`Var::real`], [`Var::integer`] or
/// [`Var::boolean`], chain the optional attributes, then hand it to
/// [`VariableTable::add`] (or one of the array methods).
#[derive(Clone, Debug)]
#[must_use = "a Var does nothing until it is added to a VariableTable"]
pub struct Var {
    name: String,
    ty: VarType,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
    start: Option<Start>,
    unit: Option<&'static str>,
    display_unit: Option<&'static str>,
    description: String,
    min: Option<f64>,
    max: Option<f64>,
    depends_on: Option<Vec<u32>>,
    initial_depends_on: Option<Vec<u32>>,
    on_request: bool,
}

impl Var {
    fn new(name: &str, ty: VarType, causality: Causality, variability: Variability) -> Var {
        Var {
            name: name.to_owned(),
            ty,
            causality,
            variability,
            initial: None,
            start: None,
            unit: None,
            display_unit: None,
            description: String::new(),
            min: None,
            max: None,
            depends_on: None,
            initial_depends_on: None,
            on_request: false,
        }
    }
    /// The name given.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The causality given.
    pub fn causality_of(&self) -> Causality {
        self.causality
    }
    pub(crate) fn renamed(mut self, name: String) -> Var {
        self.name = name;
        self
    }
    pub fn real(name: &str, causality: Causality, variability: Variability) -> Var {
        Var::new(name, VarType::Real, causality, variability)
    }
    pub fn integer(name: &str, causality: Causality, variability: Variability) -> Var {
        Var::new(name, VarType::Integer, causality, variability)
    }
    pub fn boolean(name: &str, causality: Causality, variability: Variability) -> Var {
        Var::new(name, VarType::Boolean, causality, variability)
    }
    /// Start value; an integer start of a Real variable is converted.
    pub fn start(mut self, start: impl Into<Start>) -> Var {
        let s = start.into();
        self.start = Some(match (self.ty, s) {
            (VarType::Real, Start::Integer(i)) => Start::Real(f64::from(i)),
            _ => s,
        });
        self
    }
    pub fn initial(mut self, initial: Initial) -> Var {
        self.initial = Some(initial);
        self
    }
    pub fn unit(mut self, unit: &'static str) -> Var {
        self.unit = Some(unit);
        self
    }
    pub fn display_unit(mut self, display_unit: &'static str) -> Var {
        self.display_unit = Some(display_unit);
        self
    }
    pub fn description(mut self, description: &str) -> Var {
        self.description = description.to_owned();
        self
    }
    pub fn min(mut self, min: f64) -> Var {
        self.min = Some(min);
        self
    }
    pub fn max(mut self, max: f64) -> Var {
        self.max = Some(max);
        self
    }
    /// Outputs: the inputs this output depends on directly.
    pub fn depends_on(mut self, inputs: impl IntoIterator<Item = u32>) -> Var {
        let mut v: Vec<u32> = inputs.into_iter().collect();
        v.sort_unstable();
        v.dedup();
        self.depends_on = Some(v);
        self
    }
    /// Outputs: no direct feedthrough from any input (`dependencies=""`).
    pub fn no_feedthrough(mut self) -> Var {
        self.depends_on = Some(Vec::new());
        self
    }
    /// An output without direct feedthrough that the layer calculates only
    /// when a get asks for it ([`crate::CoSimModel::calculate_requested_outputs`]),
    /// not with the others after every step: a diagnostic that costs more
    /// than a master that does not read it should pay.
    pub fn on_request(mut self) -> Var {
        self.on_request = true;
        self
    }
    /// Initial unknowns: the knowns of initialization (inputs, variables
    /// with `initial="exact"`) this one depends on.
    pub fn initial_depends_on(mut self, knowns: impl IntoIterator<Item = u32>) -> Var {
        let mut v: Vec<u32> = knowns.into_iter().collect();
        v.sort_unstable();
        v.dedup();
        self.initial_depends_on = Some(v);
        self
    }
}

/// A run of consecutive value references (an array, row-major for matrices).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct VrRange {
    pub start: u32,
    pub len: u32,
    /// Number of columns for a matrix, `len` for a 1-D array.
    pub cols: u32,
}

impl VrRange {
    /// Value reference of element `i` (0-based).
    ///
    /// # Panics
    /// If `i` is out of range (a programming error of the model).
    pub fn vr(&self, i: usize) -> u32 {
        assert!(
            i < self.len as usize,
            "index {i} out of range 0..{}",
            self.len
        );
        self.start + i as u32
    }
    /// Value reference of matrix element (`row`, `col`), 0-based, row-major.
    ///
    /// # Panics
    /// If out of range.
    pub fn at(&self, row: usize, col: usize) -> u32 {
        assert!(
            col < self.cols as usize,
            "column {col} out of range 0..{}",
            self.cols
        );
        self.vr(row * self.cols as usize + col)
    }
    pub fn len(&self) -> usize {
        self.len as usize
    }
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    pub fn iter(&self) -> std::ops::Range<u32> {
        self.start..self.start + self.len
    }
}

impl IntoIterator for VrRange {
    type Item = u32;
    type IntoIter = std::ops::Range<u32>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

/// The table of all variables of a model, in `ModelVariables` order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VariableTable {
    vars: Vec<Variable>,
    /// Errors found while building (e.g. wrong number of start values),
    /// reported by [`VariableTable::validate`].
    build_errors: Vec<String>,
}

impl VariableTable {
    pub fn new() -> VariableTable {
        VariableTable::default()
    }

    /// All variables; `variables()[vr]` is the variable with value reference `vr`.
    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    pub fn len(&self) -> usize {
        self.vars.len()
    }

    pub fn is_empty(&self) -> bool {
        self.vars.is_empty()
    }

    /// The variable with value reference `vr`.
    pub fn get(&self, vr: u32) -> Option<&Variable> {
        self.vars.get(vr as usize)
    }

    /// The variable called `name`.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }

    fn push(&mut self, var: Var, name: String, start: Option<Start>) -> u32 {
        let vr = self.vars.len() as u32;
        self.vars.push(Variable {
            name,
            value_reference: vr,
            ty: var.ty,
            causality: var.causality,
            variability: var.variability,
            initial: var.initial,
            start,
            unit: var.unit,
            display_unit: var.display_unit,
            description: var.description,
            min: var.min,
            max: var.max,
            depends_on: var.depends_on,
            initial_depends_on: var.initial_depends_on,
            on_request: var.on_request,
        });
        vr
    }

    /// Records a mistake found while declaring, for [`VariableTable::validate`].
    pub(crate) fn report(&mut self, error: String) {
        self.build_errors.push(error);
    }

    /// Add one scalar; returns its value reference.
    pub fn add(&mut self, var: Var) -> u32 {
        let name = var.name.clone();
        let start = var.start;
        self.push(var, name, start)
    }

    /// Add `name[1]` .. `name[n]`, each with the template's start value.
    pub fn add_array(&mut self, template: Var, n: usize) -> VrRange {
        let starts = vec![template.start; n];
        self.array(template, n, 1, false, &starts)
    }

    /// Add `name[1]` .. `name[n]` of a Real array with one start value each (n = `starts.len()`).
    pub fn add_real_array(&mut self, template: Var, starts: &[f64]) -> VrRange {
        let s: Vec<Option<Start>> = starts.iter().map(|&x| Some(Start::Real(x))).collect();
        self.array(template, starts.len(), 1, false, &s)
    }

    /// Add `name[1,1]` .. `name[rows,cols]` (row-major), each with the template's start.
    pub fn add_matrix(&mut self, template: Var, rows: usize, cols: usize) -> VrRange {
        let starts = vec![template.start; rows * cols];
        self.array(template, rows, cols, true, &starts)
    }

    /// Add a Real matrix with start values given row-major (`rows * cols` of them).
    pub fn add_real_matrix(
        &mut self,
        template: Var,
        rows: usize,
        cols: usize,
        starts: &[f64],
    ) -> VrRange {
        if starts.len() != rows * cols {
            self.build_errors.push(format!(
                "{}: {} start values given for a {rows}x{cols} matrix",
                template.name,
                starts.len()
            ));
        }
        let s: Vec<Option<Start>> = (0..rows * cols)
            .map(|i| starts.get(i).map(|&x| Start::Real(x)))
            .collect();
        self.array(template, rows, cols, true, &s)
    }

    /// `matrix == false`: a 1-D array (`name[i]`, `cols == 1`), otherwise `name[i,j]`.
    fn array(
        &mut self,
        template: Var,
        rows: usize,
        cols: usize,
        matrix: bool,
        starts: &[Option<Start>],
    ) -> VrRange {
        let first = self.vars.len() as u32;
        for r in 0..rows {
            for c in 0..cols {
                let name = if !matrix {
                    format!("{}[{}]", template.name, r + 1)
                } else {
                    format!("{}[{},{}]", template.name, r + 1, c + 1)
                };
                let start = starts.get(r * cols + c).copied().flatten();
                self.push(template.clone(), name, start);
            }
        }
        VrRange {
            start: first,
            len: (rows * cols) as u32,
            cols: if matrix { cols as u32 } else { rows as u32 },
        }
    }

    /// Check the table against the FMI 2.0 rules: unique non-empty names,
    /// value reference = position, legal causality/variability/initial
    /// combinations, start present exactly where required and of the right
    /// type, `continuous` only for Reals, `min <= start <= max`, outputs
    /// declare their direct dependencies and those refer to inputs.
    pub fn validate(&self) -> Result<(), String> {
        let mut errors = self.build_errors.clone();
        let mut names = HashSet::new();
        for (i, v) in self.vars.iter().enumerate() {
            let n = &v.name;
            if n.is_empty() {
                errors.push(format!("variable #{i}: empty name"));
            }
            if !names.insert(n.as_str()) {
                errors.push(format!("{n}: duplicate name"));
            }
            if v.value_reference as usize != i {
                errors.push(format!(
                    "{n}: value reference {} is not its position {i}",
                    v.value_reference
                ));
            }
            if v.on_request && !v.is_state_output() {
                errors.push(format!(
                    "{n}: only an output without direct feedthrough can be calculated on request"
                ));
            }
            match allowed_initials(v.causality, v.variability) {
                None => errors.push(format!(
                    "{n}: causality {} with variability {} is not allowed by FMI 2.0",
                    v.causality.as_str(),
                    v.variability.as_str()
                )),
                Some(allowed) => match v.initial {
                    Some(ini) if !allowed.contains(&ini) => errors.push(format!(
                        "{n}: initial {} is not allowed for causality {} / variability {}",
                        ini.as_str(),
                        v.causality.as_str(),
                        v.variability.as_str()
                    )),
                    _ => {}
                },
            }
            if v.variability == Variability::Continuous && v.ty != VarType::Real {
                errors.push(format!("{n}: only Real variables can be continuous"));
            }
            if v.causality == Causality::Independent && v.ty != VarType::Real {
                errors.push(format!("{n}: the independent variable must be Real"));
            }
            let needs_start = v.causality == Causality::Input
                || matches!(
                    v.effective_initial(),
                    Some(Initial::Exact | Initial::Approx)
                );
            match (needs_start, v.start) {
                (true, None) => errors.push(format!("{n}: needs a start value")),
                (false, Some(_)) => errors.push(format!(
                    "{n}: must not have a start value (initial {})",
                    v.effective_initial().map_or("none", Initial::as_str)
                )),
                _ => {}
            }
            if let Some(s) = v.start {
                if s.ty() != v.ty {
                    errors.push(format!(
                        "{n}: start value is {} but the variable is {}",
                        s.ty(),
                        v.ty
                    ));
                }
                if let Start::Real(x) = s {
                    if !x.is_finite() {
                        errors.push(format!("{n}: start value {x} is not finite"));
                    }
                    if v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m) {
                        errors.push(format!("{n}: start value {x} outside [min, max]"));
                    }
                }
            }
            if let (Some(lo), Some(hi)) = (v.min, v.max) {
                if lo > hi {
                    errors.push(format!("{n}: min {lo} > max {hi}"));
                }
            }
            if v.ty != VarType::Real
                && (v.unit.is_some()
                    || v.display_unit.is_some()
                    || v.min.is_some()
                    || v.max.is_some())
            {
                errors.push(format!(
                    "{n}: unit/displayUnit/min/max are only written for Real variables"
                ));
            }
            if v.display_unit.is_some() && v.unit.is_none() {
                errors.push(format!("{n}: displayUnit without unit"));
            }
            match (&v.depends_on, v.causality) {
                (None, Causality::Output) => errors.push(format!(
                    "{n}: output must declare its direct dependencies (depends_on(..) or no_feedthrough())"
                )),
                (Some(_), c) if c != Causality::Output => {
                    errors.push(format!("{n}: depends_on is only for outputs"))
                }
                (Some(deps), _) => {
                    for &d in deps {
                        match self.get(d) {
                            Some(x) if x.causality == Causality::Input => {}
                            Some(x) => errors.push(format!("{n}: depends on {} which is not an input", x.name)),
                            None => errors.push(format!("{n}: depends on unknown value reference {d}")),
                        }
                    }
                }
                _ => {}
            }
            if let Some(deps) = &v.initial_depends_on {
                if !v.is_initial_unknown() {
                    errors.push(format!(
                        "{n}: initial dependencies are only for initial unknowns"
                    ));
                }
                for &d in deps {
                    match self.get(d) {
                        Some(x) if x.is_initial_known() => {}
                        Some(x) => errors.push(format!(
                            "{n}: depends at initialization on {}, which is not a known (input or initial=\"exact\")",
                            x.name
                        )),
                        None => errors.push(format!(
                            "{n}: depends on unknown value reference {d}"
                        )),
                    }
                }
            }
        }
        if errors.is_empty() {
            Ok(())
        } else {
            Err(errors.join("\n"))
        }
    }
}

//! The value store of one instance: one slot per variable, grouped by type.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::state::ModelState;
use crate::variables::{Causality, Start, VarType, VariableTable};

/// Where a variable lives in the store, and what a get or set needs to know
/// about it, computed once from the table (a get or set per step looked the
/// same facts up in the full table entry for every value).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Slot {
    pub ty: VarType,
    pub index: usize,
    /// The states ([`ModelState::bit`]) in which `fmi2Set*` may write it.
    pub settable_in: u16,
    /// A parameter: setting one after initialization re-validates the model.
    pub parameter: bool,
    /// An output without direct feedthrough ([`crate::variables::Variable::is_state_output`]).
    pub state_output: bool,
    /// Calculated only when a get asks for it ([`crate::variables::Variable::on_request`]).
    pub on_request: bool,
    /// How many value references from this one on (itself included) have
    /// this type, hence consecutive slots: the longest array an accessor may
    /// read from here with one check.
    pub run: u32,
}

impl Slot {
    /// Whether `fmi2Set*` may write it in `state`.
    pub fn settable(&self, state: ModelState) -> bool {
        self.settable_in & state.bit() != 0
    }
}

/// What a get needs to know about the variables it reads ([`Values::survey`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Survey {
    /// All are outputs without direct feedthrough.
    pub state_only: bool,
    /// Some are calculated only when asked for.
    pub on_request: bool,
}

/// vr -> slot (value references are table positions, so this is a Vec).
#[derive(Debug, Default, PartialEq, Eq)]
pub(crate) struct Layout {
    pub slots: Vec<Slot>,
    /// vr -> what [`Values::survey`] and [`Values::survey_set`] ask of its
    /// slot, packed in one word ([`Layout::flags_of`]): one load per value
    /// reference.
    pub flags: Vec<u32>,
}

/// [`Layout::flags`]: the type as one bit of three, three facts, and from
/// bit 16 the states it may be set in ([`Slot::settable_in`]).
const FLAG_STATE_OUTPUT: u32 = 1 << 3;
const FLAG_ON_REQUEST: u32 = 1 << 4;
const FLAG_PARAMETER: u32 = 1 << 5;
const SETTABLE_SHIFT: u32 = 16;

impl Layout {
    pub(crate) fn of(table: &VariableTable) -> Layout {
        let (mut r, mut i, mut b) = (0, 0, 0);
        let mut slots: Vec<Slot> = table
            .variables()
            .iter()
            .map(|v| {
                let counter = match v.ty {
                    VarType::Real => &mut r,
                    VarType::Integer => &mut i,
                    VarType::Boolean => &mut b,
                };
                let s = Slot {
                    ty: v.ty,
                    index: *counter,
                    settable_in: ModelState::ALL
                        .into_iter()
                        .filter(|&state| v.settable_in(state))
                        .fold(0, |mask, state| mask | state.bit()),
                    parameter: v.causality == Causality::Parameter,
                    state_output: v.is_state_output(),
                    on_request: v.on_request,
                    run: 1,
                };
                *counter += 1;
                s
            })
            .collect();
        // Value references are consecutive and each type has its own counter,
        // so a run of one type is a run of consecutive slots.
        for k in (1..slots.len()).rev() {
            if slots[k - 1].ty == slots[k].ty {
                slots[k - 1].run = slots[k].run + 1;
            }
        }
        let flags = slots.iter().map(Layout::flags_of).collect();
        Layout { slots, flags }
    }

    /// The type bit of `ty` in [`Layout::flags`].
    fn type_flag(ty: VarType) -> u32 {
        match ty {
            VarType::Real => 1,
            VarType::Integer => 1 << 1,
            VarType::Boolean => 1 << 2,
        }
    }

    fn flags_of(slot: &Slot) -> u32 {
        let mut f = Self::type_flag(slot.ty) | u32::from(slot.settable_in) << SETTABLE_SHIFT;
        if slot.parameter {
            f |= FLAG_PARAMETER;
        }
        if slot.state_output {
            f |= FLAG_STATE_OUTPUT;
        }
        if slot.on_request {
            f |= FLAG_ON_REQUEST;
        }
        f
    }
}

/// The values of all variables of an instance.
///
/// The model reads parameters and inputs and writes outputs (and calculated
/// parameters) through the typed accessors. The accessors take value
/// references the model itself declared; using a value reference of the
/// wrong type or outside the table is a programming error of the model and
/// panics (the FFI layer turns that panic into `fmi2Error`).
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Values {
    pub(crate) reals: Vec<f64>,
    pub(crate) integers: Vec<i32>,
    pub(crate) booleans: Vec<bool>,
    #[serde(skip)]
    pub(crate) layout: Arc<Layout>,
    /// [`Values::generation`]: not a value, so not serialized nor compared.
    #[serde(skip)]
    pub(crate) generation: u64,
}

/// The values and their layout; the generation is how they got there.
impl PartialEq for Values {
    fn eq(&self, other: &Self) -> bool {
        self.reals == other.reals
            && self.integers == other.integers
            && self.booleans == other.booleans
            && self.layout == other.layout
    }
}

impl Values {
    /// A number that changes whenever the importer writes values
    /// (`fmi2Set*`): a model that kept something computed from its inputs
    /// at one generation knows them unchanged while the generation is the
    /// same (a restored state starts a new count; its model keeps nothing).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// A store holding the table's start values (0 / false where there is none).
    pub fn from_table(table: &VariableTable) -> Values {
        let layout = Layout::of(table);
        let mut v = Values {
            reals: Vec::new(),
            integers: Vec::new(),
            booleans: Vec::new(),
            layout: Arc::new(Layout::default()),
            generation: 0,
        };
        for var in table.variables() {
            match (var.ty, var.start) {
                (VarType::Real, Some(Start::Real(x))) => v.reals.push(x),
                (VarType::Real, _) => v.reals.push(0.0),
                (VarType::Integer, Some(Start::Integer(x))) => v.integers.push(x),
                (VarType::Integer, _) => v.integers.push(0),
                (VarType::Boolean, Some(Start::Boolean(x))) => v.booleans.push(x),
                (VarType::Boolean, _) => v.booleans.push(false),
            }
        }
        v.layout = Arc::new(layout);
        v
    }

    /// Whether the vectors have the sizes the layout expects (after deserializing).
    pub(crate) fn matches_layout(&self) -> bool {
        let count = |t| self.layout.slots.iter().filter(|s| s.ty == t).count();
        self.reals.len() == count(VarType::Real)
            && self.integers.len() == count(VarType::Integer)
            && self.booleans.len() == count(VarType::Boolean)
    }

    #[inline]
    pub(crate) fn slot(&self, vr: u32) -> Option<Slot> {
        self.layout.slots.get(vr as usize).copied()
    }

    /// What a get of `vrs` as `ty` needs to know, in one pass without early
    /// exit: `None` when some value reference is unknown or of another type.
    #[inline]
    pub(crate) fn survey(&self, vrs: &[u32], ty: VarType) -> Option<Survey> {
        let (all, any) = self.flags_of_all(vrs);
        (all & Layout::type_flag(ty) != 0).then_some(Survey {
            state_only: all & FLAG_STATE_OUTPUT != 0,
            on_request: any & FLAG_ON_REQUEST != 0,
        })
    }

    /// For a set of `vrs` as `ty` in `state`, in one pass without early
    /// exit: `Some(tunable)` (whether a parameter is among them) when every
    /// vr is known, of this type and settable in `state`; `None` otherwise.
    #[inline]
    pub(crate) fn survey_set(&self, vrs: &[u32], ty: VarType, state: ModelState) -> Option<bool> {
        let (all, any) = self.flags_of_all(vrs);
        let needed = Layout::type_flag(ty) | u32::from(state.bit()) << SETTABLE_SHIFT;
        (all & needed == needed).then_some(any & FLAG_PARAMETER != 0)
    }

    /// The AND of the flags of every vr of `vrs` (a bit survives when all
    /// have it) and their OR, in one pass without early exit; an unknown
    /// vr clears the AND.
    #[inline]
    fn flags_of_all(&self, vrs: &[u32]) -> (u32, u32) {
        let flags = &self.layout.flags;
        let (mut all, mut any) = (u32::MAX, 0);
        for &vr in vrs {
            let f = flags.get(vr as usize).copied().unwrap_or(0);
            all &= f;
            any |= f;
        }
        (all, any)
    }

    /// The first slot index when `vrs` are `vrs[0], vrs[0] + 1, ...` and
    /// all of type `ty` (one array, as a master usually asks for): a get or
    /// set of them is then a slice copy. `None` for an empty `vrs`.
    #[inline]
    pub(crate) fn consecutive(&self, vrs: &[u32], ty: VarType) -> Option<usize> {
        let &first = vrs.first()?;
        let slot = self.slot(first)?;
        // Every vr is compared (no early exit): for the usual array the
        // comparisons are one straight, vectorised pass.
        let consecutive = slot.ty == ty
            && vrs.len() <= slot.run as usize
            && vrs
                .iter()
                .zip(first..)
                .fold(true, |ok, (&vr, expected)| ok & (vr == expected));
        consecutive.then_some(slot.index)
    }

    #[inline]
    fn typed_slot(&self, vr: u32, ty: VarType) -> Slot {
        match self.slot(vr) {
            Some(s) if s.ty == ty => s,
            _ => self.misused(vr, ty),
        }
    }

    /// The panic of [`Values::typed_slot`], out of the accessors' way.
    #[cold]
    #[inline(never)]
    fn misused(&self, vr: u32, ty: VarType) -> ! {
        match self.slot(vr) {
            Some(s) => panic!("value reference {vr} is {} but was accessed as {ty}", s.ty),
            None => panic!("value reference {vr} is not in the variable table"),
        }
    }

    #[inline]
    fn index(&self, vr: u32, ty: VarType) -> usize {
        self.typed_slot(vr, ty).index
    }

    /// Index of the first of `n` consecutive `ty` slots starting at `vr`:
    /// one slot lookup, since the layout knows how far each run goes.
    #[inline]
    fn run(&self, vr: u32, n: usize, ty: VarType) -> usize {
        let slot = self.typed_slot(vr, ty);
        if n > slot.run as usize {
            self.not_one_array(vr, n, ty);
        }
        slot.index
    }

    /// The panic of [`Values::run`], naming the last value reference's
    /// problem when it has one.
    #[cold]
    #[inline(never)]
    fn not_one_array(&self, vr: u32, n: usize, ty: VarType) -> ! {
        let last = u64::from(vr) + n as u64 - 1;
        if let Ok(last) = u32::try_from(last) {
            self.typed_slot(last, ty);
        }
        panic!("value references {vr}..{last} are not one {ty} array");
    }

    #[inline]
    pub fn real(&self, vr: u32) -> f64 {
        self.reals[self.index(vr, VarType::Real)]
    }
    #[inline]
    pub fn set_real(&mut self, vr: u32, x: f64) {
        let i = self.index(vr, VarType::Real);
        self.reals[i] = x;
    }
    /// `n` consecutive Reals starting at `vr` (an array declared in one go).
    #[inline]
    pub fn reals(&self, vr: u32, n: usize) -> &[f64] {
        let i = self.run(vr, n, VarType::Real);
        &self.reals[i..i + n]
    }
    #[inline]
    pub fn reals_mut(&mut self, vr: u32, n: usize) -> &mut [f64] {
        let i = self.run(vr, n, VarType::Real);
        &mut self.reals[i..i + n]
    }
    #[inline]
    pub fn set_reals(&mut self, vr: u32, xs: &[f64]) {
        self.reals_mut(vr, xs.len()).copy_from_slice(xs);
    }
    /// The Reals of an array or matrix (row-major).
    #[inline]
    pub fn array(&self, r: crate::VrRange) -> &[f64] {
        self.reals(r.start, r.len())
    }
    #[inline]
    pub fn array_mut(&mut self, r: crate::VrRange) -> &mut [f64] {
        self.reals_mut(r.start, r.len())
    }
    #[inline]
    pub fn integer(&self, vr: u32) -> i32 {
        self.integers[self.index(vr, VarType::Integer)]
    }
    #[inline]
    pub fn set_integer(&mut self, vr: u32, x: i32) {
        let i = self.index(vr, VarType::Integer);
        self.integers[i] = x;
    }
    #[inline]
    pub fn boolean(&self, vr: u32) -> bool {
        self.booleans[self.index(vr, VarType::Boolean)]
    }
    #[inline]
    pub fn set_boolean(&mut self, vr: u32, x: bool) {
        let i = self.index(vr, VarType::Boolean);
        self.booleans[i] = x;
    }
    /// Non-panicking read of a Real (None if `vr` is unknown or not Real).
    pub fn try_real(&self, vr: u32) -> Option<f64> {
        match self.slot(vr) {
            Some(s) if s.ty == VarType::Real => self.reals.get(s.index).copied(),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::{Causality::*, Var, Variability::*};

    /// Types of a table, in value-reference order.
    fn table_of(types: &[VarType]) -> VariableTable {
        let mut t = VariableTable::new();
        for (k, ty) in types.iter().enumerate() {
            let name = format!("v{k}");
            t.add(match ty {
                VarType::Real => Var::real(&name, Input, Continuous).start(k as f64),
                VarType::Integer => Var::integer(&name, Input, Discrete).start(k as i32),
                VarType::Boolean => Var::boolean(&name, Input, Discrete).start(true),
            });
        }
        t
    }

    /// The survey against the slots it summarises: known and of the type
    /// asked, all state outputs, any on request; an unknown vr or one of
    /// another type anywhere in the list gives `None`.
    #[test]
    fn the_survey_summarises_the_slots() {
        let mut t = VariableTable::new();
        t.add(Var::real("in", Input, Continuous).start(0.0)); // 0
        t.add(Var::real("state", Output, Continuous).depends_on([])); // 1
        t.add(Var::real("feedthrough", Output, Continuous).depends_on([0])); // 2
        t.add(
            Var::real("asked", Output, Continuous)
                .depends_on([])
                .on_request(),
        ); // 3
        t.add(Var::integer("count", Output, Discrete).depends_on([])); // 4
        let v = Values::from_table(&t);
        let survey = |vrs: &[u32], ty| v.survey(vrs, ty);
        let s = |state_only, on_request| {
            Some(Survey {
                state_only,
                on_request,
            })
        };
        assert_eq!(survey(&[1], VarType::Real), s(true, false));
        assert_eq!(survey(&[1, 3], VarType::Real), s(true, true));
        assert_eq!(survey(&[3, 1, 2], VarType::Real), s(false, true));
        assert_eq!(survey(&[0, 1], VarType::Real), s(false, false));
        assert_eq!(survey(&[4], VarType::Integer), s(true, false));
        assert_eq!(
            survey(&[1, 4], VarType::Real),
            None,
            "an Integer among Reals"
        );
        assert_eq!(survey(&[4], VarType::Real), None, "wrong type");
        assert_eq!(survey(&[4], VarType::Boolean), None, "wrong type");
        assert_eq!(survey(&[1, 5], VarType::Real), None, "unknown");
        assert_eq!(survey(&[u32::MAX], VarType::Real), None, "unknown");
        for (vr, slot) in v.layout.slots.iter().enumerate() {
            let expected = s(slot.state_output, slot.on_request);
            assert_eq!(survey(&[vr as u32], slot.ty), expected, "vr {vr}");
        }
    }

    /// The set survey against the slots: `Some(any parameter)` exactly when
    /// every vr is known, of the type and settable in the state.
    #[test]
    fn the_set_survey_is_the_slots_checks() {
        let mut t = VariableTable::new();
        t.add(Var::real("in", Input, Continuous).start(0.0)); // 0
        t.add(Var::real("gain", Parameter, Tunable).start(1.0)); // 1
        t.add(Var::real("fixed", Parameter, Fixed).start(1.0)); // 2
        t.add(Var::real("out", Output, Continuous).depends_on([])); // 3
        t.add(Var::integer("mode", Parameter, Tunable).start(1)); // 4
        let v = Values::from_table(&t);
        let slots = &v.layout.slots;
        let lists: [&[u32]; 7] = [&[0], &[1], &[0, 1], &[0, 2], &[2], &[3], &[0, 4]];
        for state in ModelState::ALL {
            for vrs in lists {
                for ty in [VarType::Real, VarType::Integer] {
                    let ok = vrs.iter().all(|&vr| {
                        let slot = &slots[vr as usize];
                        slot.ty == ty && slot.settable(state)
                    });
                    let tunable = vrs.iter().any(|&vr| slots[vr as usize].parameter);
                    assert_eq!(
                        v.survey_set(vrs, ty, state),
                        ok.then_some(tunable),
                        "{vrs:?} as {ty:?} in {state:?}"
                    );
                }
            }
            assert_eq!(v.survey_set(&[0, 9], VarType::Real, state), None, "unknown");
        }
        // The cases that matter, spelled out.
        assert_eq!(
            v.survey_set(&[0], VarType::Real, ModelState::StepComplete),
            Some(false)
        );
        assert_eq!(
            v.survey_set(&[0, 1], VarType::Real, ModelState::StepComplete),
            Some(true)
        );
        assert_eq!(
            v.survey_set(&[0, 2], VarType::Real, ModelState::StepComplete),
            None
        );
        assert_eq!(
            v.survey_set(&[3], VarType::Real, ModelState::Instantiated),
            None
        );
    }

    /// `run` against its definition: the slots from `vr` to the end of the
    /// run have `vr`'s type and consecutive indices, and the next one (if
    /// any) has another type.
    #[test]
    fn runs_are_the_longest_arrays_of_one_type() {
        use VarType::*;
        let types = [
            Real, Real, Integer, Real, Real, Real, Boolean, Boolean, Real,
        ];
        let layout = Layout::of(&table_of(&types));
        let runs: Vec<u32> = layout.slots.iter().map(|s| s.run).collect();
        assert_eq!(runs, [2, 1, 1, 3, 2, 1, 2, 1, 1]);
        for (vr, s) in layout.slots.iter().enumerate() {
            let end = vr + s.run as usize;
            for (k, t) in layout.slots[vr..end].iter().enumerate() {
                assert_eq!((t.ty, t.index), (s.ty, s.index + k));
            }
            assert!(layout.slots.get(end).is_none_or(|t| t.ty != s.ty));
        }
    }

    #[test]
    fn consecutive_is_one_array_in_order() {
        use VarType::*;
        let v = Values::from_table(&table_of(&[Integer, Real, Real, Real, Boolean, Real]));
        assert_eq!(v.consecutive(&[1, 2, 3], Real), Some(0));
        assert_eq!(v.consecutive(&[2, 3], Real), Some(1));
        assert_eq!(v.consecutive(&[5], Real), Some(3));
        assert_eq!(v.consecutive(&[0], Integer), Some(0));
        assert_eq!(v.consecutive(&[], Real), None);
        assert_eq!(v.consecutive(&[1, 3], Real), None, "a gap");
        assert_eq!(v.consecutive(&[2, 1], Real), None, "out of order");
        assert_eq!(v.consecutive(&[1, 1], Real), None, "repeated");
        assert_eq!(v.consecutive(&[3, 4], Real), None, "into another type");
        assert_eq!(v.consecutive(&[4, 5], Boolean), None, "into another type");
        assert_eq!(v.consecutive(&[1, 2], Integer), None, "wrong type");
        assert_eq!(v.consecutive(&[6], Real), None, "unknown");
    }

    #[test]
    fn arrays_are_read_up_to_the_end_of_their_run() {
        use VarType::*;
        let v = Values::from_table(&table_of(&[Integer, Real, Real, Real]));
        assert_eq!(v.reals(1, 3), &[1.0, 2.0, 3.0]);
        assert_eq!(v.reals(2, 2), &[2.0, 3.0]);
        assert_eq!(v.reals(3, 0), &[] as &[f64]);
    }

    #[test]
    #[should_panic(expected = "value reference 4 is not in the variable table")]
    fn arrays_end_with_the_table() {
        use VarType::*;
        let v = Values::from_table(&table_of(&[Integer, Real, Real, Real]));
        let _ = v.reals(1, 4);
    }

    #[test]
    #[should_panic(expected = "value references 0..2 are not one Real array")]
    fn arrays_stop_at_another_type() {
        use VarType::*;
        let mut v = Values::from_table(&table_of(&[Real, Boolean, Real]));
        v.set_reals(0, &[1.0, 2.0, 3.0]);
    }

    #[test]
    #[should_panic(expected = "value reference 3 is Boolean but was accessed as Real")]
    fn arrays_name_a_last_element_of_another_type() {
        use VarType::*;
        let v = Values::from_table(&table_of(&[Real, Real, Real, Boolean]));
        let _ = v.reals(0, 4);
    }
}

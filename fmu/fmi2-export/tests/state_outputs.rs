//! Lazy outputs in two parts: a get that asks only for outputs without
//! direct feedthrough calls `calculate_state_outputs` (when the model has
//! it), anything else `calculate_outputs`; setting inputs leaves the
//! no-feedthrough outputs current, and a model that can write its
//! feedthrough outputs alone is then asked for those only
//! (`calculate_feedthrough_outputs`). Counted with a wrapper of the example
//! oscillator.

mod common;

use std::cell::Cell;

use common::oscillator::{layout, Oscillator};
use common::*;
use fmi2_export::{CoSimModel, Logger, ModelError, ModelInfo, StepOutcome, Values, VariableTable};
use serde::{Deserialize, Serialize};

thread_local! {
    static FULL: Cell<u32> = const { Cell::new(0) };
    static STATE: Cell<u32> = const { Cell::new(0) };
    static FEEDTHROUGH: Cell<u32> = const { Cell::new(0) };
}

fn counts() -> (u32, u32) {
    (FULL.get(), STATE.get())
}

/// The oscillator, counting its output calculations; with `SPLIT` it also
/// writes x and v alone, with `FEED` the feedthrough output a alone.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Counting<const SPLIT: bool, const FEED: bool = false>(Oscillator);

impl<const SPLIT: bool, const FEED: bool> CoSimModel for Counting<SPLIT, FEED> {
    const TRANSACTIONAL_STEP: bool = false;

    fn info() -> ModelInfo {
        Oscillator::info()
    }
    fn variables() -> VariableTable {
        Oscillator::variables()
    }
    fn initialize(values: &Values, start_time: f64) -> Result<Self, ModelError> {
        Oscillator::initialize(values, start_time).map(Counting)
    }
    fn calculate_outputs(
        &mut self,
        values: &mut Values,
        log: &mut Logger,
    ) -> Result<(), ModelError> {
        FULL.set(FULL.get() + 1);
        self.0.calculate_outputs(values, log)
    }
    fn calculate_state_outputs(
        &mut self,
        values: &mut Values,
        log: &mut Logger,
    ) -> Result<bool, ModelError> {
        if !SPLIT {
            return Ok(false);
        }
        STATE.set(STATE.get() + 1);
        // x and v as the full calculation gives them, written alone.
        let r = &layout().1;
        let mut scratch = values.clone();
        self.0.calculate_outputs(&mut scratch, log)?;
        values.set_real(r.x, scratch.real(r.x));
        values.set_real(r.v, scratch.real(r.v));
        Ok(true)
    }
    fn calculate_feedthrough_outputs(
        &mut self,
        values: &mut Values,
        log: &mut Logger,
    ) -> Result<bool, ModelError> {
        if !FEED {
            return Ok(false);
        }
        FEEDTHROUGH.set(FEEDTHROUGH.get() + 1);
        let r = &layout().1;
        let mut scratch = values.clone();
        self.0.calculate_outputs(&mut scratch, log)?;
        values.set_real(r.a, scratch.real(r.a));
        Ok(true)
    }
    fn do_step(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        log: &mut Logger,
    ) -> Result<StepOutcome, ModelError> {
        self.0.do_step(values, t, h, log)
    }
    fn tunable_changed(&mut self, values: &Values) -> Result<(), ModelError> {
        self.0.tunable_changed(values)
    }
}

#[test]
fn a_get_of_state_outputs_alone_does_not_calculate_the_feedthrough_ones() {
    let r = &layout().1;
    let f = Fmu::<Counting<true>>::ready(0.0);
    let reference = Fmu::<Counting<false>>::ready(0.0);
    let start = counts();
    assert_eq!(f.do_step(0.0, 0.1), fmi2OK);
    assert_eq!(reference.do_step(0.0, 0.1), fmi2OK);

    // The master reads the state, then sets the new input.
    let (s, xv) = f.get_real(&[r.x, r.v]);
    assert_eq!(s, fmi2OK);
    assert_eq!(counts(), (start.0, start.1 + 1), "only the state outputs");
    assert_eq!(f.set_real(&[r.f], &[3.0]), fmi2OK);
    assert_eq!(f.real(r.x), xv[0]);
    assert_eq!(
        counts(),
        (start.0, start.1 + 1),
        "an input set leaves x and v current"
    );

    // The feedthrough output, for the new input: one full calculation.
    let a = f.real(r.a);
    assert_eq!(counts(), (start.0 + 1, start.1 + 1));
    assert_eq!(f.real(r.v), xv[1]);
    assert_eq!(counts(), (start.0 + 1, start.1 + 1), "all current now");

    // Same values as a model that only calculates everything at once.
    assert_eq!(reference.set_real(&[r.f], &[3.0]), fmi2OK);
    let (_, expected) = reference.get_real(&[r.x, r.v, r.a]);
    assert_eq!([xv[0], xv[1], a], [expected[0], expected[1], expected[2]]);

    // A get that mixes both kinds calculates everything.
    assert_eq!(f.do_step(0.1, 0.1), fmi2OK);
    let before = counts();
    let (_, mixed) = f.get_real(&[r.x, r.a]);
    assert_eq!(counts(), (before.0 + 1, before.1));
    assert_eq!(reference.do_step(0.1, 0.1), fmi2OK);
    let (_, expected) = reference.get_real(&[r.x, r.a]);
    assert_eq!(mixed, expected);

    // A tunable parameter may change every output: x and v are recalculated.
    assert_eq!(f.set_real(&[r.k], &[5.0]), fmi2OK);
    let before = counts();
    f.real(r.x);
    assert_eq!(counts(), (before.0, before.1 + 1));
}

#[test]
fn a_model_without_state_outputs_calculates_everything() {
    let r = &layout().1;
    let f = Fmu::<Counting<false>>::ready(0.0);
    assert_eq!(f.do_step(0.0, 0.1), fmi2OK);
    let before = counts();
    f.real(r.x);
    assert_eq!(counts(), (before.0 + 1, before.1));
    // Everything is current after that: the feedthrough output needs nothing.
    f.real(r.a);
    assert_eq!(counts(), (before.0 + 1, before.1));
    assert_eq!(f.set_real(&[r.f], &[1.0]), fmi2OK);
    f.real(r.x);
    assert_eq!(counts(), (before.0 + 1, before.1), "x does not depend on F");
    f.real(r.a);
    assert_eq!(counts(), (before.0 + 2, before.1));
}

#[test]
fn with_the_state_outputs_current_only_the_feedthrough_ones_are_calculated() {
    let r = &layout().1;
    let f = Fmu::<Counting<true, true>>::ready(0.0);
    let reference = Fmu::<Counting<false>>::ready(0.0);
    assert_eq!(f.do_step(0.0, 0.1), fmi2OK);
    assert_eq!(reference.do_step(0.0, 0.1), fmi2OK);
    let (full, feed) = (FULL.get(), FEEDTHROUGH.get());

    // The master's exchange: the state, the new input, the feedthrough output.
    let (_, xv) = f.get_real(&[r.x, r.v]);
    assert_eq!(f.set_real(&[r.f], &[3.0]), fmi2OK);
    let a = f.real(r.a);
    assert_eq!((FULL.get(), FEEDTHROUGH.get()), (full, feed + 1), "a alone");
    assert_eq!(reference.set_real(&[r.f], &[3.0]), fmi2OK);
    let (_, expected) = reference.get_real(&[r.x, r.v, r.a]);
    assert_eq!([xv[0], xv[1], a], [expected[0], expected[1], expected[2]]);

    // After a step the state outputs are not current: everything (the
    // counters are shared with the reference, which counted its own get).
    assert_eq!(f.do_step(0.1, 0.1), fmi2OK);
    let (full, feed) = (FULL.get(), FEEDTHROUGH.get());
    f.real(r.a);
    assert_eq!((FULL.get(), FEEDTHROUGH.get()), (full + 1, feed));
    // A tunable parameter may change every output: everything again.
    assert_eq!(f.set_real(&[r.k], &[5.0]), fmi2OK);
    f.real(r.a);
    assert_eq!((FULL.get(), FEEDTHROUGH.get()), (full + 2, feed));
}

//! Outputs calculated on request (`Var::on_request`): the layer calls
//! `calculate_requested_outputs` only before a get that asks for one of
//! them, once per state, and their values are always those of the present
//! state: after a step, a tunable parameter, a restored FMU state, in
//! initialization mode and after `fmi2Terminate`. The model is the example
//! oscillator with its energy m v^2 / 2 + k x^2 / 2 as such an output,
//! checked against x and v read from the same FMU.

mod common;

use std::cell::Cell;

use common::oscillator::{layout, Oscillator};
use common::*;
use fmi2_export::{
    Causality, CoSimModel, Logger, ModelError, ModelInfo, StepOutcome, Values, Var, Variability,
    VariableTable,
};
use serde::{Deserialize, Serialize};

thread_local! {
    static REQUESTED: Cell<u32> = const { Cell::new(0) };
}

/// The energy's value reference: after the oscillator's variables.
fn energy_vr() -> u32 {
    layout().0.len() as u32
}

fn table() -> VariableTable {
    let mut t = layout().0.clone();
    t.add(
        Var::real("energy", Causality::Output, Variability::Continuous)
            .unit("J")
            .no_feedthrough()
            .on_request()
            .description("m v^2 / 2 + k x^2 / 2"),
    );
    t
}

#[derive(Clone, Debug, Serialize, Deserialize)]
struct WithEnergy(Oscillator);

impl CoSimModel for WithEnergy {
    fn info() -> ModelInfo {
        Oscillator::info()
    }
    fn variables() -> VariableTable {
        table()
    }
    fn initialize(values: &Values, start_time: f64) -> Result<Self, ModelError> {
        Oscillator::initialize(values, start_time).map(WithEnergy)
    }
    fn calculate_outputs(
        &mut self,
        values: &mut Values,
        log: &mut Logger,
    ) -> Result<(), ModelError> {
        self.0.calculate_outputs(values, log)
    }
    fn calculate_requested_outputs(
        &mut self,
        values: &mut Values,
        log: &mut Logger,
    ) -> Result<(), ModelError> {
        REQUESTED.set(REQUESTED.get() + 1);
        let r = &layout().1;
        let mut scratch = values.clone();
        self.0.calculate_outputs(&mut scratch, log)?;
        let (x, v) = (scratch.real(r.x), scratch.real(r.v));
        let energy = 0.5 * values.real(r.m) * v * v + 0.5 * values.real(r.k) * x * x;
        values.set_real(energy_vr(), energy);
        Ok(())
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

/// m v^2 / 2 + k x^2 / 2 from the FMU's own x, v, m and k.
fn energy_of(f: &Fmu<WithEnergy>) -> f64 {
    let r = &layout().1;
    let (_, xvmk) = f.get_real(&[r.x, r.v, r.m, r.k]);
    0.5 * xvmk[2] * xvmk[1] * xvmk[1] + 0.5 * xvmk[3] * xvmk[0] * xvmk[0]
}

#[test]
fn a_requested_output_is_calculated_only_when_asked_and_always_current() {
    let r = &layout().1;
    let e = energy_vr();
    let f = Fmu::<WithEnergy>::new(false);
    assert_eq!(f.setup(0.0), fmi2OK);
    assert_eq!(f.enter_init(), fmi2OK);
    // Initialization mode: x = x0 = 1, v = 0, k = 4.
    assert_eq!(f.real(e), 2.0);
    assert_eq!(f.exit_init(), fmi2OK);

    // A master that never asks for it never pays for it.
    let start = REQUESTED.get();
    for k in 0..5 {
        assert_eq!(f.do_step(0.1 * k as f64, 0.1), fmi2OK);
        let (s, _) = f.get_real(&[r.x, r.v, r.a]);
        assert_eq!(s, fmi2OK);
    }
    assert_eq!(REQUESTED.get(), start, "not asked for, not calculated");

    // Asked for: once for this state, with this state's value.
    let energy = f.real(e);
    assert_eq!(REQUESTED.get(), start + 1);
    assert_eq!(energy, energy_of(&f));
    assert!(energy > 0.0 && energy < 2.0, "damped: {energy}");
    assert_eq!(f.real(e), energy);
    // An input does not change the state.
    assert_eq!(f.set_real(&[r.f], &[3.0]), fmi2OK);
    assert_eq!(f.real(e), energy);
    assert_eq!(
        REQUESTED.get(),
        start + 1,
        "current until the state changes"
    );

    // After a step: the new state's value.
    assert_eq!(f.do_step(0.5, 0.1), fmi2OK);
    let after_step = f.real(e);
    assert_eq!(REQUESTED.get(), start + 2);
    assert_eq!(after_step, energy_of(&f));
    assert_ne!(after_step, energy);

    // A tunable parameter changes it.
    assert_eq!(f.set_real(&[r.k], &[5.0]), fmi2OK);
    assert_eq!(f.real(e), energy_of(&f));
    assert_eq!(REQUESTED.get(), start + 3);

    // A restored FMU state brings its own value back.
    let (s, saved) = f.get_state();
    assert_eq!(s, fmi2OK);
    let at_saved = f.real(e);
    assert_eq!(f.do_step(0.6, 0.1), fmi2OK);
    assert_ne!(f.real(e), at_saved);
    assert_eq!(f.set_state(saved), fmi2OK);
    assert_eq!(f.real(e), at_saved);
    assert_eq!(f.real(e), energy_of(&f));
    let mut saved = saved;
    assert_eq!(f.free_state(&mut saved), fmi2OK);

    // Terminate leaves the final state's value, even if never asked since.
    assert_eq!(f.do_step(0.6, 0.1), fmi2OK);
    assert_eq!(f.terminate(), fmi2OK);
    assert_eq!(f.real(e), energy_of(&f));
}

#[test]
fn only_an_output_without_feedthrough_can_be_calculated_on_request() {
    let mut t = layout().0.clone();
    t.add(
        Var::real("late", Causality::Output, Variability::Continuous)
            .depends_on([layout().1.f])
            .on_request(),
    );
    let error = t.validate().unwrap_err();
    assert!(
        error.contains("late: only an output without direct feedthrough"),
        "{error}"
    );
}

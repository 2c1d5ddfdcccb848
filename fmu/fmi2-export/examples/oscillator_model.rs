//! A damped mass-spring oscillator `m x'' + d x' + k x = F`: the example
//! model of `fmi2-export`, shared by the cdylib example and the tests.
//!
//! Variables: input `F` (N); parameters `m` (kg, fixed), `k` (N/m,
//! tunable), `d` (N.s/m, fixed), `x0` (m, fixed); outputs `x` (m) and `v`
//! (m/s) without direct feedthrough, `a` (m/s2) with direct feedthrough from
//! `F`; calculated parameter `omega0 = sqrt(k/m)` (rad/s, shown in deg/s).

use std::sync::OnceLock;

use fmi2_export::{
    BaseUnit, Causality, CoSimModel, DefaultExperiment, Logger, ModelError, ModelInfo, StepOutcome,
    UnitDefinition, Values, Var, Variability, VariableTable,
};
use serde::{Deserialize, Serialize};

pub const GUID: &str = "{5f0e2a8e-6c1b-4c57-9a43-0a1d2c3b4e01}";

/// Value references, assigned by the table builder.
pub struct Vrs {
    pub f: u32,
    pub m: u32,
    pub k: u32,
    pub d: u32,
    pub x0: u32,
    pub x: u32,
    pub v: u32,
    pub a: u32,
    pub omega0: u32,
}

/// The table and the value references, built once.
pub fn layout() -> &'static (VariableTable, Vrs) {
    static LAYOUT: OnceLock<(VariableTable, Vrs)> = OnceLock::new();
    LAYOUT.get_or_init(|| {
        use Causality::*;
        use Variability::*;
        let mut t = VariableTable::new();
        let f = t.add(
            Var::real("F", Input, Continuous)
                .start(0.0)
                .unit("N")
                .description("External force"),
        );
        let m = t.add(
            Var::real("m", Parameter, Fixed)
                .start(1.0)
                .unit("kg")
                .min(0.0)
                .description("Mass"),
        );
        let k = t.add(
            Var::real("k", Parameter, Tunable)
                .start(4.0)
                .unit("N/m")
                .min(0.0)
                .description("Stiffness"),
        );
        let d = t.add(
            Var::real("d", Parameter, Fixed)
                .start(0.2)
                .unit("N.s/m")
                .min(0.0)
                .description("Damping"),
        );
        let x0 = t.add(
            Var::real("x0", Parameter, Fixed)
                .start(1.0)
                .unit("m")
                .description("Initial position"),
        );
        let x = t.add(
            Var::real("x", Output, Continuous)
                .unit("m")
                .no_feedthrough()
                .description("Position"),
        );
        let v = t.add(
            Var::real("v", Output, Continuous)
                .unit("m/s")
                .no_feedthrough()
                .description("Velocity"),
        );
        let a = t.add(
            Var::real("a", Output, Continuous)
                .unit("m/s2")
                .depends_on([f])
                .description("Acceleration"),
        );
        let omega0 = t.add(
            Var::real("omega0", CalculatedParameter, Fixed)
                .unit("rad/s")
                .display_unit("deg/s")
                .description("Undamped natural angular frequency"),
        );
        (
            t,
            Vrs {
                f,
                m,
                k,
                d,
                x0,
                x,
                v,
                a,
                omega0,
            },
        )
    })
}

fn vrs() -> &'static Vrs {
    &layout().1
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Oscillator {
    m: f64,
    k: f64,
    d: f64,
    x: f64,
    v: f64,
}

fn positive(values: &Values, vr: u32, name: &str, strictly: bool) -> Result<f64, ModelError> {
    let x = values.real(vr);
    let ok = x.is_finite() && if strictly { x > 0.0 } else { x >= 0.0 };
    if ok {
        Ok(x)
    } else {
        Err(ModelError::bad_value(
            name,
            x,
            if strictly {
                "must be > 0"
            } else {
                "must be >= 0"
            },
        ))
    }
}

impl Oscillator {
    fn acceleration(&self, force: f64, x: f64, v: f64) -> f64 {
        (force - self.k * x - self.d * v) / self.m
    }
}

impl CoSimModel for Oscillator {
    fn info() -> ModelInfo {
        let si = |kg, m, s| BaseUnit {
            kg,
            m,
            s,
            ..BaseUnit::default()
        };
        ModelInfo {
            model_identifier: "oscillator",
            model_name: "Oscillator".to_owned(),
            guid: GUID.to_owned(),
            description: "Damped mass-spring oscillator driven by an input force".to_owned(),
            author: "cogiro-fmi".to_owned(),
            version: "0.1.0".to_owned(),
            copyright: None,
            license: Some("MIT OR Apache-2.0".to_owned()),
            generation_tool: "fmi2-export 0.1.0".to_owned(),
            generation_date_and_time: "2026-01-01T00:00:00Z".to_owned(),
            default_experiment: Some(DefaultExperiment {
                start_time: 0.0,
                stop_time: 10.0,
                step_size: 1e-2,
                tolerance: None,
            }),
            unit_definitions: vec![
                UnitDefinition::new("N", si(1, 1, -2)),
                UnitDefinition::new("kg", si(1, 0, 0)),
                UnitDefinition::new("N/m", si(1, 0, -2)),
                UnitDefinition::new("N.s/m", si(1, 0, -1)),
                UnitDefinition::new("m", si(0, 1, 0)),
                UnitDefinition::new("m/s", si(0, 1, -1)),
                UnitDefinition::new("m/s2", si(0, 1, -2)),
                UnitDefinition::new(
                    "rad/s",
                    BaseUnit {
                        s: -1,
                        rad: 1,
                        ..BaseUnit::default()
                    },
                )
                .with_display("deg/s", 57.29577951308232, 0.0),
            ],
        }
    }

    fn variables() -> VariableTable {
        layout().0.clone()
    }

    fn initialize(values: &Values, _start_time: f64) -> Result<Self, ModelError> {
        let r = vrs();
        let x0 = values.real(r.x0);
        if !x0.is_finite() {
            return Err(ModelError::bad_value("x0", x0, "must be finite"));
        }
        Ok(Oscillator {
            m: positive(values, r.m, "m", true)?,
            k: positive(values, r.k, "k", false)?,
            d: positive(values, r.d, "d", false)?,
            x: x0,
            v: 0.0,
        })
    }

    fn calculate_outputs(
        &mut self,
        values: &mut Values,
        _log: &mut Logger,
    ) -> Result<(), ModelError> {
        let r = vrs();
        let a = self.acceleration(values.real(r.f), self.x, self.v);
        values.set_real(r.x, self.x);
        values.set_real(r.v, self.v);
        values.set_real(r.a, a);
        values.set_real(r.omega0, (self.k / self.m).sqrt());
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        _t: f64,
        h: f64,
        _log: &mut Logger,
    ) -> Result<StepOutcome, ModelError> {
        // RK4 with sub-steps of at most 1 ms; the force is held over the step.
        let force = values.real(vrs().f);
        let n = (h / 1e-3).ceil().max(1.0) as usize;
        let dt = h / n as f64;
        for _ in 0..n {
            let (x, v) = (self.x, self.v);
            let f = |x: f64, v: f64| (v, self.acceleration(force, x, v));
            let k1 = f(x, v);
            let k2 = f(x + 0.5 * dt * k1.0, v + 0.5 * dt * k1.1);
            let k3 = f(x + 0.5 * dt * k2.0, v + 0.5 * dt * k2.1);
            let k4 = f(x + dt * k3.0, v + dt * k3.1);
            self.x = x + dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            self.v = v + dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        }
        Ok(StepOutcome::Ok)
    }

    fn tunable_changed(&mut self, values: &Values) -> Result<(), ModelError> {
        self.k = positive(values, vrs().k, "k", false)?;
        Ok(())
    }
}

//! A test model whose misbehaviour is chosen by its tunable Integer
//! parameter `mode`: 0 normal, 1 do_step discards, 2 do_step errors,
//! 3 do_step fails fatally, 4 do_step panics, 5 output `y` becomes NaN,
//! 6 calculate_outputs panics.

use std::sync::OnceLock;

use fmi2_export::{
    Causality, CoSimModel, Logger, ModelError, ModelInfo, StepOutcome, Values, Var, Variability,
    VariableTable,
};
use serde::{Deserialize, Serialize};

pub const GUID: &str = "{faulty-0000-test}";

pub struct Vrs {
    pub u: u32,
    pub gain: u32,
    pub mode: u32,
    pub flag: u32,
    pub count: u32,
    pub y: u32,
    pub z: u32,
    pub twice: u32,
}

pub fn layout() -> &'static (VariableTable, Vrs) {
    static L: OnceLock<(VariableTable, Vrs)> = OnceLock::new();
    L.get_or_init(|| {
        use Causality::*;
        use Variability::*;
        let mut t = VariableTable::new();
        let u = t.add(Var::real("u", Input, Continuous).start(0.0));
        let gain = t.add(Var::real("gain", Parameter, Fixed).start(2.0));
        let mode = t.add(Var::integer("mode", Parameter, Tunable).start(0));
        let flag = t.add(Var::boolean("flag", Parameter, Tunable).start(false));
        let count = t.add(Var::integer("count", Output, Discrete).no_feedthrough());
        let y = t.add(Var::real("y", Output, Continuous).depends_on([u]));
        let z = t.add(Var::real("z", Output, Continuous).no_feedthrough());
        let twice = t.add(Var::real("twice", CalculatedParameter, Fixed));
        (
            t,
            Vrs {
                u,
                gain,
                mode,
                flag,
                count,
                y,
                z,
                twice,
            },
        )
    })
}

pub fn vrs() -> &'static Vrs {
    &layout().1
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Faulty {
    gain: f64,
    mode: i32,
    z: f64,
    count: i32,
}

impl CoSimModel for Faulty {
    fn info() -> ModelInfo {
        ModelInfo {
            model_identifier: "faulty",
            model_name: "Faulty".to_owned(),
            guid: GUID.to_owned(),
            description: String::new(),
            author: String::new(),
            version: String::new(),
            copyright: None,
            license: None,
            generation_tool: "test".to_owned(),
            generation_date_and_time: "2026-01-01T00:00:00Z".to_owned(),
            default_experiment: None,
            unit_definitions: Vec::new(),
        }
    }

    fn variables() -> VariableTable {
        layout().0.clone()
    }

    fn initialize(values: &Values, _start_time: f64) -> Result<Self, ModelError> {
        let gain = values.real(vrs().gain);
        if gain.is_nan() || gain < 0.0 {
            return Err(ModelError::bad_value("gain", gain, "must be >= 0"));
        }
        Ok(Faulty {
            gain,
            mode: values.integer(vrs().mode),
            z: 0.0,
            count: 0,
        })
    }

    fn calculate_outputs(
        &mut self,
        values: &mut Values,
        _log: &mut Logger,
    ) -> Result<(), ModelError> {
        let r = vrs();
        if self.mode == 6 {
            panic!("calculate_outputs panics on purpose");
        }
        let y = if self.mode == 5 {
            f64::NAN
        } else {
            self.gain * values.real(r.u)
        };
        values.set_real(r.y, y);
        values.set_real(r.z, self.z);
        values.set_integer(r.count, self.count);
        values.set_real(r.twice, 2.0 * self.gain);
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        log: &mut Logger,
    ) -> Result<StepOutcome, ModelError> {
        log.event(&format!("step %d %s at t = {t}"));
        match self.mode {
            1 => return Ok(StepOutcome::Discard("mode 1 discards".to_owned())),
            2 => return Err(ModelError::new("mode 2 fails")),
            3 => return Err(ModelError::fatal("mode 3 is fatal")),
            4 => panic!("do_step panics on purpose"),
            _ => {}
        }
        self.z += values.real(vrs().u) * h;
        self.count += 1;
        Ok(StepOutcome::Ok)
    }

    fn tunable_changed(&mut self, values: &Values) -> Result<(), ModelError> {
        let mode = values.integer(vrs().mode);
        if mode < 0 {
            return Err(ModelError::bad_value("mode", mode, "must be >= 0"));
        }
        self.mode = mode;
        Ok(())
    }
}

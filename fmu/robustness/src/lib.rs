//! Test harness for the CoGiRo FMUs as an importer sees them: the packaged
//! `build/fmus/<id>.fmu` archives are unpacked and loaded by the `fmi` crate
//! (the importer the master uses). The safe API (`fmi::fmi2::instance`) runs
//! the closed loops; [`RawInstance`] makes the raw C calls the safe API does
//! not expose (NULL pointers, wrong types, calls in every state) through the
//! importer's own bindings, with a real variadic C logger that captures the
//! messages (`fmi2-test-logger`).
//!
//! The archives are built by `scripts/setup.sh` (the first step of
//! `scripts/test.sh`) or by
//! `cargo run --release -p fmu-packager -- --out build/fmus --all`; the FMUs
//! are those of `fmu/fmus.txt` ([`Fmu::all`]).

use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CString};
use std::path::{Path, PathBuf};
use std::ptr;

pub use fmi;
use fmi::fmi2::binding::{self, Fmi2Binding};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::{Causality, ScalarVariableElement, Variability};
use fmi::traits::{FmiImport, FmiStatus};
use fmi2_test_logger::{fmi2_test_logger, Capture, Record};

/// The FMU in the plant's role of the closed-loop tests (in `fmu/fmus.txt`).
pub const PLANT: &str = "cogiro_plant";
/// The FMU in the controller's role (in `fmu/fmus.txt`).
pub const CONTROLLER: &str = "cogiro_controller";
/// The sensors FMU, between plant and controller (in `fmu/fmus.txt`).
pub const SENSORS: &str = "cogiro_sensors";

/// The workspace root (two levels above this crate).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("workspace root")
}

/// The model identifiers of `fmu/fmus.txt`: the FMUs every test that
/// holds for any FMU runs on.
pub fn fmu_ids() -> Vec<String> {
    fmu_packager::fmu_ids(&workspace_root()).unwrap_or_else(|e| panic!("{e}"))
}

/// `build/fmus/<id>.fmu` (or under `COGIRO_FMU_DIR`); panics with the build
/// command when it is missing, or stale under CI (the one check of
/// `fmu_packager::require_built`): these tests must not silently skip.
pub fn fmu_path(id: &str) -> PathBuf {
    let dir = std::env::var_os("COGIRO_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("build/fmus"));
    fmu_packager::require_built(&workspace_root(), &dir, id).unwrap_or_else(|e| panic!("{e}"))
}

/// Type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    String,
}

/// What a test needs to know of one variable (read from modelDescription.xml).
#[derive(Clone, Debug)]
pub struct VarDesc {
    pub name: String,
    pub vr: u32,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Option<Variability>,
    pub real_start: Option<f64>,
    /// Start value of an Integer variable.
    pub int_start: Option<i32>,
}

impl VarDesc {
    pub fn is_input(&self) -> bool {
        self.causality == Causality::Input
    }
    pub fn is_output(&self) -> bool {
        self.causality == Causality::Output
    }
    pub fn is_parameter(&self) -> bool {
        self.causality == Causality::Parameter
    }
    pub fn is_tunable(&self) -> bool {
        self.variability == Some(Variability::Tunable)
    }
}

/// One loaded FMU: the importer (unpacked archive, parsed description) and
/// the variables by name.
pub struct Fmu {
    pub id: String,
    pub import: Fmi2Import,
    pub vars: Vec<VarDesc>,
    pub guid: String,
    by_name: HashMap<String, usize>,
}

impl Fmu {
    /// Loads `build/fmus/<id>.fmu` with `fmi::import::from_path`.
    pub fn load(id: &str) -> Fmu {
        let import: Fmi2Import = fmi::import::from_path(fmu_path(id))
            .unwrap_or_else(|e| panic!("cannot import {id}: {e}"));
        Self::from_import(id, import)
    }

    pub fn plant() -> Fmu {
        Self::load(PLANT)
    }

    pub fn controller() -> Fmu {
        Self::load(CONTROLLER)
    }

    /// Every FMU of `fmu/fmus.txt`, loaded.
    pub fn all() -> Vec<Fmu> {
        fmu_ids().iter().map(|id| Self::load(id)).collect()
    }

    pub fn from_import(id: &str, import: Fmi2Import) -> Fmu {
        let md = import.model_description();
        let guid = md.guid.clone();
        let vars: Vec<VarDesc> = md
            .model_variables
            .variables
            .iter()
            .map(|sv| {
                let (kind, real_start, int_start) = match &sv.elem {
                    ScalarVariableElement::Real(r) => (Kind::Real, r.start, None),
                    ScalarVariableElement::Integer(i) => (Kind::Integer, None, i.start),
                    ScalarVariableElement::Boolean(_) => (Kind::Boolean, None, None),
                    _ => (Kind::String, None, None),
                };
                VarDesc {
                    name: sv.name.clone(),
                    vr: sv.value_reference,
                    kind,
                    causality: sv.causality.clone(),
                    variability: sv.variability,
                    real_start,
                    int_start,
                }
            })
            .collect();
        let by_name = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        Fmu {
            id: id.to_owned(),
            import,
            vars,
            guid,
            by_name,
        }
    }

    pub fn var(&self, name: &str) -> &VarDesc {
        let i = self
            .by_name
            .get(name)
            .unwrap_or_else(|| panic!("{}: no variable {name}", self.id));
        &self.vars[*i]
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.var(name).vr
    }

    /// `name[1]..name[n]`.
    pub fn array(&self, name: &str, n: usize) -> Vec<u32> {
        (1..=n).map(|i| self.vr(&format!("{name}[{i}]"))).collect()
    }

    /// Declared Real start value.
    pub fn start(&self, name: &str) -> f64 {
        self.var(name)
            .real_start
            .unwrap_or_else(|| panic!("{name} has no Real start"))
    }

    /// One past the largest value reference.
    pub fn vr_end(&self) -> u32 {
        self.vars.iter().map(|v| v.vr + 1).max().unwrap_or(0)
    }

    /// A co-simulation instance through the importer's safe API.
    pub fn instantiate(&self, name: &str) -> InstanceCS {
        self.import
            .instantiate_cs(name, false, false)
            .unwrap_or_else(|e| panic!("{}: instantiate_cs failed: {e}", self.id))
    }

    /// The importer's raw bindings of the shared library (the same library
    /// the safe instances use: `dlopen` of one path is reference-counted).
    pub fn binding(&self) -> Fmi2Binding {
        self.import
            .binding(&self.id)
            .unwrap_or_else(|e| panic!("{}: cannot load the shared library: {e}", self.id))
    }

    /// The resource location URI the importer passes to `fmi2Instantiate`.
    pub fn resource_uri(&self) -> String {
        self.import.canonical_resource_path_string()
    }
}

// ---------------------------------------------------------------------- status

/// `fmi2Status` as a Rust enum (comparisons and messages).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
    Other(i64),
}

impl Status {
    pub fn from_raw(s: binding::fmi2Status) -> Status {
        match s as i64 {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            x => Status::Other(x),
        }
    }
    /// OK or Warning.
    pub fn is_success(self) -> bool {
        matches!(self, Status::Ok | Status::Warning)
    }
}

// ---------------------------------------------------------------------- raw instance

type CLogger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

/// The C test logger as the importer's logger type.
pub fn c_logger() -> binding::fmi2CallbackLogger {
    let f: CLogger = fmi2_test_logger;
    // SAFETY: identical C signatures (fmi2Status is a C enum with the ABI of int).
    Some(unsafe {
        std::mem::transmute::<
            CLogger,
            unsafe extern "C" fn(
                binding::fmi2ComponentEnvironment,
                binding::fmi2String,
                binding::fmi2Status,
                binding::fmi2String,
                binding::fmi2String,
                ...
            ),
        >(f)
    })
}

/// Arguments of a raw `fmi2Instantiate` (to test refusals).
pub struct InstantiateArgs<'a> {
    pub name: Option<&'a str>,
    pub fmu_type: binding::fmi2Type,
    pub guid: &'a str,
    pub logging_on: bool,
}

/// One instance created and driven through the raw bindings.
pub struct RawInstance<'a> {
    pub b: &'a Fmi2Binding,
    pub c: binding::fmi2Component,
    pub log: Box<Capture>,
    _callbacks: Box<binding::fmi2CallbackFunctions>,
}

/// The callbacks with the C test logger and libc's allocator.
fn callbacks(log: &Capture) -> Box<binding::fmi2CallbackFunctions> {
    Box::new(binding::fmi2CallbackFunctions {
        logger: c_logger(),
        allocateMemory: Some(calloc_cb),
        freeMemory: Some(free_cb),
        stepFinished: None,
        componentEnvironment: log.env(),
    })
}

unsafe extern "C" fn calloc_cb(n: usize, size: usize) -> *mut c_void {
    extern "C" {
        fn calloc(n: usize, size: usize) -> *mut c_void;
    }
    // SAFETY: libc calloc.
    unsafe { calloc(n, size) }
}

unsafe extern "C" fn free_cb(p: *mut c_void) {
    extern "C" {
        fn free(p: *mut c_void);
    }
    // SAFETY: libc free of a calloc'd pointer (or NULL).
    unsafe { free(p) }
}

/// `fmi2Instantiate` with the given arguments; `Err(messages)` if NULL.
pub fn raw_instantiate<'a>(
    fmu: &Fmu,
    b: &'a Fmi2Binding,
    args: &InstantiateArgs,
) -> Result<RawInstance<'a>, Vec<Record>> {
    let log = Capture::new();
    let cb = callbacks(&log);
    let name = args.name.map(|n| CString::new(n).unwrap());
    let guid = CString::new(args.guid).unwrap();
    let res = CString::new(fmu.resource_uri()).unwrap();
    // SAFETY: valid C strings (or NULL for the name), callbacks that outlive
    // the instance (kept in the RawInstance).
    let c = unsafe {
        b.fmi2Instantiate(
            name.as_ref().map_or(ptr::null(), |n| n.as_ptr()),
            args.fmu_type,
            guid.as_ptr(),
            res.as_ptr(),
            &*cb,
            0,
            args.logging_on as binding::fmi2Boolean,
        )
    };
    if c.is_null() {
        return Err(log.records());
    }
    Ok(RawInstance {
        b,
        c,
        log,
        _callbacks: cb,
    })
}

// FMU-state handles are opaque: the tests pass only NULL (which the FMU refuses)
// or handles this FMU returned, so the wrappers stay plain functions.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
impl<'a> RawInstance<'a> {
    /// A co-simulation instance with the right GUID, logging on.
    pub fn new(fmu: &Fmu, b: &'a Fmi2Binding) -> RawInstance<'a> {
        Self::with_logging(fmu, b, true)
    }

    pub fn with_logging(fmu: &Fmu, b: &'a Fmi2Binding, logging_on: bool) -> RawInstance<'a> {
        raw_instantiate(
            fmu,
            b,
            &InstantiateArgs {
                name: Some("robustness"),
                fmu_type: binding::fmi2Type_fmi2CoSimulation,
                guid: &fmu.guid,
                logging_on,
            },
        )
        .unwrap_or_else(|log| panic!("{}: fmi2Instantiate returned NULL: {log:?}", fmu.id))
    }

    /// Instantiated, set up at 0, initialized (stepComplete), or the status that failed.
    pub fn ready(fmu: &Fmu, b: &'a Fmi2Binding) -> RawInstance<'a> {
        let i = Self::new(fmu, b);
        assert_eq!(i.setup(0.0), Status::Ok);
        assert_eq!(i.enter_init(), Status::Ok);
        assert!(i.exit_init().is_success(), "{:?}", i.messages());
        i
    }

    pub fn messages(&self) -> Vec<String> {
        self.log.records().into_iter().map(|r| r.message).collect()
    }

    pub fn logged(&self, needle: &str) -> bool {
        self.log.contains(needle)
    }

    // SAFETY (all wrappers): `self.c` is a live instance of this binding and
    // every pointer passed points to a live buffer of the stated length.

    pub fn setup(&self, t0: f64) -> Status {
        Status::from_raw(unsafe { self.b.fmi2SetupExperiment(self.c, 0, 0.0, t0, 0, 0.0) })
    }
    pub fn enter_init(&self) -> Status {
        Status::from_raw(unsafe { self.b.fmi2EnterInitializationMode(self.c) })
    }
    pub fn exit_init(&self) -> Status {
        Status::from_raw(unsafe { self.b.fmi2ExitInitializationMode(self.c) })
    }
    pub fn terminate(&self) -> Status {
        Status::from_raw(unsafe { self.b.fmi2Terminate(self.c) })
    }
    pub fn reset(&self) -> Status {
        Status::from_raw(unsafe { self.b.fmi2Reset(self.c) })
    }
    pub fn do_step(&self, t: f64, h: f64) -> Status {
        Status::from_raw(unsafe { self.b.fmi2DoStep(self.c, t, h, 1) })
    }
    pub fn get_reals(&self, vrs: &[u32]) -> (Status, Vec<f64>) {
        let mut out = vec![-12345.0; vrs.len()];
        let s = unsafe {
            self.b
                .fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        (Status::from_raw(s), out)
    }
    /// Values of `vrs`, asserting success.
    pub fn reals(&self, vrs: &[u32]) -> Vec<f64> {
        let (s, v) = self.get_reals(vrs);
        assert!(s.is_success(), "fmi2GetReal: {s:?}: {:?}", self.messages());
        v
    }
    pub fn real(&self, vr: u32) -> f64 {
        self.reals(&[vr])[0]
    }
    pub fn set_reals(&self, vrs: &[u32], values: &[f64]) -> Status {
        assert_eq!(vrs.len(), values.len());
        Status::from_raw(unsafe {
            self.b
                .fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }
    pub fn get_integers(&self, vrs: &[u32]) -> (Status, Vec<i32>) {
        let mut out = vec![-12345; vrs.len()];
        let s = unsafe {
            self.b
                .fmi2GetInteger(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        (Status::from_raw(s), out)
    }
    pub fn integer(&self, vr: u32) -> i32 {
        let (s, v) = self.get_integers(&[vr]);
        assert!(
            s.is_success(),
            "fmi2GetInteger: {s:?}: {:?}",
            self.messages()
        );
        v[0]
    }
    pub fn set_integers(&self, vrs: &[u32], values: &[i32]) -> Status {
        Status::from_raw(unsafe {
            self.b
                .fmi2SetInteger(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }
    pub fn get_booleans(&self, vrs: &[u32]) -> (Status, Vec<i32>) {
        let mut out = vec![-12345; vrs.len()];
        let s = unsafe {
            self.b
                .fmi2GetBoolean(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        (Status::from_raw(s), out)
    }
    pub fn set_booleans(&self, vrs: &[u32], values: &[i32]) -> Status {
        Status::from_raw(unsafe {
            self.b
                .fmi2SetBoolean(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }
    /// `fmi2GetFMUstate` into a new state (NULL on failure).
    pub fn get_state(&self) -> (Status, binding::fmi2FMUstate) {
        let mut st: binding::fmi2FMUstate = ptr::null_mut();
        let s = unsafe { self.b.fmi2GetFMUstate(self.c, &mut st) };
        (Status::from_raw(s), st)
    }
    pub fn set_state(&self, st: binding::fmi2FMUstate) -> Status {
        Status::from_raw(unsafe { self.b.fmi2SetFMUstate(self.c, st) })
    }
    pub fn free_state(&self, st: &mut binding::fmi2FMUstate) -> Status {
        Status::from_raw(unsafe { self.b.fmi2FreeFMUstate(self.c, st) })
    }
    /// Size + serialize.
    pub fn serialize(&self, st: binding::fmi2FMUstate) -> Result<Vec<u8>, Status> {
        let mut size = 0usize;
        let s =
            Status::from_raw(unsafe { self.b.fmi2SerializedFMUstateSize(self.c, st, &mut size) });
        if s != Status::Ok {
            return Err(s);
        }
        let mut buf = vec![0u8; size];
        let s = Status::from_raw(unsafe {
            self.b.fmi2SerializeFMUstate(
                self.c,
                st,
                buf.as_mut_ptr() as *mut binding::fmi2Byte,
                size,
            )
        });
        if s != Status::Ok {
            return Err(s);
        }
        Ok(buf)
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (Status, binding::fmi2FMUstate) {
        let mut st: binding::fmi2FMUstate = ptr::null_mut();
        let s = unsafe {
            self.b.fmi2DeSerializeFMUstate(
                self.c,
                bytes.as_ptr() as *const binding::fmi2Byte,
                bytes.len(),
                &mut st,
            )
        };
        (Status::from_raw(s), st)
    }
}

impl Drop for RawInstance<'_> {
    fn drop(&mut self) {
        // SAFETY: the instance is live and freed once.
        unsafe { self.b.fmi2FreeInstance(self.c) };
    }
}

// ---------------------------------------------------------------------- closed loop

/// The signals the controller reads, in exchange order: the pose, its rate,
/// the winch angles and the winch speeds (names and sizes on the plant and
/// the controller; the sensors FMU has the same inputs and `measured_*`
/// outputs).
const SIGNALS: [(&str, usize); 4] = [
    ("pose", 6),
    ("velocity", 6),
    ("winch_angle", 8),
    ("winch_speed", 8),
];

/// The value references of [`SIGNALS`] on `fmu`, with `prefix` on the names.
fn signals(fmu: &Fmu, prefix: &str) -> SignalVrs {
    SIGNALS.map(|(name, n)| fmu.array(&format!("{prefix}{name}"), n))
}

/// The value references of [`SIGNALS`] on one FMU.
pub type SignalVrs = [Vec<u32>; 4];

/// Value references a closed loop needs.
#[derive(Clone, Debug)]
pub struct LoopVrs {
    pub plant_torque: Vec<u32>,
    pub ctrl_torque: Vec<u32>,
    /// [`SIGNALS`] on the plant (outputs) and on the controller (inputs).
    pub plant_signals: SignalVrs,
    pub ctrl_signals: SignalVrs,
    /// [`SIGNALS`] on the sensors FMU: its inputs, then its `measured_*`
    /// outputs (a three-FMU loop only).
    pub sensors: Option<(SignalVrs, SignalVrs)>,
    /// Every output of the plant, then of the controller, then of the
    /// sensors (if any), by type.
    pub outputs: Vec<Outputs>,
}

/// The output variables of one FMU, by type, in modelDescription order.
#[derive(Clone, Debug, Default)]
pub struct Outputs {
    pub real: Vec<u32>,
    pub integer: Vec<u32>,
    pub boolean: Vec<u32>,
}

impl Outputs {
    /// Every output of `fmu` (String outputs, which the CoGiRo FMUs have
    /// none of, are refused: they would not be compared).
    pub fn of(fmu: &Fmu) -> Outputs {
        let mut o = Outputs::default();
        for v in fmu.vars.iter().filter(|v| v.is_output()) {
            match v.kind {
                Kind::Real => o.real.push(v.vr),
                Kind::Integer => o.integer.push(v.vr),
                Kind::Boolean => o.boolean.push(v.vr),
                Kind::String => panic!("{}: String output {} not compared", fmu.id, v.name),
            }
        }
        o
    }

    /// How many there are.
    pub fn len(&self) -> usize {
        self.real.len() + self.integer.len() + self.boolean.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Their current values as bit patterns: Reals' `to_bits`, Integers
    /// and Booleans as their values.
    pub fn read(&self, inst: &mut InstanceCS) -> Vec<u64> {
        let mut real = vec![0.0; self.real.len()];
        let mut integer = vec![0; self.integer.len()];
        let mut boolean = vec![0; self.boolean.len()];
        ok(inst.get_real(&self.real, &mut real), "outputs (Real)");
        ok(
            inst.get_integer(&self.integer, &mut integer),
            "outputs (Integer)",
        );
        ok(
            inst.get_boolean(&self.boolean, &mut boolean),
            "outputs (Boolean)",
        );
        real.iter()
            .map(|v| v.to_bits())
            .chain(integer.iter().map(|&v| v as u32 as u64))
            .chain(boolean.iter().map(|&v| v as u32 as u64))
            .collect()
    }
}

impl LoopVrs {
    /// A plant -> controller loop.
    pub fn new(plant: &Fmu, ctrl: &Fmu) -> LoopVrs {
        Self::with_sensors(plant, None, ctrl)
    }

    /// A plant -> sensors -> controller loop when `sensors` is given.
    pub fn with_sensors(plant: &Fmu, sensors: Option<&Fmu>, ctrl: &Fmu) -> LoopVrs {
        let mut outputs = vec![Outputs::of(plant), Outputs::of(ctrl)];
        outputs.extend(sensors.map(Outputs::of));
        LoopVrs {
            plant_torque: plant.array("torque", 8),
            ctrl_torque: ctrl.array("torque", 8),
            plant_signals: signals(plant, ""),
            ctrl_signals: signals(ctrl, ""),
            sensors: sensors.map(|s| (signals(s, ""), signals(s, "measured_"))),
            outputs,
        }
    }
}

/// Real parameter values to set before initialization: (vr, value).
pub type Starts = Vec<(u32, f64)>;

/// The parameters of one instance, set in initialization mode: (vr, value).
#[derive(Clone, Debug, Default)]
pub struct Params {
    pub reals: Starts,
    pub integers: Vec<(u32, i32)>,
    pub booleans: Vec<(u32, bool)>,
}

impl Params {
    /// Real parameters only.
    pub fn reals(reals: &Starts) -> Params {
        Params {
            reals: reals.clone(),
            ..Params::default()
        }
    }

    /// The parameters of `fmu` by name.
    pub fn named(
        fmu: &Fmu,
        reals: &[(&str, f64)],
        integers: &[(&str, i32)],
        booleans: &[(&str, bool)],
    ) -> Params {
        Params {
            reals: reals.iter().map(|&(n, v)| (fmu.vr(n), v)).collect(),
            integers: integers.iter().map(|&(n, v)| (fmu.vr(n), v)).collect(),
            booleans: booleans.iter().map(|&(n, v)| (fmu.vr(n), v)).collect(),
        }
    }
}

impl Params {
    /// The parameters a preset file of the masters (`presets/*.txt`:
    /// `name = value` lines, `#` comments; an array's name sets each of
    /// its elements) gives `fmu`, by the type of each variable.
    pub fn from_preset(fmu: &Fmu, path: &Path) -> Params {
        let text = std::fs::read_to_string(path)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
        let mut p = Params::default();
        for line in text.lines() {
            let line = line.split('#').next().unwrap_or("").trim();
            let Some((name, value)) = line.split_once('=') else {
                continue;
            };
            let (name, value) = (name.trim(), value.trim());
            let elements: Vec<&VarDesc> = match fmu.by_name.get(name) {
                Some(&i) => vec![&fmu.vars[i]],
                None => {
                    let prefix = format!("{name}[");
                    fmu.vars
                        .iter()
                        .filter(|v| v.name.starts_with(&prefix))
                        .collect()
                }
            };
            assert!(
                !elements.is_empty(),
                "{}: {} names no variable of {}",
                path.display(),
                name,
                fmu.id
            );
            let bad = |e: &dyn std::fmt::Display| -> ! {
                panic!("{}: {name} = {value}: {e}", path.display())
            };
            for v in elements {
                match v.kind {
                    Kind::Real => p
                        .reals
                        .push((v.vr, value.parse().unwrap_or_else(|e| bad(&e)))),
                    Kind::Integer => p
                        .integers
                        .push((v.vr, value.parse().unwrap_or_else(|e| bad(&e)))),
                    Kind::Boolean => p.booleans.push((v.vr, matches!(value, "true" | "1"))),
                    Kind::String => bad(&"a String parameter"),
                }
            }
        }
        p
    }

    /// These parameters and then `more` (a later value wins).
    pub fn and(mut self, more: Params) -> Params {
        self.reals.extend(more.reals);
        self.integers.extend(more.integers);
        self.booleans.extend(more.booleans);
        self
    }
}

/// The realistic robot of issue 18 as a three-FMU loop's parameters
/// (plant, sensors, controller): cables `cable_model` (1 elastic, 2
/// sagging), the controller on encoder feedback with stretch compensation
/// and the tuned gains (`presets/tuned.txt`), the imperfect sensors of
/// `presets/sensors.txt` (quantisation, noise, one step of delay).
pub fn realistic(
    plant: &Fmu,
    sensors: &Fmu,
    ctrl: &Fmu,
    cable_model: i32,
) -> (Params, Params, Params) {
    let presets = workspace_root().join("presets");
    let p = Params::named(plant, &[], &[("cable_model", cable_model)], &[]);
    let s = Params::from_preset(sensors, &presets.join("sensors.txt"));
    let c = Params::from_preset(ctrl, &presets.join("tuned.txt")).and(Params::named(
        ctrl,
        &[],
        &[("feedback", 1)],
        &[("stretch_compensation", true)],
    ));
    (p, s, c)
}

fn ok(r: Result<fmi::fmi2::Fmi2Res, fmi::fmi2::Fmi2Error>, what: &str) {
    if let Err(e) = r {
        panic!("{what}: {e:?}");
    }
}

/// Set up, set the parameters and initialize one instance (safe API).
pub fn initialize(inst: &mut InstanceCS, starts: &Starts, t0: f64) {
    initialize_with(inst, &Params::reals(starts), t0);
}

/// [`initialize`] with Integer parameters too: (vr, value).
pub fn initialize_with_integers(
    inst: &mut InstanceCS,
    starts: &Starts,
    integers: &[(u32, i32)],
    t0: f64,
) {
    let p = Params {
        integers: integers.to_vec(),
        ..Params::reals(starts)
    };
    initialize_with(inst, &p, t0);
}

/// [`initialize`] with parameters of every type.
pub fn initialize_with(inst: &mut InstanceCS, params: &Params, t0: f64) {
    ok(inst.setup_experiment(None, t0, None), "fmi2SetupExperiment");
    ok(
        inst.enter_initialization_mode(),
        "fmi2EnterInitializationMode",
    );
    for &(vr, v) in &params.reals {
        ok(inst.set_real(&[vr], &[v]), "fmi2SetReal (parameter)");
    }
    for &(vr, v) in &params.integers {
        ok(inst.set_integer(&[vr], &[v]), "fmi2SetInteger (parameter)");
    }
    for &(vr, v) in &params.booleans {
        ok(
            inst.set_boolean(&[vr], &[v as i32]),
            "fmi2SetBoolean (parameter)",
        );
    }
    ok(
        inst.exit_initialization_mode(),
        "fmi2ExitInitializationMode",
    );
}

/// Copies the Reals `from` of `a` to the Reals `to` of `b`.
fn copy_reals(a: &mut InstanceCS, from: &[u32], b: &mut InstanceCS, to: &[u32], what: &str) {
    let mut x = vec![0.0; from.len()];
    ok(a.get_real(from, &mut x), what);
    ok(b.set_real(to, &x), what);
}

/// A plant and a controller instance coupled in a closed loop, with a
/// sensors instance between them if there is one (Jacobi on the states,
/// Gauss-Seidel on the feedthrough: the plant's outputs have none, the
/// sensors' measurements without delay and the controller's torques have).
pub struct ClosedLoop {
    pub plant: InstanceCS,
    pub ctrl: InstanceCS,
    /// The sensors FMU between plant and controller (three-FMU loop).
    pub sensors: Option<InstanceCS>,
    pub vrs: LoopVrs,
    pub time: f64,
}

/// What one communication point of a closed loop records (bit patterns
/// compared): the exchanged (true) pose and torque, and every output of
/// every FMU read after the exchange (so that the feedthrough outputs are
/// those of the new inputs).
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    pub pose: Vec<f64>,
    pub torque: Vec<f64>,
    /// [`Outputs::read`] of the plant, then of the controller, then of the
    /// sensors.
    pub outputs: Vec<u64>,
}

impl ClosedLoop {
    pub fn new(
        plant: &Fmu,
        ctrl: &Fmu,
        plant_starts: &Starts,
        ctrl_starts: &Starts,
        name: &str,
    ) -> ClosedLoop {
        Self::with_controller_integers(plant, ctrl, plant_starts, ctrl_starts, &[], name)
    }

    /// [`ClosedLoop::new`] with Integer parameters of the controller (vr, value).
    pub fn with_controller_integers(
        plant: &Fmu,
        ctrl: &Fmu,
        plant_starts: &Starts,
        ctrl_starts: &Starts,
        ctrl_integers: &[(u32, i32)],
        name: &str,
    ) -> ClosedLoop {
        let c = Params {
            integers: ctrl_integers.to_vec(),
            ..Params::reals(ctrl_starts)
        };
        Self::with(
            (plant, &Params::reals(plant_starts)),
            None,
            (ctrl, &c),
            name,
        )
    }

    /// A loop of fresh instances initialized with these parameters: plant
    /// -> controller, or plant -> sensors -> controller.
    pub fn with(
        plant: (&Fmu, &Params),
        sensors: Option<(&Fmu, &Params)>,
        ctrl: (&Fmu, &Params),
        name: &str,
    ) -> ClosedLoop {
        let mut p = plant.0.instantiate(&format!("{name}_plant"));
        let mut c = ctrl.0.instantiate(&format!("{name}_controller"));
        initialize_with(&mut p, plant.1, 0.0);
        initialize_with(&mut c, ctrl.1, 0.0);
        let s = sensors.map(|(f, params)| {
            let mut s = f.instantiate(&format!("{name}_sensors"));
            initialize_with(&mut s, params, 0.0);
            s
        });
        ClosedLoop {
            plant: p,
            ctrl: c,
            sensors: s,
            vrs: LoopVrs::with_sensors(plant.0, sensors.map(|s| s.0), ctrl.0),
            time: 0.0,
        }
    }

    /// Exchange the values at the current time: plant state (-> sensors)
    /// -> controller -> torques -> plant. Returns the sample.
    pub fn exchange(&mut self) -> Sample {
        let v = &self.vrs;
        let mut pose = vec![0.0; 6];
        ok(
            self.plant.get_real(&v.plant_signals[0], &mut pose),
            "plant pose",
        );
        // The pose and rate (feedback = 0) or the winch encoders
        // (feedback = 1): the controller is given all four.
        for (k, (what, _)) in SIGNALS.iter().enumerate() {
            match (&mut self.sensors, &v.sensors) {
                (Some(s), Some((inputs, measured))) => {
                    copy_reals(&mut self.plant, &v.plant_signals[k], s, &inputs[k], what);
                    copy_reals(s, &measured[k], &mut self.ctrl, &v.ctrl_signals[k], what);
                }
                _ => copy_reals(
                    &mut self.plant,
                    &v.plant_signals[k],
                    &mut self.ctrl,
                    &v.ctrl_signals[k],
                    what,
                ),
            }
        }
        let mut torque = vec![0.0; 8];
        ok(
            self.ctrl.get_real(&v.ctrl_torque, &mut torque),
            "controller torque",
        );
        ok(
            self.plant.set_real(&v.plant_torque, &torque),
            "plant torque",
        );
        let mut outputs = v.outputs[0].read(&mut self.plant);
        outputs.extend(v.outputs[1].read(&mut self.ctrl));
        if let (Some(s), Some(o)) = (&mut self.sensors, v.outputs.get(2)) {
            outputs.extend(o.read(s));
        }
        Sample {
            pose,
            torque,
            outputs,
        }
    }

    /// One communication step of `h`.
    pub fn step(&mut self, h: f64) -> Sample {
        let s = self.exchange();
        ok(self.plant.do_step(self.time, h, true), "plant fmi2DoStep");
        if let Some(sensors) = &mut self.sensors {
            ok(sensors.do_step(self.time, h, true), "sensors fmi2DoStep");
        }
        ok(
            self.ctrl.do_step(self.time, h, true),
            "controller fmi2DoStep",
        );
        self.time += h;
        s
    }

    /// Every instance: the plant, the controller, then the sensors.
    pub fn instances(&mut self) -> Vec<&mut InstanceCS> {
        let mut all = vec![&mut self.plant, &mut self.ctrl];
        all.extend(self.sensors.as_mut());
        all
    }

    /// Every instance's FMU state ([`ClosedLoop::instances`] order) and its
    /// serialized bytes, with the time they belong to.
    pub fn save(&mut self) -> SavedLoop {
        let time = self.time;
        let (states, bytes) = self
            .instances()
            .into_iter()
            .map(|i| {
                let st = i.get_fmu_state().expect("fmi2GetFMUstate");
                let b = i.serialize_fmu_state(&st).expect("fmi2SerializeFMUstate");
                (st, b)
            })
            .unzip();
        SavedLoop {
            states,
            bytes,
            time,
        }
    }

    /// Sets every instance to `saved`'s states (in place).
    pub fn restore(&mut self, saved: &SavedLoop) {
        for (i, st) in self.instances().into_iter().zip(&saved.states) {
            i.set_fmu_state(st).ok().expect("fmi2SetFMUstate");
        }
        self.time = saved.time;
    }

    /// Sets the plant (and the sensors) to `saved`'s states in place, and the
    /// controller to a fresh instance of `ctrl` named `name` into which
    /// `saved`'s serialized controller state is deserialized and set: the
    /// loop continues from `saved` with a controller that never ran.
    pub fn restore_with_fresh_controller(&mut self, ctrl: &Fmu, saved: &SavedLoop, name: &str) {
        let mut fresh = ctrl.instantiate(name);
        let state = fresh
            .deserialize_fmu_state(&saved.bytes[1])
            .expect("fmi2DeSerializeFMUstate");
        fresh
            .set_fmu_state(&state)
            .ok()
            .expect("set controller state");
        self.ctrl = fresh;
        for (k, i) in self.instances().into_iter().enumerate() {
            if k != 1 {
                i.set_fmu_state(&saved.states[k])
                    .ok()
                    .expect("fmi2SetFMUstate");
            }
        }
        self.time = saved.time;
    }

    /// Deserializes `saved`'s bytes into these instances (any state: a
    /// fresh instance too), checks that they serialize back to the same
    /// bytes, and sets them.
    pub fn restore_serialized(&mut self, saved: &SavedLoop) {
        for (i, b) in self.instances().into_iter().zip(&saved.bytes) {
            let st = i.deserialize_fmu_state(b).expect("fmi2DeSerializeFMUstate");
            assert_eq!(
                &i.serialize_fmu_state(&st).expect("fmi2SerializeFMUstate"),
                b,
                "serialize(deserialize(b)) != b"
            );
            i.set_fmu_state(&st).ok().expect("fmi2SetFMUstate");
        }
        self.time = saved.time;
    }

    /// `n` steps of `h`, recorded, plus the final exchange.
    pub fn run(&mut self, h: f64, n: usize) -> Vec<Sample> {
        let mut out: Vec<Sample> = (0..n).map(|_| self.step(h)).collect();
        out.push(self.exchange());
        out
    }
}

/// The FMU states of a loop's instances ([`ClosedLoop::save`]).
pub struct SavedLoop {
    pub states: Vec<fmi::fmi2::instance::FmuState>,
    pub bytes: Vec<Vec<u8>>,
    pub time: f64,
}

/// A whole closed loop from fresh instances.
pub fn closed_loop(
    plant: &Fmu,
    ctrl: &Fmu,
    plant_starts: &Starts,
    ctrl_starts: &Starts,
    h: f64,
    n: usize,
) -> Vec<Sample> {
    ClosedLoop::new(plant, ctrl, plant_starts, ctrl_starts, "loop").run(h, n)
}

/// Bitwise equality of two traces, every output of both FMUs at every
/// point (NaN-safe, -0.0 != 0.0).
pub fn same_bits(a: &[Sample], b: &[Sample]) -> bool {
    let bits = |s: &[Sample]| -> Vec<u64> {
        s.iter()
            .flat_map(|x| {
                x.pose
                    .iter()
                    .chain(x.torque.iter())
                    .map(|v| v.to_bits())
                    .chain(x.outputs.iter().copied())
            })
            .collect()
    };
    a.len() == b.len() && bits(a) == bits(b)
}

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
use fmi::traits::FmiImport;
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

/// Value references a closed loop needs.
#[derive(Clone, Debug)]
pub struct LoopVrs {
    pub plant_torque: Vec<u32>,
    pub plant_pose: Vec<u32>,
    pub plant_velocity: Vec<u32>,
    pub plant_tension: Vec<u32>,
    pub ctrl_pose: Vec<u32>,
    pub ctrl_velocity: Vec<u32>,
    pub ctrl_torque: Vec<u32>,
    pub ctrl_chi_hat: Vec<u32>,
    pub plant_winch_angle: Vec<u32>,
    pub plant_winch_speed: Vec<u32>,
    pub ctrl_winch_angle: Vec<u32>,
    pub ctrl_winch_speed: Vec<u32>,
    /// Every output of the plant, then of the controller, by type.
    pub outputs: [Outputs; 2],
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
    pub fn new(plant: &Fmu, ctrl: &Fmu) -> LoopVrs {
        LoopVrs {
            plant_torque: plant.array("torque", 8),
            plant_pose: plant.array("pose", 6),
            plant_velocity: plant.array("velocity", 6),
            plant_tension: plant.array("tension", 8),
            ctrl_pose: ctrl.array("pose", 6),
            ctrl_velocity: ctrl.array("velocity", 6),
            ctrl_torque: ctrl.array("torque", 8),
            ctrl_chi_hat: ctrl.array("chi_hat", 34),
            outputs: [Outputs::of(plant), Outputs::of(ctrl)],
            plant_winch_angle: plant.array("winch_angle", 8),
            plant_winch_speed: plant.array("winch_speed", 8),
            ctrl_winch_angle: ctrl.array("winch_angle", 8),
            ctrl_winch_speed: ctrl.array("winch_speed", 8),
        }
    }
}

/// Real parameter values to set before initialization: (vr, value).
pub type Starts = Vec<(u32, f64)>;

fn ok(r: Result<fmi::fmi2::Fmi2Res, fmi::fmi2::Fmi2Error>, what: &str) {
    if let Err(e) = r {
        panic!("{what}: {e:?}");
    }
}

/// Set up, set the parameters and initialize one instance (safe API).
pub fn initialize(inst: &mut InstanceCS, starts: &Starts, t0: f64) {
    initialize_with_integers(inst, starts, &[], t0);
}

/// [`initialize`] with Integer parameters too: (vr, value).
pub fn initialize_with_integers(
    inst: &mut InstanceCS,
    starts: &Starts,
    integers: &[(u32, i32)],
    t0: f64,
) {
    ok(inst.setup_experiment(None, t0, None), "fmi2SetupExperiment");
    ok(
        inst.enter_initialization_mode(),
        "fmi2EnterInitializationMode",
    );
    for &(vr, v) in starts {
        ok(inst.set_real(&[vr], &[v]), "fmi2SetReal (parameter)");
    }
    for &(vr, v) in integers {
        ok(inst.set_integer(&[vr], &[v]), "fmi2SetInteger (parameter)");
    }
    ok(
        inst.exit_initialization_mode(),
        "fmi2ExitInitializationMode",
    );
}

/// A plant and a controller instance coupled in a closed loop (Jacobi on the
/// states, Gauss-Seidel on the controller's feedthrough: the plant's pose and
/// velocity have no feedthrough, the controller's torques have).
pub struct ClosedLoop {
    pub plant: InstanceCS,
    pub ctrl: InstanceCS,
    pub vrs: LoopVrs,
    pub time: f64,
}

/// What one communication point of a closed loop records (bit patterns
/// compared): the exchanged pose and torque, and every output of both FMUs
/// read after the exchange (so that the feedthrough outputs are those of the
/// new inputs).
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    pub pose: Vec<f64>,
    pub torque: Vec<f64>,
    /// [`Outputs::read`] of the plant, then of the controller.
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
        let mut p = plant.instantiate(&format!("{name}_plant"));
        let mut c = ctrl.instantiate(&format!("{name}_controller"));
        initialize(&mut p, plant_starts, 0.0);
        initialize_with_integers(&mut c, ctrl_starts, ctrl_integers, 0.0);
        ClosedLoop {
            plant: p,
            ctrl: c,
            vrs: LoopVrs::new(plant, ctrl),
            time: 0.0,
        }
    }

    /// Exchange the values at the current time: plant state -> controller ->
    /// torques -> plant. Returns the sample.
    pub fn exchange(&mut self) -> Sample {
        let v = &self.vrs;
        let mut pose = vec![0.0; 6];
        let mut vel = vec![0.0; 6];
        ok(self.plant.get_real(&v.plant_pose, &mut pose), "plant pose");
        ok(
            self.plant.get_real(&v.plant_velocity, &mut vel),
            "plant velocity",
        );
        ok(self.ctrl.set_real(&v.ctrl_pose, &pose), "controller pose");
        ok(
            self.ctrl.set_real(&v.ctrl_velocity, &vel),
            "controller velocity",
        );
        // The winch encoders (the controller reads them with feedback = 1).
        for (from, to, what) in [
            (&v.plant_winch_angle, &v.ctrl_winch_angle, "winch angle"),
            (&v.plant_winch_speed, &v.ctrl_winch_speed, "winch speed"),
        ] {
            let mut q = vec![0.0; 8];
            ok(self.plant.get_real(from, &mut q), what);
            ok(self.ctrl.set_real(to, &q), what);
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
        ok(
            self.ctrl.do_step(self.time, h, true),
            "controller fmi2DoStep",
        );
        self.time += h;
        s
    }

    /// `n` steps of `h`, recorded, plus the final exchange.
    pub fn run(&mut self, h: f64, n: usize) -> Vec<Sample> {
        let mut out: Vec<Sample> = (0..n).map(|_| self.step(h)).collect();
        out.push(self.exchange());
        out
    }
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

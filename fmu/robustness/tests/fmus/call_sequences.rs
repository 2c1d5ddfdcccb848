//! Issue #6 call-sequence testing and issue #3 illegal-call table: random
//! sequences of raw FMI calls (through the importer's bindings of the real
//! shared libraries) with random arguments (NULL pointers, unknown value
//! references, zero-length arrays, wrong types, bad values, every state),
//! checked against a model of the FMI 2.0 co-simulation state machine
//! written from the standard (§4.2.4 state table and set rules; §2.1.3:
//! every fmi2Error leaves the instance in the error state, a value outside
//! its validity range is an fmi2Discard of fmi2SetXXX that keeps the state).
//!
//! `FMU_CALL_SEQUENCES` (default 1024 per FMU) and `FMU_CALL_SEQUENCE_LEN`
//! (default 30) set the number and the maximal length of the sequences.

use std::ffi::{c_char, CString};
use std::ptr;

use fmi::fmi2::binding::{self, fmi2FMUstate};
use fmu_robustness::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};

use crate::common::*;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum St {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

/// The model of one instance.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Model {
    st: St,
    time: f64,
    /// A finite but invalid parameter was set (ExitInitializationMode fails).
    bad_params: bool,
    /// An absurd input was set (the plant's DoStep discards).
    absurd_input: bool,
}

impl Model {
    fn new() -> Model {
        Model {
            st: St::Instantiated,
            time: 0.0,
            bad_params: false,
            absurd_input: false,
        }
    }
}

use St::*;

/// The standard's table: in which states a function may be called.
fn legal(f: F, st: St) -> bool {
    let getters = matches!(st, Init | StepComplete | StepFailed | Terminated | Error);
    let setters = matches!(st, Instantiated | Init | StepComplete);
    match f {
        F::DebugLogging | F::Reset | F::FmuState => true,
        F::Setup | F::Enter => st == Instantiated,
        F::Exit => st == Init,
        F::Terminate => matches!(st, StepComplete | StepFailed),
        F::Get | F::DirDeriv => getters,
        F::Set | F::SetInputDeriv => setters,
        F::GetOutputDeriv => matches!(st, StepComplete | StepFailed | Terminated | Error),
        F::DoStep => st == StepComplete,
        F::CancelStep => false, // stepInProgress is never entered
        F::Status => matches!(st, StepComplete | StepFailed | Terminated),
    }
}

/// The functions of the state table (all rows, some used by the model only
/// through `legal`).
#[allow(dead_code)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum F {
    DebugLogging,
    Setup,
    Enter,
    Exit,
    Terminate,
    Reset,
    Get,
    Set,
    FmuState,
    DirDeriv,
    SetInputDeriv,
    GetOutputDeriv,
    DoStep,
    CancelStep,
    Status,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Ty {
    Real,
    Integer,
    Boolean,
    String,
}

/// Which variables a get/set addresses.
#[derive(Clone, Copy, Debug)]
enum Sel {
    /// A variable of the call's type and this category (index into the pool).
    Cat(Cat, usize),
    /// A variable of another type.
    WrongType(usize),
    Unknown(u32),
    /// nvr = 0 with NULL arrays.
    Empty,
    NullVr,
    NullValue,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Cat {
    Input,
    Tunable,
    Fixed,
    Output,
    Calculated,
}

#[derive(Clone, Copy, Debug)]
enum Val {
    Start,
    Perturbed,
    NaN,
    Inf,
}

#[derive(Clone, Copy, Debug)]
enum Op {
    Setup(bool),
    Enter,
    Exit,
    Terminate,
    Reset,
    DebugLogging(u8),
    Get(Ty, Sel),
    Set(Ty, Sel, Val),
    BadParam,
    AbsurdInput,
    DoStep(u8, u8),
    GetState(usize),
    SetState(usize),
    FreeState(usize),
    SerDe(usize),
    CorruptDeser(u8),
    NullStateArg(u8),
    Status(u8, u8, bool),
    NotProvided(u8),
    NullComponent(u8),
}

fn op() -> impl Strategy<Value = Op> {
    let ty = prop_oneof![
        6 => Just(Ty::Real),
        2 => Just(Ty::Integer),
        2 => Just(Ty::Boolean),
        1 => Just(Ty::String)
    ];
    let cat = prop_oneof![
        Just(Cat::Input),
        Just(Cat::Tunable),
        Just(Cat::Fixed),
        Just(Cat::Output),
        Just(Cat::Calculated)
    ];
    let sel = prop_oneof![
        8 => (cat, any::<usize>()).prop_map(|(c, i)| Sel::Cat(c, i)),
        1 => any::<usize>().prop_map(Sel::WrongType),
        1 => prop_oneof![Just(100_000u32), Just(u32::MAX), 5000u32..6000].prop_map(Sel::Unknown),
        1 => Just(Sel::Empty),
        1 => Just(Sel::NullVr),
        1 => Just(Sel::NullValue),
    ];
    let val = prop_oneof![
        4 => Just(Val::Start),
        4 => Just(Val::Perturbed),
        1 => Just(Val::NaN),
        1 => Just(Val::Inf)
    ];
    prop_oneof![
        3 => any::<bool>().prop_map(Op::Setup),
        4 => Just(Op::Enter),
        4 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        3 => Just(Op::Reset),
        1 => (0u8..4).prop_map(Op::DebugLogging),
        8 => (ty.clone(), sel.clone()).prop_map(|(t, s)| Op::Get(t, s)),
        8 => (ty, sel, val).prop_map(|(t, s, v)| Op::Set(t, s, v)),
        1 => Just(Op::BadParam),
        1 => Just(Op::AbsurdInput),
        8 => (0u8..3, 0u8..6).prop_map(|(t, h)| Op::DoStep(t, h)),
        2 => (0usize..3).prop_map(Op::GetState),
        3 => (0usize..3).prop_map(Op::SetState),
        1 => (0usize..3).prop_map(Op::FreeState),
        1 => (0usize..3).prop_map(Op::SerDe),
        1 => (0u8..6).prop_map(Op::CorruptDeser),
        1 => (0u8..3).prop_map(Op::NullStateArg),
        2 => (0u8..5, 0u8..4, any::<bool>()).prop_map(|(f, k, n)| Op::Status(f, k, n)),
        1 => (0u8..4).prop_map(Op::NotProvided),
        1 => (0u8..6).prop_map(Op::NullComponent),
    ]
}

/// The variables of an FMU by type and category.
struct Pools {
    real: [Vec<VarDesc>; 5],
    integer: [Vec<VarDesc>; 5],
    boolean: [Vec<VarDesc>; 5],
    /// (vr, value): a finite value that initialization refuses.
    bad_param: (u32, f64),
    /// (vr, value): an input value that makes the step fail (plant only).
    absurd_input: Option<(u32, f64)>,
}

fn cat_of(v: &VarDesc) -> Option<Cat> {
    use fmi::fmi2::schema::Causality as C;
    Some(match v.causality {
        C::Input => Cat::Input,
        C::Output => Cat::Output,
        C::CalculatedParameter => Cat::Calculated,
        C::Parameter if v.is_tunable() => Cat::Tunable,
        C::Parameter => Cat::Fixed,
        _ => return None,
    })
}

fn cat_index(c: Cat) -> usize {
    c as usize
}

impl Pools {
    fn new(fmu: &Fmu) -> Pools {
        let (bad_name, bad_value, absurd) = match fmu.id.as_str() {
            PLANT => ("chi_p[10]", -1.0, Some(("wrench_disturbance[3]", 1e9))),
            SENSORS => ("winch_angle_noise[2]", -1.0, None),
            _ => ("t_max", -5.0, None),
        };
        let mut p = Pools {
            real: Default::default(),
            integer: Default::default(),
            boolean: Default::default(),
            bad_param: (fmu.vr(bad_name), bad_value),
            absurd_input: absurd.map(|(n, v)| (fmu.vr(n), v)),
        };
        for v in &fmu.vars {
            // The variables the bad-parameter / absurd-input ops use are not
            // in the pools: a later set of their start value would repair them.
            if v.name == bad_name || absurd.is_some_and(|(n, _)| n == v.name) {
                continue;
            }
            let Some(c) = cat_of(v) else { continue };
            let pool = match v.kind {
                Kind::Real => &mut p.real,
                Kind::Integer => &mut p.integer,
                Kind::Boolean => &mut p.boolean,
                Kind::String => continue,
            };
            pool[cat_index(c)].push(v.clone());
        }
        p
    }

    fn pool(&self, ty: Ty) -> Option<&[Vec<VarDesc>; 5]> {
        match ty {
            Ty::Real => Some(&self.real),
            Ty::Integer => Some(&self.integer),
            Ty::Boolean => Some(&self.boolean),
            Ty::String => None,
        }
    }

    /// A variable of a type other than `ty`.
    fn other_type(&self, ty: Ty, i: usize) -> Option<&VarDesc> {
        let all: Vec<&VarDesc> = [Ty::Real, Ty::Integer, Ty::Boolean]
            .into_iter()
            .filter(|t| *t != ty)
            .flat_map(|t| self.pool(t).unwrap().iter().flatten())
            .collect();
        (!all.is_empty()).then(|| all[i % all.len()])
    }
}

/// What a call must return.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Exp {
    Success,
    Warning,
    Discard,
    Error,
}

fn check_status(got: Status, exp: Exp, what: &str) -> Result<(), TestCaseError> {
    let ok = match exp {
        Exp::Success => got.is_success(),
        Exp::Warning => got == Status::Warning,
        Exp::Discard => got == Status::Discard,
        Exp::Error => got == Status::Error,
    };
    if ok {
        Ok(())
    } else {
        Err(TestCaseError::fail(format!(
            "{what}: expected {exp:?}, got {got:?}"
        )))
    }
}

/// One sequence on one instance.
struct Harness<'a> {
    fmu: &'a Fmu,
    pools: &'a Pools,
    inst: RawInstance<'a>,
    model: Model,
    slots: [Option<(fmi2FMUstate, Model)>; 3],
}

impl Drop for Harness<'_> {
    fn drop(&mut self) {
        for s in self.slots.iter_mut() {
            if let Some((mut p, _)) = s.take() {
                self.inst.free_state(&mut p);
            }
        }
    }
}

impl Harness<'_> {
    fn apply(&mut self, op: Op) -> Result<(), TestCaseError> {
        let m = self.model;
        let i = &self.inst;
        let b = i.b;
        let c = i.c;
        let what = format!("{op:?} in {:?}", m.st);
        // Check a status; an fmi2Error puts the model in the error state.
        macro_rules! expect {
            ($got:expr, $exp:expr) => {{
                let exp = $exp;
                check_status($got, exp, &what)?;
                if exp == Exp::Error {
                    self.model.st = Error;
                }
            }};
        }
        let err_unless = |f: F| {
            if legal(f, m.st) {
                Exp::Success
            } else {
                Exp::Error
            }
        };
        match op {
            Op::Setup(later) => {
                let t0 = if later { 0.5 } else { 0.0 };
                let e = err_unless(F::Setup);
                expect!(i.setup(t0), e);
                if e == Exp::Success {
                    self.model.time = t0;
                }
            }
            Op::Enter => {
                let e = err_unless(F::Enter);
                expect!(i.enter_init(), e);
                if e == Exp::Success {
                    self.model.st = Init;
                }
            }
            Op::Exit => {
                if !legal(F::Exit, m.st) {
                    expect!(i.exit_init(), Exp::Error);
                } else if m.bad_params {
                    expect!(i.exit_init(), Exp::Error);
                    self.model.st = Error;
                } else {
                    expect!(i.exit_init(), Exp::Success);
                    self.model.st = StepComplete;
                }
            }
            Op::Terminate => {
                let e = err_unless(F::Terminate);
                expect!(i.terminate(), e);
                if e == Exp::Success {
                    self.model.st = Terminated;
                }
            }
            Op::Reset => {
                expect!(i.reset(), Exp::Success);
                self.model = Model::new();
            }
            Op::DebugLogging(kind) => {
                let known = CString::new("logEvents").unwrap();
                let unknown = CString::new("noSuchCategory").unwrap();
                let (n, cats, exp): (usize, Vec<*const c_char>, Exp) = match kind {
                    0 => (0, vec![], Exp::Success),
                    1 => (1, vec![known.as_ptr()], Exp::Success),
                    2 => (1, vec![unknown.as_ptr()], Exp::Warning),
                    _ => (1, vec![], Exp::Error), // NULL array with n = 1
                };
                let p = if cats.is_empty() {
                    ptr::null()
                } else {
                    cats.as_ptr()
                };
                // SAFETY: `p` is NULL or points to `n` C strings.
                let s = unsafe { b.fmi2SetDebugLogging(c, 1, n, p) };
                expect!(Status::from_raw(s), exp);
            }
            Op::Get(ty, sel) => self.get(ty, sel, &what)?,
            Op::Set(ty, sel, val) => self.set(ty, sel, val, &what)?,
            Op::BadParam => {
                let (vr, v) = self.pools.bad_param;
                // Fixed parameter: settable before initialization only.
                let e = if matches!(m.st, Instantiated | Init) {
                    Exp::Success
                } else {
                    Exp::Error
                };
                expect!(i.set_reals(&[vr], &[v]), e);
                if e == Exp::Success {
                    self.model.bad_params = true;
                }
            }
            Op::AbsurdInput => {
                let Some((vr, v)) = self.pools.absurd_input else {
                    return Ok(());
                };
                let e = err_unless(F::Set);
                expect!(i.set_reals(&[vr], &[v]), e);
                if e == Exp::Success {
                    self.model.absurd_input = true;
                }
            }
            Op::DoStep(ts, hs) => {
                let t = match ts {
                    0 | 1 => m.time,
                    _ => m.time + 0.3,
                };
                let h = [1e-3, 1e-2, 0.0, -1e-3, f64::NAN, f64::INFINITY][hs as usize];
                let args_ok = ts < 2 && h.is_finite() && h > 0.0;
                let s = i.do_step(t, h);
                if !legal(F::DoStep, m.st) || !args_ok {
                    expect!(s, Exp::Error);
                } else if m.absurd_input {
                    expect!(s, Exp::Discard);
                    self.model.st = StepFailed;
                } else {
                    expect!(s, Exp::Success);
                    self.model.time = t + h;
                }
            }
            Op::GetState(k) => {
                let mut slot = self.slots[k].map_or(ptr::null_mut(), |(p, _)| p);
                // SAFETY: `slot` is NULL or a live state of this instance.
                let s = unsafe { b.fmi2GetFMUstate(c, &mut slot) };
                expect!(Status::from_raw(s), Exp::Success);
                if slot.is_null() {
                    return Err(TestCaseError::fail("fmi2GetFMUstate returned NULL"));
                }
                self.slots[k] = Some((slot, self.model));
            }
            Op::SetState(k) => match self.slots[k] {
                Some((p, saved)) => {
                    expect!(i.set_state(p), Exp::Success);
                    self.model = saved;
                }
                None => expect!(i.set_state(ptr::null_mut()), Exp::Error),
            },
            Op::FreeState(k) => {
                let mut p = self.slots[k].take().map_or(ptr::null_mut(), |(p, _)| p);
                expect!(i.free_state(&mut p), Exp::Success);
                if !p.is_null() {
                    return Err(TestCaseError::fail(
                        "fmi2FreeFMUstate left the pointer non-NULL",
                    ));
                }
            }
            Op::SerDe(k) => match self.slots[k] {
                Some((mut p, saved)) => {
                    let bytes = i
                        .serialize(p)
                        .map_err(|s| TestCaseError::fail(format!("{what}: serialize {s:?}")))?;
                    let (s, q) = i.deserialize(&bytes);
                    expect!(s, Exp::Success);
                    let again = i
                        .serialize(q)
                        .map_err(|s| TestCaseError::fail(format!("{what}: {s:?}")))?;
                    if again != bytes {
                        return Err(TestCaseError::fail("serialize(deserialize(b)) != b"));
                    }
                    expect!(i.free_state(&mut p), Exp::Success);
                    self.slots[k] = Some((q, saved));
                }
                None => {
                    let mut size = 0usize;
                    // SAFETY: NULL state, valid size pointer.
                    let s = unsafe { b.fmi2SerializedFMUstateSize(c, ptr::null_mut(), &mut size) };
                    expect!(Status::from_raw(s), Exp::Error);
                }
            },
            Op::CorruptDeser(kind) => {
                let (s, mut tmp) = i.get_state();
                expect!(s, Exp::Success);
                let mut bytes = i
                    .serialize(tmp)
                    .map_err(|s| TestCaseError::fail(format!("{s:?}")))?;
                expect!(i.free_state(&mut tmp), Exp::Success);
                let (s, mut q) = match kind {
                    0 => {
                        bytes.truncate(bytes.len() / 2);
                        i.deserialize(&bytes)
                    }
                    1 => {
                        bytes[0] ^= 0xff; // magic
                        i.deserialize(&bytes)
                    }
                    2 => {
                        bytes[17] ^= 0x01; // GUID
                        i.deserialize(&bytes)
                    }
                    3 => i.deserialize(&[]),
                    4 => {
                        bytes.push(0);
                        i.deserialize(&bytes)
                    }
                    _ => {
                        let mut st: fmi2FMUstate = ptr::null_mut();
                        // SAFETY: NULL buffer with a non-zero size: must be refused.
                        let s = unsafe { b.fmi2DeSerializeFMUstate(c, ptr::null(), 16, &mut st) };
                        (Status::from_raw(s), st)
                    }
                };
                if s != Status::Error {
                    i.free_state(&mut q);
                }
                expect!(s, Exp::Error);
            }
            Op::NullStateArg(kind) => {
                // SAFETY: NULL out pointers, to be refused.
                let s = unsafe {
                    match kind {
                        0 => b.fmi2GetFMUstate(c, ptr::null_mut()),
                        1 => b.fmi2FreeFMUstate(c, ptr::null_mut()),
                        _ => b.fmi2DeSerializeFMUstate(c, [0i8; 4].as_ptr(), 4, ptr::null_mut()),
                    }
                };
                expect!(Status::from_raw(s), Exp::Error);
            }
            Op::Status(f, kind, null) => {
                let kind_raw = kind as binding::fmi2StatusKind;
                let mut real = 0.0;
                let mut int = 0;
                let mut boolean = 0;
                let mut status: binding::fmi2Status = 0;
                let mut string: binding::fmi2String = ptr::null();
                // SAFETY: valid (or NULL) out pointers.
                let s = Status::from_raw(unsafe {
                    match f {
                        0 => b.fmi2GetStatus(
                            c,
                            kind_raw,
                            if null { ptr::null_mut() } else { &mut status },
                        ),
                        1 => b.fmi2GetRealStatus(
                            c,
                            kind_raw,
                            if null { ptr::null_mut() } else { &mut real },
                        ),
                        2 => b.fmi2GetIntegerStatus(
                            c,
                            kind_raw,
                            if null { ptr::null_mut() } else { &mut int },
                        ),
                        3 => b.fmi2GetBooleanStatus(
                            c,
                            kind_raw,
                            if null { ptr::null_mut() } else { &mut boolean },
                        ),
                        _ => b.fmi2GetStringStatus(
                            c,
                            kind_raw,
                            if null { ptr::null_mut() } else { &mut string },
                        ),
                    }
                });
                let exp = if !legal(F::Status, m.st) {
                    Exp::Error
                } else {
                    // fmi2LastSuccessfulTime (2) as a Real and fmi2Terminated
                    // (3) as a Boolean are provided; the other kinds (the
                    // asynchronous doStep's) are not: fmi2Discard.
                    match (f, kind) {
                        (1, 2) | (3, 3) => {
                            if null {
                                Exp::Error
                            } else {
                                Exp::Success
                            }
                        }
                        _ => Exp::Discard,
                    }
                };
                expect!(s, exp);
                if exp == Exp::Success && f == 3 && boolean != 0 {
                    return Err(TestCaseError::fail("fmi2Terminated is true"));
                }
            }
            Op::NotProvided(f) => {
                let vr = [0u32];
                let mut x = [0.0f64];
                let order = [1i32];
                // SAFETY: valid arrays of one element.
                let s = Status::from_raw(unsafe {
                    match f {
                        0 => b.fmi2GetDirectionalDerivative(
                            c,
                            vr.as_ptr(),
                            1,
                            vr.as_ptr(),
                            1,
                            x.as_ptr(),
                            x.as_mut_ptr(),
                        ),
                        1 => b.fmi2SetRealInputDerivatives(
                            c,
                            vr.as_ptr(),
                            1,
                            order.as_ptr(),
                            x.as_ptr(),
                        ),
                        2 => b.fmi2GetRealOutputDerivatives(
                            c,
                            vr.as_ptr(),
                            1,
                            order.as_ptr(),
                            x.as_mut_ptr(),
                        ),
                        _ => b.fmi2CancelStep(c),
                    }
                });
                // providesDirectionalDerivative, canInterpolateInputs = false,
                // maxOutputDerivativeOrder = 0, never stepInProgress.
                expect!(s, Exp::Error);
            }
            Op::NullComponent(f) => {
                let null = ptr::null_mut();
                let mut x = [0.0f64];
                let vr = [0u32];
                // SAFETY: a NULL component must be refused without a crash.
                let s = Status::from_raw(unsafe {
                    match f {
                        0 => b.fmi2DoStep(null, 0.0, 1e-3, 1),
                        1 => b.fmi2GetReal(null, vr.as_ptr(), 1, x.as_mut_ptr()),
                        2 => b.fmi2SetReal(null, vr.as_ptr(), 1, x.as_ptr()),
                        3 => b.fmi2EnterInitializationMode(null),
                        4 => b.fmi2Reset(null),
                        _ => b.fmi2SetupExperiment(null, 0, 0.0, 0.0, 0, 0.0),
                    }
                });
                // No instance: no state changes.
                check_status(s, Exp::Error, &what)?;
                // SAFETY: NULL is a no-op for fmi2FreeInstance.
                unsafe { b.fmi2FreeInstance(null) };
            }
        }
        Ok(())
    }

    /// The variable a selection designates for a call of type `ty`.
    fn pick(&self, ty: Ty, sel: Sel) -> Option<VarDesc> {
        match sel {
            Sel::Cat(cat, k) => {
                let pool = self.pools.pool(ty)?;
                let v = &pool[cat_index(cat)];
                (!v.is_empty()).then(|| v[k % v.len()].clone())
            }
            Sel::WrongType(k) => self.pools.other_type(ty, k).cloned(),
            _ => None,
        }
    }

    fn get(&mut self, ty: Ty, sel: Sel, what: &str) -> Result<(), TestCaseError> {
        let m = self.model;
        let (b, c) = (self.inst.b, self.inst.c);
        let var = self.pick(ty, sel);
        let (vr, n, null_vr, null_val) = match sel {
            Sel::Empty => (0, 0, true, true),
            Sel::NullVr => (self.fmu.vars[0].vr, 1, true, false),
            Sel::NullValue => (self.fmu.vars[0].vr, 1, false, true),
            Sel::Unknown(u) => (u, 1, false, false),
            _ => match &var {
                Some(v) => (v.vr, 1, false, false),
                None => return Ok(()), // no such variable in this FMU
            },
        };
        let exp = if !legal(F::Get, m.st) {
            Exp::Error
        } else if n == 0 {
            Exp::Success
        } else if null_vr
            || null_val
            || matches!(sel, Sel::Unknown(_) | Sel::WrongType(_))
            || ty == Ty::String
        {
            Exp::Error
        } else if m.st == Init && m.bad_params {
            // The provisional initialization behind the get refuses the parameter.
            Exp::Error
        } else {
            Exp::Success
        };
        let vrs = [vr];
        let vp = if null_vr { ptr::null() } else { vrs.as_ptr() };
        let mut real = [-7.0f64];
        let mut int = [-7i32];
        let mut string: [binding::fmi2String; 1] = [ptr::null()];
        // SAFETY: arrays of one element (or NULL, to be refused).
        let s = Status::from_raw(unsafe {
            match ty {
                Ty::Real => b.fmi2GetReal(
                    c,
                    vp,
                    n,
                    if null_val {
                        ptr::null_mut()
                    } else {
                        real.as_mut_ptr()
                    },
                ),
                Ty::Integer => b.fmi2GetInteger(
                    c,
                    vp,
                    n,
                    if null_val {
                        ptr::null_mut()
                    } else {
                        int.as_mut_ptr()
                    },
                ),
                Ty::Boolean => b.fmi2GetBoolean(
                    c,
                    vp,
                    n,
                    if null_val {
                        ptr::null_mut()
                    } else {
                        int.as_mut_ptr()
                    },
                ),
                Ty::String => b.fmi2GetString(
                    c,
                    vp,
                    n,
                    if null_val {
                        ptr::null_mut()
                    } else {
                        string.as_mut_ptr()
                    },
                ),
            }
        });
        check_status(s, exp, what)?;
        if exp == Exp::Error {
            self.model.st = Error;
        }
        if !real[0].is_finite() {
            return Err(TestCaseError::fail(format!(
                "{what}: fmi2GetReal wrote {}",
                real[0]
            )));
        }
        Ok(())
    }

    fn set(&mut self, ty: Ty, sel: Sel, val: Val, what: &str) -> Result<(), TestCaseError> {
        let m = self.model;
        let (b, c) = (self.inst.b, self.inst.c);
        let var = self.pick(ty, sel);
        let (vr, n, null_vr, null_val) = match sel {
            Sel::Empty => (0, 0, true, true),
            Sel::NullVr => (self.fmu.vars[0].vr, 1, true, false),
            Sel::NullValue => (self.fmu.vars[0].vr, 1, false, true),
            Sel::Unknown(u) => (u, 1, false, false),
            _ => match &var {
                Some(v) => (v.vr, 1, false, false),
                None => return Ok(()),
            },
        };
        let real = match (&var, val) {
            (_, Val::NaN) => f64::NAN,
            (_, Val::Inf) => f64::INFINITY,
            (Some(v), Val::Start) => v.real_start.unwrap_or(0.0),
            (Some(v), Val::Perturbed) => v.real_start.unwrap_or(0.0) * (1.0 + 1e-4),
            (None, _) => 1.0,
        };
        // The set rules of §4.2.4 on top of the state table.
        let settable = |v: &VarDesc| match m.st {
            Instantiated | Init => {
                matches!(cat_of(v), Some(Cat::Input | Cat::Tunable | Cat::Fixed))
            }
            StepComplete => matches!(cat_of(v), Some(Cat::Input | Cat::Tunable)),
            _ => false,
        };
        let exp = if !legal(F::Set, m.st) {
            Exp::Error
        } else if n == 0 {
            Exp::Success
        } else if null_vr || null_val || ty == Ty::String {
            Exp::Error
        } else {
            match (sel, &var) {
                // A non-finite Real is outside the validity range: fmi2Discard.
                (Sel::Cat(..), Some(v)) if settable(v) && ty == Ty::Real && !real.is_finite() => {
                    Exp::Discard
                }
                (Sel::Cat(..), Some(v)) if settable(v) => Exp::Success,
                _ => Exp::Error,
            }
        };
        let vrs = [vr];
        let vp = if null_vr { ptr::null() } else { vrs.as_ptr() };
        let reals = [real];
        // Booleans: true or false. Integers (enumeration-like parameters such
        // as the plant's `solver`): only their start value is known to be
        // valid, so both choices write it.
        let ints = [match var.as_ref().and_then(|v| v.int_start) {
            Some(start) if ty == Ty::Integer => start,
            _ => i32::from(!matches!(val, Val::Perturbed)),
        }];
        let name = CString::new("text").unwrap();
        let strings = [name.as_ptr()];
        // SAFETY: arrays of one element (or NULL, to be refused).
        let s = Status::from_raw(unsafe {
            match ty {
                Ty::Real => b.fmi2SetReal(
                    c,
                    vp,
                    n,
                    if null_val {
                        ptr::null()
                    } else {
                        reals.as_ptr()
                    },
                ),
                Ty::Integer => {
                    b.fmi2SetInteger(c, vp, n, if null_val { ptr::null() } else { ints.as_ptr() })
                }
                Ty::Boolean => {
                    b.fmi2SetBoolean(c, vp, n, if null_val { ptr::null() } else { ints.as_ptr() })
                }
                Ty::String => b.fmi2SetString(
                    c,
                    vp,
                    n,
                    if null_val {
                        ptr::null()
                    } else {
                        strings.as_ptr()
                    },
                ),
            }
        });
        check_status(s, exp, what)?;
        if exp == Exp::Error {
            self.model.st = Error;
        }
        Ok(())
    }
}

fn run_sequences(fmu: &Fmu) -> u32 {
    let cases = env_usize("FMU_CALL_SEQUENCES", 1024) as u32;
    let len = env_usize("FMU_CALL_SEQUENCE_LEN", 30);
    let b = fmu.binding();
    let pools = Pools::new(fmu);
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    });
    let calls = std::cell::Cell::new(0usize);
    let result = runner.run(&proptest::collection::vec(op(), 1..=len), |ops| {
        let mut h = Harness {
            fmu,
            pools: &pools,
            inst: RawInstance::with_logging(fmu, &b, false),
            model: Model::new(),
            slots: [None, None, None],
        };
        for (k, op) in ops.iter().enumerate() {
            h.apply(*op)
                .map_err(|e| TestCaseError::fail(format!("call {k} of {ops:?}: {e}")))?;
        }
        calls.set(calls.get() + ops.len());
        Ok(())
    });
    if let Err(e) = result {
        panic!("{}: {e}", fmu.id);
    }
    eprintln!(
        "{}: {cases} random call sequences (up to {len} calls, {calls} calls in total) matched the FMI 2.0 state-machine model",
        fmu.id,
        calls = calls.get()
    );
    cases
}

#[test]
fn random_call_sequences_plant() {
    run_sequences(&plant());
}

#[test]
fn random_call_sequences_controller() {
    run_sequences(&controller());
}

#[test]
fn random_call_sequences_sensors() {
    run_sequences(&sensors());
}

/// Issue #3: every illegal call, in every reachable state, returns
/// fmi2Error without a crash and leaves the instance in the error state
/// (FMI 2.0 §2.1.3); an FMU state saved before brings it back.
#[test]
fn illegal_calls_in_every_state_return_error() {
    let fmu = plant();
    let b = fmu.binding();
    let pools = Pools::new(&fmu);
    // How to reach each state from a fresh instance.
    let paths: [(St, &[Op]); 6] = [
        (Instantiated, &[]),
        (Init, &[Op::Enter]),
        (StepComplete, &[Op::Enter, Op::Exit]),
        (
            StepFailed,
            &[Op::Enter, Op::Exit, Op::AbsurdInput, Op::DoStep(0, 1)],
        ),
        (Terminated, &[Op::Enter, Op::Exit, Op::Terminate]),
        (Error, &[Op::BadParam, Op::Enter, Op::Exit]),
    ];
    let calls: [(F, Op); 17] = [
        (F::Setup, Op::Setup(false)),
        (F::Enter, Op::Enter),
        (F::Exit, Op::Exit),
        (F::Terminate, Op::Terminate),
        (F::Get, Op::Get(Ty::Real, Sel::Cat(Cat::Output, 0))),
        (F::Get, Op::Get(Ty::Integer, Sel::Cat(Cat::Output, 0))),
        (F::Get, Op::Get(Ty::Boolean, Sel::Cat(Cat::Output, 0))),
        (F::Get, Op::Get(Ty::String, Sel::Empty)),
        (
            F::Set,
            Op::Set(Ty::Real, Sel::Cat(Cat::Input, 0), Val::Start),
        ),
        (F::Set, Op::Set(Ty::Boolean, Sel::Empty, Val::Start)),
        (F::Set, Op::Set(Ty::String, Sel::Empty, Val::Start)),
        (F::DoStep, Op::DoStep(0, 0)),
        (F::CancelStep, Op::NotProvided(3)),
        (F::DirDeriv, Op::NotProvided(0)),
        (F::GetOutputDeriv, Op::NotProvided(2)),
        (F::Status, Op::Status(0, 0, false)),
        (F::Status, Op::Status(1, 2, false)),
    ];
    let mut tried = 0;
    for (state, path) in paths {
        for &(f, call) in &calls {
            if legal(f, state) {
                continue;
            }
            let mut h = Harness {
                fmu: &fmu,
                pools: &pools,
                inst: RawInstance::new(&fmu, &b),
                model: Model::new(),
                slots: [None, None, None],
            };
            for &op in path {
                h.apply(op).unwrap();
            }
            assert_eq!(h.model.st, state);
            h.apply(Op::GetState(0)).unwrap();
            h.apply(call).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(h.model.st, Error, "{call:?} in {state:?}");
            assert!(
                h.inst.logged("illegal call sequence") || matches!(call, Op::NotProvided(_)),
                "{call:?} in {state:?}: {:?}",
                h.inst.messages()
            );
            // In the error state the calls of its column work: the FMU state
            // saved before brings the instance back to `state`, where the
            // call is refused again (a get, legal in error, would not be).
            h.apply(Op::SerDe(0)).unwrap();
            h.apply(Op::SetState(0)).unwrap();
            assert_eq!(h.model.st, state);
            h.apply(call).unwrap_or_else(|e| panic!("again: {e}"));
            h.apply(Op::Reset).unwrap();
            tried += 1;
        }
    }
    eprintln!("illegal-call table: {tried} illegal (state, call) pairs returned fmi2Error");
    assert!(tried > 40);
}

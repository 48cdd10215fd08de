//! The 34 exported FMI 2.0 Co-Simulation functions. Each body runs inside `catch_unwind`, checks
//! its pointers, and turns every failure into a status plus a log line. No global mutable
//! state: everything lives in the instance behind the fmi2Component pointer.
//!
//! Safety (all functions): the caller follows the FMI 2.0 C contract: a component is a pointer
//! returned by fmi2Instantiate and not yet freed, arrays hold the stated number of elements and
//! strings are NUL-terminated. Null pointers are detected and reported.
#![allow(clippy::missing_safety_doc)]

use super::instance::{Call, Instance, SavedState};
use super::model::ModelEntry;
use super::types::*;
use crate::models;
use std::ffi::{CStr, c_char, c_int};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Runs `f` on the instance behind `c`, catching panics.
fn with_instance(c: Fmi2Component, f: impl FnOnce(&mut Instance) -> Fmi2Status) -> Fmi2Status {
    if c.is_null() {
        return Fmi2Status::Error;
    }
    // SAFETY: a non-null component is a pointer we returned from fmi2Instantiate.
    let inst = unsafe { &mut *(c as *mut Instance) };
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(s) => s,
        Err(_) => {
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.log(
                    Fmi2Status::Fatal,
                    super::instance::LOG_ERROR,
                    "internal error (panic) caught at the FMI boundary",
                )
            }));
            Fmi2Status::Fatal
        }
    }
}

/// Runs `f` after checking that `call` is allowed in the instance's state.
fn checked(
    c: Fmi2Component,
    call: Call,
    function: &str,
    f: impl FnOnce(&mut Instance) -> Fmi2Status,
) -> Fmi2Status {
    with_instance(c, |inst| match inst.check(call, function) {
        Ok(()) => f(inst),
        Err(s) => s,
    })
}

/// A slice from a C array, or None when the pointer is null with n > 0.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the caller passes an array of n elements (FMI contract).
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as above.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

unsafe fn string(p: Fmi2String) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: a NUL-terminated string from the host.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    guid: Fmi2String,
    _resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let result = catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null pointer to the host's callback struct; we copy it.
        let callbacks = unsafe { *functions };
        let name = unsafe { string(instance_name) }.unwrap_or_default();
        let log = |msg: &str| {
            if let Some(logger) = callbacks.logger {
                let (n, c, m) = (
                    std::ffi::CString::new(name.clone()).unwrap_or_default(),
                    std::ffi::CString::new(super::instance::LOG_ERROR).unwrap_or_default(),
                    std::ffi::CString::new(msg.replace('\0', " ")).unwrap_or_default(),
                );
                // SAFETY: host logger with a "%s" format and one string.
                unsafe {
                    logger(
                        callbacks.component_environment,
                        n.as_ptr(),
                        Fmi2Status::Error as c_int,
                        c.as_ptr(),
                        c"%s".as_ptr(),
                        m.as_ptr(),
                    )
                };
            }
        };
        if name.is_empty() {
            log("fmi2Instantiate: instanceName must be a non-empty string");
            return std::ptr::null_mut();
        }
        if fmu_type != FMI2_COSIMULATION {
            log("fmi2Instantiate: this FMU supports Co-Simulation only (fmi2CoSimulation)");
            return std::ptr::null_mut();
        }
        let guid = unsafe { string(guid) }.unwrap_or_default();
        let entry: Option<&'static ModelEntry> = models::find(&guid);
        let Some(entry) = entry else {
            log(&format!(
                "fmi2Instantiate: GUID {guid} does not match this FMU's modelDescription.xml"
            ));
            return std::ptr::null_mut();
        };
        let inst = Box::new(Instance::new(name, entry, callbacks, logging_on != 0));
        Box::into_raw(inst) as Fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: a pointer from fmi2Instantiate, freed once by the host.
        drop(unsafe { Box::from_raw(c as *mut Instance) });
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    with_instance(c, |inst| {
        let Some(cats) = (unsafe { slice(categories, n) }) else {
            return inst.error("fmi2SetDebugLogging: categories is NULL");
        };
        let names: Vec<String> = cats
            .iter()
            .map(|p| unsafe { string(*p) }.unwrap_or_default())
            .collect();
        inst.set_debug_logging(on != 0, &names)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tol_defined: Fmi2Boolean,
    _tol: Fmi2Real,
    start: Fmi2Real,
    stop_defined: Fmi2Boolean,
    stop: Fmi2Real,
) -> Fmi2Status {
    checked(c, Call::SetupExperiment, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(start, (stop_defined != 0).then_some(stop))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    checked(
        c,
        Call::EnterInitializationMode,
        "fmi2EnterInitializationMode",
        |inst| inst.enter_initialization(),
    )
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    checked(
        c,
        Call::ExitInitializationMode,
        "fmi2ExitInitializationMode",
        |inst| inst.exit_initialization(),
    )
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    checked(c, Call::Terminate, "fmi2Terminate", |inst| inst.terminate())
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, |inst| inst.reset())
}

macro_rules! getter {
    ($fname:ident, $t:ty, $method:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            n: usize,
            value: *mut $t,
        ) -> Fmi2Status {
            with_instance(c, |inst| {
                let (Some(vr), Some(out)) =
                    (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) })
                else {
                    return inst.error(concat!(stringify!($fname), ": NULL array"));
                };
                inst.$method(vr, out)
            })
        }
    };
}

getter!(fmi2GetReal, Fmi2Real, get_real);
getter!(fmi2GetInteger, Fmi2Integer, get_integer);
getter!(fmi2GetBoolean, Fmi2Boolean, get_boolean);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    with_instance(c, |inst| {
        let (Some(vr), Some(out)) = (unsafe { slice(vr, n) }, unsafe { slice_mut(value, n) })
        else {
            return inst.error("fmi2GetString: NULL array");
        };
        inst.get_string(vr, out)
    })
}

/// Answers a get or set for which the model has no variables: Ok for an empty list, else an
/// error naming the first value reference.
fn refuse(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    message: impl Fn(u32) -> String,
) -> Fmi2Status {
    with_instance(c, |inst| {
        if n == 0 {
            return Fmi2Status::Ok;
        }
        let first = unsafe { slice(vr, n) }
            .and_then(|v| v.first().copied())
            .unwrap_or(0);
        inst.error(&message(first))
    })
}

macro_rules! setter {
    ($fname:ident, $t:ty, $method:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            n: usize,
            value: *const $t,
        ) -> Fmi2Status {
            with_instance(c, |inst| {
                let (Some(vr), Some(v)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) })
                else {
                    return inst.error(concat!(stringify!($fname), ": NULL array"));
                };
                inst.$method(vr, v)
            })
        }
    };
}

setter!(fmi2SetReal, Fmi2Real, set_real);
setter!(fmi2SetInteger, Fmi2Integer, set_integer);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    _value: *const Fmi2Boolean,
) -> Fmi2Status {
    refuse(c, vr, n, |r| {
        format!("fmi2SetBoolean: value reference {r} is not a settable Boolean variable")
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    with_instance(c, |inst| {
        let (Some(vr), Some(v)) = (unsafe { slice(vr, n) }, unsafe { slice(value, n) }) else {
            return inst.error("fmi2SetString: NULL array");
        };
        let mut texts = Vec::with_capacity(n);
        for (&r, &p) in vr.iter().zip(v) {
            // SAFETY: each entry is NULL or a NUL-terminated string of the host.
            match unsafe { string(p) } {
                Some(t) => texts.push(t),
                None => {
                    return inst.error(&format!(
                        "fmi2SetString: the value for value reference {r} is NULL"
                    ));
                }
            }
        }
        inst.set_string(vr, &texts)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    with_instance(c, |inst| {
        if state.is_null() {
            return inst.error("fmi2GetFMUstate: FMUstate pointer is NULL");
        }
        if let Err(s) = inst.check(Call::GetFmuState, "fmi2GetFMUstate") {
            return s;
        }
        let saved = inst.save();
        // SAFETY: state points to the host's fmi2FMUstate slot.
        unsafe {
            if (*state).is_null() {
                *state = Box::into_raw(Box::new(saved)) as Fmi2FmuState;
            } else {
                *((*state) as *mut SavedState) = saved;
            }
        }
        Fmi2Status::Ok
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    with_instance(c, |inst| {
        if state.is_null() {
            return inst.error("fmi2SetFMUstate: FMUstate is NULL");
        }
        if let Err(s) = inst.check(Call::SetFmuState, "fmi2SetFMUstate") {
            return s;
        }
        // SAFETY: a state created by fmi2GetFMUstate or fmi2DeSerializeFMUstate.
        let saved = unsafe { &*(state as *const SavedState) }.clone();
        inst.restore(&saved)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_instance(c, |_inst| {
        if state.is_null() {
            return Fmi2Status::Ok;
        }
        // SAFETY: the host's slot holding a state we allocated (or NULL).
        unsafe {
            if !(*state).is_null() {
                drop(Box::from_raw((*state) as *mut SavedState));
                *state = std::ptr::null_mut();
            }
        }
        Fmi2Status::Ok
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    with_instance(c, |inst| {
        if state.is_null() || size.is_null() {
            return inst.error("fmi2SerializedFMUstateSize: NULL argument");
        }
        // SAFETY: our state; size is the host's out-parameter.
        unsafe { *size = (*(state as *const SavedState)).to_bytes().len() };
        Fmi2Status::Ok
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    with_instance(c, |inst| {
        if state.is_null() || bytes.is_null() {
            return inst.error("fmi2SerializeFMUstate: NULL argument");
        }
        // SAFETY: our state.
        let data = unsafe { &*(state as *const SavedState) }.to_bytes();
        if size < data.len() {
            return inst.error(&format!(
                "fmi2SerializeFMUstate: buffer of {size} bytes, {} needed",
                data.len()
            ));
        }
        // SAFETY: the host's buffer holds at least `size` bytes.
        unsafe {
            std::ptr::copy_nonoverlapping(data.as_ptr() as *const Fmi2Byte, bytes, data.len())
        };
        Fmi2Status::Ok
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_instance(c, |inst| {
        if bytes.is_null() || state.is_null() {
            return inst.error("fmi2DeSerializeFMUstate: NULL argument");
        }
        // SAFETY: the host's buffer of `size` bytes.
        let data = unsafe { std::slice::from_raw_parts(bytes as *const u8, size) };
        match SavedState::from_bytes(data) {
            Ok(saved) => {
                // SAFETY: the host's state slot.
                unsafe {
                    if !(*state).is_null() {
                        drop(Box::from_raw((*state) as *mut SavedState));
                    }
                    *state = Box::into_raw(Box::new(saved)) as Fmi2FmuState;
                }
                Fmi2Status::Ok
            }
            Err(e) => inst.error(&format!("fmi2DeSerializeFMUstate: {e}")),
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _unknown: *const Fmi2ValueReference,
    _n_unknown: usize,
    _known: *const Fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const Fmi2Real,
    _dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    with_instance(c, |inst| {
        inst.error(
            "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative = false)",
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    order: *const Fmi2Integer,
    value: *const Fmi2Real,
) -> Fmi2Status {
    with_instance(c, |inst| {
        let (Some(vr), Some(order), Some(v)) = (
            unsafe { slice(vr, n) },
            unsafe { slice(order, n) },
            unsafe { slice(value, n) },
        ) else {
            return inst.error("fmi2SetRealInputDerivatives: NULL array");
        };
        inst.set_input_derivatives(vr, order, v)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _n: usize,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Fmi2Status {
    with_instance(c, |inst| {
        inst.error("fmi2GetRealOutputDerivatives: not provided (maxOutputDerivativeOrder = 0)")
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    t: Fmi2Real,
    h: Fmi2Real,
    _no_prior: Fmi2Boolean,
) -> Fmi2Status {
    with_instance(c, |inst| inst.do_step(t, h))
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    with_instance(c, |inst| {
        inst.error("fmi2CancelStep: steps run synchronously; there is nothing to cancel")
    })
}

/// Writes one status value of the kind `expected` (named `what` in the error), after checking
/// the pointer and the kind.
fn status_out<T>(
    c: Fmi2Component,
    function: &str,
    kind: Fmi2StatusKind,
    expected: Fmi2StatusKind,
    what: &str,
    value: *mut T,
    read: impl FnOnce(&Instance) -> T,
) -> Fmi2Status {
    with_instance(c, |inst| {
        if value.is_null() {
            return inst.error(&format!("{function}: NULL value"));
        }
        if kind != expected {
            return inst.error(&format!("{function}: status kind {kind} is not {what}"));
        }
        // SAFETY: non-null pointer to the host's out-parameter.
        unsafe { *value = read(inst) };
        Fmi2Status::Ok
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut c_int,
) -> Fmi2Status {
    status_out(
        c,
        "fmi2GetStatus",
        kind,
        FMI2_DO_STEP_STATUS,
        "an fmi2Status",
        value,
        |inst| inst.last_step_status() as c_int,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    status_out(
        c,
        "fmi2GetRealStatus",
        kind,
        FMI2_LAST_SUCCESSFUL_TIME,
        "a Real status",
        value,
        |inst| inst.time,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    _value: *mut Fmi2Integer,
) -> Fmi2Status {
    with_instance(c, |inst| {
        inst.error(&format!(
            "fmi2GetIntegerStatus: status kind {kind} is not an Integer status"
        ))
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    // A failed step ends with fmi2Error, never Discard, so the simulation is never
    // "terminated by the FMU" in the Discard sense.
    status_out(
        c,
        "fmi2GetBooleanStatus",
        kind,
        FMI2_TERMINATED,
        "a Boolean status",
        value,
        |_| FMI2_FALSE,
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    with_instance(c, |inst| {
        let _ = FMI2_PENDING_STATUS;
        inst.error(&format!(
            "fmi2GetStringStatus: status kind {kind} is not available (no asynchronous steps)"
        ))
    })
}

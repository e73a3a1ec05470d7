//! The FMI 2.0 C ABI (co-simulation), written by hand after the standard's
//! `fmi2FunctionTypes.h`: the common and co-simulation functions (what an
//! FMI 2.0 co-simulation FMU must export). The same instances as FMI 3.0
//! (one library serves both model descriptions); FMI 2.0 has no time
//! variable, takes the start time in `fmi2SetupExperiment`, gives its
//! resources as a `file:` URI and its logger is printf-like.
//!
//! Types: `fmi2Component` and `fmi2FMUstate` are `void*`, `fmi2Boolean` is
//! a C `int`, `fmi2Status` and `fmi2Type` C `int` enums,
//! `fmi2ValueReference` `unsigned int`.
//!
//! Safety: every function's contract on its pointers is the FMI 2.0
//! standard's; `crate::ffi` checks null pointers and catches every panic.

#![allow(clippy::missing_safety_doc)]
#![allow(non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

use crate::ffi::{
    self, Log2, Logger, free_state, get_state, no_variable, set_state, slice, slice_mut, str_arg,
    unsupported, with_component,
};

/// `fmi2CallbackFunctions` (the importer's callbacks; only the logger is used).
#[repr(C)]
pub struct CallbackFunctions {
    /// `fmi2CallbackLogger`.
    pub logger: Option<Log2>,
    /// `fmi2CallbackAllocateMemory` (unused: Rust allocates).
    pub allocate_memory: *const c_void,
    /// `fmi2CallbackFreeMemory` (unused).
    pub free_memory: *const c_void,
    /// `fmi2StepFinished` (unused: steps are synchronous).
    pub step_finished: *const c_void,
    /// `fmi2ComponentEnvironment`.
    pub component_environment: *mut c_void,
}

/// `fmi2CoSimulation` of the `fmi2Type` enum.
const FMI2_CO_SIMULATION: c_int = 1;

/// `fmi2GetTypesPlatform`: "default".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: "2.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: *mut c_void,
    logging_on: c_int,
    _n_categories: usize,
    _categories: *const *const c_char,
) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(c, "fmi2SetDebugLogging", |comp| {
            comp.logging_on = logging_on != 0;
            Ok(())
        })
    }
}

/// `fmi2Instantiate`: a co-simulation instance of the scenario in the
/// FMU's resources (null, with the reason logged, if it cannot be made).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: *const c_char,
    fmu_type: c_int,
    fmu_guid: *const c_char,
    fmu_resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: c_int,
    logging_on: c_int,
) -> *mut c_void {
    ffi::guarded(std::ptr::null_mut(), || {
        let (log, env) = if functions.is_null() {
            (None, std::ptr::null_mut())
        } else {
            // SAFETY: FMI's contract: a valid callback structure; copied
            // here so the importer's may go away.
            let f = unsafe { &*functions };
            (f.logger, f.component_environment)
        };
        let logger = Logger::V2 { log, env };
        // SAFETY: FMI's contract: null or NUL-terminated strings.
        let (name, guid, res) = unsafe {
            (
                str_arg(instance_name),
                str_arg(fmu_guid),
                str_arg(fmu_resource_location),
            )
        };
        if fmu_type != FMI2_CO_SIMULATION {
            let name = ffi::cstring(name.unwrap_or("smact"));
            let msg = format!(
                "fmuType {fmu_type} is not supported: this FMU is for co-simulation only \
                 (fmi2CoSimulation = {FMI2_CO_SIMULATION}; no Model Exchange)"
            );
            return ffi::refuse(&name, logger, &msg);
        }
        ffi::instantiate(name, guid, res, logger, logging_on != 0)
    })
}

/// `fmi2FreeInstance`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: *mut c_void) {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe { ffi::free(c) }
}

/// `fmi2SetupExperiment`: records the start time.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: *mut c_void,
    _tolerance_defined: c_int,
    _tolerance: f64,
    start_time: f64,
    _stop_time_defined: c_int,
    _stop_time: f64,
) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(c, "fmi2SetupExperiment", |comp| {
            if !start_time.is_finite() {
                return Err(format!(
                    "startTime = {start_time} is invalid: must be finite"
                ));
            }
            comp.start_time_s = start_time;
            Ok(())
        })
    }
}

/// `fmi2EnterInitializationMode`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: *mut c_void) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(c, "fmi2EnterInitializationMode", |comp| {
            comp.inner.enter_initialization(comp.start_time_s)
        })
    }
}

/// `fmi2ExitInitializationMode`: applies the parameters and starts stepping.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: *mut c_void) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(c, "fmi2ExitInitializationMode", |comp| {
            comp.inner.exit_initialization()
        })
    }
}

/// `fmi2Terminate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: *mut c_void) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(c, "fmi2Terminate", |comp| {
            comp.inner.terminate();
            Ok(())
        })
    }
}

/// `fmi2Reset`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: *mut c_void) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(c, "fmi2Reset", |comp| {
            comp.inner.reset();
            comp.start_time_s = 0.0;
            Ok(())
        })
    }
}

/// `fmi2GetReal`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *mut f64,
) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(c, "fmi2GetReal", |comp| {
            ffi::get_values(comp, slice(vr, nvr)?, slice_mut(value, nvr)?)
        })
    }
}

/// `fmi2SetReal`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *const f64,
) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(c, "fmi2SetReal", |comp| {
            ffi::set_values(comp, slice(vr, nvr)?, slice(value, nvr)?)
        })
    }
}

/// Every variable of this FMU, as FMI 2.0 numbers them: Real, from value
/// reference 1 (0 is FMI 3.0's time, which FMI 2.0 does not list).
const EVERY: (&str, u32) = ("Real", 1);

no_variable!(fmi2GetInteger(_value: *mut c_int), "Integer", EVERY);
no_variable!(fmi2GetBoolean(_value: *mut c_int), "Boolean", EVERY);
no_variable!(fmi2GetString(_value: *mut *const c_char), "String", EVERY);
no_variable!(fmi2SetInteger(_value: *const c_int), "Integer", EVERY);
no_variable!(fmi2SetBoolean(_value: *const c_int), "Boolean", EVERY);
no_variable!(fmi2SetString(_value: *const *const c_char), "String", EVERY);

/// `fmi2GetFMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: *mut c_void, state: *mut *mut c_void) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe { get_state(c, state, "fmi2GetFMUstate") }
}

/// `fmi2SetFMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: *mut c_void, state: *mut c_void) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe { set_state(c, state, "fmi2SetFMUstate") }
}

/// `fmi2FreeFMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: *mut c_void, state: *mut *mut c_void) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe { free_state(c, state, "fmi2FreeFMUstate") }
}

const NO_SERIAL: &str = "FMU states cannot be serialised (canSerializeFMUstate = false); \
                         fmi2GetFMUstate and fmi2SetFMUstate keep them in memory";

unsupported!(fmi2SerializedFMUstateSize(_state: *mut c_void, _size: *mut usize), NO_SERIAL);
unsupported!(fmi2SerializeFMUstate(_state: *mut c_void, _bytes: *mut c_char, _size: usize), NO_SERIAL);
unsupported!(fmi2DeSerializeFMUstate(_bytes: *const c_char, _size: usize, _state: *mut *mut c_void),
    NO_SERIAL);
unsupported!(fmi2GetDirectionalDerivative(_u: *const c_uint, _nu: usize, _k: *const c_uint,
    _nk: usize, _dk: *const f64, _du: *mut f64),
    "this FMU provides no directional derivatives (providesDirectionalDerivative = false)");
unsupported!(fmi2SetRealInputDerivatives(_vr: *const c_uint, _nvr: usize, _order: *const c_int,
    _value: *const f64), "the inputs are held over each step (canInterpolateInputs = false)");
unsupported!(fmi2GetRealOutputDerivatives(_vr: *const c_uint, _nvr: usize, _order: *const c_int,
    _value: *mut f64), "this FMU provides no output derivatives (maxOutputDerivativeOrder = 0)");
unsupported!(
    fmi2CancelStep(),
    "steps are synchronous (canRunAsynchronuously = false): none to cancel"
);
unsupported!(fmi2GetStatus(_kind: c_int, _value: *mut c_int),
    "steps are synchronous: there is no pending status");
unsupported!(fmi2GetIntegerStatus(_kind: c_int, _value: *mut c_int),
    "there is no integer status");
unsupported!(fmi2GetStringStatus(_kind: c_int, _value: *mut *const c_char),
    "steps are synchronous: there is no pending status");

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` (2) is the instance's time.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: *mut c_void, kind: c_int, value: *mut f64) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(c, "fmi2GetRealStatus", |comp| {
            if kind != 2 || value.is_null() {
                return Err(format!(
                    "status kind {kind} is invalid: only fmi2LastSuccessfulTime (2) is a real status"
                ));
            }
            // SAFETY: checked non-null; FMI's contract: a valid pointer.
            *value = comp.inner.time_s();
            Ok(())
        })
    }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` (3) is always false (the FMU
/// never ends a simulation by itself).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: *mut c_void,
    kind: c_int,
    value: *mut c_int,
) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(c, "fmi2GetBooleanStatus", |_| {
            if kind != 3 || value.is_null() {
                return Err(format!(
                    "status kind {kind} is invalid: only fmi2Terminated (3) is a boolean status"
                ));
            }
            // SAFETY: checked non-null; FMI's contract: a valid pointer.
            *value = 0;
            Ok(())
        })
    }
}

/// `fmi2DoStep`: one communication step with the inputs held.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: *mut c_void,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: c_int,
) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(c, "fmi2DoStep", |comp| {
            let r = comp
                .inner
                .do_step(current_communication_point, communication_step_size);
            comp.log_warning();
            r
        })
    }
}

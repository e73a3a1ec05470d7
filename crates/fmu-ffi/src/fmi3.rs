//! The FMI 3.0 C ABI (co-simulation), written by hand after the standard's
//! `fmi3FunctionTypes.h`: every function the standard declares is exported
//! (importers such as FMPy look every one of them up), the co-simulation
//! ones work, the others (Model Exchange, Scheduled Execution, clocks,
//! event mode, other variable types, serialised states, derivatives) log
//! why they are not supported and return fmi3Error.
//!
//! Types: `fmi3Instance` and `fmi3FMUState` are `void*`, `fmi3Boolean` is C
//! `bool`, `fmi3Status` a C `int` enum, `fmi3ValueReference` `uint32_t`.
//!
//! Safety: every function's contract on its pointers is the FMI 3.0
//! standard's (an instance from `fmi3InstantiateCoSimulation` not yet
//! freed, arrays of the sizes given, one thread per instance at a time);
//! `crate::ffi` checks null pointers and catches every panic.

#![allow(clippy::missing_safety_doc)]
#![allow(non_snake_case)]

use std::ffi::{c_char, c_int, c_void};

use crate::ffi::{
    self, ERROR, Log3, Logger, free_state, get_state, no_variable, set_state, slice, slice_mut,
    str_arg, unsupported, with_component,
};

/// `fmi3GetVersion`: "3.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3SetDebugLogging`: debug messages on or off (errors are always logged).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: *mut c_void,
    logging_on: bool,
    _n_categories: usize,
    _categories: *const *const c_char,
) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(instance, "fmi3SetDebugLogging", |c| {
            c.logging_on = logging_on;
            Ok(())
        })
    }
}

/// `fmi3InstantiateModelExchange`: not supported (null, with a logged reason).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _instance_name: *const c_char,
    _instantiation_token: *const c_char,
    _resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    instance_environment: *mut c_void,
    log_message: Option<Log3>,
) -> *mut c_void {
    refuse(instance_environment, log_message, NO_ME)
}

fn refuse(env: *mut c_void, log: Option<Log3>, why: &str) -> *mut c_void {
    Logger::V3 { log, env }.log(c"", ERROR, "logStatusError", why);
    std::ptr::null_mut()
}

/// `fmi3InstantiateCoSimulation`: a new instance of the scenario in the
/// FMU's resources (null, with a logged reason, if it cannot be made).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: *const c_char,
    instantiation_token: *const c_char,
    resource_path: *const c_char,
    _visible: bool,
    logging_on: bool,
    event_mode_used: bool,
    _early_return_allowed: bool,
    _required_intermediate_variables: *const u32,
    _n_required_intermediate_variables: usize,
    instance_environment: *mut c_void,
    log_message: Option<Log3>,
    _intermediate_update: *const c_void,
) -> *mut c_void {
    ffi::guarded(std::ptr::null_mut(), || {
        if event_mode_used {
            return refuse(
                instance_environment,
                log_message,
                "eventModeUsed = true is invalid: this FMU has no event mode (hasEventMode = false)",
            );
        }
        // SAFETY: FMI's contract: null or NUL-terminated strings.
        let (name, token, res) = unsafe {
            (
                str_arg(instance_name),
                str_arg(instantiation_token),
                str_arg(resource_path),
            )
        };
        ffi::instantiate(
            name,
            token,
            res,
            Logger::V3 {
                log: log_message,
                env: instance_environment,
            },
            logging_on,
        )
    })
}

/// `fmi3InstantiateScheduledExecution`: not supported.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instance_name: *const c_char,
    _instantiation_token: *const c_char,
    _resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    instance_environment: *mut c_void,
    log_message: Option<Log3>,
    _clock_update: *const c_void,
    _lock_preemption: *const c_void,
    _unlock_preemption: *const c_void,
) -> *mut c_void {
    refuse(
        instance_environment,
        log_message,
        "this FMU is for co-simulation only (no Scheduled Execution)",
    )
}

/// `fmi3FreeInstance`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: *mut c_void) {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe { ffi::free(instance) }
}

/// `fmi3EnterInitializationMode`: records the start time (the stop time
/// and tolerance are not needed: the steps are exact for a held current).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: *mut c_void,
    _tolerance_defined: bool,
    _tolerance: f64,
    start_time: f64,
    _stop_time_defined: bool,
    _stop_time: f64,
) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(instance, "fmi3EnterInitializationMode", |c| {
            c.inner.enter_initialization(start_time)
        })
    }
}

/// `fmi3ExitInitializationMode`: applies the parameters (builds the
/// simulator, applies the load at t = 0) and enters step mode.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: *mut c_void) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(instance, "fmi3ExitInitializationMode", |c| {
            c.inner.exit_initialization()?;
            c.debug("initialised: step mode");
            Ok(())
        })
    }
}

/// `fmi3Terminate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: *mut c_void) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(instance, "fmi3Terminate", |c| {
            c.inner.terminate();
            Ok(())
        })
    }
}

/// `fmi3Reset`: back to just instantiated, every variable at its start value.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: *mut c_void) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(instance, "fmi3Reset", |c| {
            c.inner.reset();
            Ok(())
        })
    }
}

/// `fmi3GetFloat64`: time, inputs, parameters and outputs.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: *mut c_void,
    value_references: *const u32,
    n_value_references: usize,
    values: *mut f64,
    n_values: usize,
) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(instance, "fmi3GetFloat64", |c| {
            let vrs = slice(value_references, n_value_references)?;
            let out = slice_mut(values, n_values)?;
            ffi::get_values(c, vrs, out)
        })
    }
}

/// `fmi3SetFloat64`: inputs, and parameters before initialisation ends.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: *mut c_void,
    value_references: *const u32,
    n_value_references: usize,
    values: *const f64,
    n_values: usize,
) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(instance, "fmi3SetFloat64", |c| {
            let vrs = slice(value_references, n_value_references)?;
            let v = slice(values, n_values)?;
            ffi::set_values(c, vrs, v)
        })
    }
}

/// Every variable of this FMU, as FMI 3.0 numbers them: Float64, from
/// value reference 0 (the time).
const EVERY: (&str, u32) = ("Float64", 0);

/// The getter and setter of a scalar variable type this FMU has none of.
macro_rules! other_type {
    ($get:ident, $set:ident, $t:ty, $ty:literal) => {
        no_variable!($get(_values: *mut $t, _n_values: usize), $ty, EVERY);
        no_variable!($set(_values: *const $t, _n_values: usize), $ty, EVERY);
    };
}

other_type!(fmi3GetFloat32, fmi3SetFloat32, f32, "Float32");
other_type!(fmi3GetInt8, fmi3SetInt8, i8, "Int8");
other_type!(fmi3GetUInt8, fmi3SetUInt8, u8, "UInt8");
other_type!(fmi3GetInt16, fmi3SetInt16, i16, "Int16");
other_type!(fmi3GetUInt16, fmi3SetUInt16, u16, "UInt16");
other_type!(fmi3GetInt32, fmi3SetInt32, i32, "Int32");
other_type!(fmi3GetUInt32, fmi3SetUInt32, u32, "UInt32");
other_type!(fmi3GetInt64, fmi3SetInt64, i64, "Int64");
other_type!(fmi3GetUInt64, fmi3SetUInt64, u64, "UInt64");
other_type!(fmi3GetBoolean, fmi3SetBoolean, bool, "Boolean");
other_type!(fmi3GetString, fmi3SetString, *const c_char, "String");
no_variable!(fmi3GetBinary(_value_sizes: *mut usize, _values: *mut *const u8, _n_values: usize), "Binary", EVERY);
no_variable!(fmi3SetBinary(_value_sizes: *const usize, _values: *const *const u8, _n_values: usize), "Binary", EVERY);
no_variable!(fmi3GetClock(_values: *mut bool), "Clock", EVERY);
no_variable!(fmi3SetClock(_values: *const bool), "Clock", EVERY);

/// `fmi3GetFMUState`: saves the state into a new or the given FMU state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: *mut c_void,
    fmu_state: *mut *mut c_void,
) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe { get_state(instance, fmu_state, "fmi3GetFMUState") }
}

/// `fmi3SetFMUState`: restores a saved state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(instance: *mut c_void, fmu_state: *mut c_void) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe { set_state(instance, fmu_state, "fmi3SetFMUState") }
}

/// `fmi3FreeFMUState`: frees a saved state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: *mut c_void,
    fmu_state: *mut *mut c_void,
) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe { free_state(instance, fmu_state, "fmi3FreeFMUState") }
}

const NO_SERIAL: &str = "FMU states cannot be serialised (canSerializeFMUState = false); \
                         fmi3GetFMUState and fmi3SetFMUState keep them in memory";
const NO_ME: &str = "this FMU is for co-simulation only (no Model Exchange)";
const NO_SE: &str = "this FMU is for co-simulation only (no Scheduled Execution, no clocks)";
const NO_EVENTS: &str = "this FMU has no event mode (hasEventMode = false)";
const NO_DEPENDENCIES: &str =
    "no dependency information is provided (the outputs depend on every input and parameter)";
const NO_CONFIGURATION: &str = "this FMU has no structural parameters (no configuration mode)";
const NO_DER: &str = "this FMU provides no derivatives (providesDirectionalDerivatives and \
                      providesAdjointDerivatives are false)";

unsupported!(fmi3GetNumberOfVariableDependencies(_vr: u32, _n: *mut usize),
    NO_DEPENDENCIES);
unsupported!(fmi3GetVariableDependencies(_dependent: u32, _e1: *mut usize, _independents: *mut u32,
    _e2: *mut usize, _kinds: *mut c_int, _n: usize),
    NO_DEPENDENCIES);
unsupported!(fmi3SerializedFMUStateSize(_state: *mut c_void, _size: *mut usize), NO_SERIAL);
unsupported!(fmi3SerializeFMUState(_state: *mut c_void, _bytes: *mut u8, _size: usize), NO_SERIAL);
unsupported!(fmi3DeserializeFMUState(_bytes: *const u8, _size: usize, _state: *mut *mut c_void), NO_SERIAL);
unsupported!(fmi3GetDirectionalDerivative(_unknowns: *const u32, _nu: usize, _knowns: *const u32,
    _nk: usize, _seed: *const f64, _ns: usize, _sens: *mut f64, _nsens: usize), NO_DER);
unsupported!(fmi3GetAdjointDerivative(_unknowns: *const u32, _nu: usize, _knowns: *const u32,
    _nk: usize, _seed: *const f64, _ns: usize, _sens: *mut f64, _nsens: usize), NO_DER);
unsupported!(fmi3EnterConfigurationMode(), NO_CONFIGURATION);
unsupported!(fmi3ExitConfigurationMode(), NO_CONFIGURATION);
unsupported!(fmi3GetIntervalDecimal(_vrs: *const u32, _n: usize, _i: *mut f64, _q: *mut c_int), NO_SE);
unsupported!(fmi3GetIntervalFraction(_vrs: *const u32, _n: usize, _c: *mut u64, _r: *mut u64,
    _q: *mut c_int), NO_SE);
unsupported!(fmi3GetShiftDecimal(_vrs: *const u32, _n: usize, _s: *mut f64), NO_SE);
unsupported!(fmi3GetShiftFraction(_vrs: *const u32, _n: usize, _c: *mut u64, _r: *mut u64), NO_SE);
unsupported!(fmi3SetIntervalDecimal(_vrs: *const u32, _n: usize, _i: *const f64), NO_SE);
unsupported!(fmi3SetIntervalFraction(_vrs: *const u32, _n: usize, _c: *const u64, _r: *const u64), NO_SE);
unsupported!(fmi3SetShiftDecimal(_vrs: *const u32, _n: usize, _s: *const f64), NO_SE);
unsupported!(fmi3SetShiftFraction(_vrs: *const u32, _n: usize, _c: *const u64, _r: *const u64), NO_SE);
unsupported!(fmi3EvaluateDiscreteStates(), NO_EVENTS);
unsupported!(fmi3UpdateDiscreteStates(_a: *mut bool, _b: *mut bool, _c: *mut bool, _d: *mut bool,
    _e: *mut bool, _t: *mut f64), NO_EVENTS);
unsupported!(fmi3EnterEventMode(), NO_EVENTS);
unsupported!(fmi3EnterContinuousTimeMode(), NO_ME);
unsupported!(fmi3CompletedIntegratorStep(_no_set: bool, _enter: *mut bool, _term: *mut bool), NO_ME);
unsupported!(fmi3SetTime(_time: f64), NO_ME);
unsupported!(fmi3SetContinuousStates(_x: *const f64, _n: usize), NO_ME);
unsupported!(fmi3GetContinuousStateDerivatives(_d: *mut f64, _n: usize), NO_ME);
unsupported!(fmi3GetEventIndicators(_e: *mut f64, _n: usize), NO_ME);
unsupported!(fmi3GetContinuousStates(_x: *mut f64, _n: usize), NO_ME);
unsupported!(fmi3GetNominalsOfContinuousStates(_x: *mut f64, _n: usize), NO_ME);
unsupported!(fmi3GetNumberOfEventIndicators(_n: *mut usize), NO_ME);
unsupported!(fmi3GetNumberOfContinuousStates(_n: *mut usize), NO_ME);
unsupported!(fmi3GetOutputDerivatives(_vrs: *const u32, _n: usize, _orders: *const i32,
    _values: *mut f64, _nv: usize),
    "this FMU provides no output derivatives (maxOutputDerivativeOrder = 0)");
unsupported!(fmi3ActivateModelPartition(_clock: u32, _time: f64), NO_SE);

/// `fmi3EnterStepMode`: the instance is already in step mode after
/// initialisation (no event mode), so this does nothing.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: *mut c_void) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe { with_component(instance, "fmi3EnterStepMode", |_| Ok(())) }
}

/// `fmi3DoStep`: one communication step with the inputs held (internal
/// steps of the scenario's `step_s`, the last one shortened).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: *mut c_void,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: bool,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> c_int {
    // SAFETY: FMI's contract on the instance and the arrays (module docs).
    unsafe {
        with_component(instance, "fmi3DoStep", |c| {
            let r = c
                .inner
                .do_step(current_communication_point, communication_step_size);
            c.log_warning();
            // SAFETY: FMI's contract: valid pointers to write the flags into
            // (null ones are skipped).
            for p in [event_handling_needed, terminate_simulation, early_return] {
                if !p.is_null() {
                    *p = false;
                }
            }
            if !last_successful_time.is_null() {
                *last_successful_time = c.inner.time_s();
            }
            r
        })
    }
}

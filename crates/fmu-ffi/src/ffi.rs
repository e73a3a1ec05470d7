//! What the FMI 3.0 and FMI 2.0 C ABIs share: the component behind the
//! importer's opaque pointer (an [`Instance`] and the importer's logger),
//! the guard every entry point runs in (no panic crosses the FFI: it is
//! caught, logged and returned as fmiFatal), the saved FMU states, reading
//! the scenario from the FMU's resources.
//!
//! The unsafe code of the crate is here and in the two ABI modules, only
//! where a pointer from the importer is read or written; each block says why
//! it is sound.

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

use smact_fmu::instance::{Instance, Saved};

/// FMI status codes (the same numbers in FMI 2.0 and 3.0).
pub const OK: c_int = 0;
/// fmiWarning.
pub const WARNING: c_int = 1;
/// fmiError.
pub const ERROR: c_int = 3;
/// fmiFatal.
pub const FATAL: c_int = 4;

/// The FMI 3.0 log callback.
pub type Log3 = unsafe extern "C" fn(
    instance_environment: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
);

/// The FMI 2.0 logger callback (a printf-like variadic function).
pub type Log2 = unsafe extern "C" fn(
    component_environment: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
    ...
);

/// The importer's logger.
pub enum Logger {
    /// FMI 3.0.
    V3 {
        /// The callback (none: nothing is logged).
        log: Option<Log3>,
        /// The importer's pointer, handed back.
        env: *mut c_void,
    },
    /// FMI 2.0.
    V2 {
        /// The callback.
        log: Option<Log2>,
        /// The importer's pointer, handed back.
        env: *mut c_void,
    },
}

/// An FMU instance as the importer holds it.
pub struct Component {
    /// The instance.
    pub inner: Instance,
    /// Its name, for FMI 2.0's logger.
    pub name: CString,
    /// The importer's logger.
    pub logger: Logger,
    /// Whether debug logging is on (errors are always logged).
    pub logging_on: bool,
    /// FMI 2.0's start time, from `fmi2SetupExperiment`, s.
    pub start_time_s: f64,
}

/// A C string made from any text (interior NULs replaced).
pub fn cstring(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

impl Logger {
    /// Logs a message with a status through the importer's callback (if
    /// any); `name` is the instance name FMI 2.0's logger is given.
    pub fn log(&self, name: &CStr, status: c_int, category: &str, message: &str) {
        let cat = cstring(category);
        match *self {
            Logger::V3 { log: Some(f), env } => {
                let msg = cstring(message);
                // SAFETY: `f` is the importer's callback of the FMI 3.0 type
                // given at instantiation; the strings live until it returns.
                unsafe { f(env, status, cat.as_ptr(), msg.as_ptr()) }
            }
            Logger::V2 { log: Some(f), env } => {
                // FMI 2.0's message is a printf format: escape '%'.
                let msg = cstring(&message.replace('%', "%%"));
                // SAFETY: as above, the FMI 2.0 callback; no variadic
                // arguments are passed and the format has no conversions.
                unsafe { f(env, name.as_ptr(), status, cat.as_ptr(), msg.as_ptr()) }
            }
            _ => {}
        }
    }
}

impl Component {
    /// Logs a message with a status through the importer's callback.
    pub fn log(&self, status: c_int, category: &str, message: &str) {
        self.logger.log(&self.name, status, category, message);
    }

    /// Logs an error of `function` and returns fmiError.
    pub fn error(&self, function: &str, message: &str) -> c_int {
        self.log(ERROR, "logStatusError", &format!("{function}: {message}"));
        ERROR
    }

    /// Logs the instance's pending warning (a fiber beyond the model's
    /// temperature range) with status fmiWarning, category
    /// `logStatusWarning`; the call itself still returns fmiOK (the step
    /// is done, and its numbers are the model's).
    pub fn log_warning(&mut self) {
        if let Some(w) = self.inner.take_warning() {
            self.log(WARNING, "logStatusWarning", &w);
        }
    }

    /// Logs a debug message if logging is on.
    pub fn debug(&self, message: &str) {
        if self.logging_on {
            self.log(OK, "logEvents", message);
        }
    }
}

/// Runs `f` on the component behind `c`: a null pointer is fmiError, an
/// `Err` is logged and fmiError, a panic is logged and fmiFatal.
///
/// # Safety
/// `c` is null or a pointer returned by this library's instantiate and not
/// yet freed, used by one thread at a time (as FMI requires).
pub unsafe fn with_component(
    c: *mut c_void,
    function: &str,
    f: impl FnOnce(&mut Component) -> Result<(), String>,
) -> c_int {
    if c.is_null() {
        return ERROR;
    }
    // SAFETY: by the contract above, `c` is a live `Box<Component>` pointer
    // and no other reference to it exists during this call.
    let comp = unsafe { &mut *(c as *mut Component) };
    let result = catch_unwind(AssertUnwindSafe(|| f(comp)));
    match result {
        Ok(Ok(())) => OK,
        Ok(Err(msg)) => comp.error(function, &msg),
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown".into());
            comp.log(
                FATAL,
                "logStatusError",
                &format!("{function}: internal error (a bug of smact, please report): {what}"),
            );
            FATAL
        }
    }
}

/// Runs `f`, catching a panic (for entry points without a component).
pub fn guarded<T>(fallback: T, f: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(fallback)
}

/// Reads a C string argument (null: `None`).
///
/// # Safety
/// `p` is null or a NUL-terminated string valid for the call.
pub unsafe fn str_arg<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: by the contract above.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

/// Decodes `%XX` escapes of a URI path.
fn percent_decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        let hex = |c: u8| (c as char).to_digit(16);
        if b[i] == b'%'
            && i + 2 < b.len()
            && let (Some(h), Some(l)) = (hex(b[i + 1]), hex(b[i + 2]))
        {
            out.push((h * 16 + l) as u8);
            i += 3;
            continue;
        }
        out.push(b[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// The resources folder from FMI 2.0's `fmuResourceLocation` (a `file:`
/// URI) or FMI 3.0's `resourcePath` (a path; a URI is accepted as well).
pub fn resource_dir(location: &str) -> PathBuf {
    let Some(rest) = location.strip_prefix("file:") else {
        return PathBuf::from(location);
    };
    // file:///p, file://localhost/p, file:/p
    let path = if let Some(r) = rest.strip_prefix("//") {
        match r.find('/') {
            Some(i) => &r[i..],
            None => r,
        }
    } else {
        rest
    };
    let decoded = percent_decode(path);
    // file:///C:/x on Windows.
    let decoded = match decoded.as_bytes() {
        [b'/', _, b':', ..] => decoded[1..].to_string(),
        _ => decoded,
    };
    PathBuf::from(decoded)
}

/// Reads `scenario.toml` from the resources folder.
pub fn read_scenario(dir: &Path) -> Result<String, String> {
    let p = dir.join("scenario.toml");
    std::fs::read_to_string(&p).map_err(|e| {
        format!(
            "cannot read the FMU's scenario {}: {e} (an FMU written by `smact fmu` carries it in \
             resources/scenario.toml)",
            p.display()
        )
    })
}

/// Builds a component, or logs why not through `logger` and returns null.
pub fn instantiate(
    name: Option<&str>,
    token: Option<&str>,
    resources: Option<&str>,
    logger: Logger,
    logging_on: bool,
) -> *mut c_void {
    let name = cstring(name.unwrap_or("smact"));
    let made = guarded(
        Err("internal error while instantiating".to_string()),
        || {
            let dir = resources.ok_or_else(|| {
                "no resource location given: the FMU needs its resources/scenario.toml".to_string()
            })?;
            let text = read_scenario(&resource_dir(dir))?;
            Instance::new(&text, token)
        },
    );
    match made {
        Ok(inner) => {
            let comp = Component {
                inner,
                name,
                logger,
                logging_on,
                start_time_s: 0.0,
            };
            comp.debug("instantiated");
            Box::into_raw(Box::new(comp)) as *mut c_void
        }
        Err(msg) => refuse(&name, logger, &msg),
    }
}

/// No instance: logs why (`instantiate: {msg}`) and returns null.
pub fn refuse(name: &CStr, logger: Logger, msg: &str) -> *mut c_void {
    logger.log(
        name,
        ERROR,
        "logStatusError",
        &format!("instantiate: {msg}"),
    );
    std::ptr::null_mut()
}

/// Frees a component made by [`instantiate`].
///
/// # Safety
/// `c` is null or a pointer from [`instantiate`] not yet freed.
pub unsafe fn free(c: *mut c_void) {
    if !c.is_null() {
        // SAFETY: by the contract above, `c` came from `Box::into_raw`.
        guarded((), || drop(unsafe { Box::from_raw(c as *mut Component) }));
    }
}

/// Views `(ptr, n)` as a slice (empty for `n == 0`, whatever `ptr`).
///
/// # Safety
/// For `n > 0`, `ptr` points to `n` valid values.
pub unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(format!("a null array of {n} values"));
    }
    // SAFETY: by the contract above.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// Views `(ptr, n)` as a mutable slice.
///
/// # Safety
/// For `n > 0`, `ptr` points to `n` writable values not aliased elsewhere.
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(format!("a null array of {n} values"));
    }
    // SAFETY: by the contract above.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// Every variable is a scalar: as many values as value references.
fn scalars(n_value_references: usize, n_values: usize) -> Result<(), String> {
    if n_value_references != n_values {
        return Err(format!(
            "nValues = {n_values} is invalid: must equal nValueReferences = \
             {n_value_references} (every variable is a scalar)"
        ));
    }
    Ok(())
}

/// Gets Float64 values into `values`.
pub fn get_values(comp: &mut Component, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
    scalars(vrs.len(), values.len())?;
    comp.inner.get_many(vrs, values)
}

/// Sets Float64 values; stops at the first invalid one (the ones before it are set).
pub fn set_values(comp: &mut Component, vrs: &[u32], values: &[f64]) -> Result<(), String> {
    scalars(vrs.len(), values.len())?;
    for (vr, x) in vrs.iter().zip(values) {
        comp.inner.set(*vr, *x)?;
    }
    Ok(())
}

/// The refusal of a getter or setter of a variable type this FMU has none
/// of, FMI 2.0 and 3.0 alike: nothing for no value reference, else an error
/// naming the first one, the type `ty` asked for and the one there is,
/// `every` = (its name, the first value reference): FMI 2.0's `("Real", 1)`
/// (no time variable), FMI 3.0's `("Float64", 0)`.
pub fn no_such_type(
    comp: &Component,
    ty: &str,
    every: (&str, u32),
    vrs: &[u32],
) -> Result<(), String> {
    let (real, first) = every;
    match vrs.first() {
        None => Ok(()),
        Some(vr) => Err(format!(
            "value reference {vr} is not a variable of type {ty}: every variable of this FMU \
             is of type {real} (value references {first} to {})",
            comp.inner.model().variables.len() - 1
        )),
    }
}

/// Exports `$name(instance, value_references, n_value_references, $args)`:
/// a getter or setter of the variable type `$ty` this FMU has none of, for
/// FMI 2.0 and 3.0 alike ([`no_such_type`], with `$every` as there): the
/// error for any value reference, OK for none.
macro_rules! no_variable {
    ($name:ident ( $($arg:ident : $t:ty),* ), $ty:literal, $every:expr) => {
        #[doc = concat!("`", stringify!($name), "`: this FMU has no ", $ty, " variable.")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            instance: *mut ::std::ffi::c_void,
            value_references: *const u32,
            n_value_references: usize,
            $($arg: $t),*
        ) -> ::std::ffi::c_int {
            $(let _ = $arg;)*
            // SAFETY: FMI's contract on the instance and the arrays (module docs).
            unsafe {
                $crate::ffi::with_component(instance, stringify!($name), |c| {
                    let vrs = $crate::ffi::slice(value_references, n_value_references)?;
                    $crate::ffi::no_such_type(c, $ty, $every, vrs)
                })
            }
        }
    };
}
pub(crate) use no_variable;

/// Exports `$name(instance, $args)`: a function of FMI 2.0 or 3.0 this FMU
/// does not support. It returns fmiError (fmi2Error, fmi3Error: the same
/// [`ERROR`]) with the reason `$why` logged, through [`with_component`] as
/// every entry point (so a bad instance is refused as elsewhere).
macro_rules! unsupported {
    ($name:ident ( $($arg:ident : $ty:ty),* ), $why:expr) => {
        #[doc = concat!("`", stringify!($name), "`: not supported (fmiError, with the reason logged).")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            instance: *mut ::std::ffi::c_void,
            $($arg: $ty),*
        ) -> ::std::ffi::c_int {
            $(let _ = $arg;)*
            // SAFETY: FMI's contract on the instance and the arrays (module docs).
            unsafe {
                $crate::ffi::with_component(instance, stringify!($name), |_| {
                    Err($why.to_string())
                })
            }
        }
    };
}
pub(crate) use unsupported;

/// Saves the state into `*fmu_state` (a new one if null), as `function`.
///
/// # Safety
/// As [`with_component`]; `fmu_state` is null or valid, and a non-null
/// `*fmu_state` is a state this library made and did not free.
pub unsafe fn get_state(
    instance: *mut c_void,
    fmu_state: *mut *mut c_void,
    function: &str,
) -> c_int {
    // SAFETY: by the contract above.
    unsafe {
        with_component(instance, function, |c| {
            if fmu_state.is_null() {
                return Err("FMUState is a null pointer".into());
            }
            let saved = c.inner.save()?;
            // SAFETY: `fmu_state` is a valid pointer (checked non-null); a
            // non-null `*fmu_state` is a state this library made.
            let old = *fmu_state;
            if old.is_null() {
                *fmu_state = Box::into_raw(Box::new(saved)) as *mut c_void;
            } else {
                *(old as *mut Saved) = saved;
            }
            Ok(())
        })
    }
}

/// Restores the state from `fmu_state`, as `function`.
///
/// # Safety
/// As [`with_component`]; `fmu_state` is null or a state made by
/// [`get_state`] and not yet freed.
pub unsafe fn set_state(instance: *mut c_void, fmu_state: *mut c_void, function: &str) -> c_int {
    // SAFETY: by the contract above.
    unsafe {
        with_component(instance, function, |c| {
            if fmu_state.is_null() {
                return Err("FMUState is a null pointer".into());
            }
            // SAFETY: a state made by `get_state` and not yet freed.
            let saved = &*(fmu_state as *const Saved);
            c.inner.restore(saved)
        })
    }
}

/// Frees `*fmu_state` and nulls it, as `function`.
///
/// # Safety
/// As [`with_component`]; `fmu_state` is null or valid, and a non-null
/// `*fmu_state` is a state made by [`get_state`] and not yet freed.
pub unsafe fn free_state(
    instance: *mut c_void,
    fmu_state: *mut *mut c_void,
    function: &str,
) -> c_int {
    // SAFETY: by the contract above.
    unsafe {
        with_component(instance, function, |_| {
            if fmu_state.is_null() || (*fmu_state).is_null() {
                return Ok(());
            }
            // SAFETY: a state made by `get_state` (`Box::into_raw`), not yet freed.
            drop(Box::from_raw(*fmu_state as *mut Saved));
            *fmu_state = std::ptr::null_mut();
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi3::*;

    type Log = Vec<(c_int, String)>;

    unsafe extern "C" fn record(
        env: *mut c_void,
        status: c_int,
        _category: *const c_char,
        message: *const c_char,
    ) {
        // SAFETY: the tests pass a `*mut Log` as the environment and a C string.
        let (log, msg) = unsafe { (&mut *(env as *mut Log), CStr::from_ptr(message)) };
        log.push((status, msg.to_string_lossy().into_owned()));
    }

    /// A resources folder with the constant-force example's FMU scenario.
    fn resources(tag: &str) -> (PathBuf, CString) {
        let dir = std::env::temp_dir().join(format!("smact-fmu-test-{tag}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let text = smact_fmu::model::fmu_scenario_text(
            include_str!("../../../examples/constant-force-step.toml"),
            &[],
        )
        .unwrap();
        std::fs::write(dir.join("scenario.toml"), &text).unwrap();
        let token = cstring(&smact_fmu::model::token_of(&text));
        (dir, token)
    }

    fn instantiate3(dir: &Path, token: &CStr, log: &mut Log) -> *mut c_void {
        let res = cstring(&format!("{}/", dir.display()));
        // SAFETY: valid strings and callback; the log outlives the instance.
        unsafe {
            fmi3InstantiateCoSimulation(
                c"t".as_ptr(),
                token.as_ptr(),
                res.as_ptr(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                log as *mut Log as *mut c_void,
                Some(record),
                std::ptr::null(),
            )
        }
    }

    /// An instance of `resources(tag)` in step mode (initialised), with its
    /// resources folder and token.
    fn initialised(tag: &str, log: &mut Log) -> (PathBuf, CString, *mut c_void) {
        let (dir, token) = resources(tag);
        let c = instantiate3(&dir, &token, log);
        assert!(!c.is_null(), "{log:?}");
        // SAFETY: `c` is a live instance.
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
                OK
            );
            assert_eq!(fmi3ExitInitializationMode(c), OK);
        }
        (dir, token, c)
    }

    /// The C ABI end to end, from Rust: errors are statuses with a logged
    /// message, a panic is fmi3Fatal, a bad token or missing resources give
    /// no instance and say why.
    #[test]
    fn the_abi_returns_statuses_and_logs_why() {
        let mut log = Log::new();
        let (dir, token, c) = initialised("abi", &mut log);
        // SAFETY: `c` is a live instance; arrays of the sizes given.
        unsafe {
            let vr = [1u32];
            assert_eq!(fmi3SetFloat64(c, vr.as_ptr(), 1, [-2.0].as_ptr(), 1), ERROR);
            assert!(
                log.last().unwrap().1.contains("supply_current_a = -2"),
                "{log:?}"
            );
            assert_eq!(fmi3SetFloat64(c, vr.as_ptr(), 1, [6.0].as_ptr(), 1), OK);
            let (mut a, mut b, mut e, mut t) = (true, true, true, 0.0);
            assert_eq!(
                fmi3DoStep(c, 0.0, 0.01, true, &mut a, &mut b, &mut e, &mut t),
                OK
            );
            assert!(!a && !b && !e && (t - 0.01).abs() < 1e-12, "{t}");
            assert!(log.iter().all(|(s, _)| *s != WARNING), "6 A: {log:?}");
            let mut out = [0.0; 2];
            assert_eq!(
                fmi3GetFloat64(c, [0u32, 5].as_ptr(), 2, out.as_mut_ptr(), 2),
                OK
            );
            assert!((out[0] - 0.01).abs() < 1e-12 && out[1] > 25.0, "{out:?}");
            assert_eq!(
                fmi3GetFloat64(c, [99u32].as_ptr(), 1, out.as_mut_ptr(), 1),
                ERROR
            );
            assert!(log.last().unwrap().1.contains("value reference 99"));
            assert_eq!(
                fmi3GetInt32(c, [1u32].as_ptr(), 1, [0i32].as_mut_ptr(), 1),
                ERROR
            );
            assert_eq!(
                fmi3GetInt32(c, std::ptr::null(), 0, std::ptr::null_mut(), 0),
                OK
            );
            assert_eq!(fmi3SetTime(c, 1.0), ERROR);
            assert!(log.last().unwrap().1.contains("co-simulation only"));
            let n = log.len();
            let status = with_component(c, "test", |_| panic!("boom"));
            assert_eq!(status, FATAL);
            assert!(log.len() > n && log.last().unwrap().1.contains("boom"));
            // Still usable after the panic.
            assert_eq!(
                fmi3DoStep(c, 0.01, 0.01, true, &mut a, &mut b, &mut e, &mut t),
                OK
            );
            assert_eq!(fmi3Terminate(c), OK);
            fmi3FreeInstance(c);
            assert_eq!(
                fmi3DoStep(
                    std::ptr::null_mut(),
                    0.0,
                    0.01,
                    true,
                    &mut a,
                    &mut b,
                    &mut e,
                    &mut t
                ),
                ERROR
            );
        }
        let mut log = Log::new();
        let bad = instantiate3(&dir, c"{not-the-token}", &mut log);
        assert!(bad.is_null());
        assert!(log[0].1.contains("does not match"), "{log:?}");
        let mut log = Log::new();
        let none = instantiate3(Path::new("/nonexistent"), &token, &mut log);
        assert!(none.is_null());
        assert!(log[0].1.contains("scenario.toml"), "{log:?}");
        std::fs::remove_dir_all(dir).unwrap();
    }

    /// A step that heats a fiber past the model's 400 C is done (fmi3OK)
    /// and logged once as fmi3Warning; 60 A is 5 A a fiber, 550 C after
    /// 10 ms (25 + 2120*25/2*(1 - e^-0.02)).
    #[test]
    fn a_fiber_beyond_the_model_is_logged_as_a_warning_once() {
        let mut log = Log::new();
        let (dir, _, c) = initialised("hot", &mut log);
        // SAFETY: `c` is a live instance; arrays of the sizes given.
        unsafe {
            assert_eq!(
                fmi3SetFloat64(c, [1u32].as_ptr(), 1, [60.0].as_ptr(), 1),
                OK
            );
            let (mut a, mut b, mut e, mut t) = (true, true, true, 0.0);
            let n = log.len();
            assert_eq!(
                fmi3DoStep(c, 0.0, 0.01, true, &mut a, &mut b, &mut e, &mut t),
                OK
            );
            let new: Vec<_> = log[n..].to_vec();
            assert_eq!(new.len(), 1, "{new:?}");
            assert_eq!(new[0].0, WARNING);
            assert!(new[0].1.contains("above 400 C"), "{new:?}");
            assert_eq!(
                fmi3DoStep(c, 0.01, 0.01, true, &mut a, &mut b, &mut e, &mut t),
                OK
            );
            assert_eq!(log.len(), n + 1, "once: {log:?}");
            fmi3FreeInstance(c);
        }
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn resource_locations_become_paths() {
        assert_eq!(
            resource_dir("file:///tmp/a%20b/resources"),
            PathBuf::from("/tmp/a b/resources")
        );
        assert_eq!(
            resource_dir("file://localhost/tmp/r"),
            PathBuf::from("/tmp/r")
        );
        assert_eq!(resource_dir("file:/tmp/r"), PathBuf::from("/tmp/r"));
        assert_eq!(resource_dir("/tmp/r/"), PathBuf::from("/tmp/r/"));
        assert_eq!(resource_dir("file:///C:/x/r"), PathBuf::from("C:/x/r"));
    }
}

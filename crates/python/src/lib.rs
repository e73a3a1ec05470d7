//! # smact for Python: the binding
//!
//! The extension module `smact._smact` (pyo3, abi3 for CPython 3.9+), which
//! the pure-Python package `smact` (python/smact/) re-exports. It binds the
//! physics crates and the application layer; it re-implements no command
//! and no formula:
//!
//! * [`Material`], [`Fiber`], [`Actuator`]: thin handles on
//!   `smact_fiber::Material`, `FiberModel` and `ActuatorModel`, with numpy
//!   float64 arrays in and out (the loops over the array run here, in Rust,
//!   with the GIL released).
//! * [`Simulator`]: a scenario's simulator with its state, stepped by a
//!   Python controller through `Simulator::step_with_inputs` (the same
//!   function a scheduled run uses), or run whole.
//! * [`Batch`]: many simulators stepped in lockstep (`smact_sim::Batch`),
//!   one current and force per lane as numpy arrays, samples as arrays.
//! * [`study`]: any command's `Study` (`smact_app::study`) as a dict of the
//!   one JSON schema the CLI prints with `--format json`.
//!
//! Errors are `ValueError` with the CLI's message (`AppError::message`:
//! the field, the value and what is allowed), or `TypeError` in the same
//! form for an argument of the wrong type (see "arguments" below). Results
//! beyond the model raise `UserWarning`s with the CLI's warnings.
//!
//! Units are in every argument and key name; inside, the units of the
//! physics crates (mm, N, MPa, s, A, degC).

#![warn(missing_docs)]

use std::path::{Path, PathBuf};

use numpy::{
    AllowTypeChange, IntoPyArray, PyArrayDescrMethods, PyArrayDyn, PyArrayLikeDyn, PyUntypedArray,
    PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyOverflowError, PyTypeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple, PyType};

use smact::actuator::design::{Constraints, DesignProblem, DesignVariable, Requirement};
use smact::actuator::{ActuatorModel, ActuatorSpec, Drive, StrainModel};
use smact::fiber::{Branch, FiberModel};
use smact::sim::{Inputs, Sample, SimState, Sink};
use smact_app::AppError;
use smact_app::cmd::common;

/// An error of the application layer as a Python `ValueError` with the CLI's message.
fn err(e: impl Into<AppError>) -> PyErr {
    PyValueError::new_err(e.into().message())
}

type AppResult<T> = Result<T, AppError>;

/// `json.loads(text)`.
fn from_json<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}

/// A serde value as Python objects (through JSON: numbers stay numbers).
fn to_py<'py>(py: Python<'py>, v: &impl serde::Serialize) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(v).map_err(|e| PyValueError::new_err(e.to_string()))?;
    from_json(py, &text)
}

fn read_text(path: &Path) -> PyResult<String> {
    smact_app::error::read_text(path).map_err(err)
}

// ---------------------------------------------------------------- arguments
//
// pyo3 0.30 names an argument whose conversion failed only in a note of the
// exception (`while processing 'steps'`), which `str(e)` leaves out, and a
// negative count was an `OverflowError`, a bool a number, None in an array
// NaN. So every number, count and array a caller passes is taken as it is
// ([`Num`], [`Count`], [`Floats`]: their conversion cannot fail) and
// converted in the method under its own name, in the one message form:
// `TypeError` for a value of the wrong type (None, a bool, a str, a float
// where a count belongs), `ValueError` for one of the right type out of its
// range (docs/PYTHON.md, "Errors").

/// Why a caller's argument is refused, before its name is known.
struct Refusal {
    /// The value as the caller gave it (its `repr`, shortened).
    shown: String,
    /// What is allowed instead.
    allowed: String,
    /// A wrong type (`TypeError`), else a value out of range (`ValueError`).
    wrong_type: bool,
}

impl Refusal {
    fn wrong_type(ob: &Borrowed<'_, '_, PyAny>, allowed: &str) -> Self {
        let kind = if is_bool(ob) {
            "bool".to_string()
        } else {
            ob.get_type()
                .name()
                .map_or_else(|_| "?".into(), |n| n.to_string())
        };
        Refusal {
            shown: repr_short(ob),
            allowed: format!("{allowed}, not {kind}"),
            wrong_type: true,
        }
    }

    /// The exception, naming the argument `name`.
    fn error(self, name: &str) -> PyErr {
        let msg = format!("{name} = {} is invalid: {}", self.shown, self.allowed);
        if self.wrong_type {
            PyTypeError::new_err(msg)
        } else {
            PyValueError::new_err(msg)
        }
    }
}

/// The `repr` of a caller's value, at most 60 characters.
fn repr_short(ob: &Borrowed<'_, '_, PyAny>) -> String {
    let r = ob.repr().map_or_else(|_| "?".into(), |r| r.to_string());
    match r.char_indices().nth(60) {
        Some((cut, _)) => format!("{}...", &r[..cut]),
        None => r,
    }
}

/// `numpy.asarray`, imported once (not on every call of a stepping method).
static NUMPY_ASARRAY: PyOnceLock<Py<PyAny>> = PyOnceLock::new();

/// A Python bool or numpy bool (a number to Python, never one to smact).
fn is_bool(ob: &Borrowed<'_, '_, PyAny>) -> bool {
    // numpy's bool by identity, imported once (its `__name__` read per
    // element made a list of 1000 currents 2.5 times slower).
    static NUMPY_BOOL: PyOnceLock<Py<PyType>> = PyOnceLock::new();
    ob.is_instance_of::<PyBool>()
        || NUMPY_BOOL
            .import(ob.py(), "numpy", "bool_")
            .is_ok_and(|t| ob.get_type().is(t))
}

/// Whether a list or tuple (nested to any depth) holds a bool: numpy reads
/// `[True, 50.0]` as floats, so the bool must be seen before it does.
fn holds_bool(ob: &Borrowed<'_, '_, PyAny>) -> PyResult<bool> {
    if !(ob.is_instance_of::<PyList>() || ob.is_instance_of::<PyTuple>()) {
        return Ok(false);
    }
    for x in ob.try_iter()? {
        let x = x?;
        let x = x.as_borrowed();
        // The usual element, a float or an int (a bool is an int's subclass).
        if x.is_exact_instance_of::<PyFloat>() || x.is_exact_instance_of::<PyInt>() {
            continue;
        }
        if is_bool(&x) || holds_bool(&x)? {
            return Ok(true);
        }
    }
    Ok(false)
}

/// An integer written in decimal (`str` of a Python int) as messages show
/// numbers: in full up to nine digits, else in exponent form with at most
/// 17 significant digits (`1e400`, not its 401 digits).
fn show_digits(text: &str) -> String {
    let (sign, digits) = text.strip_prefix('-').map_or(("", text), |d| ("-", d));
    if digits.len() <= 9 || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return text.to_string();
    }
    let cut = digits.len().min(17);
    let mantissa: f64 = format!("{}.{}", &digits[..1], &digits[1..cut])
        .parse()
        .unwrap_or(f64::NAN);
    format!("{sign}{mantissa}e{}", digits.len() - 1)
}

/// A Python int as messages show it ([`show_digits`]).
fn show_int(ob: &Borrowed<'_, '_, PyAny>) -> String {
    ob.str()
        .map_or_else(|_| repr_short(ob), |s| show_digits(&s.to_string()))
}

/// A number argument as the caller gave it: a float, an int or a numpy
/// scalar (anything with `__float__`), not a bool, None or a str.
/// [`Num::get`] names it.
struct Num(Result<f64, Refusal>);

impl Num {
    /// The default 0 of an optional input.
    const ZERO: Num = Num(Ok(0.0));

    /// The number, or the refusal naming the argument `name`. Its range is
    /// the caller's check (a NaN passes here).
    fn get(self, name: &str) -> PyResult<f64> {
        self.0.map_err(|r| r.error(name))
    }

    fn of(ob: &Borrowed<'_, '_, PyAny>) -> Result<f64, Refusal> {
        if let Ok(f) = ob.cast_exact::<PyFloat>() {
            return Ok(f.value());
        }
        if is_bool(ob)
            || ob
                .cast::<PyUntypedArray>()
                .is_ok_and(|a| a.dtype().kind() == b'b')
        {
            // A bool, or a numpy array of them (np.array(True) was 1.0).
            return Err(Refusal::wrong_type(ob, "must be a number"));
        }
        match ob.extract::<f64>() {
            Ok(x) => Ok(x),
            // An int beyond the floats (10**400).
            Err(e) if e.is_instance_of::<PyOverflowError>(ob.py()) => Err(Refusal {
                shown: show_int(ob),
                allowed: "must be a number within +-1.8e308".into(),
                wrong_type: false,
            }),
            Err(_) => Err(Refusal::wrong_type(ob, "must be a number")),
        }
    }
}

impl<'a, 'py> FromPyObject<'a, 'py> for Num {
    type Error = PyErr;
    fn extract(ob: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        Ok(Num(Num::of(&ob)))
    }
}

/// The Python front's number rule ([`Num`]) for the pure-Python parts of
/// the package (`Bend`): `value` as a float, or the refusal naming `name`.
#[pyfunction]
fn _number(name: &str, value: Num) -> PyResult<f64> {
    value.get(name)
}

/// A count argument as the caller gave it: a Python or numpy int, not a
/// bool or a float. [`Count::get`] names it and holds it to its range.
enum Count {
    Int(i64),
    /// An int beyond 64 bits, as messages show it.
    Huge(String),
    Bad(Refusal),
}

impl Count {
    /// The count within `lo..=hi` (the CLI's count rule, `common::count`),
    /// or the refusal naming the argument `name`.
    fn get(self, name: &str, lo: usize, hi: usize) -> PyResult<usize> {
        let (n, shown) = self.parts(name)?;
        common::count_shown(name, n, shown, lo, hi).map_err(err)
    }

    /// The count as `(usize if it is one, as messages show it)`, for a rule
    /// of the library's own (`None`: negative or beyond 64 bits).
    fn parts(self, name: &str) -> PyResult<(Option<usize>, String)> {
        match self {
            Count::Int(n) => Ok((usize::try_from(n).ok(), show_digits(&n.to_string()))),
            Count::Huge(shown) => Ok((None, shown)),
            Count::Bad(r) => Err(r.error(name)),
        }
    }
}

impl<'a, 'py> FromPyObject<'a, 'py> for Count {
    type Error = PyErr;
    fn extract(ob: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        const WHOLE: &str = "must be a whole number (an int)";
        if is_bool(&ob) {
            return Ok(Count::Bad(Refusal::wrong_type(&ob, WHOLE)));
        }
        Ok(match ob.extract::<i64>() {
            Ok(n) => Count::Int(n),
            Err(e) if e.is_instance_of::<PyOverflowError>(ob.py()) => Count::Huge(show_int(&ob)),
            Err(_) => Count::Bad(Refusal::wrong_type(&ob, WHOLE)),
        })
    }
}

/// An array argument as the caller gave it: a number or anything
/// `numpy.asarray` makes an array of numbers of (a list, a tuple, an
/// ndarray of floats or ints), as float64; not None, bools, strs, or a
/// list with None in it (numpy reads None as NaN). [`Floats::get`] names it.
struct Floats<'py>(Result<PyArrayLikeDyn<'py, f64, AllowTypeChange>, Refusal>);

impl<'py> Floats<'py> {
    /// The array, or the refusal naming the argument `name`.
    fn get(self, name: &str) -> PyResult<PyArrayLikeDyn<'py, f64, AllowTypeChange>> {
        self.0.map_err(|r| r.error(name))
    }
}

impl<'a, 'py> FromPyObject<'a, 'py> for Floats<'py> {
    type Error = PyErr;
    fn extract(ob: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        const NUMBERS: &str = "must be a number or an array of numbers";
        // The common cases at once: a float64 array or a float.
        if ob.cast::<PyArrayDyn<f64>>().is_ok() || ob.cast_exact::<PyFloat>().is_ok() {
            return Ok(Floats(Ok(ob.extract()?)));
        }
        // An int by the number rule (10**400 raised a bare OverflowError).
        if ob.cast_exact::<PyInt>().is_ok() {
            return Ok(Floats(match Num::of(&ob) {
                Ok(_) => Ok(ob.extract()?),
                Err(r) => Err(r),
            }));
        }
        if ob.is_none() || is_bool(&ob) || holds_bool(&ob)? {
            return Ok(Floats(Err(Refusal::wrong_type(&ob, NUMBERS))));
        }
        let array = match ob.cast::<PyUntypedArray>() {
            Ok(a) => a.to_owned(),
            Err(_) => match NUMPY_ASARRAY
                .import(ob.py(), "numpy", "asarray")?
                .call1((ob,))
                .and_then(|a| Ok(a.cast_into::<PyUntypedArray>()?))
            {
                Ok(a) => a,
                // A ragged list, an object numpy cannot take.
                Err(_) => return Ok(Floats(Err(Refusal::wrong_type(&ob, NUMBERS)))),
            },
        };
        match array.dtype().kind() {
            b'f' | b'i' | b'u' => {}
            // A list of Python objects: every element a number (None was
            // read as NaN, a bool as 1).
            b'O' => {
                let flat = array.call_method0("ravel")?;
                for (i, x) in flat.try_iter()?.enumerate() {
                    let x = x?;
                    if let Err(r) = Num::of(&x.as_borrowed()) {
                        return Ok(Floats(Err(Refusal {
                            shown: repr_short(&ob),
                            allowed: format!("must be numbers; element {i} is {}", r.shown),
                            wrong_type: r.wrong_type,
                        })));
                    }
                }
            }
            kind => {
                let of = match kind {
                    b'b' => "bool".to_string(),
                    b'U' | b'S' => "str".to_string(),
                    b'c' => "complex".to_string(),
                    _ => array
                        .dtype()
                        .str()
                        .map_or_else(|_| "?".into(), |d| d.to_string()),
                };
                return Ok(Floats(Err(Refusal {
                    shown: repr_short(&ob),
                    allowed: format!("{NUMBERS}, not {of}"),
                    wrong_type: true,
                })));
            }
        }
        Ok(Floats(Ok(array.as_any().extract()?)))
    }
}

/// The warnings of a study as Python `UserWarning`s, `code: message` (so
/// that `warnings.filterwarnings(..., message="temperature-beyond-model")`
/// picks one), at the caller's line.
fn warn_all(py: Python<'_>, s: &smact_app::Study) -> PyResult<()> {
    let category = py.get_type::<PyUserWarning>();
    for w in &s.warnings {
        let text = std::ffi::CString::new(format!("{}: {}", w.code, w.message))
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        PyErr::warn(py, category.as_any(), &text, 1)?;
    }
    Ok(())
}

// ---------------------------------------------------------------- materials

/// An SMA wire material: phase temperatures, moduli, strain law, thermal
/// constants, diameter and fatigue table (docs/MODEL.md, docs/MODEL-wire.md).
#[pyclass(module = "smact", frozen, from_py_object)]
#[derive(Clone)]
pub struct Material {
    inner: smact::fiber::Material,
}

#[pymethods]
impl Material {
    /// A built-in material by name (see `smact.materials()`), e.g.
    /// "thesis-niti", "flexinol-lt", "flexinol-ht-250um".
    #[staticmethod]
    fn preset(name: &str) -> PyResult<Self> {
        let inner = smact::fiber::Material::preset(name).map_err(err)?;
        Ok(Material { inner })
    }

    /// A material from a TOML file (the keys of `to_dict()`; written by
    /// `smact material export` or `smact fiber fit`).
    #[staticmethod]
    fn from_toml(path: PathBuf) -> PyResult<Self> {
        let inner = common::load_material_file(&path).map_err(err)?;
        Ok(Material { inner })
    }

    /// Every field of the material (units in the keys), as a dict.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.inner)
    }

    /// The material as TOML text (loads back with `Material.from_toml`).
    fn to_toml(&self) -> String {
        self.inner.to_toml_string()
    }

    /// The same material drawn to another wire diameter, mm (resistance per
    /// metre and cooling scale with it, docs/MODEL-wire.md).
    fn with_diameter(&self, diameter_mm: Num) -> PyResult<Self> {
        let diameter_mm = diameter_mm.get("diameter_mm")?;
        common::positive("diameter_mm", diameter_mm).map_err(err)?;
        let inner = self.inner.with_diameter(diameter_mm);
        inner.validate().map_err(err)?;
        Ok(Material { inner })
    }

    /// Name of the material.
    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }

    /// Wire diameter, mm.
    #[getter]
    fn diameter_mm(&self) -> f64 {
        self.inner.diameter_mm
    }

    fn __repr__(&self) -> String {
        format!(
            "Material('{}', diameter_mm={})",
            self.inner.name, self.inner.diameter_mm
        )
    }
}

/// The names of the built-in materials.
#[pyfunction]
fn materials() -> Vec<&'static str> {
    smact::fiber::PRESET_NAMES.to_vec()
}

/// A material from a `Material`, a preset name or a TOML file name (as
/// `--material` takes it).
fn material_arg(m: &Bound<'_, PyAny>) -> PyResult<smact::fiber::Material> {
    if let Ok(m) = m.cast::<Material>() {
        return Ok(m.get().inner.clone());
    }
    let spec: String = m.extract().map_err(|_| {
        PyValueError::new_err("material: give a smact.Material, a preset name or a TOML file name")
    })?;
    common::load_material(&spec).map_err(err)
}

// -------------------------------------------------------------------- fiber

/// One SMA fiber of a material (thesis Chapter 3): heating, phase,
/// stress-strain.
#[pyclass(module = "smact", frozen)]
pub struct Fiber {
    material: smact::fiber::Material,
    model: FiberModel,
}

fn branch_arg(branch: &str) -> PyResult<Branch> {
    match branch {
        "heating" => Ok(Branch::Heating),
        "cooling" => Ok(Branch::Cooling),
        other => common::refused_as(
            "branch",
            format!("'{other}'"),
            "must be 'heating' or 'cooling'",
        )
        .map_err(err),
    }
}

#[pymethods]
impl Fiber {
    /// A fiber of `material` (a `Material`, a preset name or a TOML file).
    #[new]
    #[pyo3(signature = (material = None))]
    fn new(material: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let material = match material {
            Some(m) => material_arg(m)?,
            None => smact::fiber::Material::thesis_niti(),
        };
        let model = FiberModel::new(&material).map_err(err)?;
        Ok(Fiber { material, model })
    }

    /// The fiber's material.
    #[getter]
    fn material(&self) -> Material {
        Material {
            inner: self.material.clone(),
        }
    }

    /// Temperature under a constant current from `start_c` (default: the
    /// material's ambient), the exact solution of the thermal model
    /// (thesis Eq. 3.2) at every step, with no phase change (as `smact fiber
    /// heat`). Returns {"time_s", "temperature_c"}, arrays of `steps + 1`;
    /// warns (`UserWarning`) when the samples go above the model's 400 C.
    #[pyo3(signature = (current_a, dt_s, steps, start_c = None))]
    fn heat<'py>(
        &self,
        py: Python<'py>,
        current_a: Num,
        dt_s: Num,
        steps: Count,
        start_c: Option<Num>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let i = common::current("current_a", current_a.get("current_a")?).map_err(err)?;
        let dt = common::positive("dt_s", dt_s.get("dt_s")?).map_err(err)?;
        let start_c = match start_c {
            Some(t) => t.get("start_c")?,
            None => self.material.ambient_c,
        };
        let t0 = common::temperature("start_c", start_c).map_err(err)?;
        let steps = steps.get("steps", 1, smact_app::cmd::fiber::MAX_SAMPLES)?;
        // The sample times k * dt_s must be finite (1e308 s gave inf times).
        if !(dt * steps as f64).is_finite() {
            return Err(PyValueError::new_err(format!(
                "dt_s = {} is invalid: the run's length dt_s x steps ({steps} steps) must be a \
                 finite time",
                smact::fiber::range::show(dt)
            )));
        }
        let thermal = self.model.thermal;
        let (time, temp) = py.detach(|| {
            let mut time = Vec::with_capacity(steps + 1);
            let mut temp = Vec::with_capacity(steps + 1);
            let mut t = t0;
            time.push(0.0);
            temp.push(t);
            for k in 1..=steps {
                t = thermal.step(t, i, dt);
                time.push(k as f64 * dt);
                temp.push(t);
            }
            (time, temp)
        });
        // The model's temperature limit, as `smact fiber heat` warns of a
        // pulse's peak (the temperature moves monotonically, but take the
        // samples' largest: the one rule is `warn::temperature`).
        let peak = temp.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mut w = smact_app::Study::new("heat");
        smact_app::warn::temperature(
            &mut w,
            &format!(
                "Fiber.heat: {} A for {} s, peak",
                smact::fiber::range::show(i),
                smact::fiber::range::show(dt * steps as f64)
            ),
            peak,
        );
        let d = PyDict::new(py);
        d.set_item("time_s", time.into_pyarray(py))?;
        d.set_item("temperature_c", temp.into_pyarray(py))?;
        warn_all(py, &w)?;
        Ok(d)
    }

    /// Martensite fraction along a temperature path (degC, any number of
    /// points, with hysteresis and minor loops: thesis Fig. 3.4-3.6) under a
    /// constant stress, MPa. Starts on the major loop of the first move's
    /// direction (or at `start_rm`). Returns the fraction at each point, in
    /// the input's shape (the points taken in C order, row after row).
    #[pyo3(signature = (temperature_c, stress_mpa = Num::ZERO, start_rm = None))]
    fn phase<'py>(
        &self,
        py: Python<'py>,
        temperature_c: Floats<'py>,
        stress_mpa: Num,
        start_rm: Option<Num>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let temperature_c = temperature_c.get("temperature_c")?;
        let input = temperature_c.as_array();
        let shape = input.raw_dim();
        // In the input's logical (C) order, whatever its memory layout.
        let path: Vec<f64> = input.iter().copied().collect();
        for &t in &path {
            common::temperature("temperature_c", t).map_err(err)?;
        }
        let stress = common::stress("stress_mpa", stress_mpa.get("stress_mpa")?).map_err(err)?;
        let start_rm = match start_rm {
            Some(rm) => Some(common::fraction("start_rm", rm.get("start_rm")?).map_err(err)?),
            None => None,
        };
        let p = self.model.phase;
        let out = py.detach(|| {
            let mut out = Vec::with_capacity(path.len());
            let Some(&first) = path.first() else {
                return out;
            };
            let heating = path
                .iter()
                .find(|&&t| t != first)
                .is_none_or(|&t| t > first);
            let mut s = smact_app::cmd::fiber::phase_start(&p, first, heating, stress, start_rm);
            out.push(s.rm);
            for &t in &path[1..] {
                s = p.advance(&s, p.generalised_c(t, stress));
                out.push(s.rm);
            }
            out
        });
        // The input's shape (a path given as a 2-D array walks its rows in turn).
        let out = numpy::ndarray::ArrayD::from_shape_vec(shape, out)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        Ok(out.into_pyarray(py))
    }

    /// Stress, MPa, at each strain (fraction, not %) of a fiber held at a
    /// Martensite fraction `rm` (thesis Fig. 3.10; loading from the
    /// memorised length). Same shape as `strain`. Warns (`UserWarning`) of
    /// a stress beyond the material's one-cycle limit.
    fn stress_strain<'py>(
        &self,
        py: Python<'py>,
        strain: Floats<'py>,
        rm: Num,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let strain = strain.get("strain")?;
        let rm = common::fraction("rm", rm.get("rm")?).map_err(err)?;
        let e = strain.as_array();
        if let Some(&bad) = e.iter().find(|x| !x.is_finite() || x.abs() > 1.0) {
            return common::refused(
                "strain",
                bad,
                "must be a finite strain between -1 and 1 (a fraction, not %)",
            )
            .map_err(err);
        }
        let mech = self.model.mech;
        let out = e.map(|&x| mech.stress(x, rm));
        // A stress beyond the material's one-cycle limit, as `smact
        // simulate` and `actuator force-stroke` warn of one (the largest
        // tension; the model says nothing of a wire in compression).
        let largest = out
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(f64::NEG_INFINITY, f64::max);
        let (limit, why) = smact_app::warn::one_cycle_limit(self.material.fatigue.as_ref());
        let mut w = smact_app::Study::new("stress_strain");
        smact_app::warn::stress(&mut w, "Fiber.stress_strain, largest", largest, limit, why);
        let out = out.into_pyarray(py);
        warn_all(py, &w)?;
        Ok(out)
    }

    /// Strain (fraction) of a fiber at Martensite fraction `rm` under each
    /// stress, MPa (thesis Fig. 3.9). Same shape as `stress_mpa`.
    fn strain<'py>(
        &self,
        py: Python<'py>,
        stress_mpa: Floats<'py>,
        rm: Num,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let stress_mpa = stress_mpa.get("stress_mpa")?;
        let rm = common::fraction("rm", rm.get("rm")?).map_err(err)?;
        let s = stress_mpa.as_array();
        for &x in s.iter() {
            common::stress("stress_mpa", x).map_err(err)?;
        }
        let mech = self.model.mech;
        Ok(s.map(|&x| mech.strain(x, rm)).into_pyarray(py))
    }

    fn __repr__(&self) -> String {
        format!("Fiber({})", Material::__repr__(&self.material()))
    }
}

// ----------------------------------------------------------------- actuator

/// The woven tension actuator (thesis Chapter 4): force-stroke and design.
#[pyclass(module = "smact", frozen)]
pub struct Actuator {
    spec: ActuatorSpec,
    model: ActuatorModel,
    /// How the CLI names this actuator (`--preset NAME` or `FILE`).
    source: Vec<String>,
}

impl Actuator {
    fn from_spec(spec: ActuatorSpec, source: Vec<String>) -> PyResult<Self> {
        let model = ActuatorModel::new(&spec).map_err(err)?;
        Ok(Actuator {
            spec,
            model,
            source,
        })
    }
}

fn drive_of(
    rm: Option<f64>,
    temperature_c: Option<f64>,
    current_a: Option<f64>,
    branch: &str,
) -> PyResult<Drive> {
    let given = [rm.is_some(), temperature_c.is_some(), current_a.is_some()];
    if given.iter().filter(|&&g| g).count() > 1 {
        return Err(PyValueError::new_err(
            "give at most one of rm, temperature_c and current_a (none: Austenite, rm = 0)",
        ));
    }
    // The library's constructors hold the ranges (the CLI's flags' too).
    Ok(match (rm, temperature_c, current_a) {
        (Some(rm), _, _) => Drive::fraction("rm", rm).map_err(err)?,
        (_, Some(t), _) => {
            Drive::temperature("temperature_c", t, branch_arg(branch)?).map_err(err)?
        }
        (_, _, Some(i)) => {
            common::current("current_a", i).map_err(err)?;
            Drive::SupplyCurrent(i)
        }
        _ => Drive::AUSTENITE,
    })
}

#[pymethods]
impl Actuator {
    /// A built-in actuator by name (see `smact.actuators()`), e.g. "thesis-prototype".
    #[staticmethod]
    fn preset(name: &str) -> PyResult<Self> {
        let spec = ActuatorSpec::preset(name).map_err(err)?;
        Actuator::from_spec(spec, vec!["--preset".into(), name.into()])
    }

    /// An actuator from a TOML file (the format of `smact actuator info --format json`'s spec).
    #[staticmethod]
    fn from_toml(path: PathBuf) -> PyResult<Self> {
        let spec = smact_app::cmd::actuator::load_actuator_file(&path).map_err(err)?;
        Actuator::from_spec(spec, vec![path.display().to_string()])
    }

    /// Net pulling force, N, at each stroke, mm (same shape), in one state
    /// of the fibers: a Martensite fraction `rm` (0 to 1), a fiber
    /// temperature `temperature_c` (-273.15 to 2000 degC, on the `branch`
    /// "heating" or "cooling"), or the steady state of a supply current
    /// `current_a` (0 to 1000 A); none: Austenite (rm = 0).
    #[pyo3(signature = (stroke_mm, rm = None, temperature_c = None, current_a = None, branch = "heating"))]
    fn force<'py>(
        &self,
        py: Python<'py>,
        stroke_mm: Floats<'py>,
        rm: Option<Num>,
        temperature_c: Option<Num>,
        current_a: Option<Num>,
        branch: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let stroke_mm = stroke_mm.get("stroke_mm")?;
        let given = |v: Option<Num>, name: &str| v.map(|v| v.get(name)).transpose();
        let drive = drive_of(
            given(rm, "rm")?,
            given(temperature_c, "temperature_c")?,
            given(current_a, "current_a")?,
            branch,
        )?;
        let phase = self.model.phase(&drive).map_err(err)?;
        let x = stroke_mm.as_array();
        // The CLI's rule for a stroke (zero up to the stroke that stretches
        // the fibers by the model's largest strain).
        let most = smact_app::cmd::actuator::max_stroke_mm(&self.model);
        if let Some(&bad) = x.iter().find(|&&s| !(s >= 0.0 && s <= most)) {
            smact_app::cmd::actuator::stroke("stroke_mm", bad, &self.model).map_err(err)?;
        }
        let model = &self.model;
        let out = py.detach(|| x.map(|&s| model.force_at(s, &phase)));
        // A drive's fiber temperature beyond the model, as `smact actuator
        // force-stroke` warns of it.
        let mut w = smact_app::Study::new("force");
        smact_app::warn::phase_temperature(&mut w, &drive.label(), &phase);
        let out = out.into_pyarray(py);
        warn_all(py, &w)?;
        Ok(out)
    }

    /// The actuator's geometry, wiring, resistance, masses and heating
    /// figures: the study of `smact actuator info`, as a dict.
    fn info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let mut words = vec!["actuator".to_string(), "info".to_string()];
        words.extend(self.source.iter().cloned());
        run_study(py, words)
    }

    /// Every value of one design variable ("length", "diameter",
    /// "offset_angle", "notches", "disks") that gives `force_n` at
    /// `stroke_mm` in Austenite, the rest of the design as it is (thesis
    /// Section 4.3): a list of dicts (value, force_n, fiber_strain,
    /// stress_mpa, feasible, ...), in increasing order.
    fn solve<'py>(
        &self,
        py: Python<'py>,
        variable: &str,
        force_n: Num,
        stroke_mm: Num,
    ) -> PyResult<Bound<'py, PyList>> {
        let var = DesignVariable::parse(variable).map_err(err)?;
        let req = Requirement {
            force_n: force_n.get("force_n")?,
            stroke_mm: stroke_mm.get("stroke_mm")?,
            drive: Drive::AUSTENITE,
        };
        let p = DesignProblem::new(&self.spec, StrainModel::Exact, req, Constraints::default())
            .map_err(err)?;
        let sol = py.detach(|| p.solve(var, None)).map_err(err)?;
        let list = PyList::empty(py);
        for c in &sol.candidates {
            let d = PyDict::new(py);
            d.set_item("variable", var.key())?;
            d.set_item("value", c.value)?;
            d.set_item("force_n", c.force_n)?;
            d.set_item("fiber_strain", c.fiber_strain)?;
            d.set_item("stress_mpa", c.stress_mpa)?;
            d.set_item("rm", c.rm)?;
            d.set_item("feasible", c.feasible())?;
            d.set_item("params", to_py(py, &c.params)?)?;
            list.append(d)?;
        }
        Ok(list)
    }

    /// The reference for the binding's overhead (crates/python/bench): the
    /// same `force_at` over `n` strokes evenly from 0 to `max_stroke_mm`, in
    /// a plain Rust loop into a Rust vector, GIL released. Returns the sum.
    fn _force_rust_loop(
        &self,
        py: Python<'_>,
        n: Count,
        max_stroke_mm: Num,
        rm: Num,
    ) -> PyResult<f64> {
        let n = n.get("n", 0, MAX_BENCH_POINTS)?;
        let max_stroke_mm =
            common::finite("max_stroke_mm", max_stroke_mm.get("max_stroke_mm")?).map_err(err)?;
        let rm = common::fraction("rm", rm.get("rm")?).map_err(err)?;
        let phase = self.model.phase(&Drive::Fraction(rm)).map_err(err)?;
        let model = &self.model;
        Ok(py.detach(|| {
            let dx = max_stroke_mm / n.max(2).saturating_sub(1) as f64;
            let v: Vec<f64> = (0..n)
                .map(|k| model.force_at(k as f64 * dx, &phase))
                .collect();
            v.iter().sum()
        }))
    }

    /// Contracted length, mm.
    #[getter]
    fn length_mm(&self) -> f64 {
        self.model.geometry.length_mm
    }

    /// Resistance between the terminals at a Martensite fraction, ohm.
    #[pyo3(signature = (rm = Num::ZERO))]
    fn resistance_ohm(&self, rm: Num) -> PyResult<f64> {
        let rm = common::fraction("rm", rm.get("rm")?).map_err(err)?;
        Ok(self.model.resistance_at_ohm(rm))
    }

    fn __repr__(&self) -> String {
        format!("Actuator('{}')", self.spec.name)
    }
}

/// The names of the built-in actuators.
#[pyfunction]
fn actuators() -> Vec<&'static str> {
    smact::actuator::PRESET_NAMES.to_vec()
}

// ---------------------------------------------------------------- simulator

/// A saved state of a [`Simulator`] (opaque; give it back to `set_state`).
#[pyclass(module = "smact", frozen, from_py_object)]
#[derive(Clone, Copy)]
pub struct State {
    inner: SimState,
    /// The [`Simulator`] whose `state()` made it (`Simulator::id`).
    owner: u64,
}

/// Ids of the simulators built in this process, so that `set_state` takes
/// only a state of its own simulator (a pair's state put into a single
/// actuator's simulator stepped on in silence).
static NEXT_SIMULATOR_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// Most rows `Simulator.run` keeps (steps / output.every): some 25 numpy
/// float64 columns, 200 bytes a row, so 1e7 rows are about 2 GB (a run of
/// 1e10 steps kept every step asked for 2 TB and aborted the process).
const MAX_RUN_ROWS: u64 = 10_000_000;

/// Most strokes of the binding's benchmark loop (`Actuator._force_rust_loop`).
const MAX_BENCH_POINTS: usize = 100_000_000;

#[pymethods]
impl State {
    /// Time of the state, s.
    #[getter]
    fn time_s(&self) -> f64 {
        self.inner.time_s
    }
    fn __repr__(&self) -> String {
        format!("State(time_s={})", self.inner.time_s)
    }
}

/// Columns of a run, one vector per quantity.
#[derive(Default)]
struct Columns {
    every: u64,
    time_s: Vec<f64>,
    velocity_mm_s: Vec<f64>,
    work_j: Vec<f64>,
    per: [PerActuator; 2],
    count: usize,
}

#[derive(Default)]
struct PerActuator {
    cols: [Vec<f64>; ACTUATOR_COLUMNS.len()],
}

/// The per-actuator quantities of a sample, in the order of the outputs:
/// the simulator's one list of each key beside the field it reads.
const ACTUATOR_COLUMNS: [smact::sim::ActuatorField; 12] = smact::sim::ActuatorSample::FIELDS;

/// The keys of [`ACTUATOR_COLUMNS`].
fn actuator_keys() -> impl Iterator<Item = &'static str> {
    ACTUATOR_COLUMNS.iter().map(|(k, _)| *k)
}

/// The values of [`ACTUATOR_COLUMNS`] of one actuator's sample, in order.
fn actuator_values(a: &smact::sim::ActuatorSample) -> impl Iterator<Item = f64> + '_ {
    ACTUATOR_COLUMNS.iter().map(move |(_, get)| get(a))
}

impl Sink for Columns {
    fn wants(&self, step: u64, total: u64) -> bool {
        smact::sim::Recorder::keeps(step, total, self.every)
    }
    fn record(&mut self, s: &Sample) {
        self.count = s.count;
        self.time_s.push(s.time_s);
        self.velocity_mm_s.push(s.velocity_mm_s);
        self.work_j.push(s.work_j);
        for (i, a) in s.actuators().iter().enumerate() {
            for (col, v) in self.per[i].cols.iter_mut().zip(actuator_values(a)) {
                col.push(v);
            }
        }
    }
}

/// Names of a pair's two actuators in the outputs.
const ROLE: [&str; 2] = ["", "bias_"];

/// A scenario's simulator (thesis Section 4.4: actuators in time, against a
/// load or as an antagonistic pair) and its current state. `run()` runs the
/// scenario's own input; `step(current_a)` advances one step with a current
/// given by the caller (a Python controller in the loop).
#[pyclass(module = "smact")]
pub struct Simulator {
    scenario: smact::sim::Scenario,
    sim: smact::sim::Simulator,
    state: SimState,
    /// The sample's keys as Python strings, in `sample_dict`'s order.
    keys: Vec<Py<pyo3::types::PyString>>,
    /// This simulator's id (the owner of the states it saves).
    id: u64,
    /// Whether a step took a fiber beyond the model's temperature and was
    /// warned of (once per simulator until `reset()`, as the FMU warns).
    hot_warned: bool,
}

impl Simulator {
    fn build(
        text: &str,
        origin: &str,
        base_dir: &Path,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let sets = override_list(overrides)?;
        let (scenario, sim) =
            smact_app::cmd::simulate::scenario_from_text(text, origin, base_dir, &sets)
                .map_err(err)?;
        let state = sim.initial_state().map_err(err)?;
        let keys = intern(&sample_names(sim.actuator_count()));
        Ok(Simulator {
            scenario,
            sim,
            state,
            keys,
            id: NEXT_SIMULATOR_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
            hot_warned: false,
        })
    }

    /// After a step or communication step: a fiber beyond the model's
    /// temperature ([`smact::sim::Simulator::fiber_beyond_model_c`], the
    /// FMU's rule, worded by `smact_app::warn::temperature` as `run()`'s
    /// warning) is warned of once, until `reset()`.
    /// `s` is the stepped state, not yet kept: if the warning raises (a
    /// filter turned it into an error), the caller keeps the old state and
    /// the warning stays armed.
    fn warn_if_hot(&mut self, py: Python<'_>, s: &smact::sim::SimState) -> PyResult<()> {
        if self.hot_warned {
            return Ok(());
        }
        let Some(hottest) = self.sim.fiber_beyond_model_c(s) else {
            return Ok(());
        };
        warn_hot(py, "Simulator", s.time_s, hottest, None)?;
        self.hot_warned = true;
        Ok(())
    }

    /// The sample now as a dict of floats (keys interned once per process:
    /// this is the per-step cost of a Python controller's loop).
    fn sample_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = self.sim.sample(&self.state);
        let d = PyDict::new(py);
        let mut keys = self.keys.iter();
        let mut set = Ok(());
        sample_values(&s, |v| {
            if let (Ok(()), Some(k)) = (&set, keys.next()) {
                set = d.set_item(k.bind(py), v);
            }
        });
        set.map(|()| d)
    }
}

/// The warning of a stepped simulator (or a batch's lane) whose fiber is
/// beyond the model's temperature.
fn warn_hot(
    py: Python<'_>,
    who: &str,
    time_s: f64,
    hottest_c: f64,
    lane: Option<usize>,
) -> PyResult<()> {
    let lane = lane.map_or_else(String::new, |i| format!(" lane {i}"));
    let mut w = smact_app::Study::new("step");
    smact_app::warn::temperature(
        &mut w,
        &format!(
            "{who}{lane} at t = {} s, hottest fiber (warned once until reset())",
            smact::fiber::range::show(time_s)
        ),
        hottest_c,
    );
    warn_all(py, &w)
}

/// The `--set`-style overrides of a dict, as (key, TOML value) pairs.
fn override_list(overrides: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(String, toml::Value)>> {
    let mut sets = Vec::new();
    if let Some(o) = overrides {
        for (k, v) in o.iter() {
            let key = dict_key("overrides", &k)?;
            sets.push((key.clone(), toml_value(&key, &v)?));
        }
    }
    Ok(sets)
}

/// The keys of a sample of a scenario with `actuators` actuators, in the
/// order of [`sample_values`].
fn sample_names(actuators: usize) -> Vec<String> {
    let mut names = vec![
        "time_s".to_string(),
        "velocity_mm_s".to_string(),
        "work_j".to_string(),
    ];
    for role in ROLE.iter().take(actuators) {
        names.extend(actuator_keys().map(|k| format!("{role}{k}")));
    }
    names
}

/// Keys as Python strings, interned once (the per-step cost of a sample
/// dict is then the dict alone). Called from Python, so attached already:
/// `attach` is only a check.
fn intern(names: &[String]) -> Vec<Py<pyo3::types::PyString>> {
    Python::attach(|py| {
        names
            .iter()
            .map(|n| pyo3::types::PyString::intern(py, n).unbind())
            .collect()
    })
}

/// The values of a sample, in the order of [`sample_names`].
fn sample_values(s: &Sample, mut put: impl FnMut(f64)) {
    put(s.time_s);
    put(s.velocity_mm_s);
    put(s.work_j);
    for a in s.actuators() {
        for v in actuator_values(a) {
            put(v);
        }
    }
}

/// A dict's key as a str (`what` names the dict in the refusal).
fn dict_key(what: &str, k: &Bound<'_, PyAny>) -> PyResult<String> {
    k.extract().map_err(|_| {
        PyTypeError::new_err(format!(
            "{what}: the key {} is invalid: a key must be a str",
            repr_short(&k.as_borrowed())
        ))
    })
}

/// A Python value as a TOML value at the key path `key` (an override's key,
/// a per-lane key, or within a scenario dict: "" at its root). Numbers
/// directly (numpy scalars too, by `__index__` or `__float__`), strings,
/// bools, and lists, tuples, arrays and dicts of them element by element,
/// each under its own path (`input.points.1.0`, `load.force_n`): the one
/// rule for a value from Python, so a NaN is refused by its key wherever it
/// is (through JSON text, NaN was "expected value at line 1 column 92").
fn toml_value(key: &str, v: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    let at = |k: &str| {
        if key.is_empty() {
            k.to_string()
        } else {
            format!("{key}.{k}")
        }
    };
    let named = || if key.is_empty() { "scenario" } else { key };
    if is_bool(&v.as_borrowed()) {
        // A Python or numpy bool (np.True_ was read as 1.0).
        return Ok(toml::Value::Boolean(v.is_truthy()?));
    }
    if let Ok(text) = v.cast::<PyString>() {
        return Ok(toml::Value::String(text.to_cow()?.into_owned()));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut table = toml::Table::new();
        for (k, x) in d.iter() {
            let k = dict_key(named(), &k)?;
            let value = toml_value(&at(&k), &x)?;
            table.insert(k, value);
        }
        return Ok(toml::Value::Table(table));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let items = v
            .try_iter()?
            .enumerate()
            .map(|(i, x)| toml_value(&at(&i.to_string()), &x?))
            .collect::<PyResult<_>>()?;
        return Ok(toml::Value::Array(items));
    }
    // An ndarray as the list of its values (a 0-d one as its one value).
    if v.cast::<PyUntypedArray>().is_ok() {
        return toml_value(key, &v.call_method0("tolist")?);
    }
    // Python ints and numpy's by `__index__`.
    if v.hasattr("__index__")? {
        return match v.extract::<i64>() {
            Ok(n) => Ok(toml::Value::Integer(n)),
            Err(_) => Err(PyValueError::new_err(format!(
                "{} = {} is invalid: an integer must be within +-9.2e18",
                named(),
                show_int(&v.as_borrowed())
            ))),
        };
    }
    if let Ok(x) = v.extract::<f64>() {
        return Ok(toml::Value::Float(common::finite(named(), x).map_err(err)?));
    }
    let none = if v.is_none() {
        " (None has no TOML form: leave the key out for its default)"
    } else {
        ""
    };
    Err(PyValueError::new_err(format!(
        "{} = {} is invalid: must be a number, a string, a bool, or a list or dict of them{none}",
        named(),
        repr_short(&v.as_borrowed())
    )))
}

/// A caller's inputs of a step (`current_a`, `bias_current_a`,
/// `external_force_n`), each named if it is no number; their ranges are the
/// simulator's (`Simulator::check_inputs`).
fn inputs_of(current_a: Num, bias_current_a: Num, external_force_n: Num) -> PyResult<Inputs> {
    Ok(Inputs {
        supply_current_a: current_a.get("current_a")?,
        bias_current_a: bias_current_a.get("bias_current_a")?,
        external_force_n: external_force_n.get("external_force_n")?,
    })
}

#[pymethods]
impl Simulator {
    /// The simulator of a scenario file (TOML, see examples/*.toml), with
    /// optional overrides {"input.amplitude_a": 6.0, ...} (as `--set`).
    #[staticmethod]
    #[pyo3(signature = (path, overrides = None))]
    fn from_toml(path: PathBuf, overrides: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let text = read_text(&path)?;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Simulator::build(
            &text,
            &format!("scenario {}", path.display()),
            &base,
            overrides,
        )
    }

    /// The simulator of a scenario given as TOML text; a current table's
    /// `input.file` is read relative to `base_dir` (default: the working
    /// directory).
    #[staticmethod]
    #[pyo3(signature = (text, overrides = None, base_dir = None))]
    fn from_toml_str(
        text: &str,
        overrides: Option<&Bound<'_, PyDict>>,
        base_dir: Option<PathBuf>,
    ) -> PyResult<Self> {
        let base = base_dir.unwrap_or_else(|| PathBuf::from("."));
        Simulator::build(text, "scenario", &base, overrides)
    }

    /// The simulator of a scenario given as a dict (the TOML file's tables
    /// as nested dicts).
    #[staticmethod]
    #[pyo3(signature = (scenario, overrides = None))]
    fn from_dict(
        scenario: &Bound<'_, PyDict>,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let text = scenario_toml(scenario)?;
        Simulator::build(&text, "scenario", Path::new("."), overrides)
    }

    /// The scenario (every field, defaults filled in) as TOML text.
    fn to_toml(&self) -> PyResult<String> {
        toml::to_string(&self.scenario).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// Runs the scenario from its initial state with its own input schedule
    /// or controller (`smact simulate`), every `output.every`-th step
    /// kept. Returns a dict of numpy arrays (`time_s`, `contraction_mm`,
    /// `temperature_c`, `rm`, `force_n`, ...; a pair's bias actuator
    /// prefixed `bias_`) and `summary` (lag, rise, peak, energy..., the
    /// figures of `smact simulate`, computed from every step) and
    /// `warnings` (a list of `{"code", "message"}`, the ones `smact
    /// simulate` gives the run: a peak fiber temperature beyond the model, a
    /// stress beyond the one-cycle limit, fibers that stay Martensite).
    /// Does not change the stepping state.
    fn run<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let rows = self.sim.series_rows();
        if rows > MAX_RUN_ROWS {
            return Err(PyValueError::new_err(format!(
                "output.every = {} is invalid: run() would keep {rows} rows (time.duration_s / \
                 time.step_s / output.every), more than {MAX_RUN_ROWS:.0e} (about 2 GB of arrays): \
                 a larger output.every, a shorter run, or step() / advance() in a loop of your own",
                self.sim.every()
            )));
        }
        let mut cols = Columns {
            every: self.sim.every(),
            ..Default::default()
        };
        let sim = &self.sim;
        let summary = py.detach(|| sim.run(&mut cols)).map_err(err)?;
        let d = PyDict::new(py);
        d.set_item("time_s", std::mem::take(&mut cols.time_s).into_pyarray(py))?;
        d.set_item(
            "velocity_mm_s",
            std::mem::take(&mut cols.velocity_mm_s).into_pyarray(py),
        )?;
        d.set_item("work_j", std::mem::take(&mut cols.work_j).into_pyarray(py))?;
        let count = cols.count;
        for (role, per) in ROLE.iter().zip(cols.per.iter_mut()).take(count) {
            for (k, col) in actuator_keys().zip(per.cols.iter_mut()) {
                d.set_item(format!("{role}{k}"), std::mem::take(col).into_pyarray(py))?;
            }
        }
        d.set_item("summary", to_py(py, &summary)?)?;
        // The warnings `smact simulate` gives this run (one home: smact_app::warn).
        let mut w = smact_app::Study::new("run");
        smact_app::warn::of_simulated_run(&mut w, &self.scenario, &summary, "the run".into())
            .map_err(err)?;
        let warnings = PyList::empty(py);
        for x in &w.warnings {
            let item = PyDict::new(py);
            item.set_item("code", &x.code)?;
            item.set_item("message", &x.message)?;
            warnings.append(item)?;
        }
        d.set_item("warnings", warnings)?;
        Ok(d)
    }

    /// Back to the initial state (and the temperature warning re-armed).
    fn reset(&mut self) -> PyResult<()> {
        self.state = self.sim.initial_state().map_err(err)?;
        self.hot_warned = false;
        Ok(())
    }

    /// One step of the scenario's `time.step_s` with the supply current
    /// `current_a` (A, into the driven actuator), and for a pair
    /// `bias_current_a`, and an external force `external_force_n` (N,
    /// extending the actuator; single actuator) held over the step; the
    /// scenario's own input is ignored. The same physics as a scheduled run
    /// (bit-identical when fed the schedule's currents). Returns the sample
    /// after the step as a dict of floats. The first step that takes a fiber
    /// above the model's 400 C warns (`UserWarning`), once until `reset()`.
    #[pyo3(signature = (current_a, bias_current_a = Num::ZERO, external_force_n = Num::ZERO))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        current_a: Num,
        bias_current_a: Num,
        external_force_n: Num,
    ) -> PyResult<Bound<'py, PyDict>> {
        let inputs = inputs_of(current_a, bias_current_a, external_force_n)?;
        // On a copy, kept only if the step succeeds: a failed step (a load
        // the actuator cannot hold) leaves the state as it was.
        let mut s = self.state;
        self.sim.step_with_inputs(&mut s, inputs).map_err(err)?;
        // Warned before the state is kept: a warning raised as an error
        // (`-W error`) leaves the state as it was, as every raise does.
        self.warn_if_hot(py, &s)?;
        self.state = s;
        self.sample_dict(py)
    }

    /// Advances `h_s` seconds with the inputs held (steps of `time.step_s`,
    /// the last one shortened): a co-simulation communication step.
    #[pyo3(signature = (h_s, current_a, bias_current_a = Num::ZERO, external_force_n = Num::ZERO))]
    fn advance<'py>(
        &mut self,
        py: Python<'py>,
        h_s: Num,
        current_a: Num,
        bias_current_a: Num,
        external_force_n: Num,
    ) -> PyResult<Bound<'py, PyDict>> {
        let h_s = h_s.get("h_s")?;
        let inputs = inputs_of(current_a, bias_current_a, external_force_n)?;
        let sim = &self.sim;
        let mut s = self.state;
        // The state moves only if the whole communication step succeeds.
        py.detach(|| sim.advance(&mut s, inputs, h_s))
            .map_err(err)?;
        self.warn_if_hot(py, &s)?;
        self.state = s;
        self.sample_dict(py)
    }

    /// The supply current the scenario's own schedule gives at time `time_s`
    /// (A; what `run()` feeds each step that starts then). Open-loop
    /// scenarios only.
    fn scheduled_current_a(&self, time_s: Num) -> PyResult<f64> {
        let time_s = common::finite("time_s", time_s.get("time_s")?).map_err(err)?;
        if self.sim.control_law().is_some() {
            return Err(PyValueError::new_err(
                "the scenario's input is a controller, not a schedule",
            ));
        }
        let mut cursor = 0;
        Ok(self.sim.schedule().current_at(&mut cursor, time_s))
    }

    /// The observable quantities now, as a dict of floats.
    fn sample<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.sample_dict(py)
    }

    /// A copy of the whole state (give it back to `set_state`).
    fn state(&self) -> State {
        State {
            inner: self.state,
            owner: self.id,
        }
    }

    /// Restores a state saved by `state()` of this simulator (a state of
    /// another simulator, even of the same scenario, is refused: its
    /// actuators, load and schedule are that one's).
    fn set_state(&mut self, state: State) -> PyResult<()> {
        if state.owner != self.id {
            return Err(PyValueError::new_err(format!(
                "state = {} is invalid: it was saved by another Simulator (set_state takes a state \
                 from state() of this one)",
                state.__repr__()
            )));
        }
        self.state = state.inner;
        Ok(())
    }

    /// Time now, s.
    #[getter]
    fn time_s(&self) -> f64 {
        self.state.time_s
    }

    /// The scenario's time step, s.
    #[getter]
    fn step_s(&self) -> f64 {
        self.sim.step_s()
    }

    /// Steps of a whole run.
    #[getter]
    fn steps(&self) -> u64 {
        self.sim.steps()
    }

    /// Number of actuators (1, or 2 for an antagonistic pair).
    #[getter]
    fn actuator_count(&self) -> usize {
        self.sim.actuator_count()
    }
}

// ---------------------------------------------------------------- batch

/// Most lanes a Python `Batch` builds (the engine's own limit).
const MAX_BATCH_LANES: usize = smact::sim::MAX_LANES;

/// Many actuators stepped in lockstep (`smact_sim::Batch`): one lane per
/// simulator, each with its own parameters, load and state, all on one time
/// grid; `step` takes one current (and force) per lane as numpy arrays and
/// steps every lane in Rust, in parallel, with the GIL released. Each lane's
/// states are bit-identical to its `Simulator` stepped alone.
#[pyclass(module = "smact")]
pub struct Batch {
    inner: smact::sim::Batch,
    /// Per-lane inputs of the last call (reused: no allocation per step).
    inputs: Vec<Inputs>,
    /// The sample's keys, as `Simulator.sample`'s, interned once.
    keys: Vec<Py<pyo3::types::PyString>>,
    /// Whether a lane's fiber went beyond the model's temperature and was
    /// warned of (once per batch until a `reset()` of every lane).
    hot_warned: bool,
}

/// Sets one input of every lane (`set`) from a float, an array of one
/// value per lane, or nothing (0), named `what` in errors. Writes into the
/// batch's own input buffer: nothing is allocated per step.
fn per_lane(
    what: &str,
    v: Option<&PyArrayLikeDyn<'_, f64, AllowTypeChange>>,
    inputs: &mut [Inputs],
    set: fn(&mut Inputs, f64),
) -> PyResult<()> {
    let Some(v) = v else {
        inputs.iter_mut().for_each(|i| set(i, 0.0));
        return Ok(());
    };
    let a = v.as_array();
    match a.ndim() {
        0 => {
            let x = a.iter().copied().next().unwrap_or(0.0);
            inputs.iter_mut().for_each(|i| set(i, x));
        }
        1 if a.len() == inputs.len() => {
            inputs
                .iter_mut()
                .zip(a.iter())
                .for_each(|(i, &x)| set(i, x));
        }
        _ => {
            return Err(PyValueError::new_err(format!(
                "{what}: give one float, or an array of one value per lane ({}); got shape {:?}",
                inputs.len(),
                a.shape()
            )));
        }
    }
    Ok(())
}

impl Batch {
    fn build(
        text: &str,
        origin: &str,
        base_dir: &Path,
        lanes: Option<Count>,
        per_lane_sets: Option<&Bound<'_, PyDict>>,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let mut n = match lanes {
            Some(l) => {
                let (n, shown) = l.parts("lanes")?;
                Some(smact::sim::check_lane_count(n, shown).map_err(err)?)
            }
            None => None,
        };
        let common_sets = override_list(overrides)?;
        // Per-lane values: every sequence as long as the others (and `lanes`).
        let mut columns: Vec<(String, Vec<toml::Value>)> = Vec::new();
        if let Some(p) = per_lane_sets {
            for (k, v) in p.iter() {
                let key = dict_key("per_lane", &k)?;
                let not_a_sequence = || {
                    PyValueError::new_err(format!(
                        "per_lane[{key:?}]: give a sequence of one value per lane"
                    ))
                };
                if v.is_instance_of::<PyString>() {
                    return Err(not_a_sequence());
                }
                // The length before the values: 1e7 of them took 18.7 s to
                // convert before the lane count was refused. A sequence of
                // no length (a generator) is read up to one beyond the limit.
                let known = v.len().ok();
                let check_len = |len: usize| -> PyResult<()> {
                    if len > MAX_BATCH_LANES {
                        let shown = match known {
                            Some(len) => len.to_string(),
                            None => format!("more than {MAX_BATCH_LANES}"),
                        };
                        let why = smact::sim::check_lane_count(None, &shown)
                            .map_or_else(|e| AppError::from(e).message(), |_| String::new());
                        return Err(PyValueError::new_err(format!(
                            "per_lane[{key:?}] has {shown} values: {why}"
                        )));
                    }
                    match n {
                        Some(m) if m != len => Err(PyValueError::new_err(format!(
                            "per_lane[{key:?}] has {len} values, but the batch has {m} lanes"
                        ))),
                        _ => Ok(()),
                    }
                };
                if let Some(len) = known {
                    check_len(len)?;
                }
                let items: Vec<Bound<'_, PyAny>> = v
                    .try_iter()
                    .map_err(|_| not_a_sequence())?
                    .take(MAX_BATCH_LANES + 1)
                    .collect::<PyResult<_>>()?;
                check_len(items.len())?;
                n = Some(items.len());
                let values = items
                    .iter()
                    .enumerate()
                    .map(|(i, x)| toml_value(&format!("{key}[lane {i}]"), x))
                    .collect::<PyResult<Vec<_>>>()?;
                columns.push((key, values));
            }
        }
        let n = smact::sim::check_lane_count(Some(n.unwrap_or(1)), n.unwrap_or(1)).map_err(err)?;
        let runs: Vec<Vec<(String, toml::Value)>> = (0..n)
            .map(|i| {
                let mut sets = common_sets.clone();
                for (key, values) in &columns {
                    sets.push((key.clone(), values[i].clone()));
                }
                sets
            })
            .collect();
        let sims = smact_app::cmd::simulate::simulators_from_text(text, origin, base_dir, &runs)
            .map_err(|(i, e)| PyValueError::new_err(format!("lane {i}: {}", e.message())))?;
        Self::from_sims(sims)
    }

    fn from_sims(sims: Vec<smact::sim::Simulator>) -> PyResult<Self> {
        let inner = smact::sim::Batch::new(sims).map_err(err)?;
        let keys = intern(&sample_names(inner.simulators()[0].actuator_count()));
        let inputs = vec![Inputs::default(); inner.lanes()];
        Ok(Batch {
            inner,
            inputs,
            keys,
            hot_warned: false,
        })
    }

    /// After a step: the first lane whose fiber is beyond the model's
    /// temperature is warned of ([`Simulator::warn_if_hot`]'s rule), once
    /// per batch until a `reset()` of every lane.
    /// If the warning raises (a filter turned it into an error), the call
    /// is undone (`Batch::undo`: the states before it) and the warning
    /// stays armed, as every raise leaves the batch as it was.
    fn warn_if_hot(&mut self, py: Python<'_>) -> PyResult<()> {
        if self.hot_warned {
            return Ok(());
        }
        let lanes = self.inner.simulators().iter().zip(self.inner.states());
        let hot = lanes
            .enumerate()
            .find_map(|(i, (sim, s))| sim.fiber_beyond_model_c(s).map(|t| (i, s.time_s, t)));
        let Some((i, time_s, hottest)) = hot else {
            return Ok(());
        };
        if let Err(e) = warn_hot(py, "Batch", time_s, hottest, Some(i)) {
            self.inner.undo();
            return Err(e);
        }
        self.hot_warned = true;
        Ok(())
    }

    /// The per-lane inputs of a call (an input not given is 0 for every lane).
    fn set_inputs(
        &mut self,
        current_a: &PyArrayLikeDyn<'_, f64, AllowTypeChange>,
        bias_current_a: Option<&PyArrayLikeDyn<'_, f64, AllowTypeChange>>,
        external_force_n: Option<&PyArrayLikeDyn<'_, f64, AllowTypeChange>>,
    ) -> PyResult<()> {
        let inputs = &mut self.inputs;
        per_lane("current_a", Some(current_a), inputs, |i, x| {
            i.supply_current_a = x
        })?;
        per_lane("bias_current_a", bias_current_a, inputs, |i, x| {
            i.bias_current_a = x
        })?;
        per_lane("external_force_n", external_force_n, inputs, |i, x| {
            i.external_force_n = x
        })
    }

    /// `Batch.step` and `Batch.advance`: sets every lane's inputs of the
    /// call, runs `go` on the batch with them (the GIL released), and
    /// returns every lane's sample.
    fn drive<'py>(
        &mut self,
        py: Python<'py>,
        current_a: Floats<'py>,
        bias_current_a: Option<Floats<'py>>,
        external_force_n: Option<Floats<'py>>,
        go: impl FnOnce(&mut smact::sim::Batch, &[Inputs]) -> Result<(), smact::sim::SimError> + Send,
    ) -> PyResult<Bound<'py, PyDict>> {
        let current_a = current_a.get("current_a")?;
        let bias_current_a = bias_current_a
            .map(|v| v.get("bias_current_a"))
            .transpose()?;
        let external_force_n = external_force_n
            .map(|v| v.get("external_force_n"))
            .transpose()?;
        self.set_inputs(
            &current_a,
            bias_current_a.as_ref(),
            external_force_n.as_ref(),
        )?;
        let (inner, inputs) = (&mut self.inner, &self.inputs);
        py.detach(|| go(inner, inputs)).map_err(err)?;
        let out = self.samples(py)?;
        self.warn_if_hot(py)?;
        Ok(out)
    }

    /// Every lane's sample as a dict of numpy arrays (one value per lane).
    fn samples<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let n = self.inner.lanes();
        let mut cols: Vec<Vec<f64>> = vec![Vec::with_capacity(n); self.keys.len()];
        for lane in 0..n {
            let mut c = cols.iter_mut();
            sample_values(&self.inner.sample(lane), |v| {
                if let Some(col) = c.next() {
                    col.push(v);
                }
            });
        }
        let d = PyDict::new(py);
        for (key, col) in self.keys.iter().zip(cols) {
            d.set_item(key.bind(py), col.into_pyarray(py))?;
        }
        Ok(d)
    }
}

#[pymethods]
impl Batch {
    /// A batch of `lanes` simulators of one scenario (TOML text), lane `i`
    /// with the `i`-th value of every `per_lane` sequence
    /// (`{"load.force_n": numpy.linspace(2, 4, 100)}`, keys as `--set`), and
    /// the `overrides` of every lane. `lanes` defaults to the sequences'
    /// length (1 without them). A current table's `input.file` is read
    /// relative to `base_dir`.
    #[staticmethod]
    #[pyo3(signature = (text, per_lane = None, overrides = None, lanes = None, base_dir = None))]
    fn from_toml_str(
        text: &str,
        per_lane: Option<&Bound<'_, PyDict>>,
        overrides: Option<&Bound<'_, PyDict>>,
        lanes: Option<Count>,
        base_dir: Option<PathBuf>,
    ) -> PyResult<Self> {
        let base = base_dir.unwrap_or_else(|| PathBuf::from("."));
        Batch::build(text, "scenario", &base, lanes, per_lane, overrides)
    }

    /// As `from_toml_str`, from a scenario file.
    #[staticmethod]
    #[pyo3(signature = (path, per_lane = None, overrides = None, lanes = None))]
    fn from_toml(
        path: PathBuf,
        per_lane: Option<&Bound<'_, PyDict>>,
        overrides: Option<&Bound<'_, PyDict>>,
        lanes: Option<Count>,
    ) -> PyResult<Self> {
        let text = read_text(&path)?;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Batch::build(
            &text,
            &format!("scenario {}", path.display()),
            &base,
            lanes,
            per_lane,
            overrides,
        )
    }

    /// A batch of the given simulators (their scenarios, not their current
    /// states; every lane starts at its initial state).
    #[staticmethod]
    fn from_simulators(simulators: Vec<PyRef<'_, Simulator>>) -> PyResult<Self> {
        Self::from_sims(simulators.iter().map(|s| s.sim.clone()).collect())
    }

    /// One step of `time.step_s` for every lane, with its supply current
    /// `current_a` (A; a float for every lane or an array of one per lane),
    /// a pair's `bias_current_a` and a single actuator's
    /// `external_force_n` (N, extending) held over the step. Every lane's
    /// inputs are checked before any lane steps. Returns `sample()`.
    #[pyo3(signature = (current_a, bias_current_a = None, external_force_n = None))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        current_a: Floats<'py>,
        bias_current_a: Option<Floats<'py>>,
        external_force_n: Option<Floats<'py>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.drive(py, current_a, bias_current_a, external_force_n, |b, i| {
            b.step(i)
        })
    }

    /// Advances every lane `h_s` seconds with its inputs held (as
    /// `Simulator.advance`). Returns `sample()`.
    #[pyo3(signature = (h_s, current_a, bias_current_a = None, external_force_n = None))]
    fn advance<'py>(
        &mut self,
        py: Python<'py>,
        h_s: Num,
        current_a: Floats<'py>,
        bias_current_a: Option<Floats<'py>>,
        external_force_n: Option<Floats<'py>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let h_s = h_s.get("h_s")?;
        self.drive(py, current_a, bias_current_a, external_force_n, |b, i| {
            b.advance(i, h_s)
        })
    }

    /// `steps` steps of every lane with its scenario's own input (schedule
    /// or controller; each block of lanes runs all its steps in turn,
    /// `Batch::run_scheduled`). Returns `sample()` after the last.
    #[pyo3(signature = (steps = Count::Int(1)))]
    fn step_scheduled<'py>(
        &mut self,
        py: Python<'py>,
        steps: Count,
    ) -> PyResult<Bound<'py, PyDict>> {
        // The longest run's steps at most (the reach from the lanes' time is
        // the library's check).
        let most = usize::try_from(smact::sim::MAX_STEPS).unwrap_or(usize::MAX);
        let steps = steps.get("steps", 0, most)? as u64;
        let inner = &mut self.inner;
        py.detach(|| inner.run_scheduled(steps)).map_err(err)?;
        let out = self.samples(py)?;
        self.warn_if_hot(py)?;
        Ok(out)
    }

    /// Every lane's observable quantities now: a dict of numpy arrays, one
    /// value per lane (the keys of `Simulator.sample`).
    fn sample<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.samples(py)
    }

    /// Every lane back to its initial state, or only the lanes given (an
    /// array of lane indices, or a boolean mask of one per lane: the
    /// environments whose episode ended).
    #[pyo3(signature = (lanes = None))]
    fn reset(&mut self, lanes: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
        let Some(l) = lanes else {
            self.inner.reset().map_err(err)?;
            self.hot_warned = false;
            return Ok(());
        };
        let n = self.inner.lanes();
        // A mask: a numpy bool array, or a list of bools (whose bools were
        // taken as the indices 1 and 0).
        let mask: Option<Vec<bool>> =
            if let Ok(mask) = l.extract::<numpy::PyReadonlyArray1<'_, bool>>() {
                Some(mask.as_array().to_vec())
            } else if l.len().is_ok_and(|len| len > 0) {
                l.extract::<Vec<bool>>().ok()
            } else {
                None
            };
        let idx: Vec<usize> = if let Some(m) = mask {
            if m.len() != n {
                return Err(PyValueError::new_err(format!(
                    "lanes: a mask needs one bool per lane ({n}); got {}",
                    m.len()
                )));
            }
            m.iter()
                .enumerate()
                .filter(|(_, b)| **b)
                .map(|(i, _)| i)
                .collect()
        } else {
            let indices = l.extract::<Vec<Count>>().map_err(|_| {
                PyValueError::new_err(
                    "lanes: give lane indices (ints) or a boolean mask of one per lane",
                )
            })?;
            // Every index the library's rule (a negative one is no lane:
            // lanes are not counted from the end).
            indices
                .into_iter()
                .map(|c| {
                    let (i, shown) = c.parts("lanes")?;
                    smact::sim::check_lane_index(i, shown, n).map_err(err)
                })
                .collect::<PyResult<_>>()?
        };
        self.inner.reset_lanes(&idx).map_err(err)
    }

    /// Number of lanes.
    #[getter]
    fn lanes(&self) -> usize {
        self.inner.lanes()
    }

    /// Time now, s (every lane's, while no lane failed).
    #[getter]
    fn time_s(&self) -> f64 {
        self.inner.states()[0].time_s
    }

    /// The time step, s.
    #[getter]
    fn step_s(&self) -> f64 {
        self.inner.simulators()[0].step_s()
    }

    /// Steps of a whole run.
    #[getter]
    fn steps(&self) -> u64 {
        self.inner.simulators()[0].steps()
    }

    /// Number of actuators per lane (1, or 2 for an antagonistic pair).
    #[getter]
    fn actuator_count(&self) -> usize {
        self.inner.simulators()[0].actuator_count()
    }

    fn __len__(&self) -> usize {
        self.inner.lanes()
    }

    fn __repr__(&self) -> String {
        format!(
            "Batch(lanes={}, time_s={})",
            self.inner.lanes(),
            self.inner.states()[0].time_s
        )
    }
}

/// A scenario dict as TOML text (every value by [`toml_value`], named by
/// its key path from the scenario's root: `load.force_n = NaN is invalid`).
fn scenario_toml(scenario: &Bound<'_, PyDict>) -> PyResult<String> {
    let value = toml_value("", scenario.as_any())?;
    match value {
        toml::Value::Table(t) => {
            toml::to_string(&t).map_err(|e| PyValueError::new_err(format!("scenario: {e}")))
        }
        _ => Err(PyValueError::new_err("scenario: must be a dict of tables")),
    }
}

/// TOML text of a scenario dict (for workers that rebuild the simulator).
#[pyfunction]
fn _scenario_toml(scenario: &Bound<'_, PyDict>) -> PyResult<String> {
    scenario_toml(scenario)
}

// ------------------------------------------------------------------ studies

fn run_study(py: Python<'_>, words: Vec<String>) -> PyResult<Bound<'_, PyAny>> {
    let json = py
        .detach(|| -> AppResult<String> {
            let mut cmd = smact_app::Command::from_args(&words)?;
            if cmd.output().is_some() {
                // The command's own JSON (a configuration printed as JSON, not TOML).
                let mut w = words.clone();
                w.extend(["--format".to_string(), "json".to_string()]);
                cmd = smact_app::Command::from_args(&w)?;
            }
            let s = smact_app::study(&cmd)?;
            Ok(smact_app::render::render(
                &s,
                smact_app::render::Format::Json,
            ))
        })
        .map_err(err)?;
    from_json(py, &json)
}

/// Options that make a command write files, which `study` does not do.
const FILE_OPTIONS: [&str; 7] = [
    "out",
    "plot",
    "view",
    "gltf",
    "validation",
    "write_material",
    "format",
];

/// Any command of the CLI as a dict (the schema of `--format json`: title,
/// summary, tables, warnings, notes, charts, files, parts). `command` is
/// the command's words ("fiber heat", "actuator force-stroke"); each keyword
/// option becomes `--option-name value` (True: a bare flag; False or None:
/// left out; a list: comma-separated). A positional file goes in `args`.
/// Files are not written: use the CLI for `--out`, `--plot` and the like.
///
/// >>> smact.study("fiber heat", current_a=[1.1], pulse_ms=50)["summary"]
#[pyfunction]
#[pyo3(signature = (command, *args, **options))]
fn study<'py>(
    py: Python<'py>,
    command: &str,
    args: Vec<String>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let mut words: Vec<String> = command.split_whitespace().map(String::from).collect();
    words.extend(args);
    if let Some(o) = options {
        for (k, v) in o.iter() {
            let key: String = k.extract()?;
            if FILE_OPTIONS.contains(&key.as_str()) {
                return Err(PyValueError::new_err(format!(
                    "study: option '{key}' is about files and formats; study() returns the study as a \
                     dict and writes nothing (use the smact CLI to write files)"
                )));
            }
            let flag = format!("--{}", key.replace('_', "-"));
            if v.is_none() {
                continue;
            }
            if let Ok(b) = v.cast::<pyo3::types::PyBool>() {
                if b.is_true() {
                    words.push(flag);
                }
                continue;
            }
            let value = if let Ok(list) = v.cast::<PyList>() {
                let parts: PyResult<Vec<String>> =
                    list.iter().map(|x| Ok(x.str()?.to_string())).collect();
                parts?.join(",")
            } else {
                v.str()?.to_string()
            };
            words.push(flag);
            words.push(value);
        }
    }
    run_study(py, words)
}

/// The Python module `smact._smact`.
#[pymodule]
fn _smact(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Material>()?;
    m.add_class::<Fiber>()?;
    m.add_class::<Actuator>()?;
    m.add_class::<Simulator>()?;
    m.add_class::<State>()?;
    m.add_class::<Batch>()?;
    m.add_function(wrap_pyfunction!(materials, m)?)?;
    m.add_function(wrap_pyfunction!(actuators, m)?)?;
    m.add_function(wrap_pyfunction!(study, m)?)?;
    m.add_function(wrap_pyfunction!(_scenario_toml, m)?)?;
    m.add_function(wrap_pyfunction!(_number, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}

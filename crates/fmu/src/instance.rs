//! One FMU instance in safe Rust: the variables' values, the simulator
//! built from the parameters, the state, and the FMI life cycle
//! (instantiated, initialisation, stepping, terminated; reset). The C ABI of
//! the crate `smact-fmu-ffi` is a thin layer over it, so every rule here is
//! tested without a C importer.
//!
//! Every method returns `Err(message)` for what the importer did wrong (the
//! message names the variable or argument, its value and what is allowed);
//! the instance is then unchanged and usable.

use smact_sim::{Inputs, SimState, Simulator};

use crate::model::{FmuModel, InputKind, Quantity, Role};

/// Where an instance is in the FMI life cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// After instantiation or reset: parameters and inputs may be set.
    Instantiated,
    /// Between enter and exit initialisation mode.
    Initialization,
    /// Stepping (FMI 3.0 step mode, FMI 2.0 slave initialised).
    Step,
    /// After terminate: only reset or free.
    Terminated,
}

/// A saved FMU state (FMI get/set FMU state): the simulator's state (plain
/// `Copy` data), the values of the inputs and parameters, the start time.
#[derive(Clone, Debug)]
pub struct Saved {
    values: Vec<f64>,
    external0_n: f64,
    state: SimState,
    start_time_s: f64,
    mode: Mode,
}

/// One instance of the FMU.
#[derive(Debug)]
pub struct Instance {
    model: FmuModel,
    /// Values of the inputs and parameters, indexed by value reference.
    values: Vec<f64>,
    /// The simulator, once built for the current parameters.
    sim: Option<Simulator>,
    /// The parameter values and initial external force `sim` was built with.
    built_with: Vec<f64>,
    /// The external force at t = 0, built into the load (single actuator), N.
    external0_n: f64,
    state: Option<SimState>,
    start_time_s: f64,
    mode: Mode,
    /// Whether a fiber temperature above the model's range was warned of
    /// (once per run: until a reset).
    hot_warned: bool,
    /// A warning for the importer's log, taken by [`Instance::take_warning`].
    warning: Option<String>,
}

impl Instance {
    /// A new instance of the scenario in `scenario_text` (the FMU's
    /// `resources/scenario.toml`). With `token`, it must be the one the model
    /// description was written with.
    pub fn new(scenario_text: &str, token: Option<&str>) -> Result<Instance, String> {
        let model = FmuModel::from_scenario_text(scenario_text)?;
        if let Some(t) = token
            && t != model.token
        {
            return Err(format!(
                "instantiation token {t} does not match the scenario in the FMU's resources \
                 (its token is {}): the model description and resources/scenario.toml come from \
                 different `smact fmu` runs",
                model.token
            ));
        }
        let values = model.start_values();
        Ok(Instance {
            model,
            values,
            sim: None,
            built_with: Vec::new(),
            external0_n: 0.0,
            state: None,
            start_time_s: 0.0,
            mode: Mode::Instantiated,
            hot_warned: false,
            warning: None,
        })
    }

    /// The variable table.
    pub fn model(&self) -> &FmuModel {
        &self.model
    }

    /// Where the instance is in its life cycle.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The FMU's time (the `time` variable): the start time plus the
    /// simulated time, s.
    pub fn time_s(&self) -> f64 {
        self.start_time_s + self.state.map(|s| s.time_s).unwrap_or(0.0)
    }

    fn var(&self, vr: u32) -> Result<&crate::model::Variable, String> {
        self.model.variable(vr).ok_or_else(|| {
            format!(
                "value reference {vr} is invalid: this FMU's Float64 variables are 0 to {}",
                self.model.variables.len() - 1
            )
        })
    }

    /// Sets a variable (an input, or a parameter before initialisation ends).
    pub fn set(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let var = self.var(vr)?;
        match var.role {
            Role::Time | Role::Output { .. } => {
                return Err(format!(
                    "{} (value reference {vr}) is {}: it cannot be set",
                    var.name,
                    if var.role == Role::Time {
                        "the time"
                    } else {
                        "an output"
                    }
                ));
            }
            Role::Parameter(_) if matches!(self.mode, Mode::Step | Mode::Terminated) => {
                return Err(format!(
                    "{} = {value}: {} is a fixed parameter, set before the end of initialisation \
                     (or after a reset)",
                    var.name, var.name
                ));
            }
            Role::Input(_) if self.mode == Mode::Terminated => {
                return Err(format!(
                    "{} = {value}: the instance is terminated (reset it first)",
                    var.name
                ));
            }
            _ => {}
        }
        self.model.check_value(var, value)?;
        // While stepping, the load is built: the external force's range is
        // known now, and a refused value is not stored (FMU.md).
        if var.role == Role::Input(InputKind::ExternalForce) && self.mode == Mode::Step {
            self.check_external(value)?;
        }
        self.values[vr as usize] = value;
        Ok(())
    }

    /// The held inputs.
    fn inputs(&self) -> Inputs {
        let mut inputs = Inputs::default();
        for (v, x) in self.model.variables.iter().zip(&self.values) {
            match v.role {
                Role::Input(InputKind::SupplyCurrent) => inputs.supply_current_a = *x,
                Role::Input(InputKind::BiasCurrent) => inputs.bias_current_a = *x,
                // The initial external force is in the built load.
                Role::Input(InputKind::ExternalForce) => {
                    inputs.external_force_n = *x - self.external0_n
                }
                _ => {}
            }
        }
        inputs
    }

    /// The external force input, N (0 for a pair).
    fn external_n(&self) -> f64 {
        self.model
            .variables
            .iter()
            .zip(&self.values)
            .find(|(v, _)| v.role == Role::Input(InputKind::ExternalForce))
            .map(|(_, x)| *x)
            .unwrap_or(0.0)
    }

    /// What the simulator is built from: the parameters and the initial
    /// external force.
    fn build_key(&self, external0_n: f64) -> Vec<f64> {
        let mut k: Vec<f64> = self
            .model
            .variables
            .iter()
            .zip(&self.values)
            .map(|(v, x)| match v.role {
                Role::Parameter(_) => *x,
                _ => 0.0,
            })
            .collect();
        k.push(external0_n);
        k
    }

    /// Builds the simulator and the initial state if the parameters (or the
    /// initial external force, `external0_n`) changed since the last build
    /// (or nothing was built yet). The initial equilibrium holds the load
    /// and the initial external force, as an importer's start values mean.
    fn ensure_built(&mut self, external0_n: f64) -> Result<(), String> {
        let key = self.build_key(external0_n);
        if self.sim.is_some() && self.built_with == key {
            return Ok(());
        }
        if let Err(e) = self.check_external(external0_n) {
            // The external force is judged against the load's parameter; a
            // parameter the build refuses (`load_force_n = -1`) is the
            // error to name, not the force measured against it (that said
            // `external_force_n = 0 is invalid`).
            self.model.build(&self.values, 0.0)?;
            return Err(e);
        }
        let sim = self.model.build(&self.values, external0_n)?;
        let state = sim
            .initial_state()
            .map_err(|e| format!("the initial state cannot be found: {e}"))?;
        self.sim = Some(sim);
        self.state = Some(state);
        self.built_with = key;
        self.external0_n = external0_n;
        Ok(())
    }

    /// The external force's rule (`smact_sim::check_external_force`, the
    /// simulator's own) against the load's constant force.
    fn check_external(&self, ext: f64) -> Result<(), String> {
        smact_sim::check_external_force(ext, self.model.load_force_n(&self.values))
            .map_err(|e| e.to_string())
    }

    /// Builds before stepping starts (initialisation, or a get before it).
    fn ensure_built_now(&mut self) -> Result<(), String> {
        match self.mode {
            Mode::Instantiated | Mode::Initialization => self.ensure_built(self.external_n()),
            Mode::Step | Mode::Terminated if self.sim.is_some() => Ok(()),
            _ => self.ensure_built(self.external0_n),
        }
    }

    /// Gets a variable: time, an input, a parameter, or an output (which
    /// builds the simulator if needed).
    pub fn get(&mut self, vr: u32) -> Result<f64, String> {
        self.get_sampled(vr, &mut None)
    }

    /// Gets several variables into `out` (`fmiGetFloat64`), sampling the
    /// state once for all the outputs among them.
    pub fn get_many(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        let mut sample = None;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self.get_sampled(*vr, &mut sample)?;
        }
        Ok(())
    }

    /// [`Instance::get`] with the state's sample taken at most once into
    /// `sample` (the state does not change between the gets of one call).
    fn get_sampled(
        &mut self,
        vr: u32,
        sample: &mut Option<smact_sim::Sample>,
    ) -> Result<f64, String> {
        let var = self.var(vr)?;
        match var.role {
            Role::Input(_) | Role::Parameter(_) => Ok(self.values[vr as usize]),
            Role::Time => Ok(self.time_s()),
            Role::Output { actuator, quantity } => {
                if sample.is_none() {
                    self.ensure_built_now()?;
                    let (Some(sim), Some(state)) = (&self.sim, &self.state) else {
                        return Err("internal: no simulator after building it".into());
                    };
                    *sample = Some(sim.sample(state));
                }
                let a = sample.as_ref().expect("sampled above").actuators[actuator];
                Ok(match quantity {
                    Quantity::Contraction => a.contraction_mm,
                    Quantity::Force => a.force_n,
                    Quantity::Temperature => a.temperature_c,
                    Quantity::Rm => a.rm,
                    Quantity::Resistance => a.resistance_ohm,
                })
            }
        }
    }

    /// Enter initialisation mode at `start_time_s` (the FMU's time is the
    /// scenario's time plus it).
    pub fn enter_initialization(&mut self, start_time_s: f64) -> Result<(), String> {
        if self.mode != Mode::Instantiated {
            return Err(format!(
                "enter initialisation mode: the instance is in {:?} mode (it must be just \
                 instantiated or reset)",
                self.mode
            ));
        }
        if !start_time_s.is_finite() {
            return Err(format!(
                "startTime = {start_time_s} is invalid: must be finite"
            ));
        }
        self.start_time_s = start_time_s;
        self.mode = Mode::Initialization;
        Ok(())
    }

    /// Exit initialisation mode: the parameters are applied (the simulator
    /// is built, the load applied at t = 0) and stepping may start.
    pub fn exit_initialization(&mut self) -> Result<(), String> {
        if self.mode != Mode::Initialization {
            return Err(format!(
                "exit initialisation mode: the instance is in {:?} mode, not in initialisation",
                self.mode
            ));
        }
        self.ensure_built(self.external_n())?;
        self.mode = Mode::Step;
        Ok(())
    }

    /// A communication step from `t_s` (which must be the instance's time)
    /// of `h_s` seconds, the inputs held: [`Simulator::advance`]. On error
    /// the state is unchanged.
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<(), String> {
        if self.mode != Mode::Step {
            return Err(format!(
                "doStep: the instance is in {:?} mode (initialise it first)",
                self.mode
            ));
        }
        self.check_external(self.external_n())?;
        let inputs = self.inputs();
        let (Some(sim), Some(state)) = (&self.sim, &mut self.state) else {
            return Err("doStep: no simulator (initialise the instance first)".into());
        };
        let now = self.start_time_s + state.time_s;
        // Importers add step sizes in floating point: a point within a
        // millionth of an internal step is the same point.
        let tol = 1e-6 * sim.step_s() + 8.0 * f64::EPSILON * now.abs();
        if (t_s - now).abs().is_nan() || (t_s - now).abs() > tol {
            return Err(format!(
                "currentCommunicationPoint = {t_s} s is invalid: the instance is at {now} s \
                 (steps must follow each other)"
            ));
        }
        if !(h_s.is_finite() && h_s > 0.0) {
            return Err(format!(
                "communicationStepSize = {h_s} s is invalid: must be a positive number of seconds"
            ));
        }
        let mut next = *state;
        sim.advance(&mut next, inputs, h_s)
            .map_err(|e| format!("doStep at t = {t_s} s: {e}"))?;
        *state = next;
        // The model's temperature limit, at the communication points: the
        // first crossing is warned of, once until a reset.
        if !self.hot_warned
            && let Some(hottest) = sim.fiber_beyond_model_c(state)
        {
            self.hot_warned = true;
            self.warning = Some(format!(
                "at t = {} s a fiber temperature of {hottest:.1} C is above {} C, {} \
                 (warned once until a reset)",
                t_s + h_s,
                smact_fiber::range::MODEL_MAX_C,
                smact_fiber::range::MODEL_MAX_WHY
            ));
        }
        Ok(())
    }

    /// The warning the last step raised, if any, for the importer's log
    /// (the FMI layer logs it with status Warning, category
    /// `logStatusWarning`); taking it clears it.
    pub fn take_warning(&mut self) -> Option<String> {
        self.warning.take()
    }

    /// Terminate: no more steps until a reset.
    pub fn terminate(&mut self) {
        self.mode = Mode::Terminated;
    }

    /// Reset: back to just instantiated, every input and parameter at its
    /// start value (the simulator is rebuilt at the next initialisation, so
    /// a re-run is identical).
    pub fn reset(&mut self) {
        self.values = self.model.start_values();
        // Rebuilt at the next initialisation (a pure function of the
        // parameters: the re-run is identical).
        self.sim = None;
        self.state = None;
        self.start_time_s = 0.0;
        self.mode = Mode::Instantiated;
        self.hot_warned = false;
        self.warning = None;
    }

    /// The state to save (FMI get FMU state). Needs the simulator built.
    pub fn save(&mut self) -> Result<Saved, String> {
        if self.mode == Mode::Instantiated {
            return Err("get FMU state: initialise the instance first".into());
        }
        self.ensure_built_now()?;
        let state = self.state.ok_or("get FMU state: no state")?;
        Ok(Saved {
            values: self.values.clone(),
            external0_n: self.external0_n,
            state,
            start_time_s: self.start_time_s,
            mode: self.mode,
        })
    }

    /// Restores a saved state (FMI set FMU state): the simulation goes on
    /// from it bit for bit as it did from the original.
    pub fn restore(&mut self, saved: &Saved) -> Result<(), String> {
        if saved.values.len() != self.values.len() {
            return Err("set FMU state: the state belongs to another FMU".into());
        }
        self.values = saved.values.clone();
        self.ensure_built(saved.external0_n)?;
        self.state = Some(saved.state);
        self.start_time_s = saved.start_time_s;
        self.mode = saved.mode;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fmu_scenario_text;

    const SINGLE: &str = include_str!("../../../examples/constant-force-step.toml");

    fn instance() -> Instance {
        Instance::new(&fmu_scenario_text(SINGLE, &[]).unwrap(), None).unwrap()
    }

    fn vr(i: &Instance, name: &str) -> u32 {
        i.model().value_reference(name).unwrap()
    }

    fn run(i: &mut Instance, current_a: f64, steps: usize, h: f64) -> Vec<f64> {
        i.enter_initialization(0.0).unwrap();
        i.exit_initialization().unwrap();
        let (s, c) = (vr(i, "supply_current_a"), vr(i, "contraction_mm"));
        let mut out = Vec::new();
        for k in 0..steps {
            i.set(s, current_a).unwrap();
            i.do_step(k as f64 * h, h).unwrap();
            out.push(i.get(c).unwrap());
        }
        out
    }

    /// The instance steps as the simulator does: a held current through
    /// `advance`, compared with `step_with_current` on the grid (the
    /// engine's own path, bit for bit).
    #[test]
    fn steps_are_the_simulators() {
        let mut i = instance();
        let got = run(&mut i, 6.0, 40, 2e-2);
        let sim = i.model().build(&i.model().start_values(), 0.0).unwrap();
        let mut s = sim.initial_state().unwrap();
        for (k, g) in got.iter().enumerate() {
            for _ in 0..200 {
                sim.step_with_current(&mut s, 6.0).unwrap();
            }
            assert_eq!(*g, sim.sample(&s).actuators[0].contraction_mm, "step {k}");
        }
        assert!(got[39] > 0.1, "6 A contracts the actuator: {}", got[39]);
    }

    #[test]
    fn a_fiber_beyond_the_models_temperature_is_warned_once_until_a_reset() {
        // 60 A into the 12 fibers (5 A each, fitted C = 2120, a = 2) heats
        // them by 2120*25/2*(1 - e^-(2*0.01)) = 524.7 C, to 549.7 C, in the first 10 ms
        // step: beyond 400 C at once. 6 A never is (after 1 s:
        // 25 + 2120*0.25/2*(1 - e^-2) = 254 C).
        let mut i = instance();
        run(&mut i, 6.0, 50, 0.02);
        assert_eq!(i.take_warning(), None);
        i.reset();
        i.enter_initialization(0.0).unwrap();
        i.exit_initialization().unwrap();
        let s = vr(&i, "supply_current_a");
        i.set(s, 60.0).unwrap();
        i.do_step(0.0, 0.01).unwrap();
        let w = i.take_warning().expect("warned at the first step");
        assert!(
            w.starts_with("at t = 0.01 s a fiber temperature of 549.7 C"),
            "{w}"
        );
        assert!(w.contains("above 400 C"), "{w}");
        assert_eq!(i.take_warning(), None, "taken");
        i.do_step(0.01, 0.01).unwrap();
        assert_eq!(i.take_warning(), None, "once per run");
        i.reset();
        i.enter_initialization(0.0).unwrap();
        i.exit_initialization().unwrap();
        i.set(s, 60.0).unwrap();
        i.do_step(0.0, 0.01).unwrap();
        assert!(i.take_warning().is_some(), "again after a reset");
    }

    #[test]
    fn reset_and_rerun_is_identical_and_saved_states_restore() {
        let mut i = instance();
        let a = run(&mut i, 6.0, 10, 0.01);
        i.reset();
        let b = run(&mut i, 6.0, 10, 0.01);
        assert_eq!(a, b);
        let saved = i.save().unwrap();
        let c = i.model().value_reference("contraction_mm").unwrap();
        i.do_step(0.1, 0.05).unwrap();
        let after = i.get(c).unwrap();
        i.restore(&saved).unwrap();
        i.do_step(0.1, 0.05).unwrap();
        assert_eq!(i.get(c).unwrap(), after);
    }

    #[test]
    fn bad_values_are_refused_and_leave_the_instance_usable() {
        let mut i = instance();
        let s = vr(&i, "supply_current_a");
        assert!(
            i.set(s, -1.0)
                .unwrap_err()
                .contains("supply_current_a = -1")
        );
        assert!(i.set(s, f64::NAN).is_err());
        assert_eq!(i.get(s).unwrap(), 0.0, "a refused value is not stored");
        let c = vr(&i, "contraction_mm");
        assert!(i.set(c, 1.0).unwrap_err().contains("output"));
        let amb = vr(&i, "ambient_c");
        i.set(amb, 5000.0).unwrap();
        i.enter_initialization(0.0).unwrap();
        let e = i.exit_initialization().unwrap_err();
        assert!(e.contains("ambient_c"), "{e}");
        i.set(amb, 25.0).unwrap();
        i.exit_initialization().unwrap();
        assert!(i.set(amb, 30.0).unwrap_err().contains("fixed parameter"));
        // A force that would push (below minus the 3 N load), or beyond the
        // largest load, is refused when set while stepping (it was stored
        // and failed at the step; 1e200 N stepped with the actuator slack),
        // and not stored.
        let f = vr(&i, "external_force_n");
        for bad in [-5.0, 1e200] {
            let e = i.set(f, bad).unwrap_err();
            assert!(
                e.contains("external_force_n") && e.contains("at most 1e6 N"),
                "{e}"
            );
            assert_eq!(i.get(f).unwrap(), 0.0, "a refused value is not stored");
        }
        i.set(f, 0.0).unwrap();
        assert!(
            i.do_step(0.5, 0.01)
                .unwrap_err()
                .contains("currentCommunicationPoint")
        );

        i.do_step(0.0, 0.01).unwrap();
    }

    #[test]
    fn regression_a_bad_load_parameter_is_named_not_the_external_force() {
        // load_force_n = -1 at initialisation was reported as
        // "external_force_n = 0 is invalid: must be ... at least 1 N": the
        // external force's lower bound is minus the load, so the bad load
        // made the (good) default force look bad.
        let mut i = instance();
        let load = vr(&i, "load_force_n");
        i.set(load, -1.0).unwrap();
        i.enter_initialization(0.0).unwrap();
        let e = i.exit_initialization().unwrap_err();
        assert!(e.contains("load_force_n") && e.contains("-1"), "{e}");
        assert!(!e.contains("external_force_n"), "{e}");
        // A good load with a pushing external force still names the force:
        // -5 N against the 3 N load is below -3 N.
        let mut i = instance();
        i.set(vr(&i, "external_force_n"), -5.0).unwrap();
        i.enter_initialization(0.0).unwrap();
        let e = i.exit_initialization().unwrap_err();
        assert!(e.starts_with("external_force_n = -5 is invalid"), "{e}");
    }
}

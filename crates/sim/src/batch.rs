//! Many actuators stepped in lockstep: a [`Batch`] of lanes, each a
//! compiled [`Simulator`] (its own parameters, load and schedule) with its
//! own [`SimState`], all on one time grid. A step advances every lane by
//! one step of that grid, with per-lane inputs ([`Batch::step`], the
//! controller of many actuators in the loop: a vectorised Python
//! environment, a fleet, a Monte Carlo population under closed-loop control)
//! or with each lane's own schedule ([`Batch::step_scheduled`], or
//! [`Batch::run_scheduled`] for many steps at once).
//!
//! Each lane runs the scalar engine's one step function
//! ([`Simulator::step_with_inputs`], [`Simulator::step`],
//! [`Simulator::advance`]), so a lane's states are bit-identical to the same
//! simulator stepped alone: there is one implementation of the physics.
//! Lanes are stepped in parallel (rayon) in blocks of [`BLOCK_LANES`]; the
//! block order does not change any result (lanes do not interact).
//!
//! Layout: an array of states, not a structure of arrays. The step's cost
//! is the equilibrium (an iterative solve whose trials and branches depend
//! on the lane: on the dead-weight pulse train half the steps hold their
//! phase and the others take 2.4 fiber settles on average), which a
//! lane-parallel SIMD kernel could only reproduce bit for bit by running
//! every lane through every lane's branches; docs/PERFORMANCE.md, "The
//! batch engine", has the measurements.
//!
//! A call is all or nothing: inputs are checked for every lane before any
//! lane steps, and the lanes step into a second buffer of states that
//! replaces the first only when every lane succeeded. So a bad input, or a
//! lane whose physics fails mid-step ([`SimError::LoadTooLarge`], ...),
//! leaves every lane's state as it was before the call, and the error of the
//! lowest failing lane is returned as [`SimError::Lane`]. The price is one
//! copy of each lane's state per call (a bulk copy per block: 5-7 % of a
//! lockstep [`Batch::step`] of dead weights, docs/PERFORMANCE.md; once per
//! call of [`Batch::run_scheduled`], whatever its number of steps).

use rayon::prelude::*;

use crate::engine::{Inputs, SimState, Simulator, check_communication_step};
use crate::error::SimError;
use crate::record::Sample;

/// Lanes per parallel task: enough that the task (~5-50 us of stepping)
/// outweighs rayon's scheduling (~1 us).
pub const BLOCK_LANES: usize = 256;

/// Most lanes in one batch (each lane holds its compiled simulator, a few
/// kilobytes).
pub const MAX_LANES: usize = 1_000_000;

/// The lane-count rule, 1 to [`MAX_LANES`] lanes ([`Batch::new`], and a
/// front end before it builds the lanes' simulators): `n` is the count,
/// `None` when the caller's number is no `usize` at all (a negative or
/// huge Python int), `shown` the number as the caller gave it.
pub fn check_lane_count(n: Option<usize>, shown: impl ToString) -> Result<usize, SimError> {
    match n {
        Some(n) if (1..=MAX_LANES).contains(&n) => Ok(n),
        _ => Err(SimError::invalid(
            "lanes",
            shown,
            format!("a batch has 1 to {MAX_LANES} lanes"),
        )),
    }
}

/// The lane-index rule of a batch of `lanes` lanes ([`Batch::reset_lanes`]):
/// `i` the index, `None` when the caller's number is no `usize` at all (a
/// negative Python int: lanes are not counted from the end), `shown` the
/// number as the caller gave it.
pub fn check_lane_index(
    i: Option<usize>,
    shown: impl ToString,
    lanes: usize,
) -> Result<usize, SimError> {
    match i {
        Some(i) if i < lanes => Ok(i),
        _ => Err(SimError::invalid(
            "lanes",
            shown,
            format!("lane indices run from 0 to {}", lanes.saturating_sub(1)),
        )),
    }
}

/// Lanes stepped in lockstep. See the module docs.
///
/// ```
/// use smact_sim::{Batch, Inputs, ScenarioDoc, Simulator};
/// let text = r#"
///     [actuator]
///     preset = "thesis-prototype"
///     [load]
///     kind = "constant-force"
///     force_n = 3.0
///     [input]
///     kind = "off"
///     [time]
///     duration_s = 1.0
///     step_s = 1e-3
/// "#;
/// // Three actuators lifting 2, 3 and 4 N.
/// let lanes = [2.0, 3.0, 4.0].map(|f| {
///     let mut doc = ScenarioDoc::parse(text).unwrap();
///     doc.set_assignment(&format!("load.force_n={f}")).unwrap();
///     Simulator::new(&doc.scenario().unwrap()).unwrap()
/// });
/// let mut batch = Batch::new(lanes.to_vec())?;
/// // Every lane at 6 A for 0.5 s.
/// let inputs = vec![Inputs::current(6.0); batch.lanes()];
/// for _ in 0..500 {
///     batch.step(&inputs)?;
/// }
/// let c: Vec<f64> = (0..3).map(|i| batch.sample(i).actuators[0].contraction_mm).collect();
/// // A heavier load stretched the cold (Martensite) fibers further, so
/// // heating them to Austenite recovers more stroke.
/// assert!(0.0 < c[0] && c[0] < c[1] && c[1] < c[2], "{c:?}");
/// # Ok::<(), smact_sim::SimError>(())
/// ```
#[derive(Clone, Debug)]
pub struct Batch {
    sims: Vec<Simulator>,
    states: Vec<SimState>,
    /// The states a call steps (copied from `states` block by block,
    /// swapped in when every lane succeeded): the all-or-nothing buffer.
    /// After a successful call it holds the states before it.
    next: Vec<SimState>,
    /// Whether `next` holds the states before the last call ([`Batch::undo`]).
    undoable: bool,
    parallel: bool,
}

impl Batch {
    /// A batch of the given simulators, each at its initial state. They must
    /// share the shape of their inputs (all single actuators, or all pairs)
    /// and the time grid (`time.step_s`, `time.duration_s`): lanes step
    /// together. 1 to [`MAX_LANES`] lanes.
    pub fn new(sims: Vec<Simulator>) -> Result<Self, SimError> {
        check_lane_count(Some(sims.len()), sims.len())?;
        let first = &sims[0];
        for (i, s) in sims.iter().enumerate().skip(1) {
            let same = |field: &str, a: f64, b: f64| {
                if a == b {
                    Ok(())
                } else {
                    Err(lane_error(
                        i,
                        SimError::invalid(
                            field,
                            b,
                            format!("must equal lane 0's {a}: the lanes step on one time grid"),
                        ),
                    ))
                }
            };
            same("time.step_s", first.step_s(), s.step_s())?;
            same("time.duration_s", first.duration_s(), s.duration_s())?;
            if s.actuator_count() != first.actuator_count() {
                return Err(lane_error(
                    i,
                    SimError::invalid(
                        "load.kind",
                        if s.actuator_count() == 2 {
                            "antagonist"
                        } else {
                            "a single actuator's load"
                        },
                        "every lane must be a single actuator, or every lane an antagonistic pair \
                         (their inputs differ)",
                    ),
                ));
            }
        }
        let states = initial_states(&sims)?;
        Ok(Batch {
            undoable: false,
            next: states.clone(),
            states,
            sims,
            parallel: true,
        })
    }

    /// The same batch stepped on the calling thread only (`false`) or on
    /// rayon's pool (`true`, the default). Results are identical.
    pub fn with_parallel(mut self, parallel: bool) -> Self {
        self.parallel = parallel;
        self
    }

    /// Number of lanes.
    pub fn lanes(&self) -> usize {
        self.sims.len()
    }

    /// The lanes' simulators.
    pub fn simulators(&self) -> &[Simulator] {
        &self.sims
    }

    /// The lanes' states.
    pub fn states(&self) -> &[SimState] {
        &self.states
    }

    /// Restores states saved from [`Batch::states`] (one per lane).
    pub fn set_states(&mut self, states: &[SimState]) -> Result<(), SimError> {
        self.check_len("states", states.len())?;
        self.states.copy_from_slice(states);
        self.undoable = false;
        Ok(())
    }

    /// Every lane back to its initial state.
    pub fn reset(&mut self) -> Result<(), SimError> {
        self.states = initial_states(&self.sims)?;
        self.undoable = false;
        Ok(())
    }

    /// Takes back the last successful stepping call (every lane to its
    /// state before it; the all-or-nothing buffer holds them, so this
    /// copies nothing): for a front end whose own check after the call
    /// fails (Python's warning raised as an error). Returns whether there
    /// was a call to take back; a second `undo`, or one after
    /// [`Batch::reset`], [`Batch::reset_lanes`] or [`Batch::set_states`],
    /// does nothing.
    pub fn undo(&mut self) -> bool {
        let was = self.undoable;
        if was {
            std::mem::swap(&mut self.states, &mut self.next);
            self.undoable = false;
        }
        was
    }

    fn reset_lane(&mut self, i: usize) -> Result<(), SimError> {
        self.states[i] = self.sims[i].initial_state().map_err(|e| lane_error(i, e))?;
        self.undoable = false;
        Ok(())
    }

    /// The given lanes back to their initial states (an episode's end in a
    /// vectorised environment); the others are untouched. Lanes then differ
    /// in time, which lockstep allows: each steps from its own time.
    pub fn reset_lanes(&mut self, lanes: &[usize]) -> Result<(), SimError> {
        for &i in lanes {
            check_lane_index(Some(i), i, self.lanes())?;
        }
        lanes.iter().try_for_each(|&i| self.reset_lane(i))
    }

    /// What lane `lane` measures now ([`Simulator::sample`]). Panics if
    /// `lane >= lanes()`.
    pub fn sample(&self, lane: usize) -> Sample {
        self.sims[lane].sample(&self.states[lane])
    }

    /// One step of the time grid for every lane with its own inputs held
    /// over the step ([`Simulator::step_with_inputs`]): `inputs[i]` for lane
    /// `i`. Every lane's inputs are checked first.
    pub fn step(&mut self, inputs: &[Inputs]) -> Result<(), SimError> {
        self.check_reach(|sim, s| (sim.step_s(), ("time_s", s.time_s)))?;
        self.check_inputs(inputs)?;
        self.each(|i, sim, s| sim.step_with_checked_inputs(s, inputs[i]))
    }

    /// One step for every lane with its scenario's own input (schedule or
    /// controller, [`Simulator::step`]).
    pub fn step_scheduled(&mut self) -> Result<(), SimError> {
        self.each(|_, sim, s| sim.step(s))
    }

    /// `steps` steps of every lane with its own input, as many
    /// [`Batch::step_scheduled`] calls, but each block of lanes takes all
    /// its steps before the next block starts (lanes do not interact, so
    /// the states are the same bit for bit): each lane's simulator stays in
    /// cache for the whole run instead of the batch being swept once per
    /// step. On an error no lane has moved (all or nothing, as every call).
    pub fn run_scheduled(&mut self, steps: u64) -> Result<(), SimError> {
        // Bounded as a run is (10^15 steps asked for ran on for ever).
        self.check_reach(|sim, _| (steps as f64 * sim.step_s(), ("steps", steps as f64)))?;
        self.each(|_, sim, s| {
            for _ in 0..steps {
                sim.step(s)?;
            }
            Ok(())
        })
    }

    /// A communication step of `h_s` seconds for every lane with its inputs
    /// held ([`Simulator::advance`]).
    pub fn advance(&mut self, inputs: &[Inputs], h_s: f64) -> Result<(), SimError> {
        check_communication_step(h_s)?;
        self.check_reach(|_, _| (h_s, ("h_s", h_s)))?;
        self.check_inputs(inputs)?;
        self.each(|i, sim, s| sim.advance_checked(s, inputs[i], h_s))
    }

    fn check_len(&self, what: &str, n: usize) -> Result<(), SimError> {
        if n == self.lanes() {
            Ok(())
        } else {
            Err(SimError::invalid(
                what,
                format!("{n} entries"),
                format!("needs one entry per lane ({})", self.lanes()),
            ))
        }
    }

    /// [`Simulator::check_reach`] of every lane, before any lane steps:
    /// `step(lane's simulator, lane's state)` is the step's length, s, and
    /// what the caller asked (field, value) for the refusal.
    fn check_reach<'a>(
        &self,
        step: impl Fn(&Simulator, &SimState) -> (f64, (&'a str, f64)),
    ) -> Result<(), SimError> {
        for (i, (sim, s)) in self.sims.iter().zip(&self.states).enumerate() {
            let (h_s, asked) = step(sim, s);
            sim.check_reach(s, h_s, asked)
                .map_err(|e| lane_error(i, e))?;
        }
        Ok(())
    }

    fn check_inputs(&self, inputs: &[Inputs]) -> Result<(), SimError> {
        self.check_len("inputs", inputs.len())?;
        for (i, (sim, inp)) in self.sims.iter().zip(inputs).enumerate() {
            sim.check_inputs(inp).map_err(|e| lane_error(i, e))?;
        }
        Ok(())
    }

    /// Runs `f(lane, simulator, state)` on a copy of every lane's state, in
    /// parallel blocks, and keeps the copies only if every lane succeeded;
    /// otherwise the states are unchanged and the error is the lowest
    /// failing lane's.
    fn each<F>(&mut self, f: F) -> Result<(), SimError>
    where
        F: Fn(usize, &Simulator, &mut SimState) -> Result<(), SimError> + Sync,
    {
        type Block<'a> = (
            usize,
            ((&'a [Simulator], &'a [SimState]), &'a mut [SimState]),
        );
        let block = |(b, ((sims, states), next)): Block<'_>| {
            let base = b * BLOCK_LANES;
            let mut first = None;
            // One bulk copy of the block's states (faster than lane by lane).
            next.copy_from_slice(states);
            for (j, (sim, n)) in sims.iter().zip(next.iter_mut()).enumerate() {
                if let Err(e) = f(base + j, sim, n)
                    && first.is_none()
                {
                    first = Some((base + j, e));
                }
            }
            first
        };
        let failed = if self.parallel && self.sims.len() > BLOCK_LANES {
            self.sims
                .par_chunks(BLOCK_LANES)
                .zip(self.states.par_chunks(BLOCK_LANES))
                .zip(self.next.par_chunks_mut(BLOCK_LANES))
                .enumerate()
                .filter_map(block)
                .min_by_key(|(i, _)| *i)
        } else {
            self.sims
                .chunks(BLOCK_LANES)
                .zip(self.states.chunks(BLOCK_LANES))
                .zip(self.next.chunks_mut(BLOCK_LANES))
                .enumerate()
                .filter_map(block)
                .min_by_key(|(i, _)| *i)
        };
        match failed {
            None => {
                std::mem::swap(&mut self.states, &mut self.next);
                self.undoable = true;
                Ok(())
            }
            Some((i, e)) => {
                // `next` holds this call's partial steps now, not the
                // states before the last call.
                self.undoable = false;
                Err(lane_error(i, e))
            }
        }
    }
}

/// Every lane's initial state (an error names its lane).
fn initial_states(sims: &[Simulator]) -> Result<Vec<SimState>, SimError> {
    sims.iter()
        .enumerate()
        .map(|(i, s)| s.initial_state().map_err(|e| lane_error(i, e)))
        .collect()
}

fn lane_error(lane: usize, e: SimError) -> SimError {
    SimError::Lane {
        lane,
        source: Box::new(e),
    }
}

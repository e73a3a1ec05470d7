//! Life limits of an actuator wire: a fatigue table of the largest stress and
//! the largest recoverable strain a wire may be cycled at for a number of
//! thermal actuation (heat-cool) cycles, the limits for a given number of
//! cycles and the expected life of a working point.
//!
//! ## The model
//! A [`FatigueTable`] is a list of points `(N_i, sigma_i, eps_i)`: cycles,
//! largest stress (MPa) and largest recoverable strain, with `N_i` strictly
//! increasing and `sigma_i`, `eps_i` non-increasing (more cycles never allow
//! more). Between two points each limit is a straight line in
//! `u = log10(N)` (a straight line on the usual semi-logarithmic life plot):
//!
//! `L(N) = L_i + (L_{i+1} - L_i) * (log10 N - log10 N_i) / (log10 N_{i+1} - log10 N_i)`.
//!
//! * [`FatigueTable::limits`]`(N)` evaluates both lines. Below the first point
//!   (`N < N_0`) it returns the first point's limits (a wire allowed
//!   `sigma_0` for `N_0` cycles is allowed it for fewer: conservative, and
//!   the table says nothing more). Beyond the last point it is an **error**:
//!   holding the last point's limits for more cycles than the data cover
//!   would not be conservative, so the caller must choose.
//! * [`FatigueTable::life`]`(sigma, eps)` inverts the lines: for each
//!   quantity the largest `N` whose limit still admits the working value
//!   (`sup {N : L(N) >= x}`, log-interpolated), and the smaller of the two
//!   (stress and strain both have to hold). A working point within the last
//!   point's limits is [`Life::Beyond`] ("more than 1e6 cycles"), one
//!   outside the first point's limits is [`Life::Below`].
//! * Round trip: for `Life::Cycles(n) = life(sigma, eps)`, `limits(n)` admits
//!   the working point, with equality in the quantity that governs (where
//!   its line is strictly decreasing).
//!
//! ## The data
//! [`FatigueTable::flexinol`] is the shipped table for Dynalloy Flexinol
//! (`data/flexinol-fatigue.toml`, whose header cites each number):
//!
//! | cycles | stress MPa | strain | |
//! |---|---|---|---|
//! | 1   | 600 (judged)     | 0.08 (published) | SAES SmartFlex max force; SMA Inc. / Jameco "8 % for a few cycles" |
//! | 1e2 | 457 (judged)     | 0.06 (published) | log-line; SMA Inc. "100 cycles 6 %" |
//! | 1e5 | 243 (judged)     | 0.04 (published) | log-line; SMA Inc. "100,000 cycles 4 %" |
//! | 1e6 | 172 (published)  | 0.035 (judged)   | Dynalloy 25 ksi "million cycle" stress; Jameco 3-5 % for millions |
//!
//! Published: the 172 MPa million-cycle stress (Dynalloy, quoted by
//! musclewires.com and nitinolactuators.com) and the strains 8 %, 6 %, 4 % at
//! 1, 100 and 100,000 cycles (SMA Inc.'s NiTi Smart Sheet; Jameco's Flexinol
//! FAQ for the 8 %). Engineering judgement: the 600 MPa one-cycle stress
//! (SAES SmartFlex's "max force", another vendor's wire, no cycle count
//! given), the 457 and 243 MPa on the log-line between 600 and 172, and the
//! 3.5 % million-cycle strain (Jameco's "3 to 5 %" for millions, capped by
//! the 4 % at 1e5). Nothing is claimed beyond 1e6 cycles. docs/MODEL-life.md
//! has the quotes and the limits of such a table (functional against
//! structural fatigue, the dependence on stress *and* strain together,
//! overheating).
//!
//! ```
//! use smact_fiber::fatigue::{FatigueTable, Life};
//! let t = FatigueTable::flexinol();
//! let l = t.limits(1.0e6)?;
//! assert_eq!((l.stress_mpa, l.strain), (172.0, 0.035));
//! // 150 MPa and 3 % are inside the million-cycle limits.
//! assert_eq!(t.life(150.0, 0.03), Life::Beyond { last_cycles: 1.0e6 });
//! assert!(t.limits(1.0e7).is_err()); // beyond the data
//! # Ok::<(), smact_fiber::FiberError>(())
//! ```

use std::fmt;

use serde::{Deserialize, Serialize};

use crate::error::FiberError;
use crate::range::show;

/// The shipped Flexinol fatigue table, TOML with its sources in the header.
pub const FLEXINOL_FATIGUE_TOML: &str = include_str!("../data/flexinol-fatigue.toml");

/// One point of a fatigue table (key `[[fatigue.points]]` in a material file).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FatiguePoint {
    /// Number of thermal actuation cycles, at least 1.
    pub cycles: f64,
    /// Largest stress the wire may see over a cycle for this life, MPa.
    pub stress_mpa: f64,
    /// Largest recoverable strain (from the memorised length) the wire may be
    /// cycled at for this life, dimensionless (0 to 0.2).
    pub strain: f64,
}

/// A material's fatigue table: points monotone in cycles (the `[fatigue]`
/// table of a material file). Build one with [`FatigueTable::new`],
/// [`FatigueTable::from_toml_str`] or [`FatigueTable::flexinol`]; all
/// validate. The interpolation is in the module docs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FatigueTable {
    /// Where the numbers come from (free text, optional).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    /// The points, cycles strictly increasing, stress and strain non-increasing.
    pub points: Vec<FatiguePoint>,
}

/// The limits of a wire for a number of cycles.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Limits {
    /// Largest stress, MPa.
    pub stress_mpa: f64,
    /// Largest recoverable strain, dimensionless.
    pub strain: f64,
}

/// Expected life of a working point, in thermal actuation cycles.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Life {
    /// Outside even the first point's limits: fewer than `first_cycles`
    /// cycles (the table gives no number).
    Below {
        /// Cycles of the table's first point.
        first_cycles: f64,
    },
    /// About this many cycles (between the first and the last point).
    Cycles(f64),
    /// Within the last point's limits: at least `last_cycles` cycles (the
    /// table gives no upper number).
    Beyond {
        /// Cycles of the table's last point.
        last_cycles: f64,
    },
}

impl Life {
    /// The number of cycles, when the table gives one (`None` for
    /// [`Life::Below`] and [`Life::Beyond`]).
    pub fn cycles(&self) -> Option<f64> {
        match *self {
            Life::Cycles(n) => Some(n),
            _ => None,
        }
    }

    /// Whether this life is known to reach `required` cycles: `Cycles(n)`
    /// for `n >= required`, `Beyond` for `required` up to the table's last
    /// point (beyond it the table cannot tell, so no); `Below` never.
    ///
    /// ```
    /// use smact_fiber::fatigue::Life;
    /// assert!(Life::Cycles(2.0e5).meets(1.0e5));
    /// assert!(Life::Beyond { last_cycles: 1.0e6 }.meets(1.0e6));
    /// assert!(!Life::Beyond { last_cycles: 1.0e6 }.meets(1.0e7));
    /// ```
    pub fn meets(&self, required: f64) -> bool {
        match *self {
            Life::Below { .. } => false,
            Life::Cycles(n) => n >= required,
            Life::Beyond { last_cycles } => required <= last_cycles,
        }
    }

    /// The shorter of two lives (`Below` < `Cycles` < `Beyond`).
    pub fn min(self, other: Life) -> Life {
        fn rank(l: &Life) -> (u8, f64) {
            match *l {
                Life::Below { .. } => (0, 0.0),
                Life::Cycles(n) => (1, n),
                Life::Beyond { .. } => (2, 0.0),
            }
        }
        if rank(&other) < rank(&self) {
            other
        } else {
            self
        }
    }
}

/// A cycle count as text: whole numbers below 10,000 as they are (`100`),
/// others in exponent form (`1e6`, `3.2e5`).
fn cycles_text(n: f64) -> String {
    if n < 1e4 && n.fract() == 0.0 {
        format!("{n}")
    } else {
        let s = format!("{n:.1e}");
        s.replace(".0e", "e")
    }
}

impl fmt::Display for Life {
    /// `about 3.2e5 cycles`, `more than 1e6 cycles`, `fewer than 1 cycles`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Life::Below { first_cycles } => write!(
                f,
                "fewer than {} cycles (outside the table's first limits)",
                cycles_text(first_cycles)
            ),
            Life::Cycles(n) => write!(f, "about {} cycles", cycles_text(n)),
            Life::Beyond { last_cycles } => write!(
                f,
                "more than {} cycles (within the table's last limits)",
                cycles_text(last_cycles)
            ),
        }
    }
}

impl FatigueTable {
    /// A validated table.
    pub fn new(points: Vec<FatiguePoint>, source: Option<String>) -> Result<Self, FiberError> {
        let t = FatigueTable { source, points };
        t.validate()?;
        Ok(t)
    }

    /// The shipped Dynalloy Flexinol table (`data/flexinol-fatigue.toml`; the
    /// sources and what is judged are in the module docs). Parsed once per
    /// process: the default of every material without a table, asked for by
    /// every Monte Carlo run and every flexinol preset.
    pub fn flexinol() -> Self {
        static FLEXINOL: std::sync::LazyLock<FatigueTable> = std::sync::LazyLock::new(|| {
            FatigueTable::from_toml_str(FLEXINOL_FATIGUE_TOML)
                .expect("the shipped fatigue table is valid")
        });
        FLEXINOL.clone()
    }

    /// Parses and validates a table given on its own (keys `source` and
    /// `[[points]]`, as in `data/flexinol-fatigue.toml`). Errors name the
    /// key as it sits in a material file (`fatigue.points[2].strain`).
    pub fn from_toml_str(text: &str) -> Result<Self, FiberError> {
        let t: FatigueTable = crate::toml_path::from_str(text).map_err(FiberError::Parse)?;
        t.validate()?;
        Ok(t)
    }

    /// The table as TOML that [`FatigueTable::from_toml_str`] reads back.
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).expect("a fatigue table always serialises")
    }

    /// Checks every point; the first violation is returned, naming its key
    /// path (`fatigue.points[i].field`, `i` counted from 0), the value and
    /// what is allowed.
    pub fn validate(&self) -> Result<(), FiberError> {
        if self.points.is_empty() {
            return Err(FiberError::Missing {
                field: "fatigue.points".into(),
                detail: "a fatigue table needs at least one point (cycles, stress_mpa, strain)"
                    .into(),
            });
        }
        for (i, p) in self.points.iter().enumerate() {
            let key = |f: &str| format!("fatigue.points[{i}].{f}");
            if !(p.cycles.is_finite() && p.cycles >= 1.0) {
                return Err(FiberError::invalid(
                    &key("cycles"),
                    p.cycles,
                    "must be a finite number of cycles, at least 1",
                ));
            }
            if !(p.stress_mpa.is_finite() && p.stress_mpa > 0.0 && p.stress_mpa <= 1e4) {
                return Err(FiberError::invalid(
                    &key("stress_mpa"),
                    p.stress_mpa,
                    "must be a positive stress of at most 10000 MPa (NiTi wire breaks near 1000-1500 MPa)",
                ));
            }
            if !(p.strain.is_finite() && p.strain > 0.0 && p.strain < 0.2) {
                return Err(FiberError::invalid(
                    &key("strain"),
                    p.strain,
                    "must be between 0 and 0.2 (NiTi recovers up to about 0.08)",
                ));
            }
            if i == 0 {
                continue;
            }
            let q = &self.points[i - 1];
            if p.cycles <= q.cycles {
                return Err(FiberError::invalid(
                    &key("cycles"),
                    p.cycles,
                    format!(
                        "must be above fatigue.points[{}].cycles = {}: points go in increasing cycles",
                        i - 1,
                        show(q.cycles)
                    ),
                ));
            }
            if p.stress_mpa > q.stress_mpa {
                return Err(FiberError::invalid(
                    &key("stress_mpa"),
                    p.stress_mpa,
                    format!(
                        "must be at most fatigue.points[{}].stress_mpa = {} MPa (at {} cycles): \
                         more cycles cannot allow more stress",
                        i - 1,
                        show(q.stress_mpa),
                        show(q.cycles)
                    ),
                ));
            }
            if p.strain > q.strain {
                return Err(FiberError::invalid(
                    &key("strain"),
                    p.strain,
                    format!(
                        "must be at most fatigue.points[{}].strain = {} (at {} cycles): \
                         more cycles cannot allow more strain",
                        i - 1,
                        show(q.strain),
                        show(q.cycles)
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The first point (fewest cycles).
    pub fn first(&self) -> &FatiguePoint {
        &self.points[0]
    }

    /// The last point (most cycles).
    pub fn last(&self) -> &FatiguePoint {
        &self.points[self.points.len() - 1]
    }

    /// The limits for `cycles` cycles, log-interpolated (module docs). Below
    /// the first point: the first point's limits. Errors: `cycles` not a
    /// finite number of at least 1, or beyond the last point (the table has
    /// no data there).
    ///
    /// ```
    /// let t = smact_fiber::fatigue::FatigueTable::flexinol();
    /// // Halfway between 1e5 and 1e6 in log10: (243+172)/2 MPa, (0.04+0.035)/2.
    /// let l = t.limits(10f64.powf(5.5))?;
    /// assert!((l.stress_mpa - 207.5).abs() < 1e-9 && (l.strain - 0.0375).abs() < 1e-12);
    /// # Ok::<(), smact_fiber::FiberError>(())
    /// ```
    pub fn limits(&self, cycles: f64) -> Result<Limits, FiberError> {
        if !(cycles.is_finite() && cycles >= 1.0) {
            return Err(FiberError::invalid(
                "cycles",
                cycles,
                "must be a finite number of cycles, at least 1",
            ));
        }
        let p = &self.points;
        let last = self.last();
        if cycles > last.cycles {
            return Err(FiberError::invalid(
                "cycles",
                cycles,
                format!(
                    "is beyond the fatigue table, whose last point is {} cycles ({} MPa, strain {}): \
                     it gives no limits for more cycles",
                    cycles_text(last.cycles),
                    last.stress_mpa,
                    last.strain
                ),
            ));
        }
        if cycles <= p[0].cycles {
            return Ok(Limits {
                stress_mpa: p[0].stress_mpa,
                strain: p[0].strain,
            });
        }
        // The segment [N_i, N_{i+1}] holding `cycles` (N_0 < cycles <= N_last).
        let i = p
            .windows(2)
            .position(|w| cycles <= w[1].cycles)
            .expect("cycles lies within the table");
        let (a, b) = (&p[i], &p[i + 1]);
        if cycles == b.cycles {
            return Ok(Limits {
                stress_mpa: b.stress_mpa,
                strain: b.strain,
            });
        }
        let t = (cycles.log10() - a.cycles.log10()) / (b.cycles.log10() - a.cycles.log10());
        Ok(Limits {
            stress_mpa: a.stress_mpa + t * (b.stress_mpa - a.stress_mpa),
            strain: a.strain + t * (b.strain - a.strain),
        })
    }

    /// Expected life at a working point: the shorter of
    /// [`FatigueTable::life_stress`] and [`FatigueTable::life_strain`].
    pub fn life(&self, stress_mpa: f64, strain: f64) -> Life {
        self.life_stress(stress_mpa).min(self.life_strain(strain))
    }

    /// Life allowed by the stress alone (`sup {N : sigma_lim(N) >= stress}`).
    /// A NaN stress gives [`Life::Below`] (nothing is known of it).
    pub fn life_stress(&self, stress_mpa: f64) -> Life {
        self.inverse(stress_mpa, |p| p.stress_mpa)
    }

    /// Life allowed by the strain alone (`sup {N : eps_lim(N) >= strain}`).
    /// A NaN strain gives [`Life::Below`].
    pub fn life_strain(&self, strain: f64) -> Life {
        self.inverse(strain, |p| p.strain)
    }

    fn inverse(&self, x: f64, value: impl Fn(&FatiguePoint) -> f64) -> Life {
        let p = &self.points;
        let (first, last) = (self.first(), self.last());
        if x.is_nan() || x > value(first) {
            return Life::Below {
                first_cycles: first.cycles,
            };
        }
        if x <= value(last) {
            return Life::Beyond {
                last_cycles: last.cycles,
            };
        }
        // value(first) >= x > value(last): the last point still admitting x
        // starts a segment whose end does not, so the segment falls strictly.
        let i = (0..p.len() - 1)
            .rev()
            .find(|&i| value(&p[i]) >= x)
            .expect("the first point admits x");
        let (a, b) = (&p[i], &p[i + 1]);
        let (va, vb) = (value(a), value(b));
        let t = (va - x) / (va - vb);
        let (ua, ub) = (a.cycles.log10(), b.cycles.log10());
        Life::Cycles(10f64.powf(ua + t * (ub - ua)).clamp(a.cycles, b.cycles))
    }
}

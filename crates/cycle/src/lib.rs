//! Couples the valve-train contact history to the line-contact EHL solvers over a cam cycle.
//! No I/O.
//!
//! For each cam angle θ (from the nose; paper axis φ = θ + 90°) of the lift event, the
//! valve train ([`valvetrain`]) gives the load per unit length w, the reduced radius R and the
//! entrainment and sliding speeds u_e, u_s (time t = (θ − θ_first)/ω). Three film predictions
//! are set side by side (`docs/formulation.md` §12):
//!
//! 1. **transient**: [`ehl::solve_transient`] through the angles as time levels, the squeeze
//!    term `∂(ρh)/∂t` included (BDF2), starting from the steady solution at the first angle;
//! 2. **quasi-steady**: [`ehl::solve_quasi_steady`], the steady problem at each angle's
//!    instantaneous conditions (no solution where u_e = 0: reported as `None`);
//! 3. **formulas**: paper Eq. (26) (Pan & Hamrock 1989 minimum film, the paper's
//!    "Dowson–Hamrock") and Dowson–Higginson, with |u_e|.
//!
//! At every angle the transient (and quasi-steady) film also gives its friction: viscous
//! traction, with rough surfaces the asperity load (carried inside the EHL solve) and the
//! boundary friction, the camshaft torque, the flash temperatures and the inlet thermal factor,
//! and over the revolution the energy lost ([`friction`], `docs/formulation.md` §17).
//!
//! # Angle grid and contact
//! With mechanical lash (`lifter_preload_n = 0`) the base circle carries no load, so the study
//! covers the lift event `[opening, closing]` of the lift law, both ends included (whether an
//! end angle carries load is the valve train's `in_event`: in floating point the grid's ends
//! usually fall just inside the event and carry the spring preload). With a lifter preload
//! the base circle is loaded and the study covers the whole revolution `θ ∈ [−180°, 180°]`.
//! Angles without load are listed in [`CycleResult::no_contact_theta_deg`] and get no film. A
//! follower that separates (load ≤ 0 inside the event) stops the run with
//! [`CycleError::Separation`], which gives the angles and carries the contact history that
//! shows the separation.
//!
//! # Numerical error
//! With [`CycleOptions::error_estimate`] the transient and quasi-steady solves are repeated on
//! the companion grid of half the intervals, and each angle carries the estimated
//! discretisation error of its films ([`FilmError`]: the two-grid grid-convergence index).
//!
//! # Work and progress
//! The quasi-steady solves, the transient run and the companion runs are independent: they
//! run on their own threads.
//! Both the quasi-steady solves and the transient run report each level as it finishes
//! ([`ehl::solve_quasi_steady_observed`], [`ehl::solve_transient_observed`]).

pub mod friction;

use ehl::{EhlError, Lubricant, StepResult, TimeLevel, TransientOptions, formulas};
pub use friction::{ContactFriction, FrictionOptions, FrictionRow, Roughness};
use std::time::Instant;
use thiserror::Error;
use valvetrain::torque::{CamGeometry, RevolutionEnergy};
use valvetrain::{AngleGrid, ContactHistory, ContactRow, ValveTrain, ValveTrainError};

pub use ehl::transient::Profile;

/// Why a cycle could not be computed.
#[derive(Debug, Error)]
pub enum CycleError {
    /// The valve-train model failed.
    #[error("valve train: {0}")]
    ValveTrain(#[from] ValveTrainError),
    /// The follower leaves the cam.
    #[error("the follower separates from the cam at θ = {ranges_theta_deg:?} deg (from the nose)")]
    Separation {
        /// Separation ranges `[from, to]`, degrees from the nose.
        ranges_theta_deg: Vec<[f64; 2]>,
        /// The contact history over the whole angle grid, with the negative loads as computed.
        history: Box<ContactHistory>,
    },
    /// No angle of the grid has contact load.
    #[error("no cam angle carries load: nothing to lubricate")]
    NoContact,
    /// An angle's contact gives a dimensionless group outside the range the EHL solver can
    /// represent (`ehl::derived::ContactGroups::check`): found before anything is solved.
    #[error(
        "at θ = {theta_deg:.3} deg the contact (w = {load_per_length:?} N/m, R = {radius:?} m, \
         u_e = {u_e:?} m/s) gives {group} = {value:?}, outside the range the solver can \
         represent (each group within 1e-100..1e100)"
    )]
    GroupOutOfRange {
        /// Angle, degrees from the nose.
        theta_deg: f64,
        /// The group, in words.
        group: &'static str,
        /// Its value.
        value: f64,
        /// Load per unit length there (N/m).
        load_per_length: f64,
        /// Reduced radius there (m).
        radius: f64,
        /// Entrainment speed there (m/s).
        u_e: f64,
    },
    /// The surface roughness is invalid.
    #[error("surfaces: {0}")]
    Friction(#[source] EhlError),
    /// The transient solver failed at an angle; the rows before it are kept.
    #[error("transient EHL failed at θ = {theta_deg:.3} deg: {source}")]
    Transient {
        /// Angle of the failure, degrees from the nose.
        theta_deg: f64,
        /// Relative residual reached at the failed angle, when the solver reports one.
        residual: Option<f64>,
        /// Rows computed before the failure.
        partial: Box<CycleResult>,
        /// The solver's error.
        #[source]
        source: EhlError,
    },
}

/// Options of a cycle study.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleOptions {
    /// Camshaft speed (rpm).
    pub rpm: f64,
    /// Cam angle step (degrees).
    pub step_deg: f64,
    /// Transient (and quasi-steady) solver options. `profiles_at` is set from
    /// `profiles_at_theta_deg`; `keep_all_profiles` keeps every level's profile.
    pub ehl: TransientOptions,
    /// Reduced modulus E′ (Pa).
    pub e_prime: f64,
    /// Angles (deg from the nose) whose transient profiles are kept, each mapped to the nearest
    /// angle in contact.
    pub profiles_at_theta_deg: Vec<f64>,
    /// Run the quasi-steady solves (default true; off: `steady` is `None` everywhere and the
    /// failures list is empty).
    pub quasi_steady: bool,
    /// Estimate each angle's discretisation error from a companion run on the grid with half
    /// the intervals (default true; see [`FilmError`]).
    pub error_estimate: bool,
    /// Surfaces, rheology and losses of the friction study ([`friction`]).
    pub friction: FrictionOptions,
}

/// The estimated discretisation error of an angle's films (m): Roache's grid-convergence
/// index for two grids, `GCI = F_s |f_N − f_{N/2}| / (r^p − 1)`, with the safety factor
/// `F_s = 3` of a two-grid study, the refinement ratio `r = 2` and the scheme's order `p = 2`,
/// that is `|f_N − f_{N/2}|`: the film on the run's grid against the film on the companion
/// grid of half the intervals, same domains and steps (Roache 1994, *J. Fluids Eng.* 116,
/// 405–413). An estimate of the error band, not a bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilmError {
    /// Of the minimum film (m).
    pub h_min_m: f64,
    /// Of the central film (m).
    pub h_central_m: f64,
}

impl FilmError {
    /// The estimate from the run's result `fine` and the companion's `coarse`.
    pub fn between(fine: &StepResult, coarse: &StepResult) -> Self {
        Self {
            h_min_m: (fine.h_min - coarse.h_min).abs(),
            h_central_m: (fine.h_central - coarse.h_central).abs(),
        }
    }
}

/// The companion grid of a run on `nodes`: half the intervals, `(nodes − 1)/2 + 1`.
pub fn companion_nodes(nodes: usize) -> usize {
    (nodes - 1) / 2 + 1
}

/// A quasi-steady solve that failed at one angle (the transient run goes on).
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyFailure {
    /// θ from the nose (deg).
    pub theta_deg: f64,
    /// The solver's error (for `u_e = 0`: an invalid parameter, there is no steady film).
    pub error: EhlError,
}

/// Default cam-angle step (deg): with [`DEFAULT_NODES`], the paper's transient minimum films
/// are within 0.95 % (flat) and 1.2 % (roller) at every angle, 0.08 % and 0.03 % in the
/// median, of a run with four times the grid intervals, half the step and of the sub-steps
/// and flooded domains twice as wide (`docs/cycle.md`, the convergence study).
pub const DEFAULT_STEP_DEG: f64 = 0.5;
/// Default grid nodes: with [`DEFAULT_STEP_DEG`] (the figures there). 257 nodes are within
/// 1.8 % (flat); 513 keep the error estimate's companion run at 257 nodes, where the central
/// film is in its asymptotic range (`docs/cycle.md`, the convergence study).
pub const DEFAULT_NODES: usize = 513;

impl Default for CycleOptions {
    /// The resolution chosen by the convergence study (`docs/cycle.md`).
    fn default() -> Self {
        let mut ehl = TransientOptions::default();
        ehl.nodes = DEFAULT_NODES;
        Self {
            rpm: 3000.0,
            step_deg: DEFAULT_STEP_DEG,
            ehl,
            e_prime: ehl::contact::paper_e_prime(),
            profiles_at_theta_deg: Vec::new(),
            quasi_steady: true,
            error_estimate: true,
            friction: FrictionOptions::default(),
        }
    }
}

/// Progress of a run, reported through the callback of [`run_cycle_with`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Progress {
    /// The contact history is computed: `levels` angles in contact.
    History {
        /// Angles in contact (time levels of the EHL problem).
        levels: usize,
    },
    /// `done` of `total` quasi-steady levels solved.
    QuasiSteady {
        /// Levels solved so far.
        done: usize,
        /// Levels in all.
        total: usize,
    },
    /// `done` of `total` transient levels solved.
    TransientLevel {
        /// Levels solved so far.
        done: usize,
        /// Levels in all.
        total: usize,
    },
    /// The transient run finished (successfully or not) after `levels` levels.
    Transient {
        /// Levels computed.
        levels: usize,
    },
}

/// One cam angle of the study (SI units; `None`: no value, with the reason in the flags).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CycleRow {
    /// Index of the angle in [`CycleResult::history`].
    pub history_index: usize,
    /// θ from the nose (deg).
    pub theta_deg: f64,
    /// The paper's cam angle φ = θ + 90° (deg): lift opens at 30°, nose at 90° for Eq. (1).
    /// Written as the `angle_deg` column and keys of the outputs.
    pub phi_deg: f64,
    /// Time (s).
    pub time_s: f64,
    /// Normal contact load (N).
    pub contact_load_n: f64,
    /// Load per unit length (N/m).
    pub load_per_length: f64,
    /// Reduced radius (m).
    pub reduced_radius: f64,
    /// Entrainment speed (m/s).
    pub u_e: f64,
    /// Sliding speed (m/s).
    pub u_s: f64,
    /// Hamrock W* = w/(E′R).
    pub w_star: f64,
    /// Hamrock U* = η₀|u_e|/(E′R).
    pub u_star: f64,
    /// Moes M (infinite at u_e = 0: `None`).
    pub moes_m: Option<f64>,
    /// Moes L.
    pub moes_l: f64,
    /// Hertzian half-width (m).
    pub b_hertz: f64,
    /// Hertzian pressure (Pa).
    pub p_hertz: f64,
    /// Transient result.
    pub transient: StepResult,
    /// Quasi-steady result (`None`: no steady solution, e.g. u_e = 0, or the solver failed).
    pub steady: Option<StepResult>,
    /// Estimated discretisation error of the transient films (`None`: no estimate asked for,
    /// or the companion run stopped before this angle).
    pub transient_error: Option<FilmError>,
    /// Estimated discretisation error of the quasi-steady films (`None`: no steady solution,
    /// no estimate asked for, or the companion solve failed).
    pub steady_error: Option<FilmError>,
    /// Paper Eq. (26), Pan & Hamrock minimum film (m).
    pub h_min_formula: f64,
    /// Dowson–Higginson minimum film (m).
    pub h_min_dowson_higginson: f64,
    /// Friction, torque and temperatures of the transient film (`None`: the level's traction
    /// could not be evaluated).
    pub friction: Option<FrictionRow>,
    /// Friction of the quasi-steady film (`None`: no steady solution).
    pub steady_friction: Option<ContactFriction>,
}

/// The largest estimated relative error of the transient minimum film at which an angle is
/// called resolved ([`CycleRow::resolved`]).
pub const RESOLVED_ERROR: f64 = 0.05;

impl CycleRow {
    /// Whether the grid resolves the angle's contact: with an error estimate, its transient
    /// minimum film is within [`RESOLVED_ERROR`] by the estimate; without one, the grid meets
    /// the node counts of [`ehl::derived::resolution`] (a rule of thumb that is conservative
    /// for the long inlets of lightly loaded contacts).
    pub fn resolved(&self) -> bool {
        match self.transient_error {
            Some(e) => e.h_min_m <= RESOLVED_ERROR * self.transient.h_min,
            None => self.transient.resolution.adequate,
        }
    }
}

/// Work done by the solvers.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CycleStats {
    /// Angles of the grid.
    pub angles: usize,
    /// Angles in contact (time levels).
    pub levels: usize,
    /// Wall time of the contact history (s).
    pub history_s: f64,
    /// Wall time of the quasi-steady solves (s).
    pub quasi_steady_s: f64,
    /// Wall time of the transient run (s).
    pub transient_s: f64,
    /// Transient levels that did not reach the tolerance (kept, flagged `converged = false`).
    pub transient_not_converged: usize,
    /// Largest relative residual of a transient level.
    pub transient_max_residual: f64,
    /// Largest relative load error of a transient level.
    pub transient_max_load_error: f64,
    /// Solver cycles (multigrid cycles, or Newton passes) summed over the transient levels.
    pub transient_cycles: usize,
    /// Reference speed of the transient scaling (m/s).
    pub u_ref: f64,
}

/// The result of a cycle study for one follower and speed.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleResult {
    /// The valve-train history over the angle grid (all angles, with and without contact).
    pub history: ContactHistory,
    /// One row per angle in contact (computed so far, on a transient failure).
    pub rows: Vec<CycleRow>,
    /// Angles of the grid without contact load (deg from the nose).
    pub no_contact_theta_deg: Vec<f64>,
    /// Quasi-steady failures, one per angle whose steady solve failed.
    pub steady_failures: Vec<SteadyFailure>,
    /// Transient profiles kept (`level` indexes `rows`).
    pub profiles: Vec<Profile>,
    /// Solver statistics.
    pub stats: CycleStats,
    /// Energy lost per revolution and mean powers, from the transient films' torques (`None`:
    /// no geometry, a failed run, or an angle without friction).
    pub revolution: Option<RevolutionEnergy>,
}

impl CycleResult {
    /// Row with the smallest transient minimum film.
    pub fn min_transient(&self) -> Option<&CycleRow> {
        self.rows
            .iter()
            .min_by(|a, b| a.transient.h_min.total_cmp(&b.transient.h_min))
    }
    /// Row with the smallest quasi-steady minimum film (among those with a solution).
    pub fn min_steady(&self) -> Option<&CycleRow> {
        self.rows
            .iter()
            .filter(|r| r.steady.is_some())
            .min_by(|a, b| a.steady.unwrap().h_min.total_cmp(&b.steady.unwrap().h_min))
    }
    /// Row with the smallest Eq. (26) film.
    pub fn min_formula(&self) -> Option<&CycleRow> {
        self.rows
            .iter()
            .min_by(|a, b| a.h_min_formula.total_cmp(&b.h_min_formula))
    }
    /// Row with the smallest Dowson–Higginson film.
    pub fn min_dowson_higginson(&self) -> Option<&CycleRow> {
        self.rows.iter().min_by(|a, b| {
            a.h_min_dowson_higginson
                .total_cmp(&b.h_min_dowson_higginson)
        })
    }
    /// Smallest follower load in the event over the largest (a separation margin in [0, 1]).
    pub fn separation_margin(&self) -> f64 {
        let s = self.history.summary();
        if s.max_contact_load.0 > 0.0 {
            s.min_contact_load.0 / s.max_contact_load.0
        } else {
            0.0
        }
    }
}

/// The angle grid of a study: the lift event with mechanical lash, the whole revolution with a
/// lifter preload.
pub fn angle_grid(train: &ValveTrain, step_deg: f64) -> Result<AngleGrid, ValveTrainError> {
    let step = step_deg.to_radians();
    let counted = |count: f64| {
        if count.is_finite() && count <= valvetrain::MAX_GRID_ANGLES as f64 {
            Ok(count as usize)
        } else {
            Err(ValveTrainError::TooLarge {
                what: "angles of the cycle's grid",
                count,
                max: valvetrain::MAX_GRID_ANGLES,
            })
        }
    };
    if train.lifter_preload_n > 0.0 {
        let count = counted((360.0 / step_deg).round() + 1.0)?;
        return AngleGrid::new(-std::f64::consts::PI, step, count);
    }
    let (open, close) = train.cam.lift.event_rad();
    let count = counted(((close - open) / step).round() + 1.0)?;
    AngleGrid::new(open, step, count.max(2))
}

/// Runs the study: contact history of `train`, then the transient, quasi-steady and formula
/// films at every angle in contact.
pub fn run_cycle(
    train: &ValveTrain,
    lubricant: &Lubricant,
    opts: &CycleOptions,
) -> Result<CycleResult, CycleError> {
    run_cycle_with(train, lubricant, opts, &|_| {})
}

/// [`run_cycle`] with a progress callback (called from two threads).
pub fn run_cycle_with(
    train: &ValveTrain,
    lubricant: &Lubricant,
    opts: &CycleOptions,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<CycleResult, CycleError> {
    let t0 = Instant::now();
    let grid = angle_grid(train, opts.step_deg)?;
    let history = train.contact_history(opts.rpm, &grid)?;
    let history_s = t0.elapsed().as_secs_f64();
    let summary = history.summary();
    if !summary.separation_ranges_theta_deg.is_empty() {
        return Err(CycleError::Separation {
            ranges_theta_deg: summary.separation_ranges_theta_deg,
            history: Box::new(history),
        });
    }
    let mut with_geometry;
    let opts = if opts.friction.geometry.is_none() {
        with_geometry = opts.clone();
        with_geometry.friction.geometry = Some(CamGeometry::of(train, opts.friction.bearing));
        &with_geometry
    } else {
        opts
    };
    let mut result = run_history(history, lubricant, opts, progress);
    match &mut result {
        Ok(r) => r.stats.history_s = history_s,
        Err(CycleError::Transient { partial, .. }) => partial.stats.history_s = history_s,
        Err(_) => {}
    }
    result
}

/// Whether a row of a contact history is in contact: load and radius positive and finite.
fn in_contact(r: &ContactRow) -> bool {
    r.load_per_length_n_per_m > 0.0
        && r.reduced_radius_m > 0.0
        && r.load_per_length_n_per_m.is_finite()
        && r.reduced_radius_m.is_finite()
}

/// The time levels of a contact history, one per row in contact (load and radius positive
/// and finite), with the indices of those rows.
pub fn time_levels(history: &ContactHistory) -> (Vec<TimeLevel>, Vec<usize>) {
    history
        .rows
        .iter()
        .enumerate()
        .filter(|(_, r)| in_contact(r))
        .map(|(i, r)| {
            let level = TimeLevel {
                t: r.time_s,
                load_per_length: r.load_per_length_n_per_m,
                radius: r.reduced_radius_m,
                u_e: r.u_e_m_per_s,
                u_s: r.u_s_m_per_s,
            };
            (level, i)
        })
        .unzip()
}

/// The coupling on its own: the three film predictions through a given contact history (rows
/// with load ≤ 0 or radius ≤ 0 are angles without contact; the rows in contact must be
/// contiguous for the transient run to be meaningful, which separation checks guarantee).
pub fn run_history(
    history: ContactHistory,
    lubricant: &Lubricant,
    opts: &CycleOptions,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<CycleResult, CycleError> {
    let (levels, rows_idx) = time_levels(&history);
    let no_contact: Vec<f64> = history
        .rows
        .iter()
        .filter(|r| !in_contact(r))
        .map(|r| r.theta_rad.to_degrees())
        .collect();
    if levels.is_empty() {
        return Err(CycleError::NoContact);
    }
    for (lv, &i) in levels.iter().zip(&rows_idx) {
        let groups = ehl::derived::ContactGroups::new(
            lv.load_per_length,
            lv.radius,
            lv.u_e,
            opts.e_prime,
            lubricant.eta0,
            lubricant.alpha(),
        );
        if let Err((group, value)) = groups.check() {
            return Err(CycleError::GroupOutOfRange {
                theta_deg: history.rows[i].theta_rad.to_degrees(),
                group,
                value,
                load_per_length: lv.load_per_length,
                radius: lv.radius,
                u_e: lv.u_e,
            });
        }
    }
    progress(Progress::History {
        levels: levels.len(),
    });
    let e = opts.e_prime;
    // The film's roughness and traction for every solve.
    let roughness = match opts.friction.roughness.map(|r| r.model(e)).transpose() {
        Ok(r) => r,
        Err(source) => {
            return Err(CycleError::Friction(source));
        }
    };
    let mut base = opts.ehl.clone();
    base.roughness = roughness;
    base.traction = Some(opts.friction.shear);
    let base = &base;
    let mut ehl_opts = base.clone();
    ehl_opts.profiles_at = opts
        .profiles_at_theta_deg
        .iter()
        .map(|&target| {
            (0..rows_idx.len())
                .min_by(|&a, &b| {
                    let da = (history.rows[rows_idx[a]].theta_rad.to_degrees() - target).abs();
                    let db = (history.rows[rows_idx[b]].theta_rad.to_degrees() - target).abs();
                    da.total_cmp(&db)
                })
                .expect("levels not empty")
        })
        .collect();
    ehl_opts.profiles_at.sort_unstable();
    ehl_opts.profiles_at.dedup();

    // The companion runs of the error estimate: half the intervals, no profiles.
    let companion = (opts.error_estimate && ehl_opts.nodes >= 33).then(|| {
        let mut c = base.clone();
        c.nodes = companion_nodes(base.nodes);
        c.profiles_at.clear();
        c.keep_all_profiles = false;
        c
    });
    let levels_ref: &[TimeLevel] = &levels;
    let (((steady, quasi_steady_s), (transient, transient_s)), (c_transient, c_steady)) =
        std::thread::scope(|s| {
            let tr = s.spawn(|| {
                let t = Instant::now();
                let total = levels.len();
                let out =
                    ehl::solve_transient_observed(&levels, e, lubricant, &ehl_opts, &mut |k| {
                        progress(Progress::TransientLevel { done: k + 1, total })
                    });
                let n = match &out {
                    Ok(r) => r.steps.len(),
                    Err(e) => e.run.steps.len(),
                };
                progress(Progress::Transient { levels: n });
                (out, t.elapsed().as_secs_f64())
            });
            let c_tr = companion.as_ref().map(|c| {
                s.spawn(
                    move || match ehl::solve_transient(levels_ref, e, lubricant, c) {
                        Ok(r) => r.steps,
                        Err(e) => e.run.steps,
                    },
                )
            });
            let c_qs = companion
                .as_ref()
                .filter(|_| opts.quasi_steady)
                .map(|c| s.spawn(move || ehl::solve_quasi_steady(levels_ref, e, lubricant, c)));
            let t = Instant::now();
            let steady = if opts.quasi_steady {
                quasi_steady_observed(&levels, e, lubricant, base, progress)
            } else {
                Vec::new()
            };
            let qs = (steady, t.elapsed().as_secs_f64());
            let tr = tr.join().expect("transient thread");
            let c_tr = c_tr.map(|h| h.join().expect("companion transient thread"));
            let c_qs = c_qs.map(|h| h.join().expect("companion quasi-steady thread"));
            (
                (qs, tr),
                (c_tr.unwrap_or_default(), c_qs.unwrap_or_default()),
            )
        });
    let (run, failure) = match transient {
        Ok(run) => (run, None),
        Err(e) => (e.run, Some(e.source)),
    };
    let g = lubricant.alpha() * e;
    let sigma = roughness.map(|r| r.sigma());
    let mu_b = opts.friction.boundary_friction_coefficient;
    let omega = opts.rpm * std::f64::consts::PI / 30.0;
    let mut rows = Vec::with_capacity(run.steps.len());
    let mut steady_failures = Vec::new();
    for (k, tr) in run.steps.iter().enumerate() {
        let r = &history.rows[rows_idx[k]];
        let lv = levels[k];
        let w_star = lv.load_per_length / (e * lv.radius);
        let u_star = lubricant.eta0 * lv.u_e.abs() / (e * lv.radius);
        let theta_deg = r.theta_rad.to_degrees();
        let st = match steady.get(k) {
            Some(Ok(s)) => Some(*s),
            Some(Err(err)) => {
                steady_failures.push(SteadyFailure {
                    theta_deg,
                    error: err.clone(),
                });
                None
            }
            None => None,
        };
        rows.push(CycleRow {
            history_index: rows_idx[k],
            theta_deg,
            phi_deg: theta_deg + 90.0,
            time_s: r.time_s,
            contact_load_n: r.contact_load_n,
            load_per_length: lv.load_per_length,
            reduced_radius: lv.radius,
            u_e: lv.u_e,
            u_s: lv.u_s,
            w_star,
            u_star,
            moes_m: if u_star > 0.0 {
                Some(w_star / (2.0 * u_star).sqrt())
            } else {
                None
            },
            moes_l: g * (2.0 * u_star).powf(0.25),
            b_hertz: tr.b,
            p_hertz: tr.p_h,
            transient: *tr,
            steady: st,
            transient_error: c_transient.get(k).map(|c| FilmError::between(tr, c)),
            steady_error: match (st.as_ref(), c_steady.get(k)) {
                (Some(f), Some(Ok(c))) => Some(FilmError::between(f, c)),
                _ => None,
            },
            h_min_formula: formulas::pan_hamrock_h_min(w_star, u_star, g) * lv.radius,
            h_min_dowson_higginson: formulas::dowson_higginson_h_min(w_star, u_star, g) * lv.radius,
            friction: None,
            steady_friction: None,
        });
        let row = rows.last_mut().expect("pushed");
        let width = r.contact_load_n / lv.load_per_length;
        let fr = |s: &StepResult| {
            ContactFriction::of(
                s,
                lv.load_per_length,
                width,
                lv.u_s,
                lv.u_e,
                lubricant.eta0,
                mu_b,
                sigma,
            )
        };
        row.steady_friction = st.as_ref().and_then(fr);
        row.friction = match (fr(tr), opts.friction.geometry.as_ref()) {
            (Some(c), Some(geometry)) => friction::friction_row(
                r,
                tr,
                c,
                geometry,
                omega,
                width,
                lubricant.eta0,
                e,
                &opts.friction,
            )
            .ok(),
            _ => None,
        };
    }
    let revolution = if failure.is_none() {
        revolution_energy(&history, &rows, omega)
    } else {
        None
    };
    let stats = CycleStats {
        angles: history.rows.len(),
        levels: levels.len(),
        history_s: 0.0,
        quasi_steady_s,
        transient_s,
        transient_not_converged: run.steps.iter().filter(|s| !s.converged).count(),
        transient_max_residual: run.steps.iter().map(|s| s.residual).fold(0.0, f64::max),
        transient_max_load_error: run
            .steps
            .iter()
            .map(|s| s.load_error.abs())
            .fold(0.0, f64::max),
        transient_cycles: run.steps.iter().map(|s| s.cycles).sum(),
        u_ref: run.u_ref,
    };
    let result = CycleResult {
        history,
        rows,
        no_contact_theta_deg: no_contact,
        steady_failures,
        profiles: run.profiles,
        stats,
        revolution,
    };
    match failure {
        None => Ok(result),
        Some(source) => {
            let (k, residual) = match &source {
                EhlError::StepFailed { step, source, .. } => (
                    *step,
                    match source.as_ref() {
                        EhlError::NotConverged { residual, .. }
                        | EhlError::ViscosityOverflow { residual, .. } => Some(*residual),
                        EhlError::Unresolved { residual, .. } => *residual,
                        _ => None,
                    },
                ),
                _ => (result.rows.len(), None),
            };
            let theta_deg = result.history.rows[rows_idx[k.min(rows_idx.len() - 1)]]
                .theta_rad
                .to_degrees();
            Err(CycleError::Transient {
                theta_deg,
                residual,
                partial: Box::new(result),
                source,
            })
        }
    }
}

/// The energy per revolution from the rows' torques: every angle of the history in contact
/// must have its friction row; angles without load, and the rest of the revolution outside
/// the history's grid (the base circle under mechanical lash), carry no torque.
fn revolution_energy(
    history: &ContactHistory,
    rows: &[CycleRow],
    omega: f64,
) -> Option<RevolutionEnergy> {
    let mut torques = Vec::with_capacity(history.rows.len() + 8);
    let mut it = rows.iter().peekable();
    for (i, r) in history.rows.iter().enumerate() {
        match it.peek() {
            Some(row) if row.history_index == i => {
                torques.push(row.friction?.torque);
                it.next();
            }
            _ => torques.push(valvetrain::CamTorque::zero(r.theta_rad, r.time_s)),
        }
    }
    let (first, last) = (torques.first()?.theta_rad, torques.last()?.theta_rad);
    if torques.len() < 2 {
        return None;
    }
    let step = torques[1].theta_rad - first;
    // Close the revolution with unloaded angles at the grid's step.
    let gap = first + 2.0 * std::f64::consts::PI - last;
    let extra = (gap / step).round() as usize;
    for k in 1..extra {
        let th = last + gap * k as f64 / extra as f64;
        torques.push(valvetrain::CamTorque::zero(th, 0.0));
    }
    valvetrain::torque::energy_per_revolution(&torques, omega).ok()
}

/// The quasi-steady solves, reporting progress after each level.
fn quasi_steady_observed(
    levels: &[TimeLevel],
    e_prime: f64,
    lubricant: &Lubricant,
    opts: &TransientOptions,
    progress: &(dyn Fn(Progress) + Sync),
) -> Vec<Result<StepResult, EhlError>> {
    let total = levels.len();
    ehl::solve_quasi_steady_observed(levels, e_prime, lubricant, opts, &mut |k| {
        progress(Progress::QuasiSteady { done: k + 1, total })
    })
}

//! Transient line-contact EHL: the squeeze film under time-varying load, radius and
//! entrainment speed (paper Eqs. 25, 29, 30; `docs/formulation.md` §10).
//!
//! Physical equations at time t: `∂/∂x(ρh³/(12η) ∂p/∂x) − u_e ∂(ρh)/∂x − ∂(ρh)/∂t = 0`,
//! `h = h₀(t) + x²/(2R(t)) + v(x,t)`, `∫p dx = w(t)`, `p ≥ 0`.
//!
//! # Scaling, grid and time
//! - Every time level k is solved in its **own** Hertzian scaling (`b_k`, `p_H,k` from `w_k`,
//!   `R_k`), so the dimensionless film and load equations keep their steady form
//!   (`H = H₀ + X²/2 − D`, `∫P dX = π/2`) and the grid, fixed in units of `b_k`, follows the
//!   contact as it grows and shrinks (b changes 20× over a cam cycle).
//! - One reference speed `u_ref` (the largest |u_e| of the history; 1 m/s if all are zero) is
//!   kept for the whole run: `λ_k = 12 u_ref η₀ R_k²/(b_k³ p_H,k)`, `ū_k = u_e,k/u_ref` (signed,
//!   zero allowed: pure squeeze), and the time derivative divided by `u_ref b_k/R_k`.
//! - Time derivative by backward differences of `ρ̄h` at the **same physical point** x_i of
//!   the current grid: BDF1 `(ρ̄h)^k − (ρ̄h)^{k−1}` (paper Eq. 30) or variable-step BDF2 with
//!   `ω = Δt_k/Δt_{k−1}`: `[(1+2ω)/(1+ω) y^k − (1+ω) y^{k−1} + ω²/(1+ω) y^{k−2}]/Δt_k`
//!   (Hairer, Nørsett & Wanner, *Solving ODEs I*, §III.5). The current-level part enters the
//!   operator as `s ρ̄H` with `s = c₀ b_k/(u_ref Δt_k)`; the history enters the right-hand side
//!   `f_i = (R_k/(u_ref b_k Δt_k)) Σ_{m≥1} c_m (ρ̄h)^{k−m}(x_i)`.
//! - Remap: the previous levels' film is known as a physical field,
//!   `h(x) = h₀ + x²/(2R) + v(x)`. At the current nodes the parabola is evaluated exactly, the
//!   deflection `v` and density ρ̄ are interpolated with 4-point (cubic) Lagrange interpolation
//!   inside the old grid (error O(Δ⁴)); outside it `ρ̄ = 1` (no pressure) and `v` is summed
//!   exactly from the old piecewise-constant pressure. The history is thus the same physical
//!   quantity at the same physical place, to fourth order, however the grid moves; a test
//!   shows that a constant contact on a grid rescaled every step keeps its steady film.
//! - Inlet: by default each level's domain is flooded ([`flooded_domain`]: the inlet far enough
//!   upstream for the level's estimated film, on both sides around a reversal of `u_e`); a
//!   fixed domain in half-widths is an option for starved-inlet studies. The upwind direction
//!   of the wedge term follows the sign of `u_e` at each level.
//!
//! # Solving a level
//! The start of a level is the linear extrapolation in time of the two previous levels'
//! pressure at the current physical nodes (remapped, and kept at no less than
//! [`START_FLOOR`] of the previous level's pressure, so that the start's pressurised zone is
//! not narrower than the previous level's), with `H₀` chosen so that the central film is the
//! extrapolated central film; the first step after the start
//! uses the previous level alone. Where the two previous levels hold an outlet pressure spike
//! on a flooded grid that resolves it, the grid is moved by under a spacing so that the spike
//! keeps its place between the nodes, and next to the spike the start is the previous
//! pressure moved with it (`transient/spike.rs`, [`TransientOptions::track_spike`]). From
//! there [`Solver::Multigrid`] (default) takes Newton–multigrid steps ([`crate::multigrid`])
//! on the finest grid if the start's merit is below [`WARM_START_MERIT`]
//! ([`FINE_GRID_WARM_START_MERIT`] on grids finer than
//! [`WARM_START_MAX_NODES`]; with a full-multigrid pass from the start if they have not
//! converged after [`FINEST_ONLY_STEPS`]), and a full-multigrid pass from the start injected
//! to the coarser grids otherwise; [`Solver::Newton`] takes dense Newton steps
//! (`crate::newton`). Both stop on the same tests (residual, load and film error).
//!
//! A level whose load, radius or half-width differs from the previous one's by more than
//! [`TransientOptions::max_substep_change`] (10 % by default) is reached through internal
//! sub-steps, equal in time with the conditions interpolated linearly, each a level of its own
//! for the time discretisation; the level reports how many ([`StepResult::substeps`]) and the
//! Newton steps and cycles of all of them.
//!
//! Start-up: from the steady solution at the first level (needs u_e ≠ 0), or from rest with a
//! given film constant h₀ (undeformed gap, zero pressure) for pure squeeze.

mod spike;

use crate::contact::LineContact;
use crate::derived::{FilmSummary, summarize};
use crate::elastic::{Deflection, Elasticity, fft::FftDeflection};
use crate::error::EhlError;
use crate::fluid::Fluid;
use crate::lubricant::Lubricant;
use crate::multigrid::{FmgStart, Hierarchy, MultigridOptions, SolveInfo};
use crate::newton::Newton;
use crate::problem::{Coefficients, Level, WedgeOrder};
use crate::steady::{Solver, central_film_guess};
use crate::traction::{
    FilmProfile, ShearModel, TractionConditions, TractionForces, TractionProfile, film_traction,
};

/// The conditions of the contact at one time level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeLevel {
    /// Time t (s).
    pub t: f64,
    /// Load per unit length w (N/m), > 0.
    pub load_per_length: f64,
    /// Reduced radius R (m), > 0.
    pub radius: f64,
    /// Mean entrainment speed u_e (m/s), signed, zero allowed.
    pub u_e: f64,
    /// Sliding speed u_s (m/s), for the fluid model and the traction.
    pub u_s: f64,
}

/// Time discretisation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TimeScheme {
    /// Backward Euler (first order; paper Eq. 30).
    Bdf1,
    /// Variable-step BDF2 (second order; the default).
    #[default]
    Bdf2,
}

/// The computational domain of each time level, in its own Hertzian half-widths.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum TransientDomain {
    /// The same `[X_a, X_b]` at every level (for starved-inlet studies: the boundary is a
    /// meniscus at a fixed distance).
    Fixed(f64, f64),
    /// A fully flooded inlet at every level (the default): the domain of
    /// [`flooded_domain`] for the level's estimated central film and entrainment direction,
    /// on both sides where [`reversal_near`].
    #[default]
    Flooded,
}

/// The flooded domain of a level (Hertzian half-widths) for an estimated central film
/// `h_central` (Hertzian units), the entrainment speed `u_e` (any unit: only its sign is
/// read) and `R/b` (`radius_over_half_width`): the steady solver's rule
/// ([`crate::steady::auto_domain`]: the inlet `max(4.5, 12√(2H_c))` upstream, where Martin's
/// inlet pressure has decayed to below 1 % of its peak, the outlet `max(1.5, 3√(2H_c))`
/// downstream) on the side the lubricant comes from, at least 4.5 downstream, and the
/// upstream extent on both sides when `reversal_near` (see [`reversal_near`]) or `u_e = 0`;
/// the whole range of the parabolic gap, `R/4`, on both sides when `growing` (a film growing
/// by more than [`TransientOptions::growth_per_transit`] in the time the lubricant takes to
/// cross a half-width); all within that range.
pub fn flooded_domain(
    h_central: f64,
    u_e: f64,
    radius_over_half_width: f64,
    reversal_near: bool,
    growing: bool,
) -> (f64, f64) {
    let cap = crate::steady::parabolic_range(radius_over_half_width);
    if growing {
        return (-cap, cap);
    }
    let (up, down) = crate::steady::auto_domain(h_central, radius_over_half_width);
    let (up, down) = (-up, down.max(4.5).min(cap));
    let down = if reversal_near || u_e == 0.0 {
        up
    } else {
        down
    };
    if u_e >= 0.0 { (-up, down) } else { (-down, up) }
}

/// The relative growth of the central film, in the time `b/|u_e|` the lubricant takes to
/// cross a Hertzian half-width, above which the level's domain spans the parabolic gap's
/// whole range on both sides. Separating surfaces draw lubricant in from both sides, and where
/// the pressure vanishes (the cavitation condition) the equations do not conserve the mass
/// there: a fast-growing film depends on how far the lubricant extends downstream as well as
/// upstream (at the impulsive start of a flat follower's event, the film a step after the
/// start is 31 % thicker with the domain at the range's ends than with the steady rule's). A
/// rate in the contact's own time, not a growth per step, so that the domain does not change
/// when the time step is refined.
pub const GROWTH_PER_TRANSIT: f64 = 0.02;

/// For each level, whether an entrainment reversal is near: a level with the opposite sign of
/// `u_e` (or `u_e = 0`) lies within the time `τ_k = X_in b_k / |u_e,k|` the lubricant takes
/// to cross the level's flooded inlet `X_in` (Hertzian half-widths `b_k`, film estimated from
/// Moes' formula). Such a level's outlet may become its inlet before the lubricant there is
/// swept out, so both sides get the inlet's extent.
pub fn reversal_near(
    levels: &[TimeLevel],
    e_prime: f64,
    lubricant: &Lubricant,
    elasticity: Elasticity,
) -> Vec<bool> {
    let sign = |u: f64| {
        if u > 0.0 {
            1
        } else if u < 0.0 {
            -1
        } else {
            0
        }
    };
    // A sign change between levels i − 1 and i.
    let events: Vec<usize> = (1..levels.len())
        .filter(|&i| sign(levels[i].u_e) != sign(levels[i - 1].u_e))
        .collect();
    levels
        .iter()
        .enumerate()
        .map(|(k, lvl)| {
            if lvl.u_e == 0.0 {
                return true;
            }
            let Ok(contact) = LineContact::new(lvl.load_per_length, lvl.radius, lvl.u_e, e_prime)
            else {
                return true;
            };
            let guess = central_film_guess(
                contact.moes_m(lubricant.eta0),
                contact.moes_l(lubricant.eta0, lubricant.alpha()),
                elasticity == Elasticity::Elastic,
            );
            let b = contact.hertz_half_width();
            let x_in = -crate::steady::auto_domain(guess, lvl.radius / b).0;
            let tau = x_in * b / lvl.u_e.abs();
            events.iter().any(|&i| {
                let gap = if k < i {
                    levels[i].t - lvl.t
                } else {
                    lvl.t - levels[i - 1].t
                };
                gap <= tau
            })
        })
        .collect()
}

/// How the run starts.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Start {
    /// The steady solution at the first level's conditions.
    #[default]
    Steady,
    /// From rest: zero pressure, undeformed film with this film constant h₀ (m).
    FilmConstant(f64),
}

/// Options of a transient run.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct TransientOptions {
    /// Nodes of the grid.
    pub nodes: usize,
    /// The domain of each level.
    pub domain: TransientDomain,
    /// Optional per-level factor on the domain: the grid of level k spans
    /// `[X_a, X_b]·b_k·grid_scale[k]`, for a flooded domain within the parabolic gap's range
    /// (for domain-convergence studies and tests of the remap; empty: 1).
    pub grid_scale: Vec<f64>,
    /// Time discretisation.
    pub scheme: TimeScheme,
    /// Wedge discretisation.
    pub wedge: WedgeOrder,
    /// Elastic or rigid.
    pub elasticity: Elasticity,
    /// Per-level solver.
    pub solver: Solver,
    /// Multigrid options (also the tolerances of the Newton solver); default
    /// [`MultigridOptions::transient`].
    pub multigrid: MultigridOptions,
    /// Relative change of the load, the radius or the Hertzian half-width per internal
    /// sub-step: a time level whose conditions change by a factor `r > 1 + max_substep_change`
    /// from the previous one is reached in `⌈ln r / ln(1 + max_substep_change)⌉` sub-steps
    /// equal in time, the conditions interpolated linearly (at most [`MAX_SUBSTEPS`]); 0 never
    /// sub-steps.
    pub max_substep_change: f64,
    /// The relative growth of the central film in the time `b/|u_e|` the lubricant takes to
    /// cross a half-width above which a level's flooded domain spans the parabolic gap's
    /// whole range on both sides ([`GROWTH_PER_TRANSIT`] by default; 0: wherever the film
    /// grows; a level with `u_e = 0` and a growing film always).
    pub growth_per_transit: f64,
    /// Start-up.
    pub start: Start,
    /// Whether the grid and the start of a level follow an outlet pressure spike of the two
    /// levels before it, on a flooded domain whose spacing resolves it (the module
    /// `transient/spike.rs`: the grid moved by under a spacing so that the spike keeps its
    /// place between the nodes, the start next to it moved with the spike).
    pub track_spike: bool,
    /// Levels whose full profiles are kept (indices); `keep_all_profiles` keeps every level.
    pub profiles_at: Vec<usize>,
    /// Keep the profiles of every level.
    pub keep_all_profiles: bool,
    /// Rough surfaces: the Greenwood–Tripp asperity pressure shares the load
    /// (`docs/formulation.md` §17); `None` (the default): smooth surfaces.
    pub roughness: Option<crate::roughness::GreenwoodTripp>,
    /// The traction of each level's film with this shear rheology ([`StepResult::traction`]);
    /// `None` (the default): not computed.
    pub traction: Option<crate::traction::ShearModel>,
}

impl Default for TransientOptions {
    fn default() -> Self {
        Self {
            nodes: 513,
            domain: TransientDomain::Flooded,
            grid_scale: Vec::new(),
            scheme: TimeScheme::Bdf2,
            wedge: WedgeOrder::Second,
            elasticity: Elasticity::Elastic,
            solver: Solver::Multigrid,
            multigrid: MultigridOptions::transient(),
            max_substep_change: 0.1,
            growth_per_transit: GROWTH_PER_TRANSIT,
            start: Start::Steady,
            track_spike: true,
            profiles_at: Vec::new(),
            keep_all_profiles: false,
            roughness: None,
            traction: None,
        }
    }
}

impl TransientOptions {
    /// With `nodes` on the grid.
    pub fn with_nodes(mut self, nodes: usize) -> Self {
        self.nodes = nodes;
        self
    }
    /// With the same domain `[xa, xb]` (Hertzian half-widths) at every level.
    pub fn with_domain(mut self, xa: f64, xb: f64) -> Self {
        self.domain = TransientDomain::Fixed(xa, xb);
        self
    }
    /// With a per-level solver.
    pub fn with_solver(mut self, solver: Solver) -> Self {
        self.solver = solver;
        self
    }
    /// With a time scheme.
    pub fn with_scheme(mut self, scheme: TimeScheme) -> Self {
        self.scheme = scheme;
        self
    }
    /// With a start-up.
    pub fn with_start(mut self, start: Start) -> Self {
        self.start = start;
        self
    }
}

/// The result at one time level (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepResult {
    /// Time (s).
    pub t: f64,
    /// Central film h(x = 0) (m).
    pub h_central: f64,
    /// Minimum film (m).
    pub h_min: f64,
    /// Position of the minimum film (m).
    pub x_h_min: f64,
    /// Maximum pressure (Pa).
    pub p_max: f64,
    /// Film constant h₀ = H₀ b²/R (m).
    pub h0: f64,
    /// Relative load-balance error.
    pub load_error: f64,
    /// Relative residual.
    pub residual: f64,
    /// Estimated algebraic error of the films, relative to the minimum film.
    pub film_error: f64,
    /// Newton steps of the level, its internal sub-steps' included.
    pub iterations: usize,
    /// Multigrid cycles of the level (Newton: its steps), its internal sub-steps' included.
    pub cycles: usize,
    /// Solves that reached the level: 1, or the number of internal sub-steps
    /// ([`TransientOptions::max_substep_change`]). The residual, the errors and `converged`
    /// are those of the last.
    pub substeps: usize,
    /// Whether the level converged.
    pub converged: bool,
    /// Hertzian half-width of the level (m).
    pub b: f64,
    /// Hertzian pressure of the level (Pa).
    pub p_h: f64,
    /// Whether the level's grid resolves the contact, from its solved central film
    /// ([`crate::derived::resolution`]).
    pub resolution: crate::derived::Resolution,
    /// Asperity load per unit length `W_a = ∫ p_a dx` (N/m; zero for smooth surfaces): the
    /// fluid carries `w − W_a`.
    pub asperity_load: f64,
    /// The traction of the level's film with [`TransientOptions::traction`] (`None`: not
    /// asked for, or the profile could not be sheared, e.g. a non-positive film).
    pub traction: Option<TractionForces>,
    /// The level's domain `[x_a, x_b]` in Hertzian half-widths.
    pub domain: (f64, f64),
    /// How starved the inlet is: the largest pressure over the outer tenth of the domain on
    /// the upstream side (both sides when `u_e = 0`), over `p_h`. A flooded inlet has
    /// practically none (below about 10⁻³); a domain that cuts into the pressure build-up
    /// shows it here.
    pub inlet_pressure: f64,
}

/// The largest pressure over the outer tenth of the domain on the upstream side (`u` the
/// signed speed: positive flows towards `+x`, so the inlet is at `x[0]`; zero: both sides),
/// in the units of `p`.
pub fn inlet_pressure(x: &[f64], p: &[f64], u: f64) -> f64 {
    let n = x.len();
    if n < 2 {
        return 0.0;
    }
    let tenth = 0.1 * (x[n - 1] - x[0]);
    let near_start = x
        .iter()
        .zip(p)
        .take_while(|(xi, _)| **xi <= x[0] + tenth)
        .fold(0.0f64, |m, (_, pi)| m.max(*pi));
    let near_end = x
        .iter()
        .zip(p)
        .rev()
        .take_while(|(xi, _)| **xi >= x[n - 1] - tenth)
        .fold(0.0f64, |m, (_, pi)| m.max(*pi));
    if u > 0.0 {
        near_start
    } else if u < 0.0 {
        near_end
    } else {
        near_start.max(near_end)
    }
}

/// Full profiles at one level (SI units).
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Index of the time level.
    pub level: usize,
    /// Time (s).
    pub t: f64,
    /// x (m).
    pub x: Vec<f64>,
    /// p (Pa).
    pub p: Vec<f64>,
    /// h (m).
    pub h: Vec<f64>,
}

/// A transient run: one result per level (the first is the start), profiles, reference speed.
#[derive(Debug, Clone, PartialEq)]
pub struct TransientRun {
    /// Results, one per time level.
    pub steps: Vec<StepResult>,
    /// Profiles kept.
    pub profiles: Vec<Profile>,
    /// Reference speed used for the scaling (m/s).
    pub u_ref: f64,
}

/// A transient run that stopped at a failed level: the levels computed before it and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{source}")]
pub struct TransientError {
    /// Everything computed before the failure.
    pub run: TransientRun,
    /// Why the run stopped (usually [`EhlError::StepFailed`]).
    #[source]
    pub source: EhlError,
}

/// Physical state of a finished level, kept for the time derivative of later levels.
#[derive(Debug, Clone, Default)]
struct History {
    /// Grid x (m), uniform.
    x: Vec<f64>,
    /// Pressure p (Pa).
    p: Vec<f64>,
    /// Density ratio ρ̄.
    rho: Vec<f64>,
    /// Deflection v (m) (h = h₀ + x²/(2R) + v).
    v: Vec<f64>,
    /// Film constant h₀ (m) and radius R (m).
    h0: f64,
    radius: f64,
    /// Hertzian scales of that level (m, Pa), for the deflection outside the grid.
    b: f64,
    p_h: f64,
    t: f64,
    /// Mean entrainment speed u_e (m/s).
    u_e: f64,
    /// Moes' central film at that level's conditions (m; 0 where `u_e = 0`).
    h_formula: f64,
}

/// The deflection of a past level's pressure beyond that level's grid: on its own spacing,
/// the grid extended with zero pressure over the points asked for, by one FFT product (the
/// direct sum over the nodes at each point outside costs O(N) a point).
struct FarField {
    /// FFT products of increasing length, the last `cap` long: an extension is computed on
    /// the shortest that holds it (the pressure zero-padded beyond it changes nothing), since
    /// a domain that moves a little from one level to the next extends the grid by a few
    /// nodes, not by `cap`.
    deflections: Vec<FftDeflection>,
    /// Pressure (Hertzian units of the past level) on the extended grid, zero-padded.
    p: Vec<f64>,
    /// Its deflection (m) on the extended grid.
    v: Vec<f64>,
}

impl FarField {
    /// Room for the grid of `n` nodes extended to `cap ≥ n` nodes: products of lengths
    /// `n · (1 + 1/16, 1 + 1/8, 1 + 1/4, 1 + 1/2)`, then doubling up to `cap`.
    fn new(n: usize, cap: usize) -> Self {
        let mut lengths: Vec<usize> = [16, 8, 4, 2]
            .iter()
            .map(|d| n + n / d)
            .filter(|&l| l >= 1 && l < cap)
            .collect();
        let mut l = 2 * n;
        while l < cap {
            lengths.push(l);
            l *= 2;
        }
        lengths.push(cap);
        lengths.dedup();
        Self {
            deflections: lengths.into_iter().map(FftDeflection::new).collect(),
            p: vec![0.0; cap],
            v: vec![0.0; cap],
        }
    }

    /// The shortest product that holds an extended grid of `m ≤ cap` nodes.
    fn product_for(&self, m: usize) -> usize {
        self.deflections
            .iter()
            .position(|d| d.len() >= m)
            .expect("an extension within the capacity")
    }

    /// The deflection by product `k` on the spacing `dx` (Hertzian units) of the first
    /// `deflections[k].len()` nodes of `p` into `v`.
    fn deflect(&mut self, k: usize, dx: f64) {
        let d = &mut self.deflections[k];
        let l = d.len();
        d.apply(&self.p[..l], dx, &mut self.v[..l]);
    }
}

impl History {
    /// `ρ̄h` at the physical points `xp` (m, ascending) into `out`. Inside the level's grid:
    /// cubic interpolation of its `ρ̄` and deflection; outside (no pressure, `ρ̄ = 1`): cubic
    /// interpolation of the deflection on the grid extended by `far`, or the direct sum
    /// ([`Self::rho_h_at`]) if the extension does not fit in `far`.
    fn rho_h_on(&self, xp: &[f64], far: &mut FarField, out: &mut [f64]) {
        let n = self.x.len();
        let x0 = self.x[0];
        let dx = self.x[1] - x0;
        let (first, last) = (xp[0], xp[xp.len() - 1]);
        // Extended node indices k_lo ..= k_hi (the old nodes are 0 ..= n − 1), two spare nodes
        // beyond each point for the interpolation stencil.
        let lo = (((first - x0) / dx).floor() - 2.0).min(0.0);
        let hi = (((last - x0) / dx).ceil() + 2.0).max((n - 1) as f64);
        if !(lo.is_finite() && hi.is_finite() && hi - lo < far.p.len() as f64) {
            for (o, &x) in out.iter_mut().zip(xp) {
                *o = self.rho_h_at(x);
            }
            return;
        }
        let (k_lo, k_hi) = (lo as isize, hi as isize);
        let m = (k_hi - k_lo + 1) as usize;
        let inside = k_lo == 0 && k_hi == n as isize - 1;
        if !inside {
            let off = (-k_lo) as usize;
            let k = far.product_for(m);
            far.p[..far.deflections[k].len()].fill(0.0);
            for (q, &pj) in far.p[off..off + n].iter_mut().zip(&self.p) {
                *q = pj / self.p_h;
            }
            far.deflect(k, dx / self.b);
            let scale = -self.b * self.b / self.radius;
            for v in &mut far.v[..m] {
                *v *= scale;
            }
            // The level's own deflection on its nodes (the same values up to rounding).
            far.v[off..off + n].copy_from_slice(&self.v);
        }
        for (o, &x) in out.iter_mut().zip(xp) {
            let s = (x - x0) / dx;
            let parabola = self.h0 + x * x / (2.0 * self.radius);
            *o = if s >= 0.0 && s <= (n - 1) as f64 {
                if n >= 4 {
                    let st = Lagrange4::at(n, s);
                    st.apply(&self.rho) * (parabola + st.apply(&self.v))
                } else {
                    lagrange4(&self.rho, s) * (parabola + lagrange4(&self.v, s))
                }
            } else {
                parabola + lagrange4(&far.v[..m], s - k_lo as f64)
            };
        }
    }

    /// ρ̄h at physical point `x` (m), outside the grid by the direct sum.
    fn rho_h_at(&self, x: f64) -> f64 {
        let n = self.x.len();
        let x0 = self.x[0];
        let dx = self.x[1] - x0;
        let parabola = self.h0 + x * x / (2.0 * self.radius);
        let s = (x - x0) / dx;
        if s >= 0.0 && s <= (n - 1) as f64 {
            let v = lagrange4(&self.v, s);
            let rho = lagrange4(&self.rho, s);
            rho * (parabola + v)
        } else {
            // Outside the old grid: no pressure (ρ̄ = 1) and the exact deflection of the old
            // piecewise-constant pressure in the old level's own scaling (the same logarithm
            // convention as on the grid): v = −(b²/R)(1/π) Σ_j P_j ∫_cell ln|X − S| dS.
            let dxd = dx / self.b;
            let mut sum = 0.0;
            for (j, &pj) in self.p.iter().enumerate() {
                if pj != 0.0 {
                    let m = (x - self.x[j]) / dx;
                    sum += pj / self.p_h * cell_log_integral(m, dxd);
                }
            }
            parabola - self.b * self.b / self.radius * sum / std::f64::consts::PI
        }
    }
}

/// `∫_{(m−½)Δ}^{(m+½)Δ} ln|u| du` for real m (the kernel of Eq. 28 off the grid).
fn cell_log_integral(m: f64, dx: f64) -> f64 {
    let f = |a: f64| {
        if a == 0.0 {
            0.0
        } else {
            a * (a.abs().ln() - 1.0)
        }
    };
    f((m + 0.5) * dx) - f((m - 0.5) * dx)
}

/// 4-point Lagrange interpolation of uniform samples at fractional index `s` (cubic inside,
/// the nearest four points near the ends).
fn lagrange4(v: &[f64], s: f64) -> f64 {
    let n = v.len();
    if n < 4 {
        return crate::problem::interp_at_index(v, s);
    }
    Lagrange4::at(n, s).apply(v)
}

/// The stencil of [`lagrange4`] at one point of a grid of at least 4 samples: the first
/// sample and the four weights, so that several functions on the same grid are interpolated
/// at the point with one set of weights.
struct Lagrange4 {
    i0: usize,
    w: [f64; 4],
}

impl Lagrange4 {
    /// The stencil at fractional index `s` of a grid of `n ≥ 4` samples.
    #[inline]
    fn at(n: usize, s: f64) -> Self {
        let i0 = (s.floor() as isize - 1).clamp(0, n as isize - 4) as usize;
        let t = s - i0 as f64;
        let mut w = [1.0; 4];
        for (a, wa) in w.iter_mut().enumerate() {
            for b in 0..4 {
                if a != b {
                    *wa *= (t - b as f64) / (a as f64 - b as f64);
                }
            }
        }
        Self { i0, w }
    }

    /// The interpolated value of the samples `v`.
    #[inline]
    fn apply(&self, v: &[f64]) -> f64 {
        let mut acc = 0.0;
        for (a, wa) in self.w.iter().enumerate() {
            acc += wa * v[self.i0 + a];
        }
        acc
    }
}

fn validate(levels: &[TimeLevel], e_prime: f64) -> Result<(), EhlError> {
    if levels.is_empty() {
        return Err(EhlError::invalid("history", 0.0, "at least one time level"));
    }
    for (k, l) in levels.iter().enumerate() {
        LineContact::new(l.load_per_length, l.radius, l.u_e, e_prime)?;
        if !l.t.is_finite() {
            return Err(EhlError::invalid("t", l.t, "finite"));
        }
        if !l.u_s.is_finite() {
            return Err(EhlError::invalid("u_s", l.u_s, "finite"));
        }
        if k > 0 && l.t <= levels[k - 1].t {
            return Err(EhlError::invalid("t", l.t, "strictly increasing"));
        }
    }
    Ok(())
}

/// The per-level solver: a multigrid hierarchy, or one grid with dense Newton.
enum LevelSolver {
    Multigrid(Box<Hierarchy>),
    Newton(Box<(Level, Newton)>),
}

impl LevelSolver {
    fn new(opts: &TransientOptions, xa: f64, xb: f64) -> Result<Self, EhlError> {
        Ok(match opts.solver {
            Solver::Multigrid => LevelSolver::Multigrid(Box::new(Hierarchy::new(
                opts.nodes,
                xa,
                xb,
                opts.multigrid.levels,
                opts.multigrid.krylov_iterations,
            )?)),
            Solver::Newton => {
                if opts.nodes < 5 {
                    return Err(EhlError::invalid("nodes", opts.nodes as f64, ">= 5"));
                }
                LevelSolver::Newton(Box::new((
                    Level::new(opts.nodes, xa, xb),
                    Newton::new(opts.nodes),
                )))
            }
        })
    }

    fn level(&self) -> LevelView<'_> {
        match self {
            LevelSolver::Multigrid(h) => LevelView {
                x: h.x(),
                p: h.p(),
                h: h.h(),
                rho: h.rho(),
                eta: h.eta(),
                pa: h.pa(),
                h0: h.h0(),
            },
            LevelSolver::Newton(b) => {
                let lv = &b.0;
                LevelView {
                    x: &lv.x,
                    p: &lv.p,
                    h: &lv.h,
                    rho: &lv.rho,
                    eta: &lv.eta,
                    pa: &lv.pa,
                    h0: lv.h0,
                }
            }
        }
    }

    fn set_domain(&mut self, xa: f64, xb: f64) {
        match self {
            LevelSolver::Multigrid(h) => h.set_domain(xa, xb),
            LevelSolver::Newton(b) => b.0.set_domain(xa, xb),
        }
    }

    fn rhs_mut(&mut self) -> &mut [f64] {
        match self {
            LevelSolver::Multigrid(h) => h.rhs_mut(),
            LevelSolver::Newton(b) => &mut b.0.f,
        }
    }

    fn set_state(&mut self, p: &[f64], h0: f64, c: &Coefficients, fluid: &dyn Fluid) {
        match self {
            LevelSolver::Multigrid(h) => h.set_state(p, h0, c, fluid),
            LevelSolver::Newton(b) => b.0.set_state(p, h0, c, fluid),
        }
    }

    fn set_state_central_film(&mut self, p: &[f64], hc: f64, c: &Coefficients, fluid: &dyn Fluid) {
        match self {
            LevelSolver::Multigrid(h) => h.set_state_central_film(p, hc, c, fluid),
            LevelSolver::Newton(b) => b.0.set_state_central_film(p, hc, c, fluid),
        }
    }

    /// The steady problem of the current level (zero right-hand side) from a Hertzian start.
    fn solve_steady(
        &mut self,
        c: &Coefficients,
        fluid: &dyn Fluid,
        guess: f64,
        mg: &MultigridOptions,
    ) -> Result<SolveInfo, EhlError> {
        self.rhs_mut().fill(0.0);
        match self {
            LevelSolver::Multigrid(h) => {
                let start = FmgStart::Hertzian {
                    central_film: guess,
                };
                h.solve_fmg(c, fluid, std::f64::consts::FRAC_PI_2, start, mg)
            }
            LevelSolver::Newton(b) => {
                let (lv, newton) = &mut **b;
                lv.hertzian_start(c, fluid, guess);
                newton_info(newton, lv, c, fluid, mg)
            }
        }
    }

    /// Solves the current level from its current state: by Newton–multigrid steps on the
    /// finest grid where the state is close to the solution (merit below
    /// [`WARM_START_MERIT`], [`FINE_GRID_WARM_START_MERIT`] on fine grids; after
    /// [`FINEST_ONLY_STEPS`] of them without convergence, a full-multigrid pass from the
    /// start), by a full-multigrid solve from the state injected to the coarser grids
    /// otherwise (after an abrupt change of the conditions).
    fn iterate(
        &mut self,
        c: &Coefficients,
        fluid: &dyn Fluid,
        mg: &MultigridOptions,
    ) -> Result<SolveInfo, EhlError> {
        match self {
            LevelSolver::Multigrid(h) => {
                if h.merit(c) <= warm_start_merit(h.nodes()) {
                    h.iterate_escalating(c, fluid, mg, FINEST_ONLY_STEPS)
                } else {
                    let start = FmgStart::Current {
                        central_film: h.central_film(),
                    };
                    h.solve_fmg(c, fluid, std::f64::consts::FRAC_PI_2, start, mg)
                }
            }
            LevelSolver::Newton(b) => {
                let (lv, newton) = &mut **b;
                newton_info(newton, lv, c, fluid, mg)
            }
        }
    }
}

/// The largest merit of a warm start from which a transient level (or a quasi-steady angle)
/// on a grid of up to [`WARM_START_MAX_NODES`] nodes is first solved on its finest grid alone;
/// a worse start is solved by full multigrid from the start injected to the coarser grids.
/// The time extrapolation of the paper's cam histories starts most levels at a merit of
/// 1e-3 … 1e-1, from which, on these grids, the finest grid alone converges in two to four
/// Newton steps at most levels and a full-multigrid pass costs more than the steps it saves.
pub const WARM_START_MERIT: f64 = 0.1;

/// The least fraction of the previous level's pressure that the start of a level keeps where
/// that level was pressurised: `P_start = max((1 + w) P_n − w P_{n−1}, START_FLOOR P_n)`.
/// Near a free boundary that retreats, the linear extrapolation of a profile steeper than
/// linear cuts off more nodes than the boundary moves (for `P ∝ s²` the zero lands 2.4 times
/// as far); a projected Newton step removes nodes from a pressurised zone at once but adds
/// them back one or two a step, so a start whose zone is too wide costs less than one whose
/// zone is too narrow. On the paper's histories (513 nodes, 0.5°) the floor takes as many
/// Newton steps as the plain extrapolation on the flat follower's history (4.03 a level
/// against 4.01) and 6 % more on the roller's (3.72 against 3.50), with the multigrid cycles
/// within 1.2 % (floors of 0.4 … 0.8 are within 2 % of each other in Newton steps).
pub const START_FLOOR: f64 = 0.5;

/// The start of a level from the previous level's pressure `p` (in place) and the one before,
/// `older`, on the same nodes: the linear extrapolation with weight `w = Δt_{n+1}/Δt_n`,
/// floored at [`START_FLOOR`] `p`.
fn extrapolate_start(p: &mut [f64], older: &[f64], w: f64) {
    for (p1, p2) in p.iter_mut().zip(older) {
        *p1 = ((1.0 + w) * *p1 - w * p2).max(START_FLOOR * *p1);
    }
}

/// The largest grid on which [`WARM_START_MERIT`] applies. On finer grids the outlet spike is
/// sharper and more levels creep on the finest grid alone; there a start is solved on the
/// finest grid alone only below [`FINE_GRID_WARM_START_MERIT`]. (On the paper's histories at
/// 2049 nodes the finest grid first from merit 0.1 executes 39 % fewer instructions than a
/// full-multigrid pass first from 1e-3; at 4097 nodes it takes 1.2 times the Newton steps on
/// the flat history, creeping behind the spike, and 1.0 times on the roller's.)
pub const WARM_START_MAX_NODES: usize = 2049;

/// The warm-start merit of grids finer than [`WARM_START_MAX_NODES`].
pub const FINE_GRID_WARM_START_MERIT: f64 = 1e-3;

/// The warm-start merit of a grid of `nodes` nodes.
fn warm_start_merit(nodes: usize) -> f64 {
    if nodes <= WARM_START_MAX_NODES {
        WARM_START_MERIT
    } else {
        FINE_GRID_WARM_START_MERIT
    }
}

/// The Newton steps on the finest grid alone after which a warm-started level that has not
/// converged gets a full-multigrid pass from its start, for a level that creeps on the
/// finest grid alone, where the pass converges in a few. On the paper's histories no solve
/// needs it: the finest grid alone converges in at most 8 and 7 Newton steps a solve on the
/// flat and roller histories at 1025 nodes, and 10 and 9 at 2049 (the same without the pass).
pub const FINEST_ONLY_STEPS: usize = 10;

/// Dense Newton on `lv` to the multigrid's residual tolerance, reported as a [`SolveInfo`].
fn newton_info(
    newton: &mut Newton,
    lv: &mut Level,
    c: &Coefficients,
    fluid: &dyn Fluid,
    mg: &MultigridOptions,
) -> Result<SolveInfo, EhlError> {
    let max_iter = mg.max_iterations.max(crate::steady::NEWTON_MAX_ITERATIONS);
    let rep = crate::newton::solve_level(newton, lv, c, fluid, max_iter, mg.tolerance)?;
    Ok(SolveInfo {
        nodes: lv.n,
        levels: 1,
        iterations: rep.iterations,
        cycles: rep.iterations,
        residual: rep.residual,
        load_error: rep.load_error,
        residual_history: rep.history,
        converged: true,
        ..SolveInfo::default()
    })
}

/// The finest grid's state, read-only.
struct LevelView<'a> {
    x: &'a [f64],
    p: &'a [f64],
    h: &'a [f64],
    rho: &'a [f64],
    eta: &'a [f64],
    pa: &'a [f64],
    h0: f64,
}

/// Runs the transient solver through the time levels. On a level that fails, returns the
/// error together with everything computed before it.
pub fn solve_transient(
    levels: &[TimeLevel],
    e_prime: f64,
    lubricant: &Lubricant,
    opts: &TransientOptions,
) -> Result<TransientRun, TransientError> {
    solve_transient_observed(levels, e_prime, lubricant, opts, &mut |_| {})
}

/// [`solve_transient`], calling `observe(k)` after each finished level `k` (0-based), e.g. for
/// a progress bar.
pub fn solve_transient_observed(
    levels: &[TimeLevel],
    e_prime: f64,
    lubricant: &Lubricant,
    opts: &TransientOptions,
    observe: &mut dyn FnMut(usize),
) -> Result<TransientRun, TransientError> {
    let empty = |u_ref| TransientRun {
        steps: Vec::new(),
        profiles: Vec::new(),
        u_ref,
    };
    let fail = |run: TransientRun, source: EhlError| TransientError { run, source };
    validate(levels, e_prime).map_err(|e| fail(empty(0.0), e))?;
    let u_max = levels.iter().fold(0.0f64, |m, l| m.max(l.u_e.abs()));
    let u_ref = if u_max > 0.0 { u_max } else { 1.0 };
    let mut run = empty(u_ref);
    let mut work = TractionWork::default();
    let solver = LevelSolver::new(opts, -4.5, 4.5).map_err(|e| fail(empty(u_ref), e))?;
    let mut st = Stepper {
        solver,
        hist: Vec::new(),
        p_phys: vec![0.0; opts.nodes],
        p_old_buf: vec![0.0; opts.nodes],
        rhs: vec![0.0; opts.nodes],
        x: vec![0.0; opts.nodes],
        x_phys: vec![0.0; opts.nodes],
        rho_h: vec![0.0; opts.nodes],
        far: FarField::new(opts.nodes, FAR_FIELD_NODES * opts.nodes),
        u_ref,
        e_prime,
        lubricant,
        rheo: lubricant.rheology(),
        opts,
        scale: 1.0,
        both_sides: false,
    };
    let near = match opts.domain {
        TransientDomain::Flooded => reversal_near(levels, e_prime, lubricant, opts.elasticity),
        TransientDomain::Fixed(..) => vec![false; levels.len()],
    };
    for (k, lvl) in levels.iter().enumerate() {
        st.scale = opts.grid_scale.get(k).copied().unwrap_or(1.0);
        st.both_sides = near[k] || (k > 0 && near[k - 1]);
        let step_failed = |run: TransientRun, e: EhlError| {
            fail(
                run,
                EhlError::StepFailed {
                    step: k,
                    time: lvl.t,
                    source: Box::new(e),
                },
            )
        };
        // Internal sub-steps where the contact changes fast
        // (`TransientOptions::max_substep_change`).
        let n_sub = if k == 0 {
            1
        } else {
            substeps(&levels[k - 1], lvl, opts.max_substep_change)
        };
        let (info, coeffs) = if k == 0 {
            st.start(lvl).map_err(|e| step_failed(run.clone(), e))?
        } else {
            let prev = &levels[k - 1];
            let (mut iterations, mut cycles) = (0, 0);
            let mut out = None;
            for s in 1..=n_sub {
                let sub = if s == n_sub {
                    *lvl
                } else {
                    interpolate(prev, lvl, s as f64 / n_sub as f64)
                };
                let r = st.step(&sub).map_err(|e| step_failed(run.clone(), e))?;
                iterations += r.0.iterations;
                cycles += r.0.cycles;
                if s < n_sub {
                    st.remember(&sub, &r.1);
                }
                out = Some(r);
            }
            let (mut info, sc) = out.expect("at least one sub-step");
            info.iterations = iterations;
            info.cycles = cycles;
            (info, sc)
        };
        // Record.
        let view = st.solver.level();
        let (b, p_h, r) = (coeffs.b, coeffs.p_h_pa, lvl.radius);
        let film_scale = b * b / r;
        let mut result = step_result(
            &view,
            lvl,
            coeffs.c.u,
            (b, p_h, r),
            &info,
            opts.traction
                .as_ref()
                .map(|m| (m, lubricant.eta0, &mut work)),
        );
        result.substeps = n_sub;
        run.steps.push(result);
        if opts.keep_all_profiles || opts.profiles_at.contains(&k) {
            run.profiles.push(Profile {
                level: k,
                t: lvl.t,
                x: view.x.iter().map(|v| v * b).collect(),
                p: view.p.iter().map(|v| v * p_h).collect(),
                h: view.h.iter().map(|v| v * film_scale).collect(),
            });
        }
        st.remember(lvl, &coeffs);
        observe(k);
    }
    Ok(run)
}

/// The scaling of one (sub-)level: the dimensionless coefficients and the Hertzian scales.
#[derive(Debug, Clone, Copy)]
struct LevelScales {
    c: Coefficients,
    /// Hertzian half-width (m).
    b: f64,
    /// Hertzian pressure (Pa).
    p_h_pa: f64,
}

/// The number of equal internal sub-steps from `a` to `b`: `⌈ln(ratio)/ln(1 + max_change)⌉`
/// for the largest ratio of the load, the radius or the Hertzian half-width, so that the
/// sub-steps would change them by at most `1 + max_change` each if the change were
/// geometric. (The sub-steps are linear in time, which follows a load rising from almost
/// nothing at the start of an event better than a geometric path: their first change is then
/// larger.)
fn substeps(a: &TimeLevel, b: &TimeLevel, max_change: f64) -> usize {
    if !(max_change > 0.0 && max_change.is_finite()) {
        return 1;
    }
    let ln = |x: f64, y: f64| (x / y).ln().abs();
    let bw = |l: &TimeLevel| (l.load_per_length * l.radius).sqrt();
    let change = ln(b.load_per_length, a.load_per_length)
        .max(ln(b.radius, a.radius))
        .max(ln(bw(b), bw(a)));
    let n = (change / (1.0 + max_change).ln()).ceil();
    if n.is_finite() {
        (n as usize).clamp(1, MAX_SUBSTEPS)
    } else {
        1
    }
}

/// Most internal sub-steps between two time levels.
pub const MAX_SUBSTEPS: usize = 64;

/// The conditions at fraction `s ∈ (0, 1)` of the way from `a` to `b` (linear in time).
fn interpolate(a: &TimeLevel, b: &TimeLevel, s: f64) -> TimeLevel {
    let lin = |x: f64, y: f64| x + s * (y - x);
    TimeLevel {
        t: lin(a.t, b.t),
        load_per_length: lin(a.load_per_length, b.load_per_length),
        radius: lin(a.radius, b.radius),
        u_e: lin(a.u_e, b.u_e),
        u_s: lin(a.u_s, b.u_s),
    }
}

/// The extended grid of [`FarField`] holds up to this many times the grid's nodes (a domain
/// that grows more from one level to the next takes the direct sum, O(N) a point). On the
/// paper's histories at 1025 nodes two remaps after the steady start and three at
/// t ≈ 5.8 ms reach 2.4–4.2 times the previous grid's width.
const FAR_FIELD_NODES: usize = 8;

/// The transient driver's state between levels: the solver, the last two levels' physical
/// state and the buffers of the time derivative and the warm start.
struct Stepper<'a> {
    solver: LevelSolver,
    /// Most recent last (at most 2 kept).
    hist: Vec<History>,
    p_phys: Vec<f64>,
    p_old_buf: Vec<f64>,
    rhs: Vec<f64>,
    x: Vec<f64>,
    /// The current grid in metres, and a past level's `ρ̄h` on it.
    x_phys: Vec<f64>,
    rho_h: Vec<f64>,
    far: FarField,
    u_ref: f64,
    e_prime: f64,
    lubricant: &'a Lubricant,
    rheo: crate::lubricant::Rheology,
    opts: &'a TransientOptions,
    /// The grid-scale factor of the current level ([`TransientOptions::grid_scale`]).
    scale: f64,
    /// Whether the current level's flooded domain extends the inlet to both sides.
    both_sides: bool,
}

impl Stepper<'_> {
    /// Moes' central film at a level's conditions (`contact`) in its Hertzian units
    /// (`h R / b²`), 0 where `u_e = 0`.
    fn formula_film(&self, lvl: &TimeLevel, contact: &LineContact) -> f64 {
        if lvl.u_e == 0.0 {
            return 0.0;
        }
        let lub = self.lubricant;
        central_film_guess(
            contact.moes_m(lub.eta0),
            contact.moes_l(lub.eta0, lub.alpha()),
            self.opts.elasticity == Elasticity::Elastic,
        )
    }

    /// The scaling of a level (validated conditions).
    fn scales(&self, lvl: &TimeLevel) -> (LevelScales, LineContact) {
        let contact = LineContact::new(lvl.load_per_length, lvl.radius, lvl.u_e, self.e_prime)
            .expect("validated");
        let b = contact.hertz_half_width();
        let p_h = contact.hertz_pressure();
        let r = lvl.radius;
        let c = Coefficients {
            lambda: 12.0 * self.u_ref * self.lubricant.eta0 * r * r / (b * b * b * p_h),
            u: lvl.u_e / self.u_ref,
            squeeze: 0.0,
            curvature: 1.0,
            p_h,
            film_scale: b * b / r,
            u_s: lvl.u_s,
            wedge: self.opts.wedge,
            elastic: self.opts.elasticity == Elasticity::Elastic,
            asperity: self.opts.roughness,
        };
        (LevelScales { c, b, p_h_pa: p_h }, contact)
    }

    /// Moves the grid to the level's domain for an estimated central film `h_central`
    /// (Hertzian units), entrainment direction `u`, `R/b` and whether the film is growing
    /// fast ([`flooded_domain`]).
    fn place_grid(&mut self, h_central: f64, u: f64, radius_over_half_width: f64, growing: bool) {
        let (xa, xb) = match self.opts.domain {
            TransientDomain::Fixed(xa, xb) => (xa * self.scale, xb * self.scale),
            TransientDomain::Flooded => {
                // Scaled within the parabolic gap's range.
                let cap = crate::steady::parabolic_range(radius_over_half_width);
                let (xa, xb) = flooded_domain(
                    h_central,
                    u,
                    radius_over_half_width,
                    self.both_sides,
                    growing,
                );
                ((xa * self.scale).max(-cap), (xb * self.scale).min(cap))
            }
        };
        self.solver.set_domain(xa, xb);
    }

    /// The first level: the steady solution, or the state at rest.
    fn start(&mut self, lvl: &TimeLevel) -> Result<(SolveInfo, LevelScales), EhlError> {
        let (sc, contact) = self.scales(lvl);
        let info = match self.opts.start {
            Start::Steady => {
                if lvl.u_e == 0.0 {
                    return Err(EhlError::invalid(
                        "u_e",
                        0.0,
                        "non-zero at the first level when starting from the steady solution (give an initial film constant for pure squeeze)",
                    ));
                }
                let lub = self.lubricant;
                let guess = central_film_guess(
                    contact.moes_m(lub.eta0),
                    contact.moes_l(lub.eta0, lub.alpha()),
                    sc.c.elastic,
                );
                self.place_grid(guess, sc.c.u, lvl.radius / sc.b, false);
                self.solver
                    .solve_steady(&sc.c, &self.rheo, guess, &self.opts.multigrid)
                    .map_err(|e| self.unresolved(e, lvl, guess))?
            }
            Start::FilmConstant(h0) => {
                if !(h0.is_finite() && h0 > 0.0) {
                    return Err(EhlError::invalid("initial_h0", h0, "finite and > 0 m"));
                }
                // From rest: P = 0, undeformed film. Not a solution of the equations: the
                // initial condition of the squeeze problem.
                self.place_grid(h0 / sc.c.film_scale, sc.c.u, lvl.radius / sc.b, false);
                self.p_phys.fill(0.0);
                self.solver.rhs_mut().fill(0.0);
                self.solver
                    .set_state(&self.p_phys, h0 / sc.c.film_scale, &sc.c, &self.rheo);
                SolveInfo {
                    nodes: self.opts.nodes,
                    converged: true,
                    ..Default::default()
                }
            }
        };
        self.check_film()?;
        Ok((info, sc))
    }

    /// A level after the first: the BDF time derivative from the kept history, the warm start
    /// extrapolated from it, then the solver.
    fn step(&mut self, lvl: &TimeLevel) -> Result<(SolveInfo, LevelScales), EhlError> {
        let (mut sc, contact) = self.scales(lvl);
        let (b, p_h, r) = (sc.b, sc.p_h_pa, lvl.radius);
        let n_h = self.hist.len();
        let prev_t = self.hist[n_h - 1].t;
        let dt = lvl.t - prev_t;
        let use_bdf2 = self.opts.scheme == TimeScheme::Bdf2 && n_h >= 2;
        let (c0, c1, c2) = if use_bdf2 {
            let w = dt / (prev_t - self.hist[n_h - 2].t);
            ((1.0 + 2.0 * w) / (1.0 + w), -(1.0 + w), w * w / (1.0 + w))
        } else {
            (1.0, -1.0, 0.0)
        };
        sc.c.squeeze = c0 * b / (self.u_ref * dt);
        let factor = r / (self.u_ref * b * dt);
        // The grid for the film expected: the larger of the previous level's central film and
        // the steady film at this level's conditions (a film growing fast needs the longer
        // inlet of the film it grows towards).
        let h_prev = prev_central_film(&self.hist[n_h - 1], b, r);
        let h_steady = self.formula_film(lvl, &contact);
        let h_formula = h_steady * (b * b / r);
        // A growing film: its growth over the last step (or, after the first level, the
        // growth of Moes' film from the previous level's conditions to this one's, which
        // the formula's own error does not bias), as a rate over the time the lubricant
        // takes to cross a half-width.
        let growth = if n_h >= 2 {
            let older = prev_central_film(&self.hist[n_h - 2], b, r);
            let w = dt / (prev_t - self.hist[n_h - 2].t);
            w * (h_prev - older) / older.abs().max(1e-300)
        } else {
            let before = self.hist[n_h - 1].h_formula;
            if h_formula > 0.0 && before > 0.0 {
                h_formula / before - 1.0
            } else {
                (h_steady - h_prev) / h_prev.abs().max(1e-300)
            }
        };
        let growing = growth > 0.0
            && (lvl.u_e == 0.0 || growth * b / (lvl.u_e.abs() * dt) > self.opts.growth_per_transit);
        self.place_grid(h_prev.max(h_steady), sc.c.u, r / b, growing);
        // An outlet spike of the two levels before: the predicted position and the previous
        // one (m), the grid moved so that the spike keeps its place between the nodes.
        let spike = self.follow_spike(lvl, dt, b);
        self.x.copy_from_slice(self.solver.level().x);
        for (xp, xi) in self.x_phys.iter_mut().zip(&self.x) {
            *xp = xi * b;
        }
        self.hist[n_h - 1].rho_h_on(&self.x_phys, &mut self.far, &mut self.rho_h);
        for (r, v) in self.rhs.iter_mut().zip(&self.rho_h) {
            *r = factor * c1 * v;
        }
        if c2 != 0.0 {
            self.hist[n_h - 2].rho_h_on(&self.x_phys, &mut self.far, &mut self.rho_h);
            for (r, v) in self.rhs.iter_mut().zip(&self.rho_h) {
                *r += factor * c2 * v;
            }
        }
        self.solver.rhs_mut().copy_from_slice(&self.rhs);
        // Warm start: previous pressure remapped to the current grid and scaling.
        let prev = &self.hist[n_h - 1];
        warm_start_pressure(&self.x, b, p_h, &prev.x, &prev.p, &mut self.p_phys);
        let mut hc_guess = prev_central_film(prev, b, r);
        if n_h >= 2 {
            // Linear extrapolation in time at the same physical points (the start is then
            // O(Δt²) from the solution instead of O(Δt)).
            let older = &self.hist[n_h - 2];
            let w = dt / (prev.t - older.t);
            warm_start_pressure(&self.x, b, p_h, &older.x, &older.p, &mut self.p_old_buf);
            extrapolate_start(&mut self.p_phys, &self.p_old_buf, w);
            hc_guess = (1.0 + w) * hc_guess - w * prev_central_film(older, b, r);
        }
        if let Some((s_new, s_prev)) = spike {
            // Next to the spike, the previous pressure moved with it.
            let prev = &self.hist[n_h - 1];
            let dx = self.x_phys[1] - self.x_phys[0];
            let n = self.x_phys.len();
            for (i, (o, &xp)) in self.p_phys.iter_mut().zip(&self.x_phys).enumerate() {
                if i == 0 || i + 1 == n || (xp - s_new).abs() > spike::WINDOW as f64 * dx {
                    continue;
                }
                if let Some(p) = pressure_at(&prev.x, &prev.p, xp - (s_new - s_prev)) {
                    *o = p / p_h;
                }
            }
        }
        carry_the_load(&self.x, &mut self.p_phys);
        self.solver
            .set_state_central_film(&self.p_phys, hc_guess, &sc.c, &self.rheo);
        let info = self
            .solver
            .iterate(&sc.c, &self.rheo, &self.opts.multigrid)
            .and_then(|i| self.check_film().map(|_| i))
            .map_err(|e| self.unresolved(e, lvl, hc_guess.max(h_prev).max(h_steady)))?;
        Ok((info, sc))
    }

    /// Where the two levels before this one hold an outlet spike and the grid resolves it
    /// (the module `spike`): moves the grid (just placed for the level) towards −x by under a
    /// spacing so that the spike's predicted position falls where the last one fell between
    /// the nodes, and returns that position and the last one (m). `dt` is the level's time
    /// step and `b` its half-width (m).
    fn follow_spike(&mut self, lvl: &TimeLevel, dt: f64, b: f64) -> Option<(f64, f64)> {
        let n_h = self.hist.len();
        if !self.opts.track_spike
            || self.opts.domain != TransientDomain::Flooded
            || n_h < 2
            || lvl.u_e == 0.0
        {
            return None;
        }
        let (prev, older) = (&self.hist[n_h - 1], &self.hist[n_h - 2]);
        // Entrainment in one direction over the three levels (not zero at any of them).
        let same_way = prev.u_e * lvl.u_e > 0.0 && older.u_e * lvl.u_e > 0.0;
        let x = self.solver.level().x;
        let dx = x[1] - x[0];
        if !same_way || dx > spike::MAX_SPACING {
            return None;
        }
        let s1 = spike::position(&prev.x, &prev.p, prev.p_h)?;
        let s0 = spike::position(&older.x, &older.p, older.p_h)?;
        let pdx = prev.x[1] - prev.x[0];
        if (s1 - s0).abs() > spike::MAX_MOVE * pdx {
            return None;
        }
        let w = dt / (prev.t - older.t);
        let s = s1 + w * (s1 - s0);
        let phase = spike::phase(prev.x[0], pdx, s1);
        let shift = spike::grid_shift(x[0] * b, dx * b, s, phase) * dx;
        let (xa, xb) = (x[0] - shift, x[x.len() - 1] - shift);
        self.solver.set_domain(xa, xb);
        Some((s, s1))
    }

    /// A failure on a grid that does not resolve the contact (estimated central film
    /// `h_central`, Hertzian units) is reported as [`EhlError::Unresolved`].
    fn unresolved(&self, e: EhlError, lvl: &TimeLevel, h_central: f64) -> EhlError {
        let view = self.solver.level();
        let n = view.x.len();
        let res = crate::derived::resolution((view.x[0], view.x[n - 1]), n, h_central);
        if res.adequate {
            return e;
        }
        let residual = match &e {
            EhlError::NotConverged { residual, .. }
            | EhlError::ViscosityOverflow { residual, .. } => Some(*residual),
            EhlError::Unresolved { residual, .. } => *residual,
            _ => None,
        };
        let contact = LineContact::new(lvl.load_per_length, lvl.radius, lvl.u_e, self.e_prime)
            .expect("validated");
        let lub = self.lubricant;
        EhlError::Unresolved {
            moes_m: contact.moes_m(lub.eta0),
            moes_l: contact.moes_l(lub.eta0, lub.alpha()),
            nodes: n,
            residual,
            nodes_needed: res.nodes_needed,
        }
    }

    /// Refuses a state whose film is not positive everywhere.
    fn check_film(&self) -> Result<(), EhlError> {
        let view = self.solver.level();
        let hmin = view.h.iter().copied().fold(f64::INFINITY, f64::min);
        if hmin.is_nan() || hmin <= 0.0 {
            return Err(EhlError::FilmCollapsed {
                h_min: hmin,
                nodes: self.opts.nodes,
            });
        }
        Ok(())
    }

    /// Keeps the solved level's physical state for the time derivative of later levels.
    fn remember(&mut self, lvl: &TimeLevel, sc: &LevelScales) {
        let view = self.solver.level();
        let (b, r) = (sc.b, lvl.radius);
        let film_scale = b * b / r;
        let mut hnew = if self.hist.len() >= 2 {
            self.hist.remove(0)
        } else {
            History::default()
        };
        hnew.x.clear();
        hnew.x.extend(view.x.iter().map(|v| v * b));
        hnew.p.clear();
        hnew.p.extend(view.p.iter().map(|v| v * sc.p_h_pa));
        hnew.rho.clear();
        hnew.rho.extend_from_slice(view.rho);
        hnew.v.clear();
        // v = h − h₀ − x²/(2R) = (b²/R)(H − H₀ − X²/2).
        let h0d = view.h0;
        hnew.v.extend(
            view.x
                .iter()
                .zip(view.h)
                .map(|(&xx, &hh)| film_scale * (hh - h0d - 0.5 * xx * xx)),
        );
        hnew.h0 = h0d * film_scale;
        hnew.radius = r;
        hnew.b = b;
        hnew.p_h = sc.p_h_pa;
        hnew.t = lvl.t;
        hnew.u_e = lvl.u_e;
        let (_, contact) = self.scales(lvl);
        hnew.h_formula = self.formula_film(lvl, &contact) * film_scale;
        self.hist.push(hnew);
    }
}

/// The physical result of a solved level (`u` the signed dimensionless speed: its sign names
/// the outlet side).
fn step_result(
    view: &LevelView<'_>,
    lvl: &TimeLevel,
    u: f64,
    (b, p_h, r): (f64, f64, f64),
    info: &SolveInfo,
    traction: Option<(&ShearModel, f64, &mut TractionWork)>,
) -> StepResult {
    let t = lvl.t;
    let film_scale = b * b / r;
    let asperity_load = crate::steady::asperity_load(view.pa, view.x[1] - view.x[0]) * p_h * b;
    let traction = traction.and_then(|(model, eta0, work)| {
        work.fill(view, b, p_h, film_scale, eta0);
        let profile = FilmProfile {
            x: &work.x,
            p: &work.p,
            h: &work.h,
            eta: &work.eta,
        };
        let cond = TractionConditions {
            sliding_speed: lvl.u_s,
            entrainment_speed: lvl.u_e,
            load_per_length: lvl.load_per_length,
        };
        film_traction(&profile, &cond, model, &mut work.profile).ok()
    });
    let dimless = summarize(view.x, view.p, view.h, crate::derived::Outlet::of_speed(u));
    let sum: FilmSummary = dimless.scaled(b, film_scale, p_h);
    let n = view.x.len();
    let resolution = crate::derived::resolution((view.x[0], view.x[n - 1]), n, dimless.h_central);
    StepResult {
        resolution,
        domain: (view.x[0], view.x[n - 1]),
        inlet_pressure: inlet_pressure(view.x, view.p, u),
        t,
        h_central: sum.h_central,
        h_min: sum.h_min,
        x_h_min: sum.x_h_min,
        p_max: sum.p_max,
        h0: view.h0 * film_scale,
        load_error: info.load_error,
        residual: info.residual,
        film_error: info.film_error,
        iterations: info.iterations,
        cycles: info.cycles,
        substeps: 1,
        converged: info.converged,
        b,
        p_h,
        asperity_load,
        traction,
    }
}

/// Reused buffers of a level's traction: the profile in SI units and the stresses.
#[derive(Debug, Default)]
struct TractionWork {
    x: Vec<f64>,
    p: Vec<f64>,
    h: Vec<f64>,
    eta: Vec<f64>,
    profile: TractionProfile,
}

impl TractionWork {
    fn fill(&mut self, view: &LevelView<'_>, b: f64, p_h: f64, film_scale: f64, eta0: f64) {
        let fill = |out: &mut Vec<f64>, v: &[f64], s: f64| {
            out.clear();
            out.extend(v.iter().map(|x| x * s));
        };
        fill(&mut self.x, view.x, b);
        fill(&mut self.p, view.p, p_h);
        fill(&mut self.h, view.h, film_scale);
        fill(&mut self.eta, view.eta, eta0);
    }
}

/// The pressure (Pa, not below zero) of a level with nodes `x` (m, uniform) and pressure `p`
/// (Pa) at the point `at` (m), interpolated between the nodes; `None` outside its grid.
fn pressure_at(x: &[f64], p: &[f64], at: f64) -> Option<f64> {
    let s = (at - x[0]) / (x[1] - x[0]);
    (s >= 0.0 && s <= (x.len() - 1) as f64).then(|| crate::problem::interp_at_index(p, s).max(0.0))
}

/// Warm start: the previous level's physical pressure (`prev_x`, `prev_p` in m, Pa) on the
/// current dimensionless grid `x` (half-width `b`, pressure scale `p_h`), zero outside the old
/// grid and at the ends. With no pressure to start from (a start from rest) a Hertzian
/// profile is used instead: the active set needs a pressurised zone to start.
fn warm_start_pressure(
    x: &[f64],
    b: f64,
    p_h: f64,
    prev_x: &[f64],
    prev_p: &[f64],
    out: &mut [f64],
) {
    for (o, xi) in out.iter_mut().zip(x) {
        *o = pressure_at(prev_x, prev_p, xi * b).map_or(0.0, |p| p / p_h);
    }
    let last = out.len() - 1;
    out[0] = 0.0;
    out[last] = 0.0;
    if out.iter().all(|&v| v <= 0.0) {
        for (o, xi) in out.iter_mut().zip(x) {
            *o = (1.0 - xi * xi).max(0.0).sqrt();
        }
        out[0] = 0.0;
        out[last] = 0.0;
    }
}

/// Scales a start pressure (Hertzian units, grid `x`) so that it carries the level's load
/// `∫P dX = π/2`; a start with no pressure left (an extrapolation through a falling load)
/// becomes the Hertzian pressure.
fn carry_the_load(x: &[f64], p: &mut [f64]) {
    let dx = x[1] - x[0];
    let load = |p: &[f64]| dx * p.iter().sum::<f64>();
    if !(load(p) > 0.0 && load(p).is_finite()) {
        let last = p.len() - 1;
        for (o, xi) in p.iter_mut().zip(x) {
            *o = (1.0 - xi * xi).max(0.0).sqrt();
        }
        p[0] = 0.0;
        p[last] = 0.0;
    }
    let g = load(p);
    if g > 0.0 && g.is_finite() {
        let s = std::f64::consts::FRAC_PI_2 / g;
        p.iter_mut().for_each(|v| *v *= s);
    }
}

/// The warm start's central film `H(0)` in the current scaling: the previous level's physical
/// central film `h(0) = h₀ + v(0)`.
fn prev_central_film(prev: &History, b: f64, r: f64) -> f64 {
    let film_scale = b * b / r;
    let s = (0.0 - prev.x[0]) / (prev.x[1] - prev.x[0]);
    let v0 = crate::problem::interp_at_index(&prev.v, s);
    (prev.h0 + v0) / film_scale
}

/// The quasi-steady film at each time level: the steady problem at the level's instantaneous
/// conditions (no squeeze term), each level warm-started from the last one that succeeded
/// (extrapolated linearly in time from the last two, as a transient level is).
/// A level with `u_e = 0` has no steady solution and gets an error, as does a level where the
/// solver fails; neither stops the run.
pub fn solve_quasi_steady(
    levels: &[TimeLevel],
    e_prime: f64,
    lubricant: &Lubricant,
    opts: &TransientOptions,
) -> Vec<Result<StepResult, EhlError>> {
    solve_quasi_steady_observed(levels, e_prime, lubricant, opts, &mut |_| {})
}

/// [`solve_quasi_steady`], calling `observe(k)` after each level `k` (0-based), solved or not,
/// e.g. for a progress bar.
pub fn solve_quasi_steady_observed(
    levels: &[TimeLevel],
    e_prime: f64,
    lubricant: &Lubricant,
    opts: &TransientOptions,
    observe: &mut dyn FnMut(usize),
) -> Vec<Result<StepResult, EhlError>> {
    let elastic = opts.elasticity == Elasticity::Elastic;
    let rheo = lubricant.rheology();
    let domain_for = |h_central: f64, u: f64, r_over_b: f64| match opts.domain {
        TransientDomain::Fixed(xa, xb) => (xa, xb),
        TransientDomain::Flooded => {
            let (up, down) = crate::steady::auto_domain(h_central, r_over_b);
            if u >= 0.0 { (up, down) } else { (-down, -up) }
        }
    };
    let (xa, xb) = domain_for(0.0, 1.0, f64::INFINITY);
    let mut solver = match LevelSolver::new(opts, xa, xb) {
        Ok(s) => s,
        Err(e) => return levels.iter().map(|_| Err(e.clone())).collect(),
    };
    let mut out = Vec::with_capacity(levels.len());
    // Last success: physical grid and pressure (reused buffers) and film constant.
    let mut prev_x = vec![0.0; opts.nodes];
    let mut prev_p = vec![0.0; opts.nodes];
    let mut prev_h0: Option<f64> = None;
    let mut prev_t = 0.0;
    let mut prev_u = 0.0f64;
    // The success before the last (x, p; t, h₀, u_e), for the extrapolation in time (as a
    // transient level's).
    let mut older_x = vec![0.0; opts.nodes];
    let mut older_p = vec![0.0; opts.nodes];
    let mut older: Option<(f64, f64, f64)> = None;
    let mut p_buf = vec![0.0; opts.nodes];
    let mut p_old_buf = vec![0.0; opts.nodes];
    let mut x_buf = vec![0.0; opts.nodes];
    let mut work = TractionWork::default();
    for (k, lvl) in levels.iter().enumerate() {
        let contact = match LineContact::new(lvl.load_per_length, lvl.radius, lvl.u_e, e_prime) {
            Ok(c) => c,
            Err(e) => {
                out.push(Err(e));
                observe(k);
                continue;
            }
        };
        if lvl.u_e == 0.0 {
            out.push(Err(EhlError::invalid(
                "u_e",
                0.0,
                "non-zero: no steady film without entrainment",
            )));
            observe(k);
            continue;
        }
        let b = contact.hertz_half_width();
        let p_h = contact.hertz_pressure();
        let r = lvl.radius;
        let u = lvl.u_e.abs();
        let film_scale = b * b / r;
        let coeffs = Coefficients {
            lambda: 12.0 * u * lubricant.eta0 * r * r / (b * b * b * p_h),
            u: lvl.u_e.signum(),
            squeeze: 0.0,
            curvature: 1.0,
            p_h,
            film_scale,
            u_s: lvl.u_s,
            wedge: opts.wedge,
            elastic,
            asperity: opts.roughness,
        };
        let guess = central_film_guess(
            contact.moes_m(lubricant.eta0),
            contact.moes_l(lubricant.eta0, lubricant.alpha()),
            elastic,
        );
        // The domain of `camehl steady` for these conditions.
        let (xa, xb) = domain_for(guess, coeffs.u, r / b);
        solver.set_domain(xa, xb);
        let result = match prev_h0 {
            Some(h0) => {
                x_buf.copy_from_slice(solver.level().x);
                warm_start_pressure(&x_buf, b, p_h, &prev_x, &prev_p, &mut p_buf);
                let mut h0 = h0;
                if let Some((t_old, h0_old, u_old)) = older {
                    // Linear extrapolation from the last two angles at the same physical points,
                    // not across a reversal of u_e (the steady film vanishes there).
                    let w = (lvl.t - prev_t) / (prev_t - t_old);
                    let same_sign =
                        u_old.signum() == prev_u.signum() && prev_u.signum() == coeffs.u;
                    if same_sign && w.is_finite() && w > 0.0 && w <= 2.0 {
                        warm_start_pressure(&x_buf, b, p_h, &older_x, &older_p, &mut p_old_buf);
                        for (p1, p2) in p_buf.iter_mut().zip(&p_old_buf) {
                            *p1 = ((1.0 + w) * *p1 - w * p2).max(0.0);
                        }
                        h0 = (1.0 + w) * h0 - w * h0_old;
                    }
                }
                solver.rhs_mut().fill(0.0);
                solver.set_state(&p_buf, h0 / film_scale, &coeffs, &rheo);
                solver.iterate(&coeffs, &rheo, &opts.multigrid)
            }
            None => solver.solve_steady(&coeffs, &rheo, guess, &opts.multigrid),
        };
        let view = solver.level();
        let hmin = view.h.iter().copied().fold(f64::INFINITY, f64::min);
        match result {
            Ok(info) if hmin > 0.0 => {
                out.push(Ok(step_result(
                    &view,
                    lvl,
                    coeffs.u,
                    (b, p_h, r),
                    &info,
                    opts.traction
                        .as_ref()
                        .map(|m| (m, lubricant.eta0, &mut work)),
                )));
                older = prev_h0.map(|h| (prev_t, h, prev_u));
                std::mem::swap(&mut older_x, &mut prev_x);
                std::mem::swap(&mut older_p, &mut prev_p);
                for ((px, pp), (&xd, &pd)) in prev_x
                    .iter_mut()
                    .zip(prev_p.iter_mut())
                    .zip(view.x.iter().zip(view.p))
                {
                    *px = xd * b;
                    *pp = pd * p_h;
                }
                prev_h0 = Some(view.h0 * film_scale);
                prev_t = lvl.t;
                prev_u = lvl.u_e;
            }
            Ok(info) => {
                out.push(Err(EhlError::FilmCollapsed {
                    h_min: hmin,
                    nodes: info.nodes,
                }));
                prev_h0 = None;
                older = None;
            }
            Err(e) => {
                out.push(Err(e));
                prev_h0 = None;
                older = None;
            }
        }
        observe(k);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The start of a level: the linear extrapolation where it is above the floor, the floor
    /// (half the previous pressure) where the extrapolation would cut a pressurised node off,
    /// zero where the previous level was cavitated (hand-computed, w = 1 and w = ½).
    #[test]
    fn start_is_the_floored_extrapolation() {
        let prev = [0.0, 1.0, 2.0, 1.0, 0.0, 0.0];
        let older = [0.0, 0.5, 3.0, 3.0, 1.0, 0.0];
        let mut p = prev;
        extrapolate_start(&mut p, &older, 1.0);
        assert_eq!(p, [0.0, 1.5, 1.0, 0.5, 0.0, 0.0]);
        let mut p = prev;
        extrapolate_start(&mut p, &older, 0.5);
        assert_eq!(p, [0.0, 1.25, 1.5, 0.5, 0.0, 0.0]);
        // Every node pressurised at the previous level is pressurised at the start.
        assert!(prev.iter().zip(&p).all(|(a, b)| (*a > 0.0) == (*b > 0.0)));
    }

    /// A past level with a Hertzian pressure on [−4.5b, 1.5b] and its own deflection.
    fn hertzian_history(n: usize) -> History {
        let (b, r, p_h) = (1e-4, 0.01, 0.5e9);
        let dxh = 6.0 / (n - 1) as f64;
        let xh: Vec<f64> = (0..n).map(|i| -4.5 + i as f64 * dxh).collect();
        let ph: Vec<f64> = xh
            .iter()
            .enumerate()
            .map(|(i, x)| {
                if i == 0 || i == n - 1 {
                    0.0
                } else {
                    (1.0 - x * x).max(0.0).sqrt()
                }
            })
            .collect();
        let mut d = vec![0.0; n];
        FftDeflection::new(n).apply(&ph, dxh, &mut d);
        History {
            x: xh.iter().map(|x| x * b).collect(),
            p: ph.iter().map(|p| p * p_h).collect(),
            rho: ph.iter().map(|p| 1.0 + 0.1 * p).collect(),
            v: d.iter().map(|d| -b * b / r * d).collect(),
            h0: 2e-7,
            radius: r,
            b,
            p_h,
            t: 0.0,
            u_e: 1.0,
            h_formula: 0.0,
        }
    }

    /// `ρ̄h` on a grid reaching past the old one on both sides: the extended-grid deflection
    /// against the direct sum over the old nodes at each point (`docs/formulation.md` §10,
    /// the remap of the time derivative), inside identical, outside to 1e-7 of the largest
    /// `ρ̄h` (measured 8.4e-9: the cubic interpolation of the far field between the nodes);
    /// and the direct sum where the extension does not fit; on a grid almost four times as
    /// wide, the doubled products of a far field of 8 × 129 nodes to the same 1e-7.
    #[test]
    fn far_field_by_fft_matches_the_direct_sum() {
        let hist = hertzian_history(129);
        let b = hist.b;
        let xp: Vec<f64> = (0..301).map(|i| (-7.0 + i as f64 * 0.035) * b).collect();
        let direct: Vec<f64> = xp.iter().map(|&x| hist.rho_h_at(x)).collect();
        let mut far = FarField::new(129, 2 * 129);
        let mut out = vec![0.0; xp.len()];
        hist.rho_h_on(&xp, &mut far, &mut out);
        let scale = direct.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut worst = 0.0f64;
        for ((&x, a), d) in xp.iter().zip(&out).zip(&direct) {
            let inside = x >= hist.x[0] && x <= hist.x[128];
            if inside {
                assert_eq!(a, d, "inside at x = {x}");
            }
            worst = worst.max((a - d).abs() / scale);
        }
        eprintln!("largest difference / film: {worst:.1e}");
        assert!(worst < 1e-7, "{worst:.2e}");
        // Too small a far field: the direct sum, exactly.
        let mut small = FarField::new(129, 130);
        hist.rho_h_on(&xp, &mut small, &mut out);
        assert_eq!(out, direct);
        // A grid almost four times as wide (as the first levels after the steady start
        // reach): the far field of the doubled products (8 × 129 nodes) against the direct sum, where
        // one of 2 × 129 nodes takes the direct sum.
        let wide: Vec<f64> = (0..461).map(|i| (-15.0 + i as f64 * 0.05) * b).collect();
        let direct: Vec<f64> = wide.iter().map(|&x| hist.rho_h_at(x)).collect();
        let mut out = vec![0.0; wide.len()];
        hist.rho_h_on(&wide, &mut far, &mut out);
        assert_eq!(out, direct, "beyond the capacity: the direct sum");
        let mut far = FarField::new(129, FAR_FIELD_NODES * 129);
        hist.rho_h_on(&wide, &mut far, &mut out);
        let scale = direct.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let worst = out
            .iter()
            .zip(&direct)
            .fold(0.0f64, |m, (a, d)| m.max((a - d).abs() / scale));
        eprintln!("wide grid: largest difference / film: {worst:.1e}");
        assert!(worst > 0.0, "the far field by FFT, not the direct sum");
        assert!(worst < 1e-7, "{worst:.2e}");
    }
}

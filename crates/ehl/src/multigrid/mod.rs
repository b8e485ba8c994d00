//! Newton–multigrid solution of the discrete line-contact problem.
//!
//! The discrete problem of `crate::problem` is a nonlinear complementarity problem: Reynolds
//! with cavitation at every node, the film through the elastic kernel, and the load balance
//! fixing the film constant `H₀`. It is solved by a projected Newton iteration whose linear
//! systems are solved by multigrid, inside a full-multigrid (FMG) start:
//!
//! - **FMG.** The problem is solved first on the coarsest grid of the hierarchy (Hertzian
//!   start, `H₀` from Moes' central film), then on each finer grid from the cubic
//!   interpolation of the coarser solution, each to a fraction of its own discretisation error
//!   (measured by the change of the central film from the coarser grid), then on the finest
//!   grid to the tolerance (below). Every grid of the hierarchy is `n_k = 2^k (n_0 − 1) + 1`
//!   nodes on the same domain. From a close start (a time level started from the
//!   extrapolation of the previous ones) the Newton steps are taken on the finest grid alone,
//!   and if they have not converged after a given number, an FMG pass from the start
//!   (injected to the coarser grids) and Newton steps on the finest grid follow.
//! - **Newton step.** At the current state the held nodes are found (cavitated, the equation
//!   not asking for pressure), the equations are linearised (`crate::problem::linearise`)
//!   and the correction `(δP, δH₀)` of `A z = r` is found by FGMRES preconditioned by multigrid
//!   cycles on the linearised equations (`linear`, with the banded relaxation of
//!   `smoother` and the exact bordered solve on the coarsest grid), to a relative residual
//!   [`MultigridOptions::linear_tolerance`] (near convergence no tighter than it takes to
//!   bring the residual to a tenth of the tolerance, `forcing_term`). Near the solution
//!   (merit below [`MultigridOptions::preconditioner_reuse`]) and while the held set stands,
//!   a step keeps the previous step's preconditioner — the coarse grids' operators, the
//!   smoothers and the coarsest grid's factors — and linearises only its own grid: FGMRES
//!   needs the operator exact, not the preconditioner. Before the
//!   linearisation the pressure tails far from the contact (below 10⁻⁴ of the largest
//!   pressure) where a dry node asks for pressure are solved as one-dimensional obstacle
//!   problems (`tail`), and each free boundary is
//!   walked into the cavitated zone as far as the equations ask for pressure (kept if it does
//!   not raise the merit): the held set alone moves a boundary one node per step, near an
//!   entrainment reversal the outlet moves tens of nodes per time step, and the edge of a
//!   tail of `10⁻⁷ p_H` on a wide flooded domain can move a hundred nodes.
//! - **Globalisation.** `P ← max(P + t δP, 0)` (held nodes stay at zero), `H₀ ← H₀ + t δH₀`,
//!   with `t = 1, ½, … ¹⁄₃₂` until the merit (the larger of the relative residual with the
//!   complementarity violation and the relative load error, `crate::problem::Level::merit`)
//!   decreases and the film stays positive where the fluid is pressurised. Where the line
//!   search cuts the step, a watchdog (Chamberlain, Powell, Lemaréchal & Pedersen 1982) takes
//!   the full step and up to [`MultigridOptions::watchdog_steps`] Newton steps from it (and
//!   up to [`MultigridOptions::watchdog_fast_steps`] more while each of them at least halves
//!   the merit), and
//!   keeps them if they reach a lower merit than the line search; next to an outlet pressure
//!   spike resolved by a node, where the flow coefficient changes by orders of magnitude
//!   between neighbours, the full step raises the merit although it heads for the solution.
//!   The watchdog runs on every grid: on the coarse grids of the FMG start it lets the few
//!   steps allowed there reach their goal.
//! - **Stopping.** Converged means the relative residual and the load error are below
//!   [`MultigridOptions::tolerance`] **and** the estimated error of the films users read —
//!   `H₀`, the central film and the minimum film — is below
//!   [`MultigridOptions::film_tolerance`] times the minimum film. The estimate is the last
//!   step's change of those films times the observed contraction (the ratio of the last two
//!   changes, or the linear solve's residual reduction if larger): a residual test alone
//!   cannot see a slowly converging film where the film is a small difference of large terms.
//!
//! Every array is allocated when the hierarchy is built; a solve allocates nothing.

mod band;
mod linear;
mod smoother;
mod tail;
mod transfer;

use crate::error::EhlError;
use crate::fluid::Fluid;
use crate::problem::{Coefficients, Level, interp_at};
use linear::{CycleParams, Krylov, LinearLevel};

/// V- or W-cycles of the linear multigrid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CycleKind {
    /// γ = 1.
    #[default]
    V,
    /// γ = 2.
    W,
}

/// Options of the Newton–multigrid solver.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct MultigridOptions {
    /// Number of grids; `None` chooses a coarsest grid of about 33 nodes. The linear solves
    /// stop at the first of them whose spacing resolves the Hertz zone ([`COARSEST_SPACING`]
    /// half-widths; at most 129 nodes, solved by dense LU).
    pub levels: Option<usize>,
    /// V- or W-cycles.
    pub cycle: CycleKind,
    /// Relaxation sweeps before the coarse-grid correction ν₁.
    pub pre_sweeps: usize,
    /// Relaxation sweeps after the coarse-grid correction ν₂.
    pub post_sweeps: usize,
    /// Largest number of Newton steps on the finest grid (the watchdog's not counted).
    pub max_iterations: usize,
    /// Largest number of Newton steps on each coarser grid of the FMG start.
    pub fmg_iterations: usize,
    /// Tolerance on the relative residual and on the relative load error.
    pub tolerance: f64,
    /// Tolerance on the estimated algebraic error of `H₀`, the central and the minimum film,
    /// relative to the minimum film.
    pub film_tolerance: f64,
    /// Relative residual to which each Newton step's linear system is solved (looser where
    /// that would take the residual below a tenth of [`Self::tolerance`]: `forcing_term`).
    pub linear_tolerance: f64,
    /// Largest number of FGMRES iterations (multigrid cycles) per Newton step.
    pub krylov_iterations: usize,
    /// The merit below which a Newton step keeps the previous step's preconditioner (the
    /// coarse grids' operators, the smoothers and the coarsest grid's factors) while the held
    /// set stands, and linearises only the grid of the step itself; 0 prepares every step
    /// anew. A kept preconditioner whose linear solve does not reach the tolerance is made
    /// anew and the solve repeated.
    pub preconditioner_reuse: f64,
    /// Nonlinear relaxation sweeps (relinearised at every sweep) before each Newton step.
    pub nonlinear_sweeps: usize,
    /// Largest number of Newton steps of the watchdog after a step whose line search cut it
    /// (0: none).
    pub watchdog_steps: usize,
    /// Newton steps the watchdog may take past [`Self::watchdog_steps`] while each of them at
    /// least halves the merit (0: none).
    pub watchdog_fast_steps: usize,
    /// Whether each Newton step first settles the pressure tails far from the contact where a
    /// dry node asks for pressure (`tail`). On for time levels ([`Self::transient`]), whose
    /// tails move from one level to the next; off for a steady solve from the full-multigrid
    /// start, where it gains nothing: over the 4097-node Moes map it changes no cell's Newton
    /// steps, and over the 16385-node map it adds one to five steps in 5 of the 91 cells
    /// (`cargo run --release -p ehl --example multigrid_map -- 4097,16385 tails=1`).
    pub settle_tails: bool,
    /// Switch κ between Gauss–Seidel and distributive columns (`smoother`).
    pub switch: f64,
    /// Relaxation factor of the Gauss–Seidel columns.
    pub omega_gs: f64,
    /// Relaxation factor of the distributive columns.
    pub omega_ja: f64,
}

impl Default for MultigridOptions {
    fn default() -> Self {
        Self {
            levels: None,
            cycle: CycleKind::V,
            pre_sweeps: 2,
            post_sweeps: 1,
            max_iterations: 40,
            fmg_iterations: 4,
            tolerance: 1e-8,
            film_tolerance: 1e-6,
            linear_tolerance: 0.05,
            krylov_iterations: 24,
            preconditioner_reuse: 1e-3,
            nonlinear_sweeps: 1,
            watchdog_steps: 5,
            watchdog_fast_steps: 5,
            settle_tails: false,
            switch: 2.0,
            omega_gs: 1.0,
            omega_ja: 1.0,
        }
    }
}

impl MultigridOptions {
    /// The options of a time level (and of a quasi-steady angle), solved from the
    /// extrapolation of the previous levels: the residual and load tolerance 1e-6, the film
    /// tolerance 1e-4 of the minimum film, no nonlinear sweep before each Newton step (from a
    /// start this close it costs more than the Newton step it saves), V(1,1) cycles, and the
    /// pressure tails settled before each Newton step (on the paper's flat history, 18 % fewer
    /// Newton steps at 257 nodes and 13 % fewer multigrid cycles at 513; the films move by at
    /// most 1.6e-5 of themselves).
    /// Against a film tolerance of 1e-6, over the paper's flat and roller histories at
    /// 513 nodes and 0.5° of cam (241 levels each), the transient minimum and central films
    /// differ by at most 1.9e-5 (flat) and 1.6e-5 (roller) of themselves (the discretisation
    /// error of that grid is a median 0.03–0.08 %, `docs/cycle.md`), with 8 % (flat) and 5 %
    /// (roller) fewer multigrid cycles. The residual tolerance cannot follow: at 1e-4 a level
    /// of the reversal histories of the tests stops a step early with its film 2.6e-4 off (at
    /// 1e-5, 4.1e-5). Against V(2,1) on the paper's histories at 257, 513 and 1025 nodes, the
    /// Newton steps per level are the same within 2 % and the cycles within 4 %, and the
    /// levels cost 7, 11 and 12 % less (instructions executed, callgrind). The watchdog stops
    /// at its five steps (`watchdog_fast_steps = 0`): from the close start of a level, going
    /// on while its steps converge fast changes the mean Newton steps per level of the
    /// paper's histories by 1.6 % at most (513 … 4097 nodes, `cargo run --release -p cycle
    /// --example transient_histories -- 513,1025,2049,4097 wdx=5`).
    pub fn transient() -> Self {
        Self {
            tolerance: 1e-6,
            film_tolerance: 1e-4,
            nonlinear_sweeps: 0,
            pre_sweeps: 1,
            settle_tails: true,
            watchdog_fast_steps: 0,
            ..Self::default()
        }
    }

    fn cycle_params(&self) -> CycleParams {
        CycleParams {
            pre: self.pre_sweeps,
            post: self.post_sweeps,
            gamma: match self.cycle {
                CycleKind::V => 1,
                CycleKind::W => 2,
            },
            omega_gs: self.omega_gs,
            omega_ja: self.omega_ja,
            switch: self.switch,
        }
    }
}

/// What one Newton step on the finest grid did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NewtonStep {
    /// Relative residual after the step.
    pub residual: f64,
    /// Relative load error after the step.
    pub load_error: f64,
    /// Step length `t` of the line search (the shortest trial, ¹⁄₃₂, where no trial lowered the
    /// merit).
    pub step_length: f64,
    /// Whether no trial lowered the merit, so that the shortest trial was kept with the
    /// cavitation the full step predicts.
    pub merit_rose: bool,
    /// FGMRES iterations (multigrid cycles) of the step's linear solve.
    pub krylov_iterations: usize,
    /// Residual reduction the linear solve reached (its tolerance is
    /// [`MultigridOptions::linear_tolerance`]).
    pub linear_reduction: f64,
    /// Nodes held at zero pressure in the step's linearisation (the two ends included).
    pub held: usize,
    /// Pressurised nodes after the step.
    pub pressurised: usize,
    /// Change of `H₀` over the step.
    pub h0_change: f64,
    /// Newton steps of the watchdog after this step (where the line search cut it).
    pub watchdog_steps: usize,
    /// Whether the watchdog's state was kept (the step's other fields are those of the step
    /// itself).
    pub watchdog_kept: bool,
    /// Whether the step's linear solve used the previous step's preconditioner
    /// ([`MultigridOptions::preconditioner_reuse`]).
    pub preconditioner_kept: bool,
}

/// What the solver did.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SolveInfo {
    /// Nodes on the finest grid.
    pub nodes: usize,
    /// Grids used.
    pub levels: usize,
    /// Newton steps on the finest grid (the FMG start and the watchdog's steps not counted).
    pub iterations: usize,
    /// Newton steps of the watchdog on the finest grid, kept or not.
    pub watchdog_steps: usize,
    /// Multigrid cycles (FGMRES iterations) on the finest grid.
    pub cycles: usize,
    /// Work in units of one deflection (FFT product) on the finest grid, FMG start included.
    pub work_units: f64,
    /// Relative residual after each Newton step on the finest grid.
    pub residual_history: Vec<f64>,
    /// What each Newton step on the finest grid did.
    pub steps: Vec<NewtonStep>,
    /// Final relative residual.
    pub residual: f64,
    /// Final relative load-balance error `(g − ΔΣP)/g`.
    pub load_error: f64,
    /// Estimated algebraic error of the films (H₀, central, minimum), relative to the minimum
    /// film.
    pub film_error: f64,
    /// Geometric-mean residual reduction per Newton step.
    pub convergence_factor: f64,
    /// Whether the tolerances were met.
    pub converged: bool,
}

/// Grids a hierarchy on `n` nodes supports: `n = 2^(L−1) (n_0 − 1) + 1` with `n_0 ≥ min_coarse`.
pub fn auto_levels(n: usize, min_coarse: usize) -> usize {
    let mut levels = 1;
    let mut m = n;
    while m > 1 && (m - 1).is_multiple_of(2) && (m - 1) / 2 + 1 >= min_coarse {
        m = (m - 1) / 2 + 1;
        levels += 1;
    }
    levels
}

/// The start of a full-multigrid solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum FmgStart {
    /// A Hertzian pressure with `H₀` giving this central film (Hertzian units).
    Hertzian { central_film: f64 },
    /// The finest grid's current state, injected to the coarser grids (`central_film` is its
    /// estimated central film, which sets the grid the FMG starts on).
    Current { central_film: f64 },
}

impl FmgStart {
    fn central_film(&self) -> f64 {
        match *self {
            FmgStart::Hertzian { central_film } | FmgStart::Current { central_film } => {
                central_film
            }
        }
    }
}

/// What a watchdog did.
#[derive(Debug, Clone, Copy, Default)]
struct Watchdog {
    /// Newton steps taken.
    steps: usize,
    /// Multigrid cycles of their linear solves.
    cycles: usize,
    /// Whether its state was kept.
    kept: bool,
}

/// How a solve on one grid stops.
#[derive(Debug, Clone, Copy)]
struct Stop {
    max_iter: usize,
    tolerance: f64,
    film_tolerance: f64,
    /// FMG: the central film of the coarser grid's solution (the step stops at a fifth of the
    /// discretisation error it implies); `None` on the finest grid.
    coarser_central_film: Option<f64>,
}

/// What a solve on one grid did.
#[derive(Debug, Clone, Default)]
struct Outcome {
    iterations: usize,
    cycles: usize,
    residual: f64,
    load_error: f64,
    film_error: f64,
    watchdog_steps: usize,
    history: Vec<f64>,
    steps: Vec<NewtonStep>,
    converged: bool,
}

/// The grid hierarchy with all work arrays.
pub(crate) struct Hierarchy {
    levels: Vec<Level>,
    lins: Vec<LinearLevel>,
    krylov: Krylov,
    rhs: Vec<f64>,
    z: Vec<f64>,
    /// Row weights of the linear solve's norm and of the line search's merit.
    weights: Vec<f64>,
    /// Weight of the load row.
    load_weight: f64,
    /// Scratch of the relaxation.
    scratch: Vec<f64>,
    p_save: Vec<f64>,
    h0_save: f64,
    /// Work arrays of the pressure tails ([`tail::settle`]).
    tail: tail::TailWork,
    p_ls: Vec<f64>,
    /// The finest-grid pressure at the start of [`Self::iterate_escalating`].
    p_start: Vec<f64>,
    /// The last line search: the step length kept and whether the merit rose.
    last_step: (f64, bool),
    /// The measure ([`Level::measure`]) of the state the last line search accepted as a
    /// trial, while that state stands.
    trial_measure: Option<(f64, f64)>,
    /// The residuals `r_i` and term sizes `s_i` of the state the last line search accepted
    /// ([`Level::measure_at_load`]: `s_i` NaN where the measure does not count the node), and the
    /// grid and the generation of its fields they belong to: the next Newton system of that
    /// state takes them instead of evaluating them again.
    accepted: Accepted,
    /// The coarsest grid of the linear solves ([`coarsest_linear_level`]).
    coarsest: usize,
    /// The grid whose Newton steps the coarse operators, smoothers and dense factors were
    /// last prepared for, within the current [`Self::newton_mg`] (`None`: none).
    precond: Option<usize>,
}

impl std::fmt::Debug for Hierarchy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Hierarchy")
            .field("nodes", &self.nodes())
            .field("levels", &self.levels.len())
            .finish()
    }
}

/// The largest spacing (Hertzian half-widths) of the coarsest grid of the linear multigrid:
/// the coarse grids serve the correction of the contact's own error, which a grid with fewer
/// than about two intervals per half-width cannot represent (on the paper's cam histories,
/// flooded, stopping at a 33-node grid instead takes 2.5 times the cycles per time level). On
/// a wide (flooded) domain the linear solves stop at the first grid this fine.
pub const COARSEST_SPACING: f64 = 0.5;

/// The merit ratio per step below which the watchdog goes on past its
/// [`MultigridOptions::watchdog_steps`] (up to [`MultigridOptions::watchdog_fast_steps`]
/// more). From the full step next to an outlet spike the watchdog's Newton steps may first
/// creep, then converge fast. Stopped at its last step while its merit still falls, a
/// watchdog is dropped: the solve goes back to the line search's state, where the next step
/// is cut again and a new watchdog starts. Over the Moes map (91 cells) at 513, 1025, 2049 and
/// 4097 nodes the rule changes the Newton steps (the watchdog's counted) only at 2049 nodes:
/// 386 in all instead of 390, at most 10 in a cell instead of 14 (`cargo run --release -p ehl
/// --example multigrid_map -- 513,1025,2049,4097`, and the same with `wdx=0`); on M = 50,
/// L = 30 at 2049 nodes it takes 9 instead of 14 (the test
/// `the_watchdog_goes_on_while_it_converges_fast`).
const WATCHDOG_FAST_REDUCTION: f64 = 0.5;

/// The most nodes of a coarsest grid, solved by dense LU (`O(n³)`).
const DENSE_MAX_NODES: usize = 129;

/// The coarsest grid of the linear solves: the first whose spacing is at most
/// [`COARSEST_SPACING`], but none with more than [`DENSE_MAX_NODES`] nodes (unless it is the
/// coarsest of the hierarchy).
fn coarsest_linear_level(levels: &[Level]) -> usize {
    levels
        .iter()
        .position(|l| l.dx <= COARSEST_SPACING)
        .unwrap_or(levels.len() - 1)
        .min(
            levels
                .iter()
                .rposition(|l| l.n <= DENSE_MAX_NODES)
                .unwrap_or(0),
        )
}

/// The relative residual to which a Newton step's linear system is solved from a state of
/// merit `merit`: `linear_tolerance`, but no tighter than it takes to bring the residual to a
/// tenth of the nonlinear `tolerance`, and at most ½. Near convergence the residual is then not
/// driven far below what the stopping test asks (Kelley, *Iterative Methods for Linear and
/// Nonlinear Equations*, SIAM 1995, §6.3: the forcing term's safeguard
/// `η ≥ 0.5 τ/‖F‖`, here with a tenth for a margin): a residual near round-off, which the
/// cycles reduce slowly, is not driven down to `linear_tolerance` of itself.
fn forcing_term(linear_tolerance: f64, tolerance: f64, merit: f64) -> f64 {
    if merit.is_finite() && merit > 0.0 {
        (0.1 * tolerance / merit).clamp(linear_tolerance, 0.5_f64.max(linear_tolerance))
    } else {
        linear_tolerance
    }
}

/// What the line search measured at the state it accepted ([`Hierarchy::line_search`]).
struct Accepted {
    /// The residuals `r_i` (interior nodes).
    residual: Vec<f64>,
    /// The term sizes `s_i` where the measure counts node `i`, NaN elsewhere.
    scale: Vec<f64>,
    /// The grid and the generation of its fields ([`Level::generation`]) they were taken at.
    of: Option<(usize, u64)>,
}

impl Accepted {
    fn new(nodes: usize) -> Self {
        Self {
            residual: vec![0.0; nodes],
            scale: vec![0.0; nodes],
            of: None,
        }
    }
}

/// The least load, as a fraction of the target, of a state a step may lead to.
const LEAST_LOAD: f64 = 0.1;

impl Hierarchy {
    /// `levels` grids on `[xa, xb]` with `nodes` on the finest. `nodes − 1` must be divisible
    /// by `2^(levels−1)` and the coarsest grid must have at least 5 nodes.
    pub fn new(
        nodes: usize,
        xa: f64,
        xb: f64,
        levels: Option<usize>,
        krylov_iterations: usize,
    ) -> Result<Self, EhlError> {
        if nodes < 5 {
            return Err(EhlError::invalid("nodes", nodes as f64, ">= 5"));
        }
        if !(xa.is_finite() && xb.is_finite() && xa < xb) {
            return Err(EhlError::invalid(
                "domain",
                xb - xa,
                "xmin < xmax, both finite",
            ));
        }
        let nl = levels.unwrap_or_else(|| auto_levels(nodes, 33));
        let max = auto_levels(nodes, 5);
        if nl < 1 || nl > max {
            return Err(EhlError::InvalidParameter {
                name: "levels",
                value: nl as f64,
                valid: "between 1 and the number of halvings of (nodes − 1) that leave >= 5 nodes",
            });
        }
        let mut sizes = vec![nodes];
        for _ in 1..nl {
            let m = (sizes[0] - 1) / 2 + 1;
            sizes.insert(0, m);
        }
        let levels: Vec<Level> = sizes.iter().map(|&n| Level::new(n, xa, xb)).collect();
        // The smoother's switch is taken at the scale of a 33-node grid on the domain.
        let dx_ref = (xb - xa) / 32.0;
        let lins = levels
            .iter()
            .enumerate()
            .map(|(k, l)| {
                let dense = k == 0 || l.n <= DENSE_MAX_NODES;
                LinearLevel::new(l.n, l.dx, dense, (l.dx / dx_ref).powi(2))
            })
            .collect();
        let coarsest = coarsest_linear_level(&levels);
        Ok(Self {
            levels,
            lins,
            krylov: Krylov::new(nodes, krylov_iterations.clamp(1, 64)),
            rhs: vec![0.0; nodes + 1],
            z: vec![0.0; nodes + 1],
            weights: vec![0.0; nodes],
            load_weight: 1.0,
            scratch: vec![0.0; nodes],
            p_save: vec![0.0; nodes],
            h0_save: 0.0,
            tail: tail::TailWork::new(nodes),
            p_ls: vec![0.0; nodes],
            p_start: vec![0.0; nodes],
            last_step: (0.0, false),
            trial_measure: None,
            accepted: Accepted::new(nodes),
            coarsest,
            precond: None,
        })
    }

    /// Moves every grid to `[xa, xb]` (half-widths; the state is kept node by node and the
    /// fields are recomputed by the next update).
    pub fn set_domain(&mut self, xa: f64, xb: f64) {
        for (l, ll) in self.levels.iter_mut().zip(&mut self.lins) {
            l.set_domain(xa, xb);
            ll.smoother.set_dx(l.dx);
        }
        self.coarsest = coarsest_linear_level(&self.levels);
    }

    /// Finest-grid nodes.
    pub fn nodes(&self) -> usize {
        self.finest().n
    }

    fn finest(&self) -> &Level {
        self.levels.last().expect("at least one level")
    }

    fn finest_mut(&mut self) -> &mut Level {
        self.levels.last_mut().expect("at least one level")
    }

    /// Finest grid X.
    pub fn x(&self) -> &[f64] {
        &self.finest().x
    }
    /// Finest grid P.
    pub fn p(&self) -> &[f64] {
        &self.finest().p
    }
    /// Finest grid H.
    pub fn h(&self) -> &[f64] {
        &self.finest().h
    }
    /// Finest grid ρ̄.
    pub fn rho(&self) -> &[f64] {
        &self.finest().rho
    }
    /// Finest grid η̄.
    pub fn eta(&self) -> &[f64] {
        &self.finest().eta
    }
    /// Finest grid asperity pressure `P_a` (zero for smooth surfaces).
    pub fn pa(&self) -> &[f64] {
        &self.finest().pa
    }
    /// Film constant H₀.
    pub fn h0(&self) -> f64 {
        self.finest().h0
    }
    /// The finest grid's merit ([`Level::merit`]).
    pub fn merit(&self, c: &Coefficients) -> f64 {
        self.finest().merit(c)
    }
    /// The finest grid's central film.
    pub fn central_film(&self) -> f64 {
        self.finest().central_film()
    }

    /// The finest grid's right-hand side (the transient history term).
    pub fn rhs_mut(&mut self) -> &mut [f64] {
        &mut self.finest_mut().f
    }

    /// Sets the finest-grid pressure and H₀ (a warm start) and updates the fields.
    pub fn set_state(&mut self, p: &[f64], h0: f64, c: &Coefficients, fluid: &dyn Fluid) {
        self.finest_mut().set_state(p, h0, c, fluid);
    }

    /// Sets the finest-grid pressure and chooses H₀ so that the central film `H(0)` is
    /// `h_central`.
    pub fn set_state_central_film(
        &mut self,
        p: &[f64],
        h_central: f64,
        c: &Coefficients,
        fluid: &dyn Fluid,
    ) {
        self.finest_mut()
            .set_state_central_film(p, h_central, c, fluid);
    }

    fn reset_work(&mut self) {
        for l in &mut self.levels {
            l.deflections = 0;
        }
    }

    fn work_units(&self) -> f64 {
        let nf = self.nodes() as f64;
        self.levels
            .iter()
            .map(|l| l.deflections as f64 * l.n as f64 / nf)
            .sum()
    }

    /// Solves the problem with load `target` on the finest grid by FMG from a Hertzian start
    /// with central film `h_central_guess`, then Newton–multigrid steps to the tolerances.
    pub fn solve_fmg(
        &mut self,
        c: &Coefficients,
        fluid: &dyn Fluid,
        target: f64,
        start: FmgStart,
        opts: &MultigridOptions,
    ) -> Result<SolveInfo, EhlError> {
        self.reset_work();
        self.fmg_pass(c, fluid, target, start, opts);
        self.finish(c, fluid, opts, Outcome::default())
    }

    /// The FMG pass of [`Self::solve_fmg`] up to (not including) the Newton steps on the
    /// finest grid, whose state it leaves interpolated from the next coarser grid.
    fn fmg_pass(
        &mut self,
        c: &Coefficients,
        fluid: &dyn Fluid,
        target: f64,
        start: FmgStart,
        opts: &MultigridOptions,
    ) {
        let nl = self.levels.len();
        // The coarse problems: the right-hand side (a point value of a smooth function: the
        // time derivative's history) at their own nodes.
        for k in (0..nl - 1).rev() {
            let (lo, hi) = self.levels.split_at_mut(k + 1);
            transfer::inject(&hi[0].f, &mut lo[k].f);
        }
        for l in &mut self.levels {
            l.load_target = target;
            l.hcorr.fill(0.0);
        }
        // The FMG starts on the coarsest grid that resolves the inlet length of the estimated
        // film (coarser grids serve only the linear solves).
        let ks = fmg_start_level(&self.levels, start.central_film());
        match start {
            FmgStart::Hertzian { central_film } => {
                self.levels[ks].hertzian_start(c, fluid, central_film);
            }
            FmgStart::Current { .. } => {
                for k in (ks..nl - 1).rev() {
                    let (lo, hi) = self.levels.split_at_mut(k + 1);
                    transfer::inject(&hi[0].p, &mut lo[k].p);
                    lo[k].h0 = hi[0].h0;
                }
                self.levels[ks].update(c, fluid);
            }
        }
        let mut coarser_hc: Option<f64> = None;
        for k in ks..nl - 1 {
            if k > ks {
                self.interpolate_up(k, c, fluid);
            }
            let stop = Stop {
                // The start grid is cheap: it may take as many steps as the finest.
                max_iter: if k == ks {
                    opts.max_iterations
                } else {
                    opts.fmg_iterations
                },
                tolerance: opts.tolerance,
                film_tolerance: opts.film_tolerance,
                coarser_central_film: coarser_hc,
            };
            self.newton_mg(k, c, fluid, opts, &stop);
            coarser_hc = Some(self.levels[k].central_film());
        }
        if ks < nl - 1 {
            self.interpolate_up(nl - 1, c, fluid);
        }
    }

    /// From a close start (the finest grid's state as [`Self::set_state`] or
    /// [`Self::set_state_central_film`] left it, its fields current): Newton–multigrid steps
    /// on the finest grid alone, at most `finest_steps` of them; if they have not converged by
    /// then, a full-multigrid pass from the start (injected to the coarser grids,
    /// [`FmgStart::Current`]) and Newton steps on the finest grid to the tolerances. The
    /// returned counts are those of both. (The pass starts from the start, not from the state
    /// the steps reached: steps that creep can leave a state the coarse grids do not improve.)
    pub fn iterate_escalating(
        &mut self,
        c: &Coefficients,
        fluid: &dyn Fluid,
        opts: &MultigridOptions,
        finest_steps: usize,
    ) -> Result<SolveInfo, EhlError> {
        self.reset_work();
        let k = self.levels.len() - 1;
        let n = self.levels[k].n;
        self.p_start[..n].copy_from_slice(&self.levels[k].p);
        let h0_start = self.levels[k].h0;
        let stop = Stop {
            max_iter: finest_steps.min(opts.max_iterations),
            tolerance: opts.tolerance,
            film_tolerance: opts.film_tolerance,
            coarser_central_film: None,
        };
        let first = self.newton_mg(k, c, fluid, opts, &stop);
        if first.converged {
            return self.report(first, opts);
        }
        let lv = &mut self.levels[k];
        lv.p.copy_from_slice(&self.p_start[..n]);
        lv.h0 = h0_start;
        lv.update(c, fluid);
        let start = FmgStart::Current {
            central_film: self.central_film(),
        };
        let target = self.finest().load_target;
        self.fmg_pass(c, fluid, target, start, opts);
        self.finish(c, fluid, opts, first)
    }

    /// Newton steps on the finest grid to the tolerances after `prior` (steps already taken
    /// on the finest grid in this solve, counted in the result).
    fn finish(
        &mut self,
        c: &Coefficients,
        fluid: &dyn Fluid,
        opts: &MultigridOptions,
        prior: Outcome,
    ) -> Result<SolveInfo, EhlError> {
        let k = self.levels.len() - 1;
        let stop = Stop {
            max_iter: opts.max_iterations,
            tolerance: opts.tolerance,
            film_tolerance: opts.film_tolerance,
            coarser_central_film: None,
        };
        let mut out = self.newton_mg(k, c, fluid, opts, &stop);
        if prior.iterations > 0 {
            out.iterations += prior.iterations;
            out.cycles += prior.cycles;
            out.watchdog_steps += prior.watchdog_steps;
            let mut history = prior.history;
            history.append(&mut out.history);
            out.history = history;
            let mut steps = prior.steps;
            steps.append(&mut out.steps);
            out.steps = steps;
        }
        self.report(out, opts)
    }

    /// The result of a solve whose finest-grid Newton steps did `out`.
    fn report(&self, out: Outcome, opts: &MultigridOptions) -> Result<SolveInfo, EhlError> {
        let info = SolveInfo {
            nodes: self.nodes(),
            levels: self.levels.len(),
            iterations: out.iterations,
            watchdog_steps: out.watchdog_steps,
            cycles: out.cycles,
            work_units: self.work_units(),
            convergence_factor: match (out.history.first(), out.history.last()) {
                (Some(a), Some(b)) if out.iterations > 1 && *a > 0.0 => {
                    (b / a).powf(1.0 / (out.iterations - 1) as f64)
                }
                _ => 0.0,
            },
            residual_history: out.history,
            steps: out.steps,
            residual: out.residual,
            load_error: out.load_error,
            film_error: out.film_error,
            converged: out.converged,
        };
        let l = self.finest();
        if l.p.iter().chain(&l.h).any(|v| !v.is_finite()) || !l.h0.is_finite() {
            return Err(EhlError::Diverged {
                cycles: info.iterations,
                what: "pressure or film",
            });
        }
        if info.load_error.is_nan() || info.load_error.abs() >= 1e3 {
            return Err(EhlError::Diverged {
                cycles: info.iterations,
                what: "load balance",
            });
        }
        if !info.converged {
            // A viscosity law that overflows where the fluid is pressurised: the grid is
            // beyond what it can carry in floating point.
            let (nodes, overflow) =
                l.p.iter()
                    .zip(&l.eta)
                    .filter(|(p, eta)| **p > 0.0 && !eta.is_finite())
                    .fold((0, f64::INFINITY), |(k, m), (p, _)| (k + 1, m.min(*p)));
            if nodes > 0 {
                return Err(EhlError::ViscosityOverflow {
                    cycles: info.iterations,
                    nodes,
                    overflow_pressure: overflow,
                    p_max: l.p.iter().copied().fold(0.0, f64::max),
                    residual: info.residual,
                    load_error: info.load_error,
                });
            }
            return Err(EhlError::NotConverged {
                cycles: info.iterations,
                residual: info.residual,
                load_error: info.load_error,
                tolerance: opts.tolerance,
            });
        }
        Ok(info)
    }

    /// FMG interpolation of the solution of grid `k − 1` to grid `k`.
    fn interpolate_up(&mut self, k: usize, c: &Coefficients, fluid: &dyn Fluid) {
        let (lo, hi) = self.levels.split_at_mut(k);
        let (coarse, fine) = (&lo[k - 1], &mut hi[0]);
        transfer::cubic(&coarse.p, &mut fine.p);
        fine.p.iter_mut().for_each(|p| *p = p.max(0.0));
        let last = fine.n - 1;
        fine.p[0] = 0.0;
        fine.p[last] = 0.0;
        fine.h0 = coarse.h0;
        fine.hcorr.fill(0.0);
        fine.update(c, fluid);
    }

    /// Projected Newton steps on grid `k` with multigrid linear solves over grids `0 ..= k`,
    /// from its state as it stands: its fields must be those of that state
    /// ([`Level::update`] since the pressure, `H₀` or the film correction last changed, as
    /// every caller leaves them).
    fn newton_mg(
        &mut self,
        k: usize,
        c: &Coefficients,
        fluid: &dyn Fluid,
        opts: &MultigridOptions,
        stop: &Stop,
    ) -> Outcome {
        let cp = opts.cycle_params();
        let mut out = Outcome::default();
        self.precond = None;
        self.accepted.of = None;
        let mut films = film_triple(&self.levels[k]);
        let mut prev_change: Option<f64> = None;
        let (r, l) = self.levels[k].measure(c);
        (out.residual, out.load_error) = (r, l);
        out.film_error = f64::INFINITY;
        // The merit of the current state where it is known (measured since the state last
        // changed).
        let mut known = Some((r, l));
        for it in 0..stop.max_iter {
            if opts.nonlinear_sweeps > 0 {
                known = self.nonlinear_sweeps(k, c, fluid, (&cp, opts), stop.tolerance, known);
            }
            let merit0 = self.extend_free_boundaries(k, c, fluid, known, opts.settle_tails);
            let step_opts = MultigridOptions {
                linear_tolerance: forcing_term(opts.linear_tolerance, stop.tolerance, merit0),
                ..*opts
            };
            let (rep, preconditioner_kept) =
                self.newton_direction(k, c, fluid, &cp, &step_opts, merit0);
            out.cycles += rep.iterations;
            out.iterations = it + 1;
            let h0_before = self.levels[k].h0;
            // Line search on the merit.
            let phi0 = self.direction_merit(k);
            let mut accepted = self.line_search(k, c, fluid, stop.tolerance, Some(phi0));
            // The measure of the trial the line search kept, while no later change replaces it.
            let searched = if accepted {
                self.trial_measure.take()
            } else {
                None
            };
            if !accepted && self.project_predicted_cavitation(k, c, fluid) {
                // The step drives nodes below zero pressure: they are set to zero (the
                // cavitation the step predicts) and the next step is taken from there.
                accepted = true;
            }
            let (step_length, merit_rose) = if accepted {
                self.last_step
            } else {
                (0.0, true)
            };
            let held_count = self.lins[k].lin.held.iter().filter(|h| **h).count();
            // Where the line search cut the step, the watchdog.
            let (watchdog_steps, watchdog_kept) = if step_length < 1.0 {
                let w = self.watchdog(
                    k,
                    c,
                    fluid,
                    (&cp, opts),
                    stop.tolerance,
                    merit0,
                    opts.watchdog_steps,
                );
                out.cycles += w.cycles;
                (w.steps, w.kept)
            } else {
                (0, false)
            };
            accepted |= watchdog_kept;
            out.watchdog_steps += watchdog_steps;
            let lv = &self.levels[k];
            let (r, l) = match searched {
                Some(m) if step_length >= 1.0 => {
                    debug_assert!({
                        let (r, l) = lv.measure(c);
                        (r.to_bits(), l.to_bits()) == (m.0.to_bits(), m.1.to_bits())
                    });
                    m
                }
                _ => lv.measure(c),
            };
            known = Some((r, l));
            (out.residual, out.load_error) = (r, l);
            out.history.push(r);
            out.steps.push(NewtonStep {
                residual: r,
                load_error: l,
                step_length,
                merit_rose,
                krylov_iterations: rep.iterations,
                linear_reduction: rep.reduction,
                held: held_count,
                pressurised: lv.p.iter().filter(|p| **p > 0.0).count(),
                h0_change: lv.h0 - h0_before,
                watchdog_steps,
                watchdog_kept,
                preconditioner_kept,
            });
            if !accepted || !r.is_finite() || !lv.h0.is_finite() {
                break;
            }
            let new_films = film_triple(lv);
            let scale = new_films[2]
                .abs()
                .max(1e-3 * new_films[1].abs())
                .max(1e-300);
            let change = films
                .iter()
                .zip(&new_films)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
                / scale;
            films = new_films;
            let rho = match prev_change {
                Some(p) if p > 0.0 => (change / p).min(1.0),
                _ => 1.0,
            };
            prev_change = Some(change);
            out.film_error = change * rho.max(rep.reduction).min(1.0);
            let film_ok = match stop.coarser_central_film {
                // FMG: a fifth of the discretisation error implied by the coarser grid's
                // central film (second order: |H_c(h) − H_c(2h)|/3).
                Some(hc) => {
                    let disc = (films[1] - hc).abs() / 3.0 / scale;
                    out.film_error <= (0.2 * disc).max(stop.film_tolerance)
                }
                None => out.film_error <= stop.film_tolerance,
            };
            let residual_ok = stop.coarser_central_film.is_some()
                || (r < stop.tolerance && l.abs() < stop.tolerance);
            if film_ok && residual_ok {
                out.converged = true;
                break;
            }
        }
        out
    }

    /// The Newton correction `self.z` of grid `k` at its current state of merit `merit` (held
    /// set, linearisation, row weights and the multigrid-preconditioned linear solve), and
    /// whether the solve kept the previous step's preconditioner.
    fn newton_direction(
        &mut self,
        k: usize,
        c: &Coefficients,
        fluid: &dyn Fluid,
        cp: &CycleParams,
        opts: &MultigridOptions,
        merit: f64,
    ) -> (linear::LinearReport, bool) {
        self.set_held(k, c);
        // The linear solves run over grids `c0 ..= k`. Below a finer grid, the coarsest
        // grid's dense factors are kept from step to step, shared by the coarser grids of the
        // FMG (the finest grid gets its own) and kept from level to level of a transient run,
        // while the spacing stays and they keep the linear solves short: there they are part
        // of a preconditioner, which FGMRES does not need exact, and at 129 nodes their
        // factorisation is the costliest part of a step.
        let c0 = self.coarsest.min(k);
        // Near the solution the whole preconditioner (the coarse operators, the smoothers and
        // the dense factors) is kept from the previous step on this grid, while the held set
        // stands: only the operator itself, the Jacobian of grid `k`, is linearised anew.
        let reuse = merit < opts.preconditioner_reuse
            && self.precond == Some(k)
            && self.lins[k].lin.held == self.lins[k].smoother.held();
        let dense_kept = if reuse {
            self.lins[k].lin.compute(&self.levels[k], c);
            false
        } else {
            self.prepare_preconditioner(k, c0, c, fluid, cp)
        };
        self.assemble_newton_rhs(k, c);
        let mut rep = self.linear_solve(k, c0, c, cp, opts);
        let failed = rep.reduction.is_nan() || rep.reduction > opts.linear_tolerance;
        if reuse && failed {
            // A kept preconditioner that no longer serves: all of it anew (which may hold rows
            // with no coefficient), and the solve again.
            self.lins[c0].dense_key = None;
            self.prepare_preconditioner(k, c0, c, fluid, cp);
            self.assemble_newton_rhs(k, c);
            let again = self.linear_solve(k, c0, c, cp, opts);
            rep = linear::LinearReport {
                iterations: rep.iterations + again.iterations,
                reduction: again.reduction,
            };
        } else if reuse && rep.iterations > linear::STALE_ITERATIONS {
            self.precond = None;
        } else if dense_kept && failed {
            // Kept factors that no longer precondition: anew, and the solve again.
            let finest = k + 1 == self.levels.len();
            linear::factor_coarsest(&self.levels[c0], &mut self.lins[c0], c, finest);
            let again = self.linear_solve(k, c0, c, cp, opts);
            rep = linear::LinearReport {
                iterations: rep.iterations + again.iterations,
                reduction: again.reduction,
            };
        } else if dense_kept && rep.iterations > linear::STALE_ITERATIONS {
            self.lins[c0].dense_key = None;
        }
        (rep, reuse && !failed)
    }

    /// The right-hand side of the Newton system of grid `k` (the residuals, zero on held rows,
    /// and the load error) and the row weights of its norm.
    fn assemble_newton_rhs(&mut self, k: usize, c: &Coefficients) {
        let n = self.levels[k].n;
        let lv = &self.levels[k];
        let held = &self.lins[k].lin.held;
        let active = held.iter().filter(|h| !**h).count().max(1) as f64;
        self.rhs[0] = 0.0;
        self.rhs[n - 1] = 0.0;
        self.weights[0] = 0.0;
        self.weights[n - 1] = 0.0;
        // The residuals and term sizes the line search measured at this state, where it did.
        let measured = (self.accepted.of == Some((k, lv.generation()))).then_some(&self.accepted);
        for (i, h) in held.iter().enumerate().take(n - 1).skip(1) {
            (self.rhs[i], self.weights[i]) = if *h {
                (0.0, 0.0)
            } else {
                let (r, s) = match measured {
                    Some(a) if !a.scale[i].is_nan() => {
                        debug_assert_eq!(a.residual[i].to_bits(), lv.residual_at(i, c).to_bits());
                        debug_assert_eq!(a.scale[i].to_bits(), lv.term_scale(i, c).to_bits());
                        (a.residual[i], a.scale[i])
                    }
                    _ => (lv.residual_at(i, c), lv.term_scale(i, c)),
                };
                (r, 1.0 / (s.max(1e-300) * active.sqrt()))
            };
        }
        self.rhs[n] = lv.load_target - lv.load();
        let wl = 1.0 / lv.load_target.abs().max(1e-300);
        self.load_weight = wl;
    }

    /// Prepares the linear operators of grids `c0 ..= k` for a Newton step on grid `k`
    /// ([`linear::prepare`]); returns whether the coarsest grid's factors were kept.
    fn prepare_preconditioner(
        &mut self,
        k: usize,
        c0: usize,
        c: &Coefficients,
        fluid: &dyn Fluid,
        cp: &CycleParams,
    ) -> bool {
        self.precond = Some(k);
        linear::prepare(
            &mut self.levels[c0..],
            &mut self.lins[c0..],
            k - c0,
            c,
            fluid,
            cp,
        )
    }

    /// The multigrid-preconditioned solve of the Newton system of grid `k` (`self.rhs` into
    /// `self.z`) over grids `c0 ..= k`.
    fn linear_solve(
        &mut self,
        k: usize,
        c0: usize,
        c: &Coefficients,
        cp: &CycleParams,
        opts: &MultigridOptions,
    ) -> linear::LinearReport {
        let n = self.levels[k].n;
        linear::solve(
            &mut self.levels[c0..],
            &mut self.lins[c0..],
            &mut self.krylov,
            k - c0,
            c,
            cp,
            &self.rhs[..n + 1],
            &mut self.z[..n + 1],
            (&self.weights[..n], self.load_weight),
            opts.linear_tolerance,
        )
    }

    /// The watchdog (Chamberlain, Powell, Lemaréchal & Pedersen, "The watchdog technique for
    /// forcing convergence in algorithms for constrained optimization", *Math. Programming
    /// Study* 16, 1982, pp. 1–17) after a Newton step whose line search cut the step: from the
    /// state before that step (`self.p_save`, `self.h0_save`, direction `self.z`) the full
    /// step is taken, then up to `steps` Newton steps with the line search, and the state is
    /// kept as soon as its merit ([`Level::merit`]) is below both `merit0`, the merit before
    /// the step, and the merit the line search reached; otherwise the line search's state is
    /// restored. Past `steps` it goes on, up to [`MultigridOptions::watchdog_fast_steps`] more,
    /// while each step reduces the merit at least [`WATCHDOG_FAST_REDUCTION`]-fold: the
    /// iteration has reached its fast convergence, and the state is a few steps from being
    /// kept.
    ///
    /// Next to an outlet pressure spike resolved by a node or two the flow coefficient changes
    /// by many orders of magnitude between neighbours and the Newton model of the full step is
    /// poor for the merit although it points where the solution lies: the merit of the full
    /// step rises (tens of times) while the next Newton steps from it converge fast, whereas
    /// the line search creeps there by steps of ¹⁄₁₆ … ¼.
    #[allow(clippy::too_many_arguments)]
    fn watchdog(
        &mut self,
        k: usize,
        c: &Coefficients,
        fluid: &dyn Fluid,
        (cp, opts): (&CycleParams, &MultigridOptions),
        tolerance: f64,
        merit0: f64,
        steps: usize,
    ) -> Watchdog {
        let mut w = Watchdog::default();
        if steps == 0 {
            return w;
        }
        let lv = &mut self.levels[k];
        let n = lv.n;
        let merit_ls = lv.merit(c);
        self.p_ls[..n].copy_from_slice(&lv.p);
        let h0_ls = lv.h0;
        let held = &self.lins[k].lin.held;
        for (i, h) in held.iter().enumerate().take(n - 1).skip(1) {
            lv.p[i] = if *h {
                self.p_save[i]
            } else {
                (self.p_save[i] + self.z[i]).max(0.0)
            };
        }
        lv.h0 = self.h0_save + self.z[n];
        lv.update(c, fluid);
        let target = merit_ls.min(merit0);
        let mut last = lv.merit(c);
        if lv.min_wet_film() > 0.0 && lv.load() >= LEAST_LOAD * lv.load_target && last.is_finite() {
            // The merit's ratio over the last step.
            let mut ratio = 1.0;
            for j in 0..steps + opts.watchdog_fast_steps {
                if j >= steps && ratio > WATCHDOG_FAST_REDUCTION {
                    break;
                }
                let (rep, _) = self.newton_direction(k, c, fluid, cp, opts, f64::INFINITY);
                w.cycles += rep.iterations;
                w.steps += 1;
                let phi0 = self.direction_merit(k);
                if !self.line_search(k, c, fluid, tolerance, Some(phi0)) {
                    break;
                }
                let merit = match self.trial_measure.take() {
                    Some((r, l)) => Level::merit_of(r, l),
                    None => self.levels[k].merit(c),
                };
                ratio = merit / last;
                last = merit;
                if merit < target {
                    w.kept = true;
                    return w;
                }
            }
        }
        let lv = &mut self.levels[k];
        lv.p.copy_from_slice(&self.p_ls[..n]);
        lv.h0 = h0_ls;
        lv.update(c, fluid);
        w
    }

    /// The held set of grid `k` (cavitated nodes whose equation does not ask for pressure).
    fn set_held(&mut self, k: usize, c: &Coefficients) {
        let lv = &self.levels[k];
        let ll = &mut self.lins[k];
        if self.accepted.of == Some((k, lv.generation())) {
            ll.lin.set_held_with(lv, &self.accepted.residual);
            debug_assert!((0..lv.n).all(|i| ll.lin.held[i] == lv.is_held(i, c)));
        } else {
            ll.lin.set_held(lv, c);
        }
    }

    /// `opts.nonlinear_sweeps` sweeps of the banded relaxation of grid `k`, each relinearised
    /// at the current state, with the line search of a Newton step (`H₀` unchanged). `known` is
    /// the measure of the state as it stands, if known; returns that of the state it leaves,
    /// if known.
    fn nonlinear_sweeps(
        &mut self,
        k: usize,
        c: &Coefficients,
        fluid: &dyn Fluid,
        (cp, opts): (&CycleParams, &MultigridOptions),
        tolerance: f64,
        mut known: Option<(f64, f64)>,
    ) -> Option<(f64, f64)> {
        let n = self.levels[k].n;
        for _ in 0..opts.nonlinear_sweeps {
            self.extend_free_boundaries(k, c, fluid, known.take(), opts.settle_tails);
            self.set_held(k, c);
            linear::prepare_smoother(&self.levels[k], &mut self.lins[k], c, cp);
            // The residuals and row weights of a Newton step (the load row is not swept).
            self.assemble_newton_rhs(k, c);
            self.z[..=n].fill(0.0);
            self.lins[k].smoother.sweep(
                &self.rhs[..n],
                &mut self.scratch[..n],
                &mut self.z[..n],
                cp.omega_gs,
                cp.omega_ja,
            );
            let phi0 = self.direction_merit(k);
            if !self.line_search(k, c, fluid, tolerance, Some(phi0)) {
                break;
            }
            known = self.trial_measure.take();
        }
        known
    }

    /// The line search's merit at the state of the last Newton direction of grid `k`: the
    /// weighted norm of its right-hand side (the residuals and the load error at that state).
    fn direction_merit(&self, k: usize) -> f64 {
        let n = self.levels[k].n;
        let mut s = 0.0;
        for (w, r) in self.weights[..n - 1].iter().zip(&self.rhs[..n - 1]).skip(1) {
            if *w > 0.0 {
                let q = w * r;
                s += q * q;
            }
        }
        let q = self.load_weight * self.rhs[n];
        let v = (s + q * q).sqrt();
        if v.is_finite() { v } else { f64::INFINITY }
    }

    /// `P ← max(P + t δP, 0)`, `H₀ ← H₀ + t δH₀` on grid `k` for the first `t = 1, ½, … ¹⁄₃₂` that
    /// lowers the step's merit (Armijo) and keeps the wet film positive; if none does, the
    /// shortest trial with the predicted cavitation, when it keeps the wet film positive;
    /// otherwise the state is restored and false returned. The merit is the norm of the linear solve, with the row weights fixed
    /// at the start of the step (`self.weights`, `self.load_weight`), so that a Newton
    /// direction is a descent direction for it while the cavitation set does not change.
    fn line_search(
        &mut self,
        k: usize,
        c: &Coefficients,
        fluid: &dyn Fluid,
        tolerance: f64,
        phi0: Option<f64>,
    ) -> bool {
        let lv = &mut self.levels[k];
        let n = lv.n;
        let held = &self.lins[k].lin.held;
        let weights = &self.weights[..n];
        let wl = self.load_weight;
        let finite = |v: f64| if v.is_finite() { v } else { f64::INFINITY };
        let phi = |lv: &Level| -> f64 {
            let mut s = 0.0;
            for (i, w) in weights.iter().enumerate().take(n - 1).skip(1) {
                if *w > 0.0 {
                    let q = w * lv.residual_at(i, c);
                    s += q * q;
                }
            }
            let q = wl * (lv.load_target - lv.load());
            finite((s + q * q).sqrt())
        };
        // The merit of a trial and its measure ([`Level::measure`]) from one evaluation of
        // the residuals: the same sums, in the same order, as the two computed apart.
        let accepted = &mut self.accepted;
        accepted.of = None;
        let mut phi_and_measure = |lv: &Level, load: f64| -> (f64, (f64, f64)) {
            let mut s = 0.0;
            let measure = lv.measure_at_load(c, load, |i, r, scale| {
                accepted.residual[i] = r;
                accepted.scale[i] = scale;
                let w = weights[i];
                if w > 0.0 {
                    let q = w * r;
                    s += q * q;
                }
            });
            let q = wl * (lv.load_target - load);
            (finite((s + q * q).sqrt()), measure)
        };
        // At the state of the Newton direction its right-hand side holds the residuals.
        let phi0 = match phi0 {
            Some(v) => {
                debug_assert_eq!(v.to_bits(), phi(lv).to_bits());
                v
            }
            None => phi(lv),
        };
        self.trial_measure = None;
        let p_save = &mut self.p_save[..n];
        p_save.copy_from_slice(&lv.p);
        let h0_save = lv.h0;
        self.h0_save = h0_save;
        let film0 = lv.min_wet_film();
        let mut t = 1.0;
        for _ in 0..6 {
            for i in 1..n - 1 {
                lv.p[i] = if held[i] {
                    p_save[i]
                } else {
                    (p_save[i] + t * self.z[i]).max(0.0)
                };
            }
            lv.h0 = h0_save + t * self.z[n];
            lv.update(c, fluid);
            let film = lv.min_wet_film();
            let load = lv.load();
            // A state that carries (almost) no load is not a step: nothing would be left to
            // linearise about.
            let film_ok = (film > 0.0 || film >= film0) && load >= LEAST_LOAD * lv.load_target;
            if film_ok {
                let (phi_t, (r, l)) = phi_and_measure(lv, load);
                if phi_t <= phi0 * (1.0 - 1e-4 * t) || Level::merit_of(r, l) < 0.1 * tolerance {
                    self.last_step = (t, false);
                    self.trial_measure = Some((r, l));
                    self.accepted.of = Some((k, lv.generation()));
                    return true;
                }
            }
            t *= 0.5;
        }
        self.last_step = (2.0 * t, true);
        // No trial lowered the merit: the shortest is kept, with the nodes the full step drives
        // below zero set to zero (the cavitation it predicts), if the wet film stays positive.
        // Through a change of the cavitation set, or a pressure spike resolved by a node or
        // two, the merit need not decrease along the Newton direction; the short step still
        // moves the state towards the new set, as the dense Newton solver's does.
        // (Not when that leaves less than half the load, the asperities' included: a step
        // that empties the contact predicts nothing.)
        let projected_load: f64 = lv.dx
            * (1..n - 1)
                .filter(|&i| held[i] || p_save[i] + self.z[i] >= 0.0)
                .map(|i| lv.p[i])
                .sum::<f64>();
        if projected_load + lv.asperity_load() >= 0.5 * lv.load_target {
            let mut any = false;
            for i in 1..n - 1 {
                if !held[i] && p_save[i] > 0.0 && p_save[i] + self.z[i] < 0.0 {
                    lv.p[i] = 0.0;
                    any = true;
                }
            }
            if any {
                lv.update(c, fluid);
            }
        }
        if lv.min_wet_film() > 0.0
            && lv.load() >= LEAST_LOAD * lv.load_target
            && lv.merit(c).is_finite()
        {
            return true;
        }
        lv.p.copy_from_slice(p_save);
        lv.h0 = h0_save;
        lv.update(c, fluid);
        false
    }

    /// Sets to zero the pressure of the pressurised nodes of grid `k` that the last step
    /// `self.z` drives below zero (`P_i + δP_i < 0`); returns whether there were any.
    fn project_predicted_cavitation(
        &mut self,
        k: usize,
        c: &Coefficients,
        fluid: &dyn Fluid,
    ) -> bool {
        let lv = &mut self.levels[k];
        let held = &self.lins[k].lin.held;
        let mut any = false;
        let n = lv.n;
        let kept: f64 = lv.dx
            * (1..n - 1)
                .filter(|&i| held[i] || lv.p[i] + self.z[i] >= 0.0)
                .map(|i| lv.p[i])
                .sum::<f64>();
        if kept + lv.asperity_load() < 0.5 * lv.load_target {
            // A step that empties the contact predicts nothing.
            return false;
        }
        for ((p, h), z) in lv.p[1..n - 1].iter_mut().zip(&held[1..]).zip(&self.z[1..]) {
            if !*h && *p > 0.0 && *p + z < 0.0 {
                *p = 0.0;
                any = true;
            }
        }
        if any {
            lv.update(c, fluid);
        }
        any
    }

    /// Settles the pressure tails of grid `k` where a dry node asks for pressure
    /// ([`tail::settle`], if `settle_tails`), then walks each free boundary into the cavitated zone as far as the
    /// equations ask for pressure: a cavitated node next to the pressurised zone whose
    /// equation asks for pressure (`r_i < 0`) gets the point Gauss–Seidel value
    /// `P_i = r_i/A_i`, `A_i = −(ε_{i−½} + ε_{i+½})/Δ²`, and the walk goes on to the next
    /// node; it stops at the first node that stays dry. Kept only if it does not raise the
    /// merit, or, where a tail was settled, if it raises neither the relative residual nor
    /// the merit by more than a quarter (the tail's pressure moves the load a little, which
    /// the Newton step's `H₀` then balances). `known` is the relative residual and load
    /// error of the current state if they have been measured; returns the merit of the state
    /// it leaves.
    fn extend_free_boundaries(
        &mut self,
        k: usize,
        c: &Coefficients,
        fluid: &dyn Fluid,
        known: Option<(f64, f64)>,
        settle_tails: bool,
    ) -> f64 {
        let lv = &mut self.levels[k];
        let (r_before, l_before) = known.unwrap_or_else(|| lv.measure(c));
        let before = Level::merit_of(r_before, l_before);
        let n = lv.n;
        let dx2 = lv.dx * lv.dx;
        let p_save = &mut self.p_save[..n];
        p_save.copy_from_slice(&lv.p);
        let try_node = |lv: &mut Level, i: usize| -> bool {
            let r = lv.residual_at(i, c);
            let (em, ep) = (lv.face_eps[i - 1], lv.face_eps[i]);
            let a = -(em + ep) / dx2;
            if r < 0.0 && a < 0.0 {
                lv.p[i] = r / a;
                true
            } else {
                false
            }
        };
        let tails = settle_tails && tail::settle(lv, c, &mut self.tail);
        let mut changed = tails;
        let mut i = 1;
        while i < n - 1 {
            if lv.p[i] <= 0.0 && lv.p[i - 1] > 0.0 {
                let mut j = i;
                while j < n - 1 && lv.p[j] <= 0.0 && try_node(lv, j) {
                    changed = true;
                    j += 1;
                }
                i = j + 1;
            } else {
                i += 1;
            }
        }
        let mut i = n - 2;
        while i >= 1 {
            if lv.p[i] <= 0.0 && lv.p[i + 1] > 0.0 {
                let mut j = i;
                while j >= 1 && lv.p[j] <= 0.0 && try_node(lv, j) {
                    changed = true;
                    j -= 1;
                }
                i = j.saturating_sub(1);
            } else {
                i -= 1;
            }
            if i == 0 {
                break;
            }
        }
        if !changed {
            return before;
        }
        lv.update(c, fluid);
        let (r_after, l_after) = lv.measure(c);
        let after = Level::merit_of(r_after, l_after);
        // A settled tail may move the load a little (the Newton step's `H₀` balances it), not
        // the merit by more than a quarter.
        let tail_kept = tails && r_after <= r_before && after <= 1.25 * before;
        if after > before && !tail_kept {
            lv.p.copy_from_slice(p_save);
            lv.update(c, fluid);
            before
        } else {
            after
        }
    }
}

/// The inlet length of a film `H_c` (Hertzian units): the distance beyond the contact edge
/// over which the gap grows by `H_c`, `√(2H_c)` for a rigid parabola and `H_c^{2/3}` at the
/// edge of a Hertzian contact (where the dry gap grows as `(2√2/3) ξ^{3/2}`); the smaller.
pub(crate) fn inlet_length(h_central: f64) -> f64 {
    let h = h_central.max(1e-12);
    (2.0 * h).sqrt().min(h.powf(2.0 / 3.0))
}

/// The coarsest grid whose spacing resolves the inlet length of the estimated film.
fn fmg_start_level(levels: &[Level], h_central_guess: f64) -> usize {
    let l = inlet_length(h_central_guess);
    levels
        .iter()
        .position(|lv| lv.dx <= l)
        .unwrap_or(levels.len() - 1)
}

/// `[H₀, H(0), min H]` of a grid.
fn film_triple(lv: &Level) -> [f64; 3] {
    [lv.h0, interp_at(&lv.x, &lv.h, 0.0), lv.min_film()]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::{LineContact, paper_e_prime};
    use crate::lubricant::Lubricant;
    use crate::steady::{Scales, auto_domain, central_film_guess};

    /// The steady problem of Moes (M, L) on `nodes` nodes: hierarchy, coefficients, fluid and
    /// the estimated central film.
    fn problem(
        m: f64,
        l: f64,
        nodes: usize,
    ) -> (Hierarchy, Coefficients, crate::lubricant::Rheology, f64) {
        let lub = Lubricant::paper();
        let e = paper_e_prime();
        let contact = LineContact::from_moes(m, l, 0.02, e, lub.eta0, lub.alpha(), 1.0).unwrap();
        let scales = Scales::new(&contact, &lub, contact.entrainment_speed);
        let guess = central_film_guess(scales.moes_m, scales.moes_l, true);
        let (xa, xb) = auto_domain(guess, contact.radius / contact.hertz_half_width());
        let c = Coefficients {
            lambda: scales.lambda,
            u: 1.0,
            squeeze: 0.0,
            curvature: 1.0,
            p_h: scales.p_h,
            film_scale: scales.film_scale(),
            u_s: 0.0,
            wedge: crate::problem::WedgeOrder::Second,
            elastic: true,
            asperity: None,
        };
        let h = Hierarchy::new(nodes, xa, xb, None, 24).unwrap();
        (h, c, lub.rheology(), guess)
    }

    /// The steady problem of Moes (M, L) on `nodes` nodes solved from scratch (FMG from the
    /// Hertzian start, unit load): the hierarchy at the solution, its coefficients and fluid,
    /// and what the solver did.
    fn solve_from_scratch(
        m: f64,
        l: f64,
        nodes: usize,
        opts: &MultigridOptions,
    ) -> (
        Hierarchy,
        Coefficients,
        crate::lubricant::Rheology,
        SolveInfo,
    ) {
        let (mut h, c, fluid, guess) = problem(m, l, nodes);
        let start = FmgStart::Hertzian {
            central_film: guess,
        };
        let info = h
            .solve_fmg(&c, &fluid, std::f64::consts::FRAC_PI_2, start, opts)
            .unwrap();
        (h, c, fluid, info)
    }

    /// A warm start that the finest grid alone does not converge from within its allowance
    /// gets the full-multigrid pass from the start and reaches the discrete solution of a
    /// solve from scratch (central and minimum film within 1e-5 of themselves; both solves
    /// stop at a film error of 1e-6), and the counts include the finest-grid steps taken
    /// before the pass. From the converged solution the finest grid alone converges at once
    /// (at most 2 Newton steps; measured 1) with no pass.
    #[test]
    fn a_warm_start_escalates_to_the_full_multigrid_pass() {
        let opts = MultigridOptions::default();
        let (mut h, c, fluid, reference) = solve_from_scratch(20.0, 10.0, 513, &opts);
        let films = film_triple(h.finest());
        let p_solution = h.p().to_vec();
        let h0 = h.h0();

        // From the converged solution: the finest grid alone.
        h.set_state(&p_solution, h0, &c, &fluid);
        let close = h.iterate_escalating(&c, &fluid, &opts, 3).unwrap();
        assert!(close.iterations <= 2, "{close:?}");

        // From the solution with the film constant and the pressure disturbed: one finest
        // step allowed, then the pass.
        let disturbed: Vec<f64> = p_solution.iter().map(|p| 0.9 * p).collect();
        h.set_state(&disturbed, h0 * 1.3, &c, &fluid);
        let first = h.finest().merit(&c);
        let info = h.iterate_escalating(&c, &fluid, &opts, 1).unwrap();
        let again = film_triple(h.finest());
        eprintln!(
            "reference {} steps; from the solution {} steps; from a start of merit {first:.2e}: {} finest steps (1 before the pass), films {again:?} vs {films:?}",
            reference.iterations, close.iterations, info.iterations
        );
        assert!(info.converged);
        assert!(info.iterations >= 2 && info.steps.len() == info.iterations);
        for (a, b) in again.iter().zip(&films).skip(1) {
            assert!((a / b - 1.0).abs() < 1e-5, "{again:?} vs {films:?}");
        }
    }

    /// Near the solution a Newton step keeps the previous step's preconditioner and
    /// linearises only its own grid: on the textbook contact (M = 20, L = 10, 1025 nodes) the
    /// finest grid's later steps keep it, only from a merit below
    /// [`MultigridOptions::preconditioner_reuse`] and never on the first step of a grid, and
    /// the solve reaches the films of a solve that prepares every step anew (within 1e-5 of
    /// themselves; both stop at a film error of 1e-6 of the minimum film) in at most one more
    /// Newton step and two more cycles (measured: 3 steps both, 4 cycles against 3).
    #[test]
    fn near_the_solution_a_step_keeps_the_preconditioner() {
        let solve = |reuse: f64| {
            let opts = MultigridOptions {
                preconditioner_reuse: reuse,
                ..MultigridOptions::default()
            };
            let (h, _, _, info) = solve_from_scratch(20.0, 10.0, 1025, &opts);
            (info, film_triple(h.finest()))
        };
        let (fresh, fresh_films) = solve(0.0);
        let (kept, kept_films) = solve(MultigridOptions::default().preconditioner_reuse);
        eprintln!(
            "anew: {} steps, {} cycles; kept: {} steps, {} cycles, kept at {:?}",
            fresh.iterations,
            fresh.cycles,
            kept.iterations,
            kept.cycles,
            kept.steps
                .iter()
                .map(|s| s.preconditioner_kept)
                .collect::<Vec<_>>()
        );
        assert!(fresh.converged && kept.converged);
        assert!(fresh.steps.iter().all(|s| !s.preconditioner_kept));
        assert!(!kept.steps[0].preconditioner_kept);
        assert!(kept.steps.iter().any(|s| s.preconditioner_kept));
        for w in kept.steps.windows(2) {
            if w[1].preconditioner_kept {
                let merit = w[0].residual.max(w[0].load_error.abs());
                assert!(merit < MultigridOptions::default().preconditioner_reuse);
            }
        }
        assert!(kept.iterations <= fresh.iterations + 1);
        assert!(kept.cycles <= fresh.cycles + 2);
        for (a, b) in kept_films.iter().zip(&fresh_films) {
            assert!(
                (a / b - 1.0).abs() < 1e-5,
                "{kept_films:?} vs {fresh_films:?}"
            );
        }
    }

    /// A solve that stops unconverged at a state where the viscosity of a pressurised node
    /// overflows (Barus `αp > 709.8`; at M = 200, L = 30 `α p_H = 169`, so from P = 4.19) is
    /// reported as `ViscosityOverflow` with the node count and the pressures; without the
    /// overflow it is `NotConverged`, and a converged solve is reported as such either way.
    #[test]
    fn an_unconverged_state_whose_viscosity_overflows_says_so() {
        let opts = MultigridOptions::default();
        let (mut h, c, fluid, guess) = problem(200.0, 30.0, 257);
        h.finest_mut().hertzian_start(&c, &fluid, guess);
        let mut p = h.p().to_vec();
        let x = h.x().to_vec();
        let spike = x.iter().position(|x| *x >= 0.9).unwrap();
        p[spike] = 6.0;
        p[spike + 1] = 5.0;
        let h0 = h.h0();
        h.set_state(&p, h0, &c, &fluid);
        let unconverged = Outcome {
            iterations: 7,
            residual: 1e-3,
            load_error: 2e-4,
            ..Outcome::default()
        };
        match h.report(unconverged.clone(), &opts) {
            Err(EhlError::ViscosityOverflow {
                cycles,
                nodes,
                overflow_pressure,
                p_max,
                residual,
                load_error,
            }) => {
                assert_eq!((cycles, nodes), (7, 2));
                assert_eq!((overflow_pressure, p_max), (5.0, 6.0));
                assert_eq!((residual, load_error), (1e-3, 2e-4));
            }
            other => panic!("expected ViscosityOverflow, got {other:?}"),
        }
        let converged = Outcome {
            converged: true,
            ..unconverged.clone()
        };
        assert!(h.report(converged, &opts).is_ok());
        p[spike] = 4.0;
        p[spike + 1] = 3.0;
        h.set_state(&p, h0, &c, &fluid);
        assert!(matches!(
            h.report(unconverged, &opts),
            Err(EhlError::NotConverged { cycles: 7, .. })
        ));
    }

    /// The forcing term: the linear tolerance while the residual is far above the nonlinear
    /// tolerance, a tenth of the tolerance over the merit near it, at most ½.
    #[test]
    fn the_forcing_term_stops_at_a_tenth_of_the_tolerance() {
        assert_eq!(forcing_term(0.05, 1e-8, 1e-3), 0.05);
        assert!((forcing_term(0.05, 1e-8, 1e-8) - 0.1).abs() < 1e-15);
        assert_eq!(forcing_term(0.05, 1e-8, 1e-10), 0.5);
        assert_eq!(forcing_term(0.05, 1e-8, f64::INFINITY), 0.05);
        assert_eq!(forcing_term(0.05, 1e-8, 0.0), 0.05);
        assert_eq!(forcing_term(0.8, 1e-8, 1e-12), 0.8);
    }

    /// In the cam regime on a fine grid (M = 1, L = 15 on 16385 nodes) the full-multigrid start
    /// reaches the finest grid with a residual below the tolerance, and each grid of the pass
    /// from 2049 nodes on starts near it: the forcing term's safeguard keeps their linear
    /// solves from driving a residual near round-off down to 0.05 of itself (measured: 3
    /// multigrid cycles on the finest grid with it, 4 without).
    #[test]
    fn near_the_tolerance_the_linear_solves_stop_early() {
        let (_, _, _, info) = solve_from_scratch(1.0, 15.0, 16385, &MultigridOptions::default());
        eprintln!("{} Newton steps, {} cycles", info.iterations, info.cycles);
        assert!(info.converged);
        assert!(info.cycles <= 8, "{info:?}");
    }
}

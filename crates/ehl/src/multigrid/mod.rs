//! Multigrid full approximation scheme (FAS) for the line-contact EHL equations.
//!
//! The hierarchy has grids of `n_k = 2^k (n_0 − 1) + 1` nodes on the same domain, the finest
//! last. One FAS cycle on level k (Brandt 1977; Venner & Lubrecht 2000, ch. 3 and 8):
//!
//! 1. ν₁ relaxation sweeps (default: the simultaneous line relaxation of [`mod@line`], which also
//!    updates H₀ from the load balance on the levels of at most
//!    [`MultigridOptions::h0_relax_max_nodes`] nodes; the point relaxation of [`relax`] is
//!    kept as an option), then the residual `r^h = f^h − L^h(P^h)` (zero where the fluid is
//!    cavitated);
//! 2. coarse solution by restriction `P^H = Î P^h` ([`transfer`]), coarse right-hand side
//!    `f^H = L^H(P^H) + I_h^H r^h` (full weighting), the coarse film corrected so that it
//!    starts equal to the fine film, and the FAS-corrected load target
//!    `g^H = Δ_H Σ P^H + (g^h − Δ_h Σ P^h)`;
//! 3. γ cycles on the coarse level (γ = 1: V-cycle, γ = 2: W-cycle); the coarsest level is
//!    solved exactly by Newton ([`coarse`]);
//! 4. correction `P^h ← max(P^h + I_H^h(P^H − Î P^h), 0)` (linear interpolation) where the fine
//!    fluid is pressurised, except next to the free boundary and (once a cycle has failed to
//!    reduce the residual) at the outlet spike, see [`MultigridOptions`]; `H₀^h ← H₀^H`;
//! 5. ν₂ relaxation sweeps.
//!
//! Full multigrid (FMG) starts on the coarsest grid, interpolates the converged solution to
//! the next grid with cubic interpolation and performs cycles there, up to the finest grid.
//! All arrays are allocated when the hierarchy is built; cycles allocate nothing.

pub mod coarse;
pub mod level;
pub mod line;
pub mod relax;
pub mod transfer;

pub use relax::{Relaxation, Scheme};

use crate::error::EhlError;
use crate::lubricant::Rheology;
use crate::reynolds::Coefficients;
use level::Level;

/// V- or W-cycles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CycleKind {
    /// γ = 1.
    #[default]
    V,
    /// γ = 2.
    W,
}

/// Options of the multigrid iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultigridOptions {
    /// Number of levels; `None` chooses the coarsest grid with about 33 nodes.
    pub levels: Option<usize>,
    /// V- or W-cycles.
    pub cycle: CycleKind,
    /// Pre-relaxation sweeps ν₁.
    pub pre_sweeps: usize,
    /// Post-relaxation sweeps ν₂.
    pub post_sweeps: usize,
    /// Maximum number of cycles on the finest grid (after FMG).
    pub max_cycles: usize,
    /// Convergence tolerance on the relative residual and on the relative load error.
    pub tolerance: f64,
    /// Cycles per level in the full-multigrid start.
    pub fmg_cycles: usize,
    /// Relaxation parameters.
    pub relaxation: Relaxation,
    /// Maximum Newton iterations on the coarsest grid per visit.
    pub coarse_iterations: usize,
    /// Coarse-grid corrections are not applied within this many coarse nodes of a cavitated
    /// coarse node (0: everywhere the fine fluid is pressurised).
    pub free_boundary_guard: usize,
    /// Coarse-grid corrections are not applied where the fine pressure's second difference
    /// exceeds this fraction of its maximum (the outlet spike; 0: never). The guard is off in
    /// the FMG start and is switched on by the first cycle that does not reduce the residual:
    /// where the coarse grid cannot place the spike (measured near an entrainment reversal at
    /// N = 1025) its correction there makes the cycle diverge, but where it can (N = 4097,
    /// M = 20, L = 10) withholding it slows the cycle from 0.19 to 0.75 per cycle.
    pub roughness_guard: f64,
    /// The line relaxation updates H₀ from the load balance on levels of at most this many
    /// nodes; on finer levels H₀ comes from the coarse grids (FAS) until a cycle fails to
    /// reduce the residual, after which every level updates it for the rest of the solve
    /// (and [`Hierarchy::solve_fmg`] retries with it on every level if the solve fails).
    ///
    /// Default 2049. The banded model of the relaxation sees only the local response of the
    /// load to H₀; on the finest levels of a deep hierarchy its H₀ changes fight the coarse
    /// grid's, and a slow mode (the outlet spike's height with H₀, 0.87 per cycle) is left
    /// that the residual hardly sees: at N = 16385, M = 20, L = 10 the tolerance 1e-8 was met
    /// with h_c 80 times its discretisation error away from the converged value; with the
    /// default, at 0.16 times, in 2 cycles (`tests/multigrid_behaviour.rs`). The transient
    /// driver sets `usize::MAX`: a warm-started level needs the update on its finest grid.
    pub h0_relax_max_nodes: usize,
}

impl Default for MultigridOptions {
    fn default() -> Self {
        Self {
            levels: None,
            cycle: CycleKind::V,
            pre_sweeps: 2,
            post_sweeps: 1,
            max_cycles: 60,
            tolerance: 1e-8,
            fmg_cycles: 1,
            relaxation: Relaxation::default(),
            coarse_iterations: 30,
            free_boundary_guard: 1,
            roughness_guard: 0.03,
            h0_relax_max_nodes: 2049,
        }
    }
}

/// What the solver did.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SolveInfo {
    /// Nodes on the finest grid.
    pub nodes: usize,
    /// Levels used.
    pub levels: usize,
    /// Cycles performed on the finest grid (FMG cycles not counted).
    pub cycles: usize,
    /// Relative residual after each cycle (the first entry after the FMG start).
    pub residual_history: Vec<f64>,
    /// Final relative residual.
    pub residual: f64,
    /// Final relative load-balance error `(g − ΔΣP)/g`.
    pub load_error: f64,
    /// Geometric-mean residual reduction per cycle over the cycles performed.
    pub convergence_factor: f64,
    /// Whether the tolerance was met.
    pub converged: bool,
    /// Whether the multigrid cycle failed and Newton on the finest grid gave the solution.
    pub fallback: bool,
    /// Whether the first FMG solve failed and the solution comes from a second one with the
    /// H₀ update in the relaxation of every level ([`Hierarchy::solve_fmg`]).
    pub retried: bool,
}

/// Levels a grid of `n` nodes supports: `n = 2^(L−1) (n_0 − 1) + 1` with `n_0 ≥ min_coarse`.
pub fn auto_levels(n: usize, min_coarse: usize) -> usize {
    let mut levels = 1;
    let mut m = n;
    while (m - 1).is_multiple_of(2) && (m - 1) / 2 + 1 >= min_coarse {
        m = (m - 1) / 2 + 1;
        levels += 1;
    }
    levels
}

/// The grid hierarchy with all work arrays.
pub struct Hierarchy {
    pub(crate) levels: Vec<Level>,

    newton: coarse::CoarseNewton,
    xa: f64,
    xb: f64,
}

impl std::fmt::Debug for Hierarchy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Hierarchy")
            .field("nodes", &self.nodes())
            .field("levels", &self.levels.len())
            .finish()
    }
}

impl Hierarchy {
    /// Builds `levels` grids on `[xa, xb]` with `nodes` on the finest. `nodes − 1` must be
    /// divisible by `2^(levels−1)` and the coarsest grid must have at least 5 nodes.
    pub fn new(nodes: usize, xa: f64, xb: f64, levels: Option<usize>) -> Result<Self, EhlError> {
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
        let mut levels: Vec<Level> = sizes.iter().map(|&n| Level::new(n, xa, xb)).collect();
        // The switch is taken at the scale of a 33-node grid on the domain, whatever the
        // hierarchy's depth (`Level::switch_scale`).
        let dx_ref = (xb - xa) / 32.0;
        for l in &mut levels {
            l.switch_scale = (l.dx / dx_ref).powi(2);
        }
        Ok(Self {
            levels,

            newton: coarse::CoarseNewton::new(sizes[0]),
            xa,
            xb,
        })
    }

    /// Finest-grid nodes.
    pub fn nodes(&self) -> usize {
        self.levels.last().map_or(0, |l| l.n)
    }

    /// Number of levels.
    pub fn depth(&self) -> usize {
        self.levels.len()
    }

    /// Domain `[xa, xb]`.
    pub fn domain(&self) -> (f64, f64) {
        (self.xa, self.xb)
    }

    fn finest(&self) -> &Level {
        self.levels.last().expect("at least one level")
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
    /// Film constant H₀.
    pub fn h0(&self) -> f64 {
        self.finest().h0
    }
    /// Grid spacing of the finest grid.
    pub fn dx(&self) -> f64 {
        self.finest().dx
    }

    /// Mutable access to the finest grid's right-hand side (the transient history term).
    pub(crate) fn rhs_mut(&mut self) -> &mut [f64] {
        let l = self.levels.last_mut().expect("level");
        &mut l.f
    }

    /// Sets the finest-grid pressure and H₀ (a warm start) and updates the film.
    pub(crate) fn set_state(&mut self, p: &[f64], h0: f64, c: &Coefficients, rheo: &Rheology) {
        let l = self.levels.last_mut().expect("level");
        l.p.copy_from_slice(p);
        l.h0 = h0;
        l.update(c, rheo);
    }

    /// Sets the finest-grid pressure and chooses H₀ so that the central film `H(0)` is
    /// `h_central` (a warm start that keeps the previous film where the deflection changed).
    pub(crate) fn set_state_central_film(
        &mut self,
        p: &[f64],
        h_central: f64,
        c: &Coefficients,
        rheo: &Rheology,
    ) {
        let l = self.levels.last_mut().expect("level");
        l.p.copy_from_slice(p);
        l.h0 = 0.0;
        l.update(c, rheo);
        let h_at_0 = interp_at(&l.x, &l.h, 0.0);
        l.h0 = h_central - h_at_0;
        l.update(c, rheo);
    }

    /// Solves the problem `L(P) = f` with load `target` on the finest grid by FMG (from a
    /// Hertzian start with central film `h_central_guess`) followed by FAS cycles.
    ///
    /// If some level is finer than `opts.h0_relax_max_nodes` and that solve fails, it is
    /// repeated from the start with the H₀ update on every level (`SolveInfo::retried`); the
    /// first attempt's error is returned if both fail.
    pub fn solve_fmg(
        &mut self,
        c: &Coefficients,
        rheo: &Rheology,
        target: f64,
        h_central_guess: f64,
        opts: &MultigridOptions,
    ) -> Result<SolveInfo, EhlError> {
        let first = self.fmg_attempt(c, rheo, target, h_central_guess, opts);
        match first {
            Err(e) if self.levels.iter().any(|l| l.n > opts.h0_relax_max_nodes) => {
                let every_level = MultigridOptions {
                    h0_relax_max_nodes: usize::MAX,
                    ..*opts
                };
                let mut info = self
                    .fmg_attempt(c, rheo, target, h_central_guess, &every_level)
                    .map_err(|_| e)?;
                info.retried = true;
                Ok(info)
            }
            r => r,
        }
    }

    /// One FMG start and the FAS cycles after it (see [`Self::solve_fmg`]).
    fn fmg_attempt(
        &mut self,
        c: &Coefficients,
        rheo: &Rheology,
        target: f64,
        h_central_guess: f64,
        opts: &MultigridOptions,
    ) -> Result<SolveInfo, EhlError> {
        let nl = self.levels.len();
        // Right-hand sides on every level by full weighting of the finest one.
        for k in (0..nl - 1).rev() {
            let (lo, hi) = self.levels.split_at_mut(k + 1);
            transfer::full_weighting(&hi[0].f, &mut lo[k].f);
        }
        for l in &mut self.levels {
            l.load_target = target;
        }
        for l in &mut self.levels {
            l.hcorr.fill(0.0);
        }
        self.start(c, rheo, target, h_central_guess);
        self.coarse_solve(0, c, rheo, opts);
        let fmg_opts = MultigridOptions {
            roughness_guard: 0.0,
            ..*opts
        };
        for k in 1..nl {
            let (lo, hi) = self.levels.split_at_mut(k);
            let (coarse, fine) = (&lo[k - 1], &mut hi[0]);
            transfer::cubic(&coarse.p, &mut fine.p);
            fine.p.iter_mut().for_each(|p| *p = p.max(0.0));
            let last = fine.n - 1;
            fine.p[0] = 0.0;
            fine.p[last] = 0.0;
            fine.h0 = coarse.h0;
            fine.hcorr.fill(0.0);
            fine.update(c, rheo);
            for _ in 0..opts.fmg_cycles {
                self.cycle(k, c, rheo, &fmg_opts);
            }
        }
        self.iterate(c, rheo, opts)
    }

    /// Hertzian start on the coarsest grid, scaled to the load `target`; H₀ such that the
    /// central film is `h_central_guess` (the FMG start and the Newton start alike).
    fn start(&mut self, c: &Coefficients, rheo: &Rheology, target: f64, h_central_guess: f64) {
        let l0 = &mut self.levels[0];
        for i in 0..l0.n {
            let x = l0.x[i];
            l0.p[i] = if i == 0 || i == l0.n - 1 {
                0.0
            } else {
                (1.0 - x * x).max(0.0).sqrt()
            };
        }
        let g = l0.load();
        if g > 0.0 {
            let s = target / g;
            l0.p.iter_mut().for_each(|p| *p *= s);
        }
        l0.h0 = 0.0;
        l0.update(c, rheo);
        let d0 = interp_at(&l0.x, &l0.h, 0.0);
        l0.h0 = h_central_guess - d0;
        l0.update(c, rheo);
    }

    /// Solves a single-level problem (`levels = Some(1)`) by Newton–Raphson on the finest grid
    /// ([`crate::newton`]) from the same start as [`Self::solve_fmg`], with the same
    /// convergence test (relative residual and load error below `opts.tolerance`), at most
    /// `max_iter` Newton steps. `info.cycles` counts Newton steps.
    pub fn solve_newton(
        &mut self,
        c: &Coefficients,
        rheo: &Rheology,
        target: f64,
        h_central_guess: f64,
        max_iter: usize,
        opts: &MultigridOptions,
    ) -> Result<SolveInfo, EhlError> {
        if self.levels.len() != 1 {
            return Err(EhlError::invalid(
                "levels",
                self.levels.len() as f64,
                "1 for the Newton solver",
            ));
        }
        self.levels[0].load_target = target;
        self.start(c, rheo, target, h_central_guess);
        let rep = crate::newton::solve_level(
            self.newton.newton_mut(),
            &mut self.levels[0],
            c,
            rheo,
            max_iter,
            opts.tolerance,
        )?;
        let cycles = rep.iterations;
        Ok(SolveInfo {
            nodes: self.nodes(),
            levels: 1,
            cycles,
            convergence_factor: if cycles > 0 && rep.initial > 0.0 {
                (rep.residual / rep.initial).powf(1.0 / cycles as f64)
            } else {
                0.0
            },
            residual_history: rep.history,
            residual: rep.residual,
            load_error: rep.load_error,
            converged: true,
            fallback: false,
            retried: false,
        })
    }

    /// FAS cycles on the finest grid from the current state until converged.
    pub fn iterate(
        &mut self,
        c: &Coefficients,
        rheo: &Rheology,
        opts: &MultigridOptions,
    ) -> Result<SolveInfo, EhlError> {
        let nl = self.levels.len();
        let mut info = SolveInfo {
            nodes: self.nodes(),
            levels: nl,
            ..Default::default()
        };
        let (res0, load0) = self.measure(c);
        let mut res = res0;
        let mut load_err = load0;
        let first = res0.max(1e-300);
        // The roughness guard starts off and is switched on for the rest of the solve by the
        // first cycle that does not reduce the residual (see `MultigridOptions`).
        let mut run_opts = *opts;
        run_opts.roughness_guard = 0.0;
        for cycle in 0..opts.max_cycles {
            if res < opts.tolerance && load_err.abs() < opts.tolerance {
                break;
            }
            let prev = res.max(load_err.abs());
            self.cycle(nl - 1, c, rheo, &run_opts);
            (res, load_err) = self.measure(c);
            let now = res.max(load_err.abs());
            if now >= prev {
                run_opts.roughness_guard = opts.roughness_guard;
                run_opts.h0_relax_max_nodes = usize::MAX;
            }

            info.cycles = cycle + 1;
            info.residual_history.push(res);
            if !res.is_finite() || !self.h0().is_finite() {
                return Err(EhlError::Diverged {
                    cycles: cycle + 1,
                    what: "residual",
                });
            }
        }
        info.residual = res;
        info.load_error = load_err;
        info.converged = res < opts.tolerance && load_err.abs() < opts.tolerance;
        info.convergence_factor = if info.cycles > 0 {
            (res / first).powf(1.0 / info.cycles as f64)
        } else {
            0.0
        };
        let l = self.finest();
        if l.p.iter().chain(&l.h).any(|v| !v.is_finite()) {
            return Err(EhlError::Diverged {
                cycles: info.cycles,
                what: "pressure or film",
            });
        }
        if !info.converged {
            return Err(EhlError::NotConverged {
                cycles: info.cycles,
                residual: res,
                load_error: load_err,
                tolerance: opts.tolerance,
            });
        }
        Ok(info)
    }

    /// Relative residual and relative load error on the finest grid.
    /// The residual includes the complementarity violation (a node held at `P = 0` whose
    /// equation asks for pressure), as Newton's test does, so both stop on the same
    /// complementarity problem.
    fn measure(&mut self, c: &Coefficients) -> (f64, f64) {
        crate::newton::measure(self.levels.last_mut().expect("level"), c)
    }

    /// One FAS cycle with level `k` as the finest.
    fn cycle(&mut self, k: usize, c: &Coefficients, rheo: &Rheology, opts: &MultigridOptions) {
        if k == 0 {
            self.coarse_solve(0, c, rheo, opts);
            return;
        }
        self.levels[k].h0_in_sweep = self.levels[k].n <= opts.h0_relax_max_nodes;
        for _ in 0..opts.pre_sweeps {
            relax::sweep(&mut self.levels[k], c, rheo, &opts.relaxation);
        }
        {
            let (lo, hi) = self.levels.split_at_mut(k);
            let (coarse, fine) = (&mut lo[k - 1], &mut hi[0]);
            fine.residual(c, true);
            transfer::restrict_solution(&fine.p, &mut coarse.p);
            coarse.p_old.copy_from_slice(&coarse.p);
            coarse.h0 = fine.h0;
            // FAS for the film equation: the coarse film starts as the injected fine film.
            coarse.hcorr.fill(0.0);
            coarse.update(c, rheo);
            for i in 0..coarse.n {
                coarse.hcorr[i] = fine.h[2 * i] - coarse.h[i];
            }
            coarse.update(c, rheo);
            // f^H = L^H(P^H) + I r^h. residual() returns f − L, so with f = 0 it gives −L.
            transfer::full_weighting(&fine.r, &mut coarse.delta);
            coarse.f.fill(0.0);
            coarse.residual(c, false);
            for i in 1..coarse.n - 1 {
                coarse.f[i] = coarse.delta[i] - coarse.r[i];
            }
            coarse.delta.fill(0.0);
            coarse.load_target = coarse.load() + (fine.load_target - fine.load());
        }
        let gamma = match opts.cycle {
            CycleKind::V => 1,
            CycleKind::W => 2,
        };
        for _ in 0..gamma {
            self.cycle(k - 1, c, rheo, opts);
        }
        {
            let (lo, hi) = self.levels.split_at_mut(k);
            let (coarse, fine) = (&mut lo[k - 1], &mut hi[0]);
            let guard = opts.free_boundary_guard;
            for i in 0..coarse.n {
                coarse.r[i] = coarse.p[i] - coarse.p_old[i];
            }
            if guard > 0 {
                // No correction within `guard` coarse nodes of a cavitated coarse node: the
                // coarse grid places the free boundary differently from the fine grid, and its
                // correction there is noise that the relaxation cannot remove in a few sweeps
                // (it made the cycle stall near a relative residual of 1e-6 at N = 1025).
                let n = coarse.n;
                for i in 0..n {
                    let lo = i.saturating_sub(guard);
                    let hi = (i + guard).min(n - 1);
                    if (lo..=hi).any(|j| coarse.p_old[j] <= 0.0 && j != 0 && j != n - 1) {
                        coarse.r[i] = 0.0;
                    }
                }
            }
            if opts.roughness_guard > 0.0 {
                // No correction where the fine pressure is not smooth at the coarse scale
                // (`|P_{i+1} − 2P_i + P_{i−1}| > τ max P`: the outlet spike). The coarse grid
                // cannot place the spike, and its correction there made the two-grid cycle
                // diverge near an entrainment reversal (measured at N = 1025); the line
                // relaxation resolves the spike on its own.
                let pmax = fine.p.iter().fold(0.0f64, |m, v| m.max(*v));
                let tau = opts.roughness_guard * pmax;
                let nc = coarse.n;
                for i in 1..fine.n - 1 {
                    if (fine.p[i + 1] - 2.0 * fine.p[i] + fine.p[i - 1]).abs() > tau {
                        let ic = i / 2;
                        for j in ic.saturating_sub(1)..=(ic + 2).min(nc - 1) {
                            coarse.r[j] = 0.0;
                        }
                    }
                }
            }
            transfer::add_linear_where_wet(&coarse.r, &mut fine.p);
            fine.h0 = coarse.h0;
            fine.update(c, rheo);
        }
        for _ in 0..opts.post_sweeps {
            relax::sweep(&mut self.levels[k], c, rheo, &opts.relaxation);
        }
    }

    /// Solves the coarsest-level problem exactly by Newton ([`coarse`]); a single-level
    /// hierarchy (the whole problem) stops on the driver's own residual test.
    fn coarse_solve(
        &mut self,
        k: usize,
        c: &Coefficients,
        rheo: &Rheology,
        opts: &MultigridOptions,
    ) {
        if self.levels.len() == 1 {
            let stop = crate::newton::Stop::Residual(0.5 * opts.tolerance);
            self.newton.newton_mut().solve(
                &mut self.levels[k],
                c,
                rheo,
                opts.coarse_iterations,
                stop,
            );
        } else {
            self.newton
                .solve(&mut self.levels[k], c, rheo, opts.coarse_iterations);
        }
    }
}

/// Linear interpolation of uniform samples at fractional index `s` (clamped).
pub(crate) fn interp_at_index(v: &[f64], s: f64) -> f64 {
    let n = v.len();
    if n == 1 {
        return v[0];
    }
    let s = s.clamp(0.0, (n - 1) as f64);
    let i = (s.floor() as usize).min(n - 2);
    let t = s - i as f64;
    v[i] * (1.0 - t) + v[i + 1] * t
}

/// Linear interpolation of a grid function at `x0` (clamped to the grid).
pub(crate) fn interp_at(x: &[f64], v: &[f64], x0: f64) -> f64 {
    let n = x.len();
    let dx = x[1] - x[0];
    let s = ((x0 - x[0]) / dx).clamp(0.0, (n - 1) as f64);
    let i = (s.floor() as usize).min(n - 2);
    let t = s - i as f64;
    v[i] * (1.0 - t) + v[i + 1] * t
}

//! Steady, isothermal, smooth line-contact EHL: the driver over the solvers.
//!
//! Solves `d/dX(ε dP/dX) − ū d(ρ̄H)/dX = 0`, `H = H₀ + X²/2 − (1/π)∫P ln|X−S| dS`,
//! `∫P dX = π/2`, `P ≥ 0` (`docs/formulation.md` §8–9), in the contact's own Hertzian scaling
//! ([`crate::contact`]) with the reference speed `|u_e|`, so `ū = sign(u_e)` and
//! `λ = 12|u_e|η₀R²/(b³p_H)`.
//!
//! Domain: `[X_a, X_b]` in Hertzian half-widths with the inlet on the upstream side, given for
//! `u_e > 0` and mirrored when `u_e < 0`; by default chosen from the estimated film
//! ([`auto_domain`]). The steady problem has no solution at `u_e = 0` (the film would
//! vanish): refused.
//!
//! Start: a Hertzian pressure with `H₀` set from Moes' central-film formula.

use crate::contact::LineContact;
use crate::derived::{FilmSummary, Resolution, resolution, summarize};
use crate::elastic::Elasticity;
use crate::error::EhlError;
use crate::lubricant::Lubricant;
use crate::multigrid::{Hierarchy, MultigridOptions, SolveInfo};
use crate::problem::{Coefficients, Level, WedgeOrder};
use crate::roughness::GreenwoodTripp;

/// The computational domain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Domain {
    /// `[X_a, X_b]` in Hertzian half-widths.
    Fixed(f64, f64),
    /// Chosen from the estimated film ([`auto_domain`]).
    Auto,
}

/// Which algorithm solves the discrete equations (steady solves and every transient level).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Solver {
    /// Newton–multigrid with a full-multigrid start ([`crate::multigrid`]; default).
    #[default]
    Multigrid,
    /// Damped Newton–Raphson with the dense Jacobian on the one grid (`crate::newton`): the
    /// slow, obviously correct oracle (O(N³) per step, `8N²` bytes).
    Newton,
}

/// Numerical options of a steady solve.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct SteadyOptions {
    /// Nodes on the finest grid (`2^k·32 + 1` gives the deepest hierarchy).
    pub nodes: usize,
    /// Domain in Hertzian half-widths for `u_e > 0` (inlet at `X_a`; mirrored for `u_e < 0`).
    pub domain: Domain,
    /// Algorithm.
    pub solver: Solver,
    /// Wedge discretisation.
    pub wedge: WedgeOrder,
    /// Elastic or rigid surfaces.
    pub elasticity: Elasticity,
    /// Multigrid options (also the tolerances of the Newton solver).
    pub multigrid: MultigridOptions,
    /// Rough surfaces: the Greenwood–Tripp asperity pressure shares the load
    /// (`docs/formulation.md` §17); `None` (the default): smooth surfaces.
    pub roughness: Option<GreenwoodTripp>,
}

impl Default for SteadyOptions {
    fn default() -> Self {
        Self {
            nodes: 1025,
            domain: Domain::Auto,
            solver: Solver::Multigrid,
            wedge: WedgeOrder::Second,
            elasticity: Elasticity::Elastic,
            multigrid: MultigridOptions::default(),
            roughness: None,
        }
    }
}

impl SteadyOptions {
    /// With rough surfaces (mixed lubrication) or smooth ones (`None`).
    pub fn with_roughness(mut self, roughness: Option<GreenwoodTripp>) -> Self {
        self.roughness = roughness;
        self
    }
    /// With `nodes` on the finest grid.
    pub fn with_nodes(mut self, nodes: usize) -> Self {
        self.nodes = nodes;
        self
    }
    /// With a domain.
    pub fn with_domain(mut self, domain: Domain) -> Self {
        self.domain = domain;
        self
    }
    /// With a solver.
    pub fn with_solver(mut self, solver: Solver) -> Self {
        self.solver = solver;
        self
    }
    /// With elastic or rigid surfaces.
    pub fn with_elasticity(mut self, elasticity: Elasticity) -> Self {
        self.elasticity = elasticity;
        self
    }
}

/// Scales and dimensionless groups of a contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scales {
    /// Hertzian half-width b (m).
    pub b: f64,
    /// Hertzian pressure p_H (Pa).
    pub p_h: f64,
    /// Reduced radius R (m).
    pub radius: f64,
    /// Hamrock W.
    pub w_star: f64,
    /// Hamrock U (with |u_e|).
    pub u_star: f64,
    /// Hamrock G.
    pub g: f64,
    /// Moes M.
    pub moes_m: f64,
    /// Moes L.
    pub moes_l: f64,
    /// Reynolds coefficient λ.
    pub lambda: f64,
}

impl Scales {
    /// Scales of a contact with a lubricant, with reference speed `u_ref > 0` for λ.
    pub fn new(contact: &LineContact, lubricant: &Lubricant, u_ref: f64) -> Self {
        let b = contact.hertz_half_width();
        let p_h = contact.hertz_pressure();
        let r = contact.radius;
        Self {
            b,
            p_h,
            radius: r,
            w_star: contact.w_star(),
            u_star: contact.u_star(lubricant.eta0),
            g: lubricant.alpha() * contact.e_prime,
            moes_m: contact.moes_m(lubricant.eta0),
            moes_l: contact.moes_l(lubricant.eta0, lubricant.alpha()),
            lambda: 12.0 * u_ref * lubricant.eta0 * r * r / (b * b * b * p_h),
        }
    }

    /// Film scale `b²/R` (m per unit H).
    pub fn film_scale(&self) -> f64 {
        self.b * self.b / self.radius
    }

    /// Moes film `H_M = (h/R)(2U)^{−1/2}` of a film `h` (m).
    pub fn moes_film(&self, h: f64) -> f64 {
        h / self.radius / (2.0 * self.u_star).sqrt()
    }
}

/// A steady solution: profiles (SI), scales, extremes and what the solver did.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadySolution {
    /// Scales and groups.
    pub scales: Scales,
    /// x (m), uniform.
    pub x: Vec<f64>,
    /// p (Pa).
    pub p: Vec<f64>,
    /// Asperity contact pressure p_a (Pa; zero for smooth surfaces).
    pub asperity_pressure: Vec<f64>,
    /// Asperity load per unit length `W_a = ∫ p_a dx` (N/m; the fluid carries `w − W_a`).
    pub asperity_load: f64,
    /// h (m).
    pub h: Vec<f64>,
    /// η̄ = η/η₀.
    pub eta_bar: Vec<f64>,
    /// ρ̄ = ρ/ρ₀.
    pub rho_bar: Vec<f64>,
    /// Film constant H₀ (dimensionless).
    pub h0: f64,
    /// Extremes in physical units (m, Pa).
    pub summary: FilmSummary,
    /// Whether the grid resolves the contact, from the solved central film
    /// ([`crate::derived::resolution`]).
    pub resolution: Resolution,
    /// The algorithm that produced the solution.
    pub solver: Solver,
    /// Solver report.
    pub info: SolveInfo,
}

impl SteadySolution {
    /// X = x/b.
    pub fn x_dimless(&self) -> Vec<f64> {
        self.x.iter().map(|v| v / self.scales.b).collect()
    }
    /// P = p/p_H.
    pub fn p_dimless(&self) -> Vec<f64> {
        self.p.iter().map(|v| v / self.scales.p_h).collect()
    }
    /// H = hR/b².
    pub fn h_dimless(&self) -> Vec<f64> {
        let hs = self.scales.film_scale();
        self.h.iter().map(|v| v / hs).collect()
    }
    /// The extremes in Hertzian units.
    pub fn summary_dimless(&self) -> FilmSummary {
        let s = &self.scales;
        self.summary
            .scaled(1.0 / s.b, 1.0 / s.film_scale(), 1.0 / s.p_h)
    }
}

/// Initial central-film estimate (Hertzian units H = hR/b²) from Moes' formula; only a start.
pub(crate) fn central_film_guess(m: f64, l: f64, elastic: bool) -> f64 {
    let hm = if elastic {
        crate::formulas::moes_h_central(m, l)
    } else {
        crate::formulas::moes_h_central(m, l).max(3.0 / m)
    };
    std::f64::consts::PI * hm / (8.0 * m)
}

/// Solves one steady contact.
pub fn solve_steady(
    contact: &LineContact,
    lubricant: &Lubricant,
    opts: &SteadyOptions,
) -> Result<SteadySolution, EhlError> {
    let u = contact.entrainment_speed;
    if u == 0.0 {
        return Err(EhlError::invalid(
            "speed",
            u,
            "non-zero: a steady film needs entrainment (use the transient solver for pure squeeze)",
        ));
    }
    let scales = Scales::new(contact, lubricant, u.abs());
    let elastic = opts.elasticity == Elasticity::Elastic;
    let guess = central_film_guess(scales.moes_m, scales.moes_l, elastic);
    let (xa, xb) = match opts.domain {
        Domain::Fixed(xa, xb) => (xa, xb),
        Domain::Auto => auto_domain(guess, contact.radius / contact.hertz_half_width()),
    };
    if !(xa < -1.0 && xb > 1.0 && xa.is_finite() && xb.is_finite()) {
        return Err(EhlError::invalid(
            "domain",
            if xa >= -1.0 { xa } else { xb },
            "xmin < -1 and xmax > 1, finite (the domain must contain the Hertzian contact)",
        ));
    }
    let (xa, xb) = if u > 0.0 { (xa, xb) } else { (-xb, -xa) };
    let coeffs = Coefficients {
        lambda: scales.lambda,
        u: u.signum(),
        squeeze: 0.0,
        curvature: 1.0,
        p_h: scales.p_h,
        film_scale: scales.film_scale(),
        u_s: 0.0,
        wedge: opts.wedge,
        elastic,
        asperity: opts.roughness,
    };
    let rheo = lubricant.rheology();
    // A solve that fails on a grid that does not resolve the contact is reported as such.
    let unresolved = |e: EhlError, nodes: usize| -> EhlError {
        let res = resolution((xa, xb), nodes, guess);
        let residual = match &e {
            EhlError::NotConverged { residual, .. }
            | EhlError::ViscosityOverflow { residual, .. } => Some(*residual),
            EhlError::Unresolved { residual, .. } => *residual,
            _ => None,
        };
        if res.adequate {
            e
        } else {
            EhlError::Unresolved {
                moes_m: scales.moes_m,
                moes_l: scales.moes_l,
                nodes,
                residual,
                nodes_needed: res.nodes_needed,
            }
        }
    };
    match opts.solver {
        Solver::Newton => {
            let mut lv = Level::new(opts.nodes.max(5), xa, xb);
            lv.hertzian_start(&coeffs, &rheo, guess);
            let mut newton = crate::newton::Newton::new(lv.n);
            let rep = crate::newton::solve_level(
                &mut newton,
                &mut lv,
                &coeffs,
                &rheo,
                NEWTON_MAX_ITERATIONS,
                opts.multigrid.tolerance,
            )
            .map_err(|e| unresolved(e, lv.n))?;
            let info = SolveInfo {
                nodes: lv.n,
                levels: 1,
                iterations: rep.iterations,
                cycles: rep.iterations,
                residual: rep.residual,
                load_error: rep.load_error,
                convergence_factor: if rep.iterations > 0 && rep.initial > 0.0 {
                    (rep.residual / rep.initial).powf(1.0 / rep.iterations as f64)
                } else {
                    0.0
                },
                residual_history: rep.history,
                converged: true,
                ..SolveInfo::default()
            };
            check_film(lv.min_film(), lv.n).map_err(|e| unresolved(e, lv.n))?;
            Ok(assemble(
                &lv.x,
                &lv.p,
                &lv.pa,
                &lv.h,
                &lv.eta,
                &lv.rho,
                lv.h0,
                scales,
                u,
                Solver::Newton,
                info,
            ))
        }
        Solver::Multigrid => {
            let mg = &opts.multigrid;
            let mut hier = Hierarchy::new(opts.nodes, xa, xb, mg.levels, mg.krylov_iterations)?;
            let start = crate::multigrid::FmgStart::Hertzian {
                central_film: guess,
            };
            let info = hier
                .solve_fmg(&coeffs, &rheo, std::f64::consts::FRAC_PI_2, start, mg)
                .map_err(|e| unresolved(e, opts.nodes))?;
            check_film(
                hier.h().iter().copied().fold(f64::INFINITY, f64::min),
                hier.nodes(),
            )
            .map_err(|e| unresolved(e, hier.nodes()))?;
            Ok(assemble(
                hier.x(),
                hier.p(),
                hier.pa(),
                hier.h(),
                hier.eta(),
                hier.rho(),
                hier.h0(),
                scales,
                u,
                Solver::Multigrid,
                info,
            ))
        }
    }
}

/// Newton–Raphson steps allowed by [`Solver::Newton`].
pub const NEWTON_MAX_ITERATIONS: usize = 60;

/// Domain for the automatic choice: the outlet at 1.5 half-widths (or more for thick films)
/// and the inlet far enough upstream that the inlet meniscus does not starve the contact:
/// `X_a = −max(4.5, 12 √(2 H_c))`, `H_c` the estimated central film in Hertzian units (the
/// rigid gap doubles at `|X| = √(2H)`; Martin's pressure has decayed to < 1 % of its peak
/// within 12 such lengths upstream). Both ends are bounded by the range of the parabolic gap,
/// `|x| ≤ PARABOLIC_RANGE · R` (`radius_over_half_width = R/b`; at least 4.5 half-widths):
/// beyond it `x²/(2R)` is not the gap of the bodies, and an inlet there is not the contact's.
pub fn auto_domain(h_central: f64, radius_over_half_width: f64) -> (f64, f64) {
    let l = (2.0 * h_central.max(0.0)).sqrt();
    let cap = parabolic_range(radius_over_half_width);
    (
        -(4.5f64).max(12.0 * l).min(cap),
        (1.5f64).max(3.0 * l).min(cap),
    )
}

/// The largest `|x|/R` of a domain: at `|x| = R/4` the parabola `x²/(2R)` differs from the
/// gap of a cylinder of radius `R` on a plane by 1.6 %.
pub const PARABOLIC_RANGE: f64 = 0.25;

/// `PARABOLIC_RANGE · R/b` in half-widths, at least 4.5 (so that the contact always fits).
pub(crate) fn parabolic_range(radius_over_half_width: f64) -> f64 {
    (PARABOLIC_RANGE * radius_over_half_width).max(4.5)
}

/// `Δ Σ' P_a`, the trapezoidal sum of the solvers' load balance (dimensionless).
pub(crate) fn asperity_load(pa: &[f64], dx: f64) -> f64 {
    let n = pa.len();
    if n == 0 {
        return 0.0;
    }
    dx * (pa.iter().sum::<f64>() - 0.5 * (pa[0] + pa[n - 1]))
}

/// Refuses a solution whose film is not positive everywhere.
pub(crate) fn check_film(h_min: f64, nodes: usize) -> Result<(), EhlError> {
    if h_min.is_nan() || h_min <= 0.0 {
        return Err(EhlError::FilmCollapsed { h_min, nodes });
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn assemble(
    x: &[f64],
    p: &[f64],
    pa: &[f64],
    h: &[f64],
    eta: &[f64],
    rho: &[f64],
    h0: f64,
    scales: Scales,
    u: f64,
    solver: Solver,
    info: SolveInfo,
) -> SteadySolution {
    let hs = scales.film_scale();
    let dimless = summarize(x, p, h, crate::derived::Outlet::of_speed(u));
    let summary = dimless.scaled(scales.b, hs, scales.p_h);
    let resolution = resolution((x[0], x[x.len() - 1]), x.len(), dimless.h_central);
    SteadySolution {
        resolution,
        x: x.iter().map(|v| v * scales.b).collect(),
        p: p.iter().map(|v| v * scales.p_h).collect(),
        asperity_load: asperity_load(pa, x[1] - x[0]) * scales.p_h * scales.b,
        asperity_pressure: pa.iter().map(|v| v * scales.p_h).collect(),
        h: h.iter().map(|v| v * hs).collect(),
        eta_bar: eta.to_vec(),
        rho_bar: rho.to_vec(),
        h0,
        summary,
        scales,
        solver,
        info,
    }
}

//! The discrete line-contact problem on one uniform grid, which every solver consumes.
//!
//! Unknowns: the interior pressures `P_1 … P_{N−2}` (`P_0 = P_{N−1} = 0`) and the film constant
//! `H₀`. Equations (`docs/formulation.md` §9), in Hertzian units:
//!
//! - Reynolds with cavitation, as a complementarity problem at every interior node:
//!   `P_i ≥ 0`, `r_i = f_i − L_i(P) ≥ 0`... written with the residual `r_i = f_i − L_i(P)`:
//!   either `P_i > 0` and `r_i = 0`, or `P_i = 0` and `r_i ≥ 0` (the equation does not ask for
//!   pressure); `L` is [`reynolds::operator_at`], `f` carries the history of the time derivative
//!   (zero for a steady problem);
//! - the film `H = H₀ + cX²/2 − D(P) + H^c` ([`reynolds::film`]);
//! - the load balance `Δ Σ_i P_i = g` (`g = π/2` in the contact's own scaling).
//!
//! A [`Level`] holds one grid, the unknowns and every field derived from them (film,
//! deflection, density, viscosity, flow coefficient and its derivatives), updated together by
//! [`Level::update`]. [`linearise`] is the local linearisation that the Newton and multigrid
//! solvers share. The measures of convergence are here too ([`Level::measure`]), so that every
//! solver stops on the same test.

pub(crate) mod linearise;
pub(crate) mod reynolds;

use crate::elastic::{Deflection, fft::FftDeflection};
use crate::fluid::Fluid;
use crate::roughness::GreenwoodTripp;

/// Order of the upwind discretisation of the wedge term `d(ρ̄H)/dX`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WedgeOrder {
    /// First-order upwind `(F_i − F_{i−1})/Δ`.
    First,
    /// Second-order upwind `(3F_i − 4F_{i−1} + F_{i−2})/(2Δ)` (default).
    #[default]
    Second,
}

/// Coefficients of the dimensionless equations at one time level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Coefficients {
    /// `λ = 12 u_ref η₀ R²/(b³ p_H)`.
    pub lambda: f64,
    /// Signed entrainment speed over the reference speed, `ū = u_e/u_ref`.
    pub u: f64,
    /// Squeeze coefficient `s ≥ 0` multiplying `ρ̄H` (`c₀/ΔT` of the BDF formula; 0 steady).
    pub squeeze: f64,
    /// Curvature ratio `c` multiplying `X²/2` in the film.
    pub curvature: f64,
    /// Pressure scale `p_H` (Pa): the fluid is evaluated at `p = P p_H`.
    pub p_h: f64,
    /// Film scale `b²/R` (m per unit H): the fluid is evaluated at `h = H b²/R`.
    pub film_scale: f64,
    /// Sliding speed (m/s), for the fluid.
    pub u_s: f64,
    /// Wedge discretisation.
    pub wedge: WedgeOrder,
    /// Whether the surfaces deflect.
    pub elastic: bool,
    /// Rough surfaces: the asperity pressure of the film shares the load (`None`: smooth).
    pub asperity: Option<GreenwoodTripp>,
}

/// One grid with the unknowns and their derived fields.
pub(crate) struct Level {
    /// Nodes.
    pub n: usize,
    /// Spacing Δ.
    pub dx: f64,
    /// Nodes `X_i`.
    pub x: Vec<f64>,
    /// Pressure P.
    pub p: Vec<f64>,
    /// Film constant H₀.
    pub h0: f64,
    /// Film H.
    pub h: Vec<f64>,
    /// Density ratio ρ̄.
    pub rho: Vec<f64>,
    /// Viscosity ratio η̄.
    pub eta: Vec<f64>,
    /// Flow coefficient `ε = ρ̄ φ max(H, 0)³/(η̄ λ)`.
    pub eps: Vec<f64>,
    /// `dρ̄/dP`.
    pub d_rho: Vec<f64>,
    /// `ln ε`, finite where ε underflows or the viscosity overflows; −∞ where there is no
    /// film (`H ≤ 0`).
    pub ln_eps: Vec<f64>,
    /// `∂ ln ε/∂P` at fixed H (zero where there is no film).
    pub ln_eps_p: Vec<f64>,
    /// `∂ ln ε/∂H` at fixed P (zero where there is no film).
    pub ln_eps_h: Vec<f64>,
    /// The face coefficients `ε_{i+½}` ([`reynolds::face`]) between nodes `i` and `i + 1`
    /// (the last entry unused).
    pub face_eps: Vec<f64>,
    /// Deflection `D = (1/π) K * P`.
    pub d: Vec<f64>,
    /// Right-hand side f of the Reynolds equation.
    pub f: Vec<f64>,
    /// Asperity pressure `P_a = p_a(h)/p_H` (zero for smooth surfaces).
    pub pa: Vec<f64>,
    /// `dP_a/dH`.
    pub pa_h: Vec<f64>,
    /// Whether `pa` and `pa_h` were last filled for rough surfaces (otherwise they are zero).
    rough: bool,
    /// Counts the recomputations of the fields ([`Self::update_fluid`]) and moves of the
    /// grid: a value computed from the fields stands while it does not change.
    generation: u64,
    /// Film correction `H^c` (zero except on multigrid coarse grids).
    pub hcorr: Vec<f64>,
    /// Load target g.
    pub load_target: f64,
    /// Deflection evaluations (FFT products) made on this grid since the counter was reset:
    /// the unit of work of the solvers.
    pub deflections: usize,
    deflection: FftDeflection,
}

/// Whether an interior node of pressure `p` and residual `r` is held at `P = 0`: cavitated,
/// and its equation does not ask for pressure (`r ≥ 0`).
#[inline]
pub(crate) fn holds(p: f64, r: f64) -> bool {
    p <= 0.0 && r >= 0.0
}

impl Level {
    /// A grid of `n ≥ 3` nodes on `[xa, xb]` with zero pressure, `H₀ = 0` and load `π/2`.
    pub fn new(n: usize, xa: f64, xb: f64) -> Self {
        let dx = (xb - xa) / (n - 1) as f64;
        let z = || vec![0.0; n];
        Self {
            n,
            dx,
            x: (0..n).map(|i| xa + i as f64 * dx).collect(),
            p: z(),
            h0: 0.0,
            h: z(),
            rho: z(),
            eta: z(),
            eps: z(),
            d_rho: z(),
            ln_eps: z(),
            ln_eps_p: z(),
            ln_eps_h: z(),
            face_eps: z(),
            d: z(),
            pa: z(),
            pa_h: z(),
            rough: false,
            generation: 0,
            f: z(),
            hcorr: z(),
            load_target: std::f64::consts::FRAC_PI_2,
            deflections: 0,
            deflection: FftDeflection::new(n),
        }
    }

    /// Moves the grid to `[xa, xb]` (the same nodes; the fields are recomputed by the next
    /// update).
    pub fn set_domain(&mut self, xa: f64, xb: f64) {
        self.generation += 1;
        self.dx = (xb - xa) / (self.n - 1) as f64;
        for (i, x) in self.x.iter_mut().enumerate() {
            *x = xa + i as f64 * self.dx;
        }
    }

    /// `out = (1/π) K * v` on this grid (the deflection of `v`); returns `Σ_j v_j`, which the
    /// deflection forms on the way.
    pub fn deflect(&mut self, v: &[f64], out: &mut [f64]) -> f64 {
        self.deflections += 1;
        self.deflection.apply_summed(v, self.dx, out)
    }

    /// A Hertzian pressure `√(1 − X²)` scaled to the load target, with `H₀` chosen so that the
    /// central film is `h_central` (the start of a steady solve).
    pub fn hertzian_start(&mut self, c: &Coefficients, fluid: &dyn Fluid, h_central: f64) {
        let n = self.n;
        for i in 0..n {
            let x = self.x[i];
            self.p[i] = if i == 0 || i == n - 1 {
                0.0
            } else {
                (1.0 - x * x).max(0.0).sqrt()
            };
        }
        let g = self.fluid_load();
        if g > 0.0 {
            let s = self.load_target / g;
            self.p.iter_mut().for_each(|p| *p *= s);
        }
        self.h0 = 0.0;
        self.update(c, fluid);
        self.h0 = h_central - self.central_film();
        self.update(c, fluid);
    }

    /// Recomputes the deflection, the film and the fluid fields from `P` and `H₀`.
    pub fn update(&mut self, c: &Coefficients, fluid: &dyn Fluid) {
        if c.elastic {
            self.deflections += 1;
            self.deflection.apply(&self.p, self.dx, &mut self.d);
            reynolds::film(&self.x, self.h0, c.curvature, Some(&self.d), &mut self.h);
        } else {
            reynolds::film(&self.x, self.h0, c.curvature, None, &mut self.h);
        }
        for (h, a) in self.h.iter_mut().zip(&self.hcorr) {
            *h += a;
        }
        self.update_fluid(c, fluid);
    }

    /// Sets the pressure and `H₀` (a warm start) and updates the fields.
    pub fn set_state(&mut self, p: &[f64], h0: f64, c: &Coefficients, fluid: &dyn Fluid) {
        self.p.copy_from_slice(p);
        self.h0 = h0;
        self.update(c, fluid);
    }

    /// Sets the pressure and chooses `H₀` so that the central film `H(0)` is `h_central`, and
    /// updates the fields (one deflection product).
    pub fn set_state_central_film(
        &mut self,
        p: &[f64],
        h_central: f64,
        c: &Coefficients,
        fluid: &dyn Fluid,
    ) {
        self.p.copy_from_slice(p);
        self.h0 = 0.0;
        self.update(c, fluid);
        self.set_h0(h_central - self.central_film(), c, fluid);
    }

    /// Sets `H₀` and recomputes the film and the fluid fields with the deflection as it stands
    /// (the fields must be current for the pressure, which this leaves alone: the result is
    /// that of [`Self::update`] without its deflection product).
    pub fn set_h0(&mut self, h0: f64, c: &Coefficients, fluid: &dyn Fluid) {
        self.h0 = h0;
        let d = c.elastic.then_some(&self.d[..]);
        reynolds::film(&self.x, self.h0, c.curvature, d, &mut self.h);
        for (h, a) in self.h.iter_mut().zip(&self.hcorr) {
            *h += a;
        }
        self.update_fluid(c, fluid);
    }

    /// Recomputes the fluid fields (ρ̄, η̄, ε and their derivatives) from `P` and `H` as they
    /// stand.
    pub fn update_fluid(&mut self, c: &Coefficients, fluid: &dyn Fluid) {
        self.generation += 1;
        if let Some(gt) = c.asperity.as_ref() {
            let to_p = 1.0 / c.p_h;
            for i in 0..self.n {
                let (pa, slope) = gt.pressure_and_slope(self.h[i] * c.film_scale);
                self.pa[i] = pa * to_p;
                self.pa_h[i] = slope * c.film_scale * to_p;
            }
            self.rough = true;
        } else if self.rough {
            self.pa.fill(0.0);
            self.pa_h.fill(0.0);
            self.rough = false;
        }
        match fluid.as_rheology() {
            Some(r) => self.fill_fluid(c, r),
            None => self.fill_fluid(c, fluid),
        }
    }

    /// The fluid fields of [`Self::update_fluid`] node by node, for a fluid type known here
    /// (so that its laws are inlined into the loop).
    fn fill_fluid<F: Fluid + ?Sized>(&mut self, c: &Coefficients, fluid: &F) {
        let n = self.n;
        let (p, h) = (&self.p[..n], &self.h[..n]);
        let (rho, eta, d_rho) = (&mut self.rho[..n], &mut self.eta[..n], &mut self.d_rho[..n]);
        let eps = &mut self.eps[..n];
        let (ln_eps, ln_eps_p, ln_eps_h) = (
            &mut self.ln_eps[..n],
            &mut self.ln_eps_p[..n],
            &mut self.ln_eps_h[..n],
        );
        for i in 0..n {
            let hh = h[i].max(0.0);
            let s = fluid.state(p[i] * c.p_h, hh * c.film_scale, c.u_s);
            rho[i] = s.rho;
            eta[i] = s.eta;
            d_rho[i] = s.d_rho_dp * c.p_h;
            let e = s.rho * s.flow * hh * hh * hh / (s.eta * c.lambda);
            eps[i] = if e.is_finite() && e > 0.0 { e } else { 0.0 };
            (ln_eps[i], ln_eps_p[i], ln_eps_h[i]) = if hh > 0.0 && s.flow > 0.0 {
                (
                    (s.rho * s.flow / c.lambda).ln() + 3.0 * hh.ln() - s.ln_eta,
                    c.p_h * (s.d_rho_dp / s.rho - s.d_ln_eta_dp + s.d_ln_flow_dp),
                    3.0 / hh + s.d_ln_flow_dh * c.film_scale,
                )
            } else {
                (f64::NEG_INFINITY, 0.0, 0.0)
            };
        }
        let face_eps = &mut self.face_eps[..n];
        for i in 0..n - 1 {
            face_eps[i] = reynolds::face(eps[i], ln_eps[i], eps[i + 1], ln_eps[i + 1]).0;
        }
    }

    /// The generation of the fields: it changes whenever they are recomputed or the grid
    /// moves, so that a quantity computed from them and tagged with it is known to stand.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// `L_i(P)` at interior node `i`.
    #[inline]
    pub fn operator_at(&self, i: usize, c: &Coefficients) -> f64 {
        reynolds::operator_at(
            i,
            &self.p,
            &self.h,
            &self.rho,
            &self.face_eps,
            self.dx,
            c.u,
            c.squeeze,
            c.wedge,
        )
    }

    /// The residual `r_i = f_i − L_i(P)` at interior node `i`.
    #[inline]
    pub fn residual_at(&self, i: usize, c: &Coefficients) -> f64 {
        self.f[i] - self.operator_at(i, c)
    }

    /// Whether node `i` is held at `P = 0` (cavitated, and its equation does not ask for
    /// pressure: `r_i ≥ 0`); the two end nodes are always held.
    #[inline]
    pub fn is_held(&self, i: usize, c: &Coefficients) -> bool {
        i == 0 || i == self.n - 1 || holds(self.p[i], self.residual_at(i, c))
    }

    /// The size of the terms of equation `i` (Poiseuille, wedge, squeeze, right-hand side), the
    /// scale of a relative residual.
    #[inline]
    pub fn term_scale(&self, i: usize, c: &Coefficients) -> f64 {
        let (em, ep) = (self.face_eps[i - 1], self.face_eps[i]);
        let pois = (ep * (self.p[i + 1] - self.p[i]).abs()
            + em * (self.p[i] - self.p[i - 1]).abs())
            / (self.dx * self.dx);
        let wedge = c.u.abs() * self.rho[i] * self.h[i].abs() / self.dx;
        let sq = c.squeeze * self.rho[i] * self.h[i].abs() + self.f[i].abs();
        pois + wedge + sq
    }

    /// The relative residual and the relative load error `(g − ΔΣP)/g`.
    ///
    /// The residual is the root mean square of `r_i/s_i`, `s_i` the size of the terms of
    /// equation `i` ([`Self::term_scale`]), over the pressurised nodes and the cavitated nodes
    /// whose equation asks for pressure (`P_i = 0`, `r_i < 0`: the complementarity violation).
    /// Each equation is measured against its own terms, so that the contact, where the film is
    /// decided, counts as much as a long inlet whose Poiseuille terms are many orders of
    /// magnitude larger. Newton and the multigrid stop on this same measure.
    pub fn measure(&self, c: &Coefficients) -> (f64, f64) {
        self.measure_at_load(c, self.load(), |_, _, _| {})
    }

    /// [`Self::measure`] of a state whose load ([`Self::load`]) the caller has formed,
    /// handing each interior node's residual `r_i` and the size of its terms `s_i`
    /// ([`Self::term_scale`]) to `each(i, r_i, s_i)` on the way (one evaluation of the
    /// residuals for the measure and another sum over them). `s_i` is evaluated only at the
    /// nodes the measure counts (the nodes that are not held, [`Self::is_held`]) and is NaN at
    /// the others.
    #[inline]
    pub fn measure_at_load(
        &self,
        c: &Coefficients,
        load: f64,
        mut each: impl FnMut(usize, f64, f64),
    ) -> (f64, f64) {
        debug_assert_eq!(load.to_bits(), self.load().to_bits());
        let (mut rr, mut count) = (0.0, 0usize);
        for i in 1..self.n - 1 {
            let r = self.residual_at(i, c);
            if self.p[i] > 0.0 || r < 0.0 {
                let s = self.term_scale(i, c);
                each(i, r, s);
                let q = r / s.max(1e-300);
                rr += q * q;
                count += 1;
            } else {
                each(i, r, f64::NAN);
            }
        }
        let rel = if count > 0 {
            (rr / count as f64).sqrt()
        } else {
            0.0
        };
        let g = self.load_target;
        (rel, (g - load) / g)
    }

    /// The larger of the relative residual and the relative load error (infinity if not
    /// finite): the merit by which a step is judged.
    pub fn merit(&self, c: &Coefficients) -> f64 {
        let (r, l) = self.measure(c);
        Self::merit_of(r, l)
    }

    /// The merit of a measured state, from its relative residual `r` and load error `l`
    /// ([`Self::measure`]).
    pub fn merit_of(r: f64, l: f64) -> f64 {
        let m = r.max(l.abs());
        if m.is_finite() { m } else { f64::INFINITY }
    }

    /// The load `Δ Σ P + Δ Σ' P_a`: the fluid's and the asperities' (`Σ'` the trapezoidal
    /// sum; the asperity part is zero for smooth surfaces).
    pub fn load(&self) -> f64 {
        self.fluid_load() + self.asperity_load()
    }

    /// The fluid's load `Δ Σ P`.
    pub fn fluid_load(&self) -> f64 {
        self.dx * self.p.iter().sum::<f64>()
    }

    /// The asperities' load `Δ Σ' P_a` (trapezoidal weights, zero for smooth surfaces).
    pub fn asperity_load(&self) -> f64 {
        let n = self.n;
        if !self.rough || self.pa.iter().all(|&v| v == 0.0) {
            return 0.0;
        }
        let s: f64 = self.pa.iter().sum::<f64>() - 0.5 * (self.pa[0] + self.pa[n - 1]);
        self.dx * s
    }

    /// The thinnest film where the fluid is pressurised (infinity if nowhere).
    pub fn min_wet_film(&self) -> f64 {
        (1..self.n - 1)
            .filter(|&i| self.p[i] > 0.0)
            .map(|i| self.h[i])
            .fold(f64::INFINITY, f64::min)
    }

    /// The film at `X = 0` (linear interpolation, clamped to the grid).
    pub fn central_film(&self) -> f64 {
        interp_at(&self.x, &self.h, 0.0)
    }

    /// The smallest nodal film.
    pub fn min_film(&self) -> f64 {
        self.h.iter().copied().fold(f64::INFINITY, f64::min)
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
    interp_at_index(v, (x0 - x[0]) / (x[1] - x[0]))
}

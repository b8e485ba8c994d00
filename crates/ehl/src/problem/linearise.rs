//! The local linearisation of the discrete equations, shared by the Newton and multigrid
//! solvers.
//!
//! With `H_m = H₀ + cX_m²/2 − (1/π) Σ_j K_{m−j} P_j`, the Jacobian of the Reynolds residual
//! `F_i = L_i(P) − f_i` is
//!
//! `∂F_i/∂P_j = loc_{i, j−i} − (1/π) Σ_o g_{i,o} K_{|i+o−j|}`,  `∂F_i/∂H₀ = Σ_o g_{i,o}`,
//!
//! where, for `o = −2 … 2`, `loc_{i,o} = ∂L_i/∂P_{i+o}` at fixed film and `g_{i,o} = ∂L_i/∂H_{i+o}`
//! at fixed pressure (the film couples every pressure to every equation through the kernel,
//! the rest is local). From the operator of [`super::reynolds`]:
//!
//! - Poiseuille: the tridiagonal `(ε_{i−½}, −ε_{i−½} − ε_{i+½}, ε_{i+½})/Δ²` in `loc`, and through
//!   the face coefficients' derivatives in the nodes' `ln ε` ([`super::reynolds::face`]),
//!   `∂ ln ε_m = (ln ε)_P,m δP_m + (ln ε)_H,m δH_m`, the terms
//!   `[(P_{i+1} − P_i) ∂ε_{i+½} − (P_i − P_{i−1}) ∂ε_{i−½}]/Δ²`;
//! - wedge: `−ū Σ_k (dir · w_k/Δ) (ρ̄′_m H_m δP_m + ρ̄_m δH_m)`, `m = i − dir·k` over the upwind
//!   stencil; squeeze `−s (ρ̄′_i H_i δP_i + ρ̄_i δH_i)`.
//!
//! The load row is `Δ Σ δP` for smooth surfaces; with rough surfaces the asperity load
//! `Δ Σ' P_a(H_i)` adds `Σ_i Δ w_i P_a′(H_i) δH_i` (`w_i` the trapezoidal weights), which
//! couples the load row to every pressure through the film as the Reynolds rows are.
//!
//! `(ln ε)_P` and `(ln ε)_H` come from the fluid ([`crate::fluid`]) through
//! [`super::Level::update_fluid`]; they stay finite where ε underflows or the viscosity
//! overflows. Where there is no film the face is closed and its derivatives are zero. A node
//! held at `P = 0` (cavitated, its equation not asking for pressure) has the row `δP_i = 0`
//! instead: its coefficients are zero here.
//!
//! [`Linearisation::apply`] evaluates the product of this Jacobian with a change `(v, w)` of
//! `(P, H₀)` in O(N log N), the film change `w − (1/π) K * v` by the level's FFT.

use super::reynolds::upwind_weights;
use super::{Coefficients, Level};

/// The local coefficients of the linearised equations at one state of a level.
pub(crate) struct Linearisation {
    /// `g_{i,o} = ∂L_i/∂H_{i+o}`, `o = −2 … 2` at index `o + 2`.
    pub g: Vec<[f64; 5]>,
    /// `loc_{i,o} = ∂L_i/∂P_{i+o}` at fixed film.
    pub loc: Vec<[f64; 5]>,
    /// Nodes held at `P = 0` (and the two ends).
    pub held: Vec<bool>,
    /// Load-row coefficients of the film, `Δ w_i dP_a,i/dH` (`w_i` the trapezoidal weights;
    /// zero for smooth surfaces).
    pub load_h: Vec<f64>,
    /// Whether any `load_h` is non-zero.
    pub rough: bool,
    /// Film change of [`Self::apply`].
    dh: Vec<f64>,
}

impl Linearisation {
    /// Buffers for a grid of `n` nodes.
    pub fn new(n: usize) -> Self {
        Self {
            g: vec![[0.0; 5]; n],
            loc: vec![[0.0; 5]; n],
            held: vec![true; n],
            load_h: vec![0.0; n],
            rough: false,
            dh: vec![0.0; n],
        }
    }

    /// The held set of the current state: cavitated nodes whose equation does not ask for
    /// pressure, and the ends.
    pub fn set_held(&mut self, lv: &Level, c: &Coefficients) {
        for i in 0..lv.n {
            self.held[i] = lv.is_held(i, c);
        }
    }

    /// [`Self::set_held`] from the residuals `r_i` of the state as it stands (interior nodes;
    /// the ends are held).
    pub fn set_held_with(&mut self, lv: &Level, residual: &[f64]) {
        let n = lv.n;
        self.held[0] = true;
        self.held[n - 1] = true;
        let interior = self.held[1..n - 1].iter_mut().zip(&lv.p[1..n - 1]);
        for ((h, p), r) in interior.zip(&residual[1..n - 1]) {
            *h = super::holds(*p, *r);
        }
    }

    /// The row coefficients at the current state of `lv` (its fields up to date) for the
    /// current held set.
    pub fn compute(&mut self, lv: &Level, c: &Coefficients) {
        let n = lv.n;
        let dx = lv.dx;
        let inv2 = 1.0 / (dx * dx);
        // Slices of the grid's length, so that the stencils' indices need no checks.
        let (p, eps, ln_eps) = (&lv.p[..n], &lv.eps[..n], &lv.ln_eps[..n]);
        let (lp, lh) = (&lv.ln_eps_p[..n], &lv.ln_eps_h[..n]);
        let (d_rho, h, rho) = (&lv.d_rho[..n], &lv.h[..n], &lv.rho[..n]);
        let (gs, locs, held) = (&mut self.g[..n], &mut self.loc[..n], &self.held[..n]);
        self.rough = c.asperity.is_some();
        if self.rough {
            for (i, (a, s)) in self.load_h.iter_mut().zip(&lv.pa_h).enumerate() {
                let wt = if i == 0 || i == n - 1 { 0.5 } else { 1.0 };
                *a = dx * wt * s;
            }
        }
        gs[0] = [0.0; 5];
        locs[0] = [0.0; 5];
        gs[n - 1] = [0.0; 5];
        locs[n - 1] = [0.0; 5];
        for i in 1..n - 1 {
            let mut g = [0.0; 5];
            let mut loc = [0.0; 5];
            if !held[i] {
                let (ep, ap_i, ap_j) =
                    super::reynolds::face(eps[i], ln_eps[i], eps[i + 1], ln_eps[i + 1]);
                let (em, am_i, am_j) =
                    super::reynolds::face(eps[i], ln_eps[i], eps[i - 1], ln_eps[i - 1]);
                let dpp = (p[i + 1] - p[i]) * inv2;
                let dpm = (p[i] - p[i - 1]) * inv2;
                // Coefficients of ∂ln ε_{i−1}, ∂ln ε_i, ∂ln ε_{i+1} in the Poiseuille derivative.
                let ce = [-dpm * am_j, dpp * ap_i - dpm * am_i, dpp * ap_j];
                loc[1] += em * inv2;
                loc[2] -= (em + ep) * inv2;
                loc[3] += ep * inv2;
                for (o, cek) in ce.iter().enumerate() {
                    let m = i + o - 1;
                    loc[o + 1] += cek * lp[m];
                    g[o + 1] += cek * lh[m];
                }
                if c.u != 0.0 {
                    let (w, dir) = upwind_weights(i, n, c.u, c.wedge);
                    let coef = -c.u * dir as f64 / dx;
                    for (k, wk) in w.iter().enumerate() {
                        if *wk != 0.0 {
                            let off = -dir * k as isize;
                            let m = (i as isize + off) as usize;
                            let slot = (off + 2) as usize;
                            loc[slot] += coef * wk * d_rho[m] * h[m];
                            g[slot] += coef * wk * rho[m];
                        }
                    }
                }
                if c.squeeze != 0.0 {
                    loc[2] -= c.squeeze * d_rho[i] * h[i];
                    g[2] -= c.squeeze * rho[i];
                }
            }
            gs[i] = g;
            locs[i] = loc;
        }
    }

    /// `∂F_i/∂H₀`.
    #[inline]
    pub fn h0_coefficient(&self, i: usize) -> f64 {
        self.g[i].iter().sum()
    }

    /// `out = J (v, w)` on the interior rows (held rows: `out_i = v_i`; `out_0 = out_{N−1} = 0`)
    /// and returns the load row `Δ Σ v + Σ_i load_h_i δH_i` (the second sum, the asperities'
    /// load change through the film change `δH`, only for rough surfaces). `v` must vanish at
    /// both ends.
    pub fn apply(
        &mut self,
        lv: &mut Level,
        c: &Coefficients,
        v: &[f64],
        w: f64,
        out: &mut [f64],
    ) -> f64 {
        let n = lv.n;
        // `Σ v`, for the load row: the deflection forms it (in the same order).
        let v_sum = if c.elastic {
            let s = lv.deflect(v, &mut self.dh);
            for d in self.dh.iter_mut() {
                *d = w - *d;
            }
            s
        } else {
            self.dh.fill(w);
            v.iter().sum::<f64>()
        };
        out[0] = 0.0;
        out[n - 1] = 0.0;
        // The rows next to the ends, whose stencil reaches past them.
        let edge = |i: usize| -> f64 {
            let (loc, g) = (&self.loc[i], &self.g[i]);
            let mut s = 0.0;
            for o in 0..5 {
                let m = i as isize + o as isize - 2;
                if (0..n as isize).contains(&m) {
                    let m = m as usize;
                    s += loc[o] * v[m] + g[o] * self.dh[m];
                }
            }
            s
        };
        for i in [1, n - 2] {
            if i >= 1 && i < n - 1 {
                out[i] = if self.held[i] { v[i] } else { edge(i) };
            }
        }
        if n >= 5 {
            let rows = self.loc[2..n - 2]
                .iter()
                .zip(&self.g[2..n - 2])
                .zip(&self.held[2..n - 2])
                .zip(v.windows(5).zip(self.dh.windows(5)));
            for (o, (((loc, g), held), (vw, dw))) in out[2..n - 2].iter_mut().zip(rows) {
                *o = if *held {
                    vw[2]
                } else {
                    let mut s = 0.0;
                    for k in 0..5 {
                        s += loc[k] * vw[k] + g[k] * dw[k];
                    }
                    s
                };
            }
        }
        debug_assert_eq!(v_sum.to_bits(), v.iter().sum::<f64>().to_bits());
        let mut load = lv.dx * v_sum;
        if self.rough {
            load += self
                .load_h
                .iter()
                .zip(&self.dh)
                .map(|(a, d)| a * d)
                .sum::<f64>();
        }
        load
    }
}

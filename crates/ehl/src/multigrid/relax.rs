//! Relaxation of the discrete Reynolds equation: Gauss–Seidel where the Poiseuille term
//! dominates, Jacobi distributive where it is small (paper Eqs. 31–35; Venner & Lubrecht 2000,
//! §8.3), with the cavitation condition enforced by projection `P ← max(P, 0)`.
//!
//! For node `i` the Newton-like change is `δ_i = r_i / A_i`, `r = f − L(P)`.
//!
//! - Gauss–Seidel (`P_i ← P_i + ω_gs δ_i`, sweeping downstream): `A_i = ∂L_i/∂P_i` with the
//!   film's dependence on `P_i` through the kernel, `∂H_j/∂P_i = −K_{j−i}/π`:
//!   `A_i = −(ε_{i−½} + ε_{i+½})/Δ² + (|ū|/(πΔ)) Σ_k a_k ρ̄_{i∓k} K_k + s ρ̄_i K_0/π`
//!   (`a_k` the upwind weights; derivatives of ε, ρ̄, η̄ with respect to P are neglected).
//! - Jacobi distributive: all `δ_i` are computed first, then applied as
//!   `P_i ← P_i + ω_ja (δ_i − (δ_{i−1} + δ_{i+1})/2)`. The pattern `(−½, 1, −½)` is a second
//!   difference, so its effect on the film through the long-range kernel is local, which makes
//!   the first-kind integral equation of the high-pressure zone relaxable. Its coefficient uses
//!   `K̃_m = K_m − (K_{m−1} + K_{m+1})/2` and `−3(ε_{i−½} + ε_{i+½})/(2Δ²)`.
//! - The switch: Gauss–Seidel where the Poiseuille coefficient `(ε_{i−½} + ε_{i+½})/Δ²` is at
//!   least `κ` times the magnitude of the elastic part of `A_i`; Jacobi distributive elsewhere.
//!
//! After a sweep the deflection, film and fluid properties are recomputed once (FFT), so a
//! sweep costs O(N log N) and allocates nothing.

use super::level::Level;
use crate::lubricant::Rheology;
use crate::reynolds::{self, Coefficients, upwind_weights};
use std::f64::consts::PI;

/// Point-by-point or simultaneous relaxation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scheme {
    /// Point Gauss–Seidel / Jacobi distributive (this module).
    Point,
    /// Simultaneous relaxation of the whole line by one banded solve ([`super::line`]).
    #[default]
    Line,
}

/// Relaxation parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Relaxation {
    /// Point or line relaxation.
    pub scheme: Scheme,
    /// Gauss–Seidel factor ω_gs.
    pub omega_gs: f64,
    /// Jacobi distributive factor ω_ja.
    pub omega_ja: f64,
    /// Switch ratio κ (see the module docs).
    pub switch: f64,
}

impl Default for Relaxation {
    /// Line relaxation with `ω_gs = ω_ja = 1` and `κ = 2` (the banded solve is a Newton-like
    /// step, so no damping is needed; measured over the M–L map, see `BENCHMARKS.md`).
    fn default() -> Self {
        Self {
            scheme: Scheme::Line,
            omega_gs: 1.0,
            omega_ja: 1.0,
            switch: 2.0,
        }
    }
}

impl Relaxation {
    /// Point relaxation with the factors it needs: `ω_ja = 0.3` (at 0.6, the value of the
    /// literature, the sweep amplifies an error near the outlet spike at M = 20, L = 10;
    /// measured from the Newton solution at N = 257).
    pub fn point() -> Self {
        Self {
            scheme: Scheme::Point,
            omega_gs: 1.0,
            omega_ja: 0.3,
            switch: 2.0,
        }
    }
}

/// Elastic part of the diagonal coefficient with kernel values `k` (K or K̃).
#[inline]
fn elastic_diag(lv: &Level, i: usize, c: &Coefficients, k: &[f64]) -> f64 {
    if !c.elastic {
        return 0.0;
    }
    let mut e = 0.0;
    if c.u != 0.0 {
        let (w, dir) = upwind_weights(i, lv.n, c.u, c.wedge);
        let mut s = 0.0;
        for (m, wm) in w.iter().enumerate() {
            if *wm != 0.0 {
                let j = (i as isize - dir * m as isize) as usize;
                s += wm * lv.rho[j] * k[m];
            }
        }
        e += c.u.abs() * s / (PI * lv.dx);
    }
    e + c.squeeze * lv.rho[i] * k[0] / PI
}

/// `max(P + δ, 0)` with the increase limited to `P/2 + 0.05` per update: in the piezoviscous
/// inlet an overshoot makes η̄ = exp(ᾱP) astronomically large, ε vanishes and nothing would
/// bring the pressure back (a runaway seen at L = 20). The limit is inactive at convergence.
#[inline]
pub(crate) fn limited(p: f64, delta: f64) -> f64 {
    (p + delta.min(0.5 * p + 0.05)).max(0.0)
}

/// One relaxation sweep on a level, followed by the film update.
pub(crate) fn sweep(lv: &mut Level, c: &Coefficients, rheo: &Rheology, rx: &Relaxation) {
    if rx.scheme == Scheme::Line {
        super::line::sweep(lv, c, rheo, rx.omega_gs, rx.omega_ja, rx.switch);
        return;
    }
    let n = lv.n;
    let dx2 = lv.dx * lv.dx;
    let k = lv.k;
    let kt = lv.kt;
    // Gauss–Seidel points, in the direction of the flow (upstream first).
    let forward = c.u >= 0.0;
    let mut any_jd = false;
    for step in 1..n - 1 {
        let i = if forward { step } else { n - 1 - step };
        lv.delta[i] = 0.0;
        let em = 0.5 * (lv.eps[i] + lv.eps[i - 1]);
        let ep = 0.5 * (lv.eps[i] + lv.eps[i + 1]);
        let ap = (em + ep) / dx2;
        let e = elastic_diag(lv, i, c, &k);
        let gs = ap >= rx.switch * e.abs();
        lv.line_row[i] = gs;
        if gs {
            let a = -ap + e.min(0.0);
            if a < 0.0 {
                let l = reynolds::operator_at(i, &lv.p, &lv.h, &lv.rho, &lv.eps, lv.dx, c);
                let r = lv.f[i] - l;
                lv.p[i] = limited(lv.p[i], rx.omega_gs * r / a);
            }
        } else {
            any_jd = true;
        }
    }
    if any_jd {
        // Jacobi distributive points: changes from the state after the Gauss–Seidel pass.
        for i in 1..n - 1 {
            if lv.line_row[i] {
                continue;
            }
            let em = 0.5 * (lv.eps[i] + lv.eps[i - 1]);
            let ep = 0.5 * (lv.eps[i] + lv.eps[i + 1]);
            let a = -1.5 * (em + ep) / dx2 + elastic_diag(lv, i, c, &kt).min(0.0);
            if a < 0.0 {
                let l = reynolds::operator_at(i, &lv.p, &lv.h, &lv.rho, &lv.eps, lv.dx, c);
                lv.delta[i] = (lv.f[i] - l) / a;
            }
        }
        // Apply the distributed changes; P_0 and P_{N−1} stay zero.
        let mut prev = 0.0;
        for i in 1..n - 1 {
            let di = lv.delta[i];
            let change = di - 0.5 * (prev + lv.delta[i + 1]);
            prev = di;
            if change != 0.0 {
                lv.p[i] = limited(lv.p[i], rx.omega_ja * change);
            }
        }
        lv.delta.fill(0.0);
    }
    lv.update(c, rheo);
}

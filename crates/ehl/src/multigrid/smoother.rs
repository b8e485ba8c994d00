//! Relaxation of the linearised equations: simultaneous Gauss–Seidel / Jacobi-distributive
//! changes solved from one banded system (Venner & Lubrecht, *Multilevel Methods in
//! Lubrication*, 2000, ch. 3 and 8, where the two kinds of change are applied along a grid
//! line; in a line contact the line is the whole grid).
//!
//! # The changes
//! A sweep changes the pressure by `δP = T y`, column `j` of `T` being
//!
//! - `e_j` (a Gauss–Seidel column) where the Poiseuille term dominates:
//!   `(Δ/Δ_ref)² (ε_{j−1} + 2ε_j + ε_{j+1})/(2Δ²) ≥ κ |∂F_j/∂P_j|_elastic`, with `Δ_ref` the
//!   spacing of a 33-node grid on the domain, so that every level makes the same choice;
//! - `e_j − (e_{j−1} + e_{j+1})/2` (a Jacobi-distributive column) elsewhere: the second
//!   difference turns the long-range kernel `K_m ~ ln m` into `K̃_m ~ 1/m²`, so that the
//!   first-kind integral equation of the high-pressure zone becomes banded.
//!
//! # The sweep
//! With `J` the Jacobian of the linearisation ([`crate::problem::linearise`]) and `ρ` the
//! residual of the linear system, a sweep solves `(J T)_w y = ρ`, `(J T)_w` the entries of
//! `J T` within `w = 3` of the diagonal, and sets `δP ← δP + T(ω ∘ y)` (`ω_gs` on
//! Gauss–Seidel columns, `ω_ja` on distributive ones). Held nodes keep `δP = 0` (their rows are
//! the identity and their columns are left out). The film constant is left to the coarse
//! grids: the load balance is a global constraint, which the coarsest grid solves exactly.
//! The banded matrix depends only on the linearisation, so it is assembled and factored once
//! per linearisation ([`super::band`]); a sweep is one back-substitution, `O(N w)`.

use super::band::BandLu;
use crate::problem::Level;
use crate::problem::linearise::Linearisation;

/// Half-bandwidth `w` of the relaxation system.
pub(crate) const HALF_BAND: usize = 3;

/// The factored banded relaxation system of one level.
pub(crate) struct Smoother {
    band: BandLu<HALF_BAND>,
    /// Whether column `j` is Jacobi-distributive.
    jd: Vec<bool>,
    /// Interior nodes that are held.
    held: Vec<bool>,
    /// `K_m/π`, `m = 0 … w + 3`.
    kpi: Vec<f64>,
    /// Whether the factorisation succeeded (a failed one makes the sweep a no-op).
    ready: bool,
}

impl Smoother {
    /// Buffers for a grid of `n` nodes and spacing `dx`.
    pub fn new(n: usize, dx: f64) -> Self {
        Self {
            band: BandLu::new(n.saturating_sub(2).max(1)),
            jd: vec![false; n],
            held: vec![true; n],
            kpi: (0..HALF_BAND + 4)
                .map(|m| crate::elastic::kernel(m as i64, dx) / std::f64::consts::PI)
                .collect(),
            ready: false,
        }
    }

    /// Sets the grid spacing (the kernel values of the band).
    pub fn set_dx(&mut self, dx: f64) {
        for (m, v) in self.kpi.iter_mut().enumerate() {
            *v = crate::elastic::kernel(m as i64, dx) / std::f64::consts::PI;
        }
    }

    /// Assembles and factors `(J T)_w` for the linearisation `lin` of `lv`; `switch` is κ and
    /// `switch_scale` `(Δ/Δ_ref)²`. Returns whether the factorisation succeeded.
    pub fn prepare(
        &mut self,
        lv: &Level,
        lin: &Linearisation,
        elastic: bool,
        switch: f64,
        switch_scale: f64,
    ) -> bool {
        let n = lv.n;
        let m = n - 2;
        let w = HALF_BAND;
        let dx2 = lv.dx * lv.dx;
        self.held.copy_from_slice(&lin.held);
        for j in 1..n - 1 {
            self.jd[j] = if elastic && !self.held[j] {
                let ap =
                    switch_scale * (0.5 * (lv.eps[j - 1] + 2.0 * lv.eps[j] + lv.eps[j + 1])) / dx2;
                let mut e = 0.0;
                for (s, gs) in lin.g[j].iter().enumerate() {
                    e -= gs * self.kpi[(s as isize - 2).unsigned_abs()];
                }
                ap < switch * e.abs()
            } else {
                false
            };
        }
        self.band.reset(m);
        let mut jrow = [0.0; 2 * HALF_BAND + 3];
        for r in 0..m {
            let i = r + 1;
            if self.held[i] {
                self.band.set(r, r, 1.0);
                continue;
            }
            // J(i, i + d) for d = −w−1 … w+1 (the distributive columns need one more on each
            // side), zero on held columns and outside the interior: the local part plus
            // −Σ_o g_{i,o} K_{|o−2−d|}/π (the Jacobian entry of `crate::problem::linearise`).
            let (g, loc) = (&lin.g[i], &lin.loc[i]);
            for (k, jv) in jrow.iter_mut().enumerate() {
                let d = k as isize - (w as isize + 1);
                let j = i as isize + d;
                *jv = if j < 1 || j as usize > n - 2 || self.held[j as usize] {
                    0.0
                } else {
                    let mut v = if d.abs() <= 2 {
                        loc[(d + 2) as usize]
                    } else {
                        0.0
                    };
                    if elastic {
                        for (o, go) in g.iter().enumerate() {
                            v -= go * self.kpi[(o as isize - 2 - d).unsigned_abs()];
                        }
                    }
                    v
                };
            }
            let mut any = false;
            for col in r.saturating_sub(w)..=(r + w).min(m - 1) {
                let j = col + 1;
                if self.held[j] {
                    continue;
                }
                let k = col + w + 1 - r;
                let v = if self.jd[j] {
                    jrow[k] - 0.5 * (jrow[k - 1] + jrow[k + 1])
                } else {
                    jrow[k]
                };
                if v != 0.0 {
                    any = true;
                }
                self.band.set(r, col, v);
            }
            if !any {
                // No coefficient at all (no flow, no film coupling): the node is held.
                self.held[i] = true;
                self.band.set(r, r, 1.0);
            }
        }
        self.ready = self.band.factor();
        self.ready
    }

    /// One sweep: `dv ← dv + T(ω ∘ y)` with `(J T)_w y = res` (`res` and `dv` of length n, the
    /// interior used; `y` a scratch of length n).
    pub fn sweep(
        &mut self,
        res: &[f64],
        y: &mut [f64],
        dv: &mut [f64],
        omega_gs: f64,
        omega_ja: f64,
    ) {
        if !self.ready {
            return;
        }
        let n = res.len();
        let m = n - 2;
        for ((yr, h), r) in y[..m].iter_mut().zip(&self.held[1..]).zip(&res[1..]) {
            *yr = if *h { 0.0 } else { *r };
        }
        self.band.solve(&mut y[..m]);
        for (r, &d) in y[..m].iter().enumerate() {
            let j = r + 1;
            if self.held[j] {
                continue;
            }
            if self.jd[j] {
                let d = omega_ja * d;
                dv[j] += d;
                if !self.held[j - 1] {
                    dv[j - 1] -= 0.5 * d;
                }
                if !self.held[j + 1] {
                    dv[j + 1] -= 0.5 * d;
                }
            } else {
                dv[j] += omega_gs * d;
            }
        }
    }

    /// Nodes the smoother treats as held (the linearisation's, plus rows with no coefficient).
    pub fn held(&self) -> &[bool] {
        &self.held
    }
}

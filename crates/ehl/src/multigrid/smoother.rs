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
//! per linearisation ([`super::band`]); a sweep is one back-substitution, `O(N w)`. Only the
//! rows from the first to the last node that is not held enter the system: a held row outside
//! them is the identity and couples to no other row.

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
    /// `K_{|o−2−d|}/π` at `[d + w + 1][o]`, `d = −w−1 … w+1`, `o = 0 … 4`: the elastic part
    /// of the Jacobian entry `J(i, i + d)` is `−Σ_o g_{i,o}` times row `d` of it.
    km: [[f64; 5]; 2 * HALF_BAND + 3],
    /// The same table transposed, `kt[o][d + w + 1] = km[d + w + 1][o]`, for the assembly's
    /// loop over the offsets `o`.
    kt: [[f64; 2 * HALF_BAND + 3]; 5],
    /// The rows `lo..hi` (interior rows, `r = i − 1`) from the first to the last node that is
    /// not held: the banded system is assembled and solved on them alone (the rows outside are
    /// the identity, decoupled from the rest, and their change is zero).
    lo: usize,
    hi: usize,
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
            km: kernel_rows(dx),
            kt: transpose(&kernel_rows(dx)),
            lo: 0,
            hi: 0,
            ready: false,
        }
    }

    /// Sets the grid spacing (the kernel values of the band).
    pub fn set_dx(&mut self, dx: f64) {
        self.km = kernel_rows(dx);
        self.kt = transpose(&self.km);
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
                for (gs, k) in lin.g[j].iter().zip(&self.km[w + 1]) {
                    e -= gs * k;
                }
                ap < switch * e.abs()
            } else {
                false
            };
        }
        // The window of rows that can change: a held row outside it is the identity with no
        // coupling (held columns are left out), so leaving it out changes no other row.
        let free = |r: &usize| !self.held[r + 1];
        let (lo, hi) = match ((0..m).find(free), (0..m).rev().find(free)) {
            (Some(a), Some(b)) => (a, b + 1),
            _ => (0, 0),
        };
        (self.lo, self.hi) = (lo, hi);
        self.band.reset(hi - lo);
        const WIDTH: usize = 2 * HALF_BAND + 3;
        for r in lo..hi {
            let i = r + 1;
            if self.held[i] {
                self.band.set(r - lo, r - lo, 1.0);
                continue;
            }
            // J(i, i + d) for d = −w−1 … w+1 (the distributive columns need one more on each
            // side), zero on held columns and outside the interior: the local part plus
            // −Σ_o g_{i,o} K_{|o−2−d|}/π (the Jacobian entry of `crate::problem::linearise`),
            // the terms subtracted in the order of `o`.
            let (g, loc) = (&lin.g[i], &lin.loc[i]);
            let mut jrow = [0.0; WIDTH];
            jrow[w - 1..=w + 3].copy_from_slice(loc);
            if elastic {
                for (go, kt) in g.iter().zip(&self.kt) {
                    for (jv, kk) in jrow.iter_mut().zip(kt) {
                        *jv -= go * kk;
                    }
                }
            }
            // A row whose band and distributive neighbours are all free interior columns
            // inside the window: its entries go to the band as they are.
            if i > w + 1
                && i + w + 1 < n - 1
                && r >= lo + w
                && r + w < hi
                && !self.held[i - w - 1..=i + w + 1].contains(&true)
            {
                let jd = &self.jd[i - w..=i + w];
                let row = self.band.row_mut(r - lo);
                let mut any = false;
                for (k, (v, jd)) in row.iter_mut().zip(jd).enumerate() {
                    let k = k + 1;
                    *v = if *jd {
                        jrow[k] - 0.5 * (jrow[k - 1] + jrow[k + 1])
                    } else {
                        jrow[k]
                    };
                    any |= *v != 0.0;
                }
                if !any {
                    self.held[i] = true;
                    self.band.set(r - lo, r - lo, 1.0);
                }
                continue;
            }
            // Zero on held columns and outside the interior (column `j = i + k − w − 1`).
            for (k, jv) in jrow.iter_mut().enumerate() {
                let j = (i + k).wrapping_sub(w + 1);
                if j < 1 || j > n - 2 || self.held[j] {
                    *jv = 0.0;
                }
            }
            let mut any = false;
            let (c0, c1) = (r.saturating_sub(w).max(lo), (r + w).min(hi - 1));
            for col in c0..=c1 {
                let j = col + 1;
                let k = col + w + 1 - r;
                // A held column's entry is zero already (`jrow[k]`), its distributive
                // neighbours are not used.
                let v = if self.held[j] {
                    0.0
                } else if self.jd[j] {
                    jrow[k] - 0.5 * (jrow[k - 1] + jrow[k + 1])
                } else {
                    jrow[k]
                };
                any |= v != 0.0;
                self.band.set(r - lo, col - lo, v);
            }
            if !any {
                // No coefficient at all (no flow, no film coupling): the node is held.
                self.held[i] = true;
                self.band.set(r - lo, r - lo, 1.0);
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
        let (lo, hi) = (self.lo, self.hi);
        let yw = &mut y[lo..hi];
        for ((yr, h), r) in yw.iter_mut().zip(&self.held[lo + 1..]).zip(&res[lo + 1..]) {
            *yr = if *h { 0.0 } else { *r };
        }
        self.band.solve(yw);
        for (r, &d) in yw.iter().enumerate() {
            let j = lo + r + 1;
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

/// The table [`Smoother::kt`] from [`Smoother::km`].
fn transpose(km: &[[f64; 5]; 2 * HALF_BAND + 3]) -> [[f64; 2 * HALF_BAND + 3]; 5] {
    std::array::from_fn(|o| std::array::from_fn(|k| km[k][o]))
}

/// The table [`Smoother::km`] for a grid of spacing `dx`.
fn kernel_rows(dx: f64) -> [[f64; 5]; 2 * HALF_BAND + 3] {
    let kpi = |m: usize| crate::elastic::kernel(m as i64, dx) / std::f64::consts::PI;
    std::array::from_fn(|k| {
        std::array::from_fn(|o| {
            kpi((o as isize - k as isize + HALF_BAND as isize - 1).unsigned_abs())
        })
    })
}

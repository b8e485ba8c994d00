//! Newton–Raphson on the full discrete line-contact problem, with its analytic Jacobian.
//!
//! The classical alternative to multigrid (paper Appendix, Eqs.; Houpert & Hamrock,
//! *J. Tribol.* 108 (1986) 411–420): all equations of one grid are linearised together and
//! the dense linear system is solved directly.
//!
//! # Unknowns and equations
//! On a grid of `N` nodes the unknowns are `z = (P_1 … P_{N−2}, H₀)` (`N − 1` of them; the end
//! values `P_0 = P_{N−1} = 0` are fixed) and the equations are exactly those of
//! [`crate::reynolds`]:
//!
//! - `F_i = L_i(P) − f_i = 0` at a pressurised node `i = 1 … N−2`, with
//!   `L_i = [ε_{i+½}(P_{i+1} − P_i) − ε_{i−½}(P_i − P_{i−1})]/Δ² − ū D⁻(ρ̄H)_i − s ρ̄_i H_i`;
//! - `F_i = P_i = 0` at a cavitated node (the active set, below);
//! - `F_{N−1} = Δ Σ P − g = 0` (load balance; `g = π/2` on the finest grid).
//!
//! The paper's first unknown `ρ_m h_m` (Eqs.) belongs to the *integrated* Reynolds
//! equation `h³ dp/dx = K η (h − ρ_m h_m/ρ)`, whose integration constant is the flux at the
//! point of zero pressure gradient. Here the *differential* form is discretised (the same
//! equations as the multigrid solver, so that the two agree at equal N) and the outlet is a
//! free boundary found by the active set, so there is no flux constant: the unknowns are P and
//! H₀ only, and the Jacobian is `(N−1) × (N−1)` instead of the paper's `(N+1) × (N+1)`.
//!
//! # The Jacobian
//! With `H_m = H₀ + c X_m²/2 − (1/π) Σ_j K_{m−j} P_j`, `ρ̄_m = ρ̄(P_m p_H)`, `η̄_m = η̄(P_m p_H)` and
//! `ε_m = ρ̄_m max(H_m, 0)³/(η̄_m λ)`:
//!
//! - `∂H_m/∂P_j = −K_{m−j}/π` (dense: every pressure moves every film value), `∂H_m/∂H₀ = 1`;
//! - `∂ε_m/∂P_j = a_m δ_{mj} + b_m ∂H_m/∂P_j` with
//!   `a_m = ε_m p_H (ρ̄′/ρ̄ − (ln η̄)′)` and `b_m = 3 ε_m / H_m` (0 where `H_m ≤ 0`);
//! - Poiseuille: `∂/∂P_j` of the central difference gives the tridiagonal part
//!   `(ε_{i−½}, −ε_{i−½} − ε_{i+½}, ε_{i+½})/Δ²` plus
//!   `[(P_{i+1} − 2P_i + P_{i−1}) ∂ε_i + (P_{i+1} − P_i) ∂ε_{i+1} − (P_i − P_{i−1}) ∂ε_{i−1}]/(2Δ²)`;
//! - wedge: `−ū Σ_k (dir · w_k/Δ) (ρ̄′_m p_H H_m δ_{mj} + ρ̄_m ∂H_m/∂P_j)`, `m = i − dir·k` over
//!   the upwind stencil ([`crate::reynolds`]), and the squeeze term likewise with `−s`.
//!
//! So row `i` is a banded local part plus `Σ_m g_{im} ∂H_m/∂P_j`, `m ∈ i−2 … i+2`, which is
//! assembled as `−(1/π) Σ_m g_{im} K_{|m−j|}` (the kernel is symmetric) in O(N²); the H₀ column
//! is `Σ_m g_{im}`. Where the viscosity overflows (`ε` set to 0) the derivatives are 0, as are
//! those of the clamped `ρ̄(max(p,0))`, `η̄(max(p,0))` for `p < 0` (the right derivative is used at
//! `p = 0`, as the forward-difference Jacobian it replaces did). Checked against central
//! differences of the full discrete operator in the tests (Barus, Roelands, Dowson–Higginson,
//! both wedge orders, with squeeze).
//!
//! # Cavitation, damping, linear algebra
//! Active set: at each step a node is cavitated (its row is the identity, its
//! pressure held at exactly 0) where `P_i ≤ 0` and its Reynolds equation does not ask for
//! pressure (`L_i − f_i ≤ 0`); after each step `P ← max(P, 0)`. Converged means the masked
//! residual of the multigrid driver *and* the complementarity violation (`L_i − f_i > 0` where
//! `P_i = 0`) are below the tolerance, so a Newton solution is a solution of the same
//! complementarity problem as the multigrid one. The step is halved (up to five times) while it increases `‖F‖∞`. The
//! dense system is factored by LU with partial pivoting (`faer`, in place, no allocation after
//! construction). Cost per iteration: O(N²) to assemble, `2N³/3` flops to factor, memory
//! `8(N−1)²` bytes for the Jacobian.

use crate::error::EhlError;
use crate::lubricant::Rheology;
use crate::multigrid::level::Level;
use crate::reynolds::{self, Coefficients, upwind_weights};
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::{MatMut, MatRef, Par};
use std::f64::consts::PI;

/// When the Newton iteration stops.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Stop {
    /// When the step is below 1e-12 relative (or after `max_iter`): the coarse-grid use.
    Step,
    /// When the relative residual and the relative load error (as measured by the multigrid
    /// driver) are both below the tolerance.
    Residual(f64),
}

/// What an iteration did.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct NewtonReport {
    /// Newton steps taken.
    pub iterations: usize,
    /// Relative residual of the start and after each step (only with [`Stop::Residual`]).
    pub initial: f64,
    pub history: Vec<f64>,
    /// Final relative residual and relative load error (only with [`Stop::Residual`]).
    pub residual: f64,
    pub load_error: f64,
    /// Whether the stopping test was met.
    pub converged: bool,
}

/// Work arrays of the Newton–Raphson solver on one grid of `n` nodes, allocated once.
pub(crate) struct Newton {
    n: usize,
    m: usize,
    /// Jacobian, `m × m`, column-major; overwritten by its LU factors.
    jac: Vec<f64>,
    f0: Vec<f64>,
    f1: Vec<f64>,
    z: Vec<f64>,
    cav: Vec<bool>,
    p_save: Vec<f64>,
    /// `K_k(Δ)/π`, `k = 0 … n−1`, for the `Δ` in `kernel_dx`.
    kernel: Vec<f64>,
    kernel_dx: f64,
    /// Per node: `dρ̄/dP`, `a_m = ∂ε_m/∂P_m|_H`, `b_m = ∂ε_m/∂H_m`.
    node: Vec<[f64; 3]>,
    /// Per row: coefficients `g_{i,i+o}` of `∂H_{i+o}` and local `∂L_i/∂P_{i+o}`, `o = −2 … 2`.
    g: Vec<[f64; 5]>,
    loc: Vec<[f64; 5]>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    mem: MemBuffer,
}

impl Newton {
    /// Buffers for a grid of `n ≥ 3` nodes (`8(n−1)²` bytes for the Jacobian).
    pub fn new(n: usize) -> Self {
        assert!(n >= 3);
        let m = n - 1;
        let req = StackReq::any_of(&[
            factor::lu_in_place_scratch::<usize, f64>(m, m, Par::Seq, Default::default()),
            solve::solve_in_place_scratch::<usize, f64>(m, 1, Par::Seq),
        ]);
        Self {
            n,
            m,
            jac: vec![0.0; m * m],
            f0: vec![0.0; m],
            f1: vec![0.0; m],
            z: vec![0.0; m],
            cav: vec![false; n],
            p_save: vec![0.0; n],
            kernel: vec![0.0; n],
            kernel_dx: f64::NAN,
            node: vec![[0.0; 3]; n],
            g: vec![[0.0; 5]; n],
            loc: vec![[0.0; 5]; n],
            perm: vec![0; m],
            perm_inv: vec![0; m],
            mem: MemBuffer::new(req),
        }
    }

    /// The Jacobian buffer (column-major `(n−1) × (n−1)`), as last assembled or factored.
    #[cfg(test)]
    pub(crate) fn jacobian(&self) -> &[f64] {
        &self.jac
    }

    /// Marks the cavitated nodes of the current state (`P ≤ 0`, and the two ends).
    pub(crate) fn init_active_set(&mut self, lv: &Level) {
        let n = lv.n;
        for i in 0..n {
            self.cav[i] = i == 0 || i == n - 1 || lv.p[i] <= 0.0;
        }
    }

    fn ensure_kernel(&mut self, dx: f64) {
        if self.kernel_dx != dx {
            for (k, v) in self.kernel.iter_mut().enumerate() {
                *v = crate::elastic::kernel(k as i64, dx) / PI;
            }
            self.kernel_dx = dx;
        }
    }

    /// Residual vector `F` of the current state of `lv` into `out`.
    fn eval(cav: &[bool], lv: &Level, c: &Coefficients, out: &mut [f64]) {
        let n = lv.n;
        for i in 1..n - 1 {
            out[i - 1] = if cav[i] {
                lv.p[i]
            } else {
                reynolds::operator_at(i, &lv.p, &lv.h, &lv.rho, &lv.eps, lv.dx, c) - lv.f[i]
            };
        }
        out[n - 2] = lv.load() - lv.load_target;
    }

    fn norm(v: &[f64]) -> f64 {
        v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
    }

    /// Assembles the analytic Jacobian `∂F/∂z` of the current state of `lv` (which must be
    /// up to date: `lv.update` called after the last change of `p` or `h0`) into `self.jac`.
    pub(crate) fn assemble(&mut self, lv: &Level, c: &Coefficients, rheo: &Rheology) {
        let n = lv.n;
        let m = self.m;
        assert_eq!(n, self.n);
        self.ensure_kernel(lv.dx);
        let dx = lv.dx;
        linearise(
            lv,
            c,
            rheo,
            &self.cav,
            &mut self.node,
            &mut self.g,
            &mut self.loc,
        );
        // Dense part, column by column (column j−1 ↔ P_j; column m−1 ↔ H₀).
        let kern = &self.kernel;
        for j in 1..n - 1 {
            let col = &mut self.jac[(j - 1) * m..j * m];
            for i in 1..n - 1 {
                let v = if self.cav[i] {
                    if i == j { 1.0 } else { 0.0 }
                } else {
                    let mut s = 0.0;
                    if c.elastic {
                        let g = &self.g[i];
                        for (o, go) in g.iter().enumerate() {
                            if *go != 0.0 {
                                let node = i + o;
                                // node − 2 − j, symmetric kernel.
                                let d = (node as isize - 2 - j as isize).unsigned_abs();
                                s -= go * kern[d];
                            }
                        }
                    }
                    let o = j as isize - i as isize;
                    if (-2..=2).contains(&o) {
                        s += self.loc[i][(o + 2) as usize];
                    }
                    s
                };
                col[i - 1] = v;
            }
            col[m - 1] = dx;
        }
        let col = &mut self.jac[(m - 1) * m..m * m];
        for i in 1..n - 1 {
            col[i - 1] = if self.cav[i] {
                0.0
            } else {
                self.g[i].iter().sum()
            };
        }
        col[m - 1] = 0.0;
    }

    /// Factors the assembled Jacobian in place and solves `J z = rhs` for `self.z` (which
    /// holds `rhs` on entry). Returns false if the solution is not finite (singular matrix).
    fn factor_solve(&mut self) -> bool {
        let m = self.m;
        let stack = MemStack::new(&mut self.mem);
        let a = MatMut::from_column_major_slice_mut(&mut self.jac, m, m);
        let (_, perm) = factor::lu_in_place(
            a,
            &mut self.perm,
            &mut self.perm_inv,
            Par::Seq,
            &mut *stack,
            Default::default(),
        );
        let lu = MatRef::from_column_major_slice(&self.jac, m, m);
        let rhs = MatMut::from_column_major_slice_mut(&mut self.z, m, 1);
        solve::solve_in_place(lu, lu, perm, rhs, Par::Seq, stack);
        self.z.iter().all(|v| v.is_finite())
    }

    /// Runs up to `max_iter` damped, projected Newton steps on `lv`, leaving it updated.
    pub fn solve(
        &mut self,
        lv: &mut Level,
        c: &Coefficients,
        rheo: &Rheology,
        max_iter: usize,
        stop: Stop,
    ) -> NewtonReport {
        let n = lv.n;
        let m = self.m;
        assert_eq!(n, self.n);
        self.init_active_set(lv);
        lv.update(c, rheo);
        let mut report = NewtonReport::default();
        if let Stop::Residual(tol) = stop {
            let (r, l) = measure(lv, c);
            (report.residual, report.load_error) = (r, l);
            report.initial = r;
            if r < tol && l.abs() < tol {
                report.converged = true;
                return report;
            }
        }
        for it in 0..max_iter {
            // Active set: a node is held at P = 0 where P ≤ 0 and its equation does not ask for
            // pressure; a cavitated node whose equation wants pressure (L_i − f_i > 0) is
            // released, and so is one the last step left at a (round-off) positive P.
            for i in 1..n - 1 {
                self.cav[i] = lv.p[i] <= 0.0
                    && reynolds::operator_at(i, &lv.p, &lv.h, &lv.rho, &lv.eps, lv.dx, c) - lv.f[i]
                        <= 0.0;
            }
            Self::eval(&self.cav, lv, c, &mut self.f0);
            let norm0 = Self::norm(&self.f0);
            self.assemble(lv, c, rheo);
            for i in 0..m {
                self.z[i] = -self.f0[i];
            }
            report.iterations = it + 1;
            if !self.factor_solve() {
                break;
            }
            // Damped, projected update.
            self.p_save.copy_from_slice(&lv.p);
            let h0_save = lv.h0;
            let mut t = 1.0;
            let mut accepted = false;
            for _ in 0..6 {
                for i in 1..n - 1 {
                    // A cavitated row reads P_i = 0: keep it exactly zero (no round-off).
                    lv.p[i] = if self.cav[i] {
                        0.0
                    } else {
                        (self.p_save[i] + t * self.z[i - 1]).max(0.0)
                    };
                }
                lv.h0 = h0_save + t * self.z[m - 1];
                lv.update(c, rheo);
                Self::eval(&self.cav, lv, c, &mut self.f1);
                if Self::norm(&self.f1) <= norm0 || norm0 == 0.0 {
                    accepted = true;
                    break;
                }
                t *= 0.5;
            }
            match stop {
                Stop::Residual(tol) => {
                    let (r, l) = measure(lv, c);
                    report.history.push(r);
                    (report.residual, report.load_error) = (r, l);
                    if !(r.is_finite() && lv.h0.is_finite()) {
                        break;
                    }
                    if r < tol && l.abs() < tol {
                        report.converged = true;
                        break;
                    }
                }
                Stop::Step => {
                    if !accepted {
                        // Keep the smallest step: the active set may have changed.
                        continue;
                    }
                    let step = Self::norm(&self.z[..m - 1]) * t;
                    let pmax = Self::norm(&lv.p).max(1e-12);
                    if step < 1e-12 * pmax
                        && (t * self.z[m - 1]).abs() < 1e-12 * lv.h0.abs().max(1e-6)
                    {
                        report.converged = true;
                        break;
                    }
                }
            }
        }
        report
    }
}

/// The linearisation shared by Newton and the line relaxation: per node `node[k] = (dρ̄/dP,
/// a_k, b_k)` and per interior row `i` the local coefficients `loc[i][o + 2] = ∂L_i/∂P_{i+o}|_H`
/// and the film coefficients `g[i][o + 2] = ∂L_i/∂H_{i+o}`, `o = −2 … 2` (module docs), so that
/// `∂L_i/∂P_j = loc_{i,j−i} − (1/π) Σ_o g_{i,o} K_{|i+o−j|}`. Rows marked in `cav` are zero.
pub(crate) fn linearise(
    lv: &Level,
    c: &Coefficients,
    rheo: &Rheology,
    cav: &[bool],
    node: &mut [[f64; 3]],
    g_out: &mut [[f64; 5]],
    loc_out: &mut [[f64; 5]],
) {
    let n = lv.n;
    let dx = lv.dx;
    let inv2 = 1.0 / (dx * dx);
    // Node derivatives.
    for (k, nd) in node.iter_mut().enumerate().take(n) {
        let pp = lv.p[k] * c.p_h;
        let drho = rheo.d_rho_dp(pp) * c.p_h;
        let e = lv.eps[k];
        let (a, b) = if e > 0.0 {
            let a = e * (drho / lv.rho[k] - rheo.d_ln_eta_dp(pp) * c.p_h);
            let b = if lv.h[k] > 0.0 {
                3.0 * e / lv.h[k]
            } else {
                0.0
            };
            (a, b)
        } else {
            (0.0, 0.0)
        };
        *nd = [drho, a, b];
    }
    // Row coefficients.
    for i in 1..n - 1 {
        let mut g = [0.0; 5];
        let mut loc = [0.0; 5];
        if !cav[i] {
            let p = &lv.p;
            let eps = &lv.eps;
            let ep = 0.5 * (eps[i] + eps[i + 1]);
            let em = 0.5 * (eps[i] + eps[i - 1]);
            // Coefficients of ∂ε_{i−1}, ∂ε_i, ∂ε_{i+1} in the Poiseuille derivative.
            let ce = [
                -0.5 * (p[i] - p[i - 1]) * inv2,
                0.5 * (p[i + 1] - 2.0 * p[i] + p[i - 1]) * inv2,
                0.5 * (p[i + 1] - p[i]) * inv2,
            ];
            loc[1] += em * inv2;
            loc[2] -= (em + ep) * inv2;
            loc[3] += ep * inv2;
            for (o, cek) in ce.iter().enumerate() {
                let [_, a, b] = node[i + o - 1];
                loc[o + 1] += cek * a;
                g[o + 1] += cek * b;
            }
            if c.u != 0.0 {
                let (w, dir) = upwind_weights(i, n, c.u, c.wedge);
                let coef = -c.u * dir as f64 / dx;
                for (k, wk) in w.iter().enumerate() {
                    if *wk != 0.0 {
                        let off = -dir * k as isize;
                        let k_node = (i as isize + off) as usize;
                        let slot = (off + 2) as usize;
                        loc[slot] += coef * wk * node[k_node][0] * lv.h[k_node];
                        g[slot] += coef * wk * lv.rho[k_node];
                    }
                }
            }
            if c.squeeze != 0.0 {
                loc[2] -= c.squeeze * node[i][0] * lv.h[i];
                g[2] -= c.squeeze * lv.rho[i];
            }
        }
        g_out[i] = g;
        loc_out[i] = loc;
    }
}

/// Relative residual (masked where cavitated) and relative load error, as in the multigrid
/// driver's convergence test, with the complementarity violation added to the residual:
/// a node with `P = 0` whose equation asks for pressure (`L_i − f_i > 0`) is not converged.
/// (The masked residual alone accepts a node that a step has just projected onto `P = 0`
/// and that the active set would release on the next step.)
pub(crate) fn measure(lv: &mut Level, c: &Coefficients) -> (f64, f64) {
    let (r, s) = lv.residual(c, true);
    let mut v2 = 0.0;
    for i in 1..lv.n - 1 {
        if lv.p[i] <= 0.0 {
            let l = reynolds::operator_at(i, &lv.p, &lv.h, &lv.rho, &lv.eps, lv.dx, c) - lv.f[i];
            if l > 0.0 {
                v2 += l * l;
            }
        }
    }
    let r = (r * r + v2).sqrt();
    let rel = if s > 0.0 { r / s } else { r };
    let g = lv.load_target;
    (rel, (g - lv.load()) / g)
}

/// The larger of [`measure`]'s relative residual and relative load error, infinity if not
/// finite: the merit by which the coarse solve and the line relaxation judge a step.
pub(crate) fn merit(lv: &mut Level, c: &Coefficients) -> f64 {
    let (r, l) = measure(lv, c);
    let m = r.max(l.abs());
    if m.is_finite() { m } else { f64::INFINITY }
}

/// Newton–Raphson on the finest grid of a single-level problem: `lv` holds the start, the
/// result is left in it. Fails with [`EhlError::NotConverged`] (iterations, residual, load
/// error) or [`EhlError::Diverged`].
pub(crate) fn solve_level(
    newton: &mut Newton,
    lv: &mut Level,
    c: &Coefficients,
    rheo: &Rheology,
    max_iter: usize,
    tolerance: f64,
) -> Result<NewtonReport, EhlError> {
    let rep = newton.solve(lv, c, rheo, max_iter, Stop::Residual(tolerance));
    if lv.p.iter().chain(&lv.h).any(|v| !v.is_finite()) || !rep.residual.is_finite() {
        return Err(EhlError::Diverged {
            cycles: rep.iterations,
            what: "pressure or film",
        });
    }
    if !rep.converged {
        return Err(EhlError::NotConverged {
            cycles: rep.iterations,
            residual: rep.residual,
            load_error: rep.load_error,
            tolerance,
        });
    }
    Ok(rep)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::lubricant::{Density, Lubricant, Viscosity};
    use crate::reynolds::WedgeOrder;

    /// The central-difference Jacobian of the full discrete operator (deflection by FFT, film,
    /// rheology): the oracle. Column-major `(n−1) × (n−1)`. The step is 1e-4 relative: the
    /// FFT deflection is exact to ~1e-13 relative only, and the film is a small difference of
    /// O(1) terms, so smaller steps drown the difference in round-off.
    pub(crate) fn fd_jacobian(
        lv: &mut Level,
        c: &Coefficients,
        rheo: &Rheology,
        cav: &[bool],
    ) -> Vec<f64> {
        let n = lv.n;
        let m = n - 1;
        let mut jac = vec![0.0; m * m];
        let mut fp = vec![0.0; m];
        let mut fm = vec![0.0; m];
        for j in 0..m {
            let (val, step) = if j < m - 1 {
                let v = lv.p[j + 1];
                (v, 1e-4 * v.abs().max(1e-2))
            } else {
                (lv.h0, 1e-4 * lv.h0.abs().max(1e-2))
            };
            let set = |lv: &mut Level, v: f64| {
                if j < m - 1 {
                    lv.p[j + 1] = v;
                } else {
                    lv.h0 = v;
                }
            };
            set(lv, val + step);
            lv.update(c, rheo);
            Newton::eval(cav, lv, c, &mut fp);
            set(lv, val - step);
            lv.update(c, rheo);
            Newton::eval(cav, lv, c, &mut fm);
            set(lv, val);
            for i in 0..m {
                jac[j * m + i] = (fp[i] - fm[i]) / (2.0 * step);
            }
        }
        lv.update(c, rheo);
        jac
    }

    /// A positive, EHL-like state: Hertzian pressure plus a small positive floor, H₀ such that
    /// min H = 0.05.
    fn state(n: usize, c: &Coefficients, rheo: &Rheology) -> Level {
        let mut lv = Level::new(n, -3.0, 1.5);
        for i in 1..n - 1 {
            let x = lv.x[i];
            lv.p[i] = (1.0 - x * x).max(0.0).sqrt() + 0.02 * (-(x * x)).exp();
        }
        lv.h0 = 0.0;
        lv.update(c, rheo);
        let hmin = lv.h.iter().copied().fold(f64::INFINITY, f64::min);
        lv.h0 = 0.05 - hmin;
        lv.update(c, rheo);
        lv
    }

    fn coeffs(wedge: WedgeOrder, squeeze: f64, u: f64) -> Coefficients {
        Coefficients {
            lambda: 2.0,
            u,
            squeeze,
            curvature: 1.0,
            p_h: 4e8,
            wedge,
            elastic: true,
        }
    }

    /// Max over rows of `max_j |J_a − J_fd| / max_j |J_fd|`, and the max over the entries
    /// that are not negligible (`|J_fd| > 1e-3 · row max`) of the entry-wise relative error.
    fn compare(ja: &[f64], jf: &[f64], m: usize) -> (f64, f64) {
        let (mut row_err, mut entry_err) = (0.0f64, 0.0f64);
        for i in 0..m {
            let rmax = (0..m).map(|j| jf[j * m + i].abs()).fold(0.0, f64::max);
            for j in 0..m {
                let (a, f) = (ja[j * m + i], jf[j * m + i]);
                row_err = row_err.max((a - f).abs() / rmax);
                if f.abs() > 1e-3 * rmax {
                    entry_err = entry_err.max((a - f).abs() / f.abs());
                }
            }
        }
        (row_err, entry_err)
    }

    fn lubricants() -> Vec<(&'static str, Rheology)> {
        let a = 2.2e-8;
        [
            (
                "Barus",
                Viscosity::Barus { alpha: a },
                Density::Incompressible,
            ),
            (
                "Roelands",
                Viscosity::Roelands { alpha: a },
                Density::Incompressible,
            ),
            (
                "Barus+DH",
                Viscosity::Barus { alpha: a },
                Density::DowsonHigginson,
            ),
            (
                "Roelands+DH",
                Viscosity::Roelands { alpha: a },
                Density::DowsonHigginson,
            ),
        ]
        .into_iter()
        .map(|(s, v, d)| (s, Lubricant::new(0.04, v, d).unwrap().rheology()))
        .collect()
    }

    /// The analytic Jacobian against central differences of the full discrete operator, for
    /// every lubricant law, both wedge orders, both flow directions and with a squeeze term.
    #[test]
    fn analytic_jacobian_matches_finite_differences() {
        let n = 41;
        let mut worst = (0.0f64, 0.0f64);
        for (name, rheo) in lubricants() {
            for wedge in [WedgeOrder::First, WedgeOrder::Second] {
                for (s, u) in [(0.0, 1.0), (3.0, 1.0), (3.0, -1.0), (5.0, 0.0)] {
                    let c = coeffs(wedge, s, u);
                    let mut lv = state(n, &c, &rheo);
                    let mut nw = Newton::new(n);
                    nw.init_active_set(&lv);
                    nw.assemble(&lv, &c, &rheo);
                    let jf = fd_jacobian(&mut lv, &c, &rheo, &nw.cav.clone());
                    let (row, entry) = compare(nw.jacobian(), &jf, n - 1);
                    assert!(
                        row < 1e-5 && entry < 1e-5,
                        "{name} {wedge:?} s={s} u={u}: row {row:.2e} entry {entry:.2e}"
                    );
                    worst = (worst.0.max(row), worst.1.max(entry));
                }
            }
        }
        eprintln!(
            "worst Jacobian error: row-relative {:.2e}, entry-relative {:.2e}",
            worst.0, worst.1
        );
    }

    /// Rigid surfaces (no kernel coupling) and a cavitated tail: the identity rows and the
    /// banded rigid Jacobian also match.
    #[test]
    fn analytic_jacobian_rigid_and_cavitated() {
        let n = 33;
        let (_, rheo) = lubricants()[3];
        let mut c = coeffs(WedgeOrder::Second, 1.0, 1.0);
        c.elastic = false;
        let mut lv = state(n, &c, &rheo);
        let mut nw = Newton::new(n);
        nw.init_active_set(&lv);
        for i in n - 6..n - 1 {
            nw.cav[i] = true;
        }
        nw.assemble(&lv, &c, &rheo);
        let cav = nw.cav.clone();
        let jf = fd_jacobian(&mut lv, &c, &rheo, &cav);
        let (row, entry) = compare(nw.jacobian(), &jf, n - 1);
        assert!(
            row < 1e-5 && entry < 1e-5,
            "row {row:.2e} entry {entry:.2e}"
        );
    }
}

//! Newton–Raphson on the whole discrete line-contact problem with its dense analytic Jacobian:
//! the slow, obviously correct solver beside the multigrid.
//!
//! The classical alternative to multigrid (Houpert & Hamrock, *J. Tribol.* 108 (1986)
//! 411–420; the paper's Appendix): all equations of one grid are linearised together and the
//! dense linear system is solved directly.
//!
//! # Unknowns and equations
//! On a grid of `N` nodes the unknowns are `z = (P_1 … P_{N−2}, H₀)` and the equations those of
//! [`crate::problem`]: `F_i = L_i(P) − f_i = 0` at a pressurised node, `F_i = P_i = 0` at a held
//! (cavitated) node, and `F_{N−1} = Δ Σ P − g = 0`. The paper's extra unknown `ρ_m h_m` belongs
//! to the integrated Reynolds equation; here the differential form is discretised (the same
//! equations as the multigrid solver, so the two agree at equal N) and the outlet is a free
//! boundary found by the active set.
//!
//! # Jacobian
//! Row `i` is `∂F_i/∂P_j = loc_{i,j−i} − (1/π) Σ_o g_{i,o} K_{|i+o−j|}`, `∂F_i/∂H₀ = Σ_o g_{i,o}`
//! ([`crate::problem::linearise`]), assembled densely in O(N²) and factored by LU with partial
//! pivoting (`faer`, in place, no allocation after construction): `2N³/3` flops and `8(N−1)²`
//! bytes. It is checked against central differences of the whole discrete operator (every
//! lubricant law, both wedge orders, with squeeze).
//!
//! # Iteration
//! Active set: before each step a node is held where `P_i ≤ 0` and its equation does not ask
//! for pressure (`r_i ≥ 0`); after each step `P ← max(P, 0)`. The step is halved (up to five
//! times) while it increases `‖F‖∞`. Converged means the relative residual with the
//! complementarity violation and the relative load error are below the tolerance
//! ([`crate::problem::Level::measure`]), the multigrid's own test.

use crate::error::EhlError;
use crate::fluid::Fluid;
use crate::problem::linearise::Linearisation;
use crate::problem::{Coefficients, Level};
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::{MatMut, MatRef, Par};
use std::f64::consts::PI;

/// The dense bordered Jacobian `[J  ∂F/∂H₀; Δ 1ᵀ  0]` of one grid and its LU factors.
pub(crate) struct DenseJacobian {
    n: usize,
    m: usize,
    /// Column-major `m × m`, `m = n − 1`; overwritten by its LU factors.
    jac: Vec<f64>,
    kpi: Vec<f64>,
    kpi_dx: f64,
    /// `kext[t] = kpi[|t − (n + 1)|]`: the kernel by signed offset, so that a column of the
    /// elastic part is a contiguous product.
    kext: Vec<f64>,
    /// `g_{i,o}` by offset: `gt[o·n + i]` (zero on held rows).
    gt: Vec<f64>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    mem: MemBuffer,
    factored: bool,
}

impl DenseJacobian {
    /// Buffers for a grid of `n ≥ 3` nodes.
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
            kpi: vec![0.0; n + 2],
            kpi_dx: f64::NAN,
            kext: vec![0.0; 2 * n + 3],
            gt: vec![0.0; 5 * n],
            perm: vec![0; m],
            perm_inv: vec![0; m],
            mem: MemBuffer::new(req),
            factored: false,
        }
    }

    /// The assembled (or factored) matrix, column-major.
    #[cfg(test)]
    pub(crate) fn matrix(&self) -> &[f64] {
        &self.jac
    }

    /// Assembles the bordered Jacobian of `lin` on a grid of spacing `dx`: column `j − 1` is
    /// `P_j`, column `m − 1` is H₀; rows the same with the load row last.
    pub fn assemble(&mut self, lin: &Linearisation, dx: f64, elastic: bool) {
        let (n, m) = (self.n, self.m);
        let centre = n + 1;
        if self.kpi_dx != dx {
            for (k, v) in self.kpi.iter_mut().enumerate() {
                *v = crate::elastic::kernel(k as i64, dx) / PI;
            }
            for (t, v) in self.kext.iter_mut().enumerate() {
                *v = self.kpi[t.abs_diff(centre)];
            }
            self.kpi_dx = dx;
        }
        for o in 0..5 {
            for i in 0..n {
                self.gt[o * n + i] = if lin.held[i] { 0.0 } else { lin.g[i][o] };
            }
        }
        for j in 1..n - 1 {
            let col = &mut self.jac[(j - 1) * m..j * m];
            // The elastic part, −Σ_o g_{i,o} K_{i+o−2−j}/π, one offset at a time over the rows.
            if elastic {
                let start = centre - 1 - j;
                let k = &self.kext[start..start + n + 2];
                let g = |o: usize| &self.gt[o * n + 1..o * n + n - 1];
                let (g0, g1, g2, g3, g4) = (g(0), g(1), g(2), g(3), g(4));
                // Every operand a slice of the column's length, so that the loop has no bounds
                // checks and vectorises.
                let kk = |o: usize| &k[o..o + n - 2];
                let (k0, k1, k2, k3, k4) = (kk(0), kk(1), kk(2), kk(3), kk(4));
                let col = &mut col[..n - 2];
                for r in 0..n - 2 {
                    col[r] = -(g0[r] * k0[r]
                        + g1[r] * k1[r]
                        + g2[r] * k2[r]
                        + g3[r] * k3[r]
                        + g4[r] * k4[r]);
                }
            } else {
                col[..n - 2].fill(0.0);
            }
            // The local part, and the identity rows of the held nodes.
            for i in j.saturating_sub(2).max(1)..=(j + 2).min(n - 2) {
                if !lin.held[i] {
                    col[i - 1] += lin.loc[i][j + 2 - i];
                }
            }
            if lin.held[j] {
                col[j - 1] = 1.0;
            }
            col[m - 1] = dx;
            if lin.rough {
                // The asperity load through the film: Σ_i a_i ∂H_i/∂P_j.
                if elastic {
                    for (i, a) in lin.load_h.iter().enumerate() {
                        col[m - 1] -= a * self.kpi[i.abs_diff(j)];
                    }
                }
            }
        }
        let col = &mut self.jac[(m - 1) * m..m * m];
        for i in 1..n - 1 {
            col[i - 1] = if lin.held[i] {
                0.0
            } else {
                lin.h0_coefficient(i)
            };
        }
        col[m - 1] = if lin.rough {
            lin.load_h.iter().sum()
        } else {
            0.0
        };
        self.factored = false;
    }

    /// Factors the assembled matrix in place.
    pub fn factor(&mut self) {
        let m = self.m;
        let stack = MemStack::new(&mut self.mem);
        let a = MatMut::from_column_major_slice_mut(&mut self.jac, m, m);
        factor::lu_in_place(
            a,
            &mut self.perm,
            &mut self.perm_inv,
            Par::Seq,
            stack,
            Default::default(),
        );
        self.factored = true;
    }

    /// Solves with the factors for `z` (the right-hand side on entry, `m` long). Returns false
    /// if the solution is not finite (a singular matrix).
    pub fn solve(&mut self, z: &mut [f64]) -> bool {
        debug_assert!(self.factored);
        let m = self.m;
        let stack = MemStack::new(&mut self.mem);
        let lu = MatRef::from_column_major_slice(&self.jac, m, m);
        let perm = faer::perm::PermRef::new_checked(&self.perm, &self.perm_inv, m);
        let rhs = MatMut::from_column_major_slice_mut(z, m, 1);
        solve::solve_in_place(lu, lu, perm, rhs, Par::Seq, stack);
        z.iter().all(|v| v.is_finite())
    }
}

/// What a Newton solve did.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct NewtonReport {
    /// Newton steps taken.
    pub iterations: usize,
    /// Relative residual of the start.
    pub initial: f64,
    /// Relative residual after each step.
    pub history: Vec<f64>,
    /// Final relative residual and relative load error.
    pub residual: f64,
    /// Final relative load error.
    pub load_error: f64,
    /// Whether the tolerance was met.
    pub converged: bool,
}

/// The Newton–Raphson solver's work arrays for one grid of `n` nodes, allocated once.
pub(crate) struct Newton {
    lin: Linearisation,
    jac: DenseJacobian,
    f0: Vec<f64>,
    f1: Vec<f64>,
    z: Vec<f64>,
    p_save: Vec<f64>,
}

impl Newton {
    /// Buffers for a grid of `n ≥ 3` nodes (`8(n−1)²` bytes for the Jacobian).
    pub fn new(n: usize) -> Self {
        Self {
            lin: Linearisation::new(n),
            jac: DenseJacobian::new(n),
            f0: vec![0.0; n - 1],
            f1: vec![0.0; n - 1],
            z: vec![0.0; n - 1],
            p_save: vec![0.0; n],
        }
    }

    /// `F` of the current state of `lv` for the held set of `self.lin` into `out`.
    fn eval(lin: &Linearisation, lv: &Level, c: &Coefficients, out: &mut [f64]) {
        let n = lv.n;
        for i in 1..n - 1 {
            out[i - 1] = if lin.held[i] {
                lv.p[i]
            } else {
                -lv.residual_at(i, c)
            };
        }
        out[n - 2] = lv.load() - lv.load_target;
    }

    fn norm(v: &[f64]) -> f64 {
        v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
    }

    /// Up to `max_iter` damped, projected Newton steps on `lv` until the relative residual and
    /// load error are below `tol`; `lv` is left updated.
    pub fn solve(
        &mut self,
        lv: &mut Level,
        c: &Coefficients,
        fluid: &dyn Fluid,
        max_iter: usize,
        tol: f64,
    ) -> NewtonReport {
        let n = lv.n;
        let m = n - 1;
        lv.update(c, fluid);
        let mut report = NewtonReport::default();
        let (r, l) = lv.measure(c);
        (report.residual, report.load_error, report.initial) = (r, l, r);
        if r < tol && l.abs() < tol {
            report.converged = true;
            return report;
        }
        for it in 0..max_iter {
            self.lin.set_held(lv, c);
            Self::eval(&self.lin, lv, c, &mut self.f0);
            let norm0 = Self::norm(&self.f0);
            self.lin.compute(lv, c);
            self.jac.assemble(&self.lin, lv.dx, c.elastic);
            self.jac.factor();
            for i in 0..m {
                self.z[i] = -self.f0[i];
            }
            report.iterations = it + 1;
            if !self.jac.solve(&mut self.z) {
                break;
            }
            // Damped, projected update.
            self.p_save.copy_from_slice(&lv.p);
            let h0_save = lv.h0;
            let mut t = 1.0;
            for _ in 0..6 {
                for i in 1..n - 1 {
                    lv.p[i] = if self.lin.held[i] {
                        0.0
                    } else {
                        (self.p_save[i] + t * self.z[i - 1]).max(0.0)
                    };
                }
                lv.h0 = h0_save + t * self.z[m - 1];
                lv.update(c, fluid);
                Self::eval(&self.lin, lv, c, &mut self.f1);
                if Self::norm(&self.f1) <= norm0 {
                    break;
                }
                t *= 0.5;
            }
            let (r, l) = lv.measure(c);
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
        report
    }
}

/// Newton–Raphson on `lv` (which holds the start): fails with [`EhlError::NotConverged`] or
/// [`EhlError::Diverged`].
pub(crate) fn solve_level(
    newton: &mut Newton,
    lv: &mut Level,
    c: &Coefficients,
    fluid: &dyn Fluid,
    max_iter: usize,
    tolerance: f64,
) -> Result<NewtonReport, EhlError> {
    let rep = newton.solve(lv, c, fluid, max_iter, tolerance);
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
    use crate::lubricant::{Density, Lubricant, Rheology, Viscosity};
    use crate::problem::WedgeOrder;

    /// The central-difference Jacobian of the whole discrete operator (deflection by FFT, film,
    /// rheology): the oracle. Column-major `(n−1) × (n−1)`. The step is 1e-4 relative: the FFT
    /// deflection is exact to ~1e-13 relative only and the film is a small difference of O(1)
    /// terms, so smaller steps drown the difference in round-off.
    fn fd_jacobian(
        lv: &mut Level,
        c: &Coefficients,
        fluid: &dyn Fluid,
        lin: &Linearisation,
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
            lv.update(c, fluid);
            Newton::eval(lin, lv, c, &mut fp);
            set(lv, val - step);
            lv.update(c, fluid);
            Newton::eval(lin, lv, c, &mut fm);
            set(lv, val);
            for i in 0..m {
                jac[j * m + i] = (fp[i] - fm[i]) / (2.0 * step);
            }
        }
        lv.update(c, fluid);
        jac
    }

    /// A positive, EHL-like state: Hertzian pressure plus a small positive floor, H₀ such that
    /// min H = 0.05.
    fn state(n: usize, c: &Coefficients, fluid: &dyn Fluid) -> Level {
        let mut lv = Level::new(n, -3.0, 1.5);
        for i in 1..n - 1 {
            let x = lv.x[i];
            lv.p[i] = (1.0 - x * x).max(0.0).sqrt() + 0.02 * (-(x * x)).exp();
        }
        lv.h0 = 0.0;
        lv.update(c, fluid);
        lv.h0 = 0.05 - lv.min_film();
        lv.update(c, fluid);
        lv
    }

    fn coeffs(wedge: WedgeOrder, squeeze: f64, u: f64) -> Coefficients {
        Coefficients {
            lambda: 2.0,
            u,
            squeeze,
            curvature: 1.0,
            p_h: 4e8,
            film_scale: 1e-6,
            u_s: 0.0,
            wedge,
            elastic: true,
            asperity: None,
        }
    }

    /// Max over rows of `max_j |J_a − J_fd| / max_j |J_fd|`, and the max over the entries that
    /// are not negligible (`|J_fd| > 1e-3 · row max`) of the entry-wise relative error.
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

    /// The analytic Jacobian against central differences of the whole discrete operator, for
    /// every lubricant law, both wedge orders, both flow directions and with a squeeze term
    /// (tolerance 1e-5 relative, row-wise and entry-wise; measured 2.4e-8 row-wise and 6.5e-6
    /// entry-wise).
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
                    nw.lin
                        .held
                        .iter_mut()
                        .enumerate()
                        .for_each(|(i, h)| *h = i == 0 || i == n - 1);
                    nw.lin.compute(&lv, &c);
                    nw.jac.assemble(&nw.lin, lv.dx, c.elastic);
                    let jf = fd_jacobian(&mut lv, &c, &rheo, &nw.lin);
                    let (row, entry) = compare(nw.jac.matrix(), &jf, n - 1);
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

    /// Rigid surfaces (no kernel coupling) and a held tail: the identity rows and the banded
    /// rigid Jacobian also match.
    #[test]
    fn analytic_jacobian_rigid_and_held() {
        let n = 33;
        let (_, rheo) = lubricants()[3];
        let mut c = coeffs(WedgeOrder::Second, 1.0, 1.0);
        c.elastic = false;
        let mut lv = state(n, &c, &rheo);
        let mut nw = Newton::new(n);
        for i in 0..n {
            nw.lin.held[i] = i == 0 || i >= n - 6;
        }
        nw.lin.compute(&lv, &c);
        nw.jac.assemble(&nw.lin, lv.dx, c.elastic);
        let jf = fd_jacobian(&mut lv, &c, &rheo, &nw.lin);
        let (row, entry) = compare(nw.jac.matrix(), &jf, n - 1);
        assert!(
            row < 1e-5 && entry < 1e-5,
            "row {row:.2e} entry {entry:.2e}"
        );
    }

    /// [`Linearisation::apply`] (FFT) against the assembled dense Jacobian times a random
    /// vector (relative 1e-12).
    #[test]
    fn matrix_free_product_matches_the_dense_jacobian() {
        let n = 65;
        let (_, rheo) = lubricants()[1];
        let c = coeffs(WedgeOrder::Second, 2.0, -1.0);
        let mut lv = state(n, &c, &rheo);
        let mut nw = Newton::new(n);
        nw.lin.set_held(&lv, &c);
        for i in 50..56 {
            nw.lin.held[i] = true;
        }
        nw.lin.compute(&lv, &c);
        nw.jac.assemble(&nw.lin, lv.dx, c.elastic);
        let m = n - 1;
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let mut v = vec![0.0; n];
        for vi in v.iter_mut().take(n - 1).skip(1) {
            *vi = rnd();
        }
        let w = rnd();
        let mut out = vec![0.0; n];
        let load = nw.lin.apply(&mut lv, &c, &v, w, &mut out);
        let a = nw.jac.matrix();
        let mut worst = 0.0f64;
        let scale = out.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        for i in 0..m {
            let mut s = 0.0;
            for j in 0..m {
                let zj = if j < m - 1 { v[j + 1] } else { w };
                s += a[j * m + i] * zj;
            }
            let got = if i < m - 1 { out[i + 1] } else { load };
            worst = worst.max((s - got).abs() / scale);
        }
        assert!(worst < 1e-12, "{worst:e}");
    }

    /// Rough surfaces: the load row with the asperity load `Δ Σ' P_a(H)` (Greenwood–Tripp,
    /// σ = 0.1 µm: λ = 0.5 at the thinnest film of the state) against central differences
    /// (1e-5 relative, as the smooth case), elastic and rigid; and the matrix-free product
    /// against the dense rows, load row included (1e-12 relative).
    #[test]
    fn analytic_jacobian_with_asperity_load() {
        let n = 41;
        let (_, rheo) = lubricants()[3];
        let gt = crate::roughness::GreenwoodTripp::with_defaults(1e-7, 0.0, 2.2e11).unwrap();
        for elastic in [true, false] {
            let mut c = coeffs(WedgeOrder::Second, 1.0, 1.0);
            c.elastic = elastic;
            c.asperity = Some(gt);
            let mut lv = state(n, &c, &rheo);
            assert!(
                lv.asperity_load() > 1e-3 * lv.fluid_load(),
                "{}",
                lv.asperity_load()
            );
            let mut nw = Newton::new(n);
            nw.lin
                .held
                .iter_mut()
                .enumerate()
                .for_each(|(i, h)| *h = i == 0 || i == n - 1);
            nw.lin.compute(&lv, &c);
            nw.jac.assemble(&nw.lin, lv.dx, c.elastic);
            let jf = fd_jacobian(&mut lv, &c, &rheo, &nw.lin);
            let m = n - 1;
            let (row, entry) = compare(nw.jac.matrix(), &jf, m);
            assert!(
                row < 1e-5 && entry < 1e-5,
                "elastic {elastic}: row {row:.2e} entry {entry:.2e}"
            );
            // The load row's H₀ entry is the asperities' alone, and not small.
            let h0_entry = nw.jac.matrix()[(m - 1) * m + m - 1];
            assert!(h0_entry < 0.0, "{h0_entry}");
            let v: Vec<f64> = (0..n)
                .map(|i| {
                    if i == 0 || i == n - 1 {
                        0.0
                    } else {
                        (i as f64 * 0.7).sin()
                    }
                })
                .collect();
            let w = 0.3;
            let mut out = vec![0.0; n];
            let load = nw.lin.apply(&mut lv, &c, &v, w, &mut out);
            let a = nw.jac.matrix();
            let mut s = 0.0;
            for j in 0..m {
                let zj = if j < m - 1 { v[j + 1] } else { w };
                s += a[j * m + m - 1] * zj;
            }
            assert!((s - load).abs() < 1e-12 * s.abs().max(1.0), "{s} vs {load}");
        }
    }
}

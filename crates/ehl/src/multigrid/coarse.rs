//! Exact solution of the coarsest-grid problem by a projected Newton iteration.
//!
//! The coarsest grid (about 33 nodes) carries the load balance: its unknowns are
//! `z = (P_1 … P_{N−2}, H₀)` and its equations
//! `F_i = L_i(P) − f_i = 0` where the fluid is pressurised, `F_i = P_i` where it is cavitated,
//! and `F_{N−1} = Δ Σ P − g = 0`. This is [`crate::newton`] (analytic Jacobian, dense LU with
//! partial pivoting, active set, step halving) stopped when the step is below 1e-12 relative.
//! The same solver on a single-level hierarchy is `Method::Newton` and the multigrid fallback.
//!
//! Solving the coarsest problem exactly (rather than by relaxation) is what makes the FAS
//! cycle's H₀ correction, and so its convergence, independent of the regime (Venner &
//! Lubrecht 2000, §3.5 on the coarse-grid solver).

use super::level::Level;
use crate::lubricant::Rheology;
use crate::newton::{Newton, Stop, merit};
use crate::reynolds::Coefficients;

/// Work arrays of the coarse Newton solver (allocated once, for one grid size).
pub(crate) struct CoarseNewton {
    newton: Newton,
    p_entry: Vec<f64>,
}

impl CoarseNewton {
    pub fn new(n: usize) -> Self {
        Self {
            newton: Newton::new(n),
            p_entry: Vec::with_capacity(n),
        }
    }

    /// Runs up to `max_iter` Newton steps on `lv`, leaving it updated.
    ///
    /// If the iteration ends worse than it started (a larger relative residual or load error,
    /// or a non-finite state: a coarse grid too coarse for the film can make the discrete
    /// problem ill-posed), the entry state is restored, so the coarse-grid correction is zero
    /// rather than harmful.
    pub fn solve(&mut self, lv: &mut Level, c: &Coefficients, rheo: &Rheology, max_iter: usize) {
        self.p_entry.clear();
        self.p_entry.extend_from_slice(&lv.p);
        let h0_entry = lv.h0;
        let before = merit(lv, c);
        self.newton.solve(lv, c, rheo, max_iter, Stop::Step);
        let after = merit(lv, c);
        // `after` is never NaN (merit maps it to infinity).
        if after > before || !lv.h0.is_finite() {
            lv.p.copy_from_slice(&self.p_entry);
            lv.h0 = h0_entry;
            lv.update(c, rheo);
        }
    }

    /// The underlying Newton solver (for the single-level driver).
    pub(crate) fn newton_mut(&mut self) -> &mut Newton {
        &mut self.newton
    }
}

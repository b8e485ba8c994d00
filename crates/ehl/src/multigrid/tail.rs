//! The pressure tail beyond the contact, settled as a one-dimensional obstacle problem.
//!
//! Far from the contact the gap is many times the film (`H ≫ H_c`), the pressure is a tiny
//! fraction of the contact's, and the flow coefficient `ε = ρH³/(λη)` is large: a weak
//! squeeze or wedge flow there carries a pressure tail of order `10⁻⁷ p_H` over tens of
//! nodes, whose free boundary moves from one time level to the next. Newton steps move such a
//! boundary only a few nodes at a time (a held node asks for pressure only once its wet
//! neighbour has some), so that one level can take ten steps to settle a pressure nobody
//! reads. Here the tail is found at once.
//!
//! On the tail the coefficients are frozen at the current state (its pressure changes neither
//! the viscosity nor, through the kernel, the gap), so that each Reynolds equation is affine
//! in the tail's pressures:
//!
//! `r_j(P) = b_j − (ε_{j−½} P_{j−1} − (ε_{j−½} + ε_{j+½}) P_j + ε_{j+½} P_{j+1})/Δ²`,
//!
//! `b_j = r_j(P⁰) + (ε_{j−½} P⁰_{j−1} − (ε_{j−½} + ε_{j+½}) P⁰_j + ε_{j+½} P⁰_{j+1})/Δ²`,
//!
//! with `r_j` the residual of `crate::problem::Level::residual_at`, `ε_{j±½}` the means of
//! neighbouring nodes and `Δ` the spacing (Hertzian units). A tail is a run of nodes whose
//! pressure is below [`TINY`] of the grid's largest, between two nodes above it or the ends
//! of the domain (`P = 0`), whose pressures are held. On it the pressure solves the linear
//! complementarity problem `P ≥ 0`, `r(P) ≥ 0`, `P·r(P) = 0`, whose matrix `−∂r/∂P` is a
//! symmetric tridiagonal M-matrix. Its solution is wet next to each held end and dry between
//! (or wet throughout): the dry zone decouples the two wet zones, and each has one free
//! boundary, the largest zone whose Dirichlet problem (zero pressure beyond it) has a positive
//! solution, found by bisection with one Thomas solve per trial: `O(m log m)` for `m` nodes
//! ([`solve_lcp`]). A tail of another shape (a wet island inside the dry zone) is left to the
//! walk and the Newton steps.
//!
//! A tail is settled only where one of its dry nodes asks for pressure (`r_j < 0`), before a
//! Newton step, which then corrects the frozen coefficients.
//!
//! References: C. W. Cryer, "The solution of a quadratic programming problem using
//! systematic overrelaxation", *SIAM J. Control* 9 (1971) 385–392 (the M-matrix obstacle
//! problem and its projected Gauss–Seidel solution, the oracle of the tests); the single free
//! boundary of a tridiagonal complementarity problem is also what M. J. Brennan &
//! E. S. Schwartz, "The valuation of American put options", *J. Finance* 32 (1977) 449–462,
//! solve by a projected sweep.

use crate::problem::{Coefficients, Level};

/// The pressure below which a node belongs to a tail, relative to the largest pressure of the
/// grid: `α p` there is a fraction `α p_max · 10⁻⁴` (under 1 % in the cam's regime), so that
/// the frozen coefficients hold.
pub(super) const TINY: f64 = 1e-4;

/// Work arrays of [`settle`], allocated once per hierarchy.
#[derive(Debug, Clone)]
pub(super) struct TailWork {
    /// Couplings to the left and right neighbours, `ε_{j∓½}/Δ²`.
    left: Vec<f64>,
    right: Vec<f64>,
    /// Affine right-hand sides `b_j`.
    b: Vec<f64>,
    /// The solution.
    p: Vec<f64>,
    lcp: LcpWork,
}

impl TailWork {
    pub(super) fn new(n: usize) -> Self {
        Self {
            left: vec![0.0; n],
            right: vec![0.0; n],
            b: vec![0.0; n],
            p: vec![0.0; n],
            lcp: LcpWork::new(n),
        }
    }
}

/// Settles every tail of `lv` in which a dry node asks for pressure (`r < 0`); returns
/// whether it changed the pressure. The fields of `lv` are not updated.
pub(super) fn settle(lv: &mut Level, c: &Coefficients, w: &mut TailWork) -> bool {
    let n = lv.n;
    let p_max = lv.p.iter().fold(0.0f64, |a, &b| a.max(b));
    if p_max.is_nan() || p_max <= 0.0 {
        return false;
    }
    let tiny = TINY * p_max;
    let mut changed = false;
    let mut i = 1;
    while i < n - 1 {
        if lv.p[i] >= tiny {
            i += 1;
            continue;
        }
        let start = i;
        while i < n - 1 && lv.p[i] < tiny {
            i += 1;
        }
        if (start..i).any(|j| lv.p[j] <= 0.0 && lv.residual_at(j, c) < 0.0) {
            changed |= settle_run(lv, c, start, i, w);
        }
    }
    changed
}

/// The tail on nodes `start..end` of `lv`, with the pressures of `start − 1` and `end` held;
/// returns whether it was solved (and the pressure set).
fn settle_run(
    lv: &mut Level,
    c: &Coefficients,
    start: usize,
    end: usize,
    w: &mut TailWork,
) -> bool {
    let m = end - start;
    let dx2 = lv.dx * lv.dx;
    for k in 0..m {
        let j = start + k;
        let e_l = lv.face_eps[j - 1] / dx2;
        let e_r = lv.face_eps[j] / dx2;
        w.left[k] = e_l;
        w.right[k] = e_r;
        w.b[k] =
            lv.residual_at(j, c) + e_l * lv.p[j - 1] + e_r * lv.p[j + 1] - (e_l + e_r) * lv.p[j];
        w.p[k] = lv.p[j];
    }
    let ends = (lv.p[start - 1], lv.p[end]);
    let tail = Tail {
        left: &w.left[..m],
        right: &w.right[..m],
        b: &w.b[..m],
        ends,
    };
    if solve_lcp(&tail, &mut w.p[..m], &mut w.lcp).is_none() {
        return false;
    }
    for k in 0..m {
        lv.p[start + k] = w.p[k].max(0.0);
    }
    true
}

/// A tail's linear complementarity problem: find `P ≥ 0` with `r(P) ≥ 0` and `P·r(P) = 0`,
/// `r_k(P) = b_k − (l_k P_{k−1} − (l_k + r_k) P_k + r_k P_{k+1})` (`l`, `r` the couplings,
/// positive), `P_{−1}` and `P_m` the held `ends`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Tail<'a> {
    pub left: &'a [f64],
    pub right: &'a [f64],
    pub b: &'a [f64],
    pub ends: (f64, f64),
}

impl Tail<'_> {
    /// `r_k(P)`.
    pub fn residual(&self, p: &[f64], k: usize) -> f64 {
        let m = p.len();
        let p_l = if k == 0 { self.ends.0 } else { p[k - 1] };
        let p_r = if k + 1 < m { p[k + 1] } else { self.ends.1 };
        self.b[k] - self.left[k] * p_l - self.right[k] * p_r + (self.left[k] + self.right[k]) * p[k]
    }
}

/// Work arrays of [`solve_lcp`].
#[derive(Debug, Clone)]
pub(super) struct LcpWork {
    /// Thomas elimination: the modified super-diagonal and right-hand side.
    c: Vec<f64>,
    d: Vec<f64>,
}

impl LcpWork {
    pub(super) fn new(n: usize) -> Self {
        Self {
            c: vec![0.0; n],
            d: vec![0.0; n],
        }
    }
}

/// Solves `t` exactly when its solution is wet next to each held end and dry between (or wet
/// throughout): `p` is overwritten by the solution and the number of Thomas solves returned;
/// `None` where the solution has another shape (a wet island inside the dry zone) or a row is
/// singular, with `p` unspecified.
///
/// Wet throughout is tried first. Otherwise the dry zone decouples the two wet zones, and each
/// is a problem with one free boundary: the wet zone next to the left end is the largest
/// `a` whose Dirichlet problem on `0..a` (`P_a = 0`) has a positive solution, found by
/// bisection on `a` (`O(m log m)`), and likewise from the right end. The result is checked
/// for complementarity.
pub(super) fn solve_lcp(t: &Tail<'_>, p: &mut [f64], w: &mut LcpWork) -> Option<usize> {
    let m = p.len();
    if m == 0 {
        return Some(0);
    }
    let mut solves = 1;
    if dirichlet(t, 0, m, t.ends.0, t.ends.1, p, w)? && complementary(t, p) {
        return Some(solves);
    }
    // The largest wet zone next to the left end (`P_{−1}` held, `P_a = 0`).
    let (mut lo, mut hi) = (0usize, m);
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        solves += 1;
        if dirichlet(t, 0, mid, t.ends.0, 0.0, p, w)? {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let a = lo;
    // The largest wet zone next to the right end.
    let (mut lo, mut hi) = (0usize, m);
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        solves += 1;
        if dirichlet(t, m - mid, m, 0.0, t.ends.1, p, w)? {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let c = lo;
    if a + c >= m {
        return None;
    }
    solves += 2;
    dirichlet(t, 0, a, t.ends.0, 0.0, p, w)?;
    dirichlet(t, m - c, m, 0.0, t.ends.1, p, w)?;
    p[a..m - c].fill(0.0);
    complementary(t, p).then_some(solves)
}

/// The Dirichlet problem of `t`'s rows `lo..hi` with `P_{lo−1} = p_l` and `P_hi = p_r`, into
/// `p[lo..hi]`: whether its solution is positive (`None`: a singular row).
fn dirichlet(
    t: &Tail<'_>,
    lo: usize,
    hi: usize,
    p_l: f64,
    p_r: f64,
    p: &mut [f64],
    w: &mut LcpWork,
) -> Option<bool> {
    if lo == hi {
        return Some(true);
    }
    for k in lo..hi {
        let a = -(t.left[k] + t.right[k]);
        let mut rhs = t.b[k];
        let (sub, cp, dp) = if k == lo {
            rhs -= t.left[k] * p_l;
            (0.0, 0.0, 0.0)
        } else {
            (t.left[k], w.c[k - 1], w.d[k - 1])
        };
        let up = if k + 1 == hi {
            rhs -= t.right[k] * p_r;
            0.0
        } else {
            t.right[k]
        };
        let den = a - sub * cp;
        if !(den.is_finite() && den != 0.0) {
            return None;
        }
        w.c[k] = up / den;
        w.d[k] = (rhs - sub * dp) / den;
    }
    p[hi - 1] = w.d[hi - 1];
    for k in (lo..hi - 1).rev() {
        p[k] = w.d[k] - w.c[k] * p[k + 1];
    }
    Some(p[lo..hi].iter().all(|&v| v > 0.0 && v.is_finite()))
}

/// Whether `p` solves `t`: non-negative, and every dry node's residual non-negative (the wet
/// rows are solved exactly).
fn complementary(t: &Tail<'_>, p: &[f64]) -> bool {
    p.iter()
        .enumerate()
        .all(|(k, &v)| v > 0.0 || (v == 0.0 && t.residual(p, k) >= 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Projected Gauss–Seidel (Cryer 1971), swept to a fixed point: slow and obviously right
    /// for an M-matrix.
    fn projected_gauss_seidel(t: &Tail<'_>, p: &mut [f64]) {
        for _ in 0..2_000_000 {
            let mut change = 0.0f64;
            for k in 0..p.len() {
                let d = t.left[k] + t.right[k];
                // r_k(P) = 0 for P_k: P_k = P_k − r_k/d.
                let new = (p[k] - t.residual(p, k) / d).max(0.0);
                change = change.max((new - p[k]).abs());
                p[k] = new;
            }
            if change < 1e-15 {
                return;
            }
        }
        panic!("projected Gauss–Seidel did not converge");
    }

    /// A tail like the ones of a transient level: couplings growing outwards (the gap), a
    /// squeeze term that asks for pressure near the held inner node and not beyond, and a
    /// dry start.
    fn case(m: usize, ask: usize, tilt: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let left: Vec<f64> = (0..m).map(|k| 1.0 + 0.05 * k as f64).collect();
        let right: Vec<f64> = (0..m).map(|k| 1.0 + 0.05 * (k + 1) as f64).collect();
        let b: Vec<f64> = (0..m)
            .map(|k| {
                if k < ask {
                    -1e-3
                } else {
                    1e-3 * (1.0 + tilt * k as f64)
                }
            })
            .collect();
        (left, right, b)
    }

    #[test]
    fn active_sets_match_projected_gauss_seidel() {
        // Tolerance 1e-12 of the pressure scale: both are exact up to rounding.
        for &(m, ask, tilt, ends) in &[
            (40usize, 5usize, 0.0, (0.3, 0.0)),
            (60, 0, 0.1, (0.05, 0.0)),
            (25, 10, -0.02, (0.0, 0.02)),
            (80, 30, 0.05, (0.01, 0.01)),
        ] {
            let (left, right, b) = case(m, ask, tilt);
            let t = Tail {
                left: &left,
                right: &right,
                b: &b,
                ends,
            };
            let mut fast = vec![0.0; m];
            let mut w = LcpWork::new(m);
            let solves = solve_lcp(&t, &mut fast, &mut w).expect("a tail of this shape");
            let mut slow = vec![0.0; m];
            projected_gauss_seidel(&t, &mut slow);
            let scale = slow.iter().fold(0.0f64, |a, &b| a.max(b)).max(1e-300);
            let err = fast
                .iter()
                .zip(&slow)
                .map(|(a, b)| (a.max(0.0) - b).abs())
                .fold(0.0, f64::max);
            assert!(
                err <= 1e-12 * scale.max(1.0),
                "m = {m}: error {err:e} (scale {scale:e})"
            );
            // The solution is complementary.
            for k in 0..m {
                let r = t.residual(&fast, k);
                assert!(
                    fast[k] >= -1e-15 && r >= -1e-12,
                    "k = {k}: P {} r {r}",
                    fast[k]
                );
                assert!(
                    fast[k].max(0.0) * r.abs() <= 1e-14,
                    "k = {k}: P {} r {r}",
                    fast[k]
                );
            }
            // The free boundaries by bisection: O(log m) Thomas solves, not one per node.
            let bound = 3 + 2 * (usize::BITS - m.leading_zeros()) as usize;
            assert!(solves <= bound, "m = {m}: {solves} solves (bound {bound})");
        }
    }

    #[test]
    fn a_tail_that_asks_for_nothing_stays_dry() {
        let (left, right, b) = case(20, 0, 0.0);
        let t = Tail {
            left: &left,
            right: &right,
            b: &b,
            ends: (0.0, 0.0),
        };
        let mut p = vec![0.0; 20];
        let solves = solve_lcp(&t, &mut p, &mut LcpWork::new(20)).expect("dry throughout");
        assert!(solves > 1, "not wet throughout");
        assert!(p.iter().all(|&v| v == 0.0), "{p:?}");
    }
}

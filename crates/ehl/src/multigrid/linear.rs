//! The multigrid solution of the linearised equations of one Newton step.
//!
//! On the finest grid of the current solve the Newton correction `z = (δP, δH₀)` solves
//! `A z = r`: the Jacobian rows of the pressurised nodes, the identity at held nodes and the
//! load row `Δ Σ δP` ([`crate::problem::linearise`]). It is solved by FGMRES (Saad, *Iterative
//! Methods for Sparse Linear Systems*, 2nd ed., 2003, §9.4) preconditioned by one multigrid
//! V- or W-cycle per iteration:
//!
//! 1. ν₁ sweeps of the banded relaxation ([`super::smoother`]) of `A_k z = b`;
//! 2. the residual, restricted by full weighting to the coarser grid (held coarse rows zero),
//!    and the load residual, a scalar, passed on as it is;
//! 3. γ cycles on the coarser grid from zero; on the coarsest grid the bordered system is
//!    solved by dense LU ([`crate::newton::DenseJacobian`]), which is where the film
//!    constant is found. The factors are those of the step's linearisation or of an earlier
//!    step's (on this grid or a coarser one of the FMG, or at an earlier time level), while
//!    they keep the FGMRES solves short ([`DenseKey`], [`STALE_ITERATIONS`]): the cycle is a
//!    preconditioner, which need not be exact. The
//!    coarsest grid of a solve is the first that resolves the Hertz zone
//!    (`super::COARSEST_SPACING`): a correction from a grid on which the contact is a node
//!    or two does not reduce the fine error, and the cycles would only converge slowly;
//! 4. the correction interpolated linearly to the pressurised fine nodes, `δH₀` added as it is;
//! 5. ν₂ sweeps.
//!
//! The coarse-grid operators are the linearisations of the coarse discrete problems at the
//! fine state sampled at the coarse nodes (pressure and film injected), with the coarse
//! grid's own kernel; a coarse node is held where its fine node is. Residuals are measured in
//! the norm of the Newton merit (`docs/formulation.md` §9): the Reynolds rows together
//! relative to the size of their terms, the load row relative to the load. Nothing here
//! allocates after construction.

use super::smoother::Smoother;
use super::transfer;
use crate::newton::DenseJacobian;
use crate::problem::linearise::Linearisation;
use crate::problem::{Coefficients, Level};

/// The linear work of one level.
pub(crate) struct LinearLevel {
    /// Linearisation at the level's state.
    pub lin: Linearisation,
    /// Banded relaxation (unused on the coarsest level).
    pub smoother: Smoother,
    /// Dense bordered Jacobian (the coarsest level only).
    pub dense: Option<DenseJacobian>,
    /// What `dense` was last factored for (`None`: no usable factors).
    pub dense_key: Option<DenseKey>,
    /// `(Δ/Δ_ref)²` of the smoother's switch.
    pub switch_scale: f64,
    v: Vec<f64>,
    w: f64,
    b: Vec<f64>,
    b_load: f64,
    res: Vec<f64>,
    res_load: f64,
    out: Vec<f64>,
    y: Vec<f64>,
    d: Vec<f64>,
    z: Vec<f64>,
    /// Row weights of the norm in which a sweep's step length is chosen.
    wt: Vec<f64>,
    wt_load: f64,
}

impl LinearLevel {
    pub fn new(n: usize, dx: f64, coarsest: bool, switch_scale: f64) -> Self {
        Self {
            lin: Linearisation::new(n),
            smoother: Smoother::new(n, dx),
            dense: coarsest.then(|| DenseJacobian::new(n)),
            dense_key: None,
            switch_scale,
            v: vec![0.0; n],
            w: 0.0,
            b: vec![0.0; n],
            b_load: 0.0,
            res: vec![0.0; n],
            res_load: 0.0,
            out: vec![0.0; n],
            y: vec![0.0; n],
            d: vec![0.0; n],
            wt: vec![1.0; n],
            wt_load: 1.0,
            z: vec![0.0; if coarsest { n - 1 } else { 0 }],
        }
    }
}

/// Cycle parameters of the linear multigrid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct CycleParams {
    pub pre: usize,
    pub post: usize,
    pub gamma: usize,
    pub omega_gs: f64,
    pub omega_ja: f64,
    pub switch: f64,
}

/// Prepares the linear operators of levels `0 ..= k` for a Newton step on level `k`, whose
/// state (fields and held set in `lins[k].lin`) is current: the coarse states are sampled from
/// the finer ones, linearised and factored. `levels[0]`, the coarsest grid of the solve, has
/// a dense Jacobian; where it is not the grid of the step (`k > 0`) its factors are kept if
/// they were made for the same spacing and direction ([`DenseKey`]) and not found stale.
/// Returns whether they were kept.
pub(crate) fn prepare(
    levels: &mut [Level],
    lins: &mut [LinearLevel],
    k: usize,
    c: &Coefficients,
    fluid: &dyn crate::fluid::Fluid,
    cp: &CycleParams,
) -> bool {
    let mut kept = false;
    let finest = k + 1 == levels.len();
    lins[k].lin.compute(&levels[k], c);
    for j in (0..=k).rev() {
        if j < k {
            let (lo, hi) = levels.split_at_mut(j + 1);
            let (coarse, fine) = (&mut lo[j], &hi[0]);
            transfer::inject(&fine.p, &mut coarse.p);
            transfer::inject(&fine.h, &mut coarse.h);
            coarse.h0 = fine.h0;
            coarse.update_fluid(c, fluid);
            let (llo, lhi) = lins.split_at_mut(j + 1);
            let (cl, fl) = (&mut llo[j], &lhi[0]);
            let nc = coarse.n;
            for i in 0..nc {
                cl.lin.held[i] = i == 0 || i == nc - 1 || fl.lin.held[2 * i];
            }
            cl.lin.compute(coarse, c);
        }
        let lv = &levels[j];
        let ll = &mut lins[j];
        if j == 0 {
            let key = DenseKey::of(lv.dx, finest, c);
            if k > 0 && ll.dense_key.is_some_and(|f| f.serves(&key)) {
                kept = true;
            } else {
                factor_coarsest(lv, ll, c, finest);
            }
        } else {
            ll.smoother
                .prepare(lv, &ll.lin, c.elastic, cp.switch, ll.switch_scale);
            // Rows with no coefficient are held in the operator too.
            for (h, s) in ll.lin.held.iter_mut().zip(ll.smoother.held()) {
                *h |= *s;
            }
        }
    }
    kept
}

/// Assembles and factors the dense Jacobian of the coarsest grid `lv` at its linearisation,
/// for a Newton step on the finest grid of the hierarchy or not (`finest`).
pub(crate) fn factor_coarsest(lv: &Level, ll: &mut LinearLevel, c: &Coefficients, finest: bool) {
    let dense = ll
        .dense
        .as_mut()
        .expect("the coarsest grid of a solve has a dense Jacobian");
    dense.assemble(&ll.lin, lv.dx, c.elastic);
    dense.factor();
    ll.dense_key = Some(DenseKey::of(lv.dx, finest, c));
}

/// The largest relative change of the grid spacing (and so of the elastic kernel) since the
/// coarsest grid's factorisation at which its factors are still used.
const DENSE_SPACING_CHANGE: f64 = 0.02;

/// The FGMRES iterations of a linear solve above which the coarsest grid's factors are taken
/// as stale and are renewed at the next Newton step. With fresh factors a step takes one or
/// two iterations.
pub(crate) const STALE_ITERATIONS: usize = 3;

/// What the coarsest grid's factors were made for: its spacing, whether the step was on the
/// finest grid of the hierarchy (the coarser grids of an FMG start share factors, the finest
/// grid gets its own), the direction of entrainment (the upwind side of the wedge) and
/// whether the surfaces deflect.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct DenseKey {
    dx: f64,
    finest: bool,
    upwind: f64,
    elastic: bool,
}

impl DenseKey {
    fn of(dx: f64, finest: bool, c: &Coefficients) -> Self {
        Self {
            dx,
            finest,
            upwind: c.u.signum(),
            elastic: c.elastic,
        }
    }

    /// Whether factors made for `self` serve `other`.
    fn serves(&self, other: &Self) -> bool {
        (self.dx - other.dx).abs() <= DENSE_SPACING_CHANGE * other.dx
            && self.finest == other.finest
            && self.upwind == other.upwind
            && self.elastic == other.elastic
    }
}

/// Prepares only the banded relaxation of one level at its own state (held set already in
/// `ll.lin`), for a nonlinear relaxation sweep.
pub(crate) fn prepare_smoother(
    lv: &Level,
    ll: &mut LinearLevel,
    c: &Coefficients,
    cp: &CycleParams,
) {
    ll.lin.compute(lv, c);
    ll.smoother
        .prepare(lv, &ll.lin, c.elastic, cp.switch, ll.switch_scale);
    for (h, s) in ll.lin.held.iter_mut().zip(ll.smoother.held()) {
        *h |= *s;
    }
}

/// `res = b − A(v, w)` on level `k` (and the load residual).
fn residual(lv: &mut Level, ll: &mut LinearLevel, c: &Coefficients) {
    let load = ll.lin.apply(lv, c, &ll.v, ll.w, &mut ll.out);
    let n = lv.n;
    ll.res[0] = 0.0;
    ll.res[n - 1] = 0.0;
    for i in 1..n - 1 {
        ll.res[i] = ll.b[i] - ll.out[i];
    }
    ll.res_load = ll.b_load - load;
}

/// [`residual`] at `v = 0, w = 0`: the right-hand side (held rows and the ends included, where
/// the product vanishes too).
fn residual_at_zero(n: usize, ll: &mut LinearLevel) {
    ll.res[..n].copy_from_slice(&ll.b[..n]);
    ll.res[0] = 0.0;
    ll.res[n - 1] = 0.0;
    ll.res_load = ll.b_load;
}

/// The factor by which one sweep may multiply the weighted residual before its step is
/// shortened (a smoother need not lower the residual, but a large growth is a breakdown).
const SWEEP_GROWTH: f64 = 4.0;

/// One relaxation sweep: `d = T y` from the banded solve of the current residual, `q = A d`,
/// and `v ← v + α d`, `res ← res − α q`. The residual is kept up to date (one matrix–vector
/// product per sweep). `α = 1` unless the sweep would multiply the weighted residual by more
/// than [`SWEEP_GROWTH`], where `α` minimises it: where the banded model is poor (near the inlet edge of a contact at small
/// time steps it can amplify an error by many orders of magnitude) the step is shortened
/// instead of spoiling the cycle.
fn smooth(lv: &mut Level, ll: &mut LinearLevel, c: &Coefficients, cp: &CycleParams) {
    let n = lv.n;
    ll.d.fill(0.0);
    ll.smoother
        .sweep(&ll.res, &mut ll.y, &mut ll.d, cp.omega_gs, cp.omega_ja);
    let q_load = ll.lin.apply(lv, c, &ll.d, 0.0, &mut ll.out);
    // The three sums in one pass (three independent chains), each in the order of the nodes.
    let (mut rq, mut qq, mut rr) = (0.0, 0.0, 0.0);
    let rows = ll.wt[1..n - 1]
        .iter()
        .zip(&ll.res[1..n - 1])
        .zip(&ll.out[1..n - 1]);
    for ((wt, res), out) in rows {
        let w2 = wt * wt;
        rq += w2 * res * out;
        qq += w2 * out * out;
        let w = wt * res;
        rr += w * w;
    }
    let wl2 = ll.wt_load * ll.wt_load;
    rq += wl2 * ll.res_load * q_load;
    qq += wl2 * q_load * q_load;
    // The plain sweep (α = 1) unless it would multiply the residual by more than
    // `SWEEP_GROWTH`, the minimising α then.
    rr += wl2 * ll.res_load * ll.res_load;
    let after = rr - 2.0 * rq + qq;
    let alpha = if !(qq > 0.0 && (rq / qq).is_finite()) {
        0.0
    } else if after <= SWEEP_GROWTH * SWEEP_GROWTH * rr {
        1.0
    } else {
        rq / qq
    };
    if alpha == 0.0 {
        return;
    }
    for i in 1..n - 1 {
        ll.v[i] += alpha * ll.d[i];
        ll.res[i] -= alpha * ll.out[i];
    }
    ll.res_load -= alpha * q_load;
}

/// One cycle on level `k` improving `(v, w)` for `A_k (v, w) = (b, b_load)`.
fn cycle(
    levels: &mut [Level],
    lins: &mut [LinearLevel],
    k: usize,
    c: &Coefficients,
    cp: &CycleParams,
) {
    if k == 0 {
        let ll = &mut lins[k];
        let n = levels[k].n;
        let m = n - 1;
        ll.z[..m - 1].copy_from_slice(&ll.b[1..n - 1]);
        ll.z[m - 1] = ll.b_load;
        let dense = ll.dense.as_mut().expect("coarsest level");
        if dense.solve(&mut ll.z) {
            ll.v[1..n - 1].copy_from_slice(&ll.z[..m - 1]);
            ll.w = ll.z[m - 1];
        }
        ll.v[0] = 0.0;
        ll.v[n - 1] = 0.0;
        return;
    }
    // Every cycle starts from `v = 0, w = 0` (the preconditioner's and the coarse grids'
    // corrections), where the residual is the right-hand side itself.
    debug_assert!(lins[k].w == 0.0 && lins[k].v.iter().all(|v| *v == 0.0));
    residual_at_zero(levels[k].n, &mut lins[k]);
    for _ in 0..cp.pre {
        smooth(&mut levels[k], &mut lins[k], c, cp);
    }
    let r_load = lins[k].res_load;
    {
        let (llo, lhi) = lins.split_at_mut(k);
        let (cl, fl) = (&mut llo[k - 1], &lhi[0]);
        transfer::full_weighting(&fl.res, &mut cl.b);
        for (b, h) in cl.b.iter_mut().zip(&cl.lin.held) {
            if *h {
                *b = 0.0;
            }
        }
        cl.b_load = r_load;
        cl.v.fill(0.0);
        cl.w = 0.0;
    }
    for _ in 0..cp.gamma {
        cycle(levels, lins, k - 1, c, cp);
        if k == 1 {
            break;
        }
    }
    {
        let (llo, lhi) = lins.split_at_mut(k);
        let (cl, fl) = (&llo[k - 1], &mut lhi[0]);
        transfer::add_linear_where_active(&cl.v, &fl.lin.held, &mut fl.v);
        fl.w += cl.w;
    }
    residual(&mut levels[k], &mut lins[k], c);
    for _ in 0..cp.post {
        smooth(&mut levels[k], &mut lins[k], c, cp);
    }
}

/// Work arrays of FGMRES on the finest level (vectors of `n + 1`: the nodes, then `δH₀`).
pub(crate) struct Krylov {
    basis: Vec<Vec<f64>>,
    pre: Vec<Vec<f64>>,
    h: Vec<Vec<f64>>,
    cs: Vec<f64>,
    sn: Vec<f64>,
    g: Vec<f64>,
    av: Vec<f64>,
}

impl Krylov {
    /// Buffers for `restart` iterations on a grid of `n` nodes.
    pub fn new(n: usize, restart: usize) -> Self {
        Self {
            basis: vec![vec![0.0; n + 1]; restart + 1],
            pre: vec![vec![0.0; n + 1]; restart],
            h: vec![vec![0.0; restart]; restart + 1],
            cs: vec![0.0; restart],
            sn: vec![0.0; restart],
            g: vec![0.0; restart + 1],
            av: vec![0.0; n + 1],
        }
    }

    /// The largest number of iterations.
    pub fn restart(&self) -> usize {
        self.pre.len()
    }
}

/// What a linear solve did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct LinearReport {
    /// FGMRES iterations (one multigrid cycle each).
    pub iterations: usize,
    /// Final residual over the initial one, in the weighted norm.
    pub reduction: f64,
}

/// The weighted inner product: row `i < n` by `wr[i]`, the load row (index n) by `wl`.
#[inline]
fn dot(a: &[f64], b: &[f64], wr: &[f64], wl: f64) -> f64 {
    let n = a.len() - 1;
    let mut s = 0.0;
    for i in 0..n {
        let w = wr[i];
        s += a[i] * b[i] * w * w;
    }
    s + a[n] * b[n] * wl * wl
}

/// Solves `A_k z = rhs` to a relative residual `tol` (weighted norm: row `i` by `wr[i]`, the
/// load row by `wl`) with at most `krylov.restart()` FGMRES iterations, each preconditioned by
/// one multigrid cycle. `rhs` and `z` are `n + 1` long (`δP` at the nodes, then `δH₀`).
#[allow(clippy::too_many_arguments)]
pub(crate) fn solve(
    levels: &mut [Level],
    lins: &mut [LinearLevel],
    krylov: &mut Krylov,
    k: usize,
    c: &Coefficients,
    cp: &CycleParams,
    rhs: &[f64],
    z: &mut [f64],
    (wr, wl): (&[f64], f64),
    tol: f64,
) -> LinearReport {
    let n = levels[k].n;
    z.fill(0.0);
    let beta = dot(rhs, rhs, wr, wl).sqrt();
    if beta == 0.0 || !beta.is_finite() {
        return LinearReport {
            iterations: 0,
            reduction: 0.0,
        };
    }
    let kmax = krylov.restart();
    let len = n + 1;
    // The sweeps' norm: the solve's weights on this grid, injected on the coarser ones.
    lins[k].wt.copy_from_slice(&wr[..n]);
    lins[k].wt_load = wl;
    for j in (0..k).rev() {
        let (lo, hi) = lins.split_at_mut(j + 1);
        transfer::inject(&hi[0].wt, &mut lo[j].wt);
        lo[j].wt_load = wl;
    }
    for (b, r) in krylov.basis[0][..len].iter_mut().zip(rhs) {
        *b = r / beta;
    }
    krylov.g.fill(0.0);
    krylov.g[0] = beta;
    let mut iters = 0;
    let mut resid = beta;
    for j in 0..kmax {
        // Preconditioning: one cycle from zero with the basis vector as right-hand side.
        {
            let ll = &mut lins[k];
            ll.b.copy_from_slice(&krylov.basis[j][..n]);
            ll.b_load = krylov.basis[j][n];
            ll.v.fill(0.0);
            ll.w = 0.0;
        }
        cycle(levels, lins, k, c, cp);
        {
            let ll = &mut lins[k];
            krylov.pre[j][..n].copy_from_slice(&ll.v);
            krylov.pre[j][n] = ll.w;
            if k > 0 {
                // `A v = b − res`: a cycle keeps its residual up to date (each sweep subtracts
                // the product it applied), so the product needs no evaluation of its own.
                for ((a, b), r) in krylov.av[..n].iter_mut().zip(&ll.b).zip(&ll.res) {
                    *a = b - r;
                }
                krylov.av[0] = 0.0;
                krylov.av[n - 1] = 0.0;
                krylov.av[n] = ll.b_load - ll.res_load;
                // The crate's unit tests evaluate the product the residual stands for. The
                // residual is updated sweep by sweep, so the two differ by rounding that grows
                // where large terms cancel (within 1e-6 of the largest entry on the textbook
                // contact of `multigrid::tests`; an error in the update would be of order one).
                #[cfg(test)]
                {
                    let load = ll.lin.apply(&mut levels[k], c, &ll.v, ll.w, &mut ll.out);
                    let scale = ll
                        .out
                        .iter()
                        .chain(&ll.b)
                        .fold(0.0f64, |m, v| m.max(v.abs()));
                    for (i, (a, o)) in krylov.av[..n].iter().zip(&ll.out).enumerate() {
                        assert!(
                            (a - o).abs() <= 1e-6 * scale,
                            "A v from the residual at node {i}: {a} against {o} (scale {scale})"
                        );
                    }
                    let lscale = load.abs().max(ll.b_load.abs());
                    assert!((krylov.av[n] - load).abs() <= 1e-6 * lscale);
                }
            } else {
                let load = ll.lin.apply(&mut levels[k], c, &ll.v, ll.w, &mut ll.out);
                krylov.av[..n].copy_from_slice(&ll.out);
                krylov.av[n] = load;
            }
        }
        // Modified Gram–Schmidt.
        let av = &mut krylov.av[..len];
        for i in 0..=j {
            let hij = dot(av, &krylov.basis[i][..len], wr, wl);
            krylov.h[i][j] = hij;
            for (a, b) in av.iter_mut().zip(&krylov.basis[i][..len]) {
                *a -= hij * b;
            }
        }
        let hn = dot(av, av, wr, wl).sqrt();
        krylov.h[j + 1][j] = hn;
        if hn > 0.0 {
            for (b, a) in krylov.basis[j + 1][..len].iter_mut().zip(av.iter()) {
                *b = a / hn;
            }
        }
        // Givens rotations of the Hessenberg column.
        for i in 0..j {
            let (a, b) = (krylov.h[i][j], krylov.h[i + 1][j]);
            krylov.h[i][j] = krylov.cs[i] * a + krylov.sn[i] * b;
            krylov.h[i + 1][j] = -krylov.sn[i] * a + krylov.cs[i] * b;
        }
        let (a, b) = (krylov.h[j][j], krylov.h[j + 1][j]);
        let r = a.hypot(b);
        let (cs, sn) = if r > 0.0 { (a / r, b / r) } else { (1.0, 0.0) };
        krylov.cs[j] = cs;
        krylov.sn[j] = sn;
        krylov.h[j][j] = r;
        krylov.h[j + 1][j] = 0.0;
        krylov.g[j + 1] = -sn * krylov.g[j];
        krylov.g[j] *= cs;
        iters = j + 1;
        resid = krylov.g[j + 1].abs();
        if !resid.is_finite() || resid <= tol * beta || hn == 0.0 {
            break;
        }
    }
    // Back substitution for the Krylov coefficients, then z = Σ y_j Z_j.
    let mut y = [0.0; 64];
    assert!(iters <= y.len());
    for i in (0..iters).rev() {
        let mut s = krylov.g[i];
        for (h, yl) in krylov.h[i][i + 1..iters].iter().zip(&y[i + 1..iters]) {
            s -= h * yl;
        }
        y[i] = if krylov.h[i][i] != 0.0 {
            s / krylov.h[i][i]
        } else {
            0.0
        };
    }
    for (j, yj) in y.iter().enumerate().take(iters) {
        for (zi, p) in z.iter_mut().zip(&krylov.pre[j][..len]) {
            *zi += yj * p;
        }
    }
    LinearReport {
        iterations: iters,
        reduction: resid / beta,
    }
}

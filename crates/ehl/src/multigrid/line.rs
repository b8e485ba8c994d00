//! Simultaneous ("line") relaxation of the Reynolds equation with the load balance: every
//! change of one sweep, and the change of H₀, are solved from one bordered banded linear
//! system (the line relaxation of Venner & Lubrecht, *Multilevel Methods in Lubrication*,
//! 2000, where Gauss–Seidel and Jacobi-distributive changes are solved together along a grid
//! line; in a line contact the line is the whole grid).
//!
//! # The changes
//! They are written `ΔP = T δ`, column `j` of `T` being
//!
//! - `e_j` (a Gauss–Seidel column) where the Poiseuille term dominates,
//!   `(Δ/Δ_ref)² (ε_{j−½} + ε_{j+½})/Δ² ≥ κ |elastic part of ∂L_j/∂P_j|`, with `Δ_ref` the
//!   spacing of a 33-node grid on the domain (`Level::switch_scale`: every level makes the
//!   same choice; at each level's own scale every column of a fine grid would be
//!   Gauss–Seidel, and the dropped kernel tail made the sweep diverge);
//! - `e_j − (e_{j−1} + e_{j+1})/2` (a Jacobi-distributive column) elsewhere: the second
//!   difference turns the long-range kernel `K_m ~ ln m` into `K̃_m ~ 1/m²`, so that the
//!   first-kind integral equation of the high-pressure zone becomes banded.
//!
//! # The system
//! `(J T)_band δ + b δH₀ = r`, `c·δ = g/Δ − Σ P`: `r = f − L(P)`; `J = ∂L/∂P` is the analytic
//! Jacobian of `crate::newton::linearise` (Poiseuille, including `∂ε/∂P` through η̄, ρ̄ and
//! H; wedge and squeeze through ρ̄ and H; `∂H_m/∂P_j = −K_{m−j}/π`), of which the entries of
//! `J T` within `w` = `HALF_BAND` (3) of the diagonal are kept; `b = ∂L/∂H₀`; `c_j` the load
//! change of column `j` (1 for Gauss–Seidel, 0 for a distributive column away from held
//! nodes); `g` the level's load target. It is solved as `x₁ = A⁻¹r`, `x₂ = A⁻¹b`,
//! `δH₀ = (c·x₁ − (g/Δ − ΣP))/(c·x₂)`, `δ = x₁ − δH₀ x₂` by Gaussian elimination with
//! partial pivoting in `O(N w²)`. `δH₀` is used only where the banded model has the physical
//! sign (`c·x₂ > 0`: a thicker gap carries less load), is limited to a quarter of the
//! thinnest wet film, and is made only on the levels that `Level::h0_in_sweep` allows
//! (`MultigridOptions::h0_relax_max_nodes`; elsewhere `δH₀ = 0` and the load row is
//! unused). A node is held (`δ_j = 0`, `ΔP_j = 0`) where it is cavitated and its equation
//! does not ask for pressure (`P_j = 0`, `r_j ≥ 0`), the active set of [`crate::newton`].
//!
//! # The update and its safeguards
//! - `P ← max(P + t T(ω ∘ δ), 0)`, `H₀ ← H₀ + t ω_gs δH₀`, with `ω_gs` on Gauss–Seidel columns,
//!   `ω_ja` on distributive ones and the pressure-increase limit of `relax::limited`;
//! - backtracking: `t = 1, ½, … ¹⁄₁₆` while the step multiplies the merit (the larger of the
//!   relative residual, with the complementarity violation, and the relative load error) by
//!   more than `GROWTH` or thins a negative film where the fluid is pressurised; the step is
//!   dropped otherwise. This keeps the sweep out of the degenerate states that satisfy the
//!   masked residual (everything cavitated, or a runaway pressure under a collapsed film);
//! - before the solve, each free boundary is walked into the cavitated zone as far as the
//!   equations ask for pressure (`extend_free_boundaries`), kept if it does not raise the
//!   merit: the active set alone moves a boundary one node per sweep, and near an
//!   entrainment reversal the outlet moves tens of nodes per time step.
//!
//! Where the Poiseuille term dominates a sweep is a Newton step of the local problem, so the
//! inlet and outlet (where point Gauss–Seidel is fragile under piezoviscosity:
//! `ε ∝ e^{−ᾱP}`) are solved rather than smoothed; in the Hertzian zone it is
//! Jacobi-distributive relaxation with the neighbours' coupling solved together. A sweep
//! costs O(N log N) (one FFT deflection per trial step) and allocates nothing.

use super::level::Level;
use crate::lubricant::Rheology;
use crate::newton::merit;
use crate::reynolds::{self, Coefficients};

/// Half bandwidth `w` of the relaxation system.
pub(crate) const HALF_BAND: usize = 3;
/// Row width of the band storage with room for the fill-in of partial pivoting.
pub(crate) const BAND_WIDTH: usize = 3 * HALF_BAND + 1;

/// Work arrays of the line relaxation on one level (allocated with the level).
pub(crate) struct LineWork {
    node: Vec<[f64; 3]>,
    g: Vec<[f64; 5]>,
    loc: Vec<[f64; 5]>,
    /// `K_m/π`, `m = 0 … w + 3`.
    kpi: Vec<f64>,
    /// Band storage, row `r` (interior node `r + 1`) at `band[r·W ..]`, column `col` at
    /// offset `col + w − r`.
    band: Vec<f64>,
    rhs: Vec<f64>,
    /// `∂L_i/∂H₀`, then the solution of `A x = ∂L/∂H₀`.
    col_h0: Vec<f64>,
    held: Vec<bool>,
    p_save: Vec<f64>,
    jd: Vec<bool>,
}

impl LineWork {
    /// No buffers (a placeholder while the level's own work arrays are in use).
    pub fn empty() -> Self {
        Self {
            node: Vec::new(),
            g: Vec::new(),
            loc: Vec::new(),
            kpi: Vec::new(),
            band: Vec::new(),
            rhs: Vec::new(),
            col_h0: Vec::new(),
            held: Vec::new(),
            p_save: Vec::new(),
            jd: Vec::new(),
        }
    }

    pub fn new(n: usize, dx: f64) -> Self {
        let kpi = (0..HALF_BAND + 4)
            .map(|m| crate::elastic::kernel(m as i64, dx) / std::f64::consts::PI)
            .collect();
        Self {
            node: vec![[0.0; 3]; n],
            g: vec![[0.0; 5]; n],
            loc: vec![[0.0; 5]; n],
            kpi,
            band: vec![0.0; n * BAND_WIDTH],
            rhs: vec![0.0; n],
            col_h0: vec![0.0; n],
            held: vec![false; n],
            p_save: vec![0.0; n],
            jd: vec![false; n],
        }
    }
}

/// One simultaneous relaxation sweep on `lv`, followed by the film update.
pub(crate) fn sweep(
    lv: &mut Level,
    c: &Coefficients,
    rheo: &Rheology,
    omega_gs: f64,
    omega_ja: f64,
    switch: f64,
) {
    let mut work = std::mem::replace(&mut lv.line, LineWork::empty());
    let mut before = merit(lv, c);
    work.p_save.copy_from_slice(&lv.p);
    if extend_free_boundaries(lv, c) {
        // Kept only if it does not make the problem worse.
        lv.update(c, rheo);
        let m = merit(lv, c);
        if m <= before {
            before = m;
        } else {
            lv.p.copy_from_slice(&work.p_save);
            lv.update(c, rheo);
        }
    }
    let film_before = min_wet_film(lv);
    if let Some(dh0) = relax_into(lv, &mut work, c, omega_gs, omega_ja, switch, rheo) {
        // Backtracking: the step is halved while it makes the level's problem worse (a
        // merit more than `GROWTH` times larger, or a thinner negative film where the fluid
        // is pressurised) and dropped if four halvings do not help. This keeps the relaxation out of the
        // degenerate states that satisfy the masked residual (all cavitated, or a runaway
        // pressure where the film has collapsed and ε = 0).
        work.p_save.copy_from_slice(&lv.p);
        let h0_save = lv.h0;
        let mut t = 1.0;
        let mut accepted = false;
        for _ in 0..5 {
            for i in 1..lv.n - 1 {
                let d = lv.delta[i];
                lv.p[i] = if work.held[i] || d == 0.0 {
                    work.p_save[i]
                } else {
                    super::relax::limited(work.p_save[i], t * d)
                };
            }
            lv.h0 = h0_save + t * dh0;
            lv.update(c, rheo);
            let after = merit(lv, c);
            let film = min_wet_film(lv);
            let film_ok = film > 0.0 || film >= film_before;
            if film_ok && after <= before.max(1e-300) * GROWTH {
                accepted = true;
                break;
            }
            t *= 0.5;
        }
        if !accepted {
            lv.p.copy_from_slice(&work.p_save);
            lv.h0 = h0_save;
            lv.update(c, rheo);
        }
    }
    lv.delta.fill(0.0);
    lv.line = work;
}

/// A sweep may increase the merit by at most this factor: relaxation is not a descent method
/// for every norm (measured: 2 and 10 converge in the same cells of the M–L map, 1 in fewer),
/// but a large increase is a step into a wrong branch.
const GROWTH: f64 = 2.0;

/// Moves each free boundary into the cavitated zone as far as the equations ask: walking
/// away from the last pressurised node, a cavitated node whose equation asks for pressure
/// (`r_i = f_i − L_i(P) < 0` at `P_i = 0`) gets the point Gauss–Seidel value
/// `P_i = r_i/A_i`, `A_i = −(ε_{i−½} + ε_{i+½})/Δ²`, and the walk goes on; it stops at the first
/// node that stays dry. (The active set of the banded solve releases only the nodes next to
/// the pressurised zone, one per sweep; near an entrainment reversal the outlet boundary
/// moves tens of nodes per time step.) Returns whether any pressure changed.
fn extend_free_boundaries(lv: &mut Level, c: &Coefficients) -> bool {
    let n = lv.n;
    let dx2 = lv.dx * lv.dx;
    let mut changed = false;
    let try_node = |lv: &mut Level, i: usize| -> bool {
        let l = reynolds::operator_at(i, &lv.p, &lv.h, &lv.rho, &lv.eps, lv.dx, c);
        let r = lv.f[i] - l;
        let em = 0.5 * (lv.eps[i] + lv.eps[i - 1]);
        let ep = 0.5 * (lv.eps[i] + lv.eps[i + 1]);
        let a = -(em + ep) / dx2;
        if r < 0.0 && a < 0.0 {
            lv.p[i] = r / a;
            true
        } else {
            false
        }
    };
    // Forward walks (boundaries with the pressurised zone on the left).
    let mut i = 1;
    while i < n - 1 {
        if lv.p[i] <= 0.0 && lv.p[i - 1] > 0.0 {
            let mut j = i;
            while j < n - 1 && lv.p[j] <= 0.0 && try_node(lv, j) {
                changed = true;
                j += 1;
            }
            i = j + 1;
        } else {
            i += 1;
        }
    }
    // Backward walks (pressurised zone on the right).
    let mut i = n - 2;
    while i >= 1 {
        if lv.p[i] <= 0.0 && lv.p[i + 1] > 0.0 {
            let mut j = i;
            while j >= 1 && lv.p[j] <= 0.0 && try_node(lv, j) {
                changed = true;
                j -= 1;
            }
            i = j.saturating_sub(1);
        } else {
            i -= 1;
        }
        if i == 0 {
            break;
        }
    }
    changed
}

/// The thinnest film where the fluid is pressurised (infinity if nowhere).
fn min_wet_film(lv: &Level) -> f64 {
    (1..lv.n - 1)
        .filter(|&i| lv.p[i] > 0.0)
        .map(|i| lv.h[i])
        .fold(f64::INFINITY, f64::min)
}

fn relax_into(
    lv: &mut Level,
    work: &mut LineWork,
    c: &Coefficients,
    omega_gs: f64,
    omega_ja: f64,
    switch: f64,
    rheo: &Rheology,
) -> Option<f64> {
    let n = lv.n;
    let m = n - 2;
    let w = HALF_BAND;
    let dx2 = lv.dx * lv.dx;
    // Residual and active set.
    for i in 1..n - 1 {
        let r = lv.f[i] - reynolds::operator_at(i, &lv.p, &lv.h, &lv.rho, &lv.eps, lv.dx, c);
        work.rhs[i - 1] = r;
        work.held[i] = lv.p[i] <= 0.0 && r >= 0.0;
    }
    work.held[0] = true;
    work.held[n - 1] = true;
    crate::newton::linearise(
        lv,
        c,
        rheo,
        &work.held,
        &mut work.node,
        &mut work.g,
        &mut work.loc,
    );
    // Column kinds.
    for j in 1..n - 1 {
        let ap = lv.switch_scale * (0.5 * (lv.eps[j - 1] + 2.0 * lv.eps[j] + lv.eps[j + 1])) / dx2;
        let mut e = 0.0;
        if c.elastic {
            for (s, gs) in work.g[j].iter().enumerate() {
                e -= gs * work.kpi[(s as isize - 2).unsigned_abs()];
            }
        }
        work.jd[j] = c.elastic && ap < switch * e.abs();
    }
    // Assemble the band of J T. Per row, `J(i, i+d)` for `d = −w−1 … w+1` (the distributive
    // columns need one more on each side) from the local coefficients and the kernel
    // convolution of the film coefficients, zero on held columns and outside the interior.
    work.band.fill(0.0);
    let elastic = c.elastic;
    for r in 0..m {
        let i = r + 1;
        work.col_h0[r] = 0.0;
        if work.held[i] {
            work.band[r * BAND_WIDTH + w] = 1.0;
            work.rhs[r] = 0.0;
            continue;
        }
        let g = work.g[i];
        let loc = work.loc[i];
        work.col_h0[r] = g.iter().sum();
        let mut jrow = [0.0; 2 * HALF_BAND + 3];
        for (k, jv) in jrow.iter_mut().enumerate() {
            let d = k as isize - (w as isize + 1);
            let j = i as isize + d;
            if j < 1 || j as usize > n - 2 || work.held[j as usize] {
                continue;
            }
            let mut v = if (-2..=2).contains(&d) {
                loc[(d + 2) as usize]
            } else {
                0.0
            };
            if elastic {
                for (s, gs) in g.iter().enumerate() {
                    v -= gs * work.kpi[(s as isize - 2 - d).unsigned_abs()];
                }
            }
            *jv = v;
        }
        let lo = r.saturating_sub(w);
        let hi = (r + w).min(m - 1);
        let row = &mut work.band[r * BAND_WIDTH..(r + 1) * BAND_WIDTH];
        for col in lo..=hi {
            let j = col + 1;
            if work.held[j] {
                continue;
            }
            let k = col + w + 1 - r; // index of d = j − i in `jrow`
            row[col + w - r] = if work.jd[j] {
                jrow[k] - 0.5 * (jrow[k - 1] + jrow[k + 1])
            } else {
                jrow[k]
            };
        }
    }
    // A row with no coefficient at all (no flow, no film coupling) is held as well.
    for r in 0..m {
        let row = &mut work.band[r * BAND_WIDTH..(r + 1) * BAND_WIDTH];
        if row.iter().all(|v| *v == 0.0) {
            row[w] = 1.0;
            work.rhs[r] = 0.0;
            work.col_h0[r] = 0.0;
        }
    }
    if !solve_band(&mut work.band, &mut work.rhs, &mut work.col_h0, m) {
        return None;
    }
    // The film constant from the load balance (bordered system, module docs).
    let mut dh0 = 0.0;
    {
        let (mut cx1, mut cx2) = (0.0, 0.0);
        for col in 0..m {
            let j = col + 1;
            if work.held[j] {
                continue;
            }
            let cj = if work.jd[j] {
                let side = |k: usize| if work.held[k] { 0.0 } else { 0.5 };
                1.0 - side(j - 1) - side(j + 1)
            } else {
                1.0
            };
            cx1 += cj * work.rhs[col];
            cx2 += cj * work.col_h0[col];
        }
        let r_load = lv.load_target / lv.dx - lv.p.iter().sum::<f64>();
        // Physically ∂(load)/∂H₀ = −c·x₂ < 0; a banded model that says otherwise is not
        // trusted with H₀. The change is limited to a quarter of the thinnest wet film.
        let h_ref = (1..n - 1)
            .filter(|&i| lv.p[i] > 0.0 && lv.h[i] > 0.0)
            .map(|i| lv.h[i])
            .fold(f64::INFINITY, f64::min);
        if lv.h0_in_sweep && cx2 > 0.0 && cx2.is_finite() && h_ref.is_finite() {
            let lim = 0.25 * h_ref;
            dh0 = ((cx1 - r_load) / cx2).clamp(-lim, lim);
            for col in 0..m {
                work.rhs[col] -= dh0 * work.col_h0[col];
            }
        }
    }
    // Apply ΔP = T (ω ∘ δ).
    lv.delta.fill(0.0);
    for col in 0..m {
        let j = col + 1;
        if work.held[j] {
            continue;
        }
        let d = work.rhs[col];
        if !d.is_finite() {
            return None;
        }
        if work.jd[j] {
            let d = omega_ja * d;
            lv.delta[j] += d;
            lv.delta[j - 1] -= 0.5 * d;
            lv.delta[j + 1] -= 0.5 * d;
        } else {
            lv.delta[j] += omega_gs * d;
        }
    }
    if dh0.is_finite() {
        Some(omega_gs * dh0)
    } else {
        None
    }
}

/// Solves the banded system in place (solution in `rhs`, and of the second right-hand side
/// in `rhs2`) by Gaussian elimination with partial pivoting; false if a pivot vanishes.
///
/// Row `r` holds columns `r − w ..= r + 2w` at offsets `0 ..= 3w` (room for the fill-in of
/// the row exchanges), so column `col` of row `r` is at `col + w − r`.
fn solve_band(band: &mut [f64], rhs: &mut [f64], rhs2: &mut [f64], m: usize) -> bool {
    let w = HALF_BAND;
    const W: usize = BAND_WIDTH;
    for i in 0..m {
        let last = (i + w).min(m - 1);
        // Pivot among rows i ..= i + w (column i is at offset w + i − r in row r).
        let mut piv = i;
        let mut best = band[i * W + w].abs();
        for r in i + 1..=last {
            let v = band[r * W + w + i - r].abs();
            if v > best {
                best = v;
                piv = r;
            }
        }
        if best == 0.0 || !best.is_finite() {
            return false;
        }
        let ncol = (i + 2 * w).min(m - 1) - i + 1; // columns i ..= i + 2w
        if piv != i {
            let (top, bottom) = band.split_at_mut(piv * W);
            let a = &mut top[i * W + w..i * W + w + ncol];
            let o = w + i - piv;
            let b = &mut bottom[o..o + ncol];
            a.swap_with_slice(b);
            rhs.swap(i, piv);
            rhs2.swap(i, piv);
        }
        let (top, bottom) = band.split_at_mut((i + 1) * W);
        let prow = &top[i * W + w..i * W + w + ncol];
        let d = prow[0];
        let (ri, ri2) = (rhs[i], rhs2[i]);
        for r in i + 1..=last {
            let o = (r - i - 1) * W + w + i - r;
            let row = &mut bottom[o..o + ncol];
            let f = row[0] / d;
            if f != 0.0 {
                row[0] = 0.0;
                for (x, y) in row[1..].iter_mut().zip(&prow[1..]) {
                    *x -= f * y;
                }
                rhs[r] -= f * ri;
                rhs2[r] -= f * ri2;
            }
        }
    }
    for i in (0..m).rev() {
        let ncol = (i + 2 * w).min(m - 1) - i + 1;
        let row = &band[i * W + w..i * W + w + ncol];
        let (mut s, mut s2) = (rhs[i], rhs2[i]);
        for (k, a) in row.iter().enumerate().skip(1) {
            s -= a * rhs[i + k];
            s2 -= a * rhs2[i + k];
        }
        rhs[i] = s / row[0];
        rhs2[i] = s2 / row[0];
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::multigrid::{Hierarchy, MultigridOptions, Relaxation, relax};
    use crate::reynolds::WedgeOrder;
    use crate::{Density, LineContact, Lubricant, Viscosity};

    /// Starting from the Newton solution at M = 20, L = 10 (N = 257), `sweeps` sweeps of `rx`;
    /// returns the largest relative residual seen.
    fn sweeps_from_newton(rx: Relaxation, sweeps: usize) -> f64 {
        let lub = Lubricant::new(
            0.04,
            Viscosity::Barus { alpha: 2.2e-8 },
            Density::Incompressible,
        )
        .unwrap();
        let ct = LineContact::from_moes(20.0, 10.0, 0.02, 2.2e11, 0.04, 2.2e-8, 1.0).unwrap();
        let sc = crate::steady::Scales::new(&ct, &lub, ct.entrainment_speed);
        let guess = crate::steady::central_film_guess(sc.moes_m, sc.moes_l, true);
        let (xa, xb) = crate::steady::auto_domain(guess);
        let c = Coefficients {
            lambda: sc.lambda,
            u: 1.0,
            squeeze: 0.0,
            curvature: 1.0,
            p_h: sc.p_h,
            wedge: WedgeOrder::Second,
            elastic: true,
        };
        let rheo = lub.rheology();
        let mut h = Hierarchy::new(257, xa, xb, Some(1)).unwrap();
        let opts = MultigridOptions::default();
        h.solve_newton(&c, &rheo, std::f64::consts::FRAC_PI_2, guess, 60, &opts)
            .unwrap();
        let lv = &mut h.levels[0];
        let mut worst = 0.0f64;
        for _ in 0..sweeps {
            relax::sweep(lv, &c, &rheo, &rx);
            let (r, s) = lv.residual(&c, true);
            worst = worst.max(r / s);
        }
        worst
    }

    /// The line relaxation keeps a converged solution converged (relative residual stays
    /// below 1e-9 over 100 sweeps; measured ≤ 6e-11). The point relaxation with the
    /// literature's ω_ja = 0.6 does not: an error near the outlet spike grows ×1.13 per sweep
    /// to a residual of ~4e-5 (measured), which is why it could not converge here and why
    /// `Relaxation::point` uses 0.3.
    #[test]
    fn line_relaxation_is_stable_where_point_relaxation_is_not() {
        let line = sweeps_from_newton(Relaxation::default(), 100);
        assert!(line < 1e-9, "line: {line:.2e}");
        let point = sweeps_from_newton(
            Relaxation {
                omega_ja: 0.6,
                ..Relaxation::point()
            },
            150,
        );
        assert!(point > 1e-6, "point (0.6): {point:.2e}");
        let point3 = sweeps_from_newton(Relaxation::point(), 100);
        assert!(point3 < 1e-9, "point (0.3): {point3:.2e}");
    }

    #[test]
    fn band_solver_matches_dense_elimination() {
        // A banded matrix that needs pivoting (zero diagonal entries).
        let m = 12;
        let w = HALF_BAND as isize;
        let entry = |r: usize, c: usize| -> f64 {
            let o = c as isize - r as isize;
            if o.abs() > w {
                0.0
            } else if o == 0 {
                if r.is_multiple_of(3) {
                    0.0
                } else {
                    4.0 + r as f64 * 0.1
                }
            } else {
                1.0 / (1.0 + (o * o) as f64) * if (r + c).is_multiple_of(2) { 1.0 } else { -1.3 }
            }
        };
        let x_true: Vec<f64> = (0..m).map(|i| (i as f64 * 0.7).sin() + 0.2).collect();
        let mut b = vec![0.0; m];
        for (r, br) in b.iter_mut().enumerate() {
            for (c, xc) in x_true.iter().enumerate() {
                *br += entry(r, c) * xc;
            }
        }
        let mut band = vec![0.0; m * BAND_WIDTH];
        for r in 0..m {
            for c in r.saturating_sub(HALF_BAND)..=(r + HALF_BAND).min(m - 1) {
                band[r * BAND_WIDTH + c + HALF_BAND - r] = entry(r, c);
            }
        }
        let mut b2 = vec![0.0; m];
        assert!(solve_band(&mut band, &mut b, &mut b2, m));
        for i in 0..m {
            assert!(
                (b[i] - x_true[i]).abs() < 1e-12,
                "{i}: {} vs {}",
                b[i],
                x_true[i]
            );
        }
    }
}

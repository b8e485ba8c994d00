//! The discrete Reynolds operator and film of one grid (`docs/formulation.md` §9).
//!
//! On a uniform grid `X_i = X_a + iΔ`, `i = 0 … N−1`:
//!
//! - `L_i(P) = [ε_{i+½}(P_{i+1} − P_i) − ε_{i−½}(P_i − P_{i−1})]/Δ² − ū D⁻(ρ̄H)_i − s ρ̄_i H_i`
//!   at the interior nodes `i = 1 … N−2`, with the face coefficient the logarithmic mean
//!   `ε_{i±½} = (ε_{i±1} − ε_i)/(ln ε_{i±1} − ln ε_i)` ([`face`]): the exact face flux where
//!   `ln ε` varies linearly between the nodes, as it does across a face with Barus'
//!   viscosity (`ln ε = ln(ρ̄H³/λ) − ᾱP`). Where the viscosity rises by orders of magnitude
//!   from one node to the next (the outlet spike), the arithmetic mean would let the
//!   low-viscosity node's coefficient carry the flux out of the high-pressure one;
//!   `docs/formulation.md` §9;
//! - the wedge term upwind, from the side the lubricant comes from (`i−1` for `ū > 0`):
//!   first order `D⁻F_i = (F_i − F_{i−1})/Δ` or second order `(3F_i − 4F_{i−1} + F_{i−2})/(2Δ)`
//!   with `F = ρ̄H`, the second order falling back to first order next to the boundary;
//! - the film `H_i = H₀ + c X_i²/2 − D_i + H^c_i`, `D = (1/π) K * P` the deflection
//!   (`crate::elastic`), `c` the curvature ratio and `H^c` a correction that is zero except on
//!   the coarse grids of the multigrid solver.

use super::WedgeOrder;

/// Upwind stencil weights `a_k` of `F_{i∓k}` (times 1/Δ) for node `i` of an `n`-node grid, and
/// the direction (+1: upstream is `i−k`; −1: upstream is `i+k`).
#[inline]
pub(crate) fn upwind_weights(i: usize, n: usize, u: f64, order: WedgeOrder) -> ([f64; 3], isize) {
    let dir: isize = if u >= 0.0 { 1 } else { -1 };
    let room = if dir > 0 { i } else { n - 1 - i };
    let w = match order {
        WedgeOrder::Second if room >= 2 => [1.5, -2.0, 0.5],
        _ => [1.0, -1.0, 0.0],
    };
    (w, dir)
}

/// The flow coefficient of the face between two nodes of flow coefficients `a`, `b` and
/// logarithms `la`, `lb`: the logarithmic mean `ε_f = (b − a)/(ln b − ln a)`, and its
/// derivatives `(∂ε_f/∂ln a, ∂ε_f/∂ln b)`.
///
/// Within `|ln b − ln a| ≤ 10⁻³` the series `ε_f = (a + b)/2 · (1 − d²/12)`, with derivatives
/// `ε_f (½ ∓ d/12)`, replaces the quotient (relative error below 1e-12). A node without film
/// (`ln ε = −∞`) closes the face: `ε_f = 0`, the limit of the mean as its film closes.
#[inline]
pub(crate) fn face(a: f64, la: f64, b: f64, lb: f64) -> (f64, f64, f64) {
    if la == f64::NEG_INFINITY || lb == f64::NEG_INFINITY {
        return (0.0, 0.0, 0.0);
    }
    let d = lb - la;
    if d.abs() > 1e-3 {
        let f = (b - a) / d;
        (f, (f - a) / d, (b - f) / d)
    } else {
        let f = 0.5 * (a + b) * (1.0 - d * d / 12.0);
        (f, f * (0.5 - d / 12.0), f * (0.5 + d / 12.0))
    }
}

/// `L_i(P)` at an interior node from the film `h`, density `rho` and the face coefficients
/// `face_eps` ([`face`]; entry `i` between nodes `i` and `i + 1`).
#[inline]
#[allow(clippy::too_many_arguments)]
pub(crate) fn operator_at(
    i: usize,
    p: &[f64],
    h: &[f64],
    rho: &[f64],
    face_eps: &[f64],
    dx: f64,
    u: f64,
    squeeze: f64,
    wedge: WedgeOrder,
) -> f64 {
    let (em, ep) = (face_eps[i - 1], face_eps[i]);
    let poiseuille = (ep * (p[i + 1] - p[i]) - em * (p[i] - p[i - 1])) / (dx * dx);
    let mut wedge_term = 0.0;
    if u != 0.0 {
        let (w, dir) = upwind_weights(i, h.len(), u, wedge);
        let mut s = 0.0;
        for (k, wk) in w.iter().enumerate() {
            if *wk != 0.0 {
                let j = (i as isize - dir * k as isize) as usize;
                s += wk * rho[j] * h[j];
            }
        }
        wedge_term = u * dir as f64 * s / dx;
    }
    poiseuille - wedge_term - squeeze * rho[i] * h[i]
}

/// Film `H_i = H₀ + c X_i²/2 − D_i` (without the deflection when `d` is `None`).
pub(crate) fn film(x: &[f64], h0: f64, curvature: f64, d: Option<&[f64]>, h: &mut [f64]) {
    match d {
        Some(d) => {
            for ((hi, &xi), &di) in h.iter_mut().zip(x).zip(d) {
                *hi = h0 + 0.5 * curvature * xi * xi - di;
            }
        }
        None => {
            for (hi, &xi) in h.iter_mut().zip(x) {
                *hi = h0 + 0.5 * curvature * xi * xi;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::face;

    /// `ε = e^{−ᾱP}` (Barus at a constant film, `ε₀ = 1`) on the two sides of a face: the
    /// face flux `ε_f (P_j − P_i)` is the reduced pressure's difference
    /// `(e^{−ᾱP_i} − e^{−ᾱP_j})/ᾱ` for any pressure difference, to 1e-12 relative — also
    /// where `e^{−ᾱP}` underflows at the high side (ᾱP = 1190) — and near equal sides, on both
    /// sides of the switch to the series (`|ᾱΔP| = 10⁻³`). The reference is
    /// `−e^{−ᾱP_i} expm1(−ᾱΔP)/ᾱ` within `|ᾱΔP| ≤ 1`, free of cancellation.
    #[test]
    fn the_face_flux_is_the_reduced_pressure_difference() {
        let alpha = 85.0;
        // (ᾱP_i, ᾱP_j)
        for (ai, aj) in [
            (85.0f64, 17.0f64),
            (1020.0, 42.5),
            (1190.0, 85.0),
            (0.0, 42.5),
            (255.0, 255.0 + 1e-4),
            (255.0, 255.0 + 9e-4),
            (255.0, 255.0 + 1.2e-3),
            (255.0, 255.0 - 2e-3),
        ] {
            let (li, lj) = (-ai, -aj);
            let (a, b) = (li.exp(), lj.exp());
            let (f, _, _) = face(a, li, b, lj);
            let d = lj - li;
            let exact = if d.abs() > 1.0 {
                (a - b) / alpha
            } else {
                -a * d.exp_m1() / alpha
            };
            let flux = f * (-d / alpha);
            assert!(
                (flux - exact).abs() <= 1e-12 * exact.abs(),
                "ᾱP = {ai}, {aj}: {flux:e} against {exact:e}"
            );
        }
        let a = (-255.0f64).exp();
        assert!((face(a, -255.0, a, -255.0).0 - a).abs() <= 1e-15 * a);
    }

    /// The derivatives in `ln ε` of each side against central differences (1e-7 relative), on
    /// both branches, and a node without film closing the face.
    #[test]
    fn the_face_derivatives_match_differences() {
        for (la, lb) in [
            (-3.0f64, -1.0f64),
            (-3.0, -3.0 + 4e-4),
            (-50.0, 2.0),
            (0.7, 0.7),
        ] {
            let f = |la: f64, lb: f64| face(la.exp(), la, lb.exp(), lb).0;
            let (_, da, db) = face(la.exp(), la, lb.exp(), lb);
            let h = 1e-6;
            let na = (f(la + h, lb) - f(la - h, lb)) / (2.0 * h);
            let nb = (f(la, lb + h) - f(la, lb - h)) / (2.0 * h);
            let scale = f(la, lb);
            assert!((da - na).abs() <= 1e-7 * scale, "{la} {lb}: {da} {na}");
            assert!((db - nb).abs() <= 1e-7 * scale, "{la} {lb}: {db} {nb}");
        }
        assert_eq!(face(0.0, f64::NEG_INFINITY, 2.0, 0.7), (0.0, 0.0, 0.0));
        assert_eq!(face(2.0, 0.7, 0.0, f64::NEG_INFINITY), (0.0, 0.0, 0.0));
    }
}

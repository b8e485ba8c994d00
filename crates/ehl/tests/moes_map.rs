//! Elastic, piezoviscous solutions across the Moes M–L map against Moes' central-film
//! formula and Pan & Hamrock's minimum-film formula (`ehl::formulas`; Moes 1992, Venner &
//! Lubrecht 2000; Pan & Hamrock 1989), paper oil (Barus), incompressible, R = 0.02 m.
//!
//! Tolerances, and why (measured values as printed by
//! `cargo test -p ehl --test moes_map -- --nocapture`; every case is solved by the
//! Newton–multigrid solver):
//! - In the elastic regime (M ≥ 5) Moes' fit is quoted to a few per cent of full numerical
//!   solutions; our grid error at N = 513 is < 1 % (see `grid_convergence.rs`). Tolerance:
//!   |H_c / H_Moes − 1| < 6 %. Measured: +1.6 % (M = 5, L = 5), +3.1 % (M = 20, L = 10).
//! - In the low-M, piezoviscous corner (M ≤ 1: the cam regime) Moes' formula is built on the
//!   rigid-isoviscous asymptote `H_RI = 3/M`, 1.226× Martin's Reynolds-condition value
//!   (`formulas::MOES_RI_OVER_MARTIN`); a solver with the Reynolds outlet condition is
//!   expected up to ~20 % below it. Measured: 0.805 (M = 1, L = 10), 0.821 (M = 1, L = 15),
//!   0.777 (M = 0.5, L = 20). Tolerance: the ratio in [0.72, 0.88], i.e. the Martin
//!   correction 1/1.226 = 0.816 ± 8 %.
//! - Pan & Hamrock's minimum-film fit (paper Eq. 26) covers W ≈ 1e-5…1e-3, U ≈ 1e-12…1e-9
//!   (M ≳ 2); quoted scatter about 10 %. Tolerance: |h_min / h_PH − 1| < 20 % at M ≥ 5.
//!   Measured: +5.5 % (M = 5, L = 5), +10.0 % (M = 20, L = 10).

mod common;
use common::{check_solution, solve};
use ehl::Solver;
use ehl::formulas::{film_from_moes_h, moes_h_central, pan_hamrock_h_min};

fn ratios(m: f64, l: f64, n: usize, solver: Solver) -> (f64, f64) {
    let s = solve(m, l, n, solver);
    check_solution(&s);
    let sc = s.scales;
    let moes = film_from_moes_h(moes_h_central(m, l), sc.u_star) * sc.radius;
    let ph = pan_hamrock_h_min(sc.w_star, sc.u_star, sc.g) * sc.radius;
    let (a, b) = (s.summary.h_central / moes, s.summary.h_min / ph);
    eprintln!("M = {m}, L = {l}, N = {n}: h_c/Moes = {a:.4}, h_min/PH = {b:.4}");
    (a, b)
}

#[test]
fn elastic_regime_matches_moes_and_pan_hamrock() {
    let (a, b) = ratios(5.0, 5.0, 513, Solver::Multigrid);
    assert!((a - 1.0).abs() < 0.06, "{a}");
    assert!((b - 1.0).abs() < 0.20, "{b}");
}

/// M = 20, L = 10, the textbook case.
#[test]
fn textbook_case_matches_moes_and_pan_hamrock() {
    let (a, b) = ratios(20.0, 10.0, 513, Solver::Multigrid);
    assert!((a - 1.0).abs() < 0.06, "{a}");
    assert!((b - 1.0).abs() < 0.20, "{b}");
}

#[test]
fn low_m_corner_sits_below_moes_by_the_martin_factor() {
    for (m, l) in [(1.0, 10.0), (0.5, 20.0)] {
        let (a, _) = ratios(m, l, 513, Solver::Multigrid);
        assert!((0.72..0.88).contains(&a), "M = {m}, L = {l}: {a}");
    }
}

/// The cam regime M = 1, L = 15.
#[test]
fn cam_regime_case_is_sane() {
    let (a, _) = ratios(1.0, 15.0, 513, Solver::Multigrid);
    assert!((0.72..0.88).contains(&a), "{a}");
}

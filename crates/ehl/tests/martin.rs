//! Martin's rigid, isoviscous line contact (Martin 1916; `docs/formulation.md` §11):
//! `w = 4.895 η₀ u_e R / h₀` with the Reynolds (zero pressure-gradient) outlet condition,
//! i.e. Moes' `H M = 2.4475`.
//!
//! Martin's solution has an infinite inlet. With the film length `ℓ = √(2 R h₀)`
//! (`√(2H)` in Hertzian units) the inlet truncation error of the load falls like `(ℓ/x_a)²`
//! and the discretisation error like `Δ²` (second-order wedge). Measured at M = 1 (the
//! ratio `h_min / h_Martin` for the given load):
//!
//! | inlet `x_a/ℓ` | Δ/ℓ = 0.080 | 0.040 | Richardson in Δ |
//! |---|---|---|---|
//! | −20 | 0.99358 (0.041) | 0.99381 (0.021) | 0.99389 |
//! | −40 | 0.99630 | 0.99815 | 0.99877 |
//! | −80 | 0.99789 | 0.99919 | 0.99962 |
//!
//! So one solve with the inlet at −40ℓ on 1025 nodes is within 0.2 % (tolerance 0.5 %), and
//! Richardson extrapolation in Δ and then in `1/x_a²` reaches 0.01 % (tolerance 0.05 %).
//! Every solve here uses the dense Newton solver (`Solver::Newton`), exact on its grid; the
//! multigrid is checked against it on the same rigid problems in `newton_vs_multigrid.rs`.

use ehl::contact::paper_e_prime;
use ehl::formulas::martin_h_min;
use ehl::{Density, Domain, Elasticity, LineContact, Lubricant, Solver, SteadyOptions, Viscosity};

/// `h_min / h_Martin` at M = 1 with the inlet at `−k ℓ` on `n` nodes.
fn ratio(n: usize, k: f64) -> f64 {
    let m = 1.0;
    let lub = Lubricant::new(0.0411, Viscosity::Constant, Density::Incompressible).unwrap();
    let c = LineContact::from_moes(m, 0.0, 0.02, paper_e_prime(), 0.0411, 0.0, 1.0).unwrap();
    // Martin's film in Hertzian units, H = π H_M /(8 M), and its length √(2H).
    let h = std::f64::consts::PI * (2.4475 / m) / (8.0 * m);
    let l = (2.0 * h).sqrt();
    let mut opts = SteadyOptions::default();
    opts.nodes = n;
    opts.solver = Solver::Newton;
    opts.elasticity = Elasticity::Rigid;
    opts.domain = Domain::Fixed(-k * l, 1.5);
    let s = ehl::solve_steady(&c, &lub, &opts).expect("Newton converges on the rigid problem");
    assert!(s.info.converged && s.info.load_error.abs() < 1e-8);
    // The rigid film is smallest at the centre.
    assert!(s.summary_dimless().x_h_min.abs() < 1e-9);
    assert!(s.p.iter().all(|&p| p >= 0.0 && p.is_finite()));
    let sc = s.scales;
    let martin = martin_h_min(sc.w_star, sc.u_star) * sc.radius;
    s.summary.h_min / martin
}

#[test]
fn martin_single_solve_within_half_percent() {
    let r = ratio(1025, 40.0);
    eprintln!("h_min/h_Martin = {r:.6}");
    assert!((r - 1.0).abs() < 5e-3, "{r}");
    // And below 1, as the truncated inlet carries less load at the same film.
    assert!(r < 1.0);
}

#[test]
fn martin_richardson_within_five_hundredths_of_a_percent() {
    let r40 = {
        let (a, b) = (ratio(513, 40.0), ratio(1025, 40.0));
        b + (b - a) / 3.0
    };
    let r80 = {
        let (a, b) = (ratio(1025, 80.0), ratio(2049, 80.0));
        b + (b - a) / 3.0
    };
    let r = r80 + (r80 - r40) / 3.0;
    eprintln!("Richardson: inlet 40: {r40:.6}, 80: {r80:.6}, extrapolated {r:.6}");
    assert!((r - 1.0).abs() < 5e-4, "{r}");
}

//! Grid convergence of the central and minimum film under refinement, and the observed
//! order `p = log₂((f_{N/2} − f_{N/4})/(f_N − f_{N/2}))` (Roache 1998, *Verification and
//! Validation in Computational Science and Engineering*). The discretisation is second
//! order (central Poiseuille term, second-order upwind wedge); the kink of the pressure at
//! the cavitation boundary and the outlet spike may lower the observed order.
//!
//! Both cases are solved by the Newton–multigrid solver, so the test also pins that it
//! converges on every grid of the study. Figures as printed by
//! `cargo test -p ehl --test grid_convergence -- --nocapture` (films in Moes units):
//! - M = 5, L = 5 on 129 / 257 / 513 nodes: h_c 4.0901 / 4.1544 / 4.1704 (order
//!   2.01), h_min 3.1565 / 3.1691 / 3.1716 (order 2.32).
//! - M = 20, L = 10 (the textbook case) on 257 / 513 / 1025 nodes: h_c 5.2224 / 5.2593 /
//!   5.2687 (order 1.98), h_min 3.9618 / 3.9715 / 3.9723 (order 3.67).
//!
//! Tolerances: observed order of h_c in [1.5, 2.6]; the Richardson-extrapolated h_c within
//! 0.3 % of the finest value; the h_min differences shrink and the last is below 0.5 %
//! (M = 5) or 1 % (M = 20).

mod common;
use common::{check_solution, solve};
use ehl::{Solver, SteadySolution};

fn films(s: &SteadySolution) -> (f64, f64) {
    check_solution(s);
    (
        s.scales.moes_film(s.summary.h_central),
        s.scales.moes_film(s.summary.h_min),
    )
}

fn order(f: [f64; 3]) -> f64 {
    ((f[1] - f[0]) / (f[2] - f[1])).abs().log2()
}

fn study(m: f64, l: f64, ns: [usize; 3], solver: Solver) -> ([f64; 3], [f64; 3]) {
    let mut hc = [0.0; 3];
    let mut hm = [0.0; 3];
    for (k, &n) in ns.iter().enumerate() {
        (hc[k], hm[k]) = films(&solve(m, l, n, solver));
    }
    eprintln!(
        "M = {m}, L = {l}, N = {ns:?}: h_c {hc:?} (order {:.2}), h_min {hm:?} (order {:.2})",
        order(hc),
        order(hm)
    );
    (hc, hm)
}

#[test]
fn central_and_minimum_film_converge_at_second_order() {
    let (hc, hm) = study(5.0, 5.0, [129, 257, 513], Solver::Multigrid);
    let p = order(hc);
    assert!((1.5..2.6).contains(&p), "order of h_c {p}");
    let extrapolated = hc[2] + (hc[2] - hc[1]) / (2f64.powf(p) - 1.0);
    assert!((extrapolated / hc[2] - 1.0).abs() < 3e-3);
    // h_min converges too (the differences shrink).
    assert!((hm[2] - hm[1]).abs() < (hm[1] - hm[0]).abs());
    assert!(((hm[2] - hm[1]) / hm[2]).abs() < 5e-3);
}

#[test]
fn textbook_case_grid_convergence() {
    let (hc, hm) = study(20.0, 10.0, [257, 513, 1025], Solver::Multigrid);
    let p = order(hc);
    assert!((1.5..2.6).contains(&p), "order of h_c {p}");
    let extrapolated = hc[2] + (hc[2] - hc[1]) / (2f64.powf(p) - 1.0);
    assert!((extrapolated / hc[2] - 1.0).abs() < 3e-3);
    assert!((hm[2] - hm[1]).abs() < (hm[1] - hm[0]).abs());
    assert!(((hm[2] - hm[1]) / hm[2]).abs() < 1e-2);
}

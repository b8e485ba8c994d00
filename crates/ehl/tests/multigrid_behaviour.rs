//! The FAS multigrid's behaviour, pinned (`SteadyOptions` default: line relaxation, V(2,1)
//! cycles, coarsest grid ~33 nodes, FMG start with one cycle per level, tolerance 1e-8 on the
//! relative residual and the load error, Newton fallback off). Measured on this code; the
//! numbers are in the asserts' comments and in `BENCHMARKS.md` (§ Steady solver).
//!
//! What is pinned:
//! - convergence without fallback across the piezoviscous corner that the point relaxation
//!   could not do (M = 20, L = 10; L = 15 … 25 at low M, the cam-contact regime), at N = 257
//!   and 1025;
//! - the number of cycles after FMG (at the default tolerance the FMG start alone is often
//!   enough: 0–3 cycles);
//! - the residual reduction per cycle, measured with a tolerance of 1e-12 so that enough
//!   cycles are taken;
//! - the work per unknown staying flat: cycles at the default tolerance do not grow with N
//!   (each cycle costs O(N log N); the times are in `BENCHMARKS.md`, not here).

mod common;
use common::{check_solution, moes_case};
use ehl::multigrid::MultigridOptions;
use ehl::{Method, SteadyOptions, SteadySolution, solve_steady};

fn solve_tol(m: f64, l: f64, n: usize, tolerance: f64) -> SteadySolution {
    let (c, lub) = moes_case(m, l);
    let opts = SteadyOptions {
        nodes: n,
        method: Method::Multigrid,
        fallback: false,
        multigrid: MultigridOptions {
            tolerance,
            max_cycles: 80,
            ..MultigridOptions::default()
        },
        ..SteadyOptions::default()
    };
    solve_steady(&c, &lub, &opts).unwrap_or_else(|e| panic!("M = {m}, L = {l}, N = {n}: {e}"))
}

/// Converges at the default tolerance without fallback, in at most `max_cycles` cycles.
fn pin_default(m: f64, l: f64, n: usize, max_cycles: usize) {
    let s = solve_tol(m, l, n, 1e-8);
    check_solution(&s);
    let i = &s.info;
    eprintln!(
        "M = {m}, L = {l}, N = {n}: levels {}, cycles {}, history {:?}",
        i.levels, i.cycles, i.residual_history
    );
    assert!(!i.fallback && i.converged && i.levels > 1);
    assert!(i.cycles <= max_cycles, "cycles {}", i.cycles);
    assert_eq!(i.residual_history.len(), i.cycles);
}

/// Converges to 1e-12 in at most `max_cycles` with a mean reduction per cycle below
/// `max_factor`. Returns the cycles.
fn pin_factor(m: f64, l: f64, n: usize, max_cycles: usize, max_factor: f64) -> usize {
    let s = solve_tol(m, l, n, 1e-12);
    check_solution(&s);
    let i = &s.info;
    eprintln!(
        "M = {m}, L = {l}, N = {n} to 1e-12: cycles {}, factor {:.3}, history {:?}",
        i.cycles, i.convergence_factor, i.residual_history
    );
    assert!(!i.fallback && i.converged);
    assert!(i.cycles <= max_cycles, "cycles {}", i.cycles);
    assert!(
        i.convergence_factor < max_factor,
        "factor {}",
        i.convergence_factor
    );
    i.cycles
}

#[test]
fn converges_across_the_map_at_257() {
    // Measured cycles: 1, 1, 0, 0, 1, 3, 4.
    for (m, l, c) in [
        (5.0, 5.0, 3),
        (20.0, 10.0, 4),
        (1.0, 10.0, 3),
        (0.5, 20.0, 2),
        (2.0, 20.0, 3),
        (5.0, 25.0, 5),
        (100.0, 5.0, 8),
    ] {
        pin_default(m, l, 257, c);
    }
}

#[test]
fn converges_in_the_piezoviscous_corner_at_1025() {
    // Measured cycles: 1, 1, 1, 1, 2, 1.
    for (m, l, c) in [
        (5.0, 5.0, 3),
        (20.0, 10.0, 3),
        (2.0, 15.0, 3),
        (5.0, 20.0, 3),
        (20.0, 20.0, 4),
        (5.0, 15.0, 3),
    ] {
        pin_default(m, l, 1025, c);
    }
}

#[test]
fn reduction_per_cycle() {
    // Measured: M = 5, L = 5, N = 257: 4 cycles, factor 0.023; M = 20, L = 10, N = 1025:
    // 4 cycles, factor 0.014.
    pin_factor(5.0, 5.0, 257, 12, 0.3);
    pin_factor(20.0, 10.0, 1025, 12, 0.3);
}

/// Work per unknown: the cycles after FMG at the default tolerance do not grow with N
/// (measured at M = 20, L = 10: 1 / 1 / 2 at N = 257 / 1025 / 4097), so the cost grows as a
/// cycle does, O(N log N). (To 1e-12 the cycle at N = 4097 slows to 0.7 per cycle once the
/// roughness guard is on: a known limit, see `BENCHMARKS.md`.)
#[test]
fn cycles_do_not_grow_with_n() {
    for n in [257, 1025, 4097] {
        pin_default(20.0, 10.0, n, 4);
    }
}

/// Converged to the discretisation error, not only to the residual tolerance: at M = 20,
/// L = 10 the change of h_c between the default tolerance (1e-8) and 3e-12 is below a
/// quarter of the discretisation error of h_c, estimated by Richardson from the grid with a
/// quarter of the intervals (`|h_c(N) − h_c(N/4)|/15`, second order as measured in
/// `grid_convergence.rs`). Measured ratios: 0.015, 0.010 and 0.16 at N = 1025, 4097 and
/// 16385, with 1, 3 and 2 cycles after FMG. At N = 16385 this needs the H₀ update to stay
/// out of the relaxation of the levels finer than 2049 nodes
/// (`MultigridOptions::h0_relax_max_nodes`): with it on every level the same tolerance
/// stopped at 80 times the discretisation error, in a slow mode (0.87 per cycle) that the
/// residual hardly sees.
#[test]
fn reaches_the_discretisation_error_at_fine_grids() {
    let mut coarse = solve_tol(20.0, 10.0, 257, 3e-12).summary_dimless.h_central;
    for (n, max_cycles) in [(1025, 2), (4097, 4), (16385, 3)] {
        let tight = solve_tol(20.0, 10.0, n, 3e-12).summary_dimless.h_central;
        let s = solve_tol(20.0, 10.0, n, 1e-8);
        check_solution(&s);
        let disc = (tight - coarse).abs() / 15.0;
        let alg = (s.summary_dimless.h_central - tight).abs();
        eprintln!(
            "N = {n}: cycles {}, algebraic {alg:.2e}, discretisation {disc:.2e}, ratio {:.3}",
            s.info.cycles,
            alg / disc
        );
        assert!(!s.info.retried && !s.info.fallback);
        assert!(s.info.cycles <= max_cycles, "cycles {}", s.info.cycles);
        assert!(alg < 0.25 * disc, "N = {n}: {alg:.2e} vs {disc:.2e}");
        coarse = tight;
    }
}

/// Where the first attempt (H₀ left to the coarse grids on the levels finer than 2049 nodes)
/// does not converge, the solve is repeated with the H₀ update on every level and says so.
/// Measured with the map's oil and steel (`newton_map.rs`) at M = 200, L = 25, N = 4097: the
/// first attempt stalls, the second converges in 15 cycles.
#[test]
fn a_failed_first_attempt_is_retried_with_h0_on_every_level() {
    let lub = ehl::Lubricant::new(
        0.04,
        ehl::Viscosity::Barus { alpha: 2.2e-8 },
        ehl::Density::Incompressible,
    )
    .unwrap();
    let c = ehl::LineContact::from_moes(200.0, 25.0, 0.02, 2.2e11, 0.04, 2.2e-8, 1.0).unwrap();
    let opts = SteadyOptions {
        nodes: 4097,
        fallback: false,
        ..SteadyOptions::default()
    };
    let s = solve_steady(&c, &lub, &opts).expect("converges on the second attempt");
    check_solution(&s);
    eprintln!("cycles {}, retried {}", s.info.cycles, s.info.retried);
    assert!(s.info.retried && s.info.converged && !s.info.fallback);
}

/// The same discrete problem: the multigrid and Newton agree to what the residual
/// tolerance 1e-8 allows (the condition of the discrete problem is large: the high-pressure
/// zone is a first-kind integral equation). Measured at M = 5, L = 5, N = 257: max |ΔP| =
/// 9.2e-6, Δh_c/h_c = 2.4e-5, Δh_min/h_min = 4.0e-5; tolerances 5e-5 in P and 1e-4 in the films,
/// against a discretisation error of ~1e-3 at this N.
#[test]
fn multigrid_agrees_with_newton() {
    let a = common::solve(5.0, 5.0, 257, Method::Multigrid, false);
    let b = common::solve(5.0, 5.0, 257, Method::Newton, false);
    let d = a
        .p_dimless
        .iter()
        .zip(&b.p_dimless)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    eprintln!(
        "max |ΔP| = {d:.3e}, Δh_c/h_c = {:.3e}, Δh_min/h_min = {:.3e}",
        a.summary.h_central / b.summary.h_central - 1.0,
        a.summary.h_min / b.summary.h_min - 1.0
    );
    assert!(d < 5e-5, "max |ΔP| = {d:.3e}");
    assert!((a.summary.h_central / b.summary.h_central - 1.0).abs() < 1e-4);
    assert!((a.summary.h_min / b.summary.h_min - 1.0).abs() < 1e-4);
}

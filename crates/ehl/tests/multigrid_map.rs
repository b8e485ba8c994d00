//! The Newton–multigrid solver (`Solver::Multigrid`, default options, no other solver behind
//! it) over the Moes map M ∈ [0.1, 1000] × L ∈ [0, 30], the grid order of the films on hard
//! cells and across the middle of the map, and the solver's own behaviour (Newton steps, multigrid cycles, work, residual
//! reduction) on the textbook case.
//!
//! Lubricant: the paper's oil and steel (η₀ = 0.0411 Pa·s, α = 2.42e-8 1/Pa, Barus,
//! incompressible, E′ = 219.8 GPa), R = 0.02 m, automatic domain; L = 0 is isoviscous. The
//! resolution of a grid is `ehl::derived::resolution` (16 intervals across the Hertz zone and
//! across the inlet length `√(2H)`).
//!
//! Figures as printed by `cargo test -p ehl --test multigrid_map -- --nocapture`. The fine
//! grids (N = 4097, 16385, and 65537 for M ≤ 200) are `#[ignore]` tests:
//! `cargo test -p ehl --test multigrid_map -- --ignored --nocapture --test-threads=1`
//! (measured on a shared 2-core machine: 4.6 minutes for 4097 and 16385, about 10 more for
//! 65537, timed with the example), or the example
//! `cargo run --release -p ehl --example multigrid_map -- 4097,16385`, which prints the same
//! map as a table.

mod common;
use common::check_solution;
use ehl::contact::paper_e_prime;
use ehl::derived::resolution;
use ehl::formulas::moes_h_central;
use ehl::{EhlError, LineContact, Lubricant, Solver, SteadyOptions, SteadySolution, Viscosity};

const MAP_M: [f64; 13] = [
    0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0,
];
const MAP_L: [f64; 7] = [0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0];

fn case(m: f64, l: f64) -> (LineContact, Lubricant) {
    let paper = Lubricant::paper();
    let lub = if l == 0.0 {
        Lubricant::new(paper.eta0, Viscosity::Constant, paper.density).expect("valid")
    } else {
        paper
    };
    let c = LineContact::from_moes(
        m,
        l,
        0.02,
        paper_e_prime(),
        paper.eta0,
        Lubricant::PAPER_ALPHA,
        1.0,
    )
    .expect("valid Moes point");
    (c, lub)
}

fn solve(m: f64, l: f64, n: usize) -> Result<SteadySolution, EhlError> {
    let (c, lub) = case(m, l);
    let opts = SteadyOptions::default()
        .with_nodes(n)
        .with_solver(Solver::Multigrid);
    ehl::solve_steady(&c, &lub, &opts)
}

/// Whether `n` nodes on the automatic domain resolve the contact at (M, L), judged from Moes'
/// central film as the solver's start does (the driver's domain and its resolution test).
fn resolved_a_priori(m: f64, l: f64, n: usize) -> bool {
    let (c, _) = case(m, l);
    let guess = std::f64::consts::PI * moes_h_central(m, l) / (8.0 * m);
    let domain = ehl::steady::auto_domain(guess, c.radius / c.hertz_half_width());
    resolution(domain, n, guess).adequate
}

/// What every converged multigrid solution must satisfy, on any grid: the solver that
/// produced it, finite profiles, P ≥ 0, a positive film, the load balance and the
/// tolerances met.
fn check_any_grid(s: &SteadySolution) {
    assert_eq!(s.solver, Solver::Multigrid);
    assert!(s.info.converged && s.info.levels > 1);
    assert!(s.info.residual <= 1e-8 && s.info.load_error.abs() <= 1e-8);
    let (pd, hd) = (s.p_dimless(), s.h_dimless());
    assert!(pd.iter().chain(&hd).all(|v| v.is_finite()));
    assert!(pd.iter().all(|&p| p >= 0.0), "negative pressure");
    assert!(hd.iter().all(|&h| h > 0.0), "non-positive film");
    assert!(s.summary.h_min > 0.0 && s.summary.h_central >= s.summary.h_min);
}

/// The ratio of the central film to Moes' formula where the grid resolves the contact
/// (Moes 1992; Venner & Lubrecht 2000, *Multilevel Methods in Lubrication*, §8). Tolerance:
/// M ≥ 2, the fit's quoted accuracy of a few per cent plus the grid error at N = 257 (< 2 %,
/// `grid_convergence.rs`): within 8 %; measured 0.97 … 1.062 (M = 5, L = 30). M ≤ 1: Moes'
/// rigid-isoviscous asymptote is 1.226× Martin's Reynolds-condition film, so 0.72 … 0.90
/// (as in `moes_map.rs`).
fn moes_band(m: f64) -> (f64, f64) {
    if m >= 2.0 { (0.92, 1.08) } else { (0.72, 0.90) }
}

/// Solves the map on `n` nodes; returns the cells that failed and the number that converged.
/// Every converged cell passes [`check_any_grid`], and where the grid resolves the solved
/// film also [`check_solution`] and the Moes band; a failure must be a typed solver error
/// carrying a finite residual.
fn map(n: usize, ms: &[f64], ls: &[f64]) -> (Vec<(f64, f64, EhlError)>, usize) {
    let mut failed = Vec::new();
    let mut ok = 0;
    let mut line = String::new();
    for &l in ls {
        line.clear();
        for &m in ms {
            match solve(m, l, n) {
                Ok(s) => {
                    check_any_grid(&s);
                    let ratio = s.scales.moes_film(s.summary.h_central) / moes_h_central(m, l);
                    if s.resolution.adequate {
                        check_solution(&s);
                        let (lo, hi) = moes_band(m);
                        assert!(
                            (lo..hi).contains(&ratio),
                            "N = {n}, M = {m}, L = {l}: h_c / Moes = {ratio}"
                        );
                    }
                    ok += 1;
                    line += &format!(
                        " {:>2}{}{:.3}",
                        s.info.iterations,
                        if s.resolution.adequate { '*' } else { ' ' },
                        ratio
                    );
                }
                Err(e) => {
                    match &e {
                        EhlError::NotConverged { residual, .. }
                        | EhlError::ViscosityOverflow { residual, .. } => {
                            assert!(residual.is_finite())
                        }
                        EhlError::Unresolved {
                            residual, nodes, ..
                        } => {
                            assert_eq!(*nodes, n);
                            assert!(residual.is_none_or(f64::is_finite));
                        }
                        other => panic!("N = {n}, M = {m}, L = {l}: untyped failure {other}"),
                    }
                    line += "    failed";
                    failed.push((m, l, e));
                }
            }
        }
        eprintln!("N = {n}, L = {l:>2}:{line}");
    }
    eprintln!(
        "N = {n}: {ok} of {} cells converged (cells: Newton steps, * where the grid resolves the \
         solved film, h_c / Moes)",
        ms.len() * ls.len()
    );
    (failed, ok)
}

/// The whole map on the two coarsest grids of the study. A cell may fail only where the grid
/// does not resolve the contact (16 intervals across the inlet length; high M on coarse
/// grids). Measured: 68 of 91 cells at N = 129 (every M ≤ 50), 78 of 91 at N = 257 (every
/// M ≤ 200, and M = 500 at L = 25, 30); every failure is on an unresolved grid and is
/// `NotConverged`.
#[test]
fn coarse_map_converges_wherever_the_grid_resolves() {
    for (n, m_all) in [(129usize, 50.0), (257, 200.0)] {
        let (failed, _) = map(n, &MAP_M, &MAP_L);
        for (m, l, e) in &failed {
            assert!(
                *m > m_all,
                "N = {n}: M = {m}, L = {l} no longer converges: {e}"
            );
            assert!(
                !resolved_a_priori(*m, *l, n),
                "N = {n}: M = {m}, L = {l} fails on a grid that resolves it: {e}"
            );
        }
    }
}

/// The hard corner at N = 4097: M = 100, 200, 1000 × L = 15, 25, 30, where the outlet
/// pressure spike is resolved by a node and the line search alone creeps by steps of ¹⁄₁₆ … ¼
/// (four of these nine cells stop after 40 Newton steps without the watchdog: `cargo run
/// --release -p ehl --example multigrid_map -- 4097 wd=0`). Every cell converges and passes
/// the checks of the map (the solution, and Moes' band where the grid resolves the film).
#[test]
fn hard_corner_converges_at_4097() {
    let (failed, ok) = map(4097, &[100.0, 200.0, 1000.0], &[15.0, 25.0, 30.0]);
    assert!(failed.is_empty(), "{failed:?}");
    assert_eq!(ok, 9);
}

/// The watchdog goes on past its steps while they converge fast. At M = 50, L = 30 on 2049
/// nodes the line search cuts the first Newton step to a sixteenth; from the full step the
/// watchdog takes six steps, one past its five, while each at least halves the merit, and the
/// state is kept. A watchdog stopped at five steps (`watchdog_fast_steps = 0`) is dropped there
/// instead, and the solve goes back to the line search's state. Measured: 9 Newton steps, the
/// watchdog's counted, against 14 with the watchdog stopped.
#[test]
fn the_watchdog_goes_on_while_it_converges_fast() {
    let (c, lub) = case(50.0, 30.0);
    let run = |fast: usize| {
        let mut opts = SteadyOptions::default()
            .with_nodes(2049)
            .with_solver(Solver::Multigrid);
        opts.multigrid.watchdog_fast_steps = fast;
        let s = ehl::solve_steady(&c, &lub, &opts).expect("converges");
        check_any_grid(&s);
        s
    };
    let defaults = SteadyOptions::default().multigrid;
    let (limit, fast) = (defaults.watchdog_steps, defaults.watchdog_fast_steps);
    let s = run(fast);
    let first = &s.info.steps[0];
    let stopped = run(0);
    let total = |s: &SteadySolution| s.info.iterations + s.info.watchdog_steps;
    eprintln!(
        "M = 50, L = 30, N = 2049: {} Newton steps (first step t = {}, its watchdog {} steps, kept {}); {} with the watchdog stopped at {limit}",
        total(&s),
        first.step_length,
        first.watchdog_steps,
        first.watchdog_kept,
        total(&stopped)
    );
    assert!(first.step_length < 1.0);
    assert!(first.watchdog_steps > limit && first.watchdog_steps <= limit + fast);
    assert!(first.watchdog_kept);
    assert!(total(&s) <= 10);
    assert!(total(&stopped) >= 13);
    assert!(
        stopped
            .info
            .steps
            .iter()
            .all(|st| st.watchdog_steps <= limit)
    );
}

/// Observed order `p = log₂(|f_{N/2} − f_{N/4}| / |f_N − f_{N/2}|)` of a film over a grid
/// sequence doubling the intervals (Roache 1998).
fn orders(f: &[f64]) -> Vec<f64> {
    f.windows(3)
        .map(|w| ((w[1] - w[0]) / (w[2] - w[1])).abs().log2())
        .collect()
}

/// The central and minimum film (Moes units) on the grids `ns`.
fn grid_study(m: f64, l: f64, ns: &[usize]) -> (Vec<f64>, Vec<f64>) {
    let (mut hc, mut hm) = (Vec::new(), Vec::new());
    for &n in ns {
        let s = solve(m, l, n).unwrap_or_else(|e| panic!("M = {m}, L = {l}, N = {n}: {e}"));
        check_any_grid(&s);
        hc.push(s.scales.moes_film(s.summary.h_central));
        hm.push(s.scales.moes_film(s.summary.h_min));
    }
    eprintln!(
        "M = {m}, L = {l}, N = {ns:?}: h_c {hc:.5?} (orders {:.2?}), h_min {hm:.5?} (orders {:.2?})",
        orders(&hc),
        orders(&hm)
    );
    (hc, hm)
}

/// A change of the minimum film below which it counts as settled on a grid sequence, relative
/// to the film. Below it the minimum film's changes follow where the outlet constriction falls
/// between the nodes rather than a trend in the grid.
const MIN_FILM_SETTLED: f64 = 5e-4;

/// Whether the minimum film settles over a grid sequence: on every three consecutive grids
/// its last change is below `tol` of the film, or has the sign of the one before and is
/// smaller by at least `2^order`.
fn settles(f: &[f64], order: f64, tol: f64) -> bool {
    f.windows(3).all(|w| {
        let (d1, d2) = (w[1] - w[0], w[2] - w[1]);
        d2.abs() <= tol * w[2].abs() || (d1 * d2 > 0.0 && d2.abs() <= d1.abs() * 0.5f64.powf(order))
    })
}

fn monotone(f: &[f64]) -> bool {
    let d: Vec<f64> = f.windows(2).map(|w| w[1] - w[0]).collect();
    d.iter().all(|&x| x > 0.0) || d.iter().all(|&x| x < 0.0)
}

/// Hard cells of the map — the isoviscous high-load corner M = 1000, L = 0, the
/// piezoviscous M = 200, L = 10 and the cam regime's M = 2, L = 25 — and the textbook
/// M = 20, L = 10: over a grid sequence the central film changes monotonically at the
/// observed order of the second-order discretisation, p ∈ [1.6, 2.4]. The minimum film sits
/// at the outlet constriction and, with the logarithmic face coefficient, is within a few
/// 1e-4 of its limit from the coarsest grid on, where the position of the constriction
/// between the nodes sets its last digits: it must settle ([`settles`]: each change below
/// [`MIN_FILM_SETTLED`] of the film, or shrinking at order ≥ 1.3). Measured (films in Moes
/// units):
/// - M = 1000, L = 0, N = 4097 / 8193 / 16385: h_c 0.61330 / 0.62331 / 0.62562, order 2.12
///   (Moes' formula: 0.658); h_min 0.49331 / 0.49917 / 0.49909, the last change 1.6e-4 of
///   the film. (At 2049 and 4097 nodes the grid does not resolve the inlet by the 16-interval
///   test.)
/// - M = 200, L = 10, N = 1025 / 2049 / 4097: h_c 3.95719 / 3.99690 / 4.00714, order 1.96;
///   h_min 2.99420 / 3.00013 / 2.99972, the last change 1.4e-4.
/// - M = 2, L = 25, N = 1025 / 2049 / 4097: h_c 11.33807 / 11.34064 / 11.34129, order 2.01;
///   h_min order 2.18.
/// - M = 20, L = 10, N = 513 / 1025 / 2049 / 4097: h_c orders 1.99, 1.99; h_min 3.97151 /
///   3.97227 / 3.97246 / 3.97253, orders 2.00, 1.55.
#[test]
fn films_converge_at_second_order_on_hard_cells() {
    for (m, l, ns) in [
        (1000.0, 0.0, &[4097usize, 8193, 16385][..]),
        (200.0, 10.0, &[1025, 2049, 4097][..]),
        (2.0, 25.0, &[1025, 2049, 4097][..]),
        (20.0, 10.0, &[513, 1025, 2049, 4097][..]),
    ] {
        let (hc, hm) = grid_study(m, l, ns);
        assert!(monotone(&hc), "M = {m}, L = {l}: h_c {hc:?}");
        for p in orders(&hc) {
            assert!(
                (1.6..2.4).contains(&p),
                "M = {m}, L = {l}: order of h_c {p}"
            );
        }
        assert!(
            settles(&hm, 1.3, MIN_FILM_SETTLED),
            "M = {m}, L = {l}: h_min {hm:?}"
        );
    }
}

/// The middle of the map, M = 5 … 100 × L = 0 … 30 (35 cells), on 513 / 1025 / 2049 nodes:
/// in every cell the central film changes monotonically at an observed order within
/// [1.8, 2.3] of the second-order discretisation; where the viscosity is piezoviscous
/// (L ≥ 5) the minimum film settles ([`settles`]: each change below [`MIN_FILM_SETTLED`] of
/// the film, or shrinking at order ≥ 1.2). Measured (`cargo run --release -p ehl --example
/// film_order_map -- 513,1025,2049 ms=5,10,20,50,100`, and this test's output):
/// central-film orders 1.93 … 2.16; the minimum film's change from 1025 to 2049 nodes at
/// most 8.3e-4 of the film (M = 100, L = 5, where it shrinks at order 3.3) and at most
/// 2.9e-4 in the cells where it does not shrink regularly (M = 50, L = 10; M = 100, L = 15).
/// At L = 0 the minimum film is not monotone at M = 50 and 100. Lighter loads converge less
/// regularly (`docs/steady.md`, "Grid convergence of the films over the map").
#[test]
fn films_converge_at_second_order_across_the_middle_of_the_map() {
    let mut worst = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for m in [5.0, 10.0, 20.0, 50.0, 100.0] {
        for l in MAP_L {
            let (hc, hm) = grid_study(m, l, &[513, 1025, 2049]);
            assert!(monotone(&hc), "M = {m}, L = {l}: h_c {hc:?}");
            let p = orders(&hc)[0];
            assert!(
                (1.8..=2.3).contains(&p),
                "M = {m}, L = {l}: order of h_c {p}"
            );
            worst = (worst.0.min(p), worst.1.max(p), worst.2);
            if l > 0.0 {
                assert!(
                    settles(&hm, 1.2, MIN_FILM_SETTLED),
                    "M = {m}, L = {l}: h_min {hm:?}"
                );
                worst.2 = worst.2.max(((hm[2] - hm[1]) / hm[2]).abs());
            }
        }
    }
    eprintln!(
        "h_c orders {:.2} … {:.2}; largest last change of h_min {:.1e} of the film",
        worst.0, worst.1, worst.2
    );
}

/// The solver's behaviour on the textbook case M = 20, L = 10 at N = 1025 (6 grids, FMG
/// start). Measured: 3 Newton steps on the finest grid, 4 multigrid cycles (FGMRES
/// iterations) in all, 71 work units (one FFT deflection on the finest grid each, FMG start
/// included), a geometric-mean residual reduction of 2.1e-4 per Newton step and a film error
/// estimate of 4.5e-10 (tolerance 1e-6); the residual after each Newton step 4.6e-4, 9.6e-8,
/// 2.1e-11. Pinned with margins: ≤ 6 Newton steps, ≤ 10 cycles, ≤ 150 work units,
/// a mean reduction ≤ 0.05 per Newton step, every step after the first reducing the
/// residual at least tenfold, and the film error estimate below the film tolerance.
#[test]
fn textbook_case_multigrid_behaviour() {
    let s = solve(20.0, 10.0, 1025).expect("solves");
    check_solution(&s);
    let i = &s.info;
    eprintln!(
        "M = 20, L = 10, N = 1025: {} grids, {} Newton steps, {} cycles, {:.0} work units, \
         residual history {:?}, convergence factor {:.3e}, film error {:.2e}",
        i.levels,
        i.iterations,
        i.cycles,
        i.work_units,
        i.residual_history
            .iter()
            .map(|r| format!("{r:.1e}"))
            .collect::<Vec<_>>(),
        i.convergence_factor,
        i.film_error
    );
    assert_eq!(i.nodes, 1025);
    assert!(i.levels >= 4, "{} grids", i.levels);
    assert!(i.iterations <= 6, "{} Newton steps", i.iterations);
    assert!(i.cycles <= 10, "{} cycles", i.cycles);
    assert!(i.work_units <= 150.0, "{} work units", i.work_units);
    assert!(
        i.convergence_factor <= 0.1,
        "factor {}",
        i.convergence_factor
    );
    assert!(i.film_error <= SteadyOptions::default().multigrid.film_tolerance);
    assert_eq!(i.residual_history.len(), i.iterations);
    assert_eq!(i.residual_history.last().copied(), Some(i.residual));
    // The step records agree with the history, and on this textbook cell every linear solve
    // reaches its tolerance and the last step is a full Newton step.
    assert_eq!(i.steps.len(), i.iterations);
    for (st, r) in i.steps.iter().zip(&i.residual_history) {
        assert_eq!(st.residual, *r);
        assert!(st.step_length > 0.0 && st.step_length <= 1.0, "{st:?}");
        assert!(st.krylov_iterations >= 1, "{st:?}");
        assert!(st.held >= 2, "{st:?}");
    }
    let last = i.steps.last().expect("at least one step");
    assert!(!last.merit_rose && last.step_length == 1.0, "{last:?}");
    assert!(
        i.steps
            .iter()
            .all(|st| st.linear_reduction <= SteadyOptions::default().multigrid.linear_tolerance),
        "{:?}",
        i.steps
    );
}

/// The whole map on fine grids, with the table the example prints; fails listing every cell
/// that does not converge (the cells of `docs/steady.md`). Run:
/// `cargo test -p ehl --test multigrid_map full_map_4097_16385 -- --ignored --nocapture`.
#[test]
#[ignore = "minutes: fine grids"]
fn full_map_4097_16385() {
    let mut all = Vec::new();
    for n in [4097usize, 16385] {
        let (failed, _) = map(n, &MAP_M, &MAP_L);
        all.extend(
            failed
                .into_iter()
                .map(|(m, l, e)| format!("N = {n}, M = {m}, L = {l}: {e}")),
        );
    }
    assert!(all.is_empty(), "not converged:\n{}", all.join("\n"));
}

/// The map at N = 65537 for M ≤ 200. Run:
/// `cargo test -p ehl --test multigrid_map full_map_65537 -- --ignored --nocapture`.
#[test]
#[ignore = "minutes: 65537 nodes"]
fn full_map_65537() {
    let (failed, _) = map(65537, &MAP_M[..11], &MAP_L);
    let all: Vec<String> = failed
        .into_iter()
        .map(|(m, l, e)| format!("M = {m}, L = {l}: {e}"))
        .collect();
    assert!(all.is_empty(), "not converged:\n{}", all.join("\n"));
}

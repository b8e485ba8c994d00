//! Newton–Raphson (`Solver::Newton`, `ehl::newton`) and the Newton–multigrid solver solve the same discrete
//! problem: at equal N, where both converge, they agree on P and H to solver tolerance.

use ehl::{
    Density, Domain, LineContact, Lubricant, Solver, SteadyOptions, Viscosity, solve_steady,
};

const E_PRIME: f64 = 2.2e11;
const ETA0: f64 = 0.04;
const ALPHA: f64 = 2.2e-8;

fn case(m: f64, l: f64, visc: Viscosity, dens: Density) -> (LineContact, Lubricant) {
    let c = LineContact::from_moes(m, l, 0.02, E_PRIME, ETA0, ALPHA, 1.0).unwrap();
    (c, Lubricant::new(ETA0, visc, dens).unwrap())
}

fn opts(nodes: usize, solver: Solver) -> SteadyOptions {
    let mut o = SteadyOptions::default();
    o.nodes = nodes;
    o.domain = Domain::Auto;
    o.solver = solver;
    o.multigrid.tolerance = 1e-12;
    o.multigrid.film_tolerance = 1e-9;
    o
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// Max-norm differences of P and H (relative to max P, max H) between the two methods.
fn compare(m: f64, l: f64, visc: Viscosity, dens: Density, nodes: usize) -> (f64, f64) {
    let (c, lub) = case(m, l, visc, dens);
    let mg = solve_steady(&c, &lub, &opts(nodes, Solver::Multigrid))
        .unwrap_or_else(|e| panic!("multigrid M={m} L={l} {visc:?} {dens:?}: {e}"));
    assert!(mg.info.levels > 1);
    let nw = solve_steady(&c, &lub, &opts(nodes, Solver::Newton))
        .unwrap_or_else(|e| panic!("newton M={m} L={l} {visc:?} {dens:?}: {e}"));
    assert_eq!(nw.info.levels, 1);
    let dp: Vec<f64> = mg
        .p_dimless()
        .iter()
        .zip(&nw.p_dimless())
        .map(|(a, b)| a - b)
        .collect();
    let dh: Vec<f64> = mg
        .h_dimless()
        .iter()
        .zip(&nw.h_dimless())
        .map(|(a, b)| a - b)
        .collect();
    let ep = max_abs(&dp) / max_abs(&mg.p_dimless());
    let eh = max_abs(&dh) / mg.h_dimless().iter().copied().fold(f64::INFINITY, f64::min);
    eprintln!(
        "M={m:<4} L={l:<4} N={nodes} {visc:?} {dens:?}: |ΔP|/Pmax {ep:.2e}, |ΔH|/Hmin {eh:.2e} \
         (multigrid {} cycles, Newton {} steps)",
        mg.info.cycles, nw.info.cycles
    );
    (ep, eh)
}

/// The tolerance of the agreement: both solvers stop at relative residual 1e-12; the
/// difference of the two solutions is of the order of the residual times the condition of
/// the discrete problem, the high-pressure zone being a first-kind integral equation
/// (measured: ≤ 1.2e-10, at M = 5, L = 5 near the outlet spike; at a residual of 1e-10 it is
/// 4.2e-10), far below the discretisation error (~1e-3 at these N).
const AGREE: f64 = 1e-7;

#[test]
fn agree_barus_incompressible() {
    let b = Viscosity::Barus { alpha: ALPHA };
    for (m, l, n) in [
        (5.0, 5.0, 513),
        (0.5, 20.0, 257),
        (1.0, 10.0, 257),
        (10.0, 10.0, 257),
    ] {
        let (ep, eh) = compare(m, l, b, Density::Incompressible, n);
        assert!(ep < AGREE && eh < AGREE, "M={m} L={l}: {ep:.2e} {eh:.2e}");
    }
}

#[test]
fn agree_roelands_and_dowson_higginson() {
    let r = Viscosity::Roelands { alpha: ALPHA };
    let b = Viscosity::Barus { alpha: ALPHA };
    for (m, l, v, d) in [
        (5.0, 5.0, r, Density::Incompressible),
        (1.0, 10.0, r, Density::DowsonHigginson),
        (5.0, 5.0, b, Density::DowsonHigginson),
        (0.5, 20.0, r, Density::DowsonHigginson),
    ] {
        let (ep, eh) = compare(m, l, v, d, 257);
        assert!(
            ep < AGREE && eh < AGREE,
            "M={m} L={l} {v:?} {d:?}: {ep:.2e} {eh:.2e}"
        );
    }
}

/// A failing Newton run is a typed error carrying the iterations and the residual.
#[test]
fn newton_failure_is_typed() {
    let (c, lub) = case(
        5.0,
        5.0,
        Viscosity::Barus { alpha: ALPHA },
        Density::Incompressible,
    );
    // 257 nodes resolve the contact, so the failure is the solver's own.
    let mut o = opts(257, Solver::Newton);
    o.multigrid.tolerance = 1e-30;
    match solve_steady(&c, &lub, &o) {
        Err(ehl::EhlError::NotConverged {
            cycles,
            residual,
            tolerance,
            ..
        }) => {
            assert_eq!(cycles, ehl::steady::NEWTON_MAX_ITERATIONS);
            assert!(residual.is_finite() && residual > 0.0 && tolerance == 1e-30);
        }
        other => panic!("expected NotConverged, got {other:?}"),
    }
}

//! The per-angle error estimate against the error itself.
//!
//! The estimate is the two-grid grid-convergence index with `F_s = 3`, `r = 2`, `p = 2`
//! (Roache 1994, *J. Fluids Eng.* 116, 405–413), which is `|f_N − f_{N/2}|`. For a
//! second-order scheme in its asymptotic range the error of `f_N` is `e_N ≈ |f_N − f_{N/2}|/3`,
//! and its difference from a reference on `4(N−1)+1` nodes is `e_N (1 − 1/16)`, so the
//! estimate is about 3.2 times the measured error and bounds it. Checked on part of the
//! paper's flat-follower event (41 angles in 0.5° steps from φ = −35°, the cycle's default
//! 513 nodes, flooded domains) against a run on 2049 nodes with the same steps. Differences
//! within four times the transient solver's film tolerance (1e-4 of the minimum film, for
//! each run) are the solvers' algebraic error and are not counted; the estimate must bound
//! the rest at ≥ 90 % of the films, at least 41 of them counted, with a median ratio to the
//! difference in [1.5, 12]. Measured: it bounds all 43 counted films (the 41 minimum films
//! and 2 central films; the other central films differ by less than the floor), median ratio
//! 3.37, near the 3.2 of a second-order scheme in its asymptotic range. On 257 nodes against
//! 1025 the central film's estimate (from 129 nodes) misses 17 of its 21 counted films: 129
//! nodes are not in the asymptotic range.

use cycle::{CycleOptions, run_history};
use ehl::{Lubricant, TransientOptions};
use valvetrain::{AngleGrid, FollowerKind, ValveTrain};

fn run(nodes: usize, estimate: bool) -> cycle::CycleResult {
    let train = ValveTrain::paper(FollowerKind::Flat);
    let step = 0.5f64;
    let grid = AngleGrid::new((-35f64).to_radians(), step.to_radians(), 41).unwrap();
    let history = train.contact_history(3000.0, &grid).unwrap();
    let opts = CycleOptions {
        step_deg: step,
        ehl: TransientOptions::default().with_nodes(nodes),
        quasi_steady: false,
        error_estimate: estimate,
        ..CycleOptions::default()
    };
    run_history(history, &Lubricant::paper(), &opts, &|_| {}).expect("cycle")
}

#[test]
fn the_estimate_bounds_the_error_against_a_finer_grid() {
    let coarse = run(513, true);
    let fine = run(2049, false);
    assert_eq!(coarse.rows.len(), fine.rows.len());
    // Each run's films are converged to its film tolerance (a fraction of the minimum film):
    // twice it for the two runs, and a factor 2 of margin.
    let floor = 4.0 * TransientOptions::default().multigrid.film_tolerance;
    let mut ratios = Vec::new();
    let mut bounded = 0;
    let mut total = 0;
    for (c, f) in coarse.rows.iter().zip(&fine.rows) {
        assert_eq!(c.theta_deg, f.theta_deg);
        let e = c.transient_error.expect("an estimate at every angle");
        for (est, actual) in [
            (e.h_min_m, (c.transient.h_min - f.transient.h_min).abs()),
            (
                e.h_central_m,
                (c.transient.h_central - f.transient.h_central).abs(),
            ),
        ] {
            // Differences within the two runs' film tolerances are the solvers' algebraic
            // error, not the grid's: they are not counted.
            if actual <= floor * f.transient.h_min {
                continue;
            }
            total += 1;
            if est >= actual {
                bounded += 1;
            }
            ratios.push(est / actual);
        }
    }
    ratios.sort_by(f64::total_cmp);
    let median = ratios[ratios.len() / 2];
    eprintln!(
        "the estimate bounds the error at {bounded} of {total} films above the solvers' tolerance; median estimate / error {median:.2}"
    );
    assert!(total >= 41, "{total} films above the solvers' tolerance");
    assert!(
        bounded as f64 >= 0.9 * total as f64,
        "the estimate bounds the error at {bounded} of {total} films"
    );
    assert!(
        (1.5..=12.0).contains(&median),
        "median estimate / error = {median}"
    );
}

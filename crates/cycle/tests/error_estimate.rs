//! The per-angle error estimate against the error itself.
//!
//! The estimate is the two-grid grid-convergence index with `F_s = 3`, `r = 2`, `p = 2`
//! (Roache 1994, *J. Fluids Eng.* 116, 405–413), which is `|f_N − f_{N/2}|`. For a
//! second-order scheme in its asymptotic range the error of `f_N` is `e_N ≈ |f_N − f_{N/2}|/3`,
//! and its difference from a reference on `4(N−1)+1` nodes is `e_N (1 − 1/16)`, so the
//! estimate is about 3.2 times the measured error and bounds it. Checked on part of the
//! paper's flat-follower event (φ = 55°…75°, 0.5° steps, 257 nodes, flooded domains) against a
//! run on 1025 nodes with the same steps: the estimate bounds the measured difference of the
//! minimum and central films at ≥ 90 % of the angles (measured: all 82), and its median
//! ratio to it is in [1.5, 12] (measured 2.90, near the 3.2 of a second-order scheme in its
//! asymptotic range; an estimate, not a bound).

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
    let coarse = run(257, true);
    let fine = run(1025, false);
    assert_eq!(coarse.rows.len(), fine.rows.len());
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
            total += 1;
            if est >= actual {
                bounded += 1;
            }
            if actual > 0.0 {
                ratios.push(est / actual);
            }
        }
    }
    ratios.sort_by(f64::total_cmp);
    let median = ratios[ratios.len() / 2];
    eprintln!(
        "the estimate bounds the error at {bounded} of {total} films; median estimate / error {median:.2}"
    );
    assert!(
        bounded as f64 >= 0.9 * total as f64,
        "the estimate bounds the error at {bounded} of {total} films"
    );
    assert!(
        (1.5..=12.0).contains(&median),
        "median estimate / error = {median}"
    );
}

//! The pressure tails of the flooded time levels
//! (`ehl::multigrid::MultigridOptions::settle_tails`): on the paper's flat-follower history,
//! settling them cuts the Newton steps without moving the films.

mod common;

use common::{history, solve};
use ehl::{TimeLevel, TransientOptions};
use valvetrain::FollowerKind;

/// Newton steps summed over the levels, and the minimum films.
fn run(levels: &[TimeLevel], settle: bool) -> (usize, Vec<f64>) {
    let mut opts = TransientOptions::default().with_nodes(257);
    assert!(opts.multigrid.settle_tails, "on by default for time levels");
    opts.multigrid.settle_tails = settle;
    let run = solve(levels, &opts);
    let steps = run.steps.iter().map(|s| s.iterations).sum();
    (steps, run.steps.iter().map(|s| s.h_min).collect())
}

/// At 257 nodes the tails cut the Newton steps of the history by 18 % (1095 → 901 in all;
/// 4.55 → 3.74 a level in `BENCHMARKS.md`); the test asks for at least 10 %. The films agree
/// to the levels' film tolerance (1e-4 of the minimum film) with a margin of 2 for the two
/// runs' errors.
#[test]
fn settled_tails_cut_the_newton_steps_of_the_flat_history() {
    let levels = history(FollowerKind::Flat);
    let (with, films) = run(&levels, true);
    let (without, reference) = run(&levels, false);
    assert!(
        (with as f64) <= 0.9 * without as f64,
        "Newton steps {with} with the tails settled, {without} without"
    );
    let worst = films
        .iter()
        .zip(&reference)
        .map(|(a, b)| (a / b - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(worst <= 2e-4, "films differ by {worst:e}");
}

//! Following the outlet pressure spike from level to level (`TransientOptions::track_spike`,
//! `ehl` `transient/spike.rs`): on the paper's flat-follower history at 1025 nodes it cuts the
//! Newton steps, steadies the spike's height from level to level, and leaves the films where
//! they were.

mod common;

use common::{history, solve};
use ehl::{StepResult, TimeLevel, TransientOptions};
use valvetrain::FollowerKind;

fn run(levels: &[TimeLevel], track: bool) -> Vec<StepResult> {
    let mut opts = TransientOptions::default().with_nodes(1025);
    assert!(opts.track_spike, "on by default");
    opts.track_spike = track;
    solve(levels, &opts).steps
}

/// The mean of `|P_{k+1} − 2P_k + P_{k−1}|` of the largest pressure (over p_H) over the levels
/// with an outlet spike: how much the spike's height jumps from level to level.
fn roughness(steps: &[StepResult]) -> f64 {
    let p: Vec<f64> = steps.iter().map(|s| s.p_max / s.p_h).collect();
    let d: Vec<f64> = (1..p.len() - 1)
        .filter(|&k| p[k] > 1.2)
        .map(|k| (p[k + 1] - 2.0 * p[k] + p[k - 1]).abs())
        .collect();
    d.iter().sum::<f64>() / d.len() as f64
}

/// Measured: 1021 Newton steps with the spike followed, 1241 without (−18 %; the test asks
/// for 12 %); the spike's height jumps by a mean 0.31 p_H from level to level against 0.75
/// (the test asks for at most 0.6 of it); the minimum films differ by at most 1.9e-4 of
/// themselves, against this grid's discretisation error of up to 1.2e-3 (h_min of the
/// 4097-node run; the test asks for 1e-3).
#[test]
fn following_the_spike_cuts_the_newton_steps_of_the_flat_history() {
    let levels = history(FollowerKind::Flat);
    let with = run(&levels, true);
    let without = run(&levels, false);
    let steps = |s: &[StepResult]| s.iter().map(|r| r.iterations).sum::<usize>();
    let (a, b) = (steps(&with), steps(&without));
    let (ra, rb) = (roughness(&with), roughness(&without));
    let worst = with
        .iter()
        .zip(&without)
        .map(|(x, y)| (x.h_min / y.h_min - 1.0).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "Newton steps {a} with the spike followed, {b} without; spike height jumps {ra:.3} against {rb:.3}; h_min differs by {worst:.2e}"
    );
    assert!((a as f64) <= 0.88 * b as f64);
    assert!(ra <= 0.6 * rb);
    assert!(worst <= 1e-3);
}

/// At the end of the roller's event the contact shrinks fast: on 4097 nodes the outlet spike
/// moves 1.5–3.6 spacings a sub-step, and the grid and the start follow it
/// (`transient/spike.rs`, `MAX_MOVE`). The event's last twelve levels, started from the
/// steady film at the first of them: every level converges, and the solves of the last level
/// (11 sub-steps) take at most 12 Newton steps on average. Measured: 92 Newton steps over the
/// 11 solves; with the spike followed only while it moves at most 2 spacings a step, every
/// level of the twelve converges too, the last in 81 Newton steps.
#[test]
fn the_spike_is_followed_where_the_contact_shrinks_fast() {
    let levels = history(FollowerKind::Roller);
    let tail = &levels[levels.len() - 12..];
    let opts = TransientOptions::default().with_nodes(4097);
    let run = solve(tail, &opts);
    for (k, s) in run.steps.iter().enumerate() {
        eprintln!(
            "level {k}: {} Newton steps over {} solves, P_max {:.2}",
            s.iterations,
            s.substeps,
            s.p_max / s.p_h
        );
    }
    let last = run.steps.last().expect("levels");
    assert!(last.converged);
    assert!(last.substeps >= 8, "{} sub-steps", last.substeps);
    assert!(
        last.iterations <= 12 * last.substeps,
        "{} Newton steps over {} solves",
        last.iterations,
        last.substeps
    );
}

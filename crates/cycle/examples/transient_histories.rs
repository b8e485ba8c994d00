//! The transient solver through the paper study's own contact histories (flat and roller
//! followers at 3000 rpm, the cycle's default step over the lift event), per grid: whether
//! every time level converges, the levels reached in internal sub-steps and the solves they
//! took, the Newton steps and multigrid cycles per level (mean and largest, sub-steps
//! included), the largest residual and film error, and the wall time per level.
//!
//! `cargo run --release -p cycle --example transient_histories -- [N,N,…] [XA,XB] [key=value …]`
//! (default `257,1025,4097` on the transient's default, flooded domain; `XA,XB` fixes the domain
//! in half-widths). Options of the levels' Newton–multigrid solver (`ehl::MultigridOptions`):
//! `reuse=` (the merit below which a Newton step keeps the previous step's preconditioner, 0
//! for never), `wd=` and `wdx=` (the watchdog's Newton steps, and those it may take past them
//! while they converge fast) and `tails=0` (no settling of the pressure tails before each
//! Newton step), `track=0` (the grid and the start do not follow an outlet spike,
//! `ehl::TransientOptions::track_spike`); `levels=1` prints after the table, for each history and grid, the Newton
//! steps per solve (sub-steps included), the mean Newton steps of the levels solved in one
//! step with and without an outlet pressure spike (largest pressure above or below 1.2 p_H),
//! and every level as `index:steps/solves:P_max` (`P_max` the largest pressure over p_H).
//! `step=` sets the angle step (degrees, 0.5 by default) and `sub=` the relative change per
//! internal sub-step (`ehl::TransientOptions::max_substep_change`, 0.1 by default);
//! `against=S` solves each history and grid a second time with sub-steps of `S` and prints,
//! after the table, how far the first run's minimum and central films lie from the second's:
//! at the first `first=K` levels of the event (8 by default), where the contact changes
//! fastest, one by one with the second run's minimum film, and over the rest as the largest
//! and median relative difference. `growth=` sets the film growth, over the time the
//! lubricant takes to cross a half-width, above which a level's flooded domain spans the
//! gap's whole range (`ehl::TransientOptions::growth_per_transit`, 0.02 by default; 0 holds
//! the wide domain wherever the film grows).

use cycle::{CycleOptions, angle_grid};
use ehl::{Lubricant, TimeLevel, TransientOptions};
use std::time::Instant;
use valvetrain::{FollowerKind, ValveTrain};

fn history(kind: FollowerKind, step_deg: f64) -> Vec<TimeLevel> {
    let train = ValveTrain::paper(kind);
    let opts = CycleOptions::default();
    let grid = angle_grid(&train, step_deg).expect("grid");
    let h = train.contact_history(opts.rpm, &grid).expect("history");
    cycle::time_levels(&h).0
}

fn main() {
    let mut multigrid = TransientOptions::default().multigrid;
    let mut positional = Vec::new();
    let mut show_levels = false;
    let mut track_spike = TransientOptions::default().track_spike;
    let mut max_substep_change = TransientOptions::default().max_substep_change;
    let mut against: Option<f64> = None;
    let mut step_deg = CycleOptions::default().step_deg;
    let mut first = 8;
    let mut growth_per_transit = TransientOptions::default().growth_per_transit;
    for a in std::env::args().skip(1) {
        match a.split_once('=') {
            Some((k, v)) => match k {
                "reuse" => multigrid.preconditioner_reuse = v.parse().expect("number"),
                "wd" => multigrid.watchdog_steps = v.parse().expect("count"),
                "wdx" => multigrid.watchdog_fast_steps = v.parse().expect("count"),
                "tails" => multigrid.settle_tails = v != "0",
                "levels" => show_levels = v != "0",
                "track" => track_spike = v != "0",
                "sub" => max_substep_change = v.parse().expect("number"),
                "against" => against = Some(v.parse().expect("number")),
                "step" => step_deg = v.parse().expect("degrees"),
                "first" => first = v.parse().expect("count"),
                "growth" => growth_per_transit = v.parse().expect("number"),
                _ => panic!("unknown option {k}"),
            },
            None => positional.push(a),
        }
    }
    let grids: Vec<usize> = positional
        .first()
        .map(|a| a.split(',').map(|x| x.parse().expect("nodes")).collect())
        .unwrap_or_else(|| vec![257, 1025, 4097]);
    let domain = positional.get(1).map(|a| {
        let (x, y) = a.split_once(',').expect("XA,XB");
        (x.parse::<f64>().expect("XA"), y.parse::<f64>().expect("XB"))
    });
    let lub = Lubricant::paper();
    let e = ehl::contact::paper_e_prime();
    println!(
        "| follower | N | levels | converged | sub-stepped levels (solves) | Newton steps mean / max | cycles mean / max | max residual | max film error | ms per level |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    let mut level_lines = Vec::new();
    for kind in [FollowerKind::Flat, FollowerKind::Roller] {
        let levels = history(kind, step_deg);
        for &n in &grids {
            let mut opts = TransientOptions::default().with_nodes(n);
            opts.multigrid = multigrid;
            opts.track_spike = track_spike;
            opts.max_substep_change = max_substep_change;
            opts.growth_per_transit = growth_per_transit;
            if let Some((xa, xb)) = domain {
                opts = opts.with_domain(xa, xb);
            }
            let t = Instant::now();
            let out = ehl::solve_transient(&levels, e, &lub, &opts);
            let dt = t.elapsed().as_secs_f64();
            let (run, failed) = match out {
                Ok(r) => (r, None),
                Err(e) => (e.run, Some(e.source)),
            };
            let s = &run.steps[1.min(run.steps.len())..];
            let mean = |f: &dyn Fn(&ehl::StepResult) -> f64| {
                s.iter().map(f).sum::<f64>() / s.len().max(1) as f64
            };
            let max = |f: &dyn Fn(&ehl::StepResult) -> f64| s.iter().map(f).fold(0.0, f64::max);
            println!(
                "| {kind:?} | {n} | {} / {} | {} | {} ({}) | {:.2} / {} | {:.2} / {} | {:.1e} | {:.1e} | {:.2} |",
                run.steps.len(),
                levels.len(),
                match &failed {
                    None => "all".to_string(),
                    Some(e) => format!("failed: {e}"),
                },
                s.iter().filter(|r| r.substeps > 1).count(),
                s.iter()
                    .filter(|r| r.substeps > 1)
                    .map(|r| r.substeps)
                    .sum::<usize>(),
                mean(&|r| r.iterations as f64),
                max(&|r| r.iterations as f64),
                mean(&|r| r.cycles as f64),
                max(&|r| r.cycles as f64),
                max(&|r| r.residual),
                max(&|r| r.film_error),
                1e3 * dt / run.steps.len().max(1) as f64
            );
            if let Some(sub) = against {
                let mut ref_opts = opts.clone();
                ref_opts.max_substep_change = sub;
                let reference = ehl::solve_transient(&levels, e, &lub, &ref_opts);
                level_lines.push(match reference {
                    Ok(r) => substep_differences(kind, n, sub, &run.steps, &r.steps, first),
                    Err(e) => format!(
                        "{kind:?}, N = {n}: sub-steps of {sub}: failed: {}",
                        e.source
                    ),
                });
            }
            if show_levels {
                let steps: usize = s.iter().map(|r| r.iterations).sum();
                let solves: usize = s.iter().map(|r| r.substeps.max(1)).sum();
                let each: Vec<String> = s
                    .iter()
                    .enumerate()
                    .map(|(i, r)| {
                        format!(
                            "{}:{}/{}:{:.1}",
                            i + 1,
                            r.iterations,
                            r.substeps.max(1),
                            r.p_max / r.p_h
                        )
                    })
                    .collect();
                // Levels reached in one solve, with and without a spike.
                let mean_of = |spike: bool| {
                    let v: Vec<f64> = s
                        .iter()
                        .filter(|r| r.substeps <= 1 && (r.p_max > 1.2 * r.p_h) == spike)
                        .map(|r| r.iterations as f64)
                        .collect();
                    (v.iter().sum::<f64>() / v.len().max(1) as f64, v.len())
                };
                let ((with, nw), (without, nwo)) = (mean_of(true), mean_of(false));
                level_lines.push(format!(
                    "{kind:?}, N = {n}: {steps} Newton steps over {solves} solves ({:.2} a solve); levels of one solve: {with:.2} Newton steps over {nw} levels with P_max > 1.2, {without:.2} over {nwo} without\n{}",
                    steps as f64 / solves.max(1) as f64,
                    each.join(" ")
                ));
            }
        }
    }
    for l in &level_lines {
        println!("\n{l}");
    }
}

/// The first levels' relative differences of the minimum and central film between a run and
/// its reference with other sub-steps, one by one, then the largest and median over the rest
/// (the steady start, level 0, excluded).
fn substep_differences(
    kind: FollowerKind,
    n: usize,
    sub: f64,
    run: &[ehl::StepResult],
    reference: &[ehl::StepResult],
    first: usize,
) -> String {
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    let mut out =
        format!("{kind:?}, N = {n}: h_min / h_c against sub-steps of {sub}, levels 1 to {first}:");
    let pairs: Vec<(f64, f64)> = run
        .iter()
        .zip(reference)
        .skip(1)
        .map(|(a, b)| (rel(a.h_min, b.h_min), rel(a.h_central, b.h_central)))
        .collect();
    for (m, c) in pairs.iter().take(first) {
        out += &format!(" {m:.1e}/{c:.1e}");
    }
    let films: Vec<String> = reference
        .iter()
        .skip(1)
        .take(first)
        .map(|r| format!("{:.2}", r.h_min * 1e6))
        .collect();
    out += &format!(" (their reference h_min {} µm)", films.join(", "));
    let rest = pairs.get(first..).unwrap_or(&[]);
    let stats = |f: &dyn Fn(&(f64, f64)) -> f64| {
        let mut v: Vec<f64> = rest.iter().map(f).collect();
        v.sort_by(f64::total_cmp);
        match v.last() {
            Some(max) => format!("largest {max:.1e}, median {:.1e}", v[v.len() / 2]),
            None => "none".to_string(),
        }
    };
    out += &format!(
        "; levels {} to {}: h_min {}, h_c {}",
        first + 1,
        pairs.len(),
        stats(&|p| p.0),
        stats(&|p| p.1)
    );
    out
}

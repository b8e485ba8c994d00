//! Convergence study of the cam-cycle resolution (`docs/cycle.md`): the paper's flat and
//! roller followers at 3000 rpm, each run set beside a reference with a domain `2×` wider
//! (each level's flooded domain scaled by 2), 4× the nodes, half the angle step and half the
//! relative change per internal sub-step (`ehl::TransientOptions::max_substep_change`). For the
//! transient minimum and central films it prints the median and the largest relative
//! difference over the angles both runs share, the thinnest film of the event and the wall
//! time of the transient run.
//!
//! `cargo run --release -p cycle --example convergence -- [NODES:STEP[:SCALE],…] [F:G:S]`
//! (default `257:0.25,513:0.25,1025:0.25`; `SCALE` multiplies each level's domain). The
//! reference has `F` times the grid intervals, `1/G` times the step and the sub-steps' change,
//! and `S` times the domain (default `4:2:2`).

use cycle::{CycleOptions, run_cycle};
use ehl::Lubricant;
use std::collections::HashMap;
use std::time::Instant;
use valvetrain::{FollowerKind, ValveTrain};

/// One run: transient (h_min, h_c) keyed by the angle in millidegrees, and the wall time.
struct Run {
    films: HashMap<i64, (f64, f64)>,
    thinnest: (f64, f64),
    seconds: f64,
}

fn run(kind: FollowerKind, nodes: usize, step_deg: f64, scale: f64, substep: f64) -> Run {
    let mut opts = CycleOptions {
        step_deg,
        quasi_steady: false,
        error_estimate: false,
        ..CycleOptions::default()
    };
    opts.ehl.nodes = nodes;
    opts.ehl.max_substep_change = substep;
    // One factor per level (more than any run has).
    opts.ehl.grid_scale = vec![scale; 1 << 16];
    let t = Instant::now();
    let r = match run_cycle(&ValveTrain::paper(kind), &Lubricant::paper(), &opts) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{kind:?} at {nodes} nodes, {step_deg}°, domain ×{scale}: {e}");
            std::process::exit(1);
        }
    };
    let seconds = t.elapsed().as_secs_f64();
    let films = r
        .rows
        .iter()
        .map(|row| {
            let key = (row.phi_deg * 1000.0).round() as i64;
            (key, (row.transient.h_min, row.transient.h_central))
        })
        .collect();
    let min = r.min_transient().expect("rows");
    Run {
        films,
        thinnest: (min.transient.h_min, min.phi_deg),
        seconds,
    }
}

/// Median and largest relative difference of `a` against `reference` over shared angles, the
/// count of those angles and the angle φ (deg) of the largest.
fn differences(a: &Run, reference: &Run, pick: fn(&(f64, f64)) -> f64) -> (f64, f64, usize, f64) {
    let mut d: Vec<(f64, i64)> = a
        .films
        .iter()
        .filter_map(|(k, v)| {
            reference
                .films
                .get(k)
                .map(|r| ((pick(v) / pick(r) - 1.0).abs(), *k))
        })
        .collect();
    d.sort_by(|x, y| x.0.total_cmp(&y.0));
    let at = d.last().map_or(f64::NAN, |v| v.1 as f64 / 1000.0);
    let over: Vec<String> = d
        .iter()
        .filter(|v| v.0 > 0.05)
        .map(|v| format!("{:.2}", v.1 as f64 / 1000.0))
        .collect();
    if !over.is_empty() {
        eprintln!("angles over 5 %: {}", over.join(" "));
    }
    let d: Vec<f64> = d.into_iter().map(|v| v.0).collect();
    let n = d.len();
    let median = if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        d[n / 2]
    } else {
        0.5 * (d[n / 2 - 1] + d[n / 2])
    };
    (median, d.last().copied().unwrap_or(f64::NAN), n, at)
}

fn parse(spec: &str) -> (usize, f64, f64) {
    let parts: Vec<&str> = spec.split(':').collect();
    let nodes = parts[0].parse().expect("NODES");
    let step = parts.get(1).map_or(0.25, |s| s.parse().expect("STEP"));
    let scale = parts.get(2).map_or(1.0, |s| s.parse().expect("SCALE"));
    (nodes, step, scale)
}

fn main() {
    let specs: Vec<(usize, f64, f64)> = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "257:0.25,513:0.25,1025:0.25".into())
        .split(',')
        .map(parse)
        .collect();
    // The reference: nodes ×4 (intervals), step ÷2, domain ×2, or `NODES:STEP:SCALE` factors.
    let reference = std::env::args().nth(2).map_or((4, 2.0, 2.0), |s| {
        let (n, st, sc) = parse(&s);
        (n, st, sc)
    });
    println!(
        "| follower | nodes / step / domain | reference | angles | h_min median / max at φ | h_c median / max | thinnest h_min (µm) at φ | reference thinnest | time (s) |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    // The internal sub-steps are refined with the angle step.
    let substep = ehl::TransientOptions::default().max_substep_change;
    for kind in [FollowerKind::Flat, FollowerKind::Roller] {
        for &(nodes, step, scale) in &specs {
            let (rn, rs, rx) = (
                reference.0 * (nodes - 1) + 1,
                step / reference.1,
                reference.2 * scale,
            );
            let a = run(kind, nodes, step, scale, substep);
            let r = run(kind, rn, rs, rx, substep / reference.1);
            let (hm, hx, count, hat) = differences(&a, &r, |v| v.0);
            let (cm, cx, _, _) = differences(&a, &r, |v| v.1);
            println!(
                "| {kind:?} | {nodes} / {step}° / ×{scale} | {rn} / {rs}° / ×{rx} | {count} | {:.2} % / {:.2} % at {hat:.2}° | {:.2} % / {:.2} % | {:.4} at {:.2}° | {:.4} at {:.2}° | {:.2} |",
                100.0 * hm,
                100.0 * hx,
                100.0 * cm,
                100.0 * cx,
                a.thinnest.0 * 1e6,
                a.thinnest.1,
                r.thinnest.0 * 1e6,
                r.thinnest.1,
                a.seconds,
            );
        }
    }
}

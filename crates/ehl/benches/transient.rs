//! Transient solver cost (`ehl::solve_transient`, default options: BDF2, flooded domain at
//! every level, the Newton–multigrid solver per level) on a cam-like contact history, per
//! time level, at N = 257 … 4097.
//!
//! The history is synthesised and smooth, cam-like rather than a follower's own (the paper's
//! histories come from `valvetrain`: `cargo run --release -p cycle --example
//! transient_histories`): over T = 6.67 ms (120° of cam) in 121 levels (1°),
//! the load per length rises from 2e4 to 2e5 N/m and back (`w = 2e4 + 1.8e5 sin²(πt/T)`), the
//! reduced radius falls from 20 mm to 5 mm at the nose (`R = 0.02 − 0.015 sin²(πt/T)`) and
//! the entrainment speed reverses at mid-event (`u_e = 4 cos(πt/T) + 0.5` m/s, zero at
//! t ≈ 0.54 T), with pure rolling. Paper oil (Barus) and steel.
//!
//! `cargo bench -p ehl --bench transient`. Criterion times the whole history (steady start
//! included); the throughput is in time levels, so criterion's `thrpt` is levels per second,
//! whose inverse is the time per level. Before timing, the history is solved once and the
//! levels reached in internal sub-steps (with the sub-steps they took), the Newton steps and
//! multigrid cycles per level (mean and largest, sub-steps included) and the largest residual
//! are printed.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use ehl::{Lubricant, TimeLevel, TransientOptions, contact, solve_transient};
use std::hint::black_box;
use std::time::{Duration, Instant};

/// The cam-like history above, `levels` levels over the event.
fn cam_history(levels: usize) -> Vec<TimeLevel> {
    let period = 120.0 / (3000.0 / 60.0 * 360.0);
    (0..levels)
        .map(|k| {
            let t = period * k as f64 / (levels - 1) as f64;
            let s = (std::f64::consts::PI * t / period).sin().powi(2);
            TimeLevel {
                t,
                load_per_length: 2e4 + 1.8e5 * s,
                radius: 0.02 - 0.015 * s,
                u_e: 4.0 * (std::f64::consts::PI * t / period).cos() + 0.5,
                u_s: 0.0,
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let lub = Lubricant::paper();
    let ep = contact::paper_e_prime();
    let hist = cam_history(121);
    let mut g = c.benchmark_group("transient");
    for &n in &[257usize, 513, 1025, 2049, 4097] {
        let opts = TransientOptions::default().with_nodes(n);
        let t = Instant::now();
        let run = solve_transient(&hist, ep, &lub, &opts).expect("the cam history solves");
        let wall = t.elapsed().as_secs_f64();
        let s = &run.steps[1..];
        let mean =
            |f: &dyn Fn(&ehl::StepResult) -> f64| s.iter().map(f).sum::<f64>() / s.len() as f64;
        let max = |f: &dyn Fn(&ehl::StepResult) -> f64| s.iter().map(f).fold(0.0, f64::max);
        eprintln!(
            "transient/cam_history/{n}: {} levels, all converged {}, {} reached in {} sub-steps, Newton steps per level {:.2} (max {}), cycles per level {:.2} (max {}), max residual {:.1e}, one run {:.1} ms ({:.3} ms per level)",
            run.steps.len(),
            run.steps.iter().all(|r| r.converged),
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
            wall * 1e3,
            wall * 1e3 / run.steps.len() as f64
        );
        g.throughput(Throughput::Elements(hist.len() as u64));
        g.bench_with_input(BenchmarkId::new("cam_history", n), &n, |b, _| {
            b.iter(|| black_box(solve_transient(black_box(&hist), ep, &lub, &opts).is_ok()))
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);

//! Steady solve (`ehl::solve_steady`, default options: the Newton–multigrid solver with its
//! full-multigrid start, `Solver::Multigrid`) at the textbook case M = 20, L = 10 on
//! N = 257 … 16385 nodes, and at the cam-regime case M = 1, L = 15 and the moderate case
//! M = 5, L = 5 on N = 257 … 16385.
//!
//! `cargo bench -p ehl --bench steady`. Each point's throughput is in nodes, so criterion
//! prints `thrpt` in nodes per second next to the time: its inverse is the time per node,
//! which stays flat for an O(N) solver and grows as log N for O(N log N). Before timing,
//! each case is solved once and what the solver did is printed: grids, Newton steps and
//! multigrid cycles on the finest grid, work units (one FFT deflection on the finest grid,
//! FMG start included) and the residual.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use ehl::contact::paper_e_prime;
use ehl::{LineContact, Lubricant, SteadyOptions};
use std::hint::black_box;
use std::time::{Duration, Instant};

fn case(m: f64, l: f64) -> (LineContact, Lubricant) {
    let lub = Lubricant::paper();
    let c = LineContact::from_moes(
        m,
        l,
        0.02,
        paper_e_prime(),
        lub.eta0,
        Lubricant::PAPER_ALPHA,
        1.0,
    )
    .expect("valid Moes point");
    (c, lub)
}

fn steady(c: &mut Criterion) {
    let mut g = c.benchmark_group("steady");
    let cases: [(&str, f64, f64, &[usize]); 3] = [
        (
            "M20_L10",
            20.0,
            10.0,
            &[257, 513, 1025, 2049, 4097, 8193, 16385],
        ),
        ("M1_L15", 1.0, 15.0, &[257, 1025, 4097, 16385]),
        ("M5_L5", 5.0, 5.0, &[257, 1025, 4097, 16385]),
    ];
    for (name, m, l, sizes) in cases {
        let (contact, lub) = case(m, l);
        for &n in sizes {
            let opts = SteadyOptions::default().with_nodes(n);
            let t = Instant::now();
            let s = ehl::solve_steady(&contact, &lub, &opts).expect("solves");
            eprintln!(
                "steady/{name}/{n}: grids {}, Newton steps {}, cycles {}, work units {:.0}, residual {:.2e}, film error {:.1e}, one solve {:.2} ms",
                s.info.levels,
                s.info.iterations,
                s.info.cycles,
                s.info.work_units,
                s.info.residual,
                s.info.film_error,
                t.elapsed().as_secs_f64() * 1e3
            );
            g.throughput(Throughput::Elements(n as u64));
            g.bench_with_input(BenchmarkId::new(name, n), &n, |b, _| {
                b.iter(|| ehl::solve_steady(black_box(&contact), &lub, &opts).expect("solves"))
            });
        }
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(2));
    targets = steady
}
criterion_main!(benches);

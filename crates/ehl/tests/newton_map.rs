//! Measurements for `BENCHMARKS.md` (§ Newton–Raphson vs multigrid), run by hand:
//! `cargo test -p ehl --test newton_map -- --ignored --nocapture --test-threads=1`.
//! Prints the time of both methods against N and the (M, L) map of where each converges
//! from the same start (`central_film_guess` + Hertzian pressure), default options, no
//! fallback.

use ehl::multigrid::MultigridOptions;
use ehl::{
    Density, Domain, EhlError, LineContact, Lubricant, Method, SteadyOptions, Viscosity,
    solve_steady,
};
use std::time::Instant;

const E_PRIME: f64 = 2.2e11;
const ETA0: f64 = 0.04;
const ALPHA: f64 = 2.2e-8;

fn lub() -> Lubricant {
    Lubricant::new(
        ETA0,
        Viscosity::Barus { alpha: ALPHA },
        Density::Incompressible,
    )
    .unwrap()
}

fn opts(nodes: usize, method: Method) -> SteadyOptions {
    SteadyOptions {
        nodes,
        domain: Domain::Auto,
        fallback: false,
        method,
        multigrid: MultigridOptions::default(),
        ..SteadyOptions::default()
    }
}

/// Best wall time (ms) over `reps` runs and what the last run reported.
fn timed(c: &LineContact, n: usize, m: Method, reps: usize) -> (f64, String) {
    let mut t = f64::INFINITY;
    let mut what = String::new();
    for _ in 0..reps {
        let t0 = Instant::now();
        let r = solve_steady(c, &lub(), &opts(n, m));
        t = t.min(t0.elapsed().as_secs_f64() * 1e3);
        what = match r {
            Ok(s) => s.info.cycles.to_string(),
            Err(EhlError::NotConverged {
                cycles, residual, ..
            }) => format!("not converged: {cycles}, residual {residual:.1e}"),
            Err(e) => format!("failed: {e}"),
        };
    }
    (t, what)
}

#[test]
#[ignore = "measurement for BENCHMARKS.md"]
fn time_against_nodes() {
    for (m, l) in [(5.0, 5.0), (1.0, 10.0)] {
        let c = LineContact::from_moes(m, l, 0.02, E_PRIME, ETA0, ALPHA, 1.0).unwrap();
        println!("M = {m}, L = {l}");
        println!(
            "| N | multigrid (ms) | cycles | Newton (ms) | steps | Newton ms/step | Jacobian (MiB) |"
        );
        println!("|---|---|---|---|---|---|---|");
        for n in [65, 129, 257, 513, 1025, 2049] {
            let (tm, cm) = timed(&c, n, Method::Multigrid, 3);
            let (tn, sn) = timed(&c, n, Method::Newton, if n <= 513 { 3 } else { 1 });
            let mib = 8.0 * ((n - 1) * (n - 1)) as f64 / (1024.0 * 1024.0);
            let per = sn.parse::<f64>().map_or(f64::NAN, |k| tn / k);
            println!("| {n} | {tm:.1} | {cm} | {tn:.1} | {sn} | {per:.1} | {mib:.2} |");
        }
    }
}

#[test]
#[ignore = "measurement for BENCHMARKS.md"]
fn convergence_map() {
    let ms = [0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0];
    let ls = [2.0, 5.0, 10.0, 20.0];
    for n in [257, 1025] {
        println!(
            "N = {n}; cell: multigrid / Newton (Y converged, n NotConverged, 0 film collapsed, d diverged or other)"
        );
        print!("| L \\ M |");
        for m in ms {
            print!(" {m} |");
        }
        println!();
        print!("|---|");
        for _ in ms {
            print!("---|");
        }
        println!();
        for l in ls {
            print!("| {l} |");
            for m in ms {
                let c = LineContact::from_moes(m, l, 0.02, E_PRIME, ETA0, ALPHA, 1.0).unwrap();
                let mark = |meth: Method| match solve_steady(&c, &lub(), &opts(n, meth)) {
                    Ok(_) => "Y",
                    Err(EhlError::NotConverged { .. }) => "n",
                    Err(EhlError::FilmCollapsed { .. }) => "0",
                    Err(_) => "d",
                };
                print!(" {} / {} |", mark(Method::Multigrid), mark(Method::Newton));
            }
            println!();
        }
    }
}

/// The multigrid alone (default options, no fallback) over a wider map, M = 0.5 … 1000 and
/// L = 0 … 25: each cell shows the cycles after FMG, or `—` where it does not converge.
/// `cargo test -p ehl --test newton_map multigrid_map -- --ignored --nocapture`.
#[test]
#[ignore = "measurement for BENCHMARKS.md"]
fn multigrid_map() {
    let ms = [
        0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0,
    ];
    let ls: [f64; 7] = [0.0, 2.0, 5.0, 10.0, 15.0, 20.0, 25.0];
    for n in [257, 1025, 4097, 16385] {
        let mut ok = 0;
        println!("N = {n}: cycles after FMG (— not converged)");
        print!("| L \\ M |");
        for m in ms {
            print!(" {m} |");
        }
        println!();
        println!("|---|{}", "---|".repeat(ms.len()));
        for l in ls {
            print!("| {l} |");
            for m in ms {
                // L = 0 (isoviscous) is reached as L → 0: α is what sets L here.
                let c = LineContact::from_moes(m, l.max(1e-3), 0.02, E_PRIME, ETA0, ALPHA, 1.0)
                    .unwrap();
                match solve_steady(&c, &lub(), &opts(n, Method::Multigrid)) {
                    Ok(s) => {
                        ok += 1;
                        print!(" {} |", s.info.cycles);
                    }
                    Err(_) => print!(" — |"),
                }
            }
            println!();
        }
        println!("converged in {ok} of {} cells\n", ms.len() * ls.len());
    }
}

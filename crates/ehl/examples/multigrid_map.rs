//! The Newton–multigrid solver over the Moes map: every cell of M × L on several grids and
//! domains, solved from scratch with the default options, with what the solver did.
//!
//! ```text
//! cargo run --release -p ehl --example multigrid_map -- [N,N,…] [auto|XA,XB] [key=value …]
//! ```
//!
//! The first argument lists the node counts (default `129,257,1025,4097,16385`), the second
//! the domain in Hertzian half-widths (default `auto`, the steady solver's choice; `-100,100`
//! for a wide domain). Options: `ms=…`, `ls=…` (comma lists of the map's M and L), `maxm=M`
//! (the largest M solved on each grid: the cells above it are skipped, e.g. M ≤ 200 at 65537
//! nodes), `tol=`, `ftol=` (the tolerances), `pre=`, `post=` (the relaxation sweeps before
//! and after the coarse-grid correction), `wd=` (the watchdog's largest number of Newton
//! steps, 0 for none), `wdx=` (the steps it may take past them while they converge fast, 0
//! for none), `reuse=` (the merit below which a Newton step keeps the previous
//! step's preconditioner, 0 for never) and `steps=1` (after each grid's table, the Newton
//! steps of every converged cell: step length `t`, with `*` where the merit rose and the
//! shortest trial was kept, the linear solve's residual reduction, and `+wK` / `-wK` where the
//! watchdog took K Newton steps after it and kept / dropped them) and `films=1` (after each
//! grid's table, the central and minimum film of every converged cell in Moes units, its
//! largest pressure in GPa with `αp` there, and how many nodes hold a viscosity that
//! overflows double precision), `reps=K` (each cell's time is the fastest of K solves; one
//! by default) and `growth=1` (after the last grid, the ratio of each cell's time and work
//! units on the last grid to those on the first). Per cell it prints the Newton steps on the
//! finest grid, or the error kind (`nc` not converged, `ov` not converged where the viscosity
//! overflows double precision, `un` unresolved, `fc` film collapsed,
//! `dv` diverged); per grid a summary: cells converged, Newton steps and multigrid cycles on
//! the finest grid, work units (one FFT deflection on the finest grid) and wall time, each
//! as median and largest over the converged cells.
//!
//! The lubricant is the paper's oil and steel (`η₀ = 0.0411 Pa·s`, `α = 2.42e-8 1/Pa`,
//! Barus, incompressible, `E′ = 219.8 GPa`), `R = 0.02 m`; `L = 0` is isoviscous.

mod common;

use ehl::{Domain, Lubricant};
use std::time::Instant;

/// What the solver did on one converged cell.
struct Cell {
    steps: f64,
    cycles: f64,
    work: f64,
    ms: f64,
}

/// Median and largest of a quantity over the converged cells.
fn median_max(cells: &[Cell], f: impl Fn(&Cell) -> f64) -> (f64, f64) {
    let mut v: Vec<f64> = cells.iter().map(f).collect();
    v.sort_by(f64::total_cmp);
    match v.last() {
        Some(&max) => (v[v.len() / 2], max),
        None => (f64::NAN, f64::NAN),
    }
}

fn main() {
    let common::MapArgs {
        grids,
        ms,
        ls,
        max_m,
        mut opts,
        options,
        positional,
    } = common::MapArgs::parse(&[129, 257, 1025, 4097, 16385]);
    let mut domain = Domain::Auto;
    let mut show_steps = false;
    let mut show_films = false;
    let mut show_growth = false;
    let mut reps = 1usize;
    for (k, v) in &options {
        match k.as_str() {
            "steps" => show_steps = v != "0",
            "films" => show_films = v != "0",
            "growth" => show_growth = v != "0",
            "reps" => reps = v.parse::<usize>().expect("count").max(1),
            "wd" => opts.multigrid.watchdog_steps = v.parse().expect("count"),
            "wdx" => opts.multigrid.watchdog_fast_steps = v.parse().expect("count"),
            "fmg" => opts.multigrid.fmg_iterations = v.parse().expect("count"),
            "kry" => opts.multigrid.krylov_iterations = v.parse().expect("count"),
            "pre" => opts.multigrid.pre_sweeps = v.parse().expect("count"),
            "post" => opts.multigrid.post_sweeps = v.parse().expect("count"),
            "reuse" => opts.multigrid.preconditioner_reuse = v.parse().expect("number"),
            "tails" => opts.multigrid.settle_tails = v != "0",
            _ => panic!("unknown option {k}"),
        }
    }
    if let Some(a) = positional.first().filter(|a| *a != "auto") {
        let (x, y) = a.split_once(',').expect("XA,XB");
        domain = Domain::Fixed(x.parse().expect("XA"), y.parse().expect("XB"));
    }
    opts.domain = domain;
    println!("domain {domain:?}; cells: Newton steps on the finest grid, or the error kind");
    // Per grid, per cell (row-major over L then M): the time (ms) and work units of a
    // converged cell.
    let mut per_grid: Vec<Vec<Option<(f64, f64)>>> = Vec::new();
    for &n in &grids {
        let mut cells_here = Vec::new();
        opts.nodes = n;
        println!("\nN = {n}");
        print!("{:>6}", "L \\ M");
        for m in &ms {
            print!("{m:>6}");
        }
        println!();
        let mut stats = Vec::new();
        let mut step_lines = Vec::new();
        let mut film_lines = Vec::new();
        let (mut ok, mut tried) = (0, 0);
        for &l in &ls {
            print!("{l:>6}");
            for &m in &ms {
                if m > max_m {
                    print!("{:>6}", "");
                    cells_here.push(None);
                    continue;
                }
                let (c, lub) = common::moes_cell(m, l);
                let t = Instant::now();
                let r = ehl::solve_steady(&c, &lub, &opts);
                let mut dt = t.elapsed().as_secs_f64();
                if r.is_ok() {
                    for _ in 1..reps {
                        let t = Instant::now();
                        let _ = std::hint::black_box(ehl::solve_steady(&c, &lub, &opts));
                        dt = dt.min(t.elapsed().as_secs_f64());
                    }
                }
                tried += 1;
                let cell = match r {
                    Ok(s) => {
                        ok += 1;
                        if show_steps {
                            let trace: Vec<String> = s
                                .info
                                .steps
                                .iter()
                                .map(|st| {
                                    let w = match (st.watchdog_steps, st.watchdog_kept) {
                                        (0, _) => String::new(),
                                        (s, true) => format!("+w{s}"),
                                        (s, false) => format!("-w{s}"),
                                    };
                                    format!(
                                        "{}{:.3}/{:.0e}{w}",
                                        if st.merit_rose { "*" } else { "" },
                                        st.step_length,
                                        st.linear_reduction
                                    )
                                })
                                .collect();
                            step_lines.push(format!("M = {m}, L = {l}: {}", trace.join(" ")));
                        }
                        if show_films {
                            let p_max = s.p.iter().copied().fold(0.0, f64::max);
                            let overflow = s.eta_bar.iter().filter(|e| !e.is_finite()).count();
                            film_lines.push(format!(
                                "M = {m}, L = {l}: h_c {:.6}, h_min {:.6}, p_max {:.3} GPa (αp {:.1}), {overflow} node(s) of overflowing viscosity",
                                s.scales.moes_film(s.summary.h_central),
                                s.scales.moes_film(s.summary.h_min),
                                p_max * 1e-9,
                                p_max * if l == 0.0 { 0.0 } else { Lubricant::PAPER_ALPHA },
                            ));
                        }
                        cells_here.push(Some((dt * 1e3, s.info.work_units)));
                        stats.push(Cell {
                            steps: (s.info.iterations + s.info.watchdog_steps) as f64,
                            cycles: s.info.cycles as f64,
                            work: s.info.work_units,
                            ms: dt * 1e3,
                        });
                        (s.info.iterations + s.info.watchdog_steps).to_string()
                    }
                    Err(e) => {
                        cells_here.push(None);
                        common::error_kind(&e).map_or_else(|| format!("?{e}"), String::from)
                    }
                };
                print!("{cell:>6}");
                use std::io::Write;
                std::io::stdout().flush().expect("stdout");
            }
            println!();
        }
        for line in step_lines.iter().chain(&film_lines) {
            println!("  {line}");
        }
        let (it, itx) = median_max(&stats, |s| s.steps);
        let (cy, cyx) = median_max(&stats, |s| s.cycles);
        let (wu, wux) = median_max(&stats, |s| s.work);
        let (tm, tmx) = median_max(&stats, |s| s.ms);
        println!(
            "N = {n}: {ok}/{tried} converged; median/max Newton steps {it}/{itx}, cycles {cy}/{cyx}, work units {wu:.0}/{wux:.0}, time {tm:.2}/{tmx:.1} ms"
        );
        per_grid.push(cells_here);
    }
    if show_growth && grids.len() >= 2 {
        print_growth(&grids, &ms, &ls, &per_grid);
    }
}

/// The ratio of each cell's time (and work units) on the last grid to the first, where both
/// converged, with the cells whose time ratio is at most 20 counted.
fn print_growth(grids: &[usize], ms: &[f64], ls: &[f64], per_grid: &[Vec<Option<(f64, f64)>>]) {
    let (n0, n1) = (grids[0], grids[grids.len() - 1]);
    let (first, last) = (&per_grid[0], &per_grid[per_grid.len() - 1]);
    println!("\ntime on {n1} nodes over time on {n0} nodes (work units in brackets)");
    print!("{:>6}", "L \\ M");
    for m in ms {
        print!("{m:>12}");
    }
    println!();
    let (mut within, mut both) = (0, 0);
    let mut ratios = Vec::new();
    for (r, l) in ls.iter().enumerate() {
        print!("{l:>6}");
        for c in 0..ms.len() {
            let i = r * ms.len() + c;
            match (first[i], last[i]) {
                (Some((t0, w0)), Some((t1, w1))) => {
                    let q = t1 / t0;
                    both += 1;
                    if q <= 20.0 {
                        within += 1;
                    }
                    ratios.push(q);
                    print!("{:>12}", format!("{q:.1} ({:.2})", w1 / w0));
                }
                _ => print!("{:>12}", "-"),
            }
        }
        println!();
    }
    ratios.sort_by(f64::total_cmp);
    if let (Some(lo), Some(hi)) = (ratios.first(), ratios.last()) {
        println!(
            "{within}/{both} cells within 20x; time ratio median {:.1}, range {lo:.1} … {hi:.1}",
            ratios[ratios.len() / 2]
        );
    }
}

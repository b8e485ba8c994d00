//! Grid convergence of the films over the Moes map: every cell of M × L solved on a sequence
//! of grids (each twice as fine as the one before, default options), with the observed order
//! of the central and of the minimum film on the last three grids.
//!
//! ```text
//! cargo run --release -p ehl --example film_order_map -- [N,N,N…] [key=value …]
//! ```
//!
//! The first argument lists the grids (default `4097,8193,16385`). Options: `ms=…`, `ls=…`
//! (comma lists of the map's M and L), `maxm=M` (the cells above it are skipped), `tol=`,
//! `ftol=` (the residual and film tolerances, to show that the orders are the
//! discretisation's and not the solver's) and `films=1` (after the tables, every cell's
//! films on every grid, in Moes units).
//!
//! The observed order of a film `f` on grids `N/4, N/2, N` is
//! `p = log₂|(f_{N/2} − f_{N/4})/(f_N − f_{N/2})|` (Roache 1998, *Verification and Validation
//! in Computational Science and Engineering*), negative where the differences grow; the
//! discretisation is second order. Per cell the tables print `p`, with `*` where the film
//! does not change monotonically over all the grids, or the error kind of the first grid
//! whose solve fails (`nc` not converged, `ov` viscosity overflow, `un` unresolved, `fc`
//! film collapsed, `dv` diverged). The summary gives, over the cells solved on every grid,
//! how many change monotonically, the range of `p` over those and how many of them have
//! `p` in [1.6, 2.4] (the band of the hard-cell test in `tests/multigrid_map.rs`).
//!
//! The lubricant is that of `multigrid_map`: the paper's oil and steel, `R = 0.02 m`, Barus,
//! incompressible; `L = 0` is isoviscous.

mod common;

/// `log₂|(f₁ − f₀)/(f₂ − f₁)|` of the last three values.
fn order(f: &[f64]) -> f64 {
    let k = f.len();
    ((f[k - 2] - f[k - 3]) / (f[k - 1] - f[k - 2])).abs().log2()
}

fn monotone(f: &[f64]) -> bool {
    let d: Vec<f64> = f.windows(2).map(|w| w[1] - w[0]).collect();
    d.iter().all(|&x| x > 0.0) || d.iter().all(|&x| x < 0.0)
}

/// What one cell gave: the films on every grid, or the first failure.
enum Outcome {
    Films { hc: Vec<f64>, hm: Vec<f64> },
    Failed(&'static str),
}

fn main() {
    let common::MapArgs {
        grids,
        ms,
        ls,
        max_m,
        opts,
        options,
        ..
    } = common::MapArgs::parse(&[4097, 8193, 16385]);
    let mut show_films = false;
    for (k, v) in &options {
        match k.as_str() {
            "films" => show_films = v != "0",
            _ => panic!("unknown option {k}"),
        }
    }
    assert!(grids.len() >= 3, "at least three grids");
    let mut rows: Vec<(f64, Vec<Option<Outcome>>)> = Vec::new();
    let mut film_lines = Vec::new();
    for &l in &ls {
        let mut row = Vec::new();
        for &m in &ms {
            if m > max_m {
                row.push(None);
                continue;
            }
            let (c, lub) = common::moes_cell(m, l);
            let (mut hc, mut hm) = (Vec::new(), Vec::new());
            let mut failed = None;
            for &n in &grids {
                match ehl::solve_steady(&c, &lub, &opts.with_nodes(n)) {
                    Ok(s) => {
                        hc.push(s.scales.moes_film(s.summary.h_central));

                        hm.push(s.scales.moes_film(s.summary.h_min));
                    }
                    Err(e) => {
                        failed = Some(common::error_kind(&e).unwrap_or("?"));
                        break;
                    }
                }
            }
            if show_films {
                film_lines.push(format!("M = {m}, L = {l}: h_c {hc:.8?}, h_min {hm:.8?}"));
            }
            row.push(Some(match failed {
                Some(k) => Outcome::Failed(k),
                None => Outcome::Films { hc, hm },
            }));
        }
        rows.push((l, row));
    }
    println!("grids {grids:?}; cells: observed order on the last three grids (* not monotone)");
    for (name, pick) in [("central film", 0usize), ("minimum film", 1usize)] {
        println!("\n{name}");
        print!("{:>6}", "L \\ M");
        for m in &ms {
            print!("{m:>7}");
        }
        println!();
        let (mut solved, mut mono, mut second) = (0, 0, 0);
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for (l, row) in &rows {
            print!("{l:>6}");
            for cell in row {
                let s = match cell {
                    None => String::new(),
                    Some(Outcome::Failed(k)) => k.to_string(),
                    Some(Outcome::Films { hc, hm }) => {
                        let f = if pick == 0 { hc } else { hm };
                        let p = order(f);
                        solved += 1;
                        if monotone(f) {
                            mono += 1;
                            if (1.6..=2.4).contains(&p) {
                                second += 1;
                            }
                            lo = lo.min(p);
                            hi = hi.max(p);
                            format!("{p:.2}")
                        } else {
                            format!("{p:.2}*")
                        }
                    }
                };
                print!("{s:>7}");
            }
            println!();
        }
        println!(
            "{name}: {solved} cells solved on every grid, {mono} monotone, order {lo:.2} … {hi:.2} over the monotone, {second} in [1.6, 2.4]"
        );
    }
    for line in &film_lines {
        println!("{line}");
    }
}

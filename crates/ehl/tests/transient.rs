//! Transient solver against independent references (`docs/formulation.md` §15).

use ehl::*;

fn squeeze_run(scheme: TimeScheme, steps: usize, nodes: usize) -> (Vec<f64>, Vec<f64>) {
    // Rigid, isoviscous cylinder on a plane under constant load, from rest at h0(0).
    let (w, r, eta0, h00) = (1e4, 0.02, 0.04, 1e-6);
    let e_prime = contact::paper_e_prime();
    let t_end = 6e-4;
    let levels: Vec<TimeLevel> = (0..=steps)
        .map(|k| TimeLevel {
            t: t_end * k as f64 / steps as f64,
            load_per_length: w,
            radius: r,
            u_e: 0.0,
            u_s: 0.0,
        })
        .collect();
    let lub = Lubricant::new(eta0, Viscosity::Constant, Density::Incompressible).unwrap();
    let mut opts = TransientOptions::default();
    opts.nodes = nodes;
    opts.domain = ehl::TransientDomain::Fixed(-20.0, 20.0);
    opts.scheme = scheme;
    opts.elasticity = Elasticity::Rigid;
    opts.solver = Solver::Newton;
    opts.start = Start::FilmConstant(h00);
    opts.multigrid.tolerance = 1e-7;
    let run = solve_transient(&levels, e_prime, &lub, &opts)
        .map_err(|e| e.source)
        .unwrap();
    let c = w / (3.0 * 2f64.sqrt() * std::f64::consts::PI * eta0 * r.powf(1.5));
    let exact: Vec<f64> = run
        .steps
        .iter()
        .map(|s| (h00.powf(-0.5) + c * s.t / 2.0).powi(-2))
        .collect();
    (run.steps.iter().map(|s| s.h0).collect(), exact)
}

/// Rigid isoviscous pure squeeze, `h₀(t) = [h₀(0)^{−1/2} + C t/2]^{−2}`,
/// `C = w/(3√2 π η₀ R^{3/2})` (`docs/formulation.md` §15): within 1 % over the whole decay.
#[test]
fn rigid_squeeze_matches_analytic_decay() {
    let (h, exact) = squeeze_run(TimeScheme::Bdf2, 60, 513);
    let worst = h
        .iter()
        .zip(&exact)
        .map(|(a, b)| (a / b - 1.0).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "worst {worst:e} final {} vs {}",
        h.last().unwrap(),
        exact.last().unwrap()
    );
    assert!(worst < 0.01, "worst relative error {worst}");
}

/// Observed order of accuracy of BDF1 and BDF2 under time-step refinement on the rigid
/// squeeze problem (same grid; errors against a 16× finer time step): about 1 and 2.
#[test]
fn bdf_orders_of_accuracy() {
    let final_h = |scheme, steps| *squeeze_run(scheme, steps, 129).0.last().unwrap();
    for (scheme, expected) in [(TimeScheme::Bdf1, 1.0), (TimeScheme::Bdf2, 2.0)] {
        let reference = final_h(scheme, 320);
        let e1 = (final_h(scheme, 10) - reference).abs();
        let e2 = (final_h(scheme, 20) - reference).abs();
        let order = (e1 / e2).log2();
        eprintln!("{scheme:?}: errors {e1:e} {e2:e}, observed order {order:.3}");
        assert!(
            (order - expected).abs() < 0.3,
            "{scheme:?}: observed order {order}"
        );
    }
}

fn paper_like() -> (Lubricant, f64) {
    (Lubricant::paper(), contact::paper_e_prime())
}

/// Conditions held constant reproduce the steady solver's film (same grid, elastic,
/// piezoviscous) to within 0.2 %.
#[test]
fn constant_conditions_give_the_steady_film() {
    let (lub, ep) = paper_like();
    let (w, r, u) = (2e5, 0.02, 2.0);
    let levels: Vec<TimeLevel> = (0..=12)
        .map(|k| TimeLevel {
            t: k as f64 * 2e-5,
            load_per_length: w,
            radius: r,
            u_e: u,
            u_s: 0.0,
        })
        .collect();
    let mut opts = TransientOptions::default();
    opts.nodes = 257;
    opts.domain = ehl::TransientDomain::Fixed(-4.5, 4.5);
    let run = solve_transient(&levels, ep, &lub, &opts)
        .map_err(|e| e.source)
        .unwrap();
    let c = LineContact::new(w, r, u, ep).unwrap();
    let steady = solve_steady(&c, &lub, &{
        let mut o = SteadyOptions::default();
        o.nodes = 257;
        o.domain = Domain::Fixed(-4.5, 4.5);
        o.solver = Solver::Newton;
        o
    })
    .unwrap();
    let last = run.steps.last().unwrap();
    for (name, a, b) in [
        ("h_central", last.h_central, steady.summary.h_central),
        ("h_min", last.h_min, steady.summary.h_min),
    ] {
        let rel = (a / b - 1.0).abs();
        eprintln!("{name}: transient {a:e} steady {b:e} rel {rel:e}");
        assert!(rel < 2e-3, "{name}: {rel}");
    }
}

/// The observed quasi-steady solve reports every level once, in order, including one with
/// no steady solution (`u_e = 0`), and gives the films of the plain solve; each of its films
/// matches a steady solve of the same contact on the same domain rule to 1e-4 (the solver's
/// film tolerance is 1e-6 of the film).
#[test]
fn observed_quasi_steady_reports_every_level() {
    let (lub, ep) = paper_like();
    let levels: Vec<TimeLevel> = [
        (1.5e5, 0.02, 2.0),
        (1.6e5, 0.021, 1.8),
        (1.6e5, 0.021, 0.0),
        (1.7e5, 0.022, 1.6),
    ]
    .iter()
    .enumerate()
    .map(|(k, &(w, r, u))| TimeLevel {
        t: k as f64 * 1e-4,
        load_per_length: w,
        radius: r,
        u_e: u,
        u_s: 0.0,
    })
    .collect();
    let opts = TransientOptions::default().with_nodes(257);
    let mut seen = Vec::new();
    let observed =
        ehl::solve_quasi_steady_observed(&levels, ep, &lub, &opts, &mut |k| seen.push(k));
    assert_eq!(seen, vec![0, 1, 2, 3]);
    let plain = ehl::solve_quasi_steady(&levels, ep, &lub, &opts);
    assert!(observed[2].is_err() && plain[2].is_err());
    for k in [0, 1, 3] {
        let (a, b) = (observed[k].as_ref().unwrap(), plain[k].as_ref().unwrap());
        assert_eq!(a.h_min, b.h_min, "level {k}");
        let lv = levels[k];
        let c = LineContact::new(lv.load_per_length, lv.radius, lv.u_e, ep).unwrap();
        let steady = solve_steady(&c, &lub, &{
            let mut o = SteadyOptions::default();
            o.nodes = 257;
            o
        })
        .unwrap();
        let rel = (a.h_min / steady.summary.h_min - 1.0).abs();
        assert!(
            rel < 1e-4,
            "level {k}: quasi-steady {} vs steady {} ({rel:e})",
            a.h_min,
            steady.summary.h_min
        );
    }
}

/// A level whose load rises by 35 % from the previous one is reached in internal sub-steps
/// (⌈ln 1.35 / ln 1.1⌉ = 4 of them, equal in time, the load linear). The level reports them,
/// and counts the Newton steps and cycles of all of them: the same counts, and the same film
/// (to 1e-9), as a history that lists the four intermediate conditions as levels of their own
/// (none of which is sub-stepped: each changes the load by less than 10 %).
#[test]
fn sub_steps_are_counted_in_their_level() {
    let (lub, ep) = paper_like();
    let level = |t: f64, w: f64| TimeLevel {
        t,
        load_per_length: w,
        radius: 0.02,
        u_e: 2.0,
        u_s: 0.0,
    };
    let dt = 2e-5;
    let jump = vec![level(0.0, 1e5), level(dt, 1e5), level(2.0 * dt, 1.35e5)];
    let mut listed = vec![level(0.0, 1e5), level(dt, 1e5)];
    for s in 1..=4 {
        let f = s as f64 / 4.0;
        listed.push(level(dt * (1.0 + f), 1e5 + f * 0.35e5));
    }
    let opts = TransientOptions::default().with_nodes(257);
    let a = solve_transient(&jump, ep, &lub, &opts)
        .map_err(|e| e.source)
        .unwrap();
    let b = solve_transient(&listed, ep, &lub, &opts)
        .map_err(|e| e.source)
        .unwrap();
    assert_eq!(a.steps[1].substeps, 1);
    assert_eq!(a.steps[2].substeps, 4);
    assert!(b.steps.iter().all(|s| s.substeps == 1));
    let (sa, sb) = (&a.steps[2], b.steps.last().unwrap());
    let iterations: usize = b.steps[2..].iter().map(|s| s.iterations).sum();
    let cycles: usize = b.steps[2..].iter().map(|s| s.cycles).sum();
    assert_eq!(sa.iterations, iterations);
    assert_eq!(sa.cycles, cycles);
    assert!(sa.iterations >= 4, "{}", sa.iterations);
    assert!(
        (sa.h_min / sb.h_min - 1.0).abs() < 1e-9,
        "{} vs {}",
        sa.h_min,
        sb.h_min
    );
}

/// A contact at constant physical conditions on a grid rescaled every level (±8 %) produces no
/// spurious squeeze: the film stays at its steady value (0.2 %).
#[test]
fn regridding_makes_no_spurious_squeeze() {
    let (lub, ep) = paper_like();
    let (w, r, u) = (2e5, 0.02, 2.0);
    let n = 16;
    let levels: Vec<TimeLevel> = (0..=n)
        .map(|k| TimeLevel {
            t: k as f64 * 2e-5,
            load_per_length: w,
            radius: r,
            u_e: u,
            u_s: 0.0,
        })
        .collect();
    let grid_scale: Vec<f64> = (0..=n)
        .map(|k| if k % 2 == 0 { 1.0 } else { 1.08 })
        .collect();
    let mut opts = TransientOptions::default()
        .with_nodes(257)
        .with_domain(-4.5, 4.5);
    opts.grid_scale = grid_scale;
    let run = solve_transient(&levels, ep, &lub, &opts)
        .map_err(|e| e.source)
        .unwrap();
    let h_ref = run.steps[0].h_central;
    let hm_ref = run.steps[0].h_min;
    for s in &run.steps {
        // Central film: same at every level to 0.2 % (the grids differ, so the discrete
        // steady films differ by the discretisation error only).
        assert!(
            (s.h_central / h_ref - 1.0).abs() < 2e-3,
            "t = {}: {} vs {}",
            s.t,
            s.h_central,
            h_ref
        );
        assert!(
            (s.h_min / hm_ref - 1.0).abs() < 5e-3,
            "t = {}: {} vs {}",
            s.t,
            s.h_min,
            hm_ref
        );
    }
}

fn reversal(steps: usize, nodes: usize) -> TransientRun {
    reversal_with(steps, nodes, Solver::Multigrid)
}

fn reversal_with(steps: usize, nodes: usize, solver: Solver) -> TransientRun {
    let (lub, ep) = paper_like();
    let (w, r, u0, period) = (2e5, 0.02, 2.0, 2e-3);
    let levels: Vec<TimeLevel> = (0..=steps)
        .map(|k| {
            let t = period * k as f64 / steps as f64;
            TimeLevel {
                t,
                load_per_length: w,
                radius: r,
                u_e: u0 * (std::f64::consts::PI * t / period).cos(),
                u_s: 0.0,
            }
        })
        .collect();
    let mut opts = TransientOptions::default();
    opts.nodes = nodes;
    opts.domain = ehl::TransientDomain::Fixed(-4.5, 4.5);
    opts.solver = solver;
    solve_transient(&levels, ep, &lub, &opts)
        .map_err(|e| e.source)
        .unwrap()
}

/// Entrainment reversal under a constant elastic, piezoviscous load: u_e = U₀ cos(πt/T) goes
/// from +2 to −2 m/s through zero. The film stays positive and finite, the minimum film moves
/// to the new outlet, the result converges under time-step and grid refinement, and the
/// quasi-steady (Pan–Hamrock) film at the zero crossing is far below the transient one.
#[test]
fn entrainment_reversal() {
    let coarse = reversal(40, 129);
    let fine_t = reversal(80, 129);
    let fine_x = reversal(40, 257);
    for s in &coarse.steps {
        assert!(s.h_min.is_finite() && s.h_min > 0.0 && s.p_max.is_finite());
    }
    let first = coarse.steps.first().unwrap();
    let last = coarse.steps.last().unwrap();
    assert!(
        first.x_h_min > 0.0 && last.x_h_min < 0.0,
        "outlet moves: {} → {}",
        first.x_h_min,
        last.x_h_min
    );
    // At the zero crossing (t = T/2).
    let mid = |run: &TransientRun| {
        *run.steps
            .iter()
            .min_by(|a, b| (a.t - 1e-3).abs().total_cmp(&(b.t - 1e-3).abs()))
            .unwrap()
    };
    let (a, b, c) = (mid(&coarse), mid(&fine_t), mid(&fine_x));
    eprintln!(
        "h_min at u_e = 0: dt {:.4e} / dt/2 {:.4e} / dx/2 {:.4e} m",
        a.h_min, b.h_min, c.h_min
    );
    let min_over = |run: &TransientRun| {
        run.steps
            .iter()
            .map(|s| s.h_min)
            .fold(f64::INFINITY, f64::min)
    };
    eprintln!(
        "min h_min over run: {:.4e} / {:.4e} / {:.4e}",
        min_over(&coarse),
        min_over(&fine_t),
        min_over(&fine_x)
    );
    assert!(
        (a.h_min / b.h_min - 1.0).abs() < 0.05,
        "time-step refinement"
    );
    assert!((a.h_min / c.h_min - 1.0).abs() < 0.05, "grid refinement");
    // Quasi-steady film at that instant: the formula with |u_e| ≈ 0.
    let ep = contact::paper_e_prime();
    let lub = Lubricant::paper();
    let u_mid = 2.0 * (std::f64::consts::PI * a.t / 2e-3).cos();
    let wst = 2e5 / (ep * 0.02);
    let ust = lub.eta0 * u_mid.abs() / (ep * 0.02);
    let qs = formulas::pan_hamrock_h_min(wst, ust, lub.alpha() * ep) * 0.02;
    eprintln!(
        "quasi-steady Pan–Hamrock at u_e = {u_mid:.2e}: {qs:.3e} m vs transient {:.3e} m",
        a.h_min
    );
    assert!(qs < 0.1 * a.h_min);
}

/// Pure squeeze (u_e = 0) of an elastic cylinder in a piezoviscous oil, from rest at
/// h₀ = 0.3 µm under a constant load: the film decays monotonically, the pressure rises towards
/// the Hertzian value, and the film develops the central dimple of squeeze films (its minimum
/// moves off the centre). Qualitative checks from the squeeze-film literature (Venner &
/// Lubrecht 2000, §9.3; Larsson & Höglund, Tribol. Int. 1994).
#[test]
fn elastic_piezoviscous_pure_squeeze() {
    // Roelands: with Barus at α p_H ≈ 14 the trapped oil becomes so viscous that it never
    // drains (the known Barus artefact at high pressure).
    let ep = contact::paper_e_prime();
    let lub = Lubricant::new(
        0.0411,
        Viscosity::Roelands { alpha: 2.42e-8 },
        Density::DowsonHigginson,
    )
    .unwrap();
    let (w, r) = (2e5, 0.02);
    // Geometric time levels from 1e-8 s to 0.1 s.
    let mut levels = vec![TimeLevel {
        t: 0.0,
        load_per_length: w,
        radius: r,
        u_e: 0.0,
        u_s: 0.0,
    }];
    let n = 60;
    for k in 0..n {
        let t = 1e-8 * (1e7f64).powf(k as f64 / (n - 1) as f64);
        levels.push(TimeLevel {
            t,
            load_per_length: w,
            radius: r,
            u_e: 0.0,
            u_s: 0.0,
        });
    }
    let mut opts = TransientOptions::default()
        .with_nodes(257)
        .with_start(Start::FilmConstant(3e-7));
    opts.keep_all_profiles = true;
    let run = solve_transient(&levels, ep, &lub, &opts)
        .map_err(|e| e.source)
        .unwrap();
    let s = &run.steps;
    // The film decays: at first the oil, made very viscous by the pressure, barely moves
    // while the surfaces flatten (the minimum film rises by < 0.2 %), then the film drains
    // and the minimum film falls monotonically to a small fraction of its start.
    let hm: Vec<f64> = s.iter().map(|v| v.h_min).collect();
    let kmax = (0..hm.len())
        .max_by(|&a, &b| hm[a].total_cmp(&hm[b]))
        .unwrap();
    assert!(hm[kmax] < hm[0] * 1.002, "early rise {}", hm[kmax] / hm[0]);
    for w in hm[kmax..].windows(2) {
        assert!(
            w[1] <= w[0] * (1.0 + 1e-9),
            "film decays: {} -> {}",
            w[0],
            w[1]
        );
    }
    assert!(*hm.last().unwrap() < 0.1 * hm[0]);
    for st in s {
        assert!(st.h_min.is_finite() && st.h_min > 0.0 && st.p_max.is_finite());
    }
    let last = s.last().unwrap();
    let ratio = last.p_max / last.p_h;
    let p_centre = |prof: &ehl::transient::Profile| {
        let i = (0..prof.x.len())
            .min_by(|&a, &b| prof.x[a].abs().total_cmp(&prof.x[b].abs()))
            .unwrap();
        prof.p[i]
    };
    let pc_first = p_centre(&run.profiles[1]) / last.p_h;
    let pc_last = p_centre(run.profiles.last().unwrap()) / last.p_h;
    eprintln!(
        "final: h_c {:.3e} m, h_min {:.3e} m at x = {:.3e} m, p_max/p_H = {ratio:.3}, centre p/p_H {pc_first:.3} -> {pc_last:.3}",
        last.h_central, last.h_min, last.x_h_min
    );
    // The pressure at the centre rises towards the Hertzian value; the maximum sits in the
    // pressure peaks at the rim of the trapped pocket (above p_H, as in the squeeze solutions
    // of Venner & Lubrecht 2000, §9.3), bounded.
    assert!(
        pc_last > pc_first && pc_last > 0.6 && pc_last < 1.3,
        "centre pressure {pc_first} -> {pc_last}"
    );
    assert!(ratio > 1.0 && ratio < 3.0, "p_max/p_H = {ratio}");
    // Central dimple: the film is thicker at the centre than at its minimum, which sits off
    // the centre (symmetric problem: either side).
    assert!(
        last.h_central > last.h_min * 1.02,
        "dimple: h_c {} h_min {}",
        last.h_central,
        last.h_min
    );
    assert!(
        last.x_h_min.abs() > 0.2 * last.b,
        "minimum off centre: {}",
        last.x_h_min
    );
}

/// The Newton–multigrid solver per level (default) and dense Newton per level solve the same
/// discrete equations at every level of the reversal history: their films agree to what the
/// tolerances allow (measured: max relative difference 5.4e-6 in h_min and 4.7e-6 in h_c over
/// the 101 levels at N = 257; tolerance 1e-4). The multigrid solves the levels after the
/// start from their warm starts on the finest grid alone in at most 8 Newton steps and 14
/// V(1,1) cycles a level, 3 steps on average (measured with the transient options: 2–5
/// steps, 2.67 on average, the most around the reversal; 3–10 cycles, 5.29 on average).
#[test]
fn multigrid_steps_agree_with_newton_steps() {
    let mg = reversal_with(100, 257, Solver::Multigrid);
    let nw = reversal_with(100, 257, Solver::Newton);
    assert_eq!(mg.steps.len(), nw.steps.len());
    let (mut dmin, mut dc) = (0.0f64, 0.0f64);
    for (a, b) in mg.steps.iter().zip(&nw.steps) {
        assert!(a.converged, "level at t = {}", a.t);
        dmin = dmin.max((a.h_min / b.h_min - 1.0).abs());
        dc = dc.max((a.h_central / b.h_central - 1.0).abs());
    }
    let steps: Vec<usize> = mg.steps[1..].iter().map(|s| s.iterations).collect();
    let cycles: Vec<usize> = mg.steps[1..].iter().map(|s| s.cycles).collect();
    let mean = |v: &[usize]| v.iter().sum::<usize>() as f64 / v.len() as f64;
    eprintln!(
        "max rel. difference: h_min {dmin:.2e}, h_c {dc:.2e}; Newton steps per level {}..{}, mean {:.2}; cycles {}..{}, mean {:.2}",
        steps.iter().min().unwrap(),
        steps.iter().max().unwrap(),
        mean(&steps),
        cycles.iter().min().unwrap(),
        cycles.iter().max().unwrap(),
        mean(&cycles)
    );
    assert!(dmin < 1e-4 && dc < 1e-4, "{dmin:.2e} {dc:.2e}");
    assert!(steps.iter().all(|&c| c <= 8), "{steps:?}");
    assert!(mean(&steps) <= 3.0, "{steps:?}");
    assert!(cycles.iter().all(|&c| c <= 14), "{cycles:?}");
}

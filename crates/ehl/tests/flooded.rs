//! The transient solver's flooded domain (`ehl::transient::flooded_domain`,
//! `docs/formulation.md` §10): its rule, the levels it treats as near an entrainment
//! reversal, and the film it gives against the film on a domain twice as wide (the
//! domain-convergence criterion: within 1 % on the minimum film of every level).

use ehl::contact;
use ehl::transient::{GROWTH_PER_TRANSIT, flooded_domain, reversal_near};
use ehl::{Elasticity, Lubricant, TimeLevel, TransientOptions, solve_transient};

/// The rule: the steady inlet `max(4.5, 12√(2H))` upstream and at least 4.5 downstream,
/// mirrored for `u_e < 0`, the inlet's extent on both sides near a reversal, the parabolic
/// range `R/4` on both sides for a fast-growing film, and never beyond that range.
#[test]
fn the_rule() {
    let wide = 1e4; // R/b: a range of 2500 half-widths, out of the way
    // Thin film: the 4.5 floor on both sides.
    assert_eq!(flooded_domain(0.05, 1.0, wide, false, false), (-4.5, 4.5));
    // Thick film H = 8: √(2H) = 4, inlet 48, outlet max(4.5, 12).
    let (xa, xb) = flooded_domain(8.0, 1.0, wide, false, false);
    assert!(
        (xa + 48.0).abs() < 1e-12 && (xb - 12.0).abs() < 1e-12,
        "{xa} {xb}"
    );
    // Mirrored for u_e < 0.
    assert_eq!(
        flooded_domain(8.0, -1.0, wide, false, false),
        (-xb, -xa),
        "mirror"
    );
    // Near a reversal, and at u_e = 0: the inlet on both sides.
    assert_eq!(flooded_domain(8.0, 1.0, wide, true, false), (-48.0, 48.0));
    assert_eq!(flooded_domain(8.0, 0.0, wide, false, false), (-48.0, 48.0));
    // Growing: the whole parabolic range R/4 = 25 half-widths for R/b = 100.
    assert_eq!(flooded_domain(0.05, 1.0, 100.0, false, true), (-25.0, 25.0));
    // The range bounds the rule: R/b = 100, inlet 48 → 25.
    assert_eq!(flooded_domain(8.0, 1.0, 100.0, false, false), (-25.0, 12.0));
    // …but never below 4.5 (the contact always fits).
    assert_eq!(flooded_domain(8.0, 1.0, 4.0, false, true), (-4.5, 4.5));
    const { assert!(GROWTH_PER_TRANSIT > 0.0 && GROWTH_PER_TRANSIT < 0.1) };
}

/// `u_e = U cos(πt/T)` through zero at `t = T/2` (`T` = 10 ms): the levels within the
/// inlet-crossing time of the reversal are flagged, the levels far from it (at full speed) are
/// not, and a level at `u_e = 0` is.
#[test]
fn reversal_near_marks_the_levels_around_a_sign_change() {
    let (lub, ep) = (Lubricant::paper(), contact::paper_e_prime());
    let (w, r, period, steps) = (2e5, 0.02, 1e-2, 40);
    let levels: Vec<TimeLevel> = (0..=steps)
        .map(|k| {
            let t = period * k as f64 / steps as f64;
            TimeLevel {
                t,
                load_per_length: w,
                radius: r,
                u_e: if k == steps / 2 {
                    0.0
                } else {
                    2.0 * (std::f64::consts::PI * t / period).cos()
                },
                u_s: 0.0,
            }
        })
        .collect();
    let near = reversal_near(&levels, ep, &lub, Elasticity::Elastic);
    assert!(near[steps / 2], "u_e = 0");
    assert!(near[steps / 2 - 1] && near[steps / 2 + 1], "neighbours");
    // At full speed the lubricant crosses the inlet (about 10 half-widths) in about 1 ms; the
    // reversal is 5 ms away.
    assert!(!near[0] && !near[steps], "full speed, 5 ms away");
    // One run of flagged levels around the crossing.
    let flagged: Vec<usize> = (0..=steps).filter(|&k| near[k]).collect();
    let (a, b) = (flagged[0], *flagged.last().unwrap());
    assert_eq!(flagged.len(), b - a + 1, "contiguous: {flagged:?}");
    // A constant speed has no reversal.
    let steady: Vec<TimeLevel> = levels
        .iter()
        .map(|l| TimeLevel { u_e: 2.0, ..*l })
        .collect();
    assert!(
        reversal_near(&steady, ep, &lub, Elasticity::Elastic)
            .iter()
            .all(|v| !v)
    );
}

/// A lightly loaded contact (Moes M ≈ 1, L ≈ 10: a thick film whose inlet pressure builds
/// tens of half-widths upstream) whose speed doubles and whose load rises by half over the
/// run, then falls: the minimum film of every level on the flooded domain is within 1 % of the
/// film on a domain twice as wide with twice the nodes (the same resolution), while the old
/// fixed domain of ±4.5 half-widths starves it by more than 10 %.
#[test]
fn flooded_films_are_converged_in_domain() {
    let (lub, ep) = (Lubricant::paper(), contact::paper_e_prime());
    let steps = 24;
    let levels: Vec<TimeLevel> = (0..=steps)
        .map(|k| {
            let s = (std::f64::consts::PI * k as f64 / steps as f64).sin();
            TimeLevel {
                t: k as f64 * 5e-5,
                load_per_length: 1.5e4 * (1.0 + 0.5 * s),
                radius: 0.02,
                u_e: 2.0 * (1.0 + s),
                u_s: 0.0,
            }
        })
        .collect();
    let run = |nodes: usize, scale: f64, fixed: bool| {
        let mut o = TransientOptions::default().with_nodes(nodes);
        if fixed {
            o = o.with_domain(-4.5, 4.5);
        }
        o.grid_scale = vec![scale; levels.len()];
        solve_transient(&levels, ep, &lub, &o)
            .map_err(|e| e.source)
            .expect("run")
    };
    let flooded = run(513, 1.0, false);
    let wider = run(1025, 2.0, false);
    let starved = run(513, 1.0, true);
    let mut worst: f64 = 0.0;
    let mut starved_least = f64::INFINITY;
    for ((a, b), c) in flooded.steps.iter().zip(&wider.steps).zip(&starved.steps) {
        worst = worst.max((a.h_min / b.h_min - 1.0).abs());
        starved_least = starved_least.min(1.0 - c.h_min / b.h_min);
    }
    eprintln!("flooded vs twice as wide: {worst:.2e}; ±4.5 starved by at least {starved_least:.3}");
    assert!(worst < 0.01, "flooded domain not converged: {worst}");
    assert!(starved_least > 0.10, "±4.5 should starve this contact");
}

/// Whether a level of a 1025-node run spans the parabolic gap's whole range `±R/4` (radius
/// `r`, m) within a spacing (the grid may follow a spike by under one).
fn spans_the_range(s: &ehl::StepResult, r: f64) -> bool {
    let range = r / (4.0 * s.b);
    let spacing = (s.domain.1 - s.domain.0) / 1024.0;
    (s.domain.0 + range).abs() <= spacing && (s.domain.1 - range).abs() <= spacing
}

/// The wide domain of a growing film (`TransientOptions::growth_per_transit`): the entrainment
/// speed rises by 1 % a step, so the central film grows by less than the default 2 % in the
/// time `b/u_e` the lubricant takes to cross a half-width, and the levels keep the steady
/// rule's domain (as with an infinite threshold); with the threshold at 0 a level whose film
/// grew in the step before spans the parabolic gap's whole range `R/4` on both sides (moved
/// by under a spacing where the grid follows a spike). (With the threshold at 0 every level
/// after the start is wide: the wide domain's central film is 0.6–0.7 % thinner than the
/// steady rule's, about the growth of a step, and still grows from level to level.)
#[test]
fn the_growth_threshold_sets_the_wide_domain() {
    let (lub, ep) = (Lubricant::paper(), contact::paper_e_prime());
    let (w, r, dt) = (1e5, 0.02, 1e-3);
    let levels: Vec<TimeLevel> = (0..6)
        .map(|k| TimeLevel {
            t: dt * k as f64,
            load_per_length: w,
            radius: r,
            u_e: 1.01f64.powi(k),
            u_s: 0.0,
        })
        .collect();
    let run = |threshold: f64| {
        let mut o = TransientOptions::default().with_nodes(1025);
        o.growth_per_transit = threshold;
        solve_transient(&levels, ep, &lub, &o).expect("converges")
    };
    let (default, wide, never) = (run(GROWTH_PER_TRANSIT), run(0.0), run(f64::INFINITY));
    let mut widened = 0;
    for (k, level) in levels.iter().enumerate().skip(1) {
        let (d, n) = (&default.steps[k], &never.steps[k]);
        let growth = d.h_central / default.steps[k - 1].h_central - 1.0;
        let per_transit = growth * d.b / (level.u_e * dt);
        assert!(
            growth > 0.0 && per_transit < GROWTH_PER_TRANSIT,
            "level {k}: growth {growth}, {per_transit} a transit"
        );
        assert_eq!(
            d.domain, n.domain,
            "level {k}: below the threshold as never"
        );
        let range = r / (4.0 * d.b);
        assert!(d.domain.1 < 0.2 * range, "level {k}: {:?}", d.domain);
        // A level whose film clearly grew in the step before (by more than 1e-3: the rule
        // reads the film at x = 0 interpolated on the grid, the result its own measure).
        if k >= 2 && wide.steps[k - 1].h_central > (1.0 + 1e-3) * wide.steps[k - 2].h_central {
            let g = &wide.steps[k];
            assert!(
                spans_the_range(g, r),
                "level {k}: {:?} against ±{range}",
                g.domain
            );
            widened += 1;
        }
    }
    assert!(widened >= 2, "{widened} levels widened");
}

/// The wide domain does not depend on the time step: the entrainment speed grows as
/// `e^{σt}` with `σ = 1000 s⁻¹`, so the film grows by several per cent in the time `b/u_e`
/// the lubricant takes to cross a half-width. Solved with steps of 100 µs and of 25 µs, every
/// level from 300 µs on spans the parabolic gap's whole range in both runs, although with the
/// shorter steps the film grows by under 2 % a step (a threshold per step would keep the
/// steady domain there, and the two runs' films would differ by the domain alone).
#[test]
fn the_wide_domain_does_not_depend_on_the_time_step() {
    let (lub, ep) = (Lubricant::paper(), contact::paper_e_prime());
    let (w, r, sigma) = (1e5, 0.02, 1e3);
    let run = |dt: f64, n: usize| {
        let levels: Vec<TimeLevel> = (0..n)
            .map(|k| TimeLevel {
                t: dt * k as f64,
                load_per_length: w,
                radius: r,
                u_e: (sigma * dt * k as f64).exp(),
                u_s: 0.0,
            })
            .collect();
        let o = TransientOptions::default().with_nodes(1025);
        solve_transient(&levels, ep, &lub, &o).expect("converges")
    };
    let (coarse, fine) = (run(1e-4, 6), run(2.5e-5, 21));
    // The film takes a few transits to respond, and the rule reads the growth of the step
    // before: every level is wide from the third coarse step (300 µs) and from the eighth
    // fine one (200 µs).
    for (k, s) in coarse.steps.iter().enumerate().skip(3) {
        assert!(spans_the_range(s, r), "100 µs, level {k}: {:?}", s.domain);
    }
    let mut slow_steps = 0;
    for (k, s) in fine.steps.iter().enumerate().skip(8) {
        assert!(spans_the_range(s, r), "25 µs, level {k}: {:?}", s.domain);
        let growth = s.h_central / fine.steps[k - 1].h_central - 1.0;
        assert!(growth > 0.0, "25 µs, level {k}: growth {growth}");
        if growth < GROWTH_PER_TRANSIT {
            slow_steps += 1;
        }
    }
    assert!(
        slow_steps >= 10,
        "{slow_steps} levels grew by under 2 % a step"
    );
    // The same physical times (every fourth fine level): the same film within 2 %.
    for (k, c) in coarse.steps.iter().enumerate().skip(3) {
        let f = &fine.steps[4 * k];
        let d = f.h_min / c.h_min - 1.0;
        eprintln!(
            "t = {:.1e} s: h_min {:.4e} / {:.4e} m ({d:+.2e})",
            c.t, c.h_min, f.h_min
        );
        assert!(d.abs() < 0.02, "t = {} s: {d:e}", c.t);
    }
}

/// A contact that does not change keeps its film and its steady domain: the first level after
/// the steady start judges the growth by Moes' film at the two levels' conditions, so the
/// formula's own error (here, at a light load, Moes' film is well above the solved one) does
/// not read as growth and widen the domain.
#[test]
fn a_constant_contact_is_not_read_as_growing() {
    let (lub, ep) = (Lubricant::paper(), contact::paper_e_prime());
    let (w, r, u) = (2e4, 0.02, 2.0);
    let levels: Vec<TimeLevel> = (0..4)
        .map(|k| TimeLevel {
            t: 1e-4 * k as f64,
            load_per_length: w,
            radius: r,
            u_e: u,
            u_s: 0.0,
        })
        .collect();
    let o = TransientOptions::default().with_nodes(513);
    let run = solve_transient(&levels, ep, &lub, &o).expect("converges");
    let c = ehl::LineContact::new(w, r, u, ep).expect("contact");
    let moes = ehl::formulas::moes_h_central(c.moes_m(lub.eta0), c.moes_l(lub.eta0, lub.alpha()));
    let solved = run.steps[0].h_central * r / (c.hertz_half_width() * c.hertz_half_width());
    assert!(
        moes > (1.0 + GROWTH_PER_TRANSIT) * solved,
        "Moes {moes} against the solved {solved}"
    );
    let range = r / (4.0 * c.hertz_half_width());
    for (k, s) in run.steps.iter().enumerate().skip(1) {
        assert!(
            s.domain.1 < 0.5 * range,
            "level {k}: {:?} (range ±{range})",
            s.domain
        );
        assert!(s.resolution.adequate, "level {k}: {:?}", s.resolution);
        let change = s.h_min / run.steps[0].h_min - 1.0;
        assert!(
            change.abs() < 1e-3,
            "level {k}: the film moved by {change:e}"
        );
    }
}

//! The traction of solved profiles against closed forms.
//!
//! 1. Rigid, isoviscous line contact (Martin 1916) with the inlet truncated at `x_a`: the film
//!    is `h = h₀(1 + x̄²)`, `x̄ = x/√(2Rh₀)`, and the steady Reynolds equation integrates to
//!    `p′ = 12 η u_e (h − h_m)/h³`, with the exit `x̄_e` (`p = p′ = 0`, `h_m = h(x_e)`) fixed
//!    by `∫_{x̄_a}^{x̄_e} [(1+x̄²)⁻² − (1+x̄_e²)(1+x̄²)⁻³] dx̄ = 0`. Then, with
//!    `I_n = ∫ (1+x̄²)⁻ⁿ dx̄` in closed form,
//!    - rolling traction `F_p = ∫ (h/2) p′ dx = 6 η u_e √(2R/h₀) [I₁ − (1+x̄_e²) I₂]_{x̄_a}^{x̄_e}`;
//!    - sliding traction with the JFO-filled outlet (`θ = h_m/h` beyond `x_e`)
//!      `F_c = η u_s √(2R/h₀) ([I₁]_{x̄_a}^{x̄_e} + (1+x̄_e²) [I₂]_{x̄_e}^{x̄_b})`.
//!
//!    The discrete solution (Newton, 1025 nodes, second-order wedge, inlet at −40 film
//!    lengths) and the traction's second-order differences agree with these to 0.06 %
//!    (measured −0.021 % for F_p, +0.056 % for F_c; x̄_e = 0.47512, the discrete rupture node
//!    at 0.48055): tolerance 0.2 %.
//! 2. A piezoviscous (Barus) EHL contact in sliding with the limiting shear stress: the film is
//!    Newtonian-stiff in the Hertzian zone, so the traction there is `τ_L0 + Λ p`, and the
//!    friction coefficient is about `Λ` (measured 0.0744 at w = 2e5 N/m, R = 20 mm,
//!    u_e = 2 m/s, u_s = 4 m/s, the paper's oil; the capped zone is 1.61 b wide): above
//!    0.95 Λ and below `Λ + τ_L0 ℓ/w` plus the uncapped inlet and outlet Couette traction.

use ehl::contact::paper_e_prime;
use ehl::traction::limiting_shear::LimitingShear;
use ehl::traction::newtonian::Newtonian;
use ehl::traction::{FilmProfile, TractionConditions, TractionProfile, film_traction};
use ehl::{Density, Domain, Elasticity, LineContact, Lubricant, Solver, SteadyOptions, Viscosity};

/// `∫ (1+x²)⁻¹`, `∫ (1+x²)⁻²`, `∫ (1+x²)⁻³` antiderivatives.
fn i1(x: f64) -> f64 {
    x.atan()
}
fn i2(x: f64) -> f64 {
    let q = 1.0 + x * x;
    x / (2.0 * q) + 0.5 * x.atan()
}
fn i3(x: f64) -> f64 {
    let q = 1.0 + x * x;
    x / (4.0 * q * q) + 3.0 * x / (8.0 * q) + 3.0 / 8.0 * x.atan()
}

/// The exit `x̄_e` of the truncated Martin problem with inlet `x̄_a`.
fn exit(xa: f64) -> f64 {
    let g = |xe: f64| (i2(xe) - i2(xa)) - (1.0 + xe * xe) * (i3(xe) - i3(xa));
    let (mut lo, mut hi) = (0.0, 2.0);
    assert!(g(lo) > 0.0 && g(hi) < 0.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

#[test]
fn martin_rolling_and_sliding_traction() {
    let (eta, r) = (0.0411, 0.02);
    let lub = Lubricant::new(eta, Viscosity::Constant, Density::Incompressible).unwrap();
    let c = LineContact::from_moes(1.0, 0.0, r, paper_e_prime(), eta, 0.0, 1.0).unwrap();
    let hm = std::f64::consts::PI * 2.4475 / 8.0;
    let l = (2.0 * hm).sqrt();
    let mut opts = SteadyOptions::default();
    opts.nodes = 1025;
    opts.solver = Solver::Newton;
    opts.elasticity = Elasticity::Rigid;
    opts.domain = Domain::Fixed(-40.0 * l, 1.5);
    let s = ehl::solve_steady(&c, &lub, &opts).unwrap();
    // The rigid film h = h₀ + x²/2R.
    let h0 =
        s.h.iter()
            .zip(&s.x)
            .map(|(h, x)| h - x * x / (2.0 * r))
            .sum::<f64>()
            / s.h.len() as f64;
    for (h, x) in s.h.iter().zip(&s.x) {
        assert!((h - x * x / (2.0 * r) - h0).abs() < 1e-9 * h0);
    }
    let scale = (2.0 * r * h0).sqrt();
    let xa = s.x[0] / scale;
    let xb = s.x[s.x.len() - 1] / scale;
    let xe = exit(xa);
    let u_e = c.entrainment_speed;
    let u_s = 2.0 * u_e;
    let eta_v = vec![eta; s.x.len()];
    let prof = FilmProfile {
        x: &s.x,
        p: &s.p,
        h: &s.h,
        eta: &eta_v,
    };
    let cond = TractionConditions {
        sliding_speed: u_s,
        entrainment_speed: u_e,
        load_per_length: c.load_per_length,
    };
    let mut out = TractionProfile::new();
    let f = film_traction(&prof, &cond, &Newtonian, &mut out).unwrap();
    let k = (2.0 * r / h0).sqrt();
    let q = 1.0 + xe * xe;
    let fp = 6.0 * eta * u_e * k * ((i1(xe) - i1(xa)) - q * (i2(xe) - i2(xa)));
    let fc = eta * u_s * k * ((i1(xe) - i1(xa)) + q * (i2(xb) - i2(xe)));
    let xr = f.rupture_x_m.unwrap() / scale;
    eprintln!(
        "x̄_a {xa:.3}, x̄_e {xe:.5} (discrete rupture {xr:.5}); F_p {:.6e} vs {fp:.6e} ({:+.3e}); \
         F_c {:.6e} vs {fc:.6e} ({:+.3e}); μ {:.4e}",
        f.poiseuille_n_per_m,
        f.poiseuille_n_per_m / fp - 1.0,
        f.couette_n_per_m,
        f.couette_n_per_m / fc - 1.0,
        f.friction_coefficient
    );
    assert!((f.poiseuille_n_per_m / fp - 1.0).abs() < 2e-3);
    assert!((f.couette_n_per_m / fc - 1.0).abs() < 2e-3);
    // The discrete free boundary within two grid steps of the exact one.
    let dx = (s.x[1] - s.x[0]) / scale;
    assert!((xr - xe).abs() < 2.0 * dx, "{xr} vs {xe}");
    // Wall forces: F_a − F_b = 2 F_p without a cap.
    assert!((f.on_a_n_per_m - f.on_b_n_per_m - 2.0 * f.poiseuille_n_per_m).abs() < 1e-9 * fc);
}

#[test]
fn limiting_shear_friction_of_a_piezoviscous_sliding_contact() {
    let lub = Lubricant::paper();
    let c = LineContact::new(2e5, 0.02, 2.0, paper_e_prime()).unwrap();
    let s = ehl::solve_steady(&c, &lub, &SteadyOptions::default()).unwrap();
    let eta: Vec<f64> = s.eta_bar.iter().map(|e| e * lub.eta0).collect();
    let prof = FilmProfile {
        x: &s.x,
        p: &s.p,
        h: &s.h,
        eta: &eta,
    };
    let cond = TractionConditions {
        sliding_speed: 4.0,
        entrainment_speed: 2.0,
        load_per_length: c.load_per_length,
    };
    let ls = LimitingShear::with_defaults(Newtonian);
    let mut out = TractionProfile::new();
    let f = film_traction(&prof, &cond, &ls, &mut out).unwrap();
    let dx = s.x[1] - s.x[0];
    // Capped nodes: where the Couette stress reaches τ_L.
    let capped: Vec<usize> = (0..s.x.len())
        .filter(|&i| out.tau_couette[i].abs() >= ls.limit(s.p[i]) * (1.0 - 1e-12))
        .collect();
    let width = capped.len() as f64 * dx;
    let mu = f.friction_coefficient;
    let lambda = LimitingShear::<Newtonian>::DEFAULT_SLOPE;
    let upper = lambda * f.fluid_load_n_per_m / c.load_per_length
        + LimitingShear::<Newtonian>::DEFAULT_TAU_L0_PA * width / c.load_per_length;
    // The uncapped (inlet, outlet) Couette traction, summed directly.
    let free: f64 = (0..s.x.len())
        .filter(|i| !capped.contains(i))
        .map(|i| out.fill[i] * out.tau_couette[i] * dx)
        .sum();
    eprintln!(
        "μ = {mu:.5} (Λ = {lambda}, capped width {:.3} b, free Couette {:.3e} N/m, fluid load \
         {:.6e} of {:.6e} N/m)",
        width / s.scales.b,
        free,
        f.fluid_load_n_per_m,
        c.load_per_length
    );
    assert!(width > 1.5 * s.scales.b, "the Hertzian zone is capped");
    assert!(mu > 0.95 * lambda, "{mu}");
    assert!(
        mu < upper + free / c.load_per_length + 1e-3,
        "{mu} vs {upper}"
    );
    // Newtonian traction would be absurd (the piezoviscous η of ~1e8 Pa·s).
    let g = film_traction(&prof, &cond, &Newtonian, &mut out).unwrap();
    assert!(g.friction_coefficient > 100.0 * mu);
}

//! Valve spring: modal against finite differences against the exact harmonic response of the
//! damped wave equation; quasi-static limit; surge frequency; rate; Coulomb damping.

use std::f64::consts::PI;
use valvetrain::spring::{EndMotion, EndState, SpringControl, simulate};
use valvetrain::{AngleGrid, CoilSpring, Damping, FollowerKind, SpringModel, ValveTrain};

/// Minimal complex arithmetic for the exact solution.
#[derive(Clone, Copy, Debug)]
struct C(f64, f64);
impl C {
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn div(self, o: C) -> C {
        let d = o.0 * o.0 + o.1 * o.1;
        C(
            (self.0 * o.0 + self.1 * o.1) / d,
            (self.1 * o.0 - self.0 * o.1) / d,
        )
    }
    fn scale(self, s: f64) -> C {
        C(self.0 * s, self.1 * s)
    }
    fn sqrt(self) -> C {
        let r = (self.0 * self.0 + self.1 * self.1).sqrt();
        let re = ((r + self.0) / 2.0).sqrt();
        let im = ((r - self.0) / 2.0).sqrt().copysign(self.1);
        C(re, im)
    }
    fn sin(self) -> C {
        C(self.0.sin() * self.1.cosh(), self.0.cos() * self.1.sinh())
    }
    fn cos(self) -> C {
        C(self.0.cos() * self.1.cosh(), -self.0.sin() * self.1.sinh())
    }
    fn expi(t: f64) -> C {
        C(t.cos(), t.sin())
    }
}

/// x_v = X sin Ω t.
struct Harmonic {
    amp: f64,
    omega: f64,
}

impl EndMotion for Harmonic {
    fn period_s(&self) -> f64 {
        2.0 * PI / self.omega
    }
    fn at(&self, t: f64) -> EndState {
        let (s, c) = (self.omega * t).sin_cos();
        EndState {
            x: self.amp * s,
            v: self.amp * self.omega * c,
            a: -self.amp * self.omega * self.omega * s,
        }
    }
    fn velocity_steps(&self) -> Vec<(f64, f64)> {
        Vec::new()
    }
}

/// Exact steady state of α′² y_ξξ = y_tt + β y_t, y(0) = X e^{iΩt}, y(L) = 0:
/// y = X e^{iΩt} sin k(L − ξ) / sin kL, k = √(Ω² − iβΩ)/α′, so
/// F_valve − F₀ = Im[K L X k cot(kL) e^{iΩt}], F_seat − F₀ = Im[K L X k / sin(kL) e^{iΩt}].
fn exact(spring: &CoilSpring, amp: f64, omega: f64, t: f64) -> (f64, f64) {
    let (k, l, a, b) = (
        spring.stiffness_n_per_m(),
        spring.wire_length_m(),
        spring.wave_speed_m_per_s(),
        spring.beta_per_s(),
    );
    let kw = C(omega * omega, -b * omega).sqrt().scale(1.0 / a);
    let kl = kw.scale(l);
    let e = C::expi(omega * t);
    let fv = kw.mul(kl.cos()).div(kl.sin()).mul(e).scale(k * l * amp);
    let fs = kw.div(kl.sin()).mul(e).scale(k * l * amp);
    (spring.preload_n() + fv.1, spring.preload_n() + fs.1)
}

fn harmonic_case(freq_hz: f64, model: SpringModel, tol: f64) {
    let spring = CoilSpring::paper();
    let motion = Harmonic {
        amp: 1e-3,
        omega: 2.0 * PI * freq_hz,
    };
    let control = SpringControl {
        steps_per_period: 2000,
        periodicity_tolerance: 1e-10,
        min_periods: 3,
        max_periods: 2000,
    };
    let r = simulate(&spring, model, &motion, &control).unwrap();
    assert!(
        r.converged,
        "{} periods, periodicity {}",
        r.periods_run, r.periodicity
    );
    let mut amp_v: f64 = 0.0;
    for i in 0..200 {
        amp_v = amp_v.max(
            (exact(&spring, 1e-3, motion.omega, r.period_s * i as f64 / 200.0).0 - 450.0).abs(),
        );
    }
    let mut worst: f64 = 0.0;
    for i in 0..200 {
        let t = r.period_s * (i as f64 + 0.5) / 200.0;
        let (ev, es) = exact(&spring, 1e-3, motion.omega, t);
        let (gv, gs) = r.at(t);
        worst = worst.max((gv - ev).abs()).max((gs - es).abs());
    }
    assert!(
        worst <= tol * amp_v,
        "{} at {freq_hz} Hz: worst error {worst} N vs amplitude {amp_v} N",
        model.name()
    );
}

// Tolerances are relative to the valve-end force amplitude. Modal (40 modes + static
// correction, exact propagator for linear forcing over 2000 steps): 1e-4. Finite differences
// (200 segments, Courant number just below 1, one-sided second-order end differences): 2e-3.
#[test]
fn modal_matches_exact_harmonic_response_below_surge() {
    harmonic_case(200.0, SpringModel::DEFAULT_MODAL, 1e-4);
}

#[test]
fn modal_matches_exact_harmonic_response_above_surge() {
    harmonic_case(500.0, SpringModel::DEFAULT_MODAL, 1e-4);
}

#[test]
fn finite_differences_match_exact_harmonic_response() {
    harmonic_case(200.0, SpringModel::DEFAULT_FD, 2e-3);
    harmonic_case(500.0, SpringModel::DEFAULT_FD, 2e-3);
}

#[test]
fn modal_and_finite_differences_agree_on_the_paper_cam() {
    // The paper's train at 5000 rpm (strong surge, velocity steps at ±60°): the two
    // independent solvers agree in RMS over the 0.1° grid to 0.5 % of the spring-force range.
    // Pointwise they may differ by up to the height of the force front that each velocity
    // step launches along the wire, ΔF = K L Δẋ_v / α′ (a travelling discontinuity: Gibbs
    // ringing for 40 modes, a few cells of smearing for finite differences); bound 1.5 ΔF.
    let grid = AngleGrid::revolution(0.1f64.to_radians()).unwrap();
    let modal = ValveTrain::paper(FollowerKind::Flat)
        .contact_history(5000.0, &grid)
        .unwrap();
    let fd = ValveTrain::paper(FollowerKind::Flat)
        .with_spring_model(SpringModel::FiniteDifference { segments: 400 })
        .contact_history(5000.0, &grid)
        .unwrap();
    let (lo, hi) = modal
        .rows
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| {
            (a.min(r.spring_force_valve_n), b.max(r.spring_force_valve_n))
        });
    let s = CoilSpring::paper();
    let front =
        s.stiffness_n_per_m() * s.wire_length_m() * modal.impulses[0].valve_velocity_jump_m_per_s
            / s.wave_speed_m_per_s();
    assert!((front - 27.8).abs() < 0.1, "{front}");
    let (mut sum_v, mut sum_s) = (0.0, 0.0);
    for (m, f) in modal.rows.iter().zip(&fd.rows) {
        let dv = (m.spring_force_valve_n - f.spring_force_valve_n).abs();
        let ds = (m.spring_force_seat_n - f.spring_force_seat_n).abs();
        assert!(
            dv < 1.5 * front && ds < 1.5 * front,
            "theta {}: {dv} {ds}",
            m.theta_rad.to_degrees()
        );
        sum_v += dv * dv;
        sum_s += ds * ds;
    }
    let n = modal.rows.len() as f64;
    assert!(
        (sum_v / n).sqrt() < 0.005 * (hi - lo),
        "rms valve {}",
        (sum_v / n).sqrt()
    );
    assert!(
        (sum_s / n).sqrt() < 0.005 * (hi - lo),
        "rms seat {}",
        (sum_s / n).sqrt()
    );
}

#[test]
fn low_speed_limit_is_the_static_spring() {
    // At 1 camshaft rpm inertia (~m_s ω² l″/3 ~ 1e-5 N) and the damping force
    // (~β m_s ẋ_v / 3 ~ 7e-3 N, linear in speed) are negligible: F = F₀ + K x_v to 1e-4 of
    // K · max x_v (= 346 N), for both solvers. (The explicit FD step is CFL-limited, so its
    // cost grows as segments² / rpm: 16 segments here.)
    let grid = AngleGrid::revolution(0.5f64.to_radians()).unwrap();
    for model in [
        SpringModel::DEFAULT_MODAL,
        SpringModel::FiniteDifference { segments: 16 },
    ] {
        let h = ValveTrain::paper(FollowerKind::Flat)
            .with_spring_model(model)
            .contact_history(1.0, &grid)
            .unwrap();
        let k = h.spring.stiffness_n_per_m;
        let scale = k * h.summary().max_valve_lift_m;
        for r in &h.rows {
            let stat = 450.0 + k * r.valve_lift_m;
            assert!(
                (r.spring_force_valve_n - stat).abs() < 1e-4 * scale,
                "{} {r:?}",
                model.name()
            );
            assert!((r.spring_force_seat_n - stat).abs() < 1e-4 * scale);
            assert_eq!(r.spring_force_massless_n, stat);
        }
    }
}

#[test]
fn rate_follows_eq_20() {
    // Eq. (20) by hand with Table 1: K = 8.3e10 · 5.166e-3⁴ / (64 · 15.56e-3³ · 6)
    // = 40 863.5 N/m, the default of docs/formulation.md §13. Tolerance 1e-9 relative (round-off).
    let s = CoilSpring::paper();
    let by_hand = 8.3e10 * 5.166e-3f64.powi(4) / (64.0 * 15.56e-3f64.powi(3) * 6.0);
    assert!((s.stiffness_n_per_m() - by_hand).abs() < 1e-9 * by_hand);
    assert!((s.stiffness_n_per_m() - 40_863.5).abs() < 0.5);
}

#[test]
fn first_surge_frequency_matches_closed_forms() {
    // f₁ = α′/(2L) (Eq. 22) = 323.1 Hz, docs/formulation.md §13. The lumped closed form
    // ½ √(K/m_s) neglects the d² term of Eq. (22): the two differ by
    // √(8r²/(8r² + d²)) = 0.99312 here (exact identity, tolerance 1e-12).
    let s = CoilSpring::paper();
    let f1 = s.surge_frequency_hz(1);
    assert!((f1 - 323.1).abs() < 0.1, "{f1}");
    let lumped = 0.5 * (s.stiffness_n_per_m() / s.active_mass_kg()).sqrt();
    let (d, r): (f64, f64) = (5.166e-3, 15.56e-3);
    let ratio = (8.0 * r * r / (8.0 * r * r + d * d)).sqrt();
    assert!((f1 / lumped - ratio).abs() < 1e-12);
    assert!((s.surge_frequency_hz(3) - 3.0 * f1).abs() < 1e-9);
}

#[test]
fn free_surge_after_closing_rings_at_the_first_mode() {
    // The finite-difference spring (which knows no mode shapes) rings freely on the base
    // circle after the valve closes (x_v = 0 there); its zero crossings give the damped
    // first-mode frequency f_d = √(ω₁² − β²/4)/(2π) to 0.5 %.
    let s = CoilSpring::paper();
    let train = ValveTrain::paper(FollowerKind::Flat).with_spring_model(SpringModel::DEFAULT_FD);
    let resp = train.spring_response(1000.0).unwrap();
    // Time 0 is θ = −180°; the valve closes at θ = 60°, i.e. t = 240°/ω. Use θ = 70°..175°.
    let omega = 1000.0 * 2.0 * PI / 60.0;
    let (t0, t1) = (250f64.to_radians() / omega, 355f64.to_radians() / omega);
    let n = 20000;
    let mut crossings = Vec::new();
    let mut prev: Option<(f64, f64)> = None;
    for i in 0..=n {
        let t = t0 + (t1 - t0) * i as f64 / n as f64;
        let f = resp.at(t).1 - 450.0;
        if let Some((pt, pf)) = prev
            && pf.signum() != f.signum()
        {
            crossings.push(pt + (t - pt) * pf / (pf - f));
        }
        prev = Some((t, f));
    }
    assert!(crossings.len() >= 6, "{crossings:?}");
    let period =
        2.0 * (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    let w1 = s.surge_omega(1);
    let b = s.beta_per_s();
    let fd = (w1 * w1 - b * b / 4.0).sqrt() / (2.0 * PI);
    assert!(
        (1.0 / period - fd).abs() < 0.005 * fd,
        "{} vs {fd}",
        1.0 / period
    );
}

#[test]
fn coulomb_damping_follows_eq_24_and_23() {
    // ε = 4 μ F /(π ω₁ Y₀), β = 32 r² ε /(π d² ρ (8r² + d²)), by hand for μ = 0.1,
    // F = 50 N/m, Y₀ = 0.5 mm (tolerance 1e-12 relative).
    let s = CoilSpring::paper()
        .with_damping(Damping::Coulomb {
            friction_coefficient: 0.1,
            normal_force_per_length_n_per_m: 50.0,
            amplitude_m: 5e-4,
        })
        .unwrap();
    let w1 = PI * s.wave_speed_m_per_s() / s.wire_length_m();
    let eps = 4.0 * 0.1 * 50.0 / (PI * w1 * 5e-4);
    let (d, r, rho) = (5.166e-3, 15.56e-3, 7850.0);
    let beta = 32.0 * r * r * eps / (PI * d * d * rho * (8.0 * r * r + d * d));
    assert!((s.beta_per_s() - beta).abs() < 1e-12 * beta);
    // Default: ζ₁ = 0.05, β = 2 ζ₁ ω₁.
    assert!((CoilSpring::paper().beta_per_s() - 0.1 * w1).abs() < 1e-9);
}

/// The modal model starts its second revolution from the exact periodic state, so that a
/// lightly damped spring (ζ₁ = 0.002: revolutions from rest alone still change the force by
/// 56 % of its range after 20 of them at 200 Hz) repeats to rounding after the minimum of
/// three revolutions and matches the exact harmonic response (reference: the closed form
/// `exact` above; tolerance 1e-4 of the amplitude, as for ζ₁ = 0.05).
#[test]
fn modal_periodic_start_settles_a_lightly_damped_spring_at_once() {
    let spring = CoilSpring::paper()
        .with_damping(Damping::ModalRatio(0.002))
        .unwrap();
    let motion = Harmonic {
        amp: 1e-3,
        omega: 2.0 * PI * 200.0,
    };
    let control = SpringControl {
        steps_per_period: 2000,
        periodicity_tolerance: 1e-10,
        min_periods: 3,
        max_periods: 20,
    };
    let r = simulate(&spring, SpringModel::DEFAULT_MODAL, &motion, &control).unwrap();
    assert!(
        r.converged && r.periods_run == 3 && r.periodicity < 1e-12,
        "{} periods, periodicity {}",
        r.periods_run,
        r.periodicity
    );
    let (mut amp_v, mut worst) = (0.0f64, 0.0f64);
    for i in 0..200 {
        let t = r.period_s * (i as f64 + 0.5) / 200.0;
        let (ev, es) = exact(&spring, 1e-3, motion.omega, t);
        let (gv, gs) = r.at(t);
        amp_v = amp_v.max((ev - spring.preload_n()).abs());
        worst = worst.max((gv - ev).abs()).max((gs - es).abs());
    }
    assert!(
        worst <= 1e-4 * amp_v,
        "worst error {worst} N vs amplitude {amp_v} N"
    );
}

#[test]
fn spring_reaches_a_periodic_state_and_reports_it() {
    let grid = AngleGrid::revolution(0.1f64.to_radians()).unwrap();
    for model in [SpringModel::DEFAULT_MODAL, SpringModel::DEFAULT_FD] {
        let h = ValveTrain::paper(FollowerKind::Roller)
            .with_spring_model(model)
            .contact_history(3000.0, &grid)
            .unwrap();
        assert!(h.spring_run.converged, "{:?}", h.spring_run);
        assert!(h.spring_run.periodicity <= 1e-6 && h.spring_run.revolutions >= 3);
    }
    assert!(
        CoilSpring::new(
            5e-3,
            2e-3,
            6.0,
            8e10,
            7850.0,
            400.0,
            Damping::ModalRatio(0.05)
        )
        .is_err(),
        "wire thicker than the coil"
    );
}

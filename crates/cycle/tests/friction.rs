//! Friction over the cam cycle (`cycle::friction`, `docs/cycle.md`).
//!
//! 1. Constant conditions (the coupling test's contact held at every angle): each angle's
//!    friction is the steady film's traction, and the boundary friction is `μ_b W_a`.
//! 2. Energy (flat follower, the paper's valve train): `∮ T_f dθ = ∮ F_t u_s dt` — the torque
//!    integral of the viscous and boundary parts against the friction work at the contact,
//!    with `u_s` from the valve train's kinematics, both by the trapezoidal rule on the same
//!    angles (tolerance 1e-9 relative: the two integrands are equal angle by angle when
//!    `u_s = ω (R_b + l)`, the flat follower's sliding speed).
//! 3. Rough surfaces reduce λ and give an asperity share and boundary friction; λ > 4
//!    everywhere gives < 1 % of the load to the asperities.
//!
//! Coarse grids (65 nodes, a fixed domain, a 2° step) keep these fast; the paper study's
//! figures are printed by the `friction_study` example.

use cycle::{CycleOptions, FrictionOptions, Roughness, run_cycle, run_history};
use ehl::{Lubricant, TransientOptions};
use valvetrain::torque::{CamGeometry, RollerBearing};
use valvetrain::{AngleGrid, FollowerKind, ValveTrain};

fn coarse(step_deg: f64) -> CycleOptions {
    CycleOptions {
        step_deg,
        ehl: TransientOptions::default()
            .with_nodes(65)
            .with_domain(-4.5, 4.5),
        quasi_steady: false,
        error_estimate: false,
        ..CycleOptions::default()
    }
}

#[test]
fn constant_conditions_give_the_steady_traction_and_boundary_friction() {
    let train = ValveTrain::paper(FollowerKind::Flat);
    let grid = AngleGrid::new(-4f64.to_radians(), 1f64.to_radians(), 6).unwrap();
    let mut history = train.contact_history(3000.0, &grid).unwrap();
    let (w, r, u, us) = (1.2e5, 0.02, 2.0, 3.0);
    for row in &mut history.rows {
        row.load_per_length_n_per_m = w;
        row.contact_load_n = w * history.cam_width_m;
        row.reduced_radius_m = r;
        row.u_e_m_per_s = u;
        row.u_s_m_per_s = us;
    }
    let width = history.cam_width_m;
    let mut opts = coarse(1.0);
    opts.quasi_steady = true;
    opts.friction = FrictionOptions {
        roughness: Some(Roughness::new(0.3e-6, 0.3e-6)),
        boundary_friction_coefficient: 0.12,
        geometry: Some(CamGeometry::of(&train, RollerBearing::default())),
        ..FrictionOptions::default()
    };
    let res = run_history(history, &Lubricant::paper(), &opts, &|_| {}).expect("cycle");
    for row in &res.rows {
        let tr = row.transient.traction.expect("traction");
        let st = row.steady_friction.expect("steady friction");
        // Viscous traction of the transient level = the steady one (squeeze vanishes): 1e-4.
        let f = row.friction.expect("friction").contact;
        assert!((f.viscous_n_per_m / st.viscous_n_per_m - 1.0).abs() < 1e-4);
        assert_eq!(f.viscous_n_per_m, tr.couette_n_per_m);
        // Boundary friction and coefficient by their definitions (exact arithmetic).
        let wa = row.transient.asperity_load;
        assert!(wa > 0.0 && f.asperity_load_fraction == wa / w);
        assert_eq!(f.boundary_n_per_m, 0.12 * wa);
        assert_eq!(f.friction_coefficient, (tr.couette_n_per_m + 0.12 * wa) / w);
        assert_eq!(f.friction_force_n, (tr.couette_n_per_m + 0.12 * wa) * width);
        let sigma = (2.0f64).sqrt() * 0.3e-6;
        assert!((f.lambda_ratio.unwrap() - row.transient.h_min / sigma).abs() < 1e-12);
    }
    assert!(res.rows.iter().all(|r| r.friction.is_some()));
}

#[test]
fn flat_follower_energy_balance() {
    let train = ValveTrain::paper(FollowerKind::Flat);
    let mut opts = coarse(2.0);
    opts.friction.roughness = Some(Roughness::new(0.2e-6, 0.2e-6));
    let res = run_cycle(&train, &Lubricant::paper(), &opts).expect("cycle");
    let rev = res.revolution.expect("revolution energy");
    // ∮ F_t u_s dt on the rows (trapezoidal, the gaps between rows in contact only: the
    // angles outside carry no force).
    let mut work = 0.0;
    let mut torque = 0.0;
    for w in res.rows.windows(2) {
        let (a, b) = (w[0].friction.unwrap(), w[1].friction.unwrap());
        let dt = w[1].time_s - w[0].time_s;
        let fa = a.torque.tangential_force_n * w[0].u_s;
        let fb = b.torque.tangential_force_n * w[1].u_s;
        work += 0.5 * (fa + fb) * dt;
        let dth = (w[1].theta_deg - w[0].theta_deg).to_radians();
        torque += 0.5
            * (a.torque.viscous_nm
                + a.torque.boundary_nm
                + b.torque.viscous_nm
                + b.torque.boundary_nm)
            * dth;
    }
    eprintln!(
        "flat follower, 3000 rpm: ∮T_f dθ {torque:.6e} J, ∮F u_s dt {work:.6e} J; per rev: \
         viscous {:.4e} J, boundary {:.4e} J, rolling {:.4e} J, mean friction power {:.3} W",
        rev.viscous_j, rev.boundary_j, rev.rolling_j, rev.mean_friction_power_w
    );
    assert!(work > 0.0);
    assert!((torque / work - 1.0).abs() < 1e-9, "{torque} vs {work}");
    // The revolution's viscous + boundary energy is the same integral (the rows' ends carry
    // the force of the first and last loaded angle over half a step more: 1.3 % here).
    let rev_vb = rev.viscous_j + rev.boundary_j;
    assert!((rev_vb / torque - 1.0).abs() < 0.05, "{rev_vb} vs {torque}");
}

#[test]
fn roughness_gives_asperity_share_only_below_lambda_four() {
    let train = ValveTrain::paper(FollowerKind::Flat);
    let lub = Lubricant::paper();
    let mut opts = coarse(4.0);
    // Very smooth surfaces: λ > 4 everywhere.
    opts.friction.roughness = Some(Roughness::new(0.01e-6, 0.01e-6));
    let smooth = run_cycle(&train, &lub, &opts).expect("cycle");
    for r in &smooth.rows {
        let f = r.friction.unwrap().contact;
        if f.lambda_ratio.unwrap() > 4.0 {
            assert!(f.asperity_load_fraction < 0.01, "{f:?}");
        }
    }
    // Rough surfaces: λ small near the nose, the asperities carry a share there.
    opts.friction.roughness = Some(Roughness::new(0.4e-6, 0.4e-6));
    let rough = run_cycle(&train, &lub, &opts).expect("cycle");
    let lam_min = rough
        .rows
        .iter()
        .map(|r| r.friction.unwrap().contact.lambda_ratio.unwrap())
        .fold(f64::INFINITY, f64::min);
    let share_max = rough
        .rows
        .iter()
        .map(|r| r.friction.unwrap().contact.asperity_load_fraction)
        .fold(0.0, f64::max);
    eprintln!("rough: λ_min {lam_min:.3}, largest asperity share {share_max:.3e}");
    assert!(lam_min < 1.0 && share_max > 1e-3);
    let rev = rough.revolution.unwrap();
    assert!(rev.boundary_j > 0.0);
}

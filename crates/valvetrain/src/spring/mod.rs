//! Valve spring with distributed mass, stiffness and damping (Hanachi & Freudenstein 1986;
//! paper Eqs. 19–24; `docs/formulation.md` §7).
//!
//! Symbols (SI): wire diameter `d` (m), mean coil radius `r` (m), active coils `N_a`, shear
//! modulus `G` (Pa), wire density `ρ` (kg/m³), preload `F₀` (N). Along the wire
//! `ξ ∈ [0, L]`, `L = 2π r N_a` (m); `y(ξ, t)` (m) is the axial deflection of the coil at `ξ`,
//! positive in compression (valve opening).
//!
//! - Wave equation `α′² y_ξξ = y_tt + β y_t` (Eq. 21), wave speed along the wire
//!   `α′ = d √(G / (ρ (8r² + d²)))` (m/s, Eq. 22), damping `β` (1/s, Eq. 23).
//! - Rate `K = G d⁴ / (64 r³ N_a)` (N/m, Eq. 20); surge frequencies `f_n = n α′ / (2L)` (Hz).
//! - Boundary conditions: `y(0, t) = x_v(t)` (valve end, driven), `y(L, t) = 0` (seat).
//! - Forces (compressive positive): `F_valve = F₀ − K L y_ξ(0, t)`,
//!   `F_seat = F₀ − K L y_ξ(L, t)`; quasi-static limit `F = F₀ + K x_v`.
//!
//! Damping ([`Damping`]): a first-mode damping ratio `ζ₁` (`β = 2 ζ₁ ω₁`, default 0.05), a
//! given `β`, or Coulomb friction as equivalent viscous damping (Eq. 24):
//! `ε = 4 μ F / (π ω Y₀)` with `μ` the friction coefficient, `F` the normal (rubbing) force per
//! unit wire length (N/m), `ω` the first surge circular frequency and `Y₀` the vibration
//! amplitude (m); then `β = 32 r² ε / (π d² ρ (8r² + d²))` (Eq. 23), `ε` in kg/(m·s).
//!
//! Solvers ([`SpringModel`]): [`modal`] (exact in space, exact velocity steps),
//! [`finite_difference`] (explicit central differences, CFL ≤ 1), [`massless`] (`F₀ + K x_v`).
//! Each runs whole periods of the end motion until the force repeats to a tolerance
//! ([`SpringControl`]) and returns a periodic [`SpringResponse`]: the finite differences and
//! the first period of the modal model from rest, the modal model's second period from its
//! exact periodic state ([`modal`]).

pub mod finite_difference;
pub mod massless;
pub mod modal;

use crate::error::{ValveTrainError, check_non_negative, check_positive};
use std::f64::consts::PI;

/// Damping of the spring wave equation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Damping {
    /// First-mode damping ratio `ζ₁`: `β = 2 ζ₁ ω₁`.
    ModalRatio(f64),
    /// The coefficient `β` itself, 1/s.
    Beta(f64),
    /// Coulomb friction as equivalent viscous damping (Eq. 24) at the first surge frequency.
    Coulomb {
        /// Friction coefficient `μ`.
        friction_coefficient: f64,
        /// Normal force per unit wire length `F`, N/m.
        normal_force_per_length_n_per_m: f64,
        /// Vibration amplitude `Y₀`, m.
        amplitude_m: f64,
    },
}

/// A helical valve spring, validated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoilSpring {
    wire_diameter_m: f64,
    mean_coil_radius_m: f64,
    active_coils: f64,
    shear_modulus_pa: f64,
    density_kg_per_m3: f64,
    preload_n: f64,
    damping: Damping,
}

impl CoilSpring {
    /// The paper's spring (Table 1: d = 5.166 mm, r = 15.56 mm, G′ = 8.3e10 Pa) with the
    /// `docs/formulation.md` §13 defaults: 6 active coils, 7850 kg/m³, 450 N preload, ζ₁ = 0.05.
    pub fn paper() -> Self {
        Self::new(
            5.166e-3,
            15.56e-3,
            6.0,
            8.3e10,
            7850.0,
            450.0,
            Damping::ModalRatio(0.05),
        )
        .expect("paper spring is valid")
    }

    /// A validated spring.
    pub fn new(
        wire_diameter_m: f64,
        mean_coil_radius_m: f64,
        active_coils: f64,
        shear_modulus_pa: f64,
        density_kg_per_m3: f64,
        preload_n: f64,
        damping: Damping,
    ) -> Result<Self, ValveTrainError> {
        check_positive("wire_diameter_m", wire_diameter_m)?;
        check_positive("mean_coil_radius_m", mean_coil_radius_m)?;
        check_positive("active_coils", active_coils)?;
        check_positive("shear_modulus_pa", shear_modulus_pa)?;
        check_positive("density_kg_per_m3", density_kg_per_m3)?;
        check_non_negative("preload_n", preload_n)?;
        if wire_diameter_m >= 2.0 * mean_coil_radius_m {
            return Err(ValveTrainError::InvalidParameter {
                name: "wire_diameter_m",
                value: wire_diameter_m,
                valid: "< 2 * mean_coil_radius_m",
            });
        }
        match damping {
            Damping::ModalRatio(z) => {
                check_non_negative("damping_ratio", z)?;
            }
            Damping::Beta(b) => {
                check_non_negative("damping_beta_per_s", b)?;
            }
            Damping::Coulomb {
                friction_coefficient,
                normal_force_per_length_n_per_m,
                amplitude_m,
            } => {
                check_non_negative("coulomb_friction_coefficient", friction_coefficient)?;
                check_non_negative(
                    "coulomb_normal_force_per_length_n_per_m",
                    normal_force_per_length_n_per_m,
                )?;
                check_positive("coulomb_amplitude_m", amplitude_m)?;
            }
        }
        let spring = Self {
            wire_diameter_m,
            mean_coil_radius_m,
            active_coils,
            shear_modulus_pa,
            density_kg_per_m3,
            preload_n,
            damping,
        };
        for (quantity, value) in [
            ("stiffness_n_per_m", spring.stiffness_n_per_m()),
            ("wire_length_m", spring.wire_length_m()),
            ("active_mass_kg", spring.active_mass_kg()),
            ("wave_speed_m_per_s", spring.wave_speed_m_per_s()),
            ("first surge frequency (Hz)", spring.surge_frequency_hz(1)),
        ] {
            if !(value.is_finite() && value >= f64::MIN_POSITIVE) {
                return Err(ValveTrainError::SpringConstant { quantity, value });
            }
        }
        Ok(spring)
    }

    /// A copy with another preload `F₀` (N, ≥ 0).
    pub fn with_preload(mut self, preload_n: f64) -> Result<Self, ValveTrainError> {
        self.preload_n = check_non_negative("preload_n", preload_n)?;
        Ok(self)
    }

    /// A copy with another damping.
    pub fn with_damping(self, damping: Damping) -> Result<Self, ValveTrainError> {
        Self::new(
            self.wire_diameter_m,
            self.mean_coil_radius_m,
            self.active_coils,
            self.shear_modulus_pa,
            self.density_kg_per_m3,
            self.preload_n,
            damping,
        )
    }

    /// Preload `F₀`, N.
    pub fn preload_n(&self) -> f64 {
        self.preload_n
    }

    /// The damping specification.
    pub fn damping(&self) -> Damping {
        self.damping
    }

    /// Rate `K = G d⁴ / (64 r³ N_a)`, N/m (Eq. 20).
    pub fn stiffness_n_per_m(&self) -> f64 {
        let (d, r) = (self.wire_diameter_m, self.mean_coil_radius_m);
        self.shear_modulus_pa * d.powi(4) / (64.0 * r.powi(3) * self.active_coils)
    }

    /// Active wire length `L = 2π r N_a`, m.
    pub fn wire_length_m(&self) -> f64 {
        2.0 * PI * self.mean_coil_radius_m * self.active_coils
    }

    /// Wave speed along the wire `α′ = d √(G / (ρ (8r² + d²)))`, m/s (Eq. 22).
    pub fn wave_speed_m_per_s(&self) -> f64 {
        let (d, r) = (self.wire_diameter_m, self.mean_coil_radius_m);
        d * (self.shear_modulus_pa / (self.density_kg_per_m3 * (8.0 * r * r + d * d))).sqrt()
    }

    /// Mass of the active coils `ρ (π d²/4) L`, kg.
    pub fn active_mass_kg(&self) -> f64 {
        self.density_kg_per_m3 * PI * self.wire_diameter_m.powi(2) / 4.0 * self.wire_length_m()
    }

    /// Surge circular frequency of mode `n ≥ 1`, `ω_n = n π α′ / L`, rad/s.
    pub fn surge_omega(&self, n: usize) -> f64 {
        n as f64 * PI * self.wave_speed_m_per_s() / self.wire_length_m()
    }

    /// Surge frequency of mode `n ≥ 1`, Hz.
    pub fn surge_frequency_hz(&self, n: usize) -> f64 {
        self.surge_omega(n) / (2.0 * PI)
    }

    /// The damping coefficient `β`, 1/s.
    pub fn beta_per_s(&self) -> f64 {
        match self.damping {
            Damping::ModalRatio(z) => 2.0 * z * self.surge_omega(1),
            Damping::Beta(b) => b,
            Damping::Coulomb {
                friction_coefficient,
                normal_force_per_length_n_per_m,
                amplitude_m,
            } => {
                let eps = 4.0 * friction_coefficient * normal_force_per_length_n_per_m
                    / (PI * self.surge_omega(1) * amplitude_m);
                let (d, r) = (self.wire_diameter_m, self.mean_coil_radius_m);
                32.0 * r * r * eps / (PI * d * d * self.density_kg_per_m3 * (8.0 * r * r + d * d))
            }
        }
    }
}

/// Which spring solver.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpringModel {
    /// Modal expansion with `modes` modes plus a static correction for the rest.
    Modal {
        /// Number of modes kept.
        modes: usize,
    },
    /// Explicit central differences with `segments` wire segments.
    FiniteDifference {
        /// Number of segments along the wire.
        segments: usize,
    },
    /// A massless linear spring `F₀ + K x_v`.
    Massless,
}

impl SpringModel {
    /// Default modal model: 40 modes.
    pub const DEFAULT_MODAL: SpringModel = SpringModel::Modal { modes: 40 };
    /// Default finite-difference model: 200 segments.
    pub const DEFAULT_FD: SpringModel = SpringModel::FiniteDifference { segments: 200 };

    /// `"modal"`, `"finite_difference"` or `"massless"`.
    pub fn name(&self) -> &'static str {
        match self {
            SpringModel::Modal { .. } => "modal",
            SpringModel::FiniteDifference { .. } => "finite_difference",
            SpringModel::Massless => "massless",
        }
    }
}

/// Valve-end displacement, velocity and acceleration at one time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EndState {
    /// `x_v`, m.
    pub x: f64,
    /// `ẋ_v`, m/s.
    pub v: f64,
    /// `ẍ_v`, m/s².
    pub a: f64,
}

/// The periodic motion imposed at the valve end of the spring.
pub trait EndMotion {
    /// Period `T`, s.
    fn period_s(&self) -> f64;
    /// State at time `t ∈ [0, T]` (one-sided dwell values exactly at a velocity step).
    fn at(&self, t: f64) -> EndState;
    /// Velocity steps `(t ∈ [0, T), Δẋ_v in m/s)`, sorted by time.
    fn velocity_steps(&self) -> Vec<(f64, f64)>;
}

/// Time stepping and periodicity control of a spring run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringControl {
    /// Time steps per period (modal; the FD solver takes the CFL-limited step), ≥ 16.
    pub steps_per_period: usize,
    /// Stop when the largest force change between two periods, over the force range, is
    /// below this.
    pub periodicity_tolerance: f64,
    /// Minimum periods run (≥ 2).
    pub min_periods: usize,
    /// Maximum periods run.
    pub max_periods: usize,
}

impl Default for SpringControl {
    fn default() -> Self {
        Self {
            steps_per_period: 7200,
            periodicity_tolerance: 1e-6,
            min_periods: 3,
            max_periods: 200,
        }
    }
}

/// The periodic spring response over one period, on a uniform time grid.
#[derive(Clone, Debug, PartialEq)]
pub struct SpringResponse {
    /// Period, s.
    pub period_s: f64,
    /// Valve-end force at `t_k = k T / n`, `k = 0..n` (n + 1 values, last = first period end), N.
    pub force_valve_n: Vec<f64>,
    /// Seat force on the same grid, N.
    pub force_seat_n: Vec<f64>,
    /// Periods simulated.
    pub periods_run: usize,
    /// Largest force change between the last two periods over the force range.
    pub periodicity: f64,
    /// `periodicity ≤ tolerance` was reached.
    pub converged: bool,
}

impl SpringResponse {
    /// `(F_valve, F_seat)` at time `t` (wrapped into the period), linear interpolation.
    pub fn at(&self, t: f64) -> (f64, f64) {
        let n = self.force_valve_n.len() - 1;
        let s = t.rem_euclid(self.period_s) / self.period_s * n as f64;
        let i = (s.floor() as usize).min(n - 1);
        let f = s - i as f64;
        let lerp = |v: &[f64]| v[i] + f * (v[i + 1] - v[i]);
        (lerp(&self.force_valve_n), lerp(&self.force_seat_n))
    }
}

/// Runs `model` on `spring` driven by `motion`.
pub fn simulate(
    spring: &CoilSpring,
    model: SpringModel,
    motion: &dyn EndMotion,
    control: &SpringControl,
) -> Result<SpringResponse, ValveTrainError> {
    if control.steps_per_period < 16 {
        return Err(ValveTrainError::InvalidParameter {
            name: "steps_per_period",
            value: control.steps_per_period as f64,
            valid: ">= 16",
        });
    }
    check_positive("periodicity_tolerance", control.periodicity_tolerance)?;
    check_positive("period_s", motion.period_s())?;
    let max = crate::error::MAX_SPRING_STEPS;
    let steps = match model {
        // The finite-difference step is CFL-limited (`finite_difference::simulate`).
        SpringModel::FiniteDifference { segments } => {
            (motion.period_s() * spring.wave_speed_m_per_s() * segments as f64
                / spring.wire_length_m())
            .ceil()
        }
        _ => control.steps_per_period as f64,
    };
    if steps.is_nan() || steps > max as f64 {
        return Err(ValveTrainError::TooLarge {
            what: "time steps per period of the spring",
            count: steps,
            max,
        });
    }
    match model {
        SpringModel::Modal { modes } => {
            if modes == 0 {
                return Err(ValveTrainError::InvalidParameter {
                    name: "modes",
                    value: 0.0,
                    valid: ">= 1",
                });
            }
            Ok(modal::simulate(spring, modes, motion, control))
        }
        SpringModel::FiniteDifference { segments } => {
            if segments < 4 {
                return Err(ValveTrainError::InvalidParameter {
                    name: "segments",
                    value: segments as f64,
                    valid: ">= 4",
                });
            }
            Ok(finite_difference::simulate(
                spring, segments, motion, control,
            ))
        }
        SpringModel::Massless => Ok(massless::simulate(spring, motion, control)),
    }
}

/// Largest change between two periods relative to the force range (0 for a constant force).
pub(crate) fn periodicity_measure(prev: &[f64], cur: &[f64]) -> f64 {
    let (lo, hi) = cur
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let range = (hi - lo).max(1e-12);
    prev.iter()
        .zip(cur)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / range
}

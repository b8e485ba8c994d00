//! The specification as it is written (stage 1): one serde struct per TOML section, every
//! key optional (unset keys take the paper's defaults in [`crate::validate`]), unknown keys
//! refused (`deny_unknown_fields`), every dimensional key unit-suffixed.
//!
//! A new section is one struct here, one field of [`RawSpec`] and one validation function.

use serde::Deserialize;
use std::path::PathBuf;

/// The whole file.
#[derive(Debug, Default, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSpec {
    #[serde(default)]
    pub camshaft: RawCamshaft,
    #[serde(default)]
    pub cam: RawCam,
    #[serde(default)]
    pub lift: RawLift,
    #[serde(default)]
    pub follower: RawFollower,
    #[serde(default)]
    pub rocker: RawRocker,
    #[serde(default)]
    pub spring: RawSpring,
    #[serde(default)]
    pub masses: RawMasses,
    #[serde(default)]
    pub contact: RawContact,
    #[serde(default)]
    pub lubricant: RawLubricant,
    #[serde(default)]
    pub materials: RawMaterials,
    #[serde(default)]
    pub numerics: RawNumerics,
    #[serde(default)]
    pub surfaces: crate::friction::RawSurfaces,
    #[serde(default)]
    pub friction: crate::friction::RawFriction,
}

/// Pressure–viscosity law in the file.
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[derive(Debug, Default, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ViscosityName {
    /// η = η₀.
    Constant,
    /// η = η₀ exp(αp).
    #[default]
    Barus,
    /// Roelands, z from α and p₀ = 1.96e8 Pa.
    Roelands,
}

/// Pressure–density law in the file.
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[derive(Debug, Default, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum DensityName {
    /// ρ = ρ₀.
    #[default]
    Incompressible,
    /// Dowson–Higginson ρ/ρ₀ = (5.9e8 + 1.34p)/(5.9e8 + p).
    DowsonHigginson,
}

/// `[lubricant]`.
#[derive(Debug, Default, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawLubricant {
    /// Ambient viscosity, Pa·s (default 0.0411, Table 1).
    pub eta0_pa_s: Option<f64>,
    /// Pressure–viscosity coefficient, 1/Pa (default 2.42e-8, Table 1).
    pub alpha_per_pa: Option<f64>,
    /// `"barus"` (default) | `"roelands"` | `"constant"`.
    pub viscosity_law: Option<ViscosityName>,
    /// `"incompressible"` (default) | `"dowson_higginson"`.
    pub density_law: Option<DensityName>,
}

/// `[materials]`.
#[derive(Debug, Default, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMaterials {
    /// Cam Young's modulus, Pa (default 2e11).
    pub cam_youngs_modulus_pa: Option<f64>,
    /// Cam Poisson ratio (default 0.3).
    pub cam_poisson_ratio: Option<f64>,
    /// Follower Young's modulus, Pa (default 2e11).
    pub follower_youngs_modulus_pa: Option<f64>,
    /// Follower Poisson ratio (default 0.3).
    pub follower_poisson_ratio: Option<f64>,
}

/// Time scheme in the file.
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[derive(Debug, Default, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum SchemeName {
    /// Backward Euler (the paper's).
    Bdf1,
    /// Second-order backward differences.
    #[default]
    Bdf2,
}

/// Per-level solver in the file.
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[derive(Debug, Default, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum MethodName {
    /// Damped Newton on the finest grid (dense, O(N³): the oracle; slow above N ≈ 513).
    Newton,
    /// Newton–multigrid with a full-multigrid start.
    #[default]
    Multigrid,
}

/// `[numerics]`.
#[derive(Debug, Default, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawNumerics {
    /// Cam angle step, degrees (default 0.5; `--step-deg` overrides).
    pub step_deg: Option<f64>,
    /// Grid nodes (default 513; `--nodes` overrides).
    pub nodes: Option<usize>,
    /// Fixed domain start in Hertzian half-widths of each angle, in [-200, -1] (given with
    /// `domain_max_half_widths`; neither: each level's flooded domain).
    pub domain_min_half_widths: Option<f64>,
    /// Fixed domain end in Hertzian half-widths, in [1, 200].
    pub domain_max_half_widths: Option<f64>,
    /// `"bdf2"` (default) | `"bdf1"` (the paper's backward Euler).
    pub scheme: Option<SchemeName>,
    /// `"multigrid"` (default: Newton–multigrid) | `"newton"` (dense Newton, the oracle).
    pub method: Option<MethodName>,
    /// Newton steps per angle (default 40).
    pub max_iterations: Option<usize>,
    /// Relative residual and load tolerance (default: the EHL library's).
    pub tolerance: Option<f64>,
    /// Solve the quasi-steady problem at every angle (default true).
    pub quasi_steady: Option<bool>,
    /// Estimate each angle's discretisation error from companion runs on the grid with half
    /// the intervals (default true).
    pub error_estimate: Option<bool>,
}

/// `[camshaft]`.
#[derive(Debug, Default, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCamshaft {
    /// Camshaft speed, rev/min (default 3000; `--rpm` overrides).
    pub rpm: Option<f64>,
}

/// `[cam]`.
#[derive(Debug, Default, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCam {
    /// Base-circle radius, m (default 0.018, Table 1).
    pub base_circle_radius_m: Option<f64>,
}

/// Lift law kind.
#[derive(Debug, Default, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum LiftKind {
    /// Paper Eq. (1).
    #[default]
    Paper,
    /// `max_lift_m · Σ coefficients[k] x^powers[k]`, `x = θ/half_event_deg`.
    Polynomial,
    /// CSV `theta_deg, lift_mm`, periodic cubic spline.
    Table,
}

/// `[lift]`.
#[derive(Debug, Default, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawLift {
    pub law: Option<LiftKind>,
    pub max_lift_m: Option<f64>,
    pub half_event_deg: Option<f64>,
    pub powers: Option<Vec<u32>>,
    pub coefficients: Option<Vec<f64>>,
    /// Path of the lift table, relative to the configuration file.
    pub table_csv: Option<PathBuf>,
}

/// Follower kind in the file.
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum FollowerName {
    Flat,
    Roller,
}

/// `[follower]`.
#[derive(Debug, Default, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFollower {
    /// `"flat"` (default) or `"roller"`; `--follower` overrides.
    pub kind: Option<FollowerName>,
    /// Flat follower face radius, m (default 0.018).
    pub face_radius_m: Option<f64>,
    /// Roller radius, m (default 0.010, Table 1).
    pub roller_radius_m: Option<f64>,
}

/// Rocker kind.
#[derive(Debug, Default, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum RockerKind {
    #[default]
    Constant,
    Planar,
}

/// `[rocker]`.
#[derive(Debug, Default, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawRocker {
    pub kind: Option<RockerKind>,
    /// Constant ratio (default 8.47/9.48 = 0.8935).
    pub ratio: Option<f64>,
    /// Pushrod arm, m (default 0.02739, Table 1 `l_l`).
    pub pushrod_arm_m: Option<f64>,
    /// Planar: valve arm, m.
    pub valve_arm_m: Option<f64>,
    /// Planar: pushrod-arm angle above horizontal at rest, degrees (default 0).
    pub pushrod_arm_angle_deg: Option<f64>,
    /// Planar: valve-arm angle above horizontal at rest, degrees (default 0).
    pub valve_arm_angle_deg: Option<f64>,
}

/// Spring solver in the file.
#[derive(Debug, Default, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum SpringModelName {
    #[default]
    Modal,
    FiniteDifference,
    Massless,
}

/// `[spring]`.
#[derive(Debug, Default, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSpring {
    pub model: Option<SpringModelName>,
    pub modes: Option<usize>,
    pub segments: Option<usize>,
    pub wire_diameter_m: Option<f64>,
    pub mean_coil_radius_m: Option<f64>,
    pub active_coils: Option<f64>,
    pub shear_modulus_pa: Option<f64>,
    pub density_kg_per_m3: Option<f64>,
    pub preload_n: Option<f64>,
    /// First-mode damping ratio (default 0.05). At most one of the three damping forms.
    pub damping_ratio: Option<f64>,
    pub damping_beta_per_s: Option<f64>,
    pub coulomb_friction_coefficient: Option<f64>,
    pub coulomb_normal_force_per_length_n_per_m: Option<f64>,
    pub coulomb_amplitude_m: Option<f64>,
    pub steps_per_revolution: Option<usize>,
    pub periodicity_tolerance: Option<f64>,
    pub max_revolutions: Option<usize>,
}

/// `[masses]`.
#[derive(Debug, Default, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMasses {
    pub valve_kg: Option<f64>,
    pub retainer_kg: Option<f64>,
    /// Default 0.050 (flat) or 0.100 (roller).
    pub tappet_kg: Option<f64>,
    pub pushrod_kg: Option<f64>,
    pub rocker_inertia_kg_m2: Option<f64>,
}

/// `[contact]`.
#[derive(Debug, Default, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawContact {
    /// Cam width, m (default 0.015).
    pub cam_width_m: Option<f64>,
    /// Base-circle follower load (hydraulic lifter), N (default 0: mechanical lash).
    pub lifter_preload_n: Option<f64>,
    /// Include the train inertia in the load (default true; the paper: false).
    pub include_inertia: Option<bool>,
}

impl From<FollowerName> for valvetrain::FollowerKind {
    fn from(f: FollowerName) -> Self {
        match f {
            FollowerName::Flat => valvetrain::FollowerKind::Flat,
            FollowerName::Roller => valvetrain::FollowerKind::Roller,
        }
    }
}

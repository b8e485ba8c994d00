//! `camehl figures`: regenerates all the paper's figures in `--out DIR` (SVG + PNG):
//!
//! - `fig01_valve_lift`: valve lift of both followers (Fig. 1);
//! - `fig05_cam_profiles`: the generated cam profiles (Fig. 5);
//! - `fig08_spring_force`: spring force at the valve at each speed against the massless
//!   spring (Fig. 8);
//! - per speed, from `camehl cycle` runs of both followers: `fig09_w_star_<rpm>`,
//!   `fig10_u_star_<rpm>`, `fig11_film_flat_<rpm>`, `fig12_film_roller_<rpm>`,
//!   `fig13_x_h_min_flat_<rpm>`, `fig14_x_h_min_roller_<rpm>`, `snapshots_<f>_<rpm>`, with the
//!   cycle CSV, profile and `.npy` files and one `summary.json` for all runs.
//!
//! A run whose follower separates is a result, not an error: it is reported on stderr and in
//! `summary.json` (status `separated`, with the angles), its film figures are left out, and
//! the exit status stays 0. A run whose transient solver fails is drawn up to the failed angle
//! and the exit status is 1.

use crate::bail_input;
use crate::config::{self, Overrides, Spec};
use crate::cycle::{self, FollowerChoice};
use crate::plot::{Legend, LinePlot, LineStyle, Series};
use anyhow::Context;
use std::path::{Path, PathBuf};
use valvetrain::{AngleGrid, FollowerKind};

/// Flags of `camehl figures`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Output folder (created if missing).
    #[arg(long, default_value = "figures")]
    pub out: PathBuf,
    /// Camshaft speeds, rev/min.
    #[arg(long, value_delimiter = ',', default_value = "500,3000,5000")]
    pub rpm: Vec<f64>,
    /// Configuration file (TOML) instead of the paper's valve train; both followers are run.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Cam-angle step of the cycle runs, degrees (default 0.5).
    #[arg(long)]
    pub step_deg: Option<f64>,
    /// Grid nodes of the EHL problem (default 513).
    #[arg(long)]
    pub nodes: Option<usize>,
    /// Paper-axis angles (deg) of the pressure/film snapshots.
    #[arg(long, value_delimiter = ',', default_value = "60,90,120")]
    pub profiles_at: Vec<f64>,
    /// No progress bar and no table on stdout.
    #[arg(long)]
    pub quiet: bool,
}

/// Runs the subcommand.
pub fn run(args: &Args) -> anyhow::Result<()> {
    if args.rpm.is_empty() {
        bail_input!("--rpm: give at least one speed");
    }
    let spec = config::load(args.config.as_deref())?;
    let mut jobs = Vec::new();
    for &rpm in &args.rpm {
        let a = cycle::Args {
            out: args.out.clone(),
            rpm: Some(rpm),
            follower: Some(FollowerChoice::Both),
            preset: None,
            config: args.config.clone(),
            step_deg: args.step_deg,
            nodes: args.nodes,
            profiles_at: args.profiles_at.clone(),
            quiet: args.quiet,
            no_plots: false,
        };
        jobs.extend(cycle::jobs(&a)?);
    }
    let out = &args.out;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    kinematic_figures(out, &spec, &args.rpm)?;
    let finished = cycle::run_jobs(jobs, !args.quiet)?;
    cycle::write_all(out, &finished, true)?;
    if !args.quiet {
        cycle::print_table(&finished);
        eprintln!("figures written to {}", out.display());
    }
    let (separated, rest): (Vec<_>, Vec<_>) = finished
        .into_iter()
        .partition(|f| matches!(f.outcome, cycle::Outcome::Separated { .. }));
    if let Err(e) = cycle::report_failures(&separated, out) {
        eprintln!("note: {e}");
    }
    cycle::report_failures(&rest, out)
}

/// Figs. 1, 5 and 8 (valve train only).
fn kinematic_figures(out: &Path, spec: &Spec, speeds: &[f64]) -> anyhow::Result<()> {
    let kinds = [FollowerKind::Flat, FollowerKind::Roller];
    let trains = kinds
        .iter()
        .map(|&k| {
            spec.valve_train(&Overrides {
                follower: Some(k),
                ..Default::default()
            })
            .map(|s| s.train)
            .map_err(config::input)
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    // Fig. 1: valve lift, paper axis φ = θ + 90°.
    let phi: Vec<f64> = (0..=360).map(|i| f64::from(i) * 0.5).collect();
    LinePlot {
        title: "Valve lift (Fig. 1)".into(),
        x_label: "Cam angle (deg)".into(),
        y_label: "Valve lift (mm)".into(),
        series: kinds
            .iter()
            .zip(&trains)
            .enumerate()
            .map(|(i, (k, t))| {
                Series::new(
                    &format!("{} follower", k.name()),
                    phi.iter()
                        .map(|&p| (p, t.valve_lift_m((p - 90.0).to_radians()) * 1e3))
                        .collect(),
                    if i == 0 {
                        LineStyle::Solid
                    } else {
                        LineStyle::Dashed
                    },
                )
            })
            .collect(),
        x_range: Some((0.0, 180.0)),
        legend: Legend::UpperRight,
        ..LinePlot::default()
    }
    .write(&out.join("fig01_valve_lift"))?;
    // Fig. 5: cam profiles in the cam frame (nose along +y).
    let mut series = Vec::new();
    let mut extent = 0.0f64;
    for (k, t) in kinds.iter().zip(&trains) {
        let pts: Vec<(f64, f64)> = t
            .cam_profile(1441)
            .with_context(|| format!("{} cam profile", k.name()))?
            .iter()
            .map(|[x, y]| (x * 1e3, y * 1e3))
            .collect();
        extent = pts
            .iter()
            .fold(extent, |m, (x, y)| m.max(x.abs()).max(y.abs()));
        let mut closed = pts;
        closed.push(closed[0]);
        series.push(Series::solid(&format!("{} follower cam", k.name()), closed));
    }
    let rb = trains[0].cam.base_circle_radius_m * 1e3;
    series.push(Series::new(
        "base circle",
        (0..=720)
            .map(|i| {
                let a = f64::from(i).to_radians() / 2.0;
                (rb * a.cos(), rb * a.sin())
            })
            .collect(),
        LineStyle::Dotted,
    ));
    let e = (extent * 1.1 / 5.0).ceil() * 5.0;
    LinePlot {
        title: "Cam profiles (Fig. 5)".into(),
        x_label: "x (mm)".into(),
        y_label: "y (mm)".into(),
        series,
        x_range: Some((-e, e)),
        y_range: Some((-e, e)),
        legend: Legend::LowerRight,
        size: Some((760, 800)),
        ..LinePlot::default()
    }
    .write(&out.join("fig05_cam_profiles"))?;
    // Fig. 8: spring force at the valve against the massless spring.
    let grid = AngleGrid::revolution(0.25f64.to_radians())
        .map_err(|e| anyhow::anyhow!("angle grid: {e}"))?;
    let mut series = Vec::new();
    let mut massless = None;
    for &rpm in speeds {
        let h = trains[0]
            .contact_history(rpm, &grid)
            .with_context(|| format!("spring response at {rpm} rpm"))?;
        let pick = |f: &dyn Fn(&valvetrain::ContactRow) -> f64| -> Vec<(f64, f64)> {
            h.rows
                .iter()
                .map(|r| (r.phi_deg(), f(r)))
                .filter(|(p, _)| (0.0..=180.0).contains(p))
                .collect()
        };
        series.push(Series::solid(
            &format!("{rpm} rpm"),
            pick(&|r| r.spring_force_valve_n),
        ));
        massless.get_or_insert_with(|| pick(&|r| r.spring_force_massless_n));
    }
    if let Some(m) = massless {
        series.push(Series::dashed("massless spring", m).with_color((0, 0, 0)));
    }
    LinePlot {
        title: "Spring force at the valve (Fig. 8)".into(),
        x_label: "Cam angle (deg)".into(),
        y_label: "Spring force (N)".into(),
        series,
        x_range: Some((0.0, 180.0)),
        legend: Legend::UpperLeft,
        ..LinePlot::default()
    }
    .write(&out.join("fig08_spring_force"))?;
    Ok(())
}

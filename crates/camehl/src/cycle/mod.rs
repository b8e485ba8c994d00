//! `camehl cycle`: the film over the valve event, transient beside quasi-steady and the
//! formulas, for one or both followers (the paper's study with no arguments).
//!
//! Files in `--out DIR` (default `results`), each written atomically, `<f>` the follower and
//! `<rpm>` the camshaft speed:
//! - `cycle_<f>_<rpm>.csv`: one row per cam angle ([`writers::COLUMNS`]); empty cells where there is no
//!   value (no contact load: every EHL column; no steady solution: the `_steady_` columns;
//!   u_e = 0: `moes_m`);
//! - `profiles_<f>_<rpm>_<angle>deg.csv`: transient pressure and film at the `--profiles-at`
//!   angles (paper axis), columns `x_m, x_over_b, p_pa, h_m`;
//! - `transient_<f>_<rpm>_{x,p,h}.npy`: every level's transient profile (levels × nodes, SI),
//!   with `transient_<f>_<rpm>_angle_deg.npy` (levels × 1) giving each row's angle;
//! - `summary.json`: per run the inputs, the extremes, the solver statistics, the steady
//!   failures with reasons, the angles without contact, and a failure or separation report
//!   ([`summary`]);
//! - plots (SVG + PNG): `fig09_w_star_<rpm>`, `fig10_u_star_<rpm>`, `fig11_film_flat_<rpm>`,
//!   `fig12_film_roller_<rpm>`, `fig13_x_h_min_flat_<rpm>`, `fig14_x_h_min_roller_<rpm>`,
//!   `snapshots_<f>_<rpm>` (the figures of the followers run).
//!
//! Exit status 1 when a follower separates from the cam (the angles are reported, the CSV keeps
//! the kinematics with empty film cells) or when the transient fails at an angle (the rows
//! before it are kept); 2 for bad input.
//!
//! This module validates the flags into one [`Job`] per follower, runs the jobs on their own
//! threads with a progress bar, hands the results to the writers and reports failures; the
//! other jobs have their own modules: [`writers`] (CSV and `.npy`), [`summary`] (the typed
//! `summary.json`), [`plots`] and [`table`] (stdout).

mod friction_out;
mod friction_plots;
mod plots;
pub(crate) mod summary;
mod table;
pub(crate) mod writers;

pub(crate) use table::print_table;

use crate::bail_input;
use crate::config::{self, Overrides, Preset};
use crate::output::write_json;
use anyhow::Context;
use cycle::{CycleError, CycleOptions, CycleResult, Progress};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;
use valvetrain::{ContactHistory, FollowerKind, ValveTrain};

/// Which followers to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FollowerChoice {
    Flat,
    Roller,
    Both,
}

/// Flags of `camehl cycle`.
#[derive(clap::Args, Debug, Clone)]
pub struct Args {
    /// Output folder (created if missing).
    #[arg(long, default_value = "results")]
    pub out: PathBuf,
    /// Camshaft speed, rev/min (overrides `[camshaft] rpm`; default 3000).
    #[arg(long)]
    pub rpm: Option<f64>,
    /// Followers to run (default: both; with --preset or --config, that one's follower).
    #[arg(long, value_enum)]
    pub follower: Option<FollowerChoice>,
    /// A built-in valve train.
    #[arg(long, value_enum, conflicts_with = "config")]
    pub preset: Option<Preset>,
    /// Configuration file (TOML); every key optional with the paper's defaults.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Cam-angle step, degrees (overrides `[numerics] step_deg`; default 0.5).
    #[arg(long)]
    pub step_deg: Option<f64>,
    /// Grid nodes of the EHL problem (overrides `[numerics] nodes`; default 513).
    #[arg(long)]
    pub nodes: Option<usize>,
    /// Paper-axis angles (deg, nose at 90) of the profile files and snapshots.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "60,90,120",
        allow_hyphen_values = true
    )]
    pub profiles_at: Vec<f64>,
    /// No progress bar and no table on stdout.
    #[arg(long)]
    pub quiet: bool,
    /// Do not draw the plots.
    #[arg(long)]
    pub no_plots: bool,
}

/// One follower's validated job.
pub(crate) struct Job {
    pub kind: FollowerKind,
    pub rpm: f64,
    pub train: ValveTrain,
    pub opts: CycleOptions,
    pub lubricant: ehl::Lubricant,
    pub source: String,
}

impl Job {
    /// The file stem of the run's outputs, `<follower>_<rpm>`.
    fn stem(&self) -> String {
        format!("{}_{}", self.kind.name(), self.rpm)
    }
}

/// What came out of one follower's run.
pub(crate) enum Outcome {
    /// Every angle in contact was computed.
    Done(Box<CycleResult>),
    /// The follower leaves the cam: the contact history (as computed, negative loads kept)
    /// and the separation ranges, θ in degrees.
    Separated {
        history: Box<ContactHistory>,
        ranges_theta_deg: Vec<[f64; 2]>,
    },
    /// The transient solver failed at `theta_deg`; `partial` holds the rows before it.
    Failed {
        partial: Box<CycleResult>,
        theta_deg: f64,
        residual: Option<f64>,
        source: ehl::EhlError,
    },
}

/// A job with its outcome and wall time (s).
pub(crate) struct Finished {
    pub job: Job,
    pub outcome: Outcome,
    pub wall_s: f64,
}

/// Runs the subcommand.
pub fn run(args: &Args) -> anyhow::Result<()> {
    let jobs = jobs(args)?;
    let finished = run_jobs(jobs, !args.quiet)?;
    let out = &args.out;
    write_all(out, &finished, !args.no_plots)?;
    if !args.quiet {
        print_table(&finished);
        friction_out::print_friction_table(&finished);
    }
    report_failures(&finished, out)
}

/// Validates the flags into one job per follower.
pub(crate) fn jobs(args: &Args) -> anyhow::Result<Vec<Job>> {
    let spec = match (&args.config, args.preset) {
        (Some(p), _) => config::read(p)?,
        (None, Some(p)) => p.spec(),
        (None, None) => config::Spec::default().with_source("paper study".into()),
    };
    let source = spec.source().to_string();
    let kinds: Vec<FollowerKind> = match args.follower {
        Some(FollowerChoice::Flat) => vec![FollowerKind::Flat],
        Some(FollowerChoice::Roller) => vec![FollowerKind::Roller],
        Some(FollowerChoice::Both) => vec![FollowerKind::Flat, FollowerKind::Roller],
        None if args.config.is_some() || args.preset.is_some() => {
            vec![spec.follower_kind(&Overrides::default())]
        }
        None => vec![FollowerKind::Flat, FollowerKind::Roller],
    };
    if let Some(rpm) = args.rpm {
        config::check_rpm("--rpm", rpm)?;
    }
    crate::util::check_output_dir("--out", &args.out)?;
    let profiles_at_theta_deg = args
        .profiles_at
        .iter()
        .map(|&phi| {
            if !(phi.is_finite() && (-90.0..=270.0).contains(&phi)) {
                bail_input!(
                    "--profiles-at {phi:?}: must be in [-90, 270] degrees (paper axis, nose at 90)"
                );
            }
            Ok(phi - 90.0)
        })
        .collect::<anyhow::Result<Vec<f64>>>()?;
    let overrides = Overrides {
        follower: None,
        rpm: args.rpm,
        step_deg: args.step_deg,
        nodes: args.nodes,
    };
    let ehl = spec.ehl(&overrides).map_err(config::input)?;
    kinds
        .into_iter()
        .map(|kind| {
            let vt = spec
                .valve_train(&Overrides {
                    follower: Some(kind),
                    ..overrides
                })
                .map_err(config::input)?;
            check_resources(
                args.step_deg.is_some(),
                args.nodes.is_some(),
                &vt.train,
                ehl.step_deg,
                &ehl.transient,
            )?;
            Ok(Job {
                kind,
                rpm: vt.rpm,
                train: vt.train,
                opts: CycleOptions {
                    rpm: vt.rpm,
                    step_deg: ehl.step_deg,
                    ehl: {
                        let mut t = ehl.transient.clone();
                        t.keep_all_profiles = true;
                        t
                    },
                    e_prime: ehl.e_prime,
                    profiles_at_theta_deg: profiles_at_theta_deg.clone(),
                    quasi_steady: ehl.quasi_steady,
                    error_estimate: ehl.error_estimate,
                    friction: ehl.friction,
                },
                lubricant: ehl.lubricant,
                source: source.clone(),
            })
        })
        .collect()
}

/// Refuses a step and node count whose memory or worst-case work over the cycle's angles
/// exceeds the budgets ([`crate::limits`]: the transient and quasi-steady solver states, every
/// angle's profile kept for the `.npy` files, the history), and a node count with a poor
/// multigrid hierarchy.
pub(crate) fn check_resources(
    step_given: bool,
    nodes_given: bool,
    train: &ValveTrain,
    step_deg: f64,
    opts: &ehl::TransientOptions,
) -> anyhow::Result<()> {
    use crate::limits::{self, Cost, check_budget, ehl_state_bytes, ehl_work_s};
    let (step_name, nodes_name) = (
        if step_given {
            "--step-deg"
        } else {
            "[numerics] step_deg"
        },
        if nodes_given {
            "--nodes"
        } else {
            "[numerics] nodes"
        },
    );
    let span_deg = if train.lifter_preload_n > 0.0 {
        360.0
    } else {
        let (open, close) = train.cam.lift.event_rad();
        (close - open).to_degrees()
    };
    let newton = opts.solver == ehl::Solver::Newton;
    let steps = opts.multigrid.max_iterations as f64;
    let cycles = steps * opts.multigrid.krylov_iterations as f64;
    let cost = |levels: f64, n: f64| {
        let nc = limits::MAX_COARSEST_NODES as f64;
        // The transient and the quasi-steady solve of every angle.
        let solves = 2.0 * if newton { steps } else { cycles };
        Cost {
            memory: 2.0 * ehl_state_bytes(n, newton)
                + levels * n * (limits::BYTES_PER_PROFILE_NODE + 16.0)
                + levels * limits::BYTES_PER_ANGLE,
            work: if newton {
                ehl_work_s(n, solves, levels, true)
            } else {
                ehl_work_s(n, solves, levels, false) + ehl_work_s(nc, 2.0 * steps, levels, true)
            },
        }
    };
    let levels = span_deg / step_deg + 1.0;
    let n = opts.nodes as f64;
    // The node count is judged at no finer a step than the default, so that a fine step is
    // blamed on the step.
    let levels_nodes = span_deg / step_deg.max(cycle::DEFAULT_STEP_DEG) + 1.0;
    check_budget(
        nodes_name,
        &opts.nodes.to_string(),
        n,
        17.0,
        |v| cost(levels_nodes, v),
        |v| match limits::largest_good_at_most(v) {
            Some(g) => format!("nodes <= {g} at a step of {step_deg} deg"),
            None => "none".into(),
        },
    )?;
    check_budget(
        step_name,
        &crate::util::num(step_deg),
        levels,
        2.0,
        |l| cost(l, n),
        |l| {
            format!(
                "step_deg >= {:.3e} with {} nodes",
                span_deg / (l - 1.0).max(1.0),
                opts.nodes
            )
        },
    )?;
    if !newton {
        limits::check_hierarchy(nodes_name, opts.nodes)?;
    }
    Ok(())
}

/// Runs the jobs in parallel (one thread each), with a progress bar per job on stderr when it
/// is a terminal and `progress` is on.
pub(crate) fn run_jobs(jobs: Vec<Job>, progress: bool) -> anyhow::Result<Vec<Finished>> {
    use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};
    let show = progress && std::io::stderr().is_terminal();
    let multi = MultiProgress::with_draw_target(if show {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    });
    let style = ProgressStyle::with_template(
        "{prefix:>22} [{bar:30}] {pos}/{len} levels {msg} ({elapsed})",
    )
    .expect("valid template")
    .progress_chars("=> ");
    let bars: Vec<ProgressBar> = jobs
        .iter()
        .map(|j| {
            let b = multi.add(ProgressBar::new(1));
            b.set_style(style.clone());
            b.set_prefix(format!("{} {} rpm", j.kind.name(), j.rpm));
            b.set_message("contact history");
            b
        })
        .collect();
    let results: Vec<anyhow::Result<Finished>> = std::thread::scope(|s| {
        let handles: Vec<_> = jobs
            .into_iter()
            .zip(&bars)
            .map(|(job, bar)| {
                s.spawn(move || {
                    use std::sync::atomic::{AtomicU64, Ordering::Relaxed};
                    let t = Instant::now();
                    let (qs, tr) = (AtomicU64::new(0), AtomicU64::new(0));
                    let cb = |p: Progress| {
                        match p {
                            Progress::History { levels } => {
                                bar.set_length(2 * levels as u64);
                                bar.set_message("quasi-steady and transient");
                            }
                            Progress::QuasiSteady { done, total } => {
                                if done == total {
                                    bar.set_message("transient");
                                }
                                qs.store(done as u64, Relaxed);
                            }
                            Progress::TransientLevel { done, .. } => {
                                tr.store(done as u64, Relaxed);
                            }
                            Progress::Transient { levels } => {
                                tr.store(levels as u64, Relaxed);
                            }
                        }
                        bar.set_position(qs.load(Relaxed) + tr.load(Relaxed));
                    };
                    let outcome =
                        match cycle::run_cycle_with(&job.train, &job.lubricant, &job.opts, &cb) {
                            Ok(r) => Outcome::Done(Box::new(r)),
                            Err(CycleError::Separation {
                                ranges_theta_deg,
                                history,
                            }) => Outcome::Separated {
                                history,
                                ranges_theta_deg,
                            },
                            Err(CycleError::Transient {
                                theta_deg,
                                residual,
                                partial,
                                source,
                            }) => Outcome::Failed {
                                partial,
                                theta_deg,
                                residual,
                                source,
                            },
                            Err(CycleError::ValveTrain(e)) => {
                                return Err(anyhow::Error::new(crate::util::InputError(format!(
                                    "{} follower: {e}",
                                    job.kind.name()
                                ))));
                            }
                            Err(e @ CycleError::GroupOutOfRange { .. }) => {
                                let num = crate::util::num;
                                return Err(anyhow::Error::new(crate::util::InputError(format!(
                                    "{} follower: {e}; it comes from rpm = {} (the speeds), \
                                     [contact] cam_width_m = {} (the load per length), \
                                     [lubricant] eta0_pa_s = {}, alpha_per_pa = {} and the \
                                     [materials] modulus E' = {} Pa",
                                    job.kind.name(),
                                    num(job.rpm),
                                    num(job.train.cam_width_m),
                                    num(job.lubricant.eta0),
                                    num(job.lubricant.alpha()),
                                    num(job.opts.e_prime)
                                ))));
                            }
                            Err(CycleError::Friction(e)) => {
                                return Err(anyhow::Error::new(crate::util::InputError(format!(
                                    "{} follower: [surfaces] {e}",
                                    job.kind.name()
                                ))));
                            }
                            Err(CycleError::NoContact) => {
                                return Err(anyhow::Error::new(crate::util::InputError(format!(
                                    "{} follower at {} rpm: no cam angle carries load, nothing \
                                     to lubricate; valid: a valve train whose spring preload \
                                     ([spring] preload_n) loads the lift event",
                                    job.kind.name(),
                                    crate::util::num(job.rpm)
                                ))));
                            }
                        };
                    bar.finish_with_message("done");
                    Ok(Finished {
                        job,
                        outcome,
                        wall_s: t.elapsed().as_secs_f64(),
                    })
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("cycle thread"))
            .collect()
    });
    multi.clear().ok();
    results.into_iter().collect()
}

/// Writes every file of the finished runs into `out`: per run the CSV table, the profiles and
/// (with `plots`) its figures; then the figures across runs and `summary.json`.
pub(crate) fn write_all(out: &Path, finished: &[Finished], plots: bool) -> anyhow::Result<()> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    for f in finished {
        let s = f.job.stem();
        let (history, result) = match &f.outcome {
            Outcome::Done(r) | Outcome::Failed { partial: r, .. } => (&r.history, Some(&**r)),
            Outcome::Separated { history, .. } => (&**history, None),
        };
        let rows = result.map(|r| r.rows.as_slice()).unwrap_or(&[]);
        writers::cycle_table(history, rows)?.write_csv(&out.join(format!("cycle_{s}.csv")))?;
        if let Some(r) = result {
            writers::write_profiles(out, &s, r, &f.job.opts.profiles_at_theta_deg)?;
            if plots {
                plots::plot_run(out, &f.job, r)?;
                friction_plots::plot_friction(out, &f.job, r)?;
            }
        }
    }
    if plots {
        plots::plot_groups(out, finished)?;
    }
    write_json(&out.join("summary.json"), &summary::Summary::of(finished))
}

/// Exit status 1 with a report when a run separated or failed.
pub(crate) fn report_failures(finished: &[Finished], out: &Path) -> anyhow::Result<()> {
    let mut msgs = Vec::new();
    for f in finished {
        let name = format!("{} follower at {} rpm", f.job.kind.name(), f.job.rpm);
        match &f.outcome {
            Outcome::Done(_) => {}
            Outcome::Separated {
                ranges_theta_deg, ..
            } => msgs.push(format!(
                "{name}: the follower separates from the cam at cam angle {} deg (paper axis, \
                 nose at 90); raise [spring] preload_n or lower the speed. The kinematics are in \
                 {}",
                ranges_theta_deg
                    .iter()
                    .map(|[a, b]| format!("{:.2}..{:.2}", a + 90.0, b + 90.0))
                    .collect::<Vec<_>>()
                    .join(", "),
                out.join(format!("cycle_{}.csv", f.job.stem())).display()
            )),
            Outcome::Failed {
                partial,
                theta_deg,
                residual,
                source,
            } => msgs.push(format!(
                "{name}: the transient solver failed at cam angle {:.2} deg (residual {}): \
                 {source}; the {} angles before it are in {}",
                theta_deg + 90.0,
                residual.map_or_else(|| "n/a".into(), |r| format!("{r:.3e}")),
                partial.rows.len(),
                out.join(format!("cycle_{}.csv", f.job.stem())).display()
            )),
        }
    }
    for f in finished {
        if let Outcome::Done(r) | Outcome::Failed { partial: r, .. } = &f.outcome {
            let n = r.rows.iter().filter(|row| !writers::resolved(row)).count();
            if n > 0 {
                eprintln!(
                    "warning: {} follower at {} rpm: the grid of {} nodes does not resolve the \
                     contact at {n} of {} angles (`resolved` in the CSV, docs/cycle.md): refine \
                     the grid",
                    f.job.kind.name(),
                    f.job.rpm,
                    f.job.opts.ehl.nodes,
                    r.rows.len()
                );
            }
        }
    }
    if msgs.is_empty() {
        Ok(())
    } else {
        anyhow::bail!("{}", msgs.join("\n"))
    }
}

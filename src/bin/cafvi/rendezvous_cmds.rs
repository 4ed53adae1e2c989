//! The rendezvous subcommands (Sec. 4.3): `learn --task rendezvous`,
//! `plan --task rendezvous` and `rendezvous`. The learning flags are the
//! cargo subcommands' ([`CargoArgs`]); the experiment itself is
//! `cafvi_lab::experiment::rendezvous`.

use crate::cargo_cmds::{
    learn_with_progress, parse_policy, status_text, write_trajectory_csv, CargoArgs, PlanArgs,
};
use crate::{print_json, progress, CliError};
use cafvi_lab::experiment::rendezvous::{
    self as rdv, theta_source, LearnedTheta, MethodRecord, RendezvousExperimentParams,
};
use cafvi_lab::policy::{PolicyError, PolicyKind};
use cafvi_lab::system::cargo::SwingStep;
use cafvi_lab::task::rendezvous::{RendezvousMetrics, RendezvousWeights};
use clap::Args;
use rayon::prelude::*;
use serde_json::json;
use std::time::Instant;

/// The rendezvous' own settings (accepted by `learn` and `plan` with
/// `--task rendezvous`, and by `rendezvous`).
#[derive(Args, Debug, Clone, Default)]
pub struct RendezvousArgs {
    /// Rendezvous: aerial vehicles with loads, N >= 1 (default 1).
    #[arg(long)]
    vehicles: Option<usize>,
    /// Rendezvous: ground robots, M >= 1 (default 1).
    #[arg(long)]
    robots: Option<usize>,
    /// Rendezvous: every robot's acceleration bound per axis, m/s^2 (default 1).
    #[arg(long)]
    robot_accel: Option<f64>,
    /// Rendezvous: one acceleration bound per robot, m/s^2, comma-separated.
    #[arg(long, value_delimiter = ',')]
    robot_accels: Option<Vec<f64>>,
    /// Rendezvous: radius of the circle several agents of one kind start on, m.
    #[arg(long)]
    spread: Option<f64>,
    /// Rendezvous: take --weights' cv and cg as they are instead of scaling them by d_u / 5.
    #[arg(long)]
    unscaled_velocity_weights: bool,
}

impl RendezvousArgs {
    /// Refuses rendezvous flags on a cargo run.
    pub fn refuse_for_cargo(&self) -> Result<(), CliError> {
        let given = self.vehicles.is_some()
            || self.robots.is_some()
            || self.robot_accel.is_some()
            || self.robot_accels.is_some()
            || self.spread.is_some()
            || self.unscaled_velocity_weights;
        if given {
            return Err(CliError::Input(
                "--vehicles, --robots, --robot-accel(s) and --spread need --task rendezvous".into(),
            ));
        }
        Ok(())
    }
}

/// The experiment parameters from the shared learning flags and the
/// rendezvous flags, validated.
pub fn resolve(
    cargo: &CargoArgs,
    args: &RendezvousArgs,
) -> Result<RendezvousExperimentParams, CliError> {
    let cargo_only = [
        (cargo.preset.is_some(), "--preset"),
        (cargo.plan_non_viable, "--plan-non-viable"),
    ];
    if let Some((_, flag)) = cargo_only.iter().find(|(given, _)| *given) {
        return Err(CliError::Input(format!(
            "{flag} applies to the cargo task only"
        )));
    }
    cargo.check_counts(5, 6)?;
    let mut p: RendezvousExperimentParams = cargo.read_params()?;
    let m = &mut p.task.model;
    if let Some(n) = args.vehicles {
        m.vehicles = n;
    }
    if let Some(n) = args.robots {
        m.robots = n;
    }
    if let Some(a) = args.robot_accel {
        m.robot_input_bound_m_s2 = a;
    }
    if let Some(a) = &args.robot_accels {
        m.robot_input_bounds_m_s2 = a.clone();
    }
    if let Some(dt) = cargo.dt {
        m.vehicle.dt_s = dt;
    }
    if cargo.printed_step {
        m.vehicle.swing_step = SwingStep::PrintedEq16;
    }
    if let Some(s) = args.spread {
        p.task.starts.spread_m = s;
    }
    if args.unscaled_velocity_weights {
        p.task.reward.scale_velocity_with_d_u = false;
    }
    if let Some(w) = &cargo.weights {
        p.task.reward = RendezvousWeights {
            distance: w[0],
            swing: w[1],
            vehicle_velocity: w[2],
            swing_rate: w[3],
            robot_velocity: w[4],
            scale_velocity_with_d_u: !args.unscaled_velocity_weights,
        };
    }
    if let Some(b) = &cargo.sampling_box {
        let s = &mut p.task.sampling;
        (
            s.position_m,
            s.velocity_m_s,
            s.swing_rad,
            s.swing_rate_rad_s,
        ) = (b[0], b[1], b[2], b[3]);
    }
    if let Some(s) = &cargo.start {
        p.task.starts.vehicle_m = [s[0], s[1], s[2]];
        p.task.starts.robot_m = [s[3], s[4], s[5]];
    }
    cargo.apply_learning(&mut p.learn);
    if let Some(d) = cargo.max_duration {
        p.rollout.max_duration_s = d;
    }
    p.validate()?;
    Ok(p)
}

/// A one-line description of the rendezvous size.
fn size_text(p: &RendezvousExperimentParams) -> String {
    let m = &p.task.model;
    format!(
        "{} vehicle(s), {} robot(s), d_x = {}, d_u = {}",
        m.vehicles,
        m.robots,
        m.state_dim(),
        m.input_dim()
    )
}

/// `cafvi learn --task rendezvous`.
pub fn learn(
    cargo: &CargoArgs,
    args: &RendezvousArgs,
    policy: &str,
    seed: u64,
    json_out: bool,
) -> Result<(), CliError> {
    let kind = parse_policy(policy)?;
    let params = resolve(cargo, args)?;
    let t0 = Instant::now();
    let outcome = learn_with_progress(params.task()?, params.policy(kind), &params.learn, seed)?;
    let learning_time_s = t0.elapsed().as_secs_f64();
    if json_out {
        let m = &params.task.model;
        print_json(&json!({
            "task": "rendezvous", "policy": kind.cli_name(), "seed": seed, "theta": outcome.theta,
            "viable": outcome.viable, "iterations": outcome.iterations, "learning_time_s": learning_time_s,
            "curve": outcome.curve, "status": status_text(&outcome.status), "residuals": outcome.residuals,
            "samples": outcome.samples, "vehicles": m.vehicles, "robots": m.robots,
            "d_x": m.state_dim(), "d_u": m.input_dim(),
        }))?;
    } else {
        outln!("theta = {:?}", outcome.theta);
    }
    eprintln!(
        "learn rendezvous ({}) {} seed {seed}: {} after {} iterations in {learning_time_s:.3} s; theta {}",
        size_text(&params),
        kind.cli_name(),
        status_text(&outcome.status),
        outcome.iterations,
        if outcome.viable { "viable (all negative)" } else { "NOT viable" }
    );
    Ok(())
}

/// The plan JSON's metric keys (SPEC section 7), with the rendezvous' own.
fn metrics_json(m: &RendezvousMetrics, final_eta_deg: f64) -> serde_json::Value {
    json!({
        "completed": m.completed, "t_s": m.t_s, "final_p_cm": 100.0 * m.final_distance_m,
        "final_eta_deg": final_eta_deg, "max_eta_deg": m.max_eta_rad.to_degrees(),
        "diverged": m.diverged, "meeting_point": m.meeting_point_m,
    })
}

/// `cafvi plan --task rendezvous`.
pub fn plan(args: &PlanArgs) -> Result<(), CliError> {
    let kind = parse_policy(&args.policy)?;
    let params = resolve(&args.cargo, &args.rendezvous)?;
    let task = params.task()?;
    let (theta, viable, learned) = match &args.theta {
        Some(t) => (t.clone(), cafvi_lab::value::is_viable(t), false),
        None => {
            let outcome =
                learn_with_progress(task.clone(), params.policy(kind), &params.learn, args.seed)?;
            if let cafvi_lab::learn::LearnStatus::Diverged(reason) = &outcome.status {
                return Err(CliError::Run(format!(
                    "learning diverged ({reason}); refusing to plan"
                )));
            }
            (outcome.theta, outcome.viable, true)
        }
    };
    if let Some(reason) = params.skip_reason(kind) {
        return Err(CliError::Input(reason));
    }
    let t0 = Instant::now();
    let trajectory = rdv::plan(&params, kind, &theta, args.seed)?;
    let planning_time_s = t0.elapsed().as_secs_f64();
    if !viable {
        eprintln!("warning: theta {theta:?} is NOT viable (a component is >= 0): this plan is not guaranteed to progress");
    }
    let m = RendezvousMetrics::of(&task, &trajectory);
    if let Some(path) = &args.csv {
        let layout = task.layout();
        let (states, inputs) = (layout.state_names(), layout.input_names());
        let names: Vec<&str> = states.iter().chain(&inputs).map(String::as_str).collect();
        write_trajectory_csv(path, &trajectory, &names, inputs.len())?;
    }
    if args.json {
        let last = trajectory
            .rows
            .last()
            .map(|r| r.x.as_slice())
            .unwrap_or(&[]);
        let final_eta_deg = if last.is_empty() {
            0.0
        } else {
            task.max_swing_rad(last).to_degrees()
        };
        let mut v = metrics_json(&m, final_eta_deg);
        let extra = json!({
            "task": "rendezvous", "policy": kind.cli_name(), "planning_time_s": planning_time_s,
            "theta": theta, "viable": viable, "theta_learned": learned, "steps": m.steps,
            "vehicles": params.task.model.vehicles, "robots": params.task.model.robots,
        });
        if let (Some(a), Some(b)) = (v.as_object_mut(), extra.as_object()) {
            a.extend(b.clone());
        }
        print_json(&v)?;
    }
    let p = m.meeting_point_m;
    eprintln!(
        "plan rendezvous ({}) {}: {} in {:.2} s of trajectory at ({:.2}, {:.2}, {:.2}) m, max swing {:.2} deg, planned in {planning_time_s:.4} s{}",
        size_text(&params),
        kind.cli_name(),
        if m.completed { "met" } else if m.diverged { "DIVERGED" } else { "did NOT meet" },
        m.t_s, p[0], p[1], p[2],
        m.max_eta_rad.to_degrees(),
        if viable { "" } else { " (theta NOT viable)" }
    );
    Ok(())
}

/// `cafvi rendezvous`: learn, then plan from SPEC's starts with every policy.
#[derive(Args, Debug)]
pub struct RendezvousCmdArgs {
    /// The seed of the learning state sets (and of HOO).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// The policies, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "discrete,hoot,manhattan,axial-sum,convex-sum"
    )]
    policies: Vec<String>,
    /// Discrete and HOOT run only while a decision takes at most this many samples.
    #[arg(long)]
    max_grid_samples: Option<u64>,
    /// Print JSON on stdout.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    rendezvous: RendezvousArgs,
    #[command(flatten)]
    cargo: CargoArgs,
}

fn method_json(r: &MethodRecord, learning_time_s: f64) -> serde_json::Value {
    let m = r.metrics.as_ref();
    json!({
        "policy": r.policy.cli_name(),
        "completed": m.is_some_and(|m| m.completed),
        "t_s": m.map(|m| m.t_s),
        "comp_time_s": r.comp_time_s,
        "meeting_point": m.map(|m| m.meeting_point_m),
        "skipped": r.skipped,
        "theta_from": r.theta_from.cli_name(),
        "viable": r.viable,
        "learning_time_s": learning_time_s,
        "decision_time_s": r.decision_time_s,
        "toward_robots": r.toward_robots,
        "max_eta_deg": m.map(|m| m.max_eta_rad.to_degrees()),
        "final_distance_cm": m.map(|m| 100.0 * m.final_distance_m),
        "diverged": m.is_some_and(|m| m.diverged),
    })
}

pub fn rendezvous(args: RendezvousCmdArgs) -> Result<(), CliError> {
    let kinds: Vec<PolicyKind> = args
        .policies
        .iter()
        .map(|s| parse_policy(s))
        .collect::<Result<_, _>>()?;
    if kinds.is_empty() {
        return Err(CliError::Input("--policies is empty".into()));
    }
    let mut params = resolve(&args.cargo, &args.rendezvous)?;
    if let Some(n) = args.max_grid_samples {
        params.max_grid_samples = n;
    }
    let origin = Instant::now();
    let now = || origin.elapsed().as_secs_f64();
    let mut sources: Vec<PolicyKind> = kinds.iter().map(|&k| theta_source(k)).collect();
    sources.sort_by_key(|k| k.cli_name());
    sources.dedup();
    let bar = progress((sources.len() + kinds.len()) as u64, "rendezvous");
    let learned: Vec<LearnedTheta> = sources
        .par_iter()
        .map(|&k| {
            let r = rdv::learn(&params, k, args.seed, &now);
            bar.inc(1);
            r
        })
        .collect::<Result<_, PolicyError>>()?;
    let records: Vec<(MethodRecord, f64)> = kinds
        .par_iter()
        .map(|&k| {
            let source = learned
                .iter()
                .find(|l| l.policy == theta_source(k))
                .expect("every theta source was learned");
            let r = rdv::method(&params, k, source, args.seed, &now);
            bar.inc(1);
            r.map(|r| (r, source.learning_time_s))
        })
        .collect::<Result<_, PolicyError>>()?;
    bar.finish_and_clear();
    let m = &params.task.model;
    if args.json {
        let learning: Vec<_> = learned
            .iter()
            .map(|l| {
                json!({
                    "policy": l.policy.cli_name(), "theta": l.outcome.theta, "viable": l.outcome.viable,
                    "iterations": l.outcome.iterations, "status": status_text(&l.outcome.status),
                    "learning_time_s": l.learning_time_s,
                })
            })
            .collect();
        let methods: Vec<_> = records.iter().map(|(r, t)| method_json(r, *t)).collect();
        print_json(&json!({
            "seed": args.seed, "vehicles": m.vehicles, "robots": m.robots,
            "d_x": m.state_dim(), "d_u": m.input_dim(), "methods": methods, "learning": learning,
            "wall_time_s": now(),
        }))?;
    } else {
        for (r, _) in &records {
            outln!("{}", one_line(r));
        }
    }
    let summary: Vec<String> = records.iter().map(|(r, _)| short(r)).collect();
    eprintln!(
        "rendezvous ({}), seed {}: {} ({:.1} s wall)",
        size_text(&params),
        args.seed,
        summary.join("; "),
        now()
    );
    Ok(())
}

/// A policy's result for a person.
fn one_line(r: &MethodRecord) -> String {
    match (&r.skipped, &r.metrics) {
        (Some(reason), _) => format!("{:<11} skipped: {reason}", r.policy.label()),
        (None, Some(m)) => format!(
            "{:<11} {} t = {:.2} s, computed in {:.3} s, meeting point ({:.2}, {:.2}, {:.2}) m, {:.2} of the way to the robots, max swing {:.2} deg",
            r.policy.label(),
            if m.completed { "met    " } else { "NOT met" },
            m.t_s,
            r.comp_time_s.unwrap_or(f64::NAN),
            m.meeting_point_m[0],
            m.meeting_point_m[1],
            m.meeting_point_m[2],
            r.toward_robots.unwrap_or(f64::NAN),
            m.max_eta_rad.to_degrees()
        ),
        (None, None) => format!("{:<11} not planned", r.policy.label()),
    }
}

/// A policy's result in a few words.
fn short(r: &MethodRecord) -> String {
    match (&r.skipped, &r.metrics) {
        (Some(_), _) => format!("{} skipped", r.policy.cli_name()),
        (None, Some(m)) => format!(
            "{} {} {:.2} s ({:.3} s)",
            r.policy.cli_name(),
            if m.completed { "met" } else { "NOT met" },
            m.t_s,
            r.comp_time_s.unwrap_or(f64::NAN)
        ),
        (None, None) => format!("{} not planned", r.policy.cli_name()),
    }
}

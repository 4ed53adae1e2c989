//! The cargo delivery subcommands (Sec. 4.2): `learn`, `plan`, `table3`,
//! `fig5`, `table4`. Timing, threads (rayon), files and progress live here;
//! the experiments themselves are `cafvi_lab::experiment::cargo`.

use crate::rendezvous_cmds::{self, RendezvousArgs};
use crate::{print_json, progress, CliError};
use cafvi_lab::experiment::cargo::{
    self as cargo, CargoExperimentParams, Fig5Row, FlightMode, FlightParams, StartRule, Table3Row,
    Table4Row,
};
use cafvi_lab::learn::LearnParams;
use cafvi_lab::learn::{FitRule, LearnOutcome, LearnStatus, Learner};
use cafvi_lab::policy::{Policy, PolicyError, PolicyKind};
use cafvi_lab::system::cargo::{SwingStep, INPUT_NAMES, STATE_NAMES};
use cafvi_lab::task::cargo::{
    weak_velocity_weight, CargoMetrics, RewardWeights, WEAK_VELOCITY_RATIO,
};
use cafvi_lab::task::Task;
use clap::{Args, ValueEnum};
use rayon::prelude::*;
use serde_json::json;
use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

/// The task a subcommand runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum TaskName {
    /// The swing-free cargo delivery of Sec. 4.2.
    Cargo,
    /// The rendezvous of Sec. 4.3 (`--vehicles N --robots M`).
    Rendezvous,
}

/// A reward preset.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Preset {
    /// Our default: c = (1, 3, 1, 0, 0.02, 0.03).
    Reproduction,
    /// SPEC config B: c = (1, 10, 1, 0, 0.01, 0.1).
    B,
    /// The paper's terms alone: c = (1, 3, 1, 0, 0, 0).
    Paper,
}

/// The fit of Algorithm 1's line 12.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FitName {
    /// Ordinary least squares (the paper).
    Ls,
    /// Beyond the paper: least squares with theta <= -1e-6.
    Sign,
}

/// The settings every cargo subcommand shares; each overrides the defaults
/// of `CargoExperimentParams` (or of `--params FILE`).
#[derive(Args, Debug, Clone)]
pub struct CargoArgs {
    /// A JSON file with a full `CargoExperimentParams` (flags override it).
    #[arg(long)]
    pub(crate) params: Option<PathBuf>,
    /// Reward preset (before --weights).
    #[arg(long, value_enum)]
    pub(crate) preset: Option<Preset>,
    /// Reward weights c1,c2,c3,c4,cv,cw (position, swing, negative z, goal bonus, velocity, swing rate); rendezvous: c1,c2,cv,cw,cg (distances, swing, vehicle velocity, swing rate, robot velocity).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub(crate) weights: Option<Vec<f64>>,
    /// Discount gamma in [0, 1).
    #[arg(long)]
    pub(crate) gamma: Option<f64>,
    /// States per iteration n_s.
    #[arg(long)]
    pub(crate) n_s: Option<usize>,
    /// Iteration cap.
    #[arg(long)]
    pub(crate) max_iterations: Option<usize>,
    /// Relative stop rule on |theta_l - theta_{l-1}|.
    #[arg(long)]
    pub(crate) eps: Option<f64>,
    /// Sampling box half-widths p,v,eta,eta_dot (m, m/s, rad, rad/s).
    #[arg(long = "box", value_delimiter = ',')]
    pub(crate) sampling_box: Option<Vec<f64>>,
    /// Keep one state set drawn once (SPEC's proposal) instead of drawing a fresh set every iteration.
    #[arg(long)]
    pub(crate) fixed_states: bool,
    /// The fit of line 12.
    #[arg(long, value_enum)]
    pub(crate) fit: Option<FitName>,
    /// Beyond the paper: share of states drawn near the goal.
    #[arg(long)]
    pub(crate) near_goal: Option<f64>,
    /// Time step dt in s.
    #[arg(long)]
    pub(crate) dt: Option<f64>,
    /// Use eq. (16)'s printed explicit swing step instead of semi-implicit Euler.
    #[arg(long)]
    pub(crate) printed_step: bool,
    /// Start position x,y,z in m (default: a point on the 3 m upper hemisphere per seed).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub(crate) start: Option<Vec<f64>>,
    /// Trajectory cap in s.
    #[arg(long)]
    pub(crate) max_duration: Option<f64>,
    /// Plan with a non-viable theta too (labelled).
    #[arg(long)]
    pub(crate) plan_non_viable: bool,
}

impl CargoArgs {
    /// Refuses `--weights`, `--box` and `--start` with the wrong count
    /// (`--box` always takes 4).
    pub(crate) fn check_counts(&self, weights: usize, start: usize) -> Result<(), CliError> {
        let count = |name: &str, v: &Option<Vec<f64>>, n: usize| match v {
            Some(v) if v.len() != n => Err(CliError::Input(format!(
                "--{name} takes {n} comma-separated numbers, got {}",
                v.len()
            ))),
            _ => Ok(()),
        };
        count("weights", &self.weights, weights)?;
        count("box", &self.sampling_box, 4)?;
        count("start", &self.start, start)
    }

    /// The parameters of `--params FILE`, or the defaults.
    pub(crate) fn read_params<P: Default + serde::de::DeserializeOwned>(
        &self,
    ) -> Result<P, CliError> {
        let Some(path) = &self.params else {
            return Ok(P::default());
        };
        let text = std::fs::read_to_string(path)
            .map_err(|e| CliError::Input(format!("cannot read {}: {e}", path.display())))?;
        serde_json::from_str(&text)
            .map_err(|e| CliError::Input(format!("{}: not valid parameters: {e}", path.display())))
    }

    /// Algorithm 1's flags (`--gamma`, `--n-s`, `--max-iterations`,
    /// `--eps`, `--fixed-states`, `--fit`, `--near-goal`) over `learn`.
    pub(crate) fn apply_learning(&self, learn: &mut LearnParams) {
        if let Some(g) = self.gamma {
            learn.gamma = g;
        }
        if let Some(n) = self.n_s {
            learn.n_s = n;
        }
        if let Some(n) = self.max_iterations {
            learn.max_iterations = n;
        }
        if let Some(e) = self.eps {
            learn.eps_relative = e;
        }
        if self.fixed_states {
            learn.resample_states = false;
        }
        match self.fit {
            Some(FitName::Ls) => learn.fit = FitRule::LeastSquares,
            Some(FitName::Sign) => learn.fit = FitRule::SignConstrained { margin: 1e-6 },
            None => {}
        }
        if let Some(f) = self.near_goal {
            learn.near_goal_fraction = f;
        }
    }

    /// The experiment parameters, validated.
    pub(crate) fn resolve(&self) -> Result<CargoExperimentParams, CliError> {
        self.check_counts(6, 3)?;
        let mut p: CargoExperimentParams = self.read_params()?;
        match self.preset {
            Some(Preset::Reproduction) => p.task.reward = RewardWeights::reproduction(),
            Some(Preset::B) => p.task.reward = RewardWeights::config_b(),
            Some(Preset::Paper) => p.task.reward = RewardWeights::paper_terms(),
            None => {}
        }
        if let Some(w) = &self.weights {
            p.task.reward = RewardWeights {
                position: w[0],
                swing: w[1],
                negative_z: w[2],
                goal_bonus: w[3],
                velocity: w[4],
                swing_rate: w[5],
            };
        }
        self.apply_learning(&mut p.learn);
        if let Some(b) = &self.sampling_box {
            p.task.sampling.position_m = b[0];
            p.task.sampling.velocity_m_s = b[1];
            p.task.sampling.swing_rad = b[2];
            p.task.sampling.swing_rate_rad_s = b[3];
        }
        if let Some(dt) = self.dt {
            p.task.model.dt_s = dt;
        }
        if self.printed_step {
            p.task.model.swing_step = SwingStep::PrintedEq16;
        }
        if let Some(s) = &self.start {
            p.start = StartRule::Fixed([s[0], s[1], s[2]]);
        }
        if let Some(d) = self.max_duration {
            p.rollout.max_duration_s = d;
        }
        p.plan_non_viable |= self.plan_non_viable;
        p.validate()?;
        Ok(p)
    }
}

pub(crate) fn parse_policy(name: &str) -> Result<PolicyKind, CliError> {
    Ok(name.parse::<PolicyKind>()?)
}

pub(crate) fn status_text(status: &LearnStatus) -> String {
    match status {
        LearnStatus::Running => "running".into(),
        LearnStatus::Converged => "converged".into(),
        LearnStatus::MaxIterations => "iteration cap reached".into(),
        LearnStatus::Diverged(reason) => format!("DIVERGED: {reason}"),
    }
}

/// One learning run, stepped here so that a progress bar can follow it.
pub(crate) fn learn_with_progress<T: Task>(
    task: T,
    policy: Policy,
    params: &LearnParams,
    seed: u64,
) -> Result<LearnOutcome, CliError> {
    let mut learner = Learner::new(task, policy, params.clone(), seed)?;
    let bar = progress(params.max_iterations as u64, "learn");
    while learner.step().is_some() {
        bar.inc(1);
    }
    bar.finish_and_clear();
    Ok(learner.outcome())
}

/// `cafvi learn`: one learning run.
#[derive(Args, Debug)]
pub struct LearnArgs {
    /// The task.
    #[arg(long, value_enum, default_value = "cargo")]
    task: TaskName,
    /// The policy (manhattan, convex-sum, axial-sum, discrete, hoot, hoo).
    #[arg(long, default_value = "convex-sum")]
    policy: String,
    /// The seed of the state set (and of HOO).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Print JSON on stdout.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    cargo: CargoArgs,
    #[command(flatten)]
    rendezvous: RendezvousArgs,
}

pub fn learn(args: LearnArgs) -> Result<(), CliError> {
    if args.task == TaskName::Rendezvous {
        return rendezvous_cmds::learn(
            &args.cargo,
            &args.rendezvous,
            &args.policy,
            args.seed,
            args.json,
        );
    }
    args.rendezvous.refuse_for_cargo()?;
    let kind = parse_policy(&args.policy)?;
    let params = args.cargo.resolve()?;
    let t0 = Instant::now();
    let outcome = learn_with_progress(
        params.task()?,
        params.policy(kind),
        &params.learn,
        args.seed,
    )?;
    let learning_time_s = t0.elapsed().as_secs_f64();
    if args.json {
        print_json(&json!({
            "task": "cargo", "policy": kind.cli_name(), "seed": args.seed, "theta": outcome.theta,
            "viable": outcome.viable, "iterations": outcome.iterations, "learning_time_s": learning_time_s,
            "curve": outcome.curve, "status": status_text(&outcome.status), "residuals": outcome.residuals,
            "samples": outcome.samples,
        }))?;
    } else {
        outln!("theta = {:?}", outcome.theta);
    }
    eprintln!(
        "learn cargo {} seed {}: {} after {} iterations in {:.3} s; theta {}",
        kind.cli_name(),
        args.seed,
        status_text(&outcome.status),
        outcome.iterations,
        learning_time_s,
        if outcome.viable {
            "viable (all negative)"
        } else {
            "NOT viable"
        }
    );
    Ok(())
}

/// `cafvi plan`: one trajectory.
#[derive(Args, Debug)]
pub struct PlanArgs {
    /// The task.
    #[arg(long, value_enum, default_value = "cargo")]
    pub(crate) task: TaskName,
    /// The policy.
    #[arg(long, default_value = "convex-sum")]
    pub(crate) policy: String,
    /// The seed (learning when --theta is absent, the start, HOO).
    #[arg(long, default_value_t = 0)]
    pub(crate) seed: u64,
    /// theta to plan with (comma-separated); learned with --policy from --seed when absent.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub(crate) theta: Option<Vec<f64>>,
    /// Write the trajectory as CSV here.
    #[arg(long)]
    pub(crate) csv: Option<PathBuf>,
    /// Print JSON on stdout.
    #[arg(long)]
    pub(crate) json: bool,
    #[command(flatten)]
    pub(crate) cargo: CargoArgs,
    #[command(flatten)]
    pub(crate) rendezvous: RendezvousArgs,
}

fn metrics_json(m: &CargoMetrics) -> serde_json::Value {
    json!({
        "completed": m.completed, "t_s": m.t_s, "final_p_cm": 100.0 * m.final_p_m,
        "final_eta_deg": m.final_eta_rad.to_degrees(), "max_eta_deg": m.max_eta_rad.to_degrees(),
        "diverged": m.diverged,
    })
}

pub fn plan(args: PlanArgs) -> Result<(), CliError> {
    if args.task == TaskName::Rendezvous {
        return rendezvous_cmds::plan(&args);
    }
    args.rendezvous.refuse_for_cargo()?;
    let kind = parse_policy(&args.policy)?;
    let params = args.cargo.resolve()?;
    let (theta, viable, learned) = match &args.theta {
        Some(t) => (t.clone(), cafvi_lab::value::is_viable(t), false),
        None => {
            let outcome = learn_with_progress(
                params.task()?,
                params.policy(kind),
                &params.learn,
                args.seed,
            )?;
            if let LearnStatus::Diverged(reason) = &outcome.status {
                return Err(CliError::Run(format!(
                    "learning diverged ({reason}); refusing to plan"
                )));
            }
            (outcome.theta, outcome.viable, true)
        }
    };
    let t0 = Instant::now();
    let trajectory = cargo::plan(
        &params,
        kind,
        &theta,
        params.start_state(args.seed),
        args.seed,
    )?;
    let planning_time_s = t0.elapsed().as_secs_f64();
    if !viable {
        eprintln!("warning: theta {theta:?} is NOT viable (a component is >= 0): this plan is not guaranteed to progress");
    }
    let weak = viable && weak_velocity_weight(&theta);
    if weak {
        eprintln!("warning: theta_v / theta_p is below {WEAK_VELOCITY_RATIO}: such plans are often slow or diverge");
    }
    let m = CargoMetrics::of(&trajectory);
    if let Some(path) = &args.csv {
        let names: Vec<&str> = STATE_NAMES
            .iter()
            .chain(INPUT_NAMES.iter())
            .copied()
            .collect();
        write_trajectory_csv(path, &trajectory, &names, INPUT_NAMES.len())?;
    }
    if args.json {
        let mut v = metrics_json(&m);
        let extra = json!({
            "task": "cargo", "policy": kind.cli_name(), "planning_time_s": planning_time_s,
            "theta": theta, "viable": viable, "theta_learned": learned, "weak_velocity_weight": weak, "steps": trajectory.rows.len() - 1,
        });
        if let (Some(a), Some(b)) = (v.as_object_mut(), extra.as_object()) {
            a.extend(b.clone());
        }
        print_json(&v)?;
    }
    eprintln!(
        "plan cargo {}: {} in {:.2} s of trajectory, final |p| {:.2} cm, max swing {:.2} deg, planned in {:.4} s{}",
        kind.cli_name(),
        if m.completed { "reached the goal" } else if m.diverged { "DIVERGED" } else { "did NOT reach the goal" },
        m.t_s,
        100.0 * m.final_p_m,
        m.max_eta_rad.to_degrees(),
        planning_time_s,
        if viable { "" } else { " (theta NOT viable)" }
    );
    Ok(())
}

/// Writes `t`, the state columns and the input columns (`names`, the last
/// `inputs` of them inputs), one row per step.
pub(crate) fn write_trajectory_csv(
    path: &PathBuf,
    trajectory: &cafvi_lab::task::rollout::Trajectory,
    names: &[&str],
    inputs: usize,
) -> Result<(), CliError> {
    // The same table the lab's Cargo panel exports.
    let (states, input_names) = names.split_at(names.len().saturating_sub(inputs));
    let text = cafvi_lab::table::trajectory_table(trajectory, states, input_names).to_csv();
    std::fs::File::create(path)
        .and_then(|mut f| f.write_all(text.as_bytes()))
        .map_err(|e| CliError::Run(format!("cannot write {}: {e}", path.display())))
}

pub(crate) fn parse_policies(list: &[String]) -> Result<Vec<PolicyKind>, CliError> {
    list.iter().map(|s| parse_policy(s)).collect()
}

/// The trials of an experiment over policies (`table3`, `fig5`).
#[derive(Args, Debug)]
pub struct TrialArgs {
    /// Trials per policy (trial i learns with seed S + i; table3 also plans from its own start).
    #[arg(long, default_value_t = 100)]
    trials: u64,
    /// The first trial's seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// The policies, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "discrete,hoot,manhattan,axial-sum,convex-sum"
    )]
    policies: Vec<String>,
}

impl TrialArgs {
    /// The policies, once the trial count is checked.
    fn kinds(&self) -> Result<Vec<PolicyKind>, CliError> {
        if self.trials == 0 || self.trials > 100_000 {
            return Err(CliError::Input("--trials must be in [1, 100000]".into()));
        }
        if self.seed.checked_add(self.trials).is_none() {
            return Err(CliError::Input(format!(
                "--seed {} + --trials {} passes the largest seed, {}",
                self.seed,
                self.trials,
                u64::MAX
            )));
        }
        parse_policies(&self.policies)
    }
}

/// `cafvi table3`: learn and plan N trials per policy.
#[derive(Args, Debug)]
pub struct Table3Args {
    #[command(flatten)]
    runs: TrialArgs,
    /// Print JSON on stdout.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    cargo: CargoArgs,
}

fn stat_json(s: cargo::Stat) -> serde_json::Value {
    json!({"mean": s.mean, "sd": s.sd})
}

/// `trial_set(seed)`, one result per policy of `kinds` in their order, for
/// the seeds `seed..seed + trials`, all in one parallel pool; the results
/// per policy, in seed order.
fn trials_per_policy<R: Send>(
    kinds: &[PolicyKind],
    trials: u64,
    seed: u64,
    trial_set: impl Fn(u64) -> Result<Vec<R>, PolicyError> + Sync,
) -> Result<Vec<Vec<R>>, PolicyError> {
    let sets: Vec<Vec<R>> = (0..trials)
        .into_par_iter()
        .map(|i| trial_set(seed + i))
        .collect::<Result<_, _>>()?;
    let mut per_policy: Vec<Vec<R>> = kinds.iter().map(|_| Vec::new()).collect();
    for set in sets {
        for (out, r) in per_policy.iter_mut().zip(set) {
            out.push(r);
        }
    }
    Ok(per_policy)
}

pub fn table3(args: Table3Args) -> Result<(), CliError> {
    let kinds = args.runs.kinds()?;
    let params = args.cargo.resolve()?;
    let bar = progress(args.runs.trials * kinds.len() as u64, "table3");
    let origin = Instant::now();
    let now = || origin.elapsed().as_secs_f64();
    let records = trials_per_policy(&kinds, args.runs.trials, args.runs.seed, |seed| {
        let r = cargo::trials(&params, &kinds, seed, &now);
        bar.inc(kinds.len() as u64);
        r
    })?;
    let rows: Vec<_> = kinds
        .iter()
        .zip(&records)
        .map(|(&kind, records)| Table3Row::summarize(kind, records))
        .collect();
    bar.finish_and_clear();
    let wall_s = now();
    if args.json {
        let methods: Vec<_> = rows
            .iter()
            .map(|r| {
                json!({
                    "policy": r.policy.cli_name(), "percent_completed": r.percent_completed,
                    "viable_percent": r.viable_percent, "t_s": stat_json(r.t_s), "p_cm": stat_json(r.p_cm),
                    "eta_deg": stat_json(r.eta_deg), "max_eta_deg": stat_json(r.max_eta_deg),
                    "comp_time_s": stat_json(r.comp_time_s), "learning_time_s": stat_json(r.learning_time_s),
                    "decision_time_s": r.decision_time_s,
                })
            })
            .collect();
        print_json(
            &json!({"trials": args.runs.trials, "seed": args.runs.seed, "methods": methods, "wall_time_s": wall_s}),
        )?;
    } else {
        print_table3(&rows);
    }
    eprintln!(
        "table3: {} trials x {} policies in {:.1} s wall on {} threads",
        args.runs.trials,
        kinds.len(),
        wall_s,
        rayon::current_num_threads()
    );
    Ok(())
}

fn print_table3(rows: &[Table3Row]) {
    outln!(
        "{:<11} {:>6} {:>6} {:>13} {:>13} {:>13} {:>13} {:>15} {:>15} {:>10}",
        "method",
        "done%",
        "viab%",
        "t s",
        "|p| cm",
        "|eta| deg",
        "max|eta| deg",
        "comp s",
        "learn s",
        "ms/dec"
    );
    let ms = |s: cargo::Stat, d: usize| format!("{:.d$} ({:.d$})", s.mean, s.sd, d = d);
    for r in rows {
        outln!(
            "{:<11} {:>6.1} {:>6.1} {:>13} {:>13} {:>13} {:>13} {:>15} {:>15} {:>10.4}",
            r.policy.label(),
            r.percent_completed,
            r.viable_percent,
            ms(r.t_s, 2),
            ms(r.p_cm, 2),
            ms(r.eta_deg, 2),
            ms(r.max_eta_deg, 2),
            ms(r.comp_time_s, 4),
            ms(r.learning_time_s, 3),
            1e3 * r.decision_time_s
        );
    }
}

/// `cafvi fig5`: learning time and learning curves over trials.
#[derive(Args, Debug)]
pub struct Fig5Args {
    #[command(flatten)]
    runs: TrialArgs,
    /// Write fig5.csv (iteration, then the mean curve per policy) here.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print JSON on stdout.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    cargo: CargoArgs,
}

pub fn fig5(args: Fig5Args) -> Result<(), CliError> {
    let kinds = args.runs.kinds()?;
    let params = args.cargo.resolve()?;
    let bar = progress(args.runs.trials * kinds.len() as u64, "fig5");
    let origin = Instant::now();
    let now = || origin.elapsed().as_secs_f64();
    let runs = trials_per_policy(&kinds, args.runs.trials, args.runs.seed, |seed| {
        let r = cargo::learn_together(&params, &kinds, seed, &now);
        bar.inc(kinds.len() as u64);
        r
    })?;
    let rows: Vec<_> = kinds
        .iter()
        .zip(&runs)
        .map(|(&kind, runs)| Fig5Row::summarize(kind, runs))
        .collect();
    bar.finish_and_clear();
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir)
            .map_err(|e| CliError::Run(format!("cannot create {}: {e}", dir.display())))?;
        let longest = rows.iter().map(|r| r.mean_curve.len()).max().unwrap_or(0);
        let mut text = String::from("iteration");
        rows.iter()
            .for_each(|r| text.push_str(&format!(",{}", r.policy.key())));
        text.push('\n');
        for i in 0..longest {
            text.push_str(&format!("{}", i + 1));
            for r in &rows {
                let v = r
                    .mean_curve
                    .get(i)
                    .or(r.mean_curve.last())
                    .copied()
                    .unwrap_or(f64::NAN);
                text.push_str(&format!(",{v}"));
            }
            text.push('\n');
        }
        let path = dir.join("fig5.csv");
        std::fs::write(&path, text)
            .map_err(|e| CliError::Run(format!("cannot write {}: {e}", path.display())))?;
    }
    if args.json {
        let methods: Vec<_> = rows
            .iter()
            .map(|r| {
                json!({
                    "policy": r.policy.cli_name(), "learning_time_s": stat_json(r.learning_time_s),
                    "iterations": stat_json(r.iterations), "viable_percent": r.viable_percent,
                    "mean_theta": r.mean_theta, "mean_curve": r.mean_curve,
                })
            })
            .collect();
        print_json(
            &json!({"trials": args.runs.trials, "seed": args.runs.seed, "methods": methods}),
        )?;
    } else {
        outln!(
            "{:<11} {:>17} {:>15} {:>6}  mean theta",
            "method",
            "learn s",
            "iterations",
            "viab%"
        );
        for r in &rows {
            outln!(
                "{:<11} {:>17} {:>15} {:>6.1}  {:?}",
                r.policy.label(),
                format!(
                    "{:.4} ({:.4})",
                    r.learning_time_s.mean, r.learning_time_s.sd
                ),
                format!("{:.1} ({:.1})", r.iterations.mean, r.iterations.sd),
                r.viable_percent,
                r.mean_theta
                    .iter()
                    .map(|t| (t * 1e4).round() / 1e4)
                    .collect::<Vec<_>>()
            );
        }
    }
    eprintln!(
        "fig5: {} learning runs x {} policies",
        args.runs.trials,
        kinds.len()
    );
    Ok(())
}

/// The flight mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ModeName {
    /// Replay the planned inputs.
    Open,
    /// Run the policy on the plant's state.
    Closed,
}

/// `cafvi table4`: the flight analogue.
#[derive(Args, Debug)]
pub struct Table4Args {
    /// The seed (learning, start, gusts).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// The policies, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "discrete,hoot,manhattan,axial-sum,convex-sum"
    )]
    policies: Vec<String>,
    /// Open-loop replay or closed-loop policy.
    #[arg(long, value_enum, default_value = "open")]
    mode: ModeName,
    /// Actuator lag time constant in s.
    #[arg(long, default_value_t = 0.05)]
    lag: f64,
    /// Gust standard deviation in m/s^2.
    #[arg(long, default_value_t = 0.0)]
    gust: f64,
    /// Print JSON on stdout.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    cargo: CargoArgs,
}

pub fn table4(args: Table4Args) -> Result<(), CliError> {
    let kinds = parse_policies(&args.policies)?;
    let params = args.cargo.resolve()?;
    let flight = FlightParams {
        actuator_lag_s: args.lag,
        gust_m_s2: args.gust,
        mode: match args.mode {
            ModeName::Open => FlightMode::OpenLoop,
            ModeName::Closed => FlightMode::ClosedLoop,
        },
        ..FlightParams::default()
    };
    flight.validate()?;
    let bar = progress(kinds.len() as u64, "table4");
    let rows: Result<Vec<Table4Row>, PolicyError> = kinds
        .par_iter()
        .map(|&k| {
            let r = cargo::table4_row(&params, &flight, k, args.seed);
            bar.inc(1);
            r
        })
        .collect();
    let rows = rows?;
    bar.finish_and_clear();
    if args.json {
        let methods: Vec<_> = rows
            .iter()
            .map(|r| {
                json!({
                    "policy": r.policy.cli_name(), "max_eta_deg": r.max_eta_deg, "energy_j": r.energy_j,
                    "viable": r.viable, "flight_completed": r.flight_completed, "planned": metrics_json(&r.planned),
                })
            })
            .collect();
        print_json(&json!({"seed": args.seed, "methods": methods}))?;
    } else {
        outln!(
            "{:<11} {:>13} {:>11} {:>8} {:>10} {:>15}",
            "method",
            "max|eta| deg",
            "energy J",
            "viable",
            "planned t",
            "planned max deg"
        );
        for r in &rows {
            outln!(
                "{:<11} {:>13.2} {:>11.5} {:>8} {:>10.2} {:>15.2}",
                r.policy.label(),
                r.max_eta_deg,
                r.energy_j,
                r.viable,
                r.planned.t_s,
                r.planned.max_eta_rad.to_degrees()
            );
        }
    }
    eprintln!(
        "table4 ({:?} flight, lag {} s, gust {} m/s^2): {} policies",
        args.mode,
        args.lag,
        args.gust,
        rows.len()
    );
    Ok(())
}

//! The cargo delivery experiments of Sec. 4.2: Table 3 (learn per trial,
//! then plan from 3 m away), Fig. 5 (learning time and curves), Fig. 6
//! (trajectories per policy) and a flight analogue of Table 4 (the planned
//! inputs or the policy flown on a higher-fidelity plant).
//!
//! The core takes no clock: functions that report a time take a `now`
//! closure (seconds, from any origin) that the caller supplies.

use super::stepped::{LearnThenPlan, Phase, PlanRule};
use crate::learn::{LearnOutcome, LearnParams, Learner, LearnerGroup};
use crate::policy::{Policy, PolicyError, PolicyKind, PolicyParams};
use crate::system::cargo::{CargoSystem, INPUT_DIM, STATE_DIM, SWING};
use crate::system::cargo_plant::{CargoDisturbance, CargoPlant};
use crate::system::ControlAffine;
use crate::task::cargo::{CargoMetrics, CargoTask, CargoTaskParams};
use crate::task::rollout::{Rollout, RolloutParams, Trajectory};
use crate::task::{decide, Task};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use serde::{Deserialize, Serialize};

/// Where a trial's trajectory starts (the vehicle at rest, load hanging).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StartRule {
    /// Always this position (SPEC: (-2, -2, 1), 3 m from the goal).
    Fixed([f64; 3]),
    /// A point drawn per trial on the upper half of the sphere of this
    /// radius about the goal (SPEC: 3 m).
    UpperHemisphere(f64),
}

/// Everything a cargo experiment needs; serde, with our defaults.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CargoExperimentParams {
    /// The task (model, reward, goal, sampling box).
    pub task: CargoTaskParams,
    /// Algorithm 1's settings.
    pub learn: LearnParams,
    /// The planner's settings.
    pub rollout: RolloutParams,
    /// The policies' settings.
    pub policy: PolicyParams,
    /// Where trajectories start.
    pub start: StartRule,
    /// Plan with a theta that is not viable (labelled as such) instead of
    /// counting the trial as failed.
    pub plan_non_viable: bool,
}

impl Default for CargoExperimentParams {
    fn default() -> Self {
        Self {
            task: CargoTaskParams::default(),
            learn: LearnParams::default(),
            rollout: RolloutParams::default(),
            policy: PolicyParams::default(),
            start: StartRule::UpperHemisphere(3.0),
            plan_non_viable: false,
        }
    }
}

impl CargoExperimentParams {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), PolicyError> {
        self.task.validate()?;
        self.learn.validate(4)?;
        self.rollout.validate()?;
        let steps = self.rollout.max_duration_s / self.task.model.dt_s;
        if steps > crate::task::rollout::MAX_STEPS as f64 {
            return Err(PolicyError(format!(
                "max_duration_s / dt_s = {steps:.0} steps exceeds the limit {}",
                crate::task::rollout::MAX_STEPS
            )));
        }
        match &self.start {
            StartRule::Fixed(p) if p.iter().any(|v| !v.is_finite() || v.abs() > 1e4) => Err(
                PolicyError("the start position must be finite and within 1e4 m".into()),
            ),
            StartRule::UpperHemisphere(r) => {
                crate::system::cargo::check_positive("start radius", *r, 1e4)
            }
            _ => Ok(()),
        }
    }

    /// The task these parameters define.
    pub fn task(&self) -> Result<CargoTask, PolicyError> {
        CargoTask::new(self.task.clone())
    }

    /// A policy of `kind` with these settings.
    pub fn policy(&self, kind: PolicyKind) -> Policy {
        Policy {
            kind,
            params: self.policy.clone(),
        }
    }

    /// Algorithm 1 with `kind` from `seed`, not yet run.
    pub fn learner(&self, kind: PolicyKind, seed: u64) -> Result<Learner<CargoTask>, PolicyError> {
        Learner::new(self.task()?, self.policy(kind), self.learn.clone(), seed)
    }

    /// The start state of trial `seed`.
    pub fn start_state(&self, seed: u64) -> Vec<f64> {
        let p = match self.start {
            StartRule::Fixed(p) => p,
            StartRule::UpperHemisphere(radius) => upper_hemisphere_point(radius, seed),
        };
        CargoTask::state_at_rest(p)
    }
}

/// A point uniform on the upper half (z >= 0) of the sphere of `radius`,
/// drawn from its own stream of `seed`.
pub fn upper_hemisphere_point(radius: f64, seed: u64) -> [f64; 3] {
    let mut rng = StdRng::seed_from_u64(seed ^ 0x5354_4152_5453_5441);
    let z: f64 = rng.random::<f64>();
    let azimuth = std::f64::consts::TAU * rng.random::<f64>();
    let r_xy = (1.0 - z * z).sqrt();
    [
        radius * r_xy * azimuth.cos(),
        radius * r_xy * azimuth.sin(),
        radius * z,
    ]
}

/// Learns theta with `kind` from `seed` (Algorithm 1 to a stop rule).
pub fn learn(
    params: &CargoExperimentParams,
    kind: PolicyKind,
    seed: u64,
) -> Result<LearnOutcome, PolicyError> {
    Ok(params.learner(kind, seed)?.run())
}

/// The learning runs of `seed` for every policy of `kinds`, each with its
/// learning time in s as `now` told: one [`LearnerGroup`], so the policies
/// that draw no random numbers learn on state sets drawn once for all of
/// them, each theta bit for bit as [`learn`]'s (Fig. 5).
pub fn learn_together(
    params: &CargoExperimentParams,
    kinds: &[PolicyKind],
    seed: u64,
    now: &dyn Fn() -> f64,
) -> Result<Vec<(LearnOutcome, f64)>, PolicyError> {
    Ok(learners(params, kinds, seed, now)?
        .into_iter()
        .map(|(learner, time_s)| (learner.outcome(), time_s))
        .collect())
}

fn learners(
    params: &CargoExperimentParams,
    kinds: &[PolicyKind],
    seed: u64,
    now: &dyn Fn() -> f64,
) -> Result<Vec<(Learner<CargoTask>, f64)>, PolicyError> {
    let policies = kinds.iter().map(|&k| params.policy(k)).collect();
    let group = LearnerGroup::new(params.task()?, policies, params.learn.clone(), seed)?;
    Ok(group.run(now))
}

/// Plans one trajectory with `kind` and `theta` from `start`.
pub fn plan(
    params: &CargoExperimentParams,
    kind: PolicyKind,
    theta: &[f64],
    start: Vec<f64>,
    seed: u64,
) -> Result<Trajectory, PolicyError> {
    let rollout = Rollout::new(
        params.task()?,
        params.policy(kind),
        theta.to_vec(),
        start,
        params.rollout.clone(),
        seed,
    )?;
    Ok(rollout.run())
}

/// One Table 3 trial: its learning run and, when planned, its trajectory's metrics.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    /// The trial's seed (learning and start).
    pub seed: u64,
    /// The start position.
    pub start_m: [f64; 3],
    /// The learning outcome (theta, viability, curve).
    pub learning: LearnOutcome,
    /// The time learning took, in s.
    pub learning_time_s: f64,
    /// The planned trajectory's metrics (`None` when not planned).
    pub metrics: Option<CargoMetrics>,
    /// The time planning took, in s.
    pub comp_time_s: Option<f64>,
}

/// One Table 3 trial: learn from `seed`, then plan from the trial's start
/// unless theta is not viable; `now` reads a clock in seconds.
pub fn trial(
    params: &CargoExperimentParams,
    kind: PolicyKind,
    seed: u64,
    now: &dyn Fn() -> f64,
) -> Result<TrialRecord, PolicyError> {
    let mut records = trials(params, &[kind], seed, now)?;
    Ok(records.remove(0))
}

/// Table 3's trial `seed` for every policy of `kinds`, learned together
/// ([`learn_together`]), then planned one by one: each record is
/// [`trial`]'s but for the clock.
pub fn trials(
    params: &CargoExperimentParams,
    kinds: &[PolicyKind],
    seed: u64,
    now: &dyn Fn() -> f64,
) -> Result<Vec<TrialRecord>, PolicyError> {
    learners(params, kinds, seed, now)?
        .into_iter()
        .zip(kinds)
        .map(|((learner, time_s), &kind)| {
            let mut run =
                TrialRun::learned(params, kind, seed, (learner, time_s), table3_rule(params));
            run.run(now)?;
            Ok(run.finish().0)
        })
        .collect()
}

/// Table 3's rule for planning a learned theta: when viable, or on request
/// ([`CargoExperimentParams::plan_non_viable`]) when finite.
pub fn table3_rule(params: &CargoExperimentParams) -> PlanRule {
    PlanRule::IfViable {
        or_finite: params.plan_non_viable,
    }
}

/// A cargo trial (learn from `seed`, plan from trial `seed`'s start) that
/// can be advanced step by step: [`trial`], [`table4_row`] and the lab's
/// "Reproduce the paper" panel all run it.
pub struct TrialRun {
    /// The policy.
    pub kind: PolicyKind,
    /// The trial's seed.
    pub seed: u64,
    start_m: [f64; 3],
    run: LearnThenPlan<CargoTask>,
}

impl TrialRun {
    /// Sets up the trial; plans under `rule`.
    ///
    /// # Errors
    /// The reason when the parameters are refused.
    pub fn new(
        params: &CargoExperimentParams,
        kind: PolicyKind,
        seed: u64,
        rule: PlanRule,
    ) -> Result<Self, PolicyError> {
        let learner = params.learner(kind, seed)?;
        Ok(Self::learned(params, kind, seed, (learner, 0.0), rule))
    }

    /// The trial with `learner` (learning, or learned in `learning_time_s`
    /// already) in place of a new one.
    fn learned(
        params: &CargoExperimentParams,
        kind: PolicyKind,
        seed: u64,
        (learner, learning_time_s): (Learner<CargoTask>, f64),
        rule: PlanRule,
    ) -> Self {
        let start = params.start_state(seed);
        let start_m = [start[0], start[1], start[2]];
        let mut run = LearnThenPlan::new(learner, rule, start, params.rollout.clone(), seed);
        run.learning_time_s = learning_time_s;
        Self {
            kind,
            seed,
            start_m,
            run,
        }
    }

    /// The learning run and the planning under way.
    pub fn stepper(&self) -> &LearnThenPlan<CargoTask> {
        &self.run
    }

    /// One step ([`LearnThenPlan::step`]).
    ///
    /// # Errors
    /// As [`LearnThenPlan::step`].
    pub fn step(
        &mut self,
        max_decisions: usize,
        now: &dyn Fn() -> f64,
    ) -> Result<Phase, PolicyError> {
        self.run.step(max_decisions, now)
    }

    /// Runs to the end.
    ///
    /// # Errors
    /// As [`LearnThenPlan::step`].
    pub fn run(&mut self, now: &dyn Fn() -> f64) -> Result<(), PolicyError> {
        self.run.run(now)
    }

    /// The trial's record and its trajectory, when one was planned.
    pub fn finish(self) -> (TrialRecord, Option<Trajectory>) {
        let (learning_time_s, planning_time_s) =
            (self.run.learning_time_s, self.run.planning_time_s);
        let (learning, trajectory) = self.run.finish();
        let metrics = trajectory.as_ref().map(CargoMetrics::of);
        let record = TrialRecord {
            seed: self.seed,
            start_m: self.start_m,
            learning,
            learning_time_s,
            comp_time_s: metrics.as_ref().map(|_| planning_time_s),
            metrics,
        };
        (record, trajectory)
    }
}

/// A mean and a standard deviation (population); `NaN`s when empty.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Stat {
    /// The mean.
    pub mean: f64,
    /// The standard deviation.
    pub sd: f64,
}

impl Stat {
    /// The mean and sd of `values`.
    pub fn of(values: &[f64]) -> Self {
        if values.is_empty() {
            return Self {
                mean: f64::NAN,
                sd: f64::NAN,
            };
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let var = values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n;
        Self {
            mean,
            sd: var.sqrt(),
        }
    }
}

/// One row of Table 3 (statistics over completed trials; times over
/// planned and all trials).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Table3Row {
    /// The policy.
    pub policy: PolicyKind,
    /// Trials run.
    pub trials: usize,
    /// Trials whose trajectory reached the goal set, in %.
    pub percent_completed: f64,
    /// Trials whose learned theta was viable, in %.
    pub viable_percent: f64,
    /// Time to the goal.
    pub t_s: Stat,
    /// Final distance to the goal, in cm.
    pub p_cm: Stat,
    /// Final swing, in degrees.
    pub eta_deg: Stat,
    /// Largest swing, in degrees.
    pub max_eta_deg: Stat,
    /// Planning time per trajectory.
    pub comp_time_s: Stat,
    /// Learning time per trial.
    pub learning_time_s: Stat,
    /// Mean planning time per 50 Hz decision, in s.
    pub decision_time_s: f64,
}

impl Table3Row {
    /// Summarises a policy's trials.
    pub fn summarize(policy: PolicyKind, trials: &[TrialRecord]) -> Self {
        let completed: Vec<&CargoMetrics> = trials
            .iter()
            .filter_map(|t| t.metrics.as_ref())
            .filter(|m| m.completed)
            .collect();
        let column = |f: &dyn Fn(&CargoMetrics) -> f64| {
            Stat::of(&completed.iter().map(|m| f(m)).collect::<Vec<_>>())
        };
        let n = trials.len().max(1) as f64;
        let comp: Vec<f64> = trials.iter().filter_map(|t| t.comp_time_s).collect();
        let steps: f64 = trials
            .iter()
            .filter_map(|t| t.metrics.as_ref())
            .map(|m| m.steps as f64)
            .sum();
        Self {
            policy,
            trials: trials.len(),
            percent_completed: 100.0 * completed.len() as f64 / n,
            viable_percent: 100.0 * trials.iter().filter(|t| t.learning.viable).count() as f64 / n,
            t_s: column(&|m| m.t_s),
            p_cm: column(&|m| 100.0 * m.final_p_m),
            eta_deg: column(&|m| m.final_eta_rad.to_degrees()),
            max_eta_deg: column(&|m| m.max_eta_rad.to_degrees()),
            comp_time_s: Stat::of(&comp),
            learning_time_s: Stat::of(
                &trials.iter().map(|t| t.learning_time_s).collect::<Vec<_>>(),
            ),
            decision_time_s: if steps > 0.0 {
                comp.iter().sum::<f64>() / steps
            } else {
                f64::NAN
            },
        }
    }
}

/// Fig. 5 for one policy: learning time, iterations and the mean learning curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fig5Row {
    /// The policy.
    pub policy: PolicyKind,
    /// Trials run.
    pub trials: usize,
    /// Learning time per trial (Fig. 5a).
    pub learning_time_s: Stat,
    /// Iterations to a stop rule.
    pub iterations: Stat,
    /// Trials with a viable theta, in %.
    pub viable_percent: f64,
    /// The learning curve (mean `v_s` per iteration) averaged over trials;
    /// a finished trial holds its last value (Fig. 5b).
    pub mean_curve: Vec<f64>,
    /// The mean theta over the trials.
    pub mean_theta: Vec<f64>,
}

impl Fig5Row {
    /// Summarises learning runs with their times.
    pub fn summarize(policy: PolicyKind, runs: &[(LearnOutcome, f64)]) -> Self {
        let n = runs.len().max(1) as f64;
        let longest = runs.iter().map(|(o, _)| o.curve.len()).max().unwrap_or(0);
        let mean_curve = (0..longest)
            .map(|i| {
                runs.iter()
                    .map(|(o, _)| o.curve.get(i).or(o.curve.last()).copied().unwrap_or(0.0))
                    .sum::<f64>()
                    / n
            })
            .collect();
        let d = runs.first().map_or(0, |(o, _)| o.theta.len());
        let mean_theta = (0..d)
            .map(|k| runs.iter().map(|(o, _)| o.theta[k]).sum::<f64>() / n)
            .collect();
        Self {
            policy,
            trials: runs.len(),
            learning_time_s: Stat::of(&runs.iter().map(|(_, t)| *t).collect::<Vec<_>>()),
            iterations: Stat::of(
                &runs
                    .iter()
                    .map(|(o, _)| o.iterations as f64)
                    .collect::<Vec<_>>(),
            ),
            viable_percent: 100.0 * runs.iter().filter(|(o, _)| o.viable).count() as f64 / n,
            mean_curve,
            mean_theta,
        }
    }
}

/// How the flight analogue flies a plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum FlightMode {
    /// Replay the planned 50 Hz input sequence without feedback.
    #[default]
    OpenLoop,
    /// Run the policy at 50 Hz on the plant's measured state.
    ClosedLoop,
}

/// The higher-fidelity plant of the Table 4 analogue (SPEC section 3).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct FlightParams {
    /// RK4 substeps per second (1 kHz).
    pub integration_rate_hz: f64,
    /// The first-order actuator lag's time constant (0.05 s).
    pub actuator_lag_s: f64,
    /// The standard deviation of a gust acceleration on the vehicle, drawn
    /// per 50 Hz step (0 = calm).
    pub gust_m_s2: f64,
    /// The load's mass (45 g in the paper's experiments).
    pub load_mass_kg: f64,
    /// Open- or closed-loop.
    pub mode: FlightMode,
}

impl Default for FlightParams {
    fn default() -> Self {
        Self {
            integration_rate_hz: 1000.0,
            actuator_lag_s: 0.05,
            gust_m_s2: 0.0,
            load_mass_kg: 0.045,
            mode: FlightMode::OpenLoop,
        }
    }
}

impl FlightParams {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), PolicyError> {
        crate::system::cargo::check_positive("load_mass_kg", self.load_mass_kg, 1e3)?;
        self.disturbance().validate()
    }

    /// The plant's disturbances: the lag and gusts on the vehicle alone.
    pub fn disturbance(&self) -> CargoDisturbance {
        CargoDisturbance {
            actuator_lag_s: Some(self.actuator_lag_s),
            vehicle_gust_m_s2: self.gust_m_s2,
            integration_rate_hz: self.integration_rate_hz,
            ..CargoDisturbance::default()
        }
    }
}

/// What one flight measured.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FlightRecord {
    /// The flight's duration, in s.
    pub t_s: f64,
    /// The largest `|eta|`, in rad.
    pub max_eta_rad: f64,
    /// The energy put into the load's motion relative to the vehicle: the
    /// integral of the positive part of `dE/dt`, `E` = kinetic + potential, in J.
    pub energy_j: f64,
    /// Whether the flight ended in the goal set.
    pub completed: bool,
    /// The plant's state at every 50 Hz step.
    pub states: Vec<Vec<f64>>,
}

/// Flies from the planned trajectory's start on the higher-fidelity plant:
/// RK4 at `integration_rate_hz`, the vehicle acceleration following the
/// command through a first-order lag, optional gusts. Open-loop replays the
/// plan's inputs; closed-loop runs `kind` with `theta` on the plant state.
pub fn fly(
    params: &CargoExperimentParams,
    flight: &FlightParams,
    kind: PolicyKind,
    theta: &[f64],
    planned: &Trajectory,
    seed: u64,
) -> Result<FlightRecord, PolicyError> {
    let mut flying = Flight::new(params, flight, kind, theta, planned, seed)?;
    while flying.step() {}
    Ok(flying.finish())
}

/// A flight of [`fly`] in progress, one 50 Hz step at a time: a whole
/// flight is hundreds of steps of 20 RK4 substeps, over a UI frame's budget.
pub struct Flight {
    task: CargoTask,
    policy: Policy,
    theta: Vec<f64>,
    mode: FlightMode,
    /// The planned inputs (open loop).
    planned_u: Vec<Option<Vec<f64>>>,
    plant: CargoPlant,
    rng: StdRng,
    x: Vec<f64>,
    max_steps: usize,
    steps: usize,
    mass: f64,
    energy: f64,
    energy_j: f64,
    max_eta_rad: f64,
    states: Vec<Vec<f64>>,
    stopped: bool,
}

impl Flight {
    /// A flight of [`fly`], not started.
    ///
    /// # Errors
    /// When the flight's or the experiment's parameters are refused.
    pub fn new(
        params: &CargoExperimentParams,
        flight: &FlightParams,
        kind: PolicyKind,
        theta: &[f64],
        planned: &Trajectory,
        seed: u64,
    ) -> Result<Self, PolicyError> {
        flight.validate()?;
        let task = params.task()?;
        let system: &CargoSystem = task.system();
        let plant = CargoPlant::new(system.params(), &flight.disturbance())?;
        let x = planned
            .rows
            .first()
            .map(|r| r.x.clone())
            .unwrap_or_else(|| vec![0.0; STATE_DIM]);
        let max_steps = match flight.mode {
            FlightMode::OpenLoop => planned.rows.len().saturating_sub(1),
            FlightMode::ClosedLoop => {
                (params.rollout.max_duration_s / system.dt_s()).round() as usize
            }
        };
        let mass = flight.load_mass_kg;
        let energy = mass * system.relative_swing_energy_j_per_kg(&x);
        Ok(Self {
            policy: params.policy(kind),
            theta: theta.to_vec(),
            mode: flight.mode,
            planned_u: planned.rows.iter().map(|r| r.u.clone()).collect(),
            plant,
            rng: StdRng::seed_from_u64(seed),
            max_eta_rad: swing_norm(&x),
            states: vec![x.clone()],
            x,
            max_steps,
            steps: 0,
            mass,
            energy,
            energy_j: 0.0,
            stopped: false,
            task,
        })
    }

    /// One 50 Hz step; returns whether the flight goes on.
    pub fn step(&mut self) -> bool {
        let arrived = self.mode == FlightMode::ClosedLoop && self.task.in_goal(&self.x);
        if self.stopped || self.steps >= self.max_steps || arrived {
            self.stopped = true;
            return false;
        }
        let command: Vec<f64> = match self.mode {
            FlightMode::OpenLoop => self.planned_u[self.steps]
                .clone()
                .unwrap_or_else(|| vec![0.0; INPUT_DIM]),
            FlightMode::ClosedLoop => {
                decide(
                    &self.task,
                    &self.policy,
                    &self.theta,
                    &self.x,
                    &mut self.rng,
                )
                .u
            }
        };
        let system = self.task.system();
        self.plant.draw_gust(&mut self.rng);
        for _ in 0..self.plant.substeps() {
            self.plant.substep(&command, &mut self.x);
            let e = self.mass * system.relative_swing_energy_j_per_kg(&self.x);
            self.energy_j += (e - self.energy).max(0.0);
            self.energy = e;
            self.max_eta_rad = self.max_eta_rad.max(swing_norm(&self.x));
        }
        if self.x.iter().any(|v| !v.is_finite()) {
            self.stopped = true;
            return false;
        }
        self.states.push(self.x.clone());
        self.steps += 1;
        true
    }

    /// The share of the longest possible flight flown, in `[0, 1]`.
    pub fn progress(&self) -> f64 {
        if self.stopped {
            1.0
        } else {
            self.steps as f64 / self.max_steps.max(1) as f64
        }
    }

    /// What the flight measured.
    pub fn finish(self) -> FlightRecord {
        FlightRecord {
            t_s: self.steps as f64 * self.task.system().dt_s(),
            max_eta_rad: self.max_eta_rad,
            energy_j: self.energy_j,
            completed: self.task.in_goal(&self.x),
            states: self.states,
        }
    }
}

fn swing_norm(x: &[f64]) -> f64 {
    x[SWING].iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// The Table 4 analogue for one policy.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Table4Row {
    /// The policy.
    pub policy: PolicyKind,
    /// Whether the learned theta was viable.
    pub viable: bool,
    /// The planned trajectory's metrics on the learning model.
    pub planned: CargoMetrics,
    /// The largest swing in flight, in degrees.
    pub max_eta_deg: f64,
    /// The energy of the load's relative motion, in J.
    pub energy_j: f64,
    /// Whether the flight ended in the goal set.
    pub flight_completed: bool,
}

/// The Table 4 analogue for `kind`: learn from `seed`, plan from the
/// experiment's start (trial `seed`), fly the plan.
pub fn table4_row(
    params: &CargoExperimentParams,
    flight: &FlightParams,
    kind: PolicyKind,
    seed: u64,
) -> Result<Table4Row, PolicyError> {
    let mut run = TrialRun::new(params, kind, seed, PlanRule::UnlessDiverged)?;
    run.run(&|| 0.0)?;
    let (record, trajectory) = run.finish();
    table4_of(params, flight, kind, &record, trajectory.as_ref())
}

/// The Table 4 analogue from a finished [`TrialRun`] of `kind` under
/// [`PlanRule::UnlessDiverged`]: fly its plan.
///
/// # Errors
/// When learning diverged (nothing was planned) or the flight is refused.
pub fn table4_of(
    params: &CargoExperimentParams,
    flight: &FlightParams,
    kind: PolicyKind,
    trial: &TrialRecord,
    trajectory: Option<&Trajectory>,
) -> Result<Table4Row, PolicyError> {
    let Some(trajectory) = trajectory else {
        return Err(PolicyError(format!(
            "{}: learning diverged; nothing to fly",
            kind.label()
        )));
    };
    let record = fly(
        params,
        flight,
        kind,
        &trial.learning.theta,
        trajectory,
        trial.seed,
    )?;
    Ok(Table4Row::of(kind, trial, trajectory, &record))
}

impl Table4Row {
    /// The row of `kind` from its trial, the planned trajectory and its flight.
    pub fn of(
        kind: PolicyKind,
        trial: &TrialRecord,
        planned: &Trajectory,
        flight: &FlightRecord,
    ) -> Self {
        Self {
            policy: kind,
            viable: trial.learning.viable,
            planned: CargoMetrics::of(planned),
            max_eta_deg: flight.max_eta_rad.to_degrees(),
            energy_j: flight.energy_j,
            flight_completed: flight.completed,
        }
    }
}

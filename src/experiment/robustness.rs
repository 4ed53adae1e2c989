//! Beyond the paper: where the learned cargo (or rendezvous) controller
//! still holds under noise and model mismatch.
//!
//! Three sweeps, each against the same trials per policy:
//! - **noise**: process noise of sd `sigma` on every state component per
//!   50 Hz step (SI units and rad), plus a fixed observation noise; theta is
//!   learned under that noise (Algorithm 1 with noisy transitions), and the
//!   axial policies fit their axis maxima by least squares over
//!   `axis_samples_noisy` samples (the paper's "linear regression instead
//!   of Lagrange interpolation");
//! - **gust**: gusts of sd `g` on the vehicle and on the load;
//! - **cable**: a plant cable length other than the 0.62 m learned with.
//!
//! Gusts, cable and the fixed `disturbance` (an actuator lag, a plant input
//! bound) act on the plant only ([`crate::system::cargo_plant`]; for the
//! rendezvous on every vehicle, [`crate::system::rendezvous_plant`]); the
//! policy keeps sampling the model it learned with. Success = the true
//! state reached the goal set (the rendezvous: the agents met) within the
//! cap. The rendezvous trials all start from SPEC's starts and differ in
//! their learning and noise seeds.
//!
//! The work is cut into [`Unit`]s (a policy, a trial, a noise level to learn
//! at), each steppable ([`UnitRun::step`]) so that the lab can spread it
//! over frames and the CLI over threads.

use super::cargo::{CargoExperimentParams, Stat};
use super::rendezvous::RendezvousExperimentParams;
use crate::learn::{LearnOutcome, LearnParams, Learner};
use crate::policy::{Policy, PolicyError, PolicyKind};
use crate::system::cargo_plant::{CargoDisturbance, CargoPlant};
use crate::system::noise::NoiseModel;
use crate::system::plant::Plant;
use crate::system::rendezvous_plant::{RendezvousDisturbance, RendezvousPlant};
use crate::task::cargo::{CargoMetrics, CargoTask};
use crate::task::rendezvous::{RendezvousMetrics, RendezvousTask};
use crate::task::rollout::{Rollout, RolloutParams, Trajectory};
use crate::task::Task;
use serde::{Deserialize, Serialize};

/// The task the experiment runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RobustnessTask {
    /// The cargo delivery (Sec. 4.2) with `base`'s settings.
    #[default]
    Cargo,
    /// The rendezvous (Sec. 4.3) with `rendezvous`'s settings.
    Rendezvous,
}

/// Which parameter a sweep varies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Sweep {
    /// Process-noise sd per component and step.
    Noise,
    /// Gust sd on the vehicle and the load, m/s^2.
    Gust,
    /// The plant's cable length, m.
    Cable,
}

impl Sweep {
    /// Every sweep, in report order.
    pub const ALL: [Sweep; 3] = [Self::Noise, Self::Gust, Self::Cable];

    /// A label with the level's unit.
    pub fn label(self) -> &'static str {
        match self {
            Self::Noise => "process noise sd",
            Self::Gust => "gust sd m/s^2",
            Self::Cable => "plant cable m",
        }
    }
}

/// The experiment's settings; serde, with our defaults.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RobustnessParams {
    /// The task swept.
    pub task: RobustnessTask,
    /// Task, learning, planning, policy settings and starts (cargo).
    pub base: CargoExperimentParams,
    /// The same for the rendezvous (its `task.model.vehicle` is each
    /// vehicle's model, which the gusts, lag and cable disturb).
    pub rendezvous: RendezvousExperimentParams,
    /// The policies compared.
    pub policies: Vec<PolicyKind>,
    /// Trials per policy and level (trial `i` uses seed `seed + i`).
    pub trials: usize,
    /// The first trial's seed.
    pub seed: u64,
    /// Process-noise levels (sd per component and step).
    pub noise_levels: Vec<f64>,
    /// The observation noise's sd per component in the noise sweep's
    /// noisy levels.
    pub observation_std: f64,
    /// Gust levels (sd, m/s^2, on vehicle and load).
    pub gusts_m_s2: Vec<f64>,
    /// Plant cable lengths, m.
    pub cable_lengths_m: Vec<f64>,
    /// Disturbances on the plant in every cell (lag, input bound); the
    /// sweeps set its gusts and cable length.
    pub disturbance: CargoDisturbance,
    /// Samples per axis `k` of the axial policies where noise is on.
    pub axis_samples_noisy: usize,
    /// Learn under each noise level (else plan the noiseless theta).
    pub learn_under_noise: bool,
}

impl Default for RobustnessParams {
    fn default() -> Self {
        Self {
            task: RobustnessTask::Cargo,
            base: CargoExperimentParams::default(),
            rendezvous: RendezvousExperimentParams::default(),
            policies: PolicyKind::AXIAL.to_vec(),
            trials: 10,
            seed: 0,
            noise_levels: vec![0.0, 1e-4, 3e-4, 1e-3, 3e-3],
            observation_std: 0.0,
            gusts_m_s2: vec![0.0, 0.05, 0.1, 0.2, 0.5, 1.0],
            cable_lengths_m: vec![0.31, 0.465, 0.62, 0.93, 1.24],
            disturbance: CargoDisturbance::default(),
            axis_samples_noisy: 7,
            learn_under_noise: true,
        }
    }
}

/// The most levels one sweep may hold.
pub const MAX_LEVELS: usize = 64;

impl RobustnessParams {
    /// Checks every field: levels finite, non-negative (cable lengths
    /// positive), at most [`MAX_LEVELS`] per sweep; `k` in [3, 64].
    pub fn validate(&self) -> Result<(), PolicyError> {
        match self.task {
            RobustnessTask::Cargo => self.base.validate()?,
            RobustnessTask::Rendezvous => self.rendezvous.validate()?,
        }
        if self.policies.is_empty() {
            return Err(PolicyError("at least one policy is needed".into()));
        }
        if self.trials == 0 || self.trials > 100_000 {
            return Err(PolicyError(format!(
                "trials must be in [1, 100000], got {}",
                self.trials
            )));
        }
        if self.seed.checked_add(self.trials as u64).is_none() {
            return Err(PolicyError(format!(
                "seed {} + trials {} passes the largest seed, {}",
                self.seed,
                self.trials,
                u64::MAX
            )));
        }
        for (sweep, levels) in [
            (Sweep::Noise, &self.noise_levels),
            (Sweep::Gust, &self.gusts_m_s2),
            (Sweep::Cable, &self.cable_lengths_m),
        ] {
            if levels.len() > MAX_LEVELS {
                return Err(PolicyError(format!(
                    "{}: at most {MAX_LEVELS} levels",
                    sweep.label()
                )));
            }
            for &level in levels {
                self.cell_setup(sweep, level)?;
            }
        }
        let some_noise = NoiseModel::uniform(self.state_dim(), 1.0, 0.0);
        let noisy = self.with_noise_policy(&self.policy(PolicyKind::ConvexSum), &some_noise);
        for &kind in &self.policies {
            let policy = Policy {
                kind,
                ..noisy.clone()
            };
            policy.params.validate(kind, self.input_dim())?;
        }
        Ok(())
    }

    /// The swept task's state dimension `d_x`.
    pub fn state_dim(&self) -> usize {
        match self.task {
            RobustnessTask::Cargo => crate::system::cargo::STATE_DIM,
            RobustnessTask::Rendezvous => self.rendezvous.task.model.state_dim(),
        }
    }

    /// The swept task's input dimension `d_u`.
    pub fn input_dim(&self) -> usize {
        match self.task {
            RobustnessTask::Cargo => crate::system::cargo::INPUT_DIM,
            RobustnessTask::Rendezvous => self.rendezvous.input_dim(),
        }
    }

    /// A policy of `kind` with the swept task's settings.
    fn policy(&self, kind: PolicyKind) -> Policy {
        match self.task {
            RobustnessTask::Cargo => self.base.policy(kind),
            RobustnessTask::Rendezvous => self.rendezvous.policy(kind),
        }
    }

    /// The noise, plant disturbance of one cell, validated.
    fn cell_setup(
        &self,
        sweep: Sweep,
        level: f64,
    ) -> Result<(NoiseModel, CargoDisturbance), PolicyError> {
        let mut disturbance = self.disturbance.clone();
        let noise = match sweep {
            Sweep::Noise => NoiseModel::uniform(
                self.state_dim(),
                level,
                if level > 0.0 {
                    self.observation_std
                } else {
                    0.0
                },
            ),
            Sweep::Gust => {
                disturbance.vehicle_gust_m_s2 = level;
                disturbance.load_gust_m_s2 = level;
                NoiseModel::none()
            }
            Sweep::Cable => {
                disturbance.cable_length_m = Some(level);
                NoiseModel::none()
            }
        };
        noise.validate(self.state_dim())?;
        disturbance.validate()?;
        Ok((noise, disturbance))
    }

    /// `policy` with `axis_samples_noisy` samples per axis under `noise`,
    /// weighted as its known process noise gives
    /// ([`NoiseModel::axis_sample_weights`]).
    fn with_noise_policy(&self, policy: &Policy, noise: &NoiseModel) -> Policy {
        let mut policy = policy.clone();
        if !noise.is_zero() {
            policy.params.axis_samples = self.axis_samples_noisy;
            policy.params.axis_sample_weights = noise.axis_sample_weights(self.axis_samples_noisy);
        }
        policy
    }

    /// The work: one unit per policy, trial and noise level learned at.
    pub fn units(&self) -> Vec<Unit> {
        let levels = if self.learn_under_noise {
            self.noise_levels.len().max(1)
        } else {
            1
        };
        let mut units = Vec::new();
        for &policy in &self.policies {
            for trial in 0..self.trials {
                for learn_level in 0..levels {
                    units.push(Unit {
                        policy,
                        seed: self.seed + trial as u64,
                        learn_level,
                    });
                }
            }
        }
        units
    }
}

/// A share of the work: learn theta for `policy` from `seed` (under noise
/// level `learn_level` when learning under noise), then plan every cell
/// that uses that theta.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Unit {
    /// The policy.
    pub policy: PolicyKind,
    /// The trial's seed (learning, start, noise).
    pub seed: u64,
    /// The index into `noise_levels` learned at (0 without noise learning).
    pub learn_level: usize,
}

/// One planned cell of one trial.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CellRecord {
    /// The sweep.
    pub sweep: Sweep,
    /// The level's index in its sweep.
    pub level: usize,
    /// The policy.
    pub policy: PolicyKind,
    /// Whether theta was viable (a non-viable theta is not planned).
    pub viable: bool,
    /// The trajectory's metrics, when planned.
    pub metrics: Option<CargoMetrics>,
}

/// What a task brings to the experiment: its settings, its plant under a
/// vehicle disturbance, its start and its metrics (for the rendezvous,
/// [`CargoMetrics`]' `final_p_m` is the largest distance between two
/// agents at the end and the swings are the largest of any load).
pub trait SweptTask: Task + Sized + 'static {
    /// The task, learning and planning settings from `params`.
    fn setup(params: &RobustnessParams) -> Result<(Self, LearnParams, RolloutParams), PolicyError>;
    /// The plant flying `disturbance` (on every vehicle).
    fn plant(
        params: &RobustnessParams,
        disturbance: &CargoDisturbance,
    ) -> Result<Box<dyn Plant>, PolicyError>;
    /// The start of the trial of `seed`.
    fn start(&self, params: &RobustnessParams, seed: u64) -> Vec<f64>;
    /// The cell's metrics.
    fn metrics(&self, trajectory: &Trajectory) -> CargoMetrics;
}

impl SweptTask for CargoTask {
    fn setup(params: &RobustnessParams) -> Result<(Self, LearnParams, RolloutParams), PolicyError> {
        let b = &params.base;
        Ok((b.task()?, b.learn.clone(), b.rollout.clone()))
    }

    fn plant(
        params: &RobustnessParams,
        disturbance: &CargoDisturbance,
    ) -> Result<Box<dyn Plant>, PolicyError> {
        Ok(Box::new(CargoPlant::new(
            &params.base.task.model,
            disturbance,
        )?))
    }

    fn start(&self, params: &RobustnessParams, seed: u64) -> Vec<f64> {
        params.base.start_state(seed)
    }

    fn metrics(&self, trajectory: &Trajectory) -> CargoMetrics {
        CargoMetrics::of(trajectory)
    }
}

impl SweptTask for RendezvousTask {
    fn setup(params: &RobustnessParams) -> Result<(Self, LearnParams, RolloutParams), PolicyError> {
        let r = &params.rendezvous;
        Ok((r.task()?, r.learn.clone(), r.rollout.clone()))
    }

    fn plant(
        params: &RobustnessParams,
        disturbance: &CargoDisturbance,
    ) -> Result<Box<dyn Plant>, PolicyError> {
        let disturbance = RendezvousDisturbance {
            vehicle: disturbance.clone(),
            ..RendezvousDisturbance::default()
        };
        Ok(Box::new(RendezvousPlant::new(
            &params.rendezvous.task.model,
            &disturbance,
        )?))
    }

    fn start(&self, _params: &RobustnessParams, _seed: u64) -> Vec<f64> {
        self.start_state()
    }

    fn metrics(&self, trajectory: &Trajectory) -> CargoMetrics {
        let m = RendezvousMetrics::of(self, trajectory);
        CargoMetrics {
            completed: m.completed,
            t_s: m.t_s,
            final_p_m: m.final_distance_m,
            final_eta_rad: trajectory
                .rows
                .last()
                .map_or(0.0, |r| self.max_swing_rad(&r.x)),
            max_eta_rad: m.max_eta_rad,
            diverged: m.diverged,
            steps: m.steps,
        }
    }
}

/// A unit in progress on task `T`: learning, then its rollouts one after
/// the other.
pub struct TaskRun<T: SweptTask> {
    unit: Unit,
    params: RobustnessParams,
    task: T,
    rollout_params: RolloutParams,
    learner: Option<Learner<T>>,
    outcome: Option<LearnOutcome>,
    /// The cells still to plan, and the one being planned.
    cells: Vec<(Sweep, usize)>,
    rollout: Option<(Sweep, usize, Rollout<T>)>,
    records: Vec<CellRecord>,
}

/// A unit in progress, on the swept task.
pub enum UnitRun {
    /// On the cargo task.
    Cargo(Box<TaskRun<CargoTask>>),
    /// On the rendezvous task.
    Rendezvous(Box<TaskRun<RendezvousTask>>),
}

/// Learning decisions per [`UnitRun::step`] (a part of an iteration, so
/// that a step stays well inside a frame).
pub const DECISIONS_PER_STEP: usize = 256;

/// A seed stream per cell, so that cells draw independent noise.
fn cell_seed(seed: u64, sweep: Sweep, level: usize) -> u64 {
    seed ^ ((sweep as u64 + 1) << 40) ^ ((level as u64 + 1) << 32)
}

impl UnitRun {
    /// Starts `unit` of `params` (which must have passed validation).
    pub fn new(params: &RobustnessParams, unit: Unit) -> Result<Self, PolicyError> {
        Ok(match params.task {
            RobustnessTask::Cargo => Self::Cargo(Box::new(TaskRun::new(params, unit)?)),
            RobustnessTask::Rendezvous => Self::Rendezvous(Box::new(TaskRun::new(params, unit)?)),
        })
    }

    /// The unit.
    pub fn unit(&self) -> Unit {
        match self {
            Self::Cargo(r) => r.unit,
            Self::Rendezvous(r) => r.unit,
        }
    }

    /// Whether every cell is planned.
    pub fn is_finished(&self) -> bool {
        match self {
            Self::Cargo(r) => r.is_finished(),
            Self::Rendezvous(r) => r.is_finished(),
        }
    }

    /// Up to [`DECISIONS_PER_STEP`] decisions of learning, or one planning
    /// step; `Ok(false)` once finished.
    pub fn step(&mut self) -> Result<bool, PolicyError> {
        match self {
            Self::Cargo(r) => r.step(),
            Self::Rendezvous(r) => r.step(),
        }
    }

    /// The learning outcome, once learned.
    pub fn outcome(&self) -> Option<&LearnOutcome> {
        match self {
            Self::Cargo(r) => r.outcome.as_ref(),
            Self::Rendezvous(r) => r.outcome.as_ref(),
        }
    }

    /// Runs to the end and returns the unit's records.
    pub fn run(mut self) -> Result<UnitRecord, PolicyError> {
        while self.step()? {}
        Ok(self.finish())
    }

    /// The records so far (all of them once finished).
    pub fn finish(self) -> UnitRecord {
        match self {
            Self::Cargo(r) => (*r).finish(),
            Self::Rendezvous(r) => (*r).finish(),
        }
    }
}

impl<T: SweptTask> TaskRun<T> {
    /// Starts `unit` of `params` (which must have passed validation).
    fn new(params: &RobustnessParams, unit: Unit) -> Result<Self, PolicyError> {
        let (task, learn, rollout_params) = T::setup(params)?;
        let level = params
            .noise_levels
            .get(unit.learn_level)
            .copied()
            .unwrap_or(0.0);
        let noisy = params.learn_under_noise && level > 0.0;
        let noise = if noisy {
            NoiseModel::uniform(params.state_dim(), level, 0.0)
        } else {
            NoiseModel::none()
        };
        let policy = params.with_noise_policy(&params.policy(unit.policy), &noise);
        let learner =
            Learner::new(task.clone(), policy, learn, unit.seed)?.with_noise(noise, unit.seed)?;
        let mut cells = Vec::new();
        if params.learn_under_noise {
            if unit.learn_level < params.noise_levels.len() {
                cells.push((Sweep::Noise, unit.learn_level));
            }
        } else {
            cells.extend((0..params.noise_levels.len()).map(|l| (Sweep::Noise, l)));
        }
        if unit.learn_level == 0 {
            cells.extend((0..params.gusts_m_s2.len()).map(|l| (Sweep::Gust, l)));
            cells.extend((0..params.cable_lengths_m.len()).map(|l| (Sweep::Cable, l)));
        }
        cells.reverse();
        Ok(Self {
            unit,
            params: params.clone(),
            task,
            rollout_params,
            learner: Some(learner),
            outcome: None,
            cells,
            rollout: None,
            records: Vec::new(),
        })
    }

    fn is_finished(&self) -> bool {
        self.learner.is_none() && self.rollout.is_none() && self.cells.is_empty()
    }

    fn step(&mut self) -> Result<bool, PolicyError> {
        if let Some(learner) = &mut self.learner {
            learner.advance(DECISIONS_PER_STEP);
            if learner.is_finished() {
                self.outcome = Some(learner.outcome());
                self.learner = None;
            }
            return Ok(true);
        }
        if let Some((_, _, rollout)) = &mut self.rollout {
            if rollout.step().is_some() && !rollout.is_finished() {
                return Ok(true);
            }
            let (sweep, level, rollout) = self.rollout.take().expect("a rollout in progress");
            self.records.push(CellRecord {
                sweep,
                level,
                policy: self.unit.policy,
                // A non-viable theta is planned only on request (plan_non_viable).
                viable: self.outcome.as_ref().is_some_and(|o| o.viable),
                metrics: Some(self.task.metrics(rollout.trajectory())),
            });
            return Ok(true);
        }
        let Some((sweep, level)) = self.cells.pop() else {
            return Ok(false);
        };
        let outcome = self.outcome.as_ref().expect("learning is done");
        let plannable = outcome.viable
            || (self.params.base.plan_non_viable && outcome.theta.iter().all(|t| t.is_finite()));
        if !plannable {
            self.records.push(CellRecord {
                sweep,
                level,
                policy: self.unit.policy,
                viable: false,
                metrics: None,
            });
            return Ok(true);
        }
        let value = match sweep {
            Sweep::Noise => self.params.noise_levels[level],
            Sweep::Gust => self.params.gusts_m_s2[level],
            Sweep::Cable => self.params.cable_lengths_m[level],
        };
        let (noise, disturbance) = self.params.cell_setup(sweep, value)?;
        let policy = self
            .params
            .with_noise_policy(&self.params.policy(self.unit.policy), &noise);
        let plant = if disturbance.is_none() {
            None
        } else {
            Some(T::plant(&self.params, &disturbance)?)
        };
        let rollout = Rollout::new(
            self.task.clone(),
            policy,
            outcome.theta.clone(),
            self.task.start(&self.params, self.unit.seed),
            self.rollout_params.clone(),
            self.unit.seed,
        )?
        .with_disturbances(noise, plant, cell_seed(self.unit.seed, sweep, level))?;
        self.rollout = Some((sweep, level, rollout));
        Ok(true)
    }

    fn finish(self) -> UnitRecord {
        UnitRecord {
            unit: self.unit,
            viable: self.outcome.as_ref().is_some_and(|o| o.viable),
            theta: self.outcome.map(|o| o.theta).unwrap_or_default(),
            cells: self.records,
        }
    }
}

/// What one unit produced.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct UnitRecord {
    /// The unit.
    pub unit: Unit,
    /// Whether its theta was viable.
    pub viable: bool,
    /// The learned theta.
    pub theta: Vec<f64>,
    /// Its planned cells.
    pub cells: Vec<CellRecord>,
}

/// One cell of the report: a policy at one level of one sweep, over trials.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RobustnessCell {
    /// The sweep.
    pub sweep: Sweep,
    /// The level's value.
    pub level: f64,
    /// The policy.
    pub policy: PolicyKind,
    /// Trials.
    pub trials: usize,
    /// Trials whose theta was viable, in %.
    pub viable_percent: f64,
    /// Trials that reached the goal set, in %.
    pub success_percent: f64,
    /// Trials whose rollout diverged, in %.
    pub diverged_percent: f64,
    /// Time to the goal over the successful trials, s.
    pub t_s: Stat,
    /// The largest swing over the planned trials, degrees.
    pub max_eta_deg: Stat,
    /// The final distance from the goal over the planned trials, cm (how
    /// close a controller holds where it cannot enter the small goal set).
    pub final_p_cm: Stat,
}

/// The experiment's result, cell by cell.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RobustnessReport {
    /// The settings.
    pub params: RobustnessParams,
    /// Sweeps x levels x policies.
    pub cells: Vec<RobustnessCell>,
}

impl RobustnessReport {
    /// Summarises the units' records.
    pub fn summarize(params: &RobustnessParams, records: &[UnitRecord]) -> Self {
        let mut cells = Vec::new();
        for sweep in Sweep::ALL {
            let levels = match sweep {
                Sweep::Noise => &params.noise_levels,
                Sweep::Gust => &params.gusts_m_s2,
                Sweep::Cable => &params.cable_lengths_m,
            };
            for (level, &value) in levels.iter().enumerate() {
                for &policy in &params.policies {
                    let trials: Vec<&CellRecord> = records
                        .iter()
                        .flat_map(|r| &r.cells)
                        .filter(|c| c.sweep == sweep && c.level == level && c.policy == policy)
                        .collect();
                    cells.push(RobustnessCell::of(sweep, value, policy, &trials));
                }
            }
        }
        Self {
            params: params.clone(),
            cells,
        }
    }

    /// The cell of `policy` at level index `level` of `sweep`.
    pub fn cell(&self, sweep: Sweep, level: usize, policy: PolicyKind) -> Option<&RobustnessCell> {
        let per_level = self.params.policies.len();
        let offset: usize = Sweep::ALL
            .iter()
            .take_while(|&&s| s != sweep)
            .map(|&s| self.levels(s).len() * per_level)
            .sum();
        let index = self.params.policies.iter().position(|&p| p == policy)?;
        self.cells.get(offset + level * per_level + index)
    }

    /// The levels of `sweep`.
    pub fn levels(&self, sweep: Sweep) -> &[f64] {
        match sweep {
            Sweep::Noise => &self.params.noise_levels,
            Sweep::Gust => &self.params.gusts_m_s2,
            Sweep::Cable => &self.params.cable_lengths_m,
        }
    }
}

impl RobustnessCell {
    fn of(sweep: Sweep, level: f64, policy: PolicyKind, trials: &[&CellRecord]) -> Self {
        let n = trials.len().max(1) as f64;
        let planned: Vec<&CargoMetrics> =
            trials.iter().filter_map(|c| c.metrics.as_ref()).collect();
        let completed: Vec<&&CargoMetrics> = planned.iter().filter(|m| m.completed).collect();
        let percent = |count: usize| 100.0 * count as f64 / n;
        Self {
            sweep,
            level,
            policy,
            trials: trials.len(),
            viable_percent: percent(trials.iter().filter(|c| c.viable).count()),
            success_percent: percent(completed.len()),
            diverged_percent: percent(planned.iter().filter(|m| m.diverged).count()),
            t_s: Stat::of(&completed.iter().map(|m| m.t_s).collect::<Vec<_>>()),
            max_eta_deg: Stat::of(
                &planned
                    .iter()
                    .map(|m| m.max_eta_rad.to_degrees())
                    .collect::<Vec<_>>(),
            ),
            final_p_cm: Stat::of(
                &planned
                    .iter()
                    .map(|m| 100.0 * m.final_p_m)
                    .collect::<Vec<_>>(),
            ),
        }
    }
}

/// Runs the whole experiment on this thread (the CLI spreads the units
/// over threads instead).
pub fn run(params: &RobustnessParams) -> Result<RobustnessReport, PolicyError> {
    params.validate()?;
    let records = params
        .units()
        .into_iter()
        .map(|unit| UnitRun::new(params, unit)?.run())
        .collect::<Result<Vec<_>, _>>()?;
    Ok(RobustnessReport::summarize(params, &records))
}

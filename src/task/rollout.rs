//! The planner: a closed-loop rollout of a learned controller at the
//! model's rate (50 Hz for cargo), capped in duration (Sec. 4.2).
//!
//! [`Rollout`] is steppable (one decision per [`Rollout::step`]) for a UI
//! that animates as it plans; [`Rollout::run`] plans the whole trajectory.
//!
//! Beyond the paper, a rollout may run under noise and on a plant other
//! than its model ([`Rollout::set_noise`], [`Rollout::set_plant`]): the
//! policy decides from the observed state (the true one plus observation
//! noise), sampling its model with process noise, and the plant advances
//! the true state, plus process noise. Without either, it is the paper's
//! planner bit for bit.

use super::{validate_task, Decider, Task};
use crate::policy::{DecisionPlan, Policy, PolicyError};
use crate::system::noise::NoiseModel;
use crate::system::plant::Plant;
use crate::system::ControlAffine;
use rand::rngs::StdRng;
use rand::SeedableRng;
use serde::{Deserialize, Serialize};

/// The most steps one rollout may take.
pub const MAX_STEPS: u64 = 10_000_000;

/// The planner's settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RolloutParams {
    /// The trajectory cap (SPEC: 100 s).
    pub max_duration_s: f64,
    /// A state component beyond this magnitude counts as divergence.
    pub divergence_bound: f64,
}

impl Default for RolloutParams {
    fn default() -> Self {
        Self {
            max_duration_s: 100.0,
            divergence_bound: 1e6,
        }
    }
}

impl RolloutParams {
    /// Refuses a non-positive or huge cap.
    pub fn validate(&self) -> Result<(), PolicyError> {
        crate::system::cargo::check_positive("max_duration_s", self.max_duration_s, 1e5)?;
        crate::system::cargo::check_positive("divergence_bound", self.divergence_bound, 1e300)
    }
}

/// One row of a trajectory: the state at `t_s` and the input applied from
/// it (`None` on the last row).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrajectoryRow {
    /// Time since the start.
    pub t_s: f64,
    /// The state.
    pub x: Vec<f64>,
    /// The input applied from this state.
    pub u: Option<Vec<f64>>,
}

/// Why a rollout stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RolloutEnd {
    /// The state entered the goal set.
    Goal,
    /// The duration cap was reached first.
    TimeCap,
    /// The state became non-finite or left the divergence bound.
    Diverged,
}

/// A planned trajectory.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    /// The rows, one per step, the first at the start state.
    pub rows: Vec<TrajectoryRow>,
    /// Why it stopped (`None` while a rollout is still running).
    pub end: Option<RolloutEnd>,
    /// Samples of the generative model the decisions took.
    pub samples: u64,
}

impl Trajectory {
    /// Whether the goal set was reached.
    pub fn completed(&self) -> bool {
        self.end == Some(RolloutEnd::Goal)
    }

    /// Whether the rollout diverged.
    pub fn diverged(&self) -> bool {
        self.end == Some(RolloutEnd::Diverged)
    }

    /// The time of the last row.
    pub fn duration_s(&self) -> f64 {
        self.rows.last().map_or(0.0, |r| r.t_s)
    }
}

/// A closed-loop rollout of `policy` on `Q = theta^T F(D(x, u))`.
pub struct Rollout<T: Task> {
    task: T,
    /// The policy, fixed to the task's input box once for every decision.
    plan: DecisionPlan,
    theta: Vec<f64>,
    params: RolloutParams,
    rng: StdRng,
    trajectory: Trajectory,
    steps: u64,
    max_steps: u64,
    noise: NoiseModel,
    noise_rng: StdRng,
    plant: Option<Box<dyn Plant>>,
}

impl<T: Task> Rollout<T> {
    /// A rollout from `start`; `seed` feeds the policies that randomise (HOO).
    pub fn new(
        task: T,
        policy: Policy,
        theta: Vec<f64>,
        start: Vec<f64>,
        params: RolloutParams,
        seed: u64,
    ) -> Result<Self, PolicyError> {
        validate_task(&task, &policy)?;
        params.validate()?;
        if theta.len() != task.basis().dim() {
            return Err(PolicyError(format!(
                "theta has {} components, the basis {}",
                theta.len(),
                task.basis().dim()
            )));
        }
        if theta.iter().any(|t| !t.is_finite()) {
            return Err(PolicyError("theta has a non-finite component".into()));
        }
        if start.len() != task.system().state_dim() || start.iter().any(|v| !v.is_finite()) {
            return Err(PolicyError(format!(
                "the start must be {} finite numbers",
                task.system().state_dim()
            )));
        }
        let dt = task.system().dt_s();
        let max_steps = (params.max_duration_s / dt).round() as u64;
        if max_steps > MAX_STEPS {
            return Err(PolicyError(format!(
                "max_duration_s / dt_s = {max_steps} steps exceeds the limit {MAX_STEPS}"
            )));
        }
        let plan = policy.plan(task.system().input_bounds());
        let mut rollout = Self {
            task,
            plan,
            theta,
            params,
            rng: StdRng::seed_from_u64(seed),
            trajectory: Trajectory {
                rows: vec![TrajectoryRow {
                    t_s: 0.0,
                    x: start,
                    u: None,
                }],
                end: None,
                samples: 0,
            },
            steps: 0,
            max_steps,
            noise: NoiseModel::none(),
            noise_rng: StdRng::seed_from_u64(seed),
            plant: None,
        };
        rollout.check_end();
        Ok(rollout)
    }

    fn check_end(&mut self) {
        let x = &self
            .trajectory
            .rows
            .last()
            .expect("a trajectory has a start row")
            .x;
        self.trajectory.end = if x
            .iter()
            .any(|v| !v.is_finite() || v.abs() > self.params.divergence_bound)
        {
            Some(RolloutEnd::Diverged)
        } else if self.task.in_goal(x) {
            Some(RolloutEnd::Goal)
        } else if self.steps >= self.max_steps {
            Some(RolloutEnd::TimeCap)
        } else {
            None
        };
    }

    /// Whether the rollout has stopped.
    pub fn is_finished(&self) -> bool {
        self.trajectory.end.is_some()
    }

    /// The trajectory so far.
    pub fn trajectory(&self) -> &Trajectory {
        &self.trajectory
    }

    /// Runs from here on under `noise`, its draws from `seed`'s stream.
    pub fn set_noise(&mut self, noise: NoiseModel, seed: u64) -> Result<(), PolicyError> {
        noise.validate(self.task.system().state_dim())?;
        self.noise = noise;
        self.noise_rng = StdRng::seed_from_u64(seed ^ 0x4e4f_4953_4520_5257);
        Ok(())
    }

    /// Advances the true state with `plant` from here on (`None`: the model).
    pub fn set_plant(&mut self, plant: Option<Box<dyn Plant>>) {
        self.plant = plant;
    }

    /// Continues from the first `rows` of `previous` (an earlier trajectory
    /// of this task) instead of the start: a UI that changes the noise or
    /// the plant mid-flight keeps what was flown so far and replans from
    /// there. The plant's hidden state (an actuator lag's) restarts at 0.
    pub fn resume_from(&mut self, previous: &Trajectory, rows: usize) -> Result<(), PolicyError> {
        let d = self.task.system().state_dim();
        let rows = rows.clamp(1, previous.rows.len().max(1));
        let kept = previous.rows.get(..rows).unwrap_or_default();
        if kept.is_empty() || kept.iter().any(|r| r.x.len() != d) {
            return Err(PolicyError(format!(
                "a trajectory to resume from needs rows of {d} states"
            )));
        }
        self.trajectory.rows = kept.to_vec();
        if let Some(last) = self.trajectory.rows.last_mut() {
            last.u = None;
        }
        self.trajectory.samples = previous.samples;
        self.steps = (rows - 1) as u64;
        self.check_end();
        Ok(())
    }

    /// [`Self::set_noise`] and [`Self::set_plant`] on a new rollout.
    pub fn with_disturbances(
        mut self,
        noise: NoiseModel,
        plant: Option<Box<dyn Plant>>,
        seed: u64,
    ) -> Result<Self, PolicyError> {
        self.set_noise(noise, seed)?;
        self.set_plant(plant);
        Ok(self)
    }

    /// One decision and one transition; returns the new row, or `None` once
    /// the rollout has stopped.
    pub fn step(&mut self) -> Option<&TrajectoryRow> {
        if self.is_finished() {
            return None;
        }
        let system = self.task.system();
        let rows = &mut self.trajectory.rows;
        let last = rows.last_mut().expect("a trajectory has a start row");
        // What the policy decides from (the planner stores a row per step anyway).
        let mut observed = last.x.clone();
        self.noise
            .perturb_observation(&mut self.noise_rng, &mut observed);
        let process = (!self.noise.process_is_zero()).then_some((&self.noise, &mut self.noise_rng));
        let mut u = vec![0.0; system.input_bounds().dim()];
        let decision = Decider::new(&self.task, &self.plan, &self.theta).decide_into(
            &system.prepare(&observed),
            process,
            &mut self.rng,
            &mut u,
        );
        let mut x_next = vec![0.0; last.x.len()];
        match &mut self.plant {
            Some(plant) => plant.advance(&last.x, &u, &mut x_next, &mut self.noise_rng),
            None => system.step(&last.x, &u, &mut x_next),
        }
        self.noise.perturb_process(&mut self.noise_rng, &mut x_next);
        self.trajectory.samples += decision.samples;
        last.u = Some(u);
        self.steps += 1;
        let t_s = self.steps as f64 * system.dt_s();
        rows.push(TrajectoryRow {
            t_s,
            x: x_next,
            u: None,
        });
        self.check_end();
        self.trajectory.rows.last()
    }

    /// Plans to the end and returns the trajectory.
    pub fn run(mut self) -> Trajectory {
        while self.step().is_some() {}
        self.into_trajectory()
    }

    /// The trajectory so far, giving up the rollout.
    pub fn into_trajectory(self) -> Trajectory {
        self.trajectory
    }
}

//! The Cargo delivery panel's work: learn theta (Algorithm 1) where needed,
//! then plan one closed-loop trajectory per policy from the same start
//! (Sec. 4.2, Table 3, Fig. 6), all a bounded amount per frame.
//!
//! Everything here calls the core: [`Learner::step`] (one iteration),
//! [`Rollout::step`] (one 50 Hz decision) and [`CargoMetrics::of`] (Table
//! 3's metrics). Only the per-frame scheduling and the clock are the UI's.

use super::learned_theta::LearnedTheta;
use super::run_curves::RunCurves;
use super::timed_learner::TimedLearner;
use crate::experiment::cargo::CargoExperimentParams;
use crate::learn::{LearnStatus, Learner};
use crate::policy::{Policy, PolicyKind};
use crate::system::cargo::{CargoParams, CargoSystem, STATE_DIM};
use crate::system::cargo_plant::{CargoDisturbance, CargoPlant};
use crate::system::noise::NoiseModel;
use crate::system::plant::Plant;
use crate::system::ControlAffine;
use crate::task::cargo::{CargoMetrics, CargoTask};
use crate::task::rollout::{Rollout, Trajectory};
use crate::task::Task;
use serde::{Deserialize, Serialize};
use std::cell::{RefCell, RefMut};
use web_time::{Duration, Instant};

/// Beyond the paper: the noise and plant the panel's plans fly under, set
/// live while the animation plays ([`CargoRuns::set_disturbance`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LiveDisturbance {
    /// Process-noise sd per state component and 50 Hz step (SI units, rad).
    pub process_noise: f64,
    /// Gust sd on the vehicle and the load, m/s^2.
    pub gust_m_s2: f64,
    /// Whether the plant has a first-order actuator lag.
    pub lag_on: bool,
    /// The lag's time constant, s.
    pub lag_s: f64,
    /// The plant's cable length, m (the model learns with 0.62 m).
    pub cable_length_m: f64,
    /// The plant's input bound, m/s^2 (the model's box is 3 m/s^2).
    pub input_bound_m_s2: f64,
    /// Samples per axis `k` of the axial policies' regression under noise.
    pub axis_samples: usize,
}

impl Default for LiveDisturbance {
    fn default() -> Self {
        let model = CargoParams::default();
        Self {
            process_noise: 0.0,
            gust_m_s2: 0.0,
            lag_on: false,
            lag_s: 0.05,
            cable_length_m: model.cable_length_m,
            input_bound_m_s2: model.input_bound_m_s2,
            axis_samples: 7,
        }
    }
}

impl LiveDisturbance {
    /// The core's noise model and plant for a model of constants `model`;
    /// refuses bad values with the core's reason.
    pub fn resolve(
        &self,
        model: &CargoParams,
    ) -> Result<(NoiseModel, Option<CargoDisturbance>), String> {
        let noise = NoiseModel::uniform(STATE_DIM, self.process_noise, 0.0);
        noise.validate(STATE_DIM).map_err(|e| e.0)?;
        let differs = |a: f64, b: f64| (a != b).then_some(a);
        let disturbance = CargoDisturbance {
            cable_length_m: differs(self.cable_length_m, model.cable_length_m),
            input_bound_m_s2: differs(self.input_bound_m_s2, model.input_bound_m_s2),
            actuator_lag_s: self.lag_on.then_some(self.lag_s),
            vehicle_gust_m_s2: self.gust_m_s2,
            load_gust_m_s2: self.gust_m_s2,
            ..CargoDisturbance::default()
        };
        disturbance.validate().map_err(|e| e.0)?;
        let probe = crate::policy::PolicyParams {
            axis_samples: self.axis_samples,
            ..Default::default()
        };
        probe.validate(PolicyKind::ConvexSum, 3).map_err(|e| e.0)?;
        Ok((noise, (!disturbance.is_none()).then_some(disturbance)))
    }

    /// Whether anything differs from the paper's noiseless model.
    pub fn is_none(&self) -> bool {
        self.resolve(&CargoParams::default())
            .is_ok_and(|(noise, plant)| noise.is_zero() && plant.is_none())
    }
}

/// Rollout steps between two looks at the clock: an axial decision takes
/// `3 d_u + 1` samples, a baseline's thousands.
fn steps_per_check(kind: PolicyKind) -> usize {
    if kind.is_axial() {
        10
    } else {
        1
    }
}

/// Where a plan's theta comes from, for its label.
#[derive(Clone, Debug, PartialEq)]
pub enum ThetaOrigin {
    /// Learned in this panel with this policy and seed.
    LearnedHere { policy: PolicyKind, seed: u64 },
    /// Handed over by the Learner panel.
    LearnerPanel(Box<LearnedTheta>),
}

impl ThetaOrigin {
    /// A short description for tables and legends.
    pub fn describe(&self) -> String {
        match self {
            Self::LearnedHere { policy, seed } => {
                format!("learned here with {}, seed {seed}", policy.label())
            }
            Self::LearnerPanel(l) => l.describe(),
        }
    }
}

/// One learning run of the panel's own.
struct LearnJob {
    policy: PolicyKind,
    seed: u64,
    timed: TimedLearner<CargoTask>,
}

/// Where one policy's plan stands.
pub enum PlanState {
    /// Waiting for its theta to be learned.
    Waiting,
    /// Being planned, a few steps per frame.
    Planning(Box<Rollout<CargoTask>>),
    /// Planned to the goal, the cap or divergence.
    Done {
        /// The trajectory.
        trajectory: Trajectory,
        /// Table 3's metrics of it.
        metrics: CargoMetrics,
    },
    /// Not planned, and why.
    Refused(String),
}

/// One policy's plan from the shared start.
pub struct PlanRun {
    /// The planning policy.
    pub kind: PolicyKind,
    /// The theta planned with (set once known).
    pub theta: Option<Vec<f64>>,
    /// Where theta came from.
    pub origin: Option<ThetaOrigin>,
    /// Whether theta is viable (every component < 0, not diverged);
    /// `None` until known.
    pub viable: Option<bool>,
    /// The plan's state.
    pub state: PlanState,
    /// Compute time spent planning (Table 3's "Comp. time"), in s,
    /// measured around the `Rollout::step` calls across frames.
    pub plan_s: f64,
    /// Which learning job's theta it waits for (`None`: theta given).
    learn_index: Option<usize>,
    /// What is drawn of its rows, derived once per row.
    curves: RefCell<RunCurves>,
}

impl PlanRun {
    /// The trajectory so far (while planning) or in full.
    pub fn trajectory(&self) -> Option<&Trajectory> {
        match &self.state {
            PlanState::Planning(r) => Some(r.trajectory()),
            PlanState::Done { trajectory, .. } => Some(trajectory),
            _ => None,
        }
    }

    /// The trail and Fig. 6 series of the trajectory so far, brought up to
    /// its rows; `None` without a trajectory.
    pub fn curves(&self, system: &CargoSystem) -> Option<RefMut<'_, RunCurves>> {
        let trajectory = self.trajectory()?;
        let mut curves = self.curves.borrow_mut();
        curves.update(system, &trajectory.rows);
        Some(curves)
    }
}

/// Where the panel's plans take their theta from.
#[derive(Clone, Debug, PartialEq)]
pub enum ThetaPlan {
    /// Each axial policy learns its own theta (as in Table 3); Discrete,
    /// HOOT and HOO plan with the Convex Sum theta (one of their learning
    /// iterations takes too long for a frame).
    LearnEach { seed: u64 },
    /// Every policy plans with the Learner panel's theta, on its task.
    Given(Box<LearnedTheta>),
}

/// All the work for one set of settings.
pub struct CargoRuns {
    /// The task the plans run on.
    pub task: CargoTask,
    /// The start state (at rest, load hanging).
    pub start: Vec<f64>,
    learn_jobs: Vec<LearnJob>,
    /// One per shown policy, in the order asked.
    pub runs: Vec<PlanRun>,
    params: CargoExperimentParams,
    disturbance: LiveDisturbance,
}

/// The policy whose theta a non-axial policy borrows when learning here.
pub const BORROWED_FROM: PolicyKind = PolicyKind::ConvexSum;

impl CargoRuns {
    /// Sets up the work; refuses invalid settings with the core's reason.
    /// Learning runs of `previous` with the same policy and seed are kept
    /// (theta does not depend on the start), so a new start only replans.
    pub fn new(
        kinds: &[PolicyKind],
        start_m: [f64; 3],
        theta: &ThetaPlan,
        previous: Option<CargoRuns>,
    ) -> Result<Self, String> {
        let mut kept: Vec<LearnJob> = previous.map(|p| p.learn_jobs).unwrap_or_default();
        if kinds.is_empty() {
            return Err("choose at least one policy".into());
        }
        let mut params = CargoExperimentParams {
            start: crate::experiment::cargo::StartRule::Fixed(start_m),
            ..CargoExperimentParams::default()
        };
        if let ThetaPlan::Given(learned) = theta {
            params.task = learned.task.clone();
        }
        params.validate().map_err(|e| e.0)?;
        let task = params.task().map_err(|e| e.0)?;
        let start = params.start_state(0);
        let mut learn_jobs: Vec<LearnJob> = Vec::new();
        let mut runs = Vec::new();
        for &kind in kinds {
            let run = match theta {
                ThetaPlan::Given(learned) => PlanRun {
                    kind,
                    theta: Some(learned.theta.clone()),
                    origin: Some(ThetaOrigin::LearnerPanel(learned.clone())),
                    viable: Some(learned.viable),
                    state: if matches!(learned.status, LearnStatus::Diverged(_)) {
                        PlanState::Refused("the Learner panel's run diverged: not planned".into())
                    } else {
                        PlanState::Waiting
                    },
                    plan_s: 0.0,
                    learn_index: None,
                    curves: RefCell::default(),
                },
                ThetaPlan::LearnEach { seed } => {
                    let learn_with = if kind.is_axial() { kind } else { BORROWED_FROM };
                    let index = match learn_jobs.iter().position(|j| j.policy == learn_with) {
                        Some(i) => i,
                        None if kept
                            .iter()
                            .any(|j| j.policy == learn_with && j.seed == *seed) =>
                        {
                            let i = kept
                                .iter()
                                .position(|j| j.policy == learn_with && j.seed == *seed)
                                .expect("checked above");
                            learn_jobs.push(kept.swap_remove(i));
                            learn_jobs.len() - 1
                        }
                        None => {
                            let learner = Learner::new(
                                task.clone(),
                                params.policy(learn_with),
                                params.learn.clone(),
                                *seed,
                            )
                            .map_err(|e| e.0)?;
                            learn_jobs.push(LearnJob {
                                policy: learn_with,
                                seed: *seed,
                                timed: TimedLearner::new(learner),
                            });
                            learn_jobs.len() - 1
                        }
                    };
                    PlanRun {
                        kind,
                        theta: None,
                        origin: None,
                        viable: None,
                        state: PlanState::Waiting,
                        plan_s: 0.0,
                        learn_index: Some(index),
                        curves: RefCell::default(),
                    }
                }
            };
            runs.push(run);
        }
        Ok(Self {
            task,
            start,
            learn_jobs,
            runs,
            params,
            disturbance: LiveDisturbance::default(),
        })
    }

    /// A rollout of `run` under the current disturbance, from the start or,
    /// when `resume` is given, from its first rows.
    fn rollout(
        &self,
        kind: PolicyKind,
        theta: Vec<f64>,
        resume: Option<(&Trajectory, usize)>,
    ) -> Result<Rollout<CargoTask>, String> {
        let (noise, plant) = self.disturbance.resolve(self.task.system().params())?;
        let mut policy: Policy = self.params.policy(kind);
        if !noise.is_zero() {
            let k = self.disturbance.axis_samples;
            policy.params.axis_samples = k;
            policy.params.axis_sample_weights = noise.axis_sample_weights(k);
        }
        let plant: Option<Box<dyn Plant>> = match plant {
            Some(d) => Some(Box::new(
                CargoPlant::new(self.task.system().params(), &d).map_err(|e| e.0)?,
            )),
            None => None,
        };
        let mut rollout = Rollout::new(
            self.task.clone(),
            policy,
            theta,
            self.start.clone(),
            self.params.rollout.clone(),
            0,
        )
        .and_then(|r| r.with_disturbances(noise, plant, 0))
        .map_err(|e| e.0)?;
        if let Some((trajectory, rows)) = resume {
            rollout.resume_from(trajectory, rows).map_err(|e| e.0)?;
        }
        Ok(rollout)
    }

    /// Flies every plan under `disturbance` from the playback time `t_s` on:
    /// what was flown before `t_s` is kept, the rest is replanned (within the
    /// frame budget, by [`Self::work`]). Refuses bad values and changes nothing then.
    pub fn set_disturbance(
        &mut self,
        disturbance: &LiveDisturbance,
        t_s: f64,
    ) -> Result<(), String> {
        disturbance.resolve(self.task.system().params())?;
        if *disturbance == self.disturbance {
            return Ok(());
        }
        self.disturbance = disturbance.clone();
        let dt = self.task.system().dt_s();
        let rows = if t_s.is_finite() && t_s > 0.0 {
            (t_s / dt).floor() as usize + 1
        } else {
            1
        };
        for i in 0..self.runs.len() {
            let run = &self.runs[i];
            let (Some(theta), Some(trajectory)) = (run.theta.clone(), run.trajectory()) else {
                continue;
            };
            let state = match self.rollout(run.kind, theta, Some((trajectory, rows))) {
                Ok(rollout) => PlanState::Planning(Box::new(rollout)),
                Err(reason) => PlanState::Refused(reason),
            };
            self.runs[i].state = state;
            self.runs[i].curves.get_mut().clear();
        }
        Ok(())
    }

    /// Whether every plan is done or refused.
    pub fn is_finished(&self) -> bool {
        self.runs
            .iter()
            .all(|r| matches!(r.state, PlanState::Done { .. } | PlanState::Refused(_)))
    }

    /// A line on what is being done, or `None` when finished.
    pub fn progress(&self) -> Option<String> {
        if let Some(job) = self
            .learn_jobs
            .iter()
            .find(|j| !j.timed.learner.is_finished())
        {
            return Some(format!(
                "Learning θ with {} (seed {}): iteration {} / {}",
                job.policy.label(),
                job.seed,
                job.timed.learner.iteration(),
                job.timed.learner.params().max_iterations
            ));
        }
        let planning: Vec<String> = self
            .runs
            .iter()
            .filter_map(|r| match &r.state {
                PlanState::Planning(rollout) => Some(format!(
                    "{} {:.1} s",
                    r.kind.label(),
                    rollout.trajectory().duration_s()
                )),
                _ => None,
            })
            .collect();
        if !planning.is_empty() {
            Some(format!("Planning with {}", planning.join(", ")))
        } else {
            (!self.is_finished()).then(|| "Planning: starting".to_owned())
        }
    }

    /// Learning time of the theta a run used, in s.
    pub fn learn_s(&self, run: &PlanRun) -> Option<f64> {
        run.learn_index.map(|i| self.learn_jobs[i].timed.compute_s)
    }

    /// Does work until `budget` is spent or all is done; at least one
    /// part of a learner iteration or a few rollout steps run per call.
    /// An axial run is planned as soon as its theta is learned (its plan
    /// takes milliseconds), so it plays while the next theta is learned; a
    /// baseline's plan (thousands of samples per decision) waits until
    /// learning is done.
    pub fn work(&mut self, budget: Duration) {
        let start = Instant::now();
        while !self.is_finished() && start.elapsed() < budget {
            let learning = self
                .learn_jobs
                .iter()
                .any(|j| !j.timed.learner.is_finished());
            if self.advance_plans(start, budget, learning) {
                continue;
            }
            let Some(job) = self
                .learn_jobs
                .iter_mut()
                .find(|j| !j.timed.learner.is_finished())
            else {
                break;
            };
            job.timed
                .work(budget.saturating_sub(start.elapsed()), usize::MAX);
        }
    }

    /// Starts the waiting plans whose theta is known (learned, or given)
    /// and steps the first unfinished one, an axial one first; with
    /// `axial_only`, a baseline's plan waits. Returns whether it planned.
    fn advance_plans(&mut self, start: Instant, budget: Duration, axial_only: bool) -> bool {
        let mut starting = Vec::new();
        for (index, run) in self.runs.iter_mut().enumerate() {
            if !matches!(run.state, PlanState::Waiting) || (axial_only && !run.kind.is_axial()) {
                continue;
            }
            if let Some(i) = run.learn_index {
                let job = &self.learn_jobs[i];
                if !job.timed.learner.is_finished() {
                    continue;
                }
                run.theta = Some(job.timed.learner.theta().to_vec());
                run.viable = Some(job.timed.learner.viable());
                run.origin = Some(ThetaOrigin::LearnedHere {
                    policy: job.policy,
                    seed: job.seed,
                });
                if let LearnStatus::Diverged(reason) = job.timed.learner.status() {
                    run.state =
                        PlanState::Refused(format!("learning diverged ({reason}): not planned"));
                    continue;
                }
            }
            let theta = run.theta.clone().unwrap_or_default();
            starting.push((index, theta));
        }
        for (index, theta) in starting {
            let kind = self.runs[index].kind;
            self.runs[index].state = match self.rollout(kind, theta, None) {
                Ok(rollout) => PlanState::Planning(Box::new(rollout)),
                Err(reason) => PlanState::Refused(reason),
            };
        }
        // The cheap axial plans first, so that they show while a baseline's
        // (thousands of samples per decision) is still being planned.
        let planning = |r: &PlanRun| matches!(r.state, PlanState::Planning(_));
        let axial = self
            .runs
            .iter()
            .position(|r| planning(r) && r.kind.is_axial());
        let next = if axial_only {
            axial
        } else {
            axial.or_else(|| self.runs.iter().position(planning))
        };
        let Some(run) = next.map(|i| &mut self.runs[i]) else {
            return false;
        };
        let PlanState::Planning(rollout) = &mut run.state else {
            return false;
        };
        let per_check = steps_per_check(run.kind);
        while !rollout.is_finished() && start.elapsed() < budget {
            let t0 = Instant::now();
            for _ in 0..per_check {
                if rollout.step().is_none() {
                    break;
                }
            }
            run.plan_s += t0.elapsed().as_secs_f64();
        }
        if rollout.is_finished() {
            if let PlanState::Planning(rollout) =
                std::mem::replace(&mut run.state, PlanState::Waiting)
            {
                let trajectory = rollout.into_trajectory();
                let metrics = CargoMetrics::of(&trajectory);
                run.state = PlanState::Done {
                    trajectory,
                    metrics,
                };
            }
        }
        true
    }
}

//! The rendezvous experiment of Sec. 4.3 (Figs. 8-9): learn theta, plan
//! from SPEC's starts with each policy, report whether and where the agents
//! met and how long planning took.
//!
//! The axial policies learn their own theta. Discrete and HOOT plan with
//! the Convex Sum theta (learning with them costs `13^d_u` or `3 * 11^d_u`
//! samples per state and iteration, beyond reach at `d_u = 5`), and only
//! while one decision takes at most [`RendezvousExperimentParams::max_grid_samples`]
//! samples; otherwise they are reported as skipped with the reason.
//!
//! The core takes no clock: functions that report a time take a `now`
//! closure (seconds, from any origin).

use super::stepped::{LearnThenPlan, PlanRule};
use crate::learn::{LearnOutcome, LearnParams, Learner};
use crate::policy::{Policy, PolicyError, PolicyKind, PolicyParams};
use crate::task::rendezvous::{RendezvousMetrics, RendezvousTask, RendezvousTaskParams};
use crate::task::rollout::{Rollout, RolloutParams, Trajectory};
use serde::{Deserialize, Serialize};

/// Everything a rendezvous experiment needs; serde, with our defaults.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RendezvousExperimentParams {
    /// The task (N, M, model, reward, done rule, sampling box, starts).
    pub task: RendezvousTaskParams,
    /// Algorithm 1's settings.
    pub learn: LearnParams,
    /// The planner's settings (SPEC: 100 s cap).
    pub rollout: RolloutParams,
    /// The policies' settings.
    pub policy: PolicyParams,
    /// Discrete and HOOT run only while one decision takes at most this
    /// many samples (`13^d_u <= 10^6` keeps Discrete to `d_u <= 5`).
    pub max_grid_samples: u64,
}

impl Default for RendezvousExperimentParams {
    fn default() -> Self {
        Self {
            task: RendezvousTaskParams::default(),
            learn: LearnParams::default(),
            rollout: RolloutParams::default(),
            policy: PolicyParams::default(),
            max_grid_samples: 1_000_000,
        }
    }
}

impl RendezvousExperimentParams {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), PolicyError> {
        self.task.validate()?;
        self.learn.validate(5)?;
        self.rollout.validate()?;
        let steps = self.rollout.max_duration_s / self.task.model.vehicle.dt_s;
        if steps > crate::task::rollout::MAX_STEPS as f64 {
            return Err(PolicyError(format!(
                "max_duration_s / dt_s = {steps:.0} steps exceeds the limit {}",
                crate::task::rollout::MAX_STEPS
            )));
        }
        Ok(())
    }

    /// The task these parameters define.
    pub fn task(&self) -> Result<RendezvousTask, PolicyError> {
        self.validate()?;
        RendezvousTask::new(self.task.clone())
    }

    /// A policy of `kind` with these settings.
    pub fn policy(&self, kind: PolicyKind) -> Policy {
        Policy {
            kind,
            params: self.policy.clone(),
        }
    }

    /// Algorithm 1 with `kind` from `seed`, not yet run.
    pub fn learner(
        &self,
        kind: PolicyKind,
        seed: u64,
    ) -> Result<Learner<RendezvousTask>, PolicyError> {
        Learner::new(self.task()?, self.policy(kind), self.learn.clone(), seed)
    }

    /// `d_u = 3 N + 2 M`.
    pub fn input_dim(&self) -> usize {
        self.task.model.input_dim()
    }

    /// Why `kind` is not run at this size, if it is not.
    pub fn skip_reason(&self, kind: PolicyKind) -> Option<String> {
        if kind.is_axial() {
            return None;
        }
        let d_u = self.input_dim();
        match self.policy.samples_per_decision(kind, d_u) {
            Some(n) if n <= self.max_grid_samples => None,
            Some(n) => Some(format!(
                "{} takes {n} samples per decision at d_u = {d_u}, over the limit {}",
                kind.label(),
                self.max_grid_samples
            )),
            None => Some(format!(
                "{} at d_u = {d_u}: the sample count overflows",
                kind.label()
            )),
        }
    }
}

/// Which policy's theta `kind` plans with: its own for the axial policies,
/// Convex Sum's for the baselines (see the module documentation).
pub fn theta_source(kind: PolicyKind) -> PolicyKind {
    if kind.is_axial() {
        kind
    } else {
        PolicyKind::ConvexSum
    }
}

/// A learning run with its time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LearnedTheta {
    /// The policy that learned.
    pub policy: PolicyKind,
    /// The outcome (theta, viability, curve).
    pub outcome: LearnOutcome,
    /// The time learning took, in s.
    pub learning_time_s: f64,
}

/// Learns theta with `kind` from `seed` (Algorithm 1 to a stop rule).
pub fn learn(
    params: &RendezvousExperimentParams,
    kind: PolicyKind,
    seed: u64,
    now: &dyn Fn() -> f64,
) -> Result<LearnedTheta, PolicyError> {
    let t0 = now();
    let outcome = params.learner(kind, seed)?.run();
    Ok(LearnedTheta {
        policy: kind,
        outcome,
        learning_time_s: now() - t0,
    })
}

/// Plans one trajectory with `kind` and `theta` from the experiment's start.
pub fn plan(
    params: &RendezvousExperimentParams,
    kind: PolicyKind,
    theta: &[f64],
    seed: u64,
) -> Result<Trajectory, PolicyError> {
    let task = params.task()?;
    let start = task.start_state();
    let rollout = Rollout::new(
        task,
        params.policy(kind),
        theta.to_vec(),
        start,
        params.rollout.clone(),
        seed,
    )?;
    Ok(rollout.run())
}

/// One policy's row of the rendezvous experiment.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MethodRecord {
    /// The policy that planned.
    pub policy: PolicyKind,
    /// The policy whose theta it planned with.
    pub theta_from: PolicyKind,
    /// That theta.
    pub theta: Vec<f64>,
    /// Whether that theta is viable.
    pub viable: bool,
    /// Why the policy was not run (`None` when it was).
    pub skipped: Option<String>,
    /// The planned trajectory's metrics (`None` when skipped or not viable).
    pub metrics: Option<RendezvousMetrics>,
    /// The time planning took, in s.
    pub comp_time_s: Option<f64>,
    /// Mean planning time per decision, in s.
    pub decision_time_s: Option<f64>,
    /// Where the meeting point lies on the segment from the vehicles' start
    /// (0) to the robots' start (1), in the horizontal plane.
    pub toward_robots: Option<f64>,
}

/// The fraction along the horizontal segment from `from` to `to` of the
/// projection of `point` (0 at `from`, 1 at `to`).
pub fn fraction_along(from: [f64; 3], to: [f64; 3], point: [f64; 3]) -> f64 {
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    let len2 = dx * dx + dy * dy;
    if len2 == 0.0 {
        return f64::NAN;
    }
    ((point[0] - from[0]) * dx + (point[1] - from[1]) * dy) / len2
}

/// Plans with `kind` and the theta of `learned` (which must come from
/// [`theta_source`]`(kind)`), unless the policy is skipped at this size or
/// the theta is not viable.
pub fn method(
    params: &RendezvousExperimentParams,
    kind: PolicyKind,
    learned: &LearnedTheta,
    seed: u64,
    now: &dyn Fn() -> f64,
) -> Result<MethodRecord, PolicyError> {
    let mut record = MethodRecord::unplanned(params, kind, learned);
    if record.skipped.is_some() {
        return Ok(record);
    }
    let t0 = now();
    let trajectory = plan(params, kind, &record.theta, seed)?;
    let comp = now() - t0;
    record.add_plan(params, &trajectory, comp)?;
    Ok(record)
}

impl MethodRecord {
    /// `kind`'s record before planning with the theta of `learned`:
    /// `skipped` says why it will not be planned, if it will not (too
    /// large for a grid policy, or a theta that is not viable).
    pub fn unplanned(
        params: &RendezvousExperimentParams,
        kind: PolicyKind,
        learned: &LearnedTheta,
    ) -> Self {
        let viable = learned.outcome.viable;
        let skipped = params.skip_reason(kind).or_else(|| {
            (!viable).then(|| {
                format!(
                    "the {} theta is not viable: not planned with",
                    learned.policy.label()
                )
            })
        });
        Self {
            policy: kind,
            theta_from: learned.policy,
            theta: learned.outcome.theta.clone(),
            viable,
            skipped,
            metrics: None,
            comp_time_s: None,
            decision_time_s: None,
            toward_robots: None,
        }
    }

    /// Adds the planned `trajectory`, which took `comp_s` to plan.
    ///
    /// # Errors
    /// When the parameters are refused.
    pub fn add_plan(
        &mut self,
        params: &RendezvousExperimentParams,
        trajectory: &Trajectory,
        comp_s: f64,
    ) -> Result<(), PolicyError> {
        let task = params.task()?;
        let metrics = RendezvousMetrics::of(&task, trajectory);
        let starts = &params.task.starts;
        self.toward_robots = Some(fraction_along(
            starts.vehicle_m,
            starts.robot_m,
            metrics.meeting_point_m,
        ));
        self.decision_time_s = Some(comp_s / metrics.steps.max(1) as f64);
        self.comp_time_s = Some(comp_s);
        self.metrics = Some(metrics);
        Ok(())
    }
}

/// An axial policy's learning run and plan from the experiment's start, to
/// be stepped ([`LearnThenPlan::step`]) and then read with
/// [`method_of_run`]: [`learn`] and [`method`] in small parts, for the lab.
///
/// # Errors
/// For Discrete and HOOT (they plan with Convex Sum's theta), or when the
/// parameters are refused.
pub fn method_run(
    params: &RendezvousExperimentParams,
    kind: PolicyKind,
    seed: u64,
) -> Result<LearnThenPlan<RendezvousTask>, PolicyError> {
    if theta_source(kind) != kind {
        return Err(PolicyError(format!(
            "{} plans with the {} theta: learn that first",
            kind.label(),
            theta_source(kind).label()
        )));
    }
    let start = params.task()?.start_state();
    Ok(LearnThenPlan::new(
        params.learner(kind, seed)?,
        PlanRule::IfViable { or_finite: false },
        start,
        params.rollout.clone(),
        seed,
    ))
}

/// The record of a finished [`method_run`] of `kind`.
///
/// # Errors
/// When the parameters are refused.
pub fn method_of_run(
    params: &RendezvousExperimentParams,
    kind: PolicyKind,
    run: LearnThenPlan<RendezvousTask>,
) -> Result<MethodRecord, PolicyError> {
    let (learning_time_s, planning_time_s) = (run.learning_time_s, run.planning_time_s);
    let (outcome, trajectory) = run.finish();
    let learned = LearnedTheta {
        policy: kind,
        outcome,
        learning_time_s,
    };
    let mut record = MethodRecord::unplanned(params, kind, &learned);
    if let (None, Some(trajectory)) = (&record.skipped, trajectory) {
        record.add_plan(params, &trajectory, planning_time_s)?;
    }
    Ok(record)
}

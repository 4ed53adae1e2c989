//! One learning run of Algorithm 1 followed by one planned trajectory,
//! advanced in small steps: the unit of work of a Table 3 trial, a Fig. 5
//! run, a Table 4 flight's plan and a rendezvous method. The command line
//! runs it to the end; the lab steps it a little per frame. Splitting the
//! work changes nothing ([`Learner::advance`] gives the same theta however
//! an iteration is split, and a trajectory is one decision per step).
//!
//! The core takes no clock: [`LearnThenPlan::step`] takes a `now` closure
//! (seconds, from any origin) and adds the time of each step to its phase.

use crate::learn::{LearnOutcome, LearnStatus, Learner};
use crate::policy::PolicyError;
use crate::system::ControlAffine;
use crate::task::rollout::{Rollout, RolloutParams, Trajectory};
use crate::task::Task;

/// When a learned theta is planned with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlanRule {
    /// Learning only (Fig. 5).
    Never,
    /// When theta is viable, or also when it is not but finite
    /// (`plan_non_viable`, labelled so by the caller) (Table 3).
    IfViable {
        /// Plan a finite theta that is not viable.
        or_finite: bool,
    },
    /// Whatever theta is learned, unless learning diverged (Table 4).
    UnlessDiverged,
}

impl PlanRule {
    /// Whether `outcome`'s theta is planned with.
    pub fn plans(self, outcome: &LearnOutcome) -> bool {
        match self {
            Self::Never => false,
            Self::IfViable { or_finite } => {
                outcome.viable || (or_finite && outcome.theta.iter().all(|t| t.is_finite()))
            }
            Self::UnlessDiverged => !matches!(outcome.status, LearnStatus::Diverged(_)),
        }
    }
}

/// Where a [`LearnThenPlan`] stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Algorithm 1 is running.
    Learning,
    /// The trajectory is being planned.
    Planning,
    /// Nothing is left to do.
    Done,
}

/// A learning run, then (by its [`PlanRule`]) a trajectory from `start`.
pub struct LearnThenPlan<T: Task> {
    learner: Learner<T>,
    rule: PlanRule,
    start: Vec<f64>,
    rollout_params: RolloutParams,
    seed: u64,
    outcome: Option<LearnOutcome>,
    rollout: Option<Rollout<T>>,
    trajectory: Option<Trajectory>,
    phase: Phase,
    /// Time spent learning, in s (as `now` told).
    pub learning_time_s: f64,
    /// Time spent planning, in s (as `now` told).
    pub planning_time_s: f64,
}

impl<T: Task> LearnThenPlan<T> {
    /// Learns with `learner`, then plans from `start` with the learner's
    /// task and policy under `rule`; `seed` feeds the planner.
    pub fn new(
        learner: Learner<T>,
        rule: PlanRule,
        start: Vec<f64>,
        rollout_params: RolloutParams,
        seed: u64,
    ) -> Self {
        Self {
            learner,
            rule,
            start,
            rollout_params,
            seed,
            outcome: None,
            rollout: None,
            trajectory: None,
            phase: Phase::Learning,
            learning_time_s: 0.0,
            planning_time_s: 0.0,
        }
    }

    /// Where it stands.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The learner (its iteration, theta and curve so far).
    pub fn learner(&self) -> &Learner<T> {
        &self.learner
    }

    /// The share of the work done, in `[0, 1]`: learning counts for the
    /// iterations up to the cap, planning for the rest of the last 10 %.
    pub fn progress(&self) -> f64 {
        let cap = self.learner.params().max_iterations.max(1) as f64;
        let learning = (self.learner.iteration() as f64 + self.learner.iteration_progress()) / cap;
        match self.phase {
            Phase::Learning => 0.9 * learning.min(1.0),
            Phase::Planning => {
                let steps = self
                    .rollout
                    .as_ref()
                    .map_or(0, |r| r.trajectory().rows.len());
                let cap_steps = self.rollout_params.max_duration_s
                    / self.learner.task().system().dt_s().max(f64::MIN_POSITIVE);
                0.9 + 0.1 * (steps as f64 / cap_steps.max(1.0)).min(1.0)
            }
            Phase::Done => 1.0,
        }
    }

    /// One step: up to `max_decisions` learning decisions (see
    /// [`Learner::advance`]) or one planning decision.
    ///
    /// # Errors
    /// The planner's reason when it refuses the learned theta or the start.
    pub fn step(
        &mut self,
        max_decisions: usize,
        now: &dyn Fn() -> f64,
    ) -> Result<Phase, PolicyError> {
        let t0 = now();
        match self.phase {
            Phase::Learning => {
                self.learner.advance(max_decisions);
                if self.learner.is_finished() {
                    let outcome = self.learner.outcome();
                    if self.rule.plans(&outcome) {
                        self.rollout = Some(Rollout::new(
                            self.learner.task().clone(),
                            self.learner.policy().clone(),
                            outcome.theta.clone(),
                            self.start.clone(),
                            self.rollout_params.clone(),
                            self.seed,
                        )?);
                        self.phase = Phase::Planning;
                    } else {
                        self.phase = Phase::Done;
                    }
                    self.outcome = Some(outcome);
                }
                self.learning_time_s += now() - t0;
            }
            Phase::Planning => {
                let rollout = self.rollout.as_mut().expect("a rollout while planning");
                rollout.step();
                if rollout.is_finished() {
                    self.trajectory = self.rollout.take().map(Rollout::into_trajectory);
                    self.phase = Phase::Done;
                }
                self.planning_time_s += now() - t0;
            }
            Phase::Done => {}
        }
        Ok(self.phase)
    }

    /// Runs to the end.
    ///
    /// # Errors
    /// As [`Self::step`].
    pub fn run(&mut self, now: &dyn Fn() -> f64) -> Result<(), PolicyError> {
        while self.step(usize::MAX, now)? != Phase::Done {}
        Ok(())
    }

    /// The learning outcome (the outcome so far if not yet done) and the
    /// trajectory, when one was planned.
    pub fn finish(self) -> (LearnOutcome, Option<Trajectory>) {
        let outcome = self.outcome.unwrap_or_else(|| self.learner.outcome());
        (outcome, self.trajectory)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::cargo::{self, CargoExperimentParams, TrialRun};
    use crate::policy::PolicyKind;

    #[test]
    fn a_trial_stepped_in_small_parts_is_the_trial_run_at_once() {
        let mut params = CargoExperimentParams::default();
        params.learn.n_s = 60;
        params.learn.max_iterations = 25;
        params.plan_non_viable = true;
        let kind = PolicyKind::ConvexSum;
        let whole = cargo::trial(&params, kind, 3, &|| 0.0).unwrap();
        let mut run = TrialRun::new(&params, kind, 3, cargo::table3_rule(&params)).unwrap();
        let mut steps = 0;
        let mut last = 0.0;
        while run.step(7, &|| 0.0).unwrap() != Phase::Done {
            let progress = run.stepper().progress();
            assert!(
                progress >= last && progress <= 1.0,
                "{progress} after {last}"
            );
            last = progress;
            steps += 1;
        }
        let (parts, trajectory) = run.finish();
        // 25 iterations of 60 states in parts of 7, then one step per decision.
        assert!(steps > 25 * 9, "{steps} steps");
        assert_eq!(parts.learning, whole.learning);
        assert_eq!(parts.metrics, whole.metrics);
        assert!(parts.metrics.is_some());
        assert_eq!(
            trajectory.map(|t| t.rows.len()),
            parts.metrics.map(|m| m.steps + 1)
        );
    }

    #[test]
    fn learning_only_plans_nothing() {
        let mut params = CargoExperimentParams::default();
        params.learn.n_s = 40;
        params.learn.max_iterations = 5;
        let mut run = TrialRun::new(&params, PolicyKind::Manhattan, 1, PlanRule::Never).unwrap();
        run.run(&|| 0.0).unwrap();
        assert_eq!(run.stepper().phase(), Phase::Done);
        assert_eq!(run.stepper().progress(), 1.0);
        let (record, trajectory) = run.finish();
        assert_eq!(record.learning.iterations, 5);
        assert!(record.metrics.is_none() && trajectory.is_none());
    }
}

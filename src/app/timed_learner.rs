//! A [`Learner`] worked within a per-frame time budget, with its compute
//! time. An iteration of Algorithm 1 with Discrete or HOOT takes thousands
//! of model samples per state, far more than one frame, so the work is done
//! in parts of about [`SAMPLES_PER_CALL`] samples ([`Learner::advance`]) and
//! an iteration may span many frames.

use crate::learn::{LearnStep, Learner};
use crate::policy::Policy;
use crate::system::ControlAffine;
use crate::task::Task;
use web_time::{Duration, Instant};

/// Model samples per [`Learner::advance`] call: small enough that the
/// budget is checked about every 0.1 ms natively.
pub const SAMPLES_PER_CALL: u64 = 4096;

/// Decisions of `policy` at input dimension `d_u` that take about
/// [`SAMPLES_PER_CALL`] model samples (1 to 1024).
pub fn decisions_per_call(policy: &Policy, d_u: usize) -> usize {
    let samples = policy
        .params
        .samples_per_decision(policy.kind, d_u)
        .unwrap_or(u64::MAX)
        .max(1);
    (SAMPLES_PER_CALL / samples).clamp(1, 1024) as usize
}

/// A learner with the time spent in it.
pub struct TimedLearner<T: Task> {
    /// The learner.
    pub learner: Learner<T>,
    /// Decisions per [`Learner::advance`] call.
    decisions_per_call: usize,
    /// Time spent on the iteration under way, in s.
    iteration_s: f64,
    /// All compute time, in s.
    pub compute_s: f64,
    /// The slowest completed iteration, in s.
    pub slowest_iteration_s: f64,
}

impl<T: Task> TimedLearner<T> {
    /// Times `learner` from now on.
    pub fn new(learner: Learner<T>) -> Self {
        let d_u = learner.task().system().input_bounds().dim();
        let decisions_per_call = decisions_per_call(learner.policy(), d_u);
        Self {
            learner,
            decisions_per_call,
            iteration_s: 0.0,
            compute_s: 0.0,
            slowest_iteration_s: 0.0,
        }
    }

    /// Works until `budget` is spent (at least one part) or `max_iterations`
    /// iterations are completed; returns the completed iterations.
    pub fn work(&mut self, budget: Duration, max_iterations: usize) -> Vec<LearnStep> {
        let start = Instant::now();
        let mut steps = Vec::new();
        while !self.learner.is_finished() && steps.len() < max_iterations {
            let t0 = Instant::now();
            let step = self.learner.advance(self.decisions_per_call);
            let took = t0.elapsed().as_secs_f64();
            self.compute_s += took;
            self.iteration_s += took;
            if let Some(step) = step {
                self.slowest_iteration_s = self.slowest_iteration_s.max(self.iteration_s);
                self.iteration_s = 0.0;
                steps.push(step);
            }
            if start.elapsed() >= budget {
                break;
            }
        }
        steps
    }

    /// Mean compute time per completed iteration, in s.
    pub fn mean_iteration_s(&self) -> f64 {
        let done = self.learner.iteration();
        if done == 0 {
            0.0
        } else {
            (self.compute_s - self.iteration_s) / done as f64
        }
    }
}

//! Learners that draw their state sets (Algorithm 1, line 5) once for all.
//!
//! A learner draws each iteration's states from its seed's generator, and
//! no policy but HOO draws from that generator while deciding
//! ([`PolicyKind::draws_random_numbers`]). So learners of one task with one
//! seed and the same settings draw the same state sets, whatever their
//! policies. A [`LearnerGroup`] runs such learners in lockstep and draws
//! each set once for all of them: every theta is bit for bit the theta of
//! its learner run alone (a test), for one draw where there were as many as
//! learners. Table 3 and Fig. 5 learn this way, one group per trial.
//!
//! [`PolicyKind::draws_random_numbers`]: crate::policy::PolicyKind::draws_random_numbers

use super::{draw_states, LearnParams, LearnStatus, Learner};
use crate::policy::{Policy, PolicyError};
use crate::task::Task;
use std::sync::Arc;

/// Learners of one task, one seed and one set of settings, one per policy.
pub struct LearnerGroup<T: Task> {
    members: Vec<Learner<T>>,
    /// Whether the members share their state sets: when no policy draws
    /// random numbers. Otherwise each learns alone, one after another.
    shares_states: bool,
}

impl<T: Task> LearnerGroup<T> {
    /// One learner at theta = 0 per policy, each as [`Learner::new`] would
    /// make it from `seed`.
    ///
    /// # Errors
    /// The first policy or setting a learner refuses.
    pub fn new(
        task: T,
        policies: Vec<Policy>,
        params: LearnParams,
        seed: u64,
    ) -> Result<Self, PolicyError> {
        let shares_states = policies.iter().all(|p| !p.kind.draws_random_numbers());
        let mut members: Vec<Learner<T>> = Vec::with_capacity(policies.len());
        for policy in policies {
            let member = match members.first() {
                Some(first) if shares_states => first.with_policy(policy, seed)?,
                _ => Learner::new(task.clone(), policy, params.clone(), seed)?,
            };
            members.push(member);
        }
        Ok(Self {
            members,
            shares_states,
        })
    }

    /// Whether the members share their state sets.
    pub fn shares_states(&self) -> bool {
        self.shares_states
    }

    /// Runs every member to its stop rule. Returns the finished learners in
    /// the policies' order, each with its learning time in s as `now` told
    /// (seconds from any origin): its own decisions and fits, and every
    /// shared draw it learned on.
    pub fn run(mut self, now: &dyn Fn() -> f64) -> Vec<(Learner<T>, f64)> {
        let mut times_s = vec![0.0; self.members.len()];
        if !self.shares_states {
            for (member, time_s) in self.members.iter_mut().zip(&mut times_s) {
                let t0 = now();
                while member.step().is_some() {}
                *time_s = now() - t0;
            }
            return self.members.into_iter().zip(times_s).collect();
        }
        loop {
            let t0 = now();
            self.draw_shared_states();
            let draw_s = now() - t0;
            let mut running = false;
            for (member, time_s) in self.members.iter_mut().zip(&mut times_s) {
                if member.is_finished() {
                    continue;
                }
                running = true;
                let t1 = now();
                member.step();
                *time_s += draw_s + (now() - t1);
            }
            if !running {
                return self.members.into_iter().zip(times_s).collect();
            }
        }
    }

    /// Line 5 for every member that starts an iteration on a fresh state
    /// set: one draw, from the first member's generator, which is where
    /// every member's would be (the members are in lockstep and none draws
    /// from it otherwise).
    fn draw_shared_states(&mut self) {
        if !self.members.iter().any(Learner::needs_fresh_states) {
            return;
        }
        let first = &mut self.members[0];
        let drawn = draw_states(&first.task, &first.params, &mut first.rng).map(Arc::new);
        for member in self.members.iter_mut().filter(|m| m.needs_fresh_states()) {
            match &drawn {
                Ok(states) => {
                    member.states = Arc::clone(states);
                    member.partial = Some(member.fresh_iteration());
                }
                Err(e) => member.status = LearnStatus::Diverged(e.0.clone()),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::cargo::CargoExperimentParams;
    use crate::policy::PolicyKind;

    fn group_against_alone(kinds: &[PolicyKind], resample: bool, seed: u64) -> bool {
        let mut params = CargoExperimentParams::default();
        params.learn.n_s = 40;
        params.learn.max_iterations = 12;
        params.learn.resample_states = resample;
        let task = params.task().unwrap();
        let policies: Vec<Policy> = kinds.iter().map(|&k| params.policy(k)).collect();
        let group = LearnerGroup::new(task, policies, params.learn.clone(), seed).unwrap();
        let shares = group.shares_states();
        let tick = std::cell::Cell::new(0.0);
        let now = || {
            tick.set(tick.get() + 1.0);
            tick.get()
        };
        for ((learner, time_s), &kind) in group.run(&now).into_iter().zip(kinds) {
            let alone = params.learner(kind, seed).unwrap().run();
            assert_eq!(learner.outcome(), alone, "{kind:?}, seed {seed}");
            assert!(time_s > 0.0, "{kind:?}: {time_s}");
        }
        shares
    }

    #[test]
    fn members_learn_bit_for_bit_as_alone() {
        for seed in [0, 7, 31] {
            assert!(group_against_alone(&PolicyKind::PAPER, true, seed));
            assert!(group_against_alone(&PolicyKind::AXIAL, false, seed));
        }
    }

    #[test]
    fn a_policy_that_draws_random_numbers_learns_alone() {
        let kinds = [PolicyKind::ConvexSum, PolicyKind::Hoo];
        assert!(!group_against_alone(&kinds, true, 3));
    }
}

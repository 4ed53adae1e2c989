//! CAFVI, Algorithm 1 (Sec. 3.3), as a steppable learner.
//!
//! theta starts at 0. Each iteration, for each of `n_s` sampled states
//! `x_s`: the policy chooses `u` from samples of `Q(x_s, u) = theta^T
//! F(D(x_s, u))` (lines 6-8), one transition `x_s' = D(x_s, u)` (line 9) and
//! the new estimate `v_s = rho(x_s) + gamma theta^T F(x_s')` (line 10); then
//! least squares `theta <- argmin sum_s (v_s - theta^T F(x_s))^2` (line 12).
//! It stops when `||theta_l - theta_{l-1}|| < eps ||theta_l||` or after
//! `max_iterations` (line 3), and flags divergence (a non-finite or runaway
//! theta) instead of returning it silently.
//!
//! [`Learner::step`] does one iteration (for a UI's frame budget);
//! [`Learner::run`] loops it.
//!
//! Beyond the paper, [`Learner::with_noise`] learns on the stochastic model
//! `D(x, u) + w` ([`crate::system::noise`]): the policy's samples of Q and
//! the transition of line 9 each draw process noise. Zero noise learns
//! bit for bit as without it.

use crate::policy::{DecisionPlan, Policy, PolicyError};
use crate::system::noise::NoiseModel;
use crate::system::ControlAffine;
use crate::task::{validate_task, Decider, Task};
use crate::value::is_viable;
use nalgebra::{DMatrix, DVector};
use rand::rngs::StdRng;
use rand::SeedableRng;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

mod group;
pub use group::LearnerGroup;

/// How line 12 fits theta.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum FitRule {
    /// The paper's ordinary least squares.
    #[default]
    LeastSquares,
    /// Beyond the paper (SPEC section 3): least squares subject to
    /// `theta_i <= -margin`, so every theta is viable by construction.
    SignConstrained {
        /// The margin below zero.
        margin: f64,
    },
}

/// Algorithm 1's settings. Defaults: SPEC section 2, except that the state
/// set is drawn afresh every iteration (the paper's line 5 read literally)
/// with a 300-iteration cap, which our search found far more reliable than
/// one fixed set (REPRODUCTION.md, "Cargo delivery: parameters").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LearnParams {
    /// The discount `gamma`, `0 <= gamma < 1` (eq. 3).
    pub gamma: f64,
    /// States per iteration, `n_s`.
    pub n_s: usize,
    /// The iteration cap.
    pub max_iterations: usize,
    /// The relative stop rule `eps` on `||theta_l - theta_{l-1}||`.
    pub eps_relative: f64,
    /// Draw a fresh state set every iteration (the paper's line 5 read
    /// literally); `false` draws one set and keeps it (SPEC's proposal).
    pub resample_states: bool,
    /// Beyond the paper: the share of states drawn from the sampling box
    /// shrunk by `near_goal_scale` about the goal.
    pub near_goal_fraction: f64,
    /// The shrink factor of the near-goal box.
    pub near_goal_scale: f64,
    /// The fit of line 12.
    pub fit: FitRule,
    /// Divergence: `||theta||` beyond this multiple of `||theta_1||`.
    pub divergence_ratio: f64,
}

impl Default for LearnParams {
    fn default() -> Self {
        Self {
            gamma: 0.95,
            n_s: 1000,
            max_iterations: 300,
            eps_relative: 1e-6,
            resample_states: true,
            near_goal_fraction: 0.0,
            near_goal_scale: 0.05,
            fit: FitRule::LeastSquares,
            divergence_ratio: 1e6,
        }
    }
}

/// The most states per iteration accepted.
pub const MAX_STATES: usize = 10_000_000;

impl LearnParams {
    /// Refuses NaN, gamma outside [0, 1), n_s = 0 and huge values.
    pub fn validate(&self, basis_dim: usize) -> Result<(), PolicyError> {
        if !self.gamma.is_finite() || !(0.0..1.0).contains(&self.gamma) {
            return Err(PolicyError(format!(
                "gamma must be in [0, 1), got {}",
                self.gamma
            )));
        }
        if self.n_s == 0 || self.n_s > MAX_STATES {
            return Err(PolicyError(format!(
                "n_s must be in [1, {MAX_STATES}], got {}",
                self.n_s
            )));
        }
        if self.n_s < basis_dim {
            return Err(PolicyError(format!(
                "n_s = {} is fewer than the {basis_dim} theta components: the fit is underdetermined",
                self.n_s
            )));
        }
        if self.max_iterations == 0 || self.max_iterations > 1_000_000 {
            return Err(PolicyError(format!(
                "max_iterations must be in [1, 1000000], got {}",
                self.max_iterations
            )));
        }
        if !self.eps_relative.is_finite() || self.eps_relative < 0.0 || self.eps_relative >= 1.0 {
            return Err(PolicyError(format!(
                "eps_relative must be in [0, 1), got {}",
                self.eps_relative
            )));
        }
        if !self.near_goal_fraction.is_finite() || !(0.0..=1.0).contains(&self.near_goal_fraction) {
            return Err(PolicyError("near_goal_fraction must be in [0, 1]".into()));
        }
        if !(self.near_goal_scale > 0.0 && self.near_goal_scale <= 1.0) {
            return Err(PolicyError("near_goal_scale must be in (0, 1]".into()));
        }
        if let FitRule::SignConstrained { margin } = self.fit {
            if !margin.is_finite() || !(0.0..=1e6).contains(&margin) {
                return Err(PolicyError(
                    "the sign-constrained fit's margin must be in [0, 1e6]".into(),
                ));
            }
            if basis_dim > 16 {
                return Err(PolicyError(
                    "the sign-constrained fit supports at most 16 features".into(),
                ));
            }
        }
        if !self.divergence_ratio.is_finite() || self.divergence_ratio <= 1.0 {
            return Err(PolicyError(
                "divergence_ratio must be finite and > 1".into(),
            ));
        }
        Ok(())
    }
}

/// Where the learner stands.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", tag = "status", content = "reason")]
pub enum LearnStatus {
    /// More iterations to go.
    Running,
    /// `||theta_l - theta_{l-1}|| < eps ||theta_l||`.
    Converged,
    /// The iteration cap was reached first.
    MaxIterations,
    /// theta became non-finite or grew without bound; it must not be planned with.
    Diverged(String),
}

/// What one iteration produced.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LearnStep {
    /// The iteration just done (1-based).
    pub iteration: usize,
    /// The new theta.
    pub theta: Vec<f64>,
    /// The learning-curve point: the mean new estimate `v_s` over the states.
    pub mean_value: f64,
    /// The fit residual: the RMS of `v_s - theta^T F(x_s)`.
    pub residual: f64,
    /// `||theta_l - theta_{l-1}|| / ||theta_l||`.
    pub relative_change: f64,
    /// The status after this iteration.
    pub status: LearnStatus,
}

/// The outcome of a learning run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LearnOutcome {
    /// The last theta.
    pub theta: Vec<f64>,
    /// Every theta component negative and the run did not diverge (Theorem 3.2).
    pub viable: bool,
    /// Iterations done.
    pub iterations: usize,
    /// How it stopped.
    pub status: LearnStatus,
    /// The learning curve (mean `v_s` per iteration).
    pub curve: Vec<f64>,
    /// The fit residual per iteration.
    pub residuals: Vec<f64>,
    /// Samples of the generative model taken: the decisions' (line 9's
    /// transition is a decision's last sample, Q at its choice), and on the
    /// noisy model one more per transition.
    pub samples: u64,
}

/// A fixed or per-iteration state set with what a fit needs of it.
struct StateSet<P> {
    /// The states, prepared by the model.
    prepared: Vec<P>,
    /// `rho(x_s)`.
    rewards: Vec<f64>,
    /// `F(x_s)`, one row per state.
    features: DMatrix<f64>,
    /// `F^T F`.
    gram: DMatrix<f64>,
}

/// CAFVI, Algorithm 1, one iteration per [`Learner::step`].
pub struct Learner<T: Task> {
    task: T,
    /// The policy, fixed to the task's input box once for every decision.
    plan: DecisionPlan,
    params: LearnParams,
    rng: StdRng,
    /// The current state set, shared with the other members of a [`LearnerGroup`].
    states: Arc<StateSet<<T::System as ControlAffine>::Prepared>>,
    theta: Vec<f64>,
    first_norm: f64,
    iteration: usize,
    status: LearnStatus,
    curve: Vec<f64>,
    residuals: Vec<f64>,
    theta_history: Vec<Vec<f64>>,
    samples: u64,
    /// The iteration under way, when [`Learner::advance`] has done part of it.
    partial: Option<PartialIteration>,
    noise: NoiseModel,
    noise_rng: StdRng,
}

/// Lines 6-10 done for the first `done` states of the current state set.
struct PartialIteration {
    /// `v_s` for the states done so far (the rest are 0).
    targets: DVector<f64>,
    /// How many states are done.
    done: usize,
}

impl<T: Task> Learner<T> {
    /// A learner at theta = 0 (line 1), its state set drawn from `seed`.
    pub fn new(
        task: T,
        policy: Policy,
        params: LearnParams,
        seed: u64,
    ) -> Result<Self, PolicyError> {
        validate_task(&task, &policy)?;
        params.validate(task.basis().dim())?;
        let mut rng = StdRng::seed_from_u64(seed);
        let states = Arc::new(draw_states(&task, &params, &mut rng)?);
        Ok(Self::at_zero(task, policy, params, rng, states, seed))
    }

    /// A learner at theta = 0 with this one's task, settings and state set
    /// but another policy: a member of a [`LearnerGroup`]. Its own generator
    /// is not drawn from (the group draws every state set from its first
    /// member's), so it is made only before the first iteration.
    fn with_policy(&self, policy: Policy, seed: u64) -> Result<Self, PolicyError> {
        debug_assert_eq!(self.iteration, 0, "members join before the first iteration");
        validate_task(&self.task, &policy)?;
        let rng = StdRng::seed_from_u64(seed);
        let states = Arc::clone(&self.states);
        Ok(Self::at_zero(
            self.task.clone(),
            policy,
            self.params.clone(),
            rng,
            states,
            seed,
        ))
    }

    /// Line 1: theta = 0, with the first state set drawn.
    fn at_zero(
        task: T,
        policy: Policy,
        params: LearnParams,
        rng: StdRng,
        states: Arc<StateSet<<T::System as ControlAffine>::Prepared>>,
        seed: u64,
    ) -> Self {
        let d_g = task.basis().dim();
        let plan = policy.plan(task.system().input_bounds());
        Self {
            task,
            plan,
            params,
            rng,
            states,
            theta: vec![0.0; d_g],
            first_norm: 0.0,
            iteration: 0,
            status: LearnStatus::Running,
            curve: Vec::new(),
            residuals: Vec::new(),
            theta_history: vec![vec![0.0; d_g]],
            samples: 0,
            partial: None,
            noise: NoiseModel::none(),
            noise_rng: StdRng::seed_from_u64(seed),
        }
    }

    /// Learns with noisy transitions: `noise`'s process noise on every
    /// sample of the model, its draws from `seed`'s stream (observation
    /// noise is the planner's, not used here).
    pub fn with_noise(mut self, noise: NoiseModel, seed: u64) -> Result<Self, PolicyError> {
        noise.validate(self.task.system().state_dim())?;
        self.noise = noise;
        self.noise_rng = StdRng::seed_from_u64(seed ^ 0x4e4f_4953_4520_4c52);
        Ok(self)
    }

    /// The noise learned under.
    pub fn noise(&self) -> &NoiseModel {
        &self.noise
    }

    /// The current theta.
    pub fn theta(&self) -> &[f64] {
        &self.theta
    }

    /// Iterations done.
    pub fn iteration(&self) -> usize {
        self.iteration
    }

    /// The status.
    pub fn status(&self) -> &LearnStatus {
        &self.status
    }

    /// Whether the learner has stopped.
    pub fn is_finished(&self) -> bool {
        self.status != LearnStatus::Running
    }

    /// The learning curve so far.
    pub fn curve(&self) -> &[f64] {
        &self.curve
    }

    /// theta after every iteration, starting with theta_0 = 0.
    pub fn theta_history(&self) -> &[Vec<f64>] {
        &self.theta_history
    }

    /// The task.
    pub fn task(&self) -> &T {
        &self.task
    }

    /// The policy.
    pub fn policy(&self) -> &Policy {
        self.plan.policy()
    }

    /// The settings.
    pub fn params(&self) -> &LearnParams {
        &self.params
    }

    /// Whether the current theta is viable (and not diverged).
    pub fn viable(&self) -> bool {
        !matches!(self.status, LearnStatus::Diverged(_)) && is_viable(&self.theta)
    }

    /// One iteration of Algorithm 1 (lines 4-13); `None` once stopped.
    pub fn step(&mut self) -> Option<LearnStep> {
        self.advance(usize::MAX)
    }

    /// Part of an iteration, for a UI's frame budget: at most
    /// `max_decisions` (at least one) of the `n_s` states get their decision, transition and
    /// new estimate (lines 6-10). When the last state is done the iteration
    /// is completed (lines 11-13) and returned; otherwise `None`. The same
    /// seed gives the same theta however the iterations are split.
    pub fn advance(&mut self, max_decisions: usize) -> Option<LearnStep> {
        if self.is_finished() {
            return None;
        }
        let mut partial = match self.partial.take() {
            Some(partial) => partial,
            None => {
                if self.needs_fresh_states() {
                    match draw_states(&self.task, &self.params, &mut self.rng) {
                        Ok(states) => self.states = Arc::new(states),
                        Err(e) => {
                            self.status = LearnStatus::Diverged(e.0);
                            return None;
                        }
                    }
                }
                self.fresh_iteration()
            }
        };
        let system = self.task.system();
        let gamma = self.params.gamma;
        let n_s = self.states.prepared.len();
        let end = partial.done.saturating_add(max_decisions.max(1)).min(n_s);
        let mut x_next = vec![0.0; system.state_dim()];
        let mut decider = Decider::new(&self.task, &self.plan, &self.theta);
        let mut u = vec![0.0; system.input_bounds().dim()];
        let noisy = !self.noise.process_is_zero();
        for s in partial.done..end {
            let prepared = &self.states.prepared[s];
            let process = noisy.then_some((&self.noise, &mut self.noise_rng));
            let decision = decider.decide_into(prepared, process, &mut self.rng, &mut u);
            self.samples += decision.samples;
            // Line 9's transition x_s' = D(x_s, u): on the noiseless model the
            // policy has sampled it already, `q = Q(x_s, u) = theta^T F(x_s')`.
            let v_next = if noisy {
                system.step_prepared(prepared, &u, &mut x_next);
                self.noise.perturb_process(&mut self.noise_rng, &mut x_next);
                self.samples += 1;
                decider.value().value(&x_next)
            } else {
                decision.q
            };
            partial.targets[s] = self.states.rewards[s] + gamma * v_next;
        }
        partial.done = end;
        if end < n_s {
            self.partial = Some(partial);
            return None;
        }
        Some(self.complete_iteration(partial.targets))
    }

    /// Whether the next iteration starts by drawing a new state set (line 5).
    fn needs_fresh_states(&self) -> bool {
        !self.is_finished()
            && self.partial.is_none()
            && self.params.resample_states
            && self.iteration > 0
    }

    /// An iteration on the current state set with no state done yet.
    fn fresh_iteration(&self) -> PartialIteration {
        PartialIteration {
            targets: DVector::zeros(self.states.prepared.len()),
            done: 0,
        }
    }

    /// The share of the current iteration's states done, in `[0, 1)`.
    pub fn iteration_progress(&self) -> f64 {
        self.partial.as_ref().map_or(0.0, |p| {
            p.done as f64 / self.states.prepared.len().max(1) as f64
        })
    }

    /// Lines 11-13: the fit of theta to the new estimates, the stop rules and
    /// the divergence checks.
    fn complete_iteration(&mut self, targets: DVector<f64>) -> LearnStep {
        let n_s = targets.len();
        let rhs = self.states.features.transpose() * &targets;
        let theta_new = fit(&self.states.gram, &rhs, self.params.fit);
        let fitted = &self.states.features * &theta_new;
        let residual = ((&targets - fitted).norm_squared() / n_s as f64).sqrt();
        let mean_value = targets.mean();
        let theta_new: Vec<f64> = theta_new.iter().copied().collect();
        let change: f64 = theta_new
            .iter()
            .zip(&self.theta)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt();
        let norm: f64 = theta_new.iter().map(|t| t * t).sum::<f64>().sqrt();
        let relative_change = if norm > 0.0 { change / norm } else { change };
        self.iteration += 1;
        if self.iteration == 1 {
            self.first_norm = norm;
        }
        self.theta = theta_new;
        self.theta_history.push(self.theta.clone());
        self.curve.push(mean_value);
        self.residuals.push(residual);
        self.status = if self.theta.iter().any(|t| !t.is_finite()) || !residual.is_finite() {
            LearnStatus::Diverged(format!(
                "theta became non-finite at iteration {}",
                self.iteration
            ))
        } else if norm > self.params.divergence_ratio * self.first_norm.max(f64::MIN_POSITIVE) {
            LearnStatus::Diverged(format!(
                "runaway growth: |theta| = {norm:.3e} is over {:.0e} times |theta_1| at iteration {}",
                self.params.divergence_ratio, self.iteration
            ))
        } else if self.iteration > 1 && relative_change < self.params.eps_relative {
            LearnStatus::Converged
        } else if self.iteration >= self.params.max_iterations {
            LearnStatus::MaxIterations
        } else {
            LearnStatus::Running
        };
        LearnStep {
            iteration: self.iteration,
            theta: self.theta.clone(),
            mean_value,
            residual,
            relative_change,
            status: self.status.clone(),
        }
    }

    /// The outcome so far.
    pub fn outcome(&self) -> LearnOutcome {
        LearnOutcome {
            theta: self.theta.clone(),
            viable: self.viable(),
            iterations: self.iteration,
            status: self.status.clone(),
            curve: self.curve.clone(),
            residuals: self.residuals.clone(),
            samples: self.samples,
        }
    }

    /// Runs to a stop rule and returns the outcome.
    pub fn run(mut self) -> LearnOutcome {
        while self.step().is_some() {}
        self.outcome()
    }
}

/// Line 5: `n_s` states from the sampling box (a share of them from the
/// near-goal box when asked), prepared, with their rewards and features.
fn draw_states<T: Task>(
    task: &T,
    params: &LearnParams,
    rng: &mut StdRng,
) -> Result<StateSet<<T::System as ControlAffine>::Prepared>, PolicyError> {
    let system = task.system();
    let basis = task.basis();
    let n_s = params.n_s;
    let near = (params.near_goal_fraction * n_s as f64).round() as usize;
    let mut x = vec![0.0; system.state_dim()];
    let mut prepared = Vec::with_capacity(n_s);
    let mut rewards = Vec::with_capacity(n_s);
    let mut features = DMatrix::zeros(n_s, basis.dim());
    let mut row = vec![0.0; basis.dim()];
    for s in 0..n_s {
        let scale = if s >= n_s - near {
            params.near_goal_scale
        } else {
            1.0
        };
        task.sampling_box().sample_into(rng, scale, &mut x);
        prepared.push(system.prepare(&x));
        rewards.push(task.reward(&x));
        basis.eval_into(&x, &mut row);
        for (k, &f) in row.iter().enumerate() {
            features[(s, k)] = f;
        }
    }
    let gram = features.transpose() * &features;
    if gram.clone().cholesky().is_none() {
        return Err(PolicyError(
            "the sampled states' features are linearly dependent (the sampling box is degenerate)"
                .into(),
        ));
    }
    Ok(StateSet {
        prepared,
        rewards,
        features,
        gram,
    })
}

/// Line 12: `argmin_theta ||F theta - v||^2` from the normal equations
/// `G theta = r` (`G = F^T F`, `r = F^T v`), optionally with `theta <= -margin`.
fn fit(gram: &DMatrix<f64>, rhs: &DVector<f64>, rule: FitRule) -> DVector<f64> {
    let solve = |g: &DMatrix<f64>, r: &DVector<f64>| match g.clone().cholesky() {
        Some(c) => c.solve(r),
        None => DVector::from_element(r.len(), f64::NAN),
    };
    match rule {
        FitRule::LeastSquares => solve(gram, rhs),
        FitRule::SignConstrained { margin } => sign_constrained(gram, rhs, margin, solve),
    }
}

/// The least squares solution with every component `<= -margin`: the
/// problem is a convex quadratic with box constraints, so its optimum is
/// the best feasible solution among all choices of which components sit on
/// the bound (exact, `2^d_g` small solves).
fn sign_constrained(
    gram: &DMatrix<f64>,
    rhs: &DVector<f64>,
    margin: f64,
    solve: impl Fn(&DMatrix<f64>, &DVector<f64>) -> DVector<f64>,
) -> DVector<f64> {
    let d = rhs.len();
    let objective = |t: &DVector<f64>| (t.transpose() * gram * t)[(0, 0)] - 2.0 * rhs.dot(t);
    let mut best: Option<(f64, DVector<f64>)> = None;
    for mask in 0u32..(1 << d) {
        let free: Vec<usize> = (0..d).filter(|&i| mask & (1 << i) != 0).collect();
        let mut theta = DVector::from_element(d, -margin);
        if !free.is_empty() {
            let g = DMatrix::from_fn(free.len(), free.len(), |a, b| gram[(free[a], free[b])]);
            let r = DVector::from_fn(free.len(), |a, _| {
                rhs[free[a]]
                    - (0..d)
                        .filter(|j| mask & (1 << j) == 0)
                        .map(|j| gram[(free[a], j)] * -margin)
                        .sum::<f64>()
            });
            let sol = solve(&g, &r);
            if sol.iter().any(|v| !v.is_finite() || *v > -margin) {
                continue;
            }
            for (a, &i) in free.iter().enumerate() {
                theta[i] = sol[a];
            }
        }
        let value = objective(&theta);
        if best.as_ref().is_none_or(|(b, _)| value < *b) {
            best = Some((value, theta));
        }
    }
    best.map(|(_, t)| t)
        .unwrap_or_else(|| DVector::from_element(d, -margin))
}

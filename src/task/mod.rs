//! Tasks: a generative model with its reward `rho`, goal set, quadratic
//! basis and state-sampling box (the MDP of eq. 2), and the planner that
//! rolls a learned controller out.
//!
//! The learner ([`crate::learn`]) and the planner ([`rollout`]) are generic
//! over [`Task`], so a second task (the rendezvous of Sec. 4.3) reuses them
//! unchanged.
//!
//! - [`cargo`]: the swing-free cargo delivery of Sec. 4.2.
//! - [`rendezvous`]: the rendezvous of Sec. 4.3, for `N` vehicles and `M` robots.
//! - [`rollout`]: the closed-loop planner at the model's rate.

pub mod cargo;
pub mod rendezvous;
pub mod rollout;

use crate::policy::{
    grid_one_at_a_time, Decision, DecisionPlan, Policy, PolicyError, QSamples, Sampled,
};
use crate::system::noise::NoiseModel;
use crate::system::ControlAffine;
use crate::value::{BoundValue, QuadraticBasis};
use rand::rngs::StdRng;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// The largest state dimension a task may have.
pub const MAX_STATE_DIM: usize = 1024;

/// A constraint-balancing task on a control-affine system (Sec. 3.1).
pub trait Task: Clone + Send + Sync {
    /// The generative model.
    type System: ControlAffine;

    /// The generative model `D` (eq. 1).
    fn system(&self) -> &Self::System;

    /// The basis `F` (eq. 6) of `V = theta^T F` (eq. 7).
    fn basis(&self) -> &QuadraticBasis;

    /// The observed state reward `rho(x)` (eq. 2).
    fn reward(&self, x: &[f64]) -> f64;

    /// Whether `x` lies in the goal set (the task is complete there).
    fn in_goal(&self, x: &[f64]) -> bool;

    /// The box Algorithm 1 samples states from (line 5).
    fn sampling_box(&self) -> &StateBox;
}

/// An axis-aligned box of states `[lower_k, upper_k]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StateBox {
    /// Lower bounds.
    pub lower: Vec<f64>,
    /// Upper bounds.
    pub upper: Vec<f64>,
}

impl StateBox {
    /// The box `[-half_widths_k, half_widths_k]`.
    pub fn symmetric(half_widths: &[f64]) -> Self {
        Self {
            lower: half_widths.iter().map(|h| -h).collect(),
            upper: half_widths.to_vec(),
        }
    }

    /// Refuses mismatched, non-finite, inverted or huge boxes.
    pub fn validate(&self, state_dim: usize) -> Result<(), PolicyError> {
        if self.lower.len() != state_dim || self.upper.len() != state_dim {
            return Err(PolicyError(format!(
                "sampling box: {} / {} bounds for a {state_dim}-dimensional state",
                self.lower.len(),
                self.upper.len()
            )));
        }
        for (k, (&l, &u)) in self.lower.iter().zip(&self.upper).enumerate() {
            if !l.is_finite() || !u.is_finite() || l.abs() > 1e6 || u.abs() > 1e6 {
                return Err(PolicyError(format!(
                    "sampling box: state {k} has a non-finite or huge bound"
                )));
            }
            if l > u {
                return Err(PolicyError(format!(
                    "sampling box: state {k} is inverted ({l} > {u})"
                )));
            }
        }
        if self.lower.iter().zip(&self.upper).all(|(l, u)| l == u) {
            return Err(PolicyError("sampling box is a single point (empty)".into()));
        }
        Ok(())
    }

    /// Draws a state uniformly in the box scaled by `scale` about the
    /// centre, into `out`.
    pub fn sample_into(&self, rng: &mut StdRng, scale: f64, out: &mut [f64]) {
        for ((o, &l), &u) in out.iter_mut().zip(&self.lower).zip(&self.upper) {
            let centre = 0.5 * (l + u);
            let half = 0.5 * (u - l) * scale;
            *o = centre + half * (2.0 * rng.random::<f64>() - 1.0);
        }
    }
}

/// One decision of `policy` at state `x` with value parameters `theta`:
/// the policy samples `Q(x, u) = theta^T F(D(x, u))` (eq. 4 and 7, Algorithm
/// 1 line 7) and never sees the model itself.
pub fn decide<T: Task>(
    task: &T,
    policy: &Policy,
    theta: &[f64],
    x: &[f64],
    rng: &mut StdRng,
) -> Decision {
    let mut u = vec![0.0; task.system().input_bounds().dim()];
    let Sampled {
        q,
        samples,
        axes_without_maximum,
    } = Decider::new(task, &policy.plan(task.system().input_bounds()), theta)
        .decide_at(x, rng, &mut u);
    Decision {
        u,
        q,
        samples,
        axes_without_maximum,
    }
}

/// What one decision after another at the same theta shares: the policy
/// fixed to the task's input box, V bound to theta (eq. 7) and room for
/// `D(x, u)`. A decision then allocates nothing (axial policies).
pub struct Decider<'a, T: Task> {
    task: &'a T,
    plan: &'a DecisionPlan,
    value: BoundValue<'a>,
    x_next: Vec<f64>,
}

impl<'a, T: Task> Decider<'a, T> {
    /// The decider of `plan` (a policy fixed to the task's input box) on
    /// `task` at `theta`.
    pub fn new(task: &'a T, plan: &'a DecisionPlan, theta: &'a [f64]) -> Self {
        Self {
            task,
            plan,
            value: task.basis().bind(theta),
            x_next: vec![0.0; task.system().state_dim()],
        }
    }

    /// `V = theta^T F` (eq. 7).
    pub fn value(&self) -> &BoundValue<'a> {
        &self.value
    }

    /// One decision from a state the model has already prepared, written to
    /// `u` (length d_u): the policy samples `Q(x, u) = theta^T F(D(x, u))`.
    /// With `noise`, on the stochastic generative model `D(x, u) + w`
    /// (beyond the paper, [`crate::system::noise`]): every sample of Q draws
    /// its own process noise `w` from `noise`'s generator. `None`, or a
    /// noise model whose process noise is zero, samples the model itself.
    pub fn decide_into(
        &mut self,
        prepared: &<T::System as ControlAffine>::Prepared,
        noise: Option<(&NoiseModel, &mut StdRng)>,
        rng: &mut StdRng,
        u: &mut [f64],
    ) -> Sampled {
        let mut q = ModelQ {
            system: self.task.system(),
            prepared,
            value: &self.value,
            x_next: &mut self.x_next,
            noise,
        };
        self.plan.decide_sampling(&mut q, rng, u)
    }

    /// [`Self::decide_into`] at a state the model has not prepared yet,
    /// without noise.
    pub fn decide_at(&mut self, x: &[f64], rng: &mut StdRng, u: &mut [f64]) -> Sampled {
        let prepared = self.task.system().prepare(x);
        self.decide_into(&prepared, None, rng, u)
    }
}

/// `Q(x, u) = theta^T F(D(x, u))` at one prepared state (eq. 4 and 7), as
/// a policy samples it.
struct ModelQ<'d, 'a, S: ControlAffine> {
    system: &'d S,
    prepared: &'d S::Prepared,
    value: &'d BoundValue<'a>,
    x_next: &'d mut [f64],
    noise: Option<(&'d NoiseModel, &'d mut StdRng)>,
}

impl<S: ControlAffine> QSamples for ModelQ<'_, '_, S> {
    fn q(&mut self, u: &[f64]) -> f64 {
        self.system.step_prepared(self.prepared, u, self.x_next);
        if let Some((model, noise_rng)) = self.noise.as_mut() {
            model.perturb_process(noise_rng, self.x_next);
        }
        self.value.value(self.x_next)
    }

    /// The model's own grid path where it has one and V is diagonal; on the
    /// noisy model, or otherwise, input by input.
    fn q_grid(&mut self, axes: &[&[f64]], out: &mut [f64]) {
        let noiseless = self
            .noise
            .as_ref()
            .is_none_or(|(model, _)| model.process_is_zero());
        let answered = noiseless
            && self.value.diagonal_weights().is_some_and(|w| {
                self.system
                    .diagonal_value_on_grid(self.prepared, w, axes, out)
            });
        if !answered {
            grid_one_at_a_time(self, axes, out);
        }
    }
}

/// Checks what the learner and the planner assume of a task and a policy.
pub fn validate_task<T: Task>(task: &T, policy: &Policy) -> Result<(), PolicyError> {
    let system = task.system();
    if system.state_dim() > MAX_STATE_DIM {
        return Err(PolicyError(format!(
            "state dimension {} exceeds {MAX_STATE_DIM}",
            system.state_dim()
        )));
    }
    task.sampling_box().validate(system.state_dim())?;
    policy
        .params
        .validate(policy.kind, system.input_bounds().dim())
}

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

use crate::policy::{Decision, Policy, PolicyError};
use crate::system::noise::NoiseModel;
use crate::system::ControlAffine;
use crate::value::QuadraticBasis;
use rand::rngs::StdRng;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// The largest state dimension the allocation-free inner loop serves from
/// the stack; larger states (the many-vehicle rendezvous) take one heap
/// buffer per decision.
pub const MAX_STACK_STATE_DIM: usize = 64;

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
    decide_prepared(task, policy, theta, &task.system().prepare(x), rng)
}

/// [`decide`] from a state the model has already prepared.
pub fn decide_prepared<T: Task>(
    task: &T,
    policy: &Policy,
    theta: &[f64],
    prepared: &<T::System as ControlAffine>::Prepared,
    rng: &mut StdRng,
) -> Decision {
    decide_stochastic(task, policy, theta, prepared, None, rng)
}

/// [`decide_prepared`] on the stochastic generative model `D(x, u) + w`
/// (beyond the paper, [`crate::system::noise`]): every sample of Q draws its
/// own process noise `w` from `noise`'s generator. `None`, or a noise model
/// whose process noise is zero, samples exactly as [`decide_prepared`].
pub fn decide_stochastic<T: Task>(
    task: &T,
    policy: &Policy,
    theta: &[f64],
    prepared: &<T::System as ControlAffine>::Prepared,
    mut noise: Option<(&NoiseModel, &mut StdRng)>,
    rng: &mut StdRng,
) -> Decision {
    let system = task.system();
    let basis = task.basis();
    let d_x = system.state_dim();
    let mut stack = [0.0; MAX_STACK_STATE_DIM];
    let mut heap = Vec::new();
    let x_next = if d_x <= MAX_STACK_STATE_DIM {
        &mut stack[..d_x]
    } else {
        heap.resize(d_x, 0.0);
        &mut heap[..]
    };
    let value = basis.bind(theta);
    let mut q = |u: &[f64]| {
        system.step_prepared(prepared, u, x_next);
        if let Some((model, noise_rng)) = noise.as_mut() {
            model.perturb_process(noise_rng, x_next);
        }
        value.value(x_next)
    };
    policy.decide(&mut q, system.input_bounds(), rng)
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

//! Control-affine generative models, eq. (1): `x' = f(x) + g(x) u`.
//!
//! The learner (Algorithm 1) and the policies only *sample* a model: they
//! call [`ControlAffine::step`] and never read `f` or `g`. A model may
//! evaluate its state-dependent terms once per state
//! ([`ControlAffine::prepare`]) and then answer many inputs from that state
//! cheaply ([`ControlAffine::step_prepared`]); to the caller the prepared
//! value is opaque, exactly like a simulator's internal cache.
//!
//! - [`cargo`]: the quadrotor with a suspended load (Sec. 4.2, SPEC section 3).
//! - [`noise`]: Gaussian process and observation noise on any system.
//! - [`plant`]: the system a controller flies, when it is not its model.
//! - [`cargo_plant`]: the cargo plant with lag, gusts and other constants.
//! - [`rendezvous`]: `N` such vehicles and `M` ground robots (Sec. 4.3).
//! - [`rendezvous_plant`]: the rendezvous plant, each vehicle disturbed as the cargo plant.

pub mod cargo;
pub mod cargo_plant;
pub mod noise;
pub mod plant;
pub mod rendezvous;
pub mod rendezvous_plant;

use crate::policy::InputBox;

/// A discrete-time control-affine system `D(x, u) = f(x) + g(x) u` (eq. 1)
/// used as a generative model.
pub trait ControlAffine: Clone + Send + Sync {
    /// The state-dependent part of one step, evaluated once per state.
    type Prepared;

    /// The state dimension `d_x`.
    fn state_dim(&self) -> usize;

    /// The input set `U` (eq. 10); `d_u = input_bounds().dim()`.
    fn input_bounds(&self) -> &InputBox;

    /// The time step of one transition, in seconds.
    fn dt_s(&self) -> f64;

    /// Evaluates what one step from `x` needs that does not depend on `u`.
    fn prepare(&self, x: &[f64]) -> Self::Prepared;

    /// `x_next = D(x, u)` from a state prepared by [`Self::prepare`].
    fn step_prepared(&self, prepared: &Self::Prepared, u: &[f64], x_next: &mut [f64]);

    /// `V(x') = sum_k w_k x'_k^2` with `x' = D(x, u)`, the terms summed in
    /// order from `k = 0`, for every input `u` of the grid `axes[0] x
    /// axes[1] x ...` (the last axis varying fastest), written to `out`:
    /// eq. (7)'s value of a diagonal `Lambda` over a grid of inputs from one
    /// prepared state, as Discrete and HOOT ask for it. Returns `false`,
    /// writing nothing, where the model has no such fast path (or `out` is
    /// not the grid's length); where it
    /// returns `true`, each value equals the one from
    /// [`Self::step_prepared`]'s `x'`, bit for bit.
    fn diagonal_value_on_grid(
        &self,
        _prepared: &Self::Prepared,
        _weights: &[f64],
        _axes: &[&[f64]],
        _out: &mut [f64],
    ) -> bool {
        false
    }

    /// `x_next = D(x, u)`, eq. (1).
    fn step(&self, x: &[f64], u: &[f64], x_next: &mut [f64]) {
        let prepared = self.prepare(x);
        self.step_prepared(&prepared, u, x_next);
    }
}

//! Beyond the paper: the plant a learned controller flies, as opposed to
//! the generative model it plans with.
//!
//! The planner ([`crate::task::rollout`]) samples its task's model to decide
//! and, by default, advances the state with that same model. A [`Plant`]
//! replaces the second part: a model of other constants (a longer cable, a
//! smaller input bound), a finer integration with actuator lag, or gusts.
//! Any [`ControlAffine`] model is a plant of itself ([`ModelPlant`]).

use super::ControlAffine;
use rand::rngs::StdRng;

/// The real system: advances the true state by one model step.
pub trait Plant: Send {
    /// `x_next` = the plant's state one step (the model's `dt`) after `x`
    /// under the command `u`; `rng` feeds its random disturbances.
    fn advance(&mut self, x: &[f64], u: &[f64], x_next: &mut [f64], rng: &mut StdRng);
}

/// A generative model used as the plant (for instance one with constants
/// other than those learned with), its input clamped to its own bounds.
#[derive(Clone, Debug)]
pub struct ModelPlant<S: ControlAffine>(pub S);

impl<S: ControlAffine> Plant for ModelPlant<S> {
    fn advance(&mut self, x: &[f64], u: &[f64], x_next: &mut [f64], _rng: &mut StdRng) {
        let bounds = self.0.input_bounds();
        crate::policy::axial::with_scratch(bounds.dim(), |clamped| {
            for (k, c) in clamped.iter_mut().enumerate() {
                *c = u[k].clamp(bounds.lower()[k], bounds.upper()[k]);
            }
            self.0.step(x, clamped, x_next);
        });
    }
}

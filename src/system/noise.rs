//! Beyond the paper: Gaussian process and observation noise on any
//! control-affine system (the stochastic MDP the paper's conclusion points
//! to).
//!
//! Process noise makes the generative model stochastic,
//! `x' = f(x) + g(x) u + w`, `w ~ N(0, diag(process_std^2))`: every sample
//! of `Q(x, u) = theta^T F(D(x, u))` the policy takes and every transition
//! of Algorithm 1 line 9 or of the planner draws a fresh `w`. Observation
//! noise `v ~ N(0, diag(observation_std^2))` perturbs the state the planner
//! decides from; the true state evolves unperturbed by it.
//!
//! A component with standard deviation 0 draws nothing, so a noise model
//! that is zero everywhere consumes no random numbers and leaves every
//! result bit for bit as without it. Perturbing is in place (no allocation).

use crate::policy::PolicyError;
use rand::rngs::StdRng;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// The largest standard deviation accepted (per state component, SI units).
pub const MAX_NOISE_STD: f64 = 1e3;

/// Per state component standard deviations of the process and observation
/// noise; an empty vector means none of that kind.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default)]
pub struct NoiseModel {
    /// `w_k`'s standard deviation per step, one per state component.
    pub process_std: Vec<f64>,
    /// `v_k`'s standard deviation, one per state component.
    pub observation_std: Vec<f64>,
}

impl NoiseModel {
    /// No noise (the deterministic system of eq. 1).
    pub fn none() -> Self {
        Self::default()
    }

    /// The same standard deviations on each of `state_dim` components.
    pub fn uniform(state_dim: usize, process_std: f64, observation_std: f64) -> Self {
        let fill = |s: f64| {
            if s == 0.0 {
                Vec::new()
            } else {
                vec![s; state_dim]
            }
        };
        Self {
            process_std: fill(process_std),
            observation_std: fill(observation_std),
        }
    }

    /// Refuses a length other than 0 or `state_dim`, and negative, NaN,
    /// infinite or huge standard deviations.
    pub fn validate(&self, state_dim: usize) -> Result<(), PolicyError> {
        for (name, std) in [
            ("process noise", &self.process_std),
            ("observation noise", &self.observation_std),
        ] {
            if !std.is_empty() && std.len() != state_dim {
                return Err(PolicyError(format!(
                    "{name}: {} standard deviations for a {state_dim}-dimensional state",
                    std.len()
                )));
            }
            if let Some(s) = std
                .iter()
                .find(|s| !s.is_finite() || !(0.0..=MAX_NOISE_STD).contains(*s))
            {
                return Err(PolicyError(format!(
                    "{name}: a standard deviation must be in [0, {MAX_NOISE_STD}], got {s}"
                )));
            }
        }
        Ok(())
    }

    /// Whether the process noise is zero on every component.
    pub fn process_is_zero(&self) -> bool {
        self.process_std.iter().all(|&s| s == 0.0)
    }

    /// Whether both kinds are zero on every component.
    pub fn is_zero(&self) -> bool {
        self.process_is_zero() && self.observation_std.iter().all(|&s| s == 0.0)
    }

    /// The weights of the weighted least-squares axis maximum
    /// ([`crate::policy::axis::axis_maximum_regression`]) over `k` samples
    /// per axis under this process noise; `None` without process noise (the
    /// policy then takes eq. 12's three exact samples or an unweighted fit).
    ///
    /// Derivation: sample `j` of an axis is `q_j = V(D(x, u_j) + w_j)`,
    /// `V = theta^T F` (eq. 7), `w_j ~ N(0, Sigma)`, `Sigma =
    /// diag(process_std^2)`, drawn afresh per sample. With noise of standard
    /// deviation `sigma_j` on the value samples, the best linear unbiased
    /// fit is the weighted least squares with weights `1 / sigma_j^2`. To
    /// first order (the delta method) `sigma_j^2 = grad V(D(x, u_j))^T Sigma
    /// grad V(D(x, u_j))`. The known part, `Sigma`, is the same for every
    /// sample: the noise is added to the state and does not depend on `u`.
    /// The part that differs between samples, `grad V` at each sample's
    /// noiseless next state, is unknown to a policy that only draws noisy
    /// samples. So the weights the noise levels give are uniform (`1 /
    /// sigma^2` for one common `sigma`, normalised here to 1), and the fit
    /// with them equals the unweighted fit bit for bit. REPRODUCTION.md
    /// measures how far the true per-sample variances are from uniform.
    pub fn axis_sample_weights(&self, k: usize) -> Option<Vec<f64>> {
        (!self.process_is_zero()).then(|| vec![1.0; k])
    }

    /// Adds a process-noise draw to `x` in place.
    #[inline]
    pub fn perturb_process(&self, rng: &mut StdRng, x: &mut [f64]) {
        perturb(&self.process_std, rng, x);
    }

    /// Adds an observation-noise draw to `x` in place.
    #[inline]
    pub fn perturb_observation(&self, rng: &mut StdRng, x: &mut [f64]) {
        perturb(&self.observation_std, rng, x);
    }
}

/// `x_k += std_k n_k`, `n_k ~ N(0, 1)`, skipping components with `std_k = 0`.
#[inline]
fn perturb(std: &[f64], rng: &mut StdRng, x: &mut [f64]) {
    for (v, &s) in x.iter_mut().zip(std) {
        if s != 0.0 {
            *v += s * standard_normal(rng);
        }
    }
}

/// A standard normal draw (Box-Muller).
pub fn standard_normal(rng: &mut StdRng) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn zero_noise_draws_nothing() {
        let noise = NoiseModel {
            process_std: vec![0.0; 3],
            observation_std: Vec::new(),
        };
        let mut rng = StdRng::seed_from_u64(1);
        let mut x = [1.0, 2.0, 3.0];
        noise.perturb_process(&mut rng, &mut x);
        assert_eq!(x, [1.0, 2.0, 3.0]);
        let mut fresh = StdRng::seed_from_u64(1);
        assert_eq!(rng.random::<u64>(), fresh.random::<u64>());
    }

    #[test]
    fn seeded_noise_repeats_and_has_its_spread() {
        let noise = NoiseModel::uniform(2, 0.5, 0.0);
        let draw = |seed| {
            let mut rng = StdRng::seed_from_u64(seed);
            (0..20_000)
                .map(|_| {
                    let mut x = [0.0, 0.0];
                    noise.perturb_process(&mut rng, &mut x);
                    x[1]
                })
                .collect::<Vec<_>>()
        };
        let a = draw(3);
        assert_eq!(a, draw(3));
        let sd = (a.iter().map(|v| v * v).sum::<f64>() / a.len() as f64).sqrt();
        assert!((sd - 0.5).abs() < 0.01, "sd {sd}");
    }

    #[test]
    fn known_noise_levels_weigh_every_axis_sample_alike() {
        use crate::policy::axis::axis_maximum_regression;
        assert_eq!(NoiseModel::none().axis_sample_weights(7), None);
        let noise = NoiseModel {
            process_std: vec![1e-3, 5e-2, 0.0, 2.0],
            observation_std: Vec::new(),
        };
        let w = noise.axis_sample_weights(7).unwrap();
        assert_eq!(w, vec![1.0; 7]);
        // So the weighted fit is the unweighted one, bit for bit.
        let mut rng = StdRng::seed_from_u64(9);
        for _ in 0..200 {
            let t: Vec<f64> = (0..7).map(|j| -3.0 + j as f64).collect();
            let q: Vec<f64> = t
                .iter()
                .map(|t| -0.7 * t * t + 0.4 * t + 0.1 * standard_normal(&mut rng))
                .collect();
            assert_eq!(
                axis_maximum_regression(&t, &q, Some(&w), -3.0, 3.0),
                axis_maximum_regression(&t, &q, None, -3.0, 3.0)
            );
        }
    }

    #[test]
    fn bad_levels_are_refused() {
        for s in [-0.1, f64::NAN, f64::INFINITY, 1e4] {
            let bad = NoiseModel {
                process_std: vec![s; 2],
                observation_std: Vec::new(),
            };
            assert!(bad.validate(2).is_err(), "{s}");
        }
        assert!(NoiseModel::uniform(3, 0.1, 0.1).validate(2).is_err());
        assert!(NoiseModel::uniform(2, 0.1, 0.1).validate(2).is_ok());
    }
}

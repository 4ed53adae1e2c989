//! Fig. 4: the cost of one decision against the input dimension d_u, for
//! the five policies, on random concave quadratics.
//!
//! The test functions are `Q(u) = -1/2 sum_i a_i u_i^2 - 1/2 (w . u)^2 + g . u`
//! with `a_i > 0`: concave, coupled through the rank-one term (so the level
//! sets are rotated ellipsoids), and evaluated in O(d_u), as a sample of a
//! generative model costs the same whatever input is tried. The time per
//! decision then measures the policy, not the test function. This module
//! only builds the problems and counts samples; the caller times.

use crate::policy::{DecisionPlan, InputBox, Policy, PolicyError, PolicyKind, Sampled};
use rand::rngs::StdRng;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// A random concave quadratic evaluated in O(d_u).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RankOneQuadratic {
    /// Diagonal curvatures `a_i > 0`.
    pub curvature: Vec<f64>,
    /// The coupling direction `w`.
    pub coupling: Vec<f64>,
    /// The linear term `g`.
    pub gradient: Vec<f64>,
}

impl RankOneQuadratic {
    /// A random instance: `a_i` in [0.5, 5], `w_i` in [-1, 1] / sqrt(d_u),
    /// `g_i` in [-10, 10].
    pub fn random(d_u: usize, rng: &mut StdRng) -> Self {
        let scale = 1.0 / (d_u as f64).sqrt();
        Self {
            curvature: (0..d_u).map(|_| rng.random_range(0.5..5.0)).collect(),
            coupling: (0..d_u)
                .map(|_| scale * rng.random_range(-1.0..1.0))
                .collect(),
            gradient: (0..d_u).map(|_| rng.random_range(-10.0..10.0)).collect(),
        }
    }

    /// `Q(u)`.
    #[inline]
    pub fn value(&self, u: &[f64]) -> f64 {
        let mut total = 0.0;
        let mut wu = 0.0;
        for ((&ui, &gi), (&ai, &wi)) in u
            .iter()
            .zip(&self.gradient)
            .zip(self.curvature.iter().zip(&self.coupling))
        {
            total += ui * (gi - 0.5 * ai * ui);
            wu += wi * ui;
        }
        total - 0.5 * wu * wu
    }
}

/// One Fig. 4 measurement: a policy at a dimension.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fig4Row {
    /// The policy.
    pub policy: PolicyKind,
    /// Input dimension.
    pub d_u: usize,
    /// Median wall time of one decision (s).
    pub decision_time_s: f64,
    /// Samples of Q one decision takes.
    pub samples: u64,
}

/// The input dimensions measured for a policy: powers of two up to
/// `max_dim` for the axial policies and HOO's budget-free kin, and the
/// dimensions whose sample count stays within `max_samples` for the grids.
pub fn dimensions(kind: PolicyKind, max_dim: usize, max_samples: u64) -> Vec<usize> {
    let policy = Policy::new(kind);
    let candidates: Vec<usize> = if kind.is_axial() {
        std::iter::successors(Some(1usize), |d| d.checked_mul(2))
            .take_while(|&d| d <= max_dim)
            .collect()
    } else {
        (1..=max_dim).collect()
    };
    candidates
        .into_iter()
        .filter(
            |&d| matches!(policy.params.samples_per_decision(kind, d), Some(n) if n <= max_samples),
        )
        .collect()
}

/// A Fig. 4 problem: the box `[-3, 3]^d_u` and a random quadratic.
pub fn problem(d_u: usize, rng: &mut StdRng) -> Result<(InputBox, RankOneQuadratic), PolicyError> {
    let (bounds, mut quadratics) = problems(d_u, 1, rng)?;
    Ok((bounds, quadratics.remove(0)))
}

/// `n` Fig. 4 problems at `d_u`, which share the box `[-3, 3]^d_u`.
pub fn problems(
    d_u: usize,
    n: usize,
    rng: &mut StdRng,
) -> Result<(InputBox, Vec<RankOneQuadratic>), PolicyError> {
    let bounds = InputBox::symmetric(d_u, 3.0)?;
    let quadratics = (0..n.max(1))
        .map(|_| RankOneQuadratic::random(d_u, rng))
        .collect();
    Ok((bounds, quadratics))
}

/// One decision on `q` of `plan`, a policy fixed to the problems' box (as
/// a learner fixes it once for its system, [`crate::policy::Policy::plan`]);
/// the input is written to `u`.
pub fn decide(
    plan: &DecisionPlan,
    q: &RankOneQuadratic,
    rng: &mut StdRng,
    u: &mut [f64],
) -> Sampled {
    plan.decide_into(&mut |u| q.value(u), rng, u)
}

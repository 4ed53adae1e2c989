//! Policies over a black-box action-value function `Q(u)` on an input box
//! (Sec. 3.2 and the baselines of Sec. 4).
//!
//! A policy sees only samples of `Q`: it never sees the dynamics `f`, `g`.
//! Every decision reports the input chosen and how many samples it took,
//! the honest cost measure of the paper's Fig. 4.
//!
//! - [`axial`]: Manhattan (13), Convex Sum (14), Axial Sum (15), all built on
//!   the eq. (12) axis maximum of [`axis`].
//! - [`grid`]: the Discrete greedy baseline and HOOT as the paper configured it.
//! - [`hoo`]: HOO (Bubeck et al.; Mansley et al.) as an option.

pub mod axial;
pub mod axis;
pub mod grid;
pub mod hoo;

use rand::rngs::StdRng;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// The input set `U = [l_1, u_1] x ... x [l_d, u_d]` containing 0 (eq. 10).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InputBox {
    lower: Vec<f64>,
    upper: Vec<f64>,
}

/// Why an input box or a policy setting was refused.
#[derive(Clone, Debug, PartialEq)]
pub struct PolicyError(pub String);

impl fmt::Display for PolicyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for PolicyError {}

/// A refused number as a message shows it: plain for ordinary magnitudes,
/// in exponent form when very large or very small (`1e308`, not 309 digits).
pub fn shown(value: f64) -> String {
    let magnitude = value.abs();
    if value.is_finite() && magnitude != 0.0 && !(1e-4..1e6).contains(&magnitude) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

/// The largest input dimension any policy accepts.
pub const MAX_INPUT_DIM: usize = 4096;

impl InputBox {
    /// A box from its bounds; refuses d_u = 0, a huge d_u, non-finite or
    /// inverted bounds, and boxes that do not contain 0 (eq. 10).
    pub fn new(lower: Vec<f64>, upper: Vec<f64>) -> Result<Self, PolicyError> {
        if lower.len() != upper.len() {
            return Err(PolicyError(format!(
                "input box: {} lower bounds but {} upper bounds",
                lower.len(),
                upper.len()
            )));
        }
        if lower.is_empty() {
            return Err(PolicyError("input box: d_u must be at least 1".into()));
        }
        if lower.len() > MAX_INPUT_DIM {
            return Err(PolicyError(format!(
                "input box: d_u = {} exceeds the limit {MAX_INPUT_DIM}",
                lower.len()
            )));
        }
        for (i, (&l, &u)) in lower.iter().zip(&upper).enumerate() {
            if !l.is_finite() || !u.is_finite() {
                return Err(PolicyError(format!(
                    "input box: axis {i} has a non-finite bound"
                )));
            }
            if l >= u {
                return Err(PolicyError(format!(
                    "input box: axis {i} is empty or inverted ({l} >= {u})"
                )));
            }
            if l > 0.0 || u < 0.0 {
                return Err(PolicyError(format!(
                    "input box: axis {i} = [{l}, {u}] does not contain 0 (eq. 10)"
                )));
            }
        }
        Ok(Self { lower, upper })
    }

    /// The box `[-bound, bound]^d_u`.
    pub fn symmetric(d_u: usize, bound: f64) -> Result<Self, PolicyError> {
        Self::new(vec![-bound; d_u], vec![bound; d_u])
    }

    /// The input dimension d_u.
    pub fn dim(&self) -> usize {
        self.lower.len()
    }

    /// Lower bounds `l_i`.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }

    /// Upper bounds `u_i`.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }

    /// Whether `u` lies in the box.
    pub fn contains(&self, u: &[f64]) -> bool {
        u.len() == self.dim()
            && u.iter()
                .zip(self.lower.iter().zip(&self.upper))
                .all(|(&x, (&l, &h))| l <= x && x <= h)
    }
}

/// The policies of the paper and its baselines.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PolicyKind {
    /// Eq. (13): axis maxima in sequence, each through the point built so far.
    Manhattan,
    /// Eq. (14): the convex combination of the axis maxima through 0.
    ConvexSum,
    /// Eq. (15): the better of Convex Sum and the plain sum of the axis maxima.
    AxialSum,
    /// Greedy over an equidistant grid (13 values per axis in the paper).
    Discrete,
    /// HOOT as the paper configured it: three hierarchical grid levels.
    Hoot,
    /// Hierarchical optimistic optimisation (HOO) over the input box.
    Hoo,
}

impl PolicyKind {
    /// Every policy, the paper's order of Table 3 (baselines first) plus HOO.
    pub const ALL: [PolicyKind; 6] = [
        Self::Discrete,
        Self::Hoot,
        Self::Manhattan,
        Self::AxialSum,
        Self::ConvexSum,
        Self::Hoo,
    ];

    /// The paper's five policies (Table 3, Fig. 4).
    pub const PAPER: [PolicyKind; 5] = [
        Self::Discrete,
        Self::Hoot,
        Self::Manhattan,
        Self::AxialSum,
        Self::ConvexSum,
    ];

    /// The three axial policies of Sec. 3.2.
    pub const AXIAL: [PolicyKind; 3] = [Self::Manhattan, Self::AxialSum, Self::ConvexSum];

    /// The command-line name (`convex-sum`, ...).
    pub fn cli_name(self) -> &'static str {
        match self {
            Self::Manhattan => "manhattan",
            Self::ConvexSum => "convex-sum",
            Self::AxialSum => "axial-sum",
            Self::Discrete => "discrete",
            Self::Hoot => "hoot",
            Self::Hoo => "hoo",
        }
    }

    /// The name used in JSON output keys (`convex_sum`, ...).
    pub fn key(self) -> &'static str {
        match self {
            Self::Manhattan => "manhattan",
            Self::ConvexSum => "convex_sum",
            Self::AxialSum => "axial_sum",
            Self::Discrete => "discrete",
            Self::Hoot => "hoot",
            Self::Hoo => "hoo",
        }
    }

    /// The paper's name for a person to read.
    pub fn label(self) -> &'static str {
        match self {
            Self::Manhattan => "Manhattan",
            Self::ConvexSum => "Convex Sum",
            Self::AxialSum => "Axial Sum",
            Self::Discrete => "Discrete",
            Self::Hoot => "HOOT",
            Self::Hoo => "HOO",
        }
    }

    /// Whether this is one of the three axial policies (linear in d_u).
    pub fn is_axial(self) -> bool {
        Self::AXIAL.contains(&self)
    }

    /// Whether a decision draws random numbers (only HOO's descent does):
    /// the others choose from their samples of Q alone.
    pub fn draws_random_numbers(self) -> bool {
        self == Self::Hoo
    }
}

impl fmt::Display for PolicyKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.cli_name())
    }
}

impl FromStr for PolicyKind {
    type Err = PolicyError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|k| k.cli_name() == s || k.key() == s)
            .ok_or_else(|| {
                PolicyError(format!(
                    "unknown policy '{s}' (expected one of manhattan, convex-sum, axial-sum, discrete, hoot, hoo)"
                ))
            })
    }
}

/// The settings of every policy; the defaults are the paper's (Sec. 4).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PolicyParams {
    /// Eq. (14)'s convex weights `lambda_i`; `None` means `1 / d_u` (Sec. 4).
    pub lambda_weights: Option<Vec<f64>>,
    /// Where each axis is sampled, as fractions of the axis interval: a
    /// fraction `s < 0` samples `t = s |l_i|`, `s >= 0` samples `t = s u_i`.
    /// Any three distinct points give the same choice (consistency).
    pub axis_sample_fractions: [f64; 3],
    /// Grid values per axis of the Discrete policy (13 in the paper).
    pub discrete_points: usize,
    /// Grid values per axis at each HOOT level (SPEC: 11).
    pub hoot_points: usize,
    /// HOOT's hierarchical levels (3 in the paper).
    pub hoot_levels: usize,
    /// HOO's sample budget; `None` means HOOT's, `hoot_levels * hoot_points^d_u`.
    pub hoo_budget: Option<usize>,
    /// Beyond the paper: samples per axis `k` of the axial policies. 3 is
    /// eq. (12) at `axis_sample_fractions`; `k > 3` fits a least-squares
    /// parabola ([`axis::axis_maximum_regression`]) to `k` points spread
    /// evenly over the axis (fractions `-1 + 2j / (k - 1)`), for a noisy Q.
    pub axis_samples: usize,
    /// Beyond the paper: the regression's weights per sample point (inverse
    /// variances, where the noise levels are known); `None` weighs alike.
    pub axis_sample_weights: Option<Vec<f64>>,
}

impl Default for PolicyParams {
    fn default() -> Self {
        Self {
            lambda_weights: None,
            axis_sample_fractions: [-1.0, 0.0, 1.0],
            discrete_points: 13,
            hoot_points: 11,
            hoot_levels: 3,
            hoo_budget: None,
            axis_samples: 3,
            axis_sample_weights: None,
        }
    }
}

/// The most samples one decision may take; grids beyond it are refused.
pub const MAX_SAMPLES_PER_DECISION: u64 = 50_000_000;

impl PolicyParams {
    /// The number of samples of Q one decision takes at input dimension
    /// `d_u`, or `None` when it overflows. For Convex Sum and Axial Sum this
    /// counts `Q(0)` once for all axes when 0 is a sample point; an axis
    /// with a bound at 0 may cost one sample more or less (see
    /// [`PolicyParams::axis_sample_points`]).
    pub fn samples_per_decision(&self, kind: PolicyKind, d_u: usize) -> Option<u64> {
        let d = d_u as u64;
        let k = self.axis_samples as u64;
        let shares_zero = self.axis_shares_zero();
        let grid = |points: usize| (points as u64).checked_pow(u32::try_from(d_u).ok()?);
        // k d + extra, or (k - 1) d + extra where Q(0) is shared.
        let axial = |extra_shared: u64, extra: u64| {
            let per_axis = if shares_zero { k.checked_sub(1)? } else { k };
            per_axis
                .checked_mul(d)?
                .checked_add(if shares_zero { extra_shared } else { extra })
        };
        match kind {
            PolicyKind::Manhattan => k.checked_mul(d)?.checked_add(1),
            PolicyKind::ConvexSum => axial(2, 1),
            PolicyKind::AxialSum => axial(3, 2),
            PolicyKind::Discrete => grid(self.discrete_points),
            PolicyKind::Hoot => grid(self.hoot_points)?.checked_mul(self.hoot_levels as u64),
            PolicyKind::Hoo => match self.hoo_budget {
                Some(b) => Some(b as u64),
                None => grid(self.hoot_points)?.checked_mul(self.hoot_levels as u64),
            },
        }
    }

    /// Checks these settings for a policy at input dimension `d_u`.
    pub fn validate(&self, kind: PolicyKind, d_u: usize) -> Result<(), PolicyError> {
        if !(3..=axis::MAX_AXIS_SAMPLES).contains(&self.axis_samples) {
            return Err(PolicyError(format!(
                "axis samples k must be in [3, {}], got {}",
                axis::MAX_AXIS_SAMPLES,
                self.axis_samples
            )));
        }
        if let Some(w) = &self.axis_sample_weights {
            if w.len() != self.axis_samples {
                return Err(PolicyError(format!(
                    "axis sample weights: {} given for k = {}",
                    w.len(),
                    self.axis_samples
                )));
            }
            if w.iter().any(|x| !x.is_finite() || *x <= 0.0) {
                return Err(PolicyError(
                    "axis sample weights must be finite and > 0".into(),
                ));
            }
        }
        let f = self.axis_sample_fractions;
        if f.iter()
            .any(|s| !s.is_finite() || !(-1.0..=1.0).contains(s))
        {
            return Err(PolicyError(
                "axis sample fractions must lie in [-1, 1]".into(),
            ));
        }
        if f[0] == f[1] || f[1] == f[2] || f[0] == f[2] {
            return Err(PolicyError(
                "axis sample fractions must be three distinct points".into(),
            ));
        }
        if let Some(w) = &self.lambda_weights {
            if w.len() != d_u {
                return Err(PolicyError(format!(
                    "lambda weights: {} given for d_u = {d_u}",
                    w.len()
                )));
            }
            if w.iter().any(|x| !x.is_finite() || *x < 0.0) {
                return Err(PolicyError("lambda weights must be finite and >= 0".into()));
            }
            let sum: f64 = w.iter().sum();
            if (sum - 1.0).abs() > 1e-9 {
                return Err(PolicyError(format!(
                    "lambda weights must sum to 1 (they sum to {sum})"
                )));
            }
        }
        if self.discrete_points < 2 || self.hoot_points < 2 {
            return Err(PolicyError("grids need at least 2 points per axis".into()));
        }
        if self.hoot_levels == 0 {
            return Err(PolicyError("HOOT needs at least one level".into()));
        }
        if self.hoo_budget == Some(0) {
            return Err(PolicyError(
                "HOO needs a budget of at least 1 sample".into(),
            ));
        }
        match self.samples_per_decision(kind, d_u) {
            Some(n) if n <= MAX_SAMPLES_PER_DECISION => Ok(()),
            _ => Err(PolicyError(format!(
                "{} at d_u = {d_u} would take more than {MAX_SAMPLES_PER_DECISION} samples per decision",
                kind.label()
            ))),
        }
    }

    /// Eq. (14)'s weight on axis `i` of `d_u`.
    pub fn lambda(&self, i: usize, d_u: usize) -> f64 {
        match &self.lambda_weights {
            Some(w) => w[i],
            None => 1.0 / d_u as f64,
        }
    }

    /// The three axis offsets `t_j` for an axis `[lower, upper]`. Where the
    /// fractions collapse onto one point (an axis with `lower = 0` or
    /// `upper = 0`), the axis is sampled at its ends and midpoint instead;
    /// by consistency the choice is the same.
    pub fn axis_points(&self, lower: f64, upper: f64) -> [f64; 3] {
        let t = self
            .axis_sample_fractions
            .map(|s| if s < 0.0 { -s * lower } else { s * upper });
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            [lower, 0.5 * (lower + upper), upper]
        } else {
            t
        }
    }

    /// Whether `Q(0)` is one of the axis samples (and shared between axes).
    pub(crate) fn axis_shares_zero(&self) -> bool {
        if self.axis_samples == 3 {
            self.axis_sample_fractions.contains(&0.0)
        } else {
            self.axis_samples % 2 == 1
        }
    }

    /// The `k = axis_samples` offsets `t_j` for an axis `[lower, upper]`:
    /// [`Self::axis_points`] for `k = 3`, else the fractions
    /// `-1 + 2j / (k - 1)` mapped as there (`lower`, ..., 0, ..., `upper`), or
    /// `k` evenly spaced points where a bound is 0.
    pub fn axis_sample_points(&self, lower: f64, upper: f64) -> AxisPoints {
        let mut points = AxisPoints {
            t: [0.0; axis::MAX_AXIS_SAMPLES],
            k: self.axis_samples.clamp(3, axis::MAX_AXIS_SAMPLES),
        };
        if points.k == 3 {
            points.t[..3].copy_from_slice(&self.axis_points(lower, upper));
            return points;
        }
        let last = (points.k - 1) as f64;
        for (j, t) in points.t[..points.k].iter_mut().enumerate() {
            let s = -1.0 + 2.0 * j as f64 / last;
            *t = if lower == 0.0 || upper == 0.0 {
                lower + (upper - lower) * j as f64 / last
            } else if s < 0.0 {
                -s * lower
            } else {
                s * upper
            };
        }
        points
    }
}

/// The sample offsets along one axis (at most [`axis::MAX_AXIS_SAMPLES`],
/// on the stack).
#[derive(Clone, Copy, Debug)]
pub struct AxisPoints {
    t: [f64; axis::MAX_AXIS_SAMPLES],
    k: usize,
}

impl AxisPoints {
    /// The offsets.
    pub fn as_slice(&self) -> &[f64] {
        &self.t[..self.k]
    }
}

/// One decision of a policy.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Decision {
    /// The input chosen, inside the box.
    pub u: Vec<f64>,
    /// `Q(u)` at the chosen input: a sample taken there, not an estimate.
    pub q: f64,
    /// How many times the policy sampled Q.
    pub samples: u64,
    /// Axes on which eq. (12) found no maximum (flat or convex restriction).
    pub axes_without_maximum: usize,
}

/// What a policy may ask of `Q(x, .)` at one state (eq. 4): samples, one
/// input at a time or a whole grid of inputs at once.
pub trait QSamples {
    /// `Q(x, u)`.
    fn q(&mut self, u: &[f64]) -> f64;

    /// `Q(x, u)` at every point of the grid `axes[0] x axes[1] x ...` (the
    /// last axis varying fastest), written to `out`, whose length is the
    /// product of the axes' lengths. Every point is one sample. This
    /// default takes them one at a time with [`Self::q`]; a model that can
    /// answer a grid from one state faster overrides it, with the same
    /// values bit for bit.
    fn q_grid(&mut self, axes: &[&[f64]], out: &mut [f64]) {
        grid_one_at_a_time(self, axes, out);
    }
}

/// [`QSamples::q_grid`] input by input, with [`QSamples::q`].
pub fn grid_one_at_a_time(q: &mut (impl QSamples + ?Sized), axes: &[&[f64]], out: &mut [f64]) {
    if out.is_empty() {
        return;
    }
    let Some((&last_axis, leading_axes)) = axes.split_last() else {
        // No axes: the one input of zero components.
        out.fill_with(|| q.q(&[]));
        return;
    };
    let last = leading_axes.len();
    let mut index = vec![0usize; last];
    let mut u: Vec<f64> = axes.iter().map(|a| a[0]).collect();
    for row in out.chunks_mut(last_axis.len()) {
        // The last axis varies fastest, in the inner loop.
        for (o, &v) in row.iter_mut().zip(last_axis) {
            u[last] = v;
            *o = q.q(&u);
        }
        // Odometer step over the leading axes.
        for axis in (0..last).rev() {
            index[axis] += 1;
            if index[axis] < leading_axes[axis].len() {
                u[axis] = leading_axes[axis][index[axis]];
                break;
            }
            index[axis] = 0;
            u[axis] = leading_axes[axis][0];
        }
    }
}

/// A closure `u -> Q(x, u)` sampled one input at a time.
struct OneAtATime<F>(F);

impl<F: FnMut(&[f64]) -> f64> QSamples for OneAtATime<F> {
    fn q(&mut self, u: &[f64]) -> f64 {
        (self.0)(u)
    }
}

/// Counts the samples a policy takes of `Q`.
struct Counted<'a, S> {
    q: &'a mut S,
    samples: u64,
}

impl<S: QSamples> QSamples for Counted<'_, S> {
    fn q(&mut self, u: &[f64]) -> f64 {
        self.samples += 1;
        self.q.q(u)
    }

    fn q_grid(&mut self, axes: &[&[f64]], out: &mut [f64]) {
        self.samples += out.len() as u64;
        self.q.q_grid(axes, out);
    }
}

/// What a decision reports beside the input it wrote
/// ([`DecisionPlan::decide_into`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampled {
    /// `Q(u)` at the chosen input: a sample taken there, not an estimate.
    pub q: f64,
    /// How many times the policy sampled Q.
    pub samples: u64,
    /// Axes on which eq. (12) found no maximum (flat or convex restriction).
    pub axes_without_maximum: usize,
}

/// A policy: a kind with its settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Policy {
    /// Which policy.
    pub kind: PolicyKind,
    /// Its settings.
    #[serde(default)]
    pub params: PolicyParams,
}

impl Policy {
    /// A policy with the paper's settings.
    pub fn new(kind: PolicyKind) -> Self {
        Self {
            kind,
            params: PolicyParams::default(),
        }
    }

    /// The policy fixed to the input box `bounds`, for many decisions there.
    ///
    /// The settings must have passed [`PolicyParams::validate`] for this
    /// dimension.
    pub fn plan(&self, bounds: &InputBox) -> DecisionPlan {
        let axial = || axial::AxialPlan::new(bounds, &self.params);
        let method = match self.kind {
            PolicyKind::Manhattan => Method::Manhattan(axial()),
            PolicyKind::ConvexSum => Method::ConvexSum(axial()),
            PolicyKind::AxialSum => Method::AxialSum(axial()),
            PolicyKind::Discrete => Method::Discrete,
            PolicyKind::Hoot => Method::Hoot,
            PolicyKind::Hoo => Method::Hoo,
        };
        DecisionPlan {
            policy: self.clone(),
            bounds: bounds.clone(),
            method,
        }
    }

    /// Chooses an input in `bounds` from samples of `q` alone: one decision
    /// of [`Self::plan`]. `rng` is used by HOO only.
    pub fn decide(
        &self,
        q: &mut impl FnMut(&[f64]) -> f64,
        bounds: &InputBox,
        rng: &mut StdRng,
    ) -> Decision {
        self.plan(bounds).decide(q, rng)
    }
}

/// A policy fixed to an input box: what its decisions there share (the
/// axial policies' [`axial::AxialPlan`]) is computed once. A learner or a
/// planner keeps one for all its decisions.
#[derive(Clone, Debug)]
pub struct DecisionPlan {
    policy: Policy,
    bounds: InputBox,
    method: Method,
}

/// A [`PolicyKind`] with what its decisions share.
#[derive(Clone, Debug)]
enum Method {
    Manhattan(axial::AxialPlan),
    ConvexSum(axial::AxialPlan),
    AxialSum(axial::AxialPlan),
    Discrete,
    Hoot,
    Hoo,
}

impl DecisionPlan {
    /// The policy.
    pub fn policy(&self) -> &Policy {
        &self.policy
    }

    /// The input box.
    pub fn bounds(&self) -> &InputBox {
        &self.bounds
    }

    /// Chooses an input from samples of `q` alone and writes it to `u`
    /// (length d_u). The axial policies allocate nothing.
    pub fn decide_into(
        &self,
        q: &mut impl FnMut(&[f64]) -> f64,
        rng: &mut StdRng,
        u: &mut [f64],
    ) -> Sampled {
        self.decide_sampling(&mut OneAtATime(q), rng, u)
    }

    /// [`Self::decide_into`] from a sampler that may answer a whole grid at
    /// once (the Discrete and HOOT grids ask for one).
    pub fn decide_sampling(
        &self,
        q: &mut impl QSamples,
        rng: &mut StdRng,
        u: &mut [f64],
    ) -> Sampled {
        let mut counted = Counted { q, samples: 0 };
        let (p, bounds) = (&self.policy.params, &self.bounds);
        // A baseline's choice, copied into `u`.
        let written = |u: &mut [f64], (chosen, q): (Vec<f64>, f64)| {
            u.copy_from_slice(&chosen);
            (q, 0)
        };
        let (q_u, axes_without_maximum) = match &self.method {
            Method::Manhattan(plan) => plan.manhattan(&mut |u: &[f64]| counted.q(u), u),
            Method::ConvexSum(plan) => plan.convex_sum(&mut |u: &[f64]| counted.q(u), u),
            Method::AxialSum(plan) => plan.axial_sum(&mut |u: &[f64]| counted.q(u), u),
            Method::Discrete => written(u, grid::discrete(&mut counted, bounds, p.discrete_points)),
            Method::Hoot => written(
                u,
                grid::hoot(&mut counted, bounds, p.hoot_points, p.hoot_levels),
            ),
            Method::Hoo => {
                let budget = p
                    .samples_per_decision(PolicyKind::Hoo, bounds.dim())
                    .unwrap_or(MAX_SAMPLES_PER_DECISION);
                written(
                    u,
                    hoo::hoo(&mut |u: &[f64]| counted.q(u), bounds, budget, rng),
                )
            }
        };
        Sampled {
            q: q_u,
            samples: counted.samples,
            axes_without_maximum,
        }
    }

    /// [`Self::decide_into`] a new vector.
    pub fn decide(&self, q: &mut impl FnMut(&[f64]) -> f64, rng: &mut StdRng) -> Decision {
        let mut u = vec![0.0; self.bounds.dim()];
        let Sampled {
            q,
            samples,
            axes_without_maximum,
        } = self.decide_into(q, rng, &mut u);
        Decision {
            u,
            q,
            samples,
            axes_without_maximum,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{grid_one_at_a_time, shown, OneAtATime};
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn a_grid_one_at_a_time_visits_the_product_last_axis_fastest(
            axes in prop::collection::vec(prop::collection::vec(-9i32..9, 1..5), 0..4),
        ) {
            let axes: Vec<Vec<f64>> = axes
                .iter()
                .map(|a| a.iter().map(|&v| f64::from(v)).collect())
                .collect();
            // The product in odometer order, built independently.
            let mut expected: Vec<Vec<f64>> = vec![vec![]];
            for axis in &axes {
                expected = expected
                    .iter()
                    .flat_map(|u| axis.iter().map(move |&v| [&u[..], &[v]].concat()))
                    .collect();
            }
            let mut visited = Vec::new();
            let mut q = OneAtATime(|u: &[f64]| {
                visited.push(u.to_vec());
                visited.len() as f64
            });
            let borrowed: Vec<&[f64]> = axes.iter().map(Vec::as_slice).collect();
            let mut out = vec![0.0; expected.len()];
            grid_one_at_a_time(&mut q, &borrowed, &mut out);
            let indices: Vec<f64> = (1..=expected.len()).map(|k| k as f64).collect();
            prop_assert_eq!(out, indices);
            prop_assert_eq!(visited, expected);
        }
    }

    #[test]
    fn refused_numbers_are_shown_short() {
        assert_eq!(shown(1e308), "1e308");
        assert_eq!(shown(-2.5e-9), "-2.5e-9");
        assert_eq!(shown(0.62), "0.62");
        assert_eq!(shown(0.0), "0");
        assert_eq!(shown(f64::NAN), "NaN");
        assert_eq!(shown(f64::INFINITY), "inf");
    }
}

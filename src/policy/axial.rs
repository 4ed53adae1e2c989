//! The three axial policies of Theorem 3.4: Manhattan (13), Convex Sum (14)
//! and Axial Sum (15). Each costs O(d_u) samples of Q.
//!
//! What every decision on one input box shares (each axis's sample points,
//! eq. 12 fixed on them, eq. 14's weight) is an [`AxialPlan`], made once;
//! a decision then only samples Q and does arithmetic on the stack.

use super::axis::{axis_maximum_regression, AxisMaximum, AxisStencil, MAX_AXIS_SAMPLES};
use super::{AxisPoints, InputBox, PolicyParams};

/// `Q` at the chosen input, and how many axes had no maximum.
pub type AxialChoice = (f64, usize);

/// How one axis is sampled.
#[derive(Clone, Debug)]
enum AxisSampling {
    /// The paper's three samples, eq. (12) fixed on them.
    Three(AxisStencil),
    /// Beyond the paper: `k > 3` samples and the least-squares parabola
    /// (boxed: the points take 64 slots, the paper's case three).
    Regression(Box<AxisPoints>),
}

/// One input axis as the axial policies see it.
#[derive(Clone, Debug)]
struct Axis {
    lower: f64,
    upper: f64,
    sampling: AxisSampling,
    /// Eq. (14)'s `lambda_i`.
    lambda: f64,
}

/// The axial policies' settings fixed to an input box: per axis its
/// interval, sample points, eq. (12) stencil and convex weight.
#[derive(Clone, Debug)]
pub struct AxialPlan {
    axes: Vec<Axis>,
    /// Whether `Q(0)` is one of every axis's samples (and shared).
    shares_zero: bool,
    /// The regression's per-sample weights, where known.
    weights: Option<Vec<f64>>,
}

impl AxialPlan {
    /// The plan for `bounds` under `params` (which must have passed
    /// [`PolicyParams::validate`] for this dimension).
    pub fn new(bounds: &InputBox, params: &PolicyParams) -> Self {
        let d_u = bounds.dim();
        let axes = (0..d_u)
            .map(|i| {
                let (lower, upper) = (bounds.lower()[i], bounds.upper()[i]);
                let sampling = if params.axis_samples == 3 {
                    AxisSampling::Three(AxisStencil::new(params.axis_points(lower, upper)))
                } else {
                    AxisSampling::Regression(Box::new(params.axis_sample_points(lower, upper)))
                };
                Axis {
                    lower,
                    upper,
                    sampling,
                    lambda: params.lambda(i, d_u),
                }
            })
            .collect();
        Self {
            axes,
            shares_zero: params.axis_shares_zero(),
            weights: params.axis_sample_weights.clone(),
        }
    }

    /// The input dimension d_u.
    pub fn dim(&self) -> usize {
        self.axes.len()
    }

    /// Eq. (12) on axis `i` through the point `p` (`p[i]` is 0 on entry and
    /// left so): samples `Q(p + t_j e_i)` at the axis's points (three, or
    /// `k` for the stochastic axis maximum). `q_at_p` is `Q(p)` where known.
    fn axis_through(
        &self,
        q: &mut impl FnMut(&[f64]) -> f64,
        p: &mut [f64],
        i: usize,
        q_at_p: Option<f64>,
    ) -> AxisMaximum {
        let axis = &self.axes[i];
        let base = p[i];
        let mut sample = |tj: f64| match q_at_p {
            Some(v) if tj == 0.0 => v,
            _ => {
                p[i] = base + tj;
                let v = q(p);
                p[i] = base;
                v
            }
        };
        match &axis.sampling {
            AxisSampling::Three(stencil) => {
                let values = stencil.points().map(&mut sample);
                stencil.maximum(values, axis.lower, axis.upper)
            }
            AxisSampling::Regression(points) => {
                let t = points.as_slice();
                let mut values = [0.0; MAX_AXIS_SAMPLES];
                for (value, &tj) in values.iter_mut().zip(t) {
                    *value = sample(tj);
                }
                axis_maximum_regression(
                    t,
                    &values[..t.len()],
                    self.weights.as_deref(),
                    axis.lower,
                    axis.upper,
                )
            }
        }
    }

    /// The axis maxima through 0, `argmax Q_{x,i}^{(0)}` for every axis,
    /// written to `maxima`; returns how many axes had none. `Q(0)` is
    /// sampled once and shared between the axes when 0 is a sample point.
    fn maxima_through_origin(
        &self,
        q: &mut impl FnMut(&[f64]) -> f64,
        maxima: &mut [f64],
    ) -> usize {
        with_scratch(self.dim(), |p| {
            let q0 = self.shares_zero.then(|| q(p));
            let mut flat = 0;
            for (i, m) in maxima.iter_mut().enumerate() {
                let axis = self.axis_through(q, p, i, q0);
                flat += usize::from(axis == AxisMaximum::NoMaximum);
                *m = axis.choice();
            }
            flat
        })
    }

    /// Eq. (13), the Manhattan policy, into `u`: axis `n` is maximised
    /// along the line through the point built from axes `1..n-1`.
    pub fn manhattan(&self, q: &mut impl FnMut(&[f64]) -> f64, u: &mut [f64]) -> AxialChoice {
        u.fill(0.0);
        let mut flat = 0;
        for i in 0..self.dim() {
            let m = self.axis_through(q, u, i, None);
            flat += usize::from(m == AxisMaximum::NoMaximum);
            u[i] = m.choice();
        }
        (q(u), flat)
    }

    /// Eq. (14), the Convex Sum policy, into `u`:
    /// `sum_i lambda_i e_i argmax Q_{x,i}^{(0)}`.
    pub fn convex_sum(&self, q: &mut impl FnMut(&[f64]) -> f64, u: &mut [f64]) -> AxialChoice {
        let flat = self.maxima_through_origin(q, u);
        for (m, axis) in u.iter_mut().zip(&self.axes) {
            *m *= axis.lambda;
        }
        (q(u), flat)
    }

    /// Eq. (15), the Axial Sum policy, into `u`: Convex Sum, or the plain
    /// sum of the axis maxima `sum_i e_i argmax Q_{x,i}^{(0)}` where that is
    /// strictly better.
    pub fn axial_sum(&self, q: &mut impl FnMut(&[f64]) -> f64, u: &mut [f64]) -> AxialChoice {
        let flat = self.maxima_through_origin(q, u);
        with_scratch(self.dim(), |convex| {
            for ((c, m), axis) in convex.iter_mut().zip(&*u).zip(&self.axes) {
                *c = axis.lambda * m;
            }
            let q_convex = q(convex);
            let q_sum = q(u);
            if q_convex >= q_sum || q_sum.is_nan() {
                u.copy_from_slice(convex);
                (q_convex, flat)
            } else {
                (q_sum, flat)
            }
        })
    }
}

/// Input dimensions up to this use stack scratch space (no allocation).
pub(crate) const STACK_DIM: usize = 16;

/// Runs `f` on a zeroed scratch slice of length `d`: on the stack for small
/// `d`, on the heap otherwise.
pub(crate) fn with_scratch<R>(d: usize, f: impl FnOnce(&mut [f64]) -> R) -> R {
    if d <= STACK_DIM {
        f(&mut [0.0; STACK_DIM][..d])
    } else {
        f(&mut vec![0.0; d])
    }
}

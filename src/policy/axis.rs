//! Eq. (12): the maximum of an axial restriction of Q from three samples.
//!
//! The restriction `Q_{x,i}^{(p)}(t) = Q(x, p + t e_i)` of a quadratic Q is a
//! parabola in `t`. Three samples fix it (Lagrange interpolation); its vertex,
//! clamped to the axis interval, is the axis maximum. The answer does not
//! depend on which three distinct points are sampled: the paper's
//! *consistency*.
//!
//! Beyond the paper, [`axis_maximum_regression`] is the stochastic case of
//! the paper's conclusion ("instead of Lagrange interpolation, linear
//! regression yields the coefficients"): a (weighted) least-squares
//! parabola through `k >= 3` noisy samples, its vertex clamped likewise.

/// The outcome of eq. (12) on one axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AxisMaximum {
    /// The restriction is a concave parabola; its vertex clamped to `[l, u]`.
    Concave(f64),
    /// The restriction is flat or convex (second difference >= 0, or the
    /// samples are not finite): there is no maximum to find. SPEC section 1:
    /// the axis choice is then 0, which keeps the gain >= 0.
    NoMaximum,
}

impl AxisMaximum {
    /// The input chosen on this axis: the clamped vertex, or 0 without a maximum.
    pub fn choice(self) -> f64 {
        match self {
            Self::Concave(t) => t,
            Self::NoMaximum => 0.0,
        }
    }
}

/// Relative size below which a second difference counts as zero (flat axis).
const FLAT_TOLERANCE: f64 = 1e-12;

/// Eq. (12): the vertex of the parabola through `(t[j], q[j])`, clamped to
/// `[lower, upper]`.
///
/// ```
/// use cafvi_lab::policy::axis::{axis_maximum, AxisMaximum};
/// // q(t) = -(t - 1)^2, sampled at -3, 0, 3.
/// let q = |t: f64| -(t - 1.0) * (t - 1.0);
/// let m = axis_maximum([-3.0, 0.0, 3.0], [q(-3.0), q(0.0), q(3.0)], -3.0, 3.0);
/// assert!((m.choice() - 1.0).abs() < 1e-12);
/// ```
pub fn axis_maximum(t: [f64; 3], q: [f64; 3], lower: f64, upper: f64) -> AxisMaximum {
    AxisStencil::new(t).maximum(q, lower, upper)
}

/// Eq. (12) on three fixed sample points. Its numerator and denominator are
/// linear in the samples `q_j`, with coefficients from the points alone, so
/// an axis sampled at the same points decision after decision computes them
/// once. [`AxisStencil::maximum`] is [`axis_maximum`], bit for bit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisStencil {
    t: [f64; 3],
    /// `t2^2 - t3^2, t3^2 - t1^2, t1^2 - t2^2`: eq. (12)'s numerator is their
    /// dot product with `q`.
    numerator: [f64; 3],
    /// `t2 - t3, t3 - t1, t1 - t2`: its denominator is twice theirs.
    denominator: [f64; 3],
    /// `s = (t1 - t2)(t2 - t3)(t3 - t1)`, 0 when two points coincide.
    spacing: f64,
    /// The widest distance between two points.
    span: f64,
}

impl AxisStencil {
    /// The stencil of the points `t`.
    pub fn new(t: [f64; 3]) -> Self {
        let [t1, t2, t3] = t;
        Self {
            t,
            numerator: [t2 * t2 - t3 * t3, t3 * t3 - t1 * t1, t1 * t1 - t2 * t2],
            denominator: [t2 - t3, t3 - t1, t1 - t2],
            spacing: (t1 - t2) * (t2 - t3) * (t3 - t1),
            span: (t1 - t2).abs().max((t2 - t3).abs()).max((t1 - t3).abs()),
        }
    }

    /// The sample points `t_j`.
    pub fn points(&self) -> [f64; 3] {
        self.t
    }

    /// Eq. (12) on the samples `q_j = Q(t_j)`: the vertex clamped to
    /// `[lower, upper]`, or no maximum.
    #[inline]
    pub fn maximum(&self, q: [f64; 3], lower: f64, upper: f64) -> AxisMaximum {
        if !q.iter().all(|v| v.is_finite()) {
            return AxisMaximum::NoMaximum;
        }
        let [q1, q2, q3] = q;
        let [n1, n2, n3] = self.numerator;
        let [d1, d2, d3] = self.denominator;
        // Eq. (12), numerator and denominator exactly as printed.
        let numerator = q1 * n1 + q2 * n2 + q3 * n3;
        let denominator = 2.0 * (q1 * d1 + q2 * d2 + q3 * d3);
        // The interpolating parabola's leading coefficient (its second
        // divided difference) is a = -denominator / (2 s). The axis is flat
        // or convex when a span^2 >= -tol q_scale; multiplied by 2 |s| > 0
        // that is -denominator sign(s) span^2 >= -2 tol q_scale |s|, which
        // spares a division in the inner loop of every decision.
        let (spacing, span) = (self.spacing, self.span);
        let q_scale = q1.abs().max(q2.abs()).max(q3.abs());
        let curvature = -denominator * spacing.signum() * span * span;
        if spacing == 0.0
            || !spacing.is_finite()
            || !curvature.is_finite()
            || curvature >= -2.0 * FLAT_TOLERANCE * q_scale * spacing.abs()
            || denominator == 0.0
        {
            return AxisMaximum::NoMaximum;
        }
        let vertex = numerator / denominator;
        if !vertex.is_finite() {
            return AxisMaximum::NoMaximum;
        }
        AxisMaximum::Concave(vertex.clamp(lower, upper))
    }
}

/// The most samples per axis the regression accepts.
pub const MAX_AXIS_SAMPLES: usize = 64;

/// The stochastic axis maximum: the least-squares parabola
/// `q ~ c0 + c1 t + c2 t^2` through `(t[j], q[j])`, `j < k`, weighted by
/// `weights[j]` (inverse variances, where the noise levels are known; `None`
/// weighs every sample alike), its vertex `-c1 / (2 c2)` clamped to
/// `[lower, upper]` as in eq. (12).
///
/// With `k = 3` the fit interpolates (the weights do not matter) and this
/// returns [`axis_maximum`] bit for bit. Non-finite samples or weights, a
/// non-positive weight, fewer than three distinct points, or a flat or
/// convex fit give [`AxisMaximum::NoMaximum`]. Allocation-free.
///
/// ```
/// use cafvi_lab::policy::axis::axis_maximum_regression;
/// let t: Vec<f64> = (0..7).map(|j| -3.0 + j as f64).collect();
/// let q: Vec<f64> = t.iter().map(|t| -(t - 1.0) * (t - 1.0)).collect();
/// let m = axis_maximum_regression(&t, &q, None, -3.0, 3.0);
/// assert!((m.choice() - 1.0).abs() < 1e-12);
/// ```
pub fn axis_maximum_regression(
    t: &[f64],
    q: &[f64],
    weights: Option<&[f64]>,
    lower: f64,
    upper: f64,
) -> AxisMaximum {
    let k = t.len().min(q.len());
    if k == 3 {
        return axis_maximum([t[0], t[1], t[2]], [q[0], q[1], q[2]], lower, upper);
    }
    if k < 3 || !q[..k].iter().all(|v| v.is_finite()) {
        return AxisMaximum::NoMaximum;
    }
    let weight = |j: usize| weights.map_or(1.0, |w| w.get(j).copied().unwrap_or(f64::NAN));
    if (0..k).any(|j| !(weight(j).is_finite() && weight(j) > 0.0)) {
        return AxisMaximum::NoMaximum;
    }
    // Centre and scale t to [-1, 1] for a well-conditioned 3 x 3 system.
    let (t_min, t_max) = t[..k]
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let centre = 0.5 * (t_min + t_max);
    let half = 0.5 * (t_max - t_min);
    if !(half > 0.0 && half.is_finite()) {
        return AxisMaximum::NoMaximum;
    }
    // Normal equations: sum_j w_j phi_j phi_j^T c = sum_j w_j q_j phi_j, phi = (1, s, s^2).
    let mut moments = [0.0; 5];
    let mut rhs = [0.0; 3];
    for j in 0..k {
        let (s, w) = ((t[j] - centre) / half, weight(j));
        let mut power = w;
        for (m, moment) in moments.iter_mut().enumerate() {
            *moment += power;
            if m < 3 {
                rhs[m] += power * q[j];
            }
            power *= s;
        }
    }
    let gram = nalgebra::Matrix3::from_fn(|r, c| moments[r + c]);
    let Some(coefficients) = gram.lu().solve(&nalgebra::Vector3::from(rhs)) else {
        return AxisMaximum::NoMaximum;
    };
    let (c1, c2) = (coefficients[1], coefficients[2]);
    let q_scale = q[..k].iter().fold(0.0f64, |a, v| a.max(v.abs()));
    // The same flatness test as eq. (12): leading coefficient times span^2
    // (here the span of s is 2) against the samples' scale.
    if !c2.is_finite() || c2 * 4.0 >= -FLAT_TOLERANCE * q_scale {
        return AxisMaximum::NoMaximum;
    }
    let vertex = centre + half * (-c1 / (2.0 * c2));
    if !vertex.is_finite() {
        return AxisMaximum::NoMaximum;
    }
    AxisMaximum::Concave(vertex.clamp(lower, upper))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_axis_has_no_maximum() {
        assert_eq!(
            axis_maximum([-1.0, 0.0, 1.0], [2.0, 2.0, 2.0], -1.0, 1.0),
            AxisMaximum::NoMaximum
        );
    }

    #[test]
    fn convex_axis_has_no_maximum() {
        let q = |t: f64| t * t;
        assert_eq!(
            axis_maximum([-1.0, 0.0, 1.0], [q(-1.0), q(0.0), q(1.0)], -1.0, 1.0),
            AxisMaximum::NoMaximum
        );
    }

    #[test]
    fn vertex_outside_is_clamped() {
        let q = |t: f64| -(t - 10.0) * (t - 10.0);
        let m = axis_maximum([-3.0, 0.0, 3.0], [q(-3.0), q(0.0), q(3.0)], -3.0, 3.0);
        assert_eq!(m, AxisMaximum::Concave(3.0));
    }

    #[test]
    fn regression_with_three_points_is_eq_12_bit_for_bit() {
        let (t, q) = ([-3.0, 0.5, 3.0], [-2.0, 1.25, -7.5]);
        assert_eq!(
            axis_maximum_regression(&t, &q, Some(&[1.0, 9.0, 0.1]), -3.0, 3.0),
            axis_maximum(t, q, -3.0, 3.0)
        );
    }

    #[test]
    fn weights_pull_the_fit_toward_the_trusted_samples() {
        // Exact samples of -(t - 1)^2 except one outlier at t = 3.
        let t = [-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0];
        let mut q = t.map(|t: f64| -(t - 1.0) * (t - 1.0));
        q[6] += 20.0;
        let plain = axis_maximum_regression(&t, &q, None, -3.0, 3.0).choice();
        let mut w = [1.0; 7];
        w[6] = 1e-9;
        let weighted = axis_maximum_regression(&t, &q, Some(&w), -3.0, 3.0).choice();
        assert!((weighted - 1.0).abs() < 1e-6, "weighted {weighted}");
        assert!((plain - 1.0).abs() > 0.1, "plain {plain}");
    }

    #[test]
    fn bad_regression_inputs_have_no_maximum() {
        let t = [-1.0, -0.5, 0.0, 0.5, 1.0];
        let q = [-1.0, -0.25, 0.0, -0.25, -1.0];
        assert_eq!(
            axis_maximum_regression(&t, &q, Some(&[1.0, 1.0, -1.0, 1.0, 1.0]), -1.0, 1.0),
            AxisMaximum::NoMaximum
        );
        assert_eq!(
            axis_maximum_regression(&[0.0; 5], &q, None, -1.0, 1.0),
            AxisMaximum::NoMaximum
        );
        assert_eq!(
            axis_maximum_regression(&t[..2], &q[..2], None, -1.0, 1.0),
            AxisMaximum::NoMaximum
        );
        let convex = q.map(|v| -v);
        assert_eq!(
            axis_maximum_regression(&t, &convex, None, -1.0, 1.0),
            AxisMaximum::NoMaximum
        );
    }

    #[test]
    fn nan_sample_has_no_maximum() {
        assert_eq!(
            axis_maximum([-1.0, 0.0, 1.0], [f64::NAN, 0.0, -1.0], -1.0, 1.0),
            AxisMaximum::NoMaximum
        );
    }
}

//! Eq. (12): the maximum of an axial restriction of Q from three samples.
//!
//! The restriction `Q_{x,i}^{(p)}(t) = Q(x, p + t e_i)` of a quadratic Q is a
//! parabola in `t`. Three samples fix it (Lagrange interpolation); its vertex,
//! clamped to the axis interval, is the axis maximum. The answer does not
//! depend on which three distinct points are sampled: the paper's
//! *consistency*.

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
    if !q.iter().all(|v| v.is_finite()) {
        return AxisMaximum::NoMaximum;
    }
    let [t1, t2, t3] = t;
    let [q1, q2, q3] = q;
    // Eq. (12), numerator and denominator exactly as printed.
    let numerator = q1 * (t2 * t2 - t3 * t3) + q2 * (t3 * t3 - t1 * t1) + q3 * (t1 * t1 - t2 * t2);
    let denominator = 2.0 * (q1 * (t2 - t3) + q2 * (t3 - t1) + q3 * (t1 - t2));
    // The interpolating parabola's leading coefficient (its second divided
    // difference) is -denominator / (2 (t1 - t2)(t2 - t3)(t3 - t1)).
    let spacing = (t1 - t2) * (t2 - t3) * (t3 - t1);
    let leading = -denominator / (2.0 * spacing);
    let span = (t1 - t2).abs().max((t2 - t3).abs()).max((t1 - t3).abs());
    let q_scale = q1.abs().max(q2.abs()).max(q3.abs());
    if !leading.is_finite()
        || leading * span * span >= -FLAT_TOLERANCE * q_scale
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
    fn nan_sample_has_no_maximum() {
        assert_eq!(
            axis_maximum([-1.0, 0.0, 1.0], [f64::NAN, 0.0, -1.0], -1.0, 1.0),
            AxisMaximum::NoMaximum
        );
    }
}

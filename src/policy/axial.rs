//! The three axial policies of Theorem 3.4: Manhattan (13), Convex Sum (14)
//! and Axial Sum (15). Each costs O(d_u) samples of Q.

use super::axis::{axis_maximum, axis_maximum_regression, AxisMaximum, MAX_AXIS_SAMPLES};
use super::{InputBox, PolicyParams};

/// The input chosen, `Q` there, and how many axes had no maximum.
pub type AxialChoice = (Vec<f64>, f64, usize);

/// Eq. (12) on axis `i` through the point `p` (`p[i]` is 0 on entry and left
/// so): samples `Q(p + t_j e_i)` at the configured offsets (three, or `k`
/// for the stochastic axis maximum).
fn axis_through(
    q: &mut impl FnMut(&[f64]) -> f64,
    p: &mut [f64],
    i: usize,
    bounds: &InputBox,
    params: &PolicyParams,
    q_at_p: Option<f64>,
) -> AxisMaximum {
    let (lower, upper) = (bounds.lower()[i], bounds.upper()[i]);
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
    if params.axis_samples == 3 {
        // The paper's three samples: eq. (12) itself, nothing on the heap or
        // zeroed in the inner loop of every decision.
        let t = params.axis_points(lower, upper);
        let values = t.map(&mut sample);
        return axis_maximum(t, values, lower, upper);
    }
    let points = params.axis_sample_points(lower, upper);
    let t = points.as_slice();
    let mut values = [0.0; MAX_AXIS_SAMPLES];
    for (value, &tj) in values.iter_mut().zip(t) {
        *value = sample(tj);
    }
    axis_maximum_regression(
        t,
        &values[..t.len()],
        params.axis_sample_weights.as_deref(),
        lower,
        upper,
    )
}

/// Eq. (13), the Manhattan policy: axis `n` is maximised along the line
/// through the point built from axes `1..n-1`.
pub fn manhattan(
    q: &mut impl FnMut(&[f64]) -> f64,
    bounds: &InputBox,
    params: &PolicyParams,
) -> AxialChoice {
    let mut p = vec![0.0; bounds.dim()];
    let mut flat = 0;
    for i in 0..bounds.dim() {
        let m = axis_through(q, &mut p, i, bounds, params, None);
        flat += usize::from(m == AxisMaximum::NoMaximum);
        p[i] = m.choice();
    }
    let value = q(&p);
    (p, value, flat)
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

/// The axis maxima through 0, `argmax Q_{x,i}^{(0)}` for every axis, written
/// to `maxima`; returns how many axes had none. `Q(0)` is sampled once and
/// shared between the axes when 0 is one of the sample points.
fn axis_maxima_through_origin(
    q: &mut impl FnMut(&[f64]) -> f64,
    bounds: &InputBox,
    params: &PolicyParams,
    maxima: &mut [f64],
) -> usize {
    with_scratch(bounds.dim(), |p| {
        let q0 = params.axis_shares_zero().then(|| q(p));
        let mut flat = 0;
        for (i, m) in maxima.iter_mut().enumerate() {
            let axis = axis_through(q, p, i, bounds, params, q0);
            flat += usize::from(axis == AxisMaximum::NoMaximum);
            *m = axis.choice();
        }
        flat
    })
}

/// Eq. (14), the Convex Sum policy: `sum_i lambda_i e_i argmax Q_{x,i}^{(0)}`.
pub fn convex_sum(
    q: &mut impl FnMut(&[f64]) -> f64,
    bounds: &InputBox,
    params: &PolicyParams,
) -> AxialChoice {
    let d_u = bounds.dim();
    let mut u = vec![0.0; d_u];
    let flat = axis_maxima_through_origin(q, bounds, params, &mut u);
    for (i, m) in u.iter_mut().enumerate() {
        *m *= params.lambda(i, d_u);
    }
    let value = q(&u);
    (u, value, flat)
}

/// Eq. (15), the Axial Sum policy: Convex Sum, or the plain sum of the axis
/// maxima `sum_i e_i argmax Q_{x,i}^{(0)}` where that is strictly better.
pub fn axial_sum(
    q: &mut impl FnMut(&[f64]) -> f64,
    bounds: &InputBox,
    params: &PolicyParams,
) -> AxialChoice {
    let d_u = bounds.dim();
    let mut maxima = vec![0.0; d_u];
    let flat = axis_maxima_through_origin(q, bounds, params, &mut maxima);
    with_scratch(d_u, |convex| {
        for (i, (c, m)) in convex.iter_mut().zip(&maxima).enumerate() {
            *c = params.lambda(i, d_u) * m;
        }
        let q_convex = q(convex);
        let q_sum = q(&maxima);
        if q_convex >= q_sum || q_sum.is_nan() {
            maxima.copy_from_slice(convex);
            (maxima, q_convex, flat)
        } else {
            (maxima, q_sum, flat)
        }
    })
}

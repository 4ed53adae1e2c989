//! The three axial policies of Theorem 3.4: Manhattan (13), Convex Sum (14)
//! and Axial Sum (15). Each costs O(d_u) samples of Q.

use super::axis::{axis_maximum, AxisMaximum};
use super::{InputBox, PolicyParams};

/// The input chosen, `Q` there, and how many axes had no maximum.
pub type AxialChoice = (Vec<f64>, f64, usize);

/// Eq. (12) on axis `i` through the point `p` (`p[i]` is 0 on entry and left
/// so): samples `Q(p + t_j e_i)` at the three configured offsets.
fn axis_through(
    q: &mut dyn FnMut(&[f64]) -> f64,
    p: &mut [f64],
    i: usize,
    bounds: &InputBox,
    params: &PolicyParams,
    q_at_p: Option<f64>,
) -> AxisMaximum {
    let (lower, upper) = (bounds.lower()[i], bounds.upper()[i]);
    let t = params.axis_points(lower, upper);
    let base = p[i];
    let mut values = [0.0; 3];
    for (value, &tj) in values.iter_mut().zip(&t) {
        *value = match q_at_p {
            Some(v) if tj == 0.0 => v,
            _ => {
                p[i] = base + tj;
                q(p)
            }
        };
    }
    p[i] = base;
    axis_maximum(t, values, lower, upper)
}

/// Eq. (13), the Manhattan policy: axis `n` is maximised along the line
/// through the point built from axes `1..n-1`.
pub fn manhattan(
    q: &mut dyn FnMut(&[f64]) -> f64,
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

/// The axis maxima through 0, `argmax Q_{x,i}^{(0)}` for every axis, and how
/// many axes had none. `Q(0)` is sampled once and shared between the axes
/// when 0 is one of the sample points.
fn axis_maxima_through_origin(
    q: &mut dyn FnMut(&[f64]) -> f64,
    bounds: &InputBox,
    params: &PolicyParams,
) -> (Vec<f64>, usize) {
    let mut p = vec![0.0; bounds.dim()];
    let q0 = params.axis_sample_fractions.contains(&0.0).then(|| q(&p));
    let mut flat = 0;
    let maxima = (0..bounds.dim())
        .map(|i| {
            let m = axis_through(q, &mut p, i, bounds, params, q0);
            flat += usize::from(m == AxisMaximum::NoMaximum);
            m.choice()
        })
        .collect();
    (maxima, flat)
}

/// Eq. (14), the Convex Sum policy: `sum_i lambda_i e_i argmax Q_{x,i}^{(0)}`.
pub fn convex_sum(
    q: &mut dyn FnMut(&[f64]) -> f64,
    bounds: &InputBox,
    params: &PolicyParams,
) -> AxialChoice {
    let (mut u, flat) = axis_maxima_through_origin(q, bounds, params);
    let d_u = bounds.dim();
    for (i, m) in u.iter_mut().enumerate() {
        *m *= params.lambda(i, d_u);
    }
    let value = q(&u);
    (u, value, flat)
}

/// Eq. (15), the Axial Sum policy: Convex Sum, or the plain sum of the axis
/// maxima `sum_i e_i argmax Q_{x,i}^{(0)}` where that is strictly better.
pub fn axial_sum(
    q: &mut dyn FnMut(&[f64]) -> f64,
    bounds: &InputBox,
    params: &PolicyParams,
) -> AxialChoice {
    let (maxima, flat) = axis_maxima_through_origin(q, bounds, params);
    let d_u = bounds.dim();
    let convex: Vec<f64> = maxima
        .iter()
        .enumerate()
        .map(|(i, m)| params.lambda(i, d_u) * m)
        .collect();
    let q_convex = q(&convex);
    let q_sum = q(&maxima);
    if q_convex >= q_sum || q_sum.is_nan() {
        (convex, q_convex, flat)
    } else {
        (maxima, q_sum, flat)
    }
}

//! The grid baselines of Sec. 4: the Discrete greedy policy and HOOT as the
//! paper configured it. Both cost exponentially many samples in d_u.

use super::InputBox;

/// The best point of an equidistant grid with `points` values per axis over
/// `[lower_i, upper_i]`, and Q there. Ties keep the first point in
/// lexicographic order (the last axis varies fastest).
fn best_on_grid(
    q: &mut impl FnMut(&[f64]) -> f64,
    lower: &[f64],
    upper: &[f64],
    points: usize,
) -> (Vec<f64>, f64) {
    let d = lower.len();
    let value_at = |i: usize, k: usize| {
        if k + 1 == points {
            upper[i]
        } else {
            lower[i] + (upper[i] - lower[i]) * k as f64 / (points - 1) as f64
        }
    };
    let mut index = vec![0usize; d];
    let mut u: Vec<f64> = (0..d).map(|i| value_at(i, 0)).collect();
    let mut best = (u.clone(), f64::NAN);
    loop {
        let value = q(&u);
        if value > best.1 || best.1.is_nan() {
            best.0.copy_from_slice(&u);
            best.1 = value;
        }
        // Odometer step: the last axis varies fastest.
        let mut axis = d;
        loop {
            if axis == 0 {
                return best;
            }
            axis -= 1;
            index[axis] += 1;
            if index[axis] < points {
                u[axis] = value_at(axis, index[axis]);
                break;
            }
            index[axis] = 0;
            u[axis] = value_at(axis, 0);
        }
    }
}

/// The Discrete greedy policy: brute force over `points^d_u` grid inputs.
pub fn discrete(
    q: &mut impl FnMut(&[f64]) -> f64,
    bounds: &InputBox,
    points: usize,
) -> (Vec<f64>, f64) {
    best_on_grid(q, bounds.lower(), bounds.upper(), points)
}

/// HOOT as the paper configured it (SPEC section 1): `levels` grids of
/// `points` values per axis; each level spans one tenth of the previous
/// level's span, centred on the previous level's best input, clipped to U.
pub fn hoot(
    q: &mut impl FnMut(&[f64]) -> f64,
    bounds: &InputBox,
    points: usize,
    levels: usize,
) -> (Vec<f64>, f64) {
    let mut lower = bounds.lower().to_vec();
    let mut upper = bounds.upper().to_vec();
    let mut best = best_on_grid(q, &lower, &upper, points);
    for _ in 1..levels {
        for i in 0..bounds.dim() {
            let half_span = (upper[i] - lower[i]) / 20.0;
            lower[i] = (best.0[i] - half_span).max(bounds.lower()[i]);
            upper[i] = (best.0[i] + half_span).min(bounds.upper()[i]);
        }
        let level = best_on_grid(q, &lower, &upper, points);
        if level.1 > best.1 {
            best = level;
        }
    }
    best
}

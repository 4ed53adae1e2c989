//! The grid baselines of Sec. 4: the Discrete greedy policy and HOOT as the
//! paper configured it. Both cost exponentially many samples in d_u.
//!
//! A grid is asked of Q in blocks ([`QSamples::q_grid`]), so that a model
//! that answers a grid from one state faster than input by input can.

use super::{InputBox, QSamples};

/// The most inputs asked of Q in one block.
const BLOCK: usize = 4096;

/// The best point of an equidistant grid with `points` values per axis over
/// `[lower_i, upper_i]`, and Q there. Ties keep the first point in
/// lexicographic order (the last axis varies fastest).
fn best_on_grid(
    q: &mut impl QSamples,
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
    // The trailing axes `lead..` make one block of at most BLOCK inputs (a
    // last axis longer than that is cut in pieces); the leading axes step
    // through their values one by one, in order. Only the block's values
    // are kept, so memory stays within d BLOCK values however fine the grid.
    let mut lead = d - 1;
    while lead > 0
        && points
            .checked_pow((d - lead + 1) as u32)
            .is_some_and(|n| n <= BLOCK)
    {
        lead -= 1;
    }
    let piece = points.min(BLOCK);
    let middle: Vec<Vec<f64>> = (lead..d - 1)
        .map(|i| (0..points).map(|k| value_at(i, k)).collect())
        .collect();
    let mut index = vec![0usize; lead];
    let mut leading: Vec<f64> = (0..lead).map(|i| value_at(i, 0)).collect();
    let mut last = Vec::with_capacity(piece);
    let mut values = vec![0.0; points.pow((d - lead - 1) as u32) * piece];
    let mut best = (
        (0..d).map(|i| value_at(i, 0)).collect::<Vec<f64>>(),
        f64::NAN,
    );
    loop {
        for start in (0..points).step_by(piece) {
            last.clear();
            last.extend((start..(start + piece).min(points)).map(|k| value_at(d - 1, k)));
            let block: Vec<&[f64]> = leading
                .iter()
                .map(std::slice::from_ref)
                .chain(middle.iter().map(Vec::as_slice))
                .chain([&last[..]])
                .collect();
            let n = block.iter().map(|a| a.len()).product();
            q.q_grid(&block, &mut values[..n]);
            // The block's best input, from its place in the block.
            if let Some(mut rest) = first_better(&values[..n], best.1) {
                best.1 = values[rest];
                for (u, axis) in best.0.iter_mut().zip(&block).rev() {
                    *u = axis[rest % axis.len()];
                    rest /= axis.len();
                }
            }
        }
        // Odometer step over the leading axes.
        let mut axis = lead;
        loop {
            if axis == 0 {
                return best;
            }
            axis -= 1;
            index[axis] += 1;
            if index[axis] < points {
                leading[axis] = value_at(axis, index[axis]);
                break;
            }
            index[axis] = 0;
            leading[axis] = value_at(axis, 0);
        }
    }
}

/// Where the scan `if q > best || best.is_nan() { best = q }` over
/// `values` last takes a value, or `None` where it keeps `best`.
fn scan(values: &[f64], mut best: f64) -> Option<usize> {
    let mut last = None;
    for (k, &q) in values.iter().enumerate() {
        if q > best || best.is_nan() {
            best = q;
            last = Some(k);
        }
    }
    last
}

/// [`scan`] in four interleaved lanes that need not wait on each
/// comparison in turn: each lane keeps its largest value and where it first
/// is; the lanes' best, then the values past the last whole chunk, decide.
/// (A NaN never beats a value and anything beats a NaN, so the rare block
/// with no value above -inf is scanned.)
fn first_better(values: &[f64], best: f64) -> Option<usize> {
    let mut lanes = [(f64::NEG_INFINITY, 0usize); 4];
    let mut chunks = values.chunks_exact(4);
    for (c, chunk) in (&mut chunks).enumerate() {
        for (l, (lane, &v)) in lanes.iter_mut().zip(chunk).enumerate() {
            if v > lane.0 {
                *lane = (v, 4 * c + l);
            }
        }
    }
    // The first place of the lanes' largest value.
    let (mut max, mut at) = lanes[0];
    for &(v, k) in &lanes[1..] {
        if v > max || (v == max && k < at) {
            (max, at) = (v, k);
        }
    }
    let tail = values.len() - chunks.remainder().len();
    if let Some(k) = scan(chunks.remainder(), max) {
        (max, at) = (values[tail + k], tail + k);
    }
    if max == f64::NEG_INFINITY {
        return scan(values, best);
    }
    (max > best || best.is_nan()).then_some(at)
}

/// The Discrete greedy policy: brute force over `points^d_u` grid inputs.
pub fn discrete(q: &mut impl QSamples, bounds: &InputBox, points: usize) -> (Vec<f64>, f64) {
    best_on_grid(q, bounds.lower(), bounds.upper(), points)
}

/// HOOT as the paper configured it (SPEC section 1): `levels` grids of
/// `points` values per axis; each level spans one tenth of the previous
/// level's span, centred on the previous level's best input, clipped to U.
pub fn hoot(
    q: &mut impl QSamples,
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

#[cfg(test)]
mod tests {
    use super::{first_better, scan};
    use proptest::prelude::*;

    fn value() -> impl Strategy<Value = f64> {
        // Few distinct values, so ties, zeros of both signs and NaNs are common.
        prop_oneof![
            (-3i32..3).prop_map(f64::from),
            Just(-0.0),
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        #[test]
        fn first_better_is_the_scan(
            values in prop::collection::vec(value(), 1..20),
            best in value(),
        ) {
            prop_assert_eq!(first_better(&values, best), scan(&values, best));
        }
    }
}

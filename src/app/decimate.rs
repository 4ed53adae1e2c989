//! A plot draws a few points per pixel at most (issue 7, the frame budget):
//! a long series (a 100 s trajectory at 50 Hz, a Learner run of thousands
//! of iterations) is cut into buckets and each bucket keeps its lowest and
//! its highest point, in their order. The drawn envelope is the series',
//! and the work per frame no longer grows with the series' length.

/// Points per pixel of plot width kept by [`for_width`].
const POINTS_PER_PIXEL: f32 = 2.0;

/// At most `max_points` of `points` (at least 2 kept): a copy of the series
/// when it is that short, else the lowest and highest `y` of each of
/// `max_points / 2` equal buckets, in the series' order. `NaN` counts as
/// the highest (`f64::total_cmp`).
pub fn min_max(points: &[[f64; 2]], max_points: usize) -> Vec<[f64; 2]> {
    let max_points = max_points.max(2);
    let Some(size) = bucket_size(points.len(), max_points) else {
        return points.to_vec();
    };
    let mut kept = Vec::with_capacity(max_points);
    for bucket in points.chunks(size) {
        push_extremes(bucket, &mut kept);
    }
    kept
}

/// [`min_max`]'s bucket size for a series of `len` points, `None` when the
/// series is kept whole.
fn bucket_size(len: usize, max_points: usize) -> Option<usize> {
    (len > max_points).then(|| len.div_ceil(max_points / 2))
}

/// Pushes a bucket's lowest and highest point, in their order (one point
/// when they are the same).
fn push_extremes(bucket: &[[f64; 2]], kept: &mut Vec<[f64; 2]>) {
    let by_y = |a: &(usize, &[f64; 2]), b: &(usize, &[f64; 2])| a.1[1].total_cmp(&b.1[1]);
    let low = bucket.iter().enumerate().min_by(by_y).map_or(0, |(i, _)| i);
    let high = bucket.iter().enumerate().max_by(by_y).map_or(0, |(i, _)| i);
    kept.push(bucket[low.min(high)]);
    if low != high {
        kept.push(bucket[low.max(high)]);
    }
}

/// [`min_max`] of a series that grows at its end (a run being planned),
/// thinning again only what changed: while the bucket size stays the same,
/// the whole buckets keep their points and only the last is thinned again.
/// The points are [`min_max`]'s, bit for bit.
#[derive(Default)]
pub struct Growing {
    /// The series' length and the most points kept, at the last update.
    len: usize,
    max_points: usize,
    /// Whole buckets thinned so far, and the points they kept.
    whole: usize,
    whole_kept: usize,
    points: Vec<[f64; 2]>,
}

impl Growing {
    /// Whether the last update was of a series `len` long, thinned to
    /// `max_points`: then [`Self::update`] would change nothing.
    pub fn is_current(&self, len: usize, max_points: usize) -> bool {
        self.len == len && self.max_points == max_points.max(2)
    }

    /// [`min_max`] of `series`, which must be the last update's series
    /// with points added at its end (a shorter one starts afresh).
    pub fn update(&mut self, series: &[[f64; 2]], max_points: usize) -> &[[f64; 2]] {
        let max_points = max_points.max(2);
        let size = bucket_size(series.len(), max_points);
        if max_points != self.max_points
            || series.len() < self.len
            || size != bucket_size(self.len, self.max_points)
        {
            *self = Self {
                max_points,
                ..Self::default()
            };
        }
        self.len = series.len();
        let Some(size) = size else {
            self.points.clear();
            self.points.extend_from_slice(series);
            return &self.points;
        };
        self.points.truncate(self.whole_kept);
        for bucket in series[self.whole * size..].chunks(size) {
            push_extremes(bucket, &mut self.points);
            if bucket.len() == size {
                self.whole += 1;
                self.whole_kept = self.points.len();
            }
        }
        &self.points
    }
}

/// [`min_max`] for a plot `width_px` wide.
pub fn for_width(points: &[[f64; 2]], width_px: f32) -> Vec<[f64; 2]> {
    min_max(points, max_points(width_px))
}

/// The points [`for_width`] keeps at most for a plot `width_px` wide.
pub fn max_points(width_px: f32) -> usize {
    (POINTS_PER_PIXEL * width_px.max(1.0)).min(1e6) as usize
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn a_short_series_is_kept_whole() {
        let points: Vec<[f64; 2]> = (0..10).map(|i| [i as f64, (i * i) as f64]).collect();
        assert_eq!(min_max(&points, 10), points);
    }

    #[test]
    fn a_spike_survives() {
        let mut points: Vec<[f64; 2]> = (0..5000).map(|i| [i as f64, 0.0]).collect();
        points[2345][1] = 7.0;
        let kept = min_max(&points, 100);
        assert!(kept.len() <= 100);
        assert!(kept.contains(&[2345.0, 7.0]));
    }

    proptest! {
        #[test]
        fn a_growing_series_is_thinned_as_a_whole(
            ys in proptest::collection::vec(-1e3f64..1e3, 1..3000),
            cuts in proptest::collection::vec(0.0f64..1.0, 1..12),
            max_points in 2usize..300,
        ) {
            let points: Vec<[f64; 2]> = ys.iter().enumerate().map(|(i, &y)| [i as f64, y]).collect();
            let mut lens: Vec<usize> = cuts.iter().map(|c| (c * points.len() as f64) as usize).collect();
            lens.sort_unstable();
            lens.push(points.len());
            let mut growing = Growing::default();
            for len in lens {
                prop_assert_eq!(growing.update(&points[..len], max_points), &min_max(&points[..len], max_points)[..]);
            }
            prop_assert!(growing.is_current(points.len(), max_points));
            prop_assert!(!growing.is_current(points.len(), max_points + 1));
            // Replaced by a shorter series, or thinned for another width: afresh.
            prop_assert_eq!(growing.update(&points[..1], max_points), &points[..1]);
            prop_assert_eq!(growing.update(&points, max_points + 1), &min_max(&points, max_points + 1)[..]);
        }

        #[test]
        fn the_envelope_and_order_are_kept(
            ys in proptest::collection::vec(-1e3f64..1e3, 0..2000),
            max_points in 2usize..300,
        ) {
            let points: Vec<[f64; 2]> = ys.iter().enumerate().map(|(i, &y)| [i as f64, y]).collect();
            let kept = min_max(&points, max_points);
            prop_assert!(kept.len() <= max_points);
            // A subsequence of the series, in its order.
            prop_assert!(kept.windows(2).all(|w| w[0][0] < w[1][0]));
            prop_assert!(kept.iter().all(|p| points[p[0] as usize] == *p));
            // The same lowest and highest points.
            let range = |ps: &[[f64; 2]]| ps.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p[1]), b.max(p[1])));
            prop_assert_eq!(range(&kept), range(&points));
        }
    }
}

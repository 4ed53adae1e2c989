//! What the Cargo panel draws of a planned run, derived from its rows once
//! instead of every frame (issue 7, the frame budget). A baseline's plan to
//! the planner's 100 s cap is 5 000 rows, and each frame drew its load
//! trail (a sine and a cosine per row) and Fig. 6's eight series (each
//! collected from the rows and thinned to the plot's width) afresh.

use super::decimate;
use crate::system::cargo::{CargoSystem, INPUT_DIM, POSITION, SWING};
use crate::task::rollout::TrajectoryRow;
use egui_plot::PlotPoint;

/// Fig. 6's series, in this order: the position's x, y, z (m), the input's
/// x, y, z (m/s²) and the swing's psi, phi (degrees).
pub const SERIES: usize = 8;

/// Series `series`'s value at `row`; `None` where the row has none (the
/// start row has no input).
fn series_value(series: usize, row: &TrajectoryRow) -> Option<f64> {
    match series {
        0..=2 => Some(row.x[POSITION.start + series]),
        3..=5 => Some(row.u.as_ref()?[(series - 3).min(INPUT_DIM - 1)]),
        _ => Some(row.x[SWING.start + series - 6].to_degrees()),
    }
}

/// One series thinned for a plot, as the plot takes it.
#[derive(Default)]
struct Thinned {
    /// The thinning, brought up to date as the run's rows come in.
    growing: decimate::Growing,
    points: Vec<PlotPoint>,
}

/// A run's trail and Fig. 6 series, one entry per row derived so far.
#[derive(Default)]
pub struct RunCurves {
    /// The vehicle's world position per row, m.
    pub vehicle_m: Vec<[f64; 3]>,
    /// The load's world position per row, m.
    pub load_m: Vec<[f64; 3]>,
    /// The [`SERIES`], each `(t s, value)`.
    series: [Vec<[f64; 2]>; SERIES],
    thinned: [Thinned; SERIES],
}

impl RunCurves {
    /// Derives the rows of `rows` (the run's rows so far) not derived yet.
    /// A run whose rows were replaced must be [`Self::clear`]ed first.
    pub fn update(&mut self, system: &CargoSystem, rows: &[TrajectoryRow]) {
        if rows.len() < self.vehicle_m.len() {
            self.clear();
        }
        for row in &rows[self.vehicle_m.len()..] {
            let p = [
                row.x[POSITION.start],
                row.x[POSITION.start + 1],
                row.x[POSITION.start + 2],
            ];
            let r = system.load_offset_m(&row.x);
            self.vehicle_m.push(p);
            self.load_m.push([p[0] + r[0], p[1] + r[1], p[2] + r[2]]);
            for (k, series) in self.series.iter_mut().enumerate() {
                series.extend(series_value(k, row).map(|y| [row.t_s, y]));
            }
        }
    }

    /// Forgets every row (the run is planned again).
    pub fn clear(&mut self) {
        *self = Self::default();
    }

    /// The [`SERIES`] thinned for a plot `width_px` wide
    /// ([`decimate::for_width`]); a series is thinned again only when it
    /// grew (and then only its end, [`decimate::Growing`]) or the width
    /// changed.
    pub fn thinned(&mut self, width_px: f32) -> [&[PlotPoint]; SERIES] {
        let max_points = decimate::max_points(width_px);
        for (all, thinned) in self.series.iter().zip(&mut self.thinned) {
            if !thinned.growing.is_current(all.len(), max_points) {
                let kept = thinned.growing.update(all, max_points);
                thinned.points.clear();
                thinned
                    .points
                    .extend(kept.iter().copied().map(PlotPoint::from));
            }
        }
        std::array::from_fn(|k| self.thinned[k].points.as_slice())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::cargo::{CargoParams, STATE_DIM};

    fn row(t_s: f64, k: f64, with_input: bool) -> TrajectoryRow {
        let mut x = vec![0.0; STATE_DIM];
        x[POSITION.start] = k;
        x[SWING.start] = 0.01 * k;
        TrajectoryRow {
            t_s,
            x,
            u: with_input.then(|| vec![k, -k, 0.5 * k]),
        }
    }

    #[test]
    fn rows_are_derived_once_and_as_the_frame_did() {
        let system = CargoSystem::new(CargoParams::default()).unwrap();
        let rows: Vec<TrajectoryRow> = (0..500)
            .map(|i| row(0.02 * i as f64, i as f64 / 50.0, i > 0))
            .collect();
        let mut curves = RunCurves::default();
        curves.update(&system, &rows[..200]);
        curves.update(&system, &rows);
        assert_eq!(curves.vehicle_m.len(), 500);
        for (k, r) in rows.iter().enumerate() {
            let offset = system.load_offset_m(&r.x);
            let p = curves.vehicle_m[k];
            assert_eq!(p, [r.x[0], r.x[1], r.x[2]]);
            assert_eq!(
                curves.load_m[k],
                [p[0] + offset[0], p[1] + offset[1], p[2] + offset[2]]
            );
        }
        // The start row has no input: its series has one point fewer.
        assert_eq!(curves.series[0].len(), 500);
        assert_eq!(curves.series[3].len(), 499);
        assert_eq!(
            curves.series[6][10],
            [rows[10].t_s, rows[10].x[SWING.start].to_degrees()]
        );
        // Thinned to the width, and again when the series grows.
        let n = curves.thinned(100.0)[0].len();
        assert!(n <= decimate::max_points(100.0), "{n}");
        let more: Vec<TrajectoryRow> = (500..2000)
            .map(|i| row(0.02 * i as f64, 1e3, true))
            .collect();
        curves.update(&system, &[rows, more].concat());
        let last = *curves.thinned(100.0)[0].last().unwrap();
        assert_eq!((last.x, last.y), (0.02 * 1999.0, 1e3));
        curves.clear();
        assert!(curves.vehicle_m.is_empty() && curves.thinned(100.0)[0].is_empty());
    }
}

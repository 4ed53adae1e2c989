//! The paper's Fig. 2 for one quadratic of the Fig. 3 grid: the elliptic
//! level sets of Q over the input box, the exact optimum `u*`, each axial
//! policy's choice `h` and the samples of Q it took to get there, and the
//! numbers (gain ratio, dQ, du) of Table 2.

use super::palette::{policy_color, policy_label_ui, reference_color};
use crate::experiment::fig3::{Fig3Cell, FIG3_POLICIES};
use crate::policy::{InputBox, Policy};
use egui_plot::{Line, LineStyle, MarkerShape, Plot, PlotPoints, Points};
use rand::rngs::StdRng;
use rand::SeedableRng;

/// Level sets drawn between the best and the worst value in the box.
const LEVELS: usize = 8;
/// Points per level-set ellipse.
const ELLIPSE_POINTS: usize = 240;

/// Everything the Fig. 2 view draws, computed once per selected cell.
pub struct Fig2Data {
    /// The cell's quadratic and the policies' results.
    pub cell: Fig3Cell,
    /// Which quadratic of the grid it is, in words (its grid values and
    /// eccentricity).
    pub where_label: String,
    lower: [f64; 2],
    upper: [f64; 2],
    /// Level-set pieces inside the box.
    levels: Vec<Vec<[f64; 2]>>,
    /// The level set through `u = 0` (gain 0), inside the box.
    zero_level: Vec<Vec<[f64; 2]>>,
    /// The samples of Q each policy took, in [`FIG3_POLICIES`] order.
    samples: [Vec<[f64; 2]>; 3],
}

impl Fig2Data {
    /// Computes the view for `cell` over `bounds` (a two-input box).
    /// `where_label` says which quadratic of the grid it is.
    pub fn new(cell: &Fig3Cell, bounds: &InputBox, where_label: String) -> Self {
        let lower = [bounds.lower()[0], bounds.lower()[1]];
        let upper = [bounds.upper()[0], bounds.upper()[1]];
        let q = cell.quadratic;
        let top = q.value(&cell.optimum);
        // A concave function is smallest over a box at a corner.
        let bottom = [
            [lower[0], lower[1]],
            [lower[0], upper[1]],
            [upper[0], lower[1]],
            [upper[0], upper[1]],
        ]
        .iter()
        .map(|u| q.value(u))
        .fold(f64::INFINITY, f64::min);
        let mut levels = Vec::new();
        if top > bottom {
            for j in 1..=LEVELS {
                let t = j as f64 / LEVELS as f64;
                let level = top - (top - bottom) * t * t;
                levels.extend(clip_to_box(
                    &level_set(&|u| q.value(u), cell.optimum, level),
                    lower,
                    upper,
                ));
            }
        }
        let q0 = q.value(&[0.0, 0.0]);
        let zero_level = if top > q0 {
            clip_to_box(&level_set(&|u| q.value(u), cell.optimum, q0), lower, upper)
        } else {
            Vec::new()
        };
        // The samples each policy takes: the policy itself, watched.
        let samples = FIG3_POLICIES.map(|kind| {
            let mut seen = Vec::new();
            let mut rng = StdRng::seed_from_u64(0);
            Policy::new(kind).decide(
                &mut |u| {
                    seen.push([u[0], u[1]]);
                    q.value(u)
                },
                bounds,
                &mut rng,
            );
            seen
        });
        Self {
            cell: *cell,
            where_label,
            lower,
            upper,
            levels,
            zero_level,
            samples,
        }
    }

    /// Draws the level sets, the box, `u*` and each policy's samples and
    /// choice, `size` points large.
    pub fn plot_ui(&self, ui: &mut egui::Ui, size: egui::Vec2) {
        let text = ui.visuals().weak_text_color();
        let reference = reference_color(ui.visuals());
        let (lo, hi) = (self.lower, self.upper);
        let margin = 0.08 * (hi[0] - lo[0]).max(hi[1] - lo[1]);
        Plot::new("fig2_view")
            .width(size.x)
            .height(size.y)
            .data_aspect(1.0)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .allow_double_click_reset(false)
            .include_x(lo[0] - margin)
            .include_x(hi[0] + margin)
            .include_y(lo[1] - margin)
            .include_y(hi[1] + margin)
            .x_axis_label("u1")
            .y_axis_label("u2")
            .show(ui, |plot| {
                // No bands: egui_plot would draw a piece that is monotonic in
                // x as a band, which looks thinner than the other pieces.
                for piece in &self.levels {
                    plot.line(
                        Line::new("level sets of Q", PlotPoints::from(piece.clone()))
                            .color(text)
                            .allow_band(false)
                            .width(1.0),
                    );
                }
                for piece in &self.zero_level {
                    plot.line(
                        Line::new("Q = Q(0)", PlotPoints::from(piece.clone()))
                            .color(text)
                            .allow_band(false)
                            .width(1.5)
                            .style(LineStyle::dashed_loose()),
                    );
                }
                let corners = vec![
                    [lo[0], lo[1]],
                    [hi[0], lo[1]],
                    [hi[0], hi[1]],
                    [lo[0], hi[1]],
                    [lo[0], lo[1]],
                ];
                plot.line(
                    Line::new("input box U", PlotPoints::from(corners))
                        .color(reference)
                        .width(1.5),
                );
                for (k, kind) in FIG3_POLICIES.into_iter().enumerate() {
                    let color = policy_color(kind);
                    plot.add(
                        Points::new(kind.label(), PlotPoints::from(self.samples[k].clone()))
                            .shape(MarkerShape::Circle)
                            .filled(false)
                            .radius(4.0 + k as f32)
                            .color(color),
                    );
                    let h = self.cell.outcomes[k].u;
                    plot.add(
                        Points::new(kind.label(), PlotPoints::from(vec![h]))
                            .shape(MarkerShape::Square)
                            .filled(true)
                            .radius(5.0)
                            .color(color),
                    );
                }
                plot.add(
                    Points::new("u* (optimum)", PlotPoints::from(vec![self.cell.optimum]))
                        .shape(MarkerShape::Diamond)
                        .filled(true)
                        .radius(6.0)
                        .color(reference),
                );
            });
    }

    /// The numbers of the view: `u*`, and each policy's choice, gain ratio,
    /// dQ and du (Table 2's quantities for this one quadratic).
    pub fn numbers_ui(&self, ui: &mut egui::Ui) {
        let q = &self.cell.quadratic;
        ui.label(format!(
            "Q(u) = {:.2} u1² {:+.2} u1 u2 {:+.2} u2² {:+.2} u1 {:+.2} u2 {:+.2}",
            q.a, q.b, q.c, q.d, q.e, q.f
        ));
        ui.label(&self.where_label);
        let o = self.cell.optimum;
        ui.label(format!(
            "u* = ({:.3}, {:.3}), Q(u*) - Q(0) = {:.3}",
            o[0],
            o[1],
            q.value(&o) - q.value(&[0.0, 0.0])
        ));
        egui::Grid::new("fig2_numbers")
            .striped(true)
            .spacing([12.0, 4.0])
            .show(ui, |ui| {
                for head in ["policy", "h", "gain ratio", "dQ", "du", "samples"] {
                    ui.strong(head);
                }
                ui.end_row();
                for (k, kind) in FIG3_POLICIES.into_iter().enumerate() {
                    let out = self.cell.outcomes[k];
                    policy_label_ui(ui, kind);
                    ui.label(format!("({:.3}, {:.3})", out.u[0], out.u[1]));
                    ui.label(
                        out.gain_ratio
                            .map_or_else(|| "— (u* = 0)".to_owned(), |g| format!("{g:.3}")),
                    );
                    ui.label(format!("{:.3}", out.dq));
                    ui.label(format!("{:.3}", out.du));
                    ui.label(self.samples[k].len().to_string());
                    ui.end_row();
                }
            });
    }
}

/// The level set `{u : Q(u) = level}` around `inside`, where
/// `Q(inside) > level` and Q is concave: along each ray from `inside`, Q is
/// a concave parabola (fitted from three samples, as eq. 12 does on an axis),
/// and the level is crossed once.
fn level_set(q: &dyn Fn(&[f64]) -> f64, inside: [f64; 2], level: f64) -> Vec<[f64; 2]> {
    let q_in = q(&inside);
    (0..=ELLIPSE_POINTS)
        .filter_map(|k| {
            let angle = std::f64::consts::TAU * k as f64 / ELLIPSE_POINTS as f64;
            let (s, c) = angle.sin_cos();
            let at = |r: f64| q(&[inside[0] + r * c, inside[1] + r * s]);
            let curvature = 0.5 * (at(1.0) + at(-1.0)) - q_in;
            let slope = 0.5 * (at(1.0) - at(-1.0));
            if curvature >= 0.0 {
                return None;
            }
            // curvature r^2 + slope r + (q_in - level) = 0, the positive root.
            let disc = slope * slope - 4.0 * curvature * (q_in - level);
            let r = (-slope - disc.max(0.0).sqrt()) / (2.0 * curvature);
            (r.is_finite() && r >= 0.0).then(|| [inside[0] + r * c, inside[1] + r * s])
        })
        .collect()
}

/// The pieces of a polyline inside the box `[lower, upper]`, each segment
/// clipped at the box's edges (Liang-Barsky).
fn clip_to_box(line: &[[f64; 2]], lower: [f64; 2], upper: [f64; 2]) -> Vec<Vec<[f64; 2]>> {
    let mut pieces: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut current: Vec<[f64; 2]> = Vec::new();
    for pair in line.windows(2) {
        match clip_segment(pair[0], pair[1], lower, upper) {
            Some((a, b)) => {
                if current.last() != Some(&a) {
                    if current.len() >= 2 {
                        pieces.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(a);
                }
                current.push(b);
            }
            None => {
                if current.len() >= 2 {
                    pieces.push(std::mem::take(&mut current));
                }
                current.clear();
            }
        }
    }
    if current.len() >= 2 {
        pieces.push(current);
    }
    pieces
}

fn clip_segment(
    a: [f64; 2],
    b: [f64; 2],
    lower: [f64; 2],
    upper: [f64; 2],
) -> Option<([f64; 2], [f64; 2])> {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    let d = [b[0] - a[0], b[1] - a[1]];
    for i in 0..2 {
        for (p, q) in [(-d[i], a[i] - lower[i]), (d[i], upper[i] - a[i])] {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
    }
    let at = |t: f64| [a[0] + t * d[0], a[1] + t * d[1]];
    (t0 <= t1).then(|| (at(t0), at(t1)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::fig3::{evaluate, Fig3Params};

    #[test]
    fn level_set_points_lie_on_the_level() {
        let params = Fig3Params::default();
        let q = params.quadratic(-3.0, 0.4);
        let cell = evaluate(&q, &params.validate().unwrap()).unwrap();
        let level = q.value(&cell.optimum) - 10.0;
        let points = level_set(&|u| q.value(u), cell.optimum, level);
        assert_eq!(points.len(), ELLIPSE_POINTS + 1);
        for p in points {
            assert!((q.value(&p) - level).abs() < 1e-9 * level.abs().max(1.0));
        }
    }

    #[test]
    fn clipping_keeps_only_what_is_inside() {
        let line = [[-2.0, 0.0], [0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
        let pieces = clip_to_box(&line, [-1.0, -1.0], [1.0, 1.0]);
        assert_eq!(pieces, vec![vec![[-1.0, 0.0], [0.0, 0.0], [1.0, 0.0]]]);
    }

    #[test]
    fn the_view_records_each_policys_samples() {
        let params = Fig3Params::default();
        let bounds = params.validate().unwrap();
        let cell = evaluate(&params.quadratic(-3.0, 0.4), &bounds).unwrap();
        let data = Fig2Data::new(&cell, &bounds, String::new());
        for (k, samples) in data.samples.iter().enumerate() {
            assert!(samples.len() >= 4, "policy {k}: {samples:?}");
            assert!(samples.iter().all(|u| bounds.contains(u)));
        }
        assert!(!data.levels.is_empty());
    }
}

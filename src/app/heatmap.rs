//! A heat map widget: a grid of values in [0, 1] drawn as one texture with
//! the viridis colour map ([`crate::colormap`], as the CLI's PNGs), with axes,
//! tick labels, a title, hover and click; and the colour bar that goes with
//! it. Used for Fig. 3's four maps.

use crate::colormap::{viridis, NO_VALUE};
use egui::accesskit::Role;
use egui::{
    Align2, Color32, ColorImage, FontId, Pos2, Rect, Sense, Stroke, TextureHandle, Ui, Vec2,
};

/// Left margin for the y tick labels and the y axis label (points).
const LEFT_MARGIN: f32 = 52.0;
/// Bottom margin for the x tick labels and the x axis label.
const BOTTOM_MARGIN: f32 = 34.0;
/// Top margin for the title.
const TOP_MARGIN: f32 = 20.0;
/// Right margin, so the last tick label is not cut.
const RIGHT_MARGIN: f32 = 10.0;

/// The image of a `nx x ny` grid for a texture: `value(ix, iy)` in [0, 1]
/// through viridis, `None` in [`NO_VALUE`] white. Row 0 of the image is the
/// largest `iy`, so y grows upwards on screen.
pub fn grid_image(nx: usize, ny: usize, value: impl Fn(usize, usize) -> Option<f64>) -> ColorImage {
    let mut rgb = Vec::with_capacity(nx * ny * 3);
    for row in 0..ny {
        let iy = ny - 1 - row;
        for ix in 0..nx {
            rgb.extend_from_slice(&value(ix, iy).map_or(NO_VALUE, viridis));
        }
    }
    ColorImage::from_rgb([nx, ny], &rgb)
}

/// Up to about `count` round tick values (steps of 1, 2 or 5 times a power
/// of ten) within `[min, max]`.
pub fn nice_ticks(min: f64, max: f64, count: usize) -> Vec<f64> {
    ticks_with_steps(min, max, count, false)
}

/// Like [`nice_ticks`], for angles in degrees: steps of 15, 30, 45 or 90
/// degrees where the range allows.
pub fn degree_ticks(min: f64, max: f64, count: usize) -> Vec<f64> {
    ticks_with_steps(min, max, count, true)
}

fn ticks_with_steps(min: f64, max: f64, count: usize, degrees: bool) -> Vec<f64> {
    if !(min.is_finite() && max.is_finite()) || max <= min || count == 0 {
        return Vec::new();
    }
    let rough = (max - min) / count as f64;
    let power = 10f64.powf(rough.log10().floor());
    let steps: Vec<f64> = if degrees && (10.0..=90.0).contains(&rough) {
        vec![15.0, 30.0, 45.0, 90.0]
    } else {
        [1.0, 2.0, 5.0, 10.0].iter().map(|m| m * power).collect()
    };
    let step = steps
        .into_iter()
        .find(|&s| s >= rough)
        .unwrap_or(10.0 * power);
    let first = (min / step).ceil() as i64;
    let last = (max / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// A tick label: as few decimals as the tick step needs.
fn tick_label(value: f64, step: f64) -> String {
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10().floor()) as usize
    };
    let text = format!("{value:.decimals$}");
    // No "-0".
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        text.trim_start_matches('-').to_owned()
    } else {
        text
    }
}

/// One heat map: the grid's texture and how its axes read.
pub struct HeatMap<'a> {
    /// Drawn above the map.
    pub title: &'a str,
    /// The grid as a texture from [`grid_image`].
    pub texture: &'a TextureHandle,
    /// Grid cells along x and y.
    pub cells: [usize; 2],
    /// The x value of the first and last column (cell centres).
    pub x_range: [f64; 2],
    /// The y value of the first and last row (cell centres), as shown.
    pub y_range: [f64; 2],
    /// The x axis label, with its unit.
    pub x_label: &'a str,
    /// The y axis label, with its unit.
    pub y_label: &'a str,
    /// Whether y is an angle in degrees (ticks at multiples of 15 degrees).
    pub y_degrees: bool,
    /// A cell to outline (the one shown in the Fig. 2 view).
    pub marked: Option<[usize; 2]>,
    /// The accessible name of the map's picture (also how tests find it).
    pub accessible_name: String,
}

/// What happened to a heat map this frame.
pub struct HeatMapResponse {
    /// The picture's response (the area of the cells only).
    pub response: egui::Response,
    /// The cell under the pointer, `[ix, iy]`.
    pub hovered: Option<[usize; 2]>,
    /// The cell clicked this frame.
    pub clicked: Option<[usize; 2]>,
}

impl HeatMap<'_> {
    /// Draws the map in a `size` area (title, axes and margins included).
    pub fn ui(self, ui: &mut Ui, size: Vec2) -> HeatMapResponse {
        let (outer, _) = ui.allocate_exact_size(size, Sense::hover());
        let plot = Rect::from_min_max(
            outer.min + Vec2::new(LEFT_MARGIN, TOP_MARGIN),
            outer.max - Vec2::new(RIGHT_MARGIN, BOTTOM_MARGIN),
        );
        let id = ui.make_persistent_id(&self.accessible_name);
        let response = ui.interact(plot, id, Sense::click());
        let name = self.accessible_name.clone();
        response.widget_info(|| egui::WidgetInfo::labeled(Role::Image, true, &name));

        let [nx, ny] = self.cells;
        let cell_at = |pos: Pos2| -> Option<[usize; 2]> {
            if !plot.contains(pos) || nx == 0 || ny == 0 {
                return None;
            }
            let fx = (pos.x - plot.left()) / plot.width();
            let fy = (plot.bottom() - pos.y) / plot.height();
            let ix = ((fx * nx as f32) as usize).min(nx - 1);
            let iy = ((fy * ny as f32) as usize).min(ny - 1);
            Some([ix, iy])
        };
        let hovered = response.hover_pos().and_then(cell_at);
        let clicked = if response.clicked() {
            response.interact_pointer_pos().and_then(cell_at)
        } else {
            None
        };

        if ui.is_rect_visible(outer) {
            self.paint(ui, outer, plot);
        }
        HeatMapResponse {
            response,
            hovered,
            clicked,
        }
    }

    fn paint(&self, ui: &Ui, outer: Rect, plot: Rect) {
        let painter = ui.painter_at(outer.expand(2.0));
        let text_color = ui.visuals().text_color();
        let small = FontId::proportional(11.0);
        let uv = Rect::from_min_max(Pos2::ZERO, Pos2::new(1.0, 1.0));
        painter.image(self.texture.id(), plot, uv, Color32::WHITE);
        painter.rect_stroke(
            plot,
            0.0,
            Stroke::new(1.0, text_color),
            egui::StrokeKind::Outside,
        );
        painter.text(
            Pos2::new(plot.center().x, outer.top() + 2.0),
            Align2::CENTER_TOP,
            self.title,
            FontId::proportional(13.0),
            ui.visuals().strong_text_color(),
        );

        let [nx, ny] = self.cells;
        // Cell centres run from x_range[0] to x_range[1]; the picture spans
        // half a cell more on each side.
        let span = |range: [f64; 2], n: usize| {
            let half = if n > 1 {
                0.5 * (range[1] - range[0]) / (n - 1) as f64
            } else {
                0.5
            };
            [range[0] - half, range[1] + half]
        };
        let xs = span(self.x_range, nx);
        let ys = span(self.y_range, ny);
        let to_x = |x: f64| plot.left() + ((x - xs[0]) / (xs[1] - xs[0])) as f32 * plot.width();
        let to_y = |y: f64| plot.bottom() - ((y - ys[0]) / (ys[1] - ys[0])) as f32 * plot.height();

        let tick = Stroke::new(1.0, text_color);
        let x_ticks = nice_ticks(
            self.x_range[0],
            self.x_range[1],
            (plot.width() / 60.0).max(2.0) as usize,
        );
        let x_step = x_ticks
            .get(1)
            .zip(x_ticks.first())
            .map_or(1.0, |(b, a)| b - a);
        for &x in &x_ticks {
            let px = to_x(x);
            painter.line_segment(
                [
                    Pos2::new(px, plot.bottom()),
                    Pos2::new(px, plot.bottom() + 4.0),
                ],
                tick,
            );
            painter.text(
                Pos2::new(px, plot.bottom() + 5.0),
                Align2::CENTER_TOP,
                tick_label(x, x_step),
                small.clone(),
                text_color,
            );
        }
        painter.text(
            Pos2::new(plot.center().x, outer.bottom() - 1.0),
            Align2::CENTER_BOTTOM,
            self.x_label,
            small.clone(),
            text_color,
        );
        let y_count = (plot.height() / 28.0).max(2.0) as usize;
        let y_ticks = if self.y_degrees {
            degree_ticks(self.y_range[0], self.y_range[1], y_count)
        } else {
            nice_ticks(self.y_range[0], self.y_range[1], y_count)
        };
        let y_step = y_ticks
            .get(1)
            .zip(y_ticks.first())
            .map_or(1.0, |(b, a)| b - a);
        for &y in &y_ticks {
            let py = to_y(y);
            painter.line_segment(
                [Pos2::new(plot.left() - 4.0, py), Pos2::new(plot.left(), py)],
                tick,
            );
            painter.text(
                Pos2::new(plot.left() - 5.0, py),
                Align2::RIGHT_CENTER,
                tick_label(y, y_step),
                small.clone(),
                text_color,
            );
        }
        let galley = painter.layout_no_wrap(self.y_label.to_owned(), small, text_color);
        let label_pos = Pos2::new(outer.left() + 1.0, plot.center().y + 0.5 * galley.size().x);
        painter.add(
            egui::epaint::TextShape::new(label_pos, galley, text_color)
                .with_angle(-std::f32::consts::FRAC_PI_2),
        );

        if let Some([ix, iy]) = self.marked {
            if ix < nx && iy < ny {
                let w = plot.width() / nx as f32;
                let h = plot.height() / ny as f32;
                let cell = Rect::from_min_size(
                    Pos2::new(
                        plot.left() + ix as f32 * w,
                        plot.bottom() - (iy + 1) as f32 * h,
                    ),
                    Vec2::new(w, h),
                )
                .expand(3.0);
                painter.rect_stroke(
                    cell,
                    0.0,
                    Stroke::new(2.0, Color32::WHITE),
                    egui::StrokeKind::Outside,
                );
                painter.rect_stroke(
                    cell.expand(2.0),
                    0.0,
                    Stroke::new(1.5, Color32::BLACK),
                    egui::StrokeKind::Outside,
                );
            }
        }
    }
}

/// A vertical colour bar for values 0 to 1 (viridis), with ticks, and the
/// "no maximum" white swatch below it.
pub fn colour_bar_ui(ui: &mut Ui, height: f32, label: &str) {
    let width = 70.0;
    let (outer, _) = ui.allocate_exact_size(Vec2::new(width, height), Sense::hover());
    if !ui.is_rect_visible(outer) {
        return;
    }
    let painter = ui.painter_at(outer);
    let text_color = ui.visuals().text_color();
    let small = FontId::proportional(11.0);
    let bar = Rect::from_min_max(
        Pos2::new(outer.left() + 4.0, outer.top() + TOP_MARGIN),
        Pos2::new(outer.left() + 20.0, outer.bottom() - BOTTOM_MARGIN - 24.0),
    );
    let steps = 64;
    for k in 0..steps {
        let t0 = k as f32 / steps as f32;
        let t1 = (k + 1) as f32 / steps as f32;
        let [r, g, b] = viridis(f64::from(t0 + t1) * 0.5);
        let rect = Rect::from_min_max(
            Pos2::new(bar.left(), bar.bottom() - t1 * bar.height()),
            Pos2::new(bar.right(), bar.bottom() - t0 * bar.height() + 0.5),
        );
        painter.rect_filled(rect, 0.0, Color32::from_rgb(r, g, b));
    }
    painter.rect_stroke(
        bar,
        0.0,
        Stroke::new(1.0, text_color),
        egui::StrokeKind::Outside,
    );
    for t in [0.0, 0.25, 0.5, 0.75, 1.0] {
        let y = bar.bottom() - t * bar.height();
        painter.line_segment(
            [Pos2::new(bar.right(), y), Pos2::new(bar.right() + 4.0, y)],
            Stroke::new(1.0, text_color),
        );
        painter.text(
            Pos2::new(bar.right() + 6.0, y),
            Align2::LEFT_CENTER,
            format!("{t:.2}"),
            small.clone(),
            text_color,
        );
    }
    painter.text(
        Pos2::new(bar.left(), outer.top() + 2.0),
        Align2::LEFT_TOP,
        label,
        small.clone(),
        text_color,
    );
    let swatch = Rect::from_min_size(
        Pos2::new(bar.left(), bar.bottom() + 12.0),
        Vec2::new(16.0, 12.0),
    );
    let [r, g, b] = NO_VALUE;
    painter.rect_filled(swatch, 0.0, Color32::from_rgb(r, g, b));
    painter.rect_stroke(
        swatch,
        0.0,
        Stroke::new(1.0, text_color),
        egui::StrokeKind::Outside,
    );
    painter.text(
        Pos2::new(swatch.right() + 4.0, swatch.center().y),
        Align2::LEFT_CENTER,
        "no max.",
        small,
        text_color,
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_inside() {
        assert_eq!(nice_ticks(-8.0, 8.0, 4), vec![-5.0, 0.0, 5.0]);
        assert_eq!(nice_ticks(-90.0, 90.0, 6), vec![-50.0, 0.0, 50.0]);
        let ticks = nice_ticks(0.0, 0.99, 5);
        assert_eq!(ticks.len(), 5);
        for (t, want) in ticks.iter().zip([0.0, 0.2, 0.4, 0.6, 0.8]) {
            assert!((t - want).abs() < 1e-12, "{ticks:?}");
        }
        assert_eq!(
            degree_ticks(-90.0, 90.0, 6),
            vec![-90.0, -60.0, -30.0, 0.0, 30.0, 60.0, 90.0]
        );
        assert!(nice_ticks(1.0, 1.0, 4).is_empty());
        assert!(nice_ticks(f64::NAN, 1.0, 4).is_empty());
    }

    #[test]
    fn tick_labels_have_the_decimals_the_step_needs() {
        assert_eq!(tick_label(0.5, 0.1), "0.5");
        assert_eq!(tick_label(-0.0, 1.0), "0");
        assert_eq!(tick_label(40.0, 20.0), "40");
    }

    #[test]
    fn the_image_puts_the_largest_y_on_top() {
        let image = grid_image(
            2,
            3,
            |ix, iy| if ix == 0 && iy == 2 { None } else { Some(0.0) },
        );
        assert_eq!(image.size, [2, 3]);
        let [r, g, b] = NO_VALUE;
        assert_eq!(image.pixels[0], Color32::from_rgb(r, g, b));
        assert_ne!(image.pixels[4], Color32::from_rgb(r, g, b));
    }
}

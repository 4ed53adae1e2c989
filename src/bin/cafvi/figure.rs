//! PNG heat maps with a title, labelled axes and a colour bar, drawn into an
//! RGB raster with an 8x8 bitmap font.

use cafvi_lab::colormap::{viridis, NO_VALUE};
use font8x8::legacy::BASIC_LEGACY;
use std::path::Path;

/// An RGB raster.
struct Canvas {
    width: usize,
    height: usize,
    pixels: Vec<u8>,
}

impl Canvas {
    fn new(width: usize, height: usize) -> Self {
        Self {
            width,
            height,
            pixels: vec![255; width * height * 3],
        }
    }

    fn set(&mut self, x: usize, y: usize, rgb: [u8; 3]) {
        if x < self.width && y < self.height {
            let i = (y * self.width + x) * 3;
            self.pixels[i..i + 3].copy_from_slice(&rgb);
        }
    }

    fn rect(&mut self, x0: usize, y0: usize, w: usize, h: usize, rgb: [u8; 3]) {
        for y in y0..y0 + h {
            for x in x0..x0 + w {
                self.set(x, y, rgb);
            }
        }
    }

    /// Draws ASCII `text` with its top-left corner at `(x, y)`.
    fn text(&mut self, x: usize, y: usize, text: &str) {
        for (k, ch) in text.chars().enumerate() {
            let glyph = BASIC_LEGACY[(ch as usize).min(127)];
            for (row, bits) in glyph.iter().enumerate() {
                for col in 0..8 {
                    if bits >> col & 1 == 1 {
                        self.set(x + 8 * k + col, y + row, [0, 0, 0]);
                    }
                }
            }
        }
    }

    fn text_width(text: &str) -> usize {
        8 * text.chars().count()
    }
}

/// What a heat map shows: `values[iy * nx + ix]` in `[0, 1]` (or `None`),
/// drawn with y increasing upwards.
pub struct HeatMap<'a> {
    /// The title above the plot.
    pub title: &'a str,
    /// The x axis label.
    pub x_label: &'a str,
    /// The y axis label.
    pub y_label: &'a str,
    /// `(min, max)` of x.
    pub x_range: (f64, f64),
    /// `(min, max)` of y.
    pub y_range: (f64, f64),
    /// Columns.
    pub nx: usize,
    /// Rows.
    pub ny: usize,
    /// Row-major values.
    pub values: &'a [Option<f64>],
}

const CELL_PX: usize = 3;
const LEFT: usize = 80;
const TOP: usize = 40;
const BOTTOM: usize = 56;
const RIGHT: usize = 110;

/// Writes the heat map as a PNG file.
pub fn write_heat_map(map: &HeatMap, path: &Path) -> Result<(), String> {
    let (pw, ph) = (map.nx * CELL_PX, map.ny * CELL_PX);
    let mut canvas = Canvas::new(LEFT + pw + RIGHT, TOP + ph + BOTTOM);
    for iy in 0..map.ny {
        for ix in 0..map.nx {
            let rgb = map.values[iy * map.nx + ix].map_or(NO_VALUE, viridis);
            let y = TOP + (map.ny - 1 - iy) * CELL_PX;
            canvas.rect(LEFT + ix * CELL_PX, y, CELL_PX, CELL_PX, rgb);
        }
    }
    // Frame.
    let black = [0, 0, 0];
    canvas.rect(LEFT - 1, TOP - 1, pw + 2, 1, black);
    canvas.rect(LEFT - 1, TOP + ph, pw + 2, 1, black);
    canvas.rect(LEFT - 1, TOP - 1, 1, ph + 2, black);
    canvas.rect(LEFT + pw, TOP - 1, 1, ph + 2, black);
    // Ticks: five per axis.
    for k in 0..5 {
        let f = k as f64 / 4.0;
        let x = LEFT + (f * (pw - 1) as f64) as usize;
        canvas.rect(x, TOP + ph, 1, 5, black);
        let label = tick(map.x_range.0 + f * (map.x_range.1 - map.x_range.0));
        canvas.text(
            x.saturating_sub(Canvas::text_width(&label) / 2),
            TOP + ph + 8,
            &label,
        );
        let y = TOP + ph - 1 - (f * (ph - 1) as f64) as usize;
        canvas.rect(LEFT - 5, y, 5, 1, black);
        let label = tick(map.y_range.0 + f * (map.y_range.1 - map.y_range.0));
        canvas.text(
            LEFT - 8 - Canvas::text_width(&label),
            y.saturating_sub(4),
            &label,
        );
    }
    let x_label_at = LEFT + pw / 2 - Canvas::text_width(map.x_label) / 2;
    canvas.text(x_label_at, TOP + ph + 28, map.x_label);
    canvas.text(8, TOP.saturating_sub(16), map.y_label);
    canvas.text(LEFT, 10, map.title);
    // Colour bar, 0 at the bottom, 1 at the top.
    let bar_x = LEFT + pw + 24;
    for y in 0..ph {
        let t = 1.0 - y as f64 / (ph - 1) as f64;
        canvas.rect(bar_x, TOP + y, 18, 1, viridis(t));
    }
    for k in 0..5 {
        let t = k as f64 / 4.0;
        let y = TOP + ph - 1 - (t * (ph - 1) as f64) as usize;
        canvas.rect(bar_x + 18, y, 4, 1, black);
        canvas.text(bar_x + 26, y.saturating_sub(4), &format!("{t:.2}"));
    }
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut encoder = png::Encoder::new(
        std::io::BufWriter::new(file),
        canvas.width as u32,
        canvas.height as u32,
    );
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder
        .write_header()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    writer
        .write_image_data(&canvas.pixels)
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// A short tick label.
fn tick(v: f64) -> String {
    if v.abs() >= 10.0 || v == v.round() {
        format!("{v:.0}")
    } else {
        format!("{v:.2}")
    }
}

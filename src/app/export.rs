//! Export from any panel: a [`Table`] as CSV or JSON, a rectangle of the
//! screen (a plot, a heat map, an animation frame) as PNG. In the browser a
//! download; natively a file in `cafvi-exports/` under the working directory
//! (or `$CAFVI_EXPORT_DIR`), with its path shown. Panels call
//! [`table_buttons_ui`] and [`png_button_ui`]; the shell shows [`status`].

use crate::table::Table;
use egui::{ColorImage, Rect};

/// How long the shell shows where the last export went, in s.
pub const STATUS_SHOWN_S: f64 = 8.0;

const STATUS_ID: &str = "cafvi-lab export status";

/// What the last export did and when (egui time, s), for the shell.
pub fn status(ctx: &egui::Context) -> Option<(f64, String)> {
    ctx.data(|data| data.get_temp(egui::Id::unique(STATUS_ID)))
}

fn set_status(ctx: &egui::Context, message: String) {
    let now = ctx.input(|i| i.time);
    ctx.data_mut(|data| data.insert_temp(egui::Id::unique(STATUS_ID), (now, message)));
    ctx.request_repaint();
}

/// `cafvi-<name>.<ext>`, with anything but ASCII letters, digits, `-` and
/// `_` in `name` replaced by `-`.
pub fn file_name(name: &str, ext: &str) -> String {
    let stem: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect();
    format!("cafvi-{stem}.{ext}")
}

/// Two small buttons, "CSV" and "JSON", that export the table `make`
/// builds (only when clicked) under `name` (`learning-curve`).
pub fn table_buttons_ui(ui: &mut egui::Ui, name: &str, make: impl FnOnce() -> Table) {
    let csv = ui
        .small_button("CSV")
        .on_hover_text(format!("Save {name} as CSV"));
    let json = ui
        .small_button("JSON")
        .on_hover_text(format!("Save {name} as JSON"));
    if csv.clicked() || json.clicked() {
        let table = make();
        let (ext, mime, text) = if csv.clicked() {
            ("csv", "text/csv", table.to_csv())
        } else {
            ("json", "application/json", table.to_json())
        };
        save(ui.ctx(), &file_name(name, ext), mime, text.into_bytes());
    }
}

/// A small "PNG" button that saves what is drawn in `rect` (points) this
/// frame, as the next frame's screenshot cut to `rect`.
pub fn png_button_ui(ui: &mut egui::Ui, name: &str, rect: Rect) {
    if ui
        .small_button("PNG")
        .on_hover_text(format!("Save {name} as a PNG picture"))
        .clicked()
    {
        request_png(ui.ctx(), name, rect);
    }
}

/// Asks for a screenshot and saves `rect` of it as `name`'s PNG.
pub fn request_png(ctx: &egui::Context, name: &str, rect: Rect) {
    let file = file_name(name, "png");
    let ctx_later = ctx.clone();
    let pixels_per_point = ctx.pixels_per_point();
    ctx.request_screenshot(
        move |image| match crop_png(&image, rect, pixels_per_point) {
            Ok(bytes) => save(&ctx_later, &file, "image/png", bytes),
            Err(reason) => set_status(&ctx_later, format!("PNG not saved: {reason}")),
        },
    );
}

/// Cuts `rect` (points) out of a screenshot and encodes it as PNG (RGBA).
///
/// # Errors
/// A reason when `rect` lies outside the image or the encoder fails.
pub fn crop_png(image: &ColorImage, rect: Rect, pixels_per_point: f32) -> Result<Vec<u8>, String> {
    let [w, h] = image.size;
    let px = |v: f32, max: usize| ((v * pixels_per_point).round().max(0.0) as usize).min(max);
    let (x0, x1) = (px(rect.min.x, w), px(rect.max.x, w));
    let (y0, y1) = (px(rect.min.y, h), px(rect.max.y, h));
    if x1 <= x0 || y1 <= y0 {
        return Err("the picture is outside the window".to_owned());
    }
    let mut rgba = Vec::with_capacity((x1 - x0) * (y1 - y0) * 4);
    for y in y0..y1 {
        for pixel in &image.pixels[y * w + x0..y * w + x1] {
            rgba.extend_from_slice(&pixel.to_srgba_unmultiplied());
        }
    }
    let mut bytes = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut bytes, (x1 - x0) as u32, (y1 - y0) as u32);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
        writer.write_image_data(&rgba).map_err(|e| e.to_string())?;
    }
    Ok(bytes)
}

/// Saves `bytes` as `file` and says where, in [`status`].
pub fn save(ctx: &egui::Context, file: &str, mime: &str, bytes: Vec<u8>) {
    let message = match write(file, mime, &bytes) {
        Ok(place) => format!("Saved {place}"),
        Err(reason) => format!("{file} not saved: {reason}"),
    };
    log::info!("{message}");
    set_status(ctx, message);
}

/// The browser: a download of a Blob through a temporary link.
#[cfg(target_arch = "wasm32")]
fn write(file: &str, mime: &str, bytes: &[u8]) -> Result<String, String> {
    use wasm_bindgen::JsCast as _;
    let fail = |e: wasm_bindgen::JsValue| format!("{e:?}");
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob =
        web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options).map_err(fail)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(fail)?;
    let anchor = document
        .create_element("a")
        .map_err(fail)?
        .dyn_into::<web_sys::HtmlAnchorElement>()
        .map_err(|_| "not an anchor".to_owned())?;
    anchor.set_href(&url);
    anchor.set_download(file);
    anchor.click();
    web_sys::Url::revoke_object_url(&url).map_err(fail)?;
    Ok(format!("{file} (a download)"))
}

/// Natively: `cafvi-exports/<file>` under the working directory, or under
/// `$CAFVI_EXPORT_DIR`.
#[cfg(not(target_arch = "wasm32"))]
fn write(file: &str, _mime: &str, bytes: &[u8]) -> Result<String, String> {
    let dir = match std::env::var_os("CAFVI_EXPORT_DIR") {
        Some(dir) => std::path::PathBuf::from(dir),
        None => std::env::current_dir()
            .map_err(|e| e.to_string())?
            .join("cafvi-exports"),
    };
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join(file);
    std::fs::write(&path, bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path.display().to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_names_are_safe() {
        assert_eq!(
            file_name("Learning curve", "csv"),
            "cafvi-learning-curve.csv"
        );
        assert_eq!(file_name("../x", "png"), "cafvi----x.png");
    }

    #[test]
    fn a_crop_is_the_rect_in_pixels() {
        let mut image = ColorImage::filled([4, 3], egui::Color32::BLACK);
        image.pixels[4 + 1] = egui::Color32::WHITE;
        let rect = Rect::from_min_max(egui::pos2(0.5, 0.5), egui::pos2(1.0, 1.0));
        let png = crop_png(&image, rect, 2.0).unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(png));
        let mut reader = decoder.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (1, 1));
        assert_eq!(&buf[..4], &[255, 255, 255, 255]);
        let outside = Rect::from_min_max(egui::pos2(10.0, 10.0), egui::pos2(20.0, 20.0));
        assert!(crop_png(&image, outside, 1.0).is_err());
    }
}

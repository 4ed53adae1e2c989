//! Small labelled number fields for the Learner and Cargo delivery panels.
//!
//! The fields do not clamp: a person may type any number (a negative dt,
//! gamma = 1, a huge n_s) and the core's `validate()` refuses it with its
//! reason, which the panel shows. Typing `nan` or `inf` reaches the core as
//! a non-finite value, refused the same way.

use egui::{DragValue, Ui};

/// A labelled `f64` field; `speed` is the change per dragged point. Returns
/// whether the value changed.
pub fn f64_field_ui(ui: &mut Ui, label: &str, value: &mut f64, speed: f64) -> bool {
    ui.horizontal(|ui| {
        let name = ui.label(label);
        ui.add(
            DragValue::new(value)
                .speed(speed)
                .max_decimals(6)
                .clamp_existing_to_range(false),
        )
        .labelled_by(name.id)
        .changed()
    })
    .inner
}

/// A labelled `f64` field shown in scientific notation (for small tolerances).
pub fn sci_field_ui(ui: &mut Ui, label: &str, value: &mut f64) -> bool {
    ui.horizontal(|ui| {
        let name = ui.label(label);
        ui.add(
            DragValue::new(value)
                .speed(0.0)
                .custom_formatter(|v, _| format!("{v:.2e}"))
                .clamp_existing_to_range(false),
        )
        .labelled_by(name.id)
        .changed()
    })
    .inner
}

/// A labelled `usize` field.
pub fn usize_field_ui(ui: &mut Ui, label: &str, value: &mut usize, speed: f64) -> bool {
    ui.horizontal(|ui| {
        let name = ui.label(label);
        ui.add(DragValue::new(value).speed(speed))
            .labelled_by(name.id)
            .changed()
    })
    .inner
}

/// A labelled `u64` field (seeds).
pub fn u64_field_ui(ui: &mut Ui, label: &str, value: &mut u64) -> bool {
    ui.horizontal(|ui| {
        let name = ui.label(label);
        ui.add(DragValue::new(value).speed(0.2))
            .labelled_by(name.id)
            .changed()
    })
    .inner
}

/// A refusal, shown where a person sees it: in the theme's error colour,
/// prefixed so that tests and people can find it.
pub fn refusal_ui(ui: &mut Ui, reason: &str) {
    ui.colored_label(ui.visuals().error_fg_color, format!("Refused: {reason}"));
}

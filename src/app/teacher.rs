//! Teacher mode (`#policies?teacher=1`): the panels hide their advanced
//! controls, leaving the paper's main parameters. The shell sets the flag
//! each frame; a panel asks [`advanced_ui`] to draw what a class can skip.

const TEACHER_ID: &str = "cafvi-lab teacher mode";

/// Sets teacher mode for this frame's panels.
pub fn set(ctx: &egui::Context, on: bool) {
    super::frame_values::set(ctx, TEACHER_ID, on);
}

/// Whether teacher mode is on.
pub fn is_on(ctx: &egui::Context) -> bool {
    super::frame_values::get(ctx, TEACHER_ID).unwrap_or(false)
}

/// Draws `add` (advanced controls) unless teacher mode is on.
pub fn advanced_ui(ui: &mut egui::Ui, add: impl FnOnce(&mut egui::Ui)) {
    if !is_on(ui.ctx()) {
        add(ui);
    }
}

/// A weak line saying what teacher mode hides, where it hides something.
pub fn hidden_note_ui(ui: &mut egui::Ui) {
    if is_on(ui.ctx()) {
        ui.weak("Teacher mode: advanced controls hidden (Help turns it off).");
    }
}

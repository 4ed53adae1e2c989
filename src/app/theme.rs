//! The dark/light switch.

use serde::{Deserialize, Serialize};

/// The lab's colour scheme. Chosen by the person, never by the system, so
/// that screenshots and snapshot tests do not depend on the machine.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum ThemeChoice {
    /// Light text on a dark background.
    #[default]
    Dark,
    /// Dark text on a light background.
    Light,
}

impl ThemeChoice {
    /// The matching egui theme.
    pub fn egui_theme(self) -> egui::Theme {
        match self {
            Self::Dark => egui::Theme::Dark,
            Self::Light => egui::Theme::Light,
        }
    }

    /// Makes this scheme the one shown, with body text a little stronger
    /// than egui's default grey, which reads faintly on long paragraphs.
    pub fn apply(self, ctx: &egui::Context) {
        ctx.style_mut_of(egui::Theme::Dark, |style| {
            style.visuals.widgets.noninteractive.fg_stroke.color = egui::Color32::from_gray(200);
        });
        ctx.style_mut_of(egui::Theme::Light, |style| {
            style.visuals.widgets.noninteractive.fg_stroke.color = egui::Color32::from_gray(40);
        });
        ctx.set_theme(self.egui_theme());
    }
}

/// Two buttons, "Dark" and "Light"; the chosen one is highlighted. (Plain
/// words: the bundled fonts have no sun or moon glyph.)
pub fn theme_switch_ui(ui: &mut egui::Ui, theme: &mut ThemeChoice) {
    ui.selectable_value(theme, ThemeChoice::Dark, "Dark")
        .on_hover_text("Dark colour scheme");
    ui.selectable_value(theme, ThemeChoice::Light, "Light")
        .on_hover_text("Light colour scheme");
}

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
}

/// Two buttons, "🌙 Dark" and "☀ Light"; the chosen one is highlighted.
pub fn theme_switch_ui(ui: &mut egui::Ui, theme: &mut ThemeChoice) {
    ui.selectable_value(theme, ThemeChoice::Dark, "🌙 Dark")
        .on_hover_text("Dark colour scheme");
    ui.selectable_value(theme, ThemeChoice::Light, "☀ Light")
        .on_hover_text("Light colour scheme");
}

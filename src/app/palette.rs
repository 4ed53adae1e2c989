//! The lab's colours for the policies: one colour per policy, the same in
//! every panel, from the Okabe-Ito palette (distinguishable with the common
//! colour-vision deficiencies). Heat maps use [`crate::colormap::viridis`]
//! instead, as the CLI's PNGs do.

use crate::policy::PolicyKind;
use egui::Color32;

/// Okabe-Ito orange.
pub const ORANGE: Color32 = Color32::from_rgb(0xE6, 0x9F, 0x00);
/// Okabe-Ito sky blue.
pub const SKY_BLUE: Color32 = Color32::from_rgb(0x56, 0xB4, 0xE9);
/// Okabe-Ito bluish green.
pub const BLUISH_GREEN: Color32 = Color32::from_rgb(0x00, 0x9E, 0x73);
/// Okabe-Ito yellow (pale: avoid on a light background).
pub const YELLOW: Color32 = Color32::from_rgb(0xF0, 0xE4, 0x42);
/// Okabe-Ito blue.
pub const BLUE: Color32 = Color32::from_rgb(0x00, 0x72, 0xB2);
/// Okabe-Ito vermillion.
pub const VERMILLION: Color32 = Color32::from_rgb(0xD5, 0x5E, 0x00);
/// Okabe-Ito reddish purple.
pub const REDDISH_PURPLE: Color32 = Color32::from_rgb(0xCC, 0x79, 0xA7);

/// The colour of a policy in every plot, marker and legend of the lab.
pub fn policy_color(kind: PolicyKind) -> Color32 {
    match kind {
        PolicyKind::Manhattan => VERMILLION,
        PolicyKind::AxialSum => BLUE,
        PolicyKind::ConvexSum => BLUISH_GREEN,
        PolicyKind::Discrete => ORANGE,
        PolicyKind::Hoot => REDDISH_PURPLE,
        PolicyKind::Hoo => SKY_BLUE,
    }
}

/// A policy's marker in plots: with [`policy_color`], so that the two
/// warm colours (Manhattan's vermillion, Discrete's orange) are told apart
/// by shape as well.
pub fn policy_marker(kind: PolicyKind) -> egui_plot::MarkerShape {
    use egui_plot::MarkerShape;
    match kind {
        PolicyKind::Manhattan => MarkerShape::Circle,
        PolicyKind::AxialSum => MarkerShape::Square,
        PolicyKind::ConvexSum => MarkerShape::Diamond,
        PolicyKind::Discrete => MarkerShape::Cross,
        PolicyKind::Hoot => MarkerShape::Up,
        PolicyKind::Hoo => MarkerShape::Asterisk,
    }
}

/// The colour of the exact optimum `u*` and of other reference marks: the
/// strongest text colour of the current theme (black on light, white on
/// dark), so it is never mistaken for a policy.
pub fn reference_color(visuals: &egui::Visuals) -> Color32 {
    visuals.strong_text_color()
}

/// A policy's name in its colour after a small square of that colour, for
/// tables and legends drawn outside a plot. The accessible label is the
/// policy's name alone.
pub fn policy_label_ui(ui: &mut egui::Ui, kind: PolicyKind) -> egui::Response {
    let color = policy_color(kind);
    ui.horizontal(|ui| {
        ui.spacing_mut().item_spacing.x = 4.0;
        let size = egui::Vec2::splat(ui.text_style_height(&egui::TextStyle::Body) * 0.7);
        let (rect, _) = ui.allocate_exact_size(size, egui::Sense::hover());
        ui.painter().rect_filled(rect, 2.0, color);
        ui.colored_label(color, kind.label())
    })
    .inner
}

/// One checkbox per policy `offered`, its name in its colour, toggling its
/// place in `policies`.
pub fn policy_checkboxes_ui(
    ui: &mut egui::Ui,
    offered: impl IntoIterator<Item = PolicyKind>,
    policies: &mut Vec<PolicyKind>,
) {
    for kind in offered {
        let mut on = policies.contains(&kind);
        let text = egui::RichText::new(kind.label()).color(policy_color(kind));
        if ui.checkbox(&mut on, text).changed() {
            if on {
                policies.push(kind);
            } else {
                policies.retain(|k| *k != kind);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_policy_has_its_own_colour() {
        let colours: Vec<_> = PolicyKind::ALL.map(policy_color).to_vec();
        for (i, a) in colours.iter().enumerate() {
            for b in &colours[i + 1..] {
                assert_ne!(a, b);
            }
        }
    }
}

//! [`Nav`]: what the shell tells a panel about the other panels.

/// The name and URL hash of a registered panel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PanelInfo {
    /// The tab's label.
    pub name: &'static str,
    /// The URL hash, without `#`.
    pub id: &'static str,
}

/// Handed to [`super::Panel::content_ui`]: which panels the lab has, and a
/// way to ask the shell to switch to one of them after this frame.
pub struct Nav<'a> {
    panels: &'a [PanelInfo],
    requested: Option<usize>,
}

impl<'a> Nav<'a> {
    /// A navigator over the registered panels, in tab order.
    pub fn new(panels: &'a [PanelInfo]) -> Self {
        Self {
            panels,
            requested: None,
        }
    }

    /// The registered panel with this tab label, if there is one.
    pub fn panel_named(&self, name: &str) -> Option<PanelInfo> {
        self.panels.iter().copied().find(|info| info.name == name)
    }

    /// Asks the shell to show the panel with this tab label. Returns whether
    /// such a panel exists.
    pub fn request(&mut self, name: &str) -> bool {
        match self.panels.iter().position(|info| info.name == name) {
            Some(index) => {
                self.requested = Some(index);
                true
            }
            None => false,
        }
    }

    /// A link to the panel with this tab label, or the label with
    /// "(coming)" in weak text where the lab has no such panel yet.
    pub fn link_ui(&mut self, ui: &mut egui::Ui, name: &str) {
        if self.panel_named(name).is_some() {
            if ui.link(name).clicked() {
                self.request(name);
            }
        } else {
            ui.weak(format!("{name} (coming)"));
        }
    }

    /// The panel asked for during this frame, by its index in tab order.
    pub fn requested(&self) -> Option<usize> {
        self.requested
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PANELS: [PanelInfo; 2] = [
        PanelInfo {
            name: "Paper",
            id: "paper",
        },
        PanelInfo {
            name: "Policies",
            id: "policies",
        },
    ];

    #[test]
    fn request_finds_registered_panels_only() {
        let mut nav = Nav::new(&PANELS);
        assert_eq!(nav.requested(), None);
        assert!(!nav.request("Scaling"));
        assert_eq!(nav.requested(), None);
        assert!(nav.request("Policies"));
        assert_eq!(nav.requested(), Some(1));
        assert_eq!(nav.panel_named("Paper").map(|p| p.id), Some("paper"));
    }
}

//! Notes the shell shows under the top bar until a person dismisses them:
//! what went wrong at start-up and what the lab did about it.

/// Messages for a person, oldest first.
#[derive(Debug, Default)]
pub struct Notes {
    messages: Vec<String>,
}

impl Notes {
    /// Adds a message, unless the same one is already showing, and logs it
    /// as a warning (the browser's console, or stderr natively).
    pub fn push(&mut self, message: impl Into<String>) {
        let message = message.into();
        if !self.messages.contains(&message) {
            log::warn!("{message}");
            self.messages.push(message);
        }
    }

    /// The messages showing now.
    pub fn messages(&self) -> &[String] {
        &self.messages
    }

    /// Whether there is nothing to show.
    pub fn is_empty(&self) -> bool {
        self.messages.is_empty()
    }

    /// One line per message, each with a "Dismiss" button.
    pub fn bar_ui(&mut self, ui: &mut egui::Ui) {
        let colour = ui.visuals().warn_fg_color;
        let mut dismissed = None;
        for (index, message) in self.messages.iter().enumerate() {
            // Wrapped, so that a long note and its button fit a phone.
            ui.horizontal_wrapped(|ui| {
                ui.colored_label(colour, format!("Note: {message}"));
                if ui.small_button("Dismiss").clicked() {
                    dismissed = Some(index);
                }
            });
        }
        if let Some(index) = dismissed {
            self.messages.remove(index);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repeated_messages_show_once() {
        let mut notes = Notes::default();
        assert!(notes.is_empty());
        notes.push("a");
        notes.push("b");
        notes.push("a");
        assert_eq!(notes.messages(), ["a", "b"]);
    }
}

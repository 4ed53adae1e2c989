//! The [`Panel`] trait: one experiment or view of the lab, one tab.

use super::url_state::{apply_pairs, settings_pairs};
use super::Nav;

/// What the keys Space, `.` and R ask of the panel shown (see
/// [`Panel::run_command`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunCommand {
    /// Space: pause a running run, resume a paused one.
    PauseResume,
    /// `.`: one step of a paused run.
    Step,
    /// R: back to the start of the run.
    Reset,
}

/// One tab of the lab, after egui_demo_lib's `Demo`/`View`: controls are kept
/// apart from content, and per-frame work apart from drawing.
///
/// The shell calls, each frame, for the selected panel only: [`Panel::logic`],
/// then [`Panel::controls_ui`] (a resizable side panel on the left), then
/// [`Panel::content_ui`] (the rest of the window). See the module docs of
/// [`crate::app`] for how to add one.
pub trait Panel {
    /// The tab's label, as a person reads it, e.g. `"Paper"`.
    fn name(&self) -> &'static str;

    /// The URL hash that selects the panel on the web, without `#`, e.g.
    /// `"paper"`. Lower case ASCII letters, digits and `-`; unique in the
    /// registry.
    fn id(&self) -> &'static str;

    /// Per-frame work before drawing, such as a few learner steps within a
    /// time budget. Draw nothing here. Call `ctx.request_repaint()` while
    /// work remains. The default does nothing.
    fn logic(&mut self, ctx: &egui::Context) {
        let _ = ctx;
    }

    /// The panel's controls: parameters, buttons, filters.
    fn controls_ui(&mut self, ui: &mut egui::Ui);

    /// The panel's content: text, plots, tables. `nav` tells which panels
    /// exist and lets the panel ask the shell to switch to another one.
    fn content_ui(&mut self, ui: &mut egui::Ui, nav: &mut Nav<'_>);

    /// The settings to keep until the next start, if any. The default keeps
    /// nothing.
    fn save_settings(&self) -> Option<serde_json::Value> {
        None
    }

    /// Restores what [`Panel::save_settings`] gave at an earlier start.
    ///
    /// # Errors
    /// A reason, when the stored value cannot be read (an old or damaged
    /// format). The shell then keeps the panel's defaults and shows a note
    /// with the reason.
    fn load_settings(&mut self, settings: serde_json::Value) -> Result<(), String> {
        let _ = settings;
        Ok(())
    }

    /// The paper's defaults of the settings [`Panel::save_settings`] gives,
    /// in the same shape. With it, the panel's settings go into the URL hash
    /// (those that differ from it) and "Reset to paper defaults" works. The
    /// default is `None`: no URL state, no reset.
    fn default_settings(&self) -> Option<serde_json::Value> {
        None
    }

    /// Why the settings the panel holds now cannot be used, beyond what
    /// [`Panel::load_settings`] refuses (out-of-range values). A URL
    /// parameter that makes this `Some` is ignored with the reason. The
    /// default finds nothing wrong.
    fn settings_problem(&self) -> Option<String> {
        None
    }

    /// The panel's state for the URL hash: `(dotted path, value)` per
    /// setting that differs from [`Panel::default_settings`] (see
    /// [`super::url_state`]). Implement `default_settings` rather than this.
    fn url_state(&self) -> Vec<(String, String)> {
        match (self.save_settings(), self.default_settings()) {
            (Some(current), Some(defaults)) => settings_pairs(&current, &defaults),
            _ => Vec::new(),
        }
    }

    /// Restores a view from URL pairs: the paper's defaults, then each pair
    /// in turn; a pair that cannot be read or that the panel refuses is
    /// skipped. Returns a note per skipped pair, for a person.
    fn apply_url_state(&mut self, pairs: &[(String, String)]) -> Vec<String> {
        let Some(defaults) = self.default_settings() else {
            return pairs
                .iter()
                .map(|(key, _)| {
                    format!(
                        "URL parameter {key} ignored: the {} panel keeps no settings in the URL.",
                        self.name()
                    )
                })
                .collect();
        };
        let name = self.name();
        apply_pairs(name, &defaults, pairs, |candidate| {
            self.load_settings(candidate.clone())?;
            if let Some(problem) = self.settings_problem() {
                return Err(problem);
            }
            self.save_settings()
                .ok_or_else(|| "the panel keeps no settings".to_owned())
        })
        .1
    }

    /// A learned theta dropped onto the lab (`cafvi learn --json`'s output),
    /// for a panel that plans with one. `None`: not for this panel (the
    /// default); else what was done with it, or why it was refused.
    fn import_theta(&mut self, file: &serde_json::Value) -> Option<Result<String, String>> {
        let _ = file;
        None
    }

    /// Back to the paper's defaults ("Reset to paper defaults"). Returns
    /// whether the panel has defaults to go back to.
    fn reset_settings(&mut self) -> bool {
        match self.default_settings() {
            Some(defaults) => self.load_settings(defaults).is_ok(),
            None => false,
        }
    }

    /// Space, `.` and R for the panel's run, where it has one (learning,
    /// measuring, playing back). Returns whether the panel has such a run;
    /// the default has none.
    fn run_command(&mut self, command: RunCommand) -> bool {
        let _ = command;
        false
    }
}

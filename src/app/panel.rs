//! The [`Panel`] trait: one experiment or view of the lab, one tab.

use super::Nav;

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
}

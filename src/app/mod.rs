//! The lab's user interface: one eframe app, the same on the desktop and in
//! the browser. This is the only module that knows egui and eframe.
//!
//! The shell ([`LabApp`]) draws a top bar with one tab per panel, a
//! dark/light switch and any notes (an unknown URL hash, stored settings that
//! could not be read). Below it, the selected panel draws its controls on the
//! left and its content in the middle. On the web the URL hash names the
//! panel (`#paper`, ...) and follows the tabs.
//!
//! # Adding a panel
//!
//! A panel is one file and one line:
//!
//! 1. Write `src/app/my_panel.rs` with a struct that implements [`Panel`]:
//!
//!    ```ignore
//!    use super::{Nav, Panel};
//!
//!    /// Shows ... (Fig. N of the paper).
//!    #[derive(Default)]
//!    pub struct MyPanel {
//!        settings: MySettings, // a serde struct with the paper's defaults
//!    }
//!
//!    impl Panel for MyPanel {
//!        fn name(&self) -> &'static str { "My panel" } // the tab's label
//!        fn id(&self) -> &'static str { "my-panel" }   // the URL hash: #my-panel
//!        fn controls_ui(&mut self, ui: &mut egui::Ui) { /* sliders, buttons */ }
//!        fn content_ui(&mut self, ui: &mut egui::Ui, nav: &mut Nav<'_>) { /* plots */ }
//!        // Optional: `logic` (per-frame work, e.g. a few learner steps within a
//!        // time budget) and `save_settings` / `load_settings` (persistence).
//!    }
//!    ```
//!
//! 2. Declare it below (`mod my_panel;`) and add one line to the list in
//!    [`panels`] (`src/app/registry.rs`):
//!    `Box::new(my_panel::MyPanel::default()),`.
//!
//! With `save_settings`/`load_settings` and `default_settings` (the paper's
//! defaults, same shape) the panel's settings also go into the URL hash
//! (`#my-panel?seed=3`, see [`url_state`]), are checked field by field on the
//! way in (add `settings_problem` for out-of-range values), load from a
//! dropped settings file and reset with "Reset to paper defaults". A panel
//! with a run (learning, measuring, playback) implements `run_command` for
//! the keys Space, `.` and R. [`export`] gives CSV/JSON/PNG buttons;
//! [`teacher::advanced_ui`] wraps controls a class can skip.
//!
//! The tab, the URL hash, persistence of its settings and the link from the
//! Paper panel's map (rows whose panel is named "My panel" stop saying
//! "(coming)"; the rows are in [`paper_map::PAPER_MAP`]) follow from that.
//! The egui_kittest test in `tests/ui_shell.rs` then finds the new tab by its
//! label and clicks it, with no change.

mod cargo_panel;
mod cargo_plots;
mod cargo_runs;
mod cargo_scene;
mod decimate;
pub mod export;
mod fields;
mod fig2_view;
mod fig3_job;
mod fig4_job;
mod frame_stats;
mod frame_values;
pub mod heatmap;
pub mod import;
mod keys;
pub mod learned_theta;
mod learner;
mod learner_controls;
mod learner_plots;
mod nav;
mod notes;
pub mod palette;
mod panel;
mod paper;
pub mod paper_map;
mod policies;
mod policies_controls;
mod registry;
mod rendezvous_panel;
mod rendezvous_scene;
mod reproduce_job;
mod reproduce_panel;
mod robustness_job;
mod robustness_panel;
pub mod route;
mod run_curves;
mod scaling;
pub mod scene3d;
mod shell;
pub mod state;
mod table2_view;
pub mod teacher;
mod theme;
mod timed_learner;
#[cfg(target_arch = "wasm32")]
mod url_hash;
pub mod url_state;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use cargo_panel::CargoPanel;
pub use keys::KEY_HELP;
pub use learner::LearnerPanel;
pub use nav::{Nav, PanelInfo};
pub use panel::{Panel, RunCommand};
pub use registry::panels;
pub use rendezvous_panel::RendezvousPanel;
pub use reproduce_panel::{button_label, result_heading};
pub use shell::{LabApp, StartUp};
pub use theme::ThemeChoice;

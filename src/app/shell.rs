//! [`LabApp`]: the eframe app around the panels: top bar, tabs, dark/light
//! switch, notes, persistence and, on the web, the URL hash.

use super::frame_stats::FrameStats;
use super::notes::Notes;
use super::route::{route_from_hash, Route};
use super::state::{decode_state, encode_state, AppState, STORAGE_KEY};
use super::theme::theme_switch_ui;
use super::{panels, Nav, Panel, PanelInfo, ThemeChoice};
use web_time::Instant;

/// What the lab finds when it starts.
#[derive(Clone, Debug, Default)]
pub struct StartUp {
    /// The state stored by an earlier start, as stored (JSON), if any.
    pub stored_state: Option<String>,
    /// The URL hash (`#paper`), on the web.
    pub url_hash: Option<String>,
}

/// The lab: the registered panels and the shell around them.
pub struct LabApp {
    panels: Vec<Box<dyn Panel>>,
    infos: Vec<PanelInfo>,
    /// Index of the panel shown, into `panels`.
    active: usize,
    theme: ThemeChoice,
    /// The theme last handed to egui; `None` before the first frame.
    applied_theme: Option<ThemeChoice>,
    notes: Notes,
    /// Whether "cafvi-lab started" has been logged.
    started: bool,
    /// Whether to save at the next frame: the stored state was unreadable
    /// and has been reset, so the damaged copy is overwritten at once.
    save_now: bool,
    /// The URL hash as last seen or written, on the web.
    #[cfg(target_arch = "wasm32")]
    seen_hash: Option<String>,
    /// When the lab started, the origin of the frame reports' times.
    origin: Instant,
    /// When this frame's logic began.
    frame_start: Option<Instant>,
    /// The lab's own work per frame.
    frame_stats: FrameStats,
}

impl LabApp {
    /// The lab with the registered panels, restored from eframe's storage
    /// and, on the web, the URL hash.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        let stored_state = cc
            .storage
            .and_then(|storage| storage.get_string(STORAGE_KEY));
        #[cfg(target_arch = "wasm32")]
        let url_hash = super::url_hash::read();
        #[cfg(not(target_arch = "wasm32"))]
        let url_hash = None;
        Self::from_start(
            panels(),
            StartUp {
                stored_state,
                url_hash,
            },
        )
    }

    /// The lab with these panels (the first is the default), started from
    /// `start`. Anything unreadable in `start` is replaced by defaults and
    /// reported in a note; nothing here panics.
    pub fn from_start(mut panels: Vec<Box<dyn Panel>>, start: StartUp) -> Self {
        let mut notes = Notes::default();
        let mut save_now = false;
        let state = match start.stored_state.as_deref() {
            None => AppState::default(),
            Some(text) => decode_state(text).unwrap_or_else(|err| {
                notes.push(err.to_string());
                save_now = true;
                AppState::default()
            }),
        };
        for panel in &mut panels {
            if let Some(settings) = state.panels.get(panel.id()) {
                if let Err(reason) = panel.load_settings(settings.clone()) {
                    save_now = true;
                    notes.push(format!(
                        "The stored settings of the {} panel could not be read ({reason}); \
                         it starts from its defaults.",
                        panel.name()
                    ));
                }
            }
        }
        let infos: Vec<PanelInfo> = panels
            .iter()
            .map(|panel| PanelInfo {
                name: panel.name(),
                id: panel.id(),
            })
            .collect();
        let mut app = Self {
            panels,
            infos,
            active: 0,
            theme: state.theme,
            applied_theme: None,
            notes,
            started: false,
            save_now,
            #[cfg(target_arch = "wasm32")]
            seen_hash: None,
            origin: Instant::now(),
            frame_start: None,
            frame_stats: FrameStats::default(),
        };
        match app.route(start.url_hash.as_deref().unwrap_or_default()) {
            Route::Empty => {
                if let Route::Unknown(shown) = app.route(&state.panel) {
                    let note = format!(
                        "The panel \"{shown}\" shown last time is not in this lab; showing {}.",
                        app.default_name()
                    );
                    app.notes.push(note);
                }
            }
            Route::Panel(_) => {}
            Route::Unknown(shown) => app.note_unknown_hash(&shown),
        }
        app
    }

    /// Resolves a panel id or URL hash and shows that panel if it names one.
    fn route(&mut self, hash: &str) -> Route {
        let ids: Vec<&str> = self.infos.iter().map(|info| info.id).collect();
        let route = route_from_hash(hash, &ids);
        match route {
            Route::Panel(index) => self.active = index,
            Route::Unknown(_) => self.active = 0,
            Route::Empty => {}
        }
        route
    }

    fn note_unknown_hash(&mut self, shown: &str) {
        let note = format!(
            "There is no panel \"#{shown}\" in this lab; showing {}.",
            self.default_name()
        );
        self.notes.push(note);
    }

    fn default_name(&self) -> &'static str {
        self.infos.first().map_or("nothing", |info| info.name)
    }

    /// The registered panels, in tab order.
    pub fn panel_infos(&self) -> &[PanelInfo] {
        &self.infos
    }

    /// The panel shown now.
    pub fn active_panel(&self) -> Option<PanelInfo> {
        self.infos.get(self.active).copied()
    }

    /// The notes showing now.
    pub fn notes(&self) -> &[String] {
        self.notes.messages()
    }

    /// The colour scheme chosen now.
    pub fn theme(&self) -> ThemeChoice {
        self.theme
    }

    /// What [`eframe::App::save`] stores.
    pub fn state(&self) -> AppState {
        AppState {
            theme: self.theme,
            panel: self
                .active_panel()
                .map(|info| info.id.to_owned())
                .unwrap_or_default(),
            panels: self
                .panels
                .iter()
                .filter_map(|panel| Some((panel.id().to_owned(), panel.save_settings()?)))
                .collect(),
            ..AppState::default()
        }
    }

    /// Shows the panel at `index` because a person asked for it.
    fn select(&mut self, index: usize) {
        if index < self.panels.len() {
            self.active = index;
            #[cfg(target_arch = "wasm32")]
            if let Some(info) = self.active_panel() {
                let hash = super::route::hash_for(info.id);
                super::url_hash::push(&hash);
                self.seen_hash = Some(hash);
            }
        }
    }

    /// Follows a URL hash changed by a person (typed, or back/forward), and
    /// keeps the hash naming the panel shown.
    #[cfg(target_arch = "wasm32")]
    fn sync_url_hash(&mut self) {
        let hash = super::url_hash::read().unwrap_or_default();
        if self.seen_hash.as_deref() == Some(hash.as_str()) {
            return;
        }
        if let Route::Unknown(shown) = self.route(&hash) {
            self.note_unknown_hash(&shown);
        }
        if let Some(info) = self.active_panel() {
            let canonical = super::route::hash_for(info.id);
            if canonical != hash {
                super::url_hash::replace(&canonical);
            }
            self.seen_hash = Some(canonical);
        }
    }

    /// The top bar: the dark/light switch, then one tab per panel.
    fn top_bar_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            theme_switch_ui(ui, &mut self.theme);
            ui.separator();
            ui.strong("cafvi-lab");
            ui.separator();
            let mut clicked = None;
            for (index, info) in self.infos.iter().enumerate() {
                if ui
                    .selectable_label(index == self.active, info.name)
                    .clicked()
                {
                    clicked = Some(index);
                }
            }
            if let Some(index) = clicked {
                self.select(index);
            }
        });
    }

    /// The whole window.
    fn shell_ui(&mut self, ui: &mut egui::Ui) {
        egui::Panel::top("top_bar").show(ui, |ui| {
            ui.add_space(2.0);
            self.top_bar_ui(ui);
            if !self.notes.is_empty() {
                ui.separator();
                self.notes.bar_ui(ui);
            }
            ui.add_space(2.0);
        });
        let Some(panel) = self.panels.get_mut(self.active) else {
            egui::CentralPanel::default().show(ui, |ui| {
                ui.label("This lab has no panels.");
            });
            return;
        };
        egui::Panel::left("controls")
            .resizable(true)
            .default_size(240.0)
            .size_range(160.0..=480.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    ui.add_space(4.0);
                    panel.controls_ui(ui);
                });
            });
        let mut nav = Nav::new(&self.infos);
        egui::CentralPanel::default().show(ui, |ui| panel.content_ui(ui, &mut nav));
        if let Some(index) = nav.requested() {
            self.select(index);
        }
    }
}

impl eframe::App for LabApp {
    fn logic(&mut self, ctx: &egui::Context, _frame: &mut eframe::Frame) {
        self.frame_start = Some(Instant::now());
        #[cfg(target_arch = "wasm32")]
        self.sync_url_hash();
        if self.applied_theme != Some(self.theme) {
            self.theme.apply(ctx);
            self.applied_theme = Some(self.theme);
        }
        if let Some(panel) = self.panels.get_mut(self.active) {
            panel.logic(ctx);
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.shell_ui(ui);
        if self.save_now {
            self.save_now = false;
            if let Some(storage) = frame.storage_mut() {
                eframe::App::save(self, storage);
                storage.flush();
            }
        }
        if !self.started {
            self.started = true;
            log::info!("cafvi-lab started");
        }
        if let Some(start) = self.frame_start.take() {
            let now_s = self.origin.elapsed().as_secs_f64();
            if let Some(summary) = self
                .frame_stats
                .record(start.elapsed().as_secs_f64(), now_s)
            {
                log::info!("{summary}");
            }
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        storage.set_string(STORAGE_KEY, encode_state(&self.state()));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn start(stored_state: Option<&str>, url_hash: Option<&str>) -> LabApp {
        LabApp::from_start(
            panels(),
            StartUp {
                stored_state: stored_state.map(str::to_owned),
                url_hash: url_hash.map(str::to_owned),
            },
        )
    }

    #[test]
    fn a_fresh_start_shows_the_default_panel_without_notes() {
        let app = start(None, None);
        assert_eq!(app.active_panel().map(|p| p.id), Some("paper"));
        assert!(app.notes().is_empty());
        assert_eq!(app.theme(), ThemeChoice::Dark);
    }

    #[test]
    fn an_unknown_hash_falls_back_to_the_default_with_a_note() {
        let app = start(None, Some("#no-such-panel"));
        assert_eq!(app.active_panel().map(|p| p.id), Some("paper"));
        assert_eq!(app.notes().len(), 1);
        assert!(
            app.notes()[0].contains("#no-such-panel"),
            "{:?}",
            app.notes()
        );
    }

    #[test]
    fn malformed_stored_state_is_reset_with_a_note() {
        let app = start(Some("{\"theme\": \"Light\", "), Some("#paper"));
        assert_eq!(app.theme(), ThemeChoice::Dark);
        assert_eq!(app.notes().len(), 1);
        assert!(app.notes()[0].contains("reset"), "{:?}", app.notes());
    }

    #[test]
    fn only_unreadable_stored_state_is_overwritten_at_once() {
        assert!(!start(None, None).save_now);
        assert!(!start(None, Some("#nonsense")).save_now);
        assert!(start(Some("[]"), None).save_now);
        let stored = r#"{"version": 1, "panels": {"paper": "yes"}}"#;
        assert!(start(Some(stored), None).save_now);
        let stored = encode_state(&AppState::default());
        assert!(!start(Some(&stored), None).save_now);
    }

    #[test]
    fn stored_state_is_restored() {
        let mut app = start(None, None);
        app.theme = ThemeChoice::Light;
        let stored = encode_state(&app.state());
        let restored = start(Some(&stored), None);
        assert_eq!(restored.theme(), ThemeChoice::Light);
        assert_eq!(restored.state(), app.state());
        assert!(restored.notes().is_empty());
    }

    #[test]
    fn bad_panel_settings_and_unknown_stored_panels_get_notes() {
        let stored = r#"{"version": 1, "theme": "Light", "panel": "gone",
                         "panels": {"paper": {"show_method": 3}}}"#;
        let app = start(Some(stored), None);
        assert_eq!(app.theme(), ThemeChoice::Light);
        assert_eq!(app.active_panel().map(|p| p.id), Some("paper"));
        assert_eq!(app.notes().len(), 2, "{:?}", app.notes());
        assert!(app.notes()[0].contains("Paper panel"));
        assert!(app.notes()[1].contains("\"gone\""));
    }

    #[test]
    fn no_panels_is_not_a_panic() {
        let app = LabApp::from_start(Vec::new(), StartUp::default());
        assert_eq!(app.active_panel(), None);
        assert_eq!(app.state().panel, "");
    }
}
